//! `asefin sweep STUDY`: run a study (one quantity swept in parallel, analyses per point) with a
//! progress bar on a terminal; prints the CSV (or JSON), with `--out` also the files and plots.

use super::{CliResult, Output, err, out_dir, print_json, write_file};
use std::path::Path;

/// Runs the study file `path`; prints the CSV (or JSON); with `--out`, `study.csv`,
/// `study.json` and the study plots.
pub fn run(path: &Path, output: &Output) -> CliResult {
    use std::io::IsTerminal;
    let study = asefin::study::Study::from_path(path).map_err(err)?;
    let n = study.values.len();
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(n as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} points {elapsed_precise}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let tick = |done: usize| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    };
    let points = study.run(Some(&tick)).map_err(err)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let csv = asefin::study::to_csv(&study.section.parameter, &points);
    if let Some(dir) = out_dir(output)? {
        write_file(&dir.join("study.csv"), &csv)?;
        write_file(
            &dir.join("study.json"),
            &serde_json::to_string_pretty(&points).map_err(err)?,
        )?;
        asefin::study::plot(&study, &points, dir).map_err(err)?;
    }
    if output.json {
        return print_json(&points);
    }
    print!("{csv}");
    Ok(())
}

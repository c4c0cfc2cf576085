//! `asefin sweep STUDY`: run a study (one quantity swept, or Monte Carlo samples, in parallel,
//! analyses per point) with a progress bar on a terminal and a final points-per-second line on
//! stderr; prints the CSV (or JSON) of a sweep, the summary of a Monte Carlo study, and with
//! `--out` writes the files and plots. A failed point stops the study with its error (exit 1,
//! or 2 for bad input), unless `--keep-going` records it in the outputs' `error` column and
//! summarizes the failures. `--shard I/N` computes one slice of the points into
//! `DIR/shard.json` for `asefin merge` ([`asefin::study::shard`]).

use super::{CliResult, Output, OutputDir, bad_option, err, print_json, print_text};
use asefin::study::shard::{Fingerprint, SHARD_FILE, ShardFile, ShardSpec};
use asefin::study::{StudyKind, StudyPoint, StudySection};
use std::path::Path;

/// Runs the study file `path` (or its slice `shard`); see the module docs for the outputs.
/// With `keep_going`, failed points are recorded and listed on stderr instead of stopping the
/// study.
pub fn run(path: &Path, keep_going: bool, shard: Option<ShardSpec>, output: &Output) -> CliResult {
    use std::io::IsTerminal;
    let study = asefin::study::Study::from_path(path)?;
    super::print_warnings(study.model.warnings());
    if let (Some(s), None) = (shard, &output.out) {
        return Err(bad_option(
            "--shard",
            format!("{}/{}", s.index, s.count),
            "expected --out DIR with it (the slice's results go to DIR/shard.json for `asefin merge`)",
        ));
    }
    let n = study.point_count();
    let range = shard.map_or(0..n, |s| s.range(n));
    let unit = if study.monte_carlo.is_some() {
        "samples"
    } else {
        "points"
    };
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(range.len() as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(&format!(
                "{{bar:40}} {{pos}}/{{len}} {unit} {{elapsed_precise}} (ETA {{eta}})"
            ))
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let tick = |done: usize| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    };
    let started = std::time::Instant::now();
    let run = study.run_range(range.clone(), Some(&tick))?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let seconds = started.elapsed().as_secs_f64();
    let designed_gains = run.designed_gains;
    let count = range.len();
    let failures = run.failures.len();
    let points = if keep_going {
        for f in &run.failures {
            eprintln!("warning: {}", f.to_string().replace('\n', "; "));
        }
        run.points
    } else {
        run.into_points()?
    };
    if let Some(pd) = designed_gains {
        eprintln!(
            "note: every point flies the gains designed once on the base model at its [flight]: K_P = {:.6} V/rad, K_D = {:.6} V·s/rad",
            pd.kp(),
            pd.kd()
        );
    }
    let threads = rayon::current_num_threads();
    eprintln!(
        "{count} {unit} in {seconds:.2} s: {:.2} {unit}/s on {threads} thread{}",
        count as f64 / seconds.max(1e-9),
        if threads == 1 { "" } else { "s" }
    );
    if failures > 0 {
        eprintln!(
            "warning: {failures} of {count} {unit} failed (kept going: their `error` column says why)"
        );
    }
    match shard {
        Some(spec) => write_shard(&study, spec, range.start, points, output),
        None => write_outputs(output, &study.section, &study.fingerprint, &points),
    }
}

/// Writes `DIR/shard.json` (the slice's points with the study's identity) and its manifest.
fn write_shard(
    study: &asefin::study::Study,
    spec: ShardSpec,
    start: usize,
    points: Vec<StudyPoint>,
    output: &Output,
) -> CliResult {
    let file = ShardFile {
        asefin_version: env!("CARGO_PKG_VERSION").into(),
        fingerprint: study.fingerprint.clone(),
        shard: spec,
        points: study.point_count(),
        start,
        study: study.section.clone(),
        results: points,
    };
    if let Some(mut dir) = OutputDir::open(output, "sweep --shard")? {
        dir.write(
            SHARD_FILE,
            &serde_json::to_string_pretty(&file).map_err(err)?,
        )?;
        dir.set(
            "study",
            serde_json::to_value(&file.fingerprint).map_err(err)?,
        );
        dir.set("shard", serde_json::to_value(spec).map_err(err)?);
        eprintln!(
            "shard {}/{}: points {}..{} of {} in {}",
            spec.index,
            spec.count,
            start,
            start + file.results.len(),
            file.points,
            dir.dir().join(SHARD_FILE).display()
        );
        dir.finish()?;
    }
    Ok(())
}

/// Writes the outputs of a whole study (`asefin sweep` without `--shard`, and `asefin merge`):
/// `study.csv`, `study.json`, for Monte Carlo `summary.json`, the plots and the manifest (with
/// the study's identity) into `--out`; prints the sweep's CSV (or JSON) or the Monte Carlo
/// summary (or its JSON).
pub fn write_outputs(
    output: &Output,
    section: &StudySection,
    fingerprint: &Fingerprint,
    points: &[StudyPoint],
) -> CliResult {
    let monte_carlo = section.kind == StudyKind::MonteCarlo;
    let summary = monte_carlo.then(|| asefin::study::mc_summary(section, points));
    let (csv, json) = match &summary {
        Some(_) => (
            asefin::study::samples_csv(section, points),
            asefin::study::samples_json(section, points),
        ),
        None => (
            asefin::study::to_csv(&section.parameter, points),
            serde_json::to_value(points).map_err(err)?,
        ),
    };
    if let Some(mut dir) = OutputDir::open(output, "sweep")? {
        dir.write("study.csv", &csv)?;
        dir.write(
            "study.json",
            &serde_json::to_string_pretty(&json).map_err(err)?,
        )?;
        let plots = match &summary {
            Some(s) => {
                dir.write(
                    "summary.json",
                    &serde_json::to_string_pretty(s).map_err(err)?,
                )?;
                asefin::study::plot_monte_carlo(section, s, points, dir.dir())?
            }
            None => asefin::study::plot(section, points, dir.dir())?,
        };
        dir.record(&plots);
        dir.set("study", serde_json::to_value(fingerprint).map_err(err)?);
        dir.finish()?;
    }
    match (&summary, output.json) {
        (Some(s), true) => print_json(s),
        (Some(s), false) => print_text(&summary_text(s)),
        (None, true) => print_json(&json),
        (None, false) => print_text(&csv),
    }
}

/// The Monte Carlo summary as a text table.
fn summary_text(s: &asefin::study::McSummary) -> String {
    let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.6}"));
    let mut t = format!(
        "{} samples ({} failed); intervals at {:.0} %\n",
        s.samples,
        s.failed,
        100.0 * s.confidence
    );
    for q in &s.outputs {
        let m = q.summary.mean;
        t.push_str(&format!(
            "{}: mean {} [{}, {}], std {}\n",
            q.name,
            f(m.map(|e| e.value)),
            f(m.and_then(|e| e.lower)),
            f(m.and_then(|e| e.upper)),
            f(q.summary.std.map(|e| e.value)),
        ));
        for p in &q.summary.percentiles {
            t.push_str(&format!(
                "  P{:<4} {} [{}, {}]\n",
                100.0 * p.p,
                f(Some(p.estimate.value)),
                f(p.estimate.lower),
                f(p.estimate.upper)
            ));
        }
    }
    for r in &s.requirements {
        t.push_str(&format!(
            "P({} violated, limit {}) = {} ({} of {}) [{}, {}]\n",
            r.requirement,
            r.limit,
            f(Some(r.probability.value)),
            r.violations,
            r.evaluated,
            f(r.probability.lower),
            f(r.probability.upper)
        ));
    }
    for x in &s.sensitivities {
        t.push_str(&format!(
            "spearman({}, {}) = {}\n",
            x.output,
            x.parameter,
            f(x.spearman)
        ));
    }
    t
}

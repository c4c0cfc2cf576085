//! `asefin bode MODEL`: forward-path frequency responses FWTF1–3; with `--out`, the Bode plot and
//! one CSV per loop.

use super::{CliResult, Output, err, out_dir, print_json, write_file};
use asefin::Pipeline;
use asefin::analyses;
use asefin_actuator::topology::Topology;
use std::path::Path;

/// Prints the forward-path Bode data of the loop `loop_` (all three when `None`); with
/// `--out`, `bode.svg` and `bode_<loop>.csv`.
pub fn run(model: &Path, loop_: Option<Topology>, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let loops: Vec<Topology> = match loop_ {
        Some(t) => vec![t],
        None => vec![Topology::Rigid, Topology::Aem1, Topology::Aem2],
    };
    let curves: Vec<asefin_actuator::bode::BodeData> = loops
        .iter()
        .map(|t| analyses::forward_path_bode(&pipeline, *t))
        .collect::<Result<_, _>>()
        .map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        asefin::plot::write_bode_svg(
            &dir.join("bode.svg"),
            "Forward path transfer functions",
            &curves,
        )
        .map_err(err)?;
        for c in &curves {
            let mut csv = String::from("frequency_hz,magnitude_db,phase_deg\n");
            for i in 0..c.omega.len() {
                csv.push_str(&format!(
                    "{},{},{}\n",
                    c.frequency_hz[i], c.magnitude_db[i], c.phase_deg[i]
                ));
            }
            write_file(
                &dir.join(format!("bode_{}.csv", c.name.to_lowercase())),
                &csv,
            )?;
        }
    }
    if output.json {
        return print_json(&curves);
    }
    for c in &curves {
        println!(
            "{}: {} points from {:.3} Hz to {:.1} Hz",
            c.name,
            c.omega.len(),
            c.frequency_hz[0],
            c.frequency_hz[c.omega.len() - 1]
        );
        let step = (c.omega.len() / 12).max(1);
        for i in (0..c.omega.len()).step_by(step) {
            println!(
                "  {:>10.3} Hz {:>9.2} dB {:>9.2} deg",
                c.frequency_hz[i], c.magnitude_db[i], c.phase_deg[i]
            );
        }
    }
    Ok(())
}

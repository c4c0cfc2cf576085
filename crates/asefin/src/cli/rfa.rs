//! `asefin rfa MODEL`: the rational function approximation of the GAF table; with `--out`, the
//! coefficients (JSON) and data-vs-fit plots of three elements.

use super::{CliResult, Output, OutputDir, err, print_json, say};
use std::path::Path;

/// Prints the RFA summary of `model` (table or JSON); with `--out`, `rfa.json` and
/// `rfa_q<i><j>.svg`.
pub fn run(model: &Path, output: &Output) -> CliResult {
    let pipeline = super::load(model)?;
    let fit = pipeline.rfa()?;
    let summary = asefin::report::rfa::summary(fit.approximation());
    if let Some(mut dir) = OutputDir::open(output, "rfa")? {
        let coefficients = match fit {
            asefin_rfa::RfaModel::Roger(f) => serde_json::to_string_pretty(f.as_ref()),
            asefin_rfa::RfaModel::MinimumState(f) => serde_json::to_string_pretty(f),
        }
        .map_err(err)?;
        dir.write("rfa.json", &coefficients)?;
        let gaf = pipeline.gaf()?;
        let n = gaf.mode_count();
        for (i, j) in [(0, 0), (0, 1.min(n - 1)), (1.min(n - 1), 1.min(n - 1))] {
            let svg = asefin::plot::element_plot_svg(
                &gaf.reduced_frequencies,
                &gaf.matrices,
                fit.approximation(),
                i,
                j,
            )?;
            dir.write(&format!("rfa_q{i}{j}.svg"), &svg)?;
        }
        dir.finish()?;
    }
    if output.json {
        return print_json(&summary);
    }
    say!("method        {}", summary.method);
    say!("lags          {:?}", summary.lags);
    say!("aero states   {}", summary.aero_states);
    say!("max error     {:.4e}", summary.max_error);
    say!("rms error     {:.4e}", summary.rms_error);
    say!(
        "worst element ({}, {}) at k = {}",
        summary.worst_element.0,
        summary.worst_element.1,
        summary.worst_reduced_frequency
    );
    for w in &summary.warnings {
        say!("warning: {w:?}");
    }
    Ok(())
}

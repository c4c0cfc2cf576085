//! `asefin gaf MODEL`: the GAF table Q(M, k); with `--out`, the table (JSON), Re/Im plots of
//! four elements and the chordwise ΔCp of the mid-span strip (doublet-lattice GAF only).

use super::{CliResult, Output, OutputDir, say};
use std::path::Path;

/// Prints the GAF table of `model` (summary table or JSON); with `--out`, `gaf.json`,
/// `gaf_q<i><j>.svg` and, for a computed GAF, `delta_cp_mode<m>.svg`.
pub fn run(model: &Path, output: &Output) -> CliResult {
    let pipeline = super::load(model)?;
    let table = pipeline.gaf()?;
    if let Some(mut dir) = OutputDir::open(output, "gaf")? {
        dir.write("gaf.json", &table.to_json_string())?;
        let n = table.mode_count();
        for (i, j) in [
            (0, 0),
            (0, 1.min(n - 1)),
            (1.min(n - 1), 0),
            (1.min(n - 1), 1.min(n - 1)),
        ] {
            let path = dir.path(&format!("gaf_q{i}{j}.svg"));
            asefin::plot::write_gaf_plot_svg(table, i, j, &path)?;
        }
        // Chordwise ΔCp of the mid-span strip for the hinge mode and the first elastic mode,
        // at the highest tabulated reduced frequency (computed GAF only).
        let computed = pipeline
            .model()
            .aero
            .as_ref()
            .and_then(|a| a.aerodynamics().computed());
        if computed.is_some_and(|m| m != asefin_aero::AeroMethod::PistonTheory) {
            let k = table.reduced_frequencies.last().copied().unwrap_or(0.0);
            let (model, delta_cp) = pipeline.pressure_distribution(k)?;
            let strip = pipeline
                .model()
                .aero
                .as_ref()
                .map_or(0, |a| a.spanwise_panels / 2);
            for mode in 0..n.min(2) {
                let title = format!(
                    "delta Cp, mode {} ({}), mid-span strip, k = {k}",
                    mode, table.mode_names[mode]
                );
                asefin::plot::write_pressure_plot_svg(
                    &model,
                    delta_cp.as_ref(),
                    mode,
                    0,
                    strip,
                    &title,
                    dir.path(&format!("delta_cp_mode{mode}.svg")),
                )?;
            }
        }
        dir.finish()?;
    }
    if output.json {
        say!("{}", table.to_json_string());
        return Ok(());
    }
    say!(
        "GAF table: Mach {:.3}, b = {:.4} m, {} modes ({}), {} reduced frequencies",
        table.mach,
        table.reference_semichord,
        table.mode_count(),
        table.mode_names.join(", "),
        table.reduced_frequencies.len()
    );
    say!("aerodynamics: {}", pipeline.aero_method_label());
    say!("{:>7} {:>26} {:>26}", "k", "Q_cc (hinge, hinge)", "Q_11");
    for (k, q) in table.reduced_frequencies.iter().zip(&table.matrices) {
        let j = 1.min(table.mode_count() - 1);
        say!(
            "{:>7.3} {:>12.5e} {:+12.5e}i {:>12.5e} {:+12.5e}i",
            k,
            q[(0, 0)].re,
            q[(0, 0)].im,
            q[(j, j)].re,
            q[(j, j)].im
        );
    }
    Ok(())
}

//! `asefin aero MODEL`: rigid plunge/pitch lift and hinge-moment coefficients per reduced
//! frequency (DLM).

use super::{CliResult, Output, err, out_dir, print_json, write_file};
use asefin::Pipeline;
use std::path::Path;

/// Prints the rigid-fin coefficients of `model` per reduced frequency (table or JSON); with
/// `--out`, `rigid_coefficients.json`.
pub fn run(model: &Path, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let table = pipeline.rigid_coefficients().map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        write_file(
            &dir.join("rigid_coefficients.json"),
            &serde_json::to_string_pretty(&table).map_err(err)?,
        )?;
    }
    if output.json {
        return print_json(&table);
    }
    println!(
        "Mach {:.3}, reference semichord {:.4} m, area {:.5} m²  (CL = L/(qS), CM = M_hinge/(qS·2b), nose-up +)",
        table.mach, table.reference_semichord, table.area
    );
    println!(
        "{:>7} {:>22} {:>22} {:>22} {:>22}",
        "k", "CL plunge", "CM plunge", "CL pitch", "CM pitch"
    );
    for p in &table.points {
        let f = |z: asefin_core::c64| format!("{:+.4} {:+.4}i", z.re, z.im);
        println!(
            "{:>7.3} {:>22} {:>22} {:>22} {:>22}",
            p.k,
            f(p.cl_plunge),
            f(p.cm_plunge),
            f(p.cl_pitch),
            f(p.cm_pitch)
        );
    }
    Ok(())
}

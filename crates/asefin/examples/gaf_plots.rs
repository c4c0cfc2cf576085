//! Writes example SVG plots for the reference fin: Re/Im Q_cc(k) of the rigid hinge mode and
//! the chordwise ΔCp of the root strip in pitch at k = 0.5.
//!
//! `cargo run --release -p asefin --example gaf_plots -- OUT_DIR`
#![allow(clippy::unwrap_used, missing_docs)]
use asefin::plot::{write_gaf_plot_svg, write_pressure_plot_svg};
use asefin_aero::dlm::*;
use asefin_aero::*;

fn main() {
    let out = std::env::args().nth(1).unwrap_or_else(|| ".".into());
    std::fs::create_dir_all(&out).unwrap();
    let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 30f64.to_radians(), 0.0, 12, 18);
    let model = AeroModel::new(vec![fin], true).unwrap();
    let shapes = BoxShapes::rigid_plunge_pitch(&model, 0.05, 0.08);
    let names = vec!["plunge".to_string(), "hinge".to_string()];
    let ks = [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0];
    let table = compute_gaf_from_box_shapes(&model, &shapes, &names, 0.75, 0.05, &ks).unwrap();
    write_gaf_plot_svg(&table, 1, 1, format!("{out}/q_hinge_hinge.svg")).unwrap();
    let cp = pressure_coefficients(&model, &shapes, 0.75, 0.05, 0.5).unwrap();
    write_pressure_plot_svg(
        &model,
        cp.as_ref(),
        1,
        0,
        0,
        "ΔCp, root strip, unit pitch, M = 0.75, k = 0.5",
        format!("{out}/cp_root_pitch.svg"),
    )
    .unwrap();
    println!(
        "{}",
        table
            .to_json_string()
            .lines()
            .take(8)
            .collect::<Vec<_>>()
            .join("\n")
    );
}

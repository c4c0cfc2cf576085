//! `cargo xtask validate --out DIR`: the figures corresponding to the paper's Figures 6–17
//! and Table 2 (SVG), and the numbers behind them (CSV).

use super::err;
use super::signals::zeta_names;
use asefin::Pipeline;
use asefin::analyses::{self, StepResponse};
use asefin::plot::{PlotOptions, plot_time_histories};
use asefin_actuator::topology::Topology;
use asefin_sim::TimeHistory;
use std::fmt::Write as _;
use std::path::Path;

/// A time-history figure: (history, file, title, y label, scale, signals).
type Figure<'a> = (
    &'a TimeHistory,
    &'a str,
    &'a str,
    &'a str,
    f64,
    &'a [&'a str],
);

/// Writes the figures of the paper's Figures 6–17 and Table 2 (SVG) and the numbers behind
/// them (CSV) into `dir`.
pub(super) fn write_figures(
    dir: &Path,
    pipeline: &Pipeline,
    steps: &[&StepResponse; 6],
    flutter: &asefin_analysis::FlutterAnalysis,
) -> Result<(), String> {
    let [aem1_lin, aem1_lim, aem1_15, aem2_lin, aem2_lim, rigid_lim] = *steps;
    // Figure 6: Bode of FWTF1-3.
    let curves: Vec<_> = [Topology::Rigid, Topology::Aem1, Topology::Aem2]
        .iter()
        .map(|t| analyses::forward_path_bode(pipeline, *t))
        .collect::<Result<_, _>>()
        .map_err(err)?;
    asefin::plot::write_bode_svg(
        &dir.join("fig06_bode_fwtf.svg"),
        "Forward path transfer functions",
        &curves,
    )
    .map_err(err)?;
    let mut csv = String::from("loop,frequency_hz,magnitude_db,phase_deg\n");
    for c in &curves {
        for i in 0..c.omega.len() {
            let _ = writeln!(
                csv,
                "{},{},{},{}",
                c.name, c.frequency_hz[i], c.magnitude_db[i], c.phase_deg[i]
            );
        }
    }
    asefin_core::io::write_atomic(&dir.join("fig06_bode_fwtf.csv"), csv.as_bytes()).map_err(err)?;
    let deg = 180.0_f64.to_degrees() / 180.0;
    let plot = |h: &TimeHistory,
                file: &str,
                title: &str,
                y: &str,
                scale: f64,
                signals: &[&str]|
     -> Result<(), String> {
        let options = PlotOptions {
            title: title.into(),
            y_label: y.into(),
            y_scale: scale,
            ..PlotOptions::default()
        };
        let present: Vec<&str> = signals
            .iter()
            .copied()
            .filter(|s| h.get(s).is_some())
            .collect();
        plot_time_histories(h, &present, &dir.join(file), &options).map_err(err)
    };
    // The signals of figures 8 (corner rotations and displacements), 10 and 17 (generalized
    // coordinates).
    let mut rotation_names: Vec<String> = vec!["transmission_output".into()];
    rotation_names.extend(
        pipeline
            .corner_grids()
            .map_err(err)?
            .iter()
            .map(|(e, _)| asefin::pipeline::corner_pitch_output_name(*e)),
    );
    let rotation_refs: Vec<&str> = rotation_names.iter().map(String::as_str).collect();
    let corner_names: Vec<String> = pipeline
        .corner_grids()
        .map_err(err)?
        .iter()
        .map(|(e, _)| asefin::pipeline::corner_output_name(*e))
        .collect();
    let refs: Vec<&str> = corner_names.iter().map(String::as_str).collect();
    let z1 = zeta_names(&aem1_lim.history);
    let z1r: Vec<&str> = z1.iter().map(String::as_str).collect();
    let z2 = zeta_names(&aem2_lim.history);
    let z2r: Vec<&str> = z2.iter().map(String::as_str).collect();
    let figures: [Figure<'_>; 15] = [
        // Figure 7: AEM1 transmission output, linear and limited (two files, same axes).
        (
            &aem1_lin.history,
            "fig07a_aem1_linear.svg",
            "AEM1 unit step, linear",
            "angle [deg]",
            deg,
            &["theta_com", "transmission_output"],
        ),
        (
            &aem1_lim.history,
            "fig07b_aem1_limited.svg",
            "AEM1 unit step, power limited",
            "angle [deg]",
            deg,
            &["theta_com", "transmission_output"],
        ),
        // Figure 8: elastic DOF of AEM1 and the rigid fin.
        (
            &aem1_lim.history,
            "fig08_aem1_corner_rotations.svg",
            "AEM1 limited: local pitch rotation at the corners of elements 1 and 42",
            "angle [deg]",
            deg,
            &rotation_refs,
        ),
        (
            &aem1_lim.history,
            "fig08_aem1_corner_displacements.svg",
            "AEM1 limited: corner displacements",
            "w [m]",
            1.0,
            &refs,
        ),
        (
            &rigid_lim.history,
            "fig08_rigid_transmission_output.svg",
            "Rigid fin limited: transmission output",
            "angle [deg]",
            deg,
            &["theta_com", "transmission_output"],
        ),
        // Figure 10: AEM1 generalized coordinates.
        (
            &aem1_lim.history,
            "fig10_aem1_generalized_coordinates.svg",
            "AEM1 limited: elastic generalized coordinates",
            "zeta_s",
            1.0,
            &z1r,
        ),
        // Figure 11: hinge moment.
        (
            &aem1_lim.history,
            "fig11_aem1_hinge_moment.svg",
            "AEM1 limited: hinge moment",
            "moment [N.m]",
            1.0,
            &["hinge_moment", analyses::HINGE_MOMENT_STEADY],
        ),
        // Figure 12: +15 deg.
        (
            &aem1_15.history,
            "fig12_aem1_15deg.svg",
            "AEM1 +15 deg, power limited",
            "angle [deg]",
            deg,
            &["theta_com", "transmission_output"],
        ),
        // Figures 13, 14: voltage and current, unit and 15 deg steps.
        (
            &aem1_lim.history,
            "fig13a_aem1_voltage_1deg.svg",
            "AEM1 1 deg: voltage",
            "voltage [V]",
            1.0,
            &["voltage_applied", "voltage_demand"],
        ),
        (
            &aem1_15.history,
            "fig13b_aem1_voltage_15deg.svg",
            "AEM1 15 deg: voltage",
            "voltage [V]",
            1.0,
            &["voltage_applied", "voltage_demand"],
        ),
        (
            &aem1_lim.history,
            "fig14a_aem1_current_1deg.svg",
            "AEM1 1 deg: current",
            "current [A]",
            1.0,
            &["current"],
        ),
        (
            &aem1_15.history,
            "fig14b_aem1_current_15deg.svg",
            "AEM1 15 deg: current",
            "current [A]",
            1.0,
            &["current"],
        ),
        // Figures 15, 16: AEM2 fin root, linear and limited.
        (
            &aem2_lin.history,
            "fig15_aem2_linear.svg",
            "AEM2 unit step, linear",
            "angle [deg]",
            deg,
            &["theta_com", "fin_root_angle"],
        ),
        (
            &aem2_lim.history,
            "fig16_aem2_limited.svg",
            "AEM2 unit step, power limited",
            "angle [deg]",
            deg,
            &["theta_com", "fin_root_angle"],
        ),
        // Figure 17: AEM2 generalized coordinates.
        (
            &aem2_lim.history,
            "fig17_aem2_generalized_coordinates.svg",
            "AEM2 limited: elastic generalized coordinates",
            "zeta_s",
            1.0,
            &z2r,
        ),
    ];
    for (history, file, title, y_label, scale, signals) in figures {
        plot(history, file, title, y_label, scale, signals)?;
    }
    // The numbers behind the time-history figures.
    for (name, r) in [
        ("aem1_linear", aem1_lin),
        ("aem1_limited", aem1_lim),
        ("aem1_15deg", aem1_15),
        ("aem2_linear", aem2_lin),
        ("aem2_limited", aem2_lim),
        ("rigid_limited", rigid_lim),
    ] {
        let path = dir.join(format!("step_{name}.csv"));
        asefin_core::io::write_atomic_with(&path, |w| r.history.write_csv(w)).map_err(err)?;
    }
    // Flutter (Table 2): V-g, V-f, root locus.
    asefin::plot::plot_vg_svg(
        &dir.join("table2_vg.svg"),
        "V-g, sea level, Mach 0.75",
        "m/s",
        &flutter.branches,
        (&flutter.report.flutter, &flutter.report.divergence),
    )
    .map_err(err)?;
    asefin::plot::plot_vf_svg(
        &dir.join("table2_vf.svg"),
        "V-f, sea level, Mach 0.75",
        "m/s",
        &flutter.branches,
        (&flutter.report.flutter, &flutter.report.divergence),
    )
    .map_err(err)?;
    asefin::plot::plot_root_locus_svg(
        &dir.join("table2_root_locus.svg"),
        "Root locus",
        &flutter.branches,
    )
    .map_err(err)?;
    asefin_core::io::write_atomic_with(&dir.join("table2_branches.csv"), |w| {
        asefin::report::csv::write_branches_csv(w, flutter)
    })
    .map_err(err)?;
    Ok(())
}

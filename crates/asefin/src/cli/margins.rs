//! `asefin margins MODEL`: gain/phase margins, Nyquist count and closed-loop eigenvalue verdict
//! of the three loops.

use super::{CliResult, Output, OutputDir, err, print_json, say};
use asefin::analyses;
use asefin_actuator::topology::Topology;
use std::path::Path;

/// Prints the margins and stability verdicts of the three loops of `model`; with `--out`,
/// `margins.json` and a Nyquist figure per loop (`nyquist_fwtf1.svg` …) with its margins
/// marked.
pub fn run(model: &Path, output: &Output) -> CliResult {
    let pipeline = super::load(model)?;
    let reports = analyses::loop_margins(&pipeline)?;
    if let Some(mut dir) = OutputDir::open(output, "margins")? {
        dir.write(
            "margins.json",
            &serde_json::to_string_pretty(&reports).map_err(err)?,
        )?;
        let flight = pipeline.flight()?;
        let condition = format!(
            "Mach {:.2}, U = {:.0} m/s, {}",
            flight.mach.unwrap_or(pipeline.mach()?),
            flight.velocity,
            pipeline.flight_air_label()?
        );
        // Dense enough to follow a lightly damped mode through the window about −1.
        let two_pi = std::f64::consts::TAU;
        let omegas = asefin_actuator::bode::log_frequency_grid(two_pi * 0.1, two_pi * 1.0e4, 4000)
            .map_err(err)?;
        for (topology, report) in [Topology::Rigid, Topology::Aem1, Topology::Aem2]
            .into_iter()
            .zip(&reports)
        {
            let response = analyses::forward_path_response(&pipeline, topology, &omegas)?;
            let file = format!("nyquist_{}.svg", report.name.to_lowercase());
            let title = format!(
                "Nyquist, {} ({}), {condition}",
                report.name,
                topology.label()
            );
            asefin::plot::write_nyquist_svg(
                &dir.path(&file),
                &title,
                &response,
                &report.stability.margins,
            )?;
        }
        dir.finish()?;
    }
    if output.json {
        return print_json(&reports);
    }
    say!(
        "{:<6} {:>10} {:>12} {:>10} {:>12} {:>9} {:>10} verdict",
        "loop",
        "GM [dB]",
        "w_pc [rad/s]",
        "PM [deg]",
        "w_gc [rad/s]",
        "Nyquist",
        "CL RHP"
    );
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.2}"));
    for r in &reports {
        let s = &r.stability;
        say!(
            "{:<6} {:>10} {:>12} {:>10} {:>12} {:>9} {:>10} {}",
            r.name,
            opt(s.margins.gain_margin_db),
            opt(s.margins.phase_crossover_omega),
            opt(s.margins.phase_margin_deg),
            opt(s.margins.gain_crossover_omega),
            s.nyquist_closed_loop_rhp_poles,
            s.closed_loop_rhp_poles,
            if s.closed_loop_rhp_poles == 0 {
                "stable"
            } else {
                "UNSTABLE"
            }
        );
    }
    // What the one-line table cannot show: the loops' notes (an unstable open loop, where the
    // margin rule does not apply) and every crossover when there are several.
    for r in &reports {
        let s = &r.stability;
        for note in &s.notes {
            say!("{}: {note}", r.name);
        }
        let phase = s.margins.phase_crossovers.iter().map(|c| c.gain_margin_db);
        let gain = s.margins.gain_crossovers.iter().map(|c| c.phase_margin_deg);
        for (what, values) in [
            ("phase crossovers, GM [dB]", phase.collect::<Vec<f64>>()),
            ("gain crossovers, PM [deg]", gain.collect()),
        ] {
            if values.len() > 1 {
                let listed: Vec<String> = values.iter().map(|v| format!("{v:.2}")).collect();
                say!(
                    "{}: {} {what} {} (the table gives the smallest in magnitude)",
                    r.name,
                    values.len(),
                    listed.join(", ")
                );
            }
        }
    }
    Ok(())
}

//! The plausibility numbers of a fin, printed after the claims table: whether the reference fin
//! is a fin a designer would accept, next to whether it reproduces the paper.
//!
//! - elastic tip-corner displacement at the 15° (power-limited AEM1) step: the final corner
//!   displacement minus its rigid part −(x − x_h)·θ, against the plate thickness (small-deflection
//!   plate theory holds for displacements well below the thickness);
//! - transmission wind-up at Table 1's 6 N·m load, 6/K_θ, against the steady-state budget of a
//!   15° command (2 %, 0.3°);
//! - total mass, first elastic mode, and the rigid loop's gain crossover.

use super::signals::tail_mean;
use super::{Steps, err};
use asefin::Pipeline;
use asefin::analyses;

/// Table 1's load torque \[N·m\].
const TABLE_1_LOAD: f64 = asefin_actuator::requirements::TABLE_1_MAX_LOAD_TORQUE;

/// The numbers of [`print()`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Plausibility {
    /// Largest elastic corner displacement at the 15° step over the plate thickness [-].
    pub deflection_per_thickness: f64,
    /// The same at the paper's unit (1°) power-limited AEM1 step [-]: the bound read on the
    /// paper's own command, which the recalibrated search tests beside the 15° one.
    pub unit_step_deflection_per_thickness: f64,
    /// Transmission wind-up at 6 N·m \[deg\] (`None` without a shaft).
    pub wind_up_deg: Option<f64>,
    /// First elastic mode \[Hz\].
    pub first_mode_hz: f64,
    /// Rigid-loop gain crossover \[Hz\].
    pub crossover_hz: Option<f64>,
    /// The printed line.
    pub text: String,
}

/// Prints the plausibility numbers of `pipeline`'s fin from the simulated `steps`.
pub(super) fn print(pipeline: &Pipeline, steps: &Steps) -> Result<(), String> {
    println!("{}", measure(pipeline, steps)?.text);
    Ok(())
}

/// The plausibility numbers of `pipeline`'s fin from the simulated `steps`.
pub(crate) fn measure(pipeline: &Pipeline, steps: &Steps) -> Result<Plausibility, String> {
    let modal = pipeline.modal().map_err(err)?;
    let model = pipeline.model();
    let thickness = pipeline.fin_summary().map_err(err)?.map_or(f64::NAN, |s| {
        s.element_thickness.iter().copied().fold(0.0, f64::max)
    });
    let positions = modal.grid_positions();
    let corners = pipeline.corner_grids().map_err(err)?;
    // Each corner's final displacement minus its rigid part, on one step's history [m].
    let elastic_corners = |h: &asefin_sim::TimeHistory| -> Result<Vec<(usize, f64)>, String> {
        let theta = tail_mean(h.signal("transmission_output").map_err(err)?, 0.1);
        corners
            .iter()
            .map(|&(element, grid)| {
                let w = tail_mean(
                    h.signal(&asefin::pipeline::corner_output_name(element))
                        .map_err(err)?,
                    0.1,
                );
                let x = positions[modal.grid_index(grid).map_err(err)?][0];
                Ok((element, w + (x - model.fin.hinge_x) * theta))
            })
            .collect()
    };
    let worst_of = |c: &[(usize, f64)]| {
        c.iter()
            .fold(0.0_f64, |m, (_, e)| m.max(e.abs() / thickness))
    };
    let at_15 = elastic_corners(&steps.aem1_15.history)?;
    let worst = worst_of(&at_15);
    let unit_step = worst_of(&elastic_corners(&steps.aem1_lim.history)?);
    let corner_text: Vec<String> = at_15
        .iter()
        .map(|(element, elastic)| {
            format!(
                "el. {element}: {:.2} mm ({:.1} thicknesses)",
                1e3 * elastic,
                elastic.abs() / thickness
            )
        })
        .collect();
    let wind_up = model
        .shaft
        .as_ref()
        .map(|s| (TABLE_1_LOAD / s.torsional_stiffness).to_degrees());
    let loops = analyses::loop_margins(pipeline).map_err(err)?;
    let crossover_hz = loops[0]
        .stability
        .margins
        .gain_crossover_omega
        .map(|w| w / (2.0 * std::f64::consts::PI));
    let first_mode_hz = modal
        .elastic_frequencies_hz()
        .first()
        .copied()
        .unwrap_or(f64::NAN);
    let text = format!(
        "plausibility: elastic corner displacement at the 15 deg step {} (plate {:.2} mm); wind-up at {TABLE_1_LOAD} N.m {} (budget 0.30 deg); mass {:.1} g; first elastic mode {:.1} Hz; rigid-loop crossover {}",
        corner_text.join(", "),
        1e3 * thickness,
        wind_up.map_or("none (no shaft)".into(), |d| format!("{d:.2} deg")),
        1e3 * modal.total_mass(),
        first_mode_hz,
        crossover_hz.map_or("none".into(), |f| format!("{f:.1} Hz")),
    );
    Ok(Plausibility {
        deflection_per_thickness: worst,
        unit_step_deflection_per_thickness: unit_step,
        wind_up_deg: wind_up,
        first_mode_hz,
        crossover_hz,
        text,
    })
}

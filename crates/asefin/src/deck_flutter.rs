//! Flutter on the conditions of a Nastran deck's FLUTTER card (`[structure]` deck): for every
//! (density, Mach number) condition of asefin-nastran's [`FlutterCondition`] list, the
//! hinge-held flutter analysis at that fixed density (FlightSchedule::Fixed) with the
//! aerodynamics at that Mach number (the modes shared, the GAF computed per Mach) over the
//! condition's velocities. `asefin flutter` runs it when the model's deck has a FLUTTER card
//! and no velocity option is given.

use crate::analyses::flutter_on_schedule;
use crate::pipeline::{Pipeline, Result};
use asefin_analysis::{DampingConvention, FlightSchedule, FlutterAnalysis, FlutterMethod};
use asefin_nastran::fin::FlutterCondition;

/// The analysis of one deck condition.
#[derive(Debug, Clone)]
pub struct DeckFlutterPoint {
    /// The deck's condition (density [kg/m³], Mach number, velocities \[m/s\]).
    pub condition: FlutterCondition,
    /// The flutter analysis there.
    pub analysis: FlutterAnalysis,
}

/// The deck's flutter conditions of `pipeline`'s model (empty without a deck or FLUTTER card).
pub fn deck_conditions(pipeline: &Pipeline) -> &[FlutterCondition] {
    pipeline
        .model()
        .structure_model
        .plate_deck()
        .map_or(&[], |d| d.flutter.as_slice())
}

/// Flutter by `method` at every deck condition, damping in `damping`.
///
/// # Errors
/// The pipeline's and the analysis' errors (a condition's velocities must be > 0).
pub fn deck_flutter(
    pipeline: &Pipeline,
    method: FlutterMethod,
    damping: DampingConvention,
) -> Result<Vec<DeckFlutterPoint>> {
    let mut out = Vec::new();
    for c in deck_conditions(pipeline) {
        let at_mach = pipeline.at_mach(c.mach);
        let schedule = FlightSchedule::Fixed {
            density: c.density,
            mach: c.mach,
        };
        let analysis = flutter_on_schedule(&at_mach, method, &schedule, &c.velocities)?;
        let semichord = at_mach.reference_semichord_of_gaf()?;
        out.push(DeckFlutterPoint {
            condition: c.clone(),
            analysis: analysis.with_damping_convention(damping, Some(semichord)),
        });
    }
    Ok(out)
}

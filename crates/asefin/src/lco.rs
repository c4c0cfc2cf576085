//! Limit cycles of the fin with actuator nonlinearities (`asefin lco`): the model's plant and
//! `[nonlinearities]` handed to asefin-analysis' [`limit_cycles`], and the run in one sentence.

use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_analysis::FlightSchedule;
pub use asefin_analysis::limit_cycles::{
    LcoBranchPoint, LcoMarchPoint, LcoReport, LcoRequest, LcoTopology,
};
use asefin_analysis::limit_cycles::{LcoElements, LcoError, LcoPlant, limit_cycles};
use asefin_core::StateSpace;
use asefin_core::flight::FlightCondition;
use asefin_sim::MarchOutcome;

impl From<LcoError> for PipelineError {
    /// A limit-cycle analysis' error as the error of the stage that failed.
    fn from(e: LcoError) -> Self {
        match e {
            LcoError::Analysis(e) => Self::Analysis(e),
            LcoError::Actuator(e) => Self::Actuator(e),
            LcoError::Sim(e) => Self::Sim(e),
            LcoError::StateSpace(e) => Self::StateSpace(e),
            LcoError::Core(e) => Self::Core(e),
            e => Self::Inconsistent(e.to_string()),
        }
    }
}

/// The nonlinear elements of `[nonlinearities]` at the pipeline's model.
fn elements(pipeline: &Pipeline) -> Result<LcoElements> {
    let model = pipeline.model();
    let n = model.nonlinearities.unwrap_or_default();
    let k0 = model.shaft.as_ref().map_or(0.0, |s| s.torsional_stiffness);
    if n.freeplay_deg > 0.0 && k0 <= 0.0 {
        return Err(pipeline
            .model()
            .missing("shaft", "for freeplay in the hinge-shaft torsion")
            .into());
    }
    Ok(n.elements(k0))
}

/// The model's plant for `topology`: its aeroelastic model, its actuator for the servo
/// loops, the schedule at `[flight]`'s density and `[aero]`'s Mach number.
fn plant<'a>(
    pipeline: &'a Pipeline,
    topology: LcoTopology,
    actuator: &'a mut Option<asefin_actuator::ActuatorParameters>,
) -> Result<LcoPlant<'a>> {
    // The stages in the order a run meets them: the schedule, the aeroelastic model, the
    // actuator of a servo loop (the first failing one is the error reported).
    let schedule = FlightSchedule::fixed_in(pipeline.flight_atmosphere()?, pipeline.mach()?)?;
    let aeroelastic = pipeline.aeroelastic_model()?;
    if topology != LcoTopology::Locked {
        *actuator = Some(pipeline.actuator_parameters()?);
    }
    Ok(LcoPlant {
        aeroelastic,
        actuator: actuator.as_ref(),
        schedule,
    })
}

/// The linear loop of `topology` at `flight` (asefin-analysis' [`asefin_analysis::limit_cycles::lco_loop`]
/// on the model's plant).
///
/// # Errors
/// Failures of the model stages; missing `[actuator]`/`[controller]` for the servo loops.
pub fn lco_loop(
    pipeline: &Pipeline,
    topology: LcoTopology,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    let mut actuator = None;
    let plant = plant(pipeline, topology, &mut actuator)?;
    Ok(asefin_analysis::limit_cycles::lco_loop(
        &plant, topology, flight,
    )?)
}

/// The describing-function curve and the time marches of `request` on the model
/// (asefin-analysis' `limit_cycles`), with the run in one sentence.
///
/// # Errors
/// A missing `[shaft]` for freeplay, missing `[actuator]`/`[controller]` for the servo loops,
/// a bad velocity range, failures of the model stages, of the harmonic balance or of a march.
pub fn lco(pipeline: &Pipeline, request: &LcoRequest) -> Result<LcoReport> {
    if !(request.v_min > 0.0 && request.v_max > request.v_min && request.points >= 2) {
        return Err(PipelineError::Inconsistent(
            "--v-min must be > 0 and below --v-max, with at least 2 points".into(),
        ));
    }
    let elements = elements(pipeline)?;
    let mut actuator = None;
    let plant = plant(pipeline, request.topology, &mut actuator)?;
    let mut report = limit_cycles(&plant, &elements, request)?;
    report.verdict = verdict(&report, request.v_min, request.v_max);
    Ok(report)
}

/// The run in one sentence: the linear loop unstable at the lowest velocity, or the stable
/// cycles of the balance (velocity range and amplitudes), or none below linear flutter;
/// then what the time marches showed.
pub fn verdict(report: &LcoReport, v_min: f64, v_max: f64) -> String {
    let balance = if report.harmonics > 1 {
        "harmonic balance"
    } else {
        "describing function"
    };
    let first = if report.unstable_at_v_min {
        format!(
            "the linear loop is unstable already at --v-min = {v_min:.2} m/s: no freeplay \
                 cycle there is bounded by the freeplay alone"
        )
    } else {
        let stable: Vec<&LcoBranchPoint> = report.branches.iter().filter(|b| b.stable).collect();
        let range = |f: fn(&LcoBranchPoint) -> f64| {
            stable
                .iter()
                .map(|b| f(b))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, c), v| {
                    (a.min(v), c.max(v))
                })
        };
        let below = match report.flutter_velocity {
            Some(u) => format!("below linear flutter ({u:.2} m/s)"),
            None => format!(
                "from {v_min:.2} to {v_max:.2} m/s (no linear flutter below {:.2} m/s)",
                2.0 * v_max
            ),
        };
        if stable.is_empty() {
            format!("{balance}: no stable limit cycle {below}")
        } else {
            let (u0, u1) = range(|b| b.velocity);
            let (a0, a1) = range(|b| b.amplitude_deg);
            format!(
                "{balance}: stable limit cycles from {u0:.2} to {u1:.2} m/s with amplitudes \
                     {a0:.4}-{a1:.4} deg"
            )
        }
    };
    let count = |o: MarchOutcome| report.time_march.iter().filter(|m| m.outcome == o).count();
    let marches = [
        MarchOutcome::Sustained,
        MarchOutcome::Decayed,
        MarchOutcome::Diverged,
        MarchOutcome::Undetermined,
    ]
    .into_iter()
    .filter(|&o| count(o) > 0)
    .map(|o| format!("{} {}", count(o), o.name()))
    .collect::<Vec<_>>();
    if marches.is_empty() {
        first
    } else {
        format!("{first}; time marches: {}", marches.join(", "))
    }
}

//! Limit cycles of the fin with actuator nonlinearities (the analysis of `asefin lco`): the describing-function
//! amplitude–velocity curve with the stability of each branch, and time marches with the
//! nonlinear elements at a few velocities from a small and a large initial wind-up.
//!
//! The freeplay sits in the hinge-shaft torsion (the `[shaft]` spring k₀ between the
//! transmission output and the fin root): the aeroelastic state space gains the torque pair
//! `shaft_torque` across the shaft and the output `shaft_twist` (asefin-statespace), the
//! element feeds back w = k₀ r − T(r) (asefin-sim's `Freeplay`). Topologies:
//! - `locked`: the actuator held (ζ_c = 0), the hinge-held flutter model with the freeplay
//!   shaft: the describing function replaces the shaft stiffness by N(A);
//! - `aem1` / `aem2`: the servo loop closed around the fin (asefin-actuator), with the motor
//!   torque input for Coulomb friction and the speed limit (time march only; the harmonic
//!   balance is on the freeplay); with `power_limited`, the marches also have the actuator's
//!   voltage and current limits in the drive (asefin-sim's `NonlinearLoop::with_power_limits`
//!   on asefin-actuator's power-limited plant), which is what bounds AEM2.
//!
//! Amplitudes are of the fin-root rotation (half peak-to-peak in the march; for the
//! describing function the first-harmonic amplitude of the twist scaled by the linear ratio
//! |fin-root angle / twist| at the limit-cycle frequency).

//!
//! The caller gives the plant ([`LcoPlant`]: the aeroelastic model, the actuator, the flight
//! schedule) and the elements ([`LcoElements`]); the `asefin` facade reads both from the model
//! file and writes the report's sentence, tables and plot.

mod branches;
mod loops;
mod march;
mod section;

use crate::describing::HarmonicBalanceOptions;
use crate::{AnalysisError, FlightSchedule};
use asefin_actuator::ActuatorParameters;
use asefin_sim::{Freeplay, MarchOutcome, MotorFriction, SimOptions};
use asefin_statespace::AeroelasticModel;
use branches::{describing_branches, harmonic_branches, linear_flutter};
pub use loops::lco_loop;
use loops::limited_plant_at;
use march::march;
pub use section::NonlinearitiesSection;
use serde::{Deserialize, Serialize};

/// The fin a limit-cycle analysis flies: its aeroelastic model, the actuator of the servo
/// loops, and the flight schedule of the velocities (fixed density and Mach number).
#[derive(Debug, Clone, Copy)]
pub struct LcoPlant<'a> {
    /// The aeroelastic model (its state space gains the shaft-torque pair).
    pub aeroelastic: &'a AeroelasticModel,
    /// The actuator, transmission, controller and limits of AEM1/AEM2 (`None`: the locked
    /// loop only).
    pub actuator: Option<&'a ActuatorParameters>,
    /// The flight condition of each velocity.
    pub schedule: FlightSchedule,
}

impl LcoPlant<'_> {
    /// The actuator of the servo loops.
    fn servo(&self) -> Result<&ActuatorParameters> {
        self.actuator.ok_or_else(|| {
            LcoError::Request(
                "the servo loops (aem1, aem2) need the actuator and its controller".into(),
            )
        })
    }
}

/// The nonlinear elements and the marches' options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LcoElements {
    /// The freeplay in the hinge-shaft torsion.
    pub freeplay: Freeplay,
    /// Coulomb friction and the speed limit at the motor (servo loops only).
    pub friction: Option<MotorFriction>,
    /// Duration and step of the first march (lengthened until decided).
    pub march: SimOptions,
}

/// Errors of a limit-cycle analysis, by the stage that failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LcoError {
    /// A bad request (velocity range) or a loop that cannot be built as asked.
    #[error("{0}")]
    Request(String),
    /// The harmonic balance, the flight schedule or an eigenvalue verdict.
    #[error("analysis: {0}")]
    Analysis(#[from] AnalysisError),
    /// The servo loop's assembly.
    #[error("actuator: {0}")]
    Actuator(#[from] asefin_actuator::ActuatorError),
    /// A time march.
    #[error("simulation: {0}")]
    Sim(#[from] asefin_sim::SimError),
    /// The aeroelastic state space or its frequency response.
    #[error("state space: {0}")]
    StateSpace(#[from] asefin_statespace::StateSpaceError),
    /// Linear algebra or the flight condition.
    #[error(transparent)]
    Core(#[from] asefin_core::CoreError),
}

/// Result with [`LcoError`].
pub type Result<T> = std::result::Result<T, LcoError>;

/// Which loop the limit cycles are computed for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LcoTopology {
    /// Actuator locked: the hinge-held fin with the freeplay shaft.
    Locked,
    /// Servo loop AEM1 (transmission output fed back).
    Aem1,
    /// Servo loop AEM2 (fin-root angle fed back).
    Aem2,
}

impl LcoTopology {
    /// `locked`, `aem1` or `aem2` (case-insensitive).
    pub fn from_name(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "locked" => Some(Self::Locked),
            "aem1" => Some(Self::Aem1),
            "aem2" => Some(Self::Aem2),
            _ => None,
        }
    }

    /// The name used in the JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Locked => "locked",
            Self::Aem1 => "aem1",
            Self::Aem2 => "aem2",
        }
    }
}

/// A describing-function limit cycle at one velocity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LcoBranchPoint {
    /// Velocity U \[m/s\].
    pub velocity: f64,
    /// Fin-root rotation amplitude \[deg\].
    pub amplitude_deg: f64,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// The branch is stable.
    pub stable: bool,
}

/// A time-march result at one velocity and initial condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LcoMarchPoint {
    /// Velocity U \[m/s\].
    pub velocity: f64,
    /// Initial wind-up of the shaft \[deg\] (1.5 and 10 × (δ + |preload|)).
    pub initial_twist_deg: f64,
    /// What the march shows: `sustained`, `decayed`, `diverged` or `undetermined`
    /// (asefin-sim's [`MarchOutcome`]).
    pub outcome: MarchOutcome,
    /// Fin-root rotation, half peak-to-peak of the last cycle \[deg\]: 0 when decayed, `null`
    /// when diverged (a number past the divergence bound means nothing).
    pub amplitude_deg: Option<f64>,
    /// Frequency \[Hz\] (0 without oscillation).
    pub frequency_hz: f64,
    /// The oscillation holds its amplitude over the analysed tail (`outcome` = `sustained`).
    pub sustained: bool,
    /// Length of the march that decided \[s\] (lengthened from `march_duration` until the
    /// outcome was decided, or to the cap).
    pub duration: f64,
    /// Why the outcome is `undetermined`, or where a divergence showed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

/// The result of [`limit_cycles`] (the JSON of `asefin lco`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LcoReport {
    /// `locked`, `aem1` or `aem2`.
    pub topology: String,
    /// δ \[deg\].
    pub freeplay_deg: f64,
    /// N, the harmonics of the balance (1: the describing function).
    pub harmonics: usize,
    /// Describing-function (N = 1) or multi-harmonic solutions, by velocity.
    pub branches: Vec<LcoBranchPoint>,
    /// Time marches (small then large initial wind-up at each march velocity).
    pub time_march: Vec<LcoMarchPoint>,
    /// Linear flutter speed of the same loop (contact stiffness everywhere) \[m/s\], when found
    /// below 2 × the highest velocity (not in the JSON); `v_min` when the loop is already
    /// unstable there (see `unstable_at_v_min`).
    #[serde(skip)]
    pub flutter_velocity: Option<f64>,
    /// The linear loop is unstable at the lowest velocity already (AEM2 on the reference fin:
    /// the servo loop itself, without a stabilizing nonlinearity no limit cycle; not in the
    /// JSON).
    #[serde(skip)]
    pub unstable_at_v_min: bool,
    /// With N > 1 harmonics: the fold of the harmonic-balance branch (its lowest velocity,
    /// where its stable and unstable cycles meet) \[m/s\] (not in the JSON).
    #[serde(skip)]
    pub fold_velocity: Option<f64>,
    /// The run in one sentence (written by the caller: the `asefin` facade's report).
    #[serde(default)]
    pub verdict: String,
}

/// What [`limit_cycles`] computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LcoRequest {
    /// The loop.
    pub topology: LcoTopology,
    /// Lowest velocity \[m/s\].
    pub v_min: f64,
    /// Highest velocity \[m/s\].
    pub v_max: f64,
    /// Velocities of the describing-function curve.
    pub points: usize,
    /// Velocities of the time marches (evenly spaced, ends included; 0 = none).
    pub march_points: usize,
    /// March the servo loops with the actuator's power limits (`[actuator]` `voltage_limit`,
    /// `current_limit`) in the drive, together with the nonlinear elements (the
    /// describing-function curve stays on the linear drive; ignored for `locked`).
    pub power_limited: bool,
    /// N, the harmonics of the balance: 1 = the describing function; N > 1 = the
    /// multi-harmonic balance followed in amplitude, its cycles' stability from the fold rule
    /// and the Floquet multipliers of the march (asefin-analysis `describing::multi`,
    /// `describing::floquet`).
    pub harmonics: usize,
}

/// The describing-function curve and the time marches of `request` for `plant` with the
/// nonlinear `elements` (module docs); the report's `verdict` is left empty for the caller.
///
/// # Errors
/// A bad velocity range, a servo loop of a plant without an actuator, failures of the loops'
/// assembly, of the harmonic balance or of a march.
pub fn limit_cycles(
    plant: &LcoPlant<'_>,
    elements: &LcoElements,
    request: &LcoRequest,
) -> Result<LcoReport> {
    let bad = |what: &str| LcoError::Request(what.to_string());
    if !(request.v_min > 0.0 && request.v_max > request.v_min && request.points >= 2) {
        return Err(bad(
            "--v-min must be > 0 and below --v-max, with at least 2 points",
        ));
    }
    let (fp, friction, sim_options) = (elements.freeplay, elements.friction, &elements.march);
    let schedule = &plant.schedule;
    let velocities: Vec<f64> = (0..request.points)
        .map(|i| {
            request.v_min + (request.v_max - request.v_min) * i as f64 / (request.points - 1) as f64
        })
        .collect();
    let hb = HarmonicBalanceOptions::default();
    let (branches, fold_velocity) = if request.harmonics <= 1 {
        (
            describing_branches(plant, request.topology, schedule, fp, &velocities, &hb)?,
            None,
        )
    } else {
        harmonic_branches(plant, request, schedule, fp, &velocities, &hb)?
    };
    let flutter_velocity = linear_flutter(plant, request, schedule, fp)?;
    let mut time_march = Vec::new();
    for k in 0..request.march_points {
        let u = if request.march_points == 1 {
            request.v_max
        } else {
            request.v_min
                + (request.v_max - request.v_min) * k as f64 / (request.march_points - 1) as f64
        };
        let flight = schedule.at_velocity(u)?;
        let limited = request.power_limited && request.topology != LcoTopology::Locked;
        let (sys, drive) = if limited {
            let limits = plant.servo()?.limits;
            (
                limited_plant_at(plant, request.topology, &flight)?,
                Some(limits),
            )
        } else {
            (lco_loop(plant, request.topology, &flight)?, None)
        };
        for start in [1.5, 10.0] {
            time_march.push(march(
                &sys,
                request.topology,
                (fp, friction, drive),
                start,
                u,
                sim_options,
            )?);
        }
    }
    Ok(LcoReport {
        topology: request.topology.name().into(),
        freeplay_deg: fp.half_gap.to_degrees(),
        harmonics: request.harmonics.max(1),
        branches,
        time_march,
        unstable_at_v_min: flutter_velocity == Some(request.v_min),
        fold_velocity,
        flutter_velocity,
        verdict: String::new(),
    })
}

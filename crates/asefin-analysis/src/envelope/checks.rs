//! The requirements of an envelope clearance and their checks at one grid point: each
//! [`PointCheck`] holds what was measured, what was required, the verdict and why, and a
//! normalized margin (measured − required)/|required| by which the governing requirement of a
//! point and of the envelope is chosen.
//!
//! The requirements ([`ClearanceRequirements`], MIL-A-8870C style defaults): the flutter
//! margin U_f/U − 1 (= EAS_f/EAS − 1 at the point) against the constant-Mach EAS margin, the
//! least damping −g up to the flight speed, the |gain| and |phase| margins of a stable closed
//! loop, and the actuator's demand of the commanded deflection's steady hinge moment (within
//! the stall torque, and Table 1's fin speed under that load).

use asefin_actuator::requirements::{ActuatorDemand, Requirements};
use serde::{Deserialize, Serialize};

/// The clearance rules (`[envelope.requirements]` of a model file; MIL-A-8870C style defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ClearanceRequirements {
    /// Required margin of the flutter equivalent airspeed over the limit speed at constant
    /// Mach [-] (0.15 = 15 %).
    pub eas_margin_constant_mach: f64,
    /// Required margin of the flutter equivalent airspeed over the limit speed at constant
    /// altitude [-].
    pub eas_margin_constant_altitude: f64,
    /// Least damping −g of every elastic mode at every speed up to the limit speed [-]
    /// (g = 2 Re λ/|λ|, positive unstable; 0.03 = the standard's g ≥ 0.03).
    pub min_damping: f64,
    /// Least gain margin of the AEM1 and AEM2 loops \[dB\].
    pub gain_margin_db: f64,
    /// Least phase margin of the AEM1 and AEM2 loops \[deg\].
    pub phase_margin_deg: f64,
    /// The commanded deflection whose steady hinge moment the actuator must hold at every
    /// point \[deg\] (default 15°, Table 1's largest step).
    pub command_deg: f64,
}

impl Default for ClearanceRequirements {
    fn default() -> Self {
        Self {
            eas_margin_constant_mach: 0.15,
            eas_margin_constant_altitude: 0.15,
            min_damping: 0.03,
            gain_margin_db: 6.0,
            phase_margin_deg: 45.0,
            command_deg: 15.0,
        }
    }
}

/// A loop model the envelope checks at every point (`[envelope] topologies`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EnvelopeTopology {
    /// The fin with its hinge held (ζ_c = 0): the classical flutter model (Nastran SOL 145).
    Locked,
    /// The servo loop closed on the transmission output (FWTF2).
    Aem1,
    /// The servo loop closed on the fin-root angle (FWTF3).
    Aem2,
}

impl EnvelopeTopology {
    /// The label in tables and figures: `locked`, `AEM1`, `AEM2`.
    pub fn label(self) -> &'static str {
        match self {
            Self::Locked => "locked",
            Self::Aem1 => "AEM1",
            Self::Aem2 => "AEM2",
        }
    }
}

/// How the envelope's controller is chosen (`[envelope] gain_schedule`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GainSchedule {
    /// One controller everywhere: the given gains, or the design at `[flight]` (the default).
    #[default]
    Fixed,
    /// Designed gains re-designed at every point (on the rigid fin at that point): a point
    /// whose design fails is a failed cell with the reason.
    PerPoint,
}

/// Gain and phase margins of one closed loop at a point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoopMargin {
    /// Gain margin \[dB\] (`None`: no phase crossover).
    pub gain_margin_db: Option<f64>,
    /// Phase margin \[deg\] (`None`: no gain crossover).
    pub phase_margin_deg: Option<f64>,
    /// All closed-loop eigenvalues in the left half plane.
    pub stable: bool,
    /// Stable and both margins at least the requirement (a missing crossover passes).
    pub passed: bool,
    /// The closed loop's lowest flutter speed on the point's sweep \[m/s\] (`None`: none up to
    /// its end).
    pub flutter_velocity: Option<f64>,
    /// The closed loop's least damping −g of its oscillatory roots up to the flight speed [-].
    pub least_damping: Option<f64>,
    /// The closed loop is unstable at the sweep's first velocity already.
    pub unstable_from_start: bool,
}

/// A requirement checked at an envelope point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Requirement {
    /// U_f/U − 1 (= EAS_f/EAS − 1 at the point) at least the constant-Mach EAS margin.
    FlutterMargin,
    /// Least damping −g up to the flight speed at least `min_damping`.
    Damping,
    /// |gain margin| at least `gain_margin_db`, the closed loop stable.
    GainMargin,
    /// |phase margin| at least `phase_margin_deg`, the closed loop stable.
    PhaseMargin,
    /// A gain-scheduled point's PD design succeeded.
    ControllerDesign,
    /// The commanded deflection's steady hinge moment within the actuator's stall torque.
    HingeMoment,
    /// The fin speed at that hinge moment (torque–speed line at the voltage limit) at least
    /// Table 1's 300 °/s.
    RateUnderLoad,
}

impl Requirement {
    /// The requirement in words, as tables print it.
    pub fn label(self) -> &'static str {
        match self {
            Self::FlutterMargin => "flutter margin",
            Self::Damping => "damping",
            Self::GainMargin => "gain margin",
            Self::PhaseMargin => "phase margin",
            Self::ControllerDesign => "controller design",
            Self::HingeMoment => "hinge moment",
            Self::RateUnderLoad => "rate under load",
        }
    }

    /// The family a margin map colours by: `flutter`, `damping`, `loop margin`, `actuator`.
    pub fn family(self) -> &'static str {
        match self {
            Self::FlutterMargin => "flutter",
            Self::Damping => "damping",
            Self::GainMargin | Self::PhaseMargin | Self::ControllerDesign => "loop margin",
            Self::HingeMoment | Self::RateUnderLoad => "actuator",
        }
    }
}

/// Largest magnitude of a normalized margin (a requirement met without a crossover to
/// measure is +10; an unstable closed loop lies below −10, see [`margin_checks`]).
const MARGIN_CAP: f64 = 10.0;

/// The normalized margin (measured − required)/|required| (by 1 for a zero requirement),
/// clamped to ±[`MARGIN_CAP`]; a value that is not a number is −[`MARGIN_CAP`] (it fails).
fn normalized_margin(measured: f64, required: f64) -> f64 {
    let scale = if required != 0.0 { required.abs() } else { 1.0 };
    let m = (measured - required) / scale;
    if m.is_nan() {
        -MARGIN_CAP
    } else {
        m.clamp(-MARGIN_CAP, MARGIN_CAP)
    }
}

/// One requirement at one point: what was measured, what was required, the verdict and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointCheck {
    /// The loop model (`locked`, `AEM1`, `AEM2`) or `actuator`.
    pub topology: &'static str,
    /// The requirement.
    pub requirement: Requirement,
    /// The measured value in `unit` (`None`: nothing to measure, e.g. no phase crossover, or
    /// a failed design).
    pub measured: Option<f64>,
    /// The required value in `unit` (at least, or at most for the hinge moment).
    pub required: f64,
    /// Unit of `measured` and `required` (`%`, `-`, `dB`, `deg`, `N.m`, `deg/s`).
    pub unit: &'static str,
    /// Distance to the requirement as a fraction of it, (measured − required)/|required|
    /// clamped to ±10 (< 0: failed; an unstable closed loop below −10, ordered by its signed
    /// margin) [-]: the quantity the governing requirement and the worst point are chosen by.
    pub margin: f64,
    /// The verdict.
    pub passed: bool,
    /// Why, when the number alone does not say: a bound not reached in the sweep, an unstable
    /// closed loop, a failed design.
    pub note: Option<String>,
    /// `measured` is a lower bound (no flutter up to the sweep's end), not a value.
    pub lower_bound: bool,
    /// `measured` is an upper bound (the loop is unstable from the sweep's first velocity).
    pub upper_bound: bool,
}

impl PointCheck {
    fn at_least(
        topology: &'static str,
        requirement: Requirement,
        measured: f64,
        required: f64,
        unit: &'static str,
    ) -> Self {
        let margin = normalized_margin(measured, required);
        Self {
            topology,
            requirement,
            measured: Some(measured),
            required,
            unit,
            margin,
            passed: measured >= required,
            note: None,
            lower_bound: false,
            upper_bound: false,
        }
    }

    /// The failed check of a gain-scheduled point whose PD design failed, with the reason.
    pub fn design_failed(topology: &'static str, reason: &dyn std::fmt::Display) -> Self {
        Self {
            topology,
            requirement: Requirement::ControllerDesign,
            measured: None,
            required: 0.0,
            unit: "-",
            margin: -1.0,
            passed: false,
            note: Some(format!("the PD design at this point failed: {reason}")),
            lower_bound: false,
            upper_bound: false,
        }
    }

    fn with_note(mut self, note: impl Into<String>) -> Self {
        self.note = Some(note.into());
        self
    }
}

/// The flutter-margin and damping checks of one loop model at a point flying at `velocity`.
pub fn flutter_checks(
    topology: &'static str,
    (flutter_velocity, unstable_from_start): (Option<f64>, Option<f64>),
    least_damping: Option<f64>,
    (velocity, sweep_end): (f64, f64),
    requirements: &ClearanceRequirements,
) -> Vec<PointCheck> {
    let r = requirements;
    let required = 100.0 * r.eas_margin_constant_mach;
    let flutter = match (unstable_from_start, flutter_velocity) {
        (Some(first), _) => PointCheck {
            upper_bound: true,
            ..PointCheck::at_least(
                topology,
                Requirement::FlutterMargin,
                100.0 * (first / velocity - 1.0),
                required,
                "%",
            )
        }
        .with_note(format!(
            "unstable from the sweep's first velocity ({first:.1} m/s): the margin is at most this"
        )),
        (None, Some(u)) => PointCheck::at_least(
            topology,
            Requirement::FlutterMargin,
            100.0 * (u / velocity - 1.0),
            required,
            "%",
        ),
        (None, None) => {
            let bound = 100.0 * (sweep_end / velocity - 1.0);
            PointCheck {
                lower_bound: true,
                ..PointCheck::at_least(topology, Requirement::FlutterMargin, bound, required, "%")
            }
            .with_note(format!("not reached in the sweep (>= {bound:.1} %)"))
        }
    };
    let damping = match least_damping {
        Some(d) => PointCheck::at_least(topology, Requirement::Damping, d, r.min_damping, "-"),
        None => PointCheck {
            measured: None,
            margin: MARGIN_CAP,
            passed: true,
            ..PointCheck::at_least(topology, Requirement::Damping, 0.0, r.min_damping, "-")
        }
        .with_note("no oscillatory root up to the flight speed"),
    };
    vec![flutter, damping]
}

/// The gain- and phase-margin checks of a closed loop.
pub fn margin_checks(
    topology: &'static str,
    l: &LoopMargin,
    requirements: &ClearanceRequirements,
) -> Vec<PointCheck> {
    let r = requirements;
    let one = |requirement, value: Option<f64>, required: f64, unit| {
        let mut c = match value {
            Some(v) => PointCheck::at_least(topology, requirement, v.abs(), required, unit),
            None => PointCheck {
                measured: None,
                margin: MARGIN_CAP,
                passed: true,
                ..PointCheck::at_least(topology, requirement, 0.0, required, unit)
            }
            .with_note("no crossover"),
        };
        c.measured = value;
        if !l.stable {
            // An unstable closed loop at the flight speed is the worst failure there is: it
            // governs the point, below every stable failure, ordered among unstable loops by
            // its signed margin (a more negative gain margin is worse).
            c.passed = false;
            let signed = value.map_or(-MARGIN_CAP, |v| normalized_margin(v, required));
            c.margin = -MARGIN_CAP - 1.0 + signed.min(0.0);
            c.note = Some("the closed loop is unstable at the flight speed".into());
        }
        c
    };
    vec![
        one(
            Requirement::GainMargin,
            l.gain_margin_db,
            r.gain_margin_db,
            "dB",
        ),
        one(
            Requirement::PhaseMargin,
            l.phase_margin_deg,
            r.phase_margin_deg,
            "deg",
        ),
    ]
}

/// The actuator checks of a demand: hinge moment within the stall torque, rate under load.
pub fn actuator_checks(d: &ActuatorDemand, command_deg: f64) -> Vec<PointCheck> {
    let moment = PointCheck {
        topology: "actuator",
        requirement: Requirement::HingeMoment,
        measured: Some(d.hinge_moment),
        required: d.stall_torque,
        unit: "N.m",
        margin: -normalized_margin(d.hinge_moment, d.stall_torque),
        passed: d.hinge_moment <= d.stall_torque,
        note: Some(format!(
            "steady hinge moment of the {command_deg}° command against the stall torque at the fin"
        )),
        lower_bound: false,
        upper_bound: false,
    };
    let required = Requirements::table_1()
        .min_fin_speed_at_max_load
        .to_degrees();
    let rate = PointCheck::at_least(
        "actuator",
        Requirement::RateUnderLoad,
        d.fin_speed.to_degrees(),
        required,
        "deg/s",
    )
    .with_note("fin speed at the voltage limit against that hinge moment (Table 1: 300 deg/s)");
    vec![moment, rate]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The normalized margin: (m − r)/|r|, by 1 for r = 0, clamped to ±10, a NaN failing at −10
    /// (a NaN ordered by `total_cmp` would sort last and let a passing check govern).
    #[test]
    fn normalized_margins_are_bounded_and_a_nan_fails() {
        assert_eq!(normalized_margin(0.0285, 0.03), (0.0285 - 0.03) / 0.03);
        assert_eq!(normalized_margin(-0.09, 0.0), -0.09);
        assert_eq!(normalized_margin(-1e9, 0.03), -MARGIN_CAP);
        assert_eq!(normalized_margin(1e9, 0.03), MARGIN_CAP);
        assert_eq!(normalized_margin(f64::NAN, 6.0), -MARGIN_CAP);
        let nan = PointCheck::at_least("AEM1", Requirement::GainMargin, f64::NAN, 6.0, "dB");
        assert!(!nan.passed && nan.margin == -MARGIN_CAP);
    }
}

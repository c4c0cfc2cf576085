//! The analyses at one grid point (M, h) of the envelope: the flutter sweep of the hinge-held
//! fin, the least damping up to the flight speed, and, inside the flight envelope, every loop
//! model of `[envelope] topologies` — for AEM1/AEM2 the closed loop's own flutter speed and
//! least damping (eigenvalues of the closed loop along the same sweep) and its gain and phase
//! margins at the flight speed — and the actuator's demand of the commanded deflection's
//! steady hinge moment k_a·θ_cmd (k_a = q·Re Q_cc(0)), each as a [`PointCheck`] against its
//! requirement with the reason of its verdict.

use super::geometry::{atmosphere, dynamic_pressure, equivalent_airspeed};
use super::margins::GridFlutter;
use crate::model::{EnvelopeSection, EnvelopeTopology, GainSchedule};
use crate::pipeline::{Pipeline, Result};
use asefin_actuator::ActuatorParameters;
use asefin_actuator::requirements::{ActuatorDemand, Requirements, actuator_demand};
use asefin_actuator::topology::Topology;
use asefin_analysis::{
    FirstCrossingOptions, FlightSchedule, FlutterMethod, MarginOptions, first_crossing_scan,
    loop_margins,
};
use asefin_core::flight::FlightCondition;
use serde::Serialize;
use std::time::Instant;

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

    fn with_note(mut self, note: impl Into<String>) -> Self {
        self.note = Some(note.into());
        self
    }
}

/// One grid point of the envelope.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvelopePoint {
    /// Mach [-] (of the flight and of the aerodynamics).
    pub mach: f64,
    /// Altitude \[m\].
    pub altitude: f64,
    /// ISA density [kg/m³].
    pub density: f64,
    /// Flight speed M·a(h) \[m/s\].
    pub velocity: f64,
    /// Flight dynamic pressure \[Pa\].
    pub dynamic_pressure: f64,
    /// Flight equivalent airspeed \[m/s\].
    pub equivalent_airspeed: f64,
    /// Inside the vehicle's flight envelope.
    pub inside_envelope: bool,
    /// Lowest flutter speed at fixed aerodynamic Mach and this density \[m/s\] (`None`: none
    /// up to `sweep_end`).
    pub flutter_velocity: Option<f64>,
    /// Its dynamic pressure ½ρU_f² \[Pa\].
    pub flutter_dynamic_pressure: Option<f64>,
    /// Its equivalent airspeed \[m/s\].
    pub flutter_equivalent_airspeed: Option<f64>,
    /// Its frequency \[Hz\].
    pub flutter_frequency_hz: Option<f64>,
    /// The fluttering branch.
    pub flutter_mode: Option<String>,
    /// Highest velocity of the sweep \[m/s\].
    pub sweep_end: f64,
    /// U_f/U (the sweep's end over U without flutter: a lower bound) [-].
    pub speed_ratio: f64,
    /// Least damping −g of the elastic modes at velocities up to the flight speed [-]
    /// (positive = damped; g = 2 Re λ/|λ|).
    pub min_damping: Option<f64>,
    /// AEM1 margins at the flight speed (inside the envelope, with an actuator).
    pub aem1: Option<LoopMargin>,
    /// AEM2 margins at the flight speed.
    pub aem2: Option<LoopMargin>,
    /// The actuator's demand of the commanded deflection's steady hinge moment (with an
    /// `[actuator]`).
    pub actuator: Option<ActuatorDemand>,
    /// Every requirement checked at the point (inside the flight envelope).
    pub checks: Vec<PointCheck>,
    /// Index into `checks` of the governing requirement: the smallest margin (the worst
    /// failure, or the nearest to failing).
    pub governing: Option<usize>,
    /// Whether the point was analysed: `false` in the transonic band without a method (its
    /// flutter fields are empty, its speed ratio NaN, and the envelope is not cleared there).
    pub analysed: bool,
}

impl EnvelopePoint {
    /// What the margins need of this point.
    pub fn grid_flutter(&self) -> GridFlutter {
        GridFlutter {
            mach: self.mach,
            altitude: self.altitude,
            flutter_velocity: self.flutter_velocity,
            sweep_end: self.sweep_end,
            analysed: self.analysed,
        }
    }

    /// A grid point of the transonic band left not analysed: the flight condition only.
    pub(super) fn not_analysed(request: &PointRequest<'_>) -> Self {
        let (mach, altitude) = (request.mach, request.altitude);
        let atm = atmosphere(altitude);
        EnvelopePoint {
            mach,
            altitude,
            density: atm.density,
            velocity: mach * atm.speed_of_sound,
            dynamic_pressure: dynamic_pressure(mach, altitude),
            equivalent_airspeed: equivalent_airspeed(mach, altitude),
            inside_envelope: request.inside,
            flutter_velocity: None,
            flutter_dynamic_pressure: None,
            flutter_equivalent_airspeed: None,
            flutter_frequency_hz: None,
            flutter_mode: None,
            sweep_end: 0.0,
            speed_ratio: f64::NAN,
            min_damping: None,
            aem1: None,
            aem2: None,
            actuator: None,
            checks: Vec::new(),
            governing: None,
            analysed: false,
        }
    }
}

/// What to compute at one point.
pub(super) struct PointRequest<'a> {
    /// The `[envelope]` section (sweep and requirements).
    pub section: &'a EnvelopeSection,
    /// State space or p-k.
    pub method: FlutterMethod,
    /// Grid Mach [-].
    pub mach: f64,
    /// Grid altitude \[m\].
    pub altitude: f64,
    /// Inside the flight envelope (damping and loop margins are checked there).
    pub inside: bool,
    /// Compute the AEM1/AEM2 margins.
    pub loops: bool,
    /// The loop models checked.
    pub topologies: &'a [EnvelopeTopology],
}

/// The sweep of a point flying at `flight_speed` \[m/s\]: `velocity_points` even steps up to
/// `speed_factor`·U, with U itself inserted (the damping requirement is read there).
pub(super) fn sweep_velocities(section: &EnvelopeSection, flight_speed: f64) -> Vec<f64> {
    let n = section.velocity_points;
    let end = section.speed_factor * flight_speed;
    let mut v: Vec<f64> = (1..=n).map(|k| end * k as f64 / n as f64).collect();
    if !v.iter().any(|&x| (x / flight_speed - 1.0).abs() < 1e-9) {
        v.push(flight_speed);
        v.sort_by(f64::total_cmp);
    }
    v
}

/// The closed loop of `topology` flown with `params` at the point: margins at the flight speed,
/// and its own flutter speed and least damping along the point's sweep.
fn loop_margin(
    pipeline: &Pipeline,
    params: &ActuatorParameters,
    topology: Topology,
    flight: &FlightCondition,
    aero: &asefin_core::StateSpace,
    sweep: (&FlightSchedule, &[f64]),
    section: &EnvelopeSection,
) -> Result<LoopMargin> {
    let lp = pipeline.topology_flown_with(params, topology, flight, Some(aero))?;
    // 60 points per decade: the crossovers are refined by root finding, the grid only brackets
    // them (the default 200 costs 3× for the same margins).
    let options = MarginOptions {
        points_per_decade: 60,
        ..MarginOptions::default()
    };
    let s = loop_margins(&lp.forward_path, &options)?;
    let (gm, pm) = (s.margins.gain_margin_db, s.margins.phase_margin_deg);
    let r = section.requirements;
    let (schedule, velocities) = sweep;
    let closed = |f: &FlightCondition| -> Result<asefin_core::Mat<f64>> {
        pipeline.closed_loop_matrix_flown_with(params, topology, f)
    };
    let scan = first_crossing_scan(
        closed,
        schedule,
        velocities,
        flight.velocity,
        &FirstCrossingOptions::default(),
    )?;
    Ok(LoopMargin {
        gain_margin_db: gm,
        phase_margin_deg: pm,
        stable: s.stable,
        passed: s.stable
            && gm.is_none_or(|g| g.abs() >= r.gain_margin_db)
            && pm.is_none_or(|p| p.abs() >= r.phase_margin_deg),
        flutter_velocity: scan.crossing.map(|c| c.velocity),
        least_damping: scan.least_damping,
        unstable_from_start: scan.unstable_from_start,
    })
}

/// The flutter-margin and damping checks of one loop model at a point flying at `velocity`.
fn flutter_checks(
    topology: &'static str,
    (flutter_velocity, unstable_from_start): (Option<f64>, Option<f64>),
    least_damping: Option<f64>,
    (velocity, sweep_end): (f64, f64),
    section: &EnvelopeSection,
) -> Vec<PointCheck> {
    let r = section.requirements;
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
fn margin_checks(
    topology: &'static str,
    l: &LoopMargin,
    section: &EnvelopeSection,
) -> Vec<PointCheck> {
    let r = section.requirements;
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
fn actuator_checks(d: &ActuatorDemand, command_deg: f64) -> Vec<PointCheck> {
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

/// The actuator's demand of the commanded deflection's steady hinge moment k_a·θ_cmd at
/// `flight` (k_a of this Mach's rigid fin), its checks appended to `checks`.
fn command_demand(
    pipeline: &Pipeline,
    params: &ActuatorParameters,
    flight: &FlightCondition,
    section: &EnvelopeSection,
    checks: &mut Vec<PointCheck>,
) -> Result<ActuatorDemand> {
    let rigid = pipeline.rigid_fin_at(flight)?;
    let command = section.requirements.command_deg;
    let demand = actuator_demand(params, rigid.steady_hinge_stiffness * command.to_radians())?;
    checks.extend(actuator_checks(&demand, command));
    Ok(demand)
}

/// Whether `e` is a PD design that could not meet its spec (a failed cell), not an error of
/// the analysis.
fn is_design_failure(e: &crate::pipeline::PipelineError) -> bool {
    matches!(
        e,
        crate::pipeline::PipelineError::Actuator(
            asefin_actuator::ActuatorError::DesignFailed { .. }
        )
    )
}

/// The point's analyses and their times \[s\] (flutter, loop margins).
pub(super) fn analyse_point(
    pipeline: &Pipeline,
    request: &PointRequest<'_>,
) -> Result<(EnvelopePoint, f64, f64)> {
    let (mach, altitude) = (request.mach, request.altitude);
    let atm = atmosphere(altitude);
    let velocity = mach * atm.speed_of_sound;
    let t0 = Instant::now();
    let velocities = sweep_velocities(request.section, velocity);
    let sweep_end = velocities.last().copied().unwrap_or(velocity);
    // Only the lowest crossing and the damping up to the flight speed are read here: the sweep
    // stops after the first onset beyond the flight speed (the worst point's plots sweep again).
    let analysis = crate::analyses::lowest_flutter_at_altitude(
        pipeline,
        request.method,
        altitude,
        &velocities,
        velocity,
    )?;
    let first = analysis
        .report
        .flutter
        .iter()
        .min_by(|a, b| a.velocity.total_cmp(&b.velocity));
    let min_damping = analysis
        .branches
        .iter()
        .flat_map(|b| b.points.iter())
        .filter(|p| p.velocity <= velocity * (1.0 + 1e-9))
        .map(|p| -p.damping)
        .reduce(f64::min);
    let flutter_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let (mut aem1, mut aem2) = (None, None);
    let mut checks = Vec::new();
    let mut actuator = None;
    let flown = (velocity, sweep_end);
    if request.inside {
        let flight = FlightCondition::from_atmosphere_velocity(&atm, velocity)?;
        let section = request.section;
        if request.topologies.contains(&EnvelopeTopology::Locked) {
            // The locked fin's sweep tracks its branches from the first velocity: a branch
            // unstable there has no onset; without a later one, the margin is bounded there.
            let v0 = velocities.first().copied().unwrap_or(velocity);
            let unstable_at_start = analysis
                .branches
                .iter()
                .flat_map(|b| b.points.iter())
                .any(|p| p.velocity == v0 && p.damping > 1e-9);
            checks.extend(flutter_checks(
                "locked",
                (
                    first.map(|c| c.velocity),
                    (unstable_at_start && first.is_none()).then_some(v0),
                ),
                min_damping,
                flown,
                section,
            ));
        }
        let design = if !request.loops {
            None
        } else if section.gain_schedule == GainSchedule::PerPoint {
            Some(pipeline.actuator_designed_at(&flight))
        } else {
            Some(pipeline.actuator_parameters())
        };
        match design {
            Some(Ok(params)) => {
                let aero = pipeline.aeroelastic_at(&flight)?;
                let schedule = FlightSchedule::fixed_in(atm, mach)?;
                for (t, topology) in [
                    (EnvelopeTopology::Aem1, Topology::Aem1),
                    (EnvelopeTopology::Aem2, Topology::Aem2),
                ] {
                    if !request.topologies.contains(&t) {
                        continue;
                    }
                    let l = loop_margin(
                        pipeline,
                        &params,
                        topology,
                        &flight,
                        &aero,
                        (&schedule, &velocities),
                        section,
                    )?;
                    let first_velocity = velocities.first().copied().unwrap_or(velocity);
                    checks.extend(flutter_checks(
                        t.label(),
                        (
                            l.flutter_velocity,
                            l.unstable_from_start.then_some(first_velocity),
                        ),
                        l.least_damping,
                        flown,
                        section,
                    ));
                    checks.extend(margin_checks(t.label(), &l, section));
                    match t {
                        EnvelopeTopology::Aem1 => aem1 = Some(l),
                        _ => aem2 = Some(l),
                    }
                }
                actuator = Some(command_demand(
                    pipeline,
                    &params,
                    &flight,
                    section,
                    &mut checks,
                )?);
            }
            Some(Err(e)) if is_design_failure(&e) => {
                for t in request
                    .topologies
                    .iter()
                    .filter(|t| **t != EnvelopeTopology::Locked)
                {
                    checks.push(PointCheck {
                        topology: t.label(),
                        requirement: Requirement::ControllerDesign,
                        measured: None,
                        required: 0.0,
                        unit: "-",
                        margin: -1.0,
                        passed: false,
                        note: Some(format!("the PD design at this point failed: {e}")),
                        lower_bound: false,
                        upper_bound: false,
                    });
                }
                // The hinge moment and the motor's limits do not depend on the gains.
                let params = pipeline.actuator_with_trial_gains()?;
                actuator = Some(command_demand(
                    pipeline,
                    &params,
                    &flight,
                    section,
                    &mut checks,
                )?);
            }
            Some(Err(e)) => return Err(e),
            None => {}
        }
    }
    let governing = checks
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.margin.total_cmp(&b.1.margin))
        .map(|(k, _)| k);
    let loops_s = t1.elapsed().as_secs_f64();
    let flutter_velocity = first.map(|c| c.velocity);
    let point = EnvelopePoint {
        mach,
        altitude,
        density: atm.density,
        velocity,
        dynamic_pressure: dynamic_pressure(mach, altitude),
        equivalent_airspeed: equivalent_airspeed(mach, altitude),
        inside_envelope: request.inside,
        flutter_velocity,
        flutter_dynamic_pressure: flutter_velocity.map(|u| 0.5 * atm.density * u * u),
        flutter_equivalent_airspeed: flutter_velocity
            .map(|u| asefin_core::atmosphere::equivalent_airspeed(u, atm.density)),
        flutter_frequency_hz: first.map(|c| c.frequency_hz),
        flutter_mode: first.map(|c| c.mode.clone()),
        sweep_end,
        speed_ratio: flutter_velocity.unwrap_or(sweep_end) / velocity,
        min_damping,
        aem1,
        aem2,
        actuator,
        checks,
        governing,
        analysed: true,
    };
    Ok((point, flutter_s, loops_s))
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

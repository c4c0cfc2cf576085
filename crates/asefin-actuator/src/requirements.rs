//! The control-fin performance requirements of the paper's Table 1 as data, and their
//! checks.
//!
//! | check | measured | how |
//! |---|---|---|
//! | `rigid_loop_stable` | max Re(pole) of the rigid loop [1/s] | eigenvalues, must be < 0 |
//! | `settling_time_<A>deg` | 2 % settling time of the exact linear step of A° on the rigid loop \[s\] | [`StepMetrics::exact`] (asefin-sim) |
//! | `steady_state_error` | |1 − y(∞)/θ_com| [-] | DC gain of the rigid loop |
//! | `max_load_torque` | largest fin torque N η K_t min(V_lim/R, i_lim) [N·m] | stall torque at the voltage limit, capped by the current limit, through eq 21 |
//! | `fin_speed_at_max_load` | steady fin speed at the voltage limit against T_max at the fin \[rad/s\] | T_m = T_max/(N η) (eq 21), ω_m = (K_t V_lim − R T_m)/(K_t K_b + R c) (motor steady state; = (V_lim − R T_m/K_t)/K_b for c = 0), fin speed ω_m/N (eq 19) |
//! | `current_at_max_load` | i = (T_m + c ω_m)/K_t at that operating point \[A\] | ≤ current limit |
//!
//! The same requirements on a simulated step (the caller simulates it): [`step_checks`] on any
//! loop as flown, linear or power-limited (settling, steady-state error, largest hinge moment
//! against the stall torque), and [`power_limited_settling_check`] on the power-limited rigid
//! loop.

use crate::Result;
use crate::components::ActuatorParameters;
use crate::topology::{self, RigidFin, THETA_COM, Topology};
use asefin_sim::{StepMetrics, format_poles};
use serde::{Deserialize, Serialize};

/// Table 1: the largest 2 %-settling time for commands up to 15° \[s\].
pub const TABLE_1_SETTLING_TIME: f64 = 0.050;
/// Table 1: the settling band, a fraction of the final value [-].
pub const TABLE_1_SETTLING_BAND: f64 = 0.02;
/// Table 1: the largest steady-state angular position error, a fraction [-].
pub const TABLE_1_STEADY_STATE_ERROR: f64 = 0.02;
/// Table 1: the maximum load torque at the fin [N·m].
pub const TABLE_1_MAX_LOAD_TORQUE: f64 = 6.0;
/// Table 1: the minimum fin angular speed at the maximum load torque [°/s] (degrees at the
/// edge: the paper's unit).
pub const TABLE_1_MIN_FIN_SPEED_DEG: f64 = 300.0;
/// Table 1: the step commands at which settling is checked [°].
pub const TABLE_1_STEPS_DEG: [f64; 2] = [1.0, 15.0];

/// The requirements of Table 1 (SI units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Requirements {
    /// Largest 2 %-settling time for commands up to 15° \[s\] (Table 1: 50 ms).
    pub settling_time: f64,
    /// Settling band as a fraction of the final value [-] (0.02).
    pub settling_band: f64,
    /// Step-command amplitudes at which settling is checked \[rad\] (1° and 15°).
    pub step_amplitudes: Vec<f64>,
    /// Largest steady-state angular position error [-] (Table 1: 2 %).
    pub steady_state_error: f64,
    /// Maximum load torque at the fin [N·m] (Table 1: 6 N·m).
    pub max_load_torque: f64,
    /// Minimum fin angular speed at the maximum load torque \[rad/s\] (Table 1: 300 °/s).
    pub min_fin_speed_at_max_load: f64,
}

impl Requirements {
    /// Table 1 of the paper: 50 ms, 2 % (band and error), 1° and 15° steps, 6 N·m, 300 °/s.
    pub fn table_1() -> Self {
        Self {
            settling_time: TABLE_1_SETTLING_TIME,
            settling_band: TABLE_1_SETTLING_BAND,
            step_amplitudes: TABLE_1_STEPS_DEG.iter().map(|a| a.to_radians()).collect(),
            steady_state_error: TABLE_1_STEADY_STATE_ERROR,
            max_load_torque: TABLE_1_MAX_LOAD_TORQUE,
            min_fin_speed_at_max_load: TABLE_1_MIN_FIN_SPEED_DEG.to_radians(),
        }
    }
}

/// How a measured value is compared with its requirement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Comparison {
    /// Pass when measured ≤ requirement.
    AtMost,
    /// Pass when measured ≥ requirement.
    AtLeast,
    /// Pass when measured < requirement.
    LessThan,
}

/// One requirement check: measured value, requirement, unit and verdict.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RequirementCheck {
    /// Identifier (e.g. `settling_time_15deg`).
    pub name: String,
    /// What was measured, in words.
    pub description: String,
    /// The measured value (in `unit`; +∞ when not measurable, e.g. an unstable loop).
    pub measured: f64,
    /// The required value (in `unit`).
    pub requirement: f64,
    /// SI unit of `measured` and `requirement`.
    pub unit: String,
    /// The comparison that must hold.
    pub comparison: Comparison,
    /// Whether it holds.
    pub passed: bool,
}

impl RequirementCheck {
    /// A check named `name`, its verdict from `measured` `comparison` `requirement`.
    pub fn new(
        name: &str,
        description: &str,
        measured: f64,
        requirement: f64,
        unit: &str,
        comparison: Comparison,
    ) -> Self {
        let passed = match comparison {
            Comparison::AtMost => measured <= requirement,
            Comparison::AtLeast => measured >= requirement,
            Comparison::LessThan => measured < requirement,
        };
        Self {
            name: name.into(),
            description: description.into(),
            measured,
            requirement,
            unit: unit.into(),
            comparison,
            passed,
        }
    }
}

/// All checks and the overall verdict.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RequirementsReport {
    /// The individual checks.
    pub checks: Vec<RequirementCheck>,
    /// Rigid-loop closed-loop poles as (re, im) [1/s].
    pub rigid_closed_loop_poles: Vec<(f64, f64)>,
    /// Whether every check passed.
    pub all_passed: bool,
}

impl RequirementsReport {
    /// The check called `name`.
    pub fn check(&self, name: &str) -> Option<&RequirementCheck> {
        self.checks.iter().find(|c| c.name == name)
    }
}

/// The torque–speed checks alone (no loop): `max_load_torque`, `fin_speed_at_max_load`,
/// `current_at_max_load` (formulas in the module docs).
pub fn torque_speed_checks(
    params: &ActuatorParameters,
    req: &Requirements,
) -> Result<Vec<RequirementCheck>> {
    params.validate()?;
    let (m, t, lim) = (&params.motor, &params.transmission, &params.limits);
    let fin_torque = params.stall_torque_at_fin();
    let motor_torque = t.hinge_moment_at_motor(req.max_load_torque);
    let motor_speed = m.steady_speed(lim.voltage_limit, motor_torque);
    let fin_speed = motor_speed / t.gear_ratio;
    let current = m.steady_current(motor_speed, motor_torque);
    Ok(vec![
        RequirementCheck::new(
            "max_load_torque",
            "largest torque at the fin, N·η·K_t·min(V_lim/R, i_lim)",
            fin_torque,
            req.max_load_torque,
            "N.m",
            Comparison::AtLeast,
        ),
        RequirementCheck::new(
            "fin_speed_at_max_load",
            "steady fin speed at the voltage limit against the maximum load torque, (K_t·V_lim − R·T_m)/((K_t·K_b + R·c)·N), T_m = T_max/(N·η)",
            fin_speed,
            req.min_fin_speed_at_max_load,
            "rad/s",
            Comparison::AtLeast,
        ),
        RequirementCheck::new(
            "current_at_max_load",
            "motor current at that operating point, (T_m + c·ω_m)/K_t, within the current limit",
            current,
            lim.current_limit,
            "A",
            Comparison::AtMost,
        ),
    ])
}

/// Checks the actuator (its own PD gains) against `req` on the rigid-fin model `fin`.
///
/// An unstable rigid loop is reported, not hidden: `rigid_loop_stable` fails with the
/// largest pole real part, and the step checks fail with measured = +∞.
pub fn check_requirements(
    params: &ActuatorParameters,
    fin: &RigidFin,
    req: &Requirements,
) -> Result<RequirementsReport> {
    let lp = topology::rigid(params, fin)?;
    let poles = lp.closed_loop_poles()?;
    let max_re = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
    let mut checks = vec![RequirementCheck::new(
        "rigid_loop_stable",
        &format!(
            "largest real part of the rigid-loop poles ({})",
            format_poles(&poles)
        ),
        max_re,
        0.0,
        "1/s",
        Comparison::LessThan,
    )];
    let stable = max_re < 0.0;
    let mut worst_error = if stable { 0.0 } else { f64::INFINITY };
    for &a in &req.step_amplitudes {
        let ts = if stable {
            let sm = StepMetrics::exact(
                &lp.closed_loop,
                THETA_COM,
                "transmission_output",
                a,
                req.settling_band,
            )?;
            worst_error = f64::max(worst_error, sm.steady_state_error);
            sm.settling_time.unwrap_or(f64::INFINITY)
        } else {
            f64::INFINITY
        };
        let deg = a.to_degrees();
        checks.push(RequirementCheck::new(
            &format!("settling_time_{}deg", format_amplitude(deg)),
            &format!(
                "{}-% settling time of the linear rigid-loop step response to {deg}°",
                req.settling_band * 100.0
            ),
            ts,
            req.settling_time,
            "s",
            Comparison::AtMost,
        ));
    }
    checks.push(RequirementCheck::new(
        "steady_state_error",
        "largest steady-state error |1 − y(∞)/θ_com| of the rigid loop",
        worst_error,
        req.steady_state_error,
        "-",
        Comparison::AtMost,
    ));
    checks.extend(torque_speed_checks(params, req)?);
    let all_passed = checks.iter().all(|c| c.passed);
    Ok(RequirementsReport {
        checks,
        rigid_closed_loop_poles: poles.iter().map(|p| (p.re, p.im)).collect(),
        all_passed,
    })
}

/// The amplitude part of a step check's name: `15` for 15°, `0p5` for 0.5° (as in
/// `settling_time_15deg`).
pub fn format_amplitude(deg: f64) -> String {
    let r = (deg * 1e6).round() / 1e6;
    if r.fract() == 0.0 {
        format!("{}", r as i64)
    } else {
        format!("{r}").replace('.', "p")
    }
}

/// What a steady hinge moment at the fin demands of the actuator (eqs 19–21 and the motor's
/// steady state), against what the motor can give: the load of a commanded deflection at one
/// flight condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ActuatorDemand {
    /// The hinge moment at the fin the actuator holds [N·m] (its magnitude).
    pub hinge_moment: f64,
    /// Motor torque to hold it, T_m = M/(N η) [N·m].
    pub motor_torque: f64,
    /// Motor current to hold it, T_m/K_t \[A\].
    pub current: f64,
    /// Motor voltage to hold it at rest, R·i \[V\].
    pub voltage: f64,
    /// Fin speed the motor reaches at the voltage limit against that moment, from the
    /// torque–speed line (K_t V_lim − R T_m)/((K_t K_b + R c) N) \[rad/s\] (≤ 0: it cannot move
    /// the fin against it).
    pub fin_speed: f64,
    /// Electrical power at that operating point, V_lim·i(ω) \[W\].
    pub power: f64,
    /// Largest torque at the fin, N η K_t min(V_lim/R, i_lim) [N·m].
    pub stall_torque: f64,
    /// No-load fin speed at the voltage limit, K_t V_lim/((K_t K_b + R c) N) \[rad/s\].
    pub no_load_fin_speed: f64,
    /// The current limit \[A\].
    pub current_limit: f64,
    /// The voltage limit \[V\].
    pub voltage_limit: f64,
}

/// The demand of a hinge moment `hinge_moment` [N·m at the fin, either sign] on the actuator
/// `params` (formulas in [`ActuatorDemand`]).
///
/// ```
/// use asefin_actuator::ActuatorParameters;
/// use asefin_actuator::requirements::actuator_demand;
/// // The catalogue motor: N = 50, η = 0.85, K_t = 0.04 N·m/A, R = 1 Ω, 24 V, 10 A.
/// let p = ActuatorParameters::catalogue_example();
/// let d = actuator_demand(&p, -6.0).unwrap();
/// assert!((d.motor_torque - 6.0 / (50.0 * 0.85)).abs() < 1e-12);
/// assert!((d.stall_torque - 50.0 * 0.85 * 0.04 * 10.0).abs() < 1e-12); // current-limited
/// // On the torque–speed line at 24 V: ω_m = (K_t V − R T_m)/(K_t K_b + R c), c = 1e-5.
/// let t_m = 6.0 / (50.0 * 0.85);
/// let omega_m = (0.04 * 24.0 - 1.0 * t_m) / (0.04 * 0.04 + 1.0 * 1e-5);
/// assert!((d.fin_speed - omega_m / 50.0).abs() < 1e-9);
/// assert!((d.current - t_m / 0.04).abs() < 1e-12 && (d.voltage - d.current).abs() < 1e-12);
/// ```
///
/// # Errors
/// Invalid actuator parameters.
pub fn actuator_demand(params: &ActuatorParameters, hinge_moment: f64) -> Result<ActuatorDemand> {
    params.validate()?;
    let (m, t, lim) = (&params.motor, &params.transmission, &params.limits);
    let moment = hinge_moment.abs();
    let motor_torque = t.hinge_moment_at_motor(moment);
    let current = m.steady_current(0.0, motor_torque);
    let motor_speed = m.steady_speed(lim.voltage_limit, motor_torque);
    Ok(ActuatorDemand {
        hinge_moment: moment,
        motor_torque,
        current,
        voltage: m.resistance * current,
        fin_speed: motor_speed / t.gear_ratio,
        power: lim.voltage_limit * m.steady_current(motor_speed.max(0.0), motor_torque),
        stall_torque: params.stall_torque_at_fin(),
        no_load_fin_speed: m.steady_speed(lim.voltage_limit, 0.0) / t.gear_ratio,
        current_limit: lim.current_limit,
        voltage_limit: lim.voltage_limit,
    })
}

/// A simulated step of a servo loop, as the Table 1 checks read it.
#[derive(Debug, Clone, Copy)]
pub struct SimulatedStep<'a> {
    /// The loop simulated.
    pub topology: Topology,
    /// Whether the power limits were applied.
    pub limited: bool,
    /// Command amplitude \[rad\].
    pub amplitude: f64,
    /// Metrics of the fed-back angle.
    pub metrics: &'a StepMetrics,
    /// Largest |hinge moment| of the step \[N·m\], when the history has it (checked on the
    /// aeroelastic loops only: the rigid loop's moment is its steady estimate).
    pub peak_hinge_moment: Option<f64>,
}

/// The Table 1 verdicts of one simulated step as flown (any topology, linear or
/// power-limited): `settling_time_<A>deg_<loop>`, `steady_state_error_<A>deg_<loop>` and
/// `hinge_moment_<A>deg_<loop>` (the largest |hinge moment| against the stall torque at the fin
/// N η K_t min(V_lim/R, i_lim)), `<loop>` = `aem1_power_limited` and so on.
pub fn step_checks(
    step: &SimulatedStep<'_>,
    params: &ActuatorParameters,
    requirements: &Requirements,
) -> Vec<RequirementCheck> {
    let m = step.metrics;
    let deg = (step.amplitude.to_degrees() * 1e6).round() / 1e6;
    let amplitude = format_amplitude(deg);
    let flown = format!(
        "{}_{}",
        step.topology.label().to_lowercase(),
        if step.limited {
            "power_limited"
        } else {
            "linear"
        }
    );
    let what = format!(
        "{} step to {deg}°, {}, simulated",
        step.topology.label(),
        if step.limited {
            "power-limited"
        } else {
            "linear"
        }
    );
    let mut checks = vec![
        RequirementCheck::new(
            &format!("settling_time_{amplitude}deg_{flown}"),
            &format!(
                "{}-% settling time of the {what}",
                requirements.settling_band * 100.0
            ),
            m.settling_time.unwrap_or(f64::INFINITY),
            requirements.settling_time,
            "s",
            Comparison::AtMost,
        ),
        RequirementCheck::new(
            &format!("steady_state_error_{amplitude}deg_{flown}"),
            &format!("steady-state error |r - y_f|/|r| of the {what}"),
            m.steady_state_error,
            requirements.steady_state_error,
            "-",
            Comparison::AtMost,
        ),
    ];
    if let Some(peak) = step.peak_hinge_moment
        && step.topology != Topology::Rigid
    {
        let stall = params.stall_torque_at_fin();
        checks.push(RequirementCheck::new(
            &format!("hinge_moment_{amplitude}deg_{flown}"),
            &format!("largest |hinge moment| of the {what}, within the stall torque at the fin"),
            peak,
            stall,
            "N.m",
            Comparison::AtMost,
        ));
    }
    checks
}

/// `settling_time_<A>deg_power_limited`: the settling time `settling_time` \[s\] of the
/// simulated power-limited rigid-loop step to `amplitude` \[rad\] with the actuator `params`,
/// against Table 1's settling time (a large-signal requirement: the power-limited loop slows
/// down as the voltage saturates).
pub fn power_limited_settling_check(
    amplitude: f64,
    settling_time: f64,
    params: &ActuatorParameters,
    requirements: &Requirements,
) -> RequirementCheck {
    let deg = (amplitude.to_degrees() * 1e6).round() / 1e6;
    RequirementCheck::new(
        &format!("settling_time_{}deg_power_limited", format_amplitude(deg)),
        &format!(
            "{}-% settling time of the power-limited rigid-loop step to {deg}° ({} V, {} A), simulated",
            requirements.settling_band * 100.0,
            params.limits.voltage_limit,
            params.limits.current_limit
        ),
        settling_time,
        requirements.settling_time,
        "s",
        Comparison::AtMost,
    )
}

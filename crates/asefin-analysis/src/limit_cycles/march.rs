//! One time march of a limit-cycle analysis: the loop wound up statically in the shaft and
//! marched with the nonlinear elements (asefin-sim) until its outcome is decided.

use super::loops::index;
use super::{LcoMarchPoint, LcoTopology, Result};
use asefin_actuator::PowerLimits;
use asefin_actuator::topology::{VOLTAGE, VOLTAGE_DEMAND};
use asefin_core::{StateSpace, linalg};
use asefin_sim::{
    Command, DriveSignals, Freeplay, MarchDecision, MarchOutcome, MotorFriction, NonlinearLoop,
    NonlinearSignals, SimOptions, march_until_decided, simulate_nonlinear,
};
use asefin_statespace::{FIN_ROOT_ANGLE, SHAFT_TORQUE, SHAFT_TWIST};

/// One time march from a static wind-up of `start`·(δ + |p|) (δ when there is no gap: 0.1°)
/// in the shaft, marched until its outcome is decided (asefin-sim's `march_until_decided`:
/// from `march_duration`, or 20 periods of the loop's slowest lightly damped mode when that is
/// longer, doubled up to 400 such periods, at most 120 s unless `march_duration` is longer),
/// the fin-root angle's cycle read on the last half. With a drive (`elements` = (freeplay,
/// friction, power limits)), `sys` is the loop opened at the drive voltage.
pub(super) fn march(
    sys: &StateSpace,
    topology: LcoTopology,
    elements: (Freeplay, Option<MotorFriction>, Option<PowerLimits>),
    start: f64,
    velocity: f64,
    options: &SimOptions,
) -> Result<LcoMarchPoint> {
    let (fp, friction, drive) = elements;
    let wi = index(sys, SHAFT_TORQUE, true)?;
    let ro = index(sys, SHAFT_TWIST, false)?;
    let fo = index(sys, FIN_ROOT_ANGLE, false)?;
    // The static state under a constant shaft torque T: x = −A⁻¹ B_w T, scaled to the twist
    // (with a drive, of the loop with V = V_d: A + B_V C_vd).
    let n = sys.nstates();
    let a = match drive {
        Some(_) => {
            let (vi, vo) = (
                index(sys, VOLTAGE, true)?,
                index(sys, VOLTAGE_DEMAND, false)?,
            );
            asefin_core::Mat::from_fn(n, n, |i, j| sys.a[(i, j)] + sys.b[(i, vi)] * sys.c[(vo, j)])
        }
        None => sys.a.clone(),
    };
    let mut x = asefin_core::Mat::from_fn(n, 1, |i, _| -sys.b[(i, wi)]);
    linalg::Lu::factor(a.as_ref(), "LCO loop state matrix")?.solve_in_place(x.as_mut());
    let r: f64 = (0..n).map(|j| sys.c[(ro, j)] * x[(j, 0)]).sum();
    let scale = fp.half_gap + fp.preload.abs();
    let target = start
        * if scale > 0.0 {
            scale
        } else {
            0.1f64.to_radians()
        };
    let x0: Vec<f64> = (0..n)
        .map(|i| {
            if r != 0.0 {
                x[(i, 0)] * target / r
            } else {
                0.0
            }
        })
        .collect();
    let signals = NonlinearSignals {
        command: (topology != LcoTopology::Locked).then(|| "theta_com".to_string()),
        freeplay_torque: SHAFT_TORQUE.into(),
        freeplay_twist: SHAFT_TWIST.into(),
        ..Default::default()
    };
    let friction = friction.filter(|_| topology != LcoTopology::Locked);
    let mut lp = NonlinearLoop::new(sys.clone(), &signals, Some(fp), friction)?;
    if let Some(limits) = drive {
        lp = lp.with_power_limits(limits, &DriveSignals::default())?;
    }
    let cmd = Command::Step {
        amplitude: 0.0,
        start_time: 0.0,
    };
    let slowest = slowest_lightly_damped_period(&a)?;
    // Whole steps (the march's own rule); doubling keeps them whole.
    let whole_steps = |t: f64| (t / options.step).ceil() * options.step;
    let decision = MarchDecision::new(
        whole_steps(options.duration.max(MARCH_FIRST_CYCLES * slowest)),
        whole_steps(
            options
                .duration
                .max((MARCH_CAP_CYCLES * slowest).min(MARCH_CAP_DURATION)),
        ),
        1e-3 * target,
    );
    let verdict = march_until_decided(&decision, |duration| -> Result<(Vec<f64>, Vec<f64>)> {
        let opts = SimOptions {
            duration,
            ..*options
        };
        let sim = simulate_nonlinear(&lp, &cmd, Some(&x0), &opts)?;
        let root = sim.history.signal(&sys.output_names[fo])?.to_vec();
        Ok((sim.history.time, root))
    })?;
    let cycle = verdict
        .cycle
        .filter(|_| verdict.outcome != MarchOutcome::Decayed);
    Ok(LcoMarchPoint {
        velocity,
        initial_twist_deg: target.to_degrees(),
        outcome: verdict.outcome,
        amplitude_deg: match verdict.outcome {
            MarchOutcome::Diverged => None,
            MarchOutcome::Decayed => Some(0.0),
            _ => Some(cycle.map_or(0.0, |c| c.amplitude_deg)),
        },
        frequency_hz: cycle.map_or(0.0, |c| c.frequency_hz),
        sustained: verdict.outcome == MarchOutcome::Sustained,
        duration: verdict.duration,
        reason: verdict.reason,
    })
}

/// The first march covers at least this many periods of the slowest lightly damped mode.
const MARCH_FIRST_CYCLES: f64 = 20.0;
/// The longest march: this many periods of the slowest lightly damped mode ...
const MARCH_CAP_CYCLES: f64 = 400.0;
/// ... but no more than this \[s\] (unless `march_duration` asks for more).
const MARCH_CAP_DURATION: f64 = 120.0;

/// The period \[s\] of the slowest oscillatory eigenvalue of `a` with damping ratio below 0.3
/// (the modes a limit cycle can live on), or of the slowest oscillatory one when none is that
/// lightly damped; 0 when `a` has no complex eigenvalue.
fn slowest_lightly_damped_period(a: &asefin_core::Mat<f64>) -> Result<f64> {
    let eigenvalues = linalg::eigenvalues(a.as_ref(), "LCO loop state matrix")?;
    let oscillatory: Vec<(f64, f64)> = eigenvalues
        .iter()
        .filter(|l| l.im > 1e-9 * l.norm())
        .map(|l| (std::f64::consts::TAU / l.im, -l.re / l.norm()))
        .collect();
    let slowest = |light: bool| {
        oscillatory
            .iter()
            .filter(|(_, zeta)| !light || *zeta < 0.3)
            .map(|(period, _)| *period)
            .fold(None, |m: Option<f64>, p| Some(m.map_or(p, |m| m.max(p))))
    };
    Ok(slowest(true).or_else(|| slowest(false)).unwrap_or(0.0))
}

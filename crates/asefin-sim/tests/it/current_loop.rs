//! The drive's current loop of finite bandwidth (`PowerLimits::current_loop_bandwidth`):
//! the closed form of a locked rotor through both regimes, the exact hold as its infinite-
//! bandwidth limit, and the current that never passes the limit.
#![allow(clippy::unwrap_used)]

use crate::support::{LIMITS_24_V_4_A, MOTOR, Sensor, flexible_loop, rk4_differences, rk4_march};
use asefin_core::{Mat, StateSpace};
use asefin_sim::{
    Command, LimiterRegime, LoopSignals, PowerLimitedLoop, PowerLimits, SimError, SimOptions,
    simulate_power_limited,
};

const R: f64 = 1.0;
const L: f64 = 1.0e-3;
/// V_d per radian of command \[V/rad\]: a 1 rad step demands 1000 V, far past the rail.
const DEMAND_GAIN: f64 = 1000.0;

/// A locked rotor: L di/dt = V − R i, the demand V_d = 1000 θ_com, outputs V_d and i.
fn locked_rotor() -> PowerLimitedLoop {
    let plant = StateSpace::new(
        Mat::from_fn(1, 1, |_, _| -R / L),
        Mat::from_fn(1, 2, |_, j| if j == 1 { 1.0 / L } else { 0.0 }),
        Mat::from_fn(2, 1, |i, _| if i == 1 { 1.0 } else { 0.0 }),
        Mat::from_fn(
            2,
            2,
            |i, j| if i == 0 && j == 0 { DEMAND_GAIN } else { 0.0 },
        ),
    )
    .unwrap()
    .with_names(
        vec!["current".to_string()],
        vec!["theta_com".to_string(), "voltage".to_string()],
        vec!["voltage_demand".to_string(), "armature_current".to_string()],
    )
    .unwrap();
    PowerLimitedLoop::new(plant, &LoopSignals::default(), PowerLimits::PAPER).unwrap()
}

/// The paper's limits with a current loop of bandwidth `omega_c` \[rad/s\].
fn with_loop(omega_c: f64) -> PowerLimits {
    PowerLimits {
        current_loop_bandwidth: Some(omega_c),
        ..PowerLimits::PAPER
    }
}

/// Source: closed form. With ω_c = 5000 rad/s the loop's gain is K = ω_c L = 5 V/A and its
/// voltage at rest K·I_lim = 50 V is above the 24 V rail, so the drive first applies 24 V:
/// i = (24/R)(1 − e^{−Rt/L}); the loop takes over where its voltage R i + K(I_lim − i) falls to
/// 24 V, at i* = (K I_lim − 24)/(K − R) = 6.5 A, t* = −(L/R) ln(1 − R i*/24); then
/// di/dt = ω_c(I_lim − i): i = I_lim − (I_lim − i*) e^{−ω_c(t − t*)}, never above I_lim. The
/// negative step is the mirror image (the negative rail, then the loop at −I_lim).
#[test]
fn locked_rotor_follows_the_rail_then_the_loop_in_closed_form() {
    let omega_c = 5000.0;
    let lp = locked_rotor().with_limits(with_loop(omega_c)).unwrap();
    let k = omega_c * L;
    let (v_lim, i_lim) = (24.0, 10.0);
    let i_star = (k * i_lim - v_lim) / (k - R);
    let t_star = -(L / R) * (1.0 - R * i_star / v_lim).ln();
    for sign in [1.0, -1.0] {
        let cmd = Command::Step {
            amplitude: sign,
            start_time: 0.0,
        };
        let sim = simulate_power_limited(&lp, &cmd, &SimOptions::new(3e-3, 1e-5)).unwrap();
        let time = &sim.history.time;
        let current = sim.history.signal("armature_current").unwrap();
        let voltage = sim.history.signal("voltage_applied").unwrap();
        let mut worst: f64 = 0.0;
        for ((t, i), v) in time.iter().zip(current).zip(voltage) {
            let (exact, exact_v) = if *t <= t_star {
                (v_lim / R * (1.0 - (-R * t / L).exp()), v_lim)
            } else {
                let i = i_lim - (i_lim - i_star) * (-omega_c * (t - t_star)).exp();
                (i, R * i + k * (i_lim - i))
            };
            worst = worst.max((i - sign * exact).abs() / i_lim);
            if (t - t_star).abs() > 1e-9 {
                assert!(
                    (v - sign * exact_v).abs() < 1e-8 * v_lim,
                    "sign {sign}, t {t}: V {v} vs {}",
                    sign * exact_v
                );
            }
            assert!(i.abs() <= i_lim, "t {t}: i {i} beyond the limit");
        }
        eprintln!("locked rotor, sign {sign}: largest current error {worst:.2e} of I_lim");
        assert!(worst < 1e-10, "largest current error {worst:.2e} of I_lim");
        // One switch, from the rail to the loop, at t*.
        let (rail, held) = if sign > 0.0 {
            (
                LimiterRegime::VoltagePositive,
                LimiterRegime::CurrentPositive,
            )
        } else {
            (
                LimiterRegime::VoltageNegative,
                LimiterRegime::CurrentNegative,
            )
        };
        assert_eq!(sim.switches.len(), 1, "{:?}", sim.switches);
        let s = sim.switches[0];
        assert_eq!((s.from, s.to), (rail, held));
        assert!((s.time - t_star).abs() < 1e-12, "{} vs {t_star}", s.time);
    }
}

/// The flexible fin's drive as a second, independent method: fixed-step RK4 on the drive law
/// itself, V = clip(clamp(clip(V_d), V_c−, V_c+), ±V_lim) with V_c± = R i + K_b ω_m +
/// K(±I_lim − i) (a continuous right-hand side: no regimes, no events), under the doublet
/// θ_com = ±`amplitude` for `half_period` each. Returns (transmission angle, current) every
/// `out_every` steps.
fn loop_rk4(
    lp: &PowerLimitedLoop,
    omega_c: f64,
    amplitude: f64,
    half_period: f64,
    duration: f64,
    h: f64,
    out_every: usize,
) -> Vec<[f64; 2]> {
    let lim = lp.limits();
    let k = omega_c * MOTOR.l;
    let doublet = |t: f64| {
        if t < half_period {
            amplitude
        } else if t < 2.0 * half_period {
            -amplitude
        } else {
            0.0
        }
    };
    let drive = |vd: f64, x: &[f64]| {
        let vh = MOTOR.r * x[0] + MOTOR.kb * x[2];
        let (v_pos, v_neg) = (
            vh + k * (lim.current_limit - x[0]),
            vh - k * (lim.current_limit + x[0]),
        );
        vd.clamp(-lim.voltage_limit, lim.voltage_limit)
            .clamp(v_neg, v_pos)
            .clamp(-lim.voltage_limit, lim.voltage_limit)
    };
    rk4_march(lp, doublet, drive, duration, h, out_every)
}

/// Source: an independent integrator. A 15° doublet on the flexible fin with a 4 A limit drives
/// the current to both limits and back through the linear regime; with a finite loop the drive
/// law is continuous, so fixed-step RK4 on it (h = 1e-6 s, the doublet's switches on the grid)
/// converges to the exact, event-located run. Every regime but over-current is visited.
#[test]
fn doublet_through_both_limits_agrees_with_rk4() {
    let limits = PowerLimits {
        current_loop_bandwidth: Some(4.0e4),
        ..LIMITS_24_V_4_A
    };
    let lp = flexible_loop(Sensor::Transmission, limits);
    let (amplitude, half_period, duration, out_step) = (15f64.to_radians(), 0.02, 0.06, 1e-4);
    let sim = simulate_power_limited(
        &lp,
        &Command::Doublet {
            amplitude,
            start_time: 0.0,
            half_period,
        },
        &SimOptions::new(duration, out_step),
    )
    .unwrap();
    let visited: Vec<LimiterRegime> = sim
        .switches
        .first()
        .map(|s| s.from)
        .into_iter()
        .chain(sim.switches.iter().map(|s| s.to))
        .collect();
    for regime in [
        LimiterRegime::Linear,
        LimiterRegime::VoltagePositive,
        LimiterRegime::VoltageNegative,
        LimiterRegime::CurrentPositive,
        LimiterRegime::CurrentNegative,
    ] {
        assert!(
            visited.contains(&regime),
            "{regime:?} not visited: {visited:?}"
        );
    }
    let h = 1e-6;
    let reference = loop_rk4(
        &lp,
        4.0e4,
        amplitude,
        half_period,
        duration,
        h,
        (out_step / h).round() as usize,
    );
    let (ea, ei) = rk4_differences(&reference, &sim.history, amplitude, limits.current_limit);
    eprintln!(
        "finite loop, doublet: RK4 vs exact: angle {ea:.2e} of the step, current {ei:.2e} of I_lim"
    );
    assert!(ea < 1e-6, "angle error {ea:e}");
    assert!(ei < 1e-5, "current error {ei:e}");
    let current = sim.history.signal("current").unwrap();
    assert!(current.iter().all(|i| i.abs() <= 4.0 * (1.0 + 1e-9)));
}

/// Source: a second method in the code. As the bandwidth grows the loop tends to the exact
/// hold (|i| held at I_lim from the moment it is reached): on the flexible fin's 15° step the
/// difference of the transmission angle shrinks about a hundredfold per decade of ω_c (the
/// loop takes over at I_lim − i* = (V_lim − R I_lim − K_b ω_m)/(K − R) below the limit and closes the gap
/// in 1/ω_c: a charge deficit of order ω_c⁻²), and the current never passes the limit.
#[test]
fn infinite_bandwidth_is_the_exact_hold() {
    let lp = flexible_loop(Sensor::Transmission, PowerLimits::PAPER);
    let cmd = Command::Step {
        amplitude: 15f64.to_radians(),
        start_time: 0.0,
    };
    let opts = SimOptions::new(0.05, 1e-5);
    let hold = simulate_power_limited(&lp, &cmd, &opts).unwrap();
    assert!(
        hold.current_limited_time > 1e-3,
        "the step must reach the limit"
    );
    let angle = hold.history.signal("transmission_angle").unwrap();
    let mut differences = Vec::new();
    for omega_c in [1e4, 1e5, 1e6] {
        let sim = simulate_power_limited(
            &lp.clone().with_limits(with_loop(omega_c)).unwrap(),
            &cmd,
            &opts,
        )
        .unwrap();
        let other = sim.history.signal("transmission_angle").unwrap();
        let d = angle
            .iter()
            .zip(other)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let peak = sim
            .history
            .signal("current")
            .unwrap()
            .iter()
            .map(|i| i.abs())
            .fold(0.0, f64::max);
        assert!(
            peak <= 10.0 * (1.0 + 1e-9),
            "ω_c {omega_c}: peak current {peak}"
        );
        eprintln!("ω_c {omega_c:.0e} rad/s: largest angle difference {d:.3e} rad");
        differences.push(d);
    }
    assert!(differences[0] > 0.0);
    for w in differences.windows(2) {
        let ratio = w[0] / w[1];
        assert!((50.0..200.0).contains(&ratio), "{differences:?}");
    }
}

/// A bandwidth that is not finite and positive is refused by name.
#[test]
fn a_bandwidth_must_be_positive() {
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        match locked_rotor().with_limits(with_loop(bad)) {
            Err(SimError::InvalidParameter { name, .. }) => {
                assert!(name.contains("current_loop_bandwidth"), "{name}")
            }
            other => panic!("{bad}: {other:?}"),
        }
    }
}

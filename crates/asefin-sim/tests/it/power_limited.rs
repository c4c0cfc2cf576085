//! Power-limited simulation: limit equivalence, limit enforcement, an independent
//! brute-force integrator, and convergence of the switch location.
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_core::Mat;
use asefin_sim::{
    Command, LimiterRegime, LoopSignals, PowerLimitedLoop, PowerLimits, SimOptions, StepMetrics,
    simulate_power_limited,
};
use proptest::prelude::*;
use support::{
    FIN, LIMITS_24_V_4_A, MOTOR, Sensor, flexible_loop, flexible_plant, max_rk4_difference,
    rate_signals, rk4_differences,
};

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

/// Source: with limits that are never reached the drive is V = V_d, so the limited run must
/// equal the linear closed loop V = V_d of the same plant simulated by exact discretization
/// (first-order hold, exact for these piecewise-linear commands with knots on the grid).
#[test]
fn very_large_limits_reproduce_the_linear_loop() {
    let huge = PowerLimits {
        voltage_limit: 1e9,
        current_limit: 1e9,
        current_loop_bandwidth: None,
    };
    let commands = [
        Command::Step {
            amplitude: 15f64.to_radians(),
            start_time: 0.0,
        },
        Command::Ramp {
            slope: 2.0,
            start_time: 0.01,
            final_value: Some(0.1),
        },
        Command::Doublet {
            amplitude: 0.05,
            start_time: 0.005,
            half_period: 0.02,
        },
    ];
    for sensor in [Sensor::Transmission, Sensor::FinRoot] {
        let lp = flexible_loop(sensor, huge);
        for cmd in &commands {
            let opts = SimOptions::new(0.1, 1e-4);
            let sim = simulate_power_limited(&lp, cmd, &opts).unwrap();
            assert!(sim.switches.is_empty(), "{:?}", sim.switches);
            let lin = lp.simulate_unlimited(cmd, &opts).unwrap();
            for name in [
                "transmission_angle",
                "fin_angle",
                "current",
                "voltage_demand",
            ] {
                let a = sim.history.signal(name).unwrap();
                let b = lin.signal(name).unwrap();
                let err = max_abs_diff(a, b) / max_abs(b).max(1e-12);
                eprintln!(
                    "large limits, {sensor:?}, {cmd:?}, {name}: relative difference {err:.2e}"
                );
                assert!(
                    err < 1e-6,
                    "{sensor:?} {cmd:?} {name}: relative error {err:e}"
                );
            }
            let v = sim.history.signal("voltage_applied").unwrap();
            let vd = lin.signal("voltage_applied").unwrap();
            assert!(max_abs_diff(v, vd) / max_abs(vd) < 1e-6);
        }
    }
}

/// Source: the motor row of the plant, L di/dt = V − R i − K_b ω_m: the holding voltage is
/// R i + K_b ω_m.
#[test]
fn hold_voltage_is_resistive_drop_plus_back_emf() {
    let lp = flexible_loop(Sensor::Transmission, PowerLimits::PAPER);
    let x = [3.0, 0.1, 250.0, 0.0, 1.0];
    let vh = lp.hold_voltage(&x, 0.2, 1.0);
    let expect = MOTOR.r * 3.0 + MOTOR.kb * 250.0;
    assert!((vh - expect).abs() < 1e-12 * expect, "{vh} vs {expect}");
}

/// Fixed-step classical RK4 on the nonsmooth right-hand side ẋ = A x + B [θ; θ̇; V(x)], with
/// V(x) the limiter evaluated pointwise: V = clip(V_d); if |i| ≥ I_lim and that V pushes |i|
/// outward, V = clip(R i + K_b ω_m − sgn(i)(|i| − I_lim) L/τ_c) — a fast current loop with
/// τ_c = 20 h that pulls back the overshoot a fixed step leaves past I_lim (without it the
/// overshoot ~ h di/dt is held for ever). A second, independent method (no regimes, no events)
/// whose limit h → 0 is the semantics of the module docs.
fn brute_force_rk4(
    lp: &PowerLimitedLoop,
    amplitude: f64,
    duration: f64,
    h: f64,
    out_every: usize,
) -> Vec<[f64; 2]> {
    let lim = lp.limits();
    let drive = |vd: f64, x: &[f64]| {
        let v = vd.clamp(-lim.voltage_limit, lim.voltage_limit);
        let i = x[0];
        let vh = MOTOR.r * i + MOTOR.kb * x[2];
        if i.abs() >= lim.current_limit && i.signum() * (v - vh) > 0.0 {
            let pull_back = i.signum() * (i.abs() - lim.current_limit) * MOTOR.l / (20.0 * h);
            (vh - pull_back).clamp(-lim.voltage_limit, lim.voltage_limit)
        } else {
            v
        }
    };
    support::rk4_march(lp, |_| amplitude, drive, duration, h, out_every)
}

/// Source: an independent integrator (fixed-step RK4 at h = 2·10⁻⁷ s on the pointwise limiter)
/// on a 15° step that saturates both the voltage and the current. Agreement to 1e-5 of the
/// response scale (angle) and 1e-4 of the current limit.
#[test]
fn limited_step_agrees_with_brute_force_rk4() {
    let limits = LIMITS_24_V_4_A;
    let lp = flexible_loop(Sensor::Transmission, limits);
    let amp = 15f64.to_radians();
    let (duration, out_step) = (0.04, 1e-4);
    let sim = simulate_power_limited(
        &lp,
        &Command::Step {
            amplitude: amp,
            start_time: 0.0,
        },
        &SimOptions::new(duration, out_step),
    )
    .unwrap();
    assert!(
        sim.voltage_saturated_time > 1e-5,
        "{}",
        sim.voltage_saturated_time
    );
    assert!(
        sim.current_limited_time > 1e-3,
        "{}",
        sim.current_limited_time
    );
    let h = 2e-7;
    let reference = brute_force_rk4(&lp, amp, duration, h, (out_step / h).round() as usize);
    let (ea, ei) = rk4_differences(&reference, &sim.history, amp, limits.current_limit);
    eprintln!(
        "brute-force RK4 (h = 2e-7 s) vs exact: angle {ea:.2e} of the step, current {ei:.2e} of I_lim"
    );
    assert!(ea < 1e-5, "angle error {ea:e}");
    assert!(ei < 1e-4, "current error {ei:e}");
}

/// Source: convergence study. (1) The exact-propagation method has no step-size error; its
/// only approximations are the Taylor series inside the finest bisection bracket: loosening
/// the series tolerance or the bisection depth must leave the result within 1e-9 of the
/// tightest run. (2) An independent fixed-step RK4 on the pointwise limiter converges to it as
/// its step is refined (error falling with h).
#[test]
fn results_converge_as_tolerance_tightens() {
    let limits = LIMITS_24_V_4_A;
    let lp = flexible_loop(Sensor::Transmission, limits);
    let amp = 12f64.to_radians();
    let cmd = Command::Step {
        amplitude: amp,
        start_time: 0.0,
    };
    let run = |tol: f64, levels: usize| {
        let mut o = SimOptions::new(0.03, 1e-4);
        o.series_tolerance = tol;
        o.bisection_levels = levels;
        simulate_power_limited(&lp, &cmd, &o).unwrap()
    };
    let reference = run(1e-17, 12);
    assert!(reference.switches.len() >= 2, "{:?}", reference.switches);
    let r = reference
        .history
        .signal("transmission_angle")
        .unwrap()
        .to_vec();
    for (tol, levels) in [(1e-3, 8), (1e-8, 8), (1e-15, 0), (1e-15, 4), (1e-15, 8)] {
        let e = max_abs_diff(
            run(tol, levels)
                .history
                .signal("transmission_angle")
                .unwrap(),
            &r,
        ) / amp;
        assert!(e < 1e-9, "tol {tol}, levels {levels}: {e:e}");
    }
    let rk_errors: Vec<f64> = [4e-6, 1e-6, 2.5e-7]
        .iter()
        .map(|&h| {
            let rk = brute_force_rk4(&lp, amp, 0.03, h, (1e-4 / h).round() as usize);
            max_rk4_difference(&rk, 0, &r) / amp
        })
        .collect();
    assert!(
        rk_errors[0] > rk_errors[1] && rk_errors[1] > rk_errors[2],
        "{rk_errors:?}"
    );
    eprintln!("RK4 error vs exact for h = 4e-6, 1e-6, 2.5e-7 s: {rk_errors:?}");
    assert!(rk_errors[2] < 1e-6, "{rk_errors:?}");
}

/// Source: structural checks of `PowerLimitedLoop::new` (module docs: no V → V_d feedthrough,
/// the voltage must drive the current state).
#[test]
fn malformed_loops_are_refused() {
    let mut plant = flexible_plant(&MOTOR, &FIN, Sensor::Transmission);
    let good = PowerLimitedLoop::new(plant.clone(), &rate_signals(), PowerLimits::PAPER);
    assert!(good.is_ok());
    let wrong_name = LoopSignals {
        voltage: "volts".into(),
        ..rate_signals()
    };
    let err = PowerLimitedLoop::new(plant.clone(), &wrong_name, PowerLimits::PAPER).unwrap_err();
    assert!(
        err.to_string().contains("volts") && err.to_string().contains("voltage"),
        "{err}"
    );
    assert!(
        PowerLimitedLoop::new(
            plant.clone(),
            &rate_signals(),
            PowerLimits {
                voltage_limit: -1.0,
                current_limit: 1.0,
                current_loop_bandwidth: None,
            }
        )
        .is_err()
    );
    plant.d[(2, 2)] = 0.5;
    let err =
        PowerLimitedLoop::new(plant.clone(), &rate_signals(), PowerLimits::PAPER).unwrap_err();
    assert!(err.to_string().contains("feedthrough"), "{err}");
    plant.d[(2, 2)] = 0.0;
    plant.b[(0, 2)] = 0.0;
    assert!(PowerLimitedLoop::new(plant, &rate_signals(), PowerLimits::PAPER).is_err());
    let _ = Mat::<f64>::zeros(1, 1);
}

/// Source: the paper's qualitative claims for AEM1 (Figs 7, 12–14) that hold for any loop: the
/// limited response is no faster than the linear one, and a 15° step saturates the voltage
/// longer than a 1° step. (Less overshoot when limited is a property of the reference fin's
/// loop, checked by the facade's validation, not of this test plant.)
#[test]
fn limited_step_is_slower_and_saturates_longer_for_larger_steps() {
    let lp = flexible_loop(Sensor::Transmission, PowerLimits::PAPER);
    let opts = SimOptions::new(0.15, 1e-4);
    let mut sat = Vec::new();
    for deg in [1.0f64, 15.0] {
        let amp = deg.to_radians();
        let cmd = Command::Step {
            amplitude: amp,
            start_time: 0.0,
        };
        let sim = simulate_power_limited(&lp, &cmd, &opts).unwrap();
        let lin = lp.simulate_unlimited(&cmd, &opts).unwrap();
        let ml = StepMetrics::from_limited(&sim, "transmission_angle", amp, 0.0).unwrap();
        let mu = StepMetrics::from_history(&lin, "transmission_angle", amp, 0.0).unwrap();
        assert!(
            ml.rise_time.unwrap() >= mu.rise_time.unwrap() - 1e-9,
            "{ml:?} {mu:?}"
        );
        sat.push(sim.voltage_saturated_time);
    }
    assert!(sat[1] > sat[0], "{sat:?}");
}

/// Source: the paper's AEM2 result (Figs 15–16): with the sensor at the fin root (non-collocated
/// with the motor) the linear loop is unstable, and the power limit turns the divergence into a
/// sustained limit cycle near the frequency of the unstable closed-loop pole.
#[test]
fn fin_root_feedback_gives_a_limit_cycle_when_limited() {
    let motor = support::Motor {
        kp: 600.0,
        kd: 6.0,
        ..MOTOR
    };
    let lp = PowerLimitedLoop::new(
        flexible_plant(&motor, &FIN, Sensor::FinRoot),
        &rate_signals(),
        PowerLimits::PAPER,
    )
    .unwrap();
    let closed = lp.linear_closed_loop().unwrap();
    let eig = asefin_core::linalg::eigenvalues(closed.a.as_ref(), "AEM2-like closed loop").unwrap();
    let unstable = eig
        .iter()
        .copied()
        .fold(eig[0], |a, b| if b.re > a.re { b } else { a });
    assert!(unstable.re > 0.0, "{unstable}");
    let f_pole = unstable.im.abs() / (2.0 * std::f64::consts::PI);
    let cmd = Command::Step {
        amplitude: 1f64.to_radians(),
        start_time: 0.0,
    };
    let opts = SimOptions::new(0.5, 2e-5);
    let sim = simulate_power_limited(&lp, &cmd, &opts).unwrap();
    let fin = sim.history.signal("fin_angle").unwrap();
    let lco = asefin_sim::detect_limit_cycle(
        &sim.history.time,
        fin,
        &asefin_sim::LimitCycleOptions::default(),
    )
    .unwrap();
    eprintln!("AEM2-like: unstable pole {unstable:.1} ({f_pole:.1} Hz); limit cycle {lco:?}");
    assert_eq!(lco.trend, asefin_sim::Trend::Sustained, "{lco:?}");
    assert!(
        (lco.frequency_hz - f_pole).abs() < 0.05 * f_pole,
        "{lco:?} vs pole {f_pole} Hz"
    );
    assert!(
        lco.amplitude_deg > 0.1 && lco.amplitude_deg < 5.0,
        "{lco:?}"
    );
    assert!(max_abs(sim.history.signal("voltage_applied").unwrap()) <= 24.0 * (1.0 + 1e-12));
    let lin = lp.simulate_unlimited(&cmd, &opts).unwrap();
    assert!(
        max_abs(lin.signal("fin_angle").unwrap()) > 100.0 * max_abs(fin),
        "the linear loop diverges"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Source: the limiter semantics — |V| ≤ V_lim always; |i| ≤ I_lim whenever the supply
    /// can hold it (otherwise the run reports over-current time).
    #[test]
    fn voltage_and_current_never_exceed_their_limits(
        amp_deg in -30.0f64..30.0,
        v_lim in 2.0f64..30.0,
        i_lim in 0.5f64..15.0,
        kind in 0usize..3,
        t0 in 0.0f64..0.01,
        width in 0.002f64..0.03,
        fin_root in proptest::bool::ANY,
    ) {
        let sensor = if fin_root { Sensor::FinRoot } else { Sensor::Transmission };
        let lp = flexible_loop(sensor, PowerLimits { voltage_limit: v_lim, current_limit: i_lim, current_loop_bandwidth: None });
        let amp = amp_deg.to_radians();
        let cmd = match kind {
            0 => Command::Step { amplitude: amp, start_time: t0 },
            1 => Command::Doublet { amplitude: amp, start_time: t0, half_period: width },
            _ => Command::Ramp { slope: amp / width, start_time: t0, final_value: Some(amp) },
        };
        let sim = simulate_power_limited(&lp, &cmd, &SimOptions::new(0.06, 1e-4)).unwrap();
        let v = sim.history.signal("voltage_applied").unwrap();
        let i = sim.history.signal("current").unwrap();
        prop_assert!(max_abs(v) <= v_lim * (1.0 + 1e-12), "V {} > {}", max_abs(v), v_lim);
        if sim.over_current_time == 0.0 {
            prop_assert!(max_abs(i) <= i_lim * (1.0 + 1e-9), "i {} > {}", max_abs(i), i_lim);
        }
        let regimes = sim.history.signal("limiter_regime").unwrap();
        prop_assert!(regimes.iter().all(|r| [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0].contains(r)));
        let _ = LimiterRegime::Linear;
    }
}

//! The power-limited drive inside the nonlinear loop, against the power-limited simulation
//! (no freeplay) and against the freeplay-only loop (limits out of reach).

use super::*;
use crate::power_limited::{LoopSignals, PowerLimitedLoop, PowerLimits, simulate_power_limited};
use crate::{Command, SimOptions};
use asefin_core::{Mat, StateSpace};

const KP: f64 = 20.0;
const KD: f64 = 0.5;

/// A motor (armature L, R, K; inertia J_m) driving a load J_l through a torsion spring k₀
/// (with the freeplay correction input w), PD on the load: states [current, motor_speed,
/// θ_m, θ_l, ω_l]; inputs [theta_com, voltage, freeplay_torque, motor_torque]; outputs
/// [voltage_demand = K_P (θ_com − θ_l) − K_D ω_l, freeplay_twist = θ_m − θ_l, theta_load].
fn servo() -> StateSpace {
    let (l, r, k, jm, jl, k0, cm, cl) = (1e-3, 1.0, 0.05, 1e-4, 1e-3, 10.0, 1e-5, 1e-3);
    let a = [
        [-r / l, -k / l, 0.0, 0.0, 0.0],
        [k / jm, -cm / jm, -k0 / jm, k0 / jm, 0.0],
        [0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, k0 / jl, -k0 / jl, -cl / jl],
    ];
    let b = [
        [0.0, 1.0 / l, 0.0, 0.0],
        [0.0, 0.0, 1.0 / jm, 1.0 / jm],
        [0.0; 4],
        [0.0; 4],
        [0.0, 0.0, -1.0 / jl, 0.0],
    ];
    let c = [
        [0.0, 0.0, 0.0, -KP, -KD],
        [0.0, 0.0, 1.0, -1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, 0.0],
    ];
    let d = [[KP, 0.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
    StateSpace::new(
        Mat::from_fn(5, 5, |i, j| a[i][j]),
        Mat::from_fn(5, 4, |i, j| b[i][j]),
        Mat::from_fn(3, 5, |i, j| c[i][j]),
        Mat::from_fn(3, 4, |i, j| d[i][j]),
    )
    .unwrap()
    .with_names(
        ["current", "motor_speed", "theta_m", "theta_l", "omega_l"],
        ["theta_com", "voltage", "freeplay_torque", "motor_torque"],
        ["voltage_demand", "freeplay_twist", "theta_load"],
    )
    .unwrap()
}

/// The servo with V = V_d wired in (A + B_V C_vd, B_com + B_V D_vd,com): no drive.
fn closed(p: &StateSpace) -> StateSpace {
    let n = p.nstates();
    let a = Mat::from_fn(n, n, |i, j| p.a[(i, j)] + p.b[(i, 1)] * p.c[(0, j)]);
    let b = Mat::from_fn(n, 4, |i, j| {
        p.b[(i, j)]
            + if j == 0 {
                p.b[(i, 1)] * p.d[(0, 0)]
            } else {
                0.0
            }
    });
    let b = Mat::from_fn(n, 4, |i, j| if j == 1 { 0.0 } else { b[(i, j)] });
    StateSpace::new(a, b, p.c.clone(), p.d.clone())
        .unwrap()
        .with_names(
            p.state_names.clone(),
            p.input_names.clone(),
            p.output_names.clone(),
        )
        .unwrap()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

const LIMITS: PowerLimits = PowerLimits {
    voltage_limit: 6.0,
    current_limit: 2.0,
    current_loop_bandwidth: None,
};

/// Source: a second method — the power-limited simulation of the same plant (no freeplay,
/// no friction). A 1 rad step saturates the voltage (K_P·1 = 20 V > 6 V) and the current
/// (stall 6 A > 2 A); the load angle and the applied voltage agree to 1e-9.
#[test]
fn drive_alone_is_the_power_limited_simulation() {
    let cmd = Command::Step {
        amplitude: 1.0,
        start_time: 0.01,
    };
    let opts = SimOptions::new(0.4, 1e-3);
    let lp = NonlinearLoop::new(servo(), &NonlinearSignals::default(), None, None)
        .unwrap()
        .with_power_limits(LIMITS, &DriveSignals::default())
        .unwrap();
    let nl = simulate_nonlinear(&lp, &cmd, None, &opts).unwrap();
    let pl = PowerLimitedLoop::new(servo(), &LoopSignals::default(), LIMITS).unwrap();
    let reference = simulate_power_limited(&pl, &cmd, &opts).unwrap();
    let theta = nl.history.signal("theta_load").unwrap();
    let theta_ref = reference.history.signal("theta_load").unwrap();
    assert!(
        max_diff(theta, theta_ref) < 1e-9,
        "{}",
        max_diff(theta, theta_ref)
    );
    let regimes = nl.history.signal("limiter_regime").unwrap();
    assert!(regimes.contains(&1.0) && regimes.contains(&2.0));
    let volt = nl.history.signal("voltage_applied").unwrap();
    assert!(volt.iter().all(|v| v.abs() <= 6.0 + 1e-9));
    let current = nl.history.signal("state:current");
    assert!(current.is_err(), "states are recorded only when asked");
}

/// Source: a second method — with limits far out of reach the drive is V = V_d, so the
/// freeplay run with the drive equals the freeplay run of the servo with V = V_d wired in
/// (to 1e-9), switches included.
#[test]
fn unreachable_limits_give_the_freeplay_loop() {
    let fp = Freeplay {
        half_gap: 0.02,
        preload: 0.0,
        contact_stiffness: 10.0,
        nominal_stiffness: 10.0,
    };
    let cmd = Command::Step {
        amplitude: 0.1,
        start_time: 0.01,
    };
    let opts = SimOptions::new(0.3, 1e-3);
    let wide = PowerLimits {
        voltage_limit: 1e6,
        current_limit: 1e6,
        current_loop_bandwidth: None,
    };
    let lp = NonlinearLoop::new(servo(), &NonlinearSignals::default(), Some(fp), None)
        .unwrap()
        .with_power_limits(wide, &DriveSignals::default())
        .unwrap();
    let with_drive = simulate_nonlinear(&lp, &cmd, None, &opts).unwrap();
    let plain = NonlinearLoop::new(
        closed(&servo()),
        &NonlinearSignals::default(),
        Some(fp),
        None,
    )
    .unwrap();
    let without = simulate_nonlinear(&plain, &cmd, None, &opts).unwrap();
    let (a, b) = (
        with_drive.history.signal("theta_load").unwrap(),
        without.history.signal("theta_load").unwrap(),
    );
    assert!(max_diff(a, b) < 1e-9, "{}", max_diff(a, b));
    assert_eq!(with_drive.switches.len(), without.switches.len());
    assert!(without.switches.len() >= 2);
    for (s, t) in with_drive.switches.iter().zip(&without.switches) {
        assert!((s.time - t.time).abs() < 1e-12);
    }
}

/// Freeplay and the power limits in one run: both kinds of switches occur, the voltage
/// stays within ±V_lim and the current within ±I_lim (to rounding).
#[test]
fn freeplay_and_power_limits_together() {
    let fp = Freeplay {
        half_gap: 0.02,
        preload: 0.0,
        contact_stiffness: 10.0,
        nominal_stiffness: 10.0,
    };
    let lp = NonlinearLoop::new(servo(), &NonlinearSignals::default(), Some(fp), None)
        .unwrap()
        .with_power_limits(LIMITS, &DriveSignals::default())
        .unwrap();
    let opts = SimOptions {
        record_states: true,
        ..SimOptions::new(0.4, 1e-3)
    };
    let cmd = Command::Step {
        amplitude: 1.0,
        start_time: 0.01,
    };
    let sim = simulate_nonlinear(&lp, &cmd, None, &opts).unwrap();
    assert!(
        sim.switches
            .iter()
            .any(|s| s.from.freeplay != s.to.freeplay)
    );
    assert!(sim.switches.iter().any(|s| s.from.limiter != s.to.limiter));
    let volt = sim.history.signal("voltage_applied").unwrap();
    assert!(volt.iter().all(|v| v.abs() <= 6.0 + 1e-9));
    let current = sim.history.signal("state:current").unwrap();
    assert!(current.iter().all(|i| i.abs() <= 2.0 + 1e-9));
    let bad = NonlinearLoop::new(servo(), &NonlinearSignals::default(), Some(fp), None)
        .unwrap()
        .with_power_limits(
            PowerLimits {
                voltage_limit: 0.0,
                current_limit: 2.0,
                current_loop_bandwidth: None,
            },
            &DriveSignals::default(),
        );
    assert!(bad.is_err());
}

/// The drive needs V_d independent of the freeplay torque. An interconnection leaves that
/// feedthrough at rounding level (1.5e-13 V/(N·m) against K_P = 20 V/rad was seen on a user's
/// fin): accepted, zeroed, and the march is the exact plant's to 1e-12; a feedthrough a model
/// really has (1e-3 of K_P) is refused, naming both signals.
#[test]
fn rounding_level_feedthrough_is_accepted_and_a_real_one_refused() {
    let cmd = Command::Step {
        amplitude: 1.0,
        start_time: 0.01,
    };
    let opts = SimOptions::new(0.2, 1e-3);
    let fp = Freeplay {
        half_gap: 0.02,
        preload: 0.0,
        contact_stiffness: 10.0,
        nominal_stiffness: 10.0,
    };
    let with_feedthrough = |value: f64| {
        let mut p = servo();
        p.d[(0, 2)] = value;
        NonlinearLoop::new(p, &NonlinearSignals::default(), Some(fp), None)
            .unwrap()
            .with_power_limits(LIMITS, &DriveSignals::default())
    };
    let exact = simulate_nonlinear(&with_feedthrough(0.0).unwrap(), &cmd, None, &opts).unwrap();
    let rounded =
        simulate_nonlinear(&with_feedthrough(1.5e-13).unwrap(), &cmd, None, &opts).unwrap();
    let (a, b) = (
        exact.history.signal("theta_load").unwrap(),
        rounded.history.signal("theta_load").unwrap(),
    );
    assert!(max_diff(a, b) < 1e-12, "{}", max_diff(a, b));
    let refused = with_feedthrough(1e-3 * KP).err().unwrap().to_string();
    assert!(
        refused.contains("feedthrough of `voltage_demand` from `freeplay_torque`"),
        "{refused}"
    );
}

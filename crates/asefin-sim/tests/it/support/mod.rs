//! Test plants built from first principles (not from asefin-actuator): a DC motor
//! L di/dt = V − R i − K_b ω_m, J ω̇_m = K_t i − c ω_m − T_shaft/N, a transmission of ratio N,
//! optionally a flexible fin (torsional shaft k_s, c_s to a fin inertia J_f with an aerodynamic
//! spring k_a), and a PD controller V_d = K_P (θ_com − θ_meas) + K_D (θ̇_com − θ̇_meas).
#![allow(dead_code, clippy::unwrap_used)]

use asefin_core::{Mat, StateSpace};
use asefin_sim::{LoopSignals, PowerLimitedLoop, PowerLimits, TimeHistory};

/// Motor, transmission and controller parameters (SI).
#[derive(Debug, Clone, Copy)]
pub struct Motor {
    pub r: f64,
    pub l: f64,
    pub kt: f64,
    pub kb: f64,
    pub j: f64,
    pub c: f64,
    pub n: f64,
    pub kp: f64,
    pub kd: f64,
}

/// Catalogue-like servo: 1 Ω, 0.3 mH, K_t = K_b = 0.04, J = 1.2e-5 kg m², N = 80.
pub const MOTOR: Motor = Motor {
    r: 1.0,
    l: 3e-4,
    kt: 0.04,
    kb: 0.04,
    j: 1.2e-5,
    c: 1e-5,
    n: 80.0,
    kp: 200.0,
    kd: 2.0,
};

/// Rigid closed loop of eq 24 with the ideal PD on the error (derivative of the command
/// included), realized with the state ξ = i − (K_D/L) θ_com (so that ξ̇ has no θ̇_com term).
/// States [ξ, θ_m, ω_m]; input `theta_com`; output `fin_angle` = θ_m/N.
pub fn rigid_eq24_loop(m: &Motor) -> StateSpace {
    let Motor {
        r,
        l,
        kt,
        kb,
        j,
        c,
        n,
        kp,
        kd,
    } = *m;
    // L ξ̇ = K_P(θc − θm/N) − K_D ωm/N − R(ξ + K_D θc/L) − K_b ωm
    // J ω̇m = K_t (ξ + K_D θc/L) − c ωm
    let a = Mat::from_fn(3, 3, |p, q| {
        [
            [-r / l, -kp / (n * l), -(kd / n + kb) / l],
            [0.0, 0.0, 1.0],
            [kt / j, 0.0, -c / j],
        ][p][q]
    });
    let b = Mat::from_fn(3, 1, |p, _| {
        [(kp - r * kd / l) / l, 0.0, kt * kd / (l * j)][p]
    });
    let cm = Mat::from_fn(1, 3, |_, q| [0.0, 1.0 / n, 0.0][q]);
    StateSpace::new(a, b, cm, Mat::zeros(1, 1))
        .unwrap()
        .with_names(
            ["xi", "motor_angle", "motor_speed"],
            ["theta_com"],
            ["fin_angle"],
        )
        .unwrap()
}

/// Flexible fin parameters: fin inertia, shaft stiffness/damping, aerodynamic spring.
#[derive(Debug, Clone, Copy)]
pub struct Fin {
    pub jf: f64,
    pub ks: f64,
    pub cs: f64,
    pub ka: f64,
}

/// J_f = 2e-4 kg m², k_s = 300 N m/rad (≈ 195 Hz on the clamped shaft), c_s small, k_a = 5.
pub const FIN: Fin = Fin {
    jf: 2e-4,
    ks: 300.0,
    cs: 0.005,
    ka: 5.0,
};

/// Which angle the PD measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sensor {
    /// θ_m/N (AEM1-like).
    Transmission,
    /// θ_f (AEM2-like).
    FinRoot,
}

/// Open plant for the power-limited loop: states [current, θ_m, ω_m, θ_f, ω_f]; inputs
/// [theta_com, command_rate, voltage]; outputs [transmission_angle, fin_angle, voltage_demand,
/// current, motor_speed].
pub fn flexible_plant(m: &Motor, f: &Fin, sensor: Sensor) -> StateSpace {
    let Motor {
        r,
        l,
        kt,
        kb,
        j,
        c,
        n,
        kp,
        kd,
    } = *m;
    let Fin { jf, ks, cs, ka } = *f;
    // Shaft torque on the fin T = k_s(θm/N − θf) + c_s(ωm/N − ωf); reaction on the motor −T/N.
    let mut a = Mat::<f64>::zeros(5, 5);
    a[(0, 0)] = -r / l;
    a[(0, 2)] = -kb / l;
    a[(1, 2)] = 1.0;
    a[(2, 0)] = kt / j;
    a[(2, 1)] = -ks / (n * n * j);
    a[(2, 2)] = -c / j - cs / (n * n * j);
    a[(2, 3)] = ks / (n * j);
    a[(2, 4)] = cs / (n * j);
    a[(3, 4)] = 1.0;
    a[(4, 1)] = ks / (n * jf);
    a[(4, 2)] = cs / (n * jf);
    a[(4, 3)] = -(ks + ka) / jf;
    a[(4, 4)] = -cs / jf;
    let mut b = Mat::<f64>::zeros(5, 3);
    b[(0, 2)] = 1.0 / l;
    // Measured angle and its rate as rows over the state.
    let (meas, meas_rate): ([f64; 5], [f64; 5]) = match sensor {
        Sensor::Transmission => ([0.0, 1.0 / n, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0 / n, 0.0, 0.0]),
        Sensor::FinRoot => ([0.0, 0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 0.0, 1.0]),
    };
    let cm = Mat::from_fn(5, 5, |p, q| match p {
        0 => [0.0, 1.0 / n, 0.0, 0.0, 0.0][q],
        1 => [0.0, 0.0, 0.0, 1.0, 0.0][q],
        2 => -kp * meas[q] - kd * meas_rate[q],
        3 => [1.0, 0.0, 0.0, 0.0, 0.0][q],
        _ => [0.0, 0.0, 1.0, 0.0, 0.0][q],
    });
    let mut d = Mat::<f64>::zeros(5, 3);
    d[(2, 0)] = kp;
    d[(2, 1)] = kd;
    StateSpace::new(a, b, cm, d)
        .unwrap()
        .with_names(
            [
                "current",
                "motor_angle",
                "motor_speed",
                "fin_angle_state",
                "fin_speed",
            ],
            ["theta_com", "command_rate", "voltage"],
            [
                "transmission_angle",
                "fin_angle",
                "voltage_demand",
                "current",
                "motor_speed",
            ],
        )
        .unwrap()
}

/// The power-limited loop's signals of [`flexible_plant`]: the default names and its
/// `command_rate` input.
pub fn rate_signals() -> LoopSignals {
    LoopSignals {
        command_rate: Some("command_rate".into()),
        ..LoopSignals::default()
    }
}

/// The power-limited loop of [`flexible_plant`] with [`MOTOR`], [`FIN`], the PD measuring at
/// `sensor`, and `limits`.
pub fn flexible_loop(sensor: Sensor, limits: PowerLimits) -> PowerLimitedLoop {
    PowerLimitedLoop::new(
        flexible_plant(&MOTOR, &FIN, sensor),
        &rate_signals(),
        limits,
    )
    .unwrap()
}

/// A 24 V rail and a 4 A current limit, held exactly (no current loop).
pub const LIMITS_24_V_4_A: PowerLimits = PowerLimits {
    voltage_limit: 24.0,
    current_limit: 4.0,
    current_loop_bandwidth: None,
};

/// The largest |reference\[k\]\[column\] − signal\[k\]| over the samples of a [`rk4_march`]
/// result (column 0 the transmission angle, 1 the current) against a simulated signal.
pub fn max_rk4_difference(reference: &[[f64; 2]], column: usize, signal: &[f64]) -> f64 {
    reference
        .iter()
        .zip(signal)
        .map(|(r, a)| (r[column] - a).abs())
        .fold(0.0, f64::max)
}

/// The largest differences of a [`rk4_march`] result from the `transmission_angle` and the
/// `current` of `history` (checked to have its samples), over `angle_scale` and
/// `current_scale`.
pub fn rk4_differences(
    reference: &[[f64; 2]],
    history: &TimeHistory,
    angle_scale: f64,
    current_scale: f64,
) -> (f64, f64) {
    let angle = history.signal("transmission_angle").unwrap();
    let current = history.signal("current").unwrap();
    assert_eq!(reference.len(), angle.len());
    (
        max_rk4_difference(reference, 0, angle) / angle_scale,
        max_rk4_difference(reference, 1, current) / current_scale,
    )
}

/// Fixed-step classical RK4 on ẋ = A x + B [θ; θ̇; V] of a power-limited loop's plant (the
/// test plants' state order: current, motor angle, motor speed, …), with θ_com = `command(t)`
/// held over each step (evaluated at its middle, so command switches on step boundaries are
/// exact), θ̇_com = 0, and the applied voltage V = `drive(V_d, x)` evaluated pointwise: the
/// brute-force method the exact, event-located runs are checked against. Returns
/// (transmission angle, current) at t = 0 and every `out_every` steps.
pub fn rk4_march(
    lp: &asefin_sim::PowerLimitedLoop,
    command: impl Fn(f64) -> f64,
    drive: impl Fn(f64, &[f64]) -> f64,
    duration: f64,
    h: f64,
    out_every: usize,
) -> Vec<[f64; 2]> {
    let p = lp.plant();
    let n = p.nstates();
    let f = |theta: f64, x: &[f64], xd: &mut [f64]| {
        let vd: f64 = (0..n).map(|j| p.c[(2, j)] * x[j]).sum::<f64>() + p.d[(2, 0)] * theta;
        let v = drive(vd, x);
        for r in 0..n {
            xd[r] = (0..n).map(|j| p.a[(r, j)] * x[j]).sum::<f64>()
                + p.b[(r, 0)] * theta
                + p.b[(r, 2)] * v;
        }
    };
    let steps = (duration / h).round() as usize;
    let mut x = vec![0.0; n];
    let [mut k1, mut k2, mut k3, mut k4, mut xt] = std::array::from_fn(|_| vec![0.0; n]);
    let mut out = vec![[x[1] / MOTOR.n, x[0]]];
    for s in 0..steps {
        let theta = command((s as f64 + 0.5) * h);
        f(theta, &x, &mut k1);
        (0..n).for_each(|r| xt[r] = x[r] + 0.5 * h * k1[r]);
        f(theta, &xt, &mut k2);
        (0..n).for_each(|r| xt[r] = x[r] + 0.5 * h * k2[r]);
        f(theta, &xt, &mut k3);
        (0..n).for_each(|r| xt[r] = x[r] + h * k3[r]);
        f(theta, &xt, &mut k4);
        (0..n).for_each(|r| x[r] += h / 6.0 * (k1[r] + 2.0 * k2[r] + 2.0 * k3[r] + k4[r]));
        if (s + 1) % out_every == 0 {
            out.push([x[1] / MOTOR.n, x[0]]);
        }
    }
    out
}

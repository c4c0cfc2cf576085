//! Linear simulation against closed-form responses.
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_core::{Mat, StateSpace, c64};
use asefin_sim::{Command, Hold, SimOptions, TimeHistory, simulate_linear};
use support::{MOTOR, rigid_eq24_loop};

/// Roots of a real polynomial (coefficients highest degree first) by Durand–Kerner iteration
/// (independent of any eigen-solver), polished by Newton steps.
fn roots(coeffs: &[f64]) -> Vec<c64> {
    let n = coeffs.len() - 1;
    let monic: Vec<f64> = coeffs.iter().map(|c| c / coeffs[0]).collect();
    let eval = |z: c64| monic.iter().fold(c64::new(0.0, 0.0), |acc, &c| acc * z + c);
    let deriv = |z: c64| {
        monic[..n]
            .iter()
            .enumerate()
            .fold(c64::new(0.0, 0.0), |acc, (k, &c)| {
                acc * z + c * (n - k) as f64
            })
    };
    let scale = monic.iter().skip(1).map(|c| c.abs()).fold(0.0, f64::max) + 1.0;
    let mut z: Vec<c64> = (0..n)
        .map(|k| {
            c64::from_polar(
                scale * 0.9,
                0.4 + 2.0 * std::f64::consts::PI * k as f64 / n as f64,
            )
        })
        .collect();
    for _ in 0..2000 {
        for i in 0..n {
            let mut den = c64::new(1.0, 0.0);
            for j in 0..n {
                if i != j {
                    den *= z[i] - z[j];
                }
            }
            let step = eval(z[i]) / den;
            z[i] -= step;
        }
    }
    for zi in &mut z {
        for _ in 0..5 {
            *zi -= eval(*zi) / deriv(*zi);
        }
    }
    z
}

fn poly_eval(coeffs: &[f64], z: c64) -> c64 {
    coeffs
        .iter()
        .fold(c64::new(0.0, 0.0), |acc, &c| acc * z + c)
}

/// The largest |y(t) − `exact`(t)| of the output `name` of `h` over its samples.
fn max_error(h: &TimeHistory, name: &str, exact: impl Fn(f64) -> f64) -> f64 {
    h.time
        .iter()
        .zip(h.signal(name).unwrap())
        .map(|(&t, &v)| (v - exact(t)).abs())
        .fold(0.0, f64::max)
}

/// Source: eq 24 of the paper, θ/θ_com = (K_D K_t s + K_P K_t)/(N J L s³ + N(J R + c L) s² +
/// (N(K_b K_t + c R) + K_t K_D) s + K_P K_t); its unit-step response by partial fractions,
/// y(t) = N(0)/D(0) + Σ_k N(p_k)/(p_k D'(p_k)) e^{p_k t}, with the poles p_k from the
/// polynomial's roots (Durand–Kerner). The simulation (ZOH, exact for a step) must agree to 1e-8.
#[test]
fn rigid_loop_step_equals_eq24_partial_fractions() {
    let m = MOTOR;
    let num = [m.kd * m.kt, m.kp * m.kt];
    let den = [
        m.n * m.j * m.l,
        m.n * (m.j * m.r + m.c * m.l),
        m.n * (m.kb * m.kt + m.c * m.r) + m.kt * m.kd,
        m.kp * m.kt,
    ];
    let dden = [3.0 * den[0], 2.0 * den[1], den[2]];
    let poles = roots(&den);
    for p in &poles {
        assert!(poly_eval(&den, *p).norm() < 1e-9 * den[3], "root {p}");
        assert!(p.re < 0.0);
    }
    let analytic = |t: f64| -> f64 {
        let mut y = c64::new(num[1] / den[3], 0.0);
        for &p in &poles {
            y += poly_eval(&num, p) / (p * poly_eval(&dden, p)) * (p * t).exp();
        }
        y.re
    };
    let sys = rigid_eq24_loop(&m);
    for hold in [Hold::Zero, Hold::First] {
        let mut opts = SimOptions::new(0.1, 1e-4);
        opts.hold = hold;
        let h = simulate_linear(
            &sys,
            &[(
                "theta_com",
                Command::Step {
                    amplitude: 1.0,
                    start_time: 0.0,
                },
            )],
            &opts,
        )
        .unwrap();
        let y = h.signal("fin_angle").unwrap();
        let err = max_error(&h, "fin_angle", analytic);
        eprintln!("eq 24 step, {hold:?}: max |y − y_analytic| = {err:.2e} rad");
        assert!(err < 1e-8, "{hold:?}: max error {err:e}");
        // The response is non-trivial: it overshoots or at least reaches the command.
        assert!(y.iter().cloned().fold(0.0, f64::max) > 0.9);
    }
}

/// Source: the double integrator ẍ = u driven by the ramp u = a t (from t₀ = 0.02 s, a knot on
/// the grid): x = a (t − t₀)³/6 exactly; the first-order hold is exact for it, the zero-order
/// hold is not (error O(h)).
#[test]
fn first_order_hold_is_exact_for_ramps() {
    let a = Mat::from_fn(2, 2, |i, j| if i == 0 && j == 1 { 1.0 } else { 0.0 });
    let b = Mat::from_fn(2, 1, |i, _| if i == 1 { 1.0 } else { 0.0 });
    let c = Mat::from_fn(1, 2, |_, j| if j == 0 { 1.0 } else { 0.0 });
    let sys = StateSpace::new(a, b, c, Mat::zeros(1, 1)).unwrap();
    let ramp = Command::Ramp {
        slope: 3.0,
        start_time: 0.02,
        final_value: None,
    };
    let mut opts = SimOptions::new(0.2, 1e-3);
    let h = simulate_linear(&sys, &[("u0", ramp.clone())], &opts).unwrap();
    let exact = |t: f64| {
        if t > 0.02 {
            3.0 * (t - 0.02f64).powi(3) / 6.0
        } else {
            0.0
        }
    };
    let err = max_error(&h, "y0", exact);
    assert!(err < 1e-14, "FOH error {err:e}");
    opts.hold = Hold::Zero;
    let hz = simulate_linear(&sys, &[("u0", ramp)], &opts).unwrap();
    let ez = max_error(&hz, "y0", exact);
    assert!(ez > 1e-6, "ZOH should not be exact for a ramp: {ez:e}");
}

/// Source: unknown input names are reported with the available ones.
#[test]
fn unknown_input_is_an_error() {
    let sys = rigid_eq24_loop(&MOTOR);
    let err = simulate_linear(
        &sys,
        &[(
            "nope",
            Command::Step {
                amplitude: 1.0,
                start_time: 0.0,
            },
        )],
        &SimOptions::new(0.01, 1e-3),
    )
    .unwrap_err();
    assert!(err.to_string().contains("theta_com"), "{err}");
    assert!(SimOptions::new(0.0105, 1e-3).steps().is_err());
}

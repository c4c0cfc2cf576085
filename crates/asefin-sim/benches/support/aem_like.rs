//! An AEM1-sized power-limited plant built from first principles for the benchmark (the sim
//! crate does not depend on asefin-actuator/asefin-statespace): the fin rotation θ_c plus five
//! elastic modes, Roger aerodynamics with four lags on all six coordinates, and the DC motor
//! with transmission and PD on θ_c.
//!
//! Coordinates η = [θ_c, ζ₁..ζ₅]:
//!
//! ```text
//! M η̈ + C η̇ + K η = e_c N η_tr K_t i + q (A₀ η + A₁ (b/U) η̇ + Σ_n A_{n+2} x_n)
//! ẋ_n = −(U/b) β_n x_n + η̇,   L di/dt = V − R i − K_b N θ̇_c,
//! V_d = K_P (θ_com − θ_c) + K_D (θ̇_com − θ̇_c)
//! ```
//!
//! States [i, η, η̇, x₁..x₄]: 1 + 6 + 6 + 24 = 37. The aerodynamic matrices are deterministic
//! pseudo-random with reference-fin magnitudes (dynamic pressure 38 kPa, aerodynamic stiffness
//! about 10 % of the structural one).
#![allow(dead_code, clippy::unwrap_used)]

use asefin_core::{Mat, StateSpace};
use asefin_testing::random::Lcg;

/// Parameters quoted in the validation draft.
pub const ELASTIC_HZ: [f64; 5] = [150.0, 420.0, 730.0, 1100.0, 1500.0];
/// Roger lag roots β_n.
pub const LAGS: [f64; 4] = [0.2, 0.5, 1.0, 1.5];

/// The open plant: inputs [theta_com, command_rate, voltage]; outputs [transmission_angle,
/// voltage_demand, current, hinge_moment, zeta_1..5].
pub fn aem_like_plant() -> StateSpace {
    let (r, l, kt, kb, jm, cm) = (1.0, 3e-4, 0.04, 0.04, 1.2e-5, 1e-5);
    let (n_tr, eta) = (80.0, 0.85);
    let (kp, kd) = (300.0, 3.0);
    let (q, u_over_b) = (38_000.0, 2_500.0);
    let nq = 6;
    let jfin = 2e-4;
    let modal_mass = 1e-3;
    // Structural matrices of η; the motor side is reflected onto θ_c.
    let mut m = Mat::<f64>::zeros(nq, nq);
    let mut k = Mat::<f64>::zeros(nq, nq);
    let mut c = Mat::<f64>::zeros(nq, nq);
    m[(0, 0)] = jfin + jm * n_tr * n_tr * eta;
    c[(0, 0)] = cm * n_tr * n_tr * eta;
    for (s, f) in ELASTIC_HZ.iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f;
        m[(s + 1, s + 1)] = modal_mass;
        k[(s + 1, s + 1)] = modal_mass * w * w;
        c[(s + 1, s + 1)] = 2.0 * 0.02 * modal_mass * w;
        let coupling = 0.2 * (jfin * modal_mass).sqrt() * if s % 2 == 0 { 1.0 } else { -1.0 };
        m[(0, s + 1)] = coupling;
        m[(s + 1, 0)] = coupling;
    }
    // Aerodynamic matrices per unit q [N m / unit]; hinge moment stiffness ≈ −3e-4·q.
    let mut rng = Lcg(20130611);
    let scale = |i: usize, j: usize| {
        let ki = if i == 0 { 3e-4 } else { 0.1 * k[(i, i)] / q };
        let kj = if j == 0 { 3e-4 } else { 0.1 * k[(j, j)] / q };
        (ki * kj).sqrt()
    };
    let mut a_mats: Vec<Mat<f64>> = Vec::new();
    for level in 0..2 + LAGS.len() {
        let factor = [1.0, 0.3, 0.5, 0.4, 0.3, 0.2][level];
        a_mats.push(Mat::from_fn(nq, nq, |i, j| {
            let v = rng.next() * scale(i, j) * factor;
            if i == j && level <= 1 {
                -v.abs() * 2.0
            } else {
                v
            }
        }));
    }
    // Assemble first-order form. States: [i, η(6), η̇(6), lags(4×6)].
    let ns = 1 + 2 * nq + LAGS.len() * nq;
    let (ii, pos, vel, lag0) = (0, 1, 1 + nq, 1 + 2 * nq);
    let minv =
        asefin_core::linalg::solve(m.as_ref(), Mat::<f64>::identity(nq, nq).as_ref(), "mass")
            .unwrap();
    let mut a = Mat::<f64>::zeros(ns, ns);
    let mut b = Mat::<f64>::zeros(ns, 3);
    // Force f = −K η − C η̇ + q(A0 η + A1 (b/U) η̇ + Σ A_n x_n) + e_c N η K_t i.
    let mut fpos = Mat::<f64>::zeros(nq, nq);
    let mut fvel = Mat::<f64>::zeros(nq, nq);
    for i in 0..nq {
        for j in 0..nq {
            fpos[(i, j)] = -k[(i, j)] + q * a_mats[0][(i, j)];
            fvel[(i, j)] = -c[(i, j)] + q * a_mats[1][(i, j)] / u_over_b;
        }
    }
    for i in 0..nq {
        for j in 0..nq {
            let (mut sp, mut sv) = (0.0, 0.0);
            for p in 0..nq {
                sp += minv[(i, p)] * fpos[(p, j)];
                sv += minv[(i, p)] * fvel[(p, j)];
            }
            a[(vel + i, pos + j)] = sp;
            a[(vel + i, vel + j)] = sv;
            for (nl, _) in LAGS.iter().enumerate() {
                let mut sl = 0.0;
                for p in 0..nq {
                    sl += minv[(i, p)] * q * a_mats[2 + nl][(p, j)];
                }
                a[(vel + i, lag0 + nl * nq + j)] = sl;
            }
        }
        a[(vel + i, ii)] = minv[(i, 0)] * n_tr * eta * kt;
        a[(pos + i, vel + i)] = 1.0;
    }
    for (nl, beta) in LAGS.iter().enumerate() {
        for j in 0..nq {
            a[(lag0 + nl * nq + j, lag0 + nl * nq + j)] = -u_over_b * beta;
            a[(lag0 + nl * nq + j, vel + j)] = 1.0;
        }
    }
    a[(ii, ii)] = -r / l;
    a[(ii, vel)] = -kb * n_tr / l;
    b[(ii, 2)] = 1.0 / l;
    // Outputs.
    let no = 4 + 5;
    let mut cmat = Mat::<f64>::zeros(no, ns);
    let mut d = Mat::<f64>::zeros(no, 3);
    cmat[(0, pos)] = 1.0;
    cmat[(1, pos)] = -kp;
    cmat[(1, vel)] = -kd;
    d[(1, 0)] = kp;
    d[(1, 1)] = kd;
    cmat[(2, ii)] = 1.0;
    // Hinge moment on the fin: the aerodynamic moment on θ_c.
    for j in 0..nq {
        cmat[(3, pos + j)] = q * a_mats[0][(0, j)];
        cmat[(3, vel + j)] = q * a_mats[1][(0, j)] / u_over_b;
        for nl in 0..LAGS.len() {
            cmat[(3, lag0 + nl * nq + j)] = q * a_mats[2 + nl][(0, j)];
        }
    }
    for s in 0..5 {
        cmat[(4 + s, pos + 1 + s)] = 1.0;
    }
    let mut states = vec!["current".to_string()];
    states.extend((0..nq).map(|j| format!("eta{j}")));
    states.extend((0..nq).map(|j| format!("eta{j}_dot")));
    for nl in 0..LAGS.len() {
        states.extend((0..nq).map(|j| format!("lag{nl}_{j}")));
    }
    let mut outputs: Vec<String> = [
        "transmission_angle",
        "voltage_demand",
        "current",
        "hinge_moment",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    outputs.extend((1..=5).map(|s| format!("zeta_{s}")));
    StateSpace::new(a, b, cmat, d)
        .unwrap()
        .with_names(
            states,
            vec!["theta_com".into(), "command_rate".into(), "voltage".into()],
            outputs,
        )
        .unwrap()
}

//! What the test modules share: the test fin's hinge inertia, the rigid loop around it in
//! vacuo, and the closed form of the paper's eq (24).

#![allow(clippy::unwrap_used)]

use asefin_actuator::ActuatorParameters;
use asefin_actuator::topology::{self, ActuatorLoop, RigidFin};
use asefin_core::c64;
use asefin_statespace::TransferFunction;

/// Hinge inertia of the test fin [kg·m²].
pub const J_FIN: f64 = 2e-4;

/// Horner evaluation, coefficients highest power first.
pub fn poly_eval(p: &[f64], s: c64) -> c64 {
    p.iter().fold(c64::new(0.0, 0.0), |acc, &a| acc * s + a)
}

/// Eq (24) coefficients (ascending powers), normalized to a monic denominator.
pub fn eq24(p: &ActuatorParameters, j_total: f64) -> (Vec<f64>, Vec<f64>) {
    let (m, n) = (&p.motor, p.transmission.gear_ratio);
    let (kp, kd) = (p.controller.kp(), p.controller.kd());
    let (r, l, kt, kb, c) = (
        m.resistance,
        m.inductance,
        m.torque_constant,
        m.back_emf_constant,
        m.viscous_damping,
    );
    let a3 = n * j_total * l;
    let den = vec![
        kp * kt / a3,
        (n * (kb * kt + c * r) + kt * kd) / a3,
        n * (j_total * r + c * l) / a3,
        1.0,
    ];
    let num = vec![kp * kt / a3, kd * kt / a3, 0.0, 0.0];
    (num, den)
}

/// Eq (24) evaluated at `s`: the ratio of the [`eq24`] polynomials, J = `j_total`.
pub fn eq24_at(p: &ActuatorParameters, j_total: f64, s: c64) -> c64 {
    let (mut num, mut den) = eq24(p, j_total);
    num.reverse();
    den.reverse();
    poly_eval(&num, s) / poly_eval(&den, s)
}

/// The test fin ([`J_FIN`]) with the steady aerodynamic hinge stiffness `k_a` \[N·m/rad\]
/// (restoring when negative).
pub fn sprung_fin(k_a: f64) -> RigidFin {
    RigidFin {
        hinge_inertia: J_FIN,
        steady_hinge_stiffness: k_a,
    }
}

/// The rigid topology of `p` around the test fin in vacuo ([`J_FIN`], no hinge stiffness).
pub fn rigid_in_vacuum(p: &ActuatorParameters) -> ActuatorLoop {
    topology::rigid(p, &RigidFin::in_vacuum(J_FIN)).unwrap()
}

/// The closed-loop transfer function θ_com → transmission output of `lp`.
pub fn transmission_tf(lp: &ActuatorLoop) -> TransferFunction {
    lp.closed_loop_transfer_function("transmission_output")
        .unwrap()
}

//! The topologies around the aeroelastic state space of asefin-statespace
//! (`aeroelastic_state_space`, eqs 8–18): the reduction to eq (24) (docs/theory.md §6) and the
//! consistency of the rigid steady-aerodynamics model with AEM1 at n_s = 0.

#![allow(clippy::unwrap_used)]

use asefin_actuator::ActuatorParameters;
use asefin_actuator::topology::{self, RigidFin};
use asefin_core::{Mat, StateSpace, c64};
use asefin_rfa::RfaModel;
use asefin_statespace::{FlightCondition, StructuralPartition, aeroelastic_state_space};

use crate::support::{J_FIN, eq24_at, rigid_in_vacuum, transmission_tf};

fn structure(ns: usize) -> StructuralPartition {
    StructuralPartition {
        m_cc: J_FIN,
        m_cs: Mat::from_fn(1, ns, |_, j| 3e-4 / (j + 1) as f64),
        m_ss: Mat::from_fn(ns, ns, |i, j| if i == j { 1.5e-3 } else { 0.0 }),
        c_ss: Mat::from_fn(
            ns,
            ns,
            |i, j| if i == j { 0.02 * (i + 1) as f64 } else { 0.0 },
        ),
        k_ss: Mat::from_fn(ns, ns, |i, j| {
            if i == j {
                4.0e3 * ((i + 1) * (i + 1)) as f64
            } else {
                0.0
            }
        }),
        root_rotation: (0..ns).map(|i| 0.3 / (i + 1) as f64).collect(),
        output_shapes: None,
    }
}

/// Quasi-steady Roger model (A0 only, A0_cc = `a0_cc`); reference semichord [`SEMICHORD`].
/// Reference semichord of the test models [m].
const SEMICHORD: f64 = 0.075;

fn quasi_steady_rfa(ns: usize, a0_cc: f64) -> RfaModel {
    let n = ns + 1;
    RfaModel::roger(
        vec![],
        vec![
            Mat::from_fn(n, n, |i, j| if i == 0 && j == 0 { a0_cc } else { 0.0 }),
            Mat::zeros(n, n),
            Mat::zeros(n, n),
        ],
    )
    .unwrap()
}

/// The assembled aeroelastic state space of [`structure`]`(ns)` with [`quasi_steady_rfa`]
/// `(ns, a0_cc)` at `flight`.
fn assembled(ns: usize, a0_cc: f64, flight: &FlightCondition) -> StateSpace {
    aeroelastic_state_space(
        &structure(ns),
        &quasi_steady_rfa(ns, a0_cc),
        SEMICHORD,
        flight,
    )
    .unwrap()
}

/// AEM1 on the assembled aeroelastic model with no elastic modes, in vacuo
/// (q = 0), has the eq-(24) closed loop: coefficients to 1e-10 relative.
#[test]
fn assembled_aem1_without_elastic_modes_in_vacuo_is_eq_24() {
    let p = ActuatorParameters::catalogue_example();
    let aero = assembled(0, 0.0, &FlightCondition::vacuum());
    let tf = transmission_tf(&topology::aem1(&p, &aero).unwrap());
    let tf_rigid = transmission_tf(&rigid_in_vacuum(&p));
    assert_eq!(tf.den.len(), 4);
    for (a, b) in tf.den.iter().zip(&tf_rigid.den) {
        assert!((a - b).abs() <= 1e-10 * b.abs(), "{a} vs {b}");
    }
    for (a, b) in tf.num.iter().zip(&tf_rigid.num) {
        assert!((a - b).abs() <= 1e-10 * b.abs(), "{a} vs {b}");
    }
    for w in [1.0, 100.0, 1e4] {
        let s = c64::new(0.0, w);
        let got = asefin_statespace::polynomial_eval(&tf.num, s)
            / asefin_statespace::polynomial_eval(&tf.den, s);
        let exact = eq24_at(&p, p.total_inertia_at_motor(J_FIN), s);
        assert!((got - exact).norm() < 1e-10 * exact.norm());
    }
}

/// The rigid-fin design model with k_a = q·Q_cc(0) and J_fin = M_cc equals AEM1 on the
/// assembled model with n_s = 0 and quasi-steady aerodynamics Q = A₀ (no A₁, A₂, lags): the
/// two routes to the same physics, compared on the closed-loop frequency response.
#[test]
fn rigid_model_equals_aem1_with_quasi_steady_aero_and_no_elastic_modes() {
    let p = ActuatorParameters::catalogue_example();
    let flight = FlightCondition::new(1.225, 250.0).unwrap();
    let q = 0.5 * 1.225 * 250.0 * 250.0;
    let a0_cc = -1.2e-3; // restoring: Q_cc(0) < 0 [N·m/rad per Pa]
    let aero = assembled(0, a0_cc, &flight);
    let aem1 = topology::aem1(&p, &aero).unwrap();
    let rigid = topology::rigid(&p, &RigidFin::from_gaf(J_FIN, q, a0_cc)).unwrap();
    let fr = |lp: &topology::ActuatorLoop, name: &str, w: f64| -> c64 {
        let g = asefin_statespace::FrequencyResponse::new(&lp.closed_loop).unwrap();
        let io = lp.closed_loop.output_index(name).unwrap();
        g.eval(w).unwrap()[(io, 0)]
    };
    for w in [0.5, 30.0, 300.0, 5e3] {
        for name in ["transmission_output", "hinge_moment", "current"] {
            let (a, b) = (fr(&aem1, name, w), fr(&rigid, name, w));
            // AEM1's hinge moment also carries the inertial −M_cc ζ̈_c term the rigid model
            // keeps in J_total: compare the aerodynamic part only.
            let b = if name == "hinge_moment" {
                let s = c64::new(0.0, w);
                b - s * s * fr(&rigid, "transmission_output", w) * J_FIN
            } else {
                b
            };
            assert!(
                (a - b).norm() <= 1e-9 * b.norm(),
                "{name} at {w}: {a} vs {b}"
            );
        }
    }
}

/// Three elastic modes with quasi-steady aerodynamics at sea level: AEM1 and AEM2 built on the
/// assembled model are well posed, pass through every aeroelastic output, and differ (AEM2
/// feeds back the twisted fin root).
#[test]
fn elastic_topologies_on_the_assembled_model() {
    let p = ActuatorParameters::catalogue_example();
    let flight = FlightCondition::new(1.225, 250.0).unwrap();
    let aero = assembled(3, -1.2e-3, &flight);
    let a1 = topology::aem1(&p, &aero).unwrap();
    let a2 = topology::aem2(&p, &aero).unwrap();
    for name in &aero.output_names {
        assert!(
            a1.closed_loop.output_index(name).is_some(),
            "{name} missing"
        );
    }
    assert_eq!(a1.closed_loop.nstates(), 3 + aero.nstates());
    let w = [50.0, 700.0, 2000.0];
    let f1 = a1.forward_path_frequency_response(&w).unwrap();
    let f2 = a2.forward_path_frequency_response(&w).unwrap();
    assert!((f1[2] - f2[2]).norm() > 1e-3 * f1[2].norm());
}

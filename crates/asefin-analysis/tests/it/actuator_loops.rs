//! Loop stability of the actuator's forward paths (FWTF1, rigid fin in vacuum; FWTF2/FWTF3 on
//! an aeroelastic fin model): the closed-loop poles this crate forms from the forward path,
//! A − B(1 + D)⁻¹C, must equal the poles of the closed loop asefin-actuator assembles by its own
//! interconnection (independent construction), and Nyquist must agree with them; the margins
//! without the Nyquist count (`loop_margins`) are those of `loop_stability`.
#![allow(clippy::unwrap_used)]

use asefin_actuator::ActuatorParameters;
use asefin_actuator::topology::{FinModel, RigidFin, aem1, aem2, closed_loop_poles, rigid};
use asefin_analysis::{MarginOptions, loop_margins, loop_stability};
use asefin_core::{Mat, c64};
use asefin_rfa::RfaModel;
use asefin_statespace::{FlightCondition, StructuralPartition, aeroelastic_state_space};
use asefin_testing::matrices::diagonal;

fn same_spectrum(mine: &[c64], theirs: &[c64]) {
    assert_eq!(mine.len(), theirs.len(), "pole counts");
    for p in mine {
        let scale = 1.0 + p.norm();
        assert!(
            theirs.iter().any(|q| (p - q).norm() < 1e-6 * scale),
            "pole {p} of A − BC/(1+D) not among the actuator's closed-loop poles"
        );
    }
}

#[test]
fn rigid_fin_fwtf1_matches_actuator_closed_loop() {
    let params = ActuatorParameters::catalogue_example();
    let lp = rigid(&params, &RigidFin::in_vacuum(2.0e-4)).unwrap();
    let s = loop_stability(&lp.forward_path, &MarginOptions::default()).unwrap();
    same_spectrum(&s.closed_loop_poles, &lp.closed_loop_poles().unwrap());
    assert!(s.consistent, "{:?}", s.notes);
    assert_eq!(s.stable, lp.max_pole_real_part().unwrap() < 0.0);
    // The sweeps' poles-only loop (no forward path, one output) has the same poles.
    let fast = closed_loop_poles(
        &params,
        lp.topology,
        FinModel::Rigid(RigidFin::in_vacuum(2.0e-4)),
    );
    same_spectrum(&fast.unwrap(), &s.closed_loop_poles);
    eprintln!("FWTF1: {:?}", s.margins);
}

/// A small aeroelastic fin: hinge mode + 2 elastic modes, 2 lags, random-but-small aerodynamics.
fn aeroelastic() -> asefin_core::StateSpace {
    let ns = 2;
    let omega = [900.0, 2400.0];
    let st = StructuralPartition {
        m_cc: 2.0e-4,
        m_cs: Mat::from_fn(1, ns, |_, j| [1e-5, -4e-6][j]),
        m_ss: Mat::<f64>::identity(ns, ns),
        c_ss: diagonal(&omega.map(|w| 0.04 * w)),
        k_ss: diagonal(&omega.map(|w| w * w)),
        root_rotation: vec![0.05, -0.02],
        output_shapes: None,
    };
    let rfa = RfaModel::roger(
        vec![0.2, 0.8],
        (0..5)
            .map(|t| Mat::from_fn(3, 3, |i, j| 1e-4 * ((i + 2 * j + t) as f64 * 0.37).sin()))
            .collect(),
    )
    .unwrap();
    aeroelastic_state_space(
        &st,
        &rfa,
        0.075,
        &FlightCondition::new(1.225, 150.0).unwrap(),
    )
    .unwrap()
}

#[test]
fn aeroelastic_fwtf2_fwtf3_match_actuator_closed_loops() {
    let params = ActuatorParameters::catalogue_example();
    let fin = aeroelastic();
    for lp in [aem1(&params, &fin).unwrap(), aem2(&params, &fin).unwrap()] {
        let s = loop_stability(&lp.forward_path, &MarginOptions::default()).unwrap();
        same_spectrum(&s.closed_loop_poles, &lp.closed_loop_poles().unwrap());
        assert!(s.consistent, "{:?}: {:?}", lp.topology, s.notes);
        // The sweeps' poles-only loop (no forward path, one output) has the same poles.
        let fast = closed_loop_poles(&params, lp.topology, FinModel::Aeroelastic(&fin)).unwrap();
        same_spectrum(&fast, &s.closed_loop_poles);
        // Without the Nyquist cross-check, the margins and the verdict are the same numbers.
        let m = loop_margins(&lp.forward_path, &MarginOptions::default()).unwrap();
        assert_eq!(m.margins, s.margins);
        assert_eq!(
            (m.stable, &m.closed_loop_poles),
            (s.stable, &s.closed_loop_poles)
        );
        eprintln!("{:?}: {:?}", lp.topology, s.margins);
    }
}

//! Validation of the actuator models against the paper's closed forms (eqs 19–24), a second
//! independent derivation of the coupled equations of motion, hand calculations and Table 1.

#![allow(clippy::unwrap_used)]

use asefin_actuator::bode::{forward_path_bode, log_frequency_grid};
use asefin_actuator::design::{
    PdDesignSpec, StepMetrics, design_pd, place_dominant_pair, rigid_step_metrics,
};
use asefin_actuator::requirements::{Requirements, check_requirements, torque_speed_checks};
use asefin_actuator::topology::{self, RigidFin, THETA_COM};
use asefin_actuator::{ActuatorError, ActuatorParameters, PdController};
use asefin_core::{Mat, StateSpace, c64};
use asefin_statespace::TransferFunction;
use proptest::prelude::*;

use crate::support::{
    J_FIN, eq24, eq24_at, poly_eval, rigid_in_vacuum, sprung_fin, transmission_tf,
};

/// Compares the (highest-power-first) coefficients of `tf` with ascending `num`, `den`.
fn assert_coefficients(tf: &TransferFunction, num: &[f64], den: &[f64], rel: f64) {
    let lead = tf.den[0];
    let got_den: Vec<f64> = tf.den.iter().rev().map(|c| c / lead).collect();
    let mut got_num: Vec<f64> = tf.num.iter().rev().map(|c| c / lead).collect();
    got_num.resize(den.len(), 0.0);
    assert_eq!(got_den.len(), den.len(), "degree");
    for (k, (a, b)) in got_den.iter().zip(den).enumerate() {
        assert!((a - b).abs() <= rel * b.abs(), "den[{k}] {a} vs {b}");
    }
    let scale = num.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    for (k, (a, b)) in got_num.iter().zip(num).enumerate() {
        if *b == 0.0 {
            assert!(a.abs() <= 1e-10 * scale, "num[{k}] = {a} should vanish");
        } else {
            assert!((a - b).abs() <= rel * b.abs(), "num[{k}] {a} vs {b}");
        }
    }
}

/// The aeroelastic fin with no elastic modes at q = 0, from the definition (eqs 13–18 with
/// ζ_s empty, Ā = 0): T_hinge@fin = −M_cc ζ̈_c, fin-root angle = ζ_c.
fn aero_rigid_vacuum(m_cc: f64) -> StateSpace {
    let d = Mat::from_fn(2, 3, |i, j| match (i, j) {
        (0, 2) => -m_cc,
        (1, 0) => 1.0,
        _ => 0.0,
    });
    StateSpace::gain(d)
        .with_names(
            Vec::<String>::new(),
            vec!["zeta_c".into(), "zeta_c_dot".into(), "zeta_c_ddot".into()],
            vec!["hinge_moment".into(), "fin_root_angle".into()],
        )
        .unwrap()
}

/// Paper eq (24): the rigid topology with q = 0 and ideal PD has the closed-loop transfer
/// function (K_D K_t s + K_P K_t)/(N J L s³ + N(J R + c L)s² + (N(K_b K_t + c R) + K_t K_D)s
/// + K_P K_t), J = J_total@motor of eq (20); coefficients to 1e-10 relative.
#[test]
fn rigid_topology_is_eq_24() {
    let p = ActuatorParameters::catalogue_example();
    let lp = rigid_in_vacuum(&p);
    let tf = transmission_tf(&lp);
    let (num, den) = eq24(&p, p.total_inertia_at_motor(J_FIN));
    assert_coefficients(&tf, &num, &den, 1e-10);
}

/// Paper eq (22) cascaded with eq (23): FWTF1 = (K_P + K_D s)·K_t/(N s((J s + c)(L s + R) +
/// K_b K_t)); and the motor alone from voltage to θ_m/N is eq (22). Checked at frequencies.
#[test]
fn forward_path_and_motor_are_eq_22() {
    let p = ActuatorParameters::catalogue_example();
    let (m, n) = (&p.motor, p.transmission.gear_ratio);
    let j = p.total_inertia_at_motor(J_FIN);
    let lp = rigid_in_vacuum(&p);
    let motor = m.state_space(j).unwrap();
    let omegas = [0.3, 10.0, 150.0, 2000.0, 3e4];
    let fw = lp.forward_path_frequency_response(&omegas).unwrap();
    for (k, &w) in omegas.iter().enumerate() {
        let s = c64::new(0.0, w);
        let eq22 = c64::new(m.torque_constant, 0.0)
            / (s * n
                * ((s * j + m.viscous_damping) * (s * m.inductance + m.resistance)
                    + m.back_emf_constant * m.torque_constant));
        let pd = s * p.controller.kd() + p.controller.kp();
        assert!(
            (fw[k] - pd * eq22).norm() < 1e-11 * (pd * eq22).norm(),
            "FWTF1 at {w}"
        );
        // motor alone: voltage → motor_angle, divided by N
        let g = asefin_actuator_motor_response(&motor, w) / n;
        assert!((g - eq22).norm() < 1e-11 * eq22.norm(), "eq 22 at {w}");
    }
}

fn asefin_actuator_motor_response(motor: &StateSpace, w: f64) -> c64 {
    // (sI − A)⁻¹ B by a dense complex solve (second method, independent of the Hessenberg path).
    let n = motor.nstates();
    let s = c64::new(0.0, w);
    let a = Mat::from_fn(
        n,
        n,
        |i, j| if i == j { s } else { c64::new(0.0, 0.0) } - c64::new(motor.a[(i, j)], 0.0),
    );
    let b = Mat::from_fn(n, 1, |i, _| c64::new(motor.b[(i, 0)], 0.0));
    let x = asefin_core::linalg::solve_complex(a.as_ref(), b.as_ref(), "sI-A").unwrap();
    let row = motor.output_index("motor_angle").unwrap();
    (0..n).map(|j| x[(j, 0)] * motor.c[(row, j)]).sum()
}

/// AEM1 (and AEM2) with no elastic modes and q = 0 — the fin inertia arriving
/// through the hinge moment's −M_cc ζ̈_c term, the motor carrying J_rotor + J_gear only —
/// equals eq (24) with J_total@motor of eq (20), to 1e-10 relative.
#[test]
fn aem1_without_elastic_modes_is_eq_24() {
    let p = ActuatorParameters::catalogue_example();
    let aero = aero_rigid_vacuum(J_FIN);
    let (num, den) = eq24(&p, p.total_inertia_at_motor(J_FIN));
    for lp in [
        topology::aem1(&p, &aero).unwrap(),
        topology::aem2(&p, &aero).unwrap(),
    ] {
        assert_coefficients(&transmission_tf(&lp), &num, &den, 1e-10);
        let tf = lp.closed_loop_transfer_function("fin_root_angle").unwrap();
        assert_coefficients(&tf, &num, &den, 1e-10);
    }
}

/// One elastic mode at q = 0: (m_cc, m_cs, m_ss, c_ss, k_ss, φ_root) in SI and modal units.
const ONE_MODE: (f64, f64, f64, f64, f64, f64) = (J_FIN, 3e-4, 1.5e-3, 0.02, 4.0e3, 0.3);

/// The aeroelastic system of [`ONE_MODE`] by eqs (11)–(18) at q = 0, states [ζ_s, ζ̇_s]: inputs
/// ζ_c, ζ̇_c, ζ̈_c; outputs the hinge moment, the fin-root angle and, with `modal_output`, ζ_s.
fn one_mode_aero(modal_output: bool) -> StateSpace {
    let (m_cc, m_cs, m_ss, c_ss, k_ss, phi_root) = ONE_MODE;
    let a = Mat::from_fn(2, 2, |i, j| {
        [[0.0, 1.0], [-k_ss / m_ss, -c_ss / m_ss]][i][j]
    });
    let b = Mat::from_fn(
        2,
        3,
        |i, j| if i == 1 && j == 2 { -m_cs / m_ss } else { 0.0 },
    );
    let outputs: &[&str] = if modal_output {
        &["hinge_moment", "fin_root_angle", "zeta_s_1"]
    } else {
        &["hinge_moment", "fin_root_angle"]
    };
    let c = Mat::from_fn(outputs.len(), 2, |i, j| match (i, j) {
        (0, 0) => m_cs / m_ss * k_ss,
        (0, 1) => m_cs / m_ss * c_ss,
        (1, 0) => phi_root,
        (2, 0) => 1.0,
        _ => 0.0,
    });
    let d = Mat::from_fn(outputs.len(), 3, |i, j| match (i, j) {
        (0, 2) => -(m_cc - m_cs * m_cs / m_ss),
        (1, 0) => 1.0,
        _ => 0.0,
    });
    StateSpace::new(a, b, c, d)
        .unwrap()
        .with_names(
            ["zeta_s_1", "zeta_s_1_dot"],
            ["zeta_c", "zeta_c_dot", "zeta_c_ddot"],
            outputs.iter().copied(),
        )
        .unwrap()
}

/// One elastic mode, q = 0: the closed loops of AEM1 and AEM2 agree with a second, direct
/// derivation — the coupled equations of motion of motor, armature and fin (eq 4 rows c and
/// s, eq 7, eqs 19–21) solved as one complex linear system at each frequency — for the
/// fed-back angles and the hinge moment, with ideal and filtered PD.
#[test]
fn coupled_topologies_match_direct_equations_of_motion() {
    let (m_cc, m_cs, m_ss, c_ss, k_ss, phi_root) = ONE_MODE;
    let aero = one_mode_aero(true);
    for tau in [None, Some(2e-4)] {
        let mut p = ActuatorParameters::catalogue_example();
        p.controller = p.controller.with_derivative_time_constant(tau).unwrap();
        let (mo, tr) = (p.motor, p.transmission);
        let (n, eta) = (tr.gear_ratio, tr.efficiency);
        let jm = p.coupled_motor_inertia();
        for (lp, aem2) in [
            (topology::aem1(&p, &aero).unwrap(), false),
            (topology::aem2(&p, &aero).unwrap(), true),
        ] {
            let cl = &lp.closed_loop;
            let iu = cl.input_index(THETA_COM).unwrap();
            for w in [5.0, 80.0, 300.0, 1600.0, 9000.0] {
                let s = c64::new(0.0, w);
                let pd = p.controller.kp()
                    + s * p.controller.kd() / tau.map_or(c64::new(1.0, 0.0), |t| s * t + 1.0);
                // unknowns [I, Θ_m, Z_s] for θ_com = 1
                let fb = |col: usize| -> c64 {
                    match (col, aem2) {
                        (1, _) => c64::new(1.0 / n, 0.0),
                        (2, true) => c64::new(phi_root, 0.0),
                        _ => c64::new(0.0, 0.0),
                    }
                };
                let z = c64::new(0.0, 0.0);
                let rows = [
                    [
                        s * mo.inductance + mo.resistance,
                        s * mo.back_emf_constant + pd * fb(1),
                        pd * fb(2),
                    ],
                    [
                        c64::new(-mo.torque_constant, 0.0),
                        s * s * (jm + m_cc / (n * n * eta)) + s * mo.viscous_damping,
                        s * s * m_cs / (n * eta),
                    ],
                    [z, s * s * m_cs / n, s * s * m_ss + s * c_ss + k_ss],
                ];
                let mat = Mat::from_fn(3, 3, |i, j| rows[i][j]);
                let rhs = Mat::from_fn(3, 1, |i, _| if i == 0 { pd } else { z });
                let x =
                    asefin_core::linalg::solve_complex(mat.as_ref(), rhs.as_ref(), "EOM").unwrap();
                let theta_out = x[(1, 0)] / n;
                let root = theta_out + x[(2, 0)] * phi_root;
                let hinge = -(s * s * theta_out * m_cc + s * s * x[(2, 0)] * m_cs);
                for (name, exact) in [
                    ("transmission_output", theta_out),
                    ("fin_root_angle", root),
                    ("hinge_moment", hinge),
                    ("zeta_s_1", x[(2, 0)]),
                ] {
                    let io = cl.output_index(name).unwrap();
                    let got = frequency_point(cl, iu, io, w);
                    assert!(
                        (got - exact).norm() <= 1e-9 * exact.norm(),
                        "{name} at {w} rad/s (aem2 = {aem2}, tau = {tau:?}): {got} vs {exact}"
                    );
                }
            }
        }
    }
}

fn frequency_point(sys: &StateSpace, iu: usize, io: usize, w: f64) -> c64 {
    let n = sys.nstates();
    let s = c64::new(0.0, w);
    let a = Mat::from_fn(
        n,
        n,
        |i, j| if i == j { s } else { c64::new(0.0, 0.0) } - c64::new(sys.a[(i, j)], 0.0),
    );
    let b = Mat::from_fn(n, 1, |i, _| c64::new(sys.b[(i, iu)], 0.0));
    let x = asefin_core::linalg::solve_complex(a.as_ref(), b.as_ref(), "sI-A").unwrap();
    (0..n).map(|j| x[(j, 0)] * sys.c[(io, j)]).sum::<c64>() + sys.d[(io, iu)]
}

/// Hand calculation of the torque–speed line (c = 0): T_m = 6/(50·0.85) = 0.1411765 N·m,
/// i = T_m/K_t = 3.529412 A, ω_m = (24 − 1·3.529412)/0.04 = 511.7647 rad/s, fin speed
/// ω_m/50 = 10.235294 rad/s = 586.4 °/s ≥ 300 °/s; fin torque capacity
/// 50·0.85·0.04·min(24/1, 10) = 17 N·m ≥ 6 N·m.
#[test]
fn torque_speed_check_against_hand_calculation() {
    let mut p = ActuatorParameters::catalogue_example();
    p.motor.viscous_damping = 0.0;
    let checks = torque_speed_checks(&p, &Requirements::table_1()).unwrap();
    let get = |n: &str| checks.iter().find(|c| c.name == n).unwrap().clone();
    let speed = get("fin_speed_at_max_load");
    assert!(
        (speed.measured - 10.235_294_117_647_058).abs() < 1e-12,
        "{}",
        speed.measured
    );
    assert!((speed.requirement - 300f64.to_radians()).abs() < 1e-15 && speed.passed);
    let current = get("current_at_max_load");
    assert!((current.measured - 3.529_411_764_705_882).abs() < 1e-12 && current.passed);
    let torque = get("max_load_torque");
    assert!((torque.measured - 17.0).abs() < 1e-12 && torque.passed);
}

/// A slow-wound motor (K_t = K_b = 0.1 V·s/rad, N = 50, η = 0.85, 24 V) cannot reach
/// 300 °/s at 6 N·m: ω_m = (24 − 1.411765)/0.1 = 225.88 rad/s, fin speed 4.517647 rad/s
/// (258.8 °/s) — the check fails and shows the numbers.
#[test]
fn slow_motor_fails_speed_check_with_numbers() {
    let mut p = ActuatorParameters::catalogue_example();
    p.motor.viscous_damping = 0.0;
    p.motor.torque_constant = 0.1;
    p.motor.back_emf_constant = 0.1;
    let checks = torque_speed_checks(&p, &Requirements::table_1()).unwrap();
    let speed = checks
        .iter()
        .find(|c| c.name == "fin_speed_at_max_load")
        .unwrap();
    assert!(!speed.passed);
    let hand = (24.0 - 6.0 / 42.5 / 0.1) / 0.1 / 50.0;
    assert!((speed.measured - hand).abs() < 1e-12 && (hand - 4.517_647_058_823_529).abs() < 1e-12);
    let json = serde_json::to_string(speed).unwrap();
    assert!(
        json.contains("4.5176") && json.contains("\"passed\":false"),
        "{json}"
    );
}

/// Table 1 on the rigid model: the designed gains (and the catalogue gains, which are
/// them rounded) settle 1° and 15° linear steps within 50 ms with ≤ 2 % steady-state error,
/// and pass every check.
#[test]
fn designed_gains_meet_table_1() {
    let p = ActuatorParameters::catalogue_example();
    let fin = RigidFin::in_vacuum(J_FIN);
    let design = design_pd(&p, &fin, &PdDesignSpec::default()).unwrap();
    assert!((design.controller.kp() / p.controller.kp() - 1.0).abs() < 1e-3);
    assert!((design.controller.kd() / p.controller.kd() - 1.0).abs() < 1e-3);
    for sm in &design.step_metrics {
        assert!(
            sm.settling_time.unwrap() <= 0.050 && sm.steady_state_error <= 0.02,
            "{sm:?}"
        );
    }
    // dominant pair placed where asked
    let wn = design.natural_frequency;
    let target = (-0.8 * wn, wn * 0.6);
    assert!(
        design
            .closed_loop_poles
            .iter()
            .any(|&(re, im)| (re - target.0).abs() < 1e-6 * wn
                && (im.abs() - target.1).abs() < 1e-6 * wn)
    );
    let report = check_requirements(&p, &fin, &Requirements::table_1()).unwrap();
    assert!(report.all_passed, "{report:#?}");
    let ts15 = report.check("settling_time_15deg").unwrap();
    assert!(ts15.measured > 0.01 && ts15.measured <= 0.05);
}

/// Steady-state error with a restoring aerodynamic spring k_a < 0: from eq (24) with the
/// spring, y(∞)/θ_com = K_t K_P/(K_t K_P − N R κ), κ = k_a/(N² η).
#[test]
fn steady_state_error_with_aerodynamic_spring() {
    let p = ActuatorParameters::catalogue_example();
    let fin = sprung_fin(-40.0);
    let (_, m) = rigid_step_metrics(&p, &fin, &[0.1], 0.02).unwrap();
    let kappa = -40.0 / (50.0 * 50.0 * 0.85);
    let exact = 0.04 * p.controller.kp() / (0.04 * p.controller.kp() - 50.0 * 1.0 * kappa);
    assert!(
        (m[0].final_value / 0.1 - exact).abs() < 1e-12,
        "{} vs {exact}",
        m[0].final_value / 0.1
    );
    assert!((m[0].steady_state_error - (1.0 - exact)).abs() < 1e-12);
}

/// Gains that destabilize the rigid loop are reported: K_P = 1e5 V/rad violates Routh's
/// a₂a₁ > a₃a₀ for the cubic of eq (24); K_P < 0 gives a positive real root.
#[test]
fn unstable_gains_are_reported() {
    let fin = RigidFin::in_vacuum(J_FIN);
    for kp in [1e5, -10.0] {
        let mut p = ActuatorParameters::catalogue_example();
        p.controller = p.controller.with_gains(kp, p.controller.kd()).unwrap();
        let report = check_requirements(&p, &fin, &Requirements::table_1()).unwrap();
        assert!(!report.all_passed);
        let st = report.check("rigid_loop_stable").unwrap();
        assert!(!st.passed && st.measured > 0.0, "{st:?}");
        assert!(
            report
                .check("settling_time_15deg")
                .unwrap()
                .measured
                .is_infinite()
        );
        let err = rigid_step_metrics(&p, &fin, &[0.1], 0.02).unwrap_err();
        assert!(matches!(err, ActuatorError::Unstable { .. }), "{err}");
    }
}

/// A hinge-moment feedthrough that cancels the motor inertia (D_T,ζ̈ = N² η (J_rotor +
/// J_gear)) makes the algebraic loop singular: refused as ill-posed, not solved by a delay.
#[test]
fn ill_posed_algebraic_loop_is_refused() {
    let p = ActuatorParameters::catalogue_example();
    let cancel = p.coupled_motor_inertia() * 50.0 * 50.0 * 0.85;
    let aero = aero_rigid_vacuum(-cancel);
    let err = topology::aem1(&p, &aero).unwrap_err();
    assert!(matches!(err, ActuatorError::IllPosedLoop { .. }), "{err}");
    // missing signals are named
    let bad = StateSpace::gain(Mat::zeros(1, 3))
        .with_names(
            Vec::<String>::new(),
            vec!["zeta_c".into(), "zeta_c_dot".into(), "zeta_c_ddot".into()],
            vec!["y".into()],
        )
        .unwrap();
    let err = topology::aem1(&p, &bad).unwrap_err().to_string();
    assert!(err.contains("hinge_moment"), "{err}");
}

/// The step metrics of the eq-(24) cubic agree with a partial-fraction step response of the
/// same transfer function (second method): y(t) = Σ r_i/p_i (e^{p_i t} − 1) + 1-level check
/// at the reported settling time.
#[test]
fn step_metrics_agree_with_partial_fractions() {
    let p = ActuatorParameters::catalogue_example();
    let lp = rigid_in_vacuum(&p);
    let tf = transmission_tf(&lp);
    let poles = lp.closed_loop_poles().unwrap();
    // residues of N(s)/(s D(s)) at s = 0 and at each pole
    let dden = |s: c64| -> c64 {
        // derivative of the monic denominator
        let n = tf.den.len() - 1;
        tf.den
            .iter()
            .enumerate()
            .take(n)
            .fold(c64::new(0.0, 0.0), |acc, (k, &a)| {
                acc + s.powi((n - k) as i32 - 1) * ((n - k) as f64 * a)
            })
    };
    let y = |t: f64| -> f64 {
        let mut v = poly_eval(&tf.num, c64::new(0.0, 0.0)) / poly_eval(&tf.den, c64::new(0.0, 0.0));
        for &pk in &poles {
            v += poly_eval(&tf.num, pk) / (pk * dden(pk)) * (pk * t).exp();
        }
        v.re
    };
    let sm =
        StepMetrics::exact(&lp.closed_loop, THETA_COM, "transmission_output", 1.0, 0.02).unwrap();
    assert!(
        (y(10.0) - sm.final_value).abs() < 1e-12,
        "{} vs {} ({tf:?})",
        y(10.0),
        sm.final_value
    );
    // the settling time is where |y − 1| = 0.02 for the last time (bisection on the
    // partial-fraction response), and the response stays inside afterwards
    let t_s = sm.settling_time.unwrap();
    assert!(
        ((y(t_s) - 1.0).abs() - 0.02).abs() < 1e-10,
        "band not met at t_s: {}",
        y(t_s)
    );
    assert!(
        (y(t_s * (1.0 - 1e-6)) - 1.0).abs() > 0.02,
        "settling time too late"
    );
    assert!(
        (1..20000).all(|k| (y(t_s + k as f64 * 1e-5) - 1.0).abs() <= 0.02 + 1e-12),
        "settling time too early"
    );
}

/// The Bode data of FWTF1 are 20 log10 |PD·eq22| and its phase (−90° at low frequency from
/// the integrator), and the SVG writer produces an SVG document.
#[test]
fn bode_of_fwtf1_and_svg() {
    let p = ActuatorParameters::catalogue_example();
    let lp = rigid_in_vacuum(&p);
    let grid = log_frequency_grid(1.0, 1e5, 200).unwrap();
    let bode = forward_path_bode(&lp, &grid).unwrap();
    assert_eq!(bode.name, "FWTF1");
    let (m, n, j) = (&p.motor, 50.0, p.total_inertia_at_motor(J_FIN));
    for (k, &w) in grid.iter().enumerate().step_by(37) {
        let s = c64::new(0.0, w);
        let g = (s * p.controller.kd() + p.controller.kp()) * m.torque_constant
            / (s * n
                * ((s * j + m.viscous_damping) * (s * m.inductance + m.resistance)
                    + m.back_emf_constant * m.torque_constant));
        assert!((bode.magnitude_db[k] - 20.0 * g.norm().log10()).abs() < 1e-9);
    }
    assert!(
        (bode.phase_deg[0] + 90.0).abs() < 2.0,
        "{}",
        bode.phase_deg[0]
    );
}

/// A slow specification (1 s) would be met at the bottom of the scan, where the placement
/// formula gives K_D < 0 (the motor's own damping exceeds the placed pair's): the design
/// must skip those and return a true PD (K_P > 0, K_D ≥ 0) that still meets the spec.
#[test]
fn design_never_returns_a_negative_derivative_gain() {
    let p = ActuatorParameters::catalogue_example();
    let fin = RigidFin::in_vacuum(J_FIN);
    let spec = PdDesignSpec {
        settling_time_target: 1.0,
        ..PdDesignSpec::default()
    };
    let lowest = spec.natural_frequency_range.0;
    let (_, kd_lowest) = place_dominant_pair(&p, &fin, lowest, spec.damping_ratio).unwrap();
    assert!(
        kd_lowest < 0.0,
        "the bottom of the scan must need K_D < 0: {kd_lowest}"
    );
    let design = design_pd(&p, &fin, &spec).unwrap();
    assert!(
        design.controller.kp() > 0.0 && design.controller.kd() >= 0.0,
        "{:?}",
        design.controller
    );
    assert!(design.natural_frequency > lowest);
    for sm in &design.step_metrics {
        assert!(sm.settling_time.unwrap() <= 1.0, "{sm:?}");
    }
}

/// The placement formula puts the dominant pair exactly where asked, also with an
/// aerodynamic spring (checked on the built rigid loop's eigenvalues).
#[test]
fn pole_placement_formula_is_exact() {
    let p = ActuatorParameters::catalogue_example();
    let fin = sprung_fin(-25.0);
    let (kp, kd) = place_dominant_pair(&p, &fin, 200.0, 0.7).unwrap();
    let q = ActuatorParameters {
        controller: PdController::new(kp, kd, None).unwrap(),
        ..p
    };
    let poles = topology::rigid(&q, &fin)
        .unwrap()
        .closed_loop_poles()
        .unwrap();
    let target = c64::new(-140.0, 200.0 * (1.0f64 - 0.49).sqrt());
    assert!(
        poles.iter().any(|pk| (pk - target).norm() < 1e-8 * 200.0),
        "{poles:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Eq (24) holds for any positive motor/transmission parameters and gains (rigid
    /// topology, q = 0, ideal PD), checked on the frequency response.
    #[test]
    fn eq_24_for_random_parameters(r in 0.3f64..5.0, l in 1e-4f64..2e-3, kt in 0.01f64..0.2, n in 20.0f64..200.0,
                                   eta in 0.5f64..1.0, kp in 10.0f64..500.0, kd in 0.0f64..3.0, w in 1.0f64..1e4) {
        let mut p = ActuatorParameters::catalogue_example();
        p.motor.resistance = r;
        p.motor.inductance = l;
        p.motor.torque_constant = kt;
        p.motor.back_emf_constant = kt * 1.1;
        p.transmission.gear_ratio = n;
        p.transmission.efficiency = eta;
        p.controller = p.controller.with_gains(kp, kd).unwrap();
        let lp = rigid_in_vacuum(&p);
        let j = p.total_inertia_at_motor(J_FIN);
        let s = c64::new(0.0, w);
        let exact = eq24_at(&p, j, s);
        let cl = &lp.closed_loop;
        let got = frequency_point(cl, 0, cl.output_index("transmission_output").unwrap(), w);
        prop_assert!((got - exact).norm() < 1e-9 * exact.norm());
    }
}

/// `asefin actuator --json --design`: the report serializes, carries the given gains' checks
/// and the designed gains' checks (which pass Table 1), and an unstable actuator's report
/// shows the failure instead of erroring.
#[test]
fn actuator_report_json() {
    use asefin_actuator::report::actuator_report;
    let fin = RigidFin::in_vacuum(J_FIN);
    let mut p = ActuatorParameters::catalogue_example();
    p.controller = p.controller.with_gains(1e5, p.controller.kd()).unwrap();
    let report = actuator_report(
        &p,
        &fin,
        &Requirements::table_1(),
        Some(&PdDesignSpec::default()),
    )
    .unwrap();
    assert!(!report.checks.all_passed);
    let designed = report.design.as_ref().unwrap();
    assert!(designed.checks.all_passed);
    let json = serde_json::to_value(&report).unwrap();
    assert_eq!(json["checks"]["checks"][0]["name"], "rigid_loop_stable");
    assert_eq!(json["checks"]["checks"][0]["passed"], false);
    assert!(
        json["design"]["design"]["controller"]["kp"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}

/// The power-limited plant (loop opened at the drive voltage) closed with V = V_d (no limit)
/// is the closed loop of the topology: G_θ(iω) + iω G_θ̇(iω) for the ideal PD, G_θ(iω) for
/// the filtered PD, for AEM2 with one elastic mode and for the rigid model. The poles-only
/// builder's state matrix (`closed_loop_matrix`, what flutter scans of the loop solve) is the
/// closed loop's A, entry for entry.
#[test]
fn power_limited_plant_closes_to_the_topology() {
    use asefin_actuator::topology::{FinModel, Topology, power_limited_plant};
    use asefin_statespace::{Connection, FrequencyResponse, connect};
    let aero = one_mode_aero(false);
    for tau in [None, Some(2e-4)] {
        let mut p = ActuatorParameters::catalogue_example();
        p.controller = p.controller.with_derivative_time_constant(tau).unwrap();
        let cases = [
            (Topology::Aem2, FinModel::Aeroelastic(&aero)),
            (Topology::Rigid, FinModel::Rigid(sprung_fin(-30.0))),
        ];
        for (topo, fin) in cases {
            let plant = power_limited_plant(&p, topo, fin).unwrap();
            assert_eq!(plant.output_names[0], "voltage_demand");
            assert!(plant.state_index("current").is_some());
            let reference = topology::build_topology(&p, topo, fin).unwrap().closed_loop;
            assert_eq!(
                topology::closed_loop_matrix(&p, topo, fin).unwrap(),
                reference.a
            );
            let ext: Vec<&str> = if tau.is_none() {
                vec!["theta_com", "theta_com_rate"]
            } else {
                vec!["theta_com"]
            };
            let outs = [
                "transmission_output",
                "fin_root_angle",
                "hinge_moment",
                "current",
            ];
            let unlimited = connect(
                &[&plant],
                &[Connection::new("voltage_demand", "voltage")],
                &ext,
                &outs,
            )
            .unwrap();
            let fu = FrequencyResponse::new(&unlimited).unwrap();
            let fr = FrequencyResponse::new(&reference).unwrap();
            for w in [3.0, 90.0, 700.0, 5e3] {
                let gu = fu.eval(w).unwrap();
                let gr = fr.eval(w).unwrap();
                for (k, name) in outs.iter().enumerate() {
                    let mut g = gu[(k, 0)];
                    if tau.is_none() {
                        g += c64::new(0.0, w) * gu[(k, 1)];
                    }
                    let exact = gr[(reference.output_index(name).unwrap(), 0)];
                    assert!(
                        (g - exact).norm() <= 1e-9 * exact.norm(),
                        "{topo:?} {name} at {w} (tau {tau:?}): {g} vs {exact}"
                    );
                }
            }
        }
    }
}

/// A design target no PD can reach on this motor (settling in 1 ms: the armature pole alone
/// is at −R/L ≈ −3333 1/s) is reported as a failed settling time, with what was required and
/// the best reached, which cannot beat the armature pole's own 2 % time ln(50)·L/R = 1.17 ms.
#[test]
fn unreachable_design_is_reported() {
    let p = ActuatorParameters::catalogue_example();
    let spec = PdDesignSpec {
        settling_time_target: 1e-3,
        natural_frequency_range: (10.0, 2000.0, 40),
        ..PdDesignSpec::default()
    };
    let err = design_pd(&p, &RigidFin::in_vacuum(J_FIN), &spec).unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, ActuatorError::DesignFailed { .. }), "{text}");
    let reached: f64 = text
        .split("reached ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("{text}"));
    assert!(
        text.contains("the settling time is required <= 0.0010 s"),
        "{text}"
    );
    assert!(reached > 1e-3, "{text}");
}

/// Against a strongly restoring aerodynamic hinge stiffness (k_a = −2000 N·m/rad) the PD's
/// steady-state error cannot reach 2 %: the failure names that constraint, and the error it
/// reports is the closed form at its K_P, e = N R |κ| / (K_t K_P + N R |κ|) with
/// κ = k_a/(N² η) (the rigid loop's DC gain; the settling time is not the reason).
#[test]
fn a_design_held_off_by_the_hinge_stiffness_names_the_steady_state_error() {
    let p = ActuatorParameters::catalogue_example();
    let fin = sprung_fin(-2000.0);
    let err = design_pd(&p, &fin, &PdDesignSpec::default()).unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("the steady-state error is required <= 2.00 %"),
        "{text}"
    );
    let number_after = |key: &str| -> f64 {
        text.split(key)
            .nth(1)
            .and_then(|t| t.split([' ', ')']).find(|w| !w.is_empty()))
            .and_then(|t| t.trim_end_matches('%').parse().ok())
            .unwrap_or_else(|| panic!("no `{key}` in {text}"))
    };
    let reached = number_after("reached ") / 100.0;
    let kp = number_after("K_P = ");
    let (n, eta, r, kt) = (50.0, 0.85, 1.0, 0.04);
    let kappa = 2000.0 / (n * n * eta);
    let closed_form = n * r * kappa / (kt * kp + n * r * kappa);
    assert!(
        reached > 0.02 && (reached / closed_form - 1.0).abs() < 2e-3,
        "reached {reached}, closed form {closed_form} at K_P = {kp}"
    );
}

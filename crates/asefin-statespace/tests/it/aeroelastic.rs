//! Validation of the aeroelastic state space against the direct frequency-domain solution of
//! the paper's partitioned equations (5)–(7), with Q̄(s) evaluated here, independently, from
//! the same Roger (eq 8, pole s + (U/b)βₙ) or minimum-state coefficients. Structural and RFA
//! data are synthetic but physical: M_ss = TᵀT, K_ss = Tᵀ diag(ωᵢ²) T, C_ss = Tᵀ diag(2ζᵢωᵢ) T
//! (so the in-vacuo poles are known exactly), full modal mass positive definite.
#![allow(clippy::unwrap_used)]

use asefin_core::{Mat, StateSpace, c64, linalg};
use asefin_rfa::{MinimumStateFit, RfaModel, RogerFit};
use asefin_statespace::*;
use asefin_testing::random::Lcg;

const OMEGA: [f64; 4] = [310.0, 720.0, 1340.0, 2100.0];
const ZETA: [f64; 4] = [0.02, 0.035, 0.015, 0.05];
const SEMICHORD: f64 = 0.06;
const LAGS: [f64; 3] = [0.15, 0.5, 1.4];

fn structure(rng: &mut Lcg, ns: usize) -> StructuralPartition {
    let t = Mat::<f64>::identity(ns, ns) + rng.scaled_matrix(ns, ns, 0.25);
    let diag =
        |v: &dyn Fn(usize) -> f64| Mat::from_fn(ns, ns, |i, j| if i == j { v(i) } else { 0.0 });
    let m_ss = t.transpose() * &t;
    let k_ss = t.transpose() * diag(&|i| OMEGA[i] * OMEGA[i]) * &t;
    let c_ss = t.transpose() * diag(&|i| 2.0 * ZETA[i] * OMEGA[i]) * &t;
    let names: Vec<String> = ["tip_le_z", "tip_te_z", "root_te_z"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    StructuralPartition {
        m_cc: 1.5,
        m_cs: rng.scaled_matrix(1, ns, 0.3),
        m_ss,
        c_ss,
        k_ss,
        root_rotation: (0..ns).map(|_| 0.2 * rng.next()).collect(),
        output_shapes: Some(OutputShapes {
            names,
            shapes: rng.scaled_matrix(3, ns + 1, 0.05),
        }),
    }
}

/// A synthetic Roger model (coefficients given, not fitted) of reference semichord [`SEMICHORD`].
fn roger(rng: &mut Lcg, ns: usize) -> RogerFit {
    let n = ns + 1;
    RogerFit::from_coefficients(
        LAGS.to_vec(),
        (0..LAGS.len() + 3)
            .map(|i| rng.scaled_matrix(n, n, if i == 2 { 0.5 } else { 1.0 }))
            .collect(),
    )
    .unwrap()
}

/// A random structure of `ns` elastic modes and its Roger fit, drawn from the seed `seed`.
fn random_model(seed: u64, ns: usize) -> (StructuralPartition, RogerFit) {
    let mut rng = Lcg(seed);
    let st = structure(&mut rng, ns);
    (st, roger(&mut rng, ns))
}

/// [`random_model`] and its state space (Roger, semichord [`SEMICHORD`]) at `flight`.
fn random_model_ss(
    seed: u64,
    ns: usize,
    flight: &FlightCondition,
) -> (StructuralPartition, RogerFit, StateSpace) {
    let (st, rfa) = random_model(seed, ns);
    let g = roger_ss(&st, &rfa, SEMICHORD, flight).unwrap();
    (st, rfa, g)
}

/// The state space of `st` with the Roger model `rfa` of reference semichord `b` \[m\].
fn roger_ss(
    st: &StructuralPartition,
    rfa: &RogerFit,
    b: f64,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    aeroelastic_state_space(st, &RfaModel::Roger(Box::new(rfa.clone())), b, flight)
}

/// The state space of `st` with the minimum-state model `ms` of semichord [`SEMICHORD`].
fn minimum_state_ss(
    st: &StructuralPartition,
    ms: &MinimumStateFit,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    aeroelastic_state_space(
        st,
        &RfaModel::MinimumState(Box::new(ms.clone())),
        SEMICHORD,
        flight,
    )
}

/// Q̄(p) of eq (8) written out independently: A₀ + A₁p + A₂p² + Σ A_{n+2} p/(p + βₙ).
fn roger_q(rfa: &RogerFit, p: c64) -> Mat<c64> {
    let c = &rfa.coefficients;
    let n = c[0].nrows();
    let mut q = Mat::<c64>::zeros(n, n);
    for j in 0..n {
        for i in 0..n {
            let mut v = c64::new(c[0][(i, j)], 0.0) + p * c[1][(i, j)] + p * p * c[2][(i, j)];
            for (l, &beta) in rfa.lags.iter().enumerate() {
                v += c[l + 3][(i, j)] * p / (p + beta);
            }
            q[(i, j)] = v;
        }
    }
    q
}

/// Direct solution of eqs (6), (5), (7), (12) at s for a unit ζ_c:
/// returns [ζ_s…, grid…, fin_root_angle, hinge_moment].
fn direct_solution(st: &StructuralPartition, qbar: &Mat<c64>, q: f64, s: c64) -> Vec<c64> {
    let ns = st.n_elastic();
    let s2 = s * s;
    let z = Mat::from_fn(ns, ns, |i, j| {
        s2 * st.m_ss[(i, j)] + s * st.c_ss[(i, j)] + st.k_ss[(i, j)] - q * qbar[(i + 1, j + 1)]
    });
    let rhs = Mat::from_fn(ns, 1, |i, _| -(s2 * st.m_cs[(0, i)] - q * qbar[(i + 1, 0)]));
    let zeta_s = if ns > 0 {
        linalg::solve_complex(z.as_ref(), rhs.as_ref(), "Z_ss").unwrap()
    } else {
        Mat::zeros(0, 1)
    };
    let mut out: Vec<c64> = (0..ns).map(|i| zeta_s[(i, 0)]).collect();
    if let Some(g) = &st.output_shapes {
        for r in 0..g.names.len() {
            let mut x = c64::new(g.shapes[(r, 0)], 0.0);
            for i in 0..ns {
                x += g.shapes[(r, i + 1)] * zeta_s[(i, 0)];
            }
            out.push(x);
        }
    }
    let mut root = c64::new(1.0, 0.0);
    for i in 0..ns {
        root += st.root_rotation[i] * zeta_s[(i, 0)];
    }
    out.push(root);
    out.push(-hinge_from_eq5(st, qbar, q, s, &out[..ns]));
    out
}

/// T_fin of eq (5) for unit ζ_c and the given ζ_s.
fn hinge_from_eq5(
    st: &StructuralPartition,
    qbar: &Mat<c64>,
    q: f64,
    s: c64,
    zeta_s: &[c64],
) -> c64 {
    let s2 = s * s;
    let mut t = s2 * st.m_cc - q * qbar[(0, 0)];
    for (i, z) in zeta_s.iter().enumerate() {
        t += (s2 * st.m_cs[(0, i)] - q * qbar[(0, i + 1)]) * z;
    }
    t
}

/// Model response to a unit ζ_c: u = [1, s, s²] ζ_c.
fn model_response(h: &Mat<c64>, s: c64) -> Vec<c64> {
    (0..h.nrows())
        .map(|r| h[(r, 0)] + s * h[(r, 1)] + s * s * h[(r, 2)])
        .collect()
}

fn omegas() -> Vec<f64> {
    (0..240)
        .map(|i| 1.0 * 10f64.powf(i as f64 * 3.8 / 239.0))
        .collect()
}

fn flights() -> Vec<FlightCondition> {
    vec![
        FlightCondition::from_altitude_velocity(0.0, 60.0).unwrap(),
        FlightCondition::from_altitude_velocity(0.0, 180.0).unwrap(),
        FlightCondition::from_altitude_mach(0.0, 0.75).unwrap(),
        FlightCondition::from_altitude_mach(6000.0, 0.6).unwrap(),
    ]
}

fn max_rel(model: &[c64], direct: &[c64]) -> f64 {
    model
        .iter()
        .zip(direct)
        .map(|(m, d)| (m - d).norm() / d.norm().max(1e-300))
        .fold(0.0, f64::max)
}

/// Asserts that the responses of `b` to the three inputs ζ_c, ζ̇_c, ζ̈_c equal `factor` times
/// those of `a` at every `omega`, each entry to 1e-10 relative (|factor · a| + `floor`);
/// returns the worst such relative error.
fn assert_responses_agree(
    a: &StateSpace,
    factor: f64,
    b: &StateSpace,
    omegas: &[f64],
    floor: f64,
) -> f64 {
    let (fa, fb) = (
        FrequencyResponse::new(a).unwrap(),
        FrequencyResponse::new(b).unwrap(),
    );
    let mut worst = 0.0_f64;
    for &omega in omegas {
        let (ha, hb) = (fa.eval(omega).unwrap(), fb.eval(omega).unwrap());
        for j in 0..3 {
            for i in 0..ha.nrows() {
                let scale = (ha[(i, j)] * factor).norm() + floor;
                let e = (hb[(i, j)] - ha[(i, j)] * factor).norm();
                worst = worst.max(e / scale);
                assert!(e <= 1e-10 * scale, "ω = {omega} ({i},{j}): {e:e}");
            }
        }
    }
    worst
}

/// Frequency response ζ_c → every output equals the direct solution of eqs (5)–(7), (12) to
/// 1e-9 relative, at 240 frequencies (1 to 6300 rad/s, across all four elastic modes) and four
/// flight conditions (q from 2.2 kPa to 40 kPa); the hinge moment also equals eq (5)
/// evaluated with the model's own ζ_s.
#[test]
fn roger_model_matches_direct_solution_of_eqs_5_6() {
    let ns = 4;
    let (st, rfa) = random_model(11, ns);
    let mut worst = 0.0_f64;
    let mut worst_eq5 = 0.0_f64;
    for flight in flights() {
        let q = flight.dynamic_pressure();
        let (worst_before, worst_eq5_before) = (worst, worst_eq5);
        worst = 0.0;
        worst_eq5 = 0.0;
        let g = roger_ss(&st, &rfa, SEMICHORD, &flight).unwrap();
        assert_eq!(g.nstates(), 2 * ns + LAGS.len() * (ns + 1));
        assert_eq!(g.output_index(HINGE_MOMENT), Some(g.noutputs() - 1));
        let fr = FrequencyResponse::new(&g).unwrap();
        let w = omegas();
        let responses = fr.eval_many(&w).unwrap();
        for (omega, h) in w.iter().zip(&responses) {
            let s = c64::new(0.0, *omega);
            let qbar = roger_q(&rfa, s * SEMICHORD / flight.velocity);
            let direct = direct_solution(&st, &qbar, q, s);
            let model = model_response(h, s);
            let r = max_rel(&model, &direct);
            worst = worst.max(r);
            let eq5 = -hinge_from_eq5(&st, &qbar, q, s, &model[..ns]);
            let hinge = model[g.noutputs() - 1];
            worst_eq5 = worst_eq5.max((hinge - eq5).norm() / eq5.norm());
        }
        eprintln!(
            "| {:.4} | {:.2} | {:.0} | {:.2e} | {:.2e} |",
            flight.density, flight.velocity, q, worst, worst_eq5
        );
        worst = worst.max(worst_before);
        worst_eq5 = worst_eq5.max(worst_eq5_before);
    }
    eprintln!("roger: worst relative error vs direct {worst:.3e}, hinge vs eq 5 {worst_eq5:.3e}");
    assert!(worst < 1e-9, "worst relative error {worst:e}");
    assert!(worst_eq5 < 1e-9, "hinge moment vs eq 5: {worst_eq5:e}");
}

/// Same check for the minimum-state assembly, with Q̄(p) = A₀ + A₁p + A₂p² + D(pI − R)⁻¹E p
/// evaluated here.
#[test]
fn minimum_state_model_matches_direct_solution() {
    let mut rng = Lcg(5);
    let ns = 3;
    let st = structure(&mut rng, ns);
    let nl = 4;
    let n = ns + 1;
    let ms = MinimumStateFit::from_coefficients(
        vec![0.1, 0.35, 0.9, 2.0],
        rng.scaled_matrix(n, n, 1.0),
        rng.scaled_matrix(n, n, 1.0),
        rng.scaled_matrix(n, n, 0.5),
        rng.scaled_matrix(n, nl, 1.0),
        rng.scaled_matrix(nl, n, 1.0),
    )
    .unwrap();
    let mut worst = 0.0_f64;
    for flight in flights() {
        let q = flight.dynamic_pressure();
        let g = minimum_state_ss(&st, &ms, &flight).unwrap();
        assert_eq!(g.nstates(), 2 * ns + nl);
        let fr = FrequencyResponse::new(&g).unwrap();
        for omega in omegas().into_iter().step_by(3) {
            let s = c64::new(0.0, omega);
            let p = s * SEMICHORD / flight.velocity;
            let qbar = Mat::from_fn(n, n, |i, j| {
                let mut v =
                    c64::new(ms.a0[(i, j)], 0.0) + p * ms.a1[(i, j)] + p * p * ms.a2[(i, j)];
                for l in 0..nl {
                    v += ms.d[(i, l)] * ms.e[(l, j)] * p / (p + ms.roots[l]);
                }
                v
            });
            let direct = direct_solution(&st, &qbar, q, s);
            worst = worst.max(max_rel(
                &model_response(&fr.eval(omega).unwrap(), s),
                &direct,
            ));
        }
    }
    eprintln!("minimum state: worst relative error vs direct {worst:.3e}");
    assert!(worst < 1e-9, "worst relative error {worst:e}");
}

/// Roger coefficients rewritten as minimum-state ones (D = [I … I], E = [A₃; …; A_{N+2}],
/// R = −diag(βₙ) ⊗ I) give the same frequency response through the other assembly path.
#[test]
fn roger_as_minimum_state_gives_the_same_model() {
    let mut rng = Lcg(3);
    let ns = 2;
    let n = ns + 1;
    let st = structure(&mut rng, ns);
    let rfa = roger(&mut rng, ns);
    let nl = LAGS.len() * n;
    let ms = MinimumStateFit::from_coefficients(
        (0..nl).map(|j| LAGS[j / n]).collect(),
        rfa.coefficients[0].clone(),
        rfa.coefficients[1].clone(),
        rfa.coefficients[2].clone(),
        Mat::from_fn(n, nl, |i, j| if j % n == i { 1.0 } else { 0.0 }),
        Mat::from_fn(nl, n, |i, j| rfa.coefficients[3 + i / n][(i % n, j)]),
    )
    .unwrap();
    let flight = FlightCondition::from_altitude_mach(2000.0, 0.7).unwrap();
    assert_responses_agree(
        &roger_ss(&st, &rfa, SEMICHORD, &flight).unwrap(),
        1.0,
        &minimum_state_ss(&st, &ms, &flight).unwrap(),
        &[3.0, 90.0, 700.0, 1500.0, 4000.0],
        1e-12,
    );
}

/// q = 0 (ρ = 0): the poles are the in-vacuo elastic poles −ζᵢωᵢ ± iωᵢ√(1 − ζᵢ²) plus the
/// decoupled lag poles −(U/b)βₙ (each n_s + 1 times).
#[test]
fn zero_dynamic_pressure_gives_in_vacuo_poles() {
    let ns = 4;
    let (st, rfa, g) = random_model_ss(23, ns, &FlightCondition::new(0.0, 200.0).unwrap());
    let mut p = poles(&g).unwrap();
    let mut expected = Vec::new();
    for i in 0..ns {
        let wd = OMEGA[i] * (1.0 - ZETA[i] * ZETA[i]).sqrt();
        expected.push(c64::new(-ZETA[i] * OMEGA[i], wd));
        expected.push(c64::new(-ZETA[i] * OMEGA[i], -wd));
    }
    for beta in LAGS {
        for _ in 0..=ns {
            expected.push(c64::new(-200.0 / SEMICHORD * beta, 0.0));
        }
    }
    assert_eq!(p.len(), expected.len());
    let mut worst_pole = 0.0_f64;
    for e in &expected {
        let (k, dist) = p
            .iter()
            .enumerate()
            .map(|(k, x)| (k, (x - e).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            dist < 1e-12 * e.norm(),
            "pole {e} not found (closest at distance {dist:e})"
        );
        worst_pole = worst_pole.max(dist / e.norm());
        p.remove(k);
    }
    eprintln!("in-vacuo poles: worst relative distance {worst_pole:.2e}");
    // In vacuo (ρ = U = 0), the hinge moment is purely inertial: −(M_cc s² + M_cs s² ζ_s(s)).
    let vac = roger_ss(&st, &rfa, SEMICHORD, &FlightCondition::vacuum()).unwrap();
    let h = vac.output_index(HINGE_MOMENT).unwrap();
    assert!(
        (vac.d[(h, 2)] + st.m_cc
            - (st.m_cs.clone()
                * linalg::solve(
                    st.m_ss.as_ref(),
                    st.m_cs.transpose().to_owned().as_ref(),
                    "M"
                )
                .unwrap())[(0, 0)])
            .abs()
            < 1e-12
    );
}

/// No elastic modes: T_hinge@fin = −(M_cc s² − q Q̄_cc(s)) ζ_c (eqs 5 and 7).
#[test]
fn rigid_fin_hinge_moment() {
    let mut rng = Lcg(9);
    let st = StructuralPartition::rigid(2.5e-3);
    let rfa = roger(&mut rng, 0);
    for flight in flights() {
        let q = flight.dynamic_pressure();
        let g = roger_ss(&st, &rfa, SEMICHORD, &flight).unwrap();
        assert_eq!(g.nstates(), LAGS.len());
        assert_eq!(
            g.output_names,
            vec![FIN_ROOT_ANGLE.to_string(), HINGE_MOMENT.to_string()]
        );
        let fr = FrequencyResponse::new(&g).unwrap();
        for omega in [0.0, 2.0, 50.0, 400.0, 3000.0] {
            let s = c64::new(0.0, omega);
            let expected =
                -(s * s * st.m_cc - q * roger_q(&rfa, s * SEMICHORD / flight.velocity)[(0, 0)]);
            let model = model_response(&fr.eval(omega).unwrap(), s);
            assert!((model[1] - expected).norm() < 1e-12 * expected.norm());
            assert!((model[0] - 1.0).norm() < 1e-15);
        }
    }
}

/// The sign convention worked example of the theory document: a statically stable fin (hinge
/// axis ahead of the centre of pressure) has A₀,cc < 0; at q = 50 kPa, A₀,cc = −2·10⁻⁴ m³,
/// ζ_c = +0.01 rad (nose up) the steady hinge moment is q·A₀,cc·ζ_c = −0.1 N·m (nose down:
/// the air pushes the fin back), and accelerating the fin nose-up loads the shaft with −M_cc ζ̈_c.
#[test]
fn hinge_moment_sign_worked_example() {
    let st = StructuralPartition::rigid(1.0e-3);
    let mut coefficients = vec![Mat::<f64>::zeros(1, 1); 3];
    coefficients[0][(0, 0)] = -2.0e-4;
    let rfa = RogerFit::from_coefficients(vec![], coefficients).unwrap();
    let flight = FlightCondition::from_density_dynamic_pressure(1.225, 5.0e4).unwrap();
    let g = roger_ss(&st, &rfa, 0.05, &flight).unwrap();
    let h = g.output_index(HINGE_MOMENT).unwrap();
    let steady = dc_gain(&g).unwrap()[(h, 0)] * 0.01;
    assert!((steady + 0.1).abs() < 1e-12, "steady hinge moment {steady}");
    assert_eq!(g.d[(h, 2)], -1.0e-3);
}

/// Bad inputs are errors naming the quantity: a non-positive lag, a wrong coefficient count,
/// a singular aeroelastic mass M̄_ss (chosen so that (ρb²/2)A₂,ss = M_ss).
#[test]
fn invalid_inputs_are_reported() {
    let mut rng = Lcg(1);
    let st = structure(&mut rng, 2);
    let mut rfa = roger(&mut rng, 2);
    let flight = FlightCondition::from_altitude_velocity(0.0, 100.0).unwrap();
    let mut bad = rfa.clone();
    bad.lags[1] = 0.0;
    let e = roger_ss(&st, &bad, SEMICHORD, &flight).unwrap_err();
    assert!(e.to_string().contains("lag root"), "{e}");
    let mut bad = rfa.clone();
    bad.coefficients.pop();
    assert!(matches!(
        roger_ss(&st, &bad, SEMICHORD, &flight),
        Err(StateSpaceError::DimensionMismatch { .. })
    ));
    let scale = 0.5 * flight.density * SEMICHORD * SEMICHORD;
    for i in 0..2 {
        for j in 0..2 {
            rfa.coefficients[2][(i + 1, j + 1)] = st.m_ss[(i, j)] / scale;
        }
    }
    let e = roger_ss(&st, &rfa, SEMICHORD, &flight).unwrap_err();
    assert!(e.to_string().contains("aeroelastic mass"), "{e}");
    let mut bad_st = st.clone();
    bad_st.m_cc = -1.0;
    assert!(roger_ss(&bad_st, &roger(&mut rng, 2), SEMICHORD, &flight).is_err());
    // The semichord and the minimum-state roots are checked once, by AeroelasticModel::new.
    let e = roger_ss(&st, &roger(&mut rng, 2), 0.0, &flight).unwrap_err();
    assert!(e.to_string().contains("semichord"), "{e}");
    let n = 3;
    let mut ms = MinimumStateFit::from_coefficients(
        vec![0.2],
        rng.scaled_matrix(n, n, 1.0),
        rng.scaled_matrix(n, n, 1.0),
        rng.scaled_matrix(n, n, 0.5),
        rng.scaled_matrix(n, 1, 1.0),
        rng.scaled_matrix(1, n, 1.0),
    )
    .unwrap();
    assert!(minimum_state_ss(&st, &ms, &flight).is_ok());
    ms.roots[0] = -0.2;
    let e = minimum_state_ss(&st, &ms, &flight).unwrap_err();
    assert!(e.to_string().contains("minimum-state root"), "{e}");
}

/// The assembled model plugs into the LTI algebra: closing a stiff spring on ζ_c through
/// `connect` is well defined (smoke test of names; the actuator crate builds the real loops).
#[test]
fn model_signals_are_named_for_connect() {
    let mut rng = Lcg(2);
    let st = structure(&mut rng, 2);
    let rfa = roger(&mut rng, 2);
    let g: StateSpace = roger_ss(
        &st,
        &rfa,
        SEMICHORD,
        &FlightCondition::from_altitude_mach(0.0, 0.5).unwrap(),
    )
    .unwrap();
    assert_eq!(g.input_names, vec![ZETA_C, ZETA_C_DOT, ZETA_C_DDOT]);
    assert_eq!(&g.output_names[..2], &["zeta_s_1", "zeta_s_2"]);
    assert_eq!(
        &g.output_names[2..5],
        &["tip_le_z", "tip_te_z", "root_te_z"]
    );
    assert!(g.state_index("lag_3_hinge").is_some());
    assert!(g.state_index("lag_1_zeta_s_2").is_some());
}

/// The coupling the actuator crate builds, with its algebraic loop: a DC motor whose shaft
/// acceleration depends on the hinge-moment load (feedthrough), and the aeroelastic model whose
/// hinge moment depends on ζ̈_c (feedthrough −M_cc). For a rigid fin in vacuo, `connect` must
/// reproduce eq (22) of the paper, θ_fin/V = K_t / (N s ((J_total s + c)(L s + R) + K_b K_t)),
/// with J_total = J_rotor + J_gear + J_fin/(N² η) (eq 20): the fin inertia enters once, through
/// the hinge moment.
#[test]
fn motor_and_rigid_fin_loop_reproduces_eq_22() {
    let (r, l, kt, kb, jm, c, n, eta, j_fin) =
        (1.2, 2.0e-4, 0.03, 0.03, 2.0e-6, 1.0e-6, 80.0, 0.8, 4.0e-4);
    // Motor: states [i, θ_m, ω_m], inputs [V, hinge_moment], outputs ζ_c, ζ̇_c, ζ̈_c.
    // L di/dt = V − R i − K_b ω;  J_m ω̇ = K_t i − c ω + T_hinge/(N η).
    let a = Mat::from_fn(3, 3, |i, j| {
        [
            [-r / l, 0.0, -kb / l],
            [0.0, 0.0, 1.0],
            [kt / jm, 0.0, -c / jm],
        ][i][j]
    });
    let b = Mat::from_fn(3, 2, |i, j| {
        [[1.0 / l, 0.0], [0.0, 0.0], [0.0, 1.0 / (n * eta * jm)]][i][j]
    });
    let cm = Mat::from_fn(3, 3, |i, j| {
        [
            [0.0, 1.0 / n, 0.0],
            [0.0, 0.0, 1.0 / n],
            [kt / (jm * n), 0.0, -c / (jm * n)],
        ][i][j]
    });
    let dm = Mat::from_fn(3, 2, |i, j| {
        if i == 2 && j == 1 {
            1.0 / (n * eta * jm * n)
        } else {
            0.0
        }
    });
    let motor = StateSpace::new(a, b, cm, dm)
        .unwrap()
        .with_names(
            ["current", "motor_angle", "motor_rate"],
            ["voltage", HINGE_MOMENT],
            [ZETA_C, ZETA_C_DOT, ZETA_C_DDOT],
        )
        .unwrap();
    let st = StructuralPartition::rigid(j_fin);
    let rfa = RogerFit::from_coefficients(vec![], vec![Mat::zeros(1, 1); 3]).unwrap();
    let fin = roger_ss(&st, &rfa, 0.05, &FlightCondition::vacuum()).unwrap();
    let plant = connect(&[&motor, &fin], &[], &["voltage"], &[ZETA_C, HINGE_MOMENT]).unwrap();
    let j_total = jm + j_fin / (n * n * eta);
    let fr = FrequencyResponse::new(&plant).unwrap();
    for omega in [0.3, 10.0, 150.0, 2000.0, 4.0e4] {
        let s = c64::new(0.0, omega);
        let eq22 = kt / (n * s * ((j_total * s + c) * (l * s + r) + kb * kt));
        let g = fr.eval(omega).unwrap();
        assert!(
            (g[(0, 0)] - eq22).norm() < 1e-12 * eq22.norm(),
            "ω = {omega}: {} vs {eq22}",
            g[(0, 0)]
        );
        // The load is purely inertial: T_hinge = −J_fin s² θ_fin.
        let inertial = -j_fin * s * s * eq22;
        assert!((g[(1, 0)] - inertial).norm() < 1e-12 * inertial.norm());
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]
    /// Random sizes (0–4 elastic modes, 0–3 lags), random physical data and flight conditions:
    /// the Roger model still equals the direct solution of eqs (5)–(7), (12) to 1e-9 relative.
    #[test]
    fn random_models_match_direct_solution(
        seed in 0u64..100_000,
        ns in 0usize..5,
        nlag in 0usize..4,
        velocity in 20.0f64..300.0,
        altitude in 0.0f64..12_000.0,
    ) {
        let mut rng = Lcg(seed);
        let st = structure(&mut rng, ns);
        let mut rfa = roger(&mut rng, ns);
        rfa.lags.truncate(nlag);
        rfa.coefficients.truncate(nlag + 3);
        let flight = FlightCondition::from_altitude_velocity(altitude, velocity).unwrap();
        let q = flight.dynamic_pressure();
        let g = roger_ss(&st, &rfa, SEMICHORD, &flight).unwrap();
        let fr = FrequencyResponse::new(&g).unwrap();
        for omega in [0.5, 40.0, 333.0, 900.0, 1700.0, 5000.0] {
            let s = c64::new(0.0, omega);
            let qbar = roger_q(&rfa, s * SEMICHORD / velocity);
            let direct = direct_solution(&st, &qbar, q, s);
            let err = max_rel(&model_response(&fr.eval(omega).unwrap(), s), &direct);
            proptest::prop_assert!(err < 1e-9, "ω = {omega}: relative error {err:e}");
        }
    }
}

/// The aeroelastic model with random coefficients is minimal: `minimal_realization` must not
/// remove states although A mixes entries of order 10⁶ with identity blocks, and appending a
/// duplicate (uncontrollable-by-difference) copy is reduced back to the original order.
#[test]
fn aeroelastic_model_minimal_realization() {
    let (_, _, g) = random_model_ss(
        77,
        3,
        &FlightCondition::from_altitude_mach(0.0, 0.6).unwrap(),
    );
    let min = minimal_realization(&g, 1e-10).unwrap();
    assert_eq!(min.nstates(), g.nstates());
    // G + G realized with 2n states has the order-n realization 2G.
    let doubled = parallel(&g, &g).unwrap();
    let red = minimal_realization(&doubled, 1e-9).unwrap();
    assert_eq!(red.nstates(), g.nstates());
    let worst = assert_responses_agree(&g, 2.0, &red, &[1.0, 300.0, 1340.0, 5000.0], 1e-9);
    eprintln!("minimal realization of G + G: worst relative error vs 2G {worst:.2e}");
}

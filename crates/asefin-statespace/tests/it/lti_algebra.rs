//! LTI algebra against closed forms: every interconnection is compared, in frequency response,
//! with the textbook formula evaluated from the component responses (Zhou, Doyle & Glover,
//! *Robust and Optimal Control*, 1996, §10: feedback and linear fractional transformations).
//! The component responses are computed here by a dense complex LU solve of (sI − A)X = B,
//! independently of the crate's Hessenberg evaluator.
#![allow(clippy::unwrap_used)]

use asefin_core::{Mat, StateSpace, c64, linalg};
use asefin_statespace::*;
use asefin_testing::random::Lcg;
use proptest::prelude::*;

/// Random stable system: A = R − (‖R‖_F + 0.5) I has every eigenvalue left of −0.5.
fn random_stable(rng: &mut Lcg, n: usize, m: usize, p: usize, d_scale: f64) -> StateSpace {
    let r = rng.scaled_matrix(n, n, 2.0);
    let norm = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .map(|(i, j)| r[(i, j)].powi(2))
        .sum::<f64>()
        .sqrt();
    let a = Mat::from_fn(n, n, |i, j| {
        r[(i, j)] - if i == j { norm + 0.5 } else { 0.0 }
    });
    StateSpace::new(
        a,
        rng.scaled_matrix(n, m, 1.0),
        rng.scaled_matrix(p, n, 1.0),
        rng.scaled_matrix(p, m, d_scale),
    )
    .unwrap()
}

/// G(s) by a dense complex LU solve (independent of the Hessenberg evaluator).
fn direct(g: &StateSpace, s: c64) -> Mat<c64> {
    let n = g.nstates();
    let shifted = Mat::from_fn(
        n,
        n,
        |i, j| if i == j { s } else { c64::new(0.0, 0.0) } - g.a[(i, j)],
    );
    let x = if n == 0 {
        Mat::zeros(0, g.ninputs())
    } else {
        linalg::solve_complex(
            shifted.as_ref(),
            linalg::to_complex(g.b.as_ref()).as_ref(),
            "sI-A",
        )
        .unwrap()
    };
    linalg::to_complex(g.c.as_ref()) * x + linalg::to_complex(g.d.as_ref())
}

fn inv(a: &Mat<c64>) -> Mat<c64> {
    let n = a.nrows();
    linalg::solve_complex(a.as_ref(), Mat::<c64>::identity(n, n).as_ref(), "inverse").unwrap()
}

fn eye(n: usize) -> Mat<c64> {
    Mat::<c64>::identity(n, n)
}

fn block(a: &Mat<c64>, r0: usize, c0: usize, r: usize, c: usize) -> Mat<c64> {
    a.as_ref().submatrix(r0, c0, r, c).to_owned()
}

fn rel_err(a: &Mat<c64>, b: &Mat<c64>) -> f64 {
    let mut num = 0.0_f64;
    let mut den = 0.0_f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            num = num.max((a[(i, j)] - b[(i, j)]).norm());
            den = den.max(b[(i, j)].norm());
        }
    }
    num / den.max(1e-300)
}

const FREQS: [f64; 6] = [0.0, 0.05, 0.7, 3.0, 20.0, 400.0];

fn check_response(
    sys: &StateSpace,
    expected: impl Fn(c64) -> Mat<c64>,
    tol: f64,
) -> Result<(), TestCaseError> {
    let fr = FrequencyResponse::new(sys).unwrap();
    for &w in &FREQS {
        let s = c64::new(0.0, w);
        let got = fr.eval_s(s).unwrap();
        let e = expected(s);
        let err = rel_err(&got, &e);
        prop_assert!(err < tol, "ω = {w}: relative error {err:e}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Negative feedback with feedthrough on both sides (an algebraic loop):
    /// (I + G K)⁻¹ G; positive feedback: (I − G K)⁻¹ G.
    #[test]
    fn feedback_equals_closed_form(seed in 0u64..10_000, n1 in 0usize..5, n2 in 0usize..4, m in 1usize..3, p in 1usize..3) {
        let mut rng = Lcg(seed);
        let g = random_stable(&mut rng, n1, m, p, 0.4);
        let k = random_stable(&mut rng, n2, p, m, 0.4);
        let cl = feedback(&g, &k, FeedbackSign::Negative).unwrap();
        prop_assert_eq!(cl.nstates(), n1 + n2);
        check_response(&cl, |s| {
            let (gs, ks) = (direct(&g, s), direct(&k, s));
            inv(&(eye(p) + &gs * &ks)) * &gs
        }, 1e-9)?;
        let clp = feedback(&g, &k, FeedbackSign::Positive).unwrap();
        check_response(&clp, |s| {
            let (gs, ks) = (direct(&g, s), direct(&k, s));
            inv(&(eye(p) - &gs * &ks)) * &gs
        }, 1e-9)?;
    }

    /// SISO: feedback(G, K) = G/(1 + G K).
    #[test]
    fn siso_feedback_is_g_over_one_plus_gk(seed in 0u64..10_000, n1 in 1usize..5, n2 in 0usize..3) {
        let mut rng = Lcg(seed);
        let g = random_stable(&mut rng, n1, 1, 1, 0.5);
        let k = random_stable(&mut rng, n2, 1, 1, 0.5);
        let cl = feedback(&g, &k, FeedbackSign::default()).unwrap();
        check_response(&cl, |s| {
            let (gs, ks) = (direct(&g, s)[(0, 0)], direct(&k, s)[(0, 0)]);
            Mat::from_fn(1, 1, |_, _| gs / (1.0 + gs * ks))
        }, 1e-9)?;
    }

    /// Series = G₂ G₁, parallel = G₁ + G₂.
    #[test]
    fn series_and_parallel(seed in 0u64..10_000, n1 in 0usize..4, n2 in 0usize..4, m in 1usize..3, q in 1usize..3, p in 1usize..3) {
        let mut rng = Lcg(seed);
        let g1 = random_stable(&mut rng, n1, m, q, 1.0);
        let g2 = random_stable(&mut rng, n2, q, p, 1.0);
        let s12 = series(&g1, &g2).unwrap();
        check_response(&s12, |s| direct(&g2, s) * direct(&g1, s), 1e-10)?;
        let g3 = random_stable(&mut rng, n2, m, q, 1.0);
        let par = parallel(&g1, &g3).unwrap();
        check_response(&par, |s| direct(&g1, s) + direct(&g3, s), 1e-10)?;
        let app = append(&g1, &g2);
        prop_assert_eq!((app.ninputs(), app.noutputs()), (m + q, q + p));
    }

    /// Lower LFT F_l(P, K) = P₁₁ + P₁₂ K (I − P₂₂ K)⁻¹ P₂₁ and upper LFT
    /// F_u(P, K) = P₂₂ + P₂₁ K (I − P₁₁ K)⁻¹ P₁₂, with feedthrough everywhere.
    #[test]
    fn lft_equals_formula(seed in 0u64..10_000, np in 0usize..5, nk in 0usize..3, w in 1usize..3, z in 1usize..3, u in 1usize..3, y in 1usize..3) {
        let mut rng = Lcg(seed);
        // P: inputs [w; u], outputs [z; y]; K: y → u.
        let p = random_stable(&mut rng, np, w + u, z + y, 0.4);
        let k = random_stable(&mut rng, nk, y, u, 0.4);
        let fl = lft_lower(&p, &k).unwrap();
        prop_assert_eq!((fl.ninputs(), fl.noutputs(), fl.nstates()), (w, z, np + nk));
        prop_assert_eq!(&fl.input_names[..], &p.input_names[..w]);
        check_response(&fl, |s| {
            let (ps, ks) = (direct(&p, s), direct(&k, s));
            let (p11, p12, p21, p22) = (block(&ps, 0, 0, z, w), block(&ps, 0, w, z, u), block(&ps, z, 0, y, w), block(&ps, z, w, y, u));
            &p11 + &p12 * &ks * inv(&(eye(y) - &p22 * &ks)) * &p21
        }, 1e-9)?;
        // Upper: K2 closes the FIRST u inputs / y outputs: P with inputs [u; w], outputs [y; z].
        let p2 = random_stable(&mut rng, np, u + w, y + z, 0.4);
        let k2 = random_stable(&mut rng, nk, y, u, 0.4);
        let fu = lft_upper(&p2, &k2).unwrap();
        prop_assert_eq!((fu.ninputs(), fu.noutputs()), (w, z));
        check_response(&fu, |s| {
            let (ps, ks) = (direct(&p2, s), direct(&k2, s));
            let (p11, p12, p21, p22) = (block(&ps, 0, 0, y, u), block(&ps, 0, u, y, w), block(&ps, y, 0, z, u), block(&ps, y, u, z, w));
            &p22 + &p21 * &ks * inv(&(eye(y) - &p11 * &ks)) * &p12
        }, 1e-9)?;
    }

    /// `connect` by names reproduces `feedback` (same loop, built from names and a −1 gain).
    #[test]
    fn connect_reproduces_feedback(seed in 0u64..10_000, n1 in 0usize..4, n2 in 0usize..3) {
        let mut rng = Lcg(seed);
        let g = random_stable(&mut rng, n1, 1, 1, 0.5).with_names((0..n1).map(|i| format!("g{i}")), ["e".to_string()], ["y".to_string()]).unwrap();
        let k = random_stable(&mut rng, n2, 1, 1, 0.5).with_names((0..n2).map(|i| format!("k{i}")), ["y".to_string()], ["f".to_string()]).unwrap();
        // e = r − f: external input "e" plus connection f → e with gain −1; k's input "y" auto-connected.
        let cl = connect(&[&g, &k], &[Connection::with_gain("f", "e", -1.0)], &["e"], &["y", "f"]).unwrap();
        let fb = feedback(&g, &k, FeedbackSign::Negative).unwrap();
        check_response(&cl, |s| {
            let fbs = FrequencyResponse::new(&fb).unwrap().eval_s(s).unwrap();
            let ks = direct(&k, s);
            Mat::from_fn(2, 1, |i, _| if i == 0 { fbs[(0, 0)] } else { ks[(0, 0)] * fbs[(0, 0)] })
        }, 1e-9)?;
    }

    /// Transfer function → state space → frequency response equals num(s)/den(s), and
    /// state space → transfer function → state space preserves the response.
    #[test]
    fn transfer_function_round_trip(seed in 0u64..10_000, n in 1usize..6, proper in proptest::bool::ANY) {
        let mut rng = Lcg(seed);
        let g = random_stable(&mut rng, n, 2, 2, if proper { 1.0 } else { 0.0 });
        let tf = TransferFunction::from_state_space(&g, 1, 0).unwrap();
        prop_assert_eq!(tf.den.len(), n + 1);
        let back = tf.to_state_space().unwrap();
        check_response(&back, |s| Mat::from_fn(1, 1, |_, _| direct(&g, s)[(0, 1)]), 1e-8)?;
        check_response(&back, |s| Mat::from_fn(1, 1, |_, _| tf.eval(s)), 1e-10)?;
        let again = TransferFunction::from_state_space(&back, 0, 0).unwrap();
        for (a, b) in again.den.iter().zip(&tf.den) {
            prop_assert!((a - b).abs() < 1e-8 * (1.0 + b.abs()));
        }
    }

    /// A random minimal system appended with states that are uncontrollable (B = 0) or
    /// unobservable (C = 0): the minimal realization has exactly the original order and response.
    #[test]
    fn minimal_realization_removes_hidden_states(seed in 0u64..10_000, n in 1usize..5, nu in 0usize..3, no in 0usize..3) {
        let mut rng = Lcg(seed);
        let g = random_stable(&mut rng, n, 2, 2, 1.0);
        let mut hidden_u = random_stable(&mut rng, nu, 2, 2, 0.0);
        hidden_u.b = Mat::zeros(nu, 2);
        let mut hidden_o = random_stable(&mut rng, no, 2, 2, 0.0);
        hidden_o.c = Mat::zeros(2, no);
        // Mix the states by an orthogonal-ish similarity so nothing is trivially zero.
        let big = parallel(&parallel(&g, &hidden_u).unwrap(), &hidden_o).unwrap();
        let nt = big.nstates();
        let t = Mat::from_fn(nt, nt, |i, j| if i == j { 2.0 } else { 0.0 }) + rng.scaled_matrix(nt, nt, 0.3);
        let ti = linalg::solve(t.as_ref(), Mat::<f64>::identity(nt, nt).as_ref(), "T").unwrap();
        let mixed = StateSpace::new(&ti * &big.a * &t, &ti * &big.b, &big.c * &t, big.d.clone()).unwrap();
        let min = minimal_realization(&mixed, 1e-9).unwrap();
        prop_assert_eq!(min.nstates(), n);
        check_response(&min, |s| direct(&g, s), 1e-8)?;
    }
}

/// An algebraic loop with feedthrough on both sides, by hand: G = 2 (static) and
/// K = 1/(s+1) + 0.5 in negative feedback: y = 2/(1 + 2K(s)); at s = 0, K = 1.5 → y = 0.5.
#[test]
fn algebraic_loop_static_values() {
    let g = StateSpace::gain(Mat::from_fn(1, 1, |_, _| 2.0));
    let k = StateSpace::new(
        Mat::from_fn(1, 1, |_, _| -1.0),
        Mat::from_fn(1, 1, |_, _| 1.0),
        Mat::from_fn(1, 1, |_, _| 1.0),
        Mat::from_fn(1, 1, |_, _| 0.5),
    )
    .unwrap();
    let cl = feedback(&g, &k, FeedbackSign::Negative).unwrap();
    assert!((dc_gain(&cl).unwrap()[(0, 0)] - 0.5).abs() < 1e-15);
    // Closed-loop pole: 1 + 2(1/(s+1) + 0.5) = 0 → 2(s + 1) + 2 = 0 → s = −2.
    let p = poles(&cl).unwrap();
    assert!((p[0] - c64::new(-2.0, 0.0)).norm() < 1e-14);
}

/// An ill-posed loop (1 + D_g D_k = 0) is refused and the error names the loop's signals.
#[test]
fn ill_posed_loop_is_refused() {
    let g = StateSpace::new(
        Mat::from_fn(1, 1, |_, _| -1.0),
        Mat::from_fn(1, 1, |_, _| 1.0),
        Mat::from_fn(1, 1, |_, _| 1.0),
        Mat::from_fn(1, 1, |_, _| 2.0),
    )
    .unwrap()
    .with_names(["x"], ["torque"], ["acceleration"])
    .unwrap();
    let k = StateSpace::gain(Mat::from_fn(1, 1, |_, _| -0.5))
        .with_names(
            Vec::<String>::new(),
            vec!["acceleration".into()],
            vec!["reaction".into()],
        )
        .unwrap();
    let err = feedback(&g, &k, FeedbackSign::Negative).unwrap_err();
    match &err {
        StateSpaceError::IllPosedLoop { signals, .. } => {
            assert_eq!(
                signals,
                &vec!["acceleration".to_string(), "reaction".to_string()]
            );
        }
        other => panic!("expected IllPosedLoop, got {other:?}"),
    }
    assert!(err.to_string().contains("acceleration"));
    // Nearly singular through round-off is refused too (1 − (1 − 1e-16)).
    let k2 = StateSpace::gain(Mat::from_fn(1, 1, |_, _| -(0.5 - 1e-17)));
    assert!(matches!(
        feedback(&g, &k2, FeedbackSign::Negative),
        Err(StateSpaceError::IllPosedLoop { .. })
    ));
}

/// `connect` refuses misspelt and undriven signals with errors naming them.
#[test]
fn connect_reports_bad_names() {
    let g = StateSpace::gain(Mat::from_fn(1, 1, |_, _| 1.0))
        .with_names(Vec::<String>::new(), vec!["u".into()], vec!["y".into()])
        .unwrap();
    let e = connect(&[&g], &[], &["u"], &["yy"]).unwrap_err();
    assert!(matches!(e, StateSpaceError::UnknownSignal { ref name, .. } if name == "yy"));
    let e = connect(&[&g], &[], &[], &["y"]).unwrap_err();
    assert!(matches!(e, StateSpaceError::UndrivenInput { ref name, system: 0 } if name == "u"));
    let e = connect(&[&g], &[Connection::new("nope", "u")], &["u"], &["y"]).unwrap_err();
    assert!(matches!(e, StateSpaceError::UnknownSignal { ref name, .. } if name == "nope"));
    let e = connect(&[&g, &g], &[], &["u"], &["y"]).unwrap_err();
    assert!(matches!(e, StateSpaceError::AmbiguousSignal { .. }));
    // An input may be read back as an output (the value at that input).
    let h = connect(&[&g], &[], &["u"], &["y", "u"]).unwrap();
    assert_eq!(h.d[(1, 0)], 1.0);
    // subsystem picks channels by name.
    let s = subsystem(&h, &["u"], &["u"]).unwrap();
    assert_eq!((s.noutputs(), s.output_names[0].as_str()), (1, "u"));
    assert!(subsystem(&h, &["x"], &["u"]).is_err());
}

/// eval_many (parallel for long lists) equals point-by-point evaluation.
#[test]
fn eval_many_matches_pointwise() {
    let mut rng = Lcg(7);
    let g = random_stable(&mut rng, 12, 3, 2, 1.0);
    let fr = FrequencyResponse::new(&g).unwrap();
    let omegas: Vec<f64> = (0..300).map(|i| 0.01 * 1.03f64.powi(i)).collect();
    let many = fr.eval_many(&omegas).unwrap();
    for (w, m) in omegas.iter().zip(&many) {
        assert!(rel_err(m, &direct(&g, c64::new(0.0, *w))) < 1e-11);
    }
}

//! Roger fit: exact recovery, constraints, nesting, weights and bad input.
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_core::{Mat, c64};
use asefin_rfa::{ElementWeighting, RfaError, RogerFit, RogerOptions, Weighting, fit_roger};
use proptest::prelude::*;
use support::{Lcg, grid, max_diff, roger_table, synthetic_gaf};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Q generated from known A_i and lag roots (Roger's form itself) is fitted back to 1e-9:
    /// the least-squares problem has an exact solution, which the fit must find.
    #[test]
    fn exact_recovery_of_known_coefficients(
        rows in 1usize..5, cols in 1usize..5, n_lags in 1usize..5,
        beta1 in 0.03f64..0.3, ratio in 1.6f64..3.0, extra in 2usize..10, seed in 0u64..10_000,
        exact_at_zero in any::<bool>(),
    ) {
        let lags: Vec<f64> = (0..n_lags).map(|n| beta1 * ratio.powi(n as i32)).collect();
        let mut rng = Lcg(seed);
        let coefficients: Vec<Mat<f64>> = (0..n_lags + 3).map(|_| rng.matrix(rows, cols)).collect();
        let k = grid(n_lags + 3 + extra);
        let q = roger_table(&k, &coefficients, &lags);
        let fit = fit_roger(&k, &q, &RogerOptions::with_lags(lags.clone()).exact_at_zero(exact_at_zero)).unwrap();
        for (a, b) in fit.coefficients.iter().zip(&coefficients) {
            prop_assert!(max_diff(a, b) < 1e-9, "coefficient error {}", max_diff(a, b));
        }
        prop_assert!(fit.report.max_error < 1e-9);
        prop_assert_eq!(fit.aero_states(), n_lags * cols);
    }

    /// Adding a lag root nests the model (the old one is the new one with A_new = 0), so the
    /// least-squares residual on the same data cannot grow.
    #[test]
    fn more_lags_never_increase_the_residual(
        n_lags in 1usize..4, beta1 in 0.03f64..0.5, ratio in 1.5f64..4.0, new_lag in 0.02f64..3.0,
        seed in 0u64..1000, exact_at_zero in any::<bool>(),
    ) {
        let lags: Vec<f64> = (0..n_lags).map(|n| beta1 * ratio.powi(n as i32)).collect();
        prop_assume!(lags.iter().all(|b| (b - new_lag).abs() > 0.05 * new_lag));
        let k = grid(14);
        let q = synthetic_gaf(3, &k, seed);
        let base = fit_roger(&k, &q, &RogerOptions::with_lags(lags.clone()).exact_at_zero(exact_at_zero)).unwrap();
        let mut more = lags.clone();
        more.push(new_lag);
        let richer = fit_roger(&k, &q, &RogerOptions::with_lags(more).exact_at_zero(exact_at_zero)).unwrap();
        prop_assert!(
            richer.report.weighted_residual <= base.report.weighted_residual * (1.0 + 1e-9),
            "{} > {}", richer.report.weighted_residual, base.report.weighted_residual
        );
    }
}

/// The constrained fit reproduces the steady GAF exactly: A0 = Re Q(0) and Q̂(0) = Q(0) for a
/// table that is not of rational form (so an unconstrained fit would miss it).
#[test]
fn constrained_fit_reproduces_q0_and_chosen_points() {
    let k = grid(12);
    let q = synthetic_gaf(4, &k, 7);
    let free = fit_roger(
        &k,
        &q,
        &RogerOptions::with_lags(vec![0.1, 0.5]).exact_at_zero(false),
    )
    .unwrap();
    let fit = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.1, 0.5])).unwrap();
    let q0 = fit.evaluate(c64::new(0.0, 0.0));
    let free0 = free.evaluate(c64::new(0.0, 0.0));
    let (mut err, mut free_err) = (0.0_f64, 0.0_f64);
    for j in 0..4 {
        for i in 0..4 {
            err = err.max((q0[(i, j)] - q[0][(i, j)]).norm());
            free_err = free_err.max((free0[(i, j)] - q[0][(i, j)]).norm());
            assert_eq!(fit.a0()[(i, j)], q[0][(i, j)].re);
        }
    }
    assert!(err == 0.0, "Q(0) error {err}");
    assert!(
        free_err > 1e-4,
        "the unconstrained fit should miss Q(0), error {free_err}"
    );
    // k = 1.0 is not a table frequency: an error naming the nearest one.
    let err = fit_roger(
        &k,
        &q,
        &RogerOptions::with_lags(vec![0.1]).exact_at(vec![1.0]),
    )
    .unwrap_err();
    assert!(
        matches!(err, RfaError::ConstraintPointNotInTable { .. }),
        "{err}"
    );
    let fit = fit_roger(
        &k,
        &q,
        &RogerOptions::with_lags(vec![0.1, 0.5]).exact_at(vec![k[7], k[12]]),
    )
    .unwrap();
    for &l in &[7usize, 12] {
        let v = fit.evaluate(c64::new(0.0, k[l]));
        for j in 0..4 {
            for i in 0..4 {
                assert!((v[(i, j)] - q[l][(i, j)]).norm() < 1e-12 * (1.0 + q[l][(i, j)].norm()));
            }
        }
    }
    // The constrained fits can only be worse in the least-squares sense than the free one.
    assert!(fit.report.weighted_residual >= free.report.weighted_residual);
}

/// A per-frequency weight of 0 removes a sample: with one sample corrupted and weighted 0, the
/// exact coefficients come back; relative element weights keep an exact fit exact.
#[test]
fn weights_remove_samples_and_keep_exact_fits_exact() {
    let lags = vec![0.08, 0.4];
    let mut rng = Lcg(3);
    let coefficients: Vec<Mat<f64>> = (0..5).map(|_| rng.matrix(2, 3)).collect();
    let k = grid(10);
    let mut q = roger_table(&k, &coefficients, &lags);
    q[5][(1, 2)] += c64::new(3.0, -2.0);
    let mut w = vec![1.0; k.len()];
    w[5] = 0.0;
    let opts = RogerOptions::with_lags(lags.clone()).weighting(Weighting::per_frequency(w.clone()));
    let fit = fit_roger(&k, &q, &opts).unwrap();
    for (a, b) in fit.coefficients.iter().zip(&coefficients) {
        assert!(max_diff(a, b) < 1e-10);
    }
    let relative = opts.weighting(
        Weighting::per_frequency(w).with_element(ElementWeighting::Relative { floor: 1e-3 }),
    );
    let fit = fit_roger(&k, &q, &relative).unwrap();
    for (a, b) in fit.coefficients.iter().zip(&coefficients) {
        assert!(max_diff(a, b) < 1e-10);
    }
    // The corrupted sample shows up as the worst element and frequency of the report.
    assert_eq!(fit.report.worst_element, (1, 2));
    assert_eq!(fit.report.worst_reduced_frequency, k[5]);
}

/// The default lag roots follow β_n = 1.7·k_max·(n/(N+1))² (Karpel 1982) and are used when
/// none are given.
#[test]
fn default_lags_rule() {
    let lags = asefin_rfa::default_lags(2.0, 4).unwrap();
    let expected = [0.136, 0.544, 1.224, 2.176];
    for (a, b) in lags.iter().zip(expected) {
        assert!((a - b).abs() < 1e-12);
    }
    let k = grid(12);
    let q = synthetic_gaf(2, &k, 1);
    let fit = fit_roger(&k, &q, &RogerOptions::default()).unwrap();
    assert_eq!(fit.lags, lags);
    assert!(asefin_rfa::default_lags(0.0, 2).is_err());
    assert!(asefin_rfa::default_lags(1.0, 0).unwrap().is_empty());
}

/// `lag_count = 0`: the quasi-steady fit A0 + A1 p + A2 p² without lag terms recovers a table
/// that is exactly linear in ik (piston theory's) with A2 = 0, and leaves a residual on one
/// that is not.
#[test]
fn no_lags_fits_a_linear_table_exactly() {
    let k = grid(8);
    let a0 = Mat::from_fn(2, 2, |i, j| 1.0 + i as f64 - 0.5 * j as f64);
    let a1 = Mat::from_fn(2, 2, |i, j| 0.3 * (i + 2 * j) as f64 - 0.2);
    let q: Vec<Mat<c64>> = k
        .iter()
        .map(|&k| Mat::from_fn(2, 2, |i, j| c64::new(a0[(i, j)], k * a1[(i, j)])))
        .collect();
    let options = RogerOptions {
        lag_count: 0,
        ..RogerOptions::default()
    };
    let fit = fit_roger(&k, &q, &options).unwrap();
    assert!(fit.lags.is_empty() && fit.lag_coefficients().is_empty());
    for i in 0..2 {
        for j in 0..2 {
            assert!((fit.a0()[(i, j)] - a0[(i, j)]).abs() < 1e-12);
            assert!((fit.a1()[(i, j)] - a1[(i, j)]).abs() < 1e-12);
            assert!(fit.a2()[(i, j)].abs() < 1e-12);
        }
    }
    // A Roger table with lag terms is fitted exactly with its lags, not without them.
    let lags = [0.2, 0.9];
    let coefficients: Vec<Mat<f64>> = (0..5)
        .map(|n| Mat::from_fn(2, 2, |i, j| 0.5 + 0.1 * (n + i + 2 * j) as f64))
        .collect();
    let lagged = roger_table(&k, &coefficients, &lags);
    let quasi_steady = fit_roger(&k, &lagged, &options).unwrap();
    let exact = fit_roger(&k, &lagged, &RogerOptions::with_lags(lags)).unwrap();
    assert!(exact.report.max_error < 1e-10, "{}", exact.report.max_error);
    assert!(
        quasi_steady.report.max_error > 1e-3,
        "{}",
        quasi_steady.report.max_error
    );
}

/// Bad input gives a clear error naming the value: non-positive and repeated lag roots, fewer
/// equations than unknowns, NaN in Q, inconsistent shapes and counts, negative and repeated k.
#[test]
fn bad_input_is_refused() {
    let k = grid(6);
    let q = synthetic_gaf(2, &k, 2);
    let fit =
        |k: &[f64], q: &[Mat<c64>], lags: Vec<f64>| fit_roger(k, q, &RogerOptions::with_lags(lags));
    let e = fit(&k, &q, vec![0.1, -0.2]).unwrap_err();
    assert!(
        matches!(e, RfaError::NonPositiveLag { index: 1, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("-0.2"));
    assert!(matches!(
        fit(&k, &q, vec![0.0]).unwrap_err(),
        RfaError::NonPositiveLag { index: 0, .. }
    ));
    assert!(matches!(
        fit(&k, &q, vec![f64::NAN]).unwrap_err(),
        RfaError::NonPositiveLag { .. }
    ));
    let e = fit(&k, &q, vec![0.3, 0.1, 0.3]).unwrap_err();
    assert!(
        matches!(
            e,
            RfaError::RepeatedLag {
                first: 0,
                second: 2,
                ..
            }
        ),
        "{e}"
    );
    // 7 samples (one at k = 0) give 13 real equations: 11 lags need 14 unknowns.
    let e = fit(&k, &q, (1..=11).map(|n| 0.1 * n as f64).collect()).unwrap_err();
    assert!(
        matches!(
            e,
            RfaError::NotEnoughData {
                equations: 13,
                unknowns: 14,
                ..
            }
        ),
        "{e}"
    );
    let mut nan = q.clone();
    nan[3][(1, 0)] = c64::new(f64::NAN, 0.0);
    let e = fit(&k, &nan, vec![0.1]).unwrap_err();
    assert!(
        matches!(
            e,
            RfaError::NonFiniteGaf {
                index: 3,
                row: 1,
                col: 0,
                ..
            }
        ),
        "{e}"
    );
    let mut shapes = q.clone();
    shapes[2] = Mat::zeros(2, 3);
    assert!(matches!(
        fit(&k, &shapes, vec![0.1]).unwrap_err(),
        RfaError::InconsistentShape { index: 2, .. }
    ));
    assert!(matches!(
        fit(&k[..3], &q, vec![0.1]).unwrap_err(),
        RfaError::CountMismatch { .. }
    ));
    let mut neg = k.clone();
    neg[1] = -0.1;
    assert!(matches!(
        fit(&neg, &q, vec![0.1]).unwrap_err(),
        RfaError::InvalidReducedFrequency { index: 1, .. }
    ));
    let mut rep = k.clone();
    rep[2] = rep[1];
    assert!(matches!(
        fit(&rep, &q, vec![0.1]).unwrap_err(),
        RfaError::RepeatedReducedFrequency { .. }
    ));
    // exact_at_zero (the default) needs k = 0 in the table.
    let e = fit(&k[1..], &q[1..], vec![0.1]).unwrap_err();
    assert!(
        matches!(e, RfaError::ConstraintPointNotInTable { .. }),
        "{e}"
    );
    assert!(
        fit_roger(
            &k[1..],
            &q[1..],
            &RogerOptions::with_lags(vec![0.1]).exact_at_zero(false)
        )
        .is_ok()
    );
    let bad_w =
        RogerOptions::with_lags(vec![0.1]).weighting(Weighting::per_frequency(vec![1.0; 3]));
    assert!(matches!(
        fit_roger(&k, &q, &bad_w).unwrap_err(),
        RfaError::InvalidOption { .. }
    ));
}

/// The JSON form (coefficients as row-major arrays) reads back to the same fit.
#[test]
fn json_round_trip() {
    let k = grid(10);
    let q = synthetic_gaf(3, &k, 5);
    let fit = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.1, 0.6])).unwrap();
    let text = serde_json::to_string(&fit).unwrap();
    let back: RogerFit = serde_json::from_str(&text).unwrap();
    // serde_json's default float parsing may be off by one ulp.
    assert_eq!(back.lags, fit.lags);
    for (a, b) in back.coefficients.iter().zip(&fit.coefficients) {
        assert!(max_diff(a, b) < 1e-15);
    }
    assert!((back.report.max_error - fit.report.max_error).abs() < 1e-16);
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 5);
    // An inconsistent file (a coefficient missing, a negative lag) is refused on reading.
    let mut missing = v.clone();
    missing["coefficients"].as_array_mut().unwrap().pop();
    assert!(serde_json::from_value::<RogerFit>(missing).is_err());
    v["lags"][0] = serde_json::json!(-0.1);
    let err = serde_json::from_value::<RogerFit>(v.clone()).unwrap_err();
    assert!(err.to_string().contains("lag root"), "{err}");
    assert_eq!(v["coefficients"][0].as_array().unwrap().len(), 3);
}

/// The report warns about lag roots outside [smallest positive k, 1.7·k_max] and about an
/// ill-conditioned regression (many nearly equal lag columns); a well-posed fit has neither.
#[test]
fn report_warns_about_lags_and_conditioning() {
    use asefin_rfa::FitWarning;
    let k = grid(20);
    let q = synthetic_gaf(2, &k, 9);
    let good = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.05, 0.3, 1.2])).unwrap();
    println!(
        "well-posed condition estimate {:.3e}",
        good.report.condition_estimate
    );
    assert!(
        good.report.warnings.is_empty(),
        "{:?}",
        good.report.warnings
    );
    let outside = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.001, 0.3, 5.0])).unwrap();
    let lags: Vec<f64> = outside
        .report
        .warnings
        .iter()
        .filter_map(|w| match w {
            FitWarning::LagOutsideRange { lag, .. } => Some(*lag),
            _ => None,
        })
        .collect();
    assert_eq!(lags, vec![0.001, 5.0]);
    let crowded: Vec<f64> = (0..8).map(|n| 0.3 * 1.02f64.powi(n)).collect();
    let ill = fit_roger(&k, &q, &RogerOptions::with_lags(crowded)).unwrap();
    println!(
        "crowded condition estimate {:.3e}",
        ill.report.condition_estimate
    );
    assert!(
        ill.report
            .warnings
            .iter()
            .any(|w| matches!(w, FitWarning::IllConditioned { .. }))
    );
}

/// An element weight constant over k does not change Roger's solution (each element has its own
/// coefficients, so its objective is only rescaled).
#[test]
fn constant_element_weights_leave_roger_unchanged() {
    let k = grid(12);
    let q = synthetic_gaf(3, &k, 4);
    let lags = vec![0.05, 0.3, 1.0];
    let plain = fit_roger(&k, &q, &RogerOptions::with_lags(lags.clone())).unwrap();
    let weighted = fit_roger(
        &k,
        &q,
        &RogerOptions::with_lags(lags).weighting(
            Weighting::uniform().with_element(ElementWeighting::NormalizedByPeak { floor: 1e-3 }),
        ),
    )
    .unwrap();
    for (a, b) in plain.coefficients.iter().zip(&weighted.coefficients) {
        assert!(max_diff(a, b) < 1e-12);
    }
    assert_ne!(
        plain.report.weighted_residual,
        weighted.report.weighted_residual
    );
}

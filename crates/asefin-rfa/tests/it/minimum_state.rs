//! Minimum-state fit: the Roger-equivalent case, recovery from a perturbed start, state
//! economy against Roger on a multi-mode table, bad input.
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_core::{Mat, c64};
use asefin_rfa::{MinimumStateOptions, RfaError, RogerOptions, fit_minimum_state, fit_roger};
use proptest::prelude::*;
use support::{Lcg, grid, max_diff, roger_table, synthetic_gaf};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Roger's form with N lags is the minimum-state form with each β_n repeated min(n_out, n_in) times
    /// (D·(pI − R)⁻¹·E·p = Σ_n A_{n+2}·p/(p + β_n) with E = [I; I; …]): a table generated from
    /// known Roger coefficients is fitted back to 1e-9 by the minimum-state method.
    #[test]
    fn roger_equivalent_case_recovers_exactly(
        rows in 1usize..5, cols in 1usize..4, n_lags in 1usize..4,
        beta1 in 0.03f64..0.3, ratio in 1.6f64..3.0, seed in 0u64..10_000,
    ) {
        let lags: Vec<f64> = (0..n_lags).map(|n| beta1 * ratio.powi(n as i32)).collect();
        let mut rng = Lcg(seed);
        let coefficients: Vec<Mat<f64>> = (0..n_lags + 3).map(|_| rng.matrix(rows, cols)).collect();
        let k = grid(n_lags + 8);
        let q = roger_table(&k, &coefficients, &lags);
        let roots: Vec<f64> = lags.iter().flat_map(|&b| std::iter::repeat_n(b, rows.min(cols))).collect();
        let fit = fit_minimum_state(&k, &q, &MinimumStateOptions::with_roots(roots)).unwrap();
        prop_assert!(fit.report.max_error < 1e-9, "max error {}", fit.report.max_error);
        prop_assert!(max_diff(&fit.a0, &coefficients[0]) < 1e-9);
        prop_assert!(max_diff(&fit.a1, &coefficients[1]) < 1e-9);
        prop_assert!(max_diff(&fit.a2, &coefficients[2]) < 1e-9);
        prop_assert_eq!(fit.aero_states(), n_lags * rows.min(cols));
    }
}

/// A table generated from a known minimum-state model (distinct roots, random D and E) is
/// recovered by the alternating least squares started from a perturbed E (not from the
/// Roger-based start): the iteration itself converges to the exact model.
#[test]
fn alternating_least_squares_recovers_a_known_model_from_a_perturbed_start() {
    let (n, roots) = (4, vec![0.1, 0.45, 1.3]);
    let mut rng = Lcg(11);
    let (a0, a1, a2) = (rng.matrix(n, n), rng.matrix(n, n), rng.matrix(n, n));
    let d = rng.matrix(n, 3);
    let e = rng.matrix(3, n);
    let k = grid(14);
    let q: Vec<Mat<c64>> = k
        .iter()
        .map(|&k| {
            let p = c64::new(0.0, k);
            Mat::from_fn(n, n, |i, j| {
                let lag: c64 = (0..3)
                    .map(|s| d[(i, s)] * e[(s, j)] * p / (p + roots[s]))
                    .sum();
                a0[(i, j)] + p * a1[(i, j)] + p * p * a2[(i, j)] + lag
            })
        })
        .collect();
    let start = &e + rng.matrix(3, n) * 0.3;
    let opts = MinimumStateOptions::with_roots(roots.clone())
        .initial_e(start)
        .iterations(2000, 0.0);
    let fit = fit_minimum_state(&k, &q, &opts).unwrap();
    println!(
        "ALS from perturbed start: {} iterations, max error {:.3e}",
        fit.iterations, fit.report.max_error
    );
    assert!(
        fit.report.max_error < 1e-9,
        "max error {}",
        fit.report.max_error
    );
    assert!(max_diff(&fit.a2, &a2) < 1e-8);
    // JSON round trip, and a file with a wrongly shaped E is refused on reading.
    let mut v = serde_json::to_value(&fit).unwrap();
    let back: asefin_rfa::MinimumStateFit = serde_json::from_value(v.clone()).unwrap();
    let p = c64::new(0.0, 0.7);
    assert!((back.evaluate(p)[(1, 2)] - fit.evaluate(p)[(1, 2)]).norm() < 1e-14);
    v["e"].as_array_mut().unwrap().pop();
    assert!(serde_json::from_value::<asefin_rfa::MinimumStateFit>(v).is_err());
}

/// On a 6-mode table that is not of rational form (quadratic part plus three rank-2
/// Theodorsen-like lag parts, see `support::synthetic_gaf`), the minimum-state fit with a few
/// states reaches an error comparable to Roger's with 4 lags (24 states).
#[test]
fn minimum_state_needs_far_fewer_states_than_roger() {
    let k = support::TYPICAL_K.to_vec();
    let q = synthetic_gaf(6, &k, 21);
    let roger = fit_roger(
        &k,
        &q,
        &RogerOptions::with_lags(asefin_rfa::default_lags(2.0, 4).unwrap()),
    )
    .unwrap();
    println!(
        "Roger 4 lags: states {} max {:.3e} rms {:.3e}",
        roger.aero_states(),
        roger.report.max_error,
        roger.report.rms_error
    );
    let mut errors = Vec::new();
    for states in [3, 6, 8] {
        let ms = fit_minimum_state(
            &k,
            &q,
            &MinimumStateOptions::with_states(states).iterations(150, 1e-8),
        )
        .unwrap();
        println!(
            "MS {states} states: max {:.3e} rms {:.3e} iterations {} converged {}",
            ms.report.max_error, ms.report.rms_error, ms.iterations, ms.converged
        );
        errors.push((states, ms.report.max_error, ms.report.rms_error));
    }
    // 6 states (a quarter of Roger's 24) come within 25 % of Roger's errors; 8 beat them.
    let (_, max6, rms6) = errors[1];
    assert!(max6 < 1.25 * roger.report.max_error && rms6 < 1.25 * roger.report.rms_error);
    let (_, max8, rms8) = errors[2];
    assert!(max8 < roger.report.max_error && rms8 < roger.report.rms_error);
    // More states never hurt much; 3 states are clearly worse (the test can fail).
    assert!(errors[0].2 > 2.0 * roger.report.rms_error);
}

/// Bad input: no states, a root repeated more than n_in times, a non-positive root, an
/// initial E of the wrong shape, too few data for the unknowns.
#[test]
fn bad_input_is_refused() {
    let k = grid(8);
    let q = synthetic_gaf(2, &k, 3);
    let fit = |o: MinimumStateOptions| fit_minimum_state(&k, &q, &o).unwrap_err();
    assert!(matches!(
        fit(MinimumStateOptions::with_states(0)),
        RfaError::InvalidOption { .. }
    ));
    assert!(matches!(
        fit(MinimumStateOptions::with_roots(vec![0.2, 0.2, 0.2])),
        RfaError::InvalidOption { .. }
    ));
    assert!(matches!(
        fit(MinimumStateOptions::with_roots(vec![0.2, -1.0])),
        RfaError::NonPositiveLag { index: 1, .. }
    ));
    assert!(matches!(
        fit(MinimumStateOptions::with_roots(vec![0.2, 0.5]).initial_e(Mat::zeros(3, 2))),
        RfaError::InvalidOption { .. }
    ));
    let e = fit_minimum_state(&k[..2], &q[..2], &MinimumStateOptions::with_states(2)).unwrap_err();
    assert!(matches!(e, RfaError::NotEnoughData { .. }), "{e}");
}

/// Weighted and unconstrained variants keep an exact model exact: a Roger-equivalent table
/// fitted with peak-normalized or relative element weights and per-frequency weights, with and
/// without the k = 0 constraint, comes back to 1e-9 (the weights change which errors count,
/// not the exact solution).
#[test]
fn weighted_variants_recover_an_exact_model() {
    use asefin_rfa::{ElementWeighting, Weighting};
    let lags = [0.07, 0.5];
    let mut rng = Lcg(17);
    let coefficients: Vec<Mat<f64>> = (0..5).map(|_| rng.matrix(3, 2)).collect();
    let k = grid(10);
    let q = roger_table(&k, &coefficients, &lags);
    let roots = vec![0.07, 0.07, 0.5, 0.5];
    let freq: Vec<f64> = (0..k.len()).map(|l| 1.0 + 0.1 * l as f64).collect();
    for element in [
        ElementWeighting::NormalizedByPeak { floor: 1e-3 },
        ElementWeighting::Relative { floor: 1e-3 },
    ] {
        for exact_at_zero in [true, false] {
            let opts = MinimumStateOptions::with_roots(roots.clone())
                .weighting(Weighting::per_frequency(freq.clone()).with_element(element.clone()))
                .exact_at_zero(exact_at_zero);
            let fit = fit_minimum_state(&k, &q, &opts).unwrap();
            assert!(
                fit.report.max_error < 1e-9,
                "{element:?} {exact_at_zero}: {}",
                fit.report.max_error
            );
            assert!(max_diff(&fit.a1, &coefficients[1]) < 1e-9);
        }
    }
}

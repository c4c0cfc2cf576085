//! Theodorsen's function C(k) (exact, from Hankel functions) fitted over 0 ≤ k ≤ 2, against
//! R. T. Jones' two-lag approximation (NACA Report 681, 1940).
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_core::c64;
use asefin_rfa::{ElementWeighting, RogerFit, RogerOptions, Weighting, fit_roger, optimize_lags};
use support::{
    j0, j1, jones, max_relative_error, theodorsen, theodorsen_fit_k, theodorsen_table, y0, y1,
};

fn fitted(fit: &RogerFit) -> impl Fn(f64) -> c64 + '_ {
    |k| fit.evaluate(c64::new(0.0, k))[(0, 0)]
}

/// R. T. Jones' approximation errs by up to 2.34 % (relative) on 0 ≤ k ≤ 2, near k ≈ 0.56
/// (computed here against the exact C(k); the issue quotes "up to 2.3 %").
#[test]
fn jones_approximation_error() {
    let (e, k) = max_relative_error(jones);
    println!(
        "R.T. Jones: max relative error {:.4} % at k = {k}",
        100.0 * e
    );
    assert!(e > 0.0225 && e < 0.0240, "{e}");
}

/// The 2-lag fit with Jones' roots β = (0.0455, 0.3) has lag coefficients close to Jones'
/// −0.165 and −0.335 and a maximum error below 2 % (below Jones' own).
#[test]
fn two_lag_fit_with_jones_roots() {
    let k = theodorsen_fit_k();
    let fit = fit_roger(
        &k,
        &theodorsen_table(&k),
        &RogerOptions::with_lags(vec![0.0455, 0.3]),
    )
    .unwrap();
    let lag = fit.lag_coefficients();
    let (e, at) = max_relative_error(fitted(&fit));
    println!(
        "2 lags (0.0455, 0.3): A1 = {:.5}, A2 = {:.5}, A3 = {:.4}, A4 = {:.4}, max relative error {:.3} % at k = {at}",
        fit.a1()[(0, 0)],
        fit.a2()[(0, 0)],
        lag[0][(0, 0)],
        lag[1][(0, 0)],
        100.0 * e
    );
    assert_eq!(fit.a0()[(0, 0)], 1.0);
    assert!((lag[0][(0, 0)] + 0.165).abs() < 0.02, "{}", lag[0][(0, 0)]);
    assert!((lag[1][(0, 0)] + 0.335).abs() < 0.035, "{}", lag[1][(0, 0)]);
    assert!(e < 0.02, "{e}");
    assert!(e < max_relative_error(jones).0);
    // Weighting by 1/|C| minimizes the relative error at the samples: its rms is lower there.
    let rel = RogerOptions::with_lags(vec![0.0455, 0.3])
        .weighting(Weighting::uniform().with_element(ElementWeighting::Relative { floor: 1e-3 }));
    let fit_rel = fit_roger(&k, &theodorsen_table(&k), &rel).unwrap();
    let rms_relative = |f: &RogerFit| {
        let s: f64 = k
            .iter()
            .map(|&k| ((fitted(f)(k) - theodorsen(k)).norm() / theodorsen(k).norm()).powi(2))
            .sum();
        (s / k.len() as f64).sqrt()
    };
    let (e_rel, _) = max_relative_error(fitted(&fit_rel));
    println!(
        "2 lags: rms relative error at the samples {:.3} % (uniform), {:.3} % (relative weights); max {:.3} % (relative weights)",
        100.0 * rms_relative(&fit),
        100.0 * rms_relative(&fit_rel),
        100.0 * e_rel
    );
    assert!(rms_relative(&fit_rel) < rms_relative(&fit));
    assert!(e_rel < 0.02);
}

/// Four well-placed lags, β = (0.01, 0.05, 0.2, 0.8), bring the error below 1 %; optimizing
/// the four roots (Nelder–Mead in ln β) lowers it further; the default rule
/// β_n = 1.7·k_max·(n/5)² places them too high for this low-frequency lag.
#[test]
fn four_lags_below_one_percent() {
    let k = theodorsen_fit_k();
    let q = theodorsen_table(&k);
    let fit = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.01, 0.05, 0.2, 0.8])).unwrap();
    let (e, _) = max_relative_error(fitted(&fit));
    let default = fit_roger(&k, &q, &RogerOptions::default()).unwrap();
    let (e_default, _) = max_relative_error(fitted(&default));
    let best = optimize_lags(&k, &q, &RogerOptions::with_lags(vec![0.01, 0.05, 0.2, 0.8])).unwrap();
    let (e_best, _) = max_relative_error(fitted(&best));
    println!(
        "4 lags (0.01, 0.05, 0.2, 0.8): max relative error {:.3} %",
        100.0 * e
    );
    println!(
        "4 default lags {:?}: max relative error {:.3} %",
        default.lags,
        100.0 * e_default
    );
    println!(
        "4 optimized lags {:?}: max relative error {:.3} %, residual {:.3e} -> {:.3e}",
        best.lags,
        100.0 * e_best,
        fit.report.weighted_residual,
        best.report.weighted_residual
    );
    assert!(e < 0.01, "{e}");
    assert!(best.report.weighted_residual < fit.report.weighted_residual);
    assert!(e_best < e);
    assert!(best.lags.windows(2).all(|w| w[0] < w[1]) && best.lags[0] > 0.0);
}

#[test]
fn theodorsen_matches_published_values() {
    // Bisplinghoff, Ashley & Halfman, Aeroelasticity (1955), Table 5-1: C(0.1) = 0.8319 − 0.1723i,
    // C(1.0) = 0.5394 − 0.1003i; the Wronskian J1·Y0 − J0·Y1 = 2/(πx) (A&S 9.1.16).
    let c = theodorsen(0.1);
    assert!((c.re - 0.8319).abs() < 5e-5 && (c.im + 0.1723).abs() < 5e-5);
    let c = theodorsen(1.0);
    assert!((c.re - 0.5394).abs() < 5e-5 && (c.im + 0.1003).abs() < 5e-5);
    for x in [0.05, 0.5, 1.7, 3.0, 6.0] {
        let w = j1(x) * y0(x) - j0(x) * y1(x);
        assert!(
            (w - 2.0 / (std::f64::consts::PI * x)).abs() < 1e-13,
            "Wronskian at {x}"
        );
    }
}

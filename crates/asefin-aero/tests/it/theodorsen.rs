#![allow(clippy::unwrap_used, missing_docs)]
//! High-aspect-ratio wing vs Theodorsen's strip theory.
use crate::support;
use support::*;

/// Bessel functions and C(k) against tabulated values (Abramowitz & Stegun table 9.1;
/// Bisplinghoff, Ashley & Halfman table 5-1: C(0.1) = 0.8319 − 0.1723i, C(0.5) = 0.5979 − 0.1507i,
/// C(1) = 0.5394 − 0.1003i).
#[test]
fn theodorsen_function_matches_tables() {
    assert!((bessel_j(0, 1.0) - 0.765_197_686_6).abs() < 1e-9);
    assert!((bessel_j(1, 1.0) - 0.440_050_585_7).abs() < 1e-9);
    assert!((bessel_y0(1.0) - 0.088_256_964_2).abs() < 1e-9);
    assert!((bessel_y1(1.0) + 0.781_212_821_3).abs() < 1e-9);
    for (k, f, g) in [
        (0.1, 0.8319, -0.1723),
        (0.5, 0.5979, -0.1507),
        (1.0, 0.5394, -0.1003),
    ] {
        let c = theodorsen(k);
        assert!(
            (c.re - f).abs() < 2e-4 && (c.im - g).abs() < 2e-4,
            "C({k}) = {c}"
        );
    }
}

#![allow(clippy::unwrap_used, missing_docs)]
//! The Bessel functions of the strip-theory reference (Theodorsen's C(k), from the shared
//! `asefin-testing` crate, whose own tests hold C(k) against its published table) against
//! tabulated values.
use crate::support;
use support::*;

/// J₀(1), J₁(1), Y₀(1), Y₁(1) against tabulated values (Abramowitz & Stegun table 9.1).
#[test]
fn bessel_functions_match_tables() {
    assert!((bessel_j(0, 1.0) - 0.765_197_686_6).abs() < 1e-9);
    assert!((bessel_j(1, 1.0) - 0.440_050_585_7).abs() < 1e-9);
    assert!((bessel_y0(1.0) - 0.088_256_964_2).abs() < 1e-9);
    assert!((bessel_y1(1.0) + 0.781_212_821_3).abs() < 1e-9);
}

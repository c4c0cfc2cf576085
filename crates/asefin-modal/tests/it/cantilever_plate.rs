//! Cantilever square plate (root edge clamped, no shaft): λ = ω a² √(ρ t / D) of modes 1–5
//! against the converged Rayleigh–Ritz values for ν = 0.3 (3.471, 8.506, 21.28, 27.20, 30.96;
//! reproduced by the Legendre-polynomial Ritz solution of `laminated_cantilever.rs`; Leissa's NASA SP-160
//! (1969) quotes Barton's 0.2–0.7 % higher few-term values; see `common::CANTILEVER_SQUARE_LAMBDA`).
//! The mesh-convergence table is produced by `examples/cantilever_convergence.rs`.

#![allow(clippy::unwrap_used)]

use crate::common::{
    CANTILEVER_SQUARE_LAMBDA as REFERENCE, SQUARE_SIDE, square_cantilever_lambdas,
};

/// λ of modes 1–5 of the square plate of side 0.5 m at t/a = `t_over_a` on an n × n mesh.
fn lambdas(t_over_a: f64, n: usize) -> Vec<f64> {
    let a = SQUARE_SIDE;
    square_cantilever_lambdas(a, t_over_a * a, n, 0.3 * a)
}

/// Asserts that λ of modes 1–5 at t/a = `t_over_a` on an `n` × `n` mesh is within
/// `tolerance` (relative) of the reference values.
fn assert_lambdas_within(t_over_a: f64, n: usize, tolerance: f64) {
    let l = lambdas(t_over_a, n);
    for (i, (x, r)) in l.iter().zip(REFERENCE).enumerate() {
        let err = (x / r - 1.0).abs();
        assert!(
            err < tolerance,
            "mode {}: λ = {x:.4}, reference {r}, error {:.2} %",
            i + 1,
            100.0 * err
        );
    }
}

/// Modes 1–5 within 1.5 % on a 16 × 16 mesh (t/a = 0.01).
#[test]
fn cantilever_square_plate_modes_1_to_5_within_1_5_percent() {
    assert_lambdas_within(0.01, 16, 0.015);
}

/// Thin limit t/a = 0.001: still within 2 % (no shear locking: a locking element would be
/// far too stiff here).
#[test]
fn cantilever_square_plate_thin_limit_does_not_lock() {
    assert_lambdas_within(0.001, 16, 0.02);
}

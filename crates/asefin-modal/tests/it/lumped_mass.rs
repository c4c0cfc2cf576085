//! The lumped (translational-only) plate mass against the consistent MITC4 mass and against
//! The cantilever square plate: λ = ω a² √(ρ t / D) of modes 1–5 (ν = 0.3: 3.471, 8.506,
//! 21.28, 27.20, 30.96: the converged Rayleigh–Ritz solution, `common::CANTILEVER_SQUARE_LAMBDA`). The massless rotations leave M positive semi-definite; the
//! dense inverse-form solve and subspace iteration both take it.

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_modal::{EigenSolver, FinStructure, MassMatrix, ModalError};
use common::{CANTILEVER_SQUARE_LAMBDA as REFERENCE, cantilever, square_lambdas, square_mesh};

/// The clamped square plate on an n × n mesh with the given mass.
fn plate(n: usize, mass: MassMatrix) -> FinStructure {
    cantilever(square_mesh(n), mass)
}

fn lambdas(n: usize, mass: MassMatrix, solver: EigenSolver) -> Vec<f64> {
    square_lambdas(&plate(n, mass), 5, solver)
}

/// Lumped and consistent frequencies converge to each other at O(h²) under refinement:
/// their relative difference falls by 3.5–4.5× per halving of h for modes 1–3 (measured
/// 0.0238 → 0.0061 → 0.0015 for mode 1 on 4², 8², 16² meshes), the lumped mass from below.
#[test]
fn lumped_converges_to_consistent_at_second_order() {
    let diff = |n| {
        let l = lambdas(n, MassMatrix::Lumped, EigenSolver::Dense);
        let c = lambdas(n, MassMatrix::Consistent, EigenSolver::Dense);
        l.iter()
            .zip(&c)
            .map(|(a, b)| a / b - 1.0)
            .collect::<Vec<_>>()
    };
    let (d4, d8, d16) = (diff(4), diff(8), diff(16));
    for mode in 0..3 {
        assert!(
            d4[mode] < 0.0 && d8[mode] < 0.0 && d16[mode] < 0.0,
            "{d16:?}"
        );
        for (coarse, fine) in [(d4[mode], d8[mode]), (d8[mode], d16[mode])] {
            let rate = coarse / fine;
            assert!(
                (3.5..4.5).contains(&rate),
                "mode {}: difference {coarse:.3e} -> {fine:.3e}, ratio {rate:.2}",
                mode + 1
            );
        }
    }
}

/// Independent truth: the lumped mass on a 16 × 16 mesh is within 1.5 % of the converged Ritz modes 1–5
/// (measured −0.1 %, −0.4 %, −0.3 %, −1.0 %, −0.7 %) and below them, where the consistent mass
/// is above (modes 1–5 bracketed).
#[test]
fn lumped_cantilever_plate_against_the_converged_ritz() {
    let l = lambdas(16, MassMatrix::Lumped, EigenSolver::Dense);
    let c = lambdas(16, MassMatrix::Consistent, EigenSolver::Dense);
    for (i, r) in REFERENCE.iter().enumerate() {
        let err = l[i] / r - 1.0;
        assert!(
            err.abs() < 0.015,
            "mode {}: λ = {:.4}, reference {r}, error {:.2} %",
            i + 1,
            l[i],
            100.0 * err
        );
        assert!(
            l[i] < *r && c[i] > *r,
            "mode {}: {} < {r} < {}",
            i + 1,
            l[i],
            c[i]
        );
    }
}

/// The positive semi-definite M (massless rotations): subspace iteration gives the dense
/// solve's frequencies and mass-normalized shapes.
#[test]
fn subspace_iteration_takes_the_massless_rotations() {
    let fin = plate(12, MassMatrix::Lumped);
    let (dense, phi_d) = fin.elastic_modes_with(4, EigenSolver::Dense).unwrap();
    let (sub, phi_s) = fin
        .elastic_modes_with(4, EigenSolver::SubspaceIteration)
        .unwrap();
    let m = fin.mass_matrix();
    let n = m.nrows();
    for c in 0..4 {
        assert!(
            (sub[c] / dense[c] - 1.0).abs() < 1e-8,
            "{sub:?} vs {dense:?}"
        );
        let quad = |phi: &asefin_core::Mat<f64>| {
            (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| phi[(i, c)] * m[(i, j)] * phi[(j, c)])
                .sum::<f64>()
        };
        assert!((quad(&phi_d) - 1.0).abs() < 1e-9 && (quad(&phi_s) - 1.0).abs() < 1e-9);
    }
}

/// More modes than DOFs with mass is refused by count, naming `modes.count`.
#[test]
fn more_modes_than_masses_is_refused() {
    let fin = plate(2, MassMatrix::Lumped);
    // 2 × 2 mesh: 9 grids, 3 clamped at the root: 6 translations with mass.
    assert!(fin.elastic_modes(6).is_ok());
    match fin.elastic_modes(7) {
        Err(ModalError::InvalidCount { field, value, .. }) => {
            assert_eq!((field.as_str(), value), ("modes.count", 7));
        }
        other => panic!("{other:?}"),
    }
}

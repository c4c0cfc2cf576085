//! Benchmark: mesh generation + assembly of K and M + generalized eigen-solve + modal
//! reduction (5 elastic modes) of the reference fin on a 30 × 30 mesh (2 859 DOFs), and
//! the paper's 6 × 7 mesh for comparison.
//!
//! Run: `cargo bench -p asefin-modal --bench assembly_eigen`

#![allow(clippy::unwrap_used)]

#[path = "../tests/it/common/mod.rs"]
mod common;

use asefin_modal::{EigenSolver, FinStructure, MeshSpec};

fn main() {
    divan::main();
}

/// The reference fin on its shaft (K_θ = 2000, K_φ = 5000 N·m/rad) on a chordwise × spanwise
/// mesh.
fn fin(chordwise: usize, spanwise: usize) -> FinStructure {
    common::reference_fin_on_shaft(
        MeshSpec {
            chordwise,
            spanwise,
        },
        2000.0,
        5000.0,
    )
}

/// Assembly only, 30 × 30.
#[divan::bench(sample_count = 5)]
fn assembly_30x30() -> FinStructure {
    fin(30, 30)
}

/// Assembly + eigen-solve + modal reduction, 30 × 30.
#[divan::bench(sample_count = 5)]
fn assembly_and_modes_30x30() -> f64 {
    fin(30, 30)
        .modal_model(5, 0.02)
        .unwrap()
        .elastic_frequencies_hz()[0]
}

/// The same with the full dense eigen-decomposition (for comparison).
#[divan::bench(sample_count = 1)]
fn assembly_and_modes_30x30_dense() -> f64 {
    fin(30, 30)
        .modal_model_with(5, 0.02, EigenSolver::Dense)
        .unwrap()
        .elastic_frequencies_hz()[0]
}

/// Assembly + eigen-solve + modal reduction, 12 × 14 (under 1000 DOFs: dense solver).
#[divan::bench(sample_count = 5)]
fn assembly_and_modes_12x14() -> f64 {
    fin(12, 14)
        .modal_model(5, 0.02)
        .unwrap()
        .elastic_frequencies_hz()[0]
}

/// Assembly + eigen-solve + modal reduction, the paper's 6 × 7 mesh.
#[divan::bench(sample_count = 20)]
fn assembly_and_modes_6x7() -> f64 {
    fin(6, 7)
        .modal_model(5, 0.02)
        .unwrap()
        .elastic_frequencies_hz()[0]
}

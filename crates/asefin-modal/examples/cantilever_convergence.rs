//! Mesh convergence of the cantilever square plate (root edge clamped, no shaft):
//! λ = ω a² √(ρ t / D) of modes 1–5 against the converged Rayleigh–Ritz values for ν = 0.3
//! (the polynomial Ritz solution of the integration tests, `ritz_cantilever_square`).
//!
//! Run: `cargo run --release -p asefin-modal --example cantilever_convergence`

#![allow(clippy::unwrap_used)]

#[path = "../tests/it/common/mod.rs"]
mod common;

use common::{CANTILEVER_SQUARE_LAMBDA as REFERENCE, square_cantilever_lambdas};

fn main() {
    let a = 1.0;
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let sizes = if sizes.is_empty() {
        vec![4, 6, 8, 10, 12, 16, 20, 24, 30]
    } else {
        sizes
    };
    for t_over_a in [0.01, 0.001] {
        let t = t_over_a * a;
        println!("\nt/a = {t_over_a}");
        println!("| mesh | λ1 | λ2 | λ3 | λ4 | λ5 | max |error| % |");
        println!("|---|---|---|---|---|---|---|");
        for &n in &sizes {
            let l = square_cantilever_lambdas(a, t, n, 0.0);
            let err = l
                .iter()
                .zip(REFERENCE)
                .map(|(x, r)| (x / r - 1.0).abs() * 100.0)
                .fold(0.0, f64::max);
            println!(
                "| {n}×{n} | {:.4} | {:.4} | {:.3} | {:.3} | {:.3} | {err:.2} |",
                l[0], l[1], l[2], l[3], l[4]
            );
        }
    }
}

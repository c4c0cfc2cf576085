//! Mesh convergence of the cantilever square plate (root edge clamped, no shaft):
//! λ = ω a² √(ρ t / D) of modes 1–5 against the converged Rayleigh–Ritz values for ν = 0.3
//! (the polynomial Ritz solution of the integration tests, `ritz_cantilever_square`).
//!
//! Run: `cargo run --release -p asefin-modal --example cantilever_convergence`

#![allow(clippy::unwrap_used)]

use asefin_modal::{FinStructure, Material, MeshSpec, Planform, Thickness};

const REFERENCE: [f64; 5] = [3.471, 8.506, 21.28, 27.20, 30.96];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a = 1.0;
    let material = Material {
        youngs_modulus: 70e9,
        poisson: 0.3,
        density: 2700.0,
        rigid: false,
    };
    let planform = Planform {
        root_chord: a,
        tip_chord: a,
        span: a,
        le_sweep: 0.0,
    };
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
        let d = material.bending_rigidity(t);
        let scale = a * a * (material.density * t / d).sqrt();
        println!("\nt/a = {t_over_a}");
        println!("| mesh | λ1 | λ2 | λ3 | λ4 | λ5 | max |error| % |");
        println!("|---|---|---|---|---|---|---|");
        for &n in &sizes {
            let fin = FinStructure::new(
                planform,
                material,
                Thickness::Uniform(t),
                MeshSpec {
                    chordwise: n,
                    spanwise: n,
                },
                None,
                &[],
                0.0,
            )?;
            let (lambdas, _) = fin.elastic_modes(5)?;
            let l: Vec<f64> = lambdas.iter().map(|w2| w2.sqrt() * scale).collect();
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
    Ok(())
}

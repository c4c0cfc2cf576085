//! Prints the validation tables of docs/validation.md (asefin-aero section) (markdown).
//!
//! `cargo run --release -p asefin-aero --example dlm_validation`
#![allow(clippy::unwrap_used, missing_docs)]

#[path = "../tests/it/support/mod.rs"]
mod support;

use asefin_aero::dlm::rigid_coefficients;
use asefin_aero::{AeroModel, BoxShapes, LiftingSurface};
use asefin_core::c64;
use std::f64::consts::PI;
use std::time::Instant;
use support::steady_lift_slope;

fn rect(semispan: f64, nc: usize, ns: usize) -> AeroModel {
    AeroModel::new(
        vec![LiftingSurface::trapezoid(
            1.0, 1.0, semispan, 0.0, 0.0, nc, ns,
        )],
        true,
    )
    .unwrap()
}

fn main() {
    println!("## Steady lift slope of rectangular wings (M = 0, per rad)\n");
    println!("| AR | chordwise × spanwise (half) | CLα | ");
    println!("|---|---|---|");
    let mut summary = Vec::new();
    for (ar, reference) in [(2.0, 2.47), (4.0, 3.61), (8.0, 4.59)] {
        let semi = ar / 2.0;
        let mut last = Vec::new();
        for mult in [1usize, 2, 4] {
            let nc = 4 * mult.min(2);
            let ns = (4.0 * semi) as usize * mult;
            let v = steady_lift_slope(&rect(semi, nc, ns), 0.0);
            println!("| {ar} | {nc} × {ns} | {v:.4} |");
            last.push((ns, v));
        }
        let (n1, v1) = last[1];
        let (n2, v2) = last[2];
        // Richardson in 1/N_span: v = v∞ + c/N
        let ex = (n2 as f64 * v2 - n1 as f64 * v1) / (n2 as f64 - n1 as f64);
        let helmbold = 2.0 * PI * ar / (2.0 + (ar * ar + 4.0).sqrt());
        summary.push((ar, ex, reference, helmbold));
    }
    println!(
        "\n| AR | extrapolated (1/N) | lifting-surface reference | difference | Helmbold 2πA/(2+√(A²+4)) | Helmbold / extrapolated |"
    );
    println!("|---|---|---|---|---|---|");
    for (ar, ex, r, h) in summary {
        println!(
            "| {ar} | {ex:.4} | {r} | {:+.2} % | {h:.4} | {:+.1} % |",
            100.0 * (ex / r - 1.0),
            100.0 * (h / ex - 1.0)
        );
    }

    println!("\n## Compressibility: AR 4 rectangular wing, 8 × 16 boxes\n");
    println!("| M | CLα | CLα(M)/CLα(0) | 1/β (2-D Prandtl–Glauert) | Helmbold–Göthert ratio |");
    println!("|---|---|---|---|---|");
    let m = rect(2.0, 8, 16);
    let c0 = steady_lift_slope(&m, 0.0);
    let helm = |a: f64, beta: f64| 2.0 * PI * a / (2.0 + (a * a * beta * beta + 4.0).sqrt());
    for mach in [0.0, 0.5, 0.75] {
        let beta = (1.0f64 - mach * mach).sqrt();
        let c = steady_lift_slope(&m, mach);
        println!(
            "| {mach} | {c:.4} | {:.4} | {:.4} | {:.4} |",
            c / c0,
            1.0 / beta,
            helm(4.0, beta) / helm(4.0, 1.0)
        );
    }

    println!(
        "\n## Hinge moment convergence: reference fin (root chord 0.2 m, tip 0.1 m, span 0.15 m, LE sweep 30°), M = 0.75, hinge x = 0.08 m, b_ref = 0.05 m, root reflection\n"
    );
    println!(
        "| chordwise × spanwise | boxes | max box width/chord | CLα | C_M,α (hinge) | Re C_M,pitch at k = 1 | Im C_M,pitch at k = 1 | time 14 k [s] |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let ks14: Vec<f64> = (0..14)
        .map(|i| {
            [
                0.0, 0.01, 0.03, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.5, 2.0,
            ][i]
        })
        .collect();
    for (nc, ns) in [
        (2, 4),
        (4, 6),
        (6, 9),
        (8, 12),
        (12, 18),
        (16, 24),
        (24, 36),
        (8, 4),
        (16, 8),
    ] {
        let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 30f64.to_radians(), 0.0, nc, ns);
        let model = AeroModel::new(vec![fin], true).unwrap();
        let ar_max = model
            .boxes()
            .iter()
            .map(|b| b.width / b.chord)
            .fold(0.0, f64::max);
        let t = Instant::now();
        let r = rigid_coefficients(&model, 0.75, 0.05, 0.08, &ks14).unwrap();
        let secs = t.elapsed().as_secs_f64();
        let k1 = r.points.iter().find(|p| p.k == 1.0).unwrap();
        println!(
            "| {nc} × {ns} | {} | {ar_max:.2} | {:.4} | {:.5} | {:.5} | {:.5} | {secs:.3} |",
            nc * ns,
            r.points[0].cl_pitch.re,
            r.points[0].cm_pitch.re,
            k1.cm_pitch.re,
            k1.cm_pitch.im
        );
    }

    println!(
        "\n## Theodorsen: mid-span section of high-aspect-ratio rectangular wings (pitch about the quarter chord, plunge h = b)\n"
    );
    println!(
        "| AR | boxes (half) | k | cl_plunge DLM | Theodorsen | cl_pitch DLM | Theodorsen | cm_pitch DLM | Theodorsen |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let (b, a) = (0.5, -0.5);
    let xh = b * (1.0 + a);
    for (ar, nc, ns) in [(20.0, 8, 20), (20.0, 16, 40), (40.0, 16, 80)] {
        let model = rect(ar / 2.0, nc, ns);
        let shapes = BoxShapes::rigid_plunge_pitch(&model, b, xh);
        for k in [0.1, 0.3, 0.6, 1.0] {
            // The wings of `rect` have unit chord.
            let v = support::mid_span_coefficients(&model, &shapes, 1.0, b, xh, k);
            let t = support::theodorsen_section(k, a);
            let f = |z: c64| format!("{:.4}{:+.4}i", z.re, z.im);
            println!(
                "| {ar} | {nc} × {ns} | {k} | {} | {} | {} | {} | {} | {} |",
                f(v[0]),
                f(t[0]),
                f(v[2]),
                f(t[2]),
                f(v[3]),
                f(t[3])
            );
        }
    }

    println!("\n## k → 0 continuity (reference fin 8 × 12, M = 0.75)\n");
    let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 30f64.to_radians(), 0.0, 8, 12);
    let model = AeroModel::new(vec![fin], true).unwrap();
    let r = rigid_coefficients(&model, 0.75, 0.05, 0.08, &[0.0, 1e-6, 1e-4, 1e-3, 1e-2]).unwrap();
    println!("| k | CLα | rel. diff. to VLM | C_M,α | rel. diff. to VLM |");
    println!("|---|---|---|---|---|");
    let p0 = r.points[0];
    for p in &r.points {
        println!(
            "| {} | {:.8}{:+.2e}i | {:.2e} | {:.8}{:+.2e}i | {:.2e} |",
            p.k,
            p.cl_pitch.re,
            p.cl_pitch.im,
            (p.cl_pitch.re - p0.cl_pitch.re).abs() / p0.cl_pitch.re.abs(),
            p.cm_pitch.re,
            p.cm_pitch.im,
            (p.cm_pitch.re - p0.cm_pitch.re).abs() / p0.cm_pitch.re.abs()
        );
    }
}

//! Section profiles through the finite elements, against independent truths:
//!
//! - a linearly tapered cantilever strip (constant narrow chord, thickness linear in span)
//!   against the tapered Euler–Bernoulli beam, EI ∝ t³, m ∝ t, whose first frequency is
//!   computed here by Rayleigh–Ritz with 8 polynomial terms on the beam ODE (itself checked
//!   against the uniform beam, (1.875104)², and Kirchhoff's sharp wedge, 5.315:
//!   Timoshenko, Young & Weaver, *Vibration Problems in Engineering*, 4th ed., §5.13);
//! - a double-wedge fin against per-element-thickness meshes of the same shape (a mesh
//!   convergence table; the larger table of docs/validation.md is written by
//!   `examples/profile_convergence.rs`).

#![allow(clippy::unwrap_used)]

use asefin_core::Mat;
use asefin_core::linalg::symmetric_generalized_eigen;
use asefin_modal::{
    FinStructure, Material, MeshSpec, Planform, ProfileKind, ProfiledFin, SectionProfile, Thickness,
};

use crate::common::{
    centroid_thickness, double_wedge_profile, reference_like_fin, reference_planform,
};

/// λ₁ = ω₁ L² √(m₀/EI₀) of the cantilever with EI = EI₀(1 − αη)³, m = m₀(1 − αη), η = y/L,
/// by Rayleigh–Ritz with w = Σ a_k η^k, k = 2..=9 (clamped at η = 0, free at η = 1); the
/// integrals of the polynomials are exact.
fn tapered_beam_lambda(alpha: f64) -> f64 {
    let ei = [1.0, -3.0 * alpha, 3.0 * alpha * alpha, -alpha.powi(3)];
    let m = [1.0, -alpha];
    let powers: Vec<i32> = (2..=9).collect();
    let n = powers.len();
    let mut k = Mat::<f64>::zeros(n, n);
    let mut mm = Mat::<f64>::zeros(n, n);
    for (a, &i) in powers.iter().enumerate() {
        for (b, &j) in powers.iter().enumerate() {
            let c = f64::from(i * (i - 1) * j * (j - 1));
            k[(a, b)] = ei
                .iter()
                .enumerate()
                .map(|(r, e)| c * e / f64::from(i + j - 4 + r as i32 + 1))
                .sum();
            mm[(a, b)] = m
                .iter()
                .enumerate()
                .map(|(r, e)| e / f64::from(i + j + r as i32 + 1))
                .sum();
        }
    }
    let eig = symmetric_generalized_eigen(k.as_ref(), mm.as_ref()).unwrap();
    eig.eigenvalues[0].sqrt()
}

/// The independent beam method reproduces the published uniform beam and sharp wedge.
#[test]
fn rayleigh_ritz_beam_reproduces_the_uniform_beam_and_kirchhoffs_wedge() {
    let uniform = tapered_beam_lambda(0.0);
    assert!(
        (uniform / 1.875_104_07f64.powi(2) - 1.0).abs() < 1e-6,
        "{uniform}"
    );
    let wedge = tapered_beam_lambda(1.0);
    assert!((wedge / 5.315 - 1.0).abs() < 1e-3, "{wedge}");
}

const E: f64 = 70e9;
const RHO: f64 = 2700.0;

fn material() -> Material {
    // ν = 0: a narrow strip bends as a beam (no anticlastic stiffening to argue about).
    Material {
        youngs_modulus: E,
        poisson: 0.0,
        density: RHO,
        rigid: false,
    }
}

/// First frequency \[Hz\] of the clamped strip of chord `c`, span `l` with `thickness` on an
/// nc × ns mesh.
fn strip_frequency(c: f64, l: f64, thickness: Thickness, nc: usize, ns: usize) -> f64 {
    let planform = Planform {
        root_chord: c,
        tip_chord: c,
        span: l,
        le_sweep: 0.0,
    };
    let fin = FinStructure::new(
        planform,
        material(),
        thickness,
        MeshSpec {
            chordwise: nc,
            spanwise: ns,
        },
        None,
        &[],
        0.5 * c,
    )
    .unwrap();
    let (omega2, _) = fin.elastic_modes(1).unwrap();
    omega2[0].sqrt() / (2.0 * std::f64::consts::PI)
}

/// A strip 20 mm × 400 mm, t/c from 0.10 at the root to 0.05 at the tip (t = 2 → 1 mm,
/// α = 0.5): on a coarse 2 × 10 mesh with element-integrated sections the first bending
/// frequency is within 0.5 % of the tapered beam (measured 0.25 %), both for a `flat` profile (thickness
/// uniform along the chord, linear in span) and for a double wedge (EI = E c t_max³/48,
/// m = ρ c t_max/2: still ∝ t_max³ and t_max). The double wedge with the centroid thickness
/// of each element instead misses by about 30 % (⟨t³⟩ = t_max³/8 instead of t_max³/4 on each
/// half chord): the check can fail.
#[test]
fn tapered_strip_first_bending_matches_the_tapered_beam() {
    let (c, l, tr, tt) = (0.02, 0.4, 0.10, 0.05);
    let alpha = 1.0 - tt / tr;
    let lambda = tapered_beam_lambda(alpha);
    let t0 = c * tr;
    let planform = Planform {
        root_chord: c,
        tip_chord: c,
        span: l,
        le_sweep: 0.0,
    };
    let beam_hz =
        |ei0: f64, m0: f64| lambda * (ei0 / (m0 * l.powi(4))).sqrt() / (2.0 * std::f64::consts::PI);
    let (nc, ns) = (2, 10);
    for (kind, ei0, m0) in [
        (ProfileKind::Flat, E * c * t0.powi(3) / 12.0, RHO * c * t0),
        (
            ProfileKind::DoubleWedge,
            E * c * t0.powi(3) / 48.0,
            RHO * c * t0 / 2.0,
        ),
    ] {
        let profile = ProfiledFin::new(planform, SectionProfile::new(kind, tr, tt)).unwrap();
        let fe = strip_frequency(c, l, Thickness::Profile(profile), nc, ns);
        let beam = beam_hz(ei0, m0);
        let err = fe / beam - 1.0;
        eprintln!(
            "{kind:?}: lambda {lambda:.5}, FE {fe:.4} Hz, beam {beam:.4} Hz, error {:+.3} %",
            100.0 * err
        );
        // Measured −0.250 % (flat) and −0.249 % (double wedge), the mesh's discretization
        // error: twice that.
        assert!(
            err.abs() < 0.005,
            "{kind:?}: FE {fe:.3} Hz, beam {beam:.3} Hz, error {:.3} %",
            100.0 * err
        );
        if kind == ProfileKind::DoubleWedge {
            // The same shape with each element's centroid thickness.
            let mesh = asefin_modal::Mesh::trapezoid(
                &planform,
                MeshSpec {
                    chordwise: nc,
                    spanwise: ns,
                },
            )
            .unwrap();
            let centroid = centroid_thickness(&mesh, |x, y| profile.thickness(x, y));
            let fe = strip_frequency(c, l, Thickness::PerElement(centroid), nc, ns);
            let err = fe / beam - 1.0;
            eprintln!("centroid: FE {fe:.4} Hz, error {:+.2} %", 100.0 * err);
            assert!(err < -0.2, "centroid thickness: error {:.1} %", 100.0 * err);
        }
    }
}

/// f1..f3 \[Hz\] of the double-wedge reference fin (t/c 0.04 → 0.03, root clamped) on an
/// nc × ns mesh: with integrated sections, and with each element's centroid thickness.
fn double_wedge_frequencies(nc: usize, ns: usize) -> (Vec<f64>, Vec<f64>) {
    let planform = reference_planform();
    let profile = double_wedge_profile();
    let spec = MeshSpec {
        chordwise: nc,
        spanwise: ns,
    };
    let mesh = asefin_modal::Mesh::trapezoid(&planform, spec).unwrap();
    let centroid = centroid_thickness(&mesh, |x, y| profile.thickness(x, y));
    let run = |thickness| {
        let fin = reference_like_fin(thickness, spec, None, &[]);
        let (omega2, _) = fin.elastic_modes(3).unwrap();
        omega2
            .iter()
            .map(|w| w.sqrt() / (2.0 * std::f64::consts::PI))
            .collect::<Vec<_>>()
    };
    (
        run(Thickness::Profile(profile)),
        run(Thickness::PerElement(centroid)),
    )
}

/// Mesh convergence of the double-wedge fin (docs/validation.md has the 24 × 28 row):
/// the per-element (centroid-thickness) mesh converges to the integrated-section values —
/// their gap shrinks by more than 3× per halving of the element size (O(h²) is 4×) — and the
/// coarse 6 × 7 integrated mesh is within 5 % of the refined 12 × 14 per-element mesh for
/// modes 1–3 (measured 0.1 %, 1.3 %, 3.5 %), closer than the coarse per-element mesh is
/// (3.0 %, 6.6 %, 4.1 %). The 5 % is the plate element's own discretization error on 6 × 7,
/// not the thickness's: a flat 6 mm plate of this planform differs between 6 × 7 and
/// 24 × 28 by 0.1 %, 1.9 % and 4.6 % in modes 1–3.
#[test]
fn double_wedge_coarse_integrated_mesh_converges_to_the_refined_per_element_mesh() {
    let (int6, cen6) = double_wedge_frequencies(6, 7);
    let (int12, cen12) = double_wedge_frequencies(12, 14);
    for i in 0..3 {
        let (gap6, gap12) = (int6[i] - cen6[i], int12[i] - cen12[i]);
        eprintln!(
            "mode {}: integrated {:.2} / {:.2}, centroid {:.2} / {:.2} Hz (6x7 / 12x14)",
            i + 1,
            int6[i],
            int12[i],
            cen6[i],
            cen12[i]
        );
        assert!(
            gap6 > 0.0 && gap12 > 0.0 && gap6 / gap12 > 3.0,
            "mode {}: gaps {gap6} {gap12}",
            i + 1
        );
        let err = (int6[i] / cen12[i] - 1.0).abs();
        assert!(err < 0.05, "mode {}: {:.2} %", i + 1, 100.0 * err);
        assert!(err < (cen6[i] / cen12[i] - 1.0).abs(), "mode {}", i + 1);
    }
}

/// Centre of gravity: a uniform plate's is the trapezoid's centroid (closed form); a point
/// mass moves it by the lever rule; a double wedge's is at x_le + c/2 weighted by c²τ along
/// the span (Simpson's rule on 2000 intervals, independent of the element integrals).
#[test]
fn centre_of_gravity_against_closed_forms() {
    let (cr, ct, b, sweep) = (0.2, 0.1, 0.15, 30f64.to_radians());
    let planform = Planform {
        root_chord: cr,
        tip_chord: ct,
        span: b,
        le_sweep: sweep,
    };
    let build = |thickness, pm: &[asefin_modal::PointMass]| {
        reference_like_fin(thickness, MeshSpec::default(), None, pm)
    };
    let flat = build(Thickness::Uniform(0.006), &[]);
    let s = 0.5 * (cr + ct) * b;
    let yc = b * (cr + 2.0 * ct) / (3.0 * (cr + ct));
    let xc = (sweep.tan() * b * b * (cr / 2.0 + (ct - cr) / 3.0)
        + 0.5 * b * (cr * cr + cr * ct + ct * ct) / 3.0)
        / s;
    let cg = flat.centre_of_gravity();
    assert!(
        (cg[0] - xc).abs() < 1e-14 && (cg[1] - yc).abs() < 1e-14,
        "{cg:?} vs {xc} {yc}"
    );
    // A 0.1 kg mass at the tip trailing edge (grid 56).
    let pm = asefin_modal::PointMass {
        grid: 56,
        mass: 0.1,
        ixx: 0.0,
        iyy: 0.0,
    };
    let with_mass = build(Thickness::Uniform(0.006), &[pm]);
    let (m0, p) = (flat.total_mass(), [b * sweep.tan() + ct, b]);
    let cg = with_mass.centre_of_gravity();
    for k in 0..2 {
        let lever = (m0 * flat.centre_of_gravity()[k] + 0.1 * p[k]) / (m0 + 0.1);
        assert!((cg[k] - lever).abs() < 1e-14, "{k}: {} vs {lever}", cg[k]);
    }
    // Double wedge: chordwise symmetric, so x̄(y) = x_le + c/2 with weight c(y)²τ(y).
    let profile = double_wedge_profile();
    let wedge = build(Thickness::Profile(profile), &[]);
    let n = 2000;
    let (mut w, mut wx, mut wy, mut vol) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..=n {
        let y = b * i as f64 / n as f64;
        let simpson = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let c = planform.chord(y);
        let weight = simpson * c * c * profile.thickness_ratio(y);
        w += weight;
        wx += weight * (planform.leading_edge_x(y) + 0.5 * c);
        wy += weight * y;
        vol += weight * 0.5 * b / (3.0 * n as f64);
    }
    let cg = wedge.centre_of_gravity();
    assert!(
        (cg[0] - wx / w).abs() < 1e-12 && (cg[1] - wy / w).abs() < 1e-12,
        "{cg:?}"
    );
    let mass = Material::aluminium().density * vol;
    assert!((wedge.total_mass() / mass - 1.0).abs() < 1e-12);
    assert!(wedge.element_thickness().iter().all(|&t| t > 0.0));
}

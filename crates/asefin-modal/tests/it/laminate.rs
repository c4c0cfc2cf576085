//! Orthotropic plates and laminates (classical lamination theory, `asefin_modal::laminate`):
//! - simply supported specially orthotropic rectangle against the exact Navier solution
//!   ω_mn = π² √((D11 (m/a)⁴ + 2(D12 + 2D66)(m/a)²(n/b)² + D22 (n/b)⁴)/(ρh))
//!   (Whitney, *Structural Analysis of Laminated Anisotropic Plates*, 1987, §7.2; Jones,
//!   *Mechanics of Composite Materials*, §5.4), for E1/E2 = 1, 10 and 40;
//! - invariances (proptests): the rotated reduced stiffness conserves the strain energy of any
//!   strain seen in both axes; a 90° rotation of every ply equals swapping the material's 1 and
//!   2 axes; a [0/90]s laminate of an isotropic lamina is the isotropic plate; one ply is the
//!   homogeneous lamina plate;
//! - the refusals: an unsymmetric layup (membrane–bending coupling), an unknown lamina, bad
//!   values naming their keys.

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_core::linalg::{SubspaceOptions, subspace_iteration};
use asefin_modal::laminate::{Lamina, Laminate, Ply};
use asefin_modal::plate::PlateSection;
use asefin_modal::{Material, ModalError};
use proptest::prelude::*;
use std::collections::BTreeMap;
use std::f64::consts::PI;

fn lamina(e1: f64, e2: f64, g12: f64, nu12: f64) -> Lamina {
    Lamina {
        e1,
        e2,
        g12,
        nu12,
        g13: None,
        g23: None,
        density: 1600.0,
    }
}

fn laminate(l: Lamina, plies: &[(f64, f64)]) -> Result<Laminate, ModalError> {
    let laminae: BTreeMap<String, Lamina> = [("l".to_string(), l)].into();
    let plies = plies
        .iter()
        .map(|&(thickness, angle_deg)| Ply {
            lamina: "l".into(),
            thickness,
            angle_deg,
        })
        .collect();
    Laminate::new(laminae, plies)
}

/// The `count` lowest frequencies ω \[rad/s\] of the simply supported (hard: w = 0 and the
/// tangential rotation = 0 on every edge) a × b rectangle of a specially orthotropic
/// `section`, from its quarter [0, a/2] × [0, b/2] on n × n MITC4 (the resolution of a 2n × 2n
/// mesh of the whole plate): the modes are symmetric or antisymmetric about both centre lines,
/// so the four symmetry classes of the quarter give them all.
fn simply_supported(a: f64, b: f64, n: usize, section: &PlateSection, count: usize) -> Vec<f64> {
    let mut omega = Vec::new();
    for (sym_x, sym_y) in [(true, true), (false, true), (true, false), (false, false)] {
        let (k, m) = common::rectangle_plate(0.5 * a, 0.5 * b, (n, n), section, |i, j, d| {
            // Simply supported edges x = 0 and y = 0.
            let ss = (i == 0 && d != 2) || (j == 0 && d != 1);
            // Centre line x = a/2: symmetric ∂w/∂x = 0 (θy = 0); antisymmetric w = θx = 0.
            let cx = i == n && if sym_x { d == 2 } else { d != 2 };
            // Centre line y = b/2: symmetric ∂w/∂y = 0 (θx = 0); antisymmetric w = θy = 0.
            let cy = j == n && if sym_y { d == 1 } else { d != 1 };
            ss || cx || cy
        });
        let mut options = SubspaceOptions::new(count.min(3), k.nrows());
        options.tolerance = 1e-10;
        let modes = subspace_iteration(k.as_ref(), m.as_ref(), &options).unwrap();
        omega.extend(modes.eigenvalues.iter().map(|l| l.sqrt()));
    }
    omega.sort_by(f64::total_cmp);
    omega.truncate(count);
    omega
}

/// The `count` lowest Navier frequencies ω_mn \[rad/s\] of a specially orthotropic plate.
fn navier(a: f64, b: f64, s: &PlateSection, count: usize) -> Vec<f64> {
    let d = s.bending;
    let mut w: Vec<f64> = (1..=8)
        .flat_map(|m| (1..=8).map(move |n| (m as f64 / a, n as f64 / b)))
        .map(|(p, q)| {
            let stiff = d[(0, 0)] * p.powi(4)
                + 2.0 * (d[(0, 1)] + 2.0 * d[(2, 2)]) * p * p * q * q
                + d[(1, 1)] * q.powi(4);
            PI * PI * (stiff / s.mass_per_area).sqrt()
        })
        .collect();
    w.sort_by(f64::total_cmp);
    w.truncate(count);
    w
}

/// Relative errors FE/Navier − 1 of modes 1–5 of the plate of E1/E2 = `ratio` and `plies`,
/// with n × n elements on the quarter.
fn navier_errors(ratio: f64, plies: &[(f64, f64)], n: usize) -> Vec<f64> {
    let e2 = 10e9;
    let lam = laminate(lamina(ratio * e2, e2, 0.5 * e2, 0.25), plies).unwrap();
    let s = lam.section();
    assert_eq!(s.bending[(0, 2)], 0.0, "specially orthotropic: D16 = 0");
    assert_eq!(s.bending[(1, 2)], 0.0, "specially orthotropic: D26 = 0");
    // a/b = (D11/D22)^(1/4): the half-waves are as long in x as in y.
    let b = 0.5;
    let a = b * (s.bending[(0, 0)] / s.bending[(1, 1)]).powf(0.25);
    let fe = simply_supported(a, b, n, &s, 5);
    let exact = navier(a, b, &s, 5);
    fe.iter().zip(&exact).map(|(f, e)| f / e - 1.0).collect()
}

/// Modes 1–5 within 1 % of Navier (18 × 18 on the quarter, 36 × 36 on the plate), all
/// converging to Navier from above at the element's O(h²) rate (the error falls by 3.5–4.5
/// when the mesh is halved, 9 → 18 per quarter).
fn check_navier(ratio: f64, plies: &[(f64, f64)]) {
    let coarse = navier_errors(ratio, plies, 9);
    let fine = navier_errors(ratio, plies, 18);
    eprintln!(
        "E1/E2 = {ratio}, {} plies: FE/Navier - 1 = {fine:.4?} (coarse {coarse:.4?})",
        plies.len()
    );
    for (i, (c, f)) in coarse.iter().zip(&fine).enumerate() {
        assert!(
            *f < 0.01,
            "E1/E2 = {ratio}, mode {}: error {:.3} %",
            i + 1,
            100.0 * f
        );
        assert!(
            *f > 0.0 && (3.5..4.5).contains(&(c / f)),
            "E1/E2 = {ratio}, mode {}: {c} -> {f}",
            i + 1
        );
    }
}

/// Simply supported single orthotropic layer (h/b = 0.002, thin: transverse shear below
/// 10⁻⁴ of ω) against Navier, E1/E2 = 1.
#[test]
fn simply_supported_orthotropic_plate_e1_e2_1_matches_navier() {
    check_navier(1.0, &[(1e-3, 0.0)]);
}

/// As above, E1/E2 = 10.
#[test]
fn simply_supported_orthotropic_plate_e1_e2_10_matches_navier() {
    check_navier(10.0, &[(1e-3, 0.0)]);
}

/// As above, E1/E2 = 40.
#[test]
fn simply_supported_orthotropic_plate_e1_e2_40_matches_navier() {
    check_navier(40.0, &[(1e-3, 0.0)]);
}

/// A [0/90/90/0] cross-ply (specially orthotropic through CLT: D11 ≠ D22, D16 = D26 = 0
/// exactly) of E1/E2 = 40 against Navier.
#[test]
fn simply_supported_cross_ply_matches_navier() {
    check_navier(
        40.0,
        &[
            (0.25e-3, 0.0),
            (0.25e-3, 90.0),
            (0.25e-3, 90.0),
            (0.25e-3, 0.0),
        ],
    );
}

/// The check can fail: the same plate with D22 taken for D11 (a 90° ply instead of 0°, on the
/// plate proportioned for 0°) is far from Navier's 0° frequencies.
#[test]
fn navier_comparison_detects_a_wrong_ply_angle() {
    let e2 = 10e9;
    let right = laminate(lamina(10.0 * e2, e2, 0.5 * e2, 0.25), &[(1e-3, 0.0)]).unwrap();
    let wrong = laminate(lamina(10.0 * e2, e2, 0.5 * e2, 0.25), &[(1e-3, 90.0)]).unwrap();
    let (b, s) = (0.5, right.section());
    let a = b * (s.bending[(0, 0)] / s.bending[(1, 1)]).powf(0.25);
    let fe = simply_supported(a, b, 6, &wrong.section(), 1);
    let exact = navier(a, b, &s, 1);
    assert!((fe[0] / exact[0] - 1.0).abs() > 0.2, "{fe:?} {exact:?}");
}

fn rel(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / scale
}

fn max_rel3(a: &nalgebra::Matrix3<f64>, b: &nalgebra::Matrix3<f64>) -> f64 {
    let scale = a.abs().max().max(b.abs().max());
    (a - b).abs().max() / scale
}

fn max_rel2(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let scale = a
        .iter()
        .chain(b)
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    (0..4)
        .map(|k| (a[k / 2][k % 2] - b[k / 2][k % 2]).abs())
        .fold(0.0, f64::max)
        / scale
}

fn random_lamina() -> impl Strategy<Value = Lamina> {
    (
        1e9f64..300e9,
        1e9f64..300e9,
        0.5e9f64..20e9,
        -0.4f64..0.45,
        0.5e9f64..20e9,
        0.5e9f64..20e9,
        500.0f64..3000.0,
    )
        .prop_map(|(e1, e2, g12, nu, g13, g23, density)| Lamina {
            e1,
            e2,
            g12,
            // |ν12| < √(E1/E2) always holds for |ν| < 0.45 and E2/E1 ≤ 1; scale it otherwise.
            nu12: nu * (e1 / e2).sqrt().min(1.0),
            g13: Some(g13),
            g23: Some(g23),
            density,
        })
}

/// A symmetric layup: `half` plies (thickness, angle) bottom to mid-plane, mirrored.
fn mirrored(half: &[(f64, f64)]) -> Vec<(f64, f64)> {
    half.iter().chain(half.iter().rev()).copied().collect()
}

/// Whether the plate sections agree: D and H to 1e-12, m to 1e-13 and I to 1e-12, relative.
fn same_section(s: &PlateSection, reference: &PlateSection) -> bool {
    max_rel3(&s.bending, &reference.bending) < 1e-12
        && max_rel2(&s.shear, &reference.shear) < 1e-12
        && rel(
            s.mass_per_area,
            reference.mass_per_area,
            reference.mass_per_area,
        ) < 1e-13
        && rel(
            s.rotary_inertia,
            reference.rotary_inertia,
            reference.rotary_inertia,
        ) < 1e-12
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Q̄ conserves the strain energy: for any strain (εx, εy, γxy) in fin axes, rotated into
    /// the lamina axes by the tensor rule (ε1 = c²εx + s²εy + cs γxy, ε2 = s²εx + c²εy − cs γxy,
    /// γ12 = 2cs(εy − εx) + (c² − s²) γxy), εᵀQ̄ε = ε₁₂ᵀ Q ε₁₂. The same for the transverse
    /// shear (γ13 = c γxz + s γyz, γ23 = −s γxz + c γyz).
    #[test]
    fn rotated_stiffness_conserves_strain_energy(
        l in random_lamina(),
        angle in -180.0f64..180.0,
        e in proptest::array::uniform3(-1.0f64..1.0),
        g in proptest::array::uniform2(-1.0f64..1.0),
    ) {
        let (s, c) = angle.to_radians().sin_cos();
        let e12 = nalgebra::Vector3::new(
            c * c * e[0] + s * s * e[1] + c * s * e[2],
            s * s * e[0] + c * c * e[1] - c * s * e[2],
            2.0 * c * s * (e[1] - e[0]) + (c * c - s * s) * e[2],
        );
        let ex = nalgebra::Vector3::from(e);
        let law = l.plate_material(angle);
        let fin = (ex.transpose() * law.plane_stress * ex)[(0, 0)];
        let own = (e12.transpose() * l.reduced_stiffness() * e12)[(0, 0)];
        let scale = l.reduced_stiffness().abs().max() * ex.norm_squared();
        prop_assert!(rel(fin, own, scale) < 1e-12, "{fin} vs {own}");
        let [g13, g23] = l.transverse_shear();
        let (a13, a23) = (c * g[0] + s * g[1], -s * g[0] + c * g[1]);
        let t = law.transverse_shear;
        let fin = t[0][0] * g[0] * g[0] + 2.0 * t[0][1] * g[0] * g[1] + t[1][1] * g[1] * g[1];
        let own = g13 * a13 * a13 + g23 * a23 * a23;
        prop_assert!(rel(fin, own, g13.max(g23) * (g[0] * g[0] + g[1] * g[1])) < 1e-12);
    }

    /// Rotating every ply by 90° equals swapping the lamina's axes (E1 ↔ E2, ν12 → ν21 =
    /// ν12 E2/E1, G13 ↔ G23): same A, D, H, mass and rotary inertia.
    #[test]
    fn ninety_degree_rotation_equals_swapping_the_axes(
        l in random_lamina(),
        half in proptest::collection::vec((0.05e-3f64..0.5e-3, -90.0f64..90.0), 1..4),
    ) {
        let swapped = Lamina {
            e1: l.e2,
            e2: l.e1,
            nu12: l.nu12 * l.e2 / l.e1,
            g13: l.g23,
            g23: l.g13,
            ..l
        };
        let plies = mirrored(&half);
        let turned: Vec<(f64, f64)> = plies.iter().map(|&(t, a)| (t, a + 90.0)).collect();
        let a = laminate(l, &turned).unwrap();
        let b = laminate(swapped, &plies).unwrap();
        let (sa, sb) = (a.stiffness(), b.stiffness());
        prop_assert!(max_rel3(&sa.d, &sb.d) < 1e-12, "D {} vs {}", sa.d, sb.d);
        prop_assert!(max_rel3(&sa.a, &sb.a) < 1e-12, "A {} vs {}", sa.a, sb.a);
        prop_assert!(max_rel2(&sa.h, &sb.h) < 1e-12, "H {:?} vs {:?}", sa.h, sb.h);
        prop_assert!(rel(sa.mass_per_area, sb.mass_per_area, sa.mass_per_area) < 1e-14);
        prop_assert!(rel(sa.rotary_inertia, sb.rotary_inertia, sa.rotary_inertia) < 1e-14);
    }

    /// A [0/90]s laminate of an isotropic lamina (E1 = E2 = E, G12 = G13 = G23 = E/(2(1+ν)))
    /// is the isotropic plate of the same thickness: D, H, mass and rotary inertia.
    #[test]
    fn cross_ply_of_an_isotropic_lamina_is_the_isotropic_plate(
        e in 1e9f64..300e9,
        nu in -0.5f64..0.49,
        density in 500.0f64..8000.0,
        t0 in 0.05e-3f64..1e-3,
        t90 in 0.05e-3f64..1e-3,
    ) {
        let g = e / (2.0 * (1.0 + nu));
        let l = Lamina { e1: e, e2: e, g12: g, nu12: nu, g13: Some(g), g23: Some(g), density };
        let lam = laminate(l, &[(t0, 0.0), (t90, 90.0), (t90, 90.0), (t0, 0.0)]).unwrap();
        let iso = Material { youngs_modulus: e, poisson: nu, density, rigid: false };
        let h = 2.0 * (t0 + t90);
        let reference = PlateSection::homogeneous(&iso.plate_material().unwrap(), h);
        let s = lam.section();
        prop_assert!(same_section(&s, &reference), "{s:?} vs {reference:?}");
    }

    /// One ply of thickness t is the homogeneous lamina plate D = Q̄ t³/12, H = k t Ḡ, m = ρt,
    /// I = ρt³/12, at any angle.
    #[test]
    fn one_ply_is_the_homogeneous_lamina_plate(
        l in random_lamina(),
        t in 0.1e-3f64..10e-3,
        angle in -180.0f64..180.0,
    ) {
        let s = laminate(l, &[(t, angle)]).unwrap().section();
        let reference = PlateSection::homogeneous(&l.plate_material(angle), t);
        prop_assert!(same_section(&s, &reference), "{s:?} vs {reference:?}");
    }

    /// Every unsymmetric two-ply [θ1/θ2] with θ1 ≠ θ2 (mod 180°) of an anisotropic lamina has
    /// membrane–bending coupling and is refused, naming both plies.
    #[test]
    fn unsymmetric_layups_are_refused(
        l in random_lamina(),
        a in -90.0f64..90.0,
        delta in 10.0f64..170.0,
    ) {
        prop_assume!((l.e1 / l.e2 - 1.0).abs() > 0.2);
        let err = laminate(l, &[(0.2e-3, a), (0.2e-3, a + delta)]).unwrap_err().to_string();
        prop_assert!(err.contains("plies[0] and plies[1]") && err.contains("symmetric"), "{err}");
    }
}

/// A symmetric angle-ply [45/−45]s has bend–twist coupling D16 = D26 ≠ 0 and B = 0; the
/// antisymmetric [45/−45] is refused (B16 ≠ 0), the [0/90] cross-ply too (B11 ≠ 0).
#[test]
fn coupling_of_standard_layups() {
    let l = lamina(135e9, 10e9, 5.2e9, 0.3);
    let t = 0.125e-3;
    let sym = laminate(l, &[(t, 45.0), (t, -45.0), (t, -45.0), (t, 45.0)]).unwrap();
    let d = sym.stiffness().d;
    assert!(d[(0, 2)] > 0.01 * d[(0, 0)] && (d[(0, 2)] - d[(1, 2)]).abs() < 1e-9 * d[(0, 0)]);
    assert!(sym.stiffness().coupling_ratio() < 1e-12);
    for plies in [[(t, 45.0), (t, -45.0)], [(t, 0.0), (t, 90.0)]] {
        let err = laminate(l, &plies).unwrap_err().to_string();
        assert!(
            err.contains("membrane-bending coupling") && err.contains("plies[0] and plies[1]"),
            "{err}"
        );
    }
}

/// Bad laminate inputs are errors naming the key.
#[test]
fn bad_laminate_inputs_name_the_key() {
    let l = lamina(135e9, 10e9, 5.2e9, 0.3);
    let err = laminate(l, &[(0.1e-3, 0.0), (-0.1e-3, 0.0)])
        .unwrap_err()
        .to_string();
    assert!(err.contains("plies[1].thickness"), "{err}");
    let err = laminate(l, &[(0.1e-3, f64::NAN)]).unwrap_err().to_string();
    assert!(err.contains("plies[0].angle_deg"), "{err}");
    let err = laminate(Lamina { e2: 0.0, ..l }, &[(0.1e-3, 0.0)])
        .unwrap_err()
        .to_string();
    assert!(err.contains("laminae.l.e2"), "{err}");
    let err = laminate(Lamina { nu12: 4.0, ..l }, &[(0.1e-3, 0.0)])
        .unwrap_err()
        .to_string();
    assert!(err.contains("laminae.l.nu12"), "{err}");
    let err = laminate(l, &[]).unwrap_err().to_string();
    assert!(err.contains("plies"), "{err}");
    let laminae: BTreeMap<String, Lamina> = [("t300".to_string(), l)].into();
    let plies = vec![
        Ply {
            lamina: "t300".into(),
            thickness: 1e-4,
            angle_deg: 0.0,
        },
        Ply {
            lamina: "t3000".into(),
            thickness: 1e-4,
            angle_deg: 0.0,
        },
    ];
    let err = Laminate::new(laminae, plies).unwrap_err().to_string();
    assert!(
        err.contains("plies[1].lamina") && err.contains("t3000") && err.contains("t300"),
        "{err}"
    );
}

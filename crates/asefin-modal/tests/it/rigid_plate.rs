//! The rigid plate (`material.rigid = true`) on the shaft springs, against the rigid-body
//! dynamics of the trapezoid (mass, static moments and inertias integrated independently of
//! the mesh, tests/common), and the very stiff elastic plate (E × 10¹⁰) that tends to it.

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_core::Mat;
use asefin_core::linalg::symmetric_generalized_eigen;
use asefin_modal::{
    FinStructure, Material, MeshSpec, ModalError, ModalModel, Planform, PointMass, RootAttachment,
    Shaft, Thickness,
};
use common::{aluminium, reference_planform, trapezoid_integral};
use std::f64::consts::PI;

const T: f64 = 0.006;
const X_H: f64 = 0.08;
const J_S: f64 = 2e-6;

fn shaft(bending: Option<f64>, plunge: Option<f64>) -> Shaft {
    Shaft {
        torsional_stiffness: 150.0,
        bending_stiffness: bending,
        translational_stiffness: plunge,
        inertia: J_S,
        attachment: RootAttachment::WholeRootChord,
    }
}

fn fin(material: Material, shaft: Option<Shaft>, point_masses: &[PointMass]) -> FinStructure {
    FinStructure::new(
        reference_planform(),
        material,
        Thickness::Uniform(T),
        MeshSpec::default(),
        shaft,
        point_masses,
        X_H,
    )
    .unwrap()
}

fn rigid() -> Material {
    Material {
        rigid: true,
        ..aluminium()
    }
}

/// The rigid-body mass matrix of the plate in (w_s, θx_s, θy_s), w = h + y φ − (x − x_h) θ:
/// ρt ∫∫ [1, y, −a]ᵀ[1, y, −a] dA plus the section's rotary inertia ρt³/12·A on φ and θ and
/// the shaft's J_s/3 on θ (the base-clamped consistent-mass torsion rod).
fn rigid_body_mass(p: &Planform) -> [[f64; 3]; 3] {
    let rho_t = aluminium().density * T;
    let rotary = aluminium().density * T.powi(3) / 12.0 * p.area();
    let moment = |f: &dyn Fn(f64, f64) -> f64| rho_t * trapezoid_integral(p, f);
    let m = moment(&|_, _| 1.0);
    let s_y = moment(&|_, y| y);
    let s_x = -moment(&|x, _| x - X_H);
    let i_yy = moment(&|_, y| y * y) + rotary;
    let i_xy = -moment(&|x, y| y * (x - X_H));
    let i_xx = moment(&|x, _| (x - X_H).powi(2)) + rotary + J_S / 3.0;
    [[m, s_y, s_x], [s_y, i_yy, i_xy], [s_x, i_xy, i_xx]]
}

fn hz(omega2: f64) -> f64 {
    omega2.sqrt() / (2.0 * PI)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a / b - 1.0).abs() < tol
}

/// Rigid plate on the torsion spring alone: one elastic mode, f = √(K_θ / I_h)/2π with I_h the
/// plate's inertia about the hinge (ρt∫∫(x − x_h)²dA + ρt³/12·A) plus J_s/3 (rigid-body
/// dynamics; the consistent mass integrates a rigid motion exactly, so to 1e-9). Young's
/// modulus does not enter.
#[test]
fn rigid_plate_on_a_torsion_spring_has_the_analytic_frequency() {
    let model = fin(rigid(), Some(shaft(None, None)), &[])
        .modal_model(1, 0.02)
        .unwrap();
    let i_h = rigid_body_mass(&reference_planform())[2][2];
    let f = hz(150.0 / i_h);
    let f1 = model.elastic_frequencies_hz()[0];
    assert!(close(f1, f, 1e-9), "f1 = {f1} Hz, analytic {f} Hz");
    // The hinge mode is as for an elastic plate: M_cc = I_h + 2 J_s/3 (the whole shaft).
    assert!(close(model.m_cc(), i_h + 2.0 * J_S / 3.0, 1e-9));
    // Mass-normalized: K_ss = ω², M_ss = 1; the mode is a rotation about the hinge.
    assert!(close(model.k_ss()[(0, 0)], 150.0 / i_h, 1e-9));
    assert!(close(model.m_ss()[(0, 0)], 1.0, 1e-12));
    assert!(close(
        model.root_rotation()[0].abs(),
        1.0 / i_h.sqrt(),
        1e-9
    ));
    let softer = Material {
        youngs_modulus: 1e3,
        ..rigid()
    };
    let f_soft = fin(softer, Some(shaft(None, None)), &[])
        .modal_model(1, 0.02)
        .unwrap()
        .elastic_frequencies_hz()[0];
    assert!(close(f_soft, f1, 1e-12), "{f_soft} vs {f1}");
    // The JSON round trip keeps it.
    assert_eq!(
        ModalModel::from_json_str(&model.to_json_string().unwrap()).unwrap(),
        model
    );
}

/// Torsion + plunge springs: the two-DOF typical section, det(K − ω²M) = 0 with
/// M = [[m, −S], [−S, I_θ]], K = diag(K_z, K_θ):
/// (m I_θ − S²) ω⁴ − (K_z I_θ + K_θ m) ω² + K_z K_θ = 0 (Bisplinghoff, Ashley & Halfman §6).
#[test]
fn rigid_plate_on_torsion_and_plunge_springs_is_the_typical_section() {
    let k_z = 2.0e5;
    let model = fin(rigid(), Some(shaft(None, Some(k_z))), &[])
        .modal_model(2, 0.0)
        .unwrap();
    let mm = rigid_body_mass(&reference_planform());
    let (m, s, i) = (mm[0][0], -mm[0][2], mm[2][2]);
    let (a, b, c) = (m * i - s * s, k_z * i + 150.0 * m, k_z * 150.0);
    let root = (b * b - 4.0 * a * c).sqrt();
    let expected = [hz((b - root) / (2.0 * a)), hz((b + root) / (2.0 * a))];
    let got = model.elastic_frequencies_hz();
    for (g, e) in got.iter().zip(expected) {
        assert!(close(*g, e, 1e-9), "{got:?} vs {expected:?}");
    }
    // Three modes asked of two DOFs: an error naming modes.count and the available number.
    let err = fin(rigid(), Some(shaft(None, Some(k_z))), &[])
        .modal_model(3, 0.0)
        .unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("modes.count") && text.contains("at most 2"),
        "{text}"
    );
}

/// Torsion, roll and plunge springs: three modes, the generalized eigenvalues of the analytic
/// 3 × 3 rigid-body mass against diag(K_z, K_φ, K_θ), plus a point mass m_p at a grid
/// (w = h + y φ − a θ there) and a pure rotary inertia on θ.
#[test]
fn rigid_plate_on_three_springs_with_point_masses_matches_rigid_body_dynamics() {
    let (k_z, k_phi) = (3.0e5, 4.0e3);
    let pm = [
        PointMass {
            grid: 40,
            mass: 0.02,
            ixx: 1e-6,
            iyy: 0.0,
        },
        PointMass {
            grid: 7,
            mass: 0.0,
            ixx: 0.0,
            iyy: 3e-6,
        },
    ];
    let structure = fin(rigid(), Some(shaft(Some(k_phi), Some(k_z))), &pm);
    let model = structure.modal_model(3, 0.0).unwrap();
    let mut mm = rigid_body_mass(&reference_planform());
    let [x, y, _] = structure.mesh().grids()[39];
    let v = [1.0, y, -(x - X_H)];
    for r in 0..3 {
        for c in 0..3 {
            mm[r][c] += 0.02 * v[r] * v[c];
        }
    }
    mm[1][1] += 1e-6;
    mm[2][2] += 3e-6;
    let m = Mat::from_fn(3, 3, |r, c| mm[r][c]);
    let k = Mat::from_fn(
        3,
        3,
        |r, c| {
            if r == c { [k_z, k_phi, 150.0][r] } else { 0.0 }
        },
    );
    let eig = symmetric_generalized_eigen(k.as_ref(), m.as_ref()).unwrap();
    let got = model.elastic_frequencies_hz();
    for (g, l) in got.iter().zip(&eig.eigenvalues) {
        assert!(close(*g, hz(*l), 1e-9), "{got:?} vs {:?}", eig.eigenvalues);
    }
    let total = aluminium().density * T * reference_planform().area() + 0.02;
    assert!(close(model.total_mass(), total, 1e-12));
}

/// A rigid plate needs a shaft (a clamped rigid fin has no elastic DOF) and a shaft inertia
/// (otherwise hinge and torsion modes coincide): both refused naming the key.
#[test]
fn rigid_plate_without_shaft_or_shaft_inertia_is_refused() {
    let err = fin(rigid(), None, &[]).modal_model(1, 0.0).unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("modes.count") && text.contains("material.rigid"),
        "{text}"
    );
    let massless = Shaft {
        inertia: 0.0,
        ..shaft(None, None)
    };
    let err = fin(rigid(), Some(massless), &[])
        .modal_model(1, 0.0)
        .unwrap_err();
    assert!(err.to_string().contains("shaft.inertia"), "{err}");
}

/// E × 10¹⁰ (the input of issue 14 that was refused or gave noise) and beyond: the
/// spring-dominated modes are the rigid plate's (to 1e-6: the plate's flexibility enters as
/// ω_rigid²/ω_plate² ≈ 1e-9), and the plate-dominated modes scale as √E (E × 10¹² gives 10×
/// their frequency, E × 10¹⁶ 10³×).
#[test]
fn very_stiff_plate_tends_to_the_rigid_plate() {
    let springs = Some(shaft(Some(4.0e3), Some(3.0e5)));
    let stiff = |factor: f64| Material {
        youngs_modulus: aluminium().youngs_modulus * factor,
        ..aluminium()
    };
    let rigid_f = fin(rigid(), springs, &[])
        .modal_model(3, 0.02)
        .unwrap()
        .elastic_frequencies_hz()
        .to_vec();
    let f10 = fin(stiff(1e10), springs, &[])
        .modal_model(5, 0.02)
        .unwrap()
        .elastic_frequencies_hz()
        .to_vec();
    let f12 = fin(stiff(1e12), springs, &[])
        .modal_model(5, 0.02)
        .unwrap()
        .elastic_frequencies_hz()
        .to_vec();
    let f16 = fin(stiff(1e16), springs, &[])
        .modal_model(5, 0.02)
        .unwrap()
        .elastic_frequencies_hz()
        .to_vec();
    for i in 0..3 {
        assert!(
            close(f10[i], rigid_f[i], 1e-6),
            "{f10:?} vs rigid {rigid_f:?}"
        );
        assert!(
            close(f12[i], rigid_f[i], 1e-6),
            "{f12:?} vs rigid {rigid_f:?}"
        );
        assert!(
            close(f16[i], rigid_f[i], 1e-6),
            "{f16:?} vs rigid {rigid_f:?}"
        );
    }
    for i in 3..5 {
        assert!(
            close(f12[i], 10.0 * f10[i], 1e-6),
            "{f12:?} vs 10 × {f10:?}"
        );
        assert!(
            close(f16[i], 1e3 * f10[i], 1e-6),
            "{f16:?} vs 1e3 × {f10:?}"
        );
    }
    // Clamped root (no springs): every frequency scales exactly as √E.
    let nominal = fin(aluminium(), None, &[]).modal_model(4, 0.0).unwrap();
    let clamped = fin(stiff(1e10), None, &[]).modal_model(4, 0.0).unwrap();
    for (a, b) in clamped
        .elastic_frequencies_hz()
        .iter()
        .zip(nominal.elastic_frequencies_hz())
    {
        assert!(close(*a, 1e5 * b, 1e-9), "{a} vs 1e5 × {b}");
    }
}

/// Past what double precision resolves (asked modes 10¹⁴ × stiffer in ω² than the first: all
/// 18 modes of a 1 µm plate, whose rotary-inertia modes are far beyond 10¹⁴ × its first
/// bending mode) the error names the stiffness, the count and the rigid option, not the mass; the
/// companion check: the first modes of the same plate work.
#[test]
fn unresolvable_stiffness_spread_is_a_stiffness_error() {
    let thin = || {
        FinStructure::new(
            reference_planform(),
            aluminium(),
            Thickness::Uniform(1e-6),
            MeshSpec {
                chordwise: 2,
                spanwise: 2,
            },
            None,
            &[],
            X_H,
        )
        .unwrap()
    };
    let err = thin().modal_model(18, 0.02).unwrap_err();
    assert!(
        matches!(err, ModalError::StiffnessConditioning { .. }),
        "{err:?}"
    );
    let text = err.to_string();
    assert!(
        text.contains("material.youngs_modulus")
            && text.contains("modes.count")
            && text.contains("rigid = true"),
        "{text}"
    );
    assert!(!text.contains("not positive definite"), "{text}");
    assert_eq!(thin().modal_model(3, 0.02).unwrap().elastic_count(), 3);
}

//! The rigid hinge mode and the modal partition (paper eqs 4–6, 12): M_cc against the
//! analytic mass moment of inertia, the shaft-torsion frequency √(K_θ/J), orthogonality and
//! K_cs = 0, M_cs = φ_cᵀ M φ_s.

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_core::Mat;
use asefin_core::linalg::asymmetry;
use asefin_modal::{FinStructure, Material, MeshSpec, PointMass, RootAttachment, Shaft, Thickness};
use common::{aluminium, reference_like_fin, reference_planform, trapezoid_second_moment};

fn shaft(k_theta: f64, inertia: f64) -> Shaft {
    Shaft {
        torsional_stiffness: k_theta,
        bending_stiffness: Some(2.0e4),
        translational_stiffness: Some(5.0e6),
        inertia,
        attachment: RootAttachment::AroundHinge { length: 0.07 },
    }
}

fn reference_fin(shaft: Option<Shaft>, point_masses: &[PointMass]) -> FinStructure {
    reference_like_fin(
        Thickness::Uniform(0.006),
        MeshSpec::default(),
        shaft,
        point_masses,
    )
}

/// Analytic J about the hinge: ρt∫∫(x−x_h)²dA + ρ(t³/12)·A (rotary inertia of the plate
/// section) + J_shaft + Σ m (x_g − x_h)² + I_yy; source: rigid-body dynamics, integral
/// evaluated independently of the mesh (tests/common).
fn analytic_hinge_inertia(j_shaft: f64, point_masses: &[PointMass], fin: &FinStructure) -> f64 {
    let p = reference_planform();
    let (rho, t, x_h) = (aluminium().density, 0.006, 0.08);
    let mut j =
        rho * t * trapezoid_second_moment(&p, x_h) + rho * t.powi(3) / 12.0 * p.area() + j_shaft;
    for pm in point_masses {
        let x = fin.mesh().grids()[pm.grid - 1][0];
        j += pm.mass * (x - x_h).powi(2) + pm.iyy;
    }
    j
}

/// M_cc equals the analytic inertia to round-off (1e-12; measured 4.4e-16 and 0), clamped root
/// and on a shaft with point masses: the consistent mass integrates (x − x_h)² exactly.
#[test]
fn hinge_mode_mass_is_the_analytic_moment_of_inertia() {
    let clamped = reference_fin(None, &[]);
    let model = clamped.modal_model(5, 0.02).unwrap();
    let j = analytic_hinge_inertia(0.0, &[], &clamped);
    assert!(
        (model.m_cc() / j - 1.0).abs() < 1e-12,
        "M_cc {} analytic {j}",
        model.m_cc()
    );

    let masses = [
        PointMass {
            grid: 56,
            mass: 0.05,
            ixx: 1e-6,
            iyy: 2e-6,
        },
        PointMass {
            grid: 1,
            mass: 0.02,
            ixx: 0.0,
            iyy: 0.0,
        },
    ];
    let on_shaft = reference_fin(Some(shaft(800.0, 3e-5)), &masses);
    let model = on_shaft.modal_model(5, 0.02).unwrap();
    let j = analytic_hinge_inertia(3e-5, &masses, &on_shaft);
    assert!(
        (model.m_cc() / j - 1.0).abs() < 1e-12,
        "M_cc {} analytic {j}",
        model.m_cc()
    );
    assert_eq!(model.hinge_inertia(), model.m_cc());
    let plate_mass = aluminium().density * 0.006 * reference_planform().area();
    assert!((model.total_mass() - plate_mass - 0.07).abs() < 1e-12);
}

/// Very stiff plate on a soft torsion shaft: the first elastic mode is the shaft torsion
/// ω = √(K_θ / J), J = J_fin + J_s/3 (uniform torsion rod with the base clamped, tip
/// inertia J_fin; one-element consistent-mass rod), within 1 %.
#[test]
fn stiff_plate_on_soft_shaft_gives_shaft_torsion_frequency() {
    let stiff = Material {
        youngs_modulus: 71.7e9 * 1e4,
        ..aluminium()
    };
    let (k_theta, j_s) = (50.0, 2e-5);
    let s = Shaft {
        torsional_stiffness: k_theta,
        bending_stiffness: None,
        translational_stiffness: None,
        inertia: j_s,
        attachment: RootAttachment::WholeRootChord,
    };
    let fin = FinStructure::new(
        reference_planform(),
        stiff,
        Thickness::Uniform(0.006),
        MeshSpec::default(),
        Some(s),
        &[],
        0.08,
    )
    .unwrap();
    let model = fin.modal_model(3, 0.0).unwrap();
    let j_fin = analytic_hinge_inertia(0.0, &[], &fin);
    let f = (k_theta / (j_fin + j_s / 3.0)).sqrt() / (2.0 * std::f64::consts::PI);
    let f1 = model.elastic_frequencies_hz()[0];
    // Measured −2.6e-7 (the stiff plate's own flexibility): twice that.
    assert!(
        (f1 / f - 1.0).abs() < 6e-7,
        "f1 = {f1} Hz, √(K/J)/2π = {f} Hz"
    );
    assert!(model.elastic_frequencies_hz()[1] > 20.0 * f1);
    // Mass-normalized rigid rotation: θ_root² (J_fin + J_s/3) = 1 (sign: largest w positive).
    let expected_root = 1.0 / (j_fin + j_s / 3.0).sqrt();
    // Measured −5.3e-7: twice that.
    assert!(
        (model.root_rotation()[0].abs() / expected_root - 1.0).abs() < 1.1e-6,
        "{:?}",
        model.root_rotation()
    );
}

/// M, K symmetric; φ_sᵀ M φ_s = I and φ_sᵀ K φ_s = diag(ω²) to 1e-9 (recomputed from the
/// assembled matrices); K_cs = 0 exactly and K φ_c ≈ 0; M_cs = φ_cᵀ M φ_s.
#[test]
fn modal_partition_orthogonality_and_coupling() {
    let fin = reference_fin(
        Some(shaft(800.0, 3e-5)),
        &[PointMass {
            grid: 30,
            mass: 0.01,
            ixx: 0.0,
            iyy: 0.0,
        }],
    );
    let (k, m) = (fin.stiffness_matrix(), fin.mass_matrix());
    assert!(asymmetry(k) < 1e-14 && asymmetry(m) < 1e-14);
    let ns = 5;
    let model = fin.modal_model(ns, 0.03).unwrap();
    let (omega2, phi) = fin.elastic_modes(ns).unwrap();
    let n = fin.dof_count();
    assert_eq!(phi.nrows(), n);
    let mphi = m * phi.as_ref();
    let kphi = k * phi.as_ref();
    for i in 0..ns {
        for j in 0..ns {
            let (mut mij, mut kij) = (0.0, 0.0);
            for r in 0..n {
                mij += phi[(r, i)] * mphi[(r, j)];
                kij += phi[(r, i)] * kphi[(r, j)];
            }
            let id = if i == j { 1.0 } else { 0.0 };
            assert!((mij - id).abs() < 1e-9, "M_ss[{i},{j}] = {mij}");
            let scale = (omega2[i] * omega2[j]).sqrt();
            assert!(
                (kij - id * omega2[i]).abs() < 1e-9 * scale,
                "K_ss[{i},{j}] = {kij}"
            );
            assert!((model.m_ss()[(i, j)] - id).abs() < 1e-9);
            assert!((model.k_ss()[(i, j)] - id * omega2[i]).abs() < 1e-9 * scale);
        }
        let f = omega2[i].sqrt() / (2.0 * std::f64::consts::PI);
        assert!((model.elastic_frequencies_hz()[i] / f - 1.0).abs() < 1e-12);
        assert!(
            (model.c_ss()[(i, i)] - 2.0 * 0.03 * omega2[i].sqrt()).abs() < 1e-9 * omega2[i].sqrt()
        );
    }
    // K_cc = K_cs = 0 exactly in the model, and the hinge mode strains nothing.
    let phi_c = fin.hinge_mode();
    for j in 0..=ns {
        assert_eq!(model.modal_stiffness()[(0, j)], 0.0);
        assert_eq!(model.modal_stiffness()[(j, 0)], 0.0);
        assert_eq!(model.modal_damping()[(0, j)], 0.0);
    }
    let phi_c_mat = Mat::from_fn(n, 1, |i, _| phi_c[i]);
    let k_phi_c = k * phi_c_mat.as_ref();
    let k_scale = asefin_core::linalg::max_abs(k);
    for r in 0..n {
        assert!(
            k_phi_c[(r, 0)].abs() < 1e-9 * k_scale,
            "K φ_c [{r}] = {}",
            k_phi_c[(r, 0)]
        );
    }
    // M_cs = φ_cᵀ M φ_s, by an explicit double loop over the assembled M.
    let m_cs = model.m_cs();
    assert_eq!((m_cs.nrows(), m_cs.ncols()), (1, ns));
    for j in 0..ns {
        let mut s = 0.0;
        for r in 0..n {
            for c in 0..n {
                s += phi_c[r] * m[(r, c)] * phi[(c, j)];
            }
        }
        assert!(
            (m_cs[(0, j)] - s).abs() < 1e-12 * (1.0 + s.abs()),
            "M_cs[{j}] {} vs {s}",
            m_cs[(0, j)]
        );
        assert_eq!(model.m_sc()[(j, 0)], m_cs[(0, j)]);
    }
    // The coupling is not trivially zero.
    assert!((0..ns).any(|j| m_cs[(0, j)].abs() > 1e-3 * model.m_cc().sqrt()));
}

/// Mode shapes at the grids: column 0 is w = −(x − x_h), ∂w/∂x = −1, ∂w/∂y = 0 (the
/// definition of the hinge mode); elastic columns equal the FE solution at the grids and
/// the root rotation equals the shaft-top rotation (zero with a clamped root).
#[test]
fn grid_shapes_and_root_rotation() {
    let fin = reference_fin(Some(shaft(800.0, 0.0)), &[]);
    let model = fin.modal_model(4, 0.02).unwrap();
    let w = model.shape_w();
    let (dx, dy) = (model.shape_dw_dx(), model.shape_dw_dy());
    let pos = model.grid_positions();
    assert_eq!((w.nrows(), w.ncols()), (56, 5));
    for g in 0..56 {
        assert!((w[(g, 0)] + (pos[g][0] - 0.08)).abs() < 1e-15);
        assert_eq!(dx[(g, 0)], -1.0);
        assert_eq!(dy[(g, 0)], 0.0);
    }
    let (_, phi) = fin.elastic_modes(4).unwrap();
    for c in 0..4 {
        let q: Vec<f64> = (0..phi.nrows()).map(|i| phi[(i, c)]).collect();
        let d = fin.grid_displacements(&q);
        for g in 0..56 {
            assert_eq!(w[(g, c + 1)], d[g][0]);
            assert_eq!(dx[(g, c + 1)], -d[g][2]);
            assert_eq!(dy[(g, c + 1)], d[g][1]);
        }
        assert_eq!(model.root_rotation()[c], fin.root_rotation(&q));
    }
    assert!(model.root_rotation().iter().any(|r| r.abs() > 1e-3));
    assert_eq!(model.grid_index(56).unwrap(), 55);
    // Paper Fig. 8/9: outer corners of elements 1 and 42 (generated mesh numbering).
    assert_eq!(model.element_outer_corner(1).unwrap(), 1);
    assert_eq!(model.element_outer_corner(42).unwrap(), 56);
    for e in 1..=42 {
        let corner = model.element_outer_corner(e).unwrap();
        assert!(model.file().elements[e - 1].grids.contains(&corner));
    }
    assert!(model.element_outer_corner(43).is_err());
    assert!(model.grid_index(57).is_err());
    assert_eq!(
        model.mode_names(),
        vec!["hinge", "elastic 1", "elastic 2", "elastic 3", "elastic 4"]
    );

    let clamped = reference_fin(None, &[]).modal_model(3, 0.02).unwrap();
    assert!(clamped.root_rotation().iter().all(|&r| r == 0.0));
}

/// Second method: subspace iteration (Bathe §11.6) and the full dense decomposition give
/// the same lowest modes (frequencies to 1e-9, shapes to 1e-6 of their peak) and both give
/// φ_sᵀMφ_s = I, φ_sᵀKφ_s = diag(ω²) to 1e-9.
#[test]
fn subspace_iteration_agrees_with_dense_eigen_solver() {
    use asefin_modal::EigenSolver;
    let fin = reference_like_fin(
        Thickness::Uniform(0.006),
        MeshSpec {
            chordwise: 10,
            spanwise: 10,
        },
        Some(shaft(800.0, 3e-5)),
        &[PointMass {
            grid: 60,
            mass: 0.02,
            ixx: 0.0,
            iyy: 0.0,
        }],
    );
    let ns = 6;
    let (l_dense, phi_dense) = fin.elastic_modes_with(ns, EigenSolver::Dense).unwrap();
    let (l_sub, phi_sub) = fin
        .elastic_modes_with(ns, EigenSolver::SubspaceIteration)
        .unwrap();
    let (k, m) = (fin.stiffness_matrix(), fin.mass_matrix());
    for i in 0..ns {
        assert!(
            (l_sub[i] / l_dense[i] - 1.0).abs() < 1e-9,
            "mode {i}: {} vs {}",
            l_sub[i],
            l_dense[i]
        );
        let peak = (0..phi_dense.nrows())
            .map(|r| phi_dense[(r, i)].abs())
            .fold(0.0, f64::max);
        for r in 0..phi_dense.nrows() {
            assert!((phi_sub[(r, i)] - phi_dense[(r, i)]).abs() < 1e-6 * peak);
        }
    }
    let mphi = m * phi_sub.as_ref();
    let kphi = k * phi_sub.as_ref();
    let gm = phi_sub.as_ref().transpose() * mphi.as_ref();
    let gk = phi_sub.as_ref().transpose() * kphi.as_ref();
    for i in 0..ns {
        for j in 0..ns {
            let id = if i == j { 1.0 } else { 0.0 };
            assert!((gm[(i, j)] - id).abs() < 1e-9);
            assert!((gk[(i, j)] - id * l_sub[i]).abs() < 1e-9 * (l_sub[i] * l_sub[j]).sqrt());
        }
    }
}

/// A pure rotary inertia (mass = 0): iyy is about the y axis through its grid, parallel to the
/// hinge axis, and the hinge mode rotates every grid by θy = 1, so it raises M_cc by exactly
/// iyy wherever the grid is (rigid-body dynamics: I about a parallel axis through a point of
/// zero mass adds no m·d² term); ixx (about x) leaves M_cc unchanged. An all-zero point mass
/// and negative or non-finite values are refused naming the field.
#[test]
fn pure_rotary_inertia_adds_exactly_iyy_to_the_hinge_inertia() {
    let bare = reference_fin(Some(shaft(200.0, 1e-5)), &[])
        .modal_model(3, 0.02)
        .unwrap();
    let iyy = 2.5e-5;
    for grid in [4, 30, 56] {
        let pm = [PointMass {
            grid,
            mass: 0.0,
            ixx: 0.0,
            iyy,
        }];
        let with = reference_fin(Some(shaft(200.0, 1e-5)), &pm)
            .modal_model(3, 0.02)
            .unwrap();
        let added = with.m_cc() - bare.m_cc();
        assert!((added / iyy - 1.0).abs() < 1e-9, "grid {grid}: +{added}");
        assert_eq!(with.total_mass(), bare.total_mass());
    }
    let pm = [PointMass {
        grid: 30,
        mass: 0.0,
        ixx: 4e-5,
        iyy: 0.0,
    }];
    let roll_only = reference_fin(Some(shaft(200.0, 1e-5)), &pm)
        .modal_model(3, 0.02)
        .unwrap();
    assert!((roll_only.m_cc() / bare.m_cc() - 1.0).abs() < 1e-12);
    for (pm, field) in [
        ([0.0, 0.0, 0.0], "point_masses[0].mass"),
        ([-1e-3, 0.0, 1e-5], "point_masses[0].mass"),
        ([0.0, -1e-6, 1e-5], "point_masses[0].ixx"),
        ([0.0, 0.0, f64::NAN], "point_masses[0].iyy"),
        ([0.1, f64::INFINITY, 0.0], "point_masses[0].ixx"),
    ] {
        let p = PointMass {
            grid: 30,
            mass: pm[0],
            ixx: pm[1],
            iyy: pm[2],
        };
        let err = p.validate(0).unwrap_err();
        assert!(err.to_string().contains(field), "{err}");
        let err = FinStructure::new(
            common::reference_planform(),
            aluminium(),
            Thickness::Uniform(0.006),
            MeshSpec::default(),
            None,
            &[p],
            0.08,
        )
        .unwrap_err();
        assert!(err.to_string().contains(field), "{err}");
    }
}

//! Algebraic properties (proptest): rigid-body motions of the unconstrained plate carry no
//! strain energy; results are invariant under a translation of the whole geometry.

#![allow(clippy::unwrap_used)]

use asefin_core::Mat;
use asefin_modal::{
    FinStructure, Material, Mesh, MeshSpec, Planform, RootAttachment, Shaft, Thickness,
    assemble_unconstrained,
};
use proptest::prelude::*;

fn material() -> Material {
    Material {
        youngs_modulus: 70e9,
        poisson: 0.3,
        density: 2700.0,
        rigid: false,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Free-free plate on a random trapezoid mesh: uᵀKu = 0 for w = a + bx + cy with
    /// θx = c, θy = −b (Kirchhoff/Mindlin rigid motions), relative to ‖K‖‖u‖².
    #[test]
    fn rigid_body_motions_of_free_plate_carry_zero_strain_energy(
        root in 0.1f64..0.4, taper in 0.2f64..1.0, span in 0.1f64..0.4, sweep in -0.6f64..0.9,
        nc in 1usize..5, ns in 1usize..5,
        a in -1.0f64..1.0, b in -1.0f64..1.0, c in -1.0f64..1.0,
    ) {
        let p = Planform { root_chord: root, tip_chord: root * taper, span, le_sweep: sweep };
        let mesh = Mesh::trapezoid(&p, MeshSpec { chordwise: nc, spanwise: ns }).unwrap();
        let (k, _) = assemble_unconstrained(&mesh, material(), &Thickness::Uniform(0.005)).unwrap();
        let n = 3 * mesh.grid_count();
        let u = Mat::from_fn(n, 1, |i, _| {
            let g = mesh.grids()[i / 3];
            match i % 3 { 0 => a + b * g[0] + c * g[1], 1 => c, _ => -b }
        });
        let ku = k.as_ref() * u.as_ref();
        let energy: f64 = (0..n).map(|i| u[(i, 0)] * ku[(i, 0)]).sum();
        let scale = asefin_core::linalg::max_abs(k.as_ref()) * (0..n).map(|i| u[(i, 0)].powi(2)).sum::<f64>();
        prop_assert!(energy.abs() <= 1e-12 * scale, "energy {} scale {}", energy, scale);
    }

    /// Translating mesh and hinge axis by any offset leaves frequencies, M_cc, |M_cs|, K_ss,
    /// root rotations and grid shapes unchanged (to round-off).
    #[test]
    fn results_are_invariant_under_translation(
        dx in -2.0f64..2.0, dy in -2.0f64..2.0, dz in -2.0f64..2.0,
    ) {
        let p = Planform { root_chord: 0.2, tip_chord: 0.1, span: 0.15, le_sweep: 0.5 };
        let mesh = Mesh::trapezoid(&p, MeshSpec { chordwise: 4, spanwise: 4 }).unwrap();
        let shaft = Shaft {
            torsional_stiffness: 900.0,
            bending_stiffness: Some(3000.0),
            translational_stiffness: Some(2e6),
            inertia: 1e-5,
            attachment: RootAttachment::AroundHinge { length: 0.06 },
        };
        let t = Thickness::Uniform(0.006);
        let build = |m: Mesh, xh: f64| {
            FinStructure::from_mesh(m, material(), &t, Some(shaft), &[], xh).unwrap().modal_model(4, 0.02).unwrap()
        };
        let a = build(mesh.clone(), 0.08);
        let b = build(mesh.translated([dx, dy, dz]), 0.08 + dx);
        for i in 0..4 {
            let (fa, fb) = (a.elastic_frequencies_hz()[i], b.elastic_frequencies_hz()[i]);
            prop_assert!((fa / fb - 1.0).abs() < 1e-8, "f{}: {} vs {}", i + 1, fa, fb);
            prop_assert!((a.m_cs()[(0, i)].abs() - b.m_cs()[(0, i)].abs()).abs() < 1e-8 * a.m_cc().sqrt());
            prop_assert!((a.root_rotation()[i].abs() - b.root_rotation()[i].abs()).abs() < 1e-6 * a.root_rotation()[i].abs().max(1.0));
        }
        prop_assert!((a.m_cc() / b.m_cc() - 1.0).abs() < 1e-10);
        let (wa, wb) = (a.shape_w(), b.shape_w());
        let peak = (0..wa.nrows()).map(|g| wa[(g, 1)].abs()).fold(0.0, f64::max);
        for g in 0..wa.nrows() {
            for j in 0..5 {
                prop_assert!((wa[(g, j)].abs() - wb[(g, j)].abs()).abs() < 1e-6 * peak);
            }
        }
    }
}

//! Triangles (Nastran's CTRIA3) as MITC4 elements with the last edge collapsed, `[a, b, c, c]`
//! in [`Mesh::general`]. Independent truth: the cantilever square plate's converged Ritz values,
//! λ = ω a² √(ρ t / D) of modes 1–3 (ν = 0.3: 3.471, 8.506, 21.28; the converged Rayleigh–Ritz
//! solution, `common::CANTILEVER_SQUARE_LAMBDA`), on meshes of quadrilaterals each cut into two triangles;
//! rigid motions of a single triangle, which must strain nothing; and the triangle's
//! condensed 9 × 9 stiffness, which must have exactly the three rigid motions as zero-energy
//! modes (no spurious mechanism from the collapsed edge).

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_modal::plate::{PlateSection, mitc4_stiffness};
use asefin_modal::{EigenSolver, MassMatrix, Mesh};
use common::{CANTILEVER_SQUARE_LAMBDA, cantilever, square_lambdas, square_material, square_mesh};

/// λ of modes 1–3 of the clamped square plate on n × n quadrilaterals, or each of them cut
/// along its diagonal into two triangles.
fn lambdas(n: usize, triangles: bool) -> Vec<f64> {
    let quads = square_mesh(n);
    let mesh = if triangles {
        let elements = quads
            .elements()
            .iter()
            .flat_map(|&[a, b, c, d]| [[a, b, c, c], [a, c, d, d]])
            .collect();
        Mesh::general(
            quads.grids().to_vec(),
            elements,
            quads.root_grids().to_vec(),
        )
        .unwrap()
    } else {
        quads
    };
    square_lambdas(
        &cantilever(mesh, MassMatrix::Consistent),
        3,
        EigenSolver::Dense,
    )
}

/// The triangulated plates converge to the converged Ritz frequencies as the quadrilateral meshes do.
#[test]
fn triangulated_cantilever_plate_converges_to_the_ritz_values() {
    let err = |n, tri| {
        lambdas(n, tri)
            .iter()
            .zip(CANTILEVER_SQUARE_LAMBDA)
            .map(|(l, r)| l / r - 1.0)
            .collect::<Vec<_>>()
    };
    let (t8, t16) = (err(8, true), err(16, true));
    let q16 = err(16, false);
    eprintln!("triangles 8: {t8:?}\ntriangles 16: {t16:?}\nquads 16: {q16:?}");
    for mode in 0..3 {
        assert!(t16[mode].abs() < 0.02, "mode {}: {t16:?}", mode + 1);
        assert!(
            t16[mode].abs() < t8[mode].abs(),
            "mode {}: {t8:?} {t16:?}",
            mode + 1
        );
    }
}

/// A free triangle moved rigidly (w = w₀ + b x + c y, θx = ∂w/∂y = c, θy = −∂w/∂x = −b) strains
/// nothing: K u = 0 once the collapsed corner's rows are added to the third corner.
#[test]
fn rigid_motions_of_a_triangle_strain_nothing() {
    let xy = [[0.0, 0.0], [0.3, 0.05], [0.1, 0.25], [0.1, 0.25]];
    let section = PlateSection::homogeneous(&square_material().plate_material().unwrap(), 0.004);
    let k = mitc4_stiffness(&xy, &section);
    let scale = (0..12).map(|i| k[(i, i)].abs()).fold(0.0, f64::max);
    for (w0, b, c) in [
        (1.0, 0.0, 0.0),
        (0.0, 1.0, 0.0),
        (0.0, 0.0, 1.0),
        (0.3, -2.0, 0.7),
    ] {
        let mut u = [0.0; 12];
        for (node, p) in xy.iter().enumerate() {
            u[3 * node] = w0 + b * p[0] + c * p[1];
            u[3 * node + 1] = c;
            u[3 * node + 2] = -b;
        }
        for row in 0..12 {
            let f: f64 = (0..12).map(|col| k[(row, col)] * u[col]).sum();
            assert!(f.abs() < 1e-9 * scale, "row {row}: {f}");
        }
    }
}

/// The triangle with its two coincident corners assembled into one grid (K₉ = Tᵀ K₁₂ T) has
/// exactly three zero eigenvalues, the rigid motions: the collapsed edge adds no mechanism.
#[test]
fn collapsed_triangle_has_only_the_rigid_zero_energy_modes() {
    for xy in [
        [[0.0, 0.0], [0.3, 0.05], [0.1, 0.25], [0.1, 0.25]],
        [[0.0, 0.0], [0.02, 0.0], [0.0, 0.02], [0.0, 0.02]],
        [[0.1, 0.1], [0.5, 0.12], [0.15, 0.13], [0.15, 0.13]],
    ] {
        let section =
            PlateSection::homogeneous(&square_material().plate_material().unwrap(), 0.004);
        let k = mitc4_stiffness(&xy, &section);
        let mut t = nalgebra::SMatrix::<f64, 12, 9>::zeros();
        for i in 0..9 {
            t[(i, i)] = 1.0;
        }
        for i in 0..3 {
            t[(9 + i, 6 + i)] = 1.0;
        }
        // Rotations and translations on one scale: DOFs (w, θx, θy) with θ·L, L the size.
        let size = (xy[1][0] - xy[0][0]).hypot(xy[1][1] - xy[0][1]);
        let mut s = nalgebra::SMatrix::<f64, 9, 9>::identity();
        for node in 0..3 {
            s[(3 * node + 1, 3 * node + 1)] = size;
            s[(3 * node + 2, 3 * node + 2)] = size;
        }
        let k9 = s.transpose() * t.transpose() * k * t * s;
        let eig = nalgebra::SymmetricEigen::new(k9);
        let mut values: Vec<f64> = eig.eigenvalues.iter().copied().collect();
        values.sort_by(f64::total_cmp);
        let largest = values[8];
        // Thin-plate bending sits orders below the shear (here (L/t)² ≈ 10⁴), so the test is the
        // gap: three eigenvalues at round-off, the fourth a million times above them.
        let zero = values.iter().filter(|v| v.abs() < 1e-12 * largest).count();
        assert_eq!(zero, 3, "{xy:?}: {values:?}");
        let round_off = values[..3].iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(
            values[3] > 1e6 * round_off.max(1e-300),
            "{xy:?}: {values:?}"
        );
    }
}

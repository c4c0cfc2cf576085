//! MITC4 Reissner–Mindlin plate element (Bathe & Dvorkin 1985) with consistent or lumped mass
//! ([`MassMatrix`]).
//!
//! Node degrees of freedom, in this order: (w, θx, θy) with the right-hand rotations
//! θx = ∂w/∂y (about +x) and θy = −∂w/∂x (about +y) in the thin limit. A nose-up hinge
//! rotation θ about +y therefore moves a point by w = −(x − x_h)·θ with θy = θ.
//!
//! Kinematics: in-plane displacements u = z·ψx, v = z·ψy with ψx = θy, ψy = −θx;
//! curvatures κ = [∂ψx/∂x, ∂ψy/∂y, ∂ψx/∂y + ∂ψy/∂x]; transverse shear strains
//! γ = [∂w/∂x + ψx, ∂w/∂y + ψy]. Strain energy
//! U = ½∫ κᵀ D κ dA + ½∫ γᵀ H γ dA, with the section resultants of [`PlateSection`]: for a
//! homogeneous plate D = (t³/12) Q and H = k t diag(G_xz, G_yz), k = 5/6; a laminate or a
//! thickness that varies over the element gives its own D (full 3 × 3, D16 and D26 kept), H,
//! mass and rotary inertia per unit area.
//!
//! Shear locking is removed by the MITC4 assumed covariant shear strains: e_ξ = ∂w/∂ξ + ψ·∂x/∂ξ
//! is sampled at the edge midpoints (0, ±1) and interpolated linearly in η; e_η is sampled
//! at (±1, 0) and interpolated linearly in ξ; γ = J⁻¹ [e_ξ, e_η]ᵀ at the Gauss points.
//! Bending, shear and mass use 2 × 2 Gauss quadrature.
//!
//! Consistent mass from the kinetic energy T = ½∫ (m ẇ² + I (ψ̇x² + ψ̇y²)) dA with the same
//! bilinear interpolation, m = ρt the mass and I = ρt³/12 the rotary inertia per unit area
//! (homogeneous plate; [`PlateSection`] in general).
//!
//! Lumped mass ([`mitc4_lumped_mass`], Nastran's default plate mass): the translational
//! mass only, corner a carrying m_a = ∫ m N_a dA (the row sum of the consistent translational
//! block; for a uniform section the same as the rule of the four overlapping corner
//! triangles), no rotary inertia. Element mass and first moments equal the consistent ones.
//!
//! # References
//! - K.-J. Bathe, E. N. Dvorkin, "A four-node plate bending element based on Mindlin/Reissner
//!   plate theory and a mixed interpolation", IJNME 21 (1985) 367–383.
//! - K.-J. Bathe, *Finite Element Procedures*, 2nd ed., §5.4.

use crate::material::PlateMaterial;
use asefin_core::geometry::{Matrix3, SMatrix, SVector};

/// A 12 × 12 element matrix (DOFs (w, θx, θy) of the four corners in order).
pub type ElementMatrix = SMatrix<f64, 12, 12>;

/// Shear correction factor k = 5/6.
pub const SHEAR_CORRECTION: f64 = 5.0 / 6.0;

/// The 2 × 2 Gauss points along each natural axis.
pub(crate) const GAUSS: [f64; 2] = [-0.577_350_269_189_625_8, 0.577_350_269_189_625_8];
const XI: [f64; 4] = [-1.0, 1.0, 1.0, -1.0];
const ETA: [f64; 4] = [-1.0, -1.0, 1.0, 1.0];

/// Bilinear shape functions and their natural derivatives at (ξ, η).
pub(crate) fn shape(xi: f64, eta: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let mut n = [0.0; 4];
    let mut dxi = [0.0; 4];
    let mut deta = [0.0; 4];
    for i in 0..4 {
        n[i] = 0.25 * (1.0 + XI[i] * xi) * (1.0 + ETA[i] * eta);
        dxi[i] = 0.25 * XI[i] * (1.0 + ETA[i] * eta);
        deta[i] = 0.25 * ETA[i] * (1.0 + XI[i] * xi);
    }
    (n, dxi, deta)
}

/// Jacobian rows [x_ξ, y_ξ], [x_η, y_η].
pub(crate) fn jacobian(xy: &[[f64; 2]; 4], dxi: &[f64; 4], deta: &[f64; 4]) -> [[f64; 2]; 2] {
    let mut j = [[0.0; 2]; 2];
    for i in 0..4 {
        j[0][0] += dxi[i] * xy[i][0];
        j[0][1] += dxi[i] * xy[i][1];
        j[1][0] += deta[i] * xy[i][0];
        j[1][1] += deta[i] * xy[i][1];
    }
    j
}

/// Row of the covariant shear strain along direction `a` (0: ξ, 1: η) at (ξ, η):
/// e_a = ∂w/∂a + ψx ∂x/∂a + ψy ∂y/∂a, with ψx = θy, ψy = −θx.
fn covariant_shear_row(xy: &[[f64; 2]; 4], xi: f64, eta: f64, a: usize) -> SVector<f64, 12> {
    let (n, dxi, deta) = shape(xi, eta);
    let j = jacobian(xy, &dxi, &deta);
    let d = if a == 0 { dxi } else { deta };
    let (x_a, y_a) = (j[a][0], j[a][1]);
    let mut row = SVector::<f64, 12>::zeros();
    for i in 0..4 {
        row[3 * i] = d[i];
        row[3 * i + 1] = -y_a * n[i];
        row[3 * i + 2] = x_a * n[i];
    }
    row
}

/// The through-thickness resultants of the plate over one element: what the element needs of
/// the material, the thickness and the layup.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlateSection {
    /// Bending stiffness D [N·m]: moments M = D·κ, κ = [κx, κy, κxy] (full 3 × 3: D16, D26
    /// of an anisotropic layup kept).
    pub bending: Matrix3<f64>,
    /// Transverse shear stiffness H [N/m]: shear forces Q = H·γ, γ = [γxz, γyz].
    pub shear: [[f64; 2]; 2],
    /// Mass per unit area m = ∫ρ dz [kg/m²].
    pub mass_per_area: f64,
    /// Rotary inertia per unit area I = ∫ρ z² dz \[kg\].
    pub rotary_inertia: f64,
}

impl PlateSection {
    /// A homogeneous plate of `material` and thickness `t` \[m\]: D = (t³/12) Q,
    /// H = k t G (G the 2 × 2 transverse shear moduli), m = ρt, I = ρt³/12.
    ///
    /// ```
    /// use asefin_modal::{Material, plate::PlateSection};
    /// let m = Material::aluminium();
    /// let s = PlateSection::homogeneous(&m.plate_material().unwrap(), 0.006);
    /// assert!((s.bending[(0, 0)] - m.bending_rigidity(0.006)).abs() < 1e-9);
    /// assert!((s.mass_per_area - m.density * 0.006).abs() < 1e-12);
    /// ```
    pub fn homogeneous(material: &PlateMaterial, t: f64) -> Self {
        Self::from_thickness_moments(material, t, t.powi(3))
    }
}

/// MITC4 element stiffness matrix [N/m, N, N·m per unit DOF] of the plate `section` with
/// corner coordinates `xy` \[m\] (counter-clockwise seen from +z).
pub fn mitc4_stiffness(xy: &[[f64; 2]; 4], section: &PlateSection) -> ElementMatrix {
    let db: Matrix3<f64> = section.bending;
    let ds = section.shear;
    // Tying points: e_ξ at (0, −1) and (0, +1); e_η at (−1, 0) and (+1, 0).
    let e_xi_c = covariant_shear_row(xy, 0.0, -1.0, 0);
    let e_xi_a = covariant_shear_row(xy, 0.0, 1.0, 0);
    let e_eta_d = covariant_shear_row(xy, -1.0, 0.0, 1);
    let e_eta_b = covariant_shear_row(xy, 1.0, 0.0, 1);
    let mut k = ElementMatrix::zeros();
    let mut bb = SMatrix::<f64, 3, 12>::zeros();
    let mut bs = SMatrix::<f64, 2, 12>::zeros();
    for &xi in &GAUSS {
        for &eta in &GAUSS {
            let (_, dxi, deta) = shape(xi, eta);
            let j = jacobian(xy, &dxi, &deta);
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            let inv = [
                [j[1][1] / det, -j[0][1] / det],
                [-j[1][0] / det, j[0][0] / det],
            ];
            // Bending: κ = [∂ψx/∂x, ∂ψy/∂y, ∂ψx/∂y + ∂ψy/∂x].
            for i in 0..4 {
                let dx = inv[0][0] * dxi[i] + inv[0][1] * deta[i];
                let dy = inv[1][0] * dxi[i] + inv[1][1] * deta[i];
                bb[(0, 3 * i + 2)] = dx;
                bb[(1, 3 * i + 1)] = -dy;
                bb[(2, 3 * i + 1)] = -dx;
                bb[(2, 3 * i + 2)] = dy;
            }
            // Assumed covariant shear strains, then γ = J⁻¹ e.
            let e_xi = e_xi_c * (0.5 * (1.0 - eta)) + e_xi_a * (0.5 * (1.0 + eta));
            let e_eta = e_eta_d * (0.5 * (1.0 - xi)) + e_eta_b * (0.5 * (1.0 + xi));
            for c in 0..12 {
                bs[(0, c)] = inv[0][0] * e_xi[c] + inv[0][1] * e_eta[c];
                bs[(1, c)] = inv[1][0] * e_xi[c] + inv[1][1] * e_eta[c];
            }
            let dbb = db * bb;
            k += bb.transpose() * dbb * det;
            for r in 0..2 {
                for s in 0..2 {
                    if ds[r][s] != 0.0 {
                        k += bs.row(r).transpose() * bs.row(s) * (ds[r][s] * det);
                    }
                }
            }
        }
    }
    k
}

/// Consistent element mass matrix [kg, kg·m, kg·m²] of the plate `section` (translational
/// mass m and rotary inertia I per unit area).
pub fn mitc4_mass(xy: &[[f64; 2]; 4], section: &PlateSection) -> ElementMatrix {
    let mut m = ElementMatrix::zeros();
    let (mt, mr) = (section.mass_per_area, section.rotary_inertia);
    for &xi in &GAUSS {
        for &eta in &GAUSS {
            let (n, dxi, deta) = shape(xi, eta);
            let j = jacobian(xy, &dxi, &deta);
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            for a in 0..4 {
                for b in 0..4 {
                    let nn = n[a] * n[b] * det;
                    m[(3 * a, 3 * b)] += mt * nn;
                    m[(3 * a + 1, 3 * b + 1)] += mr * nn;
                    m[(3 * a + 2, 3 * b + 2)] += mr * nn;
                }
            }
        }
    }
    m
}

/// Which element mass matrix the plate takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MassMatrix {
    /// The consistent mass of [`mitc4_mass`]: translational mass and rotary inertia with the
    /// element's bilinear interpolation (Nastran's coupled mass, PARAM,COUPMASS,1).
    #[default]
    Consistent,
    /// The lumped mass of [`mitc4_lumped_mass`]: translational mass only, at the four corners,
    /// no rotary inertia (Nastran's default for a plate without PARAM,COUPMASS,1). The
    /// rotations are then massless and M is positive semi-definite; the inverse-form eigen
    /// solve of the structure needs only K positive definite.
    Lumped,
}

impl MassMatrix {
    /// The element mass matrix [kg, kg·m, kg·m²] of this kind for the plate `section` with
    /// corners `xy` \[m\].
    pub fn element(self, xy: &[[f64; 2]; 4], section: &PlateSection) -> ElementMatrix {
        match self {
            Self::Consistent => mitc4_mass(xy, section),
            Self::Lumped => mitc4_lumped_mass(xy, section),
        }
    }
}

/// Lumped element mass matrix \[kg\]: diagonal, translational only. Corner a carries
/// m_a = ∫ m N_a dA (the row sum of the consistent translational block, by the same 2 × 2
/// Gauss rule, which integrates it exactly for a uniform m), so the element's mass ∫ m dA and
/// its first moments ∫ m x dA, ∫ m y dA are those of the consistent mass exactly. For a
/// uniform section this is also the rule of the four overlapping corner triangles (each of
/// the triangles (1,2,3), (2,3,4), (3,4,1), (4,1,2) gives half its mass in thirds to its
/// corners): m_a = m (2A − A_a′)/6 with A_a′ the area of the triangle without corner a. A
/// parallelogram gets m A / 4 at each corner. The rotations θx, θy carry no mass.
pub fn mitc4_lumped_mass(xy: &[[f64; 2]; 4], section: &PlateSection) -> ElementMatrix {
    let mut m = ElementMatrix::zeros();
    let mt = section.mass_per_area;
    for &xi in &GAUSS {
        for &eta in &GAUSS {
            let (n, dxi, deta) = shape(xi, eta);
            let j = jacobian(xy, &dxi, &deta);
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            for a in 0..4 {
                m[(3 * a, 3 * a)] += mt * n[a] * det;
            }
        }
    }
    m
}

/// Determinant of the Jacobian at the element centre (4 × area / 4 for a parallelogram);
/// negative for clockwise or degenerate corners.
pub fn centre_jacobian(xy: &[[f64; 2]; 4]) -> f64 {
    let (_, dxi, deta) = shape(0.0, 0.0);
    let j = jacobian(xy, &dxi, &deta);
    j[0][0] * j[1][1] - j[0][1] * j[1][0]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::Material;
    use proptest::prelude::*;

    fn rigid_motion(xy: &[[f64; 2]; 4], a: f64, b: f64, c: f64) -> SVector<f64, 12> {
        // w = a + b x + c y: θx = ∂w/∂y = c, θy = −∂w/∂x = −b.
        let mut u = SVector::<f64, 12>::zeros();
        for i in 0..4 {
            u[3 * i] = a + b * xy[i][0] + c * xy[i][1];
            u[3 * i + 1] = c;
            u[3 * i + 2] = -b;
        }
        u
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Rigid-body motions (w = a + bx + cy with the matching rotations) of an
        /// unconstrained element of random convex shape carry zero strain energy
        /// (exact kinematic property of the MITC4 interpolation).
        #[test]
        fn rigid_body_motions_have_zero_strain_energy(
            dx in proptest::array::uniform4(-0.2f64..0.2),
            dy in proptest::array::uniform4(-0.2f64..0.2),
            a in -1.0f64..1.0, b in -1.0f64..1.0, c in -1.0f64..1.0,
            t in 0.001f64..0.1,
        ) {
            let xy = [[0.0 + dx[0], 0.0 + dy[0]], [1.0 + dx[1], 0.0 + dy[1]],
                      [1.0 + dx[2], 1.0 + dy[2]], [0.0 + dx[3], 1.0 + dy[3]]];
            let mat = Material { youngs_modulus: 70e9, poisson: 0.3, density: 2700.0, rigid: false }.plate_material().unwrap();
            let k = mitc4_stiffness(&xy, &PlateSection::homogeneous(&mat, t));
            let u = rigid_motion(&xy, a, b, c);
            let energy = (u.transpose() * k * u)[(0, 0)];
            let scale = k.abs().max() * u.norm_squared();
            prop_assert!(energy.abs() <= 1e-12 * scale, "energy {energy} scale {scale}");
            // and the element is symmetric
            prop_assert!((k - k.transpose()).abs().max() <= 1e-12 * k.abs().max());
        }
    }

    /// The element has exactly three zero-energy modes (the rigid motions): no spurious
    /// mechanisms (MITC4 with 2×2 quadrature is rank 9).
    #[test]
    fn element_rank_is_nine() {
        let xy = [[0.0, 0.0], [1.2, 0.1], [1.0, 0.9], [0.1, 1.1]];
        let mat = Material {
            youngs_modulus: 1.0,
            poisson: 0.3,
            density: 1.0,
            rigid: false,
        }
        .plate_material()
        .unwrap();
        let k = mitc4_stiffness(&xy, &PlateSection::homogeneous(&mat, 0.1));
        let eig = k.symmetric_eigen();
        let max = eig.eigenvalues.max();
        let zeros = eig
            .eigenvalues
            .iter()
            .filter(|&&l| l.abs() < 1e-10 * max)
            .count();
        assert_eq!(zeros, 3, "{:?}", eig.eigenvalues);
    }

    /// Area of the triangle (p, q, r) [m²].
    fn triangle_area(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> f64 {
        0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1]))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// The lumped mass of a random convex quadrilateral: diagonal, translational only, with
        /// the consistent mass's total and first moments (exact), and each corner's mass that
        /// of the four overlapping corner triangles (a second construction).
        #[test]
        fn lumped_mass_keeps_mass_and_first_moments(
            dx in proptest::array::uniform4(-0.2f64..0.2),
            dy in proptest::array::uniform4(-0.2f64..0.2),
            t in 0.001f64..0.1,
        ) {
            let xy = [[0.0 + dx[0], 0.0 + dy[0]], [1.0 + dx[1], 0.0 + dy[1]],
                      [1.0 + dx[2], 1.0 + dy[2]], [0.0 + dx[3], 1.0 + dy[3]]];
            let mat = Material { youngs_modulus: 70e9, poisson: 0.3, density: 2700.0, rigid: false }.plate_material().unwrap();
            let s = PlateSection::homogeneous(&mat, t);
            let lumped = mitc4_lumped_mass(&xy, &s);
            let consistent = mitc4_mass(&xy, &s);
            let scale = consistent.abs().max();
            for r in 0..12 {
                for c in 0..12 {
                    if r != c || r % 3 != 0 {
                        prop_assert_eq!(lumped[(r, c)], 0.0);
                    }
                }
            }
            // Σ_a m_a f(x_a) against Σ_ab f(x_a) M_ab for f = 1, x, y.
            for f in [|_: [f64; 2]| 1.0, |p: [f64; 2]| p[0], |p: [f64; 2]| p[1]] {
                let l: f64 = (0..4).map(|a| lumped[(3 * a, 3 * a)] * f(xy[a])).sum();
                let c: f64 = (0..4).flat_map(|a| (0..4).map(move |b| (a, b)))
                    .map(|(a, b)| consistent[(3 * a, 3 * b)] * f(xy[a])).sum();
                prop_assert!((l - c).abs() <= 1e-13 * scale, "{l} vs {c}");
            }
            let area = triangle_area(xy[0], xy[1], xy[2]) + triangle_area(xy[0], xy[2], xy[3]);
            for a in 0..4 {
                let others: Vec<[f64; 2]> = (1..4).map(|k| xy[(a + k) % 4]).collect();
                let without = triangle_area(others[0], others[1], others[2]);
                let want = s.mass_per_area * (2.0 * area - without) / 6.0;
                prop_assert!((lumped[(3 * a, 3 * a)] - want).abs() <= 1e-13 * scale);
            }
            prop_assert_eq!(MassMatrix::Lumped.element(&xy, &s), lumped);
            prop_assert_eq!(MassMatrix::Consistent.element(&xy, &s), consistent);
        }
    }

    /// Mass: total translational mass ρ t A and rotary inertia ρ t³/12 · A (exact integrals).
    #[test]
    fn mass_matrix_carries_plate_mass_and_rotary_inertia() {
        let xy = [[0.0, 0.0], [2.0, 0.0], [1.5, 1.0], [0.5, 1.0]]; // trapezoid, area 1.5
        let mat = Material {
            youngs_modulus: 1.0,
            poisson: 0.3,
            density: 1000.0,
            rigid: false,
        }
        .plate_material()
        .unwrap();
        let m = mitc4_mass(&xy, &PlateSection::homogeneous(&mat, 0.1));
        let mut ones_w = SVector::<f64, 12>::zeros();
        let mut ones_r = SVector::<f64, 12>::zeros();
        for i in 0..4 {
            ones_w[3 * i] = 1.0;
            ones_r[3 * i + 2] = 1.0;
        }
        assert!(((ones_w.transpose() * m * ones_w)[(0, 0)] - 1000.0 * 0.1 * 1.5).abs() < 1e-10);
        assert!(
            ((ones_r.transpose() * m * ones_r)[(0, 0)] - 1000.0 * 1e-3 / 12.0 * 1.5).abs() < 1e-12
        );
    }
}

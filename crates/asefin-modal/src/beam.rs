//! The two-node beam: Euler–Bernoulli bending in two planes, St-Venant torsion and axial
//! stretching (Nastran's CBAR with its PBAR A, I1, I2, J and MAT1, without offsets, pin flags or
//! shear flexibility), with its consistent or lumped mass ([`MassMatrix`]).
//!
//! Element axes ([`BeamAxes`]): x_e from end A to end B, y_e in the plane of x_e and the
//! orientation vector v (Nastran's plane 1), z_e = x_e × y_e. I1 resists bending in plane 1
//! (displacement along y_e, rotation about z_e), I2 bending in plane 2 (along z_e, about y_e);
//! J is the St-Venant torsion constant. The twelve DOFs are (u_x, u_y, u_z, θ_x, θ_y, θ_z) at A,
//! then at B, in the global (basic) axes; the element matrices are formed in the element axes
//! and rotated, K = Tᵀ K_e T with T = diag(R, R, R, R), R the rows x_e, y_e, z_e.
//!
//! Stiffness in the element axes: EA/L (axial), GJ/L (torsion) and the cubic-Hermite bending
//! blocks EI/L³ [[12, 6L, −12, 6L], [6L, 4L², −6L, 2L²], …] of each plane (the sign of the
//! rotation coupling follows the right-hand rotation about the plane's normal). Consistent mass:
//! ρAL/6 [[2, 1], [1, 2]] axial, ρ(I1 + I2)L/6 [[2, 1], [1, 2]] torsion (the polar moment of the
//! section), ρAL/420 [[156, 22L, 54, −13L], …] bending. Lumped mass: ρAL/2 on each translation
//! of each end, the rotations massless.
//!
//! # References
//! - J. S. Przemieniecki, *Theory of Matrix Structural Analysis*, McGraw-Hill (1968), §5.6 and
//!   §11.3 (beam stiffness and consistent mass).

use crate::error::{ModalError, Result};
use crate::plate::MassMatrix;
use asefin_core::geometry::SMatrix;

/// A 12 × 12 beam matrix over (u_x, u_y, u_z, θ_x, θ_y, θ_z) at end A, then at end B.
pub type BeamMatrix = SMatrix<f64, 12, 12>;

/// The section and material of a beam (a PBAR with its MAT1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSection {
    /// Cross-section area A \[m²\].
    pub area: f64,
    /// Area moment I1 for bending in plane 1 (x_e–y_e, about z_e) \[m⁴\].
    pub i1: f64,
    /// Area moment I2 for bending in plane 2 (x_e–z_e, about y_e) \[m⁴\].
    pub i2: f64,
    /// St-Venant torsion constant J \[m⁴\].
    pub torsion_constant: f64,
    /// Young's modulus E \[Pa\].
    pub youngs_modulus: f64,
    /// Shear modulus G \[Pa\].
    pub shear_modulus: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
}

/// The axes and length of a beam between two points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamAxes {
    /// Element axes x_e, y_e, z_e as rows (unit vectors in the global axes) [-].
    pub rows: [[f64; 3]; 3],
    /// Length L \[m\].
    pub length: f64,
}

/// The cross product a × b.
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

impl BeamAxes {
    /// The axes of the beam from `a` to `b` \[m\] with orientation vector `v` (any length; it
    /// and x_e span plane 1).
    ///
    /// ```
    /// use asefin_modal::beam::BeamAxes;
    /// let axes = BeamAxes::new([0.0, 0.0, 0.0], [0.0, 0.5, 0.0], [1.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(axes.length, 0.5);
    /// assert_eq!(axes.rows, [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]);
    /// ```
    ///
    /// # Errors
    /// [`ModalError::InvalidParameter`] naming `beam length` for coincident or non-finite ends,
    /// `beam orientation` for a v parallel to the axis.
    pub fn new(a: [f64; 3], b: [f64; 3], v: [f64; 3]) -> Result<Self> {
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let length = norm(d);
        if !(length.is_finite() && length > 0.0) {
            return Err(ModalError::InvalidParameter {
                field: "beam length".into(),
                value: length,
                expected: "distinct, finite end points (L > 0)".into(),
            });
        }
        let x = d.map(|c| c / length);
        let z = cross(x, v);
        let zn = norm(z);
        let vn = norm(v);
        if !(zn.is_finite() && zn > 1e-9 * vn) {
            return Err(ModalError::InvalidParameter {
                field: "beam orientation".into(),
                value: zn / vn,
                expected: "an orientation vector v not parallel to the beam axis".into(),
            });
        }
        let z = z.map(|c| c / zn);
        let y = cross(z, x);
        Ok(Self {
            rows: [x, y, z],
            length,
        })
    }

    /// Rotates an element-axes matrix to the global axes: Tᵀ K_e T.
    fn rotate_to_global(&self, local: &BeamMatrix) -> BeamMatrix {
        let mut t = BeamMatrix::zeros();
        for block in 0..4 {
            for r in 0..3 {
                for c in 0..3 {
                    t[(3 * block + r, 3 * block + c)] = self.rows[r][c];
                }
            }
        }
        t.transpose() * local * t
    }
}

/// Fills the symmetric 4 × 4 block `k` of one bending plane into `m` at DOFs
/// (displacement A, rotation A, displacement B, rotation B) = `dofs`, the rotation terms
/// multiplied by `sign` (+1 for plane 1, −1 for plane 2).
fn bending_block(m: &mut BeamMatrix, dofs: [usize; 4], k: [[f64; 4]; 4], sign: f64) {
    for r in 0..4 {
        for c in 0..4 {
            let s = if (r % 2 == 1) != (c % 2 == 1) {
                sign
            } else {
                1.0
            };
            m[(dofs[r], dofs[c])] += s * k[r][c];
        }
    }
}

/// Adds `k`·[[1, −1], [−1, 1]] (or [[2, 1], [1, 2]] with `rod_mass`) on DOFs `i`, `j`.
fn pair(m: &mut BeamMatrix, i: usize, j: usize, k: f64, rod_mass: bool) {
    let (d, o) = if rod_mass { (2.0, 1.0) } else { (1.0, -1.0) };
    m[(i, i)] += d * k;
    m[(j, j)] += d * k;
    m[(i, j)] += o * k;
    m[(j, i)] += o * k;
}

/// Stiffness matrix [N/m, N, N·m per unit DOF] of the beam in the global axes (module docs).
pub fn beam_stiffness(axes: &BeamAxes, s: &BeamSection) -> BeamMatrix {
    let l = axes.length;
    let mut k = BeamMatrix::zeros();
    pair(&mut k, 0, 6, s.youngs_modulus * s.area / l, false);
    pair(
        &mut k,
        3,
        9,
        s.shear_modulus * s.torsion_constant / l,
        false,
    );
    let hermite = |ei: f64| {
        let (a, b, c) = (12.0 * ei / l.powi(3), 6.0 * ei / (l * l), ei / l);
        [
            [a, b, -a, b],
            [b, 4.0 * c, -b, 2.0 * c],
            [-a, -b, a, -b],
            [b, 2.0 * c, -b, 4.0 * c],
        ]
    };
    bending_block(&mut k, [1, 5, 7, 11], hermite(s.youngs_modulus * s.i1), 1.0);
    bending_block(
        &mut k,
        [2, 4, 8, 10],
        hermite(s.youngs_modulus * s.i2),
        -1.0,
    );
    axes.rotate_to_global(&k)
}

/// Mass matrix [kg, kg·m, kg·m²] of the beam in the global axes: consistent or lumped
/// (module docs).
pub fn beam_mass(axes: &BeamAxes, s: &BeamSection, kind: MassMatrix) -> BeamMatrix {
    let l = axes.length;
    let mass = s.density * s.area * l;
    let mut m = BeamMatrix::zeros();
    match kind {
        MassMatrix::Lumped => {
            for i in [0, 1, 2, 6, 7, 8] {
                m[(i, i)] = 0.5 * mass;
            }
            return m;
        }
        MassMatrix::Consistent => {}
    }
    pair(&mut m, 0, 6, mass / 6.0, true);
    pair(&mut m, 3, 9, s.density * (s.i1 + s.i2) * l / 6.0, true);
    let f = mass / 420.0;
    let hermite = [
        [156.0 * f, 22.0 * l * f, 54.0 * f, -13.0 * l * f],
        [
            22.0 * l * f,
            4.0 * l * l * f,
            13.0 * l * f,
            -3.0 * l * l * f,
        ],
        [54.0 * f, 13.0 * l * f, 156.0 * f, -22.0 * l * f],
        [
            -13.0 * l * f,
            -3.0 * l * l * f,
            -22.0 * l * f,
            4.0 * l * l * f,
        ],
    ];
    bending_block(&mut m, [1, 5, 7, 11], hermite, 1.0);
    bending_block(&mut m, [2, 4, 8, 10], hermite, -1.0);
    axes.rotate_to_global(&m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use asefin_core::geometry::SVector;
    use proptest::prelude::*;

    fn section() -> BeamSection {
        BeamSection {
            area: 3e-4,
            i1: 2e-8,
            i2: 5e-8,
            torsion_constant: 4e-8,
            youngs_modulus: 70e9,
            shear_modulus: 26e9,
            density: 2700.0,
        }
    }

    /// The six rigid motions (translations, small rotations about the origin) of a beam.
    fn rigid_motions(a: [f64; 3], b: [f64; 3]) -> Vec<SVector<f64, 12>> {
        let mut out = Vec::new();
        for k in 0..3 {
            let mut u = SVector::<f64, 12>::zeros();
            u[k] = 1.0;
            u[6 + k] = 1.0;
            out.push(u);
        }
        for k in 0..3 {
            let mut w = [0.0; 3];
            w[k] = 1.0;
            let mut u = SVector::<f64, 12>::zeros();
            for (end, p) in [(0, a), (6, b)] {
                let t = cross(w, p);
                for c in 0..3 {
                    u[end + c] = t[c];
                    u[end + 3 + c] = w[c];
                }
            }
            out.push(u);
        }
        out
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Any orientation: the six rigid motions strain nothing, K is symmetric of rank 6,
        /// and both masses carry the beam's mass ρAL in every translation.
        #[test]
        fn rigid_motions_are_free_and_mass_is_kept(
            a in proptest::array::uniform3(-1.0f64..1.0),
            d in proptest::array::uniform3(-1.0f64..1.0),
            v in proptest::array::uniform3(-1.0f64..1.0),
        ) {
            let b = [a[0] + d[0], a[1] + d[1], a[2] + d[2]];
            prop_assume!(norm(d) > 0.1 && norm(cross(d, v)) > 0.1 * norm(d) * norm(v));
            let axes = BeamAxes::new(a, b, v).unwrap();
            let s = section();
            let k = beam_stiffness(&axes, &s);
            let scale = k.abs().max();
            prop_assert!((k - k.transpose()).abs().max() <= 1e-12 * scale);
            for u in rigid_motions(a, b) {
                prop_assert!((k * u).abs().max() <= 1e-9 * scale * u.abs().max());
            }
            let eig = k.symmetric_eigen().eigenvalues;
            prop_assert_eq!(eig.iter().filter(|&&l| l.abs() > 1e-9 * scale).count(), 6);
            let mass = s.density * s.area * axes.length;
            for kind in [MassMatrix::Consistent, MassMatrix::Lumped] {
                let m = beam_mass(&axes, &s, kind);
                for u in rigid_motions(a, b).into_iter().take(3) {
                    let t = (u.transpose() * m * u)[(0, 0)];
                    prop_assert!((t - mass).abs() <= 1e-12 * mass, "{kind:?}: {t} vs {mass}");
                }
            }
        }
    }

    #[test]
    fn orientation_errors_name_the_input() {
        let e = BeamAxes::new([0.0; 3], [0.0; 3], [1.0, 0.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("beam length"), "{e}");
        let e = BeamAxes::new([0.0; 3], [0.0, 1.0, 0.0], [0.0, 2.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("beam orientation"), "{e}");
    }
}

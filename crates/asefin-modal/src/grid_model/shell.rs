//! The flat shell element of a [`GridModel`] (CQUAD4, CTRIA3 as a collapsed quadrilateral):
//! the MITC4 plate of [`crate::plate`] for bending and transverse shear, the bilinear
//! plane-stress membrane, and a drilling penalty, in an element frame, rotated to the basic
//! axes.
//!
//! - **Frame.** n = unit((p₃ − p₁) × (p₄ − p₂)); x_e the projection of basic x on the element
//!   plane (so a plate in the basic xy plane has the basic axes and its plate law reads as in a
//!   fin model), or of p₂ − p₁ when the element is normal to basic x; y_e = n × x_e. The corners
//!   are projected on the plane through their centroid; a warp (largest distance from it)
//!   beyond 1 % of the longer diagonal is refused.
//! - **Membrane.** K_m = ∫ Bᵀ A B dA, B = [[N,x, 0], [0, N,y], [N,y, N,x]] per corner, A the
//!   extensional stiffness [N/m] (t Q for a homogeneous plate), 2 × 2 Gauss points.
//! - **Drilling.** The in-plane rotation θz has no stiffness of its own in plate theory; a
//!   penalty ½ ∫ k_d (θz − ω)² dA with ω = ½ (∂v/∂x − ∂u/∂y) the membrane's rotation and
//!   k_d = 10⁻⁵ A₆₆ [N·m/m²] at the 2 × 2 Gauss points ties θz to the membrane without resisting
//!   rigid motions (a deviation from Nastran's K6ROT, whose drilling stiffness differs; it
//!   does not act on the bending of a flat plate).
//! - **Mass.** Lumped: ∫ m N_a dA on the three translations of corner a, rotations massless
//!   (Nastran's default); consistent: the MITC4 mass (w, rotary inertia) and ∫ m N_a N_b dA on
//!   u and v.

use super::{COMPONENTS, GridModel};
use crate::beam::cross;
use crate::error::{ModalError, Result};
use crate::plate::{GAUSS, MassMatrix, PlateSection, jacobian, mitc4_stiffness, shape};
use asefin_core::geometry::{Matrix3, SMatrix};

/// The section of a shell element: the plate section (bending, transverse shear, mass) and the
/// extensional stiffness A [N/m] of its membrane, in the element frame (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellSection {
    /// Bending, transverse shear, mass and rotary inertia.
    pub plate: PlateSection,
    /// Extensional stiffness A relating [Nx, Ny, Nxy] to [εx, εy, γxy] [N/m].
    pub membrane: Matrix3<f64>,
}

/// A 24 × 24 shell matrix over (u, v, w, θx, θy, θz) of the four corners.
type ShellMatrix = SMatrix<f64, 24, 24>;

/// Relative drilling penalty k_d / A₆₆.
const DRILLING_PENALTY: f64 = 1e-5;

/// Largest warp accepted, relative to the longer diagonal.
const WARP_LIMIT: f64 = 1e-2;

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn unit(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = dot(a, a).sqrt();
    (n > 0.0 && n.is_finite()).then(|| a.map(|x| x / n))
}

/// An element frame: its axes x_e, y_e, n as rows (basic axes) and the corners' coordinates in
/// its plane \[m\].
type ElementFrame = ([[f64; 3]; 3], [[f64; 2]; 4]);

/// The element frame of corners `p` (module docs).
fn frame(p: [[f64; 3]; 4], what: &str) -> Result<ElementFrame> {
    let bad = |reason: &str, value: f64| ModalError::InvalidParameter {
        field: what.into(),
        value,
        expected: reason.into(),
    };
    let (d1, d2) = (sub(p[2], p[0]), sub(p[3], p[1]));
    let n =
        unit(cross(d1, d2)).ok_or_else(|| bad("corners spanning a plane (not collinear)", 0.0))?;
    let along = |v: [f64; 3]| {
        let s = dot(v, n);
        unit([v[0] - s * n[0], v[1] - s * n[1], v[2] - s * n[2]])
    };
    let ex = match along([1.0, 0.0, 0.0]) {
        Some(e) if n[0].abs() < 1.0 - 1e-9 => e,
        _ => along(sub(p[1], p[0])).ok_or_else(|| bad("distinct first and second corners", 0.0))?,
    };
    let ey = cross(n, ex);
    let c = [0, 1, 2].map(|k| 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]));
    let diagonal = dot(d1, d1).sqrt().max(dot(d2, d2).sqrt());
    let warp = p
        .iter()
        .map(|q| dot(sub(*q, c), n).abs())
        .fold(0.0, f64::max);
    if warp > WARP_LIMIT * diagonal {
        return Err(bad(
            "a flat element (corner distance from the mean plane within 1 % of the diagonal)",
            warp / diagonal,
        ));
    }
    let xy = p.map(|q| {
        let d = sub(q, c);
        [dot(d, ex), dot(d, ey)]
    });
    Ok(([ex, ey, n], xy))
}

/// Bilinear shape functions and their Cartesian derivatives and the Jacobian determinant at
/// (ξ, η).
fn cartesian(xy: &[[f64; 2]; 4], xi: f64, eta: f64) -> ([f64; 4], [f64; 4], [f64; 4], f64) {
    let (n, dxi, deta) = shape(xi, eta);
    let j = jacobian(xy, &dxi, &deta);
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    let (mut dx, mut dy) = ([0.0; 4], [0.0; 4]);
    for i in 0..4 {
        dx[i] = (j[1][1] * dxi[i] - j[0][1] * deta[i]) / det;
        dy[i] = (-j[1][0] * dxi[i] + j[0][0] * deta[i]) / det;
    }
    (n, dx, dy, det)
}

/// Membrane, drilling and the MITC4 plate in the element frame (module docs).
fn local_matrices(
    xy: &[[f64; 2]; 4],
    s: &ShellSection,
    kind: MassMatrix,
) -> (ShellMatrix, ShellMatrix) {
    let mut k = ShellMatrix::zeros();
    let mut m = ShellMatrix::zeros();
    let plate_k = mitc4_stiffness(xy, &s.plate);
    let plate_m = kind.element(xy, &s.plate);
    // Plate DOFs (w, θx, θy) are local components 3, 4, 5 (indices 2, 3, 4).
    let at = |i: usize| 6 * (i / 3) + 2 + i % 3;
    for i in 0..12 {
        for j in 0..12 {
            k[(at(i), at(j))] += plate_k[(i, j)];
            m[(at(i), at(j))] += plate_m[(i, j)];
        }
    }
    let a = s.membrane;
    let kd = DRILLING_PENALTY * a[(2, 2)];
    let mt = s.plate.mass_per_area;
    for &xi in &GAUSS {
        for &eta in &GAUSS {
            let (n, dx, dy, det) = cartesian(xy, xi, eta);
            // Membrane strain rows over (u_a, v_a) and the drilling residual θz − ω.
            let mut b = [[0.0; 24]; 3];
            let mut r = [0.0; 24];
            for c in 0..4 {
                b[0][6 * c] = dx[c];
                b[1][6 * c + 1] = dy[c];
                b[2][6 * c] = dy[c];
                b[2][6 * c + 1] = dx[c];
                r[6 * c + 5] = n[c];
                r[6 * c] = 0.5 * dy[c];
                r[6 * c + 1] = -0.5 * dx[c];
            }
            for i in 0..24 {
                for j in 0..24 {
                    let mut v = 0.0;
                    for p in 0..3 {
                        for q in 0..3 {
                            v += b[p][i] * a[(p, q)] * b[q][j];
                        }
                    }
                    k[(i, j)] += (v + kd * r[i] * r[j]) * det;
                }
            }
            match kind {
                MassMatrix::Consistent => {
                    for p in 0..4 {
                        for q in 0..4 {
                            for d in 0..2 {
                                m[(6 * p + d, 6 * q + d)] += mt * n[p] * n[q] * det;
                            }
                        }
                    }
                }
                MassMatrix::Lumped => {
                    for p in 0..4 {
                        for d in 0..2 {
                            m[(6 * p + d, 6 * p + d)] += mt * n[p] * det;
                        }
                    }
                }
            }
        }
    }
    (k, m)
}

impl GridModel {
    /// A flat shell on the grids `corners` (counter-clockwise about the element normal; a
    /// triangle repeats its third corner, `[a, b, c, c]`) of section `section` and mass of
    /// `mass` kind (module docs).
    ///
    /// # Errors
    /// [`ModalError::UnknownGrid`]; [`ModalError::InvalidParameter`] for collinear or warped
    /// corners, or corners ordered clockwise in the element frame.
    pub fn add_shell(
        &mut self,
        corners: [usize; 4],
        section: &ShellSection,
        mass: MassMatrix,
    ) -> Result<()> {
        for g in corners {
            self.check_grid(g, "shell corner")?;
        }
        let p = corners.map(|g| self.positions[g]);
        let (rows, xy) = frame(p, "shell corners")?;
        if crate::plate::centre_jacobian(&xy) <= 0.0 {
            return Err(ModalError::InvalidParameter {
                field: "shell corners".into(),
                value: crate::plate::centre_jacobian(&xy),
                expected: "corners in order around the element".into(),
            });
        }
        let (k, m) = local_matrices(&xy, section, mass);
        // Basic components: u_local = R u_basic per corner and per translation/rotation.
        let mut t = ShellMatrix::zeros();
        for block in 0..8 {
            for r in 0..3 {
                for c in 0..3 {
                    t[(3 * block + r, 3 * block + c)] = rows[r][c];
                }
            }
        }
        let components: Vec<_> = corners
            .iter()
            .flat_map(|&g| (1..=COMPONENTS).map(move |c| (g, c)))
            .collect();
        self.push_matrix(components.clone(), &(t.transpose() * k * t), true);
        self.push_matrix(components, &(t.transpose() * m * t), false);
        Ok(())
    }
}

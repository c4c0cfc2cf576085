//! Mode shapes on the aerodynamic boxes, and the integration of box pressures into
//! generalized forces: the part of a GAF computation every panel method shares.
//!
//! Q_ij = Σ_boxes φ_i(force point) · ΔCp_j · A_box (the definition of `GafTable`, see
//! [`crate::table`]); the box shapes come from the structure through [`crate::SurfaceSpline`]
//! or directly ([`BoxShapes::rigid_plunge_pitch`]).

use crate::error::{AeroError, Result};
use crate::geometry::AeroModel;
use asefin_core::{Mat, MatRef, c64};

/// modal unit], slopes [1/m per modal unit... i.e. rad per modal unit].
#[derive(Debug, Clone, PartialEq)]
pub struct BoxShapes {
    /// φ at the force points (doublet-line mid-spans) [m/modal unit].
    pub force: Mat<f64>,
    /// φ at the collocation points [m/modal unit].
    pub collocation: Mat<f64>,
    /// ∂φ/∂x at the collocation points [rad/modal unit].
    pub slope: Mat<f64>,
}

impl BoxShapes {
    /// The two rigid modes of the surface: unit plunge h = b_ref (φ = b_ref, +normal) and unit
    /// nose-up pitch about the hinge axis x = `hinge_x` (φ = −(x − x_h)).
    pub fn rigid_plunge_pitch(
        model: &AeroModel,
        reference_semichord: f64,
        hinge_x: f64,
    ) -> BoxShapes {
        let n = model.box_count();
        let b = model.boxes();
        BoxShapes {
            force: Mat::from_fn(n, 2, |i, j| {
                if j == 0 {
                    reference_semichord
                } else {
                    -(b[i].force_point[0] - hinge_x)
                }
            }),
            collocation: Mat::from_fn(n, 2, |i, j| {
                if j == 0 {
                    reference_semichord
                } else {
                    -(b[i].collocation_point[0] - hinge_x)
                }
            }),
            slope: Mat::from_fn(n, 2, |_, j| if j == 0 { 0.0 } else { -1.0 }),
        }
    }

    /// Number of modes.
    pub fn mode_count(&self) -> usize {
        self.force.ncols()
    }

    pub(crate) fn check(&self, model: &AeroModel) -> Result<()> {
        let n = model.box_count();
        let m = self.force.ncols();
        for (what, mat) in [
            ("force", &self.force),
            ("collocation", &self.collocation),
            ("slope", &self.slope),
        ] {
            if mat.nrows() != n || mat.ncols() != m {
                return Err(AeroError::DimensionMismatch {
                    what: format!("box shapes ({what})"),
                    expected: format!("{n}x{m}"),
                    found: format!("{}x{}", mat.nrows(), mat.ncols()),
                });
            }
        }
        Ok(())
    }
}

/// Q = Φ_fᵀ diag(A) ΔCp (nmodes × nmodes) [m³ per modal unit², i.e. force·length/q].
pub fn generalized_forces(
    model: &AeroModel,
    shapes: &BoxShapes,
    delta_cp: MatRef<'_, c64>,
) -> Mat<c64> {
    let m = shapes.force.ncols();
    let boxes = model.boxes();
    Mat::from_fn(m, delta_cp.ncols(), |i, j| {
        let mut s = c64::new(0.0, 0.0);
        for (b, bx) in boxes.iter().enumerate() {
            s += delta_cp[(b, j)] * (shapes.force[(b, i)] * bx.area);
        }
        s
    })
}

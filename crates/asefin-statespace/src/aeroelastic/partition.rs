//! The partitioned modal structural model of eq (4): ζ = [ζ_c; ζ_s], index c the rigid hinge
//! mode, s the elastic modes computed with the transmission output clamped
//! (K_cc = K_cs = C_cc = C_cs = 0, M_cs ≠ 0), built from asefin-modal's [`ModalModel`], and the
//! physical outputs of eq (12).

use crate::{Result, StateSpaceError};
use asefin_core::linalg::Cholesky;
use asefin_core::{Mat, MatRef};
use asefin_modal::ModalModel;

/// Physical displacements of named grid degrees of freedom per mode (eq 12).
#[derive(Debug, Clone, PartialEq)]
pub struct OutputShapes {
    /// One name per output row (e.g. `"tip_le_z"`).
    pub names: Vec<String>,
    /// n_out × (1 + n_s) mode shapes [m/modal unit or rad/modal unit]: column 0 is the hinge
    /// mode φ_ac, columns 1… the elastic modes φ_as.
    pub shapes: Mat<f64>,
}

/// The partitioned modal structural model (eq 4): index c = the rigid hinge mode ζ_c, index s =
/// the n_s elastic modes computed with the transmission output clamped.
///
/// M_sc = M_csᵀ (symmetric mass); K_cc = K_cs = C_cc = C_cs = 0 by construction of ζ_c.
#[derive(Debug, Clone, PartialEq)]
pub struct StructuralPartition {
    /// Hinge-mode generalized mass M_cc, the fin inertia about the hinge axis [kg·m²].
    pub m_cc: f64,
    /// Inertial coupling M_cs (1 × n_s) [kg·m²/modal unit].
    pub m_cs: Mat<f64>,
    /// Elastic generalized mass M_ss (n_s × n_s).
    pub m_ss: Mat<f64>,
    /// Elastic generalized damping C_ss (n_s × n_s) [per second].
    pub c_ss: Mat<f64>,
    /// Elastic generalized stiffness K_ss (n_s × n_s).
    pub k_ss: Mat<f64>,
    /// Shaft rotation at the fin root per elastic mode, φ_s,root (n_s) [rad/modal unit].
    pub root_rotation: Vec<f64>,
    /// Optional physical outputs (eq 12).
    pub output_shapes: Option<OutputShapes>,
}

impl StructuralPartition {
    /// The partition of a modal model (hinge mode first) with the optional physical outputs
    /// `output_shapes` (eq 12): M_cc, M_cs, M_ss, C_ss, K_ss and the fin-root rotation per
    /// elastic mode, as asefin-modal computes or imports them.
    pub fn from_modal(modal: &ModalModel, output_shapes: Option<OutputShapes>) -> Self {
        Self {
            m_cc: modal.m_cc(),
            m_cs: modal.m_cs(),
            m_ss: modal.m_ss(),
            c_ss: modal.c_ss(),
            k_ss: modal.k_ss(),
            root_rotation: modal.root_rotation().to_vec(),
            output_shapes,
        }
    }

    /// The rigid fin: hinge inertia M_cc = `hinge_inertia` \[kg·m²\], no elastic modes.
    pub fn rigid(hinge_inertia: f64) -> Self {
        Self {
            m_cc: hinge_inertia,
            m_cs: Mat::zeros(1, 0),
            m_ss: Mat::zeros(0, 0),
            c_ss: Mat::zeros(0, 0),
            k_ss: Mat::zeros(0, 0),
            root_rotation: Vec::new(),
            output_shapes: None,
        }
    }

    /// Number of elastic modes n_s.
    pub fn n_elastic(&self) -> usize {
        self.m_ss.nrows()
    }

    /// Full modal mass [[M_cc, M_cs], [M_csᵀ, M_ss]] ((1 + n_s) square).
    pub fn mass(&self) -> Mat<f64> {
        let ns = self.n_elastic();
        Mat::from_fn(ns + 1, ns + 1, |i, j| match (i, j) {
            (0, 0) => self.m_cc,
            (0, j) => self.m_cs[(0, j - 1)],
            (i, 0) => self.m_cs[(0, i - 1)],
            (i, j) => self.m_ss[(i - 1, j - 1)],
        })
    }

    /// Full modal damping with zero hinge row and column.
    pub fn damping(&self) -> Mat<f64> {
        bordered(self.c_ss.as_ref())
    }

    /// Full modal stiffness with zero hinge row and column.
    pub fn stiffness(&self) -> Mat<f64> {
        bordered(self.k_ss.as_ref())
    }

    /// Checks shapes, finiteness and that the full modal mass is positive definite.
    pub fn validate(&self) -> Result<()> {
        let ns = self.n_elastic();
        if !(self.m_cc.is_finite() && self.m_cc > 0.0) {
            return Err(StateSpaceError::InvalidParameter {
                what: "hinge-mode mass M_cc [kg·m²]".into(),
                value: self.m_cc,
                expected: "a finite value > 0".into(),
            });
        }
        check_shape(self.m_ss.as_ref(), "elastic mass M_ss", ns, ns)?;
        check_shape(self.m_cs.as_ref(), "inertial coupling M_cs", 1, ns)?;
        check_shape(self.c_ss.as_ref(), "elastic damping C_ss", ns, ns)?;
        check_shape(self.k_ss.as_ref(), "elastic stiffness K_ss", ns, ns)?;
        if self.root_rotation.len() != ns {
            return Err(mismatch(
                "fin-root rotation per elastic mode",
                ns.to_string(),
                self.root_rotation.len().to_string(),
            ));
        }
        if let Some(&bad) = self.root_rotation.iter().find(|v| !v.is_finite()) {
            return Err(StateSpaceError::InvalidParameter {
                what: "fin-root rotation [rad/modal unit]".into(),
                value: bad,
                expected: "a finite value".into(),
            });
        }
        if let Some(out) = &self.output_shapes {
            check_shape(
                out.shapes.as_ref(),
                "output mode shapes",
                out.names.len(),
                ns + 1,
            )?;
        }
        Cholesky::factor(
            self.mass().as_ref(),
            "structural modal mass [M_cc M_cs; M_sc M_ss]",
        )?;
        Ok(())
    }
}

fn bordered(a: MatRef<'_, f64>) -> Mat<f64> {
    let n = a.nrows() + 1;
    Mat::from_fn(n, n, |i, j| {
        if i == 0 || j == 0 {
            0.0
        } else {
            a[(i - 1, j - 1)]
        }
    })
}

pub(super) fn mismatch(
    what: impl Into<String>,
    expected: String,
    found: String,
) -> StateSpaceError {
    StateSpaceError::DimensionMismatch {
        what: what.into(),
        expected,
        found,
    }
}

pub(super) fn check_shape(m: MatRef<'_, f64>, what: &str, r: usize, c: usize) -> Result<()> {
    if m.nrows() != r || m.ncols() != c {
        return Err(mismatch(
            what,
            format!("{r}x{c}"),
            format!("{}x{}", m.nrows(), m.ncols()),
        ));
    }
    asefin_core::linalg::ensure_finite(m, what)?;
    Ok(())
}

pub(super) fn check_semichord(b: f64) -> Result<()> {
    let what = "reference semichord [m]";
    asefin_core::check::positive(what, b).map_err(|_| StateSpaceError::InvalidParameter {
        what: what.into(),
        value: b,
        expected: asefin_core::check::POSITIVE.into(),
    })?;
    Ok(())
}

//! Cholesky factorization A = L Lᵀ of a symmetric positive definite matrix (the mass matrix
//! of K φ = ω² M φ, the stiffness matrix of the subspace iteration), with the triangular
//! solves the generalized eigenproblems need.

use super::checks::ensure_square;
use crate::{CoreError, Result};
use faer::{Mat, MatMut, MatRef, Side};

/// Cholesky factorization A = L Lᵀ of a symmetric positive definite matrix.
#[derive(Debug)]
pub struct Cholesky {
    l: Mat<f64>,
}

impl Cholesky {
    /// Factors the symmetric positive definite `a` (only its lower triangle is read).
    ///
    /// # Errors
    /// [`CoreError::NotPositiveDefinite`] when a pivot is not positive.
    pub fn factor(a: MatRef<'_, f64>, what: &str) -> Result<Self> {
        ensure_square(a, what)?;
        let llt = a
            .llt(Side::Lower)
            .map_err(|_| CoreError::NotPositiveDefinite { what: what.into() })?;
        Ok(Self {
            l: llt.L().to_owned(),
        })
    }

    /// The lower-triangular factor L.
    pub fn l(&self) -> MatRef<'_, f64> {
        self.l.as_ref()
    }

    /// Solves A X = B.
    pub fn solve(&self, b: MatRef<'_, f64>) -> Mat<f64> {
        let mut x = b.to_owned();
        self.l.as_ref().solve_lower_triangular_in_place(x.as_mut());
        self.l
            .as_ref()
            .transpose()
            .solve_upper_triangular_in_place(x.as_mut());
        x
    }

    /// Overwrites `b` with L⁻¹ B.
    pub fn solve_l_in_place(&self, b: MatMut<'_, f64>) {
        self.l.as_ref().solve_lower_triangular_in_place(b);
    }

    /// Overwrites `b` with L⁻ᵀ B.
    pub fn solve_lt_in_place(&self, b: MatMut<'_, f64>) {
        self.l
            .as_ref()
            .transpose()
            .solve_upper_triangular_in_place(b);
    }
}

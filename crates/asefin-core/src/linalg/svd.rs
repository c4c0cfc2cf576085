//! Singular value decomposition A = U Σ Vᵀ (faer's, with full U and V).

use super::checks::ensure_finite;
use crate::{CoreError, Result};
use faer::{Mat, MatRef};

/// Singular value decomposition A = U Σ Vᵀ (full U and V), singular values descending.
#[derive(Debug, Clone)]
pub struct Svd {
    /// Left singular vectors U (m × m).
    pub u: Mat<f64>,
    /// Singular values σ_1 ≥ σ_2 ≥ … ≥ 0 (min(m, n) of them).
    pub singular_values: Vec<f64>,
    /// Right singular vectors V (n × n).
    pub v: Mat<f64>,
}

/// Full singular value decomposition of the real matrix `a`.
pub fn svd(a: MatRef<'_, f64>, what: &str) -> Result<Svd> {
    ensure_finite(a, what)?;
    let dec = a
        .svd()
        .map_err(|_| CoreError::NoConvergence { what: what.into() })?;
    let k = a.nrows().min(a.ncols());
    Ok(Svd {
        u: dec.U().to_owned(),
        singular_values: (0..k).map(|i| dec.S()[i]).collect(),
        v: dec.V().to_owned(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::frobenius_norm;
    use crate::linalg::test_util::{diff_norm, random_matrix};
    use approx::assert_relative_eq;

    /// U Σ Vᵀ reproduces A, and the singular values of diag(3, −2) are (3, 2).
    #[test]
    fn svd_reconstructs() {
        let a = random_matrix(5, 3, 11);
        let d = svd(a.as_ref(), "A").unwrap();
        let sigma = Mat::from_fn(5, 3, |i, j| if i == j { d.singular_values[i] } else { 0.0 });
        let back = &d.u * &sigma * d.v.transpose();
        assert!(diff_norm(back.as_ref(), a.as_ref()) < 1e-13);
        let g = Mat::from_fn(2, 2, |i, j| if i == j { [3.0, -2.0][i] } else { 0.0 });
        let s = svd(g.as_ref(), "diag").unwrap().singular_values;
        assert_relative_eq!(s[0], 3.0, epsilon = 1e-14);
        assert_relative_eq!(s[1], 2.0, epsilon = 1e-14);
        assert_relative_eq!(frobenius_norm(g.as_ref()), 13f64.sqrt(), epsilon = 1e-14);
    }
}

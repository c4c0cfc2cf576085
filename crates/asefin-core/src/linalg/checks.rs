//! Input checks shared by every decomposition: square shape, matching right-hand side rows,
//! finite entries, and the cheap singularity test on a triangular factor's diagonal (used by
//! [`super::Lu`] and [`super::least_squares`]).

use crate::{CoreError, Result, c64};
use faer::MatRef;

/// Checks that `a` is square; `what` names it in the error.
pub fn ensure_square<T>(a: MatRef<'_, T>, what: &str) -> Result<()> {
    if a.nrows() != a.ncols() {
        return Err(CoreError::DimensionMismatch {
            what: what.into(),
            expected: "a square matrix".into(),
            found: format!("{}x{}", a.nrows(), a.ncols()),
        });
    }
    Ok(())
}

/// Checks that every entry of `a` is finite; `what` names it in the error.
pub fn ensure_finite(a: MatRef<'_, f64>, what: &str) -> Result<()> {
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            if !a[(i, j)].is_finite() {
                return Err(CoreError::NonFinite { what: what.into() });
            }
        }
    }
    Ok(())
}

/// Checks that every entry of the complex matrix `a` is finite.
pub fn ensure_finite_complex(a: MatRef<'_, c64>, what: &str) -> Result<()> {
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            let z = a[(i, j)];
            if !(z.re.is_finite() && z.im.is_finite()) {
                return Err(CoreError::NonFinite { what: what.into() });
            }
        }
    }
    Ok(())
}

/// Cheap reciprocal-condition estimate from the diagonal of a triangular factor:
/// min |u_ii| / max |u_ii|. Exact for diagonal matrices, an upper bound in general.
pub(super) fn triangular_rcond<T, F: Fn(&T) -> f64>(u: MatRef<'_, T>, abs: F) -> f64 {
    let n = u.nrows().min(u.ncols());
    if n == 0 {
        return 1.0;
    }
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for i in 0..n {
        let d = abs(&u[(i, i)]);
        lo = lo.min(d);
        hi = hi.max(d);
    }
    if hi == 0.0 || !lo.is_finite() {
        0.0
    } else {
        lo / hi
    }
}

/// Threshold below which [`triangular_rcond`] declares a factor singular.
pub(super) fn singular_threshold(n: usize) -> f64 {
    f64::EPSILON * (n.max(1) as f64)
}

/// Checks that a right-hand side has as many rows as the matrix; `what` names the system.
pub(super) fn check_rows(a_rows: usize, b_rows: usize, what: &str) -> Result<()> {
    if a_rows != b_rows {
        return Err(CoreError::DimensionMismatch {
            what: format!("{what}: right-hand side rows"),
            expected: a_rows.to_string(),
            found: b_rows.to_string(),
        });
    }
    Ok(())
}

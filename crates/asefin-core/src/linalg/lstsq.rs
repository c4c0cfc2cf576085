//! Linear least squares min ‖A X − B‖₂ by column-pivoted Householder QR, real and complex
//! (the rational-function fits of the GAF, paper eqs 17–20).

use super::checks::{check_rows, singular_threshold, triangular_rcond};
use crate::{CoreError, Result, c64};
use faer::Mat;
use faer::MatRef;
use faer::linalg::solvers::{ColPivQr, SolveLstsq};

/// Solution of a linear least-squares problem min ‖A X − B‖₂.
#[derive(Debug, Clone)]
pub struct LeastSquares<T> {
    /// The minimizer X (ncols(A) × ncols(B)).
    pub solution: Mat<T>,
    /// Reciprocal condition estimate of A from the column-pivoted QR's R diagonal,
    /// min|r_ii|/max|r_ii| (1 = perfectly conditioned, below ~1e-12 = rank deficient).
    pub rcond: f64,
}

macro_rules! lstsq_impl {
    ($name:ident, $t:ty, $abs:expr) => {
        /// Solves min ‖A X − B‖₂ by column-pivoted Householder QR (A is m × n with m ≥ n).
        ///
        /// # Errors
        /// [`CoreError::DimensionMismatch`] when m < n or the row counts differ;
        /// [`CoreError::Singular`] when A is rank deficient to working precision.
        pub fn $name(a: MatRef<'_, $t>, b: MatRef<'_, $t>, what: &str) -> Result<LeastSquares<$t>> {
            if a.nrows() < a.ncols() {
                return Err(CoreError::DimensionMismatch {
                    what: format!(
                        "{what}: least squares needs at least as many equations as unknowns"
                    ),
                    expected: format!(">= {} rows", a.ncols()),
                    found: format!("{} rows", a.nrows()),
                });
            }
            check_rows(a.nrows(), b.nrows(), what)?;
            let qr: ColPivQr<$t> = a.col_piv_qr();
            let rcond = triangular_rcond(qr.R(), $abs);
            if rcond.is_nan() || rcond <= singular_threshold(a.nrows()) {
                return Err(CoreError::Singular {
                    what: what.into(),
                    rcond,
                });
            }
            let mut rhs = b.to_owned();
            qr.solve_lstsq_in_place(rhs.as_mut());
            let solution = rhs.subrows(0, a.ncols()).to_owned();
            Ok(LeastSquares { solution, rcond })
        }
    };
}
lstsq_impl!(least_squares, f64, |x: &f64| x.abs());
lstsq_impl!(complex_least_squares, c64, |x: &c64| x.norm());

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn least_squares_fits_a_line() {
        // y = 2 + 3x sampled exactly: the fit recovers it.
        let xs = [0.0, 1.0, 2.0, 3.0, 4.0];
        let a = Mat::from_fn(5, 2, |i, j| if j == 0 { 1.0 } else { xs[i] });
        let b = Mat::from_fn(5, 1, |i, _| 2.0 + 3.0 * xs[i]);
        let ls = least_squares(a.as_ref(), b.as_ref(), "line").unwrap();
        assert_relative_eq!(ls.solution[(0, 0)], 2.0, epsilon = 1e-12);
        assert_relative_eq!(ls.solution[(1, 0)], 3.0, epsilon = 1e-12);
        let under = Mat::<f64>::zeros(1, 2);
        assert!(least_squares(under.as_ref(), Mat::<f64>::zeros(1, 1).as_ref(), "x").is_err());
    }
}

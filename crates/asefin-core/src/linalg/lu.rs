//! LU factorization with partial pivoting (real [`Lu`], complex [`ComplexLu`]) and the
//! one-shot square solves [`solve`] and [`solve_complex`]: the solves of the AIC system
//! (paper eq 15) and of every shifted system in the state-space algebra.

use super::checks::{check_rows, ensure_square, singular_threshold, triangular_rcond};
use crate::{CoreError, Result, c64};
use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::{Mat, MatMut, MatRef};

/// LU factorization with partial pivoting of a square matrix, for repeated solves.
///
/// `Lu<f64>` is [`Lu`] (real), `Lu<c64>` is [`ComplexLu`].
#[derive(Debug)]
pub struct LuFactor<T> {
    lu: PartialPivLu<T>,
    rcond: f64,
}

/// Real LU factorization.
pub type Lu = LuFactor<f64>;
/// Complex LU factorization.
pub type ComplexLu = LuFactor<c64>;

macro_rules! lu_impl {
    ($t:ty, $abs:expr) => {
        impl LuFactor<$t> {
            /// Factors the square matrix `a`; `what` names it in errors.
            ///
            /// # Errors
            /// [`CoreError::DimensionMismatch`] for a non-square matrix, [`CoreError::Singular`]
            /// when a pivot vanishes relative to the largest one.
            pub fn factor(a: MatRef<'_, $t>, what: &str) -> Result<Self> {
                ensure_square(a, what)?;
                let lu = a.partial_piv_lu();
                let rcond = triangular_rcond(lu.U(), $abs);
                if rcond.is_nan() || rcond <= singular_threshold(a.nrows()) {
                    return Err(CoreError::Singular {
                        what: what.into(),
                        rcond,
                    });
                }
                Ok(Self { lu, rcond })
            }

            /// Solves A X = B for all columns of `b`.
            pub fn solve(&self, b: MatRef<'_, $t>) -> Mat<$t> {
                self.lu.solve(b)
            }

            /// Solves A X = B in place: `b` is overwritten with X.
            pub fn solve_in_place(&self, b: MatMut<'_, $t>) {
                self.lu.solve_in_place(b)
            }

            /// Order n of the factored matrix.
            pub fn dim(&self) -> usize {
                self.lu.U().nrows()
            }

            /// Cheap reciprocal condition estimate min|u_ii|/max|u_ii| of the U factor.
            pub fn rcond_estimate(&self) -> f64 {
                self.rcond
            }
        }
    };
}
lu_impl!(f64, |x: &f64| x.abs());
lu_impl!(c64, |x: &c64| x.norm());

/// Solves the real square system A X = B once (factor + solve).
pub fn solve(a: MatRef<'_, f64>, b: MatRef<'_, f64>, what: &str) -> Result<Mat<f64>> {
    check_rows(a.nrows(), b.nrows(), what)?;
    Ok(Lu::factor(a, what)?.solve(b))
}

/// Solves the complex square system A X = B once (factor + solve).
pub fn solve_complex(a: MatRef<'_, c64>, b: MatRef<'_, c64>, what: &str) -> Result<Mat<c64>> {
    check_rows(a.nrows(), b.nrows(), what)?;
    Ok(ComplexLu::factor(a, what)?.solve(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::test_util::{diff_norm, random_matrix};

    #[test]
    fn lu_solves_and_detects_singularity() {
        let a = random_matrix(6, 6, 1) + Mat::<f64>::identity(6, 6) * 3.0;
        let x = random_matrix(6, 2, 2);
        let b = &a * &x;
        let lu = Lu::factor(a.as_ref(), "A").unwrap();
        assert!(diff_norm(lu.solve(b.as_ref()).as_ref(), x.as_ref()) < 1e-12);
        let mut sing = a.clone();
        for j in 0..6 {
            sing[(5, j)] = sing[(4, j)];
        }
        let err = Lu::factor(sing.as_ref(), "test matrix").unwrap_err();
        assert!(matches!(err, CoreError::Singular { .. }));
        assert!(err.to_string().contains("test matrix"));
    }

    #[test]
    fn complex_lu_solves() {
        let n = 5;
        let ar = random_matrix(n, n, 3);
        let ai = random_matrix(n, n, 4);
        let a = Mat::from_fn(n, n, |i, j| {
            c64::new(ar[(i, j)] + if i == j { 4.0 } else { 0.0 }, ai[(i, j)])
        });
        let x = Mat::from_fn(n, 1, |i, _| c64::new(i as f64, 1.0));
        let b = &a * &x;
        let sol = solve_complex(a.as_ref(), b.as_ref(), "A").unwrap();
        for i in 0..n {
            assert!((sol[(i, 0)] - x[(i, 0)]).norm() < 1e-12);
        }
    }
}

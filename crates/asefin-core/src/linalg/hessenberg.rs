//! Orthogonal reduction to upper Hessenberg form A = Q H Qᵀ and the O(n²) shifted solves
//! (s I − H) x = b: the kernel of the frequency-response evaluator.

use super::checks::{ensure_finite, ensure_square};
use super::matrix::max_abs;
use crate::{CoreError, Result, c64};
use faer::{Mat, MatMut, MatRef};

/// Orthogonal reduction to upper Hessenberg form A = Q H Qᵀ (Householder reflections).
///
/// Once reduced, shifted systems (s I − A) x = b are solved in O(n²) each by
/// [`Hessenberg::solve_shifted`]: this is the kernel of the frequency-response evaluator
/// (Laub, "Efficient multivariable frequency response computations", IEEE TAC 26, 1981).
#[derive(Debug, Clone)]
pub struct Hessenberg {
    /// Upper Hessenberg H.
    pub h: Mat<f64>,
    /// Orthogonal Q with A = Q H Qᵀ.
    pub q: Mat<f64>,
    /// max |h_ij|, the scale of the singularity test of the shifted solves.
    h_max: f64,
}

impl Hessenberg {
    /// Reduces the square matrix `a`.
    pub fn reduce(a: MatRef<'_, f64>) -> Result<Self> {
        ensure_square(a, "state matrix")?;
        ensure_finite(a, "state matrix")?;
        let n = a.nrows();
        let mut h = a.to_owned();
        let mut q = Mat::<f64>::identity(n, n);
        let mut v = vec![0.0; n];
        for k in 0..n.saturating_sub(2) {
            // Householder vector annihilating h[k+2.., k].
            let alpha_sq: f64 = (k + 1..n).map(|i| h[(i, k)] * h[(i, k)]).sum();
            let alpha = alpha_sq.sqrt();
            if alpha == 0.0 {
                continue;
            }
            let x0 = h[(k + 1, k)];
            let sign = if x0 >= 0.0 { 1.0 } else { -1.0 };
            for i in 0..n {
                v[i] = 0.0;
            }
            v[k + 1] = x0 + sign * alpha;
            for i in k + 2..n {
                v[i] = h[(i, k)];
            }
            let vnorm_sq: f64 = (k + 1..n).map(|i| v[i] * v[i]).sum();
            if vnorm_sq == 0.0 {
                continue;
            }
            let tau = 2.0 / vnorm_sq;
            // H ← P H with P = I − τ v vᵀ
            for j in 0..n {
                let s: f64 = (k + 1..n).map(|i| v[i] * h[(i, j)]).sum::<f64>() * tau;
                for i in k + 1..n {
                    h[(i, j)] -= s * v[i];
                }
            }
            // H ← H P, Q ← Q P
            for i in 0..n {
                let s: f64 = (k + 1..n).map(|j| h[(i, j)] * v[j]).sum::<f64>() * tau;
                for j in k + 1..n {
                    h[(i, j)] -= s * v[j];
                }
                let s: f64 = (k + 1..n).map(|j| q[(i, j)] * v[j]).sum::<f64>() * tau;
                for j in k + 1..n {
                    q[(i, j)] -= s * v[j];
                }
            }
            for i in k + 2..n {
                h[(i, k)] = 0.0;
            }
        }
        let h_max = max_abs(h.as_ref());
        Ok(Self { h, q, h_max })
    }

    /// Order n.
    pub fn dim(&self) -> usize {
        self.h.nrows()
    }

    /// Overwrites the columns of `rhs` (n × m, already in the Hessenberg basis, i.e. Qᵀ b)
    /// with x = (s I − H)⁻¹ rhs. `work` is scratch (resized if needed) so a frequency sweep
    /// allocates nothing per frequency.
    ///
    /// Gaussian elimination with partial pivoting restricted to the one sub-diagonal (the
    /// larger of |re| + |im|, as LAPACK's complex pivoting): O(n²) per call plus O(n·m) per
    /// right-hand side. The matrix is held row by row in `work`, so each elimination step
    /// runs over contiguous memory, and only its Hessenberg part is written.
    ///
    /// # Errors
    /// [`CoreError::Singular`] when s is an eigenvalue of H to working precision.
    pub fn solve_shifted(
        &self,
        s: c64,
        mut rhs: MatMut<'_, c64>,
        work: &mut Vec<c64>,
    ) -> Result<()> {
        let n = self.dim();
        if rhs.nrows() != n {
            return Err(CoreError::DimensionMismatch {
                what: "shifted Hessenberg solve right-hand side".into(),
                expected: format!("{n} rows"),
                found: format!("{} rows", rhs.nrows()),
            });
        }
        // Rows of s I − H (row-major, n × n), then one column of the right-hand side.
        work.resize(n * n + n, c64::new(0.0, 0.0));
        let (a, x) = work.split_at_mut(n * n);
        let m = rhs.ncols();
        let scale = self.h_max.max(s.norm()).max(1.0);
        for i in 0..n {
            // Row i of a Hessenberg matrix starts at column i − 1; the elimination never
            // reads left of the sub-diagonal.
            for j in i.saturating_sub(1)..n {
                a[i * n + j] = c64::new(-self.h[(i, j)], 0.0);
            }
            a[i * n + i] += s;
        }
        let cabs1 = |z: c64| z.re.abs() + z.im.abs();
        for k in 0..n {
            let (upper, lower) = a.split_at_mut((k + 1) * n);
            let row_k = &mut upper[k * n..];
            if k + 1 < n && cabs1(lower[k]) > cabs1(row_k[k]) {
                row_k[k..].swap_with_slice(&mut lower[k..n]);
                for c in 0..m {
                    let t = rhs[(k, c)];
                    rhs[(k, c)] = rhs[(k + 1, c)];
                    rhs[(k + 1, c)] = t;
                }
            }
            let pivot = row_k[k];
            if pivot.norm() <= f64::EPSILON * scale {
                return Err(CoreError::Singular {
                    what: format!("sI − A at s = {s}"),
                    rcond: pivot.norm() / scale,
                });
            }
            if k + 1 < n {
                let f = lower[k] / pivot;
                if f != c64::new(0.0, 0.0) {
                    for (l, &u) in lower[k..n].iter_mut().zip(&row_k[k..]) {
                        *l -= f * u;
                    }
                    for c in 0..m {
                        let t = rhs[(k, c)];
                        rhs[(k + 1, c)] -= f * t;
                    }
                }
            }
        }
        for c in 0..m {
            for (i, xi) in x.iter_mut().enumerate() {
                *xi = rhs[(i, c)];
            }
            for k in (0..n).rev() {
                let row = &a[k * n..(k + 1) * n];
                let mut acc = x[k];
                for (r, xj) in row[k + 1..].iter().zip(&x[k + 1..]) {
                    acc -= *r * *xj;
                }
                x[k] = acc / row[k];
            }
            for (i, xi) in x.iter().enumerate() {
                rhs[(i, c)] = *xi;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::test_util::{diff_norm, random_matrix};
    use crate::linalg::{solve_complex, to_complex};
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(32))]
        /// Q H Qᵀ reproduces A, H is Hessenberg, and the shifted solve (its scratch reused from a
        /// solve at another shift) equals a dense LU solve.
        #[test]
        fn hessenberg_reduction_and_shifted_solve(n in 1usize..12, seed in 0u64..1000, w in 0.1f64..50.0) {
            let a = random_matrix(n, n, seed);
            let hess = Hessenberg::reduce(a.as_ref()).unwrap();
            let back = &hess.q * &hess.h * hess.q.transpose();
            prop_assert!(diff_norm(back.as_ref(), a.as_ref()) < 1e-12);
            for j in 0..n { for i in j + 2..n { prop_assert!(hess.h[(i, j)] == 0.0); } }
            let s = c64::new(0.3, w);
            let b = Mat::from_fn(n, 2, |i, c| c64::new(1.0 + i as f64, c as f64));
            let shifted = Mat::from_fn(n, n, |i, j| {
                (if i == j { s } else { c64::new(0.0, 0.0) }) - c64::new(a[(i, j)], 0.0)
            });
            let direct = solve_complex(shifted.as_ref(), b.as_ref(), "sI-A").unwrap();
            let qt = to_complex(hess.q.transpose());
            let mut rhs = &qt * &b;
            // The scratch of an earlier solve at another shift, stale entries and all.
            let mut work = Vec::new();
            let mut other = rhs.clone();
            hess.solve_shifted(c64::new(-1.7, 2.0 * w), other.as_mut(), &mut work).unwrap();
            hess.solve_shifted(s, rhs.as_mut(), &mut work).unwrap();
            let x = to_complex(hess.q.as_ref()) * &rhs;
            for c in 0..2 { for i in 0..n {
                prop_assert!((x[(i, c)] - direct[(i, c)]).norm() < 1e-10 * (1.0 + direct[(i, c)].norm()));
            }}
        }
    }
}

//! Power-of-2 diagonal balancing T⁻¹ A T (Parlett & Reinsch), on any square storage through
//! [`SquareEntries`]: faer matrices and the row-major buffers of the small eigenvalue solver.

use faer::Mat;

/// Read/write access to the entries of a square matrix, whatever its storage: lets
/// [`balance_in_place`] serve faer matrices and the row-major buffers of the small eigenvalue
/// solver with one implementation.
pub trait SquareEntries {
    /// Order n.
    fn order(&self) -> usize;
    /// Entry (i, j).
    fn entry(&self, i: usize, j: usize) -> f64;
    /// Mutable entry (i, j).
    fn entry_mut(&mut self, i: usize, j: usize) -> &mut f64;
}

impl SquareEntries for Mat<f64> {
    fn order(&self) -> usize {
        self.nrows()
    }
    fn entry(&self, i: usize, j: usize) -> f64 {
        self[(i, j)]
    }
    fn entry_mut(&mut self, i: usize, j: usize) -> &mut f64 {
        &mut self[(i, j)]
    }
}

/// Diagonal balancing (Parlett & Reinsch, "Balancing a matrix for calculation of eigenvalues
/// and eigenvectors", Numer. Math. 13, 1969, in the 2-norm form of LAPACK ≥ 3.5 `dgebal`,
/// without permutations): A is overwritten with T⁻¹ A T, T = diag(returned scales), each scale
/// a power of 2 (so the similarity is exact in floating point), making the row and column
/// 2-norms of every state comparable. Aeroelastic state matrices mix entries of order ω² (10⁶)
/// with identity blocks; balancing keeps eigenvalues and shifted solves accurate to ~1e-13
/// relative there. Rows or columns with a non-finite norm are left alone.
///
/// # Example
/// ```
/// use asefin_core::{Mat, linalg};
/// let mut a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-1.0e6, -10.0]][i][j]);
/// let t = linalg::balance(&mut a);
/// assert_eq!(a[(1, 0)] * a[(0, 1)], -1.0e6); // a similarity: the product is kept
/// assert!(t.iter().all(|s| s.log2().fract() == 0.0)); // powers of 2
/// ```
pub fn balance(a: &mut Mat<f64>) -> Vec<f64> {
    balance_in_place(a)
}

/// [`balance`] on any [`SquareEntries`] storage; returns the scales T.
pub fn balance_in_place<A: SquareEntries + ?Sized>(a: &mut A) -> Vec<f64> {
    /// Factors of 2 tried per state and sweep (the exponent range of f64 is ±1074).
    const MAX_DOUBLINGS: usize = 2200;
    let n = a.order();
    let mut scale = vec![1.0; n];
    let mut converged = false;
    let mut sweeps = 0;
    while !converged && sweeps < 100 {
        converged = true;
        sweeps += 1;
        for i in 0..n {
            let mut c = (0..n).map(|j| a.entry(j, i).powi(2)).sum::<f64>().sqrt();
            let mut r = (0..n).map(|j| a.entry(i, j).powi(2)).sum::<f64>().sqrt();
            if !(c + r).is_finite() || c == 0.0 || r == 0.0 {
                continue;
            }
            let total = c + r;
            let mut f: f64 = 1.0;
            let mut doublings = 0;
            while c < r / 2.0 && doublings < MAX_DOUBLINGS {
                f *= 2.0;
                c *= 2.0;
                r /= 2.0;
                doublings += 1;
            }
            while c / 2.0 >= r && doublings < MAX_DOUBLINGS {
                f /= 2.0;
                c /= 2.0;
                r *= 2.0;
                doublings += 1;
            }
            if c + r >= 0.95 * total || !f.is_normal() {
                continue;
            }
            converged = false;
            scale[i] *= f;
            for j in 0..n {
                *a.entry_mut(i, j) /= f;
                *a.entry_mut(j, i) *= f;
            }
        }
    }
    scale
}

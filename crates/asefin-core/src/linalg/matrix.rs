//! Entry-wise helpers on dense matrices: largest absolute entry, relative asymmetry,
//! Frobenius norm, and the real → complex conversion.

use crate::c64;
use faer::{Mat, MatRef};

/// Largest absolute entry of `a` (0 for an empty matrix).
pub fn max_abs(a: MatRef<'_, f64>) -> f64 {
    let mut m = 0.0_f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max(a[(i, j)].abs());
        }
    }
    m
}

/// Largest |a_ij − a_ji| relative to the largest |a_ij| (0 for a symmetric matrix).
pub fn asymmetry(a: MatRef<'_, f64>) -> f64 {
    let scale = max_abs(a);
    if scale == 0.0 {
        return 0.0;
    }
    let n = a.nrows().min(a.ncols());
    let mut m = 0.0_f64;
    for j in 0..n {
        for i in 0..j {
            m = m.max((a[(i, j)] - a[(j, i)]).abs());
        }
    }
    m / scale
}

/// Real matrix → complex matrix with zero imaginary part.
pub fn to_complex(a: MatRef<'_, f64>) -> Mat<c64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| c64::new(a[(i, j)], 0.0))
}

/// Frobenius norm ‖A‖_F.
pub fn frobenius_norm(a: MatRef<'_, f64>) -> f64 {
    let mut s = 0.0;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            s += a[(i, j)] * a[(i, j)];
        }
    }
    s.sqrt()
}

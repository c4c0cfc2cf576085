//! Small fixed-size geometry on nalgebra, and the conversions between nalgebra and faer.
//!
//! Element-level work (node coordinates, 12×12 element matrices, Jacobians) uses nalgebra's
//! stack-allocated types; problem-sized matrices use faer. Both are column-major, so a dense
//! nalgebra matrix is viewed by faer without a copy ([`dmatrix_view`]).

use crate::{CoreError, Result, c64};
use faer::{Mat, MatRef};

pub use nalgebra::{DMatrix, Matrix3, SMatrix, SVector, Vector2, Vector3};

/// A point or vector in the model axes (x aft, y spanwise root → tip, z up) \[m\].
pub type Point3 = Vector3<f64>;

/// Views a dense nalgebra matrix as a faer matrix (no copy: both are column-major).
pub fn dmatrix_view(m: &DMatrix<f64>) -> MatRef<'_, f64> {
    MatRef::from_column_major_slice(m.as_slice(), m.nrows(), m.ncols())
}

/// Copies a faer matrix into a dense nalgebra matrix.
pub fn to_dmatrix(m: MatRef<'_, f64>) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

/// Copies a fixed-size nalgebra matrix into a faer matrix.
pub fn smatrix_to_mat<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Mat<f64> {
    Mat::from_fn(R, C, |i, j| m[(i, j)])
}

/// Row-major nested vectors (the JSON layout of asefin's files) from a real matrix.
pub fn to_rows(m: MatRef<'_, f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A real matrix from row-major nested vectors; every row must have the same length.
///
/// # Errors
/// [`CoreError::DimensionMismatch`] for ragged rows, [`CoreError::NonFinite`] for NaN/∞.
pub fn from_rows(rows: &[Vec<f64>], what: &str) -> Result<Mat<f64>> {
    let ncols = rows.first().map_or(0, Vec::len);
    check_ragged(rows.iter().map(Vec::len), ncols, what)?;
    if rows.iter().flatten().any(|x| !x.is_finite()) {
        return Err(CoreError::NonFinite { what: what.into() });
    }
    Ok(Mat::from_fn(rows.len(), ncols, |i, j| rows[i][j]))
}

/// Row-major nested `[re, im]` pairs from a complex matrix.
pub fn complex_to_rows(m: MatRef<'_, c64>) -> Vec<Vec<[f64; 2]>> {
    (0..m.nrows())
        .map(|i| {
            (0..m.ncols())
                .map(|j| [m[(i, j)].re, m[(i, j)].im])
                .collect()
        })
        .collect()
}

/// A complex matrix from row-major nested `[re, im]` pairs.
pub fn complex_from_rows(rows: &[Vec<[f64; 2]>], what: &str) -> Result<Mat<c64>> {
    let ncols = rows.first().map_or(0, Vec::len);
    check_ragged(rows.iter().map(Vec::len), ncols, what)?;
    if rows.iter().flatten().flatten().any(|x| !x.is_finite()) {
        return Err(CoreError::NonFinite { what: what.into() });
    }
    Ok(Mat::from_fn(rows.len(), ncols, |i, j| {
        c64::new(rows[i][j][0], rows[i][j][1])
    }))
}

fn check_ragged(lengths: impl Iterator<Item = usize>, ncols: usize, what: &str) -> Result<()> {
    for (i, len) in lengths.enumerate() {
        if len != ncols {
            return Err(CoreError::DimensionMismatch {
                what: format!("{what}: row {i}"),
                expected: format!("{ncols} columns"),
                found: format!("{len} columns"),
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nalgebra_faer_round_trip_without_copy() {
        let m = DMatrix::from_fn(3, 2, |i, j| (i * 10 + j) as f64);
        let v = dmatrix_view(&m);
        assert_eq!(v[(2, 1)], 21.0);
        assert_eq!(to_dmatrix(v), m);
        let s = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 3.0, 4.0);
        assert_eq!(smatrix_to_mat(&s)[(0, 1)], 2.0);
    }

    #[test]
    fn rows_round_trip_and_ragged_error() {
        let m = Mat::from_fn(2, 3, |i, j| (i + 2 * j) as f64);
        assert_eq!(from_rows(&to_rows(m.as_ref()), "m").unwrap(), m);
        let err = from_rows(&[vec![1.0, 2.0], vec![3.0]], "mass").unwrap_err();
        assert!(err.to_string().contains("mass: row 1"));
        let c = Mat::from_fn(2, 2, |i, j| c64::new(i as f64, j as f64));
        assert_eq!(
            complex_from_rows(&complex_to_rows(c.as_ref()), "q").unwrap(),
            c
        );
        assert!(from_rows(&[vec![f64::NAN]], "k").is_err());
    }
}

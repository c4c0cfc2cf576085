//! Eigenvalues (and, through faer, eigenvectors) of general real matrices: isolation of the
//! structurally decoupled states, then asefin's own small-matrix QR ([`super::small`]) up to
//! [`SMALL_EIGENVALUE_LIMIT`] coupled states, faer's solver above. The stability analysis of
//! every flight point (eigenvalues of the state matrix of eq 24) comes through here.

use super::small::{SMALL_EIGENVALUE_LIMIT, eigenvalues_row_major};
use crate::linalg::checks::{ensure_finite, ensure_square};
use crate::{CoreError, Result, c64};
use faer::{Mat, MatRef};

/// Eigenvalues and right eigenvectors of a general real matrix.
#[derive(Debug, Clone)]
pub struct Eigen {
    /// Eigenvalues λ_i (complex-conjugate pairs adjacent), in faer's order.
    pub eigenvalues: Vec<c64>,
    /// Right eigenvectors as columns (unit 2-norm), A v_i = λ_i v_i.
    pub eigenvectors: Mat<c64>,
}

/// Eigenvalues and right eigenvectors of the general real square matrix `a`.
pub fn eigen(a: MatRef<'_, f64>, what: &str) -> Result<Eigen> {
    ensure_square(a, what)?;
    ensure_finite(a, what)?;
    let evd = a
        .eigen()
        .map_err(|_| CoreError::NoConvergence { what: what.into() })?;
    let n = a.nrows();
    let eigenvalues = (0..n).map(|i| evd.S()[i]).collect();
    Ok(Eigen {
        eigenvalues,
        eigenvectors: evd.U().to_owned(),
    })
}

/// Eigenvalues of the general real square matrix `a` (no particular order).
///
/// States that are structurally decoupled are isolated first, by permutation, as in the first
/// phase of LAPACK's balancing (`xGEBAL`): an index j whose row or column has no off-diagonal
/// non-zero inside the remaining set gives the eigenvalue a_jj exactly (the matrix is block
/// triangular under a permutation) and is removed. (The hinge-held Karpel state space of the
/// fin has N such hinge-moment lag states.) The coupled rest, up to
/// [`SMALL_EIGENVALUE_LIMIT`] states (the aeroelastic and closed-loop models of a fin, solved
/// thousands of times in a sweep), takes asefin's own balanced Hessenberg–Francis QR (module
/// docs of `linalg::eigen::small`), larger ones faer's solver.
///
/// # Errors
/// A non-square or non-finite `a`, or a QR iteration that does not converge.
///
/// # Example
/// ```
/// use asefin_core::{Mat, linalg};
/// // Undamped oscillator at 3 rad/s: ẍ = −9x.
/// let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-9.0, 0.0]][i][j]);
/// let l = linalg::eigenvalues(a.as_ref(), "oscillator").unwrap();
/// assert!(l.iter().all(|l| l.re.abs() < 1e-14 && (l.im.abs() - 3.0).abs() < 1e-14));
/// ```
pub fn eigenvalues(a: MatRef<'_, f64>, what: &str) -> Result<Vec<c64>> {
    ensure_square(a, what)?;
    ensure_finite(a, what)?;
    let (mut out, active) = isolate_decoupled_states(a);
    let m = active.len();
    if m == 0 {
        return Ok(out);
    }
    if m <= SMALL_EIGENVALUE_LIMIT {
        let mut h: Vec<f64> = (0..m * m)
            .map(|k| a[(active[k / m], active[k % m])])
            .collect();
        let coupled = eigenvalues_row_major(&mut h, m)
            .ok_or_else(|| CoreError::NoConvergence { what: what.into() })?;
        out.extend(coupled);
        return Ok(out);
    }
    let coupled = if m == a.nrows() {
        a.eigenvalues()
    } else {
        Mat::from_fn(m, m, |r, c| a[(active[r], active[c])]).eigenvalues()
    }
    .map_err(|_| CoreError::NoConvergence { what: what.into() })?;
    out.extend(coupled);
    Ok(out)
}

/// The eigenvalues of the structurally decoupled states of `a` (see [`eigenvalues`]), in
/// isolation order, and the indices of the coupled rest.
fn isolate_decoupled_states(a: MatRef<'_, f64>) -> (Vec<c64>, Vec<usize>) {
    let n = a.nrows();
    let mut active: Vec<usize> = (0..n).collect();
    let mut isolated = Vec::new();
    while let Some(p) = active.iter().position(|&j| {
        let column_empty = active.iter().all(|&i| i == j || a[(i, j)] == 0.0);
        column_empty || active.iter().all(|&i| i == j || a[(j, i)] == 0.0)
    }) {
        let j = active.remove(p);
        isolated.push(c64::new(a[(j, j)], 0.0));
    }
    (isolated, active)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::to_complex;
    use approx::assert_relative_eq;

    #[test]
    fn general_eigen_of_rotation_generator() {
        // [[0, 1], [-4, 0]] has eigenvalues ±2i.
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-4.0, 0.0]][i][j]);
        let mut ev = eigenvalues(a.as_ref(), "A").unwrap();
        ev.sort_by(|x, y| x.im.total_cmp(&y.im));
        assert_relative_eq!(ev[0].im, -2.0, epsilon = 1e-12);
        assert_relative_eq!(ev[1].im, 2.0, epsilon = 1e-12);
        let e = eigen(a.as_ref(), "A").unwrap();
        let ac = to_complex(a.as_ref());
        let av = &ac * &e.eigenvectors;
        for j in 0..2 {
            for i in 0..2 {
                assert!((av[(i, j)] - e.eigenvectors[(i, j)] * e.eigenvalues[j]).norm() < 1e-12);
            }
        }
    }
}

//! The spectral abscissa — the per-point kernel of stability sweeps.
//!
//! The eigenvalues come from [`asefin_core::linalg::eigenvalues`], which isolates structurally
//! decoupled states by permutation before the dense solver (for the hinge-held Karpel state
//! space the N hinge-moment lag states feed nothing back, so a 34-state reference-fin model is
//! solved as a 30-state one).

use crate::error::Result;
use asefin_core::{MatRef, linalg};

/// Spectral abscissa max Re λ(A) [1/s]: negative ⇔ asymptotically stable.
///
/// # Errors
/// A non-square or non-finite matrix, or no convergence of the eigen-solver; an empty matrix
/// gives −∞.
pub fn spectral_abscissa(a: MatRef<'_, f64>) -> Result<f64> {
    Ok(linalg::eigenvalues(a, "state matrix")?
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use asefin_core::Mat;

    /// Source: a block-triangular matrix [[−1, 5], [0, −2]] has eigenvalues −1, −2 exactly;
    /// an undamped oscillator has abscissa 0, a damped one −ζω.
    #[test]
    fn abscissa_of_known_spectra() {
        let a = Mat::from_fn(2, 2, |i, j| [[-1.0, 5.0], [0.0, -2.0]][i][j]);
        assert_eq!(spectral_abscissa(a.as_ref()).unwrap(), -1.0);
        let (w, z) = (30.0f64, 0.05);
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-w * w, -2.0 * z * w]][i][j]);
        assert!((spectral_abscissa(a.as_ref()).unwrap() + z * w).abs() < 1e-12);
        assert_eq!(
            spectral_abscissa(Mat::<f64>::zeros(0, 0).as_ref()).unwrap(),
            f64::NEG_INFINITY
        );
    }
}

//! The matrix exponential e^A (scaling and squaring, Padé 13) and the hold-augmented
//! exponential that discretizes a linear system exactly over one step (zero- and first-order
//! hold): the one discretization of asefin.

use super::checks::{check_rows, ensure_finite, ensure_square};
use super::lu::solve;
use crate::Result;
use faer::{Mat, MatRef};

/// Matrix exponential e^A by scaling and squaring with a degree-13 Padé approximant
/// (Higham, "The scaling and squaring method for the matrix exponential revisited",
/// SIAM J. Matrix Anal. Appl. 26, 2005, Algorithm 2.3 with the degree-13 branch).
pub fn expm(a: MatRef<'_, f64>) -> Result<Mat<f64>> {
    ensure_square(a, "matrix exponential argument")?;
    ensure_finite(a, "matrix exponential argument")?;
    let n = a.nrows();
    // Padé(13) coefficients b_0..b_13.
    const B: [f64; 14] = [
        64_764_752_532_480_000.0,
        32_382_376_266_240_000.0,
        7_771_770_303_897_600.0,
        1_187_353_796_428_800.0,
        129_060_195_264_000.0,
        10_559_470_521_600.0,
        670_442_572_800.0,
        33_522_128_640.0,
        1_323_241_920.0,
        40_840_800.0,
        960_960.0,
        16_380.0,
        182.0,
        1.0,
    ];
    const THETA_13: f64 = 5.371_920_351_148_152;
    let norm1 = (0..n)
        .map(|j| (0..n).map(|i| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0_f64, f64::max);
    let squarings = if norm1 > THETA_13 {
        (norm1 / THETA_13).log2().ceil() as i32
    } else {
        0
    };
    let scale = 2f64.powi(-squarings);
    let a1 = Mat::from_fn(n, n, |i, j| a[(i, j)] * scale);
    let ident = Mat::<f64>::identity(n, n);
    let a2 = &a1 * &a1;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let u_inner = &a6 * (&a6 * B[13] + &a4 * B[11] + &a2 * B[9])
        + &a6 * B[7]
        + &a4 * B[5]
        + &a2 * B[3]
        + &ident * B[1];
    let u = &a1 * u_inner;
    let v = &a6 * (&a6 * B[12] + &a4 * B[10] + &a2 * B[8])
        + &a6 * B[6]
        + &a4 * B[4]
        + &a2 * B[2]
        + &ident * B[0];
    let p = &v + &u;
    let q = &v - &u;
    let mut r = solve(q.as_ref(), p.as_ref(), "Padé denominator of expm")?;
    for _ in 0..squarings {
        r = &r * &r;
    }
    Ok(r)
}

/// The exponential of the hold-augmented generator (Van Loan, "Computing integrals involving
/// the matrix exponential", IEEE TAC 23, 1978):
///
/// exp(τ·[[A, F, 0], [0, 0, I], [0, 0, 0]]) = [[Φ, Γ₀, Γ₁], [0, I, τI], [0, 0, I]],
///
/// with Φ = e^{Aτ}, Γ₀ = ∫₀^τ e^{As} ds F and Γ₁ = ∫₀^τ e^{As}(τ − s) ds F. Over one step of
/// length τ, x(τ) = Φ x(0) + Γ₀ u(0) + Γ₁ u̇ for an input u affine in time: Γ₀ alone is the
/// zero-order hold, Γ₀ and Γ₁ together the first-order (ramp) hold. The result is the
/// (n + 2r) × (n + 2r) exponential (n = order of A, r = columns of F); the blocks are read from
/// it. This is the one discretization of asefin (linear simulation, exact step responses).
pub fn hold_exponential(a: MatRef<'_, f64>, f: MatRef<'_, f64>, tau: f64) -> Result<Mat<f64>> {
    ensure_square(a, "state matrix of the hold exponential")?;
    check_rows(a.nrows(), f.nrows(), "input matrix of the hold exponential")?;
    let n = a.nrows();
    let r = f.ncols();
    let size = n + 2 * r;
    let g = Mat::from_fn(size, size, |i, j| {
        if i < n && j < n {
            a[(i, j)] * tau
        } else if i < n && j < n + r {
            f[(i, j - n)] * tau
        } else if i >= n && i < n + r && j == i + r {
            tau
        } else {
            0.0
        }
    });
    expm(g.as_ref())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn expm_of_rotation_and_diagonal() {
        let t = 0.7;
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, t], [-t, 0.0]][i][j]);
        let e = expm(a.as_ref()).unwrap();
        assert_relative_eq!(e[(0, 0)], t.cos(), epsilon = 1e-14);
        assert_relative_eq!(e[(0, 1)], t.sin(), epsilon = 1e-14);
        // Large norm forces squaring.
        let d = Mat::from_fn(2, 2, |i, j| if i == j { [-50.0, 3.0][i] } else { 0.0 });
        let e = expm(d.as_ref()).unwrap();
        assert_relative_eq!(e[(0, 0)], (-50f64).exp(), max_relative = 1e-12);
        assert_relative_eq!(e[(1, 1)], 3f64.exp(), max_relative = 1e-13);
    }

    /// Scalar case ẋ = a x + u: Φ = e^{aτ}, Γ₀ = (e^{aτ} − 1)/a, Γ₁ = (e^{aτ} − 1 − aτ)/a².
    #[test]
    fn hold_exponential_of_a_scalar_system() {
        let (a, tau) = (-3.0_f64, 0.2_f64);
        let e = hold_exponential(
            Mat::from_fn(1, 1, |_, _| a).as_ref(),
            Mat::from_fn(1, 1, |_, _| 1.0).as_ref(),
            tau,
        )
        .unwrap();
        let ea = (a * tau).exp();
        assert_relative_eq!(e[(0, 0)], ea, max_relative = 1e-14);
        assert_relative_eq!(e[(0, 1)], (ea - 1.0) / a, max_relative = 1e-13);
        assert_relative_eq!(
            e[(0, 2)],
            (ea - 1.0 - a * tau) / (a * a),
            max_relative = 1e-12
        );
        assert_relative_eq!(e[(1, 2)], tau, max_relative = 1e-14);
    }
}

//! Eigenvalues (no eigenvectors) of small dense real matrices: diagonal balancing, Householder
//! reduction to upper Hessenberg form and the implicit double-shift (Francis) QR iteration.
//!
//! This is the path [`crate::linalg::eigenvalues`] takes for matrices up to
//! [`SMALL_EIGENVALUE_LIMIT`] states. It exists for flight-condition sweeps, where one sweep
//! solves thousands of 20–60-state eigenproblems and the cost of a general-purpose (blocked,
//! eigenvector-capable) solver's set-up dominates; larger matrices go to faer.
//!
//! Algorithm (Golub & Van Loan, *Matrix Computations*, 4th ed., §7.4–7.5; Parlett & Reinsch
//! 1969 for the balancing):
//! 1. scale A by a power of 2 when its largest entry is outside 1e±100, and balance it with
//!    power-of-2 diagonal scalings ([`crate::linalg::balance`]), exact similarities;
//! 2. reduce to upper Hessenberg H = QᵀAQ by n − 2 Householder reflections (Q not formed);
//! 3. Francis double-shift QR sweeps on the active window [lo, hi] of H, the shifts being the
//!    eigenvalues of its trailing 2 × 2 block (an ad hoc "exceptional" shift after 10 and 20
//!    sweeps without deflation, as LAPACK's `xLAHQR`); a subdiagonal entry is set to zero when
//!    |h_{k,k−1}| ≤ ε(|h_{k−1,k−1}| + |h_{k,k}|) (a local test, which keeps the small
//!    eigenvalues of graded matrices accurate; a test against ε‖H‖ does not); the first column
//!    of the double-shift polynomial is evaluated in factored form, as EISPACK's `hqr`, so that
//!    clustered eigenvalues do not stall the iteration; 1 × 1 and 2 × 2 blocks that split off give
//!    the eigenvalues. Only the window is updated (no Schur vectors are wanted), so a sweep on
//!    an m-row window costs O(m²).
//!
//! Storage is a row-major `Vec<f64>` (one allocation per call).

use crate::c64;

/// Largest order solved here; larger matrices go to faer. Measured on random dense matrices
/// (`benches/eigenvalues.rs`, docs/validation/01-claims.md §1.3): 2.3–3.8× faster than faer's eigenvalues
/// from n = 10 to 96; the
/// limit keeps large problems on faer's blocked algorithms.
pub const SMALL_EIGENVALUE_LIMIT: usize = 96;

/// Sweeps allowed per eigenvalue before giving up (LAPACK uses 30).
const MAX_SWEEPS_PER_EIGENVALUE: usize = 40;

/// Eigenvalues of the row-major n × n matrix `h` (overwritten), in the order they deflate;
/// `None` when the QR iteration does not converge.
pub(crate) fn eigenvalues_row_major(h: &mut [f64], n: usize) -> Option<Vec<c64>> {
    debug_assert_eq!(h.len(), n * n);
    // Entries far from 1 overflow or underflow in the shifts and 2 × 2 blocks: scale by an
    // exact power of 2 first (as LAPACK's `xGEEV`), undo on the eigenvalues.
    let largest = h.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let factor = if largest > 0.0 && !(1e-100..=1e100).contains(&largest) {
        2f64.powi(-(largest.log2().round() as i32))
    } else {
        1.0
    };
    if factor != 1.0 {
        h.iter_mut().for_each(|x| *x *= factor);
    }
    crate::linalg::balance_in_place(&mut RowMajor { data: h, n });
    hessenberg_row_major(h, n);
    francis_qr(h, n).map(|v| v.into_iter().map(|l| l / factor).collect())
}

/// A row-major square matrix, as [`crate::linalg::balance_in_place`] sees it.
struct RowMajor<'a> {
    data: &'a mut [f64],
    n: usize,
}

impl crate::linalg::SquareEntries for RowMajor<'_> {
    fn order(&self) -> usize {
        self.n
    }
    fn entry(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.n + j]
    }
    fn entry_mut(&mut self, i: usize, j: usize) -> &mut f64 {
        &mut self.data[i * self.n + j]
    }
}

/// Householder reduction of a row-major matrix to upper Hessenberg form, in place; the
/// entries below the first subdiagonal are set to zero.
fn hessenberg_row_major(h: &mut [f64], n: usize) {
    if n < 3 {
        return;
    }
    let mut v = vec![0.0; n];
    let mut w = vec![0.0; n];
    for k in 0..n - 2 {
        // Reflector P = I − τ v vᵀ (v[0] = 1) mapping h[k+1.., k] to (β, 0, …, 0).
        let m = n - k - 1;
        let scale: f64 = (0..m).map(|i| h[(k + 1 + i) * n + k].abs()).sum();
        if scale == 0.0 {
            continue;
        }
        let mut sigma = 0.0;
        for i in 0..m {
            v[i] = h[(k + 1 + i) * n + k] / scale;
            sigma += v[i] * v[i];
        }
        let x0 = v[0];
        let norm = sigma.sqrt();
        let beta = if x0 >= 0.0 { -norm } else { norm };
        let tau = (beta - x0) / beta;
        let inv = 1.0 / (x0 - beta);
        v[0] = 1.0;
        for vi in v.iter_mut().take(m).skip(1) {
            *vi *= inv;
        }
        // Left: rows k+1.., columns k+1.. (column k is set explicitly below).
        w[..n].fill(0.0);
        for i in 0..m {
            let row = (k + 1 + i) * n;
            let vi = v[i];
            for j in k + 1..n {
                w[j] += vi * h[row + j];
            }
        }
        for i in 0..m {
            let row = (k + 1 + i) * n;
            let t = tau * v[i];
            for j in k + 1..n {
                h[row + j] -= t * w[j];
            }
        }
        h[(k + 1) * n + k] = beta * scale;
        for i in 1..m {
            h[(k + 1 + i) * n + k] = 0.0;
        }
        // Right: all rows, columns k+1...
        let v = &v[..m];
        for r in 0..n {
            let row = &mut h[r * n + k + 1..(r + 1) * n];
            let t = tau * dot(row, v);
            for (x, vi) in row.iter_mut().zip(v) {
                *x -= t * vi;
            }
        }
    }
}

/// x · y with four partial sums (lets the compiler vectorize the reduction).
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (xc, xr) = x.split_at(x.len() - x.len() % 4);
    let (yc, yr) = y.split_at(xc.len());
    for (a, b) in xc.chunks_exact(4).zip(yc.chunks_exact(4)) {
        for l in 0..4 {
            acc[l] += a[l] * b[l];
        }
    }
    let tail: f64 = xr.iter().zip(yr).map(|(a, b)| a * b).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Eigenvalues of the 2 × 2 block [[a, b], [c, d]].
fn block_eigenvalues(a: f64, b: f64, c: f64, d: f64) -> [c64; 2] {
    let p = 0.5 * (a - d);
    let disc = p * p + b * c;
    if disc >= 0.0 {
        let r = disc.sqrt();
        let z = if p >= 0.0 { p + r } else { p - r };
        let l1 = d + z;
        let l2 = if z != 0.0 { d - b * c / z } else { d };
        [c64::new(l1, 0.0), c64::new(l2, 0.0)]
    } else {
        let m = 0.5 * (a + d);
        let im = (-disc).sqrt();
        [c64::new(m, im), c64::new(m, -im)]
    }
}

/// The Householder reflector P = I − τ u uᵀ, u = (1, u1, u2), with P (x, y, z)ᵀ = (β, 0, 0)ᵀ;
/// `None` when (x, y, z) = 0.
fn reflector3(x: f64, y: f64, z: f64) -> Option<(f64, f64, f64, f64)> {
    let scale = x.abs() + y.abs() + z.abs();
    if scale == 0.0 {
        return None;
    }
    let (xs, ys, zs) = (x / scale, y / scale, z / scale);
    let norm = (xs * xs + ys * ys + zs * zs).sqrt();
    let beta = if xs >= 0.0 { -norm } else { norm };
    let tau = (beta - xs) / beta;
    let inv = 1.0 / (xs - beta);
    Some((tau, ys * inv, zs * inv, beta * scale))
}

/// Francis double-shift QR on an upper Hessenberg row-major matrix (eigenvalues only).
fn francis_qr(h: &mut [f64], n: usize) -> Option<Vec<c64>> {
    let mut out = Vec::with_capacity(n);
    if n == 0 {
        return Some(out);
    }
    let at = |i: usize, j: usize| i * n + j;
    // Below this a subdiagonal entry is negligible whatever its neighbours (LAPACK's SMLNUM).
    let tiny = f64::MIN_POSITIVE * (n as f64 / f64::EPSILON);
    let eps = f64::EPSILON;
    let mut hi = n - 1;
    let mut sweeps_here = 0;
    let mut sweeps_total = 0;
    loop {
        // Deflation: the lowest l with h[k, k−1] ≠ 0 for l < k ≤ hi.
        let mut lo = hi;
        while lo > 0 {
            let local = h[at(lo - 1, lo - 1)].abs() + h[at(lo, lo)].abs();
            let sub = h[at(lo, lo - 1)].abs();
            if sub <= eps * local || sub <= tiny {
                h[at(lo, lo - 1)] = 0.0;
                break;
            }
            lo -= 1;
        }
        if lo == hi {
            out.push(c64::new(h[at(hi, hi)], 0.0));
            sweeps_here = 0;
            if hi == 0 {
                return Some(out);
            }
            hi -= 1;
            continue;
        }
        if lo + 1 == hi {
            out.extend(block_eigenvalues(
                h[at(lo, lo)],
                h[at(lo, hi)],
                h[at(hi, lo)],
                h[at(hi, hi)],
            ));
            sweeps_here = 0;
            if lo == 0 {
                return Some(out);
            }
            hi = lo - 1;
            continue;
        }
        sweeps_here += 1;
        sweeps_total += 1;
        if sweeps_total > MAX_SWEEPS_PER_EIGENVALUE * n {
            return None;
        }
        // Shifts: the eigenvalues σ₁, σ₂ of the trailing 2 × 2 block [[a, b], [c, d]] (every
        // 10th sweep without deflation an ad hoc block, as LAPACK's `xLAHQR`).
        let (a, b, c, d) = if sweeps_here % 10 == 0 {
            let s = h[at(hi, hi - 1)].abs() + h[at(hi - 1, hi - 2)].abs();
            let a = 0.75 * s + h[at(hi, hi)];
            (a, -0.4375 * s, s, a)
        } else {
            (
                h[at(hi - 1, hi - 1)],
                h[at(hi - 1, hi)],
                h[at(hi, hi - 1)],
                h[at(hi, hi)],
            )
        };
        // First column of (H − σ₁)(H − σ₂) in the window, in the factored form
        // (h₀₀ − a)(h₀₀ − d) − bc + h₀₁h₁₀ (scaled by s): the expanded form
        // h₀₀² + h₀₁h₁₀ − (σ₁ + σ₂)h₀₀ + σ₁σ₂ cancels completely when the shifts are close to
        // h₀₀ (clustered eigenvalues) and the sweep becomes a random rotation.
        let (h00, h01) = (h[at(lo, lo)], h[at(lo, lo + 1)]);
        let (h10, h11) = (h[at(lo + 1, lo)], h[at(lo + 1, lo + 1)]);
        let h21 = h[at(lo + 2, lo + 1)];
        let (ra, rd) = (h00 - a, h00 - d);
        let scale = ra.abs() + rd.abs() + h10.abs(); // > 0: h₁₀ was not deflated
        let h10s = h10 / scale;
        let mut x = ra * (rd / scale) - b * (c / scale) + h01 * h10s;
        let mut y = h10s * (ra + (h11 - d));
        let mut z = h10s * h21;
        for k in lo..hi - 1 {
            let Some((tau, u1, u2, beta)) = reflector3(x, y, z) else {
                // Nothing to chase at this position; continue from the next column.
                x = h[at(k + 1, k)];
                y = h[at(k + 2, k)];
                z = if k + 3 <= hi { h[at(k + 3, k)] } else { 0.0 };
                continue;
            };
            // Left: rows k..k+2, columns from max(k−1, lo) to hi.
            let first = if k > lo { k - 1 } else { lo };
            {
                let (r0, rest) = h[k * n..(k + 3) * n].split_at_mut(n);
                let (r1, r2) = rest.split_at_mut(n);
                let cols = first..=hi;
                for ((a0, a1), a2) in r0[cols.clone()]
                    .iter_mut()
                    .zip(r1[cols.clone()].iter_mut())
                    .zip(r2[cols].iter_mut())
                {
                    let t = tau * (*a0 + u1 * *a1 + u2 * *a2);
                    *a0 -= t;
                    *a1 -= t * u1;
                    *a2 -= t * u2;
                }
            }
            if k > lo {
                h[at(k, k - 1)] = beta;
                h[at(k + 1, k - 1)] = 0.0;
                h[at(k + 2, k - 1)] = 0.0;
            }
            // Right: columns k..k+2, rows lo to min(k+3, hi).
            let last = (k + 3).min(hi);
            for i in lo..=last {
                let c = &mut h[i * n + k..i * n + k + 3];
                let t = tau * (c[0] + u1 * c[1] + u2 * c[2]);
                c[0] -= t;
                c[1] -= t * u1;
                c[2] -= t * u2;
            }
            x = h[at(k + 1, k)];
            y = h[at(k + 2, k)];
            z = if k + 3 <= hi { h[at(k + 3, k)] } else { 0.0 };
        }
        // Last step: a 2-vector reflector on rows/columns hi−1, hi.
        let k = hi - 1;
        if let Some((tau, u1, _, beta)) = reflector3(x, y, 0.0) {
            for j in (k - 1)..=hi {
                let s = h[at(k, j)] + u1 * h[at(k + 1, j)];
                let t = tau * s;
                h[at(k, j)] -= t;
                h[at(k + 1, j)] -= t * u1;
            }
            h[at(k, k - 1)] = beta;
            h[at(k + 1, k - 1)] = 0.0;
            for i in lo..=hi {
                let s = h[at(i, k)] + u1 * h[at(i, k + 1)];
                let t = tau * s;
                h[at(i, k)] -= t;
                h[at(i, k + 1)] -= t * u1;
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::Mat;
    use proptest::prelude::*;

    fn solve(a: &Mat<f64>) -> Vec<c64> {
        let n = a.nrows();
        let mut h: Vec<f64> = (0..n * n).map(|k| a[(k / n, k % n)]).collect();
        eigenvalues_row_major(&mut h, n).unwrap()
    }

    /// Largest distance from an expected eigenvalue to its partner in `got` (greedy matching
    /// of multisets).
    fn mismatch(got: &[c64], expected: &[c64]) -> f64 {
        assert_eq!(got.len(), expected.len());
        let mut free: Vec<c64> = got.to_vec();
        let mut worst: f64 = 0.0;
        for e in expected {
            let (k, d) = free
                .iter()
                .enumerate()
                .map(|(k, g)| (k, (g - e).norm()))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .unwrap();
            worst = worst.max(d);
            free.swap_remove(k);
        }
        worst
    }

    /// Q D Qᵀ with Q a product of three Householder reflections from `seeds`, D block diagonal
    /// with the given real eigenvalues and complex pairs (re ± i im) — a normal matrix with a
    /// known, perfectly conditioned spectrum.
    fn similar_to_blocks(
        reals: &[f64],
        pairs: &[(f64, f64)],
        seeds: &[f64],
    ) -> (Mat<f64>, Vec<c64>) {
        let n = reals.len() + 2 * pairs.len();
        let mut d = Mat::<f64>::zeros(n, n);
        let mut expected = Vec::new();
        for (k, &r) in reals.iter().enumerate() {
            d[(k, k)] = r;
            expected.push(c64::new(r, 0.0));
        }
        for (p, &(re, im)) in pairs.iter().enumerate() {
            let k = reals.len() + 2 * p;
            d[(k, k)] = re;
            d[(k + 1, k + 1)] = re;
            d[(k, k + 1)] = im;
            d[(k + 1, k)] = -im;
            expected.push(c64::new(re, im));
            expected.push(c64::new(re, -im));
        }
        let mut a = d;
        for r in 0..3 {
            let v: Vec<f64> = (0..n)
                .map(|i| seeds[(r * n + i) % seeds.len()] + 0.1 * i as f64)
                .collect();
            let vv: f64 = v.iter().map(|x| x * x).sum();
            let p = Mat::from_fn(n, n, |i, j| {
                f64::from(u8::from(i == j)) - 2.0 * v[i] * v[j] / vv
            });
            a = &p * &a * &p;
        }
        (a, expected)
    }

    #[test]
    fn known_spectrum_of_a_rotated_block_matrix() {
        let seeds = [0.3, -1.2, 0.7, 2.0, -0.4, 1.1, -0.9, 0.25];
        let (a, expected) = similar_to_blocks(
            &[-3.0, 0.5, 7.0, -0.001],
            &[(-2.0, 50.0), (-0.5, 1.0), (0.1, 300.0)],
            &seeds,
        );
        let err = mismatch(&solve(&a), &expected);
        assert!(err < 1e-12 * 300.0, "{err:e}");
    }

    #[test]
    fn aeroelastic_scaling_is_resolved_by_balancing() {
        // Lightly damped modes at 100 and 1000 rad/s in first-order form: entries 1e6 next to
        // identity blocks, as in the fin's state matrices.
        let (w1, w2, z) = (100.0f64, 1000.0f64, 0.01);
        let mut a = Mat::<f64>::zeros(4, 4);
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        a[(2, 0)] = -w1 * w1;
        a[(2, 2)] = -2.0 * z * w1;
        a[(3, 1)] = -w2 * w2;
        a[(3, 3)] = -2.0 * z * w2;
        a[(2, 1)] = 5.0e3; // a little coupling
        let got = solve(&a);
        let reference = Mat::<f64>::eigenvalues(&a).unwrap();
        assert!(mismatch(&got, &reference) < 1e-9 * w2, "{got:?}");
    }

    #[test]
    fn special_matrices() {
        // Empty, 1 × 1, zero, identity, already triangular, a pure rotation.
        assert!(solve(&Mat::<f64>::zeros(0, 0)).is_empty());
        assert_eq!(
            solve(&Mat::from_fn(1, 1, |_, _| -4.0)),
            vec![c64::new(-4.0, 0.0)]
        );
        let zero = solve(&Mat::<f64>::zeros(5, 5));
        assert!(zero.iter().all(|l| l.norm() == 0.0));
        let identity = solve(&Mat::<f64>::identity(6, 6));
        assert!(
            identity
                .iter()
                .all(|l| (l - c64::new(1.0, 0.0)).norm() < 1e-15)
        );
        let upper = Mat::from_fn(
            5,
            5,
            |i, j| if j >= i { (i + 2 * j + 1) as f64 } else { 0.0 },
        );
        let expected: Vec<c64> = (0..5).map(|i| c64::new((3 * i + 1) as f64, 0.0)).collect();
        assert!(mismatch(&solve(&upper), &expected) < 1e-13);
        let rotation = Mat::from_fn(2, 2, |i, j| [[0.0, -2.0], [2.0, 0.0]][i][j]);
        let expected = [c64::new(0.0, 2.0), c64::new(0.0, -2.0)];
        assert!(mismatch(&solve(&rotation), &expected) < 1e-15);
        // A nilpotent Jordan block: eigenvalue 0 (8-fold), computed to about ε^(1/8).
        let jordan = Mat::from_fn(8, 8, |i, j| f64::from(u8::from(j == i + 1)));
        assert!(solve(&jordan).iter().all(|l| l.norm() < 1e-1));
    }

    #[test]
    fn a_multiple_eigenvalue_hit_by_the_shifts_does_not_stall() {
        // 3·I plus a rank-≤17 integer pattern: eigenvalue 3 with multiplicity ≥ n − 17. With
        // the expanded first column of the double-shift polynomial the iteration stalled here
        // (subdiagonals of 2e-15 next to diagonal entries of 3 never shrank). Reference: faer.
        for n in [40, 60, 90] {
            let a = Mat::from_fn(n, n, |i, j| {
                ((i * 7 + j * 13) % 17) as f64 - 8.0 + if i == j { 3.0 } else { 0.0 }
            });
            let reference = Mat::<f64>::eigenvalues(&a).unwrap();
            assert!(mismatch(&solve(&a), &reference) < 1e-6, "n = {n}");
        }
    }

    #[test]
    fn clustered_eigenvalues_converge() {
        // 3·I plus a 1e-12 perturbation: the shifts sit on h₀₀ and the expanded first column
        // of the double-shift polynomial cancelled to noise (the iteration returned None for
        // every n tried before the factored form).
        for n in [4, 6, 10, 20, 40, 96] {
            let a = Mat::from_fn(n, n, |i, j| {
                3.0 * f64::from(u8::from(i == j)) + 1e-12 * (1.0 + (i * n + j) as f64).sin()
            });
            let got = solve(&a);
            assert!(
                got.iter().all(|l| (l - c64::new(3.0, 0.0)).norm() < 1e-9),
                "n = {n}"
            );
        }
    }

    #[test]
    fn small_eigenvalues_of_a_graded_matrix_keep_their_relative_accuracy() {
        // a_ij = u_ij·g^(i+j), u_ij pseudo-random in [0.5, 1): eigenvalues from 1 down to 1e-36,
        // each well conditioned relative to itself. A deflation test against ε‖H‖ made the
        // smallest ones wrong by orders of magnitude. Reference: the four smallest eigenvalues
        // computed with mpmath at 100 digits (numpy/LAPACK agree to 1e-13 relative).
        let (n, g) = (10, 1e-2_f64);
        let u = |i: usize, j: usize| {
            let x = (i as f64 * 12.9898 + j as f64 * 78.233).sin() * 43758.5453;
            0.5 + 0.5 * (x - x.floor())
        };
        let a = Mat::from_fn(n, n, |i, j| u(i, j) * g.powi((i + j) as i32));
        let mut got = solve(&a);
        got.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
        let reference = [
            -2.142_347_378_763_264e-36,
            9.411_438_172_403_375e-34,
            -1.606_494_507_567_614e-28,
            -5.968_526_722_037_598e-25,
        ];
        for (x, y) in got.iter().zip(reference) {
            assert!(
                (x - c64::new(y, 0.0)).norm() <= 1e-8 * y.abs(),
                "{x} vs {y:e}"
            );
        }
    }

    #[test]
    fn extreme_magnitudes_are_scaled_away() {
        // Entries of 1e±200 overflow or underflow the shifts without the power-of-2 scaling.
        let base = Mat::from_fn(8, 8, |i, j| (1.0 + (5 * i + 3 * j) as f64).cos());
        let reference = Mat::<f64>::eigenvalues(&base).unwrap();
        for scale in [1e-200, 1e200] {
            let a = Mat::from_fn(8, 8, |i, j| scale * base[(i, j)]);
            let got: Vec<c64> = solve(&a).into_iter().map(|l| l / scale).collect();
            assert!(mismatch(&got, &reference) < 1e-12, "scale {scale:e}");
        }
    }

    #[test]
    fn balancing_terminates_on_overflowing_norms() {
        let mut a = Mat::from_fn(3, 3, |i, j| {
            [[1.0, 1.0, 1.0], [1e308, 1.0, 2.0], [1e308, 3.0, 1.0]][i][j]
        });
        let scales = crate::linalg::balance(&mut a);
        assert!(scales.iter().all(|s| s.is_finite() && *s > 0.0));
    }

    /// Source: a block-triangular matrix [[−1, 5], [0, −2]] has eigenvalues −1, −2 exactly,
    /// both found by isolation (no QR).
    #[test]
    fn triangular_is_fully_isolated() {
        let a = Mat::from_fn(2, 2, |i, j| [[-1.0, 5.0], [0.0, -2.0]][i][j]);
        let mut e = crate::linalg::eigenvalues(a.as_ref(), "a").unwrap();
        e.sort_by(|x, y| x.re.total_cmp(&y.re));
        assert_eq!(e, vec![c64::new(-2.0, 0.0), c64::new(-1.0, 0.0)]);
    }

    /// Both paths of `linalg::eigenvalues` at the limit: n = 96 (own QR) and 97 (faer), on the
    /// same kind of random matrix; each against faer directly and the trace.
    #[test]
    fn both_sides_of_the_size_limit() {
        for n in [SMALL_EIGENVALUE_LIMIT, SMALL_EIGENVALUE_LIMIT + 1] {
            let a = Mat::from_fn(n, n, |i, j| {
                let x = (i as f64 * 12.9898 + j as f64 * 78.233).sin() * 43758.5453;
                x - x.floor() - 0.5
            });
            let got = crate::linalg::eigenvalues(a.as_ref(), "a").unwrap();
            let reference = Mat::<f64>::eigenvalues(&a).unwrap();
            assert!(mismatch(&got, &reference) < 1e-9 * n as f64, "n = {n}");
            let trace: f64 = (0..n).map(|i| a[(i, i)]).sum();
            let sum: c64 = got.iter().sum();
            assert!((sum.re - trace).abs() < 1e-10 * n as f64 && sum.im.abs() < 1e-10 * n as f64);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Property: the spectrum equals faer's (an independent implementation) on random
        /// dense matrices of order 1–24, as multisets, and its sum equals the trace.
        #[test]
        fn agrees_with_faer_and_the_trace(
            n in 1usize..24,
            entries in proptest::collection::vec(-10.0f64..10.0, 24 * 24),
        ) {
            let a = Mat::from_fn(n, n, |i, j| entries[i * 24 + j]);
            let got = solve(&a);
            let reference = Mat::<f64>::eigenvalues(&a).unwrap();
            let scale = 1.0 + (0..n).map(|i| (0..n).map(|j| a[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max);
            prop_assert!(mismatch(&got, &reference) < 1e-8 * scale);
            let trace: f64 = (0..n).map(|i| a[(i, i)]).sum();
            let sum: c64 = got.iter().sum();
            prop_assert!((sum.re - trace).abs() < 1e-10 * scale && sum.im.abs() < 1e-10 * scale);
        }

        /// Property: isolating decoupled states in `linalg::eigenvalues` does not change the
        /// spectrum (truth: faer on the whole matrix), for random matrices with random empty
        /// rows and columns.
        #[test]
        fn isolation_preserves_spectrum(
            entries in proptest::collection::vec(-3.0f64..3.0, 64),
            empty_cols in proptest::collection::vec(0usize..8, 0..3),
            empty_rows in proptest::collection::vec(0usize..8, 0..3),
        ) {
            let mut a = Mat::from_fn(8, 8, |i, j| entries[i * 8 + j]);
            for &j in &empty_cols { for i in 0..8 { if i != j { a[(i, j)] = 0.0; } } }
            for &i in &empty_rows { for j in 0..8 { if i != j { a[(i, j)] = 0.0; } } }
            let got = crate::linalg::eigenvalues(a.as_ref(), "a").unwrap();
            let reference = Mat::<f64>::eigenvalues(&a).unwrap();
            prop_assert!(mismatch(&got, &reference) < 1e-8 * 25.0);
        }
    }
}

//! Exact propagation of ẋ = A x + F w(t) with w affine in time over a step τ:
//! x(τ) = Φ(τ) x₀ + Γ₀(τ) w₀ + Γ₁(τ) ẇ, obtained from one matrix exponential of the
//! augmented generator (Van Loan, "Computing integrals involving the matrix exponential",
//! IEEE TAC 23, 1978):
//!
//! ```text
//!        ⎡A  F  0⎤        ⎡Φ  Γ₀  Γ₁⎤      Φ  = e^{Aτ}
//! exp( τ ⎢0  0  I⎥ )  =   ⎢0  I   τI⎥      Γ₀ = ∫₀^τ e^{A(τ−s)} F ds
//!        ⎣0  0  0⎦        ⎣0  0   I ⎦      Γ₁ = ∫₀^τ e^{A(τ−s)} F s ds
//! ```
//!
//! With ẇ = 0 this is the zero-order-hold discretization; with ẇ = (w_{k+1} − w_k)/τ the
//! first-order hold. A [`Ladder`] holds these propagators for τ_k = h/2^k, k = 0..K, built from
//! one exponential at the finest level and K squarings (exp(2Gτ) = exp(Gτ)²): any duration is
//! then a sum of dyadic pieces plus a Taylor remainder shorter than h/2^K.

use crate::error::Result;
use asefin_core::{Mat, MatRef, linalg};

/// Column-major dense matrix for allocation-free matrix–vector products in stepping loops
/// (the matrices are small, ≤ ~100, and fit in cache; a plain column AXPY loop vectorizes).
#[derive(Debug, Clone)]
pub(crate) struct Dense {
    /// Number of rows.
    pub rows: usize,
    data: Vec<f64>,
}

impl Dense {
    /// Copies columns `col0 .. col0 + ncols` of the first `rows` rows of `m`.
    pub fn from_block(m: MatRef<'_, f64>, rows: usize, col0: usize, ncols: usize) -> Self {
        let mut data = Vec::with_capacity(rows * ncols);
        for j in col0..col0 + ncols {
            for i in 0..rows {
                data.push(m[(i, j)]);
            }
        }
        Self { rows, data }
    }

    /// Copies all of `m`.
    pub fn from_mat(m: MatRef<'_, f64>) -> Self {
        Self::from_block(m, m.nrows(), 0, m.ncols())
    }

    /// y += M\[:, col0 .. col0 + x.len()\] x, four columns per pass (y is loaded and stored
    /// once per four columns); all-zero groups of x are skipped.
    #[inline]
    pub fn mul_add_cols(&self, col0: usize, x: &[f64], y: &mut [f64]) {
        let r = self.rows;
        let y = &mut y[..r];
        let mut groups = x.chunks_exact(4);
        let mut j = col0;
        for g in &mut groups {
            if g.iter().any(|&v| v != 0.0) {
                let block = &self.data[j * r..(j + 4) * r];
                let (c0, rest) = block.split_at(r);
                let (c1, rest) = rest.split_at(r);
                let (c2, c3) = rest.split_at(r);
                let (x0, x1, x2, x3) = (g[0], g[1], g[2], g[3]);
                for ((((yi, a0), a1), a2), a3) in y.iter_mut().zip(c0).zip(c1).zip(c2).zip(c3) {
                    *yi += a0 * x0 + a1 * x1 + a2 * x2 + a3 * x3;
                }
            }
            j += 4;
        }
        for &xj in groups.remainder() {
            if xj != 0.0 {
                let col = &self.data[j * r..(j + 1) * r];
                for (yi, &a) in y.iter_mut().zip(col) {
                    *yi += a * xj;
                }
            }
            j += 1;
        }
    }
}

/// The augmented exponential exp(τ [\[A, F, 0\], \[0, 0, I\], \[0, 0, 0\]]) (size n + 2r):
/// asefin-core's [`linalg::hold_exponential`].
pub(crate) fn augmented_exponential(
    a: MatRef<'_, f64>,
    f: MatRef<'_, f64>,
    tau: f64,
) -> Result<Mat<f64>> {
    Ok(linalg::hold_exponential(a, f, tau)?)
}

/// Highest Taylor order tried before a Taylor step is split in halves.
pub(crate) const MAX_SERIES_ORDER: usize = 40;

/// Taylor coefficients d_j = x^{(j)}(0) of the trajectory of one regime from (x, w, ẇ):
/// d₀ = x, d₁ = A x + F w, d₂ = A d₁ + F ẇ, d_j = A d_{j−1} (j ≥ 3; w is affine in time).
#[derive(Debug, Clone)]
pub(crate) struct Series {
    n: usize,
    /// Number of coefficients in use (order + 1).
    pub len: usize,
    terms: Vec<f64>,
}

impl Series {
    /// Room for the coefficients of an n-state trajectory.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            len: 0,
            terms: vec![0.0; (MAX_SERIES_ORDER + 1) * n],
        }
    }

    /// Coefficient d_j.
    pub fn term(&self, j: usize) -> &[f64] {
        &self.terms[j * self.n..(j + 1) * self.n]
    }

    /// x(s) = Σ_j s^j/j! d_j into `out`.
    pub fn eval(&self, s: f64, out: &mut [f64]) {
        out.fill(0.0);
        let mut c = 1.0;
        for j in 0..self.len {
            for (o, d) in out.iter_mut().zip(self.term(j)) {
                *o += c * d;
            }
            c *= s / (j + 1) as f64;
        }
    }
}

/// Propagators \[Φ Γ₀ Γ₁\] (n × (n + 2r)) of one linear regime for τ_k = h/2^k, k = 0..=K, plus
/// A and F themselves for the Taylor series inside the finest bracket.
///
/// Level 0 is one scaling-and-squaring exponential of Gh; levels 1..K come from the
/// exponential at h/2^K squared K − 1 times (K is small, 8 by default, so the squaring
/// amplifies rounding by at most 2^K ε ≈ 6e-14).
#[derive(Debug, Clone)]
pub(crate) struct Ladder {
    /// State dimension n.
    pub n: usize,
    /// Forcing dimension r.
    pub r: usize,
    /// τ_k = h/2^k \[s\].
    pub taus: Vec<f64>,
    /// \[Φ(τ_k) Γ₀(τ_k) Γ₁(τ_k)\].
    pub levels: Vec<Dense>,
    /// The regime's A.
    pub a: Dense,
    /// The regime's F.
    pub f: Dense,
    /// Relative truncation tolerance of the Taylor series.
    pub series_tolerance: f64,
}

impl Ladder {
    /// Builds the ladder with `levels` + 1 entries for base step `h` \[s\].
    pub fn new(
        a: MatRef<'_, f64>,
        f: MatRef<'_, f64>,
        h: f64,
        levels: usize,
        series_tolerance: f64,
    ) -> Result<Self> {
        let n = a.nrows();
        let r = f.ncols();
        let taus: Vec<f64> = (0..=levels).map(|k| h / 2f64.powi(k as i32)).collect();
        let top = augmented_exponential(a, f, h)?;
        let mut fine = Vec::with_capacity(levels);
        if levels > 0 {
            let mut e = augmented_exponential(a, f, taus[levels])?;
            fine.push(Dense::from_block(e.as_ref(), n, 0, n + 2 * r));
            for _ in 1..levels {
                e = &e * &e;
                fine.push(Dense::from_block(e.as_ref(), n, 0, n + 2 * r));
            }
        }
        fine.push(Dense::from_block(top.as_ref(), n, 0, n + 2 * r));
        fine.reverse();
        Ok(Self {
            n,
            r,
            taus,
            levels: fine,
            a: Dense::from_mat(a),
            f: Dense::from_mat(f),
            series_tolerance,
        })
    }

    /// x_out = Φ_k x + Γ₀_k w + Γ₁_k v (v = ẇ).
    #[inline]
    pub fn step(&self, level: usize, x: &[f64], w: &[f64], v: &[f64], x_out: &mut [f64]) {
        let m = &self.levels[level];
        x_out.fill(0.0);
        m.mul_add_cols(0, x, x_out);
        m.mul_add_cols(self.n, w, x_out);
        m.mul_add_cols(self.n + self.r, v, x_out);
    }

    /// Fills `series` with the Taylor coefficients at (x, w, v) until the terms
    /// s_max^j/j!·‖d_j‖∞ fall below `series_tolerance` × the state scale twice in a row;
    /// false when that needs more than [`MAX_SERIES_ORDER`] terms (split the step).
    pub fn series(&self, x: &[f64], w: &[f64], v: &[f64], s_max: f64, series: &mut Series) -> bool {
        let n = self.n;
        let norm = |d: &[f64]| d.iter().fold(0.0_f64, |m, &e| m.max(e.abs()));
        series.terms[..n].copy_from_slice(x);
        let scale = norm(x);
        let mut c = 1.0;
        let mut small_run = 0;
        let mut peak = scale;
        for j in 1..=MAX_SERIES_ORDER {
            let (done, rest) = series.terms.split_at_mut(j * n);
            let prev = &done[(j - 1) * n..];
            let cur = &mut rest[..n];
            cur.fill(0.0);
            self.a.mul_add_cols(0, prev, cur);
            match j {
                1 => self.f.mul_add_cols(0, w, cur),
                2 => self.f.mul_add_cols(0, v, cur),
                _ => {}
            }
            c *= s_max / j as f64;
            let size = c * norm(cur);
            peak = peak.max(size);
            series.len = j + 1;
            if size <= self.series_tolerance * peak || size == 0.0 && j >= 3 {
                small_run += 1;
                if small_run >= 2 && j >= 3 {
                    return true;
                }
            } else {
                small_run = 0;
            }
        }
        false
    }

    /// Advances (x, w) by `s` with Taylor series, halving the pieces until each converges.
    pub fn taylor_advance(
        &self,
        x: &mut [f64],
        w: &mut [f64],
        v: &[f64],
        s: f64,
        tmp: &mut [f64],
        series: &mut Series,
    ) {
        let mut rem = s;
        let mut piece = s;
        let mut halvings = 0;
        while rem > 0.0 {
            piece = piece.min(rem);
            if self.series(x, w, v, piece, series) || halvings >= 60 {
                series.eval(piece, tmp);
                x.copy_from_slice(tmp);
                for (wi, vi) in w.iter_mut().zip(v) {
                    *wi += piece * vi;
                }
                rem -= piece;
            } else {
                piece *= 0.5;
                halvings += 1;
            }
        }
    }

    /// Advances (x, w) by an arbitrary `duration` ≤ h: dyadic levels for the binary digits of
    /// duration/h, the Taylor series for the remainder below h/2^K. `tmp` needs n entries.
    pub fn advance(
        &self,
        x: &mut [f64],
        w: &mut [f64],
        v: &[f64],
        duration: f64,
        tmp: &mut [f64],
        series: &mut Series,
    ) {
        let mut rem = duration;
        let finest = *self.taus.last().unwrap_or(&duration);
        for (k, &tau) in self.taus.iter().enumerate() {
            if tau <= rem * (1.0 + 1e-12) {
                self.step(k, x, w, v, tmp);
                x.copy_from_slice(tmp);
                for (wi, vi) in w.iter_mut().zip(v) {
                    *wi += tau * vi;
                }
                rem -= tau;
                if rem <= finest * 1e-12 {
                    return;
                }
            }
        }
        if rem > 0.0 {
            self.taylor_advance(x, w, v, rem, tmp, series);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: closed forms for the double integrator ẍ = w: Φ = [\[1, τ\], \[0, 1\]],
    /// Γ₀ = \[τ²/2, τ\], Γ₁ = \[τ³/6, τ²/2\] (∫ e^{A(τ−s)} F s ds).
    #[test]
    fn augmented_exponential_of_double_integrator() {
        let a = Mat::from_fn(2, 2, |i, j| if i == 0 && j == 1 { 1.0 } else { 0.0 });
        let f = Mat::from_fn(2, 1, |i, _| if i == 1 { 1.0 } else { 0.0 });
        let tau = 0.3;
        let e = augmented_exponential(a.as_ref(), f.as_ref(), tau).unwrap();
        let expect = [
            [1.0, tau, tau * tau / 2.0, tau.powi(3) / 6.0],
            [0.0, 1.0, tau, tau * tau / 2.0],
        ];
        for i in 0..2 {
            for j in 0..4 {
                assert!(
                    (e[(i, j)] - expect[i][j]).abs() < 1e-14,
                    "({i},{j}) {}",
                    e[(i, j)]
                );
            }
        }
        // Ladder: advancing by 0.7 h in pieces equals the closed form at 0.7 h.
        let lad = Ladder::new(a.as_ref(), f.as_ref(), 1.0, 8, 1e-16).unwrap();
        let (mut x, mut w, v) = (vec![0.5, -1.0], vec![2.0], vec![3.0]);
        let (mut tmp, mut series) = (vec![0.0; 2], Series::new(2));
        let d = 0.7_f64;
        lad.advance(&mut x, &mut w, &v, d, &mut tmp, &mut series);
        // x'' = 2 + 3 t: x = 0.5 − t + t² + t³/2, x' = −1 + 2t + 1.5 t².
        let xe = 0.5 - d + d * d + d.powi(3) / 2.0;
        let ve = -1.0 + 2.0 * d + 1.5 * d * d;
        assert!(
            (x[0] - xe).abs() < 1e-12 && (x[1] - ve).abs() < 1e-12,
            "{x:?}"
        );
        assert!((w[0] - (2.0 + 3.0 * d)).abs() < 1e-14);
    }
}

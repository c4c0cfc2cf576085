//! Test support (also linked into the example and the benchmark): synthetic GAF tables and
//! Theodorsen's function sampled for fitting; Bessel functions, Theodorsen's function and the
//! pseudo-random numbers come from the shared `asefin-testing` crate.
#![allow(dead_code, unused_imports, clippy::unwrap_used)]

use asefin_core::{Mat, c64};

pub use asefin_testing::random::Lcg;
pub use asefin_testing::{j0, j1, jones, theodorsen, y0, y1};

/// k = 0 plus `m` reduced frequencies spaced geometrically over [0.01, 2].
pub fn grid(m: usize) -> Vec<f64> {
    let mut k = vec![0.0];
    k.extend((0..m).map(|l| 0.01 * 200f64.powf(l as f64 / (m - 1) as f64)));
    k
}

/// Fit samples of Theodorsen's function: k = 0, 0.01, 0.02, 0.05, 0.10, …, 2.00 (43 values).
pub fn theodorsen_fit_k() -> Vec<f64> {
    let mut k = vec![0.0, 0.01, 0.02];
    k.extend((1..=40).map(|l| 0.05 * l as f64));
    k
}

/// C(k) at the reduced frequencies `k` as a table of 1 × 1 matrices.
pub fn theodorsen_table(k: &[f64]) -> Vec<Mat<c64>> {
    k.iter()
        .map(|&k| Mat::from_fn(1, 1, |_, _| theodorsen(k)))
        .collect()
}

/// Largest pointwise relative error |Ĉ − C|/|C| of `model` against Theodorsen's C(k) over
/// k = 0, 0.001, …, 2, and the k where it occurs.
pub fn max_relative_error(model: impl Fn(f64) -> c64) -> (f64, f64) {
    (0..=2000)
        .map(|l| {
            let k = 0.001 * l as f64;
            let c = theodorsen(k);
            ((model(k) - c).norm() / c.norm(), k)
        })
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

/// Q(i·k) of Roger's form with the given coefficients A_0 … A_{N+2} and lag roots.
pub fn roger_table(k: &[f64], coefficients: &[Mat<f64>], lags: &[f64]) -> Vec<Mat<c64>> {
    k.iter()
        .map(|&k| {
            let p = c64::new(0.0, k);
            let mut f = vec![c64::new(1.0, 0.0), p, p * p];
            f.extend(lags.iter().map(|&b| p / (p + b)));
            let a0 = &coefficients[0];
            Mat::from_fn(a0.nrows(), a0.ncols(), |i, j| {
                coefficients
                    .iter()
                    .zip(&f)
                    .map(|(a, f)| f * a[(i, j)])
                    .sum()
            })
        })
        .collect()
}

/// A synthetic n × n multi-mode GAF table that is not of rational form: a quadratic
/// polynomial part P0 + P1·p + P2·p² plus three "Theodorsen-like" lag parts B_t·(1 − C(k·s_t))
/// with rank-one B_t and time scales s_t = 0.15, 0.4, 1.0 (so R.T. Jones' poles 0.0455/s_t and
/// 0.3/s_t lie in 0.05 … 2: the lag behaviour is inside the fitted range and shared by all
/// modes, as the wake's is in a real GAF), sampled at the reduced frequencies `k`.
pub fn synthetic_gaf(n: usize, k: &[f64], seed: u64) -> Vec<Mat<c64>> {
    let mut rng = Lcg(seed);
    let p0 = rng.matrix(n, n);
    let p1 = rng.matrix(n, n) * 0.3;
    let p2 = rng.matrix(n, n) * 0.05;
    let parts: Vec<(Mat<f64>, f64)> = [0.15, 0.4, 1.0]
        .iter()
        .map(|&s| {
            let u = rng.matrix(n, 1);
            let v = rng.matrix(1, n);
            (&u * &v, s)
        })
        .collect();
    k.iter()
        .map(|&k| {
            let p = c64::new(0.0, k);
            let lags: Vec<c64> = parts.iter().map(|(_, s)| 1.0 - theodorsen(k * s)).collect();
            Mat::from_fn(n, n, |i, j| {
                p0[(i, j)]
                    + p * p1[(i, j)]
                    + p * p * p2[(i, j)]
                    + parts
                        .iter()
                        .zip(&lags)
                        .map(|((b, _), l)| l * b[(i, j)])
                        .sum::<c64>()
            })
        })
        .collect()
}

/// A typical GAF table's reduced frequencies: 12 values over 0 … 2, denser at low k.
pub const TYPICAL_K: [f64; 12] = [0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 2.0];

/// Largest element-wise |a − b|.
pub fn max_diff(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
    let mut m = 0.0_f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max((a[(i, j)] - b[(i, j)]).abs());
        }
    }
    m
}

//! Monte Carlo sampling: the input distributions of a study's random parameters and the
//! deterministic sampler whose draws depend only on (seed, sample index).
//!
//! Each sample i draws its numbers from its own ChaCha8 stream: the generator is seeded from
//! the study's `seed` and its stream (nonce) is set to i, so sample i is the same whatever the
//! thread count, the order of evaluation or the shard that computes it. A sample of d
//! parameters takes d uniforms u_j ∈ (0, 1) (53-bit, never 0 or 1), turns them into standard
//! normal scores z_j = Φ⁻¹(u_j), correlates them, z' = L z with L the Cholesky factor of the
//! correlation matrix R (a Gaussian copula: R is the correlation of the normal scores, equal to
//! the Pearson correlation of the parameters when they are all normal), and maps each score to
//! its marginal through the inverse CDF:
//!
//! - normal: x = μ + σ z;
//! - truncated normal on [a, b] (μ, σ of the parent normal): x = μ + σ Φ⁻¹(Φ(α) + Φ(z)(Φ(β) − Φ(α))),
//!   α = (a − μ)/σ, β = (b − μ)/σ (computed on the upper tail when α > 0, for accuracy);
//! - uniform on [a, b]: x = a + Φ(z)(b − a);
//! - lognormal with mean μ and standard deviation σ *of x itself*: x = exp(m + s z),
//!   s² = ln(1 + σ²/μ²), m = ln μ − s²/2.
//!
//! [`statistics`] has the estimators of the outputs (mean, standard deviation, percentiles with
//! order-statistic intervals, Wilson intervals of probabilities, Spearman rank correlation).

pub mod normal;
pub mod spec;
pub mod statistics;
pub mod summary;

use crate::error::{AnalysisError, Result};
use asefin_core::Mat;
use chacha20::ChaCha8Rng;
use normal::{normal_cdf, normal_quantile};
use rand_core::{Rng, SeedableRng};

/// The distribution of one random parameter (SI units of the parameter).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distribution {
    /// Normal with mean `mean` and standard deviation `std` (> 0).
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (> 0).
        std: f64,
    },
    /// A normal of mean `mean` and standard deviation `std` restricted to [`min`, `max`].
    TruncatedNormal {
        /// Mean of the parent normal.
        mean: f64,
        /// Standard deviation of the parent normal (> 0).
        std: f64,
        /// Lower bound.
        min: f64,
        /// Upper bound (> `min`).
        max: f64,
    },
    /// Uniform on [`min`, `max`].
    Uniform {
        /// Lower bound.
        min: f64,
        /// Upper bound (> `min`).
        max: f64,
    },
    /// Lognormal with mean `mean` (> 0) and standard deviation `std` (> 0) of the value itself.
    LogNormal {
        /// Mean of the value (> 0).
        mean: f64,
        /// Standard deviation of the value (> 0).
        std: f64,
    },
}

fn invalid(what: &str, value: f64, expected: &str) -> AnalysisError {
    AnalysisError::InvalidValue {
        what: what.into(),
        value,
        expected: expected.into(),
    }
}

impl Distribution {
    /// Checks the parameters: finite, `std` > 0, `min` < `max`, a lognormal mean > 0, and a
    /// truncation interval that holds probability (not more than 30 σ from the mean).
    ///
    /// # Errors
    /// [`AnalysisError::InvalidValue`] whose `what` is the bad field's name (`mean`, `std`,
    /// `min`, `max`).
    pub fn check(&self) -> Result<()> {
        let finite = |what: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(invalid(what, v, "a finite number"))
            }
        };
        let positive_std = |std: f64| {
            if std > 0.0 {
                Ok(())
            } else {
                Err(invalid("std", std, "a standard deviation > 0"))
            }
        };
        let ordered = |min: f64, max: f64| {
            if max > min {
                Ok(())
            } else {
                Err(invalid(
                    "max",
                    max,
                    &format!("a bound above min = {min} (min < max)"),
                ))
            }
        };
        match *self {
            Self::Normal { mean, std } => {
                finite("mean", mean)?;
                finite("std", std)?;
                positive_std(std)
            }
            Self::TruncatedNormal {
                mean,
                std,
                min,
                max,
            } => {
                for (w, v) in [("mean", mean), ("std", std), ("min", min), ("max", max)] {
                    finite(w, v)?;
                }
                positive_std(std)?;
                ordered(min, max)?;
                if (min - mean) / std > 30.0 || (max - mean) / std < -30.0 {
                    return Err(invalid(
                        if min > mean { "min" } else { "max" },
                        if min > mean { min } else { max },
                        "a truncation interval within 30 standard deviations of the mean",
                    ));
                }
                Ok(())
            }
            Self::Uniform { min, max } => {
                finite("min", min)?;
                finite("max", max)?;
                ordered(min, max)
            }
            Self::LogNormal { mean, std } => {
                finite("mean", mean)?;
                finite("std", std)?;
                if mean <= 0.0 {
                    return Err(invalid("mean", mean, "a lognormal mean > 0"));
                }
                positive_std(std)
            }
        }
    }

    /// The value whose normal score is `z` (the inverse CDF at Φ(z)): the mapping of the module
    /// docs. For a normal, x = μ + σ z.
    pub fn from_normal_score(&self, z: f64) -> f64 {
        match *self {
            Self::Normal { mean, std } => mean + std * z,
            Self::TruncatedNormal {
                mean,
                std,
                min,
                max,
            } => {
                let (a, b) = ((min - mean) / std, (max - mean) / std);
                let x = if a > 0.0 {
                    // Upper tail: work with the survival function Φ(−·).
                    let (qa, qb) = (normal_cdf(-a), normal_cdf(-b));
                    -normal_quantile(qa - normal_cdf(z) * (qa - qb))
                } else {
                    let (pa, pb) = (normal_cdf(a), normal_cdf(b));
                    normal_quantile(pa + normal_cdf(z) * (pb - pa))
                };
                (mean + std * x).clamp(min, max)
            }
            Self::Uniform { min, max } => min + normal_cdf(z) * (max - min),
            Self::LogNormal { mean, std } => {
                let (m, s) = self.log_parameters(mean, std);
                (m + s * z).exp()
            }
        }
    }

    /// The quantile of probability `p` ∈ (0, 1) (the exact answer for tests and reports).
    pub fn quantile(&self, p: f64) -> f64 {
        self.from_normal_score(normal_quantile(p))
    }

    /// Mean m and standard deviation s of ln x for a lognormal of mean `mean`, std `std`.
    fn log_parameters(&self, mean: f64, std: f64) -> (f64, f64) {
        let s2 = (1.0 + (std / mean).powi(2)).ln();
        (mean.ln() - 0.5 * s2, s2.sqrt())
    }
}

/// Checks a correlation matrix of `dimension` parameters: square, symmetric, unit diagonal,
/// entries in [−1, 1], positive definite; returns its lower Cholesky factor L (R = L Lᵀ).
///
/// # Errors
/// [`AnalysisError::InvalidValue`] with `what` = `correlation[i][j]` for a bad entry, or
/// `correlation` for a matrix of the wrong size or one that is not positive definite.
pub fn correlation_factor(correlation: &[Vec<f64>], dimension: usize) -> Result<Mat<f64>> {
    if correlation.len() != dimension {
        return Err(invalid(
            "correlation",
            correlation.len() as f64,
            &format!("{dimension} rows (one per parameter)"),
        ));
    }
    for (i, row) in correlation.iter().enumerate() {
        if row.len() != dimension {
            return Err(invalid(
                &format!("correlation[{i}]"),
                row.len() as f64,
                &format!("{dimension} entries (one per parameter)"),
            ));
        }
        for (j, &r) in row.iter().enumerate() {
            let what = format!("correlation[{i}][{j}]");
            if i == j && r != 1.0 {
                return Err(invalid(&what, r, "1 on the diagonal"));
            }
            if !(r.is_finite() && (-1.0..=1.0).contains(&r)) {
                return Err(invalid(&what, r, "a correlation in [-1, 1]"));
            }
            if r != correlation[j][i] {
                return Err(invalid(
                    &what,
                    r,
                    &format!(
                        "a symmetric matrix: correlation[{j}][{i}] = {}",
                        correlation[j][i]
                    ),
                ));
            }
        }
    }
    let r = Mat::from_fn(dimension, dimension, |i, j| correlation[i][j]);
    let chol =
        asefin_core::linalg::Cholesky::factor(r.as_ref(), "correlation matrix").map_err(|_| {
            invalid(
                "correlation",
                f64::NAN,
                "a positive-definite matrix (no parameter an exact linear combination of others)",
            )
        })?;
    let l = chol.l();
    Ok(Mat::from_fn(dimension, dimension, |i, j| {
        if j <= i { l[(i, j)] } else { 0.0 }
    }))
}

/// The deterministic sampler of a Monte Carlo study.
///
/// ```
/// use asefin_analysis::montecarlo::{Distribution, Sampler};
/// let d = [Distribution::Normal { mean: 187.7, std: 10.0 }];
/// let sampler = Sampler::new(&d, None, 42).unwrap();
/// // Sample 7 is the same whenever and wherever it is drawn.
/// assert_eq!(sampler.sample(7), sampler.sample(7));
/// assert_ne!(sampler.sample(7), sampler.sample(8));
/// ```
#[derive(Debug, Clone)]
pub struct Sampler {
    distributions: Vec<Distribution>,
    factor: Option<Mat<f64>>,
    seed: u64,
}

impl Sampler {
    /// A sampler of `distributions` (one per parameter), optionally correlated by
    /// `correlation` (of the normal scores), seeded by `seed`.
    ///
    /// # Errors
    /// [`AnalysisError::Empty`] without distributions; the errors of
    /// [`Distribution::check`] and [`correlation_factor`].
    pub fn new(
        distributions: &[Distribution],
        correlation: Option<&[Vec<f64>]>,
        seed: u64,
    ) -> Result<Self> {
        if distributions.is_empty() {
            return Err(AnalysisError::Empty {
                what: "Monte Carlo parameters".into(),
                minimum: 1,
            });
        }
        for d in distributions {
            d.check()?;
        }
        let factor = correlation
            .map(|r| correlation_factor(r, distributions.len()))
            .transpose()?;
        Ok(Self {
            distributions: distributions.to_vec(),
            factor,
            seed,
        })
    }

    /// The standard normal scores of sample `index`, correlated (z' = L z).
    pub fn normal_scores(&self, index: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(index);
        let z: Vec<f64> = self
            .distributions
            .iter()
            .map(|_| {
                // 53 random bits, centred in their cell: u ∈ (0, 1), never 0 or 1.
                let u = ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64);
                normal_quantile(u)
            })
            .collect();
        match &self.factor {
            None => z,
            Some(l) => (0..z.len())
                .map(|i| (0..=i).map(|j| l[(i, j)] * z[j]).sum())
                .collect(),
        }
    }

    /// The parameter values of sample `index` (one per distribution, in order).
    pub fn sample(&self, index: u64) -> Vec<f64> {
        self.normal_scores(index)
            .iter()
            .zip(&self.distributions)
            .map(|(&z, d)| d.from_normal_score(z))
            .collect()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Source: the moments of each marginal (normal μ, σ; uniform (a+b)/2, (b−a)/√12;
    /// lognormal μ, σ by construction; truncated normal within its bounds, with its mean and
    /// standard deviation) over 20 000
    /// samples, and the correlation of two correlated normals, within 4 standard errors.
    #[test]
    fn marginals_and_correlation_match_their_definitions() {
        let d = [
            Distribution::Normal {
                mean: 10.0,
                std: 2.0,
            },
            Distribution::Uniform { min: 1.0, max: 3.0 },
            Distribution::LogNormal {
                mean: 5.0,
                std: 1.0,
            },
            Distribution::TruncatedNormal {
                mean: 0.0,
                std: 1.0,
                min: 0.5,
                max: 2.0,
            },
            Distribution::Normal {
                mean: 0.0,
                std: 1.0,
            },
        ];
        let mut r = vec![vec![0.0; 5]; 5];
        for (i, row) in r.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        r[0][4] = 0.6;
        r[4][0] = 0.6;
        let s = Sampler::new(&d, Some(&r), 3).unwrap();
        let n = 20_000;
        let xs: Vec<Vec<f64>> = (0..n).map(|i| s.sample(i)).collect();
        let col = |j: usize| xs.iter().map(|x| x[j]).collect::<Vec<_>>();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let std = |v: &[f64]| {
            let m = mean(v);
            (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
        };
        let se = 4.0 / (n as f64).sqrt();
        assert!((mean(&col(0)) - 10.0).abs() < 2.0 * se);
        assert!((std(&col(0)) - 2.0).abs() < 2.0 * se);
        assert!((mean(&col(1)) - 2.0).abs() < 0.6 * se);
        assert!((std(&col(1)) - 2.0 / 12f64.sqrt()).abs() < 0.6 * se);
        assert!((mean(&col(2)) - 5.0).abs() < 1.5 * se);
        assert!((std(&col(2)) - 1.0).abs() < 3.0 * se);
        assert!(col(3).iter().all(|&x| (0.5..=2.0).contains(&x)));
        // The truncated normal's mean and standard deviation against their definitions, the
        // moments of φ(x)/Z on [0.5, 2] (Z = ∫φ), by Simpson's rule on 2000 intervals (1e-12):
        // mean 1.0430, std 0.3877 (the closed form of a truncated N(0, 1) on [a, b], mean
        // (φ(a) − φ(b))/(Φ(b) − Φ(a)), with φ(0.5) = 0.35207, φ(2) = 0.05399, Φ(2) − Φ(0.5) =
        // 0.28579 from the normal tables); within 4 of their standard errors σ/√n.
        let simpson = |f: &dyn Fn(f64) -> f64| {
            let (a, b, m) = (0.5, 2.0, 2000);
            let h = (b - a) / m as f64;
            (0..=m)
                .map(|k| {
                    let w = if k == 0 || k == m {
                        1.0
                    } else if k % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * f(a + k as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0
        };
        let phi = |x: f64| (-0.5 * x * x).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let z = simpson(&phi);
        let m_t = simpson(&|x| x * phi(x)) / z;
        let s_t = (simpson(&|x| (x - m_t).powi(2) * phi(x)) / z).sqrt();
        let se_t = 4.0 * s_t / (n as f64).sqrt();
        assert!(
            (m_t - 1.0430).abs() < 1e-4 && (s_t - 0.3877).abs() < 1e-4,
            "{m_t} {s_t}"
        );
        assert!(
            (mean(&col(3)) - m_t).abs() < se_t,
            "{} against {m_t}",
            mean(&col(3))
        );
        assert!(
            (std(&col(3)) - s_t).abs() < se_t,
            "{} against {s_t}",
            std(&col(3))
        );
        let (a, b) = (col(0), col(4));
        let (ma, mb) = (mean(&a), mean(&b));
        let cov = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - ma) * (y - mb))
            .sum::<f64>()
            / (n - 1) as f64;
        let rho = cov / (std(&a) * std(&b));
        assert!((rho - 0.6).abs() < se, "{rho}");
    }

    #[test]
    fn bad_inputs_name_their_field() {
        let e = Distribution::Normal {
            mean: 1.0,
            std: 0.0,
        }
        .check()
        .unwrap_err();
        assert!(e.to_string().contains("std"), "{e}");
        let e = Distribution::Uniform { min: 2.0, max: 1.0 }
            .check()
            .unwrap_err();
        assert!(e.to_string().contains("max"), "{e}");
        let r = vec![
            vec![1.0, 0.9, 0.9],
            vec![0.9, 1.0, -0.9],
            vec![0.9, -0.9, 1.0],
        ];
        let e = correlation_factor(&r, 3).unwrap_err();
        assert!(e.to_string().contains("positive-definite"), "{e}");
        let r = vec![vec![1.0, 0.5], vec![0.4, 1.0]];
        assert!(
            correlation_factor(&r, 2)
                .unwrap_err()
                .to_string()
                .contains("symmetric")
        );
    }
}

//! Checks of the GAF table and of the lag roots shared by every fit.
//!
//! A table is `reduced_frequencies: &[f64]` (k_l = ω_l·b/U ≥ 0, distinct) and `matrices: &[Mat<c64>]`
//! (Q(i·k_l), each n_out × n_in, complex, all of one shape). On the imaginary axis the Laplace
//! variable of the fit is p = s·b/U = i·k.

use crate::error::{Result, RfaError};
use asefin_core::{Mat, c64};

/// Relative separation below which two lag roots count as repeated: |β_a − β_b| ≤ 1e-6·max(β_a, β_b).
pub const LAG_SEPARATION: f64 = 1e-6;

/// A checked view of a GAF table.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Table<'a> {
    /// Reduced frequencies k_l [-].
    pub k: &'a [f64],
    /// Q(k_l), one matrix per frequency [GAF units].
    pub q: &'a [Mat<c64>],
    /// Rows of every Q (n_out).
    pub rows: usize,
    /// Columns of every Q (n_in).
    pub cols: usize,
}

impl<'a> Table<'a> {
    /// Checks counts, shapes, finiteness and distinctness of the reduced frequencies.
    pub fn new(k: &'a [f64], q: &'a [Mat<c64>]) -> Result<Self> {
        if k.len() != q.len() || k.is_empty() {
            return Err(RfaError::CountMismatch {
                frequencies: k.len(),
                matrices: q.len(),
            });
        }
        for (index, &value) in k.iter().enumerate() {
            if !(value.is_finite() && value >= 0.0) {
                return Err(RfaError::InvalidReducedFrequency { index, value });
            }
        }
        let mut order: Vec<usize> = (0..k.len()).collect();
        order.sort_by(|&a, &b| k[a].total_cmp(&k[b]));
        for w in order.windows(2) {
            if k[w[0]] == k[w[1]] {
                let (first, second) = (w[0].min(w[1]), w[0].max(w[1]));
                return Err(RfaError::RepeatedReducedFrequency {
                    value: k[w[0]],
                    first,
                    second,
                });
            }
        }
        let (rows, cols) = (q[0].nrows(), q[0].ncols());
        for (index, m) in q.iter().enumerate() {
            if m.nrows() != rows || m.ncols() != cols {
                return Err(RfaError::InconsistentShape {
                    index,
                    rows,
                    cols,
                    found_rows: m.nrows(),
                    found_cols: m.ncols(),
                });
            }
            for col in 0..cols {
                for row in 0..rows {
                    let z = m[(row, col)];
                    if !(z.re.is_finite() && z.im.is_finite()) {
                        return Err(RfaError::NonFiniteGaf {
                            index,
                            reduced_frequency: k[index],
                            row,
                            col,
                        });
                    }
                }
            }
        }
        if rows == 0 || cols == 0 {
            return Err(RfaError::InconsistentShape {
                index: 0,
                rows: 1,
                cols: 1,
                found_rows: rows,
                found_cols: cols,
            });
        }
        Ok(Self { k, q, rows, cols })
    }

    /// Independent real equations per element: 2 for each k > 0, 1 at k = 0 (Q(0) is real in
    /// the model, so its imaginary part cannot be fitted).
    pub fn equations(&self) -> usize {
        self.k.iter().map(|&k| if k == 0.0 { 1 } else { 2 }).sum()
    }

    /// Index of the sample at k = 0, if the table has one.
    pub fn zero_index(&self) -> Option<usize> {
        self.k.iter().position(|&k| k == 0.0)
    }

    /// Index of the table sample at `k` (relative tolerance 1e-9), or the error naming the nearest.
    pub fn index_of(&self, k: f64) -> Result<usize> {
        let mut best = 0;
        for (i, &ki) in self.k.iter().enumerate() {
            if (ki - k).abs() < (self.k[best] - k).abs() {
                best = i;
            }
        }
        if (self.k[best] - k).abs() <= 1e-9 * k.abs().max(1e-300) || self.k[best] == k {
            Ok(best)
        } else {
            Err(RfaError::ConstraintPointNotInTable {
                reduced_frequency: k,
                nearest: self.k[best],
            })
        }
    }

    /// Smallest positive and largest reduced frequency (0, 0 for a table with only k = 0).
    pub fn positive_range(&self) -> (f64, f64) {
        let k_min = self
            .k
            .iter()
            .copied()
            .filter(|&k| k > 0.0)
            .fold(f64::INFINITY, f64::min);
        let k_max = self.k.iter().copied().fold(0.0, f64::max);
        if k_min.is_finite() {
            (k_min, k_max)
        } else {
            (0.0, k_max)
        }
    }
}

/// Checks that every lag root is positive, finite and distinct from the others.
///
/// # Errors
/// [`RfaError::NonPositiveLag`], [`RfaError::RepeatedLag`].
pub fn check_lags(lags: &[f64]) -> Result<()> {
    for (index, &value) in lags.iter().enumerate() {
        if !(value.is_finite() && value > 0.0) {
            return Err(RfaError::NonPositiveLag { index, value });
        }
    }
    for a in 0..lags.len() {
        for b in a + 1..lags.len() {
            if (lags[a] - lags[b]).abs() <= LAG_SEPARATION * lags[a].max(lags[b]) {
                return Err(RfaError::RepeatedLag {
                    first: a,
                    second: b,
                    first_value: lags[a],
                    second_value: lags[b],
                    tolerance: LAG_SEPARATION,
                });
            }
        }
    }
    Ok(())
}

/// Lag function p/(p + β) at p (dimensionless).
#[inline]
pub fn lag_term(p: c64, beta: f64) -> c64 {
    p / (p + beta)
}

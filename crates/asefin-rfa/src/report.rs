//! Fit quality: normalized errors, worst element and frequency, conditioning and warnings.
//!
//! Definitions (the same for every method, independent of the fit's weights):
//! - element scale s_ij = max(max_l |Q_ij(k_l)|, φ·max_ijl |Q_ij(k_l)|) with φ = [`REPORT_FLOOR`];
//! - normalized error e_ij(k_l) = |Q̂_ij(i·k_l) − Q_ij(k_l)| / s_ij;
//! - per element: max_l e_ij(k_l) and rms_l e_ij(k_l); overall: the max and the rms over all
//!   elements and frequencies;
//! - weighted residual √J, J = Σ_l Σ_ij w_ij(k_l)²·|Q̂_ij − Q_ij|² (what the fit minimizes).

use crate::data::Table;
use crate::serde_mat;
use crate::weighting::element_scale;
use asefin_core::{Mat, c64};
use serde::{Deserialize, Serialize};

/// Fraction φ of the table's largest |Q_ij| below which an element's own peak is not used as its
/// error scale (so near-zero cross terms do not dominate the normalized error) [-].
pub const REPORT_FLOOR: f64 = 1e-3;

/// Reciprocal condition estimate below which [`FitWarning::IllConditioned`] is raised.
pub const ILL_CONDITIONED_RCOND: f64 = 1e-10;

/// Something the user should know about a fit that still succeeded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
#[non_exhaustive]
pub enum FitWarning {
    /// The least-squares system is nearly rank deficient: coefficients are poorly determined.
    IllConditioned {
        /// Condition estimate of the column-scaled regression (1/rcond) [-].
        condition: f64,
    },
    /// A lag root lies outside the range where the table can determine its term
    /// ([smallest positive k, 1.7·largest k]; see [`crate::default_lags`]).
    LagOutsideRange {
        /// The lag root [-].
        lag: f64,
        /// Smallest positive table frequency [-].
        k_min: f64,
        /// Largest table frequency [-].
        k_max: f64,
    },
    /// Q(0) has an imaginary part, which the rational form cannot represent (Q̂(0) = A0 is real).
    ImaginaryAtZero {
        /// Largest |Im Q_ij(0)| relative to the largest |Q_ij(0)| [-].
        relative: f64,
    },
    /// The minimum-state iteration stopped at its iteration limit before reaching its tolerance.
    NotConverged {
        /// Iterations run.
        iterations: usize,
        /// Last relative decrease of J.
        last_change: f64,
    },
}

/// Errors of a fit against its table (definitions in the module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// max_l e_ij(k_l) per element (n_out × n_in) [-].
    #[serde(with = "serde_mat::one")]
    pub element_max_error: Mat<f64>,
    /// rms_l e_ij(k_l) per element [-].
    #[serde(with = "serde_mat::one")]
    pub element_rms_error: Mat<f64>,
    /// Largest normalized error over all elements and frequencies [-].
    pub max_error: f64,
    /// Root mean square normalized error over all elements and frequencies [-].
    pub rms_error: f64,
    /// (row, column) of the element with the largest error.
    pub worst_element: (usize, usize),
    /// Reduced frequency where the largest error occurs [-].
    pub worst_reduced_frequency: f64,
    /// √J, the weighted least-squares residual the fit minimized [GAF units].
    pub weighted_residual: f64,
    /// Condition estimate (1/rcond from the pivoted QR) of the column-scaled least-squares
    /// system; for the minimum-state fit the largest over its last iteration's systems [-].
    pub condition_estimate: f64,
    /// Warnings (ill-conditioning, lag roots outside the fitted range, …).
    pub warnings: Vec<FitWarning>,
}

impl FitReport {
    /// The report of a model given by its coefficients rather than fitted to a table
    /// (`rows` × `cols` elements): every error measure is zero (the model is its own
    /// reference), the condition estimate is 1 and there are no warnings.
    pub fn not_fitted(rows: usize, cols: usize) -> Self {
        Self {
            element_max_error: Mat::zeros(rows, cols),
            element_rms_error: Mat::zeros(rows, cols),
            max_error: 0.0,
            rms_error: 0.0,
            worst_element: (0, 0),
            worst_reduced_frequency: 0.0,
            weighted_residual: 0.0,
            condition_estimate: 1.0,
            warnings: Vec::new(),
        }
    }

    /// Evaluates `model` (Q̂ at p = i·k) against the table and fills every error measure.
    pub(crate) fn measure(
        table: &Table<'_>,
        weights: &[Mat<f64>],
        model: impl Fn(c64) -> Mat<c64>,
        condition_estimate: f64,
        mut warnings: Vec<FitWarning>,
    ) -> Self {
        let (rows, cols) = (table.rows, table.cols);
        let scale = element_scale(table, REPORT_FLOOR);
        let mut element_max_error = Mat::<f64>::zeros(rows, cols);
        let mut element_sq = Mat::<f64>::zeros(rows, cols);
        let (mut max_error, mut sum_sq, mut j_sum) = (0.0_f64, 0.0_f64, 0.0_f64);
        let (mut worst_element, mut worst_reduced_frequency) = ((0, 0), table.k[0]);
        for (l, (&k, q)) in table.k.iter().zip(table.q).enumerate() {
            let fit = model(c64::new(0.0, k));
            for j in 0..cols {
                for i in 0..rows {
                    let diff = (fit[(i, j)] - q[(i, j)]).norm();
                    j_sum += (weights[l][(i, j)] * diff).powi(2);
                    let e = if scale[(i, j)] > 0.0 {
                        diff / scale[(i, j)]
                    } else {
                        diff
                    };
                    element_sq[(i, j)] += e * e;
                    sum_sq += e * e;
                    if e > element_max_error[(i, j)] {
                        element_max_error[(i, j)] = e;
                    }
                    if e > max_error {
                        max_error = e;
                        worst_element = (i, j);
                        worst_reduced_frequency = k;
                    }
                }
            }
        }
        let m = table.k.len() as f64;
        let element_rms_error = Mat::from_fn(rows, cols, |i, j| (element_sq[(i, j)] / m).sqrt());
        if condition_estimate > 1.0 / ILL_CONDITIONED_RCOND {
            warnings.push(FitWarning::IllConditioned {
                condition: condition_estimate,
            });
        }
        Self {
            element_max_error,
            element_rms_error,
            max_error,
            rms_error: (sum_sq / (m * (rows * cols) as f64)).sqrt(),
            worst_element,
            worst_reduced_frequency,
            weighted_residual: j_sum.sqrt(),
            condition_estimate,
            warnings,
        }
    }
}

/// Warnings about the lag roots and Q(0) that do not depend on the fitted coefficients.
pub(crate) fn table_warnings(table: &Table<'_>, lags: &[f64]) -> Vec<FitWarning> {
    let mut warnings = Vec::new();
    let (k_min, k_max) = table.positive_range();
    for &lag in lags {
        if lag < k_min || lag > 1.7 * k_max {
            warnings.push(FitWarning::LagOutsideRange { lag, k_min, k_max });
        }
    }
    if let Some(z) = table.zero_index() {
        let q0 = &table.q[z];
        let (mut im, mut mag) = (0.0_f64, 0.0_f64);
        for j in 0..table.cols {
            for i in 0..table.rows {
                im = im.max(q0[(i, j)].im.abs());
                mag = mag.max(q0[(i, j)].norm());
            }
        }
        let relative = if mag > 0.0 { im / mag } else { 0.0 };
        if relative > 1e-12 {
            warnings.push(FitWarning::ImaginaryAtZero { relative });
        }
    }
    warnings
}

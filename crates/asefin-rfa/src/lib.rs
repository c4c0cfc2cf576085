//! # asefin-rfa
//!
//! Rational function approximation (RFA) of generalized aerodynamic force (GAF) matrices,
//! so that aerodynamics known only at discrete reduced frequencies k_l can be written in the
//! Laplace domain and turned into a state-space model (asefin-statespace, the paper's eqs 9–18).
//!
//! What it owns:
//! - [`fit_roger`]: Roger's approximation with preset lag roots (the paper's eq 8, with its
//!   typo corrected: the pole is s = −(U/b)·β_n),
//!   Q̂(p) = A0 + A1·p + A2·p² + Σ_n A_{n+2}·p/(p + β_n), p = s·b/U = i·k,
//!   by one linear least-squares factorization for all elements; weights ([`Weighting`]);
//!   exact fits at k = 0 and at chosen k; default lag roots ([`default_lags`]);
//! - [`optimize_lags`]: Nelder–Mead search of the lag roots minimizing the Roger residual;
//! - [`fit_minimum_state`]: Karpel's minimum-state approximation
//!   Q̂(p) = A0 + A1·p + A2·p² + D·(p·I − R)⁻¹·E·p, R = diag(−γ_j), by alternating least squares;
//! - [`FitReport`]: normalized errors per element and overall, worst element and frequency,
//!   condition estimate and warnings, the same for both methods;
//! - [`RationalApproximation`] (evaluate, state count, roots, report) for both fits, and
//!   [`RfaModel`], either fit with a `"method"`-tagged JSON form;
//! - [`output`]: the data-vs-fit series of a GAF element (the facade draws and formats them).
//! - [`section`]: the model file's `[rfa]` section, its checks and its fit.
//!
//! The GAF table enters as `reduced_frequencies: &[f64]` and `matrices: &[Mat<c64>]`
//! (each n_out × n_in), so any source (asefin-aero, Nastran, CFD) can be fitted.
//!
//! ## References
//! - K. L. Roger, "Airplane math modeling methods for active control design", AGARD CP-228, 1977.
//! - M. Karpel, "Time-domain aeroservoelastic modeling using weighted unsteady aerodynamic
//!   forces", J. Guidance 13(1), 1990 (minimum-state method).
//! - S. H. Tiffany, W. M. Adams, "Nonlinear programming extensions to rational function
//!   approximation methods for unsteady aerodynamic forces", NASA TP-2776, 1988.
//! - R. T. Jones, "The unsteady lift of a wing of finite aspect ratio", NACA Report 681, 1940
//!   (the two-lag approximation of Theodorsen's function used in the validation).
//!
//! ## Example
//! ```
//! use asefin_core::{Mat, c64};
//! use asefin_rfa::{RogerOptions, fit_roger};
//!
//! // A 1x1 "GAF" that is exactly Roger's form with one lag root β = 0.2.
//! let q = |k: f64| {
//!     let p = c64::new(0.0, k);
//!     Mat::from_fn(1, 1, |_, _| 1.0 + 0.5 * p - 0.1 * p * p - 0.3 * p / (p + 0.2))
//! };
//! let k: Vec<f64> = (0..8).map(|l| 0.25 * l as f64).collect();
//! let table: Vec<Mat<c64>> = k.iter().map(|&k| q(k)).collect();
//! let fit = fit_roger(&k, &table, &RogerOptions::with_lags(vec![0.2])).unwrap();
//! assert!((fit.lag_coefficients()[0][(0, 0)] + 0.3).abs() < 1e-10);
//! assert!(fit.report.max_error < 1e-10);
//! assert_eq!(fit.aero_states(), 1);
//! ```

#![cfg_attr(test, allow(clippy::unwrap_used))]

mod data;
mod error;
mod lsq;
mod minimum_state;
mod optimize;
pub mod output;
mod report;
mod roger;
pub mod section;
mod serde_mat;
mod weighting;

pub use minimum_state::{MinimumStateFit, MinimumStateOptions, fit_minimum_state};
pub use optimize::{LagSearch, optimize_lags, optimize_lags_with};

pub use data::{LAG_SEPARATION, check_lags};
pub use error::{Result, RfaError};

pub use report::{FitReport, FitWarning, ILL_CONDITIONED_RCOND, REPORT_FLOOR};
pub use roger::{DEFAULT_LAG_COUNT, RogerFit, RogerOptions, default_lags, fit_roger};
pub use weighting::{ElementWeighting, Weighting};

use asefin_core::{Mat, c64};

/// What every fitted approximation offers its consumers (state-space builder, plots, reports).
pub trait RationalApproximation {
    /// Method name as printed by `asefin rfa` ("roger", "minimum-state").
    fn method(&self) -> &'static str;
    /// Q̂(p) at the dimensionless Laplace variable p = s·b/U (p = i·k on the imaginary axis).
    fn evaluate(&self, p: c64) -> Mat<c64>;
    /// Number of aerodynamic states the approximation adds to a state-space model.
    fn aero_states(&self) -> usize;
    /// Lag roots β_n (Roger) or the aerodynamic poles γ_j with R = diag(−γ_j) (minimum state) [-].
    fn roots(&self) -> &[f64];
    /// Fit quality against the table it was fitted to.
    fn report(&self) -> &FitReport;
}

/// A fitted approximation of either method: what the facade stores and asefin-statespace
/// builds the aeroelastic model from (`AeroelasticModel::new`). JSON: the fit's fields plus `"method": "roger" | "minimum-state"`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "method", rename_all = "kebab-case")]
pub enum RfaModel {
    /// Roger's form (eq 8).
    Roger(Box<RogerFit>),
    /// Karpel's minimum-state form.
    MinimumState(Box<MinimumStateFit>),
}

impl RfaModel {
    /// A Roger model from its lags and coefficients ([`RogerFit::from_coefficients`]).
    ///
    /// # Errors
    /// As [`RogerFit::from_coefficients`].
    pub fn roger(lags: Vec<f64>, coefficients: Vec<Mat<f64>>) -> Result<Self> {
        Ok(Self::Roger(Box::new(RogerFit::from_coefficients(
            lags,
            coefficients,
        )?)))
    }

    /// The fit as the common interface of both methods (evaluate, report, roots).
    pub fn approximation(&self) -> &dyn RationalApproximation {
        match self {
            Self::Roger(f) => f.as_ref(),
            Self::MinimumState(f) => f.as_ref(),
        }
    }
}

impl RationalApproximation for RfaModel {
    fn method(&self) -> &'static str {
        self.approximation().method()
    }
    fn evaluate(&self, p: c64) -> Mat<c64> {
        self.approximation().evaluate(p)
    }
    fn aero_states(&self) -> usize {
        self.approximation().aero_states()
    }
    fn roots(&self) -> &[f64] {
        match self {
            Self::Roger(f) => &f.lags,
            Self::MinimumState(f) => &f.roots,
        }
    }
    fn report(&self) -> &FitReport {
        match self {
            Self::Roger(f) => &f.report,
            Self::MinimumState(f) => &f.report,
        }
    }
}

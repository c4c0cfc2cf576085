//! The model file's `[rfa]` section: which rational function approximation of the GAF table
//! (Roger's eq 8 or Karpel's minimum state), its lag roots or states, checked once
//! ([`RfaSection::check`], each refusal a [`KeyProblem`]) and fitted ([`RfaSection::fit`]).
//!
//! ```
//! use asefin_rfa::section::{RfaMethod, RfaSection};
//! let rfa = RfaSection { lags: Some(vec![0.2, 0.2]), ..RfaSection::default() };
//! assert_eq!(rfa.method, RfaMethod::Roger);
//! assert_eq!(rfa.check().unwrap_err().key, "lags"); // lag roots must be distinct
//! ```

use crate::{DEFAULT_LAG_COUNT, MinimumStateOptions, Result, RfaModel, RogerOptions};
use asefin_core::{KeyProblem, Mat, c64};
use serde::{Deserialize, Serialize};

/// RFA method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum RfaMethod {
    /// Roger's method with preset lag roots (the paper's eq 8).
    #[default]
    Roger,
    /// Karpel's minimum-state method.
    MinimumState,
}

/// `[rfa]`: rational function approximation of the GAF.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RfaSection {
    /// `roger` (default) or `minimum-state`.
    #[serde(default)]
    pub method: RfaMethod,
    /// Lag roots β_n > 0 (reduced, i.e. in units of U/b); absent = default placement.
    #[serde(default)]
    pub lags: Option<Vec<f64>>,
    /// Number of lag roots when `lags` is absent (Roger).
    #[serde(default = "default_lag_count")]
    pub lag_count: usize,
    /// Aerodynamic states of the minimum-state method.
    #[serde(default = "default_lag_count")]
    pub states: usize,
    /// Optimize the Roger lag roots for the least fit error.
    #[serde(default)]
    pub optimize_lags: bool,
    /// Fit exactly at k = 0 (needs k = 0 in the GAF table). Default true; false for an imported
    /// table without k = 0 (Nastran's MKAERO lists often start at k = 0.001).
    #[serde(default = "exact_at_zero_default")]
    pub exact_at_zero: bool,
}

fn default_lag_count() -> usize {
    DEFAULT_LAG_COUNT
}

fn exact_at_zero_default() -> bool {
    true
}

impl Default for RfaSection {
    fn default() -> Self {
        Self {
            method: RfaMethod::Roger,
            lags: None,
            lag_count: default_lag_count(),
            states: default_lag_count(),
            optimize_lags: false,
            exact_at_zero: true,
        }
    }
}

impl RfaSection {
    /// Checks the section: distinct positive lag roots, at least one lag root and one state
    /// for the minimum-state method.
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check(&self) -> std::result::Result<(), KeyProblem> {
        let r = self;
        if let Some(lags) = &r.lags {
            if let Some(b) = lags.iter().find(|b| !(b.is_finite() && **b > 0.0)) {
                return Err(KeyProblem::new("rfa", "lags", b, "expected lag roots > 0"));
            }
            let mut sorted = lags.clone();
            sorted.sort_by(f64::total_cmp);
            if sorted.windows(2).any(|w| w[1] - w[0] <= 1e-12 * w[1].abs()) {
                return Err(KeyProblem::new(
                    "rfa",
                    "lags",
                    format!("{lags:?}"),
                    "expected distinct lag roots",
                ));
            }
        }
        if r.lag_count == 0 && r.lags.is_none() && r.method == RfaMethod::MinimumState {
            return Err(KeyProblem::new(
                "rfa",
                "lag_count",
                0,
                "expected at least one lag root for the minimum-state method (lag_count = 0 is a Roger fit without lags)",
            ));
        }
        if r.method == RfaMethod::MinimumState && r.states == 0 {
            return Err(KeyProblem::new(
                "rfa",
                "states",
                0,
                "expected at least one aerodynamic state",
            ));
        }
        Ok(())
    }

    /// The approximation of the GAF table `matrices` at the reduced frequencies `k` [-]: the
    /// section's method with its lag roots (`lags`, or [`crate::default_lags`] of
    /// `lag_count` up to the largest k), optimized when `optimize_lags`, or its states.
    ///
    /// # Errors
    /// The fit's [`crate::RfaError`].
    pub fn fit(&self, k: &[f64], matrices: &[Mat<c64>]) -> Result<RfaModel> {
        let k_max = k.iter().copied().fold(0.0, f64::max);
        Ok(match self.method {
            RfaMethod::Roger => {
                let lags = match &self.lags {
                    Some(l) => l.clone(),
                    None => crate::default_lags(k_max, self.lag_count)?,
                };
                let options = RogerOptions {
                    lags,
                    lag_count: self.lag_count,
                    exact_at_zero: self.exact_at_zero,
                    ..RogerOptions::default()
                };
                let fit = if self.optimize_lags {
                    crate::optimize_lags(k, matrices, &options)?
                } else {
                    crate::fit_roger(k, matrices, &options)?
                };
                RfaModel::Roger(Box::new(fit))
            }
            RfaMethod::MinimumState => {
                let options = MinimumStateOptions {
                    states: self.states,
                    initial_roots: self.lags.clone().unwrap_or_default(),
                    exact_at_zero: self.exact_at_zero,
                    ..MinimumStateOptions::default()
                };
                RfaModel::MinimumState(Box::new(crate::fit_minimum_state(k, matrices, &options)?))
            }
        })
    }
}

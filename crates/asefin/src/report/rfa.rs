//! `asefin rfa --json`: the summary of a rational function approximation (method, roots,
//! aerodynamic states, fit errors, worst element, warnings).

use asefin_rfa::FitWarning;
use asefin_rfa::RationalApproximation;
use serde::{Deserialize, Serialize};

/// The summary printed by `asefin rfa --json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RfaSummary {
    /// "roger" or "minimum-state".
    pub method: String,
    /// Lag roots β_n (Roger) or the poles γ_j of R = diag(−γ_j) (minimum state) [-].
    pub lags: Vec<f64>,
    /// Aerodynamic states added to the state-space model.
    pub aero_states: usize,
    /// Largest normalized error (`asefin_rfa::FitReport::max_error`) [-].
    pub max_error: f64,
    /// Root mean square normalized error (`asefin_rfa::FitReport::rms_error`) [-].
    pub rms_error: f64,
    /// (row, column) of the worst element.
    pub worst_element: (usize, usize),
    /// Reduced frequency of the largest error [-].
    pub worst_reduced_frequency: f64,
    /// Warnings of the fit.
    pub warnings: Vec<FitWarning>,
}

/// The `--json` summary of a fit.
pub fn summary(fit: &dyn RationalApproximation) -> RfaSummary {
    let r = fit.report();
    RfaSummary {
        method: fit.method().into(),
        lags: fit.roots().to_vec(),
        aero_states: fit.aero_states(),
        max_error: r.max_error,
        rms_error: r.rms_error,
        worst_element: r.worst_element,
        worst_reduced_frequency: r.worst_reduced_frequency,
        warnings: r.warnings.clone(),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use asefin_core::{Mat, c64};
    use asefin_rfa::{RogerOptions, fit_roger};

    /// A 2 × 2 table of ten reduced frequencies with one lag term at β = 0.2 (the RFA tests'
    /// sample).
    pub(crate) fn sample() -> (Vec<f64>, Vec<Mat<c64>>) {
        let k: Vec<f64> = (0..10).map(|l| 0.2 * l as f64).collect();
        let q = k
            .iter()
            .map(|&k| {
                let p = c64::new(0.0, k);
                Mat::from_fn(2, 2, |i, j| {
                    c64::new(1.0 + i as f64, j as f64) * (1.0 - 0.3 * p / (p + 0.2))
                })
            })
            .collect();
        (k, q)
    }

    /// The summary carries the fields `asefin rfa --json` promises, with the fit's values.
    #[test]
    fn summary_has_the_cli_fields() {
        let (k, q) = sample();
        let fit = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.2, 0.9])).unwrap();
        let s = summary(&fit);
        let v = serde_json::to_value(&s).unwrap();
        for key in ["method", "lags", "aero_states", "max_error", "rms_error"] {
            assert!(v.get(key).is_some(), "{key}");
        }
        assert_eq!(v["method"], "roger");
        assert_eq!(s.aero_states, 4);
        assert_eq!(s.max_error, fit.report.max_error);
    }
}

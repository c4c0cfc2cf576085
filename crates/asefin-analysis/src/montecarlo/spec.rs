//! The Monte Carlo keys of a study file: each `[[study.parameters]]` entry ([`ParameterSpec`],
//! a model key and its distribution, checked into a [`Distribution`]), the optional
//! `correlation` matrix ([`study_sampler`]) and `[study.requirements]`
//! ([`StudyRequirements`]); each refusal a [`KeyProblem`] naming the study file's key.
//!
//! ```
//! use asefin_analysis::montecarlo::spec::{DistributionName, ParameterSpec};
//! let p = ParameterSpec {
//!     key: "shaft.torsional_stiffness".into(),
//!     distribution: DistributionName::Uniform,
//!     mean: None, std: None, min: Some(150.0), max: Some(220.0),
//! };
//! assert_eq!(p.distribution("study.parameters[0]").unwrap().quantile(0.5), 185.0);
//! let normal = ParameterSpec { distribution: DistributionName::Normal, ..p };
//! let problem = normal.distribution("study.parameters[0]").unwrap_err();
//! assert_eq!((problem.section.as_str(), problem.key.as_str()), ("study.parameters[0]", "mean"));
//! ```

use super::{Distribution, Sampler};
use crate::AnalysisError;
use asefin_core::KeyProblem;
use serde::{Deserialize, Serialize};

/// `distribution` of a `[[study.parameters]]` entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DistributionName {
    /// `mean`, `std`.
    Normal,
    /// `mean`, `std` of the parent normal, `min`, `max`.
    TruncatedNormal,
    /// `min`, `max`.
    Uniform,
    /// `mean`, `std` of the value itself (> 0).
    Lognormal,
}

/// One `[[study.parameters]]` entry: a numeric model key and its distribution (the key's SI
/// units, degrees in keys ending `_deg`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterSpec {
    /// The model key, `"section.key"` (e.g. `"shaft.torsional_stiffness"`).
    pub key: String,
    /// The distribution.
    pub distribution: DistributionName,
    /// Mean (normal, truncated normal: of the parent normal; lognormal: of the value).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean: Option<f64>,
    /// Standard deviation (> 0), as `mean`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub std: Option<f64>,
    /// Lower bound (truncated normal, uniform).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// Upper bound (> `min`; truncated normal, uniform).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
}

/// `[study.requirements]`: the limits a sample must meet; the Monte Carlo summary gives the
/// probability of violating each one with its interval.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyRequirements {
    /// Smallest acceptable flutter speed \[m/s\] (analysis `flutter`): violated by a sample whose
    /// first flutter crossing is below it (no crossing in the velocity grid meets it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flutter_speed_min: Option<f64>,
    /// Smallest acceptable gain margin of every loop FWTF1–3 \[dB\] (analysis `margins`; a loop
    /// without phase crossover meets it, an unstable closed loop never does).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gain_margin_min_db: Option<f64>,
    /// Smallest acceptable phase margin of every loop FWTF1–3 \[deg\] (analysis `margins`; an
    /// unstable closed loop never meets it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phase_margin_min_deg: Option<f64>,
}

impl StudyRequirements {
    /// Whether a sample's loops violate a margin requirement of `limit` (\[dB\] or \[deg\], as
    /// `margins`): a loop's margin below it (`None`: no crossover, which meets any limit), or a
    /// closed loop that `stable` (one verdict per loop, by its eigenvalues; `None`: not known)
    /// says is unstable, whatever its margin reads.
    ///
    /// ```
    /// use asefin_analysis::montecarlo::spec::StudyRequirements;
    /// let margins = [None, Some(10.0), Some(6.6)];
    /// assert!(!StudyRequirements::margin_violated(6.0, &margins, Some(&[true; 3])));
    /// assert!(StudyRequirements::margin_violated(6.0, &margins, Some(&[true, true, false])));
    /// assert!(StudyRequirements::margin_violated(8.0, &margins, None));
    /// ```
    pub fn margin_violated(limit: f64, margins: &[Option<f64>], stable: Option<&[bool]>) -> bool {
        let unstable = stable.is_some_and(|s| s.iter().any(|&stable| !stable));
        unstable || margins.iter().any(|m| m.is_some_and(|m| m < limit))
    }
}

impl ParameterSpec {
    /// The checked distribution of the entry, whose section in the study file is `at`
    /// (`study.parameters[2]`).
    ///
    /// # Errors
    /// A field missing, unused by the distribution or out of range, named `at`.field.
    pub fn distribution(&self, at: &str) -> Result<Distribution, KeyProblem> {
        let p = self;
        let name = match p.distribution {
            DistributionName::Normal => "normal",
            DistributionName::TruncatedNormal => "truncated-normal",
            DistributionName::Uniform => "uniform",
            DistributionName::Lognormal => "lognormal",
        };
        let (needs, unused): (&[&str], &[&str]) = match p.distribution {
            DistributionName::Normal | DistributionName::Lognormal => {
                (&["mean", "std"], &["min", "max"])
            }
            DistributionName::TruncatedNormal => (&["mean", "std", "min", "max"], &[]),
            DistributionName::Uniform => (&["min", "max"], &["mean", "std"]),
        };
        let field = |f: &str| match f {
            "mean" => p.mean,
            "std" => p.std,
            "min" => p.min,
            _ => p.max,
        };
        for f in needs {
            if field(f).is_none() {
                return Err(KeyProblem::new(
                    at,
                    f,
                    "(absent)",
                    format!(
                        "expected `{f}` for distribution = \"{name}\" (it needs {})",
                        needs.join(", ")
                    ),
                ));
            }
        }
        for f in unused {
            if let Some(v) = field(f) {
                return Err(KeyProblem::new(
                    at,
                    f,
                    v,
                    format!(
                        "expected no `{f}` for distribution = \"{name}\" (it takes {})",
                        needs.join(", ")
                    ),
                ));
            }
        }
        let g = |f: &str| field(f).unwrap_or(f64::NAN);
        let d = match p.distribution {
            DistributionName::Normal => Distribution::Normal {
                mean: g("mean"),
                std: g("std"),
            },
            DistributionName::TruncatedNormal => Distribution::TruncatedNormal {
                mean: g("mean"),
                std: g("std"),
                min: g("min"),
                max: g("max"),
            },
            DistributionName::Uniform => Distribution::Uniform {
                min: g("min"),
                max: g("max"),
            },
            DistributionName::Lognormal => Distribution::LogNormal {
                mean: g("mean"),
                std: g("std"),
            },
        };
        d.check().map_err(|e| match e {
            AnalysisError::InvalidValue {
                what,
                value,
                expected,
            } => KeyProblem::new(at, &what, value, format!("expected {expected}")),
            other => KeyProblem::new(at, "distribution", name, other.to_string()),
        })?;
        Ok(d)
    }
}

/// The sampler of the study's `distributions` with its `correlation` matrix (of the normal
/// scores) and `seed`.
///
/// # Errors
/// A correlation matrix that is not a positive-definite correlation matrix of the parameters'
/// count, named at `study.correlation` (its entry where one is at fault).
pub fn study_sampler(
    distributions: &[Distribution],
    correlation: Option<&[Vec<f64>]>,
    seed: u64,
) -> Result<Sampler, KeyProblem> {
    Sampler::new(distributions, correlation, seed).map_err(|e| match e {
        AnalysisError::InvalidValue {
            what,
            value,
            expected,
        } => {
            let key = what.strip_prefix("correlation").unwrap_or("");
            let shown = if value.is_nan() {
                "(matrix)".to_string()
            } else {
                value.to_string()
            };
            KeyProblem::new(
                "study",
                &format!("correlation{key}"),
                shown,
                format!("expected {expected}"),
            )
        }
        other => KeyProblem::new("study", "correlation", "(matrix)", other.to_string()),
    })
}

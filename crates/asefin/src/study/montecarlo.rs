//! Monte Carlo studies (`[study] kind = "monte-carlo"`): the `[[study.parameters]]` and their
//! distributions, the optional `correlation` matrix and `[study.requirements]`, checked with
//! errors located in the study file; each sample's model is the base model with the sampled
//! values written into its keys. The sampling itself (one ChaCha8 stream per sample index, so
//! a sample does not depend on threads or shards) is asefin-analysis's
//! [`asefin_analysis::montecarlo::Sampler`].
//!
//! ```toml
//! [study]
//! model = "../reference-fin.toml"
//! kind = "monte-carlo"
//! samples = 1000
//! seed = 42
//! analyses = ["flutter"]
//! correlation = [[1.0, 0.5], [0.5, 1.0]]   # optional: of the parameters' normal scores
//! [study.requirements]
//! flutter_speed_min = 250.0                 # m/s: a sample violates it below this speed
//! [[study.parameters]]
//! key = "shaft.torsional_stiffness"
//! distribution = "normal"                   # normal | truncated-normal (+ min, max) |
//! mean = 187.7                              # uniform (min, max) | lognormal (mean, std of
//! std = 10.0                                # the value itself)
//! [[study.parameters]]
//! key = "material.youngs_modulus"
//! distribution = "lognormal"
//! mean = 55.0e9
//! std = 2.0e9
//! ```

use super::{POINT_BYTES, StudySection};
use crate::model::{ModelError, ModelFile, TomlSource};
use asefin_analysis::montecarlo::Sampler;
use asefin_analysis::montecarlo::spec::study_sampler;
pub use asefin_analysis::montecarlo::spec::{DistributionName, ParameterSpec, StudyRequirements};
use serde::{Deserialize, Serialize};

/// `[study] kind`: a sweep of one quantity, or a Monte Carlo study.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StudyKind {
    /// `"sweep"` (the default): `parameter` with `values` or `range`.
    #[default]
    Sweep,
    /// `"monte-carlo"`: `samples`, `seed` and `[[study.parameters]]`.
    MonteCarlo,
}

/// The Monte Carlo part of a study: its keys and its sampler.
#[derive(Debug, Clone)]
pub struct MonteCarlo {
    /// The sampled model keys, in `[[study.parameters]]` order.
    pub keys: Vec<String>,
    /// Number of samples.
    pub samples: usize,
    sampler: Sampler,
}

impl MonteCarlo {
    /// Reads and checks the Monte Carlo keys of `section`; `model` is the base model.
    ///
    /// # Errors
    /// [`ModelError`] located in the study file: `samples` absent or 0 (or too many for the
    /// memory limit), no parameters, an unknown or non-numeric model key, a key given twice,
    /// a distribution field missing, out of range or not used by the distribution, a
    /// correlation matrix that is not a positive-definite correlation matrix.
    pub(super) fn from_section(
        section: &StudySection,
        source: &TomlSource,
        model: &ModelFile,
    ) -> Result<Self, ModelError> {
        for (key, given) in [
            ("parameter", !section.parameter.is_empty()),
            ("values", section.values.is_some()),
            ("range", section.range.is_some()),
        ] {
            if given {
                return Err(source.invalid(
                    "study",
                    key,
                    "(given)",
                    "expected no `parameter`, `values` or `range` in a kind = \"monte-carlo\" study (it samples [[study.parameters]])",
                ));
            }
        }
        let samples = match section.samples {
            None => {
                return Err(source.invalid(
                    "study",
                    "samples",
                    "(absent)",
                    "expected `samples = N` (N ≥ 1) in a Monte Carlo study",
                ));
            }
            Some(0) => {
                return Err(source.invalid("study", "samples", 0, "expected at least 1 sample"));
            }
            Some(n) => n,
        };
        let bytes = samples as f64 * POINT_BYTES;
        if bytes > model.limits.memory_gb * 1e9 {
            return Err(source.invalid(
                "study",
                "samples",
                samples,
                &format!(
                    "expected a study within the model's [limits] memory_gb = {}: {samples} samples need about {} of results",
                    model.limits.memory_gb,
                    asefin_core::cost::format_bytes(bytes)
                ),
            ));
        }
        if section.parameters.is_empty() {
            return Err(source.invalid(
                "study",
                "parameters",
                "(absent)",
                "expected at least one [[study.parameters]] entry (key, distribution, ...)",
            ));
        }
        let mut distributions = Vec::with_capacity(section.parameters.len());
        let mut keys: Vec<String> = Vec::new();
        for (i, p) in section.parameters.iter().enumerate() {
            let at = format!("study.parameters[{i}]");
            if keys.contains(&p.key) {
                return Err(source.invalid(
                    &at,
                    "key",
                    &p.key,
                    "expected each model key once (it is already sampled above)",
                ));
            }
            let d = p.distribution(&at).map_err(|e| source.located(e))?;
            if let Err(e) = model.with_value(&p.key, d.quantile(0.5)) {
                let expected = match &e {
                    ModelError::Syntax { .. } => format!(
                        "expected a numeric \"section.key\" of the model file, e.g. \"shaft.torsional_stiffness\" ({e})"
                    ),
                    _ => format!("expected a key whose median value gives a valid model ({e})"),
                };
                return Err(source.invalid(&at, "key", &p.key, &expected));
            }
            keys.push(p.key.clone());
            distributions.push(d);
        }
        let sampler = study_sampler(
            &distributions,
            section.correlation.as_deref(),
            section.seed.unwrap_or(0),
        )
        .map_err(|p| source.located(p))?;
        Ok(Self {
            keys,
            samples,
            sampler,
        })
    }

    /// The parameter values of sample `index` (one per key).
    pub fn sample(&self, index: usize) -> Vec<f64> {
        self.sampler.sample(index as u64)
    }

    /// The model of sample `index`: the base model with its sampled values (checked).
    ///
    /// # Errors
    /// The model's error for a sampled value it refuses (e.g. a negative stiffness drawn
    /// from a normal: use a truncated normal or a lognormal).
    pub fn sample_model(&self, base: &ModelFile, values: &[f64]) -> Result<ModelFile, ModelError> {
        let mut model = base.clone();
        for (key, &v) in self.keys.iter().zip(values) {
            model = model.with_value(key, v)?;
        }
        Ok(model)
    }
}

/// A sweep refuses the Monte Carlo keys (`samples`, `seed`, `parameters`, `correlation`,
/// `requirements`).
pub(super) fn refuse_monte_carlo_keys(
    section: &StudySection,
    source: &TomlSource,
) -> Result<(), ModelError> {
    for (key, given) in [
        ("samples", section.samples.is_some()),
        ("seed", section.seed.is_some()),
        ("parameters", !section.parameters.is_empty()),
        ("correlation", section.correlation.is_some()),
        ("requirements", section.requirements.is_some()),
    ] {
        if given {
            return Err(source.invalid(
                "study",
                key,
                "(given)",
                &format!(
                    "expected `{key}` only with kind = \"monte-carlo\" (this study is a sweep)"
                ),
            ));
        }
    }
    Ok(())
}

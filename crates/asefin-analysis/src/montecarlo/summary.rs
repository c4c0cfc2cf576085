//! The summary of a Monte Carlo study from its sample table: the statistics of every output
//! with their intervals ([`summarize`]), the probability of violating each requirement with
//! its Wilson interval, and the Spearman sensitivity of every output to every parameter, all
//! at confidence 1 − [`ALPHA`].

use super::statistics::{Estimate, Summary, spearman, summarize, wilson};
use serde::{Deserialize, Serialize};

/// Confidence level 1 − α of every interval of the summary: α = 0.05.
pub const ALPHA: f64 = 0.05;

/// The statistics of one output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QuantitySummary {
    /// The output's column name (`flutter_velocity`, `gm3_db`, …).
    pub name: String,
    /// Its statistics.
    pub summary: Summary,
}

/// The probability of violating one requirement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Violation {
    /// The requirement key (`flutter_speed_min`, …).
    pub requirement: String,
    /// Its limit (units of the key).
    pub limit: f64,
    /// Samples that violate it.
    pub violations: usize,
    /// Samples evaluated (not failed).
    pub evaluated: usize,
    /// The probability with its Wilson interval.
    pub probability: Estimate,
}

/// Spearman rank correlation of one output with one parameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sensitivity {
    /// The output's column name.
    pub output: String,
    /// The parameter's model key.
    pub parameter: String,
    /// ρ_s ∈ [−1, 1] (`None` for a constant output).
    pub spearman: Option<f64>,
}

/// The summary of a Monte Carlo study (`summary.json` of `asefin sweep`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct McSummary {
    /// Samples of the study.
    pub samples: usize,
    /// Samples that failed (recorded with `--keep-going`).
    pub failed: usize,
    /// Confidence level of every interval [-].
    pub confidence: f64,
    /// The sampled model keys.
    pub parameters: Vec<String>,
    /// Statistics per output.
    pub outputs: Vec<QuantitySummary>,
    /// Violation probabilities per requirement.
    pub requirements: Vec<Violation>,
    /// Sensitivities of every output to every parameter.
    pub sensitivities: Vec<Sensitivity>,
}

/// A named column of the sample table: one value per sample (NaN = missing, a failed sample;
/// +∞ = beyond the analysed range).
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The parameter's model key or the output's name.
    pub name: String,
    /// One value per sample, in sample order.
    pub values: Vec<f64>,
}

/// A requirement and, for every evaluated sample, whether it violates it.
#[derive(Debug, Clone, PartialEq)]
pub struct RequirementSamples {
    /// The requirement key (`flutter_speed_min`, …).
    pub requirement: String,
    /// Its limit (units of the key).
    pub limit: f64,
    /// Per evaluated (not failed) sample: violated.
    pub violated: Vec<bool>,
}

/// The summary of `samples` samples of which `failed` failed, from the sampled `parameters`
/// and the `outputs` (columns of one value per sample) and the `requirements`.
///
/// ```
/// use asefin_analysis::montecarlo::summary::{Column, RequirementSamples, summarize_samples};
/// // y = 2x rises with x: ρ_s = 1; one sample of four violates y ≥ 3.
/// let x = Column { name: "x".into(), values: vec![1.0, 2.0, 3.0, 4.0] };
/// let y = Column { name: "y".into(), values: vec![2.0, 4.0, 6.0, 8.0] };
/// let r = RequirementSamples { requirement: "y_min".into(), limit: 3.0, violated: vec![true, false, false, false] };
/// let s = summarize_samples(4, 0, &[x], &[y], vec![r]);
/// assert_eq!(s.sensitivities[0].spearman, Some(1.0));
/// assert_eq!(s.requirements[0].violations, 1);
/// assert!(s.outputs[0].summary.mean.is_some_and(|m| (m.value - 5.0).abs() < 1e-12));
/// ```
pub fn summarize_samples(
    samples: usize,
    failed: usize,
    parameters: &[Column],
    outputs: &[Column],
    requirements: Vec<RequirementSamples>,
) -> McSummary {
    let requirements = requirements
        .into_iter()
        .map(|r| {
            let k = r.violated.iter().filter(|v| **v).count();
            let n = r.violated.len();
            Violation {
                requirement: r.requirement,
                limit: r.limit,
                violations: k,
                evaluated: n,
                probability: wilson(k, n, ALPHA),
            }
        })
        .collect();
    let mut sensitivities = Vec::new();
    for y in outputs {
        for x in parameters {
            sensitivities.push(Sensitivity {
                output: y.name.clone(),
                parameter: x.name.clone(),
                spearman: spearman(&x.values, &y.values),
            });
        }
    }
    McSummary {
        samples,
        failed,
        confidence: 1.0 - ALPHA,
        parameters: parameters.iter().map(|p| p.name.clone()).collect(),
        outputs: outputs
            .iter()
            .map(|c| QuantitySummary {
                name: c.name.clone(),
                summary: summarize(&c.values, ALPHA),
            })
            .collect(),
        requirements,
        sensitivities,
    }
}

//! The error type of asefin-analysis.

use asefin_core::CoreError;
use thiserror::Error;

/// Errors of the flutter, margin and sweep analyses.
///
/// Every variant carries the offending value and what was expected, so that the facade can
/// point the user at the key of the study or model file that caused it.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum AnalysisError {
    /// A list the analysis needs (velocities, sweep values, reduced frequencies) is empty.
    #[error("{what} is empty; expected at least {minimum} value(s)")]
    Empty {
        /// The list.
        what: String,
        /// Minimum length required.
        minimum: usize,
    },
    /// A scalar input is outside its valid range (non-positive density, negative velocity…).
    #[error("{what} = {value} is invalid; expected {expected}")]
    InvalidValue {
        /// The quantity, with its unit.
        what: String,
        /// The value given.
        value: f64,
        /// The valid range, as text.
        expected: String,
    },
    /// A list must be strictly increasing (velocities of a root locus, tabulated k).
    #[error(
        "{what} must be strictly increasing, but entry {index} ({value}) does not exceed the previous one"
    )]
    NotIncreasing {
        /// The list.
        what: String,
        /// Index of the first offending entry.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// Two operands have incompatible sizes.
    #[error("{what}: expected {expected}, found {found}")]
    DimensionMismatch {
        /// The operand.
        what: String,
        /// Expected size, as text.
        expected: String,
        /// Size found, as text.
        found: String,
    },
    /// An iteration (p-k frequency matching, matched-point Mach iteration) did not converge.
    #[error("{what} did not converge in {iterations} iterations (last change {last_change:.3e})")]
    NoConvergence {
        /// The iteration.
        what: String,
        /// Iterations performed.
        iterations: usize,
        /// Size of the last update.
        last_change: f64,
    },
    /// The loop is ill-posed: 1 + L(∞) = 1 + D = 0.
    #[error("the feedback loop is ill-posed: 1 + D = {one_plus_d:.3e}")]
    IllPosedLoop {
        /// 1 + D.
        one_plus_d: f64,
    },
    /// A linear-algebra failure from asefin-core.
    #[error(transparent)]
    Core(#[from] CoreError),
    /// A failure of the LTI algebra or aeroelastic assembly (asefin-statespace).
    #[error(transparent)]
    StateSpace(#[from] asefin_statespace::StateSpaceError),
    /// An invalid GAF table (asefin-aero).
    #[error(transparent)]
    Gaf(#[from] asefin_aero::AeroError),
    /// A failure inside a user-supplied model closure (carries its message).
    #[error("model evaluation at {at}: {message}")]
    Model {
        /// Where the model was evaluated (e.g. "U = 120 m/s").
        at: String,
        /// The underlying error, as text.
        message: String,
    },
}

/// Result type of asefin-analysis.
pub type Result<T, E = AnalysisError> = std::result::Result<T, E>;

/// Checks that `values` is non-empty, finite and strictly increasing.
pub(crate) fn check_increasing(values: &[f64], what: &str, minimum: usize) -> Result<()> {
    if values.len() < minimum.max(1) {
        return Err(AnalysisError::Empty {
            what: what.into(),
            minimum: minimum.max(1),
        });
    }
    for (i, &v) in values.iter().enumerate() {
        if !v.is_finite() {
            return Err(AnalysisError::InvalidValue {
                what: format!("{what}[{i}]"),
                value: v,
                expected: "a finite number".into(),
            });
        }
        if i > 0 && v <= values[i - 1] {
            return Err(AnalysisError::NotIncreasing {
                what: what.into(),
                index: i,
                value: v,
            });
        }
    }
    Ok(())
}

/// Checks that `value` is finite and > 0.
pub(crate) fn check_positive(value: f64, what: &str) -> Result<()> {
    asefin_core::check::positive(what, value).map_err(|_| AnalysisError::InvalidValue {
        what: what.into(),
        value,
        expected: asefin_core::check::POSITIVE.into(),
    })?;
    Ok(())
}

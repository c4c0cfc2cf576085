use thiserror::Error;

/// Errors of the shared linear-algebra and atmosphere operations.
///
/// Each variant names the operation or operand (`what`) so that a caller higher up can say
/// which physical quantity was at fault (e.g. "mass matrix", "AIC matrix at k = 0.3").
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum CoreError {
    /// Two operands have incompatible shapes.
    #[error("{what}: dimension mismatch, expected {expected}, found {found}")]
    DimensionMismatch {
        /// The operation or operand.
        what: String,
        /// Expected shape, as text (e.g. "3x3").
        expected: String,
        /// Shape found, as text.
        found: String,
    },
    /// A matrix that must be invertible is singular to working precision.
    #[error("{what} is singular to working precision (reciprocal condition estimate {rcond:.3e})")]
    Singular {
        /// The matrix.
        what: String,
        /// Estimate of the reciprocal condition number (0 for exactly singular).
        rcond: f64,
    },
    /// A matrix that must be symmetric positive definite is not.
    #[error("{what} is not symmetric positive definite")]
    NotPositiveDefinite {
        /// The matrix.
        what: String,
    },
    /// An iterative decomposition did not converge.
    #[error("{what}: no convergence")]
    NoConvergence {
        /// The decomposition.
        what: String,
    },
    /// An eigenvalue that must be positive is not (e.g. a Ritz value ω² ≤ 0 of K φ = ω² M φ:
    /// the structure is a mechanism).
    #[error("{what}: eigenvalue {index} is {eigenvalue:.6e} (expected > 0)")]
    NonPositiveEigenvalue {
        /// The eigenproblem.
        what: String,
        /// 1-based index of the eigenvalue, ascending.
        index: usize,
        /// The eigenvalue found.
        eigenvalue: f64,
    },
    /// An input contains NaN or infinity.
    #[error("{what} contains a non-finite value")]
    NonFinite {
        /// The operand.
        what: String,
    },
    /// A scalar input lies outside the range the model is defined on.
    #[error("{what} = {value} is outside the valid range {range}")]
    OutOfRange {
        /// The quantity (with its unit).
        what: String,
        /// The value given.
        value: f64,
        /// The valid range, as text.
        range: String,
    },
}

/// A value of an input file that a library refuses, named by where it stands in the file: the
/// section (a dotted path such as `modes` or `envelope.methods[1]`), the key, the value as
/// written (`(absent)` for a missing key) and what would be accepted (`expected …`, or a
/// sentence saying what is wrong).
///
/// A library that reads its own keys returns it; the reader of the file (the command line's
/// model file) turns section and key into `file:line:column`, at one place.
///
/// ```
/// use asefin_core::KeyProblem;
/// let p = KeyProblem::new("modes", "hinge_mode", 7, "expected a mode number from 1 to 5");
/// assert_eq!(p.to_string(), "modes.hinge_mode = 7: expected a mode number from 1 to 5");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{section}.{key} = {value}: {expected}")]
pub struct KeyProblem {
    /// The section, a dotted path (`modes`, `aero`, `envelope.methods[1]`).
    pub section: String,
    /// The key in the section (`hinge_mode`).
    pub key: String,
    /// The value given, as text (`(absent)` for a missing key).
    pub value: String,
    /// What would be accepted (`expected …`), or a sentence saying what is wrong.
    pub expected: String,
}

impl KeyProblem {
    /// The problem of `section.key` holding `value`, with what is `expected`.
    pub fn new(
        section: &str,
        key: &str,
        value: impl ToString,
        expected: impl Into<String>,
    ) -> Self {
        Self {
            section: section.into(),
            key: key.into(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }
}

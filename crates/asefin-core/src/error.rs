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

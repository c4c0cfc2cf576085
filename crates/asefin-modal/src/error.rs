//! The error type of asefin-modal.

use asefin_core::CoreError;
use thiserror::Error;

/// Errors of mesh generation, finite-element assembly, modal reduction and modal import.
///
/// Every variant names the offending input field (as the model file or the modal JSON file
/// spells it) and says what was expected, so that the facade can point at the key.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ModalError {
    /// A scalar input is outside its physical range (zero or negative dimension, Poisson ratio
    /// ≥ 0.5, negative mass, …).
    #[error("{field} = {value} is invalid: expected {expected}")]
    InvalidParameter {
        /// The input field, e.g. `fin.span` or `material.poisson`.
        field: String,
        /// The value given.
        value: f64,
        /// What was expected, e.g. "a finite value > 0 \[m\]".
        expected: String,
    },
    /// A count (elements, modes) is outside its range.
    #[error("{field} = {value} is invalid: expected {expected}")]
    InvalidCount {
        /// The input field, e.g. `mesh.chordwise`.
        field: String,
        /// The value given.
        value: usize,
        /// What was expected.
        expected: String,
    },
    /// A grid id does not exist in the mesh.
    #[error("{field}: grid {grid} does not exist (valid grid ids are 1..={max_grid})")]
    UnknownGrid {
        /// The input field that named the grid, e.g. `point_masses[2].grid`.
        field: String,
        /// The grid id given.
        grid: usize,
        /// The largest valid grid id.
        max_grid: usize,
    },
    /// The modal JSON file is not valid JSON or does not match the schema.
    #[error("modal JSON, line {line}, column {column}: {message}")]
    Json {
        /// Line of the error (1-based; 0 when unknown).
        line: usize,
        /// Column of the error (1-based; 0 when unknown).
        column: usize,
        /// serde_json's message (names a missing or unknown field).
        message: String,
    },
    /// A field of a modal model is inconsistent (wrong length, not symmetric, K_cs ≠ 0, …).
    #[error("modal model field `{field}`: {reason}")]
    InvalidModalData {
        /// The JSON field, e.g. `mass` or `shapes[3].w`.
        field: String,
        /// What is wrong and what was expected.
        reason: String,
    },
    /// The structure is a mechanism (zero or negative stiffness eigenvalue with the
    /// transmission output clamped).
    #[error(
        "structure has a mechanism: elastic eigenvalue {index} is ω² = {eigenvalue:.6e} rad²/s² (expected > 0)"
    )]
    Mechanism {
        /// 1-based elastic mode index.
        index: usize,
        /// The eigenvalue ω² [rad²/s²].
        eigenvalue: f64,
    },
    /// A linear-algebra operation failed (e.g. the mass matrix is not positive definite).
    #[error(transparent)]
    Core(#[from] CoreError),
}

/// Result type of asefin-modal.
pub type Result<T, E = ModalError> = std::result::Result<T, E>;

/// `Ok(())` when `value` is finite and > 0, else [`ModalError::InvalidParameter`] naming `field`.
pub(crate) fn positive(field: &str, value: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ModalError::InvalidParameter {
            field: field.into(),
            value,
            expected: format!("a finite value > 0 [{unit}]"),
        })
    }
}

/// `Ok(())` when `value` is finite and ≥ 0, else [`ModalError::InvalidParameter`].
pub(crate) fn non_negative(field: &str, value: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ModalError::InvalidParameter {
            field: field.into(),
            value,
            expected: format!("a finite value >= 0 [{unit}]"),
        })
    }
}

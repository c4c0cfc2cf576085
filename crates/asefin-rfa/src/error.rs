//! The error type of the rational function approximations.

use asefin_core::CoreError;
use thiserror::Error;

/// Errors of the RFA fits and of their outputs.
///
/// Every variant carries the offending value and what was expected, so that the facade can
/// point at the `[rfa]` key or the GAF table entry at fault.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum RfaError {
    /// A lag root is zero, negative or not finite (the lag term would be unstable or undefined).
    #[error("lag root β_{index} = {value} must be positive and finite")]
    NonPositiveLag {
        /// Position of the lag root in the list (0-based).
        index: usize,
        /// The value given [-] (a reduced frequency).
        value: f64,
    },
    /// Two lag roots coincide: their lag terms would be identical columns of the regression.
    #[error(
        "lag roots β_{first} = {first_value} and β_{second} = {second_value} are repeated \
         (relative separation below {tolerance:e}); lag roots must be distinct"
    )]
    RepeatedLag {
        /// Index of the first root.
        first: usize,
        /// Index of the second root.
        second: usize,
        /// Value of the first root.
        first_value: f64,
        /// Value of the second root.
        second_value: f64,
        /// Relative separation required.
        tolerance: f64,
    },
    /// The table has fewer independent real equations than the fit has unknowns per element.
    #[error(
        "{method}: the table gives {equations} independent real equations per element \
         ({frequencies} reduced frequencies) but the fit has {unknowns} unknowns per element; \
         add reduced frequencies or use fewer lag roots / states"
    )]
    NotEnoughData {
        /// The method ("Roger", "minimum-state").
        method: String,
        /// Real equations available per element (2 per k > 0, 1 at k = 0).
        equations: usize,
        /// Unknown real coefficients per element.
        unknowns: usize,
        /// Number of reduced frequencies in the table.
        frequencies: usize,
    },
    /// A GAF entry is NaN or infinite.
    #[error(
        "GAF matrix {index} (k = {reduced_frequency}) has a non-finite entry at ({row}, {col})"
    )]
    NonFiniteGaf {
        /// Index of the matrix in the table.
        index: usize,
        /// Its reduced frequency.
        reduced_frequency: f64,
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
    },
    /// The GAF matrices do not all have the shape of the first one.
    #[error(
        "GAF matrix {index} is {found_rows}x{found_cols}, expected {rows}x{cols} (the shape of matrix 0)"
    )]
    InconsistentShape {
        /// Index of the offending matrix.
        index: usize,
        /// Expected rows.
        rows: usize,
        /// Expected columns.
        cols: usize,
        /// Rows found.
        found_rows: usize,
        /// Columns found.
        found_cols: usize,
    },
    /// The number of reduced frequencies and of GAF matrices differ, or the table is empty.
    #[error(
        "{frequencies} reduced frequencies but {matrices} GAF matrices (expected the same, non-zero number)"
    )]
    CountMismatch {
        /// Reduced frequencies given.
        frequencies: usize,
        /// Matrices given.
        matrices: usize,
    },
    /// A reduced frequency is negative or not finite.
    #[error("reduced frequency k_{index} = {value} must be finite and non-negative")]
    InvalidReducedFrequency {
        /// Index in the table.
        index: usize,
        /// Value given [-].
        value: f64,
    },
    /// The same reduced frequency appears twice in the table.
    #[error(
        "reduced frequency k = {value} appears twice in the table (indices {first} and {second})"
    )]
    RepeatedReducedFrequency {
        /// The value [-].
        value: f64,
        /// First index.
        first: usize,
        /// Second index.
        second: usize,
    },
    /// An exact-fit point is not one of the table's reduced frequencies.
    #[error(
        "exact fit requested at k = {reduced_frequency} but the table has no sample there \
         (nearest k = {nearest}); exact-fit points must be table frequencies"
    )]
    ConstraintPointNotInTable {
        /// The requested reduced frequency [-].
        reduced_frequency: f64,
        /// The nearest table frequency [-].
        nearest: f64,
    },
    /// An option value is out of its valid range (weights, iteration counts, tolerances, states).
    #[error("{what} = {value}: expected {expected}")]
    InvalidOption {
        /// The option (e.g. "weighting.frequency", "states").
        what: String,
        /// The value given, as text.
        value: String,
        /// What is valid, as text.
        expected: String,
    },
    /// A linear-algebra operation failed (e.g. a rank-deficient regression).
    #[error(transparent)]
    LinearAlgebra(#[from] CoreError),
}

/// Result type of asefin-rfa.
pub type Result<T, E = RfaError> = std::result::Result<T, E>;

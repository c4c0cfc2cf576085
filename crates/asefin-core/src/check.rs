//! Scalar range checks: the one implementation of "finite", "finite and > 0" and "finite and
//! ≥ 0" that the input validation of every crate uses.
//!
//! Each check returns the value when it passes, so a validated field reads
//! `let span = check::positive("fin.span [m]", span)?;`, and otherwise
//! [`CoreError::OutOfRange`] with `what` (the caller's name of the quantity, e.g. the model
//! file's key and unit), the value and the range as text: one of [`FINITE`], [`POSITIVE`] or
//! [`NON_NEGATIVE`]. A crate with its own error type maps that variant onto its own
//! "invalid parameter" variant, keeping its field names.
//!
//! ```
//! use asefin_core::{CoreError, check};
//! assert_eq!(check::positive("fin.span [m]", 0.15), Ok(0.15));
//! assert_eq!(check::non_negative("shaft.inertia [kg.m2]", 0.0), Ok(0.0));
//! let err = check::positive("fin.span [m]", -1.0).unwrap_err();
//! assert_eq!(
//!     err,
//!     CoreError::OutOfRange { what: "fin.span [m]".into(), value: -1.0, range: check::POSITIVE.into() }
//! );
//! assert!(check::finite("hinge_x [m]", f64::NAN).is_err());
//! ```

use crate::{CoreError, Result};

/// Range text of [`finite`].
pub const FINITE: &str = "a finite value";
/// Range text of [`positive`].
pub const POSITIVE: &str = "a finite value > 0";
/// Range text of [`non_negative`].
pub const NON_NEGATIVE: &str = "a finite value >= 0";

fn within(what: &str, value: f64, ok: bool, range: &str) -> Result<f64> {
    if ok {
        Ok(value)
    } else {
        Err(CoreError::OutOfRange {
            what: what.into(),
            value,
            range: range.into(),
        })
    }
}

/// `value` when it is finite (not NaN, not ±∞), in whatever unit the caller uses.
///
/// # Errors
/// [`CoreError::OutOfRange`] naming `what`, with range [`FINITE`].
pub fn finite(what: &str, value: f64) -> Result<f64> {
    within(what, value, value.is_finite(), FINITE)
}

/// `value` when it is finite and > 0, in whatever unit the caller uses.
///
/// # Errors
/// [`CoreError::OutOfRange`] naming `what`, with range [`POSITIVE`].
pub fn positive(what: &str, value: f64) -> Result<f64> {
    within(what, value, value.is_finite() && value > 0.0, POSITIVE)
}

/// `value` when it is finite and ≥ 0, in whatever unit the caller uses.
///
/// # Errors
/// [`CoreError::OutOfRange`] naming `what`, with range [`NON_NEGATIVE`].
pub fn non_negative(what: &str, value: f64) -> Result<f64> {
    within(what, value, value.is_finite() && value >= 0.0, NON_NEGATIVE)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each check accepts its range and refuses NaN, ±∞ and the values just outside.
    #[test]
    fn each_check_accepts_its_range_and_nothing_else() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(finite("x", bad).is_err());
            assert!(positive("x", bad).is_err());
            assert!(non_negative("x", bad).is_err());
        }
        assert_eq!(finite("x", -3.0), Ok(-3.0));
        assert!(positive("x", 0.0).is_err());
        assert_eq!(positive("x", f64::MIN_POSITIVE), Ok(f64::MIN_POSITIVE));
        assert_eq!(non_negative("x", 0.0), Ok(0.0));
        assert!(non_negative("x", -f64::MIN_POSITIVE).is_err());
        let err = non_negative("point_masses[0].mass [kg]", -2.0).unwrap_err();
        assert_eq!(
            err.to_string(),
            "point_masses[0].mass [kg] = -2 is outside the valid range a finite value >= 0"
        );
    }
}

//! The error type of asefin-actuator.

use asefin_core::CoreError;
use asefin_sim::SimError;
use asefin_statespace::StateSpaceError;
use thiserror::Error;

/// Errors of the actuator models, topologies, PD design and requirement checks.
///
/// Every variant carries the offending value (or signal) and what was expected, so a caller
/// can point at the model-file key that caused it.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ActuatorError {
    /// A physical parameter is outside its valid range (e.g. a non-positive resistance).
    #[error("{name} = {value} is invalid: expected {expected}")]
    InvalidParameter {
        /// The parameter, with its unit (e.g. `"motor.resistance [ohm]"`).
        name: String,
        /// The value given.
        value: f64,
        /// The valid range, as text.
        expected: String,
    },
    /// A closed loop that must be stable has a pole in the closed right half plane.
    #[error("{what} is unstable: largest pole real part {max_real_part:.6e} 1/s (poles: {poles})")]
    Unstable {
        /// The loop.
        what: String,
        /// Largest real part of the closed-loop poles [1/s].
        max_real_part: f64,
        /// The poles, as text.
        poles: String,
    },
    /// An algebraic loop of the interconnection cannot be solved: I − D·H is singular.
    ///
    /// For the coupled topologies this happens when the effective motor inertia
    /// J_rotor + J_gear − D_hinge,ζ̈/(N²η) is not positive.
    #[error("ill-posed algebraic loop in {what}: {detail}")]
    IllPosedLoop {
        /// The interconnection.
        what: String,
        /// What is singular, with its value.
        detail: String,
    },
    /// A required named signal is missing from a system.
    #[error("system {system} has no {kind} named `{signal}` (has: {available})")]
    MissingSignal {
        /// The system.
        system: String,
        /// `"input"` or `"output"`.
        kind: String,
        /// The signal name looked for.
        signal: String,
        /// The names it does have.
        available: String,
    },
    /// Two blocks of an interconnection use the same signal name.
    #[error("signal name `{signal}` is used by more than one block of {what}")]
    DuplicateSignal {
        /// The interconnection.
        what: String,
        /// The duplicated name.
        signal: String,
    },
    /// A combination of inputs that the model does not support (e.g. a rigid fin for AEM1).
    #[error("{what} is not supported: expected {expected}")]
    Unsupported {
        /// What was asked for.
        what: String,
        /// What is supported instead.
        expected: String,
    },
    /// The PD design found no gains meeting the requirements in the searched range.
    #[error("PD design failed: {reason}")]
    DesignFailed {
        /// Why.
        reason: String,
    },
    /// Writing a plot or file failed.
    #[error("writing {path}: {message}")]
    Output {
        /// The file.
        path: String,
        /// The underlying error.
        message: String,
    },
    /// A linear-algebra operation of asefin-core failed.
    #[error(transparent)]
    Core(#[from] CoreError),
    /// An LTI operation of asefin-statespace failed.
    #[error(transparent)]
    StateSpace(#[from] StateSpaceError),
    /// A failure of asefin-sim (step response) that has no variant of its own here.
    #[error("step response: {message}")]
    Simulation {
        /// The asefin-sim error, as text.
        message: String,
    },
}

/// asefin-sim's errors in this crate's terms: an unstable system, an unknown signal
/// (the system is called `step response`), a bad parameter, core and LTI failures map to the
/// variants of the same meaning; anything else becomes [`ActuatorError::Simulation`].
impl From<SimError> for ActuatorError {
    fn from(e: SimError) -> Self {
        match e {
            SimError::Unstable {
                what,
                max_real_part,
                poles,
            } => ActuatorError::Unstable {
                what,
                max_real_part,
                poles,
            },
            SimError::UnknownSignal {
                kind,
                name,
                available,
            } => ActuatorError::MissingSignal {
                system: "step response".into(),
                kind,
                signal: name,
                available,
            },
            SimError::InvalidParameter {
                name,
                value,
                expected,
            } => ActuatorError::InvalidParameter {
                name,
                value,
                expected,
            },
            SimError::Core(e) => ActuatorError::Core(e),
            SimError::StateSpace(e) => ActuatorError::StateSpace(e),
            other => ActuatorError::Simulation {
                message: other.to_string(),
            },
        }
    }
}

/// Result type of asefin-actuator.
pub type Result<T, E = ActuatorError> = std::result::Result<T, E>;

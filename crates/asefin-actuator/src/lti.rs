//! Named-signal look-ups on the systems of `asefin-statespace`, with this crate's errors
//! (the exact step response of the linear step metrics is asefin-sim's
//! [`asefin_sim::StepMetrics::exact`]).

use crate::{ActuatorError, Result};
use asefin_core::StateSpace;

fn names_list(names: &[String]) -> String {
    names.join(", ")
}

/// Index of input `name` of `sys`, or a [`ActuatorError::MissingSignal`].
pub(crate) fn input_index(sys: &StateSpace, what: &str, name: &str) -> Result<usize> {
    sys.input_index(name)
        .ok_or_else(|| ActuatorError::MissingSignal {
            system: what.into(),
            kind: "input".into(),
            signal: name.into(),
            available: names_list(&sys.input_names),
        })
}

/// Index of output `name` of `sys`, or a [`ActuatorError::MissingSignal`].
pub(crate) fn output_index(sys: &StateSpace, what: &str, name: &str) -> Result<usize> {
    sys.output_index(name)
        .ok_or_else(|| ActuatorError::MissingSignal {
            system: what.into(),
            kind: "output".into(),
            signal: name.into(),
            available: names_list(&sys.output_names),
        })
}

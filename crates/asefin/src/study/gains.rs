//! The controller a study's points fly: with `[controller] gains = "designed"` the PD is
//! designed once, on the base model at its `[flight]`, and every point (a Mach or model-key
//! sweep point, a Monte Carlo sample) flies those gains as given gains, so that the points
//! differ by the swept or sampled quantity only (docs/theory.md: the controller is designed
//! once; docs/studies.md).

use super::Study;
use crate::model::ModelFile;
use crate::pipeline::{Pipeline, Result};
use asefin_actuator::PdController;

impl Study {
    /// The gains every point of this study flies when the base model's `[controller]` has
    /// `gains = "designed"`: designed once, on the base model at its `[flight]` (the design of
    /// `asefin actuator --design`), so that the points differ by the swept or sampled quantity
    /// only, not by their controllers (docs/theory.md: the controller is designed once).
    /// `None` for given gains, for a study without servo loops (no `[actuator]`, or none of the
    /// `stability`, `margins`, `step` analyses), and for a study of the `[controller]`'s own
    /// keys (`controller.design_damping_ratio`, …), whose points each design their own. A flight
    /// sweep's points share the base pipeline, so they fly this design too.
    ///
    /// # Errors
    /// The base model's design failure (which constraint, what was required, what was reached).
    pub fn flown_gains(&self, base: &Pipeline) -> Result<Option<PdController>> {
        let designed = self.model.actuator.is_some()
            && self
                .model
                .controller
                .as_ref()
                .is_some_and(|c| c.gains == asefin_actuator::GainSource::Designed);
        // Only the servo loops fly gains: a flutter-only study designs nothing.
        let flies_loops = ["stability", "margins", "step"]
            .iter()
            .any(|a| self.wants(a));
        let keys: Vec<&str> = match &self.monte_carlo {
            Some(mc) => mc.keys.iter().map(String::as_str).collect(),
            None => vec![self.section.parameter.as_str()],
        };
        if !designed || !flies_loops || keys.iter().any(|k| k.starts_with("controller.")) {
            return Ok(None);
        }
        Ok(Some(base.actuator_parameters()?.controller))
    }
}

/// `model` flying `gains` (the study's [`Study::flown_gains`]) as given gains, the
/// `[controller]`'s derivative filter kept; unchanged without.
pub(super) fn flying(mut model: ModelFile, gains: Option<PdController>) -> ModelFile {
    if let (Some(pd), Some(c)) = (gains, model.controller.as_mut()) {
        *c = asefin_actuator::ControllerSection::given(
            pd.kp(),
            pd.kd(),
            pd.derivative_time_constant(),
        );
    }
    model
}

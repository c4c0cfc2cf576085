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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::tests::{model_path, study_file, tmp};
    use super::*;

    /// A Mach sweep of a model with designed gains flies the gains designed once on the base
    /// model at its `[flight]` (docs/theory.md): its margins at Mach 1.5 equal those of the
    /// point's model with those gains typed in as given gains (a second path, through
    /// `asefin margins`' own function), and those gains differ from a design at Mach 1.5 itself
    /// (what each point used to fly).
    #[test]
    fn a_mach_sweep_flies_the_base_models_designed_gains() {
        // Under the modal-build counter's lock, so the counting tests' counts stay their own.
        crate::pipeline::tests::modal_builds_of(mach_sweep_flies_the_base_design);
    }

    fn mach_sweep_flies_the_base_design() {
        let d = tmp("mach-gains");
        let p = study_file(
            &d,
            &format!(
                "[study]\nmodel = \"{}\"\nparameter = \"mach\"\nvalues = [1.5]\nanalyses = [\"margins\"]\n",
                model_path()
            ),
        );
        let study = Study::from_path(&p).unwrap();
        let run = study.run(None).unwrap();
        let gains = run.designed_gains.unwrap();
        let base = Pipeline::new(study.model.clone());
        assert_eq!(gains, base.actuator_parameters().unwrap().controller);
        let point = &run.into_points().unwrap()[0];
        let at_mach = study.point_model(1.5).unwrap();
        let redesigned = Pipeline::new(at_mach.clone())
            .actuator_parameters()
            .unwrap()
            .controller;
        assert!(
            (redesigned.kp() / gains.kp() - 1.0).abs() > 0.01,
            "{redesigned:?} vs {gains:?}"
        );
        let given = flying(at_mach, Some(gains));
        let reports = crate::analyses::loop_margins(&Pipeline::new(given)).unwrap();
        for (i, r) in reports.iter().enumerate() {
            let m = &r.stability.margins;
            assert_eq!(
                point.gain_margin_db.unwrap()[i],
                m.gain_margin_db,
                "{}",
                r.name
            );
            assert_eq!(
                point.phase_margin_deg.unwrap()[i],
                m.phase_margin_deg,
                "{}",
                r.name
            );
            assert_eq!(
                point.closed_loop_stable.unwrap()[i],
                r.stability.stable,
                "{}",
                r.name
            );
        }
    }
}

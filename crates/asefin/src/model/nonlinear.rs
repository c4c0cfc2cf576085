//! `[nonlinearities]` (asefin-analysis' [`NonlinearitiesSection`], which checks its own values):
//! the checks that need other sections — Coulomb friction needs the actuator's viscous part,
//! freeplay the `[shaft]`.

use super::{ModelError, ModelFile};
use asefin_analysis::limit_cycles::NonlinearitiesSection;

impl ModelFile {
    /// Checks `[nonlinearities]`, when present: its own values, then friction against
    /// `[actuator]` and freeplay against `[shaft]`.
    pub(super) fn check_nonlinearities(&self) -> Result<(), ModelError> {
        let Some(n) = &self.nonlinearities else {
            return Ok(());
        };
        NonlinearitiesSection::check(n).map_err(|p| self.located(p))?;
        let s = "nonlinearities";
        if n.coulomb_friction > 0.0
            && self
                .actuator
                .as_ref()
                .is_some_and(|a| a.viscous_damping.is_nan() || a.viscous_damping <= 0.0)
        {
            return Err(self.invalid(
                s,
                "coulomb_friction",
                n.coulomb_friction,
                "Coulomb friction needs a viscous part: set [actuator] viscous_damping > 0",
            ));
        }
        if n.freeplay_deg > 0.0 && self.shaft.is_none() {
            return Err(self.invalid(
                s,
                "freeplay_deg",
                n.freeplay_deg,
                "freeplay sits in the hinge-shaft torsion: a [shaft] section with torsional_stiffness is needed",
            ));
        }
        Ok(())
    }
}

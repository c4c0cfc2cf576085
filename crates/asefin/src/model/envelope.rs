//! `[envelope]` of the model file: asefin-analysis' [`EnvelopeSection`] (the grid, the
//! methods per Mach range, the flight envelope, the requirements; it checks its own values)
//! and [`EnvelopeMethods`] (the method of each grid Mach). This module checks what needs the
//! other sections: `[aero]` for the methods and piston theory, `[actuator]` and
//! `[controller]` for the loops and a per-point gain schedule.

use super::{ModelError, ModelFile};
use asefin_aero::AeroMethod;
use asefin_analysis::envelope::{EnvelopeMethods, EnvelopeSection, EnvelopeTopology, GainSchedule};

impl ModelFile {
    /// The `[envelope]` section, or the error naming it as required for `asefin envelope`.
    pub fn envelope_section(&self) -> Result<&EnvelopeSection, ModelError> {
        self.envelope
            .as_ref()
            .ok_or_else(|| self.missing("envelope", "for asefin envelope"))
    }

    /// The method of each envelope Mach, from `[[envelope.methods]]` and `[aero]`.
    pub fn envelope_methods(&self) -> EnvelopeMethods<'_> {
        EnvelopeMethods {
            envelope: self.envelope.as_ref(),
            aero: self.aero.as_ref(),
        }
    }

    /// Checks `[envelope]` (called by the model's validation).
    pub(super) fn validate_envelope(&self) -> Result<(), ModelError> {
        let Some(e) = &self.envelope else {
            return Ok(());
        };
        if self.aero.is_none() {
            return Err(self.missing("aero", "for [envelope] (panels and reduced frequencies)"));
        }
        e.check_grid_axes().map_err(|p| self.located(p))?;
        let methods = self.envelope_methods();
        methods.check_ranges(e).map_err(|p| self.located(p))?;
        if let Some(a) = &self.aero
            && a.method() != AeroMethod::PistonTheory
            && e.methods
                .iter()
                .any(|r| r.method == Some(AeroMethod::PistonTheory))
            && let Err(problem) = a.piston_theory().check()
        {
            return Err(self.invalid(
                "aero",
                "order",
                a.order,
                &format!("the piston theory of [[envelope.methods]]: {problem}"),
            ));
        }
        for (i, m) in e.machs().into_iter().enumerate() {
            methods.check_mach(e, i, m).map_err(|p| self.located(p))?;
        }
        e.check_flight_envelope().map_err(|p| self.located(p))?;
        e.check_requirements().map_err(|p| self.located(p))?;
        e.check_sweep().map_err(|p| self.located(p))?;
        if e.loop_margins == Some(true) && (self.actuator.is_none() || self.controller.is_none()) {
            return Err(self.invalid(
                "envelope",
                "loop_margins",
                true,
                "expected [actuator] and [controller] sections for the AEM1/AEM2 margins",
            ));
        }
        if let Some(t) = &e.topologies {
            let flown = t.iter().any(|t| *t != EnvelopeTopology::Locked);
            if t.is_empty() {
                return Err(self.invalid(
                    "envelope",
                    "topologies",
                    "[]",
                    "expected at least one of \"locked\", \"aem1\", \"aem2\"",
                ));
            }
            if flown && (self.actuator.is_none() || self.controller.is_none()) {
                return Err(self.invalid(
                    "envelope",
                    "topologies",
                    format!("{t:?}").to_lowercase(),
                    "expected [actuator] and [controller] sections for the AEM1/AEM2 loops (or topologies = [\"locked\"])",
                ));
            }
            if flown && e.loop_margins == Some(false) {
                return Err(self.invalid(
                    "envelope",
                    "loop_margins",
                    false,
                    "expected true (or no key) with AEM1/AEM2 in topologies",
                ));
            }
        }
        let r = &e.requirements;
        if !(r.command_deg.is_finite() && r.command_deg > 0.0 && r.command_deg <= 90.0) {
            return Err(self.invalid(
                "envelope.requirements",
                "command_deg",
                r.command_deg,
                "expected a commanded deflection in (0, 90] deg",
            ));
        }
        if e.gain_schedule == GainSchedule::PerPoint
            && self.controller.as_ref().is_none_or(|c| !c.is_designed())
        {
            return Err(self.invalid(
                "envelope",
                "gain_schedule",
                "per-point",
                "expected [controller] gains = \"designed\" (given gains are the same at every point)",
            ));
        }
        Ok(())
    }
}

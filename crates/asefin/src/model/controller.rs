//! `[controller]`: the PD position controller G = K_P + K_D s (eq 23), with an optional
//! derivative filter, whose gains are either given in the file or designed on the rigid-fin
//! model the way the paper designs them (eqs 22–24, asefin-actuator's `design_pd`).
//!
//! ```toml
//! [controller]
//! gains = "designed"              # K_P, K_D placed on the rigid model against Table 1
//! design_damping_ratio = 0.8      # ζ of the placed dominant pair [-]
//! design_settling_time = 0.030    # s: the settling time the design aims at (Table 1: 50 ms)
//! ```
//!
//! With `gains = "given"` (the default) `kp` and `kd` are required and used as written. With
//! `gains = "designed"` they must be absent: the pipeline designs them once, at the model's
//! nominal `[flight]` condition (the rigid fin with its steady aerodynamic hinge stiffness, the
//! design model of FWTF1), and every loop at every flight condition then flies those gains —
//! the controller is designed once, not rescheduled. A study point that changes `[flight]` or
//! the fin is a new model, so its gains are designed again for it.

use asefin_actuator::PdController;
use asefin_actuator::design::PdDesignSpec;
use serde::{Deserialize, Serialize};

/// Where the PD gains come from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GainSource {
    /// `kp`, `kd` (and `derivative_time_constant`) as written in the file.
    #[default]
    Given,
    /// Designed on the rigid-fin model at the nominal flight condition
    /// (`asefin actuator --design`), from `design_damping_ratio` and `design_settling_time`.
    Designed,
}

/// `[controller]` of the model file.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerSection {
    /// `"given"` (default: `kp`, `kd` from the file) or `"designed"` (placed on the rigid
    /// model; `kp`, `kd` must then be absent).
    #[serde(default)]
    pub gains: GainSource,
    /// Proportional gain K_P [V/rad] (`gains = "given"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kp: Option<f64>,
    /// Derivative gain K_D [V·s/rad] (`gains = "given"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kd: Option<f64>,
    /// Derivative filter time constant τ \[s\] of K_D s/(τ s + 1); absent = the ideal PD of
    /// eq (23). With designed gains the design includes the filter.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub derivative_time_constant: Option<f64>,
    /// Damping ratio ζ of the dominant closed-loop pair the design places [-] (0 < ζ < 1;
    /// default 0.8).
    #[serde(default = "default_design_damping_ratio")]
    pub design_damping_ratio: f64,
    /// Settling time (2 % band) the design aims at \[s\] (default 0.030: Table 1 asks 50 ms;
    /// the margin covers the power-limited slow-down).
    #[serde(default = "default_design_settling_time")]
    pub design_settling_time: f64,
}

fn default_design_damping_ratio() -> f64 {
    PdDesignSpec::default().damping_ratio
}
fn default_design_settling_time() -> f64 {
    PdDesignSpec::default().settling_time_target
}

impl ControllerSection {
    /// A section with given gains (ideal PD when `derivative_time_constant` is `None`).
    pub fn given(kp: f64, kd: f64, derivative_time_constant: Option<f64>) -> Self {
        Self {
            gains: GainSource::Given,
            kp: Some(kp),
            kd: Some(kd),
            derivative_time_constant,
            design_damping_ratio: default_design_damping_ratio(),
            design_settling_time: default_design_settling_time(),
        }
    }

    /// The controller of given gains; `Ok(None)` for designed gains (the pipeline designs them).
    ///
    /// # Errors
    /// The controller's own check ([`PdController::new`]) of gains that are not finite or a
    /// filter that is not positive (a model file refuses them first, located at the line).
    pub fn given_controller(&self) -> Result<Option<PdController>, asefin_actuator::ActuatorError> {
        match (self.gains, self.kp, self.kd) {
            (GainSource::Given, Some(kp), Some(kd)) => {
                PdController::new(kp, kd, self.derivative_time_constant).map(Some)
            }
            _ => Ok(None),
        }
    }

    /// Whether the gains are designed (`gains = "designed"`), not given.
    pub fn is_designed(&self) -> bool {
        self.gains == GainSource::Designed
    }

    /// The design spec of designed gains: asefin-actuator's default (Table 1: 2 % band,
    /// 2 % steady-state error, 1° and 15° steps) with this section's ζ, settling target and
    /// derivative filter.
    pub fn design_spec(&self) -> PdDesignSpec {
        PdDesignSpec {
            damping_ratio: self.design_damping_ratio,
            settling_time_target: self.design_settling_time,
            derivative_time_constant: self.derivative_time_constant,
            ..PdDesignSpec::default()
        }
    }

    /// Checks the section: (key, value, what is expected) of the first bad key.
    pub(crate) fn check(&self) -> Result<(), (&'static str, String, String)> {
        // The gains and the filter are checked by the controller's own constructor, once: its
        // error names the key.
        let checked = |kp: f64, kd: f64| {
            PdController::new(kp, kd, self.derivative_time_constant).map_err(|e| {
                let key = match asefin_actuator::file_key(&e) {
                    Some("kp") => "kp",
                    Some("kd") => "kd",
                    _ => "derivative_time_constant",
                };
                let value = match key {
                    "kp" => kp.to_string(),
                    "kd" => kd.to_string(),
                    _ => self
                        .derivative_time_constant
                        .map_or(String::new(), |t| t.to_string()),
                };
                let expected = match key {
                    "derivative_time_constant" => {
                        "expected a finite time > 0 s (absent = ideal PD)"
                    }
                    _ => "expected a finite number",
                };
                (key, value, expected.to_string())
            })
        };
        match self.gains {
            GainSource::Given => {
                for (key, v) in [("kp", self.kp), ("kd", self.kd)] {
                    if v.is_none() {
                        return Err((
                            key,
                            "missing".into(),
                            "expected a number (required with gains = \"given\", the default; or set gains = \"designed\")"
                                .into(),
                        ));
                    }
                }
                checked(self.kp.unwrap_or_default(), self.kd.unwrap_or_default())?;
            }
            GainSource::Designed => {
                for (key, v) in [("kp", self.kp), ("kd", self.kd)] {
                    if let Some(x) = v {
                        return Err((
                            key,
                            x.to_string(),
                            "expected no value: gains = \"designed\" designs K_P and K_D on the rigid model (remove the key, or set gains = \"given\")"
                                .into(),
                        ));
                    }
                }
                // The filter of the designed PD (its gains are the design's).
                checked(0.0, 0.0)?;
            }
        }
        let z = self.design_damping_ratio;
        if !(z.is_finite() && z > 0.0 && z < 1.0) {
            return Err((
                "design_damping_ratio",
                z.to_string(),
                "expected 0 < ζ < 1".into(),
            ));
        }
        let ts = self.design_settling_time;
        if !(ts.is_finite() && ts > 0.0 && ts <= 10.0) {
            return Err((
                "design_settling_time",
                ts.to_string(),
                "expected a settling time in (0, 10] s".into(),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> ControllerSection {
        toml::from_str(text).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn given_gains_are_the_files_and_designed_gains_need_none() {
        let c = parse("kp = 1300.0\nkd = 10.0\nderivative_time_constant = 1.3e-3\n");
        assert_eq!(c.gains, GainSource::Given);
        let pd = c
            .given_controller()
            .ok()
            .flatten()
            .unwrap_or_else(|| panic!("given"));
        assert_eq!((pd.kp(), pd.kd()), (1300.0, 10.0));
        assert_eq!(pd.derivative_time_constant(), Some(1.3e-3));
        assert!(c.check().is_ok());

        let d = parse("gains = \"designed\"\ndesign_settling_time = 0.02\n");
        assert!(d.given_controller().is_ok_and(|c| c.is_none()));
        // Bad gains set on the typed model (not through the file's check) stay an error, not a
        // design.
        let mut bad = c;
        bad.kp = Some(f64::NAN);
        assert!(bad.given_controller().is_err());
        assert!(d.check().is_ok());
        let spec = d.design_spec();
        assert_eq!(spec.settling_time_target, 0.02);
        assert_eq!(spec.damping_ratio, 0.8);
        assert_eq!(spec.derivative_time_constant, None);
    }

    #[test]
    fn contradictory_or_missing_gains_name_the_key() {
        let e = parse("gains = \"designed\"\nkp = 100.0\n")
            .check()
            .unwrap_err();
        assert_eq!(e.0, "kp");
        assert!(e.2.contains("designs K_P and K_D"), "{}", e.2);
        let e = parse("kd = 1.0\n").check().unwrap_err();
        assert_eq!(e.0, "kp");
        let e = parse("gains = \"designed\"\ndesign_damping_ratio = 1.2\n")
            .check()
            .unwrap_err();
        assert_eq!(e.0, "design_damping_ratio");
        let e = parse("gains = \"designed\"\ndesign_settling_time = 0.0\n")
            .check()
            .unwrap_err();
        assert_eq!(e.0, "design_settling_time");
        assert!(toml::from_str::<ControllerSection>("gains = \"tuned\"\n").is_err());
    }
}

//! The `[actuator]` and `[controller]` sections of a model file, owned here with the
//! parameters they describe, so the model file deserializes straight into this crate's types and
//! each value is checked once, by this crate ([`ActuatorSection::validate`],
//! [`PdController::new`], [`ControllerSection::check`]), with errors naming the file's key
//! ([`file_key`], [`KeyProblem`]).
//!
//! `[actuator]` is one flat table (motor, transmission and power limits, as a catalogue lists
//! them). `[controller]` ([`ControllerSection`]) is the PD position controller
//! G = K_P + K_D s (eq 23), with an optional derivative filter, whose gains are either given in
//! the file or designed on the rigid-fin model the way the paper designs them (eqs 22–24,
//! [`crate::design::design_pd`]):
//!
//! ```toml
//! [controller]
//! gains = "designed"              # K_P, K_D placed on the rigid model against Table 1
//! design_damping_ratio = 0.8      # ζ of the placed dominant pair [-]
//! design_settling_time = 0.030    # s: the settling time the design aims at (Table 1: 50 ms)
//! ```
//!
//! With `gains = "given"` (the default) `kp` and `kd` are required and used as written. With
//! `gains = "designed"` they must be absent: the caller (the facade's `Pipeline`) designs them
//! once, at the model's
//! nominal `[flight]` condition (the rigid fin with its steady aerodynamic hinge stiffness, the
//! design model of FWTF1), and every loop at every flight condition then flies those gains —
//! the controller is designed once, not rescheduled. A study point that changes `[flight]` or
//! the fin is a new model, so its gains are designed again for it.
//!
//! ```
//! use asefin_actuator::{ActuatorSection, PdController};
//! let section = ActuatorSection {
//!     resistance: 1.0, inductance: 3e-4, torque_constant: 0.04, back_emf_constant: 0.04,
//!     rotor_inertia: 1e-5, gear_inertia: 0.0, viscous_damping: 0.0, gear_ratio: 50.0,
//!     efficiency: 1.2, voltage_limit: 24.0, current_limit: 10.0,
//!     current_loop_bandwidth_hz: None,
//! };
//! let e = section.validate().unwrap_err();
//! assert_eq!(asefin_actuator::file_key(&e), Some("efficiency"));
//! let controller = PdController::new(100.0, 1.0, None).unwrap();
//! assert!(ActuatorSection { efficiency: 0.9, ..section }.parameters(controller).is_ok());
//! ```

use crate::design::PdDesignSpec;
use crate::{
    ActuatorError, ActuatorParameters, DcMotor, PdController, PowerLimits, Result, Transmission,
};
use asefin_core::KeyProblem;
use serde::{Deserialize, Serialize};

/// The model file's section of [`ControllerSection`], named in its [`KeyProblem`]s.
const SECTION: &str = "controller";

/// `[actuator]`: DC motor, transmission and power limits (eqs 19–22) in one flat table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorSection {
    /// Armature resistance R \[Ω\].
    pub resistance: f64,
    /// Armature inductance L \[H\].
    pub inductance: f64,
    /// Torque constant K_t [N·m/A].
    pub torque_constant: f64,
    /// Back-EMF constant K_b [V·s/rad].
    pub back_emf_constant: f64,
    /// Rotor inertia J_rotor [kg·m²].
    pub rotor_inertia: f64,
    /// Gear inertia reflected to the motor J_gear@motor [kg·m²] (default 0).
    #[serde(default)]
    pub gear_inertia: f64,
    /// Viscous damping at the motor c [N·m·s/rad] (default 0).
    #[serde(default)]
    pub viscous_damping: f64,
    /// Combined speed-reduction ratio N [-] (θ_m = N θ_fin, eq 19).
    pub gear_ratio: f64,
    /// Combined transmission efficiency η [-], 0 < η ≤ 1 (default 1).
    #[serde(default = "default_efficiency")]
    pub efficiency: f64,
    /// Drive voltage limit \[V\].
    pub voltage_limit: f64,
    /// Motor current limit \[A\].
    pub current_limit: f64,
    /// Bandwidth of the drive's current loop \[Hz\] (absent: infinite, the current held at the
    /// limit exactly; docs/theory.md §7.3.2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub current_loop_bandwidth_hz: Option<f64>,
}

fn default_efficiency() -> f64 {
    1.0
}

impl ActuatorSection {
    /// The motor of the section.
    pub fn motor(&self) -> DcMotor {
        DcMotor {
            resistance: self.resistance,
            inductance: self.inductance,
            torque_constant: self.torque_constant,
            back_emf_constant: self.back_emf_constant,
            rotor_inertia: self.rotor_inertia,
            viscous_damping: self.viscous_damping,
        }
    }

    /// The transmission of the section.
    pub fn transmission(&self) -> Transmission {
        Transmission {
            gear_ratio: self.gear_ratio,
            efficiency: self.efficiency,
            gear_inertia: self.gear_inertia,
        }
    }

    /// The power limits of the section.
    pub fn limits(&self) -> PowerLimits {
        PowerLimits {
            voltage_limit: self.voltage_limit,
            current_limit: self.current_limit,
            current_loop_bandwidth: self
                .current_loop_bandwidth_hz
                .map(|f| 2.0 * std::f64::consts::PI * f),
        }
    }

    /// Checks the motor, the transmission and the limits (the one check of these values).
    ///
    /// # Errors
    /// [`ActuatorError::InvalidParameter`] naming the parameter; [`file_key`] gives its key.
    pub fn validate(&self) -> Result<()> {
        self.motor().validate()?;
        self.transmission().validate()?;
        crate::components::check_limits(&self.limits())
    }

    /// The actuator parameters of the section with the controller `controller`, checked.
    ///
    /// # Errors
    /// As [`ActuatorParameters::validate`].
    pub fn parameters(&self, controller: PdController) -> Result<ActuatorParameters> {
        let params = ActuatorParameters {
            motor: self.motor(),
            transmission: self.transmission(),
            controller,
            limits: self.limits(),
        };
        params.validate()?;
        Ok(params)
    }
}

/// The model-file key of an invalid parameter (`"resistance"`, `"efficiency"`, `"kp"`,
/// `"derivative_time_constant"`, …), for errors that point at the file's line.
pub fn file_key(error: &ActuatorError) -> Option<&str> {
    let ActuatorError::InvalidParameter { name, .. } = error else {
        return None;
    };
    // "motor.resistance [ohm]" → "resistance"; a name without a "section." prefix is no key.
    let (path, _) = name.split_once(' ').unwrap_or((name, ""));
    path.split_once('.').map(|(_, key)| key)
}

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

/// The PD gains of a checked `[controller]` ([`ControllerSection::gains`]): the model file's one
/// choice between gains it gives and gains designed on the rigid model.
#[derive(Debug, Clone, PartialEq)]
pub enum Gains {
    /// `gains = "given"`: the controller of `kp`, `kd` and `derivative_time_constant`.
    Given(PdController),
    /// `gains = "designed"`: what the design of K_P and K_D aims at (the caller designs them,
    /// [`crate::design::design_pd`]).
    Designed(PdDesignSpec),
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

    /// Checks the section.
    ///
    /// # Errors
    /// As [`ControllerSection::gains`].
    pub fn check(&self) -> std::result::Result<(), KeyProblem> {
        self.gains().map(|_| ())
    }

    /// The section's gains, checked: the controller of `kp`, `kd` and the filter (each checked
    /// by [`PdController::new`]) or the spec of the design; the design's ζ and settling time are
    /// checked here.
    ///
    /// # Errors
    /// The first bad key of `[controller]`, with its value and what is expected.
    ///
    /// ```
    /// use asefin_actuator::{ControllerSection, Gains};
    /// let given = ControllerSection::given(1300.0, 10.0, None);
    /// let Ok(Gains::Given(pd)) = given.gains() else { panic!("given gains") };
    /// assert_eq!((pd.kp(), pd.kd()), (1300.0, 10.0));
    /// let e = ControllerSection { kp: Some(f64::NAN), ..given }.gains().unwrap_err();
    /// assert_eq!(e.key, "kp");
    /// ```
    pub fn gains(&self) -> std::result::Result<Gains, KeyProblem> {
        // The gains and the filter are checked by the controller's own constructor, once: its
        // error names the key.
        let checked = |kp: f64, kd: f64| {
            PdController::new(kp, kd, self.derivative_time_constant).map_err(|e| {
                let key = match file_key(&e) {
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
                KeyProblem::new(SECTION, key, value, expected)
            })
        };
        let gains = match self.gains {
            GainSource::Given => {
                for (key, v) in [("kp", self.kp), ("kd", self.kd)] {
                    if v.is_none() {
                        return Err(KeyProblem::new(
                            SECTION,
                            key,
                            "missing",
                            "expected a number (required with gains = \"given\", the default; or set gains = \"designed\")",
                        ));
                    }
                }
                Gains::Given(checked(
                    self.kp.unwrap_or_default(),
                    self.kd.unwrap_or_default(),
                )?)
            }
            GainSource::Designed => {
                for (key, v) in [("kp", self.kp), ("kd", self.kd)] {
                    if let Some(x) = v {
                        return Err(KeyProblem::new(
                            SECTION,
                            key,
                            x,
                            "expected no value: gains = \"designed\" designs K_P and K_D on the rigid model (remove the key, or set gains = \"given\")",
                        ));
                    }
                }
                // The filter of the designed PD (its gains are the design's).
                checked(0.0, 0.0)?;
                Gains::Designed(self.design_spec())
            }
        };
        let z = self.design_damping_ratio;
        if !(z.is_finite() && z > 0.0 && z < 1.0) {
            return Err(KeyProblem::new(
                SECTION,
                "design_damping_ratio",
                z,
                "expected 0 < ζ < 1",
            ));
        }
        let ts = self.design_settling_time;
        if !(ts.is_finite() && ts > 0.0 && ts <= 10.0) {
            return Err(KeyProblem::new(
                SECTION,
                "design_settling_time",
                ts,
                "expected a settling time in (0, 10] s",
            ));
        }
        Ok(gains)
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
        let Ok(Gains::Given(pd)) = c.gains() else {
            panic!("given")
        };
        assert_eq!((pd.kp(), pd.kd()), (1300.0, 10.0));
        assert_eq!(pd.derivative_time_constant(), Some(1.3e-3));
        assert!(c.check().is_ok());

        let d = parse("gains = \"designed\"\ndesign_settling_time = 0.02\n");
        // Bad gains set on the typed model (not through the file) stay an error, not a design.
        let mut bad = c;
        bad.kp = Some(f64::NAN);
        assert!(bad.gains().is_err());
        let Ok(Gains::Designed(spec)) = d.gains() else {
            panic!("designed")
        };
        assert_eq!(spec, d.design_spec());
        assert_eq!(spec.settling_time_target, 0.02);
        assert_eq!(spec.damping_ratio, 0.8);
        assert_eq!(spec.derivative_time_constant, None);
    }

    #[test]
    fn contradictory_or_missing_gains_name_the_key() {
        let e = parse("gains = \"designed\"\nkp = 100.0\n")
            .check()
            .unwrap_err();
        assert_eq!(e.key, "kp");
        assert!(e.expected.contains("designs K_P and K_D"), "{}", e.expected);
        let e = parse("kd = 1.0\n").check().unwrap_err();
        assert_eq!(e.key, "kp");
        let e = parse("gains = \"designed\"\ndesign_damping_ratio = 1.2\n")
            .check()
            .unwrap_err();
        assert_eq!(e.key, "design_damping_ratio");
        let e = parse("gains = \"designed\"\ndesign_settling_time = 0.0\n")
            .check()
            .unwrap_err();
        assert_eq!(e.key, "design_settling_time");
        assert!(toml::from_str::<ControllerSection>("gains = \"tuned\"\n").is_err());
    }
}

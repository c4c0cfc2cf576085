//! The `[actuator]` and `[controller]` sections of a model file, owned here with the
//! parameters they describe, so the model file deserializes straight into this crate's types and
//! each value is checked once, by this crate ([`ActuatorSection::validate`],
//! [`PdController::new`]), with errors naming the file's key ([`file_key`]).
//!
//! `[actuator]` is one flat table (motor, transmission and power limits, as a catalogue lists
//! them); `[controller]` is [`PdController`] itself (`kp`, `kd`, `derivative_time_constant`).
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

use crate::{
    ActuatorError, ActuatorParameters, DcMotor, PdController, PowerLimits, Result, Transmission,
};
use serde::{Deserialize, Serialize};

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

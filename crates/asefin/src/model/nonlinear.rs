//! The `[nonlinearities]` section: freeplay in the hinge-shaft torsion, Coulomb friction and
//! a speed limit at the motor, and the settings of the limit-cycle time march (`asefin lco`).

use super::{ModelError, ModelFile};
use serde::{Deserialize, Serialize};

/// `[nonlinearities]`: actuator nonlinearities beyond the power limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NonlinearitiesSection {
    /// δ, half the freeplay gap, ±δ about the preload position, in the torsion between the
    /// transmission output and the fin root (the `[shaft]` spring) \[deg\]. Default 0.
    #[serde(default)]
    pub freeplay_deg: f64,
    /// The centre of the gap \[deg\], |preload| ≤ δ. Default 0.
    #[serde(default)]
    pub preload_deg: f64,
    /// Contact stiffness outside the gap over the `[shaft] torsional_stiffness` \[-\].
    /// Default 1.
    #[serde(default = "one")]
    pub contact_stiffness_ratio: f64,
    /// Coulomb friction torque at the motor \[N·m\] (needs `[actuator] viscous_damping` > 0).
    /// Default 0.
    #[serde(default)]
    pub coulomb_friction: f64,
    /// Breakaway (static) friction at the motor \[N·m\], ≥ `coulomb_friction`; default equal
    /// to it.
    #[serde(default)]
    pub breakaway_friction: Option<f64>,
    /// Motor speed limit \[rad/s\] at the motor; 0 = none. Default 0.
    #[serde(default)]
    pub motor_speed_limit: f64,
    /// Time step of the limit-cycle time march \[s\]. Default 1e-4.
    #[serde(default = "default_step")]
    pub time_step: f64,
    /// Length of the first limit-cycle time march \[s\]; each march is lengthened until its
    /// outcome is decided (sustained, decayed, diverged) or its cap (docs/theory.md §7,
    /// "March outcome"). Default 1.
    #[serde(default = "one")]
    pub march_duration: f64,
}

fn one() -> f64 {
    1.0
}

fn default_step() -> f64 {
    1e-4
}

impl Default for NonlinearitiesSection {
    fn default() -> Self {
        Self {
            freeplay_deg: 0.0,
            preload_deg: 0.0,
            contact_stiffness_ratio: 1.0,
            coulomb_friction: 0.0,
            breakaway_friction: None,
            motor_speed_limit: 0.0,
            time_step: default_step(),
            march_duration: 1.0,
        }
    }
}

impl NonlinearitiesSection {
    /// The breakaway torque F_s \[N·m\] (the Coulomb value when not given).
    pub fn breakaway(&self) -> f64 {
        self.breakaway_friction.unwrap_or(self.coulomb_friction)
    }
}

impl ModelFile {
    /// Checks `[nonlinearities]`: δ ≥ 0, |preload| ≤ δ, ratio ≥ 0, friction ≥ 0 with a
    /// viscous part, breakaway ≥ Coulomb, speed limit ≥ 0, time step and duration > 0, a
    /// `[shaft]` for freeplay.
    pub(super) fn check_nonlinearities(&self) -> Result<(), ModelError> {
        let Some(n) = &self.nonlinearities else {
            return Ok(());
        };
        let s = "nonlinearities";
        let nonneg = |key: &str, v: f64| -> Result<(), ModelError> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(self.invalid(s, key, v, "expected a non-negative finite number"))
            }
        };
        nonneg("freeplay_deg", n.freeplay_deg)?;
        nonneg("contact_stiffness_ratio", n.contact_stiffness_ratio)?;
        nonneg("coulomb_friction", n.coulomb_friction)?;
        nonneg("motor_speed_limit", n.motor_speed_limit)?;
        if !(n.preload_deg.is_finite() && n.preload_deg.abs() <= n.freeplay_deg) {
            return Err(self.invalid(
                s,
                "preload_deg",
                n.preload_deg,
                &format!(
                    "expected |preload_deg| <= freeplay_deg = {} (the gap must contain the neutral position)",
                    n.freeplay_deg
                ),
            ));
        }
        if let Some(b) = n.breakaway_friction
            && !(b.is_finite() && b >= n.coulomb_friction)
        {
            return Err(self.invalid(
                s,
                "breakaway_friction",
                b,
                &format!(
                    "expected a value >= coulomb_friction = {}",
                    n.coulomb_friction
                ),
            ));
        }
        for (key, v) in [
            ("time_step", n.time_step),
            ("march_duration", n.march_duration),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(self.invalid(
                    s,
                    key,
                    v,
                    "expected a positive finite number of seconds",
                ));
            }
        }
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

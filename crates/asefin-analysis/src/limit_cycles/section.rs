//! The model file's `[nonlinearities]` section: freeplay in the hinge-shaft torsion, Coulomb
//! friction and a speed limit at the motor, and the settings of the limit-cycle time march,
//! checked once here ([`NonlinearitiesSection::check`]) and turned into the [`LcoElements`] of
//! [`super::limit_cycles`] ([`NonlinearitiesSection::elements`]).
//!
//! ```
//! use asefin_analysis::limit_cycles::NonlinearitiesSection;
//! let n = NonlinearitiesSection { freeplay_deg: 0.1, ..NonlinearitiesSection::default() };
//! assert!(n.check().is_ok());
//! let e = n.elements(187.7);
//! assert!((e.freeplay.half_gap - 0.1_f64.to_radians()).abs() < 1e-15);
//! assert_eq!(e.freeplay.contact_stiffness, 187.7); // contact_stiffness_ratio = 1
//! assert!(e.friction.is_none());
//! let bad = NonlinearitiesSection { preload_deg: 0.2, ..n };
//! assert_eq!(bad.check().unwrap_err().key, "preload_deg");
//! ```

use super::LcoElements;
use asefin_core::KeyProblem;
use asefin_sim::{Freeplay, MotorFriction, SimOptions};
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

    /// Checks the section's own values: non-negative gap, contact ratio, friction and speed
    /// limit, the preload inside the gap, breakaway ≥ Coulomb friction, a positive step and
    /// march duration. (That friction needs the actuator's viscous part, and freeplay the
    /// `[shaft]`, is the model file's check: it needs those sections.)
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check(&self) -> Result<(), KeyProblem> {
        let s = "nonlinearities";
        let n = self;
        let nonneg = |key: &str, v: f64| -> Result<(), KeyProblem> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(KeyProblem::new(
                    s,
                    key,
                    v,
                    "expected a non-negative finite number",
                ))
            }
        };
        nonneg("freeplay_deg", n.freeplay_deg)?;
        nonneg("contact_stiffness_ratio", n.contact_stiffness_ratio)?;
        nonneg("coulomb_friction", n.coulomb_friction)?;
        nonneg("motor_speed_limit", n.motor_speed_limit)?;
        if !(n.preload_deg.is_finite() && n.preload_deg.abs() <= n.freeplay_deg) {
            return Err(KeyProblem::new(
                s,
                "preload_deg",
                n.preload_deg,
                format!(
                    "expected |preload_deg| <= freeplay_deg = {} (the gap must contain the neutral position)",
                    n.freeplay_deg
                ),
            ));
        }
        if let Some(b) = n.breakaway_friction
            && !(b.is_finite() && b >= n.coulomb_friction)
        {
            return Err(KeyProblem::new(
                s,
                "breakaway_friction",
                b,
                format!(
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
                return Err(KeyProblem::new(
                    s,
                    key,
                    v,
                    "expected a positive finite number of seconds",
                ));
            }
        }
        Ok(())
    }

    /// The nonlinear elements of the section for a shaft of torsional stiffness
    /// `torsional_stiffness` [N·m/rad]: the gap ±δ about the preload in radians, the contact
    /// stiffness `contact_stiffness_ratio` × K, the motor friction and speed limit when given,
    /// and the first march's duration and step.
    pub fn elements(&self, torsional_stiffness: f64) -> LcoElements {
        let k0 = torsional_stiffness;
        let friction =
            (self.coulomb_friction > 0.0 || self.motor_speed_limit > 0.0).then(|| MotorFriction {
                coulomb: self.coulomb_friction,
                breakaway: self.breakaway(),
                speed_limit: (self.motor_speed_limit > 0.0).then_some(self.motor_speed_limit),
            });
        LcoElements {
            freeplay: Freeplay {
                half_gap: self.freeplay_deg.to_radians(),
                preload: self.preload_deg.to_radians(),
                contact_stiffness: self.contact_stiffness_ratio * k0,
                nominal_stiffness: k0,
            },
            friction,
            march: SimOptions::new(self.march_duration, self.time_step),
        }
    }
}

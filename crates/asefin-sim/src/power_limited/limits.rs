//! The drive's limits and regimes: [`PowerLimits`] (V_lim, I_lim), the [`LimiterRegime`]s
//! between switches (see the limiter semantics of the [`super`] module docs) and the
//! [`RegimeSwitch`] record.

use crate::error::{Result, positive};
use serde::{Deserialize, Serialize};

/// The drive's power limits (the paper: 24 V and 10 A): the supply voltage V_lim and the
/// current I_lim that the current-limiting drive holds.
///
/// Semantics (module docs, "Limiter semantics"): the applied voltage never exceeds
/// |V| ≤ V_lim; the current is held at |i| = I_lim whenever holding it needs at most V_lim,
/// otherwise it exceeds I_lim and the run reports the over-current time. Used by
/// [`super::PowerLimitedLoop`]; asefin-actuator's `ActuatorParameters` carries one (re-exported
/// as `asefin_actuator::PowerLimits`) for the torque–speed checks of Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PowerLimits {
    /// Drive voltage limit |V| ≤ V_lim \[V\].
    pub voltage_limit: f64,
    /// Armature current limit |i| ≤ i_lim \[A\].
    pub current_limit: f64,
    /// Bandwidth ω_c of the drive's current loop \[rad/s\]; `None` (the default): infinite,
    /// the current held at I_lim exactly from the moment it is reached. With a finite
    /// bandwidth the drive applies V_c = V_hold + K(±I_lim − i), K = ω_c/B\[i, V\] (so
    /// di/dt = ω_c(±I_lim − i)), whenever that is below (above) the clipped demand.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub current_loop_bandwidth: Option<f64>,
}

impl PowerLimits {
    /// The paper's power limits: 24 V and 10 A.
    pub const PAPER: PowerLimits = PowerLimits {
        voltage_limit: 24.0,
        current_limit: 10.0,
        current_loop_bandwidth: None,
    };

    /// Checks both limits, and the current loop's bandwidth when given, are finite and > 0.
    ///
    /// # Errors
    /// [`crate::SimError::InvalidParameter`] naming `voltage_limit [V]`, `current_limit [A]` or
    /// `current_loop_bandwidth [rad/s]`.
    pub fn validate(&self) -> Result<()> {
        positive("voltage_limit [V]", self.voltage_limit)?;
        positive("current_limit [A]", self.current_limit)?;
        match self.current_loop_bandwidth {
            Some(w) => positive("current_loop_bandwidth [rad/s]", w),
            None => Ok(()),
        }
    }
}

/// The regime of the drive between two switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LimiterRegime {
    /// V = V_d, no limit active (code 0 in the `limiter_regime` signal).
    Linear,
    /// V = +V_lim (code 1).
    VoltagePositive,
    /// V = −V_lim (code −1).
    VoltageNegative,
    /// i = +I_lim held, V = V_hold (code 2); with a current loop of finite bandwidth, the
    /// loop acting: V = V_hold + K(I_lim − i).
    CurrentPositive,
    /// i = −I_lim held, V = V_hold (code −2); with a finite loop V = V_hold − K(I_lim + i).
    CurrentNegative,
    /// The supply cannot hold the current: the hold voltage (at i ≥ +I_lim), or a finite
    /// loop's V_c+, is below −V_lim; V = −V_lim (code 3). With the exact hold i > +I_lim.
    OverCurrentPositive,
    /// The mirror image: the hold voltage (at i ≤ −I_lim), or V_c−, above +V_lim;
    /// V = +V_lim (code −3). With the exact hold i < −I_lim.
    OverCurrentNegative,
}

pub(crate) const REGIMES: [LimiterRegime; 7] = [
    LimiterRegime::Linear,
    LimiterRegime::VoltagePositive,
    LimiterRegime::VoltageNegative,
    LimiterRegime::CurrentPositive,
    LimiterRegime::CurrentNegative,
    LimiterRegime::OverCurrentPositive,
    LimiterRegime::OverCurrentNegative,
];

impl LimiterRegime {
    /// Numeric code recorded in the `limiter_regime` signal.
    pub fn code(self) -> f64 {
        match self {
            LimiterRegime::Linear => 0.0,
            LimiterRegime::VoltagePositive => 1.0,
            LimiterRegime::VoltageNegative => -1.0,
            LimiterRegime::CurrentPositive => 2.0,
            LimiterRegime::CurrentNegative => -2.0,
            LimiterRegime::OverCurrentPositive => 3.0,
            LimiterRegime::OverCurrentNegative => -3.0,
        }
    }

    pub(crate) fn index(self) -> usize {
        REGIMES.iter().position(|&r| r == self).unwrap_or(0)
    }

    /// Which linear dynamics: 0 = closed (V = V_d), 1 = open (V = constant), 2 = current hold.
    pub(crate) fn dynamics(self) -> usize {
        match self {
            LimiterRegime::Linear => 0,
            LimiterRegime::CurrentPositive | LimiterRegime::CurrentNegative => 2,
            _ => 1,
        }
    }

    /// The constant voltage of the open-dynamics regimes \[V\] (0 otherwise).
    pub(crate) fn constant_voltage(self, limit: f64) -> f64 {
        match self {
            LimiterRegime::VoltagePositive | LimiterRegime::OverCurrentNegative => limit,
            LimiterRegime::VoltageNegative | LimiterRegime::OverCurrentPositive => -limit,
            _ => 0.0,
        }
    }

    /// True when the voltage sits at a rail.
    pub fn voltage_saturated(self) -> bool {
        self.dynamics() == 1
    }

    /// True when the current is held at ±I_lim.
    pub fn current_limited(self) -> bool {
        self.dynamics() == 2
    }
}

/// One regime switch of a power-limited run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RegimeSwitch {
    /// Switch time \[s\].
    pub time: f64,
    /// Regime before.
    pub from: LimiterRegime,
    /// Regime after.
    pub to: LimiterRegime,
}

//! The power-limited loop: the names of the limiter's plant signals ([`LoopSignals`]), the
//! structure checks of [`PowerLimitedLoop::new`], and the loop with V = V_d (no limits) as a
//! linear system, the reference the limited run tends to as the limits grow.

use super::affine::Affine;
use super::limits::PowerLimits;
use crate::command::Command;
use crate::error::{Result, SimError};
use crate::history::TimeHistory;
use crate::linear::{input_index, simulate_linear_piecewise};
use crate::options::SimOptions;
use asefin_core::{Mat, StateSpace};
use serde::{Deserialize, Serialize};

/// Names of the plant signals that the limiter uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoopSignals {
    /// Input carrying the command θ_com \[rad\]. Default `theta_com`.
    pub command: String,
    /// Optional input carrying θ̇_com \[rad/s\] (for a PD on the error with derivative of the
    /// command). Default `None`.
    pub command_rate: Option<String>,
    /// Input carrying the applied motor voltage V \[V\]. Default `voltage`.
    pub voltage: String,
    /// Output carrying the controller's demanded voltage V_d \[V\]. Default `voltage_demand`.
    pub voltage_demand: String,
    /// State that is the armature current i \[A\]. Default `current`.
    pub current_state: String,
}

impl Default for LoopSignals {
    fn default() -> Self {
        Self {
            command: "theta_com".into(),
            command_rate: None,
            voltage: "voltage".into(),
            voltage_demand: "voltage_demand".into(),
            current_state: "current".into(),
        }
    }
}

/// A linear plant closed through a power-limited drive (see the module docs for the exact
/// semantics). Built by [`PowerLimitedLoop::new`], which checks the structure.
#[derive(Debug, Clone)]
pub struct PowerLimitedLoop {
    pub(super) plant: StateSpace,
    command_input: usize,
    pub(super) command_rate_input: Option<usize>,
    pub(super) voltage_input: usize,
    voltage_demand_output: usize,
    pub(super) current_state: usize,
    pub(super) limits: PowerLimits,
}

pub(super) fn invalid(reason: String) -> SimError {
    SimError::InvalidLoop {
        reason: format!("power-limited loop: {reason}"),
    }
}

impl PowerLimitedLoop {
    /// Builds the loop from a plant and the names of its limiter signals.
    ///
    /// Inputs of the plant other than the command, command rate and voltage are held at 0.
    ///
    /// # Errors
    /// [`SimError::UnknownSignal`] for a name not in the plant; [`SimError::InvalidLoop`] when
    /// the demanded voltage has feedthrough from the applied voltage (an algebraic loop through
    /// the limiter), or the voltage does not drive the current state directly
    /// (B\[current, voltage\] ≤ 0); [`SimError::InvalidParameter`] for non-positive limits.
    pub fn new(plant: StateSpace, signals: &LoopSignals, limits: PowerLimits) -> Result<Self> {
        limits.validate()?;
        let command_input = input_index(&plant, &signals.command)?;
        let command_rate_input = signals
            .command_rate
            .as_deref()
            .map(|n| input_index(&plant, n))
            .transpose()?;
        let voltage_input = input_index(&plant, &signals.voltage)?;
        let voltage_demand_output =
            plant
                .output_index(&signals.voltage_demand)
                .ok_or_else(|| SimError::UnknownSignal {
                    kind: "output".into(),
                    name: signals.voltage_demand.clone(),
                    available: plant.output_names.join(", "),
                })?;
        let current_state =
            plant
                .state_index(&signals.current_state)
                .ok_or_else(|| SimError::UnknownSignal {
                    kind: "state".into(),
                    name: signals.current_state.clone(),
                    available: plant.state_names.join(", "),
                })?;
        if voltage_input == command_input || Some(voltage_input) == command_rate_input {
            return Err(invalid(
                "the voltage input must differ from the command inputs".into(),
            ));
        }
        let feedthrough = plant.d[(voltage_demand_output, voltage_input)];
        if feedthrough != 0.0 {
            return Err(invalid(format!(
                "output `{}` has feedthrough {feedthrough} from input `{}`; the demanded voltage must not depend on the applied one",
                signals.voltage_demand, signals.voltage
            )));
        }
        let b_iv = plant.b[(current_state, voltage_input)];
        if b_iv.is_nan() || b_iv <= 0.0 {
            return Err(invalid(format!(
                "B[{}, {}] = {b_iv}; the voltage must drive the current state (expected 1/L > 0)",
                signals.current_state, signals.voltage
            )));
        }
        Ok(Self {
            plant,
            command_input,
            command_rate_input,
            voltage_input,
            voltage_demand_output,
            current_state,
            limits,
        })
    }

    /// The current loop's gain K = ω_c/B\[i, V\] \[V/A\] of the limits' bandwidth (`None`:
    /// infinite bandwidth, the exact hold).
    pub(super) fn current_loop_gain(&self) -> Option<f64> {
        let b_iv = self.plant.b[(self.current_state, self.voltage_input)];
        self.limits.current_loop_bandwidth.map(|w| w / b_iv)
    }

    /// The linear plant.
    pub fn plant(&self) -> &StateSpace {
        &self.plant
    }

    /// The limits.
    pub fn limits(&self) -> PowerLimits {
        self.limits
    }

    /// The same loop with other limits.
    pub fn with_limits(mut self, limits: PowerLimits) -> Result<Self> {
        limits.validate()?;
        self.limits = limits;
        Ok(self)
    }

    pub(super) fn command_channels(&self) -> Vec<usize> {
        std::iter::once(self.command_input)
            .chain(self.command_rate_input)
            .collect()
    }

    /// V_d as an affine function of (x, command channels).
    pub(super) fn voltage_demand_affine(&self) -> Affine {
        let p = &self.plant;
        let o = self.voltage_demand_output;
        Affine {
            xs: (0..p.nstates()).map(|j| p.c[(o, j)]).collect(),
            us: self
                .command_channels()
                .iter()
                .map(|&j| p.d[(o, j)])
                .collect(),
            c: 0.0,
        }
    }

    /// V_hold = −(a_i·x + b_i,com·u)/b_i,V as an affine function.
    pub(super) fn hold_voltage_affine(&self) -> Affine {
        let p = &self.plant;
        let i = self.current_state;
        let biv = p.b[(i, self.voltage_input)];
        Affine {
            xs: (0..p.nstates()).map(|j| -p.a[(i, j)] / biv).collect(),
            us: self
                .command_channels()
                .iter()
                .map(|&j| -p.b[(i, j)] / biv)
                .collect(),
            c: 0.0,
        }
    }

    /// The voltage V_hold \[V\] that keeps di/dt = 0 at state `x` with command `command` \[rad\]
    /// and command rate `command_rate` \[rad/s\] (ignored without that input); for the motor
    /// equation L di/dt = V − R i − K_b ω_m it is R i + K_b ω_m.
    pub fn hold_voltage(&self, x: &[f64], command: f64, command_rate: f64) -> f64 {
        self.hold_voltage_affine().eval(x, &[command, command_rate])
    }

    /// The loop with V = V_d (no limits) as a linear system: inputs the command (and command
    /// rate), outputs every plant output followed by `voltage_applied` \[V\]; same states.
    pub fn linear_closed_loop(&self) -> Result<StateSpace> {
        let p = &self.plant;
        let (n, np) = (p.nstates(), p.noutputs());
        let ch = self.command_channels();
        let vd = self.voltage_demand_affine();
        let bv = self.voltage_input;
        let a = Mat::from_fn(n, n, |i, j| p.a[(i, j)] + p.b[(i, bv)] * vd.xs[j]);
        let b = Mat::from_fn(n, ch.len(), |i, j| {
            p.b[(i, ch[j])] + p.b[(i, bv)] * vd.us[j]
        });
        let c = Mat::from_fn(np + 1, n, |i, j| {
            if i < np {
                p.c[(i, j)] + p.d[(i, bv)] * vd.xs[j]
            } else {
                vd.xs[j]
            }
        });
        let d = Mat::from_fn(np + 1, ch.len(), |i, j| {
            if i < np {
                p.d[(i, ch[j])] + p.d[(i, bv)] * vd.us[j]
            } else {
                vd.us[j]
            }
        });
        let mut outputs = p.output_names.clone();
        outputs.push("voltage_applied".into());
        let inputs: Vec<String> = ch.iter().map(|&j| p.input_names[j].clone()).collect();
        Ok(StateSpace::new(a, b, c, d)?.with_names(p.state_names.clone(), inputs, outputs)?)
    }

    /// Linear simulation of [`PowerLimitedLoop::linear_closed_loop`] with the command (and its
    /// piecewise-constant rate) — the reference the limited run tends to as the limits grow.
    pub fn simulate_unlimited(
        &self,
        command: &Command,
        options: &SimOptions,
    ) -> Result<TimeHistory> {
        let sys = self.linear_closed_loop()?;
        let theta = command.to_piecewise()?;
        let rate = theta.derivative();
        let mut signals = vec![theta];
        if self.command_rate_input.is_some() {
            signals.push(rate);
        }
        simulate_linear_piecewise(&sys, &signals, options)
    }
}

//! # asefin-sim
//!
//! Time simulation of asefin's closed loops — the rigid-fin design loop (eq 24), AEM1 and
//! AEM2 — as in the paper's "Numerical simulations" section (Figs 7–17):
//!
//! - [`simulate_linear`]: any [`asefin_core::StateSpace`] by exact discretization (matrix
//!   exponential of the augmented generator, zero- or first-order hold; module `exact`
//!   internals, [`Hold`]);
//! - [`simulate_power_limited`]: a [`PowerLimitedLoop`] — a linear plant with inputs
//!   \[θ_com, (θ̇_com), V\] and outputs including the PD's `voltage_demand` — with the drive
//!   voltage clipped to ±V_lim and the current held within ±I_lim by a current-limiting drive
//!   (exact semantics in [`power_limited`]); integrated exactly within each linear regime by
//!   matrix exponentials, regime switches located to machine precision by Newton's method on
//!   Taylor series of the switching functions;
//! - [`simulate_nonlinear`]: a [`NonlinearLoop`] — a linear plant closed through freeplay
//!   in a torsion spring ([`Freeplay`]) and Coulomb friction with stick–slip and a speed limit
//!   at the motor ([`MotorFriction`]), exact within each regime, switches located on the
//!   switching surfaces (module [`nonlinear`]);
//! - commands ([`Command`]: step, ramp, doublet, sampled/CSV);
//! - [`StepMetrics`] ([`step`]): the one step-metrics type, evaluated exactly from a state space
//!   ([`StepMetrics::exact`], the PD design and Table 1 checks of asefin-actuator) or from a
//!   simulated history ([`StepMetrics::from_history`], [`StepMetrics::from_limited`]);
//! - [`detect_limit_cycle`] ([`LimitCycle`]), [`StepSummary`] (the JSON of `asefin step`),
//!   a CSV writer into any `Write` on [`TimeHistory`], JSON by serde (the `asefin` facade writes
//!   the files and draws the plots).
//!
//! The power limit of the paper is 24 V / 10 A ([`PowerLimits::PAPER`]; this crate owns the
//! type, asefin-actuator re-exports it).
//!
//! ```
//! use asefin_core::{Mat, StateSpace};
//! use asefin_sim::*;
//! // DC motor (R, L, K_t = K_b, J, c) driving a rigid load through N, PD on the output angle:
//! // states [i, θ_m, ω_m]; inputs [θ_com, V]; outputs [θ = θ_m/N, V_d, i].
//! let (r, l, k, j, c, n, kp, kd) = (1.0, 3e-4, 0.04, 2e-5, 1e-5, 80.0, 300.0, 4.0);
//! let a = Mat::from_fn(3, 3, |p, q| [[-r / l, 0.0, -k / l], [0.0, 0.0, 1.0], [k / j, 0.0, -c / j]][p][q]);
//! let b = Mat::from_fn(3, 2, |p, q| if p == 0 && q == 1 { 1.0 / l } else { 0.0 });
//! let cm = Mat::from_fn(3, 3, |p, q| [[0.0, 1.0 / n, 0.0], [0.0, -kp / n, -kd / n], [1.0, 0.0, 0.0]][p][q]);
//! let d = Mat::from_fn(3, 2, |p, q| if p == 1 && q == 0 { kp } else { 0.0 });
//! let plant = StateSpace::new(a, b, cm, d).unwrap().with_names(
//!     ["current", "motor_angle", "motor_speed"],
//!     ["theta_com", "voltage"],
//!     ["fin_angle", "voltage_demand", "current"],
//! ).unwrap();
//! let lp = PowerLimitedLoop::new(plant, &LoopSignals::default(), PowerLimits::PAPER).unwrap();
//! let step = Command::Step { amplitude: 15f64.to_radians(), start_time: 0.0 };
//! let sim = simulate_power_limited(&lp, &step, &SimOptions::new(0.2, 1e-4)).unwrap();
//! let v = sim.history.signal("voltage_applied").unwrap();
//! let i = sim.history.signal("current").unwrap();
//! assert!(v.iter().all(|v| v.abs() <= 24.0 + 1e-9) && i.iter().all(|i| i.abs() <= 10.0 + 1e-9));
//! assert!(sim.voltage_saturated_time > 0.0);
//! let m = StepMetrics::from_limited(&sim, "fin_angle", 15f64.to_radians(), 0.0).unwrap();
//! assert!(m.steady_state_error_percent() < 2.0);
//! ```

#![cfg_attr(test, allow(clippy::unwrap_used))]

mod command;
mod error;
mod exact;
mod history;
mod limit_cycle;
mod linear;
pub mod nonlinear;
mod options;
pub mod power_limited;
pub mod step;

pub use command::{Command, PiecewiseLinear};
pub use error::{Result, SimError};
pub use history::{Signal, TimeHistory};
pub use limit_cycle::{
    LimitCycle, LimitCycleOptions, MarchDecision, MarchOutcome, MarchVerdict, Trend,
    detect_limit_cycle, march_until_decided,
};
pub use linear::{simulate_linear, simulate_linear_piecewise};
pub use nonlinear::{
    DriveSignals, Freeplay, MotorFriction, MotorRegime, NonlinearLoop, NonlinearRegime,
    NonlinearSignals, NonlinearSimulation, NonlinearSwitch, simulate_nonlinear,
};
pub use options::{Hold, SimOptions};
pub use power_limited::{
    LimitedSimulation, LimiterRegime, LoopSignals, PowerLimitedLoop, PowerLimits, RegimeSwitch,
    simulate_power_limited,
};
pub use step::{DEFAULT_SETTLING_BAND, StepMetrics, StepSummary, format_poles};

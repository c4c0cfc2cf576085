//! Step-response metrics: the one [`StepMetrics`] type of asefin, for the requirements of
//! the paper's Table 1 (settling time, 2 % steady-state error) and the step figures (Figs 7,
//! 12, 15, 16).
//!
//! One set of definitions (r the commanded step, y the response, y_f its final value, times
//! from the step):
//! - steady-state error: |r − y_f|/|r|, a fraction \[-\];
//! - settling time: the time after which |y − y_f| ≤ band·|y_f| for good \[s\];
//! - overshoot: max(0, max(y·sgn y_f) − |y_f|)/|y_f|, a fraction \[-\];
//! - rise time: 10 % → 90 % of y_f, first crossings \[s\];
//! - peak: the extreme of y in the direction of y_f, and its time.
//!
//! Fractions are stored; percent appears only where text is printed
//! ([`StepMetrics::overshoot_percent`], [`StepMetrics::steady_state_error_percent`], the JSON
//! of [`StepSummary`]).
//!
//! Two evaluators fill it:
//! - [`StepMetrics::exact`] (module `exact`): from a stable state space, y_f = DC gain × r,
//!   the response sampled exactly, the settling time refined by bisection on the exact
//!   response (the PD design and Table 1 checks of asefin-actuator);
//! - [`StepMetrics::from_samples`] / [`StepMetrics::from_history`] /
//!   [`StepMetrics::from_limited`] (module `sampled`): from a simulated time history, y_f the
//!   mean of its last 10 %, crossings interpolated linearly between samples, limiter times of a
//!   power-limited run (`asefin step`, `cargo xtask validate`).

mod exact;
mod sampled;
mod summary;

pub use exact::format_poles;
pub use summary::StepSummary;

use serde::{Deserialize, Serialize};

/// The settling band of the paper's Table 1 (2 % of the final value) \[-\]: the band of the
/// sampled evaluators.
pub const DEFAULT_SETTLING_BAND: f64 = 0.02;

/// Step-response metrics of one signal (definitions in the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepMetrics {
    /// The commanded step r \[signal unit; rad for angles\].
    pub amplitude: f64,
    /// Final value y_f \[signal unit\]: DC gain × r (exact) or the mean of the last 10 % of the
    /// record (sampled).
    pub final_value: f64,
    /// Steady-state error |r − y_f|/|r| \[-\] (a fraction).
    pub steady_state_error: f64,
    /// Settling band as a fraction of |y_f| \[-\].
    pub settling_band: f64,
    /// Time from the step after which |y − y_f| ≤ band·|y_f| for good \[s\]; `None` when the
    /// response is outside the band at the end of the horizon.
    pub settling_time: Option<f64>,
    /// Overshoot max(0, max(y·sgn y_f) − |y_f|)/|y_f| \[-\] (a fraction).
    pub overshoot: f64,
    /// 10 %–90 % rise time \[s\] (`None` if 90 % is never reached).
    pub rise_time: Option<f64>,
    /// Peak value: the extreme of y in the direction of y_f \[signal unit\].
    pub peak_value: f64,
    /// Time of the peak \[s\] (from the start of the record).
    pub peak_time: f64,
    /// Time with the drive voltage at ±V_lim \[s\] (0 for a linear response).
    pub voltage_saturated_time: f64,
    /// Time with the current held at ±I_lim \[s\] (0 for a linear response).
    pub current_limited_time: f64,
}

impl StepMetrics {
    /// The overshoot in percent of the final value \[%\] (for printing).
    pub fn overshoot_percent(&self) -> f64 {
        100.0 * self.overshoot
    }

    /// The steady-state error in percent of the command \[%\] (for printing):
    /// 100·|r − y_f|/|r|, from the amplitude and the final value.
    pub fn steady_state_error_percent(&self) -> f64 {
        100.0 * (self.amplitude - self.final_value).abs() / self.amplitude.abs()
    }
}

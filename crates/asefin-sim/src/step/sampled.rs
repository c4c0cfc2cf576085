//! The sampled evaluator of [`StepMetrics`]: metrics of a simulated time history (linear or
//! power limited), with the final value the mean of the last 10 % of the record and the
//! crossings (rise, settling) interpolated linearly between samples; the settling band is
//! [`DEFAULT_SETTLING_BAND`] (Table 1's 2 %).

use super::{DEFAULT_SETTLING_BAND, StepMetrics};
use crate::error::{Result, SimError};
use crate::history::{TimeHistory, crossing};
use crate::power_limited::LimitedSimulation;

impl StepMetrics {
    /// Metrics of `response` (sampled at `time`) to a step to `target` applied at `step_time`
    /// \[s\]; the limiter times are zero.
    ///
    /// # Errors
    /// [`SimError::DimensionMismatch`] for unequal lengths or fewer than 2 samples;
    /// [`SimError::InvalidParameter`] for a zero target or a zero final value.
    pub fn from_samples(
        time: &[f64],
        response: &[f64],
        target: f64,
        step_time: f64,
    ) -> Result<Self> {
        if time.len() != response.len() || time.len() < 2 {
            return Err(SimError::DimensionMismatch {
                what: "step-metrics samples".into(),
                expected: format!("≥ 2 samples and as many times as values ({})", time.len()),
                found: response.len().to_string(),
            });
        }
        if !(target.is_finite() && target != 0.0) {
            return Err(SimError::InvalidParameter {
                name: "step target".into(),
                value: target,
                expected: "a finite non-zero step".into(),
            });
        }
        let n = time.len();
        let tail = (n / 10).max(1);
        let yf = response[n - tail..].iter().sum::<f64>() / tail as f64;
        if !(yf.is_finite() && yf != 0.0) {
            return Err(SimError::InvalidParameter {
                name: "final value of the response".into(),
                value: yf,
                expected: "a finite non-zero value".into(),
            });
        }
        let sign = yf.signum();
        let z: Vec<f64> = response.iter().map(|v| v * sign).collect();
        let zf = yf.abs();
        let first_cross = |level: f64| -> Option<f64> {
            if z[0] >= level {
                return Some(time[0]);
            }
            (0..n - 1)
                .find(|&k| z[k] < level && z[k + 1] >= level)
                .map(|k| crossing(time, &z, k, level))
        };
        let rise_time = match (first_cross(0.1 * zf), first_cross(0.9 * zf)) {
            (Some(a), Some(b)) => Some(b - a),
            _ => None,
        };
        let band = DEFAULT_SETTLING_BAND * zf;
        let outside = |k: usize| (z[k] - zf).abs() > band;
        let settling_time = if outside(n - 1) {
            None
        } else {
            match (0..n).rev().find(|&k| outside(k)) {
                None => Some(0.0_f64.max(time[0] - step_time)),
                Some(k) => {
                    let level = if z[k] > zf { zf + band } else { zf - band };
                    Some(crossing(time, &z, k, level) - step_time)
                }
            }
        };
        let (kmax, zmax) =
            z.iter().enumerate().fold(
                (0, f64::NEG_INFINITY),
                |acc, (k, &v)| if v > acc.1 { (k, v) } else { acc },
            );
        Ok(Self {
            amplitude: target,
            final_value: yf,
            steady_state_error: ((target - yf) / target).abs(),
            settling_band: DEFAULT_SETTLING_BAND,
            settling_time,
            overshoot: ((zmax - zf) / zf).max(0.0),
            rise_time,
            peak_value: zmax * sign,
            peak_time: time[kmax],
            voltage_saturated_time: 0.0,
            current_limited_time: 0.0,
        })
    }

    /// Metrics of signal `output` of a (linear) history.
    ///
    /// # Errors
    /// [`SimError::UnknownSignal`] for a signal not in `history`; as
    /// [`StepMetrics::from_samples`].
    pub fn from_history(
        history: &TimeHistory,
        output: &str,
        target: f64,
        step_time: f64,
    ) -> Result<Self> {
        Self::from_samples(&history.time, history.signal(output)?, target, step_time)
    }

    /// Metrics of signal `output` of a power-limited run, with its limiter times.
    ///
    /// # Errors
    /// As [`StepMetrics::from_history`].
    pub fn from_limited(
        sim: &LimitedSimulation,
        output: &str,
        target: f64,
        step_time: f64,
    ) -> Result<Self> {
        Self::from_history(&sim.history, output, target, step_time)
            .map(|m| m.with_limiter_times(sim))
    }

    /// These metrics with the limiter times of the power-limited run `sim`.
    pub fn with_limiter_times(mut self, sim: &LimitedSimulation) -> Self {
        self.voltage_saturated_time = sim.voltage_saturated_time;
        self.current_limited_time = sim.current_limited_time;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the second-order step response 1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t),
    /// overshoot exp(−πζ/√(1−ζ²)) at t_p = π/ω_d (Ogata, Modern Control Engineering, §5-3).
    #[test]
    fn second_order_step_metrics_match_closed_forms() {
        let (zeta, wn) = (0.3_f64, 50.0_f64);
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let time: Vec<f64> = (0..=20000).map(|k| k as f64 * 1e-4).collect();
        let y: Vec<f64> = time
            .iter()
            .map(|&t| {
                1.0 - (-zeta * wn * t).exp()
                    * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin())
            })
            .collect();
        let m = StepMetrics::from_samples(&time, &y, 1.0, 0.0).unwrap();
        let os = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
        assert!((m.overshoot - os).abs() < 1e-5, "{} vs {os}", m.overshoot);
        assert!((m.overshoot_percent() - 100.0 * os).abs() < 1e-3);
        assert!((m.peak_time - std::f64::consts::PI / wd).abs() < 2e-4);
        assert!(m.steady_state_error < 1e-8);
        assert!(m.steady_state_error_percent() < 1e-6);
        // 2 % settling: the envelope bound 4/(ζω) = 0.267 s is an upper estimate.
        let ts = m.settling_time.unwrap();
        assert!(ts > 0.15 && ts < 4.0 / (zeta * wn), "{ts}");
        // Brute-force check of the settling definition.
        let after = time
            .iter()
            .zip(&y)
            .filter(|(t, _)| **t > ts + 1e-4)
            .all(|(_, v)| (v - 1.0).abs() <= 0.02 + 1e-12);
        assert!(after);
    }
}

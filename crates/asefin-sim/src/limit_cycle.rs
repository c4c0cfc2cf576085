//! Limit-cycle detection on the tail of a simulated signal (the AEM2 oscillation of the
//! paper's Figs 16–17).
//!
//! On the tail of the record (default the last half), the signal minus its tail mean is cut
//! at its upward zero crossings (interpolated); each full cycle gives an amplitude
//! (max − min)/2 from the samples, the frequency is (cycles)/(last − first crossing), and the
//! growth rate σ \[1/s\] is the least-squares slope of ln(amplitude) against cycle mid-time.
//! The trend is Growing/Decaying when the amplitude changes by more than `trend_tolerance`
//! (relative) over the tail, Sustained otherwise.

use crate::history::crossing;
use serde::{Deserialize, Serialize};

/// Whether an oscillation grows, decays or holds its amplitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Trend {
    /// Amplitude grows by more than the tolerance over the analysed tail.
    Growing,
    /// Amplitude decays by more than the tolerance.
    Decaying,
    /// Amplitude holds within the tolerance: a limit cycle.
    Sustained,
}

/// A detected oscillation on the tail of a signal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LimitCycle {
    /// Half peak-to-peak amplitude of the last full cycle \[deg\].
    pub amplitude_deg: f64,
    /// Oscillation frequency \[Hz\].
    pub frequency_hz: f64,
    /// Grows, decays or holds.
    pub trend: Trend,
    /// Exponential growth rate σ of the amplitude \[1/s\] (negative = decaying).
    pub growth_rate: f64,
    /// Number of full cycles analysed.
    pub cycles: usize,
    /// Mean of the signal over the tail \[deg\].
    pub mean_deg: f64,
}

/// Options of [`detect_limit_cycle`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitCycleOptions {
    /// Fraction of the record (at its end) analysed, in (0, 1]. Default 0.5.
    pub tail_fraction: f64,
    /// Smallest amplitude reported \[rad\]. Default 1e-4 rad (0.0057°).
    pub min_amplitude: f64,
    /// Fewest full cycles needed. Default 3.
    pub min_cycles: usize,
    /// Relative amplitude change over the tail separating Sustained from Growing/Decaying.
    /// Default 0.05.
    pub trend_tolerance: f64,
}

impl Default for LimitCycleOptions {
    fn default() -> Self {
        Self {
            tail_fraction: 0.5,
            min_amplitude: 1e-4,
            min_cycles: 3,
            trend_tolerance: 0.05,
        }
    }
}

/// Looks for an oscillation in the tail of the angle signal `y` \[rad\] sampled at `time` (see
/// the module docs); `None` when there are fewer than `min_cycles` cycles or they are smaller
/// than `min_amplitude`.
pub fn detect_limit_cycle(
    time: &[f64],
    y: &[f64],
    options: &LimitCycleOptions,
) -> Option<LimitCycle> {
    let n = time.len().min(y.len());
    if n < 8 {
        return None;
    }
    let t_end = time[n - 1];
    let t_start = t_end - options.tail_fraction.clamp(1e-6, 1.0) * (t_end - time[0]);
    let k0 = time.partition_point(|&t| t < t_start);
    let (tt, yy) = (&time[k0..n], &y[k0..n]);
    let mean = yy.iter().sum::<f64>() / yy.len() as f64;
    let z: Vec<f64> = yy.iter().map(|v| v - mean).collect();
    let ups: Vec<(usize, f64)> = (0..z.len().saturating_sub(1))
        .filter(|&k| z[k] < 0.0 && z[k + 1] >= 0.0)
        .map(|k| (k, crossing(tt, &z, k, 0.0)))
        .collect();
    if ups.len() < options.min_cycles + 1 {
        return None;
    }
    let mut amps = Vec::with_capacity(ups.len() - 1);
    let mut mids = Vec::with_capacity(ups.len() - 1);
    for w in ups.windows(2) {
        let seg = &z[w[0].0..=w[1].0 + 1];
        let (lo, hi) = seg
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        amps.push(0.5 * (hi - lo));
        mids.push(0.5 * (w[0].1 + w[1].1));
    }
    let last_amp = *amps.last()?;
    if amps.iter().cloned().fold(0.0, f64::max) < options.min_amplitude {
        return None;
    }
    let span = ups[ups.len() - 1].1 - ups[0].1;
    let frequency_hz = (ups.len() - 1) as f64 / span;
    // Least-squares slope of ln(a) vs t.
    let m = amps.len() as f64;
    let (tm, lm) = (
        mids.iter().sum::<f64>() / m,
        amps.iter().map(|a| a.max(1e-300).ln()).sum::<f64>() / m,
    );
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (t, a) in mids.iter().zip(&amps) {
        sxy += (t - tm) * (a.max(1e-300).ln() - lm);
        sxx += (t - tm) * (t - tm);
    }
    let growth_rate = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let change = (growth_rate * span).exp() - 1.0;
    let trend = if change > options.trend_tolerance {
        Trend::Growing
    } else if change < -options.trend_tolerance {
        Trend::Decaying
    } else {
        Trend::Sustained
    };
    Some(LimitCycle {
        amplitude_deg: last_amp.to_degrees(),
        frequency_hz,
        trend,
        growth_rate,
        cycles: amps.len(),
        mean_deg: mean.to_degrees(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: a(t) = A e^{σt} sin(2πft) has frequency f, growth rate σ (constructed signal).
    #[test]
    fn limit_cycle_frequency_amplitude_and_trend() {
        let time: Vec<f64> = (0..=30000).map(|k| k as f64 * 1e-5).collect();
        let make = |sigma: f64| -> Vec<f64> {
            time.iter()
                .map(|&t| {
                    0.1 + 0.05 * (sigma * t).exp() * (2.0 * std::f64::consts::PI * 87.0 * t).sin()
                })
                .collect()
        };
        let opts = LimitCycleOptions::default();
        let lc = detect_limit_cycle(&time, &make(0.0), &opts).unwrap();
        assert!((lc.frequency_hz - 87.0).abs() < 0.05, "{}", lc.frequency_hz);
        assert!((lc.amplitude_deg - 0.05f64.to_degrees()).abs() < 1e-3 * 0.05f64.to_degrees());
        assert_eq!(lc.trend, Trend::Sustained);
        assert!((lc.mean_deg - 0.1f64.to_degrees()).abs() < 0.05);
        let g = detect_limit_cycle(&time, &make(5.0), &opts).unwrap();
        assert_eq!(g.trend, Trend::Growing);
        assert!((g.growth_rate - 5.0).abs() < 0.2, "{}", g.growth_rate);
        assert_eq!(
            detect_limit_cycle(&time, &make(-5.0), &opts).unwrap().trend,
            Trend::Decaying
        );
        let flat = vec![1.0; time.len()];
        assert!(detect_limit_cycle(&time, &flat, &opts).is_none());
    }
}

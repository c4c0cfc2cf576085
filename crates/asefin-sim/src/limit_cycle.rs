//! Limit-cycle detection on the tail of a simulated signal (the AEM2 oscillation of the
//! paper's Figs 16–17).
//!
//! On the tail of the record (default the last half), the signal minus its tail mean is cut
//! at its upward zero crossings (interpolated); each full cycle gives an amplitude
//! (max − min)/2 from the samples, the frequency is (cycles)/(last − first crossing), and the
//! growth rate σ \[1/s\] is the least-squares slope of ln(amplitude) against cycle mid-time.
//! The trend is Growing/Decaying when the amplitude changes by more than `trend_tolerance`
//! (relative) over the tail, Sustained otherwise.
//!
//! [`march_until_decided`] turns that reading into an outcome of a time march
//! ([`MarchOutcome`]): it lengthens the march (doubling, each from the start) until the tail
//! shows a cycle whose amplitude holds over enough of its own periods (`sustained`), motion
//! below the decay floor (`decayed`) or an amplitude past the divergence bound or not finite
//! (`diverged`); at the cap it says `undetermined` and why. A record too short for the
//! cycles it needs is never read as "no oscillation".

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

impl Trend {
    /// `growing`, `decaying` or `sustained` (the JSON and table word).
    pub fn name(self) -> &'static str {
        match self {
            Self::Growing => "growing",
            Self::Decaying => "decaying",
            Self::Sustained => "sustained",
        }
    }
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

/// What a time march shows once it is long enough to tell ([`march_until_decided`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MarchOutcome {
    /// A cycle whose amplitude holds within the tolerance over the settling cycles.
    Sustained,
    /// The motion died out below the decay floor.
    Decayed,
    /// The amplitude passed the divergence bound (or the march left the finite numbers).
    Diverged,
    /// Still growing, decaying or too slow to count at the longest march allowed.
    Undetermined,
}

impl MarchOutcome {
    /// `sustained`, `decayed`, `diverged` or `undetermined` (the JSON and table word).
    pub fn name(self) -> &'static str {
        match self {
            Self::Sustained => "sustained",
            Self::Decayed => "decayed",
            Self::Diverged => "diverged",
            Self::Undetermined => "undetermined",
        }
    }
}

/// Settings of [`march_until_decided`]. Angles in radians, times in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarchDecision {
    /// Length of the first march \[s\].
    pub initial_duration: f64,
    /// The longest march \[s\] (≥ `initial_duration`); reaching it undecided is `undetermined`.
    pub max_duration: f64,
    /// Full cycles the last half of the record must hold for a `sustained` verdict. Default 8.
    pub settling_cycles: usize,
    /// Relative amplitude change over the analysed cycles still counted as settled.
    /// Default 0.02.
    pub amplitude_tolerance: f64,
    /// Motion (half peak-to-peak about the tail mean) below this is `decayed` \[rad\].
    pub decay_floor: f64,
    /// An amplitude (or |signal|) beyond this is `diverged` \[rad\]. Default π/2: past 90° of
    /// rotation a linear structural model has no meaning.
    pub divergence_bound: f64,
}

impl MarchDecision {
    /// The defaults above for a march of at least `initial_duration` and at most
    /// `max_duration` seconds, with the decay floor `decay_floor` \[rad\].
    pub fn new(initial_duration: f64, max_duration: f64, decay_floor: f64) -> Self {
        Self {
            initial_duration,
            max_duration: max_duration.max(initial_duration),
            settling_cycles: 8,
            amplitude_tolerance: 0.02,
            decay_floor,
            divergence_bound: std::f64::consts::FRAC_PI_2,
        }
    }
}

/// The outcome of [`march_until_decided`].
#[derive(Debug, Clone, PartialEq)]
pub struct MarchVerdict {
    /// What the march shows.
    pub outcome: MarchOutcome,
    /// The oscillation on the tail of the last march (amplitude, frequency, growth rate);
    /// `None` when there was none to read (decayed, or diverged past the finite numbers).
    pub cycle: Option<LimitCycle>,
    /// Length of the last march \[s\].
    pub duration: f64,
    /// Why the outcome is `undetermined` (or how a divergence showed); `None` otherwise.
    pub reason: Option<String>,
}

/// Reads one record of a march (module docs): `Some(verdict)` when it decides, `None` when a
/// longer march is needed.
fn decide(
    time: &[f64],
    y: &[f64],
    decision: &MarchDecision,
    duration: f64,
) -> Option<MarchVerdict> {
    let verdict = |outcome, cycle, reason| {
        Some(MarchVerdict {
            outcome,
            cycle,
            duration,
            reason,
        })
    };
    if let Some(k) = y
        .iter()
        .position(|v| !v.is_finite() || v.abs() > decision.divergence_bound)
    {
        let at = time.get(k).copied().unwrap_or(duration);
        let reason = format!(
            "|signal| passed {:.1} deg at t = {at:.4} s",
            decision.divergence_bound.to_degrees()
        );
        return verdict(MarchOutcome::Diverged, None, Some(reason));
    }
    let options = LimitCycleOptions {
        tail_fraction: 0.5,
        min_amplitude: decision.decay_floor,
        min_cycles: decision.settling_cycles,
        trend_tolerance: decision.amplitude_tolerance,
    };
    match detect_limit_cycle(time, y, &options) {
        Some(lc) if lc.trend == Trend::Sustained => {
            verdict(MarchOutcome::Sustained, Some(lc), None)
        }
        Some(lc)
            if lc.trend == Trend::Growing
                && lc.amplitude_deg.to_radians() > decision.divergence_bound =>
        {
            verdict(MarchOutcome::Diverged, Some(lc), None)
        }
        Some(_) => None,
        None => {
            let n = time.len().min(y.len());
            let t_end = time.get(n.wrapping_sub(1)).copied().unwrap_or(0.0);
            let t0 = time.first().copied().unwrap_or(0.0);
            let k0 = time[..n].partition_point(|&t| t < 0.5 * (t0 + t_end));
            let tail = &y[k0..n];
            let (lo, hi) = tail
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                });
            if tail.is_empty() || 0.5 * (hi - lo) < decision.decay_floor {
                verdict(MarchOutcome::Decayed, None, None)
            } else {
                None
            }
        }
    }
}

/// Marches with `run(duration)` → (time, signal \[rad\]) until the record decides its
/// [`MarchOutcome`] (module docs), doubling the duration from `initial_duration` up to
/// `max_duration`.
///
/// # Errors
/// The first error of `run`.
pub fn march_until_decided<E>(
    decision: &MarchDecision,
    mut run: impl FnMut(f64) -> std::result::Result<(Vec<f64>, Vec<f64>), E>,
) -> std::result::Result<MarchVerdict, E> {
    let max = decision.max_duration.max(decision.initial_duration);
    let mut duration = decision.initial_duration.min(max);
    loop {
        let (time, y) = run(duration)?;
        if let Some(v) = decide(&time, &y, decision, duration) {
            return Ok(v);
        }
        if duration >= max {
            let options = LimitCycleOptions {
                tail_fraction: 0.5,
                min_amplitude: decision.decay_floor,
                min_cycles: 1,
                trend_tolerance: decision.amplitude_tolerance,
            };
            let cycle = detect_limit_cycle(&time, &y, &options);
            let reason = match cycle {
                Some(lc) if lc.cycles >= decision.settling_cycles => format!(
                    "after {duration:.3} s the amplitude still changes at {:+.3} 1/s ({} cycles in the last half)",
                    lc.growth_rate, lc.cycles
                ),
                Some(lc) => format!(
                    "only {} cycles in the last half of {duration:.3} s (at least {} needed)",
                    lc.cycles, decision.settling_cycles
                ),
                None => format!(
                    "fewer than 2 cycles in the last half of {duration:.3} s (at least {} needed)",
                    decision.settling_cycles
                ),
            };
            return Ok(MarchVerdict {
                outcome: MarchOutcome::Undetermined,
                cycle,
                duration,
                reason: Some(reason),
            });
        }
        duration = (2.0 * duration).min(max);
    }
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

    /// A signal of known shape per duration: `amplitude(t)` × sin(2π·5 t) sampled at 1 kHz.
    fn record(duration: f64, amplitude: impl Fn(f64) -> f64) -> (Vec<f64>, Vec<f64>) {
        let n = (duration * 1000.0).round() as usize;
        let time: Vec<f64> = (0..=n).map(|k| k as f64 * 1e-3).collect();
        let y = time
            .iter()
            .map(|&t| amplitude(t) * (std::f64::consts::TAU * 5.0 * t).sin())
            .collect();
        (time, y)
    }

    /// Source: constructed signals. A 5 Hz cycle marched for 1 s has 2.5 cycles in its last
    /// half: too few to tell, so the march is lengthened (to 4 s) and reads `sustained` with the
    /// cycle's amplitude; the old reading of such a record was "amplitude 0".
    #[test]
    fn a_short_march_is_lengthened_until_the_cycle_is_counted() {
        let decision = MarchDecision::new(1.0, 40.0, 1e-6);
        let mut durations = Vec::new();
        let v = march_until_decided(&decision, |d| {
            durations.push(d);
            Ok::<_, ()>(record(d, |_| 0.01))
        })
        .unwrap();
        assert_eq!(v.outcome, MarchOutcome::Sustained);
        assert_eq!(durations, [1.0, 2.0, 4.0]);
        let lc = v.cycle.unwrap();
        assert!(
            (lc.amplitude_deg - 0.01f64.to_degrees()).abs() < 1e-3,
            "{lc:?}"
        );
        assert!((lc.frequency_hz - 5.0).abs() < 0.01, "{lc:?}");
    }

    /// Source: constructed signals: e^{−t}·0.01 decays below a 1e-6 floor by t ≈ 9.2 s, so
    /// the 32 s march (its last half from 16 s) says `decayed`; e^{+t}·0.01 passes π/2 at t ≈ 5.1 s: `diverged`, with no
    /// amplitude; a slow decay at the cap is `undetermined`, and the reason says at what rate.
    #[test]
    fn decay_divergence_and_an_undecided_cap_are_told_apart() {
        let decision = MarchDecision::new(1.0, 40.0, 1e-6);
        let decayed =
            march_until_decided(&decision, |d| Ok::<_, ()>(record(d, |t| 0.01 * (-t).exp())))
                .unwrap();
        assert_eq!(decayed.outcome, MarchOutcome::Decayed);
        assert_eq!(decayed.duration, 32.0);
        let diverged =
            march_until_decided(&decision, |d| Ok::<_, ()>(record(d, |t| 0.01 * t.exp()))).unwrap();
        assert_eq!(diverged.outcome, MarchOutcome::Diverged);
        assert!(diverged.reason.unwrap().contains("90.0 deg"));
        let capped = MarchDecision::new(1.0, 4.0, 1e-6);
        let slow = march_until_decided(&capped, |d| {
            Ok::<_, ()>(record(d, |t| 0.01 * (-0.1 * t).exp()))
        })
        .unwrap();
        assert_eq!(slow.outcome, MarchOutcome::Undetermined);
        let reason = slow.reason.unwrap();
        assert!(reason.contains("-0.100 1/s"), "{reason}");
    }
}

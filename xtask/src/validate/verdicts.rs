//! The decisions of the qualitative claims, as pure functions of the measured signals, so that
//! each can be fed a response that must fail (the tests below). The thresholds are the paper's
//! own words made measurable, stated once here and in docs/validation.md:
//!
//! - "unit step": a 1° command (the paper's Figures 7–14 are labelled "unit step"; asefin reads
//!   the unit as one degree at the transmission output, [`UNIT_STEP_DEG`]).
//! - claim 5's overshoot and static elastic deflection: the paper's numbers (20–40 %, about
//!   15 %) within a factor [`READING_FACTOR`] (a different fin of the same design cannot be
//!   asked for the paper's digits, but an order of agreement it can).
//! - a dominant mode in a window: the largest peak-to-peak oscillation (about the linear trend)
//!   among the elastic coordinates, decided only where the motion is significant: the window's
//!   largest oscillation at least [`SIGNIFICANT_MOTION`] of the early window's.
//! - a non-zero final value: |mean of the last 10 %| at least [`NONZERO_FINAL`] of the
//!   coordinate's peak |ζ| over the run (the resolution of reading a plotted history).
//! - a sustained oscillation after settling: peak-to-peak, in the last third of the run and
//!   after the settling time plus [`SETTLE_MARGIN`], at least [`SUSTAINED_FRACTION`] of the load
//!   scale (the steady-aerodynamics hinge moment of the command): still there at the end, not a
//!   settling transient.
//! - rigid vs elastic (Fig. 8, "in terms of steady state error and damping behaviour"): the
//!   rigid fin's transmission output and the elastic fin's corner rotations differ in final
//!   value by more than the 2 % steady-state budget and in overshoot (a step's damping) by more
//!   than the 2 % band.
//! - the limit that holds a cycle: saturated for at least [`HOLDING_FRACTION`] of the run.
//!
//! docs/validation.md quotes these readings from `super::readings`, written from the same
//! constants.

use super::signals::{oscillation, tail_mean};
use super::{SETTLING_BAND_PERCENT, STEADY_STATE_ERROR_REQUIREMENT};

/// The command of the paper's "unit step" \[deg\].
pub(super) const UNIT_STEP_DEG: f64 = 1.0;
/// Fraction of the early window's largest oscillation below which a later window's motion is
/// too small to name a dominant mode.
pub(super) const SIGNIFICANT_MOTION: f64 = 0.05;
/// Fraction of a coordinate's peak magnitude above which its final value counts as non-zero.
pub(super) const NONZERO_FINAL: f64 = 0.01;
/// Time after the settling time where the "sustained" window starts \[s\].
pub(super) const SETTLE_MARGIN: f64 = 0.02;
/// Fraction of the load scale a sustained hinge-moment oscillation must exceed (peak to peak).
pub(super) const SUSTAINED_FRACTION: f64 = 0.01;
/// End of the paper's "first 50 ms" window \[s\].
pub(super) const EARLY_WINDOW: f64 = 0.05;
/// The paper's overshoot of the fin's corners (Fig. 8: "20% to 40% at different locations") \[%\].
pub(super) const PAPER_CORNER_OVERSHOOT_PERCENT: (f64, f64) = (20.0, 40.0);
/// The paper's static elastic deflection ("about 15% of the input") \[%\].
pub(super) const PAPER_STATIC_DEFLECTION_PERCENT: f64 = 15.0;
/// How far from the paper's numbers claim 5 still agrees: within this factor either way.
pub(super) const READING_FACTOR: f64 = 2.0;
/// Claim 7: the relative difference of the AEM1 steady hinge moment from the
/// steady-aerodynamics estimate above which the two "are different".
pub(super) const STEADY_HINGE_DIFFERENCE: f64 = 0.01;
/// Claim 9: how many times the late oscillation must exceed the early one to be "unbounded
/// growth" over the run.
pub(super) const GROWTH_FACTOR: f64 = 10.0;
/// Claim 9's early window \[s\]: after the step's own transient.
pub(super) const GROWTH_EARLY_WINDOW: (f64, f64) = (0.05, 0.1);
/// Claim 9's late window: the last this many seconds of the run \[s\].
pub(super) const GROWTH_LATE_WINDOW: f64 = 0.05;

/// Overshoot \[%\] of `y` (sampled at `time`) beyond its final value and its static deviation
/// from `command` \[%\]: asefin-sim's step metrics (the one definition of overshoot; final
/// value the mean of the last 10 % of the record).
pub(super) fn overshoot_and_static(
    time: &[f64],
    y: &[f64],
    command: f64,
) -> Result<(f64, f64), String> {
    let m = asefin_sim::StepMetrics::from_samples(time, y, command, 0.0)
        .map_err(|e| format!("step metrics: {e}"))?;
    Ok((
        m.overshoot_percent(),
        100.0 * (m.final_value - command) / command,
    ))
}

/// Claim 5: some corner (overshoot, static deviation) \[%\] overshoots within the paper's
/// 20–40 % and some corner's static value is off the command within its about 15 %, each within
/// [`READING_FACTOR`].
pub(super) fn corners_overshoot_with_static_deflection(corners: &[(f64, f64)]) -> bool {
    let (lo, hi) = PAPER_CORNER_OVERSHOOT_PERCENT;
    let f = READING_FACTOR;
    let static_range = PAPER_STATIC_DEFLECTION_PERCENT / f..=PAPER_STATIC_DEFLECTION_PERCENT * f;
    corners.iter().any(|(o, _)| (lo / f..=hi * f).contains(o))
        && corners.iter().any(|(_, d)| static_range.contains(&d.abs()))
}

/// What claim 6 measures on the elastic coordinates.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct ModeDominance {
    /// Dominant mode (1-based) in [0, 50 ms).
    pub early: usize,
    /// Dominant mode (1-based) after 50 ms, `None` when the motion there is not significant.
    pub late: Option<usize>,
    /// Largest late oscillation over the largest early one.
    pub late_to_early: f64,
    /// Final values (mean of the last 10 %).
    pub finals: Vec<f64>,
    /// Whether each final value is non-zero against [`NONZERO_FINAL`].
    pub nonzero: Vec<bool>,
}

impl ModeDominance {
    /// Measures the coordinates `zetas` (mode order) sampled at `time` up to `end` \[s\].
    pub(super) fn measure(time: &[f64], zetas: &[&[f64]], end: f64) -> Self {
        let osc = |t0: f64, t1: f64| -> Vec<f64> {
            zetas.iter().map(|z| oscillation(time, z, t0, t1)).collect()
        };
        let argmax = |v: &[f64]| {
            (0..v.len())
                .max_by(|&a, &b| v[a].total_cmp(&v[b]))
                .unwrap_or(0)
        };
        let (early, late) = (osc(0.0, EARLY_WINDOW), osc(EARLY_WINDOW, end));
        let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        let late_to_early = max(&late) / max(&early).max(1e-300);
        let finals: Vec<f64> = zetas.iter().map(|z| tail_mean(z, 0.1)).collect();
        let nonzero = zetas
            .iter()
            .zip(&finals)
            .map(|(z, f)| {
                let peak = z.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                f.abs() >= NONZERO_FINAL * peak && peak > 0.0
            })
            .collect();
        Self {
            early: argmax(&early) + 1,
            late: (late_to_early >= SIGNIFICANT_MOTION).then(|| argmax(&late) + 1),
            late_to_early,
            finals,
            nonzero,
        }
    }

    /// The paper's reading: mode 1 early, mode 2 (specifically) later, all finals non-zero.
    pub(super) fn paper_holds(&self) -> bool {
        self.early == 1 && self.late == Some(2) && self.nonzero.iter().all(|n| *n)
    }
}

/// Claim 7: peak-to-peak of `hinge_moment` \[N·m\] in the last third of the run after
/// `settling_time` + margin, and whether it is sustained against `load_scale` \[N·m\].
pub(super) fn sustained_after_settling(
    time: &[f64],
    hinge_moment: &[f64],
    settling_time: Option<f64>,
    load_scale: f64,
) -> (f64, bool) {
    let end = time.last().copied().unwrap_or(0.0);
    // The last third of the run, and after the settling time (a step that never settles is
    // judged on its last third).
    let start = settling_time.map_or(2.0 / 3.0 * end, |ts| {
        (ts + SETTLE_MARGIN).max(2.0 / 3.0 * end)
    });
    if start >= 0.9 * end || !(load_scale.is_finite() && load_scale != 0.0) {
        return (0.0, false);
    }
    let osc = oscillation(time, hinge_moment, start, end + 1.0);
    (
        osc,
        osc > 0.0 && osc >= SUSTAINED_FRACTION * load_scale.abs(),
    )
}

/// Fraction of the run a supply limit must be saturated for to count as holding the cycle
/// \[-\]: a few isolated saturated samples (the 0.2 ms of voltage saturation in a 600 ms run of
/// the reference fin, 0.03 %) do not.
pub(super) const HOLDING_FRACTION: f64 = 0.01;

/// Claim 10: which supply limit holds the run, from the fractions of the whole run during which
/// the voltage and the current are saturated (each counts from [`HOLDING_FRACTION`] of the run).
pub(super) fn sustaining_limit(voltage_fraction: f64, current_fraction: f64) -> &'static str {
    match (
        voltage_fraction >= HOLDING_FRACTION,
        current_fraction >= HOLDING_FRACTION,
    ) {
        (false, false) => "neither limit",
        (true, false) => "the voltage limit",
        (false, true) => "the current limit",
        (true, true) if voltage_fraction >= current_fraction => "mostly the voltage limit",
        (true, true) => "mostly the current limit",
    }
}

/// Claim 10: which supply limit must hold the cycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum HoldingLimit {
    /// The paper's words, "due to the voltage input limit": the voltage saturated for at least
    /// [`HOLDING_FRACTION`] of the run, and at least as long as the current (claim 10 of
    /// `cargo xtask validate`).
    Voltage,
    /// The reading "due to the power limit" that the search tests beside the paper's words:
    /// either limit saturated for at least [`HOLDING_FRACTION`] of the run.
    Either,
}

impl HoldingLimit {
    /// Whether this limit holds a run whose voltage is saturated for `voltage_fraction` and
    /// whose current is held for `current_fraction` of it \[-\].
    pub(crate) fn holds(self, voltage_fraction: f64, current_fraction: f64) -> bool {
        match self {
            HoldingLimit::Voltage => {
                voltage_fraction >= HOLDING_FRACTION && voltage_fraction >= current_fraction
            }
            HoldingLimit::Either => {
                voltage_fraction >= HOLDING_FRACTION || current_fraction >= HOLDING_FRACTION
            }
        }
    }
}

/// Claim 11 (Fig. 8): the rigid fin's (overshoot, static) against each elastic corner's;
/// differ when some corner's final value is off the rigid one by more than the steady-state
/// budget and some corner's overshoot (the damping of the step) by more than the settling band.
pub(super) fn rigid_and_elastic_differ(rigid: (f64, f64), corners: &[(f64, f64)]) -> bool {
    corners
        .iter()
        .any(|(_, d)| (d - rigid.1).abs() > STEADY_STATE_ERROR_REQUIREMENT)
        && corners
            .iter()
            .any(|(o, _)| (o - rigid.0).abs() > SETTLING_BAND_PERCENT)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn time(n: usize, dt: f64) -> Vec<f64> {
        (0..n).map(|i| i as f64 * dt).collect()
    }

    /// A first-order rise to the command: no overshoot, no static error — claim 5 fails; a
    /// 30 % overshoot settling 15 % off the command passes.
    #[test]
    fn claim_5_needs_overshoot_and_static_deflection() {
        let t = time(3000, 1e-4);
        let smooth: Vec<f64> = t.iter().map(|t| 1.0 - (-t / 0.01).exp()).collect();
        let c = overshoot_and_static(&t, &smooth, 1.0).unwrap();
        assert!(!corners_overshoot_with_static_deflection(&[c, c]));
        let ringing: Vec<f64> = t
            .iter()
            .map(|t| 1.15 * (1.0 - (-t / 0.03).exp() * (t * 400.0).cos()))
            .collect();
        let r = overshoot_and_static(&t, &ringing, 1.0).unwrap();
        assert!(r.0 > 20.0 && (r.1 - 15.0).abs() < 0.5, "{r:?}");
        assert!(corners_overshoot_with_static_deflection(&[c, r]));
        // Static deflection without overshoot is not enough.
        let no_overshoot: Vec<f64> = t.iter().map(|t| 1.15 * (1.0 - (-t / 0.01).exp())).collect();
        let s = overshoot_and_static(&t, &no_overshoot, 1.0).unwrap();
        assert!(s.1 > 10.0 && !corners_overshoot_with_static_deflection(&[s]));
        // Overshoot without static deflection is not enough.
        let no_static: Vec<f64> = ringing.iter().map(|y| y / 1.15).collect();
        let n = overshoot_and_static(&t, &no_static, 1.0).unwrap();
        assert!(!corners_overshoot_with_static_deflection(&[n]));
        // An overshoot far below the paper's 20-40 % (the 7.9 % and 9.3 % of the reference
        // fin's corners) is not the paper's, nor a static deflection far above its 15 %.
        assert!(!corners_overshoot_with_static_deflection(&[
            (9.3, 22.8),
            (7.9, 0.5)
        ]));
        assert!(!corners_overshoot_with_static_deflection(&[(25.0, 45.0)]));
        assert!(corners_overshoot_with_static_deflection(&[
            (25.0, 0.5),
            (3.0, 12.0)
        ]));
    }

    fn modes(t: &[f64], amplitude: [(f64, f64, f64, f64); 3]) -> Vec<Vec<f64>> {
        // (early amplitude, late amplitude, frequency Hz, final value) per mode.
        amplitude
            .iter()
            .map(|&(a_early, a_late, f, fin)| {
                t.iter()
                    .map(|&t| {
                        let a = if t < EARLY_WINDOW { a_early } else { a_late };
                        fin + a * (2.0 * std::f64::consts::PI * f * t).sin()
                    })
                    .collect()
            })
            .collect()
    }

    /// Claim 6 accepts mode 1 then mode 2 with non-zero finals, and rejects: mode 3 late, late
    /// motion that is only leftovers, a zero final value.
    #[test]
    fn claim_6_tests_mode_2_where_the_motion_is_significant() {
        let t = time(6000, 5e-5);
        let check = |m: [(f64, f64, f64, f64); 3]| {
            let z = modes(&t, m);
            let refs: Vec<&[f64]> = z.iter().map(Vec::as_slice).collect();
            ModeDominance::measure(&t, &refs, 0.3)
        };
        let good = check([
            (1.0, 0.1, 96.0, 0.5),
            (0.2, 0.3, 250.0, 0.2),
            (0.1, 0.05, 400.0, 0.1),
        ]);
        assert!(good.paper_holds(), "{good:?}");
        let mode_3 = check([
            (1.0, 0.1, 96.0, 0.5),
            (0.2, 0.1, 250.0, 0.2),
            (0.1, 0.3, 400.0, 0.1),
        ]);
        assert_eq!(mode_3.late, Some(3));
        assert!(!mode_3.paper_holds());
        let leftovers = check([
            (1.0, 0.001, 96.0, 0.5),
            (0.2, 0.01, 250.0, 0.2),
            (0.1, 0.0, 400.0, 0.1),
        ]);
        assert_eq!(leftovers.late, None, "{leftovers:?}");
        assert!(!leftovers.paper_holds());
        let zero_final = check([
            (1.0, 0.1, 96.0, 0.5),
            (0.2, 0.3, 250.0, 0.2),
            (0.1, 0.05, 400.0, 0.0),
        ]);
        assert!(!zero_final.nonzero[2] && !zero_final.paper_holds());
    }

    /// Claim 7: a transient that has died out after settling fails; a sustained oscillation of
    /// 5 % of the load scale passes.
    #[test]
    fn claim_7_needs_an_oscillation_after_settling() {
        let t = time(6000, 5e-5);
        let transient: Vec<f64> = t
            .iter()
            .map(|&t| 0.07 + 0.05 * (-t / 0.01).exp() * (600.0 * t).sin())
            .collect();
        let (osc, ok) = sustained_after_settling(&t, &transient, Some(0.04), 0.07);
        assert!(!ok, "{osc}");
        // The old check (any p-p after 20 ms above 1e-3 of the final value) passed it.
        assert!(oscillation(&t, &transient, 0.02, 0.3) > 1e-3 * 0.07);
        let sustained: Vec<f64> = t
            .iter()
            .map(|&t| 0.07 + 0.002 * (600.0 * t).sin())
            .collect();
        assert!(sustained_after_settling(&t, &sustained, Some(0.04), 0.07).1);
        // A run that never settled is judged on its last third.
        assert!(sustained_after_settling(&t, &sustained, None, 0.07).1);
        // No load scale, no verdict; a step settling in the last tenth leaves no window.
        assert!(!sustained_after_settling(&t, &sustained, Some(0.04), 0.0).1);
        assert!(!sustained_after_settling(&t, &sustained, Some(0.29), 0.07).1);
    }

    /// Every branch of claim 10's limit reading, and the holding threshold: a limit saturated
    /// for less than 1 % of the run does not hold it.
    #[test]
    fn claim_10_names_the_limit() {
        assert_eq!(sustaining_limit(0.0, 0.0), "neither limit");
        assert_eq!(sustaining_limit(0.4, 0.0), "the voltage limit");
        assert_eq!(sustaining_limit(0.0, 0.7), "the current limit");
        assert_eq!(sustaining_limit(0.6, 0.2), "mostly the voltage limit");
        assert_eq!(sustaining_limit(0.2, 0.6), "mostly the current limit");
        // The reference fin's run: 0.2 ms of voltage saturation in 600 ms is not "held by".
        assert_eq!(
            sustaining_limit(0.2 / 600.0, 424.1 / 600.0),
            "the current limit"
        );
        assert_eq!(sustaining_limit(0.009, 0.0), "neither limit");
        assert_eq!(sustaining_limit(0.01, 0.0), "the voltage limit");
        // The paper's cycle is "due to the voltage input limit": a current-held one fails.
        let voltage = HoldingLimit::Voltage;
        assert!(!voltage.holds(0.2 / 600.0, 424.1 / 600.0));
        assert!(!voltage.holds(0.2, 0.6));
        assert!(voltage.holds(0.6, 0.2));
        assert!(!voltage.holds(0.009, 0.0));
        // Read as "due to the power limit", the current-held cycle passes; no limit still fails.
        let either = HoldingLimit::Either;
        assert!(either.holds(0.2 / 600.0, 424.1 / 600.0));
        assert!(either.holds(0.6, 0.2));
        assert!(either.holds(0.0, 0.01));
        assert!(!either.holds(0.009, 0.009));
    }

    /// Claim 11: identical rigid and elastic responses fail; a corner 15 % off in steady state
    /// alone, or overshooting more alone, fails; both pass.
    #[test]
    fn claim_11_needs_rigid_and_elastic_to_differ() {
        let rigid = (0.5, 0.1);
        assert!(!rigid_and_elastic_differ(rigid, &[(0.6, 0.3), (1.0, -0.5)]));
        assert!(!rigid_and_elastic_differ(rigid, &[(0.6, 0.3), (1.0, 15.0)]));
        assert!(!rigid_and_elastic_differ(rigid, &[(25.0, 0.1)]));
        assert!(rigid_and_elastic_differ(rigid, &[(25.0, 0.1), (1.0, 15.0)]));
    }
}

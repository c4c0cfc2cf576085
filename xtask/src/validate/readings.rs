//! How each claim of the paper is read: the paper's sentence (or figure) and the measurable
//! threshold asefin decides it by, written from the constants the claims' code decides with,
//! so the table docs/validation.md quotes (tested: `docs_quote_every_reading`) cannot drift
//! from the code. `cargo xtask validate --readings` prints the table.

use super::claims::{
    FLUTTER_FREQUENCY_TOLERANCE, FLUTTER_SPEED_TOLERANCE, MATCHED_MACH_TOLERANCE,
    NO_OVERSHOOT_PERCENT, PAPER_MATCHED_MACH,
};
use super::verdicts::{
    EARLY_WINDOW, GROWTH_EARLY_WINDOW, GROWTH_FACTOR, GROWTH_LATE_WINDOW, HOLDING_FRACTION,
    NONZERO_FINAL, PAPER_CORNER_OVERSHOOT_PERCENT, PAPER_STATIC_DEFLECTION_PERCENT, READING_FACTOR,
    SIGNIFICANT_MOTION, STEADY_HINGE_DIFFERENCE, SUSTAINED_FRACTION, UNIT_STEP_DEG,
};
use super::{SETTLING_BAND_PERCENT, SETTLING_REQUIREMENT, STEADY_STATE_ERROR_REQUIREMENT};

/// One claim's reading: its number, what the paper says (quoted or a figure), and asefin's
/// threshold.
pub(super) struct Reading {
    /// The claim's number.
    pub id: usize,
    /// The paper's words (or figure) the claim reads.
    pub paper: &'static str,
    /// The threshold the claim's code applies, with its numbers.
    pub threshold: String,
}

/// The readings of the eleven claims, in claim order.
pub(super) fn readings() -> Vec<Reading> {
    let pct = |x: f64| format!("{x} %");
    let (os_lo, os_hi) = PAPER_CORNER_OVERSHOOT_PERCENT;
    let f = READING_FACTOR;
    vec![
        Reading {
            id: 1,
            paper: "\"AEM2 is unstable, since the phase crosses -180° before the gain falls below 0 dB. Other systems are stable.\" (Fig. 6)",
            threshold: "FWTF1 and FWTF2 closed loops without an eigenvalue in the right half plane, FWTF3 with one, and a phase crossover of FWTF3 with a negative gain margin".into(),
        },
        Reading {
            id: 2,
            paper: "Table 2: flutter in mode 3 at 253.11 m/s, 144.1 Hz; M_eq = 0.74",
            threshold: format!(
                "the root locus's first flutter in that mode, speed within {}, frequency within {}; the matched Mach within {MATCHED_MACH_TOLERANCE} of {PAPER_MATCHED_MACH}",
                pct(100.0 * FLUTTER_SPEED_TOLERANCE),
                pct(100.0 * FLUTTER_FREQUENCY_TOLERANCE)
            ),
        },
        Reading {
            id: 3,
            paper: "Table 1: settling time <= 50 ms, steady-state error <= 2 %, >= 300 °/s at 6 N·m",
            threshold: format!(
                "every Table 1 check of the PD on the rigid model, linear and power-limited at 1° and 15° (settling to the {} band)",
                pct(SETTLING_BAND_PERCENT)
            ),
        },
        Reading {
            id: 4,
            paper: "\"the nonlinear, power limited response still satisfies the settling time and steady state error requirements\"; \"there is inevitably an overshoot and more oscillation in the linear response\" (Fig. 7)",
            threshold: format!(
                "AEM1 {UNIT_STEP_DEG}° steps, linear and power-limited: both settle within {} s with a steady-state error <= {}; the linear one overshoots more",
                SETTLING_REQUIREMENT,
                pct(STEADY_STATE_ERROR_REQUIREMENT)
            ),
        },
        Reading {
            id: 5,
            paper: "\"an overshoot of 20% to 40% at different locations on the fin\"; \"static elastic deflection amplitude of about 15% of the input\" (Fig. 8)",
            threshold: format!(
                "the rotation of a corner of element 1 or 42 overshoots by {} to {} (the paper's {os_lo}-{os_hi} % within a factor {f}), and a corner's static value is off the command by {} to {} (about {} within a factor {f})",
                pct(os_lo / f),
                pct(os_hi * f),
                pct(PAPER_STATIC_DEFLECTION_PERCENT / f),
                pct(PAPER_STATIC_DEFLECTION_PERCENT * f),
                pct(PAPER_STATIC_DEFLECTION_PERCENT)
            ),
        },
        Reading {
            id: 6,
            paper: "\"the first 50 ms of motion is dominated by the transient behavior of the servo-actuation system, the first aeroelastic mode is excited\"; then \"the oscillatory response becomes dominated by the second aeroelastic mode\"; \"converging to nonzero values\" (Fig. 10)",
            threshold: format!(
                "mode 1 the largest oscillation in the first {} s, mode 2 after it (where the late motion is at least {SIGNIFICANT_MOTION} of the early), every final value at least {NONZERO_FINAL} of its peak",
                EARLY_WINDOW
            ),
        },
        Reading {
            id: 7,
            paper: "\"the steady state value of the two hinge moments is different\"; \"the oscillatory nature of the load\" (Fig. 11)",
            threshold: format!(
                "the AEM1 hinge moment oscillates, after settling, by at least {SUSTAINED_FRACTION} of the steady-aerodynamics moment (peak to peak, last third of the run), and its steady value differs from that estimate by more than {}",
                pct(100.0 * STEADY_HINGE_DIFFERENCE)
            ),
        },
        Reading {
            id: 8,
            paper: "\"very little oscillation and no overshoot\" at +15°; \"the voltage input of the actuator of AEM1 is saturated for a longer time, when the input is +15°\" (Figs. 12-14)",
            threshold: format!(
                "the power-limited 15° step overshoots by at most {} and saturates the voltage longer than the {UNIT_STEP_DEG}° step",
                pct(NO_OVERSHOOT_PERCENT)
            ),
        },
        Reading {
            id: 9,
            paper: "\"the position response grows unboundedly and AEM2 linear model is dynamically unstable\" (Fig. 15)",
            threshold: format!(
                "the fin-root oscillation (peak to peak) of the last {} ms more than {GROWTH_FACTOR} times that of {}-{} ms",
                1e3 * GROWTH_LATE_WINDOW,
                1e3 * GROWTH_EARLY_WINDOW.0,
                1e3 * GROWTH_EARLY_WINDOW.1
            ),
        },
        Reading {
            id: 10,
            paper: "\"limit cycle oscillations due to the voltage input limit\"; \"the first aeroelastic mode seems to be more pronounced than the second\" in AEM2 (Figs. 16-17)",
            threshold: format!(
                "the power-limited AEM2 step ends in a sustained limit cycle, the voltage limit saturated for at least {} of the run and at least as long as the current limit, and the mode 1 oscillation larger than mode 2's",
                pct(100.0 * HOLDING_FRACTION)
            ),
        },
        Reading {
            id: 11,
            paper: "\"The deviation of the elastic response from the rigid fin in terms of steady state error and damping behaviour\" (Fig. 8)",
            threshold: format!(
                "a corner's static value differs from the rigid fin's by more than {}, and a corner's overshoot (the damping of a step) from the rigid fin's by more than {} points",
                pct(STEADY_STATE_ERROR_REQUIREMENT),
                SETTLING_BAND_PERCENT
            ),
        },
    ]
}

/// Longest line of the quoted readings (docs/validation.md keeps its lines short).
const WIDTH: usize = 100;

/// The readings as the markdown list docs/validation.md quotes, one item per claim wrapped at
/// [`WIDTH`] characters.
pub(super) fn markdown() -> String {
    let mut out = String::new();
    for r in readings() {
        let text = format!(
            "- **{}** — *paper*: {}; *reading*: {}",
            r.id, r.paper, r.threshold
        );
        let mut line = String::new();
        for word in text.split(' ') {
            if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > WIDTH {
                out.push_str(line.trim_end());
                out.push('\n');
                line = "  ".into();
            } else if !line.is_empty() && line != "  " {
                line.push(' ');
            }
            line.push_str(word);
        }
        out.push_str(&line);
        out.push('\n');
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn docs_quote_every_reading() {
        let path = crate::project_root().join("docs/validation/01-claims.md");
        let docs = std::fs::read_to_string(&path).unwrap();
        let table = markdown();
        assert!(
            docs.contains(&table),
            "docs/validation/01-claims.md does not quote the claims' readings: paste `cargo xtask validate --readings`:\n{table}"
        );
        assert_eq!(readings().len(), 11);
    }
}

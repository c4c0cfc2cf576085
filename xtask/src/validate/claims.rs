//! One function per claim of the paper checked by `cargo xtask validate` (claims 1–10 of the
//! table; the paper's own values and the tolerances of docs/validation.md are the only
//! numbers written here). Each returns its row of the table.

use super::signals::{corner_angle, oscillation, tail_mean, zeta_names};
use super::table::{Claim, Kind};
use super::verdicts::{self, HoldingLimit, overshoot_and_static};
use super::{DURATION, SETTLING_REQUIREMENT, STEADY_STATE_ERROR_REQUIREMENT, Steps, err};
use asefin::Pipeline;
use asefin::analyses::{self, StepResponse, VelocityGrid};
use asefin_analysis::{FlutterAnalysis, FlutterMethod};
use asefin_sim::{TimeHistory, Trend};
use std::fmt::Write as _;

/// Claim 1: FWTF1, FWTF2 stable, FWTF3 unstable, from the closed-loop eigenvalues and the Bode picture.
pub(super) fn claim_01(pipeline: &Pipeline) -> Result<Claim, String> {
    // Claim 1: loop stability by closed-loop eigenvalues, with the Bode picture.
    let loops = analyses::loop_margins(pipeline).map_err(err)?;
    let stable: Vec<bool> = loops
        .iter()
        .map(|l| l.stability.closed_loop_rhp_poles == 0)
        .collect();
    // The paper's Bode reading: FWTF3's phase crosses −180° while its gain is still above
    // 0 dB, i.e. some phase crossover has a negative gain margin.
    let worst_gm = |i: usize| {
        loops[i]
            .stability
            .margins
            .phase_crossovers
            .iter()
            .map(|p| p.gain_margin_db)
            .fold(None, |acc: Option<f64>, g| {
                Some(acc.map_or(g, |a| a.min(g)))
            })
    };
    let fwtf3_phase_first = worst_gm(2).is_some_and(|g| g < 0.0);
    Ok(Claim {
        id: 1,
        claim: "FWTF1, FWTF2 stable; FWTF3 unstable (phase crosses -180 deg above 0 dB)",
        paper: "stable, stable, unstable".into(),
        measured: format!(
            "{}, {}, {} (max Re λ = {:.1}, {:.1}, {:.1} 1/s; FWTF3 worst GM {} dB)",
            if stable[0] { "stable" } else { "unstable" },
            if stable[1] { "stable" } else { "unstable" },
            if stable[2] { "stable" } else { "unstable" },
            loops[0].stability.closed_loop_max_real_part,
            loops[1].stability.closed_loop_max_real_part,
            loops[2].stability.closed_loop_max_real_part,
            worst_gm(2).map_or("-".into(), |g| format!("{g:.1}"))
        ),
        kind: Kind::Qualitative,
        passed: stable[0] && stable[1] && !stable[2] && fwtf3_phase_first,
    })
}

/// Claim 2's tolerance on the flutter speed against Table 2's, relative.
pub(super) const FLUTTER_SPEED_TOLERANCE: f64 = 0.03;
/// Claim 2's tolerance on the flutter frequency against Table 2's, relative.
pub(super) const FLUTTER_FREQUENCY_TOLERANCE: f64 = 0.10;
/// The paper's matched Mach number M_eq (Table 2).
pub(super) const PAPER_MATCHED_MACH: f64 = 0.74;
/// Claim 2's tolerance on the matched Mach number, absolute.
pub(super) const MATCHED_MACH_TOLERANCE: f64 = 0.02;

/// Claim 2: flutter at sea level, Mach 0.75: the state-space root locus `ss` on `grid`, p-k alongside, and the matched point.
pub(super) fn claim_02(
    pipeline: &Pipeline,
    grid: &VelocityGrid,
    ss: &FlutterAnalysis,
) -> Result<Claim, String> {
    // Claim 2: flutter at sea level, Mach 0.75 (state space), with p-k alongside.
    let pk = analyses::flutter(pipeline, FlutterMethod::Pk, grid).map_err(err)?;
    let first = ss
        .report
        .flutter
        .iter()
        .min_by(|a, b| a.velocity.total_cmp(&b.velocity))
        .cloned();
    let pk_first = pk
        .report
        .flutter
        .iter()
        .min_by(|a, b| a.velocity.total_cmp(&b.velocity))
        .cloned();
    // Matched point: GAF and RFA recomputed at M = U_f/a until the Mach number settles.
    // A matched point that leaves the method's Mach range (a fin that flutters supersonic at
    // sea level) fails the claim, it is not an error of the suite.
    let (matched_point, matched_error) =
        match analyses::matched_point_flutter(pipeline, FlutterMethod::StateSpace, grid, 1e-3) {
            Ok(search) => (search.point(), None),
            Err(e) => (None, Some(e.to_string())),
        };
    let (measured, passed) = match (&first, matched_point) {
        (Some(f), Some(mp)) => {
            // The matched Mach is checked on its own: the flutter speed of the GAF recomputed
            // at the matched Mach, over the speed of sound (not U_f(M = 0.75)/a), and the
            // iteration's own consistency M = U_f(M)/a.
            let a = pipeline
                .flight()
                .map_err(err)?
                .speed_of_sound
                .ok_or("the nominal flight condition has no speed of sound")?;
            let matched = mp.velocity / a;
            let ok = f.mode == crate::calibrate::TARGET_FLUTTER_MODE
                && (f.velocity / crate::calibrate::TARGET_FLUTTER_SPEED - 1.0).abs()
                    <= FLUTTER_SPEED_TOLERANCE
                && (f.frequency_hz / crate::calibrate::TARGET_FLUTTER_FREQUENCY_HZ - 1.0).abs()
                    <= FLUTTER_FREQUENCY_TOLERANCE
                && (matched - PAPER_MATCHED_MACH).abs() <= MATCHED_MACH_TOLERANCE
                && (matched - mp.mach).abs() <= 2e-3;
            (
                format!(
                    "{}, {:.2} m/s, {:.1} Hz, M_eq = {:.3} (U_eq = {:.2} m/s); p-k: {}",
                    f.mode,
                    f.velocity,
                    f.frequency_hz,
                    matched,
                    mp.velocity,
                    pk_first.as_ref().map_or("none".into(), |p| format!(
                        "{}, {:.2} m/s, {:.1} Hz",
                        p.mode, p.velocity, p.frequency_hz
                    ))
                ),
                ok,
            )
        }
        (first, _) => (
            match (first, matched_error) {
                (None, _) => "no flutter below 450 m/s".into(),
                (Some(f), Some(e)) => format!(
                    "{}, {:.2} m/s, {:.1} Hz; no matched point: {e}",
                    f.mode, f.velocity, f.frequency_hz
                ),
                (Some(f), None) => format!(
                    "{}, {:.2} m/s, {:.1} Hz; no matched point",
                    f.mode, f.velocity, f.frequency_hz
                ),
            },
            false,
        ),
    };
    Ok(Claim {
        id: 2,
        claim: "Flutter at sea level, Mach 0.75 (root locus)",
        paper: "mode 3 (hinge mode = 1, so elastic 2), 253.11 m/s, 144.1 Hz, M_eq 0.74".into(),
        measured,
        kind: Kind::Quantitative,
        passed,
    })
}

/// Claim 3: the PD design meets Table 1 on the rigid model (linear and power-limited checks).
pub(super) fn claim_03(pipeline: &Pipeline) -> Result<Claim, String> {
    // Claim 3: the PD design meets Table 1 on the rigid model.
    let act = analyses::actuator_report(pipeline, false).map_err(err)?;
    let mut text = String::new();
    for c in &act.checks.checks {
        let _ = write!(text, "{} {:.4} {}; ", c.name, c.measured, c.unit);
    }
    Ok(Claim {
        id: 3,
        claim: "PD design meets Table 1 on the rigid model",
        paper: "ts <= 50 ms (to 15 deg), sse <= 2 %, >= 300 deg/s at 6 N.m".into(),
        measured: text.trim_end_matches("; ").into(),
        kind: Kind::Quantitative,
        passed: act.checks.all_passed,
    })
}

/// Claim 4: AEM1 unit step, linear and limited: both meet Table 1, the linear one overshoots more.
pub(super) fn claim_04(steps: &Steps) -> Result<Claim, String> {
    let (aem1_lin, aem1_lim) = (&steps.aem1_lin, &steps.aem1_lim);
    // Claim 4: AEM1 unit step, linear and limited, at the transmission output.
    let meets = |r: &StepResponse| {
        let m = &r.summary.metrics;
        m.settling_time.is_some_and(|t| t <= SETTLING_REQUIREMENT)
            && m.steady_state_error_percent() <= STEADY_STATE_ERROR_REQUIREMENT
    };
    let (ml, mn) = (&aem1_lin.summary.metrics, &aem1_lim.summary.metrics);
    let ms = |t: Option<f64>| t.map_or("-".into(), |t| format!("{:.1} ms", 1e3 * t));
    Ok(Claim {
        id: 4,
        claim: "AEM1 unit step: both meet ts, sse; linear overshoots more",
        paper: "both meet Table 1; linear larger overshoot".into(),
        measured: format!(
            "linear ts {} os {:.1} % sse {:.2} %; limited ts {} os {:.1} % sse {:.2} %",
            ms(ml.settling_time),
            ml.overshoot_percent(),
            ml.steady_state_error_percent(),
            ms(mn.settling_time),
            mn.overshoot_percent(),
            mn.steady_state_error_percent()
        ),
        kind: Kind::Qualitative,
        passed: meets(aem1_lin)
            && meets(aem1_lim)
            && ml.overshoot_percent() > mn.overshoot_percent(),
    })
}

/// Claim 5: elastic DOF at the outer corners of elements 1 and 42 (AEM1 limited).
pub(super) fn claim_05(pipeline: &Pipeline, steps: &Steps) -> Result<Claim, String> {
    let modal = pipeline.modal().map_err(err)?;
    let hinge_x = pipeline.model().fin.hinge_x;
    let aem1_lim = &steps.aem1_lim;
    // Claim 5: elastic DOF at the outer corners of elements 1 and 42: the rotational DOF
    // θy (local pitch, the "angular position" of the paper's Fig. 8) decides; the rotation
    // equivalent to the displacement, −w/(x − x_h), is shown alongside.
    let corners = pipeline.corner_grids().map_err(err)?;
    let positions = modal.grid_positions();
    let h1 = &aem1_lim.history;
    let amplitude = aem1_lim.amplitude;
    let mut pitch_text = String::new();
    let mut equivalent_text = String::new();
    let mut overshoots = Vec::new();
    let mut deflections = Vec::new();
    for &(element, grid) in &corners {
        let pitch = h1
            .signal(&asefin::pipeline::corner_pitch_output_name(element))
            .map_err(err)?;
        let (overshoot, deflection) = overshoot_and_static(&h1.time, pitch, amplitude)?;
        let _ = write!(
            pitch_text,
            "el. {element}: overshoot {overshoot:.1} %, static {deflection:+.1} %; "
        );
        overshoots.push(overshoot);
        deflections.push(deflection);
        let x = positions[modal.grid_index(grid).map_err(err)?][0];
        let name = asefin::pipeline::corner_output_name(element);
        let (_, equivalent) =
            overshoot_and_static(&h1.time, &corner_angle(h1, &name, x, hinge_x)?, amplitude)?;
        let _ = write!(equivalent_text, "{equivalent:+.1} %, ");
    }
    Ok(Claim {
        id: 5,
        claim: "AEM1 limited: corners of el. 1/42 overshoot 20-40 %, static elastic deflection ~15 %",
        paper: "overshoot 20-40 %, static deflection ~15 %".into(),
        measured: format!(
            "rotational DOF: {} (static of -w/arm: {})",
            pitch_text.trim_end_matches("; "),
            equivalent_text.trim_end_matches(", ")
        ),
        kind: Kind::Qualitative,
        passed: verdicts::corners_overshoot_with_static_deflection(
            &overshoots
                .iter()
                .copied()
                .zip(deflections.iter().copied())
                .collect::<Vec<_>>(),
        ),
    })
}

/// (overshoot, static deviation) of a step response [%].
type Response = (f64, f64);

/// The (overshoot, static deviation) [%] of the corner rotations of AEM1 (limited) and of the
/// rigid fin's transmission output, for claim 11.
pub(super) fn corner_and_rigid_responses(
    pipeline: &Pipeline,
    steps: &Steps,
) -> Result<(Vec<Response>, Response), String> {
    let h1 = &steps.aem1_lim.history;
    let amplitude = steps.aem1_lim.amplitude;
    let mut corners = Vec::new();
    for (element, _) in pipeline.corner_grids().map_err(err)? {
        let pitch = h1
            .signal(&asefin::pipeline::corner_pitch_output_name(element))
            .map_err(err)?;
        corners.push(overshoot_and_static(&h1.time, pitch, amplitude)?);
    }
    let rigid = steps
        .rigid_lim
        .history
        .signal("transmission_output")
        .map_err(err)?;
    Ok((
        corners,
        overshoot_and_static(
            &steps.rigid_lim.history.time,
            rigid,
            steps.rigid_lim.amplitude,
        )?,
    ))
}

/// Claim 6: the elastic generalized coordinates of AEM1 (limited): mode 1 early, a later mode after, non-zero final values.
pub(super) fn claim_06(steps: &Steps) -> Result<Claim, String> {
    let h1 = &steps.aem1_lim.history;
    let zetas = zeta_names(h1);
    let signals: Vec<&[f64]> = zetas.iter().map(|z| h1.signal(z).unwrap_or(&[])).collect();
    let d = verdicts::ModeDominance::measure(&h1.time, &signals, DURATION);
    Ok(Claim {
        id: 6,
        claim: "AEM1 zeta_s: mode 1 dominates first 50 ms, mode 2 after; non-zero final values",
        paper: "mode 1 early, mode 2 late, all non-zero".into(),
        measured: format!(
            "early dominant mode {}, late dominant {} (late/early motion {:.3}); finals [{}] ({} of {} non-zero at 1 % of peak)",
            d.early,
            d.late
                .map_or("none (motion not significant)".into(), |m| format!(
                    "mode {m}"
                )),
            d.late_to_early,
            d.finals
                .iter()
                .map(|f| format!("{f:.2e}"))
                .collect::<Vec<_>>()
                .join(", "),
            d.nonzero.iter().filter(|n| **n).count(),
            d.nonzero.len()
        ),
        kind: Kind::Qualitative,
        passed: d.paper_holds(),
    })
}

/// Claim 7: the AEM1 (limited) hinge moment oscillates; its steady value differs from the steady-aerodynamics estimate.
pub(super) fn claim_07(steps: &Steps) -> Result<Claim, String> {
    let h1 = &steps.aem1_lim.history;
    let t1 = &h1.time;
    // Claim 7: hinge moment of AEM1 (limited) vs the rigid steady-aerodynamics estimate.
    let hm = h1.signal("hinge_moment").map_err(err)?;
    let hs = h1.signal(analyses::HINGE_MOMENT_STEADY).map_err(err)?;
    let (hm_f, hs_f) = (tail_mean(hm, 0.1), tail_mean(hs, 0.1));
    let settling = steps.aem1_lim.summary.metrics.settling_time;
    let (osc, sustained) = verdicts::sustained_after_settling(t1, hm, settling, hs_f);
    let rel = (hm_f - hs_f).abs() / hs_f.abs().max(1e-12);
    Ok(Claim {
        id: 7,
        claim: "AEM1 hinge moment oscillates after settling; steady value differs from steady-aero estimate",
        paper: "oscillatory, steady values differ".into(),
        measured: format!(
            "oscillation {osc:.3e} N.m p-p in the last third{} (threshold {:.1e}); steady {hm_f:.4} vs estimate {hs_f:.4} N.m ({:.1} %)",
            settling.map_or(" (the step never settles)".into(), |t| format!(
                ", after settling at {:.1} ms",
                1e3 * t
            )),
            verdicts::SUSTAINED_FRACTION * hs_f.abs(),
            100.0 * rel
        ),
        kind: Kind::Qualitative,
        passed: sustained && rel > verdicts::STEADY_HINGE_DIFFERENCE,
    })
}

/// Claim 8's "no overshoot" \[%\]: the paper's power-limited 15° response (Fig. 12) shows none
/// at the figure's resolution, so an excursion past the final value above 0.5 % (a quarter of
/// Table 1's 2 % band, visible on such a plot) fails it.
pub(super) const NO_OVERSHOOT_PERCENT: f64 = 0.5;

/// Claim 8: AEM1 +15° limited: no overshoot, the voltage saturated longer than for 1°.
pub(super) fn claim_08(steps: &Steps) -> Result<Claim, String> {
    let (aem1_15, mn) = (&steps.aem1_15, &steps.aem1_lim.summary.metrics);
    // Claim 8: AEM1 +15 deg step, limited.
    let m15 = &aem1_15.summary.metrics;
    Ok(Claim {
        id: 8,
        claim: "AEM1 +15 deg limited: no overshoot; voltage saturated longer than for 1 deg",
        paper: "no overshoot; longer saturation".into(),
        measured: format!(
            "overshoot {:.2} %; saturated {:.1} ms (15 deg) vs {:.1} ms (1 deg)",
            m15.overshoot_percent(),
            1e3 * m15.voltage_saturated_time,
            1e3 * mn.voltage_saturated_time
        ),
        kind: Kind::Qualitative,
        passed: m15.overshoot_percent() <= NO_OVERSHOOT_PERCENT
            && m15.voltage_saturated_time > mn.voltage_saturated_time,
    })
}

/// Claim 9: the AEM2 linear unit step grows without bound.
pub(super) fn claim_09(steps: &Steps) -> Result<Claim, String> {
    let aem2_lin = &steps.aem2_lin;
    // Claim 9: AEM2 linear unit step grows without bound.
    let y2 = aem2_lin.history.signal("fin_root_angle").map_err(err)?;
    let t2 = &aem2_lin.history.time;
    let (e0, e1) = verdicts::GROWTH_EARLY_WINDOW;
    let env_early = oscillation(t2, y2, e0, e1);
    let env_late = oscillation(t2, y2, DURATION - verdicts::GROWTH_LATE_WINDOW, DURATION);
    Ok(Claim {
        id: 9,
        claim: "AEM2 linear unit step: unbounded growth",
        paper: "grows unboundedly".into(),
        measured: format!(
            "oscillation p-p {:.3e} deg (50-100 ms) -> {:.3e} deg (last 50 ms)",
            env_early.to_degrees(),
            env_late.to_degrees()
        ),
        kind: Kind::Qualitative,
        passed: env_late > verdicts::GROWTH_FACTOR * env_early.max(1e-15),
    })
}

/// Claim 10: AEM2 limited: a sustained limit cycle held by the voltage limit (`holding`: the
/// paper's words, or the search's alternative reading), mode 1 more pronounced than mode 2.
pub(super) fn claim_10(steps: &Steps, holding: HoldingLimit) -> Result<Claim, String> {
    let h1 = &steps.aem1_lim.history;
    let aem2_lim = &steps.aem2_lim;
    // Claim 10: AEM2 limited unit step: a sustained limit cycle, first mode more pronounced.
    let lco = aem2_lim.summary.lco;
    let h2 = &aem2_lim.history;
    let ratio = |h: &TimeHistory| -> f64 {
        let z = zeta_names(h);
        if z.len() < 2 {
            return f64::NAN;
        }
        // The second half of this history's own run (the AEM2 run is longer).
        let end = h.time.last().copied().unwrap_or(DURATION);
        let a1 = oscillation(
            &h.time,
            h.signal(&z[0]).unwrap_or(&[]),
            0.5 * end,
            end + 1.0,
        );
        let a2 = oscillation(
            &h.time,
            h.signal(&z[1]).unwrap_or(&[]),
            0.5 * end,
            end + 1.0,
        );
        a1 / a2.max(1e-300)
    };
    let (r2, r1) = (ratio(h2), ratio(h1));
    let m2 = &aem2_lim.summary.metrics;
    let duration = aem2_lim.history.time.last().copied().unwrap_or(1.0);
    let limit = verdicts::sustaining_limit(
        m2.voltage_saturated_time / duration,
        m2.current_limited_time / duration,
    );
    Ok(Claim {
        id: 10,
        claim: "AEM2 limited: sustained LCO held by the voltage limit; mode 1 more pronounced than mode 2",
        paper: "sustained LCO (by the voltage limit), mode 1 dominant".into(),
        measured: match lco {
            Some(l) => format!(
                "LCO {:.3} deg at {:.1} Hz, {:?}, held by {limit} (voltage {:.1} ms, current {:.1} ms of {:.0} ms); mode1/mode2 amplitude {r2:.2} (AEM1 {r1:.2})",
                l.amplitude_deg,
                l.frequency_hz,
                l.trend,
                1e3 * m2.voltage_saturated_time,
                1e3 * m2.current_limited_time,
                1e3 * duration
            ),
            None => {
                format!("no oscillation detected; mode1/mode2 amplitude {r2:.2} (AEM1 {r1:.2})")
            }
        },
        kind: Kind::Qualitative,
        // "Due to the voltage input limit", and "the first aeroelastic mode … more pronounced
        // than the second": its amplitude above mode 2's (AEM1's ratio is shown, claim 6 reads
        // AEM1's modes).
        passed: lco.is_some_and(|l| l.trend == Trend::Sustained)
            && holding.holds(
                m2.voltage_saturated_time / duration,
                m2.current_limited_time / duration,
            )
            && r2 > 1.0,
    })
}

/// Claim 11 (Fig. 8): the rigid-fin, steady-aerodynamics model and the elastic fin differ in
/// steady state and in overshoot (damping) by more than the 2 % budgets.
pub(super) fn claim_11(pipeline: &Pipeline, steps: &Steps) -> Result<Claim, String> {
    let (corners, rigid) = corner_and_rigid_responses(pipeline, steps)?;
    let text = corners
        .iter()
        .map(|(o, d)| format!("os {o:.1} %, static {d:+.1} %"))
        .collect::<Vec<_>>()
        .join("; ");
    Ok(Claim {
        id: 11,
        claim: "Fig. 8: rigid fin (steady aero) and elastic fin differ in sse and in overshoot (damping)",
        paper: "elastic deviates from rigid in sse and damping".into(),
        measured: format!(
            "rigid: os {:.1} %, static {:+.1} %; elastic corners: {text}",
            rigid.0, rigid.1
        ),
        kind: Kind::Qualitative,
        passed: verdicts::rigid_and_elastic_differ(rigid, &corners),
    })
}

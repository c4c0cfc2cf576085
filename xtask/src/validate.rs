//! `cargo xtask validate [--out DIR]`: the AEM1/AEM2 validation suite.
//!
//! Rebuilds the reference fin from `fixtures/reference-fin.toml` (structure → modes → DLM GAF →
//! RFA → state space → actuator → rigid/AEM1/AEM2), runs every analysis of the paper, and
//! prints the table of the paper's claims with the measured values and a verdict. Every
//! number is measured here; nothing is hard-coded but the paper's own values and the
//! tolerances stated in docs/validation.md. Exit code 1 when any claim fails.
//!
//! With `--out DIR` it writes the figures corresponding to the paper's Figures 6–17 (SVG)
//! and the numbers behind them (CSV, JSON).

use asefin::Pipeline;
use asefin::analyses::{self, StepResponse, VelocityGrid};
use asefin_actuator::topology::Topology;
use asefin_analysis::FlutterMethod;
use asefin_sim::{PlotOptions, TimeHistory, Trend, plot_time_histories};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Whether a claim is checked against the paper's number or only qualitatively.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Quantitative,
    Qualitative,
}

/// One row of the claims table.
struct Claim {
    id: usize,
    claim: &'static str,
    paper: String,
    measured: String,
    kind: Kind,
    passed: bool,
}

/// Duration of the step simulations \[s\] and their sample interval \[s\]. The paper's figures
/// span 0.3 s; the power-limited AEM2 run is longer (`AEM2_DURATION`) so that the oscillation
/// has reached its limit cycle before the tail is analysed.
const DURATION: f64 = 0.3;
const AEM2_DURATION: f64 = 0.6;
const SAMPLE: f64 = 5.0e-5;
/// Table 1 of the paper.
const SETTLING_REQUIREMENT: f64 = 0.050;
const STEADY_STATE_ERROR_REQUIREMENT: f64 = 2.0;
/// Table 1's settling band [%]: smaller excursions past the final value are not overshoot.
const SETTLING_BAND_PERCENT: f64 = 2.0;

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Peak-to-peak oscillation of `y` about its linear trend over the samples with t in [t0, t1).
fn oscillation(time: &[f64], y: &[f64], t0: f64, t1: f64) -> f64 {
    let idx: Vec<usize> = (0..time.len())
        .filter(|&i| time[i] >= t0 && time[i] < t1)
        .collect();
    if idx.len() < 3 {
        return 0.0;
    }
    let n = idx.len() as f64;
    let (mt, my) = (
        idx.iter().map(|&i| time[i]).sum::<f64>() / n,
        idx.iter().map(|&i| y[i]).sum::<f64>() / n,
    );
    let stt: f64 = idx.iter().map(|&i| (time[i] - mt).powi(2)).sum();
    let sty: f64 = idx.iter().map(|&i| (time[i] - mt) * (y[i] - my)).sum();
    let slope = if stt > 0.0 { sty / stt } else { 0.0 };
    let r: Vec<f64> = idx
        .iter()
        .map(|&i| y[i] - my - slope * (time[i] - mt))
        .collect();
    r.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - r.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Mean of `y` over the last `fraction` of the samples.
fn tail_mean(y: &[f64], fraction: f64) -> f64 {
    let k = ((1.0 - fraction) * y.len() as f64) as usize;
    let tail = &y[k.min(y.len().saturating_sub(1))..];
    tail.iter().sum::<f64>() / tail.len().max(1) as f64
}

/// Elastic generalized coordinate names of a history, in mode order.
fn zeta_names(h: &TimeHistory) -> Vec<String> {
    let mut v: Vec<String> = h
        .names()
        .into_iter()
        .filter(|n| n.starts_with("zeta_s_") && !n.contains("dot"))
        .map(String::from)
        .collect();
    v.sort_by_key(|n| {
        n.trim_start_matches("zeta_s_")
            .parse::<usize>()
            .unwrap_or(usize::MAX)
    });
    v
}

/// The equivalent rigid rotation −w/(x − x_h) of a corner displacement history \[rad\].
fn corner_angle(h: &TimeHistory, name: &str, x: f64, hinge_x: f64) -> Result<Vec<f64>, String> {
    let arm = x - hinge_x;
    if arm.abs() < 1e-9 {
        return Err(format!("{name}: corner on the hinge axis"));
    }
    Ok(h.signal(name)
        .map_err(err)?
        .iter()
        .map(|w| -w / arm)
        .collect())
}

fn verdict(passed: bool) -> &'static str {
    if passed { "pass" } else { "FAIL" }
}

/// Runs the suite.
pub fn run(args: &[String]) -> Result<ExitCode, String> {
    const USAGE: &str = "usage: cargo xtask validate [--out DIR] [--model FILE]";
    let mut out: Option<PathBuf> = None;
    let mut path = crate::reference_fin_path();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => out = Some(PathBuf::from(it.next().ok_or(USAGE)?)),
            "--model" => path = PathBuf::from(it.next().ok_or(USAGE)?),
            _ => return Err(USAGE.into()),
        }
    }
    if let Some(dir) = &out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let start = std::time::Instant::now();
    let pipeline = Pipeline::from_path(&path).map_err(err)?;
    let modal = pipeline.modal().map_err(err)?;
    let hinge_x = pipeline.model().fin.hinge_x;
    let flight = pipeline.flight().map_err(err)?;
    let mut claims = Vec::new();

    // Claim 1: loop stability by closed-loop eigenvalues, with the Bode picture.
    let loops = analyses::loop_margins(&pipeline).map_err(err)?;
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
    claims.push(Claim {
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
    });

    // Claim 2: flutter at sea level, Mach 0.75 (state space), with p-k alongside.
    let grid = VelocityGrid {
        start: 20.0,
        stop: 450.0,
        count: 87,
    };
    let ss = analyses::flutter(&pipeline, FlutterMethod::StateSpace, &grid).map_err(err)?;
    let pk = analyses::flutter(&pipeline, FlutterMethod::Pk, &grid).map_err(err)?;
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
    let matched_point =
        analyses::matched_point_flutter(&pipeline, FlutterMethod::StateSpace, &grid, 1e-3)
            .map_err(err)?;
    let (measured, passed) = match (&first, matched_point) {
        (Some(f), Some(mp)) => {
            let matched = mp.mach;
            let ok = f.mode == crate::calibrate::TARGET_FLUTTER_MODE
                && (f.velocity / crate::calibrate::TARGET_FLUTTER_SPEED - 1.0).abs() <= 0.03
                && (f.frequency_hz / crate::calibrate::TARGET_FLUTTER_FREQUENCY_HZ - 1.0).abs()
                    <= 0.10
                && (matched - 0.74).abs() <= 0.02;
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
        _ => (
            "no flutter below 450 m/s (or no matched point)".into(),
            false,
        ),
    };
    claims.push(Claim {
        id: 2,
        claim: "Flutter at sea level, Mach 0.75 (root locus)",
        paper: "mode 3 (hinge mode = 1, so elastic 2), 253.11 m/s, 144.1 Hz, M_eq 0.74".into(),
        measured,
        kind: Kind::Quantitative,
        passed,
    });

    // Claim 3: the PD design meets Table 1 on the rigid model.
    let act = analyses::actuator_report(&pipeline, false).map_err(err)?;
    let mut text = String::new();
    for c in &act.checks.checks {
        let _ = write!(text, "{} {:.4} {}; ", c.name, c.measured, c.unit);
    }
    claims.push(Claim {
        id: 3,
        claim: "PD design meets Table 1 on the rigid model",
        paper: "ts <= 50 ms (to 15 deg), sse <= 2 %, >= 300 deg/s at 6 N.m".into(),
        measured: text.trim_end_matches("; ").into(),
        kind: Kind::Quantitative,
        passed: act.checks.all_passed,
    });

    // Step responses.
    let sim_for =
        |t: Topology, amp_deg: f64, limited: bool, duration: f64| -> Result<StepResponse, String> {
            analyses::step_response(
                &pipeline,
                t,
                amp_deg.to_radians(),
                limited,
                duration,
                SAMPLE,
            )
            .map_err(err)
        };
    let sim = |t: Topology, amp_deg: f64, limited: bool| sim_for(t, amp_deg, limited, DURATION);
    let aem1_lin = sim(Topology::Aem1, 1.0, false)?;
    let aem1_lim = sim(Topology::Aem1, 1.0, true)?;
    let aem1_15 = sim(Topology::Aem1, 15.0, true)?;
    let aem2_lin = sim(Topology::Aem2, 1.0, false)?;
    let aem2_lim = sim_for(Topology::Aem2, 1.0, true, AEM2_DURATION)?;
    let rigid_lim = sim(Topology::Rigid, 1.0, true)?;

    // Claim 4: AEM1 unit step, linear and limited, at the transmission output.
    let meets = |r: &StepResponse| {
        let m = &r.summary.metrics;
        m.settling_time.is_some_and(|t| t <= SETTLING_REQUIREMENT)
            && m.steady_state_error_percent() <= STEADY_STATE_ERROR_REQUIREMENT
    };
    let (ml, mn) = (&aem1_lin.summary.metrics, &aem1_lim.summary.metrics);
    let ms = |t: Option<f64>| t.map_or("-".into(), |t| format!("{:.1} ms", 1e3 * t));
    claims.push(Claim {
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
        passed: meets(&aem1_lin) && meets(&aem1_lim) && ml.overshoot_percent() > mn.overshoot_percent(),
    });

    // Claim 5: elastic DOF at the outer corners of elements 1 and 42: the rotational DOF
    // θy (local pitch, the "angular position" of the paper's Fig. 8) decides; the rotation
    // equivalent to the displacement, −w/(x − x_h), is shown alongside.
    let corners = pipeline.corner_grids().map_err(err)?;
    let positions = modal.grid_positions();
    let h1 = &aem1_lim.history;
    let amplitude = aem1_lim.amplitude;
    let overshoot_and_deflection = |y: &[f64]| {
        let fin = tail_mean(y, 0.1);
        let peak = y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (
            100.0 * (peak - fin) / fin.abs().max(1e-12),
            100.0 * (fin - amplitude) / amplitude,
        )
    };
    let mut pitch_text = String::new();
    let mut equivalent_text = String::new();
    let mut overshoots = Vec::new();
    let mut deflections = Vec::new();
    for &(element, grid) in &corners {
        let pitch = h1
            .signal(&asefin::pipeline::corner_pitch_output_name(element))
            .map_err(err)?;
        let (overshoot, deflection) = overshoot_and_deflection(pitch);
        let _ = write!(
            pitch_text,
            "el. {element}: overshoot {overshoot:.1} %, static {deflection:+.1} %; "
        );
        overshoots.push(overshoot);
        deflections.push(deflection);
        let x = positions[modal.grid_index(grid).map_err(err)?][0];
        let name = asefin::pipeline::corner_output_name(element);
        let (_, equivalent) = overshoot_and_deflection(&corner_angle(h1, &name, x, hinge_x)?);
        let _ = write!(equivalent_text, "{equivalent:+.1} %, ");
    }
    claims.push(Claim {
        id: 5,
        claim: "AEM1 limited: corners of el. 1/42 overshoot, static elastic deflection (sse not met)",
        paper: "overshoot 20-40 %, static deflection ~15 %".into(),
        measured: format!(
            "rotational DOF: {} (static of -w/arm: {})",
            pitch_text.trim_end_matches("; "),
            equivalent_text.trim_end_matches(", ")
        ),
        kind: Kind::Qualitative,
        // An excursion inside the 2 % settling band is not an overshoot.
        passed: overshoots.iter().any(|o| *o > SETTLING_BAND_PERCENT)
            && deflections.iter().any(|d| d.abs() > STEADY_STATE_ERROR_REQUIREMENT),
    });

    // Claim 6: generalized coordinates of AEM1 (limited).
    let zetas = zeta_names(h1);
    let t1 = &h1.time;
    let early: Vec<f64> = zetas
        .iter()
        .map(|z| oscillation(t1, h1.signal(z).unwrap_or(&[]), 0.0, 0.05))
        .collect();
    let late: Vec<f64> = zetas
        .iter()
        .map(|z| oscillation(t1, h1.signal(z).unwrap_or(&[]), 0.05, DURATION))
        .collect();
    let argmax = |v: &[f64]| {
        (0..v.len())
            .max_by(|&a, &b| v[a].total_cmp(&v[b]))
            .unwrap_or(0)
    };
    let finals: Vec<f64> = zetas
        .iter()
        .map(|z| tail_mean(h1.signal(z).unwrap_or(&[]), 0.1))
        .collect();
    let (de, dl) = (argmax(&early), argmax(&late));
    claims.push(Claim {
        id: 6,
        claim: "AEM1 zeta_s: mode 1 dominates first 50 ms, later mode after; non-zero final values",
        paper: "mode 1 early, mode 2 late, all non-zero".into(),
        measured: format!(
            "early dominant mode {}, late dominant mode {}, finals [{}]",
            de + 1,
            dl + 1,
            finals
                .iter()
                .map(|f| format!("{f:.2e}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        kind: Kind::Qualitative,
        passed: de == 0 && dl != 0 && finals.iter().all(|f| f.abs() > 0.0),
    });

    // Claim 7: hinge moment of AEM1 (limited) vs the rigid steady-aerodynamics estimate.
    let hm = h1.signal("hinge_moment").map_err(err)?;
    let hs = h1.signal(analyses::HINGE_MOMENT_STEADY).map_err(err)?;
    let (hm_f, hs_f) = (tail_mean(hm, 0.1), tail_mean(hs, 0.1));
    let osc = oscillation(t1, hm, 0.02, DURATION);
    let rel = (hm_f - hs_f).abs() / hs_f.abs().max(1e-12);
    claims.push(Claim {
        id: 7,
        claim: "AEM1 hinge moment oscillatory; steady value differs from steady-aero estimate",
        paper: "oscillatory, steady values differ".into(),
        measured: format!(
            "oscillation {osc:.3e} N.m p-p after 20 ms; steady {hm_f:.4} vs estimate {hs_f:.4} N.m ({:.1} %)",
            100.0 * rel
        ),
        kind: Kind::Qualitative,
        passed: osc > 1e-3 * hm_f.abs().max(1e-9) && rel > 0.01,
    });

    // Claim 8: AEM1 +15 deg step, limited.
    let m15 = &aem1_15.summary.metrics;
    claims.push(Claim {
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
        passed: m15.overshoot_percent() <= 0.5 && m15.voltage_saturated_time > mn.voltage_saturated_time,
    });

    // Claim 9: AEM2 linear unit step grows without bound.
    let y2 = aem2_lin.history.signal("fin_root_angle").map_err(err)?;
    let t2 = &aem2_lin.history.time;
    let env_early = oscillation(t2, y2, 0.05, 0.1);
    let env_late = oscillation(t2, y2, DURATION - 0.05, DURATION);
    claims.push(Claim {
        id: 9,
        claim: "AEM2 linear unit step: unbounded growth",
        paper: "grows unboundedly".into(),
        measured: format!(
            "oscillation p-p {:.3e} deg (50-100 ms) -> {:.3e} deg (last 50 ms)",
            env_early.to_degrees(),
            env_late.to_degrees()
        ),
        kind: Kind::Qualitative,
        passed: env_late > 10.0 * env_early.max(1e-15),
    });

    // Claim 10: AEM2 limited unit step: a sustained limit cycle, first mode more pronounced.
    let lco = aem2_lim.summary.lco;
    let h2 = &aem2_lim.history;
    let ratio = |h: &TimeHistory| -> f64 {
        let z = zeta_names(h);
        if z.len() < 2 {
            return f64::NAN;
        }
        let a1 = oscillation(
            &h.time,
            h.signal(&z[0]).unwrap_or(&[]),
            0.5 * DURATION,
            DURATION,
        );
        let a2 = oscillation(
            &h.time,
            h.signal(&z[1]).unwrap_or(&[]),
            0.5 * DURATION,
            DURATION,
        );
        a1 / a2.max(1e-300)
    };
    let (r2, r1) = (ratio(h2), ratio(h1));
    claims.push(Claim {
        id: 10,
        claim: "AEM2 limited: sustained LCO; mode 1 more pronounced than in AEM1",
        paper: "sustained LCO, mode 1 dominant".into(),
        measured: match lco {
            Some(l) => format!(
                "LCO {:.3} deg at {:.1} Hz, {:?}; mode1/mode2 amplitude {r2:.2} (AEM1 {r1:.2})",
                l.amplitude_deg, l.frequency_hz, l.trend
            ),
            None => {
                format!("no oscillation detected; mode1/mode2 amplitude {r2:.2} (AEM1 {r1:.2})")
            }
        },
        kind: Kind::Qualitative,
        passed: lco.is_some_and(|l| l.trend == Trend::Sustained) && r2 > r1,
    });

    let elapsed = start.elapsed().as_secs_f64();
    print_table(&claims, &pipeline, &path, flight.velocity, elapsed);
    if let Some(dir) = &out {
        write_figures(
            dir,
            &pipeline,
            &[
                &aem1_lin, &aem1_lim, &aem1_15, &aem2_lin, &aem2_lim, &rigid_lim,
            ],
            &ss,
        )?;
        let rows: Vec<serde_json::Value> = claims
            .iter()
            .map(|c| serde_json::json!({"claim": c.id, "text": c.claim, "paper": c.paper, "asefin": c.measured, "kind": format!("{:?}", c.kind), "passed": c.passed}))
            .collect();
        std::fs::write(
            dir.join("claims.json"),
            serde_json::to_string_pretty(&rows).map_err(err)?,
        )
        .map_err(err)?;
    }
    Ok(if claims.iter().all(|c| c.passed) {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

fn print_table(
    claims: &[Claim],
    pipeline: &Pipeline,
    path: &std::path::Path,
    velocity: f64,
    elapsed: f64,
) {
    println!(
        "asefin validation: fin {} — nominal flight: sea level, U = {:.1} m/s, Mach {:.2} GAF",
        path.strip_prefix(crate::project_root())
            .unwrap_or(path)
            .display(),
        velocity,
        pipeline.mach().unwrap_or(f64::NAN)
    );
    println!(
        "{:<3} {:<4} {:<82} | {:<46} | {:<70} | verdict",
        "#", "kind", "claim", "paper", "asefin"
    );
    for c in claims {
        println!(
            "{:<3} {:<4} {:<82} | {:<46} | {:<70} | {}",
            c.id,
            if c.kind == Kind::Quantitative {
                "num"
            } else {
                "qual"
            },
            c.claim,
            c.paper,
            c.measured,
            verdict(c.passed)
        );
    }
    let passed = claims.iter().filter(|c| c.passed).count();
    println!("{passed} of {} claims pass ({elapsed:.2} s)", claims.len());
}

fn write_figures(
    dir: &Path,
    pipeline: &Pipeline,
    steps: &[&StepResponse; 6],
    flutter: &asefin_analysis::FlutterAnalysis,
) -> Result<(), String> {
    let [aem1_lin, aem1_lim, aem1_15, aem2_lin, aem2_lim, rigid_lim] = *steps;
    // Figure 6: Bode of FWTF1-3.
    let curves: Vec<_> = [Topology::Rigid, Topology::Aem1, Topology::Aem2]
        .iter()
        .map(|t| analyses::forward_path_bode(pipeline, *t))
        .collect::<Result<_, _>>()
        .map_err(err)?;
    asefin_actuator::bode::write_bode_svg(
        &dir.join("fig06_bode_fwtf.svg"),
        "Forward path transfer functions",
        &curves,
    )
    .map_err(err)?;
    let mut csv = String::from("loop,frequency_hz,magnitude_db,phase_deg\n");
    for c in &curves {
        for i in 0..c.omega.len() {
            let _ = writeln!(
                csv,
                "{},{},{},{}",
                c.name, c.frequency_hz[i], c.magnitude_db[i], c.phase_deg[i]
            );
        }
    }
    std::fs::write(dir.join("fig06_bode_fwtf.csv"), csv).map_err(err)?;
    let deg = 180.0_f64.to_degrees() / 180.0;
    let plot = |h: &TimeHistory,
                file: &str,
                title: &str,
                y: &str,
                scale: f64,
                signals: &[&str]|
     -> Result<(), String> {
        let options = PlotOptions {
            title: title.into(),
            y_label: y.into(),
            y_scale: scale,
            ..PlotOptions::default()
        };
        let present: Vec<&str> = signals
            .iter()
            .copied()
            .filter(|s| h.get(s).is_some())
            .collect();
        plot_time_histories(h, &present, &dir.join(file), &options).map_err(err)
    };
    // Figure 7: AEM1 transmission output, linear and limited (two files, same axes).
    plot(
        &aem1_lin.history,
        "fig07a_aem1_linear.svg",
        "AEM1 unit step, linear",
        "angle [deg]",
        deg,
        &["theta_com", "transmission_output"],
    )?;
    plot(
        &aem1_lim.history,
        "fig07b_aem1_limited.svg",
        "AEM1 unit step, power limited",
        "angle [deg]",
        deg,
        &["theta_com", "transmission_output"],
    )?;
    // Figure 8: elastic DOF (corner rotations and displacements) of AEM1 and the rigid fin.
    let mut rotation_names: Vec<String> = vec!["transmission_output".into()];
    rotation_names.extend(
        pipeline
            .corner_grids()
            .map_err(err)?
            .iter()
            .map(|(e, _)| asefin::pipeline::corner_pitch_output_name(*e)),
    );
    let rotation_refs: Vec<&str> = rotation_names.iter().map(String::as_str).collect();
    plot(
        &aem1_lim.history,
        "fig08_aem1_corner_rotations.svg",
        "AEM1 limited: local pitch rotation at the corners of elements 1 and 42",
        "angle [deg]",
        deg,
        &rotation_refs,
    )?;
    let corner_names: Vec<String> = pipeline
        .corner_grids()
        .map_err(err)?
        .iter()
        .map(|(e, _)| asefin::pipeline::corner_output_name(*e))
        .collect();
    let refs: Vec<&str> = corner_names.iter().map(String::as_str).collect();
    plot(
        &aem1_lim.history,
        "fig08_aem1_corner_displacements.svg",
        "AEM1 limited: corner displacements",
        "w [m]",
        1.0,
        &refs,
    )?;
    plot(
        &rigid_lim.history,
        "fig08_rigid_transmission_output.svg",
        "Rigid fin limited: transmission output",
        "angle [deg]",
        deg,
        &["theta_com", "transmission_output"],
    )?;
    // Figure 10: AEM1 generalized coordinates.
    let z1 = zeta_names(&aem1_lim.history);
    let z1r: Vec<&str> = z1.iter().map(String::as_str).collect();
    plot(
        &aem1_lim.history,
        "fig10_aem1_generalized_coordinates.svg",
        "AEM1 limited: elastic generalized coordinates",
        "zeta_s",
        1.0,
        &z1r,
    )?;
    // Figure 11: hinge moment.
    plot(
        &aem1_lim.history,
        "fig11_aem1_hinge_moment.svg",
        "AEM1 limited: hinge moment",
        "moment [N.m]",
        1.0,
        &["hinge_moment", analyses::HINGE_MOMENT_STEADY],
    )?;
    // Figure 12: +15 deg.
    plot(
        &aem1_15.history,
        "fig12_aem1_15deg.svg",
        "AEM1 +15 deg, power limited",
        "angle [deg]",
        deg,
        &["theta_com", "transmission_output"],
    )?;
    // Figures 13, 14: voltage and current, unit and 15 deg steps.
    plot(
        &aem1_lim.history,
        "fig13a_aem1_voltage_1deg.svg",
        "AEM1 1 deg: voltage",
        "voltage [V]",
        1.0,
        &["voltage_applied", "voltage_demand"],
    )?;
    plot(
        &aem1_15.history,
        "fig13b_aem1_voltage_15deg.svg",
        "AEM1 15 deg: voltage",
        "voltage [V]",
        1.0,
        &["voltage_applied", "voltage_demand"],
    )?;
    plot(
        &aem1_lim.history,
        "fig14a_aem1_current_1deg.svg",
        "AEM1 1 deg: current",
        "current [A]",
        1.0,
        &["current"],
    )?;
    plot(
        &aem1_15.history,
        "fig14b_aem1_current_15deg.svg",
        "AEM1 15 deg: current",
        "current [A]",
        1.0,
        &["current"],
    )?;
    // Figures 15, 16: AEM2 fin root, linear and limited.
    plot(
        &aem2_lin.history,
        "fig15_aem2_linear.svg",
        "AEM2 unit step, linear",
        "angle [deg]",
        deg,
        &["theta_com", "fin_root_angle"],
    )?;
    plot(
        &aem2_lim.history,
        "fig16_aem2_limited.svg",
        "AEM2 unit step, power limited",
        "angle [deg]",
        deg,
        &["theta_com", "fin_root_angle"],
    )?;
    // Figure 17: AEM2 generalized coordinates.
    let z2 = zeta_names(&aem2_lim.history);
    let z2r: Vec<&str> = z2.iter().map(String::as_str).collect();
    plot(
        &aem2_lim.history,
        "fig17_aem2_generalized_coordinates.svg",
        "AEM2 limited: elastic generalized coordinates",
        "zeta_s",
        1.0,
        &z2r,
    )?;
    // The numbers behind the time-history figures.
    for (name, r) in [
        ("aem1_linear", aem1_lin),
        ("aem1_limited", aem1_lim),
        ("aem1_15deg", aem1_15),
        ("aem2_linear", aem2_lin),
        ("aem2_limited", aem2_lim),
        ("rigid_limited", rigid_lim),
    ] {
        r.history
            .write_csv_path(&dir.join(format!("step_{name}.csv")))
            .map_err(err)?;
    }
    // Flutter (Table 2): V-g, V-f, root locus.
    asefin_analysis::output::plot_vg_svg(
        &dir.join("table2_vg.svg"),
        "V-g, sea level, Mach 0.75",
        &flutter.branches,
    )
    .map_err(err)?;
    asefin_analysis::output::plot_vf_svg(
        &dir.join("table2_vf.svg"),
        "V-f, sea level, Mach 0.75",
        &flutter.branches,
    )
    .map_err(err)?;
    asefin_analysis::output::plot_root_locus_svg(
        &dir.join("table2_root_locus.svg"),
        "Root locus",
        &flutter.branches,
    )
    .map_err(err)?;
    let file = std::fs::File::create(dir.join("table2_branches.csv")).map_err(err)?;
    asefin_analysis::output::write_branches_csv(file, &flutter.branches).map_err(err)?;
    Ok(())
}

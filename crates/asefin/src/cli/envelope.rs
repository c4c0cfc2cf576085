//! `asefin envelope MODEL`: flutter over the `[envelope]` Mach–altitude grid, the matched
//! boundary and the clearance margins; with `--out`, JSON, CSV tables and the envelope, margin
//! map and worst-point V-g/V-f plots.

use super::{CliError, CliResult, Output, OutputDir, err, print_json, say};
use asefin::envelope::{self, EnvelopeError, margins::EasMargin};
use std::path::Path;

impl From<EnvelopeError> for CliError {
    fn from(e: EnvelopeError) -> Self {
        if e.is_input() {
            Self::Input(e.to_string())
        } else {
            Self::Analysis(e.to_string())
        }
    }
}

fn verdict(passed: bool) -> &'static str {
    if passed { "pass" } else { "FAIL" }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |x| format!("{x:.digits$}"))
}

fn margin_line(m: &EasMargin, at: String, limit: String) -> String {
    // A sweep that found no flutter, the last Mach before the transonic gap and the last
    // analysed Mach before a band not analysed give lower bounds of the flutter EAS, not a
    // flutter EAS: marked ">=".
    let bound = if m.kind.is_lower_bound() { ">=" } else { "" };
    let margin = if bound.is_empty() {
        format!("{:.1}%", 100.0 * m.margin)
    } else {
        format!("{bound} {:.1}%", 100.0 * m.margin)
    };
    let eas = format!("{bound}{:.1}", m.flutter_equivalent_airspeed);
    format!(
        "{at:>10} {limit:>12} {:>10.1} {eas:>10} {margin:>9} {:>6.0}% {:<20} {}",
        m.limit_equivalent_airspeed,
        100.0 * m.required,
        serde_json::to_value(m.kind)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default(),
        verdict(m.passed)
    )
}

/// Runs the envelope of `model` and prints the boundary, the margins and the verdict (or the
/// JSON result); with `--out`, `envelope.json`, `envelope_points.csv`,
/// `envelope_margins.csv`, `envelope_trajectory.csv` (with a trajectory), `envelope.svg`,
/// `margin_map.svg`, and `worst_vg.svg`/`worst_vf.svg` at the worst point.
pub fn run(model: &Path, output: &Output) -> CliResult {
    let pipeline = super::load(model)?;
    let run = envelope::run_envelope(&pipeline, 0)?;
    let r = &run.result;
    if let Some(mut dir) = OutputDir::open(output, "envelope")? {
        dir.write(
            "envelope.json",
            &serde_json::to_string_pretty(r).map_err(err)?,
        )?;
        dir.write("envelope_points.csv", &envelope::output::points_csv(r))?;
        dir.write("envelope_margins.csv", &envelope::output::margins_csv(r))?;
        dir.write("envelope_checks.csv", &envelope::output::checks_csv(r))?;
        if !r.trajectory.is_empty() {
            dir.write(
                "envelope_trajectory.csv",
                &envelope::output::trajectory_csv(r),
            )?;
        }
        asefin::plot::write_envelope_svg(&dir.path("envelope.svg"), r)?;
        asefin::plot::write_margin_map_svg(&dir.path("margin_map.svg"), r)?;
        if let Some(k) = r.worst_point {
            let analysis = run.flutter_at(k)?;
            let p = &r.points[k];
            let at = format!("Mach {}, {} m", p.mach, p.altitude);
            asefin::plot::plot_vg_svg(
                &dir.path("worst_vg.svg"),
                &format!("V-g at {at}"),
                "m/s",
                &analysis.branches,
                (&analysis.report.flutter, &analysis.report.divergence),
            )?;
            asefin::plot::plot_vf_svg(
                &dir.path("worst_vf.svg"),
                &format!("V-f at {at}"),
                "m/s",
                &analysis.branches,
                (&analysis.report.flutter, &analysis.report.divergence),
            )?;
        }
        dir.finish()?;
    }
    if output.json {
        return print_json(r);
    }
    say!(
        "{} Mach x {} altitudes, flutter by {}; GAF {:.2} s, RFA {:.2} s, flutter {:.2} s, loop margins {:.2} s (task time); wall {:.2} s + {:.2} s",
        r.machs.len(),
        r.altitudes.len(),
        r.flutter_method.label(),
        r.times.gaf_seconds,
        r.times.rfa_seconds,
        r.times.flutter_seconds,
        r.times.loop_margin_seconds,
        r.times.mach_stage_wall_seconds,
        r.times.point_stage_wall_seconds
    );
    say!("{:>6} {:<36} {:>14}", "Mach", "method", "boundary [m]");
    for (i, m) in r.methods.iter().enumerate() {
        let method = match (m.mach_factor, &m.path) {
            (Some(f), _) => format!("{} ({} factor)", m.method, f.name()),
            (None, Some(path)) => format!("{} {path}", m.method),
            (None, None) => m.method.to_string(),
        };
        say!(
            "{:>6.3} {:<36} {:>14}",
            m.mach,
            method,
            opt(r.boundary[i], 0)
        );
    }
    say!("constant Mach:");
    say!(
        "{:>10} {:>12} {:>10} {:>10} {:>9} {:>7} {:<20} verdict",
        "Mach",
        "h_limit [m]",
        "EAS_lim",
        "EAS_f",
        "margin",
        "req",
        "kind"
    );
    for m in &r.constant_mach {
        say!(
            "{}",
            margin_line(m, format!("{:.3}", m.at), format!("{:.0}", m.limit))
        );
    }
    say!("constant altitude:");
    say!(
        "{:>10} {:>12} {:>10} {:>10} {:>9} {:>7} {:<20} verdict",
        "h [m]",
        "M_limit",
        "EAS_lim",
        "EAS_f",
        "margin",
        "req",
        "kind"
    );
    for m in &r.constant_altitude {
        say!(
            "{}",
            margin_line(m, format!("{:.0}", m.at), format!("{:.3}", m.limit))
        );
    }
    // What a bound's kind means, once, for the kinds the tables show.
    for (kind, meaning) in [
        (
            envelope::margins::MarginKind::NotAnalysed,
            "not-analysed: the line reaches a Mach not analysed (the transonic band) before any flutter; its EAS_f is the flight EAS of the last analysed Mach, a lower bound, and the line is not cleared",
        ),
        (
            envelope::margins::MarginKind::TransonicGap,
            "transonic-gap: the matched flutter Mach lies in the gap between the analysed subsonic and supersonic Machs; its EAS_f is that of the last Mach without flutter, a lower bound",
        ),
    ] {
        if r.constant_mach
            .iter()
            .chain(&r.constant_altitude)
            .any(|m| m.kind == kind)
        {
            say!("{meaning}");
        }
    }
    // Every point inside the envelope: each loop model's margins, the actuator's demand, the
    // governing requirement.
    let by = |p: &envelope::EnvelopePoint, topology: &str, requirement: envelope::Requirement| {
        p.checks
            .iter()
            .find(|c| c.topology == topology && c.requirement == requirement)
            .map_or("-".to_string(), |c| {
                let digits = if requirement == envelope::Requirement::Damping {
                    4
                } else {
                    2
                };
                let v = c
                    .measured
                    .map_or("-".to_string(), |m| format!("{m:.digits$}"));
                let v = if c.lower_bound {
                    format!(">={v}")
                } else if c.upper_bound {
                    format!("<={v}")
                } else {
                    v
                };
                if c.passed { v } else { format!("{v}!") }
            })
    };
    use envelope::Requirement as Req;
    let topologies: Vec<&str> = r.topologies.iter().map(|t| t.label()).collect();
    let mut header = format!("{:>6} {:>7}", "Mach", "h [m]");
    for t in &topologies {
        header += &format!(" {:>10} {:>8}", format!("{t} U_f%"), "-g");
        if *t != "locked" {
            header += &format!(" {:>7} {:>7}", "GM dB", "PM deg");
        }
    }
    header += &format!(
        " {:>8} {:>8} {:>9}  governing",
        "M_h N.m", "stall", "rate °/s"
    );
    say!(
        "points inside the envelope (value! = fails; U_f% = U_f/U - 1, GM/PM at U; M_h = hinge moment of the {}° command):",
        r.requirements.command_deg
    );
    say!("{header}");
    for p in r.points.iter().filter(|p| p.inside_envelope) {
        let mut row = format!("{:>6.3} {:>7.0}", p.mach, p.altitude);
        if !p.analysed {
            say!(
                "{row}  not analysed: transonic ({} < M < {}), not cleared",
                r.transonic_gap.0,
                r.transonic_gap.1
            );
            continue;
        }
        for t in &topologies {
            row += &format!(
                " {:>10} {:>8}",
                by(p, t, Req::FlutterMargin),
                by(p, t, Req::Damping)
            );
            if *t != "locked" {
                row += &format!(
                    " {:>7} {:>7}",
                    by(p, t, Req::GainMargin),
                    by(p, t, Req::PhaseMargin)
                );
            }
        }
        row += &format!(
            " {:>8} {:>8} {:>9}  {}",
            by(p, "actuator", Req::HingeMoment),
            p.actuator
                .as_ref()
                .map_or("-".to_string(), |a| format!("{:.2}", a.stall_torque)),
            by(p, "actuator", Req::RateUnderLoad),
            p.governing.map_or("-".to_string(), |g| {
                let c = &p.checks[g];
                format!(
                    "{} {} {}",
                    c.topology,
                    c.requirement.label(),
                    if c.passed { "pass" } else { "FAIL" }
                )
            })
        );
        say!("{row}");
    }
    let req = &r.requirements;
    say!(
        "least damping -g of the locked fin inside the envelope: {} (required {})",
        opt(r.min_damping, 4),
        req.min_damping
    );
    let loops_checked = r
        .topologies
        .iter()
        .any(|t| *t != asefin_analysis::envelope::EnvelopeTopology::Locked);
    if loops_checked {
        say!(
            "least AEM1/AEM2 gain margin: {} dB (required {}), phase margin: {} deg (required {})",
            opt(r.min_gain_margin_db, 2),
            req.gain_margin_db,
            opt(r.min_phase_margin_deg, 1),
            req.phase_margin_deg
        );
    }
    if let Some(g) = &r.governing {
        let p = &r.points[g.point];
        say!(
            "governing requirement: {} at Mach {}, altitude {} m",
            envelope::output::describe_check(&g.check),
            p.mach,
            p.altitude
        );
    } else if let Some(k) = r.worst_point {
        let p = &r.points[k];
        say!(
            "worst point: Mach {}, altitude {} m, U_f/U {} {:.3} ({})",
            p.mach,
            p.altitude,
            if p.flutter_velocity.is_some() {
                "="
            } else {
                ">="
            },
            p.speed_ratio,
            p.flutter_mode
                .as_deref()
                .unwrap_or("no flutter in the sweep: a lower bound")
        );
    }
    for t in &r.trajectory {
        say!(
            "trajectory t = {:>7.2} s  M {:.3}  h {:>7.0} m  EAS {:>7.1}  margin {}  {}",
            t.time,
            t.mach,
            t.altitude,
            t.equivalent_airspeed,
            t.margin
                .map_or("-".into(), |m| format!("{:.1}%", 100.0 * m)),
            t.passed.map_or("-", verdict)
        );
    }
    let not_analysed: Vec<String> = r
        .methods
        .iter()
        .filter(|m| m.method == envelope::NOT_ANALYSED)
        .filter(|m| {
            r.points
                .iter()
                .any(|p| p.mach == m.mach && p.inside_envelope)
        })
        .map(|m| format!("{}", m.mach))
        .collect();
    if not_analysed.is_empty() && r.transonic_band_in_envelope {
        say!(
            "envelope cleared: no (the flight envelope reaches the transonic band {} < M < {}, which no method analyses)",
            r.transonic_gap.0,
            r.transonic_gap.1
        );
    } else if not_analysed.is_empty() {
        say!("envelope cleared: {}", if r.passed { "yes" } else { "no" });
    } else {
        say!(
            "envelope cleared: no (Mach {} inside the envelope not analysed: transonic, {} < M < {})",
            not_analysed.join(", "),
            r.transonic_gap.0,
            r.transonic_gap.1
        );
    }
    Ok(())
}

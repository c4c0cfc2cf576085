//! `cargo xtask calibrate`: tunes free structural parameters of a fin (the paper does not
//! publish its own) so that its flutter point reproduces a target, by default the paper's
//! Table 2: flutter of "aeroelastic mode 3" (= elastic mode 2, [`TARGET_FLUTTER_MODE`]) at
//! 253.11 m/s, 144.1 Hz, sea level, Mach 0.75.
//!
//! Method: Nelder–Mead (asefin-core) on the logarithms of the tuned parameters, starting from
//! the values in the base model file; each evaluation runs the whole chain (finite elements →
//! modes → DLM GAF → Roger RFA → state-space flutter). The objective is
//! (U_f/U_target − 1)² + (f_f/f_target − 1)² for the crossing of the target branch, plus a
//! penalty when another branch flutters first or the target does not flutter in the velocity
//! range. With more parameters than the two targets the problem is underdetermined: the
//! result is the solution Nelder–Mead reaches from the starting point, not a unique one.
//! The result is printed; the engineer copies it into the model file (so that the file keeps
//! its comments) and documents it in docs/validation.md.

use asefin::Pipeline;
use asefin::analyses::{self, VelocityGrid};
use asefin::model::ModelFile;
use asefin_analysis::FlutterMethod;
use std::process::ExitCode;

/// The paper's Table 2.
pub const TARGET_FLUTTER_SPEED: f64 = 253.11;
/// The paper's Table 2 \[Hz\].
pub const TARGET_FLUTTER_FREQUENCY_HZ: f64 = 144.1;
/// The paper's Table 2: "Aeroelastic Mode 3", read as the third mode of the fin counting the
/// rigid hinge (control) mode as the first, i.e. the second elastic mode. The paper's own text
/// (discussion of its Fig. 10) says the second aeroelastic mode "is the one at which the flutter
/// is expected", and a fin with a stiff spindle flutters in the bending–pitch coalescence of
/// its first two elastic modes; docs/theory.md ("Deviations") gives the reasoning.
pub const TARGET_FLUTTER_MODE: &str = "elastic 2";

/// The parameters tuned when none are named: the documented calibration of the reference fin
/// (docs/validation/01-claims.md §1.1).
const DEFAULT_PARAMETERS: [&str; 3] = ["fin.thickness", "shaft.torsional_stiffness", "fin.span"];

/// Evaluations allowed to Nelder–Mead.
const MAX_EVALUATIONS: usize = 150;

/// A tuned parameter: (section.key, accessor).
struct Parameter {
    name: &'static str,
    get: fn(&ModelFile) -> f64,
    set: fn(&mut ModelFile, f64),
}

fn parameters() -> Vec<Parameter> {
    vec![
        Parameter {
            name: "fin.thickness",
            get: |m| m.fin.thickness.unwrap_or(0.0),
            set: |m, v| m.fin.thickness = Some(v),
        },
        Parameter {
            name: "shaft.torsional_stiffness",
            get: |m| m.shaft.as_ref().map_or(0.0, |s| s.torsional_stiffness),
            set: |m, v| {
                if let Some(s) = m.shaft.as_mut() {
                    s.torsional_stiffness = v;
                }
            },
        },
        Parameter {
            name: "shaft.bending_stiffness",
            get: |m| {
                m.shaft
                    .as_ref()
                    .and_then(|s| s.bending_stiffness)
                    .unwrap_or(0.0)
            },
            set: |m, v| {
                if let Some(s) = m.shaft.as_mut() {
                    s.bending_stiffness = Some(v);
                }
            },
        },
        Parameter {
            name: "fin.span",
            get: |m| m.fin.span,
            set: |m, v| m.fin.span = v,
        },
        Parameter {
            // Root and tip chord together (taper ratio kept), and the hinge with them.
            name: "fin.chord",
            get: |m| m.fin.root_chord,
            set: |m, v| {
                let scale = v / m.fin.root_chord;
                m.fin.root_chord = v;
                m.fin.tip_chord *= scale;
                m.fin.hinge_x *= scale;
            },
        },
        Parameter {
            name: "fin.hinge_x",
            get: |m| m.fin.hinge_x,
            set: |m, v| m.fin.hinge_x = v,
        },
        Parameter {
            name: "shaft.translational_stiffness",
            get: |m| {
                m.shaft
                    .as_ref()
                    .and_then(|s| s.translational_stiffness)
                    .unwrap_or(0.0)
            },
            set: |m, v| {
                if let Some(s) = m.shaft.as_mut() {
                    s.translational_stiffness = Some(v);
                }
            },
        },
    ]
}

/// Flutter speed \[m/s\], frequency \[Hz\] of the target mode and the first flutter speed of
/// any other mode, for a model.
/// (speed \[m/s\], frequency \[Hz\]) of the target mode's crossing, if any.
pub(crate) type Crossing = Option<(f64, f64)>;

/// The flutter point the calibration aims at (default: the paper's Table 2).
struct Target {
    /// Branch label, e.g. `elastic 2`.
    mode: String,
    /// Flutter speed \[m/s\].
    speed: f64,
    /// Flutter frequency \[Hz\].
    frequency_hz: f64,
}

impl Default for Target {
    fn default() -> Self {
        Self {
            mode: TARGET_FLUTTER_MODE.into(),
            speed: TARGET_FLUTTER_SPEED,
            frequency_hz: TARGET_FLUTTER_FREQUENCY_HZ,
        }
    }
}

/// The target branch's crossing and the first flutter speed \[m/s\] of any other branch.
pub(crate) fn flutter_point(
    model: &ModelFile,
    mode: &str,
) -> Result<(Crossing, Option<f64>), String> {
    let pipeline = Pipeline::new(model.clone());
    let grid = VelocityGrid {
        start: 20.0,
        stop: 450.0,
        count: 87,
    };
    let result = analyses::flutter(&pipeline, FlutterMethod::StateSpace, &grid)
        .map_err(|e| e.to_string())?;
    let target = result
        .report
        .flutter
        .iter()
        .find(|c| c.mode == mode)
        .map(|c| (c.velocity, c.frequency_hz));
    let other = result
        .report
        .flutter
        .iter()
        .filter(|c| c.mode != mode)
        .map(|c| c.velocity)
        .fold(None, |acc: Option<f64>, v| {
            Some(acc.map_or(v, |a| a.min(v)))
        });
    Ok((target, other))
}

/// Plausibility bounds: a hinge axis outside the root chord is not a fin, a solid plate fin
/// is 1–8 mm thick, span and root chord stay within 50–500 mm, and with
/// `--min-bending-stiffness K` a root-bending stiffness below K [N·m/rad] is refused (the
/// documented runs with K = 300 and 1000 show that Table 2 is then out of reach, see
/// docs/validation.md). Points outside are refused.
fn plausible(model: &ModelFile, min_bending_stiffness: f64) -> bool {
    let shaft_ok = model.shaft.as_ref().is_none_or(|s| {
        s.bending_stiffness
            .is_none_or(|k| k >= min_bending_stiffness)
    });
    let thickness_ok = model
        .fin
        .thickness
        .is_none_or(|t| (1.0e-3..=8.0e-3).contains(&t));
    let planform_ok =
        (0.05..=0.5).contains(&model.fin.span) && (0.05..=0.5).contains(&model.fin.root_chord);
    shaft_ok
        && thickness_ok
        && planform_ok
        && model.fin.hinge_x > 0.0
        && model.fin.hinge_x < model.fin.root_chord
}

fn objective(model: &ModelFile, target: &Target, min_bending_stiffness: f64) -> f64 {
    if !plausible(model, min_bending_stiffness) {
        return f64::NAN;
    }
    match flutter_point(model, &target.mode) {
        Ok((Some((u, f)), other)) => {
            let mut j = (u / target.speed - 1.0).powi(2) + (f / target.frequency_hz - 1.0).powi(2);
            if let Some(uo) = other
                && uo < u
            {
                j += 1.0 + (u - uo) / u;
            }
            j
        }
        Ok((None, _)) => 10.0,
        Err(_) => f64::NAN,
    }
}

/// Exploration: a coarse grid over thickness and the three shaft stiffnesses, run in parallel;
/// prints the modes and the first flutter crossing (branch, speed, frequency) of every point.
fn grid_search(base: &ModelFile) -> Result<ExitCode, String> {
    let mut points = Vec::new();
    for t in [0.0015, 0.002, 0.0025, 0.003] {
        for kt in [100.0, 200.0, 400.0, 1000.0, 3000.0] {
            for kb in [100.0, 1000.0, 2.0e4] {
                for kz in [3.0e4, 1.0e5, 3.0e5, 1.0e7] {
                    points.push([t, kt, kb, kz]);
                }
            }
        }
    }
    let all = parameters();
    let results = asefin_analysis::run_sweep(
        &points,
        |x| {
            let mut m = base.clone();
            let names = [
                "fin.thickness",
                "shaft.torsional_stiffness",
                "shaft.bending_stiffness",
                "shaft.translational_stiffness",
            ];
            for (name, v) in names.iter().zip(x) {
                if let Some(p) = all.iter().find(|p| p.name == *name) {
                    (p.set)(&mut m, *v);
                }
            }
            let pipeline = Pipeline::new(m.clone());
            let grid = VelocityGrid {
                start: 20.0,
                stop: 450.0,
                count: 87,
            };
            let freqs = pipeline
                .modal()
                .map(|md| md.elastic_frequencies_hz().to_vec())
                .unwrap_or_default();
            let first = analyses::flutter(&pipeline, FlutterMethod::StateSpace, &grid)
                .ok()
                .and_then(|r| {
                    r.report
                        .flutter
                        .iter()
                        .min_by(|a, b| a.velocity.total_cmp(&b.velocity))
                        .cloned()
                });
            (freqs, first)
        },
        None,
    )
    .map_err(|e| e.to_string())?;
    for (x, (freqs, first)) in points.iter().zip(&results) {
        let f: Vec<String> = freqs.iter().map(|f| format!("{f:.0}")).collect();
        match first {
            Some(c) => println!(
                "t={:.4} kt={:.0} kb={:.0} kz={:.0e} | {} | {} {:.1} m/s {:.1} Hz",
                x[0],
                x[1],
                x[2],
                x[3],
                f.join(" "),
                c.mode,
                c.velocity,
                c.frequency_hz
            ),
            None => println!(
                "t={:.4} kt={:.0} kb={:.0} kz={:.0e} | {} | none",
                x[0],
                x[1],
                x[2],
                x[3],
                f.join(" ")
            ),
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Runs the calibration from the values in the reference fin's file.
///
/// Arguments: `--grid` (phase 1 only), `--base FILE` (start from another model file than
/// `fixtures/reference-fin.toml`), `--mode LABEL`, `--speed U`, `--frequency-hz F` (another
/// target than Table 2), `--min-bending-stiffness K`, and the names of the
/// parameters to tune (default [`DEFAULT_PARAMETERS`]: thickness, actuator torsional stiffness
/// and span; also `shaft.bending_stiffness`, `shaft.translational_stiffness`, `fin.chord` (both
/// chords and the hinge scaled together) and `fin.hinge_x`).
pub fn run(args: &[String]) -> Result<ExitCode, String> {
    let mut base_path = crate::reference_fin_path();
    let mut min_bending_stiffness = 0.0;
    let mut grid = false;
    let mut target = Target::default();
    let mut names: Vec<&String> = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--grid" {
            grid = true;
        } else if a == "--base" {
            base_path = it.next().ok_or("--base needs a model file")?.into();
        } else if a == "--mode" {
            target.mode = it
                .next()
                .ok_or("--mode needs a branch label, e.g. \"elastic 2\"")?
                .clone();
        } else if a == "--speed" {
            target.speed = it
                .next()
                .and_then(|v| v.parse().ok())
                .filter(|v: &f64| v.is_finite() && *v > 0.0)
                .ok_or("--speed needs a positive number [m/s]")?;
        } else if a == "--frequency-hz" {
            target.frequency_hz = it
                .next()
                .and_then(|v| v.parse().ok())
                .filter(|v: &f64| v.is_finite() && *v > 0.0)
                .ok_or("--frequency-hz needs a positive number [Hz]")?;
        } else if a == "--min-bending-stiffness" {
            min_bending_stiffness = it
                .next()
                .and_then(|v| v.parse().ok())
                .ok_or("--min-bending-stiffness needs a number [N.m/rad]")?;
        } else {
            names.push(a);
        }
    }
    let base = ModelFile::from_path(&base_path).map_err(|e| e.to_string())?;
    if grid {
        return grid_search(&base);
    }
    let all = parameters();
    let tuned: Vec<&Parameter> = if names.is_empty() {
        all.iter()
            .filter(|p| DEFAULT_PARAMETERS.contains(&p.name))
            .collect()
    } else {
        names
            .iter()
            .map(|a| {
                all.iter()
                    .find(|p| p.name == a.as_str())
                    .ok_or_else(|| format!("unknown parameter {a}"))
            })
            .collect::<Result<_, _>>()?
    };
    let x0: Vec<f64> = tuned.iter().map(|p| (p.get)(&base).ln()).collect();
    if x0.iter().any(|x| !x.is_finite()) {
        return Err("every tuned parameter must be present and positive in the base model".into());
    }
    let apply = |x: &[f64]| -> ModelFile {
        let mut m = base.clone();
        for (p, v) in tuned.iter().zip(x) {
            (p.set)(&mut m, v.exp());
        }
        m
    };
    let start = std::time::Instant::now();
    let mut evaluations = 0;
    let (best, value) = asefin_core::optimize::nelder_mead(
        |x| {
            evaluations += 1;
            let j = objective(&apply(x), &target, min_bending_stiffness);
            eprintln!(
                "eval {evaluations:3}  J = {j:.3e}  {}",
                tuned
                    .iter()
                    .zip(x)
                    .map(|(p, v)| format!("{} = {:.5e}", p.name, v.exp()))
                    .collect::<Vec<_>>()
                    .join("  ")
            );
            j
        },
        &x0,
        0.15,
        MAX_EVALUATIONS,
        1e-6,
    );
    let model = apply(&best);
    let (crossing, other) = flutter_point(&model, &target.mode)?;
    println!(
        "calibrated in {evaluations} evaluations, {:.1} s, objective {value:.3e}{}",
        start.elapsed().as_secs_f64(),
        if evaluations >= MAX_EVALUATIONS {
            " (stopped at the evaluation limit)"
        } else {
            ""
        }
    );
    for (p, v) in tuned.iter().zip(&best) {
        println!("{} = {:.6e}", p.name, v.exp());
    }
    match crossing {
        Some((u, f)) => println!(
            "{}: flutter at {u:.2} m/s, {f:.2} Hz (target {} m/s, {} Hz)",
            target.mode, target.speed, target.frequency_hz
        ),
        None => {
            println!(
                "{} does not flutter in the range (branch labels are `elastic N`; see `asefin flutter`)",
                target.mode
            );
            return Ok(ExitCode::FAILURE);
        }
    }
    if let Some(uo) = other {
        println!("another branch flutters at {uo:.2} m/s");
    }
    Ok(ExitCode::SUCCESS)
}

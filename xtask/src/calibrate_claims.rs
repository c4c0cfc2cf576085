//! `cargo xtask calibrate --claims N`: a search for a reference fin that reproduces every claim
//! of the paper with the PD designed on the rigid model (the paper's procedure) and stays
//! plausible, over N candidates of a deterministic low-discrepancy (Halton) sample of the
//! parameters that may vary. For each candidate: the gains of `asefin actuator --design`, every
//! claim of `cargo xtask validate`, and the plausibility numbers (elastic deflection at the 15°
//! step against the plate thickness, transmission wind-up at 6 N·m against the 0.3° budget).
//! It prints the candidates ranked by the number of claims they reproduce (plausible ones
//! first), with the claims each gives up: the trade-off table of docs/validation/01-claims.md §1.2d.
//!
//! `--space` picks what varies: `table-2` (default; the calibrated structure kept, the flight
//! speed as a fraction of the candidate's flutter speed, modal damping, design targets, fin-side
//! inertia, motor and gear), `controller` (structure, modes and flutter point untouched: flight
//! fraction, design targets, derivative filter, motor, gear; the search that placed the
//! reference fin's design) or `wide` (planform, plate, shaft, motor, gear). Every other key
//! keeps the `--base` model's value (default the reference fin, with its design targets).
//! `recalibrated` recalibrates every candidate to Table 2 and reports the speed windows of
//! each claim (`calibrate_windows`).

use crate::validate::{all_claims, plausibility, with_designed_gains};
use asefin::Pipeline;
use asefin::model::ModelFile;
use rayon::prelude::*;
use std::process::ExitCode;

/// One searched dimension: the model keys set to the same value (a motor's torque and back-EMF
/// constants are one number in SI) and its bounds (SI).
struct Dimension {
    keys: &'static [&'static str],
    lo: f64,
    hi: f64,
}

const fn dim(keys: &'static [&'static str], lo: f64, hi: f64) -> Dimension {
    Dimension { keys, lo, hi }
}

/// `--space wide`: planform, hinge, plate, shaft, motor, gear — the structure moves, so
/// Table 2's flutter point (claim 2) is whatever the sample gives.
const WIDE: [Dimension; 7] = [
    dim(&["fin.thickness"], 1.0e-3, 3.5e-3),
    dim(&["fin.span"], 0.12, 0.20),
    dim(&["fin.hinge_x"], 0.06, 0.10),
    dim(&["material.youngs_modulus"], 40e9, 120e9),
    dim(&["shaft.torsional_stiffness"], 150.0, 3000.0),
    dim(&["actuator.gear_ratio"], 30.0, 120.0),
    dim(&["actuator.torque_constant"], 0.03, 0.08),
];

/// The pseudo key of the flight velocity as a fraction of the candidate's own first flutter
/// speed (of any branch; Table 2's speed when it does not flutter below 450 m/s): a flight
/// condition below flutter whatever the damping and inertia of the candidate do to it.
const VELOCITY_OVER_FLUTTER: &str = "flight.velocity/U_F";

/// `--space table-2` (default): the base fin's calibrated structure is kept (thickness, span,
/// material, shaft stiffness: Table 2's flutter point, claim 2), and what the paper does not
/// fix is searched: the flight condition of the simulations (the paper does not state it;
/// below the 253 m/s flutter speed), the modal damping (no test data; metal and composite
/// fins 0.5–3 %), the design targets of the rigid-model PD (ζ, settling time within Table 1's
/// 50 ms), the fin-side inertia of the transmission (output gear, spindle, coupling, sensor)
/// and the motor and gear.
const TABLE_2: [Dimension; 7] = [
    dim(&[VELOCITY_OVER_FLUTTER], 0.80, 0.97),
    dim(&["modes.damping_ratio"], 0.005, 0.03),
    dim(&["controller.design_settling_time"], 0.010, 0.045),
    dim(&["controller.design_damping_ratio"], 0.6, 0.9),
    dim(&["shaft.inertia"], 1.0e-5, 3.0e-4),
    dim(&["actuator.gear_ratio"], 30.0, 120.0),
    dim(
        &["actuator.torque_constant", "actuator.back_emf_constant"],
        0.03,
        0.08,
    ),
];

/// `--space controller`: only what leaves the fin's structure, modes, aerodynamics and flutter
/// point untouched (claim 2 exactly as calibrated): the flight condition below flutter, the
/// design targets and derivative filter of the rigid-model PD, and the motor and gear.
const CONTROLLER: [Dimension; 6] = [
    dim(&[VELOCITY_OVER_FLUTTER], 0.80, 0.97),
    dim(&["controller.design_settling_time"], 0.010, 0.045),
    dim(&["controller.design_damping_ratio"], 0.6, 0.9),
    dim(&["controller.derivative_time_constant"], 0.3e-3, 3.0e-3),
    dim(&["actuator.gear_ratio"], 30.0, 120.0),
    dim(
        &["actuator.torque_constant", "actuator.back_emf_constant"],
        0.03,
        0.08,
    ),
];

/// Largest elastic deflection at the 15° step still within small-deflection plate theory, in
/// plate thicknesses.
const MAX_DEFLECTION_PER_THICKNESS: f64 = 0.5;
/// Table 1's steady-state budget of a 15° command \[deg\].
const WIND_UP_BUDGET_DEG: f64 = 0.3;

/// The i-th point (i ≥ 1) of the Halton sequence in base `base`, in [0, 1).
pub(crate) fn halton(mut i: usize, base: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= base as f64;
        r += f * (i % base) as f64;
        i /= base;
    }
    r
}

const PRIMES: [usize; 7] = [2, 3, 5, 7, 11, 13, 17];

/// One evaluated candidate.
struct Candidate {
    values: Vec<f64>,
    passed: Vec<bool>,
    plausible: bool,
    note: String,
}

fn evaluate(base: &ModelFile, space: &[Dimension], values: &[f64]) -> Result<Candidate, String> {
    let mut model = base.clone();
    let mut velocity_fraction = None;
    for (d, v) in space.iter().zip(values) {
        for key in d.keys {
            if *key == VELOCITY_OVER_FLUTTER {
                velocity_fraction = Some(*v);
                continue;
            }
            model = model.with_value(key, *v).map_err(|e| e.to_string())?;
        }
    }
    let mut flutter_speed = None;
    if let Some(fraction) = velocity_fraction {
        let (target, other) =
            crate::calibrate::flutter_point(&model, crate::calibrate::TARGET_FLUTTER_MODE)?;
        let first = match (target.map(|t| t.0), other) {
            (Some(a), Some(b)) => a.min(b),
            (Some(a), None) | (None, Some(a)) => a,
            (None, None) => crate::calibrate::TARGET_FLUTTER_SPEED,
        };
        flutter_speed = Some(first);
        model = model
            .with_value("flight.velocity", fraction * first)
            .map_err(|e| e.to_string())?;
    }
    let model_velocity = model
        .flight
        .as_ref()
        .and_then(|f| f.velocity)
        .unwrap_or(f64::NAN);
    let (pipeline, gains) = with_designed_gains(&Pipeline::new(model))?;
    let (claims, steps, _) = all_claims(&pipeline)?;
    let p = plausibility::measure(&pipeline, &steps)?;
    let plausible = p.deflection_per_thickness <= MAX_DEFLECTION_PER_THICKNESS
        && p.wind_up_deg.is_none_or(|w| w <= WIND_UP_BUDGET_DEG);
    Ok(Candidate {
        values: values.to_vec(),
        passed: claims.iter().map(|c| c.passed).collect(),
        plausible,
        note: format!(
            "{}K_P {:.0}, K_D {:.3}; deflection {}, wind-up {}, first mode {:.0} Hz, crossover {}",
            flutter_speed.map_or(String::new(), |u| format!(
                "U_F {u:.1} m/s, flight {:.1} m/s; ",
                model_velocity
            )),
            gains.kp(),
            gains.kd(),
            if p.deflection_per_thickness.is_finite() && p.deflection_per_thickness < 1e3 {
                format!("{:.2} t", p.deflection_per_thickness)
            } else {
                "unbounded (the 15 deg AEM1 step diverges)".into()
            },
            p.wind_up_deg.map_or("-".into(), |w| format!("{w:.2} deg")),
            p.first_mode_hz,
            p.crossover_hz.map_or("-".into(), |f| format!("{f:.0} Hz"))
        ),
    })
}

/// Runs the search: `--claims N` candidates, `--base FILE` the model (default the reference fin).
pub fn run(args: &[String]) -> Result<ExitCode, String> {
    const USAGE: &str = "usage: cargo xtask calibrate --claims N [--space table-2|controller|wide|recalibrated] [--matched] [--current-loop] [--profile double-wedge|hexagonal|naca4|naca65a] [--base FILE]";
    let mut count = 0usize;
    let mut space: &[Dimension] = &TABLE_2;
    let mut recalibrated = false;
    let mut options = crate::calibrate_windows::SearchOptions::default();
    let mut base_path = crate::reference_fin_path();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--claims" => {
                count = it
                    .next()
                    .and_then(|n| n.parse().ok())
                    .filter(|n| *n > 0)
                    .ok_or(USAGE)?;
            }
            "--base" => base_path = it.next().ok_or(USAGE)?.into(),
            "--matched" => options.matched = true,
            "--current-loop" => options.current_loop = true,
            "--profile" => {
                use asefin_modal::ProfileKind;
                options.profile = Some(match it.next().map(String::as_str) {
                    Some("double-wedge") => ProfileKind::DoubleWedge,
                    Some("hexagonal") => ProfileKind::Hexagonal,
                    Some("naca4") => ProfileKind::Naca4,
                    Some("naca65a") => ProfileKind::Naca65a,
                    _ => return Err(USAGE.into()),
                });
            }
            "--space" => {
                space = match it.next().map(String::as_str) {
                    Some("table-2") => &TABLE_2,
                    Some("wide") => &WIDE,
                    Some("controller") => &CONTROLLER,
                    Some("recalibrated") => {
                        recalibrated = true;
                        &TABLE_2
                    }
                    _ => return Err(USAGE.into()),
                }
            }
            _ => return Err(USAGE.into()),
        }
    }
    if count == 0 {
        return Err(USAGE.into());
    }
    let base = ModelFile::from_path(&base_path).map_err(|e| e.to_string())?;
    if (options.matched || options.current_loop || options.profile.is_some()) && !recalibrated {
        return Err("--matched, --current-loop and --profile need --space recalibrated".into());
    }
    if recalibrated {
        crate::calibrate_windows::run(count, &base, options)?;
        return Ok(ExitCode::SUCCESS);
    }
    let start = std::time::Instant::now();
    let mut results: Vec<(usize, Result<Candidate, String>)> = (1..=count)
        .into_par_iter()
        .map(|i| {
            let values: Vec<f64> = space
                .iter()
                .zip(PRIMES)
                .map(|(d, p)| d.lo + (d.hi - d.lo) * halton(i, p))
                .collect();
            (i, evaluate(&base, space, &values))
        })
        .collect();
    let score = |c: &Candidate| (c.plausible, c.passed.iter().filter(|p| **p).count());
    results.sort_by(|a, b| match (&a.1, &b.1) {
        (Ok(x), Ok(y)) => score(y).cmp(&score(x)).then(a.0.cmp(&b.0)),
        (Ok(_), Err(_)) => std::cmp::Ordering::Less,
        (Err(_), Ok(_)) => std::cmp::Ordering::Greater,
        (Err(_), Err(_)) => a.0.cmp(&b.0),
    });
    println!(
        "{count} candidates with designed gains in {:.0} s; plausible = deflection <= {MAX_DEFLECTION_PER_THICKNESS} t at 15 deg and wind-up <= {WIND_UP_BUDGET_DEG} deg",
        start.elapsed().as_secs_f64()
    );
    println!(
        "| # | {} | plausible | claims passed | claims given up | notes |",
        space
            .iter()
            .map(|d| d.keys[0])
            .collect::<Vec<_>>()
            .join(" | ")
    );
    println!("|---|{}---|---|---|---|", "---|".repeat(space.len()));
    let mut failures = 0;
    for (i, r) in results.iter().take(12) {
        match r {
            Ok(c) => {
                let lost: Vec<String> = c
                    .passed
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| !**p)
                    .map(|(k, _)| (k + 1).to_string())
                    .collect();
                println!(
                    "| {i} | {} | {} | {} of {} | {} | {} |",
                    c.values
                        .iter()
                        .map(|v| format!("{v:.4e}"))
                        .collect::<Vec<_>>()
                        .join(" | "),
                    if c.plausible { "yes" } else { "no" },
                    c.passed.iter().filter(|p| **p).count(),
                    c.passed.len(),
                    lost.join(", "),
                    c.note
                );
            }
            Err(e) => {
                failures += 1;
                println!("| {i} | failed: {e} |");
            }
        }
    }
    let total_failed = results.iter().filter(|r| r.1.is_err()).count();
    if total_failed > failures {
        println!("{total_failed} candidates could not be evaluated:");
        for (i, r) in &results {
            if let Err(e) = r {
                println!("  candidate {i}: {e}");
            }
        }
    }
    let all = results
        .first()
        .and_then(|r| r.1.as_ref().ok())
        .is_some_and(|c| c.plausible && c.passed.iter().all(|p| *p));
    println!(
        "{}",
        if all {
            "a plausible fin reproducing every claim with designed gains was found (first row)"
        } else {
            "no candidate is plausible and reproduces every claim with designed gains"
        }
    );
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::halton;

    #[test]
    fn halton_points_are_the_radical_inverse() {
        assert_eq!(halton(1, 2), 0.5);
        assert_eq!(halton(3, 2), 0.75);
        assert!((halton(5, 3) - 7.0 / 9.0).abs() < 1e-15);
    }
}

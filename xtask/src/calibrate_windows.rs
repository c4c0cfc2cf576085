//! `cargo xtask calibrate --claims N --space recalibrated`: the search for the paper's fin in
//! which every candidate is first recalibrated to Table 2, then flown over a range of speeds,
//! so that the speed windows where each claim holds (and their overlaps) can be read.
//!
//! For each of N candidates of a Halton sample (structure: shaft torsional stiffness, hinge
//! position, a point mass at the leading edge that moves the centre of gravity forward;
//! motor: winding resistance and inductance, torque and back-EMF constants together, rotor
//! inertia; gear ratio; the rigid-model PD's design damping and settling time; the PD is
//! always designed, whatever the base model's gains):
//!
//! 1. **Recalibration to Table 2** (`crate::recalibration`). The plate thickness and the span
//!    are solved (Newton on the logarithms, Broyden updates after a finite-difference
//!    Jacobian) so that elastic mode 2's root-locus flutter is at 253.11 m/s and 144.1 Hz; the
//!    residuals are reported.
//! 2. **Claims over speed.** At each fraction of [`SPEED_FRACTIONS`] of the candidate's own
//!    first flutter speed: the PD designed on the rigid model (the paper's procedure), every
//!    claim of `cargo xtask validate`, and the plausibility bounds ([`plausible`]): a speed where
//!    the fin is not plausible does not count for any claim.
//!
//! The GAF Mach number stays the base model's (0.75) unless `--matched` is given: then each
//! speed is flown matched, the GAF recomputed at M = U/a (the recalibration to Table 2 stays at
//! Mach 0.75, the paper's GAF). The supply's 10 A limit is asefin's current-limiting drive (by
//! default the current held at 10 A, an inner current loop of infinite bandwidth,
//! docs/theory.md §7.3.2).
//!
//! `--profile KIND` (double-wedge, hexagonal with a 40 % flat, naca4, naca65a) replaces the flat
//! plate by a section of one thickness ratio root to tip, which the recalibration solves
//! instead of the thickness (its root thickness τ c_r kept within the same 1–8 mm).
//!
//! `--current-loop` samples an eleventh dimension, the bandwidth of the drive's current loop
//! ([`CURRENT_LOOP`]; `actuator.current_loop_bandwidth_hz`), instead of the exact hold.
//!
//! Beside the paper's words the summary tests two readings that could make the claims
//! consistent ([`READINGS`]): claim 10's cycle "due to the voltage input limit" read as held by
//! either supply limit, and the small-deflection bound applied to the paper's unit (1°) step
//! rather than to the 15° step.

use crate::calibrate_claims::halton;
use crate::recalibration::{largest_thickness, recalibrate};
use crate::validate::{all_claims, plausibility};
use asefin::Pipeline;
use asefin::model::ModelFile;
use rayon::prelude::*;
use std::sync::Arc;

/// Fractions of the candidate's first flutter speed at which its claims are decided.
pub(crate) const SPEED_FRACTIONS: [f64; 8] = [0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.97];

/// The pseudo key of the forward point mass: a mass at the leading edge, at the middle
/// spanwise grid station (3/7 of the span on the 6 × 7 mesh) \[kg\].
const FORWARD_MASS: &str = "forward point mass";

/// One sampled dimension: model keys set to the same value, and its bounds (SI); `log` samples
/// the logarithm uniformly.
struct Dimension {
    keys: &'static [&'static str],
    lo: f64,
    hi: f64,
    log: bool,
}

const fn dim(keys: &'static [&'static str], lo: f64, hi: f64, log: bool) -> Dimension {
    Dimension { keys, lo, hi, log }
}

/// The sampled dimensions (the thickness and span are then solved for Table 2).
const SPACE: [Dimension; 10] = [
    dim(&["shaft.torsional_stiffness"], 150.0, 5000.0, true),
    dim(&["fin.hinge_x"], 0.06, 0.10, false),
    dim(&[FORWARD_MASS], 0.0, 0.03, false),
    dim(&["actuator.resistance"], 0.5, 3.0, true),
    dim(&["actuator.inductance"], 1.0e-4, 1.0e-3, true),
    dim(
        &["actuator.torque_constant", "actuator.back_emf_constant"],
        0.03,
        0.09,
        false,
    ),
    dim(&["actuator.rotor_inertia"], 0.5e-5, 3.0e-5, true),
    dim(&["actuator.gear_ratio"], 30.0, 120.0, true),
    dim(&["controller.design_damping_ratio"], 0.6, 0.9, false),
    dim(&["controller.design_settling_time"], 0.010, 0.045, false),
];

/// The pseudo key of the current loop's bandwidth as a multiple m of the winding's own
/// electrical pole R/L: ω_c = m R/L, the loop gain K = ω_c L = m R (m = 1: the loop pulls the
/// current toward the limit at the winding's own rate; the exact hold is m → ∞).
const CURRENT_LOOP_OVER_WINDING: &str = "current loop bandwidth / (R/L)";

/// `--current-loop`: the bandwidth of the drive's current loop, sampled as an eleventh
/// dimension, m = 1–30 times the winding's electrical pole (log-uniform; the first ten keep
/// their Halton bases, so each candidate is the one of the search without it, with a finite
/// current loop added).
const CURRENT_LOOP: Dimension = dim(&[CURRENT_LOOP_OVER_WINDING], 1.0, 30.0, true);

const PRIMES: [usize; 11] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31];

/// What the search varies and how it flies: `--matched`, `--current-loop`, `--profile KIND`.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SearchOptions {
    /// Fly each speed at M = U/a, the GAF recomputed there.
    pub(crate) matched: bool,
    /// Sample the current loop's bandwidth ([`CURRENT_LOOP`]).
    pub(crate) current_loop: bool,
    /// A section profile instead of the flat plate: one thickness ratio τ root to tip, the
    /// recalibration solving τ (with the span) instead of the plate thickness.
    pub(crate) profile: Option<asefin_modal::ProfileKind>,
}

/// The flat fraction of a `--profile hexagonal` section [-].
const HEXAGON_FLAT_FRACTION: f64 = 0.4;

/// The first guess of a profile's thickness ratio from the base plate's thickness `t` \[m\]:
/// a double wedge of root thickness 1.6 t has about the root bending stiffness of the plate
/// (⟨t³⟩ = t_max³/4 over the chord).
fn first_thickness_ratio(base: &ModelFile, t: f64) -> f64 {
    1.6 * t / base.fin.root_chord
}

impl SearchOptions {
    /// The sampled dimensions.
    fn space(self) -> Vec<&'static Dimension> {
        SPACE
            .iter()
            .chain(self.current_loop.then_some(&CURRENT_LOOP))
            .collect()
    }
}

/// Largest elastic corner deflection at the 15° step, in plate thicknesses.
const MAX_DEFLECTION_PER_THICKNESS: f64 = 0.5;
/// Largest wind-up at Table 1's 6 N·m \[deg\]: the 2 % steady-state budget of 15°.
const WIND_UP_BUDGET_DEG: f64 = 0.3;
/// Largest distance of the centre of gravity from the hinge axis, in mean aerodynamic chords.
const CG_OFFSET_BUDGET: f64 = 0.2;
/// Lowest first elastic mode \[Hz\]: below it the fin's first mode would sit inside the servo
/// loop's bandwidth, which the paper's rigid-fin design premise excludes.
const MIN_FIRST_MODE_HZ: f64 = 50.0;
/// Largest relative miss of Table 2's speed and frequency for a candidate to count as
/// recalibrated (a Table 2 fin).
const RECALIBRATED_WITHIN: f64 = 0.01;

/// A reading of the paper under which the claims and the plausibility are decided: the
/// paper's words, or one of the alternatives that could make the claims consistent.
#[derive(Debug, Clone, Copy)]
struct Reading {
    name: &'static str,
    /// Claim 10's cycle held by either supply limit (not only the voltage).
    either_limit_holds_the_cycle: bool,
    /// The small-deflection bound on the paper's unit (1°) step instead of the 15° step.
    deflection_at_unit_step: bool,
}

/// The paper's words first, then the alternative readings the summary tests.
const READINGS: [Reading; 4] = [
    Reading {
        name: "the paper's words",
        either_limit_holds_the_cycle: false,
        deflection_at_unit_step: false,
    },
    Reading {
        name: "claim 10 held by either limit",
        either_limit_holds_the_cycle: true,
        deflection_at_unit_step: false,
    },
    Reading {
        name: "deflection bound at the unit step",
        either_limit_holds_the_cycle: false,
        deflection_at_unit_step: true,
    },
    Reading {
        name: "both",
        either_limit_holds_the_cycle: true,
        deflection_at_unit_step: true,
    },
];

/// The outcome at one flight speed.
#[derive(Clone)]
struct AtSpeed {
    /// Whether each claim passed.
    passed: Vec<bool>,
    /// Claim 10's verdict when either supply limit may hold the cycle.
    claim_10_either_limit: bool,
    /// Whether the fin is plausible there (every bound of [`plausible`]).
    plausible: bool,
    /// Whether it is plausible with the deflection bound at the unit step.
    plausible_at_unit_step: bool,
    /// Whether the corner deflection at the 15° step is within its bound.
    deflection_ok: bool,
    /// Whether Table 1 holds (claim 3).
    table_1: bool,
    /// The error of the chain when the claims could not be decided at this speed.
    failed: Option<String>,
}

/// One evaluated candidate.
struct Candidate {
    values: Vec<f64>,
    /// Recalibrated (thickness \[m\], span \[m\]) and the residuals (ΔU/U, Δf/f).
    calibrated: (f64, f64, f64, f64),
    /// First flutter speed of any branch \[m/s\].
    flutter_speed: f64,
    /// Static plausibility numbers: CG offset over MAC, first mode \[Hz\], wind-up \[deg\].
    cg_offset: f64,
    first_mode_hz: f64,
    wind_up_deg: f64,
    speeds: Vec<AtSpeed>,
}

impl AtSpeed {
    /// Each claim's verdict under `reading`.
    fn passed_under(&self, reading: Reading) -> Vec<bool> {
        let mut passed = self.passed.clone();
        if reading.either_limit_holds_the_cycle
            && let Some(p) = passed.get_mut(9)
        {
            *p = self.claim_10_either_limit;
        }
        passed
    }

    /// Whether the fin is plausible here under `reading`.
    fn plausible_under(&self, reading: Reading) -> bool {
        if reading.deflection_at_unit_step {
            self.plausible_at_unit_step
        } else {
            self.plausible
        }
    }
}

impl Candidate {
    /// Whether the recalibration reached Table 2 within [`RECALIBRATED_WITHIN`].
    fn recalibrated(&self) -> bool {
        self.calibrated.2.abs() < RECALIBRATED_WITHIN
            && self.calibrated.3.abs() < RECALIBRATED_WITHIN
    }

    /// The most claims passed at one speed, plausible or not.
    fn best_anywhere(&self) -> usize {
        self.speeds
            .iter()
            .map(|s| s.passed.iter().filter(|p| **p).count())
            .max()
            .unwrap_or(0)
    }

    /// The most claims passed at one plausible speed.
    fn best(&self) -> usize {
        self.speeds
            .iter()
            .filter(|s| s.plausible)
            .map(|s| s.passed.iter().filter(|p| **p).count())
            .max()
            .unwrap_or(0)
    }
}

/// The base model with the sampled `values` set (keys edited by path, checked).
fn sampled_model(
    base: &ModelFile,
    space: &[&Dimension],
    values: &[f64],
    profile: Option<asefin_modal::ProfileKind>,
) -> Result<ModelFile, String> {
    let mut model = base.clone();
    // The paper's procedure: the PD designed on the rigid model, whatever the base's gains.
    crate::validate::design_gains(&mut model);
    if let Some(kind) = profile {
        let t = model
            .fin
            .thickness
            .take()
            .ok_or("--profile needs a base fin with fin.thickness")?;
        let ratio = first_thickness_ratio(base, t);
        model.fin.profile = Some(asefin_modal::SectionProfile {
            kind,
            thickness_ratio_root: Some(ratio),
            thickness_ratio_tip: Some(ratio),
            flat_fraction: (kind == asefin_modal::ProfileKind::Hexagonal)
                .then_some(HEXAGON_FLAT_FRACTION),
        });
    }
    for (d, v) in space.iter().zip(values) {
        for key in d.keys {
            if *key == FORWARD_MASS {
                // Below 0.1 g: no point mass (a zero mass is refused as doing nothing).
                if *v > 1e-4 {
                    let grid = 1 + (model.mesh.chordwise + 1) * (model.mesh.spanwise / 2);
                    model.point_masses = vec![asefin_modal::PointMass {
                        grid,
                        mass: *v,
                        ixx: 0.0,
                        iyy: 0.0,
                    }];
                    // Checked like the file's own: the same edit path with the same value.
                    model = model
                        .with_value("point_masses[0].mass", *v)
                        .map_err(|e| e.to_string())?;
                }
            } else if *key == CURRENT_LOOP_OVER_WINDING {
                // After the winding's R and L (earlier dimensions) are set.
                let a = model
                    .actuator
                    .as_ref()
                    .ok_or("--current-loop needs an [actuator]")?;
                let hz = v * a.resistance / a.inductance / (2.0 * std::f64::consts::PI);
                model = model
                    .with_value("actuator.current_loop_bandwidth_hz", hz)
                    .map_err(|e| e.to_string())?;
            } else {
                model = model.with_value(key, *v).map_err(|e| e.to_string())?;
            }
        }
    }
    Ok(model)
}

/// Whether a fin is plausible at one speed: its static bounds (`static_ok`: the CG offset from
/// the hinge, the first elastic mode, the wind-up at 6 N·m), Table 1 there (`table_1`, claim 3)
/// and the elastic corner deflection at the 15° step of `p`.
fn plausible(p: &plausibility::Plausibility, static_ok: bool, table_1: bool) -> bool {
    static_ok && table_1 && p.deflection_per_thickness <= MAX_DEFLECTION_PER_THICKNESS
}

/// Recalibrates the candidate `values` on `base` and decides its claims at every speed of
/// [`SPEED_FRACTIONS`] (`options.matched`: the GAF recomputed at M = U/a at each speed).
fn evaluate(base: &ModelFile, values: &[f64], options: SearchOptions) -> Result<Candidate, String> {
    let matched = options.matched;
    let sampled = sampled_model(base, &options.space(), values, options.profile)?;
    let (model, r, flutter_speed) = recalibrate(&sampled)?;
    let first = Pipeline::new(model.clone());
    // Shared by every speed at the base Mach number; matched flight needs its own at each.
    let factors = if matched {
        None
    } else {
        Some(Arc::new(first.dlm_factors().map_err(|e| e.to_string())?))
    };
    let summary = first
        .fin_summary()
        .map_err(|e| e.to_string())?
        .ok_or("the candidate has no finite-element fin")?
        .clone();
    let cg_offset =
        (summary.centre_of_gravity[0] - model.fin.hinge_x).abs() / model.mean_aerodynamic_chord();
    let first_mode_hz = first
        .modal()
        .map_err(|e| e.to_string())?
        .elastic_frequencies_hz()
        .first()
        .copied()
        .unwrap_or(f64::NAN);
    let wind_up_deg = model.shaft.as_ref().map_or(0.0, |s| {
        (asefin_actuator::requirements::TABLE_1_MAX_LOAD_TORQUE / s.torsional_stiffness)
            .to_degrees()
    });
    let static_ok = cg_offset <= CG_OFFSET_BUDGET
        && first_mode_hz >= MIN_FIRST_MODE_HZ
        && wind_up_deg <= WIND_UP_BUDGET_DEG;
    let speed_of_sound = first
        .flight_atmosphere()
        .map_err(|e| e.to_string())?
        .speed_of_sound;
    let mut speeds = Vec::new();
    for fraction in SPEED_FRACTIONS {
        let velocity = fraction * flutter_speed;
        let mut flown = model
            .with_value("flight.velocity", velocity)
            .map_err(|e| e.to_string())?;
        if matched {
            flown = flown
                .with_value("aero.mach", velocity / speed_of_sound)
                .map_err(|e| e.to_string())?;
        }
        let pipeline = match &factors {
            Some(f) => Pipeline::new(flown).with_dlm_factors(f.clone()),
            None => Pipeline::new(flown),
        };
        let at = all_claims(&pipeline).and_then(|(claims, steps, _)| {
            let p = plausibility::measure(&pipeline, &steps)?;
            let passed: Vec<bool> = claims.iter().map(|c| c.passed).collect();
            let table_1 = passed.get(2).copied().unwrap_or(false);
            let unit_step_ok = p.unit_step_deflection_per_thickness <= MAX_DEFLECTION_PER_THICKNESS;
            Ok(AtSpeed {
                claim_10_either_limit: crate::validate::claim_10_held_by_either_limit(&steps)?,
                plausible: plausible(&p, static_ok, table_1),
                plausible_at_unit_step: static_ok && table_1 && unit_step_ok,
                deflection_ok: p.deflection_per_thickness <= MAX_DEFLECTION_PER_THICKNESS,
                table_1,
                failed: None,
                passed,
            })
        });
        speeds.push(at.unwrap_or_else(|e| AtSpeed {
            passed: vec![false; 11],
            claim_10_either_limit: false,
            plausible: false,
            plausible_at_unit_step: false,
            deflection_ok: false,
            table_1: false,
            failed: Some(e),
        }));
    }
    Ok(Candidate {
        values: values.to_vec(),
        calibrated: (
            largest_thickness(&model),
            model.fin.span,
            r[0].exp() - 1.0,
            r[1].exp() - 1.0,
        ),
        flutter_speed,
        cg_offset,
        first_mode_hz,
        wind_up_deg,
        speeds,
    })
}

/// The claim windows of a candidate: for each claim, one character per speed of
/// [`SPEED_FRACTIONS`]: `p` passes at a plausible speed, `x` passes where the fin is not
/// plausible, `.` fails.
fn windows(c: &Candidate) -> Vec<String> {
    (0..11)
        .map(|k| {
            c.speeds
                .iter()
                .map(
                    |s| match (s.passed.get(k).copied().unwrap_or(false), s.plausible) {
                        (true, true) => 'p',
                        (true, false) => 'x',
                        (false, _) => '.',
                    },
                )
                .collect()
        })
        .collect()
}

/// What the claims of the Table 2 fins say together under `reading`, at plausible speeds only
/// (`only_plausible`) or at any speed: the most claims at one speed, the claims that never
/// pass, the pairs of the others that never pass together; and the best (candidate, speed
/// fraction, claims) when some speed passes any.
fn conflicts(
    recalibrated: &[(usize, &Candidate)],
    reading: Reading,
    only_plausible: bool,
) -> String {
    let mut together = [[false; 11]; 11];
    let mut best: Option<(usize, f64, usize)> = None;
    for (i, c) in recalibrated {
        for (s, fraction) in c.speeds.iter().zip(SPEED_FRACTIONS) {
            if only_plausible && !s.plausible_under(reading) {
                continue;
            }
            let passed = s.passed_under(reading);
            let count = passed.iter().filter(|p| **p).count();
            if best.is_none_or(|b| count > b.2) {
                best = Some((*i, fraction, count));
            }
            for a in 0..11 {
                for b in 0..11 {
                    together[a][b] |= passed[a] && passed[b];
                }
            }
        }
    }
    let exclusive: Vec<String> = (0..11)
        .flat_map(|a| (a + 1..11).map(move |b| (a, b)))
        .filter(|&(a, b)| together[a][a] && together[b][b] && !together[a][b])
        .map(|(a, b)| format!("{}&{}", a + 1, b + 1))
        .collect();
    let never: Vec<String> = (0..11)
        .filter(|&a| !together[a][a])
        .map(|a| (a + 1).to_string())
        .collect();
    let list = |v: Vec<String>| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.join(", ")
        }
    };
    format!(
        "at most {} of 11 claims together{}; claims never passing: {}; pairs of the others never passing together: {}",
        best.map_or(0, |b| b.2),
        best.filter(|b| b.2 > 0)
            .map_or(String::new(), |(i, f, _)| format!(
                " (first: candidate {i} at {f} U_F)"
            )),
        list(never),
        list(exclusive)
    )
}

/// Runs `count` candidates on `base` and prints the table of docs/validation/01-claims.md §1.2e;
/// `options` add the matched flight and the current loop's bandwidth.
pub(crate) fn run(count: usize, base: &ModelFile, options: SearchOptions) -> Result<(), String> {
    let matched = options.matched;
    let space = options.space();
    let start = std::time::Instant::now();
    let mut results: Vec<(usize, Result<Candidate, String>)> = (1..=count)
        .into_par_iter()
        .map(|i| {
            let values: Vec<f64> = space
                .iter()
                .zip(PRIMES)
                .map(|(d, p)| {
                    let u = halton(i, p);
                    if d.log {
                        (d.lo.ln() + (d.hi.ln() - d.lo.ln()) * u).exp()
                    } else {
                        d.lo + (d.hi - d.lo) * u
                    }
                })
                .collect();
            (i, evaluate(base, &values, options))
        })
        .collect();
    let score = |c: &Candidate| {
        (
            c.recalibrated(),
            c.best(),
            c.best_anywhere(),
            c.speeds.iter().filter(|s| s.plausible).count(),
        )
    };
    results.sort_by(|a, b| match (&a.1, &b.1) {
        (Ok(x), Ok(y)) => score(y).cmp(&score(x)).then(a.0.cmp(&b.0)),
        (Ok(_), Err(_)) => std::cmp::Ordering::Less,
        (Err(_), Ok(_)) => std::cmp::Ordering::Greater,
        (Err(_), Err(_)) => a.0.cmp(&b.0),
    });
    let ok: Vec<&Candidate> = results.iter().filter_map(|r| r.1.as_ref().ok()).collect();
    let recalibrated: Vec<&Candidate> = ok.iter().copied().filter(|c| c.recalibrated()).collect();
    let converged = recalibrated.len();
    println!(
        "{count} candidates, recalibrated to Table 2 ({} and span), flown at {:?} of their own flutter speed ({}; {}), in {:.0} s: {} evaluated, {converged} within 1 % of Table 2, {} plausible at some speed",
        options
            .profile
            .map_or("plate thickness".to_string(), |k| format!(
                "the thickness ratio of a {} section, root to tip",
                k.name()
            )),
        SPEED_FRACTIONS,
        if matched {
            "matched: the GAF at M = U/a at each speed"
        } else {
            "the GAF at the base Mach number"
        },
        if options.current_loop {
            "a current loop of 1-30 times the winding's R/L sampled"
        } else {
            "the current held at 10 A exactly"
        },
        start.elapsed().as_secs_f64(),
        ok.len(),
        ok.iter()
            .filter(|c| c.speeds.iter().any(|s| s.plausible))
            .count()
    );
    println!(
        "plausible = CG within {CG_OFFSET_BUDGET} MAC of the hinge, first elastic mode >= {MIN_FIRST_MODE_HZ} Hz, wind-up <= {WIND_UP_BUDGET_DEG} deg at 6 N.m, corner deflection <= {MAX_DEFLECTION_PER_THICKNESS} t at the 15 deg step, Table 1 (claim 3)"
    );
    // Which bound rejects the Table 2 fins (each counted where it fails, at the speeds where the
    // claims could be decided).
    let at_speeds = |f: &dyn Fn(&AtSpeed) -> bool| {
        recalibrated
            .iter()
            .filter(|c| {
                c.speeds.iter().any(|s| s.failed.is_none())
                    && c.speeds
                        .iter()
                        .filter(|s| s.failed.is_none())
                        .all(|s| !f(s))
            })
            .count()
    };
    let failed_speeds: usize = recalibrated
        .iter()
        .map(|c| c.speeds.iter().filter(|s| s.failed.is_some()).count())
        .sum();
    println!(
        "of the {converged} Table 2 fins: CG beyond {CG_OFFSET_BUDGET} MAC {}, first mode below {MIN_FIRST_MODE_HZ} Hz {}, wind-up above {WIND_UP_BUDGET_DEG} deg {}, corner deflection above {MAX_DEFLECTION_PER_THICKNESS} t at every decided speed {}, Table 1 missed at every decided speed {}; claims not decided (an error of the chain) at {failed_speeds} of {} speeds",
        recalibrated
            .iter()
            .filter(|c| c.cg_offset > CG_OFFSET_BUDGET)
            .count(),
        recalibrated
            .iter()
            .filter(|c| c.first_mode_hz < MIN_FIRST_MODE_HZ)
            .count(),
        recalibrated
            .iter()
            .filter(|c| c.wind_up_deg > WIND_UP_BUDGET_DEG)
            .count(),
        at_speeds(&|s| s.deflection_ok),
        at_speeds(&|s| s.table_1),
        converged * SPEED_FRACTIONS.len(),
    );
    println!(
        "windows: one character per speed fraction, p = passes where plausible, x = passes where not plausible, . = fails"
    );
    println!(
        "| # | {} | t [mm], span [mm] (ΔU, Δf) | U_F [m/s] | CG/MAC, mode 1, wind-up | most at one plausible speed (at any) | {} |",
        space
            .iter()
            .map(|d| d.keys[0])
            .collect::<Vec<_>>()
            .join(" | "),
        (1..=11)
            .map(|k| k.to_string())
            .collect::<Vec<_>>()
            .join(" | ")
    );
    println!("|---|{}", "---|".repeat(space.len() + 4 + 11));
    for (i, r) in results.iter().take(20) {
        match r {
            Ok(c) => println!(
                "| {i} | {} | {:.2}, {:.1} ({:+.1e}, {:+.1e}) | {:.1} | {:.2}, {:.0} Hz, {:.2} deg | {} ({}) of 11 | {} |",
                c.values
                    .iter()
                    .map(|v| format!("{v:.3e}"))
                    .collect::<Vec<_>>()
                    .join(" | "),
                1e3 * c.calibrated.0,
                1e3 * c.calibrated.1,
                c.calibrated.2,
                c.calibrated.3,
                c.flutter_speed,
                c.cg_offset,
                c.first_mode_hz,
                c.wind_up_deg,
                c.best(),
                c.best_anywhere(),
                windows(c).join(" | ")
            ),
            Err(e) => println!("| {i} | not evaluated: {e} |"),
        }
    }
    let failed: Vec<String> = results
        .iter()
        .filter_map(|(i, r)| r.as_ref().err().map(|e| format!("  candidate {i}: {e}")))
        .collect();
    if !failed.is_empty() {
        println!("{} candidates could not be evaluated:", failed.len());
        for f in failed {
            println!("{f}");
        }
    }
    // Why the chain could not decide the claims of a Table 2 fin (its first error).
    for (i, r) in &results {
        if let Ok(c) = r
            && c.recalibrated()
        {
            let undecided: Vec<&String> =
                c.speeds.iter().filter_map(|s| s.failed.as_ref()).collect();
            if let Some(first) = undecided.first() {
                println!(
                    "candidate {i}: claims not decided at {} of {} speeds: {first}",
                    undecided.len(),
                    SPEED_FRACTIONS.len()
                );
            }
        }
    }
    // Claims that never hold together at one speed of a Table 2 fin: among plausible speeds,
    // and among all speeds (the claims' own conflict, whatever the fin's plausibility); under
    // the paper's words, then under each alternative reading.
    let numbered: Vec<(usize, &Candidate)> = results
        .iter()
        .filter_map(|(i, r)| r.as_ref().ok().map(|c| (*i, c)))
        .filter(|(_, c)| c.recalibrated())
        .collect();
    for reading in READINGS {
        for (which, only_plausible) in [("a plausible speed", true), ("any speed", false)] {
            if reading.deflection_at_unit_step && !only_plausible {
                // The deflection bound is part of plausibility only.
                continue;
            }
            println!(
                "{}: Table 2 fins at {which}: {}",
                reading.name,
                conflicts(&numbered, reading, only_plausible)
            );
        }
    }
    let all = recalibrated.iter().any(|c| c.best() == 11);
    println!(
        "{}",
        if all {
            "a plausible Table 2 fin passes all eleven claims at one speed (first row)"
        } else {
            "no Table 2 fin passes all eleven claims at one plausible speed"
        }
    );
    Ok(())
}

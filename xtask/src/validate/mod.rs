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
//!
//! `--designed-gains` replaces the file's PD gains by those `asefin actuator --design` finds on
//! the rigid model against Table 1 (the paper's procedure). `--robustness` also prints each claim's verdict with the main parameters perturbed by ±10 %,
//! one at a time (`robustness`).
//!
//! After the table, `plausibility` prints whether the fin is one a designer would accept (elastic
//! deflection against thickness, transmission wind-up, mass, first mode, crossover).
//!
//! Modules: `claims` (one function per claim), `verdicts` (each qualitative claim's decision as
//! a pure function, with tests that feed it responses that must fail), `signals` (the measures
//! on the histories),
//! `table` (the row type, the printed table, `claims.json`), `figures` (`--out`), `readings`
//! (how each claim reads the paper, from the code's thresholds: `--readings`).

mod claims;
mod figures;
pub(crate) mod plausibility;
mod readings;
mod robustness;
mod signals;
pub(crate) mod table;
mod verdicts;

use asefin::Pipeline;
use asefin::analyses::{self, StepResponse, VelocityGrid};
use asefin_actuator::topology::Topology;
use asefin_analysis::FlutterMethod;
use std::path::PathBuf;
use std::process::ExitCode;
use verdicts::UNIT_STEP_DEG;

/// Duration of the step simulations \[s\] and their sample interval \[s\]. The paper's figures
/// span 0.3 s; the power-limited AEM2 run is longer (`AEM2_DURATION`) so that the oscillation
/// has reached its limit cycle before the tail is analysed.
const DURATION: f64 = 0.3;
const AEM2_DURATION: f64 = 0.6;
const SAMPLE: f64 = 5.0e-5;
/// Table 1 of the paper (asefin-actuator's, the one definition): the settling time \[s\].
const SETTLING_REQUIREMENT: f64 = asefin_actuator::requirements::TABLE_1_SETTLING_TIME;
/// Table 1's steady-state error \[%\].
const STEADY_STATE_ERROR_REQUIREMENT: f64 =
    100.0 * asefin_actuator::requirements::TABLE_1_STEADY_STATE_ERROR;
/// Table 1's settling band \[%\]: smaller excursions past the final value are not overshoot.
const SETTLING_BAND_PERCENT: f64 = 100.0 * asefin_actuator::requirements::TABLE_1_SETTLING_BAND;

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The step responses the claims 4–10 and the figures share, each simulated once.
pub(crate) struct Steps {
    aem1_lin: StepResponse,
    aem1_lim: StepResponse,
    aem1_15: StepResponse,
    aem2_lin: StepResponse,
    aem2_lim: StepResponse,
    rigid_lim: StepResponse,
}

impl Steps {
    /// AEM1 1° (the paper's "unit step", [`UNIT_STEP_DEG`]) linear and limited, AEM1 15°
    /// limited, AEM2 1° linear and limited (longer), rigid 1° limited, sampled every [`SAMPLE`].
    fn simulate(pipeline: &Pipeline) -> Result<Self, String> {
        let sim_for = |t: Topology,
                       amp_deg: f64,
                       limited: bool,
                       duration: f64|
         -> Result<StepResponse, String> {
            analyses::step_response(
                pipeline,
                &analyses::StepRequest {
                    limited,
                    duration,
                    sample: SAMPLE,
                    ..analyses::StepRequest::new(t, amp_deg.to_radians())
                },
            )
            .map_err(err)
        };
        let sim = |t: Topology, amp_deg: f64, limited: bool| sim_for(t, amp_deg, limited, DURATION);
        Ok(Self {
            aem1_lin: sim(Topology::Aem1, UNIT_STEP_DEG, false)?,
            aem1_lim: sim(Topology::Aem1, UNIT_STEP_DEG, true)?,
            aem1_15: sim(Topology::Aem1, 15.0, true)?,
            aem2_lin: sim(Topology::Aem2, UNIT_STEP_DEG, false)?,
            aem2_lim: sim_for(Topology::Aem2, UNIT_STEP_DEG, true, AEM2_DURATION)?,
            rigid_lim: sim(Topology::Rigid, UNIT_STEP_DEG, true)?,
        })
    }
}

/// The command line: `--out DIR`, `--model FILE`, `--robustness`, `--designed-gains`,
/// `--readings` (print how each claim reads the paper, as docs/validation.md quotes it, and
/// stop).
struct Args {
    out: Option<PathBuf>,
    model: PathBuf,
    robustness: bool,
    designed_gains: bool,
    readings: bool,
}

fn parse_args(args: &[String]) -> Result<Args, String> {
    const USAGE: &str = "usage: cargo xtask validate [--out DIR] [--model FILE] [--robustness] [--designed-gains] [--readings]";
    let mut parsed = Args {
        out: None,
        model: crate::reference_fin_path(),
        robustness: false,
        designed_gains: false,
        readings: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => parsed.out = Some(PathBuf::from(it.next().ok_or(USAGE)?)),
            "--model" => parsed.model = PathBuf::from(it.next().ok_or(USAGE)?),
            "--robustness" => parsed.robustness = true,
            "--designed-gains" => parsed.designed_gains = true,
            "--readings" => parsed.readings = true,
            _ => return Err(USAGE.into()),
        }
    }
    Ok(parsed)
}

/// Velocity grid of the flutter claims \[m/s\].
const FLUTTER_GRID: VelocityGrid = VelocityGrid {
    start: 20.0,
    stop: 450.0,
    count: 87,
};

/// Every claim of `pipeline`, with the step responses and the state-space flutter analysis
/// they were decided on (for the figures).
pub(crate) fn all_claims(
    pipeline: &Pipeline,
) -> Result<(Vec<table::Claim>, Steps, asefin_analysis::FlutterAnalysis), String> {
    pipeline.modal().map_err(err)?;
    let mut claims = vec![claims::claim_01(pipeline)?];
    let ss = analyses::flutter(pipeline, FlutterMethod::StateSpace, &FLUTTER_GRID).map_err(err)?;
    claims.push(claims::claim_02(pipeline, &FLUTTER_GRID, &ss)?);
    claims.push(claims::claim_03(pipeline)?);
    let steps = Steps::simulate(pipeline)?;
    claims.push(claims::claim_04(&steps)?);
    claims.push(claims::claim_05(pipeline, &steps)?);
    claims.push(claims::claim_06(&steps)?);
    claims.push(claims::claim_07(&steps)?);
    claims.push(claims::claim_08(&steps)?);
    claims.push(claims::claim_09(&steps)?);
    claims.push(claims::claim_10(&steps, verdicts::HoldingLimit::Voltage)?);
    claims.push(claims::claim_11(pipeline, &steps)?);
    Ok((claims, steps, ss))
}

/// Claim 10's verdict on `steps` under the reading "held by the power limit" (either limit),
/// which the recalibrated search tests beside the paper's "due to the voltage input limit".
pub(crate) fn claim_10_held_by_either_limit(steps: &Steps) -> Result<bool, String> {
    Ok(claims::claim_10(steps, verdicts::HoldingLimit::Either)?.passed)
}

/// Sets `model`'s `[controller]` to designed gains (the paper's procedure), keeping its
/// derivative filter and design targets; a model without one gets the default targets.
pub(crate) fn design_gains(model: &mut asefin::model::ModelFile) {
    let section = model
        .controller
        .get_or_insert_with(|| asefin::model::ControllerSection::given(0.0, 0.0, None));
    section.gains = asefin::model::GainSource::Designed;
    section.kp = None;
    section.kd = None;
}

/// The model with the PD gains `asefin actuator --design` finds on the rigid model against
/// Table 1 (the paper's own procedure), instead of the gains typed into the file: the file's
/// derivative filter (if any) and design targets are kept, the filter inside the designed loop.
pub(crate) fn with_designed_gains(
    pipeline: &Pipeline,
) -> Result<(Pipeline, asefin_actuator::components::PdController), String> {
    let mut model = pipeline.model().clone();
    design_gains(&mut model);
    let designed = Pipeline::new(model);
    let gains = designed.actuator_parameters().map_err(err)?.controller;
    Ok((designed, gains))
}

/// Runs the suite.
pub fn run(args: &[String]) -> Result<ExitCode, String> {
    let Args {
        out,
        model: path,
        robustness: robustness_table,
        designed_gains,
        readings: print_readings,
    } = parse_args(args)?;
    if print_readings {
        print!("{}", readings::markdown());
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(dir) = &out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let start = std::time::Instant::now();
    let mut pipeline = Pipeline::from_path(&path).map_err(err)?;
    if designed_gains {
        let (designed, gains) = with_designed_gains(&pipeline)?;
        eprintln!(
            "designed gains (rigid model, Table 1): K_P = {:.4} V/rad, K_D = {:.5} V.s/rad, tau = {}",
            gains.kp(),
            gains.kd(),
            gains
                .derivative_time_constant()
                .map_or("none".into(), |t| format!("{t:.3e} s"))
        );
        pipeline = designed;
    }
    let flight = pipeline.flight().map_err(err)?;
    let (mut claims, steps, ss) = all_claims(&pipeline)?;
    // The reference fin was calibrated to Table 2's flutter point (`cargo xtask calibrate`):
    // on it, claim 2 is a lock, not agreement with the paper.
    let same = |a: &std::path::Path, b: &std::path::Path| {
        std::fs::canonicalize(a)
            .ok()
            .is_some_and(|a| std::fs::canonicalize(b).ok() == Some(a))
    };
    let reference = ["reference-fin.toml", "reference-fin-hand-gains.toml"]
        .iter()
        .any(|name| same(&path, &crate::project_root().join("fixtures").join(name)));
    if reference {
        for c in claims.iter_mut().filter(|c| c.id == 2) {
            c.kind = table::Kind::Calibration;
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    table::print_table(&claims, &pipeline, &path, flight.velocity, elapsed);
    if let Some(dir) = &out {
        let s = &steps;
        figures::write_figures(
            dir,
            &pipeline,
            &[
                &s.aem1_lin,
                &s.aem1_lim,
                &s.aem1_15,
                &s.aem2_lin,
                &s.aem2_lim,
                &s.rigid_lim,
            ],
            &ss,
        )?;
        asefin_core::io::write_atomic(
            &dir.join("claims.json"),
            table::claims_json(&claims)?.as_bytes(),
        )
        .map_err(err)?;
    }
    plausibility::print(&pipeline, &steps)?;
    if robustness_table {
        robustness::print(&pipeline, &claims)?;
    }
    Ok(if claims.iter().all(|c| c.passed) {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

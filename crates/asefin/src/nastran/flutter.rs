//! Flutter results as Nastran's FLUTTER SUMMARY rows, and FLFACT schedules.
//!
//! A V-g-f branch of asefin (one in-vacuo mode) becomes one POINT of the summary; each of its
//! points one row: KFREQ = b Im λ / U (the p-k reduced frequency itself when the analysis
//! gives it), 1./KFREQ (Nastran's 9.9999996E+24 for a real root), DENSITY ρ = 2q/U², MACH,
//! VELOCITY U, DAMPING g = 2 Re λ / Im λ (2bσ/(U ln 2) for a real root, Nastran's values:
//! [`asefin_analysis::DampingConvention::Nastran`]), FREQUENCY Im λ/2π, and λ. The point
//! header's DENSITY RATIO is ρ/ρ_ref.

use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_analysis::{
    DampingConvention, FlutterAnalysis, PkOptions, PkProblem, ScheduleMethod, ScheduledFlutter,
    pk_schedule,
};
use asefin_core::c64;
use asefin_nastran::{FlutterRow, FlutterSummary, INVERSE_KFREQ_OF_REAL_ROOT};

/// How asefin's results are labelled in a summary.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryOptions {
    /// Reference semichord b \[m\] (KFREQ = ωb/U, the real-root damping).
    pub semichord: f64,
    /// Reference density ρ_ref [kg/m³] of the DENSITY RATIO (Nastran's AERO RHOREF).
    pub reference_density: f64,
    /// Subcase number printed on the page line.
    pub subcase: u32,
    /// METHOD of the point header (`PK`, `PKNL`).
    pub method: String,
    /// Print the DENSITY and MACH NO. columns (current MSC Nastran) or not (older releases).
    pub density_and_mach_columns: bool,
    /// `XZ-SYMMETRY = SYMMETRIC`: the aerodynamics mirror the fin in its root plane
    /// (`[aero] root_reflection`).
    pub xz_symmetric: bool,
}

/// One summary per branch of `analysis` (POINT = `first_point`, `first_point + 1`, …).
pub fn flutter_summaries(
    analysis: &FlutterAnalysis,
    options: &SummaryOptions,
    first_point: usize,
) -> Vec<FlutterSummary> {
    let b = options.semichord;
    analysis
        .branches
        .iter()
        .enumerate()
        .map(|(i, branch)| {
            let rows: Vec<FlutterRow> = branch
                .points
                .iter()
                .map(|p| {
                    let lambda = c64::new(p.eigenvalue_real, p.eigenvalue_imag.abs());
                    let u = p.velocity;
                    let kfreq = if lambda.im == 0.0 {
                        0.0
                    } else {
                        p.reduced_frequency.unwrap_or(b * lambda.im / u)
                    };
                    let density = 2.0 * p.dynamic_pressure / (u * u);
                    FlutterRow {
                        kfreq,
                        inverse_kfreq: if kfreq == 0.0 {
                            INVERSE_KFREQ_OF_REAL_ROOT
                        } else {
                            1.0 / kfreq
                        },
                        density: options.density_and_mach_columns.then_some(density),
                        mach: options.density_and_mach_columns.then_some(p.mach),
                        velocity: u,
                        damping: DampingConvention::Nastran.damping_at(lambda, u, Some(b)),
                        frequency: lambda.im / std::f64::consts::TAU,
                        eigenvalue: lambda,
                    }
                })
                .collect();
            let first = branch.points.first();
            let density = first.map_or(f64::NAN, |p| 2.0 * p.dynamic_pressure / p.velocity.powi(2));
            FlutterSummary {
                subcase: Some(options.subcase),
                point: first_point + i,
                mach: first.map_or(f64::NAN, |p| p.mach),
                density_ratio: density / options.reference_density,
                method: options.method.clone(),
                xz_symmetric: options.xz_symmetric,
                line: 0,
                rows,
            }
        })
        .collect()
}

/// The summaries of a scheduled analysis, POINT numbered on through the groups. For PKNL the
/// groups of one branch are joined into one summary per mode (Nastran's PKNL table, density
/// and Mach changing from row to row; the header names the first triple).
pub fn scheduled_summaries(
    results: &[ScheduledFlutter],
    method: ScheduleMethod,
    options: &SummaryOptions,
) -> Vec<FlutterSummary> {
    let mut out: Vec<FlutterSummary> = Vec::new();
    for r in results {
        let s = flutter_summaries(&r.analysis, options, out.len() + 1);
        match method {
            ScheduleMethod::Pknl if !out.is_empty() => {
                for (joined, more) in out.iter_mut().zip(s) {
                    joined.rows.extend(more.rows);
                }
            }
            _ => out.extend(s),
        }
    }
    out
}

/// p-k over the model's `[flutter]` schedule: the hinge-held fin (ζ_c = 0) of
/// [`crate::analyses::flutter`], the GAF table computed at each Mach of the schedule (the modes
/// once).
///
/// # Errors
/// [`PipelineError`]: a model without `[flutter]`, and the pipeline's and the analysis' errors.
pub fn scheduled_flutter(pipeline: &Pipeline) -> Result<Vec<ScheduledFlutter>> {
    let schedule = pipeline.model().flutter_schedule().ok_or_else(|| {
        pipeline
            .model()
            .missing("flutter", "for a scheduled flutter analysis")
    })?;
    let structure = pipeline.structural_partition()?;
    pipeline.modal()?;
    let at_mach = |mach: f64| -> Result<PkProblem> {
        let p = pipeline.at_mach(mach);
        Ok(PkProblem::hinge_held(&structure, p.gaf()?)?)
    };
    pk_schedule::<_, PipelineError>(at_mach, &schedule, &PkOptions::default())
}

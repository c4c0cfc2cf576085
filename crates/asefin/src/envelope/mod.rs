//! The flight envelope (`asefin envelope`): flutter over a Mach–altitude grid, the matched
//! flutter boundary, and the clearance margins of the `[envelope]` section.
//!
//! Per grid Mach M_i one pipeline ([`Pipeline::at_mach_with_method`], modes shared) computes the
//! GAF table and the RFA with the method of M_i's range, all Machs in parallel; every altitude
//! reuses them. At each grid point (M_i, h_j), ISA density ρ(h_j) and speed of sound a(h_j):
//!
//! - the flutter speed U_f at fixed aerodynamic Mach M_i (state-space root locus or p-k, the
//!   analyses of asefin-analysis on a velocity sweep up to `speed_factor`·M_i·a(h_j)), its
//!   dynamic pressure q_f = ½ρU_f² and equivalent airspeed;
//! - the least damping −g (g = 2 Re λ/|λ|) of the elastic modes at every velocity up to the
//!   flight speed U = M_i·a(h_j);
//! - inside the flight envelope, the AEM1/AEM2 gain and phase margins at U (asefin-analysis'
//!   loop margins on the forward paths of asefin-actuator's loops).
//!
//! From the grid ([`margins`]): the matched boundary (U_f = M·a(h)), the margins on equivalent
//! airspeed at constant Mach and at constant altitude, and along the trajectory.
//!
//! ```
//! // The reference fin on coarse boxes, two Machs (one per method) at two altitudes.
//! let text = std::fs::read_to_string("../../fixtures/reference-fin.toml")
//!     .unwrap()
//!     .replace("chordwise_panels = 12", "chordwise_panels = 6")
//!     .replace("spanwise_panels = 18", "spanwise_panels = 9");
//! let text = format!(
//!     "{text}\n[envelope]\nmach = [0.7, 2.0]\naltitude = [0.0, 10000.0]\n\
//!      points = [[0.3, 0.0], [2.0, 0.0], [2.0, 12000.0]]\nloop_margins = false\n\
//!      [[envelope.methods]]\nmach_min = 0.3\nmach_max = 0.95\nmethod = \"doublet-lattice\"\n\
//!      [[envelope.methods]]\nmach_min = 1.2\nmach_max = 3.0\nmethod = \"piston-theory\"\n"
//! );
//! let model = asefin::model::ModelFile::from_toml_str(&text, "fin.toml").unwrap();
//! let run = asefin::envelope::run_envelope(&asefin::Pipeline::new(model), 0).unwrap();
//! let r = &run.result;
//! assert_eq!(r.points.len(), 4);
//! assert_eq!(r.methods[1].method, "piston-theory");
//! // Mach 2 at sea level flies at 681 m/s, far beyond its flutter speed.
//! assert!(r.points[2].speed_ratio < 1.0);
//! ```

pub mod output;
mod points;

use crate::model::{MachAerodynamics, ModelFile};
use crate::pipeline::{Pipeline, PipelineError};
use asefin_aero::AeroMethod;
use asefin_analysis::envelope::{ClearanceSetup, clear_envelope};
pub use asefin_analysis::envelope::{
    EnvelopePoint, EnvelopeResult, FlightEnvelope, Governing, IMPORTED_TABLE, LoopMargin,
    MachMethod, NOT_ANALYSED, PointCheck, Requirement, StageTimes, TrajectoryPoint, checks,
    geometry, margins,
};
use std::time::Instant;

/// Errors of an envelope run.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EnvelopeError {
    /// The model, or a stage shared by all points.
    #[error(transparent)]
    Pipeline(#[from] PipelineError),
    /// The stages of one Mach number (GAF, RFA) failed.
    #[error("envelope Mach {mach} ({method}): {source}")]
    Mach {
        /// The grid Mach [-].
        mach: f64,
        /// The method's name.
        method: &'static str,
        /// What failed.
        source: Box<PipelineError>,
    },
    /// The analyses of one grid point failed.
    #[error("envelope point Mach {mach}, altitude {altitude} m: {source}")]
    Point {
        /// The grid Mach [-].
        mach: f64,
        /// The grid altitude \[m\].
        altitude: f64,
        /// What failed.
        source: Box<PipelineError>,
    },
}

impl EnvelopeError {
    /// Whether the error is the user's input (exit code 2 of the command line).
    pub fn is_input(&self) -> bool {
        match self {
            Self::Pipeline(e) => e.is_input(),
            Self::Mach { source, .. } | Self::Point { source, .. } => source.is_input(),
        }
    }
}

/// An envelope run: the result and the per-Mach pipelines (for the V-g of any point).
#[derive(Debug)]
pub struct EnvelopeRun {
    /// The result.
    pub result: EnvelopeResult,
    /// One pipeline per grid Mach (GAF, RFA and aeroelastic model computed); `None` for a
    /// Mach not analysed.
    pub pipelines: Vec<Option<Pipeline>>,
}

impl EnvelopeRun {
    /// The flutter analysis (branches for V-g/V-f) at grid point `index` of
    /// [`EnvelopeResult::points`].
    ///
    /// # Errors
    /// An index outside the grid, or the analysis' errors.
    pub fn flutter_at(
        &self,
        index: usize,
    ) -> Result<asefin_analysis::FlutterAnalysis, EnvelopeError> {
        let p = self.result.points.get(index).ok_or_else(|| {
            PipelineError::Inconsistent(format!("envelope point {index} does not exist"))
        })?;
        let i = index / self.result.altitudes.len().max(1);
        let pipeline = self.pipelines[i].as_ref().ok_or_else(|| {
            PipelineError::Inconsistent(format!(
                "envelope point {index} (Mach {}) was not analysed: transonic",
                p.mach
            ))
        })?;
        let section = pipeline
            .model()
            .envelope_section()
            .map_err(PipelineError::from)?;
        let velocities = section.sweep_velocities(p.velocity);
        crate::analyses::flutter_at_altitude(
            pipeline,
            self.result.flutter_method,
            p.altitude,
            &velocities,
        )
        .map_err(|e| point_error(p.mach, p.altitude, e))
    }
}

fn point_error(mach: f64, altitude: f64, e: PipelineError) -> EnvelopeError {
    EnvelopeError::Point {
        mach,
        altitude,
        source: Box::new(e),
    }
}

/// The aerodynamics of every grid Mach (checked by the model file already); `None` for a Mach
/// of the transonic band left not analysed.
fn grid_methods(
    model: &ModelFile,
    machs: &[f64],
) -> Result<Vec<Option<MachAerodynamics>>, PipelineError> {
    machs
        .iter()
        .map(|&m| {
            if model.envelope_methods().mach_not_analysed(m) {
                return Ok(None);
            }
            model
                .envelope_methods()
                .aerodynamics(m)
                .map(Some)
                .ok_or_else(|| {
                    PipelineError::from(model.invalid(
                        "envelope",
                        "mach",
                        m,
                        "no [[envelope.methods]] range holds this Mach number",
                    ))
                })
        })
        .collect()
}

/// Runs the envelope of `pipeline`'s `[envelope]` on `threads` rayon threads (0 = rayon's
/// default): modes once, GAF and RFA per Mach in parallel, then every grid point in parallel
/// (faer sequential inside the tasks); results in grid order, identical for any thread count.
///
/// # Errors
/// A missing `[envelope]` or `[aero]`, an imported GAF table (it has one Mach number), the
/// errors of a Mach's stages or of a point.
pub fn run_envelope(pipeline: &Pipeline, threads: usize) -> Result<EnvelopeRun, EnvelopeError> {
    let model = pipeline.model();
    let section = model.envelope_section().map_err(PipelineError::from)?;
    if let Some(crate::model::Aerodynamics::Imported(source)) =
        model.aero.as_ref().map(|a| a.aerodynamics())
    {
        return Err(PipelineError::from(model.invalid(
            "aero",
            "source",
            source.name(),
            "expected source = \"compute\" (the envelope computes a GAF table per Mach number)",
        ))
        .into());
    }
    let machs = section.machs();
    let altitudes = section.altitudes();
    let methods = grid_methods(model, &machs)?;
    let mut times = StageTimes::default();
    let start = Instant::now();
    pipeline.modal()?;
    times.modes_wall_seconds = start.elapsed().as_secs_f64();
    let loops = section
        .loop_margins
        .unwrap_or(model.actuator.is_some() && model.controller.is_some());
    let topologies = section.topologies_checked(loops);
    if loops && section.gain_schedule == asefin_analysis::envelope::GainSchedule::Fixed {
        // One controller for the whole envelope: designed gains are designed here, once, at
        // `[flight]` (on the `[aero]` Mach's aerodynamics), and every Mach's pipeline flies
        // them (`Pipeline::at_mach_with_method` carries them over).
        pipeline.actuator_parameters()?;
    }

    // Stage 1: GAF, RFA and the aeroelastic model per Mach, in parallel.
    let start = Instant::now();
    let indices: Vec<usize> = (0..machs.len()).filter(|&i| methods[i].is_some()).collect();
    let per_mach = asefin_analysis::run_sweep_with_threads(
        threads,
        &indices,
        |&i| {
            let (p, name) = match &methods[i] {
                Some(MachAerodynamics::Table(path)) => {
                    (pipeline.at_mach_with_table(machs[i], path), IMPORTED_TABLE)
                }
                Some(MachAerodynamics::Method(m)) => {
                    (pipeline.at_mach_with_method(machs[i], *m), m.name())
                }
                None => (pipeline.at_mach(machs[i]), NOT_ANALYSED),
            };
            let wrap = |e: PipelineError| EnvelopeError::Mach {
                mach: machs[i],
                method: name,
                source: Box::new(e),
            };
            let t0 = Instant::now();
            p.gaf().map_err(wrap)?;
            let t1 = Instant::now();
            p.aeroelastic_model().map_err(wrap)?;
            let t2 = Instant::now();
            Ok::<_, EnvelopeError>((p, (t1 - t0).as_secs_f64(), (t2 - t1).as_secs_f64()))
        },
        None,
    )
    .map_err(PipelineError::from)?;
    let mut pipelines: Vec<Option<Pipeline>> = (0..machs.len()).map(|_| None).collect();
    for (r, &i) in per_mach.into_iter().zip(&indices) {
        let (p, gaf, rfa) = r?;
        times.gaf_seconds += gaf;
        times.rfa_seconds += rfa;
        pipelines[i] = Some(p);
    }
    times.mach_stage_wall_seconds = start.elapsed().as_secs_f64();

    // Stage 2: every grid point, in parallel.
    let envelope = section.flight_envelope();
    let start = Instant::now();
    let nh = altitudes.len();
    let indices: Vec<usize> = (0..machs.len() * nh).collect();
    let flutter_method = section.flutter_method.flutter_method();
    let results = asefin_analysis::run_sweep_with_threads(
        threads,
        &indices,
        |&k| {
            let (i, j) = (k / nh, k % nh);
            let request = points::PointRequest {
                section,
                method: flutter_method,
                mach: machs[i],
                altitude: altitudes[j],
                inside: envelope.contains(machs[i], altitudes[j]),
                loops,
                topologies: &topologies,
            };
            match &pipelines[i] {
                Some(p) => points::analyse_point(p, &request)
                    .map_err(|e| point_error(machs[i], altitudes[j], e)),
                None => Ok((
                    EnvelopePoint::not_analysed(request.mach, request.altitude, request.inside),
                    0.0,
                    0.0,
                )),
            }
        },
        None,
    )
    .map_err(PipelineError::from)?;
    let mut grid_points = Vec::with_capacity(results.len());
    for r in results {
        let (point, flutter_s, loops_s) = r?;
        times.flutter_seconds += flutter_s;
        times.loop_margin_seconds += loops_s;
        grid_points.push(point);
    }
    times.point_stage_wall_seconds = start.elapsed().as_secs_f64();

    let setup = ClearanceSetup {
        requirements: section.requirements,
        topologies,
        gain_schedule: section.gain_schedule,
        flutter_method,
        trajectory: section.trajectory.clone(),
        transonic_gap: model.envelope_methods().transonic_band(),
    };
    let result = clear_envelope(
        setup,
        (&machs, &altitudes),
        mach_methods(model, &machs, &methods),
        envelope,
        grid_points,
        times,
        |m| model.envelope_methods().mach_not_analysed(m),
    );
    Ok(EnvelopeRun { result, pipelines })
}

/// What each grid Mach is analysed with, as the result reports it.
fn mach_methods(
    model: &ModelFile,
    machs: &[f64],
    methods: &[Option<MachAerodynamics>],
) -> Vec<MachMethod> {
    machs
        .iter()
        .zip(methods)
        .map(|(&mach, m)| MachMethod {
            mach,
            method: match m {
                Some(MachAerodynamics::Method(method)) => method.name(),
                Some(MachAerodynamics::Table(_)) => IMPORTED_TABLE,
                None => NOT_ANALYSED,
            },
            path: match m {
                Some(MachAerodynamics::Table(path)) => Some(path.display().to_string()),
                _ => None,
            },
            mach_factor: model
                .aero
                .as_ref()
                .filter(|_| *m == Some(MachAerodynamics::Method(AeroMethod::PistonTheory)))
                .map(|a| a.mach_factor),
        })
        .collect()
}

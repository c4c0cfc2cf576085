//! The analyses of the `asefin` commands, on a [`Pipeline`]: flutter (state-space root locus
//! or p-k) and step responses (linear or power limited), so that the binary, the studies and `cargo xtask validate` call one function each.

mod step;
pub use step::*;

use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_actuator::ActuatorParameters;
use asefin_actuator::bode::BodeData;
use asefin_actuator::design::PdDesignSpec;
use asefin_actuator::report::ActuatorReport;
use asefin_actuator::requirements::{
    RequirementCheck, Requirements, SimulatedStep, power_limited_settling_check, step_checks,
};
use asefin_actuator::topology::{
    FinModel, THETA_COM, THETA_COM_RATE, Topology, build_topology, power_limited_plant,
};
use asefin_analysis::{
    AnalysisError, LoopStability, MarginOptions, MatchedPointSearch, iterate_matched_point,
    loop_stability,
};
use asefin_analysis::{
    FirstCrossingOptions, FlightCondition, FlightSchedule, FlutterAnalysis, FlutterCrossing,
    FlutterMethod, PkOptions, PkProblem, StateSpaceFlutterOptions, fin::elastic_mode_labels,
    first_flutter_crossing, pk_flutter, state_space_flutter,
};
use asefin_core::{Mat, StateSpace};
use asefin_sim::{
    Command, LimitCycleOptions, LoopSignals, PowerLimitedLoop, SimOptions, StepSummary,
    TimeHistory, simulate_linear, simulate_power_limited,
};

/// Most velocities of a flutter grid (`--points`).
pub const MAX_VELOCITY_POINTS: usize = 100_000;

/// The velocity grid of a flutter analysis \[m/s\]: `flutter --v-min`, `--v-max`, `--points`.
///
/// Checked in one place ([`VelocityGrid::from_options`], which [`VelocityGrid::velocities`]
/// and so every flutter analysis goes through) for both methods: 0 < start < stop, all
/// finite, count ≥ 2. The errors are [`PipelineError::InvalidOption`] naming the CLI option
/// and the value given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityGrid {
    /// First velocity \[m/s\] (> 0: at U = 0 the reduced frequency k = ωb/U is undefined).
    pub start: f64,
    /// Last velocity \[m/s\] (> start).
    pub stop: f64,
    /// Number of points (≥ 2).
    pub count: usize,
}

/// What a grid velocity `v` \[m/s\] must be, if it is not: finite and > 0 (the reason given).
fn velocity_problem(v: f64) -> Option<String> {
    if !v.is_finite() {
        Some("expected a finite velocity in m/s".into())
    } else if v <= 0.0 {
        Some(
            "expected a positive velocity in m/s (at U = 0 the reduced frequency k = ωb/U is undefined)"
                .into(),
        )
    } else {
        None
    }
}

fn invalid_option(option: &str, value: impl std::fmt::Display, expected: String) -> PipelineError {
    PipelineError::InvalidOption {
        option: option.into(),
        value: value.to_string(),
        expected,
    }
}

impl VelocityGrid {
    /// Default grid: 10 m/s to the speed at which the GAF Mach number is reached at the flight
    /// altitude × 1.3, in 120 steps (crossings are refined by root finding, so the grid only
    /// has to resolve the branches).
    pub fn default_for(pipeline: &Pipeline) -> Result<Self> {
        let a = pipeline.flight_atmosphere()?.speed_of_sound;
        let mach = pipeline.mach()?.max(0.3);
        Ok(Self {
            start: 10.0,
            stop: 1.3 * mach * a,
            count: 120,
        })
    }

    /// Checks the values the user gave, each on its own (before any default is mixed in):
    /// `v_min` (`--v-min`) and `v_max` (`--v-max`) finite and > 0 \[m/s\], `points` (`--points`)
    /// ≥ 2, and `v_min` < `v_max` when both are given.
    ///
    /// # Errors
    /// [`PipelineError::InvalidOption`] naming the option and the value given.
    pub fn check_options(
        v_min: Option<f64>,
        v_max: Option<f64>,
        points: Option<usize>,
    ) -> Result<()> {
        for (option, value) in [("--v-min", v_min), ("--v-max", v_max)] {
            if let Some((v, problem)) = value.and_then(|v| Some((v, velocity_problem(v)?))) {
                return Err(invalid_option(option, v, problem));
            }
        }
        if let Some(n) = points.filter(|&n| n < 2) {
            return Err(invalid_option(
                "--points",
                n,
                "expected at least 2 velocities (the grid's ends --v-min and --v-max)".into(),
            ));
        }
        if let Some(n) = points.filter(|&n| n > MAX_VELOCITY_POINTS) {
            return Err(invalid_option(
                "--points",
                n,
                format!(
                    "expected at most {MAX_VELOCITY_POINTS} velocities (one eigenproblem each; crossings are refined by root finding, so a few hundred resolve the branches)"
                ),
            ));
        }
        if let (Some(lo), Some(hi)) = (v_min, v_max)
            && hi <= lo
        {
            return Err(invalid_option(
                "--v-max",
                hi,
                format!("expected a velocity above --v-min {lo} m/s"),
            ));
        }
        Ok(())
    }

    /// The grid of the options given (`None` = the value of `defaults`), checked: the given
    /// values first ([`VelocityGrid::check_options`]), then the grid with the defaults mixed
    /// in, an error saying which value is a default.
    ///
    /// # Errors
    /// [`PipelineError::InvalidOption`] naming the option and the value given (or the
    /// default).
    pub fn from_options(
        defaults: Self,
        v_min: Option<f64>,
        v_max: Option<f64>,
        points: Option<usize>,
    ) -> Result<Self> {
        Self::check_options(v_min, v_max, points)?;
        let grid = Self {
            start: v_min.unwrap_or(defaults.start),
            stop: v_max.unwrap_or(defaults.stop),
            count: points.unwrap_or(defaults.count),
        };
        let default = |given: bool| if given { "" } else { " (the default)" };
        for (option, value, given) in [
            ("--v-min", grid.start, v_min.is_some()),
            ("--v-max", grid.stop, v_max.is_some()),
        ] {
            if let Some(problem) = velocity_problem(value) {
                return Err(invalid_option(
                    option,
                    format!("{value}{}", default(given)),
                    problem,
                ));
            }
        }
        if grid.count < 2 {
            return Err(invalid_option(
                "--points",
                format!("{}{}", grid.count, default(points.is_some())),
                "expected at least 2 velocities".into(),
            ));
        }
        if grid.stop <= grid.start {
            return Err(match (v_min, v_max) {
                (None, Some(hi)) => invalid_option(
                    "--v-max",
                    hi,
                    format!(
                        "expected a velocity above --v-min, and the default --v-min is {} m/s (give --v-min too)",
                        grid.start
                    ),
                ),
                (Some(lo), None) => invalid_option(
                    "--v-min",
                    lo,
                    format!(
                        "expected a velocity below --v-max, and the default --v-max is {:.2} m/s here (give --v-max too)",
                        grid.stop
                    ),
                ),
                _ => invalid_option(
                    "--v-max",
                    format!("{}{}", grid.stop, default(v_max.is_some())),
                    format!("expected a velocity above --v-min {} m/s", grid.start),
                ),
            });
        }
        Ok(grid)
    }

    /// Checks this grid ([`VelocityGrid::from_options`] with every value given).
    ///
    /// # Errors
    /// [`PipelineError::InvalidOption`] naming `--v-min`, `--v-max` or `--points`.
    pub fn check(&self) -> Result<()> {
        Self::from_options(*self, Some(self.start), Some(self.stop), Some(self.count)).map(|_| ())
    }

    /// The velocities \[m/s\], `count` of them evenly spaced from `start` to `stop`.
    ///
    /// # Errors
    /// An invalid grid ([`VelocityGrid::check`]).
    pub fn velocities(&self) -> Result<Vec<f64>> {
        self.check()?;
        let n = self.count;
        Ok((0..n)
            .map(|i| self.start + (self.stop - self.start) * i as f64 / (n - 1) as f64)
            .collect())
    }
}

/// Flutter of the hinge-held fin (ζ_c = 0) in the `[flight]` air (its altitude's ISA state or a
/// wind tunnel's density and speed of sound) and the
/// GAF Mach number, by the state-space root locus (on the RFA of `[rfa]`) or by p-k (on the
/// GAF table directly). Branches are labelled "elastic 1" … by their in-vacuo mode.
pub fn flutter(
    pipeline: &Pipeline,
    method: FlutterMethod,
    grid: &VelocityGrid,
) -> Result<FlutterAnalysis> {
    let schedule = FlightSchedule::fixed_in(pipeline.flight_atmosphere()?, pipeline.mach()?)?;
    flutter_on_schedule(pipeline, method, &schedule, &grid.velocities()?)
}

/// [`flutter`] at the ISA altitude `altitude` \[m\] on the velocities `velocities` \[m/s\]
/// (strictly increasing, > 0), the aerodynamics at the pipeline's Mach number: one point of the
/// flight envelope.
///
/// # Errors
/// A bad altitude or velocity list, or the pipeline's and the analysis' errors.
pub fn flutter_at_altitude(
    pipeline: &Pipeline,
    method: FlutterMethod,
    altitude: f64,
    velocities: &[f64],
) -> Result<FlutterAnalysis> {
    let schedule = FlightSchedule::fixed_at_altitude(altitude, pipeline.mach()?)?;
    flutter_on_schedule(pipeline, method, &schedule, velocities)
}

/// [`flutter`] on the flight schedule `schedule` (its Mach number should be the pipeline's)
/// over the velocities `velocities` \[m/s\] (strictly increasing, > 0): a fixed density and
/// Mach number of a Nastran deck's FLUTTER condition, or an ISA altitude.
///
/// # Errors
/// A bad velocity list, or the pipeline's and the analysis' errors.
pub fn flutter_on_schedule(
    pipeline: &Pipeline,
    method: FlutterMethod,
    schedule: &FlightSchedule,
    velocities: &[f64],
) -> Result<FlutterAnalysis> {
    sweep_on_schedule(pipeline, method, schedule, velocities, None)
}

/// [`flutter_at_altitude`] for a caller that reads only the lowest flutter crossing and the
/// branches up to `read_up_to` \[m/s\] (an envelope point: its flutter margin and the damping
/// up to its flight speed): the state-space sweep stops at the first grid velocity at or above
/// `read_up_to` by which some branch has a flutter onset
/// ([`StateSpaceFlutterOptions::stop_after_first_onset`]), with the same lowest crossing and
/// the same branch points up to there; p-k sweeps the whole grid.
///
/// # Errors
/// As [`flutter_at_altitude`].
pub fn lowest_flutter_at_altitude(
    pipeline: &Pipeline,
    method: FlutterMethod,
    altitude: f64,
    velocities: &[f64],
    read_up_to: f64,
) -> Result<FlutterAnalysis> {
    let schedule = FlightSchedule::fixed_at_altitude(altitude, pipeline.mach()?)?;
    sweep_on_schedule(pipeline, method, &schedule, velocities, Some(read_up_to))
}

/// The sweep of [`flutter_on_schedule`], stopped after the first onset beyond `stop` \[m/s\]
/// (state space only).
fn sweep_on_schedule(
    pipeline: &Pipeline,
    method: FlutterMethod,
    schedule: &FlightSchedule,
    velocities: &[f64],
    stop: Option<f64>,
) -> Result<FlutterAnalysis> {
    let schedule = *schedule;
    let structure = pipeline.structural_partition()?;
    let labels = elastic_mode_labels(&structure, &[])?;
    let mut result = match method {
        FlutterMethod::StateSpace => {
            let ns = structure.n_elastic();
            // Build the aeroelastic model once, before the (possibly parallel) sweep.
            let fin = pipeline.aeroelastic_model()?;
            let system =
                |flight: &FlightCondition| -> Result<Mat<f64>> { Ok(fin.state_space(flight)?.a) };
            let options = StateSpaceFlutterOptions {
                stop_after_first_onset: stop,
                ..StateSpaceFlutterOptions::new(0..ns, labels)
            };
            state_space_flutter(system, &schedule, velocities, &options)?
        }
        FlutterMethod::Pk => {
            let problem = PkProblem::hinge_held(&structure, pipeline.gaf()?)?;
            pk_flutter(&problem, &schedule, velocities, &PkOptions::default())?
        }
    };
    // The damping flown, stated with the result (the 2 % default is otherwise invisible).
    result.report.structural_damping_ratios = pipeline.modal()?.elastic_damping_ratios();
    Ok(result)
}

/// The lowest flutter point of the hinge-held fin on `grid` (ISA density of the `[flight]`
/// altitude, the GAF Mach number) by the eigenvalues-only first-crossing search of the
/// state-space model ([`first_flutter_crossing`]): what a study's `flutter` analysis records.
/// Its speed equals the tracked root locus' first flutter point of [`flutter`] to the 10⁻³ m/s
/// refinement tolerance when the lowest onset is the first upward crossing of the largest
/// oscillatory damping on the grid; the crossing carries no mode label.
///
/// # Errors
/// A bad grid, and the pipeline's and the analysis' errors.
pub fn first_flutter(pipeline: &Pipeline, grid: &VelocityGrid) -> Result<Option<FlutterCrossing>> {
    let velocities = grid.velocities()?;
    let schedule = FlightSchedule::fixed_in(pipeline.flight_atmosphere()?, pipeline.mach()?)?;
    let fin = pipeline.aeroelastic_model()?;
    let system = |flight: &FlightCondition| -> Result<Mat<f64>> { Ok(fin.state_space(flight)?.a) };
    Ok(first_flutter_crossing(
        system,
        &schedule,
        &velocities,
        &FirstCrossingOptions::default(),
    )?)
}

/// Forward-path frequency response of `topology` (FWTF1/2/3) at the nominal flight condition
/// on asefin-actuator's default grid (0.1 Hz – 10 kHz).
pub fn forward_path_bode(pipeline: &Pipeline, topology: Topology) -> Result<BodeData> {
    forward_path_response(
        pipeline,
        topology,
        &asefin_actuator::report::default_bode_grid(),
    )
}

/// The forward path of `topology` at the nominal flight condition, at the frequencies
/// `omegas` \[rad/s\] (a Nyquist figure needs a denser grid than a Bode one).
///
/// # Errors
/// The pipeline's errors, a bad frequency grid.
pub fn forward_path_response(
    pipeline: &Pipeline,
    topology: Topology,
    omegas: &[f64],
) -> Result<BodeData> {
    let lp = pipeline.topology(topology)?;
    Ok(asefin_actuator::bode::forward_path_bode(&lp, omegas)?)
}

/// Margins and stability of one loop.
#[derive(Debug, Clone, serde::Serialize)]
pub struct LoopReport {
    /// FWTF1, FWTF2 or FWTF3.
    pub name: String,
    /// Margins, Nyquist count and closed-loop eigenvalues (the eigenvalues decide).
    pub stability: LoopStability,
}

/// `asefin margins`: gain/phase margins, Nyquist encirclements and the closed-loop eigenvalue
/// verdict of FWTF1–3 at the nominal flight condition.
pub fn loop_margins(pipeline: &Pipeline) -> Result<Vec<LoopReport>> {
    [Topology::Rigid, Topology::Aem1, Topology::Aem2]
        .into_iter()
        .map(|t| {
            let lp = pipeline.topology(t)?;
            let stability = loop_stability(&lp.forward_path, &MarginOptions::default())?;
            Ok(LoopReport {
                name: t.forward_path_name().to_string(),
                stability,
            })
        })
        .collect()
}

/// Matched-point flutter in the `[flight]` air: the flutter analysis is repeated with the
/// GAF and the RFA recomputed at M = U_f/a until the Mach number changes by less than
/// `mach_tolerance` (asefin-analysis' `iterate_matched_point`), starting from the `[aero]`
/// Mach number. [`MatchedPointSearch::NoFlutter`] names the Mach number whose analysis found
/// no flutter in the velocity grid.
pub fn matched_point_flutter(
    pipeline: &Pipeline,
    method: FlutterMethod,
    grid: &VelocityGrid,
    mach_tolerance: f64,
) -> Result<MatchedPointSearch> {
    let air = pipeline.flight_atmosphere()?;
    // Each iteration recomputes the GAF at its Mach number: an imported table cannot follow.
    let aero = pipeline.model().aero.as_ref().map(|a| a.aerodynamics());
    if let Some(crate::model::Aerodynamics::Imported(source)) = aero {
        return Err(pipeline
            .model()
            .invalid(
                "aero",
                "source",
                source.name(),
                "expected source = \"compute\" (matched-point flutter recomputes the GAF at each Mach number)",
            )
            .into());
    }
    // The modes do not depend on the Mach number: built once, shared by every iteration.
    pipeline.modal()?;
    let point = iterate_matched_point(
        &air,
        pipeline.mach()?,
        mach_tolerance,
        20,
        |_density, mach| {
            // The iteration may walk out of the method's Mach range: say where and what to do.
            let aero_method = pipeline.model().aero.as_ref().map_or_else(
                || asefin_aero::AeroMethod::for_mach(mach),
                |a| {
                    a.method
                        .unwrap_or_else(|| asefin_aero::AeroMethod::for_mach(mach))
                },
            );
            if !pipeline
                .model()
                .envelope_methods()
                .method_accepts_mach(aero_method, mach)
            {
                return Err(AnalysisError::Model {
                    at: format!("Mach {mach:.4}"),
                    message: format!(
                        "the matched-point iteration reached Mach {mach:.4} (the last flutter speed over the speed of sound {:.1} m/s), outside the range of {}: the flutter point is not matched; analyse it with the method of that Mach range (the doublet lattice below Mach 1, the supersonic lifting surface from 1.05 to 5, piston theory above) or over an [envelope] Mach list",
                        air.speed_of_sound,
                        if pipeline
                            .model()
                            .aero
                            .as_ref()
                            .is_some_and(|a| a.method.is_none())
                        {
                            format!(
                                "the {} ({}), the method the Mach number picks when [aero] method is absent",
                                aero_method.name(),
                                aero_method.mach_range()
                            )
                        } else {
                            format!(
                                "[aero] method = \"{}\" ({})",
                                aero_method.name(),
                                aero_method.mach_range()
                            )
                        }
                    ),
                });
            }
            let at_mach = pipeline.at_mach(mach);
            let result = flutter(&at_mach, method, grid).map_err(|e| AnalysisError::Model {
                at: format!("Mach {mach:.4}"),
                message: e.to_string(),
            })?;
            Ok(result
                .report
                .flutter
                .iter()
                .map(|c| c.velocity)
                .fold(None, |acc: Option<f64>, v| {
                    Some(acc.map_or(v, |a| a.min(v)))
                }))
        },
    )?;
    Ok(point)
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEFAULTS: VelocityGrid = VelocityGrid {
        start: 10.0,
        stop: 330.0,
        count: 120,
    };

    fn message(v_min: Option<f64>, v_max: Option<f64>, points: Option<usize>) -> String {
        match VelocityGrid::from_options(DEFAULTS, v_min, v_max, points) {
            Ok(g) => panic!("accepted {g:?}"),
            Err(e) => {
                assert!(matches!(e, PipelineError::InvalidOption { .. }), "{e:?}");
                e.to_string()
            }
        }
    }

    /// The grid checks, one place for both methods: the user's option and value come first,
    /// a default is said to be one.
    #[test]
    fn grid_errors_name_the_option_and_the_value_given() {
        assert!(message(Some(-50.0), None, None).starts_with("--v-min -50: expected a positive"));
        assert!(message(Some(0.0), None, None).contains("reduced frequency"));
        assert!(message(None, Some(f64::NAN), None).starts_with("--v-max NaN: expected a finite"));
        assert!(message(None, None, Some(0)).starts_with("--points 0: expected at least 2"));
        assert_eq!(
            message(Some(300.0), Some(100.0), None),
            "--v-max 100: expected a velocity above --v-min 300 m/s"
        );
        assert!(
            message(None, Some(5.0), None).contains("the default --v-min is 10 m/s"),
            "{}",
            message(None, Some(5.0), None)
        );
        assert!(message(Some(400.0), None, None).starts_with(
            "--v-min 400: expected a velocity below --v-max, and the default --v-max is 330.00 m/s"
        ));
        // A grid built in code is checked the same way.
        let bad = VelocityGrid {
            start: 0.0,
            ..DEFAULTS
        };
        assert!(bad.velocities().is_err());
        let ok =
            VelocityGrid::from_options(DEFAULTS, Some(20.0), None, Some(2)).unwrap_or(DEFAULTS);
        assert_eq!(ok.velocities().ok(), Some(vec![20.0, 330.0]));
    }
}

//! Step responses of the servo loops (`asefin step`) and the Table 1 checks on them: the rigid
//! model's linear and power-limited steps and the loop the model flies (the elastic AEM1 loop
//! at `[flight]`, power-limited), for `asefin actuator` and `asefin step`.

use super::*;

/// A step response of one topology: the time history, its metrics on the fed-back angle and
/// the limit cycle on its tail, if any.
#[derive(Debug, Clone)]
pub struct StepResponse {
    /// Topology simulated.
    pub topology: Topology,
    /// Whether the power limits were applied.
    pub limited: bool,
    /// Command amplitude \[rad\].
    pub amplitude: f64,
    /// All signals against time (command, angles, motor speed, current, voltage, hinge
    /// moment, elastic coordinates, corner displacements; `hinge_moment_steady` is the
    /// steady-aerodynamics estimate q·Q_cc(0)·ζ_c for the same transmission output).
    pub history: TimeHistory,
    /// Metrics (rise, settling, overshoot, steady-state error, limiter times) and limit cycle
    /// of the fed-back angle (`transmission_output` for rigid/AEM1, `fin_root_angle` for AEM2).
    pub summary: StepSummary,
}

/// Name of the steady-aerodynamics hinge-moment estimate added to the step histories [N·m].
pub const HINGE_MOMENT_STEADY: &str = "hinge_moment_steady";

/// One step-response run of [`step_response`]: what to simulate, and where the flight
/// condition and the actuator come from.
#[derive(Debug, Clone, Copy)]
pub struct StepRequest<'a> {
    /// The loop simulated.
    pub topology: Topology,
    /// Command amplitude \[rad\].
    pub amplitude: f64,
    /// With the `[actuator]` voltage and current limits (asefin-sim's power-limited loop);
    /// `false` = the linear loop.
    pub limited: bool,
    /// Simulated time \[s\].
    pub duration: f64,
    /// Output sample interval \[s\].
    pub sample: f64,
    /// The flight condition; `None` = the model file's `[flight]`.
    pub flight: Option<FlightCondition>,
    /// The actuator; `None` = the model file's `[actuator]` and `[controller]` (e.g. designed PD
    /// gains otherwise).
    pub actuator: Option<&'a ActuatorParameters>,
    /// The aeroelastic state space at the request's flight condition, when the caller has it
    /// already (AEM1, AEM2); `None` = assembled here.
    pub aero: Option<&'a StateSpace>,
}

impl StepRequest<'_> {
    /// A power-limited step of `amplitude` \[rad\] on `topology`, 0.3 s sampled every 0.1 ms,
    /// at the model file's flight condition with its actuator.
    pub fn new(topology: Topology, amplitude: f64) -> Self {
        Self {
            topology,
            amplitude,
            limited: true,
            duration: 0.3,
            sample: 1.0e-4,
            flight: None,
            actuator: None,
            aero: None,
        }
    }
}

/// The step response that `request` describes: the closed loop at its flight condition, linear
/// or with the power limits (asefin-sim), the steady-aerodynamics hinge moment
/// ([`HINGE_MOMENT_STEADY`]) added, and the metrics of the fed-back angle.
///
/// # Errors
/// A missing section, an invalid loop, or the simulation's errors.
pub fn step_response(pipeline: &Pipeline, request: &StepRequest<'_>) -> Result<StepResponse> {
    let flight = match request.flight {
        Some(f) => f,
        None => pipeline.flight()?,
    };
    let own;
    let params = match request.actuator {
        Some(p) => p,
        None => {
            own = pipeline.actuator_parameters()?;
            &own
        }
    };
    let StepRequest {
        topology,
        amplitude,
        limited,
        duration,
        sample: step,
        ..
    } = *request;
    let command = Command::Step {
        amplitude,
        start_time: 0.0,
    };
    let options = SimOptions::new(duration, step);
    // The rigid-fin model: the plant of the rigid topology and the steady hinge moment below.
    let rigid = pipeline.rigid_fin_at(&flight)?;
    let aero;
    let fin = match topology {
        Topology::Rigid => FinModel::Rigid(rigid),
        Topology::Aem1 | Topology::Aem2 => match request.aero {
            Some(given) => FinModel::Aeroelastic(given),
            None => {
                aero = pipeline.aeroelastic_at(&flight)?;
                FinModel::Aeroelastic(&aero)
            }
        },
    };
    let (mut history, sim) = if limited {
        let plant = power_limited_plant(params, topology, fin)?;
        let signals = LoopSignals {
            command_rate: plant
                .input_index(THETA_COM_RATE)
                .map(|_| THETA_COM_RATE.to_string()),
            ..LoopSignals::default()
        };
        let lp = PowerLimitedLoop::new(plant, &signals, params.limits)?;
        let sim = simulate_power_limited(&lp, &command, &options)?;
        (sim.history.clone(), Some(sim))
    } else {
        let lp = build_topology(params, topology, fin)?;
        (
            simulate_linear(&lp.closed_loop, &[(THETA_COM, command)], &options)?,
            None,
        )
    };
    // Steady-aerodynamics hinge moment for the same transmission-output history: with the
    // GAF convention (force = q·Q·ζ) the moment the fin exerts on the shaft is q·Q_cc(0)·ζ_c.
    let theta = history.signal("transmission_output")?.to_vec();
    let steady: Vec<f64> = theta
        .iter()
        .map(|t| rigid.steady_hinge_stiffness * t)
        .collect();
    history.insert(HINGE_MOMENT_STEADY, steady)?;
    let summary = StepSummary::new(
        &history,
        sim.as_ref(),
        topology.fed_back_signal(),
        amplitude,
        &LimitCycleOptions::default(),
    )?;
    Ok(StepResponse {
        topology,
        limited,
        amplitude,
        history,
        summary,
    })
}

/// Duration \[s\] and output step \[s\] of the power-limited rigid-loop steps of
/// [`actuator_report`].
const LIMITED_CHECK_DURATION: f64 = 0.3;
const LIMITED_CHECK_SAMPLE: f64 = 5.0e-5;

/// `settling_time_<A>deg_power_limited` for each step amplitude A of `requirements`: the
/// settling time of the simulated power-limited rigid-loop step with the actuator `params`.
/// The simulated power-limited step of `topology` to `amplitude` \[rad\] at `flight` with the
/// actuator `params`, on the horizon and sampling of the Table 1 checks.
fn table_1_step(
    pipeline: &Pipeline,
    params: &ActuatorParameters,
    topology: Topology,
    flight: FlightCondition,
    amplitude: f64,
) -> Result<StepResponse> {
    step_response(
        pipeline,
        &StepRequest {
            duration: LIMITED_CHECK_DURATION,
            sample: LIMITED_CHECK_SAMPLE,
            flight: Some(flight),
            actuator: Some(params),
            ..StepRequest::new(topology, amplitude)
        },
    )
}

fn power_limited_settling_checks(
    pipeline: &Pipeline,
    params: &ActuatorParameters,
    requirements: &Requirements,
) -> Result<Vec<RequirementCheck>> {
    let flight = pipeline.flight()?;
    requirements
        .step_amplitudes
        .iter()
        .map(|&amplitude| {
            let step = table_1_step(pipeline, params, Topology::Rigid, flight, amplitude)?;
            let settling = step.summary.metrics.settling_time.unwrap_or(f64::INFINITY);
            Ok(power_limited_settling_check(
                amplitude,
                settling,
                params,
                requirements,
            ))
        })
        .collect()
}

/// The Table 1 verdicts of one simulated step as flown (any topology, linear or power-limited):
/// `settling_time_<A>deg_<loop>`, `steady_state_error_<A>deg_<loop>` and
/// `hinge_moment_<A>deg_<loop>` (the largest |hinge moment| of the step against the stall torque
/// at the fin N η K_t min(V_lim/R, i_lim)), `<loop>` = `aem1_power_limited` and so on.
///
/// # Errors
/// A history without the `hinge_moment` signal of an aeroelastic loop is not an error: the
/// moment check is left out (the rigid loop's moment is its steady estimate only).
pub fn step_requirement_checks(
    response: &StepResponse,
    params: &ActuatorParameters,
    requirements: &Requirements,
) -> Vec<RequirementCheck> {
    let peak_hinge_moment = response
        .history
        .signal("hinge_moment")
        .ok()
        .map(|moment| moment.iter().fold(0.0f64, |a, v| a.max(v.abs())));
    let step = SimulatedStep {
        topology: response.topology,
        limited: response.limited,
        amplitude: response.amplitude,
        metrics: &response.summary.metrics,
        peak_hinge_moment,
    };
    step_checks(&step, params, requirements)
}

/// Table 1 on the loop the model flies: power-limited AEM1 steps of every Table 1 amplitude at
/// `[flight]` with the actuator `params` ([`step_requirement_checks`]).
fn flown_loop_checks(
    pipeline: &Pipeline,
    params: &ActuatorParameters,
    requirements: &Requirements,
) -> Result<Vec<RequirementCheck>> {
    let flight = pipeline.flight()?;
    let mut checks = Vec::new();
    for &amplitude in &requirements.step_amplitudes {
        let step = table_1_step(pipeline, params, Topology::Aem1, flight, amplitude)?;
        checks.extend(step_requirement_checks(&step, params, requirements));
    }
    Ok(checks)
}

/// `asefin actuator`: the Table 1 checks on the rigid-fin model at the nominal flight
/// condition, and with `design` the PD gains designed on that model.
///
/// Besides asefin-actuator's linear checks, the loop the model flies is checked: the power-limited
/// AEM1 step of every Table 1 amplitude on the elastic fin at `[flight]` (settling, steady-state
/// error, largest hinge moment against the stall torque; [`step_requirement_checks`]). And the
/// actuator's own gains are checked with the drive's power limit: `settling_time_<A>deg_power_limited`, the settling time of the
/// simulated power-limited rigid-loop step for each amplitude A of Table 1. Table 1's "settling
/// up to 15°" is a large-signal requirement: a linear loop settles in the same time at every
/// amplitude, the power-limited one slows down as the voltage saturates. The gains designed
/// with `design` get the same checks.
pub fn actuator_report(pipeline: &Pipeline, design: bool) -> Result<ActuatorReport> {
    let params = pipeline.actuator_parameters()?;
    let rigid = pipeline.rigid_fin_at(&pipeline.flight()?)?;
    let spec = pipeline
        .model()
        .controller
        .as_ref()
        .map_or_else(PdDesignSpec::default, |c| c.design_spec());
    let requirements = Requirements::table_1();
    let mut report = asefin_actuator::report::actuator_report(
        &params,
        &rigid,
        &requirements,
        design.then_some(&spec),
    )?;
    let own = power_limited_settling_checks(pipeline, &params, &requirements)?;
    report.checks.checks.extend(own);
    // The loop flown: the elastic fin's AEM1 loop, power-limited, when there are aerodynamics.
    let elastic = pipeline.model().aero.is_some();
    if elastic {
        report
            .checks
            .checks
            .extend(flown_loop_checks(pipeline, &params, &requirements)?);
    }
    if let Some(designed) = report.design.as_mut() {
        let designed_params = ActuatorParameters {
            controller: designed.design.controller,
            ..params
        };
        let checks = power_limited_settling_checks(pipeline, &designed_params, &requirements)?;
        designed.checks.checks.extend(checks);
        if elastic {
            let flown = flown_loop_checks(pipeline, &designed_params, &requirements)?;
            designed.checks.checks.extend(flown);
        }
        designed.checks.all_passed = designed.checks.checks.iter().all(|c| c.passed);
    }
    report.checks.all_passed = report.checks.checks.iter().all(|c| c.passed);
    Ok(report)
}

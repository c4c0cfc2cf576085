//! The analyses at one grid point (M, h) of the envelope: the flutter sweep of the hinge-held
//! fin, the least damping up to the flight speed, and, inside the flight envelope, every loop
//! model of `[envelope] topologies` — for AEM1/AEM2 the closed loop's own flutter speed and
//! least damping (eigenvalues of the closed loop along the same sweep) and its gain and phase
//! margins at the flight speed — and the actuator's demand of the commanded deflection's
//! steady hinge moment k_a·θ_cmd (k_a = q·Re Q_cc(0)), each as a [`PointCheck`] against its
//! requirement with the reason of its verdict.

use super::{EnvelopePoint, LoopMargin, PointCheck};
use crate::model::EnvelopeSection;
use crate::pipeline::{Pipeline, Result};
use asefin_actuator::ActuatorParameters;
use asefin_actuator::requirements::{ActuatorDemand, actuator_demand};
use asefin_actuator::topology::Topology;
use asefin_analysis::envelope::checks::{actuator_checks, flutter_checks, margin_checks};
use asefin_analysis::envelope::{EnvelopeTopology, GainSchedule};
use asefin_analysis::{
    FirstCrossingOptions, FlightSchedule, FlutterMethod, MarginOptions, first_crossing_scan,
    loop_margins,
};
use asefin_core::atmosphere::Atmosphere;
use asefin_core::flight::FlightCondition;
use std::time::Instant;

/// What to compute at one point.
pub(super) struct PointRequest<'a> {
    /// The `[envelope]` section (sweep and requirements).
    pub section: &'a EnvelopeSection,
    /// State space or p-k.
    pub method: FlutterMethod,
    /// Grid Mach [-].
    pub mach: f64,
    /// Grid altitude \[m\].
    pub altitude: f64,
    /// Inside the flight envelope (damping and loop margins are checked there).
    pub inside: bool,
    /// Compute the AEM1/AEM2 margins.
    pub loops: bool,
    /// The loop models checked.
    pub topologies: &'a [EnvelopeTopology],
}

/// The closed loop of `topology` flown with `params` at the point: margins at the flight speed,
/// and its own flutter speed and least damping along the point's sweep.
fn loop_margin(
    pipeline: &Pipeline,
    params: &ActuatorParameters,
    topology: Topology,
    flight: &FlightCondition,
    aero: &asefin_core::StateSpace,
    sweep: (&FlightSchedule, &[f64]),
    section: &EnvelopeSection,
) -> Result<LoopMargin> {
    let lp = pipeline.topology_flown_with(params, topology, flight, Some(aero))?;
    // 60 points per decade: the crossovers are refined by root finding, the grid only brackets
    // them (the default 200 costs 3× for the same margins).
    let options = MarginOptions {
        points_per_decade: 60,
        ..MarginOptions::default()
    };
    let s = loop_margins(&lp.forward_path, &options)?;
    let (gm, pm) = (s.margins.gain_margin_db, s.margins.phase_margin_deg);
    let r = section.requirements;
    let (schedule, velocities) = sweep;
    let closed = |f: &FlightCondition| -> Result<asefin_core::Mat<f64>> {
        pipeline.closed_loop_matrix_flown_with(params, topology, f)
    };
    let scan = first_crossing_scan(
        closed,
        schedule,
        velocities,
        flight.velocity,
        &FirstCrossingOptions::default(),
    )?;
    Ok(LoopMargin {
        gain_margin_db: gm,
        phase_margin_deg: pm,
        stable: s.stable,
        passed: s.stable
            && gm.is_none_or(|g| g.abs() >= r.gain_margin_db)
            && pm.is_none_or(|p| p.abs() >= r.phase_margin_deg),
        flutter_velocity: scan.crossing.map(|c| c.velocity),
        least_damping: scan.least_damping,
        unstable_from_start: scan.unstable_from_start,
    })
}

/// The actuator's demand of the commanded deflection's steady hinge moment k_a·θ_cmd at
/// `flight` (k_a of this Mach's rigid fin), its checks appended to `checks`.
fn command_demand(
    pipeline: &Pipeline,
    params: &ActuatorParameters,
    flight: &FlightCondition,
    section: &EnvelopeSection,
    checks: &mut Vec<PointCheck>,
) -> Result<ActuatorDemand> {
    let rigid = pipeline.rigid_fin_at(flight)?;
    let command = section.requirements.command_deg;
    let demand = actuator_demand(params, rigid.steady_hinge_stiffness * command.to_radians())?;
    checks.extend(actuator_checks(&demand, command));
    Ok(demand)
}

/// Whether `e` is a PD design that could not meet its spec (a failed cell), not an error of
/// the analysis.
fn is_design_failure(e: &crate::pipeline::PipelineError) -> bool {
    matches!(
        e,
        crate::pipeline::PipelineError::Actuator(
            asefin_actuator::ActuatorError::DesignFailed { .. }
        )
    )
}

/// The point's analyses and their times \[s\] (flutter, loop margins).
pub(super) fn analyse_point(
    pipeline: &Pipeline,
    request: &PointRequest<'_>,
) -> Result<(EnvelopePoint, f64, f64)> {
    let (mach, altitude) = (request.mach, request.altitude);
    let atm = Atmosphere::at_clamped_altitude(altitude);
    let velocity = mach * atm.speed_of_sound;
    let t0 = Instant::now();
    let velocities = request.section.sweep_velocities(velocity);
    let sweep_end = velocities.last().copied().unwrap_or(velocity);
    // Only the lowest crossing and the damping up to the flight speed are read here: the sweep
    // stops after the first onset beyond the flight speed (the worst point's plots sweep again).
    let analysis = crate::analyses::lowest_flutter_at_altitude(
        pipeline,
        request.method,
        altitude,
        &velocities,
        velocity,
    )?;
    let first = analysis
        .report
        .flutter
        .iter()
        .min_by(|a, b| a.velocity.total_cmp(&b.velocity));
    let min_damping = analysis
        .branches
        .iter()
        .flat_map(|b| b.points.iter())
        .filter(|p| p.velocity <= velocity * (1.0 + 1e-9))
        .map(|p| -p.damping)
        .reduce(f64::min);
    let flutter_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let (mut aem1, mut aem2) = (None, None);
    let mut checks = Vec::new();
    let mut actuator = None;
    let flown = (velocity, sweep_end);
    if request.inside {
        let flight = FlightCondition::from_atmosphere_velocity(&atm, velocity)?;
        let section = request.section;
        if request.topologies.contains(&EnvelopeTopology::Locked) {
            // The locked fin's sweep tracks its branches from the first velocity: a branch
            // unstable there has no onset; without a later one, the margin is bounded there.
            let v0 = velocities.first().copied().unwrap_or(velocity);
            let unstable_at_start = analysis
                .branches
                .iter()
                .flat_map(|b| b.points.iter())
                .any(|p| p.velocity == v0 && p.damping > 1e-9);
            checks.extend(flutter_checks(
                "locked",
                (
                    first.map(|c| c.velocity),
                    (unstable_at_start && first.is_none()).then_some(v0),
                ),
                min_damping,
                flown,
                &section.requirements,
            ));
        }
        let design = if !request.loops {
            None
        } else if section.gain_schedule == GainSchedule::PerPoint {
            Some(pipeline.actuator_designed_at(&flight))
        } else {
            Some(pipeline.actuator_parameters())
        };
        // The actuator's demand is judged with the gains flown, or trial gains when the design
        // failed.
        let demand_params = match design {
            Some(Ok(params)) => {
                let aero = pipeline.aeroelastic_at(&flight)?;
                let schedule = FlightSchedule::fixed_in(atm, mach)?;
                for (t, topology) in [
                    (EnvelopeTopology::Aem1, Topology::Aem1),
                    (EnvelopeTopology::Aem2, Topology::Aem2),
                ] {
                    if !request.topologies.contains(&t) {
                        continue;
                    }
                    let l = loop_margin(
                        pipeline,
                        &params,
                        topology,
                        &flight,
                        &aero,
                        (&schedule, &velocities),
                        section,
                    )?;
                    let first_velocity = velocities.first().copied().unwrap_or(velocity);
                    checks.extend(flutter_checks(
                        t.label(),
                        (
                            l.flutter_velocity,
                            l.unstable_from_start.then_some(first_velocity),
                        ),
                        l.least_damping,
                        flown,
                        &section.requirements,
                    ));
                    checks.extend(margin_checks(t.label(), &l, &section.requirements));
                    match t {
                        EnvelopeTopology::Aem1 => aem1 = Some(l),
                        _ => aem2 = Some(l),
                    }
                }
                Some(params)
            }
            Some(Err(e)) if is_design_failure(&e) => {
                for t in request
                    .topologies
                    .iter()
                    .filter(|t| **t != EnvelopeTopology::Locked)
                {
                    checks.push(PointCheck::design_failed(t.label(), &e));
                }
                // The hinge moment and the motor's limits do not depend on the gains.
                Some(pipeline.actuator_with_trial_gains()?)
            }
            Some(Err(e)) => return Err(e),
            None => None,
        };
        if let Some(params) = demand_params {
            actuator = Some(command_demand(
                pipeline,
                &params,
                &flight,
                section,
                &mut checks,
            )?);
        }
    }
    let loops_s = t1.elapsed().as_secs_f64();
    let mut point = EnvelopePoint::analysed(
        (mach, altitude, request.inside),
        first,
        sweep_end,
        min_damping,
    );
    point.aem1 = aem1;
    point.aem2 = aem2;
    point.actuator = actuator;
    point.set_checks(checks);
    Ok((point, flutter_s, loops_s))
}

//! The linear loops a limit-cycle analysis closes through its nonlinear elements: the
//! aeroelastic state space with the shaft-torque pair (asefin-statespace), alone (`locked`) or
//! inside the servo loop of asefin-actuator (AEM1, AEM2) with the motor-torque input of the
//! friction element, or opened at the drive voltage for marches with the power limits.

use super::{LcoError, LcoPlant, LcoTopology, Result};
use asefin_actuator::topology::{
    ExtraInputs, FinModel, Topology, build_topology_with, power_limited_plant_with,
};
use asefin_core::StateSpace;
use asefin_core::flight::FlightCondition;
use asefin_statespace::{Connection, FIN_ROOT_ANGLE, SHAFT_TORQUE, SHAFT_TWIST};

/// The linear loop of `topology` at `flight` with the inputs `shaft_torque` (and `theta_com`,
/// `motor_torque` for the servo loops) and the outputs `shaft_twist`, `fin_root_angle`: the
/// system the harmonic balance and the time marches of [`super::limit_cycles`] close through the elements.
///
/// # Errors
/// The state space's and the loop's assembly; a servo loop of a plant without an actuator.
pub fn lco_loop(
    plant: &LcoPlant<'_>,
    topology: LcoTopology,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    let aero = plant.aeroelastic.state_space_with_shaft_torque(flight)?;
    let topo = match topology {
        LcoTopology::Locked => return Ok(aero),
        LcoTopology::Aem1 => Topology::Aem1,
        LcoTopology::Aem2 => Topology::Aem2,
    };
    servo_loop(plant, &aero, |params, fin, extra| {
        Ok(build_topology_with(params, topo, fin, extra)?.closed_loop)
    })
}

/// A servo loop around the aeroelastic system `aero` with the elements' inputs
/// ([`freeplay_inputs`]), assembled by `build` from the plant's actuator.
fn servo_loop(
    plant: &LcoPlant<'_>,
    aero: &StateSpace,
    build: impl FnOnce(
        &asefin_actuator::ActuatorParameters,
        FinModel<'_>,
        &ExtraInputs<'_>,
    ) -> std::result::Result<StateSpace, asefin_actuator::ActuatorError>,
) -> Result<StateSpace> {
    let params = plant.servo()?;
    let wires = motor_torque_wires(params);
    Ok(build(
        params,
        FinModel::Aeroelastic(aero),
        &freeplay_inputs(&wires),
    )?)
}

/// The wire of a torque τ at the motor: the drive's hinge-moment input N η τ (eq 21: the hinge
/// moment reaches the motor as T/(N η)).
fn motor_torque_wires(params: &asefin_actuator::ActuatorParameters) -> [Connection; 1] {
    let t = &params.transmission;
    [Connection::with_gain(
        "motor_torque",
        "hinge_moment",
        t.gear_ratio * t.efficiency,
    )]
}

/// The extra inputs the freeplay and friction elements act through: the shaft torque pair and
/// the motor torque, with `wires` from [`motor_torque_wires`].
fn freeplay_inputs(wires: &[Connection]) -> ExtraInputs<'_> {
    ExtraInputs {
        inputs: &[SHAFT_TORQUE, "motor_torque"],
        wires,
    }
}

/// The servo loop of `topology` at `flight` opened at the drive voltage (asefin-actuator's
/// power-limited plant) with the inputs `theta_com`, `voltage`, `shaft_torque`,
/// `motor_torque` and the output `voltage_demand`, for marches with the power limits.
pub(super) fn limited_plant_at(
    plant: &LcoPlant<'_>,
    topology: LcoTopology,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    let aero = plant.aeroelastic.state_space_with_shaft_torque(flight)?;
    let topo = match topology {
        LcoTopology::Aem2 => Topology::Aem2,
        _ => Topology::Aem1,
    };
    servo_loop(plant, &aero, |params, fin, extra| {
        power_limited_plant_with(params, topo, fin, extra)
    })
}

/// The index of input (or output) `name` of `sys`.
pub(super) fn index(sys: &StateSpace, name: &str, input: bool) -> Result<usize> {
    let i = if input {
        sys.input_index(name)
    } else {
        sys.output_index(name)
    };
    i.ok_or_else(|| LcoError::Request(format!("the LCO loop has no signal `{name}`")))
}

/// The signal indices of the LCO loop: (shaft torque input, shaft twist, fin-root angle).
pub(super) fn channels(sys: &StateSpace) -> Result<(usize, usize, usize)> {
    Ok((
        index(sys, SHAFT_TORQUE, true)?,
        index(sys, SHAFT_TWIST, false)?,
        index(sys, FIN_ROOT_ANGLE, false)?,
    ))
}

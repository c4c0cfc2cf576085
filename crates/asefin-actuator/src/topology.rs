//! The aeroservoelastic topologies of the paper's Figures 3–5: the servo actuator closed
//! around a fin model, with the hinge moment fed back as the load torque on the motor.
//!
//! | topology | fin model | motor inertia | fed-back angle | forward path |
//! |---|---|---|---|---|
//! | [`Topology::Rigid`] | rigid fin, steady aerodynamic hinge moment T = k_a θ_fin, k_a = q·Re Q_cc(k=0) | J_total@motor (eq 20) | `transmission_output` | FWTF1 |
//! | [`Topology::Aem1`] | aeroelastic state space (eqs 11–18) | J_rotor + J_gear@motor | `transmission_output` = θ_m/N | FWTF2 |
//! | [`Topology::Aem2`] | aeroelastic state space | J_rotor + J_gear@motor | `fin_root_angle` | FWTF3 |
//!
//! The fin inertia enters once: in the rigid model through J_total@motor, in AEM1/AEM2
//! through the hinge moment's −M̄_cc ζ̈_c term.
//!
//! Interconnection (asefin-statespace `connect`), in two stages like the paper's figures:
//! 1. Figure 3 with the PD in front: the drive ([`ActuatorParameters::drive_state_space`]:
//!    PD, motor, transmission) and the fin model, the fin's `hinge_moment` fed back to the
//!    drive (applied at the motor as T/(N η), eq 21) and the transmission output and its
//!    rates driving ζ_c, ζ̇_c, ζ̈_c. The algebraic loop ζ̈_c = ω̇_m/N → T_hinge (feedthrough
//!    −M̄_cc…) → ω̇_m is solved exactly by `connect` (one LU of I − D·F); it is ill-posed only
//!    if J_m − D_T,ζ̈/(N²η) = 0. Its input is the position error: its fed-back output is the
//!    forward path FWTF1/2/3.
//! 2. Figures 4 and 5: e = θ_com − θ_fb closes the position loop (no feedthrough around it).
//!
//! The aeroelastic system must have the inputs `zeta_c` \[rad\], `zeta_c_dot` \[rad/s\],
//! `zeta_c_ddot` [rad/s²] and the outputs `hinge_moment` (T_hinge@fin = −T_fin of eq 7, N·m)
//! and `fin_root_angle` \[rad\]; all its other outputs (elastic coordinates, grid
//! displacements) are passed through to the closed loop.

use crate::components::ActuatorParameters;
use crate::lti;
use crate::{ActuatorError, Result};
use asefin_core::{Mat, StateSpace, c64};
use asefin_statespace::{
    Connection, FrequencyResponse, StateSpaceError, TransferFunction, connect,
};
use serde::{Deserialize, Serialize};

/// Signal names of the aeroelastic state space (defined once, in asefin-statespace).
pub use asefin_statespace::{FIN_ROOT_ANGLE, HINGE_MOMENT, ZETA_C, ZETA_C_DDOT, ZETA_C_DOT};
/// Name of the closed-loop command input θ_com \[rad\].
pub const THETA_COM: &str = "theta_com";
/// Name of the forward-path input, the position error e = θ_com − θ_fb \[rad\].
pub const POSITION_ERROR: &str = "position_error";

/// Rigid fin with steady aerodynamics: the design model of the PD controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RigidFin {
    /// Fin hinge inertia J_fin = M_cc [kg·m²] (enters J_total@motor, eq 20).
    pub hinge_inertia: f64,
    /// Steady aerodynamic hinge stiffness k_a = q·Re Q_cc(k = 0) [N·m/rad]: the steady
    /// hinge moment is T_hinge@fin = k_a·θ_fin (GAF sign: generalized force = q·Q·ζ, so a
    /// restoring moment has k_a < 0).
    pub steady_hinge_stiffness: f64,
}

impl RigidFin {
    /// A rigid fin in vacuum (q = 0).
    pub fn in_vacuum(hinge_inertia: f64) -> Self {
        Self {
            hinge_inertia,
            steady_hinge_stiffness: 0.0,
        }
    }

    /// From the GAF: J_fin = M_cc [kg·m²], dynamic pressure q \[Pa\] and Re Q_cc(k = 0)
    /// [N·m/rad per Pa].
    pub fn from_gaf(m_cc: f64, dynamic_pressure: f64, q_cc_at_zero_frequency: f64) -> Self {
        Self {
            hinge_inertia: m_cc,
            steady_hinge_stiffness: dynamic_pressure * q_cc_at_zero_frequency,
        }
    }

    /// Checks J_fin ≥ 0 and a finite stiffness.
    pub fn validate(&self) -> Result<()> {
        if !(self.hinge_inertia.is_finite() && self.hinge_inertia >= 0.0) {
            return Err(ActuatorError::InvalidParameter {
                name: "rigid fin hinge_inertia [kg.m2]".into(),
                value: self.hinge_inertia,
                expected: "a finite value >= 0".into(),
            });
        }
        if !self.steady_hinge_stiffness.is_finite() {
            return Err(ActuatorError::InvalidParameter {
                name: "rigid fin steady_hinge_stiffness [N.m/rad]".into(),
                value: self.steady_hinge_stiffness,
                expected: "a finite value".into(),
            });
        }
        Ok(())
    }

    /// The steady-aerodynamic fin as a static block with the aeroelastic signal names:
    /// inputs `zeta_c`, `zeta_c_dot`, `zeta_c_ddot`; outputs `hinge_moment` = k_a ζ_c and
    /// `fin_root_angle` = ζ_c (no inertial term: J_fin is in J_total@motor).
    pub fn state_space(&self) -> Result<StateSpace> {
        self.validate()?;
        let k = self.steady_hinge_stiffness;
        let d = Mat::from_fn(2, 3, |i, j| match (i, j) {
            (0, 0) => k,
            (1, 0) => 1.0,
            _ => 0.0,
        });
        Ok(StateSpace::gain(d).with_names(
            Vec::<String>::new(),
            vec![ZETA_C.to_string(), ZETA_C_DOT.into(), ZETA_C_DDOT.into()],
            vec![HINGE_MOMENT.to_string(), FIN_ROOT_ANGLE.into()],
        )?)
    }
}

/// The three topologies of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Topology {
    /// Rigid fin, steady aerodynamics, fin inertia in J_total@motor; forward path FWTF1.
    Rigid,
    /// Aeroelastic fin, transmission output fed back; forward path FWTF2.
    Aem1,
    /// Aeroelastic fin, fin-root angle fed back; forward path FWTF3.
    Aem2,
}

impl Topology {
    /// The paper's name of the loop: `rigid fin`, `AEM1`, `AEM2` (for outputs; the model file
    /// and JSON spell it `rigid`, `aem1`, `aem2`).
    pub fn label(self) -> &'static str {
        match self {
            Self::Rigid => "rigid fin",
            Self::Aem1 => "AEM1",
            Self::Aem2 => "AEM2",
        }
    }

    /// The paper's name of the forward-path transfer function (`"FWTF1"`…).
    pub fn forward_path_name(self) -> &'static str {
        match self {
            Topology::Rigid => "FWTF1",
            Topology::Aem1 => "FWTF2",
            Topology::Aem2 => "FWTF3",
        }
    }

    /// The topology whose forward path is `fwtf1`, `fwtf2` or `fwtf3` (case-insensitive).
    pub fn from_forward_path_name(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "fwtf1" => Some(Topology::Rigid),
            "fwtf2" => Some(Topology::Aem1),
            "fwtf3" => Some(Topology::Aem2),
            _ => None,
        }
    }

    /// The topology named `rigid`, `aem1` or `aem2` (case-insensitive).
    pub fn from_name(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "rigid" => Some(Topology::Rigid),
            "aem1" => Some(Topology::Aem1),
            "aem2" => Some(Topology::Aem2),
            _ => None,
        }
    }

    /// The output the controller feeds back.
    pub fn fed_back_signal(self) -> &'static str {
        match self {
            Topology::Rigid | Topology::Aem1 => "transmission_output",
            Topology::Aem2 => FIN_ROOT_ANGLE,
        }
    }
}

/// The fin model a topology closes the actuator around.
#[derive(Debug, Clone, Copy)]
pub enum FinModel<'a> {
    /// Rigid fin with steady aerodynamics.
    Rigid(RigidFin),
    /// The aeroelastic state space (inputs ζ_c, ζ̇_c, ζ̈_c; outputs `hinge_moment`,
    /// `fin_root_angle`, …).
    Aeroelastic(&'a StateSpace),
}

/// A topology built: its closed loop and forward path.
#[derive(Debug, Clone)]
pub struct ActuatorLoop {
    /// Which topology.
    pub topology: Topology,
    /// Closed loop from `theta_com` \[rad\] to `current` \[A\], `voltage` \[V\] (filtered PD only),
    /// `motor_speed` \[rad/s\], `motor_angle` \[rad\], `transmission_output` \[rad\],
    /// `fin_root_angle` \[rad\], `hinge_moment` [N·m] and the other outputs of the fin model.
    pub closed_loop: StateSpace,
    /// Forward path (loop transfer) from `position_error` \[rad\] to the fed-back angle \[rad\],
    /// hinge-moment loop closed, position loop open.
    pub forward_path: StateSpace,
}

impl ActuatorLoop {
    /// Closed-loop poles [1/s] (eigenvalues of the closed-loop A).
    pub fn closed_loop_poles(&self) -> Result<Vec<c64>> {
        Ok(asefin_statespace::poles(&self.closed_loop)?)
    }

    /// Largest real part of the closed-loop poles [1/s] (−∞ without states).
    pub fn max_pole_real_part(&self) -> Result<f64> {
        Ok(self
            .closed_loop_poles()?
            .iter()
            .map(|p| p.re)
            .fold(f64::NEG_INFINITY, f64::max))
    }

    /// Closed-loop transfer function from `theta_com` to `output` (coefficients highest
    /// power first, monic denominator of degree n = number of states, no cancellation).
    pub fn closed_loop_transfer_function(&self, output: &str) -> Result<TransferFunction> {
        let i = lti::input_index(&self.closed_loop, "closed loop", THETA_COM)?;
        let o = lti::output_index(&self.closed_loop, "closed loop", output)?;
        Ok(TransferFunction::from_state_space(&self.closed_loop, i, o)?)
    }

    /// Forward-path transfer function (FWTF1/2/3), coefficients highest power first.
    pub fn forward_path_transfer_function(&self) -> Result<TransferFunction> {
        Ok(TransferFunction::from_state_space(
            &self.forward_path,
            0,
            0,
        )?)
    }

    /// Forward-path frequency response G(iω) at `omegas` \[rad/s\].
    pub fn forward_path_frequency_response(&self, omegas: &[f64]) -> Result<Vec<c64>> {
        Ok(FrequencyResponse::new(&self.forward_path)?.eval_channel_many(omegas, 0, 0)?)
    }
}

fn require_signals(aero: &StateSpace) -> Result<()> {
    for name in [ZETA_C, ZETA_C_DOT, ZETA_C_DDOT] {
        lti::input_index(aero, "aeroelastic fin", name)?;
    }
    for name in [HINGE_MOMENT, FIN_ROOT_ANGLE] {
        lti::output_index(aero, "aeroelastic fin", name)?;
    }
    Ok(())
}

/// The fin's state space (the aeroelastic one borrowed, not copied) and the inertia at the
/// motor the drive carries.
fn fin_and_inertia<'a>(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'a>,
) -> Result<(std::borrow::Cow<'a, StateSpace>, f64)> {
    use std::borrow::Cow;
    params.validate()?;
    match (topology, fin) {
        (Topology::Rigid, FinModel::Rigid(rigid)) => Ok((
            Cow::Owned(rigid.state_space()?),
            params.total_inertia_at_motor(rigid.hinge_inertia),
        )),
        (Topology::Aem1 | Topology::Aem2, FinModel::Aeroelastic(aero)) => {
            require_signals(aero)?;
            Ok((Cow::Borrowed(aero), params.coupled_motor_inertia()))
        }
        _ => Err(ActuatorError::Unsupported {
            what: format!("this fin model for topology {topology:?}"),
            expected: "a rigid fin for `rigid`, an aeroelastic state space for `aem1`/`aem2`"
                .into(),
        }),
    }
}

fn ill_posed(what: String) -> impl FnOnce(StateSpaceError) -> ActuatorError {
    move |err: StateSpaceError| match err {
        StateSpaceError::IllPosedLoop { .. } => ActuatorError::IllPosedLoop {
            what,
            detail: err.to_string(),
        },
        other => ActuatorError::StateSpace(other),
    }
}

/// The outputs every topology model offers, in order: `current`, (`voltage` when the
/// drive has it), `motor_speed`, `motor_angle`, `transmission_output`, `fin_root_angle`,
/// `hinge_moment`, then every other output of the fin model.
fn standard_outputs<'a>(drive: &StateSpace, fin: &'a StateSpace) -> Vec<&'a str> {
    let mut outputs: Vec<&str> = vec!["current"];
    if drive.output_index("voltage").is_some() {
        outputs.push("voltage");
    }
    outputs.extend([
        "motor_speed",
        "motor_angle",
        "transmission_output",
        FIN_ROOT_ANGLE,
        HINGE_MOMENT,
    ]);
    for name in &fin.output_names {
        if name != HINGE_MOMENT && name != FIN_ROOT_ANGLE {
            outputs.push(name.as_str());
        }
    }
    outputs
}

/// Stage 1 of the module docs: `drive` (inputs [`drive_input`, `hinge_moment`]) and the fin
/// with the hinge-moment loop closed; inputs `drive_input` then `extra_inputs` (wired by
/// `extra_wires` or by name), outputs `outputs`.
fn hinge_moment_loop(
    drive: &StateSpace,
    fin: &StateSpace,
    drive_input: &str,
    extra: &ExtraInputs<'_>,
    outputs: &[&str],
    what: &str,
) -> Result<StateSpace> {
    // The fin's `hinge_moment` output drives the drive's `hinge_moment` input by name; the
    // fin's ζ_c inputs are wired from the transmission output explicitly.
    let mut wires = vec![
        Connection::new("transmission_output", ZETA_C),
        Connection::new("transmission_output_rate", ZETA_C_DOT),
        Connection::new("transmission_output_acceleration", ZETA_C_DDOT),
    ];
    wires.extend(extra.wires.iter().cloned());
    let mut inputs = vec![drive_input];
    inputs.extend(extra.inputs.iter().copied());
    connect(&[drive, fin], &wires, &inputs, outputs)
        .map_err(ill_posed(format!("{what} hinge-moment loop")))
}

/// Extra external inputs of a topology (after `theta_com`) and the wires that distribute
/// them, e.g. a torque pair across the hinge shaft or a torque at the motor for the
/// nonlinear elements of asefin-sim. An input named like a fin or drive input drives it by
/// name; the wires add scaled copies elsewhere.
#[derive(Debug, Clone, Copy, Default)]
pub struct ExtraInputs<'a> {
    /// Names of the extra inputs.
    pub inputs: &'a [&'a str],
    /// Connections from them to block inputs (gain applied).
    pub wires: &'a [Connection],
}

/// Builds `topology` for the actuator `params` around `fin`: the closed loop from θ_com and
/// the forward path from the position error.
///
/// # Errors
/// Invalid parameters; a rigid topology with an aeroelastic fin model or vice versa; an
/// aeroelastic system without the required signals; an ill-posed algebraic loop.
pub fn build_topology(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'_>,
) -> Result<ActuatorLoop> {
    build_topology_with(params, topology, fin, &ExtraInputs::default())
}

/// [`build_topology`] with extra external inputs: the closed loop has inputs `theta_com` then
/// `extra.inputs`; the forward path keeps `position_error` only.
///
/// # Errors
/// As [`build_topology`]; an extra input or wire naming no signal.
pub fn build_topology_with(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'_>,
    extra: &ExtraInputs<'_>,
) -> Result<ActuatorLoop> {
    let (fin_ss, inertia) = fin_and_inertia(params, topology, fin)?;
    let drive = params.drive_state_space(inertia)?;
    let fed_back = topology.fed_back_signal();
    let outputs = standard_outputs(&drive, &fin_ss);
    // Stage 1 (the paper's Figure 3 with the PD in front): the position error is the input.
    let open_loop = hinge_moment_loop(
        &drive,
        &fin_ss,
        POSITION_ERROR,
        extra,
        &outputs,
        &topology_what(topology),
    )?;
    let mut fp_inputs = vec![POSITION_ERROR];
    fp_inputs.extend(extra.inputs.iter().copied());
    let fp = connect(&[&open_loop], &[], &fp_inputs, &[fed_back])?;
    let forward_path = StateSpace::new(
        fp.a.clone(),
        Mat::from_fn(fp.nstates(), 1, |i, _| fp.b[(i, 0)]),
        fp.c.clone(),
        Mat::from_fn(1, 1, |_, _| fp.d[(0, 0)]),
    )?
    .with_names(
        fp.state_names.clone(),
        vec![POSITION_ERROR.to_string()],
        fp.output_names.clone(),
    )?;
    let closed_loop = position_loop(&open_loop, topology, extra.inputs, &outputs)?;
    Ok(ActuatorLoop {
        topology,
        closed_loop,
        forward_path,
    })
}

/// The closed-loop poles of `topology` [1/s] (those of [`build_topology`]'s closed loop, sorted
/// as [`asefin_statespace::poles`]), without the forward path and with the fed-back angle as
/// the only output: the stability of a flight point in a sweep, at a fraction of the cost of
/// building the whole loop.
///
/// # Errors
/// As [`build_topology`]; an eigenvalue iteration that does not converge.
pub fn closed_loop_poles(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'_>,
) -> Result<Vec<c64>> {
    Ok(asefin_statespace::poles(&closed_loop_only(
        params, topology, fin,
    )?)?)
}

/// The state matrix of [`build_topology`]'s closed loop (the same states in the same order),
/// built as [`closed_loop_poles`] builds it: what a flutter scan of the closed loop solves at
/// each velocity.
///
/// # Errors
/// As [`build_topology`].
pub fn closed_loop_matrix(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'_>,
) -> Result<Mat<f64>> {
    Ok(closed_loop_only(params, topology, fin)?.a)
}

/// The closed loop without the forward path, the fed-back angle its only output.
fn closed_loop_only(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'_>,
) -> Result<StateSpace> {
    let (fin_ss, inertia) = fin_and_inertia(params, topology, fin)?;
    let drive = params.drive_state_space(inertia)?;
    let fed_back = [topology.fed_back_signal()];
    let open_loop = hinge_moment_loop(
        &drive,
        &fin_ss,
        POSITION_ERROR,
        &ExtraInputs::default(),
        &fed_back,
        &topology_what(topology),
    )?;
    position_loop(&open_loop, topology, &[], &fed_back)
}

fn topology_what(topology: Topology) -> String {
    format!("{topology:?} topology")
}

/// Stage 2 (the paper's Figures 4, 5): the position loop e = θ_com − θ_fb closed around
/// `open_loop`; inputs `theta_com` then `extra_inputs`, outputs `outputs`.
fn position_loop(
    open_loop: &StateSpace,
    topology: Topology,
    extra_inputs: &[&str],
    outputs: &[&str],
) -> Result<StateSpace> {
    let wires = [
        Connection::new(THETA_COM, POSITION_ERROR),
        Connection::with_gain(topology.fed_back_signal(), POSITION_ERROR, -1.0),
    ];
    let mut cl_inputs = vec![THETA_COM];
    cl_inputs.extend(extra_inputs.iter().copied());
    connect(&[open_loop], &wires, &cl_inputs, outputs).map_err(ill_posed(format!(
        "{} position loop",
        topology_what(topology)
    )))
}

/// Name of the command-rate input θ̇_com \[rad/s\] of [`power_limited_plant`] (ideal PD only).
pub const THETA_COM_RATE: &str = "theta_com_rate";
/// Name of the applied-voltage input V \[V\] of [`power_limited_plant`].
pub const VOLTAGE: &str = "voltage";
/// Name of the PD's demanded-voltage output V_d \[V\] of [`power_limited_plant`].
pub const VOLTAGE_DEMAND: &str = "voltage_demand";

/// The loop of `topology` opened at the drive voltage, for the power-limited simulation
/// (asefin-sim's `PowerLimitedLoop`): the limiter sits between the PD's demand and the motor.
///
/// Inputs `theta_com` \[rad\], `theta_com_rate` \[rad/s\] (ideal PD only: V_d = K_P e + K_D ė
/// with ė = θ̇_com − θ̇_fb) and `voltage` \[V\] (the applied voltage); outputs `voltage_demand`
/// V_d \[V\] followed by the outputs of [`ActuatorLoop::closed_loop`] (without `voltage`); the
/// armature current is the state `current`. With `voltage` = `voltage_demand` it is the
/// closed loop of [`build_topology`].
///
/// θ̇_fb for the ideal PD is the exact derivative of the fed-back output y = C x of the
/// hinge-moment loop, ẏ = C A x + C B V (the fed-back angle has no feedthrough).
pub fn power_limited_plant(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'_>,
) -> Result<StateSpace> {
    power_limited_plant_with(params, topology, fin, &ExtraInputs::default())
}

/// [`power_limited_plant`] with extra external inputs (after `voltage`), e.g. the shaft and
/// motor torques of asefin-sim's nonlinear elements; wired as in [`build_topology_with`].
/// With the ideal PD, ẏ_fb must not depend on them directly (C B = 0 for every input).
///
/// # Errors
/// As [`power_limited_plant`]; an extra input or wire naming no signal.
pub fn power_limited_plant_with(
    params: &ActuatorParameters,
    topology: Topology,
    fin: FinModel<'_>,
    extra: &ExtraInputs<'_>,
) -> Result<StateSpace> {
    let (fin_ss, inertia) = fin_and_inertia(params, topology, fin)?;
    let drive = params.motor_drive_state_space(inertia)?;
    let fed_back = topology.fed_back_signal();
    let what = format!("{topology:?} power-limited plant");
    let outputs = standard_outputs(&drive, &fin_ss);
    let plant = hinge_moment_loop(&drive, &fin_ss, VOLTAGE, extra, &outputs, &what)?;
    let c = &params.controller;
    let iy = lti::output_index(&plant, &what, fed_back)?;
    let mut ext_outputs: Vec<&str> = vec![VOLTAGE_DEMAND];
    ext_outputs.extend(outputs.iter().copied());
    match c.derivative_time_constant() {
        None => {
            if plant.d[(iy, 0)] != 0.0 {
                return Err(ActuatorError::InvalidParameter {
                    name: format!("feedthrough of {fed_back} from the voltage"),
                    value: plant.d[(iy, 0)],
                    expected: "0 (the ideal PD differentiates the fed-back angle)".into(),
                });
            }
            // Append ẏ_fb = C A x + C B V as the output `fed_back_rate`.
            let n = plant.nstates();
            let p = plant.noutputs();
            let cy = Mat::from_fn(1, n, |_, j| plant.c[(iy, j)]);
            let ca = &cy * &plant.a;
            let mut cb = &cy * &plant.b;
            // The fed-back angle is at least two integrations away from the voltage, so
            // C·B = 0 in exact arithmetic; what the interconnection leaves is rounding. Zero it
            // when it is negligible against |C|·|B|, refuse it otherwise.
            let m = plant.ninputs();
            for k in 0..m {
                let scale = (0..n).map(|j| cy[(0, j)].abs()).sum::<f64>()
                    * (0..n).map(|i| plant.b[(i, k)].abs()).fold(0.0, f64::max);
                if cb[(0, k)].abs() <= 1e-12 * scale {
                    cb[(0, k)] = 0.0;
                } else {
                    return Err(ActuatorError::InvalidParameter {
                        name: format!(
                            "rate of {fed_back} from the input {} (C·B)",
                            plant.input_names[k]
                        ),
                        value: cb[(0, k)],
                        expected: "0 (the ideal PD differentiates the fed-back angle)".into(),
                    });
                }
            }
            let c_aug = Mat::from_fn(
                p + 1,
                n,
                |i, j| if i < p { plant.c[(i, j)] } else { ca[(0, j)] },
            );
            let d_aug = Mat::from_fn(
                p + 1,
                m,
                |i, k| if i < p { plant.d[(i, k)] } else { cb[(0, k)] },
            );
            let mut out_names = plant.output_names.clone();
            out_names.push("fed_back_rate".into());
            let aug = StateSpace::new(plant.a.clone(), plant.b.clone(), c_aug, d_aug)?.with_names(
                plant.state_names.clone(),
                plant.input_names.clone(),
                out_names,
            )?;
            // V_d = K_P θ_com + K_D θ̇_com − K_P y_fb − K_D ẏ_fb
            let gain = StateSpace::gain(Mat::from_fn(1, 4, |_, j| {
                [c.kp(), c.kd(), -c.kp(), -c.kd()][j]
            }))
            .with_names(
                Vec::<String>::new(),
                vec![
                    "pd_command".to_string(),
                    "pd_command_rate".into(),
                    "pd_feedback".into(),
                    "pd_feedback_rate".into(),
                ],
                vec![VOLTAGE_DEMAND.to_string()],
            )?;
            let wires = [
                Connection::new(THETA_COM, "pd_command"),
                Connection::new(THETA_COM_RATE, "pd_command_rate"),
                Connection::new(fed_back, "pd_feedback"),
                Connection::new("fed_back_rate", "pd_feedback_rate"),
            ];
            let mut inputs = vec![THETA_COM, THETA_COM_RATE, VOLTAGE];
            inputs.extend(extra.inputs.iter().copied());
            Ok(connect(&[&aug, &gain], &wires, &inputs, &ext_outputs)?)
        }
        Some(_) => {
            let pd = c.state_space()?;
            let pd = pd.clone().with_names(
                pd.state_names.clone(),
                pd.input_names.clone(),
                vec![VOLTAGE_DEMAND.to_string()],
            )?;
            let wires = [
                Connection::new(THETA_COM, POSITION_ERROR),
                Connection::with_gain(fed_back, POSITION_ERROR, -1.0),
            ];
            let mut inputs = vec![THETA_COM, VOLTAGE];
            inputs.extend(extra.inputs.iter().copied());
            Ok(connect(&[&plant, &pd], &wires, &inputs, &ext_outputs)?)
        }
    }
}

/// The rigid-fin steady-aerodynamics topology (FWTF1), the PD design model.
pub fn rigid(params: &ActuatorParameters, fin: &RigidFin) -> Result<ActuatorLoop> {
    build_topology(params, Topology::Rigid, FinModel::Rigid(*fin))
}

/// AEM1: aeroelastic fin, transmission output θ_m/N fed back (FWTF2).
pub fn aem1(params: &ActuatorParameters, aeroelastic: &StateSpace) -> Result<ActuatorLoop> {
    build_topology(params, Topology::Aem1, FinModel::Aeroelastic(aeroelastic))
}

/// AEM2: aeroelastic fin, fin-root angle fed back (FWTF3).
pub fn aem2(params: &ActuatorParameters, aeroelastic: &StateSpace) -> Result<ActuatorLoop> {
    build_topology(params, Topology::Aem2, FinModel::Aeroelastic(aeroelastic))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Names round-trip: rigid/aem1/aem2 ↔ FWTF1/2/3 (the paper's naming).
    #[test]
    fn topology_names() {
        for (name, fw, t) in [
            ("rigid", "fwtf1", Topology::Rigid),
            ("AEM1", "FWTF2", Topology::Aem1),
            ("aem2", "fwtf3", Topology::Aem2),
        ] {
            assert_eq!(Topology::from_name(name), Some(t));
            assert_eq!(Topology::from_forward_path_name(fw), Some(t));
            assert_eq!(
                t.forward_path_name().to_ascii_lowercase(),
                fw.to_ascii_lowercase()
            );
        }
        assert_eq!(Topology::from_name("aem3"), None);
        assert_eq!(serde_json::to_string(&Topology::Aem1).unwrap(), "\"aem1\"");
    }

    /// A rigid-fin model with an aeroelastic topology (and vice versa) is refused.
    #[test]
    fn mismatched_fin_model_is_refused() {
        let p = ActuatorParameters::catalogue_example();
        let fin = RigidFin::in_vacuum(2e-4);
        assert!(build_topology(&p, Topology::Aem1, FinModel::Rigid(fin)).is_err());
        let aero = fin.state_space().unwrap();
        assert!(build_topology(&p, Topology::Rigid, FinModel::Aeroelastic(&aero)).is_err());
        assert!(
            RigidFin {
                hinge_inertia: -1.0,
                steady_hinge_stiffness: 0.0
            }
            .validate()
            .is_err()
        );
    }
}

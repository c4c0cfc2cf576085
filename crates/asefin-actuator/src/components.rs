//! The servo-actuator components of the paper's Figure 1 and eqs (19)–(23): DC motor,
//! transmission, PD controller, and the power limits of the nonlinear simulation
//! ([`PowerLimits`], asefin-sim's type, re-exported).
//!
//! Each component is plain public parameters (what the nonlinear simulator integrates) and,
//! where it is dynamic, an LTI [`StateSpace`] with named signals:
//!
//! | component | state space | inputs → outputs |
//! |---|---|---|
//! | [`DcMotor`] | [`DcMotor::state_space`] | `voltage` \[V\], `load_torque_at_motor` [N·m] → `current` \[A\], `motor_angle` \[rad\], `motor_speed` \[rad/s\], `motor_acceleration` [rad/s²] |
//! | [`DcMotor`] + ideal PD | [`DcMotor::state_space_with_ideal_pd`] | `position_error` \[rad\], `load_torque_at_motor` → same |
//! | [`Transmission`] | [`Transmission::state_space`] | motor angle/speed/acceleration, `hinge_moment` [N·m] → `transmission_output` \[rad\] and its rates, `load_torque_at_motor` |
//! | [`PdController`] (filtered) | [`PdController::state_space`] | `position_error` \[rad\] → `voltage` \[V\] |
//! | PD + motor + transmission | [`ActuatorParameters::drive_state_space`] | `position_error`, `hinge_moment` [N·m at the fin] → `current`, (`voltage`), `motor_angle`, `motor_speed`, `transmission_output` \[rad\] and its rates |
//!
//! Motor (armature and rotor, sign: load torque positive along positive rotation):
//! L di/dt = V − R i − K_b ω_m,  J_m ω̇_m = K_t i − c ω_m + T_load@motor.
//!
//! Transmission (eqs 19–21, efficiency applied as the paper does — dividing the fin-side
//! inertia and hinge moment by η on their way to the motor):
//! θ_m = N θ_fin, J_total@motor = J_rotor + J_gear@motor + J_fin/(N² η),
//! T_hinge@motor = T_hinge@fin/(N η).

use crate::{ActuatorError, Result};
use asefin_core::{Mat, StateSpace};
/// The drive's power limits: asefin-sim's type (the simulator that enforces them owns it).
pub use asefin_sim::PowerLimits;
use asefin_statespace::connect;
use serde::{Deserialize, Serialize};

fn positive(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ActuatorError::InvalidParameter {
            name: name.into(),
            value,
            expected: "a finite value > 0".into(),
        })
    }
}

fn non_negative(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ActuatorError::InvalidParameter {
            name: name.into(),
            value,
            expected: "a finite value >= 0".into(),
        })
    }
}

fn finite(name: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ActuatorError::InvalidParameter {
            name: name.into(),
            value,
            expected: "a finite value".into(),
        })
    }
}

fn named(
    sys: StateSpace,
    states: &[&str],
    inputs: &[&str],
    outputs: &[&str],
) -> Result<StateSpace> {
    Ok(sys.with_names(
        states.iter().copied(),
        inputs.iter().copied(),
        outputs.iter().copied(),
    )?)
}

/// Brushed DC motor, the catalogue parameters of the paper's "Control System Model".
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DcMotor {
    /// Armature resistance R \[Ω\].
    pub resistance: f64,
    /// Armature inductance L \[H\].
    pub inductance: f64,
    /// Torque constant K_t [N·m/A].
    pub torque_constant: f64,
    /// Back-EMF constant K_b [V·s/rad].
    pub back_emf_constant: f64,
    /// Rotor inertia J_rotor [kg·m²].
    pub rotor_inertia: f64,
    /// Viscous damping coefficient c at the motor shaft [N·m·s/rad].
    pub viscous_damping: f64,
}

impl DcMotor {
    /// Checks R, L, K_t, K_b, J_rotor > 0 and c ≥ 0.
    pub fn validate(&self) -> Result<()> {
        positive("motor.resistance [ohm]", self.resistance)?;
        positive("motor.inductance [H]", self.inductance)?;
        positive("motor.torque_constant [N.m/A]", self.torque_constant)?;
        positive("motor.back_emf_constant [V.s/rad]", self.back_emf_constant)?;
        positive("motor.rotor_inertia [kg.m2]", self.rotor_inertia)?;
        non_negative("motor.viscous_damping [N.m.s/rad]", self.viscous_damping)
    }

    fn matrices(&self, inertia: f64) -> (Mat<f64>, Mat<f64>, Mat<f64>, Mat<f64>) {
        let (r, l, kt, kb, c, j) = (
            self.resistance,
            self.inductance,
            self.torque_constant,
            self.back_emf_constant,
            self.viscous_damping,
            inertia,
        );
        // states [current, motor_angle, motor_speed]
        let a = Mat::from_fn(3, 3, |i, k| {
            [
                [-r / l, 0.0, -kb / l],
                [0.0, 0.0, 1.0],
                [kt / j, 0.0, -c / j],
            ][i][k]
        });
        let b = Mat::from_fn(3, 2, |i, k| {
            [[1.0 / l, 0.0], [0.0, 0.0], [0.0, 1.0 / j]][i][k]
        });
        let cm = Mat::from_fn(4, 3, |i, k| {
            [
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
                [kt / j, 0.0, -c / j],
            ][i][k]
        });
        let d = Mat::from_fn(4, 2, |i, k| if i == 3 && k == 1 { 1.0 / j } else { 0.0 });
        (a, b, cm, d)
    }

    /// The motor with shaft inertia `inertia` J_m [kg·m²] (J_total@motor of eq 20 in the
    /// rigid-fin model, J_rotor + J_gear@motor in the coupled topologies):
    /// L di/dt = V − R i − K_b ω_m, J_m ω̇_m = K_t i − c ω_m + T_load@motor.
    ///
    /// States `current` \[A\], `motor_angle` \[rad\], `motor_speed` \[rad/s\]; inputs `voltage` \[V\],
    /// `load_torque_at_motor` [N·m]; outputs `current`, `motor_angle`, `motor_speed`,
    /// `motor_acceleration` [rad/s²] (the last has feedthrough 1/J_m from the load torque).
    pub fn state_space(&self, inertia: f64) -> Result<StateSpace> {
        self.validate()?;
        positive("motor shaft inertia [kg.m2]", inertia)?;
        let (a, b, c, d) = self.matrices(inertia);
        named(
            StateSpace::new(a, b, c, d)?,
            &["current", "motor_angle", "motor_speed"],
            &["voltage", "load_torque_at_motor"],
            &[
                "current",
                "motor_angle",
                "motor_speed",
                "motor_acceleration",
            ],
        )
    }

    /// The motor driven by an ideal PD controller V = K_P e + K_D ė (eq 23), realized exactly
    /// by structure: the armature (L s + R) absorbs the derivative, so
    /// i = ((K_P + K_D s) e − K_b ω_m)/(L s + R) is proper. With the state
    /// x = i − (K_D/L) e: ẋ = −(R/L) x + (K_P − R K_D/L)/L · e − (K_b/L) ω_m,
    /// i = x + (K_D/L) e.
    ///
    /// Inputs `position_error` \[rad\], `load_torque_at_motor` [N·m]; outputs as
    /// [`DcMotor::state_space`] (no `voltage` output: it contains K_D·ė, an impulse for a step
    /// command). The gains are `controller`'s (its derivative filter is not used: this is the
    /// ideal PD).
    pub fn state_space_with_ideal_pd(
        &self,
        inertia: f64,
        controller: &PdController,
    ) -> Result<StateSpace> {
        self.validate()?;
        positive("motor shaft inertia [kg.m2]", inertia)?;
        let (kp, kd) = (controller.kp, controller.kd);
        let (r, l, kt) = (self.resistance, self.inductance, self.torque_constant);
        let (a, mut b, c, mut d) = self.matrices(inertia);
        // Column 0 of B/D now multiplies the error e instead of the voltage.
        b[(0, 0)] = (kp - r * kd / l) / l;
        b[(2, 0)] = kt / inertia * kd / l;
        d[(0, 0)] = kd / l;
        d[(3, 0)] = kt / inertia * kd / l;
        named(
            StateSpace::new(a, b, c, d)?,
            &[
                "current_minus_kd_error_over_inductance",
                "motor_angle",
                "motor_speed",
            ],
            &["position_error", "load_torque_at_motor"],
            &[
                "current",
                "motor_angle",
                "motor_speed",
                "motor_acceleration",
            ],
        )
    }

    /// Stall torque at voltage `voltage` \[V\]: K_t V / R [N·m].
    pub fn stall_torque(&self, voltage: f64) -> f64 {
        self.torque_constant * voltage / self.resistance
    }

    /// Steady motor speed at voltage `voltage` \[V\] against the load torque `torque` [N·m] at
    /// the shaft, from the steady state of the motor model (di/dt = ω̇ = 0):
    /// K_t i = T + c ω_m, V = R i + K_b ω_m ⇒ ω_m = (K_t V − R T)/(K_t K_b + R c) \[rad/s\]
    /// (= (V − R T/K_t)/K_b when c = 0).
    pub fn steady_speed(&self, voltage: f64, torque: f64) -> f64 {
        let (r, kt, kb, c) = (
            self.resistance,
            self.torque_constant,
            self.back_emf_constant,
            self.viscous_damping,
        );
        (kt * voltage - r * torque) / (kt * kb + r * c)
    }

    /// Steady current at shaft speed `speed` \[rad/s\] against load torque `torque` [N·m]:
    /// i = (T + c ω_m)/K_t \[A\].
    pub fn steady_current(&self, speed: f64, torque: f64) -> f64 {
        (torque + self.viscous_damping * speed) / self.torque_constant
    }
}

/// Combined transmission (gearbox and linkage), eqs (19)–(21).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Transmission {
    /// Combined speed-reduction ratio N_tr = θ_m/θ_fin [-] (eq 19).
    pub gear_ratio: f64,
    /// Combined efficiency η_tr ∈ (0, 1] [-].
    pub efficiency: f64,
    /// Gear inertia reflected to the motor shaft J_gear@motor [kg·m²].
    pub gear_inertia: f64,
}

impl Transmission {
    /// Checks N > 0, η ∈ (0, 1], J_gear ≥ 0.
    pub fn validate(&self) -> Result<()> {
        positive("transmission.gear_ratio [-]", self.gear_ratio)?;
        if !(self.efficiency.is_finite() && self.efficiency > 0.0 && self.efficiency <= 1.0) {
            return Err(ActuatorError::InvalidParameter {
                name: "transmission.efficiency [-]".into(),
                value: self.efficiency,
                expected: "a value in (0, 1]".into(),
            });
        }
        non_negative("transmission.gear_inertia [kg.m2]", self.gear_inertia)
    }

    /// Motor angle θ_m = N θ_fin \[rad\] (eq 19) for the fin (transmission-output) angle `fin_angle` \[rad\].
    pub fn motor_angle(&self, fin_angle: f64) -> f64 {
        self.gear_ratio * fin_angle
    }

    /// Fin inertia reflected to the motor, J_fin/(N² η) [kg·m²] (last term of eq 20).
    pub fn reflected_inertia(&self, fin_inertia: f64) -> f64 {
        fin_inertia / (self.gear_ratio * self.gear_ratio * self.efficiency)
    }

    /// Hinge moment reflected to the motor, T_hinge@motor = T_hinge@fin/(N η) [N·m] (eq 21).
    pub fn hinge_moment_at_motor(&self, hinge_moment_at_fin: f64) -> f64 {
        hinge_moment_at_fin / (self.gear_ratio * self.efficiency)
    }

    /// Largest torque at the fin for a motor torque `motor_torque` [N·m]: N η T_m [N·m]
    /// (eq 21 inverted).
    pub fn fin_torque(&self, motor_torque: f64) -> f64 {
        motor_torque * self.gear_ratio * self.efficiency
    }

    /// The static kinematic and torque relations as a gain block: inputs `motor_angle`,
    /// `motor_speed`, `motor_acceleration`, `hinge_moment` [N·m at the fin]; outputs
    /// `transmission_output` = θ_m/N \[rad\], `transmission_output_rate` \[rad/s\],
    /// `transmission_output_acceleration` [rad/s²], `load_torque_at_motor` = T/(N η) [N·m].
    pub fn state_space(&self) -> Result<StateSpace> {
        self.validate()?;
        let inv_n = 1.0 / self.gear_ratio;
        let torque = 1.0 / (self.gear_ratio * self.efficiency);
        let d = Mat::from_fn(4, 4, |i, k| match (i, k) {
            (3, 3) => torque,
            (i, k) if i == k => inv_n,
            _ => 0.0,
        });
        named(
            StateSpace::gain(d),
            &[],
            &[
                "motor_angle",
                "motor_speed",
                "motor_acceleration",
                "hinge_moment",
            ],
            &[
                "transmission_output",
                "transmission_output_rate",
                "transmission_output_acceleration",
                "load_torque_at_motor",
            ],
        )
    }
}

/// PD controller G_PD = K_P + K_D s (eq 23), acting on the position error e = θ_com − θ_fb
/// \[rad\] and commanding the motor voltage \[V\].
///
/// Realization: with `derivative_time_constant` τ = Some(τ), G = K_P + K_D s/(τ s + 1)
/// with one state x_f: ẋ_f = (e − x_f)/τ, V = K_P e + (K_D/τ)(e − x_f). With `None`, the
/// ideal PD of the paper (improper alone) is realized exactly together with the armature
/// ([`DcMotor::state_space_with_ideal_pd`]).
///
/// Checked once, when it is made ([`PdController::new`], and deserialization through it): a
/// controller is valid by construction, and nothing downstream checks its gains again. Its
/// fields are the model file's `[controller]` keys (`kp`, `kd`, `derivative_time_constant`).
///
/// ```
/// use asefin_actuator::PdController;
/// let pd = PdController::new(1300.0, 10.0, Some(1.3e-3)).unwrap();
/// assert_eq!((pd.kp(), pd.kd(), pd.derivative_time_constant()), (1300.0, 10.0, Some(1.3e-3)));
/// let e = PdController::new(f64::NAN, 10.0, None).unwrap_err();
/// assert_eq!(asefin_actuator::file_key(&e), Some("kp"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PdGains", into = "PdGains")]
pub struct PdController {
    /// Proportional gain K_P [V/rad].
    kp: f64,
    /// Derivative gain K_D [V·s/rad].
    kd: f64,
    /// Derivative filter time constant τ \[s\]; `None` = ideal PD (the paper's eq 23).
    derivative_time_constant: Option<f64>,
}

/// The serialized form of [`PdController`] (the model file's `[controller]` keys), checked by
/// [`PdController::new`] when read.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PdGains {
    kp: f64,
    kd: f64,
    #[serde(default)]
    derivative_time_constant: Option<f64>,
}

impl TryFrom<PdGains> for PdController {
    type Error = ActuatorError;
    fn try_from(g: PdGains) -> Result<Self> {
        Self::new(g.kp, g.kd, g.derivative_time_constant)
    }
}

impl From<PdController> for PdGains {
    fn from(c: PdController) -> Self {
        Self {
            kp: c.kp,
            kd: c.kd,
            derivative_time_constant: c.derivative_time_constant,
        }
    }
}

impl PdController {
    /// The PD of gains `kp` [V/rad], `kd` [V·s/rad] and derivative filter
    /// `derivative_time_constant` \[s\] (`None` = ideal PD), checked: finite gains and τ > 0
    /// when given. (Gains that destabilize a loop are reported by the loop, not refused here.)
    ///
    /// # Errors
    /// [`ActuatorError::InvalidParameter`] naming `controller.kp`, `controller.kd` or
    /// `controller.derivative_time_constant` ([`crate::file_key`] gives the key).
    pub fn new(kp: f64, kd: f64, derivative_time_constant: Option<f64>) -> Result<Self> {
        finite("controller.kp [V/rad]", kp)?;
        finite("controller.kd [V.s/rad]", kd)?;
        if let Some(tau) = derivative_time_constant {
            positive("controller.derivative_time_constant [s]", tau)?;
        }
        Ok(Self {
            kp,
            kd,
            derivative_time_constant,
        })
    }

    /// Proportional gain K_P [V/rad].
    pub fn kp(&self) -> f64 {
        self.kp
    }

    /// Derivative gain K_D [V·s/rad].
    pub fn kd(&self) -> f64 {
        self.kd
    }

    /// Derivative filter time constant τ \[s\]; `None` = ideal PD.
    pub fn derivative_time_constant(&self) -> Option<f64> {
        self.derivative_time_constant
    }

    /// The same derivative filter with gains `kp` [V/rad] and `kd` [V·s/rad], checked.
    ///
    /// # Errors
    /// As [`PdController::new`].
    pub fn with_gains(&self, kp: f64, kd: f64) -> Result<Self> {
        Self::new(kp, kd, self.derivative_time_constant)
    }

    /// The same gains with the derivative filter `derivative_time_constant` \[s\], checked.
    ///
    /// # Errors
    /// As [`PdController::new`].
    pub fn with_derivative_time_constant(
        &self,
        derivative_time_constant: Option<f64>,
    ) -> Result<Self> {
        Self::new(self.kp, self.kd, derivative_time_constant)
    }

    /// The filtered PD as a state space: input `position_error` \[rad\], output `voltage` \[V\],
    /// state `derivative_filter_state` \[rad\].
    ///
    /// # Errors
    /// [`ActuatorError::Unsupported`] for the ideal PD (τ = None), which has no proper
    /// realization on its own.
    pub fn state_space(&self) -> Result<StateSpace> {
        let Some(tau) = self.derivative_time_constant else {
            return Err(ActuatorError::Unsupported {
                what: "a state space of the ideal PD alone (controller.derivative_time_constant absent)".into(),
                expected: "a time constant > 0 (the ideal PD alone is improper; use DcMotor::state_space_with_ideal_pd)"
                    .into(),
            });
        };
        let sys = StateSpace::new(
            Mat::from_fn(1, 1, |_, _| -1.0 / tau),
            Mat::from_fn(1, 1, |_, _| 1.0 / tau),
            Mat::from_fn(1, 1, |_, _| -self.kd / tau),
            Mat::from_fn(1, 1, |_, _| self.kp + self.kd / tau),
        )?;
        named(
            sys,
            &["derivative_filter_state"],
            &["position_error"],
            &["voltage"],
        )
    }
}

/// The power limits as the model file names them (asefin-sim checks them again, under its own
/// names, when it builds a power-limited loop).
pub(crate) fn check_limits(limits: &PowerLimits) -> Result<()> {
    positive("actuator.voltage_limit [V]", limits.voltage_limit)?;
    positive("actuator.current_limit [A]", limits.current_limit)?;
    match limits.current_loop_bandwidth {
        Some(w) => positive(
            "actuator.current_loop_bandwidth_hz [Hz]",
            w / (2.0 * std::f64::consts::PI),
        ),
        None => Ok(()),
    }
}

/// The whole servo actuator: motor, transmission, controller and power limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ActuatorParameters {
    /// The DC motor.
    pub motor: DcMotor,
    /// The transmission.
    pub transmission: Transmission,
    /// The PD controller.
    pub controller: PdController,
    /// The power limits (nonlinear simulation, torque–speed checks).
    pub limits: PowerLimits,
}

impl ActuatorParameters {
    /// Catalogue-like example: a 24 V brushed DC servo motor (R = 1 Ω, L = 0.3 mH,
    /// K_t = K_b = 0.04, J_rotor = 1·10⁻⁵ kg·m², c = 1·10⁻⁵ N·m·s/rad), a transmission with
    /// N = 50, η = 0.85, J_gear@motor = 2·10⁻⁶ kg·m², the paper's 24 V / 10 A limits, and the
    /// ideal-PD gains K_P = 178.9 V/rad, K_D = 0.6042 V·s/rad from [`crate::design::design_pd`]
    /// for a rigid fin with J_fin = 2·10⁻⁴ kg·m² and no aerodynamic stiffness (ζ = 0.8,
    /// settling target 30 ms, rounded to 4 digits); they meet Table 1 on the linear rigid
    /// model (settling ≈ 29.5 ms), and also with the 24 V / 10 A limits in asefin-sim's
    /// power-limited simulation (15° step settles in ≈ 43 ms, measured in this session).
    ///
    /// At 6 N·m on the fin: T_m = 6/(50·0.85) = 0.141 N·m, i ≈ 3.6 A, fin speed ≈ 583 °/s
    /// (N = 80 would give ≈ 388 °/s but a 54 ms power-limited 15° settling).
    pub fn catalogue_example() -> Self {
        Self {
            motor: DcMotor {
                resistance: 1.0,
                inductance: 0.3e-3,
                torque_constant: 0.04,
                back_emf_constant: 0.04,
                rotor_inertia: 1.0e-5,
                viscous_damping: 1.0e-5,
            },
            transmission: Transmission {
                gear_ratio: 50.0,
                efficiency: 0.85,
                gear_inertia: 2.0e-6,
            },
            controller: PdController {
                kp: CATALOGUE_KP,
                kd: CATALOGUE_KD,
                derivative_time_constant: None,
            },
            limits: PowerLimits {
                voltage_limit: 24.0,
                current_limit: 10.0,
                current_loop_bandwidth: None,
            },
        }
    }

    /// Validates every component (the controller is valid by construction).
    pub fn validate(&self) -> Result<()> {
        self.motor.validate()?;
        self.transmission.validate()?;
        check_limits(&self.limits)
    }

    /// Motor-shaft inertia of the coupled topologies, J_rotor + J_gear@motor [kg·m²] (the fin
    /// inertia arrives through the hinge moment's M_cc term).
    pub fn coupled_motor_inertia(&self) -> f64 {
        self.motor.rotor_inertia + self.transmission.gear_inertia
    }

    /// Largest torque at the fin, N η K_t min(V_lim/R, i_lim) [N·m]: the stall torque at the
    /// voltage limit, capped by the current limit (eq 21).
    pub fn stall_torque_at_fin(&self) -> f64 {
        let (m, lim) = (&self.motor, &self.limits);
        self.transmission.fin_torque(
            m.torque_constant * (lim.voltage_limit / m.resistance).min(lim.current_limit),
        )
    }

    /// J_total@motor = J_rotor + J_gear@motor + J_fin/(N² η) [kg·m²] (eq 20) for the fin hinge
    /// inertia `fin_inertia` [kg·m²].
    pub fn total_inertia_at_motor(&self, fin_inertia: f64) -> f64 {
        self.coupled_motor_inertia() + self.transmission.reflected_inertia(fin_inertia)
    }

    /// The forward electromechanical path with inertia `inertia` at the motor: the controller
    /// and motor blocks (error-driven), i.e. `position_error`, `load_torque_at_motor` →
    /// `current`, `motor_angle`, `motor_speed`, `motor_acceleration` (+ `voltage` for the
    /// filtered PD). Used by the topologies.
    pub(crate) fn controller_and_motor(&self, inertia: f64) -> Result<StateSpace> {
        self.validate()?;
        let c = &self.controller;
        match c.derivative_time_constant {
            None => self.motor.state_space_with_ideal_pd(inertia, c),
            Some(_) => {
                // The PD's `voltage` output drives the motor's `voltage` input by name.
                let pd = c.state_space()?;
                let motor = self.motor.state_space(inertia)?;
                Ok(connect(
                    &[&pd, &motor],
                    &[],
                    &["position_error", "load_torque_at_motor"],
                    &[
                        "current",
                        "motor_angle",
                        "motor_speed",
                        "motor_acceleration",
                        "voltage",
                    ],
                )?)
            }
        }
    }

    /// The drive: controller, motor and transmission (eqs 19, 21) as one block with shaft
    /// inertia `inertia` [kg·m²]. Inputs `position_error` \[rad\] and `hinge_moment`
    /// T_hinge@fin [N·m] (applied to the motor as T_hinge@fin/(N η), eq 21); outputs
    /// `current` \[A\], `voltage` \[V\] (filtered PD only), `motor_angle` \[rad\], `motor_speed`
    /// \[rad/s\], `transmission_output` θ_m/N \[rad\] (eq 19), `transmission_output_rate`
    /// \[rad/s\], `transmission_output_acceleration` [rad/s²].
    ///
    /// The transmission's static gains are folded in by scaling the load-torque column and
    /// appending the output rows (exactly [`Transmission::state_space`] in series), so that the
    /// hinge-moment loop closed later sees fin-side quantities only (the loop matrix then has
    /// entries of order 1/(J N² η), not 1/J).
    pub fn drive_state_space(&self, inertia: f64) -> Result<StateSpace> {
        let cm = self.controller_and_motor(inertia)?;
        self.fold_transmission(&cm, "position_error")
    }

    /// The voltage-driven drive (no controller): motor and transmission as one block, for the
    /// power-limited simulation. Inputs `voltage` \[V\] and `hinge_moment` [N·m at the fin];
    /// outputs as [`ActuatorParameters::drive_state_space`] without `voltage`.
    pub fn motor_drive_state_space(&self, inertia: f64) -> Result<StateSpace> {
        self.validate()?;
        let motor = self.motor.state_space(inertia)?;
        self.fold_transmission(&motor, "voltage")
    }

    /// Folds the transmission into `cm` (inputs [`first_input`, `load_torque_at_motor`]).
    fn fold_transmission(&self, cm: &StateSpace, first_input: &str) -> Result<StateSpace> {
        let (n, eta) = (self.transmission.gear_ratio, self.transmission.efficiency);
        let torque_scale = 1.0 / (n * eta);
        // input map [position_error, hinge_moment] → [position_error, load_torque_at_motor]
        let s_in = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => 1.0,
            (1, 1) => torque_scale,
            _ => 0.0,
        });
        let row = |name: &str| -> Result<usize> {
            cm.output_index(name)
                .ok_or_else(|| ActuatorError::MissingSignal {
                    system: "controller and motor".into(),
                    kind: "output".into(),
                    signal: name.into(),
                    available: cm.output_names.join(", "),
                })
        };
        let mut rows: Vec<(String, usize, f64)> = vec![("current".into(), row("current")?, 1.0)];
        if cm.output_index("voltage").is_some() {
            rows.push(("voltage".into(), row("voltage")?, 1.0));
        }
        for name in ["motor_angle", "motor_speed"] {
            rows.push((name.into(), row(name)?, 1.0));
        }
        rows.push(("transmission_output".into(), row("motor_angle")?, 1.0 / n));
        rows.push((
            "transmission_output_rate".into(),
            row("motor_speed")?,
            1.0 / n,
        ));
        rows.push((
            "transmission_output_acceleration".into(),
            row("motor_acceleration")?,
            1.0 / n,
        ));
        let b = &cm.b * &s_in;
        let d_in = &cm.d * &s_in;
        let c = Mat::from_fn(rows.len(), cm.nstates(), |i, j| {
            cm.c[(rows[i].1, j)] * rows[i].2
        });
        let d = Mat::from_fn(rows.len(), 2, |i, j| d_in[(rows[i].1, j)] * rows[i].2);
        let sys = StateSpace::new(cm.a.clone(), b, c, d)?;
        Ok(sys.with_names(
            cm.state_names.clone(),
            vec![first_input.to_string(), "hinge_moment".to_string()],
            rows.into_iter().map(|r| r.0).collect::<Vec<_>>(),
        )?)
    }
}

/// K_P [V/rad] of [`ActuatorParameters::catalogue_example`] (from the PD design, see there).
pub const CATALOGUE_KP: f64 = 178.9;
/// K_D [V·s/rad] of [`ActuatorParameters::catalogue_example`] (from the PD design, see there).
pub const CATALOGUE_KD: f64 = 0.6042;

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Eqs (19)–(21) by hand: N = 50, η = 0.85, J_fin = 2e-4 → J_fin/(N²η) = 2e-4/2125;
    /// a 6 N·m hinge moment → 6/42.5 N·m at the motor; 0.1 rad of fin → 5 rad of motor.
    #[test]
    fn reflected_inertia_and_torque_eqs_19_to_21() {
        let p = ActuatorParameters::catalogue_example();
        let t = p.transmission;
        assert!((t.motor_angle(0.1) - 5.0).abs() < 1e-15);
        assert!((t.reflected_inertia(2e-4) - 2e-4 / 2125.0).abs() < 1e-20);
        assert!((t.hinge_moment_at_motor(6.0) - 6.0 / 42.5).abs() < 1e-15);
        assert!((p.total_inertia_at_motor(2e-4) - (1e-5 + 2e-6 + 2e-4 / 2125.0)).abs() < 1e-20);
        let g = t.state_space().unwrap();
        let i = g.output_index("load_torque_at_motor").unwrap();
        let j = g.input_index("hinge_moment").unwrap();
        assert!((g.d[(i, j)] - 1.0 / 42.5).abs() < 1e-16);
    }

    /// Bad input is refused with the key and value: R ≤ 0, L ≤ 0, N ≤ 0, η > 1, τ ≤ 0.
    #[test]
    fn bad_parameters_are_refused() {
        let p = ActuatorParameters::catalogue_example();
        let mut q = p;
        q.motor.resistance = 0.0;
        let e = q.validate().unwrap_err().to_string();
        assert!(e.contains("resistance") && e.contains("> 0"), "{e}");
        let mut q = p;
        q.motor.inductance = -1e-3;
        assert!(q.validate().unwrap_err().to_string().contains("inductance"));
        let mut q = p;
        q.transmission.gear_ratio = -50.0;
        assert!(q.validate().unwrap_err().to_string().contains("gear_ratio"));
        let mut q = p;
        q.transmission.efficiency = 1.2;
        let e = q.validate().unwrap_err().to_string();
        assert!(
            e.contains("efficiency") && e.contains("1.2") && e.contains("(0, 1]"),
            "{e}"
        );
        let e = p.controller.with_derivative_time_constant(Some(0.0));
        assert!(
            e.unwrap_err()
                .to_string()
                .contains("derivative_time_constant")
        );
        let mut q = p;
        q.limits.current_limit = f64::NAN;
        assert!(q.validate().is_err());
        assert!(p.motor.state_space(0.0).is_err());
    }

    /// Parameters round-trip through JSON under the model file's keys; a controller read is
    /// checked like one made.
    #[test]
    fn serde_round_trip_and_alias() {
        let p = ActuatorParameters::catalogue_example();
        let back: ActuatorParameters =
            serde_json::from_str(&serde_json::to_string(&p).unwrap()).unwrap();
        assert_eq!(back, p);
        let c: PdController =
            serde_json::from_str(r#"{"kp": 1.0, "kd": 2.0, "derivative_time_constant": 0.001}"#)
                .unwrap();
        assert_eq!(c.derivative_time_constant(), Some(0.001));
        let c: PdController = serde_json::from_str(r#"{"kp": 1.0, "kd": 2.0}"#).unwrap();
        assert_eq!(c.derivative_time_constant(), None);
        let e = serde_json::from_str::<PdController>(
            r#"{"kp": 1.0, "kd": 2.0, "derivative_time_constant": -1}"#,
        );
        assert!(
            e.unwrap_err()
                .to_string()
                .contains("derivative_time_constant")
        );
    }

    /// The filtered PD realization equals K_P + K_D iω/(iωτ + 1) (eq 23 with a filter).
    #[test]
    fn filtered_pd_realization() {
        let pd = PdController::new(300.0, 4.0, Some(1e-3)).unwrap();
        let g = pd.state_space().unwrap();
        for w in [1.0, 300.0, 1e4] {
            let s = asefin_core::c64::new(0.0, w);
            let exact = s * 4.0 / (s * 1e-3 + 1.0) + 300.0;
            let got = asefin_statespace::FrequencyResponse::new(&g)
                .unwrap()
                .eval(w)
                .unwrap()[(0, 0)];
            assert!((got - exact).norm() < 1e-12 * exact.norm());
        }
        assert!(
            pd.with_derivative_time_constant(None)
                .unwrap()
                .state_space()
                .is_err()
        );
    }
}

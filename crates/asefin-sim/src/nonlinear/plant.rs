//! The nonlinear loop ([`NonlinearLoop`]): a linear plant with the elements' inputs and outputs
//! named by [`NonlinearSignals`], its structure checks, and the linear dynamics and switching
//! functions of each combined regime (built on first use by the run).

use super::elements::{Freeplay, MOTOR_REGIMES, MotorFriction, MotorRegime, NonlinearRegime};
use crate::error::{Result, SimError};
use crate::linear::input_index;
use crate::power_limited::affine::Affine;
use crate::power_limited::limits::REGIMES;
use crate::power_limited::machine::{limiter_regime, regime_boundaries};
use crate::power_limited::{LimiterRegime, PowerLimits};
use asefin_core::{Mat, StateSpace};
use serde::{Deserialize, Serialize};

/// Names of the plant signals the nonlinear elements use.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NonlinearSignals {
    /// Input carrying the command θ_com \[rad\]; `None` for a plant without command (the
    /// actuator-locked fin). Default `theta_com`.
    pub command: Option<String>,
    /// Input receiving the freeplay correction torque w = k₀ r − T(r) \[N·m\]. Default
    /// `freeplay_torque`.
    pub freeplay_torque: String,
    /// Output giving the twist r across the freeplay spring \[rad\]. Default `freeplay_twist`.
    pub freeplay_twist: String,
    /// Input receiving the friction (or speed-holding) torque at the motor \[N·m\]. Default
    /// `motor_torque`.
    pub motor_torque: String,
    /// State that is the motor speed ω \[rad/s\]. Default `motor_speed`.
    pub motor_speed: String,
}

impl Default for NonlinearSignals {
    fn default() -> Self {
        Self {
            command: Some("theta_com".into()),
            freeplay_torque: "freeplay_torque".into(),
            freeplay_twist: "freeplay_twist".into(),
            motor_torque: "motor_torque".into(),
            motor_speed: "motor_speed".into(),
        }
    }
}

/// A linear plant closed through freeplay and/or motor friction (module docs of
/// [`super`]); built by [`NonlinearLoop::new`], which checks the structure.
#[derive(Debug, Clone)]
pub struct NonlinearLoop {
    pub(super) plant: StateSpace,
    pub(super) command: Option<usize>,
    /// (law, torque input, twist output).
    pub(super) freeplay: Option<(Freeplay, usize, usize)>,
    /// (law, torque input, speed state).
    pub(super) friction: Option<(MotorFriction, usize, usize)>,
    /// The power-limited drive, if any.
    pub(super) drive: Option<Drive>,
}

/// Names of the plant signals of a power-limited drive ([`NonlinearLoop::with_power_limits`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DriveSignals {
    /// Input receiving the applied voltage V \[V\]. Default `voltage`.
    pub voltage: String,
    /// Output giving the controller's demanded voltage V_d \[V\]. Default `voltage_demand`.
    pub voltage_demand: String,
    /// State that is the armature current i \[A\]. Default `current`.
    pub current: String,
}

impl Default for DriveSignals {
    fn default() -> Self {
        Self {
            voltage: "voltage".into(),
            voltage_demand: "voltage_demand".into(),
            current: "current".into(),
        }
    }
}

/// The drive between the demanded voltage and the motor (the limiter semantics of
/// [`crate::power_limited`]): the limits, the voltage input and the affine functions of
/// (x, θ_com) the limiter looks at.
#[derive(Debug, Clone)]
pub(super) struct Drive {
    /// V_lim \[V\] and I_lim \[A\].
    pub limits: PowerLimits,
    /// Index of the voltage input.
    pub voltage: usize,
    /// The demanded voltage V_d \[V\].
    pub demand: Affine,
    /// The voltage V_hold \[V\] that keeps di/dt = 0.
    pub hold: Affine,
    /// The armature current i \[A\].
    pub current: Affine,
    /// The limiter's switching functions g > 0, per limiter regime.
    pub boundaries: Vec<Vec<Affine>>,
}

fn invalid(reason: String) -> SimError {
    SimError::InvalidLoop {
        reason: format!("nonlinear loop: {reason}"),
    }
}

impl NonlinearLoop {
    /// Builds the loop. Plant inputs other than the command and the elements' torques are
    /// held at 0; the signals of an absent element need not exist.
    ///
    /// # Errors
    /// [`SimError::UnknownSignal`] for a missing signal; [`SimError::InvalidLoop`] when the
    /// twist has feedthrough from a nonlinear torque (an algebraic loop through the element) or
    /// the motor torque does not accelerate the motor (B\[ω, τ\] ≤ 0); the elements'
    /// [`Freeplay::validate`] / [`MotorFriction::validate`] errors.
    pub fn new(
        plant: StateSpace,
        signals: &NonlinearSignals,
        freeplay: Option<Freeplay>,
        friction: Option<MotorFriction>,
    ) -> Result<Self> {
        let command = signals
            .command
            .as_deref()
            .map(|n| input_index(&plant, n))
            .transpose()?;
        let freeplay = match freeplay {
            Some(fp) => {
                fp.validate()?;
                let w = input_index(&plant, &signals.freeplay_torque)?;
                let r = plant.output_index(&signals.freeplay_twist).ok_or_else(|| {
                    SimError::UnknownSignal {
                        kind: "output".into(),
                        name: signals.freeplay_twist.clone(),
                        available: plant.output_names.join(", "),
                    }
                })?;
                Some((fp, w, r))
            }
            None => None,
        };
        let friction = match friction {
            Some(fr) => {
                fr.validate()?;
                let tau = input_index(&plant, &signals.motor_torque)?;
                let omega = plant.state_index(&signals.motor_speed).ok_or_else(|| {
                    SimError::UnknownSignal {
                        kind: "state".into(),
                        name: signals.motor_speed.clone(),
                        available: plant.state_names.join(", "),
                    }
                })?;
                let beta = plant.b[(omega, tau)];
                if beta.is_nan() || beta <= 0.0 {
                    return Err(invalid(format!(
                        "B[{}, {}] = {beta}; the motor torque must accelerate the motor (expected 1/J > 0)",
                        signals.motor_speed, signals.motor_torque
                    )));
                }
                Some((fr, tau, omega))
            }
            None => None,
        };
        if let Some((_, _, r)) = freeplay {
            let nl: Vec<usize> = freeplay
                .iter()
                .map(|f| f.1)
                .chain(friction.iter().map(|f| f.1))
                .collect();
            for j in nl {
                if plant.d[(r, j)] != 0.0 {
                    return Err(invalid(format!(
                        "output `{}` has feedthrough {} from input `{}`; the twist must not depend on a nonlinear torque directly",
                        plant.output_names[r],
                        plant.d[(r, j)],
                        plant.input_names[j]
                    )));
                }
            }
        }
        Ok(Self {
            plant,
            command,
            freeplay,
            friction,
            drive: None,
        })
    }

    /// Puts the power-limited drive of [`crate::power_limited`] between the plant's demanded
    /// voltage V_d and its voltage input (V = V_d inside the limits, clipped to ±V_lim, the
    /// current held at ±I_lim), in the same run as the freeplay and the friction. The plant's
    /// other inputs (a command-rate input of an ideal PD included) are held at 0.
    ///
    /// # Errors
    /// [`SimError::UnknownSignal`] for a missing signal; [`PowerLimits::validate`];
    /// [`SimError::InvalidLoop`] when V_d has feedthrough from the voltage or a nonlinear
    /// torque, the twist from the voltage, the voltage does not drive the current
    /// (B\[i, V\] ≤ 0), or the current's rate depends on a nonlinear torque or the motor's
    /// acceleration on the voltage directly (the hold voltage and the hold torque would depend
    /// on each other), or the limits carry a current loop of finite bandwidth (not modelled
    /// here).
    pub fn with_power_limits(
        mut self,
        limits: PowerLimits,
        signals: &DriveSignals,
    ) -> Result<Self> {
        limits.validate()?;
        if limits.current_loop_bandwidth.is_some() {
            return Err(invalid(
                "a current loop of finite bandwidth is not modelled with freeplay or friction (the drive there holds the current limit exactly; remove [actuator] current_loop_bandwidth_hz)".into(),
            ));
        }
        let p = &self.plant;
        let n = p.nstates();
        let v = input_index(p, &signals.voltage)?;
        let o = p
            .output_index(&signals.voltage_demand)
            .ok_or_else(|| SimError::UnknownSignal {
                kind: "output".into(),
                name: signals.voltage_demand.clone(),
                available: p.output_names.join(", "),
            })?;
        let i = p
            .state_index(&signals.current)
            .ok_or_else(|| SimError::UnknownSignal {
                kind: "state".into(),
                name: signals.current.clone(),
                available: p.state_names.join(", "),
            })?;
        let biv = p.b[(i, v)];
        if biv.is_nan() || biv <= 0.0 {
            return Err(invalid(format!(
                "B[{}, {}] = {biv}; the voltage must drive the current (expected 1/L > 0)",
                signals.current, signals.voltage
            )));
        }
        let torques: Vec<usize> = self
            .freeplay
            .iter()
            .map(|f| f.1)
            .chain(self.friction.iter().map(|f| f.1))
            .collect();
        let refuse = |what: String, value: f64| invalid(format!("{what} is {value}, expected 0"));
        // Feedthroughs the drive needs to be zero: zero up to the interconnection's rounding
        // (relative to the output row's largest feedthrough, or its largest state gain), then
        // set to exactly zero, as the rates below.
        let negligible_feedthrough = |row: usize, j: usize| {
            let scale = (0..p.ninputs())
                .map(|k| p.d[(row, k)].abs())
                .chain((0..n).map(|k| p.c[(row, k)].abs()))
                .fold(0.0, f64::max);
            p.d[(row, j)].abs() <= 1e-12 * scale
        };
        let mut d = p.d.clone();
        for &j in torques.iter().chain([&v]) {
            if !negligible_feedthrough(o, j) {
                return Err(refuse(
                    format!(
                        "feedthrough of `{}` from `{}`",
                        p.output_names[o], p.input_names[j]
                    ),
                    p.d[(o, j)],
                ));
            }
            d[(o, j)] = 0.0;
        }
        if let Some((_, _, r)) = self.freeplay {
            if !negligible_feedthrough(r, v) {
                return Err(refuse(
                    format!("feedthrough of the twist from `{}`", p.input_names[v]),
                    p.d[(r, v)],
                ));
            }
            d[(r, v)] = 0.0;
        }
        // Rates coupling the drive's hold voltage and the friction's hold torque: zero up to
        // the interconnection's rounding (relative to the row's largest input gain).
        let negligible = |row: usize, j: usize| {
            let scale = (0..p.ninputs())
                .map(|k| p.b[(row, k)].abs())
                .fold(0.0, f64::max);
            p.b[(row, j)].abs() <= 1e-12 * scale
        };
        let mut b = p.b.clone();
        for &j in &torques {
            if !negligible(i, j) {
                return Err(refuse(
                    format!("B[{}, {}]", signals.current, p.input_names[j]),
                    p.b[(i, j)],
                ));
            }
            b[(i, j)] = 0.0;
        }
        if let Some((_, _, om)) = self.friction {
            if !negligible(om, v) {
                return Err(refuse(
                    format!("B[motor speed, {}]", signals.voltage),
                    p.b[(om, v)],
                ));
            }
            b[(om, v)] = 0.0;
        }
        let cmd = |row: &dyn Fn(usize) -> f64| vec![self.command.map_or(0.0, row)];
        let demand = Affine {
            xs: (0..n).map(|j| p.c[(o, j)]).collect(),
            us: cmd(&|c| p.d[(o, c)]),
            c: 0.0,
        };
        let hold = Affine {
            xs: (0..n).map(|j| -p.a[(i, j)] / biv).collect(),
            us: cmd(&|c| -p.b[(i, c)] / biv),
            c: 0.0,
        };
        let current = Affine {
            xs: (0..n).map(|j| if j == i { 1.0 } else { 0.0 }).collect(),
            us: vec![0.0],
            c: 0.0,
        };
        let boundaries = regime_boundaries(
            &demand,
            &hold,
            &current,
            limits.voltage_limit,
            limits.current_limit,
            0.0,
        );
        self.plant.b = b;
        self.plant.d = d;
        self.drive = Some(Drive {
            limits,
            voltage: v,
            demand,
            hold,
            current,
            boundaries,
        });
        Ok(self)
    }

    /// The drive's limiter regime at (x, θ_com) (`Linear` without a drive).
    pub(super) fn limiter_at(&self, x: &[f64], u: f64) -> LimiterRegime {
        self.drive.as_ref().map_or(LimiterRegime::Linear, |d| {
            limiter_regime(
                d.demand.eval(x, &[u]),
                d.current.eval(x, &[u]),
                d.hold.eval(x, &[u]),
                d.limits.voltage_limit,
                d.limits.current_limit,
                0.0,
            )
        })
    }

    /// The linear plant.
    pub fn plant(&self) -> &StateSpace {
        &self.plant
    }

    /// The freeplay law, if any.
    pub fn freeplay(&self) -> Option<Freeplay> {
        self.freeplay.map(|f| f.0)
    }

    /// The friction law, if any.
    pub fn friction(&self) -> Option<MotorFriction> {
        self.friction.map(|f| f.0)
    }

    /// The twist r = C_r x + D_r,com θ_com as an affine function (zero without freeplay).
    pub(super) fn twist(&self) -> Affine {
        let p = &self.plant;
        let n = p.nstates();
        match self.freeplay {
            Some((_, _, r)) => Affine {
                xs: (0..n).map(|j| p.c[(r, j)]).collect(),
                us: vec![self.command.map_or(0.0, |c| p.d[(r, c)])],
                c: 0.0,
            },
            None => Affine {
                xs: vec![0.0; n],
                us: vec![0.0],
                c: 0.0,
            },
        }
    }

    /// The regimes the loop can be in: freeplay regions × motor regimes × drive regimes.
    pub(super) fn regime_count() -> usize {
        3 * MOTOR_REGIMES.len() * REGIMES.len()
    }
}

/// Why a switching function is watched: which element and which surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Surface {
    /// r through the lower gap edge e₋.
    FreeplayLower,
    /// r through the upper gap edge e₊.
    FreeplayUpper,
    /// ω through 0 while slipping.
    SpeedZero,
    /// ω through ±ω_max.
    SpeedLimit,
    /// The hold torque through ±F_s while sticking.
    Breakaway,
    /// The free dynamics turning back below the speed limit.
    LimitRelease,
    /// A boundary of the drive's limiter regime.
    Drive,
}

/// The linear dynamics of one combined regime and its switching functions g > 0.
#[derive(Debug, Clone)]
pub(super) struct RegimeDynamics {
    /// A of ẋ = A x + F \[θ_com; 1\].
    pub a: Mat<f64>,
    /// F of ẋ = A x + F \[θ_com; 1\].
    pub f: Mat<f64>,
    /// The freeplay correction torque w (affine in x, θ_com).
    pub w: Affine,
    /// The motor element torque τ.
    pub tau: Affine,
    /// The torque that holds ω constant (meaningful with a friction element).
    pub hold: Affine,
    /// The applied drive voltage V (zero without a drive).
    pub voltage: Affine,
    /// Switching functions g > 0 with the surface each one watches.
    pub bounds: Vec<(Affine, Surface)>,
}

impl NonlinearLoop {
    /// The dynamics of `regime` (module docs of [`super`]).
    pub(super) fn dynamics(&self, regime: NonlinearRegime) -> RegimeDynamics {
        let p = &self.plant;
        let n = p.nstates();
        let bu: Vec<f64> = (0..n)
            .map(|i| self.command.map_or(0.0, |c| p.b[(i, c)]))
            .collect();
        let r = self.twist();
        let zero = |c: f64| Affine {
            xs: vec![0.0; n],
            us: vec![0.0],
            c,
        };
        // w = a r + b
        let (w, bw) = match self.freeplay {
            Some((fp, wi, _)) => {
                let (a, b) = fp.correction(regime.freeplay);
                (r.scaled(a, b), (0..n).map(|i| p.b[(i, wi)]).collect())
            }
            None => (zero(0.0), vec![0.0; n]),
        };
        // The applied voltage V of the drive's regime (affine in x, θ_com; the limiter's
        // functions do not depend on w or τ, checked by `with_power_limits`).
        let (voltage, bv) = match &self.drive {
            Some(d) => {
                let v = match regime.limiter.dynamics() {
                    0 => d.demand.clone(),
                    2 => d.hold.clone(),
                    _ => zero(regime.limiter.constant_voltage(d.limits.voltage_limit)),
                };
                (v, (0..n).map(|i| p.b[(i, d.voltage)]).collect())
            }
            None => (zero(0.0), vec![0.0; n]),
        };
        // A1 x + b1 u + c1 with w and V substituted.
        let a1 = Mat::from_fn(n, n, |i, j| {
            p.a[(i, j)] + bw[i] * w.xs[j] + bv[i] * voltage.xs[j]
        });
        let b1: Vec<f64> = (0..n)
            .map(|i| bu[i] + bw[i] * w.us[0] + bv[i] * voltage.us[0])
            .collect();
        let c1: Vec<f64> = (0..n).map(|i| bw[i] * w.c + bv[i] * voltage.c).collect();
        let (hold, btau, fr) = match self.friction {
            Some((fr, ti, om)) => {
                let beta = p.b[(om, ti)];
                let hold = Affine {
                    xs: (0..n).map(|j| -a1[(om, j)] / beta).collect(),
                    us: vec![-b1[om] / beta],
                    c: -c1[om] / beta,
                };
                (hold, (0..n).map(|i| p.b[(i, ti)]).collect(), Some((fr, om)))
            }
            None => (zero(0.0), vec![0.0; n], None),
        };
        let fc = fr.map_or(0.0, |(f, _)| f.coulomb);
        let tau = match regime.motor {
            m if m.holds() => hold.clone(),
            MotorRegime::SlipPositive => zero(-fc),
            MotorRegime::SlipNegative => zero(fc),
            _ => zero(0.0),
        };
        let a = Mat::from_fn(n, n, |i, j| a1[(i, j)] + btau[i] * tau.xs[j]);
        let f = Mat::from_fn(n, 2, |i, j| {
            if j == 0 {
                b1[i] + btau[i] * tau.us[0]
            } else {
                c1[i] + btau[i] * tau.c
            }
        });
        let mut bounds = Vec::new();
        if let Some((fp, _, _)) = self.freeplay {
            let (lo, hi) = fp.edges();
            match regime.freeplay {
                0 => {
                    bounds.push((r.scaled(1.0, -lo), Surface::FreeplayLower));
                    bounds.push((r.scaled(-1.0, hi), Surface::FreeplayUpper));
                }
                1 => bounds.push((r.scaled(1.0, -hi), Surface::FreeplayUpper)),
                _ => bounds.push((r.scaled(-1.0, lo), Surface::FreeplayLower)),
            }
        }
        if let Some((fr, om)) = fr {
            let omega = Affine {
                xs: (0..n).map(|j| if j == om { 1.0 } else { 0.0 }).collect(),
                us: vec![0.0],
                c: 0.0,
            };
            let lim = fr.speed_limit;
            let fs = fr.breakaway;
            match regime.motor {
                MotorRegime::Free | MotorRegime::SlipPositive | MotorRegime::SlipNegative => {
                    if regime.motor == MotorRegime::SlipPositive {
                        bounds.push((omega.clone(), Surface::SpeedZero));
                    }
                    if regime.motor == MotorRegime::SlipNegative {
                        bounds.push((omega.scaled(-1.0, 0.0), Surface::SpeedZero));
                    }
                    if let Some(wm) = lim {
                        if regime.motor != MotorRegime::SlipNegative {
                            bounds.push((omega.scaled(-1.0, wm), Surface::SpeedLimit));
                        }
                        if regime.motor != MotorRegime::SlipPositive {
                            bounds.push((omega.scaled(1.0, wm), Surface::SpeedLimit));
                        }
                    }
                }
                MotorRegime::Stick => {
                    bounds.push((hold.scaled(-1.0, fs - hold.c), Surface::Breakaway));
                    bounds.push((hold.scaled(1.0, fs + hold.c), Surface::Breakaway));
                }
                MotorRegime::LimitPositive => {
                    bounds.push((hold.scaled(-1.0, -fc - hold.c), Surface::LimitRelease));
                }
                MotorRegime::LimitNegative => {
                    bounds.push((hold.scaled(1.0, hold.c - fc), Surface::LimitRelease));
                }
            }
        }
        if let Some(d) = &self.drive {
            for g in &d.boundaries[regime.limiter.index()] {
                bounds.push((g.clone(), Surface::Drive));
            }
        }
        RegimeDynamics {
            a,
            f,
            w,
            tau,
            hold,
            voltage,
            bounds,
        }
    }

    /// The regime at state `x` with command `u` \[rad\] (start of a run).
    pub(super) fn classify(&self, x: &[f64], u: f64) -> NonlinearRegime {
        let freeplay = self
            .freeplay
            .map_or(0, |(fp, _, _)| fp.region(self.twist().eval(x, &[u])));
        let base = NonlinearRegime {
            freeplay,
            motor: MotorRegime::Free,
            limiter: self.limiter_at(x, u),
        };
        let Some((fr, _, om)) = self.friction else {
            return base;
        };
        let omega = x[om];
        let hold = self.dynamics(base).hold.eval(x, &[u]);
        let motor = if fr
            .speed_limit
            .is_some_and(|wm| omega >= wm && -fr.coulomb - hold > 0.0)
        {
            MotorRegime::LimitPositive
        } else if fr
            .speed_limit
            .is_some_and(|wm| omega <= -wm && hold - fr.coulomb > 0.0)
        {
            MotorRegime::LimitNegative
        } else if !fr.sticks() {
            MotorRegime::Free
        } else if omega == 0.0 {
            self.leave_rest(hold, fr)
        } else if omega > 0.0 {
            MotorRegime::SlipPositive
        } else {
            MotorRegime::SlipNegative
        };
        NonlinearRegime { motor, ..base }
    }

    /// The motor regime at ω = 0 with hold torque `hold` \[N·m\]: stick within the breakaway,
    /// otherwise slip the way the unheld torque pushes.
    pub(super) fn leave_rest(&self, hold: f64, fr: MotorFriction) -> MotorRegime {
        if hold.abs() <= fr.breakaway {
            MotorRegime::Stick
        } else if hold > 0.0 {
            MotorRegime::SlipNegative
        } else {
            MotorRegime::SlipPositive
        }
    }
}

//! Power-limited nonlinear simulation: the closed loop with the drive voltage clipped to
//! ±V_lim and the armature current held within ±I_lim (the paper's 24 V / 10 A, Figs 7, 12–14
//! and 16–17).
//!
//! # The loop
//! A [`PowerLimitedLoop`] is a linear plant ẋ = A x + B \[θ_com; θ̇_com; V\] (the θ̇_com input is
//! optional), y = C x + D \[…\] whose outputs include the PD controller's demanded voltage
//! `voltage_demand` V_d (eq 23 on the measured angle) and whose states include the armature
//! current i. Everything linear — motor, transmission, aeroelastic fin, and the hinge-moment
//! algebraic loop of the interconnection — is inside the plant; the only nonlinearity is the
//! drive between V_d and the applied voltage V.
//!
//! # Limiter semantics (exact)
//! With V_clip = clip(V_d, −V_lim, +V_lim) and V_hold the voltage that makes di/dt = 0,
//! V_hold = −(a_i·x + b_i,com·\[θ_com; θ̇_com\]) / b_i,V (a_i, b_i the current's rows of A, B;
//! for the motor row L di/dt = V − R i − K_b ω_m this is V_hold = R i + K_b ω_m):
//!
//! - while |i| < I_lim, or |i| = I_lim and V_clip drives |i| down: **V = V_clip**;
//! - when |i| = I_lim and V_clip would drive |i| further (sign(i)(V_clip − V_hold) > 0), the
//!   current-limiting drive applies **V = V_hold** (di/dt = 0, the current stays at ±I_lim),
//!   as long as |V_hold| ≤ V_lim;
//! - if holding the current would need more than the supply (|V_hold| > V_lim, only possible
//!   when back-EMF from an externally driven motor exceeds V_lim − R I_lim), V sits at the rail
//!   −sign(i)·V_lim and |i| exceeds I_lim ([`LimiterRegime::OverCurrentPositive`] /
//!   [`LimiterRegime::OverCurrentNegative`], reported, never silently).
//!
//! So |V| ≤ V_lim always, and |i| ≤ I_lim whenever the supply can hold it.
//!
//! The command's derivative θ̇_com enters only through the optional `command_rate` input and
//! is piecewise constant: the Dirac impulse K_D Δθ δ(t) that an ideal PD puts into V_d at a
//! command jump is not applied — any finite voltage limit clips it to zero area. (A linear
//! closed loop with the ideal PD absorbed into the armature, such as eq 24, does pass it:
//! the limited response with very large limits equals [`PowerLimitedLoop::linear_closed_loop`],
//! not that loop, at a step.)
//!
//! # Integration
//! In each regime the system is linear with a forcing affine in time on each command segment,
//! so it is propagated exactly by matrix exponentials (`exact::Ladder`: the
//! propagator for the step h, and for h/2^k, k = 1..K when `bisection_levels` K > 0, built once
//! per regime on first use; one mat-vec per step). Regime switches are zeros of affine
//! functions g(x, θ_com) of the state: a sign change over a step is bracketed (by dyadic
//! bisection with the exact propagators when K > 0), the trajectory inside the bracket is its
//! Taylor series (truncated at `series_tolerance`, halved until it converges), the switch time
//! is the first root of the series of g by safeguarded Newton, and the state there is the series
//! value. Command knots (step times, ramp corners, samples) are hit exactly. See docs/validation.md (asefin-sim section) for
//! the convergence study that justifies this against adaptive Runge–Kutta.

use crate::command::Command;
use crate::error::{Result, SimError, positive};
use crate::exact::{Dense, Ladder, Series};
use crate::history::TimeHistory;
use crate::linear::{input_index, simulate_linear_piecewise};
use crate::options::SimOptions;
use asefin_core::{Mat, StateSpace};
use serde::{Deserialize, Serialize};

/// The drive's power limits (the paper: 24 V and 10 A): the supply voltage V_lim and the
/// current I_lim that the current-limiting drive holds.
///
/// Semantics (module docs, "Limiter semantics"): the applied voltage never exceeds
/// |V| ≤ V_lim; the current is held at |i| = I_lim whenever holding it needs at most V_lim,
/// otherwise it exceeds I_lim and the run reports the over-current time. Used by
/// [`PowerLimitedLoop`]; asefin-actuator's `ActuatorParameters` carries one (re-exported
/// as `asefin_actuator::PowerLimits`) for the torque–speed checks of Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PowerLimits {
    /// Drive voltage limit |V| ≤ V_lim \[V\].
    pub voltage_limit: f64,
    /// Armature current limit |i| ≤ i_lim \[A\].
    pub current_limit: f64,
}

impl PowerLimits {
    /// The paper's power limits: 24 V and 10 A.
    pub const PAPER: PowerLimits = PowerLimits {
        voltage_limit: 24.0,
        current_limit: 10.0,
    };

    /// Checks both limits are finite and > 0.
    ///
    /// # Errors
    /// [`SimError::InvalidParameter`] naming `voltage_limit [V]` or `current_limit [A]`.
    pub fn validate(&self) -> Result<()> {
        positive("voltage_limit [V]", self.voltage_limit)?;
        positive("current_limit [A]", self.current_limit)
    }
}

/// Names of the plant signals that the limiter uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoopSignals {
    /// Input carrying the command θ_com \[rad\]. Default `theta_com`.
    pub command: String,
    /// Optional input carrying θ̇_com \[rad/s\] (for a PD on the error with derivative of the
    /// command). Default `None`.
    pub command_rate: Option<String>,
    /// Input carrying the applied motor voltage V \[V\]. Default `voltage`.
    pub voltage: String,
    /// Output carrying the controller's demanded voltage V_d \[V\]. Default `voltage_demand`.
    pub voltage_demand: String,
    /// State that is the armature current i \[A\]. Default `current`.
    pub current_state: String,
}

impl Default for LoopSignals {
    fn default() -> Self {
        Self {
            command: "theta_com".into(),
            command_rate: None,
            voltage: "voltage".into(),
            voltage_demand: "voltage_demand".into(),
            current_state: "current".into(),
        }
    }
}

/// A linear plant closed through a power-limited drive (see the module docs for the exact
/// semantics). Built by [`PowerLimitedLoop::new`], which checks the structure.
#[derive(Debug, Clone)]
pub struct PowerLimitedLoop {
    plant: StateSpace,
    command_input: usize,
    command_rate_input: Option<usize>,
    voltage_input: usize,
    voltage_demand_output: usize,
    current_state: usize,
    limits: PowerLimits,
}

/// The regime of the drive between two switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LimiterRegime {
    /// V = V_d, no limit active (code 0 in the `limiter_regime` signal).
    Linear,
    /// V = +V_lim (code 1).
    VoltagePositive,
    /// V = −V_lim (code −1).
    VoltageNegative,
    /// i = +I_lim held, V = V_hold (code 2).
    CurrentPositive,
    /// i = −I_lim held, V = V_hold (code −2).
    CurrentNegative,
    /// i > +I_lim, the supply cannot hold it: V = −V_lim (code 3).
    OverCurrentPositive,
    /// i < −I_lim, the supply cannot hold it: V = +V_lim (code −3).
    OverCurrentNegative,
}

const REGIMES: [LimiterRegime; 7] = [
    LimiterRegime::Linear,
    LimiterRegime::VoltagePositive,
    LimiterRegime::VoltageNegative,
    LimiterRegime::CurrentPositive,
    LimiterRegime::CurrentNegative,
    LimiterRegime::OverCurrentPositive,
    LimiterRegime::OverCurrentNegative,
];

impl LimiterRegime {
    /// Numeric code recorded in the `limiter_regime` signal.
    pub fn code(self) -> f64 {
        match self {
            LimiterRegime::Linear => 0.0,
            LimiterRegime::VoltagePositive => 1.0,
            LimiterRegime::VoltageNegative => -1.0,
            LimiterRegime::CurrentPositive => 2.0,
            LimiterRegime::CurrentNegative => -2.0,
            LimiterRegime::OverCurrentPositive => 3.0,
            LimiterRegime::OverCurrentNegative => -3.0,
        }
    }

    fn index(self) -> usize {
        REGIMES.iter().position(|&r| r == self).unwrap_or(0)
    }

    /// Which linear dynamics: 0 = closed (V = V_d), 1 = open (V = constant), 2 = current hold.
    fn dynamics(self) -> usize {
        match self {
            LimiterRegime::Linear => 0,
            LimiterRegime::CurrentPositive | LimiterRegime::CurrentNegative => 2,
            _ => 1,
        }
    }

    /// The constant voltage of the open-dynamics regimes \[V\] (0 otherwise).
    fn constant_voltage(self, limit: f64) -> f64 {
        match self {
            LimiterRegime::VoltagePositive | LimiterRegime::OverCurrentNegative => limit,
            LimiterRegime::VoltageNegative | LimiterRegime::OverCurrentPositive => -limit,
            _ => 0.0,
        }
    }

    /// True when the voltage sits at a rail.
    pub fn voltage_saturated(self) -> bool {
        self.dynamics() == 1
    }

    /// True when the current is held at ±I_lim.
    pub fn current_limited(self) -> bool {
        self.dynamics() == 2
    }
}

/// One regime switch of a power-limited run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RegimeSwitch {
    /// Switch time \[s\].
    pub time: f64,
    /// Regime before.
    pub from: LimiterRegime,
    /// Regime after.
    pub to: LimiterRegime,
}

/// Result of [`simulate_power_limited`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LimitedSimulation {
    /// Time histories: `command`, `command_rate` (when the plant has that input),
    /// `voltage_applied` \[V\], `limiter_regime` (codes of [`LimiterRegime::code`]), every plant
    /// output, `current` \[A\] (from the state, when no plant output has that name), and the
    /// states when asked.
    pub history: TimeHistory,
    /// Total time with the voltage at a rail \[s\] (exact switch times, not samples).
    pub voltage_saturated_time: f64,
    /// Total time with the current held at ±I_lim \[s\].
    pub current_limited_time: f64,
    /// Total time with |i| > I_lim because the supply could not hold it \[s\] (normally 0).
    pub over_current_time: f64,
    /// Every regime switch, in time order.
    pub switches: Vec<RegimeSwitch>,
}

/// y = x·xs + u·us + c, an affine function of the state and the command channels.
#[derive(Debug, Clone)]
struct Affine {
    xs: Vec<f64>,
    us: Vec<f64>,
    c: f64,
}

impl Affine {
    #[inline]
    fn eval(&self, x: &[f64], u: &[f64]) -> f64 {
        let mut s = self.c;
        for (a, b) in self.xs.iter().zip(x) {
            s += a * b;
        }
        for (a, b) in self.us.iter().zip(u) {
            s += a * b;
        }
        s
    }

    /// α·p + β·q + c.
    fn combine(alpha: f64, p: &Affine, beta: f64, q: &Affine, c: f64) -> Affine {
        Affine {
            xs: p
                .xs
                .iter()
                .zip(&q.xs)
                .map(|(a, b)| alpha * a + beta * b)
                .collect(),
            us: p
                .us
                .iter()
                .zip(&q.us)
                .map(|(a, b)| alpha * a + beta * b)
                .collect(),
            c: alpha * p.c + beta * q.c + c,
        }
    }

    fn scaled(&self, alpha: f64, c: f64) -> Affine {
        Affine {
            xs: self.xs.iter().map(|a| alpha * a).collect(),
            us: self.us.iter().map(|a| alpha * a).collect(),
            c,
        }
    }
}

fn invalid(reason: String) -> SimError {
    SimError::InvalidLoop { reason }
}

impl PowerLimitedLoop {
    /// Builds the loop from a plant and the names of its limiter signals.
    ///
    /// Inputs of the plant other than the command, command rate and voltage are held at 0.
    ///
    /// # Errors
    /// [`SimError::UnknownSignal`] for a name not in the plant; [`SimError::InvalidLoop`] when
    /// the demanded voltage has feedthrough from the applied voltage (an algebraic loop through
    /// the limiter), or the voltage does not drive the current state directly
    /// (B\[current, voltage\] ≤ 0); [`SimError::InvalidParameter`] for non-positive limits.
    pub fn new(plant: StateSpace, signals: &LoopSignals, limits: PowerLimits) -> Result<Self> {
        limits.validate()?;
        let command_input = input_index(&plant, &signals.command)?;
        let command_rate_input = signals
            .command_rate
            .as_deref()
            .map(|n| input_index(&plant, n))
            .transpose()?;
        let voltage_input = input_index(&plant, &signals.voltage)?;
        let voltage_demand_output =
            plant
                .output_index(&signals.voltage_demand)
                .ok_or_else(|| SimError::UnknownSignal {
                    kind: "output".into(),
                    name: signals.voltage_demand.clone(),
                    available: plant.output_names.join(", "),
                })?;
        let current_state =
            plant
                .state_index(&signals.current_state)
                .ok_or_else(|| SimError::UnknownSignal {
                    kind: "state".into(),
                    name: signals.current_state.clone(),
                    available: plant.state_names.join(", "),
                })?;
        if voltage_input == command_input || Some(voltage_input) == command_rate_input {
            return Err(invalid(
                "the voltage input must differ from the command inputs".into(),
            ));
        }
        let feedthrough = plant.d[(voltage_demand_output, voltage_input)];
        if feedthrough != 0.0 {
            return Err(invalid(format!(
                "output `{}` has feedthrough {feedthrough} from input `{}`; the demanded voltage must not depend on the applied one",
                signals.voltage_demand, signals.voltage
            )));
        }
        let b_iv = plant.b[(current_state, voltage_input)];
        if b_iv.is_nan() || b_iv <= 0.0 {
            return Err(invalid(format!(
                "B[{}, {}] = {b_iv}; the voltage must drive the current state (expected 1/L > 0)",
                signals.current_state, signals.voltage
            )));
        }
        Ok(Self {
            plant,
            command_input,
            command_rate_input,
            voltage_input,
            voltage_demand_output,
            current_state,
            limits,
        })
    }

    /// The linear plant.
    pub fn plant(&self) -> &StateSpace {
        &self.plant
    }

    /// The limits.
    pub fn limits(&self) -> PowerLimits {
        self.limits
    }

    /// The same loop with other limits.
    pub fn with_limits(mut self, limits: PowerLimits) -> Result<Self> {
        limits.validate()?;
        self.limits = limits;
        Ok(self)
    }

    fn command_channels(&self) -> Vec<usize> {
        std::iter::once(self.command_input)
            .chain(self.command_rate_input)
            .collect()
    }

    /// V_d as an affine function of (x, command channels).
    fn voltage_demand_affine(&self) -> Affine {
        let p = &self.plant;
        let o = self.voltage_demand_output;
        Affine {
            xs: (0..p.nstates()).map(|j| p.c[(o, j)]).collect(),
            us: self
                .command_channels()
                .iter()
                .map(|&j| p.d[(o, j)])
                .collect(),
            c: 0.0,
        }
    }

    /// V_hold = −(a_i·x + b_i,com·u)/b_i,V as an affine function.
    fn hold_voltage_affine(&self) -> Affine {
        let p = &self.plant;
        let i = self.current_state;
        let biv = p.b[(i, self.voltage_input)];
        Affine {
            xs: (0..p.nstates()).map(|j| -p.a[(i, j)] / biv).collect(),
            us: self
                .command_channels()
                .iter()
                .map(|&j| -p.b[(i, j)] / biv)
                .collect(),
            c: 0.0,
        }
    }

    /// The voltage V_hold \[V\] that keeps di/dt = 0 at state `x` with command `command` \[rad\]
    /// and command rate `command_rate` \[rad/s\] (ignored without that input); for the motor
    /// equation L di/dt = V − R i − K_b ω_m it is R i + K_b ω_m.
    pub fn hold_voltage(&self, x: &[f64], command: f64, command_rate: f64) -> f64 {
        self.hold_voltage_affine().eval(x, &[command, command_rate])
    }

    /// The loop with V = V_d (no limits) as a linear system: inputs the command (and command
    /// rate), outputs every plant output followed by `voltage_applied` \[V\]; same states.
    pub fn linear_closed_loop(&self) -> Result<StateSpace> {
        let p = &self.plant;
        let (n, np) = (p.nstates(), p.noutputs());
        let ch = self.command_channels();
        let vd = self.voltage_demand_affine();
        let bv = self.voltage_input;
        let a = Mat::from_fn(n, n, |i, j| p.a[(i, j)] + p.b[(i, bv)] * vd.xs[j]);
        let b = Mat::from_fn(n, ch.len(), |i, j| {
            p.b[(i, ch[j])] + p.b[(i, bv)] * vd.us[j]
        });
        let c = Mat::from_fn(np + 1, n, |i, j| {
            if i < np {
                p.c[(i, j)] + p.d[(i, bv)] * vd.xs[j]
            } else {
                vd.xs[j]
            }
        });
        let d = Mat::from_fn(np + 1, ch.len(), |i, j| {
            if i < np {
                p.d[(i, ch[j])] + p.d[(i, bv)] * vd.us[j]
            } else {
                vd.us[j]
            }
        });
        let mut outputs = p.output_names.clone();
        outputs.push("voltage_applied".into());
        let inputs: Vec<String> = ch.iter().map(|&j| p.input_names[j].clone()).collect();
        Ok(StateSpace::new(a, b, c, d)?.with_names(p.state_names.clone(), inputs, outputs)?)
    }

    /// Linear simulation of [`PowerLimitedLoop::linear_closed_loop`] with the command (and its
    /// piecewise-constant rate) — the reference the limited run tends to as the limits grow.
    pub fn simulate_unlimited(
        &self,
        command: &Command,
        options: &SimOptions,
    ) -> Result<TimeHistory> {
        let sys = self.linear_closed_loop()?;
        let theta = command.to_piecewise()?;
        let rate = theta.derivative();
        let mut signals = vec![theta];
        if self.command_rate_input.is_some() {
            signals.push(rate);
        }
        simulate_linear_piecewise(&sys, &signals, options)
    }
}

/// Everything the stepping loop needs, built once per run.
struct Machine {
    n: usize,
    rc: usize,
    v_lim: f64,
    i_lim: f64,
    voltage_demand: Affine,
    current: Affine,
    hold_voltage: Affine,
    /// Boundaries g > 0 of each regime (index = LimiterRegime::index).
    boundaries: Vec<Vec<Affine>>,
    /// (A, F) of the three dynamics.
    dynamics: [(Mat<f64>, Mat<f64>); 3],
    h: f64,
    levels: usize,
    series_tolerance: f64,
}

impl Machine {
    fn new(lp: &PowerLimitedLoop, h: f64, levels: usize, series_tolerance: f64) -> Self {
        let p = &lp.plant;
        let n = p.nstates();
        let ch = lp.command_channels();
        let rc = ch.len();
        let (v_lim, i_lim) = (lp.limits.voltage_limit, lp.limits.current_limit);
        let vd = lp.voltage_demand_affine();
        let vh = lp.hold_voltage_affine();
        let cur = Affine {
            xs: (0..n)
                .map(|j| if j == lp.current_state { 1.0 } else { 0.0 })
                .collect(),
            us: vec![0.0; rc],
            c: 0.0,
        };
        let bv = lp.voltage_input;
        let bcol = |i: usize| p.b[(i, bv)];
        let closed = (
            Mat::from_fn(n, n, |i, j| p.a[(i, j)] + bcol(i) * vd.xs[j]),
            Mat::from_fn(n, rc + 1, |i, j| {
                if j < rc {
                    p.b[(i, ch[j])] + bcol(i) * vd.us[j]
                } else {
                    0.0
                }
            }),
        );
        let open = (
            p.a.clone(),
            Mat::from_fn(
                n,
                rc + 1,
                |i, j| if j < rc { p.b[(i, ch[j])] } else { bcol(i) },
            ),
        );
        let hold = (
            Mat::from_fn(n, n, |i, j| p.a[(i, j)] + bcol(i) * vh.xs[j]),
            Mat::from_fn(n, rc + 1, |i, j| {
                if j < rc {
                    p.b[(i, ch[j])] + bcol(i) * vh.us[j]
                } else {
                    0.0
                }
            }),
        );
        let c = |alpha: f64, f: &Affine, k: f64| f.scaled(alpha, k);
        let boundaries = REGIMES
            .iter()
            .map(|r| match r {
                LimiterRegime::Linear => vec![
                    c(-1.0, &vd, v_lim),
                    c(1.0, &vd, v_lim),
                    c(-1.0, &cur, i_lim),
                    c(1.0, &cur, i_lim),
                ],
                LimiterRegime::VoltagePositive => vec![
                    c(1.0, &vd, -v_lim),
                    c(-1.0, &cur, i_lim),
                    c(1.0, &cur, i_lim),
                ],
                LimiterRegime::VoltageNegative => vec![
                    c(-1.0, &vd, -v_lim),
                    c(-1.0, &cur, i_lim),
                    c(1.0, &cur, i_lim),
                ],
                LimiterRegime::CurrentPositive => {
                    vec![
                        Affine::combine(1.0, &vd, -1.0, &vh, 0.0),
                        c(-1.0, &vh, v_lim),
                        c(1.0, &vh, v_lim),
                    ]
                }
                LimiterRegime::CurrentNegative => {
                    vec![
                        Affine::combine(-1.0, &vd, 1.0, &vh, 0.0),
                        c(1.0, &vh, v_lim),
                        c(-1.0, &vh, v_lim),
                    ]
                }
                LimiterRegime::OverCurrentPositive => {
                    vec![c(1.0, &cur, -i_lim), c(-1.0, &vh, -v_lim)]
                }
                LimiterRegime::OverCurrentNegative => {
                    vec![c(-1.0, &cur, -i_lim), c(1.0, &vh, -v_lim)]
                }
            })
            .collect();
        Self {
            n,
            rc,
            v_lim,
            i_lim,
            voltage_demand: vd,
            current: cur,
            hold_voltage: vh,
            boundaries,
            dynamics: [closed, open, hold],
            h,
            levels,
            series_tolerance,
        }
    }

    /// The propagators of dynamics `kind`, built on first use into `cache`.
    fn ladder<'c>(&self, cache: &'c mut [Option<Ladder>; 3], kind: usize) -> Result<&'c Ladder> {
        if cache[kind].is_none() {
            let (a, f) = &self.dynamics[kind];
            cache[kind] = Some(Ladder::new(
                a.as_ref(),
                f.as_ref(),
                self.h,
                self.levels,
                self.series_tolerance,
            )?);
        }
        cache[kind]
            .as_ref()
            .ok_or_else(|| invalid("propagator construction failed".into()))
    }

    /// The regime the drive is in at (x, u) (see the module docs).
    fn classify(&self, x: &[f64], u: &[f64]) -> LimiterRegime {
        let vd = self.voltage_demand.eval(x, u);
        let vc = vd.clamp(-self.v_lim, self.v_lim);
        let i = self.current.eval(x, u);
        let vh = self.hold_voltage.eval(x, u);
        let at = self.i_lim * (1.0 - 1e-10);
        if i >= at && vc > vh {
            if vh >= -self.v_lim {
                LimiterRegime::CurrentPositive
            } else {
                LimiterRegime::OverCurrentPositive
            }
        } else if i <= -at && vc < vh {
            if vh <= self.v_lim {
                LimiterRegime::CurrentNegative
            } else {
                LimiterRegime::OverCurrentNegative
            }
        } else if vd >= self.v_lim {
            LimiterRegime::VoltagePositive
        } else if vd <= -self.v_lim {
            LimiterRegime::VoltageNegative
        } else {
            LimiterRegime::Linear
        }
    }

    fn applied_voltage(&self, regime: LimiterRegime, x: &[f64], u: &[f64]) -> f64 {
        match regime.dynamics() {
            0 => self.voltage_demand.eval(x, u),
            2 => self.hold_voltage.eval(x, u),
            _ => regime.constant_voltage(self.v_lim),
        }
    }

    fn first_violation(&self, regime: LimiterRegime, armed: &[bool], x: &[f64], u: &[f64]) -> bool {
        self.boundaries[regime.index()]
            .iter()
            .zip(armed)
            .any(|(g, &a)| a && g.eval(x, u) < 0.0)
    }
}

/// First zero in \[0, len\] of g(x(s), u(s)) with x(s) the Taylor series and u(s) = u₀ + s u̇:
/// safeguarded Newton on the polynomial Σ_j g_j s^j/j!, g₀ ≥ 0 > g(len).
fn series_root(g: &Affine, series: &Series, u0: &[f64], udot: &[f64], len: f64) -> f64 {
    let coeffs: Vec<f64> = (0..series.len)
        .map(|j| {
            let dx: f64 = g.xs.iter().zip(series.term(j)).map(|(a, b)| a * b).sum();
            let du: f64 = match j {
                0 => g.us.iter().zip(u0).map(|(a, b)| a * b).sum::<f64>() + g.c,
                1 => g.us.iter().zip(udot).map(|(a, b)| a * b).sum(),
                _ => 0.0,
            };
            dx + du
        })
        .collect();
    let poly = |s: f64| -> (f64, f64) {
        let (mut p, mut dp, mut c) = (0.0, 0.0, 1.0);
        for (j, &gj) in coeffs.iter().enumerate() {
            p += c * gj;
            if j + 1 < coeffs.len() {
                dp += c * coeffs[j + 1];
            }
            c *= s / (j + 1) as f64;
        }
        (p, dp)
    };
    let (p0, _) = poly(0.0);
    let (pl, _) = poly(len);
    if !(p0 >= 0.0 && pl < 0.0) {
        // The series disagrees with the exact end values only at rounding level: interpolate.
        let p0 = p0.max(0.0);
        return if pl < 0.0 { len * p0 / (p0 - pl) } else { len };
    }
    let (mut lo, mut hi) = (0.0, len);
    let mut s = len * p0 / (p0 - pl);
    for _ in 0..60 {
        let (p, dp) = poly(s);
        if p >= 0.0 {
            lo = s;
        } else {
            hi = s;
        }
        let mut next = if dp != 0.0 { s - p / dp } else { f64::NAN };
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - s).abs() <= 1e-15 * len || hi - lo <= 1e-15 * len {
            s = next;
            break;
        }
        s = next;
    }
    s
}

/// Simulates the power-limited loop from rest (x = 0) for the command θ_com(t).
///
/// The history is on the grid of `options` (the hold option does not apply: the piecewise-linear
/// command is followed exactly, knots anywhere).
///
/// # Errors
/// Invalid options or command, [`SimError::Chattering`] when regime switches accumulate,
/// [`SimError::Diverged`] on overflow, and matrix-exponential failures.
pub fn simulate_power_limited(
    lp: &PowerLimitedLoop,
    command: &Command,
    options: &SimOptions,
) -> Result<LimitedSimulation> {
    let steps = options.steps()?;
    let h = options.step;
    let theta = command.to_piecewise()?;
    let m = Machine::new(lp, h, options.bisection_levels, options.series_tolerance);
    let mut cache: [Option<Ladder>; 3] = [None, None, None];
    let (n, rc) = (m.n, m.rc);
    let r = rc + 1;
    let p = &lp.plant;
    let ch = lp.command_channels();

    // Output maps y = C x + D_com u + d_V V.
    let c_out = Dense::from_mat(p.c.as_ref());
    let d_com = Dense::from_mat(Mat::from_fn(p.noutputs(), rc, |i, j| p.d[(i, ch[j])]).as_ref());
    let d_v: Vec<f64> = (0..p.noutputs())
        .map(|i| p.d[(i, lp.voltage_input)])
        .collect();
    let has_current_output = p.output_index("current").is_some();

    let mut names = vec!["command".to_string()];
    if rc == 2 {
        names.push("command_rate".into());
    }
    names.push("voltage_applied".into());
    names.push("limiter_regime".into());
    names.extend(p.output_names.iter().cloned());
    if !has_current_output {
        names.push("current".into());
    }
    if options.record_states {
        names.extend(p.state_names.iter().map(|s| format!("state:{s}")));
    }
    let mut hist = TimeHistory::with_names(names, steps + 1);
    let mut y = vec![0.0; p.noutputs()];

    // Knots within `snap` of a time count as at that time (grid times are k·h in floating point).
    let snap = 1e-9 * h;
    let set_command = |t: f64, w: &mut [f64], v: &mut [f64]| {
        let (val, slope) = theta.value_and_slope(t + snap);
        w[0] = val - slope * snap;
        v[0] = slope;
        if rc == 2 {
            w[1] = slope;
            v[1] = 0.0;
        }
    };

    let mut x = vec![0.0; n];
    let mut w = vec![0.0; r];
    let mut v = vec![0.0; r];
    let (mut xe, mut we) = (vec![0.0; n], vec![0.0; r]);
    let (mut xa, mut wa, mut xb, mut wb, mut xt, mut wt) = (
        vec![0.0; n],
        vec![0.0; r],
        vec![0.0; n],
        vec![0.0; r],
        vec![0.0; n],
        vec![0.0; r],
    );
    let mut tmp = vec![0.0; n];
    let mut series = Series::new(n);
    let mut t = 0.0_f64;
    set_command(t, &mut w, &mut v);
    let mut regime = m.classify(&x, &w[..rc]);
    w[rc] = regime.constant_voltage(m.v_lim);
    let mut armed: Vec<bool> = m.boundaries[regime.index()]
        .iter()
        .map(|g| g.eval(&x, &w[..rc]) > 0.0)
        .collect();
    let mut time_in = [0.0_f64; 7];
    let mut switches = Vec::new();

    let mut record = |t: f64,
                      x: &[f64],
                      w: &[f64],
                      regime: LimiterRegime,
                      m: &Machine,
                      hist: &mut TimeHistory| {
        let u = &w[..rc];
        let volt = m.applied_voltage(regime, x, u);
        y.fill(0.0);
        c_out.mul_add_cols(0, x, &mut y);
        d_com.mul_add_cols(0, u, &mut y);
        for (yi, dv) in y.iter_mut().zip(&d_v) {
            *yi += dv * volt;
        }
        // Push straight into the signals, in the order of `names` (no intermediate row).
        hist.time.push(t);
        let mut sig = hist.signals.iter_mut();
        let mut put = |v: f64| {
            if let Some(s) = sig.next() {
                s.values.push(v);
            }
        };
        for &ui in u {
            put(ui);
        }
        put(volt);
        put(regime.code());
        for &yi in y.iter() {
            put(yi);
        }
        if !has_current_output {
            put(x[lp.current_state]);
        }
        if options.record_states {
            for &xi in x {
                put(xi);
            }
        }
    };
    record(t, &x, &w, regime, &m, &mut hist);

    let tiny = snap;
    for k in 0..steps {
        let t_step_end = (k + 1) as f64 * h;
        let mut events = 0usize;
        loop {
            let (seg_end, knot) = match theta.next_knot_after(t + snap) {
                Some(kn) if kn < t_step_end - tiny => (kn, true),
                Some(kn) if kn <= t_step_end + tiny => (t_step_end, true),
                _ => (t_step_end, false),
            };
            let dur = seg_end - t;
            {
                let lad = m.ladder(&mut cache, regime.dynamics())?;
                if (dur - h).abs() <= 1e-12 * h {
                    // The common case, a whole step: one mat-vec, no copies.
                    lad.step(0, &x, &w, &v, &mut xe);
                    for i in 0..r {
                        we[i] = w[i] + dur * v[i];
                    }
                } else {
                    xe.copy_from_slice(&x);
                    we.copy_from_slice(&w);
                    lad.advance(&mut xe, &mut we, &v, dur, &mut tmp, &mut series);
                }
            }
            if !m.first_violation(regime, &armed, &xe, &we[..rc]) {
                time_in[regime.index()] += dur;
                std::mem::swap(&mut x, &mut xe);
                std::mem::swap(&mut w, &mut we);
                t = seg_end;
                for (g, a) in m.boundaries[regime.index()].iter().zip(armed.iter_mut()) {
                    if !*a && g.eval(&x, &w[..rc]) > 0.0 {
                        *a = true;
                    }
                }
                if knot {
                    set_command(t, &mut w, &mut v);
                    let new = m.classify(&x, &w[..rc]);
                    if new != regime {
                        switches.push(RegimeSwitch {
                            time: t,
                            from: regime,
                            to: new,
                        });
                        regime = new;
                        events += 1;
                    }
                    w[rc] = regime.constant_voltage(m.v_lim);
                    armed = m.boundaries[regime.index()]
                        .iter()
                        .map(|g| g.eval(&x, &w[..rc]) > 0.0)
                        .collect();
                }
                if seg_end >= t_step_end {
                    break;
                }
                continue;
            }
            // A switch inside (t, seg_end]: bracket it by dyadic bisection.
            xa.copy_from_slice(&x);
            wa.copy_from_slice(&w);
            xb.copy_from_slice(&xe);
            wb.copy_from_slice(&we);
            let (mut ta, mut tb) = (t, seg_end);
            {
                let lad = m.ladder(&mut cache, regime.dynamics())?;
                for level in 1..=m.levels {
                    let tau = lad.taus[level];
                    if ta + tau >= tb {
                        continue;
                    }
                    lad.step(level, &xa, &wa, &v, &mut xt);
                    for i in 0..r {
                        wt[i] = wa[i] + tau * v[i];
                    }
                    if m.first_violation(regime, &armed, &xt, &wt[..rc]) {
                        xb.copy_from_slice(&xt);
                        wb.copy_from_slice(&wt);
                        tb = ta + tau;
                    } else {
                        xa.copy_from_slice(&xt);
                        wa.copy_from_slice(&wt);
                        ta += tau;
                    }
                }
            }
            // Locate the zero inside [ta, tb] by Newton's method on the Taylor series of each
            // violated switching function (halving the bracket while the series does not
            // converge over it).
            let (s_event, s_past, crossed) = {
                let lad = m.ladder(&mut cache, regime.dynamics())?;
                let bounds = &m.boundaries[regime.index()];
                loop {
                    let len = tb - ta;
                    if lad.series(&xa, &wa, &v, len, &mut series) || len <= 1e-12 * h {
                        break;
                    }
                    let half = 0.5 * len;
                    xt.copy_from_slice(&xa);
                    wt.copy_from_slice(&wa);
                    lad.taylor_advance(&mut xt, &mut wt, &v, half, &mut tmp, &mut series);
                    if m.first_violation(regime, &armed, &xt, &wt[..rc]) {
                        xb.copy_from_slice(&xt);
                        wb.copy_from_slice(&wt);
                        tb = ta + half;
                    } else {
                        xa.copy_from_slice(&xt);
                        wa.copy_from_slice(&wt);
                        ta += half;
                    }
                }
                let len = tb - ta;
                let (mut best, mut crossed) = (f64::INFINITY, 0);
                for (j, (g, &a)) in bounds.iter().zip(&armed).enumerate() {
                    if a && g.eval(&xb, &wb[..rc]) < 0.0 {
                        let root = series_root(g, &series, &wa[..rc], &v[..rc], len);
                        if root < best {
                            best = root;
                            crossed = j;
                        }
                    }
                }
                let s_event = best.clamp(0.0, len);
                (s_event, (s_event + 1e-6 * len).min(len), crossed)
            };
            series.eval(s_event, &mut xe);
            for i in 0..r {
                we[i] = wa[i] + s_event * v[i];
            }
            // The state just past the switch, to classify the regime the trajectory enters.
            series.eval(s_past, &mut xb);
            for i in 0..r {
                wb[i] = wa[i] + s_past * v[i];
            }
            let t_event = ta + s_event;
            time_in[regime.index()] += t_event - t;
            x.copy_from_slice(&xe);
            w.copy_from_slice(&we);
            t = t_event;
            // The new regime is the one the trajectory enters: classify just past the switch.
            let new = m.classify(&xb, &wb[..rc]);
            if new == regime {
                armed[crossed] = false;
                continue;
            }
            events += 1;
            if events > options.max_events_per_step {
                return Err(SimError::Chattering {
                    time: t,
                    max_events: options.max_events_per_step,
                });
            }
            switches.push(RegimeSwitch {
                time: t,
                from: regime,
                to: new,
            });
            regime = new;
            w[rc] = regime.constant_voltage(m.v_lim);
            armed = m.boundaries[regime.index()]
                .iter()
                .map(|g| g.eval(&x, &w[..rc]) > 0.0)
                .collect();
        }
        t = t_step_end;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(SimError::Diverged { time: t });
        }
        record(t, &x, &w, regime, &m, &mut hist);
    }
    let idx = |r: LimiterRegime| time_in[r.index()];
    use LimiterRegime as R;
    Ok(LimitedSimulation {
        history: hist,
        voltage_saturated_time: idx(R::VoltagePositive)
            + idx(R::VoltageNegative)
            + idx(R::OverCurrentPositive)
            + idx(R::OverCurrentNegative),
        current_limited_time: idx(R::CurrentPositive) + idx(R::CurrentNegative),
        over_current_time: idx(R::OverCurrentPositive) + idx(R::OverCurrentNegative),
        switches,
    })
}

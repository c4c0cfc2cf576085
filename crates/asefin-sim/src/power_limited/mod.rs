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
//! That is a current loop of infinite bandwidth, the default. With
//! [`PowerLimits::current_loop_bandwidth`] ω_c the loop is finite: the drive applies the lower
//! (upper) of V_clip and the loop's V_c± = V_hold + K(±I_lim − i), K = ω_c/b_i,V, so that while
//! it acts di/dt = ω_c(±I_lim − i) and the current approaches the limit without passing it; the
//! hold is its limit ω_c → ∞ (docs/theory.md §7.3.2).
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
//!
//! # Where the code is
//! - `limits`: [`PowerLimits`], [`LimiterRegime`] and [`RegimeSwitch`];
//! - `plant`: [`LoopSignals`], [`PowerLimitedLoop`] (structure checks, the unlimited loop);
//! - `affine`: affine functions of (state, command) — V_d, V_hold, i, switching functions;
//! - `machine`: the limiter logic — the three linear dynamics, the regime boundaries,
//!   classification of a state, applied voltage;
//! - `event`: location of a regime switch inside a step (dyadic bracketing, Newton on the
//!   Taylor series);
//! - `simulate`: [`simulate_power_limited`] — the stepping loop, region propagation and the
//!   output assembly ([`LimitedSimulation`]).

pub(crate) mod affine;
pub(crate) mod event;
pub(crate) mod limits;
pub(crate) mod machine;
mod plant;
mod simulate;

pub use limits::{LimiterRegime, PowerLimits, RegimeSwitch};
pub use plant::{LoopSignals, PowerLimitedLoop};
pub use simulate::{LimitedSimulation, simulate_power_limited};

//! Linear simulation by exact discretization: for ẋ = A x + B u, y = C x + D u on the grid
//! t_k = k h,
//!
//! x_{k+1} = Φ x_k + Γ₀ u_k⁺ + Γ₁ (u_{k+1}⁻ − u_k⁺)/h,   y_k = C x_k + D u_k⁺,
//!
//! with Φ, Γ₀, Γ₁ from one matrix exponential of the augmented generator
//! ([`crate::exact`]); Γ₁ is dropped for the zero-order hold. The result is exact (to
//! rounding) at the grid points for commands that the hold reproduces (see [`Hold`]).

use crate::command::{Command, PiecewiseLinear};
use crate::error::{Result, SimError};
use crate::exact::Ladder;
use crate::history::TimeHistory;
use crate::options::{Hold, SimOptions};
use asefin_core::StateSpace;

/// Looks up an input by name, with the available names in the error.
pub(crate) fn input_index(sys: &StateSpace, name: &str) -> Result<usize> {
    sys.input_index(name)
        .ok_or_else(|| SimError::UnknownSignal {
            kind: "input".into(),
            name: name.into(),
            available: sys.input_names.join(", "),
        })
}

/// Looks up an output by name, with the available names in the error.
pub(crate) fn output_index(sys: &StateSpace, name: &str) -> Result<usize> {
    sys.output_index(name)
        .ok_or_else(|| SimError::UnknownSignal {
            kind: "output".into(),
            name: name.into(),
            available: sys.output_names.join(", "),
        })
}

/// Simulates `sys` from x(0) = 0 with the given commands on named inputs (inputs not named
/// are held at zero).
///
/// Records `time`, every input (by its name) and every output (by its name), and the states
/// as `state:<name>` when `options.record_states`.
///
/// ```
/// use asefin_core::{Mat, StateSpace};
/// use asefin_sim::{Command, SimOptions, simulate_linear};
/// // First-order lag 1/(τ s + 1), τ = 0.1 s: step response 1 − e^{−t/τ}.
/// let lag = StateSpace::new(
///     Mat::from_fn(1, 1, |_, _| -10.0),
///     Mat::from_fn(1, 1, |_, _| 10.0),
///     Mat::from_fn(1, 1, |_, _| 1.0),
///     Mat::zeros(1, 1),
/// ).unwrap();
/// let step = Command::Step { amplitude: 1.0, start_time: 0.0 };
/// let h = simulate_linear(&lag, &[("u0", step)], &SimOptions::new(0.5, 0.01)).unwrap();
/// let y = h.signal("y0").unwrap();
/// assert!((y[10] - (1.0 - (-1.0f64).exp())).abs() < 1e-13);
/// ```
///
/// # Errors
/// [`SimError::UnknownSignal`] for an input name that does not exist, invalid options or
/// commands, a failing matrix exponential, [`SimError::Diverged`] on overflow.
pub fn simulate_linear(
    sys: &StateSpace,
    inputs: &[(&str, Command)],
    options: &SimOptions,
) -> Result<TimeHistory> {
    let mut signals = vec![PiecewiseLinear::constant(0.0); sys.ninputs()];
    for (name, cmd) in inputs {
        signals[input_index(sys, name)?] = cmd.to_piecewise()?;
    }
    simulate_linear_piecewise(sys, &signals, options)
}

/// [`simulate_linear`] with one piecewise-linear signal per input, in input order.
///
/// # Errors
/// As [`simulate_linear`]; [`SimError::DimensionMismatch`] when the signal count differs from
/// the input count.
pub fn simulate_linear_piecewise(
    sys: &StateSpace,
    signals: &[PiecewiseLinear],
    options: &SimOptions,
) -> Result<TimeHistory> {
    if signals.len() != sys.ninputs() {
        return Err(SimError::DimensionMismatch {
            what: "input signals of the linear simulation".into(),
            expected: sys.ninputs().to_string(),
            found: signals.len().to_string(),
        });
    }
    let steps = options.steps()?;
    let h = options.step;
    let (n, m, p) = (sys.nstates(), sys.ninputs(), sys.noutputs());
    let ladder = Ladder::new(
        sys.a.as_ref(),
        sys.b.as_ref(),
        h,
        0,
        options.series_tolerance,
    )?;
    let c = crate::exact::Dense::from_mat(sys.c.as_ref());
    let d = crate::exact::Dense::from_mat(sys.d.as_ref());

    let mut names: Vec<String> = Vec::with_capacity(m + p + n);
    names.extend(sys.input_names.iter().cloned());
    names.extend(sys.output_names.iter().cloned());
    if options.record_states {
        names.extend(sys.state_names.iter().map(|s| format!("state:{s}")));
    }
    let mut hist = TimeHistory::with_names(names, steps + 1);

    let mut x = vec![0.0; n];
    let mut x_next = vec![0.0; n];
    let mut u = vec![0.0; m];
    let mut du = vec![0.0; m];
    let mut y = vec![0.0; p];
    for k in 0..=steps {
        let t = k as f64 * h;
        for (ui, s) in u.iter_mut().zip(signals) {
            *ui = s.value_snapped(t, 1e-9 * h);
        }
        y.fill(0.0);
        c.mul_add_cols(0, &x, &mut y);
        d.mul_add_cols(0, &u, &mut y);
        if y.iter().chain(&x).any(|v| !v.is_finite()) {
            return Err(SimError::Diverged { time: t });
        }
        hist.time.push(t);
        let columns = u.iter().chain(&y).chain(if options.record_states {
            x.as_slice()
        } else {
            &[]
        });
        for (sig, &v) in hist.signals.iter_mut().zip(columns) {
            sig.values.push(v);
        }
        if k == steps {
            break;
        }
        match options.hold {
            Hold::Zero => du.fill(0.0),
            Hold::First => {
                let t1 = (k + 1) as f64 * h;
                for ((dui, s), ui) in du.iter_mut().zip(signals).zip(&u) {
                    *dui = (s.value_left_snapped(t1, 1e-9 * h) - ui) / h;
                }
            }
        }
        ladder.step(0, &x, &u, &du, &mut x_next);
        std::mem::swap(&mut x, &mut x_next);
    }
    Ok(hist)
}

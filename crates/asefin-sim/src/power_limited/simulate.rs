//! [`simulate_power_limited`]: the stepping loop of a power-limited run.
//!
//! Each output step is cut at the command knots; each piece is propagated exactly in the
//! current regime ([`Run::propagate`], region propagation by the regime's matrix-exponential
//! propagators); when an armed boundary of the regime is violated at the end of the piece, the
//! switch is located inside it (module `event`), the state moves there and the regime the
//! trajectory enters is classified just past it (module `machine`). The output assembly
//! ([`Recorder`]) writes the command, the applied voltage, the regime code, every plant output
//! and the current on the grid of the options.

use super::event::series_root;
use super::limits::{LimiterRegime, RegimeSwitch};
use super::machine::Machine;
use super::plant::PowerLimitedLoop;
use crate::command::{Command, PiecewiseLinear};
use crate::error::{Result, SimError};
use crate::exact::{Dense, Ladder, Series};
use crate::history::TimeHistory;
use crate::options::SimOptions;
use asefin_core::Mat;
use serde::{Deserialize, Serialize};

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
    /// Total time with the current held at ±I_lim (or the current loop of finite bandwidth
    /// acting) \[s\].
    pub current_limited_time: f64,
    /// Total time in the over-current regimes, the supply unable to hold the current (with the
    /// exact hold |i| > I_lim) \[s\] (normally 0).
    pub over_current_time: f64,
    /// Every regime switch, in time order.
    pub switches: Vec<RegimeSwitch>,
}

/// Output assembly: the history's signal names and the output maps
/// y = C x + D_com u + d_V V, one record per grid time.
struct Recorder {
    c_out: Dense,
    d_com: Dense,
    d_v: Vec<f64>,
    y: Vec<f64>,
    has_current_output: bool,
    current_state: usize,
    record_states: bool,
}

impl Recorder {
    /// The recorder of `lp` and an empty history with room for `steps + 1` records.
    fn new(lp: &PowerLimitedLoop, options: &SimOptions, steps: usize) -> (Self, TimeHistory) {
        let p = &lp.plant;
        let ch = lp.command_channels();
        let rc = ch.len();
        let c_out = Dense::from_mat(p.c.as_ref());
        let d_com =
            Dense::from_mat(Mat::from_fn(p.noutputs(), rc, |i, j| p.d[(i, ch[j])]).as_ref());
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
        let hist = TimeHistory::with_names(names, steps + 1);
        let recorder = Self {
            c_out,
            d_com,
            d_v,
            y: vec![0.0; p.noutputs()],
            has_current_output,
            current_state: lp.current_state,
            record_states: options.record_states,
        };
        (recorder, hist)
    }

    /// Appends the record of time `t` \[s\]: state `x`, command channels `w[..rc]`, regime.
    fn record(
        &mut self,
        t: f64,
        x: &[f64],
        w: &[f64],
        regime: LimiterRegime,
        m: &Machine,
        hist: &mut TimeHistory,
    ) {
        let u = &w[..m.rc];
        let volt = m.applied_voltage(regime, x, u);
        let y = &mut self.y;
        y.fill(0.0);
        self.c_out.mul_add_cols(0, x, y);
        self.d_com.mul_add_cols(0, u, y);
        for (yi, dv) in y.iter_mut().zip(&self.d_v) {
            *yi += dv * volt;
        }
        // Push straight into the signals, in the order of the names (no intermediate row).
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
        if !self.has_current_output {
            put(x[self.current_state]);
        }
        if self.record_states {
            for &xi in x {
                put(xi);
            }
        }
    }
}

/// The command channels at time `t`: value and slope of θ_com (and θ̇_com with its zero
/// slope when the plant has that input), knots within `snap` of `t` counted as reached (grid
/// times are k·h in floating point).
fn set_command(
    theta: &PiecewiseLinear,
    snap: f64,
    rc: usize,
    t: f64,
    w: &mut [f64],
    v: &mut [f64],
) {
    let (val, slope) = theta.value_and_slope(t + snap);
    w[0] = val - slope * snap;
    v[0] = slope;
    if rc == 2 {
        w[1] = slope;
        v[1] = 0.0;
    }
}

/// The state of a run: x, the forcing channels w = [command channels, constant voltage] and
/// their slopes v, the regime with its armed boundaries, and the work vectors.
struct Run {
    m: Machine,
    cache: [Option<Ladder>; 3],
    x: Vec<f64>,
    w: Vec<f64>,
    v: Vec<f64>,
    /// State and forcing at the end of the piece (then at the switch).
    xe: Vec<f64>,
    we: Vec<f64>,
    xa: Vec<f64>,
    wa: Vec<f64>,
    /// State and forcing at the bracket's end (then just past the switch).
    xb: Vec<f64>,
    wb: Vec<f64>,
    xt: Vec<f64>,
    wt: Vec<f64>,
    tmp: Vec<f64>,
    series: Series,
    t: f64,
    regime: LimiterRegime,
    armed: Vec<bool>,
    time_in: [f64; 7],
    switches: Vec<RegimeSwitch>,
}

impl Run {
    /// A run from rest at t = 0 with the command channels set from `theta`.
    fn new(m: Machine, theta: &PiecewiseLinear, snap: f64) -> Self {
        let (n, r) = (m.n, m.rc + 1);
        let mut run = Self {
            cache: [None, None, None],
            x: vec![0.0; n],
            w: vec![0.0; r],
            v: vec![0.0; r],
            xe: vec![0.0; n],
            we: vec![0.0; r],
            xa: vec![0.0; n],
            wa: vec![0.0; r],
            xb: vec![0.0; n],
            wb: vec![0.0; r],
            xt: vec![0.0; n],
            wt: vec![0.0; r],
            tmp: vec![0.0; n],
            series: Series::new(n),
            t: 0.0,
            regime: LimiterRegime::Linear,
            armed: Vec::new(),
            time_in: [0.0; 7],
            switches: Vec::new(),
            m,
        };
        set_command(theta, snap, run.m.rc, run.t, &mut run.w, &mut run.v);
        run.regime = run.m.classify(&run.x, &run.w[..run.m.rc]);
        run.rearm();
        run
    }

    /// Sets the constant voltage of the regime and arms the boundaries that hold (g > 0).
    fn rearm(&mut self) {
        let rc = self.m.rc;
        self.w[rc] = self.m.constant_voltage(self.regime);
        self.armed = self.m.boundaries[self.regime.index()]
            .iter()
            .map(|g| g.eval(&self.x, &self.w[..rc]) > 0.0)
            .collect();
    }

    /// Propagates (x, w) over `dur` \[s\] in the current regime into (xe, we).
    fn propagate(&mut self, dur: f64) -> Result<()> {
        let h = self.m.h;
        let lad = self.m.ladder(&mut self.cache, self.regime.dynamics())?;
        if (dur - h).abs() <= 1e-12 * h {
            // The common case, a whole step: one mat-vec, no copies.
            lad.step(0, &self.x, &self.w, &self.v, &mut self.xe);
            for i in 0..self.w.len() {
                self.we[i] = self.w[i] + dur * self.v[i];
            }
        } else {
            self.xe.copy_from_slice(&self.x);
            self.we.copy_from_slice(&self.w);
            lad.advance(
                &mut self.xe,
                &mut self.we,
                &self.v,
                dur,
                &mut self.tmp,
                &mut self.series,
            );
        }
        Ok(())
    }

    /// Whether an armed boundary of the regime is violated at (xe, we).
    fn end_violates(&self) -> bool {
        self.m
            .first_violation(self.regime, &self.armed, &self.xe, &self.we[..self.m.rc])
    }

    /// Accepts the piece of `dur` \[s\] ending at `seg_end` \[s\]: (x, w) = (xe, we), and arms
    /// the boundaries that have become positive.
    fn accept(&mut self, dur: f64, seg_end: f64) {
        let rc = self.m.rc;
        self.time_in[self.regime.index()] += dur;
        std::mem::swap(&mut self.x, &mut self.xe);
        std::mem::swap(&mut self.w, &mut self.we);
        self.t = seg_end;
        for (g, a) in self.m.boundaries[self.regime.index()]
            .iter()
            .zip(self.armed.iter_mut())
        {
            if !*a && g.eval(&self.x, &self.w[..rc]) > 0.0 {
                *a = true;
            }
        }
    }

    /// At a command knot: the new command channels, and the regime the drive is in with them
    /// (a switch counted in `events` when it changes).
    fn at_knot(&mut self, theta: &PiecewiseLinear, snap: f64, events: &mut usize) {
        let rc = self.m.rc;
        set_command(theta, snap, rc, self.t, &mut self.w, &mut self.v);
        let new = self.m.classify(&self.x, &self.w[..rc]);
        if new != self.regime {
            self.switch_to(new);
            *events += 1;
        }
        self.rearm();
    }

    /// Records the switch at the current time and enters regime `new`.
    fn switch_to(&mut self, new: LimiterRegime) {
        self.switches.push(RegimeSwitch {
            time: self.t,
            from: self.regime,
            to: new,
        });
        self.regime = new;
    }

    /// Locates the first switch in (t, seg_end] (module `event`): returns its time \[s\] and
    /// the index of the boundary crossed; (xe, we) hold the state there and (xb, wb) the state
    /// just past it.
    fn locate_switch(&mut self, seg_end: f64) -> Result<(f64, usize)> {
        let (m, rc, r) = (&self.m, self.m.rc, self.m.rc + 1);
        // A switch inside (t, seg_end]: bracket it by dyadic bisection.
        self.xa.copy_from_slice(&self.x);
        self.wa.copy_from_slice(&self.w);
        self.xb.copy_from_slice(&self.xe);
        self.wb.copy_from_slice(&self.we);
        let (mut ta, mut tb) = (self.t, seg_end);
        let (regime, armed, v) = (self.regime, &self.armed, &self.v);
        let lad = m.ladder(&mut self.cache, regime.dynamics())?;
        for level in 1..=m.levels {
            let tau = lad.taus[level];
            if ta + tau >= tb {
                continue;
            }
            lad.step(level, &self.xa, &self.wa, v, &mut self.xt);
            for i in 0..r {
                self.wt[i] = self.wa[i] + tau * v[i];
            }
            if m.first_violation(regime, armed, &self.xt, &self.wt[..rc]) {
                self.xb.copy_from_slice(&self.xt);
                self.wb.copy_from_slice(&self.wt);
                tb = ta + tau;
            } else {
                self.xa.copy_from_slice(&self.xt);
                self.wa.copy_from_slice(&self.wt);
                ta += tau;
            }
        }
        // Locate the zero inside [ta, tb] by Newton's method on the Taylor series of each
        // violated switching function (halving the bracket while the series does not
        // converge over it).
        let bounds = &m.boundaries[regime.index()];
        let series = &mut self.series;
        loop {
            let len = tb - ta;
            if lad.series(&self.xa, &self.wa, v, len, series) || len <= 1e-12 * m.h {
                break;
            }
            let half = 0.5 * len;
            self.xt.copy_from_slice(&self.xa);
            self.wt.copy_from_slice(&self.wa);
            lad.taylor_advance(&mut self.xt, &mut self.wt, v, half, &mut self.tmp, series);
            if m.first_violation(regime, armed, &self.xt, &self.wt[..rc]) {
                self.xb.copy_from_slice(&self.xt);
                self.wb.copy_from_slice(&self.wt);
                tb = ta + half;
            } else {
                self.xa.copy_from_slice(&self.xt);
                self.wa.copy_from_slice(&self.wt);
                ta += half;
            }
        }
        let len = tb - ta;
        let (mut best, mut crossed) = (f64::INFINITY, 0);
        for (j, (g, &a)) in bounds.iter().zip(armed).enumerate() {
            if a && g.eval(&self.xb, &self.wb[..rc]) < 0.0 {
                let root = series_root(g, series, &self.wa[..rc], &v[..rc], len);
                if root < best {
                    best = root;
                    crossed = j;
                }
            }
        }
        let s_event = best.clamp(0.0, len);
        let s_past = (s_event + 1e-6 * len).min(len);
        series.eval(s_event, &mut self.xe);
        for i in 0..r {
            self.we[i] = self.wa[i] + s_event * v[i];
        }
        // The state just past the switch, to classify the regime the trajectory enters.
        series.eval(s_past, &mut self.xb);
        for i in 0..r {
            self.wb[i] = self.wa[i] + s_past * v[i];
        }
        Ok((ta + s_event, crossed))
    }

    /// Moves the run to the switch at `t_event` \[s\] found by [`Run::locate_switch`].
    fn move_to_switch(&mut self, t_event: f64) {
        self.time_in[self.regime.index()] += t_event - self.t;
        self.x.copy_from_slice(&self.xe);
        self.w.copy_from_slice(&self.we);
        self.t = t_event;
    }

    /// The result: history and the times in each group of regimes.
    fn finish(self, history: TimeHistory) -> LimitedSimulation {
        let idx = |r: LimiterRegime| self.time_in[r.index()];
        use LimiterRegime as R;
        LimitedSimulation {
            history,
            voltage_saturated_time: idx(R::VoltagePositive)
                + idx(R::VoltageNegative)
                + idx(R::OverCurrentPositive)
                + idx(R::OverCurrentNegative),
            current_limited_time: idx(R::CurrentPositive) + idx(R::CurrentNegative),
            over_current_time: idx(R::OverCurrentPositive) + idx(R::OverCurrentNegative),
            switches: self.switches,
        }
    }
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
    let (mut recorder, mut hist) = Recorder::new(lp, options, steps);
    // Knots within `snap` of a time count as at that time (grid times are k·h in floating point).
    let snap = 1e-9 * h;
    let mut run = Run::new(m, &theta, snap);
    recorder.record(run.t, &run.x, &run.w, run.regime, &run.m, &mut hist);

    let tiny = snap;
    for k in 0..steps {
        let t_step_end = (k + 1) as f64 * h;
        let mut events = 0usize;
        loop {
            let (seg_end, knot) = match theta.next_knot_after(run.t + snap) {
                Some(kn) if kn < t_step_end - tiny => (kn, true),
                Some(kn) if kn <= t_step_end + tiny => (t_step_end, true),
                _ => (t_step_end, false),
            };
            let dur = seg_end - run.t;
            run.propagate(dur)?;
            if !run.end_violates() {
                run.accept(dur, seg_end);
                if knot {
                    run.at_knot(&theta, snap, &mut events);
                }
                if seg_end >= t_step_end {
                    break;
                }
                continue;
            }
            let (t_event, crossed) = run.locate_switch(seg_end)?;
            run.move_to_switch(t_event);
            // The new regime is the one the trajectory enters: classify just past the switch.
            let new = run.m.classify(&run.xb, &run.wb[..run.m.rc]);
            if new == run.regime {
                run.armed[crossed] = false;
                continue;
            }
            events += 1;
            if events > options.max_events_per_step {
                return Err(SimError::Chattering {
                    time: run.t,
                    max_events: options.max_events_per_step,
                });
            }
            run.switch_to(new);
            run.rearm();
        }
        run.t = t_step_end;
        if run.x.iter().any(|v| !v.is_finite()) {
            return Err(SimError::Diverged { time: run.t });
        }
        recorder.record(run.t, &run.x, &run.w, run.regime, &run.m, &mut hist);
    }
    Ok(run.finish(hist))
}

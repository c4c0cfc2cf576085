//! The limiter logic of a run ([`Machine`]): the three linear dynamics (closed V = V_d,
//! open V = constant, current hold V = V_hold, or the current loop's V_c = V_hold +
//! K(±I_lim − i) when its bandwidth is finite) with their propagators built on first use,
//! the boundaries g > 0 of each regime, the classification of a state into the regime the
//! drive is in (the limiter semantics of the [`super`] module docs) and the applied voltage.

use super::affine::Affine;
use super::limits::{LimiterRegime, REGIMES};
use super::plant::{PowerLimitedLoop, invalid};
use crate::error::Result;
use crate::exact::Ladder;
use asefin_core::Mat;

/// Everything the stepping loop needs, built once per run.
pub(super) struct Machine {
    pub(super) n: usize,
    pub(super) rc: usize,
    pub(super) v_lim: f64,
    pub(super) i_lim: f64,
    pub(super) voltage_demand: Affine,
    pub(super) current: Affine,
    pub(super) hold_voltage: Affine,
    /// The current regimes' applied voltage V_c± = V_hold + K(±I_lim − i) (V_hold for the
    /// exact hold, K = 0).
    pub(super) loop_voltage: [Affine; 2],
    /// The current loop's gain K \[V/A\] (0: the exact hold).
    pub(super) loop_gain: f64,
    /// Boundaries g > 0 of each regime (index = LimiterRegime::index).
    pub(super) boundaries: Vec<Vec<Affine>>,
    /// (A, F) of the three dynamics.
    pub(super) dynamics: [(Mat<f64>, Mat<f64>); 3],
    pub(super) h: f64,
    pub(super) levels: usize,
    pub(super) series_tolerance: f64,
}

impl Machine {
    pub(super) fn new(lp: &PowerLimitedLoop, h: f64, levels: usize, series_tolerance: f64) -> Self {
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
        let loop_gain = lp.current_loop_gain().unwrap_or(0.0);
        let loop_voltage = loop_voltages(&vh, &cur, i_lim, loop_gain);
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
        // V = V_c± (its constant ±K I_lim through the constant-voltage channel; none for the
        // exact hold, whose propagator stays that of V = V_hold).
        let vc = &loop_voltage[0];
        let hold = (
            Mat::from_fn(n, n, |i, j| p.a[(i, j)] + bcol(i) * vc.xs[j]),
            Mat::from_fn(n, rc + 1, |i, j| {
                if j < rc {
                    p.b[(i, ch[j])] + bcol(i) * vc.us[j]
                } else if loop_gain > 0.0 {
                    bcol(i)
                } else {
                    0.0
                }
            }),
        );
        let boundaries = regime_boundaries(&vd, &vh, &cur, v_lim, i_lim, loop_gain);
        Self {
            n,
            rc,
            v_lim,
            i_lim,
            voltage_demand: vd,
            current: cur,
            hold_voltage: vh,
            loop_voltage,
            loop_gain,
            boundaries,
            dynamics: [closed, open, hold],
            h,
            levels,
            series_tolerance,
        }
    }

    /// The propagators of dynamics `kind`, built on first use into `cache`.
    pub(super) fn ladder<'c>(
        &self,
        cache: &'c mut [Option<Ladder>; 3],
        kind: usize,
    ) -> Result<&'c Ladder> {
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
    pub(super) fn classify(&self, x: &[f64], u: &[f64]) -> LimiterRegime {
        limiter_regime(
            self.voltage_demand.eval(x, u),
            self.current.eval(x, u),
            self.hold_voltage.eval(x, u),
            self.v_lim,
            self.i_lim,
            self.loop_gain,
        )
    }

    /// The current regime's loop voltage V_c± (`None` outside the current regimes).
    fn loop_voltage_of(&self, regime: LimiterRegime) -> Option<&Affine> {
        match regime {
            LimiterRegime::CurrentPositive => Some(&self.loop_voltage[0]),
            LimiterRegime::CurrentNegative => Some(&self.loop_voltage[1]),
            _ => None,
        }
    }

    /// The constant of the regime's constant-voltage channel \[V\]: the rail of the open
    /// regimes, ±K I_lim of the current regimes, 0 for `Linear`.
    pub(super) fn constant_voltage(&self, regime: LimiterRegime) -> f64 {
        self.loop_voltage_of(regime)
            .map_or_else(|| regime.constant_voltage(self.v_lim), |v| v.c)
    }

    pub(super) fn applied_voltage(&self, regime: LimiterRegime, x: &[f64], u: &[f64]) -> f64 {
        match (regime.dynamics(), self.loop_voltage_of(regime)) {
            (0, _) => self.voltage_demand.eval(x, u),
            (_, Some(v)) => v.eval(x, u),
            _ => regime.constant_voltage(self.v_lim),
        }
    }

    pub(super) fn first_violation(
        &self,
        regime: LimiterRegime,
        armed: &[bool],
        x: &[f64],
        u: &[f64],
    ) -> bool {
        self.boundaries[regime.index()]
            .iter()
            .zip(armed)
            .any(|(g, &a)| a && g.eval(x, u) < 0.0)
    }
}

/// The regime of the drive (the limiter semantics of the module docs) for the demanded
/// voltage `vd` \[V\], the armature current `i` \[A\] and the hold voltage `vh` \[V\], with
/// the limits `v_lim` \[V\] and `i_lim` \[A\] and the current loop's gain `loop_gain` K
/// \[V/A\] (0: the exact hold, shared with the nonlinear loop's drive). With a finite loop the
/// current regimes are entered when the clipped demand passes the loop's voltage
/// V_c± = V_hold + K(±I_lim − i); with the exact hold, when |i| reaches I_lim and the clipped
/// demand would drive it further.
pub(crate) fn limiter_regime(
    vd: f64,
    i: f64,
    vh: f64,
    v_lim: f64,
    i_lim: f64,
    loop_gain: f64,
) -> LimiterRegime {
    let vc = vd.clamp(-v_lim, v_lim);
    let (v_pos, v_neg) = (vh + loop_gain * (i_lim - i), vh - loop_gain * (i_lim + i));
    let (positive, negative) = if loop_gain > 0.0 {
        (vc > v_pos, vc < v_neg)
    } else {
        let at = i_lim * (1.0 - 1e-10);
        (i >= at && vc > vh, i <= -at && vc < vh)
    };
    if positive {
        if v_pos >= -v_lim {
            LimiterRegime::CurrentPositive
        } else {
            LimiterRegime::OverCurrentPositive
        }
    } else if negative {
        if v_neg <= v_lim {
            LimiterRegime::CurrentNegative
        } else {
            LimiterRegime::OverCurrentNegative
        }
    } else if vd >= v_lim {
        LimiterRegime::VoltagePositive
    } else if vd <= -v_lim {
        LimiterRegime::VoltageNegative
    } else {
        LimiterRegime::Linear
    }
}

/// The current regimes' voltages V_c± = V_hold + K(±I_lim − i) from the hold voltage `vh`, the
/// current `cur`, the limit I_lim \[A\] and the loop's gain K \[V/A\] (V_hold for K = 0).
fn loop_voltages(vh: &Affine, cur: &Affine, i_lim: f64, loop_gain: f64) -> [Affine; 2] {
    [
        Affine::combine(1.0, vh, -loop_gain, cur, loop_gain * i_lim),
        Affine::combine(1.0, vh, -loop_gain, cur, -loop_gain * i_lim),
    ]
}

/// The boundaries g > 0 of each regime (index = [`LimiterRegime::index`]): the switching
/// functions of the limiter semantics, from the demanded voltage `vd`, the hold voltage `vh`
/// and the current `cur`, with the limits V_lim \[V\] and I_lim \[A\] and the current loop's
/// gain `loop_gain` K \[V/A\] (0: the exact hold).
///
/// Outside the current regimes the drive stays out of the positive one while
/// (I_lim − i) + (V_hold − V_x)/K > 0 and out of the negative one while
/// (I_lim + i) + (V_x − V_hold)/K > 0, V_x the clipped demand (V_d or a rail); with the exact
/// hold (1/K = 0) these are I_lim ∓ i > 0. Inside, the drive applies V_c± and leaves when the
/// demand or a rail passes it.
pub(crate) fn regime_boundaries(
    vd: &Affine,
    vh: &Affine,
    cur: &Affine,
    v_lim: f64,
    i_lim: f64,
    loop_gain: f64,
) -> Vec<Vec<Affine>> {
    // α f + c (f's own constant included).
    let lin = |alpha: f64, f: &Affine, c: f64| Affine::combine(alpha, f, 0.0, f, c);
    let inv = if loop_gain > 0.0 {
        1.0 / loop_gain
    } else {
        0.0
    };
    let [v_pos, v_neg] = loop_voltages(vh, cur, i_lim, loop_gain);
    // Out of the positive (negative) current regime, with V_x = α_x vd + c_x.
    let out_pos = |alpha_x: f64, c_x: f64| {
        let g = Affine::combine(-1.0, cur, inv, vh, i_lim - inv * c_x);
        Affine::combine(1.0, &g, -inv * alpha_x, vd, 0.0)
    };
    let out_neg = |alpha_x: f64, c_x: f64| {
        let g = Affine::combine(1.0, cur, -inv, vh, i_lim + inv * c_x);
        Affine::combine(1.0, &g, inv * alpha_x, vd, 0.0)
    };
    REGIMES
        .iter()
        .map(|r| match r {
            LimiterRegime::Linear => vec![
                lin(-1.0, vd, v_lim),
                lin(1.0, vd, v_lim),
                out_pos(1.0, 0.0),
                out_neg(1.0, 0.0),
            ],
            LimiterRegime::VoltagePositive => vec![
                lin(1.0, vd, -v_lim),
                out_pos(0.0, v_lim),
                out_neg(0.0, v_lim),
            ],
            LimiterRegime::VoltageNegative => vec![
                lin(-1.0, vd, -v_lim),
                out_pos(0.0, -v_lim),
                out_neg(0.0, -v_lim),
            ],
            LimiterRegime::CurrentPositive => vec![
                Affine::combine(1.0, vd, -1.0, &v_pos, 0.0),
                lin(-1.0, &v_pos, v_lim),
                lin(1.0, &v_pos, v_lim),
            ],
            LimiterRegime::CurrentNegative => vec![
                Affine::combine(-1.0, vd, 1.0, &v_neg, 0.0),
                lin(1.0, &v_neg, v_lim),
                lin(-1.0, &v_neg, v_lim),
            ],
            LimiterRegime::OverCurrentPositive => {
                vec![
                    lin(-1.0, &out_pos(0.0, -v_lim), 0.0),
                    lin(-1.0, &v_pos, -v_lim),
                ]
            }
            LimiterRegime::OverCurrentNegative => {
                vec![
                    lin(-1.0, &out_neg(0.0, v_lim), 0.0),
                    lin(1.0, &v_neg, -v_lim),
                ]
            }
        })
        .collect()
}

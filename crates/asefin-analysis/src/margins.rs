//! Stability of a SISO loop L(s) under negative unity feedback u = r − y: gain and phase
//! margins with their crossover frequencies, the Nyquist criterion and the closed-loop
//! eigenvalues.
//!
//! - Gain crossover ω_gc: |L(iω_gc)| = 1; phase margin PM = 180° + ∠L(iω_gc), wrapped to
//!   (−180°, 180°].
//! - Phase crossover ω_pc: ∠L(iω_pc) = ±180° (mod 360°); gain margin GM = −20 log₁₀|L(iω_pc)| dB.
//!   Crossovers are bracketed on a log grid (plus the open-loop pole frequencies) and refined
//!   by Brent's method in ln ω.
//! - Nyquist: along s = σ₀ + iω (σ₀ = 10⁻⁸·max(1, max|pole|) > 0, i.e. imaginary-axis poles
//!   indented to the right), Z = P + N with N the clockwise encirclements of −1 by L,
//!   N = −Δarg(1 + L)/2π over ω ∈ (−∞, ∞) (twice the half-line by conjugate symmetry), P the
//!   open-loop poles with Re > σ₀. The phase increments are kept below π/6 by adaptive
//!   subdivision, so sharp resonances are not skipped.
//! - Eigenvalues: A_cl = A − B (1 + D)⁻¹ C. They decide; the margin rule (GM > 0 dB and
//!   PM > 0° for an open-loop stable L) and the Nyquist count are reported beside them.

use crate::error::{AnalysisError, Result, check_positive};
use crate::roots::brent;
use asefin_core::linalg;
use asefin_core::{Mat, StateSpace, c64};
use asefin_statespace::{FrequencyResponse, FrequencyResponseWorkspace};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::f64::consts::PI;

/// Options of the margin computation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MarginOptions {
    /// Lowest grid frequency \[rad/s\]; default 10⁻³ × the smallest nonzero pole magnitude.
    pub omega_min: Option<f64>,
    /// Highest grid frequency \[rad/s\]; default 10³ × the largest pole magnitude.
    pub omega_max: Option<f64>,
    /// Log-grid density [points per decade].
    pub points_per_decade: usize,
    /// Relative tolerance of refined crossover frequencies [-].
    pub relative_tolerance: f64,
}

impl Default for MarginOptions {
    fn default() -> Self {
        Self {
            omega_min: None,
            omega_max: None,
            points_per_decade: 200,
            relative_tolerance: 1e-10,
        }
    }
}

/// A gain crossover |L| = 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GainCrossover {
    /// Crossover frequency ω_gc \[rad/s\].
    pub omega: f64,
    /// Crossover frequency \[Hz\].
    pub frequency_hz: f64,
    /// Phase margin 180° + ∠L(iω_gc) in (−180°, 180°] \[deg\].
    pub phase_margin_deg: f64,
}

/// A phase crossover ∠L = ±180° (mod 360°).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhaseCrossover {
    /// Crossover frequency ω_pc \[rad/s\].
    pub omega: f64,
    /// Crossover frequency \[Hz\].
    pub frequency_hz: f64,
    /// Gain margin −20 log₁₀|L(iω_pc)| \[dB\] (positive: the loop gain may rise by this much).
    pub gain_margin_db: f64,
}

/// Gain and phase margins of a loop.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Margins {
    /// The gain margin of smallest magnitude over all phase crossovers \[dB\].
    pub gain_margin_db: Option<f64>,
    /// Its phase-crossover frequency \[rad/s\].
    pub phase_crossover_omega: Option<f64>,
    /// The phase margin of smallest magnitude over all gain crossovers \[deg\].
    pub phase_margin_deg: Option<f64>,
    /// Its gain-crossover frequency \[rad/s\].
    pub gain_crossover_omega: Option<f64>,
    /// Every gain crossover found, ascending in ω.
    pub gain_crossovers: Vec<GainCrossover>,
    /// Every phase crossover found, ascending in ω.
    pub phase_crossovers: Vec<PhaseCrossover>,
}

/// Stability verdicts of a SISO loop under negative unity feedback.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoopStability {
    /// Gain and phase margins.
    pub margins: Margins,
    /// Open-loop poles with Re > σ₀ (P of the Nyquist criterion).
    pub open_loop_rhp_poles: usize,
    /// Clockwise encirclements of −1 by L(σ₀ + iω), ω ∈ (−∞, ∞) (N).
    pub nyquist_encirclements: i64,
    /// Closed-loop right-half-plane poles predicted by Nyquist, Z = P + N.
    pub nyquist_closed_loop_rhp_poles: i64,
    /// Closed-loop poles, eigenvalues of A − B(1 + D)⁻¹C [1/s].
    pub closed_loop_poles: Vec<c64>,
    /// Closed-loop poles with Re ≥ 0 (from the eigenvalues).
    pub closed_loop_rhp_poles: usize,
    /// Largest real part of the closed-loop poles [1/s].
    pub closed_loop_max_real_part: f64,
    /// The margin rule's verdict (GM > 0 dB and PM > 0°); `None` when it does not apply
    /// (open loop unstable).
    pub margin_rule_stable: Option<bool>,
    /// The verdict: all closed-loop eigenvalues have Re < 0.
    pub stable: bool,
    /// True when the Nyquist count and (where it applies) the margin rule agree with the
    /// eigenvalues.
    pub consistent: bool,
    /// Explanations of any disagreement.
    pub notes: Vec<String>,
}

fn wrap_deg(x: f64) -> f64 {
    let mut y = x % 360.0;
    if y > 180.0 {
        y -= 360.0;
    } else if y <= -180.0 {
        y += 360.0;
    }
    y
}

fn log_grid(omega_min: f64, omega_max: f64, per_decade: usize, extra: &[f64]) -> Vec<f64> {
    let decades = (omega_max / omega_min).log10();
    let n = ((decades * per_decade as f64).ceil() as usize).max(2);
    let mut g: Vec<f64> = (0..=n)
        .map(|i| omega_min * 10f64.powf(decades * i as f64 / n as f64))
        .collect();
    g.extend(
        extra
            .iter()
            .copied()
            .filter(|w| *w > omega_min && *w < omega_max),
    );
    g.sort_by(f64::total_cmp);
    g.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs());
    g
}

/// Gain and phase margins of the loop frequency response `response(ω) = L(iω)` on a log grid
/// from `omega_min` to `omega_max` \[rad/s\] (plus `extra_frequencies`, e.g. resonances).
///
/// ```
/// use asefin_analysis::{margins_from_response, MarginOptions};
/// use asefin_core::c64;
/// // L(s) = 4 / (s + 1)³: phase crossover at ω = √3, GM = 20 log₁₀ 2 dB.
/// let l = |w: f64| Ok(c64::new(4.0, 0.0) / (c64::new(1.0, w)).powi(3));
/// let m = margins_from_response(l, 1e-3, 1e3, &[], &MarginOptions::default()).unwrap();
/// assert!((m.phase_crossover_omega.unwrap() - 3f64.sqrt()).abs() < 1e-8);
/// assert!((m.gain_margin_db.unwrap() - 20.0 * 2f64.log10()).abs() < 1e-8);
/// ```
///
/// # Errors
/// A bad frequency range, or the response's error.
pub fn margins_from_response<F>(
    response: F,
    omega_min: f64,
    omega_max: f64,
    extra_frequencies: &[f64],
    options: &MarginOptions,
) -> Result<Margins>
where
    F: Fn(f64) -> Result<c64>,
{
    check_positive(omega_min, "lowest margin frequency [rad/s]")?;
    if !(omega_max.is_finite() && omega_max > omega_min) {
        return Err(AnalysisError::InvalidValue {
            what: "highest margin frequency [rad/s]".into(),
            value: omega_max,
            expected: format!("a finite value > omega_min = {omega_min}"),
        });
    }
    if options.points_per_decade == 0 {
        return Err(AnalysisError::InvalidValue {
            what: "points per decade".into(),
            value: 0.0,
            expected: "≥ 1".into(),
        });
    }
    let grid = log_grid(
        omega_min,
        omega_max,
        options.points_per_decade,
        extra_frequencies,
    );
    let values: Vec<c64> = grid.iter().map(|&w| response(w)).collect::<Result<_>>()?;
    let tol = options.relative_tolerance.max(1e-15);
    let mut gain_crossovers = Vec::new();
    let mut phase_crossovers = Vec::new();
    let mut unwrapped = Vec::with_capacity(values.len());
    for (i, v) in values.iter().enumerate() {
        let ph = v.im.atan2(v.re).to_degrees();
        if i == 0 {
            unwrapped.push(ph);
        } else {
            let prev: f64 = unwrapped[i - 1];
            unwrapped.push(prev + wrap_deg(ph - prev));
        }
    }
    // The root ω of `f(ω)` between `wa` and `wb`, found in ln ω, and the response there.
    let crossing = |f: &dyn Fn(c64) -> f64, wa: f64, wb: f64| -> Result<(f64, c64)> {
        let x = brent(|x| Ok(f(response(x.exp())?)), wa.ln(), wb.ln(), tol)?;
        let w = x.exp();
        Ok((w, response(w)?))
    };
    for i in 0..grid.len() - 1 {
        let (wa, wb) = (grid[i], grid[i + 1]);
        let (la, lb) = (values[i].norm().ln(), values[i + 1].norm().ln());
        if la.is_finite() && lb.is_finite() && la.signum() != lb.signum() {
            let (w, v) = crossing(&|v| v.norm().ln(), wa, wb)?;
            gain_crossovers.push(GainCrossover {
                omega: w,
                frequency_hz: w / (2.0 * PI),
                phase_margin_deg: wrap_deg(180.0 + v.im.atan2(v.re).to_degrees()),
            });
        }
        let (pa, pb) = (unwrapped[i], unwrapped[i + 1]);
        let (lo, hi) = (pa.min(pb), pa.max(pb));
        let m_lo = ((lo - 180.0) / 360.0).ceil() as i64;
        let m_hi = ((hi - 180.0) / 360.0).floor() as i64;
        for m in m_lo..=m_hi {
            let line = 180.0 + 360.0 * m as f64;
            if line <= lo || line >= hi {
                continue;
            }
            let (w, v) = crossing(&|v| wrap_deg(v.im.atan2(v.re).to_degrees() - line), wa, wb)?;
            phase_crossovers.push(PhaseCrossover {
                omega: w,
                frequency_hz: w / (2.0 * PI),
                gain_margin_db: -20.0 * v.norm().log10(),
            });
        }
    }
    let gm = phase_crossovers
        .iter()
        .min_by(|a, b| a.gain_margin_db.abs().total_cmp(&b.gain_margin_db.abs()));
    let pm = gain_crossovers.iter().min_by(|a, b| {
        a.phase_margin_deg
            .abs()
            .total_cmp(&b.phase_margin_deg.abs())
    });
    Ok(Margins {
        gain_margin_db: gm.map(|c| c.gain_margin_db),
        phase_crossover_omega: gm.map(|c| c.omega),
        phase_margin_deg: pm.map(|c| c.phase_margin_deg),
        gain_crossover_omega: pm.map(|c| c.omega),
        gain_crossovers,
        phase_crossovers,
    })
}

/// SISO frequency response L(s) through asefin-statespace's evaluator (one Hessenberg
/// reduction, O(n²) per frequency, no allocation per evaluation).
struct SisoResponse {
    response: FrequencyResponse,
    buffers: RefCell<(Mat<c64>, FrequencyResponseWorkspace)>,
}

impl SisoResponse {
    fn new(g: &StateSpace) -> Result<Self> {
        let response = FrequencyResponse::new(g)?;
        let ws = response.workspace();
        Ok(Self {
            response,
            buffers: RefCell::new((Mat::zeros(1, 1), ws)),
        })
    }

    fn eval(&self, s: c64) -> Result<c64> {
        let mut guard = self.buffers.borrow_mut();
        let (out, ws) = &mut *guard;
        self.response.eval_s_into(s, out.as_mut(), ws)?;
        Ok(out[(0, 0)])
    }
}

/// Phase change of `z(ω)` from `wa` to `wb`, subdividing while a step exceeds π/6.
fn phase_walk<F: Fn(f64) -> Result<c64>>(
    z: &F,
    wa: f64,
    za: c64,
    wb: f64,
    zb: c64,
    depth: usize,
) -> Result<f64> {
    let d = (zb / za).arg();
    if d.abs() <= PI / 6.0 || depth == 0 {
        return Ok(d);
    }
    let wm = if wa > 0.0 {
        (wa * wb).sqrt()
    } else {
        0.5 * (wa + wb)
    };
    let zm = z(wm)?;
    Ok(phase_walk(z, wa, za, wm, zm, depth - 1)? + phase_walk(z, wm, zm, wb, zb, depth - 1)?)
}

/// Gain and phase margins of a SISO open loop under negative unity feedback, with the
/// closed-loop eigenvalue verdict: [`loop_stability`] without its Nyquist cross-check, what a
/// sweep that reads only the margins and the verdict needs (the envelope's loop margins).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoopMargins {
    /// Gain and phase margins.
    pub margins: Margins,
    /// Closed-loop poles, eigenvalues of A − B(1 + D)⁻¹C [1/s].
    pub closed_loop_poles: Vec<c64>,
    /// The verdict: all closed-loop eigenvalues have Re < 0.
    pub stable: bool,
}

/// [`LoopMargins`] of the SISO open loop `open_loop` (1 input, 1 output): the margins on the
/// imaginary axis exactly as [`loop_stability`] finds them, and the closed-loop eigenvalues.
///
/// # Errors
/// As [`loop_stability`].
pub fn loop_margins(open_loop: &StateSpace, options: &MarginOptions) -> Result<LoopMargins> {
    let core = margins_and_poles(open_loop, options)?;
    let stable = core.closed_loop_poles.iter().all(|p| p.re < 0.0);
    Ok(LoopMargins {
        margins: core.margins,
        closed_loop_poles: core.closed_loop_poles,
        stable,
    })
}

/// What the margins and the eigenvalue verdict are computed from, and what the Nyquist
/// cross-check of [`loop_stability`] reuses.
struct MarginsAndPoles {
    margins: Margins,
    poles: Vec<c64>,
    closed_loop_poles: Vec<c64>,
    response: SisoResponse,
    /// max(1, largest open-loop pole magnitude) [1/s].
    scale: f64,
    /// The open-loop resonances ±0.1 % \[rad/s\], inserted in every grid.
    resonances: Vec<f64>,
    /// 1 + D.
    one_plus_d: f64,
}

fn margins_and_poles(open_loop: &StateSpace, options: &MarginOptions) -> Result<MarginsAndPoles> {
    if open_loop.ninputs() != 1 || open_loop.noutputs() != 1 {
        return Err(AnalysisError::DimensionMismatch {
            what: "open loop for margins".into(),
            expected: "1 input and 1 output (SISO)".into(),
            found: format!(
                "{} inputs, {} outputs",
                open_loop.ninputs(),
                open_loop.noutputs()
            ),
        });
    }
    let n = open_loop.nstates();
    let d = open_loop.d[(0, 0)];
    let one_plus_d = 1.0 + d;
    if one_plus_d.abs() <= 1e-12 {
        return Err(AnalysisError::IllPosedLoop { one_plus_d });
    }
    let poles = if n > 0 {
        linalg::eigenvalues(open_loop.a.as_ref(), "open-loop state matrix")?
    } else {
        Vec::new()
    };
    let a_cl = Mat::from_fn(n, n, |i, j| {
        open_loop.a[(i, j)] - open_loop.b[(i, 0)] * open_loop.c[(0, j)] / one_plus_d
    });
    let closed_loop_poles = if n > 0 {
        linalg::eigenvalues(a_cl.as_ref(), "closed-loop state matrix")?
    } else {
        Vec::new()
    };
    let scale = poles.iter().map(|p| p.norm()).fold(1.0, f64::max);
    let response = SisoResponse::new(open_loop)?;

    // Margins on the imaginary axis.
    let smallest = poles
        .iter()
        .map(|p| p.norm())
        .filter(|&m| m > 1e-9 * scale)
        .fold(f64::INFINITY, f64::min);
    let omega_min = options.omega_min.unwrap_or(if smallest.is_finite() {
        1e-3 * smallest
    } else {
        1e-3
    });
    let omega_max = options.omega_max.unwrap_or(1e3 * scale);
    let resonances: Vec<f64> = poles
        .iter()
        .filter(|p| p.im > 0.0)
        .flat_map(|p| [p.im * 0.999, p.im, p.im * 1.001])
        .collect();
    let on_axis = |w: f64| response.eval(c64::new(0.0, w));
    let margins = margins_from_response(on_axis, omega_min, omega_max, &resonances, options)?;

    Ok(MarginsAndPoles {
        margins,
        poles,
        closed_loop_poles,
        response,
        scale,
        resonances,
        one_plus_d,
    })
}

/// Margins, Nyquist count and closed-loop eigenvalue verdict of the SISO open loop
/// `open_loop` (1 input, 1 output) under negative unity feedback.
///
/// # Errors
/// A non-SISO system, an ill-posed loop (1 + D = 0), or a linear-algebra failure.
pub fn loop_stability(open_loop: &StateSpace, options: &MarginOptions) -> Result<LoopStability> {
    let MarginsAndPoles {
        margins,
        poles,
        closed_loop_poles,
        response,
        scale,
        resonances,
        one_plus_d,
    } = margins_and_poles(open_loop, options)?;
    let sigma0 = 1e-8 * scale;
    let p_rhp = poles.iter().filter(|p| p.re > sigma0).count();

    // Nyquist on s = σ₀ + iω.
    let one_plus_l = |w: f64| Ok(response.eval(c64::new(sigma0, w))? + 1.0);
    let omega_top = 1e4 * scale;
    let mut grid = vec![0.0];
    grid.extend(log_grid(sigma0 * 1e-3, omega_top, 20, &resonances));
    let mut total = 0.0;
    let mut z_prev = one_plus_l(grid[0])?;
    for w in grid.windows(2) {
        let z_next = one_plus_l(w[1])?;
        total += phase_walk(&one_plus_l, w[0], z_prev, w[1], z_next, 40)?;
        z_prev = z_next;
    }
    total += (c64::new(one_plus_d, 0.0) / z_prev).arg();
    let n_cw_real = -total / PI;
    let nyquist_encirclements = n_cw_real.round() as i64;
    let nyquist_z = p_rhp as i64 + nyquist_encirclements;

    let closed_loop_rhp_poles = closed_loop_poles.iter().filter(|p| p.re >= 0.0).count();
    let closed_loop_max_real_part = closed_loop_poles
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let stable = closed_loop_rhp_poles == 0;
    let margin_rule_stable = (p_rhp == 0).then(|| {
        margins.gain_margin_db.is_none_or(|g| g > 0.0)
            && margins.phase_margin_deg.is_none_or(|p| p > 0.0)
    });
    let mut notes = Vec::new();
    let eig_z = closed_loop_poles.iter().filter(|p| p.re > sigma0).count() as i64;
    if (n_cw_real - n_cw_real.round()).abs() > 0.1 {
        notes.push(format!(
            "Nyquist winding {n_cw_real:.3} is not integral: a closed-loop pole lies near the contour"
        ));
    }
    if nyquist_z != eig_z {
        notes.push(format!(
            "Nyquist predicts {nyquist_z} closed-loop RHP pole(s), the eigenvalues give {eig_z}; the eigenvalues decide"
        ));
    }
    if let Some(rule) = margin_rule_stable
        && rule != stable
    {
        notes.push(format!(
            "margin rule says {}, the eigenvalues say {} (max Re = {closed_loop_max_real_part:.4e} 1/s); the eigenvalues decide",
            if rule { "stable" } else { "unstable" },
            if stable { "stable" } else { "unstable" },
        ));
    }
    if p_rhp > 0 {
        notes.push(format!(
            "open loop has {p_rhp} RHP pole(s): the margin rule does not apply"
        ));
    }
    let consistent = nyquist_z == eig_z && margin_rule_stable.is_none_or(|r| r == stable);
    Ok(LoopStability {
        margins,
        open_loop_rhp_poles: p_rhp,
        nyquist_encirclements,
        nyquist_closed_loop_rhp_poles: nyquist_z,
        closed_loop_poles,
        closed_loop_rhp_poles,
        closed_loop_max_real_part,
        margin_rule_stable,
        stable,
        consistent,
        notes,
    })
}

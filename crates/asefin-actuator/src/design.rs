//! PD design on the rigid-fin model (eqs 20, 22–24) and its linear step metrics (asefin-sim's
//! exact [`StepMetrics`]).
//!
//! **Method (pole placement of the dominant pair).** With the ideal PD, the rigid loop's
//! characteristic polynomial is p(s) = P₀(s) + K_t (K_D s + K_P) with
//! P₀(s) = N [(L s + R)(J s² + c s − κ) + K_b K_t s], κ = k_a/(N² η) (k_a the steady
//! aerodynamic hinge stiffness; κ = 0 gives eq 24's denominator). For a desired dominant
//! pair s_d = ω_n(−ζ + i√(1 − ζ²)), p(s_d) = 0 is two real linear equations:
//! K_D = −Im P₀(s_d)/(K_t Im s_d), K_P = −Re P₀(s_d)/K_t − K_D Re s_d; the third pole follows
//! from the fixed s² coefficient. The natural frequency is chosen by a scan: the smallest
//! ω_n on a geometric grid whose *exact* linear step response (1° and 15°, see
//! [`StepMetrics::exact`]) settles to the band within the target time, has steady-state error
//! within the requirement and is stable (with the derivative filter, if any, in the loop).
//! The smallest such ω_n demands the least voltage.
//!
//! **Gains of the right sign only.** Below ω_n ≈ (R c + K_b K_t)/(2 R J ζ) (inductance
//! neglected) the motor's own back-EMF and viscous damping already exceed what the placed pair
//! needs, and the formula returns K_D < 0: positive feedback of the fin rate, which no one
//! would fly (it destabilizes the loop as soon as a real, flexible fin adds phase). The scan
//! skips every ω_n whose K_P ≤ 0 or K_D < 0, so a design is always a true PD.

use crate::components::{ActuatorParameters, PdController};
use crate::topology::{self, ActuatorLoop, RigidFin, THETA_COM};
use crate::{ActuatorError, Result};
use asefin_core::c64;
/// The step metrics of the design: asefin-sim's one type (fractions, exact evaluator).
pub use asefin_sim::StepMetrics;
use asefin_sim::format_poles;
use serde::{Deserialize, Serialize};

/// What the PD design aims at.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PdDesignSpec {
    /// Damping ratio ζ of the dominant closed-loop pair [-] (0 < ζ < 1).
    pub damping_ratio: f64,
    /// Settling time the design aims at (≤ the requirement, leaving margin) \[s\].
    pub settling_time_target: f64,
    /// Settling band as a fraction of the final value [-] (Table 1: 0.02).
    pub settling_band: f64,
    /// Largest steady-state error [-] (Table 1: 0.02).
    pub steady_state_error: f64,
    /// Step amplitudes checked \[rad\] (Table 1: up to 15°; 1° and 15°).
    pub step_amplitudes: Vec<f64>,
    /// Derivative filter time constant of the designed controller \[s\] (None = ideal PD).
    pub derivative_time_constant: Option<f64>,
    /// Natural-frequency scan range \[rad/s\] and number of grid points.
    pub natural_frequency_range: (f64, f64, usize),
}

impl Default for PdDesignSpec {
    /// ζ = 0.8, target 30 ms (Table 1: 50 ms), 2 % band, 2 % steady-state error, 1° and 15°
    /// steps, ideal PD, ω_n ∈ [10, 5000] rad/s on 400 geometric points.
    fn default() -> Self {
        Self {
            damping_ratio: 0.8,
            settling_time_target: 0.030,
            settling_band: crate::requirements::TABLE_1_SETTLING_BAND,
            steady_state_error: crate::requirements::TABLE_1_STEADY_STATE_ERROR,
            step_amplitudes: crate::requirements::TABLE_1_STEPS_DEG
                .iter()
                .map(|a| a.to_radians())
                .collect(),
            derivative_time_constant: None,
            natural_frequency_range: (10.0, 5000.0, 400),
        }
    }
}

/// The designed PD controller and what it achieves on the rigid model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PdDesign {
    /// The designed controller (K_P [V/rad], K_D [V·s/rad], filter).
    pub controller: PdController,
    /// Natural frequency of the placed dominant pair \[rad/s\].
    pub natural_frequency: f64,
    /// Damping ratio of the placed dominant pair [-].
    pub damping_ratio: f64,
    /// Achieved closed-loop poles of the rigid loop, as (re, im) [1/s].
    pub closed_loop_poles: Vec<(f64, f64)>,
    /// Step metrics for each amplitude of the spec.
    pub step_metrics: Vec<StepMetrics>,
}

/// K_P, K_D placing the dominant pair ω_n(−ζ ± i√(1−ζ²)) of the rigid loop with the ideal PD
/// (formula in the module docs). Returns (K_P [V/rad], K_D [V·s/rad]).
pub fn place_dominant_pair(
    params: &ActuatorParameters,
    fin: &RigidFin,
    natural_frequency: f64,
    damping_ratio: f64,
) -> Result<(f64, f64)> {
    params.validate()?;
    fin.validate()?;
    if !(damping_ratio > 0.0 && damping_ratio < 1.0) {
        return Err(ActuatorError::InvalidParameter {
            name: "design damping_ratio [-]".into(),
            value: damping_ratio,
            expected: "a value in (0, 1)".into(),
        });
    }
    if !(natural_frequency.is_finite() && natural_frequency > 0.0) {
        return Err(ActuatorError::InvalidParameter {
            name: "design natural_frequency [rad/s]".into(),
            value: natural_frequency,
            expected: "a finite value > 0".into(),
        });
    }
    let m = &params.motor;
    let t = &params.transmission;
    let n = t.gear_ratio;
    let j = params.total_inertia_at_motor(fin.hinge_inertia);
    let kappa = fin.steady_hinge_stiffness / (n * n * t.efficiency);
    let s = c64::new(
        -damping_ratio * natural_frequency,
        natural_frequency * (1.0 - damping_ratio * damping_ratio).sqrt(),
    );
    let p0 = ((s * m.inductance + m.resistance) * (s * s * j + s * m.viscous_damping - kappa)
        + s * (m.back_emf_constant * m.torque_constant))
        * n;
    let kd = -p0.im / (m.torque_constant * s.im);
    let kp = -p0.re / m.torque_constant - kd * s.re;
    Ok((kp, kd))
}

/// Designs K_P, K_D on the rigid model by the method of the module docs.
///
/// # Errors
/// [`ActuatorError::DesignFailed`] when no ω_n of the scan with K_P > 0 and K_D ≥ 0 meets
/// the spec; the reason names the constraint that failed, what was required and the best
/// value reached.
pub fn design_pd(
    params: &ActuatorParameters,
    fin: &RigidFin,
    spec: &PdDesignSpec,
) -> Result<PdDesign> {
    let (lo, hi, count) = spec.natural_frequency_range;
    if !(lo > 0.0 && hi > lo && count >= 2) {
        return Err(ActuatorError::InvalidParameter {
            name: "design natural_frequency_range [rad/s]".into(),
            value: lo,
            expected: "0 < lo < hi and at least 2 points".into(),
        });
    }
    // What the scan reached, for a failure message that names the constraint that failed.
    let mut reached = ScanRecord::default();
    for k in 0..count {
        let wn = lo * (hi / lo).powf(k as f64 / (count - 1) as f64);
        let (kp, kd) = place_dominant_pair(params, fin, wn, spec.damping_ratio)?;
        if !(kp > 0.0 && kd >= 0.0) {
            // also skips NaN gains
            reached.wrong_sign += 1;
            continue;
        }
        let controller = PdController::new(kp, kd, spec.derivative_time_constant)?;
        let trial = ActuatorParameters {
            controller,
            ..*params
        };
        let lp = topology::rigid(&trial, fin)?;
        if lp.max_pole_real_part()? >= 0.0 {
            reached.unstable += 1;
            continue;
        }
        let mut metrics = Vec::with_capacity(spec.step_amplitudes.len());
        let (mut settling, mut error) = (0.0f64, 0.0f64);
        for &a in &spec.step_amplitudes {
            let sm = StepMetrics::exact(
                &lp.closed_loop,
                THETA_COM,
                "transmission_output",
                a,
                spec.settling_band,
            )?;
            settling = settling.max(sm.settling_time.unwrap_or(f64::INFINITY));
            error = error.max(sm.steady_state_error);
            metrics.push(sm);
        }
        reached.record(wn, kp, settling, error, spec.steady_state_error);
        if settling <= spec.settling_time_target && error <= spec.steady_state_error {
            return Ok(PdDesign {
                controller,
                natural_frequency: wn,
                damping_ratio: spec.damping_ratio,
                closed_loop_poles: lp
                    .closed_loop_poles()?
                    .iter()
                    .map(|p| (p.re, p.im))
                    .collect(),
                step_metrics: metrics,
            });
        }
    }
    Err(ActuatorError::DesignFailed {
        reason: reached.reason(spec, (lo, hi, count), fin),
    })
}

/// What a failed design scan reached: the smallest steady-state error over the stable PDs,
/// and the shortest settling time over those within the steady-state error.
#[derive(Debug, Clone, Copy, Default)]
struct ScanRecord {
    /// Natural frequencies skipped because K_P ≤ 0 or K_D < 0.
    wrong_sign: usize,
    /// Natural frequencies skipped because the rigid loop was unstable.
    unstable: usize,
    /// (error [-], ω_n \[rad/s\], K_P \[V/rad\]) of the smallest steady-state error.
    least_error: Option<(f64, f64, f64)>,
    /// (settling \[s\], ω_n \[rad/s\]) of the fastest design within the steady-state error.
    fastest_within_error: Option<(f64, f64)>,
}

impl ScanRecord {
    fn record(&mut self, wn: f64, kp: f64, settling: f64, error: f64, allowed_error: f64) {
        if self.least_error.is_none_or(|(e, _, _)| error < e) {
            self.least_error = Some((error, wn, kp));
        }
        if error <= allowed_error && self.fastest_within_error.is_none_or(|(t, _)| settling < t) {
            self.fastest_within_error = Some((settling, wn));
        }
    }

    /// Which constraint failed, what was required and what was reached.
    fn reason(
        &self,
        spec: &PdDesignSpec,
        (lo, hi, count): (f64, f64, usize),
        fin: &RigidFin,
    ) -> String {
        let scanned = format!(
            "{count} natural frequencies in [{lo}, {hi}] rad/s at damping ratio {}",
            spec.damping_ratio
        );
        match (self.least_error, self.fastest_within_error) {
            (None, _) => format!(
                "no stable PD with K_P > 0 and K_D >= 0 among {scanned} ({} with gains of the wrong sign, {} unstable)",
                self.wrong_sign, self.unstable
            ),
            (Some((e, wn, kp)), None) => {
                let largest = spec
                    .step_amplitudes
                    .iter()
                    .fold(0.0f64, |m, a| m.max(a.abs()));
                format!(
                    "the steady-state error is required <= {:.2} % and reached {:.2} % at best (omega_n = {wn:.4} rad/s, K_P = {kp:.4e} V/rad) among {scanned}: the steady aerodynamic hinge stiffness {:.4e} N.m/rad ({:.4} N.m at the {:.4}° command) holds the fin off the command (a hinge nearer the centre of pressure, a stiffer servo or a lower design dynamic pressure would meet it)",
                    100.0 * spec.steady_state_error,
                    100.0 * e,
                    fin.steady_hinge_stiffness,
                    fin.steady_hinge_stiffness * largest,
                    largest.to_degrees()
                )
            }
            (Some(_), Some((t, wn))) => format!(
                "the settling time is required <= {:.4} s and reached {t:.4e} s at best (omega_n = {wn:.4} rad/s) among the PDs within the steady-state error {:.2} % ({scanned})",
                spec.settling_time_target,
                100.0 * spec.steady_state_error
            ),
        }
    }
}

/// Rigid-loop step metrics of the actuator as given (its own gains): for each amplitude.
///
/// # Errors
/// [`ActuatorError::Unstable`] when the rigid loop is unstable.
pub fn rigid_step_metrics(
    params: &ActuatorParameters,
    fin: &RigidFin,
    amplitudes: &[f64],
    band: f64,
) -> Result<(ActuatorLoop, Vec<StepMetrics>)> {
    let lp = topology::rigid(params, fin)?;
    let poles = lp.closed_loop_poles()?;
    let max_re = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
    if max_re >= 0.0 {
        return Err(ActuatorError::Unstable {
            what: "rigid-fin closed loop".into(),
            max_real_part: max_re,
            poles: format_poles(&poles),
        });
    }
    let mut out = Vec::with_capacity(amplitudes.len());
    for &a in amplitudes {
        out.push(StepMetrics::exact(
            &lp.closed_loop,
            THETA_COM,
            "transmission_output",
            a,
            band,
        )?);
    }
    Ok((lp, out))
}

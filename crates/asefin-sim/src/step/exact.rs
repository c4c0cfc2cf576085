//! The exact evaluator of [`StepMetrics`]: the step response of a stable LTI system from its
//! state space, with no simulation grid to choose.
//!
//! The response to a step of constant input is sampled exactly, x_{k+1} = Φ x_k + Γ u with
//! Φ = e^{A dt}, Γ = ∫₀^dt e^{Aτ}dτ B, both from one exponential of the augmented matrix
//! [[A, B], [0, 0]]·dt (Van Loan, "Computing integrals involving the matrix exponential",
//! IEEE TAC 23, 1978); the final value is the DC gain D − C A⁻¹ B times the amplitude, and the
//! exit from the settling band is located by bisection on the exact value y(t) = C Γ(t) u + D u.

use super::StepMetrics;
use crate::error::{Result, SimError};
use crate::linear::{input_index, output_index};
use asefin_core::{StateSpace, c64, linalg};

/// Number of exact samples over the horizon.
const STEPS: usize = 50_000;

/// The poles as text, `re±imi` with 7 significant digits, comma separated (as the
/// instability errors of asefin-sim and asefin-actuator print them).
pub fn format_poles(poles: &[c64]) -> String {
    poles
        .iter()
        .map(|p| format!("{:.6e}{:+.6e}i", p.re, p.im))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Exact step response of `sys` to a step of `amplitude` on input `input`, sampled at
/// t_k = k·dt, k = 0..=steps (module docs); returns the samples of output `output`.
fn sampled_response(
    sys: &StateSpace,
    input: usize,
    output: usize,
    amplitude: f64,
    dt: f64,
    steps: usize,
) -> Result<Vec<f64>> {
    let n = sys.nstates();
    // Zero-order hold: Φ = e[0..n, 0..n], Γ₀ = e[0..n, n].
    let e = linalg::hold_exponential(sys.a.as_ref(), sys.b.as_ref().subcols(input, 1), dt)?;
    let mut x = vec![0.0; n];
    let mut next = vec![0.0; n];
    let dval = sys.d[(output, input)];
    let mut y = Vec::with_capacity(steps + 1);
    for _ in 0..=steps {
        let yk: f64 = (0..n).map(|j| sys.c[(output, j)] * x[j]).sum::<f64>() + dval * amplitude;
        y.push(yk);
        for i in 0..n {
            next[i] = (0..n).map(|j| e[(i, j)] * x[j]).sum::<f64>() + e[(i, n)] * amplitude;
        }
        std::mem::swap(&mut x, &mut next);
    }
    Ok(y)
}

/// Exact value at time `t` \[s\] of output `output` for a step of `amplitude` on input
/// `input` from rest: y(t) = C Γ(t) u + D u, Γ(t) from one exponential of
/// [[A, B], [0, 0]]·t.
fn value_at(sys: &StateSpace, input: usize, output: usize, amplitude: f64, t: f64) -> Result<f64> {
    let n = sys.nstates();
    let e = linalg::hold_exponential(sys.a.as_ref(), sys.b.as_ref().subcols(input, 1), t)?;
    Ok(
        (0..n).map(|j| sys.c[(output, j)] * e[(j, n)]).sum::<f64>() * amplitude
            + sys.d[(output, input)] * amplitude,
    )
}

impl StepMetrics {
    /// Exact step metrics of `sys` from input `input` to `output` for a step of `amplitude`
    /// \[input unit\] at t = 0, settling `band` a fraction of the final value (e.g. 0.02).
    ///
    /// The response is sampled exactly (module docs) at 50 000 steps over the horizon
    /// 10/|Re p_slowest| (clamped to [0.05 s, 20 s]); the final value is DC gain × amplitude;
    /// the settling time is the exit from the band after the last sample outside it, located
    /// by bisection on the exact response between the two samples (to ~1e-15 relative;
    /// `None` when the last sample is outside). Overshoot, rise time (no interpolation) and
    /// peak are from the samples; the limiter times are zero.
    ///
    /// # Errors
    /// [`SimError::UnknownSignal`] for a name not in `sys`; [`SimError::Unstable`] if a pole
    /// has Re ≥ 0 (no steady state); matrix-exponential and DC-gain failures.
    pub fn exact(
        sys: &StateSpace,
        input: &str,
        output: &str,
        amplitude: f64,
        band: f64,
    ) -> Result<Self> {
        let iu = input_index(sys, input)?;
        let iy = output_index(sys, output)?;
        let poles = asefin_statespace::poles(sys)?;
        let max_re = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
        if max_re >= 0.0 {
            return Err(SimError::Unstable {
                what: "step response system".into(),
                max_real_part: max_re,
                poles: format_poles(&poles),
            });
        }
        let slowest = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
        let horizon = if slowest.is_finite() {
            (10.0_f64 / slowest).clamp(0.05, 20.0)
        } else {
            0.05
        };
        let dt = horizon / STEPS as f64;
        let y = sampled_response(sys, iu, iy, amplitude, dt, STEPS)?;
        let final_value = asefin_statespace::dc_gain(sys)?[(iy, iu)] * amplitude;
        let tol = band * final_value.abs();
        let last_out = y.iter().rposition(|v| (v - final_value).abs() > tol);
        let settling_time = match last_out {
            None => Some(0.0),
            // The band is left for good between t_k and t_{k+1}: locate the crossing by
            // bisection on the exact response y(t) (one matrix exponential per evaluation).
            Some(k) if k + 1 < y.len() => {
                let (mut lo, mut hi) = (k as f64 * dt, (k + 1) as f64 * dt);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    let ym = value_at(sys, iu, iy, amplitude, mid)?;
                    if (ym - final_value).abs() > tol {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                    if hi - lo <= 1e-15 * hi {
                        break;
                    }
                }
                Some(hi)
            }
            Some(_) => None,
        };
        let sign = final_value.signum();
        let overshoot = y
            .iter()
            .map(|v| (v - final_value) * sign)
            .fold(0.0_f64, f64::max)
            / final_value.abs().max(f64::MIN_POSITIVE);
        let t10 = y.iter().position(|v| v * sign >= 0.1 * final_value.abs());
        let t90 = y.iter().position(|v| v * sign >= 0.9 * final_value.abs());
        let rise_time = match (t10, t90) {
            (Some(a), Some(b)) => Some((b - a) as f64 * dt),
            _ => None,
        };
        let (kmax, zmax) =
            y.iter()
                .map(|v| v * sign)
                .enumerate()
                .fold(
                    (0, f64::NEG_INFINITY),
                    |acc, (k, v)| if v > acc.1 { (k, v) } else { acc },
                );
        Ok(Self {
            amplitude,
            final_value,
            steady_state_error: ((amplitude - final_value) / amplitude).abs(),
            settling_band: band,
            settling_time,
            overshoot,
            rise_time,
            peak_value: zmax * sign,
            peak_time: kmax as f64 * dt,
            voltage_saturated_time: 0.0,
            current_limited_time: 0.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use asefin_core::Mat;

    fn lag() -> StateSpace {
        StateSpace::new(
            Mat::from_fn(1, 1, |_, _| -5.0),
            Mat::from_fn(1, 1, |_, _| 1.0),
            Mat::from_fn(1, 1, |_, _| 5.0),
            Mat::zeros(1, 1),
        )
        .unwrap()
    }

    /// Source: the exact step response of a/(s + a) is 1 − e^{−at}.
    #[test]
    fn step_response_of_first_order_lag() {
        let y = sampled_response(&lag(), 0, 0, 2.0, 0.01, 100).unwrap();
        for (k, yk) in y.iter().enumerate() {
            let t = k as f64 * 0.01;
            assert!((yk - 2.0 * (1.0 - (-5.0 * t).exp())).abs() < 1e-13);
        }
    }

    /// Source: for 1 − e^{−at} the 2 % settling time is ln(50)/a, no overshoot, the 10–90 %
    /// rise time ln(9)/a, the final value the DC gain.
    #[test]
    fn exact_metrics_of_first_order_lag() {
        let g = lag().with_names(["x"], ["u"], ["y"]).unwrap();
        let m = StepMetrics::exact(&g, "u", "y", 2.0, 0.02).unwrap();
        assert!((m.final_value - 2.0).abs() < 1e-14);
        assert!(m.steady_state_error < 1e-14);
        assert!((m.settling_time.unwrap() - 50f64.ln() / 5.0).abs() < 1e-12);
        assert_eq!(m.overshoot, 0.0);
        let dt = 2.0 / 50_000.0;
        assert!((m.rise_time.unwrap() - 9f64.ln() / 5.0).abs() < 2.0 * dt);
        assert!(matches!(
            StepMetrics::exact(&g, "v", "y", 1.0, 0.02),
            Err(SimError::UnknownSignal { .. })
        ));
    }
}

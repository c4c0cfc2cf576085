//! The limit cycles of the harmonic balance along the velocities: the describing function's
//! (one harmonic), the multi-harmonic branch followed in amplitude with its Floquet check, and
//! the linear loop's flutter speed with the contact stiffness in the shaft.

use super::loops::{channels, index, lco_loop};
use super::{LcoBranchPoint, LcoPlant, LcoRequest, LcoTopology, Result};
use crate::AnalysisError;
use crate::FlightSchedule;
use crate::describing::{
    FloquetOptions, FreeplayChannels, FreeplayFamily, HarmonicBalanceOptions, MultiHarmonicOptions,
    closed_matrix, floquet_multipliers, freeplay_harmonic_balance, multi_harmonic_at_velocity,
    multi_harmonic_branch, signal_amplitude,
};
use asefin_core::{StateSpace, c64};
use asefin_sim::Freeplay;
use asefin_statespace::{FrequencyResponse, SHAFT_TORQUE, SHAFT_TWIST};

/// The describing-function cycles at every velocity (fin-root amplitude by the linear ratio
/// at the cycle's frequency).
pub(super) fn describing_branches(
    plant: &LcoPlant<'_>,
    topology: LcoTopology,
    schedule: &FlightSchedule,
    fp: Freeplay,
    velocities: &[f64],
    hb: &HarmonicBalanceOptions,
) -> Result<Vec<LcoBranchPoint>> {
    let mut branches = Vec::new();
    for &u in velocities {
        let sys = lco_loop(plant, topology, &schedule.at_velocity(u)?)?;
        let (wi, ro, fo) = channels(&sys)?;
        let ch = FreeplayChannels {
            system: &sys,
            torque_input: wi,
            twist_output: ro,
            freeplay: fp,
        };
        let fr = FrequencyResponse::new(&sys)?;
        for s in freeplay_harmonic_balance(&ch, hb)? {
            let g = fr.eval(std::f64::consts::TAU * s.frequency_hz)?;
            let ratio = if g[(ro, wi)].norm() > 0.0 {
                g[(fo, wi)].norm() / g[(ro, wi)].norm()
            } else {
                1.0
            };
            branches.push(LcoBranchPoint {
                velocity: u,
                amplitude_deg: (s.amplitude * ratio).to_degrees(),
                frequency_hz: s.frequency_hz,
                stable: s.stable,
            });
        }
    }
    Ok(branches)
}

/// The multi-harmonic cycles at every velocity: the branch through a describing-function
/// cycle (a stable one at the highest velocity that has one, else the last found), followed
/// over first-harmonic amplitudes from the nearer gap edge to 1000 × it; at each velocity
/// the cycles where the branch crosses it. Stable = the fold rule and, for the cycles it
/// passes, every Floquet multiplier of the march's periodic orbit inside the unit circle (the
/// fold rule alone where shooting fails). Amplitude: half the peak-to-peak of the fin-root
/// angle Re Σ G_root,w(inω) Wₙ e^{inωt}. Also the branch's fold velocity.
pub(super) fn harmonic_branches(
    plant: &LcoPlant<'_>,
    request: &LcoRequest,
    schedule: &FlightSchedule,
    fp: Freeplay,
    velocities: &[f64],
    hb: &HarmonicBalanceOptions,
) -> Result<(Vec<LcoBranchPoint>, Option<f64>)> {
    let topology = request.topology;
    let build = |u: f64| -> crate::Result<StateSpace> {
        lco_loop(plant, topology, &schedule.at_velocity(u)?).map_err(|e| AnalysisError::Model {
            at: format!("the LCO loop at U = {u} m/s"),
            message: e.to_string(),
        })
    };
    let (wi, ro, fo) = channels(&build(velocities[0])?)?;
    let mut seed = None;
    for &u in velocities.iter().rev() {
        let sys = build(u)?;
        let ch = FreeplayChannels {
            system: &sys,
            torque_input: wi,
            twist_output: ro,
            freeplay: fp,
        };
        let sols = freeplay_harmonic_balance(&ch, hb)?;
        if let Some(s) = sols.iter().rev().find(|s| s.stable).or(sols.last()) {
            seed = Some((u, *s));
            break;
        }
    }
    let Some((u0, s0)) = seed else {
        return Ok((Vec::new(), None));
    };
    let family = FreeplayFamily {
        system: &build,
        torque_input: wi,
        twist_output: ro,
        freeplay: fp,
    };
    let (lo, hi) = fp.edges();
    let edge = hi.min(-lo).max(1e-6 * fp.half_gap.max(1e-12));
    let amplitudes: Vec<f64> = (0..=100)
        .map(|k| edge * (1.0 + 1e-3 * 1e6f64.powf(k as f64 / 100.0)))
        .collect();
    let options = MultiHarmonicOptions {
        harmonics: request.harmonics,
        time_points: 4096.max(64 * (request.harmonics + 1)),
        ..Default::default()
    };
    let branch = multi_harmonic_branch(&family, u0, &s0, &amplitudes, &options)?;
    let mut out = Vec::new();
    for &u in velocities {
        let cycles = multi_harmonic_at_velocity(&family, &branch, u, &options)?;
        if cycles.is_empty() {
            continue;
        }
        let sys = build(u)?;
        let fr = FrequencyResponse::new(&sys)?;
        let ch = FreeplayChannels {
            system: &sys,
            torque_input: wi,
            twist_output: ro,
            freeplay: fp,
        };
        for c in cycles {
            let root = c
                .torque
                .iter()
                .enumerate()
                .map(|(k, w)| Ok(fr.eval(k as f64 * c.omega)?[(fo, wi)] * *w))
                .collect::<Result<Vec<c64>>>()?;
            let stable = c.stable
                && floquet_multipliers(&ch, &c, &FloquetOptions::default())
                    .map_or(true, |o| o.stable);
            out.push(LcoBranchPoint {
                velocity: u,
                amplitude_deg: signal_amplitude(&root).to_degrees(),
                frequency_hz: c.frequency_hz(),
                stable,
            });
        }
    }
    Ok((out, branch.fold.map(|f| f.velocity)))
}

/// The first velocity in (v_min, 2 v_max] where the linear loop (contact stiffness in the
/// shaft) is unstable, refined by bisection to 0.01 m/s.
pub(super) fn linear_flutter(
    plant: &LcoPlant<'_>,
    request: &LcoRequest,
    schedule: &FlightSchedule,
    fp: Freeplay,
) -> Result<Option<f64>> {
    let unstable = |u: f64| -> Result<bool> {
        let sys = lco_loop(plant, request.topology, &schedule.at_velocity(u)?)?;
        let ch = FreeplayChannels {
            torque_input: index(&sys, SHAFT_TORQUE, true)?,
            twist_output: index(&sys, SHAFT_TWIST, false)?,
            system: &sys,
            freeplay: fp,
        };
        let a = closed_matrix(&ch, fp.nominal_stiffness - fp.contact_stiffness);
        Ok(crate::spectral_abscissa(a.as_ref())? > 0.0)
    };
    let n = 24;
    let (v0, v1) = (request.v_min, 2.0 * request.v_max);
    let mut prev = v0;
    if unstable(v0)? {
        return Ok(Some(v0));
    }
    for k in 1..=n {
        let u = v0 + (v1 - v0) * k as f64 / n as f64;
        if unstable(u)? {
            let (mut lo, mut hi) = (prev, u);
            while hi - lo > 0.01 {
                let mid = 0.5 * (lo + hi);
                if unstable(mid)? {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Ok(Some(0.5 * (lo + hi)));
        }
        prev = u;
    }
    Ok(None)
}

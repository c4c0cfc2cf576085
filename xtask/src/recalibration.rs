//! The recalibration of a candidate fin to Table 2 for the recalibrated search
//! (`crate::calibrate_windows`): its plate thickness (or a profile's thickness ratio) and span
//! solved so that elastic mode 2's root-locus flutter is at 253.11 m/s and 144.1 Hz, by Newton
//! on the logarithms with a finite-difference Jacobian and Broyden updates.

use crate::calibrate::{TARGET_FLUTTER_FREQUENCY_HZ, TARGET_FLUTTER_MODE, TARGET_FLUTTER_SPEED};
use asefin::model::ModelFile;

/// Largest |ln(U/U*)| and |ln(f/f*)| at which the Newton iteration stops.
const RECALIBRATION_TOLERANCE: f64 = 2e-3;

/// (ln(U/U*), ln(f/f*)) of the Table 2 branch of `model`, and its first flutter speed of any
/// branch \[m/s\].
fn residual(model: &ModelFile) -> Result<([f64; 2], f64), String> {
    let (target, other) = crate::calibrate::flutter_point(model, TARGET_FLUTTER_MODE)?;
    let (u, f) = target.ok_or("the Table 2 branch does not flutter below 450 m/s")?;
    let first = other.map_or(u, |o| o.min(u));
    Ok((
        [
            (u / TARGET_FLUTTER_SPEED).ln(),
            (f / TARGET_FLUTTER_FREQUENCY_HZ).ln(),
        ],
        first,
    ))
}

/// The largest thickness of `model`'s fin \[m\]: the plate's, or a profile's root thickness
/// τ_r c_r.
pub(crate) fn largest_thickness(model: &ModelFile) -> f64 {
    match (&model.fin.profile, model.fin.thickness) {
        (Some(p), _) => p.thickness_ratio_root.unwrap_or(f64::NAN) * model.fin.root_chord,
        (None, Some(t)) => t,
        (None, None) => f64::NAN,
    }
}

/// `model` with its thickness (a profile's thickness ratio) and span solved for Table 2's
/// flutter point: Newton on x = (ln t, ln s) with a finite-difference Jacobian, then Broyden
/// updates.
pub(crate) fn recalibrate(model: &ModelFile) -> Result<(ModelFile, [f64; 2], f64), String> {
    let profiled = model.fin.profile.is_some();
    let set = |x: [f64; 2]| -> Result<ModelFile, String> {
        let (t, s) = (x[0].exp(), x[1].exp());
        let largest = if profiled {
            t * model.fin.root_chord
        } else {
            t
        };
        if !(1.0e-3..=8.0e-3).contains(&largest) || !(0.05..=0.5).contains(&s) {
            return Err(format!(
                "recalibration left the plausible plate (thickness {:.2} mm, span {:.0} mm)",
                1e3 * largest,
                1e3 * s
            ));
        }
        let thickened = if profiled {
            model
                .with_value("fin.profile.thickness_ratio_root", t)
                .and_then(|m| m.with_value("fin.profile.thickness_ratio_tip", t))
        } else {
            model.with_value("fin.thickness", t)
        };
        thickened
            .and_then(|m| m.with_value("fin.span", s))
            .map_err(|e| e.to_string())
    };
    let first = match (&model.fin.profile, model.fin.thickness) {
        (Some(p), _) => p.thickness_ratio_root,
        (None, t) => t,
    };
    let mut x = [
        first
            .ok_or("the base fin needs fin.thickness (or a profile's thickness ratio)")?
            .ln(),
        model.fin.span.ln(),
    ];
    // A start whose Table 2 branch does not flutter is thinned and thickened by 20 % steps
    // (0.8, 1.25, 0.64, 1.56, … of the first thickness), up to eight tries, until it does.
    let x0 = x;
    let mut start = residual(&set(x)?);
    for k in 1..=8_u32 {
        if start.is_ok() {
            break;
        }
        let steps = k.div_ceil(2) as f64;
        let sign = if k % 2 == 1 { -1.0 } else { 1.0 };
        x[0] = x0[0] + sign * steps * 1.25_f64.ln();
        start = set(x).and_then(|m| residual(&m));
    }
    let (mut r, mut first) = start?;
    let h = 0.02;
    let mut jac = [[0.0; 2]; 2];
    for j in 0..2 {
        let mut xj = x;
        xj[j] += h;
        let (rj, _) = residual(&set(xj)?)?;
        for i in 0..2 {
            jac[i][j] = (rj[i] - r[i]) / h;
        }
    }
    for _ in 0..10 {
        if r[0].abs() < RECALIBRATION_TOLERANCE && r[1].abs() < RECALIBRATION_TOLERANCE {
            break;
        }
        let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        if det.abs() < 1e-12 {
            return Err(
                "recalibration: thickness and span do not move the flutter point independently"
                    .into(),
            );
        }
        let mut dx = [
            -(jac[1][1] * r[0] - jac[0][1] * r[1]) / det,
            -(-jac[1][0] * r[0] + jac[0][0] * r[1]) / det,
        ];
        // A step of at most 0.3 in either logarithm (+35 %, -26 %).
        let scale = (0.3 / dx[0].abs().max(dx[1].abs())).min(1.0);
        dx = [dx[0] * scale, dx[1] * scale];
        let x_new = [x[0] + dx[0], x[1] + dx[1]];
        let (r_new, first_new) = residual(&set(x_new)?)?;
        // Broyden's update: J += (Δr − J Δx) Δxᵀ / |Δx|².
        let dr = [r_new[0] - r[0], r_new[1] - r[1]];
        let jdx = [
            jac[0][0] * dx[0] + jac[0][1] * dx[1],
            jac[1][0] * dx[0] + jac[1][1] * dx[1],
        ];
        let norm = dx[0] * dx[0] + dx[1] * dx[1];
        for i in 0..2 {
            for j in 0..2 {
                jac[i][j] += (dr[i] - jdx[i]) * dx[j] / norm;
            }
        }
        (x, r, first) = (x_new, r_new, first_new);
    }
    Ok((set(x)?, r, first))
}

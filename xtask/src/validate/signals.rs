//! Signal measures of the validation claims on the step histories: oscillation about a
//! linear trend, tail means, the elastic generalized coordinates of a history and the rigid
//! rotation equivalent to a corner displacement.

use super::err;
use asefin_sim::TimeHistory;

/// Peak-to-peak oscillation of `y` about its linear trend over the samples with t in [t0, t1).
pub(super) fn oscillation(time: &[f64], y: &[f64], t0: f64, t1: f64) -> f64 {
    let idx: Vec<usize> = (0..time.len())
        .filter(|&i| time[i] >= t0 && time[i] < t1)
        .collect();
    if idx.len() < 3 {
        return 0.0;
    }
    let n = idx.len() as f64;
    let (mt, my) = (
        idx.iter().map(|&i| time[i]).sum::<f64>() / n,
        idx.iter().map(|&i| y[i]).sum::<f64>() / n,
    );
    let stt: f64 = idx.iter().map(|&i| (time[i] - mt).powi(2)).sum();
    let sty: f64 = idx.iter().map(|&i| (time[i] - mt) * (y[i] - my)).sum();
    let slope = if stt > 0.0 { sty / stt } else { 0.0 };
    let r: Vec<f64> = idx
        .iter()
        .map(|&i| y[i] - my - slope * (time[i] - mt))
        .collect();
    r.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - r.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Mean of `y` over the last `fraction` of the samples.
pub(super) fn tail_mean(y: &[f64], fraction: f64) -> f64 {
    let k = ((1.0 - fraction) * y.len() as f64) as usize;
    let tail = &y[k.min(y.len().saturating_sub(1))..];
    tail.iter().sum::<f64>() / tail.len().max(1) as f64
}

/// Elastic generalized coordinate names of a history, in mode order.
pub(super) fn zeta_names(h: &TimeHistory) -> Vec<String> {
    let mut v: Vec<String> = h
        .names()
        .into_iter()
        .filter(|n| n.starts_with("zeta_s_") && !n.contains("dot"))
        .map(String::from)
        .collect();
    v.sort_by_key(|n| {
        n.trim_start_matches("zeta_s_")
            .parse::<usize>()
            .unwrap_or(usize::MAX)
    });
    v
}

/// The equivalent rigid rotation −w/(x − x_h) of a corner displacement history \[rad\].
pub(super) fn corner_angle(
    h: &TimeHistory,
    name: &str,
    x: f64,
    hinge_x: f64,
) -> Result<Vec<f64>, String> {
    let arm = x - hinge_x;
    if arm.abs() < 1e-9 {
        return Err(format!("{name}: corner on the hinge axis"));
    }
    Ok(h.signal(name)
        .map_err(err)?
        .iter()
        .map(|w| -w / arm)
        .collect())
}

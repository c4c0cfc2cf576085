//! Small systems whose flutter point is known in closed form, shared by the tests of the
//! flutter analyses and of the reports written from them: [`one_mode`], one mode whose
//! damping crosses zero at exactly U = 100 m/s, and the velocities its tests step through.

use asefin_core::Mat;
use asefin_core::flight::FlightCondition;

/// The state matrix of one mode ẍ + c(U)ẋ + ω²x = 0, ω = 10 rad/s, c(U) = 2ζω(1 − U/100) with
/// ζ = 0.05 and U the condition's velocity \[m/s\]: stable below 100 m/s, unstable above,
/// flutter at U = 100 m/s exactly at ω = 10 rad/s. The signature of a state-space flutter
/// analysis' model (it never fails).
///
/// ```
/// use asefin_core::flight::FlightCondition;
/// let a = asefin_testing::systems::one_mode(&FlightCondition::new(1.225, 100.0).unwrap()).unwrap();
/// assert_eq!(a[(1, 1)], 0.0); // no damping at 100 m/s
/// ```
pub fn one_mode(p: &FlightCondition) -> Result<Mat<f64>, String> {
    let w = 10.0_f64;
    let c = 0.1 * w * (1.0 - p.velocity / 100.0);
    Ok(Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-w * w, -c]][i][j]))
}

/// The velocities [m/s] the analyses of [`one_mode`] step through: 10, 20, …, 150 m/s.
pub fn one_mode_velocities() -> Vec<f64> {
    (1..=15).map(|i| 10.0 * i as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The damping 2ζω(1 − U/100) is positive below 100 m/s, zero at it, negative above, and
    /// the eigenvalues at 100 m/s are ±10i (λ² = −ω²: trace 0, determinant ω²).
    #[test]
    #[allow(clippy::unwrap_used)]
    fn damping_crosses_zero_at_100_m_per_s() {
        let damping = |u: f64| -one_mode(&FlightCondition::new(1.225, u).unwrap()).unwrap()[(1, 1)];
        assert!(damping(90.0) > 0.0 && damping(110.0) < 0.0);
        let a = one_mode(&FlightCondition::new(1.225, 100.0).unwrap()).unwrap();
        assert_eq!(a[(0, 0)] + a[(1, 1)], 0.0);
        assert_eq!(a[(0, 0)] * a[(1, 1)] - a[(0, 1)] * a[(1, 0)], 100.0);
        let v = one_mode_velocities();
        assert_eq!((v.len(), v[0], v[14]), (15, 10.0, 150.0));
    }
}

//! Small matrices that test models are built from: [`diagonal`], the damping and stiffness of
//! uncoupled modes.

use asefin_core::Mat;

/// The n × n diagonal matrix diag(`values`) (n = `values.len()`), in the values' units.
///
/// ```
/// let omega = [600.0, 1300.0]; // rad/s
/// let k = asefin_testing::matrices::diagonal(&omega.map(|w| w * w));
/// assert_eq!((k[(1, 1)], k[(0, 1)]), (1300.0 * 1300.0, 0.0));
/// ```
pub fn diagonal(values: &[f64]) -> Mat<f64> {
    let n = values.len();
    Mat::from_fn(n, n, |i, j| if i == j { values[i] } else { 0.0 })
}

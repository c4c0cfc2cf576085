//! Scalar root finding (Brent's method) used to refine damping crossings, gain and phase
//! crossovers.
//!
//! Brent, *Algorithms for Minimization without Derivatives*, Prentice-Hall 1973, ch. 4:
//! inverse quadratic interpolation / secant steps safeguarded by bisection, so the bracket
//! shrinks at least as fast as bisection every two steps.

use crate::error::{AnalysisError, Result};

/// Finds x in [a, b] with f(x) = 0 to absolute tolerance `x_tolerance`, given f(a)·f(b) ≤ 0.
///
/// `f` may fail (a model evaluation); its error is returned. At most 200 evaluations.
///
/// # Errors
/// [`AnalysisError::InvalidValue`] if f(a) and f(b) have the same strict sign,
/// [`AnalysisError::NoConvergence`] if 200 evaluations do not reach the tolerance.
pub fn brent<F>(mut f: F, a: f64, b: f64, x_tolerance: f64) -> Result<f64>
where
    F: FnMut(f64) -> Result<f64>,
{
    let fa = f(a)?;
    let fb = f(b)?;
    brent_from(f, (a, fa), (b, fb), x_tolerance)
}

/// [`brent`] from a bracket whose end values are known already, f(a) = `fa`, f(b) = `fb` (a
/// scan that found the sign change): the same iterates, without evaluating the ends again.
///
/// # Errors
/// As [`brent`].
pub fn brent_from<F>(
    mut f: F,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    x_tolerance: f64,
) -> Result<f64>
where
    F: FnMut(f64) -> Result<f64>,
{
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(AnalysisError::InvalidValue {
            what: format!("root bracket [{a}, {b}] (f = {fa:.3e}, {fb:.3e})"),
            value: fa * fb,
            expected: "f(a)·f(b) ≤ 0".into(),
        });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * x_tolerance;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
    }
    Err(AnalysisError::NoConvergence {
        what: "Brent root finding".into(),
        iterations: 200,
        last_change: d.abs(),
    })
}

/// Bisection on a boolean predicate: given `p(a) != p(b)`, returns the point (to within
/// `x_tolerance`) where `p` switches, as the midpoint of the final bracket.
pub fn bisect_switch<P>(mut p: P, a: f64, b: f64, x_tolerance: f64) -> Result<f64>
where
    P: FnMut(f64) -> Result<bool>,
{
    let (mut lo, mut hi) = (a, b);
    let p_lo = p(lo)?;
    for _ in 0..200 {
        if (hi - lo).abs() <= x_tolerance {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if p(mid)? == p_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Source: x³ − 2x − 5 = 0 has the real root 2.0945514815423265 (Wallis' example,
    /// quoted by Brent 1973).
    #[test]
    fn brent_finds_wallis_root() {
        let r = brent(|x| Ok(x * x * x - 2.0 * x - 5.0), 2.0, 3.0, 1e-13).unwrap();
        assert!((r - 2.094_551_481_542_326_5).abs() < 1e-12);
    }

    #[test]
    fn brent_rejects_non_bracket() {
        assert!(brent(|x| Ok(x * x + 1.0), -1.0, 1.0, 1e-9).is_err());
    }

    /// Source: cos x − x switches sign at the Dottie number 0.7390851332151607.
    #[test]
    fn bisection_finds_switch() {
        let r = bisect_switch(|x| Ok(x.cos() - x > 0.0), 0.0, 1.0, 1e-12).unwrap();
        assert!((r - 0.739_085_133_215_160_7).abs() < 1e-11);
    }
}

//! Test support (also linked into the example): Theodorsen's section coefficients and the
//! doublet lattice's at a wing's mid-span, the steady lift slope; Bessel functions and C(k)
//! from the shared `asefin-testing` crate.
#![allow(dead_code, unused_imports)]

use asefin_aero::dlm::{pressure_coefficients, rigid_coefficients};
use asefin_aero::{AeroModel, BoxShapes};
use num_complex::Complex64 as c64;

pub use asefin_testing::theodorsen;

/// J_n(x) for n = 0, 1 (from the shared `asefin-testing` crate).
pub fn bessel_j(n: u32, x: f64) -> f64 {
    if n == 0 {
        asefin_testing::j0(x)
    } else {
        asefin_testing::j1(x)
    }
}

/// Y₀(x).
pub fn bessel_y0(x: f64) -> f64 {
    asefin_testing::y0(x)
}

/// Y₁(x).
pub fn bessel_y1(x: f64) -> f64 {
    asefin_testing::y1(x)
}

/// Theodorsen section coefficients for h (positive along +z) = b and pitch α nose-up about
/// x_h = b(1 + a) from the leading edge: (cl_plunge, cm_plunge, cl_pitch, cm_pitch),
/// cl = L/(q 2b), cm = M/(q (2b)²), time dependence e^{ikτ}.
pub fn theodorsen_section(k: f64, a: f64) -> [c64; 4] {
    let pi = std::f64::consts::PI;
    let c = theodorsen(k);
    let i = c64::new(0.0, 1.0);
    let cl_plunge = c64::new(pi * k * k, 0.0) - 2.0 * pi * i * k * c;
    let cm_plunge = c64::new(0.5 * pi * a * k * k, 0.0) - pi * (a + 0.5) * i * k * c;
    let cl_pitch = pi * (i * k + a * k * k) + 2.0 * pi * c * (1.0 + (0.5 - a) * i * k);
    let cm_pitch = 0.5 * pi * (-(0.5 - a) * i * k + (0.125 + a * a) * k * k)
        + pi * (a + 0.5) * c * (1.0 + (0.5 - a) * i * k);
    [cl_plunge, cm_plunge, cl_pitch, cm_pitch]
}

/// The steady lift slope CLα \[1/rad\] of `model` at Mach `mach` (pitch about x = 0).
#[allow(clippy::unwrap_used)]
pub fn steady_lift_slope(model: &AeroModel, mach: f64) -> f64 {
    rigid_coefficients(model, mach, 0.5, 0.0, &[0.0])
        .unwrap()
        .points[0]
        .cl_pitch
        .re
}

/// The doublet lattice's section coefficients of the strip at the wing's mid-span (strip 0),
/// in the order and normalization of [`theodorsen_section`], for a wing of chord `c` \[m\] in
/// the rigid plunge-pitch `shapes` about x = `xh` \[m\], reference semichord `b` \[m\],
/// at M = 0 and reduced frequency `k`.
#[allow(clippy::unwrap_used)]
pub fn mid_span_coefficients(
    model: &AeroModel,
    shapes: &BoxShapes,
    c: f64,
    b: f64,
    xh: f64,
    k: f64,
) -> [c64; 4] {
    let cp = pressure_coefficients(model, shapes, 0.0, b, k).unwrap();
    let mut v = [c64::new(0.0, 0.0); 4];
    for (i, bx) in model
        .boxes()
        .iter()
        .enumerate()
        .filter(|(_, bx)| bx.strip_index == 0)
    {
        for j in 0..2 {
            let d = cp[(i, j)] * (bx.chord / c);
            v[2 * j] += d;
            v[2 * j + 1] += d * (-(bx.force_point[0] - xh)) / c;
        }
    }
    v
}

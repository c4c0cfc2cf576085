//! The steady horseshoe vortex of the vortex-lattice part of the AIC (Biot–Savart law for a
//! bound leg and two semi-infinite trailing legs along +x).

use std::f64::consts::PI;

/// Velocity induced at `p` by a unit-circulation horseshoe: bound leg a → b and trailing legs
/// along +x from b and (inbound) from a. Points on a vortex line (or its extension) get the
/// regular limit 0 of that leg.
#[inline]
pub(crate) fn horseshoe_velocity(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    let sub = |u: [f64; 3], v: [f64; 3]| [u[0] - v[0], u[1] - v[1], u[2] - v[2]];
    let cross = |u: [f64; 3], v: [f64; 3]| {
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let norm = |u: [f64; 3]| dot(u, u).sqrt();
    let r1 = sub(p, a);
    let r2 = sub(p, b);
    let r0 = sub(b, a);
    let (n1, n2) = (norm(r1), norm(r2));
    let mut v = [0.0; 3];
    let c = cross(r1, r2);
    let c2 = dot(c, c);
    let eps2 = 1e-20 * dot(r0, r0) * dot(r0, r0);
    if c2 > eps2 && n1 > 0.0 && n2 > 0.0 {
        let f = (dot(r0, r1) / n1 - dot(r0, r2) / n2) / (4.0 * PI * c2);
        for k in 0..3 {
            v[k] += f * c[k];
        }
    }
    // Semi-infinite leg from q along +x, strength s (+1 outgoing from b, −1 into a).
    let mut leg = |r: [f64; 3], nr: f64, s: f64| {
        // x̂ × r = (0, −r_z, r_y)
        let cx = [0.0, -r[2], r[1]];
        let d2 = r[1] * r[1] + r[2] * r[2];
        if d2 > 1e-20 * dot(r0, r0) && nr > 0.0 {
            let f = s * (1.0 + r[0] / nr) / (4.0 * PI * d2);
            for k in 0..3 {
                v[k] += f * cx[k];
            }
        }
    };
    leg(r2, n2, 1.0);
    leg(r1, n1, -1.0);
    v
}

//! The vehicle's flight envelope in the Mach–altitude plane: the polygon of `[envelope] points`
//! and the dynamic-pressure limit line q = ½ρ(h)(M·a(h))² = q_max (ISA-1976), with the limit
//! speeds the clearance margins compare against: the largest Mach at an altitude and the lowest
//! altitude (largest equivalent airspeed) at a Mach number.

use asefin_core::atmosphere::{
    Atmosphere, MAX_ALTITUDE, MIN_ALTITUDE, equivalent_airspeed, velocity_of_dynamic_pressure,
};
use serde::Serialize;

/// Lowest and highest altitudes of the atmosphere model used here \[m\].
const ALTITUDE_LIMITS: (f64, f64) = (MIN_ALTITUDE, MAX_ALTITUDE);

/// Equivalent airspeed EAS = M·a(h)·√(ρ(h)/ρ₀) \[m/s\] of Mach `mach` at `altitude` \[m\]
/// (ISA-1976, the altitude clamped into its range).
pub fn equivalent_airspeed_at(mach: f64, altitude: f64) -> f64 {
    let atm = Atmosphere::at_clamped_altitude(altitude);
    equivalent_airspeed(mach * atm.speed_of_sound, atm.density)
}

/// Dynamic pressure q = ½ρ(h)(M·a(h))² \[Pa\] of Mach `mach` at `altitude` \[m\] (ISA-1976,
/// the altitude clamped into its range).
pub fn dynamic_pressure_at(mach: f64, altitude: f64) -> f64 {
    let atm = Atmosphere::at_clamped_altitude(altitude);
    atm.dynamic_pressure(mach * atm.speed_of_sound)
}

/// A flight envelope: a polygon of (Mach, altitude) vertices and/or a dynamic-pressure limit,
/// clipped to the Mach range `mach_span` of the grid that analyses it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightEnvelope {
    /// Polygon vertices (Mach [-], altitude \[m\]), in order (either sense), closed implicitly.
    pub points: Option<Vec<[f64; 2]>>,
    /// Largest dynamic pressure \[Pa\].
    pub dynamic_pressure_limit: Option<f64>,
    /// Lowest and highest Mach of the analysed grid [-]: the limit Mach at an altitude is
    /// clipped to the highest.
    pub mach_span: (f64, f64),
}

impl FlightEnvelope {
    /// Whether (`mach`, `altitude`) is inside (or on the boundary of) the envelope.
    pub fn contains(&self, mach: f64, altitude: f64) -> bool {
        let tol = 1e-9;
        let in_polygon = self
            .points
            .as_ref()
            .is_none_or(|p| on_boundary(p, mach, altitude) || point_in_polygon(p, mach, altitude));
        let in_q = self
            .dynamic_pressure_limit
            .is_none_or(|q| dynamic_pressure_at(mach, altitude) <= q * (1.0 + tol));
        in_polygon && in_q && mach <= self.mach_span.1 * (1.0 + tol)
    }

    /// The largest Mach number of the envelope at `altitude` \[m\]: the polygon's outermost
    /// edge, the dynamic-pressure line and the grid's highest Mach, the least of them; `None`
    /// when the altitude is outside the envelope.
    pub fn limit_mach_at(&self, altitude: f64) -> Option<f64> {
        let mut limit = self.mach_span.1;
        if let Some(p) = &self.points {
            let m = edge_crossings(p, altitude, false)
                .into_iter()
                .reduce(f64::max)?;
            limit = limit.min(m);
        }
        if let Some(q) = self.dynamic_pressure_limit {
            let atm = Atmosphere::at_clamped_altitude(altitude);
            limit = limit.min(velocity_of_dynamic_pressure(q, atm.density) / atm.speed_of_sound);
        }
        let low = match &self.points {
            Some(p) => edge_crossings(p, altitude, false)
                .into_iter()
                .reduce(f64::min)?,
            None => self.mach_span.0,
        };
        (limit >= low && limit > 0.0).then_some(limit)
    }

    /// The lowest altitude \[m\] of the envelope at `mach` (its largest equivalent airspeed):
    /// the polygon's lowest edge and the dynamic-pressure line, the higher of them; `None`
    /// when the Mach number is outside the envelope. Without a polygon the altitude is at
    /// least `lowest_altitude` (the grid's).
    pub fn limit_altitude_at(&self, mach: f64, lowest_altitude: f64) -> Option<f64> {
        if mach > self.mach_span.1 * (1.0 + 1e-9) {
            return None;
        }
        let (mut low, high) = match &self.points {
            Some(p) => {
                let c = edge_crossings(p, mach, true);
                (
                    c.iter().copied().reduce(f64::min)?,
                    c.iter().copied().reduce(f64::max)?,
                )
            }
            None => (lowest_altitude, ALTITUDE_LIMITS.1),
        };
        if let Some(q) = self.dynamic_pressure_limit {
            low = low.max(altitude_of_dynamic_pressure(mach, q));
        }
        (low <= high).then_some(low)
    }
}

/// The altitude \[m\] where Mach `mach` flies at dynamic pressure `q` \[Pa\] (q decreases with
/// altitude), the atmosphere's ends when q is out of reach.
fn altitude_of_dynamic_pressure(mach: f64, q: f64) -> f64 {
    let (lo, hi) = ALTITUDE_LIMITS;
    let at = |h: f64| dynamic_pressure_at(mach, h);
    if at(lo) <= q {
        return lo;
    }
    if at(hi) >= q {
        return hi;
    }
    bisect_altitude(at, q)
}

/// The altitude \[m\] where Mach `mach` flies at equivalent airspeed `eas` \[m/s\] (EAS falls
/// with altitude), by bisection over the atmosphere's range; `None` out of reach.
pub fn altitude_of_equivalent_airspeed(mach: f64, eas: f64) -> Option<f64> {
    let (lo, hi) = ALTITUDE_LIMITS;
    let at = |h: f64| equivalent_airspeed_at(mach, h);
    (at(lo) >= eas && at(hi) <= eas).then(|| bisect_altitude(at, eas))
}

/// The altitude \[m\] in the atmosphere's range where `f`, falling with altitude from above
/// `target` at the lowest to below it at the highest, equals `target` (80 bisections).
fn bisect_altitude(f: impl Fn(f64) -> f64, target: f64) -> f64 {
    let (mut lo, mut hi) = ALTITUDE_LIMITS;
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Where the polygon's edges cross the line altitude = `value` (returning Machs) or, with
/// `vertical`, the line Mach = `value` (returning altitudes).
fn edge_crossings(points: &[[f64; 2]], value: f64, vertical: bool) -> Vec<f64> {
    let (along, across) = if vertical { (0, 1) } else { (1, 0) };
    let n = points.len();
    let mut out = Vec::new();
    for k in 0..n {
        let (a, b) = (points[k], points[(k + 1) % n]);
        let (lo, hi) = (a[along].min(b[along]), a[along].max(b[along]));
        if value < lo || value > hi {
            continue;
        }
        if hi == lo {
            out.push(a[across]);
            out.push(b[across]);
        } else {
            let t = (value - a[along]) / (b[along] - a[along]);
            out.push(a[across] + t * (b[across] - a[across]));
        }
    }
    out
}

/// Even–odd ray casting in the (Mach, altitude) plane.
fn point_in_polygon(points: &[[f64; 2]], mach: f64, altitude: f64) -> bool {
    let n = points.len();
    let mut inside = false;
    for k in 0..n {
        let (a, b) = (points[k], points[(k + 1) % n]);
        if (a[1] > altitude) != (b[1] > altitude) {
            let m = a[0] + (altitude - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if mach < m {
                inside = !inside;
            }
        }
    }
    inside
}

/// Whether the point lies on an edge (relative tolerance 1e-9 of the polygon's extent).
fn on_boundary(points: &[[f64; 2]], mach: f64, altitude: f64) -> bool {
    let n = points.len();
    (0..n).any(|k| {
        let (a, b) = (points[k], points[(k + 1) % n]);
        let scale_m = (a[0] - b[0]).abs().max(1.0);
        let scale_h = (a[1] - b[1]).abs().max(1.0);
        let (dm, dh) = ((b[0] - a[0]) / scale_m, (b[1] - a[1]) / scale_h);
        let (pm, ph) = ((mach - a[0]) / scale_m, (altitude - a[1]) / scale_h);
        let len2 = dm * dm + dh * dh;
        if len2 == 0.0 {
            return pm.abs() < 1e-9 && ph.abs() < 1e-9;
        }
        let t = ((pm * dm + ph * dh) / len2).clamp(0.0, 1.0);
        let (em, eh) = (pm - t * dm, ph - t * dh);
        (em * em + eh * eh).sqrt() < 1e-9
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> FlightEnvelope {
        FlightEnvelope {
            points: Some(vec![
                [0.5, 0.0],
                [2.0, 0.0],
                [2.0, 10_000.0],
                [0.5, 10_000.0],
            ]),
            dynamic_pressure_limit: None,
            mach_span: (0.3, 3.0),
        }
    }

    /// A rectangle: inside, outside, on the edge; its limit Mach and altitude are its edges.
    #[test]
    fn rectangle_limits_are_its_edges() {
        let e = square();
        assert!(e.contains(1.0, 5000.0) && e.contains(2.0, 5000.0) && e.contains(0.5, 0.0));
        assert!(!e.contains(2.1, 5000.0) && !e.contains(1.0, 10_001.0) && !e.contains(0.4, 10.0));
        assert_eq!(e.limit_mach_at(3000.0), Some(2.0));
        assert_eq!(e.limit_mach_at(12_000.0), None);
        assert_eq!(e.limit_altitude_at(1.0, 0.0), Some(0.0));
        assert_eq!(e.limit_altitude_at(2.5, 0.0), None);
    }

    proptest::proptest! {
        /// The limits and the membership test agree: just below the limit Mach at an altitude
        /// is inside, just above is outside; at the limit altitude of a Mach the dynamic
        /// pressure is the limit (when the line, not the grid, decides).
        #[test]
        fn limits_bound_the_inside(q in 5.0e3f64..2.0e5, h in 0.0f64..20_000.0, m in 0.3f64..3.0) {
            let e = FlightEnvelope { points: None, dynamic_pressure_limit: Some(q), mach_span: (0.3, 3.0) };
            if let Some(m_lim) = e.limit_mach_at(h) {
                proptest::prop_assert!(e.contains(m_lim * (1.0 - 1e-6), h));
                if m_lim < 3.0 {
                    proptest::prop_assert!(!e.contains(m_lim * (1.0 + 1e-6), h));
                }
            }
            if let Some(h_lim) = e.limit_altitude_at(m, 0.0)
                && h_lim > 0.0
                && h_lim < 86_000.0
            {
                proptest::prop_assert!((dynamic_pressure_at(m, h_lim) / q - 1.0).abs() < 1e-9);
                proptest::prop_assert!(e.contains(m, h_lim + 1.0) && !e.contains(m, h_lim - 1.0));
            }
        }
    }

    /// The dynamic-pressure line: ½ρ(h)(M a(h))² = q at the limit, against the ISA values at
    /// sea level (ρ = 1.225, a = 340.294: M 0.8 flies at 48.6 kPa).
    #[test]
    fn dynamic_pressure_line_meets_isa() {
        let q = 0.5 * 1.225 * (0.8 * 340.294f64).powi(2);
        let e = FlightEnvelope {
            points: None,
            dynamic_pressure_limit: Some(q),
            mach_span: (0.3, 3.0),
        };
        let m = e.limit_mach_at(0.0).expect("sea level is inside");
        assert!((m - 0.8).abs() < 1e-4, "{m}");
        let h = e.limit_altitude_at(2.0, 0.0).expect("Mach 2 is inside");
        assert!((dynamic_pressure_at(2.0, h) / q - 1.0).abs() < 1e-9 && h > 0.0);
        assert_eq!(e.limit_altitude_at(0.5, 0.0), Some(0.0));
        // The grid clips the limit Mach at altitude.
        assert_eq!(e.limit_mach_at(40_000.0), Some(3.0));
    }
}

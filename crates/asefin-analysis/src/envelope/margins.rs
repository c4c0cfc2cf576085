//! The matched flutter boundary and the clearance margins, from the grid of flutter speeds
//! U_f(M_i, h_j) (aerodynamics at M_i, ISA density at h_j).
//!
//! The flight speed at a grid point is U = M_i·a(h_j); the speed ratio r = U_f/U. Flutter
//! happens in flight where r < 1. The matched boundary at Mach M is the altitude h_f where
//! r = 1 (linear in h between the bracketing grid altitudes); at altitude h, the matched flutter
//! Mach M_f where r = 1 (linear in M between the bracketing grid Machs, never across the
//! transonic gap). The margins on equivalent airspeed (EAS = U·√(ρ/ρ₀)):
//!
//! - at constant Mach: EAS_f(M) = M·a(h_f)·√σ(h_f) against the envelope's largest EAS at that
//!   Mach (its lowest altitude), margin = EAS_f/EAS_lim − 1;
//! - at constant altitude: M_f·a(h)·√σ(h) against M_lim(h)·a(h)·√σ(h), margin = M_f/M_lim − 1.
//!
//! When no crossing is bracketed the margin is a bound, stated by its [`MarginKind`].

use super::geometry::{FlightEnvelope, equivalent_airspeed_at};
use asefin_core::atmosphere::{Atmosphere, equivalent_airspeed};
use serde::Serialize;

/// How a flutter equivalent airspeed of a margin was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MarginKind {
    /// The matched point, bracketed by two grid points.
    Matched,
    /// No flutter in flight anywhere along the line: the flutter EAS at fixed aerodynamic
    /// Mach of the grid point nearest the envelope's limit (the non-matched margin there).
    NoMatchedFlutter,
    /// As `NoMatchedFlutter`, and that point's sweep found no flutter: its end is used, a
    /// lower bound of the flutter speed (conservative).
    NoFlutterInSweep,
    /// Flutter in flight at the first grid point already: the matched point lies outside the
    /// grid; the flutter EAS at that first point is used (an upper bound of the margin).
    BeyondGrid,
    /// The matched Mach lies in the transonic gap between the last subsonic and the first
    /// supersonic grid Mach: the last Mach without flutter is used (a lower bound of the
    /// flutter speed, conservative).
    TransonicGap,
    /// The line reaches a grid Mach not analysed (the transonic band) before any flutter: the
    /// flight EAS of the last analysed Mach is all that is known (a lower bound of the flutter
    /// EAS, never a pass — the band itself is not cleared).
    NotAnalysed,
}

impl MarginKind {
    /// Whether the flutter EAS of this kind is a lower bound of the flutter EAS, not the flutter
    /// EAS (no flutter in the sweep, the transonic gap, a Mach not analysed).
    pub fn is_lower_bound(self) -> bool {
        matches!(
            self,
            Self::NoFlutterInSweep | Self::TransonicGap | Self::NotAnalysed
        )
    }
}

/// One margin on equivalent airspeed against its requirement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EasMargin {
    /// The line: the Mach number [-] (constant Mach) or the altitude \[m\] (constant altitude).
    pub at: f64,
    /// The envelope's limit: altitude \[m\] of the largest EAS (constant Mach) or largest Mach
    /// [-] (constant altitude).
    pub limit: f64,
    /// Largest equivalent airspeed of the envelope on the line \[m/s\].
    pub limit_equivalent_airspeed: f64,
    /// Matched flutter altitude \[m\] (constant Mach) or Mach [-] (constant altitude), when
    /// bracketed.
    pub flutter_at: Option<f64>,
    /// Flutter equivalent airspeed \[m/s\] (see `kind`).
    pub flutter_equivalent_airspeed: f64,
    /// EAS_f/EAS_lim − 1 [-].
    pub margin: f64,
    /// The required margin [-].
    pub required: f64,
    /// How `flutter_equivalent_airspeed` was obtained.
    pub kind: MarginKind,
    /// margin ≥ required (a bound that is not conservative never passes).
    pub passed: bool,
}

/// The flutter data of one grid point that the margins need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridFlutter {
    /// Grid Mach [-].
    pub mach: f64,
    /// Grid altitude \[m\].
    pub altitude: f64,
    /// Lowest flutter speed at this point \[m/s\], if any up to `sweep_end`.
    pub flutter_velocity: Option<f64>,
    /// Highest velocity of the point's sweep \[m/s\].
    pub sweep_end: f64,
    /// Whether the point was analysed (a transonic point without a method was not: it counts
    /// as unsafe, ratio 0, so that no margin is ever read across it).
    pub analysed: bool,
}

impl GridFlutter {
    /// Flight speed M·a(h) \[m/s\].
    pub fn flight_speed(&self) -> f64 {
        self.mach * Atmosphere::at_clamped_altitude(self.altitude).speed_of_sound
    }

    /// Speed ratio U_f/U (the sweep's end over U without flutter: a lower bound; 0 for a
    /// point not analysed).
    pub fn ratio(&self) -> f64 {
        if !self.analysed {
            return 0.0;
        }
        self.flutter_velocity.unwrap_or(self.sweep_end) / self.flight_speed()
    }

    /// Speed excess U_f − U \[m/s\] (the sweep's end for U_f without flutter), the quantity
    /// interpolated to zero at a matched point (exact for U_f linear in M at one altitude).
    pub fn excess(&self) -> f64 {
        self.flutter_velocity.unwrap_or(self.sweep_end) - self.flight_speed()
    }

    /// Flutter EAS at fixed aerodynamic Mach \[m/s\] (the sweep's end without flutter).
    pub fn flutter_eas(&self) -> f64 {
        equivalent_airspeed(
            self.flutter_velocity.unwrap_or(self.sweep_end),
            Atmosphere::at_clamped_altitude(self.altitude).density,
        )
    }
}

/// `x` where the line through (x0, d0), (x1, d1) has d = 0.
fn crossing(x0: f64, d0: f64, x1: f64, d1: f64) -> f64 {
    if (d1 - d0).abs() < f64::MIN_POSITIVE {
        return 0.5 * (x0 + x1);
    }
    x0 - d0 / (d1 - d0) * (x1 - x0)
}

/// The non-matched flutter EAS of the grid point of `line` whose coordinate (`coordinate` of
/// it) is nearest `limit`.
fn nearest_to_limit(
    line: &[GridFlutter],
    limit: f64,
    coordinate: impl Fn(&GridFlutter) -> f64,
) -> (Option<f64>, f64, MarginKind) {
    let nearest = line.iter().min_by(|a, b| {
        (coordinate(a) - limit)
            .abs()
            .total_cmp(&(coordinate(b) - limit).abs())
    });
    match nearest {
        Some(p) if p.flutter_velocity.is_some() => {
            (None, p.flutter_eas(), MarginKind::NoMatchedFlutter)
        }
        Some(p) => (None, p.flutter_eas(), MarginKind::NoFlutterInSweep),
        None => (None, f64::INFINITY, MarginKind::NoFlutterInSweep),
    }
}

/// The matched boundary and margin at constant Mach of one column (one Mach, altitudes
/// ascending), the envelope's limit at `limit_altitude` \[m\]: (boundary altitude, flutter EAS,
/// kind).
pub fn constant_mach_flutter(
    column: &[GridFlutter],
    limit_altitude: f64,
) -> (Option<f64>, f64, MarginKind) {
    let Some(top_unsafe) = column.iter().rposition(|p| p.ratio() < 1.0) else {
        return nearest_to_limit(column, limit_altitude, |p| p.altitude);
    };
    let m = column[top_unsafe].mach;
    if top_unsafe + 1 == column.len() {
        return (
            None,
            column[top_unsafe].flutter_eas(),
            MarginKind::BeyondGrid,
        );
    }
    let (a, b) = (column[top_unsafe], column[top_unsafe + 1]);
    let h = crossing(a.altitude, a.excess(), b.altitude, b.excess());
    (Some(h), equivalent_airspeed_at(m, h), MarginKind::Matched)
}

/// The matched flutter Mach at constant altitude of one row (one altitude, Machs ascending),
/// never interpolated across Mach 1 nor into a point not analysed, with the envelope's limit
/// at `limit_mach`: (flutter Mach, flutter EAS, kind).
pub fn constant_altitude_flutter(
    row: &[GridFlutter],
    limit_mach: f64,
) -> (Option<f64>, f64, MarginKind) {
    let Some(first_unsafe) = row.iter().position(|p| p.ratio() < 1.0) else {
        return nearest_to_limit(row, limit_mach, |p| p.mach);
    };
    if first_unsafe == 0 {
        return (None, row[0].flutter_eas(), MarginKind::BeyondGrid);
    }
    let (a, b) = (row[first_unsafe - 1], row[first_unsafe]);
    // Never into a point not analysed (the transonic band), never across Mach 1.
    if !b.analysed {
        return (
            None,
            equivalent_airspeed_at(a.mach, a.altitude),
            MarginKind::NotAnalysed,
        );
    }
    if a.mach < 1.0 && b.mach >= 1.0 {
        return (
            None,
            equivalent_airspeed_at(a.mach, a.altitude),
            MarginKind::TransonicGap,
        );
    }
    let m = crossing(a.mach, a.excess(), b.mach, b.excess());
    (
        Some(m),
        equivalent_airspeed_at(m, a.altitude),
        MarginKind::Matched,
    )
}

/// The margin of a flutter EAS over the envelope's limit on a line.
pub fn eas_margin(
    at: f64,
    limit: f64,
    limit_eas: f64,
    flutter: (Option<f64>, f64, MarginKind),
    required: f64,
) -> EasMargin {
    let (flutter_at, eas, kind) = flutter;
    let margin = eas / limit_eas - 1.0;
    EasMargin {
        at,
        limit,
        limit_equivalent_airspeed: limit_eas,
        flutter_at,
        flutter_equivalent_airspeed: eas,
        margin,
        required,
        kind,
        // BeyondGrid overestimates the flutter EAS (the matched point lies beyond the grid's
        // first point): it cannot clear a line; nor can a line through a Mach not analysed.
        passed: margin >= required
            && kind != MarginKind::BeyondGrid
            && kind != MarginKind::NotAnalysed,
    }
}

/// The constant-Mach margins of every grid Mach inside the envelope (`grid[i][j]`: Mach i,
/// altitude j).
pub fn constant_mach_margins(
    grid: &[Vec<GridFlutter>],
    envelope: &FlightEnvelope,
    lowest_altitude: f64,
    required: f64,
) -> Vec<EasMargin> {
    grid.iter()
        .filter_map(|column| {
            // A Mach not analysed has no margin (the envelope is not cleared there).
            let first = column.first().filter(|p| p.analysed)?;
            let m = first.mach;
            let h_lim = envelope.limit_altitude_at(m, lowest_altitude)?;
            let limit_eas = equivalent_airspeed_at(m, h_lim);
            Some(eas_margin(
                m,
                h_lim,
                limit_eas,
                constant_mach_flutter(column, h_lim),
                required,
            ))
        })
        .collect()
}

/// The constant-altitude margins of every grid altitude inside the envelope.
pub fn constant_altitude_margins(
    grid: &[Vec<GridFlutter>],
    envelope: &FlightEnvelope,
    required: f64,
) -> Vec<EasMargin> {
    let altitudes = grid.first().map_or(0, Vec::len);
    (0..altitudes)
        .filter_map(|j| {
            let row: Vec<GridFlutter> = grid.iter().map(|c| c[j]).collect();
            let h = row.first()?.altitude;
            let m_lim = envelope.limit_mach_at(h)?;
            let limit_eas = equivalent_airspeed_at(m_lim, h);
            Some(eas_margin(
                h,
                m_lim,
                limit_eas,
                constant_altitude_flutter(&row, m_lim),
                required,
            ))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use asefin_core::atmosphere::SEA_LEVEL_DENSITY;

    /// A fin whose flutter EAS is the same 300 m/s everywhere (U_f = 300/√σ): the matched
    /// boundary at Mach M is where M·a(h)·√σ(h) = 300 m/s, found on a coarse grid within the
    /// linear interpolation's error; the constant-altitude crossing likewise.
    #[test]
    fn constant_flutter_eas_gives_the_eas_line() {
        let eas_f = 300.0;
        let altitudes: Vec<f64> = (0..=15).map(|k| 1000.0 * k as f64).collect();
        let machs = [0.5, 0.8, 1.5, 2.0, 2.5];
        let grid: Vec<Vec<GridFlutter>> = machs
            .iter()
            .map(|&m| {
                altitudes
                    .iter()
                    .map(|&h| {
                        let sigma = Atmosphere::at_clamped_altitude(h).density / SEA_LEVEL_DENSITY;
                        GridFlutter {
                            analysed: true,
                            mach: m,
                            altitude: h,
                            flutter_velocity: Some(eas_f / sigma.sqrt()),
                            sweep_end: 1e4,
                        }
                    })
                    .collect()
            })
            .collect();
        // Mach 2: EAS(M 2, h) = 300 at h ≈ 11.6 km.
        let (h, eas, kind) = constant_mach_flutter(&grid[3], 0.0);
        assert_eq!(kind, MarginKind::Matched);
        let h = h.expect("a matched altitude");
        assert!(
            (equivalent_airspeed_at(2.0, h) / eas_f - 1.0).abs() < 0.01,
            "{h}"
        );
        assert!((eas / eas_f - 1.0).abs() < 0.01);
        // Mach 0.5 flies below 300 m/s EAS everywhere: no matched flutter, EAS 300 at the limit.
        let (_, eas, kind) = constant_mach_flutter(&grid[0], 0.0);
        assert_eq!(kind, MarginKind::NoMatchedFlutter);
        assert!((eas - eas_f).abs() < 1e-9);
        // At 10 km the matched Mach is 300/(a√σ) ≈ 1.74, between 1.5 and 2.0.
        let row: Vec<GridFlutter> = grid.iter().map(|c| c[10]).collect();
        let (m, _, kind) = constant_altitude_flutter(&row, 2.5);
        let atm = Atmosphere::at_clamped_altitude(10_000.0);
        let exact = eas_f / (atm.speed_of_sound * (atm.density / SEA_LEVEL_DENSITY).sqrt());
        assert_eq!(kind, MarginKind::Matched);
        assert!(
            (m.expect("a matched Mach") - exact).abs() < 1e-9,
            "{m:?} {exact}"
        );
        // At sea level it lies between 0.8 and 1.5, across the gap: the conservative bound.
        let row: Vec<GridFlutter> = grid.iter().map(|c| c[0]).collect();
        let (m, eas, kind) = constant_altitude_flutter(&row, 2.5);
        assert_eq!((m, kind), (None, MarginKind::TransonicGap));
        assert!((eas - equivalent_airspeed_at(0.8, 0.0)).abs() < 1e-9);
    }

    /// A point not analysed (the transonic band) counts as unsafe and is never interpolated
    /// into: a row safe at 0.9 and 0.95 whose next point, Mach 1.0, was not analysed gets the
    /// conservative bound at 0.95 (kind not-analysed, never a pass); a crossing between two
    /// analysed subsonic Machs at and below the band's start (0.9 safe, 0.95 unsafe) is matched
    /// between them.
    #[test]
    fn a_point_not_analysed_is_not_interpolated_into() {
        let safe = |mach: f64| GridFlutter {
            mach,
            altitude: 0.0,
            flutter_velocity: None,
            sweep_end: 2000.0,
            analysed: true,
        };
        let row = [
            safe(0.9),
            safe(0.95),
            GridFlutter {
                analysed: false,
                sweep_end: 0.0,
                ..safe(1.0)
            },
            safe(1.1),
        ];
        assert_eq!(row[2].ratio(), 0.0);
        let (m, eas, kind) = constant_altitude_flutter(&row, 1.1);
        assert_eq!((m, kind), (None, MarginKind::NotAnalysed));
        assert!((eas - equivalent_airspeed_at(0.95, 0.0)).abs() < 1e-9);
        let margin = eas_margin(0.0, 1.1, 1.0, (m, eas, kind), -1.0);
        assert!(!margin.passed);
        // 0.95 flutters in flight (U_f = 0.97·U): matched between 0.9 and 0.95.
        let mut unsafe_95 = row;
        unsafe_95[1].flutter_velocity = Some(0.97 * unsafe_95[1].flight_speed());
        let (m, _, kind) = constant_altitude_flutter(&unsafe_95, 1.1);
        assert_eq!(kind, MarginKind::Matched);
        assert!(m.is_some_and(|m| (0.9..0.95).contains(&m)), "{m:?}");
    }
}

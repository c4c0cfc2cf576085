//! Flight conditions of a flutter analysis: fixed Mach and density, or matched point
//! (Mach = U/a(h), ρ = ρ(h) from ISA-1976), and the matched-point Mach iteration.
//!
//! Dynamic pressure q = ρU²/2; Mach M = U/a.

use crate::error::{AnalysisError, Result, check_positive};
use asefin_core::atmosphere::Atmosphere;
use asefin_core::flight::FlightCondition;
use serde::{Deserialize, Serialize};

/// How velocity maps to a flight condition along a root locus / V-g sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum FlightSchedule {
    /// Fixed Mach number and density (the classical non-matched flutter analysis; one GAF
    /// set and one RFA serve all velocities).
    Fixed {
        /// Air density ρ [kg/m³].
        density: f64,
        /// Mach number M [-].
        mach: f64,
    },
    /// Constant air, fixed Mach number of the aerodynamics: ρ and a of `atmosphere` (an ISA
    /// altitude or a wind tunnel's state, so the flight Mach U/a is known at every velocity),
    /// the aerodynamics at `mach`. The non-matched analysis of one GAF table in given air.
    FixedMachInAtmosphere {
        /// The air flown in.
        atmosphere: Atmosphere,
        /// Mach number of the aerodynamics M [-].
        mach: f64,
    },
    /// Constant altitude, matched point: ρ = ρ_ISA(h), M = U/a_ISA(h) at every velocity
    /// (the model closure must supply aerodynamics at that Mach).
    MatchedAltitude {
        /// Geometric altitude h \[m\].
        altitude: f64,
    },
}

impl FlightSchedule {
    /// The ISA state at `altitude` \[m\] with the aerodynamics at Mach `mach`
    /// ([`FlightSchedule::FixedMachInAtmosphere`]: the flight points carry the altitude and the
    /// speed of sound).
    ///
    /// # Errors
    /// Altitude outside the ISA range, a Mach number that is not finite and ≥ 0.
    pub fn fixed_at_altitude(altitude: f64, mach: f64) -> Result<Self> {
        Self::fixed_in(Atmosphere::at_altitude(altitude)?, mach)
    }

    /// Fixed Mach number `mach` of the aerodynamics in the air `atmosphere` (an ISA state or a
    /// wind tunnel's).
    ///
    /// # Errors
    /// [`AnalysisError::InvalidValue`] for a negative or non-finite Mach number.
    pub fn fixed_in(atmosphere: Atmosphere, mach: f64) -> Result<Self> {
        let s = Self::FixedMachInAtmosphere { atmosphere, mach };
        s.validate()?;
        Ok(s)
    }

    /// Checks the parameters (density > 0, Mach ≥ 0, altitude within ISA).
    ///
    /// # Errors
    /// [`AnalysisError::InvalidValue`] or the atmosphere's range error.
    pub fn validate(&self) -> Result<()> {
        match *self {
            Self::Fixed { density, mach } => {
                check_positive(density, "density [kg/m^3]")?;
                check_mach(mach)
            }
            Self::FixedMachInAtmosphere { atmosphere, mach } => {
                check_positive(atmosphere.density, "density [kg/m^3]")?;
                check_mach(mach)
            }
            Self::MatchedAltitude { altitude } => {
                Atmosphere::at_altitude(altitude)?;
                Ok(())
            }
        }
    }

    /// The flight condition at velocity `velocity` \[m/s\].
    ///
    /// # Errors
    /// Altitude outside the ISA range.
    pub fn at_velocity(&self, velocity: f64) -> Result<FlightCondition> {
        match *self {
            Self::Fixed { density, mach } => {
                Ok(FlightCondition::new(density, velocity)?.with_mach(mach))
            }
            Self::FixedMachInAtmosphere { atmosphere, mach } => Ok(
                FlightCondition::from_atmosphere_velocity(&atmosphere, velocity)?.with_mach(mach),
            ),
            Self::MatchedAltitude { altitude } => {
                let atm = Atmosphere::at_altitude(altitude)?;
                Ok(FlightCondition::from_atmosphere_velocity(&atm, velocity)?)
            }
        }
    }

    /// Density at this schedule [kg/m³].
    ///
    /// # Errors
    /// Altitude outside the ISA range.
    pub fn density(&self) -> Result<f64> {
        match *self {
            Self::Fixed { density, .. } => Ok(density),
            Self::FixedMachInAtmosphere { atmosphere, .. } => Ok(atmosphere.density),
            Self::MatchedAltitude { altitude } => Ok(Atmosphere::at_altitude(altitude)?.density),
        }
    }

    /// Velocities U = √(2q/ρ) \[m/s\] for the dynamic pressures `dynamic_pressures` \[Pa\].
    ///
    /// # Errors
    /// Negative or non-finite dynamic pressure.
    pub fn velocities_for_dynamic_pressures(&self, dynamic_pressures: &[f64]) -> Result<Vec<f64>> {
        let rho = self.density()?;
        dynamic_pressures
            .iter()
            .map(|&q| {
                if !(q.is_finite() && q >= 0.0) {
                    return Err(AnalysisError::InvalidValue {
                        what: "dynamic pressure [Pa]".into(),
                        value: q,
                        expected: "a finite value ≥ 0".into(),
                    });
                }
                Ok(asefin_core::atmosphere::velocity_of_dynamic_pressure(
                    q, rho,
                ))
            })
            .collect()
    }
}

/// A Mach number of the aerodynamics: finite and ≥ 0.
fn check_mach(mach: f64) -> Result<()> {
    if mach.is_finite() && mach >= 0.0 {
        Ok(())
    } else {
        Err(AnalysisError::InvalidValue {
            what: "Mach number".into(),
            value: mach,
            expected: "a finite value ≥ 0".into(),
        })
    }
}

/// Result of the matched-point Mach iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MatchedPoint {
    /// Mach number at convergence, M = U_f / a(h) [-].
    pub mach: f64,
    /// Flutter velocity at that Mach \[m/s\].
    pub velocity: f64,
    /// Iterations used.
    pub iterations: usize,
}

/// How a matched-point iteration ([`iterate_matched_point`]) ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "outcome", rename_all = "kebab-case")]
pub enum MatchedPointSearch {
    /// The Mach number settled: the matched point.
    Matched(MatchedPoint),
    /// The fixed-Mach analysis of iteration `iteration` (1 = the starting Mach) found no
    /// flutter at Mach `mach` [-]: there is no matched point in the analysed speeds.
    NoFlutter {
        /// The Mach number of the analysis that found no flutter [-].
        mach: f64,
        /// Its iteration, 1-based.
        iteration: usize,
    },
}

impl MatchedPointSearch {
    /// The matched point, if the iteration found one.
    pub fn point(&self) -> Option<MatchedPoint> {
        match self {
            Self::Matched(p) => Some(*p),
            Self::NoFlutter { .. } => None,
        }
    }
}

/// Matched-point iteration in the air `atmosphere` (an ISA altitude or a wind tunnel's state):
/// starting from `initial_mach`, runs a fixed-Mach flutter analysis
/// `flutter_velocity_at(density, mach)` (returning the lowest flutter speed \[m/s\] at that
/// Mach, or `None`), sets M ← U_f / a, and repeats until
/// |ΔM| ≤ `mach_tolerance` (at most `max_iterations`).
///
/// Each fixed-Mach analysis typically needs its own GAF table and RFA; the closure owns that.
///
/// # Errors
/// [`AnalysisError::NoConvergence`] if the iteration does not settle, or the closure's error.
/// An analysis that finds no flutter ends the search with [`MatchedPointSearch::NoFlutter`],
/// naming its Mach number.
pub fn iterate_matched_point<F>(
    atmosphere: &Atmosphere,
    initial_mach: f64,
    mach_tolerance: f64,
    max_iterations: usize,
    mut flutter_velocity_at: F,
) -> Result<MatchedPointSearch>
where
    F: FnMut(f64, f64) -> Result<Option<f64>>,
{
    let atm = *atmosphere;
    check_positive(mach_tolerance, "Mach tolerance")?;
    let mut mach = initial_mach;
    let mut change = f64::INFINITY;
    for iteration in 1..=max_iterations.max(1) {
        let Some(velocity) = flutter_velocity_at(atm.density, mach)? else {
            return Ok(MatchedPointSearch::NoFlutter { mach, iteration });
        };
        let next = atm.mach(velocity);
        change = (next - mach).abs();
        mach = next;
        if change <= mach_tolerance {
            return Ok(MatchedPointSearch::Matched(MatchedPoint {
                mach,
                velocity,
                iterations: iteration,
            }));
        }
    }
    Err(AnalysisError::NoConvergence {
        what: "matched-point Mach iteration".into(),
        iterations: max_iterations,
        last_change: change,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Source: ISA-1976 sea level ρ = 1.2250 kg/m³, a = 340.29 m/s. A model whose flutter
    /// speed is U_f(M) = 200(1 + 0.5M) m/s has the matched point M = 200/(a − 100).
    #[test]
    fn matched_point_iteration_converges_to_fixed_point() {
        let sea_level = Atmosphere::at_altitude(0.0).unwrap();
        let mp = iterate_matched_point(&sea_level, 0.5, 1e-10, 100, |rho, m| {
            assert!((rho - 1.225).abs() < 1e-3);
            Ok(Some(200.0 * (1.0 + 0.5 * m)))
        })
        .unwrap()
        .point()
        .unwrap();
        let expected = 200.0 / (340.294 - 100.0);
        assert!((mp.mach - expected).abs() < 1e-4, "{mp:?}");
    }

    /// A model that flutters only below Mach 1 (U_f = 300 m/s there, none above): started at
    /// Mach 0.5, the first analysis finds 300 m/s, M ← 300/340.294 = 0.8816; the second finds it
    /// again and settles. Started at Mach 1.2 the first analysis finds none: the search names
    /// that Mach and iteration 1.
    #[test]
    fn a_search_without_flutter_names_the_mach_it_stopped_at() {
        let sea_level = Atmosphere::at_altitude(0.0).unwrap();
        let model = |_rho: f64, m: f64| Ok((m < 1.0).then_some(300.0));
        let found = iterate_matched_point(&sea_level, 0.5, 1e-6, 10, model).unwrap();
        let p = found.point().unwrap();
        assert!(
            (p.mach - 300.0 / 340.294).abs() < 1e-4 && p.iterations == 2,
            "{p:?}"
        );
        let none = iterate_matched_point(&sea_level, 1.2, 1e-6, 10, model).unwrap();
        assert_eq!(
            none,
            MatchedPointSearch::NoFlutter {
                mach: 1.2,
                iteration: 1
            }
        );
        assert_eq!(none.point(), None);
    }

    #[test]
    fn schedule_points_and_errors() {
        let s = FlightSchedule::MatchedAltitude { altitude: 0.0 };
        let p = s.at_velocity(340.294).unwrap();
        assert!((p.mach.unwrap() - 1.0).abs() < 1e-4);
        assert!((p.dynamic_pressure() - 0.5 * 1.225 * 340.294f64.powi(2)).abs() < 100.0);
        let bad = FlightSchedule::Fixed {
            density: -1.0,
            mach: 0.5,
        };
        assert!(bad.validate().unwrap_err().to_string().contains("density"));
        let v = FlightSchedule::Fixed {
            density: 2.0,
            mach: 0.0,
        }
        .velocities_for_dynamic_pressures(&[100.0])
        .unwrap();
        assert!((v[0] - 10.0).abs() < 1e-12);
    }

    /// Source: ISA-1976 at 5 km, ρ = 0.73643 kg/m³, a = 320.55 m/s. A fixed-Mach schedule at an
    /// altitude keeps the aerodynamics' Mach and knows the flight Mach U/a and the altitude.
    #[test]
    fn fixed_mach_at_altitude_carries_the_flight_condition() {
        let s = FlightSchedule::fixed_at_altitude(5000.0, 0.75).unwrap();
        let p = s.at_velocity(160.0).unwrap();
        assert_eq!(p.mach, Some(0.75));
        assert_eq!(p.altitude, Some(5000.0));
        assert!((p.density - 0.736_43).abs() < 5e-4, "{p:?}");
        assert!(
            (p.flight_mach().unwrap() - 160.0 / 320.55).abs() < 1e-4,
            "{p:?}"
        );
        assert_eq!(s.density().unwrap(), p.density);
        assert!(FlightSchedule::fixed_at_altitude(0.0, f64::NAN).is_err());
        assert!(FlightSchedule::fixed_at_altitude(1e6, 0.5).is_err());
    }
}

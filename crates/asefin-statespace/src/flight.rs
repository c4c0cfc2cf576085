//! The flight condition: air density ρ and true airspeed U, from which the aeroelastic matrices
//! of the paper (after eq 8) are formed with q = ρU²/2 and the lag poles (U/b)β_n.
//!
//! Constructors cover the ways a `[flight]` section can specify the condition: altitude (via
//! the ISA-1976 atmosphere of `asefin_core::atmosphere`) with Mach number, velocity or
//! dynamic pressure, or density with velocity or dynamic pressure. Changing the flight
//! condition never touches the GAF or the RFA: the RFA is in terms of the reduced Laplace
//! variable p = sb/U, and only the assembly of the state space depends on ρ and U.

use crate::{Result, StateSpaceError};
use asefin_core::atmosphere::Atmosphere;

/// Air density and airspeed of one flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightCondition {
    /// Air density ρ [kg/m³].
    pub density: f64,
    /// True airspeed U [m/s].
    pub velocity: f64,
}

fn non_negative(what: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(StateSpaceError::InvalidParameter {
            what: what.into(),
            value,
            expected: "a finite value ≥ 0".into(),
        })
    }
}

impl FlightCondition {
    /// From density ρ [kg/m³] and velocity U [m/s] (both finite and ≥ 0).
    pub fn new(density: f64, velocity: f64) -> Result<Self> {
        Ok(Self {
            density: non_negative("density [kg/m³]", density)?,
            velocity: non_negative("velocity [m/s]", velocity)?,
        })
    }

    /// In vacuo: ρ = 0, U = 0 (q = 0, no aerodynamic terms at all).
    pub fn vacuum() -> Self {
        Self {
            density: 0.0,
            velocity: 0.0,
        }
    }

    /// ISA-1976 density at geometric `altitude` \[m\], U = `mach` · a(altitude).
    ///
    /// ```
    /// use asefin_statespace::FlightCondition;
    /// // The paper's Table 2: sea level, M 0.75.
    /// let f = FlightCondition::from_altitude_mach(0.0, 0.75).unwrap();
    /// assert!((f.velocity - 0.75 * 340.294).abs() < 1e-2);
    /// assert!((f.dynamic_pressure() - 0.5 * 1.225 * f.velocity.powi(2)).abs() < 1.0);
    /// ```
    pub fn from_altitude_mach(altitude: f64, mach: f64) -> Result<Self> {
        let atm = Atmosphere::at_altitude(altitude)?;
        let mach = non_negative("Mach number [-]", mach)?;
        Self::new(atm.density, mach * atm.speed_of_sound)
    }

    /// ISA-1976 density at geometric `altitude` \[m\] with true airspeed `velocity` [m/s].
    pub fn from_altitude_velocity(altitude: f64, velocity: f64) -> Result<Self> {
        Self::new(Atmosphere::at_altitude(altitude)?.density, velocity)
    }

    /// ISA-1976 density at geometric `altitude` \[m\] and the velocity U = √(2q/ρ) that gives
    /// the dynamic pressure `dynamic_pressure` \[Pa\].
    pub fn from_altitude_dynamic_pressure(altitude: f64, dynamic_pressure: f64) -> Result<Self> {
        Self::from_density_dynamic_pressure(
            Atmosphere::at_altitude(altitude)?.density,
            dynamic_pressure,
        )
    }

    /// Density `density` [kg/m³] (> 0) and U = √(2q/ρ) for the dynamic pressure q \[Pa\].
    pub fn from_density_dynamic_pressure(density: f64, dynamic_pressure: f64) -> Result<Self> {
        if !(density.is_finite() && density > 0.0) {
            return Err(StateSpaceError::InvalidParameter {
                what: "density [kg/m³]".into(),
                value: density,
                expected: "a finite value > 0 when the dynamic pressure is given".into(),
            });
        }
        let q = non_negative("dynamic pressure [Pa]", dynamic_pressure)?;
        Self::new(density, (2.0 * q / density).sqrt())
    }

    /// Dynamic pressure q = ρU²/2 \[Pa\].
    pub fn dynamic_pressure(&self) -> f64 {
        0.5 * self.density * self.velocity * self.velocity
    }

    /// Mach number U/a for the speed of sound `speed_of_sound` [m/s] [-].
    pub fn mach(&self, speed_of_sound: f64) -> f64 {
        self.velocity / speed_of_sound
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISA-1976 sea level ρ = 1.2250 kg/m³ (DESIGN.md reference values); q round trip.
    #[test]
    fn constructors_agree() {
        let a = FlightCondition::from_altitude_velocity(0.0, 253.11).unwrap();
        assert!((a.density - 1.2250).abs() < 1e-4);
        let b = FlightCondition::from_altitude_dynamic_pressure(0.0, a.dynamic_pressure()).unwrap();
        assert!((b.velocity - 253.11).abs() < 1e-10);
        let c = FlightCondition::from_density_dynamic_pressure(1.0, 5000.0).unwrap();
        assert!((c.velocity - 100.0).abs() < 1e-12);
        assert!(FlightCondition::new(-1.0, 10.0).is_err());
        assert!(FlightCondition::new(1.0, f64::NAN).is_err());
        assert!(FlightCondition::from_density_dynamic_pressure(0.0, 1.0).is_err());
        assert!(FlightCondition::from_altitude_mach(1e6, 0.5).is_err());
        assert_eq!(FlightCondition::vacuum().dynamic_pressure(), 0.0);
    }
}

//! The flight condition: the one type every crate uses for "where the fin flies" — altitude,
//! air density ρ, speed of sound a, true airspeed U, Mach number M and dynamic pressure
//! q = ρU²/2 — and the one resolution of a model file's `[flight]` section, [`FlightSpec`]: the
//! air (an ISA altitude, or a density with its temperature or speed of sound, as in a wind
//! tunnel) with exactly one of Mach number, velocity or dynamic pressure, checked once by
//! [`FlightSpec::check`] (each conflict a [`KeyProblem`] naming its key).
//!
//! The aeroelastic matrices of the paper (after eq 8) take ρ and U (q = ρU²/2, lag poles
//! (U/b)βₙ); the aerodynamics take the Mach number. A condition built from the standard
//! atmosphere is *matched*: M = U/a(h). A classical non-matched (fixed-Mach) flutter sweep
//! holds the Mach number of its GAF table while U varies; its conditions carry that Mach
//! ([`FlightCondition::with_mach`]) and [`FlightCondition::is_matched`] says they are not.
//!
//! ```
//! use asefin_core::flight::{FlightCondition, FlightSpec};
//! // The paper's Table 2: sea level, Mach 0.75.
//! let f = FlightCondition::from_altitude_mach(0.0, 0.75).unwrap();
//! assert!((f.velocity - 0.75 * 340.294).abs() < 1e-2);
//! assert!((f.dynamic_pressure() - 0.5 * 1.225 * f.velocity.powi(2)).abs() < 1.0);
//! assert!(f.is_matched(1e-12));
//! // A [flight] section: the air and exactly one of mach, velocity, dynamic_pressure.
//! let spec = FlightSpec { velocity: Some(220.0), ..FlightSpec::default() };
//! assert!((spec.condition().unwrap().mach.unwrap() - 220.0 / 340.294).abs() < 1e-5);
//! // A wind tunnel: density and temperature instead of an altitude.
//! let tunnel = FlightSpec {
//!     density: Some(1.18),
//!     temperature: Some(295.0),
//!     velocity: Some(25.0),
//!     ..FlightSpec::default()
//! };
//! let f = tunnel.condition().unwrap();
//! assert_eq!((f.altitude, f.density), (None, 1.18));
//! // Density with an altitude: refused, naming the key.
//! let both = FlightSpec { altitude: Some(0.0), ..tunnel };
//! assert_eq!(both.check().unwrap_err().key, "altitude");
//! assert!((f.dynamic_pressure() - 0.5 * 1.18 * 625.0).abs() < 1e-9);
//! ```

use crate::atmosphere::Atmosphere;
use crate::{CoreError, KeyProblem, Result};
use serde::{Deserialize, Serialize};

/// Fastest flight accepted (a Mach number) [-]: beyond hypersonic re-entry speeds a value is a
/// unit or digit error (every method's own Mach range is narrower still).
pub const MAX_FLIGHT_MACH: f64 = 10.0;

/// One flight condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlightCondition {
    /// Geometric altitude h \[m\] of the ISA-1976 state, when the condition came from one.
    pub altitude: Option<f64>,
    /// Air density ρ [kg/m³].
    pub density: f64,
    /// Speed of sound a \[m/s\], when known (from the altitude).
    pub speed_of_sound: Option<f64>,
    /// True airspeed U \[m/s\].
    pub velocity: f64,
    /// Mach number M [-] of the aerodynamics: U/a for a matched condition, the GAF table's
    /// Mach in a fixed-Mach sweep; `None` when neither was given.
    pub mach: Option<f64>,
}

use crate::check::non_negative;

impl FlightCondition {
    /// From density ρ [kg/m³] and velocity U \[m/s\] (both finite and ≥ 0); no altitude, speed of
    /// sound or Mach number.
    ///
    /// # Errors
    /// [`CoreError::OutOfRange`] naming the bad value.
    pub fn new(density: f64, velocity: f64) -> Result<Self> {
        Ok(Self {
            altitude: None,
            density: non_negative("density [kg/m³]", density)?,
            speed_of_sound: None,
            velocity: non_negative("velocity [m/s]", velocity)?,
            mach: None,
        })
    }

    /// In vacuo: ρ = 0, U = 0 (q = 0, no aerodynamic terms at all).
    pub fn vacuum() -> Self {
        Self {
            altitude: None,
            density: 0.0,
            speed_of_sound: None,
            velocity: 0.0,
            mach: None,
        }
    }

    /// The matched condition at the ISA-1976 state `atmosphere` and velocity `velocity` \[m/s\]:
    /// M = U/a.
    ///
    /// # Errors
    /// [`CoreError::OutOfRange`] for a negative or non-finite velocity.
    pub fn from_atmosphere_velocity(atmosphere: &Atmosphere, velocity: f64) -> Result<Self> {
        let velocity = non_negative("velocity [m/s]", velocity)?;
        Ok(Self {
            altitude: atmosphere.altitude,
            density: atmosphere.density,
            speed_of_sound: Some(atmosphere.speed_of_sound),
            velocity,
            mach: Some(velocity / atmosphere.speed_of_sound),
        })
    }

    /// ISA-1976 state at geometric `altitude` \[m\], U = `mach` · a(altitude).
    ///
    /// # Errors
    /// Altitude outside the ISA range, negative or non-finite Mach number.
    pub fn from_altitude_mach(altitude: f64, mach: f64) -> Result<Self> {
        let atm = Atmosphere::at_altitude(altitude)?;
        let mach = non_negative("Mach number [-]", mach)?;
        Ok(Self {
            mach: Some(mach),
            ..Self::from_atmosphere_velocity(&atm, mach * atm.speed_of_sound)?
        })
    }

    /// ISA-1976 state at geometric `altitude` \[m\] with true airspeed `velocity` \[m/s\].
    ///
    /// # Errors
    /// Altitude outside the ISA range, negative or non-finite velocity.
    pub fn from_altitude_velocity(altitude: f64, velocity: f64) -> Result<Self> {
        Self::from_atmosphere_velocity(&Atmosphere::at_altitude(altitude)?, velocity)
    }

    /// ISA-1976 state at geometric `altitude` \[m\] and the velocity U = √(2q/ρ) that gives the
    /// dynamic pressure `dynamic_pressure` \[Pa\].
    ///
    /// # Errors
    /// Altitude outside the ISA range, negative or non-finite dynamic pressure.
    pub fn from_altitude_dynamic_pressure(altitude: f64, dynamic_pressure: f64) -> Result<Self> {
        let atm = Atmosphere::at_altitude(altitude)?;
        let q = non_negative("dynamic pressure [Pa]", dynamic_pressure)?;
        Self::from_atmosphere_velocity(
            &atm,
            crate::atmosphere::velocity_of_dynamic_pressure(q, atm.density),
        )
    }

    /// Density `density` [kg/m³] (> 0) and U = √(2q/ρ) for the dynamic pressure q \[Pa\].
    ///
    /// # Errors
    /// A density that is not finite and > 0, a negative or non-finite dynamic pressure.
    pub fn from_density_dynamic_pressure(density: f64, dynamic_pressure: f64) -> Result<Self> {
        let density = crate::check::positive("density [kg/m³] (with a dynamic pressure)", density)?;
        let q = non_negative("dynamic pressure [Pa]", dynamic_pressure)?;
        Self::new(
            density,
            crate::atmosphere::velocity_of_dynamic_pressure(q, density),
        )
    }

    /// The same condition with the aerodynamics taken at Mach `mach` [-] (a fixed-Mach,
    /// non-matched analysis; [`FlightCondition::is_matched`] then compares it with U/a).
    pub fn with_mach(self, mach: f64) -> Self {
        Self {
            mach: Some(mach),
            ..self
        }
    }

    /// Dynamic pressure q = ρU²/2 \[Pa\].
    pub fn dynamic_pressure(&self) -> f64 {
        crate::atmosphere::dynamic_pressure(self.velocity, self.density)
    }

    /// Equivalent airspeed EAS = U √(ρ/ρ₀) \[m/s\] ([`crate::atmosphere::equivalent_airspeed`]).
    pub fn equivalent_airspeed(&self) -> f64 {
        crate::atmosphere::equivalent_airspeed(self.velocity, self.density)
    }

    /// Flight Mach number U/a [-], when the speed of sound is known.
    pub fn flight_mach(&self) -> Option<f64> {
        self.speed_of_sound.map(|a| self.velocity / a)
    }

    /// Whether the Mach number of the aerodynamics equals U/a within `tolerance` (false when
    /// either is unknown).
    pub fn is_matched(&self, tolerance: f64) -> bool {
        matches!((self.mach, self.flight_mach()), (Some(m), Some(f)) if (m - f).abs() <= tolerance)
    }
}

/// A `[flight]` section: the air — an ISA `altitude` (default sea level), or a `density` with
/// its `temperature` or `speed_of_sound` — and exactly one of Mach number, velocity, dynamic
/// pressure (the model file deserializes into this type).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSpec {
    /// Geometric altitude \[m\] of the ISA-1976 state (density and speed of sound); sea level
    /// when neither it nor `density` is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude: Option<f64>,
    /// Air density ρ [kg/m³] of a state that is not the standard atmosphere (a wind tunnel);
    /// needs `temperature` or `speed_of_sound`, excludes `altitude`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Static temperature T \[K\] with `density` (a = √(γRT)).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    /// Speed of sound a \[m/s\] with `density` (instead of `temperature`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_of_sound: Option<f64>,
    /// Mach number [-] (sets U = M·a).
    #[serde(default)]
    pub mach: Option<f64>,
    /// True airspeed U \[m/s\].
    #[serde(default)]
    pub velocity: Option<f64>,
    /// Dynamic pressure q \[Pa\] (U = √(2q/ρ)).
    #[serde(default)]
    pub dynamic_pressure: Option<f64>,
}

impl FlightSpec {
    /// The key of the speed that is given (`"mach"`, `"velocity"`, `"dynamic_pressure"`), or
    /// `None` unless exactly one is.
    pub fn speed_key(&self) -> Option<&'static str> {
        match (self.mach, self.velocity, self.dynamic_pressure) {
            (Some(_), None, None) => Some("mach"),
            (None, Some(_), None) => Some("velocity"),
            (None, None, Some(_)) => Some("dynamic_pressure"),
            _ => None,
        }
    }

    /// The air of the section: the ISA state at `altitude` (sea level by default), or the state
    /// of `density` with `temperature` or `speed_of_sound`.
    ///
    /// # Errors
    /// [`CoreError::OutOfRange`] naming the keys when `density` comes with `altitude`, without
    /// (or with both of) `temperature` and `speed_of_sound`, when either of those comes without
    /// `density`, and for a value out of its range.
    pub fn atmosphere(&self) -> Result<Atmosphere> {
        let conflict = |what: &str, count: usize, range: &str| CoreError::OutOfRange {
            what: format!("[flight] {what}"),
            value: count as f64,
            range: range.into(),
        };
        match (self.density, self.temperature, self.speed_of_sound) {
            (None, None, None) => Atmosphere::at_altitude(self.altitude.unwrap_or(0.0)),
            (None, t, a) => Err(conflict(
                "temperature, speed_of_sound without density (how many are given)",
                usize::from(t.is_some()) + usize::from(a.is_some()),
                "none: the standard atmosphere gives them at the altitude; give density with one of them for other air",
            )),
            (Some(_), _, _) if self.altitude.is_some() => Err(conflict(
                "altitude and density (how many are given)",
                2,
                "one: an altitude (ISA air) or a density with its temperature or speed_of_sound",
            )),
            (Some(rho), Some(t), None) => Atmosphere::from_density_temperature(rho, t),
            (Some(rho), None, Some(a)) => Atmosphere::from_density_speed_of_sound(rho, a),
            (Some(_), t, a) => Err(conflict(
                "temperature, speed_of_sound with density (how many are given)",
                usize::from(t.is_some()) + usize::from(a.is_some()),
                "exactly one (the speed of sound relates velocity and Mach number)",
            )),
        }
    }

    /// The flight condition of the section.
    ///
    /// # Errors
    /// [`CoreError::OutOfRange`] when not exactly one speed is given, the errors of
    /// [`FlightSpec::atmosphere`], and for a negative or non-finite speed.
    pub fn condition(&self) -> Result<FlightCondition> {
        let air = self.atmosphere()?;
        match (self.mach, self.velocity, self.dynamic_pressure) {
            (Some(m), None, None) => {
                let m = non_negative("Mach number [-]", m)?;
                Ok(
                    FlightCondition::from_atmosphere_velocity(&air, m * air.speed_of_sound)?
                        .with_mach(m),
                )
            }
            (None, Some(v), None) => FlightCondition::from_atmosphere_velocity(&air, v),
            (None, None, Some(q)) => {
                let q = non_negative("dynamic pressure [Pa]", q)?;
                FlightCondition::from_atmosphere_velocity(
                    &air,
                    crate::atmosphere::velocity_of_dynamic_pressure(q, air.density),
                )
            }
            _ => Err(CoreError::OutOfRange {
                what: "[flight] mach, velocity, dynamic_pressure (how many are given)".into(),
                value: [self.mach, self.velocity, self.dynamic_pressure]
                    .iter()
                    .filter(|v| v.is_some())
                    .count() as f64,
                range: "exactly one".into(),
            }),
        }
    }

    /// Checks the section (the one check of `[flight]`): the air (an ISA `altitude`, or a wind
    /// tunnel's `density` with its `temperature` or `speed_of_sound`), exactly one speed
    /// (`mach`, `velocity`, `dynamic_pressure`) and a flight speed up to Mach
    /// [`MAX_FLIGHT_MACH`].
    ///
    /// # Errors
    /// The first bad or conflicting key, with its value and what is expected.
    pub fn check(&self) -> std::result::Result<(), KeyProblem> {
        let non_negative =
            |section: &str, key: &str, v: f64| -> std::result::Result<(), KeyProblem> {
                non_negative(key, v).map(|_| ()).map_err(|_| {
                    KeyProblem::new(section, key, v, "expected a non-negative finite number")
                })
            };
        let fl = self;
        // The air: an ISA altitude, or a density with its temperature or speed of sound.
        for (key, v) in [
            ("density", fl.density),
            ("temperature", fl.temperature),
            ("speed_of_sound", fl.speed_of_sound),
        ] {
            if let Some(v) = v
                && !(v.is_finite() && v > 0.0)
            {
                return Err(KeyProblem::new(
                    "flight",
                    key,
                    v,
                    "expected a finite value > 0",
                ));
            }
        }
        if let Some(h) = fl.altitude
            && !(h.is_finite() && (-5000.0..=86_000.0).contains(&h))
        {
            return Err(KeyProblem::new(
                "flight",
                "altitude",
                h,
                "expected -5000 <= altitude <= 86000 m",
            ));
        }
        // Which keys describe the air, each conflict named by its key.
        match (fl.altitude, fl.density, fl.temperature, fl.speed_of_sound) {
            (Some(h), Some(_), _, _) => {
                return Err(KeyProblem::new(
                    "flight",
                    "altitude",
                    h,
                    "expected either altitude (the standard atmosphere) or density with temperature or speed_of_sound (a wind tunnel), not both",
                ));
            }
            (_, Some(rho), None, None) => {
                return Err(KeyProblem::new(
                    "flight",
                    "density",
                    rho,
                    "expected temperature or speed_of_sound with it (the speed of sound relates velocity and Mach number)",
                ));
            }
            (_, Some(_), Some(_), Some(a)) => {
                return Err(KeyProblem::new(
                    "flight",
                    "speed_of_sound",
                    a,
                    "expected temperature or speed_of_sound with density, not both",
                ));
            }
            (_, None, Some(t), _) | (_, None, None, Some(t)) => {
                let key = if fl.temperature.is_some() {
                    "temperature"
                } else {
                    "speed_of_sound"
                };
                return Err(KeyProblem::new(
                    "flight",
                    key,
                    t,
                    "expected density with it (without density the standard atmosphere at the altitude gives the air)",
                ));
            }
            _ => {}
        }
        let air = fl
            .atmosphere()
            .map_err(|e| KeyProblem::new("flight", "density", "(as given)", e.to_string()))?;
        let given = [
            fl.mach.is_some(),
            fl.velocity.is_some(),
            fl.dynamic_pressure.is_some(),
        ]
        .iter()
        .filter(|g| **g)
        .count();
        if given != 1 {
            return Err(KeyProblem::new(
                "flight",
                "mach",
                format!("({given} of mach, velocity, dynamic_pressure given)"),
                "expected exactly one of mach, velocity, dynamic_pressure",
            ));
        }
        for (key, v) in [
            ("mach", fl.mach),
            ("velocity", fl.velocity),
            ("dynamic_pressure", fl.dynamic_pressure),
        ] {
            if let Some(v) = v {
                non_negative("flight", key, v)?;
            }
        }
        // A flight speed past the hypersonic range is a unit or digit error.
        if let (Ok(condition), Some(key)) = (fl.condition(), fl.speed_key())
            && let Some(a) = condition.speed_of_sound
            && condition.velocity > MAX_FLIGHT_MACH * a
        {
            let value = fl
                .mach
                .or(fl.velocity)
                .or(fl.dynamic_pressure)
                .unwrap_or(f64::NAN);
            return Err(KeyProblem::new(
                "flight",
                key,
                value,
                format!(
                    "expected a flight speed up to Mach {MAX_FLIGHT_MACH} ({:.0} m/s in {}); this is U = {:.4e} m/s, Mach {:.1}",
                    MAX_FLIGHT_MACH * a,
                    air.altitude.map_or_else(
                        || format!("air of a = {a:.1} m/s"),
                        |h| format!("air at altitude {h} m")
                    ),
                    condition.velocity,
                    condition.velocity / a
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISA-1976 sea level ρ = 1.2250 kg/m³, a = 340.29 m/s (the ISA-1976 table values); the
    /// constructors agree with each other and q round-trips.
    #[test]
    fn constructors_agree() {
        let a = FlightCondition::from_altitude_velocity(0.0, 253.11).unwrap();
        assert!((a.density - 1.2250).abs() < 1e-4);
        assert!((a.mach.unwrap() - 253.11 / 340.294).abs() < 1e-5);
        let b = FlightCondition::from_altitude_dynamic_pressure(0.0, a.dynamic_pressure()).unwrap();
        assert!((b.velocity - 253.11).abs() < 1e-10);
        let c = FlightCondition::from_density_dynamic_pressure(1.0, 5000.0).unwrap();
        assert!((c.velocity - 100.0).abs() < 1e-12);
        assert!(c.mach.is_none() && !c.is_matched(1.0));
        assert!(FlightCondition::new(-1.0, 10.0).is_err());
        assert!(FlightCondition::new(1.0, f64::NAN).is_err());
        assert!(FlightCondition::from_density_dynamic_pressure(0.0, 1.0).is_err());
        assert!(FlightCondition::from_altitude_mach(1e6, 0.5).is_err());
        assert_eq!(FlightCondition::vacuum().dynamic_pressure(), 0.0);
        let fixed = a.with_mach(0.75);
        assert!(!fixed.is_matched(1e-3) && a.is_matched(1e-12));
    }

    #[test]
    fn spec_needs_exactly_one_speed() {
        let none = FlightSpec::default();
        assert_eq!(none.speed_key(), None);
        assert!(
            none.condition()
                .unwrap_err()
                .to_string()
                .contains("exactly one")
        );
        let two = FlightSpec {
            mach: Some(0.5),
            velocity: Some(100.0),
            ..FlightSpec::default()
        };
        assert!(two.condition().is_err());
        let q = FlightSpec {
            dynamic_pressure: Some(1.0e4),
            ..FlightSpec::default()
        };
        assert_eq!(q.speed_key(), Some("dynamic_pressure"));
        assert!((q.condition().unwrap().dynamic_pressure() - 1.0e4).abs() < 1e-8);
    }

    /// A wind-tunnel `[flight]`: density with temperature or speed of sound; the Mach number
    /// relates to U through a = √(γRT) (closed form: 1.4 · 287.05287 · 300 K → a = 347.22 m/s),
    /// and every mixture of altitude and tunnel keys is refused with the keys named.
    #[test]
    fn a_tunnel_state_resolves_and_mixtures_are_refused() {
        let tunnel = FlightSpec {
            density: Some(1.15),
            temperature: Some(300.0),
            mach: Some(0.1),
            ..FlightSpec::default()
        };
        let f = tunnel.condition().unwrap();
        assert!((f.velocity - 0.1 * (1.4f64 * 287.052_87 * 300.0).sqrt()).abs() < 1e-9);
        assert_eq!((f.altitude, f.density, f.mach), (None, 1.15, Some(0.1)));
        let by_a = FlightSpec {
            temperature: None,
            speed_of_sound: Some(340.0),
            velocity: Some(34.0),
            mach: None,
            ..tunnel
        };
        assert!((by_a.condition().unwrap().mach.unwrap() - 0.1).abs() < 1e-12);
        let refused = |spec: FlightSpec, key: &str| {
            let e = spec.condition().unwrap_err().to_string();
            assert!(e.contains(key), "{e}");
        };
        refused(
            FlightSpec {
                altitude: Some(0.0),
                ..tunnel
            },
            "altitude and density",
        );
        refused(
            FlightSpec {
                temperature: None,
                ..tunnel
            },
            "with density",
        );
        refused(
            FlightSpec {
                speed_of_sound: Some(340.0),
                ..tunnel
            },
            "with density",
        );
        refused(
            FlightSpec {
                density: None,
                ..tunnel
            },
            "without density",
        );
    }
}

//! The air the fin flies in: the U.S. Standard Atmosphere 1976 (ISA) below 86 km geometric
//! altitude, or a state given by its density and temperature (or speed of sound), as in a wind
//! tunnel, through the same type.
//!
//! Seven layers of constant lapse rate in geopotential altitude; hydrostatic equilibrium
//! gives the pressure, the ideal-gas law the density, and a = √(γRT) the speed of sound.
//! Constants are those of the standard: g₀ = 9.80665 m/s², R = R*/M₀ = 287.05287 J/(kg·K),
//! γ = 1.4, effective Earth radius r₀ = 6 356 766 m for the geometric → geopotential
//! conversion h = r₀z/(r₀ + z).
//!
//! ```
//! use asefin_core::atmosphere::Atmosphere;
//! let sea_level = Atmosphere::at_altitude(0.0).unwrap();
//! assert!((sea_level.density - 1.2250).abs() < 1e-4);
//! assert!((sea_level.speed_of_sound - 340.294).abs() < 1e-3);
//! // A wind-tunnel test section: ρ = 1.1 kg/m³ at 293.15 K (a = √(γRT) = 343.2 m/s).
//! let tunnel = Atmosphere::from_density_temperature(1.1, 293.15).unwrap();
//! assert!(tunnel.altitude.is_none());
//! assert!((tunnel.speed_of_sound - 343.2).abs() < 0.1);
//! ```

use crate::{CoreError, Result};
use serde::{Deserialize, Serialize};

/// Standard gravity g₀ [m/s²].
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// Specific gas constant of air R = R*/M₀ [J/(kg·K)].
pub const GAS_CONSTANT_AIR: f64 = 287.052_87;
/// Ratio of specific heats of air γ [-].
pub const HEAT_CAPACITY_RATIO: f64 = 1.4;
/// Effective Earth radius used for geopotential altitude r₀ \[m\].
pub const EARTH_RADIUS: f64 = 6_356_766.0;
/// Sea-level temperature T₀ \[K\].
pub const SEA_LEVEL_TEMPERATURE: f64 = 288.15;
/// Sea-level pressure p₀ \[Pa\].
pub const SEA_LEVEL_PRESSURE: f64 = 101_325.0;
/// Highest geometric altitude covered \[m\] (84.852 km geopotential).
pub const MAX_ALTITUDE: f64 = 86_000.0;
/// Lowest geometric altitude accepted \[m\] (the standard's tables start at −5 km).
pub const MIN_ALTITUDE: f64 = -5_000.0;
/// Sea-level density ρ₀ = p₀/(R T₀) = 1.2250 kg/m³, the reference of the equivalent airspeed
/// [kg/m³].
pub const SEA_LEVEL_DENSITY: f64 = SEA_LEVEL_PRESSURE / (GAS_CONSTANT_AIR * SEA_LEVEL_TEMPERATURE);

/// Equivalent airspeed EAS = U √(ρ/ρ₀) \[m/s\] of the true airspeed `velocity` \[m/s\] in air of
/// density `density` [kg/m³] (ρ₀ = [`SEA_LEVEL_DENSITY`]).
///
/// ```
/// use asefin_core::atmosphere::{Atmosphere, equivalent_airspeed};
/// let air = Atmosphere::at_altitude(10_000.0).unwrap();
/// // 300 m/s at 10 km: σ = 0.41351/1.2250, EAS = 300 √σ ≈ 174.3 m/s.
/// assert!((equivalent_airspeed(300.0, air.density) - 174.30).abs() < 0.01);
/// ```
pub fn equivalent_airspeed(velocity: f64, density: f64) -> f64 {
    velocity * (density / SEA_LEVEL_DENSITY).sqrt()
}

/// Dynamic pressure q = ½ρU² \[Pa\] of the true airspeed `velocity` \[m/s\] in air of density
/// `density` [kg/m³].
pub fn dynamic_pressure(velocity: f64, density: f64) -> f64 {
    0.5 * density * velocity * velocity
}

/// True airspeed U = √(2q/ρ) \[m/s\] that flies at dynamic pressure `dynamic_pressure` \[Pa\] in
/// air of density `density` [kg/m³]; at ρ₀ ([`SEA_LEVEL_DENSITY`]) it is the equivalent
/// airspeed of that dynamic pressure.
///
/// ```
/// use asefin_core::atmosphere::{SEA_LEVEL_DENSITY, velocity_of_dynamic_pressure};
/// // q = ½ρU²: 50 kPa at sea level is 285.7 m/s.
/// let u = velocity_of_dynamic_pressure(50.0e3, SEA_LEVEL_DENSITY);
/// assert!((0.5 * SEA_LEVEL_DENSITY * u * u - 50.0e3).abs() < 1e-9);
/// ```
pub fn velocity_of_dynamic_pressure(dynamic_pressure: f64, density: f64) -> f64 {
    (2.0 * dynamic_pressure / density).sqrt()
}

/// Layer base geopotential altitudes \[m\] and lapse rates [K/m].
const LAYERS: [(f64, f64); 7] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.0010),
    (32_000.0, 0.0028),
    (47_000.0, 0.0),
    (51_000.0, -0.0028),
    (71_000.0, -0.0020),
];

/// The state of the air at one point: of the standard atmosphere at an altitude, or given by
/// density and temperature.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Atmosphere {
    /// Geometric altitude z \[m\] of an ISA-1976 state; `None` for a state given by density and
    /// temperature (a wind tunnel).
    pub altitude: Option<f64>,
    /// Static temperature T \[K\].
    pub temperature: f64,
    /// Static pressure p \[Pa\].
    pub pressure: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
    /// Speed of sound a \[m/s\].
    pub speed_of_sound: f64,
}

impl Atmosphere {
    /// The ISA-1976 state at geometric altitude `altitude` \[m\], valid from −5 km to 86 km.
    ///
    /// # Errors
    /// [`CoreError::OutOfRange`] outside that range, [`CoreError::NonFinite`] for NaN.
    pub fn at_altitude(altitude: f64) -> Result<Self> {
        if !altitude.is_finite() {
            return Err(CoreError::NonFinite {
                what: "altitude [m]".into(),
            });
        }
        if !(MIN_ALTITUDE..=MAX_ALTITUDE).contains(&altitude) {
            return Err(CoreError::OutOfRange {
                what: "altitude [m]".into(),
                value: altitude,
                range: format!("{MIN_ALTITUDE} ..= {MAX_ALTITUDE}"),
            });
        }
        Ok(Self::standard(altitude))
    }

    /// The ISA-1976 state at a finite geometric altitude within the model's range (checked by
    /// the callers).
    fn standard(altitude: f64) -> Self {
        let h = EARTH_RADIUS * altitude / (EARTH_RADIUS + altitude);
        let mut base_t = SEA_LEVEL_TEMPERATURE;
        let mut base_p = SEA_LEVEL_PRESSURE;
        let g_over_r = STANDARD_GRAVITY / GAS_CONSTANT_AIR;
        let mut temperature = base_t;
        let mut pressure = base_p;
        for (i, &(h_base, lapse)) in LAYERS.iter().enumerate() {
            let h_top = LAYERS.get(i + 1).map_or(f64::INFINITY, |l| l.0);
            // Below sea level the first layer is extrapolated, as the standard's tables do.
            let dh = if i + 1 < LAYERS.len() {
                h.min(h_top) - h_base
            } else {
                h - h_base
            };
            let (t, p) = layer_state(base_t, base_p, lapse, dh, g_over_r);
            temperature = t;
            pressure = p;
            if h <= h_top {
                break;
            }
            base_t = t;
            base_p = p;
        }
        let density = pressure / (GAS_CONSTANT_AIR * temperature);
        let speed_of_sound = (HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR * temperature).sqrt();
        Self {
            altitude: Some(altitude),
            temperature,
            pressure,
            density,
            speed_of_sound,
        }
    }

    /// The ISA-1976 state at `altitude` \[m\] clamped into the model's range
    /// [`MIN_ALTITUDE`] ..= [`MAX_ALTITUDE`] (NaN reads as sea level): for callers whose
    /// altitudes were checked where they were read.
    pub fn at_clamped_altitude(altitude: f64) -> Self {
        let h = if altitude.is_nan() {
            0.0
        } else {
            altitude.clamp(MIN_ALTITUDE, MAX_ALTITUDE)
        };
        Self::standard(h)
    }

    /// The air of density `density` [kg/m³] at static temperature `temperature` \[K\] (both
    /// finite and > 0): pressure p = ρRT, speed of sound a = √(γRT), no altitude.
    ///
    /// # Errors
    /// [`CoreError::OutOfRange`] naming the bad value.
    pub fn from_density_temperature(density: f64, temperature: f64) -> Result<Self> {
        let density = crate::check::positive("density [kg/m³]", density)?;
        let temperature = crate::check::positive("temperature [K]", temperature)?;
        Ok(Self {
            altitude: None,
            temperature,
            pressure: density * GAS_CONSTANT_AIR * temperature,
            density,
            speed_of_sound: (HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR * temperature).sqrt(),
        })
    }

    /// The air of density `density` [kg/m³] with speed of sound `speed_of_sound` \[m/s\] (both
    /// finite and > 0): temperature T = a²/(γR), pressure p = ρRT, no altitude.
    ///
    /// # Errors
    /// [`CoreError::OutOfRange`] naming the bad value.
    pub fn from_density_speed_of_sound(density: f64, speed_of_sound: f64) -> Result<Self> {
        let a = crate::check::positive("speed of sound [m/s]", speed_of_sound)?;
        Self::from_density_temperature(density, a * a / (HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR))
    }

    /// Dynamic pressure q = ρU²/2 \[Pa\] at true airspeed `velocity` \[m/s\].
    pub fn dynamic_pressure(&self, velocity: f64) -> f64 {
        dynamic_pressure(velocity, self.density)
    }

    /// Mach number U/a [-] at true airspeed `velocity` \[m/s\].
    pub fn mach(&self, velocity: f64) -> f64 {
        velocity / self.speed_of_sound
    }
}

/// Temperature \[K\] and pressure \[Pa\] at `dh` \[m\] above a layer base with lapse rate `lapse`.
fn layer_state(base_t: f64, base_p: f64, lapse: f64, dh: f64, g_over_r: f64) -> (f64, f64) {
    if lapse == 0.0 {
        (base_t, base_p * (-g_over_r * dh / base_t).exp())
    } else {
        let t = base_t + lapse * dh;
        (t, base_p * (t / base_t).powf(-g_over_r / lapse))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Values from the U.S. Standard Atmosphere 1976 tables (NOAA-S/T 76-1562),
    /// geometric altitude: (z \[m\], T \[K\], p \[Pa\], ρ [kg/m³], a \[m/s\]).
    const TABLE: [(f64, f64, f64, f64, f64); 6] = [
        (0.0, 288.150, 101_325.0, 1.2250, 340.294),
        (1_000.0, 281.651, 89_874.6, 1.1117, 336.435),
        (5_000.0, 255.676, 54_048.3, 0.73643, 320.545),
        (11_000.0, 216.774, 22_699.9, 0.36480, 295.154),
        (15_000.0, 216.650, 12_111.8, 0.19476, 295.069),
        (20_000.0, 216.650, 5_529.3, 0.088910, 295.069),
    ];

    #[test]
    fn matches_standard_tables_to_20_km() {
        for &(z, t, p, rho, a) in &TABLE {
            let s = Atmosphere::at_altitude(z).unwrap();
            assert_relative_eq!(s.temperature, t, max_relative = 2e-5);
            assert_relative_eq!(s.pressure, p, max_relative = 2e-4);
            assert_relative_eq!(s.density, rho, max_relative = 2e-4);
            assert_relative_eq!(s.speed_of_sound, a, max_relative = 2e-5);
        }
    }

    #[test]
    fn stratosphere_and_beyond_are_continuous() {
        for h in [11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0] {
            let z = EARTH_RADIUS * h / (EARTH_RADIUS - h);
            let below = Atmosphere::at_altitude(z - 1e-3).unwrap();
            let above = Atmosphere::at_altitude(z + 1e-3).unwrap();
            assert_relative_eq!(below.pressure, above.pressure, max_relative = 1e-6);
            assert_relative_eq!(below.temperature, above.temperature, max_relative = 1e-6);
        }
        // 32 km geometric: T = 228.65 K (tables give 228.490 K at 32 km geometric).
        let s = Atmosphere::at_altitude(32_000.0).unwrap();
        assert_relative_eq!(s.temperature, 228.490, max_relative = 1e-4);
    }

    #[test]
    fn rejects_out_of_range_and_nan() {
        assert!(matches!(
            Atmosphere::at_altitude(90_000.0),
            Err(CoreError::OutOfRange { .. })
        ));
        assert!(matches!(
            Atmosphere::at_altitude(f64::NAN),
            Err(CoreError::NonFinite { .. })
        ));
    }

    /// A state given by density and temperature is the ISA state of that temperature and
    /// density: the ISA at 5 km through its (ρ, T) and through its (ρ, a) — an independent
    /// route (the layer integration) to the same pressure and speed of sound.
    #[test]
    fn density_and_temperature_give_the_isa_state_they_describe() {
        let isa = Atmosphere::at_altitude(5_000.0).unwrap();
        for given in [
            Atmosphere::from_density_temperature(isa.density, isa.temperature).unwrap(),
            Atmosphere::from_density_speed_of_sound(isa.density, isa.speed_of_sound).unwrap(),
        ] {
            assert_eq!(given.altitude, None);
            assert_relative_eq!(given.pressure, isa.pressure, max_relative = 1e-12);
            assert_relative_eq!(
                given.speed_of_sound,
                isa.speed_of_sound,
                max_relative = 1e-12
            );
            assert_relative_eq!(given.temperature, isa.temperature, max_relative = 1e-12);
        }
        assert!(Atmosphere::from_density_temperature(0.0, 288.0).is_err());
        assert!(Atmosphere::from_density_temperature(1.2, -1.0).is_err());
        assert!(Atmosphere::from_density_speed_of_sound(1.2, f64::NAN).is_err());
    }

    #[test]
    fn dynamic_pressure_and_mach() {
        let s = Atmosphere::at_altitude(0.0).unwrap();
        assert_relative_eq!(s.dynamic_pressure(100.0), 6125.0, max_relative = 1e-4);
        assert_relative_eq!(s.mach(340.294), 1.0, max_relative = 1e-5);
    }
}

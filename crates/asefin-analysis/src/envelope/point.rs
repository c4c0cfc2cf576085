//! One grid point (M, h) of an envelope: its flight condition (ISA-1976), the lowest flutter
//! onset of the hinge-held fin on the point's sweep, the least damping up to the flight speed,
//! the loop models' margins and the actuator's demand, and its checks ([`super::checks`]).

use super::checks::{LoopMargin, PointCheck};
use super::margins::GridFlutter;
use crate::FlutterCrossing;
use asefin_actuator::requirements::ActuatorDemand;
use asefin_core::atmosphere::{Atmosphere, dynamic_pressure, equivalent_airspeed};
use serde::Serialize;

/// One grid point of the envelope.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvelopePoint {
    /// Mach [-] (of the flight and of the aerodynamics).
    pub mach: f64,
    /// Altitude \[m\].
    pub altitude: f64,
    /// ISA density [kg/m³].
    pub density: f64,
    /// Flight speed M·a(h) \[m/s\].
    pub velocity: f64,
    /// Flight dynamic pressure \[Pa\].
    pub dynamic_pressure: f64,
    /// Flight equivalent airspeed \[m/s\].
    pub equivalent_airspeed: f64,
    /// Inside the vehicle's flight envelope.
    pub inside_envelope: bool,
    /// Lowest flutter speed at fixed aerodynamic Mach and this density \[m/s\] (`None`: none
    /// up to `sweep_end`).
    pub flutter_velocity: Option<f64>,
    /// Its dynamic pressure ½ρU_f² \[Pa\].
    pub flutter_dynamic_pressure: Option<f64>,
    /// Its equivalent airspeed \[m/s\].
    pub flutter_equivalent_airspeed: Option<f64>,
    /// Its frequency \[Hz\].
    pub flutter_frequency_hz: Option<f64>,
    /// The fluttering branch.
    pub flutter_mode: Option<String>,
    /// Highest velocity of the sweep \[m/s\].
    pub sweep_end: f64,
    /// U_f/U (the sweep's end over U without flutter: a lower bound) [-].
    pub speed_ratio: f64,
    /// Least damping −g of the elastic modes at velocities up to the flight speed [-]
    /// (positive = damped; g = 2 Re λ/|λ|).
    pub min_damping: Option<f64>,
    /// AEM1 margins at the flight speed (inside the envelope, with an actuator).
    pub aem1: Option<LoopMargin>,
    /// AEM2 margins at the flight speed.
    pub aem2: Option<LoopMargin>,
    /// The actuator's demand of the commanded deflection's steady hinge moment (with an
    /// `[actuator]`).
    pub actuator: Option<ActuatorDemand>,
    /// Every requirement checked at the point (inside the flight envelope).
    pub checks: Vec<PointCheck>,
    /// Index into `checks` of the governing requirement: the smallest margin (the worst
    /// failure, or the nearest to failing).
    pub governing: Option<usize>,
    /// Whether the point was analysed: `false` in the transonic band without a method (its
    /// flutter fields are empty, its speed ratio NaN, and the envelope is not cleared there).
    pub analysed: bool,
}

impl EnvelopePoint {
    /// What the margins need of this point.
    pub fn grid_flutter(&self) -> GridFlutter {
        GridFlutter {
            mach: self.mach,
            altitude: self.altitude,
            flutter_velocity: self.flutter_velocity,
            sweep_end: self.sweep_end,
            analysed: self.analysed,
        }
    }

    /// A grid point of the transonic band left not analysed: the flight condition only, at
    /// Mach `mach` [-] and `altitude` \[m\] (ISA-1976), `inside` the flight envelope or not.
    pub fn not_analysed(mach: f64, altitude: f64, inside: bool) -> Self {
        let atm = Atmosphere::at_clamped_altitude(altitude);
        let velocity = mach * atm.speed_of_sound;
        EnvelopePoint {
            mach,
            altitude,
            density: atm.density,
            velocity,
            dynamic_pressure: atm.dynamic_pressure(velocity),
            equivalent_airspeed: equivalent_airspeed(velocity, atm.density),
            inside_envelope: inside,
            flutter_velocity: None,
            flutter_dynamic_pressure: None,
            flutter_equivalent_airspeed: None,
            flutter_frequency_hz: None,
            flutter_mode: None,
            sweep_end: 0.0,
            speed_ratio: f64::NAN,
            min_damping: None,
            aem1: None,
            aem2: None,
            actuator: None,
            checks: Vec::new(),
            governing: None,
            analysed: false,
        }
    }

    /// An analysed grid point: its flight condition, its lowest flutter onset `first` of the
    /// sweep ending at `sweep_end` \[m/s\] and the least damping `min_damping` [-] up to the
    /// flight speed; no loop margins, demand or checks yet ([`Self::set_checks`]).
    pub fn analysed(
        (mach, altitude, inside): (f64, f64, bool),
        first: Option<&FlutterCrossing>,
        sweep_end: f64,
        min_damping: Option<f64>,
    ) -> Self {
        let not_analysed = Self::not_analysed(mach, altitude, inside);
        let (density, velocity) = (not_analysed.density, not_analysed.velocity);
        let flutter_velocity = first.map(|c| c.velocity);
        EnvelopePoint {
            flutter_velocity,
            flutter_dynamic_pressure: flutter_velocity.map(|u| dynamic_pressure(u, density)),
            flutter_equivalent_airspeed: flutter_velocity.map(|u| equivalent_airspeed(u, density)),
            flutter_frequency_hz: first.map(|c| c.frequency_hz),
            flutter_mode: first.map(|c| c.mode.clone()),
            sweep_end,
            speed_ratio: flutter_velocity.unwrap_or(sweep_end) / velocity,
            min_damping,
            analysed: true,
            ..not_analysed
        }
    }

    /// Sets the point's checks and its governing requirement (the check of least margin).
    pub fn set_checks(&mut self, checks: Vec<PointCheck>) {
        self.governing = checks
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.margin.total_cmp(&b.1.margin))
            .map(|(k, _)| k);
        self.checks = checks;
    }
}

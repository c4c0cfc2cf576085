//! The model file's `[envelope]` section: the Mach–altitude grid of the clearance, the
//! aerodynamic method per Mach range (`[[envelope.methods]]`, resolved by
//! [`super::methods::EnvelopeMethods`]), the vehicle's flight envelope, the trajectory, the
//! requirements and the settings of each point's flutter sweep; the checks of its own values,
//! each refusal a [`KeyProblem`] naming the key (the checks against `[aero]`, `[actuator]` and
//! `[controller]` are the model file's).
//!
//! ```toml
//! [envelope]
//! mach = [0.3, 0.6, 0.9, 1.2, 2.0, 3.0]           # or mach_range = { start, stop, count }
//! altitude_range = { start = 0.0, stop = 15000.0, count = 16 }   # or altitude = [...]
//! points = [[0.3, 0.0], [0.9, 0.0], [3.0, 8000.0], [3.0, 15000.0], [0.3, 15000.0]]
//! dynamic_pressure_limit = 2.0e5                   # Pa (optional, with or without points)
//!
//! [[envelope.methods]]                             # absent: [aero] method for every Mach
//! mach_min = 0.3
//! mach_max = 0.9
//! method = "doublet-lattice"
//!
//! [[envelope.methods]]                             # [aero] order, mach_factor apply
//! mach_min = 1.2
//! mach_max = 3.0
//! method = "piston-theory"
//!
//! [envelope.trajectory]                            # optional: a flown path to check
//! time = [0.0, 2.0, 4.0]
//! mach = [0.8, 2.0, 2.5]
//! altitude = [1000.0, 5000.0, 9000.0]
//!
//! [envelope.requirements]                          # MIL-A-8870C style defaults
//! eas_margin_constant_mach = 0.15
//! eas_margin_constant_altitude = 0.15
//! min_damping = 0.03
//! gain_margin_db = 6.0
//! phase_margin_deg = 45.0
//! command_deg = 15.0                               # the deflection the actuator must hold
//! ```
//!
//! `topologies = ["locked", "aem1", "aem2"]` (the default with an actuator and a controller;
//! `["locked"]`, the hinge-held fin, without) names the loop models checked at every point
//! inside the envelope: flutter margin U_f/U − 1 (= EAS_f/EAS − 1 at the point) against
//! `eas_margin_constant_mach`, least damping up to the flight speed, and, for AEM1/AEM2, gain
//! and phase margins at the flight speed; the actuator's demand of the commanded deflection is
//! checked at every point. Designed gains are designed once, at `[flight]`, and flown
//! everywhere; `gain_schedule = "per-point"` re-designs them at every point.
//!
//! The flight envelope is the polygon `points` (Mach, altitude \[m\]) and/or every (M, h) whose
//! dynamic pressure ½ρ(h)(M·a(h))² is at most `dynamic_pressure_limit`; both given, a point
//! must satisfy both. Every Mach of the grid must have a method whose range holds it, except in
//! the transonic band 0.95 < M < 1.05 (to piston theory's lowest Mach when it is the only
//! supersonic method), whose Machs without a method are not analysed and never bridged
//! ([`super::methods`]). Piston theory takes `[aero] order` and `mach_factor`; every method takes
//! the `[aero]` grid and reduced frequencies.

use super::{ClearanceRequirements, EnvelopeTopology, FlightEnvelope, GainSchedule, Trajectory};
use asefin_aero::AeroMethod;
use asefin_core::{KeyProblem, Source};
use serde::{Deserialize, Serialize};

/// Lowest Mach number of supersonic aerodynamics by default (the supersonic lifting surface):
/// the upper end of the transonic gap 1 ≤ M < 1.05 where no method of asefin applies [-].
pub const TRANSONIC_GAP_END: f64 = asefin_aero::supersonic::grid::MIN_MACH;

/// Most grid points of one axis of the envelope (Mach or altitude).
pub const MAX_GRID_POINTS: usize = 1000;

/// An inclusive linear range of `count` values from `start` to `stop`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridRange {
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values (≥ 1; 1 gives `start` alone).
    pub count: usize,
}

impl GridRange {
    /// The `count` evenly spaced values.
    pub fn values(&self) -> Vec<f64> {
        match self.count {
            0 => Vec::new(),
            1 => vec![self.start],
            n => (0..n)
                .map(|i| self.start + (self.stop - self.start) * i as f64 / (n - 1) as f64)
                .collect(),
        }
    }
}

/// One `[[envelope.methods]]` entry: the aerodynamic method of the Machs in
/// `mach_min ≤ M ≤ mach_max`, or an imported GAF table (`source = "file"`, `path`) for one
/// Mach number (`mach_min = mach_max`: transonic CFD or wind-tunnel data, for instance).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MethodRange {
    /// Lowest Mach number of the range [-].
    pub mach_min: f64,
    /// Highest Mach number of the range [-].
    pub mach_max: f64,
    /// The method (`"doublet-lattice"`, `"supersonic-lifting-surface"`, `"piston-theory"`);
    /// required unless `source = "file"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub method: Option<AeroMethod>,
    /// `"compute"` (the method, default) or `"file"` (the GAF table JSON at `path`).
    #[serde(default)]
    pub source: Source,
    /// `source = "file"`: the GAF table JSON (relative to the model file), at this range's
    /// Mach number.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<std::path::PathBuf>,
}

/// The aerodynamics of one envelope Mach: a method, or an imported table.
#[derive(Debug, Clone, PartialEq)]
pub enum MachAerodynamics {
    /// Computed by this method.
    Method(AeroMethod),
    /// The GAF table JSON at this path (relative to the model file).
    Table(std::path::PathBuf),
}

/// The flutter method of the envelope points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EnvelopeFlutterMethod {
    /// Root locus of the state space (on the RFA), the default.
    #[default]
    StateSpace,
    /// p-k on the GAF table.
    Pk,
}

impl EnvelopeFlutterMethod {
    /// The analysis crate's method.
    pub fn flutter_method(self) -> crate::FlutterMethod {
        match self {
            Self::StateSpace => crate::FlutterMethod::StateSpace,
            Self::Pk => crate::FlutterMethod::Pk,
        }
    }
}

/// `[envelope]`: see the module docs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeSection {
    /// Mach numbers of the grid [-], increasing.
    #[serde(default)]
    pub mach: Option<Vec<f64>>,
    /// A linear Mach range instead of `mach`.
    #[serde(default)]
    pub mach_range: Option<GridRange>,
    /// Altitudes of the grid \[m\], increasing.
    #[serde(default)]
    pub altitude: Option<Vec<f64>>,
    /// A linear altitude range instead of `altitude` \[m\].
    #[serde(default)]
    pub altitude_range: Option<GridRange>,
    /// The method per Mach range; absent = `[aero] method` for every Mach.
    #[serde(default)]
    pub methods: Vec<MethodRange>,
    /// The vehicle's flight envelope as a polygon of (Mach [-], altitude \[m\]) vertices.
    #[serde(default)]
    pub points: Option<Vec<[f64; 2]>>,
    /// Largest dynamic pressure of the vehicle \[Pa\] (a limit line of the envelope).
    #[serde(default)]
    pub dynamic_pressure_limit: Option<f64>,
    /// A flown path checked against the flutter boundary.
    #[serde(default)]
    pub trajectory: Option<Trajectory>,
    /// The clearance requirements.
    #[serde(default)]
    pub requirements: ClearanceRequirements,
    /// `"state-space"` (default) or `"pk"`.
    #[serde(default)]
    pub flutter_method: EnvelopeFlutterMethod,
    /// Highest velocity of each point's flutter sweep, as a multiple of the point's flight
    /// speed M·a(h) [-] (default 2: margins up to 100 % are resolved).
    #[serde(default = "default_speed_factor")]
    pub speed_factor: f64,
    /// Velocities of each point's flutter sweep (default 40; crossings are refined by root
    /// finding).
    #[serde(default = "default_velocity_points")]
    pub velocity_points: usize,
    /// Compute the AEM1/AEM2 gain and phase margins at every point inside the flight envelope
    /// (needs `[actuator]` and `[controller]`; default true when they are given).
    #[serde(default)]
    pub loop_margins: Option<bool>,
    /// The loop models checked at every point inside the envelope (default `["locked",
    /// "aem1", "aem2"]` with an actuator and a controller, `["locked"]` without).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub topologies: Option<Vec<EnvelopeTopology>>,
    /// `"fixed"` (default: one controller) or `"per-point"` (designed gains re-designed at
    /// every point).
    #[serde(default)]
    pub gain_schedule: GainSchedule,
}

fn default_speed_factor() -> f64 {
    2.0
}
fn default_velocity_points() -> usize {
    40
}

impl EnvelopeSection {
    /// The grid's axes: `mach` or `mach_range`, `altitude` or `altitude_range` (exactly one
    /// each), finite, increasing, at most [`MAX_GRID_POINTS`], altitudes of the standard
    /// atmosphere.
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check_grid_axes(&self) -> Result<(), KeyProblem> {
        let e = self;
        check_grid("envelope", "mach", e.mach.as_deref(), e.mach_range, 0.0)?;
        check_grid(
            "envelope",
            "altitude",
            e.altitude.as_deref(),
            e.altitude_range,
            -5000.0,
        )?;
        for (i, h) in e.altitudes().into_iter().enumerate() {
            if !(-5000.0..=86_000.0).contains(&h) {
                let (key, value) = grid_key(e.altitude.is_some(), "altitude", i, h);
                return Err(KeyProblem::new(
                    "envelope",
                    &key,
                    value,
                    "expected an altitude of the standard atmosphere, -5000 m to 86000 m",
                ));
            }
        }
        Ok(())
    }

    /// The settings of each point's flutter sweep: `speed_factor` in (1, 10], 4 to 10 000
    /// `velocity_points`.
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check_sweep(&self) -> Result<(), KeyProblem> {
        let e = self;
        if !(e.speed_factor.is_finite() && e.speed_factor > 1.0 && e.speed_factor <= 10.0) {
            return Err(KeyProblem::new(
                "envelope",
                "speed_factor",
                e.speed_factor,
                "expected a factor above 1 and up to 10 (the sweep must pass the flight speed)",
            ));
        }
        if !(4..=10_000).contains(&e.velocity_points) {
            return Err(KeyProblem::new(
                "envelope",
                "velocity_points",
                e.velocity_points,
                "expected 4 to 10000 velocities",
            ));
        }
        Ok(())
    }

    /// The vehicle's flight envelope (`points`, `dynamic_pressure_limit`) and the
    /// `trajectory`: enough vertices, in range, increasing times.
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check_flight_envelope(&self) -> Result<(), KeyProblem> {
        let e = self;
        if e.points.is_none() && e.dynamic_pressure_limit.is_none() {
            return Err(KeyProblem::new(
                "envelope",
                "points",
                "(absent)",
                "the vehicle's flight envelope has no points: give points = [[mach, altitude], ...] (at least 3) or dynamic_pressure_limit",
            ));
        }
        if let Some(points) = &e.points {
            if points.len() < 3 {
                return Err(KeyProblem::new(
                    "envelope",
                    "points",
                    format!("({} points)", points.len()),
                    "an envelope with fewer than 3 points encloses nothing: expected a polygon of at least 3 (mach, altitude) vertices",
                ));
            }
            for (i, p) in points.iter().enumerate() {
                if !(p[0].is_finite()
                    && p[0] >= 0.0
                    && p[1].is_finite()
                    && (-5000.0..=86_000.0).contains(&p[1]))
                {
                    return Err(KeyProblem::new(
                        "envelope",
                        &format!("points[{i}]"),
                        format!("[{}, {}]", p[0], p[1]),
                        "expected [mach ≥ 0, altitude in -5000..86000 m]",
                    ));
                }
            }
        }
        if let Some(q) = e.dynamic_pressure_limit
            && !(q.is_finite() && q > 0.0)
        {
            return Err(KeyProblem::new(
                "envelope",
                "dynamic_pressure_limit",
                q,
                "expected a positive dynamic pressure in Pa",
            ));
        }
        if let Some(t) = &e.trajectory {
            let n = t.time.len();
            if n == 0 {
                return Err(KeyProblem::new(
                    "envelope.trajectory",
                    "time",
                    "[]",
                    "a trajectory with no points: expected at least one sample",
                ));
            }
            for (key, len) in [("mach", t.mach.len()), ("altitude", t.altitude.len())] {
                if len != n {
                    return Err(KeyProblem::new(
                        "envelope.trajectory",
                        key,
                        format!("({len} values)"),
                        format!("expected {n} values, one per time"),
                    ));
                }
            }
            for i in 0..n {
                let (tt, m, h) = (t.time[i], t.mach[i], t.altitude[i]);
                if !tt.is_finite() || (i > 0 && tt <= t.time[i - 1]) {
                    return Err(KeyProblem::new(
                        "envelope.trajectory",
                        &format!("time[{i}]"),
                        tt,
                        "expected finite times in increasing order",
                    ));
                }
                if !(m.is_finite() && m >= 0.0) {
                    return Err(KeyProblem::new(
                        "envelope.trajectory",
                        &format!("mach[{i}]"),
                        m,
                        "expected a finite Mach number ≥ 0",
                    ));
                }
                if !(-5000.0..=86_000.0).contains(&h) {
                    return Err(KeyProblem::new(
                        "envelope.trajectory",
                        &format!("altitude[{i}]"),
                        h,
                        "expected an altitude of the standard atmosphere, -5000 m to 86000 m",
                    ));
                }
            }
        }
        Ok(())
    }

    /// The clearance requirements' margins, damping and loop margins in range.
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check_requirements(&self) -> Result<(), KeyProblem> {
        let r = &self.requirements;
        let section = "envelope.requirements";
        for (key, v, hi) in [
            ("eas_margin_constant_mach", r.eas_margin_constant_mach, 10.0),
            (
                "eas_margin_constant_altitude",
                r.eas_margin_constant_altitude,
                10.0,
            ),
            ("min_damping", r.min_damping, 2.0),
            ("gain_margin_db", r.gain_margin_db, 100.0),
            ("phase_margin_deg", r.phase_margin_deg, 180.0),
        ] {
            if !(v.is_finite() && (0.0..=hi).contains(&v)) {
                return Err(KeyProblem::new(
                    section,
                    key,
                    v,
                    format!("expected a value from 0 to {hi}"),
                ));
            }
        }
        Ok(())
    }

    /// The flight envelope of the section, clipped to the grid's Mach range.
    pub fn flight_envelope(&self) -> FlightEnvelope {
        let machs = self.machs();
        FlightEnvelope {
            points: self.points.clone(),
            dynamic_pressure_limit: self.dynamic_pressure_limit,
            mach_span: (
                machs.first().copied().unwrap_or(0.0),
                machs.last().copied().unwrap_or(0.0),
            ),
        }
    }

    /// The flutter sweep of a point flying at `flight_speed` \[m/s\]: `velocity_points` even
    /// steps up to `speed_factor`·U, with U itself inserted (the damping requirement is read
    /// there) \[m/s\].
    pub fn sweep_velocities(&self, flight_speed: f64) -> Vec<f64> {
        let n = self.velocity_points;
        let end = self.speed_factor * flight_speed;
        let mut v: Vec<f64> = (1..=n).map(|k| end * k as f64 / n as f64).collect();
        if !v.iter().any(|&x| (x / flight_speed - 1.0).abs() < 1e-9) {
            v.push(flight_speed);
            v.sort_by(f64::total_cmp);
        }
        v
    }

    /// The loop models checked: `topologies`, or the locked fin with AEM1 and AEM2 when the
    /// loops are flown (`loops`), the locked fin alone otherwise.
    pub fn topologies_checked(&self, loops: bool) -> Vec<EnvelopeTopology> {
        match &self.topologies {
            Some(t) => t.clone(),
            None if loops => vec![
                EnvelopeTopology::Locked,
                EnvelopeTopology::Aem1,
                EnvelopeTopology::Aem2,
            ],
            None => vec![EnvelopeTopology::Locked],
        }
    }

    /// The grid's Mach numbers [-] (`mach` or `mach_range`).
    pub fn machs(&self) -> Vec<f64> {
        self.mach
            .clone()
            .or_else(|| self.mach_range.map(|r| r.values()))
            .unwrap_or_default()
    }

    /// The grid's altitudes \[m\] (`altitude` or `altitude_range`).
    pub fn altitudes(&self) -> Vec<f64> {
        self.altitude
            .clone()
            .or_else(|| self.altitude_range.map(|r| r.values()))
            .unwrap_or_default()
    }
}

/// A list or a range (exactly one), finite, increasing, at least `min` each.
fn check_grid(
    section: &str,
    key: &str,
    list: Option<&[f64]>,
    range: Option<GridRange>,
    min: f64,
) -> Result<(), KeyProblem> {
    let range_key = format!("{key}_range");
    let values = match (list, range) {
        (Some(_), Some(_)) => {
            return Err(KeyProblem::new(
                section,
                &range_key,
                "(given)",
                format!("{section}.{key} and {section}.{range_key} are both given: keep one"),
            ));
        }
        (None, None) => {
            return Err(KeyProblem::new(
                section,
                key,
                "(absent)",
                format!("expected a list {key} = [...] or {range_key} = {{ start, stop, count }}"),
            ));
        }
        (Some(l), None) => l.to_vec(),
        (None, Some(r)) => {
            if r.count == 0 || r.count > MAX_GRID_POINTS {
                return Err(KeyProblem::new(
                    section,
                    &format!("{range_key}.count"),
                    r.count,
                    format!("expected 1 to {MAX_GRID_POINTS} values"),
                ));
            }
            if !(r.start.is_finite() && r.stop.is_finite()) || (r.count > 1 && r.stop <= r.start) {
                return Err(KeyProblem::new(
                    section,
                    &format!("{range_key}.stop"),
                    r.stop,
                    format!("expected a finite value above start = {}", r.start),
                ));
            }
            r.values()
        }
    };
    if values.is_empty() || values.len() > MAX_GRID_POINTS {
        return Err(KeyProblem::new(
            section,
            key,
            format!("({} values)", values.len()),
            format!("expected 1 to {MAX_GRID_POINTS} values"),
        ));
    }
    for (i, &v) in values.iter().enumerate() {
        let (k, value) = grid_key(list.is_some(), key, i, v);
        if !v.is_finite() || v < min {
            return Err(KeyProblem::new(
                section,
                &k,
                value,
                format!("expected a finite value ≥ {min}"),
            ));
        }
        if i > 0 && v <= values[i - 1] {
            return Err(KeyProblem::new(
                section,
                &k,
                value,
                format!(
                    "expected values in increasing order (after {})",
                    values[i - 1]
                ),
            ));
        }
    }
    Ok(())
}

/// The key and value text of element `i` of a grid (`mach[3]`, or the range's `mach_range`).
pub(crate) fn grid_key(is_list: bool, key: &str, i: usize, v: f64) -> (String, String) {
    if is_list {
        (format!("{key}[{i}]"), v.to_string())
    } else {
        (
            format!("{key}_range"),
            format!("{v} (value {} of the range)", i + 1),
        )
    }
}

//! The numeric keys of the model file as typed paths into [`ModelFile`]: a study point, a
//! design loop or a robustness perturbation reaches the number a dotted key names
//! (`shaft.torsional_stiffness`, `point_masses[1].mass`, `laminae.t300.e1`,
//! `aero.reduced_frequencies[2]`) by walking the sections' fields, without serializing the
//! model; the magnitude check walks every real number the same way.
//!
//! Each section lists its numeric fields once ([`numeric_keys!`]); the list is checked
//! against serde's view of the same types by the test `every_serialized_number_is_a_key`,
//! so a number added to a section without a key here fails it.

use super::ModelFile;
use std::collections::BTreeMap;

/// One step of a dotted key: a table's member by name, or an array's entry by index.
#[derive(Debug, Clone, Copy)]
pub(super) enum Step<'k> {
    /// `name` in `section.name`.
    Name(&'k str),
    /// `i` in `name[i]`.
    Index(usize),
}

/// The steps of `key` (`"point_masses[1].mass"` → `point_masses`, `[1]`, `mass`), or what is
/// wrong with its spelling.
pub(super) fn steps(key: &str) -> Result<Vec<Step<'_>>, String> {
    let mut out = Vec::new();
    for part in key.split('.') {
        let (name, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        if name.is_empty() {
            return Err(format!("`{part}` has no name"));
        }
        out.push(Step::Name(name));
        while !rest.is_empty() {
            let index = rest
                .strip_prefix('[')
                .and_then(|r| r.split_once(']'))
                .and_then(|(i, r)| Some((i.parse::<usize>().ok()?, r)));
            let Some((i, r)) = index else {
                return Err(format!("`{part}` is not name[index]"));
            };
            out.push(Step::Index(i));
            rest = r;
        }
    }
    Ok(out)
}

/// The number a key names, by its type in the model.
#[derive(Debug)]
pub(super) enum Member<'a> {
    /// A real number (given or defaulted).
    Real(&'a mut f64),
    /// An optional real number, absent or given.
    OptionalReal(&'a mut Option<f64>),
    /// A whole number (a count).
    Whole(&'a mut usize),
    /// An optional whole number.
    OptionalWhole(&'a mut Option<usize>),
    /// A small whole number (an order, 1 … 255).
    Small(&'a mut u8),
}

impl Member<'_> {
    /// The number's value; `None` for an absent optional key.
    pub(super) fn value(&self) -> Option<f64> {
        match self {
            Member::Real(x) => Some(**x),
            Member::OptionalReal(x) => **x,
            Member::Whole(n) => Some(**n as f64),
            Member::OptionalWhole(n) => n.map(|n| n as f64),
            Member::Small(n) => Some(f64::from(**n)),
        }
    }

    /// Sets the number to `value`; a whole number must be one (and fit its type), else the
    /// error says what was expected.
    pub(super) fn set(self, value: f64) -> Result<(), &'static str> {
        let whole = |max: f64| {
            (value.is_finite() && value.fract() == 0.0 && value >= 0.0 && value <= max)
                .then_some(value)
                .ok_or("expected a whole number")
        };
        match self {
            Member::Real(x) => *x = value,
            Member::OptionalReal(x) => *x = Some(value),
            Member::Whole(n) => *n = whole(usize::MAX as f64)? as usize,
            Member::OptionalWhole(n) => *n = Some(whole(usize::MAX as f64)? as usize),
            Member::Small(n) => *n = whole(f64::from(u8::MAX))? as u8,
        }
        Ok(())
    }
}

/// A part of the model that holds numeric keys: a section, a list of them, or a number.
pub(super) trait NumericKeys {
    /// The number `path` names inside this value; `name` is this value's own key, for the
    /// message when the path goes wrong.
    fn member<'a>(&'a mut self, name: &str, path: &[Step<'_>]) -> Result<Member<'a>, String>;
    /// Calls `visit` with the dotted key and the value of every real number inside this
    /// value (present ones only), `key` being this value's own.
    fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64));
}

/// A section or a list, not a number: absent (`None`), it has no keys to reach. A section's
/// numeric keys are its listed fields (others are not numbers).
pub(super) trait Composite: NumericKeys {}

/// The error for a path that goes on inside a number.
fn inside(name: &str) -> String {
    format!("`{name}` is a number, not a section")
}

macro_rules! leaf {
    ($ty:ty, $variant:ident, $real:expr) => {
        impl NumericKeys for $ty {
            fn member<'a>(
                &'a mut self,
                name: &str,
                path: &[Step<'_>],
            ) -> Result<Member<'a>, String> {
                match path {
                    [] => Ok(Member::$variant(self)),
                    _ => Err(inside(name)),
                }
            }
            fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64)) {
                #[allow(clippy::redundant_closure_call)]
                if let Some(x) = ($real)(self) {
                    visit(key, x);
                }
            }
        }
    };
}

leaf!(f64, Real, |x: &f64| Some(*x));
leaf!(Option<f64>, OptionalReal, |x: &Option<f64>| *x);
leaf!(usize, Whole, |_: &usize| None::<f64>);
leaf!(
    Option<usize>,
    OptionalWhole,
    |_: &Option<usize>| None::<f64>
);
leaf!(u8, Small, |_: &u8| None::<f64>);

impl<T: Composite> NumericKeys for Option<T> {
    fn member<'a>(&'a mut self, name: &str, path: &[Step<'_>]) -> Result<Member<'a>, String> {
        match self {
            Some(section) => section.member(name, path),
            None => Err(format!("`{name}` is absent from the model file")),
        }
    }
    fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64)) {
        if let Some(section) = self {
            section.each_real(key, visit);
        }
    }
}

/// A list: `name[i]` is its entry i.
impl<T: NumericKeys> NumericKeys for [T] {
    fn member<'a>(&'a mut self, name: &str, path: &[Step<'_>]) -> Result<Member<'a>, String> {
        let len = self.len();
        match path {
            [Step::Index(i), rest @ ..] => match self.get_mut(*i) {
                Some(entry) => entry.member(&format!("{name}[{i}]"), rest),
                None => Err(format!("`{name}` has {len} entries, no [{i}]")),
            },
            [] => Err(format!("`{name}` is a list: name an entry, `{name}[0]`")),
            [Step::Name(n), ..] => Err(format!("`{name}` is a list, `{n}` is not an entry")),
        }
    }
    fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64)) {
        let base = key.len();
        for (i, entry) in self.iter().enumerate() {
            key.push_str(&format!("[{i}]"));
            entry.each_real(key, visit);
            key.truncate(base);
        }
    }
}

impl<T: NumericKeys> Composite for Vec<T> {}

impl<T: NumericKeys> NumericKeys for Vec<T> {
    fn member<'a>(&'a mut self, name: &str, path: &[Step<'_>]) -> Result<Member<'a>, String> {
        self.as_mut_slice().member(name, path)
    }
    fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64)) {
        self.as_slice().each_real(key, visit);
    }
}

impl<T: NumericKeys, const N: usize> NumericKeys for [T; N] {
    fn member<'a>(&'a mut self, name: &str, path: &[Step<'_>]) -> Result<Member<'a>, String> {
        self.as_mut_slice().member(name, path)
    }
    fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64)) {
        self.as_slice().each_real(key, visit);
    }
}

/// Named tables (`[laminae.<name>]`): `laminae.t300.e1`.
impl<T: Composite> NumericKeys for BTreeMap<String, T> {
    fn member<'a>(&'a mut self, name: &str, path: &[Step<'_>]) -> Result<Member<'a>, String> {
        match path {
            [Step::Name(n), rest @ ..] => match self.get_mut(*n) {
                Some(entry) => entry.member(&format!("{name}.{n}"), rest),
                None => Err(format!("`{name}` has no `{n}`")),
            },
            _ => Err(format!("`{name}` is a table of names: `{name}.<name>.key`")),
        }
    }
    fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64)) {
        let base = key.len();
        for (n, entry) in self {
            key.push('.');
            key.push_str(n);
            entry.each_real(key, visit);
            key.truncate(base);
        }
    }
}

/// `impl Composite` for a struct whose numeric keys are the listed fields.
macro_rules! numeric_keys {
    ($($ty:ty { $($field:ident),* $(,)? })*) => {$(
        impl Composite for $ty {}
        impl NumericKeys for $ty {
            fn member<'a>(
                &'a mut self,
                name: &str,
                path: &[Step<'_>],
            ) -> Result<Member<'a>, String> {
                match path {
                    $([Step::Name(stringify!($field)), rest @ ..] => {
                        let key = if name.is_empty() {
                            stringify!($field).to_string()
                        } else {
                            format!("{name}.{}", stringify!($field))
                        };
                        self.$field.member(&key, rest)
                    })*
                    [Step::Name(n), ..] if name.is_empty() => {
                        Err(format!("no numeric section or key `{n}` in the model"))
                    }
                    [Step::Name(n), ..] => Err(format!("no numeric key `{n}` in `{name}`")),
                    [Step::Index(i), ..] => Err(format!("`{name}` is a section, not a list: no [{i}]")),
                    [] => Err(format!("`{name}` is a section, not a number")),
                }
            }
            fn each_real(&self, key: &mut String, visit: &mut dyn FnMut(&str, f64)) {
                let base = key.len();
                $(
                    if base > 0 {
                        key.push('.');
                    }
                    key.push_str(stringify!($field));
                    self.$field.each_real(key, visit);
                    key.truncate(base);
                )*
            }
        }
    )*};
}

numeric_keys! {
    ModelFile {
        fin, material, laminae, plies, shaft, mesh, point_masses, modes, aero, rfa, actuator,
        controller, flight, nonlinearities, limits, envelope, structure, flutter,
    }
    super::FinSection {
        root_chord, tip_chord, span, le_sweep_deg, thickness, thickness_per_element, profile,
        hinge_x,
    }
    asefin_modal::SectionProfile { thickness_ratio_root, thickness_ratio_tip, flat_fraction }
    super::MaterialSection {
        youngs_modulus, poisson, density, e1, e2, g12, nu12, g13, g23, angle_deg,
    }
    asefin_modal::Lamina { e1, e2, g12, nu12, g13, g23, density }
    asefin_modal::Ply { thickness, angle_deg }
    super::ShaftSection {
        torsional_stiffness, bending_stiffness, translational_stiffness, inertia,
        attachment_length,
    }
    super::MeshSection { chordwise, spanwise }
    asefin_modal::PointMass { grid, mass, ixx, iyy }
    super::ModesSection { count, damping_ratio, hinge_mode }
    super::AeroSection {
        mach, reference_semichord, chordwise_panels, spanwise_panels, reduced_frequencies,
        machs, order, piston_theory_min_mach, supersonic_chordwise_boxes,
    }
    super::RfaSection { lags, lag_count, states }
    asefin_actuator::ActuatorSection {
        resistance, inductance, torque_constant, back_emf_constant, rotor_inertia,
        gear_inertia, viscous_damping, gear_ratio, efficiency, voltage_limit, current_limit,
        current_loop_bandwidth_hz,
    }
    super::ControllerSection {
        kp, kd, derivative_time_constant, design_damping_ratio, design_settling_time,
    }
    super::FlightSection {
        altitude, density, temperature, speed_of_sound, mach, velocity, dynamic_pressure,
    }
    super::NonlinearitiesSection {
        freeplay_deg, preload_deg, contact_stiffness_ratio, coulomb_friction,
        breakaway_friction, motor_speed_limit, time_step, march_duration,
    }
    super::LimitsSection { memory_gb, work_gflop }
    super::EnvelopeSection {
        mach, mach_range, altitude, altitude_range, methods, points, dynamic_pressure_limit,
        trajectory, requirements, speed_factor, velocity_points,
    }
    super::GridRange { start, stop, count }
    super::MethodRange { mach_min, mach_max }
    asefin_analysis::envelope::Trajectory { time, mach, altitude }
    asefin_analysis::envelope::ClearanceRequirements {
        eas_margin_constant_mach, eas_margin_constant_altitude, min_damping, gain_margin_db,
        phase_margin_deg, command_deg,
    }
    super::StructureSection { shaft_inertia }
    super::FlutterSection { reference_density, density_ratios, machs, velocities }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model with every section that holds numbers, absent optional keys included, beside
    /// the committed fixtures.
    const EVERY_SECTION: &str = r#"
[fin]
root_chord = 0.2
tip_chord = 0.1
span = 0.15
le_sweep_deg = 30.0
hinge_x = 0.08
profile = { kind = "hexagonal", thickness_ratio_root = 0.04, thickness_ratio_tip = 0.03, flat_fraction = 0.4 }
[material]
e1 = 1.4e11
e2 = 1.0e10
g12 = 5.0e9
nu12 = 0.3
angle_deg = 10.0
density = 1600.0
[shaft]
torsional_stiffness = 300.0
bending_stiffness = 2.0e4
translational_stiffness = 1.0e7
inertia = 1.0e-5
attachment_length = 0.05
[[point_masses]]
grid = 3
mass = 0.01
ixx = 1.0e-6
[modes]
count = 4
[aero]
mach = 2.0
[rfa]
lags = [0.2, 0.5, 1.0]
[actuator]
resistance = 1.0
inductance = 1.0e-3
torque_constant = 0.05
back_emf_constant = 0.05
rotor_inertia = 1.0e-5
gear_ratio = 100.0
voltage_limit = 24.0
current_limit = 10.0
[controller]
kp = 20.0
kd = 0.1
[flight]
density = 1.0
temperature = 280.0
velocity = 300.0
[nonlinearities]
freeplay_deg = 0.1
[flutter]
density_ratios = [1.0]
velocities = [100.0, 200.0]
"#;

    fn models() -> Vec<ModelFile> {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
        let mut out = vec![ModelFile::from_toml_str(EVERY_SECTION, "every.toml").unwrap()];
        for f in std::fs::read_dir(&dir).unwrap() {
            let path = f.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                out.push(ModelFile::from_path(&path).unwrap());
            }
        }
        assert!(out.len() >= 7, "{} models", out.len());
        out
    }

    /// Every number serde writes of the model (the schema's own view, its path spelled as
    /// `with_value` spells keys), with its value and whether it is a real number.
    fn serialized_numbers(model: &ModelFile) -> Vec<(String, f64, bool)> {
        fn walk(v: &serde_json::Value, key: &str, out: &mut Vec<(String, f64, bool)>) {
            match v {
                serde_json::Value::Number(n) => {
                    out.push((key.to_string(), n.as_f64().unwrap(), n.is_f64()));
                }
                serde_json::Value::Object(map) => {
                    for (k, v) in map {
                        let sub = if key.is_empty() {
                            k.clone()
                        } else {
                            format!("{key}.{k}")
                        };
                        walk(v, &sub, out);
                    }
                }
                serde_json::Value::Array(items) => {
                    for (i, v) in items.iter().enumerate() {
                        walk(v, &format!("{key}[{i}]"), out);
                    }
                }
                _ => {}
            }
        }
        let mut out = Vec::new();
        walk(&serde_json::to_value(model).unwrap(), "", &mut out);
        out
    }

    #[test]
    fn every_serialized_number_is_a_key() {
        let mut count = 0;
        for model in models() {
            let mut reals = Vec::new();
            model.each_real(&mut String::new(), &mut |k, x| {
                reals.push((k.to_string(), x))
            });
            let numbers = serialized_numbers(&model);
            let serialized_reals: Vec<_> = numbers
                .iter()
                .filter(|n| n.2)
                .map(|(k, x, _)| (k.clone(), *x))
                .collect();
            // The magnitude check walks the real numbers serde writes, no more, no fewer.
            reals.sort_by(|a, b| a.0.cmp(&b.0));
            let mut expected = serialized_reals.clone();
            expected.sort_by(|a, b| a.0.cmp(&b.0));
            assert_eq!(reals, expected, "{}", model.file_name);
            for (key, x, _) in numbers {
                if key.starts_with("structure.") && key != "structure.shaft_inertia" {
                    continue; // element and grid ids of the deck, not quantities
                }
                let got = model
                    .value_of(&key)
                    .unwrap_or_else(|e| panic!("{key}: {e}"));
                assert_eq!(got, x, "{}: {key}", model.file_name);
                count += 1;
            }
        }
        assert!(count > 400, "{count} keys compared");
    }

    #[test]
    fn absent_keys_of_the_schema_can_be_set_and_wrong_paths_say_why() {
        let model = ModelFile::from_toml_str(EVERY_SECTION, "every.toml").unwrap();
        // Absent from the file, set by type: a real and a whole number.
        let m = model
            .with_value("nonlinearities.breakaway_friction", 0.0)
            .unwrap();
        assert_eq!(m.nonlinearities.unwrap().breakaway_friction, Some(0.0));
        let m = model.with_value("modes.count", 3.0).unwrap();
        assert_eq!(m.modes.count, Some(3));
        let m = model.with_value("envelope.speed_factor", 2.0);
        assert!(m.unwrap_err().to_string().contains("`envelope` is absent"));
        for (key, why) in [
            ("modes.count", "expected a whole number"),
            (
                "point_masses[1].mass",
                "`point_masses` has 1 entries, no [1]",
            ),
            (
                "point_masses.mass",
                "`point_masses` is a list, `mass` is not an entry",
            ),
            (
                "fin.root_chord.x",
                "`fin.root_chord` is a number, not a section",
            ),
            ("fin", "`fin` is a section, not a number"),
            (
                "fin.allow_hinge_outside_root_chord",
                "no numeric key `allow_hinge_outside_root_chord` in `fin`",
            ),
            ("wing.span", "no numeric section or key `wing` in the model"),
            ("fin.profile[", "`profile[` is not name[index]"),
        ] {
            let e = model.with_value(key, 2.5).unwrap_err().to_string();
            assert!(e.contains(why), "{key}: {e}");
        }
    }
}

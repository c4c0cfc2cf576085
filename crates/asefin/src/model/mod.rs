//! The TOML model file: the public interface of asefin (docs/theory.md §1 for its conventions).
//!
//! Each section is its owner crate's type, with its defaults and its own checks
//! (docs/architecture.md lists them); this module gathers them into [`ModelFile`], checks what
//! spans sections, and makes every refusal a clear error naming the key and its line (a
//! library's [`asefin_core::KeyProblem`] located by [`ModelFile::located`]): unknown keys,
//! missing required keys and non-physical values (negative thickness, Poisson ratio ≥ 0.5,
//! Mach ≥ 1, lag roots ≤ 0…) are all refused before any computation starts.
//!
//! Lengths are in metres, angles in degrees only in keys ending `_deg`, everything else SI.
//!
//! ```
//! let text = r#"
//! [fin]
//! root_chord = 0.20
//! tip_chord = 0.10
//! span = 0.15
//! le_sweep_deg = 30.0
//! thickness = 0.006
//! hinge_x = 0.08
//! [material]
//! youngs_modulus = 71.7e9
//! poisson = 0.33
//! density = 2810.0
//! [modes]
//! count = 5
//! "#;
//! let model = asefin::model::ModelFile::from_toml_str(text, "fin.toml").unwrap();
//! assert_eq!(model.mesh.chordwise, 6); // the paper's 42 QUAD4: 6 × 7 by default
//! assert_eq!(model.modes.computed_count(), 5);
//! ```

mod edit;
mod envelope;
mod flutter;
mod generalized;
mod keys;
mod limits;
mod material;
mod nonlinear;
mod read;
mod source;
mod structure;
mod validate;

pub use asefin_actuator::{ControllerSection, GainSource, Gains};
pub use asefin_aero::section::{AeroSection, Aerodynamics, default_reduced_frequencies};
pub use asefin_analysis::envelope::{
    EnvelopeFlutterMethod, EnvelopeSection, GridRange, MachAerodynamics, MethodRange,
    TRANSONIC_GAP_END,
};
pub use asefin_analysis::limit_cycles::NonlinearitiesSection;
pub use asefin_core::flight::MAX_FLIGHT_MACH;
pub use asefin_modal::material_section::MaterialSection;
pub use flutter::FlutterSection;
pub use limits::LimitsSection;
pub use source::TomlSource;
pub use structure::{DECK_SECTIONS, Structure, StructureSection, StructureSource};
pub(crate) use validate::MAX_MAGNITUDE;

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Errors of reading and checking a model or study file. Every variant is one line that
/// names the file, and where it can, the line, the column and the dotted key
/// (`file:line:column: key: what is wrong (expected …)`).
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The text is not valid TOML, or a key is unknown, missing or of the wrong type.
    #[error("{path}{}: {}{message}", location(*line, *column), key.as_ref().map_or(String::new(), |k| format!("{k}: ")))]
    Syntax {
        /// The file.
        path: String,
        /// The dotted key the error is about, when known (e.g. `fin.hinge_y`).
        key: Option<String>,
        /// What is wrong, one line.
        message: String,
        /// 1-based line of the error, when known.
        line: Option<usize>,
        /// 1-based column of the error, when known.
        column: Option<usize>,
    },
    /// A value is outside its physical range.
    #[error("{path}{}: {section}{}{key}: {}", location(*line, *column), if section.is_empty() { "" } else { "." }, problem(value, expected))]
    Invalid {
        /// The file.
        path: String,
        /// The section (a dotted path such as `fin` or `point_masses[1]`).
        section: String,
        /// The key, e.g. `thickness`.
        key: String,
        /// The value given, as text (`(absent)` for a missing key).
        value: String,
        /// What would be accepted (`expected …`), or a sentence saying what is wrong.
        expected: String,
        /// 1-based line of the key's value, when found.
        line: Option<usize>,
        /// 1-based column of the key's value, when found.
        column: Option<usize>,
    },
    /// A section needed for the requested analysis is absent.
    #[error("{path}: {section}: missing section (required {needed_for})")]
    MissingSection {
        /// The file.
        path: String,
        /// The section.
        section: String,
        /// For what it is needed.
        needed_for: String,
    },
}

/// `:line:column` (or `:line`, or nothing) of a located error.
fn location(line: Option<usize>, column: Option<usize>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!(":{l}:{c}"),
        (Some(l), None) => format!(":{l}"),
        _ => String::new(),
    }
}

/// "got VALUE (expected …)", "missing (expected …)" or "got VALUE: sentence".
fn problem(value: &str, expected: &str) -> String {
    let got = if value == "(absent)" {
        "missing".to_string()
    } else {
        format!("got {}", compact_number(value))
    };
    match expected.strip_prefix("expected ") {
        Some(e) => format!("{got} (expected {e})"),
        None => format!("{got}: {expected}"),
    }
}

/// A number written with more than 12 digits (`1e308` prints 309 of them) in scientific form.
fn compact_number(value: &str) -> String {
    match value.parse::<f64>() {
        Ok(v) if value.len() > 12 && v.is_finite() => format!("{v:e}"),
        _ => value.to_string(),
    }
}

/// `[fin]`, `[shaft]` and `[modes]`: asefin-modal's sections, which also check themselves.
pub use asefin_modal::fin_section::{FinSection, ModesSection, ShaftSection};

/// `[mesh]`: chordwise × spanwise plate elements (default 6 × 7 = 42, the paper's):
/// asefin-modal's [`asefin_modal::MeshSpec`].
pub use asefin_modal::MeshSpec as MeshSection;

/// Where a model ingredient comes from: asefin-core's [`asefin_core::Source`].
pub use asefin_core::Source;

/// `[rfa]`: the rational function approximation of the GAF: asefin-rfa's
/// [`asefin_rfa::section::RfaSection`], which also checks and fits it.
pub use asefin_rfa::section::{RfaMethod, RfaSection};

/// `[actuator]`: DC motor, transmission and power limits (eqs 19–22): asefin-actuator's
/// [`asefin_actuator::ActuatorSection`], which also checks it.
pub use asefin_actuator::ActuatorSection;

/// `[flight]`: the flight condition of the state-space model (altitude and exactly one of
/// mach, velocity, dynamic_pressure): asefin-core's [`asefin_core::flight::FlightSpec`], which
/// also checks and resolves it.
pub use asefin_core::flight::FlightSpec as FlightSection;

/// A whole model file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    /// Planform and hinge axis.
    pub fin: FinSection,
    /// Plate material, isotropic or orthotropic (required when modes are computed, unless
    /// the plate is a laminate of `plies`).
    #[serde(default)]
    pub material: Option<MaterialSection>,
    /// Named orthotropic laminae (`[laminae.NAME]`, Nastran MAT8) used by `plies`.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub laminae: std::collections::BTreeMap<String, asefin_modal::Lamina>,
    /// The plies of a laminated plate (`[[plies]]`, Nastran PCOMP), bottom to top.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub plies: Vec<asefin_modal::Ply>,
    /// Hinge shaft (absent: root edge clamped).
    #[serde(default)]
    pub shaft: Option<ShaftSection>,
    /// Structural mesh.
    #[serde(default)]
    pub mesh: MeshSection,
    /// Concentrated masses.
    #[serde(default)]
    pub point_masses: Vec<asefin_modal::PointMass>,
    /// Modal reduction.
    pub modes: ModesSection,
    /// Aerodynamics.
    #[serde(default)]
    pub aero: Option<AeroSection>,
    /// Rational function approximation.
    #[serde(default)]
    pub rfa: Option<RfaSection>,
    /// Actuator.
    #[serde(default)]
    pub actuator: Option<ActuatorSection>,
    /// Controller.
    #[serde(default)]
    pub controller: Option<ControllerSection>,
    /// Flight condition.
    #[serde(default)]
    pub flight: Option<FlightSection>,
    /// Actuator nonlinearities (freeplay, friction, speed limit) for `asefin lco`.
    #[serde(default)]
    pub nonlinearities: Option<NonlinearitiesSection>,
    /// Resource limits of a run (estimated memory and work).
    #[serde(default)]
    pub limits: LimitsSection,
    /// The Mach–altitude flight envelope of `asefin envelope`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub envelope: Option<EnvelopeSection>,
    /// The Nastran deck of the structure (`[structure] source = "nastran"`), which then gives
    /// `[fin]`, `[material]`, `[shaft]` and the defaults of `[modes]` and `[aero]`; its mesh is
    /// the deck's own ([`ModelFile::structure_model`]), and `mesh` is unused.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structure: Option<StructureSection>,
    /// The structure the model flies, read with the file: the parametric plate, the
    /// `[structure]` deck's (whose finite-element model replaces the trapezoid of `[fin]` and
    /// `[mesh]`, or whose Nastran modes replace asefin's assembly), or Nastran's generalized
    /// matrices. Set by the readers ([`ModelFile::from_path`], [`ModelFile::from_toml_str`]), not
    /// by deserializing a `ModelFile` directly.
    #[serde(skip)]
    pub structure_model: Structure,
    /// The FLFACT-style p-k flutter schedule of `asefin flutter` and `asefin export nastran`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flutter: Option<FlutterSection>,
    /// Directory of the model file (relative `path`s are resolved against it).
    #[serde(skip)]
    pub base_dir: PathBuf,
    /// The file name, for error messages.
    #[serde(skip)]
    pub file_name: String,
    /// The user's text, for locating keys in error messages.
    #[serde(skip)]
    source: TomlSource,
    /// Plausibility warnings of the checks (one line each, located like errors).
    #[serde(skip)]
    warnings: Vec<String>,
}

impl ModelFile {
    /// The fin's planform (`[fin]`) as a flat lifting surface of `chordwise` × `spanwise`
    /// boxes: the doublet lattice's and the supersonic lifting surface's boxes, piston
    /// theory's integration panels, the edges the model file checks.
    pub fn fin_planform(&self, chordwise: usize, spanwise: usize) -> asefin_aero::LiftingSurface {
        let f = &self.fin;
        asefin_aero::LiftingSurface::trapezoid(
            f.root_chord,
            f.tip_chord,
            f.span,
            f.le_sweep_deg.to_radians(),
            0.0,
            chordwise,
            spanwise,
        )
    }

    /// The error for `section.key = value`, located in the user's file (see
    /// [`TomlSource::invalid`]).
    pub fn invalid(
        &self,
        section: &str,
        key: &str,
        value: impl ToString,
        expected: &str,
    ) -> ModelError {
        self.source.invalid(section, key, value, expected)
    }

    /// A library's refusal of a key ([`asefin_core::KeyProblem`]), located at the key's line
    /// and column: the one place where the libraries' key paths become `file:line:column`.
    pub fn located(&self, problem: asefin_core::KeyProblem) -> ModelError {
        self.source.located(problem)
    }

    /// Plausibility warnings (values that are legal but probably not what was meant, such as
    /// a reference length far from the planform's), one line each: `file:line:column: key: …`.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The user's file this model was read from.
    pub fn source(&self) -> &TomlSource {
        &self.source
    }

    /// The error for a missing section.
    pub fn missing(&self, section: &str, needed_for: &str) -> ModelError {
        ModelError::MissingSection {
            path: self.file_name.clone(),
            section: section.into(),
            needed_for: needed_for.into(),
        }
    }

    /// Resolves a path given in the model file against the file's directory.
    pub fn resolve(&self, path: &Path) -> PathBuf {
        if path.is_absolute() {
            path.to_path_buf()
        } else {
            self.base_dir.join(path)
        }
    }

    /// Whether the thickness of every element is given (uniform, per element or by a
    /// profile with thickness ratios).
    pub fn thickness_is_given(&self) -> bool {
        self.fin.thickness.is_some()
            || self.fin.thickness_per_element.is_some()
            || self.is_laminate()
            || self.fin.profile.is_some_and(|p| p.gives_thickness())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = "[fin]\nroot_chord = 0.2\ntip_chord = 0.1\nspan = 0.15\nle_sweep_deg = 30.0\nthickness = 0.006\nhinge_x = 0.08\n[material]\nyoungs_modulus = 7.0e10\npoisson = 0.33\ndensity = 2800.0\n[modes]\ncount = 5\n";

    fn parse(text: &str) -> Result<ModelFile, ModelError> {
        ModelFile::from_toml_str(text, "test.toml")
    }

    #[test]
    fn minimal_file_parses_with_defaults() {
        let m = parse(BASE).unwrap();
        assert_eq!((m.mesh.chordwise, m.mesh.spanwise), (6, 7));
        assert_eq!(m.modes.damping_ratio, 0.02);
        assert!(m.shaft.is_none());
    }

    #[test]
    fn negative_dimension_names_key_and_line() {
        let err = parse(&BASE.replace("span = 0.15", "span = -0.15")).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.starts_with("test.toml:4:8: fin.span: got -0.15 (expected a positive"),
            "{msg}"
        );
    }

    #[test]
    fn zero_thickness_and_poisson_limit_are_refused() {
        let err = parse(&BASE.replace("thickness = 0.006", "thickness = 0.0")).unwrap_err();
        assert!(err.to_string().contains("thickness"));
        let err = parse(&BASE.replace("poisson = 0.33", "poisson = 0.5")).unwrap_err();
        assert!(
            err.to_string()
                .contains(":10:11: material.poisson: got 0.5"),
            "{err}"
        );
    }

    #[test]
    fn zero_elements_refused() {
        let err = parse(&format!("{BASE}[mesh]\nchordwise = 0\n")).unwrap_err();
        assert!(err.to_string().contains("mesh.chordwise: got 0"), "{err}");
    }

    #[test]
    fn unknown_key_is_a_syntax_error_with_line() {
        let err =
            parse(&BASE.replace("hinge_x = 0.08", "hinge_x = 0.08\nhinge_y = 0.0")).unwrap_err();
        match err {
            ModelError::Syntax {
                line, key, message, ..
            } => {
                assert_eq!(line, Some(8));
                assert_eq!(key.as_deref(), Some("fin.hinge_y"));
                assert!(
                    message.starts_with("unknown key (expected one of root_chord"),
                    "{message}"
                );
            }
            other => panic!("unexpected {other}"),
        }
    }

    #[test]
    fn missing_key_is_a_syntax_error() {
        let err = parse(&BASE.replace("root_chord = 0.2\n", "")).unwrap_err();
        assert!(err.to_string().contains("root_chord"), "{err}");
    }

    #[test]
    fn transonic_mach_and_bad_lags_refused() {
        let err = parse(&format!("{BASE}[aero]\nmach = 1.02\n")).unwrap_err();
        assert!(
            err.to_string().contains("aero.mach: got 1.02")
                && err.to_string().contains("transonic gap"),
            "{err}"
        );
        // Without a method, Mach 1.2 is the supersonic lifting surface's.
        let m = parse(&format!("{BASE}[aero]\nmach = 1.2\n")).unwrap();
        assert_eq!(
            m.aero.as_ref().map(|a| a.method()),
            Some(asefin_aero::AeroMethod::SupersonicLiftingSurface)
        );
        let err = parse(&format!(
            "{BASE}[aero]\nmethod = \"doublet-lattice\"\nmach = 1.2\n"
        ))
        .unwrap_err();
        assert!(
            err.to_string().contains("supersonic-lifting-surface"),
            "{err}"
        );
        let err = parse(&format!("{BASE}[rfa]\nlags = [0.1, -0.2]\n")).unwrap_err();
        assert!(err.to_string().contains("lags"), "{err}");
        let err = parse(&format!("{BASE}[rfa]\nlags = [0.1, 0.1]\n")).unwrap_err();
        assert!(err.to_string().contains("distinct"), "{err}");
    }

    #[test]
    fn flight_needs_exactly_one_speed() {
        let err = parse(&format!(
            "{BASE}[flight]\naltitude = 0.0\nmach = 0.5\nvelocity = 100.0\n"
        ))
        .unwrap_err();
        assert!(err.to_string().contains("exactly one"), "{err}");
        assert!(parse(&format!("{BASE}[flight]\nmach = 0.5\n")).is_ok());
    }

    #[test]
    fn efficiency_above_one_refused() {
        let act = "[actuator]\nresistance = 1.0\ninductance = 1e-3\ntorque_constant = 0.05\nback_emf_constant = 0.05\nrotor_inertia = 1e-5\ngear_ratio = 100.0\nefficiency = 1.2\nvoltage_limit = 24.0\ncurrent_limit = 10.0\n";
        let err = parse(&format!("{BASE}{act}")).unwrap_err();
        assert!(
            err.to_string().contains("actuator.efficiency: got 1.2"),
            "{err}"
        );
    }

    /// The actuator crate's own checks reach the file's key and line: a negative filter time
    /// constant on line 3 of `[controller]`, an unknown controller key.
    #[test]
    fn controller_errors_name_the_key_and_line() {
        let text = format!(
            "{BASE}[controller]\nkp = 100.0\nkd = 1.0\nderivative_time_constant = -0.001\n"
        );
        let err = parse(&text).unwrap_err().to_string();
        let line = text
            .lines()
            .position(|l| l.starts_with("derivative_time_constant"))
            .unwrap()
            + 1;
        assert!(
            err.contains(&format!(
                ":{line}:28: controller.derivative_time_constant: got -0.001"
            )),
            "{err}"
        );
        let err = parse(&format!(
            "{BASE}[controller]\nkp = 1.0\nkd = 1.0\nki = 2.0\n"
        ))
        .unwrap_err();
        assert!(err.to_string().contains("ki"), "{err}");
    }

    /// `[fin] profile`: a valid profile parses; bad ratios, a missing ratio, an unknown kind,
    /// a stray flat_fraction and a second thickness beside the profile are one-line errors
    /// naming the key at its position.
    #[test]
    fn profile_keys_are_checked_and_located() {
        let with = |profile: &str| {
            BASE.replace(
                "thickness = 0.006\n",
                &format!("profile = {{ {profile} }}\n"),
            )
        };
        let m = parse(&with(
            "kind = \"double-wedge\", thickness_ratio_root = 0.04, thickness_ratio_tip = 0.03",
        ))
        .unwrap();
        assert!(m.thickness_is_given());
        assert_eq!(
            m.fin.profile.map(|p| p.kind),
            Some(asefin_modal::ProfileKind::DoubleWedge)
        );
        let err = parse(&with(
            "kind = \"naca4\", thickness_ratio_root = -0.04, thickness_ratio_tip = 0.03",
        ))
        .unwrap_err()
        .to_string();
        assert!(
            err.starts_with("test.toml:6:52: fin.profile.thickness_ratio_root: got -0.04"),
            "{err}"
        );
        let err = parse(&with("kind = \"naca65a\", thickness_ratio_root = 0.04"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("fin.profile.thickness_ratio_tip: missing"),
            "{err}"
        );
        let err = parse(&with("kind = \"biconvex\", thickness_ratio_root = 0.04"))
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("test.toml:6:")
                && err.contains("fin.profile.kind")
                && err.contains("biconvex"),
            "{err}"
        );
        let err = parse(&with(
            "kind = \"double-wedge\", thickness_ratio_root = 0.04, thickness_ratio_tip = 0.03, flat_fraction = 0.2",
        ))
        .unwrap_err()
        .to_string();
        assert!(err.contains("fin.profile.flat_fraction: got 0.2"), "{err}");
        let both = BASE.replace(
            "thickness = 0.006\n",
            "thickness = 0.006\nprofile = { kind = \"hexagonal\", thickness_ratio_root = 0.04, thickness_ratio_tip = 0.03, flat_fraction = 0.3 }\n",
        );
        let err = parse(&both).unwrap_err().to_string();
        assert!(
            err.starts_with(
                "test.toml:6:13: fin.thickness: got 0.006: fin.thickness and fin.profile"
            ),
            "{err}"
        );
        // A study can sweep the ratios (`with_value` reaches into the inline table).
        let m = parse(&with(
            "kind = \"naca4\", thickness_ratio_root = 0.04, thickness_ratio_tip = 0.03",
        ))
        .unwrap();
        let thicker = m
            .with_value("fin.profile.thickness_ratio_root", 0.06)
            .unwrap();
        assert_eq!(
            thicker.fin.profile.unwrap().thickness_ratio_root,
            Some(0.06)
        );
        let err = m
            .with_value("fin.profile.thickness_ratio_tip", -0.01)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("fin.profile.thickness_ratio_tip: got -0.01"),
            "{err}"
        );
        // A flat profile without ratios keeps `thickness`; with none of them it is missing.
        assert!(parse(&BASE.replace("hinge_x", "profile = { kind = \"flat\" }\nhinge_x")).is_ok());
        let err = parse(&with("kind = \"flat\"")).unwrap_err().to_string();
        assert!(err.contains("fin.thickness: missing"), "{err}");
    }
}

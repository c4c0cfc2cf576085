//! The model file's `[aero]` section: the aerodynamic method, its Mach number and box grid, or
//! an imported GAF table; the method follows the Mach number when the file names none
//! ([`AeroSection::method`]), and the section gives the methods' settings
//! ([`AeroSection::piston_theory`], [`AeroSection::supersonic_lifting_surface`]).
//!
//! ```
//! use asefin_aero::{AeroMethod, section::AeroSection};
//! let aero: AeroSection = serde_json::from_str(r#"{"mach": 2.0}"#).unwrap();
//! assert_eq!(aero.method(), AeroMethod::SupersonicLiftingSurface);
//! assert_eq!((aero.chordwise_panels, aero.spanwise_panels), (8, 10));
//! assert!(aero.root_reflection && !aero.is_computed_doublet_lattice());
//! ```

use crate::AeroError;
use asefin_core::{KeyProblem, Source};

/// The model file's section of [`AeroSection`], named in its [`KeyProblem`]s.
const SECTION: &str = "aero";
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The aerodynamics of an `[aero]` section ([`AeroSection::aerodynamics`]): the model file's one
/// choice among the methods asefin computes (the doublet lattice, the supersonic lifting
/// surface, piston theory) and a table it imports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Aerodynamics {
    /// `source = "compute"`: the table computed by this method (`[aero] method`, or the one
    /// [`crate::AeroMethod::for_mach`] picks).
    Computed(crate::AeroMethod),
    /// `source = "file"` (asefin's GAF table) or `"op4"` (Nastran's QHH): the table as read.
    Imported(Source),
}

impl Aerodynamics {
    /// The method that computes the table; `None` for an imported one.
    pub fn computed(self) -> Option<crate::AeroMethod> {
        match self {
            Self::Computed(method) => Some(method),
            Self::Imported(_) => None,
        }
    }

    /// Whether the table is computed by `method`.
    pub fn computes(self, method: crate::AeroMethod) -> bool {
        self == Self::Computed(method)
    }
}

/// `[aero]`: the aerodynamic method and its grid (or an imported GAF table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroSection {
    /// The aerodynamic method (`"doublet-lattice"`, `"supersonic-lifting-surface"` or
    /// `"piston-theory"`); absent, it follows the Mach number ([`AeroSection::method`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub method: Option<crate::AeroMethod>,
    /// Mach number of the GAF table, within the method's range (0 ≤ M < 1 for the doublet
    /// lattice); an imported table must have this Mach number. Required (a deck's FLUTTER or
    /// MKAERO card may give it: the parse leaves it NaN until then).
    #[serde(default = "unset_mach")]
    pub mach: f64,
    /// Reference semichord b \[m\] of the reduced frequency k = ωb/U; absent = half the mean
    /// aerodynamic chord of the planform.
    #[serde(default)]
    pub reference_semichord: Option<f64>,
    /// Aerodynamic boxes along the chord.
    #[serde(default = "default_chordwise_panels")]
    pub chordwise_panels: usize,
    /// Aerodynamic boxes along the span.
    #[serde(default = "default_spanwise_panels")]
    pub spanwise_panels: usize,
    /// Reduced frequencies k of the GAF table [-].
    #[serde(default = "default_reduced_frequencies")]
    pub reduced_frequencies: Vec<f64>,
    /// Mirror image in the root plane (fin on a body or a wind-tunnel wall).
    #[serde(default = "root_reflection_default")]
    pub root_reflection: bool,
    /// `compute` (doublet lattice, default), `file` (GAF JSON at `path`) or `op4` (the QHH
    /// matrices `matrix` of the OP4 file at `path`, one per (Mach, k) pair).
    #[serde(default)]
    pub source: Source,
    /// GAF JSON or OP4 file, relative to the model file.
    #[serde(default)]
    pub path: Option<PathBuf>,
    /// `source = "op4"`: name of the GAF matrices in the OP4 file (e.g. `"QHH"`): Q(M, k) per
    /// unit dynamic pressure (force = q Q ζ), n × n, one per (Mach, k) pair in MKAERO order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub matrix: Option<String>,
    /// `source = "op4"`: the Mach numbers of the OP4's (Mach, k) layout [-] in MKAERO1 order
    /// (per Mach, every k of `reduced_frequencies`); or give `mkaero_bdf`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub machs: Option<Vec<f64>>,
    /// `source = "op4"`: the deck (relative to the model file) whose MKAERO1/MKAERO2 cards, in
    /// deck order, give the OP4's (Mach, k) layout (instead of `machs` and
    /// `reduced_frequencies`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mkaero_bdf: Option<PathBuf>,
    /// Piston theory only: order 1, 2 or 3 of the expansion (2 and 3 use the section
    /// profile's thickness slopes).
    #[serde(default = "default_piston_order")]
    pub order: u8,
    /// Piston theory only: μ of the leading factor 4q/μ, `"ackeret"` (μ = √(M² − 1), default)
    /// or `"classical"` (μ = M).
    #[serde(default)]
    pub mach_factor: crate::piston::MachFactor,
    /// Piston theory only: the lowest Mach number accepted [-] (default 1.2; lower values,
    /// still > 1, are accepted with a warning).
    #[serde(default = "default_piston_min_mach")]
    pub piston_theory_min_mach: f64,
    /// Supersonic lifting surface only: boxes of its characteristic grid along the
    /// planform's length (default 40; refined so that the span has at least 10).
    #[serde(default = "default_supersonic_chordwise_boxes")]
    pub supersonic_chordwise_boxes: usize,
}

fn default_supersonic_chordwise_boxes() -> usize {
    crate::supersonic::grid::DEFAULT_CHORDWISE_BOXES
}

fn default_piston_order() -> u8 {
    1
}
fn default_piston_min_mach() -> f64 {
    crate::piston::DEFAULT_MIN_MACH
}

impl AeroSection {
    /// The aerodynamic method: `method` when given, else the one of the Mach number — the
    /// doublet lattice below M = 1, the supersonic lifting surface from M = 1.05
    /// ([`crate::AeroMethod::for_mach`]).
    pub fn method(&self) -> crate::AeroMethod {
        self.method
            .unwrap_or_else(|| crate::AeroMethod::for_mach(self.mach))
    }

    /// The aerodynamics of the section: the method asefin computes the table by
    /// (`source = "compute"`), or the table imported from a file.
    ///
    /// ```
    /// use asefin_aero::section::{AeroSection, Aerodynamics};
    /// use asefin_aero::AeroMethod;
    /// let json = r#"{"mach": 2.0, "method": "piston-theory"}"#;
    /// let mut aero: AeroSection = serde_json::from_str(json).unwrap();
    /// assert_eq!(aero.aerodynamics(), Aerodynamics::Computed(AeroMethod::PistonTheory));
    /// aero.source = asefin_core::Source::Op4;
    /// assert_eq!(aero.aerodynamics(), Aerodynamics::Imported(asefin_core::Source::Op4));
    /// assert_eq!(aero.aerodynamics().computed(), None);
    /// ```
    pub fn aerodynamics(&self) -> Aerodynamics {
        match self.source {
            Source::Compute => Aerodynamics::Computed(self.method()),
            imported => Aerodynamics::Imported(imported),
        }
    }

    /// Whether asefin computes this table by the doublet lattice (`source = "compute"` and the
    /// doublet-lattice method): the tables whose factors a study shares and whose Mach number
    /// the transonic warning reads.
    pub fn is_computed_doublet_lattice(&self) -> bool {
        self.aerodynamics()
            .computes(crate::AeroMethod::DoubletLattice)
    }

    /// The supersonic lifting surface with `supersonic_chordwise_boxes`.
    pub fn supersonic_lifting_surface(&self) -> crate::supersonic::SupersonicLiftingSurface {
        crate::supersonic::SupersonicLiftingSurface {
            chordwise_boxes: self.supersonic_chordwise_boxes,
        }
    }

    /// The piston theory of `order`, `mach_factor` and `piston_theory_min_mach` (air, γ = 1.4).
    pub fn piston_theory(&self) -> crate::piston::PistonTheory {
        crate::piston::PistonTheory {
            order: self.order,
            mach_factor: self.mach_factor,
            min_mach: self.piston_theory_min_mach,
            ..crate::piston::PistonTheory::default()
        }
    }

    /// Checks piston theory's settings (`order`, `piston_theory_min_mach`) and the section's
    /// Mach number against its range (the transonic gap named as such).
    ///
    /// # Errors
    /// The bad key, with its value and what is expected.
    pub fn check_piston_theory(&self) -> Result<(), KeyProblem> {
        let a = self;
        let theory = a.piston_theory();
        match theory.check() {
            Err(AeroError::InvalidPistonTheory {
                setting,
                value,
                expected,
            }) => {
                let key = match setting {
                    "order" => "order",
                    "lowest Mach number" => "piston_theory_min_mach",
                    _ => "method",
                };
                return Err(KeyProblem::new(
                    SECTION,
                    key,
                    value,
                    format!("expected {expected}"),
                ));
            }
            Err(e) => {
                return Err(KeyProblem::new(
                    SECTION,
                    "method",
                    "piston-theory",
                    e.to_string(),
                ));
            }
            Ok(()) => {}
        }
        match theory.check_mach(a.mach) {
            Ok(()) => Ok(()),
            Err(AeroError::TransonicGap { min_mach, .. }) => Err(KeyProblem::new(
                SECTION,
                "mach",
                a.mach,
                format!(
                    "expected M >= {min_mach} for method = \"piston-theory\": 1 <= M < {min_mach} is its transonic gap (M < 1 for \"doublet-lattice\", M >= 1.05 for \"supersonic-lifting-surface\"); piston_theory_min_mach lowers the limit (not below 1)"
                ),
            )),
            Err(_) => Err(KeyProblem::new(
                SECTION,
                "mach",
                a.mach,
                format!(
                    "expected M >= {} for method = \"piston-theory\" (use method = \"doublet-lattice\" below M = 1)",
                    theory.min_mach
                ),
            )),
        }
    }

    /// The section's values that are legal but probably not what was meant, each a
    /// [`KeyProblem`] to show as a warning: piston theory below its accurate Mach number
    /// ([`crate::piston::ACCURATE_MACH`]) or its lowest one, its thickness orders on a fin
    /// without a thickness profile (`fin_has_thickness_profile`), the doublet lattice in the
    /// transonic range ([`crate::method::TRANSONIC_START`]), and a reference semichord far
    /// from `half_mean_aerodynamic_chord` \[m\] (`None`: no planform to compare with).
    ///
    /// ```
    /// use asefin_aero::section::AeroSection;
    /// let aero: AeroSection = serde_json::from_str(r#"{"mach": 0.97, "reference_semichord": 0.3}"#).unwrap();
    /// let keys: Vec<String> = aero.warnings(false, Some(0.05)).into_iter().map(|w| w.key).collect();
    /// assert_eq!(keys, ["mach", "reference_semichord"]); // transonic; 6 × the half chord
    /// ```
    pub fn warnings(
        &self,
        fin_has_thickness_profile: bool,
        half_mean_aerodynamic_chord: Option<f64>,
    ) -> Vec<KeyProblem> {
        use crate::piston::{ACCURATE_MACH, DEFAULT_MIN_MACH};
        let mut warnings = Vec::new();
        let mut warn = |key: &str, value: String, why: String| {
            warnings.push(KeyProblem::new(SECTION, key, value, why));
        };
        if self.method() == crate::AeroMethod::PistonTheory {
            if self.piston_theory_min_mach < DEFAULT_MIN_MACH {
                warn(
                    "piston_theory_min_mach",
                    self.piston_theory_min_mach.to_string(),
                    format!(
                        "below {DEFAULT_MIN_MACH}: piston theory loses accuracy towards M = 1 (it neglects the flow's memory, which grows as M -> 1)"
                    ),
                );
            }
            if self.mach < ACCURATE_MACH && self.source == Source::Compute {
                warn(
                    "method",
                    "piston-theory".into(),
                    format!(
                        "at M = {} piston theory is inaccurate: it needs M² ≫ 1 (Ashley & Zartarian 1956); on the typical section of docs/validation.md its flutter speed is 35 % (ackeret) to 65 % (classical) above linear supersonic theory at M = 1.3, unconservative; use method = \"supersonic-lifting-surface\" below M = {ACCURATE_MACH} (or leave method out)",
                        self.mach
                    ),
                );
            }
            if self.order > 1 && !fin_has_thickness_profile {
                warn(
                    "order",
                    self.order.to_string(),
                    "the fin has no section profile ([fin] profile with thickness ratios), so the thickness terms of orders 2 and 3 vanish".into(),
                );
            }
        }
        if self.is_computed_doublet_lattice() && self.mach >= crate::method::TRANSONIC_START {
            warn(
                "mach",
                self.mach.to_string(),
                format!(
                    "transonic: the doublet lattice is linear subsonic theory, and from M = {} to 1.05 shocks and thickness govern the pressures (asefin's flight envelope marks this range not analysed); bring a transonic GAF table with source = \"file\" where it matters",
                    crate::method::TRANSONIC_START
                ),
            );
        }
        if let (Some(b), Some(half_mac)) = (self.reference_semichord, half_mean_aerodynamic_chord) {
            let ratio = b / half_mac;
            if !(0.5..=2.0).contains(&ratio) {
                warn(
                    "reference_semichord",
                    b.to_string(),
                    format!(
                        "{ratio:.2} times the half mean aerodynamic chord {half_mac:.4} m: reduced frequencies k = ωb/U and the RFA lag roots scale with it"
                    ),
                );
            }
        }
        warnings
    }
}

fn unset_mach() -> f64 {
    f64::NAN
}

fn default_chordwise_panels() -> usize {
    8
}
fn default_spanwise_panels() -> usize {
    10
}
/// Default reduced frequencies: dense at low k where the lag terms act, up to k = 2.
pub fn default_reduced_frequencies() -> Vec<f64> {
    vec![
        0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.4, 2.0,
    ]
}

fn root_reflection_default() -> bool {
    true
}

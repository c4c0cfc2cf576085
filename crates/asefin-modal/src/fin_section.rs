//! The model file's `[fin]`, `[shaft]` and `[modes]` sections: the trapezoidal planform and the
//! hinge axis, the hinge shaft ([`ShaftSection::shaft`] gives the structure's [`Shaft`]) and
//! the modal reduction; each checks its own values ([`FinSection::check`],
//! [`ShaftSection::check`]), a refusal a [`KeyProblem`] naming the key.
//!
//! ```
//! use asefin_modal::fin_section::ShaftSection;
//! let shaft = ShaftSection {
//!     torsional_stiffness: 187.7, bending_stiffness: None, translational_stiffness: None,
//!     inertia: 0.0, attachment_length: None,
//! };
//! assert!(shaft.check().is_ok());
//! assert_eq!(shaft.shaft().torsional_stiffness, 187.7);
//! let bad = ShaftSection { inertia: -1.0, ..shaft };
//! assert_eq!(bad.check().unwrap_err().key, "inertia");
//! ```

use crate::{Mesh, MeshSpec, ModalError, PointMass, RootAttachment, Shaft};
use asefin_core::{KeyProblem, Source, check};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Shortest and longest planform dimension accepted \[m\]: outside, a value is a unit error.
pub const MIN_LENGTH: f64 = 1e-3;
/// See [`MIN_LENGTH`].
pub const MAX_LENGTH: f64 = 1e3;

/// `section.key` holding `v` refused unless finite and > 0.
fn positive(section: &str, key: &str, v: f64) -> Result<(), KeyProblem> {
    check::positive(key, v)
        .map(|_| ())
        .map_err(|_| KeyProblem::new(section, key, v, "expected a positive finite number"))
}

/// `section.key` holding `v` refused unless finite and ≥ 0.
fn non_negative(section: &str, key: &str, v: f64) -> Result<(), KeyProblem> {
    check::non_negative(key, v)
        .map(|_| ())
        .map_err(|_| KeyProblem::new(section, key, v, "expected a non-negative finite number"))
}

/// `[fin]`: the trapezoidal planform and the hinge axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FinSection {
    /// Root chord c_r \[m\].
    pub root_chord: f64,
    /// Tip chord c_t \[m\].
    pub tip_chord: f64,
    /// Span from root to tip \[m\].
    pub span: f64,
    /// Leading-edge sweep angle \[deg\].
    pub le_sweep_deg: f64,
    /// Uniform plate thickness \[m\] (ignored when `thickness_per_element` is given; absent
    /// with a `profile` that gives the thickness); with `[[plies]]` absent or equal to the
    /// plies' total thickness.
    #[serde(default)]
    pub thickness: Option<f64>,
    /// Thickness of each element \[m\], in element-number order.
    #[serde(default)]
    pub thickness_per_element: Option<Vec<f64>>,
    /// Section profile (`{ kind = "double-wedge", thickness_ratio_root = 0.04,
    /// thickness_ratio_tip = 0.03 }`): the thickness over the planform, integrated over each
    /// element; absent = a flat plate of `thickness` ([`crate::profile`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<crate::SectionProfile>,
    /// Hinge-axis position x_h measured aft from the root leading edge \[m\]; within the root
    /// chord (0 ≤ x_h ≤ c_r) unless `allow_hinge_outside_root_chord` is set. Required with a
    /// `[shaft]` (the spindle axis); absent without one (a clamped root) it is the root's
    /// quarter chord, the reference point of the hinge moment and the CG lever.
    #[serde(default = "unset_hinge_x")]
    pub hinge_x: f64,
    /// Accept a hinge axis ahead of the root leading edge or behind the root trailing edge (a
    /// fin on an outrigger spindle); absent = false, such a hinge is refused as a likely typo.
    #[serde(default)]
    pub allow_hinge_outside_root_chord: bool,
}

impl FinSection {
    /// Mean aerodynamic chord of the trapezoid, c̄ = ⅔(c_r + c_t − c_r c_t/(c_r + c_t)) \[m\].
    pub fn mean_aerodynamic_chord(&self) -> f64 {
        let (cr, ct) = (self.root_chord, self.tip_chord);
        2.0 / 3.0 * (cr + ct - cr * ct / (cr + ct))
    }

    /// The fin's smallest dimension (root chord, tip chord, span) \[m\].
    pub fn shortest_dimension(&self) -> f64 {
        self.root_chord.min(self.tip_chord).min(self.span)
    }

    /// `profile`: its keys ([`crate::SectionProfile::validate`]) and no second thickness
    /// beside a profile that gives one.
    ///
    /// # Errors
    /// The bad key of `fin.profile` or the second thickness, with its value.
    pub fn check_profile(&self) -> Result<(), KeyProblem> {
        let f = self;
        let Some(profile) = &f.profile else {
            return Ok(());
        };
        profile.validate().map_err(|e| {
            let (field, value, expected) = match e {
                ModalError::InvalidParameter {
                    field,
                    value,
                    expected,
                } => (field, value.to_string(), format!("expected {expected}")),
                ModalError::MissingParameter { field, expected } => (
                    field,
                    "(absent)".to_string(),
                    format!("expected {expected}"),
                ),
                other => ("fin.profile.kind".into(), "?".into(), other.to_string()),
            };
            let (section, key) = field.rsplit_once('.').unwrap_or(("fin.profile", &field));
            KeyProblem::new(section, key, value, expected)
        })?;
        if profile.gives_thickness() {
            let kind = profile.kind.name();
            for (key, given) in [
                ("thickness", f.thickness.map(|t| t.to_string())),
                (
                    "thickness_per_element",
                    f.thickness_per_element
                        .as_ref()
                        .map(|ts| format!("[{} values]", ts.len())),
                ),
            ] {
                if let Some(value) = given {
                    return Err(KeyProblem::new(
                        "fin",
                        key,
                        value,
                        format!(
                            "fin.{key} and fin.profile (kind = \"{kind}\" with thickness ratios) both give the thickness: remove one of them"
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Checks the planform, the hinge axis and the plate thickness, for a mesh of
    /// `element_count` elements (the length of `thickness_per_element`).
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check(&self, element_count: usize) -> Result<(), KeyProblem> {
        let f = self;
        for (key, v) in [
            ("root_chord", f.root_chord),
            ("tip_chord", f.tip_chord),
            ("span", f.span),
        ] {
            positive("fin", key, v)?;
            if !(MIN_LENGTH..=MAX_LENGTH).contains(&v) {
                return Err(KeyProblem::new(
                    "fin",
                    key,
                    v,
                    format!(
                        "expected a length between {MIN_LENGTH} m and {MAX_LENGTH} m (lengths are in metres)"
                    ),
                ));
            }
        }
        if !(f.le_sweep_deg.is_finite() && f.le_sweep_deg.abs() < 80.0) {
            return Err(KeyProblem::new(
                "fin",
                "le_sweep_deg",
                f.le_sweep_deg,
                "expected |sweep| < 80 deg",
            ));
        }
        if !(f.hinge_x.is_finite()) {
            return Err(KeyProblem::new(
                "fin",
                "hinge_x",
                f.hinge_x,
                "expected a finite number",
            ));
        }
        if !f.allow_hinge_outside_root_chord && !(0.0..=f.root_chord).contains(&f.hinge_x) {
            return Err(KeyProblem::new(
                "fin",
                "hinge_x",
                f.hinge_x,
                format!(
                    "expected a hinge within the root chord, 0 <= hinge_x <= root_chord = {} m (x aft of the root leading edge; set allow_hinge_outside_root_chord = true for a hinge outside it)",
                    f.root_chord
                ),
            ));
        }
        let shortest = f.shortest_dimension();
        if let Some(t) = f.thickness {
            positive("fin", "thickness", t)?;
            if t > 0.5 * shortest {
                return Err(KeyProblem::new(
                    "fin",
                    "thickness",
                    t,
                    format!(
                        "expected a plate thinner than half the fin's smallest dimension ({shortest} m)"
                    ),
                ));
            }
        }
        if let Some(ts) = &f.thickness_per_element {
            let n = element_count;
            if ts.len() != n {
                return Err(KeyProblem::new(
                    "fin",
                    "thickness_per_element",
                    format!("[{} values]", ts.len()),
                    format!("expected one thickness per element ({n})"),
                ));
            }
            if let Some(bad) = ts.iter().find(|t| !(t.is_finite() && **t > 0.0)) {
                return Err(KeyProblem::new(
                    "fin",
                    "thickness_per_element",
                    bad,
                    "expected positive thicknesses",
                ));
            }
        }
        Ok(())
    }
}

/// Where the elements of `[fin] thickness_per_element` stand, for
/// [`FinSection::thin_plate_warning`].
#[derive(Debug, Clone, Copy)]
pub enum ElementLayout<'a> {
    /// The structured `[mesh]`: spanwise strips of `chordwise` elements, root to tip.
    Structured(MeshSpec),
    /// A general mesh (a Nastran deck's), its elements named by their card and `ids`
    /// (index = element index).
    General {
        /// The mesh.
        mesh: &'a Mesh,
        /// The deck's id of each element.
        ids: &'a [i64],
    },
}

impl FinSection {
    /// The thin-plate check, station by station: each thickness the section gives (uniform at
    /// the tip, of the profile at root and tip, of the laminate's `laminate_thickness` \[m\],
    /// per element where `layout` puts it) against the local chord or the span, whichever is
    /// shorter; the station of the largest ratio above 1/10 as a [`KeyProblem`] under the key
    /// the user wrote (a warning: plate theory assumes a thin fin).
    ///
    /// ```
    /// use asefin_modal::fin_section::{ElementLayout, FinSection};
    /// let fin = FinSection {
    ///     root_chord: 0.2, tip_chord: 0.1, span: 0.15, le_sweep_deg: 30.0, thickness: Some(0.012),
    ///     thickness_per_element: None, profile: None, hinge_x: 0.08,
    ///     allow_hinge_outside_root_chord: false,
    /// };
    /// let layout = ElementLayout::Structured(asefin_modal::MeshSpec::default());
    /// // 12 mm against the 0.1 m tip chord.
    /// assert_eq!(fin.thin_plate_warning(layout, None).unwrap().key, "thickness");
    /// let thin = FinSection { thickness: Some(0.006), ..fin };
    /// assert!(thin.thin_plate_warning(layout, None).is_none());
    /// ```
    pub fn thin_plate_warning(
        &self,
        layout: ElementLayout<'_>,
        laminate_thickness: Option<f64>,
    ) -> Option<KeyProblem> {
        let f = self;
        let (root, tip) = (f.root_chord.min(f.span), f.tip_chord.min(f.span));
        // (key, where, thickness [m], the dimension it is judged against [m])
        let mut stations: Vec<(&str, String, f64, f64)> = Vec::new();
        if let Some(p) = &f.profile
            && (p.thickness_ratio_root.is_some() || p.thickness_ratio_tip.is_some())
        {
            let (r, t) = (
                p.thickness_ratio_root.unwrap_or(0.0),
                p.thickness_ratio_tip.unwrap_or(0.0),
            );
            stations.push(("profile", "at the root".into(), f.root_chord * r, root));
            stations.push(("profile", "at the tip".into(), f.tip_chord * t, tip));
        }
        if let Some(t) = f.thickness {
            stations.push(("thickness", "at the tip".into(), t, tip));
        }
        if let Some(t) = laminate_thickness {
            stations.push(("plies", "at the tip".into(), t, tip));
        }
        if let Some(ts) = &f.thickness_per_element {
            let chord_at = |eta: f64| f.root_chord + eta * (f.tip_chord - f.root_chord);
            match layout {
                ElementLayout::General { mesh, ids } => {
                    // Each element at its centroid's spanwise station.
                    let grids = mesh.grids();
                    let y0 = mesh.root_grids().first().map_or(0.0, |&g| grids[g][1]);
                    for (e, &t) in ts.iter().enumerate().take(mesh.element_count()) {
                        let corners = mesh.corners(e);
                        let y = corners.iter().map(|&g| grids[g][1]).sum::<f64>()
                            / corners.len().max(1) as f64;
                        let eta = ((y - y0) / f.span).clamp(0.0, 1.0);
                        let name = match ids.get(e) {
                            Some(id) if mesh.is_triangle(e) => format!("in CTRIA3 {id}"),
                            Some(id) => format!("in CQUAD4 {id}"),
                            None => format!("in element {} of the deck", e + 1),
                        };
                        stations.push((
                            "thickness_per_element",
                            name,
                            t,
                            chord_at(eta).min(f.span),
                        ));
                    }
                }
                ElementLayout::Structured(spec) => {
                    // Elements run root to tip in spanwise strips of `chordwise` elements.
                    let per_strip = spec.chordwise.max(1);
                    let strips = spec.spanwise.max(1);
                    for (strip, row) in ts.chunks(per_strip).enumerate() {
                        let eta = (strip as f64 + 0.5) / strips as f64;
                        let thickest = row.iter().copied().fold(0.0, f64::max);
                        stations.push((
                            "thickness_per_element",
                            "in its thickest strip".into(),
                            thickest,
                            chord_at(eta).min(f.span),
                        ));
                    }
                }
            }
        }
        let (key, where_, t, dimension) = stations
            .into_iter()
            .filter(|(_, _, t, d)| *t > 0.1 * d)
            .max_by(|a, b| (a.2 / a.3).total_cmp(&(b.2 / b.3)))?;
        Some(KeyProblem::new(
            "fin",
            key,
            t,
            format!(
                "{t} m thick {where_}, more than a tenth of the local chord or the span there ({dimension} m): plate theory assumes a thin fin"
            ),
        ))
    }
}

/// `[shaft]`: the hinge shaft between the transmission output (clamped for the elastic modes)
/// and the fin root. Absent: the root edge is clamped.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSection {
    /// Torsional stiffness about the hinge axis K_θ [N·m/rad].
    pub torsional_stiffness: f64,
    /// Bending stiffness of the shaft about the streamwise (x) axis [N·m/rad]; absent = rigid.
    #[serde(default)]
    pub bending_stiffness: Option<f64>,
    /// Translational stiffness of the shaft top in z [N/m]; absent = rigid.
    #[serde(default)]
    pub translational_stiffness: Option<f64>,
    /// Mass moment of inertia of the shaft about the hinge axis [kg·m²].
    #[serde(default)]
    pub inertia: f64,
    /// Chordwise length of the root tied rigidly to the shaft, centred on the hinge \[m\];
    /// absent = the whole root chord.
    #[serde(default)]
    pub attachment_length: Option<f64>,
}

impl ShaftSection {
    /// Checks the shaft: positive stiffnesses and attachment length, non-negative inertia.
    ///
    /// # Errors
    /// The first bad key, with its value and what is expected.
    pub fn check(&self) -> Result<(), KeyProblem> {
        positive("shaft", "torsional_stiffness", self.torsional_stiffness)?;
        if let Some(b) = self.bending_stiffness {
            positive("shaft", "bending_stiffness", b)?;
        }
        if let Some(k) = self.translational_stiffness {
            positive("shaft", "translational_stiffness", k)?;
        }
        non_negative("shaft", "inertia", self.inertia)?;
        if let Some(a) = self.attachment_length {
            positive("shaft", "attachment_length", a)?;
        }
        Ok(())
    }

    /// The shaft of asefin-modal's structure (the attachment length as its root attachment).
    pub fn shaft(&self) -> Shaft {
        Shaft {
            torsional_stiffness: self.torsional_stiffness,
            bending_stiffness: self.bending_stiffness,
            translational_stiffness: self.translational_stiffness,
            inertia: self.inertia,
            attachment: match self.attachment_length {
                Some(length) => RootAttachment::AroundHinge { length },
                None => RootAttachment::WholeRootChord,
            },
        }
    }
}

/// `[modes]`: the modal reduction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModesSection {
    /// Number of elastic modes kept (the rigid hinge mode comes in addition); absent = 5 for
    /// computed modes, all the file's modes for an imported modal model (given, it must equal
    /// the file's count).
    #[serde(default)]
    pub count: Option<usize>,
    /// Modal damping ratio ζ of every elastic mode [-].
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// `compute` (finite elements, default), `file` (modal JSON at `path`), `op4` (the
    /// generalized matrices `mass`, `stiffness`, `damping` of the OP4 file at `path`) or `f06`
    /// (the diagonal generalized masses and stiffnesses of the f06 listing at `path`).
    #[serde(default)]
    pub source: Source,
    /// Modal JSON, OP4 or f06 file, relative to the model file.
    #[serde(default)]
    pub path: Option<PathBuf>,
    /// `source = "op4"`: name of the generalized mass matrix M [kg·m² per modal unit², the
    /// file's units] in the OP4 file (e.g. `"MHH"`), real, symmetric positive definite, n × n.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<String>,
    /// `source = "op4"`: name of the generalized stiffness matrix K (e.g. `"KHH"`), real,
    /// symmetric, n × n; a zero diagonal entry is a rigid-body mode (ω = 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stiffness: Option<String>,
    /// `source = "op4"`: name of the generalized damping matrix B (e.g. `"BHH"`); absent: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<String>,
    /// `source = "op4"` or `"f06"`: the 1-based mode (column of the matrices) that is the rigid
    /// hinge rotation ζ_c \[rad\], whose stiffness and damping rows must be zero; absent = a
    /// pure flutter model (no hinge mode, no actuator).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_mode: Option<usize>,
    /// `source = "f06"`: the REAL EIGENVALUES table whose qualifier contains this text (default
    /// `"ACTUAL MODES USED"`, residual vectors included; `""` = the last table).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f06_table: Option<String>,
}

impl ModesSection {
    /// `damping_ratio` in [0, 1).
    ///
    /// # Errors
    /// Any other value.
    pub fn check_damping_ratio(&self) -> Result<(), KeyProblem> {
        let z = self.damping_ratio;
        if !(z.is_finite() && (0.0..1.0).contains(&z)) {
            return Err(KeyProblem::new(
                "modes",
                "damping_ratio",
                z,
                "expected 0 <= damping_ratio < 1",
            ));
        }
        Ok(())
    }

    /// Default number of elastic modes computed when `count` is absent.
    pub const DEFAULT_COUNT: usize = 5;

    /// The number of elastic modes to compute: `count`, or [`ModesSection::DEFAULT_COUNT`].
    pub fn computed_count(&self) -> usize {
        self.count.unwrap_or(Self::DEFAULT_COUNT)
    }
}

/// The absent `hinge_x` (NaN, replaced when the file is read).
fn unset_hinge_x() -> f64 {
    f64::NAN
}

fn default_damping_ratio() -> f64 {
    0.02
}

/// `[mesh]`: at least one element along the chord and the span.
///
/// # Errors
/// `mesh.chordwise` or `mesh.spanwise` = 0.
pub fn check_mesh(mesh: &MeshSpec) -> Result<(), KeyProblem> {
    for (key, n) in [("chordwise", mesh.chordwise), ("spanwise", mesh.spanwise)] {
        if n == 0 {
            return Err(KeyProblem::new(
                "mesh",
                key,
                0,
                "expected at least one element",
            ));
        }
    }
    Ok(())
}

/// `[[point_masses]]`: each entry's mass and inertias ([`PointMass::validate`]; a pure rotary
/// inertia may have mass = 0).
///
/// # Errors
/// The bad key of the entry, `point_masses[i].mass`, `.ixx` or `.iyy`.
pub fn check_point_masses(masses: &[PointMass]) -> Result<(), KeyProblem> {
    for (i, pm) in masses.iter().enumerate() {
        pm.validate(i).map_err(|e| match e {
            ModalError::InvalidParameter {
                field,
                value,
                expected,
            } => {
                let (section, key) = field.rsplit_once('.').unwrap_or(("point_masses", &field));
                KeyProblem::new(section, key, value, format!("expected {expected}"))
            }
            other => KeyProblem::new(
                &format!("point_masses[{i}]"),
                "mass",
                "?",
                other.to_string(),
            ),
        })?;
    }
    Ok(())
}

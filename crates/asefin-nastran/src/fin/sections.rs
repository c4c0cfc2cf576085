//! The model file's `[structure]` section: a fin whose structure (and, by default,
//! aerodynamics and flutter conditions) come from a Nastran deck, read here into asefin's fin
//! ([`FinDeck`], or [`ExternalModesFin`] on Nastran's own modes) and into the sections the
//! deck gives, as their owners' types ([`DeckSections`]: asefin-modal's `[fin]`, `[material]`,
//! `[laminae]`, `[[plies]]`, `[shaft]`, and the `[modes]` and `[aero]` keys the model file may
//! override; the deck's mesh is its own, [`FinDeck::mesh`], not a `[mesh]`). Each refusal is a
//! [`KeyProblem`] naming the `[structure]` key.
//!
//! ```toml
//! [structure]
//! source = "nastran"
//! bdf = "fin.bdf"          # relative to the model file
//! hinge_spring = 300       # CELAS1/CELAS2/CBUSH between shaft top and transmission output
//! shaft_inertia = 1.0e-5   # kg.m2 (optional; a deck's shaft is massless)
//! ```
//!
//! `[modes]` takes `count` from EIGRL/EIGR and `damping_ratio` from PARAM,G (ζ = G/2), and
//! `[aero]` the Mach number (the first FLUTTER condition's, else the first MKAERO's), the box
//! counts (CAERO1), the reduced frequencies (MKAERO, at that Mach), the mirror (SYMXZ) and the
//! reference semichord (REFC/2). A deck without hinge (no `hinge_spring`, no `hinge_grid`) is a
//! pure flutter model: the root is clamped, and the hinge coordinate, held by every flutter
//! analysis, is a placeholder.

use super::{DeckAero, DeckOptions, ExternalModesFin, FinDeck, FlutterCondition, HingeDof};
use crate::NastranError;
use asefin_core::KeyProblem;
use asefin_modal::fin_section::{FinSection, ShaftSection};
use asefin_modal::material_section::MaterialSection;
use asefin_modal::{Lamina, Ply};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Where the structure comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StructureSource {
    /// A Nastran bulk-data deck (`bdf`).
    Nastran,
}

/// `[structure]`: the Nastran deck of the fin and where its actuator acts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StructureSection {
    /// `"nastran"`.
    pub source: StructureSource,
    /// The deck, relative to the model file.
    pub bdf: PathBuf,
    /// Element id of the hinge spring (CELAS1, CELAS2 or CBUSH) between the shaft top (the
    /// RBE2 tying the root) and the transmission output.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_spring: Option<i64>,
    /// Grid id of the transmission output the root is tied to directly (no shaft).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_grid: Option<i64>,
    /// Take the consistent plate mass for a deck without PARAM,COUPMASS,1 (which asks for
    /// Nastran's lumped mass, translational only, asefin's default for such a deck) [-].
    #[serde(default)]
    pub consistent_mass: bool,
    /// Shaft inertia J_s about the hinge axis [kg·m²], for a deck whose shaft carries no mass
    /// (a deck's CMASS2 rod masses on the shaft give it: then it is refused).
    #[serde(default)]
    pub shaft_inertia: f64,
    /// Nastran's own normal modes (a SOL 103 punch or f06 file, relative to the model file) of
    /// the structure with its hinge free, in place of asefin's assembly: the deck is then read
    /// for its grids, panel, spline and flutter cards only, and `hinge_grid` with
    /// `hinge_component` name the hinge.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes: Option<PathBuf>,
    /// With `modes`: the component of `hinge_grid` that is the hinge rotation: 5, about y
    /// (asefin's hinge axis).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_component: Option<u8>,
    /// With `modes`: the grid at the fin root (the shaft top), whose rotation of the same
    /// component is the fin-root angle (default: the hinge grid's, a rigid shaft).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fin_root_grid: Option<i64>,
}

impl StructureSection {
    /// Checks the section's own values (`shaft_inertia` ≥ 0).
    ///
    /// # Errors
    /// The bad key, with its value and what is expected.
    pub fn check(&self) -> Result<(), KeyProblem> {
        if !self.shaft_inertia.is_finite() || self.shaft_inertia < 0.0 {
            return Err(KeyProblem::new(
                "structure",
                "shaft_inertia",
                self.shaft_inertia,
                "expected a finite inertia >= 0 [kg.m2]",
            ));
        }
        Ok(())
    }

    /// asefin's plate fin of the deck `bdf` (the section's `bdf`, resolved), its hinge as the
    /// section names it.
    ///
    /// # Errors
    /// The deck's error, named at the option it contradicts (`hinge_spring`, `hinge_grid`,
    /// `shaft_inertia`) or at `hinge_spring` when it is about the spring's card, else at `bdf`.
    pub fn read_plate(&self, bdf: &Path) -> Result<FinDeck, KeyProblem> {
        let options = DeckOptions {
            hinge_spring: self.hinge_spring,
            hinge_grid: self.hinge_grid,
            consistent_mass: self.consistent_mass,
            shaft_inertia: self.shaft_inertia,
        };
        FinDeck::read(bdf, &options).map_err(|e| {
            // An option the deck contradicts, or an error about the named spring's card, is
            // about that key; the rest about the deck.
            let spring = self.hinge_spring.map(|id| id.to_string());
            let key = match &e {
                NastranError::Option { key, .. } => *key,
                NastranError::Card { card, .. } => {
                    let mut words = card.split_whitespace();
                    let (name, id) = (words.next().unwrap_or(""), words.next());
                    let about_spring = ["CELAS1", "CELAS2", "CBUSH"].contains(&name)
                        && id.is_some()
                        && id == spring.as_deref();
                    if about_spring { "hinge_spring" } else { "bdf" }
                }
                _ => "bdf",
            };
            let value = match key {
                "hinge_spring" => spring.unwrap_or_default(),
                "hinge_grid" => self.hinge_grid.map(|g| g.to_string()).unwrap_or_default(),
                "shaft_inertia" => self.shaft_inertia.to_string(),
                _ => self.bdf.display().to_string(),
            };
            KeyProblem::new("structure", key, value, format!("the deck: {e}"))
        })
    }

    /// The keys `[structure] modes` needs and refuses: `hinge_grid` and `hinge_component`, no
    /// `shaft_inertia`, `consistent_mass` or `hinge_spring` (Nastran's modes hold them).
    ///
    /// # Errors
    /// The missing or refused key.
    pub fn check_modes_keys(&self) -> Result<(HingeDof, Option<HingeDof>), KeyProblem> {
        let (Some(grid), Some(component)) = (self.hinge_grid, self.hinge_component) else {
            return Err(KeyProblem::new(
                "structure",
                if self.hinge_grid.is_none() {
                    "hinge_grid"
                } else {
                    "hinge_component"
                },
                "(absent)",
                "with [structure] modes, expected hinge_grid and hinge_component: the transmission output grid and its rotation about y (component 5)",
            ));
        };
        if self.shaft_inertia != 0.0 || self.consistent_mass {
            return Err(KeyProblem::new(
                "structure",
                if self.consistent_mass {
                    "consistent_mass"
                } else {
                    "shaft_inertia"
                },
                if self.consistent_mass {
                    "true".to_string()
                } else {
                    self.shaft_inertia.to_string()
                },
                "with [structure] modes the masses are in Nastran's modes: remove the key",
            ));
        }
        if self.hinge_spring.is_some() {
            return Err(KeyProblem::new(
                "structure",
                "hinge_spring",
                self.hinge_spring.unwrap_or_default(),
                "with [structure] modes the spring is in Nastran's modes: name the hinge by hinge_grid and hinge_component",
            ));
        }
        let hinge = HingeDof { grid, component };
        let root = self.fin_root_grid.map(|grid| HingeDof { grid, component });
        Ok((hinge, root))
    }

    /// The fin on Nastran's modes: the deck `bdf`'s panel and flutter cards, the modes file
    /// `file` (`path` as the model file writes it), the hinge of [`Self::check_modes_keys`].
    ///
    /// # Errors
    /// The reader's error, named at `modes` when it is about the modes file, else at `bdf`.
    pub fn read_modes(
        &self,
        bdf: &Path,
        file: &Path,
        path: &Path,
        (hinge, root): (HingeDof, Option<HingeDof>),
    ) -> Result<ExternalModesFin, KeyProblem> {
        ExternalModesFin::read(bdf, file, hinge, root).map_err(|e| {
            let about_modes = match &e {
                NastranError::Modes { .. } | NastranError::F06 { .. } => true,
                NastranError::Io { path: p, .. } => p == file,
                _ => false,
            };
            let (key, value) = if about_modes {
                ("modes", path.display().to_string())
            } else {
                ("bdf", self.bdf.display().to_string())
            };
            KeyProblem::new("structure", key, value, e.to_string())
        })
    }
}

/// The sections a deck gives and a model file with `[structure]` must not.
pub const DECK_SECTIONS: &[&str] = &[
    "fin",
    "material",
    "laminae",
    "plies",
    "shaft",
    "mesh",
    "point_masses",
];

/// The sections a deck gives, typed: the fin's in full, the `[modes]` and `[aero]` keys as
/// defaults of the model file's (module docs).
#[derive(Debug, Clone)]
pub struct DeckSections {
    /// `[fin]`: the planform (the panel's, else the mesh outline) and the deck's hinge.
    pub fin: FinSection,
    /// `[material]` of an isotropic plate.
    pub material: Option<MaterialSection>,
    /// `[laminae]` of a laminate.
    pub laminae: BTreeMap<String, Lamina>,
    /// `[[plies]]` of a laminate.
    pub plies: Vec<Ply>,
    /// `[shaft]`: the hinge spring's shaft.
    pub shaft: Option<ShaftSection>,
    /// EIGRL/EIGR's count.
    pub mode_count: Option<usize>,
    /// PARAM,G or TABDMP1's ratio.
    pub damping_ratio: Option<f64>,
    /// The modes file of `[structure] modes`: `[modes]` imports it.
    pub modes_file: Option<PathBuf>,
    /// The `[aero]` keys of the deck's panel.
    pub aero: Option<DeckAeroKeys>,
}

/// The `[aero]` keys a deck's panel gives: its box counts, mirror, Mach number, reduced
/// frequencies and reference semichord.
#[derive(Debug, Clone)]
pub struct DeckAeroKeys {
    /// Boxes along the chord (CAERO1 NCHORD).
    pub chordwise_panels: usize,
    /// Boxes along the span (CAERO1 NSPAN).
    pub spanwise_panels: usize,
    /// Mirror image in the root plane (AERO SYMXZ).
    pub root_reflection: bool,
    /// Mach number [-]: the first FLUTTER condition's, else the first MKAERO's.
    pub mach: Option<f64>,
    /// Reduced frequencies [-] at that Mach, with k = 0.
    pub reduced_frequencies: Option<Vec<f64>>,
    /// Reference semichord REFC/2 \[m\].
    pub reference_semichord: Option<f64>,
}

impl DeckSections {
    /// The sections the deck of asefin's plate fin gives.
    pub fn of_plate(deck: &FinDeck) -> Self {
        plate_sections(deck)
    }

    /// The sections the fin on Nastran's modes gives (`modes`: the modes file as the model file
    /// writes it, which `[modes]` then imports).
    pub fn of_external_modes(fin: &ExternalModesFin, modes: &Path) -> Self {
        let a = &fin.aero;
        DeckSections {
            fin: fin_section(
                [a.root_chord, a.tip_chord, a.span],
                a.le_sweep_deg,
                fin.modal.hinge_x,
            ),
            material: None,
            laminae: Default::default(),
            plies: Vec::new(),
            shaft: None,
            mode_count: None,
            // The deck's damping ratio is the default; the model file's overrides it.
            damping_ratio: fin.damping_ratio,
            modes_file: Some(modes.to_path_buf()),
            aero: Some(aero_keys(a, &fin.flutter)),
        }
    }
}

/// The `[fin]` of a deck's planform and hinge (any hinge position: the deck's).
fn fin_section(planform: [f64; 3], le_sweep_deg: f64, hinge_x: f64) -> FinSection {
    FinSection {
        root_chord: planform[0],
        tip_chord: planform[1],
        span: planform[2],
        le_sweep_deg,
        thickness: None,
        thickness_per_element: None,
        profile: None,
        hinge_x,
        allow_hinge_outside_root_chord: true,
    }
}

/// The sections the deck of asefin's plate fin gives.
fn plate_sections(deck: &FinDeck) -> DeckSections {
    use asefin_modal::{PlateLaw, Thickness};
    let grids = deck.mesh.grids();
    let (planform, sweep) = match &deck.aero {
        Some(a) => ([a.root_chord, a.tip_chord, a.span], a.le_sweep_deg),
        None => outline(grids, deck.mesh.root_grids()),
    };
    let mut fin = fin_section(planform, sweep, deck.hinge_x);
    match &deck.thickness {
        Thickness::Uniform(h) => fin.thickness = Some(*h),
        Thickness::PerElement(v) => fin.thickness_per_element = Some(v.clone()),
        Thickness::Profile(_) => {}
    }
    let (material, laminae, plies) = match &deck.plate {
        PlateLaw::Isotropic(m) => (
            Some(MaterialSection::from(*m)),
            Default::default(),
            Vec::new(),
        ),
        PlateLaw::Laminate(l) => (None, l.laminae().clone(), l.plies().to_vec()),
        PlateLaw::Orthotropic { .. } => (None, Default::default(), Vec::new()),
    };
    let shaft = deck.shaft.as_ref().map(|s| ShaftSection {
        torsional_stiffness: s.torsional_stiffness,
        bending_stiffness: s.bending_stiffness,
        translational_stiffness: s.translational_stiffness,
        inertia: s.inertia,
        attachment_length: None,
    });
    DeckSections {
        fin,
        material,
        laminae,
        plies,
        shaft,
        mode_count: deck.mode_count,
        damping_ratio: deck.damping_ratio,
        modes_file: None,
        aero: deck.aero.as_ref().map(|a| aero_keys(a, &deck.flutter)),
    }
}

/// The `[aero]` keys a deck's panel gives: box counts, mirror, Mach (the first FLUTTER
/// condition's, else the first MKAERO's), its reduced frequencies (with k = 0) and the reference
/// semichord.
fn aero_keys(a: &DeckAero, flutter: &[FlutterCondition]) -> DeckAeroKeys {
    let mach = flutter
        .first()
        .map(|c| c.mach)
        .or(a.mkaero.first().map(|p| p.0));
    let reduced_frequencies = mach.map(|m| {
        let mut k = a.reduced_frequencies_at(m);
        // Nastran decks tabulate k > 0 only (MKAERO1 lists start at 0.001 or so); asefin
        // computes the GAF itself, so it adds the steady case k = 0, which the RFA's
        // default exact_at_zero fits exactly (the static hinge moment is exact).
        if k.first().is_some_and(|&k0| k0 > 0.0) {
            k.insert(0, 0.0);
        }
        k
    });
    DeckAeroKeys {
        chordwise_panels: a.chordwise,
        spanwise_panels: a.spanwise,
        root_reflection: a.root_reflection,
        mach,
        reduced_frequencies: reduced_frequencies.filter(|k| !k.is_empty()),
        reference_semichord: a.reference_semichord,
    }
}

/// ([root chord, tip chord, span], leading-edge sweep in degrees) of a mesh without
/// aerodynamic panels: the x extent of the root grids and of the outermost grids.
fn outline(grids: &[[f64; 3]], root: &[usize]) -> ([f64; 3], f64) {
    let y0 = root.first().map_or(0.0, |&g| grids[g][1]);
    let y1 = grids.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
    let extent = |at: f64| {
        let xs = grids
            .iter()
            .filter(|p| (p[1] - at).abs() <= 1e-9 * (1.0 + at.abs()))
            .map(|p| p[0]);
        xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        })
    };
    let (r0, r1) = extent(y0);
    let (t0, t1) = extent(y1);
    let span = y1 - y0;
    let sweep = ((t0 - r0) / span).atan().to_degrees();
    ([r1 - r0, t1 - t0, span], sweep)
}

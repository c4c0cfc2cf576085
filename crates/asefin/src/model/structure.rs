//! `[structure]`: a fin whose structure (and, by default, aerodynamics and flutter conditions)
//! come from a Nastran deck (asefin-nastran's [`FinDeck`]).
//!
//! ```toml
//! [structure]
//! source = "nastran"
//! bdf = "fin.bdf"          # relative to the model file
//! hinge_spring = 300       # CELAS1/CELAS2/CBUSH between shaft top and transmission output
//! shaft_inertia = 1.0e-5   # kg.m2 (optional; a deck's shaft is massless)
//! ```
//!
//! The deck's sections replace `[fin]`, `[material]`, `[laminae]`, `[[plies]]`, `[shaft]`,
//! `[mesh]` and `[[point_masses]]` (a model file giving one of them is refused); `[modes]`
//! takes `count` from EIGRL/EIGR and `damping_ratio` from PARAM,G (ζ = G/2), and `[aero]` takes
//! the Mach number (the first FLUTTER condition's, else the first MKAERO's), the box counts
//! (CAERO1), the reduced frequencies (MKAERO, at that Mach), the mirror (SYMXZ) and the
//! reference semichord (REFC/2): a key the model file gives overrides the deck's. A deck
//! without hinge (no `hinge_spring`, no `hinge_grid`) is a pure flutter model: the root is
//! clamped, and the hinge coordinate, held by every flutter analysis, is a placeholder.

use super::{ModelError, TomlSource};
use asefin_nastran::fin::{
    DeckAero, DeckOptions, ExternalModesFin, FinDeck, FlutterCondition, HingeDof,
};
use serde::{Deserialize, Serialize};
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
    /// Shaft inertia J_s about the hinge axis [kg·m²] (a deck's shaft is massless).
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

/// What a `[structure]` deck gives: asefin's own assembly of the plate fin, or a fin on
/// Nastran's modes.
#[derive(Debug, Clone)]
pub(super) enum MergedDeck {
    /// The plate fin assembled by asefin.
    Plate(std::sync::Arc<FinDeck>),
    /// The fin on Nastran's modes (`[structure] modes`).
    Modes(std::sync::Arc<ExternalModesFin>),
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
pub(super) struct DeckSections {
    fin: super::FinSection,
    material: Option<super::MaterialSection>,
    laminae: std::collections::BTreeMap<String, asefin_modal::Lamina>,
    plies: Vec<asefin_modal::Ply>,
    shaft: Option<super::ShaftSection>,
    mesh: super::MeshSection,
    /// EIGRL/EIGR's count.
    mode_count: Option<usize>,
    /// PARAM,G or TABDMP1's ratio.
    damping_ratio: Option<f64>,
    /// The modes file of `[structure] modes`: `[modes]` imports it.
    modes_file: Option<PathBuf>,
    aero: Option<DeckAeroKeys>,
}

/// The `[aero]` keys a deck's panel gives (see [`aero_keys`]).
#[derive(Debug, Clone)]
struct DeckAeroKeys {
    chordwise_panels: usize,
    spanwise_panels: usize,
    root_reflection: bool,
    mach: Option<f64>,
    reduced_frequencies: Option<Vec<f64>>,
    reference_semichord: Option<f64>,
}

/// Reads the deck of `table`'s `[structure]` (relative to `base_dir`): what asefin models of
/// it, and the sections it gives (module docs).
pub(super) fn read_deck(
    table: &toml::Table,
    source: &TomlSource,
    base_dir: &Path,
) -> Result<(MergedDeck, DeckSections), ModelError> {
    let section: StructureSection = table
        .get("structure")
        .cloned()
        .map(toml::Value::try_into)
        .transpose()
        .map_err(|e| source.syntax(&e))?
        .ok_or_else(|| source.invalid("structure", "source", "(absent)", "expected \"nastran\""))?;
    for s in DECK_SECTIONS {
        if table.contains_key(*s) {
            return Err(source.invalid(
                s,
                "",
                format!("[{s}]"),
                "this section comes from the deck of [structure] bdf: remove it",
            ));
        }
    }
    if !section.shaft_inertia.is_finite() || section.shaft_inertia < 0.0 {
        return Err(source.invalid(
            "structure",
            "shaft_inertia",
            section.shaft_inertia,
            "expected a finite inertia >= 0 [kg.m2]",
        ));
    }
    let path = if section.bdf.is_absolute() {
        section.bdf.clone()
    } else {
        base_dir.join(&section.bdf)
    };
    if let Some(modes) = &section.modes {
        return read_modes(table, source, base_dir, &section, &path, modes)
            .map(|(m, sections)| (MergedDeck::Modes(std::sync::Arc::new(m)), sections));
    }
    let options = DeckOptions {
        hinge_spring: section.hinge_spring,
        hinge_grid: section.hinge_grid,
        consistent_mass: section.consistent_mass,
        shaft_inertia: section.shaft_inertia,
    };
    let deck = FinDeck::read(&path, &options).map_err(|e| {
        // An error about the named spring (or the hinge choice) is about that key.
        let spring = section.hinge_spring.map(|id| id.to_string());
        let about_spring = match &e {
            asefin_nastran::NastranError::Card { card, .. } => {
                let mut words = card.split_whitespace();
                let (name, id) = (words.next().unwrap_or(""), words.next());
                card == "hinge"
                    || name == "hinge_spring"
                    || (["CELAS1", "CELAS2", "CBUSH"].contains(&name)
                        && id.is_some()
                        && id == spring.as_deref())
            }
            _ => false,
        };
        let (key, value) = match (&spring, about_spring) {
            (Some(id), true) => ("hinge_spring", id.clone()),
            _ => ("bdf", section.bdf.display().to_string()),
        };
        source.invalid("structure", key, value, &format!("the deck: {e}"))
    })?;
    let sections = deck_sections(&deck);
    Ok((MergedDeck::Plate(std::sync::Arc::new(deck)), sections))
}

impl DeckSections {
    /// Sets the model's sections to the deck's; a `[modes]` or `[aero]` key the model file
    /// gives (in `table`, the file as parsed) overrides the deck's.
    pub(super) fn apply(self, model: &mut super::ModelFile, table: &toml::Table) {
        let given = |section: &str, key: &str| {
            table
                .get(section)
                .and_then(toml::Value::as_table)
                .is_some_and(|t| t.contains_key(key))
        };
        model.fin = self.fin;
        model.material = self.material;
        model.laminae = self.laminae;
        model.plies = self.plies;
        model.shaft = self.shaft;
        model.mesh = self.mesh;
        let modes = &mut model.modes;
        if !given("modes", "count") && self.mode_count.is_some() {
            modes.count = self.mode_count;
        }
        if let (false, Some(z)) = (given("modes", "damping_ratio"), self.damping_ratio) {
            modes.damping_ratio = z;
        }
        if let Some(path) = self.modes_file {
            modes.source = super::Source::File;
            modes.path = Some(path);
        }
        let (Some(keys), Some(aero)) = (self.aero, model.aero.as_mut()) else {
            return;
        };
        if !given("aero", "chordwise_panels") {
            aero.chordwise_panels = keys.chordwise_panels;
        }
        if !given("aero", "spanwise_panels") {
            aero.spanwise_panels = keys.spanwise_panels;
        }
        if !given("aero", "root_reflection") {
            aero.root_reflection = keys.root_reflection;
        }
        if let (false, Some(m)) = (given("aero", "mach"), keys.mach) {
            aero.mach = m;
        }
        if let (false, Some(k)) = (
            given("aero", "reduced_frequencies"),
            keys.reduced_frequencies,
        ) {
            aero.reduced_frequencies = k;
        }
        if let (false, Some(b)) = (
            given("aero", "reference_semichord"),
            keys.reference_semichord,
        ) {
            aero.reference_semichord = Some(b);
        }
    }

    /// Whether the deck gives `[aero]` keys (a panel): the model then has an `[aero]`.
    pub(super) fn has_aero(&self) -> bool {
        self.aero.is_some()
    }
}

/// The `[structure] modes` branch of [`read_deck`]: the deck's panel and flutter cards, the
/// file's modes with the hinge of `hinge_grid` and `hinge_component`; `[modes]` becomes an
/// imported modal model (`source = "file"`, its path the modes file).
fn read_modes(
    table: &toml::Table,
    source: &TomlSource,
    base_dir: &Path,
    section: &StructureSection,
    bdf: &Path,
    modes: &Path,
) -> Result<(ExternalModesFin, DeckSections), ModelError> {
    let (Some(grid), Some(component)) = (section.hinge_grid, section.hinge_component) else {
        return Err(source.invalid(
            "structure",
            if section.hinge_grid.is_none() { "hinge_grid" } else { "hinge_component" },
            "(absent)",
            "with [structure] modes, expected hinge_grid and hinge_component: the transmission output grid and its rotation about y (component 5)",
        ));
    };
    if section.shaft_inertia != 0.0 || section.consistent_mass {
        return Err(source.invalid(
            "structure",
            if section.consistent_mass {
                "consistent_mass"
            } else {
                "shaft_inertia"
            },
            if section.consistent_mass {
                "true".to_string()
            } else {
                section.shaft_inertia.to_string()
            },
            "with [structure] modes the masses are in Nastran's modes: remove the key",
        ));
    }
    if section.hinge_spring.is_some() {
        return Err(source.invalid(
            "structure",
            "hinge_spring",
            section.hinge_spring.unwrap_or_default(),
            "with [structure] modes the spring is in Nastran's modes: name the hinge by hinge_grid and hinge_component",
        ));
    }
    let path = if modes.is_absolute() {
        modes.to_path_buf()
    } else {
        base_dir.join(modes)
    };
    let user_modes = table.get("modes").and_then(toml::Value::as_table);
    if let Some(key) = ["source", "path", "hinge_mode", "f06_table"]
        .into_iter()
        .find(|k| user_modes.is_some_and(|m| m.contains_key(*k)))
    {
        return Err(source.invalid(
            "modes",
            key,
            user_modes
                .and_then(|m| m.get(key))
                .map_or(String::new(), ToString::to_string),
            "with [structure] modes the modes are that file's: [modes] takes count and damping_ratio only",
        ));
    }
    let hinge = HingeDof { grid, component };
    let root = section
        .fin_root_grid
        .map(|grid| HingeDof { grid, component });
    let fin = ExternalModesFin::read(bdf, &path, hinge, root).map_err(|e| {
        let about_modes = match &e {
            asefin_nastran::NastranError::Modes { .. }
            | asefin_nastran::NastranError::F06 { .. } => true,
            asefin_nastran::NastranError::Io { path: p, .. } => p == &path,
            _ => false,
        };
        let (key, value) = if about_modes {
            ("modes", modes.display().to_string())
        } else {
            ("bdf", section.bdf.display().to_string())
        };
        source.invalid("structure", key, value, &format!("{e}"))
    })?;
    let a = &fin.aero;
    let sections = DeckSections {
        fin: fin_section(
            [a.root_chord, a.tip_chord, a.span],
            a.le_sweep_deg,
            fin.modal.hinge_x,
        ),
        material: None,
        laminae: Default::default(),
        plies: Vec::new(),
        shaft: None,
        mesh: super::MeshSection::default(),
        mode_count: None,
        // The deck's damping ratio is the default; the model file's overrides it.
        damping_ratio: fin.damping_ratio,
        modes_file: Some(modes.to_path_buf()),
        aero: Some(aero_keys(a, &fin.flutter)),
    };
    Ok((fin, sections))
}

/// The deck's ignored cards and PARAMs and what asefin takes differently from Nastran, one
/// line each (`fin.bdf: ignored: PARAM,POST`), for the model's warnings.
pub(super) fn deck_warnings(file: &Path, ignored: &[String], notes: &[String]) -> Vec<String> {
    let file = file.display();
    ignored
        .iter()
        .map(|i| format!("{file}: ignored: {i}"))
        .chain(notes.iter().map(|n| format!("{file}: {n}")))
        .collect()
}

/// The `[fin]` of a deck's planform and hinge (any hinge position: the deck's).
fn fin_section(planform: [f64; 3], le_sweep_deg: f64, hinge_x: f64) -> super::FinSection {
    super::FinSection {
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
fn deck_sections(deck: &FinDeck) -> DeckSections {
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
            Some(super::MaterialSection::from(*m)),
            Default::default(),
            Vec::new(),
        ),
        PlateLaw::Laminate(l) => (None, l.laminae().clone(), l.plies().to_vec()),
        PlateLaw::Orthotropic { .. } => (None, Default::default(), Vec::new()),
    };
    let shaft = deck.shaft.as_ref().map(|s| super::ShaftSection {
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
        // The structured-mesh counts only size the cost estimate and the per-element list.
        mesh: super::MeshSection {
            chordwise: deck.mesh.element_count(),
            spanwise: 1,
        },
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

impl super::ModelFile {
    /// The `[structure]` deck's ignored cards and notes, one line each, for the warnings.
    pub(super) fn deck_warnings(&self) -> Vec<String> {
        match (&self.deck, &self.external_modes) {
            (Some(d), _) => deck_warnings(&d.file, &d.ignored, &d.notes),
            (None, Some(m)) => deck_warnings(&m.file, &m.ignored, &m.notes),
            (None, None) => Vec::new(),
        }
    }
}

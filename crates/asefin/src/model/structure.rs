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

/// Reads the deck of `table`'s `[structure]` (relative to `base_dir`) and completes `table`
/// with the sections it gives (module docs).
pub(super) fn merge_deck(
    table: &mut toml::Table,
    source: &TomlSource,
    base_dir: &Path,
) -> Result<MergedDeck, ModelError> {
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
        return merge_modes(table, source, base_dir, &section, &path, modes)
            .map(|m| MergedDeck::Modes(std::sync::Arc::new(m)));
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
    merge_sections(table, deck_sections(&deck));
    Ok(MergedDeck::Plate(std::sync::Arc::new(deck)))
}

/// Completes `table` with `sections` (a key the model file gives overrides the deck's).
fn merge_sections(table: &mut toml::Table, sections: Vec<(String, toml::Value)>) {
    for (name, value) in sections {
        match (table.get_mut(&name), value) {
            (Some(toml::Value::Table(user)), toml::Value::Table(from_deck)) => {
                for (k, v) in from_deck {
                    user.entry(k).or_insert(v);
                }
            }
            (Some(_), _) => {}
            (None, v) => {
                table.insert(name, v);
            }
        }
    }
}

/// The `[structure] modes` branch of [`merge_deck`]: the deck's panel and flutter cards, the
/// file's modes with the hinge of `hinge_grid` and `hinge_component`; `[modes]` becomes an
/// imported modal model (`source = "file"`, its path the modes file).
fn merge_modes(
    table: &mut toml::Table,
    source: &TomlSource,
    base_dir: &Path,
    section: &StructureSection,
    bdf: &Path,
    modes: &Path,
) -> Result<ExternalModesFin, ModelError> {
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
    use toml::Value::{Boolean, Float, String as Text};
    let a = &fin.aero;
    let mut sections = vec![(
        "fin".to_string(),
        t(vec![
            ("root_chord", Float(a.root_chord)),
            ("tip_chord", Float(a.tip_chord)),
            ("span", Float(a.span)),
            ("le_sweep_deg", Float(a.le_sweep_deg)),
            ("hinge_x", Float(fin.modal.hinge_x)),
            ("allow_hinge_outside_root_chord", Boolean(true)),
        ]),
    )];
    let mut modes_keys = vec![
        ("source", Text("file".into())),
        ("path", Text(modes.display().to_string())),
    ];
    // The deck's damping ratio is the default; the model file's overrides it.
    if let Some(z) = fin.damping_ratio {
        modes_keys.push(("damping_ratio", Float(z)));
    }
    sections.push(("modes".into(), t(modes_keys)));
    sections.push(("aero".into(), aero_section(a, &fin.flutter)));
    merge_sections(table, sections);
    Ok(fin)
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

fn t(pairs: Vec<(&str, toml::Value)>) -> toml::Value {
    toml::Value::Table(pairs.into_iter().map(|(k, v)| (k.to_string(), v)).collect())
}

/// The sections the deck gives, as model-file tables.
fn deck_sections(deck: &FinDeck) -> Vec<(String, toml::Value)> {
    use asefin_modal::{PlateLaw, Thickness};
    use toml::Value::{Boolean, Float, Integer};
    let grids = deck.mesh.grids();
    let (planform, sweep) = match &deck.aero {
        Some(a) => ([a.root_chord, a.tip_chord, a.span], a.le_sweep_deg),
        None => outline(grids, deck.mesh.root_grids()),
    };
    let mut fin = vec![
        ("root_chord", Float(planform[0])),
        ("tip_chord", Float(planform[1])),
        ("span", Float(planform[2])),
        ("le_sweep_deg", Float(sweep)),
        ("hinge_x", Float(deck.hinge_x)),
        ("allow_hinge_outside_root_chord", Boolean(true)),
    ];
    let elements = deck.mesh.element_count();
    match &deck.thickness {
        Thickness::Uniform(h) => fin.push(("thickness", Float(*h))),
        Thickness::PerElement(v) => fin.push((
            "thickness_per_element",
            toml::Value::Array(v.iter().map(|&h| Float(h)).collect()),
        )),
        Thickness::Profile(_) => {}
    }
    let mut out = vec![("fin".to_string(), t(fin))];
    match &deck.plate {
        PlateLaw::Isotropic(m) => out.push((
            "material".into(),
            t(vec![
                ("youngs_modulus", Float(m.youngs_modulus)),
                ("poisson", Float(m.poisson)),
                ("density", Float(m.density)),
            ]),
        )),
        PlateLaw::Laminate(l) => {
            if let (Ok(laminae), Ok(plies)) = (
                toml::Value::try_from(l.laminae()),
                toml::Value::try_from(l.plies()),
            ) {
                out.push(("laminae".into(), laminae));
                out.push(("plies".into(), plies));
            }
        }
        PlateLaw::Orthotropic { .. } => {}
    }
    if let Some(s) = &deck.shaft {
        let mut shaft = vec![
            ("torsional_stiffness", Float(s.torsional_stiffness)),
            ("inertia", Float(s.inertia)),
        ];
        if let Some(k) = s.bending_stiffness {
            shaft.push(("bending_stiffness", Float(k)));
        }
        if let Some(k) = s.translational_stiffness {
            shaft.push(("translational_stiffness", Float(k)));
        }
        out.push(("shaft".into(), t(shaft)));
    }
    // The structured-mesh counts only size the cost estimate and the per-element list.
    out.push((
        "mesh".into(),
        t(vec![
            ("chordwise", Integer(elements as i64)),
            ("spanwise", Integer(1)),
        ]),
    ));
    let mut modes = Vec::new();
    if let Some(n) = deck.mode_count {
        modes.push(("count", Integer(n as i64)));
    }
    if let Some(z) = deck.damping_ratio {
        modes.push(("damping_ratio", Float(z)));
    }
    out.push(("modes".into(), t(modes)));
    if let Some(a) = &deck.aero {
        out.push(("aero".into(), aero_section(a, &deck.flutter)));
    }
    out
}

/// The `[aero]` keys a deck's panel gives: box counts, mirror, Mach (the first FLUTTER
/// condition's, else the first MKAERO's), its reduced frequencies (with k = 0) and the reference
/// semichord.
fn aero_section(a: &DeckAero, flutter: &[FlutterCondition]) -> toml::Value {
    use toml::Value::{Boolean, Float, Integer};
    let mach = flutter
        .first()
        .map(|c| c.mach)
        .or(a.mkaero.first().map(|p| p.0));
    let mut aero = vec![
        ("chordwise_panels", Integer(a.chordwise as i64)),
        ("spanwise_panels", Integer(a.spanwise as i64)),
        ("root_reflection", Boolean(a.root_reflection)),
    ];
    if let Some(m) = mach {
        aero.push(("mach", Float(m)));
        let mut k = a.reduced_frequencies_at(m);
        // Nastran decks tabulate k > 0 only (MKAERO1 lists start at 0.001 or so); asefin
        // computes the GAF itself, so it adds the steady case k = 0, which the RFA's
        // default exact_at_zero fits exactly (the static hinge moment is exact).
        if k.first().is_some_and(|&k0| k0 > 0.0) {
            k.insert(0, 0.0);
        }
        if !k.is_empty() {
            aero.push((
                "reduced_frequencies",
                toml::Value::Array(k.into_iter().map(Float).collect()),
            ));
        }
    }
    if let Some(b) = a.reference_semichord {
        aero.push(("reference_semichord", Float(b)));
    }
    t(aero)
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

//! `[structure]`: a fin whose structure (and, by default, aerodynamics and flutter conditions)
//! come from a Nastran deck. asefin-nastran's [`asefin_nastran::fin::sections`] owns the
//! section, reads the deck and gives the sections it replaces as their owners' types; this
//! module is the model file's side: it refuses a section the deck gives (`[fin]`,
//! `[material]`, `[laminae]`, `[[plies]]`, `[shaft]`, `[mesh]`, `[[point_masses]]`) and a
//! `[modes]` key Nastran's modes hold, and lets a `[modes]` or `[aero]` key the file gives
//! override the deck's.

use super::{ModelError, TomlSource};
pub use asefin_nastran::fin::sections::{
    DECK_SECTIONS, DeckSections, StructureSection, StructureSource,
};
use asefin_nastran::fin::{ExternalModesFin, FinDeck};
use std::path::Path;
use std::sync::Arc;

/// The structure a model flies: the model file's one choice among asefin's parametric plate,
/// a Nastran deck (asefin's assembly of its plate, or Nastran's own modes) and Nastran's
/// generalized matrices. Read once, with the file ([`super::ModelFile::structure_model`]);
/// every question that depends on it (the element count, the modes' cost, the corners of
/// Figure 8, what a study may edit) asks it.
#[derive(Debug, Clone, Default, PartialEq)]
pub enum Structure {
    /// `[fin]`, `[material]` (or `[laminae]`, `[[plies]]`), `[shaft]`, `[mesh]` and
    /// `[[point_masses]]`: asefin's plate on its shaft, on the structured `[mesh]`; its modes
    /// computed, or imported from asefin's modal file (`[modes] source = "file"`).
    #[default]
    Parametric,
    /// `[structure] bdf`: the plate fin of a Nastran deck, on the deck's own mesh, assembled
    /// by asefin.
    Deck(Arc<FinDeck>),
    /// `[structure] bdf` with `modes`: the fin of a deck on Nastran's own modes.
    DeckModes(Arc<ExternalModesFin>),
    /// `[modes] source = "op4"` or `"f06"`: Nastran's generalized matrices, no geometry.
    Generalized,
}

impl Structure {
    /// Whether the structure comes from a `[structure]` deck.
    pub fn is_deck(&self) -> bool {
        matches!(self, Self::Deck(_) | Self::DeckModes(_))
    }

    /// The plate fin of a deck asefin assembles (`None` for every other structure, a deck on
    /// Nastran's modes included).
    pub fn plate_deck(&self) -> Option<&FinDeck> {
        match self {
            Self::Deck(d) => Some(d),
            _ => None,
        }
    }
}

/// Reads the deck of `table`'s `[structure]` (relative to `base_dir`): what asefin models of
/// it, and the sections it gives (module docs).
pub(super) fn read_deck(
    table: &toml::Table,
    source: &TomlSource,
    base_dir: &Path,
) -> Result<(Structure, DeckSections), ModelError> {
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
    section.check().map_err(|p| source.located(p))?;
    let path = if section.bdf.is_absolute() {
        section.bdf.clone()
    } else {
        base_dir.join(&section.bdf)
    };
    if let Some(modes) = &section.modes {
        return read_modes(table, source, base_dir, &section, &path, modes)
            .map(|(m, sections)| (Structure::DeckModes(Arc::new(m)), sections));
    }
    let modes_source = table
        .get("modes")
        .and_then(|m| m.get("source"))
        .and_then(toml::Value::as_str);
    if let Some(nastran @ ("op4" | "f06")) = modes_source {
        return Err(source.invalid(
            "modes",
            "source",
            nastran,
            "expected \"compute\" (the default) or \"file\": with [structure] bdf the modes are the deck's plate fin's (Nastran's generalized matrices need no [structure])",
        ));
    }
    let deck = section.read_plate(&path).map_err(|p| source.located(p))?;
    let sections = DeckSections::of_plate(&deck);
    Ok((Structure::Deck(Arc::new(deck)), sections))
}

/// Sets the model's sections to the deck's `sections`; a `[modes]` or `[aero]` key the model
/// file gives (in `table`, the file as parsed) overrides the deck's.
pub(super) fn apply(sections: DeckSections, model: &mut super::ModelFile, table: &toml::Table) {
    let given = |section: &str, key: &str| {
        table
            .get(section)
            .and_then(toml::Value::as_table)
            .is_some_and(|t| t.contains_key(key))
    };
    model.fin = sections.fin;
    model.material = sections.material;
    model.laminae = sections.laminae;
    model.plies = sections.plies;
    model.shaft = sections.shaft;
    let modes = &mut model.modes;
    if !given("modes", "count") && sections.mode_count.is_some() {
        modes.count = sections.mode_count;
    }
    if let (false, Some(z)) = (given("modes", "damping_ratio"), sections.damping_ratio) {
        modes.damping_ratio = z;
    }
    if let Some(path) = sections.modes_file {
        modes.source = super::Source::File;
        modes.path = Some(path);
    }
    let (Some(keys), Some(aero)) = (sections.aero, model.aero.as_mut()) else {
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
    let hinge = section.check_modes_keys().map_err(|p| source.located(p))?;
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
    let fin = section
        .read_modes(bdf, &path, modes, hinge)
        .map_err(|p| source.located(p))?;
    let sections = DeckSections::of_external_modes(&fin, modes);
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

impl super::ModelFile {
    /// The number of plate elements: the `[structure]` deck's, else `[mesh]`'s
    /// chordwise × spanwise (the length `[fin] thickness_per_element` must have).
    pub fn element_count(&self) -> usize {
        match self.structure_model.plate_deck() {
            Some(deck) => deck.mesh.element_count(),
            None => self.mesh.chordwise * self.mesh.spanwise,
        }
    }

    /// The `[structure]` deck's ignored cards and notes, one line each, for the warnings.
    pub(super) fn deck_warnings(&self) -> Vec<String> {
        match &self.structure_model {
            Structure::Deck(d) => deck_warnings(&d.file, &d.ignored, &d.notes),
            Structure::DeckModes(m) => deck_warnings(&m.file, &m.ignored, &m.notes),
            Structure::Parametric | Structure::Generalized => Vec::new(),
        }
    }
}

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

/// What a `[structure]` deck gives: asefin's own assembly of the plate fin, or a fin on
/// Nastran's modes.
#[derive(Debug, Clone)]
pub(super) enum MergedDeck {
    /// The plate fin assembled by asefin.
    Plate(std::sync::Arc<FinDeck>),
    /// The fin on Nastran's modes (`[structure] modes`).
    Modes(std::sync::Arc<ExternalModesFin>),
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
    section.check().map_err(|p| source.located(p))?;
    let path = if section.bdf.is_absolute() {
        section.bdf.clone()
    } else {
        base_dir.join(&section.bdf)
    };
    if let Some(modes) = &section.modes {
        return read_modes(table, source, base_dir, &section, &path, modes)
            .map(|(m, sections)| (MergedDeck::Modes(std::sync::Arc::new(m)), sections));
    }
    let deck = section.read_plate(&path).map_err(|p| source.located(p))?;
    let sections = DeckSections::of_plate(&deck);
    Ok((MergedDeck::Plate(std::sync::Arc::new(deck)), sections))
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
    model.mesh = sections.mesh;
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
    /// The `[structure]` deck's ignored cards and notes, one line each, for the warnings.
    pub(super) fn deck_warnings(&self) -> Vec<String> {
        match (&self.deck, &self.external_modes) {
            (Some(d), _) => deck_warnings(&d.file, &d.ignored, &d.notes),
            (None, Some(m)) => deck_warnings(&m.file, &m.ignored, &m.notes),
            (None, None) => Vec::new(),
        }
    }
}

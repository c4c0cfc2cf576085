//! Reading a model file: TOML text → the checked [`ModelFile`] (its `[structure]` deck merged
//! first, relative paths resolved against the file's directory, plausibility warnings kept).
//! A generalized-matrix model (`[modes] source = "op4"` or `"f06"`) needs no `[fin]`: without
//! one it gets a placeholder planform (a 1 m square), which no check or analysis of such a model
//! uses (its reference semichord is `[aero] reference_semichord`, required).

use super::{ModelError, ModelFile, TomlSource, structure};
use std::path::Path;

impl ModelFile {
    /// Reads and checks a model file.
    pub fn from_path(path: &Path) -> Result<Self, ModelError> {
        let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
            path: path.display().to_string(),
            source,
        })?;
        let base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Self::from_toml_str_in(&text, &path.display().to_string(), &base_dir)
    }

    /// Parses and checks model-file text; `file_name` appears in error messages.
    ///
    /// # Errors
    /// [`ModelError::Syntax`] for TOML errors and unknown/missing keys (with line and column),
    /// [`ModelError::Invalid`] for values outside their physical range (with the key's line).
    pub fn from_toml_str(text: &str, file_name: &str) -> Result<Self, ModelError> {
        Self::from_toml_str_in(text, file_name, Path::new(""))
    }

    /// [`ModelFile::from_toml_str`] with the directory `base_dir` its relative paths (a
    /// `[structure] bdf` deck, imported modes and tables) are resolved against.
    ///
    /// # Errors
    /// As [`ModelFile::from_toml_str`]; also a deck that cannot be read.
    pub fn from_toml_str_in(
        text: &str,
        file_name: &str,
        base_dir: &Path,
    ) -> Result<Self, ModelError> {
        let source = TomlSource::new(file_name, text);
        let mut table: toml::Table = toml::from_str(text).map_err(|e| source.syntax(&e))?;
        let deck = if table.contains_key("structure") {
            Some(structure::read_deck(&table, &source, base_dir)?)
        } else {
            None
        };
        let placeholder = generalized_without_fin(&table);
        let mut model: ModelFile = match &deck {
            None if !placeholder => toml::from_str(text).map_err(|e| source.syntax(&e))?,
            _ => {
                // The sections a deck gives (or a generalized model does without) are typed
                // below; the parse needs a table for each required one.
                let user = table.clone();
                table.entry("fin").or_insert_with(placeholder_fin);
                if let Some((_, sections)) = &deck {
                    table.entry("modes").or_insert_with(empty_table);
                    if sections.aero.is_some() {
                        table.entry("aero").or_insert_with(empty_table);
                    }
                }
                let mut model: ModelFile = toml::Value::Table(table)
                    .try_into()
                    .map_err(|e| source.syntax(&e))?;
                if let Some((_, sections)) = &deck {
                    structure::apply(sections.clone(), &mut model, &user);
                }
                model
            }
        };
        if model.aero.as_ref().is_some_and(|a| a.mach.is_nan()) {
            return Err(source.invalid(
                "aero",
                "mach",
                "(absent)",
                "expected this required key (the Mach number of the GAF table)",
            ));
        }
        model.structure_model = match deck {
            Some((structure, _)) => structure,
            None if model.modes.source.is_nastran() => structure::Structure::Generalized,
            None => structure::Structure::Parametric,
        };
        model.base_dir = base_dir.to_path_buf();
        model.file_name = file_name.into();
        model.source = source;
        if model.fin.hinge_x.is_nan() {
            if model.shaft.is_some() {
                return Err(model.invalid(
                    "fin",
                    "hinge_x",
                    "(absent)",
                    "expected the spindle axis x aft of the root leading edge [m]: a [shaft] turns about it",
                ));
            }
            model.fin.hinge_x = 0.25 * model.fin.root_chord;
        }
        model.validate()?;
        model.warnings = model.plausibility_warnings();
        model.warnings.extend(model.deck_warnings());
        Ok(model)
    }
}

/// Whether `table` is a generalized-matrix model (`[modes] source = "op4"` or `"f06"`) without
/// a `[fin]` section.
fn generalized_without_fin(table: &toml::Table) -> bool {
    let source = table
        .get("modes")
        .and_then(|m| m.get("source"))
        .and_then(toml::Value::as_str);
    matches!(source, Some("op4" | "f06")) && !table.contains_key("fin")
}

fn empty_table() -> toml::Value {
    toml::Value::Table(toml::Table::new())
}

/// The placeholder `[fin]` of a generalized-matrix model (and of a deck's model, whose fin
/// the deck gives): a 1 m square with its hinge on the
/// leading edge (no check of a generalized-matrix model compares anything with it).
fn placeholder_fin() -> toml::Value {
    let mut fin = toml::Table::new();
    for key in ["root_chord", "tip_chord", "span"] {
        fin.insert(key.into(), toml::Value::Float(1.0));
    }
    fin.insert("le_sweep_deg".into(), toml::Value::Float(0.0));
    fin.insert("hinge_x".into(), toml::Value::Float(0.0));
    toml::Value::Table(fin)
}

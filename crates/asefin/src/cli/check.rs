//! `asefin check MODEL`: read and check a model file, print its sections as JSON. A model on a
//! `[structure]` deck has no `[mesh]`: its `"mesh"` is the deck's own, by its counts
//! (`{"elements": 9, "grids": 16}`), and absent for a deck on Nastran's modes.

use super::{CliResult, err, print_json};
use std::path::Path;

/// Reads and checks the model file `model`; prints its sections as JSON.
pub fn run(model: &Path) -> CliResult {
    let m = asefin::model::ModelFile::from_path(model)?;
    super::print_warnings(m.warnings());
    if !m.structure_model.is_deck() {
        return print_json(&m);
    }
    // A deck's model, re-keyed (alphabetically: a JSON object of serde_json's).
    let mut sections = serde_json::to_value(&m).map_err(err)?;
    if let Some(map) = sections.as_object_mut() {
        match m.structure_model.plate_deck() {
            Some(deck) => {
                let counts = serde_json::json!({
                    "elements": deck.mesh.element_count(),
                    "grids": deck.mesh.grid_count(),
                });
                map.insert("mesh".into(), counts);
            }
            None => {
                map.remove("mesh");
            }
        }
    }
    print_json(&sections)
}

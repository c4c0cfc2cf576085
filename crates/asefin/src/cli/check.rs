//! `asefin check MODEL`: read and check a model file, print its sections as JSON.

use super::{CliResult, err, print_json};
use std::path::Path;

/// Reads and checks the model file `model`; prints its sections as JSON.
pub fn run(model: &Path) -> CliResult {
    let m = asefin::model::ModelFile::from_path(model).map_err(err)?;
    print_json(&m)
}

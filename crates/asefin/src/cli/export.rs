//! `asefin export nastran MODEL --out DIR`: the fin as MSC Nastran decks, `sol103.bdf` (elastic
//! modes), `sol103_hinge_free.bdf` (the modes with the hinge free, punched, for `[structure]
//! modes`) and `sol145.bdf` (p-k flutter), written atomically with the directory's manifest.

use super::{CliResult, Output, OutputDir, say};
use asefin::nastran::export_decks;
use asefin_nastran::FieldFormat;
use std::path::{Path, PathBuf};

/// Writes the decks of `model` into `out`; `small_field` writes every card in 8-character
/// fields (reals rounded to fit) instead of large field for the cards with reals.
pub fn run_nastran(model: &Path, out: &Path, small_field: bool) -> CliResult {
    let pipeline = super::load(model)?;
    let format = if small_field {
        FieldFormat::Small
    } else {
        FieldFormat::Large
    };
    let decks = export_decks(&pipeline, format)?;
    let output = Output {
        json: false,
        out: Some(PathBuf::from(out)),
    };
    if let Some(mut dir) = OutputDir::open(&output, "export nastran")? {
        dir.write("sol103.bdf", &decks.sol103)?;
        dir.write("sol103_hinge_free.bdf", &decks.sol103_hinge_free)?;
        dir.write("sol145.bdf", &decks.sol145)?;
        dir.finish()?;
    }
    say!(
        "wrote {}, {} and {}",
        out.join("sol103.bdf").display(),
        out.join("sol103_hinge_free.bdf").display(),
        out.join("sol145.bdf").display()
    );
    Ok(())
}

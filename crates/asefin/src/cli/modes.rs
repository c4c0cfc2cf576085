//! `asefin modes MODEL`: natural frequencies, modal masses, mass, centre of gravity and hinge
//! inertia; with `--out`, the modal model (JSON), one plan-view SVG per mode and the
//! thickness over the planform (`thickness.svg`, computed modes only) and, for a laminate, the
//! ply layup (`layup.svg`).

use super::{CliResult, Output, OutputDir, err, print_json, print_text};
use asefin::report::ModesReport;
use std::path::Path;

/// Prints the modes of `model` (table or JSON); with `--out`, `modal_model.json`,
/// `mode_<n>.svg` for every mode (0 = hinge; none for a generalized-matrix model),
/// `thickness.svg` and, for a laminate, `layup.svg`.
pub fn run(model: &Path, output: &Output) -> CliResult {
    if super::is_nastran_deck(model) {
        return run_deck(model, output);
    }
    let pipeline = super::load(model)?;
    let modal = pipeline.modal()?;
    let fin = pipeline.fin_summary()?;
    let report = ModesReport::new(modal).with_fin(fin);
    if let Some(mut dir) = OutputDir::open(output, "modes")? {
        dir.write("modal_model.json", &modal.to_json_string().map_err(err)?)?;
        // A generalized-matrix model has no mode shapes to draw.
        let drawn = if pipeline.model().is_generalized() {
            0
        } else {
            modal.elastic_count() + 1
        };
        for mode in 0..drawn {
            let path = dir.path(&format!("mode_{mode}.svg"));
            asefin::plot::write_mode_shape_svg(modal, mode, &path)?;
        }
        if let Some(fin) = fin {
            asefin::plot::write_thickness_svg(fin, &dir.path("thickness.svg"))?;
        }
        let plies = &pipeline.model().plies;
        if !plies.is_empty() {
            asefin::plot::layup::write_layup_svg(&dir.path("layup.svg"), "ply layup", plies)?;
        }
        dir.finish()?;
    }
    if output.json {
        print_json(&report)
    } else if pipeline.model().is_generalized() {
        print_text(&format!(
            "{}generalized-matrix model: no mode shapes (no modal masses per unit peak, no plots); the total mass is the sum of the generalized masses\n",
            report.table()
        ))
    } else {
        print_text(&report.table())
    }
}

/// The normal modes of a deck's general structure: its EIGRL/EIGR count (10 without one);
/// the ignored cards listed once on stderr; with `--out`, `deck_modes.json`.
fn run_deck(path: &Path, output: &Output) -> CliResult {
    let deck = asefin_nastran::solution::GeneralDeck::read(path)?;
    let subcase = deck.case_control.subcases().remove(0);
    let asefin_nastran::solution::SubcaseModes {
        structure,
        modes,
        requested: count,
        notes,
        ..
    } = deck.modes(&subcase, None)?;
    let bulk = &deck.bulk;
    let mut report = asefin::report::DeckModesReport::new(
        &path.display().to_string(),
        structure.grid_ids.len(),
        &modes,
    );
    report.notes = notes;
    if modes.eigenvalues.len() < count {
        report.notes.push(format!(
            "{} of the {count} modes asked for: the structure has no more free components with mass",
            modes.eigenvalues.len()
        ));
    }
    if !modes.auto_held.is_empty() {
        let listed: Vec<String> = modes
            .auto_held
            .iter()
            .take(12)
            .map(|&(g, c)| format!("{}:{c}", structure.grid_ids[g]))
            .collect();
        let more = modes.auto_held.len().saturating_sub(listed.len());
        report.notes.push(format!(
            "AUTOSPC: {} components without stiffness at their grid held (grid:component {}{})",
            modes.auto_held.len(),
            listed.join(", "),
            if more > 0 {
                format!(", … {more} more")
            } else {
                String::new()
            }
        ));
    }
    report.ignored = bulk.ignored.clone();
    if !bulk.ignored.is_empty() {
        eprintln!(
            "{}: ignored (no change to the answer): {}",
            path.display(),
            bulk.ignored.join(", ")
        );
    }
    if let Some(mut dir) = OutputDir::open(output, "modes")? {
        let text = serde_json::to_string_pretty(&report).map_err(err)?;
        dir.write("deck_modes.json", &format!("{text}\n"))?;
        dir.write(
            "deck_mode_shapes.csv",
            &asefin::report::deck_modes::mode_shapes_csv(&structure.grid_ids, &modes),
        )?;
        // The SOL 103 punch of these modes: what `asefin flutter DECK --modes` reads back, and
        // what a Nastran user compares with their own run.
        let nastran =
            asefin_nastran::modes_file::NastranModes::from_grid_modes(&structure.grid_ids, &modes);
        let title = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into(),
        );
        dir.write(
            "deck_modes.pch",
            &asefin_nastran::modes_file::write_punch(&nastran, &title),
        )?;
        dir.finish()?;
    }
    if output.json {
        print_json(&report)
    } else {
        print_text(&report.table())
    }
}

//! `asefin modes MODEL`: natural frequencies, modal masses and hinge inertia; with `--out`,
//! the modal model (JSON) and one plan-view SVG per mode.

use super::{CliResult, Output, err, out_dir, print_json, write_file};
use asefin::Pipeline;
use asefin::report::ModesReport;
use std::path::Path;

/// Prints the modes of `model` (table or JSON); with `--out`, `modal_model.json` and
/// `mode_<n>.svg` for every mode (0 = hinge).
pub fn run(model: &Path, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let modal = pipeline.modal().map_err(err)?;
    let report = ModesReport::new(modal);
    if let Some(dir) = out_dir(output)? {
        write_file(
            &dir.join("modal_model.json"),
            &modal.to_json_string().map_err(err)?,
        )?;
        for mode in 0..=modal.elastic_count() {
            let path = dir.join(format!("mode_{mode}.svg"));
            asefin::plot::write_mode_shape_svg(modal, mode, &path).map_err(err)?;
        }
    }
    if output.json {
        print_json(&report)
    } else {
        print!("{}", report.table());
        Ok(())
    }
}

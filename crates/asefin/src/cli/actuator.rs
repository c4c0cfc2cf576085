//! `asefin actuator MODEL`: the Table 1 requirement checks of the actuator and, with
//! `--design`, of PD gains designed on the rigid-fin model.

use super::{CliResult, Output, err, out_dir, print_json, write_file};
use asefin::Pipeline;
use asefin::analyses;
use std::path::Path;

/// Prints the Table 1 requirement checks of `model` (and, with `design`, of the designed PD
/// gains); with `--out`, `actuator.json`.
pub fn run(model: &Path, design: bool, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let report = analyses::actuator_report(&pipeline, design).map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        write_file(
            &dir.join("actuator.json"),
            &serde_json::to_string_pretty(&report).map_err(err)?,
        )?;
    }
    if output.json {
        return print_json(&report);
    }
    print_requirement_checks(&report.checks.checks);
    if let Some(d) = &report.design {
        println!(
            "\ndesigned gains: kp = {:.5} V/rad, kd = {:.6} V·s/rad",
            d.design.controller.kp, d.design.controller.kd
        );
        print_requirement_checks(&d.checks.checks);
    }
    Ok(())
}

fn print_requirement_checks(checks: &[asefin_actuator::requirements::RequirementCheck]) {
    println!(
        "{:<34} {:>14} {:>14} {:<10} verdict",
        "requirement", "measured", "required", "unit"
    );
    for c in checks {
        println!(
            "{:<34} {:>14.5} {:>14.5} {:<10} {}",
            c.name,
            c.measured,
            c.requirement,
            c.unit,
            if c.passed { "pass" } else { "FAIL" }
        );
    }
}

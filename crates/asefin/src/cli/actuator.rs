//! `asefin actuator MODEL`: the Table 1 requirement checks of the actuator and, with
//! `--design`, of PD gains designed on the rigid-fin model.

use super::{CliResult, Output, OutputDir, err, print_json, say};
use asefin::analyses;
use std::path::Path;

/// Prints the PD gains the loops fly (typed in the file or designed), the Table 1 requirement
/// checks of `model` (and, with `design`, of the designed PD gains); with `--out`,
/// `actuator.json`.
pub fn run(model: &Path, design: bool, output: &Output) -> CliResult {
    let pipeline = super::load(model)?;
    let report = analyses::actuator_report(&pipeline, design)?;
    if let Some(mut dir) = OutputDir::open(output, "actuator")? {
        dir.write(
            "actuator.json",
            &serde_json::to_string_pretty(&report).map_err(err)?,
        )?;
        dir.finish()?;
    }
    if output.json {
        return print_json(&report);
    }
    let pd = pipeline.actuator_parameters()?.controller;
    let designed = pipeline.model().controller.is_some_and(|c| c.is_designed());
    let source = if designed {
        "designed on the rigid model"
    } else {
        "from the model file"
    };
    say!(
        "PD gains ({source}): kp = {:.5} V/rad, kd = {:.6} V·s/rad, derivative filter {}\n",
        pd.kp(),
        pd.kd(),
        pd.derivative_time_constant()
            .map_or("none (ideal PD)".to_string(), |t| format!("{t:.3e} s"))
    );
    print_requirement_checks(&report.checks.checks)?;
    if let Some(d) = &report.design {
        let same = d.design.controller.kp() == pd.kp()
            && d.design.controller.kd() == pd.kd()
            && d.design.controller.derivative_time_constant() == pd.derivative_time_constant();
        if same {
            say!(
                "\n--design: the designed gains are the ones above (the model's gains are designed)"
            );
            return Ok(());
        }
        say!(
            "\ndesigned gains: kp = {:.5} V/rad, kd = {:.6} V·s/rad",
            d.design.controller.kp(),
            d.design.controller.kd()
        );
        print_requirement_checks(&d.checks.checks)?;
    }
    Ok(())
}

fn print_requirement_checks(
    checks: &[asefin_actuator::requirements::RequirementCheck],
) -> CliResult {
    say!(
        "{:<44} {:>14} {:>14} {:<10} verdict",
        "requirement",
        "measured",
        "required",
        "unit"
    );
    for c in checks {
        say!(
            "{:<44} {:>14.5} {:>14.5} {:<10} {}",
            c.name,
            c.measured,
            c.requirement,
            c.unit,
            if c.passed { "pass" } else { "FAIL" }
        );
    }
    Ok(())
}

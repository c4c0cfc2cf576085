//! `asefin step MODEL`: step response of a topology, linear or power limited; with `--out`, the
//! history (CSV), its summary (JSON) and the time-history plots.

use super::{CliResult, Output, err, out_dir, print_json, write_file};
use asefin::Pipeline;
use asefin::analyses;
use asefin_actuator::topology::Topology;
use std::path::Path;

/// Simulates a step of `amplitude_deg` \[deg\] of `topology` (power limited when `limited`)
/// over `grid` = (duration \[s\], sample interval \[s\]); prints the metrics (table or JSON);
/// with `--out`, `step.csv`, `step_summary.json` and the time-history plots.
pub fn run(
    model: &Path,
    topology: Topology,
    amplitude_deg: f64,
    limited: bool,
    grid: (f64, f64),
    output: &Output,
) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let request = analyses::StepRequest {
        limited,
        duration: grid.0,
        sample: grid.1,
        ..analyses::StepRequest::new(topology, amplitude_deg.to_radians())
    };
    let response = analyses::step_response(&pipeline, &request).map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        response
            .history
            .write_csv_path(&dir.join("step.csv"))
            .map_err(err)?;
        write_file(
            &dir.join("step_summary.json"),
            &serde_json::to_string_pretty(&response.summary).map_err(err)?,
        )?;
        analyses::plot_step(&response, dir).map_err(err)?;
    }
    if output.json {
        return print_json(&response.summary);
    }
    let m = &response.summary.metrics;
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{:.2} ms", 1e3 * v));
    println!(
        "{:?} {} step of {amplitude_deg}°, fed-back angle {}",
        topology,
        if limited { "power-limited" } else { "linear" },
        topology.fed_back_signal()
    );
    println!("rise time            {}", opt(m.rise_time));
    println!("settling time (2 %)  {}", opt(m.settling_time));
    println!("overshoot            {:.2} %", m.overshoot_percent());
    println!(
        "steady-state error   {:.3} %",
        m.steady_state_error_percent()
    );
    println!(
        "voltage saturated    {:.2} ms",
        1e3 * m.voltage_saturated_time
    );
    println!(
        "current limited      {:.2} ms",
        1e3 * m.current_limited_time
    );
    match &response.summary.lco {
        Some(l) => println!(
            "oscillation          {:.4}° at {:.2} Hz, {:?}",
            l.amplitude_deg, l.frequency_hz, l.trend
        ),
        None => println!("oscillation          none"),
    }
    Ok(())
}

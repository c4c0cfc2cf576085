//! `asefin step MODEL`: step response of a topology, linear or power limited; with `--out`, the
//! history (CSV), its summary (JSON) and the time-history plots.

use super::{CliResult, Output, OutputDir, bad_option, err, print_json, say};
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
    check_grid(amplitude_deg, grid)?;
    let pipeline = super::load(model)?;
    let request = analyses::StepRequest {
        limited,
        duration: grid.0,
        sample: grid.1,
        ..analyses::StepRequest::new(topology, amplitude_deg.to_radians())
    };
    let response = analyses::step_response(&pipeline, &request)?;
    if let Some(mut dir) = OutputDir::open(output, "step")? {
        dir.write_with("step.csv", |w| response.history.write_csv(w))?;
        dir.write(
            "step_summary.json",
            &serde_json::to_string_pretty(&response.summary).map_err(err)?,
        )?;
        let flight = pipeline.flight()?;
        let actuator = pipeline.model().actuator.as_ref().filter(|_| limited);
        let context = asefin::plot::StepPlotContext {
            caption: format!(
                "{}, {} {amplitude_deg}° step, Mach {:.2}, U = {:.0} m/s, {}",
                topology.label(),
                if limited { "power-limited" } else { "linear" },
                flight.mach.unwrap_or(pipeline.mach()?),
                flight.velocity,
                pipeline.flight_air_label()?
            ),
            requirements: asefin_actuator::requirements::Requirements::table_1(),
            voltage_limit: actuator.map(|a| a.voltage_limit),
            current_limit: actuator.map(|a| a.current_limit),
        };
        let plots = asefin::plot::write_step_svgs(&response, &context, dir.dir())?;
        dir.record(&plots);
        dir.finish()?;
    }
    if output.json {
        return print_json(&response.summary);
    }
    let m = &response.summary.metrics;
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{:.2} ms", 1e3 * v));
    say!(
        "{}, {} step of {amplitude_deg}°, fed-back angle {}",
        topology.label(),
        if limited { "power-limited" } else { "linear" },
        topology.fed_back_signal()
    );
    // A growing oscillation: the loop is unstable and the metrics describe a divergence.
    if let Some(l) = response
        .summary
        .lco
        .as_ref()
        .filter(|l| l.trend == asefin_sim::Trend::Growing)
    {
        say!(
            "the response grows ({:.4e}° at {:.2} Hz by the end): the closed loop is unstable, and the metrics below describe a diverging response",
            l.amplitude_deg,
            l.frequency_hz
        );
    }
    say!("rise time            {}", opt(m.rise_time));
    say!("settling time (2 %)  {}", opt(m.settling_time));
    say!("overshoot            {:.2} %", m.overshoot_percent());
    say!(
        "steady-state error   {:.3} %",
        m.steady_state_error_percent()
    );
    // Table 1 on this step, as flown.
    let params = pipeline.actuator_parameters()?;
    if limited {
        say!(
            "voltage saturated    {:.2} ms",
            1e3 * m.voltage_saturated_time
        );
        say!(
            "current limited      {:.2} ms ({})",
            1e3 * m.current_limited_time,
            params.limits.current_loop_bandwidth.map_or(
                "held at the limit exactly".to_string(),
                |w| format!("current loop of {:.0} Hz", w / (2.0 * std::f64::consts::PI))
            )
        );
    } else {
        say!("power limits         none (a linear step)");
    }
    for c in analyses::step_requirement_checks(
        &response,
        &params,
        &asefin_actuator::requirements::Requirements::table_1(),
    ) {
        let (shown, unit) = match c.unit.as_str() {
            "s" => (1e3 * c.measured, "ms".to_string()),
            "-" => (100.0 * c.measured, "%".to_string()),
            u => (c.measured, u.to_string()),
        };
        let required = match c.unit.as_str() {
            "s" => 1e3 * c.requirement,
            "-" => 100.0 * c.requirement,
            _ => c.requirement,
        };
        say!(
            "Table 1: {:<44} {shown:.2} {unit} (required <= {required:.2} {unit}) {}",
            c.name,
            if c.passed { "pass" } else { "FAIL" }
        );
    }
    match &response.summary.lco {
        Some(l) => say!(
            "oscillation          {:.4}° at {:.2} Hz, {}",
            l.amplitude_deg,
            l.frequency_hz,
            l.trend.name()
        ),
        None => say!("oscillation          none"),
    }
    Ok(())
}

/// Most output samples of one step response (`--duration` / `--sample`): about 16 signals of
/// 8 bytes each, so 2·10⁶ samples keep the history near 250 MB.
pub const MAX_SAMPLES: f64 = 2.0e6;

/// The step options, checked before the model is read: a finite amplitude, a positive
/// duration and sample interval, and at most [`MAX_SAMPLES`] samples.
fn check_grid(amplitude_deg: f64, (duration, sample): (f64, f64)) -> CliResult {
    if !amplitude_deg.is_finite() {
        return Err(bad_option(
            "--amplitude-deg",
            amplitude_deg,
            "expected a finite command angle in degrees",
        ));
    }
    if !(duration.is_finite() && duration > 0.0) {
        return Err(bad_option(
            "--duration",
            duration,
            "expected a positive simulated time in s",
        ));
    }
    if !(sample.is_finite() && sample > 0.0) {
        return Err(bad_option(
            "--sample",
            sample,
            "expected a positive output sample interval in s",
        ));
    }
    let samples = duration / sample;
    if samples > MAX_SAMPLES {
        return Err(bad_option(
            "--sample",
            sample,
            &format!(
                "expected at most {MAX_SAMPLES:.0} output samples over --duration {duration} s, this gives {samples:.3e} (raise --sample or shorten --duration)"
            ),
        ));
    }
    Ok(())
}

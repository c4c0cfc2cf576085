//! Prints the convergence tables of docs/validation.md (asefin-sim section):
//! `cargo run -p asefin-sim --example convergence_table [out_dir]` (out_dir: CSV and JSON of the
//! limited runs; `asefin step --out DIR` draws step-response plots).
//!
//! Plants: the 5-state motor + flexible-fin test plant (tests/support) and the 37-state
//! AEM1-sized plant of the benchmark (benches/support/aem_like.rs).
#![allow(missing_docs, clippy::unwrap_used)]

#[path = "../benches/support/aem_like.rs"]
mod aem_like;
#[path = "../tests/it/support/mod.rs"]
mod support;

use asefin_sim::*;
use std::time::Instant;
use support::{FIN, MOTOR, Sensor, flexible_plant};

fn sampled(h: &TimeHistory, name: &str, every: f64) -> Vec<f64> {
    let s = h.signal(name).unwrap();
    let dt = h.time[1] - h.time[0];
    let stride = (every / dt).round() as usize;
    s.iter().step_by(stride).copied().collect()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn study(title: &str, lp: &PowerLimitedLoop, cmd: &Command, amp: f64, duration: f64, output: &str) {
    let run = |h: f64, tol: f64, levels: usize| {
        let mut o = SimOptions::new(duration, h);
        o.series_tolerance = tol;
        o.bisection_levels = levels;
        let t0 = Instant::now();
        let sim = simulate_power_limited(lp, cmd, &o).unwrap();
        (sim, t0.elapsed().as_secs_f64())
    };
    let every = 1e-3;
    let (reference, _) = run(2.5e-5, 1e-17, 12);
    let r = sampled(&reference.history, output, every);
    let ri = sampled(&reference.history, "current", every);
    println!("\n### {title}\n");
    println!(
        "Reference: h = 2.5e-5 s, 12 bisection levels, series tolerance 1e-17; {} regime switches, voltage saturated {:.4} s, current limited {:.4} s. Errors on the common 1 ms grid.\n",
        reference.switches.len(),
        reference.voltage_saturated_time,
        reference.current_limited_time
    );
    println!(
        "| step h [s] | bisection levels K | series tolerance | max abs Δ{output} / step | max abs Δi [A] | switches | wall time (dev profile) [ms] |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (h, tol, levels) in [
        (1e-3, 1e-15, 0),
        (5e-4, 1e-15, 0),
        (1e-4, 1e-15, 0),
        (5e-5, 1e-15, 0),
        (1e-4, 1e-3, 0),
        (1e-4, 1e-6, 0),
        (1e-4, 1e-10, 0),
        (1e-4, 1e-15, 4),
        (1e-4, 1e-15, 8),
        (1e-4, 1e-15, 12),
    ] {
        let (sim, secs) = run(h, tol, levels);
        let e = max_diff(&sampled(&sim.history, output, every), &r) / amp;
        let ei = max_diff(&sampled(&sim.history, "current", every), &ri);
        println!(
            "| {h:e} | {levels} | {tol:e} | {e:.2e} | {ei:.2e} | {} | {:.2} |",
            sim.switches.len(),
            1e3 * secs
        );
    }
}

fn main() {
    let plot_dir = std::env::args().nth(1);
    let signals = LoopSignals {
        command_rate: Some("command_rate".into()),
        ..LoopSignals::default()
    };
    let small = PowerLimitedLoop::new(
        flexible_plant(&MOTOR, &FIN, Sensor::Transmission),
        &signals,
        PowerLimits {
            voltage_limit: 24.0,
            current_limit: 4.0,
            current_loop_bandwidth: None,
        },
    )
    .unwrap();
    let amp = 12f64.to_radians();
    study(
        "Test plant (5 states), 12° step, 24 V / 4 A, 0.03 s",
        &small,
        &Command::Step {
            amplitude: amp,
            start_time: 0.0,
        },
        amp,
        0.03,
        "transmission_angle",
    );
    let big =
        PowerLimitedLoop::new(aem_like::aem_like_plant(), &signals, PowerLimits::PAPER).unwrap();
    let amp = 15f64.to_radians();
    let cmd = Command::Step {
        amplitude: amp,
        start_time: 0.0,
    };
    study(
        "AEM1-sized plant (37 states), 15° step, 24 V / 10 A, 0.3 s",
        &big,
        &cmd,
        amp,
        0.3,
        "transmission_angle",
    );

    // Metrics of the AEM1-sized plant, linear and limited, 1° and 15°.
    println!(
        "\n### Step metrics of the AEM1-sized plant (transmission_angle, 0.3 s, h = 0.1 ms)\n"
    );
    println!(
        "| step | model | rise [ms] | settling 2 % [ms] | overshoot [%] | steady-state error [%] | V saturated [ms] | I limited [ms] | LCO |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let opts = SimOptions::new(0.3, 1e-4);
    for deg in [1.0f64, 15.0] {
        let amp = deg.to_radians();
        let cmd = Command::Step {
            amplitude: amp,
            start_time: 0.0,
        };
        let lin = big.simulate_unlimited(&cmd, &opts).unwrap();
        let lim = simulate_power_limited(&big, &cmd, &opts).unwrap();
        for (label, hist, limited) in [
            ("linear", &lin, None),
            ("limited", &lim.history, Some(&lim)),
        ] {
            let s = StepSummary::new(
                hist,
                limited,
                "transmission_angle",
                amp,
                &LimitCycleOptions::default(),
            )
            .unwrap();
            let m = s.metrics;
            let ms = |v: Option<f64>| {
                v.map(|x| format!("{:.1}", 1e3 * x))
                    .unwrap_or_else(|| "—".into())
            };
            let lco = s
                .lco
                .map(|l| {
                    format!(
                        "{:.3}° @ {:.0} Hz ({:?})",
                        l.amplitude_deg, l.frequency_hz, l.trend
                    )
                })
                .unwrap_or_else(|| "none".into());
            println!(
                "| {deg}° | {label} | {} | {} | {:.2} | {:.2} | {:.1} | {:.1} | {lco} |",
                ms(m.rise_time),
                ms(m.settling_time),
                m.overshoot_percent(),
                m.steady_state_error_percent(),
                1e3 * m.voltage_saturated_time,
                1e3 * m.current_limited_time
            );
        }
        if let Some(dir) = &plot_dir {
            let dir = std::path::Path::new(dir);
            std::fs::create_dir_all(dir).unwrap();
            let csv = dir.join(format!("limited_{deg}deg.csv"));
            asefin_core::io::write_atomic_with(&csv, |w| lim.history.write_csv(w)).unwrap();
            let summary = StepSummary::new(
                &lim.history,
                Some(&lim),
                "transmission_angle",
                amp,
                &LimitCycleOptions::default(),
            )
            .unwrap();
            let json = serde_json::to_vec_pretty(&summary).unwrap();
            asefin_core::io::write_atomic(&dir.join(format!("summary_{deg}deg.json")), &json)
                .unwrap();
        }
    }
}

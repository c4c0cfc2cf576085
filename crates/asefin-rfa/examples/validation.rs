//! Prints the validation tables of docs/validation.md (asefin-rfa section) and writes the fitted
//! coefficients: `cargo run -p asefin-rfa --example validation [OUT_DIR]` (`asefin rfa MODEL
//! --out DIR` draws the data-vs-fit plots).
#![allow(clippy::unwrap_used)]

#[path = "../tests/it/support/mod.rs"]
mod support;

use asefin_core::c64;
use asefin_rfa::{
    FitReport, MinimumStateFit, MinimumStateOptions, RogerFit, RogerOptions, default_lags,
    fit_minimum_state, fit_roger, optimize_lags,
};
use std::time::{Duration, Instant};
use support::{jones, max_relative_error, synthetic_gaf, theodorsen_fit_k, theodorsen_table};

fn fmt_lags(l: &[f64]) -> String {
    l.iter()
        .map(|b| format!("{b:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `dt` in milliseconds with `decimals` decimals.
fn millis(dt: Duration, decimals: usize) -> String {
    format!("{:.decimals$} ms", dt.as_secs_f64() * 1e3)
}

/// A row of the synthetic-GAF table: the fit's `roots`, aerodynamic `states`, errors,
/// `iterations` and `time`.
fn row(
    method: &str,
    roots: &[f64],
    states: usize,
    report: &FitReport,
    iterations: &str,
    time: &str,
) {
    // An empty time cell is written "| |".
    let time = if time.is_empty() {
        String::new()
    } else {
        format!("{time} ")
    };
    println!(
        "| {method} | {} | {states} | {:.3e} | {:.3e} | {iterations} | {time}|",
        fmt_lags(roots),
        report.max_error,
        report.rms_error,
    );
}

/// A Roger fit's row.
fn roger_row(method: &str, fit: &RogerFit, time: &str) {
    row(method, &fit.lags, fit.aero_states(), &fit.report, "-", time);
}

/// A minimum-state fit's row (its iterations, "(limit)" when it stopped unconverged).
fn minimum_state_row(method: &str, fit: &MinimumStateFit, time: &str) {
    let iterations = format!(
        "{}{}",
        fit.iterations,
        if fit.converged { "" } else { " (limit)" }
    );
    row(
        method,
        &fit.roots,
        fit.aero_states(),
        &fit.report,
        &iterations,
        time,
    );
}

fn main() {
    let plot_dir = std::env::args().nth(1);
    // Theodorsen's function.
    let k = theodorsen_fit_k();
    let q = theodorsen_table(&k);
    println!(
        "## Theodorsen C(k), fitted on {} samples over 0..2, errors on k = 0, 0.001, ..., 2\n",
        k.len()
    );
    println!("| approximation | lag roots β | lag coefficients | max rel. error | at k |");
    println!("|---|---|---|---|---|");
    let (e, at) = max_relative_error(jones);
    println!(
        "| R.T. Jones | 0.0455, 0.3 | -0.165, -0.335 | {:.3} % | {at:.3} |",
        100.0 * e
    );
    let row = |name: &str, fit: &RogerFit| {
        let (e, at) = max_relative_error(|k| fit.evaluate(c64::new(0.0, k))[(0, 0)]);
        let coef: Vec<f64> = fit.lag_coefficients().iter().map(|a| a[(0, 0)]).collect();
        println!(
            "| {name} (A1 = {:.5}, A2 = {:.5}) | {} | {} | {:.3} % | {at:.3} |",
            fit.a1()[(0, 0)],
            fit.a2()[(0, 0)],
            fmt_lags(&fit.lags),
            fmt_lags(&coef),
            100.0 * e
        );
    };
    row(
        "Roger, 2 lags",
        &fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.0455, 0.3])).unwrap(),
    );
    row(
        "Roger, 4 lags",
        &fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.01, 0.05, 0.2, 0.8])).unwrap(),
    );
    row(
        "Roger, 4 default lags",
        &fit_roger(&k, &q, &RogerOptions::default()).unwrap(),
    );
    let t = Instant::now();
    let best = optimize_lags(&k, &q, &RogerOptions::with_lags(vec![0.01, 0.05, 0.2, 0.8])).unwrap();
    let t_opt = t.elapsed();
    row("Roger, 4 optimized lags", &best);
    let best2 = optimize_lags(&k, &q, &RogerOptions::with_lags(vec![0.0455, 0.3])).unwrap();
    row("Roger, 2 optimized lags", &best2);
    println!(
        "\n(4-lag optimization: {:.1} ms)\n",
        t_opt.as_secs_f64() * 1e3
    );

    // Synthetic 6-mode GAF.
    let k = support::TYPICAL_K.to_vec();
    let q = synthetic_gaf(6, &k, 21);
    println!(
        "## Synthetic 6-mode GAF ({} reduced frequencies over 0..2)\n",
        k.len()
    );
    println!("| method | roots | aero states | max error | rms error | iterations | time |");
    println!("|---|---|---|---|---|---|---|");
    for n in [2usize, 4, 6] {
        let t = Instant::now();
        let fit = fit_roger(
            &k,
            &q,
            &RogerOptions::with_lags(default_lags(2.0, n).unwrap()),
        )
        .unwrap();
        roger_row("Roger", &fit, &millis(t.elapsed(), 2));
    }
    let t = Instant::now();
    let fit = optimize_lags(&k, &q, &RogerOptions::default()).unwrap();
    roger_row("Roger, optimized", &fit, &millis(t.elapsed(), 0));
    let mut ms_plot = None;
    for states in [2usize, 3, 4, 6, 8, 10, 12] {
        let t = Instant::now();
        let fit = fit_minimum_state(&k, &q, &MinimumStateOptions::with_states(states)).unwrap();
        minimum_state_row("minimum-state", &fit, &millis(t.elapsed(), 0));
        if states == 6 {
            ms_plot = Some(fit);
        }
    }
    // Minimum state with the roots of an optimized Roger fit (6 lags optimized, then used as
    // the 6 minimum-state roots).
    let t = Instant::now();
    let roger6 = optimize_lags(
        &k,
        &q,
        &RogerOptions::with_lags(default_lags(2.0, 6).unwrap()),
    )
    .unwrap();
    let fit = fit_minimum_state(
        &k,
        &q,
        &MinimumStateOptions::with_roots(roger6.lags.clone()),
    )
    .unwrap();
    let both = millis(t.elapsed(), 0);
    roger_row("Roger, 6 optimized lags", &roger6, "");
    minimum_state_row(
        "minimum-state, roots of the line above",
        &fit,
        &format!("{both} (both)"),
    );
    if let (Some(dir), Some(ms)) = (plot_dir, ms_plot) {
        let dir = std::path::PathBuf::from(dir);
        std::fs::create_dir_all(&dir).unwrap();
        let write = |name: &str, text: String| {
            asefin_core::io::write_atomic(&dir.join(name), text.as_bytes()).unwrap();
        };
        write(
            "minimum-state.json",
            serde_json::to_string_pretty(&ms).unwrap(),
        );
        let roger = fit_roger(&k, &q, &RogerOptions::default()).unwrap();
        write("roger.json", serde_json::to_string_pretty(&roger).unwrap());
        println!("\n{}", serde_json::to_string(&ms.report).unwrap());
        println!("wrote the coefficients to {}", dir.display());
    }
}

//! Prints the validation tables of docs/validation.md (asefin-rfa section) and writes the fitted
//! coefficients: `cargo run -p asefin-rfa --example validation [OUT_DIR]` (`asefin rfa MODEL
//! --out DIR` draws the data-vs-fit plots).
#![allow(clippy::unwrap_used)]

#[path = "../tests/it/support/mod.rs"]
mod support;

use asefin_core::{Mat, c64};
use asefin_rfa::{
    MinimumStateOptions, RogerOptions, default_lags, fit_minimum_state, fit_roger, optimize_lags,
};
use std::time::Instant;
use support::{jones, synthetic_gaf, theodorsen};

fn max_relative_error(model: impl Fn(f64) -> c64) -> (f64, f64) {
    (0..=2000)
        .map(|l| {
            let k = 0.001 * l as f64;
            let c = theodorsen(k);
            ((model(k) - c).norm() / c.norm(), k)
        })
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

fn fmt_lags(l: &[f64]) -> String {
    l.iter()
        .map(|b| format!("{b:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn main() {
    let plot_dir = std::env::args().nth(1);
    // Theodorsen's function.
    let mut k = vec![0.0, 0.01, 0.02];
    k.extend((1..=40).map(|l| 0.05 * l as f64));
    let q: Vec<Mat<c64>> = k
        .iter()
        .map(|&k| Mat::from_fn(1, 1, |_, _| theodorsen(k)))
        .collect();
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
    let row = |name: &str, fit: &asefin_rfa::RogerFit| {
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
        let dt = t.elapsed();
        println!(
            "| Roger | {} | {} | {:.3e} | {:.3e} | - | {:.2} ms |",
            fmt_lags(&fit.lags),
            fit.aero_states(),
            fit.report.max_error,
            fit.report.rms_error,
            dt.as_secs_f64() * 1e3
        );
    }
    let t = Instant::now();
    let fit = optimize_lags(&k, &q, &RogerOptions::default()).unwrap();
    let dt = t.elapsed();
    println!(
        "| Roger, optimized | {} | {} | {:.3e} | {:.3e} | - | {:.0} ms |",
        fmt_lags(&fit.lags),
        fit.aero_states(),
        fit.report.max_error,
        fit.report.rms_error,
        dt.as_secs_f64() * 1e3
    );
    let mut ms_plot = None;
    for states in [2usize, 3, 4, 6, 8, 10, 12] {
        let t = Instant::now();
        let ms = fit_minimum_state(&k, &q, &MinimumStateOptions::with_states(states)).unwrap();
        let dt = t.elapsed();
        println!(
            "| minimum-state | {} | {} | {:.3e} | {:.3e} | {}{} | {:.0} ms |",
            fmt_lags(&ms.roots),
            ms.aero_states(),
            ms.report.max_error,
            ms.report.rms_error,
            ms.iterations,
            if ms.converged { "" } else { " (limit)" },
            dt.as_secs_f64() * 1e3
        );
        if states == 6 {
            ms_plot = Some(ms);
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
    let ms = fit_minimum_state(
        &k,
        &q,
        &MinimumStateOptions::with_roots(roger6.lags.clone()),
    )
    .unwrap();
    let dt = t.elapsed();
    println!(
        "| Roger, 6 optimized lags | {} | {} | {:.3e} | {:.3e} | - | |",
        fmt_lags(&roger6.lags),
        roger6.aero_states(),
        roger6.report.max_error,
        roger6.report.rms_error
    );
    println!(
        "| minimum-state, roots of the line above | {} | {} | {:.3e} | {:.3e} | {}{} | {:.0} ms (both) |",
        fmt_lags(&ms.roots),
        ms.aero_states(),
        ms.report.max_error,
        ms.report.rms_error,
        ms.iterations,
        if ms.converged { "" } else { " (limit)" },
        dt.as_secs_f64() * 1e3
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

//! Benchmark of the full doublet-lattice pipeline (steady + oscillatory AIC, LU solve, GAF of
//! the rigid plunge/pitch modes) on the PanelAero comparison wing (see panelaero_compare.py):
//! trapezoid root chord 1 m, tip chord 0.5 m, span 2 m, LE sweep 30°, no reflection, M = 0.75,
//! b_ref = 0.5 m, k = 0.1 … 1.0 (10 values).
//!
//! `cargo bench -p asefin-aero --bench dlm` prints medians for 800 boxes at 10 k and the scaling
//! to 3000 boxes; `cargo bench -p asefin-aero --bench dlm -- --json NC NS` prints the
//! coefficients for a side-by-side comparison with `python3 benches/panelaero_compare.py NC NS quartic`.
#![allow(clippy::unwrap_used)]

use asefin_aero::dlm::{RigidCoefficientTable, rigid_coefficients};
use asefin_aero::{AeroModel, LiftingSurface};
use std::time::Instant;

fn wing(nc: usize, ns: usize) -> AeroModel {
    let s = LiftingSurface::trapezoid(1.0, 0.5, 2.0, 30f64.to_radians(), 0.0, nc, ns);
    AeroModel::new(vec![s], false).unwrap()
}

fn frequencies(n: usize) -> Vec<f64> {
    (1..=n).map(|i| 0.1 * i as f64).collect()
}

/// Process CPU time (user + system) \[s\] from /proc/self/stat (Linux; 0 elsewhere).
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let fields: Vec<&str> = stat
        .rsplit(')')
        .next()
        .unwrap_or("")
        .split_whitespace()
        .collect();
    let ticks = |i: usize| {
        fields
            .get(i)
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    (ticks(11) + ticks(12)) / 100.0
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .unwrap_or_default()
        .split_whitespace()
        .take(3)
        .collect::<Vec<_>>()
        .join(" ")
}

fn run(model: &AeroModel, ks: &[f64]) -> (f64, RigidCoefficientTable) {
    let t = Instant::now();
    let table = rigid_coefficients(model, 0.75, 0.5, 0.25, ks).unwrap();
    (t.elapsed().as_secs_f64(), table)
}

/// Wall and CPU seconds of one run.
fn run_timed(model: &AeroModel, ks: &[f64]) -> (f64, f64) {
    let c = cpu_seconds();
    let (wall, _) = run(model, ks);
    (wall, cpu_seconds() - c)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(p) = args.iter().position(|a| a == "--json-v") {
        let nc: usize = args[p + 1].parse().unwrap();
        let ns: usize = args[p + 2].parse().unwrap();
        let g: f64 = args[p + 3].parse::<f64>().unwrap().to_radians();
        let right = LiftingSurface::trapezoid(1.0, 0.5, 2.0, 30f64.to_radians(), g, nc, ns);
        let t = right.tip_leading_edge;
        let left = LiftingSurface {
            root_leading_edge: [t[0], -t[1], t[2]],
            root_chord: 0.5,
            tip_leading_edge: [0.0; 3],
            tip_chord: 1.0,
            chordwise: asefin_aero::Divisions::Uniform(nc),
            spanwise: asefin_aero::Divisions::Uniform(ns),
        };
        let model = AeroModel::new(vec![right, left], false).unwrap();
        let (_, table) = run(&model, &frequencies(10));
        println!("{}", serde_json::to_string_pretty(&table).unwrap());
        return;
    }
    if let Some(p) = args.iter().position(|a| a == "--json") {
        let nc: usize = args[p + 1].parse().unwrap();
        let ns: usize = args[p + 2].parse().unwrap();
        let (secs, table) = run(&wing(nc, ns), &frequencies(10));
        eprintln!("{} boxes, 10 k: {secs:.3} s", nc * ns);
        println!("{}", serde_json::to_string_pretty(&table).unwrap());
        return;
    }
    let threads = rayon::current_num_threads();
    println!(
        "asefin-aero benchmark: {threads} rayon threads, load average {}",
        load_average()
    );
    let ks = frequencies(10);
    let model = wing(20, 40);
    let runs: Vec<(f64, f64)> = (0..7).map(|_| run_timed(&model, &ks)).collect();
    println!(
        "800 boxes (20 x 40), 10 reduced frequencies, AIC + LU + GAF: median wall {:.3} s, median CPU {:.2} s (wall runs {:?})",
        median(runs.iter().map(|r| r.0).collect()),
        median(runs.iter().map(|r| r.1).collect()),
        runs.iter()
            .map(|r| (r.0 * 1000.0).round() / 1000.0)
            .collect::<Vec<_>>()
    );
    let fin = AeroModel::new(
        vec![LiftingSurface::trapezoid(
            0.2,
            0.1,
            0.15,
            30f64.to_radians(),
            0.0,
            8,
            12,
        )],
        true,
    )
    .unwrap();
    let k14 = [
        0.0, 0.01, 0.03, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.5, 2.0,
    ];
    let runs: Vec<(f64, f64)> = (0..7).map(|_| run_timed(&fin, &k14)).collect();
    println!(
        "reference fin 8 x 12 boxes + root reflection, 14 reduced frequencies: median wall {:.4} s",
        median(runs.iter().map(|r| r.0).collect())
    );
    println!("scaling, 10 reduced frequencies (wall / CPU seconds):");
    for (nc, ns) in [(10, 20), (20, 40), (30, 60), (40, 75)] {
        let model = wing(nc, ns);
        let (wall, cpu) = run_timed(&model, &ks);
        println!(
            "  {:5} boxes: {wall:.3} s / {cpu:.2} s   (load {})",
            nc * ns,
            load_average()
        );
    }
}

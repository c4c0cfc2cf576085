//! Timing breakdown of the benchmark wing of `benches/dlm.rs` (NC × NS boxes, default 20 × 40 =
//! 800): steady AIC, the oscillatory increments of NK reduced frequencies (default 10) assembled
//! together (the kernel), and one complex LU on one thread (as `compute_gaf` runs them, one per
//! frequency in parallel).
//!
//! `NK=10 NC=40 NS=75 cargo run --release -p asefin-aero --example profile_aic`
#![allow(clippy::unwrap_used, missing_docs)]
use asefin_aero::dlm::*;
use asefin_aero::*;
use std::time::Instant;

fn main() {
    let env = |name: &str, default: usize| -> usize {
        std::env::var(name).map_or(default, |v| v.parse().unwrap())
    };
    let (nc, ns) = (env("NC", 20), env("NS", 40));
    let s = LiftingSurface::trapezoid(1.0, 0.5, 2.0, 30f64.to_radians(), 0.0, nc, ns);
    let m = AeroModel::new(vec![s], false).unwrap();
    let nk = env("NK", 10);
    let ks: Vec<f64> = (1..=nk).map(|i| 0.1 * i as f64).collect();
    asefin_core::use_sequential_linear_algebra();
    for _ in 0..3 {
        let t = Instant::now();
        let d0 = steady_aic(&m, 0.75).unwrap();
        let t1 = t.elapsed();
        let incs = oscillatory_aic_increments(&m, 0.75, &ks, 0.5).unwrap();
        let t2 = t.elapsed();
        let mut d = incs[0].clone();
        for j in 0..d.ncols() {
            for i in 0..d.nrows() {
                d[(i, j)].re += d0[(i, j)];
            }
        }
        let lu = asefin_core::linalg::ComplexLu::factor(d.as_ref(), "AIC").unwrap();
        let t3 = t.elapsed();
        println!(
            "steady {:?}, {nk} increments {:?}, one LU {:?} (n = {})",
            t1,
            t2 - t1,
            t3 - t2,
            lu.dim()
        );
    }
}

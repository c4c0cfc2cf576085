//! Timing of the fits on a typical table: 6 modes, 12 reduced frequencies over 0 … 2.
//! `cargo bench -p asefin-rfa`.
#![allow(clippy::unwrap_used, missing_docs)]

#[path = "../tests/it/support/mod.rs"]
mod support;

use asefin_rfa::{
    MinimumStateOptions, RogerOptions, default_lags, fit_minimum_state, fit_roger, optimize_lags,
};

fn main() {
    if std::env::var_os("RFA_BENCH_SEQUENTIAL").is_some() {
        asefin_core::use_sequential_linear_algebra();
    }
    divan::main();
}

fn table() -> (Vec<f64>, Vec<asefin_core::Mat<asefin_core::c64>>) {
    let k = support::TYPICAL_K.to_vec();
    let q = support::synthetic_gaf(6, &k, 21);
    (k, q)
}

#[divan::bench]
fn roger_4_lags(bencher: divan::Bencher) {
    let (k, q) = table();
    let opts = RogerOptions::with_lags(default_lags(2.0, 4).unwrap());
    bencher.bench(|| fit_roger(&k, &q, &opts).unwrap());
}

#[divan::bench(sample_count = 10)]
fn roger_optimize_4_lags(bencher: divan::Bencher) {
    let (k, q) = table();
    bencher.bench(|| optimize_lags(&k, &q, &RogerOptions::default()).unwrap());
}

#[divan::bench(args = [4, 6], sample_count = 10)]
fn minimum_state_100_iterations(bencher: divan::Bencher, states: usize) {
    let (k, q) = table();
    let opts = MinimumStateOptions::with_states(states).iterations(100, 0.0);
    bencher.bench(|| fit_minimum_state(&k, &q, &opts).unwrap());
}

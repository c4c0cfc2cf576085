//! Eigenvalues of random dense matrices: asefin-core's `linalg::eigenvalues` (isolation,
//! balancing, own Hessenberg–Francis QR up to 96 states) against faer's `Mat::eigenvalues`, at
//! the sizes of the fin's state matrices.
//!
//! Run: `cargo bench -p asefin-core --bench eigenvalues`.
#![allow(clippy::unwrap_used, missing_docs)]

use asefin_core::{Mat, linalg};

const SIZES: [usize; 6] = [10, 20, 30, 40, 60, 96];

fn main() {
    divan::main();
}

/// A dense matrix with pseudo-random entries in [−0.5, 0.5) (no zero rows or columns, so no
/// state is isolated).
fn matrix(n: usize) -> Mat<f64> {
    Mat::from_fn(n, n, |i, j| {
        let x = (i as f64 * 12.9898 + j as f64 * 78.233).sin() * 43758.5453;
        x - x.floor() - 0.5
    })
}

#[divan::bench(args = SIZES)]
fn asefin_core(bencher: divan::Bencher, n: usize) {
    let a = matrix(n);
    bencher.bench_local(|| linalg::eigenvalues(a.as_ref(), "a").unwrap());
}

#[divan::bench(args = SIZES)]
fn faer(bencher: divan::Bencher, n: usize) {
    let a = matrix(n);
    bencher.bench_local(|| a.eigenvalues().unwrap());
}

//! Benchmarks: sweeps of 10 000 dynamic pressures at sea-level density on the sweep runner with
//! 1 and 2 rayon threads.
//!
//! - `reference_fin`: the reference fin from its committed fixtures (1 hinge + 5 elastic
//!   modes, 4 Roger lags → hinge-held Karpel state space of 2·5 + 4·5 + 4 = 34 states),
//!   assembled per point by asefin-statespace's `AeroelasticModel::state_space` exactly as a study
//!   point would, then [`spectral_abscissa`] (the 4 hinge-moment lag states are isolated, 30
//!   go to the dense solver).
//! - the study's own work per point (the aeroelastic poles and the AEM1 and AEM2 closed loops
//!   with the PD the pipeline designs) is the facade's `benches/stability_point.rs`, and the
//!   whole `asefin sweep` against numpy is `crates/asefin/benches/sweep_compare.py`.
//! - `dense_35_states`: 5 modes, 5 lags, 35 fully coupled states, A(U) = A₀ + U A₁ + U² A₂ and
//!   all eigenvalues by the dense solver (no isolation possible), for comparison.
//! - `reference_fin_coupled_eigenvalues_*`: the eigenvalue solve alone on 100 of the reference
//!   fin's coupled 30-state matrices, asefin-core's QR against faer's solver.
//!
//! Run: `cargo bench -p asefin-analysis --bench sweep`.
#![allow(clippy::unwrap_used, missing_docs)]

use asefin_analysis::{run_sweep_with_threads, spectral_abscissa};
use asefin_core::{Mat, linalg};
use asefin_rfa::{RationalApproximation, RfaModel};
use asefin_statespace::{AeroelasticModel, FlightCondition, StructuralPartition};
use asefin_testing::random::Lcg;

/// The reference fin itself, from its committed fixtures (`cargo xtask fixtures`): the modal
/// model (1 hinge + 5 elastic modes) and its Roger RFA, so the benchmark measures the
/// model a user's study sweeps.
fn reference_fin() -> AeroelasticModel {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let modal = asefin_modal::ModalModel::from_json_str(&read("reference-fin.modes.json")).unwrap();
    let fit: asefin_rfa::RogerFit = serde_json::from_str(&read("reference-fin.rfa.json")).unwrap();
    let gaf = asefin_aero::GafTable::from_json_str(&read("reference-fin.gaf.json")).unwrap();
    let st = StructuralPartition::from_modal(&modal, None);
    AeroelasticModel::new(st, RfaModel::Roger(Box::new(fit)), gaf.reference_semichord).unwrap()
}

#[divan::bench(args = [1, 2], sample_count = 3, sample_size = 1)]
fn reference_fin_10000_dynamic_pressures(bencher: divan::Bencher, threads: usize) {
    let fin = reference_fin();
    let lag_count = fin.rfa().roots().len();
    let qs = dynamic_pressures();
    let point = |&q: &f64| {
        let flight = FlightCondition::new(DENSITY, (2.0 * q / DENSITY).sqrt()).unwrap();
        let a = fin.state_space(&flight).unwrap().a;
        spectral_abscissa(a.as_ref()).unwrap()
    };
    let flight = FlightCondition::new(DENSITY, 100.0).unwrap();
    assert_eq!(
        fin.state_space(&flight).unwrap().nstates(),
        2 * 5 + (5 + 1) * lag_count
    );
    bencher.bench_local(|| run_sweep_with_threads(threads, &qs, point, None).unwrap());
}

/// The coupled part of the reference fin's state matrix at 100 of the sweep's dynamic
/// pressures: the leading 2·5 + 5·N states (the N hinge-moment lag states come last and feed
/// nothing back, so the sweep's isolation removes them).
fn reference_fin_coupled_matrices() -> Vec<Mat<f64>> {
    let fin = reference_fin();
    let lag_count = fin.rfa().roots().len();
    dynamic_pressures()
        .iter()
        .step_by(100)
        .map(|&q| {
            let flight = FlightCondition::new(DENSITY, (2.0 * q / DENSITY).sqrt()).unwrap();
            let a = fin.state_space(&flight).unwrap().a;
            let m = a.nrows() - lag_count;
            Mat::from_fn(m, m, |i, j| a[(i, j)])
        })
        .collect()
}

/// Eigenvalues of the reference fin's coupled 30-state matrices (100 per iteration): asefin-core's
/// own QR, as the sweep uses it.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn reference_fin_coupled_eigenvalues_asefin_core(bencher: divan::Bencher) {
    let mats = reference_fin_coupled_matrices();
    bencher.bench_local(|| {
        mats.iter()
            .map(|a| linalg::eigenvalues(a.as_ref(), "a").unwrap().len())
            .sum::<usize>()
    });
}

/// The same matrices with faer's general eigenvalue solver, for comparison.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn reference_fin_coupled_eigenvalues_faer(bencher: divan::Bencher) {
    let mats = reference_fin_coupled_matrices();
    bencher.bench_local(|| {
        mats.iter()
            .map(|a| a.eigenvalues().unwrap().len())
            .sum::<usize>()
    });
}

const MODES: usize = 5;
const LAGS: [f64; 5] = [0.1, 0.3, 0.7, 1.5, 3.0];
const DENSITY: f64 = 1.225;
const SEMICHORD: f64 = 0.075;

/// A(U) = a0 + U a1 + U² a2 of the Karpel form with random (seeded) RFA matrices.
struct Model {
    a0: Mat<f64>,
    a1: Mat<f64>,
    a2: Mat<f64>,
}

fn model() -> Model {
    let n = MODES;
    let nl = LAGS.len();
    let size = 2 * n + n * nl;
    let mut rng = Lcg(7);
    let omega = [600.0, 1300.0, 2500.0, 3800.0, 5200.0];
    let rfa: Vec<Mat<f64>> = (0..3 + nl).map(|_| rng.scaled_matrix(n, n, 1e-3)).collect();
    // M̄ = I − (ρb²/2) A2 (fixed density), inverted once.
    let mbar = Mat::from_fn(n, n, |i, j| {
        f64::from(u8::from(i == j)) - 0.5 * DENSITY * SEMICHORD * SEMICHORD * rfa[2][(i, j)]
    });
    let minv = linalg::solve(mbar.as_ref(), Mat::<f64>::identity(n, n).as_ref(), "M bar").unwrap();
    let mut a0 = Mat::zeros(size, size);
    let mut a1 = Mat::zeros(size, size);
    let mut a2 = Mat::zeros(size, size);
    for i in 0..n {
        a0[(i, n + i)] = 1.0;
    }
    for i in 0..n {
        for j in 0..n {
            // −M̄⁻¹K, −M̄⁻¹C with C = 2ζω, ζ = 0.02 (constant part)
            a0[(n + i, j)] = -minv[(i, j)] * omega[j] * omega[j];
            a0[(n + i, n + j)] = -minv[(i, j)] * 0.04 * omega[j];
            // + M̄⁻¹ (ρbU/2) A1 (∝ U), + M̄⁻¹ (ρ/2) A0 U² and q M̄⁻¹ on the lags (∝ U²)
            let mut s1 = 0.0;
            let mut s0 = 0.0;
            for k in 0..n {
                s1 += minv[(i, k)] * rfa[1][(k, j)];
                s0 += minv[(i, k)] * rfa[0][(k, j)];
            }
            a1[(n + i, n + j)] = 0.5 * DENSITY * SEMICHORD * s1;
            a2[(n + i, j)] = 0.5 * DENSITY * s0;
            for l in 0..nl {
                a2[(n + i, 2 * n + l * n + j)] = 0.5 * DENSITY * minv[(i, j)];
            }
        }
    }
    for l in 0..nl {
        for i in 0..n {
            for j in 0..n {
                a0[(2 * n + l * n + i, n + j)] = rfa[3 + l][(i, j)];
            }
            a1[(2 * n + l * n + i, 2 * n + l * n + i)] = -LAGS[l] / SEMICHORD;
        }
    }
    Model { a0, a1, a2 }
}

fn dynamic_pressures() -> Vec<f64> {
    (0..10_000).map(|i| 1.0e3 + 30.0 * i as f64).collect()
}

fn max_real_part(m: &Model, q: f64) -> f64 {
    let u = (2.0 * q / DENSITY).sqrt();
    let a = Mat::from_fn(m.a0.nrows(), m.a0.ncols(), |i, j| {
        m.a0[(i, j)] + u * m.a1[(i, j)] + u * u * m.a2[(i, j)]
    });
    linalg::eigenvalues(a.as_ref(), "aeroelastic A")
        .unwrap()
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

#[divan::bench(args = [1, 2], sample_count = 3, sample_size = 1)]
fn dense_35_states_10000_dynamic_pressures(bencher: divan::Bencher, threads: usize) {
    let m = model();
    let qs = dynamic_pressures();
    assert_eq!(m.a0.nrows(), 35);
    bencher.bench_local(|| {
        run_sweep_with_threads(threads, &qs, |&q| max_real_part(&m, q), None).unwrap()
    });
}

fn main() {
    divan::main();
}

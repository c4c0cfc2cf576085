//! Benchmark: where one Monte Carlo sample of the reference fin spends its time, stage by stage
//! (each stage timed on a pipeline whose earlier stages are already built):
//!
//! - `modes`: finite-element assembly and the elastic modes (`Pipeline::modal`);
//! - `gaf_reused`: the GAF table from the study's shared doublet-lattice factors (spline of the
//!   modes onto the boxes, downwash, back-substitution, integration);
//! - `rfa`: the Roger fit of the table;
//! - `aeroelastic_model`: the structural partition and the checked aeroelastic model;
//! - `flutter_tracked`: the tracked root locus (eigenvectors, mode tracking) over the study's
//!   25 speeds, 150–330 m/s, every crossing refined;
//! - `flutter_first_crossing`: the eigenvalues-only first-crossing search on the same grid
//!   (what a study's `flutter` analysis runs);
//! - `margins`: the study's `margins` analysis at the `[flight]` condition (the aeroelastic
//!   state space once, the rigid, AEM1 and AEM2 loops, the margins of each);
//! - `sample`: one whole `flutter` sample as a study runs it.
//!
//! faer runs sequentially, as inside a study's parallel sweep. Run:
//! `cargo bench -p asefin --bench montecarlo_stages` (or `--profile dev` for a quick look).
#![allow(clippy::unwrap_used, missing_docs)]

use asefin::Pipeline;
use asefin::analyses::{self, VelocityGrid};
use asefin::model::ModelFile;
use asefin_analysis::FlutterMethod;
use std::sync::Arc;

fn main() {
    // As inside a study's parallel sweep (`run_sweep`): faer on the calling thread.
    asefin_core::use_sequential_linear_algebra();
    divan::main();
}

const GRID: VelocityGrid = VelocityGrid {
    start: 150.0,
    stop: 330.0,
    count: 25,
};

fn model() -> ModelFile {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    ModelFile::from_path(&path).unwrap()
}

fn factors() -> Arc<asefin_aero::dlm::DlmFactors> {
    Arc::new(Pipeline::new(model()).dlm_factors().unwrap())
}

/// A pipeline sharing `f`, with `built` stages done: 0 none, 1 modes, 2 GAF, 3 RFA,
/// 4 aeroelastic model.
fn pipeline(f: &Arc<asefin_aero::dlm::DlmFactors>, built: usize) -> Pipeline {
    let p = Pipeline::new(model()).with_dlm_factors(Arc::clone(f));
    if built >= 1 {
        p.modal().unwrap();
    }
    if built >= 2 {
        p.gaf().unwrap();
    }
    if built >= 3 {
        p.rfa().unwrap();
    }
    if built >= 4 {
        p.aeroelastic_model().unwrap();
    }
    p
}

/// Times `stage` on a fresh pipeline with its first `built` stages built (the pipeline is
/// dropped inside the timing, the stage's result outside).
fn bench_stage<O>(bencher: divan::Bencher, built: usize, stage: impl Fn(&Pipeline) -> O + Sync) {
    let f = factors();
    bencher
        .with_inputs(|| pipeline(&f, built))
        .bench_values(|p| stage(&p));
}

#[divan::bench(sample_count = 20)]
fn modes(bencher: divan::Bencher) {
    bench_stage(bencher, 0, |p| p.modal().map(|_| ()).unwrap());
}

#[divan::bench(sample_count = 20)]
fn gaf_reused(bencher: divan::Bencher) {
    bench_stage(bencher, 1, |p| p.gaf().map(|_| ()).unwrap());
}

#[divan::bench(sample_count = 20)]
fn rfa(bencher: divan::Bencher) {
    bench_stage(bencher, 2, |p| p.rfa().map(|_| ()).unwrap());
}

#[divan::bench(sample_count = 20)]
fn aeroelastic_model(bencher: divan::Bencher) {
    bench_stage(bencher, 3, |p| p.aeroelastic_model().map(|_| ()).unwrap());
}

#[divan::bench(sample_count = 20)]
fn flutter_tracked(bencher: divan::Bencher) {
    bench_stage(bencher, 4, |p| {
        divan::black_box(analyses::flutter(p, FlutterMethod::StateSpace, &GRID).unwrap())
    });
}

#[divan::bench(sample_count = 20)]
fn flutter_first_crossing(bencher: divan::Bencher) {
    bench_stage(bencher, 4, |p| {
        divan::black_box(analyses::first_flutter(p, &GRID).unwrap())
    });
}

#[divan::bench(sample_count = 20)]
fn sample(bencher: divan::Bencher) {
    bench_stage(bencher, 0, |p| {
        divan::black_box(analyses::first_flutter(p, &GRID).unwrap());
    });
}

#[divan::bench(sample_count = 20)]
fn margins(bencher: divan::Bencher) {
    use asefin_actuator::topology::Topology;
    bench_stage(bencher, 4, |p| {
        let flight = p.flight().unwrap();
        let aero = p.aeroelastic_at(&flight).unwrap();
        for t in [Topology::Rigid, Topology::Aem1, Topology::Aem2] {
            let lp = p.topology_with(t, &flight, Some(&aero)).unwrap();
            let s = asefin_analysis::loop_stability(
                &lp.forward_path,
                &asefin_analysis::MarginOptions::default(),
            )
            .unwrap();
            divan::black_box(s);
        }
    });
}

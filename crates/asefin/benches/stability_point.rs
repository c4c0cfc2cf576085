//! Benchmark: where one stability point of `asefin sweep` (`analyses = ["stability"]`, the
//! study `fixtures/studies/dynamic-pressure-10000.toml`) spends its time, stage by stage, on the
//! reference fin at sea level, q = 150 kPa:
//!
//! - `aeroelastic_state_space`: the hinge-held Karpel state space at the point;
//! - `aeroelastic_poles`: its eigenvalues;
//! - `loop_assembly`: the AEM1 and AEM2 loops built whole (closed loop and forward path, every
//!   output), and `loop_poles` their poles;
//! - `closed_loop_poles`: the poles-only loop a stability point builds (no forward path, one
//!   output) and its poles;
//! - `point`: the whole point as the study computes it.
//!
//! faer runs sequentially, as inside a study's parallel sweep. Run:
//! `cargo bench -p asefin --bench stability_point`.
//!
//! With `ASEFIN_DUMP_STATE_MATRICES=DIR` it writes instead the state matrices of the study's
//! 10 000 points (`aeroelastic.f64`, `aem1.f64`, `aem2.f64`: little-endian f64, point by point,
//! each n × n row-major, n in `shapes.txt`) for `benches/sweep_compare.py`, which gives numpy the
//! same eigenvalue work.
#![allow(clippy::unwrap_used, missing_docs)]

use asefin::Pipeline;
use asefin::model::ModelFile;
use asefin_actuator::topology::Topology;
use asefin_statespace::FlightCondition;

fn main() {
    asefin_core::use_sequential_linear_algebra();
    if let Some(dir) = std::env::var_os("ASEFIN_DUMP_STATE_MATRICES") {
        dump_state_matrices(std::path::Path::new(&dir));
        return;
    }
    divan::main();
}

/// The state matrices of the points of `fixtures/studies/dynamic-pressure-10000.toml`
/// (q = 1000 + 30 i Pa, i < 10 000, sea level) written to `dir`.
fn dump_state_matrices(dir: &std::path::Path) {
    use std::io::Write;
    std::fs::create_dir_all(dir).unwrap();
    let p = pipeline();
    let names = ["aeroelastic", "aem1", "aem2"];
    let mut files: Vec<_> = names
        .iter()
        .map(|n| {
            std::io::BufWriter::new(std::fs::File::create(dir.join(format!("{n}.f64"))).unwrap())
        })
        .collect();
    let mut orders = [0; 3];
    for i in 0..10_000 {
        let q = 1000.0 + 30.0 * i as f64;
        let f = FlightCondition::new(1.225, (2.0 * q / 1.225f64).sqrt()).unwrap();
        let aero = p.aeroelastic_at(&f).unwrap();
        let m1 = p
            .topology_with(Topology::Aem1, &f, Some(&aero))
            .unwrap()
            .closed_loop
            .a;
        let m2 = p
            .topology_with(Topology::Aem2, &f, Some(&aero))
            .unwrap()
            .closed_loop
            .a;
        for (k, a) in [&aero.a, &m1, &m2].into_iter().enumerate() {
            orders[k] = a.nrows();
            for r in 0..a.nrows() {
                for c in 0..a.ncols() {
                    files[k].write_all(&a[(r, c)].to_le_bytes()).unwrap();
                }
            }
        }
    }
    let shapes: String = names
        .iter()
        .zip(orders)
        .map(|(n, o)| format!("{n} 10000 {o}\n"))
        .collect();
    std::fs::write(dir.join("shapes.txt"), shapes).unwrap();
}

fn pipeline() -> Pipeline {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let p = Pipeline::new(ModelFile::from_path(&path).unwrap());
    p.aeroelastic_model().unwrap();
    p.actuator_parameters().unwrap();
    p
}

fn flight() -> FlightCondition {
    let q = 150e3;
    FlightCondition::new(1.225, (2.0 * q / 1.225f64).sqrt()).unwrap()
}

#[divan::bench]
fn aeroelastic_state_space(bencher: divan::Bencher) {
    let (p, f) = (pipeline(), flight());
    bencher.bench_local(|| p.aeroelastic_at(&f).unwrap());
}

#[divan::bench]
fn aeroelastic_poles(bencher: divan::Bencher) {
    let (p, f) = (pipeline(), flight());
    let aero = p.aeroelastic_at(&f).unwrap();
    bencher.bench_local(|| asefin_statespace::poles(&aero).unwrap());
}

#[divan::bench(args = [Topology::Aem1, Topology::Aem2])]
fn loop_assembly(bencher: divan::Bencher, t: Topology) {
    let (p, f) = (pipeline(), flight());
    let aero = p.aeroelastic_at(&f).unwrap();
    bencher.bench_local(|| p.topology_with(t, &f, Some(&aero)).unwrap());
}

#[divan::bench(args = [Topology::Aem1, Topology::Aem2])]
fn loop_poles(bencher: divan::Bencher, t: Topology) {
    let (p, f) = (pipeline(), flight());
    let aero = p.aeroelastic_at(&f).unwrap();
    let lp = p.topology_with(t, &f, Some(&aero)).unwrap();
    eprintln!("{t:?}: {} states", lp.closed_loop.nstates());
    bencher.bench_local(|| lp.max_pole_real_part().unwrap());
}

#[divan::bench(args = [Topology::Aem1, Topology::Aem2])]
fn closed_loop_poles(bencher: divan::Bencher, t: Topology) {
    let (p, f) = (pipeline(), flight());
    let aero = p.aeroelastic_at(&f).unwrap();
    bencher.bench_local(|| p.closed_loop_poles_with(t, &f, Some(&aero)).unwrap());
}

#[divan::bench]
fn point(bencher: divan::Bencher) {
    let (p, f) = (pipeline(), flight());
    bencher.bench_local(|| {
        let aero = p.aeroelastic_at(&f).unwrap();
        let a = asefin_statespace::poles(&aero).unwrap().len();
        let m1 = p
            .closed_loop_poles_with(Topology::Aem1, &f, Some(&aero))
            .unwrap();
        let m2 = p
            .closed_loop_poles_with(Topology::Aem2, &f, Some(&aero))
            .unwrap();
        (a, m1.len(), m2.len())
    });
}

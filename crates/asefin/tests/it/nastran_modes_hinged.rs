//! The ZAERO-style path with a hinge (`[structure] modes`): the reference fin's own SOL 103
//! results with its transmission output free (asefin's basis turned into the M-orthonormal
//! free-hinge eigenvectors of the same span, written by this test as a punch file and as f06
//! pages, with the deck `asefin export nastran` writes), read back through `modes = ...` with
//! the hinge named by its grid and component. Independent truth: the model file's own
//! pipeline. Undamped, flutter is invariant under the change of basis between the two, so the
//! p-k and root-locus flutter speeds agree to the printed digits of the files, and so do the
//! AEM1 and AEM2 closed-loop poles at `[flight]` (the hinge coordinate, its coupling and the
//! fin-root rotation carried over). Modal damping is not invariant: 2 % on Nastran's hinge-free
//! modes is another damping matrix than 2 % on asefin's hinge-held ones, and moves the flutter
//! speed by 0.7 %.
#![allow(clippy::unwrap_used)]

use super::nastran_export::model_on_deck;
use asefin::Pipeline;
use asefin::analyses::{self, VelocityGrid};
use asefin::model::ModelFile;
use asefin::nastran::export::{SHAFT_TOP_GRID, TRANSMISSION_GRID};
use asefin::nastran::export_decks;
use asefin_actuator::topology::Topology;
use asefin_analysis::FlutterMethod;
use asefin_nastran::FieldFormat;
use asefin_nastran::modes_file::{NastranModes, write_f06, write_punch};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The reference fin's model file with its modal damping ratio `zeta`, and its pipeline.
fn reference(zeta: f64) -> (String, Pipeline) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let text = std::fs::read_to_string(&path).unwrap().replace(
        "damping_ratio = 0.02 ",
        &format!("damping_ratio = {zeta:?} "),
    );
    let p = Pipeline::new(ModelFile::from_toml_str(&text, "reference-fin.toml").unwrap());
    assert!((p.modal().unwrap().elastic_damping_ratios()[0] - zeta).abs() < 1e-9);
    (text, p)
}

/// The free-hinge modes of `p`'s basis: the eigenvectors X of K x = ω² M x (6 × 6, X M X = I)
/// turn asefin's shapes (hinge column, elastic columns) into physical grid vectors, the plate's
/// w and slopes as T3, R1 = ∂w/∂y, R2 = −∂w/∂x, the shaft top and the transmission output
/// their rotation about y.
fn free_hinge_modes(p: &Pipeline) -> NastranModes {
    let modal = p.modal().unwrap();
    let (m, k) = (modal.modal_mass(), modal.modal_stiffness());
    let eig = asefin_core::linalg::symmetric_generalized_eigen(k.as_ref(), m.as_ref()).unwrap();
    let x = &eig.eigenvectors;
    let n = m.nrows();
    let (w, dx, dy) = (modal.shape_w(), modal.shape_dw_dx(), modal.shape_dw_dy());
    // The sign of ζ_c against Nastran's R2: the hinge column's slope is −R2 per unit ζ_c.
    let s = -dx[(0, 0)];
    assert!((s.abs() - 1.0).abs() < 1e-12, "unit hinge slope, {s}");
    let physical = |column: &dyn Fn(usize) -> [f64; 6]| -> Vec<[f64; 6]> {
        (0..n)
            .map(|mode| {
                let mut v = [0.0; 6];
                for (a, xa) in (0..n).map(|a| (a, x[(a, mode)])) {
                    let c = column(a);
                    for (vi, ci) in v.iter_mut().zip(c) {
                        *vi += xa * ci;
                    }
                }
                v
            })
            .collect()
    };
    let mut shapes = BTreeMap::new();
    for (g, id) in modal.grid_ids().into_iter().enumerate() {
        let per_mode = physical(&|a| [0.0, 0.0, w[(g, a)], dy[(g, a)], -dx[(g, a)], 0.0]);
        shapes.insert(id as i64, per_mode);
    }
    let root = |a: usize| {
        if a == 0 {
            s
        } else {
            s * modal.root_rotation()[a - 1]
        }
    };
    shapes.insert(
        SHAFT_TOP_GRID,
        physical(&|a| [0.0, 0.0, 0.0, 0.0, root(a), 0.0]),
    );
    let output = |a: usize| if a == 0 { s } else { 0.0 };
    shapes.insert(
        TRANSMISSION_GRID,
        physical(&|a| [0.0, 0.0, 0.0, 0.0, output(a), 0.0]),
    );
    let mut eigenvalues = eig.eigenvalues.clone();
    // The rigid rotation of a SOL 103 run comes out near zero, not at it.
    eigenvalues[0] = 1e-9 * eigenvalues[1];
    NastranModes {
        eigenvalues,
        generalized_masses: None,
        shapes,
    }
}

fn hinged_model(text: &str, dir: &std::path::Path, modes: &str) -> Pipeline {
    let model = model_on_deck(text, "fin.bdf").replace(
        "hinge_spring = 800001\n",
        &format!(
            "modes = \"{modes}\"\nhinge_grid = {TRANSMISSION_GRID}\nhinge_component = 5\nfin_root_grid = {SHAFT_TOP_GRID}\n"
        ),
    );
    let file = dir.join("fin.toml");
    std::fs::write(&file, model).unwrap();
    Pipeline::from_path(&file).unwrap()
}

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn reference_fin_on_its_own_sol103_modes_flies_the_model_files_flutter_and_loops() {
    for zeta in [0.0, 0.02] {
        one_damping(zeta);
    }
}

fn one_damping(zeta: f64) {
    let (text, p) = reference(zeta);
    let dir =
        std::env::temp_dir().join(format!("asefin-hinged-modes-{}-{zeta}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("fin.bdf"),
        export_decks(&p, FieldFormat::Large).unwrap().sol145,
    )
    .unwrap();
    let modes = free_hinge_modes(&p);
    std::fs::write(dir.join("fin.pch"), write_punch(&modes, "REFERENCE FIN")).unwrap();
    let mut f06 = modes.clone();
    f06.generalized_masses = Some(vec![1.0; modes.eigenvalues.len()]);
    std::fs::write(dir.join("fin.f06"), write_f06(&f06, "REFERENCE FIN")).unwrap();
    let grid = VelocityGrid {
        start: 20.0,
        stop: 600.0,
        count: 59,
    };
    let flight = p.flight().unwrap();
    let poles = |q: &Pipeline, t: Topology| {
        let mut v = q.closed_loop_poles_with(t, &flight, None).unwrap();
        v.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
        v
    };
    for name in ["fin.pch", "fin.f06"] {
        let q = hinged_model(&text, &dir, name);
        let modal = q.modal().unwrap();
        assert_eq!(modal.elastic_count(), 5);
        assert!(modal.mode_names()[0].contains("grid 900002 component 5"));
        // The hinge-held frequencies and the hinge inertia are the model file's.
        let want = p.modal().unwrap();
        for (a, b) in modal
            .elastic_frequencies_hz()
            .iter()
            .zip(want.elastic_frequencies_hz())
        {
            assert!(relative(*a, *b) < 1e-8, "{a} Hz against {b} Hz");
        }
        assert!(relative(modal.hinge_inertia(), want.hinge_inertia()) < 1e-8);
        for method in [FlutterMethod::Pk, FlutterMethod::StateSpace] {
            let a = analyses::flutter(&q, method, &grid).unwrap();
            let b = analyses::flutter(&p, method, &grid).unwrap();
            let (fa, fb) = (a.report.flutter[0].velocity, b.report.flutter[0].velocity);
            eprintln!("{name} {method:?}, zeta {zeta}: {fa} m/s against the model file's {fb} m/s");
            let bound = if zeta == 0.0 { 1e-6 } else { 1e-2 };
            assert!(
                relative(fa, fb) < bound,
                "{name} {method:?}: {fa} against {fb}"
            );
        }
        if zeta != 0.0 {
            continue;
        }
        for t in [Topology::Aem1, Topology::Aem2] {
            let (a, b) = (poles(&q, t), poles(&p, t));
            assert_eq!(a.len(), b.len());
            let worst = a
                .iter()
                .zip(&b)
                .map(|(x, y)| (x - y).norm() / (1.0 + y.norm()))
                .fold(0.0, f64::max);
            eprintln!("{name} {t:?}: closed-loop poles within {worst:.2e}");
            assert!(worst < 1e-6, "{name} {t:?}: {worst}");
        }
    }
}

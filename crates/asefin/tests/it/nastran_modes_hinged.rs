//! The ZAERO-style path with a hinge (`[structure] modes`): the reference fin's own SOL 103
//! results with its transmission output free (asefin's basis turned into the M-orthonormal
//! free-hinge eigenvectors of the same span, written by this test as a punch file and as f06
//! pages, with the deck `asefin export nastran` writes), read back through `modes = ...` with
//! the hinge named by its grid and component. Independent truth: the model file's own
//! pipeline: the hinge column and the hinge-held elastic shapes are its own, and, undamped,
//! flutter is invariant under the change of basis between the two, so the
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
use asefin::nastran::export_decks;
use asefin_actuator::topology::Topology;
use asefin_analysis::FlutterMethod;
use asefin_nastran::FieldFormat;
use asefin_nastran::fin_write::{SHAFT_TOP_GRID, TRANSMISSION_GRID};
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
    let dir = crate::support::Scratch::new(&format!("hinged-modes-{zeta}"));
    std::fs::write(
        dir.join("fin.bdf"),
        export_decks(&p, FieldFormat::Large).unwrap().sol145,
    )
    .unwrap();
    let modes = free_hinge_modes(&p);
    std::fs::write(dir.join("fin.pch"), write_punch(&modes, "REFERENCE FIN")).unwrap();
    // The f06 with generalized masses of 2 (its vectors √2 larger): read back mass-normalized.
    let mut f06 = modes.clone();
    f06.generalized_masses = Some(vec![2.0; modes.eigenvalues.len()]);
    for v in f06.shapes.values_mut().flatten() {
        v.iter_mut().for_each(|c| *c *= 2f64.sqrt());
    }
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
        // The hinge column is the model file's rigid rotation, sign and all (w = −(x − x_h),
        // ∂w/∂x = −1: flutter and the loops would not see a flipped ζ_c), and the elastic
        // columns are its hinge-held modes (each up to its sign), at the same grids.
        assert_eq!(modal.grid_ids(), want.grid_ids());
        let (w, w0) = (modal.shape_w(), want.shape_w());
        let (dx, dx0) = (modal.shape_dw_dx(), want.shape_dw_dx());
        for g in 0..w.nrows() {
            assert!((w[(g, 0)] - w0[(g, 0)]).abs() < 1e-9, "hinge w at grid {g}");
            assert!(
                (dx[(g, 0)] - dx0[(g, 0)]).abs() < 1e-9,
                "hinge slope at grid {g}"
            );
        }
        for c in 1..w.ncols() {
            let peak = (0..w.nrows()).map(|g| w0[(g, c)].abs()).fold(0.0, f64::max);
            let sign = (0..w.nrows())
                .map(|g| w[(g, c)] * w0[(g, c)])
                .sum::<f64>()
                .signum();
            let off = (0..w.nrows())
                .map(|g| (sign * w[(g, c)] - w0[(g, c)]).abs())
                .fold(0.0, f64::max);
            assert!(
                off < 1e-7 * peak,
                "elastic {c}: off by {off:.3e} of {peak:.3e}"
            );
        }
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

/// A grid of the structure that no spline, hinge or root uses, its displacements in a rotated
/// system (CD = 1): Nastran's business, not asefin's.
const FITTING: &str = "CORD2R,1,,0.,0.,0.,0.,0.,1.\n,0.,1.,0.\nGRID,999999,,0.5,0.5,0.,1\n";

/// A solid fin's two skins in the spline's SET1 (every plate grid doubled 1 mm above, with the
/// same motion): one spline point per (x, y), the shapes averaged, so the same flutter as the
/// single skin (the second run), and a note naming the merged grids (a fitting grid with CD ≠ 0
/// elsewhere in the deck read past). And the refusals, each
/// naming the key: a run with the hinge held (no 0 Hz mode), one with a second rigid motion
/// free, a hinge about x, a fin-root grid the modes do not have, a `[modes] source` key.
#[test]
fn solid_skins_merge_and_bad_modal_solutions_are_refused() {
    let (text, p) = reference(0.0);
    let dir = crate::support::Scratch::new("hinged-bad");
    let deck = export_decks(&p, FieldFormat::Large).unwrap().sol145;
    let modes = free_hinge_modes(&p);
    let modal = p.modal().unwrap();
    let twin = |id: usize| 100_000 + id as i64;
    let mut skins = String::from("SET1,2");
    let mut grids = String::new();
    for (id, x) in modal.grid_ids().into_iter().zip(modal.grid_positions()) {
        grids.push_str(&format!(
            "GRID,{},,{:.12},{:.12},0.001\n",
            twin(id),
            x[0],
            x[1]
        ));
        skins.push_str(&format!(",{id},{}", twin(id)));
    }
    // The card name and eight fields, then continuation lines of eight fields.
    let fields: Vec<&str> = skins.split(',').collect();
    let mut set = fields[..9].join(",");
    for chunk in fields[9..].chunks(8) {
        set.push_str("\n,");
        set.push_str(&chunk.join(","));
    }
    let solid = deck
        .replace(
            "SPLINE1 200001  100001  100001  100216  1",
            "SPLINE1 200001  100001  100001  100216  2",
        )
        .replace("ENDDATA", &format!("{grids}{set}\n{FITTING}ENDDATA"));
    let mut doubled = modes.clone();
    for id in modal.grid_ids() {
        let v = doubled.shapes[&(id as i64)].clone();
        doubled.shapes.insert(twin(id), v);
    }
    let grid = VelocityGrid {
        start: 20.0,
        stop: 600.0,
        count: 59,
    };
    let write = |bdf: &str, m: &NastranModes| {
        std::fs::write(dir.join("fin.bdf"), bdf).unwrap();
        std::fs::write(dir.join("fin.pch"), write_punch(m, "FIN")).unwrap();
    };
    write(&deck, &modes);
    let single = analyses::flutter(
        &hinged_model(&text, &dir, "fin.pch"),
        FlutterMethod::Pk,
        &grid,
    )
    .unwrap()
    .report
    .flutter[0]
        .velocity;
    write(&solid, &doubled);
    let q = hinged_model(&text, &dir, "fin.pch");
    let merged = q.model().warnings().iter().find(|w| w.contains("averaged"));
    assert!(
        merged.is_some_and(|w| w.contains("56 spline points")),
        "{:?}",
        q.model().warnings()
    );
    let both = analyses::flutter(&q, FlutterMethod::Pk, &grid)
        .unwrap()
        .report
        .flutter[0]
        .velocity;
    assert!(relative(both, single) < 1e-9, "{both} against {single}");
    // The refusals.
    write(&deck, &modes);
    let refused = |edit: &dyn Fn(&str) -> String, m: &NastranModes| {
        std::fs::write(dir.join("fin.pch"), write_punch(m, "FIN")).unwrap();
        let model = edit(&model_on_deck(&text, "fin.bdf").replace(
            "hinge_spring = 800001\n",
            &format!("modes = \"fin.pch\"\nhinge_grid = {TRANSMISSION_GRID}\nhinge_component = 5\nfin_root_grid = {SHAFT_TOP_GRID}\n"),
        ));
        std::fs::write(dir.join("bad.toml"), model).unwrap();
        Pipeline::from_path(&dir.join("bad.toml"))
            .err()
            .unwrap()
            .to_string()
    };
    let same = |t: &str| t.to_string();
    let mut held = modes.clone();
    held.eigenvalues.remove(0);
    for v in held.shapes.values_mut() {
        v.remove(0);
    }
    let mut free = modes.clone();
    free.eigenvalues[1] = 0.0;
    let component = |t: &str| t.replace("hinge_component = 5", "hinge_component = 4");
    let ground = |t: &str| {
        t.replace(
            &format!("fin_root_grid = {SHAFT_TOP_GRID}"),
            "fin_root_grid = 77",
        )
    };
    let source = |t: &str| t.replace("[modes]\n", "[modes]\nsource = \"compute\"\n");
    for (edit, m, words) in [
        (&same as &dyn Fn(&str) -> String, &held, "structure.modes"),
        (&same, &held, "no mode at 0 Hz"),
        (&same, &free, "2 modes at 0 Hz"),
        (&component, &modes, "component 5"),
        (&ground, &modes, "fin-root grid 77"),
        (&source, &modes, "modes.source"),
    ] {
        let e = refused(edit, m);
        assert!(e.contains(words), "{words}: {e}");
    }
}

/// The whole ZAERO-style journey with asefin standing in for Nastran: `asefin export nastran`'s
/// hinge-free SOL 103 deck solved by asefin's general structure (its bulk data as Nastran would
/// read it), its modes punched and read back through `[structure] modes`. Truths:
/// - the deck has exactly one 0 Hz mode, and the whole structure's hinge-free frequencies lie
///   at or below those of the model file's 6-mode basis (Rayleigh–Ritz: a subspace's
///   eigenvalues bound the whole structure's from above), the lowest three within 1e-3;
/// - hinge-held modes built from hinge-free ones are Ritz approximations too: from the deck's
///   six modes (EIGRL ND = 6) the first two are 12 % and 17 % above the model file's exact
///   hinge-held frequencies (and the flutter speed 19 % high), from eleven (ND = 11) all three
///   within 1e-3, and the flutter speed then the model file's within 1e-3. Ask Nastran for
///   about twice the modes asefin keeps, as the export's deck does (ND = 11).
#[test]
fn the_exports_hinge_free_deck_solved_and_read_back_flies_as_the_model_file() {
    let (text, p) = reference(0.0);
    let dir = crate::support::Scratch::new("hinged-export");
    let decks = export_decks(&p, FieldFormat::Large).unwrap();
    std::fs::write(dir.join("fin.bdf"), &decks.sol145).unwrap();
    let free = dir.join("sol103_hinge_free.bdf");
    let want = p.modal().unwrap();
    let ritz = asefin_core::linalg::symmetric_generalized_eigen(
        want.modal_stiffness().as_ref(),
        want.modal_mass().as_ref(),
    )
    .unwrap()
    .eigenvalues;
    let grid = VelocityGrid {
        start: 20.0,
        stop: 600.0,
        count: 59,
    };
    let b = analyses::flutter(&p, FlutterMethod::Pk, &grid)
        .unwrap()
        .report
        .flutter[0]
        .velocity;
    for nd in [6, 11] {
        // The export asks for 11 (twice the five elastic modes, and the rigid one).
        assert!(
            decks
                .sol103_hinge_free
                .contains("EIGRL   1                       11\n")
        );
        let deck_text = decks.sol103_hinge_free.replace(
            "EIGRL   1                       11",
            &format!("EIGRL   1                       {nd}"),
        );
        std::fs::write(&free, deck_text).unwrap();
        let deck = asefin_nastran::solution::GeneralDeck::read(&free).unwrap();
        let subcase = deck.case_control.subcases().remove(0);
        let solved = deck.modes(&subcase, None).unwrap();
        let lambda = &solved.modes.eigenvalues;
        assert_eq!(lambda.len(), nd);
        assert!(
            lambda[0].abs() < 1e-6 * lambda[1],
            "one 0 Hz mode: {lambda:?}"
        );
        if nd == 6 {
            for k in 1..6 {
                let (full, basis) = (lambda[k].sqrt(), ritz[k].sqrt());
                eprintln!("free mode {k}: {full:.4} rad/s, the 6-mode basis {basis:.4} rad/s");
                assert!(
                    full <= basis * (1.0 + 1e-9),
                    "Rayleigh-Ritz bound, mode {k}"
                );
                if k <= 3 {
                    assert!(
                        full >= (1.0 - 1e-3) * basis,
                        "mode {k}: {full} against {basis}"
                    );
                }
            }
        }
        let punched = NastranModes::from_grid_modes(&solved.structure.grid_ids, &solved.modes);
        std::fs::write(dir.join("fin.pch"), write_punch(&punched, "HINGE FREE")).unwrap();
        // The model file's five modes are its count; the file's are the deck's.
        let q = hinged_model(
            &text.replace("\ncount = 5 ", "\n# count = 5 "),
            &dir,
            "fin.pch",
        );
        let held = q.modal().unwrap().elastic_frequencies_hz().to_vec();
        let a = analyses::flutter(&q, FlutterMethod::Pk, &grid)
            .unwrap()
            .report
            .flutter[0]
            .velocity;
        eprintln!(
            "ND {nd}: hinge-held {:?} Hz, flutter {a} m/s (model file {b} m/s)",
            &held[..3]
        );
        for (k, (f, f0)) in held
            .iter()
            .zip(want.elastic_frequencies_hz())
            .take(3)
            .enumerate()
        {
            assert!(
                *f >= f0 * (1.0 - 1e-9),
                "Ritz bound, hinge-held mode {}",
                k + 1
            );
            if nd == 11 {
                assert!(
                    relative(*f, *f0) < 1e-3,
                    "ND 11, mode {}: {f} against {f0}",
                    k + 1
                );
            } else if k < 2 {
                assert!(
                    relative(*f, *f0) > 0.1,
                    "ND 6 is coarse, mode {}: {f}",
                    k + 1
                );
            }
        }
        if nd == 11 {
            assert!(relative(a, b) < 1e-3, "{a} against {b}");
        }
    }
}

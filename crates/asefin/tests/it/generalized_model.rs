//! The generalized-matrix model (`[modes] source = "op4"` / `"f06"`, `[aero] source = "op4"`):
//! flutter and RFA on Nastran's own M, K, B and Q(k), no geometry.
//!
//! - The BAH wing (MSC Nastran SOL 145, subcase 2) through a model file: p-k over its
//!   `[flutter]` schedule gives the rows of the library-API construction (the f06's generalized
//!   masses and stiffnesses, the OP4's QHH) to 1e-9, and `asefin flutter --method pk --format
//!   nastran` the f06 FLUTTER SUMMARY within the tolerances of docs/validation/14-nastran-bah.md §14.
//! - The reference fin written as OP4 (its committed modal and GAF JSON): the model with
//!   `hinge_mode = 1` gives the flutter points (root locus and p-k), the RFA and the
//!   aeroelastic state space of the JSON import to 1e-9.
//! - Rigid-body modes (K = 0) in a pure flutter model: both methods run, and agree with the
//!   library's p-k on the same matrices.
//! - Bad input: each a one-line error naming the key (and its line) and what is wrong.

#![allow(clippy::unwrap_used)]

use crate::support::gaf_at;
use asefin::Pipeline;
use asefin::analyses::{VelocityGrid, flutter};
use asefin::model::{ModelFile, Source};
use asefin::nastran::scheduled_flutter;
use asefin_aero::GafTable;
use asefin_analysis::{
    FlutterAnalysis, FlutterMethod, GafInterpolant, ModeLabels, PkOptions, PkProblem, pk_schedule,
};
use asefin_core::{Mat, c64};
use asefin_modal::ModalModel;
use asefin_nastran::{F06, Op4Data, write_op4};
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/generalized")
        .join(name)
}

fn bah(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../asefin-nastran/tests/data/bah_plane")
        .join(name)
}

fn fixtures(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name)
}

/// |a − b| / max(|b|, floor).
fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

/// Largest relative difference of the branch points (eigenvalue, and reduced frequency when
/// both have one) of two analyses with the same branches.
fn branch_difference(a: &FlutterAnalysis, b: &FlutterAnalysis) -> f64 {
    assert_eq!(a.branches.len(), b.branches.len());
    let mut worst: f64 = 0.0;
    for (x, y) in a.branches.iter().zip(&b.branches) {
        assert_eq!(x.points.len(), y.points.len());
        for (p, q) in x.points.iter().zip(&y.points) {
            let scale = c64::new(q.eigenvalue_real, q.eigenvalue_imag)
                .norm()
                .max(1e-6);
            worst = worst
                .max((p.velocity - q.velocity).abs() / q.velocity)
                .max((p.eigenvalue_real - q.eigenvalue_real).abs() / scale)
                .max((p.eigenvalue_imag - q.eigenvalue_imag).abs() / scale);
            if let (Some(k1), Some(k2)) = (p.reduced_frequency, q.reduced_frequency) {
                worst = worst.max(rel(k1, k2, 1e-6));
            }
        }
    }
    worst
}

/// Source: MSC Nastran's BAH wing run (the f06's ACTUAL MODES USED table and the QHH of its
/// OP4). The model file and the library-API construction of the BAH tests of asefin-nastran and
/// `nastran_flutter.rs` give the same p-k rows.
#[test]
fn bah_model_file_gives_the_library_rows() {
    let pipeline = Pipeline::from_path(&data("bah-f06.toml")).unwrap();
    assert!(pipeline.model().is_generalized());
    let ours = scheduled_flutter(&pipeline).unwrap();

    let crate::support::BahPlane {
        pairs, qhh, modes, ..
    } = crate::support::BahPlane::read();
    let n = modes.rows.len();
    let diag = |v: Vec<f64>| Mat::from_fn(n, n, |i, j| if i == j { v[i] } else { 0.0 });
    let mass = diag(modes.rows.iter().map(|r| r.generalized_mass).collect());
    let stiffness = diag(modes.rows.iter().map(|r| r.generalized_stiffness).collect());
    // The BAH tests' labels: unit shapes, the f06's RADIANS column as in-vacuo frequencies
    // (the model file's come from M and K: the same roots, to 1e-11 here).
    let mut labels = ModeLabels::modal((1..=n).map(|i| format!("mode {i}")));
    labels.frequencies = Some(modes.rows.iter().map(|r| r.radians).collect());
    let schedule = pipeline.model().flutter_schedule().unwrap();
    let problem_at = |mach: f64| -> Result<PkProblem, asefin_analysis::AnalysisError> {
        let t = gaf_at(mach, &pairs, &qhh, 2.0);
        Ok(PkProblem {
            mass: mass.clone(),
            damping: Mat::zeros(n, n),
            stiffness: stiffness.clone(),
            semichord: t.reference_semichord,
            gaf: GafInterpolant::new(&t.reduced_frequencies, &t.matrices)?,
            labels: labels.clone(),
        })
    };
    let library = pk_schedule(problem_at, &schedule, &PkOptions::default()).unwrap();
    assert_eq!(ours.len(), library.len());
    let worst = ours
        .iter()
        .zip(&library)
        .map(|(a, b)| branch_difference(&a.analysis, &b.analysis))
        .fold(0.0, f64::max);
    eprintln!("BAH model file vs library API: worst relative difference {worst:.2e}");
    assert!(worst <= 1e-9, "{worst}");
    assert_eq!(ours[0].analysis.branches.len(), 10);

    // The root locus on the RFA of the same QHH (no k = 0 sample: not fitted exactly there)
    // runs with the two rigid-body modes. Its crossings are those of a poor fit (default lags
    // over k ≤ 7, max error 35 %), not p-k's: printed, not compared (docs/validation/14-nastran-bah.md §14.5).
    let group = &ours[0].group;
    let velocities = &group.velocities;
    let fixed = asefin_analysis::FlightSchedule::Fixed {
        density: group.density,
        mach: group.mach,
    };
    let root_locus = asefin::analyses::flutter_on_schedule(
        &pipeline,
        FlutterMethod::StateSpace,
        &fixed,
        velocities,
    )
    .unwrap();
    assert_eq!(root_locus.branches.len(), 10);
    let pk = &ours[0].analysis.report.flutter;
    eprintln!(
        "BAH subcase 2: p-k flutter {:?}, root locus {:?}",
        pk.iter()
            .map(|f| (f.velocity, f.frequency_hz))
            .collect::<Vec<_>>(),
        root_locus
            .report
            .flutter
            .iter()
            .map(|f| (f.velocity, f.frequency_hz, f.mode.clone()))
            .collect::<Vec<_>>()
    );
}

use crate::support::asefin_ok as asefin;

/// Source: MSC Nastran's f06 of the BAH wing, subcase 2 (PK, Mach 0.2, 30 velocities):
/// `asefin flutter --method pk --format nastran` on the model file, read back, against every
/// oscillatory f06 root, POINT by POINT (`nastran_flutter::against_bah_subcase_2`).
#[test]
fn bah_cli_summary_against_the_f06() {
    let model = data("bah-f06.toml");
    let text = asefin(&[
        "flutter",
        model.to_str().unwrap(),
        "--method",
        "pk",
        "--format",
        "nastran",
    ]);
    let ours = F06::parse(&text, "asefin.f06").unwrap();
    assert_eq!(ours.flutter_summaries.len(), 10);
    let f06 = F06::read(bah("bah_plane_qhh.f06")).unwrap();
    let (compared, worst) = crate::nastran_flutter::against_bah_subcase_2(&ours, &f06);
    eprintln!(
        "BAH model file, CLI: {compared} f06 roots, worst |dλ|/|λ| {:.2e} (k ≥ 0.05), {:.2e} (k < 0.05)",
        worst.0, worst.1
    );
    let json: serde_json::Value = serde_json::from_str(&asefin(&[
        "flutter",
        model.to_str().unwrap(),
        "--method",
        "pk",
        "--json",
    ]))
    .unwrap();
    assert_eq!(json["conditions"][0]["mach"], 0.2);
    assert_eq!(json["conditions"][0]["density"], 1.225);
    assert_eq!(json["reference_density"], 1.225);
}

/// The reference fin's committed modal and GAF JSON as one formatted OP4 file: MHH, KHH, BHH
/// (the modal file's columns, hinge first) and one QHH per reduced frequency at Mach 0.75.
fn reference_fin_op4() -> String {
    let modal = ModalModel::from_json_str(
        &std::fs::read_to_string(fixtures("reference-fin.modes.json")).unwrap(),
    )
    .unwrap();
    let gaf = GafTable::from_json_str(
        &std::fs::read_to_string(fixtures("reference-fin.gaf.json")).unwrap(),
    )
    .unwrap();
    let file = modal.file();
    assert_eq!(file.hinge_mode, 0);
    let rows = |r: &Vec<Vec<f64>>| Mat::from_fn(r.len(), r.len(), |i, j| r[i][j]);
    let mut text = String::new();
    write_op4(&mut text, "MHH", &Op4Data::Real(rows(&file.mass)));
    write_op4(&mut text, "KHH", &Op4Data::Real(rows(&file.stiffness)));
    write_op4(&mut text, "BHH", &Op4Data::Real(rows(&file.damping)));
    for q in &gaf.matrices {
        write_op4(&mut text, "QHH", &Op4Data::Complex(q.clone()));
    }
    text
}

/// The committed `reference-fin.op4` is the writer's output on the committed JSON fixtures
/// (set `ASEFIN_WRITE_TEST_DATA=1` to rewrite it after a fixture change).
#[test]
fn committed_reference_fin_op4_is_fresh() {
    let text = reference_fin_op4();
    let path = data("reference-fin.op4");
    if std::env::var_os("ASEFIN_WRITE_TEST_DATA").is_some() {
        std::fs::write(&path, &text).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap();
    assert!(
        committed == text,
        "{} is stale: rerun with ASEFIN_WRITE_TEST_DATA=1",
        path.display()
    );
}

/// The reference fin with its committed modes and GAF table imported from JSON (the same
/// `[rfa]`, `[actuator]`, `[controller]` and `[flight]`).
fn json_import() -> Pipeline {
    let mut model = ModelFile::from_path(&fixtures("reference-fin.toml")).unwrap();
    model.modes.source = Source::File;
    model.modes.path = Some(fixtures("reference-fin.modes.json"));
    let aero = model.aero.as_mut().unwrap();
    aero.source = Source::File;
    aero.path = Some(fixtures("reference-fin.gaf.json"));
    Pipeline::new(model)
}

/// Plumbing: the reference fin's JSON import is a second route to the same matrices. Root
/// locus, p-k, RFA and the aeroelastic state space of the OP4 model equal it to 1e-9. The OP4
/// reader's independent checks are pyNastran's readings (`asefin-nastran` `op4_pynastran`) and
/// the BAH wing's QHH against MSC Nastran's f06 (`bah_cli_summary_against_the_f06`).
#[test]
fn reference_fin_through_op4_equals_the_json_import() {
    let op4 = Pipeline::from_path(&data("reference-fin-op4.toml")).unwrap();
    let json = json_import();
    assert_eq!(op4.modal().unwrap().mode_names()[0], "hinge (mode 1)");
    let grid = VelocityGrid::default_for(&json).unwrap();
    for method in [FlutterMethod::StateSpace, FlutterMethod::Pk] {
        let a = flutter(&op4, method, &grid).unwrap();
        let b = flutter(&json, method, &grid).unwrap();
        assert!(!b.report.flutter.is_empty(), "{method:?}");
        assert_eq!(a.report.flutter.len(), b.report.flutter.len());
        for (x, y) in a.report.flutter.iter().zip(&b.report.flutter) {
            eprintln!(
                "{method:?}: OP4 model {:.9} m/s {:.9} Hz, JSON import {:.9} m/s {:.9} Hz",
                x.velocity, x.frequency_hz, y.velocity, y.frequency_hz
            );
            assert!(rel(x.velocity, y.velocity, 1.0) < 1e-9);
            assert!(rel(x.frequency_hz, y.frequency_hz, 1.0) < 1e-9);
        }
        let worst = branch_difference(&a, &b);
        assert!(worst < 1e-9, "{method:?}: {worst}");
    }
    // The RFA: the same fit (coefficients through the approximation at several s).
    let (fa, fb) = (op4.rfa().unwrap(), json.rfa().unwrap());
    for s in [c64::new(0.0, 0.0), c64::new(0.0, 0.3), c64::new(-0.1, 1.7)] {
        let (qa, qb) = (
            fa.approximation().evaluate(s),
            fb.approximation().evaluate(s),
        );
        let scale = (0..qb.nrows())
            .flat_map(|i| (0..qb.ncols()).map(move |j| (i, j)))
            .map(|(i, j)| qb[(i, j)].norm())
            .fold(0.0, f64::max);
        for i in 0..qb.nrows() {
            for j in 0..qb.ncols() {
                assert!((qa[(i, j)] - qb[(i, j)]).norm() <= 1e-9 * scale);
            }
        }
    }
    // The aeroelastic state space at the nominal flight condition (and so every loop on it).
    let (sa, sb) = (op4.aeroelastic().unwrap(), json.aeroelastic().unwrap());
    assert_eq!((sa.a.nrows(), sa.b.ncols()), (sb.a.nrows(), sb.b.ncols()));
    let scale = (0..sb.a.nrows())
        .flat_map(|i| (0..sb.a.ncols()).map(move |j| (i, j)))
        .map(|(i, j)| sb.a[(i, j)].abs())
        .fold(0.0, f64::max);
    for i in 0..sb.a.nrows() {
        for j in 0..sb.a.ncols() {
            assert!((sa.a[(i, j)] - sb.a[(i, j)]).abs() <= 1e-9 * scale);
        }
    }
    op4.topology(asefin_actuator::topology::Topology::Aem1)
        .unwrap();
}

/// `asefin rfa --json` on the OP4 model prints the JSON import's fit summary.
#[test]
fn reference_fin_rfa_from_the_cli() {
    let text = asefin(&[
        "rfa",
        data("reference-fin-op4.toml").to_str().unwrap(),
        "--json",
    ]);
    let ours: serde_json::Value = serde_json::from_str(&text).unwrap();
    let json = json_import();
    let summary = asefin::report::rfa::summary(json.rfa().unwrap().approximation());
    let theirs = serde_json::to_value(&summary).unwrap();
    for key in ["lags", "aero_states", "max_error", "rms_error"] {
        let (a, b) = (&ours[key], &theirs[key]);
        match (a.as_f64(), b.as_f64()) {
            (Some(x), Some(y)) => assert!(rel(x, y, 1e-12) < 1e-9, "{key}: {x} vs {y}"),
            _ => assert_eq!(a, b, "{key}"),
        }
    }
}

/// A three-mode pure flutter model with an exact rigid-body mode (K = 0) written as OP4: the
/// state-space root locus and p-k both run, and p-k equals the library's p-k on the same
/// matrices (held hinge = the placeholder column).
#[test]
fn rigid_body_modes_in_a_pure_flutter_model() {
    let dir = tempdir("rigid");
    let mass = Mat::from_fn(3, 3, |i, j| match (i, j) {
        (0, 0) => 2.0,
        (1, 1) => 1.0,
        (2, 2) => 0.25,
        (1, 2) | (2, 1) => 0.1,
        _ => 0.0,
    });
    let stiffness = Mat::from_fn(3, 3, |i, j| match (i, j) {
        (1, 1) => 4.0e3,
        (2, 2) => 2.5e4,
        _ => 0.0,
    });
    let ks = [0.0, 0.1, 0.2, 0.5, 1.0, 2.0];
    let q: Vec<Mat<c64>> = ks
        .iter()
        .map(|&k| {
            Mat::from_fn(3, 3, |i, j| match (i, j) {
                (0, 0) => c64::new(0.0, -k),
                (0, 2) => c64::new(-0.5, -0.3 * k),
                (1, 1) => c64::new(0.0, -0.8 * k),
                (1, 2) => c64::new(-1.2, -0.6 * k),
                (2, 1) => c64::new(0.0, 0.1 * k),
                (2, 2) => c64::new(0.25, -0.05 * k),
                _ => c64::new(0.0, 0.0),
            })
        })
        .collect();
    let mut text = String::new();
    write_op4(&mut text, "MHH", &Op4Data::Real(mass.clone()));
    write_op4(&mut text, "KHH", &Op4Data::Real(stiffness.clone()));
    for m in &q {
        write_op4(&mut text, "QHH", &Op4Data::Complex(m.clone()));
    }
    std::fs::write(dir.join("rigid.op4"), text).unwrap();
    let model = format!(
        "[modes]\nsource = \"op4\"\npath = \"rigid.op4\"\nmass = \"MHH\"\nstiffness = \"KHH\"\n\
         [aero]\nsource = \"op4\"\npath = \"rigid.op4\"\nmatrix = \"QHH\"\nmachs = [0.3]\n\
         reduced_frequencies = {ks:?}\nmach = 0.3\nreference_semichord = 0.1\n[rfa]\nlag_count = 2\n"
    );
    let pipeline = Pipeline::new(ModelFile::from_toml_str_in(&model, "rigid.toml", &dir).unwrap());
    assert_eq!(pipeline.modal().unwrap().elastic_frequencies_hz()[0], 0.0);
    let grid = VelocityGrid {
        start: 10.0,
        stop: 120.0,
        count: 23,
    };
    let velocities = grid.velocities().unwrap();
    let schedule = asefin_analysis::FlightSchedule::Fixed {
        density: 1.225,
        mach: 0.3,
    };
    let ours =
        asefin::analyses::flutter_on_schedule(&pipeline, FlutterMethod::Pk, &schedule, &velocities)
            .unwrap();
    let names = ["mode 1", "mode 2", "mode 3"];
    let problem = PkProblem {
        mass: mass.clone(),
        damping: Mat::zeros(3, 3),
        stiffness: stiffness.clone(),
        semichord: 0.1,
        gaf: GafInterpolant::new(&ks, &q).unwrap(),
        labels: ModeLabels::from_structure(mass.as_ref(), stiffness.as_ref(), &names).unwrap(),
    };
    let library =
        asefin_analysis::pk_flutter(&problem, &schedule, &velocities, &PkOptions::default())
            .unwrap();
    let worst = branch_difference(&ours, &library);
    assert!(worst < 1e-9, "{worst}");
    let root_locus = asefin::analyses::flutter_on_schedule(
        &pipeline,
        FlutterMethod::StateSpace,
        &schedule,
        &velocities,
    )
    .unwrap();
    assert_eq!(root_locus.branches.len(), 3);
    eprintln!(
        "rigid-body model: p-k flutter {:?}, root locus {:?}",
        ours.report
            .flutter
            .iter()
            .map(|f| f.velocity)
            .collect::<Vec<_>>(),
        root_locus
            .report
            .flutter
            .iter()
            .map(|f| f.velocity)
            .collect::<Vec<_>>()
    );
}

/// A fresh directory under the target's temporary directory.
fn tempdir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("generalized-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The error of building the model `text` in `dir` and running its p-k flutter stages.
fn error_of(dir: &Path, text: &str) -> String {
    let model = match ModelFile::from_toml_str_in(text, "bad.toml", dir) {
        Ok(m) => m,
        Err(e) => return e.to_string(),
    };
    let pipeline = Pipeline::new(model);
    match pipeline.gaf() {
        Ok(_) => panic!("no error for\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_input_is_named() {
    let dir = tempdir("bad");
    let two = |v: [f64; 4]| Mat::from_fn(2, 2, |i, j| v[2 * i + j]);
    let mut text = String::new();
    write_op4(&mut text, "MHH", &Op4Data::Real(two([1.0, 0.0, 0.0, 2.0])));
    write_op4(&mut text, "KHH", &Op4Data::Real(two([0.0, 0.0, 0.0, 5.0])));
    write_op4(
        &mut text,
        "KNOHINGE",
        &Op4Data::Real(two([1.0, 0.0, 0.0, 5.0])),
    );
    write_op4(
        &mut text,
        "MASYM",
        &Op4Data::Real(two([1.0, 0.5, 0.0, 2.0])),
    );
    write_op4(
        &mut text,
        "MNEG",
        &Op4Data::Real(two([1.0, 0.0, 0.0, -2.0])),
    );
    write_op4(
        &mut text,
        "M3",
        &Op4Data::Real(Mat::from_fn(3, 3, |i, j| f64::from(u8::from(i == j)))),
    );
    let cplx = Mat::from_fn(2, 2, |i, j| c64::new(f64::from(u8::from(i == j)), 0.1));
    write_op4(&mut text, "MCPLX", &Op4Data::Complex(cplx.clone()));
    for _ in 0..3 {
        write_op4(&mut text, "QHH", &Op4Data::Complex(cplx.clone()));
    }
    write_op4(&mut text, "Q3", &Op4Data::Complex(Mat::zeros(3, 3)));
    std::fs::write(dir.join("m.op4"), text).unwrap();
    let model = |mass: &str, stiffness: &str, extra: &str, aero: &str| {
        format!(
            "[modes]\nsource = \"op4\"\npath = \"m.op4\"\nmass = \"{mass}\"\nstiffness = \"{stiffness}\"\n{extra}\
             [aero]\nsource = \"op4\"\npath = \"m.op4\"\nreference_semichord = 0.1\nmach = 0.5\n{aero}"
        )
    };
    let good_aero = "matrix = \"QHH\"\nmachs = [0.5]\nreduced_frequencies = [0.0, 0.5, 1.0]\n";
    // The good model reads and builds its table.
    let good = Pipeline::new(
        ModelFile::from_toml_str_in(
            &model("MHH", "KHH", "hinge_mode = 1\n", good_aero),
            "ok.toml",
            &dir,
        )
        .unwrap(),
    );
    assert_eq!(good.gaf().unwrap().mode_count(), 2);
    let cases: Vec<(String, &[&str])> = vec![
        (
            model("MXX", "KHH", "", good_aero),
            &[
                "bad.toml:4:8: modes.mass: got MXX",
                "(it holds: MHH, KHH, KNOHINGE",
            ],
        ),
        (
            model("M3", "KHH", "", good_aero),
            &["modes.stiffness: got KHH", "expected a square 3 x 3 matrix"],
        ),
        (
            model("MCPLX", "KHH", "", good_aero),
            &["modes.mass: got MCPLX", "complex"],
        ),
        (
            model("MASYM", "KHH", "", good_aero),
            &["modes.mass: got MASYM", "not symmetric"],
        ),
        (
            model("MNEG", "KHH", "", good_aero),
            &["modes.mass: got MNEG", "not positive definite"],
        ),
        (
            model("MHH", "KNOHINGE", "hinge_mode = 1\n", good_aero),
            &["modes.hinge_mode: got 1", "hinge row"],
        ),
        (
            model("MHH", "KHH", "hinge_mode = 3\n", good_aero),
            &["modes.hinge_mode: got 3", "from 1 to 2"],
        ),
        (
            model(
                "MHH",
                "KHH",
                "",
                "matrix = \"Q3\"\nmachs = [0.5]\nreduced_frequencies = [0.0]\n",
            ),
            &["aero.matrix: got Q3", "expected 2 x 2 matrices"],
        ),
        (
            model(
                "MHH",
                "KHH",
                "",
                "matrix = \"QHH\"\nmachs = [0.5]\nreduced_frequencies = [0.0, 0.5]\n",
            ),
            &[
                "aero.machs: got (2 (Mach, k) pairs)",
                "the OP4 file holds 3",
            ],
        ),
        (
            model(
                "MHH",
                "KHH",
                "",
                &good_aero.replace("machs = [0.5]", "machs = [0.8]"),
            ),
            &["bad.toml:10:8: aero.mach: got 0.5", "[0.8]"],
        ),
        (
            model(
                "MHH",
                "KHH",
                "",
                &good_aero.replace("\nreduced_frequencies = [0.0, 0.5, 1.0]", ""),
            ),
            &["aero.reduced_frequencies: missing"],
        ),
        (
            model(
                "MHH",
                "KHH",
                "",
                "machs = [0.5]\nreduced_frequencies = [0.0, 0.5, 1.0]\n",
            ),
            &["aero.matrix: missing"],
        ),
        (
            model(
                "MHH",
                "KHH",
                "",
                &good_aero.replace("[0.0, 0.5, 1.0]", "[0.0, 0.5, 0.5]"),
            ),
            &["aero.machs", "expected distinct reduced frequencies"],
        ),
        (
            model("MHH", "KHH", "damping_ratio = 0.02\n", good_aero),
            &["modes.damping_ratio: got 0.02"],
        ),
        (
            model("MHH", "KHH", "", good_aero).replace("reference_semichord = 0.1\n", ""),
            &["aero.reference_semichord: missing"],
        ),
        (
            model("MHH", "KHH", "", "").replace(
                "[aero]\nsource = \"op4\"\npath = \"m.op4\"",
                "[aero]\nsource = \"compute\"",
            ),
            &["aero.source: got compute", "no mode shapes"],
        ),
        (
            format!(
                "{}[controller]\nkp = 1.0\nkd = 0.1\n",
                model("MHH", "KHH", "", good_aero)
            ),
            &["controller", "pure flutter model"],
        ),
    ];
    for (text, expected) in cases {
        let e = error_of(&dir, &text);
        for want in expected {
            assert!(e.contains(want), "expected {want:?} in\n{e}\nfor\n{text}");
        }
    }
}

/// A modal file of generalized matrices only (no grids: what `asefin modes --out` writes for
/// Nastran's matrices) with computed aerodynamics is the user's input error, located at
/// `[aero] source`, not a failure of the doublet lattice's spline.
#[test]
fn modes_without_grids_refuse_computed_aerodynamics() {
    use asefin_modal::GeneralizedMatrices;
    let diag = |v: [f64; 2]| Mat::from_fn(2, 2, |i, j| if i == j { v[i] } else { 0.0 });
    let modes = ModalModel::from_generalized(GeneralizedMatrices {
        mode_names: vec!["hinge".into(), "mode 1".into()],
        mass: diag([1e-4, 1.0]),
        stiffness: diag([0.0, 4.0e5]),
        damping: Mat::zeros(2, 2),
        hinge_mode: 0,
        total_mass: 0.0,
    })
    .unwrap();
    let dir = crate::support::Scratch::new("gridless");
    std::fs::write(dir.join("modes.json"), modes.to_json_string().unwrap()).unwrap();
    let fin = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml"),
    )
    .unwrap()
    .replace(
        "[modes]\ncount = 5",
        "[modes]\nsource = \"file\"\npath = \"modes.json\"\n",
    );
    let path = dir.join("fin.toml");
    std::fs::write(&path, &fin).unwrap();
    let e = Pipeline::from_path(&path).unwrap().gaf().unwrap_err();
    let message = e.to_string();
    assert!(e.is_input(), "{message}");
    assert!(
        message.contains("aero.source") && message.contains("no grids"),
        "{message}"
    );
}

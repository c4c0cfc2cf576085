//! Models from Nastran decks (`[structure] source = "nastran"`), each against the equivalent
//! asefin model file (the reference fin on a 3 × 3 plate mesh, the "tiny fin"):
//!
//! - `tiny_fin.bdf` (CQUAD4/PSHELL/MAT1, a CELAS2 hinge spring with roll and plunge springs and
//!   an RBE2 root tie, CAERO1/SPLINE1, MKAERO1, FLUTTER/FLFACT) gives the modes of the model
//!   file to 1e-9 and its flutter (p-k and state space) to 1e-6 at the deck's condition;
//! - `wing.bdf` with the two-line model file `wing.toml` (no hinge: a pure flutter model with
//!   the root clamped) runs `asefin flutter --json` on the deck's FLUTTER condition, each
//!   crossing with its density, Mach, velocity and frequency, equal to the flutter of the
//!   model file with its root clamped (no `[shaft]`);
//! - the model-file errors of a deck model name the key and the deck's card.
//!
//! These are plumbing tests: the deck and the model file describe the same fin, so they check
//! the reading, not the numbers. The deck path's independent checks are the pyNastran readings
//! of the same cards (`asefin-nastran` `fin_deck`), the user's deck of `journeys.rs`
//! (`thin_wing_from_a_users_nastran_deck`: mass against ρtS, modes and flutter against its
//! trapezoid model file and against p-k) and the BAH wing against MSC Nastran's f06.
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::model::ModelFile;
use asefin_analysis::{DampingConvention, FlightSchedule, FlutterMethod};
use std::path::PathBuf;

fn decks() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../asefin-nastran/tests/data/decks")
}

/// The reference fin on a 3 × 3 mesh, 3 modes, 4 × 6 boxes, 6 reduced frequencies; with
/// `shaft = false` its root clamped.
fn tiny_model(shaft: bool) -> Pipeline {
    let mut text = crate::support::tiny_reference_fin();
    if !shaft {
        let start = text.find("[shaft]").unwrap();
        let end = text.find("[mesh]").unwrap();
        text.replace_range(start..end, "");
    }
    Pipeline::new(ModelFile::from_toml_str(&text, "tiny.toml").unwrap())
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Flutter velocities and frequencies of the model file at the deck's first condition, and
/// of the deck model.
fn compare_flutter(deck: &Pipeline, model: &Pipeline, method: FlutterMethod) -> usize {
    let points =
        asefin::deck_flutter::deck_flutter(deck, method, DampingConvention::default()).unwrap();
    assert_eq!(points.len(), 1);
    let c = &points[0].condition;
    let schedule = FlightSchedule::Fixed {
        density: c.density,
        mach: c.mach,
    };
    let want = asefin::analyses::flutter_on_schedule(
        &model.at_mach(c.mach),
        method,
        &schedule,
        &c.velocities,
    )
    .unwrap();
    let (got, want) = (&points[0].analysis.report.flutter, &want.report.flutter);
    assert!(!want.is_empty(), "no flutter in the model file's range");
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(want) {
        eprintln!(
            "{method:?}: U_f {} m/s (deck) vs {} m/s, relative {:.1e}; f {} Hz, relative {:.1e}",
            g.velocity,
            w.velocity,
            rel(g.velocity, w.velocity),
            g.frequency_hz,
            rel(g.frequency_hz, w.frequency_hz)
        );
        assert!(
            rel(g.velocity, w.velocity) < 1e-6,
            "{method:?}: {} vs {}",
            g.velocity,
            w.velocity
        );
        assert!(rel(g.frequency_hz, w.frequency_hz) < 1e-6);
        assert_eq!((g.density, g.mode.as_str()), (c.density, w.mode.as_str()));
    }
    got.len()
}

#[test]
fn fin_deck_gives_the_modes_and_flutter_of_the_model_file() {
    let deck = Pipeline::from_path(&decks().join("tiny_fin.toml")).unwrap();
    let warnings = deck.model().warnings();
    assert!(
        warnings
            .iter()
            .any(|w| w.ends_with("tiny_fin.bdf: ignored: PARAM,POST")),
        "{warnings:?}"
    );
    let model = tiny_model(true);
    let (a, b) = (deck.modal().unwrap(), model.modal().unwrap());
    assert_eq!(a.elastic_count(), 3);
    for (f, w) in a
        .elastic_frequencies_hz()
        .iter()
        .zip(b.elastic_frequencies_hz())
    {
        eprintln!("mode {f} Hz (deck) vs {w} Hz, relative {:.1e}", rel(*f, *w));
        assert!(rel(*f, *w) < 1e-9, "{f} vs {w} Hz");
    }
    assert!(rel(a.m_cc(), b.m_cc()) < 1e-9);
    assert!(rel(a.total_mass(), b.total_mass()) < 1e-9);
    // The aerodynamics come from the deck: the boxes, k list, mirror and semichord.
    let aero = deck.model().aero.as_ref().unwrap();
    assert_eq!((aero.chordwise_panels, aero.spanwise_panels), (4, 6));
    assert_eq!(aero.reduced_frequencies, vec![0.0, 0.1, 0.3, 0.7, 1.4, 2.0]);
    assert!(
        rel(
            deck.reference_semichord().unwrap(),
            model.reference_semichord().unwrap()
        ) < 1e-12
    );
    assert_eq!(deck.corner_grids().unwrap(), model.corner_grids().unwrap());
    compare_flutter(&deck, &model, FlutterMethod::Pk);
    compare_flutter(&deck, &model, FlutterMethod::StateSpace);
    // The [structure] keys are applied when the deck is read: a study or a design loop that
    // edits one would silently keep the old fin, so the edit is refused by name.
    for key in ["structure.shaft_inertia", "structure.hinge_spring"] {
        let e = deck.model().with_value(key, 2e-5).unwrap_err().to_string();
        assert!(
            e.contains(key) && e.contains("applied when the deck is read"),
            "{e}"
        );
    }
    let e = deck
        .model()
        .with_value("shaft.torsional_stiffness", 1.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("change the deck"), "{e}");
}

#[test]
fn pure_flutter_deck_runs_asefin_flutter_json() {
    let wing = decks().join("wing.toml");
    let stdout = crate::support::asefin_ok(&[
        "flutter".as_ref(),
        wing.as_os_str(),
        "--method".as_ref(),
        "pk".as_ref(),
        "--json".as_ref(),
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    // One schema whatever the model: the crossings under `flutter`, the deck's condition
    // under `conditions`.
    let crossings = v["flutter"].as_array().unwrap();
    assert!(!crossings.is_empty(), "{v}");
    assert_eq!(v["conditions"][0]["mach"].as_f64(), Some(0.75));
    assert_eq!(v["conditions"][0]["nastran_method"], "PK");
    for c in crossings {
        assert_eq!(c["density"].as_f64(), Some(1.225));
        assert_eq!(c["aero_mach"].as_f64(), Some(0.75));
        let (u, f) = (
            c["velocity"].as_f64().unwrap(),
            c["frequency_hz"].as_f64().unwrap(),
        );
        assert!((200.0..=600.0).contains(&u) && f > 0.0, "{c}");
    }
    let deck = Pipeline::from_path(&decks().join("wing.toml")).unwrap();
    assert!(
        !deck
            .model()
            .structure_model
            .plate_deck()
            .unwrap()
            .has_hinge()
    );
    let model = tiny_model(false);
    let n = compare_flutter(&deck, &model, FlutterMethod::Pk);
    assert_eq!(n, crossings.len());
    let first =
        &asefin::deck_flutter::deck_flutter(&deck, FlutterMethod::Pk, DampingConvention::default())
            .unwrap()[0];
    let x = &first.analysis.report.flutter[0];
    assert!(rel(crossings[0]["velocity"].as_f64().unwrap(), x.velocity) < 1e-12);
    compare_flutter(&deck, &model, FlutterMethod::StateSpace);
}

#[test]
fn deck_model_errors_name_the_key() {
    let dir = crate::support::Scratch::new("deck");
    let bdf = decks().join("tiny_fin.bdf");
    let model = |extra: &str| {
        let path = dir.join("m.toml");
        std::fs::write(
            &path,
            format!(
                "[structure]\nsource = \"nastran\"\nbdf = {:?}\n{extra}",
                bdf.display().to_string()
            ),
        )
        .unwrap();
        ModelFile::from_path(&path)
            .map(|_| ())
            .unwrap_err()
            .to_string()
    };
    let e = model("hinge_spring = 300\n[fin]\nroot_chord = 0.2\n");
    assert!(
        e.contains("fin") && e.contains("comes from the deck"),
        "{e}"
    );
    let e = model("hinge_spring = 301\n");
    assert!(
        e.contains(":4:16: structure.hinge_spring: got 301") && e.contains("component 5"),
        "{e}"
    );
    let e = model("");
    assert!(
        e.contains("CELAS2 300") && e.contains("need the hinge"),
        "{e}"
    );
    let e = model("hinge_spring = 300\nshaft_inertia = -1.0\n");
    assert!(e.contains("structure.shaft_inertia: got -1"), "{e}");
    // A key of the model file overrides the deck's; the others stay the deck's.
    std::fs::write(
        dir.join("o.toml"),
        format!(
            "[structure]\nsource = \"nastran\"\nbdf = {:?}\nhinge_spring = 300\n[aero]\nchordwise_panels = 8\n[modes]\ncount = 2\n",
            bdf.display().to_string()
        ),
    )
    .unwrap();
    let over = ModelFile::from_path(&dir.join("o.toml")).unwrap();
    let a = over.aero.as_ref().unwrap();
    assert_eq!(
        (a.chordwise_panels, a.spanwise_panels, a.mach),
        (8, 6, 0.75)
    );
    assert_eq!(
        (over.modes.count, over.modes.damping_ratio),
        (Some(2), 0.02)
    );
    let ok = ModelFile::from_path(&decks().join("tiny_fin.toml")).unwrap();
    let e = ok
        .with_value("shaft.torsional_stiffness", 100.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("change the deck"), "{e}");
    assert!(
        ok.with_value("flight.velocity", 200.0)
            .unwrap()
            .structure_model
            .plate_deck()
            .is_some()
    );
}

/// A deck's modes are sized by the deck's own mesh, not by a `[mesh]`: tiny_fin.bdf's 9 CQUAD4
/// on 16 plate grids are n = 3 · 16 + 3 = 51 degrees of freedom (with the shaft's), so the
/// dense eigensolver's estimate is 10 n³ flop and 3 n² doubles; a `[limits]` below it is
/// refused at `[structure] bdf`, the key that sizes it.
#[test]
fn deck_modes_are_costed_on_the_decks_own_grids() {
    let model = ModelFile::from_path(&decks().join("tiny_fin.toml")).unwrap();
    assert_eq!(model.element_count(), 9);
    let n = 51.0_f64;
    let cost = model.modes_cost();
    assert_eq!(
        (cost.flops, cost.bytes),
        (10.0 * n.powi(3), 3.0 * n * n * 8.0)
    );
    let dir = crate::support::Scratch::new("deck-cost");
    let path = dir.join("m.toml");
    // One aerodynamic box, so the modes are the larger stage.
    std::fs::write(
        &path,
        format!(
            "[structure]\nsource = \"nastran\"\nbdf = {:?}\nhinge_spring = 300\n[aero]\nchordwise_panels = 1\nspanwise_panels = 1\n[limits]\nwork_gflop = 1e-4\n",
            decks().join("tiny_fin.bdf").display().to_string()
        ),
    )
    .unwrap();
    let e = ModelFile::from_path(&path).unwrap_err().to_string();
    assert!(
        e.contains(":3:7: structure.bdf: got ")
            && e.contains("the deck's 9 plate elements on 16 grids"),
        "{e}"
    );
}

/// A fin with its thickness given per element, exported as a SOL 145 deck and read back through
/// `[structure]`, is the deck's own 4 × 3 mesh (12 CQUAD4 on 20 grids, not a `[mesh]`), and the
/// thin-plate warning names the element of the largest thickness-to-dimension ratio: 15 mm in
/// the tip strip (the last of its four equal ones, CQUAD4 12), whose centroid stands at 5/6 of
/// the span, where the chord is 0.3 − 0.2 · 5/6 = 0.133 m and the span, 0.12 m, the smaller
/// dimension. `asefin check` prints that mesh by its counts.
#[test]
fn a_decks_thickness_per_element_is_judged_element_by_element() {
    let tip = "0.015, 0.015, 0.015, 0.015";
    let fin = format!(
        "[fin]\nroot_chord = 0.30\ntip_chord = 0.10\nspan = 0.12\nle_sweep_deg = 40.0\nhinge_x = 0.12\nthickness_per_element = [0.004, 0.004, 0.004, 0.004, 0.005, 0.005, 0.005, 0.005, {tip}]\n[material]\nyoungs_modulus = 71.7e9\npoisson = 0.33\ndensity = 2810.0\n[shaft]\ntorsional_stiffness = 500.0\nbending_stiffness = 2000.0\n[mesh]\nchordwise = 4\nspanwise = 3\n[modes]\ncount = 4\n[aero]\nmach = 0.6\n"
    );
    let model = ModelFile::from_toml_str(&fin, "fin.toml").unwrap();
    let decks =
        asefin::nastran::export_decks(&Pipeline::new(model), asefin_nastran::FieldFormat::Large)
            .unwrap();
    let dir = crate::support::Scratch::new("deck-thick");
    std::fs::write(dir.join("fin.bdf"), &decks.sol145).unwrap();
    let text = "[structure]\nsource = \"nastran\"\nbdf = \"fin.bdf\"\nhinge_spring = 800001\n";
    std::fs::write(dir.join("deck.toml"), text).unwrap();
    let deck = ModelFile::from_path(&dir.join("deck.toml")).unwrap();
    assert_eq!(deck.element_count(), 12);
    assert_eq!(
        deck.structure_model.plate_deck().unwrap().mesh.grid_count(),
        20
    );
    let thin_plate: Vec<&String> = deck
        .warnings()
        .iter()
        .filter(|w| w.contains("plate theory assumes a thin fin"))
        .collect();
    assert_eq!(thin_plate.len(), 1, "{:?}", deck.warnings());
    assert!(
        thin_plate[0].contains("fin.thickness_per_element: got 0.015: 0.015 m thick in CQUAD4 12,")
            && thin_plate[0].contains("(0.12 m)"),
        "{}",
        thin_plate[0]
    );
    let os = std::ffi::OsStr::new;
    let check = crate::support::asefin_ok(&[os("check"), dir.join("deck.toml").as_os_str()]);
    let sections: serde_json::Value = serde_json::from_str(&check).unwrap();
    assert_eq!(
        sections["mesh"],
        serde_json::json!({"elements": 12, "grids": 20})
    );
    // Nastran's generalized matrices are no modes of a plate deck.
    std::fs::write(
        dir.join("op4.toml"),
        format!("{text}[modes]\nsource = \"op4\"\n"),
    )
    .unwrap();
    let e = ModelFile::from_path(&dir.join("op4.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains(":6:10: modes.source: got op4"), "{e}");
}

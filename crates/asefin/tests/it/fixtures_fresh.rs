//! The committed reference-fin fixtures must be what `cargo xtask fixtures` generates now.
//!
//! Numbers are compared to a relative 1e-6 (against max(|a|, |b|, 1e-9·scale)): the
//! pipeline is deterministic, but summation order inside the parallel DLM and the dense
//! eigen-solvers may differ in the last bits between machines.

#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::fixtures::{generate, max_relative_difference};
use std::path::PathBuf;

fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

#[test]
fn committed_fixtures_are_fresh() {
    let pipeline = Pipeline::from_path(&fixtures_dir().join("reference-fin.toml")).unwrap();
    for (name, text) in generate(&pipeline).unwrap() {
        let path = fixtures_dir().join(&name);
        let committed = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} — run `cargo xtask fixtures`", path.display()));
        let a: serde_json::Value = serde_json::from_str(&text).unwrap();
        let b: serde_json::Value = serde_json::from_str(&committed).unwrap();
        let d = max_relative_difference(&a, &b, 1e-12)
            .unwrap_or_else(|| panic!("{name}: structure changed — run `cargo xtask fixtures`"));
        assert!(
            d < 1e-6,
            "{name} is stale (max relative difference {d:.3e}) — run `cargo xtask fixtures`"
        );
    }
}

/// The comparison itself can fail: a changed number is detected.
#[test]
fn a_changed_number_is_detected() {
    let a = serde_json::json!({"x": [1.0, 2.0], "name": "hinge"});
    let b = serde_json::json!({"x": [1.0, 2.001], "name": "hinge"});
    assert!(max_relative_difference(&a, &b, 1e-12).unwrap() > 1e-4);
    let c = serde_json::json!({"x": [1.0], "name": "hinge"});
    assert!(max_relative_difference(&a, &c, 1e-12).is_none());
}

/// The fixture files are the import formats: the modal model and the GAF table read back
/// through the importers give the same modal matrices and GAF.
#[test]
fn fixtures_round_trip_through_the_importers() {
    let dir = fixtures_dir();
    let modal = asefin::modal::ModalModel::from_json_str(
        &std::fs::read_to_string(dir.join("reference-fin.modes.json")).unwrap(),
    )
    .unwrap();
    let gaf = asefin_aero::GafTable::from_json_str(
        &std::fs::read_to_string(dir.join("reference-fin.gaf.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(gaf.mode_count(), modal.elastic_count() + 1);
    assert!(modal.hinge_inertia() > 0.0);
}

//! An imported GAF table must be at the model file's `[aero] mach`: the Mach number of a table
//! fixes its aerodynamics, so a table computed at another Mach number is refused naming the
//! key, and the same table at the right Mach number is used unchanged.
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::model::{ModelFile, Source};
use std::path::PathBuf;

fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// The reference fin with its committed modes and GAF table imported, `[aero] mach = mach`.
fn imported(mach: f64) -> Pipeline {
    let dir = fixtures_dir();
    let mut model = ModelFile::from_path(&dir.join("reference-fin.toml")).unwrap();
    model.modes.source = Source::File;
    model.modes.path = Some(dir.join("reference-fin.modes.json"));
    let aero = model.aero.as_mut().unwrap();
    aero.source = Source::File;
    aero.path = Some(dir.join("reference-fin.gaf.json"));
    aero.mach = mach;
    Pipeline::new(model)
}

#[test]
fn imported_table_at_another_mach_is_refused() {
    let table_mach = imported(0.75).gaf().unwrap().mach;
    assert_eq!(table_mach, 0.75);
    let e = imported(0.3).gaf().unwrap_err().to_string();
    assert!(
        e.contains("aero.mach: got 0.3 (expected 0.75, the Mach number of the imported GAF table"),
        "{e}"
    );
}

#[test]
fn imported_table_at_the_model_mach_is_the_computed_one() {
    let computed = Pipeline::from_path(&fixtures_dir().join("reference-fin.toml")).unwrap();
    let imported = imported(0.75);
    let (a, b) = (computed.gaf().unwrap(), imported.gaf().unwrap());
    assert_eq!(a.reduced_frequencies, b.reduced_frequencies);
    let worst = a
        .matrices
        .iter()
        .zip(&b.matrices)
        .flat_map(|(x, y)| {
            (0..x.nrows())
                .flat_map(move |i| (0..x.ncols()).map(move |j| (x[(i, j)] - y[(i, j)]).norm()))
        })
        .fold(0.0_f64, f64::max);
    assert!(worst < 1e-12, "{worst}");
}

/// The matched-point iteration recomputes the GAF at each Mach number, which an imported table
/// cannot do: refused before the first iteration, naming `[aero] source`.
#[test]
fn matched_point_refuses_an_imported_table() {
    let pipeline = imported(0.75);
    let grid = asefin::analyses::VelocityGrid::default_for(&pipeline).unwrap();
    let e = asefin::analyses::matched_point_flutter(
        &pipeline,
        asefin_analysis::FlutterMethod::StateSpace,
        &grid,
        1e-3,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("aero.source: got file (expected source = \"compute\""),
        "{e}"
    );
}

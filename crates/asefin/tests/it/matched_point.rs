//! Matched-point flutter on the reference fin: the iteration must end on its definition,
//! M = U_f / a(h) (ISA-1976 sea level a = 340.294 m/s), with the GAF recomputed at that Mach.

#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::analyses::{VelocityGrid, matched_point_flutter};
use asefin_analysis::FlutterMethod;
use std::path::PathBuf;

#[test]
fn matched_point_satisfies_mach_equals_flutter_speed_over_sound_speed() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let pipeline = Pipeline::from_path(&path).unwrap();
    let grid = VelocityGrid {
        start: 150.0,
        stop: 400.0,
        count: 51,
    };
    let p = matched_point_flutter(&pipeline, FlutterMethod::StateSpace, &grid, 1e-4)
        .unwrap()
        .point()
        .unwrap();
    assert!((p.mach - p.velocity / 340.294).abs() < 2e-4, "{p:?}");
    // A different starting Mach (0.75) than the result: at least one GAF recomputation.
    assert!(p.iterations >= 1);
}

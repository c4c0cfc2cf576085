//! The clamped-root fin (no `[shaft]`: a cantilever wing on a wall or a fixed fin on a body)
//! through flutter: the p-k method on the GAF table and the state space on its RFA agree, and
//! the clamped root is the limit of an ever stiffer shaft (a second construction of the same
//! boundary condition: every spring of the shaft at 10⁹ in its units).
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::analyses::VelocityGrid;
use asefin::model::ModelFile;
use asefin_analysis::FlutterMethod;
use std::path::PathBuf;

fn reference_text() -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    std::fs::read_to_string(path).unwrap()
}

/// The reference fin with its `[shaft]` section replaced by `shaft` (empty: clamped root).
fn fin_with_shaft(shaft: &str) -> Pipeline {
    let text = reference_text();
    let start = text.find("[shaft]").unwrap();
    let end = text.find("[mesh]").unwrap();
    let text = format!("{}{shaft}{}", &text[..start], &text[end..]);
    Pipeline::new(ModelFile::from_toml_str(&text, "cantilever.toml").unwrap())
}

fn first_flutter(pipeline: &Pipeline, method: FlutterMethod) -> (f64, f64) {
    let grid = VelocityGrid {
        start: 20.0,
        stop: 900.0,
        count: 150,
    };
    let result = asefin::analyses::flutter(pipeline, method, &grid).unwrap();
    let f = result
        .report
        .first_flutter()
        .expect("the cantilever fin flutters");
    (f.velocity, f.frequency_hz)
}

#[test]
fn clamped_root_flutter_by_two_methods_and_as_the_stiff_shaft_limit() {
    let clamped = fin_with_shaft("");
    let (u_pk, f_pk) = first_flutter(&clamped, FlutterMethod::Pk);
    let (u_ss, f_ss) = first_flutter(&clamped, FlutterMethod::StateSpace);
    eprintln!(
        "clamped root: p-k {u_pk:.2} m/s {f_pk:.1} Hz; state space {u_ss:.2} m/s {f_ss:.1} Hz"
    );
    // The speeds agree to 0.054 % (asserted 0.11 %, twice that); the frequencies to 2.8 %
    // (asserted 4 %: the 4-lag Roger fit at k ≈ 0.2 of this cantilever, whose flutter mode is
    // stiffer than the reference fin's).
    assert!((u_ss - u_pk).abs() < 1.1e-3 * u_pk, "{u_ss} vs {u_pk}");
    assert!((f_ss - f_pk).abs() < 0.04 * f_pk, "{f_ss} vs {f_pk}");

    let stiff = fin_with_shaft(
        "[shaft]\ntorsional_stiffness = 1.0e9\nbending_stiffness = 1.0e9\ntranslational_stiffness = 1.0e9\ninertia = 1.0e-9\n\n",
    );
    let clamped_modes = clamped.modal().unwrap().elastic_frequencies_hz().to_vec();
    let stiff_modes = stiff.modal().unwrap().elastic_frequencies_hz().to_vec();
    for (c, s) in clamped_modes.iter().zip(&stiff_modes) {
        // Measured 1.33e-4 (the 10⁹ springs' compliance and the shaft's 10⁻⁹ inertia): twice that.
        assert!(
            (c - s).abs() < 3e-4 * c,
            "{clamped_modes:?} vs {stiff_modes:?}"
        );
    }
    let (u_stiff, f_stiff) = first_flutter(&stiff, FlutterMethod::Pk);
    eprintln!(
        "stiff shaft: p-k {u_stiff:.2} m/s {f_stiff:.1} Hz (against clamped {:.2e}; modes {:.2e})",
        u_stiff / u_pk - 1.0,
        clamped_modes
            .iter()
            .zip(&stiff_modes)
            .map(|(c, s)| (s / c - 1.0).abs())
            .fold(0.0, f64::max)
    );
    // Measured −1.4e-6; the bound is the crossing search's precision (1e-3 m/s, 2e-6 of
    // U_F) with a factor of 5.
    assert!((u_stiff - u_pk).abs() < 1e-5 * u_pk, "{u_stiff} vs {u_pk}");
    // The reference fin's compliant shaft flutters lower than the clamped cantilever.
    let (u_reference, _) = first_flutter(
        &fin_with_shaft(&{
            let t = reference_text();
            t[t.find("[shaft]").unwrap()..t.find("[mesh]").unwrap()].to_string()
        }),
        FlutterMethod::Pk,
    );
    assert!(u_reference < u_pk, "{u_reference} vs {u_pk}");
}

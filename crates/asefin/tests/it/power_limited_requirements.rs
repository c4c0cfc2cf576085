//! Table 1's settling requirement "up to 15°" is a large-signal one: `actuator_report` checks
//! it on simulated power-limited rigid-loop steps besides the linear loop. Independent truth:
//! a linear loop settles in the same time at every amplitude, and the 24 V / 10 A limit can only
//! slow a step down, more so the larger it is (the 15° step saturates the voltage, the 1° step
//! hardly).

#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::analyses::actuator_report;
use std::path::PathBuf;

#[test]
fn power_limited_settling_is_checked_and_slower_than_linear() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let pipeline = Pipeline::from_path(&path).unwrap();
    let report = actuator_report(&pipeline, false).unwrap();
    let measured = |name: &str| report.checks.check(name).unwrap().measured;
    let linear = measured("settling_time_15deg");
    assert_eq!(linear, measured("settling_time_1deg"));
    let limited_1 = measured("settling_time_1deg_power_limited");
    let limited_15 = measured("settling_time_15deg_power_limited");
    assert!(
        limited_1 > linear && limited_15 >= limited_1,
        "{linear} {limited_1} {limited_15}"
    );
    assert!(report.checks.all_passed);
}

/// A PD with too little derivative action for its proportional gain (K_D/K_P = 3 ms against the
/// hand-gain fin's 7.7 ms; its 0.04 N·m/A motor) meets the linear settling requirement but not
/// the power-limited 15° one (about 75 ms), and the report's verdict must say so.
#[test]
fn a_pd_too_weak_in_damping_fails_the_power_limited_check() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/reference-fin-hand-gains.toml");
    let mut model = asefin::model::ModelFile::from_path(&path).unwrap();
    model.controller = Some(asefin::model::ControllerSection::given(
        2000.0,
        6.0,
        Some(1.3e-3),
    ));
    let report = actuator_report(&Pipeline::new(model), false).unwrap();
    let check = |name: &str| report.checks.check(name).unwrap().clone();
    assert!(check("settling_time_15deg").passed);
    let limited = check("settling_time_15deg_power_limited");
    assert!(!limited.passed && limited.measured > 0.06, "{limited:?}");
    assert!(!report.checks.all_passed);
}

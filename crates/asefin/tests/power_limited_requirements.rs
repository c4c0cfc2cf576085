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
    // The verdict covers the new checks.
    let all = report.checks.checks.iter().all(|c| c.passed);
    assert_eq!(report.checks.all_passed, all);
}

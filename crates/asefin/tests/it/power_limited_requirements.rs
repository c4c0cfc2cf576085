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

/// Table 1 on the loop the model flies (the elastic AEM1 loop at `[flight]`, power-limited), on
/// a user's fin (the clipped delta): the steady-state error of the simulated 15° step against
/// 1 − the DC gain θ_out/θ_com of the linear AEM1 closed loop (the limits are inactive once the
/// step has settled; the DC gain −C A⁻¹ B + D is a second computation of it), and `asefin step`
/// printing the same verdicts as `asefin actuator` for the same step.
#[test]
fn table_1_is_checked_on_the_loop_flown() {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/clipped-delta-fin.toml");
    let pipeline = Pipeline::from_path(&path).unwrap();
    let report = actuator_report(&pipeline, false).unwrap();
    let check = |name: &str| report.checks.check(name).unwrap().clone();
    let error = check("steady_state_error_15deg_aem1_power_limited");
    let lp = pipeline
        .topology(asefin_actuator::topology::Topology::Aem1)
        .unwrap();
    let g = asefin_statespace::dc_gain(&lp.closed_loop).unwrap();
    let (i, o) = (
        lp.closed_loop.input_index("theta_com").unwrap(),
        lp.closed_loop.output_index("transmission_output").unwrap(),
    );
    let closed_form = (1.0 - g[(o, i)]).abs();
    assert!(
        (error.measured - closed_form).abs() < 1e-5,
        "simulated {} against 1 - DC gain {closed_form}",
        error.measured
    );
    let settling = check("settling_time_15deg_aem1_power_limited");
    assert!(
        !settling.passed,
        "the clipped delta's servo settles the 15° step too slowly"
    );
    let moment = check("hinge_moment_15deg_aem1_power_limited");
    assert!((moment.requirement - 60.0 * 0.85 * 0.07 * 12.0).abs() < 1e-9);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args([
            "step",
            path.to_str().unwrap(),
            "--amplitude-deg",
            "15",
            "--sample",
            "5e-5",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    for c in [&error, &settling, &moment] {
        let verdict = if c.passed { "pass" } else { "FAIL" };
        let line = text
            .lines()
            .find(|l| l.starts_with("Table 1:") && l.contains(c.name.as_str()))
            .unwrap_or_else(|| panic!("no {} in\n{text}", c.name));
        assert!(line.ends_with(verdict), "{line} against {verdict}");
    }
}

/// `[actuator] current_loop_bandwidth_hz` reaches the drive. A current loop of finite bandwidth
/// approaches the 10 A limit exponentially instead of at the full rate: on the rigid loop's 15°
/// step (measured, not a theorem: a slower loop could also settle sooner by overshooting less)
/// a 300 Hz loop acts longer than the exact hold, the step settles no sooner and the current
/// never passes 10 A; a loop of 1 MHz is the hold (the sim's own convergence test) within 1e-6
/// of the command — so the key reaches the drive and its limit is the default.
#[test]
fn a_finite_current_loop_slows_the_limited_step() {
    use asefin::analyses::{StepRequest, step_response};
    use asefin_actuator::topology::Topology;
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let base = asefin::model::ModelFile::from_path(&path).unwrap();
    let with_loop = |hz: Option<f64>| {
        let mut model = base.clone();
        model.actuator.as_mut().unwrap().current_loop_bandwidth_hz = hz;
        let pipeline = Pipeline::new(model);
        step_response(
            &pipeline,
            &StepRequest::new(Topology::Rigid, 15f64.to_radians()),
        )
        .unwrap()
    };
    let hold = with_loop(None);
    let slow = with_loop(Some(300.0));
    let fast = with_loop(Some(1.0e6));
    let (mh, ms) = (&hold.summary.metrics, &slow.summary.metrics);
    assert!(mh.current_limited_time > 1e-3, "{mh:?}");
    assert!(
        ms.current_limited_time > mh.current_limited_time,
        "{ms:?} {mh:?}"
    );
    assert!(
        ms.settling_time.unwrap() >= mh.settling_time.unwrap(),
        "{ms:?} {mh:?}"
    );
    let peak = slow
        .history
        .signal("current")
        .unwrap()
        .iter()
        .fold(0.0_f64, |m, i| m.max(i.abs()));
    assert!(peak <= 10.0 * (1.0 + 1e-9), "peak current {peak} A");
    let angle = |r: &asefin::analyses::StepResponse| {
        r.history.signal("transmission_output").unwrap().to_vec()
    };
    let difference = angle(&hold)
        .iter()
        .zip(angle(&fast))
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(difference < 1e-6 * 15f64.to_radians(), "{difference:e}");
}

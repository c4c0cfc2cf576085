//! Mode tracking through a frequency crossing, loop margins against analytic values, sweep
//! determinism across thread counts, bad-input errors, JSON fields and CSV/SVG outputs.
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_analysis::{
    AnalysisError, FlightCondition, FlightSchedule, MarginOptions, ModeLabels,
    StateSpaceFlutterOptions, loop_stability, run_sweep, run_sweep_with_threads,
    state_space_flutter,
};
use asefin_core::{Mat, StateSpace, linalg};
use support::{TypicalSection, karpel_matrix, roger_fit, table_k};

/// Two uncoupled modes in rotated coordinates: ω₁ = 10 + 0.1U rises, ω₂ = 20 − 0.1U falls
/// (they cross at U = 50 m/s), mode 2's damping 2ζω₂(1 − U/80) goes negative at 80 m/s.
/// Displacements q = R η with R a 30° rotation, so the in-vacuo shapes are R's columns.
fn crossing_system(p: &FlightCondition) -> Result<Mat<f64>, String> {
    let u = p.velocity;
    let (w1, w2) = (10.0 + 0.1 * u, 20.0 - 0.1 * u);
    let (c1, c2) = (0.04 * w1, 0.04 * w2 * (1.0 - u / 80.0));
    let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
    let r = Mat::from_fn(2, 2, |i, j| [[c, -s], [s, c]][i][j]);
    let kd = Mat::from_fn(
        2,
        2,
        |i, j| if i == j { [w1 * w1, w2 * w2][i] } else { 0.0 },
    );
    let cd = Mat::from_fn(2, 2, |i, j| if i == j { [c1, c2][i] } else { 0.0 });
    let k = &r * &kd * r.transpose();
    let cm = &r * &cd * r.transpose();
    Ok(Mat::from_fn(4, 4, |i, j| match (i < 2, j < 2) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - 2 == i)),
        (false, true) => -k[(i - 2, j)],
        (false, false) => -cm[(i - 2, j - 2)],
    }))
}

fn crossing_labels() -> ModeLabels {
    let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
    ModeLabels {
        names: vec!["bending".into(), "torsion".into()],
        shapes: vec![vec![c, s], vec![-s, c]],
        frequencies: Some(vec![10.0, 20.0]),
    }
}

/// The state-space flutter analysis of [`crossing_system`] at ρ = 1 kg/m³, U = 0 … 100 m/s in
/// 5 m/s steps.
fn crossing_flutter() -> asefin_analysis::FlutterAnalysis {
    let schedule = FlightSchedule::Fixed {
        density: 1.0,
        mach: 0.0,
    };
    let velocities: Vec<f64> = (0..=20).map(|i| 5.0 * i as f64).collect();
    let options = StateSpaceFlutterOptions::new(0..2, crossing_labels());
    state_space_flutter(crossing_system, &schedule, &velocities, &options).unwrap()
}

/// Source: analytic — the branches are ω₁(U) and ω₂(U) exactly; after the crossing the
/// "bending" branch has the higher frequency (sorting would swap the labels), and flutter is
/// in "torsion" at U = 80 m/s with ω = 12 rad/s.
#[test]
fn mode_tracking_survives_frequency_crossing() {
    let r = crossing_flutter();
    let bending = &r.branches[0];
    let torsion = &r.branches[1];
    assert_eq!(bending.mode, "bending");
    for (b, t) in bending.points.iter().zip(&torsion.points) {
        let u = b.velocity;
        let wd1 = (10.0 + 0.1 * u) * (1.0f64 - 0.0004).sqrt();
        assert!(
            (b.eigenvalue_imag - wd1).abs() < 1e-6,
            "bending at {u}: {}",
            b.eigenvalue_imag
        );
        assert!((t.eigenvalue_real + 0.02 * (20.0 - 0.1 * u) * (1.0 - u / 80.0)).abs() < 1e-6);
    }
    let last = bending.points.len() - 1;
    assert!(bending.points[last].frequency_hz > torsion.points[last].frequency_hz);
    let f = &r.report.flutter[0];
    assert_eq!(r.report.flutter.len(), 1);
    assert_eq!(f.mode, "torsion");
    assert!((f.velocity - 80.0).abs() < 0.01, "{}", f.velocity);
    assert!((f.frequency_hz * 2.0 * std::f64::consts::PI - 12.0).abs() < 1e-3);
}

/// Source: analytic divergence — ẍ + 0.2ẋ + (100 − U) x = 0 diverges at U = 100 m/s.
#[test]
fn divergence_is_found_by_determinant_sign() {
    let system = |p: &FlightCondition| -> Result<Mat<f64>, String> {
        Ok(Mat::from_fn(2, 2, |i, j| {
            [[0.0, 1.0], [-(100.0 - p.velocity), -0.2]][i][j]
        }))
    };
    let schedule = FlightSchedule::Fixed {
        density: 1.225,
        mach: 0.0,
    };
    let velocities: Vec<f64> = (0..=12).map(|i| 10.0 * i as f64 + 3.0).collect();
    let options = StateSpaceFlutterOptions::new(0..1, ModeLabels::modal(["mode 1"]));
    let r = state_space_flutter(system, &schedule, &velocities, &options).unwrap();
    assert_eq!(r.report.divergence.len(), 1);
    let d = &r.report.divergence[0];
    assert!((d.velocity - 100.0).abs() < 0.01);
    assert_eq!(d.mode, "mode 1");
    assert!(r.report.flutter.is_empty());
}

fn companion(num0: f64, den: [f64; 3]) -> StateSpace {
    // num0 / (s³ + den[2] s² + den[1] s + den[0])
    let a = Mat::from_fn(3, 3, |i, j| {
        if i < 2 {
            f64::from(u8::from(j == i + 1))
        } else {
            -den[j]
        }
    });
    let b = Mat::from_fn(3, 1, |i, _| f64::from(u8::from(i == 2)));
    let c = Mat::from_fn(1, 3, |_, j| if j == 0 { num0 } else { 0.0 });
    StateSpace::new(a, b, c, Mat::zeros(1, 1)).unwrap()
}

/// Source: analytic — L = 4/(s+1)³: phase crossover ω = √3, GM = 20 log₁₀ 2 dB; gain
/// crossover ω = √(4^{2/3} − 1), PM = 180° − 3 atan ω; closed loop stable, N = 0.
#[test]
fn margins_of_third_order_lag() {
    let l = companion(4.0, [1.0, 3.0, 3.0]);
    let s = loop_stability(&l, &MarginOptions::default()).unwrap();
    let m = &s.margins;
    assert!((m.phase_crossover_omega.unwrap() - 3f64.sqrt()).abs() < 1e-7);
    assert!((m.gain_margin_db.unwrap() - 20.0 * 2f64.log10()).abs() < 1e-7);
    let wgc = (4f64.powf(2.0 / 3.0) - 1.0).sqrt();
    assert!((m.gain_crossover_omega.unwrap() - wgc).abs() < 1e-7);
    assert!((m.phase_margin_deg.unwrap() - (180.0 - 3.0 * wgc.atan().to_degrees())).abs() < 1e-6);
    assert!(s.stable && s.consistent);
    assert_eq!((s.open_loop_rhp_poles, s.nyquist_encirclements), (0, 0));
}

/// Source: analytic — L = 10/(s+1)³: (s+1)³ + 10 has roots −1 + 10^{1/3} e^{±iπ/3}
/// (Re = 0.077 > 0): two RHP closed-loop poles, Nyquist N = 2, GM = 20 log₁₀ 0.8 < 0.
#[test]
fn unstable_loop_counts_two_encirclements() {
    let l = companion(10.0, [1.0, 3.0, 3.0]);
    let s = loop_stability(&l, &MarginOptions::default()).unwrap();
    assert!(!s.stable);
    assert_eq!(s.closed_loop_rhp_poles, 2);
    assert_eq!(s.nyquist_encirclements, 2);
    assert_eq!(s.nyquist_closed_loop_rhp_poles, 2);
    assert!((s.margins.gain_margin_db.unwrap() - 20.0 * 0.8f64.log10()).abs() < 1e-7);
    assert!((s.closed_loop_max_real_part - (-1.0 + 0.5 * 10f64.cbrt())).abs() < 1e-9);
    assert!(s.consistent);
}

/// Source: analytic — L = 2/(s − 1): P = 1, closed loop s + 1 stable, so N = −1
/// (one counter-clockwise encirclement); the margin rule does not apply.
#[test]
fn open_loop_unstable_nyquist() {
    let l = StateSpace::new(
        Mat::from_fn(1, 1, |_, _| 1.0),
        Mat::from_fn(1, 1, |_, _| 1.0),
        Mat::from_fn(1, 1, |_, _| 2.0),
        Mat::zeros(1, 1),
    )
    .unwrap();
    let s = loop_stability(&l, &MarginOptions::default()).unwrap();
    assert_eq!(s.open_loop_rhp_poles, 1);
    assert_eq!(s.nyquist_encirclements, -1);
    assert_eq!(s.nyquist_closed_loop_rhp_poles, 0);
    assert!(s.stable && s.margin_rule_stable.is_none() && s.consistent);
}

/// Source: analytic — L = 1/(s(s+1)) (integrator indented): PM = 180° − 90° − atan ω_gc with
/// ω_gc² = (√5 − 1)/2; no phase crossover; closed loop stable.
#[test]
fn integrator_loop_phase_margin() {
    let l = StateSpace::new(
        Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [0.0, -1.0]][i][j]),
        Mat::from_fn(2, 1, |i, _| f64::from(u8::from(i == 1))),
        Mat::from_fn(1, 2, |_, j| f64::from(u8::from(j == 0))),
        Mat::zeros(1, 1),
    )
    .unwrap();
    let s = loop_stability(&l, &MarginOptions::default()).unwrap();
    let wgc = ((5f64.sqrt() - 1.0) / 2.0).sqrt();
    assert!((s.margins.gain_crossover_omega.unwrap() - wgc).abs() < 1e-7);
    assert!((s.margins.phase_margin_deg.unwrap() - (90.0 - wgc.atan().to_degrees())).abs() < 1e-6);
    assert!(s.margins.gain_margin_db.is_none());
    assert!(s.stable && s.consistent, "{:?}", s.notes);
    assert_eq!(s.nyquist_encirclements, 0);
}

/// Source: determinism requirement — a sweep of dynamic pressures on the typical section
/// (largest real part of the state-space eigenvalues per q) gives byte-identical CSV on 1 and
/// 2 threads; the values themselves change sign at the flutter dynamic pressure.
#[test]
fn sweep_is_identical_for_one_and_two_threads() {
    let s = TypicalSection::hodges_pierce();
    let k = table_k();
    let q: Vec<_> = k.iter().map(|&x| s.gaf(x)).collect();
    let lags = [0.05, 0.2, 0.5, 1.0];
    let rfa = roger_fit(&k, &q, &lags);
    let dynamic_pressures: Vec<f64> = (1..=400).map(|i| 10.0 * i as f64).collect();
    let point = |qd: &f64| {
        let u = (2.0 * qd / s.rho).sqrt();
        let a = karpel_matrix(&s, &rfa, &lags, u);
        let e = linalg::eigenvalues(a.as_ref(), "A").unwrap();
        e.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max)
    };
    let csv = |threads| {
        let r = run_sweep_with_threads(threads, &dynamic_pressures, point, None).unwrap();
        r.iter()
            .zip(&dynamic_pressures)
            .map(|(v, q)| format!("{q},{v:e}\n"))
            .collect::<String>()
    };
    let one = csv(1);
    let two = csv(2);
    assert_eq!(one, two);
    let max_re = run_sweep(&dynamic_pressures, point, None).unwrap();
    // Flutter at U ≈ 2.184·b·ω_θ ⇒ q ≈ 0.5ρU² ≈ 1825 Pa.
    assert!(max_re[0] < 0.0 && *max_re.last().unwrap() > 0.0);
}

/// Source: the error contract — empty and unordered inputs are named errors.
#[test]
fn bad_input_gives_clear_errors() {
    let schedule = FlightSchedule::Fixed {
        density: 1.0,
        mach: 0.0,
    };
    let options = StateSpaceFlutterOptions::new(0..2, crossing_labels());
    let err = state_space_flutter(crossing_system, &schedule, &[], &options).unwrap_err();
    assert!(matches!(err, AnalysisError::Empty { .. }));
    assert!(err.to_string().contains("velocities"), "{err}");
    let err = state_space_flutter(crossing_system, &schedule, &[10.0, 5.0], &options).unwrap_err();
    assert!(
        matches!(err, AnalysisError::NotIncreasing { index: 1, .. }),
        "{err}"
    );
    let bad = StateSpaceFlutterOptions::new(0..3, crossing_labels());
    assert!(state_space_flutter(crossing_system, &schedule, &[1.0], &bad).is_err());
    let failing =
        |_: &FlightCondition| -> Result<Mat<f64>, String> { Err("no GAF at this Mach".into()) };
    let err = state_space_flutter(failing, &schedule, &[1.0], &options).unwrap_err();
    assert!(err.to_string().contains("no GAF at this Mach") && err.to_string().contains("U = 1"));
    let err = run_sweep(&[] as &[f64], |x| *x, None).unwrap_err();
    assert!(matches!(err, AnalysisError::Empty { .. }));
    let mimo = StateSpace::new(
        Mat::zeros(1, 1),
        Mat::zeros(1, 2),
        Mat::zeros(1, 1),
        Mat::zeros(1, 2),
    )
    .unwrap();
    assert!(
        loop_stability(&mimo, &MarginOptions::default())
            .unwrap_err()
            .to_string()
            .contains("SISO")
    );
}

/// Source: the CLI contract of issue 8 — `{"flutter": [{"velocity", "frequency_hz", "mode",
/// "dynamic_pressure"}], "divergence": [...], "method": "state-space"}` (the facade's CSV
/// tables of the same data are tested in `asefin`'s `report_csv`).
#[test]
fn json_fields_and_outputs() {
    let r = crossing_flutter();
    let json: serde_json::Value = serde_json::to_value(&r.report).unwrap();
    assert_eq!(json["method"], "state-space");
    let f = &json["flutter"][0];
    for key in ["velocity", "frequency_hz", "mode", "dynamic_pressure"] {
        assert!(f.get(key).is_some(), "missing {key}");
    }
    assert!(json["divergence"].as_array().unwrap().is_empty());
}

/// Source: ISA-1976 via asefin-core — a one-mode model whose damping 2ζω(1 − M/0.5) vanishes
/// at Mach 0.5; on a matched-point schedule at 5 km it flutters at U = 0.5·a(5 km).
#[test]
fn matched_altitude_schedule_passes_mach_to_the_model() {
    let system = |p: &FlightCondition| -> Result<Mat<f64>, String> {
        let c = 2.0 * 0.05 * 30.0 * (1.0 - p.mach.unwrap() / 0.5);
        Ok(Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-900.0, -c]][i][j]))
    };
    let schedule = FlightSchedule::MatchedAltitude { altitude: 5000.0 };
    let velocities: Vec<f64> = (1..=30).map(|i| 10.0 * i as f64).collect();
    let options = StateSpaceFlutterOptions::new(0..1, ModeLabels::modal(["mode 1"]));
    let r = state_space_flutter(system, &schedule, &velocities, &options).unwrap();
    let a = asefin_core::atmosphere::Atmosphere::at_altitude(5000.0).unwrap();
    let f = &r.report.flutter[0];
    assert!(
        (f.velocity - 0.5 * a.speed_of_sound).abs() < 0.01,
        "{}",
        f.velocity
    );
    assert!((f.dynamic_pressure - 0.5 * a.density * f.velocity * f.velocity).abs() < 1e-6);
    let mach_at_point = r.branches[0].points[9].mach;
    assert!((mach_at_point - 100.0 / a.speed_of_sound).abs() < 1e-12);
}

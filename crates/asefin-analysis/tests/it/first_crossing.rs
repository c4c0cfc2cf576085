//! The eigenvalues-only first-crossing flutter search of studies against two independent truths:
//! the tracked root locus (eigenvectors, mode tracking, every onset refined) on the same grids,
//! and known flutter speeds — an analytic two-mode system with a hump mode, and the Hodges &
//! Pierce typical section (exact flutter determinant, published U/(bω_θ) ≈ 2.18).
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_analysis::{
    FirstCrossingOptions, FlightCondition, FlightSchedule, ModeLabels, StateSpaceFlutterOptions,
    first_flutter_crossing, state_space_flutter,
};
use asefin_core::Mat;
use support::{TypicalSection, exact_flutter, roger_model};

const SCHEDULE: FlightSchedule = FlightSchedule::Fixed {
    density: 1.225,
    mach: 0.3,
};

/// Two uncoupled modes ẍ_i + c_i(U) ẋ_i + ω_i² x_i = 0, ω = 20 and 50 rad/s, with
/// c₁ = 10⁻⁴ (U − 100)(U − 140): a hump mode, unstable between 100 and 140 m/s exactly;
/// c₂ = 10⁻² (200 − U): flutter of mode 2 at 200 m/s exactly.
fn hump_system(p: &FlightCondition) -> Result<Mat<f64>, String> {
    let u = p.velocity;
    let (w1, w2) = (20.0, 50.0);
    let c1 = 1e-4 * (u - 100.0) * (u - 140.0);
    let c2 = 1e-2 * (200.0 - u);
    let mut a = Mat::zeros(4, 4);
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    a[(2, 0)] = -w1 * w1;
    a[(3, 1)] = -w2 * w2;
    a[(2, 2)] = -c1;
    a[(3, 3)] = -c2;
    Ok(a)
}

/// The tracked locus' lowest flutter point on `grid`: (velocity, frequency \[Hz\]).
fn tracked(grid: &[f64]) -> Option<(f64, f64)> {
    let options = StateSpaceFlutterOptions::new(0..2, ModeLabels::modal(["one", "two"]));
    let r = state_space_flutter(hump_system, &SCHEDULE, grid, &options).unwrap();
    r.report
        .first_flutter()
        .map(|f| (f.velocity, f.frequency_hz))
}

fn first(grid: &[f64]) -> Option<(f64, f64)> {
    first_flutter_crossing(
        hump_system,
        &SCHEDULE,
        grid,
        &FirstCrossingOptions::default(),
    )
    .unwrap()
    .map(|f| (f.velocity, f.frequency_hz))
}

fn grid(start: f64, stop: f64, step: f64) -> Vec<f64> {
    let n = ((stop - start) / step).round() as usize;
    (0..=n).map(|i| start + step * i as f64).collect()
}

/// Source: analytic (Re λ₁ = −c₁/2 changes sign at 100 and 140 m/s, Re λ₂ at 200 m/s). The
/// hump over grid points is found by its onset at 100 m/s, as the tracked locus lists first;
/// a hump between two grid points (95 → 145 m/s) is missed by both, which report mode 2 at
/// 200 m/s; with the hump unstable at the first velocity (120 m/s) both report mode 2 too.
/// Speeds agree within the refinement tolerance, frequencies with Im λ/2π.
#[test]
fn hump_mode_first_crossing_matches_the_tracked_locus() {
    let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
    for (g, expected) in [
        (grid(10.0, 300.0, 10.0), 100.0),
        (
            [grid(10.0, 95.0, 5.0), grid(145.0, 300.0, 5.0)].concat(),
            200.0,
        ),
        (grid(120.0, 300.0, 7.0), 200.0),
    ] {
        let (u, f) = first(&g).unwrap();
        let (ut, ft) = tracked(&g).unwrap();
        assert!((u - expected).abs() < 2e-3, "{u} vs {expected}");
        assert!((u - ut).abs() < 2e-3, "{u} vs tracked {ut}");
        let w = if expected == 100.0 { 20.0 } else { 50.0 };
        // |λ| = ω at c = 0: Im λ = ω at the crossing to the tolerance.
        assert!((f / hz(w) - 1.0).abs() < 1e-4, "{f} Hz");
        assert!((f / ft - 1.0).abs() < 1e-4, "{f} vs tracked {ft}");
    }
    // Entirely stable grid: no crossing, from either search.
    assert_eq!(first(&grid(150.0, 195.0, 5.0)), None);
    assert_eq!(tracked(&grid(150.0, 195.0, 5.0)), None);
}

/// Source: the whole sweep (second run of the same method) and the analytic onsets (mode 1 at
/// 100 m/s, mode 2 at 200 m/s). A sweep stopped after the first onset beyond a velocity keeps
/// the whole sweep's lowest crossing, bit for bit, and its branch points up to the stop, and
/// solves nothing beyond: it ends at the first grid point at or above that velocity by which
/// an onset exists (the bracket's end 110 m/s for a stop at 50 m/s, 150 m/s for a stop at
/// 150 m/s); without an onset (grid 150–195 m/s) it sweeps to the end.
#[test]
fn a_sweep_stopped_after_the_first_onset_keeps_the_lowest_crossing() {
    let run = |g: &[f64], stop: Option<f64>| {
        let options = StateSpaceFlutterOptions {
            stop_after_first_onset: stop,
            ..StateSpaceFlutterOptions::new(0..2, ModeLabels::modal(["one", "two"]))
        };
        state_space_flutter(hump_system, &SCHEDULE, g, &options).unwrap()
    };
    let g = grid(10.0, 300.0, 10.0);
    let whole = run(&g, None);
    assert_eq!(
        whole.report.flutter.len(),
        2,
        "the hump at 100 and mode 2 at 200 m/s"
    );
    for (stop, last) in [(50.0, 110.0), (150.0, 150.0)] {
        let stopped = run(&g, Some(stop));
        assert_eq!(stopped.report.first_flutter(), whole.report.first_flutter());
        assert_eq!(
            stopped.report.flutter.len(),
            1,
            "mode 2's onset at 200 m/s is beyond"
        );
        for (s, w) in stopped.branches.iter().zip(&whole.branches) {
            let end = s.points.last().unwrap().velocity;
            assert!(
                (end - last).abs() < 1e-9,
                "stop {stop}: ends at {end}, not {last}"
            );
            assert_eq!(s.points[..], w.points[..s.points.len()]);
        }
    }
    let stable = grid(150.0, 195.0, 5.0);
    let s = run(&stable, Some(150.0));
    assert_eq!(s.branches[0].points.len(), stable.len());
    assert!(s.report.flutter.is_empty());
}

/// Source: Hodges & Pierce §5.5 (U/(bω_θ) ≈ 2.18) and the exact flutter determinant; the
/// tracked root locus on the same Roger state space (asefin-rfa, asefin-statespace) is the
/// second method: the first crossing equals its flutter speed within 2 × 10⁻³ m/s and its
/// frequency within 10⁻⁵, and the exact speed within the RFA's 2 %.
#[test]
fn typical_section_first_crossing_matches_the_tracked_locus() {
    let s = TypicalSection::hodges_pierce();
    let (model, labels) = roger_model(&s, vec![0.05, 0.2, 0.5, 1.0]);
    let schedule = s.fixed_schedule();
    let velocities = s.velocities();
    let system =
        |p: &FlightCondition| -> Result<Mat<f64>, String> { Ok(model.state_space(p).unwrap().a) };
    let ns = model.structure().n_elastic();
    let tracked = state_space_flutter(
        system,
        &schedule,
        &velocities,
        &StateSpaceFlutterOptions::new(0..ns, labels),
    )
    .unwrap();
    let t = tracked.report.first_flutter().unwrap();
    let f = first_flutter_crossing(
        system,
        &schedule,
        &velocities,
        &FirstCrossingOptions::default(),
    )
    .unwrap()
    .unwrap();
    assert!(
        (f.velocity - t.velocity).abs() < 2e-3,
        "{} vs {}",
        f.velocity,
        t.velocity
    );
    assert!((f.frequency_hz / t.frequency_hz - 1.0).abs() < 1e-5);
    let (u_exact, _) = exact_flutter(&s);
    assert!((f.velocity / u_exact - 1.0).abs() < 0.02);
    assert!((s.reduced_velocity(f.velocity) / 2.18 - 1.0).abs() < 0.02);
    assert!((f.dynamic_pressure / (0.5 * s.rho * f.velocity * f.velocity) - 1.0).abs() < 1e-12);
    assert!(f.mode.is_empty());
}

/// The damping recorded by the scan, against its closed form: for ẍ + c ẋ + ω² x = 0 the root's
/// g = 2 Re λ/|λ| = −c/ω (|λ| = ω). On the hump system, mode 2 has −g = 10⁻²(200 − U)/50 and
/// mode 1 −g = 10⁻⁴(U − 100)(U − 140)/20; up to 90 m/s (before the hump) the least is mode 1's
/// at 90 m/s, 10⁻⁴·10·50/20 = 2.5·10⁻³; the crossing is the hump's onset, 100 m/s, as without
/// the damping record.
#[test]
fn the_scan_records_the_least_damping_up_to_a_speed() {
    let velocities: Vec<f64> = (1..=25).map(|i| 10.0 * i as f64).collect();
    let options = FirstCrossingOptions::default();
    let scan =
        asefin_analysis::first_crossing_scan(hump_system, &SCHEDULE, &velocities, 90.0, &options)
            .unwrap();
    let expected = 1e-4 * 10.0 * 50.0 / 20.0;
    let got = scan.least_damping.unwrap();
    assert!((got - expected).abs() < 1e-12, "{got} against {expected}");
    let alone = first_flutter_crossing(hump_system, &SCHEDULE, &velocities, &options).unwrap();
    assert_eq!(scan.crossing, alone);
    assert!((scan.crossing.unwrap().velocity - 100.0).abs() < 1e-3);
    assert!(!scan.unstable_from_start);
    // Started inside the hump (110 to 250 m/s): unstable from the first velocity, and the
    // next onset found is mode 2's at 200 m/s only once the hump has closed at 140 m/s.
    let inside: Vec<f64> = velocities.iter().copied().filter(|&v| v >= 110.0).collect();
    let scan = asefin_analysis::first_crossing_scan(hump_system, &SCHEDULE, &inside, 0.0, &options)
        .unwrap();
    assert!(scan.unstable_from_start && scan.least_damping.is_none());
    assert!((scan.crossing.unwrap().velocity - 200.0).abs() < 1e-3);
}

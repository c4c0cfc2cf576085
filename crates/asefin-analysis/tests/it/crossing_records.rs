//! The crossing records: the whole flight condition of each flutter point, and the damping
//! conventions (asefin's 2 Re λ/|λ|, MSC Nastran's 2 Re λ/Im λ) that change the reported
//! damping but never the crossings.
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_analysis::{
    DampingConvention, FlightSchedule, FlutterAnalysis, ModeLabels, PkOptions, SEA_LEVEL_DENSITY,
    StateSpaceFlutterOptions, pk_flutter, state_space_flutter,
};
use asefin_core::atmosphere::Atmosphere;
use asefin_testing::systems::{one_mode, one_mode_velocities};
use support::{TypicalSection, pk_problem};

/// The state-space flutter analysis of asefin-testing's one mode ẍ + c(U)ẋ + ω²x = 0,
/// c(U) = 2ζω(1 − U/100): flutter at U = 100 m/s exactly.
fn one_mode_flutter(schedule: &FlightSchedule) -> FlutterAnalysis {
    let options = StateSpaceFlutterOptions::new(0..1, ModeLabels::modal(["mode 1"]));
    state_space_flutter(one_mode, schedule, &one_mode_velocities(), &options).unwrap()
}

/// Source: ISA-1976 (asefin-core's atmosphere) at 5 km and the definitions q = ρU²/2,
/// M = U/a, EAS = U·√(ρ/1.225). A fixed-Mach analysis at an altitude records all of them at
/// the crossing, and the JSON names them.
#[test]
fn a_crossing_carries_its_flight_condition() {
    let schedule = FlightSchedule::fixed_at_altitude(5000.0, 0.75).unwrap();
    let r = one_mode_flutter(&schedule);
    let f = &r.report.flutter[0];
    let atm = Atmosphere::at_altitude(5000.0).unwrap();
    assert!((f.velocity - 100.0).abs() < 0.01, "{f:?}");
    assert_eq!(f.altitude, Some(5000.0));
    assert_eq!(f.density, atm.density);
    assert_eq!(f.aero_mach, Some(0.75));
    let flight_mach = f.flight_mach.unwrap();
    assert!((flight_mach - f.velocity / atm.speed_of_sound).abs() < 1e-12);
    assert!((f.dynamic_pressure - 0.5 * atm.density * f.velocity.powi(2)).abs() < 1e-9);
    let eas = f.velocity * (atm.density / 1.225).sqrt();
    assert!((f.equivalent_airspeed / eas - 1.0).abs() < 1e-7, "{f:?}");
    assert!((SEA_LEVEL_DENSITY - 1.225).abs() < 1e-7);

    let json = serde_json::to_value(&r.report).unwrap();
    assert_eq!(json["damping_convention"], "asefin");
    for key in [
        "velocity",
        "frequency_hz",
        "mode",
        "dynamic_pressure",
        "altitude",
        "density",
        "flight_mach",
        "aero_mach",
        "equivalent_airspeed",
    ] {
        assert!(
            json["flutter"][0].get(key).is_some_and(|v| !v.is_null()),
            "{key}"
        );
    }
    // A schedule of density and Mach only: no altitude, no flight Mach (null in JSON).
    let r = one_mode_flutter(&FlightSchedule::Fixed {
        density: 1.225,
        mach: 0.5,
    });
    let f = &r.report.flutter[0];
    assert_eq!(
        (f.altitude, f.flight_mach, f.aero_mach),
        (None, None, Some(0.5))
    );
    let json = serde_json::to_value(&r.report).unwrap();
    assert!(json["flutter"][0]["altitude"].is_null());
}

/// Checks that `nastran` is `asefin` reported in Nastran's convention: the same crossings
/// (bit for bit), every oscillatory branch point with g = 2 Re λ/Im λ and the sign of
/// asefin's g, so the zero crossings of the damping fall in the same grid intervals.
fn assert_same_crossings(asefin: &FlutterAnalysis, nastran: &FlutterAnalysis) {
    assert_eq!(
        nastran.report.damping_convention,
        DampingConvention::Nastran
    );
    assert_eq!(asefin.report.flutter, nastran.report.flutter);
    assert_eq!(asefin.report.divergence, nastran.report.divergence);
    assert!(!asefin.report.flutter.is_empty());
    for (a, n) in asefin.branches.iter().zip(&nastran.branches) {
        for (pa, pn) in a.points.iter().zip(&n.points) {
            assert_eq!(pa.eigenvalue(), pn.eigenvalue());
            if pa.eigenvalue_imag > 0.0 {
                assert_eq!(pn.damping, 2.0 * pn.eigenvalue_real / pn.eigenvalue_imag);
                assert_eq!(pa.damping.signum(), pn.damping.signum());
            }
        }
    }
    // The Nastran damping of the flutter branch is negative at the grid point below the
    // flutter point and positive at the one above.
    for f in &nastran.report.flutter {
        let b = nastran.branches.iter().find(|b| b.mode == f.mode).unwrap();
        let below = b.points.iter().rfind(|p| p.velocity < f.velocity - 1e-3);
        let above = b.points.iter().find(|p| p.velocity > f.velocity + 1e-3);
        assert!(below.is_some_and(|p| p.damping < 0.0), "{f:?}");
        assert!(above.is_some_and(|p| p.damping > 0.0), "{f:?}");
    }
}

/// Source: the definitions (both conventions vanish where Re λ = 0). State space: the same
/// crossing at 100 m/s under both conventions.
#[test]
fn conventions_give_the_same_state_space_crossings() {
    let schedule = FlightSchedule::fixed_at_altitude(0.0, 0.5).unwrap();
    let asefin = one_mode_flutter(&schedule);
    let nastran = asefin
        .clone()
        .with_damping_convention(DampingConvention::Nastran, None);
    assert_same_crossings(&asefin, &nastran);
    assert!((nastran.report.flutter[0].velocity - 100.0).abs() < 0.01);
    let json = serde_json::to_value(&nastran.report).unwrap();
    assert_eq!(json["damping_convention"], "nastran");
}

/// Source: Hodges & Pierce §5.5 typical section (p-k flutter U/(bω_θ) ≈ 2.18, divergence
/// √8): the same flutter and divergence points under both conventions; Nastran's damping of
/// a real root (KFREQ = 0) is 2bσ/(U ln 2).
#[test]
fn conventions_give_the_same_pk_crossings() {
    let s = TypicalSection::hodges_pierce();
    let asefin = pk_flutter(
        &pk_problem(&s),
        &s.fixed_schedule(),
        &s.velocities(),
        &PkOptions::default(),
    )
    .unwrap();
    let nastran = asefin
        .clone()
        .with_damping_convention(DampingConvention::Nastran, Some(s.b));
    assert_same_crossings(&asefin, &nastran);
    assert!(!asefin.report.divergence.is_empty());
    for p in nastran.branches.iter().flat_map(|b| &b.points) {
        if p.eigenvalue_imag == 0.0 {
            let g = 2.0 * s.b * p.eigenvalue_real / (p.velocity * std::f64::consts::LN_2);
            assert_eq!(p.damping, g);
        }
    }
    // Back to asefin's convention: the original analysis.
    let back = nastran.with_damping_convention(DampingConvention::Asefin, None);
    assert_eq!(back, asefin);
}

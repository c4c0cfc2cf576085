//! The CSV tables of `asefin flutter --out DIR` (`asefin::report::csv`): their headers, one row
//! per branch point and per crossing, the flight condition of each crossing (empty cells where it
//! is unknown) and the damping convention named in the branches' last column. The values are the
//! analysis' own (plumbing: the numbers are checked against independent truths in
//! asefin-analysis' tests); here, on a one-mode model whose damping 2ζω(1 − U/100) crosses zero
//! at U = 100 m/s exactly.
#![allow(clippy::unwrap_used)]

use asefin::report::csv::{write_branches_csv, write_crossings_csv};
use asefin_analysis::{
    DampingConvention, FlightSchedule, FlutterAnalysis, ModeLabels, StateSpaceFlutterOptions,
    state_space_flutter,
};
use asefin_testing::systems::{one_mode, one_mode_velocities};

/// The state-space flutter analysis of asefin-testing's one-mode system.
fn analysis(schedule: &FlightSchedule) -> FlutterAnalysis {
    let options = StateSpaceFlutterOptions::new(0..1, ModeLabels::modal(["mode 1"]));
    state_space_flutter(one_mode, schedule, &one_mode_velocities(), &options).unwrap()
}

fn text(write: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>) -> String {
    let mut out = Vec::new();
    write(&mut out).unwrap();
    String::from_utf8(out).unwrap()
}

#[test]
fn flutter_tables_have_their_headers_rows_and_flight_condition() {
    let r = analysis(&FlightSchedule::fixed_at_altitude(5000.0, 0.75).unwrap());
    let crossings = text(|w| write_crossings_csv(w, &r.report));
    let mut lines = crossings.lines();
    assert_eq!(
        lines.next(),
        Some(
            "kind,mode,velocity,dynamic_pressure,frequency_hz,altitude,density,flight_mach,aero_mach,equivalent_airspeed"
        )
    );
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        (row[0], row[1], row[5], row[8]),
        ("flutter", "mode 1", "5000", "0.75")
    );
    let velocity: f64 = row[2].parse().unwrap();
    assert!((velocity - 100.0).abs() < 0.01, "{velocity}");
    assert_eq!(lines.next(), None, "one crossing");

    let branches = text(|w| write_branches_csv(w, &r));
    assert!(branches.starts_with(
        "mode,velocity,dynamic_pressure,mach,frequency_hz,damping,eigenvalue_real,eigenvalue_imag,reduced_frequency,damping_convention\n"
    ));
    assert_eq!(branches.lines().count(), 1 + r.branches[0].points.len());
    assert!(branches.lines().skip(1).all(|l| l.ends_with(",asefin")));
    // The state-space method has no reduced frequency: an empty cell.
    assert!(branches.lines().skip(1).all(|l| l.ends_with(",,asefin")));

    let nastran = r
        .clone()
        .with_damping_convention(DampingConvention::Nastran, None);
    let branches = text(|w| write_branches_csv(w, &nastran));
    assert!(branches.lines().skip(1).all(|l| l.ends_with(",nastran")));
    // The crossings do not depend on the convention.
    assert_eq!(text(|w| write_crossings_csv(w, &nastran.report)), crossings);

    // A schedule of density and Mach only: altitude and flight Mach unknown, empty cells.
    let r = analysis(&FlightSchedule::Fixed {
        density: 1.225,
        mach: 0.5,
    });
    let crossings = text(|w| write_crossings_csv(w, &r.report));
    let row: Vec<&str> = crossings.lines().nth(1).unwrap().split(',').collect();
    assert_eq!((row[5], row[6], row[7], row[8]), ("", "1.225", "", "0.5"));
}

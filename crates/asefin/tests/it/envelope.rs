//! `asefin envelope` on a small fin, against independent computations: the flutter speed of an
//! envelope point against a direct flutter run at that altitude's density, the
//! constant-altitude crossing against the matched-point iteration, thread-count determinism,
//! the bad-input errors of `[envelope]`, and the reference fin's envelope fixture.

#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::analyses::{self, VelocityGrid};
use asefin::envelope::{margins::MarginKind, run_envelope};
use asefin::model::ModelFile;
use asefin_analysis::FlutterMethod;
use std::path::PathBuf;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name)
}

/// The reference fin coarsened for speed (4 × 5 plate elements, 4 elastic modes, 6 × 9
/// aerodynamic boxes, 9 reduced frequencies), without `[flight]`, and `envelope` appended.
fn small_fin(envelope: &str) -> String {
    let text = std::fs::read_to_string(fixture("reference-fin.toml")).unwrap();
    let text = text.split("[flight]").next().unwrap().to_string();
    let text = text
        .replace("chordwise = 6 ", "chordwise = 4 ")
        .replace("spanwise = 7 ", "spanwise = 5 ")
        .replace("count = 5 ", "count = 4 ")
        .replace("chordwise_panels = 12", "chordwise_panels = 6")
        .replace("spanwise_panels = 18", "spanwise_panels = 9")
        .replace(
            "reduced_frequencies = [0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.4, 2.0]",
            "reduced_frequencies = [0.0, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0, 1.4, 2.0]",
        );
    assert!(text.contains("chordwise_panels = 6") && text.contains("count = 4 "));
    format!("{text}\n{envelope}")
}

fn parse(text: &str) -> Result<ModelFile, String> {
    ModelFile::from_toml_str(text, "fin.toml").map_err(|e| e.to_string())
}

/// The lowest state-space flutter speed \[m/s\] of `pipeline` at `altitude` \[m\] over the
/// velocity grid (start, stop \[m/s\], count), a direct run beside the envelope's.
fn first_state_space_flutter(
    pipeline: &Pipeline,
    altitude: f64,
    (start, stop, count): (f64, f64, usize),
) -> Option<f64> {
    let grid = VelocityGrid { start, stop, count };
    let velocities = grid.velocities().unwrap();
    let f =
        analyses::flutter_at_altitude(pipeline, FlutterMethod::StateSpace, altitude, &velocities)
            .unwrap();
    f.report.flutter.iter().map(|c| c.velocity).reduce(f64::min)
}

const GRID: &str = "[envelope]\nmach = [0.5, 0.65, 0.8]\naltitude = [0.0, 4000.0, 8000.0]\npoints = [[0.3, 0.0], [0.8, 0.0], [0.8, 10000.0], [0.3, 10000.0]]\nvelocity_points = 30\nloop_margins = false\n";

/// Plumbing, not validation: at Mach 0.8 the envelope's flutter speed at each altitude is a
/// direct flutter run of the same model with `[aero] mach = 0.8` at that altitude — the same
/// analysis (`flutter_on_schedule`) on another velocity grid, 400 points from 10 m/s, so it
/// checks the envelope's wiring and grid, not the flutter speed (whose independent checks are
/// the typical sections of docs/validation/08-analysis.md §8 and the journeys' root locus against p-k). Its
/// dynamic pressure is ½ρU_f² of ISA; the constant-altitude crossing at sea level agrees with
/// the matched-point iteration (a second method: GAFs recomputed at each Mach) within the Mach
/// grid's interpolation.
#[test]
fn points_match_direct_flutter_runs_and_the_matched_point() {
    let model = parse(&small_fin(GRID)).unwrap();
    let run = run_envelope(&Pipeline::new(model.clone()), 2).unwrap();
    let r = &run.result;
    assert_eq!(r.points.len(), 9);
    for (j, &h) in r.altitudes.iter().enumerate() {
        let p = &r.points[2 * 3 + j];
        assert_eq!((p.mach, p.altitude), (0.8, h));
        let mut direct = model.clone();
        direct.aero.as_mut().unwrap().mach = 0.8;
        let direct = Pipeline::new(direct);
        let u = first_state_space_flutter(&direct, h, (10.0, p.sweep_end, 400));
        match (u, p.flutter_velocity) {
            (Some(a), Some(b)) => {
                eprintln!("M 0.8, h = {h} m: direct {a:.4} m/s, envelope {b:.4} m/s");
                assert!(
                    (a / b - 1.0).abs() < 1e-4,
                    "h = {h}: direct {a}, envelope {b}"
                );
                let rho = asefin_core::atmosphere::Atmosphere::at_altitude(h)
                    .unwrap()
                    .density;
                let q = p.flutter_dynamic_pressure.unwrap();
                assert!((q / (0.5 * rho * b * b) - 1.0).abs() < 1e-12);
            }
            other => panic!("h = {h}: {other:?}"),
        }
    }
    // The matched point at sea level: the envelope's crossing between its grid Machs.
    let sea = r.constant_altitude.iter().find(|m| m.at == 0.0).unwrap();
    let mut at_sea = model.clone();
    at_sea.flight = Some(asefin_core::flight::FlightSpec {
        altitude: Some(0.0),
        mach: Some(0.8),
        ..Default::default()
    });
    let at_sea = Pipeline::new(at_sea);
    let grid = VelocityGrid {
        start: 10.0,
        stop: 400.0,
        count: 200,
    };
    let matched = analyses::matched_point_flutter(&at_sea, FlutterMethod::StateSpace, &grid, 1e-4)
        .unwrap()
        .point();
    match (matched, sea.kind) {
        (Some(mp), MarginKind::Matched) => {
            let m = sea.flutter_at.unwrap();
            eprintln!(
                "sea level: envelope crossing M {m:.5}, matched-point iteration M {:.5}",
                mp.mach
            );
            assert!(
                (m / mp.mach - 1.0).abs() < 0.01,
                "envelope {m}, matched-point iteration {}",
                mp.mach
            );
        }
        other => panic!("{other:?} {sea:?}"),
    }
}

/// One and two threads give the same grid, bit for bit.
#[test]
fn one_and_two_threads_agree() {
    let grid = GRID
        .replace("mach = [0.5, 0.65, 0.8]", "mach = [0.6, 0.8]")
        .replace(
            "altitude = [0.0, 4000.0, 8000.0]",
            "altitude = [0.0, 6000.0]",
        );
    let model = parse(&small_fin(&grid)).unwrap();
    let a = run_envelope(&Pipeline::new(model.clone()), 1)
        .unwrap()
        .result;
    let b = run_envelope(&Pipeline::new(model), 2).unwrap().result;
    let strip = |r: &asefin::envelope::EnvelopeResult| {
        let mut v = serde_json::to_value(r).unwrap();
        v.as_object_mut().unwrap().remove("times");
        v
    };
    assert_eq!(strip(&a), strip(&b));
}

/// The errors of `[envelope]`: file:line:column, key, and what is wrong by name.
#[test]
fn bad_envelopes_are_located_errors() {
    let base = "[envelope]\nmach = [0.5, 0.8]\naltitude = [0.0, 5000.0]\npoints = [[0.3, 0.0], [0.8, 0.0], [0.8, 9000.0]]\n";
    let err = |s: &str| parse(&small_fin(s)).unwrap_err();
    let line_of = |text: &str, needle: &str| {
        small_fin(text)
            .lines()
            .position(|l| l.starts_with(needle))
            .unwrap()
            + 1
    };

    // The transonic band is not an error: Mach 1 is "not analysed", with a warning naming
    // the key; Mach 1.1 is the supersonic lifting surface's; Mach 6 is no method's.
    let sonic = base.replace("mach = [0.5, 0.8]", "mach = [0.5, 1.0, 1.1]");
    let m = parse(&small_fin(&sonic)).unwrap();
    assert!(m.envelope_methods().mach_not_analysed(1.0));
    assert_eq!(
        m.envelope_methods().method(1.1),
        Some(asefin_aero::AeroMethod::SupersonicLiftingSurface)
    );
    let warning = m
        .warnings()
        .iter()
        .find(|w| w.contains("envelope.mach[1]"))
        .unwrap();
    assert!(
        warning.starts_with(&format!(
            "fin.toml:{}:14: envelope.mach[1]: got 1: not analysed: 0.95 < M < 1.05 is transonic",
            line_of(&sonic, "mach = [0.5, 1.0, 1.1]")
        )),
        "{warning}"
    );
    let points = "points = [[0.3, 0.0], [0.8, 0.0], [0.8, 9000.0]]";
    let methods = "[[envelope.methods]]\nmach_min = 0.3\nmach_max";
    // (the envelope, what its error must say)
    let cases = [
        (
            base.replace("mach = [0.5, 0.8]", "mach = [0.5, 6.0]"),
            "envelope.mach[1]: got 6: outside the range of method = \"supersonic-lifting-surface\" (1.05 <= M <= 5)",
        ),
        (
            base.replace(&format!("{points}\n"), ""),
            "envelope.points: missing: the vehicle's flight envelope has no points",
        ),
        (
            base.replace(points, "points = []"),
            "envelope.points: got (0 points): an envelope with fewer than 3 points",
        ),
        (
            format!("{base}{methods} = 0.9\n"),
            "envelope.methods[0].method: missing",
        ),
        (
            format!(
                "{base}[[envelope.methods]]\nmach_min = 0.6\nmach_max = 0.9\nmethod = \"doublet-lattice\"\n"
            ),
            "envelope.mach[0]: got 0.5: no [[envelope.methods]] range holds this Mach number",
        ),
        (
            format!("{base}{methods} = 1.0\nmethod = \"doublet-lattice\"\n"),
            "envelope.methods[0].mach_max: got 1: M = 1 is sonic",
        ),
        (
            base.replace(
                "altitude = [0.0, 5000.0]",
                "altitude = [0.0, 5000.0]\naltitude_range = { start = 0.0, stop = 1.0, count = 2 }",
            ),
            "both given",
        ),
        (
            base.replace("altitude = [0.0, 5000.0]", "altitude = [5000.0, 0.0]"),
            "envelope.altitude[1]: got 0 (expected values in increasing order",
        ),
    ];
    for (envelope, expected) in &cases {
        let e = err(envelope);
        assert!(e.contains(expected), "{envelope}: {e}");
    }

    let overlap = format!(
        "{base}[[envelope.methods]]\nmach_min = 0.3\nmach_max = 0.7\nmethod = \"doublet-lattice\"\n[[envelope.methods]]\nmach_min = 0.6\nmach_max = 0.9\nmethod = \"doublet-lattice\"\n"
    );
    let e = err(&overlap);
    let line = small_fin(&overlap)
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("mach_min"))
        .nth(1)
        .unwrap()
        .0
        + 1;
    assert!(e.starts_with(&format!("fin.toml:{line}:12: envelope.methods[1].mach_min: got 0.6: the range 0.6–0.9 overlaps envelope.methods[0]")), "{e}");

    // Piston theory below its lowest Mach: the gap named; lowered by [aero], accepted.
    let low_piston = format!(
        "{base}[[envelope.methods]]\nmach_min = 0.3\nmach_max = 0.9\nmethod = \"doublet-lattice\"\n[[envelope.methods]]\nmach_min = 1.1\nmach_max = 3.0\nmethod = \"piston-theory\"\n"
    );
    let e = err(&low_piston);
    assert!(
        e.contains(
            "envelope.methods[1].mach_min: got 1.1: M = 1.1 lies in the transonic gap 1 ≤ M < 1.2"
        ),
        "{e}"
    );
    let lowered = small_fin(&low_piston.replace("mach = [0.5, 0.8]", "mach = [0.5, 0.8, 1.1]"))
        .replace(
            "root_reflection = true",
            "root_reflection = true\npiston_theory_min_mach = 1.1",
        );
    let m = parse(&lowered).unwrap();
    assert_eq!(
        m.envelope_methods().method(1.1),
        Some(asefin_aero::AeroMethod::PistonTheory)
    );
    // Loop margins without an actuator.
    let without_actuator = small_fin("")
        .split("[actuator]")
        .next()
        .unwrap()
        .to_string();
    let e = parse(&format!("{without_actuator}\n{base}loop_margins = true\n")).unwrap_err();
    assert!(
        e.contains("envelope.loop_margins: got true (expected [actuator] and [controller]"),
        "{e}"
    );
}

/// The reference fin's envelope study parses; a reduced version of it (three Machs, two
/// altitudes) runs and clears nothing it should not: every point inside the envelope has a
/// flutter speed ratio and damping.
#[test]
fn reference_envelope_fixture_parses_and_a_reduced_version_runs() {
    let path = fixture("reference-fin-envelope.toml");
    let model = ModelFile::from_path(&path).unwrap();
    let e = model.envelope_section().unwrap();
    assert!(e.machs().len() >= 10 && e.altitudes().len() >= 10);
    assert_eq!(e.altitudes().first().copied(), Some(0.0));
    assert_eq!(e.altitudes().last().copied(), Some(15_000.0));
    let text = std::fs::read_to_string(&path).unwrap();
    let (head, _) = text.split_once("\n[envelope]\n").unwrap();
    let small = format!(
        "{head}\n[envelope]\nmach = [0.6, 0.8, 2.0]\naltitude = [0.0, 10000.0]\ndynamic_pressure_limit = 4.0e4\nvelocity_points = 20\n[[envelope.methods]]\nmach_min = 0.3\nmach_max = 0.95\nmethod = \"doublet-lattice\"\n[[envelope.methods]]\nmach_min = 1.2\nmach_max = 3.0\nmethod = \"piston-theory\"\n"
    )
    .replace("chordwise_panels = 12", "chordwise_panels = 6")
    .replace("spanwise_panels = 18", "spanwise_panels = 9");
    let run = run_envelope(&Pipeline::new(parse(&small).unwrap()), 2).unwrap();
    let r = &run.result;
    assert_eq!(r.points.len(), 6);
    assert_eq!(r.methods[2].method, "piston-theory");
    // Each point's flight condition against the ISA-1976 tables (ρ = 1.2250 and 0.41351 kg/m³,
    // a = 340.294 and 299.532 m/s at 0 and 10 km): q = ½ρ(M a)² to the tables' 5 digits; the
    // speed ratio is U_f/U, or the sweep's end over U (the speed factor 2) without flutter.
    for p in &r.points {
        let (rho, a) = if p.altitude == 0.0 {
            (1.2250, 340.294)
        } else {
            (0.41351, 299.532)
        };
        let q = 0.5 * rho * (p.mach * a).powi(2);
        assert!((p.dynamic_pressure / q - 1.0).abs() < 2e-4, "{p:?}");
        let ratio = p.flutter_velocity.unwrap_or(p.sweep_end) / p.velocity;
        assert!((p.speed_ratio - ratio).abs() < 1e-12);
        if p.flutter_velocity.is_none() {
            assert!((p.speed_ratio - 2.0).abs() < 1e-12);
        }
    }
    for p in r.points.iter().filter(|p| p.inside_envelope) {
        assert!(p.dynamic_pressure <= 4.0e4 * (1.0 + 1e-9));
        // Plumbing: inside the envelope both loop models were analysed.
        assert!(p.min_damping.is_some() && p.aem1.is_some() && p.aem2.is_some());
    }
    assert!(!r.constant_altitude.is_empty() && !r.constant_mach.is_empty());
    // The figures and tables: SVG documents with their curves, one CSV row per point.
    let dir = crate::support::Scratch::new("envelope");
    asefin::plot::write_envelope_svg(&dir.join("e.svg"), r).unwrap();
    asefin::plot::write_margin_map_svg(&dir.join("m.svg"), r).unwrap();
    let svg = std::fs::read_to_string(dir.join("e.svg")).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("dynamic-pressure limit"),
        "{svg}"
    );
    let map = std::fs::read_to_string(dir.join("m.svg")).unwrap();
    assert!(map.matches("<rect").count() >= r.points.len());
    let csv = asefin::envelope::output::points_csv(r);
    assert_eq!(csv.lines().count(), 1 + r.points.len());
    // The loop margins at (M 0.6, sea level) are `asefin margins` of that flight condition
    // (its own, denser frequency grid): FWTF2 = AEM1, FWTF3 = AEM2.
    let p = r
        .points
        .iter()
        .find(|p| p.mach == 0.6 && p.altitude == 0.0)
        .unwrap();
    let mut direct = parse(&small).unwrap();
    direct.aero.as_mut().unwrap().mach = 0.6;
    direct.flight = Some(asefin_core::flight::FlightSpec {
        altitude: Some(0.0),
        mach: Some(0.6),
        ..Default::default()
    });
    let reports = analyses::loop_margins(&Pipeline::new(direct)).unwrap();
    for (name, envelope) in [
        ("FWTF2", p.aem1.as_ref().unwrap()),
        ("FWTF3", p.aem2.as_ref().unwrap()),
    ] {
        let m = &reports.iter().find(|l| l.name == name).unwrap().stability;
        let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => (a - b).abs() < 1e-6 * b.abs().max(1.0),
            (None, None) => true,
            _ => false,
        };
        assert!(
            close(envelope.gain_margin_db, m.margins.gain_margin_db),
            "{name}: {envelope:?} {:?}",
            m.margins
        );
        assert!(
            close(envelope.phase_margin_deg, m.margins.phase_margin_deg),
            "{name}: {envelope:?} {:?}",
            m.margins
        );
        assert_eq!(envelope.stable, m.stable);
    }
}

/// Above the gap: an envelope point by piston theory is a direct flutter run of the model with
/// `[aero] method = "piston-theory"` (its automatic Roger fit without lags), and p-k on the
/// GAF table agrees with the state space (piston theory's table is exactly linear in ik, so
/// the RFA adds no error).
#[test]
fn supersonic_points_match_direct_runs_and_pk() {
    let env = "[envelope]\nmach = [0.8, 2.0]\naltitude = [0.0, 6000.0]\npoints = [[0.3, 0.0], [3.0, 0.0], [3.0, 9000.0]]\nvelocity_points = 30\nloop_margins = false\n[[envelope.methods]]\nmach_min = 0.3\nmach_max = 0.95\nmethod = \"doublet-lattice\"\n[[envelope.methods]]\nmach_min = 1.2\nmach_max = 3.0\nmethod = \"piston-theory\"\n";
    let model = parse(&small_fin(env)).unwrap();
    let ss = run_envelope(&Pipeline::new(model.clone()), 2)
        .unwrap()
        .result;
    assert_eq!(ss.methods[1].method, "piston-theory");
    let pk_model = parse(&small_fin(&env.replace(
        "loop_margins = false",
        "loop_margins = false\nflutter_method = \"pk\"",
    )))
    .unwrap();
    let pk = run_envelope(&Pipeline::new(pk_model), 2).unwrap().result;
    let mut direct_text =
        small_fin("").replace("mach = 0.75 ", "mach = 2.0\nmethod = \"piston-theory\" ");
    let rfa_start = direct_text.find("[rfa]").unwrap();
    let rfa_end = direct_text[rfa_start..].find("[actuator]").unwrap() + rfa_start;
    direct_text.replace_range(rfa_start..rfa_end, "");
    let direct = Pipeline::new(parse(&direct_text).unwrap());
    assert_eq!(
        asefin_rfa::RationalApproximation::roots(direct.rfa().unwrap()).len(),
        0
    );
    for j in 0..2 {
        let (p, q) = (&ss.points[2 + j], &pk.points[2 + j]);
        assert_eq!(p.mach, 2.0);
        let u = first_state_space_flutter(&direct, p.altitude, (20.0, p.sweep_end, 300)).unwrap();
        let (a, b) = (p.flutter_velocity.unwrap(), q.flutter_velocity.unwrap());
        eprintln!(
            "M 2.0, h = {} m: envelope {a:.4}, direct {u:.4}, p-k {b:.4} m/s",
            p.altitude
        );
        assert!(
            (a / u - 1.0).abs() < 1e-4,
            "h = {}: envelope {a}, direct {u}",
            p.altitude
        );
        assert!(
            (b / a - 1.0).abs() < 5e-3,
            "h = {}: p-k {b}, state space {a}",
            p.altitude
        );
    }
}

/// The command line: a bad envelope exits 2 with one located line; a good one prints JSON
/// and writes its files with a manifest.
#[test]
fn command_line_outputs_and_exit_codes() {
    let dir = crate::support::Scratch::new("envelope-cli");
    let bin = env!("CARGO_BIN_EXE_asefin");
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        small_fin(&GRID.replace("mach = [0.5, 0.65, 0.8]", "mach = [0.5, 6.0]")),
    )
    .unwrap();
    let out = std::process::Command::new(bin)
        .arg("envelope")
        .arg(&bad)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.starts_with("error: ")
            && stderr.contains("envelope.mach[1]: got 6: outside the range"),
        "{stderr}"
    );
    let good = dir.join("good.toml");
    let grid = GRID
        .replace("mach = [0.5, 0.65, 0.8]", "mach = [0.8]")
        .replace(
            "altitude = [0.0, 4000.0, 8000.0]",
            "altitude = [0.0, 4000.0]",
        );
    std::fs::write(&good, small_fin(&grid)).unwrap();
    let out_dir = dir.join("out");
    let json = crate::support::json_with_out("envelope", &good, &out_dir);
    assert_eq!(json["points"].as_array().unwrap().len(), 2);
    // Plumbing: every output is written and listed in the manifest; the points CSV has one
    // row per point of the JSON.
    let manifest = std::fs::read_to_string(out_dir.join("manifest.json")).unwrap();
    for f in [
        "envelope.json",
        "envelope_points.csv",
        "envelope_checks.csv",
        "envelope_margins.csv",
        "envelope.svg",
        "margin_map.svg",
    ] {
        assert!(out_dir.join(f).exists() && manifest.contains(f), "{f}");
    }
    let rows = std::fs::read_to_string(out_dir.join("envelope_points.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 1 + 2);
}

/// The transonic band: without `[aero] method` the envelope's Machs follow the Mach number
/// (doublet lattice below 1, the supersonic lifting surface from 1.05) and Mach 1.0 is not
/// analysed — in the methods, the points (no flutter data, speed ratio NaN), the CSV, the map
/// (its own class, never "cleared") and the verdict (not cleared) — and no margin is read
/// across it.
#[test]
fn the_transonic_band_is_not_analysed_and_not_cleared() {
    let grid = GRID
        .replace("mach = [0.5, 0.65, 0.8]", "mach = [0.8, 1.0, 1.2]")
        .replace(
            "altitude = [0.0, 4000.0, 8000.0]",
            "altitude = [0.0, 8000.0]",
        )
        .replace(
            "points = [[0.3, 0.0], [0.8, 0.0], [0.8, 10000.0], [0.3, 10000.0]]",
            "points = [[0.3, 0.0], [1.3, 0.0], [1.3, 10000.0], [0.3, 10000.0]]",
        );
    let model = parse(&small_fin(&grid)).unwrap();
    let run = asefin::envelope::run_envelope(&Pipeline::new(model), 0).unwrap();
    let r = &run.result;
    let methods: Vec<&str> = r.methods.iter().map(|m| m.method).collect();
    assert_eq!(
        methods,
        [
            "doublet-lattice",
            "not analysed",
            "supersonic-lifting-surface"
        ]
    );
    assert_eq!(r.transonic_gap, (0.95, 1.05));
    let transonic: Vec<_> = r.points.iter().filter(|p| p.mach == 1.0).collect();
    assert!(transonic.iter().all(|p| !p.analysed
        && p.flutter_velocity.is_none()
        && p.speed_ratio.is_nan()
        && p.inside_envelope));
    assert!(
        r.points
            .iter()
            .filter(|p| p.mach != 1.0)
            .all(|p| p.analysed && p.flutter_velocity.is_some())
    );
    assert!(!r.passed);
    // No constant-Mach margin at Mach 1; the constant-altitude margins never interpolate
    // across the band.
    assert!(r.constant_mach.iter().all(|m| m.at != 1.0));
    assert_eq!(r.constant_mach.len(), 2);
    for m in &r.constant_altitude {
        assert!(
            m.flutter_at.is_none_or(|mf| !(0.95..1.05).contains(&mf)),
            "{m:?}"
        );
    }
    let cells = asefin::plot::envelope::margin_map_cells(r);
    for c in &cells {
        let p = &r.points[c.point];
        assert_eq!(
            c.class == asefin::plot::envelope::CellClass::Transonic,
            p.mach == 1.0,
            "{c:?}"
        );
        // Inside the band, the cell fills it from the midpoint below up to its end.
        if p.mach == 1.0 {
            assert_eq!(c.mach, (0.9, 1.05), "{c:?}");
        }
        // A point that flutters in flight (a crossing below its flight speed) is a flutter
        // cell, whichever check governs by normalized margin.
        if p.analysed && p.inside_envelope && p.flutter_velocity.is_some_and(|u| u < p.velocity) {
            assert_eq!(c.class, asefin::plot::envelope::CellClass::Flutter, "{c:?}");
        }
    }
    let csv = asefin::envelope::output::points_csv(r);
    let rows: Vec<&str> = csv.lines().filter(|l| l.starts_with("1,")).collect();
    assert_eq!(rows.len(), 2);
    assert!(
        rows.iter().all(|l| l.ends_with(",not analysed,false")),
        "{csv}"
    );
    assert!(
        csv.lines()
            .nth(1)
            .unwrap()
            .ends_with(",doublet-lattice,true")
    );
}

/// Leaving Mach 1 out of the grid clears nothing: a flight envelope reaching Mach 1.2 over a
/// grid of 0.8 and 1.2 only is not cleared, the result says the band is inside the envelope.
#[test]
fn an_unsampled_transonic_band_inside_the_envelope_is_not_cleared() {
    let grid = GRID
        .replace("mach = [0.5, 0.65, 0.8]", "mach = [0.8, 1.2]")
        .replace("altitude = [0.0, 4000.0, 8000.0]", "altitude = [10000.0]")
        .replace(
            "points = [[0.3, 0.0], [0.8, 0.0], [0.8, 10000.0], [0.3, 10000.0]]",
            "points = [[0.3, 9000.0], [1.3, 9000.0], [1.3, 11000.0], [0.3, 11000.0]]",
        );
    let model = parse(&small_fin(&grid)).unwrap();
    let r = asefin::envelope::run_envelope(&Pipeline::new(model), 0)
        .unwrap()
        .result;
    assert!(r.points.iter().all(|p| p.analysed));
    assert!(r.transonic_band_in_envelope);
    assert!(!r.passed);
    // The same grid with an envelope ending at Mach 0.9: the band is outside it.
    let subsonic = grid.replace(
        "[1.3, 9000.0], [1.3, 11000.0]",
        "[0.9, 9000.0], [0.9, 11000.0]",
    );
    let r =
        asefin::envelope::run_envelope(&Pipeline::new(parse(&small_fin(&subsonic)).unwrap()), 0)
            .unwrap()
            .result;
    assert!(!r.transonic_band_in_envelope);
}

/// A transonic GAF table brought by the user (CFD or wind tunnel: `[[envelope.methods]]` with
/// `source = "file"`, one Mach each) fills the band: Mach 1.0 is analysed from the file, named in
/// the methods with its path, and the band between the table and its computed neighbours is no
/// longer "not analysed". Here the "data" is the doublet lattice's Mach 0.95 table relabelled
/// Mach 1.0 — plumbing, not physics. Bad entries are refused by key.
#[test]
fn an_imported_transonic_table_fills_the_band() {
    let dir = crate::support::Scratch::new("transonic");
    let base = small_fin(GRID);
    let at_095 = Pipeline::new(parse(&base).unwrap()).at_mach(0.95);
    let mut table = at_095.gaf().unwrap().clone();
    table.mach = 1.0;
    let path = dir.join("m1.00.json");
    std::fs::write(&path, table.to_json_string()).unwrap();
    let methods = format!(
        "[[envelope.methods]]\nmach_min = 0.3\nmach_max = 0.95\nmethod = \"doublet-lattice\"\n\
         [[envelope.methods]]\nmach_min = 1.0\nmach_max = 1.0\nsource = \"file\"\npath = \"{}\"\n\
         [[envelope.methods]]\nmach_min = 1.05\nmach_max = 1.3\nmethod = \"supersonic-lifting-surface\"\n",
        path.display()
    );
    let grid = GRID
        .replace(
            "mach = [0.5, 0.65, 0.8]",
            "mach = [0.8, 0.95, 1.0, 1.05, 1.2]",
        )
        .replace("altitude = [0.0, 4000.0, 8000.0]", "altitude = [8000.0]")
        .replace(
            "points = [[0.3, 0.0], [0.8, 0.0], [0.8, 10000.0], [0.3, 10000.0]]",
            "points = [[0.3, 7000.0], [1.3, 7000.0], [1.3, 9000.0], [0.3, 9000.0]]",
        );
    let model = parse(&small_fin(&format!("{grid}{methods}"))).unwrap();
    assert!(!model.envelope_methods().mach_not_analysed(1.0));
    let r = asefin::envelope::run_envelope(&Pipeline::new(model), 0)
        .unwrap()
        .result;
    assert_eq!(r.methods[2].method, asefin::envelope::IMPORTED_TABLE);
    assert_eq!(r.methods[2].path.as_deref(), Some(path.to_str().unwrap()));
    assert!(r.points.iter().all(|p| p.analysed));
    assert!(!r.transonic_band_in_envelope);
    // The table's flutter speed at Mach 1.0 is the Mach 0.95 table's (the same numbers; the
    // crossings are refined to 1e-3 m/s on sweeps of their own flight speeds).
    let (a, b) = (
        r.points[2].flutter_velocity.unwrap(),
        r.points[1].flutter_velocity.unwrap(),
    );
    assert!((a - b).abs() < 1e-3, "{a} {b}");

    let bad = |from: &str, to: &str| {
        parse(&small_fin(&format!("{grid}{}", methods.replace(from, to)))).unwrap_err()
    };
    let e = bad(
        "mach_min = 1.0\nmach_max = 1.0",
        "mach_min = 0.96\nmach_max = 1.0",
    );
    assert!(
        e.contains("envelope.methods[1].mach_max: got 1") && e.contains("one Mach number"),
        "{e}"
    );
    let e = bad(&format!("path = \"{}\"\n", path.display()), "");
    assert!(e.contains("envelope.methods[1].path: missing"), "{e}");
    let e = bad("method = \"doublet-lattice\"\n", "");
    assert!(e.contains("envelope.methods[0].method: missing"), "{e}");
}

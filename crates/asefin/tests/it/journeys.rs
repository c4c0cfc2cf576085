//! Users' journeys: fins written as users write them (`tests/data/journeys/`, none of them the
//! reference fin or a variant of it), each run through the `asefin` binary command by command,
//! as a user runs it, asserting what a reviewer checks: no error or panic, no unjustified
//! warning, physical sanity against hand integrals and a second method, outputs that name
//! their method and flight condition, plots with finite, sensible axes. docs/validation.md
//! ("Users' journeys") lists the fins and what each journey asserts.
//!
//! - `clipped-delta-titanium.toml`: Ti-6Al-4V double-wedge clipped delta on a spindle, PD servo,
//!   Mach 0.8 at 3 km;
//! - `composite-tail-fin.toml`: [0/±45/90]s IM7/8552 laminate on a spindle, Mach 0.6 at 5 km;
//! - `rigid-canard.toml`: rigid plate on spindle springs with freeplay, Mach 2 piston theory
//!   (its limit cycles are in `lco.rs`);
//! - `thin-wing-clamped.toml`: a clamped 2 mm aluminium wing of aspect ratio 4, Mach 0.5;
//! - `nastran-wing/wing.toml`: the same wing as a user's MSC Nastran SOL 145 deck, read as it is;
//! - `nastran-plate-on-springs/plate_on_springs.bdf`: a rigid plate on plunge and pitch springs
//!   (RBE2, CELAS2) in small fixed fields, and the BAH stick wing's deck, through `asefin modes`;
//! - `clipped-delta-q-sweep.toml`: the clipped delta's dynamic-pressure study (the same fin's
//!   envelope journey is `envelope_clearance.rs`, on `fixtures/clipped-delta-fin.toml`).
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

fn journey(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/journeys")
        .join(name)
}

fn scratch(name: &str) -> crate::support::Scratch {
    crate::support::Scratch::new(&format!("journey-{name}"))
}

/// Runs `asefin COMMAND MODEL ARGS`, asserts exit 0 and no warning on stderr, returns stdout.
fn run(command: &str, model: &Path, args: &[&str]) -> String {
    run_noting(command, model, args, &[])
}

/// [`run`], where a warning line must contain one of `expected` (a justified note).
fn run_noting(command: &str, model: &Path, args: &[&str], expected: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .arg(command)
        .arg(model)
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "asefin {command} {} {args:?}: exit {:?}\n{stderr}",
        model.display(),
        out.status.code()
    );
    assert!(!stderr.contains("panicked"), "asefin {command}: {stderr}");
    for line in stderr.lines().filter(|l| l.contains("warning")) {
        assert!(
            expected.iter().any(|e| line.contains(e)),
            "asefin {command} {}: an unexpected warning: {line}",
            model.display()
        );
    }
    String::from_utf8(out.stdout).unwrap()
}

/// The justified note of a fixed-Mach flutter run: its crossings fly at another Mach (U/a) than
/// the aerodynamics' (the journeys' flutter runs are non-matched by design).
const NON_MATCHED: &[&str] = &["not a matched point"];

fn json(command: &str, model: &Path, args: &[&str]) -> serde_json::Value {
    let text = run(command, model, &[args, &["--json"]].concat());
    serde_json::from_str(&text).unwrap()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `modes --json`: the mass against `hand_mass` \[kg\] (relative `tolerance`), frequencies
/// positive and ascending, one unit-peak shape per elastic mode at every grid.
fn check_modes(model: &Path, hand_mass: f64, tolerance: f64) -> serde_json::Value {
    let modes = json("modes", model, &[]);
    let mass = modes["mass"].as_f64().unwrap();
    assert!(
        (mass / hand_mass - 1.0).abs() < tolerance,
        "{}: mass {mass} kg against the hand integral {hand_mass} kg",
        model.display()
    );
    let f = numbers(&modes["elastic_frequencies_hz"]);
    assert!(f[0] > 0.0 && f.windows(2).all(|w| w[1] > w[0]), "{f:?}");
    let grids = modes["grids"].as_array().unwrap().len();
    let shapes = modes["mode_shapes_w_unit_peak"].as_array().unwrap();
    assert_eq!(shapes.len(), f.len());
    for s in shapes {
        let w = numbers(s);
        assert_eq!(w.len(), grids);
        let peak = w.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!((peak - 1.0).abs() < 1e-12, "{peak}");
    }
    modes
}

/// Every number in the SVG's text labels is finite and its axes carry labels; the SVG text.
fn check_svg(path: &Path) -> String {
    let svg = std::fs::read_to_string(path).unwrap();
    assert!(svg.starts_with("<svg"), "{}", path.display());
    for bad in ["NaN", "inf", "e30", "e+"] {
        assert!(
            !svg.contains(bad),
            "{}: `{bad}` in the figure",
            path.display()
        );
    }
    svg
}

/// The flutter speeds \[m/s\] of `flutter --json` by `method` (`state-space` or `pk`).
fn flutter_speeds(model: &Path, method: &str, extra: &[&str]) -> Vec<f64> {
    let text = run_noting(
        "flutter",
        model,
        &[&["--method", method], extra, &["--json"]].concat(),
        NON_MATCHED,
    );
    crossing_velocities(&serde_json::from_str(&text).unwrap())
}

/// The velocities \[m/s\] of the crossings of a `flutter --json` output.
fn crossing_velocities(v: &serde_json::Value) -> Vec<f64> {
    v["flutter"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["velocity"].as_f64().unwrap())
        .collect()
}

/// Ti-6Al-4V clipped delta, double wedge (t/c 4 → 3 %), PD servo, Mach 0.8 at 3 km.
///
/// Source of the mass: the double wedge's section area is τc²/2, so m = ρ (b/2) ∫₀¹ τ(η) c(η)²
/// dη with τ and c linear in η (a cubic, exact by Simpson's rule): 0.718443 kg; asefin's plate
/// of 8 × 6 elements with per-element sections integrates it to 1e-6.
#[test]
fn clipped_delta_titanium_fin() {
    let fin = journey("clipped-delta-titanium.toml");
    let dir = scratch("delta");
    run("check", &fin, &[]);
    let (rho, b) = (4430.0, 0.220);
    let integrand = |eta: f64| (0.04 - 0.01 * eta) * (0.300 - 0.220 * eta).powi(2);
    let simpson = (integrand(0.0) + 4.0 * integrand(0.5) + integrand(1.0)) / 6.0;
    check_modes(&fin, rho * b / 2.0 * simpson, 1e-6);
    // The steady aerodynamics: lift up for nose-up pitch; the hinge at 43 % of the root chord
    // sits ahead of the subsonic centre of pressure of a 45° delta, so the pitch moment about
    // it restores (docs/theory.md §1).
    let aero = json("aero", &fin, &[]);
    let k0 = &aero["points"][0];
    assert_eq!(k0["k"], 0.0, "{aero}");
    assert!(k0["cl_pitch"][0].as_f64().unwrap() > 0.0, "{k0}");
    assert!(k0["cm_pitch"][0].as_f64().unwrap() < 0.0, "{k0}");
    let rfa = run("rfa", &fin, &[]);
    assert!(rfa.contains("max error"), "{rfa}");
    // No flutter up to 1.3 × the speed of sound at 3 km, by both methods.
    for method in ["state-space", "pk"] {
        assert!(flutter_speeds(&fin, method, &[]).is_empty(), "{method}");
        let table = run_noting("flutter", &fin, &["--method", method], NON_MATCHED);
        assert!(table.contains("structural damping: zeta = 0.0200 in every elastic mode"));
        assert!(
            table.contains("no flutter between 10.0 and 341.7 m/s"),
            "{table}"
        );
    }
    // The user's hand gains: Table 1 fails on the steady-state error, and says so.
    let actuator = run("actuator", &fin, &[]);
    assert!(actuator.contains("from the model file"), "{actuator}");
    assert!(
        actuator
            .lines()
            .any(|l| l.starts_with("steady_state_error") && l.ends_with("FAIL"))
    );
    let nyquist = dir.join("margins");
    let margins = run("margins", &fin, &["--out", nyquist.to_str().unwrap()]);
    let margins_json = json("margins", &fin, &[]);
    for (k, l) in ["FWTF1", "FWTF2", "FWTF3"].into_iter().enumerate() {
        let row = margins.lines().find(|r| r.starts_with(l)).unwrap();
        assert!(row.ends_with("stable"), "{row}");
        // The Nyquist figure of the loop marks the phase margin the table printed (there was
        // no Nyquist figure).
        let file = nyquist.join(format!("nyquist_{}.svg", l.to_lowercase()));
        let svg = check_svg(&file);
        let pm = margins_json[k]["stability"]["margins"]["phase_margin_deg"]
            .as_f64()
            .unwrap();
        assert!(
            svg.contains(&format!("PM {pm:.1}°")),
            "{l}: PM {pm} not marked"
        );
        assert!(
            svg.contains("Mach 0.80") && svg.contains("critical point −1"),
            "{l}"
        );
    }
    let step = run(
        "step",
        &fin,
        &["--amplitude-deg", "15", "--out", dir.to_str().unwrap()],
    );
    assert!(
        step.starts_with("AEM1, power-limited step of 15°"),
        "{step}"
    );
    for f in [
        "step_angles.svg",
        "step_current.svg",
        "step_voltage.svg",
        "step_hinge_moment.svg",
    ] {
        let svg = check_svg(&dir.join(f));
        assert!(
            svg.contains("AEM1, power-limited 15° step, Mach 0.80")
                && svg.contains("altitude 3000 m"),
            "{f}: the title does not name the loop, the command and the flight condition"
        );
    }
    // The step figures carry Table 1 and the actuator's limits, and the settling time they
    // mark is the one the table printed (they had none of it).
    let angles = std::fs::read_to_string(dir.join("step_angles.svg")).unwrap();
    let settling = step
        .lines()
        .find_map(|l| l.strip_prefix("settling time (2 %)"))
        .unwrap()
        .trim()
        .trim_end_matches(" ms")
        .parse::<f64>()
        .unwrap();
    for label in [
        "±2 % about the final value".to_string(),
        "Table 1: settled within 50 ms".to_string(),
        "command 15°".to_string(),
        format!("settling time {settling:.1} ms"),
    ] {
        assert!(angles.contains(&label), "step_angles.svg: no `{label}`");
    }
    let current = std::fs::read_to_string(dir.join("step_current.svg")).unwrap();
    assert!(current.contains("current limit ±"), "step_current.svg");
    let hinge = std::fs::read_to_string(dir.join("step_hinge_moment.svg")).unwrap();
    assert!(
        hinge.contains("Table 1 maximum load torque ±6 N.m"),
        "step_hinge_moment.svg"
    );
    run("bode", &fin, &["--out", dir.join("bode").to_str().unwrap()]);
    let _ = check_svg(&dir.join("bode/bode.svg"));
    // The exported deck of the profiled fin (one PSHELL per element with 12I/T^3 =
    // <t^3>/<t>^3) reads back, as a general structure, to the model file's elastic modes.
    let export = dir.join("nastran");
    crate::support::export_nastran(&fin, &export);
    let deck_modes = json("modes", &export.join("sol103.bdf"), &[]);
    let own = numbers(&json("modes", &fin, &[])["elastic_frequencies_hz"]);
    let from_deck: Vec<f64> = deck_modes["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["cycles"].as_f64().unwrap())
        .collect();
    assert_eq!(from_deck.len(), own.len(), "{deck_modes}");
    for (d, o) in from_deck.iter().zip(&own) {
        assert!((d / o - 1.0).abs() < 1e-9, "deck {d} Hz, model file {o} Hz");
    }
}

/// The clipped delta's dynamic-pressure study (`clipped-delta-q-sweep.toml`: 5 to 85 kPa at its
/// 3 km, stability, margins, flutter): every point computed, the figures drawn; AEM1 stable at
/// every q, as `asefin margins` finds at `[flight]` (q = 31.4 kPa); AEM2 unstable at the lowest
/// q and stable from 15 kPa — the hand-gain loop is stable at `[flight]` (`margins`), and the
/// sweep brackets it on the stable side (25 and 35 kPa).
#[test]
fn clipped_delta_dynamic_pressure_study() {
    let study = journey("clipped-delta-q-sweep.toml");
    let dir = scratch("q-sweep");
    run("sweep", &study, &["--out", dir.to_str().unwrap()]);
    let csv = std::fs::read_to_string(dir.join("study.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 9);
    let value = |r: &Vec<&str>, name: &str| r[col(name)].parse::<f64>().unwrap();
    for r in &rows {
        assert!(r[col("error")].is_empty(), "{r:?}");
        assert!(value(r, "aem1_max_real") < 0.0, "{r:?}");
    }
    assert!(value(&rows[0], "aem2_max_real") > 0.0);
    for r in &rows[1..] {
        assert!(value(r, "aem2_max_real") < 0.0, "{r:?}");
    }
    for f in ["study_margins.svg", "study_stability.svg"] {
        let _ = check_svg(&dir.join(f));
    }
}

/// A [0/±45/90]s IM7/8552 laminate on its spindle, Mach 0.6 at 5 km.
///
/// Source of the mass: ρ × 8 × 0.184 mm × the trapezoid's area (0.25 + 0.12)/2 × 0.18 m².
#[test]
fn composite_tail_fin() {
    let fin = journey("composite-tail-fin.toml");
    run("check", &fin, &[]);
    let area = 0.5 * (0.250 + 0.120) * 0.180;
    let modes = check_modes(&fin, 1570.0 * 8.0 * 0.184e-3 * area, 1e-9);
    // Mode figures with the hinge axis, a colour bar, nodal lines and a deformed view (they
    // were flat colours): one per mode, the hinge at the model's hinge_x.
    let figures = scratch("composite-modes");
    run("modes", &fin, &["--out", figures.to_str().unwrap()]);
    let count = numbers(&modes["elastic_frequencies_hz"]).len() + 1;
    for mode in 0..count {
        let file = figures.join(format!("mode_{mode}.svg"));
        let svg = check_svg(&file);
        let parts = [
            "nodal lines w = 0",
            "hinge axis x = ",
            "w/max|w|",
            "deformed view",
        ];
        crate::support::assert_holds_all(&svg, &parts, &format!("mode_{mode}.svg"));
    }
    // Out to Nastran and back: the SOL 145 deck (one PCOMP), read as the model's structure
    // with the other sections kept, has the same modes to 1e-9; reading it notes the
    // deck's TABDMP1 damping (justified: the deck carries it).
    let dir = scratch("composite");
    crate::support::export_nastran(&fin, &dir);
    let kept =
        crate::nastran_export::model_on_deck(&std::fs::read_to_string(&fin).unwrap(), "sol145.bdf");
    let deck_fin = dir.join("deck-fin.toml");
    std::fs::write(&deck_fin, kept).unwrap();
    let modes = |model: &Path, notes: &[&str]| -> Vec<f64> {
        let text = run_noting("modes", model, &["--json"], notes);
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        numbers(&v["elastic_frequencies_hz"])
    };
    let (original, back) = (modes(&fin, &[]), modes(&deck_fin, &["TABDMP1"]));
    assert_eq!(original.len(), back.len());
    for (a, b) in original.iter().zip(&back) {
        assert!((a / b - 1.0).abs() < 1e-9, "{a} Hz, read back {b} Hz");
    }
    let (ss, pk) = (
        flutter_speeds(&fin, "state-space", &[]),
        flutter_speeds(&fin, "pk", &[]),
    );
    // The two differ by the Roger fit's error only (measured 0.05 %: 224.41 against 224.53
    // m/s, elastic 2 at 72.6 Hz, EAS 174 m/s).
    assert!(
        !ss.is_empty(),
        "the laminate flutters below 1.3 × the speed of sound"
    );
    assert_eq!(ss.len(), pk.len(), "{ss:?} {pk:?}");
    for (a, b) in ss.iter().zip(&pk) {
        assert!(
            (a / b - 1.0).abs() < 2e-3,
            "root locus {a} m/s, p-k {b} m/s"
        );
    }
}

/// A clamped 2 mm aluminium wing of aspect ratio 4 that flutters at low subsonic speed.
///
/// Sources: the mass ρ t S; the flutter speed by a second method (the root locus on the RFA
/// and the p-k method on the tabulated GAFs share only the GAF table).
#[test]
fn thin_clamped_wing_flutters_subsonically() {
    let wing = journey("thin-wing-clamped.toml");
    // No `[shaft]` and no `hinge_x` (it was required): the moment reference is the root's
    // quarter chord.
    let model: serde_json::Value = serde_json::from_str(&run("check", &wing, &[])).unwrap();
    assert_eq!(model["fin"]["hinge_x"], 0.25 * 0.120);
    let area = 0.5 * (0.120 + 0.080) * 0.400;
    check_modes(&wing, 2780.0 * 0.002 * area, 1e-9);
    let ss = flutter_speeds(&wing, "state-space", &[]);
    let pk = flutter_speeds(&wing, "pk", &[]);
    assert!(!ss.is_empty() && !pk.is_empty(), "{ss:?} {pk:?}");
    // Measured 0.12 % (133.34 against 133.18 m/s, elastic 2 at 43 Hz).
    assert!(
        (ss[0] / pk[0] - 1.0).abs() < 3e-3,
        "root locus {ss:?}, p-k {pk:?}"
    );
    // The figures name their method and flight condition.
    let dir = scratch("wing");
    run_noting(
        "flutter",
        &wing,
        &["--method", "pk", "--out", dir.to_str().unwrap()],
        NON_MATCHED,
    );
    for (file, title) in [
        (
            "vg.svg",
            "V-g, p-k, doublet-lattice at Mach 0.50, altitude 0 m",
        ),
        (
            "vf.svg",
            "V-f, p-k, doublet-lattice at Mach 0.50, altitude 0 m",
        ),
        (
            "root_locus.svg",
            "Root locus (p-k, doublet-lattice at Mach 0.50, altitude 0 m)",
        ),
    ] {
        let svg = check_svg(&dir.join(file));
        assert!(svg.contains(title), "{file}: no `{title}`");
        if file != "root_locus.svg" {
            // The crossing is marked and labelled (it was not).
            let label = format!("flutter, elastic 2: {:.1} m/s", pk[0]);
            assert!(svg.contains(&label), "{file}: no `{label}`");
        }
    }
    let table = run_noting("flutter", &wing, &["--method", "pk"], NON_MATCHED);
    // The crossing is not matched: it flies at U/a = 133.18/340.294 = 0.391 (ISA sea level)
    // with the GAF at Mach 0.5, and the run says so (it said nothing).
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args(["flutter", wing.to_str().unwrap(), "--method", "pk"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    let expected = format!(
        "flies at Mach {:.3} (U/a) with the aerodynamics at Mach 0.500",
        pk[0] / 340.294
    );
    assert!(stderr.contains(&expected), "no `{expected}` in {stderr}");
    // The canard's matched iteration leaves piston theory's range: the error says where and
    // what to do (it was a bare model error).
    let canard = journey("rigid-canard.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args([
            "flutter",
            canard.to_str().unwrap(),
            "--method",
            "pk",
            "--matched",
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success()
            && stderr.contains("outside the range of [aero] method = \"piston-theory\"")
            && stderr.contains("the doublet lattice below Mach 1"),
        "{stderr}"
    );
    assert!(
        table.contains(
            "structural damping: zeta = 0.0100 in every elastic mode ([modes] damping_ratio = 0.01)"
        ),
        "{table}"
    );
}

/// The thin wing as a user's Nastran SOL 145 deck (`nastran-wing/thin-wing.bdf`: small-field,
/// free-field and large-field cards, continuations, PARAM,COUPMASS,1 and PARAM,G, SPC1 root,
/// CAERO1/SPLINE1/AERO, MKAERO1 from k = 0.001, FLUTTER PK), read with a two-line model file.
///
/// Sources: the mass ρ t S (coupled mass: the consistent plate mass); the same wing written as
/// asefin's trapezoid (`thin-wing-clamped.toml`, the same 6 × 12 mesh and 6 × 16 boxes) — a
/// second route through a different reader (deck cards against the trapezoid mesher) — must give
/// the same modes and flutter speed; the root locus against p-k.
#[test]
fn thin_wing_from_a_users_nastran_deck() {
    let deck = journey("nastran-wing/wing.toml");
    let trapezoid = journey("thin-wing-clamped.toml");
    run("check", &deck, &[]);
    let area = 0.5 * (0.120 + 0.080) * 0.400;
    // Small-field GRIDs carry 8 characters (x = 0.070531 m at the tip): measured 9e-7.
    let from_deck = check_modes(&deck, 2780.0 * 0.002 * area, 1e-5);
    let from_toml = json("modes", &trapezoid, &[]);
    let (a, b) = (
        numbers(&from_deck["elastic_frequencies_hz"]),
        numbers(&from_toml["elastic_frequencies_hz"]),
    );
    assert_eq!(a.len(), 6, "EIGRL ND = 6");
    for (fd, ft) in a.iter().zip(&b) {
        // The deck's tip leading edge is rounded to 6 digits (0.070531 m): measured 2.5e-6.
        assert!(
            (fd / ft - 1.0).abs() < 1e-5,
            "deck {fd} Hz, trapezoid {ft} Hz"
        );
    }
    // Flutter on the deck's own FLUTTER condition, by both methods.
    let deck_speeds = |method: &str| -> Vec<f64> {
        crossing_velocities(&json("flutter", &deck, &["--method", method]))
    };
    let (pk, ss) = (deck_speeds("pk"), deck_speeds("state-space"));
    let pk_toml = flutter_speeds(&trapezoid, "pk", &[]);
    assert!(!pk.is_empty() && !ss.is_empty(), "{pk:?} {ss:?}");
    // Measured: 133.18 m/s both (the deck adds k = 0.001 to the trapezoid's k list).
    assert!(
        (pk[0] / pk_toml[0] - 1.0).abs() < 1e-3,
        "deck {pk:?}, trapezoid {pk_toml:?}"
    );
    // The root locus needed `[rfa] exact_at_zero = false` (the deck has no k = 0): asefin now
    // adds the steady case to the deck's MKAERO list. Measured 0.12 %.
    assert!(
        (ss[0] / pk[0] - 1.0).abs() < 3e-3,
        "root locus {ss:?}, p-k {pk:?}"
    );
    let table = run("flutter", &deck, &["--method", "pk"]);
    assert!(
        table.contains("zeta = 0.0100 in every elastic mode (PARAM,G = 0.02 of the deck)"),
        "the damping's source is the deck, not `[modes] damping_ratio`: {table}"
    );
    // `--format nastran` prints Nastran's FLUTTER SUMMARY for the deck's condition (it printed
    // the table).
    let f06 = run("flutter", &deck, &["--method", "pk", "--format", "nastran"]);
    let parts = [
        "FLUTTER  SUMMARY",
        "XZ-SYMMETRY = SYMMETRIC",
        "DENSITY RATIO =  1.0000E+00",
        "METHOD = PK",
    ];
    crate::support::assert_holds_all(&f06, &parts, "--format nastran");
}

/// The thin wing in a wind tunnel: `[flight]` by density and temperature instead of an
/// altitude (users inverted the ISA by hand). The ISA at 3 km has ρ = 0.90925 kg/m³ and
/// T = 268.65 K (ISA-1976 tables); the tunnel state of those values must flutter where the
/// altitude does (the layer integration against the given state: flutter at fixed Mach depends
/// on ρ alone, to the 5 digits given), the title names the density, and the keys that conflict
/// are refused by name.
#[test]
fn thin_wing_in_a_wind_tunnel() {
    let source = std::fs::read_to_string(journey("thin-wing-clamped.toml")).unwrap();
    let dir = scratch("tunnel");
    let variant = |name: &str, air: &str| {
        let path = dir.join(name);
        std::fs::write(&path, source.replace("altitude = 0.0\n", air)).unwrap();
        path
    };
    let at_altitude = variant("altitude.toml", "altitude = 3000.0\n");
    let tunnel = variant("tunnel.toml", "density = 0.90925\ntemperature = 268.65\n");
    let by_altitude = flutter_speeds(&at_altitude, "pk", &[]);
    let in_tunnel = flutter_speeds(&tunnel, "pk", &[]);
    assert!(!by_altitude.is_empty());
    assert!(
        (in_tunnel[0] / by_altitude[0] - 1.0).abs() < 2e-4,
        "tunnel {in_tunnel:?} against altitude {by_altitude:?}"
    );
    let out = dir.join("out");
    run_noting(
        "flutter",
        &tunnel,
        &["--method", "pk", "--out", out.to_str().unwrap()],
        NON_MATCHED,
    );
    let svg = std::fs::read_to_string(out.join("vg.svg")).unwrap();
    assert!(
        svg.contains(
            "V-g, p-k, doublet-lattice at Mach 0.50, density 0.9093 kg/m^3, a = 328.6 m/s"
        ),
        "the title does not name the tunnel's air"
    );
    for (air, key) in [
        (
            "altitude = 0.0\ndensity = 1.2\ntemperature = 290.0\n",
            "flight.altitude",
        ),
        ("density = 1.2\n", "flight.density"),
        ("temperature = 290.0\n", "flight.temperature"),
    ] {
        let refused = variant("refused.toml", air);
        let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
            .args(["check", refused.to_str().unwrap()])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && stderr.contains(key),
            "{air}: {stderr}"
        );
    }
}

/// The rigid canard: the plate's pitch inertia about the hinge is m(c²/12 + (c/2 − x_h)² +
/// t²/12) plus the spindle's, by hand (a rigid plate: no mode shapes to converge).
#[test]
fn rigid_canard_inertia_and_flutter() {
    let canard = journey("rigid-canard.toml");
    run("check", &canard, &[]);
    let (c, b, t, rho, x_h) = (0.30, 0.20, 0.006, 2700.0, 0.12);
    let m = rho * c * b * t;
    let modes = check_modes(&canard, m, 1e-12);
    let inertia = m * (c * c / 12.0 + (c / 2.0 - x_h).powi(2) + t * t / 12.0) + 1e-6;
    let got = modes["hinge_inertia"].as_f64().unwrap();
    assert!((got / inertia - 1.0).abs() < 1e-9, "{got} vs {inertia}");
    // Piston theory is linear in ik, so the RFA is exact and both methods meet.
    let (ss, pk) = (
        flutter_speeds(&canard, "state-space", &[]),
        flutter_speeds(&canard, "pk", &[]),
    );
    assert!((ss[0] / pk[0] - 1.0).abs() < 1e-3, "{ss:?} {pk:?}");
}

#[test]
fn bah_stick_wing_modes_from_its_nastran_deck() {
    // A Nastran user's SOL 145 deck as it is (CBAR stick, RBE2/RBAR, CONM2, body free in
    // plunge and pitch): `asefin modes` reads its general structure.
    let deck = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../asefin-nastran/tests/data/bah_plane/bah_plane_qhh.bdf");
    let v = json("modes", &deck, &[]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8, "EIGR's ND = 8");
    assert_eq!(v["rigid_body_modes"], 2);
    assert!(modes[..2].iter().all(|m| m["rigid_body"] == true));
    // The f06's REAL EIGENVALUES (before augmentation), cycles of modes 3-8.
    let f06 = [2.454016, 3.753996, 8.702604, 9.002153, 14.50673, 22.15914];
    for (m, want) in modes[2..].iter().zip(f06) {
        let got = m["cycles"].as_f64().unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-6,
            "{got} Hz against {want} Hz"
        );
    }
    // The table says what was solved; the ignored output PARAMs are listed once on stderr.
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args(["modes"])
        .arg(&deck)
        .output()
        .unwrap();
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(
        table.contains("general structure") && table.contains("2.454016E+00"),
        "{table}"
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.matches("ignored").count(), 1, "{stderr}");
    assert!(stderr.contains("PARAM,POST"), "{stderr}");
}

#[test]
fn rigid_plate_on_springs_from_a_fixed_format_deck() {
    // `nastran-plate-on-springs/plate_on_springs.bdf`: a user's SOL 103 deck in small fixed
    // fields (RBE2 continuation, EIGRL asking 4 modes, MDLPRM, PARAM,POST, PLOTEL): a 0.4 × 0.3 m,
    // 4 mm aluminium plate (2 × 2 CQUAD4, coupled mass) tied to grid 100 on plunge (2e5 N/m)
    // and pitch (3e3 N·m/rad) springs, the pitch axis 0.1 m behind the leading edge.
    let deck = journey("nastran-plate-on-springs/plate_on_springs.bdf");
    let v = json("modes", &deck, &[]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2, "two free components with mass");
    assert!(
        v["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("2 of the 4 modes"))
    );
    // The typical section by hand (the plate's own inertia with its thickness).
    let (c, s, t, rho, x0, kh, ka) = (0.4_f64, 0.3, 0.004, 2700.0, 0.1, 2.0e5, 3.0e3);
    let m = rho * t * c * s;
    let arm = 0.5 * c - x0;
    let (sm, im) = (m * arm, m * (arm * arm + (c * c + t * t) / 12.0));
    let (a, b, k) = (m * im - sm * sm, -(kh * im + ka * m), kh * ka);
    let d = (b * b - 4.0 * a * k).sqrt();
    for (mode, want) in modes
        .iter()
        .zip([(-b - d) / (2.0 * a), (-b + d) / (2.0 * a)])
    {
        let got = mode["eigenvalue"].as_f64().unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-10,
            "ω² = {got} against {want}"
        );
    }
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .arg("modes")
        .arg(&deck)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("MDLPRM, PARAM,POST, PLOTEL") && stderr.matches("ignored").count() == 1,
        "{stderr}"
    );
}

//! The envelope a fin engineer can sign, on a user's fin (`fixtures/clipped-delta-fin.toml`:
//! Ti-6Al-4V clipped delta, designed PD, Mach 0.5 to 3, sea level to 15 km): one controller
//! designed once and flown everywhere (against the same gains typed in), the table, the CSV,
//! the margin map and the summary telling one story, an unstable AEM2 cell never green, and
//! the actuator's hinge moment against a hand calculation from `asefin aero`.
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::envelope::{EnvelopeResult, run_envelope};
use asefin::model::ModelFile;
use asefin::plot::envelope::{CellClass, margin_map_cells};
use std::path::PathBuf;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name)
}

use crate::support::asefin_ok as asefin;

/// The clipped delta on a smaller grid (four Machs on both sides of the gap, three altitudes).
fn small_clipped_delta(controller: Option<(f64, f64)>) -> ModelFile {
    let mut text = std::fs::read_to_string(fixture("clipped-delta-fin.toml"))
        .unwrap()
        .replace(
            "mach = [0.5, 0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.5, 2.0, 2.5, 3.0]",
            "mach = [0.5, 0.8, 1.2, 2.5]",
        )
        .replace("count = 6 }", "count = 3 }");
    if let Some((kp, kd)) = controller {
        text = text.replace("gains = \"designed\"", &format!("kp = {kp:?}\nkd = {kd:?}"));
    }
    ModelFile::from_toml_str(&text, "clipped-delta-fin.toml").unwrap()
}

/// The designed gains are designed once, at `[flight]`, and flown everywhere: the same envelope
/// with those gains typed in gives identical checks at every point (they differed: the design
/// was repeated at every Mach, 9.08 against 8.51 dB at Mach 0.5), and the supersonic Machs do
/// not abort the run.
#[test]
fn designed_gains_fly_the_envelope_as_typed_gains_do() {
    let designed = Pipeline::new(small_clipped_delta(None));
    let pd = designed.actuator_parameters().unwrap().controller;
    let typed = Pipeline::new(small_clipped_delta(Some((pd.kp(), pd.kd()))));
    let (a, b) = (
        run_envelope(&designed, 0).unwrap().result,
        run_envelope(&typed, 0).unwrap().result,
    );
    assert_eq!(a.points.len(), 12);
    let inside: Vec<_> = a.points.iter().filter(|p| p.inside_envelope).collect();
    assert!(
        inside.iter().any(|p| p.mach > 1.0),
        "no supersonic point checked"
    );
    for (p, q) in a.points.iter().zip(&b.points) {
        assert_eq!(p.checks, q.checks, "Mach {} h {}", p.mach, p.altitude);
    }
}

/// The hand calculation of the steady hinge moment of the 15° command at the `[aero]` Mach,
/// M = C_M,α · q · S · 2b · θ, from `asefin aero`'s table of `model` (C_M = M/(q S 2b) at
/// k = 0, its reference semichord b and area S) at dynamic pressure `q` \[Pa\].
fn hand_hinge_moment(model: &std::path::Path, q: f64) -> f64 {
    let aero = asefin(&["aero", model.to_str().unwrap()]);
    let header = aero.lines().next().unwrap();
    let number_after = |key: &str| -> f64 {
        header
            .split(key)
            .nth(1)
            .and_then(|t| t.split_whitespace().next())
            .and_then(|t| t.trim_end_matches(',').parse().ok())
            .unwrap_or_else(|| panic!("no `{key}` in {header}"))
    };
    let (b, area) = (number_after("reference semichord"), number_after("area"));
    let k0 = aero
        .lines()
        .find(|l| l.trim_start().starts_with("0.000"))
        .unwrap();
    let cm_alpha: f64 = k0.split_whitespace().nth(7).unwrap().parse().unwrap();
    (cm_alpha * q * area * 2.0 * b * 15f64.to_radians()).abs()
}

/// The envelope's hinge moment of the 15° command against [`hand_hinge_moment`] within 0.5 %
/// (the issue asked 5 %; the printed digits allow 0.5 %), for
/// the clipped delta (Mach 0.8, 7.5 km) and the reference fin (Mach 0.75, sea level); the
/// clipped delta's stall torque at the fin N η K_t min(V/R, i_lim) = 60 · 0.85 · 0.07 · 12 =
/// 42.84 N·m, and the fin flagged as undersized where the moment exceeds it (measured 48.6 N·m
/// at Mach 0.9, sea level, of the full grid; 240 N·m at Mach 1.2).
#[test]
fn the_actuator_holds_the_hand_calculated_hinge_moment_or_is_flagged() {
    let clipped = run_envelope(&Pipeline::new(small_clipped_delta(None)), 0)
        .unwrap()
        .result;
    let reference_text = std::fs::read_to_string(fixture("reference-fin-envelope.toml"))
        .unwrap()
        .replace(
            "mach = [0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1.2, 1.4, 1.7, 2.0, 2.5, 3.0]",
            "mach = [0.75]",
        )
        .replace("count = 16 }", "count = 2 }");
    let reference = run_envelope(
        &Pipeline::new(ModelFile::from_toml_str(&reference_text, "reference.toml").unwrap()),
        0,
    )
    .unwrap()
    .result;
    for (name, r, at) in [
        ("clipped-delta-fin.toml", &clipped, (0.8, 7500.0)),
        ("reference-fin-envelope.toml", &reference, (0.75, 0.0)),
    ] {
        let p = r
            .points
            .iter()
            .find(|p| (p.mach, p.altitude) == at)
            .unwrap_or_else(|| panic!("{name}: no point at {at:?}"));
        let demand = p.actuator.unwrap();
        let hand = hand_hinge_moment(&fixture(name), p.dynamic_pressure);
        // The table prints C_M to 4 decimals and b to 4 digits: the reference fin's C_M = 0.0406
        // carries 0.12 % of rounding, its b 0.06 % (measured: 0.03 % on the clipped delta).
        assert!(
            (demand.hinge_moment / hand - 1.0).abs() < 5e-3,
            "{name}: envelope {} N.m, hand {hand} N.m",
            demand.hinge_moment
        );
    }
    let stall = 60.0 * 0.85 * 0.07 * 12.0;
    let undersized: Vec<_> = clipped
        .points
        .iter()
        .filter(|p| p.inside_envelope)
        .filter_map(|p| {
            p.checks
                .iter()
                .find(|c| c.requirement == asefin::envelope::Requirement::HingeMoment && !c.passed)
        })
        .collect();
    assert!(
        !undersized.is_empty(),
        "the clipped delta's servo is not flagged"
    );
    for c in undersized {
        assert!((c.required - stall).abs() < 1e-9 && c.measured.unwrap() > stall);
    }
}

/// Reads the four outputs of one run — the table (stdout), `envelope_checks.csv`, the margin
/// map and the summary line — and asserts they tell the same story: every point's governing
/// requirement in the table is the CSV's governing row; the summary names the JSON's governing
/// check, topology and cell; every cell whose AEM2 loop is unstable at its flight speed is
/// coloured "loop margin fails" (never green), in the map's data and in the drawn SVG.
#[test]
fn table_csv_map_and_summary_agree() {
    let model = fixture("clipped-delta-fin.toml");
    let dir = crate::support::Scratch::new("clearance");
    let table = asefin(&[
        "envelope",
        model.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("envelope.json")).unwrap()).unwrap();
    let csv = std::fs::read_to_string(dir.join("envelope_checks.csv")).unwrap();
    // The summary: the governing check and its cell, as the JSON has them.
    let g = &json["governing"];
    let point = &json["points"][g["point"].as_u64().unwrap() as usize];
    let summary = table
        .lines()
        .find(|l| l.starts_with("governing requirement:"))
        .unwrap();
    let requirement = g["check"]["requirement"]
        .as_str()
        .unwrap()
        .replace('-', " ");
    for part in [
        g["check"]["topology"].as_str().unwrap().to_string(),
        requirement.clone(),
        format!(
            "at Mach {}, altitude {} m",
            point["mach"].as_f64().unwrap(),
            point["altitude"].as_f64().unwrap()
        ),
    ] {
        assert!(summary.contains(&part), "`{part}` not in `{summary}`");
    }
    // The verdict line says the transonic Mach inside the envelope was not analysed.
    assert!(
        table.trim_end().lines().last().unwrap().starts_with(
            "envelope cleared: no (Mach 1 inside the envelope not analysed: transonic, 0.95 < M < 1.05)"
        ),
        "{table}"
    );
    // Among loops unstable at their flight speed the worst governs: the most negative AEM2
    // gain margin of the grid (every unstable loop tied at one margin before, and the first
    // point of the grid was named).
    let worst_unstable = json["points"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["inside_envelope"] == true && p["aem2"]["stable"] == false)
        .filter_map(|p| p["aem2"]["gain_margin_db"].as_f64())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(g["check"]["requirement"], "gain-margin");
    assert_eq!(g["check"]["measured"].as_f64().unwrap(), worst_unstable);
    // Table rows against the CSV's governing rows, point by point.
    let governing_rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|f| f[9] == "true")
        .collect();
    let rows: Vec<&str> = table
        .lines()
        .skip_while(|l| !l.starts_with("points inside the envelope"))
        .skip(2)
        .take_while(|l| !l.starts_with("least damping"))
        .collect();
    // The transonic points (Mach 1.0 inside the envelope) are "not analysed" in both.
    let (transonic_rows, rows): (Vec<&str>, Vec<&str>) =
        rows.into_iter().partition(|r| r.contains("not analysed"));
    let (transonic_csv, governing_rows): (Vec<_>, Vec<_>) = governing_rows
        .into_iter()
        .partition(|f| f[3] == "not analysed");
    assert_eq!(transonic_rows.len(), transonic_csv.len());
    assert!(!transonic_rows.is_empty());
    assert!(transonic_csv.iter().all(|f| f[0] == "1" && f[8] == "false"));
    assert_eq!(rows.len(), governing_rows.len());
    for (row, f) in rows.iter().zip(&governing_rows) {
        let verdict = if f[8] == "true" { "pass" } else { "FAIL" };
        let expected = format!("{} {} {verdict}", f[2], f[3]);
        assert!(
            row.ends_with(&expected),
            "table `{row}` against CSV `{expected}`"
        );
        let cells: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(
            cells[0].parse::<f64>().unwrap(),
            f[0].parse::<f64>().unwrap()
        );
        assert_eq!(
            cells[1].parse::<f64>().unwrap(),
            f[1].parse::<f64>().unwrap()
        );
    }
    // The map: unstable AEM2 cells are "loop margin fails", in its data and in the SVG (the
    // legend swatch is one more purple shape).
    let result: EnvelopeResult =
        run_envelope(&Pipeline::new(ModelFile::from_path(&model).unwrap()), 0)
            .unwrap()
            .result;
    let cells = margin_map_cells(&result);
    let unstable: Vec<usize> = result
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.aem2.as_ref().is_some_and(|l| !l.stable))
        .map(|(k, _)| k)
        .collect();
    assert!(
        !unstable.is_empty(),
        "the designed PD's AEM2 loop is unstable somewhere"
    );
    for k in &unstable {
        assert_eq!(cells[*k].class, CellClass::LoopMargin, "point {k}");
    }
    let svg = std::fs::read_to_string(dir.join("margin_map.svg")).unwrap();
    let purple = svg.matches("fill=\"#9467BD\"").count();
    assert!(
        purple > unstable.len(),
        "{purple} purple shapes for {} cells",
        unstable.len()
    );
    assert!(
        svg.contains("loop margin fails") && svg.contains("transonic: not analysed, not cleared")
    );
    // No analysed cell straddles the transonic gap 1 ≤ M < 1.05; Mach 1.0's cell (not
    // analysed) fills it from the midpoint below.
    for c in &cells {
        if result.points[c.point].analysed {
            assert!(c.mach.1 <= 1.0 || c.mach.0 >= 1.05, "{c:?}");
        } else {
            assert_eq!((c.mach, c.class), ((0.975, 1.05), CellClass::Transonic));
        }
    }
    check_no_cell_green_with_a_failure(&result, &cells);
}

fn check_no_cell_green_with_a_failure(
    r: &EnvelopeResult,
    cells: &[asefin::plot::envelope::MapCell],
) {
    for c in cells {
        let p = &r.points[c.point];
        if p.checks.iter().any(|c| !c.passed) {
            assert_ne!(
                c.class,
                CellClass::Cleared,
                "Mach {} h {}",
                p.mach,
                p.altitude
            );
        }
    }
}

/// `gain_schedule = "per-point"` re-designs the PD at every point: where the design cannot meet
/// Table 1 (the supersonic hinge stiffness holds the steady-state error above 2 %) the cell fails
/// with the design's reason — which constraint, what was required, what was reached — and the
/// rest of the map is still analysed (it aborted the whole envelope).
#[test]
fn a_failed_per_point_design_is_a_failed_cell_with_its_reason() {
    let text = std::fs::read_to_string(fixture("clipped-delta-fin.toml"))
        .unwrap()
        .replace(
            "mach = [0.5, 0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.5, 2.0, 2.5, 3.0]",
            "mach = [0.8, 1.2]",
        )
        .replace("count = 6 }", "count = 2 }")
        .replace(
            "velocity_points = 40",
            "velocity_points = 40\ngain_schedule = \"per-point\"",
        );
    let scheduled = ModelFile::from_toml_str(&text, "clipped-delta-fin.toml").unwrap();
    let r = run_envelope(&Pipeline::new(scheduled), 0).unwrap().result;
    let failed: Vec<_> = r
        .points
        .iter()
        .flat_map(|p| p.checks.iter().map(move |c| (p, c)))
        .filter(|(_, c)| c.requirement == asefin::envelope::Requirement::ControllerDesign)
        .collect();
    assert!(!failed.is_empty(), "no design failed");
    for (p, c) in &failed {
        assert!(
            p.mach > 1.0 && !c.passed,
            "Mach {} h {}",
            p.mach,
            p.altitude
        );
        let note = c.note.as_deref().unwrap();
        assert!(
            note.contains("the steady-state error is required <= 2.00 % and reached"),
            "{note}"
        );
    }
    // The hinge moment does not depend on the gains: a failed design's cell still checks the
    // actuator (it did not: 240 N.m against 42.84 N.m went unreported at Mach 1.2).
    for (p, _) in &failed {
        assert!(p.actuator.is_some(), "Mach {} h {}", p.mach, p.altitude);
        assert!(
            p.checks
                .iter()
                .any(|c| c.requirement == asefin::envelope::Requirement::HingeMoment)
        );
    }
    // A subsonic point designs and flies its own PD: its loops are checked.
    let subsonic = r
        .points
        .iter()
        .find(|p| p.mach == 0.8 && p.inside_envelope)
        .unwrap();
    assert!(subsonic.aem1.is_some() && subsonic.actuator.is_some());
}

//! Flutter of Nastran decks taken as they are (`asefin flutter DECK.bdf`, no model file, no
//! hinge): the structure, the CAERO1 panels and splines, the case control's subcases and
//! FLUTTER cards of the deck, against independent truth:
//! - the BAH wing of an MSC Nastran SOL 145 run (CBAR stick and tail, SPLINE2 beam splines in
//!   their own systems, ACSID and CAERO1 CP systems with flipped axes, SYMXZ): the flutter
//!   crossing of its f06 FLUTTER SUMMARY (subcase 2) and the unstable root of subcase 1;
//! - a rigid plate on plunge and pitch springs written by hand (RBE2, CELAS2 to ground,
//!   SPLINE1): its divergence speed against the closed form of a rigid surface on a pitch
//!   spring, K_θ = q_D S 2b C_Mθ(k = 0), C_Mθ from asefin's rigid-surface coefficients of
//!   the same panel (the steady doublet lattice, not the deck's modes, splines or p-k).

#![allow(clippy::unwrap_used)]

use crate::support::asefin_ok;
use asefin_nastran::F06;
use asefin_nastran::solution::GeneralDeck;
use std::path::PathBuf;
use std::process::Command;

fn bah(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../asefin-nastran/tests/data/bah_plane")
        .join(name)
}

fn plate_deck() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/journeys/nastran-plate-on-springs/plate_on_springs_sol145.bdf")
}

/// The velocity and frequency where POINT `point` of `subcase` of the f06 changes damping
/// sign upwards (linear interpolation between its rows).
fn f06_crossing(subcase: u32, point: usize) -> (f64, f64) {
    let f06 = F06::read(bah("bah_plane_qhh.f06")).unwrap();
    let summary = f06
        .summaries_of(subcase)
        .into_iter()
        .find(|s| s.point == point)
        .unwrap();
    let rows = &summary.rows;
    let i = (0..rows.len() - 1)
        .find(|&i| rows[i].damping < 0.0 && rows[i + 1].damping >= 0.0)
        .unwrap();
    let (a, b) = (&rows[i], &rows[i + 1]);
    let t = -a.damping / (b.damping - a.damping);
    (
        a.velocity + t * (b.velocity - a.velocity),
        a.frequency + t * (b.frequency - a.frequency),
    )
}

#[test]
fn bah_wing_flutters_from_its_deck_where_nastran_says() {
    let deck = GeneralDeck::read(&bah("bah_plane_qhh.bdf")).unwrap();
    let subcases = deck.flutter().unwrap();
    // SUBCASE 1 FMETHOD = 501 (Mach 0), SUBCASE 2 FMETHOD = 502 (Mach 0.2); SPC = 101 and
    // METHOD = 401 above them; LMODES = 10.
    assert_eq!(subcases.len(), 2);
    assert_eq!(subcases[1].modes.subcase.fmethod, Some(502));
    assert_eq!(subcases[1].modes.modes.eigenvalues.len(), 10);
    // Subcase 2: the f06's only flutter crossing is POINT 4 at 394.0 (3.178 Hz). asefin's
    // eigenmodes 9 and 10 stand where Nastran has residual vectors; measured 0.37 % in
    // velocity and 0.1 % in frequency.
    let (v_nastran, f_nastran) = f06_crossing(2, 4);
    let report = &subcases[1].results[0].analysis.report;
    assert_eq!(report.flutter.len(), 1, "{:?}", report.flutter);
    let crossing = &report.flutter[0];
    eprintln!(
        "BAH subcase 2: asefin {} at {} Hz, Nastran {v_nastran} at {f_nastran} Hz",
        crossing.velocity, crossing.frequency_hz
    );
    assert!(
        (crossing.velocity / v_nastran - 1.0).abs() < 0.01
            && (crossing.frequency_hz / f_nastran - 1.0).abs() < 0.01,
        "asefin {} at {} Hz, Nastran {v_nastran} at {f_nastran} Hz",
        crossing.velocity,
        crossing.frequency_hz
    );
    // Subcase 1: Nastran's POINT 4 is unstable over the whole list (g = 0.068 to 0.060,
    // 2.32 to 2.28 Hz); at its last velocity asefin has an unstable root within 2 % of
    // that frequency (measured 2.300 Hz, g = 0.12: the quasi-steady k ≈ 0.005 lies in the
    // table's widest interval, 0.001-0.05, where the two interpolations of Q(k) part).
    let last = subcases[0].results[0]
        .analysis
        .branches
        .iter()
        .filter_map(|b| b.points.last())
        .find(|p| {
            let f = p.eigenvalue_imag.abs() / std::f64::consts::TAU;
            (f / 2.276 - 1.0).abs() < 0.02
        })
        .expect("a root near 2.28 Hz at the last velocity");
    assert!(last.eigenvalue_real > 0.0, "{last:?}");
}

#[test]
fn rigid_plate_on_springs_diverges_at_the_closed_form_speed() {
    let deck = GeneralDeck::read(&plate_deck()).unwrap();
    let subcases = deck.flutter().unwrap();
    let run = &subcases[0];
    assert_eq!(run.modes.subcase.id, 1, "no SUBCASE line: subcase 1");
    assert_eq!(
        run.modes.modes.eigenvalues.len(),
        2,
        "plunge and pitch only"
    );
    let report = &run.results[0].analysis.report;
    assert_eq!(report.divergence.len(), 1, "{report:?}");
    // The closed form on the same panel: C_Mθ about x = 0.2 m at k = 0, Mach 0.3.
    let aero = asefin_nastran::aeroelastic::DeckAerodynamics::from_bulk(
        &run.modes.bulk,
        &deck.deck,
        &run.modes.structure,
    )
    .unwrap();
    let b = aero.reference_semichord;
    let table = asefin_aero::dlm::rigid_coefficients(&aero.model, 0.3, b, 0.2, &[0.0]).unwrap();
    let cm = table.points[0].cm_pitch.re;
    let q_divergence = 3.0e3 / (table.area * 2.0 * b * cm);
    let v_divergence = (2.0 * q_divergence / 1.225).sqrt();
    let got = report.divergence[0].velocity;
    eprintln!("divergence: p-k {got} m/s, closed form {v_divergence} m/s");
    // Measured 1.3e-4 (the p-k refinement's velocity tolerance and Q at k = 0.001 for k = 0).
    assert!(
        (got / v_divergence - 1.0).abs() < 1e-3,
        "p-k divergence {got} m/s, closed form {v_divergence} m/s (C_Mθ = {cm})"
    );
}

#[test]
fn a_deck_flutter_prints_one_schema_and_lists_ignored_cards_once() {
    // The standard error is read too: not the shared runner.
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args(["flutter", "--json"])
        .arg(plate_deck())
        .output()
        .unwrap();
    let v = crate::support::success_json(&out);
    for key in [
        "method",
        "damping_convention",
        "flutter",
        "divergence",
        "conditions",
    ] {
        assert!(v.get(key).is_some(), "{key} missing: {v}");
    }
    assert_eq!(v["conditions"][0]["nastran_method"], "PK");
    assert_eq!(v["conditions"][0]["mach"], 0.3);
    assert_eq!(v["reference_density"], 1.225);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.matches("PARAM,POST").count(), 1, "{stderr}");
    // The FLUTTER SUMMARY of the deck: one POINT per mode.
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args(["flutter", "--format", "nastran"])
        .arg(plate_deck())
        .output()
        .unwrap();
    let f06 = String::from_utf8_lossy(&out.stdout);
    assert_eq!(f06.matches("FLUTTER  SUMMARY").count(), 2, "{f06}");
}

/// `--out DIR` of a deck's flutter draws a V-g and a V-f plot of its condition, the velocity
/// axis in the deck's units (asefin does not know them), the title naming the deck, subcase,
/// method and condition.
#[test]
fn a_deck_flutter_draws_v_g_and_v_f_in_the_decks_units() {
    let dir = crate::support::Scratch::new("deck-vg");
    // `asefin flutter OPTIONS --out DIR` on the plate deck, which must succeed.
    let flutter_into = |options: &[&str], dir: &std::path::Path| {
        let mut args: Vec<std::ffi::OsString> = vec!["flutter".into()];
        args.extend(options.iter().map(Into::into));
        args.extend(["--out".into(), dir.into(), plate_deck().into()]);
        asefin_ok(&args);
    };
    flutter_into(&[], &dir);
    for (name, axis) in [("vg.svg", "damping g"), ("vf.svg", "frequency [Hz]")] {
        let svg = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(
            svg.contains("velocity [deck units]") && svg.contains(axis),
            "{name}"
        );
        assert!(svg.contains("subcase 1, PK at rho/rho_ref"), "{name}");
        // The plate flutters at 68.2 and diverges at 147.3 (deck units): both are marked.
        assert!(
            svg.contains("flutter, mode 2: 68.2 deck units")
                && svg.contains("divergence, mode 1: 147.3 deck units"),
            "{name}"
        );
        // One line per mode of the deck (a polyline each) besides the zero line.
        assert!(svg.matches("<polyline").count() >= 3, "{name}");
    }
    // --damping nastran reaches the deck's V-g data: the title says so and the curves move.
    let nastran_dir = dir.with_extension("nastran");
    flutter_into(&["--damping", "nastran"], &nastran_dir);
    let asefin_vg = std::fs::read_to_string(dir.join("vg.svg")).unwrap();
    let nastran_vg = std::fs::read_to_string(nastran_dir.join("vg.svg")).unwrap();
    assert!(nastran_vg.contains("(Nastran)") && !asefin_vg.contains("(Nastran)"));
    assert_ne!(asefin_vg, nastran_vg);
    std::fs::remove_dir_all(&nastran_dir).ok();
}

/// What the deck leaves implicit is said: no FMETHOD (its only FLUTTER card runs) and a FLUTTER
/// Mach number that no MKAERO card lists (the lattice is computed at it, at the nearest
/// MKAERO Mach's reduced frequencies).
#[test]
fn a_decks_implicit_choices_are_noted() {
    let dir = crate::support::Scratch::new("deck-notes");
    let text = std::fs::read_to_string(plate_deck()).unwrap();
    assert!(
        text.contains("FMETHOD") && text.contains("FLFACT"),
        "{text}"
    );
    let edited: String = text
        .lines()
        .filter(|l| !l.trim_start().to_ascii_uppercase().starts_with("FMETHOD"))
        .map(|l| {
            if l.split_whitespace().take(2).eq(["FLFACT", "2"]) {
                "FLFACT,2,.6".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let path = dir.join("notes.bdf");
    std::fs::write(&path, edited).unwrap();
    let deck = GeneralDeck::read(&path).unwrap();
    let notes: Vec<String> = deck
        .flutter()
        .unwrap()
        .iter()
        .flat_map(|s| s.modes.notes.clone())
        .collect();
    assert!(notes.iter().any(|n| n.contains("no FMETHOD")), "{notes:?}");
    assert!(
        notes
            .iter()
            .any(|n| n.contains("Mach 0.6") && n.contains("not an MKAERO")),
        "{notes:?}"
    );
}

/// The ZAERO way: the BAH wing's modes written as a SOL 103 punch file and as f06 pages
/// (asefin's own modes of its bulk data, ten digits), read back in place of the assembly,
/// flutter where the assembled deck does; a solid element the assembly refuses (CHEXA) is
/// then only listed as not assembled.
#[test]
fn nastrans_own_modes_from_a_punch_or_f06_file_fly_the_same_flutter() {
    use asefin_nastran::modes_file::{NastranModes, write_f06, write_punch};
    let deck = GeneralDeck::read(&bah("bah_plane_qhh.bdf")).unwrap();
    let direct = deck.flutter().unwrap();
    let solved = &direct[1].modes;
    let n = solved.modes.eigenvalues.len();
    // Generalized masses of 2 in the f06 (its vectors then √2 larger): read back mass-normalized.
    let modes = NastranModes::from_grid_modes(&solved.structure.grid_ids, &solved.modes);
    let dir = crate::support::Scratch::new("deck-modes");
    let punch = dir.join("bah_sol103.pch");
    std::fs::write(&punch, write_punch(&modes, "BAH WING")).unwrap();
    let mut doubled = modes.clone();
    doubled.generalized_masses = Some(vec![2.0; n]);
    for v in doubled.shapes.values_mut() {
        for mode in v.iter_mut() {
            for c in mode.iter_mut() {
                *c *= 2f64.sqrt();
            }
        }
    }
    let f06 = dir.join("bah_sol103.f06");
    std::fs::write(&f06, write_f06(&doubled, "BAH WING")).unwrap();
    // The deck with a solid element the assembly does not read. Its subcase 1 also runs:
    // there the p-k iteration at 4774 wanders between two roots from the file's shapes
    // (1e-10 from the assembled ones) until the bracketing fallback of the p-k solver finds
    // the consistent k (without it: no convergence).
    let text = std::fs::read_to_string(bah("bah_plane_qhh.bdf")).unwrap();
    let solid = dir.join("bah_with_a_solid.bdf");
    let include = bah("").display().to_string();
    std::fs::write(
        &solid,
        text.replace("INCLUDE '", &format!("INCLUDE '{include}/"))
            .replace("ENDDATA", "CHEXA,9001,1,1,2,3,4,5,6,+\n+,7,8\nENDDATA"),
    )
    .unwrap();
    assert!(GeneralDeck::read(&solid).is_err(), "CHEXA is not assembled");
    let want = direct[1].results[0].analysis.report.flutter[0].velocity;
    for file in [&punch, &f06] {
        let deck = GeneralDeck::read_with_modes(&solid, file).unwrap();
        let runs = deck.flutter().unwrap();
        assert_eq!(runs.len(), 2);
        let got = runs[1].results[0].analysis.report.flutter[0].velocity;
        // Ten printed digits of the shapes and eigenvalues: measured below 1e-9.
        assert!(
            (got / want - 1.0).abs() < 1e-8,
            "{}: {got} against {want}",
            file.display()
        );
        assert!(
            runs[0].modes.notes.iter().any(|n| n.contains("CHEXA")),
            "{:?}",
            runs[0].modes.notes
        );
    }
}

/// A K-method FLUTTER card (its third FLFACT lists reduced frequencies) is answered by p-k over
/// velocities ω b / k spanning the list: the same refined crossings as the PK card.
#[test]
fn a_k_method_card_is_answered_by_p_k_with_the_same_crossings() {
    let text = std::fs::read_to_string(plate_deck()).unwrap().replace(
        "FLUTTER 30      PK      1       2       3",
        "FLUTTER 30      K       1       2       4\nFLFACT  4       0.05    0.1     0.2     0.5     1.0",
    );
    assert!(text.contains("FLFACT  4"));
    let dir = crate::support::Scratch::new("k-method");
    let path = dir.join("plate_k.bdf");
    std::fs::write(&path, text).unwrap();
    let k = GeneralDeck::read(&path).unwrap().flutter().unwrap();
    let pk = GeneralDeck::read(&plate_deck()).unwrap().flutter().unwrap();
    assert_eq!(k[0].card_method, "K");
    assert!(
        k[0].modes
            .notes
            .iter()
            .any(|n| n.contains("answered by p-k"))
    );
    let (a, b) = (
        &k[0].results[0].analysis.report,
        &pk[0].results[0].analysis.report,
    );
    for (x, y) in a
        .flutter
        .iter()
        .chain(&a.divergence)
        .zip(b.flutter.iter().chain(&b.divergence))
    {
        // The crossings are refined to the p-k velocity tolerance whatever the grid.
        assert!(
            (x.velocity / y.velocity - 1.0).abs() < 1e-4,
            "{} against {}",
            x.velocity,
            y.velocity
        );
    }
    assert_eq!((a.flutter.len(), a.divergence.len()), (1, 1));
    assert_eq!((b.flutter.len(), b.divergence.len()), (1, 1));
}

/// The deck of a rigid rectangular wing of chord 2b and half span `span` (SYMXZ mirrors it)
/// carrying the Hodges & Pierce typical section per unit span: the elastic axis at
/// x = b(1 + a), a CONM2 of m·span at x_θ b behind it with its pitch inertia, plunge and pitch
/// springs to ground at the axis grid (section constants of `typical_section_deck`'s caller),
/// the panel's grids tied to it by an RBE2 and splined by SPLINE1.
fn typical_section_deck(span: f64, spanwise_boxes: usize) -> String {
    let (b, a, x_theta, mu, r2, sigma, omega, rho) =
        (0.5, -0.2, 0.1, 20.0, 0.24, 0.4_f64, 50.0_f64, 1.225);
    let m = mu * std::f64::consts::PI * rho * b * b;
    let (x_ea, x_cg) = (b * (1.0 + a), b * (1.0 + a) + x_theta * b);
    let i_ea = r2 * m * b * b;
    let i_cg = i_ea - m * (x_theta * b).powi(2);
    let (k_h, k_theta) = (
        (sigma * omega).powi(2) * m * span,
        omega * omega * i_ea * span,
    );
    let mut s = format!(
        "SOL 145\nCEND\nSPC = 1\nFMETHOD = 30\nBEGIN BULK\nGRID,1,,{x_ea},0.,0.\n\
         CONM2,2,1,,{},{},0.,0.\n,{},,{}\nCELAS2,3,{k_h},1,3\nCELAS2,4,{k_theta},1,5\nSPC1,1,1246,1\n",
        m * span,
        x_cg - x_ea,
        i_cg * span,
        i_cg * span,
    );
    for (g, (x, y)) in [(0.0, 0.0), (2.0 * b, 0.0), (0.0, span), (2.0 * b, span)]
        .iter()
        .enumerate()
    {
        s += &format!("GRID,{},,{x},{y},0.\n", 11 + g);
    }
    s += "RBE2,20,1,123456,11,12,13,14\nSET1,40,11,12,13,14\n";
    let n = 8 * spanwise_boxes;
    s += &format!(
        "AERO,0,1.,{},{rho},1\nCAERO1,1000,1000,0,{spanwise_boxes},8,,,1\n,0.,0.,0.,{},0.,{span},0.,{}\n\
         PAERO1,1000\nSPLINE1,50,1000,1000,{},40\n",
        2.0 * b,
        2.0 * b,
        2.0 * b,
        1000 + n - 1
    );
    s += "MKAERO1,0.,,,,,,,,+MK\n+MK,0.001,0.05,0.1,0.2,0.3,0.5,0.8,1.2\n";
    s +=
        "FLUTTER,30,PK,31,32,33\nFLFACT,31,1.\nFLFACT,32,0.\nFLFACT,33,20.,THRU,100.,81\nENDDATA\n";
    s
}

/// Flutter of the Hodges & Pierce typical section (Introduction to Structural Dynamics and
/// Aeroelasticity, 2nd ed., §5.5: a = −1/5, x_θ = 1/10, μ = 20, r² = 6/25, σ = 2/5; published
/// U_f/(bω_θ) ≈ 2.18) as a deck: a rigid wing on springs whose aerodynamics are the doublet
/// lattice of a finite wing. As its aspect ratio grows the flutter speed tends to the 2-D one:
/// the 3-D lift loss of a finite wing raises it by a few per cent at aspect ratio 20.
#[test]
fn a_rigid_wing_on_springs_flutters_as_the_typical_section_when_long() {
    let dir = crate::support::Scratch::new("typical-deck");
    let flutter = |span: f64, boxes: usize| {
        let path = dir.join(format!("section_{span}.bdf"));
        std::fs::write(&path, typical_section_deck(span, boxes)).unwrap();
        let runs = GeneralDeck::read(&path).unwrap().flutter().unwrap();
        let report = &runs[0].results[0].analysis.report;
        // The first onset (past it the two branches trade places and both cross).
        let onset = report.flutter.iter().map(|c| c.velocity).reduce(f64::min);
        onset.unwrap() / (0.5 * 50.0)
    };
    let (short, long) = (flutter(2.5, 10), flutter(10.0, 40));
    eprintln!(
        "typical section deck: U_f/(b omega) = {short:.4} at half span 2.5 m, {long:.4} at 10 m; published 2.18"
    );
    // Measured 2.3029 (aspect ratio 5 with the mirror) and 2.2021 (aspect ratio 20): 1.0 %
    // above the 2-D value, the finite wing's lift loss.
    assert!(short > long && long > 2.18, "{short}, {long}");
    assert!(long / 2.18 - 1.0 < 0.02, "{long}");
}

/// SDAMP's TABDMP1 (G, varying with frequency) flown as viscous modal damping: at a speed
/// where the air does nothing (0.01 m/s) each root decays at ζ_i = g(f_i)/2, g read off the
/// table by linear interpolation at the mode's own frequency.
#[test]
fn sdamp_flies_each_mode_with_the_damping_of_its_frequency() {
    let text = std::fs::read_to_string(plate_deck())
        .unwrap()
        .replace("FMETHOD = 30", "FMETHOD = 30\nSDAMP = 5")
        .replace(
            "FLFACT  3       20.     THRU    300.    57",
            "FLFACT  3       0.01    0.02\nTABDMP1 5       G\n        0.0     0.0     50.0    0.10    ENDT",
        );
    assert!(text.contains("TABDMP1") && text.contains("SDAMP"));
    let dir = crate::support::Scratch::new("sdamp");
    let path = dir.join("plate_sdamp.bdf");
    std::fs::write(&path, text).unwrap();
    let runs = GeneralDeck::read(&path).unwrap().flutter().unwrap();
    let modes = runs[0].modes.modes.frequencies_hz();
    assert!(runs[0].modes.notes.iter().any(|n| n.contains("TABDMP1 5")));
    for branch in &runs[0].results[0].analysis.branches {
        let p = branch.points.first().unwrap();
        let lambda = asefin_core::c64::new(p.eigenvalue_real, p.eigenvalue_imag);
        let f = lambda.norm() / std::f64::consts::TAU;
        // The in-vacuo mode nearest this root's natural frequency, and its table value.
        let f0 = modes
            .iter()
            .copied()
            .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs()))
            .unwrap();
        let zeta = -p.eigenvalue_real / lambda.norm();
        let want = 0.5 * 0.10 * f0 / 50.0;
        assert!(
            (zeta / want - 1.0).abs() < 1e-3,
            "{}: zeta {zeta} against {want}",
            branch.mode
        );
    }
}

/// A user's round trip at the command line: `asefin modes DECK --out DIR` writes the modes'
/// shapes as CSV and as a SOL 103 punch file; the punch read back holds the JSON's
/// eigenvalues, and `asefin flutter DECK --modes DIR/deck_modes.pch` flies the same crossings
/// as the deck's own assembly (to the punch file's ten digits).
#[test]
fn deck_modes_written_by_modes_fly_again_through_flutter_modes() {
    let dir = crate::support::Scratch::new("deck-pch");
    // The plate on springs: its METHOD's modes are the ones its flutter flies (no LMODES).
    let deck = plate_deck();
    asefin_ok(&[
        "modes".as_ref(),
        deck.as_os_str(),
        "--out".as_ref(),
        dir.as_os_str(),
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("deck_modes.json")).unwrap())
            .unwrap();
    let pch = asefin_nastran::modes_file::NastranModes::read(&dir.join("deck_modes.pch")).unwrap();
    let listed = json["modes"].as_array().unwrap();
    assert_eq!(pch.eigenvalues.len(), listed.len());
    for (a, m) in pch.eigenvalues.iter().zip(listed) {
        let b = m["eigenvalue"].as_f64().unwrap();
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs {b}");
    }
    let csv = std::fs::read_to_string(dir.join("deck_mode_shapes.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        1 + 6 * json["grids"].as_u64().unwrap() as usize
    );
    let json_of = |extra: &[&std::ffi::OsStr]| -> serde_json::Value {
        let mut args: Vec<&std::ffi::OsStr> = vec!["flutter".as_ref(), "--json".as_ref()];
        args.extend_from_slice(extra);
        args.push(deck.as_os_str());
        serde_json::from_str(&asefin_ok(&args)).unwrap()
    };
    let pch_path = dir.join("deck_modes.pch");
    let (direct, through) = (
        json_of(&[]),
        json_of(&["--modes".as_ref(), pch_path.as_os_str()]),
    );
    let speeds = |v: &serde_json::Value| -> Vec<f64> {
        ["flutter", "divergence"]
            .iter()
            .flat_map(|kind| v[kind].as_array().unwrap().clone())
            .map(|c| c["velocity"].as_f64().unwrap())
            .collect()
    };
    let (a, b) = (speeds(&direct), speeds(&through));
    assert!(!a.is_empty() && a.len() == b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(&b) {
        assert!((x / y - 1.0).abs() < 1e-6, "{a:?} vs {b:?}");
    }
}

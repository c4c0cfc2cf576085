//! A new user's titanium fin (`tests/data/journeys/titanium-trapezoid.toml`, written from
//! docs/model.md, not a variant of the reference fin) where the outputs must not mislead: a
//! matched-point search that finds no flutter, and an AEM2 loop that is unstable at Mach 1.5
//! although its smallest gain margin reads above the 6 dB requirement.
#![allow(clippy::unwrap_used)]

use crate::support::{Scratch, asefin_ok, success_json};
use std::path::{Path, PathBuf};
use std::process::Command;

fn fin() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/journeys/titanium-trapezoid.toml")
}

/// The fin flown at Mach 1.5 (both `mach` keys), written into `dir`.
fn fin_at_mach_1_5(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(fin()).unwrap();
    assert_eq!(text.matches("\nmach = 0.8\n").count(), 2);
    let path = dir.join("titanium-m15.toml");
    std::fs::write(&path, text.replace("\nmach = 0.8\n", "\nmach = 1.5\n")).unwrap();
    path
}

fn asefin(args: &[&std::ffi::OsStr]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args(args)
        .output()
        .unwrap()
}

/// Source: the fin's own unmatched sweep (a second path through the same JSON). At Mach 0.8
/// and 3 km the root locus finds flutter at U_f = 797 m/s, which flies at U_f/a = 2.43; the
/// matched-point iteration's second analysis, with the GAF and RFA at that Mach, finds no
/// flutter up to 1000 m/s. `--matched --json` says so (`no-flutter`, iteration 2, at the first
/// crossing's flight Mach), prints no matched point, and warns on stderr naming that Mach.
#[test]
fn a_matched_point_search_without_flutter_names_the_mach_it_stopped_at() {
    let os = std::ffi::OsStr::new;
    let out = asefin(&[
        os("flutter"),
        fin().as_os_str(),
        os("--v-max"),
        os("1000"),
        os("--matched"),
        os("--json"),
    ]);
    let json = success_json(&out);
    assert!(json.get("matched_point").is_none(), "{json}");
    let search = &json["matched_point_search"];
    assert_eq!(search["outcome"], "no-flutter", "{search}");
    assert_eq!(search["iteration"], 2, "{search}");
    let first = json["flutter"][0]["flight_mach"].as_f64().unwrap();
    let mach = search["mach"].as_f64().unwrap();
    assert!((mach / first - 1.0).abs() < 1e-12, "{mach} vs {first}");
    assert!((2.0..3.0).contains(&mach), "{mach}");
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(
        stderr
            .lines()
            .any(|l| l.starts_with("warning: matched point not found")
                && l.contains(&format!("Mach {mach:.4}"))),
        "{stderr}"
    );
}

/// At Mach 1.5 the AEM2 loop (FWTF3) is unstable, by its closed-loop eigenvalues, while its
/// gain margin of smallest magnitude reads 6.6 dB, above a 6 dB requirement:
/// - `asefin margins` says UNSTABLE and lists every phase crossover (as many as its JSON has);
/// - a Monte Carlo study requiring 6 dB counts every sample as violating it, and each sample's
///   AEM2 eigenvalues (the `stability` analysis, a second path) have Re > 0 while its FWTF3
///   margin alone would pass;
/// - the study flies the gains designed once on its base model: its note gives the K_P that
///   `asefin actuator` designs for that model.
#[test]
fn an_unstable_loop_fails_the_margin_requirement_whatever_its_margin_reads() {
    let dir = Scratch::new("unstable-loops");
    let model = fin_at_mach_1_5(&dir);
    let text = asefin_ok(&[std::ffi::OsStr::new("margins"), model.as_os_str()]);
    let fwtf3 = text.lines().find(|l| l.starts_with("FWTF3 ")).unwrap();
    assert!(fwtf3.ends_with("UNSTABLE"), "{text}");
    let os = std::ffi::OsStr::new;
    let json: serde_json::Value = serde_json::from_str(&asefin_ok(&[
        os("margins"),
        model.as_os_str(),
        os("--json"),
    ]))
    .unwrap();
    let aem2 = &json[2]["stability"];
    assert_eq!(aem2["stable"], false, "{aem2}");
    let headline = aem2["margins"]["gain_margin_db"].as_f64().unwrap();
    assert!(headline > 6.0, "{headline}");
    let crossings = aem2["margins"]["phase_crossovers"]
        .as_array()
        .unwrap()
        .len();
    assert!(crossings > 1);
    assert!(
        text.contains(&format!("FWTF3: {crossings} phase crossovers, GM [dB] ")),
        "{text}"
    );

    let study = dir.join("mc.toml");
    std::fs::write(
        &study,
        "[study]\nmodel = \"titanium-m15.toml\"\nkind = \"monte-carlo\"\nsamples = 3\nseed = 1\n\
         analyses = [\"margins\", \"stability\"]\n[study.requirements]\ngain_margin_min_db = 6.0\n\
         [[study.parameters]]\nkey = \"shaft.torsional_stiffness\"\ndistribution = \"normal\"\n\
         mean = 3000.0\nstd = 30.0\n",
    )
    .unwrap();
    let out_dir = dir.join("mc");
    let out = asefin(&[
        os("sweep"),
        study.as_os_str(),
        os("--out"),
        out_dir.as_os_str(),
    ]);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(out.status.success(), "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap())
            .unwrap();
    let gm = &summary["requirements"][0];
    assert_eq!(gm["requirement"], "gain_margin_min_db");
    assert_eq!(
        (gm["violations"].as_u64(), gm["evaluated"].as_u64()),
        (Some(3), Some(3))
    );
    let samples: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("study.json")).unwrap())
            .unwrap();
    for s in samples["samples"].as_array().unwrap() {
        assert!(s["aem2_max_real"].as_f64().unwrap() > 0.0, "{s}");
        assert!(s["gain_margin_db"][2].as_f64().unwrap() > 6.0, "{s}");
        assert_eq!(s["closed_loop_stable"][2], false, "{s}");
    }
    let actuator = asefin_ok(&[os("actuator"), model.as_os_str()]);
    let kp = actuator
        .split("kp = ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .unwrap();
    let kp: f64 = kp.parse().unwrap();
    let note = stderr
        .lines()
        .find(|l| l.starts_with("note: every point flies the gains designed once"))
        .unwrap();
    let flown: f64 = note
        .split("K_P = ")
        .nth(1)
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((flown / kp - 1.0).abs() < 1e-6, "{note} vs kp = {kp}");
}

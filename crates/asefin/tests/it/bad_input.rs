//! Bad and unusual input through the `asefin` binary, one test per category of the robustness
//! survey (docs/robustness.md): every case ends in one line on stderr that names the file, the
//! line, the column and the key, with exit code 2 for bad input and 1 for an analysis that ran
//! and failed; nothing is half-written; large jobs are refused before they allocate.
#![allow(clippy::unwrap_used)]

use crate::support::one_line_error;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn asefin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_asefin"))
}

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

fn reference_text() -> String {
    std::fs::read_to_string(fixtures().join("reference-fin.toml")).unwrap()
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> crate::support::Scratch {
    crate::support::Scratch::new(&format!("bad-input-{name}"))
}

/// The reference fin with the line starting `key =` replaced by `line`, written to `dir`.
fn edited(dir: &Path, key: &str, line: &str) -> PathBuf {
    let text = reference_text();
    let mut found = false;
    let edited: Vec<String> = text
        .lines()
        .map(|l| {
            if !found && l.split('=').next().is_some_and(|k| k.trim() == key) {
                found = true;
                line.to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(found, "no `{key} =` line in the reference fin");
    let path = dir.join("fin.toml");
    std::fs::write(&path, edited.join("\n") + "\n").unwrap();
    path
}

/// 1-based line of the first line of `path` starting with `prefix`.
fn line_of(path: &Path, prefix: &str) -> usize {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .position(|l| l.starts_with(prefix))
        .unwrap()
        + 1
}

/// Runs asefin with `args`; returns the output.
fn run(args: &[&str]) -> Output {
    asefin().args(args).output().unwrap()
}

/// Runs asefin with `args` under an address-space cap of 100 MB (`ulimit -v`): a refusal that
/// passes under it never held 100 MB, resident or not.
fn run_capped(args: &[&str]) -> Output {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v 100000 && exec '{}' {}",
            env!("CARGO_BIN_EXE_asefin"),
            quoted.join(" ")
        ))
        .output()
        .unwrap()
}

/// The one `error: ` line of `asefin COMMAND FILE`, which must exit 2 (bad input).
fn refusal(command: &str, file: &Path) -> String {
    one_line_error(&run(&[command, path_str(file)]), 2)
}

fn path_str(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Category "a panic": `[mesh] chordwise = 1000` used to die inside faer after allocating
/// gigabytes. It is refused from the estimate, naming the key and its line, under a 100 MB
/// address-space cap (it never allocates the matrices).
#[test]
fn a_huge_mesh_is_refused_before_allocating() {
    let dir = scratch("mesh");
    let fin = edited(&dir, "chordwise", "chordwise = 1000");
    let line = line_of(&fin, "chordwise = 1000");
    let e = one_line_error(&run_capped(&["modes", path_str(&fin)]), 2);
    assert!(e.contains(&format!("fin.toml:{line}:13: mesh.chordwise: got 1000 (expected a model within [limits] memory_gb = 4")), "{e}");
    // The estimate's stated form (asefin-modal's `solution_cost`): K, M and one factor, 3 n²
    // doubles, n = 3 (n_c + 1)(n_s + 1) + 3 plate and shaft DOFs: 13.86 GB for 1000 × 7.
    let n = 3.0 * 1001.0 * 8.0 + 3.0;
    let gb = 3.0 * n * n * 8.0 / 1e9;
    assert!(
        e.contains(&format!("{gb:.1} GB")),
        "{gb:.2} GB expected in {e}"
    );
}

/// Category "aborts and hangs": 300 × 450 doublet-lattice boxes, a study of 10⁸ points and
/// 100 001 reduced frequencies are refused from their estimates (memory, memory, work), each
/// naming the key that drives it, each under a 100 MB address-space cap; a raised `[limits]`
/// lets the same model through the check.
#[test]
fn huge_aerodynamic_grids_and_studies_are_refused() {
    let dir = scratch("aero");
    let text = reference_text()
        .replace("chordwise_panels = 12 ", "chordwise_panels = 300 ")
        .replace("spanwise_panels = 18 ", "spanwise_panels = 450 ");
    let fin = dir.join("boxes.toml");
    std::fs::write(&fin, &text).unwrap();
    let e = one_line_error(&run_capped(&["gaf", path_str(&fin)]), 2);
    assert!(
        e.contains("aero.spanwise_panels: got 450 (expected a model within [limits] memory_gb"),
        "{e}"
    );

    let ks: Vec<String> = (0..=100_000)
        .map(|i| format!("{}", 2.0 * i as f64 / 1e5))
        .collect();
    let text = reference_text().replace(
        "reduced_frequencies = [0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.4, 2.0]",
        &format!("reduced_frequencies = [{}]", ks.join(", ")),
    );
    let fin = dir.join("frequencies.toml");
    std::fs::write(&fin, &text).unwrap();
    let e = one_line_error(&run_capped(&["rfa", path_str(&fin)]), 2);
    assert!(e.contains("aero.reduced_frequencies: got [100001 values] (expected a model within [limits] work_gflop = 3000"), "{e}");
    // With a raised limit the file passes the check (`check` reads and checks only).
    std::fs::write(&fin, format!("{text}\n[limits]\nwork_gflop = 1e6\n")).unwrap();
    assert_eq!(run(&["check", path_str(&fin)]).status.code(), Some(0));

    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "[study]\nmodel = \"{}\"\nparameter = \"velocity\"\nrange = {{ start = 100.0, stop = 200.0, count = 100000000 }}\n",
            fixtures().join("reference-fin.toml").display()
        ),
    )
    .unwrap();
    let e = one_line_error(&run_capped(&["sweep", path_str(&study)]), 2);
    assert!(e.contains("study.toml:4:"), "{e}");
    assert!(e.contains("study.range.count: got 100000000"), "{e}");
}

/// Category "nonsense accepted": a hinge ahead of the fin, millimetres typed as metres, modes
/// from a file with another `[modes] count`, all refused with the numbers; a hinge outside the
/// root chord is accepted when asked for explicitly.
#[test]
fn implausible_geometry_is_refused_with_the_numbers() {
    let dir = scratch("geometry");
    let fin = edited(&dir, "hinge_x", "hinge_x = -1.0");
    let e = refusal("check", &fin);
    assert!(e.contains("fin.hinge_x: got -1 (expected a hinge within the root chord, 0 <= hinge_x <= root_chord = 0.2 m"), "{e}");
    let text = std::fs::read_to_string(&fin).unwrap().replace(
        "hinge_x = -1.0",
        "hinge_x = -1.0\nallow_hinge_outside_root_chord = true",
    );
    std::fs::write(&fin, text).unwrap();
    assert_eq!(run(&["check", path_str(&fin)]).status.code(), Some(0));

    let fin = edited(&dir, "mach", "mach = 0.75\nreference_semichord = 77.8");
    let e = refusal("rfa", &fin);
    assert!(e.contains("aero.reference_semichord: got 77.8 (expected a length comparable with the planform's half mean aerodynamic chord 0.0778 m"), "{e}");

    // A semichord twice and a half the planform's is legal but warned about, in one line.
    let fin = edited(&dir, "mach", "mach = 0.75\nreference_semichord = 0.2");
    let out = run(&["check", path_str(&fin)]);
    assert_eq!(out.status.code(), Some(0));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(
        stderr.starts_with("warning: ") && stderr.contains("aero.reference_semichord"),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "{stderr}");

    let text = reference_text().replace(
        "count = 5                # elastic modes",
        &format!(
            "count = 3\nsource = \"file\"\npath = \"{}\" #",
            fixtures().join("reference-fin.modes.json").display()
        ),
    );
    let fin = dir.join("imported.toml");
    std::fs::write(&fin, text).unwrap();
    let e = refusal("modes", &fin);
    assert!(
        e.contains("modes.count: got 3 (expected 5 (the elastic modes of the imported file"),
        "{e}"
    );
}

/// Category "nonsense accepted" in studies: a point with a negative thickness or a Mach
/// number outside the doublet lattice's range stops the study before it runs, naming the
/// point, the study file's line and the model key at its line in the user's model file (not
/// a line of a re-serialized copy).
#[test]
fn a_bad_study_point_is_an_input_error_at_the_users_lines() {
    let dir = scratch("study-point");
    let model = fixtures().join("reference-fin.toml");
    let model_line = line_of(&model, "thickness = ");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "[study]\nmodel = \"{}\"\nparameter = \"fin.thickness\"\nvalues = [2.0e-3, -1e-3]\n",
            model.display()
        ),
    )
    .unwrap();
    let e = refusal("sweep", &study);
    assert!(
        e.contains("study.toml:4:19: study.values[1]: point 2 of 2 (fin.thickness = -0.001)"),
        "{e}"
    );
    assert!(
        e.contains(&format!(
            "reference-fin.toml:{model_line}:13: fin.thickness: got -0.001"
        )),
        "{e}"
    );

    std::fs::write(
        &study,
        format!(
            "[study]\nmodel = \"{}\"\nparameter = \"mach\"\nvalues = [1.02]\n",
            model.display()
        ),
    )
    .unwrap();
    let e = one_line_error(&run(&["sweep", path_str(&study), "--keep-going"]), 2);
    assert!(
        e.contains("study.values[0]: point 1 of 1 (mach = 1.02)"),
        "{e}"
    );
    assert!(
        e.contains("aero.mach: got 1.02") && e.contains("transonic gap"),
        "{e}"
    );
}

/// Category "a failed point": an analysis that fails at one point (the power-limited step
/// diverges at 3000 m/s) stops the study with exit 1 and that point's line; `--keep-going`
/// records it in the outputs and ends with a summary.
#[test]
fn a_failed_point_stops_the_study_unless_keep_going() {
    let dir = scratch("keep-going");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "[study]\nmodel = \"{}\"\nparameter = \"velocity\"\nvalues = [100.0, 3000.0]\nanalyses = [\"step\"]\n",
            fixtures().join("reference-fin.toml").display()
        ),
    )
    .unwrap();
    let out_dir = dir.join("out");
    let e = one_line_error(
        &run(&["sweep", path_str(&study), "--out", path_str(&out_dir)]),
        1,
    );
    assert!(e.contains("study.toml:4:18: study.values[1]: point 2 of 2 (velocity = 3000): simulation: the simulation diverged"), "{e}");
    assert!(
        !out_dir.join("study.csv").exists(),
        "no outputs of a failed study"
    );

    let out = run(&[
        "sweep",
        path_str(&study),
        "--keep-going",
        "--out",
        path_str(&out_dir),
    ]);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr
            .lines()
            .any(|l| l.starts_with("warning: ") && l.contains("point 2 of 2")),
        "{stderr}"
    );
    assert!(
        stderr
            .lines()
            .last()
            .unwrap()
            .contains("1 of 2 points failed"),
        "{stderr}"
    );
    let csv = std::fs::read_to_string(out_dir.join("study.csv")).unwrap();
    assert!(
        csv.lines().nth(2).unwrap().contains("simulation diverged"),
        "{csv}"
    );
    assert!(out_dir.join("manifest.json").exists());
}

/// Category "vague messages": boxes of a bad aspect ratio name the panel count, a velocity of
/// 10⁶ m/s is refused as a speed (not reported as an ill-posed loop), and `--sample 0` is
/// called by its option.
#[test]
fn messages_name_the_key_or_option() {
    let dir = scratch("vague");
    let text = reference_text()
        .replace("chordwise_panels = 12 ", "chordwise_panels = 40 ")
        .replace("spanwise_panels = 18 ", "spanwise_panels = 1 ");
    let fin = dir.join("boxes.toml");
    std::fs::write(&fin, text).unwrap();
    let e = refusal("gaf", &fin);
    assert!(e.contains("aero.spanwise_panels: got 1 (expected boxes of aspect ratio (width/chord) between 0.04 and 25, these have 37.943"), "{e}");

    let fin = edited(&dir, "velocity", "velocity = 1.0e6");
    let e = refusal("margins", &fin);
    assert!(
        e.contains("flight.velocity: got 1000000 (expected a flight speed up to Mach 10"),
        "{e}"
    );

    let reference = fixtures().join("reference-fin.toml");
    let e = one_line_error(&run(&["step", path_str(&reference), "--sample", "0"]), 2);
    assert_eq!(
        e,
        "error: --sample 0: expected a positive output sample interval in s"
    );
    let e = one_line_error(
        &run(&["step", path_str(&reference), "--sample", "1e-12"]),
        2,
    );
    assert!(e.contains("expected at most 2000000 output samples"), "{e}");
}

/// Category "multi-line errors": a TOML syntax error, an unknown key, a mistyped value and a
/// missing key each print one line with the location and the dotted key; a bad argument is
/// one line with exit 2.
#[test]
fn toml_errors_are_one_located_line() {
    let dir = scratch("toml");
    let fin = dir.join("syntax.toml");
    std::fs::write(&fin, reference_text() + "\n[broken\n").unwrap();
    let line = line_of(&fin, "[broken");
    let e = refusal("check", &fin);
    assert!(
        e.starts_with(&format!("error: {}:{line}:", fin.display())),
        "{e}"
    );

    let fin = edited(&dir, "span", "span = \"wide\"");
    let line = line_of(&fin, "span = ");
    let e = refusal("check", &fin);
    assert!(
        e.ends_with(&format!(
            ":{line}:8: fin.span: invalid type: string \"wide\" (expected a number)"
        )),
        "{e}"
    );

    let fin = edited(&dir, "span", "spam = 0.14");
    let e = refusal("check", &fin);
    assert!(
        e.contains(&format!(
            ":{line}:1: fin.spam: unknown key (expected one of root_chord"
        )),
        "{e}"
    );

    let fin = edited(&dir, "span", "");
    let e = refusal("check", &fin);
    assert!(
        e.contains("fin.span: missing (expected this required key)"),
        "{e}"
    );

    let e = one_line_error(&run(&["flutter", "--v-min", "fast"]), 2);
    assert!(e.contains("invalid value 'fast' for '--v-min"), "{e}");

    // A table written twice, and a key given twice, name themselves and both lines (the
    // first said `…:3:2: : duplicate key`, naming no key).
    let fin = dir.join("twice.toml");
    std::fs::write(&fin, reference_text() + "\n[flight]\naltitude = 1000.0\n").unwrap();
    let text = std::fs::read_to_string(&fin).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let second = lines
        .iter()
        .rposition(|l| l.starts_with("[flight]"))
        .unwrap()
        + 1;
    let first = line_of(&fin, "[flight]");
    let e = refusal("check", &fin);
    assert!(
        e.ends_with(&format!(
            ":{second}:2: flight: the table [flight] is written twice, at lines {first} and {second}: give its keys under one [flight]"
        )),
        "{e}"
    );
    // `hinge_x` may be left out of a clamped fin, not of one on a spindle.
    let fin = edited(&dir, "hinge_x", "");
    let e = refusal("check", &fin);
    assert!(
        e.contains("fin.hinge_x: missing (expected the spindle axis x aft of the root leading edge [m]: a [shaft] turns about it)"),
        "{e}"
    );
    let fin = edited(&dir, "span", "span = 0.14\nspan = 0.15");
    let line = line_of(&fin, "span = ");
    let e = refusal("check", &fin);
    assert!(
        e.ends_with(&format!(
            ":{}:1: fin.span: given twice, at lines {line} and {}: keep one",
            line + 1,
            line + 1
        )),
        "{e}"
    );
}

/// Category "a valid study fails": a one-point study and a zero-width range run with `--out`,
/// write their table, plots and the manifest (written last, listing every file with its
/// SHA-256).
#[test]
fn one_point_and_zero_width_studies_write_their_outputs() {
    let dir = scratch("one-point");
    let model = fixtures().join("reference-fin.toml");
    for (name, values) in [
        ("one", "values = [150.0]".to_string()),
        (
            "flat",
            "range = { start = 150.0, stop = 150.0, count = 3 }".to_string(),
        ),
    ] {
        let study = dir.join(format!("{name}.toml"));
        std::fs::write(
            &study,
            format!(
                "[study]\nmodel = \"{}\"\nparameter = \"dynamic_pressure\"\n{values}\nanalyses = [\"stability\", \"margins\"]\n",
                model.display()
            ),
        )
        .unwrap();
        let out_dir = dir.join(name);
        let out = run(&["sweep", path_str(&study), "--out", path_str(&out_dir)]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let manifest: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out_dir.join("manifest.json")).unwrap())
                .unwrap();
        let files: Vec<&str> = manifest["files"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["name"].as_str().unwrap())
            .collect();
        assert_eq!(
            files,
            [
                "study.csv",
                "study.json",
                "study_margins.svg",
                "study_stability.svg"
            ]
        );
        let csv = std::fs::read(out_dir.join("study.csv")).unwrap();
        assert_eq!(
            manifest["files"][0]["bytes"].as_u64(),
            Some(csv.len() as u64)
        );
        assert_eq!(manifest["files"][0]["sha256"].as_str().unwrap().len(), 64);
    }
}

/// Category "outputs are not written atomically": a run killed while writing (a 16 kB
/// file-size limit, smaller than `gaf.json`) leaves the previous `gaf.json` intact, and no
/// manifest (the directory is marked incomplete); the next full run replaces both.
#[test]
fn a_write_cut_short_keeps_the_previous_output() {
    let dir = scratch("atomic");
    let out_dir = dir.join("out");
    std::fs::create_dir_all(&out_dir).unwrap();
    let previous = "{\"previous\": true}\n";
    std::fs::write(out_dir.join("gaf.json"), previous).unwrap();
    std::fs::write(out_dir.join("manifest.json"), "{}").unwrap();
    let model = fixtures().join("reference-fin.toml");
    let killed = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -f 16 && exec '{}' gaf '{}' --out '{}'",
            env!("CARGO_BIN_EXE_asefin"),
            model.display(),
            out_dir.display()
        ))
        .output()
        .unwrap();
    assert!(
        !killed.status.success(),
        "the write should have been cut short"
    );
    assert_eq!(
        std::fs::read_to_string(out_dir.join("gaf.json")).unwrap(),
        previous
    );
    assert!(!out_dir.join("manifest.json").exists());

    let out = run(&["gaf", path_str(&model), "--out", path_str(&out_dir)]);
    assert_eq!(out.status.code(), Some(0));
    let gaf = std::fs::read_to_string(out_dir.join("gaf.json")).unwrap();
    assert!(gaf.contains("reduced_frequencies"));
    assert!(out_dir.join("manifest.json").exists());
    // The stray temporary file of the killed run is cleared by the next run.
    let stray: Vec<_> = std::fs::read_dir(&out_dir)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(stray.is_empty(), "{stray:?}");
}

/// Category "a panic on a closed pipe": a reader that stops early (`| head`) ends asefin
/// quietly with exit 0, no panic message.
#[test]
fn a_closed_pipe_ends_quietly() {
    use std::io::Read;
    let mut child = asefin()
        .arg("bode")
        .arg(fixtures().join("reference-fin.toml"))
        .arg("--json")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
}

/// Determinism: a study's outputs are byte-identical on 1 and 2 threads.
#[test]
fn study_outputs_do_not_depend_on_the_thread_count() {
    let dir = scratch("threads");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "[study]\nmodel = \"{}\"\nparameter = \"dynamic_pressure\"\nvalues = [5000.0, 15000.0, 25000.0, 35000.0]\nanalyses = [\"stability\", \"margins\"]\n",
            fixtures().join("reference-fin.toml").display()
        ),
    )
    .unwrap();
    let csv = |threads: &str| {
        let out = asefin()
            .env("RAYON_NUM_THREADS", threads)
            .args(["sweep", path_str(&study)])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0));
        out.stdout
    };
    assert_eq!(csv("1"), csv("2"));
}

/// Category "odd refusals": a point mass of zero mass carrying a rotary inertia is accepted
/// and adds exactly its `iyy` to the hinge inertia; a very stiff plate (E × 10¹⁰) solves, and
/// its spring-dominated modes equal those of the rigid plate (`[material] rigid = true`); a
/// rigid fin asked for more modes than it has springs is an input error naming `modes.count`.
#[test]
fn rotary_inertias_stiff_plates_and_rigid_fins_run() {
    let dir = scratch("odd");
    let modes_json = |path: &Path| -> serde_json::Value {
        let out = run(&["modes", path_str(path), "--json"]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let reference = modes_json(&fixtures().join("reference-fin.toml"));
    let with_inertia = dir.join("inertia.toml");
    std::fs::write(
        &with_inertia,
        reference_text() + "\n[[point_masses]]\ngrid = 30\nmass = 0.0\niyy = 2.0e-6\n",
    )
    .unwrap();
    let added = modes_json(&with_inertia)["hinge_inertia"].as_f64().unwrap()
        - reference["hinge_inertia"].as_f64().unwrap();
    assert!((added - 2.0e-6).abs() < 1e-15, "{added}");

    let frequencies = |v: &serde_json::Value| -> Vec<f64> {
        v["elastic_frequencies_hz"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_f64().unwrap())
            .collect()
    };
    let stiff = edited(&dir, "youngs_modulus", "youngs_modulus = 55.0e19");
    let stiff = frequencies(&modes_json(&stiff));
    let rigid = dir.join("rigid.toml");
    std::fs::write(
        &rigid,
        reference_text()
            .replace("density = 1600.0 ", "rigid = true\ndensity = 1600.0 ")
            .replace("count = 5 ", "count = 3 "),
    )
    .unwrap();
    let rigid_modes = frequencies(&modes_json(&rigid));
    assert_eq!(rigid_modes.len(), 3);
    for (s, r) in stiff.iter().zip(&rigid_modes) {
        assert!((s - r).abs() < 1e-6 * r, "{s} vs {r}");
    }
    std::fs::write(
        &rigid,
        reference_text().replace("density = 1600.0 ", "rigid = true\ndensity = 1600.0 "),
    )
    .unwrap();
    let e = refusal("modes", &rigid);
    assert!(
        e.contains("modes.count: got 5 (expected at most 3: a rigid plate"),
        "{e}"
    );
}

/// Every study of `fixtures/studies` reads and checks (its model and each of its points), so a
/// fixture study never goes stale against the model schema.
#[test]
fn every_fixture_study_reads() {
    let dir = fixtures().join("studies");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap().flatten() {
        let path = entry.path();
        if path.extension().is_some_and(|e| e == "toml") {
            if let Err(e) = asefin::study::Study::from_path(&path) {
                panic!("{}: {e}", path.display());
            }
            count += 1;
        }
    }
    assert!(count >= 4, "{count} studies");
}

/// A laminate with a thickness profile is bad input located at `fin.profile` (a laminate's
/// thickness is its plies'), not a failure inside the structure.
#[test]
fn a_laminate_with_a_profile_is_refused_at_the_key() {
    let dir = scratch("laminate-profile");
    let text = std::fs::read_to_string(fixtures().join("reference-fin-laminate.toml"))
        .unwrap()
        .replacen(
            "hinge_x = 0.07 ",
            "profile = { kind = \"double-wedge\", thickness_ratio_root = 0.02, thickness_ratio_tip = 0.02 }\nhinge_x = 0.07 ",
            1,
        );
    let fin = dir.join("fin.toml");
    std::fs::write(&fin, text).unwrap();
    let line = line_of(&fin, "profile = ");
    let e = refusal("check", &fin);
    assert!(
        e.contains(&format!("fin.toml:{line}:11: fin.profile:")),
        "{e}"
    );
    assert!(e.contains("cannot be combined with [[plies]]"), "{e}");
}

/// An imported modal JSON with a finite but absurd number (10³⁰⁸ on the mass diagonal) is
/// refused as bad input naming the field, before the chain overflows on it.
#[test]
fn an_absurd_number_in_an_imported_modal_file_is_refused() {
    let dir = scratch("import-magnitude");
    let mut modal: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(fixtures().join("reference-fin.modes.json")).unwrap(),
    )
    .unwrap();
    modal["mass"][1][1] = serde_json::json!(1e308);
    let json = dir.join("modes.json");
    std::fs::write(&json, serde_json::to_string(&modal).unwrap()).unwrap();
    let text = reference_text().replace(
        "count = 5                # elastic modes",
        &format!("source = \"file\"\npath = \"{}\" #", json.display()),
    );
    let fin = dir.join("fin.toml");
    std::fs::write(&fin, text).unwrap();
    let e = refusal("modes", &fin);
    assert!(
        e.contains("modes.json: mass[1][1]: got 1e308 (expected a magnitude up to 1e30)"),
        "{e}"
    );
}

//! The `asefin` binary's exit codes and its `--json` output on the reference fin: 0 done,
//! 1 an analysis ran and failed, 2 bad input (arguments, a model file that does not exist).
#![allow(clippy::unwrap_used)]

use crate::support::one_line_error;
use std::ffi::OsStr;
use std::path::PathBuf;
use std::process::Command;

fn asefin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_asefin"))
}

fn reference_fin() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml")
}

/// `check` prints the model as JSON and exits 0.
#[test]
fn check_prints_json_and_exits_0() {
    let out = asefin().arg("check").arg(reference_fin()).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v.is_object());
}

/// A model file that cannot be read is bad input: exit 2 with one `error: ` line naming the
/// file.
#[test]
fn a_missing_model_file_exits_2() {
    let args = ["modes", "/nonexistent/fin.toml", "--json"].map(OsStr::new);
    assert_error(
        &args,
        2,
        "error: /nonexistent/fin.toml: cannot read the file",
    );
}

/// `asefin ARGS` exits with `code` and one `error: ` line that starts with `start`.
fn assert_error(args: &[&OsStr], code: i32, start: &str) {
    let e = one_line_error(&asefin().args(args).output().unwrap(), code);
    assert!(e.starts_with(start), "{e}");
}

/// An analysis that runs and fails exits 1: the linear AEM2 loop is unstable (claim 9), so
/// its 20 s step response overflows; the error says when.
#[test]
fn a_failed_analysis_exits_1() {
    let fin = reference_fin();
    let mut args = vec![OsStr::new("step"), fin.as_os_str()];
    let options = [
        "--topology",
        "aem2",
        "--linear",
        "--duration",
        "20",
        "--sample",
        "1e-3",
    ];
    args.extend(options.map(OsStr::new));
    assert_error(&args, 1, "error: simulation: the simulation diverged");
}

/// An unknown subcommand or a bad flag value exits 2 (clap's usage error).
#[test]
fn bad_arguments_exit_2() {
    let out = asefin().arg("frobnicate").output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = asefin()
        .arg("step")
        .arg(reference_fin())
        .args(["--topology", "xyz"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Runs `asefin flutter <reference fin> <args>`: (exit code, stdout, stderr).
fn flutter(args: &[&str]) -> (Option<i32>, String, String) {
    let out = asefin()
        .arg("flutter")
        .arg(reference_fin())
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// A refused option: one `error: ` line naming the option and the value given, no panic,
/// exit code 2 (bad input).
fn assert_refused(args: &[&str], message: &str) {
    let (code, stdout, stderr) = flutter(args);
    assert_eq!(code, Some(2), "{args:?}: {stderr}");
    assert!(stdout.is_empty(), "{stdout}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with(&format!("error: {message}")),
        "{args:?}: {stderr}"
    );
}

/// Issue 14: `--v-min=-50` is refused by both methods alike, naming the option and value.
#[test]
fn flutter_refuses_a_negative_v_min_for_both_methods() {
    for method in ["pk", "state-space"] {
        assert_refused(
            &["--method", method, "--v-min=-50"],
            "--v-min -50: expected a positive velocity in m/s",
        );
    }
}

/// Issue 14: `--points 0` is refused, not silently made 2.
#[test]
fn flutter_refuses_fewer_than_two_points() {
    assert_refused(&["--points", "0"], "--points 0: expected at least 2");
    assert_refused(&["--points", "1", "--method", "pk"], "--points 1:");
    assert_refused(
        &["--points", "1000000000"],
        "--points 1000000000: expected at most 100000",
    );
}

/// Issue 14: `--v-min 300 --v-max 100` is quoted with the user's values; a lone `--v-max`
/// below the default start says that the start is the default.
#[test]
fn flutter_refuses_a_reversed_grid_with_the_users_values() {
    assert_refused(
        &["--v-min", "300", "--v-max", "100"],
        "--v-max 100: expected a velocity above --v-min 300 m/s",
    );
    let (_, _, stderr) = flutter(&["--v-max", "5"]);
    assert!(
        stderr.starts_with("error: --v-max 5:") && stderr.contains("default --v-min is 10 m/s"),
        "{stderr}"
    );
}

/// The whole flight condition of a crossing is in `--json` (sea level, [aero] mach = 0.75),
/// and `--damping nastran` changes the convention named but not one digit of the crossings
/// (both methods; the crossings are found on Re λ = 0, where both conventions vanish).
#[test]
fn flutter_json_crossings_are_the_same_in_both_damping_conventions() {
    for method in ["state-space", "pk"] {
        let run = |damping: &str| -> serde_json::Value {
            let (code, stdout, stderr) =
                flutter(&["--method", method, "--json", "--damping", damping]);
            assert_eq!(code, Some(0), "{stderr}");
            serde_json::from_str(&stdout).unwrap()
        };
        let (asefin, nastran) = (run("asefin"), run("nastran"));
        assert_eq!(asefin["damping_convention"], "asefin");
        assert_eq!(nastran["damping_convention"], "nastran");
        assert_eq!(asefin["flutter"], nastran["flutter"], "{method}");
        assert_eq!(asefin["divergence"], nastran["divergence"], "{method}");
        let f = &asefin["flutter"][0];
        let (u, rho) = (
            f["velocity"].as_f64().unwrap(),
            f["density"].as_f64().unwrap(),
        );
        assert!((200.0..300.0).contains(&u), "{f}");
        assert_eq!(f["altitude"].as_f64(), Some(0.0));
        assert!((rho - 1.225).abs() < 1e-4, "{f}");
        assert_eq!(f["aero_mach"].as_f64(), Some(0.75));
        let m = f["flight_mach"].as_f64().unwrap();
        assert!((m - u / 340.294).abs() < 1e-5, "{f}");
        let q = f["dynamic_pressure"].as_f64().unwrap();
        assert!((q - 0.5 * rho * u * u).abs() < 1e-6 * q, "{f}");
        let eas = f["equivalent_airspeed"].as_f64().unwrap();
        assert!((eas / (u * (rho / 1.225).sqrt()) - 1.0).abs() < 1e-7, "{f}");
    }
}

/// `modes` reports the centre of gravity (JSON `centre_of_gravity` [x, y] in m, the flat
/// reference fin's at its planform centroid with the point masses), and with a section
/// profile `--out` also writes `thickness.svg` (registered in the manifest) and the CG moves.
#[test]
fn modes_reports_the_centre_of_gravity_and_plots_the_thickness() {
    let out = asefin()
        .arg("modes")
        .arg(reference_fin())
        .arg("--json")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let flat: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let cg = flat["centre_of_gravity"].as_array().unwrap();
    assert_eq!(cg.len(), 2);
    let (x, y) = (cg[0].as_f64().unwrap(), cg[1].as_f64().unwrap());
    assert!(x > 0.0 && x < 0.2 + 0.15 && y > 0.0 && y < 0.15, "{cg:?}");

    let text = std::fs::read_to_string(reference_fin()).unwrap();
    let profiled = text.replacen(
        "\nthickness = ",
        "\nprofile = { kind = \"naca65a\", thickness_ratio_root = 0.012, thickness_ratio_tip = 0.02 }\n# thickness = ",
        1,
    );
    assert_ne!(profiled, text);
    let dir = crate::support::Scratch::new("cli-profile");
    let model = dir.join("fin.toml");
    std::fs::write(&model, profiled).unwrap();
    let out_dir = dir.join("out");
    let v = crate::support::json_with_out("modes", &model, &out_dir);
    assert!(v["mass"].as_f64().unwrap() > 0.0);
    let xp = v["centre_of_gravity"][0].as_f64().unwrap();
    assert!(xp > 0.0 && xp != x, "{xp} vs {x}");
    let svg = std::fs::read_to_string(out_dir.join("thickness.svg")).unwrap();
    assert!(svg.contains("t [mm]"));
    let manifest = std::fs::read_to_string(out_dir.join("manifest.json")).unwrap();
    assert!(manifest.contains("thickness.svg"), "{manifest}");
}

/// `modes --out` on the laminated reference fin draws its ply layup: one band per ply of the
/// `[0/±45/90]s` stack, listed in the manifest.
#[test]
fn modes_of_a_laminate_draw_the_layup() {
    let model = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/reference-fin-laminate.toml");
    let dir = crate::support::Scratch::new("cli-layup");
    let out = asefin()
        .arg("modes")
        .arg(&model)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(dir.join("layup.svg")).unwrap();
    assert_eq!(svg.matches("<rect").count() - 1, 8, "one band per ply");
    assert!(svg.contains("+45.0°") && svg.contains("-45.0°") && svg.contains("+90.0°"));
    let manifest = std::fs::read_to_string(dir.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"layup.svg\""), "{manifest}");
}

/// What a user reads is in the field's words: the flutter table names its method `root
/// locus` or `p-k` (it printed `StateSpace`, `Pk`), the step table its loop `AEM1` (it printed
/// `Aem1`), and `actuator --design` on a fin whose gains are designed prints the Table 1
/// checks once (it printed the same table twice).
#[test]
fn outputs_use_the_fields_words_and_print_each_table_once() {
    let text = |args: &[&str]| {
        let out = asefin().args(args).arg(reference_fin()).output().unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let flutter = text(&["flutter", "--points", "24"]);
    assert!(flutter.starts_with("method: root locus;"), "{flutter}");
    let pk = text(&["flutter", "--method", "pk", "--points", "24"]);
    assert!(pk.starts_with("method: p-k;"), "{pk}");
    let step = text(&["step", "--duration", "0.05"]);
    assert!(step.starts_with("AEM1, power-limited step of 1°"), "{step}");
    let actuator = text(&["actuator", "--design"]);
    assert_eq!(actuator.matches("requirement ").count(), 1, "{actuator}");
    assert!(actuator.contains("--design: the designed gains are the ones above"));
}

/// A negative number given to a numeric option reaches that option's own check (clap read
/// `-50` as an unknown option `-5` before).
#[test]
fn a_negative_velocity_gets_the_options_own_error() {
    let out = asefin()
        .arg("lco")
        .arg(reference_fin())
        .args(["--v-min", "-50", "--v-max", "100"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(
        stderr.contains("--v-min") && stderr.contains("-50"),
        "{stderr}"
    );
    assert!(!stderr.contains("unexpected argument"), "{stderr}");
}

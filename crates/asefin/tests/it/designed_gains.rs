//! `[controller] gains = "designed"`: the PD gains placed on the rigid-fin model at the nominal
//! flight condition (the paper's procedure) instead of numbers typed into the file.
//!
//! - the pipeline's gains are `asefin actuator --design`'s (one design, one spec);
//! - independently, the rigid loop's closed-loop eigenvalues (the state space of eqs 19–24)
//!   contain the placed pair ω_n(−ζ ± i√(1 − ζ²)) the design formula aimed at;
//! - a faster settling target gives a stiffer loop; contradictory keys are refused by name;
//! - `asefin actuator` prints the gains the loops fly and where they come from;
//! - a study flies the gains designed once on its base model, at every Mach of a Mach sweep.
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::analyses;
use asefin::model::ModelFile;
use std::path::PathBuf;

fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// The reference fin with its `[controller]` section replaced by `controller`.
fn with_controller(controller: &str) -> Result<ModelFile, asefin::model::ModelError> {
    let text = std::fs::read_to_string(fixtures_dir().join("reference-fin.toml")).unwrap();
    let start = text.find("\n[controller]").unwrap();
    let end = start + 1 + text[start + 1..].find("\n[").unwrap();
    let edited = format!(
        "{}\n[controller]\n{controller}{}",
        &text[..start],
        &text[end..]
    );
    ModelFile::from_toml_str_in(&edited, "designed.toml", &fixtures_dir())
}

#[test]
fn designed_gains_are_the_rigid_model_design_and_place_its_pair() {
    let spec = "gains = \"designed\"\ndesign_damping_ratio = 0.75\ndesign_settling_time = 0.025\n";
    let pipeline = Pipeline::new(with_controller(spec).unwrap());
    let params = pipeline.actuator_parameters().unwrap();
    let report = analyses::actuator_report(&pipeline, true).unwrap();
    let design = report.design.unwrap().design;
    assert_eq!(params.controller, design.controller);
    assert!(params.controller.kp() > 0.0 && params.controller.kd() >= 0.0);
    assert_eq!(design.damping_ratio, 0.75);
    for m in &design.step_metrics {
        assert!(m.settling_time.unwrap() <= 0.025, "{m:?}");
    }

    // The placed pair is an eigenvalue of the rigid loop's state space.
    let rigid = pipeline.rigid_fin_at(&pipeline.flight().unwrap()).unwrap();
    let lp = asefin_actuator::topology::rigid(&params, &rigid).unwrap();
    let (wn, zeta) = (design.natural_frequency, design.damping_ratio);
    let placed = asefin_core::c64::new(-zeta * wn, wn * (1.0 - zeta * zeta).sqrt());
    let poles = lp.closed_loop_poles().unwrap();
    let nearest = poles
        .iter()
        .map(|p| (p - placed).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(nearest < 1e-6 * wn, "placed {placed}, poles {poles:?}");
}

#[test]
fn a_faster_settling_target_designs_a_stiffer_loop() {
    let design = |ts: f64| {
        let m = with_controller(&format!(
            "gains = \"designed\"\ndesign_settling_time = {ts}\n"
        ))
        .unwrap();
        let report = analyses::actuator_report(&Pipeline::new(m), true).unwrap();
        let design = report.design.unwrap().design;
        for step in &design.step_metrics {
            assert!(step.settling_time.unwrap() <= ts, "{ts}: {step:?}");
        }
        design
    };
    let (slow, fast) = (design(0.040), design(0.015));
    // The placed pair moves out and both gains grow. (Not ω_n ∝ 1/t_s: with this motor's
    // back-EMF damping the slow target's pair would need K_D < 0, so the design raises its ω_n
    // to the lowest frequency with K_D ≥ 0 that still settles in time.)
    assert!(fast.natural_frequency > slow.natural_frequency);
    assert!(
        fast.controller.kp() > slow.controller.kp() && fast.controller.kd() > slow.controller.kd(),
        "{:?} {:?}",
        slow.controller,
        fast.controller
    );
}

#[test]
fn contradictory_controller_keys_are_refused_by_name_and_line() {
    let e = with_controller("gains = \"designed\"\nkp = 1300.0\n")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("controller.kp") && e.contains("designs K_P and K_D"),
        "{e}"
    );
    assert!(e.starts_with("designed.toml:"), "{e}");
    let e = with_controller("kd = 10.0\n").unwrap_err().to_string();
    assert!(e.contains("controller.kp") && e.contains("missing"), "{e}");
    let e = with_controller("gains = \"designed\"\ndesign_damping_ratio = 1.0\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("controller.design_damping_ratio"), "{e}");
}

/// `asefin actuator` prints the gains the loops fly and where they come from: the reference
/// fin's designed pair (the pipeline's, to the printed digits), the hand-gain fin's typed pair.
#[test]
fn the_actuator_command_names_the_flown_gains() {
    let first_line = |file: &str| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_asefin"))
            .arg("actuator")
            .arg(fixtures_dir().join(file))
            .output()
            .unwrap();
        assert!(out.status.success(), "{out:?}");
        String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .to_string()
    };
    let kp_of = |line: &str| -> f64 {
        let rest = line.split("kp = ").nth(1).unwrap();
        rest.split(' ').next().unwrap().parse().unwrap()
    };
    let designed = first_line("reference-fin.toml");
    assert!(
        designed.contains("designed on the rigid model"),
        "{designed}"
    );
    let pipeline = Pipeline::from_path(&fixtures_dir().join("reference-fin.toml")).unwrap();
    let kp = pipeline.actuator_parameters().unwrap().controller.kp();
    assert!(
        (kp_of(&designed) / kp - 1.0).abs() < 1e-8,
        "{designed} vs {kp}"
    );
    let typed = first_line("reference-fin-hand-gains.toml");
    assert!(typed.contains("from the model file"), "{typed}");
    assert_eq!(kp_of(&typed), 1300.0);
}

/// A Mach sweep of a model with designed gains flies the gains designed once on the base
/// model at its `[flight]` (docs/theory.md): its margins at Mach 1.5 equal those of the model at
/// Mach 1.5 with those gains typed in as given gains (a second path, through `asefin margins`'
/// own function), and those gains differ from a design at Mach 1.5 itself (what each point
/// used to fly).
#[test]
fn a_mach_sweep_flies_the_base_models_designed_gains() {
    let dir = crate::support::Scratch::new("designed-gains-mach-sweep");
    let study = dir.join("study.toml");
    let model = fixtures_dir().join("reference-fin.toml");
    std::fs::write(
        &study,
        format!(
            "[study]\nmodel = {:?}\nparameter = \"mach\"\nvalues = [1.5]\nanalyses = [\"margins\"]\n",
            model.display().to_string()
        ),
    )
    .unwrap();
    let study = asefin::study::Study::from_path(&study).unwrap();
    let run = study.run(None).unwrap();
    let gains = run.designed_gains.unwrap();
    let base = Pipeline::new(study.model.clone());
    assert_eq!(gains, base.actuator_parameters().unwrap().controller);
    let point = &run.into_points().unwrap()[0];
    let at_mach = |controller: &str| {
        let mut m = with_controller(controller).unwrap();
        m.aero.as_mut().unwrap().mach = 1.5;
        Pipeline::new(m)
    };
    // The fixture's own design spec, at Mach 1.5.
    let spec = "gains = \"designed\"\ndesign_damping_ratio = 0.70\ndesign_settling_time = 0.012\n";
    let redesigned = at_mach(spec).actuator_parameters().unwrap().controller;
    assert!(
        (redesigned.kp() / gains.kp() - 1.0).abs() > 0.01,
        "{redesigned:?} vs {gains:?}"
    );
    let given = format!("kp = {:?}\nkd = {:?}\n", gains.kp(), gains.kd());
    let reports = analyses::loop_margins(&at_mach(&given)).unwrap();
    for (i, r) in reports.iter().enumerate() {
        let m = &r.stability.margins;
        assert_eq!(
            point.gain_margin_db.unwrap()[i],
            m.gain_margin_db,
            "{}",
            r.name
        );
        assert_eq!(
            point.phase_margin_deg.unwrap()[i],
            m.phase_margin_deg,
            "{}",
            r.name
        );
        assert_eq!(
            point.closed_loop_stable.unwrap()[i],
            r.stability.stable,
            "{}",
            r.name
        );
    }
}

/// Half of the servo pair is warned at reading, naming the missing section: the reference fin
/// without its `[actuator]` (the servo loops need its motor), and without its `[controller]`;
/// the whole fin has neither warning.
#[test]
fn a_controller_without_an_actuator_and_the_reverse_are_warned() {
    let text = std::fs::read_to_string(fixtures_dir().join("reference-fin.toml")).unwrap();
    let without = |section: &str| {
        let start = text.find(&format!("\n[{section}]")).unwrap();
        let end = start + 1 + text[start + 1..].find("\n[").unwrap();
        let edited = format!("{}{}", &text[..start], &text[end..]);
        let m = ModelFile::from_toml_str_in(&edited, "half.toml", &fixtures_dir()).unwrap();
        m.warnings().join("\n")
    };
    let servo = |w: &str| w.contains("the servo loops");
    let w = without("actuator");
    assert!(
        w.contains("actuator: missing section (required with [controller]") && servo(&w),
        "{w}"
    );
    let w = without("controller");
    assert!(
        w.contains("controller: missing section (required with [actuator]") && servo(&w),
        "{w}"
    );
    let whole = ModelFile::from_toml_str_in(&text, "whole.toml", &fixtures_dir()).unwrap();
    assert!(
        !whole.warnings().iter().any(|w| servo(w)),
        "{:?}",
        whole.warnings()
    );
}

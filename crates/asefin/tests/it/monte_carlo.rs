//! Monte Carlo studies and sharding on a tiny fin (the reference fin on a 3 × 3 plate mesh,
//! 3 elastic modes, 4 × 6 boxes, 6 reduced frequencies, so a sample takes tens of ms):
//!
//! - determinism: the `asefin` binary run as separate processes, unsharded on 2 and 1 threads
//!   (`RAYON_NUM_THREADS`) and split into 1, 3 and 7 shards then merged, writes byte-identical
//!   outputs (a Monte Carlo study, and a sweep);
//! - statistics with a known answer: the flutter speed is a monotone function V(K) of the
//!   shaft stiffness K ~ N(μ, σ), so its exact p-percentile is V(μ + σ Φ⁻¹(p)) and the exact
//!   probability of V < V(K_q) is q; both computed by single deterministic runs at those
//!   stiffnesses and compared with the Monte Carlo estimates' intervals;
//! - the input errors of the Monte Carlo keys, located in the study file;
//! - the reuse of the doublet-lattice factors gives the same GAF table as computing it afresh.
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp(name: &str) -> crate::support::Scratch {
    crate::support::Scratch::new(&format!("mc-{name}"))
}

/// The tiny fin's model file, written into `dir`.
fn tiny_model(dir: &Path) -> PathBuf {
    let text = crate::support::tiny_reference_fin();
    let path = dir.join("tiny.toml");
    std::fs::write(&path, text).unwrap();
    path
}

const MONTE_CARLO: &str = r#"[study]
model = "tiny.toml"
kind = "monte-carlo"
samples = 15
seed = 42
analyses = ["flutter"]
correlation = [[1.0, 0.3], [0.3, 1.0]]
[study.requirements]
flutter_speed_min = 248.0
[[study.parameters]]
key = "shaft.torsional_stiffness"
distribution = "normal"
mean = 187.7
std = 10.0
[[study.parameters]]
key = "material.density"
distribution = "truncated-normal"
mean = 1600.0
std = 50.0
min = 1500.0
max = 1700.0
"#;

fn asefin(dir: &Path, threads: &str, args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .current_dir(dir)
        .env("RAYON_NUM_THREADS", threads)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "asefin {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Every file of directory `d`, by name.
fn files(d: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

/// The study `study` run whole on 2 and 1 threads, and in 1, 3 and 7 shards merged in reverse
/// order, gives byte-identical output directories.
fn assert_shards_reproduce(dir: &Path, study: &str, expected_files: &[&str]) {
    asefin(dir, "2", &["sweep", study, "--out", "whole"]);
    let whole = files(&dir.join("whole"));
    let names: Vec<&str> = whole.iter().map(|(n, _)| n.as_str()).collect();
    for f in expected_files {
        assert!(names.contains(f), "{f} missing from {names:?}");
    }
    asefin(dir, "1", &["sweep", study, "--out", "one-thread"]);
    assert!(files(&dir.join("one-thread")) == whole, "1 vs 2 threads");
    for n in [1usize, 3, 7] {
        let mut shards = Vec::new();
        for i in 0..n {
            let out = format!("shard-{n}-{i}");
            asefin(
                dir,
                "2",
                &[
                    "sweep",
                    study,
                    "--shard",
                    &format!("{i}/{n}"),
                    "--out",
                    &out,
                ],
            );
            shards.push(out);
        }
        shards.reverse();
        let merged = format!("merged-{n}");
        let mut args = vec!["merge"];
        args.extend(shards.iter().map(String::as_str));
        args.extend(["--out", merged.as_str()]);
        asefin(dir, "2", &args);
        let got = files(&dir.join(&merged));
        for ((a, x), (b, y)) in got.iter().zip(&whole) {
            assert_eq!(a, b);
            assert!(x == y, "{n} shards: {a} differs from the unsharded run");
        }
        assert_eq!(got.len(), whole.len());
    }
}

#[test]
fn monte_carlo_outputs_do_not_depend_on_threads_or_shards() {
    let dir = tmp("determinism");
    tiny_model(&dir);
    std::fs::write(dir.join("mc.toml"), MONTE_CARLO).unwrap();
    assert_shards_reproduce(
        &dir,
        "mc.toml",
        &[
            "study.csv",
            "study.json",
            "summary.json",
            "mc_histogram.svg",
            "mc_cdf.svg",
            "mc_tornado.svg",
            "manifest.json",
        ],
    );
    // A sweep shards the same way.
    std::fs::write(
        dir.join("sweep.toml"),
        "[study]\nmodel = \"tiny.toml\"\nparameter = \"shaft.torsional_stiffness\"\nvalues = [150.0, 187.7, 250.0]\nanalyses = [\"flutter\"]\n",
    )
    .unwrap();
    let sweep_dir = dir.join("sweep");
    std::fs::create_dir_all(&sweep_dir).unwrap();
    std::fs::copy(dir.join("tiny.toml"), sweep_dir.join("tiny.toml")).unwrap();
    std::fs::copy(dir.join("sweep.toml"), sweep_dir.join("sweep.toml")).unwrap();
    assert_shards_reproduce(&sweep_dir, "sweep.toml", &["study.csv", "manifest.json"]);
}

/// Shards of another study, or a missing or repeated slice, are refused (exit 2).
#[test]
fn merge_refuses_foreign_missing_and_duplicate_shards() {
    let dir = tmp("refuse");
    tiny_model(&dir);
    let small = MONTE_CARLO.replace("samples = 15", "samples = 2");
    std::fs::write(dir.join("a.toml"), &small).unwrap();
    std::fs::write(dir.join("b.toml"), small.replace("seed = 42", "seed = 43")).unwrap();
    asefin(
        &dir,
        "2",
        &["sweep", "a.toml", "--shard", "0/2", "--out", "a0"],
    );
    asefin(
        &dir,
        "2",
        &["sweep", "a.toml", "--shard", "1/2", "--out", "a1"],
    );
    asefin(
        &dir,
        "2",
        &["sweep", "b.toml", "--shard", "1/2", "--out", "b1"],
    );
    let merge = |shards: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
            .current_dir(&dir)
            .arg("merge")
            .args(shards)
            .args(["--out", "m"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{shards:?}");
        String::from_utf8(out.stderr).unwrap()
    };
    assert!(merge(&["a0", "b1"]).contains("study file differs"));
    assert!(merge(&["a0"]).contains("shards [1] of 2 are missing"));
    assert!(merge(&["a0", "a1", "a1"]).contains("given twice"));
}

fn study_error(body: &str) -> String {
    let dir = tmp(&format!(
        "err{:x}",
        body.len() * 31 + body.bytes().map(usize::from).sum::<usize>()
    ));
    tiny_model(&dir);
    let path = dir.join("bad.toml");
    std::fs::write(&path, body).unwrap();
    asefin::study::Study::from_path(&path)
        .unwrap_err()
        .to_string()
}

/// The Monte Carlo keys' input errors name the key and its line in the study file.
#[test]
fn bad_monte_carlo_keys_are_located() {
    // (text replaced in the study, its replacement, what the error must say)
    let cases = [
        (
            "std = 10.0",
            "std = 0.0",
            "bad.toml:14:7: study.parameters[0].std: got 0",
        ),
        (
            "max = 1700.0",
            "max = 1400.0",
            "study.parameters[1].max: got 1400 (expected a bound above min",
        ),
        (
            "shaft.torsional_stiffness",
            "shaft.stiffness",
            "study.parameters[0].key: got shaft.stiffness (expected a numeric",
        ),
        (
            "0.3], [0.3",
            "1.0], [1.0",
            "study.correlation: got (matrix) (expected a positive-definite",
        ),
        (
            "samples = 15",
            "samples = 0",
            "bad.toml:4:11: study.samples: got 0",
        ),
        (
            "mean = 187.7\n",
            "",
            "study.parameters[0].mean: missing (expected `mean`",
        ),
        (
            "std = 10.0\n",
            "std = 10.0\nmin = 1.0\n",
            "study.parameters[0].min: got 1 (expected no `min`",
        ),
        (
            "kind = \"monte-carlo\"\n",
            "parameter = \"velocity\"\nvalues = [1.0]\n",
            "study.samples: got (given) (expected `samples` only with kind",
        ),
        (
            "analyses = [\"flutter\"]\n",
            "analyses = [\"flutter\"]\nflutter_velocities = { start = 300.0, stop = 200.0, count = 10 }\n",
            "study.flutter_velocities.stop: got 200 (expected a finite velocity above start",
        ),
    ];
    for (from, to, expected) in cases {
        assert!(MONTE_CARLO.contains(from), "{from}");
        let e = study_error(&MONTE_CARLO.replace(from, to));
        assert!(e.contains(expected), "{from} -> {to}: {e}");
    }
}

/// Structural and actuator keys share the base model's doublet-lattice factors; a planform
/// or `[aero]` key does not.
#[test]
fn only_aerodynamics_preserving_studies_share_the_factors() {
    let dir = tmp("shares");
    tiny_model(&dir);
    let study = |body: &str| {
        std::fs::write(dir.join("s.toml"), body).unwrap();
        asefin::study::Study::from_path(&dir.join("s.toml")).unwrap()
    };
    assert!(study(MONTE_CARLO).shares_aerodynamics());
    let planform = MONTE_CARLO.replace("material.density", "fin.span").replace(
        "mean = 1600.0\nstd = 50.0\nmin = 1500.0\nmax = 1700.0",
        "mean = 0.14\nstd = 0.001\nmin = 0.13\nmax = 0.15",
    );
    assert!(!study(&planform).shares_aerodynamics());
    let sweep = "[study]\nmodel = \"tiny.toml\"\nparameter = \"aero.mach\"\nvalues = [0.5]\nanalyses = [\"flutter\"]\n";
    assert!(!study(sweep).shares_aerodynamics());
}

/// Known answer. With only the shaft stiffness K ~ N(187.7, 10²) random, V(K) is increasing
/// (checked at the four stiffnesses), so ξ_p(V) = V(μ + σ Φ⁻¹(p)) exactly; the requirement
/// V ≥ V(μ + σ Φ⁻¹(0.3)) is violated with probability 0.3 exactly. 60 samples: the
/// estimated percentiles' and probability's 95 % intervals must contain the exact values. This
/// is the end-to-end check of the statistics (intervals and their coverage); with 60 samples it
/// cannot see a sampler whose σ is off by less than about 30 %, so the sampler's own moments
/// (mean, σ, truncated-normal moments, correlation) are checked on 20 000 samples within 4
/// standard errors by asefin-analysis' `montecarlo::tests`.
#[test]
fn percentiles_and_violation_probability_match_the_exact_ones() {
    use asefin_analysis::montecarlo::normal::normal_quantile;
    let dir = tmp("known");
    tiny_model(&dir);
    let (mean, std) = (187.7, 10.0);
    // V(K) by single-point studies (a sweep of the stiffness values themselves).
    let k_at = |p: f64| mean + std * normal_quantile(p);
    let levels = [0.1, 0.3, 0.5, 0.9];
    let values: Vec<String> = levels.iter().map(|&p| format!("{:?}", k_at(p))).collect();
    std::fs::write(
        dir.join("exact.toml"),
        format!(
            "[study]\nmodel = \"tiny.toml\"\nparameter = \"shaft.torsional_stiffness\"\nvalues = [{}]\nanalyses = [\"flutter\"]\n",
            values.join(", ")
        ),
    )
    .unwrap();
    let exact = asefin::study::Study::from_path(&dir.join("exact.toml")).unwrap();
    let v: Vec<f64> = exact
        .run(None)
        .unwrap()
        .into_points()
        .unwrap()
        .iter()
        .map(|p| p.flutter.unwrap().0)
        .collect();
    assert!(v.windows(2).all(|w| w[0] < w[1]), "V(K) increasing: {v:?}");
    let requirement = v[1];
    let mc_text = format!(
        "[study]\nmodel = \"tiny.toml\"\nkind = \"monte-carlo\"\nsamples = 60\nseed = 7\nanalyses = [\"flutter\"]\n[study.requirements]\nflutter_speed_min = {requirement:?}\n[[study.parameters]]\nkey = \"shaft.torsional_stiffness\"\ndistribution = \"normal\"\nmean = {mean:?}\nstd = {std:?}\n"
    );
    std::fs::write(dir.join("mc.toml"), mc_text).unwrap();
    let study = asefin::study::Study::from_path(&dir.join("mc.toml")).unwrap();
    let points = study.run(None).unwrap().into_points().unwrap();
    let summary = asefin::study::mc_summary(&study.section, &points);
    let speed = summary
        .outputs
        .iter()
        .find(|q| q.name == "flutter_velocity")
        .unwrap();
    for (i, &p) in levels.iter().enumerate().filter(|(_, p)| **p != 0.3) {
        let est = speed
            .summary
            .percentiles
            .iter()
            .find(|q| (q.p - p).abs() < 1e-12)
            .unwrap()
            .estimate;
        let (lo, hi) = (est.lower.unwrap(), est.upper.unwrap());
        assert!(
            lo <= v[i] && v[i] <= hi,
            "P{p}: exact {} outside [{lo}, {hi}] (estimate {})",
            v[i],
            est.value
        );
    }
    let r = &summary.requirements[0];
    let (lo, hi) = (r.probability.lower.unwrap(), r.probability.upper.unwrap());
    assert!(
        lo <= 0.3 && 0.3 <= hi,
        "P(violation) = 0.3 outside [{lo}, {hi}]"
    );
    // The stiffness drives the speed: rank correlation 1 for a monotone function.
    assert_eq!(summary.sensitivities[0].spearman, Some(1.0));
}

/// The GAF table from factors built on another model with the same aerodynamics and grid (only
/// the shaft stiffness differs; the factors reduced to the grid, Q = Φᵀ R(k) Φ) equals the one
/// computed afresh to round-off (10⁻¹² of the largest entry of each k); factors of another
/// Mach number are not used (bit for bit the direct table).
#[test]
fn reused_doublet_lattice_factors_give_the_same_table() {
    let dir = tmp("reuse");
    let base = asefin::Pipeline::from_path(&tiny_model(&dir)).unwrap();
    let factors = std::sync::Arc::new(base.dlm_factors().unwrap());
    let grid: Vec<[f64; 2]> = base
        .modal()
        .unwrap()
        .grid_positions()
        .iter()
        .map(|p| [p[0], p[1]])
        .collect();
    assert!(
        factors.has_grid(&grid),
        "the tiny fin's 16 grid points < 24 boxes"
    );
    let stiffer = base
        .model()
        .with_value("shaft.torsional_stiffness", 250.0)
        .unwrap();
    let direct = asefin::Pipeline::new(stiffer.clone());
    let reused = asefin::Pipeline::new(stiffer).with_dlm_factors(std::sync::Arc::clone(&factors));
    let (r, d) = (reused.gaf().unwrap(), direct.gaf().unwrap());
    assert_eq!(r.mode_names, d.mode_names);
    assert_eq!(r.reduced_frequencies, d.reduced_frequencies);
    for (a, b) in r.matrices.iter().zip(&d.matrices) {
        let n = b.nrows();
        let scale = (0..n * n)
            .map(|e| b[(e / n, e % n)].norm())
            .fold(0.0, f64::max);
        for e in 0..n * n {
            let (i, j) = (e / n, e % n);
            assert!((a[(i, j)] - b[(i, j)]).norm() <= 1e-12 * scale, "{i},{j}");
        }
    }
    assert!(reused.gaf().unwrap() != base.gaf().unwrap());
    let other_mach = base.model().with_value("aero.mach", 0.5).unwrap();
    let direct = asefin::Pipeline::new(other_mach.clone());
    let reused = asefin::Pipeline::new(other_mach).with_dlm_factors(factors);
    assert!(reused.gaf().unwrap() == direct.gaf().unwrap());
}

/// Plumbing: the worked example `fixtures/studies/monte-carlo.toml` runs (two of its samples
/// here), every sample with its seven parameters and a flutter speed. The 10 % band around the
/// nominal fin's 253.1 m/s (its calibration target, not a validation) only says the sampled
/// fins stay near the nominal one, as the study's few-per-cent scatters imply.
#[test]
fn the_worked_example_study_runs() {
    let dir = tmp("example");
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let text = std::fs::read_to_string(fixtures.join("studies/monte-carlo.toml")).unwrap();
    let model = fixtures.join("reference-fin-hand-gains.toml");
    let relative = "model = \"../reference-fin-hand-gains.toml\"";
    assert!(text.contains(relative));
    let text = text.replacen("samples = 1000", "samples = 2", 1).replacen(
        relative,
        &format!("model = {:?}", model.display().to_string()),
        1,
    );
    std::fs::write(dir.join("mc.toml"), text).unwrap();
    let study = asefin::study::Study::from_path(&dir.join("mc.toml")).unwrap();
    assert!(study.shares_aerodynamics());
    let points = study.run(None).unwrap().into_points().unwrap();
    for p in &points {
        let v = p.flutter.unwrap().0;
        assert!((v / 253.1 - 1.0).abs() < 0.1, "{v}");
        assert_eq!(p.parameters.len(), 7);
    }
}

/// Second method: on the reference fin (nominal, and with a 15 % softer and stiffer shaft
/// sharing the nominal's doublet-lattice factors) the study's eigenvalues-only first-crossing
/// search gives the tracked root locus' lowest flutter point within the 10⁻³ m/s refinement
/// tolerance (2 × 10⁻³ m/s allowed, both being refined independently) and its frequency within
/// 10⁻⁵, on the benchmark's grid (150–330 m/s, 25 speeds) and on the default grid; the nominal
/// fin flutters at Table 2's 253.11 m/s (calibrated) within 0.5 %.
#[test]
fn first_crossing_equals_the_tracked_locus_on_the_reference_fin() {
    use asefin::analyses::{self, VelocityGrid};
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let base = asefin::Pipeline::from_path(&path).unwrap();
    let factors = std::sync::Arc::new(base.dlm_factors().unwrap());
    for (stiffness, grid) in [
        (187.7094, None),
        (187.7094 * 0.85, Some((150.0, 330.0, 25))),
        (187.7094 * 1.15, Some((150.0, 330.0, 25))),
    ] {
        let model = base
            .model()
            .with_value("shaft.torsional_stiffness", stiffness)
            .unwrap();
        let p = asefin::Pipeline::new(model).with_dlm_factors(std::sync::Arc::clone(&factors));
        let grid = match grid {
            Some((start, stop, count)) => VelocityGrid { start, stop, count },
            None => VelocityGrid::default_for(&p).unwrap(),
        };
        let first = analyses::first_flutter(&p, &grid).unwrap().unwrap();
        let tracked =
            analyses::flutter(&p, asefin_analysis::FlutterMethod::StateSpace, &grid).unwrap();
        let t = tracked
            .report
            .flutter
            .iter()
            .min_by(|a, b| a.velocity.total_cmp(&b.velocity))
            .unwrap();
        eprintln!(
            "K = {stiffness:.4}, {} speeds: first crossing {:.5} m/s {:.5} Hz, tracked {:.5} m/s {:.5} Hz",
            grid.count, first.velocity, first.frequency_hz, t.velocity, t.frequency_hz
        );
        assert!(
            (first.velocity - t.velocity).abs() < 2e-3,
            "K = {stiffness}: {} vs tracked {}",
            first.velocity,
            t.velocity
        );
        assert!(
            (first.frequency_hz / t.frequency_hz - 1.0).abs() < 1e-5,
            "{} vs {} Hz",
            first.frequency_hz,
            t.frequency_hz
        );
        if stiffness == 187.7094 {
            assert!(
                (first.velocity / 253.11 - 1.0).abs() < 5e-3,
                "{}",
                first.velocity
            );
        }
    }
}

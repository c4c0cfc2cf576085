//! `asefin lco` on the reference fin with freeplay in the hinge shaft: the JSON of the issue,
//! describing function against time march, homogeneity in δ, and the refusals of bad
//! `[nonlinearities]` keys. The fin is `fixtures/reference-fin-hand-gains.toml` (the reference
//! fin's structure with the PD placed by hand, crossover on elastic mode 1, 220 m/s nominal),
//! the fin of docs/validation/13-nonlinearities.md §13.
#![allow(clippy::unwrap_used)]

use asefin::lco::{LcoRequest, LcoTopology, lco, lco_loop};
use asefin_sim::MarchOutcome;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// The reference fin plus `[nonlinearities]` with `lines`, written to a scratch directory (kept
/// while the first of the pair lives).
fn model(name: &str, lines: &str) -> (crate::support::Scratch, PathBuf) {
    let dir = crate::support::Scratch::new(&format!("lco-{name}"));
    let text = std::fs::read_to_string(fixtures().join("reference-fin-hand-gains.toml")).unwrap();
    let path = dir.join("fin.toml");
    std::fs::write(&path, format!("{text}\n[nonlinearities]\n{lines}\n")).unwrap();
    (dir, path)
}

fn run(path: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_asefin"))
        .arg("lco")
        .arg(path)
        .args(args)
        .output()
        .unwrap()
}

/// Source: a second method — the time march with event location from a large wind-up
/// (asefin-sim) lands on the stable describing-function branch: the fin-root amplitudes agree
/// within 3 %, twice the error measured (1.4 % at 244 m/s, 0.2 % at 248 m/s); the JSON has exactly the fields
/// of the issue, and `harmonics` (1 by default: the describing function).
#[test]
fn locked_fin_json_and_time_march() {
    let (_dir, path) = model(
        "json",
        "freeplay_deg = 0.1\ntime_step = 1e-4\nmarch_duration = 1.0",
    );
    let out = run(
        &path,
        &[
            "--v-min",
            "244",
            "--v-max",
            "248",
            "--points",
            "2",
            "--march-points",
            "2",
            "--json",
        ],
    );
    let v = crate::support::success_json(&out);
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        [
            "branches",
            "freeplay_deg",
            "harmonics",
            "time_march",
            "topology",
            "verdict"
        ]
    );
    assert_eq!(v["topology"], "locked");
    assert_eq!(v["harmonics"], 1);
    assert!((v["freeplay_deg"].as_f64().unwrap() - 0.1).abs() < 1e-12);
    let b = v["branches"].as_array().unwrap();
    let m = v["time_march"].as_array().unwrap();
    let keys = |row: &serde_json::Value| -> Vec<String> {
        row.as_object().unwrap().keys().cloned().collect()
    };
    assert_eq!(
        keys(&b[0]),
        ["amplitude_deg", "frequency_hz", "stable", "velocity"]
    );
    assert_eq!(
        keys(&m[0]),
        [
            "amplitude_deg",
            "duration",
            "frequency_hz",
            "initial_twist_deg",
            "outcome",
            "sustained",
            "velocity"
        ]
    );
    for u in [244.0, 248.0] {
        let df = b
            .iter()
            .find(|p| p["velocity"].as_f64() == Some(u) && p["stable"] == true)
            .unwrap();
        // Large start: the second march entry at that velocity.
        let tm = m
            .iter()
            .filter(|p| p["velocity"].as_f64() == Some(u))
            .nth(1)
            .unwrap();
        assert_eq!(tm["sustained"], true);
        assert_eq!(tm["outcome"], "sustained");
        let (a, t) = (
            df["amplitude_deg"].as_f64().unwrap(),
            tm["amplitude_deg"].as_f64().unwrap(),
        );
        assert!((a / t - 1.0).abs() < 0.03, "U {u}: DF {a} vs march {t}");
        let (fa, ft) = (
            df["frequency_hz"].as_f64().unwrap(),
            tm["frequency_hz"].as_f64().unwrap(),
        );
        assert!(
            (fa / ft - 1.0).abs() < 0.05,
            "U {u}: DF {fa} Hz vs march {ft} Hz"
        );
    }
}

/// Source: homogeneity (zero preload, linear aerodynamics): the describing-function amplitude
/// over δ does not depend on δ (0.05°, 0.1°, 0.25°), in AEM1.
#[test]
fn amplitude_over_gap_is_independent_of_the_gap() {
    let mut ratios = Vec::new();
    for d in [0.05, 0.1, 0.25] {
        let (_dir, path) = model(&format!("h{d}"), &format!("freeplay_deg = {d}"));
        let pipeline = asefin::Pipeline::from_path(&path).unwrap();
        let req = LcoRequest {
            topology: LcoTopology::Aem1,
            v_min: 240.0,
            v_max: 246.0,
            points: 2,
            march_points: 0,
            power_limited: false,
            harmonics: 1,
        };
        let r = lco(&pipeline, &req).unwrap();
        let stable: Vec<f64> = r
            .branches
            .iter()
            .filter(|b| b.stable)
            .map(|b| b.amplitude_deg / d)
            .collect();
        assert_eq!(stable.len(), 2);
        ratios.push(stable);
    }
    for r in &ratios[1..] {
        for (a, b) in r.iter().zip(&ratios[0]) {
            assert!((a / b - 1.0).abs() < 1e-6, "{ratios:?}");
        }
    }
}

/// Bad input: negative freeplay, preload larger than the gap, Coulomb friction without a
/// viscous part, a zero time step — one line each, exit 2, naming the key.
#[test]
fn bad_nonlinearities_are_refused() {
    let cases = [
        ("neg", "freeplay_deg = -0.1", "nonlinearities.freeplay_deg"),
        (
            "preload",
            "freeplay_deg = 0.1\npreload_deg = 0.2",
            "nonlinearities.preload_deg",
        ),
        (
            "step",
            "freeplay_deg = 0.1\ntime_step = 0.0",
            "nonlinearities.time_step",
        ),
    ];
    for (name, lines, key) in cases {
        let out = run(&model(name, lines).1, &["--v-min", "100", "--v-max", "200"]);
        let err = crate::support::one_line_error(&out, 2);
        assert!(err.contains(key), "{err}");
    }
    // Friction with no viscous part: the reference fin with viscous_damping = 0.
    let (_dir, path) = model("visc", "coulomb_friction = 0.01");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("viscous_damping = 1.0e-5", "viscous_damping = 0.0");
    std::fs::write(&path, text).unwrap();
    let out = run(&path, &["--v-min", "100", "--v-max", "200"]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("coulomb_friction") && err.contains("viscous"),
        "{err}"
    );
    // A current loop of finite bandwidth is not modelled with freeplay: refused by its key.
    let (_dir, path) = model("loop", "freeplay_deg = 0.1");
    let text = std::fs::read_to_string(&path).unwrap().replace(
        "current_limit = 10.0",
        "current_loop_bandwidth_hz = 500.0\ncurrent_limit = 10.0",
    );
    std::fs::write(&path, text).unwrap();
    let out = run(
        &path,
        &[
            "--topology",
            "aem1",
            "--v-min",
            "100",
            "--v-max",
            "200",
            "--power-limited",
        ],
    );
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(!out.status.success(), "{err}");
    assert!(err.contains("current_loop_bandwidth_hz"), "{err}");
    // No harmonics.
    let out = run(
        &model("harm", "freeplay_deg = 0.1").1,
        &["--v-min", "100", "--v-max", "200", "--harmonics", "0"],
    );
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--harmonics"), "{err}");
}

/// Source: statics of a rigid plate on the shaft springs — a torque pair T across the
/// shaft winds it up by T/k₀ and leaves the transmission output unloaded (an internal pair):
/// the DC gains of the shaft-torque input of the aeroelastic state space (near-vacuum flight).
#[test]
fn shaft_torque_input_statics() {
    let text = std::fs::read_to_string(fixtures().join("reference-fin-hand-gains.toml"))
        .unwrap()
        .replace("density = 1600.0", "density = 1600.0\nrigid = true")
        .replace("count = 5 ", "count = 3 ");
    assert!(text.contains("rigid = true") && text.contains("count = 3 "));
    let dir = crate::support::Scratch::new("lco-rigid");
    let path = dir.join("fin.toml");
    std::fs::write(&path, text).unwrap();
    let pipeline = asefin::Pipeline::from_path(&path).unwrap();
    let flight = asefin::core::flight::FlightCondition::new(1e-9, 1.0).unwrap();
    let ss = pipeline
        .aeroelastic_model()
        .unwrap()
        .state_space_with_shaft_torque(&flight)
        .unwrap();
    let k0 = pipeline.model().shaft.as_ref().unwrap().torsional_stiffness;
    let dc = asefin_statespace::dc_gain(&ss).unwrap();
    let (i, r, h) = (
        ss.input_index("shaft_torque").unwrap(),
        ss.output_index("shaft_twist").unwrap(),
        ss.output_index("hinge_moment").unwrap(),
    );
    assert!((dc[(r, i)] * k0 - 1.0).abs() < 1e-6, "{}", dc[(r, i)] * k0);
    assert!(dc[(h, i)].abs() < 1e-9, "{}", dc[(h, i)]);
}

/// Source: a motor that never breaks away (F_s far above any torque) holds the transmission
/// output still, so AEM1's limit cycle is the actuator-locked one: the time-march fin-root
/// amplitudes (large wind-up, 244 m/s) agree within 1 % — the stick state of the friction
/// element holds the motor exactly.
#[test]
fn stuck_motor_gives_the_locked_limit_cycle() {
    let amplitude = |topology: LcoTopology, lines: &str| {
        let (_dir, path) = model(&format!("stuck{topology:?}"), lines);
        let pipeline = asefin::Pipeline::from_path(&path).unwrap();
        let req = LcoRequest {
            topology,
            v_min: 243.0,
            v_max: 244.0,
            points: 2,
            march_points: 1,
            power_limited: false,
            harmonics: 1,
        };
        let r = lco(&pipeline, &req).unwrap();
        let m = &r.time_march[1];
        assert!(m.sustained, "{m:?}");
        m.amplitude_deg.unwrap()
    };
    let base = "freeplay_deg = 0.1\ntime_step = 1e-4\nmarch_duration = 1.0";
    let locked = amplitude(LcoTopology::Locked, base);
    let stuck = amplitude(
        LcoTopology::Aem1,
        &format!("{base}\ncoulomb_friction = 1000.0"),
    );
    assert!(
        (stuck / locked - 1.0).abs() < 0.01,
        "stuck {stuck} vs locked {locked}"
    );
}

/// Source: the eigenvalues of the linear loops (a second method to the harmonic balance's
/// branch stability). AEM2 on the reference fin is unstable as a servo loop — at 1 m/s already
/// (the ~100 Hz root, Re λ ≈ +131 1/s) and at every velocity of the AEM runs — and its
/// equivalent-stiffness loop A + B_w (k₀ − N) C_r is unstable for every N/k₀ from 0.1 to 1.
/// Only near the gap (N = 0 at 200–230 m/s, N/k₀ = 0.01 at 230–236 m/s) is it stable: the gap
/// decouples the fin from the unstable servo, so small motions in the gap decay and the
/// describing-function branch between is the (unstable) edge of that basin. No
/// describing-function freeplay limit cycle of AEM2 is stable: only a stabilizing
/// nonlinearity (the power limits) can bound the larger motion. AEM1 at 220 m/s is stable
/// for every N.
#[test]
fn aem2_has_no_stable_freeplay_limit_cycle() {
    use asefin_analysis::describing::{FreeplayChannels, closed_matrix};
    use asefin_statespace::{SHAFT_TORQUE, SHAFT_TWIST};
    let (_dir, path) = model("aem2", "freeplay_deg = 0.1");
    let pipeline = asefin::Pipeline::from_path(&path).unwrap();
    let k0 = pipeline.model().shaft.as_ref().unwrap().torsional_stiffness;
    let schedule =
        asefin_analysis::FlightSchedule::fixed_at_altitude(0.0, pipeline.mach().unwrap()).unwrap();
    let abscissa = |topology: LcoTopology, u: f64, n: f64| {
        let sys = lco_loop(&pipeline, topology, &schedule.at_velocity(u).unwrap()).unwrap();
        let ch = FreeplayChannels {
            torque_input: sys.input_index(SHAFT_TORQUE).unwrap(),
            twist_output: sys.output_index(SHAFT_TWIST).unwrap(),
            system: &sys,
            freeplay: asefin_sim::Freeplay {
                half_gap: 0.0,
                preload: 0.0,
                contact_stiffness: k0,
                nominal_stiffness: k0,
            },
        };
        let a = closed_matrix(&ch, k0 * (1.0 - n));
        asefin_analysis::spectral_abscissa(a.as_ref()).unwrap()
    };
    assert!(abscissa(LcoTopology::Aem2, 1.0, 1.0) > 100.0);
    for u in [220.0, 236.0, 252.0] {
        for n in [0.1, 0.3, 0.5, 0.8, 1.0] {
            assert!(abscissa(LcoTopology::Aem2, u, n) > 0.0, "{u} m/s, N/k0 {n}");
        }
    }
    assert!(abscissa(LcoTopology::Aem2, 220.0, 0.0) < 0.0);
    for n in [0.0, 0.01, 0.1, 0.3, 0.5, 0.8, 1.0] {
        assert!(abscissa(LcoTopology::Aem1, 220.0, n) < 0.0, "AEM1 N/k0 {n}");
    }
    let r = lco(
        &pipeline,
        &LcoRequest {
            topology: LcoTopology::Aem2,
            v_min: 220.0,
            v_max: 252.0,
            points: 5,
            march_points: 0,
            power_limited: false,
            harmonics: 1,
        },
    )
    .unwrap();
    assert!(r.unstable_at_v_min);
    assert!(r.branches.iter().all(|b| !b.stable), "{:?}", r.branches);
}

/// Source: a second method — the locked fin's time march (δ = 0.1°, 1 s per speed, h = 1e-4 s)
/// followed down in speed by continuation (each march starts from the last state of the one
/// above) until the cycle is lost, against the describing function. On the reference fin the
/// onsets agree within 3.5 %, about twice the error measured (the march's cycle is last found at 234.75 m/s and lost
/// at 234.5 m/s; describing function 231.1 m/s, −1.6 %); the amplitude agrees within 5 % from 242 m/s up (measured 3.0 % at
/// 242 m/s, 0.2 % at 248 m/s) but not near the onset (+45 % at 236 m/s: the describing
/// function's cycle near its turning point is larger than the march's, docs/validation/13-nonlinearities.md §13).
#[test]
fn reference_fin_onset_by_continuation() {
    use asefin_analysis::describing::{
        FreeplayChannels, HarmonicBalanceOptions, freeplay_harmonic_balance,
    };
    use asefin_sim::{
        Command, Freeplay, LimitCycleOptions, NonlinearLoop, NonlinearSignals, SimOptions, Trend,
        detect_limit_cycle, simulate_nonlinear,
    };
    use asefin_statespace::{FIN_ROOT_ANGLE, SHAFT_TORQUE, SHAFT_TWIST};
    let (_dir, path) = model("onset", "freeplay_deg = 0.1");
    let pipeline = asefin::Pipeline::from_path(&path).unwrap();
    let k0 = pipeline.model().shaft.as_ref().unwrap().torsional_stiffness;
    let delta = 0.1f64.to_radians();
    let fp = Freeplay {
        half_gap: delta,
        preload: 0.0,
        contact_stiffness: k0,
        nominal_stiffness: k0,
    };
    let schedule =
        asefin_analysis::FlightSchedule::fixed_at_altitude(0.0, pipeline.mach().unwrap()).unwrap();
    let system = |u: f64| {
        lco_loop(
            &pipeline,
            LcoTopology::Locked,
            &schedule.at_velocity(u).unwrap(),
        )
        .unwrap()
    };
    // The describing function's turning point: the lowest speed with a stable solution.
    let has_stable = |u: f64| {
        let sys = system(u);
        let ch = FreeplayChannels {
            torque_input: sys.input_index(SHAFT_TORQUE).unwrap(),
            twist_output: sys.output_index(SHAFT_TWIST).unwrap(),
            system: &sys,
            freeplay: fp,
        };
        freeplay_harmonic_balance(&ch, &HarmonicBalanceOptions::default())
            .unwrap()
            .iter()
            .any(|s| s.stable)
    };
    let (mut lo, mut hi) = (225.0, 236.0);
    assert!(!has_stable(lo) && has_stable(hi));
    for _ in 0..12 {
        let mid = 0.5 * (lo + hi);
        if has_stable(mid) { hi = mid } else { lo = mid }
    }
    let df_onset = 0.5 * (lo + hi);
    // The march's branch by continuation, from a 10δ static wind-up at 248 m/s.
    let mut x0: Option<Vec<f64>> = None;
    let mut marched = Vec::new();
    for u in [
        248.0, 244.0, 242.0, 240.0, 238.0, 236.0, 235.0, 234.75, 234.5, 234.25,
    ] {
        let sys = system(u);
        let n = sys.nstates();
        let x = x0.clone().unwrap_or_else(|| {
            let wi = sys.input_index(SHAFT_TORQUE).unwrap();
            let ro = sys.output_index(SHAFT_TWIST).unwrap();
            let mut x = asefin_core::Mat::from_fn(n, 1, |i, _| -sys.b[(i, wi)]);
            asefin_core::linalg::Lu::factor(sys.a.as_ref(), "locked loop")
                .unwrap()
                .solve_in_place(x.as_mut());
            let r: f64 = (0..n).map(|j| sys.c[(ro, j)] * x[(j, 0)]).sum();
            (0..n).map(|i| x[(i, 0)] * 10.0 * delta / r).collect()
        });
        let names = sys.state_names.clone();
        let signals = NonlinearSignals {
            command: None,
            freeplay_torque: SHAFT_TORQUE.into(),
            freeplay_twist: SHAFT_TWIST.into(),
            ..Default::default()
        };
        let lp = NonlinearLoop::new(sys, &signals, Some(fp), None).unwrap();
        let options = SimOptions {
            record_states: true,
            ..SimOptions::new(1.0, 1e-4)
        };
        let cmd = Command::Step {
            amplitude: 0.0,
            start_time: 0.0,
        };
        let sim = simulate_nonlinear(&lp, &cmd, Some(&x), &options).unwrap();
        let root = sim.history.signal(FIN_ROOT_ANGLE).unwrap();
        let opts = LimitCycleOptions {
            min_amplitude: 1e-3 * delta,
            ..Default::default()
        };
        match detect_limit_cycle(&sim.history.time, root, &opts) {
            Some(lc) if lc.trend == Trend::Sustained => {
                marched.push((u, lc.amplitude_deg));
                x0 = Some(
                    names
                        .iter()
                        .map(|s| {
                            *sim.history
                                .signal(&format!("state:{s}"))
                                .unwrap()
                                .last()
                                .unwrap()
                        })
                        .collect(),
                );
            }
            _ => break,
        }
    }
    let march_onset = marched.last().unwrap().0;
    assert!(march_onset < 236.0 && march_onset > 234.0, "{marched:?}");
    assert!(
        (df_onset / march_onset - 1.0).abs() < 0.035,
        "{df_onset} vs {march_onset}"
    );
    let r = lco(
        &pipeline,
        &LcoRequest {
            topology: LcoTopology::Locked,
            v_min: 236.0,
            v_max: 248.0,
            points: 7,
            march_points: 0,
            power_limited: false,
            harmonics: 1,
        },
    )
    .unwrap();
    let df = |u: f64| {
        r.branches
            .iter()
            .find(|b| b.stable && (b.velocity - u).abs() < 1e-9)
            .unwrap()
            .amplitude_deg
    };
    for &(u, a) in &marched {
        if u >= 242.0 {
            assert!(
                (df(u) / a - 1.0).abs() < 0.05,
                "{u}: DF {} vs march {a}",
                df(u)
            );
        }
    }
    let near = marched.iter().find(|m| m.0 == 236.0).unwrap().1;
    assert!(df(236.0) / near > 1.3, "{} vs {near}", df(236.0));
    eprintln!(
        "onset: describing function {df_onset:.2} m/s, march {march_onset:.2} m/s; {marched:?}"
    );
    // The multi-harmonic balance (N = 5) against the same marches: the fold against the
    // march's last cycle (measured 234.79 against 234.75 m/s: the march's last cycle lies a
    // hair below the fold, a slow passage past it in 1 s), the amplitude of the stable cycle
    // (Floquet-checked) at every marched speed above the fold.
    let hb = |v_min: f64, v_max: f64, points: usize| {
        lco(
            &pipeline,
            &LcoRequest {
                topology: LcoTopology::Locked,
                v_min,
                v_max,
                points,
                march_points: 0,
                power_limited: false,
                harmonics: 5,
            },
        )
        .unwrap()
    };
    let (near, far) = (hb(234.75, 235.0, 2), hb(236.0, 248.0, 7));
    assert_eq!(near.harmonics, 5);
    let fold = near.fold_velocity.unwrap();
    let mut worst: f64 = 0.0;
    for &(u, a) in marched.iter().filter(|(u, _)| *u > fold) {
        let b = near
            .branches
            .iter()
            .chain(&far.branches)
            .filter(|b| b.stable && (b.velocity - u).abs() < 1e-9)
            .map(|b| b.amplitude_deg)
            .collect::<Vec<_>>();
        assert_eq!(b.len(), 1, "{u}: {b:?}");
        worst = worst.max((b[0] / a - 1.0).abs());
    }
    eprintln!(
        "harmonic balance N = 5: fold {fold:.2} m/s (march last cycle {march_onset} m/s), \
         amplitude worst {:.2} % over {marched:?}",
        100.0 * worst
    );
    assert!((fold / march_onset - 1.0).abs() < 0.005, "{fold}");
    // Measured 0.31 %: twice that.
    assert!(worst < 0.007, "{worst}");
}

/// Source: the power-limited drive in the same march as the freeplay (asefin-sim's
/// `NonlinearLoop::with_power_limits`, checked there against the power-limited simulation to
/// 1e-9): AEM2 with δ = 0.1° at 220 m/s, whose linear-drive marches grow without bound,
/// settles on one sustained cycle from both wind-ups (measured 0.312° and 0.313° at 72.7 Hz,
/// held by the power limits; without freeplay the paper's step run gives 0.174° at 96.7 Hz).
#[test]
fn power_limits_bound_the_aem2_freeplay_march() {
    let (_dir, path) = model(
        "aem2lim",
        "freeplay_deg = 0.1\ntime_step = 1e-4\nmarch_duration = 0.6",
    );
    let pipeline = asefin::Pipeline::from_path(&path).unwrap();
    let request = |power_limited: bool| LcoRequest {
        topology: LcoTopology::Aem2,
        v_min: 220.0,
        v_max: 221.0,
        points: 2,
        march_points: 1,
        power_limited,
        harmonics: 1,
    };
    let mut short = request(false);
    short.v_max = 220.0 + 1e-9;
    let limited = lco(
        &pipeline,
        &LcoRequest {
            v_max: 220.0 + 1e-9,
            ..request(true)
        },
    )
    .unwrap();
    let [small, large] = [&limited.time_march[0], &limited.time_march[1]];
    assert!(small.sustained && large.sustained, "{small:?} {large:?}");
    let (a_small, a_large) = (small.amplitude_deg.unwrap(), large.amplitude_deg.unwrap());
    assert!((a_small / a_large - 1.0).abs() < 0.01);
    // Regression lock: the measured 0.312° within 3 %. Backed by the honest checks of the same
    // march: its power-limited drive is the power-limited simulation to 1e-9 (asefin-sim's
    // `drive_alone_is_the_power_limited_simulation`), and the two wind-ups above reach the
    // same cycle within 1 %.
    assert!((a_small / 0.312 - 1.0).abs() < 0.03, "{a_small}");
    assert!((small.frequency_hz / large.frequency_hz - 1.0).abs() < 0.01);
    let linear = lco(&pipeline, &short).unwrap();
    assert!(
        linear
            .time_march
            .iter()
            .all(|m| m.outcome == MarchOutcome::Diverged && m.amplitude_deg.is_none()),
        "{:?}",
        linear.time_march
    );
}

/// A user's rigid canard on spindle springs (tests/data/journeys/rigid-canard.toml: modes 3.1
/// and 7.6 Hz, 0.1° freeplay in the pitch spring, Mach 2 piston theory, linear flutter at
/// 84.3 m/s; Ackeret's Mach factor, the default), marched with the default settings (`march_duration = 1` s).
fn rigid_canard() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/journeys/rigid-canard.toml")
}

/// Source: a second method, the describing function (asefin-analysis' harmonic balance on the
/// linear loop; the march is asefin-sim's event-located integration: they share only the
/// linear state space). Its cycles are at 4.9–5.5 Hz, so a 1 s march holds 2.5 of them in the
/// half it reads: the old reading of that record was "amplitude 0, not sustained". Each march
/// is now lengthened until it decides: sustained, on the describing function's amplitude
/// within 5 % (the first-harmonic model-form error; measured +2.3 %, +1.5 %, +0.7 % at 60, 70
/// and 80 m/s) and its frequency within 0.3 %, from both wind-ups.
#[test]
fn a_slow_freeplay_cycle_is_marched_until_it_is_counted() {
    let pipeline = asefin::Pipeline::from_path(&rigid_canard()).unwrap();
    let r = lco(
        &pipeline,
        &LcoRequest {
            topology: LcoTopology::Locked,
            v_min: 60.0,
            v_max: 80.0,
            points: 5,
            march_points: 3,
            power_limited: false,
            harmonics: 1,
        },
    )
    .unwrap();
    assert_eq!(r.time_march.len(), 6);
    for m in &r.time_march {
        let df = r
            .branches
            .iter()
            .find(|b| b.stable && (b.velocity - m.velocity).abs() < 1e-9)
            .unwrap();
        assert_eq!(m.outcome, MarchOutcome::Sustained, "{m:?}");
        assert!(m.sustained);
        assert!(m.duration > 2.0, "{m:?}");
        let a = m.amplitude_deg.unwrap();
        assert!(
            (a / df.amplitude_deg - 1.0).abs() < 0.05,
            "U {}: march {a} vs describing function {}",
            m.velocity,
            df.amplitude_deg
        );
        // Frequency: measured within 0.15 % (4.940 against 4.947 Hz at 60 m/s).
        assert!(
            (m.frequency_hz / df.frequency_hz - 1.0).abs() < 3e-3,
            "{m:?} {df:?}"
        );
    }
    assert!(
        r.verdict
            .starts_with("describing function: stable limit cycles from 60.00 to 80.00 m/s")
    );
    assert!(
        r.verdict.ends_with("time marches: 6 sustained"),
        "{}",
        r.verdict
    );
}

/// Source: the linear loop's own stability (the describing function has no cycle at 10 m/s,
/// and 120 m/s is past linear flutter at 84.3 m/s, where a gap cannot bound the motion): a
/// march that decays and one that diverges say so in the JSON (`outcome`, amplitude 0 and
/// `null`), in the table (the words, no number for the divergence, a verdict line), in the
/// CSV and in the plot (their own legend entries; the amplitude axis not stretched by the
/// divergence).
#[test]
fn decayed_and_diverged_marches_are_labelled_in_json_table_csv_and_plot() {
    let path = rigid_canard();
    let dir = crate::support::Scratch::new("lco-outcomes");
    let range = [
        "--v-min",
        "10",
        "--v-max",
        "120",
        "--points",
        "2",
        "--march-points",
        "2",
    ];
    let json = run(&path, &[&range[..], &["--json"]].concat());
    assert!(
        json.status.success(),
        "{}",
        String::from_utf8_lossy(&json.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    let marches = v["time_march"].as_array().unwrap();
    let outcomes: Vec<&str> = marches
        .iter()
        .map(|m| m["outcome"].as_str().unwrap())
        .collect();
    assert_eq!(outcomes, ["decayed", "decayed", "diverged", "diverged"]);
    assert_eq!(marches[0]["amplitude_deg"], 0.0);
    assert!(marches[2]["amplitude_deg"].is_null());
    assert!(
        marches[2]["reason"]
            .as_str()
            .unwrap()
            .contains("passed 90.0 deg")
    );
    assert_eq!(marches[0]["sustained"], false);
    assert!(
        v["verdict"]
            .as_str()
            .unwrap()
            .contains("2 decayed, 2 diverged")
    );
    let table = run(
        &path,
        &[&range[..], &["--out", dir.to_str().unwrap()]].concat(),
    );
    assert!(
        table.status.success(),
        "{}",
        String::from_utf8_lossy(&table.stderr)
    );
    let text = String::from_utf8(table.stdout).unwrap();
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.contains("decayed") || l.contains("diverged"))
        .collect();
    assert!(
        rows.iter()
            .filter(|l| l.contains(" diverged "))
            .all(|l| !l.contains("e3") && l.contains(" - ")),
        "{text}"
    );
    assert!(
        text.lines().last().unwrap().starts_with(
            "verdict: describing function: no stable limit cycle below linear flutter (84.31 m/s)"
        ),
        "{text}"
    );
    let csv = std::fs::read_to_string(dir.join("lco.csv")).unwrap();
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with(",outcome,march_duration")
    );
    assert!(csv.contains(",false,diverged,"), "{csv}");
    let svg = std::fs::read_to_string(dir.join("lco.svg")).unwrap();
    assert!(svg.contains("time march, decayed (2)"), "{svg}");
    assert!(svg.contains("time march, diverged, drawn at the top edge (2)"));
    assert!(svg.contains("U / U_flutter (linear loop)"));
    // The amplitude axis spans 0 to about one gap (the decayed marches at 0, the axis floor
    // at 1 δ), not the diverged march's 1e30.
    assert!(
        !svg.contains("e30") && !svg.contains("e+"),
        "an absurd tick"
    );
}

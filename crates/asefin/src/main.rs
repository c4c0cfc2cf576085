//! The `asefin` command line: thin argument parsing over the [`asefin`] facade.
//!
//! Every command reads a model file (TOML, see `asefin::model`), prints a table (or JSON with
//! `--json`) and, with `--out DIR`, writes files (JSON, CSV, SVG plots) into DIR.

use asefin::Pipeline;
use asefin::analyses::{self, VelocityGrid};
use asefin::report::ModesReport;
use asefin_actuator::topology::Topology;
use asefin_analysis::FlutterMethod;
use clap::{Parser, Subcommand, ValueEnum};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "asefin",
    version,
    about = "Aeroservoelastic model of a missile control fin"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Output options shared by the commands.
#[derive(clap::Args, Clone)]
struct Output {
    /// Print JSON on stdout instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write files (JSON, CSV, SVG plots) into this directory.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum Method {
    /// Root locus of the Karpel state space (on the RFA).
    StateSpace,
    /// p-k method on the GAF table (independent of the RFA).
    Pk,
}

#[derive(Clone, Copy, ValueEnum)]
enum TopologyArg {
    /// Rigid fin with steady aerodynamics (the PD design model).
    Rigid,
    /// Aeroelastic fin, transmission output fed back.
    Aem1,
    /// Aeroelastic fin, fin-root angle fed back.
    Aem2,
}

impl TopologyArg {
    fn topology(self) -> Topology {
        match self {
            TopologyArg::Rigid => Topology::Rigid,
            TopologyArg::Aem1 => Topology::Aem1,
            TopologyArg::Aem2 => Topology::Aem2,
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum LoopArg {
    /// Forward path of the rigid-fin loop.
    Fwtf1,
    /// Forward path of AEM1.
    Fwtf2,
    /// Forward path of AEM2.
    Fwtf3,
}

impl LoopArg {
    fn topology(self) -> Topology {
        match self {
            LoopArg::Fwtf1 => Topology::Rigid,
            LoopArg::Fwtf2 => Topology::Aem1,
            LoopArg::Fwtf3 => Topology::Aem2,
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Read and check a model file; print its sections as JSON.
    Check {
        /// The model file (TOML).
        model: PathBuf,
    },
    /// Natural frequencies, modal masses and hinge inertia of the fin.
    Modes {
        /// The model file (TOML).
        model: PathBuf,
        #[command(flatten)]
        output: Output,
    },
    /// Rigid plunge/pitch lift and hinge-moment coefficients per reduced frequency (DLM).
    Aero {
        /// The model file (TOML).
        model: PathBuf,
        #[command(flatten)]
        output: Output,
    },
    /// The generalized aerodynamic force table Q(M, k) of all modes.
    Gaf {
        /// The model file (TOML).
        model: PathBuf,
        #[command(flatten)]
        output: Output,
    },
    /// Rational function approximation of the GAF table (Roger or minimum-state).
    Rfa {
        /// The model file (TOML).
        model: PathBuf,
        #[command(flatten)]
        output: Output,
    },
    /// Flutter of the hinge-held fin against velocity at the GAF Mach number.
    Flutter {
        /// The model file (TOML).
        model: PathBuf,
        /// Method.
        #[arg(long, value_enum, default_value = "state-space")]
        method: Method,
        /// Lowest velocity [m/s].
        #[arg(long)]
        v_min: Option<f64>,
        /// Highest velocity [m/s].
        #[arg(long)]
        v_max: Option<f64>,
        /// Number of velocities of the grid (crossings are refined to 0.01 m/s).
        #[arg(long)]
        points: Option<usize>,
        /// Also iterate the matched point at the [flight] altitude: GAF and RFA recomputed at
        /// M = U_f/a until the Mach number changes by less than 1e-3.
        #[arg(long)]
        matched: bool,
        #[command(flatten)]
        output: Output,
    },
    /// Table 1 requirement checks of the actuator (and, with --design, PD gains designed on
    /// the rigid model).
    Actuator {
        /// The model file (TOML).
        model: PathBuf,
        /// Design K_P, K_D on the rigid-fin model for Table 1.
        #[arg(long)]
        design: bool,
        #[command(flatten)]
        output: Output,
    },
    /// Forward-path frequency response (Bode) of FWTF1 (rigid), FWTF2 (AEM1) or FWTF3 (AEM2).
    Bode {
        /// The model file (TOML).
        model: PathBuf,
        /// The loop (default: all three).
        #[arg(long = "loop", value_enum)]
        loop_: Option<LoopArg>,
        #[command(flatten)]
        output: Output,
    },
    /// Gain/phase margins, Nyquist count and closed-loop eigenvalue verdict of the three loops.
    Margins {
        /// The model file (TOML).
        model: PathBuf,
        #[command(flatten)]
        output: Output,
    },
    /// Step response of a topology, linear or with the voltage/current limits.
    Step {
        /// The model file (TOML).
        model: PathBuf,
        /// Topology.
        #[arg(long, value_enum, default_value = "aem1")]
        topology: TopologyArg,
        /// Command amplitude \[deg\].
        #[arg(long, default_value_t = 1.0)]
        amplitude_deg: f64,
        /// Linear simulation (no power limits).
        #[arg(long)]
        linear: bool,
        /// Duration \[s\].
        #[arg(long, default_value_t = 0.3)]
        duration: f64,
        /// Output sample interval \[s\].
        #[arg(long, default_value_t = 1.0e-4)]
        sample: f64,
        #[command(flatten)]
        output: Output,
    },
    /// Run a study (TOML): sweep one quantity in parallel, analyses per point.
    Sweep {
        /// The study file (TOML).
        study: PathBuf,
        #[command(flatten)]
        output: Output,
    },
}

type CliResult = Result<(), String>;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Check { model } => check(&model),
        Command::Modes { model, output } => modes(&model, &output),
        Command::Aero { model, output } => aero(&model, &output),
        Command::Gaf { model, output } => gaf(&model, &output),
        Command::Rfa { model, output } => rfa(&model, &output),
        Command::Flutter {
            model,
            method,
            v_min,
            v_max,
            points,
            matched,
            output,
        } => flutter(&model, method, (v_min, v_max, points), matched, &output),
        Command::Actuator {
            model,
            design,
            output,
        } => actuator(&model, design, &output),
        Command::Bode {
            model,
            loop_,
            output,
        } => bode(&model, loop_, &output),
        Command::Margins { model, output } => margins(&model, &output),
        Command::Sweep { study, output } => sweep(&study, &output),
        Command::Step {
            model,
            topology,
            amplitude_deg,
            linear,
            duration,
            sample,
            output,
        } => step(
            &model,
            topology.topology(),
            amplitude_deg,
            !linear,
            (duration, sample),
            &output,
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

fn print_json(value: &impl serde::Serialize) -> CliResult {
    println!("{}", serde_json::to_string_pretty(value).map_err(err)?);
    Ok(())
}

fn out_dir(output: &Output) -> Result<Option<&Path>, String> {
    if let Some(dir) = &output.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    Ok(output.out.as_deref())
}

fn write_file(path: &Path, text: &str) -> CliResult {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn check(model: &Path) -> CliResult {
    let m = asefin::model::ModelFile::from_path(model).map_err(err)?;
    print_json(&m)
}

fn modes(model: &Path, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let modal = pipeline.modal().map_err(err)?;
    let report = ModesReport::new(modal);
    if let Some(dir) = out_dir(output)? {
        write_file(
            &dir.join("modal_model.json"),
            &modal.to_json_string().map_err(err)?,
        )?;
        for mode in 0..=modal.elastic_count() {
            let path = dir.join(format!("mode_{mode}.svg"));
            asefin::modal::write_mode_shape_svg(modal, mode, &path).map_err(err)?;
        }
    }
    if output.json {
        print_json(&report)
    } else {
        print!("{}", report.table());
        Ok(())
    }
}

fn aero(model: &Path, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let table = pipeline.rigid_coefficients().map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        write_file(
            &dir.join("rigid_coefficients.json"),
            &serde_json::to_string_pretty(&table).map_err(err)?,
        )?;
    }
    if output.json {
        return print_json(&table);
    }
    println!(
        "Mach {:.3}, reference semichord {:.4} m, area {:.5} m²  (CL = L/(qS), CM = M_hinge/(qS·2b), nose-up +)",
        table.mach, table.reference_semichord, table.area
    );
    println!(
        "{:>7} {:>22} {:>22} {:>22} {:>22}",
        "k", "CL plunge", "CM plunge", "CL pitch", "CM pitch"
    );
    for p in &table.points {
        let f = |z: asefin_core::c64| format!("{:+.4} {:+.4}i", z.re, z.im);
        println!(
            "{:>7.3} {:>22} {:>22} {:>22} {:>22}",
            p.k,
            f(p.cl_plunge),
            f(p.cm_plunge),
            f(p.cl_pitch),
            f(p.cm_pitch)
        );
    }
    Ok(())
}

fn gaf(model: &Path, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let table = pipeline.gaf().map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        write_file(&dir.join("gaf.json"), &table.to_json_string())?;
        let n = table.mode_count();
        for (i, j) in [
            (0, 0),
            (0, 1.min(n - 1)),
            (1.min(n - 1), 0),
            (1.min(n - 1), 1.min(n - 1)),
        ] {
            let path = dir.join(format!("gaf_q{i}{j}.svg"));
            asefin_aero::write_gaf_plot_svg(table, i, j, &path).map_err(err)?;
        }
        // Chordwise ΔCp of the mid-span strip for the hinge mode and the first elastic mode,
        // at the highest tabulated reduced frequency (computed GAF only).
        if pipeline
            .model()
            .aero
            .as_ref()
            .is_some_and(|a| a.source == asefin::model::Source::Compute)
        {
            let k = table.reduced_frequencies.last().copied().unwrap_or(0.0);
            let (model, delta_cp) = pipeline.pressure_distribution(k).map_err(err)?;
            let strip = pipeline
                .model()
                .aero
                .as_ref()
                .map_or(0, |a| a.spanwise_panels / 2);
            for mode in 0..n.min(2) {
                let title = format!(
                    "delta Cp, mode {} ({}), mid-span strip, k = {k}",
                    mode, table.mode_names[mode]
                );
                asefin_aero::write_pressure_plot_svg(
                    &model,
                    delta_cp.as_ref(),
                    mode,
                    0,
                    strip,
                    &title,
                    dir.join(format!("delta_cp_mode{mode}.svg")),
                )
                .map_err(err)?;
            }
        }
    }
    if output.json {
        println!("{}", table.to_json_string());
        return Ok(());
    }
    println!(
        "GAF table: Mach {:.3}, b = {:.4} m, {} modes ({}), {} reduced frequencies",
        table.mach,
        table.reference_semichord,
        table.mode_count(),
        table.mode_names.join(", "),
        table.reduced_frequencies.len()
    );
    println!("{:>7} {:>26} {:>26}", "k", "Q_cc (hinge, hinge)", "Q_11");
    for (k, q) in table.reduced_frequencies.iter().zip(&table.matrices) {
        let j = 1.min(table.mode_count() - 1);
        println!(
            "{:>7.3} {:>12.5e} {:+12.5e}i {:>12.5e} {:+12.5e}i",
            k,
            q[(0, 0)].re,
            q[(0, 0)].im,
            q[(j, j)].re,
            q[(j, j)].im
        );
    }
    Ok(())
}

fn rfa(model: &Path, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let fit = pipeline.rfa().map_err(err)?;
    let summary = asefin_rfa::output::summary(fit.approximation());
    if let Some(dir) = out_dir(output)? {
        let path = dir.join("rfa.json");
        match fit {
            asefin::pipeline::Rfa::Roger(f) => {
                asefin_rfa::output::write_coefficients(&path, f.as_ref())
            }
            asefin::pipeline::Rfa::MinimumState(f) => {
                asefin_rfa::output::write_coefficients(&path, f)
            }
        }
        .map_err(err)?;
        let gaf = pipeline.gaf().map_err(err)?;
        let n = gaf.mode_count();
        for (i, j) in [(0, 0), (0, 1.min(n - 1)), (1.min(n - 1), 1.min(n - 1))] {
            let svg = asefin_rfa::output::element_plot_svg(
                &gaf.reduced_frequencies,
                &gaf.matrices,
                fit.approximation(),
                i,
                j,
            )
            .map_err(err)?;
            write_file(&dir.join(format!("rfa_q{i}{j}.svg")), &svg)?;
        }
    }
    if output.json {
        return print_json(&summary);
    }
    println!("method        {}", summary.method);
    println!("lags          {:?}", summary.lags);
    println!("aero states   {}", summary.aero_states);
    println!("max error     {:.4e}", summary.max_error);
    println!("rms error     {:.4e}", summary.rms_error);
    println!(
        "worst element ({}, {}) at k = {}",
        summary.worst_element.0, summary.worst_element.1, summary.worst_reduced_frequency
    );
    for w in &summary.warnings {
        println!("warning: {w:?}");
    }
    Ok(())
}

fn flutter(
    model: &Path,
    method: Method,
    grid: (Option<f64>, Option<f64>, Option<usize>),
    matched: bool,
    output: &Output,
) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let mut velocities = VelocityGrid::default_for(&pipeline).map_err(err)?;
    velocities.start = grid.0.unwrap_or(velocities.start);
    velocities.stop = grid.1.unwrap_or(velocities.stop);
    velocities.count = grid.2.unwrap_or(velocities.count);
    let method = match method {
        Method::StateSpace => FlutterMethod::StateSpace,
        Method::Pk => FlutterMethod::Pk,
    };
    let result = analyses::flutter(&pipeline, method, &velocities).map_err(err)?;
    let matched_point = if matched {
        analyses::matched_point_flutter(&pipeline, method, &velocities, 1e-3).map_err(err)?
    } else {
        None
    };
    if let Some(dir) = out_dir(output)? {
        let csv = |name: &str| -> Result<std::fs::File, String> {
            std::fs::File::create(dir.join(name)).map_err(|e| format!("{name}: {e}"))
        };
        asefin_analysis::output::write_branches_csv(csv("flutter_branches.csv")?, &result.branches)
            .map_err(err)?;
        asefin_analysis::output::write_crossings_csv(csv("flutter_crossings.csv")?, &result.report)
            .map_err(err)?;
        asefin_analysis::output::plot_vg_svg(&dir.join("vg.svg"), "V-g", &result.branches)
            .map_err(err)?;
        asefin_analysis::output::plot_vf_svg(&dir.join("vf.svg"), "V-f", &result.branches)
            .map_err(err)?;
        asefin_analysis::output::plot_root_locus_svg(
            &dir.join("root_locus.svg"),
            "Root locus",
            &result.branches,
        )
        .map_err(err)?;
    }
    if output.json {
        if matched {
            return print_json(&serde_json::json!({
                "flutter": result.report.flutter,
                "divergence": result.report.divergence,
                "method": result.report.method,
                "matched_point": matched_point,
            }));
        }
        return print_json(&result.report);
    }
    println!("method: {:?}", result.report.method);
    if matched {
        match matched_point {
            Some(p) => println!(
                "matched point: Mach {:.4}, U_f = {:.2} m/s ({} iterations, GAF and RFA at each Mach)",
                p.mach, p.velocity, p.iterations
            ),
            None => println!("matched point: no flutter found in an iteration"),
        }
    }
    if result.report.flutter.is_empty() {
        println!(
            "no flutter between {:.1} and {:.1} m/s",
            velocities.start, velocities.stop
        );
    }
    for f in &result.report.flutter {
        println!(
            "flutter    {:<12} U = {:8.2} m/s  f = {:7.2} Hz  q = {:9.1} Pa",
            f.mode, f.velocity, f.frequency_hz, f.dynamic_pressure
        );
    }
    for f in &result.report.divergence {
        println!(
            "divergence {:<12} U = {:8.2} m/s  q = {:9.1} Pa",
            f.mode, f.velocity, f.dynamic_pressure
        );
    }
    Ok(())
}

fn actuator(model: &Path, design: bool, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let report = analyses::actuator_report(&pipeline, design).map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        write_file(
            &dir.join("actuator.json"),
            &serde_json::to_string_pretty(&report).map_err(err)?,
        )?;
    }
    if output.json {
        return print_json(&report);
    }
    print_requirement_checks(&report.checks.checks);
    if let Some(d) = &report.design {
        println!(
            "\ndesigned gains: kp = {:.5} V/rad, kd = {:.6} V·s/rad",
            d.design.controller.kp, d.design.controller.kd
        );
        print_requirement_checks(&d.checks.checks);
    }
    Ok(())
}

fn print_requirement_checks(checks: &[asefin_actuator::requirements::RequirementCheck]) {
    println!(
        "{:<34} {:>14} {:>14} {:<10} verdict",
        "requirement", "measured", "required", "unit"
    );
    for c in checks {
        println!(
            "{:<34} {:>14.5} {:>14.5} {:<10} {}",
            c.name,
            c.measured,
            c.requirement,
            c.unit,
            if c.passed { "pass" } else { "FAIL" }
        );
    }
}

fn bode(model: &Path, loop_: Option<LoopArg>, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let loops: Vec<Topology> = match loop_ {
        Some(l) => vec![l.topology()],
        None => vec![Topology::Rigid, Topology::Aem1, Topology::Aem2],
    };
    let curves: Vec<asefin_actuator::bode::BodeData> = loops
        .iter()
        .map(|t| analyses::forward_path_bode(&pipeline, *t))
        .collect::<Result<_, _>>()
        .map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        asefin_actuator::bode::write_bode_svg(
            &dir.join("bode.svg"),
            "Forward path transfer functions",
            &curves,
        )
        .map_err(err)?;
        for c in &curves {
            let mut csv = String::from("frequency_hz,magnitude_db,phase_deg\n");
            for i in 0..c.omega.len() {
                csv.push_str(&format!(
                    "{},{},{}\n",
                    c.frequency_hz[i], c.magnitude_db[i], c.phase_deg[i]
                ));
            }
            write_file(
                &dir.join(format!("bode_{}.csv", c.name.to_lowercase())),
                &csv,
            )?;
        }
    }
    if output.json {
        return print_json(&curves);
    }
    for c in &curves {
        println!(
            "{}: {} points from {:.3} Hz to {:.1} Hz",
            c.name,
            c.omega.len(),
            c.frequency_hz[0],
            c.frequency_hz[c.omega.len() - 1]
        );
        let step = (c.omega.len() / 12).max(1);
        for i in (0..c.omega.len()).step_by(step) {
            println!(
                "  {:>10.3} Hz {:>9.2} dB {:>9.2} deg",
                c.frequency_hz[i], c.magnitude_db[i], c.phase_deg[i]
            );
        }
    }
    Ok(())
}

fn margins(model: &Path, output: &Output) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let reports = analyses::loop_margins(&pipeline).map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        write_file(
            &dir.join("margins.json"),
            &serde_json::to_string_pretty(&reports).map_err(err)?,
        )?;
    }
    if output.json {
        return print_json(&reports);
    }
    println!(
        "{:<6} {:>10} {:>12} {:>10} {:>12} {:>9} {:>10} verdict",
        "loop", "GM [dB]", "w_pc [rad/s]", "PM [deg]", "w_gc [rad/s]", "Nyquist", "CL RHP"
    );
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.2}"));
    for r in &reports {
        let s = &r.stability;
        println!(
            "{:<6} {:>10} {:>12} {:>10} {:>12} {:>9} {:>10} {}",
            r.name,
            opt(s.margins.gain_margin_db),
            opt(s.margins.phase_crossover_omega),
            opt(s.margins.phase_margin_deg),
            opt(s.margins.gain_crossover_omega),
            s.nyquist_closed_loop_rhp_poles,
            s.closed_loop_rhp_poles,
            if s.closed_loop_rhp_poles == 0 {
                "stable"
            } else {
                "UNSTABLE"
            }
        );
    }
    Ok(())
}

fn step(
    model: &Path,
    topology: Topology,
    amplitude_deg: f64,
    limited: bool,
    grid: (f64, f64),
    output: &Output,
) -> CliResult {
    let pipeline = Pipeline::from_path(model).map_err(err)?;
    let response = analyses::step_response(
        &pipeline,
        topology,
        amplitude_deg.to_radians(),
        limited,
        grid.0,
        grid.1,
    )
    .map_err(err)?;
    if let Some(dir) = out_dir(output)? {
        response
            .history
            .write_csv_path(&dir.join("step.csv"))
            .map_err(err)?;
        write_file(
            &dir.join("step_summary.json"),
            &serde_json::to_string_pretty(&response.summary).map_err(err)?,
        )?;
        analyses::plot_step(&response, dir).map_err(err)?;
    }
    if output.json {
        return print_json(&response.summary);
    }
    let m = &response.summary.metrics;
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{:.2} ms", 1e3 * v));
    println!(
        "{:?} {} step of {amplitude_deg}°, fed-back angle {}",
        topology,
        if limited { "power-limited" } else { "linear" },
        topology.fed_back_signal()
    );
    println!("rise time            {}", opt(m.rise_time));
    println!("settling time (2 %)  {}", opt(m.settling_time));
    println!("overshoot            {:.2} %", m.overshoot_percent());
    println!("steady-state error   {:.3} %", m.steady_state_error_percent());
    println!(
        "voltage saturated    {:.2} ms",
        1e3 * m.voltage_saturated_time
    );
    println!(
        "current limited      {:.2} ms",
        1e3 * m.current_limited_time
    );
    match &response.summary.lco {
        Some(l) => println!(
            "oscillation          {:.4}° at {:.2} Hz, {:?}",
            l.amplitude_deg, l.frequency_hz, l.trend
        ),
        None => println!("oscillation          none"),
    }
    Ok(())
}

fn sweep(path: &Path, output: &Output) -> CliResult {
    use std::io::IsTerminal;
    let study = asefin::study::Study::from_path(path).map_err(err)?;
    let n = study.values.len();
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(n as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} points {elapsed_precise}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let tick = |done: usize| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    };
    let points = study.run(Some(&tick)).map_err(err)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let csv = asefin::study::to_csv(&study.section.parameter, &points);
    if let Some(dir) = out_dir(output)? {
        write_file(&dir.join("study.csv"), &csv)?;
        write_file(
            &dir.join("study.json"),
            &serde_json::to_string_pretty(&points).map_err(err)?,
        )?;
        asefin::study::plot(&study, &points, dir).map_err(err)?;
    }
    if output.json {
        return print_json(&points);
    }
    print!("{csv}");
    Ok(())
}

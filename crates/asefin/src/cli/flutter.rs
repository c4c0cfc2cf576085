//! `asefin flutter MODEL`: flutter of the hinge-held fin against velocity (state-space root
//! locus or p-k), optionally the matched point; with `--out`, branch and crossing CSVs and the
//! V-g, V-f and root-locus plots. With a `[flutter]` section, p-k over its FLFACT-style
//! schedule; `--format nastran` prints the result as Nastran's f06 FLUTTER SUMMARY. A model
//! whose `[structure]` deck has a FLUTTER card runs the deck's conditions (density, Mach,
//! velocities) when no velocity option is given.

use super::{CliResult, Output, OutputDir, print_json, say};
use asefin::analyses::{self, VelocityGrid};
use asefin::nastran::{SummaryOptions, flutter_summaries, scheduled_flutter, scheduled_summaries};
use asefin::report::{FlutterConditionJson, FlutterJson};
use asefin_analysis::{
    DampingConvention, FlutterMethod, FlutterSchedule, MatchedPointSearch, SEA_LEVEL_DENSITY,
    ScheduledFlutter,
};
use asefin_nastran::write_flutter_summaries;
use std::path::Path;

/// Flight and aerodynamic Mach numbers of a crossing further apart than this are warned about
/// as a non-matched point [-].
const UNMATCHED_MACH: f64 = 0.05;

/// Runs the flutter analysis of `model` by `method` on the velocity grid `grid` = (lowest
/// \[m/s\], highest \[m/s\], count), each defaulting to [`VelocityGrid::default_for`] and
/// checked by [`VelocityGrid::from_options`] (the values given before the model is read), and
/// with `matched` the matched-point iteration; prints the crossings with their flight
/// condition (table or JSON), the V-g data in the damping convention `damping`; `nastran`
/// = `Some(columns)` prints Nastran's FLUTTER SUMMARY instead of the table (with the DENSITY
/// and MACH NO. columns when `columns`). `method` defaults to the state-space root locus, or
/// to p-k with a `[flutter]` schedule.
pub fn run(
    model: &Path,
    method: Option<FlutterMethod>,
    grid: (Option<f64>, Option<f64>, Option<usize>),
    damping: DampingConvention,
    matched: bool,
    nastran: Option<bool>,
    modes: Option<&Path>,
    output: &Output,
) -> CliResult {
    let (v_min, v_max, points) = grid;
    VelocityGrid::check_options(v_min, v_max, points)?;
    if super::is_nastran_deck(model) {
        return run_general_deck(
            model, method, grid, damping, matched, nastran, modes, output,
        );
    }
    if let Some(m) = modes {
        return Err(super::bad_option(
            "--modes",
            m.display(),
            "a Nastran deck as the model (asefin flutter DECK.bdf --modes FILE.pch)",
        ));
    }
    let pipeline = super::load(model)?;
    if pipeline.model().flutter.is_some() {
        return run_schedule(&pipeline, method, grid, damping, matched, nastran, output);
    }
    let method = method.unwrap_or(FlutterMethod::StateSpace);
    let from_deck = v_min.is_none() && v_max.is_none() && points.is_none() && !matched;
    if from_deck && !asefin::deck_flutter::deck_conditions(&pipeline).is_empty() {
        return run_deck(&pipeline, method, damping, nastran, output);
    }
    let defaults = VelocityGrid::default_for(&pipeline)?;
    let velocities = VelocityGrid::from_options(defaults, v_min, v_max, points)?;
    let result = analyses::flutter(&pipeline, method, &velocities)?;
    let semichord = pipeline.reference_semichord_of_gaf()?;
    let result = result.with_damping_convention(damping, Some(semichord));
    let search = if matched {
        Some(analyses::matched_point_flutter(
            &pipeline,
            method,
            &velocities,
            1e-3,
        )?)
    } else {
        None
    };
    let matched_point = search.and_then(|s| s.point());
    if let Some(MatchedPointSearch::NoFlutter { mach, iteration }) = search {
        eprintln!(
            "warning: matched point not found: the analysis at Mach {mach:.4} (iteration {iteration}, GAF and RFA at that Mach) found no flutter up to {:.1} m/s (raise --v-max, or analyse that Mach over an [envelope] Mach list)",
            velocities.stop
        );
    }
    // A crossing whose flight Mach (U/a) is far from the GAF's Mach is a non-matched point
    // (unless the matched point was found).
    if matched_point.is_none() {
        for c in &result.report.flutter {
            if let (Some(flight), Some(aero)) = (c.flight_mach, c.aero_mach)
                && (flight - aero).abs() > UNMATCHED_MACH
            {
                eprintln!(
                    "warning: flutter of {} at U = {:.2} m/s flies at Mach {flight:.3} (U/a) with the aerodynamics at Mach {aero:.3}: not a matched point ({}set [aero] mach near {flight:.2})",
                    c.mode,
                    c.velocity,
                    if matched { "" } else { "run --matched, or " }
                );
            }
        }
    }
    if let Some(mut dir) = OutputDir::open(output, "flutter")? {
        dir.write_with("flutter_branches.csv", |w| {
            asefin::report::csv::write_branches_csv(w, &result)
        })?;
        dir.write_with("flutter_crossings.csv", |w| {
            asefin::report::csv::write_crossings_csv(w, &result.report)
        })?;
        // Every figure names its method and flight condition (the aerodynamics' Mach number
        // and the altitude whose density the velocities fly at).
        let condition = format!(
            "{}, {} at Mach {:.2}, {}",
            result.report.method.label(),
            pipeline
                .model()
                .aero
                .as_ref()
                .map_or("imported GAF", |a| a.method().name()),
            pipeline.mach()?,
            pipeline.flight_air_label()?
        );
        let title = format!("V-g, {condition}; {}", damping.formula());
        let crossings = (
            result.report.flutter.as_slice(),
            result.report.divergence.as_slice(),
        );
        asefin::plot::plot_vg_svg(
            &dir.path("vg.svg"),
            &title,
            "m/s",
            &result.branches,
            crossings,
        )?;
        asefin::plot::plot_vf_svg(
            &dir.path("vf.svg"),
            &format!("V-f, {condition}"),
            "m/s",
            &result.branches,
            crossings,
        )?;
        asefin::plot::plot_root_locus_svg(
            &dir.path("root_locus.svg"),
            &format!("Root locus ({condition})"),
            &result.branches,
        )?;
        dir.finish()?;
    }
    if let Some(columns) = nastran {
        let options = SummaryOptions {
            semichord,
            reference_density: SEA_LEVEL_DENSITY,
            subcase: 1,
            method: "PK".into(),
            density_and_mach_columns: columns,
            xz_symmetric: pipeline.root_reflection(),
        };
        let summaries = flutter_summaries(&result, &options, 1);
        let title = format!(
            "{} ({})",
            pipeline.model().file_name,
            result.report.method.label()
        );
        return super::print_text(&write_flutter_summaries(&summaries, &title, "PK METHOD"));
    }
    if output.json {
        let mut json = FlutterJson::of_sweep(&pipeline, &result, &velocities)?;
        json.matched_point = matched_point;
        json.matched_point_search = search;
        return print_json(&json);
    }
    say!(
        "method: {}; damping convention: {}",
        result.report.method.label(),
        damping.formula()
    );
    say!("{}", structural_damping(&pipeline)?);
    say!("aerodynamics: {}", pipeline.aero_method_label());
    let aero = pipeline.model().aero.as_ref();
    if let Some(search) = search {
        match search {
            MatchedPointSearch::Matched(p) => {
                say!(
                    "matched point: Mach {:.4}, U_f = {:.2} m/s ({} iterations, GAF and RFA at each Mach)",
                    p.mach,
                    p.velocity,
                    p.iterations
                );
                // Without [aero] method the iteration may change method on the way.
                if let Some(a) = aero.filter(|a| a.method.is_none()) {
                    let there = asefin_aero::AeroMethod::for_mach(p.mach);
                    if there != a.method() {
                        say!(
                            "note: the matched point's aerodynamics are the {} (the method of Mach {:.4}); the iteration started at Mach {} with the {}",
                            there.name(),
                            p.mach,
                            a.mach,
                            a.method().name()
                        );
                    }
                }
            }
            MatchedPointSearch::NoFlutter { mach, iteration } => say!(
                "matched point: not found (no flutter at Mach {mach:.4}, iteration {iteration}); the crossings below are not matched"
            ),
        }
    }
    if result.report.flutter.is_empty() {
        say!(
            "no flutter between {:.1} and {:.1} m/s",
            velocities.start,
            velocities.stop
        );
    }
    let condition = |f: &asefin_analysis::FlutterCrossing| {
        let mut s = format!(
            "q = {:9.1} Pa  EAS = {:8.2} m/s  rho = {:.4} kg/m^3",
            f.dynamic_pressure, f.equivalent_airspeed, f.density
        );
        if let Some(m) = f.flight_mach {
            s += &format!("  M = {m:.4}");
        }
        if let Some(m) = f.aero_mach {
            s += &format!("  M_aero = {m:.4}");
        }
        if let Some(h) = f.altitude {
            s += &format!("  h = {h} m");
        }
        s
    };
    for f in &result.report.flutter {
        say!(
            "flutter    {:<12} U = {:8.2} m/s  f = {:7.2} Hz  {}",
            f.mode,
            f.velocity,
            f.frequency_hz,
            condition(f)
        );
    }
    for f in &result.report.divergence {
        say!(
            "divergence {:<12} U = {:8.2} m/s  {}",
            f.mode,
            f.velocity,
            condition(f)
        );
    }
    Ok(())
}

/// `asefin flutter` on the `[flutter]` schedule: p-k per (density, Mach) group; the crossings
/// of each group (table or JSON) or Nastran's FLUTTER SUMMARY; with `--out`, the summary as
/// `flutter_summary.f06` and the groups as `flutter_schedule.json`.
fn run_schedule(
    pipeline: &asefin::Pipeline,
    method: Option<FlutterMethod>,
    grid: (Option<f64>, Option<f64>, Option<usize>),
    damping: DampingConvention,
    matched: bool,
    nastran: Option<bool>,
    output: &Output,
) -> CliResult {
    refuse_sweep_options(
        method,
        grid,
        matched,
        "the [flutter] schedule is a p-k analysis; remove the section for the root locus",
        "the [flutter] section",
    )?;
    let Some(schedule) = pipeline.model().flutter_schedule() else {
        return Err(pipeline
            .model()
            .missing("flutter", "for a scheduled flutter analysis")
            .into());
    };
    let semichord = pipeline.reference_semichord_of_gaf()?;
    let results = in_convention(scheduled_flutter(pipeline)?, damping, semichord);
    let run = ScheduleRun {
        subcase: 1,
        schedule: &schedule,
        results: &results,
        semichord,
        xz_symmetric: pipeline.root_reflection(),
    };
    let header = format!(
        "p-k over the [flutter] schedule ({}, {} groups)",
        schedule.method.nastran_name(),
        results.len()
    );
    present_schedules(
        &[run],
        &pipeline.model().file_name,
        &[header, structural_damping(pipeline)?],
        " m/s",
        nastran,
        output,
    )
}

/// `asefin flutter DECK.bdf`: the deck taken as it is ([`asefin_nastran::solution`]): p-k over
/// the FLUTTER card of every subcase with an FMETHOD, velocities in the deck's units.
#[allow(clippy::too_many_arguments)]
fn run_general_deck(
    path: &Path,
    method: Option<FlutterMethod>,
    grid: (Option<f64>, Option<f64>, Option<usize>),
    damping: DampingConvention,
    matched: bool,
    nastran: Option<bool>,
    modes: Option<&Path>,
    output: &Output,
) -> CliResult {
    refuse_sweep_options(
        method,
        grid,
        matched,
        "a deck's FLUTTER card is a p-k analysis",
        "the deck's FLFACT",
    )?;
    let deck = match modes {
        Some(file) => asefin_nastran::solution::GeneralDeck::read_with_modes(path, file)?,
        None => asefin_nastran::solution::GeneralDeck::read(path)?,
    };
    if !deck.bulk.ignored.is_empty() {
        eprintln!(
            "{}: ignored (no change to the answer): {}",
            path.display(),
            deck.bulk.ignored.join(", ")
        );
    }
    let mut subcases = deck.flutter()?;
    for s in &mut subcases {
        s.results = in_convention(std::mem::take(&mut s.results), damping, s.semichord);
    }
    let mut header = vec![format!(
        "p-k over the deck's FLUTTER cards ({} subcase(s)); velocities, densities and lengths in the deck's units",
        subcases.len()
    )];
    for s in &subcases {
        let m = &s.modes;
        header.push(format!(
            "subcase {}: FLUTTER {} ({}), {} modes ({} rigid-body), the doublet lattice on {} boxes",
            m.subcase.id,
            m.subcase.fmethod.unwrap_or(0),
            if s.card_method == s.schedule.method.nastran_name() {
                s.card_method.clone()
            } else {
                format!("{}, answered by p-k", s.card_method)
            },
            m.modes.eigenvalues.len(),
            m.modes.rigid_body_count(1e-9),
            s.box_count,
        ));
        header.extend(m.notes.iter().map(|n| format!("  note: {n}")));
    }
    let runs: Vec<ScheduleRun<'_>> = subcases
        .iter()
        .map(|s| ScheduleRun {
            subcase: s.modes.subcase.id.max(1),
            schedule: &s.schedule,
            results: &s.results,
            semichord: s.semichord,
            xz_symmetric: s.xz_symmetric,
        })
        .collect();
    let title = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into(),
    );
    present_schedules(&runs, &title, &header, "", nastran, output)
}

/// Every group's V-g data in the damping convention `damping` (Nastran's real-root value needs
/// the reference semichord `semichord`).
fn in_convention(
    results: Vec<ScheduledFlutter>,
    damping: DampingConvention,
    semichord: f64,
) -> Vec<ScheduledFlutter> {
    results
        .into_iter()
        .map(|mut r| {
            r.analysis = r.analysis.with_damping_convention(damping, Some(semichord));
            r
        })
        .collect()
}

/// A schedule (a `[flutter]` section, a deck's FLUTTER card) is a p-k analysis over its own
/// velocities: the root locus and the velocity-grid options are refused, saying `why` and
/// what gives the velocities (`source`).
fn refuse_sweep_options(
    method: Option<FlutterMethod>,
    grid: (Option<f64>, Option<f64>, Option<usize>),
    matched: bool,
    why: &str,
    source: &str,
) -> Result<(), super::CliError> {
    if method == Some(FlutterMethod::StateSpace) {
        return Err(super::bad_option(
            "--method",
            "state-space",
            &format!("expected --method pk, or no --method: {why}"),
        ));
    }
    if matched {
        return Err(super::bad_option(
            "--matched",
            "(given)",
            &format!("no --matched: {source} gives each condition's Mach number and density"),
        ));
    }
    for (option, given) in [
        ("--v-min", grid.0.is_some()),
        ("--v-max", grid.1.is_some()),
        ("--points", grid.2.is_some()),
    ] {
        if given {
            return Err(super::bad_option(
                option,
                "(given)",
                &format!("no velocity-grid option: {source} gives the velocities"),
            ));
        }
    }
    Ok(())
}

/// One schedule's p-k results, as a subcase of a FLUTTER SUMMARY.
pub(super) struct ScheduleRun<'a> {
    /// The subcase number printed.
    pub subcase: u32,
    /// The schedule run.
    pub schedule: &'a FlutterSchedule,
    /// Its groups' results.
    pub results: &'a [ScheduledFlutter],
    /// Reference semichord b [m or deck length].
    pub semichord: f64,
    /// The XZ-SYMMETRY of the summary header.
    pub xz_symmetric: bool,
}

/// The results of scheduled p-k runs: Nastran's FLUTTER SUMMARY (`nastran`), JSON, or the
/// crossings of each group under the `header` lines; with `--out`, the summary as
/// `flutter_summary.f06` and the groups as `flutter_schedule.json`.
pub(super) fn present_schedules(
    runs: &[ScheduleRun<'_>],
    title: &str,
    header: &[String],
    velocity_unit: &str,
    nastran: Option<bool>,
    output: &Output,
) -> CliResult {
    let mut summaries = Vec::new();
    let mut label = String::from("PK METHOD");
    for run in runs {
        let options = SummaryOptions {
            semichord: run.semichord,
            reference_density: run.schedule.reference_density,
            subcase: run.subcase,
            method: run.schedule.method.nastran_name().into(),
            density_and_mach_columns: nastran.unwrap_or(true),
            xz_symmetric: run.xz_symmetric,
        };
        let mut more = scheduled_summaries(run.results, run.schedule.method, &options);
        for (i, s) in more.iter_mut().enumerate() {
            s.point = summaries.len() + i + 1;
        }
        summaries.extend(more);
        label = format!("{} METHOD", run.schedule.method.nastran_name());
    }
    let f06 = write_flutter_summaries(&summaries, title, &label);
    if let Some(mut dir) = OutputDir::open(output, "flutter")? {
        let all: Vec<&ScheduledFlutter> = runs.iter().flat_map(|r| r.results).collect();
        let json = serde_json::to_string_pretty(&all).map_err(super::err)?;
        dir.write("flutter_schedule.json", &json)?;
        dir.write("flutter_summary.f06", &f06)?;
        // A V-g and a V-f plot per condition (vg.svg, vf.svg when there is one).
        let unit = match velocity_unit.trim() {
            "" => "deck units",
            unit => unit,
        };
        let indexed = all.len() > 1;
        for run in runs {
            for (k, r) in run.results.iter().enumerate() {
                let g = &r.group;
                let name = |kind: &str| {
                    if indexed {
                        format!("{kind}_subcase{}_{}.svg", run.subcase, k + 1)
                    } else {
                        format!("{kind}.svg")
                    }
                };
                let condition = format!(
                    "{title}, subcase {}, {} at rho/rho_ref = {:.4}, Mach {:.2}",
                    run.subcase,
                    run.schedule.method.nastran_name(),
                    g.density_ratio,
                    g.mach
                );
                let a = &r.analysis;
                asefin::plot::plot_vg_svg(
                    &dir.path(&name("vg")),
                    &format!(
                        "V-g, {condition}; {}",
                        a.report.damping_convention.formula()
                    ),
                    unit,
                    &a.branches,
                    (&a.report.flutter, &a.report.divergence),
                )?;
                asefin::plot::plot_vf_svg(
                    &dir.path(&name("vf")),
                    &format!("V-f, {condition}"),
                    unit,
                    &a.branches,
                    (&a.report.flutter, &a.report.divergence),
                )?;
            }
        }
        dir.finish()?;
    }
    if nastran.is_some() {
        return super::print_text(&f06);
    }
    if output.json {
        let mut conditions = Vec::new();
        for run in runs {
            let velocities = &run.schedule.velocities;
            conditions.extend(run.results.iter().map(|r| FlutterConditionJson {
                density_ratio: Some(r.group.density_ratio),
                nastran_method: Some(run.schedule.method.nastran_name().into()),
                ..FlutterConditionJson::new(
                    &r.analysis.report,
                    Some(r.group.density),
                    r.group.mach,
                    velocities.clone(),
                )
            }));
        }
        let damping = runs
            .iter()
            .flat_map(|r| r.results)
            .next()
            .map(|r| r.analysis.report.damping_convention)
            .unwrap_or_default();
        let mut json = FlutterJson::new(FlutterMethod::Pk, damping, conditions);
        json.reference_density = runs.first().map(|r| r.schedule.reference_density);
        return print_json(&json);
    }
    for line in header {
        say!("{line}");
    }
    for run in runs {
        if runs.len() > 1 || run.subcase != 1 {
            say!("subcase {}", run.subcase);
        }
        for r in run.results {
            let g = &r.group;
            let crossings = &r.analysis.report;
            if crossings.flutter.is_empty() && crossings.divergence.is_empty() {
                say!(
                    "rho/rho_ref = {:.4}  M = {:.4}: no flutter between {:.1} and {:.1}{velocity_unit}",
                    g.density_ratio,
                    g.mach,
                    g.velocities.first().copied().unwrap_or(f64::NAN),
                    g.velocities.last().copied().unwrap_or(f64::NAN)
                );
            }
            for f in &crossings.flutter {
                say!(
                    "rho/rho_ref = {:.4}  M = {:.4}: flutter    {:<12} U = {:8.2}{velocity_unit}  f = {:7.2} Hz",
                    g.density_ratio,
                    g.mach,
                    f.mode,
                    f.velocity,
                    f.frequency_hz
                );
            }
            for f in &crossings.divergence {
                say!(
                    "rho/rho_ref = {:.4}  M = {:.4}: divergence {:<12} U = {:8.2}{velocity_unit}",
                    g.density_ratio,
                    g.mach,
                    f.mode,
                    f.velocity
                );
            }
        }
    }
    Ok(())
}

/// The deck's FLUTTER conditions ([`asefin::deck_flutter`]): one table (or one JSON list) of
/// every crossing with its density, Mach number, velocity and frequency; with `--out`, the
/// crossings CSV of each condition.
fn run_deck(
    pipeline: &asefin::Pipeline,
    method: FlutterMethod,
    damping: DampingConvention,
    nastran: Option<bool>,
    output: &Output,
) -> CliResult {
    let points = asefin::deck_flutter::deck_flutter(pipeline, method, damping)?;
    if let Some(columns) = nastran {
        // One FLUTTER SUMMARY per deck condition and branch, numbered on, as Nastran prints
        // them (its density ratios against the deck's own RHOREF).
        let mut summaries = Vec::new();
        for p in &points {
            let options = SummaryOptions {
                semichord: pipeline
                    .at_mach(p.condition.mach)
                    .reference_semichord_of_gaf()?,
                reference_density: p.condition.reference_density,
                subcase: 1,
                method: p.condition.method.clone(),
                density_and_mach_columns: columns,
                xz_symmetric: pipeline.root_reflection(),
            };
            let first = summaries.len() + 1;
            summaries.extend(flutter_summaries(&p.analysis, &options, first));
        }
        let method_label = points
            .first()
            .map_or("PK".to_string(), |p| p.condition.method.clone());
        let title = format!("{} ({})", pipeline.model().file_name, method.label());
        return super::print_text(&write_flutter_summaries(
            &summaries,
            &title,
            &format!("{method_label} METHOD"),
        ));
    }
    if let Some(mut dir) = OutputDir::open(output, "flutter")? {
        for (i, p) in points.iter().enumerate() {
            dir.write_with(&format!("flutter_crossings_{}.csv", i + 1), |w| {
                asefin::report::csv::write_crossings_csv(w, &p.analysis.report)
            })?;
        }
        dir.finish()?;
    }
    if output.json {
        let conditions = points
            .iter()
            .map(|p| FlutterConditionJson {
                density_ratio: Some(p.condition.density / p.condition.reference_density),
                nastran_method: Some(p.condition.method.clone()),
                ..FlutterConditionJson::new(
                    &p.analysis.report,
                    Some(p.condition.density),
                    p.condition.mach,
                    p.condition.velocities.clone(),
                )
            })
            .collect();
        return print_json(&FlutterJson::new(method, damping, conditions));
    }
    say!(
        "method: {}; damping convention: {}; {} FLUTTER condition(s) of the deck",
        method.label(),
        damping.formula(),
        points.len()
    );
    say!("{}", structural_damping(pipeline)?);
    for p in &points {
        let c = &p.condition;
        let lo = c.velocities.first().copied().unwrap_or(0.0);
        let hi = c.velocities.last().copied().unwrap_or(0.0);
        say!(
            "{} rho = {:.5} kg/m^3  M = {:.4}  U = {lo:.2} .. {hi:.2} m/s ({} velocities)",
            c.method,
            c.density,
            c.mach,
            c.velocities.len()
        );
        if p.analysis.report.flutter.is_empty() {
            say!("  no flutter");
        }
        for f in &p.analysis.report.flutter {
            say!(
                "  flutter    {:<12} U = {:8.2} m/s  f = {:7.2} Hz",
                f.mode,
                f.velocity,
                f.frequency_hz
            );
        }
    }
    Ok(())
}

/// The structural damping the analysis flies, in one line: the elastic modes' damping ratios
/// from the modal model and where they come from (the 2 % default is otherwise invisible).
fn structural_damping(pipeline: &asefin::Pipeline) -> Result<String, super::CliError> {
    let ratios = pipeline.modal()?.elastic_damping_ratios();
    let (lo, hi) = ratios
        .iter()
        .filter(|z| z.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &z| {
            (a.min(z), b.max(z))
        });
    let modes = &pipeline.model().modes;
    let from_deck = pipeline.model().structure_model.plate_deck().and_then(|d| {
        d.damping_source
            .as_ref()
            .filter(|_| d.damping_ratio == Some(modes.damping_ratio))
    });
    let source = match modes.source {
        asefin::model::Source::Compute if from_deck.is_some() => {
            format!("{} of the deck", from_deck.map_or("", |s| s.as_str()))
        }
        asefin::model::Source::Compute => format!(
            "[modes] damping_ratio = {}{}",
            modes.damping_ratio,
            match pipeline
                .model()
                .source()
                .key_position("modes.damping_ratio")
            {
                None => ", the default",
                Some(_) => "",
            }
        ),
        _ => "the imported modal data".to_string(),
    };
    Ok(if !lo.is_finite() {
        format!("structural damping: none that can be read as a ratio ({source})")
    } else if hi - lo <= 1e-9 * hi.abs().max(1e-12) {
        format!("structural damping: zeta = {lo:.4} in every elastic mode ({source})")
    } else {
        format!("structural damping: zeta = {lo:.4} to {hi:.4} over the elastic modes ({source})")
    })
}

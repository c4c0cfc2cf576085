//! The outputs of a Monte Carlo study: the per-sample table (`study.csv`, `study.json`), the
//! summary (`summary.json`: statistics with 95 % intervals of every output, the probability of
//! violating each requirement with its Wilson interval, Spearman sensitivities of every output
//! to every parameter) and the figures (histogram and empirical CDF of the flutter speed with
//! the requirement line, tornado chart of its sensitivities). The summary and its estimators
//! are asefin-analysis's [`asefin_analysis::montecarlo::summary`].
//!
//! Missing values: a failed sample (`--keep-going`) counts in no statistic; a margin without
//! crossover and a flutter speed without crossing in the velocity grid are +∞ (they meet every
//! requirement and sort above every finite value).

use super::output::{RESULT_COLUMNS, result_cells};
use super::{StudyPoint, StudySection};
use crate::pipeline::Result;
pub use asefin_analysis::montecarlo::summary::McSummary;
use asefin_analysis::montecarlo::summary::{Column, RequirementSamples, summarize_samples};
use std::path::{Path, PathBuf};

/// The outputs of the analyses a study ran, with their value per sample (NaN = missing).
fn quantities(section: &StudySection, points: &[StudyPoint]) -> Vec<(&'static str, Vec<f64>)> {
    let wants = |a: &str| section.analyses.iter().any(|x| x == a);
    let inf = f64::INFINITY;
    let col = |f: &dyn Fn(&StudyPoint) -> f64| -> Vec<f64> {
        points
            .iter()
            .map(|p| if p.error.is_some() { f64::NAN } else { f(p) })
            .collect()
    };
    let mut q: Vec<(&'static str, Vec<f64>)> = Vec::new();
    if wants("flutter") {
        q.push(("flutter_velocity", col(&|p| p.flutter.map_or(inf, |f| f.0))));
        q.push((
            "flutter_frequency_hz",
            col(&|p| p.flutter.map_or(f64::NAN, |f| f.1)),
        ));
    }
    if wants("margins") {
        const GM: [&str; 3] = ["gm1_db", "gm2_db", "gm3_db"];
        const PM: [&str; 3] = ["pm1_deg", "pm2_deg", "pm3_deg"];
        for i in 0..3 {
            q.push((
                GM[i],
                col(&|p| p.gain_margin_db.map_or(f64::NAN, |g| g[i].unwrap_or(inf))),
            ));
        }
        for i in 0..3 {
            q.push((
                PM[i],
                col(&|p| p.phase_margin_deg.map_or(f64::NAN, |g| g[i].unwrap_or(inf))),
            ));
        }
    }
    if wants("stability") {
        let o = |v: Option<f64>| v.unwrap_or(f64::NAN);
        q.push(("aeroelastic_max_real", col(&|p| o(p.aeroelastic_max_real))));
        q.push(("aem1_max_real", col(&|p| o(p.aem1_max_real))));
        q.push(("aem2_max_real", col(&|p| o(p.aem2_max_real))));
    }
    if wants("step") {
        q.push((
            "aem1_settling_time",
            col(&|p| p.aem1_step.map_or(f64::NAN, |s| s.0.unwrap_or(inf))),
        ));
        q.push((
            "aem1_overshoot",
            col(&|p| p.aem1_step.map_or(f64::NAN, |s| s.1)),
        ));
    }
    q.retain(|(_, v)| v.iter().any(|x| !x.is_nan()));
    q
}

fn keys(section: &StudySection) -> Vec<String> {
    section.parameters.iter().map(|p| p.key.clone()).collect()
}

/// The summary of a Monte Carlo study's points (every sample, in order).
pub fn mc_summary(section: &StudySection, points: &[StudyPoint]) -> McSummary {
    let parameters: Vec<Column> = keys(section)
        .into_iter()
        .enumerate()
        .map(|(j, name)| Column {
            name,
            values: points
                .iter()
                .map(|p| p.parameters.get(j).copied().unwrap_or(f64::NAN))
                .collect(),
        })
        .collect();
    let outputs: Vec<Column> = quantities(section, points)
        .into_iter()
        .map(|(name, values)| Column {
            name: name.into(),
            values,
        })
        .collect();
    let evaluated: Vec<&StudyPoint> = points.iter().filter(|p| p.error.is_none()).collect();
    let mut requirements = Vec::new();
    if let Some(r) = &section.requirements {
        let below = |v: Option<f64>, limit: f64| v.is_some_and(|v| v < limit);
        let mut add =
            |name: &str, limit: Option<f64>, violated: &dyn Fn(&StudyPoint, f64) -> bool| {
                if let Some(limit) = limit {
                    requirements.push(RequirementSamples {
                        requirement: name.into(),
                        limit,
                        violated: evaluated.iter().map(|p| violated(p, limit)).collect(),
                    });
                }
            };
        add("flutter_speed_min", r.flutter_speed_min, &|p, l| {
            below(p.flutter.map(|f| f.0), l)
        });
        // A margin requirement fails on a loop below its limit, and on every unstable closed
        // loop (the requirements' own rule).
        let margin_violated = |margins: Option<[Option<f64>; 3]>, stable: Option<[bool; 3]>, l| {
            margins.is_some_and(|g| {
                asefin_analysis::montecarlo::spec::StudyRequirements::margin_violated(
                    l,
                    &g,
                    stable.as_ref().map(|s| s.as_slice()),
                )
            })
        };
        add("gain_margin_min_db", r.gain_margin_min_db, &|p, l| {
            margin_violated(p.gain_margin_db, p.closed_loop_stable, l)
        });
        add("phase_margin_min_deg", r.phase_margin_min_deg, &|p, l| {
            margin_violated(p.phase_margin_deg, p.closed_loop_stable, l)
        });
    }
    summarize_samples(
        points.len(),
        points.len() - evaluated.len(),
        &parameters,
        &outputs,
        requirements,
    )
}

/// The per-sample table as CSV: `sample`, the sampled keys, then the sweep's result columns.
pub fn samples_csv(section: &StudySection, points: &[StudyPoint]) -> String {
    let mut s = format!("sample,{},{RESULT_COLUMNS}\n", keys(section).join(","));
    for p in points {
        let values: Vec<String> = p.parameters.iter().map(|v| format!("{v}")).collect();
        s.push_str(&format!(
            "{},{},{}\n",
            p.value,
            values.join(","),
            result_cells(p)
        ));
    }
    s
}

/// The per-sample table as JSON: `{"parameters": [keys], "samples": [points]}` (each point's
/// `value` is its sample index and `parameters` its sampled values, in key order).
pub fn samples_json(section: &StudySection, points: &[StudyPoint]) -> serde_json::Value {
    serde_json::json!({ "parameters": keys(section), "samples": points })
}

/// Writes the Monte Carlo figures into `dir`: `mc_histogram.svg` and `mc_cdf.svg` of the flutter
/// speed (or of the first output without flutter analysis) with the requirement line, and
/// `mc_tornado.svg` of its sensitivities; returns the files written.
pub fn plot_monte_carlo(
    section: &StudySection,
    summary: &McSummary,
    points: &[StudyPoint],
    dir: &Path,
) -> Result<Vec<PathBuf>> {
    let quantities = quantities(section, points);
    let Some((name, values)) = quantities.first() else {
        return Ok(Vec::new());
    };
    let requirement = (*name == "flutter_velocity")
        .then(|| {
            section
                .requirements
                .as_ref()
                .and_then(|r| r.flutter_speed_min)
        })
        .flatten();
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let mut written = Vec::new();
    if !finite.is_empty() {
        let path = dir.join("mc_histogram.svg");
        crate::plot::statistics::write_histogram_svg(
            &path,
            &format!("{name}: {} samples", finite.len()),
            name,
            &finite,
            requirement,
        )?;
        written.push(path);
        let path = dir.join("mc_cdf.svg");
        crate::plot::statistics::write_ecdf_svg(
            &path,
            &format!("{name}: empirical CDF"),
            name,
            values,
            requirement,
        )?;
        written.push(path);
    }
    let bars: Vec<(String, f64)> = summary
        .sensitivities
        .iter()
        .filter(|s| s.output == *name)
        .filter_map(|s| s.spearman.map(|r| (s.parameter.clone(), r)))
        .collect();
    if !bars.is_empty() {
        let path = dir.join("mc_tornado.svg");
        crate::plot::statistics::write_tornado_svg(
            &path,
            &format!("Spearman rank correlation with {name}"),
            &bars,
        )?;
        written.push(path);
    }
    Ok(written)
}

//! Studies: a TOML file that sweeps one quantity of a model and runs analyses at every point,
//! in parallel on rayon through asefin-analysis's deterministic sweep runner (identical
//! results for any thread count).
//!
//! ```toml
//! [study]
//! model = "reference-fin.toml"          # relative to the study file
//! parameter = "dynamic_pressure"        # dynamic_pressure | velocity | altitude | mach |
//!                                       # any numeric model key "section.key", e.g.
//!                                       # "shaft.torsional_stiffness", "controller.kp"
//! values = [5000.0, 10000.0, 20000.0]   # or: range = { start = 5e3, stop = 4e4, count = 36 }
//! analyses = ["stability", "margins", "step", "flutter"]
//! flutter_velocities = { start = 150.0, stop = 330.0, count = 25 }   # optional, m/s
//! ```
//!
//! `kind = "monte-carlo"` samples `[[study.parameters]]` instead (`montecarlo`, outputs in
//! `mc_output`); `--shard I/N` runs a slice of either kind ([`shard`]).
//!
//! What a point is: a flight-condition sweep (dynamic pressure, velocity, altitude) reuses the
//! model's GAF and RFA (built once, before the sweep); a Mach sweep or a model-parameter sweep
//! builds the whole pipeline per point (GAF and RFA recomputed, in parallel).
//!
//! Checks: every point's model is built and checked before the sweep starts, so a bad value
//! (a negative thickness, a Mach number outside the method's range) is an input error naming
//! the point, the study file's line and the model key. A point whose analysis fails stops the
//! study with that point's error; `asefin sweep --keep-going` records it in the outputs'
//! `error` column instead and summarizes the failures at the end.
//!
//! Analyses per point: `stability` — largest real part of the eigenvalues of the hinge-held
//! aeroelastic system and of the AEM1/AEM2 closed loops; `margins` — gain and phase margins of
//! FWTF1–3; `step` — AEM1 power-limited unit-step metrics; `flutter` — first flutter crossing
//! (state space) of the point's model (model-parameter and Mach sweeps only), by the
//! eigenvalues-only first-crossing search ([`crate::analyses::first_flutter`]: the grid is
//! scanned upward and solved only up to the first crossing).

mod gains;
mod mc_output;
mod montecarlo;
mod output;
mod points;
pub mod shard;

pub use mc_output::{McSummary, mc_summary, plot_monte_carlo, samples_csv, samples_json};
pub use montecarlo::{DistributionName, MonteCarlo, ParameterSpec, StudyKind, StudyRequirements};
pub use output::{plot, to_csv};

use crate::model::{ModelError, ModelFile, TomlSource};
use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_actuator::PdController;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// An inclusive linear range of values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Range {
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values (≥ 1).
    pub count: usize,
}

/// The `[study]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySection {
    /// Model file, relative to the study file.
    pub model: PathBuf,
    /// `"sweep"` (default) or `"monte-carlo"`.
    #[serde(default, skip_serializing_if = "is_sweep")]
    pub kind: StudyKind,
    /// Swept quantity (sweeps).
    #[serde(default)]
    pub parameter: String,
    /// Values of the swept quantity (SI units, degrees only in keys ending `_deg`).
    #[serde(default)]
    pub values: Option<Vec<f64>>,
    /// A linear range instead of `values`.
    #[serde(default)]
    pub range: Option<Range>,
    /// Analyses to run at every point.
    #[serde(default = "default_analyses")]
    pub analyses: Vec<String>,
    /// Number of samples (Monte Carlo).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<usize>,
    /// Seed of the random streams (Monte Carlo; default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The random parameters `[[study.parameters]]` (Monte Carlo).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<ParameterSpec>,
    /// Correlation matrix of the parameters' normal scores (Monte Carlo; default identity).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub correlation: Option<Vec<Vec<f64>>>,
    /// The velocity grid of the `flutter` analysis \[m/s\] (`{ start, stop, count }`; default 10
    /// m/s to 1.3 × the GAF Mach speed in 120 steps). Crossings are refined by root finding, so
    /// a coarser grid over the speeds of interest makes each point cheaper.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flutter_velocities: Option<Range>,
    /// `[study.requirements]`: limits whose violation probability a Monte Carlo study reports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub requirements: Option<StudyRequirements>,
}

fn is_sweep(kind: &StudyKind) -> bool {
    *kind == StudyKind::Sweep
}

fn default_analyses() -> Vec<String> {
    vec!["stability".into()]
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    study: StudySection,
}

/// The results at one point of a study (absent analyses are `None`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyPoint {
    /// Value of the swept quantity (Monte Carlo: the sample index).
    pub value: f64,
    /// The sampled values of the Monte Carlo keys, in `[[study.parameters]]` order (empty for
    /// a sweep).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<f64>,
    /// Largest real part of the hinge-held aeroelastic eigenvalues [1/s].
    pub aeroelastic_max_real: Option<f64>,
    /// Largest real part of the AEM1 closed-loop eigenvalues [1/s].
    pub aem1_max_real: Option<f64>,
    /// Largest real part of the AEM2 closed-loop eigenvalues [1/s].
    pub aem2_max_real: Option<f64>,
    /// Gain margins of FWTF1–3 \[dB\] (`None` when there is no phase crossover).
    pub gain_margin_db: Option<[Option<f64>; 3]>,
    /// Phase margins of FWTF1–3 \[deg\].
    pub phase_margin_deg: Option<[Option<f64>; 3]>,
    /// Whether the closed loops of FWTF1–3 are stable (every closed-loop eigenvalue with
    /// Re < 0), computed with the margins: the margins of an unstable loop are no margins.
    #[serde(default)]
    pub closed_loop_stable: Option<[bool; 3]>,
    /// AEM1 power-limited unit step: settling time \[s\], overshoot [%], steady-state error [%].
    pub aem1_step: Option<(Option<f64>, f64, f64)>,
    /// First flutter crossing: speed \[m/s\], frequency \[Hz\].
    pub flutter: Option<(f64, f64)>,
    /// The error of this point, if it failed (recorded with `--keep-going`).
    pub error: Option<String>,
}

/// The outcome of [`Study::run`]: every point (a failed one with its `error`), and the failures
/// located in the study file, in point order.
#[derive(Debug)]
pub struct StudyRun {
    /// One result per swept value, in order.
    pub points: Vec<StudyPoint>,
    /// The failed points' errors ([`PipelineError::StudyPoint`]), in point order.
    pub failures: Vec<PipelineError>,
    /// The gains every point flew when the base model's are `gains = "designed"`: the design
    /// done once on the base model at its `[flight]` ([`Study::flown_gains`]); `None` for given
    /// gains, and for a study of the `[controller]`'s own keys (each point designs its own).
    pub designed_gains: Option<PdController>,
}

impl StudyRun {
    /// The points when every one succeeded, else the first failure.
    ///
    /// # Errors
    /// The first failed point's [`PipelineError::StudyPoint`].
    pub fn into_points(mut self) -> Result<Vec<StudyPoint>> {
        if self.failures.is_empty() {
            Ok(self.points)
        } else {
            Err(self.failures.swap_remove(0))
        }
    }
}

/// A study read from its file.
#[derive(Debug, Clone)]
pub struct Study {
    /// The `[study]` section.
    pub section: StudySection,
    /// The base model.
    pub model: ModelFile,
    /// The swept values (empty for a Monte Carlo study).
    pub values: Vec<f64>,
    /// The Monte Carlo keys and sampler (`kind = "monte-carlo"`).
    pub monte_carlo: Option<MonteCarlo>,
    /// SHA-256 of the study file's and the model file's text (hex), which identify the study
    /// in shard manifests.
    pub fingerprint: shard::Fingerprint,
    /// Whether the points may share the base model's doublet-lattice factors when the study
    /// leaves the aerodynamics alone (default `true`; `false` recomputes them per point, for
    /// benchmarks of the reuse).
    pub reuse_aerodynamics: bool,
    /// The study file's text, for locating its keys in errors.
    source: TomlSource,
}

/// Memory of one point's results (the point, its CSV row and JSON record) \[bytes\], for the
/// study-size check against the model's `[limits] memory_gb`.
pub(crate) const POINT_BYTES: f64 = 2048.0;

const ANALYSES: [&str; 4] = ["stability", "margins", "step", "flutter"];
const FLIGHT_PARAMETERS: [&str; 4] = ["dynamic_pressure", "velocity", "altitude", "mach"];

impl Study {
    /// Reads and checks a study file, its model and the model of every point.
    ///
    /// # Errors
    /// [`PipelineError::Model`] located in the study file for a bad `[study]` key;
    /// [`PipelineError::StudyPoint`] for a point whose model or flight condition is invalid.
    pub fn from_path(path: &Path) -> Result<Self> {
        let text = crate::pipeline::read_text(path)?;
        let source = TomlSource::new(path.display().to_string(), text.as_str());
        let file: StudyFile = toml::from_str(&text).map_err(|e| source.syntax(&e))?;
        let section = file.study;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let model = ModelFile::from_path(&base.join(&section.model)).map_err(|e| match e {
            ModelError::Io { .. } => source.invalid(
                "study",
                "model",
                section.model.display(),
                &format!("expected a readable model file ({e})"),
            ),
            other => other,
        })?;
        let model_path = base.join(&section.model);
        let fingerprint = shard::Fingerprint::new(
            &text,
            &crate::pipeline::read_text(&model_path).unwrap_or_default(),
        );
        let (values, monte_carlo) = match section.kind {
            StudyKind::Sweep => {
                montecarlo::refuse_monte_carlo_keys(&section, &source)?;
                if section.parameter.is_empty() {
                    return Err(source
                        .invalid(
                            "study",
                            "parameter",
                            "(absent)",
                            "expected `parameter = \"...\"` (the swept quantity) in a sweep, or kind = \"monte-carlo\"",
                        )
                        .into());
                }
                (Self::values_of(&section, &source, &model)?, None)
            }
            StudyKind::MonteCarlo => (
                Vec::new(),
                Some(MonteCarlo::from_section(&section, &source, &model)?),
            ),
        };
        if let Some(g) = &section.flutter_velocities {
            let bad = |key: &str, value: f64, expected: &str| {
                source.invalid("study.flutter_velocities", key, value, expected)
            };
            if !(g.start.is_finite() && g.start > 0.0) {
                return Err(bad("start", g.start, "expected a finite velocity > 0 m/s").into());
            }
            if !(g.stop.is_finite() && g.stop > g.start) {
                return Err(bad("stop", g.stop, "expected a finite velocity above start").into());
            }
            if !(2..=crate::analyses::MAX_VELOCITY_POINTS).contains(&g.count) {
                return Err(bad(
                    "count",
                    g.count as f64,
                    &format!(
                        "expected 2 to {} velocities",
                        crate::analyses::MAX_VELOCITY_POINTS
                    ),
                )
                .into());
            }
        }
        for (i, a) in section.analyses.iter().enumerate() {
            if !ANALYSES.contains(&a.as_str()) {
                return Err(source
                    .invalid(
                        "study",
                        &format!("analyses[{i}]"),
                        a,
                        &format!("expected one of {}", ANALYSES.join(", ")),
                    )
                    .into());
            }
        }
        let study = Self {
            section,
            model,
            values,
            monte_carlo,
            fingerprint,
            reuse_aerodynamics: true,
            source,
        };
        study.check_points()?;
        Ok(study)
    }

    /// The swept values of `values` or `range`, checked (finite, at least one, a study size
    /// within the model's memory limit).
    fn values_of(
        section: &StudySection,
        source: &TomlSource,
        model: &ModelFile,
    ) -> Result<Vec<f64>, ModelError> {
        let values = match (&section.values, &section.range) {
            (Some(v), None) => {
                if v.is_empty() {
                    return Err(source.invalid(
                        "study",
                        "values",
                        "[]",
                        "expected at least one value to sweep",
                    ));
                }
                if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                    return Err(source.invalid(
                        "study",
                        &format!("values[{i}]"),
                        v[i],
                        "expected a finite number",
                    ));
                }
                v.clone()
            }
            (None, Some(r)) => {
                for (key, x) in [("start", r.start), ("stop", r.stop)] {
                    if !x.is_finite() {
                        return Err(source.invalid(
                            "study.range",
                            key,
                            x,
                            "expected a finite number",
                        ));
                    }
                }
                if r.count == 0 {
                    return Err(source.invalid(
                        "study.range",
                        "count",
                        0,
                        "expected at least 1 point",
                    ));
                }
                let bytes = r.count as f64 * POINT_BYTES;
                if bytes > model.limits.memory_gb * 1e9 {
                    return Err(source.invalid(
                        "study.range",
                        "count",
                        r.count,
                        &format!(
                            "expected a study within the model's [limits] memory_gb = {}: {} points need about {} of results",
                            model.limits.memory_gb,
                            r.count,
                            asefin_core::cost::format_bytes(bytes)
                        ),
                    ));
                }
                (0..r.count)
                    .map(|i| {
                        if r.count == 1 {
                            r.start
                        } else {
                            r.start + (r.stop - r.start) * i as f64 / (r.count - 1) as f64
                        }
                    })
                    .collect()
            }
            (Some(_), Some(_)) => {
                return Err(source.invalid(
                    "study",
                    "range",
                    "(given with values)",
                    "expected exactly one of `values` and `range`",
                ));
            }
            (None, None) => {
                return Err(source.invalid(
                    "study",
                    "values",
                    "(absent)",
                    "expected `values = [...]` or `range = { start, stop, count }`",
                ));
            }
        };
        Ok(values)
    }

    /// Whether the swept parameter is a flight condition of the shared pipeline.
    fn is_flight_sweep(&self) -> bool {
        matches!(
            self.section.parameter.as_str(),
            "dynamic_pressure" | "velocity" | "altitude"
        )
    }

    /// Checks every point before the sweep: its flight condition (flight sweeps) or its model
    /// (Mach and model-parameter sweeps), and the study's total work against the model's limit.
    fn check_points(&self) -> Result<()> {
        if let Some(mc) = &self.monte_carlo {
            return self.check_samples(mc);
        }
        let parameter = self.section.parameter.as_str();
        if !FLIGHT_PARAMETERS.contains(&parameter) {
            // The key must exist (and be numeric): one error, not one per point.
            if let Err(e @ ModelError::Syntax { .. }) =
                self.model.with_value(parameter, self.values[0])
            {
                return Err(self
                    .source
                    .invalid(
                        "study",
                        "parameter",
                        parameter,
                        &format!(
                            "expected one of {} or a numeric \"section.key\" of the model file ({e})",
                            FLIGHT_PARAMETERS.join(", ")
                        ),
                    )
                    .into());
            }
        }
        let mut work = 0.0;
        for (i, &value) in self.values.iter().enumerate() {
            let checked = if self.is_flight_sweep() {
                self.flight_condition(value).map(|_| ())
            } else {
                self.point_model(value).map(|m| work += m.cost().flops)
            };
            checked.map_err(|e| self.point_error(i, e))?;
        }
        self.check_work(work)
    }

    /// The study's total estimated work `work` [flop] against the model's limit.
    fn check_work(&self, work: f64) -> Result<()> {
        let limit = self.model.limits.work_gflop * 1e9;
        if work > limit {
            let (section, key) = self.values_key();
            return Err(self
                .source
                .invalid(
                    section,
                    key,
                    format!("[{} points]", self.point_count()),
                    &format!(
                        "expected a study within the model's [limits] work_gflop = {}: every point rebuilds the model, about {:.0} Gflop in all",
                        self.model.limits.work_gflop,
                        work / 1e9
                    ),
                )
                .into());
        }
        Ok(())
    }

    /// The study key that holds the values (`values`, `range.count` or `samples`).
    fn values_key(&self) -> (&'static str, &'static str) {
        if self.monte_carlo.is_some() {
            ("study", "samples")
        } else if self.section.range.is_some() {
            ("study.range", "count")
        } else {
            ("study", "values")
        }
    }

    /// The error of point `index`, located at its value in the study file.
    pub fn point_error(&self, index: usize, error: PipelineError) -> PipelineError {
        let key = if self.monte_carlo.is_some() {
            "study.samples".to_string()
        } else if self.section.range.is_some() {
            "study.range".to_string()
        } else {
            format!("study.values[{index}]")
        };
        let location = match self.source.key_position(&key) {
            Some((line, column)) => format!("{}:{line}:{column}: {key}", self.source.file_name),
            None => format!("{}: {key}", self.source.file_name),
        };
        PipelineError::StudyPoint {
            location,
            point: index + 1,
            count: self.point_count(),
            parameter: if self.monte_carlo.is_some() {
                "sample".into()
            } else {
                self.section.parameter.clone()
            },
            value: if self.monte_carlo.is_some() {
                index as f64
            } else {
                self.values.get(index).copied().unwrap_or(f64::NAN)
            },
            source: Box::new(error),
        }
    }

    /// The model of a Mach or model-parameter point (checked).
    fn point_model(&self, value: f64) -> Result<ModelFile> {
        if self.section.parameter == "mach" {
            let mut m = self.model.with_value("aero.mach", value)?;
            if m.flight.as_ref().is_some_and(|f| f.mach.is_some()) {
                m = m.with_value("flight.mach", value)?;
            }
            Ok(m)
        } else {
            Ok(self.model.with_value(&self.section.parameter, value)?)
        }
    }

    fn wants(&self, analysis: &str) -> bool {
        self.section.analyses.iter().any(|a| a == analysis)
    }

    /// Number of points: swept values, or Monte Carlo samples.
    pub fn point_count(&self) -> usize {
        self.monte_carlo
            .as_ref()
            .map_or(self.values.len(), |mc| mc.samples)
    }

    /// Runs the study in parallel; `progress` receives the number of finished points.
    ///
    /// # Errors
    /// A failure of the shared stages of a flight sweep (modes, GAF, RFA), which every point
    /// needs; the failures of single points are in [`StudyRun::failures`].
    pub fn run(&self, progress: Option<asefin_analysis::Progress<'_>>) -> Result<StudyRun> {
        self.run_range(0..self.point_count(), progress)
    }

    /// Runs the points `range` (0-based, within [`Study::point_count`]) in parallel: one slice
    /// of a sharded study ([`shard::ShardSpec::range`]); the points are those of the whole
    /// study, in order.
    ///
    /// # Errors
    /// As [`Study::run`].
    pub fn run_range(
        &self,
        range: std::ops::Range<usize>,
        progress: Option<asefin_analysis::Progress<'_>>,
    ) -> Result<StudyRun> {
        let mut run = StudyRun {
            points: Vec::with_capacity(range.len()),
            failures: Vec::new(),
            designed_gains: None,
        };
        if range.is_empty() {
            return Ok(run);
        }
        let shared = Pipeline::new(self.model.clone());
        run.designed_gains = self.flown_gains(&shared)?;
        let gains = run.designed_gains;
        let flight_sweep = self.is_flight_sweep();
        if flight_sweep {
            // Build the modes, GAF, RFA and aeroelastic model once, before the parallel sweep.
            shared.aeroelastic_model()?;
        }
        let aero = self.shared_aerodynamics(&shared)?;
        let indices: Vec<usize> = range.collect();
        let results = asefin_analysis::run_sweep(
            &indices,
            |&i| {
                if let Some(mc) = &self.monte_carlo {
                    self.sample_point(mc, i, gains, aero.as_ref())
                } else if flight_sweep {
                    self.flight_point(&shared, self.values[i])
                } else {
                    self.point_model(self.values[i]).and_then(|m| {
                        self.model_point(gains::flying(m, gains), self.values[i], aero.as_ref())
                    })
                }
                .map_err(|e| self.point_error(i, e))
            },
            progress,
        )?;
        for (&i, result) in indices.iter().zip(results) {
            match result {
                Ok(point) => run.points.push(point),
                Err(e) => {
                    let mut point = empty(self.values.get(i).copied().unwrap_or(i as f64));
                    if let Some(mc) = &self.monte_carlo {
                        point.parameters = mc.sample(i);
                    }
                    point.error = Some(e.to_string());
                    run.points.push(point);
                    run.failures.push(e);
                }
            }
        }
        Ok(run)
    }
}

fn empty(value: f64) -> StudyPoint {
    StudyPoint {
        value,
        parameters: Vec::new(),
        aeroelastic_max_real: None,
        aem1_max_real: None,
        aem2_max_real: None,
        gain_margin_db: None,
        phase_margin_deg: None,
        closed_loop_stable: None,
        aem1_step: None,
        flutter: None,
        error: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn study_file(dir: &Path, body: &str) -> PathBuf {
        let path = dir.join("study.toml");
        std::fs::write(&path, body).unwrap();
        path
    }

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("asefin-study-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn model_path() -> String {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/reference-fin.toml")
            .display()
            .to_string()
    }

    #[test]
    fn unknown_parameter_is_refused_before_the_sweep() {
        let d = tmp("unknown");
        let p = study_file(
            &d,
            &format!(
                "[study]\nmodel = \"{}\"\nparameter = \"shaft.stiffness\"\nvalues = [1.0]\n",
                model_path()
            ),
        );
        let e = Study::from_path(&p).unwrap_err().to_string();
        assert!(e.contains("study.parameter: got shaft.stiffness"), "{e}");
        assert!(e.contains("study.toml:3:13"), "{e}");
    }

    #[test]
    fn empty_values_are_refused() {
        let d = tmp("empty");
        let p = study_file(
            &d,
            &format!(
                "[study]\nmodel = \"{}\"\nparameter = \"velocity\"\nvalues = []\n",
                model_path()
            ),
        );
        let e = Study::from_path(&p).unwrap_err().to_string();
        assert!(
            e.contains("study.toml:4:10: study.values: got [] (expected at least one value"),
            "{e}"
        );
    }

    /// A model-parameter point equals the model file with that key edited by hand: the
    /// shaft-torsion sweep value reaches the finite-element model (hinge-held eigenvalues
    /// differ between two stiffnesses, and equal those of a pipeline built directly). Each
    /// point solves the modes once, although it runs the aeroelastic model, both coupled loops
    /// and the flutter analysis; the study's base pipeline solves the base model's modes once
    /// more, for both the gains it designs and its shared aerodynamics' structural grid
    /// (`Pipeline::dlm_factors`).
    #[test]
    fn model_parameter_points_rebuild_the_model() {
        let builds = crate::pipeline::tests::modal_builds_of(model_parameter_points);
        assert_eq!(
            builds, 4,
            "two study points, the shared aerodynamics' grid and one direct pipeline"
        );
    }

    /// A flight-condition study (three dynamic pressures) solves the modes once for all points.
    #[test]
    fn flight_points_share_one_modal_model() {
        let d = tmp("flight-count");
        let p = study_file(
            &d,
            &format!(
                "[study]\nmodel = \"{}\"\nparameter = \"dynamic_pressure\"\nvalues = [1.0e4, 2.0e4, 3.0e4]\nanalyses = [\"stability\"]\n",
                model_path()
            ),
        );
        let study = Study::from_path(&p).unwrap();
        let builds = crate::pipeline::tests::modal_builds_of(|| {
            let points = study.run(None).unwrap().into_points().unwrap();
            assert!(
                points
                    .iter()
                    .all(|p| p.error.is_none() && p.aem1_max_real.is_some())
            );
        });
        assert_eq!(builds, 1);
    }

    fn model_parameter_points() {
        let d = tmp("param");
        let p = study_file(
            &d,
            &format!(
                "[study]\nmodel = \"{}\"\nparameter = \"shaft.torsional_stiffness\"\nvalues = [300.0, 600.0]\nanalyses = [\"stability\", \"flutter\"]\n",
                model_path()
            ),
        );
        let study = Study::from_path(&p).unwrap();
        let points = study.run(None).unwrap().into_points().unwrap();
        let a = points[0].aeroelastic_max_real.unwrap();
        let b = points[1].aeroelastic_max_real.unwrap();
        assert!(a != b);
        let mut m = study.model.clone();
        m.shaft.as_mut().unwrap().torsional_stiffness = 600.0;
        let direct = Pipeline::new(m);
        let poles = asefin_statespace::poles(&direct.aeroelastic().unwrap()).unwrap();
        let max = poles.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        assert!((max - b).abs() <= 1e-9 * max.abs().max(1.0), "{max} vs {b}");
    }
}

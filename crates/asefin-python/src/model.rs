//! `asefin._native.NativeModel`: one model file and its pipeline (modes, GAF, RFA and the
//! aeroelastic model computed once and shared by every analysis of the model), and the
//! analyses of the command line on it. Each method returns `(json, arrays)`: `json` the text
//! the matching `asefin … --json` command prints (the same `serde` types), `arrays` the
//! numeric tables ([`crate::arrays`]).

use crate::arrays::Arrays;
use crate::errors;
use asefin::Pipeline;
use asefin::analyses::{self, VelocityGrid};
use asefin::model::ModelFile;
use asefin::report::ModesReport;
use asefin_actuator::topology::Topology;
use asefin_aero::dlm::DlmFactors;
use asefin_analysis::{DampingConvention, FlutterMethod};
use asefin_core::c64;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

/// A result for the Python half: the JSON text and the tables.
type Native<'py> = (String, Bound<'py, PyDict>);

/// Doublet-lattice factors shared by a model and the models `with_values` makes of it.
type SharedFactors = Arc<OnceLock<Option<Arc<DlmFactors>>>>;

/// One model and its cached pipeline (immutable: `with_values` makes a new one).
#[pyclass(frozen, module = "asefin._native")]
pub struct NativeModel {
    pipeline: Arc<Pipeline>,
    /// The doublet-lattice LU factors of the first model of a `with_values` family, built on
    /// the first `with_values` and handed to every model made from it: the pipeline uses them
    /// only when they belong to its boxes, Mach number and reduced frequencies
    /// ([`Pipeline::with_dlm_factors`]), as a study's points do.
    factors: SharedFactors,
}

/// `value` as JSON text, or an `AnalysisError`.
fn json(py: Python<'_>, value: &impl serde::Serialize) -> PyResult<String> {
    serde_json::to_string(value).map_err(|e| errors::analysis_error(py, e))
}

/// A JSON value of the user's dict as a TOML value, naming the key of a value TOML cannot hold;
/// a member set to `null` (Python's `None`) is left out.
fn to_toml(value: serde_json::Value, key: &str) -> Result<toml::Value, String> {
    use serde_json::Value as J;
    Ok(match value {
        J::Null => {
            return Err(format!(
                "{key}: None is not a value of a list (expected a number, text or table)"
            ));
        }
        J::Bool(b) => toml::Value::Boolean(b),
        J::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => toml::Value::Integer(i),
            (None, Some(f)) => toml::Value::Float(f),
            (None, None) => return Err(format!("{key}: {n} is out of range")),
        },
        J::String(s) => toml::Value::String(s),
        J::Array(items) => toml::Value::Array(
            items
                .into_iter()
                .enumerate()
                .map(|(i, v)| to_toml(v, &format!("{key}[{i}]")))
                .collect::<Result<_, _>>()?,
        ),
        // A key set to None is a key left out (its default, or the missing-key error).
        J::Object(map) => toml::Value::Table(
            map.into_iter()
                .filter(|(_, v)| !v.is_null())
                .map(|(k, v)| {
                    let path = if key.is_empty() {
                        k.clone()
                    } else {
                        format!("{key}.{k}")
                    };
                    to_toml(v, &path).map(|v| (k, v))
                })
                .collect::<Result<_, _>>()?,
        ),
    })
}

impl NativeModel {
    fn new(model: ModelFile) -> Self {
        Self {
            pipeline: Arc::new(Pipeline::new(model)),
            factors: Arc::default(),
        }
    }

    /// The factors of this family (built once, outside the GIL), when the model computes a
    /// doublet-lattice GAF; `None` otherwise or when they cannot be built (the pipeline then
    /// computes, and reports, on its own).
    fn shared_factors(&self) -> Option<Arc<DlmFactors>> {
        self.factors
            .get_or_init(|| {
                let model = self.pipeline.model();
                let dlm = model
                    .aero
                    .as_ref()
                    .is_some_and(asefin::model::AeroSection::is_computed_doublet_lattice);
                dlm.then(|| self.pipeline.dlm_factors().ok().map(Arc::new))
                    .flatten()
            })
            .clone()
    }

    /// Runs `f` on the pipeline with the GIL released; a pipeline error becomes the Python
    /// exception.
    fn compute<'a, T: Send>(
        &'a self,
        py: Python<'_>,
        f: impl FnOnce(&'a Pipeline) -> asefin::pipeline::Result<T> + Send,
    ) -> PyResult<T> {
        let pipeline: &'a Pipeline = &self.pipeline;
        py.detach(|| f(pipeline))
            .map_err(|e| errors::pipeline_error(py, &e))
    }
}

#[pymethods]
impl NativeModel {
    /// Reads and checks the model file at `path`.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let model = py
            .detach(|| ModelFile::from_path(&path))
            .map_err(|e| errors::model_error(py, &e))?;
        Ok(Self::new(model))
    }

    /// Parses and checks model-file text `text`, named `file_name` in errors, its relative
    /// paths resolved against `base_dir`.
    #[staticmethod]
    fn from_toml_text(
        py: Python<'_>,
        text: &str,
        file_name: &str,
        base_dir: PathBuf,
    ) -> PyResult<Self> {
        let model = ModelFile::from_toml_str_in(text, file_name, &base_dir)
            .map_err(|e| errors::model_error(py, &e))?;
        Ok(Self::new(model))
    }

    /// The model of the dict given as JSON text `json_text` (the schema of the model file,
    /// one table per section), named `file_name` in errors: written as TOML and read as a
    /// model file is, so the checks and their errors are the file's.
    #[staticmethod]
    fn from_json(
        py: Python<'_>,
        json_text: &str,
        file_name: &str,
        base_dir: PathBuf,
    ) -> PyResult<Self> {
        let bad = |message: String| {
            errors::input_error(
                py,
                errors::InputParts {
                    text: format!("{file_name}: {message}"),
                    file: Some(file_name.into()),
                    key: message.split_once(':').map(|(k, _)| k.to_string()),
                    message: message
                        .split_once(": ")
                        .map_or(message.clone(), |(_, m)| m.to_string()),
                    ..Default::default()
                },
            )
        };
        let value: serde_json::Value =
            serde_json::from_str(json_text).map_err(|e| bad(format!("model: {e}")))?;
        if !value.is_object() {
            return Err(bad("model: expected a dict of sections".into()));
        }
        let table = to_toml(value, "").map_err(bad)?;
        let text = toml::to_string(&table).map_err(|e| bad(format!("model: {e}")))?;
        Self::from_toml_text(py, &text, file_name, base_dir)
    }

    /// This model with each numeric key of `values` (`("shaft.torsional_stiffness", 200.0)`,
    /// in order) set and the model checked again.
    fn with_values(&self, py: Python<'_>, values: Vec<(String, f64)>) -> PyResult<Self> {
        let (model, factors) = py
            .detach(|| {
                let model = values
                    .iter()
                    .try_fold(self.pipeline.model().clone(), |m, (key, value)| {
                        m.with_value(key, *value)
                    })?;
                Ok((model, self.shared_factors()))
            })
            .map_err(|e| errors::model_error(py, &e))?;
        let mut pipeline = Pipeline::new(model);
        if let Some(f) = factors {
            pipeline = pipeline.with_dlm_factors(f);
        }
        Ok(Self {
            pipeline: Arc::new(pipeline),
            factors: Arc::clone(&self.factors),
        })
    }

    /// The value of the numeric key `key`.
    fn value_of(&self, py: Python<'_>, key: &str) -> PyResult<f64> {
        self.pipeline
            .model()
            .value_of(key)
            .map_err(|e| errors::model_error(py, &e))
    }

    /// The model's plausibility warnings, one line each.
    fn warnings(&self) -> Vec<String> {
        self.pipeline.model().warnings().to_vec()
    }

    /// The file name used in errors.
    fn file_name(&self) -> String {
        self.pipeline.model().file_name.clone()
    }

    /// The checked model as JSON (every section, defaults filled in; absent optional keys
    /// left out, so the text is a valid model for `from_json`).
    fn model_json(&self, py: Python<'_>) -> PyResult<String> {
        let mut value = serde_json::to_value(self.pipeline.model())
            .map_err(|e| errors::analysis_error(py, e))?;
        strip_nulls(&mut value);
        json(py, &value)
    }

    /// `asefin modes --json` and the modal tables.
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Native<'py>> {
        let (report, modal) = self.compute(py, |p| {
            let modal = p.modal()?;
            let report = ModesReport::new(modal).with_fin(p.fin_summary()?);
            Ok((report, modal))
        })?;
        let arrays = Arrays::new(py);
        arrays.mat("mass", modal.modal_mass())?;
        arrays.mat("stiffness", modal.modal_stiffness())?;
        arrays.mat("damping", modal.modal_damping())?;
        arrays.mat("shape_w", &modal.shape_w())?;
        arrays.mat("shape_dw_dx", &modal.shape_dw_dx())?;
        arrays.mat("shape_dw_dy", &modal.shape_dw_dy())?;
        let grids: Vec<f64> = modal.grid_positions().into_iter().flatten().collect();
        arrays.f64("grid_positions", &grids, &[grids.len() / 3, 3])?;
        let names = modal.mode_names().join("\n");
        let arrays = arrays.into_dict();
        arrays.set_item("mode_names", names)?;
        arrays.set_item("hinge_mode", modal.hinge_mode_index())?;
        Ok((json(py, &report)?, arrays))
    }

    /// `asefin gaf --json` (the table's JSON) and Q(k) as a complex table.
    fn gaf<'py>(&self, py: Python<'py>) -> PyResult<Native<'py>> {
        let (text, table) = self.compute(py, |p| {
            let table = p.gaf()?;
            Ok((table.to_json_string(), table))
        })?;
        let arrays = Arrays::new(py);
        let n = table.mode_count();
        arrays.f64(
            "reduced_frequencies",
            &table.reduced_frequencies,
            &[table.reduced_frequencies.len()],
        )?;
        arrays.c64_stack("q", &table.matrices, n)?;
        Ok((text, arrays.into_dict()))
    }

    /// `asefin rfa --json` (the fit's summary), the fit's coefficients as JSON and Q̂(ik) of
    /// the fit at the table's reduced frequencies beside the table's Q(k).
    fn rfa<'py>(&self, py: Python<'py>) -> PyResult<(String, String, Bound<'py, PyDict>)> {
        let (summary, fit, k, q_table, q_fit) = self.compute(py, |p| {
            let fit = p.rfa()?;
            let table = p.gaf()?;
            let approx = fit.approximation();
            let q_fit: Vec<_> = table
                .reduced_frequencies
                .iter()
                .map(|&k| approx.evaluate(c64::new(0.0, k)))
                .collect();
            Ok((
                asefin::report::rfa::summary(approx),
                fit.clone(),
                table.reduced_frequencies.clone(),
                table.matrices.clone(),
                q_fit,
            ))
        })?;
        let n = q_table.first().map_or(0, |q| q.nrows());
        let arrays = Arrays::new(py);
        arrays.f64("reduced_frequencies", &k, &[k.len()])?;
        arrays.c64_stack("q_table", &q_table, n)?;
        arrays.c64_stack("q_fit", &q_fit, n)?;
        Ok((json(py, &summary)?, json(py, &fit)?, arrays.into_dict()))
    }

    /// `asefin flutter --json` with the same options, and the V-g-f tables of the branches.
    #[pyo3(signature = (method, v_min, v_max, points, damping))]
    fn flutter<'py>(
        &self,
        py: Python<'py>,
        method: &str,
        v_min: Option<f64>,
        v_max: Option<f64>,
        points: Option<usize>,
        damping: &str,
    ) -> PyResult<Native<'py>> {
        let method = match method {
            "state-space" => FlutterMethod::StateSpace,
            "pk" => FlutterMethod::Pk,
            other => {
                return Err(errors::bad_argument(
                    py,
                    "method",
                    &format!("{other:?}"),
                    "expected \"state-space\" or \"pk\"",
                ));
            }
        };
        let damping = match damping {
            "asefin" => DampingConvention::Asefin,
            "nastran" => DampingConvention::Nastran,
            other => {
                return Err(errors::bad_argument(
                    py,
                    "damping",
                    &format!("{other:?}"),
                    "expected \"asefin\" or \"nastran\"",
                ));
            }
        };
        let result = self.compute(py, |p| {
            VelocityGrid::check_options(v_min, v_max, points)?;
            let defaults = VelocityGrid::default_for(p)?;
            let velocities = VelocityGrid::from_options(defaults, v_min, v_max, points)?;
            let result = analyses::flutter(p, method, &velocities)?;
            let semichord = p.reference_semichord_of_gaf()?;
            let result = result.with_damping_convention(damping, Some(semichord));
            let report = asefin::report::FlutterJson::of_sweep(p, &result, &velocities)?;
            Ok((result, report))
        })?;
        let (result, report) = result;
        let text = json(py, &report)?;
        let arrays = Arrays::new(py);
        let nb = result.branches.len();
        let nv = result.branches.first().map_or(0, |b| b.points.len());
        if let Some(first) = result.branches.first() {
            let column = |f: fn(&asefin_analysis::BranchPoint) -> f64| -> Vec<f64> {
                first.points.iter().map(f).collect()
            };
            arrays.f64("velocity", &column(|p| p.velocity), &[nv])?;
            arrays.f64("dynamic_pressure", &column(|p| p.dynamic_pressure), &[nv])?;
            arrays.f64("mach", &column(|p| p.mach), &[nv])?;
        }
        let table = |f: fn(&asefin_analysis::BranchPoint) -> f64| -> Vec<f64> {
            result
                .branches
                .iter()
                .flat_map(|b| b.points.iter().map(f))
                .collect()
        };
        arrays.f64("damping", &table(|p| p.damping), &[nb, nv])?;
        arrays.f64("frequency_hz", &table(|p| p.frequency_hz), &[nb, nv])?;
        arrays.f64(
            "reduced_frequency",
            &table(|p| p.reduced_frequency.unwrap_or(f64::NAN)),
            &[nb, nv],
        )?;
        let eigenvalues: Vec<c64> = result
            .branches
            .iter()
            .flat_map(|b| b.points.iter().map(|p| p.eigenvalue()))
            .collect();
        arrays.c64("eigenvalue", &eigenvalues, &[nb, nv])?;
        let labels: Vec<&str> = result.branches.iter().map(|b| b.mode.as_str()).collect();
        let arrays = arrays.into_dict();
        arrays.set_item("branches", labels)?;
        Ok((text, arrays))
    }

    /// `asefin margins --json` (the three loops), and each loop's closed-loop poles.
    fn margins<'py>(&self, py: Python<'py>) -> PyResult<Native<'py>> {
        let reports = self.compute(py, analyses::loop_margins)?;
        let arrays = Arrays::new(py);
        for r in &reports {
            let poles = &r.stability.closed_loop_poles;
            arrays.c64(&r.name, poles, &[poles.len()])?;
        }
        Ok((json(py, &reports)?, arrays.into_dict()))
    }

    /// `asefin step --json` (the summary) with the same options, and the time history.
    #[pyo3(signature = (topology, amplitude_deg, limited, duration, sample))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        topology: &str,
        amplitude_deg: f64,
        limited: bool,
        duration: f64,
        sample: f64,
    ) -> PyResult<Native<'py>> {
        let topology = match topology {
            "rigid" => Topology::Rigid,
            "aem1" => Topology::Aem1,
            "aem2" => Topology::Aem2,
            other => {
                return Err(errors::bad_argument(
                    py,
                    "topology",
                    &format!("{other:?}"),
                    "expected \"rigid\", \"aem1\" or \"aem2\"",
                ));
            }
        };
        let positive = |key: &str, v: f64, what: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(errors::bad_argument(py, key, &v.to_string(), what))
            }
        };
        if !amplitude_deg.is_finite() {
            return Err(errors::bad_argument(
                py,
                "amplitude_deg",
                &amplitude_deg.to_string(),
                "expected a finite command angle in degrees",
            ));
        }
        positive(
            "duration",
            duration,
            "expected a positive simulated time in s",
        )?;
        positive(
            "sample",
            sample,
            "expected a positive output sample interval in s",
        )?;
        let request = analyses::StepRequest {
            limited,
            duration,
            sample,
            ..analyses::StepRequest::new(topology, amplitude_deg.to_radians())
        };
        let response = self.compute(py, |p| analyses::step_response(p, &request))?;
        let arrays = Arrays::new(py);
        let n = response.history.len();
        arrays.f64("time", &response.history.time, &[n])?;
        for s in &response.history.signals {
            arrays.f64(&format!("signal/{}", s.name), &s.values, &[s.values.len()])?;
        }
        let names: Vec<&str> = response.history.names();
        let arrays = arrays.into_dict();
        arrays.set_item("signals", names)?;
        arrays.set_item("fed_back", topology.fed_back_signal())?;
        Ok((json(py, &response.summary)?, arrays))
    }
}

/// Removes `null` members (absent optional keys) of a serialized model, so that the model's
/// JSON is itself a valid model.
fn strip_nulls(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(map) => {
            map.retain(|_, x| !x.is_null());
            map.values_mut().for_each(strip_nulls);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_nulls),
        _ => {}
    }
}

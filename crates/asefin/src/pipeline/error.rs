//! The errors of the pipeline: which stage failed, and whether it is the user's input (exit
//! code 2 on the command line) or an analysis that ran and failed (exit code 1).

use crate::model::ModelError;
use thiserror::Error;

/// Errors of the pipeline: a model-file error, or the error of one stage (named).
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum PipelineError {
    /// The model file is invalid.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The structural model or modal import failed.
    #[error("structure/modes: {0}")]
    Modal(#[from] asefin_modal::ModalError),
    /// The aerodynamics or GAF import failed.
    #[error("aerodynamics: {0}")]
    Dlm(#[from] asefin_aero::AeroError),
    /// The rational function approximation failed.
    #[error("rational function approximation: {0}")]
    Rfa(#[from] asefin_rfa::RfaError),
    /// The state-space assembly or LTI algebra failed.
    #[error("state space: {0}")]
    StateSpace(#[from] asefin_statespace::StateSpaceError),
    /// The actuator model failed.
    #[error("actuator: {0}")]
    Actuator(#[from] asefin_actuator::ActuatorError),
    /// A shared operation (flight condition, atmosphere, linear algebra) failed.
    #[error("{0}")]
    Core(#[from] asefin_core::CoreError),
    /// The time simulation failed.
    #[error("simulation: {0}")]
    Sim(#[from] asefin_sim::SimError),
    /// An analysis failed.
    #[error("analysis: {0}")]
    Analysis(#[from] asefin_analysis::AnalysisError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] crate::plot::PlotError),
    /// Two ingredients do not fit together (e.g. an imported GAF with another mode count).
    #[error("{0}")]
    Inconsistent(String),
    /// A file named in the model could not be read or written.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// An imported modal or GAF JSON file is malformed or does not fit the model.
    #[error("{path}: {message}")]
    Import {
        /// The JSON file.
        path: String,
        /// What is wrong, naming the field.
        message: String,
    },
    /// One point of a study failed (its model, flight condition or analysis), located at its
    /// value in the study file.
    #[error("{location}: point {point} of {count} ({parameter} = {value}): {source}")]
    StudyPoint {
        /// `study.toml:LINE:COLUMN: study.values[i]` (or `study.range`).
        location: String,
        /// 1-based point number.
        point: usize,
        /// Number of points of the study.
        count: usize,
        /// The swept parameter.
        parameter: String,
        /// The point's value.
        value: f64,
        /// What failed.
        source: Box<PipelineError>,
    },
    /// A stage ran out of memory inside a dependency (an allocation failure that the resource
    /// estimate did not foresee).
    #[error(
        "{stage}: out of memory ({message}; the model's estimated peak is {estimate}, [limits] memory_gb = {limit_gb}): reduce the mesh, the panel counts or the reduced frequencies"
    )]
    OutOfMemory {
        /// The stage, e.g. `structure/modes`.
        stage: &'static str,
        /// The dependency's message.
        message: String,
        /// The model's estimated peak memory, as text.
        estimate: String,
        /// The model's memory limit \[GB\].
        limit_gb: f64,
    },
    /// A command-line option has a value outside its range.
    #[error("{option} {value}: {expected}")]
    InvalidOption {
        /// The option, e.g. `--v-min`.
        option: String,
        /// The value given, as text.
        value: String,
        /// What would be accepted.
        expected: String,
    },
}

impl From<asefin_nastran::NastranError> for PipelineError {
    /// A deck's error: the doublet lattice's and the analysis' as those stages' errors, a
    /// reader's or the solution's refusal as the user's input (its message names the file).
    fn from(e: asefin_nastran::NastranError) -> Self {
        match e {
            asefin_nastran::NastranError::Aero(e) => Self::Dlm(e),
            asefin_nastran::NastranError::Analysis(e) => Self::Analysis(e),
            e => Self::Inconsistent(e.to_string()),
        }
    }
}

impl PipelineError {
    /// Whether the error is the user's input (a model, study or JSON file, a command-line
    /// option, a missing file) rather than an analysis that ran and failed: the command line
    /// exits with 2 for the first and 1 for the second.
    pub fn is_input(&self) -> bool {
        match self {
            Self::StudyPoint { source, .. } => source.is_input(),
            _ => matches!(
                self,
                Self::Model(_)
                    | Self::File { .. }
                    | Self::Import { .. }
                    | Self::InvalidOption { .. }
                    | Self::Inconsistent(_)
            ),
        }
    }
}

/// The text of a panic's payload (a `&str` or `String` message), if it has one: what the
/// allocation guard and the binary's panic report read.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> Option<String> {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
}

/// Whether a panic message is a dependency's report of a failed allocation.
pub(super) fn is_allocation_failure(message: &str) -> bool {
    [
        "AllocError",
        "capacity overflow",
        "memory allocation",
        "TryReserveError",
    ]
    .iter()
    .any(|m| message.contains(m))
}

/// The [`PipelineError::Import`] of the JSON file `path`.
pub(super) fn import_error(path: &std::path::Path, error: impl std::fmt::Display) -> PipelineError {
    PipelineError::Import {
        path: path.display().to_string(),
        message: error.to_string().replace('\n', "; "),
    }
}

//! The subcommands of the `asefin` binary, one module each: each reads its input through the
//! [`asefin`] facade, prints a table (or JSON with `--json`) and, with `--out DIR`, writes
//! files (JSON, CSV, SVG figures of [`asefin::plot`]) into DIR. The helpers they share are
//! here: output options, the error kinds and their exit codes, printing that survives a
//! closed pipe, and the output directory ([`OutputDir`]: atomic files, manifest last).

pub mod actuator;
pub mod aero;
pub mod bode;
pub mod check;
pub mod envelope;
pub mod export;
pub mod flutter;
pub mod gaf;
pub mod lco;
pub mod margins;
pub mod merge;
pub mod modes;
pub mod rfa;
pub mod step;
pub mod sweep;

use asefin::PipelineError;
use asefin::model::ModelError;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Output options shared by the commands.
#[derive(clap::Args, Clone)]
pub struct Output {
    /// Print JSON on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also write files (JSON, CSV, SVG plots) into this directory; `manifest.json` is
    /// written last and lists every file of a complete run.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Why a command stopped.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: a model, study or JSON file, an option, a missing file (exit code 2).
    Input(String),
    /// An analysis ran and failed, or an output could not be written (exit code 1).
    Analysis(String),
    /// stdout was closed by its reader (`asefin … | head`): stop quietly.
    BrokenPipe,
}

impl CliError {
    /// The process exit code: 2 bad input, 1 failed analysis, 0 for a closed pipe (the reader
    /// asked for no more).
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Input(_) => 2,
            Self::Analysis(_) => 1,
            Self::BrokenPipe => 0,
        }
    }

    /// The one-line message printed after `error: ` (none for a closed pipe).
    pub fn message(&self) -> Option<String> {
        match self {
            Self::Input(m) | Self::Analysis(m) => Some(m.replace('\n', "; ")),
            Self::BrokenPipe => None,
        }
    }
}

impl From<PipelineError> for CliError {
    fn from(e: PipelineError) -> Self {
        if e.is_input() {
            Self::Input(e.to_string())
        } else {
            Self::Analysis(e.to_string())
        }
    }
}

impl From<asefin_nastran::NastranError> for CliError {
    fn from(e: asefin_nastran::NastranError) -> Self {
        PipelineError::from(e).into()
    }
}

impl From<ModelError> for CliError {
    fn from(e: ModelError) -> Self {
        Self::Input(e.to_string())
    }
}

impl From<asefin::plot::PlotError> for CliError {
    fn from(e: asefin::plot::PlotError) -> Self {
        Self::Analysis(e.to_string())
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Self::BrokenPipe
        } else {
            Self::Analysis(e.to_string())
        }
    }
}

/// What a subcommand returns.
pub type CliResult = Result<(), CliError>;

/// An error of a stage that has no input side (serialization, a crate's writer): exit 1.
pub fn err(e: impl std::fmt::Display) -> CliError {
    CliError::Analysis(e.to_string())
}

/// Whether `path` names a Nastran deck (`.bdf`, `.dat`, `.nas`, `.blk`, any case) rather than
/// a model file.
pub(crate) fn is_nastran_deck(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| ["bdf", "dat", "nas", "blk"].contains(&e.to_ascii_lowercase().as_str()))
}

/// A bad command-line option: `OPTION VALUE: expected …` (exit 2).
pub fn bad_option(option: &str, value: impl std::fmt::Display, expected: &str) -> CliError {
    CliError::from(PipelineError::InvalidOption {
        option: option.into(),
        value: value.to_string(),
        expected: expected.into(),
    })
}

/// Reads the model file `path` into a pipeline, printing its plausibility warnings on stderr.
pub fn load(path: &Path) -> Result<asefin::Pipeline, CliError> {
    let pipeline = asefin::Pipeline::from_path(path)?;
    print_warnings(pipeline.model().warnings());
    Ok(pipeline)
}

/// Prints each warning as one `warning: …` line on stderr.
pub fn print_warnings(warnings: &[String]) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

/// Writes `text` to stdout; a closed pipe becomes [`CliError::BrokenPipe`].
pub fn print_text(text: &str) -> CliResult {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}

/// `println!` that returns [`CliError::BrokenPipe`] when stdout is closed instead of panicking.
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::cli::print_text(&format!("{}\n", format_args!($($arg)*)))?
    };
}
pub(crate) use say;

/// Prints `value` as pretty JSON on stdout.
pub fn print_json(value: &impl serde::Serialize) -> CliResult {
    let text = serde_json::to_string_pretty(value).map_err(err)?;
    print_text(&format!("{text}\n"))
}

/// The `--out` directory of one run: every file is written atomically (temporary file and
/// rename, [`asefin_core::io::write_atomic`]); the previous run's `manifest.json` is removed
/// first and the new one is written last by [`OutputDir::finish`], so a directory with a
/// manifest holds a complete, consistent set of outputs, and one without is incomplete.
#[derive(Debug)]
pub struct OutputDir {
    dir: PathBuf,
    command: String,
    files: Vec<String>,
    extra: serde_json::Map<String, serde_json::Value>,
}

/// Name of the manifest file of an output directory.
pub const MANIFEST: &str = "manifest.json";

impl OutputDir {
    /// Opens (creating it if missing) the `--out` directory of `command` (e.g. `"gaf"`), or
    /// `None` without `--out`.
    pub fn open(output: &Output, command: &str) -> Result<Option<Self>, CliError> {
        let Some(dir) = &output.out else {
            return Ok(None);
        };
        std::fs::create_dir_all(dir).map_err(|e| {
            CliError::Input(format!(
                "{}: cannot create the directory: {e}",
                dir.display()
            ))
        })?;
        asefin_core::io::remove_stale_temporaries(dir);
        match std::fs::remove_file(dir.join(MANIFEST)) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(err(format!("{}: {e}", dir.join(MANIFEST).display()))),
        }
        Ok(Some(Self {
            dir: dir.clone(),
            command: command.into(),
            files: Vec::new(),
            extra: serde_json::Map::new(),
        }))
    }

    /// The path of output `name` in the directory, recorded for the manifest (the caller
    /// writes it through an atomic writer).
    pub fn path(&mut self, name: &str) -> PathBuf {
        if !self.files.iter().any(|f| f == name) {
            self.files.push(name.to_string());
        }
        self.dir.join(name)
    }

    /// Records files written by a function that names its own outputs (plots).
    pub fn record(&mut self, paths: &[PathBuf]) {
        for p in paths {
            if let Some(name) = p.file_name().map(|n| n.to_string_lossy().into_owned())
                && !self.files.contains(&name)
            {
                self.files.push(name);
            }
        }
    }

    /// Adds the member `key` (e.g. a study's identity) to the manifest.
    pub fn set(&mut self, key: &str, value: serde_json::Value) {
        self.extra.insert(key.to_string(), value);
    }

    /// Writes `text` to output `name` atomically.
    pub fn write(&mut self, name: &str, text: &str) -> CliResult {
        let path = self.path(name);
        asefin_core::io::write_atomic(&path, text.as_bytes()).map_err(err)
    }

    /// Writes CSV (or any text) rendered by `render` to output `name` atomically.
    pub fn write_with(
        &mut self,
        name: &str,
        render: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>,
    ) -> CliResult {
        let path = self.path(name);
        asefin_core::io::write_atomic_with(&path, render).map_err(err)
    }

    /// Writes `manifest.json` last: the command, the asefin version and every file of the
    /// run with its size in bytes and its SHA-256, so a reader can check that the set is
    /// complete and untouched.
    pub fn finish(self) -> CliResult {
        use sha2::Digest as _;
        let mut files = Vec::with_capacity(self.files.len());
        let mut names = self.files.clone();
        names.sort();
        for name in &names {
            let bytes = std::fs::read(self.dir.join(name))
                .map_err(|e| err(format!("{}: {e}", self.dir.join(name).display())))?;
            let digest = sha2::Sha256::digest(&bytes);
            let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
            files.push(serde_json::json!({ "name": name, "bytes": bytes.len(), "sha256": hex }));
        }
        let mut manifest = serde_json::json!({
            "asefin_version": env!("CARGO_PKG_VERSION"),
            "command": self.command,
            "complete": true,
            "files": files,
        });
        if let Some(map) = manifest.as_object_mut() {
            map.extend(self.extra);
        }
        let text = serde_json::to_string_pretty(&manifest).map_err(err)?;
        asefin_core::io::write_atomic(&self.dir.join(MANIFEST), format!("{text}\n").as_bytes())
            .map_err(err)
    }

    /// The directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

//! The subcommands of the `asefin` binary, one module each: each reads its input through the
//! [`asefin`] facade, prints a table (or JSON with `--json`) and, with `--out DIR`, writes
//! files (JSON, CSV, SVG figures of [`asefin::plot`]) into DIR. The helpers they share
//! (output options, JSON printing, the output directory) are here.

pub mod actuator;
pub mod aero;
pub mod bode;
pub mod check;
pub mod flutter;
pub mod gaf;
pub mod margins;
pub mod modes;
pub mod rfa;
pub mod step;
pub mod sweep;

use std::path::{Path, PathBuf};

/// Output options shared by the commands.
#[derive(clap::Args, Clone)]
pub struct Output {
    /// Print JSON on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also write files (JSON, CSV, SVG plots) into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// What a subcommand returns: `Err` carries the message printed after `error: `.
pub type CliResult = Result<(), String>;

/// The message of an error.
pub fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Prints `value` as pretty JSON on stdout.
pub fn print_json(value: &impl serde::Serialize) -> CliResult {
    println!("{}", serde_json::to_string_pretty(value).map_err(err)?);
    Ok(())
}

/// The `--out` directory (created if missing), or `None` without `--out`.
pub fn out_dir(output: &Output) -> Result<Option<&Path>, String> {
    if let Some(dir) = &output.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    Ok(output.out.as_deref())
}

/// Writes `text` to `path`; the error names the file.
pub fn write_file(path: &Path, text: &str) -> CliResult {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

//! `cargo xtask`: project tasks of asefin.
//!
//! - `cargo xtask fixtures` regenerates the reference fin's committed fixture files in
//!   `fixtures/` (modal model, GAF table, RFA coefficients, nominal state space);
//! - `cargo xtask validate [--out DIR] [--model FILE] [--designed-gains] [--robustness]`
//!   rebuilds the reference fin from `fixtures/reference-fin.toml` (its PD designed on the rigid
//!   model), runs every analysis of the paper and prints the claims table (exit code 1 when a
//!   claim fails);
//! - `cargo xtask calibrate` searches the free structural parameters of the reference fin
//!   so that its flutter point matches the paper's Table 2 (see docs/validation.md);
//!   `cargo xtask calibrate --claims N [--space table-2|controller|wide|recalibrated]` searches N candidates
//!   for a plausible fin that reproduces every claim with the PD designed on the rigid model
//!   (the trade-off table);
//! - `cargo xtask tidy` checks the workspace's shape (no ignored test, no file past 800
//!   lines, dependencies pointing down, documented public items; also a test).

mod calibrate;
mod calibrate_claims;
mod calibrate_windows;
mod recalibration;
mod tidy;
mod validate;

use std::path::PathBuf;
use std::process::ExitCode;

/// The workspace root (the parent of this crate's directory).
pub fn project_root() -> PathBuf {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().map(PathBuf::from).unwrap_or(manifest)
}

/// The reference fin model file.
pub fn reference_fin_path() -> PathBuf {
    project_root().join("fixtures").join("reference-fin.toml")
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("calibrate") if args.iter().any(|a| a == "--claims") => {
            calibrate_claims::run(&args[1..])
        }
        Some("calibrate") => calibrate::run(&args[1..]),
        Some("validate") => validate::run(&args[1..]),
        Some("fixtures") => fixtures(),
        Some("tidy") => tidy::run(),
        _ => Err("usage: cargo xtask <fixtures | tidy | validate [--out DIR] [--model FILE] | calibrate [--claims N [--space table-2|controller|wide|recalibrated]] [--base FILE] [--mode LABEL] [--speed U] [--frequency-hz F] [--grid] [--min-bending-stiffness K] [PARAMETER ...]>".to_string()),
    };
    match result {
        Ok(code) => code,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// `cargo xtask fixtures`: regenerates the reference fin's fixture files.
fn fixtures() -> Result<ExitCode, String> {
    let pipeline = asefin::Pipeline::from_path(&reference_fin_path()).map_err(|e| e.to_string())?;
    let dir = project_root().join("fixtures");
    for (name, text) in asefin::fixtures::generate(&pipeline).map_err(|e| e.to_string())? {
        let path = dir.join(&name);
        asefin_core::io::write_atomic(&path, (text + "\n").as_bytes())
            .map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

//! What several test modules share: running the command line.
#![allow(clippy::unwrap_used)]

use std::process::Command;

/// `asefin ARGS`, which must succeed without a panic message: its standard output.
pub fn asefin_ok<S: AsRef<std::ffi::OsStr> + std::fmt::Debug>(args: &[S]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_asefin"))
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "asefin {args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    String::from_utf8(out.stdout).unwrap()
}

//! What several test modules share: running the command line, the GAF table of a Mach number
//! from Nastran's QHH matrices.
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

/// The GAF table of Mach `mach` from QHH matrices in MKAERO1 order (`pairs`: their (Mach, k)),
/// reference semichord `b` \[m\]: the library-API construction of the BAH tests.
pub fn gaf_at(
    mach: f64,
    pairs: &[(f64, f64)],
    qhh: &[asefin_core::Mat<asefin_core::c64>],
    b: f64,
) -> asefin_aero::GafTable {
    let mut at: Vec<(f64, asefin_core::Mat<asefin_core::c64>)> = pairs
        .iter()
        .zip(qhh)
        .filter(|((m, _), _)| (*m - mach).abs() < 1e-9)
        .map(|((_, k), q)| (*k, q.clone()))
        .collect();
    at.sort_by(|a, b| a.0.total_cmp(&b.0));
    asefin_aero::GafTable {
        mach,
        reference_semichord: b,
        reduced_frequencies: at.iter().map(|a| a.0).collect(),
        mode_names: (1..=qhh[0].nrows()).map(|i| format!("mode {i}")).collect(),
        matrices: at.into_iter().map(|a| a.1).collect(),
    }
}

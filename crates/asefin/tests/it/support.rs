//! What several test modules share: running the command line, the GAF table of a Mach number
//! from Nastran's QHH matrices, the small reference fin.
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

/// `asefin export nastran MODEL --out DIR`, which must succeed.
pub fn export_nastran(model: &std::path::Path, dir: &std::path::Path) {
    let os = std::ffi::OsStr::new;
    asefin_ok(&[
        os("export"),
        os("nastran"),
        model.as_os_str(),
        os("--out"),
        dir.as_os_str(),
    ]);
}

/// The GAF table of Mach `mach` from QHH matrices in MKAERO1 order (`pairs`: their (Mach, k)),
/// reference semichord `b` \[m\]: the library-API construction of the BAH tests.
pub fn gaf_at(
    mach: f64,
    pairs: &[(f64, f64)],
    qhh: &[asefin_core::Mat<asefin_core::c64>],
    b: f64,
) -> asefin_aero::GafTable {
    use asefin_testing::tables::{at_mach, numbered_modes};
    let (k, matrices) = at_mach(mach, pairs, qhh);
    asefin_aero::GafTable::new(mach, b, k, numbered_modes(qhh[0].nrows()), matrices).unwrap()
}

/// The reference fin's model file made small for fast tests: a 3 × 3 plate mesh, 3 elastic
/// modes, 4 × 6 boxes and 6 reduced frequencies (everything else as in
/// `fixtures/reference-fin.toml`).
pub fn tiny_reference_fin() -> String {
    let reference =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let mut text = std::fs::read_to_string(reference).unwrap();
    for (from, to) in [
        ("chordwise = 6 ", "chordwise = 3 "),
        ("spanwise = 7 ", "spanwise = 3 "),
        ("count = 5 ", "count = 3 "),
        ("chordwise_panels = 12", "chordwise_panels = 4"),
        ("spanwise_panels = 18", "spanwise_panels = 6"),
        (
            "reduced_frequencies = [0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.4, 2.0]",
            "reduced_frequencies = [0.0, 0.1, 0.3, 0.7, 1.4, 2.0]",
        ),
    ] {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    text
}

/// The BAH wing's Nastran files (asefin-nastran's test data, `bah_plane_qhh.*`): the deck, its
/// MKAERO (Mach, k) pairs, the OP4's QHH matrices in that order, the f06 and its REAL
/// EIGENVALUES table (ACTUAL MODES USED).
pub struct BahPlane {
    /// The bulk data deck.
    pub deck: asefin_nastran::Deck,
    /// The (Mach, k) of each QHH matrix.
    pub pairs: Vec<(f64, f64)>,
    /// The QHH matrices.
    pub qhh: Vec<asefin_core::Mat<asefin_core::c64>>,
    /// The generalized masses, stiffnesses and frequencies of the modes.
    pub modes: asefin_nastran::RealEigenTable,
    /// The whole f06 listing (its FLUTTER SUMMARY tables too).
    pub f06: asefin_nastran::F06,
}

impl BahPlane {
    /// Reads the four files.
    pub fn read() -> Self {
        let bah = |name: &str| {
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("../asefin-nastran/tests/data/bah_plane")
                .join(name)
        };
        let deck = asefin_nastran::Deck::read(bah("bah_plane_qhh.bdf")).unwrap();
        let pairs = asefin_nastran::mkaero_pairs(&deck).unwrap();
        let op4 = asefin_nastran::Op4File::read(bah("bah_plane_qhh.op4")).unwrap();
        let qhh = op4.all("QHH").map(|m| m.to_complex()).collect();
        let f06 = asefin_nastran::F06::read(bah("bah_plane_qhh.f06")).unwrap();
        let modes = f06
            .real_eigen_table("ACTUAL MODES USED", bah("bah_plane_qhh.f06"))
            .unwrap()
            .clone();
        Self {
            deck,
            pairs,
            qhh,
            modes,
            f06,
        }
    }
}

/// A scratch directory for one test, `asefin-NAME-PID` below the system's temporary directory:
/// empty when made, removed when dropped at the test's end; a test that fails by panicking
/// keeps it, with what it wrote (a proptest case failing by `prop_assert!` returns instead, and
/// its directory goes).
pub struct Scratch(std::path::PathBuf);

impl Scratch {
    /// The fresh directory of `name`.
    pub fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("asefin-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }
}

impl std::ops::Deref for Scratch {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl AsRef<std::path::Path> for Scratch {
    fn as_ref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

impl AsRef<std::ffi::OsStr> for Scratch {
    fn as_ref(&self) -> &std::ffi::OsStr {
        self.0.as_os_str()
    }
}

/// The stderr of `out`, which must have exited with `code` and said one `error: ` line
/// (trimmed).
pub fn one_line_error(out: &std::process::Output, code: i32) -> String {
    let stderr = String::from_utf8(out.stderr.clone()).unwrap();
    assert_eq!(out.status.code(), Some(code), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "not one line: {stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    stderr.trim_end().to_string()
}

/// The JSON of `asefin COMMAND MODEL --json --out DIR`, which must succeed.
pub fn json_with_out(
    command: &str,
    model: &std::path::Path,
    dir: &std::path::Path,
) -> serde_json::Value {
    let os = std::ffi::OsStr::new;
    let stdout = asefin_ok(&[
        os(command),
        model.as_os_str(),
        os("--json"),
        os("--out"),
        dir.as_os_str(),
    ]);
    serde_json::from_str(&stdout).unwrap()
}

/// Asserts that `text` (named `what` in the message) holds every one of `parts`.
pub fn assert_holds_all(text: &str, parts: &[&str], what: &str) {
    for part in parts {
        assert!(text.contains(part), "{what}: no `{part}` in\n{text}");
    }
}

/// The stdout of `out` as JSON; `out` must have succeeded (its stderr in the message).
pub fn success_json(out: &std::process::Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

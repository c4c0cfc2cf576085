//! OP4 files written by pyNastran 1.4 (real and complex, single and double precision, dense,
//! sparse and BIGMAT storage) read exactly: every entry equals pyNastran's own reading of the
//! same file (committed as `tests/data/pynastran_values.csv`), and every other entry is zero.

#![allow(clippy::unwrap_used)]

use asefin_nastran::{Op4Data, Op4File, Precision, Storage};
use std::collections::HashMap;
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// (file, matrix) → (nrows, ncols, [(row, col, re, im)]).
type Expected = HashMap<(String, String), (usize, usize, Vec<(usize, usize, f64, f64)>)>;

fn expected() -> Expected {
    let text = std::fs::read_to_string(data("pynastran_values.csv")).unwrap();
    let mut out: Expected = HashMap::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split(',').collect();
        let e = out.entry((f[0].to_string(), f[1].to_string())).or_insert((
            f[2].parse().unwrap(),
            f[3].parse().unwrap(),
            Vec::new(),
        ));
        e.2.push((
            f[4].parse().unwrap(),
            f[5].parse().unwrap(),
            f[6].parse().unwrap(),
            f[7].parse().unwrap(),
        ));
    }
    out
}

#[test]
fn every_pynastran_file_reads_exactly() {
    let expected = expected();
    let cases = [
        (
            "real_dense.op4",
            "AREAL",
            Storage::Dense,
            Precision::Double,
            false,
        ),
        (
            "real_dense.op4",
            "BCPLX",
            Storage::Dense,
            Precision::Double,
            true,
        ),
        (
            "single_dense.op4",
            "ASINGLE",
            Storage::Dense,
            Precision::Single,
            false,
        ),
        (
            "real_sparse.op4",
            "SREAL",
            Storage::Sparse,
            Precision::Double,
            false,
        ),
        (
            "real_bigmat.op4",
            "SBIG",
            Storage::BigMat,
            Precision::Double,
            false,
        ),
        (
            "complex_sparse.op4",
            "SCPLX",
            Storage::Sparse,
            Precision::Double,
            true,
        ),
        (
            "complex_bigmat.op4",
            "SCBIG",
            Storage::BigMat,
            Precision::Double,
            true,
        ),
    ];
    assert_eq!(expected.len(), cases.len());
    for (file, name, storage, precision, complex) in cases {
        let op4 = Op4File::read(data(file)).unwrap();
        let m = op4.get(name).unwrap_or_else(|| panic!("{name} in {file}"));
        assert_eq!(m.storage, storage, "{file} {name}");
        assert_eq!(m.precision, precision, "{file} {name}");
        assert_eq!(
            matches!(m.data, Op4Data::Complex(_)),
            complex,
            "{file} {name}"
        );
        let (nr, nc, entries) = &expected[&(file.to_string(), name.to_string())];
        assert_eq!((m.nrows(), m.ncols()), (*nr, *nc), "{file} {name}");
        let mut want = asefin_core::Mat::<asefin_core::c64>::zeros(*nr, *nc);
        for &(i, j, re, im) in entries {
            want[(i, j)] = asefin_core::c64::new(re, im);
        }
        let got = m.to_complex();
        for i in 0..*nr {
            for j in 0..*nc {
                assert_eq!(got[(i, j)], want[(i, j)], "{file} {name} ({i}, {j})");
            }
        }
    }
}

/// Two matrices in one file come back in file order, each with its header line.
#[test]
fn matrices_in_file_order() {
    let op4 = Op4File::read(data("real_dense.op4")).unwrap();
    let names: Vec<&str> = op4.matrices.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["AREAL", "BCPLX"]);
    assert_eq!(op4.matrices[0].line, 1);
    assert!(op4.matrices[1].line > 1);
}

/// A corrupted copy (one value replaced by text) is refused with its file, line and matrix.
#[test]
fn corrupted_file_names_line_and_matrix() {
    let text = std::fs::read_to_string(data("complex_sparse.op4")).unwrap();
    let bad = text.replacen("-1.5198385772949299E+00", "-1.5198385772949299X+00", 1);
    let line = bad.lines().position(|l| l.contains('X')).unwrap() + 1;
    let e = Op4File::parse(&bad, "bad.op4").unwrap_err().to_string();
    assert!(
        e.contains(&format!("bad.op4:{line}")) && e.contains("SCPLX"),
        "{e}"
    );
}

//! Binary OP4: files written here record by record to the OUTPUT4 binary layout (Fortran
//! unformatted records of 4-byte words; dense, sparse and BIGMAT columns; single and double
//! precision; little and big endian) from the matrices of pyNastran's formatted files read
//! exactly, and refused with the record number when a length marker is wrong. (pyNastran
//! 1.4.1's binary writer packs the column headers as doubles and leaves out the record
//! trailers — its own reader refuses those files —, so it cannot serve as the writer here.)

#![allow(clippy::unwrap_used)]

use asefin_core::{Mat, c64};
use asefin_nastran::{Op4Data, Op4File, Precision, Storage};
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

struct Writer {
    out: Vec<u8>,
    little: bool,
}

impl Writer {
    fn word_i(&self, v: i64, rec: &mut Vec<u8>) {
        let v = v as i32;
        rec.extend(if self.little {
            v.to_le_bytes()
        } else {
            v.to_be_bytes()
        });
    }
    fn value(&self, v: f64, double: bool, rec: &mut Vec<u8>) {
        if double {
            rec.extend(if self.little {
                v.to_le_bytes()
            } else {
                v.to_be_bytes()
            });
        } else {
            let v = v as f32;
            rec.extend(if self.little {
                v.to_le_bytes()
            } else {
                v.to_be_bytes()
            });
        }
    }
    fn record(&mut self, rec: &[u8]) {
        let n = rec.len() as u32;
        let m = if self.little {
            n.to_le_bytes()
        } else {
            n.to_be_bytes()
        };
        self.out.extend(m);
        self.out.extend(rec);
        self.out.extend(m);
    }

    /// Writes `a` with `storage`; `double` precision or single.
    fn matrix(&mut self, name: &str, a: &Mat<c64>, complex: bool, double: bool, storage: Storage) {
        let (nr, nc) = (a.nrows(), a.ncols());
        let ty = match (complex, double) {
            (false, false) => 1,
            (false, true) => 2,
            (true, false) => 3,
            (true, true) => 4,
        };
        let mut h = Vec::new();
        self.word_i(nc as i64, &mut h);
        let nrow = if storage == Storage::BigMat {
            -(nr as i64)
        } else {
            nr as i64
        };
        self.word_i(nrow, &mut h);
        self.word_i(2, &mut h);
        self.word_i(ty, &mut h);
        h.extend(format!("{name:<8}").as_bytes());
        self.record(&h);
        let wpv = if double { 2 } else { 1 } * if complex { 2 } else { 1 };
        for j in 0..nc {
            let rows: Vec<usize> = (0..nr)
                .filter(|&i| a[(i, j)] != c64::new(0.0, 0.0))
                .collect();
            let Some(&first) = rows.first() else { continue };
            let mut body = Vec::new();
            let put = |w: &Self, i: usize, body: &mut Vec<u8>| {
                w.value(a[(i, j)].re, double, body);
                if complex {
                    w.value(a[(i, j)].im, double, body);
                }
            };
            let irow;
            if storage == Storage::Dense {
                irow = first as i64 + 1;
                for i in first..=*rows.last().unwrap() {
                    put(self, i, &mut body);
                }
            } else {
                irow = 0;
                // Strings of consecutive rows.
                let mut k = 0;
                while k < rows.len() {
                    let mut e = k;
                    while e + 1 < rows.len() && rows[e + 1] == rows[e] + 1 {
                        e += 1;
                    }
                    let l = ((e - k + 1) * wpv) as i64;
                    let r = rows[k] as i64 + 1;
                    if storage == Storage::BigMat {
                        self.word_i(l + 1, &mut body);
                        self.word_i(r, &mut body);
                    } else {
                        self.word_i(r + 65536 * (l + 1), &mut body);
                    }
                    for &i in &rows[k..=e] {
                        put(self, i, &mut body);
                    }
                    k = e + 1;
                }
            }
            let mut rec = Vec::new();
            self.word_i(j as i64 + 1, &mut rec);
            self.word_i(irow, &mut rec);
            self.word_i((body.len() / 4) as i64, &mut rec);
            rec.extend(body);
            self.record(&rec);
        }
        let mut end = Vec::new();
        self.word_i(nc as i64 + 1, &mut end);
        self.word_i(1, &mut end);
        self.word_i(wpv as i64 / if complex { 2 } else { 1 }, &mut end);
        self.value(1.0, double, &mut end);
        self.record(&end);
    }
}

#[test]
fn binary_reads_exactly_in_every_layout() {
    let sources = [
        ("real_dense.op4", "AREAL"),
        ("real_dense.op4", "BCPLX"),
        ("complex_sparse.op4", "SCPLX"),
        ("real_sparse.op4", "SREAL"),
    ];
    for (file, name) in sources {
        let m = Op4File::read(data(file)).unwrap();
        let m = m.get(name).unwrap();
        let complex = matches!(m.data, Op4Data::Complex(_));
        let a = m.to_complex();
        for little in [true, false] {
            for double in [true, false] {
                for storage in [Storage::Dense, Storage::Sparse, Storage::BigMat] {
                    let mut w = Writer {
                        out: Vec::new(),
                        little,
                    };
                    w.matrix(name, &a, complex, double, storage);
                    w.matrix("SECOND", &a, complex, double, storage);
                    let path = std::env::temp_dir().join(format!(
                        "asefin-nastran-{}-{name}-{little}-{double}-{storage:?}.op4",
                        std::process::id()
                    ));
                    std::fs::write(&path, &w.out).unwrap();
                    let got = Op4File::read(&path).unwrap();
                    std::fs::remove_file(&path).unwrap();
                    let case = format!("{name} little {little} double {double} {storage:?}");
                    assert_eq!(got.matrices.len(), 2, "{case}");
                    let g = &got.matrices[0];
                    assert_eq!((g.name.as_str(), g.storage), (name, storage), "{case}");
                    let p = if double {
                        Precision::Double
                    } else {
                        Precision::Single
                    };
                    assert_eq!(g.precision, p, "{case}");
                    let gc = g.to_complex();
                    for i in 0..a.nrows() {
                        for j in 0..a.ncols() {
                            let want = if double {
                                a[(i, j)]
                            } else {
                                c64::new(a[(i, j)].re as f32 as f64, a[(i, j)].im as f32 as f64)
                            };
                            assert_eq!(gc[(i, j)], want, "{case} ({i}, {j})");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn bad_record_marker_names_the_record() {
    let m = Op4File::read(data("real_dense.op4")).unwrap();
    let a = m.get("AREAL").unwrap().to_complex();
    let mut w = Writer {
        out: Vec::new(),
        little: true,
    };
    w.matrix("AREAL", &a, false, true, Storage::Dense);
    // Corrupt the trailing length marker of record 2 (the first column).
    let first = 4 + 24 + 4;
    let len = u32::from_le_bytes(w.out[first..first + 4].try_into().unwrap()) as usize;
    w.out[first + 4 + len] ^= 1;
    let e = Op4File::parse_binary(&w.out, "bad.op4")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.op4:2") && e.contains("AREAL") && e.contains("markers"),
        "{e}"
    );
}

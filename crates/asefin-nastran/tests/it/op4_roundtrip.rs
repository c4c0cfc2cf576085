//! Property: any real or complex matrix written in the formatted OP4 layout (dense columns,
//! small sparse strings or BIGMAT strings, 1P,3E23.16 — 17 significant digits) reads back
//! exactly; a Nastran real without its exponent letter reads as the same number.

#![allow(clippy::unwrap_used)]

use asefin_core::{Mat, c64};
use asefin_nastran::{Op4File, Storage, parse_real};
use proptest::prelude::*;

fn write(a: &Mat<c64>, complex: bool, storage: Storage) -> String {
    let (nr, nc) = (a.nrows(), a.ncols());
    let nrow = if storage == Storage::BigMat {
        -(nr as i64)
    } else {
        nr as i64
    };
    let ty = if complex { 4 } else { 2 };
    let mut s = format!("{nc:8}{nrow:8}{:8}{ty:8}{:<8}1P,3E23.16\n", 2, "P");
    let num = |v: f64| {
        format!("{v:23.16E}")
            .replace("E", "E+")
            .replace("E+-", "E-")
    };
    for j in 0..nc {
        let rows: Vec<usize> = (0..nr)
            .filter(|&i| a[(i, j)] != c64::new(0.0, 0.0))
            .collect();
        if rows.is_empty() {
            continue;
        }
        let values = |from: usize, to: usize| {
            let mut v = Vec::new();
            for i in from..=to {
                v.push(a[(i, j)].re);
                if complex {
                    v.push(a[(i, j)].im);
                }
            }
            let mut text = String::new();
            for chunk in v.chunks(3) {
                text.extend(chunk.iter().map(|&x| num(x)));
                text.push('\n');
            }
            (v.len(), text)
        };
        if storage == Storage::Dense {
            let (n, text) = values(rows[0], *rows.last().unwrap());
            s += &format!("{:8}{:8}{n:8}\n{text}", j + 1, rows[0] + 1);
        } else {
            let mut body = String::new();
            let mut words = 0;
            let mut k = 0;
            while k < rows.len() {
                let mut e = k;
                while e + 1 < rows.len() && rows[e + 1] == rows[e] + 1 {
                    e += 1;
                }
                let (n, text) = values(rows[k], rows[e]);
                if storage == Storage::BigMat {
                    body += &format!("{:8}{:8}\n", n + 1, rows[k] + 1);
                    words += 2 + n;
                } else {
                    body += &format!("{:8}\n", rows[k] + 1 + 65536 * (n + 1));
                    words += 1 + n;
                }
                body += &text;
                k = e + 1;
            }
            s += &format!("{:8}{:8}{words:8}\n{body}", j + 1, 0);
        }
    }
    s += &format!("{:8}{:8}{:8}\n{}\n", nc + 1, 1, 1, num(1.0));
    s
}

fn matrix() -> impl Strategy<Value = (Mat<c64>, bool)> {
    (1usize..7, 1usize..6, any::<bool>()).prop_flat_map(|(nr, nc, complex)| {
        let entry = prop_oneof![
            2 => Just((0.0, 0.0)),
            3 => (-1e6f64..1e6, -1e6f64..1e6),
            1 => (-1e-30f64..1e-30, -1e30f64..1e30),
        ];
        proptest::collection::vec(entry, nr * nc).prop_map(move |v| {
            let a = Mat::from_fn(nr, nc, |i, j| {
                let (re, im) = v[i * nc + j];
                c64::new(re, if complex { im } else { 0.0 })
            });
            (a, complex)
        })
    })
}

proptest! {
    #[test]
    fn formatted_layouts_round_trip((a, complex) in matrix(), which in 0usize..3) {
        let storage = [Storage::Dense, Storage::Sparse, Storage::BigMat][which];
        let text = write(&a, complex, storage);
        let op4 = Op4File::parse(&text, "p.op4").unwrap();
        let m = op4.get("P").unwrap();
        let b = m.to_complex();
        prop_assert_eq!((b.nrows(), b.ncols()), (a.nrows(), a.ncols()));
        for i in 0..a.nrows() {
            for j in 0..a.ncols() {
                prop_assert_eq!(b[(i, j)], a[(i, j)], "({}, {}) in\n{}", i, j, text);
            }
        }
    }

    #[test]
    fn nastran_reals_without_exponent_letter(m in 1.0f64..10.0, e in -30i32..30, neg in any::<bool>()) {
        let m = if neg { -m } else { m };
        let mant = format!("{m:.6}");
        let standard: f64 = format!("{mant}E{e}").parse().unwrap();
        let sign = if e < 0 { '-' } else { '+' };
        let short = format!("{mant}{sign}{}", e.abs());
        prop_assert_eq!(parse_real(&short), Some(standard));
        prop_assert_eq!(parse_real(&format!("{mant}D{e}")), Some(standard));
    }
}

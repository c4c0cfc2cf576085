//! The BAH wing's Nastran files as read by asefin-nastran, each against an independent
//! reading: the deck's cards against pyNastran's reading of the same deck (committed as
//! `tests/data/pynastran_bah_cards.csv`); the f06 tables against their own identities
//! (DAMPING = 2 Re λ / Im λ, FREQUENCY = Im λ / 2π, KFREQ = ω b / V, ω² = K/M); the QHH
//! order against the physics of Q(k) (Im Q ∝ k at small k, Mach 0 and 0.2 close).

#![allow(clippy::unwrap_used)]

use asefin_nastran::{Deck, F06, Op4File, Storage, aero, flfact, flutter, mkaero_pairs};
use std::f64::consts::PI;
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn list(s: &str) -> Vec<f64> {
    s.split(';').map(|v| v.parse().unwrap()).collect()
}

#[test]
fn cards_agree_with_pynastran() {
    let deck = Deck::read(data("bah_plane/bah_plane_qhh.bdf")).unwrap();
    let text = std::fs::read_to_string(data("pynastran_bah_cards.csv")).unwrap();
    let mut pairs = Vec::new();
    let mut checked = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split(',').collect();
        match f[0] {
            "MKAERO1" => {
                for m in list(f[2]) {
                    for k in list(f[3]) {
                        pairs.push((m, k));
                    }
                }
            }
            "FLFACT" => {
                let got = flfact(&deck, f[1].parse().unwrap()).unwrap();
                let want = list(f[2]);
                assert_eq!(got.len(), want.len(), "FLFACT {}", f[1]);
                for (g, w) in got.iter().zip(&want) {
                    assert!(
                        (g - w).abs() <= 1e-12 * w.abs(),
                        "FLFACT {}: {g} vs {w}",
                        f[1]
                    );
                }
                checked += 1;
            }
            "AERO" => {
                let a = aero(&deck).unwrap();
                let v = list(f[2]);
                assert_eq!(a.acsid, f[1].parse::<i64>().unwrap());
                assert_eq!((a.velocity, a.refc, a.rhoref), (Some(v[0]), v[1], v[2]));
                checked += 1;
            }
            "FLUTTER" => {
                let fl = flutter(&deck, f[1].parse().unwrap()).unwrap();
                let v: Vec<&str> = f[2].split(';').collect();
                assert_eq!(fl.method, v[0]);
                let ids: Vec<i64> = v[1..].iter().map(|x| x.parse().unwrap()).collect();
                assert_eq!(vec![fl.density, fl.mach, fl.velocity], ids);
                checked += 1;
            }
            other => panic!("unexpected card {other}"),
        }
    }
    assert_eq!(checked, 6 + 1 + 2);
    assert_eq!(mkaero_pairs(&deck).unwrap(), pairs);
    assert_eq!(pairs.len(), 30);
}

#[test]
fn f06_tables_satisfy_their_identities() {
    let f06 = F06::read(data("bah_plane/bah_plane_qhh.f06")).unwrap();
    let used = f06.real_eigen_table("ACTUAL MODES USED", "bah").unwrap();
    assert_eq!(used.rows.len(), 10);
    let before = f06.real_eigen_table("BEFORE AUGMENTATION", "bah").unwrap();
    assert_eq!(before.rows.len(), 8);
    for r in &used.rows {
        assert!(
            (r.generalized_stiffness - r.eigenvalue * r.generalized_mass).abs()
                <= 1e-6 * r.eigenvalue.abs() + 1e-12
        );
        assert!((r.radians - r.eigenvalue.sqrt()).abs() <= 1e-6 * r.radians);
        assert!((r.cycles - r.radians / (2.0 * PI)).abs() <= 1e-6 * r.cycles);
    }
    let b = 2.0; // REFC / 2
    for (subcase, rows) in [(1, 22), (2, 30)] {
        let s = f06.summaries_of(subcase);
        assert_eq!(s.len(), 10, "subcase {subcase}");
        for (i, p) in s.iter().enumerate() {
            assert_eq!(p.point, i + 1);
            assert_eq!(p.rows.len(), rows, "subcase {subcase} point {}", p.point);
            for r in p.rows.iter().filter(|r| r.eigenvalue.im > 0.0) {
                let (re, im) = (r.eigenvalue.re, r.eigenvalue.im);
                assert!((r.damping - 2.0 * re / im).abs() <= 1e-6 * r.damping.abs() + 1e-9);
                assert!((r.frequency - im / (2.0 * PI)).abs() <= 1e-6 * r.frequency);
                // Two oscillatory rows (k = Im λ b/V < 0.001, below the table) print KFREQ 0.
                let k = im * b / r.velocity;
                assert!(
                    (r.kfreq - k).abs() <= 6e-5 || (r.kfreq == 0.0 && k < 1e-3),
                    "k {} vs {k}",
                    r.kfreq
                );
            }
        }
    }
}

#[test]
fn qhh_order_is_per_mach_then_k() {
    let deck = Deck::read(data("bah_plane/bah_plane_qhh.bdf")).unwrap();
    let pairs = mkaero_pairs(&deck).unwrap();
    let op4 = Op4File::read(data("bah_plane/bah_plane_qhh.op4")).unwrap();
    let q: Vec<_> = op4.all("QHH").collect();
    assert_eq!(q.len(), pairs.len());
    assert!(
        q.iter()
            .all(|m| m.storage == Storage::Dense && m.nrows() == 10 && m.ncols() == 10)
    );
    let at_in = |order: &[(f64, f64)], mach: f64, k: f64| {
        let j = order
            .iter()
            .position(|&(m, kk)| m == mach && kk == k)
            .unwrap();
        q[j].to_complex()
    };
    let at = |mach: f64, k: f64| at_in(&pairs, mach, k);
    // Im Q / k of the first elastic mode tends to a constant as k → 0 (the quasi-steady
    // aerodynamic damping); over the table's k = 0.001–0.2 it varies by 0.57 % (Mach 0) and
    // 0.56 % (Mach 0.2) in Nastran's order. The spread allowed is twice that.
    let spread = |order: &[(f64, f64)], mach: f64| {
        let ratios: Vec<f64> = [0.001, 0.05, 0.1, 0.2]
            .iter()
            .map(|&k| at_in(order, mach, k)[(2, 2)].im / k)
            .collect();
        let (lo, hi) = ratios
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &r| {
                (lo.min(r), hi.max(r))
            });
        (hi - lo) / hi.abs().max(lo.abs())
    };
    for mach in [0.0, 0.2] {
        let s = spread(&pairs, mach);
        assert!(s < 1.2e-2, "Mach {mach}: Im Q/k spread {s}");
    }
    // Negative control: the same matrices read in the other order (each k, then each Mach)
    // put matrices of other reduced frequencies at these k, and the spread is far larger.
    let mut transposed = pairs.clone();
    transposed.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
    assert_ne!(transposed, pairs);
    for mach in [0.0, 0.2] {
        let s = spread(&transposed, mach);
        assert!(
            s > 0.5,
            "Mach {mach}: the transposed order gave a spread of only {s}"
        );
    }
    // Compressibility at Mach 0.2 changes Q by a few per cent.
    let (a, b) = (at(0.0, 0.5), at(0.2, 0.5));
    let d = (a[(2, 2)] - b[(2, 2)]).norm() / a[(2, 2)].norm();
    assert!(d > 1e-4 && d < 0.1, "{d}");
}

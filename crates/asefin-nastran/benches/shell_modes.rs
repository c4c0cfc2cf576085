//! Benchmark: the normal modes of a generated shell deck read as a general structure — a
//! square aluminium plate of n × n CQUAD4 (PSHELL 2 mm, MAT1), clamped along one edge by
//! SPC1, EIGRL asking for 20 modes — from the deck text to the 20 modes (card reading, the
//! general assembly, AUTOSPC, the sparse shift-invert Lanczos of asefin-core above 3000
//! free components). Sizes: 25², 50², 71² and 100² elements (676 to 10 201 grids, about
//! 4 000 to 61 000 degrees of freedom). Target: the 10 000-grid deck under 10 s on a 2-core
//! machine.
//!
//! Run: `cargo bench -p asefin-nastran --bench shell_modes`.
#![allow(clippy::unwrap_used, missing_docs)]

use asefin_nastran::Deck;
use asefin_nastran::bulk::BulkData;
use asefin_nastran::structure::DeckStructure;
use std::fmt::Write as _;

/// The deck of an n × n plate of side 1 m, clamped along y = 0.
fn plate_deck(n: usize) -> String {
    let mut s = String::from(
        "SOL 103\nCEND\nSPC = 1\nMETHOD = 10\nBEGIN BULK\nEIGRL,10,,,20\nMAT1,1,7.e10,,.33,2700.\nPSHELL,1,1,.002,1,,1\n",
    );
    let id = |i: usize, j: usize| j * (n + 1) + i + 1;
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            let _ = writeln!(s, "GRID,{},,{x:.8},{y:.8},0.", id(i, j));
        }
    }
    let mut e = 1;
    for j in 0..n {
        for i in 0..n {
            let _ = writeln!(
                s,
                "CQUAD4,{e},1,{},{},{},{}",
                id(i, j),
                id(i + 1, j),
                id(i + 1, j + 1),
                id(i, j + 1)
            );
            e += 1;
        }
    }
    let _ = writeln!(s, "SPC1,1,123456,1,THRU,{}", n + 1);
    s.push_str("ENDDATA\n");
    s
}

fn modes_of(text: &str) -> Vec<f64> {
    let deck = Deck::parse(text, "plate.bdf").unwrap();
    let bulk = BulkData::from_deck(&deck).unwrap();
    let structure = DeckStructure::from_bulk(&bulk, "plate.bdf".as_ref()).unwrap();
    structure.model.modes(20).unwrap().frequencies_hz()
}

#[divan::bench(args = [25, 50, 71, 100], sample_count = 3, sample_size = 1)]
fn plate_deck_to_20_modes(bencher: divan::Bencher, n: usize) {
    let text = plate_deck(n);
    bencher.bench(|| {
        let f = modes_of(divan::black_box(&text));
        assert_eq!(f.len(), 20);
        f
    });
}

fn main() {
    divan::main();
}

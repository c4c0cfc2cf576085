//! The general structure of a deck (`asefin_nastran::structure`) against independent truth:
//! the BAH wing's bulk data (CBAR stick, RBE2 and RBAR chains, CONM2, SPC1 leaving plunge and
//! pitch free) against MSC Nastran's own real eigenvalues in the deck's f06.

#![allow(clippy::unwrap_used)]

use asefin_nastran::bulk::BulkData;
use asefin_nastran::structure::DeckStructure;
use asefin_nastran::{Deck, F06};
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

#[test]
fn bah_wing_bulk_data_gives_nastrans_normal_modes() {
    let path = data("bah_plane/bah_plane_qhh.bdf");
    let bulk = BulkData::from_deck(&Deck::read(&path).unwrap()).unwrap();
    let structure = DeckStructure::from_bulk(&bulk, &path).unwrap();
    // EIGR,401,LAN,,,,8.
    assert_eq!(structure.requested_modes, Some(8));
    let modes = structure.model.modes(8).unwrap();
    let f06 = F06::read(data("bah_plane/bah_plane_qhh.f06")).unwrap();
    let nastran = f06.real_eigen_table("BEFORE AUGMENTATION", "bah").unwrap();
    assert_eq!(nastran.rows.len(), 8);
    // Plunge and pitch of the free body: ω² ≈ 0 in both.
    assert_eq!(modes.rigid_body_count(1e-9), 2);
    let f = modes.frequencies_hz();
    // The same element theory as Nastran's (Euler-Bernoulli CBAR, no shear flexibility,
    // CONM2 only): measured within 2.2e-7 of the f06's seven printed digits; the bound is
    // twice the rounding of the seventh digit (the issue asked for 0.5 %).
    for (got, row) in f.iter().zip(&nastran.rows).skip(2) {
        assert!(
            (got / row.cycles - 1.0).abs() < 1e-6,
            "mode {}: {got} Hz against Nastran's {} Hz",
            row.mode,
            row.cycles
        );
    }
}

//! What the test modules share: the hand-written fin deck `tests/data/decks/tiny_fin.bdf`, the
//! same fin built by asefin-modal from its parameters, and the readings of deck text they
//! compare.

#![allow(clippy::unwrap_used)]

use asefin_modal::{
    FinStructure, MassMatrix, Material, Mesh, MeshSpec, ModalModel, Planform, Shaft, Thickness,
};
use asefin_nastran::Deck;
use asefin_nastran::bulk::BulkData;
use asefin_nastran::fin::{DeckOptions, FinDeck};
use asefin_nastran::structure::DeckStructure;
use std::path::PathBuf;

/// The path of the tiny fin deck.
pub fn tiny_fin_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/decks/tiny_fin.bdf")
}

/// The text of the tiny fin deck.
pub fn tiny_fin() -> String {
    std::fs::read_to_string(tiny_fin_path()).unwrap()
}

/// The tiny deck's hinge: CELAS2 300 as the hinge spring, the model file's J_s = 1e-5 kg·m².
pub fn tiny_fin_options() -> DeckOptions {
    DeckOptions {
        hinge_spring: Some(300),
        shaft_inertia: 1e-5,
        ..DeckOptions::default()
    }
}

/// The error reading the fin deck `text` (as `fin.bdf`) with `opts`.
pub fn fin_error(text: &str, opts: &DeckOptions) -> String {
    FinDeck::parse(text, "fin.bdf", opts)
        .unwrap_err()
        .to_string()
}

/// The three elastic frequencies \[Hz\] of the fin deck `text` read with `opts` (ζ = 0.02).
pub fn fin_frequencies(text: &str, opts: &DeckOptions) -> Vec<f64> {
    FinDeck::parse(text, "fin.bdf", opts)
        .unwrap()
        .structure()
        .unwrap()
        .modal_model(3, 0.02)
        .unwrap()
        .elastic_frequencies_hz()
        .to_vec()
}

/// `text` with MCID = 0 appended to every CQUAD4 (the material axes of a PCOMP's MAT8 plies).
pub fn with_cquad4_mcid_0(text: &str) -> String {
    text.lines()
        .map(|l| {
            if l.starts_with("CQUAD4") {
                format!("{l},0")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// The reference fin's planform (the tiny deck's CAERO1).
pub fn reference_planform() -> Planform {
    Planform {
        root_chord: 0.20,
        tip_chord: 0.10,
        span: 0.1422845,
        le_sweep: 30f64.to_radians(),
    }
}

/// The tiny deck's MAT1: E = 55 GPa, ν = 0.30, ρ = 1600 kg/m³.
pub fn reference_material() -> Material {
    Material {
        youngs_modulus: 55.0e9,
        poisson: 0.30,
        density: 1600.0,
        rigid: false,
    }
}

/// The tiny deck's 3 × 3 plate mesh.
pub const REFERENCE_MESH: MeshSpec = MeshSpec {
    chordwise: 3,
    spanwise: 3,
};

/// The reference fin's plate (PSHELL of 2.128384 mm, [`reference_material`]) on `mesh`, with
/// `shaft`, the hinge at x = 0.07 m and the plate mass `mass`.
pub fn reference_structure(mesh: Mesh, shaft: Option<Shaft>, mass: MassMatrix) -> FinStructure {
    FinStructure::from_mesh_with_mass(
        mesh,
        reference_material(),
        &Thickness::Uniform(2.128384e-3),
        shaft,
        &[],
        0.07,
        mass,
    )
    .unwrap()
}

/// The trapezoid mesh of [`reference_planform`] and [`REFERENCE_MESH`].
pub fn reference_mesh() -> Mesh {
    Mesh::trapezoid(&reference_planform(), REFERENCE_MESH).unwrap()
}

/// Asserts that `got` has the elastic frequencies and the hinge mass M_cc of `want` (1e-9).
pub fn assert_same_modes(got: &ModalModel, want: &ModalModel) {
    for (f, w) in got
        .elastic_frequencies_hz()
        .iter()
        .zip(want.elastic_frequencies_hz())
    {
        assert!(rel(*f, *w) < 1e-9, "{f} Hz vs {w} Hz");
    }
    assert!(rel(got.m_cc(), want.m_cc()) < 1e-9);
}

/// The general structure of the deck `text`, read as file `file`.
pub fn structure(text: &str, file: &str) -> DeckStructure {
    let deck = Deck::parse(text, file).unwrap();
    DeckStructure::from_bulk(&BulkData::from_deck(&deck).unwrap(), file.as_ref()).unwrap()
}

/// The error reading the deck `text` (file `file`) into a general structure: the bulk data's
/// or the structure's.
pub fn structure_error(text: &str, file: &str) -> String {
    let deck = Deck::parse(text, file).unwrap();
    BulkData::from_deck(&deck)
        .and_then(|b| DeckStructure::from_bulk(&b, file.as_ref()))
        .map(|_| ())
        .unwrap_err()
        .to_string()
}

/// The structure's error on the deck `text` (file `file`), whose bulk data read.
pub fn from_bulk_error(text: &str, file: &str) -> String {
    let deck = Deck::parse(text, file).unwrap();
    DeckStructure::from_bulk(&BulkData::from_deck(&deck).unwrap(), file.as_ref())
        .map(|_| ())
        .unwrap_err()
        .to_string()
}

//! Decks read and exported again (`asefin export nastran`), then read back: a deck with
//! Nastran's lumped plate mass (`tiny_fin.bdf` without its PARAM,COUPMASS,1) is exported with
//! PARAM,COUPMASS,-1, a deck with CTRIA3 plate elements (CQUAD4 5 cut into two triangles) with
//! CTRIA3 cards, and both read back to the same modes (1e-9); a deck whose spindle is a CBAR
//! is refused by the export by name.
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::model::ModelFile;
use asefin::nastran::export_decks;
use asefin_modal::MassMatrix;
use asefin_nastran::FieldFormat;
use asefin_nastran::fin::{DeckOptions, FinDeck};
use std::path::PathBuf;

fn decks() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../asefin-nastran/tests/data/decks")
}

/// The model of `deck` (the tiny fin's hinge spring and shaft inertia) written into `dir`, its
/// pipeline, and the exported SOL 103 deck read back; asserts that the read-back modes equal the
/// model's (1e-9).
fn export_and_read_back(dir: &std::path::Path, deck: &str) -> (Pipeline, String, FinDeck) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("fin.bdf"), deck).unwrap();
    std::fs::write(
        dir.join("m.toml"),
        "[structure]\nsource = \"nastran\"\nbdf = \"fin.bdf\"\nhinge_spring = 300\nshaft_inertia = 1.0e-5\n",
    )
    .unwrap();
    let p = Pipeline::new(ModelFile::from_path(&dir.join("m.toml")).unwrap());
    let want = p.structure().unwrap().modal_model(3, 0.0).unwrap();
    let sol103 = export_decks(&p, FieldFormat::Large).unwrap().sol103;
    let options = DeckOptions {
        hinge_spring: Some(800_001),
        ..DeckOptions::default()
    };
    let back = FinDeck::parse(&sol103, "sol103.bdf", &options).unwrap();
    let got = back.structure().unwrap().modal_model(3, 0.0).unwrap();
    for (a, b) in got
        .elastic_frequencies_hz()
        .iter()
        .zip(want.elastic_frequencies_hz())
    {
        assert!((a / b - 1.0).abs() < 1e-9, "{a} Hz vs {b} Hz");
    }
    (p, sol103, back)
}

#[test]
fn lumped_deck_exports_lumped_and_reads_back() {
    let dir = crate::support::Scratch::new("lumped");
    let text = std::fs::read_to_string(decks().join("tiny_fin.bdf")).unwrap();
    let (p, sol103, back) = export_and_read_back(&dir, &text.replace("PARAM,COUPMASS,1\n", ""));
    assert_eq!(p.structure().unwrap().plate_mass(), MassMatrix::Lumped);
    let parsed = asefin_nastran::Deck::parse(&sol103, "sol103.bdf").unwrap();
    let coupmass = parsed
        .cards_named("PARAM")
        .find(|c| c.field(0) == "COUPMASS")
        .map(|c| c.field(1).to_string());
    assert_eq!(coupmass.as_deref(), Some("-1"));
    assert_eq!(back.mass, MassMatrix::Lumped);
    // A CBAR spindle: refused by the export.
    let bar = text
        .lines()
        .filter(|l| !l.starts_with("CELAS2"))
        .map(|l| match l {
            _ if l.starts_with("GRID    101") => "GRID,101,,.07,-.04,0.".to_string(),
            _ if l.starts_with("ENDDATA") => {
                "CBAR,300,7,100,101,1.,0.,0.\nPBAR,7,9,7.-5,4.-10,3.-10,7.-10\nMAT1,9,2.+11,,.3,7800.\nENDDATA".to_string()
            }
            _ => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(dir.join("fin.bdf"), bar).unwrap();
    let p = Pipeline::new(ModelFile::from_path(&dir.join("m.toml")).unwrap());
    let e = export_decks(&p, FieldFormat::Large)
        .unwrap_err()
        .to_string();
    assert!(e.contains("CBAR spindle"), "{e}");
}

#[test]
fn triangles_export_as_ctria3_and_read_back() {
    let dir = crate::support::Scratch::new("tria");
    let text = std::fs::read_to_string(decks().join("tiny_fin.bdf")).unwrap();
    let quad = "CQUAD4,5,1,6,7,11,10\n";
    assert!(text.contains(quad));
    let cut = text.replace(quad, "CTRIA3,20,1,6,7,11\nCTRIA3,21,1,6,11,10\n");
    let (p, sol103, back) = export_and_read_back(&dir, &cut);
    assert_eq!(p.structure().unwrap().mesh().element_count(), 10);
    let parsed = asefin_nastran::Deck::parse(&sol103, "sol103.bdf").unwrap();
    assert_eq!(parsed.cards_named("CTRIA3").count(), 2);
    assert_eq!(parsed.cards_named("CQUAD4").count(), 8);
    assert_eq!(back.mesh.element_count(), 10);
}

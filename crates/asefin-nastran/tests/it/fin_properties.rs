//! The deck's shell properties and material damping as the builder takes them
//! (`tests/data/decks/tiny_fin.bdf` edited): PSHELL MID1 ≠ MID2 (bending from MID2, mass from
//! MID1's density: the modes of the same deck with MID2's E and MID1's ρ, 1e-12), MID3 blank
//! (noted), MID3 of the same or another shear modulus (taken, refused), MAT1 GE as the modal
//! damping ζ = GE/2 without PARAM,G (and noted as not added with it), MAT8 G1Z/G2Z blank (noted).

#![allow(clippy::unwrap_used)]

use asefin_nastran::fin::FinDeck;

use crate::support::{fin_error, fin_frequencies, tiny_fin, tiny_fin_options, with_cquad4_mcid_0};

const PSHELL: &str = "PSHELL,1,1,2.128384-3,1,,1";
const MAT1: &str = "MAT1           1   55.+9             .30   1600.";

fn frequencies(text: &str) -> Vec<f64> {
    fin_frequencies(text, &tiny_fin_options())
}

#[test]
fn membrane_material_gives_the_mass_bending_material_the_stiffness() {
    let text = tiny_fin();
    // MID1 = 5: another E (membrane only) and density 2000.
    let split = text
        .replace(PSHELL, "PSHELL,1,5,2.128384-3,1,,1")
        .replace(MAT1, &format!("{MAT1}\nMAT1,5,70.+9,,.33,2000."));
    let fin = FinDeck::parse(&split, "fin.bdf", &tiny_fin_options()).unwrap();
    assert!(
        fin.notes.iter().any(|n| n.contains("MID1 = 5")),
        "{:?}",
        fin.notes
    );
    // The same plate with MID2's E and ν and MID1's density on one material.
    let one = text.replace(MAT1, "MAT1           1   55.+9             .30   2000.");
    for (a, b) in frequencies(&split).iter().zip(frequencies(&one)) {
        assert!((a / b - 1.0).abs() < 1e-12, "{a} vs {b}");
    }
    // And not the modes of MID1's density ignored.
    assert!((frequencies(&split)[0] / frequencies(&text)[0] - 1.0).abs() > 1e-3);
}

#[test]
fn transverse_shear_material() {
    let text = tiny_fin();
    let blank = text.replace(PSHELL, "PSHELL,1,1,2.128384-3,1");
    let fin = FinDeck::parse(&blank, "fin.bdf", &tiny_fin_options()).unwrap();
    assert!(
        fin.notes.iter().any(|n| n.contains("MID3 is blank")),
        "{:?}",
        fin.notes
    );
    // MID3 = 6 with the same G = E/2(1 + ν) = 21.153846 GPa (given as G and ν): taken.
    let g = 55e9 / 2.6;
    let same = text
        .replace(PSHELL, "PSHELL,1,1,2.128384-3,1,,6")
        .replace(MAT1, &format!("{MAT1}\nMAT1,6,,{g},.25,1600."));
    for (a, b) in frequencies(&same).iter().zip(frequencies(&text)) {
        assert!((a / b - 1.0).abs() < 1e-12, "{a} vs {b}");
    }
    let other = text
        .replace(PSHELL, "PSHELL,1,1,2.128384-3,1,,6")
        .replace(MAT1, &format!("{MAT1}\nMAT1,6,,{},.25,1600.", 0.5 * g));
    let e = fin_error(&other, &tiny_fin_options());
    assert!(e.contains("PSHELL 1") && e.contains("MID3 = 6"), "{e}");
}

#[test]
fn material_damping_ge() {
    let text = tiny_fin();
    let with_ge = text.replace(MAT1, &format!("{MAT1}                .06"));
    // With PARAM,G = 0.04: ζ = G/2, GE noted as not added.
    let fin = FinDeck::parse(&with_ge, "fin.bdf", &tiny_fin_options()).unwrap();
    assert_eq!(fin.damping_ratio, Some(0.02));
    assert!(
        fin.notes
            .iter()
            .any(|n| n.contains("GE = 0.06") && n.contains("not added"))
    );
    // Without PARAM,G: ζ = GE/2.
    let alone = with_ge.replace("PARAM,G,0.04\n", "");
    let fin = FinDeck::parse(&alone, "fin.bdf", &tiny_fin_options()).unwrap();
    assert_eq!(fin.damping_ratio, Some(0.03));
    assert!(
        fin.notes.iter().any(|n| n.contains("ζ = GE/2")),
        "{:?}",
        fin.notes
    );
    // Neither: none.
    let none = text.replace("PARAM,G,0.04\n", "");
    assert_eq!(
        FinDeck::parse(&none, "fin.bdf", &tiny_fin_options())
            .unwrap()
            .damping_ratio,
        None
    );
}

#[test]
fn mat8_without_transverse_shear_moduli_is_noted() {
    let text = with_cquad4_mcid_0(
        &tiny_fin()
            .replace(PSHELL, "PCOMP,1,,,,,,,SYM,+P\n+P,8,.5-3,0.,,8,.5-3,90.")
            .replace(MAT1, "MAT8,8,130.+9,9.+9,.3,5.+9,,,1600."),
    );
    let fin = FinDeck::parse(&text, "fin.bdf", &tiny_fin_options()).unwrap();
    assert!(
        fin.notes
            .iter()
            .any(|n| n.contains("MAT8 8: G1Z/G2Z blank")),
        "{:?}",
        fin.notes
    );
}

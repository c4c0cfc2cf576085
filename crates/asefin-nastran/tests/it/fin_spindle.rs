//! The hinge spindle as a CBAR/PBAR (`tests/data/decks/tiny_fin.bdf` with its three CELAS2
//! springs replaced by one steel bar from the shaft top 100 down the hinge axis to the
//! transmission output 101): the shaft's torsion GJ/L, plunge 12EI/L³ and roll 4EI/L, their
//! coupling 6EI/L² (the condensed 2 × 2 bending block gives the cantilever tip flexibilities
//! L³/3EI and L²/2EI), the bar's torsional mass as the shaft inertia ρI_pL; the modes equal
//! those of the same fin from parameters with those springs and matrices; the refusals.

#![allow(clippy::unwrap_used)]

use asefin_modal::{MassMatrix, RootAttachment, Shaft, ShaftMatrices};
use asefin_nastran::fin::{DeckOptions, FinDeck};

use crate::support::{
    assert_same_modes, fin_error, reference_mesh, reference_structure, rel, tiny_fin,
};

const L: f64 = 0.04;
const E: f64 = 200e9;
const NU: f64 = 0.3;
const RHO: f64 = 7800.0;
const A: f64 = 7.0e-5;
const I1: f64 = 4.0e-10;
const I2: f64 = 3.0e-10;
const J: f64 = 7.0e-10;

/// The deck with the bar (orientation `orient`, extra bar fields `tail`) and S's in-plane
/// constraint `spc_s` (the deck's `SPC1,1,126,100` line replaced).
fn deck(orient: &str, tail: &str, spc_s: &str) -> String {
    let text = tiny_fin();
    let mut out: Vec<String> = Vec::new();
    for line in text.lines() {
        if line.starts_with("CELAS2") {
            continue;
        }
        if line.starts_with("GRID    101") {
            out.push(format!("GRID,101,,.07,{},0.", -L));
            continue;
        }
        if line.starts_with("SPC1,1,126,100") {
            if !spc_s.is_empty() {
                out.push(spc_s.to_string());
            }
            continue;
        }
        if line.starts_with("ENDDATA") {
            out.push(format!("CBAR,300,7,100,101,{orient}{tail}"));
            out.push(format!("PBAR,7,9,{A},{I1},{I2},{J}"));
            out.push(format!("MAT1,9,{E},,{NU},{RHO}"));
        }
        out.push(line.to_string());
    }
    out.join("\n")
}

fn options() -> DeckOptions {
    DeckOptions {
        hinge_spring: Some(300),
        ..DeckOptions::default()
    }
}

#[test]
fn bar_spindle_gives_beam_springs_and_coupling() {
    let g = E / (2.0 * (1.0 + NU));
    // v = x: w bends in plane 2 (I2); v = z: in plane 1 (I1).
    for (orient, i) in [("1.,0.,0.", I2), ("0.,0.,1.", I1)] {
        for spc in ["SPC1,1,126,100", ""] {
            let fin = FinDeck::parse(&deck(orient, "", spc), "fin.bdf", &options()).unwrap();
            let s = fin.shaft.unwrap();
            let ei = E * i;
            assert!(rel(s.torsional_stiffness, g * J / L) < 1e-12, "{s:?}");
            assert!(rel(s.translational_stiffness.unwrap(), 12.0 * ei / L.powi(3)) < 1e-12);
            assert!(rel(s.bending_stiffness.unwrap(), 4.0 * ei / L) < 1e-12);
            let x = fin.spindle.unwrap();
            let c = x.stiffness[0][1];
            assert!(rel(c.abs(), 6.0 * ei / (L * L)) < 1e-12, "{c}");
            // Tip flexibility of the condensed 2 × 2 block: the cantilever's.
            let (k3, k4) = (12.0 * ei / L.powi(3), 4.0 * ei / L);
            let det = k3 * k4 - c * c;
            assert!(rel(k4 / det, L.powi(3) / (3.0 * ei)) < 1e-10);
            assert!(rel(c.abs() / det, L * L / (2.0 * ei)) < 1e-10);
            // Consistent mass (COUPMASS 1): the torsion rod ρ I_p L (J_s/6 [[2, 1], [1, 2]]) and
            // the bending mass of S (156/420 ρAL).
            let jp = RHO * (I1 + I2) * L;
            assert!(rel(x.mass[2][2], jp / 3.0) < 1e-12 && rel(x.mass[2][3], jp / 6.0) < 1e-12);
            assert!(rel(x.mass[0][0], 156.0 / 420.0 * RHO * A * L) < 1e-12);
            assert!(rel(x.mass[1][1], 4.0 / 420.0 * RHO * A * L.powi(3)) < 1e-12);
        }
    }
    // Lumped (no PARAM,COUPMASS): ρAL/2 on w_s, the rotations massless.
    let text = deck("1.,0.,0.", "", "SPC1,1,126,100").replace("PARAM,COUPMASS,1\n", "");
    let fin = FinDeck::parse(&text, "fin.bdf", &options()).unwrap();
    let m = fin.spindle.unwrap().mass;
    assert!(rel(m[0][0], 0.5 * RHO * A * L) < 1e-12, "{m:?}");
    assert_eq!((m[1][1], m[2][2], m[3][3], m[0][1]), (0.0, 0.0, 0.0, 0.0));
}

/// The deck's modes against the same fin from parameters: the shaft springs and the spindle
/// matrices written out from the closed forms (1e-9).
#[test]
fn bar_spindle_modes_equal_the_fin_from_parameters() {
    let fin = FinDeck::parse(
        &deck("1.,0.,0.", "", "SPC1,1,126,100"),
        "fin.bdf",
        &options(),
    )
    .unwrap();
    let modes = fin.structure().unwrap().modal_model(3, 0.02).unwrap();
    let g = E / (2.0 * (1.0 + NU));
    let ei = E * I2;
    let (mass, jp) = (RHO * A * L, RHO * (I1 + I2) * L);
    let shaft = Shaft {
        torsional_stiffness: g * J / L,
        bending_stiffness: Some(4.0 * ei / L),
        translational_stiffness: Some(12.0 * ei / L.powi(3)),
        inertia: 0.0,
        attachment: RootAttachment::WholeRootChord,
    };
    // S is end A at y = 0, the bar runs to −y: w_s and θx_s couple with the sign of the beam's
    // end A in plane 2 rotated onto (w, θx).
    let c = fin.spindle.unwrap().stiffness[0][1];
    let mut extra = ShaftMatrices::default();
    extra.stiffness[0][1] = c;
    extra.stiffness[1][0] = c;
    let mc = c.signum() * 22.0 / 420.0 * mass * L;
    extra.mass = [
        [156.0 / 420.0 * mass, mc, 0.0, 0.0],
        [mc, 4.0 / 420.0 * mass * L * L, 0.0, 0.0],
        [0.0, 0.0, jp / 3.0, jp / 6.0],
        [0.0, 0.0, jp / 6.0, jp / 3.0],
    ];
    let want = reference_structure(reference_mesh(), Some(shaft), MassMatrix::Consistent)
        .with_shaft_matrices(&extra)
        .unwrap()
        .modal_model(3, 0.02)
        .unwrap();
    assert_same_modes(&modes, &want);
    // The coupling matters: without it the modes differ.
    let uncoupled = FinDeck::parse(
        &deck("1.,0.,0.", "", "SPC1,1,126,100"),
        "fin.bdf",
        &options(),
    )
    .map(|mut f| {
        f.spindle = None;
        f.structure().unwrap().modal_model(3, 0.02).unwrap()
    })
    .unwrap();
    let d = rel(
        uncoupled.elastic_frequencies_hz()[0],
        modes.elastic_frequencies_hz()[0],
    );
    assert!(d > 1e-6, "{d}");
}

#[test]
fn bar_refusals_name_card_and_field() {
    let opts = options();
    for (orient, tail, want) in [
        ("1.,0.,0.", "\n,,,.01", "offsets W1A-W3B"),
        ("1.,0.,0.", "\n,4", "pin flags"),
        ("0.,1.,0.", "", "beam orientation"),
        (",,", "", "orientation X1-X3 or G0"),
    ] {
        let e = fin_error(&deck(orient, tail, "SPC1,1,126,100"), &opts);
        assert!(
            e.contains("CBAR 300") && e.contains(want),
            "{orient}{tail}: {e}"
        );
    }
    // K1 on the PBAR's third line.
    let text = deck("1.,0.,0.", "", "SPC1,1,126,100").replace(
        &format!("PBAR,7,9,{A},{I1},{I2},{J}"),
        &format!("PBAR,7,9,{A},{I1},{I2},{J}\n,,,,,,,,\n,.8"),
    );
    let e = fin_error(&text, &opts);
    assert!(e.contains("PBAR 7") && e.contains("K1, K2"), "{e}");
    // A bar elsewhere than S–B.
    let text =
        deck("1.,0.,0.", "", "SPC1,1,126,100").replace("CBAR,300,7,100,101", "CBAR,300,7,100,16");
    let e = fin_error(&text, &opts);
    assert!(e.contains("CBAR 300"), "{e}");
    // A bar without naming it as the hinge.
    let e = fin_error(
        &deck("1.,0.,0.", "", "SPC1,1,126,100"),
        &DeckOptions {
            hinge_grid: Some(101),
            ..DeckOptions::default()
        },
    );
    assert!(e.contains("CBAR 300") && e.contains("hinge_spring"), "{e}");
}

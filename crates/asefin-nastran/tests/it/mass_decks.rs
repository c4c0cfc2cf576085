//! Mass and coordinate cards as users write them, against a second way of writing the same
//! model (each of which a closed-form test elsewhere checks): CONM1 against CONM2, in the basic
//! system and in a turned CORD2R; CMASS1 + PMASS against the 2 kg on 800 N/m closed form;
//! CORD1R and CORD1C against the CORD2R and CORD2C through the same points; RBE3 with ALPHA
//! (thermal only) against the same RBE3 without it; scalar points against the two-mass chain.

#![allow(clippy::unwrap_used)]

use asefin_nastran::Deck;
use asefin_nastran::bulk::BulkData;
use asefin_nastran::structure::DeckStructure;

use crate::support;

fn structure(text: &str) -> DeckStructure {
    support::structure(text, "mass.bdf")
}

fn eigenvalues(text: &str, count: usize) -> Vec<f64> {
    structure(text).model.modes(count).unwrap().eigenvalues
}

fn same(a: &[f64], b: &[f64], tolerance: f64) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!((x / y - 1.0).abs() < tolerance, "{a:?} against {b:?}");
    }
}

/// A 4 kg body 0.3 m aft and 0.1 m above its grid, inertia diag(0.02, 0.03, 0.04) about its
/// centre, on six springs to ground: the CONM1 of its rigid-body mass matrix
/// M = [[m I, −m [r]ₓ], [m [r]ₓ, J + m (|r|² I − r rᵀ)]] (lower triangle as written) has the
/// CONM2's six modes to 1e-12, in the basic system and written in an oblique CORD2R (r and J
/// taken to its axes as R r and R J Rᵀ; an oblique system, so a transposed turn is no
/// symmetry of the springs).
#[test]
fn conm1_is_the_same_body_as_conm2() {
    let springs = "GRID,1,,1.,2.,0.\nCELAS2,11,1.e4,1,1\nCELAS2,12,2.e4,1,2\nCELAS2,13,3.e4,1,3\nCELAS2,14,4.e3,1,4\nCELAS2,15,5.e3,1,5\nCELAS2,16,6.e3,1,6\nCORD2R,5,,0.,0.,0.,.3,.5,.8,\n,1.,.2,-.1\n";
    let conm2 = eigenvalues(
        &format!("{springs}CONM2,1,1,0,4.,0.3,0.,0.1,\n,0.02,0.,0.03,0.,0.,0.04\n"),
        6,
    );
    // The matrix of offset r and inertia J in a system's axes, as CONM1's lower triangle.
    let conm1 = |cid: i64, r: [f64; 3], j: [[f64; 3]; 3]| -> String {
        let m = 4.0;
        let rx = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]];
        let rr: f64 = r.iter().map(|x| x * x).sum();
        let mut full = [[0.0; 6]; 6];
        for i in 0..3 {
            full[i][i] = m;
            for k in 0..3 {
                full[i][3 + k] = -m * rx[i][k];
                full[3 + i][k] = m * rx[i][k];
                let diagonal = if i == k { m * rr } else { 0.0 };
                full[3 + i][3 + k] = j[i][k] + diagonal - m * r[i] * r[k];
            }
        }
        let lower: Vec<String> = (0..6)
            .flat_map(|row| (0..=row).map(move |col| (row, col)))
            .map(|(row, col)| format!("{:e}", full[row][col]))
            .collect();
        // M11-M32 (five) on the first line, then eight per continuation.
        let mut text = format!("CONM1,1,1,{cid},{}\n", lower[..5].join(","));
        for chunk in lower[5..].chunks(8) {
            text += &format!(",{}\n", chunk.join(","));
        }
        text
    };
    let (r, j) = (
        [0.3, 0.0, 0.1],
        [[0.02, 0.0, 0.0], [0.0, 0.03, 0.0], [0.0, 0.0, 0.04]],
    );
    let basic = eigenvalues(&format!("{springs}{}", conm1(0, r, j)), 6);
    same(&basic, &conm2, 1e-12);
    // System 5's axes: e_z along A→B, e_y = e_z × (C − A) normalized, e_x = e_y × e_z.
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x / n)
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let ez = unit([0.3, 0.5, 0.8]);
    let ey = unit(cross(ez, [1.0, 0.2, -0.1]));
    let rows = [cross(ey, ez), ey, ez];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let r_local = rows.map(|e| dot(e, r));
    let j_local = rows.map(|ei| rows.map(|ek| (0..3).map(|p| ei[p] * j[p][p] * ek[p]).sum()));
    let turned = eigenvalues(&format!("{springs}{}", conm1(5, r_local, j_local)), 6);
    same(&turned, &conm2, 1e-12);
}

/// 2 kg on 800 N/m, the other components held: ω² = 400 by CMASS1 + PMASS as by CMASS2.
#[test]
fn cmass1_takes_its_pmass() {
    let base = "GRID,1,,0.,0.,0.,,12456\nCELAS2,1,800.,1,3\n";
    let by_pmass = eigenvalues(&format!("{base}CMASS1,2,7,1,3\nPMASS,7,2.\n"), 1);
    assert!((by_pmass[0] - 400.0).abs() < 1e-9, "{by_pmass:?}");
    let deck = Deck::parse(&format!("{base}CMASS1,2,7,1,3\nPMASS,8,2.\n"), "mass.bdf").unwrap();
    let e = BulkData::from_deck(&deck).unwrap_err().to_string();
    assert!(
        e.contains("mass.bdf:3") && e.contains("CMASS1 2") && e.contains("PMASS"),
        "{e}"
    );
}

/// A CONROD from a clamped grid to a grid written in a CORD1R (and a CORD1C) through three
/// grids: at the same place, with the same displacement axes and the same stretching mode, as
/// the same grid written in the CORD2R (CORD2C) through the three grids' positions.
#[test]
fn cord1_systems_are_the_cord2_through_their_grids() {
    let points = "GRID,91,,0.5,0.2,0.\nGRID,92,,0.5,0.2,1.\nGRID,93,,1.5,0.7,0.\n";
    let rod = "MAT1,3,7.0e10,,0.33,2700.\nGRID,1,,0.,0.,0.,,123456\nCONROD,1,1,2,3,1.e-4,1.e-9\n";
    for (cord1, cord2, x) in [
        (
            "CORD1R,4,91,92,93\n",
            "CORD2R,4,,0.5,0.2,0.,0.5,0.2,1.,\n,1.5,0.7,0.\n",
            "1.,0.5,0.3",
        ),
        (
            "CORD1C,4,91,92,93\n",
            "CORD2C,4,,0.5,0.2,0.,0.5,0.2,1.,\n,1.5,0.7,0.\n",
            "1.2,40.,0.3",
        ),
    ] {
        let grid = format!("GRID,2,4,{x},4,23456\n");
        let a = structure(&format!("{points}{cord1}{rod}{grid}"));
        let b = structure(&format!("{points}{cord2}{rod}{grid}"));
        let (pa, pb) = (a.model.position(1).unwrap(), b.model.position(1).unwrap());
        assert!(
            (0..3).all(|k| (pa[k] - pb[k]).abs() < 1e-14),
            "{pa:?} against {pb:?}"
        );
        same(
            &a.model.modes(1).unwrap().eigenvalues,
            &b.model.modes(1).unwrap().eigenvalues,
            1e-12,
        );
    }
    // A CORD1R whose grid lies in another CORD1R is placed after it.
    let chained = format!(
        "{points}CORD1R,4,91,92,93\nGRID,94,4,0.,0.,2.\nGRID,95,4,1.,0.,2.\nGRID,96,4,0.,1.,2.\nCORD1R,6,94,96,95\n{rod}GRID,2,6,1.,0.,0.\n"
    );
    let s = structure(&chained);
    assert_eq!(s.model.grid_count(), 8);
    let deck = Deck::parse(&format!("{points}CORD1R,4,91,92,99\n"), "mass.bdf").unwrap();
    let e = BulkData::from_deck(&deck).unwrap_err().to_string();
    assert!(e.contains("CORD1R 4") && e.contains("99"), "{e}");
}

/// RBE3 with ALPHA (a thermal expansion coefficient) gives the same modes as without it.
#[test]
fn rbe3_alpha_changes_no_mode() {
    let base = "GRID,1,,0.,0.,0.,,12456\nGRID,2,,1.,0.,0.,,12456\nGRID,3,,0.25,0.,0.,,12456\nCELAS2,11,1.e4,1,3\nCELAS2,12,1.e4,2,3\nCMASS2,21,2.,3,3\n";
    let plain = eigenvalues(&format!("{base}RBE3,30,,3,3,1.,3,1,,\n,3.,3,2\n"), 1);
    let thermal = eigenvalues(
        &format!("{base}RBE3,30,,3,3,1.,3,1,,\n,3.,3,2,,,,,\n,ALPHA,1.2e-5\n"),
        1,
    );
    same(&plain, &thermal, 1e-15);
}

/// Two masses in a chain of springs, ground–k–m–k–m: ω² = (3 ∓ √5)/2 · k/m. Written on
/// scalar points (SPOINT with CELAS4 and CMASS4; CELAS3/CMASS3 by property, the points named
/// only by the elements; CELAS2 with component 0 joining a scalar point to a grid's z), every
/// form has the closed form's two eigenvalues to 1e-12.
#[test]
fn scalar_points_carry_springs_and_masses() {
    let (k, m) = (800.0, 2.0);
    let root5 = 5f64.sqrt();
    let want = [0.5 * (3.0 - root5) * k / m, 0.5 * (3.0 + root5) * k / m];
    for deck in [
        "SPOINT,7,8\nCELAS4,1,800.,7\nCELAS4,2,800.,7,8\nCMASS4,3,2.,7\nCMASS4,4,2.,8\n",
        "CELAS3,1,5,7\nCELAS3,2,5,7,8\nPELAS,5,800.\nCMASS3,3,6,7\nCMASS3,4,6,8\nPMASS,6,2.\n",
        "GRID,1,,0.,0.,0.,,12456\nSPOINT,8\nCELAS2,1,800.,1,3\nCELAS2,2,800.,1,3,8,0\nCMASS2,3,2.,1,3\nCMASS2,4,2.,8\n",
    ] {
        let s = structure(deck);
        let got = s.model.modes(2).unwrap().eigenvalues;
        same(&got, &want, 1e-12);
        assert!(s.grid_ids.ends_with(&[8]), "{:?}", s.grid_ids);
    }
}

/// A scalar point that is also a GRID, a GRID named with component 0, and a scalar point given
/// a component: one-line errors naming the card.
#[test]
fn scalar_point_mistakes_are_named() {
    let error = |text: &str| support::structure_error(text, "mass.bdf");
    let e = error("GRID,7,,0.,0.,0.\nSPOINT,7\n");
    assert!(e.contains("SPOINT") && e.contains("also a GRID"), "{e}");
    let e = error("GRID,7,,0.,0.,0.\nCELAS2,1,800.,7,0\n");
    assert!(e.contains("CELAS2 1") && e.contains("7 is a GRID"), "{e}");
    let e = error("SPOINT,8\nCMASS2,1,2.,8,3\n");
    assert!(e.contains("CMASS2 1") && e.contains("scalar point"), "{e}");
    // Cards that join GRIDs refuse a scalar point (it has no position).
    let beam =
        "GRID,1,,0.,0.,0.\nSPOINT,8\nMAT1,1,2.1e11,,.3,7850.\nPBAR,1,1,1.e-4,1.e-9,1.e-9,2.e-9\n";
    for (card, name) in [
        ("CBAR,5,1,1,8,0.,0.,1.\n", "CBAR 5"),
        ("CBAR,5,1,8,1,0.,0.,1.\n", "CBAR 5"),
        ("CONM2,5,8,0,2.\n", "CONM2 5"),
        ("SPC1,5,3,8\n", "SPC1 5"),
    ] {
        let e = error(&format!("{beam}{card}"));
        assert!(
            e.contains(name) && e.contains("8") && e.contains("scalar point"),
            "{e}"
        );
    }
}

/// A scalar point held by SPC1 with component 0, and the second element of a CMASS4 card:
/// two masses on two points, one held, leave one mode, ω² = k/m.
#[test]
fn scalar_points_are_held_and_cmass4_carries_two_elements() {
    let deck = "SPOINT,7,8\nCELAS4,1,800.,7\nCELAS4,2,300.,8\nCMASS4,3,2.,7,,4,5.,8\nSPC1,1,0,7\n";
    let got = eigenvalues(deck, 2);
    same(&got, &[300.0 / 5.0], 1e-12);
}

/// A CBUSH between grids 0.5 m apart on an oblique line (x_e from GA to GB, v = X1–X3 = basic
/// z, so y_e = v and z_e = x_e × v), spring point at S = 0.3, carrying a 3 kg body at GB: the same
/// six eigenvalues (1e-12) as the spring written at the spring point between two coincident
/// grids, each joined to an end by an RBAR, along a CORD2R of the element axes (CID).
#[test]
fn cbush_between_distinct_grids_acts_at_its_spring_point() {
    let body = "CONM2,9,2,0,3.,0.,0.,0.,\n,0.02,0.,0.03,0.,0.,0.04\nPBUSH,5,K,1.e5,2.e4,3.e4,400.,500.,600.\n";
    // x_e = (0.6, 0.8, 0), v = (0, 0, 1): z_e = x_e × v = (0.8, −0.6, 0), y_e = z_e × x_e.
    let direct = format!(
        "GRID,1,,0.,0.,0.,,123456\nGRID,2,,0.3,0.4,0.\nCBUSH,7,5,1,2,0.,0.,1.\n,0.3\n{body}"
    );
    let linked = format!(
        "GRID,1,,0.,0.,0.,,123456\nGRID,2,,0.3,0.4,0.\nGRID,3,,0.09,0.12,0.\nGRID,4,,0.09,0.12,0.\n\
         RBAR,11,1,3,123456,,,123456\nRBAR,12,2,4,123456,,,123456\n\
         CORD2R,8,,0.,0.,0.,0.8,-0.6,0.,\n,0.6,0.8,0.\nCBUSH,7,5,3,4,,,,8\n{body}"
    );
    same(&eigenvalues(&direct, 6), &eigenvalues(&linked, 6), 1e-12);
    // Without an orientation or CID the element has no y axis: refused by name.
    let e = support::from_bulk_error(
        "GRID,1,,0.,0.,0.\nGRID,2,,0.3,0.4,0.\nCBUSH,7,5,1,2\nPBUSH,5,K,1.e5\n",
        "mass.bdf",
    );
    assert!(e.contains("CBUSH 7") && e.contains("orientation"), "{e}");
}

/// A CONM1, CONM2 or CBUSH in a cylindrical system: refused, naming the card and the field.
#[test]
fn masses_and_bushes_in_curvilinear_systems_are_named() {
    let base = "GRID,1,,1.,0.,0.\nGRID,2,,1.,1.,0.\nCORD2C,4,,0.,0.,0.,0.,0.,1.,\n,1.,0.,0.\nPBUSH,5,K,1.e5\n";
    for (card, field) in [
        ("CONM1,7,1,4,2.\n", "CID = 4"),
        ("CONM2,7,1,4,2.\n", "CID = 4"),
        ("CBUSH,7,5,1,2,,,,4\n", "CID = 4"),
        ("CBUSH,7,5,1,2,0.,0.,1.\n,,4,0.,0.5\n", "OCID = 4"),
    ] {
        let e = support::from_bulk_error(&format!("{base}{card}"), "mass.bdf");
        let name = card.split(',').next().unwrap();
        assert!(
            e.contains(&format!("{name} 7")) && e.contains(field) && e.contains("rectangular"),
            "{e}"
        );
    }
}

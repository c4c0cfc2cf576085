//! The general structure of a deck (`asefin_nastran::structure`) against independent truth:
//! the BAH wing's bulk data (CBAR stick, RBE2 and RBAR chains, CONM2, SPC1 leaving plunge and
//! pitch free) against MSC Nastran's own real eigenvalues in the deck's f06; decks written as
//! users write them against closed forms (a CBAR cantilever, a CONROD chain, a rigid plate on
//! plunge and pitch springs) and against the fin builder's reading of a plate deck.

#![allow(clippy::unwrap_used)]

use asefin_nastran::bulk::BulkData;
use asefin_nastran::structure::DeckStructure;
use asefin_nastran::{Deck, F06};
use std::path::PathBuf;

use crate::support;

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

/// The BAH wing's structure rewritten by pyNastran with other cards that give Nastran the same
/// matrices (CBEAM + PBEAM for CBAR + PBAR, CONM1 at the beam grids for the RBE2s and their
/// CONM2 masses, the body grids in a CORD1R; `data/README.md`): the f06's normal modes of the
/// original run, within 1e-6 as the original deck.
#[test]
fn bah_wing_rewritten_with_beams_conm1_and_cord1r_keeps_nastrans_modes() {
    let path = data("bah_plane/bah_beams_conm1.bdf");
    let bulk = BulkData::from_deck(&Deck::read(&path).unwrap()).unwrap();
    assert!(bulk.conm1s.len() == 5 && bulk.cbars.values().all(|b| b.card.name == "CBEAM"));
    let structure = DeckStructure::from_bulk(&bulk, &path).unwrap();
    let modes = structure.model.modes(8).unwrap();
    let f06 = F06::read(data("bah_plane/bah_plane_qhh.f06")).unwrap();
    let nastran = f06.real_eigen_table("BEFORE AUGMENTATION", "bah").unwrap();
    assert_eq!(modes.rigid_body_count(1e-9), 2);
    for (got, row) in modes.frequencies_hz().iter().zip(&nastran.rows).skip(2) {
        assert!(
            (got / row.cycles - 1.0).abs() < 1e-6,
            "mode {}: {got} Hz against Nastran's {} Hz",
            row.mode,
            row.cycles
        );
    }
}

/// The general structure of deck `text`.
fn structure(text: &str) -> DeckStructure {
    support::structure(text, "user.bdf")
}

/// A steel cantilever along x written as a user would: `n` CBARs of a 20 × 10 mm solid
/// rectangle oriented by G0 = grid 99 above the root (v = +z, whatever the displacement
/// systems: X1-X3 would be in GA's), root clamped by SPC1, coupled mass, every grid in
/// displacement system `cd`.
fn cantilever_deck(n: usize, length: f64, cd: i64) -> String {
    let (b, h) = (0.02_f64, 0.01_f64);
    let (area, i_z, i_y) = (b * h, h * b.powi(3) / 12.0, b * h.powi(3) / 12.0);
    let mut s = String::from(
        "PARAM,COUPMASS,1\nMAT1,1,2.1e11,,0.3,7850.\nCORD2R,7,,0.,0.,0.,0.3,0.4,0.866,\n,1.,0.,0.\nSPC1,1,123456,1\n",
    );
    s += &format!(
        "PBAR,1,1,{area:e},{i_y:e},{i_z:e},{:e}\n",
        0.5 * (i_y + i_z)
    );
    for g in 0..=n {
        s += &format!(
            "GRID,{},,{:e},0.,0.,{cd}\n",
            g + 1,
            length * g as f64 / n as f64
        );
    }
    s += "GRID,99,,0.,0.,1.,,123456\n";
    for e in 0..n {
        s += &format!("CBAR,{},1,{},{},99\n", e + 1, e + 1, e + 2);
    }
    s
}

#[test]
fn cbar_cantilever_deck_bends_in_both_planes_as_euler_bernoulli() {
    let (n, l) = (30, 0.8);
    let f = structure(&cantilever_deck(n, l, 0))
        .model
        .modes(2)
        .unwrap()
        .frequencies_hz();
    // v = +z makes plane 1 the xz plane: I1 (= b h³/12, the thin way) bends in z.
    let (b, h) = (0.02_f64, 0.01_f64);
    let area = b * h;
    let first = |i: f64| {
        (1.875_104_07_f64 / l).powi(2) * (2.1e11 * i / (7850.0 * area)).sqrt()
            / (2.0 * std::f64::consts::PI)
    };
    let (thin, wide) = (first(b * h.powi(3) / 12.0), first(h * b.powi(3) / 12.0));
    // Blevins' β₁L = 1.875104 (9 digits); 30 consistent-mass elements: measured 9.2e-9.
    for (got, want) in f.iter().zip([thin, wide]) {
        assert!(
            (got / want - 1.0).abs() < 2e-8,
            "{got} Hz against {want} Hz"
        );
    }
}

#[test]
fn displacement_systems_turn_the_components_not_the_modes() {
    let basic = structure(&cantilever_deck(10, 0.8, 0))
        .model
        .modes(6)
        .unwrap();
    let turned = structure(&cantilever_deck(10, 0.8, 7))
        .model
        .modes(6)
        .unwrap();
    for (a, b) in basic.eigenvalues.iter().zip(&turned.eigenvalues) {
        assert!((a / b - 1.0).abs() < 1e-9, "{a} against {b}");
    }
    // The tip's translation in system 7, turned back by the system's axes (e_z along B − A,
    // e_y = e_z × (C − A), e_x = e_y × e_z), is the basic one (up to the mode's sign).
    let unit = |v: [f64; 3]| v.map(|x| x / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt());
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let ez = unit([0.3, 0.4, 0.866]);
    let ey = unit(cross(ez, [1.0, 0.0, 0.0]));
    let ex = cross(ey, ez);
    let tip = 6 * 10;
    for mode in 0..6 {
        let local: Vec<f64> = (0..3).map(|k| turned.shapes[(tip + k, mode)]).collect();
        let back: Vec<f64> = (0..3)
            .map(|k| local[0] * ex[k] + local[1] * ey[k] + local[2] * ez[k])
            .collect();
        let plain: Vec<f64> = (0..3).map(|k| basic.shapes[(tip + k, mode)]).collect();
        let sign = if back.iter().zip(&plain).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
            -1.0
        } else {
            1.0
        };
        let scale = plain.iter().map(|x| x.abs()).fold(0.0, f64::max);
        for (b, p) in back.iter().zip(&plain) {
            assert!(
                (sign * b - p).abs() <= 1e-8 * scale,
                "mode {mode}: {back:?} against {plain:?}"
            );
        }
    }
}

#[test]
fn conrod_deck_stretches_at_the_quarter_wave() {
    // An aluminium CONROD chain along y, clamped at grid 1; every other component of every
    // grid held by GRID PS, so only stretching is left.
    let (n, l) = (40, 2.0);
    let mut s = String::from("PARAM,COUPMASS,1\nMAT1,3,7.0e10,,0.33,2700.\nSPC1,1,2,1\n");
    for g in 0..=n {
        s += &format!(
            "GRID,{},,0.,{:e},0.,,13456\n",
            g + 1,
            l * g as f64 / n as f64
        );
    }
    for e in 0..n {
        s += &format!("CONROD,{},{},{},3,1.e-4,1.e-9\n", e + 1, e + 1, e + 2);
    }
    let f = structure(&s).model.modes(1).unwrap().frequencies_hz()[0];
    // Clamped-free rod: f = √(E/ρ) / 4L; 40 linear elements: measured 1.3e-4 high.
    let want = (7.0e10_f64 / 2700.0).sqrt() / (4.0 * l);
    assert!((f / want - 1.0).abs() < 2.6e-4, "{f} Hz against {want} Hz");
}

#[test]
fn conm2_offset_in_any_system_is_the_same_body() {
    // One 4 kg body 0.3 m aft and 0.1 m above grid 1, with inertia, on six springs to
    // ground: its offset given in the basic system, as the absolute CG (CID = -1), and in
    // a CORD2R turned 90° about z (x' = y, y' = -x).
    let springs = "GRID,1,,1.,2.,0.\nCELAS2,11,1.e4,1,1\nCELAS2,12,2.e4,1,2\nCELAS2,13,3.e4,1,3\nCELAS2,14,4.e3,1,4\nCELAS2,15,5.e3,1,5\nCELAS2,16,6.e3,1,6\nCORD2R,5,,0.,0.,0.,0.,0.,1.,\n,0.,1.,0.\n";
    let decks = [
        "CONM2,1,1,0,4.,0.3,0.,0.1,\n,0.02,0.001,0.03,0.,0.,0.04\n",
        "CONM2,1,1,-1,4.,1.3,2.,0.1,\n,0.02,0.001,0.03,0.,0.,0.04\n",
        // In system 5 the offset (0.3, 0, 0.1) is (0, −0.3, 0.1) and the inertia's x and y
        // swap, I21 changing sign.
        "CONM2,1,1,5,4.,0.,-0.3,0.1,\n,0.03,-0.001,0.02,0.,0.,0.04\n",
    ];
    let modes: Vec<Vec<f64>> = decks
        .iter()
        .map(|d| {
            structure(&format!("{springs}{d}"))
                .model
                .modes(6)
                .unwrap()
                .eigenvalues
        })
        .collect();
    for other in &modes[1..] {
        for (a, b) in modes[0].iter().zip(other) {
            assert!((a / b - 1.0).abs() < 1e-12, "{a} against {b}");
        }
    }
}

#[test]
fn bad_decks_name_card_file_and_line() {
    let error = |text: &str| {
        let deck = Deck::parse(text, "user.bdf").unwrap();
        DeckStructure::from_bulk(&BulkData::from_deck(&deck).unwrap(), "user.bdf".as_ref())
            .and_then(|s| {
                s.model
                    .modes(2)
                    .map_err(|e| asefin_nastran::NastranError::Card {
                        file: "user.bdf".into(),
                        line: 0,
                        card: "modes".into(),
                        message: e.to_string(),
                    })
            })
            .unwrap_err()
            .to_string()
    };
    let e = error("GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nCBAR,7,9,1,2,0.,0.,1.\n");
    assert!(
        e.contains("user.bdf:3") && e.contains("CBAR 7") && e.contains("PBAR"),
        "{e}"
    );
    let e = error("GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nRBAR,5,1,2,123,456\n");
    assert!(
        e.contains("user.bdf:3") && e.contains("RBAR 5") && e.contains("one end"),
        "{e}"
    );
    // A rod's grids have no stiffness and no mass in their bending rotations: refused with
    // PARAM,AUTOSPC,NO, held (and listed) by default, as Nastran does.
    let rod = "MAT1,3,7.0e10,,0.33,2700.\nGRID,1,,0.,0.,0.,,123456\nGRID,2,,0.,1.,0.,,13\nCONROD,1,1,2,3,1.e-4,1.e-9\n";
    let e = error(&format!("PARAM,AUTOSPC,NO\n{rod}"));
    assert!(
        e.contains("grid 2 component 4") && e.contains("no stiffness"),
        "{e}"
    );
    let modes = structure(rod).model.modes(2).unwrap();
    assert_eq!(modes.auto_held, vec![(1, 4), (1, 6)]);
    // Left with mass: stretching only (component 2; the twist, 5, is massless). Clamped-free
    // rod of one element and lumped mass ρAL/2 at the tip: ω² = EA/L / (ρAL/2) = 2E/(ρL²).
    assert_eq!(
        modes.eigenvalues.len(),
        1,
        "one mass-carrying free component"
    );
    let want = 2.0 * 7.0e10 / 2700.0;
    assert!(
        (modes.eigenvalues[0] / want - 1.0).abs() < 1e-12,
        "{modes:?}"
    );
}

#[test]
fn a_plate_deck_as_a_general_structure_has_the_fin_builders_modes() {
    // The pure flutter deck of a clamped plate (SPC1 345 on the root grids, SPC1 126 on every
    // grid, COUPMASS): read as a general structure (six components per grid, shells with
    // membrane and drilling) and by the fin builder (the MITC4 plate alone): the same modes.
    let path = data("decks/wing.bdf");
    let general = DeckStructure::from_bulk(
        &BulkData::from_deck(&Deck::read(&path).unwrap()).unwrap(),
        &path,
    )
    .unwrap()
    .model
    .modes(8)
    .unwrap();
    assert_eq!(general.rigid_body_count(1e-9), 0);
    let fin = asefin_nastran::fin::FinDeck::read(&path, &Default::default()).unwrap();
    let (plate, _) = fin.structure().unwrap().elastic_modes(5).unwrap();
    // Measured within 7.6e-13.
    for (g, p) in general.eigenvalues.iter().zip(&plate) {
        assert!((g / p - 1.0).abs() < 2e-12, "{g} against {p}");
    }
}

#[test]
fn rigid_plate_on_plunge_and_pitch_springs_is_the_typical_section() {
    // A user's deck of the classic rigid plate on springs: a 0.4 × 0.3 m aluminium plate
    // (3 × 2 CQUAD4s), every plate grid tied by one RBE2 to grid 100 on the pitch axis 0.1 m
    // behind the leading edge, CELAS2 plunge and pitch springs to ground, SPC1 on the other
    // components, MDLPRM for HDF5 output.
    let (chord, span, t, rho) = (0.4_f64, 0.3_f64, 0.004_f64, 2700.0_f64);
    let (x0, kh, ka) = (0.1_f64, 2.0e5_f64, 3.0e3_f64);
    let mut s = String::from(
        "MDLPRM,HDF5,1\nPARAM,COUPMASS,1\nMAT1,1,7.0e10,,0.3,2700.\nPSHELL,1,1,0.004,1,,1\n",
    );
    let id = |i: usize, j: usize| 1 + i + 4 * j;
    for j in 0..3 {
        for i in 0..4 {
            s += &format!(
                "GRID,{},,{:e},{:e},0.\n",
                id(i, j),
                chord * i as f64 / 3.0,
                span * j as f64 / 2.0
            );
        }
    }
    for j in 0..2 {
        for i in 0..3 {
            s += &format!(
                "CQUAD4,{},1,{},{},{},{}\n",
                10 + i + 3 * j,
                id(i, j),
                id(i + 1, j),
                id(i + 1, j + 1),
                id(i, j + 1)
            );
        }
    }
    s += &format!("GRID,100,,{x0:e},0.15,0.\nRBE2,200,100,123456,1,THRU,12\n");
    s += &format!("CELAS2,301,{kh:e},100,3\nCELAS2,302,{ka:e},100,5\nSPC1,1,1246,100\n");
    let deck = Deck::parse(&s, "plate-on-springs.bdf").unwrap();
    let bulk = BulkData::from_deck(&deck).unwrap();
    assert_eq!(bulk.ignored, vec!["MDLPRM".to_string()]);
    let modes = DeckStructure::from_bulk(&bulk, "plate-on-springs.bdf".as_ref())
        .unwrap()
        .model
        .modes(2)
        .unwrap();
    // Closed form: plunge h (z of grid 100) and pitch α about +y (z = h − α (x − x0)):
    // M = [[m, −S], [−S, I]], S = m (x_cg − x0), I = m ((x_cg − x0)² + (c² + t²)/12) (the
    // plate's own inertia, its thickness included: the consistent mass carries ρt³/12);
    // K = diag(k_h, k_α); ω² from det(K − ω² M) = 0.
    let m = rho * t * chord * span;
    let arm = 0.5 * chord - x0;
    let (sm, im) = (m * arm, m * (arm * arm + (chord * chord + t * t) / 12.0));
    let (a, b, c) = (m * im - sm * sm, -(kh * im + ka * m), kh * ka);
    let root = (b * b - 4.0 * a * c).sqrt();
    let want = [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)];
    // Measured within 1.6e-12 (leaving out the plate's t²/12 would be 1e-4 off).
    for (got, want) in modes.eigenvalues.iter().zip(want) {
        assert!(
            (got / want - 1.0).abs() < 4e-12,
            "ω² = {got} against {want}"
        );
    }
}

/// Two grids 1 m apart on springs k in z (their other components held) and a mass m on a
/// reference grid at `x_ref` between them carried by `link` (an RBE3 or an MPC on grid 3).
fn two_springs_and_a_carried_mass(x_ref: f64, link: &str) -> Vec<f64> {
    let deck = format!(
        "GRID,1,,0.,0.,0.,,12456\nGRID,2,,1.,0.,0.,,12456\nGRID,3,,{x_ref:e},0.,0.,,12456\n\
         CELAS2,11,1.e4,1,3\nCELAS2,12,1.e4,2,3\nCMASS2,21,2.,3,3\n{link}"
    );
    structure(&deck).model.modes(1).unwrap().eigenvalues
}

#[test]
fn rbe3_is_the_least_squares_motion_of_its_grids() {
    // RBE3 of grid 3's z on grids 1 and 2 (z, weight 1 and 3): the plane through the two
    // grids' motion, z₃ = (1 − ξ) z₁ + ξ z₂ whatever the weights (two grids determine it).
    // With M = m v vᵀ, v = (1 − ξ, ξ), K = k I: ω² = k / (m |v|²).
    let (k, m) = (1.0e4, 2.0);
    for xi in [0.5, 0.25] {
        let rbe3 = "RBE3,30,,3,3,1.,3,1,,\n,3.,3,2\n";
        let got = two_springs_and_a_carried_mass(xi, rbe3);
        let want = k / (m * ((1.0 - xi) * (1.0 - xi) + xi * xi));
        assert!(
            (got[0] / want - 1.0).abs() < 1e-12,
            "ξ = {xi}: {} against {want}",
            got[0]
        );
        // The same relation written as an MPC: z₃ − (1 − ξ) z₁ − ξ z₂ = 0.
        let mpc = format!("MPC,1,3,3,1.,1,3,{:e},\n,,2,3,{:e}\n", -(1.0 - xi), -xi);
        let by_mpc = two_springs_and_a_carried_mass(xi, &mpc);
        assert!(
            (by_mpc[0] / want - 1.0).abs() < 1e-12,
            "MPC: {} against {want}",
            by_mpc[0]
        );
    }
}

#[test]
fn cylindrical_and_spherical_systems_place_and_turn_a_grid() {
    // A one-element CONROD from a clamped grid at the origin to a grid written at R = 2 m in a
    // CORD2C and in a CORD2S about basic z: the end is where the formulas put it, and its
    // displacement system's component 1 (e_R) is along the rod.
    // Holding 2-6 in that system leaves the stretching only: ω² = 2E/(ρL²) (lumped).
    let want = 2.0 * 7.0e10 / (2700.0 * 4.0);
    // At θ = 30° (and φ = 60°) the end is off the basic axes, so a transposed or mis-signed
    // local frame would leave a component without stiffness.
    let (c30, s30) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let (c60, s60) = (60f64.to_radians().cos(), 60f64.to_radians().sin());
    for (card, x, end) in [
        (
            "CORD2C,3,,0.,0.,0.,0.,0.,1.,\n,1.,0.,0.\n",
            "2.,30.,0.",
            [2.0 * c30, 2.0 * s30, 0.0],
        ),
        (
            "CORD2S,3,,0.,0.,0.,0.,0.,1.,\n,1.,0.,0.\n",
            "2.,30.,60.",
            [2.0 * s30 * c60, 2.0 * s30 * s60, 2.0 * c30],
        ),
    ] {
        let deck = format!(
            "{card}MAT1,3,7.0e10,,0.33,2700.\nGRID,1,,0.,0.,0.,,123456\nGRID,2,3,{x},3,23456\nCONROD,1,1,2,3,1.e-4,1.e-9\n"
        );
        let s = structure(&deck);
        let at = s.model.position(1).unwrap();
        assert!(
            (0..3).all(|k| (at[k] - end[k]).abs() < 1e-15),
            "{at:?} against {end:?}"
        );
        let modes = s.model.modes(1).unwrap();
        assert!(
            (modes.eigenvalues[0] / want - 1.0).abs() < 1e-12,
            "{card}: {modes:?}"
        );
    }
}

#[test]
fn rbar_in_its_explicit_forms_is_the_same_link() {
    // A 3 kg CONM2 on grid 2 carried by an RBAR from grid 1, which sits on a z spring to
    // ground: ω² = k/m whichever way the RBAR names its dependent components.
    let base = "GRID,1,,0.,0.,0.,,12456\nGRID,2,,0.5,0.,0.\nCELAS2,5,1.2e4,1,3\nCONM2,6,2,,3.\n";
    for rbar in [
        "RBAR,9,1,2,123456\n",
        "RBAR,9,1,2,123456,,,123456\n",
        "RBAR,9,2,1,,123456,123456\n",
        "RBAR,9,1,2,123456,,0,123456\n",
    ] {
        let modes = structure(&format!("{base}{rbar}")).model.modes(1).unwrap();
        assert!(
            (modes.eigenvalues[0] / (1.2e4 / 3.0) - 1.0).abs() < 1e-12,
            "{rbar}: {modes:?}"
        );
    }
}

#[test]
fn conm2_products_of_inertia_enter_with_nastrans_sign() {
    // One grid, translations held, a CONM2 with I11 = 2, I22 = 1, I21 = 0.5 (Nastran's
    // J = [[I11, −I21], [−I21, I22]] about x, y), rotational springs k on 4 and 5 and a spring
    // k between 4 and 5 (K = k [[2, −1], [−1, 2]]): det(K − ω² J) = 0 by hand; the opposite
    // sign of I21 gives other roots.
    let deck = "GRID,1,,0.,0.,0.,,1236\nCONM2,1,1,,1.,,,,\n,2.,0.5,1.,,,1.\n\
                CELAS2,2,100.,1,4\nCELAS2,3,100.,1,5\nCELAS2,4,100.,1,4,1,5\n";
    let got = structure(deck).model.modes(2).unwrap().eigenvalues;
    let roots = |j12: f64| {
        // det([[2k − 2w, −k − j12 w], [−k − j12 w, 2k − w]]) = 0, w = ω², k = 100.
        let k = 100.0;
        let (a, b, c) = (
            2.0 - j12 * j12,
            -(4.0 * k + 2.0 * k + 2.0 * k * j12),
            3.0 * k * k,
        );
        let d = (b * b - 4.0 * a * c).sqrt();
        [(-b - d) / (2.0 * a), (-b + d) / (2.0 * a)]
    };
    let (nastran, opposite) = (roots(-0.5), roots(0.5));
    for (g, w) in got.iter().zip(nastran) {
        assert!((g / w - 1.0).abs() < 1e-12, "{got:?} against {nastran:?}");
    }
    assert!(
        (got[0] / opposite[0] - 1.0).abs() > 1e-2,
        "the sign must matter: {opposite:?}"
    );
}

#[test]
fn a_mass_with_an_offset_and_no_inertia_has_three_modes() {
    // A CONM2 0.2 m from its grid, no inertia: M has rank 3 on six components with mass on
    // the diagonal; asking for six modes returns the three there are.
    let deck = "GRID,1,,0.,0.,0.\nCONM2,1,1,,2.,0.2,0.,0.\n\
                CELAS2,11,1.e3,1,1\nCELAS2,12,2.e3,1,2\nCELAS2,13,3.e3,1,3\n\
                CELAS2,14,10.,1,4\nCELAS2,15,20.,1,5\nCELAS2,16,30.,1,6\n";
    let modes = structure(deck).model.modes(6).unwrap();
    assert_eq!(modes.eigenvalues.len(), 3, "{modes:?}");
}

#[test]
fn ignored_cards_change_nothing_and_are_listed_once() {
    // The BAH deck's structure with output and plot cards added (MDLPRM,HDF5, PARAM,POST,
    // PLOTEL): the same modes bit for bit, each card listed once.
    let path = data("bah_plane/bah_plane_qhh.bdf");
    let plain = Deck::read(&path).unwrap();
    let mut noisy = plain.clone();
    let extra = Deck::parse(
        "MDLPRM,HDF5,1\nPARAM,POST,-1\nPLOTEL,9001,1,6\nPLOTEL,9002,7,11\n",
        "extra.bdf",
    )
    .unwrap();
    noisy.cards.extend(extra.cards);
    let modes = |deck: &Deck| {
        let bulk = BulkData::from_deck(deck).unwrap();
        let s = DeckStructure::from_bulk(&bulk, &path).unwrap();
        (s.model.modes(8).unwrap().eigenvalues, bulk.ignored)
    };
    let (a, _) = modes(&plain);
    let (b, ignored) = modes(&noisy);
    assert_eq!(a, b);
    assert_eq!(
        ignored,
        // The deck has its own PARAM,POST: two in all.
        [
            "MDLPRM",
            "PARAM,OPPHIPA",
            "PARAM,POST (2 cards)",
            "PLOTEL (2 cards)"
        ]
    );
}

#[test]
fn spc1_thru_may_span_ids_that_are_not_grids() {
    // SPC1 1 THRU 5 over grids 1, 2 and 5 only (Nastran accepts the gaps); a listed id that is
    // not a grid is still an error.
    let deck = "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,5,,2.,0.,0.\nGRID,9,,0.,0.,1.,,12456\n\
                SPC1,1,123456,1,THRU,5\nCELAS2,1,400.,9,3\nCMASS2,2,1.,9,3\n";
    let modes = structure(deck).model.modes(1).unwrap();
    assert!((modes.eigenvalues[0] - 400.0).abs() < 1e-9, "{modes:?}");
    let e = support::from_bulk_error("GRID,1,,0.,0.,0.\nSPC1,1,3,1,7\n", "user.bdf");
    assert!(e.contains("grid 7"), "{e}");
}

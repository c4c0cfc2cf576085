//! A fin from a hand-written Nastran deck (`tests/data/decks/tiny_fin.bdf`: the reference fin
//! on a 3 × 3 plate mesh as CQUAD4/PSHELL/MAT1, a CELAS2 hinge spring, roll and plunge springs,
//! an RBE2 root tie, CAERO1/SPLINE1, MKAERO1, FLUTTER/FLFACT) against the same fin built by
//! asefin-modal from its parameters: the same mesh, the same springs, the same modes (1e-9
//! relative); the aerodynamic lists and flutter conditions as written; and the builder's
//! refusals, each naming the card, file and line.

#![allow(clippy::unwrap_used)]

use asefin_modal::{
    FinStructure, MassMatrix, Mesh, ModalModel, PlateLaw, RootAttachment, Shaft, Thickness,
};
use asefin_nastran::fin::{DeckOptions, FinDeck, HingeSource};

use crate::support::{
    REFERENCE_MESH, assert_same_modes, fin_error, fin_frequencies, reference_material,
    reference_mesh, reference_planform, reference_structure, rel, tiny_fin, tiny_fin_options,
    tiny_fin_path, with_cquad4_mcid_0,
};

/// The same fin from its parameters (the reference fin's, 3 × 3 mesh), consistent mass.
fn reference() -> ModalModel {
    reference_with(MassMatrix::Consistent)
}

/// The same fin from its parameters with the plate mass `mass`.
fn reference_with(mass: MassMatrix) -> ModalModel {
    reference_on(mass, false)
}

/// The tiny deck's shaft: CELAS2 300 in torsion, the bending and plunge springs, J_s of the
/// model file.
fn reference_shaft() -> Shaft {
    Shaft {
        torsional_stiffness: 187.7094,
        bending_stiffness: Some(2.0e4),
        translational_stiffness: Some(1.0e7),
        inertia: 1e-5,
        attachment: RootAttachment::WholeRootChord,
    }
}

/// The same fin from its parameters, each plate quadrilateral [a, b, c, d] cut into the
/// triangles [a, b, c] and [a, c, d] when `triangles`.
fn reference_on(mass: MassMatrix, triangles: bool) -> ModalModel {
    let mut mesh = reference_mesh();
    if triangles {
        let elements = mesh
            .elements()
            .iter()
            .flat_map(|&[a, b, c, d]| [[a, b, c, c], [a, c, d, d]])
            .collect();
        mesh = Mesh::general(mesh.grids().to_vec(), elements, mesh.root_grids().to_vec()).unwrap();
    }
    reference_structure(mesh, Some(reference_shaft()), mass)
        .modal_model(3, 0.02)
        .unwrap()
}

#[test]
fn deck_gives_the_modes_of_the_model_parameters() {
    let fin = FinDeck::read(tiny_fin_path(), &tiny_fin_options()).unwrap();
    assert_eq!(
        fin.hinge,
        HingeSource::Spring {
            element: 300,
            shaft_top: 100,
            output: 101
        }
    );
    assert_eq!((fin.mesh.grid_count(), fin.mesh.element_count()), (16, 9));
    assert_eq!(fin.mesh.root_grids(), &[0, 1, 2, 3]);
    assert_eq!((fin.mode_count, fin.damping_ratio), (Some(3), Some(0.02)));
    assert_eq!(fin.ignored, vec!["PARAM,POST"]);
    let s = fin.shaft.unwrap();
    assert_eq!(
        (
            s.torsional_stiffness,
            s.bending_stiffness,
            s.translational_stiffness
        ),
        (187.7094, Some(2.0e4), Some(1.0e7))
    );
    let deck = fin.structure().unwrap().modal_model(3, 0.02).unwrap();
    let want = reference();
    assert_same_modes(&deck, &want);
    let (a, b) = (deck.m_cs(), want.m_cs());
    let scale = (0..b.ncols()).map(|j| b[(0, j)].abs()).fold(0.0, f64::max);
    for j in 0..b.ncols() {
        // Mode shapes are defined up to sign.
        let d = (a[(0, j)].abs() - b[(0, j)].abs()).abs();
        assert!(
            d < 1e-9 * scale,
            "M_cs[{j}]: {} vs {}",
            a[(0, j)],
            b[(0, j)]
        );
    }
    let (wa, wb) = (deck.shape_w(), want.shape_w());
    for j in 0..wb.ncols() {
        let top = (0..wb.nrows())
            .map(|i| wb[(i, j)].abs())
            .fold(0.0, f64::max);
        let sign = (wa[(15, j)] * wb[(15, j)]).signum();
        for i in 0..wb.nrows() {
            assert!((wa[(i, j)] - sign * wb[(i, j)]).abs() < 1e-9 * top);
        }
    }
}

#[test]
fn deck_aerodynamics_and_flutter_conditions() {
    let fin = FinDeck::read(tiny_fin_path(), &tiny_fin_options()).unwrap();
    let a = fin.aero.as_ref().unwrap();
    assert_eq!((a.chordwise, a.spanwise, a.root_reflection), (4, 6, true));
    assert!((a.span - 0.1422845).abs() < 1e-15 && (a.le_sweep_deg - 30.0).abs() < 1e-10);
    assert!((a.reference_semichord.unwrap() - 0.2 * 1.75 / 1.5 / 3.0).abs() < 1e-14);
    assert_eq!(
        a.reduced_frequencies_at(0.75),
        vec![0.0, 0.1, 0.3, 0.7, 1.4, 2.0]
    );
    assert_eq!(fin.flutter.len(), 1);
    let c = &fin.flutter[0];
    assert_eq!((c.method.as_str(), c.density, c.mach), ("PK", 1.225, 0.75));
    assert_eq!(c.velocities.len(), 41);
    assert!((c.velocities[1] - 155.0).abs() < 1e-12);
}

fn without(line_start: &str) -> String {
    tiny_fin()
        .lines()
        .filter(|l| !l.starts_with(line_start))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Without PARAM,COUPMASS (or with COUPMASS = -1) the deck takes Nastran's default lumped plate
/// mass: the modes of the same fin built by asefin-modal with `MassMatrix::Lumped` (1e-9), not
/// the consistent ones; `consistent_mass = true` takes the consistent mass in its place.
#[test]
fn deck_without_coupmass_takes_the_lumped_mass() {
    let lumped = reference_with(MassMatrix::Lumped);
    let consistent = reference();
    for text in [
        without("PARAM,COUPMASS"),
        tiny_fin().replace("PARAM,COUPMASS,1", "PARAM,COUPMASS,-1"),
    ] {
        let fin = FinDeck::parse(&text, "fin.bdf", &tiny_fin_options()).unwrap();
        assert_eq!(fin.mass, MassMatrix::Lumped);
        assert!(
            fin.notes.iter().any(|n| n.contains("lumped")),
            "{:?}",
            fin.notes
        );
        let modes = fin.structure().unwrap().modal_model(3, 0.02).unwrap();
        for ((f, l), c) in modes
            .elastic_frequencies_hz()
            .iter()
            .zip(lumped.elastic_frequencies_hz())
            .zip(consistent.elastic_frequencies_hz())
        {
            assert!(rel(*f, *l) < 1e-9, "{f} Hz vs lumped {l} Hz");
            assert!(rel(*f, *c) > 1e-4, "{f} Hz vs consistent {c} Hz");
        }
        assert!(rel(modes.total_mass(), consistent.total_mass()) < 1e-12);
    }
    let accepted = DeckOptions {
        consistent_mass: true,
        ..tiny_fin_options()
    };
    let fin = FinDeck::parse(&without("PARAM,COUPMASS"), "fin.bdf", &accepted).unwrap();
    assert_eq!(fin.mass, MassMatrix::Consistent);
    assert!(
        fin.notes.iter().any(|n| n.contains("consistent")),
        "{:?}",
        fin.notes
    );
    let e = fin_error(
        &tiny_fin().replace("PARAM,COUPMASS,1", "PARAM,COUPMASS,YES"),
        &tiny_fin_options(),
    );
    assert!(e.contains("PARAM COUPMASS"), "{e}");
}

/// The fin deck with a missile body (CAERO2 and PAERO2, the panel's PAERO1 listing it as an
/// interfering body): the same fin and panel as the deck without it (the second read), the
/// body named in the notes; a SPLINE1 attaching the body is refused, naming spline and body.
#[test]
fn a_missile_body_is_named_and_a_splined_one_refused() {
    let text = tiny_fin();
    let body = "CAERO2,3001,3000,0,6,3,,,1\n,-0.5,0.,0.,1.5\nPAERO2,3000,ZY,0.05,1.\n";
    let with = |extra: &str| {
        text.replace("PAERO1         1", "PAERO1,1,3001")
            .replace("ENDDATA", &format!("{extra}ENDDATA"))
    };
    let plain = FinDeck::parse(&text, "fin.bdf", &tiny_fin_options()).unwrap();
    let fin = FinDeck::parse(&with(body), "fin.bdf", &tiny_fin_options()).unwrap();
    assert_eq!(fin.mesh, plain.mesh);
    assert_eq!(fin.aero, plain.aero);
    let named: Vec<&String> = fin
        .notes
        .iter()
        .filter(|n| n.contains("CAERO2 3001"))
        .collect();
    assert_eq!(named.len(), 1, "{:?}", fin.notes);
    assert!(named[0].contains("left out of the GAF"), "{}", named[0]);
    // The body's PAERO2 is read with it, not listed as a card that changes nothing.
    assert!(
        !fin.ignored.iter().any(|i| i.contains("PAERO2")),
        "{:?}",
        fin.ignored
    );
    let splined = format!("{body}SPLINE1,3100,3001,3001,3006,10\n");
    let e = fin_error(&with(&splined), &tiny_fin_options());
    assert!(
        e.contains("SPLINE1 3100") && e.contains("CAERO2 3001"),
        "{e}"
    );
}

#[test]
fn unsupported_cards_name_card_file_and_line() {
    let text = tiny_fin();
    let with = |extra: &str| text.replace("ENDDATA", &format!("{extra}\nENDDATA"));
    let line = text.lines().position(|l| l.starts_with("ENDDATA")).unwrap() + 1;
    for (extra, want) in [
        (
            "CTRIA3,5,1,1,2,6",
            "card CTRIA3 5: a CQUAD4 has the same element id",
        ),
        (
            "CQUAD4,50,1,1,2,6,6",
            "card CQUAD4 50: a corner grid is repeated",
        ),
        ("CBAR,51,1,100,101,0.,0.,1.", "card CBAR 51"),
        (
            "CHEXA,52,1,1,2,3,4,5,6",
            "card CHEXA 52: asefin does not read CHEXA",
        ),
        ("CONM2,53,100,,0.1", "card CONM2 53: grid 100"),
        ("SPC1,1,3,16", "plate grid 16 is constrained"),
    ] {
        let e = fin_error(&with(extra), &tiny_fin_options());
        assert!(e.contains(want), "{extra}: {e}");
        if !want.starts_with("plate") {
            assert!(e.starts_with(&format!("fin.bdf:{line}:")), "{e}");
        }
    }
    let e = fin_error(&text.replace("GRID    100", "$"), &tiny_fin_options());
    assert!(e.contains("GRID 100") && e.contains("not a GRID"), "{e}");
    let e = fin_error(&text, &DeckOptions::default());
    assert!(
        e.contains("springs and rigid elements need the hinge"),
        "{e}"
    );
    let e = fin_error(
        &text.replace("PSHELL,1,1,2.128384-3,1,,1", "PSHELL,1,1,2.128384-3"),
        &tiny_fin_options(),
    );
    assert!(e.contains("PSHELL 1: MID2 is blank"), "{e}");
}

/// The deck with each CQUAD4 e (G1 G2 G3 G4) cut into CTRIA3 2e − 1 (G1 G2 G3) and CTRIA3 2e
/// (G1 G3 G4) gives the modes of the fin from its parameters on the same triangles (1e-9), and
/// the collapsed-MITC4 triangles are stiffer than the quadrilaterals they replace.
#[test]
fn ctria3_deck_gives_the_modes_of_the_triangulated_fin() {
    let text = tiny_fin();
    let mut cut = 0;
    let triangles: String = text
        .lines()
        .map(|l| match l.strip_prefix("CQUAD4,") {
            Some(rest) => {
                let f: Vec<i64> = rest.split(',').map(|v| v.parse().unwrap()).collect();
                let (e, p, g) = (f[0], f[1], &f[2..6]);
                cut += 1;
                format!(
                    "CTRIA3,{},{p},{},{},{}\nCTRIA3,{},{p},{},{},{}\n",
                    2 * e - 1,
                    g[0],
                    g[1],
                    g[2],
                    2 * e,
                    g[0],
                    g[2],
                    g[3]
                )
            }
            None => format!("{l}\n"),
        })
        .collect();
    assert_eq!(cut, 9);
    let fin = FinDeck::parse(&triangles, "fin.bdf", &tiny_fin_options()).unwrap();
    assert_eq!(fin.mesh.element_count(), 18);
    assert!((0..18).all(|e| fin.mesh.is_triangle(e)));
    let got = fin
        .structure()
        .unwrap()
        .modal_model(3, 0.02)
        .unwrap()
        .elastic_frequencies_hz()
        .to_vec();
    let want = reference_on(MassMatrix::Consistent, true);
    same(&got, want.elastic_frequencies_hz());
    // On this 3 × 3 mesh the triangles are stiffer (measured +2.0 %, +4.2 %, +67 % on modes
    // 1–3); asefin-modal's `triangles` test shows them converging on finer meshes.
    let quads = reference();
    for (t, q) in got.iter().zip(quads.elastic_frequencies_hz()) {
        assert!(t > q, "{t} vs {q}");
    }
    eprintln!(
        "triangles {got:?}, quadrilaterals {:?}",
        quads.elastic_frequencies_hz()
    );
}

/// WTMASS scales every mass: frequencies by 1/√WTMASS.
#[test]
fn wtmass_scales_the_mass() {
    let text = tiny_fin().replace("PARAM,POST,-1", "PARAM,WTMASS,4.0");
    let opts = DeckOptions {
        shaft_inertia: 0.0,
        ..tiny_fin_options()
    };
    let plain = tiny_fin();
    let f = |t: &str| {
        FinDeck::parse(t, "fin.bdf", &opts)
            .unwrap()
            .structure()
            .unwrap()
            .modal_model(3, 0.0)
            .unwrap()
            .elastic_frequencies_hz()
            .to_vec()
    };
    for (a, b) in f(&text).iter().zip(f(&plain)) {
        assert!(rel(*a, 0.5 * b) < 1e-9, "{a} vs {b}/2");
    }
}

/// Deck choices asefin does not apply (an EIGRL frequency range, WTMASS ≠ 1 with SI inputs,
/// several SPC sets, PARAM,LMODES) are stated as notes, one each; the plain deck has none.
#[test]
fn deck_choices_not_applied_are_noted() {
    let plain = FinDeck::parse(&tiny_fin(), "fin.bdf", &tiny_fin_options()).unwrap();
    assert!(plain.notes.is_empty(), "{:?}", plain.notes);
    let text = tiny_fin()
        .replace(
            "PARAM,POST,-1",
            "PARAM,WTMASS,4.0\nPARAM,LMODES,2\nSPC1,2,3,101",
        )
        .replace(
            "EIGRL          1                       3",
            "EIGRL          1     10.   2000.       3",
        );
    let fin = FinDeck::parse(&text, "fin.bdf", &tiny_fin_options()).unwrap();
    for part in ["EIGRL 1", "WTMASS,4", "SPC sets {1, 2}", "PARAM,LMODES,2"] {
        assert_eq!(
            fin.notes.iter().filter(|n| n.contains(part)).count(),
            1,
            "{part}: {:?}",
            fin.notes
        );
    }
}

/// An AERO card whose flow direction (ACSID) or in-plane image (SYMXY) asefin cannot honour is
/// refused by card, not read as the basic +x flow.
#[test]
fn aero_flow_system_and_in_plane_image_are_refused() {
    for (card, part) in [
        ("AERO,2,,0.15555555555556,1.225,1", "ACSID = 2"),
        ("AERO,0,,0.15555555555556,1.225,1,1", "SYMXY = 1"),
    ] {
        let text = tiny_fin().replace("AERO,0,,0.15555555555556,1.225,1", card);
        let e = fin_error(&text, &tiny_fin_options());
        assert!(e.contains("AERO") && e.contains(part), "{e}");
    }
}

/// The typed cards of the deck (large-field GRIDs with continuations, small-field and
/// free-field cards, THRU lists) equal pyNastran 1.4.1's reading of the same deck, committed as
/// `tests/data/decks/pynastran_tiny_fin.csv` and made by `read_tiny_fin_pynastran.py` beside it
/// (regenerated byte for byte with pyNastran 1.4.1: a second reader that shares no code).
#[test]
fn typed_cards_agree_with_pynastran() {
    use asefin_nastran::{Deck, bulk::BulkData};
    let b = BulkData::from_deck(&Deck::read(tiny_fin_path()).unwrap()).unwrap();
    let text =
        std::fs::read_to_string(tiny_fin_path().with_file_name("pynastran_tiny_fin.csv")).unwrap();
    let num = |s: &str| -> Vec<f64> { s.split(';').map(|v| v.parse().unwrap()).collect() };
    let ints = |s: &str| -> Vec<i64> { s.split(';').map(|v| v.parse().unwrap()).collect() };
    let mut spc = 0;
    let mut checked = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.splitn(3, ',').collect();
        let id: i64 = f[1].parse().unwrap();
        match f[0] {
            "GRID" => assert_eq!(b.grids[&id].x.to_vec(), num(f[2]), "GRID {id}"),
            "CQUAD4" => {
                let v = ints(f[2]);
                assert_eq!(
                    (b.quads[&id].pid, b.quads[&id].grids.to_vec()),
                    (v[0], v[1..].to_vec())
                );
            }
            "CELAS2" => {
                let v = num(f[2]);
                let c = &b.celas[&id];
                assert_eq!(c.k, Some(v[0]));
                let end = |g: f64, comp: f64| (g > 0.0).then_some((g as i64, comp as u8));
                assert_eq!(
                    (c.end1, c.end2),
                    (end(v[1], v[2]), end(v[3], v[4])),
                    "CELAS2 {id}"
                );
            }
            "PSHELL" => {
                let v = num(f[2]);
                let p = &b.pshells[&id];
                assert_eq!(
                    (p.mid1, p.t, p.mid2, p.mid3),
                    (
                        Some(v[0] as i64),
                        v[1],
                        Some(v[2] as i64),
                        Some(v[3] as i64)
                    )
                );
            }
            "MAT1" => {
                let v = num(f[2]);
                let m = &b.mat1s[&id];
                assert_eq!((m.e, m.nu, m.rho), (Some(v[0]), Some(v[1]), v[2]));
            }
            "RBE2" => {
                let v: Vec<&str> = f[2].split(';').collect();
                let r = &b.rbe2s[&id];
                assert_eq!((r.gn.to_string(), r.cm.as_str()), (v[0].to_string(), v[1]));
                assert_eq!(
                    r.gm,
                    v[2..]
                        .iter()
                        .map(|g| g.parse().unwrap())
                        .collect::<Vec<i64>>()
                );
            }
            "CAERO1" => {
                let v = num(f[2]);
                let c = &b.caero1s[&id];
                assert_eq!((c.p1.to_vec(), c.x12), (v[0..3].to_vec(), v[3]));
                assert_eq!((c.p4.to_vec(), c.x43), (v[4..7].to_vec(), v[7]));
                assert_eq!((c.nspan, c.nchord), (v[8] as i64, v[9] as i64));
            }
            "SPLINE1" => {
                let v = ints(f[2]);
                let s = &b.splines[&id];
                assert_eq!((s.caero, s.boxes, s.setg), (v[0], Some((v[1], v[2])), v[3]));
            }
            "SET1" => assert_eq!(b.set1s[&id].ids, ints(f[2])),
            "SPC1" => {
                let (comp, grids) = f[2].split_once(';').unwrap();
                assert_eq!(
                    (b.spcs[spc].components.as_str(), b.spcs[spc].grids.clone()),
                    (comp, ints(grids))
                );
                spc += 1;
            }
            "EIGRL" => assert_eq!(b.eigens[&id].count, Some(f[2].parse().unwrap())),
            "MKAERO1" => {
                let (m, k) = f[2].split_once('|').unwrap();
                let pairs: Vec<(f64, f64)> = num(m)
                    .iter()
                    .flat_map(|&m| num(k).into_iter().map(move |k| (m, k)))
                    .collect();
                assert_eq!(b.mkaero[0].pairs, pairs);
            }
            "AERO" => {
                let deck = Deck::read(tiny_fin_path()).unwrap();
                let a = asefin_nastran::aero(&deck).unwrap();
                let v = num(f[2]);
                assert_eq!((a.refc, a.rhoref), (v[0], v[1]));
            }
            "PARAM" => {
                let (name, value) = f[2].split_once(';').unwrap();
                assert_eq!(
                    b.params[name].parse::<f64>().unwrap(),
                    value.parse::<f64>().unwrap()
                );
            }
            other => panic!("unexpected {other}"),
        }
        checked += 1;
    }
    assert_eq!((checked, spc), (45, 3));
}

fn same(a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!(rel(*x, *y) < 1e-9, "{x} vs {y}");
    }
}

/// The three elastic frequencies \[Hz\] (ζ = 0.02) of the fin built from the reference planform
/// and mesh, hinge at x = 0.07 m, of plate law `law`, uniform `thickness` \[m\] and `shaft`.
fn planform_frequencies(
    law: impl Into<PlateLaw>,
    thickness: f64,
    shaft: Option<Shaft>,
) -> Vec<f64> {
    FinStructure::new(
        reference_planform(),
        law,
        Thickness::Uniform(thickness),
        REFERENCE_MESH,
        shaft,
        &[],
        0.07,
    )
    .unwrap()
    .modal_model(3, 0.02)
    .unwrap()
    .elastic_frequencies_hz()
    .to_vec()
}

/// A CBUSH with K3, K4, K5 in place of the three CELAS2 springs is the same shaft; grids given
/// in a CORD2R system (moved and turned about z by 90°) are the same grids.
#[test]
fn cbush_hinge_and_cord2r_grids_give_the_same_fin() {
    let text = tiny_fin();
    let want = fin_frequencies(&text, &tiny_fin_options());
    let bush: String = text
        .lines()
        .filter(|l| !l.starts_with("CELAS2"))
        .collect::<Vec<_>>()
        .join("\n")
        .replace(
            "ENDDATA",
            "CBUSH,300,310,100,101,,,,0\nPBUSH,310,K,,,1.+7,2.+4,187.7094\nENDDATA",
        );
    same(&fin_frequencies(&bush, &tiny_fin_options()), &want);
    // System 7: origin (1, 2, 0), x along basic y, y along basic -x; a basic point (x, y)
    // has system coordinates (y - 2, 1 - x).
    let mut moved = String::new();
    for line in text.lines() {
        if line.starts_with("BEGIN BULK") {
            moved += "BEGIN BULK\nCORD2R,7,,1.,2.,0.,1.,2.,1.,+C7\n+C7,1.,3.,0.\n";
            continue;
        }
        if line.starts_with("GRID*") {
            let id: i64 = line[8..24].trim().parse().unwrap();
            let x: f64 = line[40..56].trim().parse().unwrap();
            let y: f64 = line[56..72].trim().parse().unwrap();
            moved += &format!("GRID,{id},7,{:.15e},{:.15e},0.\n", y - 2.0, 1.0 - x);
        } else if !line.starts_with("*G") {
            moved += line;
            moved += "\n";
        }
    }
    let a = FinDeck::parse(&moved, "fin.bdf", &tiny_fin_options()).unwrap();
    assert!((a.mesh.grids()[15][0] - (0.1422845 * 30f64.to_radians().tan() + 0.1)).abs() < 1e-12);
    same(&fin_frequencies(&moved, &tiny_fin_options()), &want);
}

/// PCOMP of MAT8 plies (symmetric, MCID = 0) gives the laminate asefin-modal builds from the
/// same plies; the root tied directly to the transmission output (`hinge_grid`) is the fin
/// without a shaft.
#[test]
fn pcomp_laminate_and_hinge_grid() {
    use asefin_modal::{Lamina, Laminate, Ply};
    let text = tiny_fin();
    let laminate_deck = text
        .replace(
            "PSHELL,1,1,2.128384-3,1,,1",
            "PCOMP,1,,,,,,,SYM,+P\n+P,8,.5-3,0.,,8,.5-3,45.,,+Q\n+Q,8,.5-3,-45.",
        )
        .replace(
            "MAT1           1   55.+9             .30   1600.",
            "MAT8,8,130.+9,9.+9,.3,5.+9,4.+9,3.+9,1600.",
        );
    let laminate_deck = with_cquad4_mcid_0(&laminate_deck);
    let lamina = Lamina {
        e1: 130e9,
        e2: 9e9,
        g12: 5e9,
        nu12: 0.3,
        g13: Some(4e9),
        g23: Some(3e9),
        density: 1600.0,
    };
    let plies: Vec<Ply> = [0.0, 45.0, -45.0, -45.0, 45.0, 0.0]
        .iter()
        .map(|&a| Ply {
            lamina: "mat8_8".into(),
            thickness: 0.5e-3,
            angle_deg: a,
        })
        .collect();
    let laminate = Laminate::new([("mat8_8".to_string(), lamina)].into(), plies).unwrap();
    same(
        &fin_frequencies(&laminate_deck, &tiny_fin_options()),
        &planform_frequencies(laminate, 3e-3, Some(reference_shaft())),
    );
    // No spring: the RBE2 ties the root to grid 101 itself.
    let tied: String = text
        .lines()
        .filter(|l| {
            !l.starts_with("CELAS2")
                && !l.starts_with("GRID    100")
                && !l.starts_with("SPC1,1,126,100")
        })
        .map(|l| l.replace("RBE2         200     100", "RBE2         200     101"))
        .collect::<Vec<_>>()
        .join("\n");
    let opts = DeckOptions {
        hinge_grid: Some(101),
        ..DeckOptions::default()
    };
    let fin = FinDeck::parse(&tied, "fin.bdf", &opts).unwrap();
    assert_eq!((fin.shaft, fin.hinge), (None, HingeSource::Grid(101)));
    same(
        &fin_frequencies(&tied, &opts),
        &planform_frequencies(reference_material(), 2.128384e-3, None),
    );
}

/// PKNL's matched triples grouped by (density, Mach); PK's every pair.
#[test]
fn flutter_conditions_pk_and_pknl() {
    let text = tiny_fin();
    let pknl = text
        .replace("FLUTTER       30      PK", "FLUTTER       30    PKNL")
        .replace("FLFACT         1      1.", "FLFACT,1,1.,1.,.5")
        .replace("FLFACT         2     .75", "FLFACT,2,.75,.75,.75")
        .replace(
            "FLFACT         3    150.    THRU    350.      41",
            "FLFACT,3,300.,-200.,250.",
        );
    let fin = FinDeck::parse(&pknl, "fin.bdf", &tiny_fin_options()).unwrap();
    let got: Vec<(f64, Vec<f64>)> = fin
        .flutter
        .iter()
        .map(|c| (c.density, c.velocities.clone()))
        .collect();
    assert_eq!(
        got,
        vec![(1.225, vec![200.0, 300.0]), (0.6125, vec![250.0])]
    );
    let pk = pknl.replace("PKNL", "  PK");
    let fin = FinDeck::parse(&pk, "fin.bdf", &tiny_fin_options()).unwrap();
    // Repeated values of the lists are one condition.
    assert_eq!(fin.flutter.len(), 2);
    assert!(
        fin.flutter
            .iter()
            .all(|c| c.velocities == vec![200.0, 250.0, 300.0])
    );
    let bad = pknl.replace("FLFACT,3,300.,-200.,250.", "FLFACT,3,300.,200.");
    let e = fin_error(&bad, &tiny_fin_options());
    assert!(
        e.contains("FLUTTER 30") && e.contains("matched lists"),
        "{e}"
    );
}

//! `asefin export nastran`: the SOL 103 and SOL 145 decks of an asefin fin, read back by
//! asefin-nastran's bulk-data reader, give the model's own numbers: every grid coordinate,
//! element connectivity, element thickness, material constant, spring stiffness and mass,
//! the box layout, the Mach/k list and the flutter schedule, to 1e-12 relative (large field)
//! or to the 8-character field's rounding (small field); and the model-level round trip: the
//! exported deck read back as a `[structure] source = "nastran"` model has the same modes (1e-9)
//! and flutter (1e-6).

#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::model::ModelFile;
use asefin::nastran::{export_decks, export_schedule};
use asefin_nastran::fin_write::{SHAFT_TOP_GRID, TRANSMISSION_GRID};
use asefin_nastran::{Card, Deck, FieldFormat, aero, flfact, flutter, mkaero_pairs};
use std::path::PathBuf;

fn fixture(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

fn pipeline(text: &str) -> Pipeline {
    Pipeline::new(ModelFile::from_toml_str(text, "fin.toml").unwrap())
}

/// The model file `text` with its structure taken from the exported deck `bdf` (a sibling
/// file): the sections the deck gives (`[fin]`, `[material]`, `[laminae.*]`, `[shaft]`,
/// `[mesh]` and every `[[array]]`, plies and point masses) left out, the rest kept.
pub fn model_on_deck(text: &str, bdf: &str) -> String {
    let mut kept =
        format!("[structure]\nsource = \"nastran\"\nbdf = \"{bdf}\"\nhinge_spring = 800001\n\n");
    let mut skip = false;
    for line in text.lines() {
        if let Some(header) = line.strip_prefix('[') {
            let name = header.split([']', ' ', '.']).next().unwrap();
            skip = header.starts_with('[')
                || ["fin", "material", "laminae", "shaft", "mesh"].contains(&name);
        }
        if !skip {
            kept.push_str(line);
            kept.push('\n');
        }
    }
    kept
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1e-300) || a == b
}

fn real(c: &Card, i: usize) -> f64 {
    c.real(i).unwrap().unwrap_or(0.0)
}

fn by_id<'a>(deck: &'a Deck, name: &str, id: i64) -> &'a Card {
    deck.cards_named(name)
        .find(|c| c.int(0).unwrap() == Some(id))
        .unwrap_or_else(|| panic!("{name} {id}"))
}

/// Every number of the export against the pipeline's model; `tol` relative.
fn check(p: &Pipeline, format: FieldFormat, tol: f64) {
    let decks = export_decks(p, format).unwrap();
    assert!(decks.sol103.starts_with("SOL 103") && decks.sol145.starts_with("SOL 145"));
    let d103 = Deck::parse(&decks.sol103, "sol103.bdf").unwrap();
    let deck = Deck::parse(&decks.sol145, "sol145.bdf").unwrap();
    let fin = p.structure().unwrap();
    let mesh = fin.mesh();
    let m = p.model();
    for d in [&d103, &deck] {
        // Grids.
        for (i, g) in mesh.grids().iter().enumerate() {
            let c = by_id(d, "GRID", i as i64 + 1);
            for k in 0..3 {
                assert!(
                    close(real(c, 2 + k), g[k], tol),
                    "grid {} x{k}: {} vs {}",
                    i + 1,
                    real(c, 2 + k),
                    g[k]
                );
            }
            assert_eq!(c.field(6), "126");
        }
        // Elements: connectivity and thickness.
        let laminate = m.is_laminate();
        for (e, corners) in mesh.elements().iter().enumerate() {
            let c = by_id(d, "CQUAD4", e as i64 + 1);
            let grids: Vec<usize> = (2..6)
                .map(|i| c.int(i).unwrap().unwrap() as usize - 1)
                .collect();
            assert_eq!(grids, corners.to_vec());
            let pid = c.int(1).unwrap().unwrap();
            if laminate {
                let pcomp = by_id(d, "PCOMP", pid);
                let t: f64 = m.plies.iter().map(|p| p.thickness).sum();
                let plies: Vec<f64> = (0..m.plies.len())
                    .map(|k| real(pcomp, 8 + 4 * k + 1))
                    .collect();
                assert!(close(plies.iter().sum(), t, tol * 10.0));
                for (k, ply) in m.plies.iter().enumerate() {
                    assert!(close(plies[k], ply.thickness, tol));
                    assert!(close(real(pcomp, 8 + 4 * k + 2), ply.angle_deg, tol));
                }
            } else {
                let shell = by_id(d, "PSHELL", pid);
                assert!(
                    close(real(shell, 2), fin.element_thickness()[e], tol),
                    "element {}",
                    e + 1
                );
            }
        }
        // Material.
        if let Some(mat) = m.material.as_ref().filter(|mm| mm.youngs_modulus.is_some()) {
            let c = by_id(d, "MAT1", 1);
            assert!(close(real(c, 1), mat.youngs_modulus.unwrap(), tol));
            assert!(close(real(c, 3), mat.poisson.unwrap(), tol));
            assert!(close(real(c, 4), mat.density, tol));
        }
        for (i, (_, l)) in m.laminae.iter().enumerate() {
            let c = by_id(d, "MAT8", i as i64 + 1);
            for (k, v) in [
                l.e1,
                l.e2,
                l.nu12,
                l.g12,
                l.g13.unwrap_or(l.g12),
                l.g23.unwrap_or(l.g12),
                l.density,
            ]
            .into_iter()
            .enumerate()
            {
                assert!(close(real(c, k + 1), v, tol));
            }
        }
        // Shaft springs, inertia, root attachment, transmission output.
        let s = m.shaft.as_ref().unwrap();
        let torsion = by_id(d, "CELAS2", 800_001);
        assert!(close(real(torsion, 1), s.torsional_stiffness, tol));
        assert_eq!(
            (
                torsion.int(2).unwrap(),
                torsion.int(3).unwrap(),
                torsion.int(4).unwrap()
            ),
            (Some(SHAFT_TOP_GRID), Some(5), Some(TRANSMISSION_GRID))
        );
        if let Some(k) = s.bending_stiffness {
            assert!(close(real(by_id(d, "CELAS2", 800_002), 1), k, tol));
        }
        if let Some(k) = s.translational_stiffness {
            assert!(close(real(by_id(d, "CELAS2", 800_003), 1), k, tol));
        }
        assert!(close(
            real(by_id(d, "CMASS2", 600_001), 1),
            0.5 * s.inertia,
            tol
        ));
        assert!(close(
            real(by_id(d, "CMASS2", 600_003), 1),
            -s.inertia / 6.0,
            tol * 10.0
        ));
        for id in [SHAFT_TOP_GRID, TRANSMISSION_GRID] {
            assert!(close(real(by_id(d, "GRID", id), 2), m.fin.hinge_x, tol));
        }
        let rbe2 = by_id(d, "RBE2", 700_001);
        let tied: Vec<usize> = (3..rbe2.fields.len())
            .filter_map(|i| rbe2.int(i).unwrap())
            .map(|g| g as usize - 1)
            .collect();
        let expected: Vec<usize> = match s.attachment_length {
            Some(l) => mesh
                .root_grids()
                .iter()
                .copied()
                .filter(|&g| (mesh.grids()[g][0] - m.fin.hinge_x).abs() <= 0.5 * l)
                .collect(),
            None => mesh.root_grids().to_vec(),
        };
        assert_eq!(tied, expected);
        assert_eq!(by_id(d, "SPC1", 1).int(2).unwrap(), Some(TRANSMISSION_GRID));
        for (k, pm) in m.point_masses.iter().enumerate() {
            let c = by_id(d, "CONM2", 500_001 + k as i64);
            assert_eq!(c.int(1).unwrap(), Some(pm.grid as i64));
            assert!(close(real(c, 3), pm.mass, tol));
            assert!(close(real(c, 8), pm.ixx, tol) && close(real(c, 10), pm.iyy, tol));
        }
        assert_eq!(
            by_id(d, "EIGRL", 1).int(3).unwrap(),
            Some(m.modes.computed_count() as i64)
        );
    }
    assert!(d103.cards_named("CAERO1").next().is_none());
    // A model-level check the current reader allows: the plate and point masses from the deck's
    // grids, CQUAD4s, properties and materials alone (element area by the shoelace formula ×
    // mass per area) against asefin's assembled structure.
    let xy = |g: i64| {
        let c = by_id(&deck, "GRID", g);
        (real(c, 2), real(c, 3))
    };
    let mut mass = 0.0;
    for q in deck.cards_named("CQUAD4") {
        let p: Vec<(f64, f64)> = (2..6).map(|i| xy(q.int(i).unwrap().unwrap())).collect();
        let area = 0.5
            * (0..4)
                .map(|i| p[i].0 * p[(i + 1) % 4].1 - p[(i + 1) % 4].0 * p[i].1)
                .sum::<f64>();
        let pid = q.int(1).unwrap().unwrap();
        let per_area = match deck
            .cards_named("PCOMP")
            .find(|c| c.int(0).unwrap() == Some(pid))
        {
            Some(pc) => (0..m.plies.len())
                .map(|k| {
                    let mid = pc.int(8 + 4 * k).unwrap().unwrap();
                    real(by_id(&deck, "MAT8", mid), 7) * real(pc, 8 + 4 * k + 1)
                })
                .sum(),
            None => {
                let shell = by_id(&deck, "PSHELL", pid);
                real(shell, 2) * real(by_id(&deck, "MAT1", shell.int(1).unwrap().unwrap()), 4)
            }
        };
        mass += area * per_area;
    }
    mass += deck.cards_named("CONM2").map(|c| real(c, 3)).sum::<f64>();
    assert!(
        close(mass, fin.total_mass(), tol.max(1e-11)),
        "mass {mass} vs {}",
        fin.total_mass()
    );
    // Aerodynamics of the SOL 145 deck.
    let a = m.aero.as_ref().unwrap();
    let ae = aero(&deck).unwrap();
    assert!(close(ae.refc, 2.0 * p.reference_semichord().unwrap(), tol));
    let caero = by_id(&deck, "CAERO1", 100_001);
    assert_eq!(caero.int(3).unwrap(), Some(a.spanwise_panels as i64));
    assert_eq!(caero.int(4).unwrap(), Some(a.chordwise_panels as i64));
    let f = &m.fin;
    for (i, v) in [
        0.0,
        0.0,
        0.0,
        f.root_chord,
        f.span * f.le_sweep_deg.to_radians().tan(),
        f.span,
        0.0,
        f.tip_chord,
    ]
    .into_iter()
    .enumerate()
    {
        assert!(close(real(caero, 8 + i), v, tol), "CAERO1 field {}", 10 + i);
    }
    let spline = by_id(&deck, "SPLINE1", 200_001);
    assert_eq!(
        spline.int(3).unwrap(),
        Some(100_000 + (a.spanwise_panels * a.chordwise_panels) as i64)
    );
    let pairs = mkaero_pairs(&deck).unwrap();
    assert_eq!(pairs.len(), a.reduced_frequencies.len());
    for ((mach, k), k0) in pairs.iter().zip(&a.reduced_frequencies) {
        assert!(close(*mach, a.mach, tol) && close(*k, *k0, tol));
    }
    let schedule = export_schedule(p).unwrap();
    let fl = flutter(&deck, 1).unwrap();
    assert_eq!(fl.method, schedule.method.nastran_name());
    for (id, list) in [
        (fl.density, &schedule.density_ratios),
        (fl.mach, &schedule.machs),
        (fl.velocity, &schedule.velocities),
    ] {
        let back = flfact(&deck, id).unwrap();
        assert_eq!(back.len(), list.len());
        for (x, y) in back.iter().zip(list) {
            assert!(close(*x, *y, tol), "FLFACT {id}: {x} vs {y}");
        }
    }
    assert!(close(ae.rhoref, schedule.reference_density, tol));
}

#[test]
fn reference_fin_large_field_reads_back_exactly() {
    check(
        &pipeline(&fixture("reference-fin.toml")),
        FieldFormat::Large,
        1e-12,
    );
}

#[test]
fn laminate_fin_large_and_small_field() {
    let p = pipeline(&fixture("reference-fin-laminate.toml"));
    check(&p, FieldFormat::Large, 1e-12);
    check(&p, FieldFormat::Small, 5e-3);
}

/// Per-element thickness, point masses, a root fitting and a PKNL schedule.
#[test]
fn variant_with_masses_fitting_and_pknl_schedule() {
    let mut text = fixture("reference-fin.toml");
    let per: Vec<String> = (0..42)
        .map(|e| format!("{:.7e}", 2.0e-3 + 1.0e-5 * (e % 7) as f64))
        .collect();
    text = text.replace(
        "thickness = 2.128384e-3",
        &format!("thickness_per_element = [{}]", per.join(", ")),
    );
    text = text.replacen(
        "\ninertia = 1.0e-5",
        "\nattachment_length = 0.06\ninertia = 1.0e-5",
        1,
    );
    text.push_str(
        "\n[[point_masses]]\ngrid = 7\nmass = 0.012345678901\nixx = 1.5e-6\niyy = 2.5e-7\n",
    );
    text.push_str("\n[flutter]\nmethod = \"pknl\"\ndensity_ratios = [1.0, 1.0, 0.5]\nmachs = [0.75, 0.75, 0.75]\nvelocities = [150.0, 250.0, -350.0]\n");
    let p = pipeline(&text);
    assert!(
        p.model().point_masses.len() == 1
            && p.model()
                .shaft
                .as_ref()
                .unwrap()
                .attachment_length
                .is_some()
    );
    check(&p, FieldFormat::Large, 1e-12);
}

/// Source: pyNastran 1.4's reading of the exported reference-fin SOL 145 deck (large field),
/// `tests/data/pynastran_export.csv` (made by `tests/data/read_export_pynastran.py`): asefin's
/// reader gives the same number for every field it lists.
#[test]
fn pynastran_reads_the_same_numbers() {
    let p = pipeline(&fixture("reference-fin.toml"));
    let decks = export_decks(&p, FieldFormat::Large).unwrap();
    let deck = Deck::parse(&decks.sol145, "sol145.bdf").unwrap();
    let csv = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/pynastran_export.csv"),
    )
    .unwrap();
    let mkaero: Vec<&Card> = deck.cards_named("MKAERO1").collect();
    let mut compared = 0;
    for line in csv.lines() {
        let v: Vec<&str> = line.split(',').collect();
        let (card, id, field, value) = (
            v[0],
            v[1].parse::<i64>().unwrap(),
            v[2],
            v[3].parse::<f64>().unwrap(),
        );
        let index = |prefix: &str| field.trim_start_matches(prefix).parse::<usize>().unwrap();
        let ours = match card {
            "GRID" => real(by_id(&deck, card, id), 1 + index("x")),
            "CQUAD4" if field == "pid" => real(by_id(&deck, card, id), 1),
            "CQUAD4" => real(by_id(&deck, card, id), 1 + index("g")),
            "CELAS2" => real(by_id(&deck, card, id), 1),
            "PSHELL" => real(by_id(&deck, card, id), 2),
            "MAT1" => real(
                by_id(&deck, card, id),
                match field {
                    "e" => 1,
                    "nu" => 3,
                    _ => 4,
                },
            ),
            "CAERO1" if field == "nspan" => real(by_id(&deck, card, id), 3),
            "CAERO1" if field == "nchord" => real(by_id(&deck, card, id), 4),
            "CAERO1" => real(by_id(&deck, card, id), index("f") - 2),
            "AERO" => {
                let a = aero(&deck).unwrap();
                if field == "refc" { a.refc } else { a.rhoref }
            }
            "MKAERO1" if field.starts_with('m') => real(mkaero[id as usize - 1], index("m") - 1),
            "MKAERO1" => real(mkaero[id as usize - 1], 7 + index("k")),
            "FLFACT" => flfact(&deck, id).unwrap()[index("f") - 1],
            other => panic!("unexpected card {other}"),
        };
        assert!(close(ours, value, 1e-15), "{line}: asefin reads {ours}");
        compared += 1;
    }
    assert!(compared > 500, "{compared} numbers");
}

/// A double-wedge profile: each element's mean thickness and its ⟨t³⟩/⟨t⟩³.
#[test]
fn profiled_fin_keeps_each_elements_bending_thickness() {
    let text = fixture("reference-fin.toml").replace(
        "thickness = 2.128384e-3",
        "profile = { kind = \"double-wedge\", thickness_ratio_root = 0.02, thickness_ratio_tip = 0.03 }",
    );
    let p = pipeline(&text);
    check(&p, FieldFormat::Large, 1e-12);
    // Source: the closed-form integrals over the leading-edge element of the root row (chord
    // fraction ξ ∈ [0, 1/6] of 6 elements, span fraction η ∈ [0, 1/7] of 7; the wedge
    // thickest at mid-chord): t = 2ξ·g(η), g = τ(η)c(η), τ and c linear in η, the area element
    // ∝ c(η) dξ dη. Then ⟨t⟩ = (1/6)·∫gc/∫c and ⟨t³⟩ = 2(1/6)³·∫g³c/∫c, so
    // ⟨t³⟩/⟨t⟩³ = 2·(∫g³c/∫c)/(∫gc/∫c)³ — 2 for a thickness ratio constant along the span —
    // the η integrals by 3-point Gauss–Legendre (exact: g³c is of degree 4).
    let decks = export_decks(&p, FieldFormat::Large).unwrap();
    let deck = Deck::parse(&decks.sol145, "p.bdf").unwrap();
    let pid = by_id(&deck, "CQUAD4", 1).int(1).unwrap().unwrap();
    let ratio = real(by_id(&deck, "PSHELL", pid), 4);
    let (cr, ct, tr, tt) = (0.20, 0.10, 0.02, 0.03);
    let gauss = [
        (-(0.6f64).sqrt(), 5.0 / 9.0),
        (0.0, 8.0 / 9.0),
        ((0.6f64).sqrt(), 5.0 / 9.0),
    ];
    let (mut gc, mut g3c, mut c_int) = (0.0, 0.0, 0.0);
    for (x, w) in gauss {
        let eta = (x + 1.0) / 2.0 / 7.0;
        let c = cr + (ct - cr) * eta;
        let g = (tr + (tt - tr) * eta) * c;
        gc += w * g * c;
        g3c += w * g.powi(3) * c;
        c_int += w * c;
    }
    let exact = 2.0 * (g3c / c_int) / (gc / c_int).powi(3);
    assert!(
        (ratio / exact - 1.0).abs() < 1e-9,
        "{ratio} against {exact}"
    );
}

#[test]
fn profiled_fin_deck_reads_back_as_a_general_structure() {
    // The clipped-delta double-wedge fin (`fixtures/clipped-delta-fin.toml`): its exported
    // SOL 103 deck (one PSHELL per element with 12I/T³ = ⟨t³⟩/⟨t⟩³, the shaft springs and
    // masses, the transmission output clamped) read back by the general structure (shells with
    // 12I/T³, membrane and drilling; CELAS2, CMASS2, RBE2, SPC1) has the model file's elastic
    // modes. The fin builder refuses the deck (a solid plate only) and names the way.
    let p = pipeline(&fixture("clipped-delta-fin.toml"));
    let decks = export_decks(&p, FieldFormat::Large).unwrap();
    let deck = Deck::parse(&decks.sol103, "sol103.bdf").unwrap();
    let bulk = asefin_nastran::bulk::BulkData::from_deck(&deck).unwrap();
    let structure =
        asefin_nastran::structure::DeckStructure::from_bulk(&bulk, "sol103.bdf".as_ref()).unwrap();
    let model = p.modal().unwrap().elastic_frequencies_hz();
    let general = structure.model.modes(model.len()).unwrap().frequencies_hz();
    for (g, m) in general.iter().zip(model) {
        // Measured within 4.7e-12 (the deck's 16-character fields).
        assert!((g / m - 1.0).abs() < 1e-11, "deck {g} Hz, model {m} Hz");
    }
    let e =
        asefin_nastran::fin::FinDeck::from_deck(&deck, "sol103.bdf".as_ref(), &Default::default())
            .unwrap_err()
            .to_string();
    assert!(e.contains("12I/T^3") && e.contains("asefin modes"), "{e}");
}

#[test]
fn laminate_fin_deck_reads_back_as_a_general_structure() {
    // A composite fin written as a user would (the journeys' composite tail fin: PCOMP of MAT8
    // plies): its exported SOL 103 deck read back by the general structure (shells whose
    // bending, shear and membrane come from the same PCOMP reader) has the model file's
    // elastic modes.
    let p = Pipeline::from_path(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/journeys/composite-tail-fin.toml"),
    )
    .unwrap();
    let decks = export_decks(&p, FieldFormat::Large).unwrap();
    let deck = Deck::parse(&decks.sol103, "sol103.bdf").unwrap();
    assert!(deck.cards_named("PCOMP").count() > 0);
    let bulk = asefin_nastran::bulk::BulkData::from_deck(&deck).unwrap();
    let structure =
        asefin_nastran::structure::DeckStructure::from_bulk(&bulk, "sol103.bdf".as_ref()).unwrap();
    let model = p.modal().unwrap().elastic_frequencies_hz();
    let general = structure.model.modes(model.len()).unwrap().frequencies_hz();
    let worst = general
        .iter()
        .zip(model.iter())
        .map(|(g, m)| (g / m - 1.0).abs())
        .fold(0.0f64, f64::max);
    // Measured 2.1e-12 (the deck's 16-character fields).
    assert!(worst < 1e-10, "{general:?} against {model:?}");
}

/// The command line: `asefin export nastran MODEL --out DIR` writes both decks and the
/// manifest; `asefin flutter --format nastran` on a `[flutter]` schedule prints a summary the
/// f06 reader reads, one POINT per elastic mode and group, the schedule's velocities as rows.
#[test]
fn command_line_export_and_nastran_format() {
    let dir = crate::support::Scratch::new("export");
    let model = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    crate::support::export_nastran(&model, &dir.join("decks"));
    for f in ["sol103.bdf", "sol145.bdf", "manifest.json"] {
        assert!(dir.join("decks").join(f).is_file(), "{f}");
    }
    let deck = Deck::read(dir.join("decks/sol145.bdf")).unwrap();
    assert_eq!(deck.cards_named("CQUAD4").count(), 42);

    let text = fixture("reference-fin.toml")
        + "\n[flutter]\ndensity_ratios = [1.0, 0.5]\nvelocities = [150.0, 250.0, 300.0]\n";
    let scheduled = dir.join("scheduled.toml");
    std::fs::write(&scheduled, text).unwrap();
    let stdout = crate::support::asefin_ok(&[
        std::ffi::OsStr::new("flutter"),
        scheduled.as_os_str(),
        std::ffi::OsStr::new("--format"),
        std::ffi::OsStr::new("nastran"),
    ]);
    let f06 = asefin_nastran::F06::parse(&stdout, "out.f06").unwrap();
    assert_eq!(f06.flutter_summaries.len(), 2 * 5);
    assert_eq!(f06.flutter_summaries[9].point, 10);
    assert!((f06.flutter_summaries[5].density_ratio - 0.5).abs() < 1e-12);
    for s in &f06.flutter_summaries {
        let v: Vec<f64> = s.rows.iter().map(|r| r.velocity).collect();
        assert_eq!(v, vec![150.0, 250.0, 300.0]);
        assert_eq!(s.rows[0].mach, Some(0.75));
        // The reference fin's doublet lattice mirrors it in the root plane (the default
        // `root_reflection = true`): the configuration line says so (it said ASYMMETRIC).
        assert!(s.xz_symmetric, "XZ-SYMMETRY of point {}", s.point);
    }
    let refused = std::process::Command::new(env!("CARGO_BIN_EXE_asefin"))
        .arg("flutter")
        .arg(&scheduled)
        .args(["--method", "state-space"])
        .output()
        .unwrap();
    assert_eq!(refused.status.code(), Some(2));
}

/// The model-level round trip: the reference fin exported as a SOL 145 deck and read back as a
/// `[structure] source = "nastran"` model (the deck gives `[fin]`, `[material]`, `[shaft]`,
/// `[mesh]`; the model file keeps the actuator, RFA and flight) has the same modes (1e-9) and
/// the same flutter (1e-6), state space and p-k.
#[test]
fn reference_fin_exported_and_read_back_is_the_same_model() {
    let text = fixture("reference-fin.toml");
    let original = pipeline(&text);
    let decks = export_decks(&original, FieldFormat::Large).unwrap();
    let dir = crate::support::Scratch::new("roundtrip");
    std::fs::write(dir.join("sol145.bdf"), &decks.sol145).unwrap();
    let model = model_on_deck(&text, "sol145.bdf");
    std::fs::write(dir.join("fin.toml"), &model).unwrap();
    let back = Pipeline::from_path(&dir.join("fin.toml")).unwrap();
    let (a, b) = (original.modal().unwrap(), back.modal().unwrap());
    assert_eq!(a.elastic_count(), b.elastic_count());
    for (f, g) in a
        .elastic_frequencies_hz()
        .iter()
        .zip(b.elastic_frequencies_hz())
    {
        eprintln!("mode {f} Hz: read back relative {:.1e}", (g - f).abs() / f);
        assert!(close(*g, *f, 1e-9), "mode {f} Hz, read back {g} Hz");
    }
    assert!(
        close(b.m_cc(), a.m_cc(), 1e-9),
        "{} vs {}",
        b.m_cc(),
        a.m_cc()
    );
    assert!(close(b.total_mass(), a.total_mass(), 1e-9));
    for method in [
        asefin_analysis::FlutterMethod::StateSpace,
        asefin_analysis::FlutterMethod::Pk,
    ] {
        let grid = asefin::analyses::VelocityGrid {
            start: 150.0,
            stop: 350.0,
            count: 41,
        };
        let fa = asefin::analyses::flutter(&original, method, &grid).unwrap();
        let fb = asefin::analyses::flutter(&back, method, &grid).unwrap();
        let (ca, cb) = (&fa.report.flutter, &fb.report.flutter);
        assert!(!ca.is_empty(), "{method:?}: the reference fin flutters");
        assert_eq!(ca.len(), cb.len(), "{method:?}");
        for (x, y) in ca.iter().zip(cb) {
            eprintln!(
                "{method:?} flutter {} m/s: read back relative {:.1e} (velocity), {:.1e} (frequency)",
                x.velocity,
                (y.velocity - x.velocity).abs() / x.velocity,
                (y.frequency_hz - x.frequency_hz).abs() / x.frequency_hz
            );
            assert!(
                close(y.velocity, x.velocity, 1e-6) && close(y.frequency_hz, x.frequency_hz, 1e-6),
                "{method:?}: {} m/s {} Hz vs read back {} m/s {} Hz",
                x.velocity,
                x.frequency_hz,
                y.velocity,
                y.frequency_hz
            );
        }
    }
}

//! The asefin fin written as MSC Nastran decks (`asefin export nastran`): SOL 103 (the elastic
//! modes, transmission output clamped; and hinge free, punched) and SOL 145 (p-k flutter), each
//! self-contained, from the fin's own types ([`FinExport`], [`PanelExport`]).
//!
//! # The mapping
//!
//! | asefin | Nastran |
//! |---|---|
//! | plate grid i (mesh numbering) | `GRID i`, PS = 126 (asefin's plate has w, θx, θy only) |
//! | plate element e | `CQUAD4 e` (corners counter-clockwise from +z), MCID = 0; a triangle `[a, b, c, c]` as `CTRIA3 e` |
//! | isotropic `[material]` | `MAT1 1` (E, ν, ρ; G = E/2(1+ν) left to Nastran) |
//! | thickness per element | one `PSHELL` per distinct thickness (MID1 = MID2 = MID3, 12I/T³ = 1, TS/T = 5/6); under a `profile` each element's T = ⟨t⟩ and 12I/T³ = ⟨t³⟩/⟨t⟩³ (asefin's element integrals: the same bending stiffness, mass and shear) |
//! | orthotropic `[material]` | `MAT8 1`, CQUAD4 THETA = `angle_deg` (G1→G2 runs along +x) |
//! | `[laminae]` + `[[plies]]` | one `MAT8` per lamina, `PCOMP 1` (plies bottom to top, LAM blank) |
//! | shaft top (hinge axis, root plane) | `GRID 900001` at (x_h, 0, 0), PS = 126 (+3/+4 for a rigid plunge/roll) |
//! | transmission output θ_b | `GRID 900002` at (x_h, 0, 0), PS = 12346: only θy free |
//! | root ties (`attachment_length`) | `RBE2 700001`: GN = shaft top, CM = 345, the attached root grids |
//! | no `[shaft]` | `RBE2 700001`: GN = transmission output, CM = 345, every root grid |
//! | torsion K_θ | `CELAS2 800001`: 900001 C5 – 900002 C5 |
//! | roll K_φ, plunge K_z | `CELAS2 800002` (900001 C4), `CELAS2 800003` (900001 C3), grounded |
//! | shaft inertia J_s (consistent rod, J_s/6 [[2, 1], [1, 2]]) | `CMASS2 600001/600002` J_s/2 on each end's C5 and `CMASS2 600003` −J_s/6 between them |
//! | `[[point_masses]]` k | `CONM2 500000+k` (M, I11 = ixx, I22 = iyy) |
//! | transmission clamped (elastic modes) | `SPC1 1 5 900002` |
//! | `[modes] count`, `damping_ratio` | `EIGRL 1` ND = count; `TABDMP1 2 CRIT` ζ (SOL 145, SDAMP) |
//! | `[aero]` boxes | `CAERO1 100001` (+ `PAERO1 100001`), NSPAN × NCHORD uniform boxes, IGID 1 |
//! | infinite-plate spline on the plate grids | `SPLINE1 200001` on every box, `SET1 1` of every plate grid |
//! | reference chord 2b, `root_reflection` | `AERO` REFC = 2b, RHOREF = 1.225 kg/m³, SYMXZ = 1 (a mirror image in the root plane) |
//! | `[aero] mach`, `reduced_frequencies` | `MKAERO1` cards of ≤ 8 reduced frequencies |
//! | `[flutter]` schedule (else: PK, ρ(h)/1.225 at the `[flight]` altitude, the GAF Mach, the default velocity grid) | `FLUTTER 1` with `FLFACT 1` (ratios), `2` (Machs), `3` (velocities) |
//! | asefin's consistent mass | `PARAM,COUPMASS,1`; `PARAM,WTMASS,1.0` (SI) |
//! | the lumped plate mass of a deck read without PARAM,COUPMASS,1 | `PARAM,COUPMASS,-1` |
//!
//! Approximate: Nastran's CQUAD4 is not asefin's MITC4 and drops the plate's rotary inertia, so
//! Nastran's own modes differ slightly from asefin's; asefin's reading of the deck builds its
//! own elements and reproduces its model. A rigid plate (`material.rigid`) and a deck's CBAR
//! spindle have no cards here: the `asefin` facade refuses them before it calls [`fin_decks`].

use crate::{Field, FieldFormat, write_card};
use asefin_analysis::FlutterSchedule;
use asefin_core::atmosphere::SEA_LEVEL_DENSITY;
use asefin_modal::{Mesh, Planform, PlateLaw, PointMass, RootAttachment, Shaft};

/// Grid id of the shaft top (on the hinge axis in the root plane).
pub const SHAFT_TOP_GRID: i64 = 900_001;
/// Grid id of the transmission output (where the actuator acts: component 5, θy).
pub const TRANSMISSION_GRID: i64 = 900_002;
/// Id of the CAERO1 panel (its boxes are numbered from it).
pub const CAERO_ID: i64 = 100_001;

/// The two decks of an export (text of each file).
#[derive(Debug, Clone, PartialEq)]
pub struct NastranDecks {
    /// SOL 103: the elastic modes with the transmission output clamped.
    pub sol103: String,
    /// SOL 103 with the transmission output free (no SPC selected; twice the elastic modes and
    /// the rigid rotation about the hinge at 0 Hz), its modes punched: what `[structure] modes`
    /// reads back, the way ZAERO takes Nastran's modes.
    pub sol103_hinge_free: String,
    /// SOL 145: p-k flutter on the schedule.
    pub sol145: String,
}

/// The structure of an export: the plate, its law and sections, the shaft, the point masses
/// and the modes asked of SOL 103.
#[derive(Debug, Clone, Copy)]
pub struct FinExport<'a> {
    /// The decks' TITLE.
    pub title: &'a str,
    /// The plate mesh (grids in mesh numbering, elements counter-clockwise from +z).
    pub mesh: &'a Mesh,
    /// Hinge axis x in mesh coordinates \[m\].
    pub hinge_x: f64,
    /// The plate law (isotropic, orthotropic lamina, laminate).
    pub law: &'a PlateLaw,
    /// Each element's PSHELL (T \[m\], 12I/T³ [-]).
    pub shell_sections: &'a [(f64, f64)],
    /// The plate's mass is lumped (`PARAM,COUPMASS,-1`), else consistent.
    pub lumped_mass: bool,
    /// The hinge shaft (`None`: the root tied to the transmission output).
    pub shaft: Option<Shaft>,
    /// The point masses (grid ids 1-based, in mesh numbering).
    pub point_masses: &'a [PointMass],
    /// Elastic modes asked of SOL 103 (EIGRL ND).
    pub mode_count: usize,
    /// Modal damping ratio ζ of SOL 145 (TABDMP1 CRIT) [-].
    pub damping_ratio: f64,
}

/// The aerodynamics of the SOL 145 deck: one CAERO1 panel of uniform boxes on the planform,
/// the Mach/k list and the flutter schedule.
#[derive(Debug, Clone, Copy)]
pub struct PanelExport<'a> {
    /// The planform (its root leading edge at the origin).
    pub planform: &'a Planform,
    /// Boxes along the chord.
    pub chordwise_panels: usize,
    /// Boxes along the span.
    pub spanwise_panels: usize,
    /// A mirror image in the root plane (AERO SYMXZ = 1).
    pub root_reflection: bool,
    /// Reference semichord b \[m\] (AERO REFC = 2b).
    pub reference_semichord: f64,
    /// Mach number of MKAERO1 [-].
    pub mach: f64,
    /// Reduced frequencies of MKAERO1 [-].
    pub reduced_frequencies: &'a [f64],
    /// The FLUTTER/FLFACT schedule.
    pub schedule: &'a FlutterSchedule,
}

/// The SOL 103 and SOL 145 decks of `fin` with the aerodynamics of `panel` (module docs: the
/// mapping), every card with reals in `format` (large field: full precision).
pub fn fin_decks(
    fin: &FinExport<'_>,
    panel: &PanelExport<'_>,
    format: FieldFormat,
) -> NastranDecks {
    let title = fin.title;
    let structure = structural_cards(fin, format);
    let modes = fin.mode_count;
    // A deck read with Nastran's lumped plate mass is written back lumped.
    let coupled = if fin.lumped_mass { -1i64 } else { 1i64 };
    // The mass PARAMs, the EIGRL asking for `count` modes and the transmission output's clamp
    // (selected by SPC = 1 in the case control, or not).
    let common_cards = |count: usize| {
        let mut out = String::new();
        card(&mut out, "PARAM", vec!["COUPMASS".into(), coupled.into()]);
        card(&mut out, "PARAM", vec!["WTMASS".into(), 1.0.into()]);
        card(
            &mut out,
            "EIGRL",
            vec![1i64.into(), Field::Blank, Field::Blank, count.into()],
        );
        card(
            &mut out,
            "SPC1",
            vec![1i64.into(), 5i64.into(), TRANSMISSION_GRID.into()],
        );
        out
    };
    let common = common_cards(modes);
    let sol103 = format!(
        "SOL 103\nCEND\nTITLE = {title}\nSUBTITLE = asefin export: elastic modes, transmission clamped\nECHO = NONE\nSPC = 1\nMETHOD = 1\nDISP = ALL\nBEGIN BULK\n{common}{structure}ENDDATA\n"
    );
    // The same structure with the hinge free: the clamp on the transmission output is not
    // selected (its SPC1 stays in the bulk data). Hinge-held modes built from hinge-free ones
    // are Rayleigh-Ritz approximations: twice the elastic modes, and the rigid rotation.
    let free_common = common_cards(2 * modes + 1);
    let sol103_hinge_free = format!(
        "SOL 103\nCEND\nTITLE = {title}\nSUBTITLE = asefin export: normal modes, hinge free (for [structure] modes)\nECHO = NONE\nMETHOD = 1\nDISP(PUNCH) = ALL\nBEGIN BULK\n{free_common}{structure}ENDDATA\n"
    );
    let aero = aero_cards(fin, panel, format);
    let sol145 = format!(
        "SOL 145\nCEND\nTITLE = {title}\nSUBTITLE = asefin export: p-k flutter\nECHO = NONE\nSPC = 1\nMETHOD = 1\nFMETHOD = 1\nSDAMP = 2\nBEGIN BULK\n{common}{structure}{aero}ENDDATA\n"
    );
    NastranDecks {
        sol103,
        sol103_hinge_free,
        sol145,
    }
}

/// A card with reals in small field (the format of integer-only cards and PARAMs).
fn card(out: &mut String, name: &str, fields: Vec<Field>) {
    write_card(out, name, &fields, FieldFormat::Small);
}

/// The plate, its law, the shaft, the root ties and the point masses.
fn structural_cards(fin: &FinExport<'_>, format: FieldFormat) -> String {
    let law = fin.law;
    let mesh = fin.mesh;
    let x_h = fin.hinge_x;
    let mut out = String::from("$ asefin fin: plate grids and elements\n");
    for (i, p) in mesh.grids().iter().enumerate() {
        write_card(
            &mut out,
            "GRID",
            &[
                (i + 1).into(),
                Field::Blank,
                p[0].into(),
                p[1].into(),
                p[2].into(),
                Field::Blank,
                "126".into(),
            ],
            format,
        );
    }
    // Properties: one PSHELL per distinct (⟨t⟩, ⟨t³⟩/⟨t⟩³), or the PCOMP.
    let sections = fin.shell_sections;
    let mut distinct: Vec<(f64, f64)> = Vec::new();
    let mut pid_of = Vec::with_capacity(sections.len());
    for &t in sections {
        let pid = match distinct.iter().position(|&d| d == t) {
            Some(i) => i + 1,
            None => {
                distinct.push(t);
                distinct.len()
            }
        };
        pid_of.push(pid);
    }
    let theta = match law {
        PlateLaw::Orthotropic { angle_deg, .. } => Field::Real(*angle_deg),
        _ => Field::Int(0),
    };
    for (e, corners) in mesh.elements().iter().enumerate() {
        let pid = if matches!(law, PlateLaw::Laminate(_)) {
            1
        } else {
            pid_of[e]
        };
        let mut f: Vec<Field> = vec![(e + 1).into(), pid.into()];
        let card = if mesh.is_triangle(e) {
            f.extend(corners[..3].iter().map(|&g| Field::from(g + 1)));
            "CTRIA3"
        } else {
            f.extend(corners.iter().map(|&g| Field::from(g + 1)));
            "CQUAD4"
        };
        f.push(theta.clone());
        write_card(&mut out, card, &f, format);
    }
    out.push_str("$ plate law\n");
    match law {
        PlateLaw::Isotropic(mat) => {
            write_card(
                &mut out,
                "MAT1",
                &[
                    1i64.into(),
                    mat.youngs_modulus.into(),
                    Field::Blank,
                    mat.poisson.into(),
                    mat.density.into(),
                ],
                format,
            );
            pshells(&mut out, &distinct, format);
        }
        PlateLaw::Orthotropic { lamina, .. } => {
            mat8(&mut out, 1, lamina, format);
            pshells(&mut out, &distinct, format);
        }
        PlateLaw::Laminate(lam) => {
            let names: Vec<&String> = lam.laminae().keys().collect();
            for (i, name) in names.iter().enumerate() {
                mat8(&mut out, i as i64 + 1, &lam.laminae()[*name], format);
            }
            let mut f: Vec<Field> = vec![
                1i64.into(),
                Field::Blank,
                Field::Blank,
                Field::Blank,
                Field::Blank,
                Field::Blank,
                Field::Blank,
                Field::Blank,
            ];
            for p in lam.plies() {
                let mid = names.iter().position(|n| **n == p.lamina).unwrap_or(0) + 1;
                f.extend([
                    mid.into(),
                    p.thickness.into(),
                    p.angle_deg.into(),
                    "NO".into(),
                ]);
            }
            write_card(&mut out, "PCOMP", &f, format);
        }
    }
    out.push_str("$ hinge shaft, root attachment, transmission output (where the actuator acts)\n");
    let shaft = fin.shaft.as_ref();
    let mut top_ps = String::from("12");
    if shaft.is_some_and(|s| s.translational_stiffness.is_none()) {
        top_ps.push('3');
    }
    if shaft.is_some_and(|s| s.bending_stiffness.is_none()) {
        top_ps.push('4');
    }
    top_ps.push('6');
    let at_hinge = |id: i64, ps: &str| -> Vec<Field> {
        vec![
            id.into(),
            Field::Blank,
            x_h.into(),
            0.0.into(),
            0.0.into(),
            Field::Blank,
            ps.into(),
        ]
    };
    write_card(
        &mut out,
        "GRID",
        &at_hinge(TRANSMISSION_GRID, "12346"),
        format,
    );
    let root = mesh.root_grids();
    let attached: Vec<usize> = match shaft.map(|s| s.attachment) {
        Some(RootAttachment::AroundHinge { length }) => root
            .iter()
            .copied()
            .filter(|&g| (mesh.grids()[g][0] - x_h).abs() <= 0.5 * length)
            .collect(),
        _ => root.to_vec(),
    };
    let independent = if let Some(s) = shaft {
        write_card(&mut out, "GRID", &at_hinge(SHAFT_TOP_GRID, &top_ps), format);
        let spring = |out: &mut String, id: i64, k: f64, c: i64, other: Option<i64>| {
            let mut f: Vec<Field> = vec![id.into(), k.into(), SHAFT_TOP_GRID.into(), c.into()];
            if let Some(g) = other {
                f.extend([g.into(), c.into()]);
            }
            write_card(out, "CELAS2", &f, format);
        };
        spring(
            &mut out,
            800_001,
            s.torsional_stiffness,
            5,
            Some(TRANSMISSION_GRID),
        );
        if let Some(k) = s.bending_stiffness {
            spring(&mut out, 800_002, k, 4, None);
        }
        if let Some(k) = s.translational_stiffness {
            spring(&mut out, 800_003, k, 3, None);
        }
        if s.inertia > 0.0 {
            let j = s.inertia;
            for (id, g, mass) in [
                (600_001i64, SHAFT_TOP_GRID, 0.5 * j),
                (600_002, TRANSMISSION_GRID, 0.5 * j),
            ] {
                write_card(
                    &mut out,
                    "CMASS2",
                    &[id.into(), mass.into(), g.into(), 5i64.into()],
                    format,
                );
            }
            write_card(
                &mut out,
                "CMASS2",
                &[
                    600_003i64.into(),
                    (-j / 6.0).into(),
                    SHAFT_TOP_GRID.into(),
                    5i64.into(),
                    TRANSMISSION_GRID.into(),
                    5i64.into(),
                ],
                format,
            );
        }
        SHAFT_TOP_GRID
    } else {
        TRANSMISSION_GRID
    };
    let mut f: Vec<Field> = vec![700_001i64.into(), independent.into(), 345i64.into()];
    f.extend(attached.iter().map(|&g| Field::from(g + 1)));
    card(&mut out, "RBE2", f);
    if !fin.point_masses.is_empty() {
        out.push_str("$ point masses\n");
    }
    for (k, p) in fin.point_masses.iter().enumerate() {
        write_card(
            &mut out,
            "CONM2",
            &[
                (500_001 + k).into(),
                p.grid.into(),
                Field::Blank,
                p.mass.into(),
                Field::Blank,
                Field::Blank,
                Field::Blank,
                Field::Blank,
                p.ixx.into(),
                Field::Blank,
                p.iyy.into(),
            ],
            format,
        );
    }
    out
}

fn pshells(out: &mut String, sections: &[(f64, f64)], format: FieldFormat) {
    for (i, &(t, bending_ratio)) in sections.iter().enumerate() {
        write_card(
            out,
            "PSHELL",
            &[
                (i + 1).into(),
                1i64.into(),
                t.into(),
                1i64.into(),
                bending_ratio.into(),
                1i64.into(),
                (5.0 / 6.0).into(),
            ],
            format,
        );
    }
}

fn mat8(out: &mut String, id: i64, l: &asefin_modal::Lamina, format: FieldFormat) {
    write_card(
        out,
        "MAT8",
        &[
            id.into(),
            l.e1.into(),
            l.e2.into(),
            l.nu12.into(),
            l.g12.into(),
            l.g13.unwrap_or(l.g12).into(),
            l.g23.unwrap_or(l.g12).into(),
            l.density.into(),
        ],
        format,
    );
}

/// The panel, its spline on every plate grid, the Mach/k list, the schedule and the damping.
fn aero_cards(fin: &FinExport<'_>, a: &PanelExport<'_>, format: FieldFormat) -> String {
    let f = a.planform;
    let mut out = String::from("$ aerodynamics: doublet-lattice boxes, spline, Mach/k list\n");
    let b = a.reference_semichord;
    write_card(
        &mut out,
        "AERO",
        &[
            0i64.into(),
            Field::Blank,
            (2.0 * b).into(),
            SEA_LEVEL_DENSITY.into(),
            i64::from(a.root_reflection).into(),
            0i64.into(),
        ],
        format,
    );
    write_card(
        &mut out,
        "CAERO1",
        &[
            CAERO_ID.into(),
            CAERO_ID.into(),
            0i64.into(),
            a.spanwise_panels.into(),
            a.chordwise_panels.into(),
            Field::Blank,
            Field::Blank,
            1i64.into(),
            0.0.into(),
            0.0.into(),
            0.0.into(),
            f.root_chord.into(),
            (f.span * f.le_sweep.tan()).into(),
            f.span.into(),
            0.0.into(),
            f.tip_chord.into(),
        ],
        format,
    );
    card(&mut out, "PAERO1", vec![CAERO_ID.into()]);
    let boxes = (a.spanwise_panels * a.chordwise_panels) as i64;
    card(
        &mut out,
        "SPLINE1",
        vec![
            200_001i64.into(),
            CAERO_ID.into(),
            CAERO_ID.into(),
            (CAERO_ID + boxes - 1).into(),
            1i64.into(),
        ],
    );
    let grids = fin.mesh.grid_count();
    let mut set: Vec<Field> = vec![1i64.into()];
    set.extend((1..=grids).map(Field::from));
    card(&mut out, "SET1", set);
    for ks in a.reduced_frequencies.chunks(8) {
        let mut fields: Vec<Field> = vec![a.mach.into()];
        fields.resize(8, Field::Blank);
        fields.extend(ks.iter().map(|&k| Field::Real(k)));
        write_card(&mut out, "MKAERO1", &fields, format);
    }
    let schedule = a.schedule;
    card(
        &mut out,
        "FLUTTER",
        vec![
            1i64.into(),
            schedule.method.nastran_name().into(),
            1i64.into(),
            2i64.into(),
            3i64.into(),
            "L".into(),
        ],
    );
    for (id, list) in [
        (1i64, &schedule.density_ratios),
        (2, &schedule.machs),
        (3, &schedule.velocities),
    ] {
        let mut fields: Vec<Field> = vec![id.into()];
        fields.extend(list.iter().map(|&v| Field::Real(v)));
        write_card(&mut out, "FLFACT", &fields, format);
    }
    let zeta = fin.damping_ratio;
    write_card(
        &mut out,
        "TABDMP1",
        &[
            2i64.into(),
            "CRIT".into(),
            Field::Blank,
            Field::Blank,
            Field::Blank,
            Field::Blank,
            Field::Blank,
            Field::Blank,
            0.0.into(),
            zeta.into(),
            1.0e5.into(),
            zeta.into(),
            "ENDT".into(),
        ],
        format,
    );
    out
}

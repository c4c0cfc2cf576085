//! `asefin export nastran`: the asefin fin as two MSC Nastran decks, SOL 103 (the elastic
//! modes, transmission output clamped) and SOL 145 (p-k flutter), each self-contained.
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
//! own elements and reproduces its model. A rigid plate (`material.rigid`) is refused.

use crate::analyses::VelocityGrid;
use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_analysis::{FlutterSchedule, SEA_LEVEL_DENSITY, ScheduleMethod};
use asefin_modal::PlateLaw;
use asefin_nastran::{Field, FieldFormat, write_card};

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

fn unsupported(what: &str) -> PipelineError {
    PipelineError::Inconsistent(format!("asefin export nastran: {what}"))
}

/// The flutter schedule the SOL 145 deck carries: `[flutter]`, or PK at the `[flight]`
/// altitude's ISA density ratio, the GAF Mach number and the default velocity grid.
///
/// # Errors
/// The pipeline's errors (a missing `[aero]`, an altitude outside ISA).
pub fn export_schedule(pipeline: &Pipeline) -> Result<FlutterSchedule> {
    if let Some(s) = pipeline.model().flutter_schedule() {
        return Ok(s);
    }
    let rho = pipeline.flight_atmosphere()?.density;
    Ok(FlutterSchedule {
        method: ScheduleMethod::Pk,
        reference_density: SEA_LEVEL_DENSITY,
        density_ratios: vec![rho / SEA_LEVEL_DENSITY],
        machs: vec![pipeline.mach()?],
        velocities: VelocityGrid::default_for(pipeline)?.velocities()?,
    })
}

/// The SOL 103 and SOL 145 decks of the pipeline's fin (module docs: the mapping), every card
/// with reals in `format` (large field: full precision).
///
/// ```no_run
/// let pipeline = asefin::Pipeline::from_path("fin.toml".as_ref()).unwrap();
/// let decks = asefin::nastran::export_decks(&pipeline, asefin_nastran::FieldFormat::Large).unwrap();
/// assert!(decks.sol145.contains("SOL 145"));
/// ```
///
/// # Errors
/// The pipeline's errors (structure, `[aero]`), or a model the mapping cannot carry (a rigid
/// plate).
pub fn export_decks(pipeline: &Pipeline, format: FieldFormat) -> Result<NastranDecks> {
    let m = pipeline.model();
    let title = m.file_name.clone();
    let structure = structural_cards(pipeline, format)?;
    let modes = m.modes.computed_count();
    // A deck read with Nastran's lumped plate mass is written back lumped.
    let coupled = match pipeline.structure()?.plate_mass() {
        asefin_modal::MassMatrix::Consistent => 1i64,
        asefin_modal::MassMatrix::Lumped => -1i64,
    };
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
    let aero = aero_cards(pipeline, format)?;
    let sol145 = format!(
        "SOL 145\nCEND\nTITLE = {title}\nSUBTITLE = asefin export: p-k flutter\nECHO = NONE\nSPC = 1\nMETHOD = 1\nFMETHOD = 1\nSDAMP = 2\nBEGIN BULK\n{common}{structure}{aero}ENDDATA\n"
    );
    Ok(NastranDecks {
        sol103,
        sol103_hinge_free,
        sol145,
    })
}

/// A card with reals in small field (the format of integer-only cards and PARAMs).
fn card(out: &mut String, name: &str, fields: Vec<Field>) {
    write_card(out, name, &fields, FieldFormat::Small);
}

fn structural_cards(pipeline: &Pipeline, format: FieldFormat) -> Result<String> {
    let m = pipeline.model();
    let fin = pipeline.structure()?;
    if m.deck.as_ref().is_some_and(|d| d.spindle.is_some()) {
        return Err(unsupported(
            "a deck's CBAR spindle (its plunge-roll coupling and mass) has no card in the export's mapping",
        ));
    }
    if fin.is_rigid() {
        return Err(unsupported(
            "a rigid plate (material.rigid) has no Nastran element",
        ));
    }
    let law = m
        .plate_law()?
        .ok_or_else(|| m.missing("material", "to export the structure"))?;
    let mesh = fin.mesh();
    let x_h = fin.hinge_axis_x();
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
    let sections = element_shell_sections(pipeline, mesh, fin.element_thickness())?;
    let mut distinct: Vec<(f64, f64)> = Vec::new();
    let mut pid_of = Vec::with_capacity(sections.len());
    for &t in &sections {
        let pid = match distinct.iter().position(|&d| d == t) {
            Some(i) => i + 1,
            None => {
                distinct.push(t);
                distinct.len()
            }
        };
        pid_of.push(pid);
    }
    let theta = match &law {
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
    match &law {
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
    let shaft = m.shaft.as_ref();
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
    let attached: Vec<usize> = match shaft.and_then(|s| s.attachment_length) {
        Some(length) => root
            .iter()
            .copied()
            .filter(|&g| (mesh.grids()[g][0] - x_h).abs() <= 0.5 * length)
            .collect(),
        None => root.to_vec(),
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
    if !m.point_masses.is_empty() {
        out.push_str("$ point masses\n");
    }
    for (k, p) in m.point_masses.iter().enumerate() {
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
    Ok(out)
}

/// Each element's PSHELL (T, 12I/T³): (t, 1) for a given thickness, (⟨t⟩, ⟨t³⟩/⟨t⟩³) under a
/// profile, so that Nastran's bending stiffness E·(12I/T³)·T³/12 is asefin's Q⟨t³⟩/12 and its
/// mass and shear ρ⟨t⟩, k G ⟨t⟩.
fn element_shell_sections(
    pipeline: &Pipeline,
    mesh: &asefin_modal::Mesh,
    thickness: &[f64],
) -> Result<Vec<(f64, f64)>> {
    let Some(profile) = pipeline.section_profile()? else {
        return Ok(thickness.iter().map(|&t| (t, 1.0)).collect());
    };
    let field = asefin_modal::Thickness::Profile(profile);
    (0..mesh.element_count())
        .map(|e| {
            let m = asefin_modal::section::element_thickness_moments(mesh, e, &field)?;
            let t = m.mean_thickness;
            Ok((t, m.mean_cubed_thickness / (t * t * t)))
        })
        .collect()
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

fn aero_cards(pipeline: &Pipeline, format: FieldFormat) -> Result<String> {
    let m = pipeline.model();
    let a = m
        .aero
        .as_ref()
        .ok_or_else(|| m.missing("aero", "for the SOL 145 deck"))?;
    let f = &m.fin;
    let mut out = String::from("$ aerodynamics: doublet-lattice boxes, spline, Mach/k list\n");
    let b = pipeline.reference_semichord()?;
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
            (f.span * f.le_sweep_deg.to_radians().tan()).into(),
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
    let grids = pipeline.structure()?.mesh().grid_count();
    let mut set: Vec<Field> = vec![1i64.into()];
    set.extend((1..=grids).map(Field::from));
    card(&mut out, "SET1", set);
    for ks in a.reduced_frequencies.chunks(8) {
        let mut fields: Vec<Field> = vec![a.mach.into()];
        fields.resize(8, Field::Blank);
        fields.extend(ks.iter().map(|&k| Field::Real(k)));
        write_card(&mut out, "MKAERO1", &fields, format);
    }
    let schedule = export_schedule(pipeline)?;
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
    let zeta = m.modes.damping_ratio;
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
    Ok(out)
}

//! `asefin export nastran`: the model's fin handed to asefin-nastran's [`fin_decks`] (the
//! mapping is documented there): its structure, plate law and element sections, shaft and
//! point masses, the `[aero]` panel and the flutter schedule. A deck's CBAR spindle and a rigid
//! plate have no card in the mapping and are refused.

use crate::analyses::VelocityGrid;
use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_analysis::{FlutterSchedule, SEA_LEVEL_DENSITY, ScheduleMethod};
use asefin_nastran::FieldFormat;
pub use asefin_nastran::fin_write::NastranDecks;
use asefin_nastran::fin_write::{FinExport, PanelExport, fin_decks};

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

/// The SOL 103 and SOL 145 decks of the pipeline's fin (asefin-nastran's [`fin_decks`]: the
/// mapping), every card with reals in `format` (large field: full precision).
///
/// ```no_run
/// let pipeline = asefin::Pipeline::from_path("fin.toml".as_ref()).unwrap();
/// let decks = asefin::nastran::export_decks(&pipeline, asefin_nastran::FieldFormat::Large).unwrap();
/// assert!(decks.sol145.contains("SOL 145"));
/// ```
///
/// # Errors
/// The pipeline's errors (structure, `[aero]`), or a model the mapping cannot carry (a rigid
/// plate, a deck's spindle).
pub fn export_decks(pipeline: &Pipeline, format: FieldFormat) -> Result<NastranDecks> {
    let m = pipeline.model();
    let fin = pipeline.structure()?;
    if m.structure_model
        .plate_deck()
        .is_some_and(|d| d.spindle.is_some())
    {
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
    let sections = element_shell_sections(pipeline, fin.mesh(), fin.element_thickness())?;
    let a = m
        .aero
        .as_ref()
        .ok_or_else(|| m.missing("aero", "for the SOL 145 deck"))?;
    let structure = FinExport {
        title: &m.file_name,
        mesh: fin.mesh(),
        hinge_x: fin.hinge_axis_x(),
        law: &law,
        shell_sections: &sections,
        lumped_mass: fin.plate_mass() == asefin_modal::MassMatrix::Lumped,
        shaft: m.shaft.as_ref().map(crate::model::ShaftSection::shaft),
        point_masses: &m.point_masses,
        mode_count: m.modes.computed_count(),
        damping_ratio: m.modes.damping_ratio,
    };
    let planform = pipeline.planform();
    let schedule = export_schedule(pipeline)?;
    let panel = PanelExport {
        planform: &planform,
        chordwise_panels: a.chordwise_panels,
        spanwise_panels: a.spanwise_panels,
        root_reflection: a.root_reflection,
        reference_semichord: pipeline.reference_semichord()?,
        mach: a.mach,
        reduced_frequencies: &a.reduced_frequencies,
        schedule: &schedule,
    };
    Ok(fin_decks(&structure, &panel, format))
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

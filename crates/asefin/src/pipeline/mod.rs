//! The pipeline from a model file to every model of the paper.
//!
//! ```text
//! [fin][material][shaft][mesh][modes] ─► ModalModel       (asefin-modal; or modal JSON import)
//! [fin][aero]                         ─► GafTable         (asefin-aero;   or GAF JSON import)
//! [rfa]                               ─► Roger / minimum-state fit, eq (8) (asefin-rfa)
//! [flight]                            ─► aeroelastic StateSpace, eqs (9)–(18) (asefin-statespace)
//! [actuator][controller]              ─► rigid / AEM1 / AEM2 loops, eqs (19)–(24) (asefin-actuator)
//! ```
//!
//! Each stage is computed once, on first use, and cached, so that a command needing only the
//! modes never runs the aerodynamics, and a new flight condition reuses the GAF and the RFA
//! ([`Pipeline::aeroelastic_at`] takes the flight condition as an argument).

use crate::model::{ModelFile, Source};
use asefin_actuator::ActuatorParameters;
use asefin_aero::{AeroMethod, GafTable};
use asefin_core::{Mat, StateSpace};
use asefin_modal::{
    FinStructure, FinSummary, ModalModel, Planform, PointMass, ProfiledFin, Thickness,
};
use asefin_rfa::RfaModel;
use asefin_statespace::{AeroelasticModel, FlightCondition, OutputShapes, StructuralPartition};
use std::sync::{Arc, OnceLock};

mod aero;
mod error;
mod generalized;
mod reuse;
mod servo;

pub use error::{PipelineError, panic_message};
use error::{import_error, is_allocation_failure};

/// Largest difference between `[aero] mach` and the Mach number of an imported GAF table [-]
/// (a table's Mach is written with its digits; anything larger is another table).
pub const MACH_TOLERANCE: f64 = 1e-9;

/// Result of the pipeline.
pub type Result<T, E = PipelineError> = std::result::Result<T, E>;

/// A model file with its lazily computed stages.
#[derive(Debug)]
pub struct Pipeline {
    model: ModelFile,
    modal: OnceLock<Arc<ModalModel>>,
    summary: OnceLock<FinSummary>,
    gaf: OnceLock<GafTable>,
    rfa: OnceLock<RfaModel>,
    aeroelastic_model: OnceLock<AeroelasticModel>,
    actuator: OnceLock<ActuatorParameters>,
    /// Doublet-lattice factors shared by the points of a study ([`Pipeline::with_dlm_factors`]).
    dlm_factors: Option<Arc<asefin_aero::dlm::DlmFactors>>,
}

/// Names of the physical outputs added to the aeroelastic model: the z-displacement of the
/// outer corner grid of element 1 and of the last element (the paper's Figure 8 points).
pub fn corner_output_name(element: usize) -> String {
    format!("w_corner_element_{element}")
}

/// Name of the state-space output "local pitch rotation θy = −∂w/∂x \[rad\] at the outer corner
/// grid of `element`" (nose-up positive, equal to ζ_c for the rigid fin): the rotational
/// degree of freedom of that grid, the "angular position of an elastic DOF" of the paper's
/// Figure 8.
pub fn corner_pitch_output_name(element: usize) -> String {
    format!("pitch_corner_element_{element}")
}

impl Pipeline {
    /// A pipeline on a checked model file.
    pub fn new(model: ModelFile) -> Self {
        Self {
            model,
            modal: OnceLock::new(),
            summary: OnceLock::new(),
            gaf: OnceLock::new(),
            rfa: OnceLock::new(),
            aeroelastic_model: OnceLock::new(),
            actuator: OnceLock::new(),
            dlm_factors: None,
        }
    }

    /// The same model with the aerodynamics at Mach `mach` [-] (`[aero] mach`): the modal model
    /// is shared, not recomputed (it does not depend on the Mach number); the GAF, the RFA and
    /// the aeroelastic model are computed afresh when needed. The matched-point iteration
    /// evaluates one of these per Mach number.
    pub fn at_mach(&self, mach: f64) -> Self {
        let chosen = self.model.aero.as_ref().and_then(|a| a.method);
        self.at_mach_choosing(mach, chosen)
    }

    /// The same model with the aerodynamics at Mach `mach` [-] by `method` (`[aero] mach` and
    /// `[aero] method`), sharing the modal model exactly like [`Pipeline::at_mach`]: the flight
    /// envelope evaluates one of these per Mach number, each Mach range with its own method.
    /// Switching a model to piston theory also switches its `[rfa]` (the fit of the
    /// lifting-surface tables) to the Roger fit without lags, exact for piston theory.
    pub fn at_mach_with_method(&self, mach: f64, method: AeroMethod) -> Self {
        self.at_mach_choosing(mach, Some(method))
    }

    /// The same model with the aerodynamics at Mach `mach` [-] from the imported GAF table
    /// `path` (relative to the model file; `[aero] source = "file"`), the modal model shared:
    /// the flight envelope's Machs of `[[envelope.methods]]` entries with `source = "file"`.
    pub fn at_mach_with_table(&self, mach: f64, path: &std::path::Path) -> Self {
        let mut model = self.model.clone();
        if let Some(a) = model.aero.as_mut() {
            a.mach = mach;
            a.method = None;
            a.source = Source::File;
            a.path = Some(path.to_path_buf());
        }
        self.sharing_stages(model)
    }

    /// [`Pipeline::at_mach`] with `method` given, or left to follow the Mach number (`None`).
    fn at_mach_choosing(&self, mach: f64, method: Option<AeroMethod>) -> Self {
        let mut model = self.model.clone();
        if let Some(a) = model.aero.as_mut() {
            let before = a.method();
            a.mach = mach;
            a.method = method;
            if a.method() == AeroMethod::PistonTheory && before != AeroMethod::PistonTheory {
                model.rfa = Some(crate::model::RfaSection {
                    lag_count: 0,
                    ..crate::model::RfaSection::default()
                });
            }
        }
        self.sharing_stages(model)
    }

    /// A pipeline on `model` (this one's at another Mach) that shares this one's modal model
    /// and controller: the modes do not depend on the Mach number, and designed gains were
    /// designed once, at `[flight]` on this pipeline's aerodynamics, not again at every Mach.
    fn sharing_stages(&self, model: ModelFile) -> Self {
        let at_mach = Self::new(model);
        if let Some(modal) = self.modal.get() {
            let _ = at_mach.modal.set(Arc::clone(modal));
        }
        if let Some(actuator) = self.actuator.get() {
            let _ = at_mach.actuator.set(*actuator);
        }
        at_mach
    }

    /// Reads a model file and builds its pipeline.
    pub fn from_path(path: &std::path::Path) -> Result<Self> {
        Ok(Self::new(ModelFile::from_path(path)?))
    }

    /// The model file.
    pub fn model(&self) -> &ModelFile {
        &self.model
    }

    /// The planform of `[fin]` in asefin-modal's terms (sweep in radians).
    pub fn planform(&self) -> Planform {
        let f = &self.model.fin;
        Planform {
            root_chord: f.root_chord,
            tip_chord: f.tip_chord,
            span: f.span,
            le_sweep: f.le_sweep_deg.to_radians(),
        }
    }

    /// The thickness field of `[fin] profile` on the planform (t(x, y) and ∂t/∂x for methods
    /// that use the thickness); `None` without a profile or for a `flat` one without ratios.
    pub fn section_profile(&self) -> Result<Option<ProfiledFin>> {
        match self.model.fin.profile.filter(|p| p.gives_thickness()) {
            Some(p) => Ok(Some(ProfiledFin::new(self.planform(), p)?)),
            None => Ok(None),
        }
    }

    /// The finite-element structure of `[fin]`, `[material]` (or `[laminae]` and `[[plies]]`),
    /// `[shaft]`, `[mesh]` and `[[point_masses]]`; or of the `[structure]` deck.
    pub fn structure(&self) -> Result<FinStructure> {
        let m = &self.model;
        if let Some(deck) = m.structure_model.plate_deck() {
            return Ok(deck.structure()?);
        }
        let material = m
            .plate_law()?
            .ok_or_else(|| m.missing("material", "to build the finite-element structure"))?;
        let thickness = match (
            &m.fin.thickness_per_element,
            m.fin.thickness.or(m.laminate_thickness()),
            self.section_profile()?,
        ) {
            (_, _, Some(p)) => Thickness::Profile(p),
            (Some(per), _, None) => Thickness::PerElement(per.clone()),
            (None, Some(t), None) => Thickness::Uniform(t),
            (None, None, None) => {
                return Err(m
                    .invalid("fin", "thickness", "(absent)", "expected thickness")
                    .into());
            }
        };
        let shaft = m.shaft.as_ref().map(crate::model::ShaftSection::shaft);
        let point_masses: &[PointMass] = &m.point_masses;
        Ok(FinStructure::new(
            self.planform(),
            material,
            thickness,
            m.mesh,
            shaft,
            point_masses,
            m.fin.hinge_x,
        )?)
    }

    /// The reduced modal model: computed from the finite elements, or imported
    /// (`[modes] source = "file"`, or Nastran's generalized matrices, `"op4"` / `"f06"`).
    pub fn modal(&self) -> Result<&ModalModel> {
        if let Some(m) = self.modal.get() {
            return Ok(m);
        }
        #[cfg(test)]
        tests::MODAL_BUILDS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        let modes = &self.model.modes;
        let modal = match (&self.model.structure_model, modes.source) {
            // `[structure] modes`: Nastran's modes in asefin's partition, built with the model.
            (crate::model::Structure::DeckModes(fin), _) => {
                let file = fin.modal_model_file(modes.damping_ratio);
                let modal = ModalModel::try_from(file).map_err(|e| {
                    PipelineError::Inconsistent(format!(
                        "{}: the modes in asefin's partition: {e}",
                        fin.modes_file.display()
                    ))
                })?;
                self.check_imported_mode_count(&modal)?;
                modal
            }
            (_, Source::Compute) => self.guard_allocation("structure/modes", || {
                let structure = self.structure()?;
                let _ = self.summary.set(structure.summary());
                structure
                    .modal_model(modes.computed_count(), modes.damping_ratio)
                    .map_err(|e| self.modal_input_error(e))
            })?,
            (_, Source::File) => {
                let path = self.file_of("modes", modes.path.as_deref())?;
                let text = read_imported_json(&path)?;
                let modal = ModalModel::from_json_str(&text).map_err(|e| import_error(&path, e))?;
                self.check_imported_mode_count(&modal)?;
                modal
            }
            (_, Source::Op4 | Source::F06) => {
                let modal = self.generalized_modal()?;
                self.check_imported_mode_count(&modal)?;
                modal
            }
        };
        Ok(self.modal.get_or_init(|| Arc::new(modal)))
    }

    /// Mass, centre of gravity, mesh and element thickness of the finite-element fin, kept
    /// from the modal stage (no second assembly); `None` for imported modes.
    pub fn fin_summary(&self) -> Result<Option<&FinSummary>> {
        if self.model.modes.source != Source::Compute {
            return Ok(None);
        }
        self.modal()?;
        if self.summary.get().is_none() {
            // A pipeline that shares its modes (`at_mach`) has not assembled the structure.
            let _ = self.summary.set(self.structure()?.summary());
        }
        Ok(self.summary.get())
    }

    fn file_of(&self, section: &str, path: Option<&std::path::Path>) -> Result<std::path::PathBuf> {
        let rel = path.ok_or_else(|| {
            self.model.invalid(
                section,
                "path",
                "(absent)",
                "expected a path when source = \"file\"",
            )
        })?;
        Ok(self.model.resolve(rel))
    }

    /// A modal error that names a model key (`modes.count` above what the structure has, a
    /// parameter refused by asefin-modal) becomes the model file's located input error; any
    /// other stays an analysis error of the structure.
    fn modal_input_error(&self, e: asefin_modal::ModalError) -> PipelineError {
        use asefin_modal::ModalError;
        let (field, value, expected) = match &e {
            ModalError::InvalidCount {
                field,
                value,
                expected,
            } => (field.clone(), value.to_string(), expected.clone()),
            ModalError::InvalidParameter {
                field,
                value,
                expected,
            } => (field.clone(), value.to_string(), expected.clone()),
            _ => return e.into(),
        };
        match field.rsplit_once('.') {
            Some((section, key)) => self
                .model
                .invalid(section, key, value, &format!("expected {expected}"))
                .into(),
            None => e.into(),
        }
    }

    /// Runs a heavy stage; an allocation failure that a dependency reports by panicking
    /// (faer's `AllocError`) becomes [`PipelineError::OutOfMemory`] naming the stage and the
    /// model's estimate. Any other panic is a bug and goes on unwinding.
    fn guard_allocation<T>(&self, stage: &'static str, f: impl FnOnce() -> Result<T>) -> Result<T> {
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
            Ok(result) => result,
            Err(payload) => {
                let message = panic_message(payload.as_ref()).unwrap_or_default();
                if is_allocation_failure(&message) {
                    Err(PipelineError::OutOfMemory {
                        stage,
                        message,
                        estimate: asefin_core::cost::format_bytes(self.model.cost().bytes),
                        limit_gb: self.model.limits.memory_gb,
                    })
                } else {
                    std::panic::resume_unwind(payload)
                }
            }
        }
    }

    /// `[modes] count`, when given, must equal the imported modal model's elastic count.
    fn check_imported_mode_count(&self, modal: &ModalModel) -> Result<()> {
        match self.model.modes.count {
            Some(count) if count != modal.elastic_count() => Err(self
                .model
                .invalid(
                    "modes",
                    "count",
                    count,
                    &format!(
                        "expected {} (the elastic modes of the imported file {}), or remove the key",
                        modal.elastic_count(),
                        self.model.modes.path.as_deref().unwrap_or(std::path::Path::new("?")).display()
                    ),
                )
                .into()),
            _ => Ok(()),
        }
    }

    /// The aerodynamic model mirrors the fin in its root plane (`[aero] root_reflection`);
    /// `false` for a model without an `[aero]` section of its own (imported matrices).
    pub fn root_reflection(&self) -> bool {
        self.model.aero.as_ref().is_some_and(|a| a.root_reflection)
    }

    fn aero_section(&self) -> Result<&crate::model::AeroSection> {
        self.model
            .aero
            .as_ref()
            .ok_or_else(|| self.model.missing("aero", "for aerodynamics").into())
    }

    /// Mean aerodynamic chord of the trapezoid \[m\] ([`ModelFile::mean_aerodynamic_chord`]).
    pub fn mean_aerodynamic_chord(&self) -> f64 {
        self.model.mean_aerodynamic_chord()
    }

    /// Reference semichord b \[m\]: `[aero] reference_semichord`, else half the mean
    /// aerodynamic chord.
    pub fn reference_semichord(&self) -> Result<f64> {
        Ok(self
            .aero_section()?
            .reference_semichord
            .unwrap_or(0.5 * self.mean_aerodynamic_chord()))
    }

    /// Mach number of the aerodynamics.
    pub fn mach(&self) -> Result<f64> {
        Ok(self.aero_section()?.mach)
    }

    /// The air of `[flight]` that the flutter sweeps and limit-cycle marches fly in: the ISA
    /// state of its `altitude` (sea level without `[flight]`), or its wind-tunnel `density`
    /// with `temperature` or `speed_of_sound`.
    ///
    /// # Errors
    /// [`PipelineError::Inconsistent`] naming the `[flight]` keys in conflict or out of range.
    pub fn flight_atmosphere(&self) -> Result<asefin_core::atmosphere::Atmosphere> {
        self.model
            .flight
            .unwrap_or_default()
            .atmosphere()
            .map_err(|e| PipelineError::Inconsistent(e.to_string()))
    }

    /// The air of [`Pipeline::flight_atmosphere`] in words, for titles and headers:
    /// `altitude 5000 m` or `density 1.180 kg/m^3, a = 344.3 m/s`.
    ///
    /// # Errors
    /// As [`Pipeline::flight_atmosphere`].
    pub fn flight_air_label(&self) -> Result<String> {
        let air = self.flight_atmosphere()?;
        Ok(match air.altitude {
            Some(h) => format!("altitude {h:.0} m"),
            None => format!(
                "density {:.4} kg/m^3, a = {:.1} m/s",
                air.density, air.speed_of_sound
            ),
        })
    }

    /// The `[rfa]` section (defaults when absent).
    pub fn rfa_section(&self) -> crate::model::RfaSection {
        self.model.rfa.clone().unwrap_or_default()
    }

    /// The rational function approximation of the GAF table (`[rfa]`).
    pub fn rfa(&self) -> Result<&RfaModel> {
        if let Some(r) = self.rfa.get() {
            return Ok(r);
        }
        let gaf = self.gaf()?;
        let mut section = self.rfa_section();
        if section.exact_at_zero && gaf.reduced_frequencies.first().is_some_and(|&k| k > 0.0) {
            return Err(self
                .model
                .invalid(
                    "rfa",
                    "exact_at_zero",
                    "true",
                    &format!(
                        "the GAF table has no k = 0 sample (its lowest k is {}): set [rfa] exact_at_zero = false, or tabulate k = 0",
                        gaf.reduced_frequencies[0]
                    ),
                )
                .into());
        }
        if self.model.rfa.is_none()
            && self
                .model
                .aero
                .as_ref()
                .is_some_and(|a| a.aerodynamics().computes(AeroMethod::PistonTheory))
        {
            // Piston theory's Q = A0 + ik A1 is exact without lag terms.
            section.lag_count = 0;
        }
        let fit = section.fit(&gaf.reduced_frequencies, &gaf.matrices)?;
        Ok(self.rfa.get_or_init(|| fit))
    }

    /// Grid ids of the paper's Figure 8 points: the outer corners of element 1 and of the
    /// last element (42 in the 6 × 7 mesh). Empty for an imported modal model without mesh.
    pub fn corner_grids(&self) -> Result<Vec<(usize, usize)>> {
        if self.model.modes.source != Source::Compute {
            return Ok(Vec::new());
        }
        let mesh = match self.model.structure_model.plate_deck() {
            Some(deck) => deck.mesh.clone(),
            None => asefin_modal::Mesh::trapezoid(&self.planform(), self.model.mesh)?,
        };
        let last = mesh.element_count();
        Ok(vec![
            (1, mesh.element_outer_corner(1)?),
            (last, mesh.element_outer_corner(last)?),
        ])
    }

    /// The partitioned structure of eq (4) with the corner-grid outputs (eq 12): displacement w
    /// ([`corner_output_name`]) and local pitch rotation ([`corner_pitch_output_name`]).
    pub fn structural_partition(&self) -> Result<StructuralPartition> {
        let modal = self.modal()?;
        let w = modal.shape_w();
        let corners = self.corner_grids()?;
        let output_shapes = if corners.is_empty() {
            None
        } else {
            let rows: Vec<usize> = corners
                .iter()
                .map(|&(_, g)| modal.grid_index(g))
                .collect::<Result<_, _>>()?;
            let slope = modal.shape_dw_dx();
            let k = rows.len();
            Some(OutputShapes {
                names: corners
                    .iter()
                    .map(|&(e, _)| corner_output_name(e))
                    .chain(corners.iter().map(|&(e, _)| corner_pitch_output_name(e)))
                    .collect(),
                // Rows 0..k: w [m]; rows k..2k: θy = −∂w/∂x [rad] per modal unit.
                shapes: Mat::from_fn(2 * k, w.ncols(), |i, j| {
                    if i < k {
                        w[(rows[i], j)]
                    } else {
                        -slope[(rows[i - k], j)]
                    }
                }),
            })
        };
        Ok(StructuralPartition::from_modal(modal, output_shapes))
    }

    /// The nominal flight condition of `[flight]`.
    pub fn flight(&self) -> Result<FlightCondition> {
        let f = self
            .model
            .flight
            .as_ref()
            .ok_or_else(|| self.model.missing("flight", "for the flight condition"))?;
        f.condition().map_err(|e| {
            let key = f.speed_key().unwrap_or("mach");
            self.model
                .invalid("flight", key, "?", &e.to_string())
                .into()
        })
    }

    /// The aeroelastic state space (eqs 11–18) at the nominal flight condition.
    pub fn aeroelastic(&self) -> Result<StateSpace> {
        self.aeroelastic_at(&self.flight()?)
    }

    /// The aeroelastic state space at any flight condition (modes, partition, GAF, RFA and
    /// their checks reused: only the flight scaling is computed).
    pub fn aeroelastic_at(&self, flight: &FlightCondition) -> Result<StateSpace> {
        Ok(self.aeroelastic_model()?.state_space(flight)?)
    }

    /// The flight-independent aeroelastic model (structural partition with its outputs, RFA,
    /// the GAF's reference semichord), built and checked once per pipeline.
    pub fn aeroelastic_model(&self) -> Result<&AeroelasticModel> {
        if let Some(m) = self.aeroelastic_model.get() {
            return Ok(m);
        }
        let model = AeroelasticModel::new(
            self.structural_partition()?,
            self.rfa()?.clone(),
            self.reference_semichord_of_gaf()?,
        )?;
        Ok(self.aeroelastic_model.get_or_init(|| model))
    }

    /// Reference semichord of the GAF table in use (computed or imported) \[m\].
    pub fn reference_semichord_of_gaf(&self) -> Result<f64> {
        Ok(self.gaf()?.reference_semichord)
    }
}

/// Reads an imported modal or GAF JSON file and refuses a number beyond 10³⁰ in magnitude
/// (overflow in the chain that follows), naming its field; the owner crate's reader checks
/// the rest. Small numbers are kept: exported mode shapes carry tiny values legitimately.
fn read_imported_json(path: &std::path::Path) -> Result<String> {
    let text = read_text(path)?;
    if let Ok(value) = serde_json::from_str::<serde_json::Value>(&text)
        && let Some((field, x)) = first_extreme_number(&value)
    {
        return Err(import_error(
            path,
            format!("{field}: got {x:e} (expected a magnitude up to 1e30)"),
        ));
    }
    Ok(text)
}

/// The first number of the imported JSON `value` (depth first, with its dotted path such as
/// `matrices[1][0][1]`) whose magnitude exceeds the model file's largest
/// ([`crate::model::MAX_MAGNITUDE`]).
fn first_extreme_number(value: &serde_json::Value) -> Option<(String, f64)> {
    fn walk(value: &serde_json::Value, path: &mut Vec<String>, bad: &mut Option<(String, f64)>) {
        if bad.is_some() {
            return;
        }
        match value {
            serde_json::Value::Number(n) => {
                if let Some(x) = n.as_f64()
                    && x.abs() > crate::model::MAX_MAGNITUDE
                {
                    *bad = Some((path.join("."), x));
                }
            }
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    path.push(k.clone());
                    walk(v, path, bad);
                    path.pop();
                }
            }
            serde_json::Value::Array(items) => {
                for (i, v) in items.iter().enumerate() {
                    if let Some(last) = path.last_mut() {
                        let base = last.clone();
                        *last = format!("{base}[{i}]");
                        walk(v, path, bad);
                        if let Some(last) = path.last_mut() {
                            *last = base;
                        }
                    }
                }
            }
            _ => {}
        }
    }
    let mut bad = None;
    walk(value, &mut Vec::new(), &mut bad);
    bad
}

/// Reads a text file, naming it in the error.
pub fn read_text(path: &std::path::Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| PipelineError::File {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
pub(crate) mod tests {
    use super::*;
    use asefin_actuator::topology::Topology;
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// How many times any pipeline of this test binary computed or imported a modal model.
    pub(crate) static MODAL_BUILDS: AtomicUsize = AtomicUsize::new(0);
    /// Held by every test that builds modes, so the counts of one test are its own.
    pub(crate) static COUNTING: Mutex<()> = Mutex::new(());

    fn reference_fin() -> Pipeline {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/reference-fin.toml");
        Pipeline::from_path(&path).unwrap()
    }

    /// Modes built by `f` (under the counting lock).
    pub(crate) fn modal_builds_of(f: impl FnOnce()) -> usize {
        let _guard = COUNTING.lock().unwrap_or_else(|e| e.into_inner());
        let before = MODAL_BUILDS.load(Ordering::SeqCst);
        f();
        MODAL_BUILDS.load(Ordering::SeqCst) - before
    }

    /// The matched-point iteration (several Mach numbers, each with its own GAF and RFA) solves
    /// the finite-element modes once.
    #[test]
    fn matched_point_iteration_builds_the_modes_once() {
        let builds = modal_builds_of(|| {
            let pipeline = reference_fin();
            let grid = crate::analyses::VelocityGrid::default_for(&pipeline).unwrap();
            let point = crate::analyses::matched_point_flutter(
                &pipeline,
                asefin_analysis::FlutterMethod::StateSpace,
                &grid,
                1e-3,
            )
            .unwrap()
            .point()
            .unwrap();
            assert!(point.iterations >= 2, "{point:?}");
        });
        assert_eq!(builds, 1);
    }

    /// Every stage reuses the modes: the partition, the GAF, the aeroelastic model at two flight
    /// conditions and both coupled topologies.
    #[test]
    fn one_pipeline_builds_the_modes_once() {
        let builds = modal_builds_of(|| {
            let pipeline = reference_fin();
            let flight = pipeline.flight().unwrap();
            pipeline.aeroelastic_at(&flight).unwrap();
            pipeline
                .aeroelastic_at(&FlightCondition::new(flight.density, 100.0).unwrap())
                .unwrap();
            pipeline.topology(Topology::Aem1).unwrap();
            pipeline.topology(Topology::Aem2).unwrap();
            pipeline.topology(Topology::Rigid).unwrap();
        });
        assert_eq!(builds, 1);
    }
}

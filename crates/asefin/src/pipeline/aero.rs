//! The aerodynamic stages of the pipeline: the doublet-lattice boxes, the GAF table of either
//! method (doublet lattice on spline-interpolated box shapes, piston theory on the structure's
//! own shapes), the rigid coefficients and the box pressures.

use super::error::import_error;
use super::{MACH_TOLERANCE, Pipeline, PipelineError, Result, read_imported_json};
use crate::model::Source;
use asefin_aero::dlm::RigidCoefficientTable;
use asefin_aero::section::Aerodynamics;
use asefin_aero::{AeroMethod, AeroModel, GafTable, LiftingSurface};
use asefin_core::Mat;
use asefin_modal::ModalModel;

impl Pipeline {
    /// The fin's planform as a flat lifting surface divided into `[aero] chordwise_panels` ×
    /// `spanwise_panels` (the doublet lattice's boxes, piston theory's integration panels).
    fn planform_surface(&self) -> Result<LiftingSurface> {
        let a = self.aero_section()?;
        Ok(self
            .model
            .fin_planform(a.chordwise_panels, a.spanwise_panels))
    }

    /// The doublet-lattice model of the fin planform (`[fin]` + `[aero]` box counts).
    pub fn aero_model(&self) -> Result<AeroModel> {
        let a = self.aero_section()?;
        let surface = self.planform_surface()?;
        AeroModel::new(vec![surface], a.root_reflection).map_err(|e| match e {
            // The box shape is set by the panel counts: name the one to change.
            asefin_aero::AeroError::BoxAspectRatio {
                aspect_ratio,
                min,
                max,
                ..
            } => {
                let (key, count, advice) = if aspect_ratio > max {
                    ("spanwise_panels", a.spanwise_panels, "more spanwise (or fewer chordwise) boxes")
                } else {
                    ("chordwise_panels", a.chordwise_panels, "more chordwise (or fewer spanwise) boxes")
                };
                self.model
                    .invalid(
                        "aero",
                        key,
                        count,
                        &format!(
                            "expected boxes of aspect ratio (width/chord) between {min} and {max}, these have {aspect_ratio:.3}: use {advice}"
                        ),
                    )
                    .into()
            }
            other => other.into(),
        })
    }

    /// Which aerodynamics the model uses, in words for the outputs: the method's model-file
    /// name and why (`[aero] method`, or chosen by the Mach number), or the imported table.
    pub fn aero_method_label(&self) -> String {
        let Some(a) = self.model.aero.as_ref() else {
            return "no [aero] section".into();
        };
        match a.aerodynamics() {
            Aerodynamics::Imported(source) => {
                format!("imported GAF table (source = \"{}\")", source.name())
            }
            Aerodynamics::Computed(method) => format!(
                "{} at Mach {} ({})",
                method.name(),
                a.mach,
                if a.method.is_some() {
                    "[aero] method"
                } else {
                    "chosen by the Mach number"
                }
            ),
        }
    }

    /// Rigid plunge/pitch lift and hinge-moment coefficients per reduced frequency
    /// (`asefin aero`).
    pub fn rigid_coefficients(&self) -> Result<RigidCoefficientTable> {
        let a = self.aero_section()?;
        if a.method() == AeroMethod::PistonTheory {
            let (grid, slopes) = self.piston_theory_grid()?;
            return Ok(a.piston_theory().rigid_coefficients(
                &grid,
                &slopes,
                a.mach,
                self.reference_semichord()?,
                self.model.fin.hinge_x,
                &a.reduced_frequencies,
            )?);
        }
        if a.method() == AeroMethod::SupersonicLiftingSurface {
            return Ok(a.supersonic_lifting_surface().rigid_coefficients(
                &self.aero_model()?,
                a.mach,
                self.reference_semichord()?,
                self.model.fin.hinge_x,
                &a.reduced_frequencies,
            )?);
        }
        Ok(asefin_aero::dlm::rigid_coefficients(
            &self.aero_model()?,
            a.mach,
            self.reference_semichord()?,
            self.model.fin.hinge_x,
            &a.reduced_frequencies,
        )?)
    }

    /// The GAF table Q(M, k) of all modes (hinge mode first): doublet lattice on the modal
    /// model's shapes, or imported (`[aero] source = "file"`).
    pub fn gaf(&self) -> Result<&GafTable> {
        if let Some(g) = self.gaf.get() {
            return Ok(g);
        }
        let a = self.aero_section()?;
        let modal = self.modal()?;
        if a.source == Source::Compute && modal.grid_ids().is_empty() {
            // A modal file of generalized matrices only: nothing to put a spline on.
            return Err(self
                .model
                .invalid(
                    "aero",
                    "source",
                    "compute",
                    "expected \"file\" or \"op4\": the modes have no grids (generalized matrices only), so there are no mode shapes to compute aerodynamics on",
                )
                .into());
        }
        let table = match a.aerodynamics() {
            Aerodynamics::Computed(AeroMethod::PistonTheory) => {
                self.guard_allocation("aerodynamics", || self.piston_theory_gaf(modal))?
            }
            Aerodynamics::Computed(method) => self.guard_allocation("aerodynamics", || {
                let names: Vec<String> = modal.mode_names().iter().map(|s| s.to_string()).collect();
                let model = self.aero_model()?;
                let b = self.reference_semichord()?;
                if let Some(f) = self.dlm_factors.as_ref().filter(|f| {
                    method == AeroMethod::DoubletLattice
                        && f.matches(&model, a.mach, b, &a.reduced_frequencies)
                }) {
                    // Factors reduced to this grid: Q = Φᵀ R(k) Φ, no spline, no solve.
                    let grid = grid_xy(modal);
                    if let Some(table) =
                        f.compute_gaf_on_grid(&grid, modal.shape_w().as_ref(), &names)
                    {
                        return Ok(table?);
                    }
                    return Ok(f.compute_gaf(&self.box_shapes(&model)?, &names)?);
                }
                let shapes = self.box_shapes(&model)?;
                if method == AeroMethod::SupersonicLiftingSurface {
                    return Ok(a.supersonic_lifting_surface().compute_gaf(
                        &model,
                        &shapes,
                        &names,
                        a.mach,
                        b,
                        &a.reduced_frequencies,
                    )?);
                }
                Ok(method.compute_gaf(
                    &model,
                    &shapes,
                    &names,
                    a.mach,
                    b,
                    &a.reduced_frequencies,
                )?)
            })?,
            Aerodynamics::Imported(Source::File) => {
                let path = self.file_of("aero", a.path.as_deref())?;
                let text = read_imported_json(&path)?;
                let table = GafTable::from_json_str(&text).map_err(|e| import_error(&path, e))?;
                if (table.mach - a.mach).abs() > MACH_TOLERANCE {
                    return Err(self
                        .model
                        .invalid(
                            "aero",
                            "mach",
                            a.mach,
                            &format!(
                                "expected {}, the Mach number of the imported GAF table {} (a table is valid at its own Mach number only)",
                                table.mach,
                                a.path.as_deref().unwrap_or(std::path::Path::new("?")).display(),
                            ),
                        )
                        .into());
                }
                table
            }
            Aerodynamics::Imported(Source::Op4) => self.op4_gaf(modal)?,
            Aerodynamics::Imported(source) => {
                return Err(self
                    .model
                    .invalid(
                        "aero",
                        "source",
                        source.name(),
                        "expected \"compute\", \"file\" or \"op4\"",
                    )
                    .into());
            }
        };
        let n = modal.elastic_count() + 1;
        if table.mode_count() != n {
            return Err(self
                .model
                .invalid(
                    "aero",
                    if a.source == Source::File { "path" } else { "method" },
                    a.path.as_deref().unwrap_or(std::path::Path::new("(computed)")).display(),
                    &format!(
                        "expected a GAF table of the model's {n} modes (hinge + {} elastic), found {} modes",
                        n - 1,
                        table.mode_count()
                    ),
                )
                .into());
        }
        Ok(self.gaf.get_or_init(|| table))
    }

    /// Piston theory on the modal model's own shapes: the integration grid is the planform
    /// divided into `[aero] chordwise_panels` × `spanwise_panels` (2 × 2 Gauss points each),
    /// the shapes come from the plate elements' interpolation, the surface slopes ½∂t/∂x from
    /// `[fin] profile` (none: a flat plate).
    fn piston_theory_gaf(&self, modal: &ModalModel) -> Result<GafTable> {
        let a = self.aero_section()?;
        let (grid, slopes) = self.piston_theory_grid()?;
        let shapes = modal.shapes_at(&grid.points).map_err(|e| match e {
            asefin_modal::ModalError::InvalidModalData { ref field, .. } if field == "elements" => {
                self.model
                    .invalid(
                        "aero",
                        "method",
                        "piston-theory",
                        &format!("expected a modal model with plate elements: {e}"),
                    )
                    .into()
            }
            other => PipelineError::from(other),
        })?;
        let names: Vec<String> = modal.mode_names().iter().map(|s| s.to_string()).collect();
        a.piston_theory()
            .compute_gaf(
                &grid,
                shapes.w.as_ref(),
                shapes.dw_dx.as_ref(),
                &slopes,
                &names,
                a.mach,
                self.reference_semichord()?,
                &a.reduced_frequencies,
            )
            .map_err(|e| match e {
                asefin_aero::AeroError::InvalidPistonTheory {
                    setting: "thickness slope",
                    ref value,
                    expected,
                } => self
                    .model
                    .invalid(
                        "aero",
                        "order",
                        a.order,
                        &format!("{expected}; here {value}"),
                    )
                    .into(),
                other => other.into(),
            })
    }

    /// Piston theory's integration grid on the planform (`[aero] chordwise_panels` ×
    /// `spanwise_panels` panels, 2 × 2 Gauss points each) and the surface slopes ½∂t/∂x of
    /// `[fin] profile` at its points (empty for a flat plate).
    fn piston_theory_grid(&self) -> Result<(asefin_aero::piston::IntegrationGrid, Vec<f64>)> {
        let surface = self.planform_surface()?;
        let grid = asefin_aero::piston::IntegrationGrid::on_surface(&surface)?;
        let slopes: Vec<f64> = match self.section_profile()? {
            Some(profile) => grid
                .points
                .iter()
                .map(|p| 0.5 * profile.thickness_slope(p[0], p[1]))
                .collect(),
            None => Vec::new(),
        };
        Ok((grid, slopes))
    }

    /// The modal model's shapes on the boxes of `model` (the infinite-plate spline of the grid's
    /// x, y positions).
    fn box_shapes(&self, model: &AeroModel) -> Result<asefin_aero::BoxShapes> {
        let modal = self.modal()?;
        Ok(asefin_aero::SurfaceSpline::new(&grid_xy(modal))?
            .box_shapes(model, modal.shape_w().as_ref())?)
    }

    /// Pressure-jump coefficients ΔCp (boxes × modes) of every mode at `reduced_frequency`,
    /// with the box model they belong to (for the ΔCp plots of `asefin gaf`): the doublet
    /// lattice, or the supersonic lifting surface's grid pressures averaged on each box.
    pub fn pressure_distribution(
        &self,
        reduced_frequency: f64,
    ) -> Result<(AeroModel, Mat<asefin_core::c64>)> {
        let a = self.aero_section()?;
        let method = a.method();
        if method == AeroMethod::PistonTheory {
            return Err(self
                .model
                .invalid(
                    "aero",
                    "method",
                    method.name(),
                    "expected \"doublet-lattice\" or \"supersonic-lifting-surface\": box pressures are a lifting-surface result",
                )
                .into());
        }
        let model = self.aero_model()?;
        let shapes = self.box_shapes(&model)?;
        let b = self.reference_semichord()?;
        let delta_cp = if method == AeroMethod::SupersonicLiftingSurface {
            a.supersonic_lifting_surface().pressure_coefficients(
                &model,
                &shapes,
                a.mach,
                b,
                reduced_frequency,
            )?
        } else {
            asefin_aero::dlm::pressure_coefficients(&model, &shapes, a.mach, b, reduced_frequency)?
        };
        Ok((model, delta_cp))
    }
}

/// The (x, y) of the modal model's grid points \[m\]: the points the infinite-plate spline
/// interpolates.
pub(super) fn grid_xy(modal: &ModalModel) -> Vec<[f64; 2]> {
    modal
        .grid_positions()
        .iter()
        .map(|p| [p[0], p[1]])
        .collect()
}

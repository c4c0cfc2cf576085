//! The generalized-matrix model of `[modes] source = "op4"` / `"f06"` and
//! `[aero] source = "op4"`: the model file's keys handed to asefin-nastran's
//! [`asefin_nastran::generalized`], which builds the [`ModalModel`] and [`GafTable`]; its
//! refusals located at the model file's line.

use super::{MACH_TOLERANCE, Pipeline, PipelineError, Result};
use crate::model::Source;
use asefin_aero::GafTable;
use asefin_modal::ModalModel;
use asefin_nastran::NastranError;
use asefin_nastran::generalized::{
    self, GafLayout, GeneralizedGaf, GeneralizedModes, ModesMatrices,
};
use std::path::{Path, PathBuf};

impl Pipeline {
    /// The file of `section.path` resolved against the model file (checked present).
    fn nastran_file(&self, section: &str, path: Option<&Path>) -> Result<PathBuf> {
        let rel = path.ok_or_else(|| {
            self.model
                .invalid(section, "path", "(absent)", "expected a file")
        })?;
        Ok(self.model.resolve(rel))
    }

    /// A refusal of the generalized matrices, located at the model file's key.
    fn located(&self, e: NastranError) -> PipelineError {
        match e {
            NastranError::Input(p) => self.model.located(p).into(),
            NastranError::Modal(e) => e.into(),
            e => e.into(),
        }
    }

    /// The modal model of Nastran's generalized matrices.
    pub(super) fn generalized_modal(&self) -> Result<ModalModel> {
        let modes = &self.model.modes;
        let file = self.nastran_file("modes", modes.path.as_deref())?;
        let matrices = match modes.source {
            Source::F06 => ModesMatrices::F06 {
                table: modes.f06_table.as_deref().unwrap_or("ACTUAL MODES USED"),
            },
            _ => ModesMatrices::Op4 {
                mass: modes.mass.as_deref(),
                stiffness: modes.stiffness.as_deref(),
                damping: modes.damping.as_deref(),
            },
        };
        let spec = GeneralizedModes {
            file: &file,
            path: modes.path.as_deref().unwrap_or(Path::new("")),
            matrices,
            hinge_mode: modes.hinge_mode,
        };
        generalized::modal_model(&spec).map_err(|e| self.located(e))
    }

    /// The GAF table of `[aero] source = "op4"` for `modal`.
    pub(super) fn op4_gaf(&self, modal: &ModalModel) -> Result<GafTable> {
        let a = self.aero_section()?;
        let file = self.nastran_file("aero", a.path.as_deref())?;
        let n = modal.elastic_count() + 1;
        let hinge_mode = self.model.modes.hinge_mode;
        let order = match self.model.modes.source {
            s if s.is_nastran() => {
                generalized::canonical_order(hinge_mode, n - usize::from(hinge_mode.is_none()))
            }
            // Modes of another source: the table's modes in the modal model's order.
            _ => (0..n).map(Some).collect(),
        };
        let deck = a
            .mkaero_bdf
            .as_deref()
            .map(|rel| (rel, self.model.resolve(rel)));
        let layout = match (&a.machs, &deck) {
            (Some(machs), _) => Some(GafLayout::Lists {
                machs,
                reduced_frequencies: &a.reduced_frequencies,
            }),
            (None, Some((path, file))) => Some(GafLayout::Deck { path, file }),
            (None, None) => None,
        };
        let spec = GeneralizedGaf {
            file: &file,
            matrix: a.matrix.as_deref().unwrap_or("QHH"),
            mach: a.mach,
            mach_tolerance: MACH_TOLERANCE,
            layout,
            order: &order,
            reference_semichord: self.reference_semichord()?,
            mode_names: modal.mode_names().iter().map(|s| s.to_string()).collect(),
        };
        generalized::gaf_table(&spec).map_err(|e| self.located(e))
    }
}

//! Serializable reports printed by the `asefin` commands (`--json`), their terminal tables and
//! the CSV tables of their outputs ([`csv`]).
//!
//! The binary stays thin: it parses arguments, calls [`crate::Pipeline`] and one function of
//! this module, and prints.

pub mod csv;
pub mod deck_modes;
mod flutter_json;
pub mod rfa;

pub use deck_modes::{DeckMode, DeckModesReport};
pub use flutter_json::{FlutterConditionJson, FlutterJson};

use asefin_modal::{FinSummary, ModalModel};
use serde::Serialize;
use std::fmt::Write as _;

/// `asefin modes --json`.
#[derive(Debug, Clone, Serialize)]
pub struct ModesReport {
    /// Elastic natural frequencies (transmission output clamped) \[Hz\].
    pub elastic_frequencies_hz: Vec<f64>,
    /// Hinge-mode generalized mass M_cc = mass moment of inertia about the hinge axis [kg·m²].
    pub hinge_inertia: f64,
    /// Total structural mass (plate + point masses; the shaft enters by its inertia) \[kg\].
    pub mass: f64,
    /// Centre of gravity [x, y] of plate and point masses \[m\]: x aft of the root leading
    /// edge, y from the root; `null` for imported modes (no structure).
    pub centre_of_gravity: Option<[f64; 2]>,
    /// Hinge-axis x aft of the root leading edge \[m\] (for the CG's lever arm).
    pub hinge_x: f64,
    /// Generalized mass of each elastic mode scaled to a unit peak |w| \[kg\]
    /// (the mode shapes themselves are mass-normalized: φᵀMφ = 1).
    pub modal_masses_unit_peak: Vec<f64>,
    /// Shaft rotation at the fin root per elastic mode [rad per modal unit].
    pub root_rotation: Vec<f64>,
    /// Inertial coupling M_cs between the hinge mode and each elastic mode [kg·m per modal unit].
    pub hinge_coupling: Vec<f64>,
    /// The structural grid points: id and position (x aft of the root leading edge, y
    /// spanwise, z up) \[m\].
    pub grids: Vec<ReportGrid>,
    /// The elastic mode shapes, one list per mode in the order of `elastic_frequencies_hz`:
    /// the out-of-plane displacement w at each of `grids`, scaled to a unit peak |w| \[-\]
    /// (times √(1 / `modal_masses_unit_peak`) it is the mass-normalized shape in m).
    pub mode_shapes_w_unit_peak: Vec<Vec<f64>>,
}

/// A structural grid point of [`ModesReport::grids`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReportGrid {
    /// Grid id.
    pub id: usize,
    /// Position [x, y, z] \[m\].
    pub position: [f64; 3],
}

impl ModesReport {
    /// The report of a modal model.
    pub fn new(modal: &ModalModel) -> Self {
        let ns = modal.elastic_count();
        let hinge = modal.hinge_mode_index();
        let elastic: Vec<usize> = (0..ns + 1).filter(|&j| j != hinge).collect();
        let unit_peak: Vec<(Vec<f64>, f64)> = elastic
            .iter()
            .map(|&j| modal.shape_w_unit_peak(j))
            .collect();
        let modal_masses_unit_peak = unit_peak
            .iter()
            .map(|(_, peak)| {
                if *peak > 0.0 {
                    1.0 / (peak * peak)
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        let m_cs = modal.m_cs();
        let mode_shapes_w_unit_peak = unit_peak.into_iter().map(|(w, _)| w).collect();
        let grids = modal
            .grid_ids()
            .into_iter()
            .zip(modal.grid_positions())
            .map(|(id, position)| ReportGrid { id, position })
            .collect();
        Self {
            elastic_frequencies_hz: modal.elastic_frequencies_hz().to_vec(),
            hinge_inertia: modal.hinge_inertia(),
            mass: modal.total_mass(),
            centre_of_gravity: None,
            hinge_x: modal.hinge_x(),
            modal_masses_unit_peak,
            root_rotation: modal.root_rotation().to_vec(),
            hinge_coupling: (0..m_cs.ncols()).map(|j| m_cs[(0, j)]).collect(),
            grids,
            mode_shapes_w_unit_peak,
        }
    }

    /// The report with the centre of gravity of the finite-element fin `fin` (absent for
    /// imported modes).
    pub fn with_fin(mut self, fin: Option<&FinSummary>) -> Self {
        self.centre_of_gravity = fin.map(|f| f.centre_of_gravity);
        self
    }

    /// A terminal table.
    pub fn table(&self) -> String {
        let mut s = String::new();
        if self.mass > 0.0 {
            let _ = writeln!(s, "total mass        {:.6} kg", self.mass);
        } else {
            let _ = writeln!(s, "total mass        not known (the modes do not say it)");
        }
        if let Some([x, y]) = self.centre_of_gravity {
            let _ = writeln!(
                s,
                "centre of gravity x = {x:.6} m, y = {y:.6} m (from the root leading edge; {:.6} m aft of the hinge axis)",
                x - self.hinge_x
            );
        }
        let _ = writeln!(s, "hinge inertia M_cc {:.6e} kg·m²", self.hinge_inertia);
        let _ = writeln!(
            s,
            "{:>5} {:>12} {:>16} {:>16} {:>14}",
            "mode", "f [Hz]", "m (unit peak) kg", "root rot. rad", "M_cs"
        );
        for i in 0..self.elastic_frequencies_hz.len() {
            let _ = writeln!(
                s,
                "{:>5} {:>12.3} {:>16.6e} {:>16.6e} {:>14.6e}",
                i + 1,
                self.elastic_frequencies_hz[i],
                self.modal_masses_unit_peak[i],
                self.root_rotation[i],
                self.hinge_coupling[i]
            );
        }
        s
    }
}

//! The generalized-matrix model: the modal model and the GAF table built from Nastran's
//! matrices (`[modes] source = "op4"` / `"f06"`, `[aero] source = "op4"`), the same
//! [`ModalModel`] and [`GafTable`] values the JSON import builds, so every analysis takes them
//! unchanged.
//!
//! - Modes: M, K (and B) of the OP4 file, or the diagonal generalized masses and stiffnesses
//!   of an f06 REAL EIGENVALUES table. `hinge_mode = N` makes column N the rigid hinge mode
//!   ζ_c (canonical column 0; its K and B rows must be zero); without it a placeholder hinge
//!   column is added (mass: the mean of M's diagonal, no coupling, zero aerodynamics), which
//!   every flutter analysis holds, so the flutter problem is exactly the file's n modes. The
//!   model has no grids and no shapes ([`GeneralizedMatrices`]); the elastic frequencies listed are
//!   √(K_jj/M_jj)/2π, and the "total mass" is the sum of M's diagonal (not a physical mass).
//! - GAF: the `matrix` (QHH) matrices in MKAERO order, one per (Mach, k) pair of `machs` ×
//!   `reduced_frequencies` (per Mach, every k) or of the `mkaero_bdf` deck's MKAERO1/MKAERO2
//!   cards; the pairs at `[aero] mach` sorted by k, rows and columns in the modal model's
//!   canonical order. QHH is Nastran's Q per unit dynamic pressure, asefin's convention
//!   (force = q Q(k) ζ, docs/theory.md), taken as is.

use super::{MACH_TOLERANCE, Pipeline, PipelineError, Result};
use crate::model::Source;
use asefin_aero::GafTable;
use asefin_core::{Mat, c64};
use asefin_modal::{GeneralizedMatrices, ModalModel};
use asefin_nastran::{F06, Op4File};
use std::path::{Path, PathBuf};

/// The generalized matrices of the file, in file order (n × n each).
struct Generalized {
    mass: Mat<f64>,
    stiffness: Mat<f64>,
    damping: Mat<f64>,
}

impl Pipeline {
    /// The file of `section.path` resolved against the model file (checked present).
    fn nastran_file(&self, section: &str, path: Option<&Path>) -> Result<PathBuf> {
        let rel = path.ok_or_else(|| {
            self.model
                .invalid(section, "path", "(absent)", "expected a file")
        })?;
        Ok(self.model.resolve(rel))
    }

    /// The OP4 file of `section.path`, its read errors located at that key.
    fn read_op4(&self, section: &str, path: Option<&Path>) -> Result<Op4File> {
        let file = self.nastran_file(section, path)?;
        Op4File::read(&file).map_err(|e| {
            self.model
                .invalid(
                    section,
                    "path",
                    file.display(),
                    &format!("the OP4 file: {e}"),
                )
                .into()
        })
    }

    /// Matrices named `name` (key `section.key`) of `op4`, or the error listing the names the
    /// file has.
    fn op4_named<'a>(
        &self,
        op4: &'a Op4File,
        section: &str,
        key: &str,
        name: &'a str,
    ) -> Result<Vec<&'a asefin_nastran::Op4Matrix>> {
        let found: Vec<_> = op4.all(name).collect();
        if found.is_empty() {
            let mut names: Vec<&str> = op4.matrices.iter().map(|m| m.name.as_str()).collect();
            names.dedup();
            return Err(self
                .model
                .invalid(
                    section,
                    key,
                    name,
                    &format!(
                        "no matrix of this name in the OP4 file (it holds: {})",
                        if names.is_empty() {
                            "none".to_string()
                        } else {
                            names.join(", ")
                        }
                    ),
                )
                .into());
        }
        Ok(found)
    }

    /// M, K, B of `[modes]` (OP4 or f06), checked real and n × n.
    fn generalized_matrices(&self) -> Result<Generalized> {
        let modes = &self.model.modes;
        if modes.source == Source::F06 {
            let file = self.nastran_file("modes", modes.path.as_deref())?;
            let bad = |e: asefin_nastran::NastranError| -> PipelineError {
                self.model
                    .invalid(
                        "modes",
                        "path",
                        file.display(),
                        &format!("the f06 listing: {e}"),
                    )
                    .into()
            };
            let f06 = F06::read(&file).map_err(bad)?;
            let qualifier = modes.f06_table.as_deref().unwrap_or("ACTUAL MODES USED");
            let table = f06.real_eigen_table(qualifier, &file).map_err(bad)?;
            let n = table.rows.len();
            let diag = |v: &dyn Fn(&asefin_nastran::RealEigenRow) -> f64| {
                Mat::from_fn(n, n, |i, j| if i == j { v(&table.rows[i]) } else { 0.0 })
            };
            return Ok(Generalized {
                mass: diag(&|r| r.generalized_mass),
                stiffness: diag(&|r| r.generalized_stiffness),
                damping: Mat::zeros(n, n),
            });
        }
        let op4 = self.read_op4("modes", modes.path.as_deref())?;
        let real = |key: &str, name: &str| -> Result<Mat<f64>> {
            let m = self.op4_named(&op4, "modes", key, name)?[0];
            match m.as_real() {
                Some(r) => Ok(r.clone()),
                None => Err(self
                    .model
                    .invalid(
                        "modes",
                        key,
                        name,
                        "expected a real matrix, the OP4 file's is complex",
                    )
                    .into()),
            }
        };
        let (mass_name, stiffness_name) = match (&modes.mass, &modes.stiffness) {
            (Some(m), Some(k)) => (m.as_str(), k.as_str()),
            _ => {
                return Err(self
                    .model
                    .invalid("modes", "mass", "(absent)", "expected the names of M and K")
                    .into());
            }
        };
        let mass = real("mass", mass_name)?;
        let n = mass.nrows();
        let mut checked = vec![("mass", mass_name, &mass)];
        let stiffness = real("stiffness", stiffness_name)?;
        let damping = match &modes.damping {
            Some(name) => Some((name.as_str(), real("damping", name)?)),
            None => None,
        };
        checked.push(("stiffness", stiffness_name, &stiffness));
        if let Some((name, b)) = &damping {
            checked.push(("damping", name, b));
        }
        for (key, name, m) in checked {
            if m.nrows() != n || m.ncols() != n || n == 0 {
                return Err(self
                    .model
                    .invalid(
                        "modes",
                        key,
                        name,
                        &format!(
                            "expected a square {n} x {n} matrix (M is {} x {}), found {} x {}",
                            mass.nrows(),
                            mass.ncols(),
                            m.nrows(),
                            m.ncols()
                        ),
                    )
                    .into());
            }
        }
        Ok(Generalized {
            damping: damping.map_or_else(|| Mat::zeros(n, n), |d| d.1),
            mass,
            stiffness,
        })
    }

    /// For canonical mode i (hinge first), the file column it is (`None`: the placeholder
    /// hinge of a pure flutter model), for `n_file` file modes.
    fn generalized_order(&self, n_file: usize) -> Vec<Option<usize>> {
        match self.model.modes.hinge_mode {
            Some(h) => std::iter::once(h - 1)
                .chain((0..n_file).filter(|&j| j != h - 1))
                .map(Some)
                .collect(),
            None => std::iter::once(None).chain((0..n_file).map(Some)).collect(),
        }
    }

    /// The modal model of Nastran's generalized matrices (module docs).
    pub(super) fn generalized_modal(&self) -> Result<ModalModel> {
        let g = self.generalized_matrices()?;
        let n_file = g.mass.nrows();
        if n_file == 0 {
            let path = self.model.modes.path.as_deref().unwrap_or(Path::new(""));
            return Err(self
                .model
                .invalid(
                    "modes",
                    "path",
                    path.display(),
                    "expected at least one mode, found none",
                )
                .into());
        }
        if let Some(h) = self.model.modes.hinge_mode.filter(|&h| h > n_file) {
            return Err(self
                .model
                .invalid(
                    "modes",
                    "hinge_mode",
                    h,
                    &format!("expected a mode number from 1 to {n_file} (the matrices' order)"),
                )
                .into());
        }
        check_mass(&g.mass).map_err(|reason| {
            let (key, value) = match &self.model.modes.mass {
                Some(name) => ("mass", name.clone()),
                None => (
                    "path",
                    self.model
                        .modes
                        .path
                        .as_deref()
                        .map_or(String::new(), |p| p.display().to_string()),
                ),
            };
            PipelineError::from(self.model.invalid(
                "modes",
                key,
                value,
                &format!("the generalized mass matrix: {reason}"),
            ))
        })?;
        let order = self.generalized_order(n_file);
        let n = order.len();
        let placeholder_mass = (0..n_file).map(|i| g.mass[(i, i)]).sum::<f64>() / n_file as f64;
        // Canonical order: the hinge (the placeholder's mass on its diagonal) first.
        let canonical = |m: &Mat<f64>, fill: f64| {
            Mat::from_fn(n, n, |i, j| match (order[i], order[j]) {
                (Some(a), Some(b)) => m[(a, b)],
                (None, None) => fill,
                _ => 0.0,
            })
        };
        let name = |i: usize| match (order[i], self.model.modes.hinge_mode) {
            (None, _) => "hinge (placeholder)".to_string(),
            (Some(j), Some(h)) if j + 1 == h => format!("hinge (mode {h})"),
            (Some(j), _) => format!("mode {}", j + 1),
        };
        let matrices = GeneralizedMatrices {
            mode_names: (0..n).map(name).collect(),
            mass: canonical(&g.mass, placeholder_mass),
            stiffness: canonical(&g.stiffness, 0.0),
            damping: canonical(&g.damping, 0.0),
            hinge_mode: 0,
            total_mass: (0..n_file).map(|i| g.mass[(i, i)]).sum(),
        };
        ModalModel::from_generalized(matrices).map_err(|e| self.generalized_modal_error(e))
    }

    /// An inconsistency of the imported matrices, located at the key that names them.
    fn generalized_modal_error(&self, e: asefin_modal::ModalError) -> PipelineError {
        let modes = &self.model.modes;
        let asefin_modal::ModalError::InvalidModalData { field, reason } = &e else {
            return e.into();
        };
        let (key, value) = match field.as_str() {
            _ if reason.contains("hinge row") => (
                "hinge_mode",
                modes.hinge_mode.map_or(String::new(), |h| h.to_string()),
            ),
            "mass" => ("mass", modes.mass.clone().unwrap_or_default()),
            "stiffness" => ("stiffness", modes.stiffness.clone().unwrap_or_default()),
            "damping" => ("damping", modes.damping.clone().unwrap_or_default()),
            _ => return e.into(),
        };
        let (key, value) = if modes.source == Source::F06 && key != "hinge_mode" {
            (
                "path",
                modes
                    .path
                    .as_deref()
                    .map_or(String::new(), |p| p.display().to_string()),
            )
        } else {
            (key, value)
        };
        self.model
            .invalid(
                "modes",
                key,
                value,
                &format!("the generalized {field} matrix: {reason}"),
            )
            .into()
    }

    /// The GAF table of `[aero] source = "op4"` for `modal` (module docs).
    pub(super) fn op4_gaf(&self, modal: &ModalModel) -> Result<GafTable> {
        let a = self.aero_section()?;
        let op4 = self.read_op4("aero", a.path.as_deref())?;
        let name = a.matrix.as_deref().unwrap_or("QHH");
        let matrices = self.op4_named(&op4, "aero", "matrix", name)?;
        let n = modal.elastic_count() + 1;
        let order = match self.model.modes.source {
            s if s.is_nastran() => {
                self.generalized_order(n - usize::from(self.model.modes.hinge_mode.is_none()))
            }
            // Modes of another source: the table's modes in the modal model's order.
            _ => (0..n).map(Some).collect(),
        };
        let n_file = order.iter().flatten().count();
        if let Some(q) = matrices
            .iter()
            .find(|q| q.nrows() != n_file || q.ncols() != n_file)
        {
            return Err(self
                .model
                .invalid(
                    "aero",
                    "matrix",
                    name,
                    &format!(
                        "expected {n_file} x {n_file} matrices (the modes' order), found {} x {} (line {} of the OP4 file)",
                        q.nrows(),
                        q.ncols(),
                        q.line
                    ),
                )
                .into());
        }
        let (pairs, layout_key) = self.op4_pairs(a)?;
        if pairs.len() != matrices.len() {
            return Err(self
                .model
                .invalid(
                    "aero",
                    layout_key,
                    format!("({} (Mach, k) pairs)", pairs.len()),
                    &format!(
                        "expected one (Mach, k) pair per {name} matrix: the OP4 file holds {}",
                        matrices.len()
                    ),
                )
                .into());
        }
        let mut at: Vec<(f64, &asefin_nastran::Op4Matrix)> = pairs
            .iter()
            .zip(&matrices)
            .filter(|((m, _), _)| (m - a.mach).abs() <= MACH_TOLERANCE)
            .map(|((_, k), q)| (*k, *q))
            .collect();
        if at.is_empty() {
            let mut machs: Vec<f64> = pairs.iter().map(|p| p.0).collect();
            machs.sort_by(f64::total_cmp);
            machs.dedup();
            return Err(self
                .model
                .invalid(
                    "aero",
                    "mach",
                    a.mach,
                    &format!("expected one of the Mach numbers of the {name} table: {machs:?}"),
                )
                .into());
        }
        at.sort_by(|x, y| x.0.total_cmp(&y.0));
        if let Some(w) = at
            .windows(2)
            .find(|w| w[1].0 - w[0].0 <= 1e-12 * w[1].0.abs())
        {
            return Err(self
                .model
                .invalid(
                    "aero",
                    layout_key,
                    format!("(k = {} twice at Mach {})", w[0].0, a.mach),
                    "expected distinct reduced frequencies at each Mach number",
                )
                .into());
        }
        let zero = c64::new(0.0, 0.0);
        let table = GafTable {
            mach: a.mach,
            reference_semichord: self.reference_semichord()?,
            reduced_frequencies: at.iter().map(|x| x.0).collect(),
            mode_names: modal.mode_names().iter().map(|s| s.to_string()).collect(),
            matrices: at
                .iter()
                .map(|(_, q)| {
                    let q = q.to_complex();
                    Mat::from_fn(n, n, |i, j| match (order[i], order[j]) {
                        (Some(r), Some(c)) => q[(r, c)],
                        _ => zero,
                    })
                })
                .collect(),
        };
        table.validate().map_err(|e| {
            PipelineError::from(self.model.invalid("aero", "matrix", name, &e.to_string()))
        })?;
        Ok(table)
    }

    /// The (Mach, k) pairs of the OP4 layout and the key that gives them.
    fn op4_pairs(&self, a: &crate::model::AeroSection) -> Result<(Vec<(f64, f64)>, &'static str)> {
        if let Some(machs) = &a.machs {
            let pairs = machs
                .iter()
                .flat_map(|&m| a.reduced_frequencies.iter().map(move |&k| (m, k)))
                .collect();
            return Ok((pairs, "machs"));
        }
        let rel = a.mkaero_bdf.as_deref().ok_or_else(|| {
            self.model
                .invalid("aero", "machs", "(absent)", "expected machs or mkaero_bdf")
        })?;
        let path = self.model.resolve(rel);
        let bad = |e: asefin_nastran::NastranError| -> PipelineError {
            self.model
                .invalid(
                    "aero",
                    "mkaero_bdf",
                    rel.display(),
                    &format!("the deck: {e}"),
                )
                .into()
        };
        let deck = asefin_nastran::Deck::read(&path).map_err(bad)?;
        let pairs = asefin_nastran::bulk::mkaero_deck_pairs(&deck).map_err(bad)?;
        if pairs.is_empty() {
            return Err(self
                .model
                .invalid(
                    "aero",
                    "mkaero_bdf",
                    rel.display(),
                    "the deck has no MKAERO1 or MKAERO2 card",
                )
                .into());
        }
        Ok((pairs, "mkaero_bdf"))
    }
}

/// Why `mass` is not a generalized mass matrix (symmetric to 1e-9 relative, positive
/// definite), if it is not.
fn check_mass(mass: &Mat<f64>) -> std::result::Result<(), String> {
    let asymmetry = asefin_core::linalg::asymmetry(mass.as_ref());
    if asymmetry > 1e-9 {
        return Err(format!(
            "not symmetric (relative asymmetry {asymmetry:.3e})"
        ));
    }
    asefin_core::linalg::Cholesky::factor(mass.as_ref(), "mass")
        .map(|_| ())
        .map_err(|_| "not positive definite".to_string())
}

//! The free-vibration modes of a [`GridModel`]: K φ = ω² M φ on its free components, shifted
//! when K is singular (module docs of [`super`]), shapes expanded to every g-set component.

use super::constraints::Relations;
use super::{COMPONENTS, GridModel};
use crate::error::{ModalError, Result};
use crate::structure::{EigenSolver, lowest_modes};
use asefin_core::{Mat, MatRef};

/// The lowest modes of a [`GridModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct GridModes {
    /// ω² of each mode, ascending \[rad²/s²\]; rigid-body modes are ≈ 0 (to rounding, either
    /// sign).
    pub eigenvalues: Vec<f64>,
    /// Mode shapes as columns over the g-set (row [`GridModel::dof`]: six components per grid,
    /// in the grid's displacement axes; held components 0), mass-normalized φᵀ M φ = 1
    /// [m or rad per √kg].
    pub shapes: Mat<f64>,
    /// The shift σ of the pencil (K − σ M) that was solved \[rad²/s²\]; 0 when K is positive
    /// definite on the free components.
    pub shift: f64,
    /// Free components with neither stiffness nor mass, held before solving (Nastran's
    /// AUTOSPC), as (0-based grid, component 1–6).
    pub auto_held: Vec<super::Component>,
}

impl GridModes {
    /// Natural frequencies f = √max(ω², 0) / 2π \[Hz\].
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.eigenvalues
            .iter()
            .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// Number of modes whose |ω²| is below `tolerance` times the largest |ω²| found, or below
    /// 10⁻⁶ |σ| (rigid-body modes) [-].
    pub fn rigid_body_count(&self, tolerance: f64) -> usize {
        let largest = self.eigenvalues.iter().fold(0.0f64, |m, l| m.max(l.abs()));
        let floor = (tolerance * largest).max(1e-6 * self.shift.abs());
        self.eigenvalues.iter().filter(|l| l.abs() <= floor).count()
    }
}

/// Shift of the pencil for a singular K, relative to tr K / tr M.
const RELATIVE_SHIFT: f64 = 1e-6;

impl GridModel {
    /// The lowest `count` modes (fewer when the free components with mass are fewer), module
    /// docs for the method.
    ///
    /// # Errors
    /// [`ModalError::InvalidCount`] for `count` = 0 or a model with no free component;
    /// [`ModalError::InvalidModalData`] naming a free component with neither stiffness nor mass
    /// when [`GridModel::set_auto_hold`] is off, or the constraint errors of [`GridModel::free_matrices`]; [`ModalError::Mechanism`]
    /// when K − σ M is still singular.
    pub fn modes(&self, count: usize) -> Result<GridModes> {
        let relations = Relations::new(self)?;
        let (k, m) = self.assemble(&relations);
        let singular: Vec<super::Component> = relations
            .free
            .iter()
            .enumerate()
            .filter(|&(i, _)| {
                (0..relations.free.len()).all(|j| k[(i, j)] == 0.0 && m[(i, j)] == 0.0)
            })
            .map(|(_, c)| *c)
            .collect();
        if let Some(&(g, c)) = singular.first()
            && !self.auto_hold
        {
            return Err(ModalError::InvalidModalData {
                field: format!("grid {} component {c}", g + 1),
                reason: "has neither stiffness nor mass (a mechanism): hold it by a single-point constraint or connect it".into(),
            });
        }
        if !singular.is_empty() {
            let mut held = self.clone();
            held.fixed.extend(singular.iter().copied());
            held.auto_hold = false;
            let mut modes = held.modes(count)?;
            modes.auto_held = singular;
            return Ok(modes);
        }
        let n = relations.free.len();
        if count == 0 || n == 0 {
            return Err(ModalError::InvalidCount {
                field: if n == 0 {
                    "free components".into()
                } else {
                    "mode count".into()
                },
                value: if n == 0 { n } else { count },
                expected: "at least one".into(),
            });
        }
        let with_mass = (0..n).filter(|&i| m[(i, i)] > 0.0).count();
        let count = count.min(with_mass.max(1));
        let (lambdas, vectors, shift) =
            match lowest_modes(k.as_ref(), m.as_ref(), count, EigenSolver::Auto) {
                Ok((l, v)) => (l, v, 0.0),
                Err(ModalError::Mechanism { .. }) => {
                    let trace_k: f64 = (0..n).map(|i| k[(i, i)]).sum();
                    let trace_m: f64 = (0..n).map(|i| m[(i, i)]).sum();
                    let sigma = -RELATIVE_SHIFT * trace_k / trace_m;
                    let shifted = Mat::from_fn(n, n, |i, j| k[(i, j)] - sigma * m[(i, j)]);
                    let (l, v) =
                        lowest_modes(shifted.as_ref(), m.as_ref(), count, EigenSolver::Auto)?;
                    (l.into_iter().map(|l| l + sigma).collect(), v, sigma)
                }
                Err(e) => return Err(e),
            };
        Ok(GridModes {
            eigenvalues: lambdas,
            shapes: self.expand(&relations, vectors.as_ref()),
            shift,
            auto_held: Vec::new(),
        })
    }

    /// K and M on the free components of `relations`.
    pub(super) fn assemble(&self, relations: &Relations) -> (Mat<f64>, Mat<f64>) {
        let n = relations.free.len();
        let mut k = Mat::<f64>::zeros(n, n);
        let mut m = Mat::<f64>::zeros(n, n);
        for e in &self.elements {
            let rows: Vec<_> = e
                .components
                .iter()
                .map(|&c| {
                    if e.in_displacement_axes {
                        relations.local(GridModel::dof(c)).clone()
                    } else {
                        relations.basic_component(self, c)
                    }
                })
                .collect();
            let target = if e.stiffness { &mut k } else { &mut m };
            let d = e.components.len();
            for (i, ri) in rows.iter().enumerate() {
                for (j, rj) in rows.iter().enumerate() {
                    let v = e.values[i * d + j];
                    if v == 0.0 {
                        continue;
                    }
                    for &(p, a) in ri {
                        for &(q, b) in rj {
                            target[(p, q)] += a * v * b;
                        }
                    }
                }
            }
        }
        (k, m)
    }

    /// Free-component vectors (columns) expanded to every g-set component.
    fn expand(&self, relations: &Relations, free: MatRef<'_, f64>) -> Mat<f64> {
        let rows = self.grid_count() * COMPONENTS;
        let mut out = Mat::<f64>::zeros(rows, free.ncols());
        for d in 0..rows {
            for &(i, a) in relations.local(d) {
                for c in 0..free.ncols() {
                    out[(d, c)] += a * free[(i, c)];
                }
            }
        }
        out
    }
}

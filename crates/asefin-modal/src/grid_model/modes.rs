//! The free-vibration modes of a [`GridModel`]: K φ = ω² M φ on its free components, shifted
//! when K is singular (module docs of [`super`]), shapes expanded to every g-set component.

use super::constraints::Relations;
use super::{COMPONENTS, GridModel};
use crate::error::{ModalError, Result};
use crate::structure::{EigenSolver, lowest_modes};
use asefin_core::linalg::{SparseSymmetric, sparse_lowest_modes};
use asefin_core::{CoreError, Mat, MatRef};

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
    /// Free components their grid's stiffness does not hold, held before solving (Nastran's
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

/// Ratio to the largest eigenvalue of a grid's 3 × 3 stiffness block below which a direction
/// is singular (Nastran's EPZERO default).
const SINGULAR_RATIO: f64 = 1e-8;

/// The free components that a grid's own stiffness does not hold, as Nastran's AUTOSPC finds
/// them: for each grid, the 3 × 3 blocks of K on its free translations and on its free
/// rotations; each eigenvector of an eigenvalue below [`SINGULAR_RATIO`] times the block's
/// largest (every direction of a zero block) holds the component it points along most.
fn singular_components(relations: &Relations, k: &[Entry]) -> Result<Vec<super::Component>> {
    let mut by_grid: std::collections::BTreeMap<(usize, bool), Vec<usize>> = Default::default();
    for (i, &(g, c)) in relations.free.iter().enumerate() {
        by_grid.entry((g, c > 3)).or_default().push(i);
    }
    // Each free component's block and its place in it; the blocks summed from the entries.
    let mut place = vec![(0usize, 0usize); relations.free.len()];
    let mut blocks: Vec<Mat<f64>> = Vec::with_capacity(by_grid.len());
    for (b, idx) in by_grid.values().enumerate() {
        for (a, &i) in idx.iter().enumerate() {
            place[i] = (b, a);
        }
        blocks.push(Mat::zeros(idx.len(), idx.len()));
    }
    for &(i, j, v) in k {
        let ((bi, ai), (bj, aj)) = (place[i], place[j]);
        if bi == bj {
            blocks[bi][(ai, aj)] += v;
        }
    }
    let mut out = Vec::new();
    for (idx, block) in by_grid.values().zip(&blocks) {
        let eig = asefin_core::linalg::symmetric_eigen(block.as_ref(), "grid stiffness block")?;
        let largest = eig.eigenvalues.iter().fold(0.0f64, |m, l| m.max(l.abs()));
        let mut held: Vec<usize> = Vec::new();
        for (j, &l) in eig.eigenvalues.iter().enumerate() {
            if largest > 0.0 && l.abs() > SINGULAR_RATIO * largest {
                continue;
            }
            let along = (0..idx.len())
                .filter(|a| !held.contains(a))
                .max_by(|&a, &b| {
                    eig.eigenvectors[(a, j)]
                        .abs()
                        .total_cmp(&eig.eigenvectors[(b, j)].abs())
                });
            if let Some(a) = along {
                held.push(a);
            }
        }
        out.extend(held.into_iter().map(|a| relations.free[idx[a]]));
    }
    out.sort_unstable();
    Ok(out)
}

/// A (row, column, value) entry of K or M on the free components.
type Entry = (usize, usize, f64);

/// Above this many free components the modes come from the sparse solver (the dense
/// decompositions grow as n³ in time and n² in memory: 3000 components take about 2 s).
pub const SPARSE_MIN_FREE: usize = 3000;

/// The dense n × n matrix of `entries`, duplicates summed.
fn dense(n: usize, entries: &[Entry]) -> Mat<f64> {
    let mut a = Mat::<f64>::zeros(n, n);
    for &(i, j, v) in entries {
        a[(i, j)] += v;
    }
    a
}

/// Shift of the pencil for a singular K, relative to tr K / tr M.
const RELATIVE_SHIFT: f64 = 1e-6;

impl GridModel {
    /// The lowest `count` modes (fewer when the free components with mass are fewer), module
    /// docs for the method.
    ///
    /// # Errors
    /// [`ModalError::InvalidCount`] for `count` = 0 or a model with no free component;
    /// [`ModalError::InvalidModalData`] naming a free component without stiffness at its grid
    /// when [`GridModel::set_auto_hold`] is off, or the constraint errors of [`GridModel::free_matrices`]; [`ModalError::Mechanism`]
    /// when K − σ M is still singular.
    pub fn modes(&self, count: usize) -> Result<GridModes> {
        let relations = Relations::new(self)?;
        let (k, m) = self.assemble_entries(&relations);
        let singular = singular_components(&relations, &k)?;
        if let Some(&(g, c)) = singular.first()
            && !self.auto_hold
        {
            return Err(ModalError::InvalidModalData {
                field: format!("grid {} component {c}", g + 1),
                reason: "has no stiffness at its grid (a mechanism): hold it by a single-point constraint or connect it".into(),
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
        let mut mass_diagonal = vec![0.0; n];
        for &(i, j, v) in &m {
            if i == j {
                mass_diagonal[i] += v;
            }
        }
        let with_mass = mass_diagonal.iter().filter(|&&d| d > 0.0).count();
        let count = count.min(with_mass.max(1));
        let sparse = match self.solver {
            super::ModeSolver::Auto => n > SPARSE_MIN_FREE,
            super::ModeSolver::Dense => false,
            super::ModeSolver::Sparse => true,
        };
        if sparse {
            return self.sparse_modes(&relations, &k, &m, count);
        }
        let (k, m) = (dense(n, &k), dense(n, &m));
        // Unshifted first; a singular K (a mechanism, or pivots lost to rounding) shifted.
        let singular_k = |e: &ModalError| {
            matches!(
                e,
                ModalError::Mechanism { .. } | ModalError::StiffnessConditioning { .. }
            )
        };
        let solve = |count: usize| -> Result<(Vec<f64>, Mat<f64>, f64)> {
            match lowest_modes(k.as_ref(), m.as_ref(), count, EigenSolver::Auto) {
                Ok((l, v)) => Ok((l, v, 0.0)),
                Err(e) if singular_k(&e) => {
                    let trace_k: f64 = (0..n).map(|i| k[(i, i)]).sum();
                    let trace_m: f64 = (0..n).map(|i| m[(i, i)]).sum();
                    let sigma = -RELATIVE_SHIFT * trace_k / trace_m;
                    let shifted = Mat::from_fn(n, n, |i, j| k[(i, j)] - sigma * m[(i, j)]);
                    let (l, v) =
                        lowest_modes(shifted.as_ref(), m.as_ref(), count, EigenSolver::Auto)?;
                    Ok((l.into_iter().map(|l| l + sigma).collect(), v, sigma))
                }
                Err(e) => Err(e),
            }
        };
        // M may have a lower rank than its non-zero diagonal (a CONM2 offset without inertia):
        // the modes past its rank are massless (μ = 0 in the inverse form), so fewer are
        // returned.
        let mut count = count;
        let (lambdas, vectors, shift) = loop {
            match solve(count) {
                Err(
                    ModalError::StiffnessConditioning { index, .. }
                    | ModalError::Mechanism { index, .. },
                ) if index > 1 && index <= count => {
                    count = index - 1;
                }
                other => break other?,
            }
        };
        Ok(GridModes {
            eigenvalues: lambdas,
            shapes: self.expand(&relations, vectors.as_ref()),
            shift,
            auto_held: Vec::new(),
        })
    }

    /// The lowest `count` modes of the free components by the sparse shift-invert Lanczos of
    /// asefin-core (above [`SPARSE_MIN_FREE`] free components).
    fn sparse_modes(
        &self,
        relations: &Relations,
        k: &[Entry],
        m: &[Entry],
        count: usize,
    ) -> Result<GridModes> {
        let n = relations.free.len();
        let k = SparseSymmetric::from_entries(n, k, "stiffness matrix")?;
        let m = SparseSymmetric::from_entries(n, m, "mass matrix")?;
        let modes = sparse_lowest_modes(&k, &m, count).map_err(|e| match e {
            CoreError::NotPositiveDefinite { .. } => ModalError::Mechanism {
                index: 1,
                eigenvalue: 0.0,
            },
            other => ModalError::Core(other),
        })?;
        Ok(GridModes {
            eigenvalues: modes.eigenvalues,
            shapes: self.expand(relations, modes.vectors.as_ref()),
            shift: modes.shift,
            auto_held: Vec::new(),
        })
    }

    /// K and M on the free components of `relations` (dense).
    pub(super) fn assemble(&self, relations: &Relations) -> (Mat<f64>, Mat<f64>) {
        let n = relations.free.len();
        let (k, m) = self.assemble_entries(relations);
        (dense(n, &k), dense(n, &m))
    }

    /// K and M on the free components of `relations` as (row, column, value) entries,
    /// duplicates not summed.
    fn assemble_entries(&self, relations: &Relations) -> (Vec<Entry>, Vec<Entry>) {
        let mut k = Vec::new();
        let mut m = Vec::new();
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
                            target.push((p, q, a * v * b));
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

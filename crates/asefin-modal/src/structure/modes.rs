//! The elastic modes of the fin with the transmission output clamped (K φ = ω² M φ, paper
//! eq 2 with F = 0), by the dense inverse-form decomposition or by subspace iteration
//! ([`asefin_core::linalg::subspace_iteration`]), and the reduced modal model: the hinge mode
//! φ_c plus the elastic modes φ_s, with M_cc, M_cs, K_ss and C_ss of eqs 1–6.

use super::FinStructure;
use crate::error::{ModalError, Result};
use crate::model::{ElementQuad, GridPoint, GridShape, ModalModel, ModalModelFile, SCHEMA};
use asefin_core::geometry::to_rows;
use asefin_core::linalg::{self, SubspaceOptions};
use asefin_core::{CoreError, Mat, MatRef};

/// Eigen-solver for the elastic modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EigenSolver {
    /// Dense for small problems, subspace iteration above ~1000 DOFs.
    #[default]
    Auto,
    /// Full dense generalized eigen-decomposition (all modes).
    Dense,
    /// Subspace iteration with Rayleigh–Ritz (Bathe): only the lowest modes.
    SubspaceIteration,
}

/// Above this many elastic DOFs [`EigenSolver::Auto`] uses subspace iteration.
const AUTO_SUBSPACE_MIN_DOFS: usize = 1000;

/// A K that is not positive definite is a mechanism (eigenvalue 1 reported as 0); other
/// linear-algebra failures pass through.
fn mechanism_or_core(e: CoreError) -> ModalError {
    match e {
        CoreError::NotPositiveDefinite { .. } => ModalError::Mechanism {
            index: 1,
            eigenvalue: 0.0,
        },
        other => ModalError::Core(other),
    }
}

/// Lowest `count` eigenpairs of K φ = λ M φ by the full dense decomposition of the inverse
/// form M φ = μ K φ, μ = 1/λ: the wanted lowest λ are the largest μ, computed to full
/// relative accuracy even though the rotary inertia ρt³/12 makes M (and the spectrum of
/// M⁻¹K) very ill-conditioned for thin plates. Vectors mass-normalized.
fn lowest_modes_dense(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    count: usize,
) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = k.nrows();
    let eig = linalg::symmetric_generalized_eigen(m, k).map_err(mechanism_or_core)?;
    let mu_max = eig.eigenvalues.last().copied().unwrap_or(0.0);
    let mut vectors = Mat::<f64>::zeros(n, count);
    let mut lambdas = Vec::with_capacity(count);
    for c in 0..count {
        let col = n - 1 - c;
        let mu = eig.eigenvalues[col];
        if !(mu > 1e-14 * mu_max && mu > 0.0) {
            return Err(ModalError::Mechanism {
                index: c + 1,
                eigenvalue: 1.0 / mu,
            });
        }
        // φᵀKφ = 1 ⇒ φᵀMφ = μ: rescale by 1/√μ for mass normalization.
        let scale = 1.0 / mu.sqrt();
        for i in 0..n {
            vectors[(i, c)] = eig.eigenvectors[(i, col)] * scale;
        }
        lambdas.push(1.0 / mu);
    }
    Ok((lambdas, vectors))
}

/// Lowest `options.count` eigenpairs of K φ = λ M φ (K positive definite) by core's subspace
/// iteration (Bathe, *Finite Element Procedures* §11.6); a non-positive Ritz value or a K that
/// is not positive definite is a mechanism. Vectors mass-normalized.
fn lowest_modes_subspace(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    options: &SubspaceOptions,
) -> Result<(Vec<f64>, Mat<f64>)> {
    let modes = linalg::subspace_iteration(k, m, options).map_err(|e| match e {
        CoreError::NonPositiveEigenvalue {
            index, eigenvalue, ..
        } => ModalError::Mechanism { index, eigenvalue },
        CoreError::NoConvergence { .. } => ModalError::Core(CoreError::NoConvergence {
            what: "subspace iteration for the elastic modes".into(),
        }),
        other => mechanism_or_core(other),
    })?;
    Ok((modes.eigenvalues, modes.eigenvectors))
}

impl FinStructure {
    /// The `count` lowest elastic modes with the transmission output clamped: eigenvalues
    /// ω² [rad²/s²] and the mass-normalized shapes over all independent DOFs (θ_b row zero),
    /// each signed so that its largest |w| at a grid is positive. Uses
    /// [`EigenSolver::Auto`].
    ///
    /// # Errors
    /// [`ModalError::InvalidCount`] naming `modes.count` when more modes are asked than the
    /// structure has, [`ModalError::Mechanism`] for a non-positive eigenvalue, and linear
    /// algebra failures.
    pub fn elastic_modes(&self, count: usize) -> Result<(Vec<f64>, Mat<f64>)> {
        self.elastic_modes_with(count, EigenSolver::Auto)
    }

    /// As [`FinStructure::elastic_modes`] with an explicit eigen-solver.
    ///
    /// # Errors
    /// As [`FinStructure::elastic_modes`]; [`ModalError::Core`] with `NoConvergence` if the
    /// subspace iteration does not converge.
    pub fn elastic_modes_with(
        &self,
        count: usize,
        solver: EigenSolver,
    ) -> Result<(Vec<f64>, Mat<f64>)> {
        let ne = self.base_dof();
        if count > ne {
            return Err(ModalError::InvalidCount {
                field: "modes.count".into(),
                value: count,
                expected: format!("at most {ne} (the elastic degrees of freedom of this mesh)"),
            });
        }
        let k = self.stiffness.as_ref().submatrix(0, 0, ne, ne);
        let m = self.mass.as_ref().submatrix(0, 0, ne, ne);
        let options = SubspaceOptions::new(count, ne);
        let subspace = options.subspace_size;
        let use_subspace = match solver {
            EigenSolver::Dense => false,
            EigenSolver::SubspaceIteration => subspace < ne,
            EigenSolver::Auto => ne > AUTO_SUBSPACE_MIN_DOFS && 3 * subspace < ne,
        };
        let (lambdas, vectors) = if use_subspace {
            lowest_modes_subspace(k, m, &options)?
        } else {
            lowest_modes_dense(k, m, count)?
        };
        let mut phi = Mat::<f64>::zeros(ne + 1, count);
        let mut q = vec![0.0; ne + 1];
        for c in 0..count {
            for i in 0..ne {
                q[i] = vectors[(i, c)];
            }
            let w = self.grid_displacements(&q);
            let peak = w
                .iter()
                .map(|d| d[0])
                .fold(0.0_f64, |a, b| if b.abs() > a.abs() { b } else { a });
            let sign = if peak < 0.0 { -1.0 } else { 1.0 };
            for i in 0..ne {
                phi[(i, c)] = sign * q[i];
            }
        }
        Ok((lambdas, phi))
    }

    /// The reduced modal model: hinge mode + `count` elastic modes, modal damping ratio ζ
    /// (C_ss = diag(2 ζ ω_i)).
    ///
    /// # Errors
    /// [`ModalError::InvalidParameter`] naming `modes.damping_ratio` unless 0 ≤ ζ < 1; as
    /// [`FinStructure::elastic_modes`].
    pub fn modal_model(&self, count: usize, damping_ratio: f64) -> Result<ModalModel> {
        self.modal_model_with(count, damping_ratio, EigenSolver::Auto)
    }

    /// As [`FinStructure::modal_model`] with an explicit eigen-solver.
    ///
    /// # Errors
    /// As [`FinStructure::modal_model`].
    pub fn modal_model_with(
        &self,
        count: usize,
        damping_ratio: f64,
        solver: EigenSolver,
    ) -> Result<ModalModel> {
        if !(damping_ratio.is_finite() && (0.0..1.0).contains(&damping_ratio)) {
            return Err(ModalError::InvalidParameter {
                field: "modes.damping_ratio".into(),
                value: damping_ratio,
                expected: "0 <= damping_ratio < 1".into(),
            });
        }
        let (lambdas, phi_s) = self.elastic_modes_with(count, solver)?;
        let n = self.dof_count();
        let phi_c = Mat::from_fn(n, 1, {
            let hinge = self.hinge_mode();
            move |i, _| hinge[i]
        });
        let nm = count + 1;
        let mut basis = Mat::<f64>::zeros(n, nm);
        basis.as_mut().col_mut(0).copy_from(phi_c.col(0));
        basis
            .as_mut()
            .submatrix_mut(0, 1, n, count)
            .copy_from(phi_s.as_ref());
        let m_basis = self.mass.as_ref() * basis.as_ref();
        let k_basis = self.stiffness.as_ref() * basis.as_ref();
        let m_modal_raw = basis.as_ref().transpose() * m_basis.as_ref();
        let k_modal_raw = basis.as_ref().transpose() * k_basis.as_ref();
        let sym = |a: &Mat<f64>, i: usize, j: usize| 0.5 * (a[(i, j)] + a[(j, i)]);
        let m_modal = Mat::from_fn(nm, nm, |i, j| sym(&m_modal_raw, i, j));
        // K_cc = K_cs = 0 exactly: the hinge mode strains nothing.
        let k_modal = Mat::from_fn(nm, nm, |i, j| {
            if i == 0 || j == 0 {
                0.0
            } else {
                sym(&k_modal_raw, i, j)
            }
        });
        let omegas: Vec<f64> = lambdas.iter().map(|l| l.sqrt()).collect();
        let c_modal = Mat::from_fn(nm, nm, |i, j| {
            if i == j && i > 0 {
                2.0 * damping_ratio * omegas[i - 1] * m_modal[(i, i)]
            } else {
                0.0
            }
        });

        let col = |c: usize| (0..n).map(|i| basis[(i, c)]).collect::<Vec<f64>>();
        let per_mode: Vec<Vec<[f64; 3]>> =
            (0..nm).map(|c| self.grid_displacements(&col(c))).collect();
        let root_rotation = (1..nm).map(|c| self.root_rotation(&col(c))).collect();
        let grids = self
            .mesh
            .grids()
            .iter()
            .enumerate()
            .map(|(g, p)| GridPoint {
                id: g + 1,
                x: p[0],
                y: p[1],
                z: p[2],
            })
            .collect();
        let shapes = (0..self.mesh.grid_count())
            .map(|g| GridShape {
                grid: g + 1,
                w: (0..nm).map(|c| per_mode[c][g][0]).collect(),
                dw_dx: (0..nm).map(|c| -per_mode[c][g][2]).collect(),
                dw_dy: (0..nm).map(|c| per_mode[c][g][1]).collect(),
            })
            .collect();
        let elements = self
            .mesh
            .elements()
            .iter()
            .enumerate()
            .map(|(e, nodes)| ElementQuad {
                id: e + 1,
                grids: nodes.map(|g| g + 1),
            })
            .collect();
        let file = ModalModelFile {
            schema: SCHEMA.into(),
            grids,
            elements,
            hinge_x: self.hinge_axis_x,
            hinge_mode: 0,
            mode_names: std::iter::once("hinge".to_string())
                .chain((1..nm).map(|i| format!("elastic {i}")))
                .collect(),
            elastic_frequencies_hz: omegas
                .iter()
                .map(|w| w / (2.0 * std::f64::consts::PI))
                .collect(),
            mass: to_rows(m_modal.as_ref()),
            stiffness: to_rows(k_modal.as_ref()),
            damping: to_rows(c_modal.as_ref()),
            shapes,
            root_rotation,
            total_mass: self.total_mass,
        };
        ModalModel::try_from(file)
    }
}

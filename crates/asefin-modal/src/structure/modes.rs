//! The elastic modes of the fin with the transmission output clamped (K φ = ω² M φ, paper
//! eq 2 with F = 0), by the dense inverse-form decomposition or by subspace iteration
//! ([`asefin_core::linalg::subspace_iteration`]), and the reduced modal model: the hinge mode
//! φ_c plus the elastic modes φ_s, with M_cc, M_cs, K_ss and C_ss of eqs 1–6.

use super::FinStructure;
use super::rigid::Pencil;
use crate::error::{ModalError, Result};
use crate::model::{ElementQuad, GridPoint, GridShape, ModalModel, ModalModelFile, SCHEMA};
use asefin_core::geometry::to_rows;
use asefin_core::linalg::{self, SubspaceOptions};
use asefin_core::{CoreError, Mat, MatRef};

/// Eigen-solver for the elastic modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EigenSolver {
    /// The full dense decomposition below 60 DOFs, Lanczos with an inertia check (falling
    /// back to the full decomposition when it cannot certify the modes) up to ~1000, subspace
    /// iteration above.
    #[default]
    Auto,
    /// Full dense generalized eigen-decomposition (all modes), whatever the size.
    Dense,
    /// Subspace iteration with Rayleigh–Ritz (Bathe): only the lowest modes. A plate so stiff
    /// that it is solved in the rigid-body coordinates (`structure` module docs) is solved
    /// densely whatever the choice.
    SubspaceIteration,
}

/// Above this many elastic DOFs [`EigenSolver::Auto`] uses subspace iteration.
const AUTO_SUBSPACE_MIN_DOFS: usize = 1000;

/// Largest ratio ω_i²/ω_1² the dense inverse-form solver resolves (the spread of M φ = μ K φ
/// it computes to a few per cent in double precision).
const CONDITION_LIMIT: f64 = 1e14;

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

/// Lowest `count` eigenpairs of K φ = λ M φ from the inverse form M φ = μ K φ, μ = 1/λ: the
/// wanted lowest λ are the largest μ, computed to full relative accuracy even though the
/// rotary inertia ρt³/12 makes M (and the spectrum of M⁻¹K) very ill-conditioned for thin
/// plates. By Lanczos where [`inverse_form_largest`] takes it (`full = false`), else by the
/// full dense decomposition. Vectors mass-normalized.
fn lowest_modes_inverse_form(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    count: usize,
    full: bool,
) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = k.nrows();
    let eig = if full {
        linalg::symmetric_generalized_eigen(m, k).map_err(mechanism_or_core)?
    } else {
        inverse_form_largest(k, m, count)?
    };
    let found = eig.eigenvalues.len();
    let mu_max = eig.eigenvalues.last().copied().unwrap_or(0.0);
    let mut vectors = Mat::<f64>::zeros(n, count);
    let mut lambdas = Vec::with_capacity(count);
    for c in 0..count {
        let col = found - 1 - c;
        let mu = eig.eigenvalues[col];
        if mu_max > 0.0 && (mu.is_nan() || mu <= CONDITION_LIMIT.recip() * mu_max) {
            // K is positive definite (its Cholesky factor exists), so this is a stiff
            // mode lost to rounding, not a mechanism.
            return Err(ModalError::StiffnessConditioning {
                index: c + 1,
                lowest: 1.0 / mu_max,
                limit: CONDITION_LIMIT,
            });
        }
        if mu.is_nan() || mu <= 0.0 {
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

/// Below this order the inverse form is always decomposed in full.
const LANCZOS_MIN_ORDER: usize = 60;

/// The largest `count` (or more) eigenpairs μ of the inverse form M φ = μ K φ, ascending, with
/// φᵀKφ = 1: by core's inertia-checked Lanczos ([`linalg::symmetric_generalized_largest`],
/// 4 n² flop per step instead of the ≈ 9 n³ of the full decomposition) when the problem is
/// large against `count`, else (or when Lanczos cannot certify them) the full decomposition.
fn inverse_form_largest(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    count: usize,
) -> Result<linalg::SymmetricEigen> {
    let n = k.nrows();
    if n >= LANCZOS_MIN_ORDER
        && 4 * (count + 1) <= n
        && let Some(e) =
            linalg::symmetric_generalized_largest(m, k, count).map_err(mechanism_or_core)?
    {
        return Ok(e);
    }
    linalg::symmetric_generalized_eigen(m, k).map_err(mechanism_or_core)
}

/// Lowest `count` eigenpairs of K φ = λ M φ for a spectrum in two widely separated groups
/// (the shaft-spring modes of a very stiff plate and its plate modes): the unshifted inverse
/// form M φ = μ K φ (as [`lowest_modes_inverse_form`]) for the modes it resolves to ~1e-10, and the
/// shifted inverse form M φ = ν (K + σ M) φ, λ = 1/ν − σ, with σ of the order of the plate
/// modes, for the rest: there the spring modes sit at ν ≈ 1/σ and no longer swamp the plate
/// modes' ν. Both orderings are monotone in λ, so mode i is column n − 1 − i of either.
/// Vectors mass-normalized.
fn lowest_modes_shifted(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    count: usize,
    sigma: f64,
) -> Result<(Vec<f64>, Mat<f64>)> {
    /// μ/μ_max above which the unshifted decomposition resolves λ = 1/μ to ≈ ε·1e6.
    const RESOLVED: f64 = 1e-6;
    let n = k.nrows();
    let unshifted = linalg::symmetric_generalized_eigen(m, k).map_err(mechanism_or_core)?;
    let mu_max = unshifted.eigenvalues.last().copied().unwrap_or(0.0);
    let resolved = |c: usize| unshifted.eigenvalues[n - 1 - c] > RESOLVED * mu_max;
    let shifted = if (0..count).all(resolved) || !(sigma.is_finite() && sigma > 0.0) {
        None
    } else {
        let shifted_k = Mat::from_fn(n, n, |i, j| k[(i, j)] + sigma * m[(i, j)]);
        Some(
            linalg::symmetric_generalized_eigen(m, shifted_k.as_ref())
                .map_err(mechanism_or_core)?,
        )
    };
    let mut vectors = Mat::<f64>::zeros(n, count);
    let mut lambdas = Vec::with_capacity(count);
    for c in 0..count {
        let col = n - 1 - c;
        // The shifted decomposition for the modes the unshifted one does not resolve.
        let (eig, shift) = match &shifted {
            Some(s) if !resolved(c) => (s, sigma),
            _ => (&unshifted, 0.0),
        };
        let (value, largest) = (
            eig.eigenvalues[col],
            eig.eigenvalues.last().copied().unwrap_or(0.0),
        );
        if value.is_nan() || value <= CONDITION_LIMIT.recip() * largest {
            return Err(ModalError::StiffnessConditioning {
                index: c + 1,
                lowest: 1.0 / mu_max,
                limit: CONDITION_LIMIT,
            });
        }
        // φᵀ(K + σM)φ = 1 ⇒ φᵀMφ = ν: rescale by 1/√ν for mass normalization.
        let lambda = 1.0 / value - shift;
        if lambda.is_nan() || lambda <= 0.0 {
            return Err(ModalError::Mechanism {
                index: c + 1,
                eigenvalue: lambda,
            });
        }
        let scale = 1.0 / value.sqrt();
        for i in 0..n {
            vectors[(i, c)] = eig.eigenvectors[(i, col)] * scale;
        }
        lambdas.push(lambda);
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

/// Lowest `count` eigenpairs of K φ = λ M φ (K positive definite), mass-normalized: subspace
/// iteration for large problems under [`EigenSolver::Auto`] (as the fin's elastic modes), the
/// dense inverse-form decomposition otherwise. Shared with [`crate::panel`].
pub(crate) fn lowest_modes(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    count: usize,
    solver: EigenSolver,
) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = k.nrows();
    let options = SubspaceOptions::new(count, n);
    let subspace = options.subspace_size;
    let use_subspace = match solver {
        EigenSolver::Dense => false,
        EigenSolver::SubspaceIteration => subspace < n,
        EigenSolver::Auto => n > AUTO_SUBSPACE_MIN_DOFS && 3 * subspace < n,
    };
    if use_subspace {
        lowest_modes_subspace(k, m, &options)
    } else {
        lowest_modes_inverse_form(k, m, count, solver == EigenSolver::Dense)
    }
}

/// Column `c` of `a` as a vector.
fn column(a: MatRef<'_, f64>, c: usize) -> Vec<f64> {
    (0..a.nrows()).map(|i| a[(i, c)]).collect()
}

impl FinStructure {
    /// The `count` lowest elastic modes with the transmission output clamped: eigenvalues
    /// ω² \[rad²/s²\] and the mass-normalized shapes over all independent DOFs (θ_b row zero),
    /// each signed so that its largest |w| at a grid is positive. Uses
    /// [`EigenSolver::Auto`].
    ///
    /// # Errors
    /// [`ModalError::InvalidCount`] naming `modes.count` when more modes are asked than the
    /// structure has (a rigid plate: one per finite shaft spring, none without a shaft, which
    /// is refused whatever the count), [`ModalError::Mechanism`] for a non-positive
    /// eigenvalue, [`ModalError::StiffnessConditioning`] for asked modes spread further than
    /// double precision resolves, and linear algebra failures.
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
        let pencil = self.pencil();
        let (lambdas, phi) = self.elastic_modes_in(&pencil, count, solver)?;
        if matches!(pencil, Pencil::Nodal) {
            return Ok((lambdas, phi));
        }
        let mut nodal = Mat::<f64>::zeros(self.dof_count(), count);
        for c in 0..count {
            let q = self.to_nodal(&pencil, &column(phi.as_ref(), c));
            for (i, v) in q.iter().enumerate() {
                nodal[(i, c)] = *v;
            }
        }
        Ok((lambdas, nodal))
    }

    /// The elastic modes in the coordinates of `pencil` (θ_b row zero), signed so that the
    /// largest |w| at a grid is positive.
    fn elastic_modes_in(
        &self,
        pencil: &Pencil,
        count: usize,
        solver: EigenSolver,
    ) -> Result<(Vec<f64>, Mat<f64>)> {
        let (k_full, m_full) = self.pencil_matrices(pencil);
        let ne = k_full.nrows() - 1;
        if self.rigid && self.shaft.is_none() {
            return Err(ModalError::InvalidCount {
                field: "modes.count".into(),
                value: count,
                expected: "no elastic mode at all: a rigid plate (material.rigid = true) with a \
                           clamped root (no [shaft]) has no elastic degree of freedom; give \
                           [shaft] springs or set material.rigid = false"
                    .into(),
            });
        }
        // With the lumped plate mass the massless rotations add no mode: the modes are at most
        // as many as the DOFs with mass (the rank of the diagonal-dominated M).
        let massed = (0..ne).filter(|&i| m_full[(i, i)] > 0.0).count();
        let lumped = self.plate_mass == crate::plate::MassMatrix::Lumped && !self.rigid;
        if lumped && count > massed {
            return Err(ModalError::InvalidCount {
                field: "modes.count".into(),
                value: count,
                expected: format!(
                    "at most {massed}: the lumped plate mass puts mass on the {massed} \
                     translations of the free grids only (the rotations are massless)"
                ),
            });
        }
        if count > ne {
            let expected = if self.rigid {
                format!(
                    "at most {ne}: a rigid plate (material.rigid = true) has one elastic mode \
                     per finite shaft spring (torsion, plus roll with shaft.bending_stiffness \
                     and plunge with shaft.translational_stiffness)"
                )
            } else {
                format!("at most {ne} (the elastic degrees of freedom of this mesh)")
            };
            return Err(ModalError::InvalidCount {
                field: "modes.count".into(),
                value: count,
                expected,
            });
        }
        let k = k_full.submatrix(0, 0, ne, ne);
        let m = m_full.submatrix(0, 0, ne, ne);
        let options = SubspaceOptions::new(count, ne);
        let subspace = options.subspace_size;
        // `EigenSolver::Dense`: the full decomposition everywhere, never Lanczos.
        let full = solver == EigenSolver::Dense;
        // A very stiff plate is solved densely (`lowest_modes_shifted`): subspace iteration on
        // K⁻¹M would collapse every vector onto the spring modes.
        let decoupled = matches!(pencil, Pencil::Decoupled { .. });
        let use_subspace = match solver {
            EigenSolver::Dense => false,
            _ if decoupled => false,
            // The iteration vectors need mass: no more of them than DOFs with mass.
            _ if subspace > massed => false,
            EigenSolver::SubspaceIteration => subspace < ne,
            EigenSolver::Auto => ne > AUTO_SUBSPACE_MIN_DOFS && 3 * subspace < ne,
        };
        let (lambdas, vectors) = if use_subspace {
            lowest_modes_subspace(k, m, &options)?
        } else if decoupled {
            // The plate block alone (shaft top held): its lowest eigenvalue is the scale of
            // the plate-dominated modes (interlacing: between ω_1² and ω_{1+ns}² of the whole).
            let nf = self.free_dof_count();
            let (plate, _) = lowest_modes_inverse_form(
                k.submatrix(0, 0, nf, nf),
                m.submatrix(0, 0, nf, nf),
                1,
                full,
            )?;
            lowest_modes_shifted(k, m, count, plate.first().copied().unwrap_or(0.0))?
        } else {
            lowest_modes_inverse_form(k, m, count, full)?
        };
        let mut phi = Mat::<f64>::zeros(ne + 1, count);
        let mut q = vec![0.0; ne + 1];
        for c in 0..count {
            for i in 0..ne {
                q[i] = vectors[(i, c)];
            }
            let w = self.grid_displacements(&self.to_nodal(pencil, &q));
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
    /// [`ModalError::InvalidParameter`] naming `modes.damping_ratio` unless 0 ≤ ζ < 1, or
    /// `shaft.inertia` for a rigid plate on a shaft without inertia (the hinge and torsion
    /// modes would be one motion); as [`FinStructure::elastic_modes`].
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
        let pencil = self.pencil();
        if matches!(pencil, Pencil::Rigid { .. }) && self.shaft_inertia == 0.0 {
            return Err(ModalError::InvalidParameter {
                field: "shaft.inertia".into(),
                value: 0.0,
                expected: "> 0 [kg.m2] for a rigid plate (material.rigid = true): with a \
                           massless transmission output the hinge mode and the shaft-torsion \
                           mode are the same motion (singular modal mass)"
                    .into(),
            });
        }
        let (lambdas, phi_s) = self.elastic_modes_in(&pencil, count, solver)?;
        let (k_pencil, m_pencil) = self.pencil_matrices(&pencil);
        let n = k_pencil.nrows();
        let phi_c = Mat::from_fn(n, 1, {
            let hinge = self.hinge_mode_in(&pencil);
            move |i, _| hinge[i]
        });
        let nm = count + 1;
        let mut basis = Mat::<f64>::zeros(n, nm);
        basis.as_mut().col_mut(0).copy_from(phi_c.col(0));
        basis
            .as_mut()
            .submatrix_mut(0, 1, n, count)
            .copy_from(phi_s.as_ref());
        let m_basis = m_pencil * basis.as_ref();
        let k_basis = k_pencil * basis.as_ref();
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

        let col = |c: usize| self.to_nodal(&pencil, &column(basis.as_ref(), c));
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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::structure::rigid::tests::reference_fin;

    /// The reference fin's elastic pencil (6 × 7 plate, 5 modes) is large enough for Lanczos,
    /// and Lanczos certifies its modes (it returns the asked count, the full decomposition all
    /// of them); its frequencies equal the full decomposition's to 1e-12, its mass-normalized
    /// shapes to 1e-9 of their peak (up to sign).
    #[test]
    fn lanczos_certifies_the_reference_fin_modes_and_matches_the_full_decomposition() {
        let fin = reference_fin(55.0e9, false);
        let pencil = fin.pencil();
        assert!(matches!(pencil, Pencil::Nodal));
        let (k_full, m_full) = fin.pencil_matrices(&pencil);
        let ne = k_full.nrows() - 1;
        let (k, m) = (
            k_full.submatrix(0, 0, ne, ne),
            m_full.submatrix(0, 0, ne, ne),
        );
        assert!(ne >= LANCZOS_MIN_ORDER);
        assert_eq!(inverse_form_largest(k, m, 5).unwrap().eigenvalues.len(), 5);
        let (l_lanczos, phi_lanczos) = lowest_modes_inverse_form(k, m, 5, false).unwrap();
        let (l_full, phi_full) = lowest_modes_inverse_form(k, m, 5, true).unwrap();
        for c in 0..5 {
            assert!((l_lanczos[c] / l_full[c] - 1.0).abs() < 1e-12, "mode {c}");
            let peak = (0..ne).map(|i| phi_full[(i, c)].abs()).fold(0.0, f64::max);
            let sign = (0..ne)
                .map(|i| phi_full[(i, c)] * phi_lanczos[(i, c)])
                .sum::<f64>()
                .signum();
            for i in 0..ne {
                assert!((sign * phi_lanczos[(i, c)] - phi_full[(i, c)]).abs() < 1e-9 * peak);
            }
        }
    }
}

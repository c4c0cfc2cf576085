//! Fin structure: plate mesh + hinge shaft, assembly of K and M, and the modal reduction into
//! the rigid hinge mode φ_c and the elastic modes φ_s (paper eqs 1–6 and 12).
//!
//! # Degrees of freedom and the root attachment
//!
//! Every grid has (w, θx, θy). The root of the fin is attached to the *shaft top* node, which
//! lies on the hinge axis (x = x_h) in the root plane; the shaft base is the transmission
//! output, a single rotation θ_b about the hinge axis (+y).
//!
//! - **No shaft** (root edge clamped): every root-edge grid is rigidly tied to the
//!   transmission output, w_i = −(x_i − x_h)·θ_b, θx_i = 0, θy_i = θ_b.
//! - **Shaft**: the root grids selected by [`RootAttachment`] are rigidly tied to the shaft top
//!   (an RBE2-like rigid link): w_i = w_s − (x_i − x_h)·θy_s, θx_i = θx_s, θy_i = θy_s. The
//!   other root grids are free. The shaft is three independent springs from the shaft top:
//!   torsion K_θ·(θy_s − θ_b)² /2 to the transmission output, bending K_φ·θx_s²/2 and
//!   translation K_z·w_s²/2 to the (fixed) missile body; `None` makes that motion rigid.
//!   The shaft's mass moment of inertia J_s about its axis enters as a uniform torsion rod
//!   between θ_b and θy_s (consistent mass J_s/6·[[2, 1], [1, 2]]).
//!
//! # Modal reduction
//!
//! Elastic modes φ_s solve K φ = ω² M φ with the transmission output clamped (θ_b = 0),
//! mass-normalized (φ_sᵀ M φ_s = I). The hinge mode φ_c is the rigid rotation of fin and
//! shaft about the hinge axis, θ_b = 1: w = −(x − x_h), θy = 1, θx = 0 at every grid,
//! θy_s = 1, w_s = θx_s = 0. It strains nothing, so K φ_c = 0 and K_cc = K_cs = 0 exactly;
//! its inertial coupling is M_cs = φ_cᵀ M φ_s. Global displacements are x = φ_c ζ_c + φ_s ζ_s
//! (eq 12); the fin-root rotation seen by the AEM2 sensor is ζ_c + Σ θy_s(φ_s) ζ_s.

use crate::error::{ModalError, Result, non_negative, positive};
use crate::material::{Material, Thickness};
use crate::mesh::{Mesh, MeshSpec, Planform};
use crate::model::{ElementQuad, GridPoint, GridShape, ModalModel, ModalModelFile, SCHEMA};
use crate::plate::{centre_jacobian, mitc4_mass, mitc4_stiffness};
use asefin_core::geometry::to_rows;
use asefin_core::{CoreError, Mat, MatRef, linalg};
use serde::{Deserialize, Serialize};

/// A concentrated mass at a grid point (also the `[[point_masses]]` entries of asefin's model
/// file).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMass {
    /// Grid id (1-based, see [`crate::mesh`] for the numbering).
    pub grid: usize,
    /// Mass \[kg\].
    pub mass: f64,
    /// Rotary inertia about the axis through the grid parallel to x [kg·m²].
    #[serde(default)]
    pub ixx: f64,
    /// Rotary inertia about the axis through the grid parallel to y [kg·m²].
    #[serde(default)]
    pub iyy: f64,
}

/// Which root grids are rigidly tied to the shaft top.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RootAttachment {
    /// Every root-edge grid.
    WholeRootChord,
    /// Root grids with |x − x_h| ≤ length/2 (a fitting of chordwise `length` \[m\] centred on
    /// the hinge axis).
    AroundHinge {
        /// Chordwise length of the attachment \[m\].
        length: f64,
    },
}

/// The hinge shaft between the fin root and the transmission output.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Shaft {
    /// Torsional stiffness K_θ about the hinge axis [N·m/rad].
    pub torsional_stiffness: f64,
    /// Bending stiffness K_φ for rotation about x at the shaft top [N·m/rad]; `None` = rigid.
    pub bending_stiffness: Option<f64>,
    /// Translational stiffness K_z in z at the shaft top [N/m]; `None` = rigid.
    pub translational_stiffness: Option<f64>,
    /// Mass moment of inertia J_s of the shaft about its axis [kg·m²].
    pub inertia: f64,
    /// How the fin root is tied to the shaft top.
    pub attachment: RootAttachment,
}

impl Shaft {
    /// Checks stiffnesses > 0, inertia ≥ 0, attachment length > 0.
    ///
    /// # Errors
    /// [`ModalError::InvalidParameter`] naming the `shaft.*` key.
    pub fn validate(&self) -> Result<()> {
        positive(
            "shaft.torsional_stiffness",
            self.torsional_stiffness,
            "N.m/rad",
        )?;
        if let Some(k) = self.bending_stiffness {
            positive("shaft.bending_stiffness", k, "N.m/rad")?;
        }
        if let Some(k) = self.translational_stiffness {
            positive("shaft.translational_stiffness", k, "N/m")?;
        }
        non_negative("shaft.inertia", self.inertia, "kg.m2")?;
        if let RootAttachment::AroundHinge { length } = self.attachment {
            positive("shaft.attachment_length", length, "m")?;
        }
        Ok(())
    }
}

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

/// Subspace size p = min(max(2q, q + 8), n) (Bathe, *Finite Element Procedures* §11.6).
fn subspace_size(count: usize, n: usize) -> usize {
    (2 * count).max(count + 8).min(n)
}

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

/// Lowest `count` eigenpairs of K φ = λ M φ (K positive definite) by subspace iteration with
/// `p` vectors: X̄ = K⁻¹ M X (Cholesky of K), Rayleigh–Ritz on span X̄ (projected problem
/// solved by `symmetric_generalized_eigen`), until every wanted λ changes by < 1e-12
/// relative. Ritz vectors are exactly M-orthonormal and K-orthogonal in floating point up
/// to the projected solve. Reference: K.-J. Bathe, *Finite Element Procedures*, §11.6.
fn lowest_modes_subspace(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    count: usize,
    p: usize,
) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = k.nrows();
    let chol =
        linalg::Cholesky::factor(k, "elastic stiffness matrix").map_err(mechanism_or_core)?;
    // Starting vectors: diag(M), then unit vectors at the DOFs with the largest m_ii/k_ii,
    // then a deterministic pseudo-random vector.
    let mut x = Mat::<f64>::zeros(n, p);
    for i in 0..n {
        x[(i, 0)] = m[(i, i)];
    }
    let mut ratio: Vec<(f64, usize)> = (0..n).map(|i| (m[(i, i)] / k[(i, i)], i)).collect();
    ratio.sort_by(|a, b| b.0.total_cmp(&a.0));
    for c in 1..p.saturating_sub(1) {
        x[(ratio[c - 1].1, c)] = 1.0;
    }
    if p > 1 {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        for i in 0..n {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            x[(i, p - 1)] = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        }
    }
    let mut previous = vec![f64::INFINITY; count];
    for _ in 0..200 {
        let y = m * x.as_ref();
        let xbar = chol.solve(y.as_ref());
        let kr = xbar.as_ref().transpose() * y.as_ref();
        let mxbar = m * xbar.as_ref();
        let mr = xbar.as_ref().transpose() * mxbar.as_ref();
        let sym = |a: &Mat<f64>| Mat::from_fn(p, p, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        let small = linalg::symmetric_generalized_eigen(sym(&kr).as_ref(), sym(&mr).as_ref())?;
        x = xbar.as_ref() * small.eigenvectors.as_ref();
        let lambdas = &small.eigenvalues[..count];
        if let Some(i) = lambdas.iter().position(|&l| l <= 0.0) {
            return Err(ModalError::Mechanism {
                index: i + 1,
                eigenvalue: lambdas[i],
            });
        }
        let converged = lambdas
            .iter()
            .zip(&previous)
            .all(|(l, p)| (l - p).abs() <= 1e-12 * l);
        previous.copy_from_slice(lambdas);
        if converged {
            let vectors = Mat::from_fn(n, count, |i, j| x[(i, j)]);
            return Ok((previous, vectors));
        }
    }
    Err(ModalError::Core(CoreError::NoConvergence {
        what: "subspace iteration for the elastic modes".into(),
    }))
}

/// Linear combination of independent DOFs that gives one grid DOF (at most two terms).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct DofTerms {
    index: [usize; 2],
    coeff: [f64; 2],
    len: usize,
}

impl DofTerms {
    fn one(i: usize, c: f64) -> Self {
        Self {
            index: [i, 0],
            coeff: [c, 0.0],
            len: 1,
        }
    }
    fn push(&mut self, i: usize, c: f64) {
        self.index[self.len] = i;
        self.coeff[self.len] = c;
        self.len += 1;
    }
    fn eval(&self, q: &[f64]) -> f64 {
        (0..self.len)
            .map(|k| self.coeff[k] * q[self.index[k]])
            .sum()
    }
}

/// Independent DOF indices of the shaft top.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ShaftDofs {
    w: Option<usize>,
    theta_x: Option<usize>,
    theta_y: usize,
}

/// Assembled finite-element model of the fin on its shaft (dense K and M).
#[derive(Debug, Clone)]
pub struct FinStructure {
    mesh: Mesh,
    hinge_axis_x: f64,
    dof_map: Vec<DofTerms>,
    tied: Vec<bool>,
    shaft: Option<ShaftDofs>,
    stiffness: Mat<f64>,
    mass: Mat<f64>,
    total_mass: f64,
}

impl FinStructure {
    /// Meshes the trapezoid and assembles K and M.
    ///
    /// `hinge_x` is the hinge axis x measured from the root leading edge \[m\]; `shaft = None`
    /// clamps the root edge to the transmission output.
    ///
    /// # Errors
    /// [`ModalError`] naming the offending key for a bad dimension, material, thickness, mesh
    /// size, shaft or point mass.
    pub fn new(
        planform: Planform,
        material: Material,
        thickness: Thickness,
        mesh: MeshSpec,
        shaft: Option<Shaft>,
        point_masses: &[PointMass],
        hinge_x: f64,
    ) -> Result<Self> {
        let mesh = Mesh::trapezoid(&planform, mesh)?;
        Self::from_mesh(mesh, material, &thickness, shaft, point_masses, hinge_x)
    }

    /// Assembles K and M on an existing mesh; `hinge_axis_x` is the absolute x of the hinge
    /// axis in the mesh coordinates \[m\]. The root is the mesh's root edge.
    ///
    /// # Errors
    /// As [`FinStructure::new`]; also an inverted or degenerate element.
    pub fn from_mesh(
        mesh: Mesh,
        material: Material,
        thickness: &Thickness,
        shaft: Option<Shaft>,
        point_masses: &[PointMass],
        hinge_axis_x: f64,
    ) -> Result<Self> {
        let plate = material.plate_material()?;
        thickness.validate(mesh.element_count())?;
        if !hinge_axis_x.is_finite() {
            return Err(ModalError::InvalidParameter {
                field: "fin.hinge_x".into(),
                value: hinge_axis_x,
                expected: "a finite position [m]".into(),
            });
        }
        if let Some(s) = &shaft {
            s.validate()?;
        }
        let ngrid = mesh.grid_count();
        for (k, pm) in point_masses.iter().enumerate() {
            if pm.grid == 0 || pm.grid > ngrid {
                return Err(ModalError::UnknownGrid {
                    field: format!("point_masses[{k}].grid"),
                    grid: pm.grid,
                    max_grid: ngrid,
                });
            }
            non_negative(&format!("point_masses[{k}].mass"), pm.mass, "kg")?;
            non_negative(&format!("point_masses[{k}].ixx"), pm.ixx, "kg.m2")?;
            non_negative(&format!("point_masses[{k}].iyy"), pm.iyy, "kg.m2")?;
        }
        let xy_of = |e: usize| mesh.elements()[e].map(|n| [mesh.grids()[n][0], mesh.grids()[n][1]]);
        for e in 0..mesh.element_count() {
            let det = centre_jacobian(&xy_of(e));
            if det.is_nan() || det <= 0.0 {
                return Err(ModalError::InvalidParameter {
                    field: format!("mesh element {}", e + 1),
                    value: det,
                    expected: "a counter-clockwise, non-degenerate quadrilateral (Jacobian > 0)"
                        .into(),
                });
            }
        }

        // Which root grids are tied, and the DOF map.
        let tied: Vec<bool> = {
            let mut tied = vec![false; ngrid];
            match shaft.map(|s| s.attachment) {
                None | Some(RootAttachment::WholeRootChord) => {
                    for &g in mesh.root_grids() {
                        tied[g] = true;
                    }
                }
                Some(RootAttachment::AroundHinge { length }) => {
                    let tol = 1e-9 * (1.0 + length);
                    for &g in mesh.root_grids() {
                        tied[g] = (mesh.grids()[g][0] - hinge_axis_x).abs() <= 0.5 * length + tol;
                    }
                    if !tied.iter().any(|&t| t) {
                        let nearest = mesh
                            .root_grids()
                            .iter()
                            .map(|&g| (mesh.grids()[g][0] - hinge_axis_x).abs())
                            .fold(f64::INFINITY, f64::min);
                        return Err(ModalError::InvalidParameter {
                            field: "shaft.attachment_length".into(),
                            value: length,
                            expected: format!(
                                "a length that reaches at least one root grid (nearest at |x - x_h| = {nearest:.6} m)"
                            ),
                        });
                    }
                }
            }
            tied
        };
        let mut dof_map = vec![DofTerms::default(); 3 * ngrid];
        let mut next = 0;
        for g in 0..ngrid {
            if !tied[g] {
                for k in 0..3 {
                    dof_map[3 * g + k] = DofTerms::one(next, 1.0);
                    next += 1;
                }
            }
        }
        let shaft_dofs = shaft.map(|s| {
            let mut take = || {
                next += 1;
                next - 1
            };
            let w = s.translational_stiffness.map(|_| take());
            let theta_x = s.bending_stiffness.map(|_| take());
            let theta_y = take();
            ShaftDofs {
                w,
                theta_x,
                theta_y,
            }
        });
        let base = next;
        let ndof = base + 1;
        for g in 0..ngrid {
            if tied[g] {
                let arm = mesh.grids()[g][0] - hinge_axis_x;
                match &shaft_dofs {
                    None => {
                        dof_map[3 * g] = DofTerms::one(base, -arm);
                        dof_map[3 * g + 2] = DofTerms::one(base, 1.0);
                    }
                    Some(s) => {
                        let mut w = DofTerms::default();
                        if let Some(ws) = s.w {
                            w.push(ws, 1.0);
                        }
                        w.push(s.theta_y, -arm);
                        dof_map[3 * g] = w;
                        if let Some(tx) = s.theta_x {
                            dof_map[3 * g + 1] = DofTerms::one(tx, 1.0);
                        }
                        dof_map[3 * g + 2] = DofTerms::one(s.theta_y, 1.0);
                    }
                }
            }
        }

        // Assembly.
        let mut stiffness = Mat::<f64>::zeros(ndof, ndof);
        let mut mass = Mat::<f64>::zeros(ndof, ndof);
        let mut total_mass = 0.0;
        for (e, nodes) in mesh.elements().iter().enumerate() {
            let xy = xy_of(e);
            let t = thickness.of_element(e);
            let ke = mitc4_stiffness(&xy, t, &plate);
            let me = mitc4_mass(&xy, t, plate.density);
            total_mass += plate.density * t * mesh.element_area(e);
            for a in 0..12 {
                let ta = dof_map[3 * nodes[a / 3] + a % 3];
                for b in 0..12 {
                    let tb = dof_map[3 * nodes[b / 3] + b % 3];
                    for p in 0..ta.len {
                        for r in 0..tb.len {
                            let c = ta.coeff[p] * tb.coeff[r];
                            stiffness[(ta.index[p], tb.index[r])] += c * ke[(a, b)];
                            mass[(ta.index[p], tb.index[r])] += c * me[(a, b)];
                        }
                    }
                }
            }
        }
        for pm in point_masses {
            let g = pm.grid - 1;
            for (k, value) in [(0, pm.mass), (1, pm.ixx), (2, pm.iyy)] {
                let t = dof_map[3 * g + k];
                for p in 0..t.len {
                    for r in 0..t.len {
                        mass[(t.index[p], t.index[r])] += t.coeff[p] * t.coeff[r] * value;
                    }
                }
            }
            total_mass += pm.mass;
        }
        if let (Some(s), Some(d)) = (&shaft, &shaft_dofs) {
            let (ty, kt) = (d.theta_y, s.torsional_stiffness);
            stiffness[(ty, ty)] += kt;
            stiffness[(base, base)] += kt;
            stiffness[(ty, base)] -= kt;
            stiffness[(base, ty)] -= kt;
            if let (Some(i), Some(k)) = (d.theta_x, s.bending_stiffness) {
                stiffness[(i, i)] += k;
            }
            if let (Some(i), Some(k)) = (d.w, s.translational_stiffness) {
                stiffness[(i, i)] += k;
            }
            let j = s.inertia;
            mass[(ty, ty)] += j / 3.0;
            mass[(base, base)] += j / 3.0;
            mass[(ty, base)] += j / 6.0;
            mass[(base, ty)] += j / 6.0;
        }
        Ok(Self {
            mesh,
            hinge_axis_x,
            dof_map,
            tied,
            shaft: shaft_dofs,
            stiffness,
            mass,
            total_mass,
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Hinge axis x in mesh coordinates \[m\].
    pub fn hinge_axis_x(&self) -> f64 {
        self.hinge_axis_x
    }

    /// Number of independent DOFs, the transmission output θ_b included (it is the last).
    pub fn dof_count(&self) -> usize {
        self.stiffness.nrows()
    }

    /// Index of the transmission-output rotation θ_b (the last DOF).
    pub fn base_dof(&self) -> usize {
        self.dof_count() - 1
    }

    /// Global stiffness matrix K over the independent DOFs (θ_b last) \[SI\].
    pub fn stiffness_matrix(&self) -> MatRef<'_, f64> {
        self.stiffness.as_ref()
    }

    /// Global consistent mass matrix M over the independent DOFs (θ_b last) \[SI\].
    pub fn mass_matrix(&self) -> MatRef<'_, f64> {
        self.mass.as_ref()
    }

    /// Structural mass: plate ρ t A plus point masses (the shaft is given by its inertia
    /// only) \[kg\].
    pub fn total_mass(&self) -> f64 {
        self.total_mass
    }

    /// The rigid hinge mode φ_c over the independent DOFs (θ_b = 1).
    pub fn hinge_mode(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.dof_count()];
        for g in (0..self.mesh.grid_count()).filter(|&g| !self.tied[g]) {
            let arm = self.mesh.grids()[g][0] - self.hinge_axis_x;
            q[self.dof_map[3 * g].index[0]] = -arm;
            q[self.dof_map[3 * g + 2].index[0]] = 1.0;
        }
        if let Some(s) = &self.shaft {
            q[s.theta_y] = 1.0;
        }
        let base = self.base_dof();
        q[base] = 1.0;
        q
    }

    /// (w, θx, θy) at every grid [m, rad, rad] for the independent-DOF vector `q`.
    pub fn grid_displacements(&self, q: &[f64]) -> Vec<[f64; 3]> {
        (0..self.mesh.grid_count())
            .map(|g| [0, 1, 2].map(|k| self.dof_map[3 * g + k].eval(q)))
            .collect()
    }

    /// Shaft-top rotation θy_s of `q` (the fin-root rotation; θ_b without a shaft) \[rad\].
    pub fn root_rotation(&self, q: &[f64]) -> f64 {
        match &self.shaft {
            Some(s) => q[s.theta_y],
            None => q[self.base_dof()],
        }
    }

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
        let subspace = subspace_size(count, ne);
        let use_subspace = match solver {
            EigenSolver::Dense => false,
            EigenSolver::SubspaceIteration => subspace < ne,
            EigenSolver::Auto => ne > AUTO_SUBSPACE_MIN_DOFS && 3 * subspace < ne,
        };
        let (lambdas, vectors) = if use_subspace {
            lowest_modes_subspace(k, m, count, subspace)?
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

/// Stiffness and mass of the plate mesh with no constraint at all (3 DOFs (w, θx, θy) per
/// grid in grid order): the free-free plate, singular with the three rigid motions
/// w = a + b x + c y in its null space.
///
/// # Errors
/// Material or thickness errors as in [`FinStructure::new`].
pub fn assemble_unconstrained(
    mesh: &Mesh,
    material: &Material,
    thickness: &Thickness,
) -> Result<(Mat<f64>, Mat<f64>)> {
    let plate = material.plate_material()?;
    thickness.validate(mesh.element_count())?;
    let n = 3 * mesh.grid_count();
    let mut k = Mat::<f64>::zeros(n, n);
    let mut m = Mat::<f64>::zeros(n, n);
    for (e, nodes) in mesh.elements().iter().enumerate() {
        let xy = nodes.map(|g| [mesh.grids()[g][0], mesh.grids()[g][1]]);
        let t = thickness.of_element(e);
        let ke = mitc4_stiffness(&xy, t, &plate);
        let me = mitc4_mass(&xy, t, plate.density);
        for a in 0..12 {
            let ia = 3 * nodes[a / 3] + a % 3;
            for b in 0..12 {
                let ib = 3 * nodes[b / 3] + b % 3;
                k[(ia, ib)] += ke[(a, b)];
                m[(ia, ib)] += me[(a, b)];
            }
        }
    }
    Ok((k, m))
}

//! The lowest eigenpairs of a large sparse pencil K φ = λ M φ (K symmetric positive
//! semi-definite, M symmetric positive semi-definite): the normal modes of a deck's general
//! structure with tens of thousands of degrees of freedom, where the dense decompositions of
//! [`super::symmetric_generalized_eigen`] cannot go (60 000 DOFs would take 29 GB).
//!
//! Shift-invert Lanczos (Ericsson & Ruhe 1980; Grimes, Lewis & Simon 1994, the method of
//! Nastran's EIGRL): with K − σ M = L Lᵀ (faer's sparse supernodal Cholesky, AMD ordering),
//! the operator C = (K − σ M)⁻¹ M is self-adjoint in the M inner product and has the
//! eigenvalues θ = 1/(λ − σ), largest for the lowest λ and well separated there; the Lanczos
//! iteration of [`super::lanczos`] (full reorthogonalization in the M inner product, the same
//! convergence test as the dense path) finds them in a few tens of steps, each one sparse
//! solve and one product with M. σ = 0 when K is positive definite; otherwise (rigid-body
//! modes) σ = −10⁻⁶ tr K / tr M, which makes K − σ M positive definite. The vectors are
//! M-orthonormal.
//!
//! Lanczos finds one vector per eigenspace, so a repeated eigenvalue (the six rigid-body modes
//! of a free body, the pair of a symmetric structure) would come out once. Instead of the
//! dense path's inertia count (which needs a sparse LDLᵀ of the indefinite K − τ M), the
//! iteration is repeated on the operator deflated by the pairs found, C − Σ θ_i x_i x_iᵀ M,
//! from a fresh start: a pair it finds above the lowest kept θ was missed and joins them;
//! the search stops when a deflated run finds none (at most [`MAX_ROUNDS`] runs). Every pair
//! returned has a residual ‖K x − λ M x‖ within 10⁻⁶ of ‖K x‖ + (|λ| + |σ|) ‖M x‖; an
//! unshifted factorization whose pairs fail it (a semi-definite K that factored on rounding)
//! gives way to the shifted one.

use super::lanczos::{KrylovOperator, lanczos};
use crate::{CoreError, Result};
use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, MatMut, MatRef, Side};

/// A square sparse matrix by its (row, column, value) entries, duplicates summed.
#[derive(Debug, Clone)]
pub struct SparseSymmetric {
    matrix: SparseColMat<usize, f64>,
}

impl SparseSymmetric {
    /// The n × n matrix of `entries` (both triangles given; duplicates are summed).
    ///
    /// # Errors
    /// [`CoreError::DimensionMismatch`] for an index outside n × n, [`CoreError::NonFinite`]
    /// for a non-finite value.
    pub fn from_entries(n: usize, entries: &[(usize, usize, f64)], what: &str) -> Result<Self> {
        let mut sorted: Vec<(usize, usize, f64)> = Vec::with_capacity(entries.len());
        for &(i, j, v) in entries {
            if i >= n || j >= n {
                return Err(CoreError::DimensionMismatch {
                    what: what.into(),
                    expected: format!("indices below {n}"),
                    found: format!("({i}, {j})"),
                });
            }
            if !v.is_finite() {
                return Err(CoreError::NonFinite { what: what.into() });
            }
            if v != 0.0 {
                sorted.push((j, i, v));
            }
        }
        sorted.sort_unstable_by_key(|&(j, i, _)| (j, i));
        let mut merged: Vec<Triplet<usize, usize, f64>> = Vec::with_capacity(sorted.len());
        for (j, i, v) in sorted {
            match merged.last_mut() {
                Some(t) if t.row == i && t.col == j => t.val += v,
                _ => merged.push(Triplet::new(i, j, v)),
            }
        }
        let matrix = SparseColMat::try_new_from_triplets(n, n, &merged).map_err(|e| {
            CoreError::DimensionMismatch {
                what: what.into(),
                expected: "a sparse matrix".into(),
                found: format!("{e:?}"),
            }
        })?;
        Ok(Self { matrix })
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.matrix.nrows()
    }

    /// Number of stored entries.
    pub fn entry_count(&self) -> usize {
        self.matrix.compute_nnz()
    }

    /// The diagonal entries.
    pub fn diagonal(&self) -> Vec<f64> {
        let mut d = vec![0.0; self.order()];
        self.for_each(|i, j, v| {
            if i == j {
                d[i] += v;
            }
        });
        d
    }

    fn for_each(&self, mut f: impl FnMut(usize, usize, f64)) {
        let m = self.matrix.as_ref();
        let (ptr, rows, vals) = (m.col_ptr(), m.row_idx(), m.val());
        for j in 0..self.order() {
            for p in ptr[j]..ptr[j + 1] {
                f(rows[p], j, vals[p]);
            }
        }
    }

    /// y ← A x (x, y n × 1).
    fn multiply(&self, x: MatRef<'_, f64>, mut y: MatMut<'_, f64>) {
        y.fill(0.0);
        self.for_each(|i, j, v| y[(i, 0)] += v * x[(j, 0)]);
    }

    /// A + c B on the union of their patterns.
    fn plus(&self, c: f64, b: &SparseSymmetric, what: &str) -> Result<Self> {
        let mut entries = Vec::with_capacity(self.entry_count() + b.entry_count());
        self.for_each(|i, j, v| entries.push((i, j, v)));
        b.for_each(|i, j, v| entries.push((i, j, c * v)));
        Self::from_entries(self.order(), &entries, what)
    }
}

/// The lowest eigenpairs of a sparse pencil.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseModes {
    /// λ ascending.
    pub eigenvalues: Vec<f64>,
    /// M-orthonormal eigenvectors, one column per eigenvalue.
    pub vectors: Mat<f64>,
    /// The shift σ of the factored K − σ M (0 when K is positive definite).
    pub shift: f64,
}

/// Most Lanczos runs of [`sparse_lowest_modes`] (the first and its deflated checks).
pub const MAX_ROUNDS: usize = 8;

/// C − Σ θ_i x_i (M x_i)ᵀ: the operator with the pairs found moved to θ = 0.
struct Deflated<'a> {
    base: &'a ShiftInvert<'a>,
    theta: &'a [f64],
    x: MatRef<'a, f64>,
    mx: MatRef<'a, f64>,
}

impl KrylovOperator for Deflated<'_> {
    fn order(&self) -> usize {
        self.base.order()
    }
    fn apply(&self, v: MatRef<'_, f64>, mut w: MatMut<'_, f64>) {
        self.base.apply(v, w.as_mut());
        if self.theta.is_empty() {
            return;
        }
        let mut h = self.mx.transpose() * v;
        for (i, t) in self.theta.iter().enumerate() {
            h[(i, 0)] *= t;
        }
        w -= self.x * h;
    }
    fn weighted(&self) -> bool {
        true
    }
    fn weight(&self, v: MatRef<'_, f64>, z: MatMut<'_, f64>) {
        self.base.weight(v, z);
    }
}

/// C = (K − σ M)⁻¹ M in the M inner product.
struct ShiftInvert<'a> {
    factor: faer::sparse::linalg::solvers::Llt<usize, f64>,
    mass: &'a SparseSymmetric,
}

impl KrylovOperator for ShiftInvert<'_> {
    fn order(&self) -> usize {
        self.mass.order()
    }
    fn apply(&self, x: MatRef<'_, f64>, mut w: MatMut<'_, f64>) {
        self.mass.multiply(x, w.as_mut());
        self.factor.solve_in_place(w);
    }
    fn weighted(&self) -> bool {
        true
    }
    fn weight(&self, x: MatRef<'_, f64>, z: MatMut<'_, f64>) {
        self.mass.multiply(x, z);
    }
}

/// The `count` lowest eigenpairs of K φ = λ M φ (module docs).
///
/// ```
/// use asefin_core::linalg::{SparseSymmetric, sparse_lowest_modes};
/// // A free-free chain of 200 unit masses and springs: λ_j = 4 sin²(jπ / 2n), j = 0, 1, …
/// let n = 200;
/// let mut k = Vec::new();
/// for i in 0..n - 1 {
///     k.extend([(i, i, 1.0), (i + 1, i + 1, 1.0), (i, i + 1, -1.0), (i + 1, i, -1.0)]);
/// }
/// let m: Vec<_> = (0..n).map(|i| (i, i, 1.0)).collect();
/// let k = SparseSymmetric::from_entries(n, &k, "K").unwrap();
/// let m = SparseSymmetric::from_entries(n, &m, "M").unwrap();
/// let modes = sparse_lowest_modes(&k, &m, 4).unwrap();
/// for (j, l) in modes.eigenvalues.iter().enumerate() {
///     let exact = 4.0 * (j as f64 * std::f64::consts::PI / (2.0 * n as f64)).sin().powi(2);
///     assert!((l - exact).abs() < 1e-10, "{l} vs {exact}");
/// }
/// assert!(modes.shift < 0.0, "the rigid-body mode asks for a shift");
/// ```
///
/// # Errors
/// [`CoreError::DimensionMismatch`] for unequal orders or `count` = 0 or above the order,
/// [`CoreError::NotPositiveDefinite`] when K − σ M cannot be factored (a mechanism K does not
/// hold even with the shift: M singular on it), [`CoreError::NoConvergence`] when the
/// Lanczos iteration does not converge within its steps.
pub fn sparse_lowest_modes(
    stiffness: &SparseSymmetric,
    mass: &SparseSymmetric,
    count: usize,
) -> Result<SparseModes> {
    let n = stiffness.order();
    if mass.order() != n || count == 0 || count > n {
        return Err(CoreError::DimensionMismatch {
            what: "sparse pencil K, M and mode count".into(),
            expected: format!("K and M of one order, 1 <= count <= {n}"),
            found: format!("K {n}, M {}, count {count}", mass.order()),
        });
    }
    // A semi-definite K may factor with pivots left by rounding: its rigid-body θ then swamps
    // the convergence test, which the residual check catches; the shifted pencil follows.
    if let Ok(factor) = stiffness.matrix.sp_cholesky(Side::Lower)
        && let Ok(modes) = shift_invert_modes(factor, 0.0, stiffness, mass, count)
    {
        return Ok(modes);
    }
    let trace_k: f64 = stiffness.diagonal().iter().sum();
    let trace_m: f64 = mass.diagonal().iter().sum();
    let shift = -1e-6 * trace_k / trace_m;
    let shifted = stiffness.plus(-shift, mass, "K - sigma M")?;
    let factor =
        shifted
            .matrix
            .sp_cholesky(Side::Lower)
            .map_err(|_| CoreError::NotPositiveDefinite {
                what: "K - sigma M (a mechanism without mass)".into(),
            })?;
    shift_invert_modes(factor, shift, stiffness, mass, count)
}

/// Relative residual ‖K x − λ M x‖ / (‖K x‖ + (|λ| + |σ|) ‖M x‖) above which a pair is refused.
const PAIR_RESIDUAL: f64 = 1e-6;

/// The lowest `count` pairs from the factor of K − `shift` M (module docs), each checked by
/// its residual in K φ = λ M φ.
fn shift_invert_modes(
    factor: faer::sparse::linalg::solvers::Llt<usize, f64>,
    shift: f64,
    stiffness: &SparseSymmetric,
    mass: &SparseSymmetric,
    count: usize,
) -> Result<SparseModes> {
    let n = stiffness.order();
    let op = ShiftInvert { factor, mass };
    // The pairs kept, θ descending, and their vectors.
    let mut theta: Vec<f64> = Vec::new();
    let mut vectors = Mat::<f64>::zeros(n, 0);
    for _round in 0..MAX_ROUNDS {
        let mut mx = Mat::<f64>::zeros(n, vectors.ncols());
        for c in 0..vectors.ncols() {
            mass.multiply(
                vectors.as_ref().subcols(c, 1),
                mx.as_mut().subcols_mut(c, 1),
            );
        }
        let deflated = Deflated {
            base: &op,
            theta: &theta,
            x: vectors.as_ref(),
            mx: mx.as_ref(),
        };
        let want = count.min(n - theta.len());
        if want == 0 {
            break;
        }
        let Some((found, x)) = lanczos(&deflated, want, 4 * want + 60) else {
            // A check run that does not converge leaves the pairs of the runs before.
            if theta.len() >= count {
                break;
            }
            return Err(CoreError::NoConvergence {
                what: format!("shift-invert Lanczos for {count} modes of order {n}"),
            });
        };
        // A pair above the lowest kept one (beyond rounding) was missed: keep it.
        let floor = if theta.len() >= count {
            theta[count - 1] * (1.0 + 1e-8)
        } else {
            f64::NEG_INFINITY
        };
        let new: Vec<usize> = (0..found.len()).filter(|&i| found[i] > floor).collect();
        if new.is_empty() {
            break;
        }
        let mut pairs: Vec<(f64, Mat<f64>)> = (0..theta.len())
            .map(|c| (theta[c], vectors.as_ref().subcols(c, 1).to_owned()))
            .chain(
                new.iter()
                    .map(|&i| (found[i], x.as_ref().subcols(i, 1).to_owned())),
            )
            .collect();
        pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
        pairs.truncate(count);
        theta = pairs.iter().map(|p| p.0).collect();
        vectors = Mat::from_fn(n, pairs.len(), |i, c| pairs[c].1[(i, 0)]);
    }
    // θ descending ↔ λ = σ + 1/θ ascending.
    let eigenvalues: Vec<f64> = theta.iter().map(|t| shift + 1.0 / t).collect();
    let (mut kx, mut mx) = (Mat::<f64>::zeros(n, 1), Mat::<f64>::zeros(n, 1));
    for (c, &l) in eigenvalues.iter().enumerate() {
        let x = vectors.as_ref().subcols(c, 1);
        stiffness.multiply(x, kx.as_mut());
        mass.multiply(x, mx.as_mut());
        let residual = (0..n)
            .map(|i| (kx[(i, 0)] - l * mx[(i, 0)]).powi(2))
            .sum::<f64>()
            .sqrt();
        // |σ| ‖M x‖ keeps a rigid-body pair (λ ≈ 0, K x ≈ 0) of the shifted pencil measurable.
        let scale = kx.norm_l2() + (l.abs() + shift.abs()) * mx.norm_l2();
        if residual.is_nan() || residual > PAIR_RESIDUAL * scale {
            return Err(CoreError::NoConvergence {
                what: format!(
                    "shift-invert Lanczos: mode {} of order {n} has a residual of {:.1e}",
                    c + 1,
                    residual / scale
                ),
            });
        }
    }
    Ok(SparseModes {
        eigenvalues,
        vectors,
        shift,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::linalg::symmetric_generalized_eigen;

    /// A random sparse SPD pencil (a 2-D grid Laplacian plus a diagonal, a lumped mass)
    /// against the dense decomposition.
    #[test]
    fn lowest_pairs_agree_with_the_dense_decomposition() {
        let side = 15;
        let n = side * side;
        let mut k = Vec::new();
        let mut m = Vec::new();
        for r in 0..side {
            for c in 0..side {
                let i = r * side + c;
                let w = 1.0 + 0.3 * ((i * 7) as f64).sin();
                k.push((i, i, 0.01 * w));
                m.push((i, i, 1.0 + 0.5 * ((i * 3) as f64).cos().abs()));
                for (dr, dc) in [(0, 1), (1, 0)] {
                    if r + dr < side && c + dc < side {
                        let j = (r + dr) * side + c + dc;
                        let s = 1.0 + 0.2 * ((i + j) as f64).cos();
                        k.extend([(i, i, s), (j, j, s), (i, j, -s), (j, i, -s)]);
                    }
                }
            }
        }
        let ks = SparseSymmetric::from_entries(n, &k, "K").unwrap();
        let ms = SparseSymmetric::from_entries(n, &m, "M").unwrap();
        let sparse = sparse_lowest_modes(&ks, &ms, 8).unwrap();
        let dense = |e: &[(usize, usize, f64)]| {
            let mut a = Mat::<f64>::zeros(n, n);
            for &(i, j, v) in e {
                a[(i, j)] += v;
            }
            a
        };
        let (kd, md) = (dense(&k), dense(&m));
        let full = symmetric_generalized_eigen(kd.as_ref(), md.as_ref()).unwrap();
        assert_eq!(sparse.shift, 0.0);
        for c in 0..8 {
            let want = full.eigenvalues[c];
            assert!(
                (sparse.eigenvalues[c] - want).abs() <= 1e-10 * want,
                "mode {c}: {} vs {want}",
                sparse.eigenvalues[c]
            );
            // M-orthonormal, and the same vector up to sign.
            let mv = &md * sparse.vectors.as_ref().subcols(c, 1);
            let dot: f64 = (0..n).map(|i| full.eigenvectors[(i, c)] * mv[(i, 0)]).sum();
            assert!((dot.abs() - 1.0).abs() < 1e-8, "mode {c}: {dot}");
        }
    }

    /// A triple eigenvalue among the wanted ones (a diagonal pencil, where no rounding brings
    /// the other copies into the Krylov space): one Lanczos run finds one vector of the
    /// eigenspace, the deflated runs the other two.
    #[test]
    fn a_triple_eigenvalue_is_found_three_times() {
        let n = 200;
        let d: Vec<f64> = (0..n)
            .map(|i| if i < 3 { 1.0 } else { (i - 1) as f64 })
            .collect();
        let k: Vec<_> = (0..n).map(|i| (i, i, d[i])).collect();
        let m: Vec<_> = (0..n).map(|i| (i, i, 1.0)).collect();
        let ks = SparseSymmetric::from_entries(n, &k, "K").unwrap();
        let ms = SparseSymmetric::from_entries(n, &m, "M").unwrap();
        let modes = sparse_lowest_modes(&ks, &ms, 5).unwrap();
        for (got, want) in modes.eigenvalues.iter().zip([1.0, 1.0, 1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-10, "{:?}", modes.eigenvalues);
        }
    }

    #[test]
    fn bad_pencils_are_refused() {
        let one = SparseSymmetric::from_entries(1, &[(0, 0, 1.0)], "K").unwrap();
        assert!(SparseSymmetric::from_entries(1, &[(1, 0, 1.0)], "K").is_err());
        assert!(SparseSymmetric::from_entries(1, &[(0, 0, f64::NAN)], "K").is_err());
        assert!(sparse_lowest_modes(&one, &one, 2).is_err());
        assert!(sparse_lowest_modes(&one, &one, 0).is_err());
    }
}

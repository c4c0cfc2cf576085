//! The largest eigenpairs of the symmetric-definite generalized problem A φ = μ B φ (B positive
//! definite, A positive semi-definite) by the Lanczos method, checked by an inertia count: the
//! lowest elastic modes of paper eq 2 in the inverse form M φ = μ K φ, μ = 1/ω² (A = M, B = K),
//! at a fraction of the cost of the full decomposition of [`super::symmetric_generalized_eigen`].
//!
//! Algorithm (Golub & Van Loan, *Matrix Computations*, 4th ed., §10.1–10.3; Parlett, *The
//! Symmetric Eigenvalue Problem*, 1998, ch. 13):
//! 1. B = L Lᵀ (Cholesky); the operator C = L⁻¹ A L⁻ᵀ is symmetric with the eigenvalues μ, and
//!    C y = μ y gives φ = L⁻ᵀ y with φᵀ B φ = yᵀ y = 1. C is applied, never formed (two
//!    triangular solves and one product with A per step, 4 n² flop).
//! 2. Lanczos with full reorthogonalization (classical Gram–Schmidt, twice): C Q_j = Q_j T_j +
//!    β_j q_{j+1} e_jᵀ, T_j tridiagonal; a breakdown β_j ≈ 0 (an invariant subspace) continues
//!    with a fresh vector orthogonal to Q_j. The start vector is a deterministic pseudo-random
//!    one (xorshift), so results are reproducible bit for bit.
//! 3. Every few steps the eigenpairs (θ_i, s_i) of T_j give Ritz pairs; pair i has the
//!    residual ‖C Q_j s_i − θ_i Q_j s_i‖ = β_j |s_{j,i}|. The iteration stops when the q + 1
//!    largest Ritz values have residuals at most `RESIDUAL_TOLERANCE · θ_1`, or gives up after
//!    3 (q + 1) + 40 steps (the few lowest modes of a fin converge in far fewer; past that the
//!    full decomposition is cheaper than decomposing ever larger T_j).
//! 4. Lanczos finds one vector per eigenspace, so an eigenvalue of multiplicity two, or one
//!    missed by rounding, would go unnoticed: Sylvester's law of inertia checks the count.
//!    With σ midway between θ_q and θ_{q+1}, A − σ B = L (C − σ I) Lᵀ has exactly as many
//!    positive eigenvalues as there are μ > σ; faer's pivoted LBLᵀ gives them (each 1 × 1 block
//!    of B by its sign, each 2 × 2 block by its determinant). A count other than q, or a gap
//!    θ_q − θ_{q+1} or a θ_q below `GAP_TOLERANCE · θ_1` (where rounding would decide the
//!    count), returns `None`, and the caller takes the full decomposition.

use super::symmetric::{SymmetricEigen, check_pencil, symmetric_eigen};
use crate::Result;
use crate::linalg::Cholesky;
use faer::{Mat, MatRef, Side};

/// Residual of a converged Ritz pair relative to the largest Ritz value \[-\] (the eigenvalues
/// then carry about its square, the vectors about it divided by the relative gap).
const RESIDUAL_TOLERANCE: f64 = 1e-13;

/// Steps between two eigen-decompositions of T_j.
const CHECK_EVERY: usize = 4;

/// Smallest θ_q and gap θ_q − θ_{q+1} relative to θ_1 for which the inertia count is trusted
/// \[-\] (far above the n ε rounding of the shifted factorization).
const GAP_TOLERANCE: f64 = 1e-10;

/// The `count` largest eigenpairs of A φ = μ B φ (B positive definite, A symmetric positive
/// semi-definite), by the Lanczos method of the module docs: eigenvalues ascending (the largest
/// last, as [`super::symmetric_generalized_eigen`] orders them), vectors B-orthonormal. `None`
/// when the Lanczos iteration cannot certify them (the inertia count disagrees, or the iteration
/// reaches the order of the problem without converging): the caller then takes the full
/// decomposition.
///
/// # Errors
/// [`crate::CoreError::NotPositiveDefinite`] when B is not positive definite; dimension and
/// finiteness errors of the pencil.
///
/// # Example
/// ```
/// use asefin_core::{Mat, linalg};
/// // A = diag(1, 1/2, …, 1/60), B = I (a spectrum that thins out upward, as the inverse form's
/// // μ = 1/ω² of a structure): the three largest eigenvalues are 1/3, 1/2, 1.
/// let n = 60;
/// let a = Mat::from_fn(n, n, |i, j| if i == j { 1.0 / (i + 1) as f64 } else { 0.0 });
/// let b = Mat::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 });
/// let e = linalg::symmetric_generalized_largest(a.as_ref(), b.as_ref(), 3).unwrap().unwrap();
/// for (mu, want) in e.eigenvalues.iter().zip([1.0 / 3.0, 0.5, 1.0]) {
///     assert!((mu - want).abs() < 1e-12 * want);
/// }
/// // Evenly spaced eigenvalues converge slowly: beyond the step limit the answer is `None`,
/// // and the caller takes the full decomposition.
/// let even = Mat::from_fn(n, n, |i, j| if i == j { (i + 1) as f64 } else { 0.0 });
/// let r = linalg::symmetric_generalized_largest(even.as_ref(), b.as_ref(), 3).unwrap();
/// assert!(r.is_none_or(|e| (e.eigenvalues[2] - 60.0).abs() < 1e-9));
/// ```
pub fn symmetric_generalized_largest(
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    count: usize,
) -> Result<Option<SymmetricEigen>> {
    // The inverse form's names: B is the stiffness, A the mass.
    check_pencil(b, a)?;
    let n = a.nrows();
    // q + 1 Ritz pairs are converged (the inertia check needs a gap below the q-th).
    if count == 0 || count + 1 > n {
        return Ok(None);
    }
    let chol = Cholesky::factor(b, "stiffness matrix")?;
    let pencil = DensePencil {
        chol: &chol,
        a,
        scratch: std::cell::RefCell::new(Mat::zeros(n, 1)),
    };
    let Some((theta, y)) = lanczos(&pencil, count + 1, 3 * (count + 1) + 40) else {
        return Ok(None);
    };
    if !certified(a, b, &theta, count) {
        return Ok(None);
    }
    let mut vectors = Mat::<f64>::zeros(n, count);
    let mut eigenvalues = Vec::with_capacity(count);
    for c in 0..count {
        // Ascending: column c holds the (count − c)-th largest.
        let src = count - 1 - c;
        eigenvalues.push(theta[src]);
        for i in 0..n {
            vectors[(i, c)] = y[(i, src)];
        }
    }
    chol.solve_lt_in_place(vectors.as_mut());
    Ok(Some(SymmetricEigen {
        eigenvalues,
        eigenvectors: vectors,
    }))
}

/// Whether the Ritz values `theta` (descending, at least `count` + 1) hold the `count` largest
/// eigenvalues of A φ = μ B φ: exactly `count` eigenvalues above σ = (θ_q + θ_{q+1})/2 by
/// Sylvester's inertia, with a gap and a θ_q above `GAP_TOLERANCE · θ_1` (else rounding would
/// decide the count, and nothing is certified).
fn certified(a: MatRef<'_, f64>, b: MatRef<'_, f64>, theta: &[f64], count: usize) -> bool {
    let floor = GAP_TOLERANCE * theta[0].abs();
    let (q, next) = (theta[count - 1], theta[count]);
    // Written so that a NaN fails.
    let gap = q - next > floor && q > floor;
    gap && positive_count(a, b, 0.5 * (q + next)) == count
}

/// A symmetric operator C whose largest eigenpairs [`lanczos`] finds: self-adjoint in the
/// inner product ⟨x, y⟩ = xᵀ B y (B = I unless [`KrylovOperator::weight`] says otherwise).
pub(crate) trait KrylovOperator {
    /// Order n of C.
    fn order(&self) -> usize;
    /// w ← C x (x and w n × 1).
    fn apply(&self, x: MatRef<'_, f64>, w: faer::MatMut<'_, f64>);
    /// Whether the inner product has a weight B ≠ I.
    fn weighted(&self) -> bool {
        false
    }
    /// z ← B x (called only when [`KrylovOperator::weighted`]).
    fn weight(&self, x: MatRef<'_, f64>, mut z: faer::MatMut<'_, f64>) {
        z.copy_from(x);
    }
}

/// C = L⁻¹ A L⁻ᵀ of the dense pencil A φ = μ B φ, B = L Lᵀ (Euclidean inner product).
struct DensePencil<'a> {
    chol: &'a Cholesky,
    a: MatRef<'a, f64>,
    /// Scratch for L⁻ᵀ x (no allocation per step).
    scratch: std::cell::RefCell<Mat<f64>>,
}

impl KrylovOperator for DensePencil<'_> {
    fn order(&self) -> usize {
        self.a.nrows()
    }
    fn apply(&self, x: MatRef<'_, f64>, mut w: faer::MatMut<'_, f64>) {
        let mut y = self.scratch.borrow_mut();
        y.copy_from(x);
        self.chol.solve_lt_in_place(y.as_mut());
        faer::linalg::matmul::matmul(
            w.as_mut(),
            faer::Accum::Replace,
            self.a,
            y.as_ref(),
            1.0,
            faer::Par::Seq,
        );
        self.chol.solve_l_in_place(w);
    }
}

/// The Lanczos basis: the vectors Q (B-orthonormal columns) and, for B ≠ I, Z = B Q.
struct Basis {
    q: Mat<f64>,
    z: Option<Mat<f64>>,
}

impl Basis {
    /// ⟨x, y⟩ of column vectors, with `bx` = B x when B ≠ I.
    fn dot(&self, bx: Option<MatRef<'_, f64>>, x: MatRef<'_, f64>, y: MatRef<'_, f64>) -> f64 {
        let left = bx.unwrap_or(x);
        (0..y.nrows()).map(|i| left[(i, 0)] * y[(i, 0)]).sum()
    }

    /// Removes from `w` its components along columns 0 … j − 1: classical Gram–Schmidt in
    /// the B inner product applied twice (w ← w − Q (Zᵀ w)).
    fn orthogonalize(&self, j: usize, mut w: faer::MatMut<'_, f64>) {
        let q = self.q.as_ref().subcols(0, j);
        let z = self.z.as_ref().map_or(q, |z| z.as_ref().subcols(0, j));
        for _ in 0..2 {
            let h = z.transpose() * w.as_ref();
            w -= q * h;
        }
    }

    /// Stores `w` / ‖w‖ as column j (and B w / ‖w‖ in Z), `bw` = B w; returns ‖w‖.
    fn push(&mut self, j: usize, w: MatRef<'_, f64>, bw: Option<MatRef<'_, f64>>) -> f64 {
        let norm = match bw {
            None => w.norm_l2(),
            Some(b) => self.dot(Some(b), w, w).max(0.0).sqrt(),
        };
        for i in 0..w.nrows() {
            self.q[(i, j)] = w[(i, 0)] / norm;
        }
        if let (Some(z), Some(b)) = (self.z.as_mut(), bw) {
            for i in 0..w.nrows() {
                z[(i, j)] = b[(i, 0)] / norm;
            }
        }
        norm
    }
}

/// The `wanted` largest Ritz pairs of `op` (values descending, B-orthonormal vectors as the
/// columns of the returned matrix), converged to [`RESIDUAL_TOLERANCE`]; `None` if the
/// iteration reaches `max_steps` (at most the order) first.
pub(crate) fn lanczos(
    op: &dyn KrylovOperator,
    wanted: usize,
    max_steps: usize,
) -> Option<(Vec<f64>, Mat<f64>)> {
    let n = op.order();
    let max_steps = n.min(max_steps);
    let weighted = op.weighted();
    let mut basis = Basis {
        q: Mat::<f64>::zeros(n, max_steps),
        z: weighted.then(|| Mat::<f64>::zeros(n, max_steps)),
    };
    let mut alpha: Vec<f64> = Vec::with_capacity(n);
    let mut beta: Vec<f64> = Vec::with_capacity(n);
    let mut rng = Xorshift(0x9E37_79B9_7F4A_7C15);
    let mut w = Mat::<f64>::zeros(n, 1);
    let mut bw = Mat::<f64>::zeros(n, 1);
    start_vector(op, &mut basis, 0, &mut rng)?;
    for j in 0..max_steps {
        op.apply(basis.q.as_ref().subcols(j, 1), w.as_mut());
        let zj = basis.z.as_ref().map(|z| z.as_ref().subcols(j, 1));
        let aj = basis.dot(zj, basis.q.as_ref().subcols(j, 1), w.as_ref());
        alpha.push(aj);
        // Full reorthogonalization against q_0 … q_j (it also removes α_j q_j and β_{j−1}
        // q_{j−1}, the three-term recurrence's own terms).
        basis.orthogonalize(j + 1, w.as_mut());
        let bj = if weighted {
            op.weight(w.as_ref(), bw.as_mut());
            basis
                .dot(Some(bw.as_ref()), w.as_ref(), w.as_ref())
                .max(0.0)
                .sqrt()
        } else {
            w.norm_l2()
        };
        let steps = j + 1;
        let scale = alpha
            .iter()
            .chain(&beta)
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let breakdown = bj <= f64::EPSILON * scale;
        let last = steps == max_steps;
        let check = steps >= wanted && (steps % CHECK_EVERY == 0 || breakdown || last);
        if check && let Some(found) = converged(&alpha, &beta, bj, &basis.q, wanted) {
            return Some(found);
        }
        if last {
            return None;
        }
        if breakdown {
            // An invariant subspace: go on from a fresh direction (β_j = 0 splits T).
            beta.push(0.0);
            start_vector(op, &mut basis, j + 1, &mut rng)?;
        } else {
            beta.push(bj);
            basis.push(j + 1, w.as_ref(), weighted.then_some(bw.as_ref()));
        }
    }
    None
}

/// The `wanted` largest Ritz pairs of the tridiagonal T (diagonal `alpha`, subdiagonal `beta`)
/// and the Lanczos vectors `q`, if each has a residual β_j |s_{j,i}| ≤ [`RESIDUAL_TOLERANCE`]
/// · θ_1.
fn converged(
    alpha: &[f64],
    beta: &[f64],
    residual_beta: f64,
    q: &Mat<f64>,
    wanted: usize,
) -> Option<(Vec<f64>, Mat<f64>)> {
    let m = alpha.len();
    let t = Mat::from_fn(m, m, |i, j| match i.abs_diff(j) {
        0 => alpha[i],
        1 => beta[i.min(j)],
        _ => 0.0,
    });
    let e = symmetric_eigen(t.as_ref(), "Lanczos tridiagonal T").ok()?;
    let largest = e.eigenvalues.last().copied()?.abs();
    let mut values = Vec::with_capacity(wanted);
    for r in 0..wanted {
        let col = m - 1 - r;
        if residual_beta * e.eigenvectors[(m - 1, col)].abs() > RESIDUAL_TOLERANCE * largest {
            return None;
        }
        values.push(e.eigenvalues[col]);
    }
    // Ritz vectors Q_m s_i, the largest first.
    let s = Mat::from_fn(m, wanted, |k, r| e.eigenvectors[(k, m - 1 - r)]);
    Some((values, q.as_ref().subcols(0, m) * s))
}

/// Writes into column `j` of the basis a pseudo-random unit vector orthogonal to its columns
/// 0 … j − 1; `None` if none is found (the columns already span the space).
fn start_vector(
    op: &dyn KrylovOperator,
    basis: &mut Basis,
    j: usize,
    rng: &mut Xorshift,
) -> Option<()> {
    let n = basis.q.nrows();
    let mut bv = Mat::<f64>::zeros(n, 1);
    for _attempt in 0..3 {
        let mut v = Mat::from_fn(n, 1, |_, _| rng.uniform() - 0.5);
        basis.orthogonalize(j, v.as_mut());
        let weighted = op.weighted();
        if weighted {
            op.weight(v.as_ref(), bv.as_mut());
        }
        let norm = if weighted {
            basis
                .dot(Some(bv.as_ref()), v.as_ref(), v.as_ref())
                .max(0.0)
                .sqrt()
        } else {
            v.norm_l2()
        };
        if norm > 1e-8 {
            basis.push(j, v.as_ref(), weighted.then_some(bv.as_ref()));
            return Some(());
        }
    }
    None
}

/// Number of positive eigenvalues of A − σ B (Sylvester's inertia from faer's pivoted LBLᵀ).
fn positive_count(a: MatRef<'_, f64>, b: MatRef<'_, f64>, sigma: f64) -> usize {
    let n = a.nrows();
    let shifted = Mat::from_fn(n, n, |i, j| a[(i, j)] - sigma * b[(i, j)]);
    let f = faer::linalg::solvers::Lblt::new(shifted.as_ref(), Side::Lower);
    let (d, s) = (f.B_diag(), f.B_subdiag());
    let mut positive = 0;
    let mut i = 0;
    while i < n {
        if i + 1 < n && s[i] != 0.0 {
            // A 2 × 2 block [[d_i, s_i], [s_i, d_{i+1}]]: a negative determinant means one
            // eigenvalue of each sign, a positive one two of the sign of its trace.
            let det = d[i] * d[i + 1] - s[i] * s[i];
            let trace_positive = d[i] + d[i + 1] > 0.0;
            positive += if det < 0.0 {
                1
            } else if det == 0.0 {
                // One zero eigenvalue, the other of the trace's sign.
                usize::from(trace_positive)
            } else if trace_positive {
                2
            } else {
                0
            };
            i += 2;
        } else {
            positive += usize::from(d[i] > 0.0);
            i += 1;
        }
    }
    positive
}

/// A deterministic xorshift64 generator (the start vectors).
struct Xorshift(u64);

impl Xorshift {
    /// Uniform on [0, 1).
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::linalg::symmetric_generalized_eigen;

    /// A dense SPD pencil with a known, well-spread spectrum against the full decomposition.
    fn pencil(n: usize) -> (Mat<f64>, Mat<f64>) {
        let r = Mat::from_fn(n, n, |i, j| {
            let x = ((i * 7 + j * 13) as f64 * 0.618).sin();
            if i == j { 2.0 + x } else { 0.1 * x }
        });
        let b = &r * r.transpose();
        let a = Mat::from_fn(n, n, |i, j| {
            let x = ((i + 3 * j) as f64 * 0.37).cos() / (1.0 + (i + j) as f64);
            (if i == j { 1.0 + i as f64 } else { 0.0 }) + 0.05 * x
        });
        let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        (a, b)
    }

    #[test]
    fn largest_pairs_agree_with_the_full_decomposition() {
        let (a, b) = pencil(80);
        let full = symmetric_generalized_eigen(a.as_ref(), b.as_ref()).unwrap();
        let part = symmetric_generalized_largest(a.as_ref(), b.as_ref(), 6)
            .unwrap()
            .unwrap();
        for c in 0..6 {
            let want = full.eigenvalues[80 - 6 + c];
            assert!((part.eigenvalues[c] - want).abs() <= 1e-12 * want);
            // Same vector up to sign (B-normalized both): |φ_partᵀ B φ_full| = 1.
            let bv = &b * full.eigenvectors.as_ref().subcols(80 - 6 + c, 1);
            let dot: f64 = (0..80)
                .map(|i| part.eigenvectors[(i, c)] * bv[(i, 0)])
                .sum();
            assert!((dot.abs() - 1.0).abs() < 1e-9, "mode {c}: {dot}");
        }
    }

    /// A double eigenvalue among the wanted ones: the Krylov space holds one vector of its
    /// eigenspace, so Lanczos converges to one copy; the inertia count then refuses the result
    /// (the caller takes the full decomposition) instead of skipping the second copy.
    #[test]
    fn a_double_eigenvalue_is_refused_not_skipped() {
        let n = 40;
        let mut d: Vec<f64> = (1..=n).map(|i| i as f64).collect();
        d[n - 2] = d[n - 1]; // the two largest equal: …, 37, 38, 40, 40
        let a = Mat::from_fn(n, n, |i, j| if i == j { d[i] } else { 0.0 });
        let b = Mat::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 });
        match symmetric_generalized_largest(a.as_ref(), b.as_ref(), 3).unwrap() {
            None => {}
            Some(e) => {
                // Only acceptable with both copies found.
                for (mu, want) in e.eigenvalues.iter().zip([38.0, 40.0, 40.0]) {
                    assert!((mu - want).abs() < 1e-10, "{:?}", e.eigenvalues);
                }
            }
        }
        // Without the check the Ritz values would be 36, 37, 38, 40: the certified count of
        // eigenvalues above 36.5 is 4.
        assert_eq!(positive_count(a.as_ref(), b.as_ref(), 36.5), 4);
    }

    /// A double largest eigenvalue (μ = 1, 1, 1/2, 1/3, …): Ritz values holding one copy are
    /// not certified, the full set is; the whole solver returns both copies or nothing.
    #[test]
    fn ritz_values_missing_a_copy_of_a_double_eigenvalue_are_not_certified() {
        let n = 200;
        let d: Vec<f64> = (0..n).map(|i| 1.0 / (i.max(1)) as f64).collect();
        let a = Mat::from_fn(n, n, |i, j| if i == j { d[i] } else { 0.0 });
        let b = Mat::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 });
        let missing = [1.0, 0.5, 1.0 / 3.0, 0.25];
        let complete = [1.0, 1.0, 0.5, 1.0 / 3.0];
        assert!(!certified(a.as_ref(), b.as_ref(), &missing, 3));
        assert!(certified(a.as_ref(), b.as_ref(), &complete, 3));
        if let Some(e) = symmetric_generalized_largest(a.as_ref(), b.as_ref(), 3).unwrap() {
            for (mu, want) in e.eigenvalues.iter().zip([0.5, 1.0, 1.0]) {
                assert!((mu - want).abs() < 1e-12, "{:?}", e.eigenvalues);
            }
        }
        // Distinct: certified, and equal to the known values.
        let d: Vec<f64> = (0..n).map(|i| 1.0 / (i + 1) as f64).collect();
        let a = Mat::from_fn(n, n, |i, j| if i == j { d[i] } else { 0.0 });
        let e = symmetric_generalized_largest(a.as_ref(), b.as_ref(), 3)
            .unwrap()
            .unwrap();
        for (mu, want) in e.eigenvalues.iter().zip([1.0 / 3.0, 0.5, 1.0]) {
            assert!((mu - want).abs() < 1e-12, "{:?}", e.eigenvalues);
        }
    }

    /// A only positive semi-definite (a lumped mass: a quarter of the states massless, μ = 0):
    /// the largest pairs still equal the full decomposition's.
    #[test]
    fn a_singular_mass_matrix_gives_the_full_decompositions_pairs() {
        let n = 80;
        let (a, b) = pencil(n);
        let a = Mat::from_fn(n, n, |i, j| {
            if i % 4 == 3 || j % 4 == 3 {
                0.0
            } else {
                a[(i, j)]
            }
        });
        let part = symmetric_generalized_largest(a.as_ref(), b.as_ref(), 4)
            .unwrap()
            .unwrap();
        // Reference: the eigenvalues of L⁻¹ A L⁻ᵀ (B = L Lᵀ) by the dense symmetric solver.
        let l = crate::linalg::Cholesky::factor(b.as_ref(), "B").unwrap();
        let mut c = a.clone();
        l.solve_l_in_place(c.as_mut());
        let mut c = c.transpose().to_owned();
        l.solve_l_in_place(c.as_mut());
        let c = Mat::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
        let reference = symmetric_eigen(c.as_ref(), "C").unwrap().eigenvalues;
        assert!(reference[..n / 4].iter().all(|m| m.abs() < 1e-12));
        for k in 0..4 {
            let want = reference[n - 4 + k];
            assert!((part.eigenvalues[k] - want).abs() <= 1e-12 * want, "{k}");
        }
    }

    /// 2 × 2 pivots of the LBLᵀ factorization: with a zero diagonal the pivoting must take
    /// them, and the count reads each block by its determinant.
    #[test]
    fn the_inertia_count_reads_two_by_two_blocks() {
        let n = 6;
        // Three blocks [[0, v], [v, 0]], v = 1, 2, 3: eigenvalues ±1, ±2, ±3.
        let a = Mat::from_fn(n, n, |i, j| {
            if i / 2 == j / 2 && i != j {
                (i / 2 + 1) as f64
            } else {
                0.0
            }
        });
        let b = Mat::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 });
        let f = faer::linalg::solvers::Lblt::new(a.as_ref(), Side::Lower);
        assert!(
            (0..n).any(|i| f.B_subdiag()[i] != 0.0),
            "no 2 × 2 pivot taken"
        );
        assert_eq!(positive_count(a.as_ref(), b.as_ref(), 0.0), 3);
        assert_eq!(positive_count(a.as_ref(), b.as_ref(), 1.5), 2);
        assert_eq!(positive_count(a.as_ref(), b.as_ref(), -2.5), 5);
    }

    #[test]
    fn the_inertia_count_matches_the_spectrum() {
        let (a, b) = pencil(30);
        let full = symmetric_generalized_eigen(a.as_ref(), b.as_ref()).unwrap();
        for k in [1, 5, 17, 29] {
            let sigma = 0.5 * (full.eigenvalues[30 - k] + full.eigenvalues[30 - k - 1]);
            assert_eq!(positive_count(a.as_ref(), b.as_ref(), sigma), k);
        }
    }
}

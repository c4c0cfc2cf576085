//! Dense real and complex linear algebra: the one place in asefin that calls faer's
//! decompositions.
//!
//! Every function here is concrete in `f64` or [`c64`], so faer's generic code is compiled once,
//! in this crate (built optimized even in the test profile). Callers pass `what`, a short name
//! of the physical operand ("mass matrix", "AIC at k = 0.3"), which ends up in the error.
//!
//! | operation | function |
//! |---|---|
//! | LU solve A x = b | [`Lu`], [`ComplexLu`] |
//! | Cholesky A = L Lᵀ | [`Cholesky`] |
//! | K φ = ω² M φ (symmetric, M > 0) | [`symmetric_generalized_eigen`] |
//! | symmetric A = V Λ Vᵀ | [`symmetric_eigen`] |
//! | general real A v = λ v | [`eigen`], [`eigenvalues`] (own QR up to [`SMALL_EIGENVALUE_LIMIT`]) |
//! | power-of-2 balancing T⁻¹AT | [`balance`] |
//! | min ‖A x − b‖₂ | [`least_squares`], [`complex_least_squares`] |
//! | A = U Σ Vᵀ | [`svd`] |
//! | e^A | [`expm`] |
//! | zero/first-order hold exp(τ[[A, F, 0], [0, 0, I], [0, 0, 0]]) | [`hold_exponential`] |
//! | A = Q H Qᵀ, (sI − H) x = b | [`Hessenberg`] |

use crate::{CoreError, Result, c64};
use faer::linalg::solvers::{ColPivQr, PartialPivLu, Solve, SolveLstsq};
use faer::{Mat, MatMut, MatRef, Side};

/// Checks that `a` is square; `what` names it in the error.
pub fn ensure_square<T>(a: MatRef<'_, T>, what: &str) -> Result<()> {
    if a.nrows() != a.ncols() {
        return Err(CoreError::DimensionMismatch {
            what: what.into(),
            expected: "a square matrix".into(),
            found: format!("{}x{}", a.nrows(), a.ncols()),
        });
    }
    Ok(())
}

/// Checks that every entry of `a` is finite; `what` names it in the error.
pub fn ensure_finite(a: MatRef<'_, f64>, what: &str) -> Result<()> {
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            if !a[(i, j)].is_finite() {
                return Err(CoreError::NonFinite { what: what.into() });
            }
        }
    }
    Ok(())
}

/// Checks that every entry of the complex matrix `a` is finite.
pub fn ensure_finite_complex(a: MatRef<'_, c64>, what: &str) -> Result<()> {
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            let z = a[(i, j)];
            if !(z.re.is_finite() && z.im.is_finite()) {
                return Err(CoreError::NonFinite { what: what.into() });
            }
        }
    }
    Ok(())
}

/// Largest absolute entry of `a` (0 for an empty matrix).
pub fn max_abs(a: MatRef<'_, f64>) -> f64 {
    let mut m = 0.0_f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max(a[(i, j)].abs());
        }
    }
    m
}

/// Largest |a_ij − a_ji| relative to the largest |a_ij| (0 for a symmetric matrix).
pub fn asymmetry(a: MatRef<'_, f64>) -> f64 {
    let scale = max_abs(a);
    if scale == 0.0 {
        return 0.0;
    }
    let n = a.nrows().min(a.ncols());
    let mut m = 0.0_f64;
    for j in 0..n {
        for i in 0..j {
            m = m.max((a[(i, j)] - a[(j, i)]).abs());
        }
    }
    m / scale
}

/// Real matrix → complex matrix with zero imaginary part.
pub fn to_complex(a: MatRef<'_, f64>) -> Mat<c64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| c64::new(a[(i, j)], 0.0))
}

/// Cheap reciprocal-condition estimate from the diagonal of a triangular factor:
/// min |u_ii| / max |u_ii|. Exact for diagonal matrices, an upper bound in general.
fn triangular_rcond<T, F: Fn(&T) -> f64>(u: MatRef<'_, T>, abs: F) -> f64 {
    let n = u.nrows().min(u.ncols());
    if n == 0 {
        return 1.0;
    }
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for i in 0..n {
        let d = abs(&u[(i, i)]);
        lo = lo.min(d);
        hi = hi.max(d);
    }
    if hi == 0.0 || !lo.is_finite() {
        0.0
    } else {
        lo / hi
    }
}

/// Threshold below which [`triangular_rcond`] declares a factor singular.
fn singular_threshold(n: usize) -> f64 {
    f64::EPSILON * (n.max(1) as f64)
}

/// LU factorization with partial pivoting of a square matrix, for repeated solves.
///
/// `Lu<f64>` is [`Lu`] (real), `Lu<c64>` is [`ComplexLu`].
#[derive(Debug)]
pub struct LuFactor<T> {
    lu: PartialPivLu<T>,
    rcond: f64,
}

/// Real LU factorization.
pub type Lu = LuFactor<f64>;
/// Complex LU factorization.
pub type ComplexLu = LuFactor<c64>;

macro_rules! lu_impl {
    ($t:ty, $abs:expr) => {
        impl LuFactor<$t> {
            /// Factors the square matrix `a`; `what` names it in errors.
            ///
            /// # Errors
            /// [`CoreError::DimensionMismatch`] for a non-square matrix, [`CoreError::Singular`]
            /// when a pivot vanishes relative to the largest one.
            pub fn factor(a: MatRef<'_, $t>, what: &str) -> Result<Self> {
                ensure_square(a, what)?;
                let lu = a.partial_piv_lu();
                let rcond = triangular_rcond(lu.U(), $abs);
                if rcond.is_nan() || rcond <= singular_threshold(a.nrows()) {
                    return Err(CoreError::Singular {
                        what: what.into(),
                        rcond,
                    });
                }
                Ok(Self { lu, rcond })
            }

            /// Solves A X = B for all columns of `b`.
            pub fn solve(&self, b: MatRef<'_, $t>) -> Mat<$t> {
                self.lu.solve(b)
            }

            /// Solves A X = B in place: `b` is overwritten with X.
            pub fn solve_in_place(&self, b: MatMut<'_, $t>) {
                self.lu.solve_in_place(b)
            }

            /// Order n of the factored matrix.
            pub fn dim(&self) -> usize {
                self.lu.U().nrows()
            }

            /// Cheap reciprocal condition estimate min|u_ii|/max|u_ii| of the U factor.
            pub fn rcond_estimate(&self) -> f64 {
                self.rcond
            }
        }
    };
}
lu_impl!(f64, |x: &f64| x.abs());
lu_impl!(c64, |x: &c64| x.norm());

/// Solves the real square system A X = B once (factor + solve).
pub fn solve(a: MatRef<'_, f64>, b: MatRef<'_, f64>, what: &str) -> Result<Mat<f64>> {
    check_rows(a.nrows(), b.nrows(), what)?;
    Ok(Lu::factor(a, what)?.solve(b))
}

/// Solves the complex square system A X = B once (factor + solve).
pub fn solve_complex(a: MatRef<'_, c64>, b: MatRef<'_, c64>, what: &str) -> Result<Mat<c64>> {
    check_rows(a.nrows(), b.nrows(), what)?;
    Ok(ComplexLu::factor(a, what)?.solve(b))
}

fn check_rows(a_rows: usize, b_rows: usize, what: &str) -> Result<()> {
    if a_rows != b_rows {
        return Err(CoreError::DimensionMismatch {
            what: format!("{what}: right-hand side rows"),
            expected: a_rows.to_string(),
            found: b_rows.to_string(),
        });
    }
    Ok(())
}

/// Cholesky factorization A = L Lᵀ of a symmetric positive definite matrix.
#[derive(Debug)]
pub struct Cholesky {
    l: Mat<f64>,
}

impl Cholesky {
    /// Factors the symmetric positive definite `a` (only its lower triangle is read).
    ///
    /// # Errors
    /// [`CoreError::NotPositiveDefinite`] when a pivot is not positive.
    pub fn factor(a: MatRef<'_, f64>, what: &str) -> Result<Self> {
        ensure_square(a, what)?;
        let llt = a
            .llt(Side::Lower)
            .map_err(|_| CoreError::NotPositiveDefinite { what: what.into() })?;
        Ok(Self {
            l: llt.L().to_owned(),
        })
    }

    /// The lower-triangular factor L.
    pub fn l(&self) -> MatRef<'_, f64> {
        self.l.as_ref()
    }

    /// Solves A X = B.
    pub fn solve(&self, b: MatRef<'_, f64>) -> Mat<f64> {
        let mut x = b.to_owned();
        self.l.as_ref().solve_lower_triangular_in_place(x.as_mut());
        self.l
            .as_ref()
            .transpose()
            .solve_upper_triangular_in_place(x.as_mut());
        x
    }

    /// Overwrites `b` with L⁻¹ B.
    pub fn solve_l_in_place(&self, b: MatMut<'_, f64>) {
        self.l.as_ref().solve_lower_triangular_in_place(b);
    }

    /// Overwrites `b` with L⁻ᵀ B.
    pub fn solve_lt_in_place(&self, b: MatMut<'_, f64>) {
        self.l
            .as_ref()
            .transpose()
            .solve_upper_triangular_in_place(b);
    }
}

/// Eigenpairs of a symmetric (generalized) eigenproblem, eigenvalues ascending.
#[derive(Debug, Clone)]
pub struct SymmetricEigen {
    /// Eigenvalues λ_i in ascending order (for K φ = ω² M φ: ω_i² [rad²/s²]).
    pub eigenvalues: Vec<f64>,
    /// Eigenvectors as columns, normalized so that Φᵀ M Φ = I (M = I for the standard case).
    pub eigenvectors: Mat<f64>,
}

/// Eigen-decomposition of the symmetric matrix `a` (lower triangle read), λ ascending.
pub fn symmetric_eigen(a: MatRef<'_, f64>, what: &str) -> Result<SymmetricEigen> {
    ensure_square(a, what)?;
    ensure_finite(a, what)?;
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| CoreError::NoConvergence { what: what.into() })?;
    let n = a.nrows();
    let eigenvalues = (0..n).map(|i| evd.S()[i]).collect();
    Ok(SymmetricEigen {
        eigenvalues,
        eigenvectors: evd.U().to_owned(),
    })
}

/// Solves the symmetric-definite generalized eigenproblem K φ = λ M φ.
///
/// With L Lᵀ = M, the problem becomes (L⁻¹ K L⁻ᵀ) y = λ y, φ = L⁻ᵀ y, so the eigenvectors
/// come out mass-normalized: Φᵀ M Φ = I and Φᵀ K Φ = diag(λ). Eigenvalues ascending.
///
/// # Errors
/// [`CoreError::NotPositiveDefinite`] when M is not positive definite (a free rigid-body
/// motion without mass, or a degree of freedom with no mass), dimension errors otherwise.
pub fn symmetric_generalized_eigen(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<SymmetricEigen> {
    ensure_square(k, "stiffness matrix")?;
    ensure_square(m, "mass matrix")?;
    if k.nrows() != m.nrows() {
        return Err(CoreError::DimensionMismatch {
            what: "stiffness vs mass matrix".into(),
            expected: format!("{0}x{0}", m.nrows()),
            found: format!("{0}x{0}", k.nrows()),
        });
    }
    ensure_finite(k, "stiffness matrix")?;
    ensure_finite(m, "mass matrix")?;
    let chol = Cholesky::factor(m, "mass matrix")?;
    // C = L⁻¹ K L⁻ᵀ, built as L⁻¹ (L⁻¹ K)ᵀ using the symmetry of K.
    let mut c = k.to_owned();
    chol.solve_l_in_place(c.as_mut());
    let mut c = c.transpose().to_owned();
    chol.solve_l_in_place(c.as_mut());
    let n = c.nrows();
    for j in 0..n {
        for i in 0..j {
            let s = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = s;
            c[(j, i)] = s;
        }
    }
    let SymmetricEigen {
        eigenvalues,
        mut eigenvectors,
    } = symmetric_eigen(c.as_ref(), "reduced stiffness L⁻¹KL⁻ᵀ")?;
    chol.solve_lt_in_place(eigenvectors.as_mut());
    Ok(SymmetricEigen {
        eigenvalues,
        eigenvectors,
    })
}

/// Eigenvalues and right eigenvectors of a general real matrix.
#[derive(Debug, Clone)]
pub struct Eigen {
    /// Eigenvalues λ_i (complex-conjugate pairs adjacent), in faer's order.
    pub eigenvalues: Vec<c64>,
    /// Right eigenvectors as columns (unit 2-norm), A v_i = λ_i v_i.
    pub eigenvectors: Mat<c64>,
}

/// Eigenvalues and right eigenvectors of the general real square matrix `a`.
pub fn eigen(a: MatRef<'_, f64>, what: &str) -> Result<Eigen> {
    ensure_square(a, what)?;
    ensure_finite(a, what)?;
    let evd = a
        .eigen()
        .map_err(|_| CoreError::NoConvergence { what: what.into() })?;
    let n = a.nrows();
    let eigenvalues = (0..n).map(|i| evd.S()[i]).collect();
    Ok(Eigen {
        eigenvalues,
        eigenvectors: evd.U().to_owned(),
    })
}

/// Eigenvalues of the general real square matrix `a` (no particular order).
///
/// States that are structurally decoupled are isolated first, by permutation, as in the first
/// phase of LAPACK's balancing (`xGEBAL`): an index j whose row or column has no off-diagonal
/// non-zero inside the remaining set gives the eigenvalue a_jj exactly (the matrix is block
/// triangular under a permutation) and is removed. (The hinge-held Karpel state space of the
/// fin has N such hinge-moment lag states.) The coupled rest, up to
/// [`SMALL_EIGENVALUE_LIMIT`] states (the aeroelastic and closed-loop models of a fin, solved
/// thousands of times in a sweep), takes asefin's own balanced Hessenberg–Francis QR (module
/// docs of `small_eigenvalues`), larger ones faer's solver.
///
/// # Errors
/// A non-square or non-finite `a`, or a QR iteration that does not converge.
///
/// # Example
/// ```
/// use asefin_core::{Mat, linalg};
/// // Undamped oscillator at 3 rad/s: ẍ = −9x.
/// let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-9.0, 0.0]][i][j]);
/// let l = linalg::eigenvalues(a.as_ref(), "oscillator").unwrap();
/// assert!(l.iter().all(|l| l.re.abs() < 1e-14 && (l.im.abs() - 3.0).abs() < 1e-14));
/// ```
pub fn eigenvalues(a: MatRef<'_, f64>, what: &str) -> Result<Vec<c64>> {
    ensure_square(a, what)?;
    ensure_finite(a, what)?;
    let (mut out, active) = isolate_decoupled_states(a);
    let m = active.len();
    if m == 0 {
        return Ok(out);
    }
    if m <= SMALL_EIGENVALUE_LIMIT {
        let mut h: Vec<f64> = (0..m * m)
            .map(|k| a[(active[k / m], active[k % m])])
            .collect();
        let coupled = crate::small_eigenvalues::eigenvalues_row_major(&mut h, m)
            .ok_or_else(|| CoreError::NoConvergence { what: what.into() })?;
        out.extend(coupled);
        return Ok(out);
    }
    let coupled = if m == a.nrows() {
        a.eigenvalues()
    } else {
        Mat::from_fn(m, m, |r, c| a[(active[r], active[c])]).eigenvalues()
    }
    .map_err(|_| CoreError::NoConvergence { what: what.into() })?;
    out.extend(coupled);
    Ok(out)
}

/// The eigenvalues of the structurally decoupled states of `a` (see [`eigenvalues`]), in
/// isolation order, and the indices of the coupled rest.
fn isolate_decoupled_states(a: MatRef<'_, f64>) -> (Vec<c64>, Vec<usize>) {
    let n = a.nrows();
    let mut active: Vec<usize> = (0..n).collect();
    let mut isolated = Vec::new();
    while let Some(p) = active.iter().position(|&j| {
        let column_empty = active.iter().all(|&i| i == j || a[(i, j)] == 0.0);
        column_empty || active.iter().all(|&i| i == j || a[(j, i)] == 0.0)
    }) {
        let j = active.remove(p);
        isolated.push(c64::new(a[(j, j)], 0.0));
    }
    (isolated, active)
}

pub use crate::small_eigenvalues::SMALL_EIGENVALUE_LIMIT;

/// Read/write access to the entries of a square matrix, whatever its storage: lets
/// [`balance_in_place`] serve faer matrices and the row-major buffers of the small eigenvalue
/// solver with one implementation.
pub trait SquareEntries {
    /// Order n.
    fn order(&self) -> usize;
    /// Entry (i, j).
    fn entry(&self, i: usize, j: usize) -> f64;
    /// Mutable entry (i, j).
    fn entry_mut(&mut self, i: usize, j: usize) -> &mut f64;
}

impl SquareEntries for Mat<f64> {
    fn order(&self) -> usize {
        self.nrows()
    }
    fn entry(&self, i: usize, j: usize) -> f64 {
        self[(i, j)]
    }
    fn entry_mut(&mut self, i: usize, j: usize) -> &mut f64 {
        &mut self[(i, j)]
    }
}

/// Diagonal balancing (Parlett & Reinsch, "Balancing a matrix for calculation of eigenvalues
/// and eigenvectors", Numer. Math. 13, 1969, in the 2-norm form of LAPACK ≥ 3.5 `dgebal`,
/// without permutations): A is overwritten with T⁻¹ A T, T = diag(returned scales), each scale
/// a power of 2 (so the similarity is exact in floating point), making the row and column
/// 2-norms of every state comparable. Aeroelastic state matrices mix entries of order ω² (10⁶)
/// with identity blocks; balancing keeps eigenvalues and shifted solves accurate to ~1e-13
/// relative there. Rows or columns with a non-finite norm are left alone.
///
/// # Example
/// ```
/// use asefin_core::{Mat, linalg};
/// let mut a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-1.0e6, -10.0]][i][j]);
/// let t = linalg::balance(&mut a);
/// assert_eq!(a[(1, 0)] * a[(0, 1)], -1.0e6); // a similarity: the product is kept
/// assert!(t.iter().all(|s| s.log2().fract() == 0.0)); // powers of 2
/// ```
pub fn balance(a: &mut Mat<f64>) -> Vec<f64> {
    balance_in_place(a)
}

/// [`balance`] on any [`SquareEntries`] storage; returns the scales T.
pub fn balance_in_place<A: SquareEntries + ?Sized>(a: &mut A) -> Vec<f64> {
    /// Factors of 2 tried per state and sweep (the exponent range of f64 is ±1074).
    const MAX_DOUBLINGS: usize = 2200;
    let n = a.order();
    let mut scale = vec![1.0; n];
    let mut converged = false;
    let mut sweeps = 0;
    while !converged && sweeps < 100 {
        converged = true;
        sweeps += 1;
        for i in 0..n {
            let mut c = (0..n).map(|j| a.entry(j, i).powi(2)).sum::<f64>().sqrt();
            let mut r = (0..n).map(|j| a.entry(i, j).powi(2)).sum::<f64>().sqrt();
            if !(c + r).is_finite() || c == 0.0 || r == 0.0 {
                continue;
            }
            let total = c + r;
            let mut f: f64 = 1.0;
            let mut doublings = 0;
            while c < r / 2.0 && doublings < MAX_DOUBLINGS {
                f *= 2.0;
                c *= 2.0;
                r /= 2.0;
                doublings += 1;
            }
            while c / 2.0 >= r && doublings < MAX_DOUBLINGS {
                f /= 2.0;
                c /= 2.0;
                r *= 2.0;
                doublings += 1;
            }
            if c + r >= 0.95 * total || !f.is_normal() {
                continue;
            }
            converged = false;
            scale[i] *= f;
            for j in 0..n {
                *a.entry_mut(i, j) /= f;
                *a.entry_mut(j, i) *= f;
            }
        }
    }
    scale
}

/// Singular value decomposition A = U Σ Vᵀ (full U and V), singular values descending.
#[derive(Debug, Clone)]
pub struct Svd {
    /// Left singular vectors U (m × m).
    pub u: Mat<f64>,
    /// Singular values σ_1 ≥ σ_2 ≥ … ≥ 0 (min(m, n) of them).
    pub singular_values: Vec<f64>,
    /// Right singular vectors V (n × n).
    pub v: Mat<f64>,
}

/// Full singular value decomposition of the real matrix `a`.
pub fn svd(a: MatRef<'_, f64>, what: &str) -> Result<Svd> {
    ensure_finite(a, what)?;
    let dec = a
        .svd()
        .map_err(|_| CoreError::NoConvergence { what: what.into() })?;
    let k = a.nrows().min(a.ncols());
    Ok(Svd {
        u: dec.U().to_owned(),
        singular_values: (0..k).map(|i| dec.S()[i]).collect(),
        v: dec.V().to_owned(),
    })
}

/// Frobenius norm ‖A‖_F.
pub fn frobenius_norm(a: MatRef<'_, f64>) -> f64 {
    let mut s = 0.0;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            s += a[(i, j)] * a[(i, j)];
        }
    }
    s.sqrt()
}

/// Solution of a linear least-squares problem min ‖A X − B‖₂.
#[derive(Debug, Clone)]
pub struct LeastSquares<T> {
    /// The minimizer X (ncols(A) × ncols(B)).
    pub solution: Mat<T>,
    /// Reciprocal condition estimate of A from the column-pivoted QR's R diagonal,
    /// min|r_ii|/max|r_ii| (1 = perfectly conditioned, below ~1e-12 = rank deficient).
    pub rcond: f64,
}

macro_rules! lstsq_impl {
    ($name:ident, $t:ty, $abs:expr) => {
        /// Solves min ‖A X − B‖₂ by column-pivoted Householder QR (A is m × n with m ≥ n).
        ///
        /// # Errors
        /// [`CoreError::DimensionMismatch`] when m < n or the row counts differ;
        /// [`CoreError::Singular`] when A is rank deficient to working precision.
        pub fn $name(a: MatRef<'_, $t>, b: MatRef<'_, $t>, what: &str) -> Result<LeastSquares<$t>> {
            if a.nrows() < a.ncols() {
                return Err(CoreError::DimensionMismatch {
                    what: format!(
                        "{what}: least squares needs at least as many equations as unknowns"
                    ),
                    expected: format!(">= {} rows", a.ncols()),
                    found: format!("{} rows", a.nrows()),
                });
            }
            check_rows(a.nrows(), b.nrows(), what)?;
            let qr: ColPivQr<$t> = a.col_piv_qr();
            let rcond = triangular_rcond(qr.R(), $abs);
            if rcond.is_nan() || rcond <= singular_threshold(a.nrows()) {
                return Err(CoreError::Singular {
                    what: what.into(),
                    rcond,
                });
            }
            let mut rhs = b.to_owned();
            qr.solve_lstsq_in_place(rhs.as_mut());
            let solution = rhs.subrows(0, a.ncols()).to_owned();
            Ok(LeastSquares { solution, rcond })
        }
    };
}
lstsq_impl!(least_squares, f64, |x: &f64| x.abs());
lstsq_impl!(complex_least_squares, c64, |x: &c64| x.norm());

/// Matrix exponential e^A by scaling and squaring with a degree-13 Padé approximant
/// (Higham, "The scaling and squaring method for the matrix exponential revisited",
/// SIAM J. Matrix Anal. Appl. 26, 2005, Algorithm 2.3 with the degree-13 branch).
pub fn expm(a: MatRef<'_, f64>) -> Result<Mat<f64>> {
    ensure_square(a, "matrix exponential argument")?;
    ensure_finite(a, "matrix exponential argument")?;
    let n = a.nrows();
    // Padé(13) coefficients b_0..b_13.
    const B: [f64; 14] = [
        64_764_752_532_480_000.0,
        32_382_376_266_240_000.0,
        7_771_770_303_897_600.0,
        1_187_353_796_428_800.0,
        129_060_195_264_000.0,
        10_559_470_521_600.0,
        670_442_572_800.0,
        33_522_128_640.0,
        1_323_241_920.0,
        40_840_800.0,
        960_960.0,
        16_380.0,
        182.0,
        1.0,
    ];
    const THETA_13: f64 = 5.371_920_351_148_152;
    let norm1 = (0..n)
        .map(|j| (0..n).map(|i| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0_f64, f64::max);
    let squarings = if norm1 > THETA_13 {
        (norm1 / THETA_13).log2().ceil() as i32
    } else {
        0
    };
    let scale = 2f64.powi(-squarings);
    let a1 = Mat::from_fn(n, n, |i, j| a[(i, j)] * scale);
    let ident = Mat::<f64>::identity(n, n);
    let a2 = &a1 * &a1;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let u_inner = &a6 * (&a6 * B[13] + &a4 * B[11] + &a2 * B[9])
        + &a6 * B[7]
        + &a4 * B[5]
        + &a2 * B[3]
        + &ident * B[1];
    let u = &a1 * u_inner;
    let v = &a6 * (&a6 * B[12] + &a4 * B[10] + &a2 * B[8])
        + &a6 * B[6]
        + &a4 * B[4]
        + &a2 * B[2]
        + &ident * B[0];
    let p = &v + &u;
    let q = &v - &u;
    let mut r = solve(q.as_ref(), p.as_ref(), "Padé denominator of expm")?;
    for _ in 0..squarings {
        r = &r * &r;
    }
    Ok(r)
}

/// The exponential of the hold-augmented generator (Van Loan, "Computing integrals involving
/// the matrix exponential", IEEE TAC 23, 1978):
///
/// exp(τ·[[A, F, 0], [0, 0, I], [0, 0, 0]]) = [[Φ, Γ₀, Γ₁], [0, I, τI], [0, 0, I]],
///
/// with Φ = e^{Aτ}, Γ₀ = ∫₀^τ e^{As} ds F and Γ₁ = ∫₀^τ e^{As}(τ − s) ds F. Over one step of
/// length τ, x(τ) = Φ x(0) + Γ₀ u(0) + Γ₁ u̇ for an input u affine in time: Γ₀ alone is the
/// zero-order hold, Γ₀ and Γ₁ together the first-order (ramp) hold. The result is the
/// (n + 2r) × (n + 2r) exponential (n = order of A, r = columns of F); the blocks are read from
/// it. This is the one discretization of asefin (linear simulation, exact step responses).
pub fn hold_exponential(a: MatRef<'_, f64>, f: MatRef<'_, f64>, tau: f64) -> Result<Mat<f64>> {
    ensure_square(a, "state matrix of the hold exponential")?;
    check_rows(a.nrows(), f.nrows(), "input matrix of the hold exponential")?;
    let n = a.nrows();
    let r = f.ncols();
    let size = n + 2 * r;
    let g = Mat::from_fn(size, size, |i, j| {
        if i < n && j < n {
            a[(i, j)] * tau
        } else if i < n && j < n + r {
            f[(i, j - n)] * tau
        } else if i >= n && i < n + r && j == i + r {
            tau
        } else {
            0.0
        }
    });
    expm(g.as_ref())
}

/// Orthogonal reduction to upper Hessenberg form A = Q H Qᵀ (Householder reflections).
///
/// Once reduced, shifted systems (s I − A) x = b are solved in O(n²) each by
/// [`Hessenberg::solve_shifted`]: this is the kernel of the frequency-response evaluator
/// (Laub, "Efficient multivariable frequency response computations", IEEE TAC 26, 1981).
#[derive(Debug, Clone)]
pub struct Hessenberg {
    /// Upper Hessenberg H.
    pub h: Mat<f64>,
    /// Orthogonal Q with A = Q H Qᵀ.
    pub q: Mat<f64>,
}

impl Hessenberg {
    /// Reduces the square matrix `a`.
    pub fn reduce(a: MatRef<'_, f64>) -> Result<Self> {
        ensure_square(a, "state matrix")?;
        ensure_finite(a, "state matrix")?;
        let n = a.nrows();
        let mut h = a.to_owned();
        let mut q = Mat::<f64>::identity(n, n);
        let mut v = vec![0.0; n];
        for k in 0..n.saturating_sub(2) {
            // Householder vector annihilating h[k+2.., k].
            let alpha_sq: f64 = (k + 1..n).map(|i| h[(i, k)] * h[(i, k)]).sum();
            let alpha = alpha_sq.sqrt();
            if alpha == 0.0 {
                continue;
            }
            let x0 = h[(k + 1, k)];
            let sign = if x0 >= 0.0 { 1.0 } else { -1.0 };
            for i in 0..n {
                v[i] = 0.0;
            }
            v[k + 1] = x0 + sign * alpha;
            for i in k + 2..n {
                v[i] = h[(i, k)];
            }
            let vnorm_sq: f64 = (k + 1..n).map(|i| v[i] * v[i]).sum();
            if vnorm_sq == 0.0 {
                continue;
            }
            let tau = 2.0 / vnorm_sq;
            // H ← P H with P = I − τ v vᵀ
            for j in 0..n {
                let s: f64 = (k + 1..n).map(|i| v[i] * h[(i, j)]).sum::<f64>() * tau;
                for i in k + 1..n {
                    h[(i, j)] -= s * v[i];
                }
            }
            // H ← H P, Q ← Q P
            for i in 0..n {
                let s: f64 = (k + 1..n).map(|j| h[(i, j)] * v[j]).sum::<f64>() * tau;
                for j in k + 1..n {
                    h[(i, j)] -= s * v[j];
                }
                let s: f64 = (k + 1..n).map(|j| q[(i, j)] * v[j]).sum::<f64>() * tau;
                for j in k + 1..n {
                    q[(i, j)] -= s * v[j];
                }
            }
            for i in k + 2..n {
                h[(i, k)] = 0.0;
            }
        }
        Ok(Self { h, q })
    }

    /// Order n.
    pub fn dim(&self) -> usize {
        self.h.nrows()
    }

    /// Overwrites the columns of `rhs` (n × m, already in the Hessenberg basis, i.e. Qᵀ b)
    /// with x = (s I − H)⁻¹ rhs. `work` is an n × n scratch matrix (resized if needed) so
    /// a frequency sweep allocates nothing per frequency.
    ///
    /// Gaussian elimination with partial pivoting restricted to the one sub-diagonal:
    /// O(n²) per call plus O(n·m) per right-hand side.
    ///
    /// # Errors
    /// [`CoreError::Singular`] when s is an eigenvalue of H to working precision.
    pub fn solve_shifted(
        &self,
        s: c64,
        mut rhs: MatMut<'_, c64>,
        work: &mut Mat<c64>,
    ) -> Result<()> {
        let n = self.dim();
        if rhs.nrows() != n {
            return Err(CoreError::DimensionMismatch {
                what: "shifted Hessenberg solve right-hand side".into(),
                expected: format!("{n} rows"),
                found: format!("{} rows", rhs.nrows()),
            });
        }
        if work.nrows() != n || work.ncols() != n {
            *work = Mat::zeros(n, n);
        }
        let m = rhs.ncols();
        let scale = max_abs(self.h.as_ref()).max(s.norm()).max(1.0);
        for j in 0..n {
            for i in 0..n {
                let hij = c64::new(-self.h[(i, j)], 0.0);
                work[(i, j)] = if i == j { s + hij } else { hij };
            }
        }
        for k in 0..n {
            if k + 1 < n && work[(k + 1, k)].norm() > work[(k, k)].norm() {
                for j in k..n {
                    let t = work[(k, j)];
                    work[(k, j)] = work[(k + 1, j)];
                    work[(k + 1, j)] = t;
                }
                for c in 0..m {
                    let t = rhs[(k, c)];
                    rhs[(k, c)] = rhs[(k + 1, c)];
                    rhs[(k + 1, c)] = t;
                }
            }
            let pivot = work[(k, k)];
            if pivot.norm() <= f64::EPSILON * scale {
                return Err(CoreError::Singular {
                    what: format!("sI − A at s = {s}"),
                    rcond: pivot.norm() / scale,
                });
            }
            if k + 1 < n {
                let f = work[(k + 1, k)] / pivot;
                if f != c64::new(0.0, 0.0) {
                    for j in k..n {
                        let t = work[(k, j)];
                        work[(k + 1, j)] -= f * t;
                    }
                    for c in 0..m {
                        let t = rhs[(k, c)];
                        rhs[(k + 1, c)] -= f * t;
                    }
                }
            }
        }
        for c in 0..m {
            for k in (0..n).rev() {
                let mut acc = rhs[(k, c)];
                for j in k + 1..n {
                    acc -= work[(k, j)] * rhs[(j, c)];
                }
                rhs[(k, c)] = acc / work[(k, k)];
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn random_matrix(n: usize, m: usize, seed: u64) -> Mat<f64> {
        // Small deterministic LCG so tests need no RNG crate.
        let mut state = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        Mat::from_fn(n, m, |_, _| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
    }

    fn diff_norm(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> f64 {
        max_abs((a.to_owned() - b.to_owned()).as_ref())
    }

    #[test]
    fn lu_solves_and_detects_singularity() {
        let a = random_matrix(6, 6, 1) + Mat::<f64>::identity(6, 6) * 3.0;
        let x = random_matrix(6, 2, 2);
        let b = &a * &x;
        let lu = Lu::factor(a.as_ref(), "A").unwrap();
        assert!(diff_norm(lu.solve(b.as_ref()).as_ref(), x.as_ref()) < 1e-12);
        let mut sing = a.clone();
        for j in 0..6 {
            sing[(5, j)] = sing[(4, j)];
        }
        let err = Lu::factor(sing.as_ref(), "test matrix").unwrap_err();
        assert!(matches!(err, CoreError::Singular { .. }));
        assert!(err.to_string().contains("test matrix"));
    }

    #[test]
    fn complex_lu_solves() {
        let n = 5;
        let ar = random_matrix(n, n, 3);
        let ai = random_matrix(n, n, 4);
        let a = Mat::from_fn(n, n, |i, j| {
            c64::new(ar[(i, j)] + if i == j { 4.0 } else { 0.0 }, ai[(i, j)])
        });
        let x = Mat::from_fn(n, 1, |i, _| c64::new(i as f64, 1.0));
        let b = &a * &x;
        let sol = solve_complex(a.as_ref(), b.as_ref(), "A").unwrap();
        for i in 0..n {
            assert!((sol[(i, 0)] - x[(i, 0)]).norm() < 1e-12);
        }
    }

    #[test]
    fn generalized_eigen_is_mass_normalized() {
        let n = 8;
        let r = random_matrix(n, n, 5);
        let k = r.transpose() * &r + Mat::<f64>::identity(n, n);
        let s = random_matrix(n, n, 6);
        let m = s.transpose() * &s + Mat::<f64>::identity(n, n) * 2.0;
        let e = symmetric_generalized_eigen(k.as_ref(), m.as_ref()).unwrap();
        let phi = &e.eigenvectors;
        let mm = phi.transpose() * &m * phi;
        let kk = phi.transpose() * &k * phi;
        for i in 0..n {
            for j in 0..n {
                let id = if i == j { 1.0 } else { 0.0 };
                assert!((mm[(i, j)] - id).abs() < 1e-10);
                let lam = if i == j { e.eigenvalues[i] } else { 0.0 };
                assert!((kk[(i, j)] - lam).abs() < 1e-9 * e.eigenvalues[n - 1]);
            }
        }
        assert!(e.eigenvalues.windows(2).all(|w| w[0] <= w[1]));
    }

    #[test]
    fn generalized_eigen_rejects_indefinite_mass() {
        let k = Mat::<f64>::identity(2, 2);
        let m = Mat::from_fn(2, 2, |i, j| if i == j { [1.0, -1.0][i] } else { 0.0 });
        assert!(matches!(
            symmetric_generalized_eigen(k.as_ref(), m.as_ref()),
            Err(CoreError::NotPositiveDefinite { .. })
        ));
    }

    #[test]
    fn general_eigen_of_rotation_generator() {
        // [[0, 1], [-4, 0]] has eigenvalues ±2i.
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-4.0, 0.0]][i][j]);
        let mut ev = eigenvalues(a.as_ref(), "A").unwrap();
        ev.sort_by(|x, y| x.im.total_cmp(&y.im));
        assert_relative_eq!(ev[0].im, -2.0, epsilon = 1e-12);
        assert_relative_eq!(ev[1].im, 2.0, epsilon = 1e-12);
        let e = eigen(a.as_ref(), "A").unwrap();
        let ac = to_complex(a.as_ref());
        let av = &ac * &e.eigenvectors;
        for j in 0..2 {
            for i in 0..2 {
                assert!((av[(i, j)] - e.eigenvectors[(i, j)] * e.eigenvalues[j]).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn least_squares_fits_a_line() {
        // y = 2 + 3x sampled exactly: the fit recovers it.
        let xs = [0.0, 1.0, 2.0, 3.0, 4.0];
        let a = Mat::from_fn(5, 2, |i, j| if j == 0 { 1.0 } else { xs[i] });
        let b = Mat::from_fn(5, 1, |i, _| 2.0 + 3.0 * xs[i]);
        let ls = least_squares(a.as_ref(), b.as_ref(), "line").unwrap();
        assert_relative_eq!(ls.solution[(0, 0)], 2.0, epsilon = 1e-12);
        assert_relative_eq!(ls.solution[(1, 0)], 3.0, epsilon = 1e-12);
        let under = Mat::<f64>::zeros(1, 2);
        assert!(least_squares(under.as_ref(), Mat::<f64>::zeros(1, 1).as_ref(), "x").is_err());
    }

    #[test]
    fn expm_of_rotation_and_diagonal() {
        let t = 0.7;
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, t], [-t, 0.0]][i][j]);
        let e = expm(a.as_ref()).unwrap();
        assert_relative_eq!(e[(0, 0)], t.cos(), epsilon = 1e-14);
        assert_relative_eq!(e[(0, 1)], t.sin(), epsilon = 1e-14);
        // Large norm forces squaring.
        let d = Mat::from_fn(2, 2, |i, j| if i == j { [-50.0, 3.0][i] } else { 0.0 });
        let e = expm(d.as_ref()).unwrap();
        assert_relative_eq!(e[(0, 0)], (-50f64).exp(), max_relative = 1e-12);
        assert_relative_eq!(e[(1, 1)], 3f64.exp(), max_relative = 1e-13);
    }

    /// U Σ Vᵀ reproduces A, and the singular values of diag(3, −2) are (3, 2).
    #[test]
    fn svd_reconstructs() {
        let a = random_matrix(5, 3, 11);
        let d = svd(a.as_ref(), "A").unwrap();
        let sigma = Mat::from_fn(5, 3, |i, j| if i == j { d.singular_values[i] } else { 0.0 });
        let back = &d.u * &sigma * d.v.transpose();
        assert!(diff_norm(back.as_ref(), a.as_ref()) < 1e-13);
        let g = Mat::from_fn(2, 2, |i, j| if i == j { [3.0, -2.0][i] } else { 0.0 });
        let s = svd(g.as_ref(), "diag").unwrap().singular_values;
        assert_relative_eq!(s[0], 3.0, epsilon = 1e-14);
        assert_relative_eq!(s[1], 2.0, epsilon = 1e-14);
        assert_relative_eq!(frobenius_norm(g.as_ref()), 13f64.sqrt(), epsilon = 1e-14);
    }

    /// Scalar case ẋ = a x + u: Φ = e^{aτ}, Γ₀ = (e^{aτ} − 1)/a, Γ₁ = (e^{aτ} − 1 − aτ)/a².
    #[test]
    fn hold_exponential_of_a_scalar_system() {
        let (a, tau) = (-3.0_f64, 0.2_f64);
        let e = hold_exponential(
            Mat::from_fn(1, 1, |_, _| a).as_ref(),
            Mat::from_fn(1, 1, |_, _| 1.0).as_ref(),
            tau,
        )
        .unwrap();
        let ea = (a * tau).exp();
        assert_relative_eq!(e[(0, 0)], ea, max_relative = 1e-14);
        assert_relative_eq!(e[(0, 1)], (ea - 1.0) / a, max_relative = 1e-13);
        assert_relative_eq!(
            e[(0, 2)],
            (ea - 1.0 - a * tau) / (a * a),
            max_relative = 1e-12
        );
        assert_relative_eq!(e[(1, 2)], tau, max_relative = 1e-14);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(32))]
        /// Q H Qᵀ reproduces A, H is Hessenberg, and the shifted solve equals a dense LU solve.
        #[test]
        fn hessenberg_reduction_and_shifted_solve(n in 1usize..12, seed in 0u64..1000, w in 0.1f64..50.0) {
            let a = random_matrix(n, n, seed);
            let hess = Hessenberg::reduce(a.as_ref()).unwrap();
            let back = &hess.q * &hess.h * hess.q.transpose();
            prop_assert!(diff_norm(back.as_ref(), a.as_ref()) < 1e-12);
            for j in 0..n { for i in j + 2..n { prop_assert!(hess.h[(i, j)] == 0.0); } }
            let s = c64::new(0.3, w);
            let b = Mat::from_fn(n, 2, |i, c| c64::new(1.0 + i as f64, c as f64));
            let shifted = Mat::from_fn(n, n, |i, j| {
                (if i == j { s } else { c64::new(0.0, 0.0) }) - c64::new(a[(i, j)], 0.0)
            });
            let direct = solve_complex(shifted.as_ref(), b.as_ref(), "sI-A").unwrap();
            let qt = to_complex(hess.q.transpose());
            let mut rhs = &qt * &b;
            let mut work = Mat::zeros(0, 0);
            hess.solve_shifted(s, rhs.as_mut(), &mut work).unwrap();
            let x = to_complex(hess.q.as_ref()) * &rhs;
            for c in 0..2 { for i in 0..n {
                prop_assert!((x[(i, c)] - direct[(i, c)]).norm() < 1e-10 * (1.0 + direct[(i, c)].norm()));
            }}
        }
    }
}

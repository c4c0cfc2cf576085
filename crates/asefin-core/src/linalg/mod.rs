//! Dense real and complex linear algebra: the one place in asefin that calls faer's
//! decompositions.
//!
//! Every function here is concrete in `f64` or [`c64`](crate::c64), so faer's generic code is compiled once,
//! in this crate (built optimized even in the test profile). Callers pass `what`, a short name
//! of the physical operand ("mass matrix", "AIC at k = 0.3"), which ends up in the error.
//!
//! One module per concept, each re-exported here so that `asefin_core::linalg::X` is the one
//! path callers use:
//!
//! | operation | function | module |
//! |---|---|---|
//! | LU solve A x = b | [`Lu`], [`ComplexLu`], [`solve`], [`solve_complex`] | `lu` |
//! | Cholesky A = L Lᵀ | [`Cholesky`] | `cholesky` |
//! | K φ = ω² M φ (symmetric, M > 0) | [`symmetric_generalized_eigen`] | [`eigen`](mod@eigen) |
//! | largest q pairs of A φ = μ B φ (Lanczos, inertia-checked) | [`symmetric_generalized_largest`] | [`eigen`](mod@eigen) |
//! | lowest modes of K φ = ω² M φ (subspace iteration) | [`subspace_iteration`] | [`eigen`](mod@eigen) |
//! | lowest modes of a sparse K φ = ω² M φ (shift-invert Lanczos, sparse Cholesky) | [`sparse_lowest_modes`], [`SparseSymmetric`] | [`eigen`](mod@eigen) |
//! | symmetric A = V Λ Vᵀ | [`symmetric_eigen`] | [`eigen`](mod@eigen) |
//! | general real A v = λ v | [`eigen()`], [`eigenvalues`] (own QR up to [`SMALL_EIGENVALUE_LIMIT`]) | [`eigen`](mod@eigen) |
//! | power-of-2 balancing T⁻¹AT | [`balance`], [`balance_in_place`] | [`eigen`](mod@eigen) |
//! | min ‖A x − b‖₂ | [`least_squares`], [`complex_least_squares`] | `lstsq` |
//! | A = U Σ Vᵀ | [`svd()`] | `svd` |
//! | e^A | [`expm()`] | `expm` |
//! | zero/first-order hold exp(τ[[A, F, 0], [0, 0, I], [0, 0, 0]]) | [`hold_exponential`] | `expm` |
//! | A = Q H Qᵀ, (sI − H) x = b | [`Hessenberg`] | `hessenberg` |
//! | shape and finiteness checks | [`ensure_square`], [`ensure_finite`], [`ensure_finite_complex`] | `checks` |
//! | max-abs, asymmetry, ‖A‖_F, real → complex | [`max_abs`], [`asymmetry`], [`frobenius_norm`], [`to_complex`] | `matrix` |

mod checks;
mod cholesky;
pub mod eigen;
mod expm;
mod hessenberg;
mod lstsq;
mod lu;
mod matrix;
mod svd;
#[cfg(test)]
pub(crate) mod test_util;

pub use checks::{ensure_finite, ensure_finite_complex, ensure_square};
pub use cholesky::Cholesky;
pub use eigen::{
    Eigen, SMALL_EIGENVALUE_LIMIT, SparseModes, SparseSymmetric, SquareEntries, SubspaceOptions,
    SymmetricEigen, balance, balance_in_place, eigen, eigenvalues, sparse_lowest_modes,
    subspace_iteration, symmetric_eigen, symmetric_generalized_eigen,
    symmetric_generalized_largest,
};
pub use expm::{expm, hold_exponential};
pub use hessenberg::Hessenberg;
pub use lstsq::{LeastSquares, complex_least_squares, least_squares};
pub use lu::{ComplexLu, Lu, LuFactor, solve, solve_complex};
pub use matrix::{asymmetry, frobenius_norm, max_abs, to_complex};
pub use svd::{Svd, svd};

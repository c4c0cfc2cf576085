//! Eigenproblems, one file per kind:
//!
//! - `symmetric`: A = V Λ Vᵀ and the symmetric-definite generalized
//!   problem K φ = λ M φ by Cholesky reduction — the free vibration modes of paper eq 2
//!   (F = 0), all of them ([`symmetric_generalized_eigen`]);
//! - `subspace`: the lowest q of them by subspace iteration with Rayleigh–Ritz (Bathe)
//!   ([`subspace_iteration`]), for structural models too large for the dense decomposition;
//! - `lanczos`: the largest q pairs of A φ = μ B φ by Lanczos with an inertia check
//!   ([`symmetric_generalized_largest`]): the lowest modes in the inverse form, for meshes of a
//!   few hundred degrees of freedom solved once per Monte Carlo sample;
//! - `general`: eigenvalues of general real matrices ([`eigenvalues`], [`eigen()`]) — the
//!   stability roots of the aeroservoelastic state matrix (eq 24) at every flight point;
//! - `small`: asefin's own balanced Hessenberg–Francis QR for matrices up to
//!   [`SMALL_EIGENVALUE_LIMIT`] states, which [`eigenvalues`] uses;
//! - `balance`: the power-of-2 diagonal balancing T⁻¹AT ([`balance`], [`balance_in_place`]).

mod balance;
mod general;
mod lanczos;
mod small;
mod sparse;
mod subspace;
mod symmetric;

pub use balance::{SquareEntries, balance, balance_in_place};
pub use general::{Eigen, eigen, eigenvalues};
pub use lanczos::symmetric_generalized_largest;
pub use small::SMALL_EIGENVALUE_LIMIT;
pub use sparse::{SparseModes, SparseSymmetric, sparse_lowest_modes};
pub use subspace::{SubspaceOptions, subspace_iteration};
pub use symmetric::{SymmetricEigen, symmetric_eigen, symmetric_generalized_eigen};

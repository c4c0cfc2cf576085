//! # asefin-core
//!
//! The shared foundation of asefin: every other crate does its dense linear algebra, its
//! atmosphere look-ups and its error reporting through this crate, so that each mechanism
//! exists exactly once.
//!
//! What it owns:
//! - [`linalg`]: dense real and complex linear algebra on [faer] — LU solve ([`linalg::Lu`],
//!   [`linalg::ComplexLu`]), Cholesky, the symmetric generalized eigenproblem
//!   K φ = ω² M φ (eq 2 of the paper with F = 0; all modes, or the lowest ones by subspace
//!   iteration, [`linalg::eigen`](mod@linalg::eigen)), general real eigenvalues, least squares,
//!   the matrix exponential, Hessenberg reduction and shifted Hessenberg solves (the
//!   frequency-response kernel of the LTI algebra).
//! - [`geometry`]: small fixed-size geometry on nalgebra and the two conversions between
//!   nalgebra and faer matrices.
//! - [`atmosphere`]: the ISA-1976 standard atmosphere (0–84.852 km geopotential).
//! - [`flight`]: the one flight-condition type (altitude, ρ, a, U, M, q) and the `[flight]`
//!   section it is built from.
//! - [`state_space`]: the LTI [`StateSpace`] type with named signals (its algebra lives in
//!   `asefin-statespace`).
//! - [`check`]: the one implementation of the scalar range checks (finite, > 0, ≥ 0) that
//!   every crate's input validation uses.
//! - [`cost`]: estimated memory and work of a computation, checked against the model's limits
//!   before it starts.
//! - [`io`]: atomic file output (temporary file + rename), the one way results are written.
//! - [`source`]: [`Source`], where a model ingredient comes from (computed, JSON, Nastran).
//! - [`optimize`]: the Nelder–Mead simplex minimizer (lag-root optimization, calibration).
//! - [`units`]: degree/radian conversions used at the input/output edges.
//! - [`CoreError`]: the error type of these operations.
//!
//! Conventions: SI units throughout; angles in radians inside, degrees only at the edges in
//! names ending `_deg`. Complex scalars are [`c64`].
//!
//! ```
//! use asefin_core::{linalg, Mat};
//! // Two-mass spring chain: K φ = ω² M φ.
//! let k = Mat::from_fn(2, 2, |i, j| [[2.0, -1.0], [-1.0, 1.0]][i][j]);
//! let m = Mat::from_fn(2, 2, |i, j| if i == j { 1.0 } else { 0.0 });
//! let modes = linalg::symmetric_generalized_eigen(k.as_ref(), m.as_ref()).unwrap();
//! let expected = (3.0 - 5f64.sqrt()) / 2.0;
//! assert!((modes.eigenvalues[0] - expected).abs() < 1e-12);
//! ```

#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod atmosphere;
pub mod check;
pub mod cost;
mod error;
pub mod flight;
pub mod geometry;
pub mod io;
pub mod linalg;
pub mod optimize;
pub mod source;
pub mod state_space;
pub mod units;

pub use error::{CoreError, KeyProblem};
pub use faer::{Col, ColRef, Mat, MatMut, MatRef, Par, c64};
pub use source::Source;
pub use state_space::StateSpace;

/// Result type of asefin-core operations.
pub type Result<T, E = CoreError> = std::result::Result<T, E>;

/// Makes faer run every decomposition on the calling thread.
///
/// Call this inside work that is already parallel (a rayon sweep over flight conditions or
/// reduced frequencies): nested parallelism only adds contention on small matrices.
pub fn use_sequential_linear_algebra() {
    faer::set_global_parallelism(Par::Seq);
}

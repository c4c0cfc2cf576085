//! Deterministic test matrices and a matrix distance, shared by the unit tests of the
//! linear-algebra modules.

use super::max_abs;
use faer::{Mat, MatRef};

/// An n × m matrix of pseudo-random entries in [−1, 1) from a small LCG seeded by `seed`
/// (so tests need no RNG crate).
pub(crate) fn random_matrix(n: usize, m: usize, seed: u64) -> Mat<f64> {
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

/// max |a_ij − b_ij|.
pub(crate) fn diff_norm(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> f64 {
    max_abs((a.to_owned() - b.to_owned()).as_ref())
}

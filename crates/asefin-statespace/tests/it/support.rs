//! What the test modules share: deterministic pseudo-random data.

use asefin_core::Mat;

/// Deterministic pseudo-random numbers in (−1, 1) (a 64-bit linear congruential generator,
/// Knuth's MMIX constants).
pub struct Lcg(pub u64);

impl Lcg {
    /// The next number in (−1, 1).
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// An r × c matrix of numbers in (−scale, scale).
    pub fn mat(&mut self, r: usize, c: usize, scale: f64) -> Mat<f64> {
        Mat::from_fn(r, c, |_, _| scale * self.next())
    }
}

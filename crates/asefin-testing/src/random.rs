//! Deterministic pseudo-random test data: [`Lcg`], a 64-bit linear congruential generator, so
//! that the tests and benchmarks of every crate draw the same reproducible numbers from one
//! implementation and need no random-number crate.

use asefin_core::Mat;

/// Deterministic pseudo-random numbers in [−1, 1) (dimensionless): a 64-bit linear congruential
/// generator with Knuth's MMIX multiplier and increment; the field is its state, the seed.
///
/// ```
/// use asefin_testing::random::Lcg;
/// let (mut a, mut b) = (Lcg(7), Lcg(7));
/// let x = a.next();
/// assert!((-1.0..1.0).contains(&x));
/// assert_eq!(x, b.next());
/// ```
pub struct Lcg(pub u64);

impl Lcg {
    /// The next number in [−1, 1) (the state's top 53 bits).
    #[allow(clippy::should_implement_trait)] // an endless stream of numbers, not an `Option`
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// A `rows` × `cols` matrix of such numbers, drawn in `Mat::from_fn` order.
    pub fn matrix(&mut self, rows: usize, cols: usize) -> Mat<f64> {
        Mat::from_fn(rows, cols, |_, _| self.next())
    }

    /// A `rows` × `cols` matrix of such numbers times `scale`, in [−scale, scale).
    pub fn scaled_matrix(&mut self, rows: usize, cols: usize, scale: f64) -> Mat<f64> {
        Mat::from_fn(rows, cols, |_, _| scale * self.next())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same seed gives the same numbers, all in [−1, 1), and a different seed others;
    /// the mean of many is near 0 (a uniform stream on [−1, 1)).
    #[test]
    fn numbers_are_reproducible_in_range_and_centred() {
        let (mut a, mut b, mut c) = (Lcg(42), Lcg(42), Lcg(43));
        let xs: Vec<f64> = (0..10_000).map(|_| a.next()).collect();
        assert!(xs.iter().all(|x| (-1.0..1.0).contains(x)));
        assert!(xs.iter().all(|&x| x == b.next()));
        assert_ne!(xs[0], c.next());
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        assert!(mean.abs() < 0.03, "mean {mean}");
    }

    /// A matrix draws its entries from the stream in order, a scaled one times its scale.
    #[test]
    fn matrices_draw_from_the_stream() {
        let (mut a, mut b) = (Lcg(5), Lcg(5));
        let m = a.matrix(2, 3);
        let s = a.scaled_matrix(3, 1, 0.25);
        for j in 0..3 {
            for i in 0..2 {
                assert_eq!(m[(i, j)], b.next());
            }
        }
        for i in 0..3 {
            assert_eq!(s[(i, 0)], 0.25 * b.next());
        }
    }
}

//! # asefin-testing
//!
//! Independent reference solutions and shared fixtures for asefin's test suites, examples and
//! benchmarks (a dev-dependency only, on asefin-core): what two crates' tests would otherwise
//! each write again.
//!
//! What it owns:
//! - here, at the crate root: the Bessel functions J₀, J₁, Y₀, Y₁ and Theodorsen's function
//!   C(k), used as the exact unsteady-aerodynamics truth by the doublet-lattice (strip-theory
//!   limit), RFA (Theodorsen fit) and flutter (typical section) validations, and R. T. Jones'
//!   approximation of C(k);
//! - [`random`]: [`random::Lcg`], the deterministic pseudo-random test data of every crate;
//! - [`matrices`]: small matrices test models are built from (diagonal modal matrices);
//! - [`systems`]: small systems whose flutter point is known in closed form;
//! - [`tables`]: the entries of one Mach number out of Nastran's (Mach, k) lists.
//!
//! Bessel functions of the first and second kind, orders 0 and 1, from their ascending series
//! (Abramowitz & Stegun 9.1.10, 9.1.11 with ψ(m+1) = −γ + H_m):
//!   J_n(x) = Σ_m (−1)^m (x/2)^{2m+n} / (m!(m+n)!),
//!   Y_0(x) = (2/π)(ln(x/2) + γ) J_0(x) + (2/π) Σ_{m≥1} (−1)^{m+1} H_m (x²/4)^m/(m!)²,
//!   Y_1(x) = (2/π)(ln(x/2) + γ) J_1(x) − 2/(πx) − (1/π) Σ_{m≥0} (−1)^m (H_m + H_{m+1})
//!            (x/2)^{2m+1}/(m!(m+1)!).
//! Summed until the terms fall below 1e-17 of the sum; accurate to about 1e-14 absolute for
//! 0 < x ≤ 8 (checked against A&S Table 9.1 below).
//!
//! ```
//! // C(k) → 1 as k → 0 and → 1/2 as k → ∞.
//! let c = asefin_testing::theodorsen(1e-6);
//! assert!((c.re - 1.0).abs() < 1e-4);
//! ```

pub mod matrices;
pub mod random;
pub mod systems;
pub mod tables;

use num_complex::Complex64 as c64;

const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

fn series(x: f64, order: u32, coefficient: impl Fn(u32) -> f64) -> f64 {
    // Σ_m (−1)^m c_m (x/2)^{2m+order} / (m!(m+order)!)
    let h = 0.5 * x;
    let mut term = h.powi(order as i32) / (1..=order).map(f64::from).product::<f64>();
    let mut sum = 0.0;
    for m in 0..200u32 {
        let t = term * coefficient(m);
        sum += t;
        if m > 2 && t.abs() < 1e-17 * sum.abs().max(1e-300) && term.abs() < 1e-17 {
            break;
        }
        term *= -h * h / (f64::from(m + 1) * f64::from(m + 1 + order));
    }
    sum
}

fn harmonic(m: u32) -> f64 {
    (1..=m).map(|i| 1.0 / f64::from(i)).sum()
}

/// J_0(x).
pub fn j0(x: f64) -> f64 {
    series(x, 0, |_| 1.0)
}

/// J_1(x).
pub fn j1(x: f64) -> f64 {
    series(x, 1, |_| 1.0)
}

/// Y_0(x), x > 0.
pub fn y0(x: f64) -> f64 {
    let pi = std::f64::consts::PI;
    (2.0 / pi) * ((0.5 * x).ln() + EULER_GAMMA) * j0(x) - (2.0 / pi) * series(x, 0, harmonic)
}

/// Y_1(x), x > 0.
pub fn y1(x: f64) -> f64 {
    let pi = std::f64::consts::PI;
    (2.0 / pi) * ((0.5 * x).ln() + EULER_GAMMA) * j1(x)
        - 2.0 / (pi * x)
        - (1.0 / pi) * series(x, 1, |m| harmonic(m) + harmonic(m + 1))
}

/// Theodorsen's function C(k) = H1⁽²⁾(k) / (H1⁽²⁾(k) + i·H0⁽²⁾(k)), H_n⁽²⁾ = J_n − i·Y_n;
/// C(0) = 1.
pub fn theodorsen(k: f64) -> c64 {
    if k == 0.0 {
        return c64::new(1.0, 0.0);
    }
    let h0 = c64::new(j0(k), -y0(k));
    let h1 = c64::new(j1(k), -y1(k));
    h1 / (h1 + c64::new(0.0, 1.0) * h0)
}

/// R. T. Jones' approximation C(p) ≈ 1 − 0.165·p/(p + 0.0455) − 0.335·p/(p + 0.3) at p = i·k.
pub fn jones(k: f64) -> c64 {
    let p = c64::new(0.0, k);
    1.0 - 0.165 * p / (p + 0.0455) - 0.335 * p / (p + 0.3)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Abramowitz & Stegun Table 9.1 (x = 1, 2) and the first zero of J0 (Table 9.5).
    #[test]
    fn bessel_values_match_tables() {
        let cases = [
            (
                1.0,
                0.765_197_686_557_966_6,
                0.440_050_585_744_933_5,
                0.088_256_964_215_676_96,
                -0.781_212_821_300_288_7,
            ),
            (
                2.0,
                0.223_890_779_141_235_7,
                0.576_724_807_756_873_4,
                0.510_375_672_649_745_1,
                -0.107_032_431_540_937_5,
            ),
        ];
        for (x, j0v, j1v, y0v, y1v) in cases {
            assert!((j0(x) - j0v).abs() < 1e-14, "J0({x})");
            assert!((j1(x) - j1v).abs() < 1e-14, "J1({x})");
            assert!((y0(x) - y0v).abs() < 1e-14, "Y0({x})");
            assert!((y1(x) - y1v).abs() < 1e-14, "Y1({x})");
        }
        assert!(j0(2.404_825_557_695_773).abs() < 1e-14);
    }

    /// Theodorsen's C(k) = F + iG at k = 0.1, 0.5, 1: F = 0.8319, 0.5979, 0.5394 and
    /// G = −0.1723, −0.1507, −0.1003 (Bisplinghoff, Ashley & Halfman, *Aeroelasticity*,
    /// Table 5-1), to the table's 2e-4.
    #[test]
    fn theodorsen_matches_the_published_table() {
        for (k, f, g) in [
            (0.1, 0.8319, -0.1723),
            (0.5, 0.5979, -0.1507),
            (1.0, 0.5394, -0.1003),
        ] {
            let c = theodorsen(k);
            assert!(
                (c.re - f).abs() < 2e-4 && (c.im - g).abs() < 2e-4,
                "C({k}) = {c}"
            );
        }
    }
}

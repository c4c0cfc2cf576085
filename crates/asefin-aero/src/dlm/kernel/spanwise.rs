//! The spanwise integration of the kernel along a doublet line (Rodden, Taylor & McIntosh 1998):
//! the numerators sampled at ξ = −1, −½, 0, ½, 1 are fitted by quartics and integrated against
//! 1/((ξ−ŷ)²+ẑ²) and 1/((ξ−ŷ)²+ẑ²)² in closed form (near field) or by Gauss–Legendre
//! quadrature (far field); [`spanwise_weights`] folds the constant quartic fit into the weights.

#[cfg(test)]
use num_complex::Complex64 as c64;

/// Weights W₁, W₂ such that ∫_{−1}^{1} p₁/((ξ−ŷ)²+ẑ²) dξ = Σ_m W₁ₘ P₁(ξ_m) and
/// ∫ p₂/((ξ−ŷ)²+ẑ²)² dξ = Σ_m W₂ₘ P₂(ξ_m) for the quartics p through the samples at
/// ξ_m = −1, −½, 0, ½, 1: the moments M_n = ∫ξⁿ/(…)dξ contracted with the (constant) quartic
/// fit. Same near/far-field and planar rules as `spanwise_integrals`.
pub(crate) fn spanwise_weights(yh: f64, zh: f64, planar: bool) -> ([f64; 5], [f64; 5]) {
    let a = if planar { 0.0 } else { zh * zh };
    let mut mom1 = [0.0; 5];
    let mut mom2 = [0.0; 5];
    if yh * yh + a > NEAR_FIELD * NEAR_FIELD {
        for (x, w) in GAUSS_8 {
            for xi in [x, -x] {
                let inv = 1.0 / ((xi - yh) * (xi - yh) + a);
                let (w1, w2) = (w * inv, w * inv * inv);
                let mut pw = 1.0;
                for n in 0..5 {
                    mom1[n] += w1 * pw;
                    mom2[n] += w2 * pw;
                    pw *= xi;
                }
            }
        }
    } else {
        let (m1, m2) = near_field_moments(yh, zh, planar);
        // ξⁿ = (τ + ŷ)ⁿ = Σ_m C(n,m) ŷ^{n−m} τᵐ
        let y = yh;
        let shift = |m: &[f64; 5]| -> [f64; 5] {
            let y2 = y * y;
            [
                m[0],
                m[1] + y * m[0],
                m[2] + 2.0 * y * m[1] + y2 * m[0],
                m[3] + 3.0 * y * m[2] + 3.0 * y2 * m[1] + y2 * y * m[0],
                m[4] + 4.0 * y * m[3] + 6.0 * y2 * m[2] + 4.0 * y2 * y * m[1] + y2 * y2 * m[0],
            ]
        };
        mom1 = shift(&m1);
        if !planar {
            mom2 = shift(&m2);
        }
    }
    (contract_with_quartic(&mom1), contract_with_quartic(&mom2))
}

/// The near-field moments in τ = ξ − ŷ over [−1 − ŷ, 1 − ŷ], in closed form: M₁ₙ = ∫ τⁿ/(τ² + a) dτ
/// and M₂ₙ = ∫ τⁿ/(τ² + a)² dτ, n = 0…4, a = ẑ². With `planar` (a = 0), M₁ is Hadamard's finite
/// part of ∫ τⁿ/τ² and M₂ is not computed (zeros). The recurrences lower the power by τ² = (τ² + a) − a.
fn near_field_moments(yh: f64, zh: f64, planar: bool) -> ([f64; 5], [f64; 5]) {
    let (t1, t2) = (-1.0 - yh, 1.0 - yh);
    let mut m1 = [0.0; 5];
    let mut m2 = [0.0; 5];
    if planar {
        m1[0] = 1.0 / t1 - 1.0 / t2;
        m1[1] = (t2 / t1).abs().ln();
        m1[2] = t2 - t1;
        m1[3] = 0.5 * (t2 * t2 - t1 * t1);
        m1[4] = (t2 * t2 * t2 - t1 * t1 * t1) / 3.0;
        return (m1, m2);
    }
    let a = zh * zh;
    let z = zh.abs();
    let (f0, g0) = if t1 * t2 > 0.0 {
        let p = a + t1 * t2;
        let x = z * (t2 - t1) / p;
        let h = atan_remainder(x);
        let f0 = (t2 - t1) / p * (1.0 + x * x * h);
        let g0 = (t2 - t1) / (2.0 * p)
            * ((2.0 * a + t1 * t1 + t2 * t2) / ((t1 * t1 + a) * (t2 * t2 + a))
                + h * (t2 - t1) * (t2 - t1) / (p * p));
        (f0, g0)
    } else {
        let at = |t: f64| (t / z).atan();
        let g = |t: f64| t / (2.0 * a * (t * t + a)) + at(t) / (2.0 * a * z);
        ((at(t2) - at(t1)) / z, g(t2) - g(t1))
    };
    let (q1, q2) = (t1 * t1 + a, t2 * t2 + a);
    m1[0] = f0;
    m1[1] = 0.5 * (q2 / q1).ln();
    m1[2] = (t2 - t1) - a * f0;
    m1[3] = 0.5 * (t2 * t2 - t1 * t1) - a * m1[1];
    m1[4] = (t2 * t2 * t2 - t1 * t1 * t1) / 3.0 - a * m1[2];
    m2[0] = g0;
    m2[1] = 0.5 * (1.0 / q1 - 1.0 / q2);
    m2[2] = f0 - a * g0;
    m2[3] = m1[1] - a * m2[1];
    m2[4] = m1[2] - a * m2[2];
    (m1, m2)
}

/// W_m = Σ_n C_nm M_n, C the quartic-fit matrix (c = C f for samples at −1, −½, 0, ½, 1).
#[inline]
fn contract_with_quartic(m: &[f64; 5]) -> [f64; 5] {
    const S: f64 = 1.0 / 6.0;
    const T: f64 = 2.0 / 3.0;
    const F: f64 = 4.0 / 3.0;
    const E: f64 = 8.0 / 3.0;
    [
        S * m[1] - S * m[2] - T * m[3] + T * m[4],
        -F * m[1] + E * m[2] + F * m[3] - E * m[4],
        m[0] - 5.0 * m[2] + 4.0 * m[4],
        F * m[1] + E * m[2] - F * m[3] - E * m[4],
        -S * m[1] - S * m[2] + T * m[3] + T * m[4],
    ]
}

/// Gauss–Legendre nodes and weights (8 points on [−1, 1]).
const GAUSS_8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// Receiving points closer than this (in doublet semi-widths) use the closed-form moments.
const NEAR_FIELD: f64 = 4.0;

/// Quartic through samples at ξ = −1, −½, 0, ½, 1: coefficients c₀…c₄ of Σ c_n ξⁿ.
#[cfg(test)]
pub(crate) fn quartic_coefficients(f: &[c64; 5]) -> [c64; 5] {
    let c0 = f[2];
    let e1 = 0.5 * (f[3] + f[1]) - c0;
    let e2 = 0.5 * (f[4] + f[0]) - c0;
    let o1 = 0.5 * (f[3] - f[1]);
    let o2 = 0.5 * (f[4] - f[0]);
    let c4 = (e2 - 4.0 * e1) * (4.0 / 3.0);
    let c2 = e2 - c4;
    let c3 = (o2 - 2.0 * o1) * (4.0 / 3.0);
    let c1 = o2 - c3;
    [c0, c1, c2, c3, c4]
}

#[cfg(test)]
pub(super) fn eval_quartic(c: &[c64; 5], x: f64) -> c64 {
    (((c[4] * x + c[3]) * x + c[2]) * x + c[1]) * x + c[0]
}

/// (atan X / X − 1) / X², stable for small X.
#[inline]
fn atan_remainder(x: f64) -> f64 {
    let x2 = x * x;
    if x2 < 1e-2 {
        -1.0 / 3.0 + x2 * (0.2 + x2 * (-1.0 / 7.0 + x2 * (1.0 / 9.0 - x2 / 11.0)))
    } else {
        (x.atan() / x - 1.0) / x2
    }
}

/// ∫_{−1}^{1} p₁(ξ)/((ξ−ŷ)²+ẑ²) dξ and ∫ p₂(ξ)/((ξ−ŷ)²+ẑ²)² dξ for quartics p₁, p₂ in the
/// normalized spanwise coordinate ξ = η/e (ŷ = ȳ/e, ẑ = z̄/e). With `planar`, ẑ is taken as 0,
/// the first integral is Hadamard's finite part and the second is not computed.
/// (Reference form of `spanwise_weights`, used by the tests.)
#[cfg(test)]
pub(crate) fn spanwise_integrals(
    c1: &[c64; 5],
    c2: &[c64; 5],
    yh: f64,
    zh: f64,
    planar: bool,
) -> (c64, c64) {
    let zero = c64::new(0.0, 0.0);
    let a = if planar { 0.0 } else { zh * zh };
    if yh * yh + a > NEAR_FIELD * NEAR_FIELD {
        let (mut s1, mut s2) = (zero, zero);
        for (x, w) in GAUSS_8 {
            for xi in [x, -x] {
                let d = (xi - yh) * (xi - yh) + a;
                let inv = 1.0 / d;
                s1 += eval_quartic(c1, xi) * (w * inv);
                if !planar {
                    s2 += eval_quartic(c2, xi) * (w * inv * inv);
                }
            }
        }
        return (s1, s2);
    }
    // Re-expand Σ c_n ξⁿ around ξ = ŷ: Σ d_m τᵐ, τ = ξ − ŷ.
    let shift = |c: &[c64; 5]| -> [c64; 5] {
        let y = yh;
        let y2 = y * y;
        [
            c[0] + c[1] * y + c[2] * y2 + c[3] * (y2 * y) + c[4] * (y2 * y2),
            c[1] + c[2] * (2.0 * y) + c[3] * (3.0 * y2) + c[4] * (4.0 * y2 * y),
            c[2] + c[3] * (3.0 * y) + c[4] * (6.0 * y2),
            c[3] + c[4] * (4.0 * y),
            c[4],
        ]
    };
    let (m1, m2) = near_field_moments(yh, zh, planar);
    let d1 = shift(c1);
    let s1 = d1
        .iter()
        .zip(m1.iter())
        .fold(zero, |acc, (d, m)| acc + d * *m);
    if planar {
        return (s1, zero);
    }
    let d2 = shift(c2);
    let s2 = d2
        .iter()
        .zip(m2.iter())
        .fold(zero, |acc, (d, m)| acc + d * *m);
    (s1, s2)
}

//! The doublet-lattice kernel: Landahl's K₁, K₂ with Desmarais' approximation of the integrals
//! I₁, I₂, the steady parts K₁₀, K₂₀, and the quartic spanwise integration of Rodden, Taylor &
//! McIntosh (1998); the steady horseshoe-vortex influence of the vortex-lattice method.
//!
//! Normalwash at receiving point r due to a unit pressure jump ΔCp = 1 on sending box s
//! (positive along the box normal), divided by the free-stream speed U:
//!
//! D_rs = D⁰_rs (horseshoe, Prandtl–Glauert) − (Δx_s / 8π) ∫_{−e}^{e} [P₁(η)/r₁² + P₂(η)/r₁⁴] dη,
//!
//! P₁ = (K₁ e^{−iωx₀/U} − K₁₀) T₁,  P₂ = (K₂ e^{−iωx₀/U} − K₂₀) T₂,
//!
//! K₁ = −I₁ − M r₁ e^{−ik₁u₁} / (R √(1+u₁²)),  K₁₀ = −1 − x₀/R,
//!
//! K₂ = 3I₂ + i k₁ M² r₁² e^{−ik₁u₁}/(R² √(1+u₁²))
//!      + M r₁ e^{−ik₁u₁} [(1+u₁²) β² r₁²/R² + 2 + M r₁ u₁/R] / (R (1+u₁²)^{3/2}),
//!
//! K₂₀ = 2 + (x₀/R)(2 + β² r₁²/R²),
//!
//! with x₀, r₁ the streamwise and cross-flow distances of r from the doublet-line point,
//! β² = 1 − M², R = √(x₀² + β² r₁²), u₁ = (M R − x₀)/(β² r₁), k₁ = ω r₁ / U,
//! T₁ = n_r·n_s, T₂ = (n_s·r₀)(n_r·r₀) (Rodden, Giesing & Kálmán 1972 form with T₂ ∝ r₁²),
//! I₁ = ∫_{u₁}^∞ e^{−ik₁u}/(1+u²)^{3/2} du, 3I₂ = ∫_{u₁}^∞ 3 e^{−ik₁u}/(1+u²)^{5/2} du.
//! With 1 − u/√(1+u²) ≈ Σ₁¹² a_n e^{−p_n u}, p_n = 2ⁿ b (Desmarais 1982) both integrals
//! are closed-form for u₁ ≥ 0; for u₁ < 0 I(u₁) = 2 Re I(0) − conj I(|u₁|).
//!
//! With this sign convention of K₁ and K₂ (Rodden et al. 1972, K₁₀ = −1 − x₀/R) the
//! normalwash is the *negative* of the line integral: the steady kernel integrated along the
//! line, −(Δx/8π)∫(K₁₀T₁/r₁² + K₂₀T₂/r₁⁴)dη, equals the horseshoe-vortex normalwash with
//! Γ = U ΔCp Δx / 2 (a unit test checks it by quadrature). So
//! D_rs = D⁰_rs − (Δx_s/8π)∫[P₁/r₁² + P₂/r₁⁴]dη.

use num_complex::Complex64 as c64;
#[cfg(test)]
use std::f64::consts::PI;

/// Desmarais' coefficients a_n of 1 − u/√(1+u²) ≈ Σ a_n e^{−2ⁿ b u} (Desmarais 1982).
pub(crate) const DESMARAIS_A: [f64; 12] = [
    0.000319759140,
    -0.000055461471,
    0.002726074362,
    0.005749551566,
    0.031455895072,
    0.106031126212,
    0.406838011567,
    0.798112357155,
    -0.417749229098,
    0.077480713894,
    -0.012677284771,
    0.001787032960,
];
/// Desmarais' exponent scale b (p_n = 2ⁿ b).
pub(crate) const DESMARAIS_B: f64 = 0.009054814793;

/// |z̄|/e at or below which a sending/receiving pair is treated as coplanar (Nastran's 0.001).
pub(crate) const PLANAR_TOLERANCE: f64 = 1e-3;

/// f(u) = 1 − u/√(1+u²), without cancellation for large u > 0.
#[inline]
fn one_minus_u_over_root(u: f64) -> f64 {
    let s = (1.0 + u * u).sqrt();
    if u >= 0.0 {
        1.0 / (s * (s + u))
    } else {
        1.0 - u / s
    }
}

/// I₁ and 3I₂ for u ≥ 0 (Desmarais' exponential sum, closed form; reference form of
/// `Sample::numerators`, used by the tests).
#[cfg(test)]
fn integrals_nonnegative(u: f64, k1: f64) -> (c64, c64) {
    let mut q = (-2.0 * DESMARAIS_B * u).exp();
    let mut p = 2.0 * DESMARAIS_B;
    let (mut i0r, mut i0i, mut j0r, mut j0i) = (0.0, 0.0, 0.0, 0.0);
    let k2 = k1 * k1;
    for a in DESMARAIS_A {
        let w = a * q;
        if w == 0.0 {
            break;
        }
        let den = 1.0 / (p * p + k2);
        // 1/(p + i k1) = (p − i k1)/den
        let (ir, ii) = (p * den, -k1 * den);
        i0r += w * ir;
        i0i += w * ii;
        // u/(p+ik1) + 1/(p+ik1)²
        let (sr, si) = (ir * ir - ii * ii, 2.0 * ir * ii);
        j0r += w * (u * ir + sr);
        j0i += w * (u * ii + si);
        q *= q;
        p *= 2.0;
    }
    let f = one_minus_u_over_root(u);
    let one_u2 = 1.0 + u * u;
    let (s, c) = (k1 * u).sin_cos();
    let phase = c64::new(c, -s);
    // −i k1 I0 = k1 i0i − i k1 i0r
    let i1 = phase * c64::new(f + k1 * i0i, -k1 * i0r);
    let g = 2.0 * f - u / (one_u2 * one_u2.sqrt());
    let i2x3 = phase * c64::new(g + k1 * i0i + k2 * j0r, k1 * u * f - k1 * i0r + k2 * j0i);
    (i1, i2x3)
}

/// I₁(u₁, k₁) and 3I₂(u₁, k₁) for any real u₁ (reference form).
#[cfg(test)]
pub(crate) fn kernel_integrals(u: f64, k1: f64) -> (c64, c64) {
    if u >= 0.0 {
        integrals_nonnegative(u, k1)
    } else {
        let (a0, b0) = integrals_nonnegative(0.0, k1);
        let (a, b) = integrals_nonnegative(-u, k1);
        (
            c64::new(2.0 * a0.re - a.re, a.im),
            c64::new(2.0 * b0.re - b.re, b.im),
        )
    }
}

/// Flow parameters of one kernel evaluation (reference form).
#[cfg(test)]
#[derive(Debug, Clone, Copy)]
pub(crate) struct Flow {
    /// Mach number.
    pub mach: f64,
    /// β² = 1 − M².
    pub beta2: f64,
    /// ω/U = k / b_ref [1/m].
    pub omega_over_u: f64,
}

/// The oscillatory increments P₁ (and P₂ when `nonplanar`) of the numerators at one point of
/// the doublet line. `y`, `z` are the receiving point's coordinates relative to the line point
/// in the sending box's frame (along d_s and n_s) \[m\], `t1` = n_r·n_s, `nr_ds` = n_r·d_s.
#[cfg(test)]
pub(crate) fn incremental_numerators(
    x0: f64,
    y: f64,
    z: f64,
    t1: f64,
    nr_ds: f64,
    flow: &Flow,
    nonplanar: bool,
) -> (c64, c64) {
    let (sx, cx) = (flow.omega_over_u * x0).sin_cos();
    let phase_x = c64::new(cx, -sx);
    let r1sq = y * y + z * z;
    let r1 = r1sq.sqrt();
    let scale = x0.abs().max(r1);
    if r1 <= 1e-12 * scale || scale == 0.0 {
        // r₁ → 0: u₁ → −∞ (x₀ > 0): K₁ → −2, K₁₀ → −2; u₁ → +∞ (x₀ < 0): K₁, K₁₀ → 0.
        let p1 = if x0 > 0.0 {
            (c64::new(2.0, 0.0) - 2.0 * phase_x) * t1
        } else {
            c64::new(0.0, 0.0)
        };
        return (p1, c64::new(0.0, 0.0));
    }
    let (mach, beta2) = (flow.mach, flow.beta2);
    let big_r = (x0 * x0 + beta2 * r1sq).sqrt();
    let u1 = (mach * big_r - x0) / (beta2 * r1);
    let k1 = flow.omega_over_u * r1;
    let (i1, i2x3) = kernel_integrals(u1, k1);
    let one_u2 = 1.0 + u1 * u1;
    let root = one_u2.sqrt();
    let (su, cu) = (k1 * u1).sin_cos();
    let phase_u = c64::new(cu, -su);
    let mr_r = mach * r1 / big_r;
    let k1_full = -i1 - phase_u * (mr_r / root);
    let k10 = -1.0 - x0 / big_r;
    let p1 = (k1_full * phase_x - k10) * t1;
    if !nonplanar {
        return (p1, c64::new(0.0, 0.0));
    }
    let b2r2_r2 = beta2 * r1sq / (big_r * big_r);
    let k2_full = i2x3
        + c64::new(0.0, k1) * phase_u * (mr_r * mr_r / root)
        + phase_u * (mr_r * (one_u2 * b2r2_r2 + 2.0 + mr_r * u1) / (one_u2 * root));
    let k20 = 2.0 + (x0 / big_r) * (2.0 + b2r2_r2);
    let t2 = z * (nr_ds * y + t1 * z);
    (p1, (k2_full * phase_x - k20) * t2)
}

/// (sin x, cos x) by Cody–Waite reduction to |r| ≤ π/4 and Taylor polynomials (degree 17/18,
/// truncation < 1e-19): about three times faster than the libm call in the kernel loop, within
/// a few ulp for |x| < 1e6 (tested against `f64::sin_cos`).
#[inline]
pub(crate) fn fast_sin_cos(x: f64) -> (f64, f64) {
    const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
    // π/2 split in a 33-bit head and its tail (fdlibm's pio2_1, pio2_1t).
    const PIO2_HI: f64 = 1.570_796_326_734_125_6;
    const PIO2_LO: f64 = 6.077_100_506_506_192e-11;
    if x.is_nan() || x.abs() >= 1e6 {
        return x.sin_cos();
    }
    // Nearest integer to x·2/π by the 1.5·2⁵² shift (exact for |x·2/π| < 2⁵¹, ties to even):
    // `f64::round` is a libm call on the baseline x86-64 target, and it showed in the profile.
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let j = (x * TWO_OVER_PI + SHIFT) - SHIFT;
    let r = (x - j * PIO2_HI) - j * PIO2_LO;
    let r2 = r * r;
    // sin r = r Σ (−1)ⁿ r²ⁿ/(2n+1)!, cos r = Σ (−1)ⁿ r²ⁿ/(2n)!
    let s = r
        * (1.0
            + r2 * (-1.0 / 6.0
                + r2 * (1.0 / 120.0
                    + r2 * (-1.0 / 5040.0
                        + r2 * (1.0 / 362_880.0
                            + r2 * (-1.0 / 39_916_800.0
                                + r2 * (1.0 / 6_227_020_800.0
                                    + r2 * (-1.0 / 1_307_674_368_000.0
                                        + r2 * (1.0 / 355_687_428_096_000.0)))))))));
    let c = 1.0
        + r2 * (-0.5
            + r2 * (1.0 / 24.0
                + r2 * (-1.0 / 720.0
                    + r2 * (1.0 / 40_320.0
                        + r2 * (-1.0 / 3_628_800.0
                            + r2 * (1.0 / 479_001_600.0
                                + r2 * (-1.0 / 87_178_291_200.0
                                    + r2 * (1.0 / 20_922_789_888_000.0
                                        + r2 * (-1.0 / 6_402_373_705_728_000.0)))))))));
    match (j as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// Frequency-independent part of one kernel sample (one receiving point, one point of the
/// doublet line): everything in K₁, K₂, K₁₀, K₂₀, T₁, T₂ and Desmarais' sum except the terms
/// in k₁ = ωr₁/U, so that many reduced frequencies reuse it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sample {
    /// 0 regular; 1: r₁ → 0 with x₀ > 0; 2: r₁ → 0 with x₀ ≤ 0.
    case: u8,
    #[cfg_attr(not(test), allow(dead_code))]
    x0: f64,
    r1: f64,
    /// |u₁| and whether u₁ < 0.
    u_abs: f64,
    negative: bool,
    /// a_n e^{−p_n |u₁|}.
    w: [f64; 12],
    /// f(|u₁|) and 2f − |u₁|/(1+u₁²)^{3/2}.
    f: f64,
    g: f64,
    /// M r₁/(R√(1+u₁²)).
    k1_term: f64,
    k10: f64,
    /// K₂ pieces: M²r₁²/(R²√(1+u₁²)) and M r₁[(1+u₁²)β²r₁²/R² + 2 + M r₁u₁/R]/(R(1+u₁²)^{3/2}).
    k2_a: f64,
    k2_b: f64,
    k20: f64,
    t1: f64,
    t2: f64,
    nonplanar: bool,
}

impl Sample {
    /// Geometry of a sample: receiving point at (x₀, y, z) from the line point in the sending
    /// frame, `t1` = n_r·n_s, `nr_ds` = n_r·d_s.
    #[inline]
    pub(crate) fn new(
        x0: f64,
        y: f64,
        z: f64,
        t1: f64,
        nr_ds: f64,
        mach: f64,
        beta2: f64,
        nonplanar: bool,
    ) -> Sample {
        let r1sq = y * y + z * z;
        let r1 = r1sq.sqrt();
        let scale = x0.abs().max(r1);
        let mut s = Sample {
            case: 0,
            x0,
            r1,
            u_abs: 0.0,
            negative: false,
            w: [0.0; 12],
            f: 0.0,
            g: 0.0,
            k1_term: 0.0,
            k10: 0.0,
            k2_a: 0.0,
            k2_b: 0.0,
            k20: 0.0,
            t1,
            t2: 0.0,
            nonplanar,
        };
        if r1 <= 1e-12 * scale || scale == 0.0 {
            s.case = if x0 > 0.0 { 1 } else { 2 };
            return s;
        }
        let big_r = (x0 * x0 + beta2 * r1sq).sqrt();
        let u1 = (mach * big_r - x0) / (beta2 * r1);
        let u = u1.abs();
        s.u_abs = u;
        s.negative = u1 < 0.0;
        let mut q = (-2.0 * DESMARAIS_B * u).exp();
        for (w, a) in s.w.iter_mut().zip(DESMARAIS_A) {
            *w = a * q;
            q *= q;
        }
        let one_u2 = 1.0 + u * u;
        let root = one_u2.sqrt();
        s.f = one_minus_u_over_root(u);
        s.g = 2.0 * s.f - u / (one_u2 * root);
        let mr_r = mach * r1 / big_r;
        s.k1_term = mr_r / root;
        s.k10 = -1.0 - x0 / big_r;
        if nonplanar {
            let b2r2_r2 = beta2 * r1sq / (big_r * big_r);
            s.k2_a = mr_r * mr_r / root;
            s.k2_b = mr_r * (one_u2 * b2r2_r2 + 2.0 + mr_r * u1) / (one_u2 * root);
            s.k20 = 2.0 + (x0 / big_r) * (2.0 + b2r2_r2);
            s.t2 = z * (nr_ds * y + t1 * z);
        }
        s
    }

    /// P₁ and P₂ (oscillatory increments of the kernel numerators) at ω/U = `omega_over_u`.
    #[cfg(test)]
    pub(crate) fn numerators(&self, omega_over_u: f64) -> (c64, c64) {
        let (sx, cx) = (omega_over_u * self.x0).sin_cos();
        self.numerators_with_phase(omega_over_u, c64::new(cx, -sx))
    }

    /// As `Sample::numerators` with the phase e^{−iωx₀/U} supplied by the caller (it follows
    /// a geometric progression along the doublet line).
    #[inline]
    pub(crate) fn numerators_with_phase(&self, omega_over_u: f64, phase_x: c64) -> (c64, c64) {
        let zero = c64::new(0.0, 0.0);
        match self.case {
            1 => return ((c64::new(2.0, 0.0) - 2.0 * phase_x) * self.t1, zero),
            2 => return (zero, zero),
            _ => {}
        }
        let k1 = omega_over_u * self.r1;
        let k2 = k1 * k1;
        let u = self.u_abs;
        // den_n = 1/(p_n² + k₁²); 1/(p_n + ik₁) = (p_n − ik₁) den_n.
        let mut den = [0.0; 12];
        for n in 0..12 {
            den[n] = 1.0 / (DESMARAIS_P2[n] + k2);
        }
        // I₀ = Σ w_n (p_n − ik₁) den_n, and Im of its u = 0 value (only Re I(0) is needed).
        let (mut s_wp, mut s_w, mut s_a) = (0.0, 0.0, 0.0);
        for n in 0..12 {
            s_wp += self.w[n] * DESMARAIS_P[n] * den[n];
            s_w += self.w[n] * den[n];
            s_a += DESMARAIS_A[n] * den[n];
        }
        let (i0r, i0i) = (s_wp, -k1 * s_w);
        let z0i = -k1 * s_a;
        let (su, cu) = fast_sin_cos(k1 * u);
        let phase = c64::new(cu, -su);
        let mut i1 = phase * c64::new(self.f + k1 * i0i, -k1 * i0r);
        let phase_u = if self.negative { phase.conj() } else { phase };
        if self.negative {
            i1 = c64::new(2.0 * (1.0 + k1 * z0i) - i1.re, i1.im);
        }
        let k1_full = -i1 - phase_u * self.k1_term;
        let p1 = (k1_full * phase_x - self.k10) * self.t1;
        if !self.nonplanar {
            return (p1, zero);
        }
        // J₀ = Σ w_n [u/(p_n + ik₁) + 1/(p_n + ik₁)²], and Re of its u = 0 value.
        let (mut j0r, mut j0i, mut y0r) = (0.0, 0.0, 0.0);
        for n in 0..12 {
            let (ir, ii) = (DESMARAIS_P[n] * den[n], -k1 * den[n]);
            let (sr, si) = (ir * ir - ii * ii, 2.0 * ir * ii);
            j0r += self.w[n] * (u * ir + sr);
            j0i += self.w[n] * (u * ii + si);
            y0r += DESMARAIS_A[n] * sr;
        }
        let mut i2x3 = phase
            * c64::new(
                self.g + k1 * i0i + k2 * j0r,
                k1 * u * self.f - k1 * i0r + k2 * j0i,
            );
        if self.negative {
            i2x3 = c64::new(2.0 * (2.0 + k1 * z0i + k2 * y0r) - i2x3.re, i2x3.im);
        }
        let k2_full = i2x3 + c64::new(0.0, k1) * phase_u * self.k2_a + phase_u * self.k2_b;
        (p1, (k2_full * phase_x - self.k20) * self.t2)
    }
}

/// Desmarais' exponents p_n = 2ⁿ b and their squares.
const DESMARAIS_P: [f64; 12] = {
    let mut p = [0.0; 12];
    let mut v = 2.0 * DESMARAIS_B;
    let mut n = 0;
    while n < 12 {
        p[n] = v;
        v *= 2.0;
        n += 1;
    }
    p
};
const DESMARAIS_P2: [f64; 12] = {
    let mut p = [0.0; 12];
    let mut n = 0;
    while n < 12 {
        p[n] = DESMARAIS_P[n] * DESMARAIS_P[n];
        n += 1;
    }
    p
};

mod horseshoe;
mod spanwise;

pub(crate) use horseshoe::horseshoe_velocity;
#[cfg(test)]
use spanwise::eval_quartic;
pub(crate) use spanwise::spanwise_weights;
#[cfg(test)]
pub(crate) use spanwise::{quartic_coefficients, spanwise_integrals};

#[cfg(test)]
mod tests {
    use super::*;

    /// Desmarais' sum must reproduce 1 − u/√(1+u²) (Desmarais 1982 quotes |error| < 1e-4·...).
    #[test]
    fn desmarais_fit_reproduces_the_function() {
        let mut worst: f64 = 0.0;
        for i in 0..200 {
            let u = i as f64 * 0.1;
            let mut s = 0.0;
            for (n, a) in DESMARAIS_A.iter().enumerate() {
                s += a * (-(2f64.powi(n as i32 + 1)) * DESMARAIS_B * u).exp();
            }
            worst = worst.max((s - one_minus_u_over_root(u)).abs());
        }
        assert!(worst < 2e-4, "worst error {worst}");
    }

    /// I₁ and 3I₂ against brute-force quadrature of their defining integrals.
    #[test]
    fn kernel_integrals_match_quadrature() {
        for &(u1, k1) in &[
            (0.7, 0.3),
            (-1.3, 0.8),
            (0.0, 2.0),
            (3.0, 0.05),
            (-0.2, 0.0),
        ] {
            let (i1, i2x3) = kernel_integrals(u1, k1);
            // Quadrature on [u1, 200] (tail ~ 1/u², 3/u⁴ small), trapezoid with fine steps.
            let n = 400_000;
            let (lo, hi) = (u1, 200.0);
            let h = (hi - lo) / n as f64;
            let (mut q1, mut q2) = (c64::new(0.0, 0.0), c64::new(0.0, 0.0));
            for i in 0..=n {
                let u: f64 = lo + i as f64 * h;
                let w = if i == 0 || i == n { 0.5 * h } else { h };
                let e = c64::new((k1 * u).cos(), -(k1 * u).sin());
                q1 += e * (w / (1.0 + u * u).powf(1.5));
                q2 += e * (3.0 * w / (1.0 + u * u).powf(2.5));
            }
            // tail of I1 beyond 200 ≈ ∫ e^{-iku}/u³: below 1.3e-5
            // Desmarais' fit error (~1e-4) is amplified by k₁ and k₁² in I₁ and 3I₂.
            let tol = 2e-4 * (1.0 + k1 + k1 * k1);
            assert!((i1 - q1).norm() < tol, "I1({u1},{k1}) {i1} vs {q1}");
            assert!((i2x3 - q2).norm() < tol, "3I2({u1},{k1}) {i2x3} vs {q2}");
        }
    }

    /// The fast frequency-reusing forms equal the reference forms.
    #[test]
    fn sample_and_weights_equal_reference_forms() {
        let flow = Flow {
            mach: 0.7,
            beta2: 0.51,
            omega_over_u: 3.0,
        };
        for &(x0, y, z) in &[
            (0.3, 0.2, 0.0),
            (-0.4, 0.1, 0.05),
            (0.2, -0.3, 0.4),
            (0.5, 0.0, 0.0),
            (-0.5, 0.0, 0.0),
        ] {
            let (a, b) = incremental_numerators(x0, y, z, 0.8, -0.6, &flow, z != 0.0);
            let (c, d) = Sample::new(x0, y, z, 0.8, -0.6, flow.mach, flow.beta2, z != 0.0)
                .numerators(flow.omega_over_u);
            assert!((a - c).norm() < 1e-13 * (1.0 + a.norm()), "{a} vs {c}");
            assert!((b - d).norm() < 1e-13 * (1.0 + b.norm()), "{b} vs {d}");
        }
        let f1 = [
            c64::new(1.0, 0.2),
            c64::new(-0.3, 0.1),
            c64::new(0.5, 0.0),
            c64::new(0.1, -0.2),
            c64::new(0.2, 0.05),
        ];
        let f2 = [
            c64::new(0.4, 0.0),
            c64::new(0.3, 0.3),
            c64::new(-0.2, 0.1),
            c64::new(0.0, 0.1),
            c64::new(0.1, 0.0),
        ];
        for &(yh, zh, planar) in &[
            (0.3, 0.5, false),
            (2.5, 0.2, false),
            (0.0, 0.0, true),
            (3.0, 0.0, true),
            (6.0, 2.0, false),
        ] {
            let (s1, s2) = spanwise_integrals(
                &quartic_coefficients(&f1),
                &quartic_coefficients(&f2),
                yh,
                zh,
                planar,
            );
            let (w1, w2) = spanwise_weights(yh, zh, planar);
            let t1: c64 = (0..5).map(|m| f1[m] * w1[m]).sum();
            let t2: c64 = (0..5).map(|m| f2[m] * w2[m]).sum();
            assert!((s1 - t1).norm() < 1e-12 * (1.0 + s1.norm()), "{s1} vs {t1}");
            assert!((s2 - t2).norm() < 1e-12 * (1.0 + s2.norm()), "{s2} vs {t2}");
        }
    }

    /// The fast sine/cosine against libm.
    #[test]
    fn fast_sin_cos_matches_libm() {
        let mut worst: f64 = 0.0;
        for i in 0..200_001 {
            let x = (i as f64 - 100_000.0) * 1.37e-3 + 1e-7 * i as f64;
            let (s, c) = fast_sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst < 1e-15, "worst {worst}");
        assert_eq!(fast_sin_cos(0.0), (0.0, 1.0));
    }

    /// The quartic through five samples is exact for quartics.
    #[test]
    fn quartic_fit_is_exact() {
        let p = |x: f64| c64::new(1.0 - 2.0 * x + 0.5 * x.powi(4), x * x - 3.0 * x.powi(3));
        let f = [p(-1.0), p(-0.5), p(0.0), p(0.5), p(1.0)];
        let c = quartic_coefficients(&f);
        for x in [-0.9, 0.1, 0.77] {
            assert!((eval_quartic(&c, x) - p(x)).norm() < 1e-13);
        }
    }

    /// Closed-form moments against the far-field Gauss rule and against brute-force midpoint
    /// quadrature, for near non-planar points (both endpoint-sign cases).
    #[test]
    fn spanwise_integrals_match_quadrature() {
        let c1 = [
            c64::new(1.0, 0.2),
            c64::new(-0.3, 0.1),
            c64::new(0.5, 0.0),
            c64::new(0.1, -0.2),
            c64::new(0.2, 0.05),
        ];
        let c2 = [
            c64::new(0.4, 0.0),
            c64::new(0.3, 0.3),
            c64::new(-0.2, 0.1),
            c64::new(0.0, 0.1),
            c64::new(0.1, 0.0),
        ];
        for &(yh, zh) in &[
            (0.3, 0.5),
            (2.5, 0.2),
            (-1.7, 0.01),
            (0.0, 0.05),
            (3.5, 1.5),
            (6.0, 2.0),
        ] {
            let (s1, s2) = spanwise_integrals(&c1, &c2, yh, zh, false);
            let n = 2_000_000;
            let h = 2.0 / n as f64;
            let (mut q1, mut q2) = (c64::new(0.0, 0.0), c64::new(0.0, 0.0));
            for i in 0..n {
                let xi = -1.0 + (i as f64 + 0.5) * h;
                let d = (xi - yh) * (xi - yh) + zh * zh;
                q1 += eval_quartic(&c1, xi) * (h / d);
                q2 += eval_quartic(&c2, xi) * (h / (d * d));
            }
            assert!(
                (s1 - q1).norm() < 1e-6 * q1.norm().max(1.0),
                "({yh},{zh}) {s1} vs {q1}"
            );
            assert!(
                (s2 - q2).norm() < 1e-5 * q2.norm().max(1.0),
                "({yh},{zh}) {s2} vs {q2}"
            );
        }
    }

    /// Sign convention: (Δx/8π)∫(K₁₀T₁/r₁² + K₂₀T₂/r₁⁴)dη equals the horseshoe normalwash
    /// (Γ = UΔCpΔx/2), incompressible and at M = 0.6 in Prandtl–Glauert coordinates, for a swept
    /// line and a receiving point off its plane with a tilted normal.
    #[test]
    fn steady_kernel_equals_horseshoe() {
        for &mach in &[0.0, 0.6] {
            let beta2: f64 = 1.0 - mach * mach;
            let beta = beta2.sqrt();
            let a = [0.1, -0.2, 0.05];
            let b = [0.3, 0.3, 0.05];
            let p = [0.9, 0.5, 0.45];
            let nr = [0.0, -0.6, 0.8];
            let chord = 0.2;
            // frame of the line: d = (0,1,0), n = (0,0,1)
            let e = 0.25;
            let tan_l = (b[0] - a[0]) / (2.0 * e);
            let m = [0.2, 0.05, 0.05];
            let n = 200_000;
            let mut s = 0.0;
            for i in 0..n {
                let eta = -e + (i as f64 + 0.5) * (2.0 * e / n as f64);
                let x0 = p[0] - m[0] - eta * tan_l;
                let y0 = p[1] - m[1] - eta;
                let z0 = p[2] - m[2];
                let r1sq = y0 * y0 + z0 * z0;
                let rr = (x0 * x0 + beta2 * r1sq).sqrt();
                let k10 = -1.0 - x0 / rr;
                let k20 = 2.0 + x0 / rr * (2.0 + beta2 * r1sq / (rr * rr));
                let t1 = nr[2];
                let t2 = z0 * (nr[1] * y0 + nr[2] * z0);
                s += (k10 * t1 / r1sq + k20 * t2 / (r1sq * r1sq)) * (2.0 * e / n as f64);
            }
            let kernel = -chord / (8.0 * PI) * s;
            let scale = |q: [f64; 3]| [q[0] / beta, q[1], q[2]];
            let v = horseshoe_velocity(scale(p), scale(a), scale(b));
            let horseshoe = 0.5 * chord * (v[1] * nr[1] + v[2] * nr[2]);
            assert!(
                (kernel - horseshoe).abs() < 1e-6 * horseshoe.abs(),
                "M={mach}: {kernel} vs {horseshoe}"
            );
        }
    }
}

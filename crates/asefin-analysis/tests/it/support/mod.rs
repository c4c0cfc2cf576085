//! Test support: Theodorsen's C(k) (shared `asefin-testing` crate), the Hodges & Pierce typical section as a GAF table Q(k), a Roger RFA
//! fit, the Karpel-form state space of the section, and an exact flutter determinant solution
//! (the k-method at g = 0, evaluated with exact Theodorsen aerodynamics, no interpolation).
//!
//! Typical section (Hodges & Pierce, *Introduction to Structural Dynamics and Aeroelasticity*,
//! 2nd ed., §5.5): a = −1/5, e = −1/10 (x_θ = e − a = 1/10), μ = m/(πρb²) = 20,
//! r² = I_P/(mb²) = 6/25, σ = ω_h/ω_θ = 2/5. Coordinates ζ = [h/b, θ], h positive down,
//! θ positive nose up, per unit span.
//! M = m b² [[1, x_θ], [x_θ, r²]], K = m b² diag(σ²ω_θ², r²ω_θ²).
//! Theodorsen (e^{iωt}, k = ωb/U), generalized forces [−L b, M_ea] = q Q(k) ζ with
//! Q = 2π b² [[−l_h, −l_θ], [m_h, m_θ]],
//! l_h = −k² + 2iCk, l_θ = a k² + ik + 2C + (1 − 2a) iCk,
//! m_h = −a k² + (1 + 2a) iCk,
//! m_θ = −(1/2 − a) ik + (1/8 + a²) k² + (1 + 2a) C (1 + (1/2 − a) ik).
#![allow(dead_code, unused_imports, clippy::unwrap_used)]

use asefin_aero::GafTable;
use asefin_analysis::{FlightSchedule, ModeLabels, PkProblem, elastic_mode_labels};
use asefin_core::{Mat, c64, linalg};
use asefin_rfa::{RfaModel, RogerOptions, fit_roger};
use asefin_statespace::{AeroelasticModel, StructuralPartition};
use std::f64::consts::PI;

/// J0, J1, Y0, Y1 at x > 0 (from the shared `asefin-testing` crate).
pub fn bessel(x: f64) -> [f64; 4] {
    [
        asefin_testing::j0(x),
        asefin_testing::j1(x),
        asefin_testing::y0(x),
        asefin_testing::y1(x),
    ]
}

pub use asefin_testing::theodorsen;

/// Hodges & Pierce typical section in SI units.
#[derive(Debug, Clone, Copy)]
pub struct TypicalSection {
    pub a: f64,
    pub x_theta: f64,
    pub mu: f64,
    pub r2: f64,
    pub sigma: f64,
    /// Semichord b \[m\].
    pub b: f64,
    /// Pitch frequency ω_θ \[rad/s\].
    pub omega_theta: f64,
    /// Density ρ [kg/m³].
    pub rho: f64,
}

impl TypicalSection {
    pub fn hodges_pierce() -> Self {
        Self {
            a: -0.2,
            x_theta: 0.1,
            mu: 20.0,
            r2: 6.0 / 25.0,
            sigma: 0.4,
            b: 0.5,
            omega_theta: 50.0,
            rho: 1.225,
        }
    }

    /// Mass per unit span m = μπρb² [kg/m].
    pub fn mass_per_span(&self) -> f64 {
        self.mu * PI * self.rho * self.b * self.b
    }

    pub fn mass(&self) -> Mat<f64> {
        let mb2 = self.mass_per_span() * self.b * self.b;
        let m = [[1.0, self.x_theta], [self.x_theta, self.r2]];
        Mat::from_fn(2, 2, |i, j| mb2 * m[i][j])
    }

    pub fn stiffness(&self) -> Mat<f64> {
        let mb2 = self.mass_per_span() * self.b * self.b;
        let w2 = self.omega_theta * self.omega_theta;
        let k = [self.sigma * self.sigma * w2, self.r2 * w2];
        Mat::from_fn(2, 2, |i, j| if i == j { mb2 * k[i] } else { 0.0 })
    }

    /// Q(k) [m² per unit span]: generalized force = q Q ζ.
    pub fn gaf(&self, k: f64) -> Mat<c64> {
        let a = self.a;
        let c = theodorsen(k);
        let i = c64::new(0.0, 1.0);
        let kk = c64::new(k, 0.0);
        let lh = -kk * kk + 2.0 * i * c * kk;
        let lt = a * kk * kk + i * kk + 2.0 * c + (1.0 - 2.0 * a) * i * c * kk;
        let mh = -a * kk * kk + (1.0 + 2.0 * a) * i * c * kk;
        let mt = -(0.5 - a) * i * kk
            + (0.125 + a * a) * kk * kk
            + (1.0 + 2.0 * a) * c * (1.0 + (0.5 - a) * i * kk);
        let s = 2.0 * PI * self.b * self.b;
        let q = [[-lh, -lt], [mh, mt]];
        Mat::from_fn(2, 2, |r, cc| q[r][cc] * s)
    }

    /// Dimensionless speed U/(bω_θ).
    pub fn reduced_velocity(&self, u: f64) -> f64 {
        u / (self.b * self.omega_theta)
    }

    /// The section's density at Mach 0, the same at every speed.
    pub fn fixed_schedule(&self) -> FlightSchedule {
        FlightSchedule::Fixed {
            density: self.rho,
            mach: 0.0,
        }
    }

    /// U/(bω_θ) from 0.15 to 2.9 in steps of 0.05: (0.05 i + 0.1) bω_θ, i = 1…56 [m/s].
    pub fn velocities(&self) -> Vec<f64> {
        (1..=56)
            .map(|i| (0.05 * i as f64 + 0.1) * self.b * self.omega_theta)
            .collect()
    }
}

/// Tabulated reduced frequencies of the test GAF table.
pub fn table_k() -> Vec<f64> {
    vec![
        0.0, 0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25, 0.275, 0.3,
        0.35, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 1.0, 1.25, 1.5, 2.0,
    ]
}

/// Roger RFA Q(p) ≈ A0 + A1 p + A2 p² + Σ A_{n+2} p/(p + β_n) by real least squares over
/// the table (the same design matrix for every element). Returns [A0, A1, A2, A3, …].
pub fn roger_fit(k: &[f64], q: &[Mat<c64>], lags: &[f64]) -> Vec<Mat<f64>> {
    let n = q[0].nrows();
    let nt = 3 + lags.len();
    let rows = 2 * k.len();
    let design = Mat::from_fn(rows, nt, |r, c| {
        let kk = k[r / 2];
        let real = r % 2 == 0;
        match c {
            0 => f64::from(u8::from(real)),
            1 => {
                if real {
                    0.0
                } else {
                    kk
                }
            }
            2 => {
                if real {
                    -kk * kk
                } else {
                    0.0
                }
            }
            _ => {
                let b = lags[c - 3];
                let d = kk * kk + b * b;
                if real { kk * kk / d } else { kk * b / d }
            }
        }
    });
    let rhs = Mat::from_fn(rows, n * n, |r, c| {
        let z = q[r / 2][(c % n, c / n)];
        if r % 2 == 0 { z.re } else { z.im }
    });
    let sol = linalg::least_squares(design.as_ref(), rhs.as_ref(), "roger fit")
        .unwrap()
        .solution;
    (0..nt)
        .map(|t| Mat::from_fn(n, n, |i, j| sol[(t, i + n * j)]))
        .collect()
}

/// Karpel-form aeroelastic state matrix of the section with a Roger RFA at velocity u:
/// z = [ζ, ζ̇, x_1, …, x_N], M̄ ζ̈ + C̄ ζ̇ + K̄ ζ = q Σ x_n, ẋ_n = A_{n+2} ζ̇ − (U/b) β_n x_n,
/// M̄ = M − (ρb²/2) A2, C̄ = −(ρbU/2) A1, K̄ = K − q A0.
pub fn karpel_matrix(s: &TypicalSection, rfa: &[Mat<f64>], lags: &[f64], u: f64) -> Mat<f64> {
    let n = 2;
    let nl = lags.len();
    let q = 0.5 * s.rho * u * u;
    let m = s.mass();
    let k = s.stiffness();
    let mbar = Mat::from_fn(n, n, |i, j| {
        m[(i, j)] - 0.5 * s.rho * s.b * s.b * rfa[2][(i, j)]
    });
    let cbar = Mat::from_fn(n, n, |i, j| -0.5 * s.rho * s.b * u * rfa[1][(i, j)]);
    let kbar = Mat::from_fn(n, n, |i, j| k[(i, j)] - q * rfa[0][(i, j)]);
    let size = 2 * n + n * nl;
    // rows of M̄⁻¹ [−K̄, −C̄, q I, …, q I]
    let rhs = Mat::from_fn(n, size, |i, c| {
        if c < n {
            -kbar[(i, c)]
        } else if c < 2 * n {
            -cbar[(i, c - n)]
        } else {
            let cc = (c - 2 * n) % n;
            if cc == i { q } else { 0.0 }
        }
    });
    let x = linalg::solve(mbar.as_ref(), rhs.as_ref(), "M bar").unwrap();
    Mat::from_fn(size, size, |r, c| {
        if r < n {
            if c == r + n { 1.0 } else { 0.0 }
        } else if r < 2 * n {
            x[(r - n, c)]
        } else {
            let lag = (r - 2 * n) / n;
            let i = (r - 2 * n) % n;
            if c >= n && c < 2 * n {
                rfa[3 + lag][(i, c - n)]
            } else if c == r {
                -(u / s.b) * lags[lag]
            } else {
                0.0
            }
        }
    })
}

/// Eigenvalues of a complex 2×2 matrix.
fn eig2(a: c64, b: c64, c: c64, d: c64) -> [c64; 2] {
    let tr = a + d;
    let det = a * d - b * c;
    let disc = (tr * tr - 4.0 * det).sqrt();
    [(tr + disc) / 2.0, (tr - disc) / 2.0]
}

/// Exact flutter point by the k-method at g = 0 with exact Theodorsen aerodynamics:
/// K φ = ω² [M + (ρb²/2k²) Q(k)] φ; flutter where a root ω² becomes real (Im = 0). Solved by
/// bisection in k on the branch with the larger Re ω² (the pitch branch) or the smaller.
/// Returns (U \[m/s\], ω \[rad/s\]).
pub fn exact_flutter(s: &TypicalSection) -> (f64, f64) {
    let m = s.mass();
    let kmat = s.stiffness();
    // g(k) = Im(λ)/Re(λ) of the root (λ = ω²) that goes unstable: scan both roots.
    let roots = |k: f64| -> [c64; 2] {
        let q = s.gaf(k);
        let f = s.rho * s.b * s.b / (2.0 * k * k);
        let a = Mat::from_fn(2, 2, |i, j| c64::new(m[(i, j)], 0.0) + q[(i, j)] * f);
        // A⁻¹ K
        let det = a[(0, 0)] * a[(1, 1)] - a[(0, 1)] * a[(1, 0)];
        let inv = [
            [a[(1, 1)] / det, -a[(0, 1)] / det],
            [-a[(1, 0)] / det, a[(0, 0)] / det],
        ];
        let p = |i: usize, j: usize| inv[i][0] * kmat[(0, j)] + inv[i][1] * kmat[(1, j)];
        let mut r = eig2(p(0, 0), p(0, 1), p(1, 0), p(1, 1));
        r.sort_by(|x, y| x.re.total_cmp(&y.re));
        r
    };
    // k-method "damping" of root λ: with ω² (1 + i g) = λ, g = Im λ / Re λ; flutter at g = 0
    // with g changing sign as k decreases (speed increases).
    let mut best: Option<(f64, f64)> = None;
    for branch in 0..2 {
        let g = |k: f64| {
            let l = roots(k)[branch];
            l.im / l.re
        };
        let ks: Vec<f64> = (0..400)
            .map(|i| 2.0 - i as f64 * (2.0 - 0.02) / 399.0)
            .collect();
        for w in ks.windows(2) {
            if g(w[0]).signum() != g(w[1]).signum() {
                let (mut lo, mut hi) = (w[1], w[0]);
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    if g(mid).signum() == g(lo).signum() {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let k = 0.5 * (lo + hi);
                let omega = roots(k)[branch].re.sqrt();
                let u = omega * s.b / k;
                if best.is_none_or(|(bu, _)| u < bu) {
                    best = Some((u, omega));
                }
                break;
            }
        }
    }
    best.unwrap()
}

/// The section as a fin model: a dummy hinge mode 0 (no aerodynamic or inertial coupling)
/// and the elastic block ζ_s = [h/b, θ].
pub fn partition(s: &TypicalSection) -> StructuralPartition {
    StructuralPartition {
        m_cc: s.mass()[(1, 1)],
        m_cs: Mat::zeros(1, 2),
        m_ss: s.mass(),
        c_ss: Mat::zeros(2, 2),
        k_ss: s.stiffness(),
        root_rotation: vec![0.0, 0.0],
        output_shapes: None,
    }
}

/// The Theodorsen Q(k) written as an asefin-aero GAF table (JSON) and read back through the
/// GAF import, 3 × 3 with the dummy hinge row/column 0.
pub fn imported_table(s: &TypicalSection) -> GafTable {
    let k = table_k();
    let table = GafTable {
        mach: 0.0,
        reference_semichord: s.b,
        reduced_frequencies: k.clone(),
        mode_names: vec!["hinge".into(), "plunge".into(), "pitch".into()],
        matrices: k
            .iter()
            .map(|&x| {
                let q = s.gaf(x);
                Mat::from_fn(3, 3, |i, j| {
                    if i == 0 || j == 0 {
                        c64::new(0.0, 0.0)
                    } else {
                        q[(i - 1, j - 1)]
                    }
                })
            })
            .collect(),
    };
    GafTable::from_json_str(&table.to_json_string()).unwrap()
}

/// The p-k problem of the section with the hinge held: [`partition`] and [`imported_table`].
pub fn pk_problem(s: &TypicalSection) -> PkProblem {
    PkProblem::hinge_held(&partition(s), &imported_table(s)).unwrap()
}

/// The Roger fit with `lags` (asefin-rfa) of the [`imported_table`] assembled on the
/// [`partition`] (asefin-statespace), and the labels of its elastic modes (plunge, pitch).
pub fn roger_model(s: &TypicalSection, lags: Vec<f64>) -> (AeroelasticModel, ModeLabels) {
    let table = imported_table(s);
    let fit = fit_roger(
        &table.reduced_frequencies,
        &table.matrices,
        &RogerOptions::with_lags(lags),
    )
    .unwrap();
    let structure = partition(s);
    let labels = elastic_mode_labels(&structure, &table.mode_names[1..]).unwrap();
    let model = AeroelasticModel::new(
        structure,
        RfaModel::Roger(Box::new(fit)),
        table.reference_semichord,
    )
    .unwrap();
    (model, labels)
}

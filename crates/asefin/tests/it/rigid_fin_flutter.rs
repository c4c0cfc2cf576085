//! A rigid fin on plunge and pitch springs is a two-degree-of-freedom typical section: its
//! flutter through asefin's whole chain (rigid-plate modal model, spline, doublet-lattice GAF,
//! p-k and the Karpel state space) against an independent typical-section computation written
//! here: the section's mass and stiffness matrices from closed-form integrals over the
//! rectangle, the rigid plunge/pitch lift and hinge-moment coefficients of the doublet lattice
//! on the boxes directly (`Pipeline::rigid_coefficients`, no modes and no spline), linear
//! interpolation in k on a dense table, and a p-k iteration on the 2 × 2 determinant with
//! bisection of the damping crossing.
//!
//! The same section in first-order piston theory (M = 2) has exact quasi-steady aerodynamics:
//! its forces follow in closed form from the rectangle's area and first and second moments,
//! and its flutter is an eigenvalue problem of the 4 × 4 first-order system, solved here by
//! bisection on the largest real part; asefin's p-k (the GAF table of the modes) and state
//! space (Roger fit without lags) must agree within 0.01 % (the requirement is 0.5 %; both are
//! exact up to the eigenvalue and crossing tolerances).
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::model::ModelFile;
use asefin_analysis::FlutterMethod;
use asefin_core::c64;

const CHORD: f64 = 0.2;
const SPAN: f64 = 0.4;
const THICKNESS: f64 = 0.004;
const HINGE_X: f64 = 0.06;
const DENSITY: f64 = 2700.0;
const SHAFT_INERTIA: f64 = 1.0e-7;
const PLUNGE_STIFFNESS: f64 = 3400.0;
const PITCH_STIFFNESS: f64 = 105.0;

fn model() -> Pipeline {
    model_with_aero(
        "mach = 0.3\nchordwise_panels = 8\nspanwise_panels = 12\nroot_reflection = true\n",
        "[rfa]\nlag_count = 4\n",
    )
}

fn model_with_aero(aero: &str, rfa: &str) -> Pipeline {
    let ks: Vec<String> = (0..=60)
        .map(|i| format!("{:.3}", 0.025 * f64::from(i)))
        .collect();
    let text = format!(
        "[fin]\nroot_chord = {CHORD}\ntip_chord = {CHORD}\nspan = {SPAN}\nle_sweep_deg = 0.0\nthickness = {THICKNESS}\nhinge_x = {HINGE_X}\n\
         [material]\nyoungs_modulus = 70.0e9\npoisson = 0.3\ndensity = {DENSITY}\nrigid = true\n\
         [shaft]\ntorsional_stiffness = {PITCH_STIFFNESS}\ntranslational_stiffness = {PLUNGE_STIFFNESS}\ninertia = {SHAFT_INERTIA}\n\
         [mesh]\nchordwise = 4\nspanwise = 4\n\
         [modes]\ncount = 2\ndamping_ratio = 0.0\n\
         [aero]\n{aero}reduced_frequencies = [{}]\n\
         {rfa}\
         [flight]\naltitude = 0.0\nvelocity = 50.0\n",
        ks.join(", ")
    );
    Pipeline::new(ModelFile::from_toml_str(&text, "rigid-fin.toml").unwrap())
}

/// Mass and stiffness of the section in (h [m], θ [rad]), w = h − (x − x_h)θ: closed-form
/// integrals of ρt over the rectangle, the plate's rotary inertia ρt³/12 in pitch, and a third
/// of the shaft's inertia (its consistent mass at the fin end).
fn section_matrices() -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    let mu = DENSITY * THICKNESS;
    let (c, xh, s) = (CHORD, HINGE_X, SPAN);
    let m = mu * c * s;
    let s_h_theta = -mu * s * (c * c / 2.0 - xh * c);
    let i_theta = mu * s * ((c - xh).powi(3) + xh.powi(3)) / 3.0
        + DENSITY * THICKNESS.powi(3) / 12.0 * c * s
        + SHAFT_INERTIA / 3.0;
    (
        [[m, s_h_theta], [s_h_theta, i_theta]],
        [[PLUNGE_STIFFNESS, 0.0], [0.0, PITCH_STIFFNESS]],
    )
}

/// The aerodynamic matrix Q(k) of (h, θ) with F = q Q [h; θ]: lift and nose-up hinge moment
/// from the rigid coefficients (C_L = L/(qS), C_M = M/(qS·2b), plunge per h = b).
struct SectionAero {
    k: Vec<f64>,
    q: Vec<[[c64; 2]; 2]>,
}

impl SectionAero {
    fn new(pipeline: &Pipeline) -> Self {
        let table = pipeline.rigid_coefficients().unwrap();
        let (s, b) = (table.area, table.reference_semichord);
        let q = table
            .points
            .iter()
            .map(|p| {
                [
                    [p.cl_plunge * (s / b), p.cl_pitch * s],
                    [p.cm_plunge * (2.0 * s), p.cm_pitch * (2.0 * s * b)],
                ]
            })
            .collect();
        Self {
            k: table.points.iter().map(|p| p.k).collect(),
            q,
        }
    }

    /// Q at `k` by linear interpolation in the table (end slopes continued).
    fn at(&self, k: f64) -> [[c64; 2]; 2] {
        let n = self.k.len();
        let j = self.k.partition_point(|&x| x <= k).clamp(1, n - 1);
        let t = (k - self.k[j - 1]) / (self.k[j] - self.k[j - 1]);
        let mut out = [[c64::new(0.0, 0.0); 2]; 2];
        for r in 0..2 {
            for c in 0..2 {
                out[r][c] = self.q[j - 1][r][c] * (1.0 - t) + self.q[j][r][c] * t;
            }
        }
        out
    }
}

/// The two roots p = σ + iω of det(M p² + K − q Q(k)) = 0 at fixed k (Im p > 0).
fn roots(m: [[f64; 2]; 2], k_s: [[f64; 2]; 2], q: f64, aero: [[c64; 2]; 2]) -> [c64; 2] {
    // A = M⁻¹ (K − qQ); λ(A) = −p².
    let det_m = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let inv = [
        [m[1][1] / det_m, -m[0][1] / det_m],
        [-m[1][0] / det_m, m[0][0] / det_m],
    ];
    let b = |r: usize, c: usize| c64::new(k_s[r][c], 0.0) - aero[r][c] * q;
    let a = |r: usize, c: usize| b(0, c) * inv[r][0] + b(1, c) * inv[r][1];
    let (tr, det) = (a(0, 0) + a(1, 1), a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0));
    let disc = (tr * tr - det * 4.0).sqrt();
    [(tr + disc) * 0.5, (tr - disc) * 0.5].map(|lambda| {
        let w = lambda.sqrt();
        let w = if w.re < 0.0 { -w } else { w };
        c64::new(0.0, 1.0) * w
    })
}

/// p-k: the root of the branch near ω₀ at velocity `u`, iterated until k = ωb/U is
/// consistent.
fn pk_root(aero: &SectionAero, b: f64, u: f64, omega0: f64) -> c64 {
    let (m, k_s) = section_matrices();
    let q = 0.5 * 1.225 * u * u;
    let mut omega = omega0;
    let mut p = c64::new(0.0, omega);
    for _ in 0..200 {
        let candidates = roots(m, k_s, q, aero.at(omega * b / u));
        p = *candidates
            .iter()
            .min_by(|x, y| (x.im - omega).abs().total_cmp(&(y.im - omega).abs()))
            .unwrap();
        if (p.im - omega).abs() < 1e-11 * omega {
            break;
        }
        omega = p.im;
    }
    p
}

/// The lowest velocity at which a branch's damping σ crosses zero upward, tracked from the
/// in-vacuo frequencies on a 1 m/s grid and refined by bisection.
fn independent_flutter(pipeline: &Pipeline) -> (f64, f64) {
    let aero = SectionAero::new(pipeline);
    let b = pipeline.reference_semichord_of_gaf().unwrap();
    let (m, k_s) = section_matrices();
    let vacuum = roots(m, k_s, 0.0, [[c64::new(0.0, 0.0); 2]; 2]);
    let mut best: Option<(f64, f64)> = None;
    for start in vacuum {
        let mut omega = start.im;
        let mut previous = (1.0, pk_root(&aero, b, 1.0, omega));
        for step in 2..400 {
            let u = f64::from(step);
            let p = pk_root(&aero, b, u, omega);
            if previous.1.re < 0.0 && p.re >= 0.0 {
                let (mut lo, mut hi) = (previous.0, u);
                let mut w = omega;
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    let pm = pk_root(&aero, b, mid, w);
                    w = pm.im;
                    if pm.re < 0.0 { lo = mid } else { hi = mid }
                }
                let f = w / (2.0 * std::f64::consts::PI);
                if best.is_none_or(|(v, _)| hi < v) {
                    best = Some((hi, f));
                }
                break;
            }
            omega = p.im;
            previous = (u, p);
        }
    }
    best.expect("the typical section flutters below 400 m/s")
}

/// The first flutter crossing of `pipeline` by `method` on `grid`, and its relative errors in
/// speed and frequency against `reference` (U_F \[m/s\], f \[Hz\]).
fn first_flutter_against(
    pipeline: &asefin::Pipeline,
    method: FlutterMethod,
    grid: &asefin::analyses::VelocityGrid,
    (u_ref, f_ref): (f64, f64),
) -> (asefin_analysis::FlutterCrossing, f64, f64) {
    let result = asefin::analyses::flutter(pipeline, method, grid).unwrap();
    let first = result
        .report
        .first_flutter()
        .expect("flutter found")
        .clone();
    let du = (first.velocity - u_ref) / u_ref;
    let df = (first.frequency_hz - f_ref) / f_ref;
    (first, du, df)
}

/// The rigid fin's elastic modes are the typical section's in-vacuo frequencies exactly.
#[test]
fn rigid_fin_modes_are_the_typical_section_frequencies() {
    let pipeline = model();
    let modal = pipeline.modal().unwrap();
    let (m, k_s) = section_matrices();
    let vacuum = roots(m, k_s, 0.0, [[c64::new(0.0, 0.0); 2]; 2]);
    let mut expected: Vec<f64> = vacuum
        .iter()
        .map(|p| p.im / (2.0 * std::f64::consts::PI))
        .collect();
    expected.sort_by(f64::total_cmp);
    let got = modal.elastic_frequencies_hz();
    for (g, e) in got.iter().zip(&expected) {
        assert!((g - e).abs() < 1e-8 * e, "{got:?} vs {expected:?}");
    }
}

/// Flutter of the rigid fin: asefin's p-k (GAF of the modes) and state space (RFA) against the
/// independent typical-section p-k on the rigid coefficients.
#[test]
fn rigid_fin_flutter_matches_an_independent_typical_section() {
    let pipeline = model();
    let (u_ref, f_ref) = independent_flutter(&pipeline);
    let grid = asefin::analyses::VelocityGrid {
        start: 5.0,
        stop: 200.0,
        count: 80,
    };
    // Measured: p-k +0.014 % in speed, −0.014 % in frequency (the modes' GAF against the
    // rigid coefficients); state space −0.09 %, +0.21 % (the 4-lag fit). Twice those.
    for (method, tolerance) in [
        (FlutterMethod::Pk, 3e-4),
        (FlutterMethod::StateSpace, 4.5e-3),
    ] {
        let (first, du, df) = first_flutter_against(&pipeline, method, &grid, (u_ref, f_ref));
        eprintln!(
            "{method:?}: U_F {:.3} m/s, f {:.3} Hz; independent {u_ref:.3} m/s, {f_ref:.3} Hz",
            first.velocity, first.frequency_hz
        );
        assert!(
            du.abs() < tolerance && df.abs() < tolerance,
            "{method:?}: U_F {} vs {u_ref} m/s ({:+.3} %), f {} vs {f_ref} Hz ({:+.3} %)",
            first.velocity,
            100.0 * du,
            first.frequency_hz,
            100.0 * df
        );
    }
}

const PISTON_MACH: f64 = 2.0;

/// The largest real part [1/s] of the first-order piston-theory typical section at velocity
/// `u` (sea-level density): M ẍ + K x = q (K_a x + C_a ẋ / U) with, for w = h − (x − x_h)θ and
/// Δp = −(4q/M)(ẇ/U + ∂w/∂x), the closed-form K_a = (4/M)[[0, S], [0, −I₁]] and
/// C_a = (4/M)[[−S, I₁], [I₁, −I₂]] (S, I₁, I₂ the rectangle's area and first and second
/// moments about the hinge), and the frequency \[Hz\] of that root.
fn piston_section_growth(u: f64) -> (f64, f64) {
    let (m, k_s) = section_matrices();
    let (c, xh, s) = (CHORD, HINGE_X, SPAN);
    let area = c * s;
    let i1 = s * ((c - xh).powi(2) - xh * xh) / 2.0;
    let i2 = s * ((c - xh).powi(3) + xh.powi(3)) / 3.0;
    let f = 4.0 / PISTON_MACH;
    let q = 0.5 * 1.225 * u * u;
    let k_a = [[0.0, f * area], [0.0, -f * i1]];
    let c_a = [[-f * area, f * i1], [f * i1, -f * i2]];
    let det_m = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let inv = [
        [m[1][1] / det_m, -m[0][1] / det_m],
        [-m[1][0] / det_m, m[0][0] / det_m],
    ];
    let a = asefin_core::Mat::from_fn(4, 4, |r, col| {
        if r < 2 {
            if col == r + 2 { 1.0 } else { 0.0 }
        } else {
            let row = r - 2;
            (0..2)
                .map(|j| {
                    let rhs = if col < 2 {
                        -k_s[j][col] + q * k_a[j][col]
                    } else {
                        q / u * c_a[j][col - 2]
                    };
                    inv[row][j] * rhs
                })
                .sum()
        }
    });
    let roots = asefin_core::linalg::eigenvalues(a.as_ref(), "typical section").unwrap();
    let worst = roots.iter().max_by(|x, y| x.re.total_cmp(&y.re)).unwrap();
    (worst.re, worst.im.abs() / (2.0 * std::f64::consts::PI))
}

/// Flutter of the rigid fin in first-order piston theory: asefin's p-k and state space against
/// the closed-form quasi-steady typical section (module docs), within 0.01 %.
#[test]
fn rigid_fin_piston_theory_flutter_matches_the_closed_form_section() {
    // No [rfa] section: piston theory's table is fitted without lag terms.
    let pipeline = model_with_aero(
        &format!(
            "method = \"piston-theory\"\nmach_factor = \"classical\"\nmach = {PISTON_MACH}\nchordwise_panels = 4\nspanwise_panels = 4\n"
        ),
        "",
    );
    let (mut lo, mut hi) = (10.0, 10.0);
    while piston_section_growth(hi).0 < 0.0 {
        lo = hi;
        hi *= 1.2;
        assert!(hi < 5000.0, "no flutter of the closed-form section");
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if piston_section_growth(mid).0 < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let (u_ref, f_ref) = (hi, piston_section_growth(hi).1);
    {
        use asefin_rfa::RationalApproximation as _;
        assert_eq!(
            pipeline.rfa().unwrap().aero_states(),
            0,
            "piston theory needs no lags"
        );
    }
    let grid = asefin::analyses::VelocityGrid {
        start: 0.5 * u_ref,
        stop: 1.5 * u_ref,
        count: 41,
    };
    for method in [FlutterMethod::Pk, FlutterMethod::StateSpace] {
        let (first, du, df) = first_flutter_against(&pipeline, method, &grid, (u_ref, f_ref));
        eprintln!(
            "piston theory {method:?}: U_F {:.4} m/s, f {:.4} Hz; closed form {u_ref:.4} m/s, {f_ref:.4} Hz ({du:+.1e}, {df:+.1e})",
            first.velocity, first.frequency_hz
        );
        // Measured 1.2e-16 in speed and 1.2e-9 in frequency, but the grid holds the closed
        // form's speed as a node: the bound is the crossing search's own precision, its
        // velocity tolerance of 1e-3 m/s (4e-6 of U_F), with a factor of 2.5.
        assert!(
            du.abs() < 1e-5 && df.abs() < 1e-5,
            "{method:?}: U_F {} vs {u_ref} m/s ({:+.3} %), f {} vs {f_ref} Hz ({:+.3} %)",
            first.velocity,
            100.0 * du,
            first.frequency_hz,
            100.0 * df
        );
    }
}

//! The supersonic lifting surface against linear supersonic theory, each check with its own
//! independent solution written here:
//!
//! - steady lift of rectangles: C_Lα = (4/β)(1 − 1/(2βA)) for βA ≥ 1 (the tip Mach cones of
//!   linear theory; Bonney 1947, Jones & Cohen 1957 §8);
//! - steady lift of delta wings: 4/β with supersonic leading edges, the conical-flow result
//!   2π tan ε / E(√(1 − β² tan² ε)) with subsonic ones (Stewart 1946; E the complete elliptic
//!   integral of the second kind, by quadrature here);
//! - the 2-D oscillating airfoil (Garrick & Rubinow 1946): the potential
//!   ψ(x) = −(1/β)∫₀ˣ (w/U)(ξ) e^{−iμ(x−ξ)} J₀(ν(x−ξ)) dξ by the trapezoidal rule with a power
//!   series for J₀ — a one-dimensional quadrature, not the method's box integrals and diaphragm;
//! - the high-Mach limit, first-order piston theory ΔCp = −(4/M)(w/U);
//! - flutter of the rigid typical section on plunge and pitch springs against the same 2-D
//!   theory, with piston theory (classical and Ackeret) beside it (docs/validation.md).
//!
//! Tolerances sit just above the measured error on the grids used (stated at each).
#![allow(clippy::unwrap_used)]

use asefin_aero::supersonic::SupersonicLiftingSurface;
use asefin_aero::{AeroError, AeroModel, BoxShapes, Divisions, LiftingSurface};
use asefin_core::c64;

/// The model of the one lifting surface `surface` with its mirror image in y = 0 (root
/// reflection).
fn one_surface(surface: LiftingSurface) -> AeroModel {
    AeroModel::new(vec![surface], true).unwrap()
}

/// C_Lα [1/rad] of `surface` at Mach `mach` on a grid of `n` chordwise boxes.
fn lift_slope(surface: LiftingSurface, mach: f64, n: usize) -> f64 {
    let model = one_surface(surface);
    let t = SupersonicLiftingSurface { chordwise_boxes: n }
        .rigid_coefficients(&model, mach, 0.5, 0.0, &[0.0])
        .unwrap();
    t.points[0].cl_pitch.re
}

/// Rectangles of aspect ratio 2 and 4 (full span, root reflection) at Mach 1.2, 1.5, 2 and 3
/// against (4/β)(1 − 1/(2βA)). Measured on 40 boxes: +1.1 % (the worst, M 1.2, A = 2, βA =
/// 1.33) down to +0.08 %, halving with the grid (first order: +0.53 % on 80 boxes).
#[test]
fn rectangles_have_the_tip_cone_lift_slope() {
    for mach in [1.2f64, 1.5, 2.0, 3.0] {
        let beta = (mach * mach - 1.0).sqrt();
        for aspect_ratio in [2.0f64, 4.0] {
            let exact = 4.0 / beta * (1.0 - 1.0 / (2.0 * beta * aspect_ratio));
            let wing = LiftingSurface::trapezoid(1.0, 1.0, aspect_ratio / 2.0, 0.0, 0.0, 4, 8);
            let got = lift_slope(wing, mach, 40);
            let error = got / exact - 1.0;
            assert!(
                (0.0..0.012).contains(&error),
                "M {mach}, A {aspect_ratio}: {got} vs {exact} ({:.3} %)",
                100.0 * error
            );
        }
    }
    // First-order convergence: twice the boxes, half the error (M 1.2, A = 2).
    let beta = (1.44f64 - 1.0).sqrt();
    let exact = 4.0 / beta * (1.0 - 1.0 / (2.0 * beta * 2.0));
    let wing = || LiftingSurface::trapezoid(1.0, 1.0, 1.0, 0.0, 0.0, 4, 8);
    let e40 = lift_slope(wing(), 1.2, 40) / exact - 1.0;
    let e80 = lift_slope(wing(), 1.2, 80) / exact - 1.0;
    assert!((e40 / e80 - 2.0).abs() < 0.1, "{e40} {e80}");
}

/// E(k), the complete elliptic integral of the second kind of modulus k, by the midpoint rule
/// on [0, π/2] (a smooth periodic integrand: spectrally accurate).
fn elliptic_e(k: f64) -> f64 {
    let n = 2000;
    let h = std::f64::consts::FRAC_PI_2 / n as f64;
    (0..n)
        .map(|i| {
            let t = (i as f64 + 0.5) * h;
            (1.0 - k * k * t.sin().powi(2)).sqrt() * h
        })
        .sum()
}

/// Delta wings (apex at the root leading edge, unswept trailing edge; tip chord 0.1 % of the
/// root) with a supersonic leading edge (Mach 2, 45°: 4/β) and subsonic ones (Mach 1.2 at 45°
/// and Mach 1.5 at 56.3°: conical flow). Measured on 80 boxes: −0.14 %, −0.80 %, −1.27 % (the
/// staircase of the swept edge on the rectangular grid, converging slowly where the edge is
/// subsonic).
#[test]
fn delta_wings_have_the_conical_flow_lift_slope() {
    for (mach, slope, tolerance) in [
        (2.0f64, 1.0f64, 0.004),
        (1.2, 1.0, 0.011),
        (1.5, 1.5, 0.016),
    ] {
        let beta = (mach * mach - 1.0).sqrt();
        let tan_eps = 1.0 / slope;
        let m = beta * tan_eps;
        let exact = if m >= 1.0 {
            4.0 / beta
        } else {
            2.0 * std::f64::consts::PI * tan_eps / elliptic_e((1.0 - m * m).sqrt())
        };
        let wing = LiftingSurface::trapezoid(1.0, 1e-3, 1.0 / slope, slope.atan(), 0.0, 4, 6);
        let got = lift_slope(wing, mach, 80);
        assert!(
            (got / exact - 1.0).abs() < tolerance,
            "M {mach}, m = {m:.3}: {got} vs {exact}"
        );
    }
}

/// J₀(z): its power series for |z| ≤ 12, else its integral (1/π)∫₀^π cos(z sin θ) dθ by the
/// trapezoidal rule (periodic and smooth: exact to rounding with 2|z| + 64 points).
fn bessel_j0(z: f64) -> f64 {
    if z.abs() > 12.0 {
        let n = (2.0 * z.abs()) as usize + 64;
        let h = std::f64::consts::PI / n as f64;
        return (0..n)
            .map(|i| (z * (i as f64 * h).sin()).cos())
            .sum::<f64>()
            / n as f64;
    }
    let q = -0.25 * z * z;
    let (mut term, mut sum) = (1.0, 1.0);
    for k in 1..200 {
        term *= q / (k * k) as f64;
        sum += term;
        if term.abs() < 1e-17 * sum.abs().max(1e-300) {
            break;
        }
    }
    sum
}

/// The section's coordinates: plunge h (up, w = h) and nose-up pitch α about x_ea
/// (w = −(x − x_ea)α), chord from x = 0.
#[derive(Clone, Copy)]
struct Section {
    chord: f64,
    elastic_axis: f64,
}

impl Section {
    fn semichord(&self) -> f64 {
        0.5 * self.chord
    }
    /// φ of coordinate j at x.
    fn shape(&self, j: usize, x: f64) -> f64 {
        if j == 0 {
            1.0
        } else {
            -(x - self.elastic_axis)
        }
    }
    /// w/U of coordinate j at x and ω/U = κ.
    fn downwash(&self, j: usize, x: f64, kappa: f64) -> c64 {
        if j == 0 {
            c64::new(0.0, kappa)
        } else {
            c64::new(-1.0, -kappa * (x - self.elastic_axis))
        }
    }
}

/// Q_ij = ∫ φ_i ΔCp_j dx per unit span [m] of the exact 2-D theory at Mach `mach` and k = ωb/U.
fn exact_2d(s: Section, mach: f64, k: f64) -> [[c64; 2]; 2] {
    let plunge = |_: f64| (1.0, 0.0);
    let pitch = |x: f64| (-(x - s.elastic_axis), -1.0);
    let q = exact_2d_modes(&[&plunge, &pitch], s.chord, mach, k);
    [[q[0][0], q[0][1]], [q[1][0], q[1][1]]]
}

/// Q per unit span of first-order piston theory ΔCp = −(4/μ)(w/U), μ = M or β.
fn piston_2d(s: Section, mach_factor: f64, k: f64) -> [[c64; 2]; 2] {
    let kappa = k / s.semichord();
    let n = 400;
    let h = s.chord / n as f64;
    let mut q = [[c64::new(0.0, 0.0); 2]; 2];
    for l in 0..n {
        let x = (l as f64 + 0.5) * h;
        for (i, row) in q.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v += -4.0 / mach_factor * s.shape(i, x) * s.downwash(j, x, kappa) * h;
            }
        }
    }
    q
}

/// Width of the root strip of [`pressure_strip`] [chords].
const STRIP: f64 = 0.25;

/// Q per unit span of the supersonic lifting surface in two-dimensional flow, through the GAF
/// path (`compute_gaf`: the method's own weights on its grid): two rectangles with root
/// reflection whose tip Mach cones end before the root, of semispans S and 2S — the tip
/// regions are alike, so (Q(2S) − Q(S))/S is the 2-D section's.
fn lifting_surface_strip(s: Section, mach: f64, k: f64, boxes: usize) -> [[c64; 2]; 2] {
    let beta = (mach * mach - 1.0).sqrt();
    let semispan = 1.2 * s.chord / beta;
    let b = s.semichord();
    let q = |span: f64| {
        let surface = LiftingSurface::trapezoid(s.chord, s.chord, span, 0.0, 0.0, 8, 8);
        let model = one_surface(surface);
        let shapes = BoxShapes::rigid_plunge_pitch(&model, b, s.elastic_axis);
        let names = ["plunge".to_string(), "pitch".to_string()];
        SupersonicLiftingSurface {
            chordwise_boxes: boxes,
        }
        .compute_gaf(&model, &shapes, &names, mach, b, &[k])
        .unwrap()
        .matrices
        .remove(0)
    };
    let (q1, q2) = (q(semispan), q(2.0 * semispan));
    let mut out = [[c64::new(0.0, 0.0); 2]; 2];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            // rigid_plunge_pitch's plunge is h = b, in its shape and its weight: per unit h.
            let scale = [1.0 / b, 1.0][i] * [1.0 / b, 1.0][j];
            *v = (q2[(i, j)] - q1[(i, j)]) * scale / semispan;
        }
    }
    out
}

/// Q per unit span from the box pressures (`pressure_coefficients`): the root strip (a quarter
/// chord wide) of a rectangle with root reflection whose tip Mach cone ends outboard of it,
/// weighted by the exact shapes at the centres of its 40 chordwise boxes.
fn pressure_strip(s: Section, mach: f64, k: f64, boxes: usize) -> [[c64; 2]; 2] {
    let beta = (mach * mach - 1.0).sqrt();
    let span = STRIP * s.chord + 1.3 * s.chord / beta;
    let n_c = 40;
    let strip = STRIP * s.chord / span;
    let surface = LiftingSurface {
        root_leading_edge: [0.0; 3],
        root_chord: s.chord,
        tip_leading_edge: [0.0, span, 0.0],
        tip_chord: s.chord,
        chordwise: Divisions::Uniform(n_c),
        // The root strip, then strips at most half a chord wide (box aspect ratio ≤ 20).
        spanwise: {
            let outer = ((1.0 - strip) / strip).ceil() as usize;
            let mut f = vec![0.0];
            f.extend((0..=outer).map(|i| strip + (1.0 - strip) * i as f64 / outer as f64));
            Divisions::Fractions(f)
        },
    };
    let model = one_surface(surface);
    let b = s.semichord();
    let shapes = BoxShapes::rigid_plunge_pitch(&model, b, s.elastic_axis);
    let cp = SupersonicLiftingSurface {
        chordwise_boxes: boxes,
    }
    .pressure_coefficients(&model, &shapes, mach, b, k)
    .unwrap();
    let mut q = [[c64::new(0.0, 0.0); 2]; 2];
    let width = STRIP * s.chord;
    for (bi, bx) in model.boxes().iter().enumerate() {
        if bx.strip_index != 0 {
            continue;
        }
        let xc = (bx.chordwise_index as f64 + 0.5) * s.chord / n_c as f64;
        for (i, row) in q.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                // rigid_plunge_pitch's plunge is h = b: per unit h, divide by b.
                let scale = if j == 0 { 1.0 / b } else { 1.0 };
                *v += s.shape(i, xc) * cp[(bi, j)] * scale * bx.area / width;
            }
        }
    }
    q
}

/// The 2-D check of the unsteady forces, through the GAF path: the section of the lifting
/// surface against the exact theory at Mach 1.05, 1.1, 1.3 and 2, k = 0 to 2, every element of
/// Q for plunge and pitch about 40 % chord, on 40 grid boxes (refined by the method where the
/// potential's wavenumber needs it). Measured: at most 1.30 % of the element at Mach 1.05 and
/// k = 2 (the moment of plunge), 0.41 % at Mach 1.1, 0.15 % from Mach 1.3.
#[test]
fn the_root_strip_is_the_exact_two_dimensional_airfoil() {
    let s = Section {
        chord: 1.0,
        elastic_axis: 0.4,
    };
    let mut worst: f64 = 0.0;
    for mach in [1.05, 1.1, 1.3, 2.0] {
        for k in [0.0, 0.2, 0.5, 1.0, 2.0] {
            let exact = exact_2d(s, mach, k);
            let got = lifting_surface_strip(s, mach, k, 40);
            for i in 0..2 {
                for j in 0..2 {
                    let scale = exact[i][j].norm().max(1e-3 * exact[1][1].norm());
                    let error = (got[i][j] - exact[i][j]).norm() / scale;
                    worst = worst.max(error);
                    // Measured worst: 1.30 % at M 1.05 (k = 2), 0.41 % at M 1.1, 0.15 % from
                    // M 1.3 (the potential's wavenumber (ω/U)M/(M − 1) grows towards M = 1).
                    let tolerance = if mach < 1.08 {
                        0.015
                    } else if mach < 1.2 {
                        0.005
                    } else {
                        0.002
                    };
                    assert!(
                        error < tolerance,
                        "M {mach} k {k} Q[{i}{j}]: {} vs {} ({:.3} %)",
                        got[i][j],
                        exact[i][j],
                        100.0 * error
                    );
                }
            }
        }
    }
    println!(
        "root strip against the exact 2-D airfoil: worst {:.4} %",
        100.0 * worst
    );
}

/// The high-Mach limit: first-order piston theory with Ackeret's factor approaches the exact
/// 2-D forces as M grows (largest element error over k = 0.1, 0.5, 1 relative to the largest
/// element of Q, measured: 29 % at Mach 2, 3.5 % at Mach 5, 0.85 % at Mach 10, printed with
/// `--nocapture`), and
/// the lifting surface's strip follows the exact theory at Mach 5 (measured: 0.37 % of the
/// element, the pitch lift at k = 0.5 on 60 grid boxes).
#[test]
fn high_mach_numbers_tend_to_piston_theory() {
    let s = Section {
        chord: 1.0,
        elastic_axis: 0.4,
    };
    let mut previous = f64::INFINITY;
    for (mach, tolerance) in [(2.0f64, 0.3), (5.0, 0.037), (10.0, 0.012)] {
        let beta = (mach * mach - 1.0).sqrt();
        let mut worst: f64 = 0.0;
        for k in [0.1, 0.5, 1.0] {
            let exact = exact_2d(s, mach, k);
            let piston = piston_2d(s, beta, k);
            // Relative to the largest element of Q (the small moment of plunge would make
            // element-wise ratios meaningless).
            let scale = exact.iter().flatten().map(|q| q.norm()).fold(0.0, f64::max);
            for i in 0..2 {
                for j in 0..2 {
                    worst = worst.max((piston[i][j] - exact[i][j]).norm() / scale);
                }
            }
            println!("M {mach} k {k}: piston (Ackeret) off the exact Q by {worst:.4}");
        }
        assert!(worst < tolerance, "M {mach}: piston off by {worst}");
        assert!(worst < previous, "M {mach}: {worst} not below {previous}");
        previous = worst;
    }
    let exact = exact_2d(s, 5.0, 0.5);
    let strip = lifting_surface_strip(s, 5.0, 0.5, 60);
    for i in 0..2 {
        for j in 0..2 {
            let error = (strip[i][j] - exact[i][j]).norm() / exact[i][j].norm();
            assert!(
                error < 0.005,
                "Q[{i}{j}] {} vs {}",
                strip[i][j],
                exact[i][j]
            );
        }
    }
}

/// The typical section of the literature (semichord b = 0.5 m, elastic axis at 40 % chord,
/// x_α = 0.2, r_α² = 0.25, ω_h/ω_α = 0.5, ω_α = 60 rad/s, μ = m/(πρb²) = 50, sea-level
/// density; the section of `piston_typical_section.rs`).
struct TypicalSection {
    s: Section,
    mass: [[f64; 2]; 2],
    stiffness: [f64; 2],
    density: f64,
}

impl TypicalSection {
    fn new() -> Self {
        let (b, rho) = (0.5, 1.225);
        let m = 50.0 * std::f64::consts::PI * rho * b * b;
        let (x_alpha, r2, omega) = (0.2, 0.25, 60.0f64);
        let i_alpha = m * r2 * b * b;
        Self {
            s: Section {
                chord: 2.0 * b,
                elastic_axis: 0.4 * 2.0 * b,
            },
            mass: [[m, -m * x_alpha * b], [-m * x_alpha * b, i_alpha]],
            stiffness: [m * (0.5 * omega).powi(2), i_alpha * omega * omega],
            density: rho,
        }
    }

    /// Largest V-g damping g required for neutral motion at reduced frequency k and its
    /// velocity [m/s]: K(1 + ig)x = ω²[M + ρb²/(2k²) Q(k)]x (the k method), both branches.
    fn largest_g(&self, q: [[c64; 2]; 2], k: f64) -> (f64, f64) {
        let b = self.s.semichord();
        let f = self.density * b * b / (2.0 * k * k);
        // K⁻¹A, A = M + f Q
        let a =
            |i: usize, j: usize| (c64::new(self.mass[i][j], 0.0) + f * q[i][j]) / self.stiffness[i];
        let (a00, a01, a10, a11) = (a(0, 0), a(0, 1), a(1, 0), a(1, 1));
        let tr = a00 + a11;
        let det = a00 * a11 - a01 * a10;
        let disc = (tr * tr / 4.0 - det).sqrt();
        [tr / 2.0 + disc, tr / 2.0 - disc]
            .into_iter()
            .filter(|l| l.re > 0.0)
            .map(|l| (l.im / l.re, (1.0 / l.re).sqrt() * b / k))
            .max_by(|x, y| x.0.total_cmp(&y.0))
            .unwrap_or((f64::NEG_INFINITY, 0.0))
    }

    /// The flutter speed [m/s]: the first zero of the largest g as k falls from 2 (bisection
    /// in k between the bracketing grid values).
    fn flutter_speed(&self, aero: &dyn Fn(f64) -> [[c64; 2]; 2]) -> f64 {
        let g = |k: f64| self.largest_g(aero(k), k);
        let mut k_hi = 2.0;
        let (mut g_hi, _) = g(k_hi);
        assert!(g_hi < 0.0, "unstable at k = 2");
        let mut k_lo = k_hi;
        loop {
            k_lo *= 0.8;
            assert!(k_lo > 1e-3, "no flutter");
            let (g_lo, _) = g(k_lo);
            if g_lo >= 0.0 {
                break;
            }
            k_hi = k_lo;
            g_hi = g_lo;
        }
        let _ = g_hi;
        for _ in 0..20 {
            let mid = 0.5 * (k_lo + k_hi);
            if g(mid).0 >= 0.0 {
                k_lo = mid;
            } else {
                k_hi = mid;
            }
        }
        g(0.5 * (k_lo + k_hi)).1
    }
}

/// Flutter of the typical section at Mach 1.3, 1.6, 2 and 3: the supersonic lifting surface
/// against the exact 2-D theory, with first-order piston theory (classical μ = M and Ackeret
/// μ = β) in the same table (docs/validation.md, run with `--nocapture` to print it).
/// Measured (24 grid boxes, the box pressures on 40 chordwise boxes): the lifting surface
/// within 0.01 % of the exact theory at every Mach; piston theory +65 % (classical) and +35 % (Ackeret) at Mach 1.3, +2.2 % and −0.7 % at
/// Mach 3.
#[test]
fn typical_section_flutter_against_exact_and_piston_theory() {
    let t = TypicalSection::new();
    println!(
        "| Mach | exact 2-D [m/s] | lifting surface [m/s] | piston classical [m/s] | piston Ackeret [m/s] |"
    );
    println!("|---|---|---|---|---|");
    let mut rows = Vec::new();
    for mach in [1.3f64, 1.6, 2.0, 3.0] {
        let beta = (mach * mach - 1.0).sqrt();
        let exact = t.flutter_speed(&|k| exact_2d(t.s, mach, k));
        let surface = t.flutter_speed(&|k| pressure_strip(t.s, mach, k, 24));
        let classical = t.flutter_speed(&|k| piston_2d(t.s, mach, k));
        let ackeret = t.flutter_speed(&|k| piston_2d(t.s, beta, k));
        println!(
            "| {mach} | {exact:.1} | {surface:.1} ({:+.2} %) | {classical:.1} ({:+.1} %) | {ackeret:.1} ({:+.1} %) |",
            100.0 * (surface / exact - 1.0),
            100.0 * (classical / exact - 1.0),
            100.0 * (ackeret / exact - 1.0)
        );
        rows.push((mach, exact, surface, classical, ackeret));
    }
    for &(mach, exact, surface, classical, ackeret) in &rows {
        assert!(
            (surface / exact - 1.0).abs() < 0.001,
            "M {mach}: lifting surface {surface} vs exact {exact}"
        );
        // Classical piston theory is unconservative (too fast) at every Mach of the table;
        // Ackeret's factor is closer at every Mach (the default of [aero] mach_factor).
        assert!(classical > exact, "M {mach}");
        assert!(
            (ackeret / exact - 1.0).abs() < (classical / exact - 1.0).abs(),
            "M {mach}"
        );
    }
    // Near Mach 1 both are far too fast: more than 30 % at Mach 1.3.
    assert!(rows[0].3 / rows[0].1 > 1.3 && rows[0].4 / rows[0].1 > 1.3);
    // Both approach the exact theory as M grows.
    assert!((rows[3].3 / rows[3].1 - 1.0).abs() < (rows[0].3 / rows[0].1 - 1.0).abs());
    assert!((rows[3].4 / rows[3].1 - 1.0).abs() < (rows[0].4 / rows[0].1 - 1.0).abs());
}

/// Bad input, one named error each: outside the Mach range, a sonic leading edge, a subsonic
/// trailing edge, a surface with dihedral, one in another's wake, one spanning −y.
#[test]
fn bad_inputs_are_refused_by_name() {
    let method = SupersonicLiftingSurface::default();
    let rect = one_surface(LiftingSurface::trapezoid(1.0, 1.0, 1.0, 0.0, 0.0, 4, 4));
    let rigid = |m: &AeroModel| BoxShapes::rigid_plunge_pitch(m, 0.5, 0.0);
    let names = ["plunge".to_string(), "pitch".to_string()];
    let gaf =
        |m: &AeroModel, mach: f64| method.compute_gaf(m, &rigid(m), &names, mach, 0.5, &[0.0]);
    assert!(matches!(
        gaf(&rect, 1.02),
        Err(AeroError::TransonicGap { .. })
    ));
    let e = gaf(&rect, 6.0).unwrap_err().to_string();
    assert!(e.contains("1.05 <= M <= 5"), "{e}");
    // Mach 2: the Mach lines are swept 60°; a 60° leading edge is sonic.
    // (tip chord [m], leading-edge sweep [deg], dihedral [rad], Mach, what the error names):
    // at Mach 2 the Mach lines are swept 60°, so a 60° leading edge is sonic; a trailing edge
    // swept 45° is subsonic at Mach 1.2 (Mach lines swept 33.6°); a bent surface is not planar.
    let cases = [
        (0.5, 60.0, 0.0, 2.0, ["leading edge", "sonic"]),
        (1.0, 45.0, 0.0, 1.2, ["trailing edge", "subsonic"]),
        (1.0, 0.0, 0.2, 2.0, ["planar", "planar"]),
    ];
    for (tip, sweep_deg, dihedral, mach, names) in cases {
        let surface =
            LiftingSurface::trapezoid(1.0, tip, 1.0, f64::to_radians(sweep_deg), dihedral, 4, 4);
        let e = gaf(&one_surface(surface), mach).unwrap_err().to_string();
        assert!(names.iter().all(|n| e.contains(n)), "{e}");
    }
    // A surface in another's wake (tandem), and one spanning −y (normal −z).
    let front = LiftingSurface::trapezoid(1.0, 1.0, 1.0, 0.0, 0.0, 4, 4);
    let mut aft = front.clone();
    aft.root_leading_edge[0] = 2.0;
    aft.tip_leading_edge[0] = 2.0;
    let tandem = AeroModel::new(vec![front, aft], true).unwrap();
    let e = gaf(&tandem, 2.0).unwrap_err().to_string();
    assert!(e.contains("wake"), "{e}");
    let mut left = LiftingSurface::trapezoid(1.0, 1.0, 1.0, 0.0, 0.0, 4, 4);
    left.tip_leading_edge[1] = -1.0;
    let left = AeroModel::new(vec![left], false).unwrap();
    let e = gaf(&left, 2.0).unwrap_err().to_string();
    assert!(e.contains("spanning +y"), "{e}");
}

/// A mode shape of the chord: φ(x) and φ′(x).
type ChordShape = fn(f64) -> (f64, f64);

/// Pitch about 40 % chord and a parabolic camber mode φ = ((x − 0.4)/c)² of a unit chord.
const CHORD_MODES: [ChordShape; 2] = [
    |x| (-(x - 0.4), -1.0),
    |x| ((x - 0.4).powi(2), 2.0 * (x - 0.4)),
];

/// The exact 2-D Q (per unit span) of chord shapes `modes` (φ, φ′ of x; chord `chord` from
/// x = 0) at Mach `mach` and k = ωb/U, b = chord/2, by quadrature of
/// ψ(x) = −(1/β) ∫₀ˣ (w/U)(ξ) e^{−iμ(x−ξ)} J₀(ν(x−ξ)) dξ (Garrick & Rubinow 1946),
/// ΔCp = 4(ψ′ + iκψ) and ∫ φ ψ′ dx = [φψ] − ∫ φ′ ψ dx (exact integration by parts).
fn exact_2d_modes(
    modes: &[&dyn Fn(f64) -> (f64, f64)],
    chord: f64,
    mach: f64,
    k: f64,
) -> Vec<Vec<c64>> {
    let kappa = k / (0.5 * chord);
    let beta = (mach * mach - 1.0).sqrt();
    let (mu, nu) = (
        kappa * mach * mach / (beta * beta),
        kappa * mach / (beta * beta),
    );
    // Enough nodes for the kernel's fastest wavenumber μ + ν = κM/(M − 1): 30 per wavelength.
    let n = (600.0f64).max(5.0 * (mu + nu) * chord) as usize;
    let h = chord / n as f64;
    let x: Vec<f64> = (0..=n).map(|i| i as f64 * h).collect();
    let kernel: Vec<c64> = (0..=n)
        .map(|d| c64::from_polar(bessel_j0(nu * d as f64 * h), -mu * d as f64 * h))
        .collect();
    let trap = |f: &dyn Fn(usize) -> c64| -> c64 {
        (0..=n)
            .map(|i| if i == 0 || i == n { 0.5 * f(i) } else { f(i) })
            .sum::<c64>()
            * h
    };
    let i_kappa = c64::new(0.0, kappa);
    let mut q = vec![vec![c64::new(0.0, 0.0); modes.len()]; modes.len()];
    for (j, mode_j) in modes.iter().enumerate() {
        let w = |xi: f64| {
            let (phi, slope) = mode_j(xi);
            slope + i_kappa * phi
        };
        let psi: Vec<c64> = (0..=n)
            .map(|i| {
                // ψ(0) = 0: the integral over no length (the rule would count half a node).
                if i == 0 {
                    return c64::new(0.0, 0.0);
                }
                let s: c64 = (0..=i)
                    .map(|l| {
                        let f = w(x[l]) * kernel[i - l];
                        if l == 0 || l == i { 0.5 * f } else { f }
                    })
                    .sum();
                -s * h / beta
            })
            .collect();
        for (i, mode_i) in modes.iter().enumerate() {
            let ends = mode_i(chord).0 * psi[n] - mode_i(0.0).0 * psi[0];
            let interior = trap(&|l| {
                let (phi, slope) = mode_i(x[l]);
                (i_kappa * phi - slope) * psi[l]
            });
            q[i][j] = 4.0 * (ends + interior);
        }
    }
    q
}

/// The elastic-mode path: shapes given at the boxes' force and collocation points with their
/// slopes (as the spline gives them), interpolated inside each box by the method. A parabolic
/// camber mode with pitch, on the root strip against the exact 2-D theory at Mach 1.5, k = 0,
/// 0.5, 1.5: measured within 0.056 % of the largest element (tolerance 0.12 %, twice that).
#[test]
fn a_cambering_mode_through_the_box_shapes() {
    let mach = 1.5f64;
    let beta = (mach * mach - 1.0).sqrt();
    let span = STRIP + 1.3 / beta;
    let n_c = 40;
    let strip = STRIP / span;
    let outer = ((1.0 - strip) / strip).ceil() as usize;
    let mut fractions = vec![0.0];
    fractions.extend((0..=outer).map(|i| strip + (1.0 - strip) * i as f64 / outer as f64));
    let surface = LiftingSurface {
        root_leading_edge: [0.0; 3],
        root_chord: 1.0,
        tip_leading_edge: [0.0, span, 0.0],
        tip_chord: 1.0,
        chordwise: Divisions::Uniform(n_c),
        spanwise: Divisions::Fractions(fractions),
    };
    let model = one_surface(surface);
    let boxes = model.boxes();
    let at = |m: usize, x: f64| CHORD_MODES[m](x);
    let shapes = BoxShapes {
        force: asefin_core::Mat::from_fn(boxes.len(), 2, |b, m| at(m, boxes[b].force_point[0]).0),
        collocation: asefin_core::Mat::from_fn(boxes.len(), 2, |b, m| {
            at(m, boxes[b].collocation_point[0]).0
        }),
        slope: asefin_core::Mat::from_fn(boxes.len(), 2, |b, m| {
            at(m, boxes[b].collocation_point[0]).1
        }),
    };
    let method = SupersonicLiftingSurface {
        chordwise_boxes: 80,
    };
    let mut worst: f64 = 0.0;
    for k in [0.0, 0.5, 1.5] {
        let cp = method
            .pressure_coefficients(&model, &shapes, mach, 0.5, k)
            .unwrap();
        // The strip's forces per unit span, weighted by the exact shapes at the box centres.
        let mut got = [[c64::new(0.0, 0.0); 2]; 2];
        for (b, bx) in boxes
            .iter()
            .enumerate()
            .filter(|(_, bx)| bx.strip_index == 0)
        {
            let xc = (bx.chordwise_index as f64 + 0.5) / n_c as f64;
            for (i, row) in got.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v += at(i, xc).0 * cp[(b, j)] * bx.area / STRIP;
                }
            }
        }
        let (pitch, camber) = (CHORD_MODES[0], CHORD_MODES[1]);
        let exact = exact_2d_modes(&[&pitch, &camber], 1.0, mach, k);
        let scale = exact.iter().flatten().map(|q| q.norm()).fold(0.0, f64::max);
        for i in 0..2 {
            for j in 0..2 {
                let error = (got[i][j] - exact[i][j]).norm() / scale;
                worst = worst.max(error);
                assert!(
                    error < 0.0012,
                    "k {k} Q[{i}{j}]: {} vs {}",
                    got[i][j],
                    exact[i][j]
                );
            }
        }
    }
    println!(
        "camber mode against the exact 2-D airfoil: worst {:.4} %",
        100.0 * worst
    );
}

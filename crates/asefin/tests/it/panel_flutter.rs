//! Published panel-flutter results of first-order piston theory reproduced with asefin's MITC4
//! plate modes (`asefin_modal::panel`) and asefin-aero's piston-theory GAF integrated on those
//! modes (the integration the fin uses: `PistonTheory::compute_gaf` on an `IntegrationGrid`,
//! shapes by the elements' interpolation).
//!
//! **The problem.** A flat panel of length a (along the flow, +x) and width b, bending
//! rigidity D = Et³/(12(1 − ν²)), with supersonic flow on its upper side only. Quasi-steady
//! first-order piston theory gives the upward load −(2q/β)·∂w/∂x (plus a damping term in
//! ∂w/∂t); the non-dimensional dynamic pressure is λ = 2qa³/(βD), β = √(M² − 1), and the
//! critical λ_cr with aerodynamic damping neglected is where two natural frequencies coalesce
//! (the limit of vanishing mass ratio ρa/(ρ_m t M) of the damped problem). The values:
//!
//! | panel | λ_cr | source |
//! |---|---|---|
//! | two-dimensional (cylindrical bending), simply supported | 343.3 | Hedgepeth (1957); Dowell (1975) |
//! | two-dimensional, clamped | 636.6 | Dowell (1975); Olson (1967, finite elements) |
//! | square (a = b), simply supported on all edges | 512.6 | Olson (1970, finite elements); Dowell (1975) |
//!
//! Hedgepeth, J. M. (1957): Flutter of rectangular simply supported panels at high supersonic
//! speeds. J. Aeronaut. Sci. 24(8). Dowell, E. H. (1975): Aeroelasticity of Plates and
//! Shells, Noordhoff. Olson, M. D. (1967): Finite elements applied to panel flutter. AIAA J.
//! 5(12). Olson, M. D. (1970): Some flutter solutions using finite elements. AIAA J. 8(4).
//!
//! **asefin's convention and the one-sided conversion.** asefin's piston theory is that of a
//! lifting surface with flow on both sides: Δp = −(4q/μ)(∂w/∂x + (1/U)∂w/∂t), Q = A₀ + ik A₁.
//! A panel has flow on one side only, so its generalized force is exactly half:
//! F = q·(A₀/2)·ζ at k = 0. With `mach_factor = ackeret` μ = β, so λ = 2qa³/(μD) is the
//! published parameter. With mass-normalized modes the aeroelastic stiffness is
//! Ω² − q·A₀/2, and λ_cr is the lowest q at which two of its eigenvalues become complex.
//!
//! **Independent truth in this file.** Besides the published values, the simply supported
//! cases are computed here by Galerkin's method on the exact modes sin(mπx/a)·sin(πy/b)
//! (closed-form stiffness and aerodynamic integrals, Hedgepeth's and Dowell's method),
//! converged in the number of modes, and both two-dimensional panels by Hermite-cubic beam
//! elements: they reproduce the published 343.3, 636.6 and 512.6 and check the definitions
//! above.
//!
//! **The damping term** (p-k). With the aerodynamic damping kept, the flutter dynamic
//! pressure of a light panel (small ρa/(ρ_m t)) tends to the coalescence value from above
//! (Dowell 1975): asefin's p-k on the panel's GAF table, checked against the exact eigenvalues
//! of the first-order system (the table is linear in ik, so that system is exact).
#![allow(clippy::unwrap_used)]

use asefin_aero::LiftingSurface;
use asefin_aero::piston::{IntegrationGrid, MachFactor, PistonTheory};
use asefin_analysis::{
    FlightSchedule, GafInterpolant, ModeLabels, PkOptions, PkProblem, pk_flutter,
};
use asefin_core::{Mat, c64, linalg};
use asefin_modal::panel::{EdgeSupport, PanelEdges, PanelModes};
use asefin_modal::{Material, Mesh, MeshSpec, Planform, Thickness};
use std::f64::consts::PI;

/// Panel length along the flow a \[m\].
const A: f64 = 0.5;
/// Plate thickness t \[m\] (t/a = 0.002: thin, shear deformation negligible).
const T: f64 = 0.001;
/// Young's modulus \[Pa\] and density [kg/m³] (aluminium).
const E: f64 = 70.0e9;
const RHO_PLATE: f64 = 2700.0;
/// Mach number of the tables; μ = β = √(M² − 1) = √3.
const MACH: f64 = 2.0;

/// Published λ_cr (module docs).
const PUBLISHED_2D_SIMPLY_SUPPORTED: f64 = 343.3;
const PUBLISHED_2D_CLAMPED: f64 = 636.6;
const PUBLISHED_SQUARE_SIMPLY_SUPPORTED: f64 = 512.6;

struct Panel {
    width: f64,
    poisson: f64,
    edges: PanelEdges,
    mesh: (usize, usize),
    modes: usize,
}

impl Panel {
    /// A strip in cylindrical bending: ν = 0 (so the strip is exactly a wide beam of rigidity
    /// D = Et³/12), the long edges free, the leading and trailing edges supported; a/b = 8
    /// keeps the twisting modes far above the bending modes that coalesce.
    fn strip(support: EdgeSupport, elements: usize) -> Self {
        Self {
            width: A / 8.0,
            poisson: 0.0,
            edges: PanelEdges {
                leading: support,
                trailing: support,
                root: EdgeSupport::Free,
                tip: EdgeSupport::Free,
            },
            mesh: (elements, 1),
            modes: 10,
        }
    }

    /// The square panel simply supported on all edges (ν = 0.3); 24 modes hold the (m, 1)
    /// modes up to m = 6 (the only ones the flow couples with (1, 1) and (2, 1)).
    fn square(elements: usize) -> Self {
        Self {
            width: A,
            poisson: 0.3,
            edges: PanelEdges::all(EdgeSupport::SimplySupported),
            mesh: (elements, elements),
            modes: 24,
        }
    }

    fn material(&self) -> Material {
        Material {
            youngs_modulus: E,
            poisson: self.poisson,
            density: RHO_PLATE,
            rigid: false,
        }
    }

    fn rigidity(&self) -> f64 {
        self.material().bending_rigidity(T)
    }

    /// The panel's modes (ω² ascending) and its one-sided piston-theory table
    /// Q_panel(k) = Q(k)/2 at `reduced_frequencies` (reference semichord a/2).
    fn modes_and_table(&self, reduced_frequencies: &[f64]) -> (Vec<f64>, Vec<Mat<c64>>) {
        let (nc, ns) = self.mesh;
        let planform = Planform {
            root_chord: A,
            tip_chord: A,
            span: self.width,
            le_sweep: 0.0,
        };
        let mesh = Mesh::trapezoid(
            &planform,
            MeshSpec {
                chordwise: nc,
                spanwise: ns,
            },
        )
        .unwrap();
        let modes = PanelModes::new(
            &mesh,
            self.material(),
            &Thickness::Uniform(T),
            self.edges,
            self.modes,
        )
        .unwrap();
        // The integration panels are the elements: 2 × 2 Gauss points integrate the
        // bilinear × bilinear products exactly.
        let surface = LiftingSurface::trapezoid(A, A, self.width, 0.0, 0.0, nc, ns);
        let grid = IntegrationGrid::on_surface(&surface).unwrap();
        let shapes = modes.shapes_at(&grid.points).unwrap();
        let names: Vec<String> = (1..=self.modes).map(|i| format!("panel {i}")).collect();
        let piston = PistonTheory {
            mach_factor: MachFactor::Ackeret,
            ..PistonTheory::default()
        };
        let table = piston
            .compute_gaf(
                &grid,
                shapes.w.as_ref(),
                shapes.dw_dx.as_ref(),
                &[],
                &names,
                MACH,
                0.5 * A,
                reduced_frequencies,
            )
            .unwrap();
        // One-sided flow: half the lifting surface's pressure jump.
        let one_sided = table
            .matrices
            .iter()
            .map(|q| Mat::from_fn(q.nrows(), q.ncols(), |i, j| 0.5 * q[(i, j)]))
            .collect();
        (modes.eigenvalues().to_vec(), one_sided)
    }

    /// q = λ·βD/(2a³) \[Pa\].
    fn dynamic_pressure(&self, lambda: f64) -> f64 {
        lambda * beta() * self.rigidity() / (2.0 * A.powi(3))
    }

    /// λ_cr of frequency coalescence (aerodynamic damping neglected).
    fn coalescence_lambda(&self) -> f64 {
        let (omega_sq, table) = self.modes_and_table(&[0.0]);
        let a0 = table[0].clone();
        let n = omega_sq.len();
        let q_per_lambda = self.dynamic_pressure(1.0);
        first_coalescence(|lambda| {
            let q = q_per_lambda * lambda;
            Mat::from_fn(n, n, |i, j| {
                let k = if i == j { omega_sq[i] } else { 0.0 };
                k - q * a0[(i, j)].re
            })
        })
    }
}

fn beta() -> f64 {
    (MACH * MACH - 1.0).sqrt()
}

/// Lowest λ in (0, 5000) at which the real matrix `k(λ)` first has complex eigenvalues:
/// a scan in steps of 2, then bisection to 1e-6.
fn first_coalescence(k: impl Fn(f64) -> Mat<f64>) -> f64 {
    let complex = |lambda: f64| {
        let m = k(lambda);
        let ev = linalg::eigenvalues(m.as_ref(), "panel stiffness").unwrap();
        let scale = ev.iter().map(|e| e.norm()).fold(0.0, f64::max);
        ev.iter().any(|e| e.im.abs() > 1e-9 * scale)
    };
    let mut lo = 0.0;
    let mut hi = f64::NAN;
    for step in 1..=2500 {
        let lambda = 2.0 * f64::from(step);
        if complex(lambda) {
            hi = lambda;
            break;
        }
        lo = lambda;
    }
    assert!(hi.is_finite(), "no coalescence below λ = 5000");
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if complex(mid) { hi = mid } else { lo = mid }
    }
    0.5 * (lo + hi)
}

/// Galerkin on the exact simply supported modes sin(mπx/a)·sin(πy/b), m = 1..=count, in
/// units of D/a⁴ and a: stiffness ((mπ)² + (πa/b)²)²/2 (the mass is 1/2 per mode, which
/// divides out), aerodynamic coupling λ∫₀¹ sin(mπξ)·nπ cos(nπξ) dξ = λ·2mn/(m² − n²) for m + n
/// odd. `aspect` = a/b (0 for the two-dimensional panel).
fn galerkin_simply_supported(aspect: f64, count: usize) -> f64 {
    first_coalescence(|lambda| {
        Mat::from_fn(count, count, |i, j| {
            let (m, n) = ((i + 1) as f64, (j + 1) as f64);
            let stiffness = if i == j {
                ((m * PI).powi(2) + (PI * aspect).powi(2)).powi(2)
            } else {
                0.0
            };
            let aero = if (i + j) % 2 == 1 {
                2.0 * m * n / (m * m - n * n)
            } else {
                0.0
            };
            // Divided by the modal mass 1/2: K/m = 2·(stiffness/2), aero/m = 2·aero.
            stiffness + 2.0 * lambda * aero
        })
    })
}

/// The two-dimensional panel as a beam w⁗ + λw′ = ω²w on 0 ≤ ξ ≤ 1 (units D/a⁴ and a) by
/// Hermite-cubic beam finite elements (a second discretization, C¹, independent of the plate
/// elements): `elements` elements, both ends clamped (w = w′ = 0) or simply supported (w = 0).
fn hermite_beam_lambda(elements: usize, clamped: bool) -> f64 {
    let n = 2 * (elements + 1);
    let h = 1.0 / elements as f64;
    let zeros = || Mat::<f64>::zeros(n, n);
    let (mut k, mut a, mut m) = (zeros(), zeros(), zeros());
    // 4-point Gauss–Legendre: exact for the degree-6 mass integrand.
    let gauss = [
        (-0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
        (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
        (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
        (0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
    ];
    for e in 0..elements {
        for (xi, weight) in gauss {
            let s: f64 = 0.5 * (xi + 1.0);
            let shape = [
                1.0 - 3.0 * s * s + 2.0 * s.powi(3),
                h * (s - 2.0 * s * s + s.powi(3)),
                3.0 * s * s - 2.0 * s.powi(3),
                h * (s.powi(3) - s * s),
            ];
            let slope = [
                (6.0 * s * s - 6.0 * s) / h,
                1.0 - 4.0 * s + 3.0 * s * s,
                (6.0 * s - 6.0 * s * s) / h,
                3.0 * s * s - 2.0 * s,
            ];
            let curvature = [
                (12.0 * s - 6.0) / (h * h),
                (6.0 * s - 4.0) / h,
                (6.0 - 12.0 * s) / (h * h),
                (6.0 * s - 2.0) / h,
            ];
            let dx = 0.5 * weight * h;
            for i in 0..4 {
                for j in 0..4 {
                    let (r, c) = (2 * e + i, 2 * e + j);
                    k[(r, c)] += curvature[i] * curvature[j] * dx;
                    a[(r, c)] += shape[i] * slope[j] * dx;
                    m[(r, c)] += shape[i] * shape[j] * dx;
                }
            }
        }
    }
    let fixed: Vec<usize> = if clamped {
        vec![0, 1, n - 2, n - 1]
    } else {
        vec![0, n - 2]
    };
    let free: Vec<usize> = (0..n).filter(|i| !fixed.contains(i)).collect();
    let nf = free.len();
    let pick = |x: &Mat<f64>| Mat::from_fn(nf, nf, |i, j| x[(free[i], free[j])]);
    let (k, a, m) = (pick(&k), pick(&a), pick(&m));
    let m_inv_k = linalg::solve(m.as_ref(), k.as_ref(), "beam mass").unwrap();
    let m_inv_a = linalg::solve(m.as_ref(), a.as_ref(), "beam mass").unwrap();
    first_coalescence(|lambda| {
        Mat::from_fn(nf, nf, |i, j| m_inv_k[(i, j)] + lambda * m_inv_a[(i, j)])
    })
}

fn error(value: f64, published: f64) -> f64 {
    value / published - 1.0
}

/// The independent solutions (Galerkin on the exact modes, Hermite beam elements) reproduce
/// the published values (checks λ's definition and the one-sided, damping-free reading of
/// the sources), and the modal basis must be converged.
#[test]
fn galerkin_reference_reproduces_the_published_values() {
    let two_d = galerkin_simply_supported(0.0, 12);
    let square = galerkin_simply_supported(1.0, 12);
    let two_d_two_modes = galerkin_simply_supported(0.0, 2);
    let (beam_ss, beam_clamped) = (
        hermite_beam_lambda(40, false),
        hermite_beam_lambda(40, true),
    );
    eprintln!(
        "Galerkin: 2-D {two_d:.2} (2 modes {two_d_two_modes:.2}), square {square:.2}; \
         Hermite beam: simply supported {beam_ss:.2}, clamped {beam_clamped:.2}"
    );
    assert!(error(two_d, PUBLISHED_2D_SIMPLY_SUPPORTED).abs() < 5e-4);
    assert!(error(square, PUBLISHED_SQUARE_SIMPLY_SUPPORTED).abs() < 5e-4);
    assert!(error(beam_ss, PUBLISHED_2D_SIMPLY_SUPPORTED).abs() < 5e-4);
    assert!(error(beam_clamped, PUBLISHED_2D_CLAMPED).abs() < 5e-4);
    // Two modes are far from converged (≈ 274): the modal basis matters.
    assert!(two_d_two_modes < 0.85 * two_d);
}

/// Mesh convergence of a case: the coarse and fine λ_cr, the fine within 5 % of the published
/// value and closer to it than the coarse one. The bilinear elements converge at O(h²) (their
/// frequencies from above), so Richardson's extrapolation of the two meshes (refined r times:
/// (r²λ_fine − λ_coarse)/(r² − 1)) removes the leading error: it must be within 1 %.
fn check_convergence(name: &str, coarse: &Panel, fine: &Panel, published: f64) {
    let (lc, lf) = (coarse.coalescence_lambda(), fine.coalescence_lambda());
    let (ec, ef) = (error(lc, published), error(lf, published));
    let r2 = (fine.mesh.0 as f64 / coarse.mesh.0 as f64).powi(2);
    let extrapolated = (r2 * lf - lc) / (r2 - 1.0);
    let ex = error(extrapolated, published);
    eprintln!(
        "{name}: mesh {:?} λ_cr = {lc:.2} ({:+.2} %), mesh {:?} λ_cr = {lf:.2} ({:+.2} %), \
         extrapolated {extrapolated:.2} ({:+.2} %), published {published}",
        coarse.mesh,
        100.0 * ec,
        fine.mesh,
        100.0 * ef,
        100.0 * ex
    );
    assert!(ef.abs() < 0.05, "{name}: {lf} vs {published}");
    assert!(ef.abs() < ec.abs(), "{name}: no convergence ({lc} → {lf})");
    assert!(ex.abs() < 0.01, "{name}: extrapolated {extrapolated}");
}

#[test]
fn two_dimensional_simply_supported_panel() {
    check_convergence(
        "2-D simply supported",
        &Panel::strip(EdgeSupport::SimplySupported, 8),
        &Panel::strip(EdgeSupport::SimplySupported, 24),
        PUBLISHED_2D_SIMPLY_SUPPORTED,
    );
}

#[test]
fn two_dimensional_clamped_panel() {
    check_convergence(
        "2-D clamped",
        &Panel::strip(EdgeSupport::Clamped, 8),
        &Panel::strip(EdgeSupport::Clamped, 24),
        PUBLISHED_2D_CLAMPED,
    );
}

#[test]
fn square_simply_supported_plate() {
    check_convergence(
        "square simply supported",
        &Panel::square(8),
        &Panel::square(16),
        PUBLISHED_SQUARE_SIMPLY_SUPPORTED,
    );
}

/// Flutter dynamic pressure with the aerodynamic damping kept, by asefin's p-k on the panel's
/// table and by the exact eigenvalues of the first-order system
/// [ζ̇; ζ̈] = [0, I; −Ω² + qA₀, q(b/U)A₁][ζ; ζ̇] (the table Q = A₀ + ikA₁ is linear in ik, so
/// ik ↦ s·b/U is exact), both as λ = 2q_f a³/(βD), at air density `density`.
fn damped_lambda(panel: &Panel, density: f64) -> (f64, f64) {
    let ks: Vec<f64> = (0..=10).map(|i| 0.05 * f64::from(i)).collect();
    let (omega_sq, table) = panel.modes_and_table(&ks);
    let n = omega_sq.len();
    let b = 0.5 * A;
    let a0 = Mat::from_fn(n, n, |i, j| table[0][(i, j)].re);
    let a1 = Mat::from_fn(n, n, |i, j| table[1][(i, j)].im / ks[1]);
    let stiffness = Mat::from_fn(n, n, |i, j| if i == j { omega_sq[i] } else { 0.0 });
    let identity = Mat::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 });
    let to_lambda = |u: f64| 0.5 * density * u * u / panel.dynamic_pressure(1.0);
    // Exact: the largest growth rate of the first-order system at speed U.
    let growth = |u: f64| {
        let q = 0.5 * density * u * u;
        let system = Mat::from_fn(2 * n, 2 * n, |r, c| match (r < n, c < n) {
            (true, true) => 0.0,
            (true, false) => identity[(r, c - n)],
            (false, true) => -stiffness[(r - n, c)] + q * a0[(r - n, c)],
            (false, false) => q * b / u * a1[(r - n, c - n)],
        });
        linalg::eigenvalues(system.as_ref(), "panel system")
            .unwrap()
            .iter()
            .map(|e| e.re)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let u_coalescence = (2.0 * panel.dynamic_pressure(panel.coalescence_lambda()) / density).sqrt();
    let (mut lo, mut hi) = (0.5 * u_coalescence, f64::NAN);
    for i in 1..=200 {
        let u = u_coalescence * (0.5 + 0.01 * f64::from(i));
        if growth(u) > 0.0 {
            hi = u;
            break;
        }
        lo = u;
    }
    assert!(
        hi.is_finite(),
        "no flutter below 2.5 × the coalescence speed"
    );
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if growth(mid) > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    let exact = to_lambda(0.5 * (lo + hi));
    let problem = PkProblem {
        mass: identity.clone(),
        damping: Mat::zeros(n, n),
        stiffness: stiffness.clone(),
        semichord: b,
        gaf: GafInterpolant::new(&ks, &table).unwrap(),
        labels: ModeLabels::from_structure(identity.as_ref(), stiffness.as_ref(), &[]).unwrap(),
    };
    let velocities: Vec<f64> = (0..=80)
        .map(|i| u_coalescence * (0.6 + 0.01 * f64::from(i)))
        .collect();
    let schedule = FlightSchedule::Fixed {
        density,
        mach: MACH,
    };
    let result = pk_flutter(&problem, &schedule, &velocities, &PkOptions::default()).unwrap();
    let flutter = result.report.first_flutter().unwrap();
    (to_lambda(flutter.velocity), exact)
}

/// With the aerodynamic damping the flutter λ of a light panel lies just above the coalescence
/// value and tends to it as the mass ratio ρa/(ρ_m t) falls (Dowell 1975); asefin's p-k
/// agrees with the exact first-order eigenvalues to 0.1 %.
#[test]
fn aerodynamic_damping_raises_lambda_towards_coalescence() {
    let panel = Panel::strip(EdgeSupport::SimplySupported, 24);
    let coalescence = panel.coalescence_lambda();
    let mut previous = f64::INFINITY;
    for density in [0.1, 0.01] {
        let (pk, exact) = damped_lambda(&panel, density);
        let mass_ratio = density * A / (RHO_PLATE * T);
        eprintln!(
            "ρa/(ρ_m t) = {mass_ratio:.4}: λ_f p-k {pk:.2}, exact {exact:.2} ({:+.1e}), coalescence {coalescence:.2}",
            pk / exact - 1.0
        );
        // Measured −9.0e-7 and −1.9e-8: the bound is p-k's crossing search's precision
        // (1e-3 m/s in U, doubled in λ ∝ U²) with a margin, not the measured error.
        assert!((pk / exact - 1.0).abs() < 1e-5, "p-k {pk} vs exact {exact}");
        assert!(exact > coalescence && exact < previous, "{exact}");
        previous = exact;
    }
    assert!(previous < 1.05 * coalescence, "{previous}");
}

//! The two-dimensional typical section of the literature in piston theory, built as an asefin
//! model and run through the normal pipeline (rigid-plate modal model, piston-theory GAF on
//! the modes, p-k and the state space on the lag-free Roger fit).
//!
//! **The section.** Semichord b, elastic axis at a·b aft of mid-chord, centre of gravity x_α·b
//! aft of the elastic axis, radius of gyration r_α·b about the elastic axis, mass per span m
//! with the mass ratio μ = m/(πρb²) (ρ the air density of `[flight]`; the plate's own mass is
//! made negligible, 1e-6 of m, so μ counts the point mass only), uncoupled frequencies
//! ω_h = √(K_h/m) and ω_α = √(K_α/I_α), flutter speed index U_F/(b·ω_α). Piston theory is
//! local (no spanwise interaction), so a rectangular rigid plate of span s on plunge and pitch
//! springs is exactly this section times s: the model is a plate of chord 2b with the hinge
//! (`[fin] hinge_x`) on the elastic axis, one point mass m·s at the centre of gravity carrying
//! the rotary inertia m·s·b²(r_α² − x_α²) (`iyy`), `[shaft] translational_stiffness` K_h·s
//! and `torsional_stiffness` K_α·s. The Mach number of the table is fixed while the flutter
//! search varies U at the density of `[flight]` (unmatched: the index is the speed at that
//! Mach number and mass ratio, as in the non-dimensional typical-section literature).
//!
//! **The independent solution** (written here, not through asefin-aero): Ashley & Zartarian's
//! (1956) third-order piston formula p − p∞ = ρ∞a∞²[Ms + (γ+1)/4·M²s² + (γ+1)/12·M³s³] on
//! each surface of a symmetric double wedge (surface slopes ±τ fore, ∓τ aft), linearized in the
//! motion, gives the lift and the moment about the elastic axis in closed form from the three
//! chordwise integrals G_n = ∫ g(x)(x − x_ea)ⁿ dx of the thickness factor
//! g = 1 + c₂Mh′ + c₃M²h′² (piecewise constant on the two halves); the 4 × 4 first-order system
//! of the section (h positive down, α nose-up, the sign convention of the typical-section
//! literature) is then an eigenvalue problem, bisected on the largest real part.
//!
//! **The thickness effect.** The second-order term moves the aerodynamic centre forward by
//! (γ+1)Mτ/8 of the chord, the third-order term raises the lift (and the aerodynamic damping)
//! by (γ+1)M²τ²/4 (module docs of the piston-theory module, Ashley & Zartarian 1956); these are
//! checked on the pipeline's GAF table transformed to plunge and pitch. The flutter speeds of
//! τ = 0, 0.03, 0.06, 0.10 at orders 1, 2, 3 form the table of docs/validation.md.
#![allow(clippy::unwrap_used)]

use asefin::Pipeline;
use asefin::model::ModelFile;
use asefin_analysis::FlutterMethod;
use asefin_core::{Mat, c64};

/// Semichord b \[m\].
const B: f64 = 0.5;
/// Span s of the plate \[m\] (the section is per unit span; s only scales).
const SPAN: f64 = 1.0;
/// Elastic axis a (semichords aft of mid-chord).
const A: f64 = -0.2;
/// Static unbalance x_α (semichords, centre of gravity aft of the elastic axis).
const X_ALPHA: f64 = 0.2;
/// Radius of gyration about the elastic axis squared, r_α² (semichords²).
const R_ALPHA_SQ: f64 = 0.25;
/// Frequency ratio ω_h/ω_α.
const FREQUENCY_RATIO: f64 = 0.5;
/// Mass ratio μ = m/(πρb²).
const MASS_RATIO: f64 = 50.0;
/// Uncoupled pitch frequency ω_α \[rad/s\].
const OMEGA_ALPHA: f64 = 60.0;
/// Sea-level density of `[flight] altitude = 0` [kg/m³].
const RHO: f64 = 1.225;
/// Ratio of specific heats of air.
const GAMMA: f64 = 1.4;
/// Mach number of the piston-theory tables.
const MACH: f64 = 3.0;

/// Mass per span m [kg/m].
fn mass_per_span() -> f64 {
    MASS_RATIO * std::f64::consts::PI * RHO * B * B
}

/// The asefin model of the section at `order` with a double wedge of thickness ratio `tau`
/// (0: a flat plate, no profile) at Mach `mach`.
fn section_model(order: u8, tau: f64, mach: f64) -> Pipeline {
    let m = mass_per_span();
    let chord = 2.0 * B;
    let hinge_x = B * (1.0 + A);
    let x_cg = hinge_x + X_ALPHA * B;
    // Chordwise grids every chord/4: grid 3 (root, i = 2) is at mid-chord = x_cg here.
    assert!(
        (x_cg - 0.5 * chord).abs() < 1e-12,
        "the point mass sits on grid 3"
    );
    let i_alpha = m * R_ALPHA_SQ * B * B;
    let k_h = m * (FREQUENCY_RATIO * OMEGA_ALPHA).powi(2);
    let k_alpha = i_alpha * OMEGA_ALPHA * OMEGA_ALPHA;
    let iyy = m * SPAN * B * B * (R_ALPHA_SQ - X_ALPHA * X_ALPHA);
    let thickness = if tau > 0.0 {
        format!(
            "profile = {{ kind = \"double-wedge\", thickness_ratio_root = {tau}, thickness_ratio_tip = {tau} }}\n"
        )
    } else {
        "thickness = 0.01\n".to_string()
    };
    let ks: Vec<String> = (0..=20)
        .map(|i| format!("{:.3}", 0.02 * f64::from(i)))
        .collect();
    let text = format!(
        "[fin]\nroot_chord = {chord}\ntip_chord = {chord}\nspan = {SPAN}\nle_sweep_deg = 0.0\n{thickness}hinge_x = {hinge_x}\n\
         [material]\nyoungs_modulus = 70.0e9\npoisson = 0.3\ndensity = 1.0e-3\nrigid = true\n\
         [shaft]\ntorsional_stiffness = {}\ntranslational_stiffness = {}\ninertia = 1.0e-9\n\
         [mesh]\nchordwise = 4\nspanwise = 2\n\
         [[point_masses]]\ngrid = 3\nmass = {}\niyy = {iyy}\n\
         [modes]\ncount = 2\ndamping_ratio = 0.0\n\
         [aero]\nmethod = \"piston-theory\"\nmach_factor = \"classical\"\nmach = {mach}\norder = {order}\nchordwise_panels = 4\nspanwise_panels = 2\nreference_semichord = {B}\nreduced_frequencies = [{}]\n\
         [flight]\naltitude = 0.0\nvelocity = 100.0\n",
        k_alpha * SPAN,
        k_h * SPAN,
        m * SPAN,
        ks.join(", ")
    );
    Pipeline::new(ModelFile::from_toml_str(&text, "typical-section.toml").unwrap())
}

/// G₀, G₁, G₂ = ∫ g (x − x_ea)ⁿ dx over the chord of the double wedge at `order`, thickness
/// ratio `tau`, Mach `mach` [m^(n+1)]: g is constant on each half (surface slope +τ fore, −τ
/// aft), so each integral is a sum of two polynomial integrals.
fn chord_moments(order: u8, tau: f64, mach: f64) -> [f64; 3] {
    let gp1 = GAMMA + 1.0;
    let c2 = if order >= 2 { 0.5 * gp1 } else { 0.0 };
    let c3 = if order >= 3 { 0.25 * gp1 } else { 0.0 };
    let g = |slope: f64| 1.0 + c2 * mach * slope + c3 * (mach * slope).powi(2);
    // x measured from the elastic axis: leading edge −b(1 + a), mid-chord −ab, trailing edge b(1 − a).
    let (le, mid, te) = (-B * (1.0 + A), -A * B, B * (1.0 - A));
    let piece =
        |g: f64, x0: f64, x1: f64, n: i32| g * (x1.powi(n + 1) - x0.powi(n + 1)) / f64::from(n + 1);
    [0, 1, 2].map(|n| piece(g(tau), le, mid, n) + piece(g(-tau), mid, te, n))
}

/// Largest real part [1/s] and its frequency \[Hz\] of the section at speed `u`:
/// m ḧ + S_α α̈ + K_h h = −L, S_α ḧ + I_α α̈ + K_α α = M_ea, with the piston-theory lift
/// (up) L = (4q/M)[G₀(α + ḣ/U) + G₁ α̇/U] and nose-up moment M_ea = −(4q/M)[G₁(α + ḣ/U) + G₂ α̇/U]
/// (surface z = −h − (x − x_ea)α, downwash ḣ + (x − x_ea)α̇ + Uα).
fn growth(order: u8, tau: f64, mach: f64, u: f64) -> (f64, f64) {
    let m = mass_per_span();
    let s_alpha = m * X_ALPHA * B;
    let i_alpha = m * R_ALPHA_SQ * B * B;
    let k = [
        m * (FREQUENCY_RATIO * OMEGA_ALPHA).powi(2),
        i_alpha * OMEGA_ALPHA * OMEGA_ALPHA,
    ];
    let [g0, g1, g2] = chord_moments(order, tau, mach);
    let f = 4.0 * 0.5 * RHO * u * u / mach;
    // Generalized forces F = −Ka x − Ca ẋ in x = (h, α): row h is −L, row α is M_ea.
    let stiffness = [[k[0], f * g0], [0.0, k[1] + f * g1]];
    let damping = [[f * g0 / u, f * g1 / u], [f * g1 / u, f * g2 / u]];
    let mass = [[m, s_alpha], [s_alpha, i_alpha]];
    let det = mass[0][0] * mass[1][1] - mass[0][1] * mass[1][0];
    let inv = [
        [mass[1][1] / det, -mass[0][1] / det],
        [-mass[1][0] / det, mass[0][0] / det],
    ];
    let a = Mat::from_fn(4, 4, |r, c| {
        if r < 2 {
            if c == r + 2 { 1.0 } else { 0.0 }
        } else {
            (0..2)
                .map(|j| {
                    let rhs = if c < 2 {
                        -stiffness[j][c]
                    } else {
                        -damping[j][c - 2]
                    };
                    inv[r - 2][j] * rhs
                })
                .sum()
        }
    });
    let roots = asefin_core::linalg::eigenvalues(a.as_ref(), "typical section").unwrap();
    let worst = roots.iter().max_by(|x, y| x.re.total_cmp(&y.re)).unwrap();
    (worst.re, worst.im.abs() / (2.0 * std::f64::consts::PI))
}

/// The independent flutter speed \[m/s\] and frequency \[Hz\]: bracketing by 10 % steps from
/// 50 m/s, then bisection on the sign of the largest real part.
fn independent_flutter(order: u8, tau: f64, mach: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (50.0, 50.0);
    assert!(growth(order, tau, mach, lo).0 < 0.0, "stable at 50 m/s");
    while growth(order, tau, mach, hi).0 < 0.0 {
        lo = hi;
        hi *= 1.1;
        assert!(hi < 20_000.0, "no flutter below 20 km/s");
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if growth(order, tau, mach, mid).0 < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    (hi, growth(order, tau, mach, hi).1)
}

/// asefin's first flutter speed \[m/s\] and frequency \[Hz\] by `method`, on a 41-point grid
/// ±30 % around `guess`.
fn asefin_flutter(pipeline: &Pipeline, method: FlutterMethod, guess: f64) -> (f64, f64) {
    let grid = asefin::analyses::VelocityGrid {
        start: 0.7 * guess,
        stop: 1.3 * guess,
        count: 41,
    };
    let result = asefin::analyses::flutter(pipeline, method, &grid).unwrap();
    let first = result.report.first_flutter().expect("flutter found");
    (first.velocity, first.frequency_hz)
}

/// The pipeline's GAF table in plunge (w up, [m]) and pitch (nose-up about the hinge, [rad])
/// at table index `ik`: the rigid plate's elastic modes are w_j = h_j − (x − x_h)θ_j, so
/// Q_modes = Tᵀ Q_phys T with T = [[h₁, h₂], [θ₁, θ₂]] and Q_phys = T⁻ᵀ Q_modes T⁻¹.
fn physical_gaf(pipeline: &Pipeline, ik: usize) -> [[c64; 2]; 2] {
    let modal = pipeline.modal().unwrap();
    let hinge_x = B * (1.0 + A);
    let shapes = modal.shapes_at(&[[hinge_x, 0.5 * SPAN]]).unwrap();
    // Modes 1 and 2 are the elastic modes (mode 0 is the hinge mode).
    let t = [
        [shapes.w[(0, 1)], shapes.w[(0, 2)]],
        [-shapes.dw_dx[(0, 1)], -shapes.dw_dx[(0, 2)]],
    ];
    let det = t[0][0] * t[1][1] - t[0][1] * t[1][0];
    let ti = [
        [t[1][1] / det, -t[0][1] / det],
        [-t[1][0] / det, t[0][0] / det],
    ];
    let q = &pipeline.gaf().unwrap().matrices[ik];
    let mut out = [[c64::new(0.0, 0.0); 2]; 2];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            for i in 0..2 {
                for j in 0..2 {
                    *v += q[(1 + i, 1 + j)] * (ti[i][r] * ti[j][c]);
                }
            }
        }
    }
    out
}

/// Aerodynamic centre shift (order 2) and lift gain (order 3) of the double wedge, read from
/// the pipeline's GAF table, against the closed forms (γ+1)Mτ/8 of the chord and
/// (γ+1)M²τ²/4; and the first-order flat-plate values (centre of pressure at mid-chord, lift
/// slope 4/M per unit area, plunge damping −(4/(Mb))·area per unit k).
#[test]
fn double_wedge_gaf_matches_the_closed_forms() {
    let chord = 2.0 * B;
    let hinge_x = B * (1.0 + A);
    let area = chord * SPAN;
    let gp1 = GAMMA + 1.0;
    for tau in [0.03, 0.06, 0.10] {
        let q = |order| {
            let p = section_model(order, tau, MACH);
            let k = p.gaf().unwrap().reduced_frequencies[5];
            (physical_gaf(&p, 0), physical_gaf(&p, 5), k)
        };
        let (q1, q1k, k) = q(1);
        let (q2, q2k, _) = q(2);
        let (q3, q3k, _) = q(3);
        // Q_hθ = lift per q of a unit nose-up pitch; Q_θθ = −(x_cp − x_h)·Q_hθ.
        let x_cp = |q: &[[c64; 2]; 2]| hinge_x - q[1][1].re / q[0][1].re;
        let tol = 1e-9;
        assert!((q1[0][1].re - 4.0 / MACH * area).abs() < tol * area);
        assert!((x_cp(&q1) - 0.5 * chord).abs() < tol);
        let shift = x_cp(&q1) - x_cp(&q2);
        let expected_shift = gp1 * MACH * tau / 8.0 * chord;
        assert!(
            (shift - expected_shift).abs() < tol,
            "τ = {tau}: centre of pressure forward by {shift} m, closed form {expected_shift} m"
        );
        assert!((q2[0][1].re / q1[0][1].re - 1.0).abs() < tol);
        let gain = q3[0][1].re / q1[0][1].re - 1.0;
        let expected_gain = gp1 * MACH * MACH * tau * tau / 4.0;
        assert!(
            (gain - expected_gain).abs() < tol,
            "τ = {tau}: lift gain {gain}, closed form {expected_gain}"
        );
        // Plunge damping: Im Q_hh = −k·(4/(M b))·∫g dA; order 2 leaves ∫g unchanged.
        let damping = |q: &[[c64; 2]; 2]| q[0][0].im / k;
        assert!((damping(&q1k) + 4.0 / (MACH * B) * area).abs() < tol * area);
        assert!((damping(&q2k) / damping(&q1k) - 1.0).abs() < tol);
        assert!((damping(&q3k) / damping(&q1k) - 1.0 - expected_gain).abs() < tol);
        eprintln!(
            "τ = {tau}: x_cp {:.5} / {:.5} / {:.5} m (orders 1/2/3), shift {shift:.5} m = {:.4} c, lift gain (order 3) {gain:.5}",
            x_cp(&q1),
            x_cp(&q2),
            x_cp(&q3),
            shift / chord
        );
    }
}

/// Flutter of the section at τ = 0, 0.03, 0.06, 0.10 × orders 1, 2, 3 through the pipeline
/// (p-k; the state space at the thickest order-3 case) against the independent closed-form
/// section, within 1e-5 (the crossing search's precision; measured 5.4e-7); and the trend: thickness lowers the flutter speed at orders 2
/// and 3, more with τ, order 3 below order 2.
#[test]
fn thickness_effect_on_flutter_matches_the_independent_section() {
    let mut table: Vec<(f64, [f64; 3])> = Vec::new();
    for tau in [0.0, 0.03, 0.06, 0.10] {
        let mut row = [0.0; 3];
        for order in 1..=3u8 {
            let (u_ref, f_ref) = independent_flutter(order, tau, MACH);
            let pipeline = section_model(order, tau, MACH);
            let mut methods = vec![FlutterMethod::Pk];
            if order == 3 && tau == 0.10 {
                methods.push(FlutterMethod::StateSpace);
            }
            for method in methods {
                let (u, f) = asefin_flutter(&pipeline, method, u_ref);
                let (du, df) = ((u - u_ref) / u_ref, (f - f_ref) / f_ref);
                eprintln!(
                    "τ = {tau:.2}, order {order}, {method:?}: U_F {u:.3} m/s (index {:.4}), f {f:.4} Hz; independent {u_ref:.3} m/s, {f_ref:.4} Hz ({du:+.2e}, {df:+.2e})",
                    u / (B * OMEGA_ALPHA)
                );
                // Measured at most 5.4e-7; the grid is centred on the section's speed, so the
                // bound is the crossing search's precision (1e-3 m/s, 3–5e-6 of U_F) × 2.
                assert!(
                    du.abs() < 1e-5 && df.abs() < 1e-5,
                    "τ = {tau}, order {order}, {method:?}: U_F {u} vs {u_ref} m/s, f {f} vs {f_ref} Hz"
                );
            }
            row[usize::from(order - 1)] = u_ref;
        }
        table.push((tau, row));
    }
    // The trend: at τ = 0 the orders agree; with thickness orders 2 and 3 flutter earlier, the
    // more so the thicker the section, order 3 (its extra lift) slightly below order 2; order
    // 1 does not see the thickness at all.
    let (_, flat) = table[0];
    assert!(flat.iter().all(|u| (u / flat[0] - 1.0).abs() < 1e-9));
    for pair in table.windows(2) {
        let ((_, thin), (_, thick)) = (pair[0], pair[1]);
        assert!((thick[0] / thin[0] - 1.0).abs() < 1e-9, "order 1 ignores τ");
        assert!(
            thick[1] < thin[1] && thick[2] < thin[2],
            "{thin:?} → {thick:?}"
        );
        assert!(thick[2] < thick[1] && thick[1] < thick[0], "{thick:?}");
    }
    for (tau, [u1, u2, u3]) in &table {
        eprintln!(
            "| {tau:.2} | {u1:.1} ({:.3}) | {u2:.1} ({:.3}, {:+.1} %) | {u3:.1} ({:.3}, {:+.1} %) |",
            u1 / (B * OMEGA_ALPHA),
            u2 / (B * OMEGA_ALPHA),
            100.0 * (u2 / u1 - 1.0),
            u3 / (B * OMEGA_ALPHA),
            100.0 * (u3 / u1 - 1.0)
        );
    }
}

/// Ashley & Zartarian (1956): the influence of thickness grows with the Mach number. The
/// order-3 flutter speed of the τ = 0.06 double wedge relative to the flat plate's at
/// M = 2, 3, 5, through the pipeline's p-k (against the independent section, 1e-5).
#[test]
fn thickness_effect_grows_with_mach() {
    let tau = 0.06;
    let mut drops = Vec::new();
    for mach in [2.0, 3.0, 5.0] {
        let mut speeds = [0.0; 2];
        for (slot, order) in [(0, 1u8), (1, 3)] {
            let (u_ref, _) = independent_flutter(order, tau, mach);
            let (u, _) = asefin_flutter(&section_model(order, tau, mach), FlutterMethod::Pk, u_ref);
            // Measured to round-off (0 and 1.1e-16) on a grid centred on the section's speed:
            // the bound is the crossing search's precision (1e-3 m/s) × 2.
            assert!(
                (u / u_ref - 1.0).abs() < 1e-5,
                "M = {mach}, order {order}: {u} vs {u_ref}"
            );
            speeds[slot] = u;
        }
        let drop = 1.0 - speeds[1] / speeds[0];
        eprintln!(
            "M = {mach}: U_F order 1 {:.1} m/s, order 3 {:.1} m/s, thickness lowers it by {:.1} %",
            speeds[0],
            speeds[1],
            100.0 * drop
        );
        drops.push(drop);
    }
    assert!(drops.windows(2).all(|d| d[1] > d[0]), "{drops:?}");
}

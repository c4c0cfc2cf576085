//! Validation on the Hodges & Pierce typical section with Theodorsen aerodynamics
//! (Hodges & Pierce, *Introduction to Structural Dynamics and Aeroelasticity*, 2nd ed., 2011,
//! §5.5: a = −1/5, e = −1/10, μ = 20, r² = 6/25, σ = 2/5; flutter U/(bω_θ) ≈ 2.18).
//!
//! The GAF table Q(k) for ζ = [h/b, θ] (see `support`) goes to the p-k method directly and, via
//! a Roger RFA, to a state-space root locus. The independent truth besides the published
//! speed is the exact flutter determinant (k-method at g = 0 with exact Theodorsen C(k)).
#![allow(clippy::unwrap_used)]

use crate::support;

use asefin_analysis::{
    FlightCondition, FlutterAnalysis, FlutterCrossing, FlutterReport, GafInterpolant, ModeLabels,
    PkOptions, PkProblem, StateSpaceFlutterOptions, fin_state_space_flutter, pk_flutter,
    state_space_flutter,
};
use asefin_core::Mat;
use support::{
    TypicalSection, bessel, exact_flutter, karpel_matrix, pk_problem, roger_fit, roger_model,
    table_k,
};

const PUBLISHED_FLUTTER_SPEED: f64 = 2.18;

/// Source: Abramowitz & Stegun Table 9.1: J0(1) = 0.7651976866, J1(1) = 0.4400505857,
/// Y0(1) = 0.0882569642, Y1(1) = −0.7812128213; J0(5) = −0.1775967713, Y1(5) = 0.1478631434.
#[test]
fn bessel_functions_match_tables() {
    let [j0, j1, y0, y1] = bessel(1.0);
    for (v, e) in [
        (j0, 0.765_197_686_6),
        (j1, 0.440_050_585_7),
        (y0, 0.088_256_964_2),
        (y1, -0.781_212_821_3),
    ] {
        assert!((v - e).abs() < 1e-9, "{v} vs {e}");
    }
    let [j0, _, _, y1] = bessel(5.0);
    assert!((j0 + 0.177_596_771_3).abs() < 1e-9);
    assert!((y1 - 0.147_863_143_4).abs() < 1e-9);
}

/// The same problem built directly from Q(k) (no GAF import), for the own-assembly test.
fn direct_pk_problem(s: &TypicalSection) -> PkProblem {
    let k = table_k();
    let q: Vec<_> = k.iter().map(|&x| s.gaf(x)).collect();
    PkProblem {
        mass: s.mass(),
        damping: Mat::zeros(2, 2),
        stiffness: s.stiffness(),
        semichord: s.b,
        gaf: GafInterpolant::new(&k, &q).unwrap(),
        labels: ModeLabels::from_structure(
            s.mass().as_ref(),
            s.stiffness().as_ref(),
            &["plunge", "pitch"],
        )
        .unwrap(),
    }
}

fn velocity_grid(s: &TypicalSection) -> Vec<f64> {
    // U/(bω_θ) from 0.2 to 3.0.
    (1..=56)
        .map(|i| 0.05 * i as f64 * s.b * s.omega_theta)
        .map(|u| u + 0.1 * s.b * s.omega_theta)
        .collect()
}

/// The p-k analysis of `problem` on the section's schedule and [`velocity_grid`].
fn pk(s: &TypicalSection, problem: &PkProblem) -> FlutterAnalysis {
    pk_flutter(
        problem,
        &s.fixed_schedule(),
        &velocity_grid(s),
        &PkOptions::default(),
    )
    .unwrap()
}

/// Asserts the first flutter point `f` of the method `label` against the published
/// U/(bω_θ) within 0.4 % and the exact flutter determinant within `speed_tol` in speed and
/// `frequency_tol` in frequency (relative).
fn assert_published_and_exact(
    s: &TypicalSection,
    f: &FlutterCrossing,
    label: &str,
    speed_tol: f64,
    frequency_tol: f64,
) {
    let (u_exact, w_exact) = exact_flutter(s);
    let v = s.reduced_velocity(f.velocity);
    let w = f.frequency_hz * 2.0 * std::f64::consts::PI;
    eprintln!(
        "{label}: U/(b w_theta) = {v:.5}, w/w_theta = {:.5}, mode {}",
        w / s.omega_theta,
        f.mode
    );
    eprintln!(
        "{label} against the exact determinant: U {:.2e}, ω {:.2e}",
        f.velocity / u_exact - 1.0,
        w / w_exact - 1.0
    );
    assert!((v / PUBLISHED_FLUTTER_SPEED - 1.0).abs() < 0.004, "{v}");
    assert!(
        (f.velocity / u_exact - 1.0).abs() < speed_tol,
        "{} vs {u_exact}",
        f.velocity
    );
    assert!(
        (w / w_exact - 1.0).abs() < frequency_tol,
        "{w} vs {w_exact}"
    );
}

/// Asserts the first static divergence of `report` at the analytic U_D/(bω_θ) = √8 (within
/// 0.01 m/s) and returns it.
fn assert_divergence_at_sqrt_8<'r>(
    s: &TypicalSection,
    report: &'r FlutterReport,
) -> &'r FlutterCrossing {
    let d = report.first_divergence().unwrap();
    assert!(
        (d.velocity - 8f64.sqrt() * s.b * s.omega_theta).abs() < 0.01,
        "{}",
        d.velocity
    );
    d
}

/// Source: the k-method at g = 0 with exact C(k) is the flutter determinant itself; it must
/// agree with the published U/(bω_θ) ≈ 2.18 (Hodges & Pierce): measured +0.18 %, asserted within
/// 0.4 % (the published value has three digits, ±0.23 %).
#[test]
fn exact_flutter_determinant_matches_published_speed() {
    let s = TypicalSection::hodges_pierce();
    let (u, w) = exact_flutter(&s);
    let v = s.reduced_velocity(u);
    eprintln!(
        "exact: U/(b w_theta) = {v:.5}, w/w_theta = {:.5}",
        w / s.omega_theta
    );
    assert!((v / PUBLISHED_FLUTTER_SPEED - 1.0).abs() < 0.004, "{v}");
}

/// Source: Hodges & Pierce §5.5 (U/(bω_θ) ≈ 2.18) and the exact flutter determinant for the
/// frequency; p-k on the tabulated Q(k) must match the published speed within 0.4 % (its three
/// digits) and the exact determinant within 1e-5 (measured 4.1e-7 in speed, 2.8e-7 in
/// frequency; the bound is the crossing search's precision, not the spline's error).
#[test]
fn pk_flutter_speed_and_frequency() {
    let s = TypicalSection::hodges_pierce();
    let result = pk(&s, &pk_problem(&s));
    let f = result.report.first_flutter().unwrap();
    assert_published_and_exact(&s, f, "p-k", 1e-5, 1e-5);
    assert!((f.dynamic_pressure - 0.5 * s.rho * f.velocity * f.velocity).abs() < 1e-9);
    // Static divergence, analytic: det(K − q Q_R(0)) = 0 ⇒ U_D/(bω_θ) = √(μ r² / (1 + 2a)) = √8.
    let d = assert_divergence_at_sqrt_8(&s, &result.report);
    // The null vector of K − q Q_R(0) is h/b = −5θ (lift-induced plunge): best correlated
    // with the plunge mode.
    assert_eq!(d.mode, "plunge");
}

fn lags() -> Vec<f64> {
    vec![0.05, 0.2, 0.5, 1.0]
}

/// Source: same references; the Roger RFA of the imported table (asefin-rfa) and the hinge-held
/// Karpel state space (asefin-statespace) give a root locus whose flutter point matches the
/// published speed within 0.4 % (three digits) and the exact determinant within 0.15 % in speed
/// and frequency (measured −0.065 %, −0.054 %: the 4-lag fit), and p-k within 0.15 %.
#[test]
fn state_space_flutter_speed_and_frequency() {
    let s = TypicalSection::hodges_pierce();
    let (model, labels) = roger_model(&s, lags());
    let result =
        fin_state_space_flutter(&model, &s.fixed_schedule(), &velocity_grid(&s), labels).unwrap();
    let f = result.report.first_flutter().unwrap();
    assert_published_and_exact(&s, f, "ss (rfa+statespace)", 1.5e-3, 1.5e-3);
    let pk = pk(&s, &pk_problem(&s));
    let fp = pk.report.first_flutter().unwrap();
    assert!((f.velocity / fp.velocity - 1.0).abs() < 1.5e-3);
    assert!((f.frequency_hz / fp.frequency_hz - 1.0).abs() < 1.5e-3);
    assert_eq!(f.mode, fp.mode);
    // Divergence U_D/(bω_θ) = √8 (analytic; the RFA is exact at k = 0, so A0 = Q_R(0)).
    assert_divergence_at_sqrt_8(&s, &result.report);
}

/// Source: same references, second state-space path: the test's own least-squares Roger fit
/// and own Karpel assembly (no asefin-rfa / asefin-statespace), p-k on Q(k) given directly:
/// published speed within 0.4 %, the exact determinant and p-k within 0.05 % in speed and 0.12 %
/// in frequency (measured +0.025 %, −0.06 %).
#[test]
fn state_space_flutter_own_assembly() {
    let s = TypicalSection::hodges_pierce();
    let k = table_k();
    let q: Vec<_> = k.iter().map(|&x| s.gaf(x)).collect();
    let lags = lags();
    let rfa = roger_fit(&k, &q, &lags);
    let system = |p: &FlightCondition| -> Result<Mat<f64>, String> {
        Ok(karpel_matrix(&s, &rfa, &lags, p.velocity))
    };
    let labels = ModeLabels::from_structure(
        s.mass().as_ref(),
        s.stiffness().as_ref(),
        &["plunge", "pitch"],
    )
    .unwrap();
    let options = StateSpaceFlutterOptions::new(0..2, labels);
    let result =
        state_space_flutter(system, &s.fixed_schedule(), &velocity_grid(&s), &options).unwrap();
    let f = result.report.first_flutter().unwrap();
    assert_published_and_exact(&s, f, "ss", 5e-4, 1.2e-3);

    let pk = pk(&s, &direct_pk_problem(&s));
    let fp = pk.report.first_flutter().unwrap();
    assert!((f.velocity / fp.velocity - 1.0).abs() < 5e-4);
    assert_eq!(f.mode, fp.mode);
}

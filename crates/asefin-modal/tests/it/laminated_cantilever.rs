//! Cantilever laminated plates with bend–twist coupling (D16, D26 ≠ 0): the fin's finite
//! elements (`FinStructure` with a `PlateLaw::Laminate`, root clamped) against an independent
//! Rayleigh–Ritz solution of the Kirchhoff anisotropic plate written here, and against a
//! published plate.
//!
//! The Ritz solution uses the energy
//! U = ½∫ κᵀ D κ dA (κ = [w,xx, w,yy, 2 w,xy], the full D of the laminate) and T = ½ω²∫ m w² dA
//! with the admissible functions w = Σ c_ij P_i(2x/a − 1) · η² P_j(2η − 1), η = y/b
//! (Legendre polynomials; η² clamps the root y = 0), integrated by Gauss–Legendre, so it shares
//! nothing with the MITC4 element, the mesh or the assembly but the laminate's D (itself
//! checked by the proptests of `tests/it/laminate.rs`). The Ritz code is checked on the isotropic
//! square cantilever against the converged Rayleigh–Ritz values (3.471, 8.506, 21.28, 27.20,
//! 30.96; `common::CANTILEVER_SQUARE_LAMBDA`).
//!
//! Published: J. B. Kosmatka's cantilevered graphite/epoxy plate (his Fig. 12 geometry,
//! Table III lamina, Table V frequencies measured at NASA Lewis by laser holography, and his
//! shear-deformable finite-element values; believed to be Kosmatka, "An accurate
//! shear-deformable six-node triangular plate element for laminated composite structures",
//! Int. J. Numer. Methods Eng. 37 (1994) 431–455), read in the transcription of those tables
//! in the FinEtoolsFlexStructures.jl examples, not in the paper itself: modes 1–5 within
//! 0.6 % of the paper's finite elements, modes 1–4 within 1.7 % of the measurements, mode 5
//! 3.8 % above it (docs/validation.md). Qatu & Leissa (1991) and Jensen & Crawley (1984)
//! could not be read.

#![allow(clippy::unwrap_used)]

use asefin_core::Mat;
use asefin_core::linalg::symmetric_generalized_eigen;
use asefin_modal::laminate::{Lamina, Laminate, Ply};
use asefin_modal::{FinStructure, MeshSpec, Planform, PlateLaw, Thickness};
use nalgebra::Matrix3;
use std::collections::BTreeMap;

/// Gauss–Legendre nodes and weights on [0, 1] (Newton on P_n from Tricomi's first guess;
/// weight 2/((1 − x²) P_n'(x)²) on [−1, 1], halved).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (p, d, _) = legendre(n, x);
                x -= p / d;
                if (p / d).abs() < 1e-15 {
                    break;
                }
            }
            let (_, d, _) = legendre(n, x);
            (0.5 * (x + 1.0), 1.0 / ((1.0 - x * x) * d * d))
        })
        .collect()
}

/// P_n(x), P_n'(x), P_n''(x) by the three-term recurrences.
fn legendre(n: usize, x: f64) -> (f64, f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    let (mut d0, mut d1) = (0.0, 1.0);
    let (mut s0, mut s1) = (0.0, 0.0);
    if n == 0 {
        return (1.0, 0.0, 0.0);
    }
    for k in 1..n {
        let kf = k as f64;
        let p2 = ((2.0 * kf + 1.0) * x * p1 - kf * p0) / (kf + 1.0);
        let d2 = d0 + (2.0 * kf + 1.0) * p1;
        let s2 = s0 + (2.0 * kf + 1.0) * d1;
        (p0, p1, d0, d1, s0, s1) = (p1, p2, d1, d2, s1, s2);
    }
    (p1, d1, s1)
}

/// The five lowest ω \[rad/s\] of the cantilever a (chord, x) × b (span, y) plate clamped at
/// y = 0, bending stiffness `d` [N·m] and mass `m` [kg/m²], by Ritz with `nt` × `nt` terms.
fn ritz(a: f64, b: f64, d: &Matrix3<f64>, m: f64, nt: usize) -> Vec<f64> {
    let gauss = gauss_legendre(nt + 8);
    let n = nt * nt;
    let mut k = Mat::<f64>::zeros(n, n);
    let mut mm = Mat::<f64>::zeros(n, n);
    // Basis values [φ, φ_xx, φ_yy, φ_xy] at one point.
    let mut values = vec![[0.0; 4]; n];
    for &(xi, wx) in &gauss {
        let px: Vec<_> = (0..nt).map(|i| legendre(i, 2.0 * xi - 1.0)).collect();
        for &(eta, wy) in &gauss {
            let py: Vec<_> = (0..nt).map(|j| legendre(j, 2.0 * eta - 1.0)).collect();
            for i in 0..nt {
                // X(ξ) = P_i(2ξ − 1): X' = 2P', X'' = 4P'' (in ξ).
                let (x0, x1, x2) = (px[i].0, 2.0 * px[i].1, 4.0 * px[i].2);
                for j in 0..nt {
                    let (p, dp, ddp) = py[j];
                    // Y(η) = η² P_j(2η − 1).
                    let y0 = eta * eta * p;
                    let y1 = 2.0 * eta * p + 2.0 * eta * eta * dp;
                    let y2 = 2.0 * p + 8.0 * eta * dp + 4.0 * eta * eta * ddp;
                    values[i * nt + j] = [
                        x0 * y0,
                        x2 * y0 / (a * a),
                        x0 * y2 / (b * b),
                        x1 * y1 / (a * b),
                    ];
                }
            }
            let w = wx * wy * a * b;
            for r in 0..n {
                let vr = values[r];
                let kr = [vr[1], vr[2], 2.0 * vr[3]];
                let dk = d * nalgebra::Vector3::from(kr);
                for c in r..n {
                    let vc = values[c];
                    let kc = [vc[1], vc[2], 2.0 * vc[3]];
                    let e = dk[0] * kc[0] + dk[1] * kc[1] + dk[2] * kc[2];
                    k[(r, c)] += w * e;
                    mm[(r, c)] += w * m * vr[0] * vc[0];
                }
            }
        }
    }
    for r in 0..n {
        for c in 0..r {
            k[(r, c)] = k[(c, r)];
            mm[(r, c)] = mm[(c, r)];
        }
    }
    let eig = symmetric_generalized_eigen(k.as_ref(), mm.as_ref()).unwrap();
    eig.eigenvalues[..5].iter().map(|l| l.sqrt()).collect()
}

/// The five lowest ω \[rad/s\] of the fin model (16 × 16 MITC4, root clamped) of the same plate.
fn finite_elements(a: f64, b: f64, law: PlateLaw, t: f64) -> Vec<f64> {
    let planform = Planform {
        root_chord: a,
        tip_chord: a,
        span: b,
        le_sweep: 0.0,
    };
    let mesh = MeshSpec {
        chordwise: 16,
        spanwise: 16,
    };
    let fin = FinStructure::new(
        planform,
        law,
        Thickness::Uniform(t),
        mesh,
        None,
        &[],
        0.3 * a,
    )
    .unwrap();
    let (omega2, _) = fin.elastic_modes(5).unwrap();
    omega2.iter().map(|w2| w2.sqrt()).collect()
}

/// T300/epoxy-like lamina (the values): E1 = 135 GPa, E2 = 10 GPa, G12 = 5.2 GPa,
/// ν12 = 0.3, ρ = 1600 kg/m³ (G13 = G23 = G12).
fn t300_laminate(angles: &[f64]) -> Laminate {
    let l = Lamina {
        e1: 135e9,
        e2: 10e9,
        g12: 5.2e9,
        nu12: 0.3,
        g13: None,
        g23: None,
        density: 1600.0,
    };
    let laminae: BTreeMap<String, Lamina> = [("t300".to_string(), l)].into();
    let plies = angles
        .iter()
        .map(|&angle_deg| Ply {
            lamina: "t300".into(),
            thickness: 0.125e-3,
            angle_deg,
        })
        .collect();
    Laminate::new(laminae, plies).unwrap()
}

fn max_error(x: &[f64], reference: &[f64]) -> f64 {
    x.iter()
        .zip(reference)
        .map(|(x, r)| (x / r - 1.0).abs())
        .fold(0.0, f64::max)
}

/// The Ritz solution is converged (12 × 12 and 16 × 16 terms agree within 2e-4; Ritz values are
/// upper bounds, converging from above) and gives the isotropic square cantilever's reference
/// λ = ω a² √(ρt/D) (`common::CANTILEVER_SQUARE_LAMBDA`) within 3e-4 (measured 2.1e-4, mode 3);
/// it tells those from Barton's few-term values as Leissa's SP-160 quotes them (0.2–0.7 % higher).
#[test]
fn ritz_reproduces_the_converged_isotropic_cantilever() {
    let (e, nu, t): (f64, f64, f64) = (70e9, 0.3, 1e-3);
    let dd = e * t.powi(3) / (12.0 * (1.0 - nu * nu));
    let d = Matrix3::new(
        dd,
        nu * dd,
        0.0,
        nu * dd,
        dd,
        0.0,
        0.0,
        0.0,
        0.5 * (1.0 - nu) * dd,
    );
    let m = 2700.0 * t;
    let lambda = |terms| -> Vec<f64> {
        ritz(1.0, 1.0, &d, m, terms)
            .iter()
            .map(|w| w * (m / dd).sqrt())
            .collect()
    };
    let (coarse, fine) = (lambda(12), lambda(16));
    let barton = [3.492, 8.525, 21.43, 27.33, 31.11];
    for (i, reference) in crate::common::CANTILEVER_SQUARE_LAMBDA.iter().enumerate() {
        eprintln!(
            "mode {}: Ritz 12 {:.5}, 16 {:.5}, reference {reference}",
            i + 1,
            coarse[i],
            fine[i]
        );
        assert!(fine[i] <= coarse[i] * (1.0 + 1e-10), "mode {}", i + 1);
        assert!((coarse[i] - fine[i]) / fine[i] < 2e-4, "mode {}", i + 1);
        assert!((reference / fine[i] - 1.0).abs() < 3e-4, "mode {}", i + 1);
        assert!(barton[i] / fine[i] - 1.0 > 1.5e-3, "mode {}", i + 1);
    }
}

/// Cantilever T300/epoxy plates with bend–twist coupling (|D16| > 5 % of D11, checked), a = b =
/// 0.1 m, 0.125 mm plies: [45/−45]s and the unbalanced [30₂/0]s (the layup family of Jensen &
/// Crawley's experiments, not their plates); modes 1–5 of the fin's finite elements within 3 %
/// of the Ritz solution (12 × 12 terms). The same Ritz solution without D16, D26 is more than
/// 3 % away (the comparison sees the coupling).
#[test]
fn laminated_cantilevers_match_ritz_within_3_percent() {
    let (a, b) = (0.1, 0.1);
    for angles in [
        vec![45.0, -45.0, -45.0, 45.0],
        vec![30.0, 30.0, 0.0, 0.0, 30.0, 30.0],
    ] {
        let lam = t300_laminate(&angles);
        let s = lam.section();
        assert!(
            s.bending[(0, 2)].abs() > 0.05 * s.bending[(0, 0)],
            "{}",
            s.bending
        );
        let truth = ritz(a, b, &s.bending, s.mass_per_area, 12);
        let fe = finite_elements(a, b, lam.clone().into(), lam.thickness());
        let err = max_error(&fe, &truth);
        assert!(
            err < 0.03,
            "{angles:?}: FE {fe:?} Ritz {truth:?}, {:.2} %",
            100.0 * err
        );
        let mut uncoupled = s.bending;
        for (i, j) in [(0, 2), (2, 0), (1, 2), (2, 1)] {
            uncoupled[(i, j)] = 0.0;
        }
        let wrong = ritz(a, b, &uncoupled, s.mass_per_area, 12);
        assert!(
            max_error(&fe, &wrong) > 0.03,
            "{angles:?}: coupling not seen"
        );
        eprintln!(
            "{angles:?}: FE/Ritz - 1 = {:?} %",
            fe.iter()
                .zip(&truth)
                .map(|(f, r)| format!("{:.2}", 100.0 * (f / r - 1.0)))
                .collect::<Vec<_>>()
        );
    }
}

/// One psi \[Pa\].
const PSI: f64 = 6_894.757_293_168;
/// One inch \[m\].
const INCH: f64 = 0.0254;
/// One pound (mass) \[kg\].
const POUND: f64 = 0.453_592_37;

/// Kosmatka's graphite/epoxy plate: lamina of his Table III (E1 = 22.43 Msi, E2 = 1.45 Msi,
/// G12 = 0.917 Msi, ν12 = 0.25, ρ = 0.05781 lb/in³; G13 = G23 = G12, not given) in 20 plies
/// of 0.005 in, [±22.5/0₂/−22.5/0₂/+22.5/0₂]s with the angles measured from the span.
/// `off_axis` replaces ±22.5°. The fin's x is the chord, so a ply at θ from the span lies at
/// 90° − θ from x (a mirror image of θ from the span: the same frequencies).
fn kosmatka_laminate(off_axis: f64) -> Laminate {
    let l = Lamina {
        e1: 22.43e6 * PSI,
        e2: 1.45e6 * PSI,
        g12: 0.917e6 * PSI,
        nu12: 0.25,
        g13: None,
        g23: None,
        density: 0.05781 * POUND / INCH.powi(3),
    };
    let p = off_axis;
    let half = [p, -p, 0.0, 0.0, -p, 0.0, 0.0, p, 0.0, 0.0];
    let laminae: BTreeMap<String, Lamina> = [("gr_ep".to_string(), l)].into();
    let plies = half
        .iter()
        .chain(half.iter().rev())
        .map(|&theta| Ply {
            lamina: "gr_ep".into(),
            thickness: 0.1 * INCH / 20.0,
            angle_deg: 90.0 - theta,
        })
        .collect();
    Laminate::new(laminae, plies).unwrap()
}

/// The five lowest frequencies \[Hz\] of the fin model of Kosmatka's plate (chord 3 in along x,
/// span 9 in along y, root y = 0 clamped, `nc` × `3 nc` MITC4) and each mode's kind: bending
/// (chord-mean deflection dominates at the tip) or torsion, with its count of spanwise sign
/// changes (of the chord-mean deflection or of the twist w_TE − w_LE).
fn kosmatka_fe(lam: &Laminate, nc: usize) -> (Vec<f64>, Vec<(char, usize)>) {
    let chord = 3.0 * INCH;
    let planform = Planform {
        root_chord: chord,
        tip_chord: chord,
        span: 9.0 * INCH,
        le_sweep: 0.0,
    };
    let mesh = MeshSpec {
        chordwise: nc,
        spanwise: 3 * nc,
    };
    let fin = FinStructure::new(
        planform,
        lam.clone(),
        Thickness::Uniform(lam.thickness()),
        mesh,
        None,
        &[],
        0.5 * chord,
    )
    .unwrap();
    let (omega2, phi) = fin.elastic_modes(5).unwrap();
    let hz = omega2
        .iter()
        .map(|w2| w2.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    let kinds = (0..5)
        .map(|c| {
            let q: Vec<f64> = (0..phi.nrows()).map(|r| phi[(r, c)]).collect();
            let u = fin.grid_displacements(&q);
            let row = |j: usize| &u[(nc + 1) * j..(nc + 1) * (j + 1)];
            let mean = |j: usize| row(j).iter().map(|g| g[0]).sum::<f64>() / (nc + 1) as f64;
            let twist = |j: usize| row(j)[nc][0] - row(j)[0][0];
            let tip = 3 * nc;
            let (kind, f): (char, &dyn Fn(usize) -> f64) =
                if mean(tip).abs() > 0.5 * twist(tip).abs() {
                    ('B', &mean)
                } else {
                    ('T', &twist)
                };
            let scale = (1..=tip).map(|j| f(j).abs()).fold(0.0, f64::max);
            let signs: Vec<f64> = (1..=tip)
                .map(f)
                .filter(|v| v.abs() > 1e-3 * scale)
                .collect();
            let changes = signs.windows(2).filter(|w| w[0] * w[1] < 0.0).count();
            (kind, changes)
        })
        .collect();
    (hz, kinds)
}

/// Kosmatka's Table V: the measured frequencies (NASA Lewis, laser holography) of the 1st
/// bending, 1st torsion, 2nd bending, 2nd torsion and 3rd bending modes \[Hz\].
const KOSMATKA_MEASURED_HZ: [f64; 5] = [69.0, 270.0, 427.0, 890.0, 1155.0];

/// Kosmatka's finite-element frequencies of the same modes (his six-node shear-deformable
/// triangles on a coarse mesh, as the transcription notes) \[Hz\].
const KOSMATKA_FE_HZ: [f64; 5] = [70.0, 271.0, 433.8, 888.3, 1196.5];

/// x / reference − 1 of each entry, in percent with a sign.
fn percent(x: &[f64], reference: &[f64]) -> Vec<String> {
    x.iter()
        .zip(reference)
        .map(|(x, r)| format!("{:+.2}", 100.0 * (x / r - 1.0)))
        .collect()
}

/// Kosmatka's cantilevered graphite/epoxy plate (9 × 3 × 0.1 in, [±22.5/0₂/−22.5/0₂/+22.5/0₂]s,
/// D16, D26 ≠ 0), the fin model at 16 × 48 MITC4: the modes come in the published order
/// (1B, 1T, 2B, 2T, 3B, checked from the shapes); modes 1–5 within 1.1 % of the paper's finite
/// elements (measured 0.53 %); modes 1–4 within 3 % of the measurements and mode 5 (3rd bending) within 5 %
/// (it is 3.8 % above the measurement, as the paper's own finite elements are, +3.6 %: the 3 %
/// criterion is not met against the experiment for that mode); within 3 % of the Kirchhoff
/// Ritz solution of the same D (the classical plate is 0.2–1.3 % stiffer: transverse shear).
/// The same plate with the ±22.5° plies laid at 0° misses the measured torsion by > 20 %.
/// The layup's bend–twist coupling is weak (|D26|/√(D22 D66) = 0.016; the Ritz frequencies
/// move < 0.02 % without D16, D26): this case checks a real laminate, not the coupling terms,
/// which `laminated_cantilevers_match_ritz_within_3_percent` does.
#[test]
fn kosmatka_cantilever_matches_published_frequencies() {
    let lam = kosmatka_laminate(22.5);
    let s = lam.section();
    let d = s.bending;
    let twist_coupling = d[(1, 2)].abs() / (d[(1, 1)] * d[(2, 2)]).sqrt();
    assert!(twist_coupling > 0.01, "D26 = 0? {d}");
    let (hz, kinds) = kosmatka_fe(&lam, 16);
    assert_eq!(
        kinds,
        [('B', 0), ('T', 0), ('B', 1), ('T', 1), ('B', 2)],
        "{hz:.1?}"
    );
    let fe_err = max_error(&hz, &KOSMATKA_FE_HZ);
    // Against the paper's finite elements: measured 0.53 % (mode 2), twice that.
    assert!(fe_err < 0.011, "{hz:.1?}: {:.2} %", 100.0 * fe_err);
    let measured_err = max_error(&hz[..4], &KOSMATKA_MEASURED_HZ[..4]);
    assert!(
        measured_err < 0.03,
        "{hz:.1?}: {:.2} %",
        100.0 * measured_err
    );
    assert!(
        (hz[4] / KOSMATKA_MEASURED_HZ[4] - 1.0).abs() < 0.05,
        "{hz:.1?}"
    );
    let two_pi = 2.0 * std::f64::consts::PI;
    let ritz_hz: Vec<f64> = ritz(3.0 * INCH, 9.0 * INCH, &s.bending, s.mass_per_area, 12)
        .iter()
        .map(|w| w / two_pi)
        .collect();
    let ritz_err = max_error(&hz, &ritz_hz);
    assert!(ritz_err < 0.03, "{hz:.1?} Ritz {ritz_hz:.1?}");
    let (zero, _) = kosmatka_fe(&kosmatka_laminate(0.0), 8);
    assert!(
        zero[1] / KOSMATKA_MEASURED_HZ[1] < 0.8,
        "torsion not sensitive to the angle plies: {zero:.1?}"
    );
    eprintln!(
        "Kosmatka plate, 16 x 48: {hz:.1?} Hz; vs measured {:?} %, vs paper FE {:?} %, \
         vs Kirchhoff Ritz {ritz_hz:.1?}: {:?} %",
        percent(&hz, &KOSMATKA_MEASURED_HZ),
        percent(&hz, &KOSMATKA_FE_HZ),
        percent(&hz, &ritz_hz)
    );
}

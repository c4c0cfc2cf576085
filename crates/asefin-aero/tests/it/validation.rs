//! Validation of the doublet-lattice implementation against independent references
//! (lifting-surface theory, Theodorsen, exact identities) and the bad-input errors.
#![allow(clippy::unwrap_used, missing_docs)]

use crate::support;
use support::steady_lift_slope;

use asefin_aero::dlm::*;
use asefin_aero::series::{chordwise_pressure, gaf_element};
use asefin_aero::*;
use asefin_core::{Mat, c64};

fn rect(chord: f64, semispan: f64, nc: usize, ns: usize) -> LiftingSurface {
    LiftingSurface::trapezoid(chord, chord, semispan, 0.0, 0.0, nc, ns)
}

/// Steady lift slope of rectangular flat wings, AR 2, 4, 8, extrapolated in 1/N (spanwise)
/// from 8×8·AR/2… meshes, within 0.5 % of the lifting-surface values 2.47, 3.61, 4.59 /rad
/// usually tabulated for these wings (Lan's quasi-vortex-lattice method, 1974; Multhopp's
/// lifting-surface theory), given to three digits (±0.2 %): measured +0.19, +0.06, −0.08 %.
/// Helmbold's value is 4–8 % higher.
#[test]
fn rectangular_wing_lift_slopes_converge_to_lifting_surface_values() {
    for (ar, reference) in [(2.0, 2.47), (4.0, 3.61), (8.0, 4.59)] {
        let semispan = ar / 2.0;
        let ns = (4.0 * semispan) as usize; // square-ish boxes at nc = 4
        let coarse = steady_lift_slope(
            &AeroModel::new(vec![rect(1.0, semispan, 4, ns)], true).unwrap(),
            0.0,
        );
        let fine = steady_lift_slope(
            &AeroModel::new(vec![rect(1.0, semispan, 4, 2 * ns)], true).unwrap(),
            0.0,
        );
        let extrapolated = 2.0 * fine - coarse;
        let helmbold = 2.0 * std::f64::consts::PI * ar / (2.0 + (ar * ar + 4.0).sqrt());
        assert!(
            fine < coarse,
            "AR {ar}: no monotone convergence {coarse} -> {fine}"
        );
        assert!(
            (extrapolated - reference).abs() < 0.005 * reference,
            "AR {ar}: extrapolated {extrapolated} vs {reference}"
        );
        assert!(
            helmbold > 1.04 * extrapolated && helmbold < 1.08 * extrapolated,
            "AR {ar}: Helmbold {helmbold}"
        );
    }
}

/// Göthert's rule, exact on the discrete level: the lift slope at Mach M equals 1/β times the
/// incompressible lift slope of the wing stretched by 1/β in x (β = √(1 − M²)).
#[test]
fn compressible_lift_slope_follows_gothert() {
    for mach in [0.5, 0.75] {
        let beta = (1.0f64 - mach * mach).sqrt();
        let m = AeroModel::new(vec![rect(1.0, 2.0, 4, 8)], true).unwrap();
        let stretched = AeroModel::new(vec![rect(1.0 / beta, 2.0, 4, 8)], true).unwrap();
        let cl_m = steady_lift_slope(&m, mach);
        let cl_g = steady_lift_slope(&stretched, 0.0) / beta;
        assert!(
            (cl_m - cl_g).abs() < 1e-10 * cl_g,
            "M {mach}: {cl_m} vs {cl_g}"
        );
        // and the lift slope grows with Mach less than 1/β (finite wing)
        let cl0 = steady_lift_slope(&m, 0.0);
        assert!(cl_m > cl0 && cl_m < cl0 / beta);
    }
}

/// Theodorsen's strip theory (exact C(k), tests/support): mid-span section of an AR = 20
/// rectangular wing (8 × 20 boxes per half) in plunge h = b and pitch about the quarter chord.
/// Lift within 3 %, moment within 8 % (moments converge slowly with chordwise boxes, see
/// docs/validation.md (asefin-aero section)).
#[test]
fn high_aspect_ratio_wing_approaches_theodorsen() {
    let (c, b, a) = (1.0, 0.5, -0.5);
    let xh = b * (1.0 + a);
    let m = AeroModel::new(vec![rect(c, 10.0, 8, 20)], true).unwrap();
    let shapes = BoxShapes::rigid_plunge_pitch(&m, b, xh);
    for k in [0.1, 0.4, 1.0] {
        let v = support::mid_span_coefficients(&m, &shapes, c, b, xh, k);
        let t = support::theodorsen_section(k, a);
        // [cl_plunge, cm_plunge, cl_pitch, cm_pitch]; compare moments relative to the pitch moment
        // scale (cm_plunge alone vanishes for the circulatory part at the quarter chord).
        for (q, tol) in [(0, 0.03), (2, 0.03)] {
            assert!(
                (v[q] - t[q]).norm() < tol * t[q].norm(),
                "k {k} coef {q}: {} vs {}",
                v[q],
                t[q]
            );
        }
        for q in [1, 3] {
            assert!(
                (v[q] - t[q]).norm() < 0.08 * t[3].norm(),
                "k {k} coef {q}: {} vs {}",
                v[q],
                t[q]
            );
        }
    }
}

/// k → 0 continuity: at k = 1e-3 the in-phase (real) coefficients differ from the
/// vortex-lattice ones by less than 1e-5 relative, and the AIC increment vanishes linearly.
#[test]
fn small_reduced_frequency_joins_the_vortex_lattice() {
    let s = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 30f64.to_radians(), 0.0, 4, 6);
    let m = AeroModel::new(vec![s], true).unwrap();
    let t = rigid_coefficients(&m, 0.75, 0.1, 0.08, &[0.0, 1e-3]).unwrap();
    let (p0, p1) = (t.points[0], t.points[1]);
    assert!((p1.cl_pitch.re - p0.cl_pitch.re).abs() < 1e-5 * p0.cl_pitch.re.abs());
    assert!((p1.cm_pitch.re - p0.cm_pitch.re).abs() < 1e-5 * p0.cm_pitch.re.abs());
    assert_eq!(p0.cl_pitch.im, 0.0);
    let d0 = steady_aic(&m, 0.75).unwrap();
    let d = aic(&m, 0.75, 0.0, 0.1).unwrap();
    let norm = |x: &Mat<c64>| x.norm_l2();
    assert_eq!(
        norm(&(&d - &asefin_core::linalg::to_complex(d0.as_ref()))),
        0.0
    );
    let inc3 = oscillatory_aic_increment(&m, 0.75, 1e-3, 0.1)
        .unwrap()
        .norm_l2();
    let inc6 = oscillatory_aic_increment(&m, 0.75, 1e-6, 0.1)
        .unwrap()
        .norm_l2();
    assert!(inc3 < 1e-2 * d0.norm_l2(), "increment at k=1e-3: {inc3}");
    assert!(
        inc6 < 2e-3 * inc3,
        "increment does not vanish with k: {inc6} vs {inc3}"
    );
}

/// Mirror symmetry: the root-reflected half wing equals the explicit full wing (left half
/// defined tip → root so its normal is +z), and a surface mirrored in y (normal flipped with it)
/// has the same coefficients.
#[test]
fn reflection_equals_explicit_mirror_and_mirrored_surface() {
    let right = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.5, 0.0, 3, 4);
    let left = LiftingSurface {
        root_leading_edge: [right.tip_leading_edge[0], -right.tip_leading_edge[1], 0.0],
        root_chord: right.tip_chord,
        tip_leading_edge: [0.0, 0.0, 0.0],
        tip_chord: right.root_chord,
        chordwise: Divisions::Uniform(3),
        spanwise: Divisions::Uniform(4),
    };
    let ks = [0.0, 0.3, 1.5];
    // Rigid coefficients of `surfaces` (with their mirror image when `reflect`) at Mach 0.6,
    // semichord 0.1 m, hinge at x = 0.08 m.
    let coefficients = |surfaces: Vec<LiftingSurface>, reflect: bool| {
        rigid_coefficients(
            &AeroModel::new(surfaces, reflect).unwrap(),
            0.6,
            0.1,
            0.08,
            &ks,
        )
        .unwrap()
    };
    let half = coefficients(vec![right.clone()], true);
    let full = coefficients(vec![right.clone(), left], false);
    let mut mirrored = right.clone();
    mirrored.tip_leading_edge[1] = -mirrored.tip_leading_edge[1];
    let mir = coefficients(vec![mirrored], false);
    let own = coefficients(vec![right], false);
    for l in 0..ks.len() {
        let (h, f, a, b) = (half.points[l], full.points[l], mir.points[l], own.points[l]);
        for (x, y) in [
            (h.cl_pitch, f.cl_pitch),
            (h.cm_pitch, f.cm_pitch),
            (h.cl_plunge, f.cl_plunge),
            (a.cl_pitch, b.cl_pitch),
            (a.cm_plunge, b.cm_plunge),
        ] {
            assert!(
                (x - y).norm() < 1e-9 * y.norm().max(1e-3),
                "k {}: {x} vs {y}",
                ks[l]
            );
        }
    }
}

/// A planar wing rotated about x (dihedral 40°, no reflection) is coplanar in a tilted plane:
/// same coefficients as the flat wing. With reflection the V-shaped pair is non-planar (general
/// kernel between a panel and its image) and must equal the explicit two-panel V model.
#[test]
fn rotated_planar_wing_is_invariant_and_reflected_v_equals_explicit_v() {
    let g = 40f64.to_radians();
    let flat = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.4, 0.0, 3, 4);
    let tilted = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.4, g, 3, 4);
    // Rigid coefficients of the surfaces (mirrored in the root plane or not) at M = 0.5,
    // about a hinge 0.1 m aft, b = 0.05 m, k = 0 and 0.8.
    let coefficients = |surfaces: Vec<LiftingSurface>, mirror: bool| {
        let model = AeroModel::new(surfaces, mirror).unwrap();
        rigid_coefficients(&model, 0.5, 0.1, 0.05, &[0.0, 0.8]).unwrap()
    };
    let a = coefficients(vec![flat], false);
    let b = coefficients(vec![tilted.clone()], false);
    for l in 0..2 {
        assert!(
            (a.points[l].cl_pitch - b.points[l].cl_pitch).norm() < 1e-10,
            "{:?} vs {:?}",
            a.points[l],
            b.points[l]
        );
        assert!((a.points[l].cm_pitch - b.points[l].cm_pitch).norm() < 1e-10);
        assert!((a.points[l].cm_plunge - b.points[l].cm_plunge).norm() < 1e-10);
    }
    let t = tilted.tip_leading_edge;
    let left = LiftingSurface {
        root_leading_edge: [t[0], -t[1], t[2]],
        root_chord: tilted.tip_chord,
        tip_leading_edge: [0.0, 0.0, 0.0],
        tip_chord: tilted.root_chord,
        chordwise: Divisions::Uniform(3),
        spanwise: Divisions::Uniform(4),
    };
    let half = coefficients(vec![tilted.clone()], true);
    let full = coefficients(vec![tilted, left], false);
    for l in 0..2 {
        let (h, f) = (half.points[l], full.points[l]);
        assert!(
            (h.cl_pitch - f.cl_pitch).norm() < 1e-9 * f.cl_pitch.norm(),
            "{h:?} vs {f:?}"
        );
        assert!((h.cm_pitch - f.cm_pitch).norm() < 1e-9 * f.cm_pitch.norm());
        assert!((h.cl_plunge - f.cl_plunge).norm() < 1e-9 * f.cl_pitch.norm());
    }
    // and the V pair differs from the flat pair (the image is not coplanar)
    assert!((half.points[0].cl_pitch - a.points[0].cl_pitch).norm() > 1e-3);
}

/// Restoring hinge moment: a rigid pitch mode about a hinge ahead of the centre of pressure
/// has Re Q_cc(k = 0) < 0, and the lift of nose-up pitch is positive (sign conventions of
/// docs/theory.md §1).
#[test]
fn pitch_about_forward_hinge_is_restoring() {
    let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 30f64.to_radians(), 0.0, 4, 4);
    let m = AeroModel::new(vec![fin], true).unwrap();
    let shapes = BoxShapes::rigid_plunge_pitch(&m, 0.1, 0.02);
    let names = vec!["plunge".to_string(), "hinge".to_string()];
    let t = compute_gaf_from_box_shapes(&m, &shapes, &names, 0.75, 0.1, &[0.0, 0.5]).unwrap();
    assert!(t.matrices[0][(1, 1)].re < 0.0);
    let r = rigid_coefficients(&m, 0.75, 0.1, 0.02, &[0.0]).unwrap();
    assert!(r.points[0].cl_pitch.re > 0.0 && r.points[0].cm_pitch.re < 0.0);
}

/// The spline reproduces the shapes exactly where structural and aerodynamic points coincide,
/// reproduces linear shapes (value and slope) everywhere, and GAF columns/rows scale linearly.
#[test]
fn spline_exactness_and_gaf_linearity() {
    let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 30f64.to_radians(), 0.0, 3, 3);
    let m = AeroModel::new(vec![fin], true).unwrap();
    let mut grid: Vec<[f64; 3]> = Vec::new();
    for b in m.boxes() {
        grid.push(b.force_point);
        grid.push(b.collocation_point);
    }
    let n = grid.len();
    // mode 0: bending-like quadratic; mode 1: linear (exact everywhere); mode 2: wavy
    let w = Mat::from_fn(n, 3, |i, j| {
        let (x, y) = (grid[i][0], grid[i][1]);
        match j {
            0 => 3.0 * y * y,
            1 => 0.01 - 0.5 * x + 0.2 * y,
            _ => (20.0 * x).sin() * y,
        }
    });
    let spline =
        SurfaceSpline::new(&grid.iter().map(|p| [p[0], p[1]]).collect::<Vec<_>>()).unwrap();
    let s = spline.box_shapes(&m, w.as_ref()).unwrap();
    for (b, bx) in m.boxes().iter().enumerate() {
        for j in 0..3 {
            assert!((s.force[(b, j)] - w[(2 * b, j)]).abs() < 1e-10);
            assert!((s.collocation[(b, j)] - w[(2 * b + 1, j)]).abs() < 1e-10);
        }
        let _ = bx;
        assert!(
            (s.slope[(b, 1)] + 0.5).abs() < 1e-8,
            "slope {}",
            s.slope[(b, 1)]
        );
    }
    let names: Vec<String> = (0..3).map(|i| format!("m{i}")).collect();
    let ks = [0.0, 0.7];
    let q = compute_gaf(&m, &grid, w.as_ref(), &names, 0.5, 0.1, &ks).unwrap();
    let scale = [2.0, -0.5, 3.0];
    let w2 = Mat::from_fn(n, 3, |i, j| w[(i, j)] * scale[j]);
    let q2 = compute_gaf(&m, &grid, w2.as_ref(), &names, 0.5, 0.1, &ks).unwrap();
    for l in 0..2 {
        for i in 0..3 {
            for j in 0..3 {
                let expected = q.matrices[l][(i, j)] * (scale[i] * scale[j]);
                assert!(
                    (q2.matrices[l][(i, j)] - expected).norm() < 1e-9 * expected.norm().max(1e-12)
                );
            }
        }
    }
}

/// The small fin (0.2/0.1 m chords, 0.15 m span, 0.5 rad sweep) on `chordwise` × `spanwise`
/// boxes, its rigid plunge and hinge pitch (b = 0.1 m, x_h = 0.05 m) and their GAF table at
/// M = 0.75, k = 0, 0.2, 1.
fn small_fin_gaf(chordwise: usize, spanwise: usize) -> (AeroModel, BoxShapes, GafTable) {
    let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.5, 0.0, chordwise, spanwise);
    let m = AeroModel::new(vec![fin], true).unwrap();
    let shapes = BoxShapes::rigid_plunge_pitch(&m, 0.1, 0.05);
    let names = vec!["plunge".to_string(), "hinge".to_string()];
    let t = compute_gaf_from_box_shapes(&m, &shapes, &names, 0.75, 0.1, &[0.0, 0.2, 1.0]).unwrap();
    (m, shapes, t)
}

/// GAF JSON round trip and validation errors naming the field.
#[test]
fn gaf_json_round_trip_and_errors() {
    let (_, _, t) = small_fin_gaf(2, 2);
    let text = t.to_json_string();
    let back = GafTable::from_json_str(&text).unwrap();
    assert_eq!(back.mode_names, t.mode_names);
    assert_eq!(back.reduced_frequencies, t.reduced_frequencies);
    for (a, b) in back.matrices.iter().zip(&t.matrices) {
        assert!((a - b).norm_l2() <= 1e-15 * b.norm_l2());
    }
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let with = |key: &str, val: serde_json::Value| {
        let mut x = v.clone();
        x[key] = val;
        GafTable::from_json_str(&x.to_string())
            .unwrap_err()
            .to_string()
    };
    assert!(
        with("reduced_frequencies", serde_json::json!([0.0, 0.5, 0.2]))
            .contains("reduced_frequencies[2]")
    );
    assert!(with("reduced_frequencies", serde_json::json!([])).contains("reduced_frequencies"));
    assert!(with("mode_names", serde_json::json!(["a"])).contains("matrices[0]"));
    assert!(with("reference_semichord", serde_json::json!(-1.0)).contains("reference_semichord"));
    assert!(with("format", serde_json::json!("nastran")).contains("format"));
    let missing = GafTable::from_json_str("{\"mach\": 0.5}")
        .unwrap_err()
        .to_string();
    assert!(
        missing.contains("`reference_semichord`: missing"),
        "{missing}"
    );
    let path = std::env::temp_dir().join(format!("asefin-aero-gaf-{}.json", std::process::id()));
    asefin_core::io::write_atomic(&path, t.to_json_string().as_bytes()).unwrap();
    assert_eq!(GafTable::read_json(&path).unwrap().mode_names, t.mode_names);
    std::fs::remove_file(&path).unwrap();
    assert!(matches!(
        GafTable::read_json(&path),
        Err(AeroError::Io { .. })
    ));
}

/// Bad input gives errors carrying the offending numbers, never a panic.
#[test]
fn bad_input_errors() {
    let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.5, 0.0, 2, 2);
    let m = AeroModel::new(vec![fin.clone()], true).unwrap();
    let e = aic(&m, 1.0, 0.1, 0.1).unwrap_err();
    assert!(
        matches!(e, AeroError::TransonicGap { mach, .. } if mach == 1.0),
        "M = 1 is named as the transonic gap: {e}"
    );
    assert!(matches!(
        rigid_coefficients(&m, 1.2, 0.1, 0.0, &[0.1]),
        Err(AeroError::MachOutOfRange { .. })
    ));
    assert!(matches!(
        rigid_coefficients(&m, 0.5, 0.1, 0.0, &[]),
        Err(AeroError::EmptyFrequencyList)
    ));
    assert!(matches!(
        rigid_coefficients(&m, 0.5, 0.1, 0.0, &[-0.1]),
        Err(AeroError::InvalidReducedFrequency { .. })
    ));
    assert!(matches!(
        rigid_coefficients(&m, 0.5, 0.0, 0.0, &[0.1]),
        Err(AeroError::InvalidReferenceSemichord { .. })
    ));
    let mut zero = fin.clone();
    zero.root_chord = 0.0;
    zero.tip_chord = 0.0;
    let e = AeroModel::new(vec![zero], true).unwrap_err();
    assert!(matches!(e, AeroError::ZeroAreaBox { .. }), "{e}");
    let skinny = LiftingSurface::trapezoid(0.2, 0.2, 0.15, 0.0, 0.0, 60, 1);
    let e = AeroModel::new(vec![skinny], true).unwrap_err();
    assert!(
        matches!(e, AeroError::BoxAspectRatio { aspect_ratio, .. } if aspect_ratio > 25.0),
        "{e}"
    );
    assert!(e.to_string().contains("45.0000"), "{e}");
    let mut nan = fin.clone();
    nan.tip_leading_edge[0] = f64::NAN;
    assert!(matches!(
        AeroModel::new(vec![nan], true),
        Err(AeroError::NonFiniteGeometry { .. })
    ));
    let mut crossing = fin;
    crossing.root_leading_edge[1] = -0.05;
    assert!(matches!(
        AeroModel::new(vec![crossing], true),
        Err(AeroError::InvalidSurface { .. })
    ));
    assert!(matches!(
        AeroModel::new(vec![], true),
        Err(AeroError::EmptyModel)
    ));
}

/// The figure series: a GAF element against k (a mode outside the table refused) and the
/// chordwise ΔCp of a strip, x/c inside (0, 1) and increasing (a strip that does not exist refused).
#[test]
fn figure_series() {
    let (m, shapes, t) = small_fin_gaf(4, 2);
    let q11 = gaf_element(&t, 1, 1).unwrap();
    assert_eq!(q11.len(), 3);
    assert_eq!(q11[2], t.matrices[2][(1, 1)]);
    assert!(gaf_element(&t, 2, 1).is_err());
    let cp = pressure_coefficients(&m, &shapes, 0.75, 0.1, 0.5).unwrap();
    let strip = chordwise_pressure(&m, cp.as_ref(), 1, 0, 0).unwrap();
    assert_eq!(strip.x_over_c.len(), strip.delta_cp.len());
    assert!(!strip.x_over_c.is_empty());
    assert!(strip.x_over_c.windows(2).all(|w| w[0] < w[1]));
    assert!(strip.x_over_c.iter().all(|&x| x > 0.0 && x < 1.0));
    assert!(chordwise_pressure(&m, cp.as_ref(), 1, 0, 99).is_err());
    assert!(chordwise_pressure(&m, cp.as_ref(), 5, 0, 0).is_err());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(8))]
    /// Superposition: for shapes W·T (any mode mixing T), Q' = Tᵀ Q T (Q is bilinear in the
    /// force and downwash shapes).
    #[test]
    fn gaf_transforms_with_mode_mixing(t00 in -2.0f64..2.0, t01 in -2.0f64..2.0, t10 in -2.0f64..2.0, t11 in -2.0f64..2.0, k in 0.0f64..1.5) {
        let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.5, 0.0, 3, 3);
        let m = AeroModel::new(vec![fin], true).unwrap();
        let s = BoxShapes::rigid_plunge_pitch(&m, 0.1, 0.05);
        let t = Mat::from_fn(2, 2, |i, j| [[t00, t01], [t10, t11]][i][j]);
        let mixed = BoxShapes { force: &s.force * &t, collocation: &s.collocation * &t, slope: &s.slope * &t };
        let names = vec!["a".to_string(), "b".to_string()];
        let q = compute_gaf_from_box_shapes(&m, &s, &names, 0.7, 0.1, &[k]).unwrap();
        let q2 = compute_gaf_from_box_shapes(&m, &mixed, &names, 0.7, 0.1, &[k]).unwrap();
        let tc = asefin_core::linalg::to_complex(t.as_ref());
        let expected = tc.transpose() * &q.matrices[0] * &tc;
        let scale = q.matrices[0].norm_l2() * (1.0 + t.norm_l2()).powi(2);
        proptest::prop_assert!((&q2.matrices[0] - &expected).norm_l2() <= 1e-10 * scale);
    }
}

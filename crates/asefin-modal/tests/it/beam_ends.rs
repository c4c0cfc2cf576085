//! The beam's offsets, pin flags, shear flexibility, product of inertia and non-structural mass
//! against closed forms and against a second way of building the same structure: a simply
//! supported beam made by pin flags (ω₁ = π² / L² · √(EI / m)), offsets against the same beam
//! hung on rigid elements, the Timoshenko cantilever's tip deflection
//! (PL³ / 3EI + PL / (K G A), exact for one element), a section with I12 against its principal
//! axes, and the mass per length ρA + NSM.

#![allow(clippy::unwrap_used)]

use asefin_core::Mat;
use asefin_core::linalg;
use asefin_modal::beam::{BeamAxes, BeamEnds, BeamSection, beam_matrices};
use asefin_modal::{GridModel, MassMatrix};
use std::f64::consts::PI;

fn section() -> BeamSection {
    crate::common::bar_section()
}

/// `n` elements along x over `length`, orientation v = y, every element with `ends` set by
/// `ends_of(element)`.
fn line(n: usize, length: f64, s: &BeamSection, ends_of: impl Fn(usize) -> BeamEnds) -> GridModel {
    let positions = (0..=n)
        .map(|i| [length * i as f64 / n as f64, 0.0, 0.0])
        .collect();
    let mut model = GridModel::new(positions).unwrap();
    for e in 0..n {
        model
            .add_beam(
                (e, e + 1),
                [0.0, 1.0, 0.0],
                s,
                &ends_of(e),
                MassMatrix::Consistent,
            )
            .unwrap();
    }
    model
}

fn frequencies(model: &GridModel, count: usize) -> Vec<f64> {
    model.modes(count).unwrap().frequencies_hz()
}

/// Both ends held in every component, the rotations about y and z released by the first and
/// last elements' pin flags: a simply supported beam in both planes. 24 elements, consistent
/// mass: the first bending frequency of each plane within 5e-7 of π²/L² √(EI/ρA)/2π, and the
/// same model without the pins is the clamped beam (β₁L = 4.730041, within 3e-6); the
/// measured errors (printed) are 2.0e-7 and 1.1e-6.
#[test]
fn pin_flags_make_a_clamped_beam_simply_supported() {
    let (n, l, s) = (24, 1.2, section());
    let pins = |e: usize| {
        let mut ends = BeamEnds::default();
        if e == 0 {
            ends.released[0][4] = true;
            ends.released[0][5] = true;
        }
        if e == n - 1 {
            ends.released[1][4] = true;
            ends.released[1][5] = true;
        }
        ends
    };
    let plain = |_| BeamEnds::default();
    let m = s.density * s.area;
    for (ends_of, beta_l, tolerance) in [
        (&pins as &dyn Fn(usize) -> BeamEnds, PI, 5e-7),
        (
            &plain as &dyn Fn(usize) -> BeamEnds,
            4.730_040_744_862_704,
            3e-6,
        ),
    ] {
        let mut model = line(n, l, &s, ends_of);
        for g in [0, n] {
            for c in 1..=6 {
                model.fix(g, c).unwrap();
            }
        }
        let f = frequencies(&model, 6);
        for i in [s.i2, s.i1] {
            let want = beta_l * beta_l / (l * l) * (s.youngs_modulus * i / m).sqrt() / (2.0 * PI);
            let got = f
                .iter()
                .copied()
                .min_by(|a, b| (a - want).abs().total_cmp(&(b - want).abs()))
                .unwrap();
            println!("βL {beta_l}: error {:e}", got / want - 1.0);
            assert!(
                (got / want - 1.0).abs() < tolerance,
                "βL {beta_l}: {got} Hz vs {want} Hz"
            );
        }
    }
}

/// A cantilever of 6 elements whose ends are offset from grids on the x axis, end A by
/// w_A = (0, 0.05, 0.03) and end B by w_B = (0.02, −0.04, 0.01) (unequal, so a sign slip in
/// the offset transformation is not a mirror image), against the same beams between grids at
/// the offset points, each joined to its axis grid by a rigid element: the same 8 frequencies
/// to 1e-9, for both mass kinds.
#[test]
fn offsets_are_rigid_links_to_the_grids() {
    let (n, l, s) = (6, 0.9, section());
    let (wa, wb) = ([0.0, 0.05, 0.03], [0.02, -0.04, 0.01]);
    let shift = |p: [f64; 3], w: [f64; 3]| [p[0] + w[0], p[1] + w[1], p[2] + w[2]];
    for kind in [MassMatrix::Consistent, MassMatrix::Lumped] {
        let axis: Vec<[f64; 3]> = (0..=n)
            .map(|i| [l * i as f64 / n as f64, 0.0, 0.0])
            .collect();
        let mut offset = GridModel::new(axis.clone()).unwrap();
        for e in 0..n {
            let ends = BeamEnds {
                offsets: [wa, wb],
                ..BeamEnds::default()
            };
            offset
                .add_beam((e, e + 1), [0.0, 1.0, 0.3], &s, &ends, kind)
                .unwrap();
        }
        // The second model: axis grids 0..=n, then for element e the grids of its two ends
        // (n + 1 + 2e at axis e + w_A, n + 2 + 2e at axis e + 1 + w_B), each dependent on
        // its axis grid.
        let ends = (0..n).flat_map(|e| [shift(axis[e], wa), shift(axis[e + 1], wb)]);
        let mut linked = GridModel::new(axis.iter().copied().chain(ends).collect()).unwrap();
        for e in 0..n {
            let (a, b) = (n + 1 + 2 * e, n + 2 + 2 * e);
            linked
                .add_beam((a, b), [0.0, 1.0, 0.3], &s, &BeamEnds::default(), kind)
                .unwrap();
            linked.add_rigid(e, a, &[1, 2, 3, 4, 5, 6]).unwrap();
            linked.add_rigid(e + 1, b, &[1, 2, 3, 4, 5, 6]).unwrap();
        }
        for model in [&mut offset, &mut linked] {
            for c in 1..=6 {
                model.fix(0, c).unwrap();
            }
        }
        let (a, b) = (frequencies(&offset, 8), frequencies(&linked, 8));
        for (x, y) in a.iter().zip(&b) {
            assert!((x / y - 1.0).abs() < 1e-9, "{kind:?}: {a:?} vs {b:?}");
        }
    }
}

/// The tip of a one-element cantilever under a unit force (global components, then moment) at
/// B, clamped at A.
fn tip(s: &BeamSection, ends: &BeamEnds, b: [f64; 3], v: [f64; 3], f: [f64; 6]) -> [f64; 6] {
    let (k, _) = beam_matrices([0.0; 3], b, v, s, ends, MassMatrix::Lumped).unwrap();
    let kbb = Mat::from_fn(6, 6, |i, j| k[(6 + i, 6 + j)]);
    let rhs = Mat::from_fn(6, 1, |i, _| f[i]);
    let u = linalg::solve(kbb.as_ref(), rhs.as_ref(), "tip block").unwrap();
    [0, 1, 2, 3, 4, 5].map(|i| u[(i, 0)])
}

/// K1 = 0.6, K2 = 0.85 on a stubby beam (L = 0.15 m): the tip deflection in each plane is
/// PL³/3EI + PL/(K G A) to 1e-9; with I12 ≠ 0 the shear factors are not used (Nastran's rule).
#[test]
fn shear_factors_add_the_timoshenko_deflection() {
    let s = BeamSection {
        shear_factors: [0.6, 0.85],
        ..section()
    };
    let (l, e, g, a) = (0.15, s.youngs_modulus, s.shear_modulus, s.area);
    let b = [l, 0.0, 0.0];
    let v = [0.0, 1.0, 0.0];
    // A unit tip force along component `k` (1: plane 1, 2: plane 2) bends with I_k and
    // shears with its factor.
    for (k, inertia, factor) in [(1, s.i1, 0.6), (2, s.i2, 0.85)] {
        let mut load = [0.0; 6];
        load[k] = 1.0;
        let u = tip(&s, &BeamEnds::default(), b, v, load);
        let want = l.powi(3) / (3.0 * e * inertia) + l / (factor * g * a);
        assert!(
            (u[k] / want - 1.0).abs() < 1e-9,
            "plane {k}: {} vs {want}",
            u[k]
        );
    }
    let coupled = BeamSection {
        product_of_inertia: 1e-12,
        ..s
    };
    let u = tip(
        &coupled,
        &BeamEnds::default(),
        b,
        v,
        [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
    );
    let euler = l.powi(3) / (3.0 * e * s.i1);
    assert!((u[1] / euler - 1.0).abs() < 1e-3, "{} vs {euler}", u[1]);
}

/// A section with I12 = 1.5e-8 m⁴ gives the stiffness of its principal section (the
/// eigenvalues of [[I1, I12], [I12, I2]]) turned to its principal axes, to 1e-9.
#[test]
fn product_of_inertia_is_the_principal_section_turned() {
    let s = BeamSection {
        product_of_inertia: 1.5e-8,
        ..section()
    };
    let (i1, i2, i12) = (s.i1, s.i2, s.product_of_inertia);
    let alpha = 0.5 * (2.0 * i12).atan2(i1 - i2);
    let (c, sn) = (alpha.cos(), alpha.sin());
    let principal = BeamSection {
        i1: i1 * c * c + 2.0 * i12 * sn * c + i2 * sn * sn,
        i2: i1 * sn * sn - 2.0 * i12 * sn * c + i2 * c * c,
        product_of_inertia: 0.0,
        ..s
    };
    let (b, v) = ([0.2, 0.5, -0.1], [0.3, -0.2, 1.0]);
    let axes = BeamAxes::new([0.0; 3], b, v).unwrap();
    let [_, y, z] = axes.rows;
    let turned = [0, 1, 2].map(|k| c * y[k] + sn * z[k]);
    let (k, _) =
        beam_matrices([0.0; 3], b, v, &s, &BeamEnds::default(), MassMatrix::Lumped).unwrap();
    let (kp, _) = beam_matrices(
        [0.0; 3],
        b,
        turned,
        &principal,
        &BeamEnds::default(),
        MassMatrix::Lumped,
    )
    .unwrap();
    let scale = kp.abs().max();
    assert!(
        (k - kp).abs().max() < 1e-9 * scale,
        "{}",
        (k - kp).abs().max() / scale
    );
}

/// NSM = 0.4 kg/m on the section: every translation carries (ρA + NSM) L, both mass kinds, and
/// a massless section with only NSM still has its mass.
#[test]
fn nonstructural_mass_adds_to_the_translations() {
    for density in [2700.0, 0.0] {
        let s = BeamSection {
            nonstructural_mass: 0.4,
            density,
            ..section()
        };
        let l = 0.7;
        let want = (density * s.area + 0.4) * l;
        for kind in [MassMatrix::Consistent, MassMatrix::Lumped] {
            let (_, m) = beam_matrices(
                [0.0; 3],
                [0.0, l, 0.0],
                [1.0, 0.0, 0.0],
                &s,
                &BeamEnds::default(),
                kind,
            )
            .unwrap();
            for t in 0..3 {
                let total: f64 = [t, 6 + t]
                    .iter()
                    .flat_map(|&i| [t, 6 + t].map(|j| m[(i, j)]))
                    .sum();
                assert!(
                    (total / want - 1.0).abs() < 1e-12,
                    "{kind:?}: {total} vs {want}"
                );
            }
        }
    }
}

/// Releasing the torsion at both ends frees a rigid rotation: refused, naming the pin flags.
#[test]
fn pins_that_free_a_rigid_motion_are_refused() {
    let mut ends = BeamEnds::default();
    ends.released[0][3] = true;
    ends.released[1][3] = true;
    let e = beam_matrices(
        [0.0; 3],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        &section(),
        &ends,
        MassMatrix::Lumped,
    )
    .unwrap_err();
    assert!(e.to_string().contains("pin flags"), "{e}");
}

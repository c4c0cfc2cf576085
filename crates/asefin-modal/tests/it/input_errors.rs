//! Bad input: each is a clear error naming the key; nothing panics.

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_modal::{
    FinStructure, Material, MeshSpec, ModalError, PointMass, RootAttachment, Shaft, Thickness,
};
use common::{aluminium, reference_planform};

fn build(
    planform: asefin_modal::Planform,
    material: Material,
    thickness: Thickness,
    mesh: MeshSpec,
    shaft: Option<Shaft>,
    point_masses: &[PointMass],
) -> Result<FinStructure, ModalError> {
    FinStructure::new(
        planform,
        material,
        thickness,
        mesh,
        shaft,
        point_masses,
        0.08,
    )
}

fn ok_shaft() -> Shaft {
    Shaft {
        torsional_stiffness: 1000.0,
        bending_stiffness: Some(3000.0),
        translational_stiffness: None,
        inertia: 0.0,
        attachment: RootAttachment::AroundHinge { length: 0.05 },
    }
}

fn expect_key(result: Result<FinStructure, ModalError>, key: &str) {
    let err = result.unwrap_err();
    assert!(
        err.to_string().contains(key),
        "error `{err}` does not name `{key}`"
    );
}

/// Zero or negative dimensions name `fin.*`.
#[test]
fn zero_or_negative_dimensions() {
    let m = MeshSpec::default();
    for (key, edit) in [
        ("fin.root_chord", 0usize),
        ("fin.tip_chord", 1),
        ("fin.span", 2),
    ] {
        let mut p = reference_planform();
        match edit {
            0 => p.root_chord = 0.0,
            1 => p.tip_chord = -0.05,
            _ => p.span = 0.0,
        }
        expect_key(
            build(p, aluminium(), Thickness::Uniform(0.006), m, None, &[]),
            key,
        );
    }
    expect_key(
        build(
            reference_planform(),
            aluminium(),
            Thickness::Uniform(0.0),
            m,
            None,
            &[],
        ),
        "fin.thickness",
    );
}

/// Poisson ratio ≥ 0.5 (and ≤ −1) names `material.poisson`.
#[test]
fn poisson_out_of_range() {
    for nu in [0.5, 0.7, -1.0] {
        let mat = Material {
            poisson: nu,
            ..aluminium()
        };
        expect_key(
            build(
                reference_planform(),
                mat,
                Thickness::Uniform(0.006),
                MeshSpec::default(),
                None,
                &[],
            ),
            "material.poisson",
        );
    }
}

/// Zero elements names `mesh.chordwise` / `mesh.spanwise`.
#[test]
fn zero_elements() {
    for (chordwise, spanwise, key) in [(0, 3, "mesh.chordwise"), (3, 0, "mesh.spanwise")] {
        expect_key(
            build(
                reference_planform(),
                aluminium(),
                Thickness::Uniform(0.006),
                MeshSpec {
                    chordwise,
                    spanwise,
                },
                None,
                &[],
            ),
            key,
        );
    }
}

/// A point mass on a grid that does not exist names `point_masses[i].grid`.
#[test]
fn bad_point_mass_grid() {
    let point = |grid: usize, mass: f64| PointMass {
        grid,
        mass,
        ixx: 0.0,
        iyy: 0.0,
    };
    let with_masses = |pm: &[PointMass]| {
        build(
            reference_planform(),
            aluminium(),
            Thickness::Uniform(0.006),
            MeshSpec::default(),
            None,
            pm,
        )
    };
    let err = with_masses(&[point(1, 0.1), point(57, 0.1)]).unwrap_err();
    assert!(
        matches!(
            err,
            ModalError::UnknownGrid {
                grid: 57,
                max_grid: 56,
                ..
            }
        ),
        "{err:?}"
    );
    assert!(err.to_string().contains("point_masses[1].grid"));
    // One bad point mass (grid, mass) on the reference fin: the error names its key.
    for (grid, mass, key) in [
        (0, 0.1, "point_masses[0].grid"),
        (3, -0.1, "point_masses[0].mass"),
    ] {
        expect_key(with_masses(&[point(grid, mass)]), key);
    }
}

/// Shaft parameters and the attachment name `shaft.*`.
#[test]
fn bad_shaft() {
    let t = || Thickness::Uniform(0.006);
    let m = MeshSpec::default();
    let s = Shaft {
        torsional_stiffness: 0.0,
        ..ok_shaft()
    };
    expect_key(
        build(reference_planform(), aluminium(), t(), m, Some(s), &[]),
        "shaft.torsional_stiffness",
    );
    let s = Shaft {
        bending_stiffness: Some(-1.0),
        ..ok_shaft()
    };
    expect_key(
        build(reference_planform(), aluminium(), t(), m, Some(s), &[]),
        "shaft.bending_stiffness",
    );
    let s = Shaft {
        inertia: -1.0,
        ..ok_shaft()
    };
    expect_key(
        build(reference_planform(), aluminium(), t(), m, Some(s), &[]),
        "shaft.inertia",
    );
    // Root grids of the 6-element root chord are 33 mm apart; 1 mm around x_h = 0.08 hits none.
    let s = Shaft {
        attachment: RootAttachment::AroundHinge { length: 0.001 },
        ..ok_shaft()
    };
    expect_key(
        build(reference_planform(), aluminium(), t(), m, Some(s), &[]),
        "shaft.attachment_length",
    );
}

/// Modal count and damping ratio name `modes.*`.
#[test]
fn bad_modes_request() {
    let fin = build(
        reference_planform(),
        aluminium(),
        Thickness::Uniform(0.006),
        MeshSpec {
            chordwise: 1,
            spanwise: 1,
        },
        None,
        &[],
    )
    .unwrap();
    assert!(
        fin.modal_model(7, 0.02)
            .unwrap_err()
            .to_string()
            .contains("modes.count")
    );
    assert!(
        fin.modal_model(2, -0.1)
            .unwrap_err()
            .to_string()
            .contains("modes.damping_ratio")
    );
    assert!(
        fin.modal_model(2, 1.0)
            .unwrap_err()
            .to_string()
            .contains("modes.damping_ratio")
    );
    assert_eq!(fin.modal_model(6, 0.0).unwrap().elastic_count(), 6);
}

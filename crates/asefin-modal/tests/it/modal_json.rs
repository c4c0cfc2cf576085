//! Modal JSON export → import (the Nastran/other-code import path) and its validation errors.

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_modal::{MeshSpec, ModalError, ModalModel, RootAttachment, Shaft, Thickness};
use common::reference_like_fin;
use serde_json::Value;

fn model() -> ModalModel {
    let shaft = Shaft {
        torsional_stiffness: 1500.0,
        bending_stiffness: Some(4000.0),
        translational_stiffness: Some(1e7),
        inertia: 1e-5,
        attachment: RootAttachment::AroundHinge { length: 0.05 },
    };
    reference_like_fin(
        Thickness::Uniform(0.006),
        MeshSpec {
            chordwise: 4,
            spanwise: 3,
        },
        Some(shaft),
        &[],
    )
    .modal_model(4, 0.02)
    .unwrap()
}

fn json_value(m: &ModalModel) -> Value {
    serde_json::from_str(&m.to_json_string().unwrap()).unwrap()
}

fn import(v: &Value) -> Result<ModalModel, ModalError> {
    ModalModel::from_json_str(&serde_json::to_string(v).unwrap())
}

type Edit = Box<dyn Fn(&mut Value)>;

fn field_of(err: &ModalError) -> String {
    match err {
        ModalError::InvalidModalData { field, .. } => field.clone(),
        other => panic!("expected InvalidModalData, got {other:?}"),
    }
}

/// Export → import gives bit-identical modal matrices, shapes and metadata.
#[test]
fn export_import_round_trip_is_identical() {
    let m = model();
    let text = m.to_json_string().unwrap();
    let back = ModalModel::from_json_str(&text).unwrap();
    assert_eq!(back, m);
    assert_eq!(back.modal_mass(), m.modal_mass());
    assert_eq!(back.modal_stiffness(), m.modal_stiffness());
    assert_eq!(back.modal_damping(), m.modal_damping());
    assert_eq!(back.shape_w(), m.shape_w());
    assert_eq!(back.shape_dw_dx(), m.shape_dw_dx());
    assert_eq!(back.root_rotation(), m.root_rotation());
    assert_eq!(back.to_json_string().unwrap(), text);
    // serde on the model itself goes through the same validation.
    let via_serde: ModalModel = serde_json::from_str(&text).unwrap();
    assert_eq!(via_serde, m);
}

/// A file whose hinge mode is not column 0 is presented in canonical order (hinge first).
#[test]
fn hinge_column_other_than_zero_is_reordered() {
    let m = model();
    let mut v = json_value(&m);
    let n = m.elastic_count() + 1;
    // Move the hinge column to the end: permutation p(new) = old.
    let p: Vec<usize> = (1..n).chain(std::iter::once(0)).collect();
    for key in ["mass", "stiffness", "damping"] {
        let rows = v[key].clone();
        v[key] = Value::Array(
            (0..n)
                .map(|i| Value::Array((0..n).map(|j| rows[p[i]][p[j]].clone()).collect()))
                .collect(),
        );
    }
    let names = v["mode_names"].clone();
    v["mode_names"] = Value::Array(p.iter().map(|&k| names[k].clone()).collect());
    for s in v["shapes"].as_array_mut().unwrap() {
        for key in ["w", "dw_dx", "dw_dy"] {
            let old = s[key].clone();
            s[key] = Value::Array(p.iter().map(|&k| old[k].clone()).collect());
        }
    }
    v["hinge_mode"] = Value::from(n - 1);
    let moved = import(&v).unwrap();
    assert_eq!(moved.modal_mass(), m.modal_mass());
    assert_eq!(moved.shape_w(), m.shape_w());
    assert_eq!(moved.m_cc(), m.m_cc());
    assert_eq!(moved.mode_names()[0], "hinge");
}

/// Malformed JSON and missing/unknown keys are `Json` errors with the line and the key.
#[test]
fn malformed_json_is_reported_with_position_and_key() {
    let err = ModalModel::from_json_str("{ \"schema\": ").unwrap_err();
    assert!(matches!(err, ModalError::Json { line: 1, .. }), "{err:?}");
    let mut v = json_value(&model());
    v.as_object_mut().unwrap().remove("mass");
    let err = import(&v).unwrap_err();
    assert!(err.to_string().contains("missing field `mass`"), "{err}");
    let mut v = json_value(&model());
    v["masses"] = Value::from(1.0);
    let err = import(&v).unwrap_err();
    assert!(err.to_string().contains("unknown field `masses`"), "{err}");
    let mut v = json_value(&model());
    v["hinge_x"] = Value::from("zero");
    assert!(matches!(import(&v).unwrap_err(), ModalError::Json { .. }));
}

/// Each inconsistency is an `InvalidModalData` error naming the field.
#[test]
fn inconsistent_modal_data_names_the_field() {
    let base = json_value(&model());
    let cases: Vec<(&str, Edit)> = vec![
        (
            "schema",
            Box::new(|v| v["schema"] = Value::from("nastran-op2")),
        ),
        (
            "stiffness",
            Box::new(|v| {
                v["stiffness"][0][2] = Value::from(5.0);
                v["stiffness"][2][0] = Value::from(5.0);
            }),
        ),
        (
            "damping",
            Box::new(|v| {
                v["damping"][1][0] = Value::from(0.5);
                v["damping"][0][1] = Value::from(0.5);
            }),
        ),
        ("mass", Box::new(|v| v["mass"][1][2] = Value::from(0.3))), // asymmetric
        ("mass", Box::new(|v| v["mass"][1][1] = Value::from(-1.0))), // not positive definite
        (
            "mass",
            Box::new(|v| {
                let rows = v["mass"].as_array_mut().unwrap();
                rows.pop();
            }),
        ),
        ("hinge_mode", Box::new(|v| v["hinge_mode"] = Value::from(9))),
        (
            "shapes[3].w",
            Box::new(|v| {
                v["shapes"][3]["w"].as_array_mut().unwrap().pop();
            }),
        ),
        (
            "shapes[2].grid",
            Box::new(|v| v["shapes"][2]["grid"] = Value::from(99)),
        ),
        (
            "shapes",
            Box::new(|v| {
                v["shapes"].as_array_mut().unwrap().pop();
            }),
        ),
        (
            "grids[1].id",
            Box::new(|v| v["grids"][1]["id"] = Value::from(1)),
        ),
        (
            "root_rotation",
            Box::new(|v| {
                v["root_rotation"].as_array_mut().unwrap().pop();
            }),
        ),
        (
            "elastic_frequencies_hz",
            Box::new(|v| v["elastic_frequencies_hz"][0] = Value::from(-3.0)),
        ),
        (
            "total_mass",
            Box::new(|v| v["total_mass"] = Value::from(-1.0)),
        ),
        (
            "elements[0].grids",
            Box::new(|v| v["elements"][0]["grids"][0] = Value::from(1000)),
        ),
    ];
    for (field, edit) in cases {
        let mut v = base.clone();
        edit(&mut v);
        let err = import(&v).unwrap_err();
        assert_eq!(field_of(&err), field, "{err}");
        assert!(err.to_string().contains(field));
    }
    // Elements are optional (a Nastran import need not give them).
    let mut v = base.clone();
    v.as_object_mut().unwrap().remove("elements");
    assert!(import(&v).unwrap().element_grid_indices().is_empty());
}

/// Values JSON text cannot carry (NaN, ∞) reach `TryFrom<ModalModelFile>` from other serde
/// formats or from code: each is refused naming the field, as are a negative modal stiffness
/// or damping on the diagonal.
#[test]
fn non_finite_and_out_of_range_values_name_the_field() {
    let base = model().file().clone();
    type FileEdit = Box<dyn Fn(&mut asefin_modal::ModalModelFile)>;
    let cases: Vec<(&str, FileEdit)> = vec![
        ("mass", Box::new(|f| f.mass[1][1] = f64::NAN)),
        ("stiffness", Box::new(|f| f.stiffness[2][2] = f64::INFINITY)),
        ("damping", Box::new(|f| f.damping[1][1] = f64::NEG_INFINITY)),
        ("stiffness", Box::new(|f| f.stiffness[2][2] = -1.0)),
        ("damping", Box::new(|f| f.damping[3][3] = -1.0)),
        (
            "elastic_frequencies_hz",
            Box::new(|f| f.elastic_frequencies_hz[0] = f64::NAN),
        ),
        ("total_mass", Box::new(|f| f.total_mass = f64::INFINITY)),
        ("hinge_x", Box::new(|f| f.hinge_x = f64::NAN)),
        ("grids[2]", Box::new(|f| f.grids[2].y = f64::NAN)),
        (
            "shapes[1].dw_dy",
            Box::new(|f| f.shapes[1].dw_dy[0] = f64::NAN),
        ),
        (
            "root_rotation",
            Box::new(|f| f.root_rotation[0] = f64::INFINITY),
        ),
    ];
    for (field, edit) in cases {
        let mut f = base.clone();
        edit(&mut f);
        let err = ModalModel::try_from(f).unwrap_err();
        assert_eq!(field_of(&err), field, "{err}");
    }
}

/// A model of generalized matrices alone (Nastran's M, K, B; no grids, no shapes): its JSON
/// reads back to the same model, its frequencies are √(K_jj/M_jj)/2π of the elastic columns
/// wherever the hinge column stands, and a matrix of the wrong order is refused by name.
#[test]
fn a_model_without_geometry_round_trips_and_names_a_wrong_matrix() {
    use asefin_core::Mat;
    use asefin_modal::GeneralizedMatrices;
    let diag = |v: &[f64]| Mat::from_fn(v.len(), v.len(), |i, j| if i == j { v[i] } else { 0.0 });
    let (m1, k1, m2, k2) = (2.0, 800.0, 0.5, 4.5e4);
    let matrices = GeneralizedMatrices {
        mode_names: vec!["bending".into(), "hinge".into(), "torsion".into()],
        mass: diag(&[m1, 3.0, m2]),
        stiffness: diag(&[k1, 0.0, k2]),
        damping: diag(&[0.1, 0.0, 0.2]),
        hinge_mode: 1,
        total_mass: 0.0,
    };
    let m = ModalModel::from_generalized(matrices.clone()).unwrap();
    let tau = 2.0 * std::f64::consts::PI;
    let expected = [(k1 / m1).sqrt() / tau, (k2 / m2).sqrt() / tau];
    assert_eq!(m.elastic_frequencies_hz(), expected);
    assert_eq!(m.mode_names(), ["hinge", "bending", "torsion"]);
    assert!(m.grid_ids().is_empty() && m.shape_w().nrows() == 0);
    let back = ModalModel::from_json_str(&m.to_json_string().unwrap()).unwrap();
    assert_eq!(back, m);
    assert_eq!(back.modal_stiffness(), m.modal_stiffness());
    let wrong = GeneralizedMatrices {
        damping: Mat::zeros(2, 2),
        ..matrices
    };
    assert_eq!(
        field_of(&ModalModel::from_generalized(wrong).unwrap_err()),
        "damping"
    );
}

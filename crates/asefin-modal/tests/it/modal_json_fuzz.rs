//! Fuzz-style robustness of the modal JSON import (issue 14): a valid file written by
//! `ModalModel::to_json_string` (a 2 × 2 mesh on a shaft, 2 elastic modes) is mutated (a key
//! dropped or duplicated, a value's type changed, a number set to an extreme or a
//! non-finite token, the text truncated at a random byte) and `ModalModel::from_json_str`
//! must never panic and every error must name a field or say where the JSON is malformed.

#![allow(clippy::unwrap_used)]

use crate::common;

use asefin_modal::{MeshSpec, ModalError, ModalModel, RootAttachment, Shaft, Thickness};
use common::reference_like_fin;
use proptest::prelude::*;
use serde_json::Value;
use std::sync::OnceLock;

/// The valid modal JSON of a tiny model, parsed once.
fn base() -> &'static Value {
    static BASE: OnceLock<Value> = OnceLock::new();
    BASE.get_or_init(|| {
        let shaft = Shaft {
            torsional_stiffness: 500.0,
            bending_stiffness: Some(4000.0),
            translational_stiffness: None,
            inertia: 1e-5,
            attachment: RootAttachment::WholeRootChord,
        };
        let model = reference_like_fin(
            Thickness::Uniform(0.004),
            MeshSpec {
                chordwise: 2,
                spanwise: 2,
            },
            Some(shaft),
            &[],
        )
        .modal_model(2, 0.02)
        .unwrap();
        serde_json::from_str(&model.to_json_string().unwrap()).unwrap()
    })
}

/// Every node of `v` as a path of object keys / array indices.
fn paths(v: &Value, prefix: &mut Vec<PathStep>, out: &mut Vec<Vec<PathStep>>) {
    out.push(prefix.clone());
    match v {
        Value::Object(map) => {
            for (k, child) in map {
                prefix.push(PathStep::Key(k.clone()));
                paths(child, prefix, out);
                prefix.pop();
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                prefix.push(PathStep::Index(i));
                paths(child, prefix, out);
                prefix.pop();
            }
        }
        _ => {}
    }
}

#[derive(Debug, Clone, PartialEq)]
enum PathStep {
    Key(String),
    Index(usize),
}

fn node_mut<'a>(v: &'a mut Value, path: &[PathStep]) -> &'a mut Value {
    path.iter().fold(v, |node, step| match step {
        PathStep::Key(k) => &mut node[k.as_str()],
        PathStep::Index(i) => &mut node[*i],
    })
}

/// JSON text of `v` with the object at `dup` (if any) writing its first key twice.
fn write(v: &Value, path: &mut Vec<PathStep>, dup: Option<&[PathStep]>, out: &mut String) {
    match v {
        Value::Object(map) => {
            out.push('{');
            let mut first = true;
            if dup == Some(path.as_slice())
                && let Some((k, child)) = map.iter().next()
            {
                out.push_str(&serde_json::to_string(k).unwrap());
                out.push(':');
                path.push(PathStep::Key(k.clone()));
                write(child, path, dup, out);
                path.pop();
                first = false;
            }
            for (k, child) in map {
                if !first {
                    out.push(',');
                }
                first = false;
                out.push_str(&serde_json::to_string(k).unwrap());
                out.push(':');
                path.push(PathStep::Key(k.clone()));
                write(child, path, dup, out);
                path.pop();
            }
            out.push('}');
        }
        Value::Array(items) => {
            out.push('[');
            for (i, child) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                path.push(PathStep::Index(i));
                write(child, path, dup, out);
                path.pop();
            }
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}

/// A mutation of the valid file: `node` picks the node (modulo the node count).
#[derive(Debug, Clone)]
enum Mutation {
    Drop { node: usize },
    Duplicate { node: usize },
    Retype { node: usize, to: usize },
    Number { node: usize, value: usize },
    Token { node: usize, token: usize },
    Truncate { at: usize },
}

const REPLACEMENTS: [&str; 7] = [
    "\"text\"",
    "true",
    "null",
    "{}",
    "[]",
    "[1.0, 2.0]",
    "{\"x\": 1}",
];
const NUMBERS: [f64; 8] = [1e308, -1e308, 0.0, -1.0, 1e-308, -0.0, 3.5, 1e15];
const TOKENS: [&str; 5] = [
    "NaN",
    "Infinity",
    "-Infinity",
    "1e400",
    "18446744073709551616",
];
/// Stands in for a raw token in the Value tree; replaced in the text after writing.
const MARK: &str = "__fuzz_token__";

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<usize>().prop_map(|node| Mutation::Drop { node }),
        any::<usize>().prop_map(|node| Mutation::Duplicate { node }),
        (any::<usize>(), 0..REPLACEMENTS.len())
            .prop_map(|(node, to)| Mutation::Retype { node, to }),
        (any::<usize>(), 0..NUMBERS.len())
            .prop_map(|(node, value)| Mutation::Number { node, value }),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(node, token)| Mutation::Token { node, token }),
        any::<usize>().prop_map(|at| Mutation::Truncate { at }),
    ]
}

/// The mutated JSON text.
fn apply(m: &Mutation) -> String {
    let mut v = base().clone();
    let mut all = Vec::new();
    paths(&v, &mut Vec::new(), &mut all);
    let pick = |n: usize| all[n % all.len()].clone();
    let mut dup = None;
    let mut token = None;
    match m {
        Mutation::Drop { node } => {
            let p = pick(*node);
            if let Some((last, parent)) = p.split_last() {
                match (node_mut(&mut v, parent), last) {
                    (Value::Object(map), PathStep::Key(k)) => {
                        map.remove(k);
                    }
                    (Value::Array(items), PathStep::Index(i)) => {
                        items.remove(*i);
                    }
                    _ => {}
                }
            }
        }
        Mutation::Duplicate { node } => {
            // The nearest object at or above the node writes its first key twice.
            let mut p = pick(*node);
            while !node_mut(&mut v, &p).is_object() {
                p.pop();
            }
            dup = Some(p);
        }
        Mutation::Retype { node, to } => {
            *node_mut(&mut v, &pick(*node)) = serde_json::from_str(REPLACEMENTS[*to]).unwrap();
        }
        Mutation::Number { node, value } => {
            *node_mut(&mut v, &pick(*node)) = Value::from(NUMBERS[*value]);
        }
        Mutation::Token { node, token: t } => {
            *node_mut(&mut v, &pick(*node)) = Value::from(MARK);
            token = Some(TOKENS[*t]);
        }
        Mutation::Truncate { at } => {
            let text = serde_json::to_string_pretty(&v).unwrap();
            let mut cut = at % (text.len() + 1);
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            return text[..cut].to_string();
        }
    }
    let mut text = String::new();
    write(&v, &mut Vec::new(), dup.as_deref(), &mut text);
    match token {
        Some(t) => text.replace(&format!("\"{MARK}\""), t),
        None => text,
    }
}

/// An error says which field, or where the text is malformed.
fn assert_clear(err: &ModalError, text: &str) {
    match err {
        ModalError::Json {
            line,
            column,
            message,
        } => {
            // Column 0 is serde_json's "end of an empty line" (text truncated after '\n').
            assert!(*line >= 1 || text.trim().is_empty(), "{err} ({column})");
            let rendered = err.to_string();
            assert!(
                rendered.contains("line") && rendered.contains("column"),
                "{rendered}"
            );
            assert!(!message.is_empty());
        }
        ModalError::InvalidModalData { field, reason } => {
            assert!(!field.is_empty() && !reason.is_empty(), "{err:?}");
            assert!(err.to_string().contains(field.as_str()));
        }
        other => panic!("error names no field: {other:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Never a panic; every error names a field or a line and column.
    #[test]
    fn mutated_modal_json_is_imported_or_refused_clearly(m in mutation()) {
        let text = apply(&m);
        match ModalModel::from_json_str(&text) {
            Ok(model) => {
                // Whatever was accepted is a consistent model: M positive definite, lengths right.
                prop_assert!(model.m_cc() > 0.0);
                prop_assert_eq!(model.shape_w().ncols(), model.elastic_count() + 1);
            }
            Err(err) => assert_clear(&err, &text),
        }
    }
}

/// The data errors of typed values name the field path as well as the position.
#[test]
fn wrong_types_name_the_field_path() {
    let mut v = base().clone();
    v["shapes"][2]["dw_dx"][1] = Value::from("steep");
    let err = ModalModel::from_json_str(&v.to_string()).unwrap_err();
    assert!(err.to_string().contains("`shapes[2].dw_dx[1]`"), "{err}");
    let mut v = base().clone();
    v["hinge_mode"] = Value::from(-1);
    let err = ModalModel::from_json_str(&v.to_string()).unwrap_err();
    assert!(err.to_string().contains("`hinge_mode`"), "{err}");
    let text = v.to_string().replace("-1", "1e400");
    let err = ModalModel::from_json_str(&text).unwrap_err();
    assert!(matches!(err, ModalError::Json { line: 1, .. }), "{err}");
    let mut text = String::new();
    write(base(), &mut Vec::new(), Some(&[]), &mut text);
    let err = ModalModel::from_json_str(&text).unwrap_err();
    assert!(err.to_string().contains("duplicate field"), "{err}");
    // Each mutation kind once, by hand, as a sanity check of the generator.
    for m in [
        Mutation::Drop { node: 1 },
        Mutation::Token { node: 7, token: 0 },
        Mutation::Truncate { at: 100 },
        Mutation::Number { node: 40, value: 0 },
    ] {
        let text = apply(&m);
        if let Err(err) = ModalModel::from_json_str(&text) {
            assert_clear(&err, &text);
        }
    }
}

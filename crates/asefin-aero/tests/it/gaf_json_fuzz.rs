//! The GAF JSON reader on malformed input (issue 14): every bad file is an error naming the
//! field at fault (or, for text that is not JSON, the line and column), never a panic.
//! One case per category, then a proptest fuzz that mutates a valid file (drop, duplicate or
//! add a key, change a value's type, set a number to an extreme or non-finite value, truncate).
#![allow(clippy::unwrap_used)]

use asefin_aero::GafTable;
use asefin_core::{Mat, c64};
use proptest::prelude::*;
use serde_json::{Value, json};

/// A valid 2-mode, 3-k table.
fn table() -> GafTable {
    GafTable {
        mach: 0.5,
        reference_semichord: 0.1,
        reduced_frequencies: vec![0.0, 0.5, 1.0],
        mode_names: vec!["hinge".into(), "elastic 1".into()],
        matrices: (0..3)
            .map(|l| {
                Mat::from_fn(2, 2, |i, j| {
                    c64::new(1.0 + (i + 2 * j) as f64, 0.1 * l as f64 - 0.05 * i as f64)
                })
            })
            .collect(),
    }
}

fn valid_text() -> String {
    table().to_json_string()
}

fn error_of(text: &str) -> String {
    match GafTable::from_json_str(text) {
        Ok(t) => panic!("accepted {t:?} from {text}"),
        Err(e) => e.to_string(),
    }
}

fn with(pointer: &str, value: Value) -> String {
    let mut v: Value = serde_json::from_str(&valid_text()).unwrap();
    *v.pointer_mut(pointer).unwrap() = value;
    error_of(&v.to_string())
}

fn without(key: &str) -> String {
    let mut v: Value = serde_json::from_str(&valid_text()).unwrap();
    v.as_object_mut().unwrap().remove(key);
    error_of(&v.to_string())
}

/// Whether a message names a field of the file or gives a line and column.
fn names_field_or_position(message: &str) -> bool {
    const FIELDS: [&str; 7] = [
        "`format`",
        "`version`",
        "`mach`",
        "`reference_semichord`",
        "`reduced_frequencies",
        "`mode_names",
        "`matrices",
    ];
    FIELDS.iter().any(|f| message.contains(f))
        || (message.contains(" line ") && message.contains(" column "))
        || message.contains("expected an object with the fields")
}

/// One case per category, with the message it must give.
#[test]
fn each_malformed_category_names_its_field() {
    assert!(GafTable::from_json_str(&valid_text()).is_ok());
    let cases = [
        // Missing fields, wrong types.
        (without("mach"), "`mach`: missing"),
        (without("matrices"), "`matrices`: missing"),
        (
            with("/mach", json!("0.5")),
            "`mach`: expected a number, found a string",
        ),
        (
            with("/version", json!(1.5)),
            "`version`: expected the integer 1",
        ),
        (
            with("/mode_names/1", json!(3)),
            "`mode_names[1]`: expected a string",
        ),
        (
            with("/reduced_frequencies", json!({})),
            "`reduced_frequencies`: expected an array",
        ),
        (
            with("/reduced_frequencies/2", json!(null)),
            "`reduced_frequencies[2]`: expected a number",
        ),
        (
            with("/matrices/1/0/1", json!([1.0])),
            "`matrices[1][0][1]`: expected [re, im]",
        ),
        (
            with("/matrices/2/1", json!("row")),
            "`matrices[2][1]`: expected an array of [re, im]",
        ),
        // Shapes.
        (
            with("/matrices/0/1", json!([[1.0, 0.0]])),
            "`matrices[0][1]`: 1 entries, expected 2",
        ),
        (
            with("/matrices/1", json!([[[1.0, 0.0], [2.0, 0.0]]])),
            "`matrices[1]`: 1 rows, expected 2",
        ),
        (
            with("/reduced_frequencies", json!([0.0, 0.5])),
            "`matrices`: 3 matrices for 2 reduced",
        ),
        (
            with("/mode_names", json!(["hinge"])),
            "`matrices[0]`: 2 rows, expected 1",
        ),
        (
            with("/mode_names", json!([])),
            "`matrices[0]`: 2 rows, expected 0",
        ),
        // Values.
        (
            with("/reduced_frequencies/0", json!(-0.1)),
            "`reduced_frequencies[0]`: -0.1, expected a finite k >= 0",
        ),
        (
            with("/reduced_frequencies/2", json!(0.5)),
            "`reduced_frequencies[2]`: 0.5 does not exceed",
        ),
        (
            with("/reduced_frequencies/2", json!(0.2)),
            "`reduced_frequencies[2]`: 0.2 does not exceed",
        ),
        (
            with("/reference_semichord", json!(-0.1)),
            "`reference_semichord`: -0.1 m, expected a finite length > 0",
        ),
        (
            with("/mach", json!(-0.5)),
            "`mach`: -0.5, expected a finite Mach number >= 0",
        ),
        (with("/format", json!("nastran")), "`format`: \"nastran\""),
        (with("/version", json!(2)), "`version`: 2, expected 1"),
    ];
    for (message, expected) in &cases {
        assert!(message.contains(expected), "{message:?} lacks {expected:?}");
    }
    // Unknown and duplicated fields, text that is not JSON.
    let text = valid_text();
    for (bad, expected) in [
        (
            text.replacen('{', "{\"stiffness\": 1,", 1),
            "`stiffness`: unknown field",
        ),
        (
            text.replacen('{', "{\"matrices\": 0,", 1),
            "duplicate field `matrices`",
        ),
        (
            text.replacen('{', "{\"mach\": 0.3,", 1),
            "duplicate field `mach`",
        ),
        (
            text.replacen("0.5,", "1e999,", 1),
            "number out of range at line",
        ),
    ] {
        let e = error_of(&bad);
        assert!(e.contains(expected), "{e}");
    }
    let nan = text.replacen("0.5,", "NaN,", 1);
    assert!(
        names_field_or_position(&error_of(&nan)),
        "{}",
        error_of(&nan)
    );
    let cut = &text[..text.len() / 2];
    assert!(
        error_of(cut).contains("EOF while parsing"),
        "{}",
        error_of(cut)
    );
    assert!(error_of("[1, 2]").contains("expected an object with the fields format"));
    assert!(names_field_or_position(&error_of("")));
    // The check can fail: a message with neither a field nor a position.
    assert!(!names_field_or_position(
        "GAF table JSON: invalid type: string"
    ));
}

/// All paths (JSON pointers) of the nodes of `v`.
fn pointers(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                pointers(x, format!("{at}/{k}"), out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                pointers(x, format!("{at}/{i}"), out);
            }
        }
        _ => {}
    }
    out.push(at);
}

/// A mutation of the valid file.
#[derive(Debug, Clone)]
enum Mutation {
    /// Remove a top-level key.
    Drop(prop::sample::Index),
    /// Repeat a top-level key (with the value `0`) at the start of the object.
    Duplicate(prop::sample::Index),
    /// Replace any node by a value of some other type or an extreme number.
    Replace(prop::sample::Index, Value),
    /// Replace any node by a non-finite or out-of-range literal (not JSON).
    Literal(prop::sample::Index, &'static str),
    /// Cut the text at a byte.
    Truncate(prop::sample::Index),
}

fn replacement() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        Just(json!(true)),
        Just(json!("text")),
        Just(json!([])),
        Just(json!({})),
        Just(json!([1.0, 2.0, 3.0])),
        prop::sample::select(vec![
            f64::MAX,
            -f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            0.0,
            -0.0,
            -1.0,
            1e300,
            4_294_967_296.0,
        ])
        .prop_map(|x| json!(x)),
        any::<i64>().prop_map(|x| json!(x)),
        any::<u64>().prop_map(|x| json!(x)),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<prop::sample::Index>().prop_map(Mutation::Drop),
        any::<prop::sample::Index>().prop_map(Mutation::Duplicate),
        (any::<prop::sample::Index>(), replacement()).prop_map(|(i, v)| Mutation::Replace(i, v)),
        (
            any::<prop::sample::Index>(),
            prop::sample::select(vec![
                "NaN",
                "Infinity",
                "-Infinity",
                "1e999",
                "-1e999",
                "nan"
            ])
        )
            .prop_map(|(i, s)| Mutation::Literal(i, s)),
        any::<prop::sample::Index>().prop_map(Mutation::Truncate),
    ]
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut v: Value = serde_json::from_str(text).unwrap();
    let keys: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
    let mut all = Vec::new();
    pointers(&v, String::new(), &mut all);
    // An object emptied by an earlier mutation has nothing left to pick (proptest's `Index`
    // panics on an empty collection): it stays as it is.
    let picks_a_key = matches!(m, Mutation::Drop(_) | Mutation::Duplicate(_));
    let picks_a_value = matches!(m, Mutation::Replace(..) | Mutation::Literal(..));
    if (picks_a_key && keys.is_empty()) || (picks_a_value && all.is_empty()) {
        return text.to_string();
    }
    match m {
        Mutation::Drop(i) => {
            v.as_object_mut().unwrap().remove(i.get(&keys));
            v.to_string()
        }
        Mutation::Duplicate(i) => text.replacen('{', &format!("{{\"{}\": 0,", i.get(&keys)), 1),
        Mutation::Replace(i, x) => {
            let at: &String = i.get(&all);
            *v.pointer_mut(at).unwrap() = x.clone();
            v.to_string()
        }
        Mutation::Literal(i, s) => {
            let at: &String = i.get(&all);
            *v.pointer_mut(at).unwrap() = json!("@@LITERAL@@");
            v.to_string().replace("\"@@LITERAL@@\"", s)
        }
        // The file is ASCII: every byte is a char boundary.
        Mutation::Truncate(i) => text[..i.index(text.len())].to_string(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]
    /// No mutation panics; every error names a field or a line and column; whatever is
    /// accepted is a valid table.
    #[test]
    fn mutated_gaf_json_never_panics(mutations in prop::collection::vec(mutation(), 1..3)) {
        let mut text = valid_text();
        for m in &mutations {
            // A mutation that made the text non-JSON ends the chain (it cannot be walked).
            if serde_json::from_str::<Value>(&text).map_or(true, |v| !v.is_object()) {
                break;
            }
            text = apply(&text, m);
        }
        match GafTable::from_json_str(&text) {
            Ok(t) => prop_assert!(t.validate().is_ok()),
            Err(e) => {
                let message = e.to_string();
                prop_assert!(names_field_or_position(&message), "{message} from {text}");
                prop_assert!(!message.contains('\n'), "{message}");
            }
        }
    }
}

//! Fuzz-style properties of the input readers: model and study files built by mutating valid
//! files (a line dropped or duplicated, a value replaced by another type, an extreme or
//! non-finite number, an unknown key, text truncated at any byte, stray bytes) never panic,
//! and every refusal is one line that names the file and either a location or a key.
#![allow(clippy::unwrap_used)]

use asefin::model::ModelFile;
use proptest::prelude::*;
use std::path::PathBuf;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// Replacement values: other types, extremes, non-finite numbers, empty.
const VALUES: [&str; 22] = [
    "\"text\"",
    "true",
    "[1.0, 2.0]",
    "[]",
    "{ a = 1 }",
    "1e308",
    "-1e308",
    "1e-300",
    "0",
    "0.0",
    "-0.0",
    "-1",
    "-1.5",
    "nan",
    "inf",
    "-inf",
    "18446744073709551615",
    "99999999999",
    "\"0.1\"",
    "1979-05-27",
    "",
    "=",
];

/// One mutation of a text file, by line (modulo the line count) or byte (modulo the length).
#[derive(Debug, Clone)]
enum Mutation {
    DropLine(usize),
    DuplicateLine(usize),
    ReplaceValue(usize, usize),
    UnknownKey(usize),
    Truncate(usize),
    StrayBytes(usize, String),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<usize>().prop_map(Mutation::DropLine),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), 0..VALUES.len()).prop_map(|(l, v)| Mutation::ReplaceValue(l, v)),
        any::<usize>().prop_map(Mutation::UnknownKey),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), "[\\[\\]={}\"#,.a-z0-9 \n]{1,6}")
            .prop_map(|(b, s)| Mutation::StrayBytes(b, s)),
    ]
}

fn apply(text: &str, mutations: &[Mutation]) -> String {
    let mut text = text.to_string();
    for m in mutations {
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        let n = lines.len().max(1);
        match m {
            Mutation::DropLine(l) => {
                if !lines.is_empty() {
                    lines.remove(l % n);
                }
            }
            Mutation::DuplicateLine(l) => {
                if let Some(line) = lines.get(l % n).cloned() {
                    lines.insert(l % n, line);
                }
            }
            Mutation::ReplaceValue(l, v) => {
                if let Some(line) = lines.get_mut(l % n)
                    && let Some((key, _)) = line.split_once('=')
                {
                    *line = format!("{key}= {}", VALUES[*v]);
                }
            }
            Mutation::UnknownKey(l) => {
                let at = (l % n).min(lines.len());
                lines.insert(at, "frobnication = 1.0".into());
            }
            Mutation::Truncate(b) => {
                let mut cut = b % (text.len() + 1);
                while !text.is_char_boundary(cut) {
                    cut -= 1;
                }
                text.truncate(cut);
                continue;
            }
            Mutation::StrayBytes(b, s) => {
                let mut at = b % (text.len() + 1);
                while !text.is_char_boundary(at) {
                    at -= 1;
                }
                text.insert_str(at, s);
                continue;
            }
        }
        text = lines.join("\n") + "\n";
    }
    text
}

/// Whether `message` is one line naming `file` and a location (`file:LINE:COL:`) or a key
/// (`file: key: …`).
fn is_located(message: &str, file: &str) -> bool {
    if message.contains('\n') || !message.starts_with(file) {
        return false;
    }
    let rest = &message[file.len()..];
    let located = rest
        .strip_prefix(':')
        .and_then(|r| r.split_once(':'))
        .is_some_and(|(line, _)| !line.is_empty() && line.bytes().all(|b| b.is_ascii_digit()));
    let keyed = rest
        .strip_prefix(": ")
        .and_then(|r| r.split_once(": "))
        .is_some_and(|(key, _)| {
            !key.is_empty()
                && key
                    .bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b"_.[]".contains(&b))
        });
    located || keyed
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 384, ..ProptestConfig::default() })]

    /// A mutated reference fin parses or is refused in one located line; a model that parses
    /// has a finite resource estimate.
    #[test]
    fn mutated_model_files_never_panic(mutations in proptest::collection::vec(mutation(), 1..4)) {
        let base = std::fs::read_to_string(fixtures().join("reference-fin.toml")).unwrap();
        let text = apply(&base, &mutations);
        match ModelFile::from_toml_str(&text, "fuzz.toml") {
            Ok(model) => {
                let cost = model.cost();
                prop_assert!(cost.bytes.is_finite() && cost.flops.is_finite());
                for w in model.warnings() {
                    prop_assert!(is_located(w, "fuzz.toml"), "warning: {w}");
                }
            }
            Err(e) => {
                let message = e.to_string();
                prop_assert!(is_located(&message, "fuzz.toml"), "{message}\n--- text:\n{text}");
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// A mutated study file is read (its points checked) or refused in one located line.
    #[test]
    fn mutated_study_files_never_panic(mutations in proptest::collection::vec(mutation(), 1..3)) {
        let base = format!(
            "[study]\nmodel = \"{}\"\nparameter = \"shaft.torsional_stiffness\"\nvalues = [150.0, 200.0]\nanalyses = [\"stability\"]\n",
            fixtures().join("reference-fin.toml").display()
        );
        let text = apply(&base, &mutations);
        let dir = crate::support::Scratch::new("fuzz-study");
        let path = dir.join("study.toml");
        std::fs::write(&path, &text).unwrap();
        if let Err(e) = asefin::study::Study::from_path(&path) {
            let message = e.to_string();
            let file = path.display().to_string();
            let model_file = fixtures().join("reference-fin.toml").display().to_string();
            prop_assert!(
                is_located(&message, &file) || is_located(&message, &model_file),
                "{message}\n--- text:\n{text}"
            );
        }
    }
}

/// The checker of the properties above accepts located and keyed lines only, and the
/// mutations do reach the checks: a replaced value, a truncation and a stray key are refused.
#[test]
fn the_location_check_and_the_mutations_bite() {
    assert!(is_located(
        "fuzz.toml:12:8: fin.span: got -1 (expected …)",
        "fuzz.toml"
    ));
    assert!(is_located(
        "fuzz.toml: flight: missing section (required …)",
        "fuzz.toml"
    ));
    assert!(!is_located("fuzz.toml: something went wrong", "fuzz.toml"));
    assert!(!is_located("other.toml:1:1: x", "fuzz.toml"));
    assert!(!is_located("fuzz.toml:1:1: two\nlines", "fuzz.toml"));
    let base = std::fs::read_to_string(fixtures().join("reference-fin.toml")).unwrap();
    let span_line = base.lines().position(|l| l.starts_with("span =")).unwrap();
    for mutations in [
        vec![Mutation::ReplaceValue(span_line, 0)],
        vec![Mutation::Truncate(base.find("[mesh]").unwrap() + 3)],
        vec![Mutation::UnknownKey(span_line)],
    ] {
        let text = apply(&base, &mutations);
        let e = ModelFile::from_toml_str(&text, "fuzz.toml")
            .unwrap_err()
            .to_string();
        assert!(is_located(&e, "fuzz.toml"), "{e}");
    }
}

//! docs/model.md against the model file's schema: every key the model file accepts is
//! documented, every documented key is accepted, and every value documented for a string key
//! is one the file accepts.
//!
//! The schema is read from the deserializer itself: a table holding one unknown key makes serde
//! list the keys that table accepts ("unknown field `…`, expected one of …"), and a key whose
//! value must be a table (or an array of tables, or a map of named tables) is then probed the
//! same way, so the whole tree of keys is discovered without a list kept by hand.

#![allow(clippy::unwrap_used)]

use std::collections::{BTreeMap, BTreeSet};

const PROBE: &str = "zz_probe_key";

/// The error message of parsing `text` as a model file.
fn error_of(text: &str) -> String {
    match toml::from_str::<asefin::model::ModelFile>(text) {
        Ok(_) => String::new(),
        Err(e) => e.message().to_string(),
    }
}

/// The keys of the expected list in a serde "unknown field" message, if it is one.
fn expected_keys(message: &str) -> Option<Vec<String>> {
    let rest = message.split_once(&format!("unknown field `{PROBE}`"))?.1;
    if rest.contains("there are no fields") {
        return Some(Vec::new());
    }
    let list = rest.split_once("expected")?.1;
    Some(
        list.split('`')
            .enumerate()
            .filter(|(i, _)| i % 2 == 1)
            .map(|(_, k)| k.to_string())
            .collect(),
    )
}

/// How a table was written when the deserializer listed its keys.
#[derive(Clone, Copy, PartialEq)]
enum Form {
    /// `[path]`.
    Table,
    /// `[[path]]`, an array of tables.
    Array,
    /// `[path.NAME]`, a map of named tables.
    Named,
}

/// The keys accepted in the table at TOML path `path` (after the TOML lines `opener` that open
/// its parents), and how the table is written: tried as a table, an array of tables and a map of
/// named tables.
fn table_keys(opener: &str, path: &str) -> Option<(Vec<String>, Form)> {
    if path.is_empty() {
        return expected_keys(&error_of(&format!("{PROBE} = 0\n"))).map(|k| (k, Form::Table));
    }
    [
        (format!("{opener}[{path}]\n{PROBE} = 0\n"), Form::Table),
        (format!("{opener}[[{path}]]\n{PROBE} = 0\n"), Form::Array),
        (format!("{opener}[{path}.name]\n{PROBE} = 0\n"), Form::Named),
    ]
    .into_iter()
    .find_map(|(text, form)| expected_keys(&error_of(&text)).map(|k| (k, form)))
}

/// Every key path below the table at TOML path `toml_path` (`""` for the file's top level; its
/// parents opened by the TOML lines `opener`), written as documented (`doc_path`: a named
/// table's name as `<name>`). The children of an array of tables are probed inside its last
/// element (`[[path]]` then `[path.key]`).
fn discover(
    opener: &str,
    toml_path: &str,
    doc_path: &str,
    found: &mut BTreeSet<String>,
    headers: &mut BTreeMap<String, String>,
) {
    let Some((keys, form)) = table_keys(opener, toml_path) else {
        return;
    };
    let join = |base: &str, key: &str| {
        if base.is_empty() {
            key.to_string()
        } else {
            format!("{base}.{key}")
        }
    };
    let (opener, toml_base, doc_base) = match form {
        Form::Table => (
            opener.to_string(),
            toml_path.to_string(),
            doc_path.to_string(),
        ),
        Form::Array => (
            format!("{opener}[[{toml_path}]]\n"),
            toml_path.to_string(),
            doc_path.to_string(),
        ),
        Form::Named => (
            opener.to_string(),
            join(toml_path, "name"),
            join(doc_path, "<name>"),
        ),
    };
    // The TOML lines that open this table, so that `key = value` after them sets one key.
    let header = match form {
        _ if toml_path.is_empty() => String::new(),
        Form::Array => opener.clone(),
        Form::Table | Form::Named => format!("{opener}[{toml_base}]\n"),
    };
    for key in keys {
        let doc = join(&doc_base, &key);
        if found.insert(doc.clone()) {
            headers.insert(doc.clone(), format!("{header}{key}"));
            discover(&opener, &join(&toml_base, &key), &doc, found, headers);
        }
    }
}

/// The key paths docs/model.md documents: the first cell of its table rows (`` | `fin.span` | ``)
/// and the tables named by its headings (`## [fin]`, `### [[envelope.methods]]`).
fn documented() -> (BTreeSet<String>, BTreeSet<String>) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/model.md");
    let text = std::fs::read_to_string(path).unwrap();
    let (mut rows, mut tables) = (BTreeSet::new(), BTreeSet::new());
    for line in text.lines() {
        if let Some(cell) = line.strip_prefix("| `") {
            if let Some((key, _)) = cell.split_once('`') {
                rows.insert(key.to_string());
            }
        } else if line.starts_with('#') {
            let heading = line.trim_start_matches('#').trim();
            if let Some(name) = heading.strip_prefix('[') {
                let name = name.trim_start_matches('[');
                if let Some((name, _)) = name.split_once(']') {
                    // `[laminae.<name>]` heads the named tables of `laminae`.
                    tables.insert(name.trim_end_matches(".<name>").to_string());
                }
            }
        }
    }
    (rows, tables)
}

/// Every key the model file accepts has a row in docs/model.md (every table a heading or a
/// row), and every documented key is one the model file accepts.
#[test]
fn every_model_key_is_documented() {
    let mut found = BTreeSet::new();
    discover("", "", "", &mut found, &mut BTreeMap::new());
    // The discovery reaches nested, array and named tables.
    for key in [
        "fin.root_chord",
        "envelope.mach_range.count",
        "envelope.methods.mach_min",
        "laminae.<name>.e1",
        "plies.angle_deg",
        "controller.kp",
    ] {
        assert!(found.contains(key), "{key} not discovered: {found:?}");
    }
    let is_table = |k: &str| found.iter().any(|o| o.starts_with(&format!("{k}.")));
    let (rows, tables) = documented();
    let mut problems = Vec::new();
    for key in &found {
        let table = is_table(key);
        if !table && !rows.contains(key) {
            problems.push(format!(
                "`{key}` is a model key without a row in docs/model.md"
            ));
        }
        if table && !tables.contains(key) && !rows.contains(key) {
            problems.push(format!(
                "[{key}] is a model table without a heading in docs/model.md"
            ));
        }
    }
    for key in rows.iter().chain(&tables) {
        if !found.contains(key) {
            problems.push(format!(
                "`{key}` is documented in docs/model.md but not a model key"
            ));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The values docs/model.md lists for a string key (`string: a \| b \| c`) are values the
/// deserializer accepts: a value of each such key set to an unknown string makes serde list the
/// variants it expects, and every documented value must be among them.
#[test]
fn documented_string_values_are_accepted() {
    let (mut found, mut headers) = (BTreeSet::new(), BTreeMap::new());
    discover("", "", "", &mut found, &mut headers);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/model.md");
    let text = std::fs::read_to_string(path).unwrap();
    let (mut checked, mut problems) = (0, Vec::new());
    for line in text.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.split(" | ").collect();
        let key = cells[0].trim_start_matches("| `").trim_end_matches('`');
        let Some(values) = cells.get(3).and_then(|c| c.strip_prefix("string: ")) else {
            continue;
        };
        let values: Vec<&str> = values
            .split(';')
            .next()
            .unwrap_or_default()
            .split("\\|")
            .map(str::trim)
            .collect();
        if values.iter().any(|v| v.contains(' ') || v.contains('`')) {
            continue; // a description, not a list of values
        }
        let header = &headers[key];
        let message = error_of(&format!("{header} = \"{PROBE}\"\n"));
        let Some(rest) = message.split_once(&format!("unknown variant `{PROBE}`")) else {
            problems.push(format!("`{key}`: no list of variants in \"{message}\""));
            continue;
        };
        let accepted: Vec<&str> = rest.1.split('`').skip(1).step_by(2).collect();
        checked += 1;
        for v in &values {
            if !accepted.contains(v) {
                problems.push(format!(
                    "`{key}` = \"{v}\" is documented, the file accepts {accepted:?}"
                ));
            }
        }
    }
    assert!(checked >= 10, "{checked} string keys checked");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

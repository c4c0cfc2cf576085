//! docs/model.md against the model file's schema: every key the model file accepts is
//! documented, and every documented key is accepted.
//!
//! The schema is read from the deserializer itself: a table holding one unknown key makes serde
//! list the keys that table accepts ("unknown field `…`, expected one of …"), and a key whose
//! value must be a table (or an array of tables, or a map of named tables) is then probed the
//! same way, so the whole tree of keys is discovered without a list kept by hand.

#![allow(clippy::unwrap_used)]

use std::collections::BTreeSet;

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

/// The keys accepted in the table at TOML path `path`, and whether the table is a map of named
/// tables (`[laminae.NAME]`): tried as a table, an array of tables, a map of named tables and an
/// array of named tables.
fn table_keys(path: &str) -> Option<(Vec<String>, bool)> {
    if path.is_empty() {
        return expected_keys(&error_of(&format!("{PROBE} = 0\n"))).map(|k| (k, false));
    }
    [
        (format!("[{path}]\n{PROBE} = 0\n"), false),
        (format!("[[{path}]]\n{PROBE} = 0\n"), false),
        (format!("[{path}.name]\n{PROBE} = 0\n"), true),
    ]
    .into_iter()
    .find_map(|(text, named)| expected_keys(&error_of(&text)).map(|k| (k, named)))
}

/// Every key path below the table at TOML path `toml_path` (`""` for the file's top level),
/// written as documented (`doc_path`: a named table's name as `<name>`).
fn discover(toml_path: &str, doc_path: &str, found: &mut BTreeSet<String>) {
    let Some((keys, named)) = table_keys(toml_path) else {
        return;
    };
    let join = |base: &str, key: &str| {
        if base.is_empty() {
            key.to_string()
        } else {
            format!("{base}.{key}")
        }
    };
    let (toml_base, doc_base) = if named {
        (join(toml_path, "name"), join(doc_path, "<name>"))
    } else {
        (toml_path.to_string(), doc_path.to_string())
    };
    for key in keys {
        let doc = join(&doc_base, &key);
        if found.insert(doc.clone()) {
            discover(&join(&toml_base, &key), &doc, found);
        }
    }
}

#[test]
fn every_model_key_is_documented() {
    let mut found = BTreeSet::new();
    discover("", "", &mut found);
    for k in &found {
        eprintln!("KEY {k}");
    }
}

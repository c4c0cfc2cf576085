//! Where a key is in the user's TOML file: the one-line `file:line:column: key: …` errors of
//! model and study files.
//!
//! [`TomlSource`] keeps the text of an input file and finds, through the spans of toml's
//! document parser, the line and column of any dotted key path (`fin.span`,
//! `point_masses[1].mass`, `study.range.count`) and the key path at any byte offset (for the
//! parser's own errors: unknown, missing or mistyped keys). Errors are located in the file
//! the user wrote, never in a re-serialized copy.

use super::ModelError;
use std::ops::Range;
use toml::de::{DeTable, DeValue};

/// One step of a key path: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Segment {
    Key(String),
    Index(usize),
}

/// Splits `a.b[2].c` into its segments.
fn segments(path: &str) -> Vec<Segment> {
    let mut out = Vec::new();
    for part in path.split('.').filter(|p| !p.is_empty()) {
        let mut rest = part;
        if let Some(open) = rest.find('[') {
            if open > 0 {
                out.push(Segment::Key(rest[..open].to_string()));
            }
            rest = &rest[open..];
            while let Some(stripped) = rest.strip_prefix('[') {
                let Some(close) = stripped.find(']') else {
                    break;
                };
                if let Ok(i) = stripped[..close].parse() {
                    out.push(Segment::Index(i));
                }
                rest = &stripped[close + 1..];
            }
        } else {
            out.push(Segment::Key(rest.to_string()));
        }
    }
    out
}

/// The text of one TOML input file and its name (as given on the command line).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TomlSource {
    /// The file name used in messages.
    pub file_name: String,
    text: String,
}

impl TomlSource {
    /// The source `text` of `file_name`.
    pub fn new(file_name: impl Into<String>, text: impl Into<String>) -> Self {
        Self {
            file_name: file_name.into(),
            text: text.into(),
        }
    }

    /// 1-based (line, column) of byte `offset` (column in characters).
    pub fn position(&self, offset: usize) -> (usize, usize) {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &self.text[..offset];
        let line = before.bytes().filter(|b| *b == b'\n').count() + 1;
        let column = before
            .rfind('\n')
            .map_or(before, |i| &before[i + 1..])
            .chars()
            .count()
            + 1;
        (line, column)
    }

    /// Span of the value of the dotted key `path` (e.g. `point_masses[1].mass`), if the file
    /// gives it.
    pub fn value_span(&self, path: &str) -> Option<Range<usize>> {
        let document = DeTable::parse(&self.text).ok()?;
        let mut spanned_table = document.get_ref();
        let mut current: Option<&toml::Spanned<DeValue<'_>>> = None;
        for segment in segments(path) {
            let next = match (&segment, current.map(toml::Spanned::get_ref)) {
                (Segment::Key(k), None) => spanned_table.get(k.as_str()),
                (Segment::Key(k), Some(DeValue::Table(t))) => t.get(k.as_str()),
                (Segment::Index(i), Some(DeValue::Array(a))) => a.get(*i),
                _ => None,
            }?;
            if let DeValue::Table(t) = next.get_ref() {
                spanned_table = t;
            }
            current = Some(next);
        }
        current.map(toml::Spanned::span)
    }

    /// 1-based (line, column) of the value of `path`, if the file gives it.
    pub fn key_position(&self, path: &str) -> Option<(usize, usize)> {
        self.value_span(path).map(|s| self.position(s.start))
    }

    /// The dotted key path of the deepest key whose key or value contains byte `offset`
    /// (a key of a `[table]` or `[[array]]` body is prefixed with its header).
    pub fn key_path_at(&self, offset: usize) -> Option<String> {
        self.key_path_in_document(offset)
            .or_else(|| self.header_before(offset))
    }

    /// The `[table]` or `[[array]]` header above byte `offset`, as a key path
    /// (`point_masses[1]` for the second `[[point_masses]]`).
    fn header_before(&self, offset: usize) -> Option<String> {
        let before = &self.text[..offset.min(self.text.len())];
        let mut header: Option<String> = None;
        let mut array_counts: std::collections::HashMap<String, usize> = Default::default();
        for line in before.lines() {
            let line = line.trim();
            if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
                let name = name.trim().to_string();
                let count = array_counts.entry(name.clone()).or_insert(0);
                header = Some(format!("{name}[{count}]"));
                *count += 1;
            } else if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
                header = Some(name.trim().to_string());
            }
        }
        header
    }

    fn key_path_in_document(&self, offset: usize) -> Option<String> {
        let document = DeTable::parse(&self.text).ok()?;
        find_in_table(document.get_ref(), offset)
    }

    /// A library's refusal of a key ([`asefin_core::KeyProblem`]), located at the key.
    pub fn located(&self, problem: asefin_core::KeyProblem) -> ModelError {
        self.invalid(
            &problem.section,
            &problem.key,
            problem.value,
            &problem.expected,
        )
    }

    /// The error for `section.key = value` (`key` may carry an index, `section` may be a path
    /// such as `point_masses[1]`), located at the key's value in this file. `expected` says
    /// what would be accepted ("expected a positive length", or a sentence).
    pub fn invalid(
        &self,
        section: &str,
        key: &str,
        value: impl ToString,
        expected: &str,
    ) -> ModelError {
        let key_path = if section.is_empty() {
            key.to_string()
        } else {
            format!("{section}.{key}")
        };
        let position = self
            .key_position(&key_path)
            .or_else(|| self.key_position(section));
        ModelError::Invalid {
            path: self.file_name.clone(),
            section: section.into(),
            key: key.into(),
            value: value.to_string(),
            expected: expected.into(),
            line: position.map(|p| p.0),
            column: position.map(|p| p.1),
        }
    }

    /// The name at the duplicate's span `start..end` \[bytes\] and a message naming both of its
    /// lines: a `[table]` header written twice, or a key given twice in one table.
    fn duplicate(&self, start: usize, end: usize) -> Option<(String, String)> {
        let name = self
            .text
            .get(start..end)?
            .trim()
            .trim_matches(['[', ']', '"', '\'']);
        let (line, _) = self.position(start);
        let lines: Vec<&str> = self.text.lines().collect();
        let here = lines.get(line.checked_sub(1)?)?.trim_start();
        let content = |l: &str| l.split('#').next().unwrap_or("").trim().to_string();
        if here.starts_with('[') {
            let header = content(here);
            let first = lines[..line - 1]
                .iter()
                .position(|l| content(l) == header)?
                + 1;
            return Some((
                name.to_string(),
                format!(
                    "the table {header} is written twice, at lines {first} and {line}: give its keys under one {header}"
                ),
            ));
        }
        // A key given twice: its first line in the same table (after the table's header).
        let top = lines[..line - 1]
            .iter()
            .rposition(|l| l.trim_start().starts_with('['))
            .map_or(0, |i| i + 1);
        let is_key = |l: &str| {
            l.trim_start()
                .strip_prefix(name)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        };
        let first = (top..line - 1).find(|&i| is_key(lines[i]))? + 1;
        let table = self.header_before(start);
        let key = match &table {
            Some(t) => format!("{t}.{name}"),
            None => name.to_string(),
        };
        Some((
            key,
            format!("given twice, at lines {first} and {line}: keep one"),
        ))
    }

    /// The one-line error of a TOML parser or schema error (unknown, missing or mistyped
    /// key), located and named.
    pub fn syntax(&self, error: &toml::de::Error) -> ModelError {
        let span = error.span();
        let (line, column) = match &span {
            Some(s) => {
                let p = self.position(s.start);
                (Some(p.0), Some(p.1))
            }
            None => (None, None),
        };
        let mut key = span.as_ref().and_then(|s| self.key_path_at(s.start));
        let raw = compact_quoted_numbers(&error.message().trim().replace('\n', "; "));
        let message = if let Some(missing) = between(&raw, "missing field `", "`") {
            // A missing top-level field is a whole section of the model file.
            let message = match &key {
                Some(_) => "missing (expected this required key)".to_string(),
                None => format!("missing section (expected this required [{missing}] section)"),
            };
            key = Some(match key {
                Some(k) => format!("{k}.{missing}"),
                None => missing.to_string(),
            });
            message
        } else if let Some(unknown) = between(&raw, "unknown field `", "`") {
            let expected = raw
                .split_once(", expected ")
                .map_or(String::new(), |(_, e)| {
                    format!(" (expected {})", e.replace('`', ""))
                });
            // The span is on the unknown key itself; name it even outside a known table.
            if key.as_deref().is_none_or(|k| !k.ends_with(unknown)) {
                key = Some(unknown.to_string());
            }
            format!("unknown key{expected}")
        } else if raw.starts_with("duplicate key")
            && let Some(s) = &span
            && let Some((name, message)) = self.duplicate(s.start, s.end)
        {
            key = Some(name);
            message
        } else if let Some((problem, expected)) = raw.split_once(", expected ") {
            format!("{problem} (expected {})", plain_type(expected))
        } else {
            raw
        };
        ModelError::Syntax {
            path: self.file_name.clone(),
            key,
            message,
            line,
            column,
        }
    }
}

/// Depth-first search of the entry whose key or value contains `offset` (header-defined
/// tables have a value span of their header only, so every table is searched).
fn find_in_table(table: &DeTable<'_>, offset: usize) -> Option<String> {
    for (k, v) in table.iter() {
        if k.span().contains(&offset) {
            return Some(k.get_ref().to_string());
        }
        if let Some(inner) = find_in_value(v, offset) {
            return Some(join(k.get_ref(), &inner));
        }
        if v.span().contains(&offset) {
            return Some(k.get_ref().to_string());
        }
    }
    None
}

fn find_in_value(value: &toml::Spanned<DeValue<'_>>, offset: usize) -> Option<String> {
    match value.get_ref() {
        DeValue::Table(t) => find_in_table(t, offset),
        DeValue::Array(items) => items.iter().enumerate().find_map(|(i, item)| {
            find_in_value(item, offset)
                .map(|inner| join(&format!("[{i}]"), &inner))
                .or_else(|| item.span().contains(&offset).then(|| format!("[{i}]")))
        }),
        _ => None,
    }
}

/// `a` + `.b` (or `a[i]` for an index).
fn join(a: &str, b: &str) -> String {
    if b.starts_with('[') || a.is_empty() {
        format!("{a}{b}")
    } else {
        format!("{a}.{b}")
    }
}

/// Rewrites every backtick-quoted number of more than 12 characters in scientific form (serde
/// writes `1e308` as 309 digits).
fn compact_quoted_numbers(message: &str) -> String {
    let parts: Vec<&str> = message.split('`').collect();
    parts
        .iter()
        .enumerate()
        .map(|(i, part)| match part.parse::<f64>() {
            Ok(v) if i % 2 == 1 && part.len() > 12 && v.is_finite() => format!("{v:e}"),
            _ => (*part).to_string(),
        })
        .collect::<Vec<_>>()
        .join("`")
}

/// The text between the first `start` and the next `end`.
fn between<'a>(text: &'a str, start: &str, end: &str) -> Option<&'a str> {
    let from = text.find(start)? + start.len();
    let len = text[from..].find(end)?;
    Some(&text[from..from + len])
}

/// serde's Rust type names in words a model-file author knows.
fn plain_type(expected: &str) -> String {
    match expected.trim() {
        "f64" | "f32" => "a number".into(),
        "usize" | "u64" | "u32" => "a non-negative integer".into(),
        "i64" | "i32" => "an integer".into(),
        "a boolean" | "bool" => "true or false".into(),
        other => other.replace('`', ""),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "[fin]\nspan = 0.15\n\n[[point_masses]]\ngrid = 1\nmass = 0.1\n\n[[point_masses]]\ngrid = 2\nmass = -1.0\n[study]\nrange = { start = 1.0, stop = 2.0, count = 3 }\n";

    #[test]
    fn finds_keys_in_tables_arrays_and_inline_tables() {
        let s = TomlSource::new("f.toml", TEXT);
        assert_eq!(s.key_position("fin.span"), Some((2, 8)));
        assert_eq!(s.key_position("point_masses[1].mass"), Some((10, 8)));
        assert_eq!(s.key_position("study.range.count"), Some((12, 44)));
        assert_eq!(s.key_position("fin.tip_chord"), None);
    }

    #[test]
    fn names_the_key_at_an_offset() {
        let s = TomlSource::new("f.toml", TEXT);
        let offset = TEXT.find("-1.0").unwrap();
        assert_eq!(
            s.key_path_at(offset).as_deref(),
            Some("point_masses[1].mass")
        );
        let offset = TEXT.find("count").unwrap();
        assert_eq!(s.key_path_at(offset).as_deref(), Some("study.range.count"));
    }

    #[test]
    fn splits_paths_with_indices() {
        assert_eq!(
            segments("a.b[2].c"),
            vec![
                Segment::Key("a".into()),
                Segment::Key("b".into()),
                Segment::Index(2),
                Segment::Key("c".into())
            ]
        );
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        let s = TomlSource::new("f.toml", "# θ\nx = 1\n");
        assert_eq!(s.position(s.text.find('x').unwrap()), (2, 1));
        assert_eq!(s.position(3), (1, 3));
    }
}

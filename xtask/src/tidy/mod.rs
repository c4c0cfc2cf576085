//! `cargo xtask tidy` and the `tidy` tests: checks of the workspace's shape that no compiler
//! makes (after rust-analyzer's tidy test). Each check reads the sources as text:
//!
//! - no ignored test: no `ignore` test attribute in any Rust file;
//! - no file past [`MAX_LINES`] lines (split a file by concept before it gets there);
//! - dependencies point one way: every `asefin-*` crate depends (under `[dependencies]`) only
//!   on crates of a strictly lower layer of [`layers::LAYERS`], and docs/architecture.md's crate
//!   map ("Crate map and data flow") draws each crate in its layer;
//! - every public item of a library crate's `src/` has a doc comment (`///` above it, or `//!`
//!   at the top of the module file a `pub mod` declares);
//! - result files are written atomically: no file is created or written in place outside
//!   `asefin_core::io` (in the non-test code of `crates/*/src` and `xtask/src`);
//! - libraries return data: no print and no file written in a library crate's non-test code
//!   (the facade's reports, plots and command line write);
//! - values stay typed inside the process: no JSON or TOML serialization away from a format
//!   boundary (the command line, reports, plots, `output` modules, the model file's parser,
//!   the Python package);
//! - one integration-test binary per crate: no `.rs` file directly in `crates/*/tests/`
//!   (each test file is a module of `tests/it/main.rs`, so `cargo test` links one binary per
//!   crate, not one per file).
//!
//! `cargo test -p xtask` runs them on the tree, and on planted violations to show that each
//! can fail.

mod layers;

pub use layers::{check_layer_figure, check_layers};
use std::path::{Path, PathBuf};

/// The longest a Rust source file may be \[lines\].
pub const MAX_LINES: usize = 800;

/// Known violations still to be mended (a ratchet: each entry must still be a violation, so
/// the list can only shrink). Paths relative to the workspace root.
pub const KNOWN_VIOLATIONS: &[(&str, &str)] = &[];

/// One finding: the file (and line, 1-based, 0 for the whole file) and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Finding {
    /// The file.
    pub path: PathBuf,
    /// 1-based line, 0 when the finding is about the whole file.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for Finding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.path.display(), self.line, self.message)
    }
}

/// Every `.rs` file below `dir` (skipping `target` and hidden folders), sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            let name = entry.file_name().to_string_lossy().to_string();
            if path.is_dir() {
                if name != "target" && !name.starts_with('.') {
                    stack.push(path);
                }
            } else if name.ends_with(".rs") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// Lines that open with the `ignore` test attribute, and files longer than [`MAX_LINES`], below `root`.
pub fn check_sources(root: &Path) -> Vec<Finding> {
    let ignore = ["#[", "ignore"].concat();
    let mut findings = Vec::new();
    for path in rust_files(root) {
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        for (i, line) in text.lines().enumerate() {
            if line.trim_start().starts_with(&ignore) {
                findings.push(Finding {
                    path: path.clone(),
                    line: i + 1,
                    message: "ignored test: a test runs or is deleted".into(),
                });
            }
        }
        let lines = text.lines().count();
        if lines > MAX_LINES {
            findings.push(Finding {
                path,
                line: 0,
                message: format!("{lines} lines, more than {MAX_LINES}: split it by concept"),
            });
        }
    }
    findings
}

/// Whether `line` declares a public item or a public named field (not `pub(crate)`, not a
/// re-export).
fn declares_public_item(line: &str) -> bool {
    let t = line.trim_start();
    let Some(rest) = t.strip_prefix("pub ") else {
        return false;
    };
    let rest = rest
        .trim_start_matches("unsafe ")
        .trim_start_matches("async ");
    let item = [
        "fn ", "struct ", "enum ", "trait ", "type ", "const ", "static ", "mod ",
    ]
    .iter()
    .any(|k| rest.starts_with(k));
    // A named field: `pub name: Type,`.
    let field = rest.split_once(':').is_some_and(|(name, _)| {
        !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
    });
    item || field
}

/// Public items without a doc comment in the library sources `root/crates/*/src`.
pub fn check_docs(root: &Path) -> Vec<Finding> {
    let mut findings = Vec::new();
    for path in rust_files(&root.join("crates")) {
        if !path.components().any(|c| c.as_os_str() == "src") {
            continue;
        }
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if !declares_public_item(line) {
                continue;
            }
            let mut j = i;
            let mut documented = false;
            while j > 0 {
                j -= 1;
                let prev = lines[j].trim_start();
                if prev.starts_with("#[") || prev.starts_with(")]") || prev.ends_with(")]") {
                    continue;
                }
                documented = prev.starts_with("///") || prev.starts_with("#[doc");
                break;
            }
            if !documented && line.trim_start().starts_with("pub mod ") && line.ends_with(';') {
                documented = module_file_has_docs(&path, line);
            }
            if !documented {
                findings.push(Finding {
                    path: path.clone(),
                    line: i + 1,
                    message: format!("public item without a doc comment: `{}`", line.trim()),
                });
            }
        }
    }
    findings
}

/// Whether the file of `pub mod name;` (declared in `declaring`) opens with `//!`.
fn module_file_has_docs(declaring: &Path, line: &str) -> bool {
    let name = line
        .trim()
        .trim_start_matches("pub mod ")
        .trim_end_matches(';')
        .trim();
    let dir = declaring.parent().unwrap_or(Path::new("."));
    let stem = declaring.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    let base = if matches!(stem, "lib" | "main" | "mod") {
        dir.to_path_buf()
    } else {
        dir.join(stem)
    };
    [
        base.join(format!("{name}.rs")),
        base.join(name).join("mod.rs"),
    ]
    .iter()
    .filter_map(|p| std::fs::read_to_string(p).ok())
    .any(|t| t.trim_start().starts_with("//!"))
}

/// Findings with `message` for the non-test lines of the `src/` folders below `root` that
/// contain one of `needles`, outside the files `allowed` says own the mechanism.
fn non_test_lines_with(
    root: &Path,
    needles: &[String],
    allowed: &dyn Fn(&Path) -> bool,
    message: &str,
) -> Vec<Finding> {
    let mut findings = Vec::new();
    for path in rust_files(root) {
        let in_src = path.components().any(|c| c.as_os_str() == "src");
        if !in_src || allowed(&path) || path.parent().is_some_and(|d| d.ends_with("xtask/src/tidy"))
        {
            continue;
        }
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        for (i, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("#[cfg(test)]") {
                break;
            }
            if needles.iter().any(|n| line.contains(n.as_str())) {
                findings.push(Finding {
                    path: path.clone(),
                    line: i + 1,
                    message: message.into(),
                });
            }
        }
    }
    findings
}

/// Non-test lines of `src/` folders below `root` that create or write a file in place instead
/// of through `asefin_core::io::write_atomic` (a cut-short write would leave a torn file).
pub fn check_outputs(root: &Path) -> Vec<Finding> {
    let needles = [["fs::", "write("].concat(), ["File::", "create("].concat()];
    non_test_lines_with(
        root,
        &needles,
        &|p| p.ends_with("asefin-core/src/io.rs"),
        "writes a file in place: use asefin_core::io::write_atomic",
    )
}

/// Non-test lines of the library crates' `src/` below `root` (every crate but the facade and
/// the Python package) that print or write a file: the libraries return data, the `asefin`
/// facade formats and writes it (its `report/`, `plot/` and command line).
pub fn check_library_output(root: &Path) -> Vec<Finding> {
    let needles = [
        ["print", "ln!("].concat(),
        ["eprint", "ln!("].concat(),
        ["print", "!("].concat(),
        ["write_", "atomic"].concat(),
    ];
    non_test_lines_with(
        root,
        &needles,
        &|p| {
            let in_crate = |c: &str| p.components().any(|x| x.as_os_str() == c);
            in_crate("asefin") || in_crate("asefin-python") || p.ends_with("asefin-core/src/io.rs")
        },
        "a library prints or writes a file: return the data, the facade writes it",
    )
}

/// Whether `path` is at a format boundary, where values become text or come from it: the
/// command line, reports and plots, `output` modules, the model file's parser and the Python
/// package.
fn at_format_boundary(path: &Path) -> bool {
    let in_dir = |d: &str| path.components().any(|c| c.as_os_str() == d);
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    in_dir("cli")
        || in_dir("report")
        || in_dir("plot")
        || in_dir("asefin-python")
        || name.ends_with("output.rs")
        || path.ends_with("asefin/src/model/read.rs")
}

/// Non-test lines of `src/` folders below `root` that serialize a value to JSON or TOML (or
/// build one from such a value) away from a format boundary ([`at_format_boundary`]): inside
/// the process values stay typed (a study edits the model by key path, a deck gives typed
/// sections).
pub fn check_round_trips(root: &Path) -> Vec<Finding> {
    let needles = [
        ["serde_json::", "to_value("].concat(),
        ["serde_json::", "from_value("].concat(),
        ["toml::", "to_string("].concat(),
        ["toml::Value::", "try_from("].concat(),
    ];
    non_test_lines_with(
        root,
        &needles,
        &at_format_boundary,
        "a JSON or TOML round trip inside the process: keep the value typed (or move this to a format boundary)",
    )
}

/// Text that cites a file outside the repository: the workspace's shared folder, its design
/// notes, an absolute path of the build machine (written in parts, so that this file does not
/// cite them itself).
pub const OUTSIDE_REFERENCES: [&str; 3] = [
    concat!("..", "/", "shared"),
    concat!("DESIGN", ".", "md"),
    concat!("/", "work", "/"),
];

/// Longest README, in lines.
pub const README_MAX_LINES: usize = 150;
/// Longest line of docs/validation.md and docs/validation/*.md outside code blocks, in
/// characters.
pub const VALIDATION_MAX_LINE: usize = 200;

/// The markdown files of `dir`, sorted (none when it cannot be listed).
fn markdown_in(dir: &Path) -> Vec<PathBuf> {
    let mut docs: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "md"))
                .collect()
        })
        .unwrap_or_default();
    docs.sort();
    docs
}

/// The documents a newcomer reads: README.md at most [`README_MAX_LINES`] lines, the
/// validation index docs/validation.md and its areas docs/validation/*.md without a line over
/// [`VALIDATION_MAX_LINE`] characters outside code blocks, and no document citing files
/// outside the repository ([`OUTSIDE_REFERENCES`]). A document that cannot be read is a
/// finding.
pub fn check_documents(root: &Path) -> Vec<Finding> {
    let mut findings = Vec::new();
    let read = |path: &Path, findings: &mut Vec<Finding>| {
        std::fs::read_to_string(path).unwrap_or_else(|e| {
            findings.push(Finding {
                path: path.to_path_buf(),
                line: 0,
                message: format!("cannot be read: {e}"),
            });
            String::new()
        })
    };
    let readme = root.join("README.md");
    let lines = read(&readme, &mut findings).lines().count();
    if lines > README_MAX_LINES {
        findings.push(Finding {
            path: readme.clone(),
            line: 0,
            message: format!(
                "{lines} lines (at most {README_MAX_LINES}: the reference lives in docs/)"
            ),
        });
    }
    let areas = markdown_in(&root.join("docs/validation"));
    for validation in std::iter::once(root.join("docs/validation.md")).chain(areas.clone()) {
        let mut in_code = false;
        for (i, line) in read(&validation, &mut findings).lines().enumerate() {
            if line.starts_with("```") {
                in_code = !in_code;
            } else if !in_code && line.chars().count() > VALIDATION_MAX_LINE {
                findings.push(Finding {
                    path: validation.clone(),
                    line: i + 1,
                    message: format!(
                        "{} characters (at most {VALIDATION_MAX_LINE} outside code blocks)",
                        line.chars().count()
                    ),
                });
            }
        }
    }
    let mut documents = vec![readme];
    documents.extend(markdown_in(&root.join("docs")));
    documents.extend(areas);
    for path in documents {
        for (i, line) in read(&path, &mut findings).lines().enumerate() {
            if OUTSIDE_REFERENCES.iter().any(|r| line.contains(r)) {
                findings.push(Finding {
                    path: path.clone(),
                    line: i + 1,
                    message: "cites a file outside the repository".into(),
                });
            }
        }
    }
    findings
}

/// `.rs` files directly in a crate's `tests/` folder: each is a test binary of its own.
pub fn check_test_binaries(root: &Path) -> Vec<Finding> {
    let mut findings = Vec::new();
    let Ok(crates) = std::fs::read_dir(root.join("crates")) else {
        return findings;
    };
    let mut dirs: Vec<PathBuf> = crates.flatten().map(|e| e.path().join("tests")).collect();
    dirs.sort();
    for dir in dirs {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        let mut files: Vec<PathBuf> = entries
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "rs"))
            .collect();
        files.sort();
        findings.extend(files.into_iter().map(|path| Finding {
            path,
            line: 0,
            message: "a test binary of its own: make it a module of tests/it/main.rs".into(),
        }));
    }
    findings
}

/// Every check on the workspace at `root`, with the [`KNOWN_VIOLATIONS`] left out, and a
/// finding for every known violation that is mended but still listed.
pub fn check(root: &Path) -> Vec<Finding> {
    let mut findings = check_sources(&root.join("crates"));
    findings.extend(check_test_binaries(root));
    findings.extend(check_sources(&root.join("xtask")));
    findings.extend(check_layers(root));
    findings.extend(check_layer_figure(root));
    findings.extend(check_docs(root));
    findings.extend(check_documents(root));
    findings.extend(check_outputs(&root.join("crates")));
    findings.extend(check_outputs(&root.join("xtask")));
    findings.extend(check_library_output(&root.join("crates")));
    findings.extend(check_round_trips(&root.join("crates")));
    findings.extend(check_round_trips(&root.join("xtask")));
    let known = |f: &Finding, (path, what): &(&str, &str)| {
        f.path.ends_with(path) && f.message.contains(what)
    };
    let mut out: Vec<Finding> = findings
        .iter()
        .filter(|f| !KNOWN_VIOLATIONS.iter().any(|k| known(f, k)))
        .cloned()
        .collect();
    for k in KNOWN_VIOLATIONS {
        if !findings.iter().any(|f| known(f, k)) {
            out.push(Finding {
                path: root.join(k.0),
                line: 0,
                message: format!(
                    "mended (`{}`): remove it from KNOWN_VIOLATIONS in xtask/src/tidy/mod.rs",
                    k.1
                ),
            });
        }
    }
    out
}

/// `cargo xtask tidy`: prints the findings; failure when there are any.
pub fn run() -> Result<std::process::ExitCode, String> {
    let findings = check(&crate::project_root());
    for f in &findings {
        println!("{f}");
    }
    if findings.is_empty() {
        println!("tidy: no findings");
        Ok(std::process::ExitCode::SUCCESS)
    } else {
        Err(format!("tidy: {} findings", findings.len()))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
pub(crate) mod tests {
    use super::*;

    /// A scratch workspace with a core crate and the xtask manifest.
    pub(crate) fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("asefin-tidy-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join("crates/asefin-core/src")).unwrap();
        std::fs::create_dir_all(d.join("xtask")).unwrap();
        std::fs::write(
            d.join("xtask/Cargo.toml"),
            "[package]\nname = \"xtask\"\n[dependencies]\nasefin.workspace = true\n",
        )
        .unwrap();
        d
    }

    /// A long README, a long validation line outside a code block (not inside one) and a
    /// citation outside the repository are found.
    #[test]
    fn planted_document_findings_are_found() {
        let d = scratch("documents");
        std::fs::create_dir_all(d.join("docs")).unwrap();
        std::fs::write(d.join("README.md"), "line\n".repeat(README_MAX_LINES + 1)).unwrap();
        let long = "x".repeat(VALIDATION_MAX_LINE + 1);
        std::fs::write(
            d.join("docs/validation.md"),
            format!(
                "# V\n```text\n{long}\n```\n{long}\nsee {}/x\n",
                OUTSIDE_REFERENCES[0]
            ),
        )
        .unwrap();
        std::fs::create_dir_all(d.join("docs/validation")).unwrap();
        std::fs::write(
            d.join("docs/validation/01-area.md"),
            format!("# A\n{long}\n"),
        )
        .unwrap();
        let f = check_documents(&d);
        let lines: Vec<(usize, bool)> = f
            .iter()
            .map(|f| (f.line, f.path.ends_with("README.md")))
            .collect();
        assert_eq!(
            lines,
            [(0, true), (5, false), (2, false), (6, false)],
            "{f:?}"
        );
        assert!(f[2].path.ends_with("docs/validation/01-area.md"), "{f:?}");
        std::fs::remove_file(d.join("docs/validation.md")).unwrap();
        assert!(check_documents(&d).iter().any(
            |f| f.path.ends_with("docs/validation.md") && f.message.contains("cannot be read")
        ));
        std::fs::remove_dir_all(&d).ok();
    }

    /// The workspace itself is tidy.
    #[test]
    fn workspace_is_tidy() {
        let findings = check(&crate::project_root());
        let text: Vec<String> = findings.iter().map(ToString::to_string).collect();
        assert!(findings.is_empty(), "tidy findings:\n{}", text.join("\n"));
    }

    /// A planted ignored test and a planted 801-line file are found.
    #[test]
    fn planted_ignore_and_long_file_are_found() {
        let d = scratch("sources");
        let attribute = ["#[", "ignore]"].concat();
        std::fs::write(
            d.join("crates/asefin-core/src/a.rs"),
            format!("{attribute}\n#[test]\nfn t() {{}}\n"),
        )
        .unwrap();
        std::fs::write(d.join("crates/asefin-core/src/b.rs"), "//\n".repeat(801)).unwrap();
        let findings = check_sources(&d.join("crates"));
        assert_eq!(findings.len(), 2, "{findings:?}");
        assert!(findings[0].message.contains("ignored"));
        assert!(findings[1].message.contains("801 lines"));
    }

    /// A planted test file beside `tests/it/` is found; the modules inside `tests/it/` are not.
    #[test]
    fn planted_second_test_binary_is_found() {
        let d = scratch("binaries");
        std::fs::create_dir_all(d.join("crates/asefin-core/tests/it")).unwrap();
        std::fs::write(d.join("crates/asefin-core/tests/it/main.rs"), "mod a;\n").unwrap();
        std::fs::write(
            d.join("crates/asefin-core/tests/it/a.rs"),
            "#[test]\nfn t() {}\n",
        )
        .unwrap();
        std::fs::write(
            d.join("crates/asefin-core/tests/extra.rs"),
            "#[test]\nfn t() {}\n",
        )
        .unwrap();
        let findings = check_test_binaries(&d);
        assert_eq!(findings.len(), 1, "{findings:?}");
        assert!(findings[0].path.ends_with("tests/extra.rs"));
    }

    /// A planted print in a library crate is found; the same line in the facade and in a test
    /// module is not.
    #[test]
    fn planted_library_print_is_found() {
        let d = scratch("library-print");
        let line = ["print", "ln!(\"{x}\");"].concat();
        for dir in ["crates/asefin-rfa/src", "crates/asefin/src/cli"] {
            std::fs::create_dir_all(d.join(dir)).unwrap();
            std::fs::write(
                d.join(dir).join("fit.rs"),
                format!("//! Fit.\nfn f(x: f64) {{ {line} }}\n#[cfg(test)]\nmod tests {{ fn g(x: f64) {{ {line} }} }}\n"),
            )
            .unwrap();
        }
        let found = check_library_output(&d.join("crates"));
        assert_eq!(found.len(), 1, "{found:?}");
        assert!(found[0].path.ends_with("asefin-rfa/src/fit.rs") && found[0].line == 2);
    }

    /// A planted JSON round trip in the study code is found; the same line at the command line
    /// and in test code is not.
    #[test]
    fn planted_round_trip_is_found_away_from_a_format_boundary() {
        let d = scratch("round-trip");
        let call = ["serde_json::", "to_value(&model)"].concat();
        for dir in ["crates/asefin/src/study", "crates/asefin/src/cli"] {
            std::fs::create_dir_all(d.join(dir)).unwrap();
            std::fs::write(
                d.join(dir).join("edit.rs"),
                format!("//! Edit.\nfn f() {{ {call}; }}\n#[cfg(test)]\nmod tests {{ fn g() {{ {call}; }} }}\n"),
            )
            .unwrap();
        }
        let found = check_round_trips(&d.join("crates"));
        assert_eq!(found.len(), 1, "{found:?}");
        assert!(
            found[0].path.ends_with("study/edit.rs") && found[0].line == 2,
            "{found:?}"
        );
    }

    #[test]
    fn planted_in_place_write_is_found() {
        let d = scratch("write");
        let call = ["std::fs::", "write(path, text)"].concat();
        std::fs::create_dir_all(d.join("crates/asefin-sim/src")).unwrap();
        std::fs::write(
            d.join("crates/asefin-sim/src/out.rs"),
            format!("//! Out.\nfn f() {{ {call}; }}\n#[cfg(test)]\nmod tests {{ fn g() {{ {call}; }} }}\n"),
        )
        .unwrap();
        let found = check_outputs(&d.join("crates"));
        assert_eq!(found.len(), 1, "{found:?}");
        assert_eq!(found[0].line, 2);
    }

    /// A planted undocumented public function and an undocumented public field are found; a
    /// documented function, a documented field and a `pub(crate)` function are not.
    #[test]
    fn planted_undocumented_item_is_found() {
        let d = scratch("docs");
        std::fs::write(
            d.join("crates/asefin-core/src/lib.rs"),
            "/// Documented.\n#[inline]\npub fn a() {}\npub(crate) fn b() {}\npub fn c() {}\n/// S.\npub struct S {\n    /// Documented [m].\n    pub x: f64,\n    pub y: f64,\n}\n",
        )
        .unwrap();
        let findings = check_docs(&d);
        assert_eq!(findings.len(), 2, "{findings:?}");
        assert_eq!(findings[0].line, 5);
        assert_eq!(findings[1].line, 10);
    }
}

//! The crate layers ([`LAYERS`]): every `asefin-*` crate depends (under `[dependencies]`) only
//! on crates of a strictly lower layer, and docs/architecture.md's crate map draws each crate
//! on the line of its layer.

use super::Finding;
use std::path::{Path, PathBuf};

/// The crate layers, lowest first: a crate may depend only on crates of a lower layer.
pub const LAYERS: &[&[&str]] = &[
    &["asefin-core"],
    &[
        "asefin-modal",
        "asefin-aero",
        "asefin-rfa",
        "asefin-testing",
    ],
    &["asefin-statespace"],
    &["asefin-sim"],
    &["asefin-actuator"],
    &["asefin-analysis"],
    &["asefin-nastran"],
    &["asefin"],
    &["xtask", "asefin-python"],
];

fn layer_of(name: &str) -> Option<usize> {
    LAYERS.iter().position(|layer| layer.contains(&name))
}

/// The `asefin-*` names under `[dependencies]` of a Cargo.toml text.
fn normal_dependencies(manifest: &str) -> Vec<(usize, String)> {
    let mut section = String::new();
    let mut out = Vec::new();
    for (i, line) in manifest.lines().enumerate() {
        let t = line.trim();
        if t.starts_with('[') {
            section = t.to_string();
            continue;
        }
        if section == "[dependencies]" {
            let name = t.split(['.', '=', ' ']).next().unwrap_or("");
            if name.starts_with("asefin") {
                out.push((i + 1, name.to_string()));
            }
        }
    }
    out
}

/// Upward or unknown dependencies of the crates `root/crates/*` and `root/xtask`.
pub fn check_layers(root: &Path) -> Vec<Finding> {
    let mut manifests: Vec<PathBuf> = std::fs::read_dir(root.join("crates"))
        .map(|entries| {
            entries
                .flatten()
                .map(|e| e.path().join("Cargo.toml"))
                .filter(|p| p.exists())
                .collect()
        })
        .unwrap_or_default();
    manifests.push(root.join("xtask").join("Cargo.toml"));
    manifests.sort();
    let mut findings = Vec::new();
    for path in manifests {
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let name = text
            .lines()
            .find_map(|l| l.trim().strip_prefix("name = "))
            .map(|n| n.trim_matches('"').to_string())
            .unwrap_or_default();
        let Some(own) = layer_of(&name) else {
            findings.push(Finding {
                path: path.clone(),
                line: 0,
                message: format!(
                    "crate `{name}` is in no layer of xtask/src/tidy/layers.rs LAYERS"
                ),
            });
            continue;
        };
        for (line, dep) in normal_dependencies(&text) {
            match layer_of(&dep) {
                Some(l) if l < own => {}
                Some(_) => findings.push(Finding {
                    path: path.clone(),
                    line,
                    message: format!(
                        "`{name}` depends on `{dep}`, which is not below it (LAYERS in xtask/src/tidy/layers.rs)"
                    ),
                }),
                None => findings.push(Finding {
                    path: path.clone(),
                    line,
                    message: format!("dependency `{dep}` is in no layer"),
                }),
            }
        }
    }
    findings
}

/// The crates named on each `layer N` line of docs/architecture.md's crate map against
/// [`LAYERS`]: every crate drawn in the layer it is listed in, every listed crate drawn (the
/// test-support crate and the top layer, xtask and the Python module, aside).
pub fn check_layer_figure(root: &Path) -> Vec<Finding> {
    let path = root.join("docs").join("architecture.md");
    let Ok(text) = std::fs::read_to_string(&path) else {
        return Vec::new();
    };
    let finding = |line, message| Finding {
        path: path.clone(),
        line,
        message,
    };
    let mut findings = Vec::new();
    let mut drawn: Vec<(usize, String)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let Some(rest) = line.trim_start().strip_prefix("layer ") else {
            continue;
        };
        let Some(layer) = rest
            .split_whitespace()
            .next()
            .and_then(|n| n.parse::<usize>().ok())
        else {
            continue;
        };
        let names = rest
            .split(|c: char| !(c.is_ascii_lowercase() || c == '-'))
            .filter(|t| *t == "asefin" || t.starts_with("asefin-"));
        for name in names {
            if !LAYERS.get(layer).is_some_and(|l| l.contains(&name)) {
                findings.push(finding(
                    i + 1,
                    format!("`{name}` is drawn in layer {layer}, not its layer of LAYERS in xtask/src/tidy/layers.rs"),
                ));
            }
            drawn.push((layer, name.to_string()));
        }
    }
    for (layer, crates) in LAYERS.iter().enumerate().take(LAYERS.len() - 1) {
        for name in crates.iter().filter(|n| **n != "asefin-testing") {
            if !drawn.iter().any(|(l, n)| *l == layer && n == name) {
                findings.push(finding(
                    0,
                    format!("`{name}` (layer {layer} of LAYERS) is not drawn on a `layer {layer}` line of the crate map"),
                ));
            }
        }
    }
    findings
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::tidy::tests::scratch;

    /// A planted upward dependency (core on the facade) is found.
    #[test]
    fn planted_upward_dependency_is_found() {
        let d = scratch("layers");
        std::fs::write(
            d.join("crates/asefin-core/Cargo.toml"),
            "[package]\nname = \"asefin-core\"\n[dependencies]\nasefin.workspace = true\n[dev-dependencies]\nasefin-modal.workspace = true\n",
        )
        .unwrap();
        let findings = check_layers(&d);
        assert_eq!(findings.len(), 1, "{findings:?}");
        assert!(findings[0].message.contains("depends on `asefin`"));
        assert_eq!(findings[0].line, 4);
    }

    /// A crate map that draws a crate one layer off, and leaves another out, is refused; the
    /// repository's own map agrees with LAYERS.
    #[test]
    fn the_crate_map_is_drawn_from_the_layers() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        assert_eq!(check_layer_figure(&root), Vec::new());
        let d = scratch("figure");
        std::fs::create_dir_all(d.join("docs")).unwrap();
        let text = std::fs::read_to_string(root.join("docs/architecture.md")).unwrap();
        let planted = text.replace(
            "layer 5        asefin-analysis",
            "layer 4        asefin-analysis",
        );
        std::fs::write(d.join("docs/architecture.md"), planted).unwrap();
        let found = check_layer_figure(&d);
        assert_eq!(found.len(), 2, "{found:?}");
        assert!(
            found[0]
                .message
                .contains("`asefin-analysis` is drawn in layer 4")
        );
        assert!(
            found[1]
                .message
                .contains("`asefin-analysis` (layer 5 of LAYERS) is not drawn")
        );
    }
}

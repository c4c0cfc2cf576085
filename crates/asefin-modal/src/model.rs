//! The reduced modal model ([`ModalModel`]) and its JSON file format (export and import).
//!
//! The partition is the paper's eq (4): ζ = [ζ_c; ζ_s], with M = [[M_cc, M_cs], [M_sc, M_ss]],
//! K = [[0, 0], [0, K_ss]], C = [[0, 0], [0, C_ss]]; grid displacements by eq (12),
//! x = φ_c ζ_c + φ_s ζ_s.
//!
//! # JSON schema (`"schema": "asefin-modal/1"`)
//!
//! The same file is written by [`ModalModel::to_json_string`] and read by
//! [`ModalModel::from_json_str`], so modes from Nastran or any other code can be imported.
//! Units SI; `n` = number of modes (1 hinge + elastic); unknown fields are rejected.
//!
//! | field | type | meaning |
//! |---|---|---|
//! | `schema` | string | `"asefin-modal/1"` |
//! | `grids` | `[{id, x, y, z}]` | grid ids (unique, ≥ 1) and positions \[m\] (x aft, y root→tip, z up); empty for a model without geometry (generalized matrices) |
//! | `elements` | `[{id, grids: [g1,g2,g3,g4]}]` | optional: quadrilaterals by grid id (corners counter-clockwise; used for plots and needed by piston theory, which interpolates the shapes inside the elements) |
//! | `hinge_x` | number | hinge axis x \[m\] |
//! | `hinge_mode` | integer | 0-based column of the hinge mode in the matrices and shapes |
//! | `mode_names` | `[string; n]` | e.g. `["hinge", "elastic 1", …]` |
//! | `elastic_frequencies_hz` | `[number; n−1]` | elastic natural frequencies \[Hz\], in column order without the hinge column |
//! | `mass`, `stiffness`, `damping` | `[[number; n]; n]` | modal M, K, C, row-major; M symmetric positive definite; the hinge row and column of K and C must be zero, their diagonals ≥ 0 |
//! | `shapes` | `[{grid, w: [n], dw_dx: [n], dw_dy: [n]}]` | one entry per grid, in `grids` order: displacement w [m per modal unit] and slopes [1/modal unit] for every mode column |
//! | `root_rotation` | `[number; n−1]` | fin-root (shaft-top) rotation per elastic mode [rad per modal unit] |
//! | `total_mass` | number | structural mass \[kg\]; 0 when the modes do not say it (Nastran's modes of a hinge-free run) |
//!
//! The hinge mode is w = −(x − x_h) per radian; a point's displacement is Σ_j w_j ζ_j.
//!
//! A malformed file is an error, never a panic: a JSON error (bad token, truncated text,
//! missing, unknown or duplicate key, wrong type) carries its line, column and the field path
//! (`shapes[2].w[1]`), an inconsistency (length, shape, symmetry, definiteness, a
//! non-finite or negative value) names the field (`tests/it/modal_json_fuzz.rs` mutates a valid
//! file at random to check it).

use crate::error::{ModalError, Result};
use crate::json_path;
use asefin_core::Mat;
use asefin_core::geometry::from_rows;
use asefin_core::linalg::{Cholesky, asymmetry, max_abs};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// Schema tag of the modal JSON file.
pub const SCHEMA: &str = "asefin-modal/1";

/// A grid point of the modal model \[m\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridPoint {
    /// Grid id (1-based for generated meshes).
    pub id: usize,
    /// x (aft) \[m\].
    pub x: f64,
    /// y (spanwise, root → tip) \[m\].
    pub y: f64,
    /// z (up) \[m\].
    pub z: f64,
}

/// A quadrilateral element by grid ids (counter-clockwise seen from +z); a triangle repeats its
/// third grid (`[a, b, c, c]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementQuad {
    /// Element id.
    pub id: usize,
    /// Corner grid ids.
    pub grids: [usize; 4],
}

/// Mode shapes at one grid, one entry per mode column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridShape {
    /// Grid id.
    pub grid: usize,
    /// Displacement w [m per modal unit].
    pub w: Vec<f64>,
    /// Slope ∂w/∂x [per modal unit].
    pub dw_dx: Vec<f64>,
    /// Slope ∂w/∂y [per modal unit].
    pub dw_dy: Vec<f64>,
}

/// The modal JSON file, field for field (module docs: schema).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalModelFile {
    /// Schema tag, [`SCHEMA`].
    pub schema: String,
    /// Grid points.
    pub grids: Vec<GridPoint>,
    /// Optional element connectivity (for plots).
    #[serde(default)]
    pub elements: Vec<ElementQuad>,
    /// Hinge axis x \[m\].
    pub hinge_x: f64,
    /// 0-based column of the hinge mode.
    pub hinge_mode: usize,
    /// Mode names, one per column.
    pub mode_names: Vec<String>,
    /// Elastic natural frequencies \[Hz\] (columns other than the hinge, in order).
    pub elastic_frequencies_hz: Vec<f64>,
    /// Modal mass matrix, row-major.
    pub mass: Vec<Vec<f64>>,
    /// Modal stiffness matrix, row-major.
    pub stiffness: Vec<Vec<f64>>,
    /// Modal damping matrix, row-major.
    pub damping: Vec<Vec<f64>>,
    /// Shapes at every grid, in `grids` order.
    pub shapes: Vec<GridShape>,
    /// Fin-root rotation per elastic mode [rad per modal unit].
    pub root_rotation: Vec<f64>,
    /// Structural mass \[kg\] (0: not known, e.g. Nastran's modes of a hinge-free run).
    pub total_mass: f64,
}

/// The reduced modal model (module docs: partition and JSON schema).
///
/// Accessors present the modes in canonical order: column 0 is the hinge mode ζ_c, columns
/// 1..=ns the elastic modes ζ_s, whatever the hinge column of an imported file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "ModalModelFile", into = "ModalModelFile")]
pub struct ModalModel {
    file: ModalModelFile,
    /// file column of canonical mode k.
    order: Vec<usize>,
    mass: Mat<f64>,
    stiffness: Mat<f64>,
    damping: Mat<f64>,
    grid_lookup: HashMap<usize, usize>,
}

impl PartialEq for ModalModel {
    fn eq(&self, other: &Self) -> bool {
        self.file == other.file
    }
}

impl From<ModalModel> for ModalModelFile {
    fn from(m: ModalModel) -> Self {
        m.file
    }
}

fn invalid(field: impl Into<String>, reason: impl Into<String>) -> ModalError {
    ModalError::InvalidModalData {
        field: field.into(),
        reason: reason.into(),
    }
}

fn finite_all(field: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(invalid(field, format!("entry {i} is not finite"))),
        None => Ok(()),
    }
}

/// The error of a matrix `field` that is not n × n (one row and column per mode), if it is not.
fn check_order(field: &str, m: &Mat<f64>, n: usize) -> Result<()> {
    if m.nrows() != n || m.ncols() != n {
        return Err(invalid(
            field,
            format!(
                "expected {n}x{n} (one row/column per mode), found {}x{}",
                m.nrows(),
                m.ncols()
            ),
        ));
    }
    Ok(())
}

fn square(field: &str, rows: &[Vec<f64>], n: usize) -> Result<Mat<f64>> {
    let m = from_rows(rows, field).map_err(|e| invalid(field, e.to_string()))?;
    check_order(field, &m, n)?;
    if asymmetry(m.as_ref()) > 1e-9 {
        return Err(invalid(
            field,
            format!(
                "not symmetric (relative asymmetry {:.3e})",
                asymmetry(m.as_ref())
            ),
        ));
    }
    Ok(m)
}

impl TryFrom<ModalModelFile> for ModalModel {
    type Error = ModalError;

    fn try_from(file: ModalModelFile) -> Result<Self> {
        if file.schema != SCHEMA {
            return Err(invalid(
                "schema",
                format!("expected \"{SCHEMA}\", found \"{}\"", file.schema),
            ));
        }
        let mut grid_lookup = HashMap::with_capacity(file.grids.len());
        for (k, g) in file.grids.iter().enumerate() {
            if g.id == 0 {
                return Err(invalid(format!("grids[{k}].id"), "grid ids must be >= 1"));
            }
            if grid_lookup.insert(g.id, k).is_some() {
                return Err(invalid(
                    format!("grids[{k}].id"),
                    format!("duplicate grid id {}", g.id),
                ));
            }
            finite_all(&format!("grids[{k}]"), &[g.x, g.y, g.z])?;
        }
        for (k, e) in file.elements.iter().enumerate() {
            if let Some(g) = e.grids.iter().find(|g| !grid_lookup.contains_key(g)) {
                return Err(invalid(
                    format!("elements[{k}].grids"),
                    format!("grid {g} is not in `grids`"),
                ));
            }
        }
        let n = file.mode_names.len();
        if n == 0 {
            return Err(invalid("mode_names", "at least the hinge mode is required"));
        }
        if file.hinge_mode >= n {
            return Err(invalid(
                "hinge_mode",
                format!("column {} does not exist ({n} modes)", file.hinge_mode),
            ));
        }
        if !file.hinge_x.is_finite() {
            return Err(invalid("hinge_x", "not finite"));
        }
        if !(file.total_mass.is_finite() && file.total_mass >= 0.0) {
            return Err(invalid(
                "total_mass",
                format!(
                    "expected a finite mass >= 0 kg (0: not known), found {}",
                    file.total_mass
                ),
            ));
        }
        let ns = n - 1;
        if file.elastic_frequencies_hz.len() != ns {
            return Err(invalid(
                "elastic_frequencies_hz",
                format!(
                    "expected {ns} entries, found {}",
                    file.elastic_frequencies_hz.len()
                ),
            ));
        }
        if file
            .elastic_frequencies_hz
            .iter()
            .any(|f| !(f.is_finite() && *f >= 0.0))
        {
            return Err(invalid(
                "elastic_frequencies_hz",
                "frequencies must be finite and >= 0",
            ));
        }
        if file.root_rotation.len() != ns {
            return Err(invalid(
                "root_rotation",
                format!("expected {ns} entries, found {}", file.root_rotation.len()),
            ));
        }
        finite_all("root_rotation", &file.root_rotation)?;
        let m_file = square("mass", &file.mass, n)?;
        let k_file = square("stiffness", &file.stiffness, n)?;
        let c_file = square("damping", &file.damping, n)?;
        Cholesky::factor(m_file.as_ref(), "mass")
            .map_err(|_| invalid("mass", "not positive definite"))?;
        if let Some(i) = (0..n).find(|&i| k_file[(i, i)] < 0.0 || c_file[(i, i)] < 0.0) {
            let field = if k_file[(i, i)] < 0.0 {
                "stiffness"
            } else {
                "damping"
            };
            return Err(invalid(
                field,
                format!("diagonal entry {i} is negative (expected >= 0: a stable structure)"),
            ));
        }
        let h = file.hinge_mode;
        for (field, m, what) in [
            ("stiffness", &k_file, "K_cc, K_cs"),
            ("damping", &c_file, "C_cc, C_cs"),
        ] {
            let tol = 1e-9 * max_abs(m.as_ref());
            if (0..n).any(|j| m[(h, j)].abs() > tol || m[(j, h)].abs() > tol) {
                return Err(invalid(
                    field,
                    format!(
                        "the hinge row and column ({what}) must be zero: the rigid hinge mode carries no strain energy or damping"
                    ),
                ));
            }
        }
        if file.shapes.len() != file.grids.len() {
            return Err(invalid(
                "shapes",
                format!(
                    "expected one entry per grid ({}), found {}",
                    file.grids.len(),
                    file.shapes.len()
                ),
            ));
        }
        for (k, s) in file.shapes.iter().enumerate() {
            if s.grid != file.grids[k].id {
                return Err(invalid(
                    format!("shapes[{k}].grid"),
                    format!(
                        "expected grid {} (shapes follow `grids` order), found {}",
                        file.grids[k].id, s.grid
                    ),
                ));
            }
            for (name, v) in [("w", &s.w), ("dw_dx", &s.dw_dx), ("dw_dy", &s.dw_dy)] {
                let field = format!("shapes[{k}].{name}");
                if v.len() != n {
                    return Err(invalid(
                        field,
                        format!("expected {n} entries (one per mode), found {}", v.len()),
                    ));
                }
                finite_all(&field, v)?;
            }
        }
        let order: Vec<usize> = std::iter::once(h)
            .chain((0..n).filter(|&j| j != h))
            .collect();
        let perm = |a: &Mat<f64>| Mat::from_fn(n, n, |i, j| a[(order[i], order[j])]);
        Ok(Self {
            mass: perm(&m_file),
            stiffness: perm(&k_file),
            damping: perm(&c_file),
            order,
            file,
            grid_lookup,
        })
    }
}

/// The generalized matrices of a modal model without geometry (Nastran's M, K and B read from
/// OP4 or an f06 listing): no grids, no shapes, so nothing that needs mode shapes (computed
/// aerodynamics, splines, plots of shapes) applies to it.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneralizedMatrices {
    /// Mode names, one per column.
    pub mode_names: Vec<String>,
    /// Generalized mass matrix (n × n, symmetric positive definite) [modal units].
    pub mass: Mat<f64>,
    /// Generalized stiffness matrix (n × n; the hinge row and column zero) [modal units].
    pub stiffness: Mat<f64>,
    /// Generalized damping matrix (n × n; the hinge row and column zero) [modal units].
    pub damping: Mat<f64>,
    /// Column of the rigid hinge mode ζ_c.
    pub hinge_mode: usize,
    /// Structural mass \[kg\] (0: not known).
    pub total_mass: f64,
}

impl ModalModel {
    /// The modal model of generalized matrices alone: the elastic frequencies are
    /// √(K_jj/M_jj)/2π of the columns other than the hinge, the fin-root rotations zero.
    ///
    /// ```
    /// use asefin_core::Mat;
    /// use asefin_modal::{GeneralizedMatrices, ModalModel};
    /// let diag = |v: [f64; 2]| Mat::from_fn(2, 2, |i, j| if i == j { v[i] } else { 0.0 });
    /// let model = ModalModel::from_generalized(GeneralizedMatrices {
    ///     mode_names: vec!["hinge".into(), "bending".into()],
    ///     mass: diag([1.0, 2.0]),
    ///     stiffness: diag([0.0, 2.0 * (2.0 * std::f64::consts::PI * 10.0f64).powi(2)]),
    ///     damping: Mat::zeros(2, 2),
    ///     hinge_mode: 0,
    ///     total_mass: 0.0,
    /// })
    /// .unwrap();
    /// assert!((model.elastic_frequencies_hz()[0] - 10.0).abs() < 1e-12);
    /// assert!(model.grid_ids().is_empty());
    /// ```
    ///
    /// # Errors
    /// [`ModalError::InvalidModalData`] naming the inconsistent matrix (as for a JSON file).
    pub fn from_generalized(g: GeneralizedMatrices) -> Result<Self> {
        let n = g.mode_names.len();
        let rows = |m: &Mat<f64>| -> Vec<Vec<f64>> {
            (0..m.nrows())
                .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
                .collect()
        };
        let frequency = |j: usize| {
            let (m, k) = (g.mass[(j, j)], g.stiffness[(j, j)]);
            (k.max(0.0) / m).sqrt() / (2.0 * std::f64::consts::PI)
        };
        for (field, m) in [
            ("mass", &g.mass),
            ("stiffness", &g.stiffness),
            ("damping", &g.damping),
        ] {
            check_order(field, m, n)?;
        }
        let elastic_frequencies_hz = (0..n)
            .filter(|&j| j != g.hinge_mode)
            .map(frequency)
            .collect();
        Self::try_from(ModalModelFile {
            schema: SCHEMA.into(),
            grids: Vec::new(),
            elements: Vec::new(),
            hinge_x: 0.0,
            hinge_mode: g.hinge_mode,
            elastic_frequencies_hz,
            mass: rows(&g.mass),
            stiffness: rows(&g.stiffness),
            damping: rows(&g.damping),
            shapes: Vec::new(),
            root_rotation: vec![0.0; n.saturating_sub(1)],
            total_mass: g.total_mass,
            mode_names: g.mode_names,
        })
    }

    /// Reads and validates a modal JSON file (module docs: schema).
    ///
    /// # Errors
    /// [`ModalError::Json`] for malformed or truncated JSON, a missing, unknown or duplicate
    /// field, or a value of the wrong type or out of range, with line and column and, inside
    /// the document, the field path (e.g. `shapes[2].w[1]`);
    /// [`ModalError::InvalidModalData`] naming the inconsistent field (lengths, symmetry,
    /// positive-definite mass, non-negative frequencies and diagonal stiffness/damping, …).
    /// Never panics.
    pub fn from_json_str(text: &str) -> Result<Self> {
        let file: ModalModelFile = serde_json::from_str(text).map_err(|e| {
            // serde_json gives the position of a wrong type, a bad token or the end of a
            // truncated text; the scanner names the field there.
            let field = match e.classify() {
                serde_json::error::Category::Io => None,
                _ => json_path::path_at(text, json_path::offset_of(text, e.line(), e.column())),
            };
            ModalError::Json {
                line: e.line(),
                column: e.column(),
                message: match field {
                    Some(f) => format!("field `{f}`: {e}"),
                    None => e.to_string(),
                },
            }
        })?;
        Self::try_from(file)
    }

    /// Writes the model as pretty-printed JSON (module docs: schema).
    ///
    /// # Errors
    /// [`ModalError::Json`] if serialization fails (it does not for a validated model).
    pub fn to_json_string(&self) -> Result<String> {
        serde_json::to_string_pretty(&self.file).map_err(|e| ModalError::Json {
            line: 0,
            column: 0,
            message: e.to_string(),
        })
    }

    /// The file representation.
    pub fn file(&self) -> &ModalModelFile {
        &self.file
    }

    /// Number of elastic modes ns.
    pub fn elastic_count(&self) -> usize {
        self.order.len() - 1
    }

    /// Mode names in canonical order (hinge first).
    pub fn mode_names(&self) -> Vec<&str> {
        self.order
            .iter()
            .map(|&j| self.file.mode_names[j].as_str())
            .collect()
    }

    /// Column of the hinge mode in the accessors' canonical order (always 0).
    pub fn hinge_mode_index(&self) -> usize {
        0
    }

    /// Full modal mass matrix (1+ns)² in canonical order [kg·m² for the hinge row, modal units].
    pub fn modal_mass(&self) -> &Mat<f64> {
        &self.mass
    }

    /// Full modal stiffness matrix (1+ns)², hinge row/column zero.
    pub fn modal_stiffness(&self) -> &Mat<f64> {
        &self.stiffness
    }

    /// Full modal damping matrix (1+ns)², hinge row/column zero.
    pub fn modal_damping(&self) -> &Mat<f64> {
        &self.damping
    }

    /// The damping ratio ζ_i = C_ii / (2 √(K_ii M_ii)) [-] of each elastic mode, from the
    /// diagonal of the modal matrices (canonical order, mode 1 first); NaN for a mode without
    /// stiffness. For computed modes it is `[modes] damping_ratio` in every mode.
    pub fn elastic_damping_ratios(&self) -> Vec<f64> {
        (1..self.mass.nrows())
            .map(|i| {
                let (m, k, c) = (
                    self.mass[(i, i)],
                    self.stiffness[(i, i)],
                    self.damping[(i, i)],
                );
                if k > 0.0 && m > 0.0 {
                    c / (2.0 * (k * m).sqrt())
                } else {
                    f64::NAN
                }
            })
            .collect()
    }

    fn block(a: &Mat<f64>, r: std::ops::Range<usize>, c: std::ops::Range<usize>) -> Mat<f64> {
        Mat::from_fn(r.len(), c.len(), |i, j| a[(r.start + i, c.start + j)])
    }

    /// Hinge-mode generalized mass M_cc = φ_cᵀ M φ_c: the mass moment of inertia of fin and
    /// shaft about the hinge axis [kg·m²].
    pub fn m_cc(&self) -> f64 {
        self.mass[(0, 0)]
    }

    /// Inertial coupling M_cs = φ_cᵀ M φ_s (1 × ns).
    pub fn m_cs(&self) -> Mat<f64> {
        let n = self.order.len();
        Self::block(&self.mass, 0..1, 1..n)
    }

    /// Inertial coupling M_sc = M_csᵀ (ns × 1).
    pub fn m_sc(&self) -> Mat<f64> {
        let n = self.order.len();
        Self::block(&self.mass, 1..n, 0..1)
    }

    /// Elastic modal mass M_ss (ns × ns; identity for mass-normalized modes).
    pub fn m_ss(&self) -> Mat<f64> {
        let n = self.order.len();
        Self::block(&self.mass, 1..n, 1..n)
    }

    /// Elastic modal stiffness K_ss (ns × ns; diag(ω²) for mass-normalized modes) [1/s²].
    pub fn k_ss(&self) -> Mat<f64> {
        let n = self.order.len();
        Self::block(&self.stiffness, 1..n, 1..n)
    }

    /// Elastic modal damping C_ss (ns × ns; diag(2ζω)) [1/s].
    pub fn c_ss(&self) -> Mat<f64> {
        let n = self.order.len();
        Self::block(&self.damping, 1..n, 1..n)
    }

    /// Elastic natural frequencies \[Hz\].
    pub fn elastic_frequencies_hz(&self) -> &[f64] {
        &self.file.elastic_frequencies_hz
    }

    /// Mass moment of inertia about the hinge axis J_fin = M_cc [kg·m²].
    pub fn hinge_inertia(&self) -> f64 {
        self.m_cc()
    }

    /// Hinge axis x \[m\].
    pub fn hinge_x(&self) -> f64 {
        self.file.hinge_x
    }

    /// Structural mass \[kg\] (0: not known, e.g. Nastran's modes of a hinge-free run).
    pub fn total_mass(&self) -> f64 {
        self.file.total_mass
    }

    /// Fin-root rotation per elastic mode [rad per modal unit] (AEM2 sensor:
    /// θ_root = ζ_c + Σ root_rotation_i ζ_s,i).
    pub fn root_rotation(&self) -> &[f64] {
        &self.file.root_rotation
    }

    /// Grid ids in file order.
    pub fn grid_ids(&self) -> Vec<usize> {
        self.file.grids.iter().map(|g| g.id).collect()
    }

    /// Grid positions [x, y, z] \[m\], in file order.
    pub fn grid_positions(&self) -> Vec<[f64; 3]> {
        self.file.grids.iter().map(|g| [g.x, g.y, g.z]).collect()
    }

    /// Element connectivity as 0-based grid indices (empty if the file had none).
    pub fn element_grid_indices(&self) -> Vec<[usize; 4]> {
        self.file
            .elements
            .iter()
            .map(|e| {
                e.grids
                    .map(|g| self.grid_lookup.get(&g).copied().unwrap_or(0))
            })
            .collect()
    }

    /// Grid id of the "outer corner" of element `element_id`: the element's corner farthest
    /// from the mean position of all grids (lowest id on a tie). For a generated mesh this is
    /// the same grid as [`crate::Mesh::element_outer_corner`] for the corner elements (6 × 7:
    /// element 1 → grid 1, element 42 → grid 56).
    ///
    /// # Errors
    /// [`ModalError::InvalidCount`] naming `element` when the model has no such element (an
    /// imported file without `elements` has none).
    pub fn element_outer_corner(&self, element_id: usize) -> Result<usize> {
        let element = self
            .file
            .elements
            .iter()
            .find(|e| e.id == element_id)
            .ok_or_else(|| ModalError::InvalidCount {
                field: "element".into(),
                value: element_id,
                expected: format!(
                    "an element id present in `elements` ({} elements)",
                    self.file.elements.len()
                ),
            })?;
        let ng = self.file.grids.len() as f64;
        let c = self.file.grids.iter().fold([0.0; 3], |a, g| {
            [a[0] + g.x / ng, a[1] + g.y / ng, a[2] + g.z / ng]
        });
        let dist = |id: usize| {
            let g = &self.file.grids[self.grid_lookup[&id]];
            (g.x - c[0]).powi(2) + (g.y - c[1]).powi(2) + (g.z - c[2]).powi(2)
        };
        let mut best = element.grids[0];
        for &id in &element.grids[1..] {
            let (d, db) = (dist(id), dist(best));
            if d > db + 1e-14 || (d > db - 1e-14 && id < best) {
                best = id;
            }
        }
        Ok(best)
    }

    /// 0-based index of grid `id`.
    ///
    /// # Errors
    /// [`ModalError::UnknownGrid`] when the id is not in the model.
    pub fn grid_index(&self, id: usize) -> Result<usize> {
        self.grid_lookup
            .get(&id)
            .copied()
            .ok_or_else(|| ModalError::UnknownGrid {
                field: "grid".into(),
                grid: id,
                max_grid: self.file.grids.iter().map(|g| g.id).max().unwrap_or(0),
            })
    }

    fn shape(&self, pick: impl Fn(&GridShape) -> &Vec<f64>) -> Mat<f64> {
        Mat::from_fn(self.file.shapes.len(), self.order.len(), |g, k| {
            pick(&self.file.shapes[g])[self.order[k]]
        })
    }

    /// Displacement shapes w: ngrid × (1+ns), column 0 the hinge mode [m per modal unit].
    pub fn shape_w(&self) -> Mat<f64> {
        self.shape(|s| &s.w)
    }

    /// Displacement w of mode `mode` (canonical index, as [`ModalModel::shape_w`]'s columns) at
    /// every grid, scaled to a unit peak max|w| = 1 [-], and the peak \[m per modal unit\] it
    /// was divided by (a mode without displacement stays zero, peak 0).
    pub fn shape_w_unit_peak(&self, mode: usize) -> (Vec<f64>, f64) {
        let w = self.shape_w();
        let peak = (0..w.nrows())
            .map(|i| w[(i, mode)].abs())
            .fold(0.0, f64::max);
        let scale = if peak > 0.0 { 1.0 / peak } else { 0.0 };
        ((0..w.nrows()).map(|i| w[(i, mode)] * scale).collect(), peak)
    }

    /// Slopes ∂w/∂x: ngrid × (1+ns), column 0 the hinge mode (−1 everywhere).
    pub fn shape_dw_dx(&self) -> Mat<f64> {
        self.shape(|s| &s.dw_dx)
    }

    /// Slopes ∂w/∂y: ngrid × (1+ns), column 0 the hinge mode (0 everywhere).
    pub fn shape_dw_dy(&self) -> Mat<f64> {
        self.shape(|s| &s.dw_dy)
    }
}

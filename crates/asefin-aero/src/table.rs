//! The generalized aerodynamic force table Q(M, k) and its JSON file: what every aerodynamic
//! method produces (the doublet lattice of [`crate::dlm`], an imported Nastran or CFD table)
//! and what asefin-rfa fits.
//!
//! Definition (stated once here and in docs/theory.md): the aerodynamic generalized force
//! vector is f = q · Q(M, k) · ζ, q = ρU²/2, with Q_ij = Σ_boxes φ_i(force point) · ΔCp_j ·
//! A_box, k = ωb/U, b the reference semichord, time dependence e^{iωt}. Q_ij > 0 means the
//! pressures of mode j do positive work along mode i. A rigid pitch mode about a hinge ahead
//! of the centre of pressure has Re Q_cc(k = 0) < 0, a restoring moment.

use crate::error::{AeroError, Result};
use asefin_core::geometry::{complex_from_rows, complex_to_rows};
use asefin_core::{Mat, c64};
use serde::{Deserialize, Serialize};

/// A table of generalized aerodynamic force matrices Q(M, k_l) (computed or imported).
#[derive(Debug, Clone, PartialEq)]
pub struct GafTable {
    /// Mach number M.
    pub mach: f64,
    /// Reference semichord b of k = ωb/U \[m\].
    pub reference_semichord: f64,
    /// Reduced frequencies k_l, strictly increasing, ≥ 0.
    pub reduced_frequencies: Vec<f64>,
    /// Mode names (rows and columns of Q).
    pub mode_names: Vec<String>,
    /// Q(M, k_l), one nmodes × nmodes matrix per reduced frequency [m³ per modal unit²].
    pub matrices: Vec<Mat<c64>>,
}

/// JSON layout of a [`GafTable`] (the documented file schema).
///
/// ```json
/// { "format": "asefin-gaf", "version": 1, "mach": 0.75, "reference_semichord": 0.1,
///   "reduced_frequencies": [0.0, 0.1], "mode_names": ["hinge", "mode 1"],
///   "matrices": [ [[[re, im], [re, im]], [[re, im], [re, im]]], ... ] }
/// ```
/// `matrices[l][i][j]` = Q_ij(k_l) as `[re, im]`, rows are the mode receiving the force.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct GafTableFile {
    #[serde(default = "format_name")]
    format: String,
    #[serde(default = "format_version")]
    version: u32,
    mach: f64,
    reference_semichord: f64,
    reduced_frequencies: Vec<f64>,
    mode_names: Vec<String>,
    matrices: Vec<Vec<Vec<[f64; 2]>>>,
}

fn format_name() -> String {
    "asefin-gaf".into()
}
fn format_version() -> u32 {
    1
}

impl Serialize for GafTable {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        GafTableFile {
            format: format_name(),
            version: format_version(),
            mach: self.mach,
            reference_semichord: self.reference_semichord,
            reduced_frequencies: self.reduced_frequencies.clone(),
            mode_names: self.mode_names.clone(),
            matrices: self
                .matrices
                .iter()
                .map(|m| complex_to_rows(m.as_ref()))
                .collect(),
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for GafTable {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let file = GafTableFile::deserialize(d)?;
        GafTable::from_file(file).map_err(serde::de::Error::custom)
    }
}

fn invalid(field: &str, problem: impl Into<String>) -> AeroError {
    AeroError::InvalidGafTable {
        field: field.into(),
        problem: problem.into(),
    }
}

/// The fields of the GAF JSON file, in file order.
const FIELDS: [&str; 7] = [
    "format",
    "version",
    "mach",
    "reference_semichord",
    "reduced_frequencies",
    "mode_names",
    "matrices",
];

/// The top-level fields of the GAF JSON file, any values: the reader of duplicated fields.
#[derive(Deserialize)]
#[allow(dead_code)]
struct FieldNames {
    format: Option<serde::de::IgnoredAny>,
    version: Option<serde::de::IgnoredAny>,
    mach: Option<serde::de::IgnoredAny>,
    reference_semichord: Option<serde::de::IgnoredAny>,
    reduced_frequencies: Option<serde::de::IgnoredAny>,
    mode_names: Option<serde::de::IgnoredAny>,
    matrices: Option<serde::de::IgnoredAny>,
}

/// What a JSON value is, for error messages.
fn kind(v: &serde_json::Value) -> &'static str {
    match v {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
}

/// The error of GAF JSON text that serde could not read into the file layout: for valid JSON of
/// the wrong shape, the first field at fault by name ([`field_problem`]); otherwise serde's
/// message, which gives the line and column (syntax, truncation, number out of range) or the
/// field (a duplicated field).
fn json_problem(text: &str, error: &serde_json::Error) -> AeroError {
    let named = if error.is_data() {
        // A duplicated field first (serde would report the type of its first value, the
        // parsed value keeps the last one).
        match serde_json::from_str::<FieldNames>(text) {
            Err(e) if e.is_data() && e.to_string().starts_with("duplicate field") => {
                return AeroError::Json {
                    message: e.to_string(),
                };
            }
            _ => serde_json::from_str::<serde_json::Value>(text)
                .ok()
                .and_then(|v| field_problem(&v)),
        }
    } else {
        None
    };
    named.unwrap_or_else(|| AeroError::Json {
        message: error.to_string(),
    })
}

/// The first field of the GAF JSON value `v` with a missing, unknown or wrongly typed entry.
fn field_problem(v: &serde_json::Value) -> Option<AeroError> {
    let Some(object) = v.as_object() else {
        return Some(AeroError::Json {
            message: format!(
                "expected an object with the fields {}, found {}",
                FIELDS.join(", "),
                kind(v)
            ),
        });
    };
    if let Some(key) = object.keys().find(|k| !FIELDS.contains(&k.as_str())) {
        return Some(invalid(
            key,
            format!("unknown field, expected one of {}", FIELDS.join(", ")),
        ));
    }
    let number = |path: &str, x: &serde_json::Value| {
        (!x.is_number()).then(|| invalid(path, format!("expected a number, found {}", kind(x))))
    };
    for name in FIELDS {
        let Some(x) = object.get(name) else {
            if matches!(name, "format" | "version") {
                continue;
            }
            return Some(invalid(name, "missing"));
        };
        let problem = match name {
            "format" => (!x.is_string())
                .then(|| invalid(name, format!("expected a string, found {}", kind(x)))),
            "version" => x
                .as_u64()
                .filter(|&n| u32::try_from(n).is_ok())
                .is_none()
                .then(|| invalid(name, format!("expected the integer 1, found {x}"))),
            "mach" | "reference_semichord" => number(name, x),
            "reduced_frequencies" => match x.as_array() {
                None => Some(invalid(
                    name,
                    format!("expected an array of numbers, found {}", kind(x)),
                )),
                Some(ks) => ks
                    .iter()
                    .enumerate()
                    .find_map(|(l, k)| number(&format!("{name}[{l}]"), k)),
            },
            "mode_names" => match x.as_array() {
                None => Some(invalid(
                    name,
                    format!("expected an array of strings, found {}", kind(x)),
                )),
                Some(names) => names.iter().enumerate().find_map(|(i, n)| {
                    (!n.is_string()).then(|| {
                        invalid(
                            &format!("{name}[{i}]"),
                            format!("expected a string, found {}", kind(n)),
                        )
                    })
                }),
            },
            _ => matrices_problem(x),
        };
        if problem.is_some() {
            return problem;
        }
    }
    None
}

/// `v` as an array, or an error naming `path` and saying `what` was expected.
fn array<'a>(
    path: &str,
    v: &'a serde_json::Value,
    what: &str,
) -> Result<&'a Vec<serde_json::Value>> {
    v.as_array()
        .ok_or_else(|| invalid(path, format!("expected {what}, found {}", kind(v))))
}

/// The first entry of `matrices` that is not an array of arrays of `[re, im]` pairs.
fn matrices_problem(x: &serde_json::Value) -> Option<AeroError> {
    let check = || -> Result<()> {
        for (l, m) in array("matrices", x, "an array of matrices")?
            .iter()
            .enumerate()
        {
            let path = format!("matrices[{l}]");
            for (i, row) in array(&path, m, "an array of rows")?.iter().enumerate() {
                let path = format!("matrices[{l}][{i}]");
                for (j, z) in array(&path, row, "an array of [re, im] pairs")?
                    .iter()
                    .enumerate()
                {
                    let path = format!("matrices[{l}][{i}][{j}]");
                    let pair = array(&path, z, "[re, im]")?;
                    if pair.len() != 2 || !pair.iter().all(serde_json::Value::is_number) {
                        return Err(invalid(
                            &path,
                            format!("expected [re, im] (two numbers), found {z}"),
                        ));
                    }
                }
            }
        }
        Ok(())
    };
    check().err()
}

impl GafTable {
    fn from_file(file: GafTableFile) -> Result<GafTable> {
        if file.format != "asefin-gaf" {
            return Err(invalid(
                "format",
                format!("\"{}\", expected \"asefin-gaf\"", file.format),
            ));
        }
        if file.version != 1 {
            return Err(invalid("version", format!("{}, expected 1", file.version)));
        }
        let nm = file.mode_names.len();
        let mut matrices = Vec::with_capacity(file.matrices.len());
        for (l, rows) in file.matrices.iter().enumerate() {
            if rows.len() != nm {
                return Err(invalid(
                    &format!("matrices[{l}]"),
                    format!(
                        "{} rows, expected {nm} (one per entry of mode_names)",
                        rows.len()
                    ),
                ));
            }
            if let Some((i, row)) = rows.iter().enumerate().find(|(_, r)| r.len() != nm) {
                return Err(invalid(
                    &format!("matrices[{l}][{i}]"),
                    format!(
                        "{} entries, expected {nm} (a square matrix, one column per entry of mode_names)",
                        row.len()
                    ),
                ));
            }
            matrices.push(
                complex_from_rows(rows, &format!("matrices[{l}]"))
                    .map_err(|e| invalid(&format!("matrices[{l}]"), e.to_string()))?,
            );
        }
        GafTable::new(
            file.mach,
            file.reference_semichord,
            file.reduced_frequencies,
            file.mode_names,
            matrices,
        )
    }

    /// A checked table ([`GafTable::validate`]) of `matrices` (one nmodes × nmodes matrix per
    /// reduced frequency) at Mach `mach` [-] and reference semichord `reference_semichord`
    /// \[m\].
    ///
    /// # Errors
    /// As [`GafTable::validate`].
    pub fn new(
        mach: f64,
        reference_semichord: f64,
        reduced_frequencies: Vec<f64>,
        mode_names: Vec<String>,
        matrices: Vec<Mat<c64>>,
    ) -> Result<Self> {
        let table = Self {
            mach,
            reference_semichord,
            reduced_frequencies,
            mode_names,
            matrices,
        };
        table.validate()?;
        Ok(table)
    }

    /// Checks the table: Mach finite ≥ 0, b > 0, k's non-empty, finite, ≥ 0 and strictly
    /// increasing, one square nmodes × nmodes finite matrix per k, one name per mode.
    ///
    /// # Errors
    /// [`AeroError::InvalidGafTable`] naming the JSON field at fault.
    pub fn validate(&self) -> Result<()> {
        if !(self.mach.is_finite() && self.mach >= 0.0) {
            return Err(invalid(
                "mach",
                format!("{}, expected a finite Mach number >= 0", self.mach),
            ));
        }
        if !(self.reference_semichord.is_finite() && self.reference_semichord > 0.0) {
            return Err(invalid(
                "reference_semichord",
                format!(
                    "{} m, expected a finite length > 0",
                    self.reference_semichord
                ),
            ));
        }
        if self.reduced_frequencies.is_empty() {
            return Err(invalid(
                "reduced_frequencies",
                "empty, expected at least one k >= 0",
            ));
        }
        for (l, &k) in self.reduced_frequencies.iter().enumerate() {
            if !(k.is_finite() && k >= 0.0) {
                return Err(invalid(
                    &format!("reduced_frequencies[{l}]"),
                    format!("{k}, expected a finite k >= 0"),
                ));
            }
            if l > 0 && k <= self.reduced_frequencies[l - 1] {
                return Err(invalid(
                    &format!("reduced_frequencies[{l}]"),
                    format!(
                        "{k} does not exceed the previous value: expected strictly increasing k"
                    ),
                ));
            }
        }
        let nm = self.mode_names.len();
        if nm == 0 {
            return Err(invalid("mode_names", "empty, expected one name per mode"));
        }
        if self.matrices.len() != self.reduced_frequencies.len() {
            return Err(invalid(
                "matrices",
                format!(
                    "{} matrices for {} reduced frequencies: expected one per k",
                    self.matrices.len(),
                    self.reduced_frequencies.len()
                ),
            ));
        }
        for (l, m) in self.matrices.iter().enumerate() {
            if m.nrows() != nm || m.ncols() != nm {
                return Err(invalid(
                    &format!("matrices[{l}]"),
                    format!(
                        "{}x{}, expected {nm}x{nm} (one row/column per entry of mode_names)",
                        m.nrows(),
                        m.ncols()
                    ),
                ));
            }
            for j in 0..nm {
                for i in 0..nm {
                    let z = m[(i, j)];
                    if !(z.re.is_finite() && z.im.is_finite()) {
                        return Err(invalid(&format!("matrices[{l}][{i}][{j}]"), "not finite"));
                    }
                }
            }
        }
        Ok(())
    }

    /// Parses and validates a GAF table from JSON text (schema: see [`GafTable`] docs and
    /// docs/theory.md). No input panics; every error names the field at fault (a wrong type,
    /// a missing, unknown or duplicated field, a bad value or shape) or, for text that is not
    /// JSON (truncated, a non-finite or out-of-range number), the line and column.
    ///
    /// # Errors
    /// [`AeroError::Json`] for malformed JSON (with line and column) and duplicated fields,
    /// [`AeroError::InvalidGafTable`] naming the field for wrong types, missing or unknown
    /// fields and values that fail [`GafTable::validate`].
    pub fn from_json_str(text: &str) -> Result<GafTable> {
        match serde_json::from_str::<GafTableFile>(text) {
            Ok(file) => GafTable::from_file(file),
            Err(e) => Err(json_problem(text, &e)),
        }
    }

    /// Pretty-printed JSON text of the table.
    pub fn to_json_string(&self) -> String {
        // Serializing plain numbers and strings cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Number of modes.
    pub fn mode_count(&self) -> usize {
        self.mode_names.len()
    }

    /// Reads and validates a GAF table from a JSON file.
    ///
    /// # Errors
    /// [`AeroError::Io`] when the file cannot be read, otherwise as [`GafTable::from_json_str`].
    pub fn read_json(path: impl AsRef<std::path::Path>) -> Result<GafTable> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| AeroError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        GafTable::from_json_str(&text)
    }
}

//! Generalized aerodynamic forces Q(M, k) and their JSON table.
//!
//! Definition (stated once here and in docs/theory.md): the aerodynamic generalized force
//! vector is f = q · Q(M, k) · ζ, q = ρU²/2, with
//!
//! Q_ij = Σ_boxes φ_i(force point) · ΔCp_j · A_box,  ΔCp_j = D(M, k)⁻¹ (w_j / U),
//!
//! w_j/U = ∂φ_j/∂x + i (k/b) φ_j at the collocation points,
//!
//! where φ is the displacement along the box normal (+z for the fin), k = ωb/U, b the
//! reference semichord, time dependence e^{iωt}. w_j is the normalwash the pressure jump must
//! induce so that the flow follows the moving surface (w = ∂h/∂t + U ∂h/∂x); ΔCp = Cp_lower −
//! Cp_upper is positive when it pushes along +n. Hence a nose-up pitch h = −(x − x_h)θ has
//! w/U = −θ at k = 0 and gives positive lift, and Q_ij > 0 means the pressures of mode j do
//! positive work along mode i. A rigid pitch mode about a hinge ahead of the centre of pressure
//! has Re Q_cc(k = 0) < 0, a restoring moment.

use crate::aic::{
    add_steady, check_frequency, check_mach, check_semichord, oscillatory_aic_increment,
    oscillatory_aic_increments, steady_aic,
};

/// Memory budget of one group of simultaneously assembled AIC increments [bytes].
const GROUP_BYTES: usize = 512 << 20;
use crate::error::{DlmError, Result};
use crate::geometry::AeroModel;
use crate::spline::SurfaceSpline;
use asefin_core::geometry::{complex_from_rows, complex_to_rows};
use asefin_core::linalg::ComplexLu;
use asefin_core::{Mat, MatRef, c64};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Mode shapes at the boxes (all nbox × nmodes, displacement along the box normal) [m per
/// modal unit], slopes [1/m per modal unit... i.e. rad per modal unit].
#[derive(Debug, Clone, PartialEq)]
pub struct BoxShapes {
    /// φ at the force points (doublet-line mid-spans) [m/modal unit].
    pub force: Mat<f64>,
    /// φ at the collocation points [m/modal unit].
    pub collocation: Mat<f64>,
    /// ∂φ/∂x at the collocation points [rad/modal unit].
    pub slope: Mat<f64>,
}

impl BoxShapes {
    /// The two rigid modes of the surface: unit plunge h = b_ref (φ = b_ref, +normal) and unit
    /// nose-up pitch about the hinge axis x = `hinge_x` (φ = −(x − x_h)).
    pub fn rigid_plunge_pitch(
        model: &AeroModel,
        reference_semichord: f64,
        hinge_x: f64,
    ) -> BoxShapes {
        let n = model.box_count();
        let b = model.boxes();
        BoxShapes {
            force: Mat::from_fn(n, 2, |i, j| {
                if j == 0 {
                    reference_semichord
                } else {
                    -(b[i].force_point[0] - hinge_x)
                }
            }),
            collocation: Mat::from_fn(n, 2, |i, j| {
                if j == 0 {
                    reference_semichord
                } else {
                    -(b[i].collocation_point[0] - hinge_x)
                }
            }),
            slope: Mat::from_fn(n, 2, |_, j| if j == 0 { 0.0 } else { -1.0 }),
        }
    }

    /// Number of modes.
    pub fn mode_count(&self) -> usize {
        self.force.ncols()
    }

    fn check(&self, model: &AeroModel) -> Result<()> {
        let n = model.box_count();
        let m = self.force.ncols();
        for (what, mat) in [
            ("force", &self.force),
            ("collocation", &self.collocation),
            ("slope", &self.slope),
        ] {
            if mat.nrows() != n || mat.ncols() != m {
                return Err(DlmError::DimensionMismatch {
                    what: format!("box shapes ({what})"),
                    expected: format!("{n}x{m}"),
                    found: format!("{}x{}", mat.nrows(), mat.ncols()),
                });
            }
        }
        Ok(())
    }
}

/// Pressure jumps ΔCp (nbox × nmodes) of every mode at one reduced frequency, given the steady
/// AIC and the oscillatory increment at k.
fn solve_pressures(
    steady: &Mat<f64>,
    mut d: Mat<c64>,
    shapes: &BoxShapes,
    mach: f64,
    reference_semichord: f64,
    k: f64,
) -> Result<Mat<c64>> {
    add_steady(&mut d, steady);
    let lu = ComplexLu::factor(d.as_ref(), &format!("AIC matrix at M = {mach}, k = {k}"))?;
    let kb = k / reference_semichord;
    let w = Mat::from_fn(shapes.slope.nrows(), shapes.slope.ncols(), |i, j| {
        c64::new(shapes.slope[(i, j)], kb * shapes.collocation[(i, j)])
    });
    Ok(lu.solve(w.as_ref()))
}

/// Pressure jumps ΔCp = D⁻¹ w/U (nbox × nmodes) at one reduced frequency k.
///
/// # Errors
/// As [`crate::aic::aic`], plus [`DlmError::DimensionMismatch`] for shapes of the wrong size and
/// [`DlmError::LinearAlgebra`] for a singular AIC.
pub fn pressure_coefficients(
    model: &AeroModel,
    shapes: &BoxShapes,
    mach: f64,
    reference_semichord: f64,
    reduced_frequency: f64,
) -> Result<Mat<c64>> {
    shapes.check(model)?;
    check_frequency(reduced_frequency)?;
    check_semichord(reference_semichord)?;
    let steady = steady_aic(model, mach)?;
    let inc = oscillatory_aic_increment(model, mach, reduced_frequency, reference_semichord)?;
    solve_pressures(
        &steady,
        inc,
        shapes,
        mach,
        reference_semichord,
        reduced_frequency,
    )
}

/// Q = Φ_fᵀ diag(A) ΔCp (nmodes × nmodes) [m³ per modal unit², i.e. force·length/q].
pub fn generalized_forces(
    model: &AeroModel,
    shapes: &BoxShapes,
    delta_cp: MatRef<'_, c64>,
) -> Mat<c64> {
    let m = shapes.force.ncols();
    let boxes = model.boxes();
    Mat::from_fn(m, delta_cp.ncols(), |i, j| {
        let mut s = c64::new(0.0, 0.0);
        for (b, bx) in boxes.iter().enumerate() {
            s += delta_cp[(b, j)] * (shapes.force[(b, i)] * bx.area);
        }
        s
    })
}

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

fn invalid(field: &str, problem: impl Into<String>) -> DlmError {
    DlmError::InvalidGafTable {
        field: field.into(),
        problem: problem.into(),
    }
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
        let mut matrices = Vec::with_capacity(file.matrices.len());
        for (l, rows) in file.matrices.iter().enumerate() {
            let m = complex_from_rows(rows, &format!("matrices[{l}]"))
                .map_err(|e| invalid(&format!("matrices[{l}]"), e.to_string()))?;
            matrices.push(m);
        }
        let table = GafTable {
            mach: file.mach,
            reference_semichord: file.reference_semichord,
            reduced_frequencies: file.reduced_frequencies,
            mode_names: file.mode_names,
            matrices,
        };
        table.validate()?;
        Ok(table)
    }

    /// Checks the table: Mach finite ≥ 0, b > 0, k's non-empty, finite, ≥ 0 and strictly
    /// increasing, one square nmodes × nmodes finite matrix per k, one name per mode.
    ///
    /// # Errors
    /// [`DlmError::InvalidGafTable`] naming the JSON field at fault.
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
    /// docs/theory.md).
    ///
    /// # Errors
    /// [`DlmError::Json`] for malformed JSON or missing/unknown fields, [`DlmError::InvalidGafTable`]
    /// for values that fail [`GafTable::validate`].
    pub fn from_json_str(text: &str) -> Result<GafTable> {
        let file: GafTableFile = serde_json::from_str(text).map_err(|e| DlmError::Json {
            message: e.to_string(),
        })?;
        GafTable::from_file(file)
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
    /// [`DlmError::Io`] when the file cannot be read, otherwise as [`GafTable::from_json_str`].
    pub fn read_json(path: impl AsRef<std::path::Path>) -> Result<GafTable> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| DlmError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        GafTable::from_json_str(&text)
    }

    /// Writes the table as pretty-printed JSON.
    ///
    /// # Errors
    /// [`DlmError::Io`] when the file cannot be written.
    pub fn write_json(&self, path: impl AsRef<std::path::Path>) -> Result<()> {
        let path = path.as_ref();
        std::fs::write(path, self.to_json_string()).map_err(|e| DlmError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })
    }
}

/// Validates the common inputs of a GAF computation.
fn check_inputs(mach: f64, reference_semichord: f64, reduced_frequencies: &[f64]) -> Result<()> {
    check_mach(mach)?;
    check_semichord(reference_semichord)?;
    if reduced_frequencies.is_empty() {
        return Err(DlmError::EmptyFrequencyList);
    }
    for &k in reduced_frequencies {
        check_frequency(k)?;
    }
    Ok(())
}

/// GAF table for mode shapes given directly at the boxes; reduced frequencies in parallel.
///
/// # Errors
/// As [`compute_gaf`].
pub fn compute_gaf_from_box_shapes(
    model: &AeroModel,
    shapes: &BoxShapes,
    mode_names: &[String],
    mach: f64,
    reference_semichord: f64,
    reduced_frequencies: &[f64],
) -> Result<GafTable> {
    check_inputs(mach, reference_semichord, reduced_frequencies)?;
    shapes.check(model)?;
    if mode_names.len() != shapes.mode_count() {
        return Err(DlmError::DimensionMismatch {
            what: "mode_names".into(),
            expected: format!("{} names (one per mode)", shapes.mode_count()),
            found: mode_names.len().to_string(),
        });
    }
    let steady = steady_aic(model, mach)?;
    // The LU solves of a group run in parallel over frequencies, so faer runs each one on its
    // calling thread (process-wide setting of asefin-core; a rayon-parallel faer LU here also
    // leaves the pool slow for the following assembly).
    asefin_core::use_sequential_linear_algebra();
    // Frequencies in groups whose increments fit in GROUP_BYTES: the box-pair geometry is shared
    // inside a group, the LU solves of a group run in parallel.
    let n = model.box_count().max(1);
    let per_matrix = n * n * std::mem::size_of::<c64>();
    let group = (GROUP_BYTES / per_matrix).clamp(1, reduced_frequencies.len());
    let mut matrices: Vec<Mat<c64>> = Vec::with_capacity(reduced_frequencies.len());
    for ks in reduced_frequencies.chunks(group) {
        let increments = oscillatory_aic_increments(model, mach, ks, reference_semichord)?;
        let q: Vec<Mat<c64>> = increments
            .into_par_iter()
            .zip(ks.par_iter())
            .map(|(inc, &k)| {
                let cp = solve_pressures(&steady, inc, shapes, mach, reference_semichord, k)?;
                Ok(generalized_forces(model, shapes, cp.as_ref()))
            })
            .collect::<Result<_>>()?;
        matrices.extend(q);
    }
    let table = GafTable {
        mach,
        reference_semichord,
        reduced_frequencies: reduced_frequencies.to_vec(),
        mode_names: mode_names.to_vec(),
        matrices,
    };
    table.validate()?;
    Ok(table)
}

/// GAF table Q(M, k) of structural mode shapes: `grid_positions` \[m\] (x, y used by the
/// infinite-plate spline), `shapes_w` ngrid × nmodes displacements along the surface normal
/// (+z) [m per modal unit], splined to the boxes ([`SurfaceSpline`]).
///
/// # Errors
/// [`DlmError::MachOutOfRange`], [`DlmError::EmptyFrequencyList`],
/// [`DlmError::InvalidReducedFrequency`], [`DlmError::InvalidReferenceSemichord`],
/// [`DlmError::DimensionMismatch`], [`DlmError::Spline`], [`DlmError::LinearAlgebra`],
/// [`DlmError::InvalidGafTable`] (e.g. k's not strictly increasing).
pub fn compute_gaf(
    model: &AeroModel,
    grid_positions: &[[f64; 3]],
    shapes_w: MatRef<'_, f64>,
    mode_names: &[String],
    mach: f64,
    reference_semichord: f64,
    reduced_frequencies: &[f64],
) -> Result<GafTable> {
    check_inputs(mach, reference_semichord, reduced_frequencies)?;
    if shapes_w.nrows() != grid_positions.len() {
        return Err(DlmError::DimensionMismatch {
            what: "shapes_w rows".into(),
            expected: format!("{} (one per grid point)", grid_positions.len()),
            found: shapes_w.nrows().to_string(),
        });
    }
    let xy: Vec<[f64; 2]> = grid_positions.iter().map(|p| [p[0], p[1]]).collect();
    let spline = SurfaceSpline::new(&xy)?;
    let shapes = spline.box_shapes(model, shapes_w)?;
    compute_gaf_from_box_shapes(
        model,
        &shapes,
        mode_names,
        mach,
        reference_semichord,
        reduced_frequencies,
    )
}

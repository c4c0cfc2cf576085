//! The generalized-matrix model: asefin's [`ModalModel`] and [`GafTable`] built from
//! Nastran's matrices (the model file's `[modes] source = "op4"` / `"f06"` and
//! `[aero] source = "op4"`), the same values a JSON import builds, so every analysis takes
//! them unchanged.
//!
//! - Modes ([`modal_model`]): M, K (and B) of the OP4 file, or the diagonal generalized masses
//!   and stiffnesses of an f06 REAL EIGENVALUES table. `hinge_mode = N` makes column N the
//!   rigid hinge mode ζ_c (canonical column 0; its K and B rows must be zero); without it a
//!   placeholder hinge column is added (mass: the mean of M's diagonal, no coupling, zero
//!   aerodynamics), which every flutter analysis holds, so the flutter problem is exactly the
//!   file's n modes. The model has no grids and no shapes ([`GeneralizedMatrices`]); the
//!   elastic frequencies listed are √(K_jj/M_jj)/2π, and the "total mass" is the sum of M's
//!   diagonal (not a physical mass).
//! - GAF ([`gaf_table`]): the `matrix` (QHH) matrices in MKAERO order, one per (Mach, k) pair of
//!   `machs` × `reduced_frequencies` (per Mach, every k) or of the `mkaero_bdf` deck's
//!   MKAERO1/MKAERO2 cards; the pairs at `[aero] mach` sorted by k, rows and columns in the
//!   modal model's canonical order ([`canonical_order`]). QHH is Nastran's Q per unit dynamic
//!   pressure, asefin's convention (force = q Q(k) ζ, docs/theory.md), taken as is.
//!
//! A key of the model file that names what the files do not hold comes back as
//! [`NastranError::Input`], naming the key; the model file's reader locates it. The keys
//! themselves are checked before any file is read ([`check_keys`]).

use crate::{Deck, F06, NastranError, Op4File, Op4Matrix, RealEigenRow, Result};
use asefin_aero::GafTable;
use asefin_aero::section::AeroSection;
use asefin_core::{KeyProblem, Mat, Source, c64};
use asefin_modal::fin_section::ModesSection;
use asefin_modal::{GeneralizedMatrices, ModalError, ModalModel};
use std::path::Path;

/// Which matrices of which file `[modes]` names.
#[derive(Debug, Clone, Copy)]
pub enum ModesMatrices<'a> {
    /// An OP4 file: the names of M (`mass`), K (`stiffness`) and B (`damping`); `None` where
    /// the key is absent (M and K are required).
    Op4 {
        /// Name of the generalized mass matrix.
        mass: Option<&'a str>,
        /// Name of the generalized stiffness matrix.
        stiffness: Option<&'a str>,
        /// Name of the generalized damping matrix (absent: none).
        damping: Option<&'a str>,
    },
    /// An f06 listing: the REAL EIGENVALUES table under this qualifier (`f06_table`,
    /// e.g. `ACTUAL MODES USED`).
    F06 {
        /// The table's qualifier.
        table: &'a str,
    },
}

/// `[modes]` of Nastran's generalized matrices.
#[derive(Debug, Clone, Copy)]
pub struct GeneralizedModes<'a> {
    /// The file, resolved against the model file.
    pub file: &'a Path,
    /// The file as the model file's `path` writes it (named in messages).
    pub path: &'a Path,
    /// Its matrices.
    pub matrices: ModesMatrices<'a>,
    /// 1-based file column of the rigid hinge mode (`hinge_mode`); `None`: a placeholder.
    pub hinge_mode: Option<usize>,
}

/// Where the (Mach, k) pairs of the GAF matrices come from.
#[derive(Debug, Clone, Copy)]
pub enum GafLayout<'a> {
    /// `machs` × `reduced_frequencies`: per Mach, every k.
    Lists {
        /// Mach numbers [-].
        machs: &'a [f64],
        /// Reduced frequencies k = ω b / U [-].
        reduced_frequencies: &'a [f64],
    },
    /// The MKAERO1/MKAERO2 cards of a deck (`mkaero_bdf`).
    Deck {
        /// The deck as the model file writes it (named in messages).
        path: &'a Path,
        /// The deck, resolved against the model file.
        file: &'a Path,
    },
}

/// `[aero] source = "op4"`: the GAF matrices of an OP4 file.
#[derive(Debug, Clone)]
pub struct GeneralizedGaf<'a> {
    /// The OP4 file, resolved against the model file.
    pub file: &'a Path,
    /// Name of the matrices (`matrix`, Nastran's `QHH`).
    pub matrix: &'a str,
    /// Mach number of the table [-] (`mach`).
    pub mach: f64,
    /// Largest |Mach − `mach`| of a matrix taken as at `mach` [-].
    pub mach_tolerance: f64,
    /// The (Mach, k) pairs; `None` when neither `machs` nor `mkaero_bdf` is given.
    pub layout: Option<GafLayout<'a>>,
    /// For each canonical mode, its column in the file's matrices ([`canonical_order`];
    /// `None` for a placeholder hinge, whose row and column are zero).
    pub order: &'a [Option<usize>],
    /// Reference semichord b of the reduced frequencies, in the matrices' length unit
    /// (Nastran's REFC/2; metres for an SI deck).
    pub reference_semichord: f64,
    /// The modal model's mode names, canonical order.
    pub mode_names: Vec<String>,
}

/// The generalized matrices of the file, in file order (n × n each).
struct FileMatrices {
    mass: Mat<f64>,
    stiffness: Mat<f64>,
    damping: Mat<f64>,
}

/// For canonical mode i (hinge first), the file column it is (`None`: the placeholder hinge
/// of a pure flutter model), for `file_modes` modes in the file and the 1-based `hinge_mode`.
///
/// ```
/// use asefin_nastran::generalized::canonical_order;
/// assert_eq!(canonical_order(Some(2), 3), [Some(1), Some(0), Some(2)]);
/// assert_eq!(canonical_order(None, 2), [None, Some(0), Some(1)]);
/// ```
pub fn canonical_order(hinge_mode: Option<usize>, file_modes: usize) -> Vec<Option<usize>> {
    match hinge_mode {
        Some(h) => std::iter::once(h - 1)
            .chain((0..file_modes).filter(|&j| j != h - 1))
            .map(Some)
            .collect(),
        None => std::iter::once(None)
            .chain((0..file_modes).map(Some))
            .collect(),
    }
}

/// The OP4 file `file` of `section.path`, its read errors named at that key.
fn read_op4(section: &str, file: &Path) -> Result<Op4File> {
    Op4File::read(file).map_err(|e| {
        KeyProblem::new(
            section,
            "path",
            file.display(),
            format!("the OP4 file: {e}"),
        )
        .into()
    })
}

/// Matrices named `name` (key `section.key`) of `op4`, or the error listing the names the file
/// has.
fn named<'a>(
    op4: &'a Op4File,
    section: &str,
    key: &str,
    name: &'a str,
) -> Result<Vec<&'a Op4Matrix>> {
    let found: Vec<_> = op4.all(name).collect();
    if found.is_empty() {
        let mut names: Vec<&str> = op4.matrices.iter().map(|m| m.name.as_str()).collect();
        names.dedup();
        let held = if names.is_empty() {
            "none".to_string()
        } else {
            names.join(", ")
        };
        return Err(KeyProblem::new(
            section,
            key,
            name,
            format!("no matrix of this name in the OP4 file (it holds: {held})"),
        )
        .into());
    }
    Ok(found)
}

/// M, K, B of `[modes]` (OP4 or f06), checked real and n × n.
fn file_matrices(spec: &GeneralizedModes<'_>) -> Result<FileMatrices> {
    let (mass_name, stiffness_name, damping_name) = match spec.matrices {
        ModesMatrices::F06 { table } => {
            let bad = |e: NastranError| -> NastranError {
                KeyProblem::new(
                    "modes",
                    "path",
                    spec.file.display(),
                    format!("the f06 listing: {e}"),
                )
                .into()
            };
            let f06 = F06::read(spec.file).map_err(bad)?;
            let table = f06.real_eigen_table(table, spec.file).map_err(bad)?;
            let n = table.rows.len();
            let diag = |v: &dyn Fn(&RealEigenRow) -> f64| {
                Mat::from_fn(n, n, |i, j| if i == j { v(&table.rows[i]) } else { 0.0 })
            };
            return Ok(FileMatrices {
                mass: diag(&|r| r.generalized_mass),
                stiffness: diag(&|r| r.generalized_stiffness),
                damping: Mat::zeros(n, n),
            });
        }
        ModesMatrices::Op4 {
            mass,
            stiffness,
            damping,
        } => (mass, stiffness, damping),
    };
    let op4 = read_op4("modes", spec.file)?;
    let real = |key: &str, name: &str| -> Result<Mat<f64>> {
        let m = named(&op4, "modes", key, name)?[0];
        match m.as_real() {
            Some(r) => Ok(r.clone()),
            None => Err(KeyProblem::new(
                "modes",
                key,
                name,
                "expected a real matrix, the OP4 file's is complex",
            )
            .into()),
        }
    };
    let (Some(mass_name), Some(stiffness_name)) = (mass_name, stiffness_name) else {
        return Err(
            KeyProblem::new("modes", "mass", "(absent)", "expected the names of M and K").into(),
        );
    };
    let mass = real("mass", mass_name)?;
    let n = mass.nrows();
    let mut checked = vec![("mass", mass_name, &mass)];
    let stiffness = real("stiffness", stiffness_name)?;
    let damping = match damping_name {
        Some(name) => Some((name, real("damping", name)?)),
        None => None,
    };
    checked.push(("stiffness", stiffness_name, &stiffness));
    if let Some((name, b)) = &damping {
        checked.push(("damping", name, b));
    }
    for (key, name, m) in checked {
        if m.nrows() != n || m.ncols() != n || n == 0 {
            return Err(KeyProblem::new(
                "modes",
                key,
                name,
                format!(
                    "expected a square {n} x {n} matrix (M is {} x {}), found {} x {}",
                    mass.nrows(),
                    mass.ncols(),
                    m.nrows(),
                    m.ncols()
                ),
            )
            .into());
        }
    }
    Ok(FileMatrices {
        damping: damping.map_or_else(|| Mat::zeros(n, n), |d| d.1),
        mass,
        stiffness,
    })
}

/// The modal model of Nastran's generalized matrices (module docs).
///
/// # Errors
/// [`NastranError::Input`] naming the `[modes]` key whose file, matrix or mode number does not
/// give a generalized model (not real, not square, mass not symmetric positive definite, the
/// hinge mode's stiffness row not zero); [`NastranError::Modal`] for other inconsistencies.
pub fn modal_model(spec: &GeneralizedModes<'_>) -> Result<ModalModel> {
    let g = file_matrices(spec)?;
    let n_file = g.mass.nrows();
    if n_file == 0 {
        return Err(KeyProblem::new(
            "modes",
            "path",
            spec.path.display(),
            "expected at least one mode, found none",
        )
        .into());
    }
    if let Some(h) = spec.hinge_mode.filter(|&h| h > n_file) {
        return Err(KeyProblem::new(
            "modes",
            "hinge_mode",
            h,
            format!("expected a mode number from 1 to {n_file} (the matrices' order)"),
        )
        .into());
    }
    check_mass(&g.mass).map_err(|reason| {
        let (key, value) = match spec.matrices {
            ModesMatrices::Op4 {
                mass: Some(name), ..
            } => ("mass", name.to_string()),
            _ => ("path", spec.path.display().to_string()),
        };
        KeyProblem::new(
            "modes",
            key,
            value,
            format!("the generalized mass matrix: {reason}"),
        )
    })?;
    let order = canonical_order(spec.hinge_mode, n_file);
    let n = order.len();
    let placeholder_mass = (0..n_file).map(|i| g.mass[(i, i)]).sum::<f64>() / n_file as f64;
    // Canonical order: the hinge (the placeholder's mass on its diagonal) first.
    let canonical = |m: &Mat<f64>, fill: f64| {
        Mat::from_fn(n, n, |i, j| match (order[i], order[j]) {
            (Some(a), Some(b)) => m[(a, b)],
            (None, None) => fill,
            _ => 0.0,
        })
    };
    let name = |i: usize| match (order[i], spec.hinge_mode) {
        (None, _) => "hinge (placeholder)".to_string(),
        (Some(j), Some(h)) if j + 1 == h => format!("hinge (mode {h})"),
        (Some(j), _) => format!("mode {}", j + 1),
    };
    let matrices = GeneralizedMatrices {
        mode_names: (0..n).map(name).collect(),
        mass: canonical(&g.mass, placeholder_mass),
        stiffness: canonical(&g.stiffness, 0.0),
        damping: canonical(&g.damping, 0.0),
        hinge_mode: 0,
        total_mass: (0..n_file).map(|i| g.mass[(i, i)]).sum(),
    };
    ModalModel::from_generalized(matrices).map_err(|e| modal_error(spec, e))
}

/// An inconsistency of the imported matrices, named at the key that names them.
fn modal_error(spec: &GeneralizedModes<'_>, e: ModalError) -> NastranError {
    let ModalError::InvalidModalData { field, reason } = &e else {
        return e.into();
    };
    let (mass, stiffness, damping) = match spec.matrices {
        ModesMatrices::Op4 {
            mass,
            stiffness,
            damping,
        } => (mass, stiffness, damping),
        ModesMatrices::F06 { .. } => (None, None, None),
    };
    let key = match field.as_str() {
        _ if reason.contains("hinge row") => "hinge_mode",
        "mass" | "stiffness" | "damping" => field.as_str(),
        _ => return e.into(),
    };
    let value = match key {
        "hinge_mode" => spec.hinge_mode.map_or(String::new(), |h| h.to_string()),
        _ if matches!(spec.matrices, ModesMatrices::F06 { .. }) => spec.path.display().to_string(),
        "mass" => mass.unwrap_or_default().to_string(),
        "stiffness" => stiffness.unwrap_or_default().to_string(),
        _ => damping.unwrap_or_default().to_string(),
    };
    let key = if matches!(spec.matrices, ModesMatrices::F06 { .. }) && key != "hinge_mode" {
        "path"
    } else {
        key
    };
    KeyProblem::new(
        "modes",
        key,
        value,
        format!("the generalized {field} matrix: {reason}"),
    )
    .into()
}

/// The GAF table of `[aero] source = "op4"` (module docs).
///
/// # Errors
/// [`NastranError::Input`] naming the `[aero]` key whose matrices, layout or Mach number do not
/// give a table for the modal model (wrong order, a pair count that is not the matrices', no
/// matrix at `mach`, a reduced frequency twice, an invalid table).
pub fn gaf_table(spec: &GeneralizedGaf<'_>) -> Result<GafTable> {
    let op4 = read_op4("aero", spec.file)?;
    let name = spec.matrix;
    let matrices = named(&op4, "aero", "matrix", name)?;
    let order = spec.order;
    let n = order.len();
    let n_file = order.iter().flatten().count();
    if let Some(q) = matrices
        .iter()
        .find(|q| q.nrows() != n_file || q.ncols() != n_file)
    {
        return Err(KeyProblem::new(
            "aero",
            "matrix",
            name,
            format!(
                "expected {n_file} x {n_file} matrices (the modes' order), found {} x {} (line {} of the OP4 file)",
                q.nrows(),
                q.ncols(),
                q.line
            ),
        )
        .into());
    }
    let (pairs, layout_key) = mach_k_pairs(spec.layout)?;
    if pairs.len() != matrices.len() {
        return Err(KeyProblem::new(
            "aero",
            layout_key,
            format!("({} (Mach, k) pairs)", pairs.len()),
            format!(
                "expected one (Mach, k) pair per {name} matrix: the OP4 file holds {}",
                matrices.len()
            ),
        )
        .into());
    }
    let mut at: Vec<(f64, &Op4Matrix)> = pairs
        .iter()
        .zip(&matrices)
        .filter(|((m, _), _)| (m - spec.mach).abs() <= spec.mach_tolerance)
        .map(|((_, k), q)| (*k, *q))
        .collect();
    if at.is_empty() {
        let mut machs: Vec<f64> = pairs.iter().map(|p| p.0).collect();
        machs.sort_by(f64::total_cmp);
        machs.dedup();
        return Err(KeyProblem::new(
            "aero",
            "mach",
            spec.mach,
            format!("expected one of the Mach numbers of the {name} table: {machs:?}"),
        )
        .into());
    }
    at.sort_by(|x, y| x.0.total_cmp(&y.0));
    if let Some(w) = at
        .windows(2)
        .find(|w| w[1].0 - w[0].0 <= 1e-12 * w[1].0.abs())
    {
        return Err(KeyProblem::new(
            "aero",
            layout_key,
            format!("(k = {} twice at Mach {})", w[0].0, spec.mach),
            "expected distinct reduced frequencies at each Mach number",
        )
        .into());
    }
    let zero = c64::new(0.0, 0.0);
    let table = GafTable {
        mach: spec.mach,
        reference_semichord: spec.reference_semichord,
        reduced_frequencies: at.iter().map(|x| x.0).collect(),
        mode_names: spec.mode_names.clone(),
        matrices: at
            .iter()
            .map(|(_, q)| {
                let q = q.to_complex();
                Mat::from_fn(n, n, |i, j| match (order[i], order[j]) {
                    (Some(r), Some(c)) => q[(r, c)],
                    _ => zero,
                })
            })
            .collect(),
    };
    table
        .validate()
        .map_err(|e| KeyProblem::new("aero", "matrix", name, e.to_string()))?;
    Ok(table)
}

/// The (Mach, k) pairs of the OP4 layout and the key that gives them.
fn mach_k_pairs(layout: Option<GafLayout<'_>>) -> Result<(Vec<(f64, f64)>, &'static str)> {
    match layout {
        Some(GafLayout::Lists {
            machs,
            reduced_frequencies,
        }) => {
            let pairs = machs
                .iter()
                .flat_map(|&m| reduced_frequencies.iter().map(move |&k| (m, k)))
                .collect();
            Ok((pairs, "machs"))
        }
        None => {
            Err(KeyProblem::new("aero", "machs", "(absent)", "expected machs or mkaero_bdf").into())
        }
        Some(GafLayout::Deck { path, file }) => {
            let bad = |e: NastranError| -> NastranError {
                KeyProblem::new(
                    "aero",
                    "mkaero_bdf",
                    path.display(),
                    format!("the deck: {e}"),
                )
                .into()
            };
            let deck = Deck::read(file).map_err(bad)?;
            let pairs = crate::bulk::mkaero_deck_pairs(&deck).map_err(bad)?;
            if pairs.is_empty() {
                return Err(KeyProblem::new(
                    "aero",
                    "mkaero_bdf",
                    path.display(),
                    "the deck has no MKAERO1 or MKAERO2 card",
                )
                .into());
            }
            Ok((pairs, "mkaero_bdf"))
        }
    }
}

/// Why `mass` is not a generalized mass matrix (symmetric to 1e-9 relative, positive
/// definite), if it is not.
fn check_mass(mass: &Mat<f64>) -> std::result::Result<(), String> {
    let asymmetry = asefin_core::linalg::asymmetry(mass.as_ref());
    if asymmetry > 1e-9 {
        return Err(format!(
            "not symmetric (relative asymmetry {asymmetry:.3e})"
        ));
    }
    asefin_core::linalg::Cholesky::factor(mass.as_ref(), "mass")
        .map(|_| ())
        .map_err(|_| "not positive definite".to_string())
}

/// What the model file gives beside `[modes]` and `[aero]`, for [`check_keys`].
#[derive(Debug, Clone, Copy)]
pub struct GivenKeys {
    /// `[modes] damping_ratio` is written in the file (not the default).
    pub damping_ratio: bool,
    /// `[aero] reduced_frequencies` is written in the file (not the default).
    pub reduced_frequencies: bool,
    /// Whether `[actuator]`, `[controller]` and `[nonlinearities]` are given.
    pub loop_sections: [(&'static str, bool); 3],
}

/// Checks that the generalized-matrix keys of `[modes]` and `[aero]` fit together, before any
/// file is read: the OP4 keys with `source = "op4"` only, the files and matrix names named, a
/// 1-based hinge mode, no computed aerodynamics on modes without shapes, no actuator on a
/// model without a hinge mode (`given` says what else the model file gives).
///
/// # Errors
/// The first key that does not fit, with its value and what is expected.
pub fn check_keys(
    m: &ModesSection,
    aero: Option<&AeroSection>,
    given: &GivenKeys,
) -> std::result::Result<(), KeyProblem> {
    let op4_keys = [
        ("mass", m.mass.is_some()),
        ("stiffness", m.stiffness.is_some()),
        ("damping", m.damping.is_some()),
    ];
    let only = |section: &str, key: &str, sources: &str| {
        KeyProblem::new(
            section,
            key,
            "(given)",
            format!("this key applies to source = {sources} only: remove it"),
        )
    };
    if m.source != Source::Op4
        && let Some((key, _)) = op4_keys.iter().find(|k| k.1)
    {
        return Err(only("modes", key, "\"op4\""));
    }
    if !m.source.is_nastran() && m.hinge_mode.is_some() {
        return Err(only("modes", "hinge_mode", "\"op4\" or \"f06\""));
    }
    if m.source != Source::F06 && m.f06_table.is_some() {
        return Err(only("modes", "f06_table", "\"f06\""));
    }
    if let Some(a) = aero {
        for (key, given) in [
            ("matrix", a.matrix.is_some()),
            ("machs", a.machs.is_some()),
            ("mkaero_bdf", a.mkaero_bdf.is_some()),
        ] {
            if given && a.source != Source::Op4 {
                return Err(only("aero", key, "\"op4\""));
            }
        }
        if a.source == Source::F06 {
            return Err(KeyProblem::new(
                "aero",
                "source",
                "f06",
                "expected \"compute\", \"file\" or \"op4\" (an f06 listing holds no GAF matrices)",
            ));
        }
        if a.source == Source::Op4 {
            check_op4_aero(a, given.reduced_frequencies)?;
        }
    }
    if !m.source.is_nastran() {
        return Ok(());
    }
    let source = m.source.name();
    if m.path.is_none() {
        return Err(KeyProblem::new(
            "modes",
            "path",
            "(absent)",
            format!("expected the {source} file (relative to the model file)"),
        ));
    }
    if m.source == Source::Op4 {
        for (key, given) in &op4_keys[..2] {
            if !given {
                return Err(KeyProblem::new(
                    "modes",
                    key,
                    "(absent)",
                    "expected the name of the matrix in the OP4 file (e.g. \"MHH\", \"KHH\")",
                ));
            }
        }
    }
    if m.hinge_mode == Some(0) {
        return Err(KeyProblem::new(
            "modes",
            "hinge_mode",
            0,
            "expected a 1-based mode number (column of the matrices)",
        ));
    }
    if given.damping_ratio {
        return Err(KeyProblem::new(
            "modes",
            "damping_ratio",
            m.damping_ratio,
            "imported generalized matrices carry their own damping: remove damping_ratio (source = \"op4\" takes damping = \"BHH\")",
        ));
    }
    if let Some(a) = aero
        && a.source == Source::Compute
    {
        return Err(KeyProblem::new(
            "aero",
            "source",
            "compute",
            format!(
                "expected \"op4\" or \"file\": modes from source = \"{source}\" have no mode shapes to compute aerodynamics on"
            ),
        ));
    }
    if m.hinge_mode.is_none() {
        for (section, given) in given.loop_sections {
            if given {
                return Err(KeyProblem::new(
                    section,
                    "",
                    format!("[{section}]"),
                    "a generalized-matrix model without [modes] hinge_mode is a pure flutter model: it has no hinge for an actuator (name the hinge mode, or remove this section)",
                ));
            }
        }
    }
    Ok(())
}

/// `[aero] source = "op4"`: the file, the matrix name, the reference semichord and one
/// (Mach, k) layout (`ks_given`: the model file gives `reduced_frequencies`).
fn check_op4_aero(a: &AeroSection, ks_given: bool) -> std::result::Result<(), KeyProblem> {
    for (key, given, what) in [
        (
            "path",
            a.path.is_some(),
            "the OP4 file (relative to the model file)",
        ),
        (
            "matrix",
            a.matrix.is_some(),
            "the name of the GAF matrices in the OP4 file (e.g. \"QHH\")",
        ),
        (
            "reference_semichord",
            a.reference_semichord.is_some(),
            "the reference semichord b of the table's k = ωb/U, in the matrices' length unit (Nastran's REFC/2)",
        ),
    ] {
        if !given {
            return Err(KeyProblem::new(
                "aero",
                key,
                "(absent)",
                format!("expected {what}"),
            ));
        }
    }
    match (&a.machs, &a.mkaero_bdf) {
        (Some(_), Some(_)) => Err(KeyProblem::new(
            "aero",
            "mkaero_bdf",
            "(given with machs)",
            "expected either machs with reduced_frequencies or mkaero_bdf, not both",
        )),
        (None, None) => Err(KeyProblem::new(
            "aero",
            "machs",
            "(absent)",
            "expected the (Mach, k) layout of the OP4 matrices: machs and reduced_frequencies (MKAERO1 order), or mkaero_bdf",
        )),
        (Some(machs), None) => {
            if !ks_given {
                return Err(KeyProblem::new(
                    "aero",
                    "reduced_frequencies",
                    "(absent)",
                    "expected the k list of the OP4's MKAERO1 layout (with machs)",
                ));
            }
            if machs.is_empty() {
                return Err(KeyProblem::new(
                    "aero",
                    "machs",
                    "[]",
                    "expected at least one Mach number",
                ));
            }
            if let Some(bad) = machs.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
                return Err(KeyProblem::new(
                    "aero",
                    "machs",
                    bad,
                    "expected Mach numbers >= 0",
                ));
            }
            Ok(())
        }
        (None, Some(_)) if ks_given => Err(KeyProblem::new(
            "aero",
            "reduced_frequencies",
            "(given with mkaero_bdf)",
            "the deck's MKAERO cards give the reduced frequencies: remove this key",
        )),
        (None, Some(_)) => Ok(()),
    }
}

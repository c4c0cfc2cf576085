//! The series behind the aerodynamic figures (drawn by the `asefin` facade): one GAF element
//! Q_ij against the reduced frequency, and the chordwise pressure jump ΔCp of one strip.

use crate::error::{AeroError, Result};
use crate::geometry::AeroModel;
use crate::table::GafTable;
use asefin_core::{MatRef, c64};

/// Q_ij(k) of `table` at each of its reduced frequencies (`table.reduced_frequencies`), in
/// the table's units \[m³ per modal unit²\].
///
/// # Errors
/// [`AeroError::IndexOutOfRange`] for a mode index ≥ the mode count.
pub fn gaf_element(table: &GafTable, i: usize, j: usize) -> Result<Vec<c64>> {
    let n = table.mode_count();
    for idx in [i, j] {
        if idx >= n {
            return Err(AeroError::IndexOutOfRange {
                what: "GAF mode".into(),
                index: idx,
                count: n,
            });
        }
    }
    Ok(table.matrices.iter().map(|m| m[(i, j)]).collect())
}

/// The chordwise pressure jump of one strip: ΔCp at each box's quarter-chord point.
#[derive(Debug, Clone, PartialEq)]
pub struct ChordwisePressure {
    /// Chordwise position x/c of each box's force point from the strip's leading edge \[-\].
    pub x_over_c: Vec<f64>,
    /// ΔCp of each box (complex amplitude, per unit modal coordinate) \[-\].
    pub delta_cp: Vec<c64>,
}

/// ΔCp of strip `strip` of surface `surface` against x/c, from the pressure jumps `delta_cp`
/// (nbox × nmodes, e.g. from [`crate::dlm::gaf::pressure_coefficients`]) of mode column `mode`.
///
/// # Errors
/// [`AeroError::DimensionMismatch`] when `delta_cp` does not have one row per box,
/// [`AeroError::IndexOutOfRange`] for a mode or strip that does not exist.
pub fn chordwise_pressure(
    model: &AeroModel,
    delta_cp: MatRef<'_, c64>,
    mode: usize,
    surface: usize,
    strip: usize,
) -> Result<ChordwisePressure> {
    if delta_cp.nrows() != model.box_count() {
        return Err(AeroError::DimensionMismatch {
            what: "delta_cp rows".into(),
            expected: model.box_count().to_string(),
            found: delta_cp.nrows().to_string(),
        });
    }
    if mode >= delta_cp.ncols() {
        return Err(AeroError::IndexOutOfRange {
            what: "mode".into(),
            index: mode,
            count: delta_cp.ncols(),
        });
    }
    let mut x = Vec::new();
    let mut y = Vec::new();
    for (b, bx) in model.boxes().iter().enumerate() {
        if bx.surface == surface && bx.strip_index == strip {
            x.push((bx.force_point[0] - bx.strip_leading_edge_x) / bx.strip_chord);
            y.push(delta_cp[(b, mode)]);
        }
    }
    if x.is_empty() {
        return Err(AeroError::IndexOutOfRange {
            what: format!("strip of surface {surface}"),
            index: strip,
            count: 0,
        });
    }
    Ok(ChordwisePressure {
        x_over_c: x,
        delta_cp: y,
    })
}

//! SVG plots of what engineers look at: Re/Im of a GAF entry Q_ij against k, and the chordwise
//! ΔCp distribution of a strip (plotters, SVG backend: no fonts needed).

use crate::error::{AeroError, Result};
use crate::geometry::AeroModel;
use crate::table::GafTable;
use asefin_core::{MatRef, c64};
use plotters::prelude::*;
use std::path::Path;

fn plot_error(path: &Path, e: impl std::fmt::Display) -> AeroError {
    AeroError::Plot {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = 0.05 * (hi - lo).max(1e-12 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// Draws two curves (real and imaginary parts) against x into an SVG file.
fn draw_complex(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    x: &[f64],
    y: &[c64],
) -> Result<()> {
    let root = SVGBackend::new(path, (800, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let (x0, x1) = range(x.iter().copied());
    let (y0, y1) = range(y.iter().flat_map(|z| [z.re, z.im]));
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .draw()
        .map_err(|e| plot_error(path, e))?;
    let re: Vec<(f64, f64)> = x.iter().zip(y).map(|(&a, b)| (a, b.re)).collect();
    let im: Vec<(f64, f64)> = x.iter().zip(y).map(|(&a, b)| (a, b.im)).collect();
    chart
        .draw_series(LineSeries::new(re.clone(), BLUE.stroke_width(2)))
        .map_err(|e| plot_error(path, e))?
        .label("real part")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .draw_series(re.iter().map(|&p| Circle::new(p, 3, BLUE.filled())))
        .map_err(|e| plot_error(path, e))?;
    chart
        .draw_series(LineSeries::new(im.clone(), RED.stroke_width(2)))
        .map_err(|e| plot_error(path, e))?
        .label("imaginary part")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart
        .draw_series(im.iter().map(|&p| Circle::new(p, 3, RED.filled())))
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| plot_error(path, e))?;
    root.present().map_err(|e| plot_error(path, e))?;
    Ok(())
}

/// Writes an SVG plot of Re Q_ij(k) and Im Q_ij(k) against the reduced frequency.
///
/// # Errors
/// [`AeroError::IndexOutOfRange`] for a mode index ≥ the mode count, [`AeroError::Plot`] when the
/// file cannot be written.
pub fn write_gaf_plot_svg(
    table: &GafTable,
    i: usize,
    j: usize,
    path: impl AsRef<Path>,
) -> Result<()> {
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
    let q: Vec<c64> = table.matrices.iter().map(|m| m[(i, j)]).collect();
    let title = format!(
        "Q[{}, {}] ({} ← {}), M = {}",
        i, j, table.mode_names[i], table.mode_names[j], table.mach
    );
    draw_complex(
        path.as_ref(),
        &title,
        "reduced frequency k = ωb/U",
        "Q_ij [m³ per modal unit²]",
        &table.reduced_frequencies,
        &q,
    )
}

/// Writes an SVG plot of the chordwise pressure jump ΔCp (real and imaginary parts) of strip
/// `strip` of surface `surface` against x/c, from the pressure jumps `delta_cp` (nbox × nmodes,
/// e.g. from [`crate::dlm::gaf::pressure_coefficients`]) of mode column `mode`.
///
/// # Errors
/// [`AeroError::IndexOutOfRange`] for a strip or mode that does not exist,
/// [`AeroError::DimensionMismatch`] when `delta_cp` does not have one row per box,
/// [`AeroError::Plot`] when the file cannot be written.
pub fn write_pressure_plot_svg(
    model: &AeroModel,
    delta_cp: MatRef<'_, c64>,
    mode: usize,
    surface: usize,
    strip: usize,
    title: &str,
    path: impl AsRef<Path>,
) -> Result<()> {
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
    draw_complex(
        path.as_ref(),
        title,
        "x/c (box quarter-chord points)",
        "ΔCp",
        &x,
        &y,
    )
}

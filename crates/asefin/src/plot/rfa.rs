//! RFA figures: Re and Im of a GAF element from the table (markers) and from the rational
//! function approximation (line), data from [`asefin_rfa::output::element_fit_series`].

use super::{Result, draw_error, padded_range};
use asefin_core::{Mat, c64};
use asefin_rfa::RationalApproximation;
use asefin_rfa::output::element_fit_series;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Picks the real or imaginary part of a complex value.
type Part = fn(c64) -> f64;

/// SVG (as text, 720 × 720 px) of element (row, col): Re and Im of the table's Q_ij(k)
/// (markers) and of the fit Q̂_ij(i·k) (lines, 201 points over 0 … k_max), one panel each.
///
/// # Errors
/// [`super::PlotError::Rfa`] for an element outside the table or an invalid table,
/// [`super::PlotError::Draw`] when drawing fails.
pub fn element_plot_svg(
    reduced_frequencies: &[f64],
    matrices: &[Mat<c64>],
    fit: &dyn RationalApproximation,
    row: usize,
    col: usize,
) -> Result<String> {
    let s = element_fit_series(reduced_frequencies, matrices, fit, row, col)?;
    let figure = PathBuf::from(format!("plot of Q[{row}][{col}]"));
    let err = |e: &dyn std::fmt::Display| draw_error(&figure, e);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let panels = root.split_evenly((2, 1));
        let parts: [(&str, Part); 2] = [("Re", |z| z.re), ("Im", |z| z.im)];
        for (panel, (name, part)) in panels.iter().zip(parts) {
            let values = s.fit_q.iter().chain(&s.table_q).map(|z| part(*z));
            let (lo, hi) = padded_range(values, 0.08).unwrap_or((-1.0, 1.0));
            let mut chart = ChartBuilder::on(panel)
                .caption(
                    format!(
                        "{name} Q[{row}][{col}] ({}: line, table: circles)",
                        fit.method()
                    ),
                    ("sans-serif", 18),
                )
                .margin(12)
                .x_label_area_size(36)
                .y_label_area_size(64)
                .build_cartesian_2d(0.0..s.k_max, lo..hi)
                .map_err(|e| err(&e))?;
            chart
                .configure_mesh()
                .x_desc("reduced frequency k")
                .y_desc(format!("{name} Q"))
                .draw()
                .map_err(|e| err(&e))?;
            chart
                .draw_series(LineSeries::new(
                    s.fit_k.iter().zip(&s.fit_q).map(|(k, z)| (*k, part(*z))),
                    BLUE.stroke_width(2),
                ))
                .map_err(|e| err(&e))?;
            chart
                .draw_series(
                    s.table_k
                        .iter()
                        .zip(&s.table_q)
                        .map(|(k, z)| Circle::new((*k, part(*z)), 4, RED.filled())),
                )
                .map_err(|e| err(&e))?;
        }
        root.present().map_err(|e| err(&e))?;
    }
    Ok(svg)
}

/// Writes `q_<i>_<j>.svg` ([`element_plot_svg`]) for every element of the table into `dir`
/// (created if missing); returns the paths.
///
/// # Errors
/// [`super::PlotError::Draw`] when the directory or a file cannot be written, and the errors
/// of [`element_plot_svg`].
pub fn write_plots(
    dir: &Path,
    reduced_frequencies: &[f64],
    matrices: &[Mat<c64>],
    fit: &dyn RationalApproximation,
) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| draw_error(dir, e))?;
    if matrices.is_empty() {
        // No element to draw: report what is wrong with the table.
        element_fit_series(reduced_frequencies, matrices, fit, 0, 0)?;
    }
    let (rows, cols) = matrices.first().map_or((0, 0), |m| (m.nrows(), m.ncols()));
    let mut paths = Vec::with_capacity(rows * cols);
    for i in 0..rows {
        for j in 0..cols {
            let svg = element_plot_svg(reduced_frequencies, matrices, fit, i, j)?;
            let path = dir.join(format!("q_{i}_{j}.svg"));
            super::write_svg(&path, &svg)?;
            paths.push(path);
        }
    }
    Ok(paths)
}

#[cfg(test)]
mod tests {
    use super::*;
    use asefin_rfa::{RogerOptions, fit_roger};

    use crate::report::rfa::tests::sample;

    /// The SVG has both panels' captions and one circle per table sample per panel; an element
    /// outside the table is refused; `write_plots` writes one file per element.
    #[test]
    fn plot_svg_shows_data_and_fit() {
        let (k, q) = sample();
        let fit = fit_roger(&k, &q, &RogerOptions::with_lags(vec![0.2])).unwrap();
        let svg = element_plot_svg(&k, &q, &fit, 1, 0).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("Re Q[1][0]") && svg.contains("Im Q[1][0]")
        );
        assert_eq!(svg.matches("<circle").count(), 2 * k.len());
        assert!(svg.contains("<polyline"));
        assert!(element_plot_svg(&k, &q, &fit, 2, 0).is_err());
        let dir = std::env::temp_dir().join(format!("asefin-plot-rfa-{}", std::process::id()));
        let paths = write_plots(&dir, &k, &q, &fit).unwrap();
        assert_eq!(paths.len(), 4);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

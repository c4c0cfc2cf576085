//! Monte Carlo figures: the histogram and the empirical CDF of an output with its requirement
//! line, and the tornado chart of its rank-correlation sensitivities.

use super::{Curve, PALETTE, Result, draw_error, padded_range};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;

/// The chart of these figures.
type Chart<'a> = ChartContext<'a, SVGBackend<'a>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draws a 900 × 600 chart into an SVG string and writes it to `path`.
fn svg_chart(
    path: &Path,
    x: (f64, f64),
    y: (f64, f64),
    title: &str,
    labels: (&str, &str),
    draw: impl FnOnce(&mut Chart<'_>) -> std::result::Result<(), String>,
) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| draw_error(path, e);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc(labels.0)
            .y_desc(labels.1)
            .draw()
            .map_err(|e| err(&e))?;
        draw(&mut chart).map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    super::write_svg(path, &svg)
}

/// Histogram of the finite `values` (⌈√n⌉ bins, 5 to 50) with a vertical red line at
/// `requirement`, into the SVG file `path`.
pub fn write_histogram_svg(
    path: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    requirement: Option<f64>,
) -> Result<()> {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let (x0, x1) = padded_range(finite.iter().copied().chain(requirement), 0.05)
        .ok_or_else(|| draw_error(path, "no finite data to plot"))?;
    let (lo, hi) = padded_range(finite.iter().copied(), 0.0)
        .ok_or_else(|| draw_error(path, "no finite data to plot"))?;
    let bins = ((finite.len() as f64).sqrt().ceil() as usize).clamp(5, 50);
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0usize; bins];
    for v in &finite {
        let b = (((v - lo) / width) as usize).min(bins - 1);
        counts[b] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1) as f64 * 1.1;
    svg_chart(
        path,
        (x0, x1),
        (0.0, top),
        title,
        (x_label, "samples"),
        |chart| {
            chart
                .draw_series(counts.iter().enumerate().map(|(i, &c)| {
                    let a = lo + i as f64 * width;
                    Rectangle::new(
                        [(a, 0.0), (a + width, c as f64)],
                        PALETTE[0].mix(0.6).filled(),
                    )
                }))
                .map_err(|e| e.to_string())?;
            if let Some(r) = requirement {
                chart
                    .draw_series(LineSeries::new([(r, 0.0), (r, top)], RED.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(format!("requirement {r}"))
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
                super::draw_legend(chart, SeriesLabelPosition::UpperLeft, 0.8)?;
            }
            Ok(())
        },
    )
}

/// Empirical CDF F̂(x) = #{xᵢ ≤ x}/n of `values` (NaN excluded; +∞ counted in n, so the curve
/// ends below 1 when some values are beyond the analysed range) with a vertical red line at
/// `requirement`, into the SVG file `path`.
pub fn write_ecdf_svg(
    path: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    requirement: Option<f64>,
) -> Result<()> {
    let mut sorted: Vec<f64> = values.iter().copied().filter(|v| !v.is_nan()).collect();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len() as f64;
    let mut x = Vec::with_capacity(2 * sorted.len());
    let mut y = Vec::with_capacity(2 * sorted.len());
    for (i, &v) in sorted.iter().enumerate().filter(|(_, v)| v.is_finite()) {
        x.extend([v, v]);
        y.extend([i as f64 / n, (i + 1) as f64 / n]);
    }
    let curve = Curve::new("empirical CDF", &x, &y);
    let (x0, x1) = padded_range(x.iter().copied().chain(requirement), 0.05)
        .ok_or_else(|| draw_error(path, "no finite data to plot"))?;
    svg_chart(
        path,
        (x0, x1),
        (0.0, 1.05),
        title,
        (x_label, "probability of a smaller value"),
        |chart| {
            let points: Vec<(f64, f64)> = curve
                .x
                .iter()
                .copied()
                .zip(curve.y.iter().copied())
                .collect();
            chart
                .draw_series(LineSeries::new(points, PALETTE[0].stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(curve.label)
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], PALETTE[0]));
            if let Some(r) = requirement {
                chart
                    .draw_series(LineSeries::new([(r, 0.0), (r, 1.05)], RED.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(format!("requirement {r}"))
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
            }
            super::draw_legend(chart, SeriesLabelPosition::UpperLeft, 0.8)
        },
    )
}

/// Tornado chart: one horizontal bar per `(label, value)` (values in [−1, 1], e.g. Spearman
/// correlations), largest |value| on top, into the SVG file `path`.
pub fn write_tornado_svg(path: &Path, title: &str, bars: &[(String, f64)]) -> Result<()> {
    let mut bars: Vec<&(String, f64)> = bars.iter().filter(|b| b.1.is_finite()).collect();
    if bars.is_empty() {
        return Err(draw_error(path, "no finite data to plot"));
    }
    // Ascending |value| from the bottom: the largest bar is drawn on top.
    bars.sort_by(|a, b| a.1.abs().total_cmp(&b.1.abs()).then(b.0.cmp(&a.0)));
    let n = bars.len() as f64;
    svg_chart(
        path,
        (-1.1, 1.1),
        (0.0, n),
        title,
        ("rank correlation", ""),
        |chart| {
            for (i, (label, v)) in bars.iter().map(|b| (&b.0, b.1)).enumerate() {
                let y = i as f64;
                let color = if v >= 0.0 { PALETTE[0] } else { PALETTE[1] };
                chart
                    .draw_series([Rectangle::new(
                        [(0.0_f64.min(v), y + 0.15), (0.0_f64.max(v), y + 0.85)],
                        color.mix(0.7).filled(),
                    )])
                    .map_err(|e| e.to_string())?;
                // The label on the side opposite its bar.
                let x = if v >= 0.0 { -1.05 } else { 0.05 };
                chart
                    .draw_series([Text::new(
                        format!("{label} ({v:+.3})"),
                        (x, y + 0.6),
                        ("sans-serif", 14),
                    )])
                    .map_err(|e| e.to_string())?;
            }
            chart
                .draw_series(LineSeries::new([(0.0, 0.0), (0.0, n)], BLACK))
                .map_err(|e| e.to_string())?;
            Ok(())
        },
    )
}

//! Every figure asefin draws, in one place: the physics crates return series and tables, this
//! module turns them into SVG files (plotters' SVG backend, which needs no fonts: text is
//! written as SVG `<text>`).
//!
//! | figure | module | data from |
//! |---|---|---|
//! | plan-view mode shape | [`modes`] | `asefin_modal::ModalModel` |
//! | ply layup of a laminate | [`layup`] | the model's `[[plies]]` |
//! | plan-view thickness | [`thickness`] | `asefin_modal::FinSummary` |
//! | Re/Im Q_ij(k), chordwise ΔCp | [`gaf`] | [`asefin_aero::series`] |
//! | RFA data vs fit | [`rfa`] | [`asefin_rfa::output::element_fit_series`] |
//! | time histories | [`time`] | `asefin_sim::TimeHistory` |
//! | step response with Table 1 and the actuator's limits | [`step`] | [`crate::analyses::StepResponse`] |
//! | Bode (forward path) | [`bode`] | `asefin_actuator::bode::BodeData` |
//! | Nyquist (forward path, margins marked) | [`nyquist`] | `BodeData` and `asefin_analysis::Margins` |
//! | V-g, V-f, root locus, margins vs a parameter | [`flutter`] | `asefin_analysis` branches and margins |
//! | Monte Carlo histogram, empirical CDF, tornado | [`statistics`] | `asefin_analysis::montecarlo` |
//! | altitude vs Mach boundary, margin map | [`envelope`] | [`crate::envelope::EnvelopeResult`] |
//! | LCO amplitude/δ vs U/U_flutter | [`lco`] | [`crate::lco::LcoReport`] |
//!
//! Shared here: one [`Curve`] (a labelled x–y series), one padded axis range
//! ([`padded_range`]) and one error type ([`PlotError`]).

pub mod bode;
pub mod envelope;
pub mod flutter;
pub mod gaf;
pub mod layup;
pub mod lco;
pub mod modes;
pub mod nyquist;
pub mod rfa;
pub mod statistics;
pub mod step;
pub mod thickness;
pub mod time;

pub use bode::write_bode_svg;
pub use envelope::{write_envelope_svg, write_margin_map_svg};
pub use flutter::{plot_margins_svg, plot_root_locus_svg, plot_vf_svg, plot_vg_svg};
pub use gaf::{write_gaf_plot_svg, write_pressure_plot_svg};
pub use lco::plot_lco_svg;
pub use modes::write_mode_shape_svg;
pub use nyquist::write_nyquist_svg;
pub use rfa::{element_plot_svg, write_plots};
pub use step::{StepPlotContext, write_step_svgs};
pub use thickness::write_thickness_svg;
pub use time::{Guide, LegendCorner, PlotOptions, plot_curves, plot_time_histories};

use plotters::style::RGBColor;
use std::path::Path;

/// Errors of drawing a figure: the data could not be taken from its owner (a mode, GAF element,
/// strip or signal that does not exist), or the SVG could not be drawn or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// Drawing or writing the SVG failed, or there was nothing finite to draw.
    #[error("plot {path}: {message}")]
    Draw {
        /// The SVG file (or the figure, when drawn into a string).
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A figure index (e.g. the mode of a mode-shape plot) outside what the data holds.
    #[error("{what} = {index}: expected {expected}")]
    OutOfRange {
        /// The index's name (e.g. `mode`).
        what: String,
        /// The index asked for.
        index: usize,
        /// What would have been accepted.
        expected: String,
    },
    /// The aerodynamic data of a GAF or ΔCp figure could not be extracted.
    #[error(transparent)]
    Aero(#[from] asefin_aero::AeroError),
    /// The data-vs-fit series of an RFA figure could not be evaluated.
    #[error(transparent)]
    Rfa(#[from] asefin_rfa::RfaError),
    /// A time-history signal to draw does not exist.
    #[error(transparent)]
    Sim(#[from] asefin_sim::SimError),
    /// Margins and parameter values of unequal length.
    #[error(transparent)]
    Analysis(#[from] asefin_analysis::AnalysisError),
}

/// Result of drawing a figure.
pub type Result<T> = std::result::Result<T, PlotError>;

/// The [`PlotError::Draw`] of file `path`.
pub(crate) fn draw_error(path: &Path, message: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        path: path.display().to_string(),
        message: message.to_string(),
    }
}

/// Draws the series legend of `chart` at `position` on a white box of `opacity`, framed in
/// black (every figure's legend); the error is the drawing backend's message.
pub(crate) fn draw_legend<'a, DB: plotters::prelude::DrawingBackend + 'a, CT>(
    chart: &mut plotters::prelude::ChartContext<'a, DB, CT>,
    position: plotters::prelude::SeriesLabelPosition,
    opacity: f64,
) -> std::result::Result<(), String>
where
    CT: plotters::coord::CoordTranslate,
{
    use plotters::prelude::{BLACK, Color as _, WHITE};
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(opacity))
        .border_style(BLACK)
        .draw()
        .map_err(|e| e.to_string())
}

/// Draws a vertical colour key on `area` (the mode-shape and thickness figures): the filled
/// `cells` (top and bottom y \[px\], colour) between x = 10 px and `right`, a frame from `top` to
/// `bottom`, a 12-point label at (`right` + 4, y − 6) per tick (y \[px\], text), and the key's
/// `title` (text, top-left corner \[px\], font size \[pt\]); the error is the backend's message.
pub(crate) fn draw_colour_key<DB: plotters::prelude::DrawingBackend>(
    area: &plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
    (top, bottom, right): (i32, i32, i32),
    cells: impl IntoIterator<Item = (i32, i32, RGBColor)>,
    ticks: impl IntoIterator<Item = (i32, String)>,
    (title, corner, size): (&str, (i32, i32), u32),
) -> std::result::Result<(), String> {
    use plotters::prelude::{BLACK, Color as _, IntoFont as _, Rectangle, Text};
    for (y_top, y_bottom, colour) in cells {
        area.draw(&Rectangle::new(
            [(10, y_top), (right, y_bottom)],
            colour.filled(),
        ))
        .map_err(|e| e.to_string())?;
    }
    area.draw(&Rectangle::new(
        [(10, top), (right, bottom)],
        BLACK.stroke_width(1),
    ))
    .map_err(|e| e.to_string())?;
    for (y, label) in ticks {
        area.draw(&Text::new(
            label,
            (right + 4, y - 6),
            ("sans-serif", 12).into_font(),
        ))
        .map_err(|e| e.to_string())?;
    }
    area.draw(&Text::new(title, corner, ("sans-serif", size).into_font()))
        .map_err(|e| e.to_string())
}

/// Writes a rendered SVG figure to `path` atomically ([`asefin_core::io::write_atomic`]).
pub(crate) fn write_svg(path: &Path, svg: &str) -> Result<()> {
    asefin_core::io::write_atomic(path, svg.as_bytes()).map_err(|e| draw_error(path, e))
}

/// One labelled series of a figure: `y[i]` against `x[i]` (units as the figure's axes say).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curve<'a> {
    /// Legend label.
    pub label: &'a str,
    /// Abscissae (e.g. time \[s\], velocity \[m/s\]).
    pub x: &'a [f64],
    /// Ordinates, one per abscissa.
    pub y: &'a [f64],
}

impl<'a> Curve<'a> {
    /// The curve `label`: `y` against `x`.
    pub fn new(label: &'a str, x: &'a [f64], y: &'a [f64]) -> Self {
        Self { label, x, y }
    }
}

/// The axis range of `values` with a margin: \[lo − pad, hi + pad\] over the finite values,
/// pad = `fraction`·(hi − lo), or 0.5·max(|lo|, 1) when every finite value is the same.
/// `None` when no value is finite.
pub fn padded_range(values: impl IntoIterator<Item = f64>, fraction: f64) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return None;
    }
    let pad = if hi > lo {
        fraction * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    Some((lo - pad, hi + pad))
}

/// Line colours of the multi-curve figures (Bode, V-g-f, margins), in curve order.
pub(crate) const PALETTE: [RGBColor; 10] = [
    plotters::style::BLUE,
    plotters::style::RED,
    plotters::style::GREEN,
    plotters::style::MAGENTA,
    plotters::style::CYAN,
    plotters::style::BLACK,
    RGBColor(255, 140, 0),
    RGBColor(140, 80, 20),
    RGBColor(120, 40, 160),
    RGBColor(120, 120, 120),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// The padded range: 5 % each side of a spread, ±0.5·max(|v|, 1) around a constant,
    /// non-finite values ignored, nothing finite → `None`.
    #[test]
    fn padded_range_pads_and_ignores_non_finite() {
        assert_eq!(
            padded_range([0.0, 10.0, f64::NAN], 0.05),
            Some((-0.5, 10.5))
        );
        assert_eq!(padded_range([4.0, 4.0], 0.05), Some((2.0, 6.0)));
        assert_eq!(padded_range([0.2], 0.05), Some((-0.3, 0.7)));
        assert_eq!(padded_range([f64::INFINITY, f64::NAN], 0.05), None);
    }
}

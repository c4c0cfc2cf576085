//! Time-history figures: curves against time \[s\], e.g. the signals of an
//! `asefin_sim::TimeHistory` (`asefin step`, `cargo xtask validate`) or study results against
//! the swept quantity.

use super::{Curve, Result, draw_error, padded_range};
use asefin_sim::TimeHistory;
use plotters::prelude::*;

/// What to draw in [`plot_curves`] and [`plot_time_histories`].
#[derive(Debug, Clone, PartialEq)]
pub struct PlotOptions {
    /// Title above the chart.
    pub title: String,
    /// Label of the x axis (with its unit; default "time \[s\]").
    pub x_label: String,
    /// Label of the y axis (with its unit, e.g. "fin angle \[deg\]").
    pub y_label: String,
    /// Factor applied to every value before drawing (180/π to draw radians in degrees).
    pub y_scale: f64,
    /// Image size \[px\].
    pub size: (u32, u32),
    /// Reference lines and bands drawn behind the curves (requirements, limits), in the drawn
    /// units (after `y_scale`), each with its legend entry.
    pub guides: Vec<Guide>,
    /// The corner of the legend: where the curves are not (a settled step leaves the lower
    /// right free).
    pub legend: LegendCorner,
    /// Intervals (x, y in drawn units) the axes cover at least, whatever the curves span: the
    /// grid of a figure whose lines are drawn only where they exist (the flight envelope's
    /// Mach and altitude grid).
    pub extent: Option<[(f64, f64); 2]>,
}

/// A corner of the chart for the legend of [`plot_curves`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendCorner {
    /// Upper right (the default).
    #[default]
    UpperRight,
    /// Lower right.
    LowerRight,
    /// Upper left.
    UpperLeft,
    /// Lower left.
    LowerLeft,
}

impl LegendCorner {
    fn position(self) -> SeriesLabelPosition {
        match self {
            Self::UpperRight => SeriesLabelPosition::UpperRight,
            Self::LowerRight => SeriesLabelPosition::LowerRight,
            Self::UpperLeft => SeriesLabelPosition::UpperLeft,
            Self::LowerLeft => SeriesLabelPosition::LowerLeft,
        }
    }
}

/// A reference drawn behind the curves of [`plot_curves`]: a requirement or a limit.
#[derive(Debug, Clone, PartialEq)]
pub enum Guide {
    /// Dashed horizontal lines at `levels` (drawn units) under one legend entry, e.g. a current
    /// limit ±I_lim.
    Horizontal {
        /// Legend entry.
        label: String,
        /// Ordinates, in the drawn units.
        levels: Vec<f64>,
    },
    /// A dashed vertical line at `x` of a requirement (e.g. a required settling time \[s\]).
    Vertical {
        /// Legend entry.
        label: String,
        /// Abscissa.
        x: f64,
    },
    /// A dotted vertical line at `x` of a measured value (e.g. the settling time reached \[s\]),
    /// in its own colour.
    Measured {
        /// Legend entry.
        label: String,
        /// Abscissa.
        x: f64,
    },
    /// A shaded vertical band from `left` to `right` (abscissae), e.g. a Mach range not
    /// analysed.
    VerticalBand {
        /// Legend entry.
        label: String,
        /// Left edge.
        left: f64,
        /// Right edge.
        right: f64,
    },
    /// A shaded horizontal band from `low` to `high` (drawn units), e.g. the ±2 % settling band.
    Band {
        /// Legend entry.
        label: String,
        /// Lower edge, in the drawn units.
        low: f64,
        /// Upper edge, in the drawn units.
        high: f64,
    },
}

/// Colour of the guides (requirements and limits): dark grey, apart from the curves' palette.
const GUIDE_COLOR: RGBColor = RGBColor(90, 90, 90);
/// Colour of a measured-value guide, so it reads apart from the requirements.
const GUIDE_MEASURED_COLOR: RGBColor = RGBColor(180, 30, 120);

impl Default for PlotOptions {
    fn default() -> Self {
        Self {
            title: String::new(),
            x_label: "time [s]".into(),
            y_label: String::new(),
            y_scale: 1.0,
            size: (900, 500),
            guides: Vec::new(),
            legend: LegendCorner::default(),
            extent: None,
        }
    }
}

/// Curves with at most this many points get a marker at every point.
const MARKED_POINTS: usize = 40;

/// Line colours of the time histories (matplotlib's tab10), in curve order.
const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// Draws curves (label, x, y = values) into an SVG file at `path`; the x axis is labelled
/// `options.x_label` (time by default), y values are multiplied by `options.y_scale`. Curves
/// of few points (a study of one or a handful of values) are drawn with a marker at every
/// point, and a single abscissa gets a padded axis around it.
///
/// # Errors
/// [`super::PlotError::Draw`] when there is nothing finite to draw or the file cannot be
/// written.
pub fn plot_curves(
    curves: &[Curve<'_>],
    path: &std::path::Path,
    options: &PlotOptions,
) -> Result<()> {
    let scale = options.y_scale;
    let finite = || {
        curves.iter().flat_map(|c| {
            c.x.iter()
                .zip(c.y)
                .map(move |(&t, &y)| (t, y * scale))
                .filter(|(t, v)| t.is_finite() && v.is_finite())
        })
    };
    let [x_extent, y_extent] = options
        .extent
        .map_or([None, None], |[x, y]| [Some(x), Some(y)]);
    let (t0, t1) = finite()
        .map(|(t, _)| t)
        .chain(x_extent.into_iter().flat_map(|(a, b)| [a, b]))
        .filter(|t| t.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
            (a.min(t), b.max(t))
        });
    // The levels of the guides stay in view (a limit just above the curves is the point).
    let guide_levels = options.guides.iter().flat_map(|g| match *g {
        Guide::Horizontal { ref levels, .. } => levels.clone(),
        Guide::Band { low, high, .. } => vec![low, high],
        Guide::Vertical { .. } | Guide::Measured { .. } | Guide::VerticalBand { .. } => Vec::new(),
    });
    let (t0, t1) = if t1 > t0 {
        (t0, t1)
    } else {
        // One abscissa (a one-point study): an axis padded around it.
        match padded_range([t0], 0.05) {
            Some(r) => r,
            None => return Err(draw_error(path, "no finite samples to draw")),
        }
    };
    let Some((y0, y1)) = padded_range(
        finite()
            .map(|(_, v)| v)
            .chain(guide_levels.filter(|v| v.is_finite()))
            .chain(y_extent.into_iter().flat_map(|(a, b)| [a, b])),
        0.05,
    ) else {
        return Err(draw_error(path, "no finite samples to draw"));
    };
    let err = |e: String| draw_error(path, e);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, options.size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&options.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(t0..t1, y0..y1)
            .map_err(|e| err(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(options.x_label.as_str())
            .y_desc(options.y_label.as_str())
            .draw()
            .map_err(|e| err(e.to_string()))?;
        for guide in &options.guides {
            let drawn = match guide {
                Guide::Band { label, low, high } => {
                    let fill = GUIDE_COLOR.mix(0.15);
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(t0, *low), (t1, *high)],
                            fill.filled(),
                        )))
                        .map(|a| {
                            a.label(label.as_str()).legend(move |(x, y)| {
                                Rectangle::new([(x, y - 5), (x + 20, y + 5)], fill.filled())
                            });
                        })
                }
                Guide::VerticalBand { label, left, right } => {
                    let fill = GUIDE_COLOR.mix(0.15);
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(*left, y0), (*right, y1)],
                            fill.filled(),
                        )))
                        .map(|a| {
                            a.label(label.as_str()).legend(move |(x, y)| {
                                Rectangle::new([(x, y - 5), (x + 20, y + 5)], fill.filled())
                            });
                        })
                }
                Guide::Horizontal { label, levels } => {
                    let mut drawn = Ok(());
                    for (i, &y) in levels.iter().enumerate() {
                        let series = chart.draw_series(DashedLineSeries::new(
                            [(t0, y), (t1, y)],
                            8,
                            5,
                            GUIDE_COLOR.stroke_width(2),
                        ));
                        match series {
                            Ok(a) if i == 0 => {
                                a.label(label.as_str()).legend(|(x, y)| {
                                    PathElement::new(
                                        vec![(x, y), (x + 20, y)],
                                        GUIDE_COLOR.stroke_width(2),
                                    )
                                });
                            }
                            Ok(_) => {}
                            Err(e) => {
                                drawn = Err(e);
                                break;
                            }
                        }
                    }
                    drawn
                }
                Guide::Vertical { label, x } | Guide::Measured { label, x } => {
                    let (color, dash) = if matches!(guide, Guide::Measured { .. }) {
                        (GUIDE_MEASURED_COLOR, (3, 4))
                    } else {
                        (GUIDE_COLOR, (8, 5))
                    };
                    chart
                        .draw_series(DashedLineSeries::new(
                            [(*x, y0), (*x, y1)],
                            dash.0,
                            dash.1,
                            color.stroke_width(2),
                        ))
                        .map(|a| {
                            a.label(label.as_str()).legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                            });
                        })
                }
            };
            drawn.map_err(|e| err(e.to_string()))?;
        }
        for (k, c) in curves.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            // A non-finite point breaks the line (e.g. a range nothing was computed for): each
            // finite run is its own polyline, the legend entry is drawn once.
            let points: Vec<(f64, f64)> =
                c.x.iter()
                    .zip(c.y.iter())
                    .map(|(&a, &b)| (a, b * scale))
                    .collect();
            let runs: Vec<&[(f64, f64)]> = points
                .split(|(a, b)| !(a.is_finite() && b.is_finite()))
                .filter(|r| !r.is_empty())
                .collect();
            for run in runs.iter().skip(1) {
                chart
                    .draw_series(LineSeries::new(run.iter().copied(), color.stroke_width(2)))
                    .map_err(|e| err(e.to_string()))?;
            }
            chart
                .draw_series(LineSeries::new(
                    runs.first().map_or(&[][..], |r| *r).iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(|e| err(e.to_string()))?
                .label(c.label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            if c.x.len() <= MARKED_POINTS {
                chart
                    .draw_series(
                        c.x.iter()
                            .zip(c.y.iter())
                            .map(|(&a, &b)| (a, b * scale))
                            .filter(|(a, b)| a.is_finite() && b.is_finite())
                            .map(|p| Circle::new(p, 4, color.filled())),
                    )
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        super::draw_legend(&mut chart, options.legend.position(), 0.8)
            .map_err(|e| err(e.to_string()))?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    super::write_svg(path, &svg)?;
    Ok(())
}

/// Draws the named signals of one history against its time \[s\] into an SVG file at `path`.
///
/// # Errors
/// [`super::PlotError::Sim`] for a name not in the history; see [`plot_curves`].
pub fn plot_time_histories(
    history: &TimeHistory,
    signals: &[&str],
    path: &std::path::Path,
    options: &PlotOptions,
) -> Result<()> {
    let mut curves = Vec::with_capacity(signals.len());
    for name in signals {
        curves.push(Curve::new(
            name,
            history.time.as_slice(),
            history.signal(name)?,
        ));
    }
    plot_curves(&curves, path, options)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the SVG format — the file is an SVG document with one polyline per curve and the
    /// legend labels as text; nothing finite to draw is an error.
    #[test]
    fn writes_an_svg_with_curves_and_labels() {
        let dir = std::env::temp_dir().join(format!("asefin-plot-time-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("p.svg");
        let t: Vec<f64> = (0..100).map(|k| k as f64 * 1e-3).collect();
        let a: Vec<f64> = t.iter().map(|t| (50.0 * t).sin()).collect();
        let b: Vec<f64> = t.iter().map(|t| (50.0 * t).cos()).collect();
        let po = PlotOptions {
            title: "demo".into(),
            y_label: "angle [deg]".into(),
            ..PlotOptions::default()
        };
        plot_curves(
            &[
                Curve::new("alpha_curve", &t, &a),
                Curve::new("beta_curve", &t, &b),
            ],
            &path,
            &po,
        )
        .unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("alpha_curve") && svg.contains("beta_curve") && svg.contains("demo"));
        assert!(svg.matches("<polyline").count() >= 2);
        let empty: Vec<f64> = Vec::new();
        assert!(plot_curves(&[Curve::new("x", &empty, &empty)], &path, &po).is_err());
        std::fs::remove_dir_all(&dir).ok();
    }
}

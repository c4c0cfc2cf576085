//! Flight-envelope figures of [`crate::envelope`]: altitude against Mach with the matched
//! flutter boundary, the vehicle's flight envelope and the required-margin line; and the margin
//! map, the speed margin U_f/U − 1 of every grid point as a coloured cell.

use super::time::{Guide, PlotOptions, plot_curves};
use super::{Curve, Result, draw_error};
use crate::envelope::EnvelopeResult;
use asefin_analysis::envelope::geometry::altitude_of_equivalent_airspeed;
use asefin_analysis::envelope::margins::constant_mach_flutter;
use plotters::prelude::*;
use std::path::Path;

/// Altitude \[km\] against Mach: the matched flutter boundary (U_f = M·a(h)), the line where the
/// flight EAS is the flutter EAS over (1 + the constant-Mach requirement), and the flight
/// envelope (its polygon and its dynamic-pressure limit line).
///
/// # Errors
/// [`super::PlotError::Draw`] when there is nothing to draw or the file cannot be written.
pub fn write_envelope_svg(path: &Path, result: &EnvelopeResult) -> Result<()> {
    let nh = result.altitudes.len();
    // Lines are drawn within the envelope's altitude range only (a limit line does not go
    // below the lowest grid altitude).
    let (h_lo, h_hi) = (
        result.altitudes.first().copied().unwrap_or(0.0),
        result.altitudes.last().copied().unwrap_or(0.0),
    );
    let in_range = |h: f64| (h_lo..=h_hi).contains(&h);
    let mut boundary = (Vec::new(), Vec::new());
    let mut margin_line = (Vec::new(), Vec::new());
    let required = result.requirements.eas_margin_constant_mach;
    // The lines break across the transonic band (Mach 1 to the first supersonic Mach): a NaN
    // point ends the subsonic line, nothing is interpolated through it.
    let gap_end = result.transonic_gap.1;
    let mut broken = false;
    for (i, &m) in result.machs.iter().enumerate() {
        if m >= 1.0 && !broken {
            broken = true;
            for line in [&mut boundary, &mut margin_line] {
                line.0.push(f64::NAN);
                line.1.push(f64::NAN);
            }
        }
        if (1.0..gap_end).contains(&m) {
            continue;
        }
        if let Some(h) = result.boundary[i] {
            boundary.0.push(m);
            boundary.1.push(h);
        }
        let column: Vec<_> = result.points[i * nh..(i + 1) * nh]
            .iter()
            .map(crate::envelope::EnvelopePoint::grid_flutter)
            .collect();
        let limit = result
            .envelope
            .limit_altitude_at(m, result.altitudes.first().copied().unwrap_or(0.0))
            .unwrap_or(0.0);
        let (_, eas_f, _) = constant_mach_flutter(&column, limit);
        if let Some(h) =
            altitude_of_equivalent_airspeed(m, eas_f / (1.0 + required)).filter(|&h| in_range(h))
        {
            margin_line.0.push(m);
            margin_line.1.push(h);
        }
    }
    let mut flight = (Vec::new(), Vec::new());
    if let Some(points) = &result.envelope.points {
        for p in points.iter().chain(points.first()) {
            flight.0.push(p[0]);
            flight.1.push(p[1]);
        }
    }
    // The dynamic-pressure line q = ½ρ₀·EAS²: EAS = √(2q/ρ₀) at every Mach.
    let mut q_line = (Vec::new(), Vec::new());
    if let Some(q) = result.envelope.dynamic_pressure_limit {
        let eas = asefin_core::atmosphere::velocity_of_dynamic_pressure(
            q,
            asefin_core::atmosphere::SEA_LEVEL_DENSITY,
        );
        for &m in &result.machs {
            if let Some(h) = altitude_of_equivalent_airspeed(m, eas).filter(|&h| in_range(h)) {
                q_line.0.push(m);
                q_line.1.push(h);
            }
        }
    }
    let label = format!("flutter EAS / {:.2}", 1.0 + required);
    let mut curves = Vec::new();
    for (name, (x, y)) in [
        ("matched flutter boundary", &boundary),
        (label.as_str(), &margin_line),
        ("flight envelope", &flight),
        ("dynamic-pressure limit", &q_line),
    ] {
        if !x.is_empty() {
            curves.push(Curve::new(name, x, y));
        }
    }
    let in_grid = |m: f64| {
        result.machs.first().is_some_and(|&lo| lo < gap_end)
            && result.machs.last().is_some_and(|&hi| hi >= 1.0)
            && m.is_finite()
    };
    let band_start = result.transonic_gap.0;
    let guides = if in_grid(gap_end) {
        vec![Guide::VerticalBand {
            label: format!("transonic band, not analysed ({band_start} < M < {gap_end})"),
            left: band_start,
            right: gap_end,
        }]
    } else {
        Vec::new()
    };
    let options = PlotOptions {
        title: "Flight envelope and flutter boundary".into(),
        x_label: "Mach [-]".into(),
        y_label: "altitude [km]".into(),
        y_scale: 1e-3,
        guides,
        // The whole analysed grid stays in view, also where no line is drawn.
        extent: Some([
            (
                result.machs.first().copied().unwrap_or(0.0),
                result.machs.last().copied().unwrap_or(0.0),
            ),
            (1e-3 * h_lo, 1e-3 * h_hi),
        ]),
        ..PlotOptions::default()
    };
    plot_curves(&curves, path, &options)
}

/// What a margin-map cell shows: the point's verdict, by the family of its governing
/// requirement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CellClass {
    /// Every requirement met.
    Cleared,
    /// The governing failure is a flutter margin.
    Flutter,
    /// The governing failure is a damping requirement.
    Damping,
    /// The governing failure is a loop's gain or phase margin (or its design).
    LoopMargin,
    /// The governing failure is the actuator's (hinge moment, rate under load).
    Actuator,
    /// Outside the flight envelope: not checked.
    NotAnalysed,
    /// Inside the flight envelope, in the transonic band without a method: not analysed, so
    /// not cleared.
    Transonic,
}

impl CellClass {
    /// The legend's words.
    pub fn label(self) -> &'static str {
        match self {
            Self::Cleared => "cleared",
            Self::Flutter => "flutter margin fails",
            Self::Damping => "damping fails",
            Self::LoopMargin => "loop margin fails",
            Self::Actuator => "actuator fails",
            Self::NotAnalysed => "outside the envelope (not analysed)",
            Self::Transonic => "transonic: not analysed, not cleared",
        }
    }

    fn colour(self) -> RGBColor {
        match self {
            Self::Cleared => RGBColor(90, 180, 90),
            Self::Flutter => RGBColor(214, 39, 40),
            Self::Damping => RGBColor(255, 150, 30),
            Self::LoopMargin => RGBColor(148, 103, 189),
            Self::Actuator => RGBColor(140, 86, 75),
            Self::NotAnalysed => RGBColor(225, 225, 225),
            Self::Transonic => RGBColor(120, 120, 120),
        }
    }
}

/// One cell of the margin map: its Mach and altitude \[m\] edges and its class.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MapCell {
    /// Index into [`EnvelopeResult::points`].
    pub point: usize,
    /// Mach edges [-].
    pub mach: (f64, f64),
    /// Altitude edges \[m\].
    pub altitude: (f64, f64),
    /// What the cell shows.
    pub class: CellClass,
}

/// The class of point `p`: flutter when a loop model flutters in flight, else its governing
/// check's family when a check fails, cleared otherwise.
fn cell_class(p: &crate::envelope::EnvelopePoint) -> CellClass {
    if !p.inside_envelope {
        return CellClass::NotAnalysed;
    }
    if !p.analysed {
        return CellClass::Transonic;
    }
    // A loop model that flutters in flight (a crossing below U: U_f < U) is a flutter cell,
    // whatever requirement governs by normalized margin (its damping below the flight speed
    // fails too, and further); a loop unstable from the sweep's first velocity is a loop
    // (servo) instability, not flutter, and keeps its governing class.
    if p.checks.iter().any(|c| {
        c.requirement == crate::envelope::Requirement::FlutterMargin
            && !c.passed
            && !c.upper_bound
            && c.measured.is_some_and(|m| m < 0.0)
    }) {
        return CellClass::Flutter;
    }
    match p.governing.map(|g| &p.checks[g]) {
        Some(c) if !c.passed => match c.requirement.family() {
            "flutter" => CellClass::Flutter,
            "damping" => CellClass::Damping,
            "loop margin" => CellClass::LoopMargin,
            _ => CellClass::Actuator,
        },
        // Without per-point checks, the speed margin alone decides.
        None if p.speed_ratio < 1.0 => CellClass::Flutter,
        _ => CellClass::Cleared,
    }
}

/// Cell edges of grid values `v`: midpoints between neighbours; none crosses an end of the
/// interval `gap` [start, end) (Mach 1 to the first supersonic Mach): the cells on either side
/// stop at its ends, and the cells of grid values inside it fill it from the midpoint below.
fn cell_edges(v: &[f64], gap: Option<(f64, f64)>) -> Vec<(f64, f64)> {
    let n = v.len();
    let half = |k: usize| {
        if n > 1 {
            0.5 * (v[(k + 1).min(n - 1)] - v[k.min(n - 2)])
        } else {
            0.5 * v[0].abs().max(1.0)
        }
    };
    (0..n)
        .map(|k| {
            let mut lo = if k == 0 {
                v[0] - half(0)
            } else {
                0.5 * (v[k - 1] + v[k])
            };
            let mut hi = if k + 1 == n {
                v[n - 1] + half(n.saturating_sub(2))
            } else {
                0.5 * (v[k] + v[k + 1])
            };
            if let Some((g0, g1)) = gap {
                if v[k] < g0 {
                    hi = hi.min(g0);
                }
                if v[k] >= g1 {
                    lo = lo.max(g1);
                }
                if v[k] >= g0 && v[k] < g1 {
                    // Inside the gap (a Mach not analysed): the cell fills the gap up to its
                    // end when no neighbour inside the gap shares it.
                    hi = if k + 1 == n || v[k + 1] >= g1 {
                        g1
                    } else {
                        hi.min(g1)
                    };
                }
            }
            (lo, hi)
        })
        .collect()
}

/// The cells of the margin map (the data [`write_margin_map_svg`] draws).
pub fn margin_map_cells(result: &EnvelopeResult) -> Vec<MapCell> {
    let nh = result.altitudes.len();
    // Cells stop at Mach 1 and at the first supersonic method's Mach; a grid Mach between
    // them (not analysed) keeps its cell between them.
    let me = cell_edges(&result.machs, Some((1.0, result.transonic_gap.1)));
    let he = cell_edges(&result.altitudes, None);
    result
        .points
        .iter()
        .enumerate()
        .map(|(k, p)| MapCell {
            point: k,
            mach: me[k / nh],
            altitude: he[k % nh],
            class: cell_class(p),
        })
        .collect()
}

/// The margin map: one cell per grid point (Mach × altitude), coloured by the family of its
/// governing requirement when it fails (flutter, damping, loop margin, actuator), green when
/// cleared, grey outside the flight envelope; the transonic gap is left blank and labelled, and
/// a legend names the colours.
///
/// # Errors
/// [`super::PlotError::Draw`] when the grid is empty or the file cannot be written.
pub fn write_margin_map_svg(path: &Path, result: &EnvelopeResult) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| draw_error(path, e);
    if result.machs.is_empty() || result.altitudes.is_empty() {
        return Err(err(&"an empty grid"));
    }
    let cells = margin_map_cells(result);
    let x0 = cells.iter().map(|c| c.mach.0).fold(f64::INFINITY, f64::min);
    let x1 = cells
        .iter()
        .map(|c| c.mach.1)
        .fold(f64::NEG_INFINITY, f64::max);
    let y0 = cells
        .iter()
        .map(|c| c.altitude.0)
        .fold(f64::INFINITY, f64::min)
        * 1e-3;
    let y1 = cells
        .iter()
        .map(|c| c.altitude.1)
        .fold(f64::NEG_INFINITY, f64::max)
        * 1e-3;
    let topologies: Vec<&str> = result.topologies.iter().map(|t| t.label()).collect();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 640)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!(
                    "Clearance by governing requirement ({}; actuator at {}°)",
                    topologies.join(", "),
                    result.requirements.command_deg
                ),
                ("sans-serif", 18),
            )
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("Mach [-]")
            .y_desc("altitude [km]")
            .draw()
            .map_err(|e| err(&e))?;
        for class in [
            CellClass::Cleared,
            CellClass::Flutter,
            CellClass::Damping,
            CellClass::LoopMargin,
            CellClass::Actuator,
            CellClass::NotAnalysed,
            CellClass::Transonic,
        ] {
            let mine: Vec<&MapCell> = cells.iter().filter(|c| c.class == class).collect();
            if mine.is_empty() {
                continue;
            }
            let colour = class.colour();
            chart
                .draw_series(mine.iter().map(|c| {
                    Rectangle::new(
                        [
                            (c.mach.0, c.altitude.0 * 1e-3),
                            (c.mach.1, c.altitude.1 * 1e-3),
                        ],
                        colour.filled(),
                    )
                }))
                .map_err(|e| err(&e))?
                .label(class.label())
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled())
                });
        }
        chart
            .draw_series(
                cells
                    .iter()
                    .filter(|c| c.class != CellClass::NotAnalysed)
                    .map(|c| {
                        Rectangle::new(
                            [
                                (c.mach.0, c.altitude.0 * 1e-3),
                                (c.mach.1, c.altitude.1 * 1e-3),
                            ],
                            BLACK.stroke_width(1),
                        )
                    }),
            )
            .map_err(|e| err(&e))?;
        let (g0, g1) = (1.0, result.transonic_gap.1);
        if g0 < x1
            && g1 > x0
            && !result.machs.iter().any(|&m| (g0..g1).contains(&m))
            && result.machs.iter().any(|&m| m < g0)
            && result.machs.iter().any(|&m| m >= g1)
        {
            chart
                .draw_series(std::iter::once(Text::new(
                    "transonic gap",
                    (g0, 0.5 * (y0 + y1)),
                    ("sans-serif", 12).into_font(),
                )))
                .map_err(|e| err(&e))?;
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::LowerRight, 0.9)
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    super::write_svg(path, &svg)
}

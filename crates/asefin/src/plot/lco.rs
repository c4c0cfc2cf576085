//! The limit-cycle figure engineers draw: amplitude/δ against U/U_flutter (against U in m/s
//! when the linear loop has no flutter speed in the range, or is unstable at its lowest
//! velocity), stable describing-function branches solid, unstable dashed, and each time
//! march as a marker of its outcome: sustained filled circle, undetermined open square at
//! its last amplitude, decayed open triangle at 0, diverged red cross on the top edge (its
//! amplitude is not a number to draw).

use super::{Result, draw_error, padded_range};
use crate::lco::LcoReport;
use asefin_sim::MarchOutcome;
use plotters::prelude::*;

/// Segments joining each branch point to the nearest-amplitude point of the same stability
/// at the next velocity of the grid.
fn segments(report: &LcoReport, stable: bool, ux: f64, ay: f64) -> Vec<[(f64, f64); 2]> {
    let mut vs: Vec<f64> = report.branches.iter().map(|b| b.velocity).collect();
    vs.dedup();
    let at = |v: f64| {
        report
            .branches
            .iter()
            .filter(move |b| b.velocity == v && b.stable == stable)
    };
    let mut out = Vec::new();
    for w in vs.windows(2) {
        for p in at(w[0]) {
            if let Some(q) = at(w[1]).min_by(|a, b| {
                (a.amplitude_deg - p.amplitude_deg)
                    .abs()
                    .total_cmp(&(b.amplitude_deg - p.amplitude_deg).abs())
            }) {
                out.push([
                    (p.velocity / ux, p.amplitude_deg / ay),
                    (q.velocity / ux, q.amplitude_deg / ay),
                ]);
            }
        }
    }
    out
}

/// The parts of `segments` below the amplitude `top`: a segment that crosses it ends where it
/// does, one wholly above it is left out.
fn clipped(segments: Vec<[(f64, f64); 2]>, top: f64) -> Vec<[(f64, f64); 2]> {
    segments
        .into_iter()
        .filter_map(|[p, q]| {
            let (lo, hi) = if p.1 <= q.1 { (p, q) } else { (q, p) };
            if lo.1 > top {
                return None;
            }
            if hi.1 <= top {
                return Some([p, q]);
            }
            let t = (top - lo.1) / (hi.1 - lo.1);
            Some([lo, (lo.0 + t * (hi.0 - lo.0), top)])
        })
        .collect()
}

/// The top of the amplitude axis \[deg\]: 3 × the largest cycle a time march settled on (or
/// is still on), else 3 × the median stable describing-function amplitude, at least one gap
/// and at most 90° (past which a linear structure means nothing). The describing function's
/// rise towards linear flutter, where its amplitude grows without bound, leaves through the
/// top edge instead of flattening every cycle below it.
fn amplitude_axis_top(report: &LcoReport) -> f64 {
    let marched = report
        .time_march
        .iter()
        .filter(|m| {
            matches!(
                m.outcome,
                MarchOutcome::Sustained | MarchOutcome::Undetermined
            )
        })
        .filter_map(|m| m.amplitude_deg)
        .fold(0.0, f64::max);
    let mut stable: Vec<f64> = report
        .branches
        .iter()
        .filter(|b| b.stable)
        .map(|b| b.amplitude_deg)
        .collect();
    stable.sort_by(f64::total_cmp);
    let typical = if marched > 0.0 {
        marched
    } else {
        stable.get(stable.len() / 2).copied().unwrap_or(0.0)
    };
    (3.0 * typical)
        .max(report.freeplay_deg)
        .clamp(f64::MIN_POSITIVE, 90.0)
}

/// Draws `report` into the SVG file `path`; velocities are divided by the linear flutter
/// speed when it lies in the range (else drawn in m/s, and the axis says so), amplitudes by δ
/// (by 1° without freeplay); the amplitude axis stops at 3 × the largest marched cycle (at
/// most 90°), so neither a diverged march nor the describing function's rise at flutter
/// flattens the cycles.
///
/// # Errors
/// [`super::PlotError::Draw`] when there is nothing to draw or the file cannot be written.
pub fn plot_lco_svg(path: &std::path::Path, title: &str, report: &LcoReport) -> Result<()> {
    let (ux, x_label) = match report.flutter_velocity {
        Some(u) if !report.unstable_at_v_min => (u, "U / U_flutter (linear loop)"),
        _ => (1.0, "U [m/s]"),
    };
    let ay = if report.freeplay_deg > 0.0 {
        report.freeplay_deg
    } else {
        1.0
    };
    let xs = report
        .branches
        .iter()
        .map(|b| b.velocity / ux)
        .chain(report.time_march.iter().map(|m| m.velocity / ux));
    let axis_top = amplitude_axis_top(report) / ay;
    let ys = report
        .branches
        .iter()
        .map(|b| b.amplitude_deg / ay)
        .chain(
            report
                .time_march
                .iter()
                .filter_map(|m| m.amplitude_deg.map(|a| a / ay)),
        )
        .chain([0.0, 1.0])
        .map(|y| y.min(axis_top));
    let (Some((x0, x1)), Some((_, y1))) = (padded_range(xs, 0.05), padded_range(ys, 0.05)) else {
        return Err(draw_error(path, "no limit cycle or march point to draw"));
    };
    let err = |e: String| draw_error(path, e);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, 0.0..y1)
            .map_err(|e| err(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(if report.freeplay_deg > 0.0 {
                "fin-root amplitude / freeplay δ"
            } else {
                "fin-root amplitude [deg]"
            })
            .draw()
            .map_err(|e| err(e.to_string()))?;
        let blue = BLUE.stroke_width(2);
        let top = y1;
        for (k, s) in clipped(segments(report, true, ux, ay), top)
            .into_iter()
            .enumerate()
        {
            let series = chart
                .draw_series(LineSeries::new(s, blue))
                .map_err(|e| err(e.to_string()))?;
            if k == 0 {
                series
                    .label("describing function, stable")
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], blue));
            }
        }
        let red = RED.stroke_width(2);
        for (k, s) in clipped(segments(report, false, ux, ay), top)
            .into_iter()
            .enumerate()
        {
            let series = chart
                .draw_series(DashedLineSeries::new(s, 6, 4, red))
                .map_err(|e| err(e.to_string()))?;
            if k == 0 {
                series
                    .label("describing function, unstable")
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red));
            }
        }
        // Isolated branch points (no neighbour) still show.
        chart
            .draw_series(
                report
                    .branches
                    .iter()
                    .filter(|b| b.amplitude_deg / ay <= top)
                    .map(|b| {
                        let c = if b.stable { BLUE } else { RED };
                        Circle::new((b.velocity / ux, b.amplitude_deg / ay), 2, c.filled())
                    }),
            )
            .map_err(|e| err(e.to_string()))?;
        let at = |o: MarchOutcome| {
            report
                .time_march
                .iter()
                .filter(move |m| m.outcome == o)
                .map(move |m| {
                    let a = m.amplitude_deg.map_or(y1, |a| (a / ay).min(y1));
                    (m.velocity / ux, a)
                })
        };
        let count = |o: MarchOutcome| at(o).count();
        let label = |what: &str, o: MarchOutcome| format!("time march, {what} ({})", count(o));
        if count(MarchOutcome::Sustained) > 0 {
            chart
                .draw_series(at(MarchOutcome::Sustained).map(|p| Circle::new(p, 5, BLACK.filled())))
                .map_err(|e| err(e.to_string()))?
                .label(label("sustained", MarchOutcome::Sustained))
                .legend(|(x, y)| Circle::new((x + 10, y), 5, BLACK.filled()));
        }
        if count(MarchOutcome::Undetermined) > 0 {
            let open = BLACK.stroke_width(1);
            chart
                .draw_series(at(MarchOutcome::Undetermined).map(|(x, y)| {
                    EmptyElement::at((x, y)) + Rectangle::new([(-5, -5), (5, 5)], open)
                }))
                .map_err(|e| err(e.to_string()))?
                .label(label("undetermined", MarchOutcome::Undetermined))
                .legend(move |(x, y)| Rectangle::new([(x + 5, y - 5), (x + 15, y + 5)], open));
        }
        if count(MarchOutcome::Decayed) > 0 {
            let green = GREEN.mix(0.9).stroke_width(2);
            chart
                .draw_series(at(MarchOutcome::Decayed).map(|p| TriangleMarker::new(p, 7, green)))
                .map_err(|e| err(e.to_string()))?
                .label(label("decayed", MarchOutcome::Decayed))
                .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 7, green));
        }
        if count(MarchOutcome::Diverged) > 0 {
            let red = RED.stroke_width(2);
            chart
                .draw_series(at(MarchOutcome::Diverged).map(|p| Cross::new(p, 6, red)))
                .map_err(|e| err(e.to_string()))?
                .label(label(
                    "diverged, drawn at the top edge",
                    MarchOutcome::Diverged,
                ))
                .legend(move |(x, y)| Cross::new((x + 10, y), 6, red));
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 0.8)
            .map_err(|e| err(e.to_string()))?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    super::write_svg(path, &svg)
}

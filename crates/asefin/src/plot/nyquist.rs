//! Nyquist figure of a forward path L(iω) (`asefin margins --out`): the curve for ω > 0 (solid)
//! and its mirror for ω < 0 (dashed) in the window around −1 where the margins are read, the
//! critical point, the unit circle, and each margin marked where it is measured: the gain
//! margin at the real-axis crossing −10^(−GM/20), the phase margin on the unit circle at
//! angle −180° + PM.

use super::{Result, draw_error};
use asefin_actuator::bode::BodeData;
use asefin_analysis::Margins;
use plotters::prelude::*;
use std::path::Path;

/// Half-width of the default window about −1 (the margins live within it).
const WINDOW: f64 = 2.0;
/// Farthest real-axis crossing the window widens to.
const WIDEST: f64 = 20.0;

/// L(iω) = 10^(dB/20)·e^{iφ} of the samples of `bode`, as (Re, Im) pairs.
fn nyquist_points(bode: &BodeData) -> Vec<(f64, f64)> {
    bode.magnitude_db
        .iter()
        .zip(&bode.phase_deg)
        .map(|(&db, &deg)| {
            let r = 10f64.powf(db / 20.0);
            let phi = deg.to_radians();
            (r * phi.cos(), r * phi.sin())
        })
        .collect()
}

/// The runs of `points` inside the box `x` × `y` (a polyline broken where it leaves).
fn runs_inside(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &(f64, f64)| {
        p.0.is_finite()
            && p.1.is_finite()
            && (x.0..=x.1).contains(&p.0)
            && (y.0..=y.1).contains(&p.1)
    };
    let mut runs = Vec::new();
    let mut run = Vec::new();
    for p in points {
        if inside(p) {
            run.push(*p);
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// Writes the Nyquist plot of `bode` (one forward path) with its `margins` to the SVG file
/// `path`, titled `title`. The window is −1 ± 2 on both axes, widened along the real axis to
/// show every phase crossover up to |L| = 20; every crossover is marked, the governing gain
/// and phase margins (those of the margins table) are labelled.
///
/// # Errors
/// [`super::PlotError::Draw`] when the file cannot be written or no sample falls in the window.
pub fn write_nyquist_svg(
    path: &Path,
    title: &str,
    bode: &BodeData,
    margins: &Margins,
) -> Result<()> {
    let points = nyquist_points(bode);
    let crossings: Vec<f64> = margins
        .phase_crossovers
        .iter()
        .map(|p| -10f64.powf(-p.gain_margin_db / 20.0))
        .filter(|x| x.is_finite() && x.abs() <= WIDEST)
        .collect();
    let x_lo = crossings.iter().fold(-1.0 - WINDOW, |a, &x| a.min(1.1 * x));
    let x_hi = crossings
        .iter()
        .fold(-1.0 + WINDOW, |a, &x| a.max(x + 0.1 * x.abs()));
    let half = 0.5 * (x_hi - x_lo);
    let (x, y) = ((x_lo, x_hi), (-half, half));
    let runs = runs_inside(&points, x, y);
    let mirrored: Vec<(f64, f64)> = points.iter().map(|&(re, im)| (re, -im)).collect();
    let mirror_runs = runs_inside(&mirrored, x, y);
    if runs.is_empty() && mirror_runs.is_empty() {
        return Err(draw_error(path, "L(iω) does not enter the window about −1"));
    }
    let color = super::PALETTE[0];
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 760)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(path, e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(|e| draw_error(path, e))?;
        chart
            .configure_mesh()
            .x_desc("Re L(iω)")
            .y_desc("Im L(iω)")
            .draw()
            .map_err(|e| draw_error(path, e))?;
        let grey = BLACK.mix(0.45);
        let circle: Vec<(f64, f64)> = (0..=360)
            .map(|k| {
                let a = (k as f64).to_radians();
                (a.cos(), a.sin())
            })
            .collect();
        for run in runs_inside(&circle, x, y) {
            chart
                .draw_series(DashedLineSeries::new(run, 6, 4, grey.stroke_width(1)))
                .map_err(|e| draw_error(path, e))?;
        }
        chart
            .draw_series(LineSeries::new([(x.0, 0.0), (x.1, 0.0)], grey))
            .map_err(|e| draw_error(path, e))?;
        chart
            .draw_series(LineSeries::new([(0.0, y.0), (0.0, y.1)], grey))
            .map_err(|e| draw_error(path, e))?;
        for (k, run) in runs.into_iter().enumerate() {
            let series = chart
                .draw_series(LineSeries::new(run, color.stroke_width(2)))
                .map_err(|e| draw_error(path, e))?;
            if k == 0 {
                series
                    .label(format!("{}, ω > 0", bode.name))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
            }
        }
        for (k, run) in mirror_runs.into_iter().enumerate() {
            let series = chart
                .draw_series(DashedLineSeries::new(
                    run,
                    5,
                    4,
                    color.mix(0.6).stroke_width(1),
                ))
                .map_err(|e| draw_error(path, e))?;
            if k == 0 {
                series.label("ω < 0").legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.mix(0.6))
                });
            }
        }
        let red = RGBColor(200, 30, 30);
        chart
            .draw_series(std::iter::once(Cross::new(
                (-1.0, 0.0),
                7,
                red.stroke_width(2),
            )))
            .map_err(|e| draw_error(path, e))?
            .label("critical point −1")
            .legend(move |(x, y)| Cross::new((x + 10, y), 5, red.stroke_width(2)));
        let mark = RGBColor(180, 30, 120);
        let font = ("sans-serif", 13).into_font().color(&mark);
        // Every crossover is marked; the governing margins (the table's) carry their labels.
        for p in &margins.phase_crossovers {
            let re = -10f64.powf(-p.gain_margin_db / 20.0);
            if !(x.0..=x.1).contains(&re) {
                continue;
            }
            let label = (margins.phase_crossover_omega == Some(p.omega))
                .then(|| format!("GM {:.2} dB at {:.1} Hz", p.gain_margin_db, p.frequency_hz));
            chart
                .draw_series([EmptyElement::at((re, 0.0))
                    + Circle::new((0, 0), 5, mark.filled())
                    + Text::new(label.unwrap_or_default(), (6, 6), font.clone())])
                .map_err(|e| draw_error(path, e))?;
        }
        for g in &margins.gain_crossovers {
            let angle = (-180.0 + g.phase_margin_deg).to_radians();
            let label = (margins.gain_crossover_omega == Some(g.omega))
                .then(|| format!("PM {:.1}° at {:.1} Hz", g.phase_margin_deg, g.frequency_hz));
            chart
                .draw_series([EmptyElement::at((angle.cos(), angle.sin()))
                    + TriangleMarker::new((0, 0), 6, mark.filled())
                    + Text::new(label.unwrap_or_default(), (8, -14), font.clone())])
                .map_err(|e| draw_error(path, e))?;
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 0.85)
            .map_err(|e| draw_error(path, e))?;
        root.present().map_err(|e| draw_error(path, e))?;
    }
    super::write_svg(path, &svg)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// L(s) = 2/(s + 1)³ (closed form): the phase is −180° at ω = √3, where |L| = 2/8 = 1/4,
    /// so the gain margin is 20 log10 4 = 12.04 dB and the curve crosses the real axis at
    /// −0.25 — the figure marks it there with its label, and the curve passes that point.
    #[test]
    fn marks_the_gain_margin_where_the_curve_crosses_the_real_axis() {
        let omega: Vec<f64> = (0..2000)
            .map(|k| 10f64.powf(-2.0 + 4.0 * k as f64 / 1999.0))
            .collect();
        let l: Vec<asefin_core::c64> = omega
            .iter()
            .map(|&w| 2.0 / (asefin_core::c64::new(1.0, w)).powi(3))
            .collect();
        let mut phase = 0.0f64;
        let mut last = 0.0f64;
        let phase_deg: Vec<f64> = l
            .iter()
            .map(|z| {
                let a = z.arg().to_degrees();
                let mut d = a - last;
                while d > 180.0 {
                    d -= 360.0;
                }
                while d < -180.0 {
                    d += 360.0;
                }
                phase += d;
                last = a;
                phase
            })
            .collect();
        let bode = BodeData {
            name: "L".into(),
            frequency_hz: omega.iter().map(|w| w / std::f64::consts::TAU).collect(),
            magnitude_db: l.iter().map(|z| 20.0 * z.norm().log10()).collect(),
            phase_deg,
            omega,
        };
        let gm = 20.0 * 4f64.log10();
        let margins = Margins {
            gain_margin_db: Some(gm),
            phase_crossover_omega: Some(3f64.sqrt()),
            phase_margin_deg: None,
            gain_crossover_omega: None,
            gain_crossovers: Vec::new(),
            phase_crossovers: vec![asefin_analysis::PhaseCrossover {
                omega: 3f64.sqrt(),
                frequency_hz: 3f64.sqrt() / std::f64::consts::TAU,
                gain_margin_db: gm,
            }],
        };
        // The sampled curve passes the crossing −1/4 (within the grid's spacing).
        let nearest = nyquist_points(&bode)
            .iter()
            .map(|&(re, im)| ((re + 0.25).powi(2) + im * im).sqrt())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 2e-3, "{nearest}");
        let dir = std::env::temp_dir().join(format!("asefin-nyquist-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("n.svg");
        write_nyquist_svg(&path, "Nyquist, L = 2/(s+1)^3", &bode, &margins).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(
            svg.contains("GM 12.04 dB at 0.3 Hz"),
            "no gain-margin label"
        );
        assert!(svg.contains("critical point −1") && svg.contains("L, ω &gt; 0"));
        std::fs::remove_dir_all(&dir).ok();
    }
}

//! Flutter and stability figures of `asefin_analysis` results: V-g (damping against velocity),
//! V-f (frequency against velocity), the root locus (Im λ/2π against Re λ) and gain/phase
//! margins against a swept parameter.

use super::{Curve, PALETTE, Result, draw_error, padded_range};
use asefin_analysis::{AnalysisError, BranchPoint, FlutterCrossing, Margins, ModeBranch};
use plotters::prelude::*;
use std::path::Path;

/// Line (or marker) plot of several curves into an SVG file (900 × 600 px); points with a
/// non-finite coordinate are left out.
fn xy_plot(
    path: &Path,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    curves: &[Curve<'_>],
    markers: bool,
    zero_line: bool,
    marks: &[(f64, f64, String)],
) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| draw_error(path, e);
    let (x0, x1) = padded_range(curves.iter().flat_map(|c| c.x.iter().copied()), 0.05)
        .ok_or_else(|| err(&"no finite data to plot"))?;
    let (y0, y1) = padded_range(curves.iter().flat_map(|c| c.y.iter().copied()), 0.05)
        .ok_or_else(|| err(&"no finite data to plot"))?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        // A long title (deck, subcase, condition and damping convention) in a smaller font, so
        // it fits the 900 px figure.
        let title_size = if title.chars().count() > 80 { 15 } else { 20 };
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", title_size))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .draw()
            .map_err(|e| err(&e))?;
        if zero_line && y0 < 0.0 && y1 > 0.0 {
            chart
                .draw_series(LineSeries::new([(x0, 0.0), (x1, 0.0)], BLACK.mix(0.4)))
                .map_err(|e| err(&e))?;
        }
        for (i, c) in curves.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let finite: Vec<(f64, f64)> =
                c.x.iter()
                    .copied()
                    .zip(c.y.iter().copied())
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .collect();
            let series = if markers {
                chart
                    .draw_series(finite.iter().map(|&p| Circle::new(p, 2, color.filled())))
                    .map_err(|e| err(&e))?
            } else {
                chart
                    .draw_series(LineSeries::new(finite, color.stroke_width(2)))
                    .map_err(|e| err(&e))?
            };
            series
                .label(c.label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        }
        // Flutter crossings: a cross at each, labelled with its speed and frequency; the label
        // runs left of a cross in the right half, so it stays inside the figure, and successive
        // labels step up a line, so crossings close together stay readable.
        for (k, (x, y, label)) in marks.iter().enumerate() {
            let red = RED.stroke_width(2);
            // About 7 px per character of the 14 px font.
            let width = 7 * i32::try_from(label.chars().count()).unwrap_or(60);
            let dx = if *x > 0.5 * (x0 + x1) { -width - 8 } else { 8 };
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((*x, *y))
                        + Cross::new((0, 0), 7, red)
                        + Text::new(
                            label.clone(),
                            (dx, -18 - 18 * i32::try_from(k % 4).unwrap_or(0)),
                            ("sans-serif", 14).into_font(),
                        ),
                ))
                .map_err(|e| err(&e))?;
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 0.8).map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    super::write_svg(path, &svg)?;
    Ok(())
}

/// The (x, y) series of each branch, with its mode label.
type Series = (String, Vec<f64>, Vec<f64>);

fn branch_series(
    branches: &[ModeBranch],
    x: impl Fn(&BranchPoint) -> f64,
    y: impl Fn(&BranchPoint) -> f64,
) -> Vec<Series> {
    branches
        .iter()
        .map(|b| {
            (
                b.mode.clone(),
                b.points.iter().map(&x).collect(),
                b.points.iter().map(&y).collect(),
            )
        })
        .collect()
}

fn curves(series: &[Series]) -> Vec<Curve<'_>> {
    series
        .iter()
        .map(|(label, x, y)| Curve::new(label, x, y))
        .collect()
}

/// V-g plot: damping g \[-\] against velocity (in `velocity_unit`, e.g. `m/s`), one curve per
/// branch, zero line marked, a labelled cross at each flutter and divergence point of
/// (`flutter`, `divergence`).
///
/// # Errors
/// [`super::PlotError::Draw`] if the file cannot be written or there is no data.
pub fn plot_vg_svg(
    path: &Path,
    title: &str,
    velocity_unit: &str,
    branches: &[ModeBranch],
    (flutter, divergence): (&[FlutterCrossing], &[FlutterCrossing]),
) -> Result<()> {
    let s = branch_series(branches, |p| p.velocity, |p| p.damping);
    xy_plot(
        path,
        title,
        &format!("velocity [{velocity_unit}]"),
        "damping g [-]",
        &curves(&s),
        false,
        true,
        &crossing_marks(flutter, divergence, velocity_unit, |_| 0.0),
    )
}

/// A mark per flutter crossing at (U_f, `y`), "flutter, MODE: U (unit), f Hz", and per
/// divergence at (U_d, 0), "divergence, MODE: U (unit)".
fn crossing_marks(
    flutter: &[FlutterCrossing],
    divergence: &[FlutterCrossing],
    velocity_unit: &str,
    y: impl Fn(&FlutterCrossing) -> f64,
) -> Vec<(f64, f64, String)> {
    let flutter = flutter.iter().map(|c| {
        (
            c.velocity,
            y(c),
            format!(
                "flutter, {}: {:.1} {velocity_unit}, {:.1} Hz",
                c.mode, c.velocity, c.frequency_hz
            ),
        )
    });
    let divergence = divergence.iter().map(|c| {
        (
            c.velocity,
            0.0,
            format!("divergence, {}: {:.1} {velocity_unit}", c.mode, c.velocity),
        )
    });
    flutter.chain(divergence).collect()
}

/// V-f plot: frequency \[Hz\] against velocity (in `velocity_unit`), one curve per branch, a labelled
/// cross at each flutter crossing of `flutter`.
///
/// # Errors
/// [`super::PlotError::Draw`] if the file cannot be written or there is no data.
pub fn plot_vf_svg(
    path: &Path,
    title: &str,
    velocity_unit: &str,
    branches: &[ModeBranch],
    (flutter, divergence): (&[FlutterCrossing], &[FlutterCrossing]),
) -> Result<()> {
    let s = branch_series(branches, |p| p.velocity, |p| p.frequency_hz);
    xy_plot(
        path,
        title,
        &format!("velocity [{velocity_unit}]"),
        "frequency [Hz]",
        &curves(&s),
        false,
        false,
        &crossing_marks(flutter, divergence, velocity_unit, |c| c.frequency_hz),
    )
}

/// Root locus: Im λ / 2π \[Hz\] against Re λ \[1/s\], markers per branch point.
///
/// # Errors
/// [`super::PlotError::Draw`] if the file cannot be written or there is no data.
pub fn plot_root_locus_svg(path: &Path, title: &str, branches: &[ModeBranch]) -> Result<()> {
    let s = branch_series(branches, |p| p.eigenvalue_real, |p| p.frequency_hz);
    xy_plot(
        path,
        title,
        "Re λ [1/s]",
        "Im λ / 2π [Hz]",
        &curves(&s),
        true,
        false,
        &[],
    )
}

/// Gain margin \[dB\] and phase margin \[deg\] against a swept parameter `values` (two curves on
/// one axis; missing margins are left out).
///
/// # Errors
/// [`super::PlotError::Analysis`] ([`AnalysisError::DimensionMismatch`]) for unequal lengths,
/// [`super::PlotError::Draw`] if the file cannot be written or there is no data.
pub fn plot_margins_svg(
    path: &Path,
    title: &str,
    parameter: &str,
    values: &[f64],
    margins: &[Margins],
) -> Result<()> {
    if values.len() != margins.len() {
        return Err(AnalysisError::DimensionMismatch {
            what: "margins vs parameter".into(),
            expected: format!("{} margin sets", values.len()),
            found: format!("{}", margins.len()),
        }
        .into());
    }
    let (gm_x, gm_y): (Vec<f64>, Vec<f64>) = values
        .iter()
        .zip(margins)
        .filter_map(|(v, m)| m.gain_margin_db.map(|g| (*v, g)))
        .unzip();
    let (pm_x, pm_y): (Vec<f64>, Vec<f64>) = values
        .iter()
        .zip(margins)
        .filter_map(|(v, m)| m.phase_margin_deg.map(|p| (*v, p)))
        .unzip();
    let curves = [
        Curve::new("gain margin [dB]", &gm_x, &gm_y),
        Curve::new("phase margin [deg]", &pm_x, &pm_y),
    ];
    xy_plot(
        path,
        title,
        parameter,
        "margin [dB] / [deg]",
        &curves,
        values.len() <= 40,
        true,
        &[],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn branch(mode: &str, sign: f64) -> ModeBranch {
        let points = (1..=10)
            .map(|i| {
                let u = 10.0 * f64::from(i);
                BranchPoint {
                    velocity: u,
                    dynamic_pressure: 0.6 * u * u,
                    mach: u / 340.0,
                    frequency_hz: 20.0 + sign * 0.1 * u,
                    damping: sign * (u - 50.0) * 1e-3,
                    eigenvalue_real: sign * (u - 50.0) * 0.1,
                    eigenvalue_imag: 2.0 * std::f64::consts::PI * (20.0 + sign * 0.1 * u),
                    reduced_frequency: None,
                }
            })
            .collect();
        ModeBranch {
            mode: mode.into(),
            points,
        }
    }

    /// Source: the SVG format — V-g, V-f and root locus files are SVGs with the branch labels
    /// (lines, markers for the root locus); margins of unequal length are refused.
    #[test]
    fn flutter_and_margin_plots_are_written() {
        let branches = vec![branch("bending", 1.0), branch("torsion", -1.0)];
        let dir = std::env::temp_dir().join(format!("asefin-plot-flutter-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        plot_vg_svg(&dir.join("vg.svg"), "V-g", "m/s", &branches, (&[], &[])).unwrap();
        plot_vf_svg(&dir.join("vf.svg"), "V-f", "m/s", &branches, (&[], &[])).unwrap();
        plot_root_locus_svg(&dir.join("rl.svg"), "root locus", &branches).unwrap();
        for f in ["vg.svg", "vf.svg"] {
            let svg = std::fs::read_to_string(dir.join(f)).unwrap();
            assert!(svg.contains("torsion") && svg.contains("<polyline"), "{f}");
        }
        let svg = std::fs::read_to_string(dir.join("rl.svg")).unwrap();
        assert!(svg.matches("<circle").count() >= 20);
        let m = Margins {
            gain_margin_db: Some(6.0),
            phase_crossover_omega: None,
            phase_margin_deg: Some(45.0),
            gain_crossover_omega: None,
            gain_crossovers: Vec::new(),
            phase_crossovers: Vec::new(),
        };
        let ms = vec![m.clone(), m];
        plot_margins_svg(&dir.join("m.svg"), "margins", "gain", &[1.0, 2.0], &ms).unwrap();
        assert!(plot_margins_svg(&dir.join("m.svg"), "margins", "gain", &[1.0], &ms).is_err());
        assert!(plot_vg_svg(&dir.join("none.svg"), "V-g", "m/s", &[], (&[], &[])).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

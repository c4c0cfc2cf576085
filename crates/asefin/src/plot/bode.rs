//! Bode figure of forward-path frequency responses (`asefin_actuator::bode::BodeData`: FWTF1/2/3
//! of the paper's Figure 6): magnitude \[dB\] and phase \[deg\] against frequency \[Hz\].

use super::{PALETTE, Result, draw_error, padded_range};
use asefin_actuator::bode::BodeData;
use plotters::prelude::*;
use std::path::Path;

/// Writes a two-panel Bode plot (magnitude \[dB\] and phase \[deg\] against frequency \[Hz\], log
/// axis) of `curves` to the SVG file `path`, with the 0 dB and −180° lines.
///
/// # Errors
/// [`super::PlotError::Draw`] when the file cannot be written or there is nothing to plot.
pub fn write_bode_svg(path: &Path, title: &str, curves: &[BodeData]) -> Result<()> {
    let (f_lo, f_hi) = curves
        .iter()
        .flat_map(|c| c.frequency_hz.iter().copied())
        .filter(|f| f.is_finite() && *f > 0.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), f| {
            (a.min(f), b.max(f))
        });
    if !(f_lo.is_finite() && f_hi > f_lo) {
        return Err(draw_error(path, "no frequency range to plot"));
    }
    let (m_lo, m_hi) = padded_range(
        curves.iter().flat_map(|c| c.magnitude_db.iter().copied()),
        0.05,
    )
    .unwrap_or((-1.0, 1.0));
    let (p_lo, p_hi) = padded_range(
        curves.iter().flat_map(|c| c.phase_deg.iter().copied()),
        0.05,
    )
    .unwrap_or((-1.0, 1.0));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(path, e))?;
        let root = root
            .titled(title, ("sans-serif", 20))
            .map_err(|e| draw_error(path, e))?;
        let panels = root.split_evenly((2, 1));
        let specs = [
            ("magnitude [dB]", m_lo, m_hi, 0usize),
            ("phase [deg]", p_lo, p_hi, 1usize),
        ];
        for (panel, (label, lo, hi, which)) in panels.iter().zip(specs) {
            let mut chart = ChartBuilder::on(panel)
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(60)
                .build_cartesian_2d((f_lo..f_hi).log_scale(), lo..hi)
                .map_err(|e| draw_error(path, e))?;
            chart
                .configure_mesh()
                .x_desc("frequency [Hz]")
                .y_desc(label)
                .draw()
                .map_err(|e| draw_error(path, e))?;
            for (k, c) in curves.iter().enumerate() {
                let color = PALETTE[k % PALETTE.len()];
                let ys = if which == 0 {
                    &c.magnitude_db
                } else {
                    &c.phase_deg
                };
                let series = chart
                    .draw_series(LineSeries::new(
                        c.frequency_hz
                            .iter()
                            .zip(ys.iter())
                            .filter(|(f, y)| y.is_finite() && **f > 0.0)
                            .map(|(f, y)| (*f, *y)),
                        color.stroke_width(2),
                    ))
                    .map_err(|e| draw_error(path, e))?;
                series
                    .label(c.name.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
            }
            if which == 0 {
                // 0 dB line for the crossover, −180° line in the phase panel below.
                chart
                    .draw_series(LineSeries::new([(f_lo, 0.0), (f_hi, 0.0)], BLACK.mix(0.4)))
                    .map_err(|e| draw_error(path, e))?;
            } else {
                chart
                    .draw_series(LineSeries::new(
                        [(f_lo, -180.0), (f_hi, -180.0)],
                        BLACK.mix(0.4),
                    ))
                    .map_err(|e| draw_error(path, e))?;
            }
            super::draw_legend(&mut chart, SeriesLabelPosition::LowerLeft, 0.8)
                .map_err(|e| draw_error(path, e))?;
        }
        root.present().map_err(|e| draw_error(path, e))?;
    }
    super::write_svg(path, &svg)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the SVG format — the Bode file is an SVG with the curve's name and polylines;
    /// no positive frequency is an error.
    #[test]
    fn writes_a_bode_svg() {
        let omega: Vec<f64> = (0..50).map(|k| 10f64.powf(k as f64 / 10.0)).collect();
        let frequency_hz: Vec<f64> = omega
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect();
        let bode = BodeData {
            name: "FWTF1".into(),
            magnitude_db: omega.iter().map(|w| -20.0 * w.log10()).collect(),
            phase_deg: vec![-90.0; omega.len()],
            omega,
            frequency_hz,
        };
        let dir = std::env::temp_dir().join(format!("asefin-plot-bode-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("fwtf1.svg");
        write_bode_svg(&path, "forward path", std::slice::from_ref(&bode)).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.starts_with("<svg") && text.contains("FWTF1") && text.contains("polyline"));
        let empty = BodeData {
            frequency_hz: vec![0.0],
            ..bode
        };
        assert!(write_bode_svg(&path, "none", &[empty]).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

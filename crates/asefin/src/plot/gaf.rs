//! Aerodynamic figures: Re and Im of a GAF element Q_ij against the reduced frequency, and the
//! chordwise pressure jump ΔCp of a strip (data from [`asefin_aero::series`]).

use super::{Result, draw_error, padded_range};
use asefin_aero::series::{chordwise_pressure, gaf_element};
use asefin_aero::{AeroModel, GafTable};
use asefin_core::{MatRef, c64};
use plotters::prelude::*;
use std::path::Path;

/// Draws two curves (real and imaginary parts of `y`) with markers against `x` into an SVG file.
fn draw_complex(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    x: &[f64],
    y: &[c64],
) -> Result<()> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(path, e))?;
        let (x0, x1) = padded_range(x.iter().copied(), 0.05).unwrap_or((-1.0, 1.0));
        let (y0, y1) =
            padded_range(y.iter().flat_map(|z| [z.re, z.im]), 0.05).unwrap_or((-1.0, 1.0));
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| draw_error(path, e))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .draw()
            .map_err(|e| draw_error(path, e))?;
        let re: Vec<(f64, f64)> = x.iter().zip(y).map(|(&a, b)| (a, b.re)).collect();
        let im: Vec<(f64, f64)> = x.iter().zip(y).map(|(&a, b)| (a, b.im)).collect();
        chart
            .draw_series(LineSeries::new(re.clone(), BLUE.stroke_width(2)))
            .map_err(|e| draw_error(path, e))?
            .label("real part")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        chart
            .draw_series(re.iter().map(|&p| Circle::new(p, 3, BLUE.filled())))
            .map_err(|e| draw_error(path, e))?;
        chart
            .draw_series(LineSeries::new(im.clone(), RED.stroke_width(2)))
            .map_err(|e| draw_error(path, e))?
            .label("imaginary part")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        chart
            .draw_series(im.iter().map(|&p| Circle::new(p, 3, RED.filled())))
            .map_err(|e| draw_error(path, e))?;
        super::draw_legend(&mut chart, SeriesLabelPosition::MiddleRight, 0.8)
            .map_err(|e| draw_error(path, e))?;
        root.present().map_err(|e| draw_error(path, e))?;
    }
    super::write_svg(path, &svg)?;
    Ok(())
}

/// Writes an SVG plot of Re Q_ij(k) and Im Q_ij(k) \[m³ per modal unit²\] against the reduced
/// frequency k = ωb/U of `table`.
///
/// # Errors
/// [`super::PlotError::Aero`] for a mode index ≥ the mode count, [`super::PlotError::Draw`]
/// when the file cannot be written.
pub fn write_gaf_plot_svg(
    table: &GafTable,
    i: usize,
    j: usize,
    path: impl AsRef<Path>,
) -> Result<()> {
    let q = gaf_element(table, i, j)?;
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
/// e.g. from `asefin_aero::dlm::gaf::pressure_coefficients`) of mode column `mode`.
///
/// # Errors
/// [`super::PlotError::Aero`] for a strip or mode that does not exist or a `delta_cp` without
/// one row per box ([`asefin_aero::series::chordwise_pressure`]), [`super::PlotError::Draw`]
/// when the file cannot be written.
pub fn write_pressure_plot_svg(
    model: &AeroModel,
    delta_cp: MatRef<'_, c64>,
    mode: usize,
    surface: usize,
    strip: usize,
    title: &str,
    path: impl AsRef<Path>,
) -> Result<()> {
    let cp = chordwise_pressure(model, delta_cp, mode, surface, strip)?;
    draw_complex(
        path.as_ref(),
        title,
        "x/c (box quarter-chord points)",
        "ΔCp",
        &cp.x_over_c,
        &cp.delta_cp,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use asefin_aero::dlm::{compute_gaf_from_box_shapes, pressure_coefficients};
    use asefin_aero::{BoxShapes, LiftingSurface};

    /// The GAF and ΔCp plots are written as SVG files; a mode outside the table is refused.
    #[test]
    fn gaf_and_pressure_plots_are_written() {
        let fin = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.5, 0.0, 4, 2);
        let m = AeroModel::new(vec![fin], true).unwrap();
        let shapes = BoxShapes::rigid_plunge_pitch(&m, 0.1, 0.05);
        let names = vec!["plunge".to_string(), "hinge".to_string()];
        let t =
            compute_gaf_from_box_shapes(&m, &shapes, &names, 0.75, 0.1, &[0.0, 0.2, 1.0]).unwrap();
        let dir = std::env::temp_dir().join(format!("asefin-plot-gaf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        write_gaf_plot_svg(&t, 1, 1, dir.join("q11.svg")).unwrap();
        assert!(write_gaf_plot_svg(&t, 2, 1, dir.join("bad.svg")).is_err());
        let cp = pressure_coefficients(&m, &shapes, 0.75, 0.1, 0.5).unwrap();
        write_pressure_plot_svg(
            &m,
            cp.as_ref(),
            1,
            0,
            0,
            "pitch, k = 0.5",
            dir.join("cp.svg"),
        )
        .unwrap();
        assert!(
            write_pressure_plot_svg(&m, cp.as_ref(), 1, 0, 99, "x", dir.join("bad.svg")).is_err()
        );
        let svg = std::fs::read_to_string(dir.join("q11.svg")).unwrap();
        assert!(svg.contains("<svg") && svg.contains("real part"));
        let svg = std::fs::read_to_string(dir.join("cp.svg")).unwrap();
        assert!(svg.contains("imaginary part") && svg.matches("<circle").count() >= 4);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

//! Mode-shape figure of an `asefin_modal::ModalModel`: a plan view and a deformed view side
//! by side, with a colour bar.
//!
//! - **Plan view** (x aft to the right, y root → tip up, equal scales): each element is filled
//!   with the diverging colour of the mode's displacement w normalized by its peak |w| (blue −1,
//!   white 0, red +1), interpolated bilinearly from its corners on a 4 × 4 sub-grid; the nodal
//!   lines w = 0 are drawn black (the zero level of that same interpolation, by marching
//!   squares), the hinge axis x = x_h dashed.
//! - **Deformed view**: the same surface in an oblique projection (span to the right, chord
//!   receding at 40°, w up, scaled so that the peak is a quarter of the span) over the
//!   undeformed outline.
//!
//! An imported model without elements is drawn as coloured grid points.

use super::{PlotError, Result, draw_error};
use asefin_modal::ModalModel;
use plotters::prelude::*;
use std::path::Path;

fn colour(v: f64) -> RGBColor {
    let v = v.clamp(-1.0, 1.0);
    let fade = |c: f64| (255.0 * c).round() as u8;
    if v >= 0.0 {
        RGBColor(255, fade(1.0 - v), fade(1.0 - v))
    } else {
        RGBColor(fade(1.0 + v), fade(1.0 + v), 255)
    }
}

/// Sub-cells per element edge of the bilinear colour field and nodal lines.
const SUBDIVISION: usize = 4;

/// One sub-cell of an element: its four corners (x, y) \[m\] and w/max|w| at each.
type Cell = ([(f64, f64); 4], [f64; 4]);

/// The sub-cells of every element of `model` for `mode`: the element's bilinear map
/// P(ξ, η) = Σ Nᵢ Pᵢ, w(ξ, η) = Σ Nᵢ wᵢ (N₀ = (1−ξ)(1−η), N₁ = ξ(1−η), N₂ = ξη,
/// N₃ = (1−ξ)η) on a [`SUBDIVISION`]² grid; a triangle ([a, b, c, c]) is the degenerate quad.
fn cells(model: &ModalModel, mode: usize) -> Vec<Cell> {
    let pos = model.grid_positions();
    let (w, _) = model.shape_w_unit_peak(mode);
    let norm = |g: usize| w[g];
    let n = SUBDIVISION;
    let mut out = Vec::with_capacity(model.element_grid_indices().len() * n * n);
    for nodes in model.element_grid_indices() {
        let corner = nodes.map(|g| (pos[g][0], pos[g][1], norm(g)));
        let at = |xi: f64, eta: f64| {
            let shape = [
                (1.0 - xi) * (1.0 - eta),
                xi * (1.0 - eta),
                xi * eta,
                (1.0 - xi) * eta,
            ];
            shape
                .iter()
                .zip(&corner)
                .fold((0.0, 0.0, 0.0), |(x, y, v), (s, c)| {
                    (x + s * c.0, y + s * c.1, v + s * c.2)
                })
        };
        for i in 0..n {
            for j in 0..n {
                let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
                let (c, d) = (j as f64 / n as f64, (j + 1) as f64 / n as f64);
                let p = [at(a, c), at(b, c), at(b, d), at(a, d)];
                out.push((p.map(|q| (q.0, q.1)), p.map(|q| q.2)));
            }
        }
    }
    out
}

/// The nodal-line segments w = 0 of `cells` in plan coordinates \[m\]: on each sub-cell edge
/// whose ends differ in sign, the linear zero crossing; two crossings make a segment, four (a
/// saddle) two segments in edge order.
fn nodal_segments(cells: &[Cell]) -> Vec<[(f64, f64); 2]> {
    let mut segments = Vec::new();
    for (p, v) in cells {
        let mut crossings = Vec::with_capacity(4);
        for k in 0..4 {
            let (a, b) = (k, (k + 1) % 4);
            if (v[a] < 0.0) != (v[b] < 0.0) && v[a] != v[b] {
                let t = v[a] / (v[a] - v[b]);
                crossings.push((
                    p[a].0 + t * (p[b].0 - p[a].0),
                    p[a].1 + t * (p[b].1 - p[a].1),
                ));
            }
        }
        for pair in crossings.chunks_exact(2) {
            segments.push([pair[0], pair[1]]);
        }
    }
    segments
}

/// The mode's title: `mode 2 (elastic 2), 143.82 Hz` or the hinge rotation.
fn mode_title(model: &ModalModel, mode: usize) -> String {
    let name = model
        .mode_names()
        .get(mode)
        .map_or(String::new(), |n| n.to_string());
    let frequency = if mode == model.hinge_mode_index() {
        "rigid hinge rotation".to_string()
    } else {
        let i = if mode > model.hinge_mode_index() {
            mode - 1
        } else {
            mode
        };
        model
            .elastic_frequencies_hz()
            .get(i)
            .map_or(String::new(), |f| format!("{f:.2} Hz"))
    };
    format!("mode {mode} ({name}), {frequency}")
}

/// Writes mode `mode` (canonical index: 0 = hinge, 1..=ns elastic) of `model` to `path` (SVG):
/// the plan view with nodal lines and the hinge axis, a colour bar, and the deformed view.
///
/// # Errors
/// [`PlotError::OutOfRange`] naming `mode` for a mode that does not exist,
/// [`PlotError::Draw`] when the file cannot be written.
pub fn write_mode_shape_svg(model: &ModalModel, mode: usize, path: &Path) -> Result<()> {
    let nm = model.elastic_count() + 1;
    if mode >= nm {
        return Err(PlotError::OutOfRange {
            what: "mode".into(),
            index: mode,
            expected: format!("a mode index in 0..{nm} (0 = hinge)"),
        });
    }
    let plot_err = |e: String| draw_error(path, e);
    let pos = model.grid_positions();
    let (w, _) = model.shape_w_unit_peak(mode);
    let norm = |g: usize| w[g];
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in &pos {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let span = (y1 - y0).max(1e-9);
    let pad = 0.05 * (x1 - x0).max(y1 - y0).max(1e-9);
    let (px0, px1, py0, py1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    // Panels: plan view, colour bar, deformed view; a title band above.
    let plan_width = 400u32;
    let bar_width = 70u32;
    let deformed_width = 460u32;
    let height =
        ((f64::from(plan_width) * (py1 - py0) / (px1 - px0)).round() as u32).clamp(220, 900);
    let title_band = 48u32;
    let width = plan_width + bar_width + deformed_width;
    let cells = cells(model, mode);
    let mut svg = String::new();
    {
        let page =
            SVGBackend::with_string(&mut svg, (width, height + title_band)).into_drawing_area();
        page.fill(&WHITE).map_err(|e| plot_err(e.to_string()))?;
        page.draw(&Text::new(
            mode_title(model, mode),
            (10, 6),
            ("sans-serif", 18).into_font(),
        ))
        .map_err(|e| plot_err(e.to_string()))?;
        page.draw(&Text::new(
            format!(
                "plan view (x aft, y to the tip): colour = w / max|w|, black = nodal lines w = 0, dashed = hinge axis x = {:.4} m; right: deformed view",
                model.hinge_x()
            ),
            (10, 28),
            ("sans-serif", 12).into_font(),
        ))
        .map_err(|e| plot_err(e.to_string()))?;
        let (_, body) = page.split_vertically(title_band);
        let (plan, rest) = body.split_horizontally(plan_width);
        let (bar, deformed) = rest.split_horizontally(bar_width);
        let (pw, ph) = (f64::from(plan_width), f64::from(height));
        let to_px = |x: f64, y: f64| -> (i32, i32) {
            (
                ((x - px0) / (px1 - px0) * pw).round() as i32,
                ((py1 - y) / (py1 - py0) * ph).round() as i32,
            )
        };
        let elements = model.element_grid_indices();
        if elements.is_empty() {
            for (g, p) in pos.iter().enumerate() {
                plan.draw(&Circle::new(to_px(p[0], p[1]), 6, colour(norm(g)).filled()))
                    .map_err(|e| plot_err(e.to_string()))?;
                plan.draw(&Circle::new(to_px(p[0], p[1]), 6, BLACK.stroke_width(1)))
                    .map_err(|e| plot_err(e.to_string()))?;
            }
        } else {
            for (p, v) in &cells {
                let mean = v.iter().sum::<f64>() / 4.0;
                let pts: Vec<(i32, i32)> = p.iter().map(|&(x, y)| to_px(x, y)).collect();
                plan.draw(&Polygon::new(pts, colour(mean).filled()))
                    .map_err(|e| plot_err(e.to_string()))?;
            }
            for nodes in &elements {
                let mut outline: Vec<(i32, i32)> =
                    nodes.iter().map(|&g| to_px(pos[g][0], pos[g][1])).collect();
                outline.push(outline[0]);
                plan.draw(&PathElement::new(outline, BLACK.mix(0.35).stroke_width(1)))
                    .map_err(|e| plot_err(e.to_string()))?;
            }
            for [a, b] in nodal_segments(&cells) {
                plan.draw(&PathElement::new(
                    vec![to_px(a.0, a.1), to_px(b.0, b.1)],
                    BLACK.stroke_width(3),
                ))
                .map_err(|e| plot_err(e.to_string()))?;
            }
        }
        // The hinge axis, dashed along the span.
        let (hx, top, bottom) = (
            model.hinge_x(),
            to_px(model.hinge_x(), py1).1,
            to_px(model.hinge_x(), py0).1,
        );
        let hxp = to_px(hx, 0.0).0;
        let dash = 8;
        let mut yy = top;
        while yy < bottom {
            plan.draw(&PathElement::new(
                vec![(hxp, yy), (hxp, (yy + dash).min(bottom))],
                RGBColor(20, 120, 20).stroke_width(2),
            ))
            .map_err(|e| plot_err(e.to_string()))?;
            yy += 2 * dash;
        }
        // Colour bar: +1 at the top, −1 at the bottom.
        let (bar_top, bar_bottom) = (20i32, height as i32 - 20);
        let steps = 40;
        super::draw_colour_key(
            &bar,
            (bar_top, bar_bottom, 28),
            (0..steps).map(|k| {
                let v = 1.0 - 2.0 * (k as f64 + 0.5) / steps as f64;
                let y_a = bar_top + (bar_bottom - bar_top) * k / steps;
                let y_b = bar_top + (bar_bottom - bar_top) * (k + 1) / steps;
                (y_a, y_b, colour(v))
            }),
            [
                (1.0, "+1"),
                (0.5, "0.5"),
                (0.0, "0"),
                (-0.5, "-0.5"),
                (-1.0, "-1"),
            ]
            .map(|(v, label)| {
                let y =
                    bar_top + ((1.0 - v) / 2.0 * f64::from(bar_bottom - bar_top)).round() as i32;
                (y, label.to_string())
            }),
            ("w/max|w|", (2, 2), 11),
        )
        .map_err(plot_err)?;
        // Deformed view: oblique projection u = y + 0.8x cos 40°, v = 0.8x sin 40° + w·span/4.
        if !cells.is_empty() {
            let (c40, s40) = (40f64.to_radians().cos(), 40f64.to_radians().sin());
            let lift = 0.25 * span;
            let project = |x: f64, y: f64, v: f64| (y + 0.8 * x * c40, 0.8 * x * s40 + v * lift);
            let mut extent = (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            );
            for (p, v) in &cells {
                for k in 0..4 {
                    for vv in [v[k], 0.0] {
                        let (u, z) = project(p[k].0, p[k].1, vv);
                        extent = (
                            extent.0.min(u),
                            extent.1.max(u),
                            extent.2.min(z),
                            extent.3.max(z),
                        );
                    }
                }
            }
            let (dw, dh) = (f64::from(deformed_width) - 30.0, ph - 30.0);
            let scale = (dw / (extent.1 - extent.0)).min(dh / (extent.3 - extent.2).max(1e-12));
            let to_dpx = |(u, z): (f64, f64)| -> (i32, i32) {
                (
                    (15.0 + (u - extent.0) * scale).round() as i32,
                    (15.0 + (extent.3 - z) * scale).round() as i32,
                )
            };
            // The undeformed outline first, then the surface far (large x) to near.
            for nodes in &elements {
                let mut outline: Vec<(i32, i32)> = nodes
                    .iter()
                    .map(|&g| to_dpx(project(pos[g][0], pos[g][1], 0.0)))
                    .collect();
                outline.push(outline[0]);
                deformed
                    .draw(&PathElement::new(outline, BLACK.mix(0.25).stroke_width(1)))
                    .map_err(|e| plot_err(e.to_string()))?;
            }
            let mut order: Vec<usize> = (0..cells.len()).collect();
            let depth = |c: &Cell| c.0.iter().map(|q| q.0).sum::<f64>();
            order.sort_by(|&a, &b| depth(&cells[b]).total_cmp(&depth(&cells[a])));
            for k in order {
                let (p, v) = &cells[k];
                let pts: Vec<(i32, i32)> = (0..4)
                    .map(|i| to_dpx(project(p[i].0, p[i].1, v[i])))
                    .collect();
                let mean = v.iter().sum::<f64>() / 4.0;
                deformed
                    .draw(&Polygon::new(pts.clone(), colour(mean).filled()))
                    .map_err(|e| plot_err(e.to_string()))?;
                let mut edge = pts;
                edge.push(edge[0]);
                deformed
                    .draw(&PathElement::new(edge, BLACK.mix(0.15).stroke_width(1)))
                    .map_err(|e| plot_err(e.to_string()))?;
            }
        }
        page.present().map_err(|e| plot_err(e.to_string()))?;
    }
    super::write_svg(path, &svg)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use asefin_modal::{FinStructure, Material, MeshSpec, Planform, Thickness};

    /// The SVG is written, has a filled polygon per sub-cell of every element in each of its two
    /// views, and a bad mode index is an error naming `mode`.
    #[test]
    fn writes_both_views_of_every_element() {
        let p = Planform {
            root_chord: 0.2,
            tip_chord: 0.1,
            span: 0.15,
            le_sweep: 0.5,
        };
        let fin = FinStructure::new(
            p,
            Material::aluminium(),
            Thickness::Uniform(0.006),
            MeshSpec::default(),
            None,
            &[],
            0.08,
        )
        .unwrap();
        let model = fin.modal_model(2, 0.02).unwrap();
        let dir = std::env::temp_dir().join(format!("asefin-plot-modes-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("mode1.svg");
        write_mode_shape_svg(&model, 1, &path).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg"));
        assert_eq!(
            svg.matches("<polygon").count(),
            2 * 42 * SUBDIVISION * SUBDIVISION
        );
        assert!(svg.contains("hinge axis x = 0.0800 m") && svg.contains("w/max|w|"));
        let err = write_mode_shape_svg(&model, 3, &path).unwrap_err();
        assert!(err.to_string().contains("mode"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The hinge mode is the rigid rotation w = −(x − x_h)θ (closed form): linear, so its
    /// bilinear interpolation is exact and every nodal-line point lies on the hinge axis; an
    /// elastic mode of a cantilevered plate has nodal lines too, and none of them leaves the
    /// planform.
    #[test]
    fn the_hinge_mode_has_its_nodal_line_on_the_hinge_axis() {
        let fin = FinStructure::new(
            Planform {
                root_chord: 0.25,
                tip_chord: 0.12,
                span: 0.2,
                le_sweep: 0.6,
            },
            Material::aluminium(),
            Thickness::Uniform(0.005),
            MeshSpec::default(),
            None,
            &[],
            0.09,
        )
        .unwrap();
        let model = fin.modal_model(3, 0.02).unwrap();
        let hinge = nodal_segments(&cells(&model, model.hinge_mode_index()));
        assert!(!hinge.is_empty());
        for [a, b] in &hinge {
            assert!(
                (a.0 - 0.09).abs() < 1e-12 && (b.0 - 0.09).abs() < 1e-12,
                "{a:?} {b:?}"
            );
        }
        let elastic = nodal_segments(&cells(&model, 2));
        assert!(!elastic.is_empty());
        for [a, b] in &elastic {
            for p in [a, b] {
                assert!((-1e-12..=0.2 + 1e-12).contains(&p.1), "{p:?}");
            }
        }
    }
}

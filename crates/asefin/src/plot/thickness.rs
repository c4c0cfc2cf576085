//! Plan-view thickness figure of the finite-element fin (`asefin modes --out`).
//!
//! Each element is filled with the colour of its mean thickness ⟨t⟩ = ∫t dA / A (the value
//! its plate section is built from, `asefin_modal::section`) on a viridis-like scale from the
//! thinnest (dark blue) to the thickest element (yellow), with a colour key in mm; x to the
//! right, y (root → tip) up, equal scales; the hinge axis is drawn dashed and the centre of
//! gravity as a cross.

use super::{Result, draw_error};
use asefin_modal::FinSummary;
use plotters::prelude::*;
use std::path::Path;

/// Viridis anchors (0, ¼, ½, ¾, 1).
const SCALE: [(u8, u8, u8); 5] = [
    (68, 1, 84),
    (59, 82, 139),
    (33, 145, 140),
    (94, 201, 98),
    (253, 231, 37),
];

/// Colour of `v` ∈ [0, 1] (clamped) on the scale.
fn colour(v: f64) -> RGBColor {
    let v = if v.is_finite() {
        v.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let s = 4.0 * v;
    let i = (s.floor() as usize).min(3);
    let f = s - i as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (SCALE[i], SCALE[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Writes the thickness of every element of `fin` as a coloured plan view to `path` (SVG,
/// 640 px wide plus a 90 px colour key), with the hinge axis and the centre of gravity.
///
/// # Errors
/// [`super::PlotError::Draw`] when there is no finite thickness or the file cannot be
/// written.
pub fn write_thickness_svg(fin: &FinSummary, path: &Path) -> Result<()> {
    let plot_err = |e: String| draw_error(path, e);
    let mesh = &fin.mesh;
    let t = &fin.element_thickness;
    let (t0, t1) = t
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if !(t0.is_finite() && t1.is_finite()) || t.len() != mesh.element_count() {
        return Err(plot_err("no finite element thickness to draw".into()));
    }
    let span = if t1 > t0 { t1 - t0 } else { 1.0 };
    let norm = |v: f64| (v - t0) / span;
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in mesh.grids() {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    x0 = x0.min(fin.hinge_axis_x);
    x1 = x1.max(fin.hinge_axis_x);
    let pad = 0.05 * (x1 - x0).max(y1 - y0).max(1e-9);
    let (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let width = 640u32;
    let key_width = 90u32;
    let height = ((f64::from(width) * (y1 - y0) / (x1 - x0)).round() as u32).clamp(160, 2000);
    let title_band = 44u32;
    let mut svg = String::new();
    {
        let page = SVGBackend::with_string(&mut svg, (width + key_width, height + title_band))
            .into_drawing_area();
        page.fill(&WHITE).map_err(|e| plot_err(e.to_string()))?;
        let title = format!(
            "plate thickness: {:.3} to {:.3} mm; mass {:.4} kg",
            1e3 * t0,
            1e3 * t1,
            fin.total_mass
        );
        page.draw(&Text::new(title, (10, 6), ("sans-serif", 18).into_font()))
            .map_err(|e| plot_err(e.to_string()))?;
        page.draw(&Text::new(
            "plan view, x aft / y to the tip; colour = element mean thickness; dashed: hinge axis; x: centre of gravity",
            (10, 26),
            ("sans-serif", 12).into_font(),
        ))
        .map_err(|e| plot_err(e.to_string()))?;
        let (_, below) = page.split_vertically(title_band);
        let (root, key) = below.split_horizontally(width);
        let (pw, ph) = (f64::from(width), f64::from(height));
        let to_px = |x: f64, y: f64| -> (i32, i32) {
            (
                ((x - x0) / (x1 - x0) * pw).round() as i32,
                ((y1 - y) / (y1 - y0) * ph).round() as i32,
            )
        };
        for (e, nodes) in mesh.elements().iter().enumerate() {
            let pts: Vec<(i32, i32)> = nodes
                .iter()
                .map(|&g| to_px(mesh.grids()[g][0], mesh.grids()[g][1]))
                .collect();
            root.draw(&Polygon::new(pts.clone(), colour(norm(t[e])).filled()))
                .map_err(|e| plot_err(e.to_string()))?;
            let mut outline = pts;
            outline.push(outline[0]);
            root.draw(&PathElement::new(outline, BLACK.mix(0.4).stroke_width(1)))
                .map_err(|e| plot_err(e.to_string()))?;
        }
        // Hinge axis (dashed, across the plan view) and centre of gravity.
        let (hx, _) = to_px(fin.hinge_axis_x, 0.0);
        let mut y = 0;
        while y < height as i32 {
            root.draw(&PathElement::new(
                vec![(hx, y), (hx, (y + 8).min(height as i32))],
                RED.stroke_width(2),
            ))
            .map_err(|e| plot_err(e.to_string()))?;
            y += 14;
        }
        let (cx, cy) = to_px(fin.centre_of_gravity[0], fin.centre_of_gravity[1]);
        for (a, b) in [((-7, -7), (7, 7)), ((-7, 7), (7, -7))] {
            root.draw(&PathElement::new(
                vec![(cx + a.0, cy + a.1), (cx + b.0, cy + b.1)],
                BLACK.stroke_width(3),
            ))
            .map_err(|e| plot_err(e.to_string()))?;
        }
        // Colour key: a vertical bar, thick at the top, labelled in mm.
        let (bar_top, bar_bottom) = (20i32, height as i32 - 20);
        let steps = 50;
        super::draw_colour_key(
            &key,
            (bar_top, bar_bottom, 30),
            (0..steps).map(|i| {
                let v0 = 1.0 - f64::from(i) / f64::from(steps);
                let ya = bar_top + (bar_bottom - bar_top) * i / steps;
                let yb = bar_top + (bar_bottom - bar_top) * (i + 1) / steps;
                (ya, yb, colour(v0))
            }),
            (0..=4).map(|k| {
                let v = f64::from(k) / 4.0;
                let yk = bar_bottom - ((bar_bottom - bar_top) as f64 * v).round() as i32;
                (yk, format!("{:.2}", 1e3 * (t0 + v * (t1 - t0))))
            }),
            ("t [mm]", (10, 2), 12),
        )
        .map_err(plot_err)?;
        page.present().map_err(|e| plot_err(e.to_string()))?;
    }
    super::write_svg(path, &svg)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use asefin_modal::{
        FinStructure, Material, MeshSpec, Planform, ProfileKind, ProfiledFin, SectionProfile,
        Thickness,
    };

    /// One filled polygon per element, a key in mm up to the thickest element, and the key's
    /// top colour drawn.
    #[test]
    fn writes_one_polygon_per_element_and_a_key_in_mm() {
        let p = Planform {
            root_chord: 0.2,
            tip_chord: 0.1,
            span: 0.15,
            le_sweep: 0.5,
        };
        let profile =
            ProfiledFin::new(p, SectionProfile::new(ProfileKind::DoubleWedge, 0.04, 0.03)).unwrap();
        let fin = FinStructure::new(
            p,
            Material::aluminium(),
            Thickness::Profile(profile),
            MeshSpec::default(),
            None,
            &[],
            0.08,
        )
        .unwrap()
        .summary();
        let dir =
            std::env::temp_dir().join(format!("asefin-plot-thickness-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("thickness.svg");
        write_thickness_svg(&fin, &path).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg"));
        assert_eq!(svg.matches("<polygon").count(), 42);
        assert!(svg.contains("t [mm]"));
        let t1 = fin.element_thickness.iter().copied().fold(0.0, f64::max);
        assert!(
            svg.contains(&format!("{:.2}", 1e3 * t1)),
            "key lacks the maximum"
        );
        let top = colour(1.0);
        assert!(svg.contains(&format!("#{:02X}{:02X}{:02X}", top.0, top.1, top.2)));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

//! The beam spline (Nastran's SPLINE2): an infinite beam along one axis, bent and twisted by
//! the structural grids through attachment springs, whose deflection w(y) and twist θ(y)
//! interpolate the grids' normal displacement, bending slope and twist.
//!
//! Along the spline axis y, with bending stiffness EI = 1 and torsional stiffness GJ = 1/DTOR
//! (the flexibility ratio EI/GJ), the grids at stations y_g apply forces P_g, couples m_g (each
//! raising dw/dy) and torques T_g. With no load at infinity (Σ P = 0, Σ (P y + m) = 0, Σ T = 0),
//!
//! w(y) = a₀ + a₁ y + Σ_g P_g G(y − y_g) − Σ_g m_g G′(y − y_g),  G(r) = |r|³/12, G′(r) = r|r|/4,
//! θ(y) = c₀ − (DTOR/2) Σ_g T_g |y − y_g|,
//!
//! and the attachments close the system: w(y_g) + DZ P_g = w_g, w′(y_g) + DTHX m_g = θx_g and
//! θ(y_g) + DTHY T_g = θy_g. With zero flexibilities the deflection is the piecewise cubic
//! Hermite interpolant of (w_g, θx_g) between grids and straight beyond them, the twist
//! piecewise linear and constant beyond; a rotation that is not attached (DTHX or DTHY blank)
//! drops its equations: the deflection is then the natural cubic spline through w_g, the twist
//! zero. Both systems are symmetric (Maxwell), solved once by LU; the interpolation weights
//! at any point are a row of E S⁻¹.

use crate::error::{AeroError, Result};
use asefin_core::Mat;
use asefin_core::linalg::Lu;

/// The attachment of the structural grids to the beam spline (Nastran's SPLINE2 fields).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamAttachment {
    /// Linear attachment flexibility DZ (0: the deflection passes through the grids)
    /// [length per unit force of the EI = 1 beam].
    pub deflection: f64,
    /// Flexibility DTHX of the bending-slope attachment, `None` when the grids' bending
    /// rotations are not attached.
    pub slope: Option<f64>,
    /// Flexibility DTHY of the twist attachment, `None` when the twists are not attached
    /// (the interpolated twist is then zero).
    pub twist: Option<f64>,
    /// Torsional flexibility ratio DTOR = EI/GJ [-].
    pub torsion_ratio: f64,
}

impl Default for BeamAttachment {
    /// Every motion attached rigidly, DTOR = 1.
    fn default() -> Self {
        Self {
            deflection: 0.0,
            slope: Some(0.0),
            twist: Some(0.0),
            torsion_ratio: 1.0,
        }
    }
}

/// Interpolation weights at points of the spline axis: each matrix has one row per point and
/// 3 n columns over the grid data [w₁ … w_n, θx₁ … θx_n, θy₁ … θy_n] (w in length units,
/// rotations in rad).
#[derive(Debug, Clone, PartialEq)]
pub struct BeamWeights {
    /// Deflection w(y) of the axis [length per data unit].
    pub deflection: Mat<f64>,
    /// Slope dw/dy of the axis [per data unit].
    pub deflection_slope: Mat<f64>,
    /// Twist θ(y) about the axis [rad per data unit].
    pub twist: Mat<f64>,
    /// Twist rate dθ/dy [rad per length per data unit].
    pub twist_rate: Mat<f64>,
}

/// A factored beam spline on grid stations (module docs). It is solved in the scaled
/// coordinate η = (y − c)/L (c the mean station, L the largest distance from it), with the
/// flexibilities that leave the minimized energy, hence the interpolant, unchanged:
/// DZ/L³, DTHX/L, DTHY/(L·DTOR), slopes times L, EI = GJ = 1.
#[derive(Debug)]
pub struct BeamSpline {
    /// Scaled stations η_g.
    stations: Vec<f64>,
    center: f64,
    scale: f64,
    /// The scaled attachment (torsion ratio 1).
    attachment: BeamAttachment,
    bending: Lu,
    torsion: Option<Lu>,
}

fn green(r: f64) -> f64 {
    r.abs().powi(3) / 12.0
}
fn green_1(r: f64) -> f64 {
    r * r.abs() / 4.0
}
fn green_2(r: f64) -> f64 {
    r.abs() / 2.0
}

impl BeamSpline {
    /// Builds and factors the spline on grid stations `stations` (positions along the axis).
    ///
    /// ```
    /// use asefin_aero::beam_spline::{BeamAttachment, BeamSpline};
    /// // Two grids, rigidly attached: between them the cubic Hermite interpolant.
    /// let spline = BeamSpline::new(&[0.0, 2.0], BeamAttachment::default()).unwrap();
    /// let w = spline.weights(&[1.0]);
    /// // Data w = (0, 2), slopes (1, 1): the straight line w = y, so w(1) = 1.
    /// let data = [0.0, 2.0, 1.0, 1.0, 0.0, 0.0];
    /// let w1: f64 = (0..6).map(|c| w.deflection[(0, c)] * data[c]).sum();
    /// assert!((w1 - 1.0).abs() < 1e-12);
    /// ```
    ///
    /// # Errors
    /// [`AeroError::Spline`] for no station, a non-finite or negative flexibility, a
    /// non-finite station, two stations closer than 10⁻⁹ of the extent with a rigid attachment,
    /// or fewer than two stations when the slopes are not attached.
    pub fn new(stations: &[f64], attachment: BeamAttachment) -> Result<BeamSpline> {
        let bad = |problem: String| AeroError::Spline { problem };
        let n = stations.len();
        if n == 0 {
            return Err(bad("no grid on the beam spline".into()));
        }
        if let Some(y) = stations.iter().find(|y| !y.is_finite()) {
            return Err(bad(format!("grid station {y} is not finite")));
        }
        let flexibilities = [
            ("DZ", Some(attachment.deflection)),
            ("DTHX", attachment.slope),
            ("DTHY", attachment.twist),
            ("DTOR", Some(attachment.torsion_ratio)),
        ];
        for (name, f) in flexibilities {
            if let Some(f) = f
                && !(f.is_finite() && f >= 0.0)
            {
                return Err(bad(format!("{name} = {f}: expected a finite value >= 0")));
            }
        }
        if attachment.twist.is_some() && attachment.torsion_ratio == 0.0 {
            return Err(bad(
                "DTOR = 0 with the twist attached: expected DTOR > 0".into()
            ));
        }
        if attachment.slope.is_none() && n < 2 {
            return Err(bad(
                "one grid and no slope attachment (DTHX blank): the deflection is undetermined"
                    .into(),
            ));
        }
        let extent = stations.iter().fold(0.0f64, |m, y| m.max(y.abs())).max(1.0);
        let mut sorted = stations.to_vec();
        sorted.sort_by(f64::total_cmp);
        if attachment.deflection == 0.0
            && let Some(w) = sorted.windows(2).find(|w| w[1] - w[0] <= 1e-9 * extent)
        {
            return Err(bad(format!(
                "two grids at station {} along the spline axis: give one, or DZ > 0",
                w[0]
            )));
        }
        let center = stations.iter().sum::<f64>() / n as f64;
        let spread = stations
            .iter()
            .fold(0.0f64, |m, y| m.max((y - center).abs()));
        let scale = if spread > 0.0 { spread } else { 1.0 };
        let scaled: Vec<f64> = stations.iter().map(|y| (y - center) / scale).collect();
        let attachment = BeamAttachment {
            deflection: attachment.deflection / scale.powi(3),
            slope: attachment.slope.map(|f| f / scale),
            twist: attachment
                .twist
                .map(|f| f / (scale * attachment.torsion_ratio)),
            torsion_ratio: 1.0,
        };
        let bending = Lu::factor(bending_system(&scaled, &attachment).as_ref(), "beam spline")
            .map_err(|e| bad(format!("the bending system of the beam spline: {e}")))?;
        let torsion = match attachment.twist {
            Some(dthy) => Some(
                Lu::factor(torsion_system(&scaled, dthy, 1.0).as_ref(), "beam spline")
                    .map_err(|e| bad(format!("the torsion system of the beam spline: {e}")))?,
            ),
            None => None,
        };
        Ok(BeamSpline {
            stations: scaled,
            center,
            scale,
            attachment,
            bending,
            torsion,
        })
    }

    /// Number of grid stations.
    pub fn station_count(&self) -> usize {
        self.stations.len()
    }

    /// The interpolation weights at `points` along the axis (module docs).
    pub fn weights(&self, points: &[f64]) -> BeamWeights {
        let n = self.stations.len();
        let m = points.len();
        let l = self.scale;
        let points: Vec<f64> = points.iter().map(|y| (y - self.center) / l).collect();
        let slopes = self.attachment.slope.is_some();
        let size = 2 + n + if slopes { n } else { 0 };
        // Columns: the evaluation rows of w and dw/dy at each point (S symmetric: S⁻¹ Eᵀ).
        let rhs = Mat::from_fn(size, 2 * m, |i, c| {
            let (y, derivative) = (points[c % m], c >= m);
            match i {
                0 => f64::from(u8::from(!derivative)),
                1 => {
                    if derivative {
                        1.0
                    } else {
                        y
                    }
                }
                _ if i < 2 + n => {
                    let r = y - self.stations[i - 2];
                    if derivative { green_1(r) } else { green(r) }
                }
                _ => {
                    let r = y - self.stations[i - 2 - n];
                    if derivative { -green_2(r) } else { -green_1(r) }
                }
            }
        });
        let z = self.bending.solve(rhs.as_ref());
        // Data rows of the bending system: w_g at rows 2…2+n, θx_g at 2+n…2+2n (a slope's
        // weight times L: the scaled slope is L θx); d/dy = (1/L) d/dη.
        let bending_weight = |point_col: usize, data: usize| -> f64 {
            if data < n {
                z[(2 + data, point_col)]
            } else if data < 2 * n && slopes {
                l * z[(2 + n + (data - n), point_col)]
            } else {
                0.0
            }
        };
        let deflection = Mat::from_fn(m, 3 * n, &bending_weight);
        let deflection_slope = Mat::from_fn(m, 3 * n, |p, d| bending_weight(m + p, d) / l);
        let (twist, twist_rate) = match &self.torsion {
            Some(lu) => {
                let half = self.attachment.torsion_ratio / 2.0;
                let rhs = Mat::from_fn(1 + n, 2 * m, |i, c| {
                    let (y, derivative) = (points[c % m], c >= m);
                    match (i, derivative) {
                        (0, false) => 1.0,
                        (0, true) => 0.0,
                        (_, false) => -half * (y - self.stations[i - 1]).abs(),
                        (_, true) => -half * (y - self.stations[i - 1]).signum(),
                    }
                });
                let t = lu.solve(rhs.as_ref());
                let at = |col: usize, d: usize| {
                    if d >= 2 * n {
                        t[(1 + d - 2 * n, col)]
                    } else {
                        0.0
                    }
                };
                (
                    Mat::from_fn(m, 3 * n, &at),
                    Mat::from_fn(m, 3 * n, |p, d| at(m + p, d) / l),
                )
            }
            None => (Mat::zeros(m, 3 * n), Mat::zeros(m, 3 * n)),
        };
        BeamWeights {
            deflection,
            deflection_slope,
            twist,
            twist_rate,
        }
    }
}

/// The symmetric bending system over [a₀, a₁, P₁…P_n, m₁…m_n] (the couples only when the
/// slopes are attached): rows w(y_i) + DZ P_i, w′(y_i) + DTHX m_i, Σ P, Σ (P y + m).
fn bending_system(stations: &[f64], attachment: &BeamAttachment) -> Mat<f64> {
    let n = stations.len();
    let slopes = attachment.slope;
    let size = 2 + n + if slopes.is_some() { n } else { 0 };
    // Index layout: 0 = a₀ (row: Σ P = 0), 1 = a₁ (row: Σ (P y + m) = 0), then P, then m.
    Mat::from_fn(size, size, |i, j| {
        let kind = |k: usize| -> (u8, usize) {
            match k {
                0 | 1 => (k as u8, 0),
                _ if k < 2 + n => (2, k - 2),
                _ => (3, k - 2 - n),
            }
        };
        let ((ki, a), (kj, b)) = (kind(i), kind(j));
        let (ya, yb) = (stations[a], stations[b]);
        match (ki, kj) {
            (0, 2) | (2, 0) => 1.0,
            (1, 2) => yb,
            (2, 1) => ya,
            (1, 3) | (3, 1) => 1.0,
            (2, 2) => green(ya - yb) + if a == b { attachment.deflection } else { 0.0 },
            (2, 3) => -green_1(ya - yb),
            (3, 2) => green_1(ya - yb),
            (3, 3) => -green_2(ya - yb) + if a == b { slopes.unwrap_or(0.0) } else { 0.0 },
            _ => 0.0,
        }
    })
}

/// The symmetric torsion system over [c₀, T₁…T_n]: rows θ(y_i) + DTHY T_i and Σ T = 0.
fn torsion_system(stations: &[f64], dthy: f64, torsion_ratio: f64) -> Mat<f64> {
    let n = stations.len();
    Mat::from_fn(1 + n, 1 + n, |i, j| match (i, j) {
        (0, 0) => 0.0,
        (0, _) | (_, 0) => 1.0,
        _ => {
            let (a, b) = (i - 1, j - 1);
            -torsion_ratio / 2.0 * (stations[a] - stations[b]).abs()
                + if a == b { dthy } else { 0.0 }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn apply(w: &Mat<f64>, row: usize, data: &[f64]) -> f64 {
        (0..data.len()).map(|c| w[(row, c)] * data[c]).sum()
    }

    fn hermite(y0: f64, y1: f64, w0: f64, w1: f64, s0: f64, s1: f64, y: f64) -> f64 {
        let h = y1 - y0;
        let t = (y - y0) / h;
        let (t2, t3) = (t * t, t * t * t);
        (2.0 * t3 - 3.0 * t2 + 1.0) * w0
            + (t3 - 2.0 * t2 + t) * h * s0
            + (-2.0 * t3 + 3.0 * t2) * w1
            + (t3 - t2) * h * s1
    }

    /// Rigid attachment: the cubic Hermite interpolant between grids (a closed form), the
    /// straight extension beyond them, the piecewise-linear twist, constant beyond.
    #[test]
    fn rigid_attachment_is_hermite_between_grids_and_straight_beyond() {
        let y = [0.0, 1.0, 2.5, 4.0];
        let w = [0.1, -0.3, 0.7, 0.2];
        let s = [0.5, -1.0, 0.25, 2.0];
        let t = [0.01, 0.03, -0.02, 0.05];
        let data: Vec<f64> = w.iter().chain(&s).chain(&t).copied().collect();
        let spline = BeamSpline::new(&y, BeamAttachment::default()).unwrap();
        let points = [0.3, 1.7, 3.1, 4.0, 5.5, -1.0];
        let weights = spline.weights(&points);
        for (p, &x) in points.iter().enumerate() {
            let got = apply(&weights.deflection, p, &data);
            let want = match x {
                x if x < 0.0 => w[0] + s[0] * x,
                x if x > 4.0 => w[3] + s[3] * (x - 4.0),
                _ => {
                    let i = y.windows(2).position(|q| x <= q[1]).unwrap();
                    hermite(y[i], y[i + 1], w[i], w[i + 1], s[i], s[i + 1], x)
                }
            };
            assert!((got - want).abs() < 1e-10, "w({x}) = {got}, Hermite {want}");
            let twist = apply(&weights.twist, p, &data);
            let want_twist = match x {
                x if x <= 0.0 => t[0],
                x if x >= 4.0 => t[3],
                _ => {
                    let i = y.windows(2).position(|q| x <= q[1]).unwrap();
                    t[i] + (t[i + 1] - t[i]) * (x - y[i]) / (y[i + 1] - y[i])
                }
            };
            assert!(
                (twist - want_twist).abs() < 1e-12,
                "θ({x}) = {twist}, linear {want_twist}"
            );
        }
        // The slope at a grid is the grid's slope.
        let at = spline.weights(&[2.5]);
        assert!((apply(&at.deflection_slope, 0, &data) - s[2]).abs() < 1e-10);
    }

    /// Slopes not attached: the natural cubic spline through the values (straight beyond the
    /// ends), which reproduces a straight line exactly and has zero curvature at the ends.
    #[test]
    fn unattached_slopes_give_the_natural_cubic_spline() {
        let y = [0.0, 1.0, 3.0];
        let attachment = BeamAttachment {
            slope: None,
            twist: None,
            ..BeamAttachment::default()
        };
        let spline = BeamSpline::new(&y, attachment).unwrap();
        // A straight line is reproduced.
        let line: Vec<f64> = y.iter().map(|v| 2.0 - 0.5 * v).chain([0.0; 6]).collect();
        let weights = spline.weights(&[0.5, 2.0, 4.0]);
        for (p, x) in [0.5, 2.0, 4.0].iter().enumerate() {
            assert!((apply(&weights.deflection, p, &line) - (2.0 - 0.5 * x)).abs() < 1e-12);
        }
        // Natural spline through (0,0), (1,1), (3,0): M1 from 2(h0+h1) M1 = 6 (Δ1/h1 − Δ0/h0).
        let data = [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let m1 = 6.0 * ((0.0 - 1.0) / 2.0 - 1.0) / (2.0 * 3.0);
        // On [0, 1]: w = y + m1 (y³ − y)/6 (zero curvature at 0).
        let got = apply(&spline.weights(&[0.5]).deflection, 0, &data);
        let want = 0.5 + m1 * (0.125 - 0.5) / 6.0;
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        // No twist without its attachment.
        assert!(spline.weights(&[0.5]).twist.norm_l2() == 0.0);
    }

    /// A flexible attachment (DZ > 0) smooths: a single bumped grid among straight ones
    /// is followed less closely as DZ grows; DZ = 0 passes through it.
    #[test]
    fn flexible_attachment_smooths_towards_a_straight_line() {
        let y = [0.0, 1.0, 2.0, 3.0, 4.0];
        let mut data = vec![0.0; 15];
        data[2] = 1.0;
        let at_bump = |dz: f64| {
            let a = BeamAttachment {
                deflection: dz,
                slope: None,
                twist: None,
                torsion_ratio: 1.0,
            };
            let s = BeamSpline::new(&y, a).unwrap();
            apply(&s.weights(&[2.0]).deflection, 0, &data)
        };
        assert!((at_bump(0.0) - 1.0).abs() < 1e-12);
        let (a, b) = (at_bump(0.1), at_bump(10.0));
        assert!(
            a < 1.0 && b < a && b > 0.0,
            "w(2): DZ 0.1 → {a}, DZ 10 → {b}"
        );
    }

    /// The same spline drawn c times larger (stations c y, DZ c³, DTHX c, DTHY c) interpolates
    /// the same deflection and twist at c y, its slope weights c times larger: what the
    /// internal scaling to η = (y − c₀)/L must leave unchanged.
    #[test]
    fn a_spline_scaled_in_length_interpolates_the_same() {
        let y = [0.0, 0.7, 1.5, 2.6];
        let flexible = BeamAttachment {
            deflection: 0.02,
            slope: Some(0.3),
            twist: Some(0.1),
            torsion_ratio: 2.5,
        };
        let c = 7.0_f64;
        let scaled = BeamAttachment {
            deflection: 0.02 * c.powi(3),
            slope: Some(0.3 * c),
            twist: Some(0.1 * c),
            torsion_ratio: 2.5,
        };
        let a = BeamSpline::new(&y, flexible).unwrap();
        let yc: Vec<f64> = y.iter().map(|v| v * c).collect();
        let b = BeamSpline::new(&yc, scaled).unwrap();
        let points = [0.2, 1.1, 3.0];
        let pc: Vec<f64> = points.iter().map(|v| v * c).collect();
        let (wa, wb) = (a.weights(&points), b.weights(&pc));
        for p in 0..points.len() {
            for d in 0..12 {
                let slope_datum = (4..8).contains(&d);
                let want = wa.deflection[(p, d)] * if slope_datum { c } else { 1.0 };
                assert!(
                    (wb.deflection[(p, d)] - want).abs() < 1e-9,
                    "w weight ({p}, {d})"
                );
                assert!(
                    (wb.twist[(p, d)] - wa.twist[(p, d)]).abs() < 1e-12,
                    "θ weight ({p}, {d})"
                );
            }
        }
    }

    /// Two stations L apart twisted θ₁, θ₂ through springs of flexibility DTHY on a torsion
    /// bar of flexibility DTOR (GJ = 1/DTOR): the torque T = (θ₁ − θ₂)/(2 DTHY + DTOR L) and
    /// θ(y₁) = θ₁ − DTHY T, linear between (a closed form).
    #[test]
    fn a_flexible_torsion_attachment_is_two_springs_and_a_bar() {
        let (l, dthy, dtor) = (2.0, 0.3, 1.7);
        let attachment = BeamAttachment {
            twist: Some(dthy),
            torsion_ratio: dtor,
            ..BeamAttachment::default()
        };
        let s = BeamSpline::new(&[0.0, l], attachment).unwrap();
        let (t1, t2) = (0.05, -0.02);
        let data = [0.0, 0.0, 0.0, 0.0, t1, t2];
        let torque = (t1 - t2) / (2.0 * dthy + dtor * l);
        let at = s.weights(&[0.0, 0.5 * l]);
        let end = apply(&at.twist, 0, &data);
        let mid = apply(&at.twist, 1, &data);
        assert!((end - (t1 - dthy * torque)).abs() < 1e-12, "{end}");
        assert!((mid - 0.5 * (t1 + t2)).abs() < 1e-12, "{mid}");
    }

    #[test]
    fn bad_splines_are_refused() {
        let rigid = BeamAttachment::default();
        assert!(BeamSpline::new(&[], rigid).is_err());
        assert!(BeamSpline::new(&[0.0, 0.0], rigid).is_err());
        assert!(BeamSpline::new(&[f64::NAN], rigid).is_err());
        let negative = BeamAttachment {
            deflection: -1.0,
            ..rigid
        };
        assert!(BeamSpline::new(&[0.0, 1.0], negative).is_err());
        let unattached = BeamAttachment {
            slope: None,
            ..rigid
        };
        assert!(BeamSpline::new(&[0.0], unattached).is_err());
    }
}

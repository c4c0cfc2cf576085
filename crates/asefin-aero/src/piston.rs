//! Supersonic piston theory (Lighthill 1953; Ashley & Zartarian 1956): the local pressure on
//! each surface of a thin section follows from the normal velocity of that surface alone, as
//! under a piston in a one-dimensional tube. Valid for M ≳ 1.2 (the default lower limit
//! [`DEFAULT_MIN_MACH`]) and reduced frequencies k·M² ≫ 1 or quasi-steady motion; asefin
//! refuses Mach numbers below the limit (the transonic gap between the doublet lattice and
//! piston theory is not bridged).
//!
//! ## Equations
//! A surface z_s = w(x, y, t) ± h(x, y) (w the fin's displacement along +z, h = t/2 the
//! half-thickness of a symmetric section, ∂h/∂x its chordwise slope) moving with the normal
//! velocity v = ∂z_s/∂t + U ∂z_s/∂x sees, to third order (Ashley & Zartarian, eq. 3),
//!
//! p − p∞ = ρ∞ a∞² [M s + (γ+1)/4 · M² s² + (γ+1)/12 · M³ s³],  s = v/U.
//!
//! Linearized in the motion, ε = (1/U) ∂w/∂t + ∂w/∂x, about the steady slopes ±∂h/∂x of the two
//! surfaces, the upward pressure jump Δp = p_lower − p_upper is
//!
//! Δp = −(4q/μ) · g(x, y) · ε,   g = 1 + c₂ · M ∂h/∂x + c₃ · M² (∂h/∂x)²,
//!
//! with c₂ = (γ+1)/2 for order ≥ 2 (else 0) and c₃ = (γ+1)/4 for order 3 (else 0),
//! q = ρ∞U²/2 and μ = M (`classical`, the expansion above) or √(M² − 1) (`ackeret`, the
//! steady supersonic lift slope of linear theory in place of its large-Mach limit; the
//! thickness terms are kept as they are). A flat plate in steady pitch θ (ε = −θ) gets the
//! lift 4qθ/μ per unit area. On a double wedge of thickness ratio τ (∂h/∂x = ±τ on the fore and
//! aft halves) the second-order term moves the centre of pressure forward by (γ+1)Mτ/8 of
//! the chord and the third-order term raises the lift by (γ+1)M²τ²/4.
//!
//! ## Generalized forces
//! With time dependence e^{iωt} and k = ωb/U, ε_j = ∂φ_j/∂x + i (k/b) φ_j for mode j, and the
//! table's definition Q_ij = ∫ φ_i ΔCp_j dA ([`crate::table`], ΔCp = Δp/q):
//!
//! Q(k) = A₀ + i k A₁,  A₀,ij = −(4/μ) ∫ g φ_i ∂φ_j/∂x dA,  A₁,ij = −(4/(μ b)) ∫ g φ_i φ_j dA,
//!
//! exactly linear in ik, so a Roger fit needs no lag terms. The integrals are 2 × 2-point
//! Gauss sums on the panels of an [`IntegrationGrid`], with φ and ∂φ/∂x evaluated on the
//! structure's own interpolation (no spline).
//!
//! ## References
//! - Lighthill, M. J. (1953): Oscillating airfoils at high Mach number. J. Aeronaut. Sci.
//!   20(6), 402–406.
//! - Ashley, H., Zartarian, G. (1956): Piston theory — a new aerodynamic tool for the
//!   aeroelastician. J. Aeronaut. Sci. 23(12), 1109–1118.

use crate::dlm::aic::{check_frequency, check_semichord};
use crate::error::{AeroError, Result};
use crate::geometry::LiftingSurface;
use crate::table::GafTable;
use asefin_core::{Mat, MatRef, c64};
use serde::{Deserialize, Serialize};

/// Below this Mach number piston theory is flagged as inaccurate [-]: classical piston theory's
/// typical-section flutter speed is 5.7 % above linear supersonic theory at M = 2 and 65 % at
/// M = 1.3 (docs/validation.md).
pub const ACCURATE_MACH: f64 = 2.0;

/// Default lower Mach limit of piston theory [-].
pub const DEFAULT_MIN_MACH: f64 = 1.2;

/// Ratio of specific heats of air, γ [-].
pub const AIR_RATIO_OF_SPECIFIC_HEATS: f64 = 1.4;

/// The Mach factor μ of the leading term 4q/μ (`[aero] mach_factor`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MachFactor {
    /// μ = M, the piston-theory expansion itself (its high-frequency limit).
    Classical,
    /// μ = √(M² − 1), Ackeret's supersonic lift slope: the steady term exact in linear 2-D
    /// theory. The default: closer to linear supersonic theory at every Mach number of the
    /// typical-section comparison of docs/validation.md (M 1.3 to 5).
    #[default]
    Ackeret,
}

impl MachFactor {
    /// The model file's name (`"ackeret"`, `"classical"`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Classical => "classical",
            Self::Ackeret => "ackeret",
        }
    }
}

/// Piston theory of a given order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PistonTheory {
    /// Order 1, 2 or 3 of the expansion (`[aero] order`).
    pub order: u8,
    /// μ = M or √(M² − 1) (`[aero] mach_factor`).
    pub mach_factor: MachFactor,
    /// Ratio of specific heats γ [-].
    pub ratio_of_specific_heats: f64,
    /// Lowest Mach number accepted [-] (> 1; default [`DEFAULT_MIN_MACH`]).
    pub min_mach: f64,
}

impl Default for PistonTheory {
    fn default() -> Self {
        Self {
            order: 1,
            mach_factor: MachFactor::Ackeret,
            ratio_of_specific_heats: AIR_RATIO_OF_SPECIFIC_HEATS,
            min_mach: DEFAULT_MIN_MACH,
        }
    }
}

/// Integration points of a planform: 2 × 2 Gauss points on each panel of a trapezoidal
/// surface, with their area weights.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegrationGrid {
    /// Points [x, y] \[m\].
    pub points: Vec<[f64; 2]>,
    /// Area weights \[m²\] (their sum is the planform area).
    pub weights: Vec<f64>,
}

impl IntegrationGrid {
    /// The grid of `surface` (flat, in the z = 0 plane): its chordwise × spanwise divisions are
    /// the panels, each integrated by 2 × 2 Gauss points of the exact bilinear map of the
    /// trapezoid.
    ///
    /// # Errors
    /// [`AeroError::InvalidSurface`] for a surface with dihedral (piston theory here is for
    /// planar fins), zero divisions or non-positive chords and span.
    ///
    /// ```
    /// use asefin_aero::{LiftingSurface, piston::IntegrationGrid};
    /// let s = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 0.5, 0.0, 4, 5);
    /// let grid = IntegrationGrid::on_surface(&s)?;
    /// assert_eq!(grid.points.len(), 4 * 5 * 4);
    /// assert!((grid.weights.iter().sum::<f64>() - 0.0225).abs() < 1e-15);
    /// # Ok::<(), asefin_aero::AeroError>(())
    /// ```
    pub fn on_surface(surface: &LiftingSurface) -> Result<Self> {
        let bad = |problem: String| AeroError::InvalidSurface {
            surface: 0,
            problem,
        };
        let (r, t) = (surface.root_leading_edge, surface.tip_leading_edge);
        let span = t[1] - r[1];
        if r[2] != 0.0 || t[2] != 0.0 {
            return Err(bad("piston theory needs a planar surface in z = 0".into()));
        }
        if !(span > 0.0 && surface.root_chord > 0.0 && surface.tip_chord > 0.0) {
            return Err(bad(format!(
                "span {span} m, chords {} and {} m: expected all > 0",
                surface.root_chord, surface.tip_chord
            )));
        }
        let cf = surface.chordwise.fractions(0, "chordwise")?;
        let sf = surface.spanwise.fractions(0, "spanwise")?;
        // x(u, v) = x_le(v) + u c(v), y(v) = y_r + v·span: u chord fraction, v span fraction.
        let at = |u: f64, v: f64| {
            let c = surface.root_chord + v * (surface.tip_chord - surface.root_chord);
            [r[0] + v * (t[0] - r[0]) + u * c, r[1] + v * span]
        };
        let g = 0.5 / 3f64.sqrt();
        let mut points = Vec::with_capacity(4 * (cf.len() - 1) * (sf.len() - 1));
        let mut weights = Vec::with_capacity(points.capacity());
        for v in sf.windows(2) {
            for u in cf.windows(2) {
                let (du, dv) = (u[1] - u[0], v[1] - v[0]);
                for (a, b) in [(-g, -g), (g, -g), (g, g), (-g, g)] {
                    let (uu, vv) = (0.5 * (u[0] + u[1]) + a * du, 0.5 * (v[0] + v[1]) + b * dv);
                    let c = surface.root_chord + vv * (surface.tip_chord - surface.root_chord);
                    // |∂(x, y)/∂(u, v)| = c(v)·span; a quarter of the panel's parameter area.
                    points.push(at(uu, vv));
                    weights.push(0.25 * du * dv * c * span);
                }
            }
        }
        Ok(Self { points, weights })
    }
}

impl PistonTheory {
    /// Checks the order (1–3), γ > 1 and the Mach limit (> 1).
    ///
    /// # Errors
    /// [`AeroError::InvalidPistonTheory`] naming the setting.
    pub fn check(&self) -> Result<()> {
        let bad = |setting: &'static str, value: String, expected: &'static str| {
            Err(AeroError::InvalidPistonTheory {
                setting,
                value,
                expected,
            })
        };
        if !(1..=3).contains(&self.order) {
            return bad("order", self.order.to_string(), "1, 2 or 3");
        }
        if !(self.ratio_of_specific_heats.is_finite() && self.ratio_of_specific_heats > 1.0) {
            return bad(
                "ratio of specific heats",
                self.ratio_of_specific_heats.to_string(),
                "a finite value > 1",
            );
        }
        if !(self.min_mach.is_finite() && self.min_mach > 1.0) {
            return bad(
                "lowest Mach number",
                self.min_mach.to_string(),
                "a finite Mach number > 1 (piston theory is a supersonic theory)",
            );
        }
        Ok(())
    }

    /// `Ok` for a Mach number at or above [`PistonTheory::min_mach`].
    ///
    /// # Errors
    /// [`AeroError::TransonicGap`] for 1 ≤ M < min_mach, [`AeroError::MachOutOfRange`]-like
    /// [`AeroError::PistonTheoryMach`] for a subsonic or non-finite Mach number.
    pub fn check_mach(&self, mach: f64) -> Result<()> {
        if mach.is_finite() && mach >= self.min_mach {
            Ok(())
        } else if (1.0..self.min_mach).contains(&mach) {
            Err(AeroError::TransonicGap {
                mach,
                min_mach: self.min_mach,
            })
        } else {
            Err(AeroError::PistonTheoryMach {
                mach,
                min_mach: self.min_mach,
            })
        }
    }

    /// μ of the leading factor 4q/μ at Mach `mach` [-].
    pub fn mach_factor_at(&self, mach: f64) -> f64 {
        match self.mach_factor {
            MachFactor::Classical => mach,
            MachFactor::Ackeret => (mach * mach - 1.0).sqrt(),
        }
    }

    /// The thickness factor g = 1 + c₂ M h' + c₃ M² h'² at Mach `mach` and surface slope
    /// h' = ∂h/∂x [-] (module docs).
    pub fn thickness_factor(&self, mach: f64, surface_slope: f64) -> f64 {
        let gp1 = self.ratio_of_specific_heats + 1.0;
        let c2 = if self.order >= 2 { 0.5 * gp1 } else { 0.0 };
        let c3 = if self.order >= 3 { 0.25 * gp1 } else { 0.0 };
        let m = mach * surface_slope;
        1.0 + c2 * m + c3 * m * m
    }

    /// The GAF table Q(M, k) = A₀ + ik A₁ (module docs) of the modes `w`, `dw_dx`
    /// (points × modes, at the points of `grid`) with the section's half-thickness slope
    /// `surface_slope` ∂h/∂x [-] at each point (empty: a flat plate), at Mach `mach`,
    /// reference semichord `reference_semichord` \[m\] and `reduced_frequencies`.
    ///
    /// # Errors
    /// [`PistonTheory::check`], [`PistonTheory::check_mach`], invalid k or b,
    /// [`AeroError::DimensionMismatch`] for shapes or slopes of the wrong size, and
    /// [`AeroError::InvalidPistonTheory`] (orders 2 and 3) where |M ∂h/∂x| ≥ 1 or the thickness
    /// factor is not positive: outside the expansion's validity.
    ///
    /// ```
    /// use asefin_aero::{LiftingSurface, piston::{IntegrationGrid, PistonTheory}};
    /// use asefin_core::Mat;
    /// // A 1 m × 1 m flat plate pitching nose-up about its leading edge: w = −x, ∂w/∂x = −1.
    /// let grid = IntegrationGrid::on_surface(&LiftingSurface::trapezoid(1.0, 1.0, 1.0, 0.0, 0.0, 2, 1))?;
    /// let w = Mat::from_fn(grid.points.len(), 1, |p, _| -grid.points[p][0]);
    /// let slope = Mat::from_fn(grid.points.len(), 1, |_, _| -1.0);
    /// let q = PistonTheory::default().compute_gaf(&grid, w.as_ref(), slope.as_ref(), &[],
    ///     &["pitch".to_string()], 2.0, 0.5, &[0.0])?;
    /// // Q = ∫ φ ΔCp dA = ∫ (−x)(4/β) dA = −(4/√3)·(1/2) with Ackeret's factor β = √(M² − 1),
    /// // the default: a nose-down (restoring) moment.
    /// assert!((q.matrices[0][(0, 0)].re + 2.0 / 3f64.sqrt()).abs() < 1e-12);
    /// # Ok::<(), asefin_aero::AeroError>(())
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn compute_gaf(
        &self,
        grid: &IntegrationGrid,
        w: MatRef<'_, f64>,
        dw_dx: MatRef<'_, f64>,
        surface_slope: &[f64],
        mode_names: &[String],
        mach: f64,
        reference_semichord: f64,
        reduced_frequencies: &[f64],
    ) -> Result<GafTable> {
        self.check()?;
        self.check_mach(mach)?;
        check_semichord(reference_semichord)?;
        if reduced_frequencies.is_empty() {
            return Err(AeroError::EmptyFrequencyList);
        }
        for &k in reduced_frequencies {
            check_frequency(k)?;
        }
        let n = grid.points.len();
        let m = w.ncols();
        let mismatch = |what: &str, expected: String, found: String| {
            Err(AeroError::DimensionMismatch {
                what: what.into(),
                expected,
                found,
            })
        };
        if w.nrows() != n || dw_dx.nrows() != n || dw_dx.ncols() != m {
            return mismatch(
                "piston-theory mode shapes (w, dw/dx)",
                format!("{n}x{m} each"),
                format!(
                    "{}x{} and {}x{}",
                    w.nrows(),
                    w.ncols(),
                    dw_dx.nrows(),
                    dw_dx.ncols()
                ),
            );
        }
        if !surface_slope.is_empty() && surface_slope.len() != n {
            return mismatch(
                "piston-theory surface slopes",
                format!("{n} (one per integration point) or none"),
                surface_slope.len().to_string(),
            );
        }
        if mode_names.len() != m {
            return mismatch("mode names", m.to_string(), mode_names.len().to_string());
        }
        let scale = -4.0 / self.mach_factor_at(mach);
        // The thickness expansion holds for |M ∂h/∂x| < 1 with g > 0 (orders 2 and 3; order 1
        // does not use the slopes).
        let outside = |h: &f64| !((mach * h).abs() < 1.0 && self.thickness_factor(mach, *h) > 0.0);
        if let Some((p, &slope)) = surface_slope
            .iter()
            .enumerate()
            .find(|(_, h)| self.order >= 2 && outside(h))
        {
            return Err(AeroError::InvalidPistonTheory {
                setting: "thickness slope",
                value: format!(
                    "M·∂h/∂x = {:.3} at ({:.4}, {:.4}) m",
                    mach * slope,
                    grid.points[p][0],
                    grid.points[p][1]
                ),
                expected: "|M·∂h/∂x| < 1 with a positive thickness factor at every integration point (thinner section, lower Mach or order 1; round-nosed profiles have unbounded slopes at the leading edge: use fewer chordwise panels or a wedge profile)",
            });
        }
        // Weighted points: W_p g_p (4/μ folded in at the end).
        let weight: Vec<f64> = (0..n)
            .map(|p| {
                let slope = surface_slope.get(p).copied().unwrap_or(0.0);
                grid.weights[p] * self.thickness_factor(mach, slope)
            })
            .collect();
        let a0 = Mat::from_fn(m, m, |i, j| {
            scale
                * (0..n)
                    .map(|p| weight[p] * w[(p, i)] * dw_dx[(p, j)])
                    .sum::<f64>()
        });
        let a1 = Mat::from_fn(m, m, |i, j| {
            scale / reference_semichord
                * (0..n)
                    .map(|p| weight[p] * w[(p, i)] * w[(p, j)])
                    .sum::<f64>()
        });
        let matrices = reduced_frequencies
            .iter()
            .map(|&k| Mat::from_fn(m, m, |i, j| c64::new(a0[(i, j)], k * a1[(i, j)])))
            .collect();
        GafTable::new(
            mach,
            reference_semichord,
            reduced_frequencies.to_vec(),
            mode_names.to_vec(),
            matrices,
        )
    }

    /// Rigid plunge (h = b_ref) and nose-up pitch (about x = `hinge_x` \[m\]) lift and
    /// hinge-moment coefficients on `grid`, with the section's surface slopes
    /// `surface_slope` (as [`PistonTheory::compute_gaf`]); the same definitions as the doublet
    /// lattice's [`crate::dlm::rigid_coefficients`] (`asefin aero`).
    ///
    /// # Errors
    /// As [`PistonTheory::compute_gaf`].
    pub fn rigid_coefficients(
        &self,
        grid: &IntegrationGrid,
        surface_slope: &[f64],
        mach: f64,
        reference_semichord: f64,
        hinge_x: f64,
        reduced_frequencies: &[f64],
    ) -> Result<crate::dlm::RigidCoefficientTable> {
        let n = grid.points.len();
        let b = reference_semichord;
        let w = Mat::from_fn(n, 2, |p, j| {
            if j == 0 {
                b
            } else {
                -(grid.points[p][0] - hinge_x)
            }
        });
        let slope = Mat::from_fn(n, 2, |_, j| if j == 0 { 0.0 } else { -1.0 });
        let names = ["plunge".to_string(), "pitch".to_string()];
        let table = self.compute_gaf(
            grid,
            w.as_ref(),
            slope.as_ref(),
            surface_slope,
            &names,
            mach,
            b,
            reduced_frequencies,
        )?;
        let area = grid.weights.iter().sum();
        Ok(crate::dlm::RigidCoefficientTable::from_plunge_pitch_table(
            table, area,
        ))
    }

    /// Estimated memory and work of a table of `point_count` integration points, `mode_count`
    /// modes and `k_count` reduced frequencies (two m × m sums over the points, then one
    /// matrix per k).
    pub fn gaf_cost(
        point_count: usize,
        mode_count: usize,
        k_count: usize,
    ) -> asefin_core::cost::Cost {
        let (n, m, k) = (point_count as f64, mode_count as f64, k_count as f64);
        asefin_core::cost::Cost {
            bytes: 16.0 * m * m * (k + 2.0) + 8.0 * n * (2.0 * m + 3.0),
            flops: 6.0 * n * m * m + 2.0 * k * m * m,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pitch_and_plunge(grid: &IntegrationGrid, hinge_x: f64) -> (Mat<f64>, Mat<f64>) {
        let n = grid.points.len();
        let w = Mat::from_fn(n, 2, |p, j| {
            if j == 0 {
                1.0
            } else {
                -(grid.points[p][0] - hinge_x)
            }
        });
        let s = Mat::from_fn(n, 2, |_, j| if j == 0 { 0.0 } else { -1.0 });
        (w, s)
    }

    /// The steady (k = 0) pitch/plunge table of `grid` (hinge at x = 0) at `order` and Mach
    /// `mach` with the surface slopes `slope`.
    fn steady_table(
        grid: &IntegrationGrid,
        slope: &[f64],
        order: u8,
        mach: f64,
    ) -> Result<GafTable> {
        let (w, s) = pitch_and_plunge(grid, 0.0);
        let names = ["h".to_string(), "theta".to_string()];
        PistonTheory {
            order,
            ..PistonTheory::default()
        }
        .compute_gaf(
            grid,
            w.as_ref(),
            s.as_ref(),
            slope,
            &names,
            mach,
            0.5,
            &[0.0],
        )
    }

    /// Closed-form lift and moment of a rectangle (chord c, span s) in piston theory.
    #[test]
    fn rectangle_matches_closed_form_integrals() {
        let (c, s, xh, mach, b) = (0.3, 0.4, 0.1, 2.5, 0.15);
        let surface = LiftingSurface::trapezoid(c, c, s, 0.0, 0.0, 3, 2);
        let grid = IntegrationGrid::on_surface(&surface).unwrap();
        let (w, sl) = pitch_and_plunge(&grid, xh);
        let names = ["h".to_string(), "theta".to_string()];
        let k = 0.4;
        let q = PistonTheory {
            mach_factor: MachFactor::Classical,
            ..PistonTheory::default()
        }
        .compute_gaf(&grid, w.as_ref(), sl.as_ref(), &[], &names, mach, b, &[k])
        .unwrap();
        let q = &q.matrices[0];
        let f = -4.0 / mach;
        // ∫ (x − xh) dA and ∫ (x − xh)² dA over the rectangle.
        let i1 = s * ((c - xh).powi(2) - xh * xh) / 2.0;
        let i2 = s * ((c - xh).powi(3) + xh.powi(3)) / 3.0;
        let area = c * s;
        let expected = [
            // (i, j): φ_h = 1, φ_θ = −(x − xh); A0_ij = f ∫ φ_i φ_j,x, A1_ij = f/b ∫ φ_i φ_j
            ((0, 0), c64::new(0.0, k * f / b * area)),
            ((0, 1), c64::new(-f * area, -k * f / b * i1)),
            ((1, 0), c64::new(0.0, -k * f / b * i1)),
            ((1, 1), c64::new(f * i1, k * f / b * i2)),
        ];
        for ((i, j), e) in expected {
            assert!(
                (q[(i, j)] - e).norm() < 1e-13,
                "Q[{i},{j}] = {} vs {e}",
                q[(i, j)]
            );
        }
    }

    /// Double wedge of thickness ratio τ: order 2 moves the centre of pressure forward by
    /// (γ+1)Mτ/8 of the chord, order 3 raises the lift by (γ+1)M²τ²/4 (module docs).
    #[test]
    fn double_wedge_thickness_terms() {
        let (c, tau, mach) = (1.0, 0.06, 3.0);
        let surface = LiftingSurface::trapezoid(c, c, 1.0, 0.0, 0.0, 2, 1);
        let grid = IntegrationGrid::on_surface(&surface).unwrap();
        let slope: Vec<f64> = grid
            .points
            .iter()
            .map(|p| if p[0] < 0.5 * c { tau } else { -tau })
            .collect();
        let table = |order| steady_table(&grid, &slope, order, mach).unwrap().matrices[0].clone();
        let (q1, q2, q3) = (table(1), table(2), table(3));
        // Lift of pitch: Q_h,θ; moment about the leading edge of pitch: Q_θθ = −x_cp·lift.
        let x_cp = |q: &Mat<c64>| -q[(1, 1)].re / q[(0, 1)].re;
        let gp1 = 2.4;
        assert!((x_cp(&q1) - 0.5).abs() < 1e-12);
        assert!((x_cp(&q2) - (0.5 - gp1 * mach * tau / 8.0)).abs() < 1e-12);
        assert!((q2[(0, 1)].re / q1[(0, 1)].re - 1.0).abs() < 1e-12);
        let lift_gain = q3[(0, 1)].re / q1[(0, 1)].re - 1.0;
        assert!((lift_gain - gp1 * mach * mach * tau * tau / 4.0).abs() < 1e-12);
    }

    /// A flat plate's steady lift slope is 4/μ per radian, and its centre of pressure is at
    /// mid-chord.
    #[test]
    fn rigid_coefficients_of_a_flat_plate() {
        let grid =
            IntegrationGrid::on_surface(&LiftingSurface::trapezoid(0.4, 0.4, 1.0, 0.0, 0.0, 3, 2))
                .unwrap();
        let p = PistonTheory {
            mach_factor: MachFactor::Ackeret,
            ..PistonTheory::default()
        };
        let t = p
            .rigid_coefficients(&grid, &[], 2.0, 0.2, 0.0, &[0.0])
            .unwrap();
        let c = t.points[0];
        let beta = 3f64.sqrt();
        assert!((c.cl_pitch.re - 4.0 / beta).abs() < 1e-12);
        // Moment about the leading edge: −(c/2)·C_L·S over S·2b = −C_L/2 (b = c/2).
        assert!((c.cm_pitch.re + 0.5 * c.cl_pitch.re).abs() < 1e-12);
        assert!(c.cl_plunge.norm() < 1e-12);
    }

    /// Orders 2 and 3 refuse a section too thick for the Mach number (|M h'| ≥ 1).
    #[test]
    fn thickness_beyond_the_expansion_is_refused() {
        let grid =
            IntegrationGrid::on_surface(&LiftingSurface::trapezoid(1.0, 1.0, 1.0, 0.0, 0.0, 2, 1))
                .unwrap();
        let slope = vec![0.15; grid.points.len()];
        let at = |order| steady_table(&grid, &slope, order, 8.0);
        assert!(at(1).is_ok());
        let e = at(2).unwrap_err().to_string();
        assert!(e.contains("thickness slope") && e.contains("1.200"), "{e}");
    }

    #[test]
    fn mach_limits_and_settings_are_checked() {
        let p = PistonTheory::default();
        assert!(matches!(
            p.check_mach(1.1),
            Err(AeroError::TransonicGap { .. })
        ));
        assert!(matches!(
            p.check_mach(0.8),
            Err(AeroError::PistonTheoryMach { .. })
        ));
        assert!(p.check_mach(1.2).is_ok());
        let bad = PistonTheory { order: 4, ..p };
        assert!(bad.check().unwrap_err().to_string().contains("order"));
        let low = PistonTheory { min_mach: 1.0, ..p };
        assert!(low.check().is_err());
    }
}

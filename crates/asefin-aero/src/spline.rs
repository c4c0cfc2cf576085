//! Infinite-plate (surface) spline of Harder & Desmarais (1972): structural displacements
//! w_g at grid points (x_g, y_g) → displacement at the box force and collocation points and
//! the streamwise slope ∂w/∂x at the collocation points.
//!
//! w(x, y) = a₀ + a₁x + a₂y + Σ_g F_g r_g² ln r_g²,  r_g² = (x − x_g)² + (y − y_g)²,
//! with Σ F_g = Σ x_g F_g = Σ y_g F_g = 0 and w(x_g, y_g) = w_g; hence
//! ∂w/∂x = a₁ + Σ_g 2 F_g (x − x_g)(ln r_g² + 1). Coordinates are scaled by the grid's
//! extent before solving (this leaves the interpolant unchanged: a multiple of r² in the
//! kernel is absorbed by the linear part under the three constraints).

use crate::error::{AeroError, Result};
use crate::geometry::AeroModel;
use crate::shapes::BoxShapes;
use asefin_core::linalg::Lu;
use asefin_core::{Mat, MatRef};

/// A factored infinite-plate spline on a structural grid.
#[derive(Debug)]
pub struct SurfaceSpline {
    grid: Vec<[f64; 2]>,
    center: [f64; 2],
    scale: f64,
    lu: Lu,
}

fn kernel(dx: f64, dy: f64) -> f64 {
    let r2 = dx * dx + dy * dy;
    if r2 > 0.0 { r2 * r2.ln() } else { 0.0 }
}

fn kernel_dx(dx: f64, dy: f64) -> f64 {
    let r2 = dx * dx + dy * dy;
    if r2 > 0.0 {
        2.0 * dx * (r2.ln() + 1.0)
    } else {
        0.0
    }
}

impl SurfaceSpline {
    /// Builds and factors the spline system on grid points (x, y) \[m\].
    ///
    /// # Errors
    /// [`AeroError::Spline`] for fewer than 3 points, non-finite or coincident points, or points
    /// on one line (the linear part is then undetermined).
    pub fn new(grid: &[[f64; 2]]) -> Result<SurfaceSpline> {
        let n = grid.len();
        if n < 3 {
            return Err(AeroError::Spline {
                problem: format!("{n} grid points, expected at least 3 not on one line"),
            });
        }
        if let Some(p) = grid
            .iter()
            .find(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(AeroError::Spline {
                problem: format!("grid point {p:?} is not finite"),
            });
        }
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in grid {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let center = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
        let scale = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        if scale.is_nan() || scale <= 0.0 {
            return Err(AeroError::Spline {
                problem: "all grid points coincide".into(),
            });
        }
        let g: Vec<[f64; 2]> = grid
            .iter()
            .map(|p| [(p[0] - center[0]) / scale, (p[1] - center[1]) / scale])
            .collect();
        let a = Mat::from_fn(n + 3, n + 3, |i, j| match (i < n, j < n) {
            (true, true) => kernel(g[i][0] - g[j][0], g[i][1] - g[j][1]),
            (true, false) => poly(g[i], j - n),
            (false, true) => poly(g[j], i - n),
            (false, false) => 0.0,
        });
        let lu = Lu::factor(a.as_ref(), "infinite-plate spline matrix").map_err(|e| {
            AeroError::Spline {
                problem: format!("{e} (coincident grid points, or all points on one line?)"),
            }
        })?;
        Ok(SurfaceSpline {
            grid: g,
            center,
            scale,
            lu,
        })
    }

    /// Interpolation matrices: row p of the result maps grid displacements to w at `points`
    /// (and, with `slope`, to ∂w/∂x there). Returns (value, slope) matrices npoints × ngrid.
    pub fn matrices(&self, points: &[[f64; 2]]) -> (Mat<f64>, Mat<f64>) {
        let n = self.grid.len();
        let m = points.len();
        let s = self.scale;
        let p: Vec<[f64; 2]> = points
            .iter()
            .map(|q| [(q[0] - self.center[0]) / s, (q[1] - self.center[1]) / s])
            .collect();
        // A is symmetric: G = Eᵀ A⁻¹ restricted to the grid columns, E columns = [k(p); poly(p)].
        let rhs = Mat::from_fn(n + 3, 2 * m, |i, c| {
            let (q, deriv) = (p[c % m], c >= m);
            if i < n {
                let (dx, dy) = (q[0] - self.grid[i][0], q[1] - self.grid[i][1]);
                if deriv {
                    kernel_dx(dx, dy)
                } else {
                    kernel(dx, dy)
                }
            } else if deriv {
                if i - n == 1 { 1.0 } else { 0.0 }
            } else {
                poly(q, i - n)
            }
        });
        let z = self.lu.solve(rhs.as_ref());
        let values = Mat::from_fn(m, n, |r, g| z[(g, r)]);
        // d/dx in scaled coordinates → divide by the scale.
        let slopes = Mat::from_fn(m, n, |r, g| z[(g, m + r)] / s);
        (values, slopes)
    }

    /// Mode shapes at the boxes from grid displacements `shapes_w` (ngrid × nmodes) \[m\].
    ///
    /// # Errors
    /// [`AeroError::DimensionMismatch`] when `shapes_w` does not have one row per grid point,
    /// [`AeroError::NonFiniteGeometry`] for non-finite shapes.
    pub fn box_shapes(&self, model: &AeroModel, shapes_w: MatRef<'_, f64>) -> Result<BoxShapes> {
        if shapes_w.nrows() != self.grid.len() {
            return Err(AeroError::DimensionMismatch {
                what: "mode shapes (rows = grid points)".into(),
                expected: self.grid.len().to_string(),
                found: shapes_w.nrows().to_string(),
            });
        }
        for j in 0..shapes_w.ncols() {
            for i in 0..shapes_w.nrows() {
                if !shapes_w[(i, j)].is_finite() {
                    return Err(AeroError::NonFiniteGeometry {
                        what: format!("mode shape {j} at grid point {i}"),
                        value: shapes_w[(i, j)],
                    });
                }
            }
        }
        let f: Vec<[f64; 2]> = model
            .boxes()
            .iter()
            .map(|b| [b.force_point[0], b.force_point[1]])
            .collect();
        let c: Vec<[f64; 2]> = model
            .boxes()
            .iter()
            .map(|b| [b.collocation_point[0], b.collocation_point[1]])
            .collect();
        let (gf, _) = self.matrices(&f);
        let (gc, gs) = self.matrices(&c);
        Ok(BoxShapes {
            force: &gf * shapes_w,
            collocation: &gc * shapes_w,
            slope: &gs * shapes_w,
        })
    }
}

fn poly(p: [f64; 2], k: usize) -> f64 {
    match k {
        0 => 1.0,
        1 => p[0],
        _ => p[1],
    }
}

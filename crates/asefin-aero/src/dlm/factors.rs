//! Precomputed doublet-lattice factorizations for many GAF tables on one geometry.
//!
//! The AIC matrices D(M, k) = D⁰(M) + ΔD(M, k) and their LU factors depend on the boxes, the Mach
//! number, the reference semichord and the reduced frequencies alone, not on the mode shapes.
//! A study whose samples vary only the structure or the actuator (stiffnesses, inertia, motor
//! constants) builds one [`DlmFactors`] and computes each sample's GAF table from its own mode
//! shapes with [`DlmFactors::compute_gaf`]: per k one LU solve with the sample's downwash and
//! the pressure integration, instead of the kernel assembly and the factorization. The result
//! is the same table as [`crate::dlm::compute_gaf_from_box_shapes`] (same operations in the
//! same order). Memory: one n × n complex LU per reduced frequency (16 n² bytes each).
//!
//! When the samples also share the structural grid (only stiffnesses, masses and the actuator
//! vary, not the mesh or the planform), [`DlmFactors::with_grid`] goes one step further. The
//! table is linear in the grid displacements Φ (n_g × n_modes): with the spline matrices G_f
//! (force points), G_c (collocation points), G_s (slopes at the collocation points) and the box
//! areas A,
//!
//! Q(k) = (G_f Φ)ᵀ diag(A) D(k)⁻¹ (G_s + i(k/b) G_c) Φ = Φᵀ R(k) Φ,
//!
//! where R(k) (n_g × n_g) is the GAF table of the grid points' unit displacements, computed once
//! by [`DlmFactors::compute_gaf`] on identity shapes. A sample's table is then two small
//! products per k ([`DlmFactors::compute_gaf_on_grid`]) instead of the spline and an n × n
//! back-substitution; it equals the table from the box shapes to round-off (the sums are
//! associated differently), not bit for bit. Kept only when n_g ≤ n (otherwise the
//! back-substitution is the cheaper path); memory 16 n_g² bytes per reduced frequency.

use super::aic::{oscillatory_aic_increments, steady_aic};
use super::gaf::{GROUP_BYTES, check_inputs, check_shapes, factor_aic, pressures_from_factors};
use crate::error::AeroError;
use crate::error::Result;
use crate::geometry::AeroModel;
use crate::shapes::{BoxShapes, generalized_forces};
use crate::spline::SurfaceSpline;
use crate::table::GafTable;
use asefin_core::linalg::ComplexLu;
use asefin_core::{Mat, MatRef, c64};
use rayon::prelude::*;

/// The LU factors of D(M, k) for every reduced frequency of one geometry, Mach number and
/// reference semichord.
#[derive(Debug)]
pub struct DlmFactors {
    model: AeroModel,
    mach: f64,
    reference_semichord: f64,
    reduced_frequencies: Vec<f64>,
    factors: Vec<ComplexLu>,
    grid: Option<GridTables>,
}

/// The GAF tables R(k) of the unit displacements of a structural grid's points (module docs).
#[derive(Debug)]
struct GridTables {
    /// The grid points (x, y) \[m\] the tables belong to.
    points: Vec<[f64; 2]>,
    /// R(k), n_g × n_g, one per reduced frequency.
    tables: Vec<Mat<c64>>,
}

impl DlmFactors {
    /// Assembles and factors D(M, k) of `model` at Mach `mach` [-], reference semichord
    /// `reference_semichord` \[m\] and every reduced frequency of `reduced_frequencies`.
    ///
    /// ```
    /// use asefin_aero::{AeroModel, BoxShapes, LiftingSurface, dlm};
    /// let wing = LiftingSurface::trapezoid(1.0, 1.0, 2.0, 0.0, 0.0, 4, 8);
    /// let model = AeroModel::new(vec![wing], true).unwrap();
    /// let ks = [0.0, 0.5];
    /// let factors = dlm::DlmFactors::new(&model, 0.5, 0.5, &ks).unwrap();
    /// let shapes = BoxShapes::rigid_plunge_pitch(&model, 0.5, 0.25);
    /// let names = ["plunge".to_string(), "pitch".to_string()];
    /// let reused = factors.compute_gaf(&shapes, &names).unwrap();
    /// let direct = dlm::compute_gaf_from_box_shapes(&model, &shapes, &names, 0.5, 0.5, &ks).unwrap();
    /// assert_eq!(reused, direct);
    /// ```
    ///
    /// # Errors
    /// As [`crate::dlm::compute_gaf_from_box_shapes`].
    pub fn new(
        model: &AeroModel,
        mach: f64,
        reference_semichord: f64,
        reduced_frequencies: &[f64],
    ) -> Result<Self> {
        check_inputs(mach, reference_semichord, reduced_frequencies)?;
        let steady = steady_aic(model, mach)?;
        asefin_core::use_sequential_linear_algebra();
        let n = model.box_count().max(1);
        let per_matrix = n * n * std::mem::size_of::<c64>();
        let group = (GROUP_BYTES / per_matrix).clamp(1, reduced_frequencies.len());
        let mut factors = Vec::with_capacity(reduced_frequencies.len());
        for ks in reduced_frequencies.chunks(group) {
            let increments = oscillatory_aic_increments(model, mach, ks, reference_semichord)?;
            let lus: Vec<ComplexLu> = increments
                .into_par_iter()
                .zip(ks.par_iter())
                .map(|(inc, &k)| factor_aic(&steady, inc, mach, k))
                .collect::<Result<_>>()?;
            factors.extend(lus);
        }
        Ok(Self {
            model: model.clone(),
            mach,
            reference_semichord,
            reduced_frequencies: reduced_frequencies.to_vec(),
            factors,
            grid: None,
        })
    }

    /// These factors with the GAF tables of the unit displacements of the structural grid
    /// `points` (x, y) \[m\] precomputed (module docs), so that
    /// [`DlmFactors::compute_gaf_on_grid`] serves the mode sets on that grid. A grid with more
    /// points than the model has boxes is not reduced (the factors are returned as they are).
    ///
    /// # Errors
    /// [`AeroError::Spline`] for a grid the infinite-plate spline refuses.
    pub fn with_grid(mut self, points: &[[f64; 2]]) -> Result<Self> {
        let n = points.len();
        if n > self.model.box_count() {
            return Ok(self);
        }
        let spline = SurfaceSpline::new(points)?;
        let unit = Mat::<f64>::identity(n, n);
        let shapes = spline.box_shapes(&self.model, unit.as_ref())?;
        let names: Vec<String> = (1..=n).map(|i| format!("grid point {i}")).collect();
        let tables = self.compute_gaf(&shapes, &names)?.matrices;
        self.grid = Some(GridTables {
            points: points.to_vec(),
            tables,
        });
        Ok(self)
    }

    /// Whether [`DlmFactors::with_grid`] reduced these factors to the grid `points` (exact
    /// equality of every coordinate).
    pub fn has_grid(&self, points: &[[f64; 2]]) -> bool {
        self.grid.as_ref().is_some_and(|g| g.points == points)
    }

    /// The GAF table Q(k) = Φᵀ R(k) Φ of the modes `shapes_w` (n_g × n_modes displacements
    /// along the normal at the grid points \[m per modal unit\], one name per mode in
    /// `mode_names`), or `None` when the factors were not reduced to the grid `points`
    /// ([`DlmFactors::has_grid`]). Equals [`DlmFactors::compute_gaf`] on the splined box
    /// shapes to round-off.
    ///
    /// # Errors
    /// [`AeroError::DimensionMismatch`] for shapes without one row per grid point or names of
    /// another count, [`AeroError::NonFiniteGeometry`] for non-finite shapes,
    /// [`AeroError::InvalidGafTable`] for a table that fails its checks.
    pub fn compute_gaf_on_grid(
        &self,
        points: &[[f64; 2]],
        shapes_w: MatRef<'_, f64>,
        mode_names: &[String],
    ) -> Option<Result<GafTable>> {
        let grid = self.grid.as_ref().filter(|g| g.points == points)?;
        Some(self.grid_gaf(grid, shapes_w, mode_names))
    }

    fn grid_gaf(
        &self,
        grid: &GridTables,
        shapes_w: MatRef<'_, f64>,
        mode_names: &[String],
    ) -> Result<GafTable> {
        let (n, m) = (grid.points.len(), shapes_w.ncols());
        if shapes_w.nrows() != n {
            return Err(AeroError::DimensionMismatch {
                what: "mode shapes (rows = grid points)".into(),
                expected: n.to_string(),
                found: shapes_w.nrows().to_string(),
            });
        }
        if mode_names.len() != m {
            return Err(AeroError::DimensionMismatch {
                what: "mode_names".into(),
                expected: format!("{m} names (one per mode)"),
                found: mode_names.len().to_string(),
            });
        }
        for j in 0..m {
            for i in 0..n {
                if !shapes_w[(i, j)].is_finite() {
                    return Err(AeroError::NonFiniteGeometry {
                        what: format!("mode shape {j} at grid point {i}"),
                        value: shapes_w[(i, j)],
                    });
                }
            }
        }
        let phi = Mat::from_fn(n, m, |i, j| c64::new(shapes_w[(i, j)], 0.0));
        let matrices = grid
            .tables
            .iter()
            .map(|r| phi.transpose() * (r * &phi))
            .collect();
        self.table(mode_names, matrices)
    }

    /// Whether these factors are those of `model` at `mach`, `reference_semichord` and
    /// `reduced_frequencies` (exact equality of every input).
    pub fn matches(
        &self,
        model: &AeroModel,
        mach: f64,
        reference_semichord: f64,
        reduced_frequencies: &[f64],
    ) -> bool {
        self.mach == mach
            && self.reference_semichord == reference_semichord
            && self.reduced_frequencies == reduced_frequencies
            && self.model == *model
    }

    /// The GAF table of `matrices` (one per factored reduced frequency) at this Mach number and
    /// reference semichord, checked ([`GafTable::new`]).
    fn table(&self, mode_names: &[String], matrices: Vec<Mat<c64>>) -> Result<GafTable> {
        GafTable::new(
            self.mach,
            self.reference_semichord,
            self.reduced_frequencies.clone(),
            mode_names.to_vec(),
            matrices,
        )
    }

    /// The aerodynamic model the factors belong to.
    pub fn model(&self) -> &AeroModel {
        &self.model
    }

    /// The GAF table of the modes `shapes` (at the boxes of [`DlmFactors::model`], one name per
    /// mode in `mode_names`): per reduced frequency, ΔCp = D⁻¹ w/U with the stored factors and
    /// Q = Σ φ ΔCp A; frequencies in parallel.
    ///
    /// # Errors
    /// [`crate::AeroError::DimensionMismatch`] for shapes of another model or names of another
    /// count; [`crate::AeroError::InvalidGafTable`] for a table that fails its checks.
    pub fn compute_gaf(&self, shapes: &BoxShapes, mode_names: &[String]) -> Result<GafTable> {
        check_shapes(&self.model, shapes, mode_names)?;
        let matrices: Vec<Mat<c64>> = self
            .factors
            .par_iter()
            .zip(self.reduced_frequencies.par_iter())
            .map(|(lu, &k)| {
                let cp = pressures_from_factors(lu, shapes, self.reference_semichord, k);
                generalized_forces(&self.model, shapes, cp.as_ref())
            })
            .collect();
        self.table(mode_names, matrices)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::geometry::LiftingSurface;

    /// Second path: the grid-reduced table Φᵀ R(k) Φ equals the table of the splined box shapes
    /// through the stored factors (and so the direct doublet-lattice table) to round-off, for
    /// three arbitrary modes on a 4 × 3 grid over a swept, tapered wing; a grid with more points
    /// than boxes is not reduced, and another grid is not served.
    #[test]
    fn grid_reduced_table_equals_the_box_shape_table() {
        let wing = LiftingSurface::trapezoid(1.0, 0.6, 1.5, 20f64.to_radians(), 0.0, 6, 8);
        let model = AeroModel::new(vec![wing], true).unwrap();
        let ks = [0.0, 0.3, 1.0];
        let grid: Vec<[f64; 2]> = (0..12)
            .map(|g| {
                let (i, j) = ((g % 4) as f64, (g / 4) as f64);
                let y = 0.1 + 0.65 * j;
                [
                    0.05 + y * 20f64.to_radians().tan() + 0.25 * i * (1.0 - 0.25 * y),
                    y,
                ]
            })
            .collect();
        let shapes_w = Mat::from_fn(12, 3, |g, j| {
            let (x, y) = (grid[g][0], grid[g][1]);
            [y * y, y * (x - 0.4), (1.3 * x + 2.0 * y).sin()][j]
        });
        let names: Vec<String> = ["bend", "twist", "wavy"].map(String::from).to_vec();
        let factors = DlmFactors::new(&model, 0.6, 0.4, &ks)
            .unwrap()
            .with_grid(&grid)
            .unwrap();
        assert!(factors.has_grid(&grid));
        let reduced = factors
            .compute_gaf_on_grid(&grid, shapes_w.as_ref(), &names)
            .unwrap()
            .unwrap();
        let box_shapes = SurfaceSpline::new(&grid)
            .unwrap()
            .box_shapes(&model, shapes_w.as_ref())
            .unwrap();
        let direct =
            crate::dlm::compute_gaf_from_box_shapes(&model, &box_shapes, &names, 0.6, 0.4, &ks)
                .unwrap();
        for (a, b) in reduced.matrices.iter().zip(&direct.matrices) {
            let scale = (0..3)
                .flat_map(|i| (0..3).map(move |j| (i, j)))
                .map(|(i, j)| b[(i, j)].norm())
                .fold(0.0, f64::max);
            for i in 0..3 {
                for j in 0..3 {
                    assert!(
                        (a[(i, j)] - b[(i, j)]).norm() <= 1e-12 * scale,
                        "{} vs {}",
                        a[(i, j)],
                        b[(i, j)]
                    );
                }
            }
        }
        let mut other = grid.clone();
        other[0][0] += 1e-3;
        assert!(
            factors
                .compute_gaf_on_grid(&other, shapes_w.as_ref(), &names)
                .is_none()
        );
        let dense: Vec<[f64; 2]> = (0..60)
            .map(|g| [0.1 + 0.01 * (g % 10) as f64, 0.2 + 0.1 * (g / 10) as f64])
            .collect();
        let unreduced = DlmFactors::new(&model, 0.6, 0.4, &ks)
            .unwrap()
            .with_grid(&dense)
            .unwrap();
        assert!(!unreduced.has_grid(&dense));
    }
}

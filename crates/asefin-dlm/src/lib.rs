//! # asefin-dlm
//!
//! Subsonic unsteady aerodynamics of lifting surfaces by the Doublet-Lattice Method
//! (Albano & Rodden 1969) and its steady limit, the vortex-lattice method; the surface spline
//! from the structure to the boxes; generalized aerodynamic force (GAF) matrices Q(M, k) — the
//! paper's "GAF matrices from the DLM in MSC Nastran" — and their JSON import/export.
//!
//! What it owns:
//! - [`geometry`]: CAERO1-style trapezoidal [`LiftingSurface`]s, their boxes, the
//!   [`AeroModel`] (optional root reflection, y = 0, symmetric motion).
//! - [`aic`](mod@aic): the AIC matrix D(M, k), w/U = D ΔCp: steady horseshoe vortices (Prandtl–Glauert)
//!   plus the oscillatory doublet-lattice increment with the quartic spanwise approximation
//!   (Rodden, Taylor & McIntosh 1998) and Desmarais' (1982) approximation of the kernel
//!   integrals; valid for 0 ≤ M < 1; parallel (rayon) over sending boxes.
//! - [`spline`]: the infinite-plate spline (Harder & Desmarais 1972).
//! - [`gaf`]: Q_ij = Σ φ_i(force point) ΔCp_j A, w_j/U = ∂φ_j/∂x + i(k/b)φ_j (sign convention
//!   in that module), [`GafTable`] with its JSON schema; reduced frequencies in parallel.
//! - [`rigid`]: rigid plunge/pitch lift and hinge-moment coefficients per k (`asefin aero`).
//! - [`plot`]: SVG plots of Q_ij(k) and of chordwise ΔCp.
//!
//! Conventions: SI units, radians; axes x aft, y spanwise root → tip, z up; k = ωb/U with b the
//! reference semichord; time dependence e^{iωt}; generalized aerodynamic force = q Q ζ.
//!
//! ```
//! use asefin_dlm::{AeroModel, LiftingSurface, rigid_coefficients};
//! // Rectangular wing of aspect ratio 4 (chord 1 m, semispan 2 m, mirrored at the root).
//! let wing = LiftingSurface::trapezoid(1.0, 1.0, 2.0, 0.0, 0.0, 4, 8);
//! let model = AeroModel::new(vec![wing], true).unwrap();
//! let table = rigid_coefficients(&model, 0.0, 0.5, 0.25, &[0.0, 0.5]).unwrap();
//! let lift_slope = table.points[0].cl_pitch.re; // per rad, about 3.6 when converged
//! assert!(lift_slope > 3.5 && lift_slope < 3.9);
//! // Pitch about the quarter chord ≈ the aerodynamic centre: small hinge moment.
//! assert!(table.points[0].cm_pitch.re.abs() < 0.1);
//! ```
//!
//! ## References
//! - Albano, E., Rodden, W. P. (1969): A doublet-lattice method for calculating lift
//!   distributions on oscillating surfaces in subsonic flows. AIAA J. 7(2), 279–285.
//! - Rodden, W. P., Giesing, J. P., Kálmán, T. P. (1972): Refinement of the nonplanar aspects
//!   of the subsonic doublet-lattice lifting surface method. J. Aircraft 9(1), 69–73.
//! - Rodden, W. P., Taylor, P. F., McIntosh, S. C. (1998): Further refinement of the subsonic
//!   doublet-lattice method. J. Aircraft 35(5), 720–727.
//! - Desmarais, R. N. (1982): An accurate method for evaluating the kernel of the integral
//!   equation relating lift to downwash in unsteady potential flow. AIAA paper 82-0687.
//! - Landahl, M. T. (1967): Kernel function for nonplanar oscillating surfaces in a subsonic
//!   flow. AIAA J. 5(5), 1045–1046.
//! - Harder, R. L., Desmarais, R. N. (1972): Interpolation using surface splines. J. Aircraft
//!   9(2), 189–191.

#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod aic;
mod error;
pub mod gaf;
pub mod geometry;
pub(crate) mod kernel;
pub mod plot;
pub mod rigid;
pub mod spline;

pub use aic::{aic, oscillatory_aic_increment, oscillatory_aic_increments, steady_aic};
pub use error::{DlmError, Result};
pub use gaf::{
    BoxShapes, GafTable, compute_gaf, compute_gaf_from_box_shapes, generalized_forces,
    pressure_coefficients,
};
pub use geometry::{AeroBox, AeroModel, Divisions, LiftingSurface};
pub use plot::{write_gaf_plot_svg, write_pressure_plot_svg};
pub use rigid::{RigidCoefficientTable, RigidCoefficients, rigid_coefficients};
pub use spline::SurfaceSpline;

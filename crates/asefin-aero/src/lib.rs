//! # asefin-aero
//!
//! The aerodynamics of asefin behind one type, the generalized aerodynamic force (GAF) table
//! Q(M, k) ([`GafTable`]) — the paper's "GAF matrices from the DLM in MSC Nastran" — whatever
//! method produced it: the subsonic Doublet-Lattice Method (Albano & Rodden 1969) with its
//! steady limit, the vortex-lattice method ([`dlm`]), or a table imported from JSON (Nastran,
//! CFD). The choice of method is [`AeroMethod`]; every method turns the panel geometry, the mode
//! shapes on the boxes, the Mach number and the reduced frequencies into the same table.
//!
//! What it owns:
//! - [`geometry`]: CAERO1-style trapezoidal [`LiftingSurface`]s, their boxes, the
//!   [`AeroModel`] (optional root reflection, y = 0, symmetric motion).
//! - [`spline`]: the infinite-plate spline (Harder & Desmarais 1972) from the structural grid
//!   to the boxes; [`shapes`]: the mode shapes on the boxes ([`BoxShapes`]) and the pressure
//!   integration Q_ij = Σ φ_i(force point) ΔCp_j A ([`generalized_forces`]).
//! - [`table`]: [`GafTable`] with its JSON schema.
//! - [`method`]: [`AeroMethod`], its Mach range and its GAF computation.
//! - [`section`]: the model file's `[aero]` section, the method and its settings.
//! - [`dlm`]: the AIC matrix D(M, k), w/U = D ΔCp (steady horseshoe vortices with
//!   Prandtl–Glauert, plus the oscillatory doublet-lattice increment with the quartic spanwise
//!   approximation of Rodden, Taylor & McIntosh 1998 and Desmarais' 1982 approximation of the
//!   kernel integrals), valid for 0 ≤ M < 1, parallel (rayon) over sending boxes;
//!   w_j/U = ∂φ_j/∂x + i(k/b)φ_j (sign convention in [`dlm::gaf`]); rigid plunge/pitch lift and
//!   hinge-moment coefficients per k ([`dlm::rigid`], `asefin aero`).
//! - [`piston`]: supersonic piston theory of order 1–3 (Lighthill 1953; Ashley & Zartarian
//!   1956) with the section's thickness slopes, integrated on the structure's mode shapes at
//!   the Gauss points of an [`piston::IntegrationGrid`]; M ≥ 1.2 by default, Q = A₀ + ik A₁.
//! - [`supersonic`]: the supersonic lifting surface (oscillatory Mach-box method with the
//!   source kernel integrated exactly per box, Evvard's diaphragm for subsonic edges), thin
//!   planar wings at 1.05 ≤ M ≤ 5, on the same boxes, shapes and table as the doublet lattice.
//! - [`series`]: the data of the aerodynamic figures (a GAF element against k, the chordwise
//!   ΔCp of a strip); the `asefin` facade draws them.
//!
//! Conventions: SI units, radians; axes x aft, y spanwise root → tip, z up; k = ωb/U with b the
//! reference semichord; time dependence e^{iωt}; generalized aerodynamic force = q Q ζ.
//!
//! ```
//! use asefin_aero::{AeroModel, LiftingSurface, dlm::rigid_coefficients};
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

pub mod beam_spline;
pub mod dlm;
mod error;
pub mod geometry;
pub mod method;
pub mod piston;
pub mod section;
pub mod series;
pub mod shapes;
pub mod spline;
pub mod supersonic;
pub mod table;

pub use beam_spline::{BeamAttachment, BeamSpline};
pub use error::{AeroError, Result};
pub use geometry::{AeroBox, AeroModel, Divisions, LiftingSurface};
pub use method::AeroMethod;
pub use shapes::{BoxShapes, generalized_forces};
pub use spline::SurfaceSpline;
pub use table::GafTable;

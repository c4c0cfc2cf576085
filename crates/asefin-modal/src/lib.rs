//! # asefin-modal
//!
//! The structural model of the all-movable fin: everything the aeroelastic stages need to
//! know about its structure, as the modal partition of the paper's "The Aeroelastic Model"
//! section.
//!
//! What it owns:
//! - [`mesh`]: the trapezoidal planform and its structured quadrilateral mesh, with the
//!   documented 1-based grid and element numbering (element 1 at the root leading edge,
//!   element nc·ns at the tip trailing edge; [`Mesh::element_outer_corner`]).
//! - [`plate`]: the MITC4 Reissner–Mindlin plate element (no shear locking) with consistent
//!   mass including rotary inertia, or lumped translational mass ([`MassMatrix`], chosen by
//!   [`FinStructure::from_mesh_with_mass`]); [`material`]: isotropic material, plate laws, uniform or
//!   per-element thickness; [`laminate`]: orthotropic laminae (MAT8), laminates of plies
//!   (PCOMP) by classical lamination theory, and the [`PlateLaw`] a fin is made of;
//!   [`profile`]: section profiles (double wedge, hexagonal, NACA 00tt and 65A0tt) with t/c
//!   linear in span, their thickness and chordwise slope anywhere; [`section`]: each element's
//!   plate section from ∫t dA and ∫t³ dA over the element; [`interpolate`]: mode shapes w and
//!   ∂w/∂x at any planform point by the elements' bilinear interpolation (for aerodynamics that
//!   integrate on the structure, piston theory).
//! - [`beam`]: the two-node Euler–Bernoulli beam with St-Venant torsion (Nastran's CBAR/PBAR),
//!   consistent or lumped mass (a deck's spindle, condensed onto the shaft top).
//! - [`structure`]: the hinge shaft (torsion, bending and translation springs, shaft
//!   inertia, rigid tie of the root to the shaft top), point masses, dense assembly of K and
//!   M, and the modal reduction: the rigid hinge mode φ_c (w = −(x − x_h)) and `count`
//!   mass-normalized elastic modes φ_s computed with the transmission output clamped —
//!   the ζ_c / ζ_s partition of eqs (1)–(6); grid displacements by eq (12). A rigid plate
//!   (`material.rigid`) has as elastic modes its 1–3 rigid-body motions on the shaft springs.
//! - [`panel`]: a rectangular plate with each edge free, simply supported or clamped and its
//!   lowest modes ([`panel::PanelModes`]): the structure of panel flutter, for the published
//!   piston-theory panel checks.
//! - [`fin_section`], [`material_section`]: the model file's `[fin]`, `[shaft]`, `[modes]`,
//!   `[mesh]`, `[[point_masses]]` and `[material]`/`[laminae]`/`[[plies]]` sections, each with
//!   its own checks.
//! - [`model`]: the reduced [`ModalModel`] (M_cc, M_cs, M_sc, M_ss, K_ss, C_ss, shapes at
//!   every grid, fin-root rotation per mode) and its JSON file format, which is also the
//!   import format for modes computed elsewhere (Nastran, …).
//!
//! Conventions: SI units; x aft, y root → tip, z up; node DOFs (w, θx, θy) with
//! θx = ∂w/∂y, θy = −∂w/∂x; a nose-up hinge rotation θ about +y moves a point by
//! w = −(x − x_h)·θ. K_cc = K_cs = 0 and C_cc = C_cs = 0 exactly; M_cs ≠ 0.
//!
//! ```
//! use asefin_modal::{FinStructure, Material, MeshSpec, ModalModel, Planform, RootAttachment, Shaft, Thickness};
//!
//! let planform = Planform { root_chord: 0.20, tip_chord: 0.10, span: 0.15, le_sweep: 30f64.to_radians() };
//! let shaft = Shaft {
//!     torsional_stiffness: 2000.0,        // N·m/rad
//!     bending_stiffness: Some(5000.0),    // N·m/rad
//!     translational_stiffness: None,      // rigid in z
//!     inertia: 1e-5,                      // kg·m²
//!     attachment: RootAttachment::AroundHinge { length: 0.06 },
//! };
//! let fin = FinStructure::new(
//!     planform,
//!     Material::aluminium(),
//!     Thickness::Uniform(0.006),
//!     MeshSpec::default(),                // 6 × 7 = 42 elements
//!     Some(shaft),
//!     &[],
//!     0.08,                               // hinge axis 80 mm behind the root leading edge
//! )?;
//! let modes = fin.modal_model(5, 0.02)?;
//! assert_eq!(modes.elastic_frequencies_hz().len(), 5);
//! assert_eq!(modes.k_ss().nrows(), 5);
//! assert!(modes.hinge_inertia() > 0.0);
//! // Export and re-import (the Nastran import path uses the same schema).
//! let back = ModalModel::from_json_str(&modes.to_json_string()?)?;
//! assert_eq!(back, modes);
//! # Ok::<(), asefin_modal::ModalError>(())
//! ```
//!
//! ## References
//! - O. Nalcı, A. Kayran, *Development of an aeroservoelastic mathematical model of a missile
//!   control fin* (the paper, eqs 1–7 and 12).
//! - K.-J. Bathe, E. N. Dvorkin, IJNME 21 (1985) 367–383 (MITC4).
//! - A. W. Leissa, *Vibration of Plates*, NASA SP-160 (1969): the plate problems; the cantilever
//!   check's reference is a converged Rayleigh–Ritz solution computed in the tests.

#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod beam;
mod cost;
mod error;
pub mod fin_section;
pub mod grid_model;
pub mod interpolate;
mod json_path;
pub mod laminate;
pub mod material;
pub mod material_section;
pub mod mesh;
pub mod model;
pub mod panel;
pub mod plate;
pub mod profile;
pub mod section;
pub mod structure;

pub use error::{ModalError, Result};
pub use grid_model::{GridModel, GridModes, ModeSolver, RodSection, ShellSection};
pub use interpolate::PointShapes;
pub use laminate::{Lamina, Laminate, PlateLaw, Ply};
pub use material::{Material, PlateMaterial, Thickness};
pub use mesh::{Mesh, MeshSpec, Planform};
pub use model::{GeneralizedMatrices, ModalModel, ModalModelFile};
pub use plate::MassMatrix;
pub use profile::{ProfileKind, ProfileShape, ProfiledFin, SectionProfile};
pub use section::ThicknessMoments;
pub use structure::{
    EigenSolver, FinStructure, FinSummary, PointMass, RootAttachment, Shaft, ShaftMatrices,
    assemble_unconstrained,
};

//! # asefin
//!
//! The facade of the asefin workspace: the model-file schema ([`model`]), the pipeline that
//! turns a model file into every model of the paper (finite elements → modes → doublet-lattice
//! GAF → Roger RFA → Karpel state space → actuator topologies), studies, every figure
//! ([`plot`]), and the `asefin` command line. Users start here; the physics lives in the crates re-exported below.
//!
//! Method: Nalcı & Kayran, "Development of an aeroservoelastic mathematical model of a missile
//! control fin" eqs (1)–(24); docs/theory.md maps each equation to its code.

#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod analyses;
pub mod deck_flutter;
pub mod envelope;
pub mod fixtures;
pub mod lco;
pub mod model;
pub mod nastran;
pub mod pipeline;
pub mod plot;
pub mod report;
pub mod study;

pub use pipeline::{Pipeline, PipelineError};

pub use asefin_core as core;
pub use asefin_modal as modal;

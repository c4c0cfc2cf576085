//! Flutter of the fin model as the other asefin crates build it: the hinge-held (ζ_c = 0)
//! Karpel state space of asefin-statespace (paper eq 11, A matrix only) for the root locus,
//! and the elastic block (ss) of a GAF table of asefin-aero for the p-k method.
//!
//! Index convention of the partitioned model (docs/theory.md §1): mode 0 of the GAF table and of the
//! Roger coefficients is the rigid hinge mode ζ_c; modes 1… are the elastic modes ζ_s computed
//! with the transmission output clamped. With the hinge held, the flutter problem is the ss
//! block: M_ss, C_ss, K_ss and Q_ss(k).

use crate::error::{AnalysisError, Result};
use crate::flight::FlightSchedule;
use crate::flutter::{FlutterAnalysis, StateSpaceFlutterOptions, state_space_flutter};
use crate::gaf_interp::GafInterpolant;
use crate::pk::PkProblem;
use crate::tracking::ModeLabels;
use asefin_aero::GafTable;
use asefin_core::flight::FlightCondition;
use asefin_core::{Mat, c64};
use asefin_statespace::{AeroelasticModel, StructuralPartition};

/// In-vacuo labels of the elastic modes of `structure` (K_ss φ = ω² M_ss φ, ascending), named
/// by `names` (one per elastic mode) or "elastic 1", "elastic 2", … when `names` is empty.
///
/// # Errors
/// M_ss not positive definite, or a wrong number of names.
pub fn elastic_mode_labels(
    structure: &StructuralPartition,
    names: &[String],
) -> Result<ModeLabels> {
    let ns = structure.n_elastic();
    let default: Vec<String> = (1..=ns).map(|i| format!("elastic {i}")).collect();
    let names = if names.is_empty() { &default } else { names };
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    ModeLabels::from_structure(structure.m_ss.as_ref(), structure.k_ss.as_ref(), &refs)
}

/// State-space flutter (root locus with mode tracking) of the hinge-held fin: A(U) of
/// [`AeroelasticModel::state_space`] at each velocity, displacement states ζ_s = rows
/// 0…n_s − 1. The RFA is that of one Mach number (for matched point, iterate with
/// [`crate::iterate_matched_point`]).
///
/// # Errors
/// Those of [`state_space_flutter`] and of the state-space assembly.
pub fn fin_state_space_flutter(
    model: &AeroelasticModel,
    schedule: &FlightSchedule,
    velocities: &[f64],
    labels: ModeLabels,
) -> Result<FlutterAnalysis> {
    let ns = model.structure().n_elastic();
    let system =
        |flight: &FlightCondition| -> Result<Mat<f64>> { Ok(model.state_space(flight)?.a) };
    let options = StateSpaceFlutterOptions::new(0..ns, labels);
    state_space_flutter(system, schedule, velocities, &options)
}

impl PkProblem {
    /// The hinge-held p-k problem of the fin: M_ss, C_ss, K_ss of `structure` and the elastic
    /// block Q_ss(k) (rows and columns 1…) of `table` (mode 0 = hinge mode), semichord from
    /// the table; modes labelled by the table's elastic mode names.
    ///
    /// # Errors
    /// An invalid table, or a table whose order is not 1 + n_s.
    pub fn hinge_held(structure: &StructuralPartition, table: &GafTable) -> Result<Self> {
        table.validate()?;
        let ns = structure.n_elastic();
        if table.mode_count() != ns + 1 {
            return Err(AnalysisError::DimensionMismatch {
                what: "GAF table modes".into(),
                expected: format!("1 hinge + {ns} elastic = {}", ns + 1),
                found: format!("{}", table.mode_count()),
            });
        }
        let q_ss: Vec<Mat<c64>> = table
            .matrices
            .iter()
            .map(|q| Mat::from_fn(ns, ns, |i, j| q[(i + 1, j + 1)]))
            .collect();
        let names: Vec<String> = table.mode_names.iter().skip(1).cloned().collect();
        Ok(Self {
            mass: structure.m_ss.clone(),
            damping: structure.c_ss.clone(),
            stiffness: structure.k_ss.clone(),
            semichord: table.reference_semichord,
            gaf: GafInterpolant::new(&table.reduced_frequencies, &q_ss)?,
            labels: elastic_mode_labels(structure, &names)?,
        })
    }
}

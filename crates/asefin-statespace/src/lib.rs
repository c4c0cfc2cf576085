//! # asefin-statespace
//!
//! The continuous-time state-space layer of asefin: the Karpel aeroelastic model of the
//! all-movable fin with the hinge moment as an output (paper eqs 4–18), and the LTI algebra every
//! later stage (actuator topologies AEM1/AEM2, simulation, analysis) builds on.
//!
//! What it owns:
//! - **Aeroelastic assembly** ([`AeroelasticModel`], [`aeroelastic_state_space`]):
//!   from the partitioned modal model ([`StructuralPartition::from_modal`] of asefin-modal's
//!   `ModalModel`, eq 4), the RFA of asefin-rfa (`RfaModel`: Roger, eq 8 — pole s + (U/b)βₙ — or
//!   minimum state) and a [`FlightCondition`] (asefin-core's: ρ, U), the aeroelastic matrices
//!   M̄, C̄, K̄ ([`AeroelasticMatrices`], definitions after eq 8), the lag states (eqs 9–10), the
//!   state equation (eq 11) with input u = [ζ_c, ζ̇_c, ζ̈_c], and the outputs ζ_s, grid
//!   displacements (eq 12), fin-root angle and hinge moment T_hinge@fin = −T_fin (eqs 7, 13–18).
//!   The paper's typos are corrected (listed in docs/theory.md (asefin-statespace section)).
//! - **LTI algebra** on [`asefin_core::StateSpace`]: [`series`], [`parallel`], [`append`],
//!   [`feedback`], [`lft_lower`], [`lft_upper`], [`star_product`] (MATLAB `lft`), and the named
//!   interconnection [`connect`] (MATLAB `connect`); algebraic loops through direct feedthrough
//!   are solved exactly with (I − D F)⁻¹, ill-posed loops refused naming their signals.
//! - **Frequency response** ([`FrequencyResponse`]: balancing + Hessenberg once, one O(n²)
//!   solve per frequency, rayon for long lists), [`bode`], [`poles`], [`dc_gain`],
//!   [`TransferFunction`] ↔ state space, [`minimal_realization`].
//!
//! Sign conventions: ζ_c is the fin rotation at the transmission output, positive nose-up
//! (about +y); `hinge_moment` is the moment the fin (air + inertia) exerts on the transmission
//! output, positive nose-up. A statically stable fin (A₀,cc < 0) at ζ_c > 0 gives a negative
//! hinge moment.
//!
//! ```
//! use asefin_core::Mat;
//! use asefin_rfa::RfaModel;
//! use asefin_statespace::*;
//! // Rigid fin (no elastic modes), J_fin = 1e-3 kg·m², quasi-steady aerodynamics only.
//! let structure = StructuralPartition::rigid(1.0e-3);
//! let a0 = Mat::from_fn(1, 1, |_, _| -2.0e-4); // m³/rad: restoring
//! let rfa = RfaModel::roger(vec![], vec![a0, Mat::zeros(1, 1), Mat::zeros(1, 1)]).unwrap();
//! let model = AeroelasticModel::new(structure, rfa, 0.05).unwrap(); // b = 0.05 m
//! let flight = FlightCondition::from_density_dynamic_pressure(1.225, 5.0e4).unwrap();
//! let fin = model.state_space(&flight).unwrap();
//! let h = fin.output_index(HINGE_MOMENT).unwrap();
//! // Steady hinge moment per radian: q·A0,cc = −10 N·m/rad.
//! assert!((dc_gain(&fin).unwrap()[(h, 0)] + 10.0).abs() < 1e-12);
//! ```
#![cfg_attr(test, allow(clippy::unwrap_used))]
mod aeroelastic;
mod error;
mod frequency;
mod interconnect;
mod minimal;
mod transfer_function;

pub use aeroelastic::{
    AeroelasticMatrices, AeroelasticModel, FIN_ROOT_ANGLE, HINGE_MOMENT, OutputShapes,
    SHAFT_TORQUE, SHAFT_TWIST, StructuralPartition, ZETA_C, ZETA_C_DDOT, ZETA_C_DOT,
    aeroelastic_state_space,
};
/// The flight condition (owned by asefin-core, re-exported where the state space takes it).
pub use asefin_core::flight::FlightCondition;
pub use error::{Result, StateSpaceError};
pub use frequency::{
    Bode, FrequencyResponse, FrequencyResponseWorkspace, balance, bode, dc_gain, poles,
    unwrap_phase_deg,
};
pub use interconnect::{
    Connection, FeedbackSign, append, append_all, connect, feedback, lft_lower, lft_upper,
    parallel, series, star_product, subsystem,
};
pub use minimal::minimal_realization;
pub use transfer_function::{TransferFunction, polynomial_eval, polynomial_from_roots};

//! # asefin-actuator
//!
//! The electromechanical servo actuator of the paper's "Control System Model" and its
//! coupling to the fin in the "Aeroservoelastic Model Topologies" (eqs 19–24, Figures 1,
//! 3–5, Table 1). What it owns:
//!
//! - [`components`]: [`DcMotor`], [`Transmission`] (eqs 19–21), [`PdController`] (eq 23,
//!   ideal or with a derivative filter), [`PowerLimits`] (asefin-sim's), gathered in [`ActuatorParameters`]
//!   (with [`ActuatorParameters::catalogue_example`]); each as plain public parameters (what
//!   the nonlinear simulator integrates) and as a named-signal state space.
//! - [`topology`]: the rigid-fin steady-aerodynamics design model (eqs 20, 22, 24, forward
//!   path FWTF1), AEM1 (transmission output fed back, FWTF2) and AEM2 (fin-root angle fed
//!   back, FWTF3), all built by LTI interconnection with the hinge moment T_hinge@fin = −T_fin
//!   (eq 7) fed back as the motor's load torque; the algebraic loop through the hinge
//!   moment's −M̄_cc ζ̈_c feedthrough is solved exactly.
//!   [`topology::power_limited_plant`] opens the loop at the drive voltage for the
//!   power-limited simulation of asefin-sim (inputs θ_com, θ̇_com, applied voltage; output
//!   the PD's `voltage_demand`).
//! - [`design`]: PD design by placement of the dominant closed-loop pair on the rigid model,
//!   checked by asefin-sim's exact linear step metrics ([`asefin_sim::StepMetrics::exact`]).
//! - [`requirements`]: Table 1 as data — each check returns measured value, requirement,
//!   unit and pass/fail (serde-serializable for `asefin actuator --json`).
//! - [`bode`]: forward-path frequency response on a log grid in dB/deg.
//! - [`report`]: what the command line prints — `asefin actuator --json [--design]`
//!   ([`report::actuator_report`]) and `asefin bode --loop fwtf1|fwtf2|fwtf3`
//!   ([`report::forward_path_bode_for`]).
//!
//! The LTI algebra (interconnection with exact algebraic loops, poles, frequency response,
//! transfer functions) is asefin-statespace's; step responses, their metrics and the power
//! limits ([`PowerLimits`], re-exported) are asefin-sim's, on which this crate builds.
//!
//! Conventions: SI units, radians inside; positive torques and angles about +y (nose up);
//! the fin inertia enters once (J_total@motor in the rigid model, M_cc through the hinge
//! moment in AEM1/AEM2), so AEM1 with no elastic modes at q = 0 equals eq (24) exactly.
//!
//! ```
//! use asefin_actuator::requirements::{Requirements, check_requirements};
//! use asefin_actuator::topology::{self, RigidFin};
//! use asefin_actuator::ActuatorParameters;
//!
//! let actuator = ActuatorParameters::catalogue_example();
//! let fin = RigidFin::in_vacuum(2e-4); // J_fin = M_cc [kg·m²], q = 0
//! // Closed loop θ_fin/θ_com of eq (24): unit DC gain, three poles.
//! let rigid = topology::rigid(&actuator, &fin).unwrap();
//! let tf = rigid.closed_loop_transfer_function("transmission_output").unwrap();
//! let (num, den) = (&tf.num, &tf.den); // highest power first
//! assert!((num[num.len() - 1] / den[den.len() - 1] - 1.0).abs() < 1e-12);
//! assert_eq!(den.len(), 4);
//! // Table 1 checks.
//! let report = check_requirements(&actuator, &fin, &Requirements::table_1()).unwrap();
//! assert!(report.all_passed);
//! ```
//!
//! ## References
//! - Nalcı, O., Kayran, A., "Development of an aeroservoelastic mathematical model of a
//!   missile control fin" (the paper of this project), eqs 19–24 and Table 1.
//! - Evans, W. R., "Control system synthesis by root locus method", AIEE Trans. 69, 1950.

#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod bode;
pub mod components;
pub mod design;
mod error;
pub(crate) mod lti;
pub mod report;
pub mod requirements;
pub mod section;
pub mod topology;

pub use components::{ActuatorParameters, DcMotor, PdController, PowerLimits, Transmission};
pub use error::{ActuatorError, Result};
pub use section::{ActuatorSection, ControllerSection, GainSource, Gains, file_key};

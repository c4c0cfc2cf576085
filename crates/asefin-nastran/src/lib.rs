//! MSC Nastran data for asefin: the matrices Nastran writes (OUTPUT4, formatted), the tables
//! of its f06 listing a flutter comparison needs, and the few bulk-data cards that describe
//! how those matrices are laid out (AERO, MKAERO1, FLFACT, FLUTTER).
//!
//! - [`op4`]: [`Op4File`] — OP4, formatted and binary, real and complex, single and double
//!   precision, dense, sparse and BIGMAT storage, returned as faer matrices.
//! - [`op4_write`]: [`write_op4`] — formatted OP4, dense, double precision, 17 digits (reads back
//!   exactly).
//! - [`f06`]: [`F06`] — REAL EIGENVALUES tables (generalized mass and stiffness) and p-k
//!   FLUTTER SUMMARY tables (k, velocity, Nastran's damping g = 2 Re λ / Im λ, frequency, λ).
//! - [`f06_write`]: [`write_flutter_summaries`] — the same FLUTTER SUMMARY tables written in
//!   Nastran's column layout (for a diff against a user's f06).
//! - [`bulk_write`]: [`write_card`] — cards in small or large field, reals at full
//!   precision for their field ([`nastran_real`]).
//! - [`cards`]: [`Deck`] — small, large and free field cards with continuations and INCLUDE;
//!   [`mkaero_pairs`] gives the (Mach, k) order of Nastran's QHH matrices.
//!
//! - [`bulk`]: [`bulk::BulkData`] — the typed cards of a deck (GRID, CQUAD4, PSHELL, MAT1,
//!   PCOMP, MAT8, CONM2, springs, bars, rods, RBE2, RBAR, SPC, EIGRL, CAERO1, SPLINE1/2/4,
//!   MKAERO, PARAM, …); unknown
//!   cards refused by name, file and line, plot cards listed as ignored.
//! - [`structure`]: [`structure::DeckStructure`] — the general structure of a deck (stick
//!   models, rigid bodies on springs, any support) in its own six-component grids, on
//!   asefin-modal's `GridModel`, and its normal modes.
//! - [`case_control`]: [`case_control::CaseControl`] — what each SUBCASE selects (METHOD,
//!   FMETHOD, SPC, MPC, SDAMP).
//! - [`aeroelastic`]: [`aeroelastic::DeckAerodynamics`] — every CAERO1 panel in the aerodynamic
//!   system and the SPLINE1/SPLINE4/SPLINE2 splines from the general structure's g-set to the
//!   boxes, on asefin-aero's lifting surfaces and splines.
//! - [`fin`]: [`fin::FinDeck`] — asefin's own fin model from a deck (the general mesh, plate law,
//!   masses, hinge spring and root tie, boxes, Mach/k lists, flutter conditions), on asefin-modal.
//! - [`fin_write`]: [`fin_write::fin_decks`] — asefin's fin written as SOL 103 and SOL 145 decks
//!   (the mapping of every card is in the module).
//! - [`generalized`]: [`generalized::modal_model`], [`generalized::gaf_table`] — asefin's modal
//!   model and GAF table of Nastran's generalized matrices (OP4 M, K, B and QHH; the f06's
//!   generalized masses and stiffnesses).
//! - [`solution`]: [`solution::GeneralDeck`] — a deck solved as it is: each subcase's normal
//!   modes (SOL 103) and its FLUTTER card's p-k analysis (SOL 145, PK and PKNL) on the
//!   doublet lattice of its panels, with [`solution::flutter_schedule`] the card's schedule.
//!
//! The readers return plain matrices and structs; the structure builders are on asefin-modal,
//! the panels and splines on asefin-aero, p-k on asefin-analysis.
//!
//! ```
//! use asefin_nastran::{Deck, flfact};
//! let deck = Deck::parse("FLFACT,6,30.,THRU,450.,15\n", "wing.bdf").unwrap();
//! assert_eq!(flfact(&deck, 6).unwrap()[14], 450.0);
//! ```

#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod aeroelastic;
pub mod bulk;
pub mod bulk_write;
pub mod cards;
pub mod case_control;
pub mod error;
pub mod f06;
pub mod f06_write;
pub mod fin;
pub mod fin_write;
pub mod generalized;
pub mod modes_file;
pub mod op4;
mod op4_binary;
pub mod op4_write;
pub mod solution;
pub mod structure;

pub use bulk_write::{Field, FieldFormat, nastran_real, write_card};
pub use cards::{Aero, Card, Deck, Flutter, aero, flfact, flutter, mkaero_pairs, parse_real};
pub use error::{NastranError, Result};
pub use f06::{F06, FlutterRow, FlutterSummary, RealEigenRow, RealEigenTable};
pub use f06_write::{INVERSE_KFREQ_OF_REAL_ROOT, fortran_e, write_flutter_summaries};
pub use op4::{Op4Data, Op4File, Op4Matrix, Precision, Storage};
pub use op4_write::write_op4;

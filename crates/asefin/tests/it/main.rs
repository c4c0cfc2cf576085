//! The integration tests of `asefin`, linked as one test binary: one module per subject.

mod bad_input;
mod cantilever_flutter;
mod cli;
mod designed_gains;
mod envelope;
mod envelope_clearance;
mod fixtures_fresh;
mod fuzz_inputs;
mod generalized_model;
mod imported_tables;
mod journeys;
mod lco;
mod matched_point;
mod model_reference;
mod monte_carlo;
mod nastran_deck;
mod nastran_export;
mod nastran_flutter;
mod nastran_lumped;
mod panel_flutter;
mod piston_theory;
mod piston_typical_section;
mod plausibility;
mod power_limited_requirements;
mod report_csv;
mod rigid_fin_flutter;

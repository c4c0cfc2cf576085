//! The integration tests of `asefin-nastran`, linked as one test binary: one module per subject.

mod support;

mod bah_inputs;
mod bah_wing;
mod beam_decks;
mod deck_aerodynamics;
mod field_formats;
mod fin_deck;
mod fin_properties;
mod fin_spindle;
mod general_structure;
mod mass_decks;
mod op4_binary;
mod op4_pynastran;
mod op4_roundtrip;

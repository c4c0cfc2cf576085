//! The integration tests of `asefin-analysis`, linked as one test binary: one module per
//! subject, their shared fixtures in `support`.

mod support;

mod actuator_loops;
mod analysis;
mod crossing_records;
mod dlm_fin;
mod first_crossing;
mod freeplay_typical_section;
mod typical_section;

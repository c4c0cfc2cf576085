//! The integration tests of `asefin-actuator`, linked as one test binary: one module per subject.

mod support;

mod validation;
mod with_aeroelastic_assembly;

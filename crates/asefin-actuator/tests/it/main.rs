//! The integration tests of `asefin-actuator`, linked as one test binary: one module per subject.

mod validation;
mod with_aeroelastic_assembly;

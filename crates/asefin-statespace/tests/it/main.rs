//! The integration tests of `asefin-statespace`, linked as one test binary: one module per subject.

mod aeroelastic;
mod lti_algebra;

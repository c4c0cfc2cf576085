//! The integration tests of `asefin-rfa`, linked as one test binary: one module per
//! subject, their shared fixtures in `support`.

mod support;

mod minimum_state;
mod roger;
mod theodorsen;

//! The integration tests of `asefin-sim`, linked as one test binary: one module per
//! subject, their shared fixtures in `support`.

mod support;

mod current_loop;
mod linear;
mod power_limited;

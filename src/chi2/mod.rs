//! χ² goodness-of-fit testing of samplers against their densities.
//!
//! [`pearson_test`] and the functions beside it are the statistics (no allocation); the
//! histogram harness that bins a sampler's output over a domain builds on them.

mod stats;

pub use stats::{Chi2Outcome, chi2_survival, pearson_test, regularized_gamma_q, sidak_alpha};

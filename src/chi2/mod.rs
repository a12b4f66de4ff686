//! χ² goodness-of-fit testing of samplers against their densities.
//!
//! * [`pearson_test`], [`chi2_survival`], [`regularized_gamma_q`] and [`sidak_alpha`] are the
//!   statistics (no allocation, always available).
//! * [`Domain`] and its implementations ([`Interval`], [`UnitSquare`], [`Disk`],
//!   [`SphericalZone`], [`Triangle`]) say how to histogram a sampler's output (no allocation,
//!   always available).
//! * With feature `alloc`, `Chi2Test` is the harness: it draws samples, histograms them,
//!   integrates the pdf per cell and decides, so users can test their own warps the way the
//!   crate tests its own (see `Chi2Test::run` for an example).
//!
//! A new domain (a region to histogram over) goes in `domain.rs` as an implementation of
//! [`Domain`]; its parameterization gets a test in `tests/chi2_domains.rs`.

pub mod domain;
#[cfg(feature = "alloc")]
mod harness;
mod stats;

pub use domain::{Disk, Domain, Interval, Lobe, SphericalZone, Triangle, UnitSquare};
#[cfg(feature = "alloc")]
pub use harness::{Chi2Failure, Chi2Report, Chi2Test};
pub use stats::{Chi2Outcome, chi2_survival, pearson_test, regularized_gamma_q, sidak_alpha};

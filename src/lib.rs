//! # vzorek
//!
//! A `#![no_std]`, allocation-free Monte Carlo and quasi-Monte Carlo sampling core for
//! renderers, game engines, WASM modules and embedded firmware.
//!
//! * **Fixed point is the native sample currency**: a sample in [0, 1) is a `u32` holding a
//!   0.32 fraction ([`fixed`]); radical inverses, scrambles and discrete CDFs are exact
//!   integer computations, and the `f32` view `(x >> 8) · 2⁻²⁴` is never 1.0.
//! * **Every sampling routine is a trio**: `sample_X(u)`, `pdf_X(x)` (in the measure the
//!   caller integrates against) and `invert_X(x)`, side by side in one file.
//! * **Total functions, typed errors**: constructors return [`Error`]; sampling calls accept
//!   every input (NaN → 0, out-of-range `u` clamped) and return finite values in their domain.
//! * **Bit-identical everywhere**: transcendental functions go through `libm`; no FMA, no
//!   platform intrinsics.
//!
//! ## Where each topic of the lecture lives
//!
//! | lecture topic | item |
//! |---|---|
//! | random numbers | [`rng::Pcg32`], [`fixed`] |
//!
//! ## Features
//!
//! | feature | default | what it adds |
//! |---|---|---|
//! | `alloc` | off | `Vec`-backed distribution storage, the χ² harness |
//! | `std` | off | implies `alloc` |
//! | `rand_core` | off | `Pcg32: rand_core::Rng`; any `rand_core::Rng` as a bit source |
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod brdf;
pub mod chi2;
pub mod continuous;
pub mod discrepancy;
pub mod distribution;
pub mod error;
pub mod estimate;
pub mod fixed;
pub mod frame;
pub mod qmc;
pub mod rng;
pub mod sampler;
pub mod stratify;
pub mod warp;

pub use error::Error;
pub use fixed::ONE_MINUS_EPSILON;

/// The README's code blocks, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

//! Estimators: running statistics, the plain Monte Carlo, stratified and control-variate
//! estimators, importance-sampling weights and the MIS heuristics.
//!
//! | estimator | item | variance per sample |
//! |---|---|---|
//! | plain MC, `(1/N) Σ f(Xᵢ)/p(Xᵢ)` | [`monte_carlo`], [`RunningStats`] (per RGB channel: [`RunningStats3`]), [`importance_weight`] | `Var[f/p]` |
//! | stratified, `Σ Vₖ m̄ₖ` | [`stratified`] | `Σ Vₖ² σₖ² / nₖ` ≤ plain MC's |
//! | control variate, `f̄ − β(ḡ − ∫g)` | [`ControlVariate`] | `Var f − 2β Cov + β² Var g` |
//! | MIS weights | [`balance_heuristic`], [`power_heuristic`] and their `_n` forms | — |
//! | resampled importance sampling, `f(Y) · Σw / (M p̂(Y))` | [`Reservoir`] (weighted reservoir sampling, merging, M-capping) | → `Var[f/p̂]·(∫p̂)²` as `M → ∞` (sampling ∝ `p̂`) |
//! | generalised RIS, `f(Y) · Σ mᵢ p̂ Wᵢ / p̂(Y)` | [`resampling_weight`], [`balance_mis_weight`], [`pairwise_mis_weight_canonical`], [`pairwise_mis_weight_neighbour`], [`support_mis_weight`] | unbiased or biased per combination: see [`resampling`] |
//!
//! The statistics are kept in `f64` (the values are sums of many `f32` contributions), and
//! merge exactly, so partial renders can be pooled. [`RunningStats3`] keeps them per colour
//! channel, for RGB estimates.
//!
//! ## `f32` and `f64`: which is meant where
//!
//! * **`f32`** is what a renderer's samples are: everything the samplers, warps,
//!   distributions and BRDFs return (directions, pdfs, BRDF values, `Vec3`s), and what the MIS
//!   heuristics take ([`power_heuristic`]`(f32, f32) -> f32`, as they combine those pdfs).
//! * **`f64`** is what accumulates: [`RunningStats::push`], [`monte_carlo`],
//!   [`importance_weight`], [`stratified`] and [`ControlVariate`] take and return `f64`, since
//!   a sum of 10⁶ `f32` values keeps only about 2 of its digits. Widen each sample once, where
//!   it enters the statistics (`stats.push(f64::from(x))`); [`RunningStats3::push`] takes the
//!   renderer's `Vec3` and widens each channel itself.
//!
//! A new estimator goes in its own file here, re-exported below with a row in the table
//! (its formula and its variance); its unbiasedness and variance claims get a fixed-seed
//! test in `tests/estimate.rs`.

mod control_variate;
mod mis;
pub mod resampling;
mod reservoir;
mod running;
mod stratified;

pub use control_variate::ControlVariate;
pub use mis::{balance_heuristic, balance_heuristic_n, power_heuristic, power_heuristic_n};
pub use resampling::{
    balance_mis_weight, pairwise_mis_weight_canonical, pairwise_mis_weight_neighbour,
    resampling_weight, support_mis_weight,
};
pub use reservoir::Reservoir;
pub use running::{Estimate, RunningStats, RunningStats3, importance_weight, monte_carlo};
pub use stratified::{stratified, stratified_value};

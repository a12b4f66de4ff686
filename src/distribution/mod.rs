//! Discrete and piecewise-constant distributions and environment maps, by CDF inversion.
//!
//! | type | what it samples | returns |
//! |---|---|---|
//! | [`Discrete1D`] | a bin `0..n` ∝ weights | [`DiscreteSample`] `{ index, pmf, reused }` |
//! | [`Discrete2D`] | a cell (column, row) ∝ weights: row by the marginal, column by the conditional | [`Discrete2DSample`] |
//! | [`PiecewiseConstant1D`] | `x ∈ [0, 1)` with a piecewise-constant density | `(x, pdf)` |
//! | [`PiecewiseConstant2D`] | `p ∈ [0, 1)²` with a piecewise-constant density | `(p, pdf)` |
//! | [`PiecewiseLinear1D`] | `x ∈ [0, 1)` with a density linear between vertex values | `(x, pdf)` |
//! | [`PiecewiseLinear2D`] | `p ∈ [0, 1)²` with a bilinearly interpolated density (Mitsuba's `Marginal2D`) | `(p, pdf)` |
//! | [`EnvMap`] | a direction ∝ a latitude–longitude map's luminance | [`EnvMapSample`] `{ direction, pdf, pixel }` |
//!
//! All of them are built from one table ([`Discrete1D`]'s): a `u32` 0.32 fixed-point CDF in
//! which every positive weight owns at least one code point and every zero weight none, so a
//! positive bin is always reachable and an empty one never sampled (an `f32` CDF, as in
//! `rand_distr::WeightedIndex<f32>`, loses bins whose weight vanishes against the running
//! sum). They are generic over where the words live ([`CdfStorage`]: `heapless::Vec<u32, N>`,
//! `&mut [u32]`, or `Vec<u32>` with feature `alloc`), build without allocating into storage
//! of [`storage_words`] (1D) or [`storage_words_2d`] (2D) words, and never allocate or panic
//! while sampling.
//!
//! Inversion (not an alias table) on purpose: it is monotone, so stratified and low-discrepancy
//! input points stay well distributed, every sample can be inverted back to its `u`
//! (`invert`), and the same table gives the pmf.
//!
//! **Adding a distribution.** Build it on [`Discrete1DInner`] or [`Discrete2DInner`] (as
//! [`PiecewiseConstant1D`] and [`EnvMap`] do) in its own file here, generic over
//! [`CdfStorage`], with `sample`/`sample_bits`, `pdf` (or `pmf`) and `invert` side by side.
//! Give it a row in the table above, a χ² or exact-pmf test in `tests/distribution_*.rs`,
//! and special inputs (NaN, `u = 1`, `u32::MAX`) in the same file.

mod build;
mod discrete1d;
mod discrete2d;
mod envmap;
mod grid;
mod piecewise;
mod piecewise_linear;
mod piecewise_linear_2d;
mod storage;
mod table;

pub use discrete1d::{
    Discrete1D, Discrete1DInner, Discrete1DOwned, Discrete1DView, DiscreteSample, storage_words,
};
pub use discrete2d::{
    Discrete2D, Discrete2DInner, Discrete2DOwned, Discrete2DSample, Discrete2DView,
    storage_words_2d,
};
pub use envmap::{
    EnvMap, EnvMapInner, EnvMapSample, EnvMapView, latlong_texel_direction, latlong_texel_position,
};
pub use piecewise::{
    PiecewiseConstant1D, PiecewiseConstant1DInner, PiecewiseConstant2D, PiecewiseConstant2DInner,
};
pub use piecewise_linear::{PiecewiseLinear1D, PiecewiseLinear1DInner, storage_words_linear};
pub use piecewise_linear_2d::{PiecewiseLinear2D, PiecewiseLinear2DInner, storage_words_linear_2d};
pub use storage::CdfStorage;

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
//! `&mut [u32]`, `Vec<u32>` with feature `alloc`, or a read-only `&[u32]` table that
//! `from_table` checks and loads), build without allocating into storage of
//! [`storage_words`] (1D) or [`storage_words_2d`] (2D) words, and never allocate or panic
//! while sampling.
//!
//! Inversion (not an alias table) on purpose: it is monotone, so stratified and low-discrepancy
//! input points stay well distributed, every sample can be inverted back to its `u`
//! (`invert`), and the same table gives the pmf.
//!
//! # Where a new distribution goes, and what it implements
//!
//! One file here, `src/distribution/<name>.rs`, holding one struct `Name<S: ?Sized>` generic
//! over its storage (`S:` [`CdfStorage`]) and built on the shared table ([`Discrete1D`] or
//! [`Discrete2D`] as a field, as [`PiecewiseConstant1D`] and [`EnvMap`] are, or the table
//! functions directly, as [`PiecewiseLinear1D`] is). Every distribution has the same parts,
//! in this order in its file:
//!
//! | part | form |
//! |---|---|
//! | companions | `NameOwned<const N: usize> = Name<heapless::Vec<u32, N>>` (owned, const capacity) and `NameView = Name<heapless::VecView<u32>>` (its unsized view; `as_view()`), and a `storage_words_*` function giving `N` |
//! | build (`S:` [`CdfStorageMut`]) | `new_in(…, storage)`, `new_owned(…)`, with feature `alloc` `from_weights` / `from_values` / `from_luminance` (a `Vec`), and `rebuild(…)` in place; errors in one `# Errors` list |
//! | load (any `S`, read-only `&[u32]` included) | `from_table(…, table)`: the words another build wrote, validated, so a corrupted table is an [`Error`](crate::Error), never a wrong sample; `table()` gives them back |
//! | sample | `sample(u)` (`f32`, clamped), `sample_bits(u)` (0.32 fixed point), `sample_index_bits(u)` (only the bin, cell or pixel) and `sample_index_and_reused_bits(u)` (it with the reused 0.32 fraction inside it) |
//! | evaluate and invert | `pdf` (or `pmf`/`pmf_bits`) and `invert` (or `invert_bits`), beside the samplers |
//!
//! The checks constructors share are in `validate.rs` (shapes, weights, capacities, table
//! invariants); the 2³² constants in [`crate::fixed`]. Give the new distribution a row in the
//! table at the top, a χ² or exact-pmf test in `tests/distribution_*.rs`, special inputs (NaN,
//! `u = 1`, `u32::MAX`) in the same file, and a fuzz target in `fuzz/fuzz_targets/`.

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
mod validate;

pub use discrete1d::{Discrete1D, Discrete1DOwned, Discrete1DView, DiscreteSample, storage_words};
pub use discrete2d::{
    Discrete2D, Discrete2DBuilder, Discrete2DOwned, Discrete2DSample, Discrete2DView, RowsMut,
    storage_words_2d,
};
pub use envmap::{
    EnvMap, EnvMapOwned, EnvMapSample, EnvMapView, MITSUBA_TO_WORLD, latlong_texel_direction,
    latlong_texel_position,
};
pub use piecewise::{
    PiecewiseConstant1D, PiecewiseConstant1DOwned, PiecewiseConstant1DView, PiecewiseConstant2D,
    PiecewiseConstant2DOwned, PiecewiseConstant2DView,
};
pub use piecewise_linear::{
    PiecewiseLinear1D, PiecewiseLinear1DOwned, PiecewiseLinear1DView, storage_words_linear,
};
pub use piecewise_linear_2d::{
    PiecewiseLinear2D, PiecewiseLinear2DOwned, PiecewiseLinear2DView, storage_words_linear_2d,
};
pub use storage::{CdfStorage, CdfStorageMut};

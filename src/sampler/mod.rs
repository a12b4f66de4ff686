//! Per-pixel sample streams: the [`Sampler`] trait, the pure [`SamplePattern`]s behind it,
//! and [`Stream`], the one implementation that joins them.
//!
//! # Design: pure patterns, one stateful layer
//!
//! Every sampler here is a pure function of `(pixel, index, dimension)` and its construction
//! parameters: a [`SamplePattern`], a small `Copy` value that threads share. Nothing depends
//! on the order in which values are requested, so a render split across threads or machines
//! produces the image a single thread would. The per-pixel-sample work is done once:
//! [`SamplePattern::key`] derives a key from (seed, pixel, index), and each dimension's value
//! comes from that key by one cheap step (one 32-bit hash, see `hash.rs`). This follows the
//! pass-by-value design of ASWF's OpenQMC, where a sampler is a small value keyed by pixel and
//! sample index and each further domain is derived from it.
//!
//! [`Stream<P>`] is the one [`Sampler`] implementation: it holds the pattern, the current key
//! and the dimension, which advances by one per [`Sampler::next_1d`], two per
//! [`Sampler::next_2d`] and four per [`Sampler::next_4d`]. Each sampler is a type alias,
//! e.g. [`Sobol`] = `Stream<SobolPattern>`.
//!
//! # Fixed point end to end
//!
//! Patterns return 0.32 fixed-point fractions (`u32`, see [`crate::fixed`]);
//! [`Sampler::next_bits`], [`Sampler::next_2d_bits`] and [`Sampler::next_4d_bits`] hand them
//! out unchanged, so a caller that feeds them to [`crate::distribution`]'s bit-level sampling
//! keeps every bit. [`Sampler::next_1d`] / [`Sampler::next_2d`] / [`Sampler::next_4d`] are the
//! `f32` view `(x >> 8) · 2⁻²⁴`, which is never 1.0.
//!
//! # The samplers
//!
//! | sampler | a request at dimension `d` | 4D request | past `samples_per_pixel` |
//! |---|---|---|---|
//! | [`Independent`] | `mix32` of the sample key and `d` per value | four such values | just more random samples |
//! | [`Stratified`] | `n` jittered strata (1D) or an `nx × ny` grid (2D), shuffled per pixel and `d` | two 2D grids | a new shuffle and jitter per round of `n` |
//! | [`LatinHypercube`] | one shuffled jittered stratum per coordinate (N-rooks) | four coordinates | as stratified |
//! | [`Halton`] | pixel-indexed global Halton, block-affine scrambled per tile and dimension | four dimensions | the global sequence continues |
//! | [`Hammersley`] | padded 2D Hammersley, shuffled and Owen-scrambled per pixel and `d` | two 2D sets | a new shuffle and scramble per round |
//! | [`Sobol`] | Sobol dimensions 0–1 (0 for 1D), index shuffled and Owen-scrambled per pixel and `d` | Sobol dimensions 0–3, one shuffle | the sequence continues (2³² points) |
//!
//! On smooth 2D integrands the RMSE over scrambles falls as about `N^-1.5` for [`Sobol`] and
//! [`Hammersley`] (fully scrambled (0, m, 2)-nets), `N^-1` for [`Stratified`] and [`Halton`],
//! and `N^-1/2` for [`Independent`] and [`LatinHypercube`] (which removes only the additive
//! part of the error); `examples/convergence.rs` draws it.
//!
//! ```
//! use glam::UVec2;
//! use vzorek::sampler::{Halton, Sampler};
//! let mut sampler = Halton::new(16, 7).unwrap();
//! sampler.start_pixel_sample(UVec2::new(3, 5), 2);
//! let film = sampler.next_2d(); // position inside pixel (3, 5)
//! let bounce = sampler.next_4d(); // BRDF 2D + light 2D
//! let u = sampler.next_1d();
//! assert!(film.x < 1.0 && bounce.w < 1.0 && u < 1.0);
//! // Order-independent: the same key gives the same value.
//! sampler.start_pixel_sample(UVec2::new(3, 5), 2);
//! assert_eq!(sampler.next_2d(), film);
//! ```
//!
//! # Adding a sampler
//!
//! A new sampler is one file here and one trait: a `Copy` pattern struct implementing
//! [`SamplePattern`] (`new` validates with `check_samples_per_pixel` and folds the seed with
//! `hash::fold_seed` and a salt of its own added to `hash::salt`; `key` does the
//! per-(pixel, index) work; `bits_1d` / `bits_2d` / `bits_4d` the per-dimension step), and
//! `pub type Name = Stream<NamePattern>;` re-exported below. Random bits come from `hash.rs`,
//! strata and jitter from `strata.rs`; no sampler file borrows from another. It gets a row in
//! the table above, a golden-vector entry (`examples/golden/src/sampler.rs`) and its
//! properties (range, order independence, stratification) in `tests/sampler.rs`.

use crate::fixed;
use glam::{UVec2, UVec4, Vec2, Vec4};

mod halton;
mod hammersley;
pub(crate) mod hash;
mod independent;
mod latin_hypercube;
mod sobol;
pub(crate) mod strata;
mod stratified;
mod stream;

pub use halton::{Halton, HaltonKey, HaltonPattern, HaltonScramble};
pub use hammersley::{Hammersley, HammersleyPattern};
pub use independent::{Independent, IndependentPattern};
pub use latin_hypercube::{LatinHypercube, LatinHypercubePattern};
pub use sobol::{Sobol, SobolPattern, sobol_2d, sobol_4d};
pub use stratified::{Stratified, StratifiedPattern};
pub use stream::Stream;

/// Which sample value: pixel, sample index within the pixel, and dimension.
///
/// A 1D value occupies one dimension, a 2D value two consecutive ones (`dimension` and
/// `dimension + 1`), a 4D value four.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct SampleKey {
    /// The pixel.
    pub pixel: UVec2,
    /// The sample index within the pixel (values past `samples_per_pixel` are allowed, and
    /// each sampler documents what they give).
    pub index: u32,
    /// The dimension of the sample vector.
    pub dimension: u32,
}

impl SampleKey {
    /// The key of dimension `dimension` of sample `index` in `pixel`.
    #[inline]
    pub const fn new(pixel: UVec2, index: u32, dimension: u32) -> SampleKey {
        SampleKey {
            pixel,
            index,
            dimension,
        }
    }

    /// The same sample, dimension `dimension`.
    #[inline]
    pub const fn with_dimension(self, dimension: u32) -> SampleKey {
        SampleKey { dimension, ..self }
    }
}

/// The order-independent core of a sampler: a pure function from (pixel, index, dimension)
/// to 0.32 fixed-point fractions, split so that the per-(pixel, index) work is done once.
///
/// `bits_2d(key, d)` occupies dimensions `d` and `d + 1`, `bits_4d` four (all wrapping at
/// 2³²). Every method accepts every input without panicking.
pub trait SamplePattern: Copy {
    /// What [`key`](SamplePattern::key) derives once per (pixel, index).
    type Key: Copy + core::fmt::Debug;

    /// The pattern for `samples_per_pixel` and `seed`.
    ///
    /// # Errors
    /// [`crate::Error::Invalid`] if `samples_per_pixel` is 0.
    fn new(samples_per_pixel: u32, seed: u64) -> Result<Self, crate::Error>;
    /// Samples per pixel the pattern is designed for.
    fn samples_per_pixel(&self) -> u32;
    /// The per-(pixel, index) key.
    fn key(&self, pixel: UVec2, index: u32) -> Self::Key;
    /// The 1D value at dimension `dimension` of `key`'s sample.
    fn bits_1d(&self, key: &Self::Key, dimension: u32) -> u32;
    /// The 2D value at dimensions `dimension`, `dimension + 1`.
    fn bits_2d(&self, key: &Self::Key, dimension: u32) -> UVec2;
    /// The 4D value at dimensions `dimension … dimension + 3`; by default two 2D values.
    #[inline]
    fn bits_4d(&self, key: &Self::Key, dimension: u32) -> UVec4 {
        let (a, b) = (
            self.bits_2d(key, dimension),
            self.bits_2d(key, dimension.wrapping_add(2)),
        );
        UVec4::new(a.x, a.y, b.x, b.y)
    }

    /// The 1D value at `key`: `bits_1d(&key(pixel, index), dimension)`.
    #[inline]
    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        self.bits_1d(&self.key(key.pixel, key.index), key.dimension)
    }
    /// The 2D value at `key` (dimensions `key.dimension` and `key.dimension + 1`).
    #[inline]
    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        self.bits_2d(&self.key(key.pixel, key.index), key.dimension)
    }
    /// The 4D value at `key` (dimensions `key.dimension … key.dimension + 3`).
    #[inline]
    fn sample_4d_bits(&self, key: SampleKey) -> UVec4 {
        self.bits_4d(&self.key(key.pixel, key.index), key.dimension)
    }
}

/// A per-pixel stream of sample values, as a renderer consumes them.
///
/// Call [`start_pixel_sample`](Sampler::start_pixel_sample) before each path; then every
/// [`next_1d`](Sampler::next_1d) uses one dimension and every [`next_2d`](Sampler::next_2d)
/// two. All values are in [0, 1), and depend only on (pixel, index, dimension) and the
/// sampler's construction parameters.
pub trait Sampler {
    /// The number of samples per pixel the sampler was built for.
    fn samples_per_pixel(&self) -> u32;
    /// Starts sample `index` of `pixel`, at dimension 0.
    fn start_pixel_sample(&mut self, pixel: UVec2, index: u32);
    /// The next dimension as a 0.32 fixed-point fraction.
    fn next_bits(&mut self) -> u32;
    /// The next two dimensions as 0.32 fixed-point fractions.
    fn next_2d_bits(&mut self) -> UVec2;
    /// The next four dimensions as 0.32 fixed-point fractions; by default two
    /// [`next_2d_bits`](Sampler::next_2d_bits). [`Sobol`] draws Sobol dimensions 0–3 here.
    #[inline]
    fn next_4d_bits(&mut self) -> UVec4 {
        let (a, b) = (self.next_2d_bits(), self.next_2d_bits());
        UVec4::new(a.x, a.y, b.x, b.y)
    }

    /// The next dimension as an `f32` in `[0, ONE_MINUS_EPSILON]`: `to_f32(next_bits())`.
    #[inline]
    fn next_1d(&mut self) -> f32 {
        fixed::to_f32(self.next_bits())
    }

    /// The next two dimensions as `f32`s in `[0, ONE_MINUS_EPSILON]`.
    #[inline]
    fn next_2d(&mut self) -> Vec2 {
        let bits = self.next_2d_bits();
        Vec2::new(fixed::to_f32(bits.x), fixed::to_f32(bits.y))
    }

    /// The next four dimensions as `f32`s in `[0, ONE_MINUS_EPSILON]`.
    #[inline]
    fn next_4d(&mut self) -> Vec4 {
        let bits = self.next_4d_bits();
        Vec4::new(
            fixed::to_f32(bits.x),
            fixed::to_f32(bits.y),
            fixed::to_f32(bits.z),
            fixed::to_f32(bits.w),
        )
    }
}

/// A borrowed sampler is a sampler, so generic code can take `&mut dyn Sampler` or `&mut S`.
impl<S: Sampler + ?Sized> Sampler for &mut S {
    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        (**self).samples_per_pixel()
    }
    #[inline]
    fn start_pixel_sample(&mut self, pixel: UVec2, index: u32) {
        (**self).start_pixel_sample(pixel, index)
    }
    #[inline]
    fn next_bits(&mut self) -> u32 {
        (**self).next_bits()
    }
    #[inline]
    fn next_2d_bits(&mut self) -> UVec2 {
        (**self).next_2d_bits()
    }
    #[inline]
    fn next_4d_bits(&mut self) -> UVec4 {
        (**self).next_4d_bits()
    }
}

/// With feature `alloc`, a boxed sampler (e.g. `Box<dyn Sampler + Send>` chosen at run time)
/// is a sampler.
#[cfg(feature = "alloc")]
impl<S: Sampler + ?Sized> Sampler for alloc::boxed::Box<S> {
    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        (**self).samples_per_pixel()
    }
    #[inline]
    fn start_pixel_sample(&mut self, pixel: UVec2, index: u32) {
        (**self).start_pixel_sample(pixel, index)
    }
    #[inline]
    fn next_bits(&mut self) -> u32 {
        (**self).next_bits()
    }
    #[inline]
    fn next_2d_bits(&mut self) -> UVec2 {
        (**self).next_2d_bits()
    }
    #[inline]
    fn next_4d_bits(&mut self) -> UVec4 {
        (**self).next_4d_bits()
    }
}

/// `samples_per_pixel = 0` is the one invalid parameter every sampler shares.
pub(crate) fn check_samples_per_pixel(samples_per_pixel: u32) -> Result<(), crate::Error> {
    if samples_per_pixel == 0 {
        Err(crate::Error::Invalid {
            what: "samples_per_pixel",
            reason: "must be at least 1",
        })
    } else {
        Ok(())
    }
}

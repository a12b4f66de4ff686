//! Per-pixel sample streams: the [`Sampler`] trait and its implementations.
//!
//! # Design: an order-independent core with a thin stateful layer
//!
//! Every sampler here is a pure function of a [`SampleKey`] `(pixel, index, dimension)` and
//! its construction parameters ([`SamplePattern`]): nothing depends on the order in which
//! values are requested, or on which other values were requested before. The same key gives
//! the same bits on every call, thread, machine and target, so a render can be split across
//! threads or machines and still produce the image a single thread would. This follows the
//! pass-by-value design of ASWF's OpenQMC, where a sampler is a small value keyed by pixel
//! and sample index, and each further dimension is derived from it rather than drawn from a
//! shared mutable stream.
//!
//! [`Sampler`] is the thin stateful layer renderers are written against: it holds the
//! current key and advances its `dimension` by one per [`Sampler::next_1d`] and by two per
//! [`Sampler::next_2d`].
//!
//! # Fixed point end to end
//!
//! The core returns 0.32 fixed-point fractions (`u32`, see [`crate::fixed`]);
//! [`Sampler::next_bits`] and [`Sampler::next_2d_bits`] hand them out unchanged, so a caller
//! that feeds them to [`crate::distribution`]'s bit-level sampling keeps every bit.
//! [`Sampler::next_1d`] / [`Sampler::next_2d`] are the `f32` view `(x >> 8) · 2⁻²⁴`, which is
//! never 1.0.
//!
//! # The samplers
//!
//! | sampler | 1D | 2D | past `samples_per_pixel` |
//! |---|---|---|---|
//! | [`Independent`] | PCG32 | PCG32 | just more random samples |
//! | [`Stratified`] | `n` jittered strata, shuffled per pixel and dimension | `nx × ny` jittered grid, shuffled | a new shuffle and jitter per round of `n` |
//! | [`LatinHypercube`] | as stratified | N-rooks: each coordinate shuffled on its own | as stratified |
//! | [`Halton`] | Owen-scrambled Halton, one global sequence over the pixel tile | the same, two primes | the global sequence continues |
//! | [`Hammersley`] | stratified | padded 2D Hammersley, shuffled per pixel and pair, Owen-scrambled | a new shuffle and scramble per round |
//! | [`Sobol`] | Owen-scrambled Sobol, index shuffled per pixel and dimension | padded 2D Sobol, the same | the sequence continues (2³² points) |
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
//! let lens = sampler.next_2d();
//! let u = sampler.next_1d();
//! assert!(film.x < 1.0 && lens.y < 1.0 && u < 1.0);
//! // Order-independent: the same key gives the same value.
//! sampler.start_pixel_sample(UVec2::new(3, 5), 2);
//! assert_eq!(sampler.next_2d(), film);
//! ```
//!
//! # Adding a sampler
//!
//! A new sampler goes in its own file here: a struct with a `key: SampleKey` field and a
//! `new(samples_per_pixel, seed) -> Result<_, Error>` constructor (validated with
//! `check_samples_per_pixel`), an implementation of [`SamplePattern`] that is a pure function
//! of the key (random bits from `hash_key` with a salt of its own in `salt`), and
//! `sampler_over_pattern!` for the [`Sampler`] layer. It gets a row in the table above and
//! its properties (range, order independence, stratification) in `tests/sampler.rs`.

use crate::fixed;
use glam::{UVec2, Vec2};

mod halton;
mod hammersley;
mod independent;
mod latin_hypercube;
mod sobol;
mod stratified;

pub use halton::{Halton, HaltonScramble};
pub use hammersley::Hammersley;
pub use independent::Independent;
pub use latin_hypercube::LatinHypercube;
pub use sobol::{Sobol, sobol_2d};
pub use stratified::Stratified;

/// Which sample value: pixel, sample index within the pixel, and dimension.
///
/// A 1D value occupies one dimension, a 2D value two consecutive ones (`dimension` and
/// `dimension + 1`).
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

/// The order-independent core of a sampler: a pure function from a [`SampleKey`] to 0.32
/// fixed-point fractions.
///
/// `sample_2d_bits(key)` occupies dimensions `key.dimension` and `key.dimension + 1`.
pub trait SamplePattern {
    /// Samples per pixel the pattern is designed for.
    fn samples_per_pixel(&self) -> u32;
    /// The 1D value at `key`, as a 0.32 fraction.
    fn sample_1d_bits(&self, key: SampleKey) -> u32;
    /// The 2D value at `key` (dimensions `key.dimension` and `key.dimension + 1`).
    fn sample_2d_bits(&self, key: SampleKey) -> UVec2;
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
}

/// Implements [`Sampler`] for a [`SamplePattern`] with a `key: SampleKey` field.
macro_rules! sampler_over_pattern {
    ($name:ty) => {
        impl $crate::sampler::Sampler for $name {
            #[inline]
            fn samples_per_pixel(&self) -> u32 {
                $crate::sampler::SamplePattern::samples_per_pixel(self)
            }
            #[inline]
            fn start_pixel_sample(&mut self, pixel: glam::UVec2, index: u32) {
                self.key = $crate::sampler::SampleKey::new(pixel, index, 0);
            }
            #[inline]
            fn next_bits(&mut self) -> u32 {
                let bits = $crate::sampler::SamplePattern::sample_1d_bits(self, self.key);
                self.key.dimension = self.key.dimension.wrapping_add(1);
                bits
            }
            #[inline]
            fn next_2d_bits(&mut self) -> glam::UVec2 {
                let bits = $crate::sampler::SamplePattern::sample_2d_bits(self, self.key);
                self.key.dimension = self.key.dimension.wrapping_add(2);
                bits
            }
        }
    };
}
pub(crate) use sampler_over_pattern;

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

/// The splitmix64 finaliser (Steele, Lea and Flood, *Fast Splittable Pseudorandom Number
/// Generators*, 2014, constants from Stafford's "Mix13"): a bijective 64-bit mixer whose
/// every output bit depends on every input bit.
#[inline]
pub(crate) const fn mix64(x: u64) -> u64 {
    let x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    let x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

/// A 64-bit hash of a seed, a domain-separating `salt`, a pixel and two more words (e.g.
/// dimension and round): chained [`mix64`], so `(a, b)` and `(b, a)` hash differently and
/// values drawn for different purposes (`salt`) are independent.
#[inline]
pub(crate) const fn hash_key(seed: u64, salt: u64, pixel: UVec2, a: u32, b: u32) -> u64 {
    let h = mix64(mix64(seed) ^ salt);
    let h = mix64(h ^ (pixel.x as u64 | (pixel.y as u64) << 32));
    mix64(h ^ (a as u64 | (b as u64) << 32))
}

/// Salts for [`hash_key`]: one per purpose, so no two purposes share random bits.
pub(crate) mod salt {
    /// PCG32 state of [`super::Independent`].
    pub const INDEPENDENT: u64 = 0x1d8e_4e27_c47d_124f;
    /// Stratum permutations (per pixel, dimension and round).
    pub const PERMUTATION: u64 = 0x6a09_e667_f3bc_c908;
    /// Jitter inside a stratum (per pixel, index and dimension).
    pub const JITTER: u64 = 0xbb67_ae85_84ca_a73b;
    /// Owen scrambles (per tile or pixel, dimension and round).
    pub const SCRAMBLE: u64 = 0x3c6e_f372_fe94_f82b;
    /// Index shuffle and scrambles of [`super::Sobol`] (per pixel and dimension).
    pub const SOBOL: u64 = 0xa54f_f53a_5f1d_36f1;
}

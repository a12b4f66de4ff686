//! Independent uniform random samples.

use super::hash::{dimension_hash, fold_seed, pixel_key, salt, sample_key};
use super::{SamplePattern, Stream, check_samples_per_pixel};
use crate::Error;
use glam::{UVec2, UVec4};

/// Independent uniform samples: [`Stream`] over [`IndependentPattern`].
///
/// ```
/// use vzorek::sampler::{Independent, Sampler};
/// assert!(Independent::new(0, 1).is_err());
/// let mut s = Independent::new(4, 1).unwrap();
/// s.start_pixel_sample(glam::UVec2::new(7, 9), 3);
/// let (a, b) = (s.next_1d(), s.next_1d());
/// assert!(a < 1.0 && b < 1.0 && a != b);
/// ```
pub type Independent = Stream<IndependentPattern>;

/// Independent uniform samples, counter-based: dimension `d` of sample `index` in `pixel` is
/// `mix32(q + d·0x9e3779b9)` with the sample key
/// `q = mix32(k ⊕ mix32(index))`, `k = mix32(s ⊕ x ⊕ rotl(y, 16))` and
/// `s = mix32(mix32(seed_hi ⊕ 0x1d8e4e27) ⊕ seed_lo)` (`mix32` = `lowbias32`, see `hash.rs`).
///
/// One hash per value and no state, so any dimension is as cheap as the next (the previous
/// PCG32 stream needed an `O(log d)` jump for the pure function). The error of an estimate
/// falls as `N^-1/2`: this is the baseline the other samplers are measured against. Every
/// index and dimension is valid; `samples_per_pixel` is only reported.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct IndependentPattern {
    samples_per_pixel: u32,
    seed: u32,
}

impl SamplePattern for IndependentPattern {
    /// The sample key `q`.
    type Key = u32;

    fn new(samples_per_pixel: u32, seed: u64) -> Result<IndependentPattern, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(IndependentPattern {
            samples_per_pixel,
            seed: fold_seed(seed, salt::INDEPENDENT),
        })
    }

    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    #[inline]
    fn key(&self, pixel: UVec2, index: u32) -> u32 {
        sample_key(pixel_key(self.seed, pixel), index)
    }

    #[inline]
    fn bits_1d(&self, key: &u32, dimension: u32) -> u32 {
        dimension_hash(*key, dimension)
    }

    #[inline]
    fn bits_2d(&self, key: &u32, dimension: u32) -> UVec2 {
        UVec2::new(
            dimension_hash(*key, dimension),
            dimension_hash(*key, dimension.wrapping_add(1)),
        )
    }

    #[inline]
    fn bits_4d(&self, key: &u32, dimension: u32) -> UVec4 {
        UVec4::new(
            dimension_hash(*key, dimension),
            dimension_hash(*key, dimension.wrapping_add(1)),
            dimension_hash(*key, dimension.wrapping_add(2)),
            dimension_hash(*key, dimension.wrapping_add(3)),
        )
    }
}

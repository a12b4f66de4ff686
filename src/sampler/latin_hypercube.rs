//! Latin hypercube (N-rooks) samples.

use super::hash::salt;
use super::strata::PaddedStrata;
use super::{SamplePattern, Stream};
use crate::Error;
use glam::{UVec2, UVec3, UVec4};

/// Latin hypercube (N-rooks) samples: [`Stream`] over [`LatinHypercubePattern`].
///
/// ```
/// use vzorek::sampler::{LatinHypercube, Sampler};
/// assert!(LatinHypercube::new(0, 1).is_err());
/// let mut s = LatinHypercube::new(8, 1).unwrap();
/// let (mut rows, mut columns) = ([0; 8], [0; 8]);
/// for i in 0..8 {
///     s.start_pixel_sample(glam::UVec2::new(4, 4), i);
///     let u = s.next_2d();
///     columns[(u.x * 8.0) as usize] += 1;
///     rows[(u.y * 8.0) as usize] += 1;
/// }
/// assert_eq!((rows, columns), ([1; 8], [1; 8]));
/// ```
pub type LatinHypercube = Stream<LatinHypercubePattern>;

/// Latin hypercube (N-rooks) samples: with `n = samples_per_pixel`, every dimension of a
/// pixel's `n` samples has exactly one sample in each of its `n` strata, each dimension with
/// its own permutation of strata and its own jitter.
///
/// Exactly, with the key `(p, j, w)` of `strata.rs`: dimension `d` is
/// `jittered(permute_below(w, n, dimension_hash(p, d)), n, dimension_hash(j, d))`; a 2D or 4D
/// request is that for each of its dimensions. In 2D this is the N-rooks pattern: one sample
/// in every row and every column of the `n × n` board, with `n` samples instead of a full
/// grid's `n²`. Past `samples_per_pixel`, each further round of `n` indices is another Latin
/// hypercube.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LatinHypercubePattern {
    padded: PaddedStrata,
}

impl SamplePattern for LatinHypercubePattern {
    /// `(p, j, w)` of `strata.rs`.
    type Key = UVec3;

    fn new(samples_per_pixel: u32, seed: u64) -> Result<LatinHypercubePattern, Error> {
        Ok(LatinHypercubePattern {
            padded: PaddedStrata::new(samples_per_pixel, seed, salt::PERMUTATION)?,
        })
    }

    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        self.padded.count()
    }

    #[inline]
    fn key(&self, pixel: UVec2, index: u32) -> UVec3 {
        self.padded.key(pixel, index)
    }

    #[inline]
    fn bits_1d(&self, key: &UVec3, dimension: u32) -> u32 {
        self.padded.jittered_1d(key, dimension)
    }

    #[inline]
    fn bits_2d(&self, key: &UVec3, dimension: u32) -> UVec2 {
        UVec2::new(
            self.bits_1d(key, dimension),
            self.bits_1d(key, dimension.wrapping_add(1)),
        )
    }

    #[inline]
    fn bits_4d(&self, key: &UVec3, dimension: u32) -> UVec4 {
        let (a, b) = (
            self.bits_2d(key, dimension),
            self.bits_2d(key, dimension.wrapping_add(2)),
        );
        UVec4::new(a.x, a.y, b.x, b.y)
    }
}

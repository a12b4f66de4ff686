//! [`Stream`]: the one [`Sampler`] implementation, over any [`SamplePattern`].

use super::{SampleKey, SamplePattern, Sampler};
use crate::Error;
use glam::{UVec2, UVec4};

/// A pattern's values as a renderer consumes them: [`Sampler`] for any [`SamplePattern`].
///
/// [`start_pixel_sample`](Sampler::start_pixel_sample) derives the pattern's per-(pixel,
/// index) key once ([`SamplePattern::key`]) and resets the dimension to 0; every
/// [`next_bits`](Sampler::next_bits) then asks the pattern for dimension `d` and advances `d`
/// by one, [`next_2d_bits`](Sampler::next_2d_bits) by two and
/// [`next_4d_bits`](Sampler::next_4d_bits) by four (wrapping at 2³²). So a stream's values are
/// the pattern's pure function of (pixel, index, dimension), in any order and on any thread.
///
/// `Stream` is a small `Copy` value: the pattern (a few words) plus its key and a counter.
/// Each sampler of this module is a `Stream` of its pattern, e.g.
/// [`Sobol`](super::Sobol) = `Stream<SobolPattern>`.
///
/// ```
/// use glam::UVec2;
/// use vzorek::sampler::{Sampler, Sobol, SamplePattern, SampleKey};
/// let mut s = Sobol::new(16, 3).unwrap();
/// s.start_pixel_sample(UVec2::new(4, 2), 5);
/// let first = s.next_2d_bits();
/// let second = s.next_4d_bits();
/// // The same values from the pure pattern, keyed by dimension.
/// let pattern = *s.pattern();
/// assert_eq!(pattern.sample_2d_bits(SampleKey::new(UVec2::new(4, 2), 5, 0)), first);
/// assert_eq!(pattern.sample_4d_bits(SampleKey::new(UVec2::new(4, 2), 5, 2)), second);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Stream<P: SamplePattern> {
    pattern: P,
    key: P::Key,
    dimension: u32,
}

impl<P: SamplePattern> Stream<P> {
    /// The pattern's sampler for `samples_per_pixel` and `seed` ([`SamplePattern::new`]).
    ///
    /// # Errors
    /// Those of [`SamplePattern::new`]: [`Error::Invalid`] if `samples_per_pixel` is 0.
    #[inline]
    pub fn new(samples_per_pixel: u32, seed: u64) -> Result<Stream<P>, Error> {
        P::new(samples_per_pixel, seed).map(Stream::from_pattern)
    }

    /// A stream over `pattern`, at pixel (0, 0), index 0, dimension 0.
    #[inline]
    pub fn from_pattern(pattern: P) -> Stream<P> {
        Stream {
            key: pattern.key(UVec2::ZERO, 0),
            pattern,
            dimension: 0,
        }
    }

    /// The pattern: a pure function of (pixel, index, dimension).
    #[inline]
    pub fn pattern(&self) -> &P {
        &self.pattern
    }

    /// The dimension the next request starts at.
    #[inline]
    pub fn dimension(&self) -> u32 {
        self.dimension
    }

    /// The pure 1D value at `key` (the same as the stream's, whatever its state).
    #[inline]
    pub fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        self.pattern.sample_1d_bits(key)
    }

    /// The pure 2D value at `key` (dimensions `key.dimension` and the next).
    #[inline]
    pub fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        self.pattern.sample_2d_bits(key)
    }

    /// The pure 4D value at `key` (dimensions `key.dimension` to `key.dimension + 3`).
    #[inline]
    pub fn sample_4d_bits(&self, key: SampleKey) -> UVec4 {
        self.pattern.sample_4d_bits(key)
    }
}

impl<P: SamplePattern> Sampler for Stream<P> {
    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        self.pattern.samples_per_pixel()
    }

    #[inline]
    fn start_pixel_sample(&mut self, pixel: UVec2, index: u32) {
        self.key = self.pattern.key(pixel, index);
        self.dimension = 0;
    }

    #[inline]
    fn next_bits(&mut self) -> u32 {
        let bits = self.pattern.bits_1d(&self.key, self.dimension);
        self.dimension = self.dimension.wrapping_add(1);
        bits
    }

    #[inline]
    fn next_2d_bits(&mut self) -> UVec2 {
        let bits = self.pattern.bits_2d(&self.key, self.dimension);
        self.dimension = self.dimension.wrapping_add(2);
        bits
    }

    #[inline]
    fn next_4d_bits(&mut self) -> UVec4 {
        let bits = self.pattern.bits_4d(&self.key, self.dimension);
        self.dimension = self.dimension.wrapping_add(4);
        bits
    }
}

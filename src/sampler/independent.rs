//! Independent uniform random samples.

use super::{SampleKey, SamplePattern, Sampler, check_samples_per_pixel, hash_key, salt};
use crate::Error;
use crate::rng::Pcg32;
use glam::UVec2;

/// Independent uniform samples: dimension `d` of sample `index` in `pixel` is output `d` of
/// a PCG32 generator seeded from a hash of `(seed, pixel, index)`.
///
/// The stateful [`Sampler`] steps that generator; [`SamplePattern::sample_1d_bits`] jumps to
/// output `d` with [`Pcg32::advance`] (O(log d)), so both give the same values. The error of
/// an estimate falls as `N^-1/2`: this is the baseline the other samplers are measured
/// against. Every index is valid; `samples_per_pixel` is only reported.
///
/// ```
/// use vzorek::sampler::{Independent, Sampler};
/// let mut s = Independent::new(4, 1).unwrap();
/// s.start_pixel_sample(glam::UVec2::new(0, 0), 3);
/// let u = s.next_2d();
/// assert!(u.x < 1.0 && u.y < 1.0);
/// ```
#[derive(Debug, Clone)]
pub struct Independent {
    samples_per_pixel: u32,
    seed: u64,
    rng: Pcg32,
}

/// The PCG32 stream every `Independent` generator uses; the key goes into the state.
const STREAM: u64 = 0x5851_f42d_4c95_7f2d;

impl Independent {
    /// An independent sampler: every value is the output of a PCG32 stream seeded by a hash
    /// of `(seed, pixel, index)`, advanced to the dimension, so values are independent and
    /// uniform on the 2²⁴ `f32` fractions of [0, 1).
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0.
    ///
    /// ```
    /// use vzorek::sampler::{Independent, Sampler};
    /// assert!(Independent::new(0, 1).is_err());
    /// let mut s = Independent::new(4, 1).unwrap();
    /// s.start_pixel_sample(glam::UVec2::new(7, 9), 3);
    /// let (a, b) = (s.next_1d(), s.next_1d());
    /// assert!(a < 1.0 && b < 1.0 && a != b);
    /// ```
    pub fn new(samples_per_pixel: u32, seed: u64) -> Result<Independent, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(Independent {
            samples_per_pixel,
            seed,
            rng: Self::generator(seed, UVec2::ZERO, 0),
        })
    }

    #[inline]
    fn generator(seed: u64, pixel: UVec2, index: u32) -> Pcg32 {
        Pcg32::new(hash_key(seed, salt::INDEPENDENT, pixel, index, 0), STREAM)
    }

    fn generator_at(&self, key: SampleKey) -> Pcg32 {
        let mut rng = Self::generator(self.seed, key.pixel, key.index);
        rng.advance(key.dimension as u64);
        rng
    }
}

impl SamplePattern for Independent {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        self.generator_at(key).next_u32()
    }

    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        let mut rng = self.generator_at(key);
        let x = rng.next_u32();
        UVec2::new(x, rng.next_u32())
    }
}

impl Sampler for Independent {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    fn start_pixel_sample(&mut self, pixel: UVec2, index: u32) {
        self.rng = Self::generator(self.seed, pixel, index);
    }

    #[inline]
    fn next_bits(&mut self) -> u32 {
        self.rng.next_u32()
    }

    #[inline]
    fn next_2d_bits(&mut self) -> UVec2 {
        let x = self.rng.next_u32();
        UVec2::new(x, self.rng.next_u32())
    }
}

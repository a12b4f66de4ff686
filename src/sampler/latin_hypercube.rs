//! Latin hypercube (N-rooks) samples.

use super::stratified::{jitter_of, stratum_of};
use super::{SampleKey, SamplePattern, check_samples_per_pixel};
use crate::Error;
use crate::stratify::jittered;
use glam::UVec2;

/// Latin hypercube (N-rooks) samples: with `n = samples_per_pixel`, every dimension of a
/// pixel's `n` samples has exactly one sample in each of its `n` strata, each dimension with
/// its own permutation of strata (drawn per pixel and dimension) and its own jitter.
///
/// In 2D this is the lecture's N-rooks pattern: one sample in every row and every column of
/// the `n × n` board, with `n` samples instead of a full grid's `n²`. Past
/// `samples_per_pixel`, each further round of `n` indices is another Latin hypercube.
///
/// ```
/// use vzorek::sampler::{LatinHypercube, Sampler};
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
#[derive(Debug, Clone)]
pub struct LatinHypercube {
    samples_per_pixel: u32,
    seed: u64,
    key: SampleKey,
}

impl LatinHypercube {
    /// A Latin hypercube sampler: each coordinate of each dimension is one jittered sample
    /// in each of `samples_per_pixel` strata, shuffled on its own.
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0.
    ///
    /// ```
    /// use vzorek::sampler::{LatinHypercube, Sampler};
    /// assert!(LatinHypercube::new(0, 1).is_err());
    /// let mut s = LatinHypercube::new(4, 1).unwrap();
    /// let (mut xs, mut ys) = (Vec::new(), Vec::new());
    /// for i in 0..4 {
    ///     s.start_pixel_sample(glam::UVec2::ZERO, i);
    ///     let p = s.next_2d();
    ///     xs.push((p.x * 4.0) as u32);
    ///     ys.push((p.y * 4.0) as u32);
    /// }
    /// xs.sort();
    /// ys.sort();
    /// assert_eq!((xs, ys), (vec![0, 1, 2, 3], vec![0, 1, 2, 3])); // N rooks
    /// ```
    pub fn new(samples_per_pixel: u32, seed: u64) -> Result<LatinHypercube, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(LatinHypercube {
            samples_per_pixel,
            seed,
            key: SampleKey::default(),
        })
    }
}

impl SamplePattern for LatinHypercube {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        let stratum = stratum_of(self.seed, self.samples_per_pixel, key);
        jittered(
            stratum,
            self.samples_per_pixel,
            jitter_of(self.seed, key) as u32,
        )
    }

    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        let next = key.with_dimension(key.dimension.wrapping_add(1));
        UVec2::new(self.sample_1d_bits(key), self.sample_1d_bits(next))
    }
}

super::sampler_over_pattern!(LatinHypercube);

//! Padded 2D Hammersley sets.

use super::stratified::{jitter_of, stratum_of};
use super::{SampleKey, SamplePattern, check_samples_per_pixel, hash_key, salt};
use crate::Error;
use crate::qmc::{owen_scramble_base2, radical_inverse};
use crate::stratify::jittered;
use glam::UVec2;

/// The lecture's "padded Hammersley": every 2D dimension pair of a pixel's
/// `n = samples_per_pixel` samples is a randomised 2D Hammersley set
/// `{(j/n, Φ₂(j)) : j < n}`, and the pairs are decorrelated by a shuffle per (pixel, pair).
///
/// Sample `index` of a pixel takes Hammersley point `j = π(index)` of each pair, with `π`
/// drawn per (pixel, dimension) as in [`crate::sampler::Stratified`]. The point is
/// randomised without losing its structure: `x` is jittered inside its column `[j/n, (j+1)/n)`,
/// and `y = Φ₂(j)` is Owen-scrambled ([`crate::qmc::owen_scramble_base2`], seed per pixel and
/// pair); for `n = 2^m`, `x` is Owen-scrambled too (columns map onto columns). So every
/// column holds one point, and for `n = 2^m` the set is a fully Owen-scrambled (0, m, 2)-net
/// in base 2 (RMSE ~ `N^-1.5` on smooth integrands, against `N^-1` with jitter alone), while
/// each point is uniformly distributed, which makes estimates unbiased. 1D dimensions are
/// stratified into `n` strata.
///
/// Past `samples_per_pixel`, each round of `n` indices is another padded set with its own
/// shuffles and scrambles.
///
/// ```
/// use vzorek::sampler::{Hammersley, Sampler};
/// let mut s = Hammersley::new(16, 9).unwrap();
/// let mut quadrants = [0; 4];
/// for i in 0..16 {
///     s.start_pixel_sample(glam::UVec2::new(0, 7), i);
///     let u = s.next_2d();
///     quadrants[(u.y * 2.0) as usize * 2 + (u.x * 2.0) as usize] += 1;
/// }
/// assert_eq!(quadrants, [4; 4]);
/// ```
#[derive(Debug, Clone)]
pub struct Hammersley {
    samples_per_pixel: u32,
    seed: u64,
    key: SampleKey,
}

impl Hammersley {
    /// A padded Hammersley sampler: 2D pairs are the `samples_per_pixel`-point Hammersley set
    /// `(i/n, Φ₂(i))` (jittered in x, Owen-scrambled), shuffled per pixel and pair.
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0.
    ///
    /// ```
    /// use vzorek::sampler::{Hammersley, Sampler};
    /// assert!(Hammersley::new(0, 1).is_err());
    /// let mut s = Hammersley::new(16, 1).unwrap();
    /// let mut columns: Vec<u32> = (0..16)
    ///     .map(|i| { s.start_pixel_sample(glam::UVec2::ZERO, i); (s.next_2d().x * 16.0) as u32 })
    ///     .collect();
    /// columns.sort();
    /// assert_eq!(columns, (0..16).collect::<Vec<_>>()); // one point per column
    /// ```
    pub fn new(samples_per_pixel: u32, seed: u64) -> Result<Hammersley, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(Hammersley {
            samples_per_pixel,
            seed,
            key: SampleKey::default(),
        })
    }
}

impl SamplePattern for Hammersley {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        let count = self.samples_per_pixel;
        let stratum = stratum_of(self.seed, count, key);
        jittered(stratum, count, jitter_of(self.seed, key) as u32)
    }

    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        let count = self.samples_per_pixel;
        let point = stratum_of(self.seed, count, key);
        let round = key.index / count;
        let scramble = hash_key(self.seed, salt::SCRAMBLE, key.pixel, key.dimension, round);
        let jittered_x = jittered(point, count, jitter_of(self.seed, key) as u32);
        // For n = 2^m the column index is the leading m bits of x, so an Owen scramble of x
        // moves whole columns onto columns and keeps one point in each: the pair becomes a
        // fully scrambled (0, m, 2)-net. Other n keep the jittered columns.
        let x = if count.is_power_of_two() {
            owen_scramble_base2(jittered_x, scramble as u32)
        } else {
            jittered_x
        };
        let y = owen_scramble_base2(radical_inverse(2, point as u64), (scramble >> 32) as u32);
        UVec2::new(x, y)
    }
}

super::sampler_over_pattern!(Hammersley);

//! Jittered stratified samples, shuffled per pixel and dimension.

use super::{SampleKey, SamplePattern, check_samples_per_pixel, hash_key, salt};
use crate::Error;
use crate::qmc::permute;
use crate::stratify::{CENTRE_JITTER, jittered};
use glam::UVec2;

/// Stratified samples: for `n = samples_per_pixel`, each 1D dimension splits [0, 1) into `n`
/// strata and each 2D dimension pair splits [0, 1)² into an `nx × ny = n` grid (`nx` the
/// largest divisor of `n` not above `√n`); sample `index` of a pixel takes stratum
/// `π(index)` with one jittered point in it.
///
/// The permutation `π` (Kensler's hash-based permutation, [`crate::qmc::permute`]) is drawn
/// per (pixel, dimension), so dimensions decorrelate: without it, sample `i` would sit in
/// stratum `i` of every dimension and the dimensions would be perfectly correlated. The
/// jitter is a hash of (seed, pixel, index, dimension), the point is computed in fixed point
/// with [`jittered`], and so it can never be 1.0 (PBRT-v4's and Mitsuba 3's
/// `(stratum + jitter) / n` in `f32` can).
///
/// Past `samples_per_pixel`, indices `k·n .. (k+1)·n` form round `k`: another stratified set
/// with its own permutations and jitter.
///
/// A prime `n` has the grid `1 × n`: stratified in y only. Prefer a `samples_per_pixel` with
/// close factors (a square, or a power of two) for 2D stratification.
///
/// ```
/// use vzorek::sampler::{Sampler, Stratified};
/// let mut s = Stratified::new(16, 3).unwrap();
/// assert_eq!(s.grid(), glam::UVec2::new(4, 4));
/// let mut cells = [0u32; 16];
/// for i in 0..16 {
///     s.start_pixel_sample(glam::UVec2::new(1, 2), i);
///     let u = s.next_2d();
///     cells[(u.y * 4.0) as usize * 4 + (u.x * 4.0) as usize] += 1;
/// }
/// assert!(cells.iter().all(|&c| c == 1)); // one sample in each cell
/// ```
#[derive(Debug, Clone)]
pub struct Stratified {
    samples_per_pixel: u32,
    seed: u64,
    grid: UVec2,
    jitter: bool,
    key: SampleKey,
}

impl Stratified {
    /// A jittered stratified sampler of `samples_per_pixel = n` strata per dimension (`nx ×
    /// ny = n` cells per 2D pair, see [`Stratified::grid`]).
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0.
    ///
    /// ```
    /// use vzorek::sampler::{Sampler, Stratified};
    /// assert!(Stratified::new(0, 1).is_err());
    /// let mut s = Stratified::new(8, 1).unwrap();
    /// let mut strata: Vec<u32> = (0..8)
    ///     .map(|i| { s.start_pixel_sample(glam::UVec2::ZERO, i); (s.next_1d() * 8.0) as u32 })
    ///     .collect();
    /// strata.sort();
    /// assert_eq!(strata, [0, 1, 2, 3, 4, 5, 6, 7]); // one sample per stratum
    /// ```
    pub fn new(samples_per_pixel: u32, seed: u64) -> Result<Stratified, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        let nx = closest_factor_below_root(samples_per_pixel);
        Ok(Stratified {
            samples_per_pixel,
            seed,
            grid: UVec2::new(nx, samples_per_pixel / nx),
            jitter: true,
            key: SampleKey::default(),
        })
    }

    /// The same sampler with jitter on (the default) or off (stratum centres).
    pub fn with_jitter(self, jitter: bool) -> Stratified {
        Stratified { jitter, ..self }
    }

    /// The 2D grid `(nx, ny)`, `nx · ny = samples_per_pixel`.
    pub fn grid(&self) -> UVec2 {
        self.grid
    }

    fn stratum(&self, key: SampleKey) -> u32 {
        stratum_of(self.seed, self.samples_per_pixel, key)
    }

    fn jitter_bits(&self, key: SampleKey) -> u64 {
        if self.jitter {
            jitter_of(self.seed, key)
        } else {
            (CENTRE_JITTER as u64) << 32 | CENTRE_JITTER as u64
        }
    }
}

/// The stratum of `key` among `count`: `π(index mod count)` with a permutation drawn from
/// (seed, pixel, dimension, round = index / count).
pub(crate) fn stratum_of(seed: u64, count: u32, key: SampleKey) -> u32 {
    let (round, within) = (key.index / count, key.index % count);
    let permutation_seed = hash_key(seed, salt::PERMUTATION, key.pixel, key.dimension, round);
    permute(within, count, (permutation_seed >> 32) as u32)
}

/// 64 random bits for the jitter of `key` (low word for x / 1D, high word for y).
pub(crate) fn jitter_of(seed: u64, key: SampleKey) -> u64 {
    hash_key(seed, salt::JITTER, key.pixel, key.index, key.dimension)
}

/// The largest divisor of `n` that is at most `√n`.
fn closest_factor_below_root(n: u32) -> u32 {
    let mut root = libm::sqrt(n as f64) as u32;
    while root > 1 && (root as u64 * root as u64) > n as u64 {
        root -= 1;
    }
    (1..=root.max(1))
        .rev()
        .find(|d| n.is_multiple_of(*d))
        .unwrap_or(1)
}

impl SamplePattern for Stratified {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        jittered(
            self.stratum(key),
            self.samples_per_pixel,
            self.jitter_bits(key) as u32,
        )
    }

    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        let stratum = self.stratum(key);
        let jitter = self.jitter_bits(key);
        let cell = UVec2::new(stratum % self.grid.x, stratum / self.grid.x);
        UVec2::new(
            jittered(cell.x, self.grid.x, jitter as u32),
            jittered(cell.y, self.grid.y, (jitter >> 32) as u32),
        )
    }
}

super::sampler_over_pattern!(Stratified);

#[cfg(test)]
mod tests {
    use super::closest_factor_below_root;

    #[test]
    fn grid_factor_is_the_largest_divisor_below_the_root() {
        let cases = [
            (1, 1),
            (2, 1),
            (4, 2),
            (12, 3),
            (16, 4),
            (17, 1),
            (128, 8),
            (1 << 20, 1024),
        ];
        for (n, factor) in cases {
            assert_eq!(closest_factor_below_root(n), factor, "n = {n}");
        }
        assert_eq!(closest_factor_below_root(u32::MAX), 65_535);
    }
}

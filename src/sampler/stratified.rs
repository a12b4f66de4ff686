//! Jittered stratified samples, shuffled per pixel and dimension.

use super::hash::{dimension_hash, salt};
use super::strata::{PaddedStrata, Strata};
use super::{SamplePattern, Stream};
use crate::Error;
use crate::stratify::CENTRE_JITTER;
use glam::{UVec2, UVec3};

/// Jittered stratified samples: [`Stream`] over [`StratifiedPattern`].
///
/// ```
/// use vzorek::sampler::{Sampler, Stratified};
/// assert!(Stratified::new(0, 1).is_err());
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
pub type Stratified = Stream<StratifiedPattern>;

/// Stratified samples: for `n = samples_per_pixel`, each 1D request splits [0, 1) into `n`
/// strata and each 2D request splits [0, 1)² into an `nx × ny = n` grid (`nx` the largest
/// divisor of `n` not above `√n`, cell `c` at column `c mod nx`, row `c / nx`); sample
/// `index` of a pixel takes stratum `π(index mod n)` with one jittered point in it.
///
/// Exactly, with the key `(p, j, w)` of `strata.rs` (`w = index mod n`): the request at
/// dimension `d` takes stratum `permute_below(w, n, dimension_hash(p, d))` (a keyed
/// permutation drawn per pixel, dimension and round `index / n`, so dimensions decorrelate)
/// and jitters coordinate `e` (`e = d`, and `d + 1` for y) by `dimension_hash(j, e)`, placed in
/// fixed point by [`crate::stratify::jittered`]'s formula, so it can never be 1.0 (PBRT-v4's
/// and Mitsuba 3's `(stratum + jitter) / n` in `f32` can). A 4D request is two 2D requests,
/// at `d` and `d + 2`.
///
/// Past `samples_per_pixel`, indices `r·n .. (r+1)·n` form round `r`: another stratified set
/// with its own permutations and jitter. A prime `n` has the grid `1 × n`: stratified in y
/// only; prefer a square or a power of two.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StratifiedPattern {
    padded: PaddedStrata,
    columns: Strata,
    rows: Strata,
    jitter: bool,
}

impl Stratified {
    /// The same sampler with jitter on (the default) or off (stratum centres).
    pub fn with_jitter(self, jitter: bool) -> Stratified {
        Stream::from_pattern(StratifiedPattern {
            jitter,
            ..*self.pattern()
        })
    }

    /// The 2D grid `(nx, ny)`, `nx · ny = samples_per_pixel`.
    pub fn grid(&self) -> UVec2 {
        let p = self.pattern();
        UVec2::new(p.columns.count(), p.rows.count())
    }
}

impl StratifiedPattern {
    #[inline(always)]
    fn jitter_bits(&self, key: &UVec3, dimension: u32) -> u32 {
        if self.jitter {
            dimension_hash(key.y, dimension)
        } else {
            CENTRE_JITTER
        }
    }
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

impl SamplePattern for StratifiedPattern {
    /// `(p, j, w)` of `strata.rs`.
    type Key = UVec3;

    fn new(samples_per_pixel: u32, seed: u64) -> Result<StratifiedPattern, Error> {
        let padded = PaddedStrata::new(samples_per_pixel, seed, salt::PERMUTATION)?;
        let nx = closest_factor_below_root(samples_per_pixel);
        Ok(StratifiedPattern {
            padded,
            columns: Strata::new(nx),
            rows: Strata::new(samples_per_pixel / nx),
            jitter: true,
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
        let stratum = self.padded.stratum(key, dimension);
        self.padded
            .strata
            .jittered(stratum, self.jitter_bits(key, dimension))
    }

    #[inline]
    fn bits_2d(&self, key: &UVec3, dimension: u32) -> UVec2 {
        let (row, column) = self.columns.split(self.padded.stratum(key, dimension));
        UVec2::new(
            self.columns
                .jittered(column, self.jitter_bits(key, dimension)),
            self.rows
                .jittered(row, self.jitter_bits(key, dimension.wrapping_add(1))),
        )
    }
}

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

//! Padded 2D Hammersley sets.

use super::hash::{dimension_hash, salt};
use super::strata::PaddedStrata;
use super::{SamplePattern, Stream};
use crate::Error;
use crate::qmc::{mix32, owen_scramble_reversed};
use glam::{UVec2, UVec3};

/// Padded 2D Hammersley sets: [`Stream`] over [`HammersleyPattern`].
///
/// ```
/// use vzorek::sampler::{Hammersley, Sampler};
/// assert!(Hammersley::new(0, 1).is_err());
/// let mut s = Hammersley::new(16, 9).unwrap();
/// let mut quadrants = [0; 4];
/// for i in 0..16 {
///     s.start_pixel_sample(glam::UVec2::new(0, 7), i);
///     let u = s.next_2d();
///     quadrants[(u.y * 2.0) as usize * 2 + (u.x * 2.0) as usize] += 1;
/// }
/// assert_eq!(quadrants, [4; 4]);
/// ```
pub type Hammersley = Stream<HammersleyPattern>;

/// The padded Hammersley of Křivánek's notes: every 2D request of a pixel's
/// `n = samples_per_pixel` samples is a randomised 2D Hammersley set
/// `{(j/n, Φ₂(j)) : j < n}`, and the requests are decorrelated by a shuffle per (pixel, d).
///
/// Exactly, with the key `(p, j, w)` of `strata.rs`: the 2D request at dimension `d` takes
/// point `t = permute_below(w, n, h)`, `h = dimension_hash(p, d)`, with `σ = mix32(h ⊕
/// 0x3c6ef372)`; `x = jittered(t, n, dimension_hash(j, d))` (one point per column
/// `[t/n, (t+1)/n)`), Owen-scrambled as `rev(LK(rev(x), σ))` when `n = 2^m` (columns map onto
/// columns); `y = rev(LK(t, rotr(σ, 16)))`, the Owen scramble of `Φ₂(t)` (whose reversal is
/// `t`), `LK` = [`crate::qmc::owen_scramble_reversed`]. So every column holds one point, and
/// for `n = 2^m` the set is a fully Owen-scrambled (0, m, 2)-net in base 2 (RMSE ~ `N^-1.5`
/// on smooth integrands), each point uniformly distributed. 1D requests are stratified into
/// `n` jittered strata (`x` above, unscrambled); a 4D request is two 2D requests.
///
/// Past `samples_per_pixel`, each round of `n` indices is another padded set with its own
/// shuffles and scrambles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HammersleyPattern {
    padded: PaddedStrata,
}

impl SamplePattern for HammersleyPattern {
    /// `(p, j, w)` of `strata.rs`.
    type Key = UVec3;

    fn new(samples_per_pixel: u32, seed: u64) -> Result<HammersleyPattern, Error> {
        Ok(HammersleyPattern {
            padded: PaddedStrata::new(samples_per_pixel, seed, salt::SCRAMBLE)?,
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
        let h = dimension_hash(key.x, dimension);
        let point = self.padded.strata.permute(key.z, h);
        let scramble = mix32(h ^ salt::SCRAMBLE);
        let jittered_x = self.padded.jittered_1d(key, dimension);
        // For n = 2^m the column index is the leading m bits of x, so an Owen scramble of x
        // moves whole columns onto columns and keeps one point in each. Other n keep the
        // jittered columns.
        let x = if self.padded.count().is_power_of_two() {
            owen_scramble_reversed(jittered_x.reverse_bits(), scramble).reverse_bits()
        } else {
            jittered_x
        };
        let y = owen_scramble_reversed(point, scramble.rotate_right(16)).reverse_bits();
        UVec2::new(x, y)
    }
}

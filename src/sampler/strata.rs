//! Strata of [0, 1) for the stratified family ([`super::Stratified`],
//! [`super::LatinHypercube`], [`super::Hammersley`]): which stratum a sample takes (a keyed
//! permutation) and where inside it (exact fixed-point jitter), without a runtime division.

use super::check_samples_per_pixel;
use super::hash::{dimension_hash, fold_seed, pixel_key, salt, sample_key};
use crate::Error;
use crate::qmc::owen_scramble_reversed;
use glam::{UVec2, UVec3};

/// What every member of the stratified family shares: `n = samples_per_pixel` strata, the
/// pattern's folded seed, the key `(p, j, w)` of [`strata_key`], the stratum a request at
/// dimension `d` takes, `permute_below(w, n, dimension_hash(p, d))`, and the 1D value,
/// that stratum jittered by `dimension_hash(j, d)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct PaddedStrata {
    pub(crate) strata: Strata,
    seed: u32,
}

impl PaddedStrata {
    /// `samples_per_pixel` strata and `seed` folded with the member's `salt`.
    pub(crate) fn new(samples_per_pixel: u32, seed: u64, salt: u32) -> Result<PaddedStrata, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(PaddedStrata {
            strata: Strata::new(samples_per_pixel),
            seed: fold_seed(seed, salt),
        })
    }

    /// `n`, the samples per pixel.
    #[inline(always)]
    pub(crate) const fn count(&self) -> u32 {
        self.strata.count()
    }

    /// The key `(p, j, w)` of sample `index` of `pixel`.
    #[inline(always)]
    pub(crate) fn key(&self, pixel: UVec2, index: u32) -> UVec3 {
        strata_key(self.seed, &self.strata, pixel, index)
    }

    /// The stratum of a request at `dimension`: `permute_below(w, n, dimension_hash(p, d))`.
    #[inline(always)]
    pub(crate) fn stratum(&self, key: &UVec3, dimension: u32) -> u32 {
        self.strata.permute(key.z, dimension_hash(key.x, dimension))
    }

    /// The 1D value at `dimension`: its stratum jittered by `dimension_hash(j, d)`.
    #[inline(always)]
    pub(crate) fn jittered_1d(&self, key: &UVec3, dimension: u32) -> u32 {
        self.strata.jittered(
            self.stratum(key, dimension),
            dimension_hash(key.y, dimension),
        )
    }
}

/// The per-(pixel, index) key of the stratified family, `(p, j, w)`:
/// with `k = pixel_key(seed, pixel)` and `(round, w) = (index / n, index mod n)`,
/// `p = sample_key(k, round)` keys the stratum permutations (the same for the `n` samples of
/// a round), and `j = sample_key(k ⊕ 0xbb67ae85, index)` keys the jitter (one per sample).
#[inline]
pub(crate) fn strata_key(seed: u32, strata: &Strata, pixel: UVec2, index: u32) -> UVec3 {
    let k = pixel_key(seed, pixel);
    let (round, within) = strata.split(index);
    UVec3::new(
        sample_key(k, round),
        sample_key(k ^ salt::JITTER, index),
        within,
    )
}

/// `count` equal strata of [0, 1), with `⌊2⁶⁴ / count⌋` kept so that divisions by `count`
/// are a multiplication and one correction (exact for every `u64` dividend).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Strata {
    count: u32,
    /// `⌊(2⁶⁴ − 1) / count⌋`.
    reciprocal: u64,
}

impl Strata {
    /// `count ≥ 1` strata.
    pub(crate) const fn new(count: u32) -> Strata {
        let count = if count == 0 { 1 } else { count };
        Strata {
            count,
            reciprocal: u64::MAX / count as u64,
        }
    }

    /// The number of strata.
    #[inline(always)]
    pub(crate) const fn count(&self) -> u32 {
        self.count
    }

    /// `⌊a / count⌋`: the high word of `a · reciprocal` is the quotient or one less
    /// (`reciprocal ≥ 2⁶⁴/count − 1`), so one comparison corrects it.
    #[inline(always)]
    pub(crate) const fn divide(&self, a: u64) -> u64 {
        let q = ((a as u128 * self.reciprocal as u128) >> 64) as u64;
        if a - q * self.count as u64 >= self.count as u64 {
            q + 1
        } else {
            q
        }
    }

    /// `(index / count, index mod count)`: the round and the position within it.
    #[inline(always)]
    pub(crate) const fn split(&self, index: u32) -> (u32, u32) {
        let round = self.divide(index as u64) as u32;
        (round, index - round * self.count)
    }

    /// `stratify::jittered(stratum, count, jitter)` exactly: `lo + ⌊jitter · w / 2³²⌋` with
    /// `lo = ⌈stratum · 2³² / count⌉` and `w` the number of fractions in the stratum.
    #[inline(always)]
    pub(crate) const fn jittered(&self, stratum: u32, jitter: u32) -> u32 {
        let stratum = if stratum < self.count {
            stratum
        } else {
            self.count - 1
        };
        let lo = self.stratum_start(stratum as u64);
        let width = self.stratum_start(stratum as u64 + 1) - lo;
        (lo + ((jitter as u64 * width) >> 32)) as u32
    }

    /// `⌈stratum · 2³² / count⌉ = ⌊(stratum · 2³² + count − 1) / count⌋`.
    #[inline(always)]
    const fn stratum_start(&self, stratum: u64) -> u64 {
        self.divide((stratum << 32) + self.count as u64 - 1)
    }

    /// The stratum of position `within < count` under the permutation chosen by `seed` (a
    /// hash output): [`permute_below`]`(within, count, seed)`.
    #[inline(always)]
    pub(crate) const fn permute(&self, within: u32, seed: u32) -> u32 {
        permute_below(within, self.count, seed)
    }
}

/// A keyed permutation of `0..len` at `x < len` (`len ≥ 1`): cycle walking (A. Kensler,
/// *Correlated Multi-Jittered Sampling*, 2013) over the bijection of `k`-bit values
/// `y ↦ owen_scramble_reversed(y << (32 − k), seed) >> (32 − k)`, `2^k` the smallest power of
/// two `≥ len`. That map is a bijection (the Laine–Karras permutation fixes the low bits'
/// image, so the high `k` bits must differ), the walk restricted to `0..len` is a
/// permutation, and it takes fewer than two steps on average.
#[inline(always)]
pub(crate) const fn permute_below(x: u32, len: u32, seed: u32) -> u32 {
    if len <= 1 {
        return 0;
    }
    let shift = (len - 1).leading_zeros();
    let mut y = x;
    loop {
        y = owen_scramble_reversed(y << shift, seed) >> shift;
        if y < len {
            return y;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stratify::jittered;

    #[test]
    fn jitter_matches_stratify_jittered_exactly() {
        for count in [
            1u32,
            2,
            3,
            7,
            16,
            100,
            4096,
            1 << 31,
            u32::MAX - 1,
            u32::MAX,
        ] {
            let strata = Strata::new(count);
            for stratum in [0, 1, count / 2, count - 1, count, u32::MAX] {
                for jitter in [0, 1, 0x8000_0000, u32::MAX - 1, u32::MAX] {
                    assert_eq!(
                        strata.jittered(stratum, jitter),
                        jittered(stratum, count, jitter),
                        "count {count} stratum {stratum} jitter {jitter}"
                    );
                }
            }
        }
    }

    #[test]
    fn division_by_the_reciprocal_is_exact() {
        for count in [1u32, 3, 10, 255, 1 << 20, 0x7fff_ffff, u32::MAX] {
            let strata = Strata::new(count);
            for a in [
                0u64,
                1,
                count as u64,
                u64::MAX,
                u64::MAX - 1,
                0x1234_5678_9abc_def0,
            ] {
                assert_eq!(strata.divide(a), a / count as u64, "{a} / {count}");
            }
        }
    }

    #[test]
    fn keyed_permutations_are_bijections() {
        for len in [1u32, 2, 3, 5, 16, 17, 100, 1000] {
            for seed in [0u32, 1, 0xdead_beef] {
                let mut seen = [false; 1000];
                for x in 0..len {
                    let y = permute_below(x, len, seed);
                    assert!(y < len && !seen[y as usize], "len {len}");
                    seen[y as usize] = true;
                }
            }
        }
    }
}

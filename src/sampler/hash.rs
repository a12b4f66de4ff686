//! The samplers' hashing: how a seed, a pixel, a sample index and a dimension become random
//! bits, and the salts that keep each purpose's bits apart.
//!
//! Everything is 32-bit integer arithmetic (a WGSL shader has no `u64`): the 64-bit seed is
//! folded once, at construction, by [`fold_seed`]; [`pixel_key`] and [`sample_key`] are
//! computed once per `start_pixel_sample`; [`dimension_hash`] is the one hash per request.
//!
//! `mix32` is C. Wellons' `lowbias32` (found with his hash-prospector, 2018):
//! `x ^= x >> 16; x *= 0x7feb352d; x ^= x >> 15; x *= 0x846ca68b; x ^= x >> 16`, a bijection
//! of `u32` with low avalanche bias.

use crate::qmc::mix32;
use glam::UVec2;

/// The 32-bit golden-ratio constant `⌊2³² / φ⌋`, the Weyl step between dimensions.
pub(crate) const GOLDEN: u32 = 0x9e37_79b9;

/// `fold_seed(seed, salt) = mix32(mix32(hi ⊕ salt) ⊕ lo)` for the two 32-bit halves of `seed`:
/// every bit of the 64-bit seed reaches the 32-bit pattern seed, and each sampler's salt
/// gives it seeds of its own. (In WGSL: `seed.x = lo`, `seed.y = hi`.)
#[inline]
pub(crate) const fn fold_seed(seed: u64, salt: u32) -> u32 {
    mix32(mix32((seed >> 32) as u32 ^ salt) ^ seed as u32)
}

/// `pixel_key(s, pixel) = mix32(s ⊕ x ⊕ rotl(y, 16))`: the per-pixel key of a pattern seed,
/// one hash. Distinct for pixels with coordinates below 2¹⁶ (beyond, pixels may share a key,
/// as any 32-bit key must).
#[inline]
pub(crate) const fn pixel_key(pattern_seed: u32, pixel: UVec2) -> u32 {
    mix32(pattern_seed ^ pixel.x ^ pixel.y.rotate_left(16))
}

/// `sample_key(k, index) = mix32(k ⊕ mix32(index))`: a key per (pixel key, index), for the
/// randomisation that changes from sample to sample (jitter, independent values).
#[inline]
pub(crate) const fn sample_key(key: u32, index: u32) -> u32 {
    mix32(key ^ mix32(index))
}

/// `dimension_hash(k, d) = mix32(k + d·GOLDEN)`: the one hash of a request at dimension `d`.
#[inline(always)]
pub(crate) const fn dimension_hash(key: u32, dimension: u32) -> u32 {
    mix32(key.wrapping_add(dimension.wrapping_mul(GOLDEN)))
}

/// The salts of [`fold_seed`]: one per sampler, so no two samplers share random bits.
pub(crate) mod salt {
    /// [`super::super::Independent`].
    pub const INDEPENDENT: u32 = 0x1d8e_4e27;
    /// Stratum permutations of the stratified family (per pixel, dimension and round).
    pub const PERMUTATION: u32 = 0x6a09_e667;
    /// Jitter inside a stratum (per pixel, index and dimension).
    pub const JITTER: u32 = 0xbb67_ae85;
    /// Owen scrambles of [`super::super::Hammersley`] (per pixel, dimension and round).
    pub const SCRAMBLE: u32 = 0x3c6e_f372;
    /// [`super::super::Halton`]'s per-tile, per-dimension scrambles.
    pub const HALTON: u32 = 0xa54f_f53a;
    /// [`super::super::Sobol`]'s per-pixel, per-dimension shuffles and scrambles.
    pub const SOBOL: u32 = 0x510e_527f;
    /// The coordinate scrambles of a Sobol request: XORed into its shuffle hash.
    pub const SOBOL_COORDINATES: u32 = 0x9b05_688c;
}

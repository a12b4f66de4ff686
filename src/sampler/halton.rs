//! The pixel-indexed, scrambled global Halton sampler.

use super::hash::{dimension_hash, fold_seed, pixel_key, salt};
use super::strata::Strata;
use super::{SamplePattern, Stream, check_samples_per_pixel};
use crate::Error;
use crate::qmc::affine::{
    is_tabulated, radical_inverse_affine_inline, radical_inverse_affine_tabulated,
};
use crate::qmc::{
    PRIMES, owen_scramble_reversed, radical_inverse, radical_inverse_owen, radical_inverse_permuted,
};
use glam::UVec2;

/// How [`Halton`] randomises its digits (each with the per-tile, per-dimension seed
/// `dimension_hash(tile key, d)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HaltonScramble {
    /// The plain radical inverse: deterministic, with the Halton sequence's visible
    /// correlations between high dimensions.
    None,
    /// The default: one b-adic affine map `n ↦ (M·n + c) mod b^K` of the index's `K` lowest
    /// digits, then their reversal ([`crate::qmc::radical_inverse_affine`]), and in base 2
    /// (dimension 0) the Owen scramble `rev(LK(m, seed))` of
    /// [`crate::qmc::owen_scramble_reversed`]. The cost does not grow with a hash per digit.
    #[default]
    BlockAffine,
    /// A random permutation of the digits at each position, one hash per digit
    /// ([`crate::qmc::radical_inverse_permuted`]).
    DigitPermutation,
    /// Owen's nested uniform scrambling, one hash per digit
    /// ([`crate::qmc::radical_inverse_owen`]).
    Owen,
}

/// The largest pixel tile the Halton index layout covers in each axis (as in PBRT-v4).
const MAX_TILE_RESOLUTION: u32 = 128;

/// The pixel-indexed global Halton sampler: [`Stream`] over [`HaltonPattern`].
///
/// `Halton::new(spp, seed)` lays one Halton sequence over tiles of `2⁷ × 3⁵ = 128 × 243`
/// pixels ([`Halton::tile`]), repeated across the image; [`Halton::with_resolution`] takes the
/// smallest tile covering a smaller image.
///
/// ```
/// use vzorek::sampler::{Halton, Sampler};
/// let mut s = Halton::new(64, 0).unwrap();
/// assert_eq!(s.tile(), glam::UVec2::new(128, 243));
/// s.start_pixel_sample(glam::UVec2::new(10, 20), 5);
/// let p = s.next_2d();
/// assert!(p.x < 1.0 && p.y < 1.0);
/// assert!(Halton::new(0, 1).is_err());
/// ```
pub type Halton = Stream<HaltonPattern>;

/// The pixel-indexed global Halton pattern (PBRT-v4's `HaltonSampler`, scrambled).
///
/// One Halton sequence covers a tile of `2^j × 3^k` pixels (the smallest powers at least the
/// resolution, capped at 128, so 128 × 243 by default): point `h` lies in the pixel whose
/// column is given by the first `j` base-2 digits of `Φ₂(h)` and whose row by the first `k`
/// base-3 digits of `Φ₃(h)`. The points of a pixel are therefore
/// `h = h₀(pixel) + index · 2^j 3^k`, where `h₀` solves `h₀ ≡ a (mod 2^j)`,
/// `h₀ ≡ b (mod 3^k)` for the digit reversals `a`, `b` of the pixel coordinates
/// (found with [`crate::qmc::inverse_radical_inverse`]), combined by the Chinese remainder
/// theorem.
///
/// Dimensions 0 and 1 are the position inside the pixel, `Φ₂(h) · 2^j − x` and
/// `Φ₃(h) · 3^k − y`, that is `Φ₂(⌊h / 2^j⌋)` and `Φ₃(⌊h / 3^k⌋)`; scrambling these digits
/// moves a point only inside its pixel. Dimension `d ≥ 2` is `Φ_{p_d}(h)` with the `d`-th
/// prime. Dimension `d`'s scramble seed is `dimension_hash(t, d) = mix32(t + d·0x9e3779b9)`
/// with the tile key `t = pixel_key(s, pixel / tile)` and
/// `s = mix32(mix32(seed_hi ⊕ 0xa54ff53a) ⊕ seed_lo)` (see `hash.rs`), and the digits are
/// randomised as [`HaltonScramble`] says (default [`HaltonScramble::BlockAffine`]). A 2D or
/// 4D request is its dimensions' 1D values.
///
/// **Past the resolution limits** (defined behaviour, never a panic):
/// * pixels outside the tile wrap modulo `2^j × 3^k` and get the tile's index layout with
///   their own scrambles (drawn from the tile coordinates), so repeated tiles decorrelate;
/// * dimensions past the 1 024th prime wrap to `2 + (d − 2) mod 1022`, again with their own
///   scrambles;
/// * the 0.32 fixed-point radical inverse keeps 32 base-2 digits (about 20 base-3 digits), so
///   base-2 coordinates repeat once `h` exceeds 2³²; every value stays in [0, 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HaltonPattern {
    samples_per_pixel: u32,
    scramble: HaltonScramble,
    /// `j`, `k`: the tile is `2^j × 3^k`.
    exponents: UVec2,
    tile: UVec2,
    /// The Chinese-remainder weights `3^k·((3^k)⁻¹ mod 2^j)` and `2^j·((2^j)⁻¹ mod 3^k)`,
    /// reduced modulo `2^j 3^k`.
    weights: UVec2,
    /// Division by `3^k` (rows of the tile).
    rows: Strata,
    /// Division by `2^j 3^k` (the stride between a pixel's samples).
    stride: Strata,
    /// The folded seed `s`.
    seed: u32,
}

/// [`HaltonPattern`]'s per-pixel-sample key: the global index `h`, `⌊h / 3^k⌋` and the tile
/// key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HaltonKey {
    global: u64,
    over_three_k: u64,
    tile: u32,
}

impl Halton {
    /// A Halton sampler whose tile is the smallest `2^j × 3^k` covering
    /// `min(resolution, 128)` in each axis.
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0; [`Error::Empty`] if the resolution is 0
    /// in an axis.
    ///
    /// ```
    /// use glam::UVec2;
    /// use vzorek::sampler::Halton;
    /// // 100 × 30 pixels: 2⁷ = 128 ≥ 100 and 3⁴ = 81 ≥ 30.
    /// let h = Halton::with_resolution(16, 1, UVec2::new(100, 30)).unwrap();
    /// assert_eq!(h.tile(), UVec2::new(128, 81));
    /// assert!(Halton::with_resolution(16, 1, UVec2::new(0, 30)).is_err());
    /// ```
    pub fn with_resolution(
        samples_per_pixel: u32,
        seed: u64,
        resolution: UVec2,
    ) -> Result<Halton, Error> {
        HaltonPattern::with_resolution(samples_per_pixel, seed, resolution)
            .map(Stream::from_pattern)
    }

    /// The same sampler with another randomisation.
    pub fn with_scramble(self, scramble: HaltonScramble) -> Halton {
        Stream::from_pattern(HaltonPattern {
            scramble,
            ..*self.pattern()
        })
    }

    /// The pixel tile `(2^j, 3^k)` one sequence covers.
    pub fn tile(&self) -> UVec2 {
        self.pattern().tile
    }

    /// The global Halton index of sample `index` in `pixel` ([`HaltonPattern::global_index`]).
    pub fn global_index(&self, pixel: UVec2, index: u32) -> u64 {
        self.pattern().global_index(pixel, index)
    }
}

impl HaltonPattern {
    /// The pattern whose tile covers `min(resolution, 128)` (see [`Halton::with_resolution`]).
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0; [`Error::Empty`] if the resolution is 0
    /// in an axis.
    pub fn with_resolution(
        samples_per_pixel: u32,
        seed: u64,
        resolution: UVec2,
    ) -> Result<HaltonPattern, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        if resolution.x == 0 || resolution.y == 0 {
            return Err(Error::Empty {
                what: "Halton resolution",
            });
        }
        let capped = resolution.min(UVec2::splat(MAX_TILE_RESOLUTION));
        let exponents = UVec2::new(
            covering_exponent(2, capped.x),
            covering_exponent(3, capped.y),
        );
        let tile = UVec2::new(1 << exponents.x, 3u32.pow(exponents.y));
        let stride = tile.x * tile.y;
        let inverses = UVec2::new(
            modular_inverse(tile.y as u64 % tile.x as u64, tile.x as u64),
            modular_inverse(tile.x as u64 % tile.y as u64, tile.y as u64),
        );
        let weights = UVec2::new(
            (tile.y as u64 * inverses.x as u64 % stride as u64) as u32,
            (tile.x as u64 * inverses.y as u64 % stride as u64) as u32,
        );
        Ok(HaltonPattern {
            samples_per_pixel,
            scramble: HaltonScramble::default(),
            exponents,
            tile,
            weights,
            rows: Strata::new(tile.y),
            stride: Strata::new(stride),
            seed: fold_seed(seed, salt::HALTON),
        })
    }

    /// The global Halton index of sample `index` in `pixel`:
    /// `h₀(pixel mod tile) + index · 2^j 3^k`, with
    /// `h₀ = (a·3^k·((3^k)⁻¹ mod 2^j) + b·2^j·((2^j)⁻¹ mod 3^k)) mod 2^j 3^k` for the `j`-bit
    /// reversal `a` of the column and the `k`-digit base-3 reversal `b` of the row.
    pub fn global_index(&self, pixel: UVec2, index: u32) -> u64 {
        self.pixel_offset(pixel) + index as u64 * self.stride.count() as u64
    }

    /// `h₀(pixel mod tile)`.
    #[inline]
    fn pixel_offset(&self, pixel: UVec2) -> u64 {
        let (j, k) = (self.exponents.x, self.exponents.y);
        let column = pixel.x & (self.tile.x - 1);
        let row = pixel.y - self.rows.split(pixel.y).0 * self.tile.y;
        let a = if j == 0 {
            0
        } else {
            column.reverse_bits() >> (32 - j)
        };
        let (mut rest, mut b) = (row, 0u32);
        for _ in 0..k {
            b = b * 3 + rest % 3;
            rest /= 3;
        }
        let sum = a as u64 * self.weights.x as u64 + b as u64 * self.weights.y as u64;
        sum - self.stride.divide(sum) * self.stride.count() as u64
    }

    #[inline(always)]
    fn scrambled(&self, base: u32, index: u64, seed: u32) -> u32 {
        match self.scramble {
            HaltonScramble::None => radical_inverse(base, index),
            HaltonScramble::BlockAffine if base == 2 => {
                owen_scramble_reversed(index as u32, seed).reverse_bits()
            }
            HaltonScramble::BlockAffine => radical_inverse_affine_inline(base, index, seed),
            HaltonScramble::DigitPermutation => radical_inverse_permuted(base, index, seed),
            HaltonScramble::Owen => radical_inverse_owen(base, index, seed),
        }
    }

    /// Dimension `dimension` of `key`'s sample.
    #[inline(always)]
    fn dimension_bits(&self, key: &HaltonKey, dimension: u32) -> u32 {
        let seed = dimension_hash(key.tile, dimension);
        match dimension {
            0 => self.scrambled(2, key.global >> self.exponents.x, seed),
            1 => self.scrambled(3, key.over_three_k, seed),
            d => {
                let prime = wrapped_prime_index(d);
                if self.scramble == HaltonScramble::BlockAffine && is_tabulated(prime) {
                    radical_inverse_affine_tabulated(prime, key.global, seed)
                } else {
                    self.scrambled(PRIMES[prime], key.global, seed)
                }
            }
        }
    }
}

impl HaltonPattern {
    /// Whether dimensions `dimension … dimension + count − 1` all take the inlined path: the
    /// default scramble and tabulated primes (dimensions 6–255, bases 17–1619, where the
    /// prime index is the dimension).
    #[inline(always)]
    fn is_fast(&self, dimension: u32, count: u32) -> bool {
        self.scramble == HaltonScramble::BlockAffine
            && is_tabulated(dimension as usize)
            && is_tabulated((dimension + count - 1) as usize)
    }

    /// Every other 1D request (not inlined, so the fast path stays small).
    #[inline(never)]
    fn bits_1d_general(&self, key: &HaltonKey, dimension: u32) -> u32 {
        self.dimension_bits(key, dimension)
    }

    /// The default scramble's 2D requests at dimensions 0, 2 and 4 (bases 2 and 3, 5 and 7,
    /// 11 and 13), with the bases as constants: [`HaltonPattern::dimension_bits`] without
    /// its dispatch.
    #[inline(never)]
    fn bits_2d_small_primes(&self, key: &HaltonKey, dimension: u32) -> UVec2 {
        let seed = |d: u32| dimension_hash(key.tile, d);
        let next = dimension + 1;
        if dimension == 0 {
            UVec2::new(
                owen_scramble_reversed((key.global >> self.exponents.x) as u32, seed(0))
                    .reverse_bits(),
                radical_inverse_affine_inline(3, key.over_three_k, seed(1)),
            )
        } else if dimension == 2 {
            UVec2::new(
                radical_inverse_affine_inline(5, key.global, seed(dimension)),
                radical_inverse_affine_inline(7, key.global, seed(next)),
            )
        } else {
            UVec2::new(
                radical_inverse_affine_inline(11, key.global, seed(dimension)),
                radical_inverse_affine_inline(13, key.global, seed(next)),
            )
        }
    }

    /// Every other 2D request.
    #[inline(never)]
    fn bits_2d_general(&self, key: &HaltonKey, dimension: u32) -> UVec2 {
        UVec2::new(
            self.dimension_bits(key, dimension),
            self.dimension_bits(key, dimension.wrapping_add(1)),
        )
    }
}

/// The prime index of dimension `d ≥ 2`: `d` while it fits the table, then
/// `2 + (d − 2) mod (len − 2)`.
fn wrapped_prime_index(dimension: u32) -> usize {
    let d = dimension as usize;
    if d < PRIMES.len() {
        d
    } else {
        2 + (d - 2) % (PRIMES.len() - 2)
    }
}

/// The smallest `e` with `base^e ≥ n` (`n ≤ 128`).
fn covering_exponent(base: u32, n: u32) -> u32 {
    let (mut e, mut power) = (0, 1u32);
    while power < n {
        power *= base;
        e += 1;
    }
    e
}

/// `a⁻¹ mod m` for coprime `a`, `m` (extended Euclid); 0 when `m = 1`.
fn modular_inverse(a: u64, m: u64) -> u32 {
    if m == 1 {
        return 0;
    }
    let (mut old_r, mut r) = (a as i64, m as i64);
    let (mut old_s, mut s) = (1i64, 0i64);
    while r != 0 {
        let q = old_r / r;
        (old_r, r) = (r, old_r - q * r);
        (old_s, s) = (s, old_s - q * s);
    }
    old_s.rem_euclid(m as i64) as u32
}

impl SamplePattern for HaltonPattern {
    type Key = HaltonKey;

    /// The pattern of [`Halton::with_resolution`] at resolution 128 × 128: its tile is
    /// `2⁷ × 3⁵ = 128 × 243` pixels (243 is the smallest power of 3 ≥ 128), repeated over
    /// the image. [`Halton::tile`] returns it.
    fn new(samples_per_pixel: u32, seed: u64) -> Result<HaltonPattern, Error> {
        HaltonPattern::with_resolution(samples_per_pixel, seed, UVec2::splat(MAX_TILE_RESOLUTION))
    }

    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    /// Finds the global index, its quotient by `3^k` and the tile key once, so each value
    /// costs one hash and its scrambled radical inverse.
    #[inline]
    fn key(&self, pixel: UVec2, index: u32) -> HaltonKey {
        let global = self.global_index(pixel, index);
        let tile = UVec2::new(pixel.x >> self.exponents.x, self.rows.split(pixel.y).0);
        HaltonKey {
            global,
            over_three_k: self.rows.divide(global),
            tile: pixel_key(self.seed, tile),
        }
    }

    #[inline]
    fn bits_1d(&self, key: &HaltonKey, dimension: u32) -> u32 {
        if self.is_fast(dimension, 1) {
            let seed = dimension_hash(key.tile, dimension);
            radical_inverse_affine_tabulated(dimension as usize, key.global, seed)
        } else {
            self.bits_1d_general(key, dimension)
        }
    }

    #[inline]
    fn bits_2d(&self, key: &HaltonKey, dimension: u32) -> UVec2 {
        if self.is_fast(dimension, 2) {
            let next = dimension + 1;
            UVec2::new(
                radical_inverse_affine_tabulated(
                    dimension as usize,
                    key.global,
                    dimension_hash(key.tile, dimension),
                ),
                radical_inverse_affine_tabulated(
                    next as usize,
                    key.global,
                    dimension_hash(key.tile, next),
                ),
            )
        } else if self.scramble == HaltonScramble::BlockAffine && matches!(dimension, 0 | 2 | 4) {
            self.bits_2d_small_primes(key, dimension)
        } else {
            self.bits_2d_general(key, dimension)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modular_inverses_multiply_to_one() {
        for (a, m) in [
            (243u64, 128u64),
            (128, 243),
            (3, 2),
            (2, 3),
            (27, 16),
            (1, 1),
        ] {
            let inv = modular_inverse(a % m, m) as u64;
            assert_eq!((a * inv) % m, 1 % m, "{a}⁻¹ mod {m}");
        }
    }

    #[test]
    fn covering_exponents_match_pbrt_tiles() {
        assert_eq!(covering_exponent(2, 128), 7);
        assert_eq!(covering_exponent(3, 128), 5);
        assert_eq!(covering_exponent(2, 1), 0);
        assert_eq!(covering_exponent(3, 10), 3);
    }

    #[test]
    fn the_inlined_paths_equal_the_general_one() {
        // bits_1d / bits_2d / bits_4d take shortcuts for the default scramble (tabulated
        // primes, dimensions 0–5 with constant bases); every dimension they cover, and the
        // edges of each shortcut, must give dimension_bits' values.
        for (seed, resolution) in [(7u64, 128u32), (0, 16), (u64::MAX, 1)] {
            let pattern =
                HaltonPattern::with_resolution(8, seed, UVec2::splat(resolution)).unwrap();
            for (pixel, index) in [(UVec2::new(3, 5), 2u32), (UVec2::new(200, 17), 1 << 20)] {
                let key = pattern.key(pixel, index);
                let dims = (0..300u32).chain([1020, 1021, 1022, 1023, u32::MAX - 3, u32::MAX]);
                for d in dims {
                    let one = |k: u32| pattern.dimension_bits(&key, d.wrapping_add(k));
                    assert_eq!(pattern.bits_1d(&key, d), one(0), "1D at {d}");
                    assert_eq!(
                        pattern.bits_2d(&key, d),
                        UVec2::new(one(0), one(1)),
                        "2D at {d}"
                    );
                    let four = pattern.bits_4d(&key, d);
                    assert_eq!(
                        four.to_array(),
                        [one(0), one(1), one(2), one(3)],
                        "4D at {d}"
                    );
                }
            }
        }
    }

    #[test]
    fn dimensions_past_the_prime_table_wrap_to_valid_bases() {
        assert_eq!(wrapped_prime_index(1023), 1023);
        assert_eq!(wrapped_prime_index(1024), 2);
        assert_eq!(
            wrapped_prime_index(u32::MAX),
            2 + (u32::MAX as usize - 2) % 1022
        );
    }
}

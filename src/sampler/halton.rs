//! The pixel-indexed, scrambled global Halton sampler.

use super::{SampleKey, SamplePattern, Sampler, check_samples_per_pixel, mix64, salt};
use crate::Error;
use crate::qmc::{
    PRIMES, inverse_radical_inverse, radical_inverse, radical_inverse_owen,
    radical_inverse_permuted,
};
use glam::UVec2;

/// How [`Halton`] randomises its digits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HaltonScramble {
    /// The plain radical inverse: deterministic, with the Halton sequence's visible
    /// correlations between high dimensions.
    None,
    /// A random permutation of the digits at each position ([`crate::qmc::radical_inverse_permuted`]).
    DigitPermutation,
    /// Owen's nested uniform scrambling ([`crate::qmc::radical_inverse_owen`]): the default.
    #[default]
    Owen,
}

/// The largest pixel tile the Halton index layout covers in each axis (as in PBRT-v4).
const MAX_TILE_RESOLUTION: u32 = 128;

/// The pixel-indexed global Halton sampler (PBRT-v4's `HaltonSampler`, Owen-scrambled).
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
/// prime. Each dimension has its own scramble seed, drawn per (seed, tile, dimension).
///
/// **Past the resolution limits** (defined behaviour, never a panic):
/// * pixels outside the tile wrap modulo `2^j × 3^k` and get the tile's index layout with
///   their own scrambles (drawn from the tile coordinates), so repeated tiles decorrelate;
/// * dimensions past the 1 024th prime wrap to `2 + (d − 2) mod 1022`, again with their own
///   scrambles;
/// * the 0.32 fixed-point radical inverse keeps 32 base-2 digits (about 20 base-3 digits), so
///   base-2 coordinates repeat once `h` exceeds 2³²; every value stays in [0, 1).
///
/// ```
/// use vzorek::sampler::{Halton, Sampler};
/// let mut s = Halton::new(64, 0).unwrap();
/// assert_eq!(s.tile(), glam::UVec2::new(128, 243));
/// s.start_pixel_sample(glam::UVec2::new(10, 20), 5);
/// let p = s.next_2d();
/// assert!(p.x < 1.0 && p.y < 1.0);
/// ```
#[derive(Debug, Clone)]
pub struct Halton {
    samples_per_pixel: u32,
    scramble: HaltonScramble,
    /// `j`, `k`: the tile is `2^j × 3^k`.
    exponents: UVec2,
    tile: UVec2,
    /// `(3^k)⁻¹ mod 2^j` and `(2^j)⁻¹ mod 3^k`.
    inverses: UVec2,
    /// `hash_key(seed, SCRAMBLE, ·, ·, ·)`'s first two rounds, which only depend on the seed.
    seed_hash: u64,
    key: SampleKey,
    /// The global index of `key`'s pixel sample (set by `start_pixel_sample`).
    global: u64,
    /// [`Halton::tile_hash`] of `key`'s pixel (set by `start_pixel_sample`).
    tile_hash: u64,
}

impl Halton {
    /// A Halton sampler for images of up to 128 × 128 pixels per tile, Owen-scrambled.
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0.
    ///
    /// ```
    /// use vzorek::sampler::Halton;
    /// assert!(Halton::new(0, 1).is_err());
    /// assert_eq!(Halton::new(16, 1).unwrap().tile(), glam::UVec2::new(128, 243));
    /// ```
    pub fn new(samples_per_pixel: u32, seed: u64) -> Result<Halton, Error> {
        Halton::with_resolution(samples_per_pixel, seed, UVec2::splat(MAX_TILE_RESOLUTION))
    }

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
        let inverses = UVec2::new(
            modular_inverse(tile.y as u64 % tile.x as u64, tile.x as u64),
            modular_inverse(tile.x as u64 % tile.y as u64, tile.y as u64),
        );
        let mut halton = Halton {
            samples_per_pixel,
            scramble: HaltonScramble::Owen,
            exponents,
            tile,
            inverses,
            seed_hash: mix64(mix64(seed) ^ salt::SCRAMBLE),
            key: SampleKey::default(),
            global: 0,
            tile_hash: 0,
        };
        halton.global = halton.global_index(UVec2::ZERO, 0);
        halton.tile_hash = halton.tile_hash(UVec2::ZERO);
        Ok(halton)
    }

    /// The same sampler with another randomisation.
    pub fn with_scramble(self, scramble: HaltonScramble) -> Halton {
        Halton { scramble, ..self }
    }

    /// The pixel tile `(2^j, 3^k)` one sequence covers.
    pub fn tile(&self) -> UVec2 {
        self.tile
    }

    /// The global Halton index of sample `index` in `pixel`:
    /// `h₀(pixel mod tile) + index · 2^j 3^k`.
    pub fn global_index(&self, pixel: UVec2, index: u32) -> u64 {
        let local = pixel % self.tile;
        let (j, k) = (self.exponents.x, self.exponents.y);
        // The 0.32 fractions x / 2^j and y / 3^k, whose leading j (k) digits are the pixel
        // coordinates; inverse_radical_inverse reads truncated fractions correctly.
        let fraction_x = if j == 0 { 0 } else { local.x << (32 - j) };
        let fraction_y = (((local.y as u64) << 32) / self.tile.y as u64) as u32;
        let a = inverse_radical_inverse(2, fraction_x, j);
        let b = inverse_radical_inverse(3, fraction_y, k);
        let (two_j, three_k) = (self.tile.x as u64, self.tile.y as u64);
        let stride = two_j * three_k;
        let offset = (a * three_k % stride * self.inverses.x as u64
            + b * two_j % stride * self.inverses.y as u64)
            % stride;
        offset + index as u64 * stride
    }

    /// The per-pixel part of the scramble seeds: `hash_key(seed, SCRAMBLE, tile, ·, ·)` up to
    /// its last round, for the tile that holds `pixel`.
    fn tile_hash(&self, pixel: UVec2) -> u64 {
        let tile = pixel / self.tile;
        mix64(self.seed_hash ^ (tile.x as u64 | (tile.y as u64) << 32))
    }

    /// The scramble seed of `dimension` from [`Halton::tile_hash`]: the high half of
    /// `hash_key(seed, SCRAMBLE, tile, dimension, 0)`.
    fn scramble_seed(tile_hash: u64, dimension: u32) -> u32 {
        (mix64(tile_hash ^ dimension as u64) >> 32) as u32
    }

    fn scrambled(&self, base: u32, index: u64, seed: u32) -> u32 {
        match self.scramble {
            HaltonScramble::None => radical_inverse(base, index),
            HaltonScramble::DigitPermutation => radical_inverse_permuted(base, index, seed),
            HaltonScramble::Owen => radical_inverse_owen(base, index, seed),
        }
    }

    /// Dimension `dimension` of global index `h`, scrambled with the seed drawn from
    /// `tile_hash`.
    fn dimension_bits(&self, h: u64, tile_hash: u64, dimension: u32) -> u32 {
        let seed = Halton::scramble_seed(tile_hash, dimension);
        match dimension {
            0 => self.scrambled(2, h >> self.exponents.x, seed),
            1 => self.scrambled(3, h / self.tile.y as u64, seed),
            d => self.scrambled(PRIMES[wrapped_prime_index(d)], h, seed),
        }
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

impl SamplePattern for Halton {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        let h = self.global_index(key.pixel, key.index);
        self.dimension_bits(h, self.tile_hash(key.pixel), key.dimension)
    }

    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        let (h, tile_hash) = (
            self.global_index(key.pixel, key.index),
            self.tile_hash(key.pixel),
        );
        UVec2::new(
            self.dimension_bits(h, tile_hash, key.dimension),
            self.dimension_bits(h, tile_hash, key.dimension.wrapping_add(1)),
        )
    }
}

impl Sampler for Halton {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    /// Also finds the global index and the pixel's part of the scramble seeds once, so each
    /// further value costs one hash and its radical inverse.
    fn start_pixel_sample(&mut self, pixel: UVec2, index: u32) {
        self.key = SampleKey::new(pixel, index, 0);
        self.global = self.global_index(pixel, index);
        self.tile_hash = self.tile_hash(pixel);
    }

    fn next_bits(&mut self) -> u32 {
        let bits = self.dimension_bits(self.global, self.tile_hash, self.key.dimension);
        self.key.dimension = self.key.dimension.wrapping_add(1);
        bits
    }

    fn next_2d_bits(&mut self) -> UVec2 {
        let dimension = self.key.dimension;
        let bits = UVec2::new(
            self.dimension_bits(self.global, self.tile_hash, dimension),
            self.dimension_bits(self.global, self.tile_hash, dimension.wrapping_add(1)),
        );
        self.key.dimension = dimension.wrapping_add(2);
        bits
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scramble_seeds_equal_the_hash_of_seed_tile_and_dimension() {
        let halton = Halton::with_resolution(4, 0xfeed_beef, UVec2::new(16, 9)).unwrap();
        for pixel in [
            UVec2::ZERO,
            UVec2::new(15, 8),
            UVec2::new(16, 9),
            UVec2::MAX,
        ] {
            for dimension in [0, 1, 2, 1023, u32::MAX] {
                let expected = super::super::hash_key(
                    0xfeed_beef,
                    salt::SCRAMBLE,
                    pixel / halton.tile,
                    dimension,
                    0,
                ) >> 32;
                let seed = Halton::scramble_seed(halton.tile_hash(pixel), dimension);
                assert_eq!(
                    seed as u64, expected,
                    "pixel {pixel}, dimension {dimension}"
                );
            }
        }
    }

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
    fn dimensions_past_the_prime_table_wrap_to_valid_bases() {
        assert_eq!(wrapped_prime_index(1023), 1023);
        assert_eq!(wrapped_prime_index(1024), 2);
        assert_eq!(
            wrapped_prime_index(u32::MAX),
            2 + (u32::MAX as usize - 2) % 1022
        );
    }
}

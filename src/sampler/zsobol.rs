//! The Z-order (Morton) Sobol sampler: blue-noise error across pixels, without tables.

use super::hash::{GOLDEN, dimension_hash, fold_seed, pixel_key, salt, sample_key};
use super::sobol::reversed_pair;
use super::{SamplePattern, Stream, check_samples_per_pixel};
use crate::Error;
use crate::qmc::{mix32, owen_scramble_reversed};
use glam::{UVec2, UVec4};

/// The 24 permutations of a base-4 digit, each packed as four 2-bit images
/// (`π(d) = PERMUTATIONS[p] >> 2d & 3`), in lexicographic order.
const PERMUTATIONS: [u8; 24] = [
    0xe4, 0xb4, 0xd8, 0x78, 0x9c, 0x6c, 0xe1, 0xb1, 0xc9, 0x39, 0x8d, 0x2d, 0xd2, 0x72, 0xc6, 0x36,
    0x4e, 0x1e, 0x93, 0x63, 0x87, 0x27, 0x4b, 0x1b,
];

/// `DIGIT_IMAGES[4p + d]`: the image of digit `d` under permutation `p` of [`PERMUTATIONS`],
/// with its two bits swapped (the digit as it sits in a bit-reversed word).
const DIGIT_IMAGES: [u8; 96] = {
    let mut images = [0u8; 96];
    let mut i = 0;
    while i < 96 {
        let image = PERMUTATIONS[i / 4] >> (2 * (i % 4)) & 3;
        images[i] = (image & 1) << 1 | image >> 1;
        i += 1;
    }
    images
};

/// The permutation `⌊((n·0x9e3779b9 ⊕ h)·0x85ebca6b >> 24)·24 / 256⌋` of the digit below
/// quadtree node `n` for the request hash `h`, applied to `digit`, bits swapped.
#[inline(always)]
fn permute_digit(node: u32, h: u32, digit: u32) -> u32 {
    let choice = (((node.wrapping_mul(GOLDEN) ^ h).wrapping_mul(0x85eb_ca6b) >> 24) * 24) >> 8;
    DIGIT_IMAGES[(choice * 4 + digit) as usize] as u32
}

/// `rev(π(z))` of `R` base-4 digits (`R` a constant, so the loop unrolls): the permuted
/// Morton code, bit-reversed, as the Sobol tables take it.
#[inline(always)]
fn permute_digits<const R: u32>(morton: u32, h: u32) -> u32 {
    let mut permuted = 0u32;
    let mut level = 0;
    while level < R {
        let shift = 2 * level;
        let node = (morton >> shift >> 2) | 1 << (2 * (R - 1 - level));
        permuted |= permute_digit(node, h, morton >> shift & 3) << (30 - shift);
        level += 1;
    }
    permuted
}

/// `rev(π(z))` of `r` base-4 digits.
#[inline]
fn permute_digits_of(morton: u32, h: u32, r: u32) -> u32 {
    let mut permuted = 0u32;
    for level in 0..r {
        let shift = 2 * level;
        let node = (morton >> shift >> 2) | 1 << (2 * (r - 1 - level));
        permuted |= permute_digit(node, h, morton >> shift & 3) << (30 - shift);
    }
    permuted
}

/// The tile side `new` assumes: 2⁸ = 256 pixels.
pub const ZSOBOL_DEFAULT_LOG2_TILE: u32 = 8;

/// Z-order Sobol samples with blue-noise error across pixels: [`Stream`] over
/// [`ZSobolPattern`].
///
/// ```
/// use vzorek::sampler::{Sampler, ZSobol};
/// let mut s = ZSobol::new(4, 7).unwrap();
/// let mut quadrants = [0; 4];
/// for i in 0..4 {
///     s.start_pixel_sample(glam::UVec2::new(5, 9), i);
///     let u = s.next_2d();
///     quadrants[(u.y * 2.0) as usize * 2 + (u.x * 2.0) as usize] += 1;
/// }
/// assert_eq!(quadrants, [1; 4]); // each pixel's 4 samples are a (0, 2, 2)-net
/// assert!(ZSobol::new(0, 1).is_err());
/// ```
pub type ZSobol = Stream<ZSobolPattern>;

/// Sobol samples indexed in Z (Morton) order of the pixels, so that the error of
/// neighbouring pixels is anti-correlated and spreads as blue noise (A. G. M. Ahmed and
/// P. Wonka, *Screen-space blue-noise diffusion of Monte Carlo sampling error via
/// hierarchical ordering of pixels*, SIGGRAPH Asia 2020; the facts follow PBRT-v4's
/// `ZSobolSampler`, with 32-bit hashes so a shader can reproduce it).
///
/// The image is cut into square tiles of `2^r` pixels (`r` = [`ZSOBOL_DEFAULT_LOG2_TILE`]
/// = 8 for [`SamplePattern::new`], or [`ZSobolPattern::with_log2_tile`]); with
/// `M = ⌈log₂ samples_per_pixel⌉`, tile `t`, the pixel's Morton code `z` inside its tile
/// (`2r` bits, x in the even bits), round `q = index >> M` and in-pixel index
/// `s = index mod 2^M`:
///
/// 1. at construction, `σ = mix32(mix32(seed_hi ⊕ 0x8a91f2c3) ⊕ seed_lo)`;
/// 2. per pixel sample, the tile key `k = mix32(κ ⊕ mix32(q))`, `κ = mix32(σ ⊕ t.x ⊕ rotl(t.y, 16))`;
/// 3. per request at dimension `d`, `h = mix32(k + d·0x9e3779b9)`, and the global Sobol
///    index `I = (π(z) << M) | ς(s)`, where `π` permutes each base-4 digit `zᵢ` of `z` by one of
///    the 24 permutations chosen by `(((n·0x9e3779b9 ⊕ h)·0x85ebca6b) >> 24)·24 >> 8` for the
///    quadtree node `n = (z >> 2i + 2) | 4^{r−1−i}` above the digit (so the four children of
///    every node get the four quarters of its block in a random order per `d`), and `ς` is
///    the nested Owen scramble `rev(LK(rev(s), mix32(h ⊕ z)))` of the `M` index bits (bit `j`
///    flips with a hash of the bits above it);
/// 4. the value is Sobol dimensions 0–3 at `I`, Owen-scrambled with the tile's seeds (`LK`
///    with `g = h ⊕ 0x9b05688c` and its byte rotations, as [`super::Sobol`]), so the scramble
///    is shared by all pixels of a tile and request.
///
/// What follows: an aligned `2^a × 2^a` block of pixels at `2^M` samples each holds one aligned
/// block of `4^a · 2^M` Sobol points, a (0, 2a + M, 2)-net, so the pixels' errors cancel at
/// scales above a pixel (blue noise; `tests/sampler_blue_noise.rs` measures it), and every
/// power-of-two prefix of one pixel's samples is itself a (0, m, 2)-net (RMSE ∝ `N^-1.5`).
/// `samples_per_pixel` that is not a power of two uses the first `spp` of the pixel's `2^M`
/// points: prefixes stay nets, the blue noise is weaker. Past the tile, each tile is its
/// own randomisation, so errors of different tiles are uncorrelated (white below `1/2^r`
/// cycles per pixel). Past `samples_per_pixel` (index ≥ `2^M`) each further round of `2^M`
/// samples is a fresh randomisation: unbiased, each round a net, but no longer blue noise.
/// The index needs `2r + M ≤ 32` bits, so for `M > 32 − 2r` the tile shrinks to
/// `r = ⌊(32 − M)/2⌋` (at `M = 32` a pixel is its own tile, and this is a padded Sobol).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ZSobolPattern {
    samples_per_pixel: u32,
    seed: u32,
    log2_samples: u32,
    log2_tile: u32,
}

/// The per-(pixel, index) key of [`ZSobolPattern`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ZSobolKey {
    /// The tile-and-round key `k`.
    pub tile: u32,
    /// The pixel's Morton code `z` inside its tile.
    pub morton: u32,
    /// The reversed in-pixel index `rev(s)`.
    pub reversed_sample: u32,
}

/// Interleaves the low 16 bits of `x` (even bits) and `y` (odd bits).
#[inline]
const fn morton_2d(x: u32, y: u32) -> u32 {
    const fn spread(mut v: u32) -> u32 {
        v &= 0xffff;
        v = (v | v << 8) & 0x00ff_00ff;
        v = (v | v << 4) & 0x0f0f_0f0f;
        v = (v | v << 2) & 0x3333_3333;
        (v | v << 1) & 0x5555_5555
    }
    spread(x) | spread(y) << 1
}

impl ZSobolPattern {
    /// The pattern for `samples_per_pixel` and `seed` over tiles of `2^log2_tile` pixels
    /// (the blue noise reaches up to the tile's size; each tile is its own randomisation).
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0 or `log2_tile` is above 16.
    pub fn with_log2_tile(
        samples_per_pixel: u32,
        seed: u64,
        log2_tile: u32,
    ) -> Result<ZSobolPattern, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        if log2_tile > 16 {
            return Err(Error::Invalid {
                what: "log2_tile",
                reason: "must be at most 16 (tiles of at most 65536 pixels a side)",
            });
        }
        let log2_samples = 32 - (samples_per_pixel - 1).leading_zeros();
        Ok(ZSobolPattern {
            samples_per_pixel,
            seed: fold_seed(seed, salt::ZSOBOL),
            log2_samples,
            log2_tile: log2_tile.min((32 - log2_samples) / 2),
        })
    }

    /// `r`, the log₂ of the tile side in use (after the `2r + M ≤ 32` bound).
    pub fn log2_tile(&self) -> u32 {
        self.log2_tile
    }

    /// `rev(I)`, the bit-reversed global Sobol index of the request with hash `h` (step 3 of
    /// the type's doc), computed in the reversed domain: `rev(π(z) << M) = rev(π(z)) >> M`
    /// and `rev(ς(s))` is the top `M` bits of `LK(rev(s), ·)`.
    #[inline(always)]
    fn reversed_sobol_index(&self, key: &ZSobolKey, h: u32) -> u32 {
        // The default tile size unrolled (its digit loop has a constant length).
        let permuted = if self.log2_tile == ZSOBOL_DEFAULT_LOG2_TILE {
            permute_digits::<{ ZSOBOL_DEFAULT_LOG2_TILE }>(key.morton, h)
        } else {
            permute_digits_of(key.morton, h, self.log2_tile)
        };
        let m = self.log2_samples;
        if m == 0 {
            return permuted;
        }
        let sample = owen_scramble_reversed(key.reversed_sample, mix32(h ^ key.morton))
            & !u32::MAX.checked_shr(m).unwrap_or(0);
        // 2r + M ≤ 32, so no digit is lost (checked_shr: M = 32 leaves r = 0).
        permuted.checked_shr(m).unwrap_or(0) | sample
    }

    /// The shared request step: `(rev(I), g)`.
    #[inline(always)]
    fn request(&self, key: &ZSobolKey, dimension: u32) -> (u32, u32) {
        let h = dimension_hash(key.tile, dimension);
        (
            self.reversed_sobol_index(key, h),
            h ^ salt::SOBOL_COORDINATES,
        )
    }

    /// Owen-scrambles two reversed coordinates and reverses them back.
    #[inline(always)]
    fn scramble_pair(pair: u64, a: u32, b: u32) -> UVec2 {
        let low = owen_scramble_reversed(pair as u32, a) as u64;
        let high = owen_scramble_reversed((pair >> 32) as u32, b) as u64;
        let both = (high << 32 | low).reverse_bits();
        UVec2::new((both >> 32) as u32, both as u32)
    }
}

impl SamplePattern for ZSobolPattern {
    type Key = ZSobolKey;

    /// Tiles of 2⁸ = 256 pixels ([`ZSobolPattern::with_log2_tile`] for others).
    fn new(samples_per_pixel: u32, seed: u64) -> Result<ZSobolPattern, Error> {
        ZSobolPattern::with_log2_tile(samples_per_pixel, seed, ZSOBOL_DEFAULT_LOG2_TILE)
    }

    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    #[inline]
    fn key(&self, pixel: UVec2, index: u32) -> ZSobolKey {
        let (r, m) = (self.log2_tile, self.log2_samples);
        // r ≤ 16 and M ≤ 32: checked shifts cover r = 0 / M = 32 without overflow.
        let tile = UVec2::new(
            pixel.x.checked_shr(r).unwrap_or(0),
            pixel.y.checked_shr(r).unwrap_or(0),
        );
        let local_mask = (1u32 << r) - 1;
        let round = index.checked_shr(m).unwrap_or(0);
        let sample = index & (u64::from(u32::MAX) >> (32 - m)) as u32;
        ZSobolKey {
            tile: sample_key(pixel_key(self.seed, tile), round),
            morton: morton_2d(pixel.x & local_mask, pixel.y & local_mask),
            reversed_sample: sample.reverse_bits(),
        }
    }

    #[inline]
    fn bits_1d(&self, key: &ZSobolKey, dimension: u32) -> u32 {
        let (r, g) = self.request(key, dimension);
        owen_scramble_reversed(r.reverse_bits(), g).reverse_bits()
    }

    #[inline]
    fn bits_2d(&self, key: &ZSobolKey, dimension: u32) -> UVec2 {
        let (r, g) = self.request(key, dimension);
        Self::scramble_pair(reversed_pair(0, r), g, g.rotate_right(8))
    }

    #[inline]
    fn bits_4d(&self, key: &ZSobolKey, dimension: u32) -> UVec4 {
        let (r, g) = self.request(key, dimension);
        let a = Self::scramble_pair(reversed_pair(0, r), g, g.rotate_right(8));
        let b = Self::scramble_pair(reversed_pair(1, r), g.rotate_right(16), g.rotate_right(24));
        UVec4::new(a.x, a.y, b.x, b.y)
    }
}

#[cfg(test)]
mod tests {
    use super::{PERMUTATIONS, morton_2d, permute_digits, permute_digits_of};

    #[test]
    fn unrolled_and_runtime_digit_permutations_agree() {
        for (morton, h) in [
            (0u32, 1u32),
            (0xffff, 0xdead_beef),
            (0x1234, 7),
            (0xabcd, u32::MAX),
        ] {
            assert_eq!(
                permute_digits::<8>(morton, h),
                permute_digits_of(morton, h, 8)
            );
            assert_eq!(
                permute_digits::<3>(morton & 63, h),
                permute_digits_of(morton & 63, h, 3)
            );
        }
    }

    #[test]
    fn permutation_table_holds_the_24_distinct_permutations_of_four() {
        let mut seen = [false; 256];
        for &p in &PERMUTATIONS {
            let mut images = [false; 4];
            for d in 0..4 {
                images[(p >> (2 * d) & 3) as usize] = true;
            }
            assert_eq!(images, [true; 4], "{p:#x} is not a permutation");
            assert!(!seen[p as usize], "{p:#x} twice");
            seen[p as usize] = true;
        }
    }

    #[test]
    fn morton_code_interleaves_x_in_even_bits() {
        assert_eq!(morton_2d(1, 0), 1);
        assert_eq!(morton_2d(0, 1), 2);
        assert_eq!(morton_2d(3, 3), 15);
        assert_eq!(morton_2d(0xffff, 0), 0x5555_5555);
        assert_eq!(morton_2d(0, 0xffff), 0xaaaa_aaaa);
    }
}

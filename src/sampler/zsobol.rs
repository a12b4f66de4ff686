//! The Z-order (Morton) Sobol sampler: blue-noise error across pixels, without tables.

use super::hash::{dimension_hash, fold_seed, pixel_key, salt};
use super::sobol::reversed_pair;
use super::{SamplePattern, Stream, check_samples_per_pixel};
use crate::Error;
use crate::qmc::{LAINE_KARRAS_MULTIPLIERS, mix32, owen_scramble_reversed};
use glam::{UVec2, UVec4};

/// The nested base-4 scramble of a reversed index: a bijection of `u32` that permutes the
/// base-4 digits marked by `digits` (the lower bit of each 2-bit digit, the digit's more
/// significant one once reversed back) each by a function of the seed and the digits before
/// it, and flips every other bit by a function of the seed and the bits before it.
///
/// The Laine–Karras steps of [`owen_scramble_reversed`] (`v ^= v·e₁; v += seed;
/// v ·= (seed >> 16) | 1; v ^= v·e₂; v ^= v·e₃`), each of which changes bit `k` by a function
/// of bits `0 … k−1` only, with the step `v ^= (v >> 1) & (v << 1) & digits` inserted after
/// the first and the third: it flips bit `p` of a marked digit `(p, p + 1)` when bit `p + 1`
/// (the same digit) and bit `p − 1` (the digit before) are set. For a fixed bit `p − 1` that
/// is the identity or the invertible map `(a, b) ↦ (a ⊕ b, b)` of the digit, so the digit
/// stays permuted as a whole, and with it the base-2 steps reach permutations of a digit that
/// flipping its bits one at a time cannot (B. Burley's and N. Vegdahl's *A fast hash for base-4
/// Owen scrambling*, psychopath.io 2022, the scheme Blender Cycles uses for its Morton-ordered
/// blue-noise pattern; the multipliers are this crate's [`owen_scramble_reversed`] ones).
///
/// Every step maps the first `2j` bits (a digit prefix) to a function of themselves,
/// bijectively, so digit `j` of the result depends on the seed and digits `0 … j` only: the
/// nested, per-node digit permutation of Owen's scramble in base 4. Outside `digits` the bit
/// prefixes are kept as well (the inserted step reads bit `p + 1` only for marked `p`).
#[inline(always)]
const fn owen_scramble_reversed_base4(mut v: u32, seed: u32, digits: u32) -> u32 {
    let [e1, e2, e3] = LAINE_KARRAS_MULTIPLIERS;
    v ^= v.wrapping_mul(e1);
    v ^= (v >> 1) & (v << 1) & digits;
    v = v.wrapping_add(seed);
    v = v.wrapping_mul((seed >> 16) | 1);
    v ^= (v >> 1) & (v << 1) & digits;
    v ^= v.wrapping_mul(e2);
    v ^= v.wrapping_mul(e3);
    v
}

/// The marks of [`owen_scramble_reversed_base4`] for a reversed index `rev(z << M | s)` with
/// a `2r`-bit Morton code `z`: the Morton digit `i` (bits `2i`, `2i + 1` of `z`) sits at
/// positions `31 − M − 2i − 1` and `31 − M − 2i` of the reversed word, and the lower one is
/// marked, for `i < r`. The in-pixel index bits (positions `32 − M …`) are left to base 2, so
/// every power-of-two prefix of a pixel stays one aligned block of the sequence.
const fn morton_digit_marks(log2_tile: u32, log2_samples: u32) -> u32 {
    let mut marks = 0u32;
    let mut i = 0;
    while i < log2_tile {
        marks |= 1 << (30 - log2_samples - 2 * i);
        i += 1;
    }
    marks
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
/// `ZSobolSampler` and Blender Cycles' Morton-ordered pattern, with 32-bit hashes so a shader
/// can reproduce it).
///
/// The image is cut into square tiles of `2^r` pixels (`r` = [`ZSOBOL_DEFAULT_LOG2_TILE`]
/// = 8 for [`SamplePattern::new`], or [`ZSobolPattern::with_log2_tile`]); with
/// `M = ⌈log₂ samples_per_pixel⌉`, tile `t`, the pixel's Morton code `z` inside its tile
/// (`2r` bits, x in the even bits), round `q = index >> M` and in-pixel index
/// `s = index mod 2^M`:
///
/// 1. at construction, `σ = mix32(mix32(seed_hi ⊕ 0x8a91f2c3) ⊕ seed_lo)`;
/// 2. per pixel sample, the tile key `k = κ ⊕ mix32(q)`, `κ = mix32(σ ⊕ t.x ⊕ rotl(t.y, 16))`,
///    and the reversed index `ρ = rev(z << M | s)`;
/// 3. per request at dimension `d`, `h = mix32(k + d·0x9e3779b9)` and the reversed global
///    Sobol index `rev(I) = LK₄(ρ, h)`, the nested base-4 scramble (Laine–Karras steps with
///    two digit-coupling steps, see the source): each base-4 digit of `z` is permuted by a
///    function of `h` and the digits of `z` above it (so the four children of every quadtree
///    node get the four quarters of its block, in an order of their own per node and `d`),
///    each bit of `s` is flipped by a function of `h`, `z` and the bits of `s` above it (Owen's
///    scramble of the in-pixel index), and the `32 − 2r − M` unused top index bits become
///    a constant of the tile and request (a random aligned block of the sequence);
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
    digit_marks: u32,
}

/// The per-(pixel, index) key of [`ZSobolPattern`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ZSobolKey {
    /// The tile-and-round key `k`.
    pub tile: u32,
    /// The reversed, unscrambled index `ρ = rev(z << M | s)` of the pixel's Morton code `z`
    /// and the in-pixel index `s`.
    pub reversed_index: u32,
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
        let log2_tile = log2_tile.min((32 - log2_samples) / 2);
        Ok(ZSobolPattern {
            samples_per_pixel,
            seed: fold_seed(seed, salt::ZSOBOL),
            log2_samples,
            log2_tile,
            digit_marks: morton_digit_marks(log2_tile, log2_samples),
        })
    }

    /// `r`, the log₂ of the tile side in use (after the `2r + M ≤ 32` bound).
    pub fn log2_tile(&self) -> u32 {
        self.log2_tile
    }

    /// The shared request step: `(rev(I), g)`.
    #[inline(always)]
    fn request(&self, key: &ZSobolKey, dimension: u32) -> (u32, u32) {
        let h = dimension_hash(key.tile, dimension);
        (
            owen_scramble_reversed_base4(key.reversed_index, h, self.digit_marks),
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
        // r ≤ 16 and M ≤ 32: the checked shift covers M = 32 without overflow.
        let tile = UVec2::new(pixel.x >> r, pixel.y >> r);
        let local_mask = (1u32 << r) - 1;
        let round = index.checked_shr(m).unwrap_or(0);
        let sample = index & (u64::from(u32::MAX) >> (32 - m)) as u32;
        let morton = morton_2d(pixel.x & local_mask, pixel.y & local_mask);
        // 2r + M ≤ 32, so the Morton code's digits all fit above the in-pixel index.
        let index_bits = (u64::from(morton) << m) as u32 | sample;
        ZSobolKey {
            tile: pixel_key(self.seed, tile) ^ mix32(round),
            reversed_index: index_bits.reverse_bits(),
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
    use super::{morton_2d, morton_digit_marks, owen_scramble_reversed_base4};
    extern crate std;
    use std::{vec, vec::Vec};

    /// `π(z)`: the permuted Morton code of a `2r`-bit `z` as the index scramble leaves it,
    /// for `M` in-pixel index bits (all zero).
    fn permuted_morton(z: u32, h: u32, r: u32, m: u32) -> u32 {
        let reversed = ((u64::from(z) << m) as u32).reverse_bits();
        let scrambled = owen_scramble_reversed_base4(reversed, h, morton_digit_marks(r, m));
        (scrambled.reverse_bits() >> m) & ((1u64 << (2 * r)) - 1) as u32
    }

    /// For every digit `i` of every 16-bit Morton code: the image `π(z) >> 2i` is a function
    /// of `z >> 2i` only (the digit and the digits above it), the four values of digit `i`
    /// under one node go to four distinct values, and the permutation differs between nodes
    /// (not a permutation by position only): at the finest levels most of the 24 occur. The
    /// request hashes `h` are `mix32` outputs (a degenerate `h` such as 0 makes the
    /// Laine–Karras multiplier 1 and reaches only 4 of the 24, still a bijection per node).
    #[test]
    fn the_index_scramble_permutes_each_morton_digit_by_a_function_of_the_digits_above() {
        let r = 8;
        for m in [0u32, 1, 2, 5, 16] {
            for h in [1u32, 2, 3, 0x51ed, 0xdead_beef].map(crate::qmc::mix32) {
                let images: Vec<u32> = (0..1u32 << 16)
                    .map(|z| permuted_morton(z, h, r, m))
                    .collect();
                assert!(
                    {
                        let mut seen = vec![false; 1 << 16];
                        images
                            .iter()
                            .all(|&p| !core::mem::replace(&mut seen[p as usize], true))
                    },
                    "π is not a bijection (M {m}, h {h:#x})"
                );
                for i in 0..r {
                    // perms[node] = the four images of digit i under that node, packed.
                    let nodes = 1usize << (2 * (r - 1 - i));
                    let mut perms = vec![u8::MAX; nodes];
                    let mut prefix_image = vec![u32::MAX; 1 << (2 * (r - i))];
                    for (z, &p) in images.iter().enumerate() {
                        let z = z as u32;
                        let prefix = (z >> (2 * i)) as usize;
                        let image = p >> (2 * i);
                        if prefix_image[prefix] == u32::MAX {
                            prefix_image[prefix] = image;
                        }
                        assert_eq!(
                            prefix_image[prefix], image,
                            "digit {i} of π({z:#x}) depends on a lower digit (M {m}, h {h:#x})"
                        );
                    }
                    let mut distinct = [false; 256];
                    for (node, slot) in perms.iter_mut().enumerate() {
                        let mut packed = 0u8;
                        let mut hit = [false; 4];
                        for d in 0..4 {
                            let image = prefix_image[node << 2 | d] & 3;
                            hit[image as usize] = true;
                            packed |= (image as u8) << (2 * d);
                        }
                        assert_eq!(hit, [true; 4], "digit {i} under node {node:#x} (M {m})");
                        *slot = packed;
                        distinct[packed as usize] = true;
                    }
                    let kinds = distinct.iter().filter(|&&b| b).count();
                    if nodes >= 64 {
                        assert!(
                            kinds >= 20,
                            "digit {i}: {kinds} of the 24 permutations over {nodes} nodes (M {m}, h {h:#x})"
                        );
                    } else if nodes >= 4 {
                        assert!(
                            kinds >= 2,
                            "digit {i}: one permutation for all {nodes} nodes"
                        );
                    }
                }
            }
        }
    }

    /// The digit steps make the scramble reach permutations of a digit that base 2 (flipping
    /// the digit's two bits one at a time) cannot: some node's permutation of the first digit
    /// is not an XOR-by-bits map. Without the marks it is base 2 exactly.
    #[test]
    fn the_digit_steps_reach_more_than_the_base_2_permutations() {
        let (mut base4, mut unmarked_base4) = (0, 0);
        for h in 0..64u32 {
            let h = crate::qmc::mix32(h);
            for node in 0..16u32 {
                let image = |d: u32, marks: u32| {
                    let z = node << 2 | d;
                    let reversed = (z << 16).reverse_bits();
                    (owen_scramble_reversed_base4(reversed, h, marks).reverse_bits() >> 16) & 3
                };
                for (marks, count) in [
                    (morton_digit_marks(8, 8), &mut base4),
                    (0, &mut unmarked_base4),
                ] {
                    let p: Vec<u32> = (0..4).map(|d| image(d, marks)).collect();
                    // Base 2 flips the digit's high bit by a constant and its low bit by a
                    // function of the high bit: digits 0 and 1 keep a common high bit.
                    let base_2 = p[0] >> 1 == p[1] >> 1;
                    if !base_2 {
                        *count += 1;
                    }
                }
            }
        }
        assert_eq!(unmarked_base4, 0);
        assert!(
            base4 > 64,
            "{base4} of 1024 digit permutations outside base 2"
        );
    }

    #[test]
    fn digit_marks_sit_on_the_morton_digits() {
        assert_eq!(morton_digit_marks(8, 0), 0x5555_0000);
        assert_eq!(morton_digit_marks(8, 1), 0x2aaa_8000);
        assert_eq!(morton_digit_marks(8, 16), 0x5555);
        assert_eq!(morton_digit_marks(0, 32), 0);
        assert_eq!(morton_digit_marks(15, 2), 0x1555_5555);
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

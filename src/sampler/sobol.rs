//! The padded, Owen-scrambled Sobol sampler, with 4D sets.

use super::hash::{dimension_hash, fold_seed, pixel_key, salt};
use super::{SamplePattern, Stream, check_samples_per_pixel};
use crate::Error;
use crate::qmc::owen_scramble_reversed;
use glam::{UVec2, UVec4};

/// The `index`-th point of the first two Sobol dimensions, unscrambled, as 0.32 fractions:
/// `x = Φ₂(index)` (the bit reversal) and `y = ⊕_{bit k of index set} v_k`, with the
/// direction numbers of the primitive polynomial `x + 1` (Joe and Kuo's table: s = 1, a = 0,
/// m₁ = 1, so `m_k = m_{k−1} ⊕ 2 m_{k−1}`, the rows of Pascal's triangle mod 2, and
/// `v_k = m_k · 2^{-k}`).
///
/// By Lucas' theorem `C(j, i)` is odd exactly when the bits of `i` are a subset of those of
/// `j`, so digit `i + 1` of `y` is the XOR of the index bits `j ⊇ i`: a superset-XOR
/// transform over the five bits of a bit position, done in five shift-and-mask steps, then
/// reversed into a fraction. Every aligned block of `2^m` consecutive points is a
/// (0, m, 2)-net in base 2.
///
/// ```
/// use vzorek::sampler::sobol_2d;
/// assert_eq!(sobol_2d(1), glam::UVec2::new(0x8000_0000, 0x8000_0000)); // (½, ½)
/// assert_eq!(sobol_2d(2), glam::UVec2::new(0x4000_0000, 0xC000_0000)); // (¼, ¾)
/// assert_eq!(sobol_2d(3), glam::UVec2::new(0xC000_0000, 0x4000_0000)); // (¾, ¼)
/// ```
#[inline]
pub fn sobol_2d(index: u32) -> UVec2 {
    UVec2::new(index.reverse_bits(), superset_xor(index).reverse_bits())
}

/// `⊕_{j ⊇ i} bit j of index` at every bit position `i` (Lucas: `C(j, i)` is odd exactly
/// when `i ⊆ j`), in five shift-and-mask steps: the reversed second Sobol coordinate.
#[inline(always)]
const fn superset_xor(index: u32) -> u32 {
    // Masks of the bit positions p whose bit k (of p itself) is 0.
    const POSITIONS_WITHOUT_BIT: [u32; 5] = [
        0x5555_5555,
        0x3333_3333,
        0x0f0f_0f0f,
        0x00ff_00ff,
        0x0000_ffff,
    ];
    let mut digits = index;
    let mut k = 0;
    while k < 5 {
        digits ^= (digits >> (1 << k)) & POSITIONS_WITHOUT_BIT[k];
        k += 1;
    }
    digits
}

/// The direction numbers `m_k` (k = 1 … 32) of Sobol dimensions 0–3: dimension 0 is the van
/// der Corput sequence (`m_k = 1`, `v_k = 2^-k`); dimensions 1–3 are the first three of
/// S. Joe and F. Y. Kuo's `new-joe-kuo-6.21201` (*Constructing Sobol sequences with better
/// two-dimensional projections*, SIAM J. Sci. Comput. 30, 2008): `(s, a, m) = (1, 0, [1])`,
/// `(2, 1, [1, 3])`, `(3, 1, [1, 3, 1])`, the primitive polynomials `x + 1`, `x² + x + 1`,
/// `x³ + x + 1`, continued by Bratley and Fox's recurrence
/// `m_k = 2a₁m_{k−1} ⊕ 2²a₂m_{k−2} ⊕ … ⊕ 2^{s−1}a_{s−1}m_{k−s+1} ⊕ 2^s m_{k−s} ⊕ m_{k−s}`.
const fn direction_numbers(degree: usize, coefficients: u32, initial: [u32; 3]) -> [u32; 32] {
    let mut m = [1u32; 32];
    let mut k = 0;
    while k < 32 {
        if k < degree {
            m[k] = initial[k];
        } else {
            let mut value = m[k - degree] ^ (m[k - degree] << degree);
            let mut i = 1;
            while i < degree {
                // a_i is bit (degree − 1 − i) of `coefficients` (a₁ the most significant).
                if coefficients >> (degree - 1 - i) & 1 == 1 {
                    value ^= m[k - i] << i;
                }
                i += 1;
            }
            m[k] = value;
        }
        k += 1;
    }
    m
}

/// `REVERSED[j][k]`: the bit reversal of dimension `j`'s direction number for index bit `k`,
/// `reverse(v_k · 2³²)`, which is the `k + 1`-bit reversal of `m_{k+1}`.
const REVERSED: [[u32; 32]; 4] = {
    let dims = [
        [1u32; 32],
        direction_numbers(1, 0, [1, 0, 0]),
        direction_numbers(2, 1, [1, 3, 0]),
        direction_numbers(3, 1, [1, 3, 1]),
    ];
    let mut out = [[0u32; 32]; 4];
    let mut j = 0;
    while j < 4 {
        let mut k = 0;
        while k < 32 {
            // v_k·2³² = m_{k+1} << (31 − k); its reversal keeps k + 1 bits.
            out[j][k] = (dims[j][k] << (31 - k)).reverse_bits();
            k += 1;
        }
        j += 1;
    }
    out
};

/// Byte tables of the reversed-domain generator matrices, two dimensions per `u64` entry:
/// `TABLES[p][c][b]` is the XOR over the set bits `t` of `b` of
/// `REVERSED[2p][31 − (8c + t)] | REVERSED[2p + 1][31 − (8c + t)] << 32`, so the reversed
/// Sobol coordinates of the index `reverse(r)` are four loads (one per byte `c` of `r`) and
/// three XORs per pair of dimensions. (Bit `t` of `r` is index bit `31 − t`.) 16 KiB; for
/// dimensions 0–1 they cost fewer instructions than the bit reversal and superset transform
/// (callgrind: 54.5 against 64.5 per dimension for two 2D requests).
#[cfg(target_pointer_width = "64")]
static TABLES: [[[u64; 256]; 4]; 2] = {
    let mut tables = [[[0u64; 256]; 4]; 2];
    let mut p = 0;
    while p < 2 {
        let mut c = 0;
        while c < 4 {
            let mut b = 0;
            while b < 256 {
                let mut entry = 0u64;
                let mut t = 0;
                while t < 8 {
                    if b >> t & 1 == 1 {
                        let k = 31 - (8 * c + t);
                        entry ^= REVERSED[2 * p][k] as u64 | (REVERSED[2 * p + 1][k] as u64) << 32;
                    }
                    t += 1;
                }
                tables[p][c][b] = entry;
                b += 1;
            }
            c += 1;
        }
        p += 1;
    }
    tables
};

/// The reversed Sobol coordinates `reverse(x_{2p})`, `reverse(x_{2p+1})` (low, high word) of
/// the index whose bit reversal is `r`. On targets with 32-bit pointers (wasm32, Cortex-M)
/// the same values come without the 16 KiB of tables: dimensions 0–1 by the bit reversal
/// and the superset transform, dimensions 2–3 by XORing the direction numbers of the set
/// bits (the golden vectors check that every target agrees).
#[cfg(not(target_pointer_width = "64"))]
#[inline(always)]
fn reversed_pair(pair: usize, r: u32) -> u64 {
    if pair == 0 {
        let index = r.reverse_bits();
        return index as u64 | (superset_xor(index) as u64) << 32;
    }
    let (mut low, mut high, mut bits) = (0u32, 0u32, r);
    while bits != 0 {
        // Bit t of r is index bit 31 − t.
        let k = 31 - bits.trailing_zeros() as usize;
        low ^= REVERSED[2][k];
        high ^= REVERSED[3][k];
        bits &= bits - 1;
    }
    low as u64 | (high as u64) << 32
}

/// The reversed Sobol coordinates `reverse(x_{2p})`, `reverse(x_{2p+1})` (low, high word) of
/// the index whose bit reversal is `r`.
#[cfg(target_pointer_width = "64")]
#[inline(always)]
fn reversed_pair(pair: usize, r: u32) -> u64 {
    let t = &TABLES[pair];
    t[0][(r & 0xff) as usize]
        ^ t[1][(r >> 8 & 0xff) as usize]
        ^ t[2][(r >> 16 & 0xff) as usize]
        ^ t[3][(r >> 24) as usize]
}

/// The `index`-th point of Sobol dimensions 0–3, unscrambled, as 0.32 fractions:
/// `x_j = ⊕_{bit k of index set} v_{j,k}` with the direction numbers of
/// S. Joe and F. Y. Kuo (dimension 0 is `Φ₂(index)`); see [`sobol_2d`] for the first two.
///
/// ```
/// use vzorek::sampler::sobol_4d;
/// assert_eq!(sobol_4d(1), glam::UVec4::splat(0x8000_0000)); // (½, ½, ½, ½)
/// assert_eq!(sobol_4d(2).z, 0xC000_0000); // m₂ = 3: v₂ = 0.11₂
/// ```
#[inline]
pub fn sobol_4d(index: u32) -> UVec4 {
    let r = index.reverse_bits();
    let (a, b) = (reversed_pair(0, r), reversed_pair(1, r));
    UVec4::new(
        (a as u32).reverse_bits(),
        ((a >> 32) as u32).reverse_bits(),
        (b as u32).reverse_bits(),
        ((b >> 32) as u32).reverse_bits(),
    )
}

/// The padded, Owen-scrambled Sobol sampler: [`Stream`] over [`SobolPattern`].
///
/// ```
/// use vzorek::sampler::{Sampler, Sobol};
/// let mut s = Sobol::new(16, 4).unwrap();
/// let mut quadrants = [0; 4];
/// for i in 0..16 {
///     s.start_pixel_sample(glam::UVec2::new(2, 3), i);
///     let u = s.next_2d();
///     quadrants[(u.y * 2.0) as usize * 2 + (u.x * 2.0) as usize] += 1;
/// }
/// assert_eq!(quadrants, [4; 4]);
/// assert!(Sobol::new(0, 1).is_err());
/// ```
pub type Sobol = Stream<SobolPattern>;

/// Padded Sobol samples with Owen scrambling (B. Burley, *Practical Hash-based Owen
/// Scrambling*, JCGT 9(4), 2020; padding as in PBRT-v4's `PaddedSobolSampler`; 4D sets as in
/// Cycles' `sobol_burley` and OpenQMC).
///
/// Every request at dimension `d` (1D, 2D or 4D) is its own randomisation of Sobol
/// dimensions 0–3, truncated to the request's width, so a 2D request gives the first two
/// coordinates of the 4D request at the same `d`. Exactly, in 32-bit integer operations
/// (`mix32` = `lowbias32`, `LK` = [`crate::qmc::owen_scramble_reversed`], `rev` = bit reversal):
///
/// 1. at construction, `s = mix32(mix32(seed_hi ⊕ 0x510e527f) ⊕ seed_lo)`;
/// 2. per pixel sample, `k = mix32(s ⊕ pixel.x ⊕ rotl(pixel.y, 16))` and `ρ = rev(index)`;
/// 3. per request, `h = mix32(k + d·0x9e3779b9)` (the one hash), `g = h ⊕ 0x9b05688c`;
/// 4. the shuffled index `i' = rev(r)`, `r = LK(ρ, h)`: an Owen scramble of the index bits,
///    so the first `2^m` indices of a pixel map onto one aligned block of `2^m` Sobol points;
/// 5. coordinate `j`: `x_j = rev(LK(rev(sobol_j(i')), rotr(g, 8j)))`, an Owen scramble of
///    [`sobol_4d`]`(i')` (the reversed coordinates come from byte tables indexed by `r`).
///
/// So every power-of-two prefix of a pixel's samples is a fully Owen-scrambled (0, m, 2)-net
/// in each coordinate pair of (0, 1) (Sobol dimensions 0–1 form a (0, 2)-sequence; pairs with
/// dimensions 2 and 3 have t > 0), which gives RMSE falling as `N^-1.5` on smooth 2D
/// integrands. It is progressive: the sample count need not be known in advance; every `u32`
/// index is valid (2³² points per pixel, then the sequence wraps with the index), and
/// dimensions wrap at 2³². `samples_per_pixel` is only reported.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SobolPattern {
    samples_per_pixel: u32,
    seed: u32,
}

impl SobolPattern {
    /// The hashes of the request at `dimension`: the shuffled reversed index `r` and the
    /// coordinate-scramble seed `g`.
    #[inline(always)]
    fn request(key: &UVec2, dimension: u32) -> (u32, u32) {
        let h = dimension_hash(key.x, dimension);
        let r = owen_scramble_reversed(key.y, h);
        // The coordinate seeds are byte rotations of one word, as OpenQMC derives its four
        // dimension seeds (`rotate_bytes`); the salt keeps coordinate 0's apart from the
        // shuffle's.
        (r, h ^ salt::SOBOL_COORDINATES)
    }

    /// Owen-scrambles two reversed coordinates (low, high word of `pair`) with seeds `a`, `b`
    /// and reverses them back: `(x_low, x_high)`.
    #[inline(always)]
    fn scramble_pair(pair: u64, a: u32, b: u32) -> UVec2 {
        let low = owen_scramble_reversed(pair as u32, a) as u64;
        let high = owen_scramble_reversed((pair >> 32) as u32, b) as u64;
        // One 64-bit reversal reverses both words and swaps them.
        let both = (high << 32 | low).reverse_bits();
        UVec2::new((both >> 32) as u32, both as u32)
    }
}

impl SamplePattern for SobolPattern {
    /// `(k, ρ)`: the pixel key and the reversed index.
    type Key = UVec2;

    fn new(samples_per_pixel: u32, seed: u64) -> Result<SobolPattern, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(SobolPattern {
            samples_per_pixel,
            seed: fold_seed(seed, salt::SOBOL),
        })
    }

    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    #[inline]
    fn key(&self, pixel: UVec2, index: u32) -> UVec2 {
        UVec2::new(pixel_key(self.seed, pixel), index.reverse_bits())
    }

    #[inline]
    fn bits_1d(&self, key: &UVec2, dimension: u32) -> u32 {
        let (r, g) = Self::request(key, dimension);
        // Dimension 0 of the shuffled index rev(r), reversed, is r's reversal reversed: i'.
        owen_scramble_reversed(r.reverse_bits(), g).reverse_bits()
    }

    #[inline]
    fn bits_2d(&self, key: &UVec2, dimension: u32) -> UVec2 {
        let (r, g) = Self::request(key, dimension);
        Self::scramble_pair(reversed_pair(0, r), g, g.rotate_right(8))
    }

    #[inline]
    fn bits_4d(&self, key: &UVec2, dimension: u32) -> UVec4 {
        let (r, g) = Self::request(key, dimension);
        let a = Self::scramble_pair(reversed_pair(0, r), g, g.rotate_right(8));
        let b = Self::scramble_pair(reversed_pair(1, r), g.rotate_right(16), g.rotate_right(24));
        UVec4::new(a.x, a.y, b.x, b.y)
    }
}

#[cfg(test)]
mod tests {
    use super::{REVERSED, sobol_2d, sobol_4d};

    /// The second dimension from its direction numbers, the textbook way.
    fn sobol_y_from_direction_numbers(index: u32) -> u32 {
        let (mut y, mut m) = (0u32, 1u64);
        for k in 0..32 {
            if index >> k & 1 == 1 {
                y ^= (m << (31 - k)) as u32;
            }
            m ^= m << 1;
        }
        y
    }

    #[test]
    fn superset_transform_matches_the_direction_numbers() {
        for index in (0..1u32 << 16).chain([u32::MAX, 0x8000_0000, 0xdead_beef, 0x1234_5678]) {
            assert_eq!(
                sobol_2d(index).y,
                sobol_y_from_direction_numbers(index),
                "{index}"
            );
        }
    }

    #[test]
    fn direction_numbers_match_joe_kuo() {
        // Reversed direction numbers of dimensions 2 and 3 (Joe–Kuo d = 3, 4), bits 0..10, as
        // sobol_burley 0.5 generates them from new-joe-kuo-6.256.
        let dim2 = [0x1, 0x3, 0x6, 0x9, 0x17, 0x3a, 0x71, 0xa3, 0x116, 0x339];
        let dim3 = [0x1, 0x3, 0x4, 0xa, 0x1f, 0x2e, 0x45, 0xc9, 0x11b, 0x2a4];
        assert_eq!(REVERSED[2][..10], dim2);
        assert_eq!(REVERSED[3][..10], dim3);
        for (k, &v) in REVERSED[0].iter().enumerate() {
            assert_eq!(v, 1 << k);
        }
    }

    #[test]
    fn tables_match_the_first_two_dimensions_and_the_direction_numbers() {
        for index in (0..1u32 << 16).chain([u32::MAX, 0x8000_0000, 0xdead_beef, 0x1234_5678]) {
            let p = sobol_4d(index);
            assert_eq!(
                (p.x, p.y),
                (sobol_2d(index).x, sobol_2d(index).y),
                "{index}"
            );
            for (j, directions) in REVERSED.iter().enumerate().skip(2) {
                let expected = (0..32)
                    .filter(|k| index >> k & 1 == 1)
                    .fold(0u32, |acc, k| acc ^ directions[k].reverse_bits());
                assert_eq!(p.to_array()[j], expected, "{index} dimension {j}");
            }
        }
    }
}

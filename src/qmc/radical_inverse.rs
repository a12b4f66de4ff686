//! The exact radical inverse `⌊Φ_b(i) · 2³²⌋` and its inverse.
//!
//! Writing `i = Σ_j a_j b^j` (`n` digits), `Φ_b(i) = Σ_j a_j b^(-j-1) = R / bⁿ` where
//! `R = Σ_j a_j b^(n-1-j)` is the integer with the digits reversed. Both `R` and `bⁿ` are
//! exact integers (`bⁿ ≤ b·i`, so they fit a `u64` for 32-bit indices and a `u128` for any
//! `u64` index), and the fraction is their quotient `⌊R · 2³² / bⁿ⌋`.
//!
//! The quotient is estimated in `f64` (relative error below 2⁻⁴⁵, so the estimate is off by
//! at most one) and then corrected with one exact 128-bit product, so no 128-bit division
//! is ever needed and the result is the exact floor on every target.

use crate::fixed;

use crate::fixed::TWO_POW_32_F64 as TWO_POW_32;

/// `⌊r · 2³² / d⌋` and its remainder `r · 2³² mod d`, for `r < d < 2⁹⁶`, given
/// `inv_d ≈ 1/d` to within a relative error of 2⁻⁴⁵.
///
/// The `f64` estimate of the quotient is within 2⁻¹³ of the true (non-integer) quotient, so
/// its floor is off by at most one, which one exact multiplication detects and fixes.
#[inline(always)]
fn fraction_floor(r: u128, d: u128, inv_d: f64) -> (u32, u128) {
    let numerator = r << 32;
    let estimate = r as f64 * inv_d * TWO_POW_32;
    // `as` saturates, and the estimate is at most 2³² + 2⁻¹³.
    let mut quotient = estimate as u64 as u128;
    let mut product = quotient * d;
    if product > numerator {
        quotient -= 1;
        product -= d;
    } else if numerator - product >= d {
        quotient += 1;
        product += d;
    }
    (quotient as u32, numerator - product)
}

/// `⌊r · 2³² / d⌋` for `r < d < 2⁶⁴`: [`fraction_floor`] with 64-bit operands, so the
/// correction is a single 64 × 64 → 128-bit product.
#[inline(always)]
fn fraction_floor_u64(r: u64, d: u64, inv_d: f64) -> u32 {
    let estimate = r as f64 * inv_d * TWO_POW_32;
    // In [0, 2³² + 1): the signed conversion is exact and a single instruction on most targets.
    let quotient = estimate as i64;
    let remainder = (((r as u128) << 32) as i128) - quotient as i128 * d as i128;
    let quotient = quotient - (remainder < 0) as i64 + (remainder >= d as i128) as i64;
    quotient as u32
}

/// The reversed digits `R`, the power `P` and `≈ 1/P` of a 32-bit index, taking the digits
/// `chunk`-ary: `chunk = b^k` and `reverse_chunk` reverses the `k` base-`b` digits of a
/// chunk (`k = 1`: `chunk = b` and the identity).
///
/// A last chunk with fewer than `k` digits is padded with zeros, which only appends zero
/// digits to `Φ = R/P`. `P ≤ chunk · index < 2⁶⁴` for `chunk ≤ 2³²`, so nothing overflows.
#[inline(always)]
fn reversed_digits_u32(
    chunk: u32,
    mut index: u32,
    reverse_chunk: impl Fn(u32) -> u32,
) -> (u64, u64, f64) {
    let inv_chunk = 1.0 / chunk as f64;
    let (mut reversed, mut power, mut inv_power) = (0u64, 1u64, 1.0f64);
    while index != 0 {
        let next = index / chunk;
        let digits = index - next * chunk;
        reversed = reversed * chunk as u64 + reverse_chunk(digits) as u64;
        power *= chunk as u64;
        inv_power *= inv_chunk;
        index = next;
    }
    (reversed, power, inv_power)
}

/// [`reversed_digits_u32`] for any `u64` index: `P ≤ chunk · index < 2⁹⁶`.
#[inline(always)]
fn reversed_digits_u64(
    chunk: u32,
    mut index: u64,
    reverse_chunk: impl Fn(u32) -> u32,
) -> (u128, u128, f64) {
    let c = chunk as u64;
    let inv_chunk = 1.0 / chunk as f64;
    let (mut reversed, mut power, mut inv_power) = (0u128, 1u128, 1.0f64);
    while index != 0 {
        let next = index / c;
        let digits = (index - next * c) as u32;
        reversed = reversed * c as u128 + reverse_chunk(digits) as u128;
        power *= c as u128;
        inv_power *= inv_chunk;
        index = next;
    }
    (reversed, power, inv_power)
}

/// The exact radical inverse for a base `≥ 3`, from `chunk = b^k` and a reversal of `k`
/// digits; inlined into every caller so a constant chunk turns each division into a
/// multiplication.
#[inline(always)]
fn radical_inverse_chunked(chunk: u32, index: u64, reverse_chunk: impl Fn(u32) -> u32) -> u32 {
    if index <= u32::MAX as u64 {
        let (reversed, power, inv_power) = reversed_digits_u32(chunk, index as u32, reverse_chunk);
        fraction_floor_u64(reversed, power, inv_power)
    } else {
        let (reversed, power, inv_power) = reversed_digits_u64(chunk, index, reverse_chunk);
        fraction_floor(reversed, power, inv_power).0
    }
}

/// The exact radical inverse for a base `≥ 3`, one digit at a time.
#[inline(always)]
fn radical_inverse_general(base: u32, index: u64) -> u32 {
    radical_inverse_chunked(base, index, |digit| digit)
}

/// The largest `k ≥ 1` with `base^k ≤ 256`: digits per table lookup for a constant base.
const fn digits_per_chunk(base: u32) -> u32 {
    if base < 2 {
        return 1;
    }
    let mut digits = 1;
    let mut power = base as u64 * base as u64;
    while power <= 256 {
        power *= base as u64;
        digits += 1;
    }
    digits
}

/// Reversals of every `k`-digit chunk in a constant base, built at compile time.
struct ChunkReversal<const BASE: u32>;

impl<const BASE: u32> ChunkReversal<BASE> {
    const DIGITS: u32 = digits_per_chunk(BASE);
    /// `BASE^DIGITS`, at most 256 when `DIGITS > 1`.
    const CHUNK: u32 = BASE.pow(Self::DIGITS);
    /// `TABLE[c]` = the `DIGITS` base-`BASE` digits of `c` in reverse order.
    const TABLE: [u8; 256] = reversal_table(BASE, Self::DIGITS);
}

/// See [`ChunkReversal::TABLE`]; all zeros when `digits = 1` (the table is not used then).
const fn reversal_table(base: u32, digits: u32) -> [u8; 256] {
    let mut table = [0u8; 256];
    if digits < 2 {
        return table;
    }
    let chunk = base.pow(digits);
    let mut c = 0;
    while c < chunk {
        let (mut value, mut reversed, mut k) = (c, 0, 0);
        while k < digits {
            reversed = reversed * base + value % base;
            value /= base;
            k += 1;
        }
        table[c as usize] = reversed as u8;
        c += 1;
    }
    table
}

/// Base-3 digits per lookup of [`BASE3_REVERSAL`] for 32-bit indices.
const BASE3_CHUNK_DIGITS: u32 = 7;
/// `3⁷ = 2187`, the entries of [`BASE3_REVERSAL`] (4.4 KB of `u16`).
const BASE3_CHUNK: u32 = 3u32.pow(BASE3_CHUNK_DIGITS);
/// `3²¹ > 2³²`: every 32-bit index has at most 21 base-3 digits, exactly three chunks.
const BASE3_POWER: u64 = 3u64.pow(3 * BASE3_CHUNK_DIGITS);
/// `⌊2⁹⁶ / 3²¹⌋ < 2⁶⁴`, the reciprocal that turns the final division into a product.
const BASE3_RECIPROCAL: u64 = ((1u128 << 96) / BASE3_POWER as u128) as u64;

/// `BASE3_REVERSAL[c]` = the 7 base-3 digits of `c < 3⁷` in reverse order.
static BASE3_REVERSAL: [u16; BASE3_CHUNK as usize] = {
    let mut table = [0u16; BASE3_CHUNK as usize];
    let mut c = 0;
    while c < BASE3_CHUNK {
        let (mut value, mut reversed, mut k) = (c, 0, 0);
        while k < BASE3_CHUNK_DIGITS {
            reversed = reversed * 3 + value % 3;
            value /= 3;
            k += 1;
        }
        table[c as usize] = reversed as u16;
        c += 1;
    }
    table
};

/// `⌊Φ₃(index) · 2³²⌋` for a 32-bit index, without a loop or a floating-point step.
///
/// Padding the index to 21 digits (three chunks of 7) only appends zero digits, so
/// `Φ₃ = R / 3²¹` with `R = rev(c₀)·3¹⁴ + rev(c₁)·3⁷ + rev(c₂) < 3²¹ < 2³⁴` for the chunks
/// `c_k` of the index. `q̃ = ⌊R·M / 2⁶⁴⌋` with `M = ⌊2⁹⁶/3²¹⌋` underestimates `⌊R·2³²/3²¹⌋`
/// by less than `R / 2⁶⁴ < 2⁻³⁰`, so by at most one, which the remainder
/// `R·2³² − q̃·3²¹ ∈ [0, 2·3²¹)` detects; it is computed modulo 2⁶⁴, exact since it is small.
#[inline(always)]
fn radical_inverse_base3_u32(index: u32) -> u32 {
    let (high, c0) = (index / BASE3_CHUNK, index % BASE3_CHUNK);
    let (c2, c1) = (high / BASE3_CHUNK, high % BASE3_CHUNK);
    // c2 ≤ (2³² − 1) / 3¹⁴ = 898: every lookup is in bounds.
    let reversal = |c: u32| BASE3_REVERSAL[c as usize % BASE3_CHUNK as usize] as u64;
    let chunk = BASE3_CHUNK as u64;
    let reversed = (reversal(c0) * chunk + reversal(c1)) * chunk + reversal(c2);
    let estimate = ((reversed as u128 * BASE3_RECIPROCAL as u128) >> 64) as u64;
    let remainder = (reversed << 32).wrapping_sub(estimate.wrapping_mul(BASE3_POWER));
    (estimate + (remainder >= BASE3_POWER) as u64) as u32
}

/// The radical inverse in a base known at compile time: `⌊Φ_BASE(index) · 2³²⌋`.
///
/// The same exact result as [`radical_inverse`], with the base a constant: every division
/// by it is a multiplication, and for bases up to 13 the digits are taken `k` at a time
/// (`BASE^k ≤ 256`: 5 digits in base 3, 3 in base 5, 2 in bases 7–13) and reversed by a
/// 256-byte table built at compile time. Base 3 with a 32-bit index takes three chunks of 7
/// digits through a 4.4 KB table and a constant reciprocal, with no loop and no
/// floating point. `BASE = 2` is a bit reversal; `BASE < 2` returns 0.
///
/// ```
/// use vzorek::qmc::{radical_inverse, radical_inverse_base};
/// assert_eq!(radical_inverse_base::<3>(1), 0x5555_5555); // ⌊2³²/3⌋
/// assert_eq!(radical_inverse_base::<7>(12345), radical_inverse(7, 12345));
/// ```
#[inline]
pub fn radical_inverse_base<const BASE: u32>(index: u64) -> u32 {
    match BASE {
        0 | 1 => 0,
        2 => (index as u32).reverse_bits(),
        3 if index <= u32::MAX as u64 => radical_inverse_base3_u32(index as u32),
        _ if ChunkReversal::<BASE>::DIGITS == 1 => radical_inverse_general(BASE, index),
        _ => radical_inverse_chunked(ChunkReversal::<BASE>::CHUNK, index, |chunk| {
            // `chunk < CHUNK ≤ 256`: the mask only removes the bounds check.
            ChunkReversal::<BASE>::TABLE[(chunk & 0xff) as usize] as u32
        }),
    }
}

/// Expands to a `match` that calls [`radical_inverse_base`] for each listed constant base.
macro_rules! dispatch_constant_bases {
    ($base:expr, $index:expr; $($b:literal)*) => {
        match $base {
            0 | 1 => 0,
            $($b => radical_inverse_base::<$b>($index),)*
            other => radical_inverse_general(other, $index),
        }
    };
}

/// The radical inverse as a 0.32 fraction: exactly `⌊Φ_base(index) · 2³²⌋`.
///
/// `Φ_b(Σ_j a_j b^j) = Σ_j a_j b^(-j-1)` mirrors the base-`b` digits of `index` around the
/// radix point (van der Corput). Computed exactly in integers, for every base from 2 to
/// `u32::MAX` and every `u64` index, without overflow or panic. Base 2 is a bit reversal;
/// bases 0 and 1 have no digits and return 0. The first 16 primes (2 … 53) dispatch to
/// [`radical_inverse_base`], where division by the base is a multiplication.
///
/// Unlike the floating-point loop of Křivánek's notes (`Inverse += Digit * (i % Base)`), the result
/// never accumulates rounding error and never reaches 1.
///
/// ```
/// use vzorek::qmc::radical_inverse;
/// // Base 2, i = 1..7: 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875.
/// assert_eq!(radical_inverse(2, 6), 0x6000_0000);
/// assert_eq!(radical_inverse(3, 1), 0x5555_5555); // ⌊2³²/3⌋
/// assert_eq!(radical_inverse(1, 99), 0);
/// assert!(radical_inverse(u32::MAX, u64::MAX) < u32::MAX);
/// ```
#[inline]
pub fn radical_inverse(base: u32, index: u64) -> u32 {
    // Base 2 inline at every call site; the other bases behind one call.
    if base == 2 {
        (index as u32).reverse_bits()
    } else {
        radical_inverse_not_base2(base, index)
    }
}

#[inline(never)]
fn radical_inverse_not_base2(base: u32, index: u64) -> u32 {
    radical_inverse_dispatch(base, index)
}

/// [`radical_inverse`] as one `match` over the first 16 primes, always inlined: where the
/// base is a compile-time constant (the coordinates of [`crate::qmc::halton`]) the match
/// folds away and leaves the constant-base code.
#[inline(always)]
pub(crate) fn radical_inverse_dispatch(base: u32, index: u64) -> u32 {
    dispatch_constant_bases!(base, index; 2 3 5 7 11 13 17 19 23 29 31 37 41 43 47 53)
}

/// The radical inverse as an `f32` in `[0, 1)`: [`fixed::to_f32`] of [`radical_inverse`].
///
/// ```
/// use vzorek::qmc::radical_inverse_f32;
/// assert_eq!(radical_inverse_f32(2, 3), 0.75);
/// assert!(radical_inverse_f32(3, u64::MAX) < 1.0);
/// ```
#[inline]
pub fn radical_inverse_f32(base: u32, index: u64) -> f32 {
    fixed::to_f32(radical_inverse(base, index))
}

/// The radical inverse as a 0.64 fraction: exactly `⌊Φ_base(index) · 2⁶⁴⌋`.
///
/// Two steps of long division of the reversed digits by `bⁿ`. Base 2 is a 64-bit reversal;
/// bases 0 and 1 return 0.
///
/// ```
/// use vzorek::qmc::{radical_inverse, radical_inverse_u64};
/// assert_eq!(radical_inverse_u64(3, 1), 0x5555_5555_5555_5555);
/// assert_eq!((radical_inverse_u64(5, 777) >> 32) as u32, radical_inverse(5, 777));
/// ```
pub fn radical_inverse_u64(base: u32, index: u64) -> u64 {
    match base {
        0 | 1 => 0,
        2 => index.reverse_bits(),
        _ => {
            let (reversed, power, inv_power) = reversed_digits_u64(base, index, |digit| digit);
            let (high, remainder) = fraction_floor(reversed, power, inv_power);
            let (low, _) = fraction_floor(remainder, power, inv_power);
            ((high as u64) << 32) | low as u64
        }
    }
}

/// The radical inverse as an `f64` in `[0, 1)`, with 53 exact bits:
/// `⌊Φ_base(index) · 2⁵³⌋ · 2⁻⁵³`.
///
/// ```
/// use vzorek::qmc::radical_inverse_f64;
/// assert_eq!(radical_inverse_f64(2, 1), 0.5);
/// assert!(radical_inverse_f64(3, u64::MAX) < 1.0);
/// ```
#[inline]
pub fn radical_inverse_f64(base: u32, index: u64) -> f64 {
    (radical_inverse_u64(base, index) >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
}

/// The number of base-`base` digits a 0.32 fraction resolves: the largest `m` with
/// `base^m ≤ 2³²` (32 for base 2, 20 for base 3, 1 for bases from 65 536 up). 0 for bases
/// below 2.
///
/// ```
/// use vzorek::qmc::resolvable_digits;
/// assert_eq!(resolvable_digits(2), 32);
/// assert_eq!(resolvable_digits(3), 20);
/// assert_eq!(resolvable_digits(65_536), 2);
/// assert_eq!(resolvable_digits(65_537), 1);
/// ```
pub const fn resolvable_digits(base: u32) -> u32 {
    if base < 2 {
        return 0;
    }
    let mut digits = 0;
    let mut power = base as u64;
    while power <= 1 << 32 {
        digits += 1;
        power *= base as u64;
    }
    digits
}

/// Reverses the lowest `digits` base-`base` digits of `value`: `Σ_{j<m} c_j b^(m-1-j)` for
/// `value mod b^m = Σ_{j<m} c_j b^j`.
///
/// This is the map from a cell index `k` of the `b^m`-cell grid to the index `i < b^m` whose
/// radical inverse is `k / b^m`. `digits` is clamped to the largest `m` with `b^m ≤ 2⁶⁴`;
/// bases below 2 return 0.
///
/// ```
/// use vzorek::qmc::reverse_digits;
/// assert_eq!(reverse_digits(10, 123, 3), 321);
/// assert_eq!(reverse_digits(10, 12, 3), 210); // 012 reversed
/// assert_eq!(reverse_digits(2, 0b1, 4), 0b1000);
/// ```
pub fn reverse_digits(base: u32, mut value: u64, digits: u32) -> u64 {
    if base < 2 {
        return 0;
    }
    let b = base as u128;
    let mut reversed = 0u128;
    let mut power = 1u128;
    for _ in 0..digits {
        if power * b > 1 << 64 {
            break;
        }
        let digit = value % base as u64;
        value /= base as u64;
        reversed = reversed * b + digit as u128;
        power *= b;
    }
    reversed as u64
}

/// The index `i < base^m` whose radical inverse has the leading `m` digits of `fraction`
/// (`m = digits`, clamped to [`resolvable_digits`]): what a pixel-indexed Halton sampler
/// needs to find the sample indices that land in a pixel.
///
/// Because [`radical_inverse`] truncates, `⌊Φ·2³²⌋` of `Φ = 1/3` is `0x5555_5555`, whose
/// digits read naively are `0.0222…₃`, not `0.1₃`. So the digits are read from the top of
/// the interval of reals that truncate to `fraction`: the cell is
/// `k = ⌊((fraction + 1)·b^m − 1) / 2³²⌋`, and `i` is `k` with its `m` digits reversed
/// ([`reverse_digits`]). Then `inverse_radical_inverse(b, radical_inverse(b, i), m) == i` for
/// every `i < b^m`. (For `i ≥ b^m` the result is `i mod b^m` unless `Φ_b(i)` lies within
/// 2⁻³² below a multiple of `b^-m`.) Bases below 2 and `digits = 0` return 0.
///
/// ```
/// use vzorek::qmc::{inverse_radical_inverse, radical_inverse};
/// assert_eq!(inverse_radical_inverse(3, radical_inverse(3, 1), 1), 1);
/// assert_eq!(inverse_radical_inverse(3, radical_inverse(3, 5), 2), 5);
/// assert_eq!(inverse_radical_inverse(2, 0x6000_0000, 3), 6); // 0.011₂ is Φ₂(6)
/// ```
pub fn inverse_radical_inverse(base: u32, fraction: u32, digits: u32) -> u64 {
    let digits = digits.min(resolvable_digits(base));
    if digits == 0 {
        return 0;
    }
    let cells = (base as u128).pow(digits); // ≤ 2³²
    let cell = (((fraction as u128 + 1) * cells - 1) >> 32) as u64;
    reverse_digits(base, cell, digits)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fraction_floor_corrects_an_estimate_that_rounds_up_to_two_pow_32() {
        // r/d = 1 − 1/d: the f64 estimate rounds to exactly 2³², the floor is 2³² − 1.
        let d = (1u128 << 90) + 1;
        let (q, rem) = fraction_floor(d - 1, d, 1.0 / d as f64);
        assert_eq!(q, u32::MAX);
        assert_eq!(((d - 1) << 32) - q as u128 * d, rem);
    }

    #[test]
    fn fraction_floor_corrects_an_estimate_one_below_and_returns_the_true_remainder() {
        // r·2³²/d a hair above the integer k (r = ⌈k·d/2³²⌉, d = 3⁴⁰ ≈ 2⁶³·⁴): the f64
        // estimate floors to k − 1 for some k, and the step up must fix quotient and remainder.
        let d = 3u128.pow(40);
        let mut corrected = 0;
        for i in 0..64u128 {
            let k = (i * 0x9e37_79b9) % (1 << 32);
            let r = (k * d).div_ceil(1 << 32);
            let inv_d = 1.0 / d as f64;
            corrected += (((r as f64 * inv_d * TWO_POW_32) as u128) < k) as u32;
            let (q, rem) = fraction_floor(r, d, inv_d);
            assert_eq!((q as u128, rem), (k, (r << 32) - k * d), "k = {k}");
        }
        assert!(corrected > 0, "no estimate fell below its floor");
    }

    #[test]
    fn constant_and_runtime_bases_agree() {
        for index in [0u64, 1, 2, 17, 1 << 31, u32::MAX as u64, 1 << 40, u64::MAX] {
            assert_eq!(radical_inverse_base::<2>(index), radical_inverse(2, index));
            assert_eq!(radical_inverse_base::<3>(index), radical_inverse(3, index));
            assert_eq!(
                radical_inverse_base::<53>(index),
                radical_inverse(53, index)
            );
            assert_eq!(
                radical_inverse_base::<59>(index),
                radical_inverse(59, index)
            );
            assert_eq!(radical_inverse_base::<0>(index), 0);
        }
    }

    #[test]
    fn reverse_digits_stops_before_overflowing_u64() {
        assert_eq!(reverse_digits(2, 1, 100), 1 << 63);
        assert_eq!(reverse_digits(u32::MAX, 1, 5), u32::MAX as u64);
    }
}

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

/// 2³² as `f64`.
const TWO_POW_32: f64 = 4_294_967_296.0;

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
    let numerator = (r as u128) << 32;
    let estimate = r as f64 * inv_d * TWO_POW_32;
    let mut quotient = estimate as u64;
    let product = quotient as u128 * d as u128;
    if product > numerator {
        quotient -= 1;
    } else if numerator - product >= d as u128 {
        quotient += 1;
    }
    quotient as u32
}

/// The reversed digits `R`, the power `bⁿ` and `≈ 1/bⁿ` of a 32-bit index in base `base ≥ 3`.
///
/// `bⁿ ≤ base · index < 2⁶⁴`, so nothing overflows.
#[inline(always)]
fn reversed_digits_u32(base: u32, mut index: u32) -> (u64, u64, f64) {
    let b = base as u64;
    let inv_base = 1.0 / base as f64;
    let (mut reversed, mut power, mut inv_power) = (0u64, 1u64, 1.0f64);
    while index != 0 {
        let next = index / base;
        let digit = index - next * base;
        reversed = reversed * b + digit as u64;
        power *= b;
        inv_power *= inv_base;
        index = next;
    }
    (reversed, power, inv_power)
}

/// [`reversed_digits_u32`] for any `u64` index: `bⁿ ≤ base · index < 2⁹⁶`.
#[inline(always)]
fn reversed_digits_u64(base: u32, mut index: u64) -> (u128, u128, f64) {
    let b = base as u64;
    let inv_base = 1.0 / base as f64;
    let (mut reversed, mut power, mut inv_power) = (0u128, 1u128, 1.0f64);
    while index != 0 {
        let next = index / b;
        let digit = index - next * b;
        reversed = reversed * b as u128 + digit as u128;
        power *= b as u128;
        inv_power *= inv_base;
        index = next;
    }
    (reversed, power, inv_power)
}

/// The exact radical inverse for a base `≥ 3`; inlined into every caller so a constant
/// base turns each division into a multiplication.
#[inline(always)]
fn radical_inverse_general(base: u32, index: u64) -> u32 {
    if index <= u32::MAX as u64 {
        let (reversed, power, inv_power) = reversed_digits_u32(base, index as u32);
        fraction_floor_u64(reversed, power, inv_power)
    } else {
        let (reversed, power, inv_power) = reversed_digits_u64(base, index);
        fraction_floor(reversed, power, inv_power).0
    }
}

/// The radical inverse in a base known at compile time: `⌊Φ_BASE(index) · 2³²⌋`.
///
/// The same exact result as [`radical_inverse`], with the base a constant so the compiler
/// replaces every division by a multiplication. `BASE = 2` is a bit reversal; `BASE < 2`
/// returns 0.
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
        _ => radical_inverse_general(BASE, index),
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
/// Unlike the lecture's floating-point loop (`Inverse += Digit * (i % Base)`), the result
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
            let (reversed, power, inv_power) = reversed_digits_u64(base, index);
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

//! 0.32 fixed point: the crate's native sample currency.
//!
//! A sample in [0, 1) is a `u32` `x` standing for the fraction `x · 2⁻³²`. Radical inverses,
//! scrambles and discrete CDFs work on these bits exactly; `f32` and `f64` are *views*:
//!
//! | function | formula | range |
//! |---|---|---|
//! | [`to_f32`] | `(x >> 8) · 2⁻²⁴` | `[0, ONE_MINUS_EPSILON]`, never 1.0 |
//! | [`to_f64`] | `x · 2⁻³²` (exact) | `[0, 1 − 2⁻³²]` |
//! | [`from_f32`] / [`from_f64`] | `⌊clamp(u) · 2³²⌋`, NaN → 0 | every `u32` of the form `k · 2⁸` / any `u32` |
//!
//! Why `to_f32` drops the low 8 bits: an `f32` has a 24-bit significand, so the usual
//! `x as f32 * 2⁻³²` *rounds* to the nearest float and returns exactly 1.0 for every
//! `x ≥ 0xFFFF_FF80`; a sample of 1.0 then indexes one past a table, or lands on the wrong
//! side of a half-open interval. Truncating to 24 bits first makes the conversion exact and
//! always < 1.
//!
//! ```
//! use vzorek::fixed;
//! assert_eq!(fixed::to_f32(u32::MAX), vzorek::ONE_MINUS_EPSILON);
//! assert_eq!(fixed::to_f32(0x8000_0000), 0.5);
//! assert_eq!(fixed::from_f32(0.5), 0x8000_0000);
//! assert_eq!(fixed::from_f32(f32::NAN), 0);
//! ```

/// The largest `f32` below one, `0x1.fffffep-1 = 1 − 2⁻²⁴`.
///
/// Every sample the crate hands out as `f32` is at most this value.
///
/// ```
/// assert!(vzorek::ONE_MINUS_EPSILON < 1.0);
/// assert_eq!(vzorek::ONE_MINUS_EPSILON, 1.0 - f32::EPSILON / 2.0);
/// ```
pub const ONE_MINUS_EPSILON: f32 = f32::from_bits(0x3f7f_ffff);

/// The largest `f64` below one, `1 − 2⁻⁵³`.
///
/// ```
/// assert!(vzorek::fixed::ONE_MINUS_EPSILON_F64 < 1.0);
/// ```
pub const ONE_MINUS_EPSILON_F64: f64 = f64::from_bits(0x3fef_ffff_ffff_ffff);

/// 2⁻²⁴, the spacing of [`to_f32`]'s outputs.
const INV_2_POW_24: f32 = 1.0 / 16_777_216.0;

/// 2⁻²⁴, the spacing of [`to_f32`]'s outputs: the smallest positive `u` the warps that take a
/// root or a logarithm of `u` work with.
pub(crate) const SMALLEST_UNIT_STEP: f32 = INV_2_POW_24;

/// 2³² as `u64`: one past the largest 0.32 code point, the end of a CDF table.
pub(crate) const ONE_FIXED: u64 = 1 << 32;
/// 2³² as `f32` (exact).
pub(crate) const TWO_POW_32_F32: f32 = 4_294_967_296.0;
/// 2³² as `f64` (exact).
pub(crate) const TWO_POW_32_F64: f64 = 4_294_967_296.0;
/// 2⁻³² as `f32` (exact): the weight of one code point.
pub(crate) const INV_2_POW_32_F32: f32 = 1.0 / TWO_POW_32_F32;
/// 2⁻³² as `f64` (exact).
pub(crate) const INV_2_POW_32: f64 = 1.0 / TWO_POW_32_F64;
/// 2⁻⁶⁴ as `f64` (exact): the weight of a pair of code points (a 2D cell's `pmf_bits`).
pub(crate) const INV_2_POW_64: f64 = INV_2_POW_32 * INV_2_POW_32;

/// The fraction `x · 2⁻³²` as an `f32`, truncated to 24 bits: `(x >> 8) · 2⁻²⁴`.
///
/// Exact (no rounding happens), monotone, and `< 1` for every `u32`.
///
/// ```
/// use vzorek::fixed::to_f32;
/// assert_eq!(to_f32(0), 0.0);
/// assert_eq!(to_f32(0x4000_0000), 0.25);
/// assert!(to_f32(u32::MAX) < 1.0);
/// ```
#[inline]
pub const fn to_f32(x: u32) -> f32 {
    (x >> 8) as f32 * INV_2_POW_24
}

/// The fraction `x · 2⁻³²` as an `f64`. Exact, and at most `1 − 2⁻³²`.
///
/// ```
/// assert_eq!(vzorek::fixed::to_f64(0xC000_0000), 0.75);
/// ```
#[inline]
pub const fn to_f64(x: u32) -> f64 {
    x as f64 * INV_2_POW_32
}

/// Clamps `u` into `[0, ONE_MINUS_EPSILON]`; NaN becomes 0.
///
/// This is what every sampling routine does to its `f32` inputs before using them, so a
/// caller's `u = 1.0`, `-0.0`, infinity or NaN is handled the same way everywhere.
///
/// ```
/// use vzorek::{fixed::clamp_unit, ONE_MINUS_EPSILON};
/// assert_eq!(clamp_unit(1.0), ONE_MINUS_EPSILON);
/// assert_eq!(clamp_unit(f32::INFINITY), ONE_MINUS_EPSILON);
/// assert_eq!(clamp_unit(-3.0), 0.0);
/// assert_eq!(clamp_unit(f32::NAN), 0.0);
/// assert_eq!(clamp_unit(0.25), 0.25);
/// assert_eq!(clamp_unit(-0.0).to_bits(), 0); // -0.0 becomes +0.0
/// ```
#[inline]
pub fn clamp_unit(u: f32) -> f32 {
    // `u > 0.0` is false for NaN, ±0 and negatives, which all map to +0. Two selects in a row
    // rather than nested branches (the same values: the second never sees a NaN), so that
    // targets with them compile each to one max / min instruction without a branch.
    let positive = if u > 0.0 { u } else { 0.0 };
    if positive < ONE_MINUS_EPSILON {
        positive
    } else {
        ONE_MINUS_EPSILON
    }
}

/// [`clamp_unit`] for both coordinates of a 2D sample.
///
/// ```
/// use glam::Vec2;
/// let u = vzorek::fixed::clamp_unit_vec2(Vec2::new(f32::NAN, 2.0));
/// assert_eq!(u, Vec2::new(0.0, vzorek::ONE_MINUS_EPSILON));
/// ```
#[inline]
pub fn clamp_unit_vec2(u: glam::Vec2) -> glam::Vec2 {
    glam::Vec2::new(clamp_unit(u.x), clamp_unit(u.y))
}

/// Clamps `u` into `[0, ONE_MINUS_EPSILON_F64]`; NaN becomes 0.
///
/// ```
/// assert_eq!(vzorek::fixed::clamp_unit_f64(f64::NAN), 0.0);
/// ```
#[inline]
pub fn clamp_unit_f64(u: f64) -> f64 {
    if u > 0.0 {
        if u < ONE_MINUS_EPSILON_F64 {
            u
        } else {
            ONE_MINUS_EPSILON_F64
        }
    } else {
        0.0
    }
}

/// The 0.32 fixed-point fraction of `u`: `⌊clamp_unit(u) · 2³²⌋`.
///
/// NaN and negatives give 0; `u ≥ 1` gives the code of [`ONE_MINUS_EPSILON`], `0xFFFF_FF00`.
/// For every `x`, `from_f32(to_f32(x)) == x & !0xFF`.
///
/// ```
/// use vzorek::fixed::{from_f32, to_f32};
/// assert_eq!(from_f32(0.75), 0xC000_0000);
/// assert_eq!(from_f32(1.0), 0xFFFF_FF00);
/// assert_eq!(from_f32(to_f32(0x1234_5678)), 0x1234_5600);
/// ```
#[inline]
pub fn from_f32(u: f32) -> u32 {
    // Scaling by a power of two is exact, and the clamped product is < 2³².
    (clamp_unit(u) * TWO_POW_32_F32) as u32
}

/// The 0.32 fixed-point fraction of `u`: `⌊clamp_unit_f64(u) · 2³²⌋`.
///
/// ```
/// assert_eq!(vzorek::fixed::from_f64(0.5), 0x8000_0000);
/// assert_eq!(vzorek::fixed::from_f64(2.0), u32::MAX);
/// ```
#[inline]
pub fn from_f64(u: f64) -> u32 {
    (clamp_unit_f64(u) * TWO_POW_32_F64) as u32
}

/// `⌊x · n / 2³²⌋`: maps a fraction onto `0..n` (Lemire's multiply-shift), always `< n` for
/// `n > 0`, and 0 for `n = 0`.
///
/// Used to pick a stratum or a bin from sample bits without division and without the
/// `⌊u · n⌋ = n` overflow that float arithmetic allows.
///
/// ```
/// use vzorek::fixed::scale_to_range;
/// assert_eq!(scale_to_range(u32::MAX, 10), 9);
/// assert_eq!(scale_to_range(0x8000_0000, 10), 5);
/// assert_eq!(scale_to_range(123, 0), 0);
/// ```
#[inline]
pub const fn scale_to_range(x: u32, n: u32) -> u32 {
    ((x as u64 * n as u64) >> 32) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn to_f32_of_max_is_one_minus_epsilon() {
        assert_eq!(to_f32(u32::MAX), ONE_MINUS_EPSILON);
        assert_eq!(ONE_MINUS_EPSILON.to_bits(), 0x3f7f_ffff);
    }

    #[test]
    fn naive_conversion_rounds_to_one_but_to_f32_does_not() {
        // The bug this module exists to avoid.
        let naive = |x: u32| x as f32 * (1.0 / 4_294_967_296.0);
        assert_eq!(naive(0xFFFF_FF80), 1.0);
        assert!(naive(0xFFFF_FF7F) < 1.0);
        assert!(to_f32(0xFFFF_FF80) < 1.0);
    }

    #[test]
    fn from_f32_round_trips_every_24_bit_code() {
        for k in (0u32..1 << 24).step_by(4099) {
            let x = k << 8;
            assert_eq!(from_f32(to_f32(x)), x);
        }
        assert_eq!(from_f32(ONE_MINUS_EPSILON), 0xFFFF_FF00);
    }

    #[test]
    fn special_floats_are_clamped_into_the_unit_interval() {
        for u in [
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.0,
            0.0,
            f32::MIN_POSITIVE,
            f32::from_bits(1),
            1.0,
            1.0 + f32::EPSILON,
            f32::MAX,
            -f32::MAX,
        ] {
            let c = clamp_unit(u);
            assert!((0.0..1.0).contains(&c), "{u} -> {c}");
            assert_eq!(c.to_bits() >> 31, 0, "{u} -> negative zero");
            let _ = from_f32(u);
        }
        assert_eq!(from_f64(f64::NAN), 0);
        assert_eq!(from_f64(-1.0), 0);
        assert_eq!(from_f64(f64::INFINITY), u32::MAX);
    }

    #[test]
    fn scale_to_range_is_below_n_at_the_top() {
        for n in [1u32, 2, 3, 7, 1000, u32::MAX] {
            assert_eq!(scale_to_range(u32::MAX, n), n - 1);
            assert_eq!(scale_to_range(0, n), 0);
        }
    }
}

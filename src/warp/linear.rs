//! Linear densities: on `[0, 1]` proportional to `lerp(a, b, x) = (1 − x)·a + x·b`, and on
//! `[0, 1]²` proportional to the bilinear interpolation of four corner weights.
//!
//! Formulas as in PBRT-v4 (`util/sampling.h`, `SampleLinear`, `SampleBilinear`): the linear
//! inverse CDF in its rationalized form `x = u(a + b) / (a + √((1 − u)a² + u b²))`, which has
//! no cancellation anywhere on `[0, 1]` and needs no special case for `a = b`; the bilinear
//! density sampled as the linear marginal of `y` followed by the linear conditional of `x`.
//!
//! Weights: NaN and negative weights count as 0; all-zero weights give the uniform density;
//! infinite weights take all the mass (an infinite weight counts as 1, the others as 0);
//! weights whose largest value is outside `[10⁻¹⁸, 10¹⁸]` are rescaled so that it is 1
//! (the density depends only on their ratios, and the squares must not overflow or vanish).

use glam::Vec2;

use super::parameter::unit_away_from_zero;
use crate::fixed::{ONE_MINUS_EPSILON, clamp_unit};

const WEIGHT_MIN: f32 = 1.0e-18;
const WEIGHT_MAX: f32 = 1.0e18;

/// Whether weights need no sanitizing: all non-negative (sign bit clear), finite, at most
/// `WEIGHT_MAX`, and the largest at least `WEIGHT_MIN`. For non-negative floats the bit
/// patterns order as the values; a negative weight or NaN has bits above `WEIGHT_MAX`'s.
#[inline]
fn weights_are_plain(w: &[f32]) -> bool {
    weights_in_bits_range(w, WEIGHT_MIN, WEIGHT_MAX)
}

/// Whether all weights are non-negative and finite with the largest in `[lo, hi]` (for
/// non-negative floats the bit patterns order as the values; a negative weight or NaN has
/// bits above `hi`'s).
#[inline]
fn weights_in_bits_range(w: &[f32], lo: f32, hi: f32) -> bool {
    let largest = w.iter().fold(0u32, |m, x| m.max(x.to_bits()));
    // One unsigned comparison for lo ≤ largest ≤ hi (as bits).
    largest.wrapping_sub(lo.to_bits()) <= hi.to_bits() - lo.to_bits()
}

/// Bilinear corner weights whose largest is at least this (and at most
/// [`CONDITIONAL_PLAIN_MAX`]) give conditional weights `lerp(y, w₀₀, w₀₁)`,
/// `lerp(y, w₁₀, w₁₁)` that need no sanitizing: the marginal's `y` is at least `u/2 ≥ 2⁻²⁵`
/// (before rounding) and `1 − y ≥ 2⁻²⁴`, so the larger conditional weight is at least
/// `2⁻²⁶` of the largest corner weight, `≥ 1.5·10⁻¹⁷ > WEIGHT_MIN`.
const CONDITIONAL_PLAIN_MIN: f32 = 1.0e-9;

/// See [`CONDITIONAL_PLAIN_MIN`]: an interpolation of weights at most `WEIGHT_MAX/2` is at
/// most `(1 + 3ε)·WEIGHT_MAX/2 < WEIGHT_MAX` after rounding.
const CONDITIONAL_PLAIN_MAX: f32 = 0.5 * WEIGHT_MAX;

/// The weights the linear density uses (see the module documentation).
#[inline]
fn linear_weights(a: f32, b: f32) -> (f32, f32) {
    if weights_are_plain(&[a, b]) {
        return (a, b);
    }
    let [a, b] = sanitized_weights([a, b]);
    (a, b)
}

/// Weights with NaN/negatives → 0, infinities → 1 (others 0), all-zero → all 1, and the
/// largest rescaled to 1 when it is outside `[WEIGHT_MIN, WEIGHT_MAX]`.
#[inline]
fn sanitized_weights<const N: usize>(w: [f32; N]) -> [f32; N] {
    if weights_are_plain(&w) {
        return w;
    }
    sanitized_weights_slow(w)
}

#[cold]
fn sanitized_weights_slow<const N: usize>(w: [f32; N]) -> [f32; N] {
    let w = w.map(|x| if x > 0.0 { x } else { 0.0 });
    if w.contains(&f32::INFINITY) {
        return w.map(|x| if x == f32::INFINITY { 1.0 } else { 0.0 });
    }
    let largest = w.iter().fold(0.0f32, |m, &x| m.max(x));
    if largest == 0.0 {
        [1.0; N]
    } else if (WEIGHT_MIN..=WEIGHT_MAX).contains(&largest) {
        w
    } else {
        w.map(|x| x / largest)
    }
}

/// `(1 − t)·a + t·b`.
#[inline]
fn lerp(t: f32, a: f32, b: f32) -> f32 {
    (1.0 - t) * a + t * b
}

/// A point of `[0, 1)` with density `p(x) = 2·lerp(a, b, x) / (a + b)`:
/// `x = u(a + b) / (a + √((1 − u)a² + u b²))` (PBRT-v4's `SampleLinear`, the inverse of the
/// CDF `F(x) = x(a(2 − x) + b x)/(a + b)` rationalized so that it never cancels).
///
/// `u` is clamped into `[2⁻²⁴, 1 − 2⁻²⁴]`, so that `x > 0` even for `a = 0` (where
/// `p(0) = 0`), and the result is at most [`ONE_MINUS_EPSILON`]; weights as in the
/// [module documentation](self).
///
/// ```
/// use vzorek::warp::{invert_linear, pdf_linear, sample_linear};
/// let x = sample_linear(0.0, 1.0, 0.25); // p(x) = 2x, F(x) = x², x = √u
/// assert!((x - 0.5).abs() < 1e-6);
/// assert!((pdf_linear(0.0, 1.0, x) - 1.0).abs() < 1e-6);
/// assert!((invert_linear(0.0, 1.0, x) - 0.25).abs() < 1e-6);
/// assert_eq!(sample_linear(3.0, 3.0, 0.5), 0.5); // equal weights: uniform
/// ```
#[inline]
pub fn sample_linear(a: f32, b: f32, u: f32) -> f32 {
    // Fast path: NaN and negative weights to 0 (one `maxss` each; two different forms, so
    // that the SLP vectorizer does not pack the pair), then one range test on their sum `s`,
    // which the formula needs anyway. `2·WEIGHT_MIN < s ≤ WEIGHT_MAX` implies that the
    // larger weight is in `[WEIGHT_MIN, WEIGHT_MAX]` (rounding is monotone, and the larger of
    // two non-negative weights is at least half and at most all of their exact sum), so these
    // are the weights `linear_weights` returns (up to the sign of a zero, which changes no
    // result): the same values as the general path, which every other input takes. The
    // general path is inline and calls nothing, so that the function needs no stack frame.
    let (a0, b0) = (a.max(0.0), non_negative(b));
    let s = a0 + b0;
    let u = unit_away_from_zero(u);
    if sum_is_plain(s) {
        linear_position_with_sum(a0, b0, s, u)
    } else {
        let (a, b) = sanitized_pair(a0, b0);
        linear_position(a, b, u)
    }
}

/// [`sanitized_weights`] for two weights already mapped to `[0, ∞]` (NaN and negatives to 0),
/// written without a call, so that [`sample_linear`] needs no stack frame; the same steps
/// as [`sanitized_weights_slow`].
#[inline(always)]
fn sanitized_pair(a: f32, b: f32) -> (f32, f32) {
    let largest = a.max(b);
    if largest == f32::INFINITY {
        let one_if_infinite = |x: f32| if x == f32::INFINITY { 1.0 } else { 0.0 };
        (one_if_infinite(a), one_if_infinite(b))
    } else if largest == 0.0 {
        (1.0, 1.0)
    } else if (WEIGHT_MIN..=WEIGHT_MAX).contains(&largest) {
        (a, b)
    } else {
        (a / largest, b / largest)
    }
}

/// `x` for `x > 0`, else (also for NaN) `+0`: one `maxss`.
#[inline]
fn non_negative(x: f32) -> f32 {
    if x > 0.0 { x } else { 0.0 }
}

/// Whether the sum `s ≥ 0` of two non-negative weights satisfies
/// `2·WEIGHT_MIN < s ≤ WEIGHT_MAX` (one unsigned comparison on the bits; NaN and infinity
/// have bits above `WEIGHT_MAX`'s).
#[inline]
fn sum_is_plain(s: f32) -> bool {
    let lo = (2.0 * WEIGHT_MIN).to_bits() + 1;
    s.to_bits().wrapping_sub(lo) <= WEIGHT_MAX.to_bits() - lo
}

/// The linear inverse CDF for weights that need no sanitizing and `u ∈ [2⁻²⁴, 1 − 2⁻²⁴]`.
#[inline]
fn linear_position(a: f32, b: f32, u: f32) -> f32 {
    linear_position_with_sum(a, b, a + b, u)
}

/// [`linear_position`] given `s = a + b`.
#[inline]
fn linear_position_with_sum(a: f32, b: f32, s: f32, u: f32) -> f32 {
    // `(1 − u)a² + u b²` as `u b² − (u − 1)a²`: the same value bit for bit (`u − 1` is
    // `−(1 − u)` exactly, rounding being symmetric), but a subtraction, which the SLP
    // vectorizer does not take for a two-lane reduction (packing the pair costs shuffles).
    let radicand = u * (b * b) - (u - 1.0) * (a * a);
    let x = u * s / (a + libm::sqrtf(radicand));
    x.min(ONE_MINUS_EPSILON)
}

/// The density of [`sample_linear`]: `2·lerp(a, b, x) / (a + b)` on `[0, 1]`, 0 outside it
/// and for NaN.
///
/// ```
/// use vzorek::warp::pdf_linear;
/// assert_eq!(pdf_linear(1.0, 3.0, 0.5), 1.0);
/// assert_eq!(pdf_linear(1.0, 3.0, 0.0), 0.5);
/// assert_eq!(pdf_linear(1.0, 3.0, 1.5), 0.0);
/// ```
#[inline]
pub fn pdf_linear(a: f32, b: f32, x: f32) -> f32 {
    if !(0.0..=1.0).contains(&x) {
        return 0.0;
    }
    let (a, b) = linear_weights(a, b);
    2.0 * lerp(x, a, b) / (a + b)
}

/// The inverse of [`sample_linear`], the CDF `u = x(a(2 − x) + b x) / (a + b)`, for `x`
/// clamped into `[0, 1)` (NaN → 0); the result is in `[0, ONE_MINUS_EPSILON]`.
///
/// ```
/// use vzorek::warp::invert_linear;
/// assert_eq!(invert_linear(1.0, 1.0, 0.3), 0.3);
/// assert_eq!(invert_linear(0.0, 1.0, 0.5), 0.25);
/// ```
#[inline]
pub fn invert_linear(a: f32, b: f32, x: f32) -> f32 {
    let (a, b) = linear_weights(a, b);
    let x = clamp_unit(x);
    clamp_unit(x * (a * (2.0 - x) + b * x) / (a + b))
}

/// A point of `[0, 1)²` with density proportional to the bilinear interpolation of the
/// corner weights `w = [w₀₀, w₁₀, w₀₁, w₁₁]` (`w_xy` is the weight at corner `(x, y)`):
///
/// `p(x, y) = 4·((1−x)(1−y)w₀₀ + x(1−y)w₁₀ + (1−x)y w₀₁ + x y w₁₁) / (w₀₀ + w₁₀ + w₀₁ + w₁₁)`.
///
/// `y` from `u.y` by the linear marginal with weights `(w₀₀ + w₁₀, w₀₁ + w₁₁)`, then `x` from
/// `u.x` by the linear conditional with weights `(lerp(y, w₀₀, w₀₁), lerp(y, w₁₀, w₁₁))`
/// (PBRT-v4's `SampleBilinear`). Weights as in the [module documentation](self).
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_bilinear, pdf_bilinear, sample_bilinear};
/// let w = [1.0, 2.0, 3.0, 4.0];
/// let p = sample_bilinear(w, Vec2::new(0.3, 0.6));
/// assert!((invert_bilinear(w, p) - Vec2::new(0.3, 0.6)).abs().max_element() < 1e-6);
/// // The density at the centre is the mean weight over the mean weight: 1.
/// assert!((pdf_bilinear(w, Vec2::splat(0.5)) - 1.0).abs() < 1e-6);
/// ```
#[inline]
pub fn sample_bilinear(w: [f32; 4], u: Vec2) -> Vec2 {
    // Fast path: NaN and negative weights to 0 (one `maxps`), then one range test on the
    // total `t = (w₀₀ + w₁₀) + (w₀₁ + w₁₁)`, which the marginal needs anyway.
    // `4·CONDITIONAL_PLAIN_MIN < t ≤ CONDITIONAL_PLAIN_MAX` implies that the largest corner
    // weight is in `[CONDITIONAL_PLAIN_MIN, CONDITIONAL_PLAIN_MAX]` (rounding is monotone:
    // `t` is at least every weight, and at most `4·CONDITIONAL_PLAIN_MIN` if every weight
    // is at most `CONDITIONAL_PLAIN_MIN`), so neither the corner weights nor (see the
    // constants) the conditional's need sanitizing: the same values as the general path,
    // which every other input takes.
    let w0 = w.map(non_negative);
    let (s0, s1) = (w0[0] + w0[1], w0[2] + w0[3]);
    let total = s0 + s1;
    if !corner_total_is_plain(total) {
        return sample_bilinear_general(w, u);
    }
    let w = w0;
    let y = linear_position_with_sum(s0, s1, total, unit_away_from_zero(u.y));
    let (a, b) = (lerp(y, w[0], w[2]), lerp(y, w[1], w[3]));
    Vec2::new(linear_position(a, b, unit_away_from_zero(u.x)), y)
}

/// Whether the total `t ≥ 0` of four non-negative corner weights satisfies
/// `4·CONDITIONAL_PLAIN_MIN < t ≤ CONDITIONAL_PLAIN_MAX` (one unsigned comparison on the
/// bits; NaN and infinity have bits above the upper bound's).
#[inline]
fn corner_total_is_plain(t: f32) -> bool {
    let lo = (4.0 * CONDITIONAL_PLAIN_MIN).to_bits() + 1;
    t.to_bits().wrapping_sub(lo) <= CONDITIONAL_PLAIN_MAX.to_bits() - lo
}

/// [`sample_bilinear`] for weights outside its fast path: the corner weights sanitized, then the linear marginal and the checked
/// linear conditional.
#[cold]
#[inline(never)]
fn sample_bilinear_general(w: [f32; 4], u: Vec2) -> Vec2 {
    let w = sanitized_weights(w);
    // The row sums of sanitized weights need no further check; the conditional's weights
    // (interpolated at y) may be tiny, so they take the checked path.
    let y = linear_position(w[0] + w[1], w[2] + w[3], unit_away_from_zero(u.y));
    let x = sample_linear(lerp(y, w[0], w[2]), lerp(y, w[1], w[3]), u.x);
    Vec2::new(x, y)
}

/// The density of [`sample_bilinear`] (formula there) on `[0, 1]²`; 0 outside it and for
/// NaN coordinates.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::pdf_bilinear;
/// assert_eq!(pdf_bilinear([1.0, 0.0, 0.0, 0.0], Vec2::ZERO), 4.0);
/// assert_eq!(pdf_bilinear([0.0; 4], Vec2::new(0.2, 0.9)), 1.0); // all zero: uniform
/// assert_eq!(pdf_bilinear([1.0; 4], Vec2::new(1.5, 0.5)), 0.0);
/// ```
#[inline]
pub fn pdf_bilinear(w: [f32; 4], p: Vec2) -> f32 {
    if !(0.0..=1.0).contains(&p.x) || !(0.0..=1.0).contains(&p.y) {
        return 0.0;
    }
    let w = sanitized_weights(w);
    let value = lerp(p.y, lerp(p.x, w[0], w[1]), lerp(p.x, w[2], w[3]));
    4.0 * value / (w[0] + w[1] + w[2] + w[3])
}

/// The inverse of [`sample_bilinear`]: `u.y` by the marginal's CDF, `u.x` by the
/// conditional's at `y` ([`invert_linear`]); `p` is clamped into `[0, 1)²`.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::invert_bilinear;
/// assert_eq!(invert_bilinear([1.0; 4], Vec2::new(0.25, 0.75)), Vec2::new(0.25, 0.75));
/// ```
#[inline]
pub fn invert_bilinear(w: [f32; 4], p: Vec2) -> Vec2 {
    let w = sanitized_weights(w);
    let y = clamp_unit(p.y);
    Vec2::new(
        invert_linear(lerp(y, w[0], w[2]), lerp(y, w[1], w[3]), p.x),
        invert_linear(w[0] + w[1], w[2] + w[3], y),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    extern crate std;
    use std::{vec, vec::Vec};

    /// The reference: `sample_linear` as it was before its fast path, the weights through
    /// `linear_weights` (the module documentation's rules) and then the inverse CDF.
    fn reference(a: f32, b: f32, u: f32) -> f32 {
        let (a, b) = linear_weights(a, b);
        linear_position(a, b, unit_away_from_zero(u))
    }

    /// Marsaglia's xorshift64 step (13, 7, 17): the tests' stream of random bit patterns.
    fn xorshift(state: &mut u64) -> u64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        *state
    }

    /// Weights at the fast paths' edges and in every class the module documentation names,
    /// plus random bit patterns; the same list for both tests.
    fn test_weights() -> Vec<f32> {
        let near = |x: f32| {
            let bits = x.to_bits();
            [f32::from_bits(bits - 1), x, f32::from_bits(bits + 1)]
        };
        let mut weights: Vec<f32> = vec![
            0.0,
            -0.0,
            1.0,
            3.0,
            -1.0,
            f32::MIN_POSITIVE,
            1.0e-45,
            f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
        ];
        for edge in [
            WEIGHT_MIN,
            2.0 * WEIGHT_MIN,
            CONDITIONAL_PLAIN_MIN,
            4.0 * CONDITIONAL_PLAIN_MIN,
            CONDITIONAL_PLAIN_MAX,
            WEIGHT_MAX,
        ] {
            weights.extend(near(edge));
            weights.extend(near(edge).map(|x| -x));
        }
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..200 {
            // Random bit patterns (every sign, exponent and NaN payload).
            weights.push(f32::from_bits(xorshift(&mut state) as u32));
        }
        weights
    }

    #[test]
    fn bilinear_fast_path_returns_the_general_paths_bits() {
        let weights = test_weights();
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || xorshift(&mut state);
        let pick = |r: u64| weights[(r % weights.len() as u64) as usize];
        let us = [0.0, 1.0, 0.5, -1.0, 2.0, f32::NAN, 1.0e-30, 0.999_999_9];
        for i in 0..200_000 {
            // Mostly random corners from the list; every fourth set all ordinary (the fast
            // path), with one corner from the list.
            let mut w = [pick(next()), pick(next()), pick(next()), pick(next())];
            if i % 4 == 0 {
                w = [1.0, 2.0, 3.0, 4.0];
                w[i / 4 % 4] = pick(next());
            }
            let r = next();
            let grid = |bits: u64| (bits & 0xff_ffff) as f32 * 2.0f32.powi(-24);
            // u.x special one time in two (u.y is then on the grid), else both on the grid.
            let u = if r >> 63 == 1 {
                Vec2::new(us[(r & 7) as usize], grid(r >> 8))
            } else {
                Vec2::new(grid(r), grid(r >> 24))
            };
            let (got, want) = (sample_bilinear(w, u), sample_bilinear_general(w, u));
            assert_eq!(
                (got.x.to_bits(), got.y.to_bits()),
                (want.x.to_bits(), want.y.to_bits()),
                "w = {w:?}, u = {u:?}"
            );
        }
    }

    #[test]
    fn fast_path_returns_the_reference_bits() {
        let weights = test_weights();
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || xorshift(&mut state);
        let mut us: Vec<f32> = vec![
            0.0,
            -0.0,
            1.0,
            0.5,
            1.0e-30,
            2.0,
            -1.0,
            f32::NAN,
            f32::INFINITY,
        ];
        for _ in 0..50 {
            us.push((next() >> 40) as f32 * 2.0f32.powi(-24));
        }
        for &a in &weights {
            for &b in &weights {
                for &u in &us {
                    let (got, want) = (sample_linear(a, b, u), reference(a, b, u));
                    assert_eq!(
                        got.to_bits(),
                        want.to_bits(),
                        "a = {a:e}, b = {b:e}, u = {u:e}"
                    );
                }
            }
        }
    }
}

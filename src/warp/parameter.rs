//! The documented clamps of the analytic 1D warps' parameters, shared so that every family
//! treats NaN, infinities, zero widths and out-of-range values the same way.

use super::SMALLEST_UNIT_STEP;
use crate::fixed::ONE_MINUS_EPSILON;

/// The smallest scale (exponential rate's reciprocal, logistic scale, normal σ) and the
/// smallest rate the warps use, `10⁻³⁰`: smaller values, zero, negatives and NaN are raised
/// to it.
pub const SCALE_MIN: f32 = 1.0e-30;

/// The largest scale or rate the warps use, `10³⁰`: larger values and `+∞` are lowered to it.
/// With scales in `[10⁻³⁰, 10³⁰]` a sample (at most ~17 scales from its centre) and its pdf
/// (at most ~10³⁰) stay finite.
pub const SCALE_MAX: f32 = 1.0e30;

/// The largest magnitude of an interval bound (`2¹²⁶`): bounds beyond it, `±∞` and NaN
/// (as `a → −2¹²⁶`, `b → +2¹²⁶`) are clamped to it, so the width `b − a` stays finite.
pub const BOUND_MAX: f32 = 8.507_059e37; // 2^126

/// The smallest width an interval is given, relative to its larger bound: `2⁻²⁰`
/// (at least 8 units in the last place), and never below `2⁻¹⁰⁰` absolutely.
const RELATIVE_WIDTH_MIN: f32 = 1.0 / 1_048_576.0;
const ABSOLUTE_WIDTH_MIN: f32 = 7.888_609e-31; // 2^-100

/// `u` clamped into `[2⁻²⁴, ONE_MINUS_EPSILON]`: the warps whose density vanishes at an end
/// of their domain, or whose inverse CDF is infinite there, use this so that a sample always
/// has a positive, finite pdf.
#[inline]
// `f32::clamp` would pass NaN through; `max` then `min` maps it to 2⁻²⁴.
#[allow(clippy::manual_clamp)]
pub(crate) fn unit_away_from_zero(u: f32) -> f32 {
    // `max` with a non-NaN constant returns the constant for NaN (one `maxss`), and the
    // constant is positive, so no signed zero can come through: the same values as
    // `clamp_unit(u).max(2⁻²⁴)` in two instructions.
    u.max(SMALLEST_UNIT_STEP).min(ONE_MINUS_EPSILON)
}

/// `x` limited to `[lo, hi]` (for `lo ≤ hi`; NaN → `lo`). Not `f32::clamp`: with bounds
/// known only at run time, its panic path (which formats floats) would cost ~15 KB of code on
/// a Cortex-M0.
#[inline]
#[allow(clippy::manual_clamp)]
pub(crate) fn limit(x: f32, lo: f32, hi: f32) -> f32 {
    x.max(lo).min(hi)
}

/// A scale or rate clamped into `[SCALE_MIN, SCALE_MAX]`, NaN → `SCALE_MIN`.
#[inline]
pub(crate) fn sanitized_scale(s: f32) -> f32 {
    if s > SCALE_MIN {
        s.min(SCALE_MAX)
    } else {
        SCALE_MIN
    }
}

/// An interval from two bounds: NaN `a` → `−BOUND_MAX`, NaN `b` → `+BOUND_MAX`, both
/// clamped into `[−BOUND_MAX, BOUND_MAX]`, swapped if `a > b`, and widened symmetrically
/// about its centre to at least `max(2⁻²⁰ · max(|a|, |b|), 2⁻¹⁰⁰)`.
#[inline]
// `f32::clamp` would pass NaN through; `max`/`min` with a constant map it to the constant.
#[allow(clippy::manual_clamp)]
pub(crate) fn interval(a: f32, b: f32) -> (f32, f32) {
    // Branch-free: `max` with a non-NaN constant returns the constant for NaN, so the first
    // operation on each bound decides where NaN goes (`a` → −BOUND_MAX, `b` → +BOUND_MAX).
    let a = a.max(-BOUND_MAX).min(BOUND_MAX);
    let b = b.min(BOUND_MAX).max(-BOUND_MAX);
    // Both are numbers now; for equal bounds (including ±0) the widening below takes their
    // centre, whose value does not depend on their order.
    let (lo, hi) = (a.min(b), a.max(b));
    let min_width = (lo.abs().max(hi.abs()) * RELATIVE_WIDTH_MIN).max(ABSOLUTE_WIDTH_MIN);
    if hi - lo >= min_width {
        (lo, hi)
    } else {
        let centre = 0.5 * lo + 0.5 * hi;
        (centre - 0.5 * min_width, centre + 0.5 * min_width)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_are_ordered_finite_and_wide_enough() {
        assert_eq!(interval(1.0, 2.0), (1.0, 2.0));
        assert_eq!(interval(2.0, 1.0), (1.0, 2.0));
        assert_eq!(interval(f32::NAN, f32::NAN), (-BOUND_MAX, BOUND_MAX));
        let (lo, hi) = interval(f32::INFINITY, f32::INFINITY);
        assert!(lo < hi && hi.is_finite() && (hi - lo).is_finite());
        let (lo, hi) = interval(0.0, 0.0);
        assert!(lo < 0.0 && hi > 0.0 && 1.0 / (hi - lo) < f32::INFINITY);
        let (lo, hi) = interval(-f32::MAX, f32::MAX);
        assert!((hi - lo).is_finite());
    }

    #[test]
    fn scales_are_clamped_into_their_range() {
        assert_eq!(sanitized_scale(f32::NAN), SCALE_MIN);
        assert_eq!(sanitized_scale(-1.0), SCALE_MIN);
        assert_eq!(sanitized_scale(f32::INFINITY), SCALE_MAX);
        assert_eq!(sanitized_scale(2.0), 2.0);
    }
}

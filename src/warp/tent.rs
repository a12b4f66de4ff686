//! The tent (triangle) density on `[−r, r]`: `p(x) = (r − |x|) / r²`, the box filter
//! convolved with itself, PBRT-v4's `SampleTent`.
//!
//! Its CDF is `F(x) = (1 + x/r)² / 2` for `x ≤ 0` and `1 − (1 − x/r)² / 2` for `x > 0`, so
//! `x = r(√(2u) − 1)` for `u < ½` and `x = r(1 − √(2(1 − u)))` otherwise: the same map as
//! PBRT's two linear halves, written without the intermediate remapping of `u`.
//!
//! Radius: clamped into `[f32::MIN_POSITIVE, f32::MAX]`; NaN, zero and negative radii take
//! `f32::MIN_POSITIVE` (so the peak density `1/r` stays finite).

use super::parameter::unit_away_from_zero;
use crate::fixed::clamp_unit;

/// The radius the tent functions use.
#[inline]
fn sanitized_radius(r: f32) -> f32 {
    if r > f32::MIN_POSITIVE {
        r.min(f32::MAX)
    } else {
        f32::MIN_POSITIVE
    }
}

/// A point of `(−r, r)` with the tent density `(r − |x|)/r²`:
/// `x = r(√(2u) − 1)` for `u < ½`, `r(1 − √(2(1 − u)))` for `u ≥ ½`.
///
/// `u` is clamped into `[2⁻²⁴, 1 − 2⁻²⁴]`, so `|x| < r` and the pdf is positive.
///
/// ```
/// use vzorek::warp::{invert_tent, pdf_tent, sample_tent};
/// assert_eq!(sample_tent(2.0, 0.5), 0.0);
/// let x = sample_tent(2.0, 0.125); // √(2 · 0.125) − 1 = −½
/// assert_eq!(x, -1.0);
/// assert_eq!(pdf_tent(2.0, x), 0.25);
/// assert_eq!(invert_tent(2.0, x), 0.125);
/// ```
#[inline]
pub fn sample_tent(radius: f32, u: f32) -> f32 {
    let r = sanitized_radius(radius);
    let u = unit_away_from_zero(u);
    if u < 0.5 {
        r * (libm::sqrtf(2.0 * u) - 1.0)
    } else {
        r * (1.0 - libm::sqrtf(2.0 * (1.0 - u)))
    }
}

/// The tent density `(1 − |x|/r)/r` for `|x| < r`, 0 otherwise and for NaN.
///
/// ```
/// use vzorek::warp::pdf_tent;
/// assert_eq!(pdf_tent(1.0, 0.0), 1.0);
/// assert_eq!(pdf_tent(1.0, 0.5), 0.5);
/// assert_eq!(pdf_tent(1.0, 1.0), 0.0);
/// ```
#[inline]
pub fn pdf_tent(radius: f32, x: f32) -> f32 {
    let r = sanitized_radius(radius);
    let t = x.abs() / r;
    if t < 1.0 { (1.0 - t) / r } else { 0.0 }
}

/// The inverse of [`sample_tent`], the CDF: `(1 + x/r)²/2` for `x ≤ 0`,
/// `1 − (1 − x/r)²/2` for `x > 0`, with `x/r` clamped into `[−1, 1]` (NaN → `−1`); the
/// result is in `[0, ONE_MINUS_EPSILON]`.
///
/// ```
/// use vzorek::warp::invert_tent;
/// assert_eq!(invert_tent(1.0, 0.0), 0.5);
/// assert_eq!(invert_tent(1.0, 0.5), 0.875);
/// assert_eq!(invert_tent(1.0, -7.0), 0.0);
/// ```
#[inline]
pub fn invert_tent(radius: f32, x: f32) -> f32 {
    let r = sanitized_radius(radius);
    let t = x / r;
    let t = if t > -1.0 { t.min(1.0) } else { -1.0 };
    if t <= 0.0 {
        let s = 1.0 + t;
        clamp_unit(0.5 * s * s)
    } else {
        let s = 1.0 - t;
        clamp_unit(1.0 - 0.5 * s * s)
    }
}

//! The smoothstep density on `[a, b]`: `p(x) = 2·s(t)/(b − a)` with `t = (x − a)/(b − a)`
//! and `s(t) = 3t² − 2t³`, a ramp from 0 at `a` to its maximum `2/(b − a)` at `b` with zero
//! slope at both ends (PBRT-v4's `SampleSmoothStep`, used to fade a light in).
//!
//! The CDF in `t` is `F(t) = 2t³ − t⁴`. PBRT inverts it by Newton–bisection to a tolerance;
//! here `F` is increasing and convex on `[0, 1]` (`F'' = 12t(1 − t) ≥ 0`), so Newton's method
//! started above the root converges to it monotonically from above, and
//! `t₀ = min(∛u, (1 + u)/2)` is above it (`F(t) ≥ t³`, and `1 − F(1 − r) ≤ 2r`). Four steps
//! reach `f32` precision from that start everywhere on `[2⁻²⁴, 1)` (checked over every
//! 2⁻²⁴ step in the tests).
//!
//! The interval is clamped as every interval of the warps: NaN `a` → `−2¹²⁶`, NaN `b` →
//! `+2¹²⁶`, bounds clamped into `[−2¹²⁶, 2¹²⁶]`, ordered, and widened to at least `2⁻²⁰` of
//! their magnitude (so `a = b` becomes a narrow interval around `a`). `u` is clamped into
//! `[2⁻²⁴, 1 − 2⁻²⁴]`, so `t ≥ 3·10⁻³` and the pdf of a sample is positive.

use super::parameter::{interval, limit, unit_away_from_zero};
use crate::fixed::clamp_unit;

/// Newton steps from the start above the root.
const NEWTON_STEPS: usize = 4;

/// `t ∈ [0, 1]` with `2t³ − t⁴ = u`, for `u ∈ [2⁻²⁴, 1)`.
#[inline]
fn smoothstep_cdf_inverse(u: f32) -> f32 {
    let mut t = libm::cbrtf(u).min(0.5 + 0.5 * u);
    for _ in 0..NEWTON_STEPS {
        let t2 = t * t;
        let f = t2 * t * (2.0 - t) - u;
        let derivative = t2 * (6.0 - 4.0 * t);
        // derivative > 0 for t > 0, and t stays at or above the root (> 0).
        t -= f / derivative;
    }
    t.clamp(0.0, 1.0)
}

/// A point of `[a, b]` with the smoothstep density: `x = a + t(b − a)` with
/// `2t³ − t⁴ = u` (solved as the [module documentation](self) describes).
///
/// ```
/// use vzorek::warp::{invert_smoothstep, pdf_smoothstep, sample_smoothstep};
/// let x = sample_smoothstep(0.0, 1.0, 0.1875); // F(½) = 2/8 − 1/16
/// assert!((x - 0.5).abs() < 1e-6);
/// assert!((pdf_smoothstep(0.0, 1.0, x) - 1.0).abs() < 1e-5); // 2 s(½) = 1
/// assert!((invert_smoothstep(0.0, 1.0, x) - 0.1875).abs() < 1e-6);
/// let y = sample_smoothstep(10.0, 20.0, 0.5);
/// assert!(y > 15.0 && y < 20.0);
/// ```
#[inline]
pub fn sample_smoothstep(a: f32, b: f32, u: f32) -> f32 {
    let (a, b) = interval(a, b);
    let t = smoothstep_cdf_inverse(unit_away_from_zero(u));
    let x = a + t * (b - a);
    // Never exactly a (where the density is 0), never beyond b.
    limit(x, next_up(a), b)
}

/// The next `f32` above a finite `x`.
#[inline]
fn next_up(x: f32) -> f32 {
    if x == 0.0 {
        f32::from_bits(1)
    } else if x > 0.0 {
        f32::from_bits(x.to_bits() + 1)
    } else {
        f32::from_bits(x.to_bits() - 1)
    }
}

/// The smoothstep density `2·(3t² − 2t³)/(b − a)`, `t = (x − a)/(b − a)`, on `[a, b]`; 0
/// outside it and for NaN.
///
/// ```
/// use vzorek::warp::pdf_smoothstep;
/// assert_eq!(pdf_smoothstep(0.0, 2.0, 2.0), 1.0); // the maximum, 2/(b − a)
/// assert_eq!(pdf_smoothstep(0.0, 2.0, 0.0), 0.0);
/// assert_eq!(pdf_smoothstep(0.0, 2.0, 3.0), 0.0);
/// ```
#[inline]
pub fn pdf_smoothstep(a: f32, b: f32, x: f32) -> f32 {
    let (a, b) = interval(a, b);
    if !(a..=b).contains(&x) {
        return 0.0;
    }
    let width = b - a;
    let t = ((x - a) / width).min(1.0);
    // 2/(b − a) · t² (3 − 2t), ordered so that it does not underflow early.
    (2.0 * t / width) * (t * (3.0 - 2.0 * t))
}

/// The inverse of [`sample_smoothstep`], the CDF `2t³ − t⁴` at `t = (x − a)/(b − a)`
/// clamped into `[0, 1]` (NaN → 0), in `[0, ONE_MINUS_EPSILON]`.
///
/// ```
/// use vzorek::warp::invert_smoothstep;
/// assert_eq!(invert_smoothstep(0.0, 1.0, 0.5), 0.1875);
/// assert_eq!(invert_smoothstep(0.0, 1.0, -3.0), 0.0);
/// ```
#[inline]
pub fn invert_smoothstep(a: f32, b: f32, x: f32) -> f32 {
    let (a, b) = interval(a, b);
    let t = (x - a) / (b - a);
    let t = if t > 0.0 { t.min(1.0) } else { 0.0 };
    let t3 = t * t * t;
    clamp_unit(t3 * (2.0 - t))
}

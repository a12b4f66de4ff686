//! The exponential density `p(x) = λ e^{−λx}` on `[0, ∞)` (free-flight distances in a
//! homogeneous medium), and the same density trimmed to `[0, x_max]`.
//!
//! Inverse CDFs as in PBRT-v4 (`SampleExponential`, `SampleTrimmedExponential`), written
//! with `log1p`/`expm1` so that nothing cancels for small `u`, small `λx` or small `λ x_max`:
//!
//! * `x = −log1p(−u) / λ` (as `−ln(1 − u)` where `1 − u` is exact, e.g. for every `u` on the
//!   `2⁻²⁴` grid), `u = −expm1(−λx)`;
//! * trimmed: `x = −log1p(−u · m) / λ`, `u = −expm1(−λx) / m`, `p(x) = λ e^{−λx} / m`, with
//!   the mass `m = 1 − e^{−λ x_max}` as `−expm1(−λ x_max)` for `λ x_max ≤ ln 2` and as
//!   `1 − e^{−λ x_max}` above, where `e^{−λ x_max} ≤ ½` and nothing cancels (`e`'s error is
//!   at most 0.46 ulp of `m`, the subtraction's ½ ulp: under 1 ulp, as `expm1f`'s).
//!
//! The logarithms and the exponential of `m` use the crate's kernels for arguments already in
//! range, without a general `logf`/`expf`'s special cases: the exponential's bits are those of
//! `libm::expf` there, the logarithm is the division-free table-driven one (within 0.561 ulp,
//! not always `libm::logf`'s bits).
//!
//! The rate `λ` is clamped into `[SCALE_MIN, SCALE_MAX]` = `[10⁻³⁰, 10³⁰]` (NaN, zero and
//! negatives → `10⁻³⁰`). `x_max` is clamped into `[f32::MIN_POSITIVE, +∞]` (NaN, zero and
//! negatives → `f32::MIN_POSITIVE`); `x_max = +∞` is the untrimmed density. `u` is clamped
//! into `[0, ONE_MINUS_EPSILON]`, so `x ≤ 24 ln 2 / λ ≈ 16.6/λ` and `p(x) ≥ 2⁻²⁴ λ > 0`.

use super::maths::{EXP_ARGUMENT_MIN, exp_non_positive, ln_positive_normal_tabled};
use super::parameter::{limit, sanitized_scale};
use crate::fixed::{ONE_MINUS_EPSILON, clamp_unit};

/// The upper end the trimmed exponential uses.
#[inline]
fn sanitized_x_max(x_max: f32) -> f32 {
    if x_max > f32::MIN_POSITIVE {
        x_max
    } else {
        f32::MIN_POSITIVE
    }
}

/// A distance `x ≥ 0` with density `λ e^{−λx}`: `x = −log1p(−u)/λ` (the inverse of the CDF
/// `1 − e^{−λx}`).
///
/// ```
/// use vzorek::warp::{invert_exponential, pdf_exponential, sample_exponential};
/// let x = sample_exponential(2.0, 0.5); // the median, ln 2 / λ
/// assert!((x - core::f32::consts::LN_2 / 2.0).abs() < 1e-7);
/// assert!((pdf_exponential(2.0, x) - 1.0).abs() < 1e-6); // λ e^{−ln 2}
/// assert!((invert_exponential(2.0, x) - 0.5).abs() < 1e-7);
/// ```
#[inline]
#[allow(clippy::manual_clamp)] // `f32::clamp` would pass NaN through
pub fn sample_exponential(rate: f32, u: f32) -> f32 {
    // `clamp_unit(u)` up to the sign of zero, in two instructions (`max` with a constant
    // maps NaN to it); + 0.0 turns the −0 of u = ±0 into +0.
    let u = u.max(0.0).min(ONE_MINUS_EPSILON);
    -log_one_minus(u) / sanitized_scale(rate) + 0.0
}

/// `ln(1 − u)` for `u ∈ [0, ONE_MINUS_EPSILON]`: `ln(1 − u)` when `1 − u` is exact (every
/// `u` on the `2⁻²⁴` grid of [`crate::fixed::to_f32`], and every `u ≥ ½`), where it is as
/// accurate as `log1pf(−u)` and cheaper; `log1pf(−u)` otherwise.
#[inline]
pub(crate) fn log_one_minus(u: f32) -> f32 {
    let d = 1.0 - u;
    if 1.0 - d == u {
        // d ∈ [2⁻²⁴, 1]: a positive normal f32.
        ln_positive_normal_tabled(d)
    } else {
        libm::log1pf(-u)
    }
}

/// The exponential density `λ e^{−λx}` for `x ≥ 0`, 0 for `x < 0` and NaN.
///
/// ```
/// use vzorek::warp::pdf_exponential;
/// assert_eq!(pdf_exponential(3.0, 0.0), 3.0);
/// assert_eq!(pdf_exponential(3.0, -1.0), 0.0);
/// ```
#[inline]
pub fn pdf_exponential(rate: f32, x: f32) -> f32 {
    if x >= 0.0 {
        let rate = sanitized_scale(rate);
        rate * libm::expf(-rate * x)
    } else {
        0.0
    }
}

/// The inverse of [`sample_exponential`], the CDF `−expm1(−λx)`, clamped into
/// `[0, ONE_MINUS_EPSILON]` (NaN and negative `x` → 0).
///
/// ```
/// use vzorek::warp::invert_exponential;
/// assert_eq!(invert_exponential(1.0, 0.0), 0.0);
/// assert!((invert_exponential(1.0, 1.0) - (1.0 - (-1.0f32).exp())).abs() < 1e-7);
/// ```
#[inline]
pub fn invert_exponential(rate: f32, x: f32) -> f32 {
    clamp_unit(-libm::expm1f(-sanitized_scale(rate) * x.max(0.0)))
}

/// `λ x_max` below which the trimmed density is uniform on `[0, x_max]` to `f32` precision
/// (its relative deviation is below `λ x_max`), and is computed as such: there
/// `expm1(−λ x_max)` would lose its digits to underflow.
const UNIFORM_BELOW: f32 = 1.0e-30;

/// `λ x_max` above which the mass `1 − e^{−λ x_max}` is computed as written: `ln 2`, where
/// `e = e^{−λ x_max} ≤ ½ ≤ m`, so `e`'s error (≤ 0.91 ulp of `e`) is at most 0.46 ulp of `m`
/// and the subtraction adds ≤ ½ ulp.
const MASS_BY_EXP_ABOVE: f32 = core::f32::consts::LN_2;

/// The trimmed density's mass `m = 1 − e^{−t}` for `t = λ x_max ≥ UNIFORM_BELOW`, in
/// `(0, 1]`: `−expm1(−t)` up to `ln 2`, `1 − e^{−t}` above (`t` is capped at 87, beyond which
/// `m` rounds to 1 either way).
#[inline]
fn trimmed_mass(rate_x_max: f32) -> f32 {
    if rate_x_max > MASS_BY_EXP_ABOVE {
        1.0 - exp_non_positive((-rate_x_max).max(EXP_ARGUMENT_MIN))
    } else {
        -libm::expm1f(-rate_x_max)
    }
}

/// A distance in `[0, x_max]` with density `λ e^{−λx} / m`, `m = 1 − e^{−λ x_max}`:
/// `x = −log1p(−u m) / λ`, clamped into `[0, x_max]`.
///
/// ```
/// use vzorek::warp::{
///     invert_trimmed_exponential, pdf_trimmed_exponential, sample_trimmed_exponential,
/// };
/// let x = sample_trimmed_exponential(1.0, 2.0, 0.75);
/// assert!(x > 0.0 && x < 2.0);
/// assert!((invert_trimmed_exponential(1.0, 2.0, x) - 0.75).abs() < 1e-6);
/// // A tiny rate leaves the uniform density on [0, x_max].
/// assert!((pdf_trimmed_exponential(1.0e-20, 4.0, 1.0) - 0.25).abs() < 1e-6);
/// ```
#[inline]
pub fn sample_trimmed_exponential(rate: f32, x_max: f32, u: f32) -> f32 {
    let rate = sanitized_scale(rate);
    let x_max = sanitized_x_max(x_max);
    let u = clamp_unit(u);
    let rate_x_max = rate * x_max;
    let x = if rate_x_max < UNIFORM_BELOW {
        u * x_max
    } else {
        // ln(1 + y) for y = −u·m ∈ (−1, 0]: ln(1 + y) where 1 + y ≤ ¾ (its rounding,
        // ≤ 2⁻²⁵, is then below 2⁻²³ of the result; 1 + y ≥ 1 − ONE_MINUS_EPSILON = 2⁻²⁴ is
        // a normal f32), log1pf(y) above.
        let y = -(u * trimmed_mass(rate_x_max));
        let log = if y < -0.25 {
            ln_positive_normal_tabled(1.0 + y)
        } else {
            libm::log1pf(y)
        };
        -log / rate
    };
    limit(x, 0.0, x_max)
}

/// The density of [`sample_trimmed_exponential`]: `λ e^{−λx} / (1 − e^{−λ x_max})` on
/// `[0, x_max]` (`1/x_max` where `λ x_max < 10⁻³⁰`), 0 outside it and for NaN.
///
/// ```
/// use vzorek::warp::pdf_trimmed_exponential;
/// let p = pdf_trimmed_exponential(1.0, 1.0, 0.0);
/// assert!((p - 1.0 / (1.0 - (-1.0f32).exp())).abs() < 1e-6);
/// assert_eq!(pdf_trimmed_exponential(1.0, 1.0, 1.5), 0.0);
/// ```
#[inline]
pub fn pdf_trimmed_exponential(rate: f32, x_max: f32, x: f32) -> f32 {
    let x_max = sanitized_x_max(x_max);
    if !(0.0..=x_max).contains(&x) {
        return 0.0;
    }
    let rate = sanitized_scale(rate);
    let rate_x_max = rate * x_max;
    // e^{−λx} / ∫₀^{x_max} e^{−λt} dt, the integral being x_max where λ x_max is negligible.
    let mass = if rate_x_max < UNIFORM_BELOW {
        x_max
    } else {
        trimmed_mass(rate_x_max) / rate
    };
    libm::expf(-rate * x) / mass
}

/// The inverse of [`sample_trimmed_exponential`]: `u = −expm1(−λx) / (1 − e^{−λ x_max})` for
/// `x` clamped into `[0, x_max]` (NaN → 0), in `[0, ONE_MINUS_EPSILON]`.
///
/// ```
/// use vzorek::warp::invert_trimmed_exponential;
/// assert_eq!(invert_trimmed_exponential(1.0, 2.0, 0.0), 0.0);
/// assert_eq!(invert_trimmed_exponential(1.0, 2.0, 5.0), vzorek::ONE_MINUS_EPSILON);
/// ```
#[inline]
pub fn invert_trimmed_exponential(rate: f32, x_max: f32, x: f32) -> f32 {
    let rate = sanitized_scale(rate);
    let x_max = sanitized_x_max(x_max);
    let x = if x > 0.0 { x.min(x_max) } else { 0.0 };
    let rate_x_max = rate * x_max;
    if rate_x_max < UNIFORM_BELOW {
        clamp_unit(x / x_max)
    } else {
        clamp_unit(-libm::expm1f(-rate * x) / trimmed_mass(rate_x_max))
    }
}

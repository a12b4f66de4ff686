//! The normal (Gaussian) density `p(x) = e^{−(x−μ)²/2σ²} / (σ√(2π))` by its inverse CDF
//! `x = μ + σ√2 · erf⁻¹(2u − 1)`, so that the map is monotone, takes stratified and QMC
//! points, and inverts (`u = ½ erfc(−(x − μ)/(σ√2))`); Box–Muller does neither.
//!
//! `erf⁻¹` is M. Giles' single-precision approximation ("Approximating the erfinv
//! function", GPU Computing Gems Jade, 2011): with `w = −ln(1 − y²)`, a degree-8 polynomial
//! in `w − 2.5` for `w < 5` and one in `√w − 3` beyond (coefficients from the paper). Here
//! `1 − y² = 4u(1 − u)` is formed from `u` directly, so the tails do not cancel. PBRT-v4's
//! `SampleNormal` uses the same inverse-CDF formula with another polynomial fit of `erf⁻¹`.
//!
//! Parameters: `μ` NaN → 0 and `±∞` → `±f32::MAX`; `σ` clamped into
//! `[SCALE_MIN, SCALE_MAX]` = `[10⁻³⁰, 10³⁰]` (NaN, zero, negatives → `10⁻³⁰`). `u` is
//! clamped into `[2⁻²⁴, 1 − 2⁻²⁴]`, so `|x − μ| ≤ 5.3σ` (symmetric tails; `x` is rounded
//! towards `μ` where the `f32` spacing is coarser than `σ`, so the pdf of a sample never
//! underflows) and the result is clamped into `[−f32::MAX, f32::MAX]`.

use core::f32::consts::SQRT_2;

use super::parameter::{sanitized_scale, unit_away_from_zero};
use crate::fixed::clamp_unit;

/// `1/√(2π)`.
const INV_SQRT_TAU: f32 = 0.398_942_3;

/// `erf⁻¹(y)` for `y = 2u − 1`, given `u` (Giles 2011, single precision); `u ∈ (0, 1)`.
#[inline]
fn erf_inv_of_unit(u: f32) -> f32 {
    let y = 2.0 * u - 1.0;
    let w = -libm::logf(4.0 * u * (1.0 - u));
    let p = if w < 5.0 {
        let w = w - 2.5;
        let mut p = 2.810_226_4e-8;
        p = 3.432_739_4e-7 + p * w;
        p = -3.523_387_7e-6 + p * w;
        p = -4.391_506_5e-6 + p * w;
        p = 2.185_808_7e-4 + p * w;
        p = -1.253_725e-3 + p * w;
        p = -4.177_681_6e-3 + p * w;
        p = 2.466_407_3e-1 + p * w;
        1.501_409_4 + p * w
    } else {
        let w = libm::sqrtf(w) - 3.0;
        let mut p = -2.002_142_6e-4;
        p = 1.009_505_6e-4 + p * w;
        p = 1.349_343_2e-3 + p * w;
        p = -3.673_428_4e-3 + p * w;
        p = 5.739_507_7e-3 + p * w;
        p = -7.622_461_3e-3 + p * w;
        p = 9.438_870_5e-3 + p * w;
        p = 1.001_674 + p * w;
        2.832_976_8 + p * w
    };
    p * y
}

/// `μ` as the normal functions use it.
#[inline]
fn sanitized_mean(mean: f32) -> f32 {
    if mean.is_nan() {
        0.0
    } else {
        mean.clamp(-f32::MAX, f32::MAX)
    }
}

/// A point with the normal density of mean `μ` and standard deviation `σ`:
/// `x = μ + σ√2 · erf⁻¹(2u − 1)`.
///
/// ```
/// use vzorek::warp::{invert_normal, pdf_normal, sample_normal};
/// assert_eq!(sample_normal(3.0, 2.0, 0.5), 3.0);
/// let x = sample_normal(0.0, 1.0, 0.841_344_7); // Φ(1)
/// assert!((x - 1.0).abs() < 1e-5);
/// assert!((pdf_normal(0.0, 1.0, 1.0) - 0.241_970_72).abs() < 1e-7);
/// assert!((invert_normal(0.0, 1.0, x) - 0.841_344_7).abs() < 1e-6);
/// ```
#[inline]
pub fn sample_normal(mean: f32, sigma: f32, u: f32) -> f32 {
    let z = SQRT_2 * erf_inv_of_unit(unit_away_from_zero(u));
    let mean = sanitized_mean(mean);
    let offset = sanitized_scale(sigma) * z;
    let x = (mean + offset).clamp(-f32::MAX, f32::MAX);
    // Where the f32 spacing near μ is several σ, rounding could move x many σ out, where the
    // pdf underflows to 0; take the neighbour towards μ instead, so |x − μ| ≤ |σz|.
    if (x - mean).abs() > offset.abs() {
        step_towards(x, mean)
    } else {
        x
    }
}

/// The `f32` next to a finite `x` in the direction of `target` (`x ≠ target`).
#[inline]
fn step_towards(x: f32, target: f32) -> f32 {
    let bits = x.to_bits();
    // Away from zero is +1 in the magnitude bits, towards zero −1 (x ≠ 0 here, since
    // |x − μ| > |offset| ≥ 0 means x moved away from μ).
    let away_from_zero = (target > x) == (x > 0.0);
    if x == 0.0 {
        f32::from_bits(1).copysign(target)
    } else if away_from_zero {
        f32::from_bits(bits + 1)
    } else {
        f32::from_bits(bits - 1)
    }
}

/// The normal density `e^{−z²/2} / (σ√(2π))`, `z = (x − μ)/σ`; 0 for NaN `x`.
///
/// ```
/// use vzorek::warp::pdf_normal;
/// assert!((pdf_normal(0.0, 1.0, 0.0) - 0.398_942_3).abs() < 1e-7);
/// assert!((pdf_normal(5.0, 0.5, 5.0) - 0.797_884_6).abs() < 1e-6);
/// ```
#[inline]
pub fn pdf_normal(mean: f32, sigma: f32, x: f32) -> f32 {
    let sigma = sanitized_scale(sigma);
    let z = (x - sanitized_mean(mean)) / sigma;
    if z.is_finite() {
        INV_SQRT_TAU / sigma * libm::expf(-0.5 * z * z)
    } else {
        0.0
    }
}

/// The inverse of [`sample_normal`], the CDF `½ erfc(−(x − μ)/(σ√2))` (accurate in both
/// tails), clamped into `[0, ONE_MINUS_EPSILON]`; NaN `x` → 0.
///
/// ```
/// use vzorek::warp::invert_normal;
/// assert_eq!(invert_normal(1.0, 3.0, 1.0), 0.5);
/// assert!((invert_normal(0.0, 1.0, -3.0) - 1.349_898e-3).abs() < 1e-8);
/// ```
#[inline]
pub fn invert_normal(mean: f32, sigma: f32, x: f32) -> f32 {
    let z = (x - sanitized_mean(mean)) / sanitized_scale(sigma);
    if z.is_nan() {
        return 0.0;
    }
    clamp_unit(0.5 * libm::erfcf(-z * (1.0 / SQRT_2)))
}

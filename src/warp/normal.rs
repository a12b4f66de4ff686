//! The normal (Gaussian) density `p(x) = e^{−(x−μ)²/2σ²} / (σ√(2π))` by its inverse CDF
//! `x = μ + σ Φ⁻¹(u)` (`= μ + σ√2 · erf⁻¹(2u − 1)`), so that the map is monotone, takes stratified and QMC
//! points, and inverts (`u = ½ erfc(−(x − μ)/(σ√2))`); Box–Muller does neither.
//!
//! `Φ⁻¹` is Wichura's `PPND7` (Algorithm AS 241, 1988), evaluated in `f32`: a rational
//! function of `(u − ½)²` for `u ∈ [0.075, 0.925]`, which takes no logarithm, and one of
//! `√(−ln min(u, 1 − u))` in the tails (see `standard_normal_quantile` in the source for the
//! form that keeps it monotone). Over every `u` of the `2⁻²⁴` grid the sample is monotone,
//! exactly odd about `u = ½`, and `|Φ(z) − u| ≤ 5.1 · 10⁻⁶ · min(u, 1 − u)` (measured
//! 5.0 · 10⁻⁶, in the far tail, where one ulp of `z` is already `2.4 · 10⁻⁶` of the tail
//! mass). PBRT-v4's `SampleNormal` uses the same inverse-CDF map through a polynomial fit of
//! `erf⁻¹`.
//!
//! Parameters: `μ` NaN → 0 and `±∞` → `±f32::MAX`; `σ` clamped into
//! `[SCALE_MIN, SCALE_MAX]` = `[10⁻³⁰, 10³⁰]` (NaN, zero, negatives → `10⁻³⁰`). `u` is
//! clamped into `[2⁻²⁴, 1 − 2⁻²⁴]`, so `|σz| ≤ 5.3σ` (symmetric tails). `x = μ + σz` is
//! rounded to nearest where `|μ| ≤ 2²²σ` (the `f32` spacing there is at most `σ/2`, so
//! `|x − μ| ≤ |σz| + σ/4`), and towards `μ` beyond, where the spacing is coarser (so
//! `|x − μ| ≤ |σz|`): the pdf of a sample never underflows. The result is clamped into
//! `[−f32::MAX, f32::MAX]`.

use core::f32::consts::SQRT_2;

use super::maths::ln_positive_normal;
use super::parameter::{sanitized_scale, unit_away_from_zero};
use crate::fixed::clamp_unit;

/// `1/√(2π)`.
const INV_SQRT_TAU: f32 = 0.398_942_3;

/// `|u − ½|` up to which [`standard_normal_quantile`] takes its central fit (Wichura's
/// split): `u ∈ [0.075, 0.925]`, 85 % of the unit interval, without a logarithm.
const CENTRAL_HALF_WIDTH: f32 = 0.425;

/// `Φ⁻¹(u)` for `u ∈ [2⁻²⁴, 1 − 2⁻²⁴]`: Wichura's single-precision `PPND7` (Algorithm AS 241,
/// Applied Statistics 37, 1988; its fit is good to 1.2 · 10⁻⁷ relative), evaluated in `f32`.
/// With `q = u − ½`: for `|q| ≤ 0.425`, `z = q · A(r)/B(r)` with `r = 0.180625 − q²`; beyond,
/// with `t = min(u, 1 − u)` (exact, so the tails keep their digits), `z = ±C(s)/D(s)` with
/// `s = √(−ln t) − 1.6`. `A`, `B`, `C` are cubics and `D` a quadratic (the paper's
/// coefficients); its third branch, for `√(−ln t) > 5`, lies below `u = 2⁻²⁴` and is never
/// taken.
///
/// Each ratio is evaluated as its value at the branch's reference point plus a correction,
/// `A/B = a₀ + r·N(r)/B(r)` with `N = (A − a₀B)/r` (and `C/D = c₀ + s·M(s)/D(s)` alike), the
/// same rational function with coefficients `aᵢ − a₀bᵢ` computed in `f64`: the rounding
/// noise is then that of the correction, below the change of one step of the `2⁻²⁴` grid, so
/// `z` is monotone on the grid (the plain `A/B` steps back by an ulp at 1 320 grid points).
/// The value depends on `u` only through `|q|` and `t`, so `z(1 − u) = −z(u)` exactly where
/// `1 − u` is exact (every `u` on the grid). `tests/warp_normal_quantile.rs` checks the grid
/// exhaustively.
#[inline]
#[allow(clippy::excessive_precision)] // the paper's digits, and the corrections' in f64
fn standard_normal_quantile(u: f32) -> f32 {
    let q = u - 0.5;
    let magnitude = q.abs();
    let z = if magnitude <= CENTRAL_HALF_WIDTH {
        let r = 0.180_625 - magnitude * magnitude;
        let n = (-168.463_820_185_547_12 * r - 107.471_845_752_173_89) * r - 10.179_042_062_815_064;
        let b = ((67.187_563_600 * r + 78.757_757_664) * r + 17.895_169_469) * r + 1.0;
        magnitude * (3.387_132_717_9 + r * n / b)
    } else {
        // t ∈ [2⁻²⁴, 0.075]: a positive normal f32.
        let t = u.min(1.0 - u);
        let s = libm::sqrtf(-ln_positive_normal(t)) - 1.6;
        let m = (0.170_238_211_03 * s + 1.135_615_193_631_963) * s + 1.707_739_778_339_371_3;
        let d = (0.120_211_329_75 * s + 0.737_001_642_50) * s + 1.0;
        1.423_437_277_7 + s * m / d
    };
    z.copysign(q)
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
/// `x = μ + σ Φ⁻¹(u)`.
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
    let z = standard_normal_quantile(unit_away_from_zero(u));
    let mean = sanitized_mean(mean);
    let sigma = sanitized_scale(sigma);
    let offset = sigma * z;
    let x = (mean + offset).clamp(-f32::MAX, f32::MAX);
    // For |μ| ≤ 2²²σ the f32 spacing near x is at most σ/2, so rounding to nearest moves x by
    // at most σ/4: |x − μ| ≤ |σz| + σ/4 ≤ 5.6σ, and the pdf stays positive. This test
    // depends on the parameters only, so a renderer's branch predictor learns it; the
    // per-sample guard below flips at random about half the time and cost ~5 ns a sample.
    if mean.abs() <= FINE_SPACING * sigma {
        return x;
    }
    // Where the f32 spacing near μ is several σ, rounding could move x many σ out, where the
    // pdf underflows to 0; take the neighbour towards μ instead, so |x − μ| ≤ |σz|.
    if (x - mean).abs() > offset.abs() {
        step_towards(x, mean)
    } else {
        x
    }
}

/// `2²²`: [`sample_normal`] rounds to nearest for `|μ| ≤ 2²²σ`, and towards `μ` beyond.
const FINE_SPACING: f32 = 4_194_304.0;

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

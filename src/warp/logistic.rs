//! The logistic density of scale `s`, `p(x) = e^{−|x|/s} / (s(1 + e^{−|x|/s})²)` (a smooth,
//! cheap stand-in for the Gaussian, used by pixel filters), on the whole line and trimmed to
//! `[a, b]`.
//!
//! Its CDF is `P(x) = 1/(1 + e^{−x/s})` and its inverse `x = s·ln(u/(1 − u))`, evaluated as
//! written: `1 − u` is exact for `u ≥ ½` and nearly so below, so neither tail cancels
//! (PBRT-v4's `SampleLogistic` writes `−s ln(1/u − 1)`, whose `1/u − 1` cancels near `u = 1`).
//!
//! The trimmed density is `p(x) / (P(b) − P(a))` on `[a, b]` (PBRT-v4's
//! `SampleTrimmedLogistic`: `x = P⁻¹(lerp(u, P(a), P(b)))`). Here the interval is first
//! mirrored so that its centre is at or below 0, where `P` keeps full relative precision.
//! An interval narrower than one scale is sampled by its offset from `a`,
//! `d = s·log1p(u(1 + A)QE / (1 − uAQE))` with `A = e^{a/s}`, `Q = 1 − P(b)`,
//! `E = expm1((b − a)/s)` (the exact solution of `P(a + d) − P(a) = u(P(b) − P(a))`, which
//! cancels nowhere; PBRT's form loses the interval to the rounding of `P(a)`); one narrower
//! than `10⁻²⁰` scales as uniform; and an interval wholly beyond 40 scales in a tail, where
//! the density equals its asymptote `e^{−|x|/s}/s` to `f32` precision, as that trimmed
//! exponential (PBRT's form divides 0 by 0 there).
//!
//! Parameters: the scale is clamped into `[SCALE_MIN, SCALE_MAX]` = `[10⁻³⁰, 10³⁰]` (NaN,
//! zero, negatives → `10⁻³⁰`); the bounds as every interval of the warps: NaN `a` →
//! `−2¹²⁶`, NaN `b` → `+2¹²⁶` (so NaN and infinite bounds leave that side untrimmed),
//! ordered, and widened to at least `2⁻²⁰` of their magnitude. `u` is clamped into
//! `[2⁻²⁴, 1 − 2⁻²⁴]`, so untrimmed samples are within `±16.7 s`.

use super::maths::{EXP_ARGUMENT_MIN, exp_non_positive, ln_positive_normal_tabled};
use super::parameter::{interval, limit, sanitized_scale, unit_away_from_zero};
use crate::fixed::clamp_unit;

/// How many scales into the tail the logistic density is its exponential asymptote
/// `e^{−|x|/s}/s` to `f32` precision (their ratio is `(1 + e^{−40})⁻²`).
const TAIL: f32 = 40.0;

/// A point with the logistic density of scale `s`: `x = s·ln(u/(1 − u))`.
///
/// ```
/// use vzorek::warp::{invert_logistic, pdf_logistic, sample_logistic};
/// assert_eq!(sample_logistic(2.0, 0.5), 0.0);
/// let x = sample_logistic(1.0, 0.75); // ln 3
/// assert!((x - 3.0f32.ln()).abs() < 1e-6);
/// assert!((pdf_logistic(1.0, x) - 0.1875).abs() < 1e-6); // P(1 − P) / s
/// assert!((invert_logistic(1.0, x) - 0.75).abs() < 1e-6);
/// ```
#[inline]
pub fn sample_logistic(scale: f32, u: f32) -> f32 {
    let s = sanitized_scale(scale);
    let u = unit_away_from_zero(u);
    // logit(u) for u ∈ [2⁻²⁴, 1 − 2⁻²⁴]: the quotient is in [2⁻²⁴, 2²⁴], a positive normal.
    s * ln_positive_normal_tabled(u / (1.0 - u))
}

/// The logistic density `e^{−|x|/s} / (s(1 + e^{−|x|/s})²)`; 0 for NaN.
///
/// ```
/// use vzorek::warp::pdf_logistic;
/// assert_eq!(pdf_logistic(1.0, 0.0), 0.25);
/// assert_eq!(pdf_logistic(2.0, 0.0), 0.125);
/// assert_eq!(pdf_logistic(1.0, f32::NAN), 0.0);
/// ```
#[inline]
pub fn pdf_logistic(scale: f32, x: f32) -> f32 {
    let s = sanitized_scale(scale);
    density(s, x)
}

/// `e^{−|x|/s} / (s(1 + e^{−|x|/s})²)`, 0 for NaN.
#[inline]
fn density(s: f32, x: f32) -> f32 {
    density_times_scale(s, x) / s
}

/// `s · p(x) = e^{−|x|/s} / (1 + e^{−|x|/s})²`, 0 for NaN: the trimmed pdf divides it by
/// `P(b) − P(a)` before dividing by `s`, so that neither an extreme scale nor a tail
/// underflows an intermediate.
#[inline]
fn density_times_scale(s: f32, x: f32) -> f32 {
    if x.is_nan() {
        return 0.0;
    }
    let e = libm::expf(-x.abs() / s);
    let one_plus_e = 1.0 + e;
    e / (one_plus_e * one_plus_e)
}

/// The CDF `P(x) = 1/(1 + e^{−x/s})`, as `e^{x/s}/(1 + e^{x/s})` for `x < 0` (full
/// relative precision in the lower tail).
/// `(P(x), 1 − P(x))` for the logistic of scale `s`, both from `e = e^{−|x|/s}` (exponent
/// raised to [`EXP_ARGUMENT_MIN`]): `(e, 1)/(1 + e)` for `x < 0`, `(1, e)/(1 + e)` otherwise,
/// so neither cancels. `x` must not be NaN.
#[inline]
fn cdf_pair(s: f32, x: f32) -> (f32, f32) {
    let e = exp_non_positive((-x.abs() / s).max(EXP_ARGUMENT_MIN));
    let r = 1.0 / (1.0 + e);
    let er = e * r;
    if x < 0.0 { (er, r) } else { (r, er) }
}

#[inline]
fn cdf(s: f32, x: f32) -> f32 {
    if x < 0.0 {
        let e = libm::expf(x / s);
        e / (1.0 + e)
    } else {
        1.0 / (1.0 + libm::expf(-x / s))
    }
}

/// The inverse of [`sample_logistic`], the CDF `1/(1 + e^{−x/s})`, clamped into
/// `[0, ONE_MINUS_EPSILON]`; NaN → 0.
///
/// ```
/// use vzorek::warp::invert_logistic;
/// assert_eq!(invert_logistic(1.0, 0.0), 0.5);
/// assert_eq!(invert_logistic(1.0, f32::NEG_INFINITY), 0.0);
/// ```
#[inline]
pub fn invert_logistic(scale: f32, x: f32) -> f32 {
    if x.is_nan() {
        return 0.0;
    }
    clamp_unit(cdf(sanitized_scale(scale), x))
}

/// Below this interval width (in scales) the trimmed density is uniform to `f32` precision
/// (its relative slope is below the width) and is computed as such.
const UNIFORM_BELOW: f32 = 1.0e-20;

/// How a trimmed logistic is evaluated, by where its interval lies (in the mirrored frame).
#[derive(Clone, Copy, PartialEq)]
enum Shape {
    /// Beyond [`TAIL`] scales below 0: the exponential asymptote `e^{x/s}/s`.
    Tail,
    /// Narrower than [`UNIFORM_BELOW`] scales: uniform.
    Uniform,
    /// Narrower than one scale: offsets from `lo`, so `P(lo)` never absorbs them.
    Narrow,
    /// Everything else: PBRT's `P⁻¹(lerp(u, P(a), P(b)))`.
    Wide,
}

/// A trimmed logistic problem in its mirrored frame: the interval `[lo, hi]` with
/// `lo + hi ≤ 0` (so `lo ≤ 0` and `P` keeps full relative precision), and whether the
/// caller's interval was mirrored.
#[derive(Clone, Copy)]
struct Trimmed {
    s: f32,
    lo: f32,
    hi: f32,
    /// `(hi − lo)/s`.
    width: f32,
    shape: Shape,
    mirrored: bool,
}

impl Trimmed {
    #[inline]
    fn new(s: f32, a: f32, b: f32) -> Trimmed {
        let s = sanitized_scale(s);
        let (a, b) = interval(a, b);
        let mirrored = 0.5 * a + 0.5 * b > 0.0;
        let (lo, hi) = if mirrored { (-b, -a) } else { (a, b) };
        let width = (hi - lo) / s;
        let shape = if hi < -TAIL * s {
            Shape::Tail
        } else if width < UNIFORM_BELOW {
            Shape::Uniform
        } else if width < 1.0 {
            Shape::Narrow
        } else {
            Shape::Wide
        };
        Trimmed {
            s,
            lo,
            hi,
            width,
            shape,
            mirrored,
        }
    }

    /// The point of `[lo, hi]` at `u` (in the mirrored frame), increasing in `u`.
    /// `v = 1 − u` from before mirroring. The wide shape is sampled by [`sample_wide`] in
    /// the caller's frame before a `Trimmed` is made; this handles the others, out of line.
    #[inline(never)]
    fn sample(&self, u: f32, v: f32) -> f32 {
        let (s, lo, hi) = (self.s, self.lo, self.hi);
        let x = match self.shape {
            // Density ∝ e^{x/s}: x = hi + s·ln(1 − (1 − u)(1 − e^{−(hi − lo)/s})).
            Shape::Tail => hi + s * libm::log1pf(v * libm::expm1f(-self.width)),
            Shape::Uniform => lo + u * (hi - lo),
            // P(lo + d) − P(lo) = u (P(hi) − P(lo)) solved for d, with A = e^{lo/s},
            // Q = 1 − P(hi), E = expm1((hi − lo)/s):
            // d = s·log1p(u(1 + A) Q E / (1 − u A Q E)).
            Shape::Narrow => {
                let a = libm::expf(lo / s);
                let q_e = (1.0 - cdf(s, hi)) * libm::expm1f(self.width);
                lo + s * libm::log1pf(u * (1.0 + a) * q_e / (1.0 - u * a * q_e))
            }
            Shape::Wide => return sample_wide(s, lo, hi, u, v),
        };
        limit(x, lo, hi)
    }

    /// The density at `x ∈ [lo, hi]` of the mirrored frame.
    fn pdf(&self, x: f32) -> f32 {
        let s = self.s;
        match self.shape {
            Shape::Tail => libm::expf((x - self.hi) / s) / (s * -libm::expm1f(-self.width)),
            Shape::Uniform => 1.0 / (self.hi - self.lo),
            // p(x) / (P(lo)(1 − P(hi)) E) with p = P(1 − P)/s, ratios first (no underflow).
            Shape::Narrow => {
                let p_x = cdf(s, x);
                let ratio_lo = p_x / cdf(s, self.lo);
                let ratio_hi = (1.0 - p_x) / (1.0 - cdf(s, self.hi));
                ratio_lo * ratio_hi / (s * libm::expm1f(self.width))
            }
            Shape::Wide => density_times_scale(s, x) / (cdf(s, self.hi) - cdf(s, self.lo)) / s,
        }
    }

    /// The CDF at `x ∈ [lo, hi]` of the mirrored frame.
    fn cdf(&self, x: f32) -> f32 {
        let (s, lo, hi) = (self.s, self.lo, self.hi);
        match self.shape {
            Shape::Tail => 1.0 - libm::expm1f((x - hi) / s) / libm::expm1f(-self.width),
            Shape::Uniform => (x - lo) / (hi - lo),
            // (1 − P(x)) expm1((x − lo)/s) / ((1 − P(hi)) expm1((hi − lo)/s))
            Shape::Narrow => {
                (1.0 - cdf(s, x)) * libm::expm1f((x - lo) / s)
                    / ((1.0 - cdf(s, hi)) * libm::expm1f(self.width))
            }
            Shape::Wide => {
                let p_lo = cdf(s, lo);
                (cdf(s, x) - p_lo) / (cdf(s, hi) - p_lo)
            }
        }
    }

    /// `x` of the caller's frame in the mirrored one, and back.
    fn mirror_if_needed(&self, x: f32) -> f32 {
        if self.mirrored { -x } else { x }
    }
}

/// A point of `[a, b]` with the logistic density of scale `s` trimmed to it,
/// `p(x) / (P(b) − P(a))`: `x = P⁻¹(P(a) + u(P(b) − P(a)))`, computed as the
/// [module documentation](self) describes, and clamped into `[a, b]`.
///
/// ```
/// use vzorek::warp::{
///     invert_trimmed_logistic, pdf_trimmed_logistic, sample_trimmed_logistic,
/// };
/// let x = sample_trimmed_logistic(0.5, -1.0, 1.0, 0.5);
/// assert!(x.abs() < 1e-6); // symmetric interval: the median is 0
/// let x = sample_trimmed_logistic(0.5, -1.0, 2.0, 0.3);
/// assert!((invert_trimmed_logistic(0.5, -1.0, 2.0, x) - 0.3).abs() < 1e-6);
/// assert!(pdf_trimmed_logistic(0.5, -1.0, 2.0, x) > pdf_trimmed_logistic(0.5, -1.0, 2.0, 1.9));
/// // Far in the tail, where P(a) and P(b) both underflow, it still samples.
/// let far = sample_trimmed_logistic(1.0, 200.0, 201.0, 0.5);
/// assert!(far > 200.0 && far < 201.0 && pdf_trimmed_logistic(1.0, 200.0, 201.0, far) > 0.0);
/// ```
#[inline]
pub fn sample_trimmed_logistic(scale: f32, a: f32, b: f32, u: f32) -> f32 {
    let s = sanitized_scale(scale);
    let (lo, hi) = interval(a, b);
    let u = unit_away_from_zero(u);
    let v = 1.0 - u;
    // The wide shape (Trimmed::new's test, which mirroring does not change: its tail test
    // `hi < −TAIL·s` in the mirrored frame is this one on whichever side the centre is).
    let tail = TAIL * s;
    if (hi - lo) / s >= 1.0 && hi >= -tail && lo <= tail {
        return sample_wide(s, lo, hi, u, v);
    }
    sample_other_shapes(Trimmed::new(scale, a, b), u, v)
}

/// [`sample_trimmed_logistic`] for the shapes other than wide.
#[inline(never)]
fn sample_other_shapes(trimmed: Trimmed, u: f32, v: f32) -> f32 {
    // Mirroring reverses the order; swapping u and 1 − u keeps the map increasing in u.
    let (u, v) = if trimmed.mirrored { (v, u) } else { (u, v) };
    trimmed.mirror_if_needed(trimmed.sample(u, v))
}

/// The trimmed logistic on an interval `[lo, hi]` at least one scale wide and not wholly
/// beyond `TAIL` scales, with `v = 1 − u` (in any frame: no mirroring needed):
/// `x = s·ln(T/(1 − T))` with `T = P(lo) + u·M`, `1 − T = Q(hi) + v·M`, the mass
/// `M = P(hi) − P(lo)` (or `Q(lo) − Q(hi)` for `lo ≥ 0`, where `P` is near 1) and `Q = 1 − P`
/// from the same exponential as `P`: sums of positive terms, so nothing cancels.
///
/// Every argument is in its kernel's range: `P` and `Q` come from `e^{−|x|/s}` with the
/// exponent raised to `−87` (`e⁻⁸⁷ ≈ 1.6·10⁻³⁸`; beyond 87 scales `P` or `Q` is below
/// `10⁻³⁷`, while the interval reaches within 40 scales of 0, so the mass is at least
/// `0.46 · P(−40) ≈ 2·10⁻¹⁸` and the change is below `10⁻¹⁹` relative). With `u, v ≥ 2⁻²⁴`,
/// `T/(1 − T)` then lies in `[10⁻²⁶, 10²⁶]`: a positive normal number, as
/// [`ln_positive_normal_tabled`] needs.
#[inline]
fn sample_wide(s: f32, lo: f32, hi: f32, u: f32, v: f32) -> f32 {
    let (p_lo, q_lo) = cdf_pair(s, lo);
    let (p_hi, q_hi) = cdf_pair(s, hi);
    let mass = if lo < 0.0 { p_hi - p_lo } else { q_lo - q_hi };
    let x = s * ln_positive_normal_tabled((p_lo + u * mass) / (q_hi + v * mass));
    limit(x, lo, hi)
}

/// The density of [`sample_trimmed_logistic`], `p(x)/(P(b) − P(a))` on `[a, b]` (with the
/// interval as the clamps leave it), 0 outside it and for NaN.
///
/// ```
/// use vzorek::warp::{pdf_logistic, pdf_trimmed_logistic};
/// // [−∞, 0] holds half the mass: twice the untrimmed density.
/// let p = pdf_trimmed_logistic(1.0, f32::NEG_INFINITY, 0.0, -1.0);
/// assert!((p - 2.0 * pdf_logistic(1.0, -1.0)).abs() < 1e-6);
/// assert_eq!(pdf_trimmed_logistic(1.0, -1.0, 1.0, 2.0), 0.0);
/// ```
#[inline]
pub fn pdf_trimmed_logistic(scale: f32, a: f32, b: f32, x: f32) -> f32 {
    let trimmed = Trimmed::new(scale, a, b);
    let x = trimmed.mirror_if_needed(x);
    if !(trimmed.lo..=trimmed.hi).contains(&x) {
        return 0.0;
    }
    trimmed.pdf(x)
}

/// The inverse of [`sample_trimmed_logistic`]: `(P(x) − P(a)) / (P(b) − P(a))` for `x`
/// clamped into `[a, b]` (NaN → `a`), in `[0, ONE_MINUS_EPSILON]`.
///
/// ```
/// use vzorek::warp::invert_trimmed_logistic;
/// assert!((invert_trimmed_logistic(1.0, -2.0, 2.0, 0.0) - 0.5).abs() < 1e-6);
/// assert_eq!(invert_trimmed_logistic(1.0, -2.0, 2.0, -5.0), 0.0);
/// ```
#[inline]
pub fn invert_trimmed_logistic(scale: f32, a: f32, b: f32, x: f32) -> f32 {
    let trimmed = Trimmed::new(scale, a, b);
    let x = if x.is_nan() { interval(a, b).0 } else { x };
    let x = limit(trimmed.mirror_if_needed(x), trimmed.lo, trimmed.hi);
    let c = trimmed.cdf(x);
    clamp_unit(if trimmed.mirrored { 1.0 - c } else { c })
}

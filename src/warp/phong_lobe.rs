//! The Phong lobe `cosⁿ α` around `+z`, normalized over the hemisphere.
//!
//! Density per unit solid angle `p(ω) = (n+1)/(2π) · cosⁿ α`, where `α` is the angle between
//! `ω` and the lobe axis `+z`. The marginal CDF of `cos α` is `1 − cosⁿ⁺¹ α`, so
//! `cos α = u₁^{1/(n+1)}` (as in Křivánek's notes) and `φ = 2πu₂`. With `n = 1` this is the
//! cosine-weighted hemisphere's polar map; with `n = 0`, a uniform hemisphere.
//!
//! Large exponents: `cos α` and `sin² α = 1 − u₁^{2/(n+1)}` are computed as
//! `exp(ln u₁ / (n+1))` and `−expm1(2 ln u₁ / (n+1))`, so neither cancels to 0 and nothing
//! overflows for `n` up to [`PHONG_EXPONENT_MAX`]. To bring a lobe around an arbitrary axis
//! (the mirror direction of a BRDF), use [`crate::frame::Frame::from_normal`].

use core::f32::consts::TAU;

use glam::{Vec2, Vec3};

use super::{SMALLEST_UNIT_STEP, spherical_direction, turn_fraction};
use crate::fixed::{clamp_unit, clamp_unit_vec2};
use crate::frame::unit_direction;

/// The largest exponent the lobe functions use, `10⁷`: larger ones (and `+∞`) are clamped to
/// it; negative exponents and NaN are treated as 0.
pub const PHONG_EXPONENT_MAX: f32 = 1.0e7;

/// The exponent actually used: NaN and negatives → 0, above [`PHONG_EXPONENT_MAX`] → the max.
#[inline]
fn sanitized_exponent(exponent: f32) -> f32 {
    if exponent > 0.0 {
        exponent.min(PHONG_EXPONENT_MAX)
    } else {
        0.0
    }
}

/// A direction from the Phong lobe of exponent `n` around `+z`:
/// `cos α = u₁^{1/(n+1)}`, `sin α = √(1 − u₁^{2/(n+1)})`, `φ = 2πu₂`.
///
/// `u₁` below `2⁻²⁴` (that is 0 and subnormals) is raised to `2⁻²⁴`, so `cos α > 0` and
/// `cosⁿ α ≥ 2⁻²⁴`: the returned direction is in the upper hemisphere with a positive pdf,
/// for every exponent.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_phong_lobe, pdf_phong_lobe, sample_phong_lobe};
/// let u = Vec2::new(0.5, 0.25);
/// let w = sample_phong_lobe(u, 20.0);
/// assert!((w.z - 0.5f32.powf(1.0 / 21.0)).abs() < 1e-6);
/// assert!((pdf_phong_lobe(w, 20.0) - 21.0 / core::f32::consts::TAU * w.z.powf(20.0)).abs() < 1e-5);
/// assert!((invert_phong_lobe(w, 20.0) - u).length() < 1e-5);
/// // Exponents up to 10⁶ and beyond stay finite.
/// let sharp = sample_phong_lobe(Vec2::new(0.0, 0.0), 1.0e6);
/// assert!(sharp.is_finite() && pdf_phong_lobe(sharp, 1.0e6) > 0.0);
/// ```
#[inline]
pub fn sample_phong_lobe(u: Vec2, exponent: f32) -> Vec3 {
    let u = clamp_unit_vec2(u);
    let inv_n_plus_1 = 1.0 / (sanitized_exponent(exponent) + 1.0);
    let log_u1 = libm::logf(u.x.max(SMALLEST_UNIT_STEP));
    let cos_alpha = libm::expf(log_u1 * inv_n_plus_1);
    let sin2_alpha = (-libm::expm1f(2.0 * log_u1 * inv_n_plus_1)).max(0.0);
    spherical_direction(libm::sqrtf(sin2_alpha), cos_alpha, u.y)
}

/// The density of [`sample_phong_lobe`] per unit solid angle: `(n+1)/(2π) · cosⁿ α` with
/// `cos α = w.z`, for `w.z > 0`; 0 otherwise (and for NaN). `w` must be a unit vector.
///
/// `cosⁿ α` is evaluated as `exp(n/2 · ln(1 − sin² α))` with `sin² α = x² + y²` near the axis,
/// so sharp lobes (`n` up to 10⁶ and more) keep full precision.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_phong_lobe;
/// let tau = core::f32::consts::TAU;
/// assert!((pdf_phong_lobe(Vec3::Z, 10.0) - 11.0 / tau).abs() < 1e-6); // the peak, (n+1)/2π
/// let w = Vec3::new(0.6, 0.0, 0.8);
/// assert!((pdf_phong_lobe(w, 10.0) - 11.0 / tau * 0.8f32.powi(10)).abs() < 1e-6);
/// assert_eq!(pdf_phong_lobe(-Vec3::Z, 10.0), 0.0);
/// ```
#[inline]
pub fn pdf_phong_lobe(w: Vec3, exponent: f32) -> f32 {
    // Written so that NaN takes the zero branch.
    if w.z > 0.0 {
        let n = sanitized_exponent(exponent);
        (n + 1.0) * (1.0 / TAU) * libm::expf(0.5 * n * log_cos2_alpha(w))
    } else {
        0.0
    }
}

/// The inverse of [`sample_phong_lobe`]: `u₁ = cosⁿ⁺¹ α`, `u₂ = φ/2π`.
///
/// `cosⁿ⁺¹ α = exp((n+1)/2 · ln(1 − sin² α))`, with `ln(1 − sin² α)` taken as
/// `log1p(−(x² + y²))` near the axis so that sharp lobes invert accurately. `w` is normalized
/// first; zero or non-finite `w` gives `(0, 0)`; directions on or below the horizon give
/// `u₁ = 0`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_phong_lobe;
/// // cos α = 0.8 at φ = 0 with n = 1: u₁ = 0.8² = 0.64.
/// let u = invert_phong_lobe(Vec3::new(0.6, 0.0, 0.8), 1.0);
/// assert!((u - Vec2::new(0.64, 0.0)).length() < 1e-6);
/// assert_eq!(invert_phong_lobe(Vec3::X, 1.0).x, 0.0); // the horizon
/// ```
#[inline]
pub fn invert_phong_lobe(w: Vec3, exponent: f32) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    let u2 = turn_fraction(w.y, w.x);
    if w.z <= 0.0 {
        return Vec2::new(0.0, u2);
    }
    let half_n_plus_1 = 0.5 * (sanitized_exponent(exponent) + 1.0);
    Vec2::new(
        clamp_unit(libm::expf(half_n_plus_1 * log_cos2_alpha(w))),
        u2,
    )
}

/// `ln cos² α` of a unit vector with `w.z > 0`: `log1p(−(x² + y²))` near the axis, where
/// `w.z` has lost the digits a sharp lobe needs (`cosⁿ α` for `n = 10⁶` changes by 6 % per
/// unit in the last place of `w.z` near 1), `2 ln w.z` elsewhere; never above 0.
#[inline]
fn log_cos2_alpha(w: Vec3) -> f32 {
    let sin2_alpha = w.x * w.x + w.y * w.y;
    let log_cos2 = if sin2_alpha < 0.5 {
        libm::log1pf(-sin2_alpha)
    } else {
        2.0 * libm::logf(w.z)
    };
    log_cos2.min(0.0)
}

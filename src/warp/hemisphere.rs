//! The upper hemisphere (`z > 0`): uniform and cosine-weighted directions.
//!
//! Two cosine-weighted maps are provided; both have the density [`pdf_cosine_hemisphere`]
//! `= cos θ / π` per unit solid angle, and both are Malley's method (a uniform disk point
//! lifted onto the hemisphere, `z = √(1 − x² − y²)`), differing in the disk map underneath:
//!
//! * [`sample_cosine_hemisphere`], **the default**, lifts the concentric disk
//!   ([`super::sample_uniform_disk_concentric`]). Its low distortion carries over: strata of
//!   a stratified or quasi-Monte Carlo pattern stay compact and neighbouring, so the
//!   pattern's low discrepancy survives the warp. It is also the map pbrt-v4 and Mitsuba 3
//!   use.
//! * [`sample_cosine_hemisphere_polar`] is the formula of Křivánek's notes, `φ = 2πu₂`,
//!   `cos θ = √u₁`, `sin θ = √(1 − u₁)`. It is the polar disk lifted (with `r = √(1 − u₁)`),
//!   so a row of strata becomes a thin ring and a column a thin wedge that all meet at
//!   the pole; for independent random `u` the two are equally good.
//!
//! **Float resolution at the ends.** An `f32` `u` is spaced 2⁻²⁴ apart near 1, so the
//! concentric lift, which reaches the horizon along the square's edges (`|2u − 1| → 1`),
//! resolves grazing directions coarsely: `z = √((1 − r)(1 + r))` moves in steps of about
//! `2⁻²³ / z` there (≈ 6·10⁻⁶ at `z = 0.02`), and its smallest `z` is `2^-10.5`. The polar
//! map has the fine end at the horizon (`cos θ = √u₁`, `u₁ → 0`) and the coarse one at the
//! pole. Neither matters for a pdf-weighted estimate (the cosine weight vanishes at the
//! horizon), but a caller that needs grazing directions precisely should use the polar map.

use core::f32::consts::FRAC_1_PI;

use glam::{Vec2, Vec3};

use super::disk::{concentric_radius_direction, invert_uniform_disk_concentric};
use super::{SMALLEST_UNIT_STEP, TWO_PI, one_minus_z, spherical_direction, turn_fraction};
use crate::fixed::{clamp_unit, clamp_unit_vec2};
use crate::frame::unit_direction;

/// `1/(2π)`.
const INV_TWO_PI: f32 = 1.0 / TWO_PI;

/// A uniform direction on the upper hemisphere: `cos θ = 1 − u₁`, `φ = 2πu₂`.
///
/// `sin θ = √(u₁(2 − u₁))` (that is `√((1 − cos θ)(1 + cos θ))`, exact near the pole).
/// Since `u₁ ≤ ONE_MINUS_EPSILON`, `cos θ ≥ 2⁻²⁴`: the tangent plane is never returned.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_uniform_hemisphere, pdf_uniform_hemisphere, sample_uniform_hemisphere};
/// let u = Vec2::new(0.3, 0.8);
/// let w = sample_uniform_hemisphere(u);
/// assert!((w.z - 0.7).abs() < 1e-6 && (w.length() - 1.0).abs() < 1e-6);
/// assert_eq!(pdf_uniform_hemisphere(w), 1.0 / (2.0 * core::f32::consts::PI));
/// assert!((invert_uniform_hemisphere(w) - u).length() < 1e-6);
/// ```
#[inline]
pub fn sample_uniform_hemisphere(u: Vec2) -> Vec3 {
    let u = clamp_unit_vec2(u);
    let cos_theta = 1.0 - u.x;
    let sin_theta = libm::sqrtf(u.x * (2.0 - u.x));
    spherical_direction(sin_theta, cos_theta, u.y)
}

/// The density of [`sample_uniform_hemisphere`] per unit solid angle: `1/(2π)` for `w.z > 0`,
/// 0 otherwise (and for NaN).
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_uniform_hemisphere;
/// assert_eq!(pdf_uniform_hemisphere(Vec3::new(0.6, 0.0, 0.8)), 0.5 / core::f32::consts::PI);
/// assert_eq!(pdf_uniform_hemisphere(Vec3::new(0.6, 0.0, -0.8)), 0.0); // below the horizon
/// assert_eq!(pdf_uniform_hemisphere(Vec3::NAN), 0.0);
/// ```
#[inline]
pub fn pdf_uniform_hemisphere(w: Vec3) -> f32 {
    if w.z > 0.0 { INV_TWO_PI } else { 0.0 }
}

/// The inverse of [`sample_uniform_hemisphere`]: `u₁ = 1 − cos θ`, `u₂ = φ/2π`.
///
/// `w` is normalized first; zero or non-finite `w` gives `(0, 0)`. Directions below the
/// horizon give `u₁` clamped to `ONE_MINUS_EPSILON`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_uniform_hemisphere;
/// // The pole is u₁ = 0; any length is accepted.
/// assert_eq!(invert_uniform_hemisphere(Vec3::new(0.0, 0.0, 5.0)), Vec2::ZERO);
/// // cos θ = 0.5 at φ = π/2: u = (0.5, 0.25).
/// let w = Vec3::new(0.0, 0.75f32.sqrt(), 0.5);
/// assert!((invert_uniform_hemisphere(w) - Vec2::new(0.5, 0.25)).length() < 1e-6);
/// assert_eq!(invert_uniform_hemisphere(Vec3::ZERO), Vec2::ZERO);
/// ```
#[inline]
pub fn invert_uniform_hemisphere(w: Vec3) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    Vec2::new(clamp_unit(one_minus_z(w)), turn_fraction(w.y, w.x))
}

/// A cosine-weighted direction on the upper hemisphere, by lifting the concentric disk
/// (Malley's method): `(x, y)` = [`super::sample_uniform_disk_concentric`]`(u)`,
/// `z = √(1 − r²)` with `r = |(x, y)|`.
///
/// **This is the default cosine-weighted map** (see the [module docs](self)): the concentric
/// disk keeps strata compact, which matters for stratified and QMC input.
/// `z` is computed as `√((1 − r)(1 + r))` from the concentric map's radius, which is at most
/// `1 − 2⁻²¹`, so `z ≥ 2^-10.5 ≈ 7·10⁻⁴` and the pdf of the returned direction is never 0.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_cosine_hemisphere, pdf_cosine_hemisphere, sample_cosine_hemisphere};
/// assert_eq!(sample_cosine_hemisphere(Vec2::splat(0.5)), Vec3::Z);
/// let w = sample_cosine_hemisphere(Vec2::new(0.2, 0.9));
/// assert!(w.z > 0.0 && (w.length() - 1.0).abs() < 1e-6);
/// assert!((pdf_cosine_hemisphere(w) - w.z / core::f32::consts::PI).abs() < 1e-7);
/// assert!((invert_cosine_hemisphere(w) - Vec2::new(0.2, 0.9)).length() < 1e-5);
/// ```
#[inline]
pub fn sample_cosine_hemisphere(u: Vec2) -> Vec3 {
    let (r, direction) = concentric_radius_direction(u);
    let radius = r.abs();
    let z = libm::sqrtf((1.0 - radius) * (1.0 + radius));
    Vec3::new(r * direction.x, r * direction.y, z)
}

/// The density of both cosine-weighted maps per unit solid angle: `cos θ / π = w.z / π` for
/// `w.z > 0`, 0 otherwise (and for NaN). `w` must be a unit vector.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_cosine_hemisphere;
/// assert_eq!(pdf_cosine_hemisphere(Vec3::Z), 1.0 / core::f32::consts::PI);
/// assert!((pdf_cosine_hemisphere(Vec3::new(0.8, 0.0, 0.6)) - 0.6 / core::f32::consts::PI).abs() < 1e-7);
/// assert_eq!(pdf_cosine_hemisphere(Vec3::new(1.0, 0.0, 0.0)), 0.0); // the horizon
/// ```
#[inline]
pub fn pdf_cosine_hemisphere(w: Vec3) -> f32 {
    if w.z > 0.0 {
        w.z.min(1.0) * FRAC_1_PI
    } else {
        0.0
    }
}

/// The inverse of [`sample_cosine_hemisphere`]: project `w` onto the disk, `(x, y)`, and
/// invert the concentric map.
///
/// `w` is normalized first; zero or non-finite `w` gives `(0, 0)`. A direction below the
/// horizon maps to the same `u` as its mirror image above it.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_cosine_hemisphere, sample_cosine_hemisphere};
/// assert_eq!(invert_cosine_hemisphere(Vec3::Z), Vec2::splat(0.5)); // the square's centre
/// let u = Vec2::new(0.7, 0.1);
/// assert!((invert_cosine_hemisphere(sample_cosine_hemisphere(u)) - u).length() < 1e-5);
/// assert_eq!(invert_cosine_hemisphere(Vec3::splat(f32::NAN)), Vec2::ZERO);
/// ```
#[inline]
pub fn invert_cosine_hemisphere(w: Vec3) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    invert_uniform_disk_concentric(Vec2::new(w.x, w.y))
}

/// A cosine-weighted direction by the formula of Křivánek's notes: `φ = 2πu₂`, `cos θ = √u₁`,
/// `sin θ = √(1 − u₁)`; density [`pdf_cosine_hemisphere`].
///
/// Derivation: the marginal density of `θ` is `2 cos θ sin θ`, whose CDF is `sin² θ`, or
/// equally `1 − cos² θ`; inverting `1 − cos² θ = 1 − u₁` gives `cos θ = √u₁`.
/// `u₁` below `2⁻²⁴` (the spacing of [`crate::fixed::to_f32`]'s outputs; that is `u₁ = 0`
/// and subnormals) is raised to `2⁻²⁴`, so `cos θ ≥ 2⁻¹²` and a returned direction never has
/// a zero pdf. Not the default; see the [module docs](self) for why.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_cosine_hemisphere_polar, sample_cosine_hemisphere_polar};
/// let w = sample_cosine_hemisphere_polar(Vec2::new(0.25, 0.0));
/// assert!((w.z - 0.5).abs() < 1e-6 && w.y.abs() < 1e-6);
/// assert!((invert_cosine_hemisphere_polar(w) - Vec2::new(0.25, 0.0)).length() < 1e-6);
/// ```
#[inline]
pub fn sample_cosine_hemisphere_polar(u: Vec2) -> Vec3 {
    let u = clamp_unit_vec2(u);
    let u1 = u.x.max(SMALLEST_UNIT_STEP);
    spherical_direction(libm::sqrtf(1.0 - u1), libm::sqrtf(u1), u.y)
}

/// The inverse of [`sample_cosine_hemisphere_polar`]: `u₁ = cos² θ`, `u₂ = φ/2π`.
///
/// `w` is normalized first; zero or non-finite `w` gives `(0, 0)`; directions below the
/// horizon give `u₁ = 0`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_cosine_hemisphere_polar;
/// // cos θ = 0.6 at φ = π: u = (0.36, 0.5).
/// let u = invert_cosine_hemisphere_polar(Vec3::new(-0.8, 0.0, 0.6));
/// assert!((u - Vec2::new(0.36, 0.5)).length() < 1e-6);
/// assert_eq!(invert_cosine_hemisphere_polar(Vec3::new(1.0, 0.0, -1.0)).x, 0.0);
/// ```
#[inline]
pub fn invert_cosine_hemisphere_polar(w: Vec3) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    let z = w.z.max(0.0);
    Vec2::new(clamp_unit(z * z), turn_fraction(w.y, w.x))
}

//! Uniform directions inside a cone around `+z` (a spherical cap), given `cos θ_max`.
//!
//! The cap `cos θ ≥ cos θ_max` has solid angle `2π(1 − cos θ_max)`; by the hat-box theorem
//! a uniform `cos θ` in `[cos θ_max, 1]` gives a uniform direction in it.
//! Used for sampling a spherical light source or a sun disk from a point.

use core::f32::consts::TAU;

use glam::{Vec2, Vec3};

use super::{spherical_direction, turn_fraction, unit_or_none};
use crate::fixed::{clamp_unit, clamp_unit_vec2};

/// `cos θ_max` as used, and `1 − cos θ_max`: NaN → −1 (the whole sphere), clamped into
/// `[−1, ONE_MINUS_EPSILON]` so that the cap's solid angle is never 0.
#[inline]
fn cap(cos_theta_max: f32) -> (f32, f32) {
    let c = if cos_theta_max > -1.0 {
        cos_theta_max.min(crate::ONE_MINUS_EPSILON)
    } else {
        -1.0
    };
    (c, 1.0 - c)
}

/// A uniform direction in the cone `cos θ ≥ cos θ_max` around `+z`:
/// `cos θ = 1 − u₁(1 − cos θ_max)`, `φ = 2πu₂`.
///
/// `sin θ = √(t(2 − t))` with `t = u₁(1 − cos θ_max)`, exact near the axis. `cos θ_max` is
/// clamped into `[−1, ONE_MINUS_EPSILON]` (NaN → −1), so `cos θ_max = −1` is the whole sphere
/// and `0` the hemisphere.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_uniform_cone, pdf_uniform_cone, sample_uniform_cone};
/// let cos_max = 0.9;
/// let w = sample_uniform_cone(Vec2::new(0.5, 0.1), cos_max);
/// assert!((w.z - 0.95).abs() < 1e-6 && (w.length() - 1.0).abs() < 1e-6);
/// assert!((pdf_uniform_cone(w, cos_max) - 1.0 / (core::f32::consts::TAU * 0.1)).abs() < 1e-3);
/// assert!((invert_uniform_cone(w, cos_max) - Vec2::new(0.5, 0.1)).length() < 1e-5);
/// ```
#[inline]
pub fn sample_uniform_cone(u: Vec2, cos_theta_max: f32) -> Vec3 {
    let u = clamp_unit_vec2(u);
    let (c, height) = cap(cos_theta_max);
    let t = u.x * height;
    let cos_theta = (1.0 - t).max(c);
    let sin_theta = libm::sqrtf((t * (2.0 - t)).max(0.0));
    spherical_direction(sin_theta, cos_theta, u.y)
}

/// The density of [`sample_uniform_cone`] per unit solid angle: `1/(2π(1 − cos θ_max))` for
/// `w.z ≥ cos θ_max`, 0 otherwise (and for NaN). `w` must be a unit vector.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_uniform_cone;
/// // The cap cos θ ≥ 0.5 has solid angle 2π · 0.5 = π.
/// assert!((pdf_uniform_cone(Vec3::Z, 0.5) - 1.0 / core::f32::consts::PI).abs() < 1e-7);
/// assert_eq!(pdf_uniform_cone(Vec3::X, 0.5), 0.0); // outside the cap
/// // cos θ_max = −1 is the whole sphere.
/// assert!((pdf_uniform_cone(-Vec3::Z, -1.0) - 0.25 / core::f32::consts::PI).abs() < 1e-7);
/// ```
#[inline]
pub fn pdf_uniform_cone(w: Vec3, cos_theta_max: f32) -> f32 {
    let (c, height) = cap(cos_theta_max);
    if w.z >= c { 1.0 / (TAU * height) } else { 0.0 }
}

/// The inverse of [`sample_uniform_cone`]: `u₁ = (1 − cos θ)/(1 − cos θ_max)`, `u₂ = φ/2π`.
///
/// `w` is normalized first; zero or non-finite `w` gives `(0, 0)`; directions outside the
/// cone give `u₁` clamped to `ONE_MINUS_EPSILON`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_uniform_cone;
/// assert_eq!(invert_uniform_cone(Vec3::Z, 0.9), Vec2::ZERO); // the axis
/// // cos θ = 0.95 in the cap cos θ ≥ 0.9 at φ = π: u = ((1 − 0.95)/0.1, 0.5).
/// let w = Vec3::new(-(1.0f32 - 0.95 * 0.95).sqrt(), 0.0, 0.95);
/// assert!((invert_uniform_cone(w, 0.9) - Vec2::new(0.5, 0.5)).length() < 1e-5);
/// assert_eq!(invert_uniform_cone(-Vec3::Z, 0.9).x, vzorek::ONE_MINUS_EPSILON); // outside
/// ```
#[inline]
pub fn invert_uniform_cone(w: Vec3, cos_theta_max: f32) -> Vec2 {
    let Some(w) = unit_or_none(w) else {
        return Vec2::ZERO;
    };
    let (_, height) = cap(cos_theta_max);
    Vec2::new(
        clamp_unit(super::one_minus_z(w) / height),
        turn_fraction(w.y, w.x),
    )
}

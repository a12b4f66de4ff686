//! The unit sphere: uniform directions.

use core::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::{one_minus_z, spherical_direction, turn_fraction};
use crate::fixed::{clamp_unit, clamp_unit_vec2};
use crate::frame::unit_direction;

/// A uniform direction on the unit sphere: `cos θ = 1 − 2u₁`, `φ = 2πu₂`.
///
/// Archimedes' hat-box theorem: the area of a spherical zone is proportional to its height,
/// so a uniform `z` gives a uniform direction. `sin θ = 2√(u₁(1 − u₁))`, exact near both
/// poles.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_uniform_sphere, pdf_uniform_sphere, sample_uniform_sphere};
/// let w = sample_uniform_sphere(Vec2::new(0.75, 0.5));
/// assert!((w.z + 0.5).abs() < 1e-6 && (w.length() - 1.0).abs() < 1e-6);
/// assert_eq!(pdf_uniform_sphere(w), 0.25 / core::f32::consts::PI);
/// assert!((invert_uniform_sphere(w) - Vec2::new(0.75, 0.5)).length() < 1e-6);
/// ```
#[inline]
pub fn sample_uniform_sphere(u: Vec2) -> Vec3 {
    let u = clamp_unit_vec2(u);
    let cos_theta = 1.0 - 2.0 * u.x;
    let sin_theta = 2.0 * libm::sqrtf(u.x * (1.0 - u.x));
    spherical_direction(sin_theta, cos_theta, u.y)
}

/// The density of [`sample_uniform_sphere`] per unit solid angle: `1/(4π)` for every
/// direction (0 for a `w` with a NaN component).
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_uniform_sphere;
/// let expected = 0.25 / core::f32::consts::PI;
/// assert_eq!(pdf_uniform_sphere(Vec3::Z), expected);
/// assert_eq!(pdf_uniform_sphere(-Vec3::Y), expected);
/// assert_eq!(pdf_uniform_sphere(Vec3::new(f32::NAN, 0.0, 1.0)), 0.0);
/// ```
#[inline]
pub fn pdf_uniform_sphere(w: Vec3) -> f32 {
    if w.is_nan() { 0.0 } else { 0.25 / PI }
}

/// The inverse of [`sample_uniform_sphere`]: `u₁ = (1 − cos θ)/2`, `u₂ = φ/2π`.
///
/// `w` is normalized first; zero or non-finite `w` gives `(0, 0)`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_uniform_sphere;
/// assert_eq!(invert_uniform_sphere(Vec3::Z), Vec2::ZERO); // north pole: u₁ = 0
/// // The equator at φ = π/2: u = (0.5, 0.25).
/// assert!((invert_uniform_sphere(Vec3::Y) - Vec2::new(0.5, 0.25)).length() < 1e-6);
/// assert!(invert_uniform_sphere(-Vec3::Z).x < 1.0); // south pole, clamped below 1
/// ```
#[inline]
pub fn invert_uniform_sphere(w: Vec3) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    Vec2::new(clamp_unit(0.5 * one_minus_z(w)), turn_fraction(w.y, w.x))
}

//! World-space forms of the warps a renderer calls with a normal or a lobe axis: the uniform
//! and cosine-weighted hemispheres around a normal `n`, and the Phong lobe around an axis.
//!
//! Each is the local primitive of [`super::hemisphere`] or [`super::phong_lobe`] (which
//! stay the trios of record: `+z` is the normal) moved by the [`Frame`] that
//! [`Frame::from_normal`] builds from `n`:
//!
//! ```text
//! sample_X_around(n, u) = F.to_world(sample_X(u)),
//! pdf_X_around(n, ω)    = pdf_X(F.to_local(ω)),
//! invert_X_around(n, ω) = invert_X(F.to_local(ω)),      F = Frame::from_normal(n).
//! ```
//!
//! A rotation preserves solid angle, so the densities are the local ones, per unit solid angle
//! in the world. `n` need not be unit length (it is normalised); a zero or non-finite `n`
//! gives the identity frame (`+z`), as [`Frame::from_normal`] documents. So an MIS user writes
//! `pdf_cosine_hemisphere_around(n, wi)` instead of `pdf_cosine_hemisphere(frame.to_local(wi))`.
//!
//! The sampled direction is bit for bit `Frame::from_normal(n).to_world(sample_X(u))`; the
//! pdfs agree with the local pdf of `Frame::from_normal(n).to_local(ω)` to rounding (the
//! hemisphere pdfs read only `ω · n`). Tested in `tests/warp_around.rs`.
//!
//! ```
//! use glam::{Vec2, Vec3};
//! use vzorek::warp::{pdf_cosine_hemisphere_around, sample_cosine_hemisphere_around};
//! let n = Vec3::new(0.0, 1.0, 0.0); // a y-up floor
//! let wi = sample_cosine_hemisphere_around(n, Vec2::new(0.3, 0.7));
//! assert!(wi.dot(n) > 0.0 && (wi.length() - 1.0).abs() < 1e-6);
//! let pdf = pdf_cosine_hemisphere_around(n, wi);
//! assert!((pdf - wi.dot(n) / core::f32::consts::PI).abs() < 1e-6);
//! ```

use glam::{Vec2, Vec3};

use super::{
    invert_cosine_hemisphere, invert_phong_lobe, invert_uniform_hemisphere, pdf_cosine_hemisphere,
    pdf_phong_lobe, pdf_uniform_hemisphere, sample_cosine_hemisphere, sample_phong_lobe,
    sample_uniform_hemisphere,
};
use crate::frame::{Frame, unit_direction};

/// The unit axis [`Frame::from_normal`] takes for `n`: `n / |n|`, `+z` for a degenerate `n`.
#[inline]
fn axis(n: Vec3) -> Vec3 {
    unit_direction(n).unwrap_or(Vec3::Z)
}

/// `ω · n̂` as a local direction `(0, 0, ω · n̂)`, all the hemisphere pdfs read.
#[inline]
fn cosine_only(n: Vec3, w: Vec3) -> Vec3 {
    Vec3::new(0.0, 0.0, w.dot(axis(n)))
}

/// A uniform direction on the hemisphere around `n`:
/// `Frame::from_normal(n).to_world(`[`sample_uniform_hemisphere`]`(u))`. Never on the
/// tangent plane (`ω · n̂ ≥ 2⁻²⁴`, to rounding).
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::sample_uniform_hemisphere_around;
/// let n = Vec3::new(1.0, 1.0, 0.0); // need not be unit
/// let w = sample_uniform_hemisphere_around(n, Vec2::new(0.3, 0.8));
/// assert!((w.dot(n.normalize()) - 0.7).abs() < 1e-6);
/// ```
#[inline]
pub fn sample_uniform_hemisphere_around(n: Vec3, u: Vec2) -> Vec3 {
    Frame::from_normal(n).to_world(sample_uniform_hemisphere(u))
}

/// The density of [`sample_uniform_hemisphere_around`] per unit solid angle: `1/(2π)` for
/// `ω · n > 0`, 0 otherwise (and for NaN).
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_uniform_hemisphere_around;
/// let n = -Vec3::Y;
/// assert_eq!(pdf_uniform_hemisphere_around(n, Vec3::new(0.6, -0.8, 0.0)), 0.5 / core::f32::consts::PI);
/// assert_eq!(pdf_uniform_hemisphere_around(n, Vec3::Y), 0.0);
/// ```
#[inline]
pub fn pdf_uniform_hemisphere_around(n: Vec3, w: Vec3) -> f32 {
    pdf_uniform_hemisphere(cosine_only(n, w))
}

/// The inverse of [`sample_uniform_hemisphere_around`]:
/// [`invert_uniform_hemisphere`]`(Frame::from_normal(n).to_local(ω))`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_uniform_hemisphere_around, sample_uniform_hemisphere_around};
/// let (n, u) = (Vec3::new(0.0, 0.6, 0.8), Vec2::new(0.4, 0.55));
/// let w = sample_uniform_hemisphere_around(n, u);
/// assert!((invert_uniform_hemisphere_around(n, w) - u).length() < 1e-5);
/// ```
#[inline]
pub fn invert_uniform_hemisphere_around(n: Vec3, w: Vec3) -> Vec2 {
    invert_uniform_hemisphere(Frame::from_normal(n).to_local(w))
}

/// A cosine-weighted direction around `n`:
/// `Frame::from_normal(n).to_world(`[`sample_cosine_hemisphere`]`(u))` (the concentric map).
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::sample_cosine_hemisphere_around;
/// let n = Vec3::new(0.0, 0.0, -2.0);
/// assert_eq!(sample_cosine_hemisphere_around(n, Vec2::splat(0.5)), -Vec3::Z);
/// ```
#[inline]
pub fn sample_cosine_hemisphere_around(n: Vec3, u: Vec2) -> Vec3 {
    Frame::from_normal(n).to_world(sample_cosine_hemisphere(u))
}

/// The density of [`sample_cosine_hemisphere_around`] per unit solid angle:
/// `max(0, ω · n̂) / π`. `ω` must be a unit vector (the cosine is read as it is).
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_cosine_hemisphere_around;
/// let n = Vec3::Y;
/// let w = Vec3::new(0.8, 0.6, 0.0);
/// assert!((pdf_cosine_hemisphere_around(n, w) - 0.6 / core::f32::consts::PI).abs() < 1e-7);
/// assert_eq!(pdf_cosine_hemisphere_around(n, -w), 0.0);
/// ```
#[inline]
pub fn pdf_cosine_hemisphere_around(n: Vec3, w: Vec3) -> f32 {
    pdf_cosine_hemisphere(cosine_only(n, w))
}

/// The inverse of [`sample_cosine_hemisphere_around`]:
/// [`invert_cosine_hemisphere`]`(Frame::from_normal(n).to_local(ω))`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_cosine_hemisphere_around, sample_cosine_hemisphere_around};
/// let (n, u) = (Vec3::new(-0.36, 0.48, 0.8), Vec2::new(0.7, 0.1));
/// let w = sample_cosine_hemisphere_around(n, u);
/// assert!((invert_cosine_hemisphere_around(n, w) - u).length() < 1e-5);
/// ```
#[inline]
pub fn invert_cosine_hemisphere_around(n: Vec3, w: Vec3) -> Vec2 {
    invert_cosine_hemisphere(Frame::from_normal(n).to_local(w))
}

/// A direction from the Phong lobe `cosⁿ α` of exponent `exponent` around `axis` (for a BRDF,
/// the mirror direction of `ω_o`): `Frame::from_normal(axis).to_world(`[`sample_phong_lobe`]`(u,
/// exponent))`. The exponent is clamped as [`sample_phong_lobe`] documents.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::sample_phong_lobe_around;
/// let axis = Vec3::new(-0.6, 0.0, 0.8);
/// let w = sample_phong_lobe_around(axis, Vec2::new(0.5, 0.25), 1000.0);
/// assert!(w.dot(axis) > 0.99);
/// ```
#[inline]
pub fn sample_phong_lobe_around(axis: Vec3, u: Vec2, exponent: f32) -> Vec3 {
    Frame::from_normal(axis).to_world(sample_phong_lobe(u, exponent))
}

/// The density of [`sample_phong_lobe_around`] per unit solid angle,
/// `(n+1)/(2π) cosⁿ α` with `cos α = ω · axiŝ` (0 for `cos α ≤ 0`): [`pdf_phong_lobe`] of
/// `Frame::from_normal(axis).to_local(ω)`, whose tangential part keeps the precision near the
/// axis that a large exponent needs. `ω` must be a unit vector.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{pdf_phong_lobe_around, sample_phong_lobe_around};
/// let axis = Vec3::X;
/// let exact = 21.0 / core::f32::consts::TAU; // at the axis: (n+1)/(2π)
/// assert!((pdf_phong_lobe_around(axis, axis, 20.0) - exact).abs() < 1e-5);
/// assert_eq!(pdf_phong_lobe_around(axis, -axis, 20.0), 0.0);
/// ```
#[inline]
pub fn pdf_phong_lobe_around(axis: Vec3, w: Vec3, exponent: f32) -> f32 {
    pdf_phong_lobe(Frame::from_normal(axis).to_local(w), exponent)
}

/// The inverse of [`sample_phong_lobe_around`]:
/// [`invert_phong_lobe`]`(Frame::from_normal(axis).to_local(ω), exponent)`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_phong_lobe_around, sample_phong_lobe_around};
/// let (axis, u) = (Vec3::new(0.0, 0.6, 0.8), Vec2::new(0.3, 0.6));
/// let w = sample_phong_lobe_around(axis, u, 30.0);
/// assert!((invert_phong_lobe_around(axis, w, 30.0) - u).length() < 1e-4);
/// ```
#[inline]
pub fn invert_phong_lobe_around(axis: Vec3, w: Vec3, exponent: f32) -> Vec2 {
    invert_phong_lobe(Frame::from_normal(axis).to_local(w), exponent)
}

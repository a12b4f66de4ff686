//! Uniform points of a triangle, as barycentric coordinates.
//!
//! The map is Heitz's low-distortion one (*A Low-Distortion Map Between Triangle and
//! Square*, 2019): the square is cut along its diagonal and each half is sheared onto half
//! of the triangle. It needs no square root, is exactly invertible, and keeps strata more
//! compact than the classic `b₀ = 1 − √u₁, b₁ = u₂√u₁` (Dutré's *Global Illumination
//! Compendium*, eq. 18).
//!
//! Barycentrics `b = (b₀, b₁, b₂)` weight the vertices: the point is `b₀ p₀ + b₁ p₁ + b₂ p₂`.
//! The density is stated over the reference triangle `{(b₀, b₁): b₀, b₁ ≥ 0, b₀ + b₁ ≤ 1}`
//! (area ½), so it is 2; for a triangle of area `A` the density per unit area is `1/A`.

use glam::{Vec2, Vec3};

use crate::fixed::{clamp_unit, clamp_unit_vec2};

/// How far `b₀ + b₁ + b₂` may be from 1 for [`pdf_uniform_triangle`] to count `b` as a
/// barycentric point of the triangle.
const BARYCENTRIC_SUM_TOLERANCE: f32 = 1.0e-5;

/// Uniform barycentrics by Heitz's map: if `u₁ < u₂`, `b₀ = u₁/2`, `b₁ = u₂ − b₀`,
/// `b₂ = 1 − u₂`; otherwise `b₁ = u₂/2`, `b₀ = u₁ − b₁`, `b₂ = 1 − u₁`.
///
/// All three are ≥ 0 and sum to 1 (up to rounding); `b₂ ≥ 2⁻²⁴`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_uniform_triangle, pdf_uniform_triangle, sample_uniform_triangle};
/// let b = sample_uniform_triangle(Vec2::new(0.2, 0.6));
/// assert!((b - Vec3::new(0.1, 0.5, 0.4)).length() < 1e-6);
/// assert_eq!(pdf_uniform_triangle(b), 2.0);
/// assert!((invert_uniform_triangle(b) - Vec2::new(0.2, 0.6)).length() < 1e-6);
/// ```
#[inline]
pub fn sample_uniform_triangle(u: Vec2) -> Vec3 {
    let u = clamp_unit_vec2(u);
    if u.x < u.y {
        let b0 = 0.5 * u.x;
        Vec3::new(b0, u.y - b0, 1.0 - u.y)
    } else {
        let b1 = 0.5 * u.y;
        Vec3::new(u.x - b1, b1, 1.0 - u.x)
    }
}

/// The density of [`sample_uniform_triangle`] over the reference triangle (area ½): 2 when
/// every `bᵢ ≥ 0` and `|b₀ + b₁ + b₂ − 1| ≤ 10⁻⁵`, 0 otherwise (and for NaN).
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_uniform_triangle;
/// assert_eq!(pdf_uniform_triangle(Vec3::new(0.2, 0.3, 0.5)), 2.0);
/// assert_eq!(pdf_uniform_triangle(Vec3::new(-0.1, 0.6, 0.5)), 0.0); // outside
/// assert_eq!(pdf_uniform_triangle(Vec3::new(0.2, 0.3, 0.6)), 0.0); // not barycentric
/// ```
#[inline]
pub fn pdf_uniform_triangle(b: Vec3) -> f32 {
    let inside = b.x >= 0.0 && b.y >= 0.0 && b.z >= 0.0;
    if inside && (b.x + b.y + b.z - 1.0).abs() <= BARYCENTRIC_SUM_TOLERANCE {
        2.0
    } else {
        0.0
    }
}

/// The inverse of [`sample_uniform_triangle`]: if `b₀ < b₁`, `u = (2b₀, b₀ + b₁)`; otherwise
/// `u = (b₀ + b₁, 2b₁)`.
///
/// Only `b₀` and `b₁` are read; negative ones count as 0 and non-finite ones give `(0, 0)`;
/// the result is clamped into the unit square.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_uniform_triangle;
/// // b₀ ≥ b₁: u = (b₀ + b₁, 2b₁).
/// assert!((invert_uniform_triangle(Vec3::new(0.5, 0.25, 0.25)) - Vec2::new(0.75, 0.5)).length() < 1e-6);
/// assert_eq!(invert_uniform_triangle(Vec3::new(f32::NAN, 0.0, 1.0)), Vec2::ZERO);
/// ```
#[inline]
pub fn invert_uniform_triangle(b: Vec3) -> Vec2 {
    if !(b.x.is_finite() && b.y.is_finite()) {
        return Vec2::ZERO;
    }
    let (b0, b1) = (b.x.max(0.0), b.y.max(0.0));
    let u = if b0 < b1 {
        Vec2::new(2.0 * b0, b0 + b1)
    } else {
        Vec2::new(b0 + b1, 2.0 * b1)
    };
    Vec2::new(clamp_unit(u.x), clamp_unit(u.y))
}

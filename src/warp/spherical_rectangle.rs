//! Uniform directions inside a spherical rectangle: the map of Ureña, Fajardo & King, *An
//! Area-Preserving Parametrization for Spherical Rectangles* (EGSR 2013), and its inverse.
//!
//! The rectangle `{corner + s·ex + t·ey : s, t ∈ [0, 1]}` (relative to the shading point,
//! `ex ⟂ ey`) is put in its own frame: `x̂ = ex/|ex|`, `ŷ = ey/|ey|`, `ẑ = ±x̂ × ŷ` chosen so
//! that the rectangle lies at `z = z₀ < 0`, spanning `[x₀, x₁] × [y₀, y₁]`. The edge planes
//! through the origin have normals `n₀ ∝ (0, z₀, −y₀)`, `n₁ ∝ (−z₀, 0, x₁)`,
//! `n₂ ∝ (0, −z₀, y₁)`, `n₃ ∝ (z₀, 0, −x₀)` (in closed form, so without cancellation), and
//! the corner angles are `g₀ = atan2(|z₀|·|v₁₀|, y₀x₁)`, `g₁ = atan2(|z₀|·|v₁₁|, −x₁y₁)`,
//! `g₂ = atan2(|z₀|·|v₀₁|, x₀y₁)`, `g₃ = atan2(|z₀|·|v₀₀|, −x₀y₀)`. The solid angle
//! `Ω = Σ gᵢ − 2π` is summed as `Σ (gᵢ − π/2)`, which keeps its absolute precision
//! (≈ 10⁻⁷ sr), in two pairs `(e₀ + e₁) + (e₂ + e₃)`, each pair one `atan2` of the product of
//! the two corners' direction vectors (arguments add; see `corner_excess_pair`). Against an
//! `f64` reference (two van Oosterom–Strackee triangles) over 2·10⁵ random rectangles the
//! relative error of `1/pdf` is at most 1.5·10⁻⁴ (2.3·10⁻⁴ with four separate `atan2`).
//!
//! Sampling: `u₁` picks the sub-rectangle `[x₀, x_u] × [y₀, y₁]` of solid angle `u₁ Ω`
//! through the angle `a_u = u₁ Ω − g₂ − g₃`, `f_u = (cos a_u · b₀ − b₁)/sin a_u` (`b₀ = n₀_z`,
//! `b₁ = n₂_z`), `c_u = sign(f_u)/√(f_u² + b₀²)`, `x_u = −c_u z₀/√(1 − c_u²)`; `u₂` then
//! picks `y` uniformly in `h = y/√(x_u² + z₀² + y²)` between its values at `y₀` and `y₁`.

use glam::{Vec2, Vec3};

use super::SphericalSample;
use crate::fixed::{clamp_unit, clamp_unit_vec2};

/// Below this solid angle (sr) the spherical-rectangle functions decline (`None`, density 0):
/// the angle sum behind the map has an absolute error of about 10⁻⁷ sr, 0.01 % of this. The
/// caller samples by area, which is as good for a light this small or far. PBRT-v4 uses the
/// same bound.
pub const SPHERICAL_RECTANGLE_MIN_SOLID_ANGLE: f32 = 1.0e-3;

/// Above this solid angle (sr; `2π − 0.08`) the functions decline too: the shading point is
/// almost in the rectangle's plane, in front of it.
pub const SPHERICAL_RECTANGLE_MAX_SOLID_ANGLE: f32 = core::f32::consts::TAU - 0.08;

/// Past this distance from the shading point (in the rectangle's own coordinates: corner
/// offsets and the plane's distance) the functions decline too, since the squares the map
/// takes would overflow `f32`. A scene in units where a light is 10¹⁸ away samples by area.
pub const SPHERICAL_RECTANGLE_MAX_COORDINATE: f32 = 1.0e18;

/// How far from perpendicular `ex` and `ey` may be: `|ex·ey| ≤ 10⁻⁴ |ex| |ey|`. A sheared
/// parallelogram is not a spherical rectangle: sample it as two spherical triangles.
pub const SPHERICAL_RECTANGLE_PERPENDICULAR_TOLERANCE: f32 = 1.0e-4;

/// A rectangle in its own frame (see the module documentation).
#[derive(Debug, Clone, Copy)]
struct SphericalRectangle {
    x_axis: Vec3,
    y_axis: Vec3,
    z_axis: Vec3,
    x0: f32,
    x1: f32,
    y0: f32,
    y1: f32,
    z0: f32,
    /// `g₂ + g₃`.
    g23: f32,
    /// `(gᵢ − π/2)` for i = 2, 3, the fixed part of every sub-rectangle's solid angle.
    excess23: f32,
    b0: f32,
    b1: f32,
    solid_angle: f32,
}

/// The sum `eₐ + e_b` of two corner excesses `eᵢ = gᵢ − π/2` with one `atan2`.
///
/// The excess of the corner angle `gᵢ = atan2(|z₀|·|vᵢ|, cᵢ)` (`cᵢ` its cosine part) is
/// `eᵢ = atan2(−cᵢ, |z₀|·|vᵢ|) ∈ (−π/2, π/2)`, the argument of `wᵢ = (|z₀|, −cᵢ/|vᵢ|)` (the
/// same direction, scaled by `1/|vᵢ|` so that the product below cannot overflow for
/// coordinates up to [`SPHERICAL_RECTANGLE_MAX_COORDINATE`]). The argument of a product of
/// complex numbers is the sum of their arguments, and `eₐ + e_b ∈ (−π, π)` is the principal
/// one, so `eₐ + e_b = arg(wₐ w_b) = atan2(|z₀|(yₐ + y_b), z₀² − yₐ y_b)` exactly (with
/// `yᵢ = −cᵢ/|vᵢ|`); in `f32` the components' rounding gives an absolute error of a few
/// `10⁻⁷` rad, as the two separate `atan2` and their sum did.
#[inline]
fn corner_excess_pair(z0: f32, va: Vec3, ca: f32, vb: Vec3, cb: f32) -> f32 {
    let x = z0.abs();
    let ya = -ca / va.length();
    let yb = -cb / vb.length();
    libm::atan2f(x * (ya + yb), x * x - ya * yb)
}

impl SphericalRectangle {
    fn new(corner_point: Vec3, ex: Vec3, ey: Vec3) -> Option<SphericalRectangle> {
        let (lx, ly) = (ex.length(), ey.length());
        if !(lx.is_normal() && ly.is_normal() && corner_point.is_finite()) {
            return None;
        }
        let x_axis = ex / lx;
        if ex.dot(ey).abs() > SPHERICAL_RECTANGLE_PERPENDICULAR_TOLERANCE * lx * ly {
            return None;
        }
        let y_axis = crate::frame::unit_direction(ey - x_axis * ey.dot(x_axis))?;
        let mut z_axis = x_axis.cross(y_axis);
        let mut z0 = corner_point.dot(z_axis);
        if z0 > 0.0 {
            z_axis = -z_axis;
            z0 = -z0;
        }
        let (x0, y0) = (corner_point.dot(x_axis), corner_point.dot(y_axis));
        let (x1, y1) = (x0 + lx, y0 + ly);
        if z0.is_nan() || z0 >= 0.0 {
            return None;
        }
        // Past 10¹⁸ the squares in the sampler (`x² + z₀²`, `d² + y²`) can overflow to a NaN
        // sample: decline, like a rectangle too far away.
        let extent = x0.abs().max(x1.abs()).max(y0.abs()).max(y1.abs()).max(-z0);
        if extent.is_nan() || extent > SPHERICAL_RECTANGLE_MAX_COORDINATE {
            return None;
        }
        let e01 = corner_excess_pair(
            z0,
            Vec3::new(x1, y0, z0),
            y0 * x1,
            Vec3::new(x1, y1, z0),
            -x1 * y1,
        );
        let e23 = corner_excess_pair(
            z0,
            Vec3::new(x0, y1, z0),
            x0 * y1,
            Vec3::new(x0, y0, z0),
            -x0 * y0,
        );
        let solid_angle = e01 + e23;
        if !(SPHERICAL_RECTANGLE_MIN_SOLID_ANGLE..=SPHERICAL_RECTANGLE_MAX_SOLID_ANGLE)
            .contains(&solid_angle)
        {
            return None;
        }
        Some(SphericalRectangle {
            x_axis,
            y_axis,
            z_axis,
            x0,
            x1,
            y0,
            y1,
            z0,
            // g₂ + g₃ = (e₂ + π/2) + (e₃ + π/2).
            g23: e23 + core::f32::consts::PI,
            excess23: e23,
            b0: -y0 / libm::sqrtf(z0 * z0 + y0 * y0),
            b1: y1 / libm::sqrtf(z0 * z0 + y1 * y1),
            solid_angle,
        })
    }

    /// The solid angle of the sub-rectangle `[x₀, x] × [y₀, y₁]`.
    fn sub_solid_angle(&self, x: f32) -> f32 {
        let z0 = self.z0;
        let e01 = corner_excess_pair(
            z0,
            Vec3::new(x, self.y0, z0),
            self.y0 * x,
            Vec3::new(x, self.y1, z0),
            -x * self.y1,
        );
        e01 + self.excess23
    }

    /// `h(y) = y / √(d² + y²)` at `y₀` and `y₁` for the column at distance `d` from the axis.
    fn heights(&self, d_squared: f32) -> (f32, f32) {
        (
            self.y0 / libm::sqrtf(d_squared + self.y0 * self.y0),
            self.y1 / libm::sqrtf(d_squared + self.y1 * self.y1),
        )
    }
}

/// A uniform direction in the spherical rectangle of `{corner + s·ex + t·ey}` (relative to the
/// shading point), by Ureña, Fajardo & King's map, with density `1/Ω`.
///
/// `None` when `ex`, `ey` are zero, not finite or not perpendicular (within
/// [`SPHERICAL_RECTANGLE_PERPENDICULAR_TOLERANCE`]), or the solid angle is outside
/// `[SPHERICAL_RECTANGLE_MIN_SOLID_ANGLE, SPHERICAL_RECTANGLE_MAX_SOLID_ANGLE]` (tiny, far, or
/// a shading point in the plane), or a coordinate is beyond
/// [`SPHERICAL_RECTANGLE_MAX_COORDINATE`]: sample by area then.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{pdf_spherical_rectangle, sample_spherical_rectangle};
/// // A 2 × 2 square one unit above the shading point: Ω = 4 asin(1/2) = 2π/3.
/// let (corner, ex, ey) = (Vec3::new(-1.0, -1.0, 1.0), Vec3::X * 2.0, Vec3::Y * 2.0);
/// let s = sample_spherical_rectangle(corner, ex, ey, Vec2::new(0.2, 0.7)).unwrap();
/// assert!(s.direction.z > 0.0 && (s.direction.length() - 1.0).abs() < 1e-6);
/// assert!((1.0 / s.pdf - 2.0 * core::f32::consts::PI / 3.0).abs() < 1e-5);
/// assert_eq!(s.pdf, pdf_spherical_rectangle(corner, ex, ey));
/// ```
pub fn sample_spherical_rectangle(
    corner: Vec3,
    ex: Vec3,
    ey: Vec3,
    u: Vec2,
) -> Option<SphericalSample> {
    let r = SphericalRectangle::new(corner, ex, ey)?;
    let u = clamp_unit_vec2(u);
    let au = u.x * r.solid_angle - r.g23;
    let (sin_au, cos_au) = libm::sincosf(au);
    let fu = (cos_au * r.b0 - r.b1) / sin_au;
    let cu = libm::copysignf(1.0 / libm::sqrtf(fu * fu + r.b0 * r.b0), fu);
    let cu = if cu.is_nan() {
        0.0
    } else {
        cu.clamp(-crate::ONE_MINUS_EPSILON, crate::ONE_MINUS_EPSILON)
    };
    let xu = (-(cu * r.z0) / libm::sqrtf((1.0 - cu) * (1.0 + cu))).clamp(r.x0, r.x1);
    let d_squared = xu * xu + r.z0 * r.z0;
    let (h0, h1) = r.heights(d_squared);
    let hv = h0 + u.y * (h1 - h0);
    let hv2 = hv * hv;
    let yv = if hv2 < 1.0 - 1.0e-6 {
        (hv * libm::sqrtf(d_squared) / libm::sqrtf((1.0 - hv) * (1.0 + hv))).clamp(r.y0, r.y1)
    } else {
        r.y1
    };
    let local = r.x_axis * xu + r.y_axis * yv + r.z_axis * r.z0;
    let direction = crate::frame::unit_direction(local)?;
    Some(SphericalSample {
        direction,
        pdf: 1.0 / r.solid_angle,
    })
}

/// The density of [`sample_spherical_rectangle`] per steradian: `1/Ω` (for directions in the
/// rectangle), 0 when the sampler declines.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_spherical_rectangle;
/// let pdf = pdf_spherical_rectangle(Vec3::new(-1.0, -1.0, 1.0), Vec3::X * 2.0, Vec3::Y * 2.0);
/// assert!((pdf - 3.0 / (2.0 * core::f32::consts::PI)).abs() < 1e-5);
/// // Not a rectangle.
/// assert_eq!(pdf_spherical_rectangle(Vec3::Z, Vec3::X, Vec3::new(1.0, 1.0, 0.0)), 0.0);
/// ```
pub fn pdf_spherical_rectangle(corner: Vec3, ex: Vec3, ey: Vec3) -> f32 {
    SphericalRectangle::new(corner, ex, ey).map_or(0.0, |r| 1.0 / r.solid_angle)
}

/// The inverse of [`sample_spherical_rectangle`]: the ray along `direction` meets the plane
/// at `(x, y, z₀)`; `u₁ = Ω([x₀, x] × [y₀, y₁])/Ω` and `u₂ = (h(y) − h(y₀))/(h(y₁) − h(y₀))`.
///
/// `(0, 0)` when the sampler declines or `direction` does not point toward the plane; points
/// outside the rectangle give the clamped `u` of the nearest point.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_spherical_rectangle, sample_spherical_rectangle};
/// let (corner, ex, ey) = (Vec3::new(0.3, -0.5, 2.0), Vec3::new(1.0, 0.0, 0.5), Vec3::Y * 1.5);
/// let u = Vec2::new(0.7, 0.25);
/// let s = sample_spherical_rectangle(corner, ex, ey, u).unwrap();
/// assert!((invert_spherical_rectangle(corner, ex, ey, s.direction) - u).length() < 1e-4);
/// ```
pub fn invert_spherical_rectangle(corner: Vec3, ex: Vec3, ey: Vec3, direction: Vec3) -> Vec2 {
    let Some(r) = SphericalRectangle::new(corner, ex, ey) else {
        return Vec2::ZERO;
    };
    let toward_plane = direction.dot(r.z_axis);
    if toward_plane.is_nan() || toward_plane >= 0.0 {
        return Vec2::ZERO;
    }
    let t = r.z0 / toward_plane;
    let x = (direction.dot(r.x_axis) * t).clamp(r.x0, r.x1);
    let y = (direction.dot(r.y_axis) * t).clamp(r.y0, r.y1);
    if !(x.is_finite() && y.is_finite()) {
        return Vec2::ZERO;
    }
    let u1 = r.sub_solid_angle(x) / r.solid_angle;
    let d_squared = x * x + r.z0 * r.z0;
    let (h0, h1) = r.heights(d_squared);
    let hy = y / libm::sqrtf(d_squared + y * y);
    let u2 = (hy - h0) / (h1 - h0);
    Vec2::new(
        clamp_unit(u1),
        clamp_unit(if u2.is_nan() { 0.0 } else { u2 }),
    )
}

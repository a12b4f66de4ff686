//! Uniform directions inside a spherical triangle: Arvo's area-preserving map (*Stratified
//! Sampling of Spherical Triangles*, SIGGRAPH 1995), its inverse (Arvo's `SphTri.C`, as in
//! PBRT-v4's `InvertSphericalTriangleSample`), and the solid angle by Van Oosterom &
//! Strackee's formula (*The Solid Angle of a Plane Triangle*, IEEE TBME 1983).
//!
//! The vertices are given *relative to the shading point*; the directions toward them span
//! the spherical triangle `a b c`. A uniform direction in it has density `1/Ω` per steradian,
//! which is what light sampling by solid angle needs: no `cos/d²` factor, so no variance from
//! it for nearby lights.
//!
//! Arvo's map: `u₁` picks the area `Â = u₁ Ω` of the sub-triangle `a b ĉ` whose vertex `ĉ`
//! moves along the arc `a c`; `u₂` picks the point on the arc `b ĉ` by `1 − cos θ = u₂ (1 −
//! ĉ·b)`. With the angle `α` at `a`, `s = sin(Â − α)`, `t = cos(Â − α)`,
//! `u = t − cos α`, `v = s + sin α cos c` (`cos c = a·b`),
//!
//! ```text
//! cos(a, ĉ) = q = ((v t − u s) cos α − v) / ((v s + u t) sin α),
//! ĉ = q a + √(1 − q²) ĉ⊥,   ĉ⊥ = the unit tangent at a toward c.
//! ```
//!
//! Every `1 − cos` is computed as a squared chord and every tangent from the edge vectors, so
//! the map keeps its precision down to [`SPHERICAL_TRIANGLE_MIN_SOLID_ANGLE`].

use core::f32::consts::TAU;

use glam::{Vec2, Vec3};

use crate::fixed::{clamp_unit, clamp_unit_vec2};

/// Below this solid angle (sr) the spherical-triangle functions decline (`None`, density 0):
/// the triangle is so small or far that its directions vary by less than the `f32` precision
/// of Arvo's construction, and sampling it by area is as good (`cos/d²` is then nearly
/// constant over it). Degenerate triangles (collinear or coincident vertices, a shading point
/// in the triangle's plane outside it) have Ω = 0 and fall here.
pub const SPHERICAL_TRIANGLE_MIN_SOLID_ANGLE: f32 = 1.0e-4;

/// Above this solid angle (sr; `2π − 0.08`) the spherical-triangle functions decline too: the
/// triangle covers nearly a hemisphere (a shading point almost on it), where Arvo's
/// construction divides by nearly zero. PBRT-v4 uses the same order of bound (6.22).
pub const SPHERICAL_TRIANGLE_MAX_SOLID_ANGLE: f32 = TAU - 0.08;

/// A sampled direction and its density.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphericalSample {
    /// The unit direction from the shading point.
    pub direction: Vec3,
    /// Its density per steradian (`1/Ω`), finite and positive.
    pub pdf: f32,
}

/// A spherical triangle prepared for sampling: unit vertex directions, the tangents at `a`
/// and the solid angle.
#[derive(Debug, Clone, Copy)]
struct SphericalTriangle {
    a: Vec3,
    b: Vec3,
    c: Vec3,
    /// Unit tangent at `a` toward `c`.
    toward_c: Vec3,
    /// `sin α`, `cos α` of the angle at `a`.
    sin_alpha: f32,
    cos_alpha: f32,
    /// `1 − cos c` of the arc `a b`, from `sin c = |a × (B − A)|/|B|`.
    one_minus_cos_c: f32,
    solid_angle: f32,
}

/// The solid angle of the triangle of the vertices `a`, `b`, `c` (lengths `la`, `lb`, `lc`)
/// seen from the origin, by Van Oosterom & Strackee:
/// `tan(Ω/2) = |A·(B × C)| / (|A||B||C| + (A·B)|C| + (B·C)|A| + (C·A)|B|)`, the triple product
/// taken on the edges `B − A`, `C − A` (exact where the vertices are close and far away, where
/// `B × C` would cancel) and everything scaled by `1/|A|` so that nothing overflows.
#[inline]
fn vertex_solid_angle(a: Vec3, b: Vec3, c: Vec3, la: f32, lb: f32, lc: f32) -> f32 {
    let inverse = 1.0 / la;
    let (edge_b, edge_c) = ((b - a) * inverse, (c - a) * inverse);
    let (ua, ub, uc) = (a / la, b / lb, c / lc);
    let triple = ua.dot(edge_b.cross(edge_c)).abs() * (la / lb) * (la / lc);
    let denominator = 1.0 + ua.dot(ub) + ub.dot(uc) + uc.dot(ua);
    2.0 * libm::atan2f(triple, denominator)
}

/// The unit tangent at the unit vector `a` toward the point `a + edge`.
#[inline]
fn tangent_toward(a: Vec3, edge: Vec3) -> Option<Vec3> {
    crate::frame::unit_direction(edge - a * edge.dot(a))
}

impl SphericalTriangle {
    /// `None` for degenerate vertices or a solid angle outside the documented bounds.
    fn new(a: Vec3, b: Vec3, c: Vec3) -> Option<SphericalTriangle> {
        let (la, lb, lc) = (length_of(a)?, length_of(b)?, length_of(c)?);
        let (ua, ub, uc) = (a / la, b / lb, c / lc);
        let solid_angle = vertex_solid_angle(a, b, c, la, lb, lc);
        if !(SPHERICAL_TRIANGLE_MIN_SOLID_ANGLE..=SPHERICAL_TRIANGLE_MAX_SOLID_ANGLE)
            .contains(&solid_angle)
        {
            return None;
        }
        // The tangents from the given edges: exact where the vertices are close.
        let toward_b = tangent_toward(ua, b - a)?;
        let toward_c = tangent_toward(ua, c - a)?;
        let sin_c = ua.cross(b - a).length() / lb;
        let cos_c = ua.dot(ub);
        Some(SphericalTriangle {
            a: ua,
            b: ub,
            c: uc,
            toward_c,
            sin_alpha: toward_b.cross(toward_c).length(),
            cos_alpha: toward_b.dot(toward_c),
            one_minus_cos_c: if cos_c > 0.0 {
                sin_c * sin_c / (1.0 + cos_c)
            } else {
                1.0 - cos_c
            },
            solid_angle,
        })
    }

    /// The vertex `ĉ` on the arc `a c` that closes the sub-triangle `a b ĉ` of area `area`.
    ///
    /// Arvo's `q = cos(a, ĉ)` is close to 1 for small triangles, where `√(1 − q²)` would lose
    /// every digit; so `1 − q` is computed directly. With `s`, `t`, `u`, `v` as in the module
    /// documentation, `s sin α − t cos α = −cos Â` and `t sin α + s cos α = sin Â` turn the
    /// numerator of `1 − q` into `2 sin²(Â/2) (v + 2 sin(α − Â/2) cos(Â/2))`, a product of
    /// accurate factors.
    fn arc_point(&self, area: f32) -> Vec3 {
        let (sin_alpha, cos_alpha) = (self.sin_alpha, self.cos_alpha);
        let alpha = libm::atan2f(sin_alpha, cos_alpha);
        let (s, t) = libm::sincosf(area - alpha);
        let (sin_half, cos_half) = libm::sincosf(0.5 * area);
        let sin_rest = libm::sinf(alpha - 0.5 * area);
        // u = cos(Â − α) − cos α = 2 sin(Â/2) sin(α − Â/2).
        let u = 2.0 * sin_half * sin_rest;
        // v = sin(Â − α) + sin α cos c = 2 sin(Â/2) cos(Â/2 − α) − sin α (1 − cos c).
        let v = 2.0 * sin_half * libm::cosf(0.5 * area - alpha) - sin_alpha * self.one_minus_cos_c;
        let numerator = 2.0 * sin_half * sin_half * (v + 2.0 * sin_rest * cos_half);
        let denominator = (v * s + u * t) * sin_alpha;
        let gap = numerator / denominator; // 1 − q
        let gap = if gap.is_nan() {
            0.0
        } else {
            gap.clamp(0.0, 2.0)
        };
        let sin_q = libm::sqrtf((gap * (2.0 - gap)).max(0.0));
        (self.a * (1.0 - gap) + self.toward_c * sin_q).normalize_or(self.c)
    }
}

/// `|v|` when `v` is a usable vertex (non-zero, finite, its squared length a normal `f32`).
#[inline]
fn length_of(v: Vec3) -> Option<f32> {
    let length_squared = v.length_squared();
    length_squared
        .is_normal()
        .then(|| libm::sqrtf(length_squared))
}

/// The point at `1 − cos θ = fraction · (1 − p·b)` along the arc from `b` to `p`.
#[inline]
fn along_arc(b: Vec3, p: Vec3, fraction: f32) -> Vec3 {
    let chord = p - b;
    let gap = 0.5 * chord.length_squared(); // 1 − p·b
    let t = fraction * gap;
    let cos_theta = 1.0 - t;
    let sin_theta = libm::sqrtf((t * (2.0 - t)).max(0.0));
    // p − (p·b) b = (p − b) + (1 − p·b) b.
    let perpendicular = (chord + b * gap).normalize_or_zero();
    (b * cos_theta + perpendicular * sin_theta).normalize_or(b)
}

/// A uniform direction in the spherical triangle of the vertices `a`, `b`, `c` (relative to
/// the shading point), by Arvo's map (see the module documentation), with density `1/Ω`.
///
/// `None` when the triangle's solid angle is outside
/// `[SPHERICAL_TRIANGLE_MIN_SOLID_ANGLE, SPHERICAL_TRIANGLE_MAX_SOLID_ANGLE]` (tiny, far,
/// degenerate, or nearly a hemisphere) or a vertex is zero or not finite: sample by area then.
/// The orientation of `a b c` does not matter. `u` is clamped as everywhere.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{pdf_spherical_triangle, sample_spherical_triangle};
/// // One octant of the sphere: Ω = π/2.
/// let (a, b, c) = (Vec3::X, Vec3::Y, Vec3::Z);
/// let s = sample_spherical_triangle(a, b, c, Vec2::new(0.3, 0.6)).unwrap();
/// assert!(s.direction.min_element() >= 0.0 && (s.direction.length() - 1.0).abs() < 1e-6);
/// assert!((s.pdf - 2.0 / core::f32::consts::PI).abs() < 1e-6);
/// assert_eq!(s.pdf, pdf_spherical_triangle(a, b, c));
/// // Collinear vertices: no solid angle, no sample.
/// assert!(sample_spherical_triangle(Vec3::X, Vec3::X * 2.0, Vec3::X * 3.0, Vec2::ZERO).is_none());
/// ```
pub fn sample_spherical_triangle(a: Vec3, b: Vec3, c: Vec3, u: Vec2) -> Option<SphericalSample> {
    let triangle = SphericalTriangle::new(a, b, c)?;
    let u = clamp_unit_vec2(u);
    let arc_end = triangle.arc_point(u.x * triangle.solid_angle);
    let direction = along_arc(triangle.b, arc_end, u.y);
    Some(SphericalSample {
        direction,
        pdf: 1.0 / triangle.solid_angle,
    })
}

/// The density of [`sample_spherical_triangle`] per steradian: `1/Ω` for every direction in
/// the triangle (the caller's visibility test decides which directions are in it), 0 when the
/// sampler declines.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_spherical_triangle;
/// assert!((pdf_spherical_triangle(Vec3::X, Vec3::Y, Vec3::Z) - 2.0 / core::f32::consts::PI).abs() < 1e-6);
/// assert_eq!(pdf_spherical_triangle(Vec3::X, Vec3::Y, Vec3::ZERO), 0.0);
/// ```
pub fn pdf_spherical_triangle(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    SphericalTriangle::new(a, b, c).map_or(0.0, |t| 1.0 / t.solid_angle)
}

/// The solid angle of the triangle `a b c` seen from the origin (Van Oosterom & Strackee, on
/// the exact edge vectors), whatever its size; 0 for degenerate input.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::spherical_triangle_solid_angle;
/// let omega = spherical_triangle_solid_angle(Vec3::X, Vec3::Y, Vec3::Z);
/// assert!((omega - core::f32::consts::FRAC_PI_2).abs() < 1e-6);
/// ```
pub fn spherical_triangle_solid_angle(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    let (Some(la), Some(lb), Some(lc)) = (length_of(a), length_of(b), length_of(c)) else {
        return 0.0;
    };
    let omega = vertex_solid_angle(a, b, c, la, lb, lc);
    if omega.is_finite() { omega } else { 0.0 }
}

/// The inverse of [`sample_spherical_triangle`]: with `ĉ` the point where the great circle
/// through `b` and `direction` meets the arc `a c`,
/// `u₁ = Ω(a b ĉ)/Ω` and `u₂ = |direction − b|² / |ĉ − b|²` (that is `(1 − cos θ)/(1 − ĉ·b)`).
///
/// `(0, 0)` when the sampler declines or the input is degenerate; directions outside the
/// triangle give the clamped `u` of the nearest construction.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::{invert_spherical_triangle, sample_spherical_triangle};
/// let (a, b, c) = (Vec3::new(1.0, 0.2, -1.0), Vec3::new(-0.5, 1.0, -1.0), Vec3::new(0.0, -1.0, -1.2));
/// let u = Vec2::new(0.35, 0.8);
/// let s = sample_spherical_triangle(a, b, c, u).unwrap();
/// assert!((invert_spherical_triangle(a, b, c, s.direction) - u).length() < 1e-4);
/// ```
pub fn invert_spherical_triangle(a: Vec3, b: Vec3, c: Vec3, direction: Vec3) -> Vec2 {
    let Some(triangle) = SphericalTriangle::new(a, b, c) else {
        return Vec2::ZERO;
    };
    let Some(w) = crate::frame::unit_direction(direction) else {
        return Vec2::ZERO;
    };
    let (a, b, c) = (triangle.a, triangle.b, triangle.c);
    // ĉ lies on both great circles (b, w) and (a, c): along the cross product of their normals.
    let Some(mut arc_end) = crate::frame::unit_direction(b.cross(w).cross(c.cross(a))) else {
        return Vec2::ZERO;
    };
    if arc_end.dot(a + c) < 0.0 {
        arc_end = -arc_end;
    }
    let sub_area = vertex_solid_angle(a, b, arc_end, 1.0, 1.0, 1.0);
    let gap = (arc_end - b).length_squared();
    let u2 = if gap > 0.0 {
        (w - b).length_squared() / gap
    } else {
        0.0
    };
    Vec2::new(clamp_unit(sub_area / triangle.solid_angle), clamp_unit(u2))
}

//! Sampling a point of an area light as seen from a shading point, by area or by solid angle.
//!
//! [`LightSampling::Area`] draws a uniform point of the light (`vzorek::warp::sample_uniform_triangle`,
//! or `u` itself on a parallelogram) and converts its density `1/A` to solid angle at the
//! shading point, `d²/(A cos θ_l)`: its variance grows with that factor's spread over the light,
//! i.e. for lights that are close or large. [`LightSampling::SolidAngle`] draws a uniform
//! direction in the light's solid angle instead — `vzorek::warp::sample_spherical_triangle` for
//! a triangle, `vzorek::warp::sample_spherical_rectangle` for a parallelogram whose edges are
//! perpendicular — with density `1/Ω`, chosen per light and shading point: for lights that
//! subtend less than [`SOLID_ANGLE_WORTH_IT`] (estimated cheaply from the centroid), where the
//! library declines (a solid angle below its documented minimum, a sheared parallelogram, a
//! shading point in the light's plane) and for spheres, the area sampler is used. The density of the
//! sample is the one the same choice gives, so MIS weights computed for a BRDF ray that hits
//! the light ([`direction_pdf`]) agree with the sampler.

use crate::geometry::{Primitive, Shape, Triangle};
use glam::{Vec2, Vec3};
use vzorek::warp::{
    pdf_spherical_rectangle, pdf_spherical_triangle, sample_spherical_rectangle,
    sample_spherical_triangle, sample_uniform_sphere, sample_uniform_triangle,
};

/// The solid angle (sr, estimated as `A cos θ / d²` from the light's centroid) from which
/// [`LightSampling::SolidAngle`] samples a light by solid angle rather than by area. Measured
/// on the Cornell boxes (BENCHMARKS.md, #15): sampling every light by solid angle lowers the
/// RMSE at equal spp by only 1–2 % there (the light subtends about 0.04 sr from most of the
/// box) but costs 1.5–1.8× the time, so only lights that are close or large, where
/// `d²/(A cos θ)` varies strongly over them, are worth it.
pub const SOLID_ANGLE_WORTH_IT: f32 = 0.1;

/// How next-event estimation picks a point on an area light.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LightSampling {
    /// A uniform point by area, density converted to solid angle.
    Area,
    /// A uniform direction by solid angle where the library can (triangles, rectangles), area
    /// sampling elsewhere.
    #[default]
    SolidAngle,
}

/// A point sampled on one light: the unit direction toward it, its distance and the density
/// of the direction per steradian (for this light alone, not counting the choice of light).
#[derive(Debug, Clone, Copy)]
pub struct LightPoint {
    /// Unit direction from the shading point toward the light.
    pub wi: Vec3,
    /// Distance to the point.
    pub distance: f32,
    /// Density per steradian of `wi` under this light's sampler.
    pub pdf: f32,
}

/// The solid-angle sampler of a triangle light from `origin`, if the library takes it.
#[derive(Debug, Clone, Copy)]
enum Spherical {
    Triangle(Vec3, Vec3, Vec3),
    Rectangle(Vec3, Vec3, Vec3),
}

impl Spherical {
    /// The light's vertices relative to `origin`; `None` for a sheared parallelogram, or when
    /// the origin is not in front of the light (which emits from its front side only).
    #[inline]
    fn of(triangle: &Triangle, origin: Vec3) -> Option<Spherical> {
        let corner = triangle.p0 - origin;
        if corner.dot(triangle.normal) >= 0.0 {
            return None;
        }
        let (e1, e2) = (triangle.e1, triangle.e2);
        // The solid angle estimated from the centroid, A cos θ / d²: below
        // SOLID_ANGLE_WORTH_IT the density d²/(A cos θ) of area sampling hardly varies over
        // the light, and the spherical map's setup (four to six atan2, a few square roots)
        // costs more than the variance it removes.
        let (to_centroid, area) = (corner + triangle.to_centroid, triangle.area());
        let distance_squared = to_centroid.length_squared();
        let cos = -to_centroid.dot(triangle.normal) / distance_squared.sqrt();
        if area * cos < SOLID_ANGLE_WORTH_IT * distance_squared {
            return None;
        }
        if !triangle.parallelogram {
            return Some(Spherical::Triangle(corner, corner + e1, corner + e2));
        }
        // Perpendicular edges (`Triangle::rectangle`, computed once per parallelogram).
        triangle
            .rectangle
            .then_some(Spherical::Rectangle(corner, e1, e2))
    }

    fn pdf(&self) -> f32 {
        match *self {
            Spherical::Triangle(a, b, c) => pdf_spherical_triangle(a, b, c),
            Spherical::Rectangle(c, x, y) => pdf_spherical_rectangle(c, x, y),
        }
    }

    fn sample(&self, u: Vec2) -> Option<vzorek::warp::SphericalSample> {
        match *self {
            Spherical::Triangle(a, b, c) => sample_spherical_triangle(a, b, c, u),
            Spherical::Rectangle(c, x, y) => sample_spherical_rectangle(c, x, y, u),
        }
    }
}

/// The solid-angle sampler `mode` chooses for `prim` from `origin`, if any.
fn spherical_for(prim: &Primitive, origin: Vec3, mode: LightSampling) -> Option<Spherical> {
    match (&prim.shape, mode) {
        (Shape::Triangle(t), LightSampling::SolidAngle) => {
            Spherical::of(t, origin).filter(|s| s.pdf() > 0.0)
        }
        _ => None,
    }
}

/// A point of the light `prim` seen from `origin`, by `mode`; `None` when the sample sees the
/// light's back or misses (a zero contribution, counted as such by the estimator).
#[inline]
pub fn sample_point(
    prim: &Primitive,
    area: f32,
    origin: Vec3,
    u: Vec2,
    mode: LightSampling,
) -> Option<LightPoint> {
    // The sampler declines exactly where its pdf is 0, so trying it makes the same choice as
    // `spherical_for`, at the cost of one setup instead of two.
    let spherical = match (&prim.shape, mode) {
        (Shape::Triangle(t), LightSampling::SolidAngle) => Spherical::of(t, origin)
            .and_then(|s| s.sample(u))
            .map(|s| (t, s)),
        _ => None,
    };
    if let Some((t, s)) = spherical {
        // Where the direction meets the light's plane, from the front.
        let facing = -t.normal.dot(s.direction);
        let distance = (origin - t.p0).dot(t.normal) / facing;
        return (facing > 0.0 && distance.is_finite() && distance > 0.0).then_some(LightPoint {
            wi: s.direction,
            distance,
            pdf: s.pdf,
        });
    }
    // The point and the light's normal there.
    let (point, normal) = match &prim.shape {
        // A parallelogram is the affine image of the unit square: u itself is uniform on it.
        Shape::Triangle(t) if t.parallelogram => (t.point(u.x, u.y), t.normal),
        Shape::Triangle(t) => {
            let b = sample_uniform_triangle(u);
            (t.point(b.y, b.z), t.normal)
        }
        Shape::Sphere(s) => {
            let point = s.center + sample_uniform_sphere(u) * s.radius;
            (point, prim.normal_at(point))
        }
    };
    let to_light = point - origin;
    let distance_squared = to_light.length_squared();
    let distance = distance_squared.sqrt();
    let wi = to_light / distance;
    let cos_light = -normal.dot(wi);
    if cos_light <= 0.0 || distance_squared <= 0.0 {
        return None;
    }
    let pdf = distance_squared / (area * cos_light);
    (pdf.is_finite() && pdf > 0.0).then_some(LightPoint { wi, distance, pdf })
}

/// The density per steradian with which [`sample_point`] produces the direction from `origin`
/// that hits `prim` at `distance` with cosine `cos_light` at the light.
pub fn direction_pdf(
    prim: &Primitive,
    area: f32,
    origin: Vec3,
    distance: f32,
    cos_light: f32,
    mode: LightSampling,
) -> f32 {
    match spherical_for(prim, origin, mode) {
        Some(spherical) => spherical.pdf(),
        None => distance * distance / (area * cos_light),
    }
}

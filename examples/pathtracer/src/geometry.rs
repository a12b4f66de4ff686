//! Rays, the two primitive kinds (triangles and spheres), and the conversion of the scene's
//! rectangles, cubes and OBJ meshes into world-space triangles.

use glam::{Mat4, Vec3, Vec4};

/// A ray `origin + t · direction`, with `direction` of unit length.
#[derive(Debug, Clone, Copy)]
pub struct Ray {
    /// Where the ray starts.
    pub origin: Vec3,
    /// Unit direction.
    pub direction: Vec3,
}

impl Ray {
    /// A ray from `origin` along the unit vector `direction`.
    pub fn new(origin: Vec3, direction: Vec3) -> Ray {
        Ray { origin, direction }
    }

    /// The point at parameter `t`.
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.direction * t
    }
}

/// A triangle, or a parallelogram (the scene's rectangles and cube faces, one primitive per
/// face instead of two), stored as a vertex and two edges, with its unit geometric normal
/// `normalize(e1 × e2)` (the front side of a counter-clockwise triangle).
#[derive(Debug, Clone, Copy)]
pub struct Triangle {
    /// The parallelogram p0 + s·e1 + t·e2, s, t ∈ [0, 1], rather than the triangle s + t ≤ 1.
    pub parallelogram: bool,
    /// First vertex.
    pub p0: Vec3,
    /// p1 − p0.
    pub e1: Vec3,
    /// p2 − p0.
    pub e2: Vec3,
    /// Unit geometric normal.
    pub normal: Vec3,
    /// normal · p0: the plane is {x : normal · x = plane}.
    pub plane: f32,
    /// Dual edge vectors: a point q of the plane is p0 + (dual1·(q − p0))·e1 +
    /// (dual2·(q − p0))·e2, with dual1 = (e2 × m)/|m|², dual2 = (m × e1)/|m|², m = e1 × e2.
    pub dual1: Vec3,
    /// See [`Triangle::dual1`].
    pub dual2: Vec3,
    /// |e1 × e2| (the parallelogram's area, twice the triangle's), kept for light sampling.
    pub cross_length: f32,
    /// The centroid relative to p0, (e1 + e2)/3 for a triangle and (e1 + e2)/2 for a
    /// parallelogram, kept for light sampling (`lights`).
    pub to_centroid: Vec3,
    /// A parallelogram whose edges are perpendicular within
    /// `vzorek::warp::SPHERICAL_RECTANGLE_PERPENDICULAR_TOLERANCE` (|e1 · e2| ≤ tol · |e1| |e2|),
    /// which light sampling may sample as a spherical rectangle; false for a triangle.
    pub rectangle: bool,
}

impl Triangle {
    /// The triangle (p0, p1, p2); `None` if it has (numerically) no area.
    pub fn new(p0: Vec3, p1: Vec3, p2: Vec3) -> Option<Triangle> {
        let e1 = p1 - p0;
        let e2 = p2 - p0;
        let cross = e1.cross(e2);
        let length = cross.length();
        let length_squared = cross.length_squared();
        (length > 0.0 && length.is_finite() && length_squared > 0.0).then(|| Triangle {
            parallelogram: false,
            p0,
            e1,
            e2,
            normal: cross / length,
            plane: (cross / length).dot(p0),
            dual1: e2.cross(cross) / length_squared,
            dual2: cross.cross(e1) / length_squared,
            cross_length: length,
            to_centroid: (e1 + e2) * (1.0 / 3.0),
            rectangle: false,
        })
    }

    /// The parallelogram with corners p0, p1, p1 + p2 − p0, p2; `None` if it has no area.
    pub fn parallelogram(p0: Vec3, p1: Vec3, p2: Vec3) -> Option<Triangle> {
        Triangle::new(p0, p1, p2).map(|t| Triangle {
            parallelogram: true,
            to_centroid: (t.e1 + t.e2) * 0.5,
            rectangle: t.e1.dot(t.e2).abs()
                <= vzorek::warp::SPHERICAL_RECTANGLE_PERPENDICULAR_TOLERANCE
                    * t.e1.length()
                    * t.e2.length(),
            ..t
        })
    }

    /// Its area: |e1 × e2|, halved for a triangle.
    pub fn area(&self) -> f32 {
        let full = self.cross_length;
        if self.parallelogram { full } else { 0.5 * full }
    }

    /// The hit distance in (t_min, t_max), if any: the plane is intersected first, so a
    /// ray whose plane hit lies behind it or beyond the nearest hit so far is rejected after
    /// two dot products and a division; then the hit point's coordinates along the edges
    /// come from the precomputed dual vectors (the projection form of the barycentric test,
    /// as in Shirley & Marschner's or PBRT's plane-based formulations).
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        let t = (self.plane - self.normal.dot(ray.origin)) / self.normal.dot(ray.direction);
        // NaN (a ray in the plane) fails both comparisons.
        if !(t > t_min && t < t_max) {
            return None;
        }
        let q = ray.origin + ray.direction * t - self.p0;
        let b1 = self.dual1.dot(q);
        let b2 = self.dual2.dot(q);
        let outside = if self.parallelogram {
            b1 > 1.0 || b2 > 1.0
        } else {
            b1 + b2 > 1.0
        };
        (b1 >= 0.0 && b2 >= 0.0 && !outside).then_some(t)
    }

    /// The point with barycentrics (b1, b2) for p1 and p2.
    pub fn point(&self, b1: f32, b2: f32) -> Vec3 {
        self.p0 + self.e1 * b1 + self.e2 * b2
    }
}

/// A sphere with outward normals.
#[derive(Debug, Clone, Copy)]
pub struct Sphere {
    /// Centre.
    pub center: Vec3,
    /// Radius > 0.
    pub radius: f32,
}

impl Sphere {
    /// The nearest hit distance in (t_min, t_max), if any (the numerically stable quadratic).
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        let oc = ray.origin - self.center;
        let half_b = oc.dot(ray.direction);
        // c computed from the offset to the closest approach, which loses less precision far
        // away than |oc|² − r² does (Haines et al., Ray Tracing Gems ch. 7).
        let closest = oc - ray.direction * half_b;
        let discriminant = self.radius * self.radius - closest.length_squared();
        if discriminant < 0.0 {
            return None;
        }
        let root = discriminant.sqrt();
        let q = -half_b - root.copysign(half_b);
        let c = oc.length_squared() - self.radius * self.radius;
        let (mut t0, mut t1) = (q, if q != 0.0 { c / q } else { q });
        if t0 > t1 {
            std::mem::swap(&mut t0, &mut t1);
        }
        if t0 > t_min && t0 < t_max {
            Some(t0)
        } else if t1 > t_min && t1 < t_max {
            Some(t1)
        } else {
            None
        }
    }

    /// Surface area 4πr².
    pub fn area(&self) -> f32 {
        4.0 * std::f32::consts::PI * self.radius * self.radius
    }
}

/// One primitive of the scene.
#[derive(Debug, Clone, Copy)]
pub enum Shape {
    /// A triangle.
    Triangle(Triangle),
    /// A sphere.
    Sphere(Sphere),
}

/// A primitive with what the renderer needs to know about it.
#[derive(Debug, Clone, Copy)]
pub struct Primitive {
    /// Its geometry.
    pub shape: Shape,
    /// Index into the world's materials.
    pub material: u32,
    /// Index into the world's area lights, or `u32::MAX` if it does not emit.
    pub light: u32,
}

impl Primitive {
    /// The nearest hit distance in (t_min, t_max), if any.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        match &self.shape {
            Shape::Triangle(tri) => tri.intersect(ray, t_min, t_max),
            Shape::Sphere(sphere) => sphere.intersect(ray, t_min, t_max),
        }
    }

    /// The unit geometric normal (front side) at a point on the surface.
    #[inline]
    pub fn normal_at(&self, point: Vec3) -> Vec3 {
        match &self.shape {
            Shape::Triangle(tri) => tri.normal,
            Shape::Sphere(sphere) => ((point - sphere.center) / sphere.radius).normalize(),
        }
    }

    /// Axis-aligned bounds (min, max).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        match &self.shape {
            Shape::Triangle(t) => {
                let (p1, p2) = (t.p0 + t.e1, t.p0 + t.e2);
                let p3 = if t.parallelogram { p1 + t.e2 } else { p1 };
                (t.p0.min(p1).min(p2).min(p3), t.p0.max(p1).max(p2).max(p3))
            }
            Shape::Sphere(s) => (
                s.center - Vec3::splat(s.radius),
                s.center + Vec3::splat(s.radius),
            ),
        }
    }

    /// Surface area.
    pub fn area(&self) -> f32 {
        match &self.shape {
            Shape::Triangle(t) => t.area(),
            Shape::Sphere(s) => s.area(),
        }
    }
}

/// The scene file's row-major matrix as a glam matrix (glam is column-major).
pub fn matrix_from_rows(rows: &[[f32; 4]; 4]) -> Mat4 {
    Mat4::from_cols_array_2d(rows).transpose()
}

/// Maps object-space points by `m`; keeps the front side of each triangle where it was
/// (a mirroring transform, det < 0, would flip e1 × e2, so the winding is swapped then).
/// With `parallelograms`, each (p0, p1, p2) is the parallelogram spanned by p1 − p0, p2 − p0
/// (an affine map keeps it one).
pub fn transform_triangles(
    m: &Mat4,
    triangles: &[[Vec3; 3]],
    parallelograms: bool,
) -> Vec<Triangle> {
    let mirrored = m.determinant() < 0.0;
    let make = if parallelograms {
        Triangle::parallelogram
    } else {
        Triangle::new
    };
    triangles
        .iter()
        .filter_map(|[a, b, c]| {
            let (a, b, c) = (
                m.transform_point3(*a),
                m.transform_point3(*b),
                m.transform_point3(*c),
            );
            if mirrored {
                make(a, c, b)
            } else {
                make(a, b, c)
            }
        })
        .collect()
}

/// The convention's rectangle: [-1,1]² in z = 0, normal +z, as one parallelogram
/// (corner, corner + 2x, corner + 2y).
pub fn unit_rectangle() -> Vec<[Vec3; 3]> {
    vec![[
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(-1.0, 1.0, 0.0),
    ]]
}

/// The convention's cube [-1,1]³ with outward normals: the unit rectangle rotated onto each
/// of the six faces (six parallelograms).
pub fn unit_cube() -> Vec<[Vec3; 3]> {
    // Each face: a matrix taking the rectangle's (x, y, normal z) to the face's axes.
    let faces = [
        (Vec3::X, Vec3::Y, Vec3::Z),
        (Vec3::NEG_X, Vec3::Y, Vec3::NEG_Z),
        (Vec3::Z, Vec3::Y, Vec3::NEG_X),
        (Vec3::NEG_Z, Vec3::Y, Vec3::X),
        (Vec3::X, Vec3::NEG_Z, Vec3::Y),
        (Vec3::X, Vec3::Z, Vec3::NEG_Y),
    ];
    let mut out = Vec::with_capacity(12);
    for (u, v, n) in faces {
        let face = Mat4::from_cols(u.extend(0.0), v.extend(0.0), n.extend(0.0), n.extend(1.0));
        for tri in unit_rectangle() {
            out.push(tri.map(|p| face.transform_point3(p)));
        }
    }
    out
}

/// Reads an OBJ file's faces (triangulated) as object-space triangles.
pub fn load_obj_triangles(path: &std::path::Path) -> Result<Vec<[Vec3; 3]>, String> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let (models, _materials) = tobj::load_obj(path, &options).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for model in &models {
        let mesh = &model.mesh;
        let vertex = |i: u32| -> Result<Vec3, String> {
            let at = 3 * i as usize;
            let p = mesh
                .positions
                .get(at..at + 3)
                .ok_or_else(|| format!("{}: face index {i} has no vertex", model.name))?;
            let v = Vec3::new(p[0], p[1], p[2]);
            if v.is_finite() {
                Ok(v)
            } else {
                Err(format!("{}: vertex {i} is not finite", model.name))
            }
        };
        for face in mesh.indices.chunks_exact(3) {
            out.push([vertex(face[0])?, vertex(face[1])?, vertex(face[2])?]);
        }
    }
    if out.is_empty() {
        return Err("the file has no faces".into());
    }
    Ok(out)
}

/// `m · (p, 1)` as a homogeneous point (for the camera's origin).
pub fn transform_point(m: &Mat4, p: Vec3) -> Vec3 {
    let h: Vec4 = *m * p.extend(1.0);
    h.truncate() / h.w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_cube_normals_point_outward() {
        let faces = transform_triangles(&Mat4::IDENTITY, &unit_cube(), true);
        assert_eq!(faces.len(), 6);
        for t in &faces {
            let centre = t.point(0.5, 0.5);
            assert!(t.normal.dot(centre) > 0.99, "{t:?}");
            assert!((t.area() - 4.0).abs() < 1e-6);
        }
    }

    #[test]
    fn mirroring_transform_keeps_the_front_side() {
        let m = Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0));
        let tris = transform_triangles(&m, &unit_rectangle(), true);
        assert!(tris.iter().all(|t| t.normal.z > 0.99));
    }

    #[test]
    fn parallelogram_is_hit_in_its_fourth_corner_and_triangle_is_not() {
        let corners = [Vec3::ZERO, Vec3::X, Vec3::Y];
        let quad = Triangle::parallelogram(corners[0], corners[1], corners[2]).unwrap();
        let tri = Triangle::new(corners[0], corners[1], corners[2]).unwrap();
        let ray = Ray::new(Vec3::new(0.9, 0.9, 1.0), Vec3::NEG_Z);
        assert_eq!(quad.intersect(&ray, 0.0, f32::INFINITY), Some(1.0));
        assert_eq!(tri.intersect(&ray, 0.0, f32::INFINITY), None);
        assert_eq!(quad.area(), 1.0);
        assert_eq!(tri.area(), 0.5);
    }

    #[test]
    fn sphere_hit_distance_is_exact_for_an_axis_ray() {
        let s = Sphere {
            center: Vec3::new(0.0, 0.0, 5.0),
            radius: 1.0,
        };
        let ray = Ray::new(Vec3::ZERO, Vec3::Z);
        assert_eq!(s.intersect(&ray, 1e-4, f32::INFINITY), Some(4.0));
        let inside = Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::Z);
        assert_eq!(s.intersect(&inside, 1e-4, f32::INFINITY), Some(1.0));
    }
}

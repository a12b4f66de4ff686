//! Four triangles or parallelograms tested against one ray at once (structure of arrays in
//! glam's SSE `Vec4`s): the plane-first test of [`Triangle::intersect`], lane by lane, for
//! scenes small enough to be scanned without a hierarchy (the Cornell box's 18 faces are
//! five packets). Each lane does the same IEEE operations in the same order as the scalar
//! test, so the result does not depend on how the primitives are grouped.

use crate::geometry::{Primitive, Ray, Shape, Triangle};
use glam::{BVec4A, Vec3, Vec4};

/// Three coordinates of four vectors.
#[derive(Debug, Clone, Copy)]
struct Vec3x4 {
    x: Vec4,
    y: Vec4,
    z: Vec4,
}

impl Vec3x4 {
    fn gather(v: [Vec3; 4]) -> Vec3x4 {
        Vec3x4 {
            x: Vec4::new(v[0].x, v[1].x, v[2].x, v[3].x),
            y: Vec4::new(v[0].y, v[1].y, v[2].y, v[3].y),
            z: Vec4::new(v[0].z, v[1].z, v[2].z, v[3].z),
        }
    }

    /// Lane-wise dot product with the single vector `v`, summed x, y, z in that order.
    #[inline(always)]
    fn dot(&self, v: Vec3) -> Vec4 {
        self.x * v.x + self.y * v.y + self.z * v.z
    }
}

/// Four planar primitives; unused lanes have a zero normal, so their t is NaN and they never
/// hit.
#[derive(Debug, Clone, Copy)]
pub struct Packet {
    normal: Vec3x4,
    plane: Vec4,
    p0: Vec3x4,
    dual1: Vec3x4,
    dual2: Vec3x4,
    /// 1 for a triangle (b1 + b2 ≤ 1), 0 for a parallelogram (b2 ≤ 1).
    triangle: Vec4,
}

impl Packet {
    /// Packs `primitives` four at a time, or `None` if any is not a triangle/parallelogram.
    pub fn pack(primitives: &[Primitive]) -> Option<Vec<Packet>> {
        let triangles: Option<Vec<Triangle>> = primitives
            .iter()
            .map(|p| match p.shape {
                Shape::Triangle(t) => Some(t),
                Shape::Sphere(_) => None,
            })
            .collect();
        Some(triangles?.chunks(4).map(Packet::of).collect())
    }

    fn of(chunk: &[Triangle]) -> Packet {
        let lane = |k: usize, f: fn(&Triangle) -> Vec3| chunk.get(k).map_or(Vec3::ZERO, f);
        let vectors = |f: fn(&Triangle) -> Vec3| {
            Vec3x4::gather([lane(0, f), lane(1, f), lane(2, f), lane(3, f)])
        };
        let scalar = |f: fn(&Triangle) -> f32| {
            let s = |k: usize| chunk.get(k).map_or(0.0, f);
            Vec4::new(s(0), s(1), s(2), s(3))
        };
        Packet {
            normal: vectors(|t| t.normal),
            plane: scalar(|t| t.plane),
            p0: vectors(|t| t.p0),
            dual1: vectors(|t| t.dual1),
            dual2: vectors(|t| t.dual2),
            triangle: scalar(|t| if t.parallelogram { 0.0 } else { 1.0 }),
        }
    }

    /// The hit distance of each lane, +∞ where the lane misses or lies outside
    /// (t_min, t_max).
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Vec4 {
        let t = (self.plane - self.normal.dot(ray.origin)) / self.normal.dot(ray.direction);
        let in_range = t.cmpgt(Vec4::splat(t_min)) & t.cmplt(Vec4::splat(t_max));
        if !in_range.any() {
            return Vec4::INFINITY;
        }
        let q = Vec3x4 {
            x: Vec4::splat(ray.origin.x) + Vec4::splat(ray.direction.x) * t - self.p0.x,
            y: Vec4::splat(ray.origin.y) + Vec4::splat(ray.direction.y) * t - self.p0.y,
            z: Vec4::splat(ray.origin.z) + Vec4::splat(ray.direction.z) * t - self.p0.z,
        };
        let b1 = self.dual1.x * q.x + self.dual1.y * q.y + self.dual1.z * q.z;
        let b2 = self.dual2.x * q.x + self.dual2.y * q.y + self.dual2.z * q.z;
        let one = Vec4::ONE;
        let inside: BVec4A = b1.cmpge(Vec4::ZERO)
            & b2.cmpge(Vec4::ZERO)
            & b1.cmple(one)
            & (b2 + self.triangle * b1).cmple(one);
        Vec4::select(in_range & inside, t, Vec4::INFINITY)
    }
}

/// Scans `packets` (primitive 4·i + lane in packet i), shrinking `t_far` to each nearer hit
/// and calling `on_hit(primitive, t)`; true when `on_hit` asked to stop.
#[inline(always)]
pub fn scan_packets(
    packets: &[Packet],
    ray: &Ray,
    t_min: f32,
    t_far: &mut f32,
    on_hit: &mut impl FnMut(u32, f32) -> bool,
) -> bool {
    for (i, packet) in packets.iter().enumerate() {
        let t = packet.intersect(ray, t_min, *t_far);
        let nearest = t.min_element();
        if nearest < *t_far {
            let lane = t.cmpeq(Vec4::splat(nearest)).bitmask().trailing_zeros();
            *t_far = nearest;
            if on_hit(4 * i as u32 + lane, nearest) {
                return true;
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use vzorek::rng::Pcg32;

    #[test]
    fn packets_find_the_same_nearest_hit_as_the_scalar_test() {
        // 23 triangles and parallelograms (six packets, the last partly empty), 5000 rays
        // from random points in random directions, fixed seed (637 of them hit).
        let mut rng = Pcg32::new(7, 1);
        let mut v = |s: f32| {
            Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * s - Vec3::splat(s / 2.0)
        };
        let mut triangles = Vec::new();
        while triangles.len() < 23 {
            let (p0, a, b) = (v(4.0), v(2.0), v(2.0));
            let make = if triangles.len() % 2 == 0 {
                Triangle::parallelogram
            } else {
                Triangle::new
            };
            if let Some(t) = make(p0, p0 + a, p0 + b) {
                triangles.push(Primitive {
                    shape: Shape::Triangle(t),
                    material: 0,
                    light: u32::MAX,
                });
            }
        }
        let packets = Packet::pack(&triangles).expect("only planar primitives");
        assert_eq!(packets.len(), 6);
        let mut hits = 0;
        for _ in 0..5000 {
            let ray = Ray::new(v(5.0), v(2.0).normalize());
            let mut expected = None;
            let mut t_far = f32::INFINITY;
            for (k, p) in triangles.iter().enumerate() {
                if let Some(t) = p.intersect(&ray, 0.0, t_far) {
                    t_far = t;
                    expected = Some((k as u32, t));
                }
            }
            let mut found = None;
            let mut t_far = f32::INFINITY;
            scan_packets(&packets, &ray, 0.0, &mut t_far, &mut |k, t| {
                found = Some((k, t));
                false
            });
            assert_eq!(found, expected, "{ray:?}");
            hits += expected.is_some() as u32;
        }
        assert!(hits > 500, "the test needs many hits, got {hits}");
    }
}

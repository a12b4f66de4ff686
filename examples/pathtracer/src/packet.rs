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

/// The packets of a flat-scanned scene: four lanes wide (SSE), and on x86-64 CPUs with AVX
/// also eight wide ([`Packet8`], used instead: the Cornell box's 18 faces are then three
/// packets rather than five). Both give the same hit, bit for bit (see [`Packet8`]).
#[derive(Debug, Clone)]
pub struct PacketSet {
    narrow: Vec<Packet>,
    #[cfg(target_arch = "x86_64")]
    /// `Some` only when the running CPU has AVX (checked once, at construction).
    wide: Option<Vec<Packet8>>,
}

impl PacketSet {
    /// Packs `primitives`, or `None` if any is not a triangle/parallelogram.
    pub fn pack(primitives: &[Primitive]) -> Option<PacketSet> {
        let narrow = Packet::pack(primitives)?;
        Some(PacketSet {
            #[cfg(target_arch = "x86_64")]
            wide: std::arch::is_x86_feature_detected!("avx").then(|| {
                narrow
                    .chunks(2)
                    .map(|pair| Packet8::of(pair[0], pair.get(1).copied()))
                    .collect()
            }),
            narrow,
        })
    }

    /// [`scan_packets`] over these packets (the eight-wide ones when present): the nearest
    /// hit in (t_min, `t_far`), the same primitive and t either way.
    #[inline(always)]
    pub fn scan(
        &self,
        ray: &Ray,
        t_min: f32,
        t_far: &mut f32,
        on_hit: &mut impl FnMut(u32, f32) -> bool,
    ) -> bool {
        #[cfg(target_arch = "x86_64")]
        if let Some(wide) = &self.wide {
            // SAFETY: `wide` is only built when the CPU reports AVX (`PacketSet::pack`).
            return unsafe { scan_packets8(wide, ray, t_min, t_far, on_hit) };
        }
        scan_packets(&self.narrow, ray, t_min, t_far, on_hit)
    }
}

/// Eight planar primitives (two [`Packet`]s side by side, lanes 0–3 the first), tested with
/// AVX. Each lane does exactly [`Packet::intersect`]'s IEEE operations in the same order
/// (separate multiplies and adds, no fused multiply-add), and the nearest hit is taken
/// with the lowest primitive index among equal distances, as the four-wide scan does, so
/// the hits are bit-identical to it and to the scalar test.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
#[repr(C, align(32))]
pub struct Packet8 {
    lanes: [[f32; 8]; 14],
}

#[cfg(target_arch = "x86_64")]
impl Packet8 {
    /// Rows of `lanes`: normal x/y/z, plane, p0 x/y/z, dual1 x/y/z, dual2 x/y/z, triangle.
    fn of(low: Packet, high: Option<Packet>) -> Packet8 {
        let rows = |p: &Packet| -> [Vec4; 14] {
            [
                p.normal.x, p.normal.y, p.normal.z, p.plane, p.p0.x, p.p0.y, p.p0.z, p.dual1.x,
                p.dual1.y, p.dual1.z, p.dual2.x, p.dual2.y, p.dual2.z, p.triangle,
            ]
        };
        let low = rows(&low);
        // An absent half has zero normals: t = 0/0 = NaN, so it never hits.
        let high = high.map_or([Vec4::ZERO; 14], |h| rows(&h));
        let mut lanes = [[0.0f32; 8]; 14];
        for (row, lane) in lanes.iter_mut().enumerate() {
            lane[..4].copy_from_slice(&low[row].to_array());
            lane[4..].copy_from_slice(&high[row].to_array());
        }
        Packet8 { lanes }
    }
}

/// [`scan_packets`] over eight-wide packets (primitive 8·i + lane in packet i).
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn scan_packets8(
    packets: &[Packet8],
    ray: &Ray,
    t_min: f32,
    t_far: &mut f32,
    on_hit: &mut impl FnMut(u32, f32) -> bool,
) -> bool {
    use std::arch::x86_64::*;
    let (o, d) = (ray.origin, ray.direction);
    let (ox, oy, oz) = (
        _mm256_set1_ps(o.x),
        _mm256_set1_ps(o.y),
        _mm256_set1_ps(o.z),
    );
    let (dx, dy, dz) = (
        _mm256_set1_ps(d.x),
        _mm256_set1_ps(d.y),
        _mm256_set1_ps(d.z),
    );
    let (zero, one) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0));
    let (lo, inf) = (_mm256_set1_ps(t_min), _mm256_set1_ps(f32::INFINITY));
    let add = |a, b| _mm256_add_ps(a, b);
    let mul = |a, b| _mm256_mul_ps(a, b);
    for (i, packet) in packets.iter().enumerate() {
        // SAFETY: each row is 8 f32s at a 32-byte boundary (`repr(align(32))`, 32-byte rows).
        let row = |k: usize| unsafe { _mm256_load_ps(packet.lanes[k].as_ptr()) };
        let (nx, ny, nz) = (row(0), row(1), row(2));
        let n_o = add(add(mul(nx, ox), mul(ny, oy)), mul(nz, oz));
        let n_d = add(add(mul(nx, dx), mul(ny, dy)), mul(nz, dz));
        let t = _mm256_div_ps(_mm256_sub_ps(row(3), n_o), n_d);
        let hi = _mm256_set1_ps(*t_far);
        let in_range = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_GT_OQ>(t, lo),
            _mm256_cmp_ps::<_CMP_LT_OQ>(t, hi),
        );
        if _mm256_movemask_ps(in_range) == 0 {
            continue;
        }
        let qx = _mm256_sub_ps(add(ox, mul(dx, t)), row(4));
        let qy = _mm256_sub_ps(add(oy, mul(dy, t)), row(5));
        let qz = _mm256_sub_ps(add(oz, mul(dz, t)), row(6));
        let b1 = add(add(mul(row(7), qx), mul(row(8), qy)), mul(row(9), qz));
        let b2 = add(add(mul(row(10), qx), mul(row(11), qy)), mul(row(12), qz));
        let inside = _mm256_and_ps(
            _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_GE_OQ>(b1, zero),
                _mm256_cmp_ps::<_CMP_GE_OQ>(b2, zero),
            ),
            _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_LE_OQ>(b1, one),
                _mm256_cmp_ps::<_CMP_LE_OQ>(add(b2, mul(row(13), b1)), one),
            ),
        );
        let t = _mm256_blendv_ps(inf, t, _mm256_and_ps(in_range, inside));
        // Horizontal minimum (the selected lanes are finite or +∞, never NaN).
        let m = _mm_min_ps(_mm256_castps256_ps128(t), _mm256_extractf128_ps::<1>(t));
        let m = _mm_min_ps(m, _mm_movehl_ps(m, m));
        let m = _mm_min_ss(m, _mm_shuffle_ps::<0b01>(m, m));
        let nearest = _mm_cvtss_f32(m);
        if nearest < *t_far {
            let equal = _mm256_cmp_ps::<_CMP_EQ_OQ>(t, _mm256_set1_ps(nearest));
            let lane = (_mm256_movemask_ps(equal) as u32).trailing_zeros();
            *t_far = nearest;
            if on_hit(8 * i as u32 + lane, nearest) {
                return true;
            }
        }
    }
    false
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
        let set = PacketSet::pack(&triangles).expect("only planar primitives");
        #[cfg(target_arch = "x86_64")]
        assert_eq!(
            set.wide.as_ref().map(Vec::len),
            std::arch::is_x86_feature_detected!("avx").then_some(3)
        );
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
            // The dispatching set (eight-wide with AVX: three packets, the last half empty).
            let mut found = None;
            let mut t_far = f32::INFINITY;
            set.scan(&ray, 0.0, &mut t_far, &mut |k, t| {
                found = Some((k, t));
                false
            });
            assert_eq!(found, expected, "{ray:?}");
            hits += expected.is_some() as u32;
        }
        assert!(hits > 500, "the test needs many hits, got {hits}");
    }
}

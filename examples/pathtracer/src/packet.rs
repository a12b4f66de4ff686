//! Four triangles or parallelograms tested against one ray at once (structure of arrays in
//! glam's SSE `Vec4`s): the plane-first test of [`Triangle::intersect`], lane by lane, for
//! scenes small enough to be scanned without a hierarchy (the Cornell box's 18 faces are
//! five packets; with AVX, eight lanes and three packets). Each lane does the same IEEE
//! operations in the same order as the scalar test, so the result does not depend on how
//! the primitives are grouped. Two scans: the nearest hit (closest-hit rays) and whether
//! there is any (shadow rays, which stop at the first packet with a hit and never look for
//! the nearest lane).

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

    /// The plane distance of each lane and which lanes hit within (t_min, t_max).
    #[inline(always)]
    fn test(&self, ray: &Ray, t_min: f32, t_max: f32) -> (Vec4, BVec4A) {
        let t = (self.plane - self.normal.dot(ray.origin)) / self.normal.dot(ray.direction);
        let in_range = t.cmpgt(Vec4::splat(t_min)) & t.cmplt(Vec4::splat(t_max));
        if !in_range.any() {
            return (t, in_range);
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
        (t, in_range & inside)
    }

    /// The hit distance of each lane, +∞ where the lane misses or lies outside
    /// (t_min, t_max).
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Vec4 {
        let (t, hit) = self.test(ray, t_min, t_max);
        Vec4::select(hit, t, Vec4::INFINITY)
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

    /// The nearest hit in (t_min, t_max) as (primitive, t), over the eight-wide packets when
    /// present: the same primitive and t either way (the lowest index among equal t).
    #[inline(always)]
    pub fn nearest(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(u32, f32)> {
        #[cfg(target_arch = "x86_64")]
        if let Some(wide) = &self.wide {
            // SAFETY: `wide` is only built when the CPU reports AVX (`PacketSet::pack`).
            return unsafe { nearest_packets8(wide, ray, t_min, t_max) };
        }
        nearest_packets(&self.narrow, ray, t_min, t_max)
    }

    /// Whether any primitive is hit in (t_min, t_max): the first hit found ends the scan,
    /// and no packet looks for its nearest lane. Whether a hit exists does not depend on
    /// the order of the test, so this agrees with [`PacketSet::nearest`] being `Some`.
    #[inline(always)]
    pub fn occluded(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        #[cfg(target_arch = "x86_64")]
        if let Some(wide) = &self.wide {
            // SAFETY: as in `nearest`.
            return unsafe { occluded_packets8(wide, ray, t_min, t_max) };
        }
        occluded_packets(&self.narrow, ray, t_min, t_max)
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

/// What [`nearest_packets8`] and [`occluded_packets8`] keep of the ray: its origin and
/// direction in all eight lanes.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct Ray8 {
    o: [std::arch::x86_64::__m256; 3],
    d: [std::arch::x86_64::__m256; 3],
}

#[cfg(target_arch = "x86_64")]
impl Ray8 {
    #[target_feature(enable = "avx")]
    #[inline]
    fn splat(ray: &Ray) -> Ray8 {
        use std::arch::x86_64::_mm256_set1_ps;
        let (o, d) = (ray.origin, ray.direction);
        Ray8 {
            o: [
                _mm256_set1_ps(o.x),
                _mm256_set1_ps(o.y),
                _mm256_set1_ps(o.z),
            ],
            d: [
                _mm256_set1_ps(d.x),
                _mm256_set1_ps(d.y),
                _mm256_set1_ps(d.z),
            ],
        }
    }
}

/// [`Packet::test`] on eight lanes: each lane's plane distance t, and the mask (all ones
/// or zero per lane) of the lanes hit in (t_min, t_max); `None` as soon as no lane's plane
/// is hit in that range (the point-in-primitive part is then skipped).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[inline]
fn test8(
    packet: &Packet8,
    ray: &Ray8,
    t_min: f32,
    t_max: f32,
) -> Option<(std::arch::x86_64::__m256, std::arch::x86_64::__m256)> {
    use std::arch::x86_64::*;
    let ([ox, oy, oz], [dx, dy, dz]) = (ray.o, ray.d);
    let add = |a, b| _mm256_add_ps(a, b);
    let mul = |a, b| _mm256_mul_ps(a, b);
    // SAFETY: each row is 8 f32s at a 32-byte boundary (`repr(align(32))`, 32-byte rows).
    let row = |k: usize| unsafe { _mm256_load_ps(packet.lanes[k].as_ptr()) };
    let (nx, ny, nz) = (row(0), row(1), row(2));
    let n_o = add(add(mul(nx, ox), mul(ny, oy)), mul(nz, oz));
    let n_d = add(add(mul(nx, dx), mul(ny, dy)), mul(nz, dz));
    let t = _mm256_div_ps(_mm256_sub_ps(row(3), n_o), n_d);
    let in_range = _mm256_and_ps(
        _mm256_cmp_ps::<_CMP_GT_OQ>(t, _mm256_set1_ps(t_min)),
        _mm256_cmp_ps::<_CMP_LT_OQ>(t, _mm256_set1_ps(t_max)),
    );
    if _mm256_movemask_ps(in_range) == 0 {
        return None;
    }
    let qx = _mm256_sub_ps(add(ox, mul(dx, t)), row(4));
    let qy = _mm256_sub_ps(add(oy, mul(dy, t)), row(5));
    let qz = _mm256_sub_ps(add(oz, mul(dz, t)), row(6));
    let b1 = add(add(mul(row(7), qx), mul(row(8), qy)), mul(row(9), qz));
    let b2 = add(add(mul(row(10), qx), mul(row(11), qy)), mul(row(12), qz));
    let (zero, one) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0));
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
    Some((t, _mm256_and_ps(in_range, inside)))
}

/// [`nearest_packets`] over eight-wide packets (primitive 8·i + lane in packet i).
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn nearest_packets8(
    packets: &[Packet8],
    ray: &Ray,
    t_min: f32,
    t_max: f32,
) -> Option<(u32, f32)> {
    use std::arch::x86_64::*;
    let ray = Ray8::splat(ray);
    // The nearest hit so far (`u32::MAX`: none yet) and its distance.
    let (mut nearest, mut t_far) = (u32::MAX, t_max);
    for (packet, first) in packets.iter().zip((0u32..).step_by(8)) {
        // Most packets whose planes are in range have no lane hit: skip the minimum then.
        if let Some((t, hit)) = test8(packet, &ray, t_min, t_far)
            && _mm256_movemask_ps(hit) != 0
        {
            // Horizontal minimum of the hit lanes (finite and below `t_far`; the others +∞).
            let t = _mm256_blendv_ps(_mm256_set1_ps(f32::INFINITY), t, hit);
            let m = _mm_min_ps(_mm256_castps256_ps128(t), _mm256_extractf128_ps::<1>(t));
            let m = _mm_min_ps(m, _mm_movehl_ps(m, m));
            let m = _mm_min_ss(m, _mm_shuffle_ps::<0b01>(m, m));
            t_far = _mm_cvtss_f32(m);
            // The lowest lane at that distance: ties go to the lowest primitive index.
            let equal = _mm256_cmp_ps::<_CMP_EQ_OQ>(t, _mm256_set1_ps(t_far));
            nearest = first + (_mm256_movemask_ps(equal) as u32).trailing_zeros();
        }
    }
    (nearest != u32::MAX).then_some((nearest, t_far))
}

/// [`occluded_packets`] over eight-wide packets.
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn occluded_packets8(packets: &[Packet8], ray: &Ray, t_min: f32, t_max: f32) -> bool {
    use std::arch::x86_64::_mm256_movemask_ps;
    let ray = Ray8::splat(ray);
    packets.iter().any(|packet| {
        test8(packet, &ray, t_min, t_max).is_some_and(|(_, hit)| _mm256_movemask_ps(hit) != 0)
    })
}

/// The nearest hit in (t_min, t_max) among `packets` (primitive 4·i + lane in packet i), as
/// (primitive, t); ties go to the lowest primitive index, as in a scalar scan that keeps the
/// first of equal distances.
#[inline(always)]
pub fn nearest_packets(
    packets: &[Packet],
    ray: &Ray,
    t_min: f32,
    t_max: f32,
) -> Option<(u32, f32)> {
    let mut nearest = None;
    let mut t_far = t_max;
    for (i, packet) in packets.iter().enumerate() {
        let t = packet.intersect(ray, t_min, t_far);
        let t_hit = t.min_element();
        if t_hit < t_far {
            let lane = t.cmpeq(Vec4::splat(t_hit)).bitmask().trailing_zeros();
            t_far = t_hit;
            nearest = Some((4 * i as u32 + lane, t_hit));
        }
    }
    nearest
}

/// Whether any primitive of `packets` is hit in (t_min, t_max), stopping at the first.
#[inline(always)]
pub fn occluded_packets(packets: &[Packet], ray: &Ray, t_min: f32, t_max: f32) -> bool {
    packets
        .iter()
        .any(|packet| packet.test(ray, t_min, t_max).1.any())
}

#[cfg(test)]
mod tests {
    use super::*;
    use vzorek::rng::Pcg32;

    /// A point uniform in the cube [−s/2, s/2]³.
    fn uniform_vec(rng: &mut Pcg32, s: f32) -> Vec3 {
        Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * s - Vec3::splat(s / 2.0)
    }

    /// `n` random triangles and parallelograms (alternating), in a cube of side 6.
    fn random_triangles(rng: &mut Pcg32, n: usize) -> Vec<Primitive> {
        let mut triangles = Vec::new();
        while triangles.len() < n {
            let (p0, a, b) = (
                uniform_vec(rng, 4.0),
                uniform_vec(rng, 2.0),
                uniform_vec(rng, 2.0),
            );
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
        triangles
    }

    #[test]
    fn packets_find_the_same_nearest_hit_as_the_scalar_test() {
        // 23 triangles and parallelograms (six packets, the last partly empty), 5000 rays
        // from random points in random directions, fixed seed (637 of them hit).
        let mut rng = Pcg32::new(7, 1);
        let triangles = random_triangles(&mut rng, 23);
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
            let origin = uniform_vec(&mut rng, 5.0);
            let ray = Ray::new(origin, uniform_vec(&mut rng, 2.0).normalize());
            let mut expected = None;
            let mut t_far = f32::INFINITY;
            for (k, p) in triangles.iter().enumerate() {
                if let Some(t) = p.intersect(&ray, 0.0, t_far) {
                    t_far = t;
                    expected = Some((k as u32, t));
                }
            }
            assert_eq!(
                nearest_packets(&packets, &ray, 0.0, f32::INFINITY),
                expected,
                "{ray:?}"
            );
            // The dispatching set (eight-wide with AVX: three packets, the last half empty).
            assert_eq!(set.nearest(&ray, 0.0, f32::INFINITY), expected, "{ray:?}");
            hits += expected.is_some() as u32;
        }
        assert!(hits > 500, "the test needs many hits, got {hits}");
    }

    #[test]
    fn packets_find_an_occluder_exactly_when_the_scalar_test_does() {
        // The scene of the test above, 5000 shadow-ray-like segments (t_min, t_max): for a
        // ray that hits, t_max just past the nearest hit, at it (excluded: nothing is then
        // in range) and halfway to it, and t_min just past it (a farther hit may remain);
        // otherwise a random t_max. Fixed seed: 2579 of the 14400 segments are occluded.
        let mut rng = Pcg32::new(11, 3);
        let triangles = random_triangles(&mut rng, 23);
        let packets = Packet::pack(&triangles).expect("only planar primitives");
        let set = PacketSet::pack(&triangles).expect("only planar primitives");
        let any_scalar = |ray: &Ray, t_min: f32, t_max: f32| {
            triangles
                .iter()
                .any(|p| p.intersect(ray, t_min, t_max).is_some())
        };
        let (mut occluded, mut free) = (0, 0);
        for _ in 0..5000 {
            // Aimed at the middle of the scene, so that about half the rays hit.
            let origin = uniform_vec(&mut rng, 5.0);
            let target = uniform_vec(&mut rng, 2.0);
            let ray = Ray::new(origin, (target - origin).normalize());
            let segments = match nearest_packets(&packets, &ray, 0.0, f32::INFINITY) {
                Some((_, t)) => vec![
                    (0.0, t.next_up()),
                    (0.0, t),
                    (0.0, 0.5 * t),
                    (t, f32::INFINITY),
                ],
                None => vec![(0.0, 8.0 * rng.next_f32()), (0.0, f32::INFINITY)],
            };
            for (t_min, t_max) in segments {
                let expected = any_scalar(&ray, t_min, t_max);
                assert_eq!(
                    occluded_packets(&packets, &ray, t_min, t_max),
                    expected,
                    "{ray:?} in ({t_min}, {t_max})"
                );
                assert_eq!(
                    set.occluded(&ray, t_min, t_max),
                    expected,
                    "{ray:?} in ({t_min}, {t_max})"
                );
                if expected {
                    occluded += 1;
                } else {
                    free += 1;
                }
            }
        }
        assert!(
            occluded > 2000 && free > 5000,
            "{occluded} occluded, {free} free"
        );
    }
}

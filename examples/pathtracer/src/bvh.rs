//! A bounding-volume hierarchy over the scene's primitives: binned surface-area heuristic
//! build (PBRT 4.3, Wald 2007), flattened depth-first so the left child follows its parent,
//! and a traversal that uses a fixed-size stack on the call stack, so no ray allocates.
//! Leaves hold up to 8 primitives when the SAH finds no cheaper split.

use crate::geometry::{Primitive, Ray};
use crate::packet::PacketSet;
use glam::{Vec3, Vec3A};

const BINS: usize = 12;
/// Leaves may hold up to this many primitives when the SAH finds no better split.
const MAX_LEAF: usize = 8;
/// Scenes with at most this many primitives are not traversed but scanned in one loop: the
/// Cornell box's 18 parallelograms (walls spanning the room make every box of a tree span
/// it too, so a ray tested ~15 boxes on top of the primitives).
const FLAT_SCAN: usize = 32;
/// A box test's cost relative to a primitive test.
const TRAVERSAL_COST: f32 = 0.5;
/// The build stops splitting at this depth (2^32 leaves would be needed to reach it with
/// ≤ 8 primitives each, so it only bounds degenerate inputs).
const MAX_LEVEL: u32 = 32;
/// Traversal pushes at most one node per level, so this stack never overflows.
const STACK: usize = MAX_LEVEL as usize + 1;

#[derive(Debug, Clone, Copy)]
struct Node {
    min: Vec3A,
    max: Vec3A,
    /// Leaf: first primitive. Interior: the right child (the left one is the next node).
    offset: u32,
    /// Leaf: primitive count (> 0). Interior: 0.
    count: u32,
}

/// The hierarchy; it owns the primitives, reordered to make leaves contiguous.
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Vec<Node>,
    primitives: Vec<Primitive>,
    /// For a flat-scanned scene of triangles and parallelograms only: the primitives four
    /// (or, with AVX, eight) to a packet, tested with SIMD.
    packets: Option<PacketSet>,
}

/// The nearest hit.
#[derive(Debug, Clone, Copy)]
pub struct Hit {
    /// Ray parameter.
    pub t: f32,
    /// Index into [`Bvh::primitives`].
    pub primitive: u32,
}

struct Item {
    min: Vec3,
    max: Vec3,
    centroid: Vec3,
    index: usize,
}

impl Bvh {
    /// Builds over `primitives` (any number, including none).
    pub fn build(primitives: Vec<Primitive>) -> Bvh {
        let mut items: Vec<Item> = primitives
            .iter()
            .enumerate()
            .map(|(index, p)| {
                let (min, max) = p.bounds();
                Item {
                    min,
                    max,
                    centroid: 0.5 * (min + max),
                    index,
                }
            })
            .collect();
        let mut nodes = Vec::with_capacity(2 * items.len().max(1));
        if items.is_empty() {
            nodes.push(Node {
                min: Vec3A::INFINITY,
                max: Vec3A::NEG_INFINITY,
                offset: 0,
                count: 0,
            });
            return Bvh {
                nodes,
                primitives,
                packets: None,
            };
        }
        let len = items.len();
        build_node(&mut nodes, &mut items, 0, len, 0);
        let ordered: Vec<Primitive> = items.iter().map(|item| primitives[item.index]).collect();
        let packets = if ordered.len() <= FLAT_SCAN {
            PacketSet::pack(&ordered)
        } else {
            None
        };
        Bvh {
            nodes,
            primitives: ordered,
            packets,
        }
    }

    /// The primitives in the hierarchy's order ([`Hit::primitive`] indexes this).
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The primitives, mutable in place (the order and bounds must not change).
    pub fn primitives_mut(&mut self) -> &mut [Primitive] {
        &mut self.primitives
    }

    /// The nearest hit with t in (t_min, t_max).
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        if let Some(packets) = &self.packets {
            return packets
                .nearest(ray, t_min, t_max)
                .map(|(primitive, t)| Hit { t, primitive });
        }
        self.intersect_traversed(ray, t_min, t_max)
    }

    /// [`Bvh::intersect`] without packets: the flat scalar scan or the hierarchy.
    #[inline(never)]
    fn intersect_traversed(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let mut t_far = t_max;
        self.traverse(ray, t_min, &mut t_far, |primitive, t| {
            best = Some(Hit { t, primitive });
            false
        });
        best
    }

    /// Whether anything lies strictly between t_min and t_max (any hit ends the search).
    #[inline]
    pub fn occluded(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        if let Some(packets) = &self.packets {
            return packets.occluded(ray, t_min, t_max);
        }
        self.occluded_traversed(ray, t_min, t_max)
    }

    /// [`Bvh::occluded`] without packets: the flat scalar scan or the hierarchy.
    #[inline(never)]
    fn occluded_traversed(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        let mut hit = false;
        let mut t_far = t_max;
        self.traverse(ray, t_min, &mut t_far, |_, _| {
            hit = true;
            true
        });
        hit
    }

    /// Visits the leaves the ray reaches (all primitives of a small scene without packets),
    /// nearest box first; `on_hit(primitive, t)` returns
    /// true to stop. `t_far` shrinks to each accepted hit. Both children of an interior node
    /// are tested together, the nearer is entered and the farther pushed with its entry
    /// distance, so a pushed subtree that lies beyond a hit found meanwhile is skipped.
    #[inline]
    fn traverse(
        &self,
        ray: &Ray,
        t_min: f32,
        t_far: &mut f32,
        mut on_hit: impl FnMut(u32, f32) -> bool,
    ) {
        if self.primitives.len() <= FLAT_SCAN {
            scan(&self.primitives, 0, ray, t_min, t_far, &mut on_hit);
            return;
        }
        let test = RayBoxTest::new(ray);
        let Some(root_near) = test.entry(&self.nodes[0], t_min, *t_far) else {
            return;
        };
        let mut stack = [(0u32, 0f32); STACK];
        stack[0] = (0, root_near);
        let mut depth = 1usize;
        while depth > 0 {
            depth -= 1;
            let (mut current, entry) = stack[depth];
            if entry > *t_far {
                continue;
            }
            loop {
                let node = &self.nodes[current as usize];
                if node.count > 0 {
                    let first = node.offset as usize;
                    let leaf = &self.primitives[first..first + node.count as usize];
                    if scan(leaf, first, ray, t_min, t_far, &mut on_hit) {
                        return;
                    }
                    break;
                }
                let (left, right) = (current + 1, node.offset);
                let hit_left = test.entry(&self.nodes[left as usize], t_min, *t_far);
                let hit_right = test.entry(&self.nodes[right as usize], t_min, *t_far);
                current = match (hit_left, hit_right) {
                    (Some(a), Some(b)) => {
                        let (near, far, far_entry) = if a <= b {
                            (left, right, b)
                        } else {
                            (right, left, a)
                        };
                        if depth < STACK {
                            stack[depth] = (far, far_entry);
                            depth += 1;
                        }
                        near
                    }
                    (Some(_), None) => left,
                    (None, Some(_)) => right,
                    (None, None) => break,
                };
            }
        }
    }
}

/// Tests every primitive of `prims` (the first is number `first`), shrinking `t_far` to each
/// hit; true when `on_hit` asked to stop.
#[inline(always)]
fn scan(
    prims: &[Primitive],
    first: usize,
    ray: &Ray,
    t_min: f32,
    t_far: &mut f32,
    on_hit: &mut impl FnMut(u32, f32) -> bool,
) -> bool {
    for (k, prim) in prims.iter().enumerate() {
        if let Some(t) = prim.intersect(ray, t_min, *t_far) {
            *t_far = t;
            if on_hit((first + k) as u32, t) {
                return true;
            }
        }
    }
    false
}

/// What the slab test needs of a ray, in SIMD-friendly `Vec3A`s.
struct RayBoxTest {
    origin: Vec3A,
    inv: Vec3A,
}

impl RayBoxTest {
    fn new(ray: &Ray) -> RayBoxTest {
        RayBoxTest {
            origin: ray.origin.into(),
            // ±∞ for a zero component.
            inv: Vec3A::from(ray.direction).recip(),
        }
    }

    /// Where the ray enters the box, if it meets it within (t_min, t_max): the slab test
    /// (Kay & Kajiya 1986), lane-parallel. A NaN from 0 · ∞ (a ray in a slab's plane) is
    /// dropped by the lane min/max, which keep the other operand.
    #[inline(always)]
    fn entry(&self, node: &Node, t_min: f32, t_max: f32) -> Option<f32> {
        let t0 = (node.min - self.origin) * self.inv;
        let t1 = (node.max - self.origin) * self.inv;
        let near = t0.min(t1).max_element().max(t_min);
        let far = t0.max(t1).min_element().min(t_max);
        (near <= far).then_some(near)
    }
}

fn bounds_of(items: &[Item]) -> (Vec3, Vec3) {
    items
        .iter()
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), it| {
            (lo.min(it.min), hi.max(it.max))
        })
}

fn half_area(min: Vec3, max: Vec3) -> f32 {
    let d = (max - min).max(Vec3::ZERO);
    d.x * d.y + d.y * d.z + d.z * d.x
}

/// Builds the subtree over items[start..end] at `nodes.len()`; returns its index.
fn build_node(
    nodes: &mut Vec<Node>,
    items: &mut [Item],
    start: usize,
    end: usize,
    level: u32,
) -> u32 {
    let (min, max) = bounds_of(&items[start..end]);
    let index = nodes.len() as u32;
    nodes.push(Node {
        min: min.into(),
        max: max.into(),
        offset: start as u32,
        count: (end - start) as u32,
    });
    if end - start <= 1 || level >= MAX_LEVEL {
        return index;
    }
    let Some(mid) = sah_split(&mut items[start..end]) else {
        return index;
    };
    build_node(nodes, items, start, start + mid, level + 1);
    let right = build_node(nodes, items, start + mid, end, level + 1);
    nodes[index as usize] = Node {
        min: min.into(),
        max: max.into(),
        offset: right,
        count: 0,
    };
    index
}

/// Partitions `items` by the cheapest binned-SAH plane; `None` if a leaf is cheaper.
fn sah_split(items: &mut [Item]) -> Option<usize> {
    let (cmin, cmax) = items
        .iter()
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), it| {
            (lo.min(it.centroid), hi.max(it.centroid))
        });
    let extent = cmax - cmin;
    let axis = extent.max_position();
    if extent[axis] <= 0.0 {
        return None;
    }
    let bin_of =
        |c: Vec3| (((c[axis] - cmin[axis]) / extent[axis] * BINS as f32) as usize).min(BINS - 1);
    let mut counts = [0usize; BINS];
    let mut boxes = [(Vec3::INFINITY, Vec3::NEG_INFINITY); BINS];
    for it in items.iter() {
        let b = bin_of(it.centroid);
        counts[b] += 1;
        boxes[b] = (boxes[b].0.min(it.min), boxes[b].1.max(it.max));
    }
    let (mut best_cost, mut best_plane) = (f32::INFINITY, 0);
    for plane in 1..BINS {
        let merge = |range: &[(Vec3, Vec3)]| {
            range
                .iter()
                .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |a, b| {
                    (a.0.min(b.0), a.1.max(b.1))
                })
        };
        let (l, r) = (merge(&boxes[..plane]), merge(&boxes[plane..]));
        let (nl, nr): (usize, usize) = (counts[..plane].iter().sum(), counts[plane..].iter().sum());
        if nl == 0 || nr == 0 {
            continue;
        }
        let cost = half_area(l.0, l.1) * nl as f32 + half_area(r.0, r.1) * nr as f32;
        if cost < best_cost {
            (best_cost, best_plane) = (cost, plane);
        }
    }
    // SAH (MacDonald & Booth 1990): splitting costs one box test plus the children's
    // expected primitive tests; a leaf costs a test of each of its primitives.
    let (min, max) = bounds_of(items);
    let split_cost = TRAVERSAL_COST + best_cost / half_area(min, max).max(f32::MIN_POSITIVE);
    if best_plane == 0 || (items.len() <= MAX_LEAF && split_cost >= items.len() as f32) {
        return None;
    }
    // Stable partition by bin, so the build (and thus the image) is deterministic.
    items.sort_by_key(|it| (bin_of(it.centroid) >= best_plane) as u8);
    let mid = items
        .iter()
        .position(|it| bin_of(it.centroid) >= best_plane)?;
    Some(mid)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Shape, Sphere, Triangle};
    use vzorek::rng::Pcg32;

    fn random_scene(rng: &mut Pcg32) -> Vec<Primitive> {
        let mut v = |s: f32| {
            Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * s - Vec3::splat(s / 2.0)
        };
        let mut prims = Vec::new();
        for i in 0..300 {
            let p0 = v(10.0);
            let shape = if i % 10 == 0 {
                Shape::Sphere(Sphere {
                    center: p0,
                    radius: 0.3,
                })
            } else {
                let (a, b) = (v(1.0), v(1.0));
                let make = if i % 3 == 0 {
                    Triangle::parallelogram
                } else {
                    Triangle::new
                };
                match make(p0, p0 + a, p0 + b) {
                    Some(t) => Shape::Triangle(t),
                    None => continue,
                }
            };
            prims.push(Primitive {
                shape,
                material: 0,
                light: u32::MAX,
            });
        }
        prims
    }

    #[test]
    fn bvh_finds_the_same_nearest_hit_as_brute_force() {
        let mut rng = Pcg32::new(7, 1);
        let prims = random_scene(&mut rng);
        let bvh = Bvh::build(prims);
        let all = bvh.primitives();
        let mut hits = 0;
        for _ in 0..5000 {
            let origin =
                Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 12.0 - Vec3::splat(6.0);
            let d = Vec3::new(
                rng.next_f32() - 0.5,
                rng.next_f32() - 0.5,
                rng.next_f32() - 0.5,
            )
            .normalize();
            let ray = Ray::new(origin, d);
            let brute = all
                .iter()
                .enumerate()
                .filter_map(|(i, p)| {
                    p.intersect(&ray, 1e-4, f32::INFINITY)
                        .map(|t| (t, i as u32))
                })
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let found = bvh
                .intersect(&ray, 1e-4, f32::INFINITY)
                .map(|h| (h.t, h.primitive));
            assert_eq!(found, brute);
            assert_eq!(bvh.occluded(&ray, 1e-4, f32::INFINITY), brute.is_some());
            hits += brute.is_some() as u32;
        }
        assert!(hits > 200, "the test scene should be hit often, got {hits}");
    }

    #[test]
    fn empty_bvh_reports_no_hit() {
        let bvh = Bvh::build(Vec::new());
        let ray = Ray::new(Vec3::ZERO, Vec3::X);
        assert!(bvh.intersect(&ray, 0.0, f32::INFINITY).is_none());
        assert!(!bvh.occluded(&ray, 0.0, f32::INFINITY));
    }
}

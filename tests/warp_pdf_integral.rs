//! Every pdf of the warp table (`tests/support/warps.rs`) integrates to 1 (within 1e-3) over a
//! space larger than its support, by quadrature that does not know the warp's domain: a line
//! half again as wide as the region on each side (10⁶ midpoints), the plane square
//! `[−1, 1]²` (4000² midpoints) around the disk and the unit square, the unit square of
//! `(b₀, b₁)` around the triangle, and the whole sphere for every direction pdf (zero outside
//! its support), over every integral case of the table.

#[path = "support/warps.rs"]
mod warps;

use core::f64::consts::TAU;

use glam::{Vec2, Vec3};
use warps::{Map, Region, warps};

/// ∫ pdf over `[lo, hi]` by the midpoint rule with `n` steps (in f64).
fn integrate_line(pdf: impl Fn(f32) -> f32, lo: f64, hi: f64, n: usize) -> f64 {
    let h = (hi - lo) / n as f64;
    (0..n)
        .map(|i| pdf((lo + (i as f64 + 0.5) * h) as f32) as f64)
        .sum::<f64>()
        * h
}

/// ∫ pdf over the square [−1, 1]² by the midpoint rule on an `n × n` grid.
fn integrate_plane(pdf: impl Fn(Vec2) -> f32, n: usize) -> f64 {
    let h = 2.0 / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            let p = Vec2::new(
                (-1.0 + (i as f64 + 0.5) * h) as f32,
                (-1.0 + (j as f64 + 0.5) * h) as f32,
            );
            sum += pdf(p) as f64;
        }
    }
    sum * h * h
}

/// ∫ pdf over the barycentric triangle, as the unit square of `(b₀, b₁)` (`b₂ = 1 − b₀ − b₁`,
/// negative outside the triangle) on an `n × n` midpoint grid.
fn integrate_barycentric(pdf: impl Fn(Vec3) -> f32, n: usize) -> f64 {
    let h = 1.0 / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            let (b0, b1) = ((i as f64 + 0.5) * h, (j as f64 + 0.5) * h);
            sum += pdf(Vec3::new(b0 as f32, b1 as f32, (1.0 - b0 - b1) as f32)) as f64;
        }
    }
    sum * h * h
}

/// ∫ pdf dω over the whole sphere, with `z = 1 − 2v⁴` (dense near the +z pole, where
/// sharp lobes and narrow cones live) and `phi_steps` azimuths.
fn integrate_sphere(pdf: impl Fn(Vec3) -> f32, v_steps: usize, phi_steps: usize) -> f64 {
    let dv = 1.0 / v_steps as f64;
    let dphi = TAU / phi_steps as f64;
    let mut sum = 0.0;
    for i in 0..v_steps {
        let v = (i as f64 + 0.5) * dv;
        let one_minus_z = 2.0 * v * v * v * v;
        let z = 1.0 - one_minus_z;
        let r = (one_minus_z * (1.0 + z)).max(0.0).sqrt();
        let dz = 8.0 * v * v * v * dv;
        for j in 0..phi_steps {
            let (sin, cos) = ((j as f64 + 0.5) * dphi).sin_cos();
            let w = Vec3::new((r * cos) as f32, (r * sin) as f32, z as f32);
            sum += pdf(w) as f64 * dz * dphi;
        }
    }
    sum
}

/// ∫pdf of every integral case of the table's warps that `shape` accepts.
fn table_integrates_to_one(shape: impl Fn(&Map) -> bool) {
    for warp in warps().iter().filter(|w| shape(&w.map)) {
        for p in &warp.integral {
            let integral = match (&warp.map, (warp.region)(p)) {
                (Map::Line(t), Region::Interval(lo, hi)) => {
                    let margin = (hi as f64 - lo as f64) / 2.0;
                    let (lo, hi) = (lo as f64 - margin, hi as f64 + margin);
                    integrate_line(|x| (t.pdf)(p, x), lo, hi, 1_000_000)
                }
                (Map::Plane(t), _) => integrate_plane(|x| (t.pdf)(p, x), 4000),
                (Map::Space(t), Region::Triangle) => integrate_barycentric(|b| (t.pdf)(p, b), 4000),
                (Map::Space(t), _) => integrate_sphere(|w| (t.pdf)(p, w), 200_000, 8),
                (_, region) => panic!("{}: region {region:?}", warp.name),
            };
            let name = warp.label(p);
            assert!((integral - 1.0).abs() <= 1e-3, "{name}: ∫pdf = {integral}");
        }
    }
}

#[test]
fn line_pdfs_integrate_to_one_over_a_line_around_their_support() {
    table_integrates_to_one(|map| matches!(map, Map::Line(_)));
}

#[test]
fn plane_pdfs_integrate_to_one_over_the_plane() {
    table_integrates_to_one(|map| matches!(map, Map::Plane(_)));
}

#[test]
fn direction_pdfs_integrate_to_one_over_the_sphere_and_the_triangle_over_its_square() {
    table_integrates_to_one(|map| matches!(map, Map::Space(_)));
}

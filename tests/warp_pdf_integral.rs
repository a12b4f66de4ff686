//! Every warp's pdf integrates to 1 over its whole space (within 1e-3), by quadrature that
//! does not know the warp's domain: the plane square around the disk, the unit square
//! around the triangle, and the whole sphere for every direction pdf (zero outside its
//! support).

use core::f64::consts::TAU;

use glam::{Vec2, Vec3};
use vzorek::warp::*;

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

fn assert_unit_integral(name: &str, integral: f64) {
    assert!((integral - 1.0).abs() <= 1e-3, "{name}: ∫pdf = {integral}");
}

#[test]
fn disk_pdf_integrates_to_one_over_the_plane() {
    assert_unit_integral("disk", integrate_plane(pdf_uniform_disk, 4000));
}

#[test]
fn triangle_pdf_integrates_to_one_over_the_unit_square_of_barycentrics() {
    let n = 4000;
    let h = 1.0 / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            let (b0, b1) = ((i as f64 + 0.5) * h, (j as f64 + 0.5) * h);
            let b = Vec3::new(b0 as f32, b1 as f32, (1.0 - b0 - b1) as f32);
            sum += pdf_uniform_triangle(b) as f64;
        }
    }
    assert_unit_integral("triangle", sum * h * h);
}

#[test]
fn direction_pdfs_integrate_to_one_over_the_sphere() {
    let sphere = |pdf: &dyn Fn(Vec3) -> f32| integrate_sphere(pdf, 100_000, 8);
    assert_unit_integral("uniform sphere", sphere(&pdf_uniform_sphere));
    assert_unit_integral("uniform hemisphere", sphere(&pdf_uniform_hemisphere));
    assert_unit_integral("cosine hemisphere", sphere(&pdf_cosine_hemisphere));
    for n in [0.0f32, 1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6] {
        assert_unit_integral(&format!("phong {n}"), sphere(&|w| pdf_phong_lobe(w, n)));
    }
    for c in [-1.0f32, -0.5, 0.0, 0.5, 0.9, 0.99, 0.9999] {
        assert_unit_integral(&format!("cone {c}"), sphere(&|w| pdf_uniform_cone(w, c)));
    }
}

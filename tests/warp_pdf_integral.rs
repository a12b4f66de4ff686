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

/// ∫ pdf over `[lo, hi]` by the midpoint rule with `n` steps (in f64).
fn integrate_line(pdf: impl Fn(f32) -> f32, lo: f64, hi: f64, n: usize) -> f64 {
    let h = (hi - lo) / n as f64;
    (0..n)
        .map(|i| pdf((lo + (i as f64 + 0.5) * h) as f32) as f64)
        .sum::<f64>()
        * h
}

#[test]
fn one_dimensional_family_pdfs_integrate_to_one_over_a_line_around_their_support() {
    let n = 1_000_000;
    let line = |pdf: &dyn Fn(f32) -> f32, lo: f64, hi: f64| integrate_line(pdf, lo, hi, n);
    for (a, b) in [(1.0f32, 3.0f32), (0.0, 1.0), (7.0, 0.0), (f32::NAN, -1.0)] {
        let name = format!("linear({a}, {b})");
        assert_unit_integral(&name, line(&|x| pdf_linear(a, b, x), -1.0, 2.0));
    }
    for r in [1.0f32, 1.0e-3, 300.0] {
        let r64 = r as f64;
        let name = format!("tent {r}");
        assert_unit_integral(&name, line(&|x| pdf_tent(r, x), -2.0 * r64, 2.0 * r64));
    }
    for rate in [1.0f32, 0.02, 40.0] {
        let span = 40.0 / rate as f64;
        let name = format!("exponential {rate}");
        assert_unit_integral(&name, line(&|x| pdf_exponential(rate, x), -1.0, span));
        let x_max = 1.5 / rate;
        let name = format!("trimmed exponential {rate}");
        let pdf = |x| pdf_trimmed_exponential(rate, x_max, x);
        assert_unit_integral(&name, line(&pdf, -1.0, 2.0 * x_max as f64));
    }
    for (mean, sigma) in [(0.0f32, 1.0f32), (5.0, 0.1), (-2.0, 30.0)] {
        let (m, s) = (mean as f64, sigma as f64);
        let name = format!("normal({mean}, {sigma})");
        let pdf = |x| pdf_normal(mean, sigma, x);
        assert_unit_integral(&name, line(&pdf, m - 12.0 * s, m + 12.0 * s));
    }
    for s in [1.0f32, 0.01] {
        let s64 = s as f64;
        let name = format!("logistic {s}");
        assert_unit_integral(
            &name,
            line(&|x| pdf_logistic(s, x), -60.0 * s64, 60.0 * s64),
        );
    }
    for (s, a, b) in [
        (0.5f32, -1.0f32, 2.0f32),
        (1.0, 0.1, 0.2),
        (1.0, 60.0, 62.0),
    ] {
        let name = format!("trimmed logistic {s} [{a}, {b}]");
        let pdf = |x| pdf_trimmed_logistic(s, a, b, x);
        assert_unit_integral(&name, line(&pdf, a as f64 - 1.0, b as f64 + 1.0));
    }
    for (a, b) in [(0.0f32, 1.0f32), (-10.0, 10.0), (3.0, 2.0)] {
        let name = format!("smoothstep [{a}, {b}]");
        let pdf = |x| pdf_smoothstep(a, b, x);
        assert_unit_integral(&name, line(&pdf, -11.0, 11.0));
    }
    let name = "visible wavelengths";
    assert_unit_integral(name, line(&pdf_visible_wavelength, 300.0, 900.0));
}

#[test]
fn bilinear_pdf_integrates_to_one_over_the_plane() {
    for w in [[1.0f32, 2.0, 3.0, 4.0], [0.0, 0.0, 0.0, 1.0], [0.0; 4]] {
        // The plane square [−1, 1]² holds the unit square; the pdf is 0 outside it.
        let pdf = |p: Vec2| pdf_bilinear(w, p);
        assert_unit_integral(&format!("bilinear {w:?}"), integrate_plane(pdf, 4000));
    }
}

#[test]
fn phase_and_lobe_pdfs_integrate_to_one_over_the_sphere() {
    let sphere = |pdf: &dyn Fn(Vec3) -> f32| integrate_sphere(pdf, 200_000, 8);
    for g in [0.0f32, 0.5, -0.5, 0.9, -0.9, 0.99, 0.999, 1.0e-4] {
        let name = format!("Henyey–Greenstein {g}");
        assert_unit_integral(&name, sphere(&|w| pdf_henyey_greenstein(g, w.z)));
    }
    for kappa in [0.0f32, 1.0e-10, 1.0, 10.0, 1.0e3, 1.0e5, 1.0e6] {
        let name = format!("von Mises–Fisher {kappa}");
        assert_unit_integral(&name, sphere(&|w| pdf_von_mises_fisher(kappa, w)));
    }
}

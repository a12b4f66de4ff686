//! The deterministic albedo quadrature of the Phong lobe against an independent brute-force
//! rule, energy conservation over a grid of valid materials, and the table of the energy the
//! lobe's clipping at the horizon loses (printed with `--nocapture`).

use glam::Vec3;
use vzorek::brdf::{Phong, glossy_albedo, glossy_fraction_below_horizon};

/// Brute force in the lobe sampler's own coordinates, in f64: with `t = u₁^{1/(n+1)}` and
/// `φ = 2πu₂` the measure `(n+1)/(2π) tⁿ dω` is `du₁ du₂`, so
/// `G = (n+2)/(n+1) ∫∫ max(0, cos θ_i) du` and `B = ∫∫ [cos θ_i < 0] du`.
/// Midpoint rule on a `k × k` grid.
fn brute_force(exponent: f64, cos_o: f64, k: usize) -> (f64, f64) {
    let sin_o = (1.0 - cos_o * cos_o).max(0.0).sqrt();
    let (mut albedo, mut below) = (0.0, 0.0);
    for i in 0..k {
        let u1 = (i as f64 + 0.5) / k as f64;
        let t = u1.powf(1.0 / (exponent + 1.0));
        let sin_alpha = (1.0 - t * t).max(0.0).sqrt();
        for j in 0..k {
            let phi = std::f64::consts::TAU * (j as f64 + 0.5) / k as f64;
            let cos_i = t * cos_o + sin_alpha * sin_o * phi.cos();
            if cos_i > 0.0 {
                albedo += cos_i;
            } else {
                below += 1.0;
            }
        }
    }
    let cells = (k * k) as f64;
    (
        (exponent + 2.0) / (exponent + 1.0) * albedo / cells,
        below / cells,
    )
}

#[test]
fn quadrature_matches_brute_force_for_every_exponent_and_angle() {
    for exponent in [0.0f32, 1.0, 3.0, 10.0, 100.0, 1000.0] {
        for cos_o in [1.0f32, 0.95, 0.7, 0.3, 0.1, 0.01] {
            let (g, b) = brute_force(exponent as f64, cos_o as f64, 1500);
            let g_quad = glossy_albedo(exponent, cos_o) as f64;
            let b_quad = glossy_fraction_below_horizon(exponent, cos_o) as f64;
            assert!(
                (g - g_quad).abs() < 3e-5,
                "G({exponent}, {cos_o}): quadrature {g_quad}, brute force {g}"
            );
            // The midpoint rule on an indicator converges only like 1/k.
            assert!(
                (b - b_quad).abs() < 2e-4,
                "B({exponent}, {cos_o}): quadrature {b_quad}, brute force {b}"
            );
        }
    }
}

#[test]
fn quadrature_matches_the_closed_forms_of_the_uniform_lobe() {
    // n = 0: the lobe is the hemisphere around ω_r. Projected onto the tangent plane, its
    // part above the horizon is half the unit disk plus half an ellipse of axes 1 and cos θ_o,
    // so G = (1 + cos θ_o)/2; the part below is a lune of angle θ_o, so B = θ_o/π.
    for cos_o in [1.0f32, 0.9, 0.5, 0.2, 0.01, 1e-6] {
        let g = glossy_albedo(0.0, cos_o);
        let b = glossy_fraction_below_horizon(0.0, cos_o);
        assert!(
            (g - 0.5 * (1.0 + cos_o)).abs() < 1e-6,
            "G(0, {cos_o}) = {g}"
        );
        assert!(
            (b - cos_o.acos() / core::f32::consts::PI).abs() < 1e-6,
            "B(0, {cos_o}) = {b}"
        );
    }
}

#[test]
fn print_energy_table() {
    let degrees = [0.0f32, 30.0, 60.0, 80.0, 89.0, 89.9];
    for exponent in [0.0f32, 1.0, 10.0, 100.0, 1000.0, 1.0e6] {
        let g: Vec<String> = degrees
            .iter()
            .map(|d| format!("{:.4}", glossy_albedo(exponent, d.to_radians().cos())))
            .collect();
        let b: Vec<String> = degrees
            .iter()
            .map(|d| {
                format!(
                    "{:.3e}",
                    glossy_fraction_below_horizon(exponent, d.to_radians().cos())
                )
            })
            .collect();
        println!("n={exponent} G: {}  B: {}", g.join(" | "), b.join(" | "));
    }
}

/// Exponents from 0 to the maximum the lobe sampler supports.
const EXPONENTS: [f32; 14] = [
    0.0, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 100.0, 1000.0, 1.0e4, 1.0e5, 1.0e6, 1.0e7,
];

fn cosines() -> impl Iterator<Item = f32> {
    (0..=60)
        .map(|i| (i as f32 / 60.0 * 90.0).to_radians().cos())
        .chain([1e-3, 1e-5, 1e-7, f32::MIN_POSITIVE])
}

#[test]
fn albedo_never_exceeds_one_for_any_valid_material() {
    // ρ_d + ρ_s = 1 (the extreme case) and below, every exponent, 65 angles down to grazing.
    for exponent in EXPONENTS {
        for step in 0..=10 {
            let d = step as f32 / 10.0;
            for s in [1.0 - d, 0.5 * (1.0 - d)] {
                let p = Phong::new(Vec3::splat(d), Vec3::splat(s), exponent).unwrap();
                for cos_o in cosines() {
                    let wo = Vec3::new((1.0 - cos_o * cos_o).max(0.0).sqrt(), 0.0, cos_o);
                    let albedo = p.albedo(wo, Vec3::Z);
                    assert!(
                        albedo.is_finite()
                            && albedo.max_element() <= 1.0
                            && albedo.min_element() >= 0.0,
                        "ρ_d = {d}, ρ_s = {s}, n = {exponent}, cos θ_o = {cos_o}: albedo {albedo}"
                    );
                }
            }
        }
    }
}

#[test]
fn glossy_albedo_lies_between_the_mirror_limit_and_one() {
    // Clipping only removes the negative-cosine part of the lobe, whose signed integral is
    // cos θ_o, so cos θ_o ≤ G ≤ 1, with G = 1 exactly at normal incidence.
    for exponent in EXPONENTS {
        assert_eq!(glossy_albedo(exponent, 1.0), 1.0);
        for cos_o in cosines() {
            let g = glossy_albedo(exponent, cos_o);
            let b = glossy_fraction_below_horizon(exponent, cos_o);
            assert!(
                g <= 1.0 && g >= cos_o - 1e-6,
                "G({exponent}, {cos_o}) = {g}"
            );
            assert!(
                (0.0..=0.5 + 1e-6).contains(&b),
                "B({exponent}, {cos_o}) = {b}"
            );
        }
    }
}

#[test]
fn albedo_functions_accept_any_input() {
    for exponent in [f32::NAN, -1.0, f32::INFINITY, f32::MAX, 0.0] {
        for cos_o in [f32::NAN, -1.0, 0.0, -0.0, 2.0, f32::INFINITY, 1e-30] {
            let g = glossy_albedo(exponent, cos_o);
            let b = glossy_fraction_below_horizon(exponent, cos_o);
            assert!(
                (0.0..=1.0).contains(&g) && (0.0..=0.5 + 1e-6).contains(&b),
                "{exponent} {cos_o}: {g} {b}"
            );
        }
    }
}

//! Regression tests for the problems found in the review of the finished modules: each test
//! failed before its fix. Two of them (the `CdfInversion` midpoint and the `EnvMap` pixel
//! edges) were found and fixed on `main` in parallel (commit ce40115); the review branch
//! keeps `main`'s fixes and these tests as a second check on them.

use glam::{Vec2, Vec3};
use vzorek::brdf::{Phong, Selection};
use vzorek::chi2::pearson_test;
use vzorek::continuous::{CdfInversion, RejectionSampler};
use vzorek::distribution::EnvMap;
use vzorek::frame::Frame;
use vzorek::warp::{
    invert_cosine_hemisphere, invert_phong_lobe, invert_uniform_cone, invert_uniform_hemisphere,
    invert_uniform_sphere,
};

/// A CDF on `[1e308, f64::MAX]` that Newton cannot use (its `pdf` is NaN), so every step
/// bisects: `lo + hi` overflows there.
#[test]
fn cdf_inversion_bisection_stays_inside_an_interval_whose_bounds_sum_overflows() {
    let (a, b) = (1.0e308, f64::MAX);
    let inversion = CdfInversion::new(a, b).unwrap();
    let cdf = |x: f64| {
        let t = (x - a) / (b - a);
        t * t * t
    };
    for u in [0.0, 0.1, 0.5, 0.9, 0.999] {
        let s = inversion.sample(u, cdf, |_| f64::NAN);
        assert!(s.x.is_finite() && (a..=b).contains(&s.x), "u = {u}: {s:?}");
    }
}

/// A proposal box whose area underflows to 0 in `f32` made `expected_efficiency(0)` NaN
/// (0/0); one whose area overflows made `expected_efficiency(∞)` NaN (∞/∞).
#[test]
fn rejection_expected_efficiency_is_never_nan_for_a_box_area_that_underflows_or_overflows() {
    let tiny = RejectionSampler::new(0.0, 1.0e-30, 1.0e-30, 4).unwrap();
    assert_eq!(tiny.box_area(), 0.0);
    let e = tiny.expected_efficiency(0.0);
    assert_eq!(e, 0.0, "0 mass under the density: efficiency 0, got {e}");
    let huge = RejectionSampler::new(0.0, f32::MAX, f32::MAX, 4).unwrap();
    assert_eq!(huge.box_area(), f32::INFINITY);
    let e = huge.expected_efficiency(1.0);
    assert_eq!(
        e, 0.0,
        "finite mass under an infinite box: efficiency 0, got {e}"
    );
    // Already-valid inputs keep their value: area / box_area in f32.
    let unit = RejectionSampler::new(-1.0, 1.0, 1.5, 8).unwrap();
    assert_eq!(unit.expected_efficiency(1.0), 1.0 / 3.0);
}

/// Largest deviation of a frame from orthonormality.
fn orthonormality_error(f: &Frame) -> f32 {
    let lengths = [f.x.length(), f.y.length(), f.z.length()].map(|l| (l - 1.0).abs());
    let dots = [f.x.dot(f.y), f.y.dot(f.z), f.z.dot(f.x)].map(f32::abs);
    lengths.into_iter().chain(dots).fold(0.0, f32::max)
}

/// `|n|²` underflows to 0 (components below ~10⁻¹⁹) or overflows to ∞ (above ~10¹⁹) for
/// perfectly good directions; `from_normal` returned the identity frame for them instead of
/// a frame around `n` (its docs promise the identity only for zero or non-finite `n`).
#[test]
fn frame_from_a_tiny_or_huge_finite_normal_points_along_it() {
    assert_eq!(Frame::from_normal(Vec3::new(1e-30, 0.0, 0.0)).z, Vec3::X);
    assert_eq!(Frame::from_normal(Vec3::new(0.0, 0.0, -1e25)).z, -Vec3::Z);
    assert_eq!(
        Frame::from_normal(Vec3::new(0.0, f32::MIN_POSITIVE / 8.0, 0.0)).z,
        Vec3::Y
    );
    let diagonal = Frame::from_normal(Vec3::new(f32::MAX, f32::MAX, 0.0)).z;
    assert!((diagonal - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
}

/// `|n|²` is subnormal for `n = (3, 1, ½) · s` with `s ≤ 3·10⁻²¹`, so it has lost digits:
/// `from_normal` returned a `z` of length ≠ 1 (`|z| = 0.99998` at `s = 10⁻²¹`, `1.001` at
/// `10⁻²²`, `0.97` at `3·10⁻²³`) and tangents that were not orthogonal to it.
#[test]
fn frame_from_a_normal_with_a_subnormal_squared_length_is_orthonormal() {
    for s in [3e-21, 1e-21, 3e-22, 1e-22, 3e-23] {
        let n = Vec3::new(3.0, 1.0, 0.5) * s;
        let f = Frame::from_normal(n);
        assert!(orthonormality_error(&f) <= 1e-6, "{n}: {f:?}");
        assert!(
            (f.z - Vec3::new(3.0, 1.0, 0.5).normalize()).length() < 1e-6,
            "{n}: {f:?}"
        );
    }
}

/// The warps normalize their `w` first; a huge or tiny finite `w` was taken as degenerate
/// and inverted to `(0, 0)`.
#[test]
fn warp_inverses_of_huge_and_tiny_directions_match_the_unit_direction() {
    // Powers of two, so that `w · scale` is exact and the unit direction is bit for bit `w`'s.
    for scale in [
        2f32.powi(-100),
        2f32.powi(-66),
        2f32.powi(66),
        2f32.powi(100),
    ] {
        let w = Vec3::new(-0.6, 0.0, 0.8);
        assert_eq!(
            invert_uniform_sphere(w * scale),
            invert_uniform_sphere(w),
            "{scale}"
        );
        assert_eq!(
            invert_uniform_hemisphere(w * scale),
            invert_uniform_hemisphere(w),
            "{scale}"
        );
        assert_eq!(
            invert_cosine_hemisphere(w * scale),
            invert_cosine_hemisphere(w),
            "{scale}"
        );
        assert_eq!(
            invert_phong_lobe(w * scale, 5.0),
            invert_phong_lobe(w, 5.0),
            "{scale}"
        );
        assert_eq!(
            invert_uniform_cone(w * scale, 0.5),
            invert_uniform_cone(w, 0.5),
            "{scale}"
        );
    }
}

/// `Phong` normalizes `n` (and `wo`, `wi` off unit length); `n = 10²⁰ · z` made every call
/// return 0 as if the normal were degenerate.
#[test]
fn phong_with_a_huge_or_tiny_normal_or_direction_matches_the_unit_one() {
    let p = Phong::new(Vec3::splat(0.4), Vec3::splat(0.5), 20.0).unwrap();
    let (wo, wi) = (
        Vec3::new(0.6, 0.0, 0.8),
        Vec3::new(-0.5, 0.1, 0.86).normalize(),
    );
    let reference = p.eval(wo, wi, Vec3::Z);
    let reference_pdf = p.pdf(wo, wi, Vec3::Z, Selection::Reflectance);
    assert!(reference.x > 0.0 && reference_pdf > 0.0);
    let close = |a: Vec3| (a - reference).abs().max_element() <= 1e-5 * reference.max_element();
    for scale in [1e-30, 1e-20, 1e20, 1e30] {
        assert_eq!(p.eval(wo, wi, Vec3::Z * scale), reference, "n × {scale}");
        // `wo` and `wi` are used as given at unit length and normalized otherwise, so the
        // scaled ones may differ from them in the last bit.
        assert!(close(p.eval(wo * scale, wi, Vec3::Z)), "wo × {scale}");
        assert!(close(p.eval(wo, wi * scale, Vec3::Z)), "wi × {scale}");
        let pdf = p.pdf(wo, wi, Vec3::Z * scale, Selection::Reflectance);
        assert_eq!(pdf, reference_pdf, "n × {scale}");
        assert!(
            p.sample(
                wo,
                Vec3::Z * scale,
                0.3,
                Vec2::splat(0.4),
                Selection::Reflectance
            )
            .is_some()
        );
    }
}

/// Cells with zero expected (and zero observed) count are allowed; with `min_expected = 0`
/// each one was closed as a pooled cell of its own, and its term `0²/0` made the statistic
/// and the p-value NaN.
#[test]
fn pearson_test_with_min_expected_zero_ignores_empty_zero_expectation_cells() {
    let observed = [0.0, 10.0, 12.0, 0.0];
    let expected = [0.0, 11.0, 11.0, 0.0];
    let mut scratch = [0usize; 4];
    let outcome = pearson_test(&observed, &expected, 0.0, &mut scratch).unwrap();
    assert_eq!(outcome.degrees_of_freedom, 1);
    assert!(
        (outcome.statistic - 2.0 / 11.0).abs() < 1e-12,
        "{outcome:?}"
    );
    assert!(
        outcome.p_value > 0.5 && outcome.p_value <= 1.0,
        "{outcome:?}"
    );
}

/// A sample whose reused fraction is 0 lies on its pixel's top edge (or at the pole), and the
/// `f32` rounding of that direction put it in the neighbouring pixel: `pdf(s.direction)` was
/// 0 for a direction `sample` had just returned with `pdf > 0` (e.g. 1 × 5 map, pixel (0, 1)
/// lit, `u = (0, 0)`: `z = cos(π/5)` rounds up into row 0; 4 × 3 map, pixel (1, 0) lit:
/// `z = 1` is the pole, which looks up column 0). Stratified and QMC inputs hit these edges
/// on every pass.
#[test]
fn env_map_samples_on_pixel_edges_look_up_their_own_pixel_and_pdf() {
    for (width, height) in [(2, 2), (4, 3), (8, 6), (1, 5), (3, 7)] {
        let mut luminance = vec![0.0f32; width * height];
        for lit in 0..width * height {
            luminance.fill(0.0);
            luminance[lit] = 1.0;
            let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
            for k in 0..64 {
                let u = Vec2::new((k % 8) as f32 / 8.0, (k / 8) as f32 / 8.0);
                let s = env.sample(u);
                let context = format!("{width}×{height}, pixel {lit} lit, u = {u}: {s:?}");
                assert_eq!(env.pixel(s.direction), Some(s.pixel), "{context}");
                assert_eq!(env.pdf(s.direction), s.pdf, "{context}");
                assert!((s.direction.length() - 1.0).abs() < 1e-6, "{context}");
            }
        }
    }
}

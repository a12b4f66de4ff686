#![cfg(feature = "alloc")]
//! Every input a fuzz target (`fuzz/`), a property test or a code review found to break a
//! documented invariant, as a deterministic test. Each says what found it, and what was wrong.

use glam::{UVec2, Vec2, Vec3};
use vzorek::brdf::{Phong, Selection};
use vzorek::chi2::pearson_test;
use vzorek::continuous::{CdfInversion, RejectionSampler};
use vzorek::distribution::EnvMap;
use vzorek::frame::Frame;
use vzorek::warp::{
    invert_cosine_hemisphere, invert_phong_lobe, invert_uniform_cone, invert_uniform_hemisphere,
    invert_uniform_sphere,
};

/// Found by `fuzz/fuzz_targets/envmap.rs` (input: a 2-row map, u.y = 0). At u.y = 0 in the
/// top row the sampler returns the exact pole (0, 0, 1), where φ = atan2(0, 0) = 0, so the
/// lookup lands in column 0 whatever column was sampled: a dark column 0 gives `pdf() = 0`
/// for a direction that `sample` returned with a positive pdf. u = 0 is the first point of
/// every Halton, Hammersley and Sobol sequence.
#[test]
fn envmap_sample_at_the_north_pole_looks_up_the_pixel_it_came_from() {
    let env = EnvMap::from_luminance(4, 1, &[0.0, 1.0, 0.0, 0.0]).unwrap();
    let s = env.sample(Vec2::new(0.0, 0.0));
    assert_eq!(s.pixel, UVec2::new(1, 0));
    assert_eq!(env.pixel(s.direction), Some(s.pixel), "{s:?}");
    assert_eq!(env.pdf(s.direction), s.pdf, "{s:?}");
}

/// Found by `fuzz/fuzz_targets/envmap.rs`. At the far edge of a column (reused fraction
/// within ~10⁻⁵ of 1), φ is computed in f64 but the direction is rounded to f32, and its
/// azimuth lands in the next column: `pixel()` and `pdf()` then disagree with the sample
/// (here the next column is dark, so `pdf() = 0`).
#[test]
fn envmap_sample_at_a_column_edge_looks_up_the_pixel_it_came_from() {
    let env = EnvMap::from_luminance(3, 1, &[1.0, 0.0, 0.0]).unwrap();
    let s = env.sample_bits(UVec2::new(4_294_967_283, 1_073_861_500));
    assert_eq!(s.pixel, UVec2::new(0, 0));
    assert_eq!(env.pixel(s.direction), Some(s.pixel), "{s:?}");
    assert_eq!(env.pdf(s.direction), s.pdf, "{s:?}");
}

/// Found by `fuzz/fuzz_targets/continuous.rs` (inputs: a = −f64::MAX with b = 10³⁰⁰, and
/// with b = f64::MIN_POSITIVE; a staircase CDF with its numerical derivative, u = 0 and
/// u = 2⁻³²). `CdfInversion::new` accepts any finite a < b, but the linear first guess
/// `a + u (b − a)` overflows when `b − a` does, and the bisection midpoint `0.5 (lo + hi)`
/// overflows when lo and hi are both below −f64::MAX/2: the sample is −∞, outside [a, b]
/// (documented: "The sample, always in `[a, b]`").
#[test]
fn cdf_inversion_stays_inside_huge_intervals() {
    for (a, b) in [
        (-f64::MAX, 1.0e300),
        (-f64::MAX, f64::MIN_POSITIVE),
        (-1e308, f64::MAX),
    ] {
        let position = |x: f64| ((x / 2.0 - a / 2.0) / (b / 2.0 - a / 2.0)).clamp(0.0, 1.0);
        let staircase = |x: f64| (position(x) * 4.0).floor() + position(x) * 1e-9;
        let derivative = |x: f64| {
            let h = (b / 2.0 - a / 2.0) * 1e-7;
            (staircase(x + h) - staircase(x - h)) / (2.0 * h)
        };
        let Ok(inversion) = CdfInversion::new(a, b) else {
            continue; // Rejecting an interval whose width overflows would be a fix too.
        };
        for u in [0.0, 2.0f64.powi(-32), 0.25, 0.5, 0.75, 0.999] {
            let s = inversion.sample(u, staircase, derivative);
            assert!(
                a <= s.x && s.x <= b,
                "[{a:e}, {b:e}], u = {u:e}: x = {:e}",
                s.x
            );
        }
    }
}

/// Found by `fuzz/fuzz_targets/phong_brdf.rs` (input: ρ_d = 0, ρ_s = (0, 0, 2⁻¹²⁶), n = 0,
/// u_select = 0, u = (1, 0), Russian roulette). A valid material with a tiny specular reflectance gives
/// a glossy sample with a subnormal pdf (c_s = max ρ_s); `BrdfSample::weight` computes
/// `value · (cos θ / pdf)`, whose quotient overflows to +∞, so the weight is ∞ · 0 = NaN in
/// the channels where ρ_s = 0 (and ∞ elsewhere) instead of the finite `value · cos / pdf`.
#[test]
fn phong_sample_weight_is_finite_for_a_tiny_specular_reflectance() {
    let phong = Phong::new(
        glam::Vec3::ZERO,
        glam::Vec3::new(0.0, 0.0, f32::MIN_POSITIVE),
        0.0,
    )
    .unwrap();
    for selection in [Selection::Reflectance, Selection::ReflectanceWithAbsorption] {
        let Some(s) = phong.sample(
            glam::Vec3::Z,
            glam::Vec3::Z,
            0.0,
            Vec2::new(1.0, 0.0),
            selection,
        ) else {
            continue;
        };
        assert!(
            s.pdf > 0.0 && s.pdf.is_finite() && s.value.is_finite(),
            "{s:?}"
        );
        assert!(
            s.weight().is_finite(),
            "weight {} of {s:?} ({selection:?})",
            s.weight()
        );
    }
}

/// Found by the C ABI's error test (`capi/tests/errors.c`, through the `malloc` interposer,
/// which caught the panic message being formatted): a borrowed buffer *larger* than
/// `storage_words_2d` made the 2D build walk conditional rows past the last one and index
/// the weights out of bounds. Callers size one buffer for the largest map and reuse it.
#[test]
fn discrete2d_and_envmap_accept_storage_larger_than_needed() {
    use vzorek::distribution::{Discrete1D, Discrete2D, storage_words, storage_words_2d};
    let weights = [1.0f32, 2.0, 3.0, 4.0, 0.0, 6.0];
    let mut big = [0u32; 64];
    let mut exact = [0u32; storage_words_2d(3, 2)];
    let d = Discrete2D::new_in(3, 2, &weights, &mut big[..]).unwrap();
    let e = Discrete2D::new_in(3, 2, &weights, &mut exact[..]).unwrap();
    for x in [0u32, 0x4000_0000, 0x9e37_79b9, u32::MAX] {
        let u = UVec2::new(x, x.rotate_left(7));
        assert_eq!(d.sample_bits(u), e.sample_bits(u));
    }
    let mut big = [0u32; 64];
    let env = EnvMap::new_in(3, 2, &weights, &mut big[..]).unwrap();
    assert!(env.sample(Vec2::new(0.3, 0.7)).pdf > 0.0);
    let mut big = [0u32; 64];
    let d1 = Discrete1D::new_in(&weights, &mut big[..]).unwrap();
    let mut exact = [0u32; storage_words(6)];
    let e1 = Discrete1D::new_in(&weights, &mut exact[..]).unwrap();
    assert_eq!(d1.sample_bits(0x8000_0000), e1.sample_bits(0x8000_0000));
}

/// Found by `fuzz/fuzz_targets/sampler.rs` (input: `samples_per_pixel` above 2³¹). Then
/// `M = ⌈log₂ spp⌉ = 32`, and the mask of the in-pixel index bits, `!(u32::MAX >> M)`,
/// shifted by the full width: a panic with overflow checks, and without them the mask was
/// empty, so every sample of a pixel was the same point. With `M = 32` a pixel is its own
/// tile and the pattern is a padded Owen-scrambled Sobol: its first four samples are a
/// (0, 2, 2)-net, one in each quadrant.
#[test]
fn zsobol_with_more_than_2_pow_31_samples_per_pixel_keeps_the_index_bits() {
    use vzorek::sampler::{SampleKey, SamplePattern, ZSobolPattern};
    for spp in [(1u32 << 31) + 1, u32::MAX] {
        let pattern = ZSobolPattern::new(spp, 7).unwrap();
        let mut quadrants = [0; 4];
        for index in 0..4 {
            let bits = pattern.sample_2d_bits(SampleKey::new(UVec2::new(3, 5), index, 0));
            quadrants[(bits.y >> 31) as usize * 2 + (bits.x >> 31) as usize] += 1;
        }
        assert_eq!(quadrants, [1; 4], "spp {spp}");
    }
}

/// Found by `fuzz/fuzz_targets/microfacet_ggx.rs` (input: αx = 10⁻⁴, αy = 1, `wo` =
/// (0, 0, 9.4·10⁻³⁸)). The density took `wo` unnormalised, and `2 (wo·h) D(h)` underflowed
/// to 0 before the division by `wo_z + |S wo|`: a zero density for a normal the sampler had
/// just returned. A `wo` whose `wo_z + |S wo|` is outside [10⁻⁸, 10¹⁸] is normalised first now.
#[test]
fn ggx_visible_normal_density_of_a_tiny_wo_does_not_underflow() {
    use vzorek::microfacet::Ggx;
    let ggx = Ggx::new(1.0e-4, 1.0).unwrap();
    let u = Vec2::new(0.0, 0.99999994);
    for wo in [Vec3::new(0.0, 0.0, 9.403955e-38), Vec3::new(0.0, 0.0, 1.0)] {
        let h = ggx.sample_visible_normal(wo, u);
        let pdf = ggx.pdf_visible_normal(wo, h);
        let reference = ggx.pdf_visible_normal(Vec3::Z, h);
        assert!(
            pdf > 0.0 && pdf.is_finite(),
            "pdf {pdf} of h = {h} for wo = {wo}"
        );
        assert!(
            (pdf / reference - 1.0).abs() < 1e-5,
            "pdf {pdf} vs {reference} for wo = {wo}"
        );
    }
}

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by the code review of the finished modules (first session); failed before its fix.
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

/// Found by `fuzz/fuzz_targets/warp_spherical.rs` (a rectangle with coordinates near 1.6·10¹⁹).
/// The map's `d² = x² + z₀²` overflowed to infinity, the height `y` became `0 · ∞ = NaN`, and
/// the sampler declined while `pdf_spherical_rectangle` still gave `1/Ω`. Rectangles with a
/// coordinate past `SPHERICAL_RECTANGLE_MAX_COORDINATE` are declined by both now.
#[test]
fn spherical_rectangle_far_away_declines_in_sample_and_pdf_alike() {
    use glam::Vec3;
    use vzorek::warp::{pdf_spherical_rectangle, sample_spherical_rectangle};
    let corner = Vec3::new(1.7976645e19, 1.6095688e19, 1.6095688e19);
    let ex = Vec3::new(0.0, 1.6095688e19, -5.0789036e-11);
    let ey = Vec3::new(3929611300000000.0, -5.0789036e-11, -1.6095688e19);
    for u in [Vec2::ZERO, Vec2::splat(0.5), Vec2::ONE] {
        let pdf = pdf_spherical_rectangle(corner, ex, ey);
        match sample_spherical_rectangle(corner, ex, ey, u) {
            Some(s) => assert_eq!(s.pdf, pdf, "u = {u}"),
            None => assert_eq!(pdf, 0.0, "declined but pdf {pdf} at u = {u}"),
        }
    }
    // The same rectangle scaled into range still samples.
    let scale = 1.0e-18;
    let s = sample_spherical_rectangle(corner * scale, ex * scale, ey * scale, Vec2::splat(0.5));
    assert!(
        s.is_some_and(|s| s.pdf == pdf_spherical_rectangle(corner * scale, ex * scale, ey * scale))
    );
}

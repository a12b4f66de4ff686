#![cfg(feature = "alloc")]
//! Every input a fuzz target (`fuzz/`) or a property test found to break a documented
//! invariant, as a deterministic test. Each names the target that found it.

use glam::{UVec2, Vec2};
use vzorek::distribution::EnvMap;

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
    use vzorek::continuous::CdfInversion;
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
    use vzorek::brdf::{Phong, Selection};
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
    use glam::Vec3;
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

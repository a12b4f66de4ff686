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

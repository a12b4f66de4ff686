//! GGX's visible-normal samplers (full and bounded) with their densities and inverses, and the
//! rough conductor built on them: α anywhere (→ 0, huge, invalid), `wo` anywhere (at and below
//! the horizon, zero, NaN), `u` anywhere.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::Vec3;
use libfuzzer_sys::fuzz_target;
use vzorek::brdf::{Fresnel, RoughConductor};
use vzorek::microfacet::{GGX_ALPHA_MAX, GGX_ALPHA_MIN, Ggx};
use vzorek_fuzz::{
    any_direction, any_f32, any_vec2, assert_finite, assert_positive_density,
    assert_unit_interval, assert_unit_length, unit_vec2,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

/// A roughness: any float, or one spread over the whole valid range (2^(e/4) within it), or
/// its ends.
fn any_alpha(u: &mut Unstructured) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 => any_f32(u)?,
        1 => [GGX_ALPHA_MIN, GGX_ALPHA_MAX, 1.0][u.choose_index(3)?],
        _ => libm::exp2f(f32::from(u.int_in_range(-53i8..=26)?) / 4.0),
    })
}

fn run(u: &mut Unstructured) -> Result<()> {
    let (ax, ay) = (any_alpha(u)?, any_alpha(u)?);
    let valid = (GGX_ALPHA_MIN..=GGX_ALPHA_MAX).contains(&ax)
        && (GGX_ALPHA_MIN..=GGX_ALPHA_MAX).contains(&ay);
    let Ok(ggx) = Ggx::new(ax, ay) else {
        assert!(!valid, "Ggx::new({ax}, {ay}) rejected a valid roughness");
        return Ok(());
    };
    assert!(valid, "Ggx::new({ax}, {ay}) accepted an invalid roughness");
    let (wo, any_u, unit_u, any_w) = (any_direction(u)?, any_vec2(u)?, unit_vec2(u)?, any_direction(u)?);
    let input = (ax, ay, wo, any_u);

    for (name, h) in [
        ("VNDF", ggx.sample_visible_normal(wo, any_u)),
        ("bounded VNDF", ggx.sample_visible_normal_bounded(wo, any_u)),
    ] {
        assert_unit_length(h, 2.0e-6, name, &input);
        assert!(h.z > 0.0, "{name}: h = {h} below the surface for {input:?}");
    }
    let h = ggx.sample_visible_normal(wo, any_u);
    assert_positive_density(ggx.pdf_visible_normal(wo, h), "pdf_visible_normal", &(input, h));
    let hb = ggx.sample_visible_normal_bounded(wo, any_u);
    assert_positive_density(ggx.pdf_visible_normal_bounded(wo, hb), "pdf_visible_normal_bounded", &(input, hb));

    // Every density and inverse accepts any vector.
    for pdf in [
        ggx.pdf_visible_normal(wo, any_w),
        ggx.pdf_visible_normal_bounded(wo, any_w),
        ggx.pdf_reflection_bounded(wo, any_w),
        ggx.d(any_w),
        ggx.g1(any_w),
        ggx.g2_height_correlated(wo, any_w),
        ggx.g2_separable(wo, any_w),
    ] {
        assert_finite(pdf, "GGX function", &(input, any_w));
        assert!(pdf >= 0.0, "negative GGX value {pdf} for {:?}", (input, any_w));
    }
    assert!(!ggx.lambda(any_w).is_nan());
    for back in [ggx.invert_visible_normal(wo, any_w), ggx.invert_visible_normal_bounded(wo, any_w)] {
        assert_unit_interval(back.x, "invert", &(input, any_w));
        assert_unit_interval(back.y, "invert", &(input, any_w));
    }

    // Round trip for an ordinary view (above 1° from the horizon) and u away from the seam
    // φ = 0, the cap's pole (u₂ = 0, where φ is lost) and its rim, at moderate roughness
    // where f32 resolves the map.
    let ordinary = wo.is_finite() && wo.z > 0.02 * wo.length() && (0.01..=10.0).contains(&ax) && (0.01..=10.0).contains(&ay);
    if ordinary && (1e-3..0.999).contains(&unit_u.x) && (1e-3..0.99).contains(&unit_u.y) {
        let h = ggx.sample_visible_normal(wo, unit_u);
        let back = ggx.invert_visible_normal(wo, h);
        assert!((back - unit_u).abs().max_element() < 2e-3, "VNDF round trip {unit_u} -> {h} -> {back} for {input:?}");
    }

    // The rough conductor: sample, pdf and eval agree.
    let fresnel = [Fresnel::Off, Fresnel::Schlick { f0: Vec3::splat(0.5) }][usize::from(u.arbitrary::<bool>()?)];
    if let Ok(brdf) = RoughConductor::new(ax, ay, Vec3::splat(0.9), fresnel)
        && let Some(at) = brdf.at(wo, any_w)
        && let Some(s) = at.sample(any_u)
    {
        assert_positive_density(s.pdf, "rough conductor pdf", &(input, any_w));
        assert_eq!(s.pdf, at.pdf(s.wi));
        assert_eq!(s.value, at.eval(s.wi));
        assert!(s.value.is_finite() && s.weight().is_finite());
    }
    Ok(())
}

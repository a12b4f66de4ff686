//! The uniform sphere, the uniform cone (any cos θ_max) and the uniform cap (any height
//! 1 − cos θ_max, down to 10⁻³⁰ and below): sample / pdf / invert.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{Vec2, Vec3};
use libfuzzer_sys::fuzz_target;
use vzorek::warp::*;
use vzorek_fuzz::{
    DirectionWarp, any_direction, any_f32, any_vec2, check_direction_warp, unit_vec2,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    let (any_u, unit_u, any_w) = (any_vec2(u)?, unit_vec2(u)?, any_direction(u)?);
    check_direction_warp(
        &DirectionWarp {
            name: "uniform sphere",
            sample: &sample_uniform_sphere,
            pdf: &pdf_uniform_sphere,
            invert: &invert_uniform_sphere,
            in_domain: &|_| true,
            // Both poles lose φ.
            invertible_at: &|u: Vec2| (1.0e-4..=1.0 - 1.0e-4).contains(&u.x),
            periodic: [false, true],
        },
        any_u,
        unit_u,
        any_w,
    );

    let cos_theta_max = match u.int_in_range(0u8..=2)? {
        0 => any_f32(u)?,
        _ => 1.0 - 2.0 * vzorek::fixed::to_f32(u.arbitrary()?),
    };
    // The cap the sampler uses: cos θ_max clamped into [−1, 1] (NaN → the hemisphere would
    // also do; the docs say "any"); directions must satisfy pdf > 0, which is the check.
    let sample = |u: Vec2| sample_uniform_cone(u, cos_theta_max);
    let pdf = |w: Vec3| pdf_uniform_cone(w, cos_theta_max);
    let invert = |w: Vec3| invert_uniform_cone(w, cos_theta_max);
    let in_cap = |w: Vec3| pdf_uniform_cone(w, cos_theta_max) > 0.0;
    check_direction_warp(
        &DirectionWarp {
            name: "uniform cone",
            sample: &sample,
            pdf: &pdf,
            invert: &invert,
            in_domain: &in_cap,
            // The apex (u₁ → 0) loses φ.
            invertible_at: &|u: Vec2| u.x >= 1.0e-4,
            periodic: [false, true],
        },
        any_u,
        unit_u,
        any_w,
    );
    // The cap by its height: any f32 (clamped into [2⁻⁹⁰, 2], NaN → 2), or a tiny positive
    // one (10⁻³⁰ … 1, log-uniform), where the cone by cos θ_max could not go.
    let height = match u.int_in_range(0u8..=2)? {
        0 => any_f32(u)?,
        _ => libm::exp10f(-30.0 * vzorek::fixed::to_f32(u.arbitrary()?)),
    };
    let sample = |u: Vec2| sample_uniform_cap(u, height);
    let pdf = |w: Vec3| pdf_uniform_cap(w, height);
    let invert = |w: Vec3| invert_uniform_cap(w, height);
    let in_cap = |w: Vec3| pdf_uniform_cap(w, height) > 0.0;
    check_direction_warp(
        &DirectionWarp {
            name: "uniform cap",
            sample: &sample,
            pdf: &pdf,
            invert: &invert,
            in_domain: &in_cap,
            invertible_at: &|u: Vec2| u.x >= 1.0e-4,
            periodic: [false, true],
        },
        any_u,
        unit_u,
        any_w,
    );
    Ok(())
}

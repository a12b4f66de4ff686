//! The hemisphere warps (uniform, cosine-weighted by the concentric disk, cosine-weighted by
//! the lecture's polar map): sample / pdf / invert for any input.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::Vec2;
use libfuzzer_sys::fuzz_target;
use vzorek::warp::*;
use vzorek_fuzz::{DirectionWarp, any_direction, any_vec2, check_direction_warp, unit_vec2};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    let (any_u, unit_u, any_w) = (any_vec2(u)?, unit_vec2(u)?, any_direction(u)?);
    // The upper hemisphere, tangent plane excluded (pbrt-v4 #313).
    let upper = |w: glam::Vec3| w.z > 0.0;
    check_direction_warp(
        &DirectionWarp {
            name: "uniform hemisphere",
            sample: &sample_uniform_hemisphere,
            pdf: &pdf_uniform_hemisphere,
            invert: &invert_uniform_hemisphere,
            in_domain: &upper,
            // φ is lost at the pole, u₁ = 1 − cos θ → 0.
            invertible_at: &|u: Vec2| u.x >= 1.0e-4,
            periodic: [false, true],
        },
        any_u,
        unit_u,
        any_w,
    );
    check_direction_warp(
        &DirectionWarp {
            name: "cosine hemisphere (concentric)",
            sample: &sample_cosine_hemisphere,
            pdf: &pdf_cosine_hemisphere,
            invert: &invert_cosine_hemisphere,
            in_domain: &upper,
            // The disk's centre, u = (½, ½), is the pole; its rim, the horizon, where
            // z = √(1 − r²) amplifies the rounding of r.
            invertible_at: &|u: Vec2| {
                let r = (2.0 * u - Vec2::ONE).abs().max_element();
                (1.0e-3..=1.0 - 1.0e-3).contains(&r)
            },
            periodic: [false, false],
        },
        any_u,
        unit_u,
        any_w,
    );
    check_direction_warp(
        &DirectionWarp {
            name: "cosine hemisphere (polar)",
            sample: &sample_cosine_hemisphere_polar,
            pdf: &pdf_cosine_hemisphere,
            invert: &invert_cosine_hemisphere_polar,
            in_domain: &upper,
            // u₁ = cos² θ: the pole is u₁ → 1.
            invertible_at: &|u: Vec2| u.x <= 1.0 - 1.0e-4,
            periodic: [false, true],
        },
        any_u,
        unit_u,
        any_w,
    );
    Ok(())
}

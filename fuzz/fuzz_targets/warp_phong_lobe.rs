//! The Phong lobe cosⁿ around +z, for any exponent (0 … 10⁷ used, NaN/negative/inf clamped):
//! sample / pdf / invert.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{Vec2, Vec3};
use libfuzzer_sys::fuzz_target;
use vzorek::warp::*;
use vzorek_fuzz::{
    DirectionWarp, any_direction, any_f32, any_vec2, check_direction_warp, unit_vec2,
};

const EXPONENTS: [f32; 9] = [0.0, 1.0, 2.0, 10.0, 100.0, 1.0e3, 1.0e6, 1.0e7, 1.0e9];

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    let (any_u, unit_u, any_w) = (any_vec2(u)?, unit_vec2(u)?, any_direction(u)?);
    let exponent = match u.int_in_range(0u8..=3)? {
        0 => any_f32(u)?,
        1 => EXPONENTS[u.choose_index(EXPONENTS.len())?],
        _ => libm::exp2f(vzorek::fixed::to_f32(u.arbitrary()?) * 24.0) - 1.0,
    };
    let sample = |u: Vec2| sample_phong_lobe(u, exponent);
    let pdf = |w: Vec3| pdf_phong_lobe(w, exponent);
    let invert = |w: Vec3| invert_phong_lobe(w, exponent);
    check_direction_warp(
        &DirectionWarp {
            name: "Phong lobe",
            sample: &sample,
            pdf: &pdf,
            invert: &invert,
            in_domain: &|w: Vec3| w.z > 0.0,
            // u₁ = cosⁿ⁺¹ α → 1 is the axis, where φ is lost.
            invertible_at: &|u: Vec2| u.x <= 1.0 - 1.0e-4,
            periodic: [false, true],
        },
        any_u,
        unit_u,
        any_w,
    );
    Ok(())
}

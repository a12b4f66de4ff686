//! The planar warps: the uniform disk (polar and concentric) and the uniform triangle
//! (barycentrics): sample / pdf / invert for any input.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::{Vec2, Vec3};
use libfuzzer_sys::fuzz_target;
use vzorek::warp::*;
use vzorek_fuzz::{
    WARP_ROUND_TRIP_TOLERANCE, any_vec2, any_vec3, assert_positive_density, assert_unit_interval,
    periodic_distance, unit_vec2,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

fn run(u: &mut Unstructured) -> Result<()> {
    let (any_u, unit_u, any_p) = (any_vec2(u)?, unit_vec2(u)?, any_vec2(u)?);
    check_disk(
        "polar",
        sample_uniform_disk_polar,
        invert_uniform_disk_polar,
        any_u,
        unit_u,
        any_p,
    );
    check_disk(
        "concentric",
        sample_uniform_disk_concentric,
        invert_uniform_disk_concentric,
        any_u,
        unit_u,
        any_p,
    );
    check_triangle(any_u, unit_u, any_vec3(u)?);
    Ok(())
}

fn assert_unit_square(u: Vec2, what: &str, input: &dyn core::fmt::Debug) {
    assert_unit_interval(u.x, what, input);
    assert_unit_interval(u.y, what, input);
}

fn check_disk(
    name: &str,
    sample: fn(Vec2) -> Vec2,
    invert: fn(Vec2) -> Vec2,
    any_u: Vec2,
    unit_u: Vec2,
    any_p: Vec2,
) {
    let p = sample(any_u);
    assert!(
        p.is_finite() && p.length_squared() <= 1.0,
        "{name}({any_u}) = {p}"
    );
    assert_positive_density(pdf_uniform_disk(p), name, &(any_u, p));
    assert_unit_square(invert(p), name, &p);

    let p = sample(unit_u);
    let back = invert(p);
    let again = sample(back);
    assert!(
        (again - p).length() <= WARP_ROUND_TRIP_TOLERANCE,
        "{name}: sample(invert(sample({unit_u}))) = {again}, not {p} (u' = {back})"
    );
    // The centre is a seam of both maps; the polar map's φ = 0 seam is periodic.
    if p.length() >= 1.0e-3 {
        let error = if name == "polar" {
            Vec2::new(
                periodic_distance(back.x, unit_u.x),
                (back.y - unit_u.y).abs(),
            )
        } else {
            (back - unit_u).abs()
        };
        assert!(
            error.max_element() <= WARP_ROUND_TRIP_TOLERANCE,
            "{name}: invert(sample({unit_u})) = {back}"
        );
    }

    let density = pdf_uniform_disk(any_p);
    assert!(
        density.is_finite() && density >= 0.0,
        "{name} pdf({any_p}) = {density}"
    );
    assert_unit_square(invert(any_p), name, &any_p);
}

fn check_triangle(any_u: Vec2, unit_u: Vec2, any_b: Vec3) {
    let b = sample_uniform_triangle(any_u);
    assert!(
        b.is_finite() && b.min_element() >= 0.0 && (b.element_sum() - 1.0).abs() <= 1.0e-6,
        "triangle({any_u}) = {b}"
    );
    assert_positive_density(pdf_uniform_triangle(b), "triangle", &(any_u, b));
    assert_unit_square(invert_uniform_triangle(b), "triangle", &b);

    let b = sample_uniform_triangle(unit_u);
    let back = invert_uniform_triangle(b);
    assert!(
        (back - unit_u).abs().max_element() <= WARP_ROUND_TRIP_TOLERANCE,
        "triangle: invert(sample({unit_u})) = {back}"
    );
    let again = sample_uniform_triangle(back);
    assert!((again - b).abs().max_element() <= WARP_ROUND_TRIP_TOLERANCE);

    let density = pdf_uniform_triangle(any_b);
    assert!(
        density.is_finite() && density >= 0.0,
        "triangle pdf({any_b}) = {density}"
    );
    assert_unit_square(invert_uniform_triangle(any_b), "triangle", &any_b);
}

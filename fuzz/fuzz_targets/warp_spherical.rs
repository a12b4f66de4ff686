//! Spherical triangles and rectangles: sample / pdf / invert for any vertices (collinear,
//! coincident, zero-area, far, huge, NaN, a shading point on the light's plane) and any `u`.
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::Vec3;
use libfuzzer_sys::fuzz_target;
use vzorek::warp::*;
use vzorek_fuzz::{
    any_vec2, any_vec3, assert_positive_density, assert_unit_interval, assert_unit_length,
    unit_vec2,
};

fuzz_target!(|data: &[u8]| {
    let _ = run(&mut Unstructured::new(data));
});

/// A vertex: any floats, a small integer lattice point (collinear and coplanar cases are
/// frequent), or a point of the plane z = 0 (the shading point on the light's plane).
fn vertex(u: &mut Unstructured) -> Result<Vec3> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 => any_vec3(u)?,
        1 => Vec3::new(
            f32::from(u.int_in_range(-3i8..=3)?),
            f32::from(u.int_in_range(-3i8..=3)?),
            0.0,
        ),
        _ => Vec3::new(
            f32::from(u.int_in_range(-3i8..=3)?),
            f32::from(u.int_in_range(-3i8..=3)?),
            f32::from(u.int_in_range(-3i8..=3)?) * libm::exp2f(f32::from(u.int_in_range(-20i8..=10)?)),
        ),
    })
}

fn run(u: &mut Unstructured) -> Result<()> {
    let (a, b, c) = (vertex(u)?, vertex(u)?, vertex(u)?);
    let (any_u, unit_u, any_w) = (any_vec2(u)?, unit_vec2(u)?, any_vec3(u)?);

    let pdf = pdf_spherical_triangle(a, b, c);
    assert!(pdf.is_finite() && pdf >= 0.0, "triangle pdf {pdf} for {:?}", (a, b, c));
    match sample_spherical_triangle(a, b, c, any_u) {
        Some(s) => {
            assert_unit_length(s.direction, 2.0e-6, "spherical triangle", &(a, b, c, any_u));
            assert_positive_density(s.pdf, "spherical triangle", &(a, b, c));
            assert_eq!(s.pdf, pdf);
            let back = invert_spherical_triangle(a, b, c, s.direction);
            assert_unit_interval(back.x, "invert triangle", &(a, b, c));
            assert_unit_interval(back.y, "invert triangle", &(a, b, c));
        }
        None => assert_eq!(pdf, 0.0, "declined but pdf {pdf} for {:?}", (a, b, c)),
    }
    let back = invert_spherical_triangle(a, b, c, any_w);
    assert_unit_interval(back.x, "invert triangle", &(a, b, c, any_w));
    assert_unit_interval(back.y, "invert triangle", &(a, b, c, any_w));
    let _ = unit_u;

    // A rectangle: a corner and two perpendicular edges (sometimes any edges).
    let corner = vertex(u)?;
    let (ex, ey) = if u.arbitrary::<bool>()? {
        (any_vec3(u)?, any_vec3(u)?)
    } else {
        let ex = vertex(u)?;
        let ey = ex.cross(vertex(u)?);
        (ex, ey)
    };
    let pdf = pdf_spherical_rectangle(corner, ex, ey);
    assert!(pdf.is_finite() && pdf >= 0.0, "rectangle pdf {pdf} for {:?}", (corner, ex, ey));
    match sample_spherical_rectangle(corner, ex, ey, any_u) {
        Some(s) => {
            assert_unit_length(s.direction, 2.0e-6, "spherical rectangle", &(corner, ex, ey, any_u));
            assert_positive_density(s.pdf, "spherical rectangle", &(corner, ex, ey));
            assert_eq!(s.pdf, pdf);
        }
        None => assert_eq!(pdf, 0.0, "declined but pdf {pdf} for {:?}", (corner, ex, ey)),
    }
    let back = invert_spherical_rectangle(corner, ex, ey, any_w);
    assert_unit_interval(back.x, "invert rectangle", &(corner, ex, ey, any_w));
    assert_unit_interval(back.y, "invert rectangle", &(corner, ex, ey, any_w));
    Ok(())
}

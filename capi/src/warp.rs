//! The warps, `vzorek::warp`: each a `sample_`/`pdf_`/`invert_` trio. Every function is
//! total: a `u` outside [0, 1)² is clamped and NaN read as 0, and results are finite.
//! Directions are in the local frame (z = normal) and point away from the surface; densities
//! are per steradian for directions, per unit area for points.

use crate::types::{vzorek_vec2, vzorek_vec3};
use vzorek::warp;

/// A point of the unit disk, uniform in area, by polar mapping: `r = √u.x`, `φ = 2π u.y` (the
/// RIGHT disk of Křivánek's notes; PBRT-v4 §A.5.1). `u` is clamped into [0, 1)², NaN read as 0.
#[no_mangle]
pub extern "C" fn vzorek_sample_uniform_disk_polar(u: vzorek_vec2) -> vzorek_vec2 {
    warp::sample_uniform_disk_polar(u.into()).into()
}

/// The density of a uniform point of the unit disk per unit area: `1/π` inside (|p| ≤ 1), 0
/// outside.
#[no_mangle]
pub extern "C" fn vzorek_pdf_uniform_disk(p: vzorek_vec2) -> f32 {
    warp::pdf_uniform_disk(p.into())
}

/// The `u` that `vzorek_sample_uniform_disk_polar` maps to `p`: `(|p|², φ / 2π)`.
#[no_mangle]
pub extern "C" fn vzorek_invert_uniform_disk_polar(p: vzorek_vec2) -> vzorek_vec2 {
    warp::invert_uniform_disk_polar(p.into()).into()
}

/// A point of the unit disk, uniform in area, by Shirley and Chiu's concentric mapping
/// (square rings to disk rings; low distortion, keeps stratification).
#[no_mangle]
pub extern "C" fn vzorek_sample_uniform_disk_concentric(u: vzorek_vec2) -> vzorek_vec2 {
    warp::sample_uniform_disk_concentric(u.into()).into()
}

/// The `u` that `vzorek_sample_uniform_disk_concentric` maps to `p`.
#[no_mangle]
pub extern "C" fn vzorek_invert_uniform_disk_concentric(p: vzorek_vec2) -> vzorek_vec2 {
    warp::invert_uniform_disk_concentric(p.into()).into()
}

/// A direction of the upper hemisphere (z ≥ 0), uniform in solid angle: `z = u.x`, `φ = 2π
/// u.y`.
#[no_mangle]
pub extern "C" fn vzorek_sample_uniform_hemisphere(u: vzorek_vec2) -> vzorek_vec3 {
    warp::sample_uniform_hemisphere(u.into()).into()
}

/// Density per steradian of a uniform hemisphere direction: `1/(2π)` for `w.z ≥ 0`, else 0.
#[no_mangle]
pub extern "C" fn vzorek_pdf_uniform_hemisphere(w: vzorek_vec3) -> f32 {
    warp::pdf_uniform_hemisphere(w.into())
}

/// The `u` that `vzorek_sample_uniform_hemisphere` maps to `w`.
#[no_mangle]
pub extern "C" fn vzorek_invert_uniform_hemisphere(w: vzorek_vec3) -> vzorek_vec2 {
    warp::invert_uniform_hemisphere(w.into()).into()
}

/// A cosine-weighted direction of the upper hemisphere (Malley's method: a concentric disk
/// point lifted to `z = √(1 − r²)`); density `cos θ / π`.
#[no_mangle]
pub extern "C" fn vzorek_sample_cosine_hemisphere(u: vzorek_vec2) -> vzorek_vec3 {
    warp::sample_cosine_hemisphere(u.into()).into()
}

/// Density per steradian of a cosine-weighted direction: `max(w.z, 0) / π` (for a unit `w`).
#[no_mangle]
pub extern "C" fn vzorek_pdf_cosine_hemisphere(w: vzorek_vec3) -> f32 {
    warp::pdf_cosine_hemisphere(w.into())
}

/// The `u` that `vzorek_sample_cosine_hemisphere` maps to `w`.
#[no_mangle]
pub extern "C" fn vzorek_invert_cosine_hemisphere(w: vzorek_vec3) -> vzorek_vec2 {
    warp::invert_cosine_hemisphere(w.into()).into()
}

/// A cosine-weighted direction by the polar formula of Křivánek's notes: `φ = 2π u.x`, `cos θ = √(1 −
/// u.y)`; the same density as `vzorek_sample_cosine_hemisphere`, a different mapping.
#[no_mangle]
pub extern "C" fn vzorek_sample_cosine_hemisphere_polar(u: vzorek_vec2) -> vzorek_vec3 {
    warp::sample_cosine_hemisphere_polar(u.into()).into()
}

/// The `u` that `vzorek_sample_cosine_hemisphere_polar` maps to `w`.
#[no_mangle]
pub extern "C" fn vzorek_invert_cosine_hemisphere_polar(w: vzorek_vec3) -> vzorek_vec2 {
    warp::invert_cosine_hemisphere_polar(w.into()).into()
}

/// A direction of the unit sphere, uniform in solid angle: `z = 1 − 2 u.x`, `φ = 2π u.y`.
#[no_mangle]
pub extern "C" fn vzorek_sample_uniform_sphere(u: vzorek_vec2) -> vzorek_vec3 {
    warp::sample_uniform_sphere(u.into()).into()
}

/// Density per steradian of a uniform sphere direction: `1/(4π)`.
#[no_mangle]
pub extern "C" fn vzorek_pdf_uniform_sphere(w: vzorek_vec3) -> f32 {
    warp::pdf_uniform_sphere(w.into())
}

/// The `u` that `vzorek_sample_uniform_sphere` maps to `w`.
#[no_mangle]
pub extern "C" fn vzorek_invert_uniform_sphere(w: vzorek_vec3) -> vzorek_vec2 {
    warp::invert_uniform_sphere(w.into()).into()
}

/// Barycentric coordinates `(b0, b1, b2)` of a point uniform in area of any triangle
/// (Heitz's low-distortion map, 2019: if `u.x < u.y`, `b0 = u.x/2`, `b1 = u.y − b0`, `b2 = 1 − u.y`; otherwise `b1 = u.y/2`, `b0 = u.x − b1`, `b2 = 1 − u.x`). The point is `b0 p0 + b1 p1 + b2 p2`.
#[no_mangle]
pub extern "C" fn vzorek_sample_uniform_triangle(u: vzorek_vec2) -> vzorek_vec3 {
    warp::sample_uniform_triangle(u.into()).into()
}

/// Density of uniform barycentric coordinates per unit of the reference triangle's area: 2
/// inside, 0 outside.
#[no_mangle]
pub extern "C" fn vzorek_pdf_uniform_triangle(b: vzorek_vec3) -> f32 {
    warp::pdf_uniform_triangle(b.into())
}

/// The `u` that `vzorek_sample_uniform_triangle` maps to the barycentrics `b`.
#[no_mangle]
pub extern "C" fn vzorek_invert_uniform_triangle(b: vzorek_vec3) -> vzorek_vec2 {
    warp::invert_uniform_triangle(b.into()).into()
}

/// A direction of the Phong lobe around +z, density `(n + 1)/(2π) cosⁿ α`: `cos α =
/// u.x^(1/(n+1))`, `φ = 2π u.y` (Lafortune and Willems 1994). A negative or NaN exponent is
/// read as 0, one above the maximum (or +∞) as the maximum.
#[no_mangle]
pub extern "C" fn vzorek_sample_phong_lobe(u: vzorek_vec2, exponent: f32) -> vzorek_vec3 {
    warp::sample_phong_lobe(u.into(), exponent).into()
}

/// Density per steradian of `vzorek_sample_phong_lobe`: `(n + 1)/(2π) max(w.z, 0)ⁿ`.
#[no_mangle]
pub extern "C" fn vzorek_pdf_phong_lobe(w: vzorek_vec3, exponent: f32) -> f32 {
    warp::pdf_phong_lobe(w.into(), exponent)
}

/// The `u` that `vzorek_sample_phong_lobe` maps to `w`.
#[no_mangle]
pub extern "C" fn vzorek_invert_phong_lobe(w: vzorek_vec3, exponent: f32) -> vzorek_vec2 {
    warp::invert_phong_lobe(w.into(), exponent).into()
}

/// A direction of the cone around +z with `cos θ ≥ cos_theta_max`, uniform in solid angle:
/// `cos θ = 1 − u.x (1 − cos_theta_max)`, `φ = 2π u.y`. `cos_theta_max` is clamped into
/// [−1, 1 − ε] (NaN → −1, the whole sphere; 0 is the hemisphere).
#[no_mangle]
pub extern "C" fn vzorek_sample_uniform_cone(u: vzorek_vec2, cos_theta_max: f32) -> vzorek_vec3 {
    warp::sample_uniform_cone(u.into(), cos_theta_max).into()
}

/// Density per steradian of a uniform cone direction: `1 / (2π (1 − cos_theta_max))` inside
/// the cone, 0 outside.
#[no_mangle]
pub extern "C" fn vzorek_pdf_uniform_cone(w: vzorek_vec3, cos_theta_max: f32) -> f32 {
    warp::pdf_uniform_cone(w.into(), cos_theta_max)
}

/// The `u` that `vzorek_sample_uniform_cone` maps to `w`.
#[no_mangle]
pub extern "C" fn vzorek_invert_uniform_cone(w: vzorek_vec3, cos_theta_max: f32) -> vzorek_vec2 {
    warp::invert_uniform_cone(w.into(), cos_theta_max).into()
}

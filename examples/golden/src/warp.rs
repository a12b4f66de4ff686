//! Golden values of every warp trio (`sample_*`, `pdf_*`, `invert_*`) and of the shading
//! frame, over the 2D sample inputs.

use crate::Out;
use crate::inputs::unit_pairs;
use glam::{Vec2, Vec3};
use vzorek::frame::Frame;
use vzorek::warp;

/// Phong exponents: diffuse-like, glossy, near-mirror, and the out-of-range values the
/// functions clamp (negative, NaN → 0; above the maximum, +∞ → the maximum).
const PHONG_EXPONENTS: [f32; 6] = [1.0, 20.0, 1000.0, -3.0, f32::NAN, f32::INFINITY];
/// Cone half-angle cosines: a wide cone, a narrow one, the degenerate full-sphere and
/// single-direction cones.
const CONE_COS_THETA_MAX: [f32; 4] = [0.5, 0.999, -1.0, 1.0];
/// Cap heights `1 − cos θ_max`: the Sun's 0.267° (2 sin²(θ/2) = 1.086e-5) and a 10⁻⁴° cone
/// (1.523e-12), over the first `CAP_PAIRS` sample pairs (the Cortex-M0 image has little flash
/// to spare); the clamped extremes (0 → 2⁻⁹⁰, NaN → the whole sphere) at one pair.
const CAP_HEIGHTS: [f32; 2] = [1.085_8e-5, 1.523e-12];
const CAP_PAIRS: usize = 4;
/// Angles (radians) and sin² θ_max for the cap-height helpers.
const CAP_ANGLES: [f32; 4] = [1.745_329_3e-6, 4.66e-3, 1.0, core::f32::consts::PI];
const CAP_SIN_SQUARED: [f32; 4] = [2.17e-5, 6.0e-4, 0.25, 1.0];

pub(crate) fn emit(out: &mut Out<'_>) {
    for u in unit_pairs() {
        emit_disks(out, u);
        emit_hemispheres(out, u);
        emit_sphere_and_triangle(out, u);
        for exponent in PHONG_EXPONENTS {
            let w = warp::sample_phong_lobe(u, exponent);
            out.vec3("warp.sample_phong_lobe", w);
            out.f32("warp.pdf_phong_lobe", warp::pdf_phong_lobe(w, exponent));
            out.vec2(
                "warp.invert_phong_lobe",
                warp::invert_phong_lobe(w, exponent),
            );
        }
        for cos_theta_max in CONE_COS_THETA_MAX {
            let w = warp::sample_uniform_cone(u, cos_theta_max);
            out.vec3("warp.sample_uniform_cone", w);
            out.f32(
                "warp.pdf_uniform_cone",
                warp::pdf_uniform_cone(w, cos_theta_max),
            );
            out.vec2(
                "warp.invert_uniform_cone",
                warp::invert_uniform_cone(w, cos_theta_max),
            );
        }
        emit_frame(out, u);
    }
    for u in unit_pairs().take(CAP_PAIRS) {
        for height in CAP_HEIGHTS {
            emit_cap(out, u, height);
        }
    }
    for height in [0.0, f32::NAN] {
        emit_cap(out, Vec2::new(0.3, 0.7), height);
    }
    for theta in CAP_ANGLES {
        out.f32(
            "warp.cap_height_from_angle",
            warp::cap_height_from_angle(theta),
        );
    }
    for s in CAP_SIN_SQUARED {
        out.f32(
            "warp.cap_height_from_sin_squared",
            warp::cap_height_from_sin_squared(s),
        );
    }
}

fn emit_disks(out: &mut Out<'_>, u: Vec2) {
    let p = warp::sample_uniform_disk_polar(u);
    out.vec2("warp.sample_uniform_disk_polar", p);
    out.f32("warp.pdf_uniform_disk", warp::pdf_uniform_disk(p));
    out.vec2(
        "warp.invert_uniform_disk_polar",
        warp::invert_uniform_disk_polar(p),
    );
    let p = warp::sample_uniform_disk_concentric(u);
    out.vec2("warp.sample_uniform_disk_concentric", p);
    out.vec2(
        "warp.invert_uniform_disk_concentric",
        warp::invert_uniform_disk_concentric(p),
    );
}

fn emit_hemispheres(out: &mut Out<'_>, u: Vec2) {
    let w = warp::sample_uniform_hemisphere(u);
    out.vec3("warp.sample_uniform_hemisphere", w);
    out.f32(
        "warp.pdf_uniform_hemisphere",
        warp::pdf_uniform_hemisphere(w),
    );
    out.vec2(
        "warp.invert_uniform_hemisphere",
        warp::invert_uniform_hemisphere(w),
    );
    let w = warp::sample_cosine_hemisphere(u);
    out.vec3("warp.sample_cosine_hemisphere", w);
    out.f32("warp.pdf_cosine_hemisphere", warp::pdf_cosine_hemisphere(w));
    out.vec2(
        "warp.invert_cosine_hemisphere",
        warp::invert_cosine_hemisphere(w),
    );
    let w = warp::sample_cosine_hemisphere_polar(u);
    out.vec3("warp.sample_cosine_hemisphere_polar", w);
    out.vec2(
        "warp.invert_cosine_hemisphere_polar",
        warp::invert_cosine_hemisphere_polar(w),
    );
}

fn emit_sphere_and_triangle(out: &mut Out<'_>, u: Vec2) {
    let w = warp::sample_uniform_sphere(u);
    out.vec3("warp.sample_uniform_sphere", w);
    out.f32("warp.pdf_uniform_sphere", warp::pdf_uniform_sphere(w));
    out.vec2("warp.invert_uniform_sphere", warp::invert_uniform_sphere(w));
    let b = warp::sample_uniform_triangle(u);
    out.vec3("warp.sample_uniform_triangle", b);
    out.f32("warp.pdf_uniform_triangle", warp::pdf_uniform_triangle(b));
    out.vec2(
        "warp.invert_uniform_triangle",
        warp::invert_uniform_triangle(b),
    );
}

/// A frame around a normal derived from `u` (all octants, including the `z < 0` branch of
/// the orthonormal-basis construction), and one direction taken through it and back.
fn emit_frame(out: &mut Out<'_>, u: Vec2) {
    let n = Vec3::new(u.x - 0.5, 0.3 - u.y, u.x * u.y - 0.2).normalize_or(Vec3::Z);
    let frame = Frame::from_normal(n);
    out.vec3("frame.x", frame.x);
    out.vec3("frame.y", frame.y);
    let local = warp::sample_cosine_hemisphere(u);
    let world = frame.to_world(local);
    out.vec3("frame.to_world", world);
    out.vec3("frame.to_local", frame.to_local(world));
}

fn emit_cap(out: &mut Out<'_>, u: Vec2, height: f32) {
    let w = warp::sample_uniform_cap(u, height);
    out.vec3("warp.sample_uniform_cap", w);
    out.f32("warp.pdf_uniform_cap", warp::pdf_uniform_cap(w, height));
    out.vec2(
        "warp.invert_uniform_cap",
        warp::invert_uniform_cap(w, height),
    );
}

//! Golden values of GGX (D, Λ, G1, G2, the visible-normal and bounded samplers with their
//! densities and inverses), the rough conductor, and the spherical triangle and rectangle
//! warps.

use crate::Out;
use crate::inputs::unit_pairs;
use glam::Vec3;
use vzorek::brdf::{Fresnel, RoughConductor};
use vzorek::microfacet::Ggx;
use vzorek::warp;

/// How many of the 2D inputs drive each configuration.
const PAIRS: usize = 8;

/// `(αx, αy)`: near-mirror, glossy, anisotropic, rough.
const ROUGHNESSES: [(f32, f32); 4] = [(0.01, 0.01), (0.2, 0.2), (0.05, 0.5), (1.0, 1.0)];

/// Views: the normal, tilted, grazing, below the horizon (raised to it).
fn views() -> [Vec3; 4] {
    [
        Vec3::Z,
        Vec3::new(0.36, 0.48, 0.8),
        Vec3::new(0.999, 0.0, 0.0447),
        Vec3::new(0.6, 0.0, -0.8),
    ]
}

pub(crate) fn emit(out: &mut Out<'_>) {
    for (ax, ay) in ROUGHNESSES {
        let Ok(ggx) = Ggx::new(ax, ay) else {
            continue;
        };
        for wo in views() {
            out.f32("microfacet.lambda", ggx.lambda(wo));
            out.f32("microfacet.g1", ggx.g1(wo));
            for u in unit_pairs().take(PAIRS) {
                let h = ggx.sample_visible_normal(wo, u);
                out.vec3("microfacet.sample_visible_normal", h);
                out.f32("microfacet.d", ggx.d(h));
                out.f32(
                    "microfacet.pdf_visible_normal",
                    ggx.pdf_visible_normal(wo, h),
                );
                out.vec2(
                    "microfacet.invert_visible_normal",
                    ggx.invert_visible_normal(wo, h),
                );
                let h = ggx.sample_visible_normal_bounded(wo, u);
                out.vec3("microfacet.sample_visible_normal_bounded", h);
                let wi = h * (2.0 * wo.dot(h)) - wo;
                out.f32(
                    "microfacet.pdf_reflection_bounded",
                    ggx.pdf_reflection_bounded(wo, wi),
                );
                out.f32(
                    "microfacet.g2_height_correlated",
                    ggx.g2_height_correlated(wo, wi),
                );
                out.f32("microfacet.g2_separable", ggx.g2_separable(wo, wi));
            }
        }
    }
    emit_rough_conductor(out);
    emit_spherical(out);
}

fn emit_rough_conductor(out: &mut Out<'_>) {
    let fresnels = [
        Fresnel::Off,
        Fresnel::Schlick {
            f0: Vec3::new(0.95, 0.64, 0.54),
        },
        Fresnel::Conductor {
            eta: Vec3::new(0.2, 0.92, 1.1),
            k: Vec3::new(3.9, 2.45, 2.14),
        },
    ];
    for fresnel in fresnels {
        let Ok(brdf) = RoughConductor::new(0.3, 0.1, Vec3::new(0.9, 0.8, 0.7), fresnel) else {
            continue;
        };
        let Some(at) = brdf.at(Vec3::new(-0.3, 0.2, 0.933), Vec3::new(0.2, -0.1, 2.0)) else {
            continue;
        };
        for u in unit_pairs().take(PAIRS) {
            match at.sample(u) {
                Some(s) => {
                    out.vec3("brdf.rough_conductor.wi", s.wi);
                    out.f32("brdf.rough_conductor.pdf", s.pdf);
                    out.vec3("brdf.rough_conductor.value", s.value);
                }
                None => out.u32("brdf.rough_conductor.none", 0),
            }
        }
    }
}

fn emit_spherical(out: &mut Out<'_>) {
    let triangles = [
        [
            Vec3::new(-0.8, -0.5, 0.2),
            Vec3::new(0.9, -0.6, 0.2),
            Vec3::new(0.1, 0.9, 0.2),
        ],
        [
            Vec3::new(0.0, 0.0, 40.0),
            Vec3::new(1.0, 0.0, 40.0),
            Vec3::new(0.0, 1.0, 40.0),
        ],
        [
            Vec3::new(-0.5, 0.0, 0.3),
            Vec3::new(0.5, 0.0, 0.3),
            Vec3::new(0.0, 0.01, 0.3),
        ],
    ];
    for [a, b, c] in triangles {
        out.f32(
            "warp.pdf_spherical_triangle",
            warp::pdf_spherical_triangle(a, b, c),
        );
        for u in unit_pairs().take(PAIRS) {
            match warp::sample_spherical_triangle(a, b, c, u) {
                Some(s) => {
                    out.vec3("warp.sample_spherical_triangle", s.direction);
                    out.vec2(
                        "warp.invert_spherical_triangle",
                        warp::invert_spherical_triangle(a, b, c, s.direction),
                    );
                }
                None => out.u32("warp.sample_spherical_triangle.none", 0),
            }
        }
    }
    let rectangles = [
        [
            Vec3::new(-0.5, -0.6, 0.1),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.2, 0.0),
        ],
        [
            Vec3::new(3.0, 2.0, 18.0),
            Vec3::new(0.8, 0.0, 0.6),
            Vec3::new(0.0, 1.0, 0.0),
        ],
        [
            Vec3::new(-0.5, 0.0, 0.5),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 0.01, 0.0),
        ],
    ];
    for [corner, ex, ey] in rectangles {
        out.f32(
            "warp.pdf_spherical_rectangle",
            warp::pdf_spherical_rectangle(corner, ex, ey),
        );
        for u in unit_pairs().take(PAIRS) {
            match warp::sample_spherical_rectangle(corner, ex, ey, u) {
                Some(s) => {
                    out.vec3("warp.sample_spherical_rectangle", s.direction);
                    out.vec2(
                        "warp.invert_spherical_rectangle",
                        warp::invert_spherical_rectangle(corner, ex, ey, s.direction),
                    );
                }
                None => out.u32("warp.sample_spherical_rectangle.none", 0),
            }
        }
    }
}

//! Golden values of the Phong BRDF: sampling under every [`Selection`] strategy, eval, pdf,
//! albedo and the selection probabilities.

use crate::Out;
use crate::inputs::{UNIT_F32, unit_pairs};
use glam::Vec3;
use vzorek::brdf::{Component, Phong, Selection, glossy_albedo};

/// How many of the 2D inputs drive each (material, geometry, strategy).
const PAIRS: usize = 8;
const SELECTIONS: [Selection; 3] = [
    Selection::Reflectance,
    Selection::ReflectanceWithAbsorption,
    Selection::Value,
];

/// `(diffuse, specular, exponent)`: a plastic, a pure Lambertian, a sharp metal-like lobe.
fn materials() -> [(Vec3, Vec3, f32); 3] {
    [
        (Vec3::new(0.5, 0.4, 0.3), Vec3::splat(0.3), 20.0),
        (Vec3::splat(0.8), Vec3::ZERO, 1.0),
        (
            Vec3::new(0.05, 0.05, 0.1),
            Vec3::new(0.9, 0.85, 0.8),
            2000.0,
        ),
    ]
}

/// `(wo, n)`: straight on, grazing, and a tilted un-normalised normal.
fn geometries() -> [(Vec3, Vec3); 3] {
    [
        (Vec3::new(0.0, 0.6, 0.8), Vec3::Z),
        (Vec3::new(0.999, 0.0, 0.0447), Vec3::Z),
        (Vec3::new(-0.3, 0.2, 0.933), Vec3::new(0.2, -0.1, 2.0)),
    ]
}

pub(crate) fn emit(out: &mut Out<'_>) {
    for (diffuse, specular, exponent) in materials() {
        let Ok(phong) = Phong::new(diffuse, specular, exponent) else {
            out.u32("brdf.phong.new_failed", u32::MAX);
            continue;
        };
        for (wo, n) in geometries() {
            out.vec3("brdf.albedo", phong.albedo(wo, n));
            for selection in SELECTIONS {
                let (p_diffuse, p_glossy) = phong.selection_probabilities(selection);
                out.f32("brdf.selection_probabilities", p_diffuse);
                out.f32("brdf.selection_probabilities", p_glossy);
            }
            for (k, u) in unit_pairs().take(PAIRS).enumerate() {
                let u_select = UNIT_F32[(3 * k + 5) % UNIT_F32.len()];
                for selection in SELECTIONS {
                    emit_sample(out, &phong, wo, n, u_select, u, selection);
                }
                if let Some(wi) = phong.sample_component(Component::Glossy, wo, n, u) {
                    out.vec3("brdf.sample_component.glossy", wi);
                    out.vec3(
                        "brdf.eval_component.glossy",
                        phong.eval_component(Component::Glossy, wo, wi, n),
                    );
                    out.f32(
                        "brdf.pdf_component.glossy",
                        phong.pdf_component(Component::Glossy, wo, wi, n),
                    );
                } else {
                    out.u32("brdf.sample_component.glossy.none", 0);
                }
            }
        }
    }
    for exponent in [1.0, 20.0, 2000.0] {
        for cos_theta_o in [1.0, 0.5, 0.05] {
            out.f32("brdf.glossy_albedo", glossy_albedo(exponent, cos_theta_o));
        }
    }
}

fn emit_sample(
    out: &mut Out<'_>,
    phong: &Phong,
    wo: Vec3,
    n: Vec3,
    u_select: f32,
    u: glam::Vec2,
    selection: Selection,
) {
    match phong.sample(wo, n, u_select, u, selection) {
        Some(s) => {
            out.vec3("brdf.sample.wi", s.wi);
            out.f32("brdf.sample.pdf", s.pdf);
            out.vec3("brdf.sample.value", s.value);
            out.f32("brdf.sample.cos_theta", s.cos_theta);
            out.u32(
                "brdf.sample.component",
                u32::from(s.component == Component::Glossy),
            );
            out.vec3("brdf.eval", phong.eval(wo, s.wi, n));
            out.f32("brdf.pdf", phong.pdf(wo, s.wi, n, selection));
        }
        None => out.u32("brdf.sample.none", 0),
    }
}

//! Materials: Lambertian diffuse (cosine-weighted hemisphere sampling through vzorek's warps and
//! frames), the physically plausible Phong BRDF of `vzorek::brdf::Phong`, whose component
//! selection strategy is chosen on the command line, and the GGX rough conductor of
//! `vzorek::brdf::RoughConductor` (bound to the shading point with `at`, sampled by its bounded
//! visible normals).
//!
//! Surfaces reflect on both sides: the shading normal passed in is the geometric normal turned
//! toward `wo`.

use glam::{Vec2, Vec3};
use vzorek::brdf::{Fresnel, Phong, RoughConductor, Selection};
use vzorek::frame::Frame;
use vzorek::warp::{pdf_cosine_hemisphere, sample_cosine_hemisphere};

/// A surface's reflectance model.
#[derive(Debug, Clone, Copy)]
pub enum Material {
    /// f = albedo / π.
    Diffuse {
        /// ρ per channel.
        albedo: Vec3,
    },
    /// vzorek's Phong.
    Phong(Phong),
    /// vzorek's GGX rough conductor.
    RoughConductor(RoughConductor),
}

/// A sampled direction.
#[derive(Debug, Clone, Copy)]
pub struct Scattered {
    /// Unit direction away from the surface.
    pub wi: Vec3,
    /// Density of having sampled `wi` (per steradian), as the material's `pdf` returns it.
    pub pdf: f32,
    /// The BRDF value f(wo, wi) (not multiplied by the cosine).
    pub value: Vec3,
    /// The path-throughput factor `value · cos θ / pdf`, taken as `vzorek`'s
    /// `BrdfSample::weight` does ((value · cos) / pdf, 0 for a pdf that is not positive), so
    /// a subnormal pdf cannot make a zero channel 0 · ∞ = NaN.
    pub weight: Vec3,
    /// The density to use in MIS weights: [`Material::pdf`] of `wi`. It equals `pdf` except
    /// under `Selection::Value`, whose per-sample `pdf` is a resampling weight, not a density
    /// (see `vzorek::brdf::Selection::Value`).
    pub mis_pdf: f32,
}

/// Builds the library's Phong from the scene's numbers (it validates them).
pub fn phong_from_desc(
    diffuse: [f32; 3],
    specular: [f32; 3],
    exponent: f32,
) -> Result<Phong, vzorek::Error> {
    Phong::new(
        Vec3::from_array(diffuse),
        Vec3::from_array(specular),
        exponent,
    )
}

/// Builds the library's rough conductor from a `roughconductor` scene entry (it validates the
/// numbers; the error says which).
pub fn rough_conductor_from_desc(
    desc: &crate::scene::MaterialDesc,
) -> Result<RoughConductor, String> {
    let crate::scene::MaterialDesc::RoughConductor {
        alpha,
        specular_reflectance,
        material,
        f0,
        eta,
        k,
    } = desc
    else {
        return Err("not a roughconductor".into());
    };
    let rgb = |name: &str, v: &Option<[f32; 3]>| {
        v.map(Vec3::from_array)
            .ok_or_else(|| format!("material \"{material}\" needs \"{name}\""))
    };
    let fresnel = match material.as_str() {
        "none" => Fresnel::Off,
        "schlick" => Fresnel::Schlick { f0: rgb("f0", f0)? },
        "conductor" => Fresnel::Conductor {
            eta: rgb("eta", eta)?,
            k: rgb("k", k)?,
        },
        other => {
            return Err(format!(
                "material \"{other}\" is not one of \"none\", \"schlick\", \"conductor\""
            ));
        }
    };
    RoughConductor::new(
        *alpha,
        *alpha,
        Vec3::from_array(*specular_reflectance),
        fresnel,
    )
    .map_err(|e| e.to_string())
}

impl Material {
    /// Samples `wi` given `wo` and the shading normal `n` (both unit, same side).
    #[inline]
    pub fn sample(
        &self,
        wo: Vec3,
        n: Vec3,
        u_select: f32,
        u: Vec2,
        selection: Selection,
    ) -> Option<Scattered> {
        match self {
            Material::Diffuse { albedo } => {
                let local = sample_cosine_hemisphere(u);
                let pdf = pdf_cosine_hemisphere(local);
                if pdf <= 0.0 {
                    return None;
                }
                let wi = Frame::from_normal(n).to_world(local);
                let value = *albedo * std::f32::consts::FRAC_1_PI;
                Some(Scattered {
                    wi,
                    pdf,
                    value,
                    weight: value * local.z / pdf,
                    mis_pdf: pdf,
                })
            }
            Material::Phong(phong) => {
                let s = phong.sample(wo, n, u_select, u, selection)?;
                let mis_pdf = match selection {
                    Selection::Value => phong.pdf(wo, s.wi, n, selection),
                    _ => s.pdf,
                };
                Some(Scattered {
                    wi: s.wi,
                    pdf: s.pdf,
                    value: s.value,
                    weight: s.weight(),
                    mis_pdf,
                })
            }
            Material::RoughConductor(conductor) => {
                let s = conductor.at(wo, n)?.sample(u)?;
                Some(Scattered {
                    wi: s.wi,
                    pdf: s.pdf,
                    value: s.value,
                    weight: s.weight(),
                    mis_pdf: s.pdf,
                })
            }
        }
    }

    /// f(wo, wi).
    #[inline]
    pub fn eval(&self, wo: Vec3, wi: Vec3, n: Vec3) -> Vec3 {
        match self {
            Material::Diffuse { albedo } => {
                if wi.dot(n) > 0.0 {
                    *albedo * std::f32::consts::FRAC_1_PI
                } else {
                    Vec3::ZERO
                }
            }
            Material::Phong(phong) => phong.eval(wo, wi, n),
            Material::RoughConductor(conductor) => {
                conductor.at(wo, n).map_or(Vec3::ZERO, |at| at.eval(wi))
            }
        }
    }

    /// The density with which [`Material::sample`] produces `wi`.
    #[inline]
    pub fn pdf(&self, wo: Vec3, wi: Vec3, n: Vec3, selection: Selection) -> f32 {
        match self {
            Material::Diffuse { .. } => {
                let cos = wi.dot(n);
                if cos > 0.0 {
                    cos * std::f32::consts::FRAC_1_PI
                } else {
                    0.0
                }
            }
            Material::Phong(phong) => phong.pdf(wo, wi, n, selection),
            Material::RoughConductor(conductor) => conductor.at(wo, n).map_or(0.0, |at| at.pdf(wi)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn throughput_weight_stays_finite_when_the_pdf_is_subnormal() {
        // ρd = (10⁻⁴⁰, 0, 0) with absorption selection: the pdf is ρd,max · cos θ/π, a
        // subnormal, so `cos / pdf` overflows to ∞ and `value · (cos / pdf)`, the
        // integrator's old expression, is (finite, NaN, NaN). The weight is ρd/ρd,max = (1, 0, 0).
        let phong = Phong::new(Vec3::new(1e-40, 0.0, 0.0), Vec3::ZERO, 1.0).unwrap();
        let material = Material::Phong(phong);
        let s = material
            .sample(
                Vec3::Z,
                Vec3::Z,
                0.0,
                Vec2::new(0.3, 0.6),
                Selection::ReflectanceWithAbsorption,
            )
            .unwrap();
        let old = s.value * (s.wi.dot(Vec3::Z) / s.pdf);
        assert!(old.is_nan(), "the old expression gave {old}");
        assert!(s.weight.is_finite(), "{}", s.weight);
        assert!(
            (s.weight - Vec3::X).abs().max_element() < 1e-3,
            "{}",
            s.weight
        );
        // The Lambertian path has the same form: exactly the albedo.
        let diffuse = Material::Diffuse {
            albedo: Vec3::new(0.5, 0.0, 0.25),
        };
        let s = diffuse
            .sample(
                Vec3::Z,
                Vec3::Z,
                0.0,
                Vec2::new(0.3, 0.6),
                Selection::Reflectance,
            )
            .unwrap();
        assert!((s.weight - Vec3::new(0.5, 0.0, 0.25)).abs().max_element() < 1e-6);
    }
}

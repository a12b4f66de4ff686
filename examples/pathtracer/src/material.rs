//! Materials: the Lambertian diffuse BRDF of `vzorek::brdf::Lambertian`, the physically
//! plausible Phong BRDF of `vzorek::brdf::Phong`, whose component selection strategy is chosen
//! on the command line, and the GGX rough conductor of `vzorek::brdf::RoughConductor` (sampled
//! by its bounded visible normals). Each is bound to the shading point once per vertex
//! ([`Material::at`], the library's `at(wo, n)`), and the integrator asks the bound [`Bsdf`]
//! for values, densities and samples.
//!
//! Surfaces reflect on both sides: the shading normal passed in is the geometric normal turned
//! toward `wo` (`vzorek::frame::face_forward`).
//!
//! The four per-vertex calls are `#[inline(always)]`: each is a `match` over the library's
//! calls, and as out-of-line functions they copied their results through memory (0.8 M
//! instructions for `sample` and `at`, 0.8 M for `eval` and `pdf`, over BENCHMARKS.md's
//! 64 × 64 Cornell-box run of #12).

use glam::{Vec2, Vec3};
use vzorek::brdf::{
    Fresnel, Lambertian, LambertianAt, Phong, PhongAt, RoughConductor, RoughConductorAt, Selection,
};

/// A surface's reflectance model.
#[derive(Debug, Clone, Copy)]
pub enum Material {
    /// vzorek's Lambertian, f = ρ / π.
    Diffuse(Lambertian),
    /// vzorek's Phong.
    Phong(Phong),
    /// vzorek's GGX rough conductor.
    RoughConductor(RoughConductor),
}

/// A [`Material`] bound to a shading point (`wo` and the normal): the library's `…At` values.
#[derive(Debug, Clone, Copy)]
pub enum Bsdf {
    /// A bound Lambertian.
    Diffuse(LambertianAt),
    /// A bound Phong.
    Phong(PhongAt),
    /// A bound rough conductor.
    RoughConductor(RoughConductorAt),
}

/// A sampled direction.
#[derive(Debug, Clone, Copy)]
pub struct Scattered {
    /// Unit direction away from the surface.
    pub wi: Vec3,
    /// What the throughput divides by (per steradian), as the library's `BrdfSample::pdf`.
    pub pdf: f32,
    /// The BRDF value f(wo, wi) (not multiplied by the cosine).
    pub value: Vec3,
    /// The path-throughput factor `value · cos θ / pdf`, the library's `BrdfSample::weight`
    /// ((value · cos) / pdf, 0 for a pdf that is not positive), so a subnormal pdf cannot make
    /// a zero channel 0 · ∞ = NaN.
    pub weight: Vec3,
    /// The density to use in MIS weights: the sample's pdf when it is one
    /// (`BrdfSample::density`), else [`Bsdf::pdf`] of `wi` (under `Selection::Value`, whose
    /// per-sample `pdf` is a resampling weight, not a density).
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
    /// The material bound at a shading point: `wo` and the shading normal `n` (both unit,
    /// same side). `None` when `wo` is not above the surface (nothing is reflected).
    #[inline(always)]
    pub fn at(&self, wo: Vec3, n: Vec3) -> Option<Bsdf> {
        match self {
            Material::Diffuse(lambertian) => lambertian.at(wo, n).map(Bsdf::Diffuse),
            Material::Phong(phong) => phong.at(wo, n).map(Bsdf::Phong),
            Material::RoughConductor(conductor) => conductor.at(wo, n).map(Bsdf::RoughConductor),
        }
    }
}

impl Bsdf {
    /// Samples `wi`; `u_select` and `selection` matter only for Phong.
    #[inline(always)]
    pub fn sample(&self, u_select: f32, u: Vec2, selection: Selection) -> Option<Scattered> {
        let s = match self {
            Bsdf::Diffuse(at) => at.sample(u)?,
            Bsdf::Phong(at) => at.sample(u_select, u, selection)?,
            Bsdf::RoughConductor(at) => at.sample(u)?,
        };
        Some(Scattered {
            wi: s.wi,
            pdf: s.pdf,
            value: s.value,
            weight: s.weight(),
            mis_pdf: s.density().unwrap_or_else(|| self.pdf(s.wi, selection)),
        })
    }

    /// f(wo, wi).
    #[inline(always)]
    pub fn eval(&self, wi: Vec3) -> Vec3 {
        match self {
            Bsdf::Diffuse(at) => at.eval(wi),
            Bsdf::Phong(at) => at.eval(wi),
            Bsdf::RoughConductor(at) => at.eval(wi),
        }
    }

    /// The density with which [`Bsdf::sample`] produces `wi` (for `Selection::Value`, the
    /// library's deterministic MIS stand-in).
    #[inline(always)]
    pub fn pdf(&self, wi: Vec3, selection: Selection) -> f32 {
        match self {
            Bsdf::Diffuse(at) => at.pdf(wi),
            Bsdf::Phong(at) => at.pdf(wi, selection),
            Bsdf::RoughConductor(at) => at.pdf(wi),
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
            .at(Vec3::Z, Vec3::Z)
            .unwrap()
            .sample(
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
        let diffuse = Material::Diffuse(Lambertian::new(Vec3::new(0.5, 0.0, 0.25)).unwrap());
        let s = diffuse
            .at(Vec3::Z, Vec3::Z)
            .unwrap()
            .sample(0.0, Vec2::new(0.3, 0.6), Selection::Reflectance)
            .unwrap();
        assert!((s.weight - Vec3::new(0.5, 0.0, 0.25)).abs().max_element() < 1e-6);
    }
}

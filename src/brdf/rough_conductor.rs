//! The GGX rough conductor: a microfacet BRDF (Cook & Torrance 1982; Walter, Marschner, Li &
//! Torrance 2007) over [`Ggx`], sampled by its bounded visible normals.
//!
//! ```text
//! f(wo, wi) = R · F(wo·h) · D(h) · G2(wo, wi) / (4 cos θ_o cos θ_i),   h = normalize(wo + wi),
//! ```
//!
//! with `R` the colour (Mitsuba 3's `specular_reflectance`), `F` the [`Fresnel`] factor and
//! `G2` the separable or height-correlated Smith term ([`Masking`]). It is zero unless both
//! directions are above the surface.

use glam::{Vec2, Vec3};

use super::fresnel::Fresnel;
use super::{BrdfSample, Component};
use crate::Error;
use crate::frame::Frame;
use crate::microfacet::Ggx;

/// Which Smith masking-shadowing term a [`RoughConductor`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Masking {
    /// `G1(wo) G1(wi)`, as Mitsuba 3's `roughconductor` (the default, so renders compare).
    Separable,
    /// `1/(1 + Λ(wo) + Λ(wi))` (Heitz 2014), slightly brighter at grazing angles.
    HeightCorrelated,
}

/// Which visible-normal sampler a [`RoughConductor`] draws `h` from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NormalSampling {
    /// Eto & Tokuyoshi's bounded VNDF (the default): fewer directions below the horizon.
    Bounded,
    /// The full VNDF of Heitz 2018 / Dupuy & Benyoub 2023 (what Mitsuba 3 samples).
    Visible,
}

/// A GGX rough conductor (metal) BRDF. Build it once, bind it to a shading point with
/// [`RoughConductor::at`], then `eval`, `pdf` and `sample` there.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::brdf::{Fresnel, RoughConductor};
///
/// let metal = RoughConductor::new(0.2, 0.2, Vec3::splat(0.9), Fresnel::Off)?;
/// let n = Vec3::Z;
/// let wo = Vec3::new(0.6, 0.0, 0.8);
/// let at = metal.at(wo, n).expect("wo is above the surface");
/// if let Some(s) = at.sample(Vec2::new(0.3, 0.6)) {
///     assert_eq!(s.pdf, at.pdf(s.wi));
///     assert_eq!(s.value, at.eval(s.wi));
///     assert!(s.weight().max_element() <= 0.9 + 1e-4); // F = 1: weight = R · G2 / G1 ≤ R
/// }
/// # Ok::<(), vzorek::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoughConductor {
    ggx: Ggx,
    reflectance: Vec3,
    fresnel: Fresnel,
    masking: Masking,
    sampling: NormalSampling,
}

/// A [`RoughConductor`] bound to one shading point: the frame of the normal and `wo` in it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoughConductorAt {
    brdf: RoughConductor,
    frame: Frame,
    /// `wo` in the local frame, unit, `z > 0`.
    wo: Vec3,
}

impl RoughConductor {
    /// A rough conductor with GGX roughness `alpha_x`, `alpha_y` (along the frame's tangents
    /// `x`, `y`), colour `reflectance` and the given Fresnel factor; separable masking and
    /// bounded VNDF sampling (change them with [`RoughConductor::with_masking`],
    /// [`RoughConductor::with_normal_sampling`]).
    ///
    /// # Errors
    ///
    /// * as [`Ggx::new`] for the roughness;
    /// * [`Error::OutOfRange`] `{ what: "reflectance", index: channel }` outside `[0, 1]`;
    /// * the [`Fresnel`] parameters' errors (`f0` outside `[0, 1]`, `eta ≤ 0`, `k < 0`, NaN).
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::{brdf::{Fresnel, RoughConductor}, Error};
    /// assert!(matches!(
    ///     RoughConductor::new(0.1, 0.1, Vec3::new(0.5, 1.5, 0.5), Fresnel::Off),
    ///     Err(Error::OutOfRange { what: "reflectance", index: 1, .. })
    /// ));
    /// ```
    pub fn new(
        alpha_x: f32,
        alpha_y: f32,
        reflectance: Vec3,
        fresnel: Fresnel,
    ) -> Result<RoughConductor, Error> {
        let ggx = Ggx::new(alpha_x, alpha_y)?;
        for (index, value) in reflectance.to_array().into_iter().enumerate() {
            if !(0.0..=1.0).contains(&value) {
                return Err(Error::OutOfRange {
                    what: "reflectance",
                    index,
                    value,
                    min: 0.0,
                    max: 1.0,
                });
            }
        }
        fresnel.validate()?;
        Ok(RoughConductor {
            ggx,
            reflectance,
            fresnel,
            masking: Masking::Separable,
            sampling: NormalSampling::Bounded,
        })
    }

    /// The same conductor with another masking-shadowing term.
    pub fn with_masking(self, masking: Masking) -> RoughConductor {
        RoughConductor { masking, ..self }
    }

    /// The same conductor with another visible-normal sampler.
    pub fn with_normal_sampling(self, sampling: NormalSampling) -> RoughConductor {
        RoughConductor { sampling, ..self }
    }

    /// The microfacet distribution.
    pub fn ggx(&self) -> Ggx {
        self.ggx
    }

    /// The colour `R`.
    pub fn reflectance(&self) -> Vec3 {
        self.reflectance
    }

    /// The BRDF at the shading point with normal `n` (normalised here) seen from `wo`, in the
    /// frame [`Frame::from_normal`] builds (its tangents orient an anisotropic `α`; use
    /// [`RoughConductor::at_frame`] to choose them). `None` when `wo` or `n` is zero or not
    /// finite, or `wo` is not above the surface: such a point reflects nothing.
    #[inline]
    pub fn at(&self, wo: Vec3, n: Vec3) -> Option<RoughConductorAt> {
        let n = crate::frame::unit_direction(n)?;
        self.at_frame(wo, Frame::from_unit_normal(n))
    }

    /// As [`RoughConductor::at`] in a given orthonormal frame (`frame.z` the normal, `x` the
    /// direction of `alpha_x`).
    #[inline]
    pub fn at_frame(&self, wo: Vec3, frame: Frame) -> Option<RoughConductorAt> {
        let wo = crate::frame::unit_direction(frame.to_local(wo))?;
        (wo.z > 0.0).then_some(RoughConductorAt {
            brdf: *self,
            frame,
            wo,
        })
    }
}

impl RoughConductorAt {
    /// `wi` in the local frame, unit, or `None` for a zero or non-finite `wi`.
    #[inline]
    fn local(&self, wi: Vec3) -> Option<Vec3> {
        crate::frame::unit_direction(self.frame.to_local(wi))
    }

    /// `f(wo, wi) = R F(wo·h) D(h) G2(wo, wi) / (4 cos θ_o cos θ_i)` (not multiplied by the
    /// cosine); 0 for `wi` on or below the surface or degenerate.
    #[inline]
    pub fn eval(&self, wi: Vec3) -> Vec3 {
        self.local(wi).map_or(Vec3::ZERO, |wi| self.eval_local(wi))
    }

    fn eval_local(&self, wi: Vec3) -> Vec3 {
        let wo = self.wo;
        if wi.z.is_nan() || wi.z <= 0.0 {
            return Vec3::ZERO;
        }
        let Some(h) = crate::frame::unit_direction(wo + wi) else {
            return Vec3::ZERO;
        };
        let ggx = &self.brdf.ggx;
        let g2 = match self.brdf.masking {
            Masking::Separable => ggx.g2_separable(wo, wi),
            Masking::HeightCorrelated => ggx.g2_height_correlated(wo, wi),
        };
        let scalar = ggx.d(h) * g2 / (4.0 * wo.z * wi.z);
        if !(scalar.is_finite() && scalar > 0.0) {
            return Vec3::ZERO;
        }
        self.brdf.reflectance * self.brdf.fresnel.reflectance(wo.dot(h)) * scalar
    }

    /// The density per steradian with which [`RoughConductorAt::sample`] returns `wi`: the
    /// reflected density of the chosen visible-normal sampler,
    /// [`Ggx::pdf_reflection_bounded`] or `D_wo(h)/(4 wo·h)`; 0 below the surface.
    #[inline]
    pub fn pdf(&self, wi: Vec3) -> f32 {
        self.local(wi).map_or(0.0, |wi| self.pdf_local(wi))
    }

    fn pdf_local(&self, wi: Vec3) -> f32 {
        if wi.z.is_nan() || wi.z <= 0.0 {
            return 0.0;
        }
        let ggx = &self.brdf.ggx;
        match self.brdf.sampling {
            NormalSampling::Bounded => ggx.pdf_reflection_bounded(self.wo, wi),
            NormalSampling::Visible => {
                let Some(h) = crate::frame::unit_direction(self.wo + wi) else {
                    return 0.0;
                };
                let cos = self.wo.dot(h);
                let value = ggx.pdf_visible_normal(self.wo, h) / (4.0 * cos);
                if value.is_finite() && cos > 0.0 {
                    value
                } else {
                    0.0
                }
            }
        }
    }

    /// A direction `wi = 2 (wo·h) h − wo` for a visible normal `h` drawn with `u`; `None`
    /// when it falls on or below the surface (that probability is absorbed: the estimator
    /// `value · cos θ_i / pdf` stays unbiased, as for [`super::Phong`]).
    ///
    /// The returned `pdf` and `value` are exactly [`RoughConductorAt::pdf`] and
    /// [`RoughConductorAt::eval`] of the returned `wi`.
    #[inline]
    pub fn sample(&self, u: Vec2) -> Option<BrdfSample> {
        let ggx = &self.brdf.ggx;
        let h = match self.brdf.sampling {
            NormalSampling::Bounded => ggx.sample_visible_normal_bounded(self.wo, u),
            NormalSampling::Visible => ggx.sample_visible_normal(self.wo, u),
        };
        let local = crate::frame::unit_direction(h * (2.0 * self.wo.dot(h)) - self.wo)?;
        if local.z <= 0.0 {
            return None;
        }
        let wi = self.frame.to_world(local);
        let pdf = self.pdf(wi);
        let value = self.eval(wi);
        let cos_theta = self.local(wi)?.z;
        (pdf > 0.0 && cos_theta > 0.0).then_some(BrdfSample {
            wi,
            pdf,
            pdf_is_density: true,
            value,
            cos_theta,
            component: Component::Glossy,
        })
    }

    /// The local `wo` (unit, `z > 0`).
    pub fn wo_local(&self) -> Vec3 {
        self.wo
    }
}

//! The physically plausible Phong BRDF: validation, evaluation, densities, albedo.
//!
//! The sampling strategies live in `selection.rs`; this file holds the model and the
//! per-direction quantities every strategy shares.

use core::f32::consts::FRAC_1_PI;

use glam::{Vec2, Vec3};

use super::albedo::glossy_albedo;
use super::{Component, Selection, unit_within_tolerance};
use crate::Error;
use crate::frame::Frame;
use crate::warp::{
    PHONG_EXPONENT_MAX, pdf_cosine_hemisphere, pdf_phong_lobe, sample_cosine_hemisphere,
    sample_phong_lobe_around,
};

/// The physically plausible (modified, normalised) Phong BRDF of Lafortune & Willems 1994:
///
/// ```text
/// f_r(ω_o, ω_i) = ρ_d / π + ρ_s (n+2)/(2π) · max(0, cos α)ⁿ,
/// cos α = ω_i · ω_r = 2 (ω_o·N)(ω_i·N) − ω_o·ω_i = 1 − |ω_i − ω_r|²/2,
/// ```
///
/// and 0 when `ω_o` or `ω_i` is on or below the surface (`· N ≤ 0`). The glossy term is
/// zero outside the lobe's hemisphere `cos α ≤ 0` for every exponent (including n = 0, where
/// it is `ρ_s/π` inside it), which is exactly the support of the Phong lobe sampler. The
/// offset `|ω_i − ω_r|²` is computed in a form symmetric in `ω_o`, `ω_i` (see
/// `lobe_offset_squared`), so `eval(wo, wi) == eval(wi, wo)` bit for bit (reciprocity), and
/// precisely enough for exponents up to 10⁷.
///
/// Bind it to a shading point with [`Phong::at`] (the shape of every BRDF of
/// [`crate::brdf`]); `eval`, `pdf`, `albedo`, `sample` and the `_component` functions of
/// `Phong` itself are one-line forwards to [`PhongAt`] for one-off calls.
///
/// All methods take any `wo`, `wi`, `n`: `n` is normalised; `wo` and `wi` are used as they
/// are when their squared length is within `1e-5` of 1 and normalised otherwise (the same
/// rule for both, so reciprocity survives); zero or non-finite vectors make the result 0
/// (`None` for sampling). Nothing panics, allocates or returns NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phong {
    diffuse: Vec3,
    specular: Vec3,
    exponent: f32,
    /// `(n+2)/(n+1)`: the glossy BRDF is `ρ_s · glossy_scale · pdf_phong_lobe`.
    glossy_scale: f32,
    /// `(c_d, c_s)` of [`Selection::Reflectance`].
    reflectance_split: (f32, f32),
    /// `(c_d, c_s)` of [`Selection::ReflectanceWithAbsorption`].
    absorption_split: (f32, f32),
    /// `(c_d, c_s)` of the mixture [`Phong::pdf`] returns for [`Selection::Value`].
    value_split: (f32, f32),
    /// `max ρ_d + max ρ_s < 1`: Russian roulette can absorb.
    absorbs: bool,
}

/// A [`Phong`] BRDF bound to one shading point ([`Phong::at`]): the normal, `wo` and the
/// mirror direction `ω_r` are computed once, and every method takes only what varies.
///
/// `wi` arguments follow the rule of [`Phong`]: used as given when their squared length is
/// within `1e-5` of 1, normalised otherwise, 0 (or `None`) when zero or not finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhongAt {
    brdf: Phong,
    shading: Shading,
}

/// The shading geometry of one `(wo, n)` pair with `wo` above the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Shading {
    pub(super) n: Vec3,
    pub(super) wo: Vec3,
    pub(super) cos_o: f32,
    /// The mirror direction `ω_r = 2 (ω_o·N) N − ω_o`, the glossy lobe's axis.
    pub(super) mirror: Vec3,
}

/// The quantities of one direction `wi` above the surface.
#[derive(Debug, Clone, Copy)]
pub(super) struct Densities {
    pub(super) wi: Vec3,
    pub(super) cos_i: f32,
    /// `pdf_cosine_hemisphere` of `wi`: `cos θ_i / π`.
    pub(super) diffuse_pdf: f32,
    /// `pdf_phong_lobe` of `wi` around `ω_r`: `(n+1)/(2π) cosⁿ α`, 0 for `cos α ≤ 0`.
    pub(super) glossy_pdf: f32,
}

/// A unit vector at angle `acos(cos)` from `+z`, for the warps' pdfs (which read `z`).
#[inline]
fn direction_at_cosine(cos: f32) -> Vec3 {
    let sin = libm::sqrtf(((1.0 - cos) * (1.0 + cos)).max(0.0));
    Vec3::new(sin, 0.0, cos)
}

/// `|ω_i − ω_r|² = 2 (1 − cos α)`, computed as `|h_t|² + (cos θ_i − cos θ_o)²` where `h_t` is
/// the tangential part of `h = ω_o + ω_i` (the normal part of `ω_i − ω_r` is
/// `cos θ_i − cos θ_o`). Every operation is symmetric in `ω_o`, `ω_i`, so the BRDF is
/// reciprocal bit for bit; and unlike `cos α = 2 cos θ_o cos θ_i − ω_o·ω_i`, the offset keeps
/// its relative precision near the mirror direction, where a lobe of exponent 10⁶ changes by
/// 6 % per unit in the last place of `cos α`.
#[inline]
fn lobe_offset_squared(shading: &Shading, wi: Vec3, cos_i: f32) -> f32 {
    let h = shading.wo + wi;
    let tangential = h - shading.n * (shading.cos_o + cos_i);
    let normal_gap = cos_i - shading.cos_o;
    tangential.length_squared() + normal_gap * normal_gap
}

/// The lobe-frame direction at offset `d² = |ω_i − ω_r|² < 2` from the axis:
/// `cos α = 1 − d²/2`, `sin² α = d² (1 − d²/4)`, so that [`pdf_phong_lobe`], which reads
/// `sin² α = x² + y²` near the axis, gets full precision.
#[inline]
fn lobe_direction(offset_squared: f32) -> Vec3 {
    let cos_alpha = 1.0 - 0.5 * offset_squared;
    let sin2_alpha = (offset_squared * (1.0 - 0.25 * offset_squared)).max(0.0);
    Vec3::new(libm::sqrtf(sin2_alpha), 0.0, cos_alpha)
}

impl Shading {
    /// `None` when `wo` or `n` is degenerate or `wo` is on or below the surface.
    #[inline]
    pub(super) fn new(wo: Vec3, n: Vec3) -> Option<Shading> {
        let n = crate::frame::unit_direction(n)?;
        let wo = unit_within_tolerance(wo)?;
        let cos_o = wo.dot(n).min(1.0);
        if cos_o.is_nan() || cos_o <= 0.0 {
            return None;
        }
        let mirror = n * (2.0 * cos_o) - wo;
        Some(Shading {
            n,
            wo,
            cos_o,
            mirror,
        })
    }
}

impl Phong {
    /// A Phong BRDF with diffuse reflectance `ρ_d = diffuse`, specular reflectance
    /// `ρ_s = specular` and exponent `n = exponent`.
    ///
    /// Errors, in this order: [`Error::OutOfRange`] `{ what: "diffuse" | "specular", index:
    /// channel }` for a channel outside `[0, 1]` (NaN included);
    /// [`Error::EnergyNotConserved`] `{ channel, diffuse, specular }` when `ρ_d + ρ_s > 1`
    /// (the `f32` sum, so `0.6 + 0.4` passes); [`Error::NonFinite`] / [`Error::Negative`]
    /// `{ what: "exponent" }`, and [`Error::OutOfRange`] for an exponent above
    /// [`PHONG_EXPONENT_MAX`] (10⁷, where the lobe sampler clamps).
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::{brdf::Phong, Error};
    /// assert!(Phong::new(Vec3::splat(0.6), Vec3::splat(0.4), 0.0).is_ok());
    /// let e = Phong::new(Vec3::new(0.2, 0.7, 0.1), Vec3::splat(0.4), 10.0).unwrap_err();
    /// assert_eq!(e, Error::EnergyNotConserved { channel: 1, diffuse: 0.7, specular: 0.4 });
    /// assert!(matches!(
    ///     Phong::new(Vec3::new(0.5, -0.1, 0.5), Vec3::ZERO, 1.0),
    ///     Err(Error::OutOfRange { what: "diffuse", index: 1, .. })
    /// ));
    /// assert!(matches!(Phong::new(Vec3::ZERO, Vec3::ZERO, f32::NAN), Err(Error::NonFinite { .. })));
    /// ```
    pub fn new(diffuse: Vec3, specular: Vec3, exponent: f32) -> Result<Phong, Error> {
        for (what, rho) in [("diffuse", diffuse), ("specular", specular)] {
            for (index, value) in rho.to_array().into_iter().enumerate() {
                if !(0.0..=1.0).contains(&value) {
                    return Err(Error::OutOfRange {
                        what,
                        index,
                        value,
                        min: 0.0,
                        max: 1.0,
                    });
                }
            }
        }
        for channel in 0..3 {
            let (d, s) = (diffuse[channel], specular[channel]);
            if d + s > 1.0 {
                return Err(Error::EnergyNotConserved {
                    channel,
                    diffuse: d,
                    specular: s,
                });
            }
        }
        validate_exponent(exponent)?;
        Ok(Phong::from_valid(diffuse, specular, exponent))
    }

    fn from_valid(diffuse: Vec3, specular: Vec3, exponent: f32) -> Phong {
        let (max_d, max_s) = (diffuse.max_element(), specular.max_element());
        let (sum_d, sum_s) = (diffuse.element_sum(), specular.element_sum());
        let split = |d: f32, s: f32| {
            let total = d + s;
            if total > 0.0 {
                (d / total, s / total)
            } else {
                (0.0, 0.0)
            }
        };
        let absorption_split = if max_d + max_s > 1.0 {
            split(max_d, max_s)
        } else {
            (max_d, max_s)
        };
        Phong {
            diffuse,
            specular,
            exponent,
            glossy_scale: (exponent + 2.0) / (exponent + 1.0),
            reflectance_split: split(max_d, max_s),
            absorption_split,
            value_split: split(sum_d, sum_s),
            absorbs: max_d + max_s < 1.0,
        }
    }

    /// Whether [`Selection::ReflectanceWithAbsorption`] can absorb: `max ρ_d + max ρ_s < 1`.
    pub fn absorbs(&self) -> bool {
        self.absorbs
    }

    /// The diffuse reflectance `ρ_d`.
    pub fn diffuse(&self) -> Vec3 {
        self.diffuse
    }

    /// The specular reflectance `ρ_s`.
    pub fn specular(&self) -> Vec3 {
        self.specular
    }

    /// The Phong exponent `n`.
    pub fn exponent(&self) -> f32 {
        self.exponent
    }

    /// The component probabilities `(c_d, c_s)` of a strategy (see [`Selection`]):
    /// `m_d/(m_d+m_s)` and `m_s/(m_d+m_s)` for `Reflectance`; `m_d`, `m_s` for
    /// `ReflectanceWithAbsorption` (normalised when their sum exceeds 1); and for `Value`
    /// the weights of the mixture that [`Phong::pdf`] returns, `L(ρ_k)/(L(ρ_d)+L(ρ_s))` with
    /// `L` the channel sum. `(0, 0)` for a black material.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::brdf::{Phong, Selection};
    /// let p = Phong::new(Vec3::new(0.5, 0.2, 0.1), Vec3::splat(0.25), 10.0)?;
    /// assert_eq!(p.selection_probabilities(Selection::Reflectance), (0.5 / 0.75, 0.25 / 0.75));
    /// assert_eq!(p.selection_probabilities(Selection::ReflectanceWithAbsorption), (0.5, 0.25));
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    pub fn selection_probabilities(&self, selection: Selection) -> (f32, f32) {
        match selection {
            Selection::Reflectance => self.reflectance_split,
            Selection::ReflectanceWithAbsorption => self.absorption_split,
            Selection::Value => self.value_split,
        }
    }

    /// The BRDF at the shading point with normal `n` (normalised here) seen from `wo`: the
    /// frame is built once, and [`PhongAt::eval`], [`PhongAt::pdf`] and [`PhongAt::sample`]
    /// take only `wi` (or the random numbers). `None` when `wo` or `n` is zero or not finite, or
    /// `wo` is on or below the surface (`wo · n ≤ 0`): such a point reflects nothing. For a
    /// two-sided surface pass `n` turned toward `wo`, [`crate::frame::face_forward`]`(n, wo)`.
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::brdf::{Phong, Selection};
    /// let plastic = Phong::new(Vec3::splat(0.5), Vec3::splat(0.3), 40.0)?;
    /// let at = plastic.at(Vec3::new(0.6, 0.0, 0.8), Vec3::Z).expect("wo is above the surface");
    /// let s = at.sample(0.7, Vec2::new(0.3, 0.9), Selection::Reflectance).unwrap();
    /// assert_eq!(s.pdf, at.pdf(s.wi, Selection::Reflectance));
    /// assert_eq!(s.value, at.eval(s.wi));
    /// assert!(plastic.at(Vec3::new(0.6, 0.0, -0.8), Vec3::Z).is_none()); // wo below
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn at(&self, wo: Vec3, n: Vec3) -> Option<PhongAt> {
        Some(PhongAt {
            brdf: *self,
            shading: Shading::new(wo, n)?,
        })
    }

    /// `f_r(ω_o, ω_i)`: [`PhongAt::eval`] at `self.at(wo, n)`, 0 where that is `None`.
    pub fn eval(&self, wo: Vec3, wi: Vec3, n: Vec3) -> Vec3 {
        self.at(wo, n).map_or(Vec3::ZERO, |at| at.eval(wi))
    }

    /// The density of `wi` under `selection`: [`PhongAt::pdf`] at `self.at(wo, n)`, 0 where
    /// that is `None`.
    pub fn pdf(&self, wo: Vec3, wi: Vec3, n: Vec3, selection: Selection) -> f32 {
        self.at(wo, n).map_or(0.0, |at| at.pdf(wi, selection))
    }

    /// The directional albedo: [`PhongAt::albedo`] at `self.at(wo, n)`, 0 where that is `None`.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::brdf::Phong;
    /// let p = Phong::new(Vec3::splat(0.3), Vec3::splat(0.7), 50.0)?;
    /// assert!((p.albedo(Vec3::Z, Vec3::Z) - Vec3::ONE).abs().max_element() < 1e-6);
    /// assert!(p.albedo(Vec3::new(0.99, 0.0, 0.141), Vec3::Z).x < 0.6); // grazing: clipped
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    pub fn albedo(&self, wo: Vec3, n: Vec3) -> Vec3 {
        self.at(wo, n).map_or(Vec3::ZERO, |at| at.albedo())
    }

    /// One component's term: [`PhongAt::eval_component`] at `self.at(wo, n)`.
    pub fn eval_component(&self, component: Component, wo: Vec3, wi: Vec3, n: Vec3) -> Vec3 {
        self.at(wo, n)
            .map_or(Vec3::ZERO, |at| at.eval_component(component, wi))
    }

    /// One component's density: [`PhongAt::pdf_component`] at `self.at(wo, n)`.
    pub fn pdf_component(&self, component: Component, wo: Vec3, wi: Vec3, n: Vec3) -> f32 {
        self.at(wo, n)
            .map_or(0.0, |at| at.pdf_component(component, wi))
    }

    /// One component's direction: [`PhongAt::sample_component`] at `self.at(wo, n)`.
    pub fn sample_component(
        &self,
        component: Component,
        wo: Vec3,
        n: Vec3,
        u: Vec2,
    ) -> Option<Vec3> {
        self.at(wo, n)?.sample_component(component, u)
    }

    /// The direction of `component`'s sampler for `u`, with its densities; `None` under the
    /// horizon.
    #[inline]
    pub(super) fn draw(
        &self,
        component: Component,
        shading: &Shading,
        u: Vec2,
    ) -> Option<Densities> {
        let wi = match component {
            // `shading.n` is unit already: `Frame::from_normal` would normalise it again.
            Component::Diffuse => {
                Frame::from_unit_normal(shading.n).to_world(sample_cosine_hemisphere(u))
            }
            Component::Glossy => sample_phong_lobe_around(shading.mirror, u, self.exponent),
        };
        self.densities_of_unit(shading, wi)
    }

    /// [`Densities`] of a caller's `wi` (normalised if needed); `None` below the surface.
    #[inline]
    pub(super) fn densities(&self, shading: &Shading, wi: Vec3) -> Option<Densities> {
        self.densities_of_unit(shading, unit_within_tolerance(wi)?)
    }

    #[inline]
    fn densities_of_unit(&self, shading: &Shading, wi: Vec3) -> Option<Densities> {
        let cos_i = wi.dot(shading.n).min(1.0);
        if cos_i.is_nan() || cos_i <= 0.0 {
            return None;
        }
        let glossy_pdf = match lobe_offset_squared(shading, wi, cos_i) {
            d2 if d2 < 2.0 => pdf_phong_lobe(lobe_direction(d2), self.exponent),
            _ => 0.0,
        };
        Some(Densities {
            wi,
            cos_i,
            diffuse_pdf: pdf_cosine_hemisphere(direction_at_cosine(cos_i)),
            glossy_pdf,
        })
    }

    /// `c_d p_d + c_s p_s` for the strategy's split.
    #[inline]
    pub(super) fn combined_pdf(&self, d: &Densities, selection: Selection) -> f32 {
        let (c_d, c_s) = self.selection_probabilities(selection);
        c_d * d.diffuse_pdf + c_s * d.glossy_pdf
    }

    /// `ρ_d / π`.
    #[inline]
    pub(super) fn diffuse_value(&self) -> Vec3 {
        self.diffuse * FRAC_1_PI
    }

    /// `ρ_s (n+2)/(2π) cosⁿ α`, from the lobe density `(n+1)/(2π) cosⁿ α` at the same `α`.
    #[inline]
    pub(super) fn glossy_value(&self, glossy_pdf: f32) -> Vec3 {
        self.specular * (self.glossy_scale * glossy_pdf)
    }
}

impl PhongAt {
    /// The BRDF.
    #[inline]
    pub fn brdf(&self) -> &Phong {
        &self.brdf
    }

    /// The unit normal.
    #[inline]
    pub fn normal(&self) -> Vec3 {
        self.shading.n
    }

    /// The unit `wo` (`wo · n > 0`).
    #[inline]
    pub fn wo(&self) -> Vec3 {
        self.shading.wo
    }

    /// The mirror direction `ω_r = 2 (ω_o·N) N − ω_o`, the glossy lobe's axis.
    #[inline]
    pub fn mirror(&self) -> Vec3 {
        self.shading.mirror
    }

    /// `f_r(ω_o, ω_i)` per channel (see [`Phong`]); 0 when `wi` is on or below the surface,
    /// or degenerate.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::brdf::Phong;
    /// let p = Phong::new(Vec3::splat(0.5), Vec3::splat(0.5), 10.0)?;
    /// let at = p.at(Vec3::new(0.6, 0.0, 0.8), Vec3::Z).unwrap();
    /// let mirror = Vec3::new(-0.6, 0.0, 0.8);
    /// let peak = 0.5 / core::f32::consts::PI + 0.5 * 12.0 / core::f32::consts::TAU;
    /// assert!((at.eval(mirror).x - peak).abs() < 1e-5);
    /// assert_eq!(at.eval(-mirror), Vec3::ZERO); // below the surface
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn eval(&self, wi: Vec3) -> Vec3 {
        match self.brdf.densities(&self.shading, wi) {
            Some(d) => self.brdf.diffuse_value() + self.brdf.glossy_value(d.glossy_pdf),
            None => Vec3::ZERO,
        }
    }

    /// The density of `wi` per unit solid angle under `selection`:
    /// `c_d cos θ_i/π + c_s (n+1)/(2π) cosⁿ α` with the `(c_d, c_s)` of
    /// [`Phong::selection_probabilities`], 0 below the surface. For the two reflectance
    /// strategies this is bit for bit the `pdf` of the sample that produced `wi`, the density
    /// with which [`PhongAt::sample`] returns it; for [`Selection::Value`] it is the
    /// deterministic stand-in for MIS weights (see [`Selection::Value`] and
    /// [`BrdfSample::pdf_is_density`](super::BrdfSample::pdf_is_density)).
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::brdf::{Phong, Selection};
    /// let p = Phong::new(Vec3::splat(0.5), Vec3::splat(0.5), 10.0)?;
    /// let at = p.at(Vec3::new(0.6, 0.0, 0.8), Vec3::Z).unwrap();
    /// let mirror = Vec3::new(-0.6, 0.0, 0.8);
    /// // At the mirror direction: ½ · cos θ/π + ½ · (n+1)/(2π).
    /// let expected = 0.5 * 0.8 / core::f32::consts::PI + 0.5 * 11.0 / core::f32::consts::TAU;
    /// assert!((at.pdf(mirror, Selection::Reflectance) - expected).abs() < 1e-5);
    /// assert_eq!(at.pdf(-mirror, Selection::Reflectance), 0.0);
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn pdf(&self, wi: Vec3, selection: Selection) -> f32 {
        match self.brdf.densities(&self.shading, wi) {
            Some(d) => self.brdf.combined_pdf(&d, selection),
            None => 0.0,
        }
    }

    /// The directional albedo `∫ f_r(ω_o, ω_i) cos θ_i dω_i = ρ_d + ρ_s G(n, θ_o)`, with the
    /// lobe's clipped albedo `G` from the deterministic quadrature of
    /// [`glossy_albedo`](super::glossy_albedo) (≤ 1, equal to 1 at normal incidence).
    #[inline]
    pub fn albedo(&self) -> Vec3 {
        self.brdf.diffuse
            + self.brdf.specular * glossy_albedo(self.brdf.exponent, self.shading.cos_o)
    }

    /// One component's BRDF term: `ρ_d/π` or `ρ_s (n+2)/(2π) cosⁿ α`, 0 where
    /// [`PhongAt::eval`] is 0. The two sum to `eval`.
    #[inline]
    pub fn eval_component(&self, component: Component, wi: Vec3) -> Vec3 {
        match self.brdf.densities(&self.shading, wi) {
            Some(d) => match component {
                Component::Diffuse => self.brdf.diffuse_value(),
                Component::Glossy => self.brdf.glossy_value(d.glossy_pdf),
            },
            None => Vec3::ZERO,
        }
    }

    /// One component's sampling density at `wi`: `cos θ_i/π` or `(n+1)/(2π) cosⁿ α`, 0 below
    /// the surface (where its sampler's directions are dropped).
    #[inline]
    pub fn pdf_component(&self, component: Component, wi: Vec3) -> f32 {
        match self.brdf.densities(&self.shading, wi) {
            Some(d) => match component {
                Component::Diffuse => d.diffuse_pdf,
                Component::Glossy => d.glossy_pdf,
            },
            None => 0.0,
        }
    }

    /// A direction from one component's sampler: the cosine-weighted hemisphere around `n`
    /// or the Phong lobe around `ω_r` ([`crate::warp::around`]). `None` when the glossy
    /// direction falls under the tangent plane. For callers who compose their own selection
    /// (the tests use it for the variants of Křivánek's notes).
    #[inline]
    pub fn sample_component(&self, component: Component, u: Vec2) -> Option<Vec3> {
        self.brdf.draw(component, &self.shading, u).map(|d| d.wi)
    }

    /// The shading geometry, for the selection strategies.
    #[inline]
    pub(super) fn shading(&self) -> &Shading {
        &self.shading
    }
}

/// The exponent is finite, ≥ 0 and at most [`PHONG_EXPONENT_MAX`].
fn validate_exponent(exponent: f32) -> Result<(), Error> {
    let what = "exponent";
    if !exponent.is_finite() {
        return Err(Error::NonFinite {
            what,
            index: 0,
            value: exponent,
        });
    }
    if exponent < 0.0 {
        return Err(Error::Negative {
            what,
            index: 0,
            value: exponent,
        });
    }
    if exponent > PHONG_EXPONENT_MAX {
        return Err(Error::OutOfRange {
            what,
            index: 0,
            value: exponent,
            min: 0.0,
            max: PHONG_EXPONENT_MAX,
        });
    }
    Ok(())
}

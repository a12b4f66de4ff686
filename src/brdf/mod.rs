//! BRDFs: the physically plausible Phong model and its component-selection strategies, and
//! the GGX rough conductor [`RoughConductor`] (bound to a shading point with
//! [`RoughConductor::at`]).
//!
//! [`Phong`] is the modified Phong BRDF of Lafortune & Willems (1994) / Lewis (1994),
//!
//! ```text
//! f_r(ω_o, ω_i) = ρ_d / π + ρ_s (n + 2) / (2π) · cosⁿ α,   cos α = ω_i · ω_r,
//! ω_r = 2 (ω_o · N) N − ω_o   (the mirror direction of ω_o),
//! ```
//!
//! with `ρ_d + ρ_s ≤ 1` per channel. A path tracer shoots one secondary ray, so a sample
//! picks *one* component (diffuse or glossy) and samples only it; [`Selection`] names the
//! three ways of picking offered here, each with an unbiased estimator (proved by the
//! tests in `tests/brdf_*.rs`):
//!
//! | strategy | picks | [`BrdfSample::pdf`] |
//! |---|---|---|
//! | [`Selection::Reflectance`] | by `max ρ_d : max ρ_s` | combined density, equal to [`Phong::pdf`] |
//! | [`Selection::ReflectanceWithAbsorption`] | Russian roulette on `max ρ_d`, `max ρ_s` | combined (sub-)density, equal to [`Phong::pdf`] |
//! | [`Selection::Value`] | resampling between one candidate per component | reciprocal contribution weight (see [`Selection::Value`]) |
//!
//! The estimator of the reflected radiance is always
//! `value · cos θ_i / pdf · L_i(ω_i)` with `value` = the whole BRDF at `ω_i`
//! (not multiplied by the cosine, not divided by the pdf); see [`BrdfSample::weight`].
//!
//! ```
//! use glam::{Vec2, Vec3};
//! use vzorek::brdf::{Phong, Selection};
//!
//! let plastic = Phong::new(Vec3::splat(0.5), Vec3::splat(0.3), 40.0)?;
//! let n = Vec3::Z;
//! let wo = Vec3::new(0.6, 0.0, 0.8);
//! if let Some(s) = plastic.sample(wo, n, 0.7, Vec2::new(0.3, 0.9), Selection::Reflectance) {
//!     assert!(s.pdf > 0.0 && s.wi.dot(n) > 0.0);
//!     assert_eq!(s.pdf, plastic.pdf(wo, s.wi, n, Selection::Reflectance));
//!     let throughput = s.weight(); // value · cos θ_i / pdf
//!     assert!(throughput.is_finite());
//! }
//! # Ok::<(), vzorek::Error>(())
//! ```

//! A new BRDF goes in its own file here with `eval`, `pdf` and `sample` side by side (the
//! density per unit solid angle, the value not multiplied by the cosine), a validating
//! constructor, and χ², albedo and unbiasedness tests in `tests/brdf_*.rs`.

mod albedo;
mod fresnel;
mod phong;
mod rough_conductor;
mod selection;

pub use albedo::{glossy_albedo, glossy_fraction_below_horizon};
pub use fresnel::Fresnel;
pub use phong::Phong;
pub use rough_conductor::{Masking, NormalSampling, RoughConductor, RoughConductorAt};

use glam::Vec3;

/// How [`Phong::sample`] chooses between the diffuse and the glossy component.
///
/// With `m_d = max(ρ_d.rgb)` and `m_s = max(ρ_s.rgb)` (`pd`, `ps` in Křivánek's notes):
///
/// * [`Reflectance`](Selection::Reflectance) and
///   [`ReflectanceWithAbsorption`](Selection::ReflectanceWithAbsorption) pick component k
///   with a fixed probability `c_k`, sample `ω ~ p_k` and return the *combined* density
///   `p(ω) = c_d p_d(ω) + c_s p_s(ω)` with the whole BRDF as `value`. This is Veach's
///   one-sample model with the balance heuristic: the weight `m_k = c_k p_k / p` turns
///   `m_k f cos / (c_k p_k)` into `f cos / p`, whichever component was drawn, so
///   `E[value · cos / pdf] = ∫ f cos dω` wherever `p > 0`, and `p > 0` wherever `f > 0`.
/// * [`Value`](Selection::Value) resamples: see its own documentation.
///
/// A glossy direction under the tangent plane has BRDF value 0 and is counted as absorbed:
/// the reflectance strategies return `None`, and `Value` gives that candidate weight 0 (so
/// it is never chosen, and `None` only if the other candidate has weight 0 too). Since `p`
/// counts only directions that are returned, the estimators stay unbiased: the lost lobe
/// mass contributes 0, and it would have contributed `f cos = 0` anyway. How much of the
/// lobe is lost is [`glossy_fraction_below_horizon`]; the tests measure it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Selection {
    /// `c_d = m_d / (m_d + m_s)`, `c_s = 1 − c_d`: `u_select < c_d` picks diffuse. Never
    /// absorbs, except the glossy directions that fall under the horizon.
    Reflectance,
    /// Russian roulette: `u_select < m_d` picks diffuse, `u_select < m_d + m_s` glossy, and
    /// otherwise the path is absorbed (`None`). So `c_d = m_d`, `c_s = m_s` — the only
    /// reading under which the notes' "pdf × pd" is right. (When `m_d + m_s > 1`, possible
    /// for coloured materials such as ρ_d = (1,0,0), ρ_s = (0,1,0), both are divided by
    /// `m_d + m_s` and nothing is absorbed.) `pdf` integrates to `c_d + c_s ≤ 1`: it is the
    /// density of the directions returned, the rest of the probability being absorption.
    ReflectanceWithAbsorption,
    /// The selection of Embree's example renderer: draw one candidate direction from *every*
    /// component (`X_d ~ p_d`, `X_s ~ p_s`, both from the same `u`), give each the weight
    /// of its own one-sample estimate in its own direction, on the channel sum `L`,
    ///
    /// ```text
    /// w_k = L(f_k(X_k)) cos θ(X_k) / p_k(X_k)      (0 when X_k is under the horizon),
    /// ```
    ///
    /// and pick `J = k` with probability `w_k / (w_d + w_s)` (by `u_select`).
    ///
    /// **Derivation of the unbiased weight** (generalised resampled importance sampling,
    /// Talbot et al. 2005; Lin et al. 2022, "Generalized Resampled Importance Sampling").
    /// Take the target `ĝ(ω) = L(f(ω)) cos θ` and the MIS weights
    /// `m_k(ω) = L(f_k(ω)) / L(f(ω))`, which are ≥ 0 and sum to 1 wherever `f > 0`
    /// because `L` is linear; then `w_k = m_k(X_k) ĝ(X_k) / p_k(X_k)`. Returning
    /// `Y = X_J` with the contribution weight `W = (w_d + w_s) / ĝ(Y)`, any integrand h
    /// with support inside `ĝ > 0` satisfies
    ///
    /// ```text
    /// E[h(Y) W] = E[ Σ_k (w_k / Σw) · h(X_k) Σw / ĝ(X_k) ] = Σ_k E[ m_k(X_k) h(X_k) / p_k(X_k) ]
    ///           = Σ_k ∫ m_k h dω = ∫ h dω,
    /// ```
    ///
    /// using only the marginals of `X_d`, `X_s` (so reusing one `u` for both is fine). With
    /// `h = f cos` per channel, `value · cos / pdf = f(Y) cos θ_Y · W` is unbiased when
    /// `pdf = 1 / W = L(f(Y)) cos θ_Y / (w_d + w_s)`. For a grey material every channel of
    /// the estimate is `(w_d + w_s)/3 = ρ_d + ρ_s (n+2)/(n+1) cos θ(X_s)` (the cosine taken as 0
    /// under the horizon) whichever candidate
    /// is chosen: the sum of both one-component estimates, which is why its variance is low.
    ///
    /// **What `pdf` means here.** [`BrdfSample::pdf`] is `1 / W`: a per-sample quantity that
    /// depends on the discarded candidate, so it is *not* the density of `wi` (that marginal
    /// density, `p_k(ω) E[w_k / Σw | X_k = ω]` summed over k, has no closed form). It is
    /// right for `value · cos / pdf`, and `h · W` is unbiased for any integrand h, including
    /// MIS-weighted ones. [`Phong::pdf`] with `Value` returns a deterministic stand-in for
    /// MIS weights: the mixture `c_d p_d + c_s p_s` with `c_k ∝ L(ρ_k)`. Balance-heuristic
    /// weights computed from it on both sides sum to one, so MIS stays unbiased; use that
    /// function, not `BrdfSample::pdf`, inside the MIS weight.
    Value,
}

/// The BRDF component a sample came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Component {
    /// The Lambertian term `ρ_d / π`, sampled with the cosine-weighted hemisphere.
    Diffuse,
    /// The lobe `ρ_s (n + 2) / (2π) cosⁿ α`, sampled with the Phong lobe around `ω_r`.
    Glossy,
}

/// One sampled direction of a BRDF, with what an estimator needs.
///
/// Whenever [`Phong::sample`] returns one: `wi` is a unit vector with `cos_theta > 0`,
/// `pdf` is finite and > 0, `value` is finite and ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrdfSample {
    /// The sampled direction `ω_i`, unit length, pointing away from the surface.
    pub wi: Vec3,
    /// The density the estimator divides by, per unit solid angle (see [`Selection`] for
    /// what it is under each strategy).
    pub pdf: f32,
    /// The whole BRDF `f_r(ω_o, ω_i)`: not multiplied by the cosine, not divided by `pdf`.
    pub value: Vec3,
    /// `ω_i · N` with the normalised normal.
    pub cos_theta: f32,
    /// The component whose sampler produced `wi`.
    pub component: Component,
}

impl BrdfSample {
    /// The path-throughput factor `value · cos θ_i / pdf`, an unbiased one-sample estimate
    /// of the directional albedo (and of the reflected radiance when multiplied by `L_i`).
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::brdf::{Phong, Selection};
    /// let white = Phong::new(Vec3::ONE, Vec3::ZERO, 1.0)?;
    /// let s = white.sample(Vec3::Z, Vec3::Z, 0.5, Vec2::new(0.3, 0.6), Selection::Reflectance).unwrap();
    /// assert!((s.weight() - Vec3::ONE).abs().max_element() < 1e-5); // Lambertian: ρ_d exactly
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn weight(&self) -> Vec3 {
        // `(value · cos) / pdf`, not `value · (cos / pdf)`: with a tiny reflectance the pdf
        // can be subnormal, `cos / pdf` overflows and a zero channel becomes 0 · ∞ = NaN.
        if self.pdf.is_nan() || self.pdf <= 0.0 {
            return Vec3::ZERO;
        }
        self.value * self.cos_theta / self.pdf
    }
}

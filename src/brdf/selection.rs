//! [`PhongAt::sample`]: the three component-selection strategies of [`Selection`], and why
//! each is unbiased.
//!
//! With `m_d = max(ρ_d.rgb)` and `m_s = max(ρ_s.rgb)` (`pd`, `ps` in Křivánek's notes):
//!
//! ## Reflectance and ReflectanceWithAbsorption
//!
//! [`Selection::Reflectance`] and [`Selection::ReflectanceWithAbsorption`] pick component k
//! with a fixed probability `c_k`, sample `ω ~ p_k` and return the *combined* density
//! `p(ω) = c_d p_d(ω) + c_s p_s(ω)` with the whole BRDF as `value`. This is Veach's
//! one-sample model with the balance heuristic: the weight `m_k = c_k p_k / p` turns
//! `m_k f cos / (c_k p_k)` into `f cos / p`, whichever component was drawn, so
//! `E[value · cos / pdf] = ∫ f cos dω` wherever `p > 0`, and `p > 0` wherever `f > 0`.
//!
//! `Reflectance` takes `c_d = m_d / (m_d + m_s)`, `c_s = 1 − c_d`. `ReflectanceWithAbsorption`
//! is Russian roulette: `u_select < m_d` picks diffuse, `u_select < m_d + m_s` glossy, and
//! otherwise the path is absorbed (`None`). So `c_d = m_d`, `c_s = m_s`, the only reading under
//! which the notes' "pdf × pd" is right. (When `m_d + m_s > 1`, possible for coloured
//! materials such as ρ_d = (1,0,0), ρ_s = (0,1,0), both are divided by `m_d + m_s` and nothing
//! is absorbed.) Its `pdf` integrates to `c_d + c_s ≤ 1`: it is the density of the directions
//! returned, the rest of the probability being absorption.
//!
//! ## Value
//!
//! The selection of Embree's example renderer: draw one candidate direction from *every*
//! component (`X_d ~ p_d`, `X_s ~ p_s`, both from the same `u`), give each the weight of its
//! own one-sample estimate in its own direction, on the channel sum `L`,
//!
//! ```text
//! w_k = L(f_k(X_k)) cos θ(X_k) / p_k(X_k)      (0 when X_k is under the horizon),
//! ```
//!
//! and pick `J = k` with probability `w_k / (w_d + w_s)` (by `u_select`).
//!
//! **Derivation of the unbiased weight** (generalised resampled importance sampling, Talbot
//! et al. 2005; Lin et al. 2022, "Generalized Resampled Importance Sampling"). Take the target
//! `ĝ(ω) = L(f(ω)) cos θ` and the MIS weights `m_k(ω) = L(f_k(ω)) / L(f(ω))`, which are ≥ 0 and
//! sum to 1 wherever `f > 0` because `L` is linear; then `w_k = m_k(X_k) ĝ(X_k) / p_k(X_k)`.
//! Returning `Y = X_J` with the contribution weight `W = (w_d + w_s) / ĝ(Y)`, any integrand h
//! with support inside `ĝ > 0` satisfies
//!
//! ```text
//! E[h(Y) W] = E[ Σ_k (w_k / Σw) · h(X_k) Σw / ĝ(X_k) ] = Σ_k E[ m_k(X_k) h(X_k) / p_k(X_k) ]
//!           = Σ_k ∫ m_k h dω = ∫ h dω,
//! ```
//!
//! using only the marginals of `X_d`, `X_s` (so reusing one `u` for both is fine). With
//! `h = f cos` per channel, `value · cos / pdf = f(Y) cos θ_Y · W` is unbiased when
//! `pdf = 1 / W = L(f(Y)) cos θ_Y / (w_d + w_s)`. For a grey material every channel of the
//! estimate is `(w_d + w_s)/3 = ρ_d + ρ_s (n+2)/(n+1) cos θ(X_s)` (the cosine taken as 0 under
//! the horizon) whichever candidate is chosen: the sum of both one-component estimates, which
//! is why its variance is low.
//!
//! **What `pdf` means here.** [`BrdfSample::pdf`] is `1 / W`: a per-sample quantity that
//! depends on the discarded candidate, so it is *not* the density of `wi` (that marginal
//! density, `p_k(ω) E[w_k / Σw | X_k = ω]` summed over k, has no closed form), and the sample
//! says so: [`BrdfSample::pdf_is_density`] is false and [`BrdfSample::density`] is `None`. It
//! is right for `value · cos / pdf`, and `h · W` is unbiased for any integrand h, including
//! MIS-weighted ones. [`PhongAt::pdf`] with `Value` returns a deterministic stand-in for MIS
//! weights: the mixture `c_d p_d + c_s p_s` with `c_k ∝ L(ρ_k)`. Balance- or power-heuristic
//! weights computed from it on both sides sum to one, so MIS stays unbiased; use that
//! function, not `BrdfSample::pdf`, inside the MIS weight (`tests/brdf_pdf_is_density.rs`
//! measures both).
//!
//! ## Directions under the horizon
//!
//! A glossy direction under the tangent plane has BRDF value 0 and is counted as absorbed:
//! the reflectance strategies return `None`, and `Value` gives that candidate weight 0 (so it
//! is never chosen, and `None` only if the other candidate has weight 0 too). Since `p` counts
//! only directions that are returned, the estimators stay unbiased: the lost lobe mass
//! contributes 0, and it would have contributed `f cos = 0` anyway. How much of the lobe is
//! lost is [`glossy_fraction_below_horizon`](super::glossy_fraction_below_horizon); the tests
//! measure it.

use glam::{Vec2, Vec3};

use super::phong::{Densities, Shading};
use super::{BrdfSample, Component, Phong, PhongAt};
use crate::fixed::{clamp_unit, clamp_unit_vec2};

/// How [`PhongAt::sample`] chooses between the diffuse and the glossy component (the
/// derivations are in the [module documentation](self)).
///
/// **Use [`Reflectance`](Selection::Reflectance) by default**: it never absorbs, and its
/// `pdf` is the density of `wi`, so it goes into MIS weights as it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Selection {
    /// Picks diffuse with probability `max ρ_d / (max ρ_d + max ρ_s)`, else glossy; `pdf` is
    /// the combined density `c_d p_d + c_s p_s` of `wi` ([`PhongAt::pdf`]).
    Reflectance,
    /// Russian roulette: diffuse with probability `max ρ_d`, glossy with `max ρ_s`, else
    /// absorbed (`None`); `pdf` is the combined (sub-)density of `wi` ([`PhongAt::pdf`]).
    ReflectanceWithAbsorption,
    /// Draws one candidate per component and keeps one ∝ its one-sample estimate (Embree's
    /// choice); `pdf` is a reciprocal contribution weight, **not a density**: MIS with [`PhongAt::pdf`].
    Value,
}

/// The channel sum: the linear functional `L` with positive coefficients that
/// [`Selection::Value`] weighs colours with (linearity is what makes its MIS weights sum
/// to one; `max` would not do).
#[inline]
fn channel_sum(v: Vec3) -> f32 {
    v.element_sum()
}

impl Phong {
    /// Draws `ω_i` for `wo` at a surface with normal `n`: [`PhongAt::sample`] at
    /// `self.at(wo, n)`, `None` where that is `None`.
    pub fn sample(
        &self,
        wo: Vec3,
        n: Vec3,
        u_select: f32,
        u: Vec2,
        selection: Selection,
    ) -> Option<BrdfSample> {
        self.at(wo, n)?.sample(u_select, u, selection)
    }
}

impl PhongAt {
    /// Draws `ω_i` at this shading point.
    ///
    /// `u_select` chooses the component (see [`Selection`]), `u` drives the direction's
    /// warp (the cosine-weighted hemisphere or the Phong lobe of [`crate::warp::around`]).
    /// Every input is accepted: `u_select` and `u` pass through [`clamp_unit`].
    ///
    /// `None` means the sample contributes nothing: a black material, the Russian-roulette
    /// absorption of [`ReflectanceWithAbsorption`](Selection::ReflectanceWithAbsorption), or a
    /// glossy direction under the tangent plane (value 0, counted as absorbed). Otherwise the
    /// [`BrdfSample`] has `wi` above the surface, `pdf` finite and > 0, `value` = the whole
    /// BRDF at `wi`, and `value · cos θ_i / pdf` ([`BrdfSample::weight`]) is an unbiased
    /// estimate of [`PhongAt::albedo`]. `pdf_is_density` is true except under
    /// [`Selection::Value`].
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::brdf::{Phong, Selection};
    /// let p = Phong::new(Vec3::splat(0.2), Vec3::splat(0.3), 100.0)?;
    /// let at = p.at(Vec3::new(0.0, 0.6, 0.8), Vec3::Z).unwrap();
    /// // u_select ≥ 0.2 + 0.3 is absorbed under Russian roulette, never under Reflectance.
    /// assert!(at.sample(0.9, Vec2::splat(0.5), Selection::ReflectanceWithAbsorption).is_none());
    /// let s = at.sample(0.9, Vec2::splat(0.5), Selection::Reflectance).unwrap();
    /// assert!(s.wi.dot(Vec3::new(0.0, -0.6, 0.8)) > 0.98); // glossy: near the mirror direction
    /// assert_eq!(s.density(), Some(s.pdf));
    /// let v = at.sample(0.9, Vec2::splat(0.5), Selection::Value).unwrap();
    /// assert!(v.weight().is_finite() && v.density().is_none());
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    pub fn sample(&self, u_select: f32, u: Vec2, selection: Selection) -> Option<BrdfSample> {
        let shading = self.shading();
        let brdf = self.brdf();
        let u_select = clamp_unit(u_select);
        let u = clamp_unit_vec2(u);
        match selection {
            Selection::Value => brdf.sample_by_value(shading, u_select, u),
            _ => brdf.sample_by_reflectance(shading, u_select, u, selection),
        }
    }
}

impl Phong {
    /// The two reflectance strategies: pick a component with fixed probabilities, sample
    /// it, return the whole BRDF with the combined density.
    fn sample_by_reflectance(
        &self,
        shading: &Shading,
        u_select: f32,
        u: Vec2,
        selection: Selection,
    ) -> Option<BrdfSample> {
        let (c_d, c_s) = self.selection_probabilities(selection);
        if c_d <= 0.0 && c_s <= 0.0 {
            return None; // black
        }
        let absorbs = selection == Selection::ReflectanceWithAbsorption && self.absorbs();
        let component = if u_select < c_d {
            Component::Diffuse
        } else if c_s > 0.0 && (!absorbs || u_select < c_d + c_s) {
            Component::Glossy
        } else {
            return None; // Russian roulette: absorbed
        };
        let d = self.draw(component, shading, u)?;
        let pdf = self.combined_pdf(&d, selection);
        let value = self.diffuse_value() + self.glossy_value(d.glossy_pdf);
        finished_sample(&d, pdf, true, value, component)
    }

    /// [`Selection::Value`]: one candidate per component, resampled by
    /// `w_k = L(f_k(X_k)) cos θ_k / p_k(X_k)`, returned with `pdf = L(f(Y)) cos θ_Y / Σ w`.
    fn sample_by_value(&self, shading: &Shading, u_select: f32, u: Vec2) -> Option<BrdfSample> {
        // Components with zero reflectance would get weight 0: skip drawing them.
        let diffuse = if channel_sum(self.diffuse()) > 0.0 {
            self.draw(Component::Diffuse, shading, u)
        } else {
            None
        };
        let glossy = if channel_sum(self.specular()) > 0.0 {
            self.draw(Component::Glossy, shading, u)
        } else {
            None
        };
        let w_d = diffuse.map_or(0.0, |d| {
            candidate_weight(channel_sum(self.diffuse_value()), d.cos_i, d.diffuse_pdf)
        });
        let w_s = glossy.map_or(0.0, |d| {
            candidate_weight(
                channel_sum(self.glossy_value(d.glossy_pdf)),
                d.cos_i,
                d.glossy_pdf,
            )
        });
        let total = w_d + w_s;
        if !(total > 0.0 && total.is_finite()) {
            return None;
        }
        let (component, chosen) = match (diffuse, glossy) {
            (Some(d), Some(_)) if w_s <= 0.0 || (w_d > 0.0 && u_select * total < w_d) => {
                (Component::Diffuse, d)
            }
            (_, Some(g)) if w_s > 0.0 => (Component::Glossy, g),
            (Some(d), _) => (Component::Diffuse, d),
            (None, _) => return None,
        };
        let value = self.diffuse_value() + self.glossy_value(chosen.glossy_pdf);
        let pdf = channel_sum(value) * chosen.cos_i / total;
        finished_sample(&chosen, pdf, false, value, component)
    }
}

/// `L(f_k) cos θ / p_k`, or 0 when the density is not positive.
#[inline]
fn candidate_weight(channel_sum_of_value: f32, cos_theta: f32, pdf: f32) -> f32 {
    if pdf > 0.0 {
        let w = channel_sum_of_value * cos_theta / pdf;
        if w.is_finite() { w } else { 0.0 }
    } else {
        0.0
    }
}

/// The sample, if its `pdf` is finite and positive and its `value` finite.
#[inline]
fn finished_sample(
    d: &Densities,
    pdf: f32,
    pdf_is_density: bool,
    value: Vec3,
    component: Component,
) -> Option<BrdfSample> {
    if pdf > 0.0 && pdf.is_finite() && value.is_finite() {
        Some(BrdfSample {
            wi: d.wi,
            pdf,
            pdf_is_density,
            value,
            cos_theta: d.cos_i,
            component,
        })
    } else {
        None
    }
}

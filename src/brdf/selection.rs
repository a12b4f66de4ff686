//! [`Phong::sample`]: the three component-selection strategies of [`Selection`].
//!
//! The derivations are in the documentation of [`Selection`]; this file implements them.

use glam::{Vec2, Vec3};

use super::phong::{Densities, Shading};
use super::{BrdfSample, Component, Phong, Selection};
use crate::fixed::{clamp_unit, clamp_unit_vec2};

/// The channel sum: the linear functional `L` with positive coefficients that
/// [`Selection::Value`] weighs colours with (linearity is what makes its MIS weights sum
/// to one; `max` would not do).
#[inline]
fn channel_sum(v: Vec3) -> f32 {
    v.element_sum()
}

impl Phong {
    /// Draws `ω_i` for the outgoing direction `wo` at a surface with normal `n`.
    ///
    /// `u_select` chooses the component (see [`Selection`]), `u` drives the direction's
    /// warp (the cosine-weighted hemisphere or the Phong lobe of [`crate::warp`], moved into
    /// place with [`crate::frame::Frame`]). Every input is accepted: `u_select` and `u` pass
    /// through [`clamp_unit`].
    ///
    /// `None` means the sample contributes nothing: `wo` on or below the surface, a black
    /// material, the Russian-roulette absorption of
    /// [`ReflectanceWithAbsorption`](Selection::ReflectanceWithAbsorption), or a glossy
    /// direction under the tangent plane (value 0, counted as absorbed). Otherwise the
    /// [`BrdfSample`] has `wi` above the surface, `pdf` finite and > 0, `value` = the whole
    /// BRDF at `wi`, and `value · cos θ_i / pdf` ([`BrdfSample::weight`]) is an unbiased
    /// estimate of [`Phong::albedo`].
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::brdf::{Phong, Selection};
    /// let p = Phong::new(Vec3::splat(0.2), Vec3::splat(0.3), 100.0)?;
    /// let wo = Vec3::new(0.0, 0.6, 0.8);
    /// // u_select ≥ 0.2 + 0.3 is absorbed under Russian roulette, never under Reflectance.
    /// assert!(p.sample(wo, Vec3::Z, 0.9, Vec2::splat(0.5), Selection::ReflectanceWithAbsorption).is_none());
    /// let s = p.sample(wo, Vec3::Z, 0.9, Vec2::splat(0.5), Selection::Reflectance).unwrap();
    /// assert!(s.wi.dot(Vec3::new(0.0, -0.6, 0.8)) > 0.98); // glossy: near the mirror direction
    /// let v = p.sample(wo, Vec3::Z, 0.9, Vec2::splat(0.5), Selection::Value).unwrap();
    /// assert!(v.weight().is_finite());
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    pub fn sample(
        &self,
        wo: Vec3,
        n: Vec3,
        u_select: f32,
        u: Vec2,
        selection: Selection,
    ) -> Option<BrdfSample> {
        let shading = Shading::new(wo, n)?;
        let u_select = clamp_unit(u_select);
        let u = clamp_unit_vec2(u);
        match selection {
            Selection::Value => self.sample_by_value(&shading, u_select, u),
            _ => self.sample_by_reflectance(&shading, u_select, u, selection),
        }
    }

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
        finished_sample(&d, pdf, value, component)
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
        finished_sample(&chosen, pdf, value, component)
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
    value: Vec3,
    component: Component,
) -> Option<BrdfSample> {
    if pdf > 0.0 && pdf.is_finite() && value.is_finite() {
        Some(BrdfSample {
            wi: d.wi,
            pdf,
            value,
            cos_theta: d.cos_i,
            component,
        })
    } else {
        None
    }
}

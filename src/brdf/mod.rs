//! BRDFs, each bound to a shading point before use: the physically plausible Phong model
//! ([`Phong`], with its component-selection strategies [`Selection`]), the Lambertian diffuse
//! BRDF ([`Lambertian`]) and the GGX rough conductor ([`RoughConductor`]).
//!
//! ## One shape
//!
//! Every BRDF is built once by a validating `new` (a typed [`crate::Error`] naming the bad
//! parameter) and bound to a shading point by `at(wo, n) -> Option<XAt>`, as PBRT-v4 binds a
//! BxDF to a shading frame: the frame, `wo` and everything that depends only on them are
//! computed once. `None` means `wo` (or `n`) is degenerate or `wo` is on or below the surface:
//! that point reflects nothing. The bound value has
//!
//! * `eval(wi) -> Vec3`: the BRDF `f_r(ω_o, ω_i)` per channel, not multiplied by the cosine;
//! * `pdf(wi, …) -> f32`: the density per unit solid angle with which `sample` returns `wi`;
//! * `sample(…, u) -> Option<BrdfSample>`: a direction with its `pdf`, `value` and cosine.
//!
//! | BRDF | bound | `pdf` | `sample` |
//! |---|---|---|---|
//! | [`Lambertian`] | [`LambertianAt`] | `pdf(wi)` | `sample(u)` |
//! | [`Phong`] | [`PhongAt`] | `pdf(wi, selection)` | `sample(u_select, u, selection)` |
//! | [`RoughConductor`] | [`RoughConductorAt`] | `pdf(wi)` | `sample(u)` |
//!
//! No trait ties them together: their `sample` arguments differ (Phong's selection needs a
//! third number and a strategy), a renderer dispatches over its own material enum, and the
//! microfacet model has the same shape without one. [`Phong`]'s `eval(wo, wi, n)` and its
//! siblings are one-line forwards to [`PhongAt`] for one-off calls.
//!
//! Surfaces are one-sided: `n` is the side that reflects. For a two-sided surface (the usual
//! case for a path tracer's geometric normals) bind at [`crate::frame::face_forward`]`(n, wo)`,
//! the normal turned toward `wo`.
//!
//! The estimator of the reflected radiance is always `value · cos θ_i / pdf · L_i(ω_i)`
//! ([`BrdfSample::weight`]). [`BrdfSample::pdf`] is the density of `wi` for every BRDF and
//! strategy except [`Selection::Value`], where it is a reciprocal contribution weight: the
//! sample says which ([`BrdfSample::pdf_is_density`], [`BrdfSample::density`]), and MIS
//! weights take `pdf(wi, …)` of the bound BRDF.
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
//! three ways of picking offered here, each with an unbiased estimator (derived in
//! [`selection`], proved by the tests in `tests/brdf_*.rs`):
//!
//! | strategy | picks | [`BrdfSample::pdf`] |
//! |---|---|---|
//! | [`Selection::Reflectance`] (the default) | by `max ρ_d : max ρ_s` | combined density, equal to [`PhongAt::pdf`] |
//! | [`Selection::ReflectanceWithAbsorption`] | Russian roulette on `max ρ_d`, `max ρ_s` | combined (sub-)density, equal to [`PhongAt::pdf`] |
//! | [`Selection::Value`] | resampling between one candidate per component | reciprocal contribution weight, not a density |
//!
//! ```
//! use glam::{Vec2, Vec3};
//! use vzorek::brdf::{Phong, Selection};
//!
//! let plastic = Phong::new(Vec3::splat(0.5), Vec3::splat(0.3), 40.0)?;
//! let n = Vec3::Z;
//! let wo = Vec3::new(0.6, 0.0, 0.8);
//! let at = plastic.at(wo, n).expect("wo is above the surface");
//! if let Some(s) = at.sample(0.7, Vec2::new(0.3, 0.9), Selection::Reflectance) {
//!     assert!(s.pdf > 0.0 && s.wi.dot(n) > 0.0);
//!     assert_eq!(s.density(), Some(at.pdf(s.wi, Selection::Reflectance)));
//!     let throughput = s.weight(); // value · cos θ_i / pdf
//!     assert!(throughput.is_finite());
//! }
//! # Ok::<(), vzorek::Error>(())
//! ```
//!
//! A new BRDF goes in its own file here with that shape (`new`, `at`, and `eval`, `pdf`,
//! `sample` on the bound value, side by side), and χ², albedo and unbiasedness tests in
//! `tests/brdf_*.rs`.

mod albedo;
mod fresnel;
mod lambertian;
mod phong;
mod rough_conductor;
pub mod selection;

pub use albedo::{glossy_albedo, glossy_fraction_below_horizon};
pub use fresnel::Fresnel;
pub use lambertian::{Lambertian, LambertianAt};
pub use phong::{Phong, PhongAt};
pub use rough_conductor::{Masking, NormalSampling, RoughConductor, RoughConductorAt};
pub use selection::Selection;

use glam::Vec3;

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
/// Whenever a `sample` of this module returns one: `wi` is a unit vector with
/// `cos_theta > 0`, `pdf` is finite and > 0, `value` is finite and ≥ 0.
///
/// **`pdf` is not always a density.** Under [`Selection::Value`] it is the reciprocal of an
/// unbiased contribution weight, right for `value · cos / pdf` but wrong inside an MIS weight
/// (it biases the estimate). [`BrdfSample::pdf_is_density`] says which (PBRT-v4's
/// `pdfIsProportional`, inverted), and [`BrdfSample::density`] returns the pdf only when it is
/// one; otherwise take the bound BRDF's `pdf(wi, …)` for MIS.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrdfSample {
    /// The sampled direction `ω_i`, unit length, pointing away from the surface.
    pub wi: Vec3,
    /// What the estimator divides by, per unit solid angle: the density of `wi` when
    /// [`pdf_is_density`](BrdfSample::pdf_is_density) is true, else a reciprocal contribution
    /// weight (see [`Selection::Value`]).
    pub pdf: f32,
    /// Whether `pdf` is the density with which `wi` was drawn (and equals the bound BRDF's
    /// `pdf(wi, …)`, so it may go into MIS weights): false only under [`Selection::Value`].
    pub pdf_is_density: bool,
    /// The whole BRDF `f_r(ω_o, ω_i)`: not multiplied by the cosine, not divided by `pdf`.
    pub value: Vec3,
    /// `ω_i · N` with the normalised normal.
    pub cos_theta: f32,
    /// The component whose sampler produced `wi`.
    pub component: Component,
}

impl BrdfSample {
    /// `Some(pdf)` when `pdf` is the density of `wi` (usable in MIS weights), `None` when it
    /// is not ([`Selection::Value`]: use the bound BRDF's `pdf(wi, selection)` instead).
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::brdf::{Phong, Selection};
    /// let p = Phong::new(Vec3::splat(0.4), Vec3::splat(0.4), 20.0)?;
    /// let at = p.at(Vec3::new(0.6, 0.0, 0.8), Vec3::Z).unwrap();
    /// let (u_select, u) = (0.3, Vec2::new(0.4, 0.7));
    /// let s = at.sample(u_select, u, Selection::Reflectance).unwrap();
    /// assert_eq!(s.density(), Some(at.pdf(s.wi, Selection::Reflectance)));
    /// let v = at.sample(u_select, u, Selection::Value).unwrap();
    /// assert_eq!(v.density(), None);
    /// let mis_pdf = v.density().unwrap_or_else(|| at.pdf(v.wi, Selection::Value));
    /// assert!(mis_pdf > 0.0);
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn density(&self) -> Option<f32> {
        self.pdf_is_density.then_some(self.pdf)
    }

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

/// `v` itself if its squared length is within `1e-5` of 1, else `v` normalised; `None` when
/// that is impossible (zero, NaN, infinite). Directions a sampler returned pass unchanged,
/// so `pdf(s.wi, …)` sees the very bits `sample` used.
#[inline]
pub(super) fn unit_within_tolerance(v: Vec3) -> Option<Vec3> {
    let length_squared = v.length_squared();
    if (length_squared - 1.0).abs() <= 1e-5 {
        return Some(v);
    }
    crate::frame::unit_direction(v)
}

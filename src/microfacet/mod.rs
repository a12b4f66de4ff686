//! Microfacet distributions: GGX (Trowbridge–Reitz), its Smith masking, and the sampling of
//! its visible normals.
//!
//! Everything is in the local shading frame, `+z` the macro-surface normal; directions point
//! away from the surface (`wo` toward the viewer, `wi` the sampled direction, `h` a
//! microfacet normal). [`Ggx`] holds the two roughnesses; its methods are
//!
//! | quantity | method | source |
//! |---|---|---|
//! | normal distribution `D(h)` | [`Ggx::d`] | Trowbridge & Reitz 1975; Walter et al. 2007 |
//! | Smith `Λ(w)`, `G1(w)` | [`Ggx::lambda`], [`Ggx::g1`] | Heitz 2014, *Understanding the Masking-Shadowing Function* |
//! | `G2` height-correlated / separable | [`Ggx::g2_height_correlated`], [`Ggx::g2_separable`] | Heitz 2014 (eq. 99 and 98); Mitsuba 3 uses the separable one |
//! | visible normals (VNDF) | [`Ggx::sample_visible_normal`], [`Ggx::pdf_visible_normal`], [`Ggx::invert_visible_normal`] | Heitz 2018; Dupuy & Benyoub 2023 (spherical caps) |
//! | bounded VNDF for reflection | [`Ggx::sample_visible_normal_bounded`], [`Ggx::pdf_visible_normal_bounded`], [`Ggx::invert_visible_normal_bounded`], [`Ggx::pdf_reflection_bounded`] | Eto & Tokuyoshi 2023 |
//!
//! The anisotropic GGX with roughnesses `αx`, `αy` is the distribution of normals of the
//! ellipsoid `diag(αx, αy, 1)·S²`'s upper half:
//!
//! ```text
//! D(h) = 1 / (π αx αy ((hx/αx)² + (hy/αy)² + hz²)²)      for hz > 0, 0 otherwise,
//! ```
//!
//! normalised so that `∫ D(h) hz dh = 1`. The `S = diag(αx, αy, 1)` stretch recurs below:
//! `|S w| = √(αx² wx² + αy² wy² + wz²)`.
//!
//! ```
//! use glam::{Vec2, Vec3};
//! use vzorek::microfacet::Ggx;
//!
//! let ggx = Ggx::new(0.3, 0.3)?;
//! let wo = Vec3::new(0.6, 0.0, 0.8);
//! let h = ggx.sample_visible_normal(wo, Vec2::new(0.25, 0.7));
//! assert!(h.z > 0.0 && (h.length() - 1.0).abs() < 1e-5);
//! let pdf = ggx.pdf_visible_normal(wo, h);
//! assert!(pdf > 0.0 && pdf.is_finite());
//! let u = ggx.invert_visible_normal(wo, h);
//! assert!((u - Vec2::new(0.25, 0.7)).length() < 1e-4);
//! # Ok::<(), vzorek::Error>(())
//! ```
//!
//! A new microfacet distribution goes in a file of its own here, with the same methods; the
//! χ² tests of its visible normals go in `tests/microfacet_chi2.rs`.

mod visible;

use core::f32::consts::PI;

use glam::Vec3;

use crate::Error;

/// The smallest roughness [`Ggx::new`] accepts. Below it the lobe is narrower than the
/// precision of an `f32` direction near the normal (`1 − cos θ` of one ulp of `sin θ`), and
/// a renderer should treat the surface as a mirror.
pub const GGX_ALPHA_MIN: f32 = 1.0e-4;

/// The largest roughness [`Ggx::new`] accepts. Mitsuba 3 and PBRT-v4 allow any; past 100
/// the distribution is indistinguishable from its limit (normals concentrated at the horizon)
/// and `D`'s `α⁻²`-scaled terms approach the `f32` range.
pub const GGX_ALPHA_MAX: f32 = 100.0;

/// The anisotropic GGX (Trowbridge–Reitz) microfacet distribution with Smith masking.
///
/// See the [module documentation](self) for the formulas. Every method accepts every input:
/// non-unit vectors are used by direction (the formulas are written homogeneously, so no
/// normalisation is needed), zero or non-finite vectors give 0 (a density or a `D` value) or
/// `+z` (a sampled normal), and no method panics or returns NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ggx {
    alpha_x: f32,
    alpha_y: f32,
    /// `1/αx`, `1/αy`, `1/(π αx αy)`: `D` multiplies instead of dividing.
    inverse_alpha_x: f32,
    inverse_alpha_y: f32,
    d_at_normal: f32,
}

impl Ggx {
    /// The GGX distribution with roughness `alpha_x` along the local `x` axis and `alpha_y`
    /// along `y` (`α = roughness²` in the Disney/UE4 convention; Mitsuba's and PBRT's `alpha`
    /// directly).
    ///
    /// # Errors
    ///
    /// * [`Error::NonFinite`] `{ what: "alpha", index: 0 | 1 }` for a NaN or infinite `α`;
    /// * [`Error::OutOfRange`] `{ what: "alpha", index: 0 | 1 }` for `α` outside
    ///   `[GGX_ALPHA_MIN, GGX_ALPHA_MAX]` = `[10⁻⁴, 100]`.
    ///
    /// ```
    /// use vzorek::{microfacet::Ggx, Error};
    /// assert!(Ggx::new(0.1, 0.4).is_ok());
    /// assert!(matches!(Ggx::new(0.1, 0.0), Err(Error::OutOfRange { what: "alpha", index: 1, .. })));
    /// assert!(matches!(Ggx::new(f32::NAN, 0.1), Err(Error::NonFinite { what: "alpha", index: 0, .. })));
    /// ```
    pub fn new(alpha_x: f32, alpha_y: f32) -> Result<Ggx, Error> {
        for (index, value) in [alpha_x, alpha_y].into_iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::NonFinite {
                    what: "alpha",
                    index,
                    value,
                });
            }
            if !(GGX_ALPHA_MIN..=GGX_ALPHA_MAX).contains(&value) {
                return Err(Error::OutOfRange {
                    what: "alpha",
                    index,
                    value,
                    min: GGX_ALPHA_MIN,
                    max: GGX_ALPHA_MAX,
                });
            }
        }
        Ok(Ggx {
            alpha_x,
            alpha_y,
            inverse_alpha_x: 1.0 / alpha_x,
            inverse_alpha_y: 1.0 / alpha_y,
            d_at_normal: 1.0 / (PI * alpha_x * alpha_y),
        })
    }

    /// The isotropic distribution `Ggx::new(alpha, alpha)`.
    ///
    /// # Errors
    ///
    /// As [`Ggx::new`], with `index: 0`.
    pub fn isotropic(alpha: f32) -> Result<Ggx, Error> {
        Ggx::new(alpha, alpha)
    }

    /// The roughness along `x`.
    #[inline]
    pub fn alpha_x(&self) -> f32 {
        self.alpha_x
    }

    /// The roughness along `y`.
    #[inline]
    pub fn alpha_y(&self) -> f32 {
        self.alpha_y
    }

    /// `|S w| = √(αx² wx² + αy² wy² + wz²)`: the length of `w` stretched to the ellipsoid.
    #[inline]
    fn stretched_length(&self, w: Vec3) -> f32 {
        let (x, y) = (self.alpha_x * w.x, self.alpha_y * w.y);
        libm::sqrtf(x * x + y * y + w.z * w.z)
    }

    /// The normal distribution function, per steradian of microfacet normal:
    ///
    /// ```text
    /// D(h) = |h|⁴ / (π αx αy ((hx/αx)² + (hy/αy)² + hz²)²)   for hz > 0, else 0
    /// ```
    ///
    /// (the `|h|⁴` makes it the value at `h/|h|`). Its projection integrates to one,
    /// `∫ D(h) cos θ_h dω_h = 1`; at the normal `D(z) = 1/(π αx αy)`.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(0.5, 0.5)?;
    /// assert!((ggx.d(Vec3::Z) - 1.0 / (core::f32::consts::PI * 0.25)).abs() < 1e-5);
    /// assert_eq!(ggx.d(-Vec3::Z), 0.0);
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn d(&self, h: Vec3) -> f32 {
        if h.z.is_nan() || h.z <= 0.0 {
            return 0.0;
        }
        let (x, y) = (h.x * self.inverse_alpha_x, h.y * self.inverse_alpha_y);
        let e = x * x + y * y + h.z * h.z;
        let ratio = h.length_squared() / e;
        let value = ratio * ratio * self.d_at_normal;
        if value.is_finite() { value } else { 0.0 }
    }

    /// Smith's auxiliary function for GGX,
    ///
    /// ```text
    /// Λ(w) = (|S w| / |wz| − 1) / 2 = a² / (2 |wz| (|S w| + |wz|)),   a² = αx² wx² + αy² wy²,
    /// ```
    ///
    /// the second form free of cancellation near the normal. `∞` at the horizon (`wz = 0`,
    /// `a > 0`), 0 for a zero or non-finite `w`. Even in `wz` (Smith's masking of the upper
    /// microsurface seen from either side).
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(1.0, 1.0)?;
    /// assert_eq!(ggx.lambda(Vec3::Z), 0.0);
    /// // α = 1, θ = 45°: Λ = (√2 − 1)/2.
    /// let w = Vec3::new(1.0, 0.0, 1.0).normalize();
    /// assert!((ggx.lambda(w) - (2f32.sqrt() - 1.0) / 2.0).abs() < 1e-6);
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn lambda(&self, w: Vec3) -> f32 {
        let (x, y) = (self.alpha_x * w.x, self.alpha_y * w.y);
        let a2 = x * x + y * y;
        let z = w.z.abs();
        let value = a2 / (2.0 * z * (libm::sqrtf(a2 + z * z) + z));
        if value.is_nan() { 0.0 } else { value }
    }

    /// Smith's masking function `G1(w) = 1 / (1 + Λ(w)) = 2|wz| / (|wz| + |S w|)`, in
    /// `[0, 1]`: 1 at the normal, 0 at the horizon and for a zero or non-finite `w`.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(0.2, 0.2)?;
    /// assert_eq!(ggx.g1(Vec3::Z), 1.0);
    /// assert_eq!(ggx.g1(Vec3::X), 0.0);
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn g1(&self, w: Vec3) -> f32 {
        let z = w.z.abs();
        let value = 2.0 * z / (z + self.stretched_length(w));
        if value.is_finite() {
            value.min(1.0)
        } else {
            0.0
        }
    }

    /// Smith's height-correlated masking-shadowing function (Heitz 2014, eq. 99),
    /// `G2(wo, wi) = 1 / (1 + Λ(wo) + Λ(wi))`, in `[0, 1]`; 0 when either is at the horizon.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::microfacet::Ggx;
    /// let ggx = Ggx::new(0.5, 0.5)?;
    /// let w = Vec3::new(0.8, 0.0, 0.6);
    /// assert!(ggx.g2_height_correlated(w, w) >= ggx.g2_separable(w, w));
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn g2_height_correlated(&self, wo: Vec3, wi: Vec3) -> f32 {
        let value = 1.0 / (1.0 + self.lambda(wo) + self.lambda(wi));
        if value.is_finite() { value } else { 0.0 }
    }

    /// The separable (uncorrelated) masking-shadowing product `G1(wo)·G1(wi)` (Heitz 2014,
    /// eq. 98), the one Mitsuba 3's `roughconductor` uses. Never above
    /// [`Ggx::g2_height_correlated`].
    #[inline]
    pub fn g2_separable(&self, wo: Vec3, wi: Vec3) -> f32 {
        self.g1(wo) * self.g1(wi)
    }
}

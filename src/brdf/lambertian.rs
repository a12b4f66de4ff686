//! The Lambertian (ideal diffuse) BRDF `f_r = ρ / π`, sampled with the cosine-weighted
//! hemisphere, so that `value · cos θ_i / pdf = ρ` for every sample.

use core::f32::consts::FRAC_1_PI;

use glam::{Vec2, Vec3};

use super::{BrdfSample, Component, unit_within_tolerance};
use crate::Error;
use crate::frame::Frame;
use crate::warp::{pdf_cosine_hemisphere, sample_cosine_hemisphere};

/// The Lambertian BRDF of albedo `ρ` (per channel in `[0, 1]`):
///
/// ```text
/// f_r(ω_o, ω_i) = ρ / π   for ω_o · N > 0 and ω_i · N > 0, else 0;
/// p(ω_i) = cos θ_i / π    (the cosine-weighted hemisphere around N),
/// ```
///
/// so the one-sample estimate `f_r cos θ_i / p = ρ` has no variance, and the directional albedo
/// is `ρ` at every angle. Bind it to a shading point with [`Lambertian::at`], the shape of every
/// BRDF of [`crate::brdf`]. It is also `Phong::new(ρ, 0, …)` (whose diffuse term is the
/// same), without the glossy lobe's work.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::brdf::Lambertian;
/// let wall = Lambertian::new(Vec3::new(0.6, 0.3, 0.1))?;
/// let at = wall.at(Vec3::new(0.0, 0.6, 0.8), Vec3::Z).expect("wo above the surface");
/// let s = at.sample(Vec2::new(0.3, 0.8)).unwrap();
/// assert_eq!((s.pdf, s.value), (at.pdf(s.wi), at.eval(s.wi)));
/// assert!((s.weight() - wall.albedo()).abs().max_element() < 1e-6); // exactly ρ, to rounding
/// # Ok::<(), vzorek::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lambertian {
    albedo: Vec3,
}

/// A [`Lambertian`] bound to one shading point ([`Lambertian::at`]): its unit normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LambertianAt {
    /// `ρ / π`.
    value: Vec3,
    n: Vec3,
}

impl Lambertian {
    /// The Lambertian BRDF of albedo `albedo`.
    ///
    /// # Errors
    ///
    /// * [`Error::OutOfRange`] `{ what: "albedo", index: channel }` for a channel outside
    ///   `[0, 1]` or NaN.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::{brdf::Lambertian, Error};
    /// assert!(Lambertian::new(Vec3::splat(0.5)).is_ok());
    /// assert!(matches!(
    ///     Lambertian::new(Vec3::new(0.5, 1.5, 0.5)),
    ///     Err(Error::OutOfRange { what: "albedo", index: 1, .. })
    /// ));
    /// ```
    pub fn new(albedo: Vec3) -> Result<Lambertian, Error> {
        for (index, value) in albedo.to_array().into_iter().enumerate() {
            if !(0.0..=1.0).contains(&value) {
                return Err(Error::OutOfRange {
                    what: "albedo",
                    index,
                    value,
                    min: 0.0,
                    max: 1.0,
                });
            }
        }
        Ok(Lambertian { albedo })
    }

    /// The albedo `ρ`.
    #[inline]
    pub fn albedo(&self) -> Vec3 {
        self.albedo
    }

    /// The BRDF at the shading point with normal `n` (normalised here) seen from `wo`. `None`
    /// when `wo` or `n` is zero or not finite, or `wo` is on or below the surface. For a
    /// two-sided surface pass [`crate::frame::face_forward`]`(n, wo)`.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::brdf::Lambertian;
    /// use vzorek::frame::face_forward;
    /// let grey = Lambertian::new(Vec3::splat(0.5))?;
    /// let (wo, n) = (Vec3::new(0.0, 0.0, -1.0), Vec3::Z); // seen from below
    /// assert!(grey.at(wo, n).is_none());
    /// assert!(grey.at(wo, face_forward(n, wo)).is_some()); // two-sided
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn at(&self, wo: Vec3, n: Vec3) -> Option<LambertianAt> {
        let n = crate::frame::unit_direction(n)?;
        let cos_o = unit_within_tolerance(wo)?.dot(n);
        (cos_o > 0.0).then_some(LambertianAt {
            value: self.albedo * FRAC_1_PI,
            n,
        })
    }
}

impl LambertianAt {
    /// The unit normal.
    #[inline]
    pub fn normal(&self) -> Vec3 {
        self.n
    }

    /// `ρ / π` for `wi` above the surface, 0 on or below it and for a zero or non-finite `wi`.
    #[inline]
    pub fn eval(&self, wi: Vec3) -> Vec3 {
        match unit_within_tolerance(wi) {
            Some(wi) if wi.dot(self.n) > 0.0 => self.value,
            _ => Vec3::ZERO,
        }
    }

    /// The density of [`LambertianAt::sample`] at `wi` per unit solid angle, `cos θ_i / π`
    /// ([`crate::warp::pdf_cosine_hemisphere_around`]); 0 on or below the surface and for a
    /// zero or non-finite `wi` (normalised when its squared length is not within `1e-5` of 1).
    #[inline]
    pub fn pdf(&self, wi: Vec3) -> f32 {
        unit_within_tolerance(wi).map_or(0.0, |wi| self.pdf_of_unit(wi))
    }

    #[inline]
    fn pdf_of_unit(&self, wi: Vec3) -> f32 {
        pdf_cosine_hemisphere(Vec3::new(0.0, 0.0, wi.dot(self.n)))
    }

    /// A cosine-weighted direction around the normal
    /// ([`crate::warp::sample_cosine_hemisphere_around`]), with `pdf` = [`LambertianAt::pdf`]
    /// and `value` = [`LambertianAt::eval`] of it, so [`BrdfSample::weight`] is `ρ` to
    /// rounding. `None` for a black albedo (nothing is reflected).
    ///
    /// ```
    /// use glam::{Vec2, Vec3};
    /// use vzorek::brdf::Lambertian;
    /// let at = Lambertian::new(Vec3::ONE)?.at(Vec3::Y, Vec3::Y).unwrap();
    /// let s = at.sample(Vec2::splat(0.5)).unwrap();
    /// assert_eq!(s.wi, Vec3::Y); // the centre of the square is the normal
    /// assert_eq!(s.density(), Some(1.0 / core::f32::consts::PI));
    /// # Ok::<(), vzorek::Error>(())
    /// ```
    #[inline]
    pub fn sample(&self, u: Vec2) -> Option<BrdfSample> {
        if self.value == Vec3::ZERO {
            return None;
        }
        // `sample_cosine_hemisphere_around(n, u)` of the normal `at` was given, bit for bit:
        // `self.n` is that normal normalised, so the frame is built without normalising again.
        let wi = Frame::from_unit_normal(self.n).to_world(sample_cosine_hemisphere(u));
        let cos_theta = wi.dot(self.n).min(1.0);
        let pdf = self.pdf_of_unit(wi);
        (cos_theta > 0.0 && pdf > 0.0).then_some(BrdfSample {
            wi,
            pdf,
            pdf_is_density: true,
            value: self.value,
            cos_theta,
            component: Component::Diffuse,
        })
    }
}

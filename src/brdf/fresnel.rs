//! Fresnel reflectance of conductors, per colour channel.

use glam::Vec3;

use crate::Error;

/// The Fresnel factor of a [`super::RoughConductor`], a function of `cos θ = wo·h`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fresnel {
    /// No Fresnel term: reflectance 1 at every angle (Mitsuba 3's `material: 'none'`), scaled
    /// by the conductor's colour only.
    Off,
    /// Schlick's approximation `F = F₀ + (1 − F₀)(1 − cos θ)⁵` (Schlick 1994), `F₀ ∈ [0, 1]³`
    /// the reflectance at normal incidence.
    Schlick {
        /// Reflectance at normal incidence per channel.
        f0: Vec3,
    },
    /// The exact Fresnel reflectance of a conductor with complex index of refraction
    /// `η + iκ` relative to the outside medium, averaged over both polarisations (the
    /// formulation of Lagarde, *Memo on Fresnel equations*, 2013, as in PBRT-v4's
    /// `FrConductor` and Mitsuba 3's `fresnel_conductor`).
    Conductor {
        /// Real part η > 0 per channel.
        eta: Vec3,
        /// Extinction coefficient κ ≥ 0 per channel.
        k: Vec3,
    },
}

impl Fresnel {
    /// Checks the parameters: [`Error::OutOfRange`] `{ what: "f0", index: channel }` for
    /// Schlick's `F₀` outside `[0, 1]`; for the conductor [`Error::NonFinite`] or
    /// [`Error::OutOfRange`] `{ what: "eta" | "k", index: channel }` for a non-finite η or κ,
    /// `η ≤ 0` or `κ < 0` (η below 10⁻⁶ counts as ≤ 0).
    pub(super) fn validate(&self) -> Result<(), Error> {
        let check = |what: &'static str, v: Vec3, min: f32, max: f32| {
            for (index, value) in v.to_array().into_iter().enumerate() {
                if !value.is_finite() {
                    return Err(Error::NonFinite { what, index, value });
                }
                if !(min..=max).contains(&value) {
                    return Err(Error::OutOfRange {
                        what,
                        index,
                        value,
                        min,
                        max,
                    });
                }
            }
            Ok(())
        };
        match *self {
            Fresnel::Off => Ok(()),
            Fresnel::Schlick { f0 } => check("f0", f0, 0.0, 1.0),
            Fresnel::Conductor { eta, k } => {
                check("eta", eta, 1.0e-6, f32::MAX)?;
                check("k", k, 0.0, f32::MAX)
            }
        }
    }

    /// The reflectance at `cos θ = wo·h` (clamped into `[0, 1]`), each channel in `[0, 1]`.
    ///
    /// ```
    /// use glam::Vec3;
    /// use vzorek::brdf::Fresnel;
    /// assert_eq!(Fresnel::Off.reflectance(0.3), Vec3::ONE);
    /// let gold = Fresnel::Conductor { eta: Vec3::new(0.18, 0.42, 1.37), k: Vec3::new(3.42, 2.35, 1.77) };
    /// let f = gold.reflectance(1.0);
    /// assert!(f.x > f.z && f.max_element() <= 1.0);
    /// assert!((gold.reflectance(0.0) - Vec3::ONE).abs().max_element() < 1e-5); // grazing
    /// ```
    #[inline]
    pub fn reflectance(&self, cos_theta: f32) -> Vec3 {
        let c = if cos_theta.is_nan() {
            0.0
        } else {
            cos_theta.clamp(0.0, 1.0)
        };
        let value = match *self {
            Fresnel::Off => return Vec3::ONE,
            Fresnel::Schlick { f0 } => {
                let m = 1.0 - c;
                let m2 = m * m;
                f0 + (Vec3::ONE - f0) * (m2 * m2 * m)
            }
            Fresnel::Conductor { eta, k } => conductor(c, eta, k),
        };
        let value = value.clamp(Vec3::ZERO, Vec3::ONE);
        if value.is_finite() { value } else { Vec3::ONE }
    }
}

/// Unpolarised conductor reflectance `(R_s + R_p)/2` with `a² + b² = √((η² − κ² − sin²θ)² +
/// 4η²κ²)`, `a = √((a² + b² + η² − κ² − sin²θ)/2)`:
/// `R_s = (a² + b² + cos²θ − 2a cos θ)/(a² + b² + cos²θ + 2a cos θ)`,
/// `R_p = R_s (cos²θ (a² + b²) + sin⁴θ − 2a cos θ sin²θ)/(cos²θ (a² + b²) + sin⁴θ + 2a cos θ sin²θ)`.
fn conductor(cos: f32, eta: Vec3, k: Vec3) -> Vec3 {
    let cos2 = cos * cos;
    let sin2 = 1.0 - cos2;
    let (eta2, k2) = (eta * eta, k * k);
    let t0 = eta2 - k2 - Vec3::splat(sin2);
    let a2b2 = sqrt3(t0 * t0 + 4.0 * eta2 * k2);
    let t1 = a2b2 + Vec3::splat(cos2);
    let a = sqrt3((0.5 * (a2b2 + t0)).max(Vec3::ZERO));
    let t2 = 2.0 * cos * a;
    let rs = (t1 - t2) / (t1 + t2);
    let t3 = cos2 * a2b2 + Vec3::splat(sin2 * sin2);
    let t4 = t2 * sin2;
    let rp = rs * (t3 - t4) / (t3 + t4);
    0.5 * (rp + rs)
}

/// The component-wise square root through `libm` (bit-identical on every target).
#[inline]
fn sqrt3(v: Vec3) -> Vec3 {
    Vec3::new(libm::sqrtf(v.x), libm::sqrtf(v.y), libm::sqrtf(v.z))
}

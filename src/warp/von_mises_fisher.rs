//! The von Mises–Fisher distribution on the sphere about `+z`, per unit solid angle:
//! `p(ω) = κ e^{κ(cos θ − 1)} / (2π(1 − e^{−2κ}))` (= `κ e^{κ cos θ} / (4π sinh κ)`), the
//! spherical Gaussian of path guiding; `κ → 0` is the uniform sphere, large `κ` a narrow lobe
//! of angular width about `1/√κ`.
//!
//! Sampling inverts the CDF of `cos θ` in the form of W. Jakob, "Numerically stable sampling
//! of the von Mises–Fisher distribution on S² (and other tricks)" (2012):
//! `1 − cos θ = −log1p((1 − u) expm1(−2κ)) / κ`, which computes `1 − cos θ` directly (so
//! `sin θ = √((1 − cos θ)(2 − (1 − cos θ)))` keeps its digits for any `κ`), never overflows
//! (`e^{κ}` is never formed) and tends to `2(1 − u)` (the uniform sphere) as `κ → 0`. The
//! inverse is `u = e^{−κ(1 − cos θ)} expm1(−κ(1 + cos θ)) / expm1(−2κ)`, and the
//! normalization `κ / (2π · −expm1(−2κ))`, both free of cancellation.
//!
//! `κ` is clamped into `[0, VON_MISES_FISHER_KAPPA_MAX]` (NaN and negatives → 0, `+∞` → the
//! maximum); below `2⁻⁶⁰` the distribution is the uniform sphere to `f32` precision and is
//! computed as such.

use core::f32::consts::TAU;

use glam::{Vec2, Vec3};

use super::parameter::unit_away_from_zero;
use super::{one_minus_z, spherical_direction, turn_fraction};
use crate::fixed::clamp_unit;
use crate::frame::unit_direction;

/// The largest concentration the von Mises–Fisher functions use, `10³⁰`: up to it
/// `1 − cos θ ≥ 6·10⁻⁸/κ` of the sharpest sample stays a normal `f32`.
pub const VON_MISES_FISHER_KAPPA_MAX: f32 = 1.0e30;

/// Below this `κ` the distribution is the uniform sphere to `f32` precision (relative
/// deviation `κ`).
const UNIFORM_BELOW: f32 = 8.673_617e-19; // 2^-60

/// `κ` as the functions use it.
#[inline]
fn concentration(kappa: f32) -> f32 {
    if kappa > 0.0 {
        kappa.min(VON_MISES_FISHER_KAPPA_MAX)
    } else {
        0.0
    }
}

/// A direction from the von Mises–Fisher distribution of concentration `κ` about `+z`:
/// `1 − cos θ = −log1p((1 − u.x) expm1(−2κ)) / κ` (Jakob 2012), `φ = 2πu.y`.
///
/// `u.x` is clamped into `[2⁻²⁴, 1 − 2⁻²⁴]`: at `u.x = 0` the inverse CDF is the antipode,
/// whose density `e^{−2κ}` underflows to 0 for large `κ`.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{
///     invert_von_mises_fisher, pdf_von_mises_fisher, sample_von_mises_fisher,
/// };
/// let u = Vec2::new(0.4, 0.1);
/// let w = sample_von_mises_fisher(10.0, u);
/// assert!((w.length() - 1.0).abs() < 1e-6 && w.z > 0.5);
/// assert!((invert_von_mises_fisher(10.0, w) - u).abs().max_element() < 1e-5);
/// // κ = 10⁸ is a finite, sharp lobe; κ = 0 the uniform sphere.
/// let sharp = sample_von_mises_fisher(1.0e8, u);
/// assert!(sharp.z > 0.999_999 && pdf_von_mises_fisher(1.0e8, sharp).is_finite());
/// assert!((sample_von_mises_fisher(0.0, u).z - (-0.2)).abs() < 1e-6);
/// ```
#[inline]
pub fn sample_von_mises_fisher(kappa: f32, u: Vec2) -> Vec3 {
    let kappa = concentration(kappa);
    let u = Vec2::new(unit_away_from_zero(u.x), clamp_unit(u.y));
    let one_minus_cos = if kappa < UNIFORM_BELOW {
        2.0 * (1.0 - u.x)
    } else {
        -libm::log1pf((1.0 - u.x) * libm::expm1f(-2.0 * kappa)) / kappa
    };
    let one_minus_cos = one_minus_cos.clamp(0.0, 2.0);
    let sin_theta = libm::sqrtf(one_minus_cos * (2.0 - one_minus_cos));
    spherical_direction(sin_theta, 1.0 - one_minus_cos, u.y)
}

/// The von Mises–Fisher density per unit solid angle,
/// `κ e^{−κ(1 − cos θ)} / (2π · −expm1(−2κ))` with `cos θ = w.z` (`1 − cos θ` from `x² + y²`
/// near the axis); `1/4π` for `κ < 2⁻⁶⁰`. `w` must be a unit vector (others give a finite,
/// meaningless value); 0 when `1 − w.z` is NaN.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_von_mises_fisher;
/// let tau = core::f32::consts::TAU;
/// let kappa = 5.0f32;
/// let peak = kappa / (tau * (1.0 - (-2.0 * kappa).exp()));
/// assert!((pdf_von_mises_fisher(kappa, Vec3::Z) - peak).abs() < 1e-6);
/// assert!((pdf_von_mises_fisher(kappa, -Vec3::Z) - peak * (-10.0f32).exp()).abs() < 1e-9);
/// ```
#[inline]
pub fn pdf_von_mises_fisher(kappa: f32, w: Vec3) -> f32 {
    let kappa = concentration(kappa);
    let one_minus_cos = one_minus_z(w);
    if one_minus_cos.is_nan() {
        return 0.0;
    }
    if kappa < UNIFORM_BELOW {
        return 1.0 / (2.0 * TAU);
    }
    let one_minus_cos = one_minus_cos.clamp(0.0, 2.0);
    kappa * libm::expf(-kappa * one_minus_cos) / (TAU * -libm::expm1f(-2.0 * kappa))
}

/// The inverse of [`sample_von_mises_fisher`]:
/// `u.x = e^{−κ(1 − cos θ)} expm1(−κ(1 + cos θ)) / expm1(−2κ)` (`(1 + cos θ)/2` for
/// `κ < 2⁻⁶⁰`), `u.y = φ/2π`. `w` is normalized first; zero or non-finite `w` gives `(0, 0)`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_von_mises_fisher;
/// assert_eq!(invert_von_mises_fisher(3.0, -Vec3::Z).x, 0.0);
/// assert_eq!(invert_von_mises_fisher(0.0, Vec3::X), Vec2::new(0.5, 0.0));
/// ```
#[inline]
pub fn invert_von_mises_fisher(kappa: f32, w: Vec3) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    let kappa = concentration(kappa);
    let one_minus_cos = one_minus_z(w).clamp(0.0, 2.0);
    let one_plus_cos = one_minus_z(-w).clamp(0.0, 2.0);
    let u1 = if kappa < UNIFORM_BELOW {
        0.5 * one_plus_cos
    } else {
        libm::expf(-kappa * one_minus_cos) * libm::expm1f(-kappa * one_plus_cos)
            / libm::expm1f(-2.0 * kappa)
    };
    Vec2::new(clamp_unit(u1), turn_fraction(w.y, w.x))
}

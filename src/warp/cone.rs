//! Uniform directions inside a cone around `+z` (a spherical cap).
//!
//! The cap `θ ≤ θ_max` has solid angle `2π(1 − cos θ_max)`; by the hat-box theorem a uniform
//! `cos θ` in `[cos θ_max, 1]` gives a uniform direction in it. Used for sampling a spherical
//! light source or a sun disk from a point.
//!
//! The cap is given by its **height** `h = 1 − cos θ_max` ([`sample_uniform_cap`],
//! [`pdf_uniform_cap`], [`invert_uniform_cap`]), not by `cos θ_max`: near 1 an `f32` cosine
//! has steps of 2⁻²⁴, so a cap given by `cos θ_max` is off by +1.75 % in solid angle at
//! θ_max = 0.1°, −6 % at 0.05°, and below about 0.02° it collapses to the smallest step.
//! The height keeps 24 significant bits at any size: [`cap_height_from_angle`] computes it
//! as `2 sin²(θ_max/2)`, [`cap_height_from_sin_squared`] from `sin² θ_max = r²/d²` (a sphere
//! of radius r seen from distance d) with a Taylor branch below sin²(1.5°) as PBRT-v4's
//! sphere sampling does (Pharr, Jakob, Humphreys, *Physically Based Rendering*, 4th ed.,
//! §6.2.4). The `_cone` trio taking `cos θ_max` stays for large cones.

use core::f32::consts::TAU;

use glam::{Vec2, Vec3};

use super::{spherical_direction, turn_fraction};
use crate::fixed::{clamp_unit, clamp_unit_vec2};
use crate::frame::unit_direction;

/// The smallest cap height used, 2⁻⁹⁰ ≈ 8·10⁻²⁸ (θ_max ≈ 4·10⁻¹⁴ rad), far above where
/// `x² + y²` of a direction on its rim would underflow.
const MIN_CAP_HEIGHT: f32 = f32::from_bits((127 - 90) << 23);

/// The cap height as used: clamped into `[2⁻⁹⁰, 2]`; NaN → 2 (the whole sphere).
#[inline]
fn cap_height(height: f32) -> f32 {
    if height.is_nan() {
        2.0
    } else {
        height.clamp(MIN_CAP_HEIGHT, 2.0)
    }
}

/// The cap height `1 − cos θ_max = 2 sin²(θ_max/2)` of a cone of half-angle `theta_max`
/// radians, accurate to a few ulps for every angle (no cancellation near 0). NaN → 2 (the
/// whole sphere); the angle is clamped into `[0, π]`.
///
/// ```
/// use vzorek::warp::cap_height_from_angle;
/// let theta = 1e-4_f32.to_radians(); // a 10⁻⁴ degree cone
/// let h = cap_height_from_angle(theta);
/// assert!((h / (0.5 * theta * theta) - 1.0).abs() < 1e-6); // ≈ θ²/2 = 1.523·10⁻¹²
/// assert_eq!(cap_height_from_angle(core::f32::consts::PI), 2.0);
/// ```
#[inline]
pub fn cap_height_from_angle(theta_max: f32) -> f32 {
    if theta_max.is_nan() {
        return 2.0;
    }
    let half = libm::sinf(0.5 * theta_max.clamp(0.0, core::f32::consts::PI));
    (2.0 * half * half).min(2.0)
}

/// The cap height `1 − cos θ_max = 1 − √(1 − s)` from `s = sin² θ_max` in `[0, 1]` (for a
/// sphere of radius r at distance d, `s = r²/d²`), for cones up to a hemisphere. Below
/// `s = sin²(1.5°) = 0.000 685 23` it uses the series `s/2 + s²/8 + s³/16` (PBRT-v4's
/// branch keeps `s/2`), whose next term is below 10⁻¹¹ of the value there; above, the
/// square root. NaN → 1 (the hemisphere); `s` is clamped into `[0, 1]`.
///
/// ```
/// use vzorek::warp::cap_height_from_sin_squared;
/// // The Sun: radius 6.957e8 m at 1.496e11 m.
/// let s = (6.957e8_f32 / 1.496e11).powi(2);
/// let exact = 1.0 - (1.0 - s as f64).sqrt();
/// assert!((cap_height_from_sin_squared(s) as f64 / exact - 1.0).abs() < 1e-6);
/// assert_eq!(cap_height_from_sin_squared(1.0), 1.0);
/// ```
#[inline]
pub fn cap_height_from_sin_squared(sin_squared: f32) -> f32 {
    if sin_squared.is_nan() {
        return 1.0;
    }
    let s = sin_squared.clamp(0.0, 1.0);
    if s < 0.000_685_23 {
        s * (0.5 + s * (0.125 + s * 0.0625))
    } else {
        1.0 - libm::sqrtf(1.0 - s)
    }
}

/// A uniform direction in the cap of height `h = 1 − cos θ_max` around `+z`:
/// `1 − cos θ = t = u₁ h`, `sin θ = √(t(2 − t))`, `φ = 2πu₂`.
///
/// `h` is clamped into `[2⁻⁹⁰, 2]` (NaN → 2, the whole sphere; `h = 1` is the hemisphere);
/// `u` into `[0, 1)²`. `sin θ` comes from `t`, not from `cos θ`, so the direction of a tiny
/// cap has the right angle even where `cos θ` rounds to 1.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{cap_height_from_angle, invert_uniform_cap, pdf_uniform_cap, sample_uniform_cap};
/// let h = cap_height_from_angle(1e-4_f32.to_radians());
/// let w = sample_uniform_cap(Vec2::new(0.5, 0.25), h);
/// // Half the cap's area lies within θ_max/√2: θ = 1.234·10⁻⁶ rad.
/// let theta = (w.x * w.x + w.y * w.y).sqrt();
/// assert!((theta / (1e-4_f32.to_radians() / 2f32.sqrt()) - 1.0).abs() < 1e-5);
/// assert!((pdf_uniform_cap(w, h) * core::f32::consts::TAU * h - 1.0).abs() < 1e-6);
/// assert!((invert_uniform_cap(w, h) - Vec2::new(0.5, 0.25)).length() < 1e-5);
/// ```
#[inline]
pub fn sample_uniform_cap(u: Vec2, height: f32) -> Vec3 {
    let u = clamp_unit_vec2(u);
    let h = cap_height(height);
    let t = u.x * h;
    let cos_theta = (1.0 - t).max(-1.0);
    let sin_theta = libm::sqrtf((t * (2.0 - t)).max(0.0));
    spherical_direction(sin_theta, cos_theta, u.y)
}

/// The density of [`sample_uniform_cap`] per unit solid angle: `1/(2π h)` inside the cap,
/// 0 outside (and for NaN). Inside means `1 − w.z ≤ h`, with `1 − w.z` computed without
/// cancellation (`(x² + y²)/(1 + z)` near the axis) and allowed 2⁻¹⁸ of `h` for the rounding
/// of a sampled direction on the rim, so every direction [`sample_uniform_cap`] returns has
/// this density. `w` must be a unit vector.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_uniform_cap;
/// // The cap of height 0.5 (θ_max = 60°) has solid angle 2π · 0.5 = π.
/// assert!((pdf_uniform_cap(Vec3::Z, 0.5) - 1.0 / core::f32::consts::PI).abs() < 1e-7);
/// assert_eq!(pdf_uniform_cap(Vec3::X, 0.5), 0.0); // outside
/// ```
#[inline]
pub fn pdf_uniform_cap(w: Vec3, height: f32) -> f32 {
    let h = cap_height(height);
    if super::one_minus_z(w) <= h * (1.0 + 1.0 / 262_144.0) {
        1.0 / (TAU * h)
    } else {
        0.0
    }
}

/// The inverse of [`sample_uniform_cap`]: `u₁ = (1 − cos θ)/h`, `u₂ = φ/2π`.
///
/// `w` is normalized first; zero or non-finite `w` gives `(0, 0)`; directions outside the
/// cap give `u₁` clamped to `ONE_MINUS_EPSILON`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_uniform_cap;
/// assert_eq!(invert_uniform_cap(Vec3::Z, 0.1), Vec2::ZERO); // the axis
/// assert_eq!(invert_uniform_cap(-Vec3::Z, 0.1).x, vzorek::ONE_MINUS_EPSILON); // outside
/// ```
#[inline]
pub fn invert_uniform_cap(w: Vec3, height: f32) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    let h = cap_height(height);
    Vec2::new(
        clamp_unit(super::one_minus_z(w) / h),
        turn_fraction(w.y, w.x),
    )
}

/// The cap height of `cos θ_max` for the `_cone` trio: NaN → 2 (the whole sphere),
/// `cos θ_max` clamped into `[−1, ONE_MINUS_EPSILON]`, so the height is at least 2⁻²⁴.
#[inline]
fn cone_height(cos_theta_max: f32) -> f32 {
    let c = if cos_theta_max > -1.0 {
        cos_theta_max.min(crate::ONE_MINUS_EPSILON)
    } else {
        -1.0
    };
    1.0 - c
}

/// A uniform direction in the cone `cos θ ≥ cos θ_max` around `+z`:
/// [`sample_uniform_cap`] with `h = 1 − cos θ_max`.
///
/// **Inaccurate for small cones**: `cos θ_max` in `f32` has steps of 2⁻²⁴ near 1, so the
/// cap's solid angle is off by +1.75 % at θ_max = 0.1°, −6 % at 0.05°, and is 2π·2⁻²⁴ for
/// every cone below about 0.02°. Use [`sample_uniform_cap`] with
/// [`cap_height_from_angle`] or [`cap_height_from_sin_squared`] for sun disks and small
/// sphere lights. `cos θ_max` is clamped into `[−1, ONE_MINUS_EPSILON]` (NaN → −1), so
/// `cos θ_max = −1` is the whole sphere and `0` the hemisphere.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_uniform_cone, pdf_uniform_cone, sample_uniform_cone};
/// let cos_max = 0.9;
/// let w = sample_uniform_cone(Vec2::new(0.5, 0.1), cos_max);
/// assert!((w.z - 0.95).abs() < 1e-6 && (w.length() - 1.0).abs() < 1e-6);
/// assert!((pdf_uniform_cone(w, cos_max) - 1.0 / (core::f32::consts::TAU * 0.1)).abs() < 1e-3);
/// assert!((invert_uniform_cone(w, cos_max) - Vec2::new(0.5, 0.1)).length() < 1e-5);
/// ```
#[inline]
pub fn sample_uniform_cone(u: Vec2, cos_theta_max: f32) -> Vec3 {
    sample_uniform_cap(u, cone_height(cos_theta_max))
}

/// The density of [`sample_uniform_cone`] per unit solid angle: [`pdf_uniform_cap`] with
/// `h = 1 − cos θ_max`, i.e. `1/(2π(1 − cos θ_max))` inside the cone, 0 outside (and for
/// NaN). `w` must be a unit vector.
///
/// ```
/// use glam::Vec3;
/// use vzorek::warp::pdf_uniform_cone;
/// // The cap cos θ ≥ 0.5 has solid angle 2π · 0.5 = π.
/// assert!((pdf_uniform_cone(Vec3::Z, 0.5) - 1.0 / core::f32::consts::PI).abs() < 1e-7);
/// assert_eq!(pdf_uniform_cone(Vec3::X, 0.5), 0.0); // outside the cap
/// // cos θ_max = −1 is the whole sphere.
/// assert!((pdf_uniform_cone(-Vec3::Z, -1.0) - 0.25 / core::f32::consts::PI).abs() < 1e-7);
/// ```
#[inline]
pub fn pdf_uniform_cone(w: Vec3, cos_theta_max: f32) -> f32 {
    pdf_uniform_cap(w, cone_height(cos_theta_max))
}

/// The inverse of [`sample_uniform_cone`]: `u₁ = (1 − cos θ)/(1 − cos θ_max)`, `u₂ = φ/2π`.
///
/// `w` is normalized first; zero or non-finite `w` gives `(0, 0)`; directions outside the
/// cone give `u₁` clamped to `ONE_MINUS_EPSILON`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_uniform_cone;
/// assert_eq!(invert_uniform_cone(Vec3::Z, 0.9), Vec2::ZERO); // the axis
/// // cos θ = 0.95 in the cap cos θ ≥ 0.9 at φ = π: u = ((1 − 0.95)/0.1, 0.5).
/// let w = Vec3::new(-(1.0f32 - 0.95 * 0.95).sqrt(), 0.0, 0.95);
/// assert!((invert_uniform_cone(w, 0.9) - Vec2::new(0.5, 0.5)).length() < 1e-5);
/// assert_eq!(invert_uniform_cone(-Vec3::Z, 0.9).x, vzorek::ONE_MINUS_EPSILON); // outside
/// ```
#[inline]
pub fn invert_uniform_cone(w: Vec3, cos_theta_max: f32) -> Vec2 {
    invert_uniform_cap(w, cone_height(cos_theta_max))
}

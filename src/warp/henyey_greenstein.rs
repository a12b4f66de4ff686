//! The Henyey–Greenstein phase function about `+z`, per unit solid angle:
//! `p(ω) = (1 − g²) / (4π (1 + g² − 2g cos θ)^{3/2})`, with `cos θ = ω.z`; `g > 0` scatters
//! towards `+z` (forward, when `+z` is the direction of travel), `g < 0` away from it, and
//! `g = 0` is the uniform sphere (Henyey & Greenstein 1941; PBRT-v4 `SampleHenyeyGreenstein`).
//!
//! Sampling inverts the CDF of `cos θ`, `u = (1 − g)(1 + cos θ) / (t(1 + g + t))` with
//! `t = √(1 + g² − 2g cos θ)`. PBRT's closed form
//! `cos θ = (1 + g² − ((1 − g²)/(1 − g + 2gu))²) / 2g` divides by `g` (so PBRT switches to
//! the uniform sphere below `|g| = 10⁻³`, a visible bias near it) and cancels near both
//! poles (so PBRT clamps `|g| ≤ 0.99`). Here both ends are formed without cancellation:
//!
//! * `1 − cos θ = 2(1 − g)²(1 − u)(1 + gu) / D²`,
//! * `1 + cos θ = 2(1 + g)² u (1 − g(1 − u)) / D²`, with `D = 1 − g + 2gu`,
//!
//! each factor formed as a sum of non-negative terms (`D = (1 − g) + 2gu` for `g ≥ 0`,
//! `(1 + g) + 2|g|(1 − u)` for `g < 0`, and likewise `1 + gu`, `1 − g(1 − u)`), so
//! `sin θ = √((1 − cos θ)(1 + cos θ))` is accurate at both poles, `g = 0` is exactly
//! the uniform sphere's map and every `|g| < 1` works. The denominator of the pdf is formed
//! as `(1 − g)² + 2g(1 − cos θ)` for `g ≥ 0` (and `(1 + g)² − 2g(1 + cos θ)` for `g < 0`),
//! which does not cancel at the peak.
//!
//! `g` is clamped into `[−ONE_MINUS_EPSILON, ONE_MINUS_EPSILON]`; NaN → 0.

use core::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::{one_minus_z, spherical_direction, turn_fraction};
use crate::fixed::{ONE_MINUS_EPSILON, clamp_unit, clamp_unit_vec2};
use crate::frame::unit_direction;

/// `g` as the Henyey–Greenstein functions use it.
#[inline]
fn asymmetry(g: f32) -> f32 {
    if g.is_nan() {
        0.0
    } else {
        g.clamp(-ONE_MINUS_EPSILON, ONE_MINUS_EPSILON)
    }
}

/// `1 + g² − 2g cos θ` from `1 − cos θ` and `1 + cos θ`, without cancellation.
#[inline]
fn distance_squared(g: f32, one_minus_cos: f32, one_plus_cos: f32) -> f32 {
    if g >= 0.0 {
        let d = 1.0 - g;
        d * d + 2.0 * g * one_minus_cos
    } else {
        let d = 1.0 + g;
        d * d - 2.0 * g * one_plus_cos
    }
}

/// A direction scattered by the Henyey–Greenstein phase function of asymmetry `g` about
/// `+z`: `cos θ` from `u.x` by the formulas of the [module documentation](self), `φ = 2πu.y`.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_henyey_greenstein, pdf_henyey_greenstein, sample_henyey_greenstein};
/// let u = Vec2::new(0.3, 0.8);
/// let w = sample_henyey_greenstein(0.7, u);
/// assert!((w.length() - 1.0).abs() < 1e-6);
/// assert!((invert_henyey_greenstein(0.7, w) - u).abs().max_element() < 1e-5);
/// // g = 0 is the uniform sphere: cos θ = 2u − 1 and p = 1/4π.
/// assert!((sample_henyey_greenstein(0.0, u).z - (-0.4)).abs() < 1e-6);
/// assert!((pdf_henyey_greenstein(0.0, 0.3) - 0.25 / core::f32::consts::PI).abs() < 1e-8);
/// ```
#[inline]
pub fn sample_henyey_greenstein(g: f32, u: Vec2) -> Vec3 {
    let g = asymmetry(g);
    let u = clamp_unit_vec2(u);
    let (v, w) = (u.x, 1.0 - u.x);
    let (gm, gp) = (1.0 - g, 1.0 + g);
    // D = 1 − g + 2gv, 1 + gv and 1 − gw, each as a sum of non-negative terms.
    let (d, one_plus_gv, one_minus_gw) = if g >= 0.0 {
        (gm + 2.0 * g * v, 1.0 + g * v, gm + g * v)
    } else {
        (gp - 2.0 * g * w, gp - g * w, 1.0 - g * w)
    };
    let inv_d2 = 1.0 / (d * d);
    let one_minus_cos = 2.0 * gm * gm * w * one_plus_gv * inv_d2;
    let one_plus_cos = 2.0 * gp * gp * v * one_minus_gw * inv_d2;
    let cos_theta = if one_minus_cos < one_plus_cos {
        1.0 - one_minus_cos
    } else {
        one_plus_cos - 1.0
    };
    let sin_theta = libm::sqrtf((one_minus_cos * one_plus_cos).max(0.0));
    spherical_direction(sin_theta, cos_theta.clamp(-1.0, 1.0), u.y)
}

/// The Henyey–Greenstein density per unit solid angle at `cos θ` (clamped into `[−1, 1]`):
/// `(1 − g²) / (4π (1 + g² − 2g cos θ)^{3/2})`; 0 for NaN.
///
/// ```
/// use vzorek::warp::pdf_henyey_greenstein;
/// let pi = core::f32::consts::PI;
/// // Forward peak (1 + g)/(4π(1 − g)²), backward (1 − g)/(4π(1 + g)²).
/// assert!((pdf_henyey_greenstein(0.5, 1.0) - 1.5 / (4.0 * pi * 0.25)).abs() < 1e-6);
/// assert!((pdf_henyey_greenstein(0.5, -1.0) - 0.5 / (4.0 * pi * 2.25)).abs() < 1e-7);
/// // Sharp lobes keep their peak: g = 0.9999 gives (1.9999)/(4π · 10⁻⁸).
/// assert!((pdf_henyey_greenstein(0.9999, 1.0) / 1.5915e7 - 1.0).abs() < 1e-3);
/// ```
#[inline]
pub fn pdf_henyey_greenstein(g: f32, cos_theta: f32) -> f32 {
    if cos_theta.is_nan() {
        return 0.0;
    }
    let g = asymmetry(g);
    let c = cos_theta.clamp(-1.0, 1.0);
    let d2 = distance_squared(g, 1.0 - c, 1.0 + c);
    (1.0 - g) * (1.0 + g) / (4.0 * PI * d2 * libm::sqrtf(d2))
}

/// The inverse of [`sample_henyey_greenstein`]: `u.x = (1 − g)(1 + cos θ) / (t(1 + g + t))`,
/// `t = √(1 + g² − 2g cos θ)`, `u.y = φ/2π`. `w` is normalized first; zero or non-finite
/// `w` gives `(0, 0)`.
///
/// ```
/// use glam::{Vec2, Vec3};
/// use vzorek::warp::invert_henyey_greenstein;
/// assert_eq!(invert_henyey_greenstein(0.0, Vec3::new(1.0, 0.0, 0.0)), Vec2::new(0.5, 0.0));
/// assert_eq!(invert_henyey_greenstein(0.9, -Vec3::Z).x, 0.0);
/// ```
#[inline]
pub fn invert_henyey_greenstein(g: f32, w: Vec3) -> Vec2 {
    let Some(w) = unit_direction(w) else {
        return Vec2::ZERO;
    };
    let g = asymmetry(g);
    let one_minus_cos = one_minus_z(w);
    let one_plus_cos = one_minus_z(-w);
    let t = libm::sqrtf(distance_squared(g, one_minus_cos, one_plus_cos));
    let u1 = (1.0 - g) * one_plus_cos / (t * (1.0 + g + t));
    Vec2::new(clamp_unit(u1), turn_fraction(w.y, w.x))
}

//! The unit disk: polar and concentric (Shirley–Chiu) equal-area maps.
//!
//! Both maps have the constant density [`pdf_uniform_disk`] `= 1/π` per unit area.
//!
//! **The WRONG polar map.** `θ = 2πu₁, r = u₂` is not uniform: the ring at radius `r` has
//! circumference `2πr`, so an equal share of samples per unit radius means a density of
//! `1/(2πr)` per unit area, which grows without bound at the centre; samples cluster there.
//! The RIGHT map inverts the radial CDF `P(r) = r²` (the area fraction inside radius `r`):
//! `r = √u₂` (Křivánek's notes; `tests/warp_chi2.rs` keeps the wrong one as a fixture the
//! χ² harness must reject).
//!
//! **Polar versus concentric.** The polar map squeezes the square's `u₁ = 0` edge onto the
//! centre and stretches cells near the rim, so strata of a stratified or low-discrepancy
//! pattern become long thin wedges. Shirley and Chiu's concentric map (*A Low Distortion Map
//! Between Disk and Square*, JGT 1997) sends concentric squares to concentric circles,
//! keeping cells compact and adjacent strata adjacent, which is why the cosine-weighted
//! hemisphere builds on it by default.

use core::f32::consts::{FRAC_1_PI, FRAC_PI_2, FRAC_PI_4, PI};

use glam::Vec2;

use super::maths::sin_cos_quarter_pi;
use super::{TWO_PI, turn_fraction, unit_circle_point};
use crate::fixed::{clamp_unit, clamp_unit_vec2};

/// The largest radius a disk warp returns: `1 − 2⁻²¹`.
///
/// `r·(cos φ, sin φ)` is rounded, and `cos² φ + sin² φ` can exceed 1 by a few units in the
/// last place; capping `r` keeps `|p|² ≤ 1` for every returned point. It moves only the
/// outermost `≈ 2⁻²⁰` of the radial CDF.
pub(crate) const RADIUS_MAX: f32 = 1.0 - 1.0 / 2_097_152.0;

/// A uniform point of the unit disk by the polar map `θ = 2πu₁, r = √u₂`.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_uniform_disk_polar, pdf_uniform_disk, sample_uniform_disk_polar};
/// let p = sample_uniform_disk_polar(Vec2::new(0.25, 0.64));
/// assert!((p - Vec2::new(0.0, 0.8)).length() < 1e-6);
/// assert_eq!(pdf_uniform_disk(p), 1.0 / core::f32::consts::PI);
/// assert!((invert_uniform_disk_polar(p) - Vec2::new(0.25, 0.64)).length() < 1e-6);
/// ```
#[inline]
pub fn sample_uniform_disk_polar(u: Vec2) -> Vec2 {
    let u = clamp_unit_vec2(u);
    let r = libm::sqrtf(u.y).min(RADIUS_MAX);
    unit_circle_point(u.x) * r
}

/// The density of both uniform disk warps per unit area: `1/π` on the closed unit disk
/// (`|p|² ≤ 1`), 0 outside it and for NaN.
///
/// ```
/// use glam::Vec2;
/// assert_eq!(vzorek::warp::pdf_uniform_disk(Vec2::new(2.0, 0.0)), 0.0);
/// ```
#[inline]
pub fn pdf_uniform_disk(p: Vec2) -> f32 {
    if p.length_squared() <= 1.0 {
        FRAC_1_PI
    } else {
        0.0
    }
}

/// The inverse of [`sample_uniform_disk_polar`]: `u₁ = atan2(y, x)/2π` (wrapped into
/// [0, 1)), `u₂ = x² + y²`.
///
/// Points outside the disk give `u₂` clamped to `ONE_MINUS_EPSILON`; non-finite points give
/// `(0, 0)`. The map is not one-to-one at the centre (every `u₁` gives it) and along `φ = 0`
/// (`u₁ = 0` and `u₁ → 1` meet).
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::invert_uniform_disk_polar;
/// // Radius 0.5 at φ = π: u = (0.5, 0.25).
/// assert!((invert_uniform_disk_polar(Vec2::new(-0.5, 0.0)) - Vec2::new(0.5, 0.25)).length() < 1e-6);
/// assert_eq!(invert_uniform_disk_polar(Vec2::new(3.0, 0.0)).y, vzorek::ONE_MINUS_EPSILON);
/// assert_eq!(invert_uniform_disk_polar(Vec2::NAN), Vec2::ZERO);
/// ```
#[inline]
pub fn invert_uniform_disk_polar(p: Vec2) -> Vec2 {
    if !p.is_finite() {
        return Vec2::ZERO;
    }
    Vec2::new(turn_fraction(p.y, p.x), clamp_unit(p.length_squared()))
}

/// The concentric map's signed radius `r` and unit direction `(cos φ, sin φ)`: with
/// `a = 2u₁ − 1`, `b = 2u₂ − 1`, where `|a| > |b|`, `r = a` and `φ = t = (π/4)(b/a)`;
/// otherwise `r = b` and `φ = π/2 − t` with `t = (π/4)(a/b)`, whose cosine and sine are
/// `sin t` and `cos t` exactly. Either way `t ∈ [−π/4, π/4]`, so the sine and cosine come from
/// [`sin_cos_quarter_pi`] without range reduction (and without rounding `π/2 − t`). The point
/// is `r·(cos φ, sin φ)`; `r` is negative on the left and bottom wedges. The centre gives
/// `(0, (1, 0))`.
#[inline]
pub(crate) fn concentric_radius_direction(u: Vec2) -> (f32, Vec2) {
    let u = clamp_unit_vec2(u);
    let a = 2.0 * u.x - 1.0;
    let b = 2.0 * u.y - 1.0;
    if a == 0.0 && b == 0.0 {
        return (0.0, Vec2::X);
    }
    let steep = a.abs() <= b.abs();
    let (r, other) = if steep { (b, a) } else { (a, b) };
    let (sin, cos) = sin_cos_quarter_pi(FRAC_PI_4 * (other / r));
    let direction = if steep {
        Vec2::new(sin, cos)
    } else {
        Vec2::new(cos, sin)
    };
    (r.clamp(-RADIUS_MAX, RADIUS_MAX), direction)
}

/// A uniform point of the unit disk by Shirley and Chiu's concentric map (JGT 1997).
///
/// With `a = 2u₁ − 1`, `b = 2u₂ − 1`: where `|a| > |b|`, `r = a` and `φ = (π/4)(b/a)`;
/// otherwise `r = b` and `φ = π/2 − (π/4)(a/b)`; the point is `r·(cos φ, sin φ)`. Each
/// concentric square `max(|a|, |b|) = r` goes to the circle of radius `r`, which makes the map
/// equal-area with density [`pdf_uniform_disk`].
///
/// In the second case `(cos φ, sin φ) = (sin t, cos t)` with `t = (π/4)(a/b)`, so both cases
/// need the sine and cosine of an angle in `[−π/4, π/4]` only: a short polynomial pair of the
/// crate's own (within 0.81 ulp; plain `f32` arithmetic, the same bits on every target), not a
/// general `sincos` with its range reduction. On the axes (`a = 0` or `b = 0`) the point lies
/// exactly on them.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::{invert_uniform_disk_concentric, sample_uniform_disk_concentric};
/// assert_eq!(sample_uniform_disk_concentric(Vec2::splat(0.5)), Vec2::ZERO);
/// let p = sample_uniform_disk_concentric(Vec2::new(0.9, 0.5)); // on the +x axis
/// assert!((p - Vec2::new(0.8, 0.0)).length() < 1e-6);
/// assert!((invert_uniform_disk_concentric(p) - Vec2::new(0.9, 0.5)).length() < 1e-6);
/// ```
#[inline]
pub fn sample_uniform_disk_concentric(u: Vec2) -> Vec2 {
    let (r, direction) = concentric_radius_direction(u);
    direction * r
}

/// The inverse of [`sample_uniform_disk_concentric`].
///
/// With `R = |p|` and the angle `ψ` of `p` taken in `[−π/4, 7π/4)`, the wedge containing
/// `ψ` tells which of `a = ±R`, `b = ±R` holds, and the other coordinate follows from the
/// forward formula for `φ`; then `u = ((a + 1)/2, (b + 1)/2)`. Points outside the disk are
/// pulled onto its rim; non-finite points give `(0, 0)`.
///
/// ```
/// use glam::Vec2;
/// use vzorek::warp::invert_uniform_disk_concentric;
/// assert_eq!(invert_uniform_disk_concentric(Vec2::ZERO), Vec2::splat(0.5));
/// // On the +y axis at radius 0.4: b = 0.4, a = 0, so u = (0.5, 0.7).
/// assert!((invert_uniform_disk_concentric(Vec2::new(0.0, 0.4)) - Vec2::new(0.5, 0.7)).length() < 1e-6);
/// assert_eq!(invert_uniform_disk_concentric(Vec2::new(f32::INFINITY, 0.0)), Vec2::ZERO);
/// ```
#[inline]
pub fn invert_uniform_disk_concentric(p: Vec2) -> Vec2 {
    if !p.is_finite() {
        return Vec2::ZERO;
    }
    let radius = p.length().min(1.0);
    let mut psi = libm::atan2f(p.y, p.x);
    if psi < -FRAC_PI_4 {
        psi += TWO_PI;
    }
    let per_quarter = radius * (1.0 / FRAC_PI_4);
    let (a, b) = if psi < FRAC_PI_4 {
        (radius, psi * per_quarter)
    } else if psi < 3.0 * FRAC_PI_4 {
        (-(psi - FRAC_PI_2) * per_quarter, radius)
    } else if psi < 5.0 * FRAC_PI_4 {
        (-radius, -(psi - PI) * per_quarter)
    } else {
        ((psi - 3.0 * FRAC_PI_2) * per_quarter, -radius)
    };
    clamp_unit_vec2(Vec2::new((a + 1.0) * 0.5, (b + 1.0) * 0.5))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concentric_map_sends_square_edges_to_the_rim() {
        for &u in &[
            Vec2::new(0.0, 0.3),
            Vec2::new(0.7, 0.0),
            Vec2::new(crate::ONE_MINUS_EPSILON, 0.5),
            Vec2::new(0.5, crate::ONE_MINUS_EPSILON),
        ] {
            let p = sample_uniform_disk_concentric(u);
            assert!((p.length() - 1.0).abs() < 1e-5, "{u} -> {p}");
            assert!(p.length_squared() <= 1.0);
        }
    }

    #[test]
    fn polar_map_at_u_one_stays_inside_the_disk() {
        for k in 0..10_000 {
            let u = Vec2::new(k as f32 / 10_000.0, 1.0);
            assert!(sample_uniform_disk_polar(u).length_squared() <= 1.0);
            assert!(sample_uniform_disk_concentric(Vec2::new(u.x, 1.0)).length_squared() <= 1.0);
            assert!(sample_uniform_disk_concentric(Vec2::new(1.0, u.x)).length_squared() <= 1.0);
        }
    }
}

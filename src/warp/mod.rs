//! Warps from the unit square to disks, hemispheres, spheres, cones, triangles and lobes.
//!
//! Every warp is a trio, side by side in one file: `sample_X(u)` maps a point of the unit
//! square to the domain, `pdf_X(x)` is the density of the result in the measure the caller
//! integrates against (area for disks and triangles, solid angle for directions), and
//! `invert_X(x)` maps a point of the domain back to the `u` that produces it.
//!
//! | family | sample | measure of the pdf |
//! |---|---|---|
//! | [`disk`] | [`sample_uniform_disk_polar`], [`sample_uniform_disk_concentric`] | area |
//! | [`hemisphere`] | [`sample_uniform_hemisphere`], [`sample_cosine_hemisphere`], [`sample_cosine_hemisphere_polar`] | solid angle |
//! | [`sphere`] | [`sample_uniform_sphere`] | solid angle |
//! | [`cone`] | [`sample_uniform_cap`] (by `1 − cos θ_max`), [`sample_uniform_cone`] | solid angle |
//! | [`phong_lobe`] | [`sample_phong_lobe`] | solid angle |
//! | [`triangle`] | [`sample_uniform_triangle`] | area of the reference triangle |
//!
//! ## The contract at the edges
//!
//! * Every `u` passes through [`crate::fixed::clamp_unit`] first: NaN becomes 0, values
//!   outside [0, 1) are clamped into `[0, ONE_MINUS_EPSILON]`.
//! * Results are finite and inside their domain for *every* input (disk points have
//!   `|p|² ≤ 1`; directions are unit vectors within their hemisphere, cap or lobe).
//! * A direction that a `sample_*` function returns never has a zero pdf: the hemisphere
//!   warps never return `z = 0` (pbrt-v4 issue #313, where `u` near 1 gave `wi.z = 0`, a zero
//!   pdf and then NaN in the estimator).
//! * `invert_*` accepts any input too, returns a point of `[0, ONE_MINUS_EPSILON]²`, and is the
//!   exact inverse of `sample_*` away from the seams where the warp is not one-to-one
//!   (`φ = 0`, the poles, the disk's centre).
//!
//! Local frame: directions are expressed with `+z` as the normal (or lobe axis); use
//! [`crate::frame::Frame`] to move them into the world.
//!
//! ## Adding a warp
//!
//! A new warp goes in its own file here (or next to its family), as a `sample_`/`pdf_`/
//! `invert_` trio whose doc comments state the formulas, with a runnable example each. It is
//! re-exported below, gets a row in the table above, a χ² test in `tests/chi2_warps.rs`, a
//! round trip in `tests/warp_round_trip.rs`, a pdf integral in `tests/warp_pdf_integral.rs`,
//! special floats in `tests/warp_special_floats.rs` and golden bits in `tests/warp_golden.rs`.

pub mod cone;
pub mod disk;
pub mod hemisphere;
pub mod phong_lobe;
pub mod sphere;
pub mod triangle;

pub use cone::{
    cap_height_from_angle, cap_height_from_sin_squared, invert_uniform_cap, invert_uniform_cone,
    pdf_uniform_cap, pdf_uniform_cone, sample_uniform_cap, sample_uniform_cone,
};
pub use disk::{
    invert_uniform_disk_concentric, invert_uniform_disk_polar, pdf_uniform_disk,
    sample_uniform_disk_concentric, sample_uniform_disk_polar,
};
pub use hemisphere::{
    invert_cosine_hemisphere, invert_cosine_hemisphere_polar, invert_uniform_hemisphere,
    pdf_cosine_hemisphere, pdf_uniform_hemisphere, sample_cosine_hemisphere,
    sample_cosine_hemisphere_polar, sample_uniform_hemisphere,
};
pub use phong_lobe::{PHONG_EXPONENT_MAX, invert_phong_lobe, pdf_phong_lobe, sample_phong_lobe};
pub use sphere::{invert_uniform_sphere, pdf_uniform_sphere, sample_uniform_sphere};
pub use triangle::{invert_uniform_triangle, pdf_uniform_triangle, sample_uniform_triangle};

use glam::{Vec2, Vec3};

/// 2π as `f32`.
pub(crate) const TWO_PI: f32 = core::f32::consts::TAU;

/// 2⁻²⁴, the spacing of [`crate::fixed::to_f32`]'s outputs; the smallest positive `u` the
/// warps that take a root or a logarithm of `u` work with.
pub(crate) const SMALLEST_UNIT_STEP: f32 = 1.0 / 16_777_216.0;

/// `(cos 2πu, sin 2πu)` for a clamped `u`.
#[inline]
pub(crate) fn unit_circle_point(u: f32) -> Vec2 {
    let (sin, cos) = libm::sincosf(TWO_PI * u);
    Vec2::new(cos, sin)
}

/// The fraction of a full turn of the angle of `(x, y)`: `atan2(y, x) / 2π` wrapped into
/// `[0, 1)` and clamped to `[0, ONE_MINUS_EPSILON]`. 0 for non-finite input.
#[inline]
pub(crate) fn turn_fraction(y: f32, x: f32) -> f32 {
    let mut t = libm::atan2f(y, x) * (1.0 / TWO_PI);
    if t < 0.0 {
        t += 1.0;
    }
    crate::fixed::clamp_unit(t)
}

/// The unit direction with polar angle given by `(sin θ, cos θ)` and azimuth `2π·u_phi`.
#[inline]
pub(crate) fn spherical_direction(sin_theta: f32, cos_theta: f32, u_phi: f32) -> Vec3 {
    let ring = unit_circle_point(u_phi) * sin_theta;
    Vec3::new(ring.x, ring.y, cos_theta)
}

/// `w` scaled to unit length, or `None` when that is impossible (zero, NaN, infinite); also
/// right for finite vectors whose squared length leaves the `f32` range
/// ([`crate::frame::unit_direction`]).
#[inline]
pub(crate) fn unit_or_none(w: Vec3) -> Option<Vec3> {
    crate::frame::unit_direction(w)
}

/// `1 − z` for a unit vector, computed without cancellation near `z = 1`: there it equals
/// `(x² + y²) / (1 + z)`.
#[inline]
pub(crate) fn one_minus_z(w: Vec3) -> f32 {
    if w.z > 0.5 {
        (w.x * w.x + w.y * w.y) / (1.0 + w.z)
    } else {
        1.0 - w.z
    }
}

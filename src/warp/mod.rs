//! Warps from the unit interval and square to disks, hemispheres, spheres, cones, triangles
//! and lobes, the solid angles of spherical triangles and rectangles, and the analytic 1D/2D
//! densities a renderer meets next.
//!
//! Every warp is a trio, side by side in one file: `sample_X(u)` maps a point of the unit
//! interval or square to the domain, `pdf_X(x)` is the density of the result in the measure the caller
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
//! | [`spherical_triangle`] | [`sample_spherical_triangle`] (Arvo 1995) | solid angle, `1/Ω` |
//! | [`spherical_rectangle`] | [`sample_spherical_rectangle`] (Ureña et al. 2013) | solid angle, `1/Ω` |
//! | [`henyey_greenstein`] | [`sample_henyey_greenstein`] (phase function about `+z`) | solid angle |
//! | [`von_mises_fisher`] | [`sample_von_mises_fisher`] (spherical Gaussian about `+z`) | solid angle |
//! | [`linear`] | [`sample_linear`] on `[0, 1]`, [`sample_bilinear`] on `[0, 1]²` | length, area |
//! | [`tent`] | [`sample_tent`] on `[−r, r]` | length |
//! | [`exponential`] | [`sample_exponential`], [`sample_trimmed_exponential`] on `[0, x_max]` | length |
//! | [`normal`] | [`sample_normal`] (inverse CDF: invertible, takes QMC points) | length |
//! | [`logistic`] | [`sample_logistic`], [`sample_trimmed_logistic`] on `[a, b]` | length |
//! | [`smoothstep`] | [`sample_smoothstep`] on `[a, b]` | length |
//! | [`wavelength`] | [`sample_visible_wavelength`], nm on `[360, 830]` | nm |
//! | [`around`] | world-space forms with a normal or axis: [`sample_cosine_hemisphere_around`], [`sample_uniform_hemisphere_around`], [`sample_phong_lobe_around`] | solid angle |
//!
//! The 1D warps take their parameters first (`sample_linear(a, b, u)`, as the names of the
//! issue that asked for them). Their parameters are free, so each clamps them as its module
//! documents, never returning NaN: scales and rates into `[SCALE_MIN, SCALE_MAX]`
//! (`10⁻³⁰ … 10³⁰`), interval bounds into `±2¹²⁶` (NaN → the far end, reversed bounds swapped,
//! a zero width widened to `2⁻²⁰` of the bounds), weights NaN/negative → 0 with all-zero
//! → uniform. Where the density is 0 at an end of the domain (linear with `a = 0`, tent,
//! smoothstep), or the inverse CDF is infinite there (normal, logistic), `u` is first raised
//! to `2⁻²⁴`, so a sample always has a positive, finite pdf.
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
//! [`crate::frame::Frame`] to move them into the world, or the `_around(n, …)` forms of
//! [`around`] (`sample_cosine_hemisphere_around(n, u)`, `pdf_cosine_hemisphere_around(n, wi)`,
//! the same for the uniform hemisphere and the Phong lobe), which take and return world
//! directions. The local trios stay the primitives; the world forms are one `Frame` away.
//!
//! ## Adding a warp
//!
//! A new warp goes in its own file here (or next to its family: one file per family, each
//! under ~600 lines), as a `sample_`/`pdf_`/`invert_` trio whose doc comments state the
//! formula, its source (paper, PBRT, Mitsuba) and the clamps of its parameters, with a
//! runnable example each. Parameter clamps shared by several families live in
//! `parameter.rs`. The warp is re-exported below, gets a row in the table above, and one
//! entry in the test-side table `tests/support/warps.rs` (its trio, its region, the parameter
//! cases of each check), which gives it a χ² test (`tests/warp_chi2.rs`), both round trips
//! (`tests/warp_round_trip.rs`), a pdf integral (`tests/warp_pdf_integral.rs`) and the
//! special-float sweeps (`tests/warp_special_floats.rs`); it also gets a wrong-pdf fixture
//! that must fail in `tests/warp_chi2.rs`, properties in `tests/properties_warp.rs`, a fuzz
//! target in `fuzz/`, golden values in
//! `examples/golden/src/warp*.rs`, and a criterion group against its peers in `benches/`.

pub mod around;
pub mod cone;
pub mod disk;
pub mod exponential;
pub mod hemisphere;
pub mod henyey_greenstein;
pub mod linear;
pub mod logistic;
mod maths;
pub mod normal;
mod parameter;
pub mod phong_lobe;
pub mod smoothstep;
pub mod sphere;
pub mod spherical_rectangle;
pub mod spherical_triangle;
pub mod tent;
pub mod triangle;
pub mod von_mises_fisher;
pub mod wavelength;

pub use around::{
    invert_cosine_hemisphere_around, invert_phong_lobe_around, invert_uniform_hemisphere_around,
    pdf_cosine_hemisphere_around, pdf_phong_lobe_around, pdf_uniform_hemisphere_around,
    sample_cosine_hemisphere_around, sample_phong_lobe_around, sample_uniform_hemisphere_around,
};
pub use cone::{
    cap_height_from_angle, cap_height_from_sin_squared, invert_uniform_cap, invert_uniform_cone,
    pdf_uniform_cap, pdf_uniform_cone, sample_uniform_cap, sample_uniform_cone,
};
pub use disk::{
    invert_uniform_disk_concentric, invert_uniform_disk_polar, pdf_uniform_disk,
    sample_uniform_disk_concentric, sample_uniform_disk_polar,
};
pub use exponential::{
    invert_exponential, invert_trimmed_exponential, pdf_exponential, pdf_trimmed_exponential,
    sample_exponential, sample_trimmed_exponential,
};
pub use hemisphere::{
    invert_cosine_hemisphere, invert_cosine_hemisphere_polar, invert_uniform_hemisphere,
    pdf_cosine_hemisphere, pdf_uniform_hemisphere, sample_cosine_hemisphere,
    sample_cosine_hemisphere_polar, sample_uniform_hemisphere,
};
pub use henyey_greenstein::{
    invert_henyey_greenstein, pdf_henyey_greenstein, sample_henyey_greenstein,
};
pub use linear::{
    invert_bilinear, invert_linear, pdf_bilinear, pdf_linear, sample_bilinear, sample_linear,
};
pub use logistic::{
    invert_logistic, invert_trimmed_logistic, pdf_logistic, pdf_trimmed_logistic, sample_logistic,
    sample_trimmed_logistic,
};
pub use normal::{invert_normal, pdf_normal, sample_normal};
pub use parameter::{BOUND_MAX, SCALE_MAX, SCALE_MIN};
pub use phong_lobe::{PHONG_EXPONENT_MAX, invert_phong_lobe, pdf_phong_lobe, sample_phong_lobe};
pub use smoothstep::{invert_smoothstep, pdf_smoothstep, sample_smoothstep};
pub use sphere::{invert_uniform_sphere, pdf_uniform_sphere, sample_uniform_sphere};
pub use spherical_rectangle::{
    SPHERICAL_RECTANGLE_MAX_COORDINATE, SPHERICAL_RECTANGLE_MAX_SOLID_ANGLE,
    SPHERICAL_RECTANGLE_MIN_SOLID_ANGLE, SPHERICAL_RECTANGLE_PERPENDICULAR_TOLERANCE,
    invert_spherical_rectangle, pdf_spherical_rectangle, sample_spherical_rectangle,
};
pub use spherical_triangle::{
    SPHERICAL_TRIANGLE_MAX_SOLID_ANGLE, SPHERICAL_TRIANGLE_MIN_SOLID_ANGLE, SphericalSample,
    invert_spherical_triangle, pdf_spherical_triangle, sample_spherical_triangle,
    spherical_triangle_solid_angle,
};
pub use tent::{invert_tent, pdf_tent, sample_tent};
pub use triangle::{invert_uniform_triangle, pdf_uniform_triangle, sample_uniform_triangle};
pub use von_mises_fisher::{
    VON_MISES_FISHER_KAPPA_MAX, invert_von_mises_fisher, pdf_von_mises_fisher,
    sample_von_mises_fisher,
};
pub use wavelength::{
    VISIBLE_WAVELENGTH_MAX, VISIBLE_WAVELENGTH_MIN, invert_visible_wavelength,
    pdf_visible_wavelength, sample_visible_wavelength,
};

use glam::{Vec2, Vec3};

/// 2π as `f32`.
pub(crate) const TWO_PI: f32 = core::f32::consts::TAU;

pub(crate) use crate::fixed::SMALLEST_UNIT_STEP;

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

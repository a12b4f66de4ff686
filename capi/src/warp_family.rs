//! The analytic 1D/2D warp family, `vzorek::warp`: linear, bilinear, tent, exponential
//! (plain and trimmed), normal, logistic (plain and trimmed), smoothstep, visible
//! wavelengths, Henyey–Greenstein and von Mises–Fisher, each a `sample_`/`pdf_`/`invert_`
//! trio. Total like the other warps: parameters out of range are clamped (see the Rust
//! documentation of each), `u` is clamped into [0, 1), and results are finite.

use crate::types::{vzorek_vec2, vzorek_vec3, vzorek_vec4};
use vzorek::warp;

fn corners(w: vzorek_vec4) -> [f32; 4] {
    [w.x, w.y, w.z, w.w]
}

/// A point of [0, 1) with density `2·lerp(a, b, x)/(a + b)`: `x = u(a + b)/(a + √((1 − u)a² +
/// u b²))` (PBRT-v4's `SampleLinear`); `u` clamped into [2⁻²⁴, 1 − 2⁻²⁴].
#[no_mangle]
pub extern "C" fn vzorek_sample_linear(a: f32, b: f32, u: f32) -> f32 {
    warp::sample_linear(a, b, u)
}

/// The density of `vzorek_sample_linear`: `2·lerp(a, b, x)/(a + b)` on [0, 1], 0 outside and
/// for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_linear(a: f32, b: f32, x: f32) -> f32 {
    warp::pdf_linear(a, b, x)
}

/// The inverse of `vzorek_sample_linear`, the CDF `x(a(2 − x) + b x)/(a + b)` for `x` clamped
/// into [0, 1).
#[no_mangle]
pub extern "C" fn vzorek_invert_linear(a: f32, b: f32, x: f32) -> f32 {
    warp::invert_linear(a, b, x)
}

/// A point of [0, 1)² with density ∝ the bilinear interpolation of the corner weights `w =
/// (w00, w10, w01, w11)` in `(x, y, z, w)` (`wXY` at corner (X, Y)): `y` by the linear
/// marginal, then `x` by the linear conditional (PBRT-v4's `SampleBilinear`).
#[no_mangle]
pub extern "C" fn vzorek_sample_bilinear(w: vzorek_vec4, u: vzorek_vec2) -> vzorek_vec2 {
    warp::sample_bilinear(corners(w), u.into()).into()
}

/// The density of `vzorek_sample_bilinear` on [0, 1]²: `4·bilerp(w, p)/(w00 + w10 + w01 +
/// w11)`; 0 outside and for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_bilinear(w: vzorek_vec4, p: vzorek_vec2) -> f32 {
    warp::pdf_bilinear(corners(w), p.into())
}

/// The inverse of `vzorek_sample_bilinear` (marginal CDF, then the conditional's); `p`
/// clamped into [0, 1)².
#[no_mangle]
pub extern "C" fn vzorek_invert_bilinear(w: vzorek_vec4, p: vzorek_vec2) -> vzorek_vec2 {
    warp::invert_bilinear(corners(w), p.into()).into()
}

/// A point of (−r, r) with the tent density `(r − |x|)/r²`: `x = r(√(2u) − 1)` for `u < ½`,
/// `r(1 − √(2(1 − u)))` otherwise.
#[no_mangle]
pub extern "C" fn vzorek_sample_tent(radius: f32, u: f32) -> f32 {
    warp::sample_tent(radius, u)
}

/// The tent density `(1 − |x|/r)/r` for `|x| < r`, 0 otherwise and for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_tent(radius: f32, x: f32) -> f32 {
    warp::pdf_tent(radius, x)
}

/// The inverse of `vzorek_sample_tent`, its CDF, in [0, 1 − ε].
#[no_mangle]
pub extern "C" fn vzorek_invert_tent(radius: f32, x: f32) -> f32 {
    warp::invert_tent(radius, x)
}

/// A distance `x ≥ 0` with density `λ e^{−λx}`: `x = −log1p(−u)/λ`.
#[no_mangle]
pub extern "C" fn vzorek_sample_exponential(rate: f32, u: f32) -> f32 {
    warp::sample_exponential(rate, u)
}

/// The exponential density `λ e^{−λx}` for `x ≥ 0`; 0 for `x < 0` and NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_exponential(rate: f32, x: f32) -> f32 {
    warp::pdf_exponential(rate, x)
}

/// The inverse of `vzorek_sample_exponential`, the CDF `−expm1(−λx)`, in [0, 1 − ε].
#[no_mangle]
pub extern "C" fn vzorek_invert_exponential(rate: f32, x: f32) -> f32 {
    warp::invert_exponential(rate, x)
}

/// A distance in [0, x_max] with density `λ e^{−λx}/(1 − e^{−λ x_max})`: `x =
/// −log1p(u·expm1(−λ x_max))/λ`.
#[no_mangle]
pub extern "C" fn vzorek_sample_trimmed_exponential(rate: f32, x_max: f32, u: f32) -> f32 {
    warp::sample_trimmed_exponential(rate, x_max, u)
}

/// The density of `vzorek_sample_trimmed_exponential` on [0, x_max]; 0 outside and for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_trimmed_exponential(rate: f32, x_max: f32, x: f32) -> f32 {
    warp::pdf_trimmed_exponential(rate, x_max, x)
}

/// The inverse of `vzorek_sample_trimmed_exponential`: `expm1(−λx)/expm1(−λ x_max)`.
#[no_mangle]
pub extern "C" fn vzorek_invert_trimmed_exponential(rate: f32, x_max: f32, x: f32) -> f32 {
    warp::invert_trimmed_exponential(rate, x_max, x)
}

/// A point with the normal density of mean μ and deviation σ: `x = μ + σ√2·erf⁻¹(2u − 1)`.
#[no_mangle]
pub extern "C" fn vzorek_sample_normal(mean: f32, sigma: f32, u: f32) -> f32 {
    warp::sample_normal(mean, sigma, u)
}

/// The normal density `e^{−z²/2}/(σ√(2π))`, `z = (x − μ)/σ`; 0 for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_normal(mean: f32, sigma: f32, x: f32) -> f32 {
    warp::pdf_normal(mean, sigma, x)
}

/// The inverse of `vzorek_sample_normal`, the CDF `½ erfc(−(x − μ)/(σ√2))`, in [0, 1 − ε].
#[no_mangle]
pub extern "C" fn vzorek_invert_normal(mean: f32, sigma: f32, x: f32) -> f32 {
    warp::invert_normal(mean, sigma, x)
}

/// A point with the logistic density of scale s: `x = s·ln(u/(1 − u))`.
#[no_mangle]
pub extern "C" fn vzorek_sample_logistic(scale: f32, u: f32) -> f32 {
    warp::sample_logistic(scale, u)
}

/// The logistic density `e^{−|x|/s}/(s(1 + e^{−|x|/s})²)`; 0 for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_logistic(scale: f32, x: f32) -> f32 {
    warp::pdf_logistic(scale, x)
}

/// The inverse of `vzorek_sample_logistic`, the CDF `1/(1 + e^{−x/s})`, in [0, 1 − ε].
#[no_mangle]
pub extern "C" fn vzorek_invert_logistic(scale: f32, x: f32) -> f32 {
    warp::invert_logistic(scale, x)
}

/// A point of [a, b] with the logistic density of scale s trimmed to it: `x = P⁻¹(P(a) +
/// u(P(b) − P(a)))`, stable in the tails.
#[no_mangle]
pub extern "C" fn vzorek_sample_trimmed_logistic(scale: f32, a: f32, b: f32, u: f32) -> f32 {
    warp::sample_trimmed_logistic(scale, a, b, u)
}

/// The density of `vzorek_sample_trimmed_logistic`, `p(x)/(P(b) − P(a))` on [a, b]; 0 outside
/// and for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_trimmed_logistic(scale: f32, a: f32, b: f32, x: f32) -> f32 {
    warp::pdf_trimmed_logistic(scale, a, b, x)
}

/// The inverse of `vzorek_sample_trimmed_logistic`: `(P(x) − P(a))/(P(b) − P(a))`.
#[no_mangle]
pub extern "C" fn vzorek_invert_trimmed_logistic(scale: f32, a: f32, b: f32, x: f32) -> f32 {
    warp::invert_trimmed_logistic(scale, a, b, x)
}

/// A point of [a, b] with the smoothstep density: `x = a + t(b − a)` with `2t³ − t⁴ = u`.
#[no_mangle]
pub extern "C" fn vzorek_sample_smoothstep(a: f32, b: f32, u: f32) -> f32 {
    warp::sample_smoothstep(a, b, u)
}

/// The smoothstep density `2(3t² − 2t³)/(b − a)`, `t = (x − a)/(b − a)`, on [a, b]; 0 outside
/// and for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_smoothstep(a: f32, b: f32, x: f32) -> f32 {
    warp::pdf_smoothstep(a, b, x)
}

/// The inverse of `vzorek_sample_smoothstep`, the CDF `2t³ − t⁴`, in [0, 1 − ε].
#[no_mangle]
pub extern "C" fn vzorek_invert_smoothstep(a: f32, b: f32, x: f32) -> f32 {
    warp::invert_smoothstep(a, b, x)
}

/// A wavelength in [360, 830] nm with the density `A/cosh²(B(λ − 538))` (Radziszewski et al.
/// 2009).
#[no_mangle]
pub extern "C" fn vzorek_sample_visible_wavelength(u: f32) -> f32 {
    warp::sample_visible_wavelength(u)
}

/// The density of `vzorek_sample_visible_wavelength` per nm on [360, 830]; 0 outside and for
/// NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_visible_wavelength(lambda: f32) -> f32 {
    warp::pdf_visible_wavelength(lambda)
}

/// The inverse of `vzorek_sample_visible_wavelength`, its CDF, for λ clamped into [360, 830].
#[no_mangle]
pub extern "C" fn vzorek_invert_visible_wavelength(lambda: f32) -> f32 {
    warp::invert_visible_wavelength(lambda)
}

/// A direction scattered by the Henyey–Greenstein phase function of asymmetry g about +z
/// (`cos θ` from `u.x`, `φ = 2π u.y`); g = 0 is the uniform sphere.
#[no_mangle]
pub extern "C" fn vzorek_sample_henyey_greenstein(g: f32, u: vzorek_vec2) -> vzorek_vec3 {
    warp::sample_henyey_greenstein(g, u.into()).into()
}

/// The Henyey–Greenstein density per steradian at `cos θ` (clamped into [−1, 1]): `(1 −
/// g²)/(4π(1 + g² − 2g cos θ)^{3/2})`; 0 for NaN.
#[no_mangle]
pub extern "C" fn vzorek_pdf_henyey_greenstein(g: f32, cos_theta: f32) -> f32 {
    warp::pdf_henyey_greenstein(g, cos_theta)
}

/// The inverse of `vzorek_sample_henyey_greenstein`; `w` is normalised first, a zero or non-
/// finite `w` gives (0, 0).
#[no_mangle]
pub extern "C" fn vzorek_invert_henyey_greenstein(g: f32, w: vzorek_vec3) -> vzorek_vec2 {
    warp::invert_henyey_greenstein(g, w.into()).into()
}

/// A direction from the von Mises–Fisher distribution of concentration κ about +z: `1 − cos θ
/// = −log1p((1 − u.x) expm1(−2κ))/κ` (Jakob 2012), `φ = 2π u.y`.
#[no_mangle]
pub extern "C" fn vzorek_sample_von_mises_fisher(kappa: f32, u: vzorek_vec2) -> vzorek_vec3 {
    warp::sample_von_mises_fisher(kappa, u.into()).into()
}

/// The von Mises–Fisher density per steradian `κ e^{−κ(1 − cos θ)}/(2π·−expm1(−2κ))`, `cos θ
/// = w.z` for a unit `w`.
#[no_mangle]
pub extern "C" fn vzorek_pdf_von_mises_fisher(kappa: f32, w: vzorek_vec3) -> f32 {
    warp::pdf_von_mises_fisher(kappa, w.into())
}

/// The inverse of `vzorek_sample_von_mises_fisher`; `w` is normalised first, a zero or non-
/// finite `w` gives (0, 0).
#[no_mangle]
pub extern "C" fn vzorek_invert_von_mises_fisher(kappa: f32, w: vzorek_vec3) -> vzorek_vec2 {
    warp::invert_von_mises_fisher(kappa, w.into()).into()
}

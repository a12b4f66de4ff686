//! Wavelengths of visible light, in nanometres, on `[360, 830]` with the density of
//! Radziszewski, Boryczko & Alda, "An improved technique for full spectral rendering"
//! (Journal of WSCG 17, 2009), as PBRT-v4's `SampleVisibleWavelengths`:
//!
//! `p(λ) = A / cosh²(B(λ − 538))`, `B = 0.0072 nm⁻¹`,
//!
//! a sech² bump that follows the sum of the CIE colour-matching functions, so spectral
//! estimates of luminance and colour have far less variance than with uniform wavelengths.
//! Its CDF is `(tanh(B(λ − 538)) + T₋) / (T₋ + T₊)` with `T₋ = tanh(178 B)`,
//! `T₊ = tanh(292 B)`, so `λ = 538 − atanh(T₋ − u(T₋ + T₊)) / B`, and `A = B/(T₋ + T₊)`
//! normalizes it exactly on `[360, 830]` (PBRT rounds `A` to `0.0039398042`; the value here
//! is derived from `B` so that `∫p = 1` to `f32` precision).

/// The shortest wavelength sampled, nm.
pub const VISIBLE_WAVELENGTH_MIN: f32 = 360.0;
/// The longest wavelength sampled, nm.
pub const VISIBLE_WAVELENGTH_MAX: f32 = 830.0;

/// `B`, nm⁻¹.
const B: f32 = 0.0072;
/// `1/B`, nm.
const INV_B: f32 = 138.888_89;
/// The centre, nm.
const CENTRE: f32 = 538.0;
/// `T₋ = tanh(B · (538 − 360))`.
const T_LOW: f32 = 0.856_910_65;
/// `T₋ + T₊ = tanh(B · 178) + tanh(B · 292)`.
const T_SUM: f32 = 1.827_502;
/// `A = B / (T₋ + T₊)`, nm⁻¹.
const A: f32 = 0.003_939_804;

/// A wavelength in `[360, 830]` nm with the density `A / cosh²(B(λ − 538))`:
/// `λ = 538 − atanh(T₋ − u(T₋ + T₊)) / B` (Radziszewski et al. 2009; see the
/// [module documentation](self)). `u` is clamped into `[0, ONE_MINUS_EPSILON]`.
///
/// ```
/// use vzorek::warp::{
///     invert_visible_wavelength, pdf_visible_wavelength, sample_visible_wavelength,
/// };
/// assert!((sample_visible_wavelength(0.0) - 360.0).abs() < 1e-3);
/// let lambda = sample_visible_wavelength(0.5);
/// assert!(lambda > 540.0 && lambda < 560.0);
/// assert!((invert_visible_wavelength(lambda) - 0.5).abs() < 1e-6);
/// assert!((pdf_visible_wavelength(538.0) - 0.003_939_8).abs() < 1e-8); // the peak, A
/// ```
#[inline]
pub fn sample_visible_wavelength(u: f32) -> f32 {
    let u = crate::fixed::clamp_unit(u);
    let lambda = CENTRE - INV_B * libm::atanhf(T_LOW - u * T_SUM);
    lambda.clamp(VISIBLE_WAVELENGTH_MIN, VISIBLE_WAVELENGTH_MAX)
}

/// The density of [`sample_visible_wavelength`] per nm, `A / cosh²(B(λ − 538))` on
/// `[360, 830]`; 0 outside it and for NaN.
///
/// ```
/// use vzorek::warp::pdf_visible_wavelength;
/// assert_eq!(pdf_visible_wavelength(300.0), 0.0);
/// assert!(pdf_visible_wavelength(830.0) > 0.0);
/// ```
#[inline]
pub fn pdf_visible_wavelength(lambda: f32) -> f32 {
    if !(VISIBLE_WAVELENGTH_MIN..=VISIBLE_WAVELENGTH_MAX).contains(&lambda) {
        return 0.0;
    }
    let c = libm::coshf(B * (lambda - CENTRE));
    A / (c * c)
}

/// The inverse of [`sample_visible_wavelength`], the CDF
/// `(T₋ + tanh(B(λ − 538))) / (T₋ + T₊)` for `λ` clamped into `[360, 830]` (NaN → 360), in
/// `[0, ONE_MINUS_EPSILON]`.
///
/// ```
/// use vzorek::warp::invert_visible_wavelength;
/// assert!(invert_visible_wavelength(100.0) < 1e-6); // clamped to 360 nm
/// assert!(invert_visible_wavelength(1000.0) > 0.999_999); // clamped to 830 nm
/// ```
#[inline]
pub fn invert_visible_wavelength(lambda: f32) -> f32 {
    let lambda = if lambda > VISIBLE_WAVELENGTH_MIN {
        lambda.min(VISIBLE_WAVELENGTH_MAX)
    } else {
        VISIBLE_WAVELENGTH_MIN
    };
    crate::fixed::clamp_unit((T_LOW + libm::tanhf(B * (lambda - CENTRE))) / T_SUM)
}

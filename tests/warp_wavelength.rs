//! The visible-wavelength sampler as a spectral renderer uses it: a furnace (a constant
//! spectrum integrates to the constant), the CIE 1931 Y integral against a tabulated
//! quadrature, and the variance it saves over uniform wavelengths.
//!
//! ȳ is the multi-lobe piecewise-Gaussian fit of Wyman, Sloan & Shirley, "Simple Analytic
//! Approximations to the CIE XYZ Color Matching Functions" (JCGT 2(2), 2013):
//! `ȳ(λ) = 0.821 g(λ; 568.8, 46.9, 40.5) + 0.286 g(λ; 530.9, 16.3, 31.1)`, with
//! `g(λ; μ, σ₁, σ₂) = exp(−½((λ − μ)/σ)²)`, `σ = σ₁` below `μ` and `σ₂` above. Summed over the
//! 1 nm table 360…830 nm it gives 106.9221; the CIE 1931 2° table gives 106.856895 (the
//! `CIE_Y_integral` of PBRT-v4), so the fit is 0.061 % high, and the tests compare with the
//! fit's own table to 10⁻⁴ and with the CIE figure to the fit's accuracy (0.1 %).

use vzorek::warp::{pdf_visible_wavelength, sample_visible_wavelength};

/// Stratified samples: `u = (i + ½)/N`.
const SAMPLES: usize = 1 << 20;

/// The CIE 1931 2° ȳ summed over the 1 nm table from 360 to 830 nm.
const CIE_1931_Y_INTEGRAL: f64 = 106.856_895;

fn piecewise_gaussian(lambda: f64, mu: f64, sigma_below: f64, sigma_above: f64) -> f64 {
    let sigma = if lambda < mu {
        sigma_below
    } else {
        sigma_above
    };
    let t = (lambda - mu) / sigma;
    (-0.5 * t * t).exp()
}

/// Wyman–Sloan–Shirley's two-lobe fit of ȳ.
fn y_bar(lambda: f64) -> f64 {
    0.821 * piecewise_gaussian(lambda, 568.8, 46.9, 40.5)
        + 0.286 * piecewise_gaussian(lambda, 530.9, 16.3, 31.1)
}

/// `(mean, variance)` of `f(λ)/p(λ)` over the stratified wavelengths.
fn estimate(f: impl Fn(f64) -> f64) -> (f64, f64) {
    let (mut sum, mut sum2) = (0.0, 0.0);
    for i in 0..SAMPLES {
        let u = ((i as f64 + 0.5) / SAMPLES as f64) as f32;
        let lambda = sample_visible_wavelength(u);
        let pdf = pdf_visible_wavelength(lambda) as f64;
        assert!(pdf > 0.0, "λ = {lambda} has pdf 0");
        let value = f(lambda as f64) / pdf;
        sum += value;
        sum2 += value * value;
    }
    let mean = sum / SAMPLES as f64;
    (mean, sum2 / SAMPLES as f64 - mean * mean)
}

#[test]
fn a_constant_spectrum_integrates_to_the_constant() {
    // (1/470 nm) ∫ c dλ over [360, 830] = c, estimated as the mean of c / (470 p(λ)).
    for c in [1.0f64, 0.18, 42.0] {
        let (mean, _) = estimate(|_| c / 470.0);
        assert!(
            (mean / c - 1.0).abs() < 1e-5,
            "furnace with c = {c}: got {mean}"
        );
    }
}

#[test]
fn the_cie_y_integral_matches_the_tabulated_quadrature() {
    let table: f64 = (360..=830).map(|nm| y_bar(nm as f64)).sum();
    assert!((table - 106.9221).abs() < 1e-3, "fit table sum {table}");
    let (mean, _) = estimate(y_bar);
    assert!(
        (mean / table - 1.0).abs() < 1e-4,
        "∫ȳ by sampled wavelengths {mean}, by the 1 nm table {table}"
    );
    assert!(
        (mean / CIE_1931_Y_INTEGRAL - 1.0).abs() < 1e-3,
        "∫ȳ {mean} against the CIE 1931 table's {CIE_1931_Y_INTEGRAL}"
    );
}

#[test]
fn sampled_wavelengths_estimate_y_with_less_variance_than_uniform_ones() {
    let (_, importance) = estimate(y_bar);
    // Uniform wavelengths: ȳ(λ) · 470 nm, over the same stratified u.
    let (mut sum, mut sum2) = (0.0, 0.0);
    for i in 0..SAMPLES {
        let lambda = 360.0 + 470.0 * (i as f64 + 0.5) / SAMPLES as f64;
        let value = y_bar(lambda) * 470.0;
        sum += value;
        sum2 += value * value;
    }
    let mean = sum / SAMPLES as f64;
    let uniform = sum2 / SAMPLES as f64 - mean * mean;
    assert!(
        importance < 0.5 * uniform,
        "variance per sample: sampled {importance}, uniform {uniform}"
    );
}

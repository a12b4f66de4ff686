//! Directional albedo of the Phong lobe by deterministic quadrature, and the part of the
//! lobe that its clipping at the horizon throws away.
//!
//! The glossy term `(n+2)/(2π) cosⁿ α` (α the angle to the mirror direction ω_r, which
//! makes the angle θ_o with the normal) has the directional albedo
//!
//! ```text
//! G(n, θ_o) = (n+2)/(2π) ∫_{cos α > 0} cosⁿ α · max(0, cos θ_i) dω_i.
//! ```
//!
//! In lobe coordinates (t = cos α, φ around ω_r) `cos θ_i = a + b cos φ` with
//! `a = t cos θ_o`, `b = √(1−t²) sin θ_o`, and the φ-integral of its positive part is
//! `2π a` when `t ≥ sin θ_o` (that ring of the lobe lies wholly above the horizon) and
//! `2 (a acos(−a/b) + √(b² − a²))`, with `b² − a² = sin²θ_o − t²`, below it. The first part
//! integrates in closed form to `cos θ_o (1 − sin^{n+2} θ_o)`. The second is mapped by
//! `t = sin θ_o · exp(−y² / (n+1))`, which turns `tⁿ dt` into
//! `sinⁿ⁺¹θ_o /(n+1) · 2y e^{−y²} dy` and removes the square-root endpoint singularity, so
//! an 8-point Gauss–Legendre rule on fixed panels of `y ∈ [0, 6.5]` converges to ~1e-9
//! for every exponent from 0 to 10⁶ (checked against a brute-force 2D rule in the tests).
//!
//! The same map gives the fraction of the *sampling* lobe `(n+1)/(2π) cosⁿ α` that falls
//! under the horizon, `B(n, θ_o) = sinⁿ⁺¹θ_o/(2π) ∫ 2y e^{−y²} · 2 acos(a/b) dy`: the
//! probability that a glossy sample is absorbed.
//!
//! Measured (`cargo test --release --test brdf_albedo -- --nocapture` prints it): the
//! lobe's albedo `G` — the energy kept; `1 − G` is lost relative to normal incidence, to the
//! cosine `cos θ_i` and to the clipped part of the lobe — and the clipped sampling mass `B`.
//!
//! | n | G at θ_o = 0° | 30° | 60° | 80° | 89° | 89.9° | B at 30° | 60° | 80° | 89° | 89.9° |
//! |---|---|---|---|---|---|---|---|---|---|---|---|
//! | 0 | 1 | 0.933 | 0.750 | 0.587 | 0.509 | 0.501 | 0.167 | 0.333 | 0.444 | 0.494 | 0.499 |
//! | 1 | 1 | 0.881 | 0.609 | 0.410 | 0.327 | 0.319 | 0.067 | 0.250 | 0.413 | 0.491 | 0.499 |
//! | 10 | 1 | 0.866 | 0.505 | 0.228 | 0.132 | 0.124 | 6.5e-5 | 0.041 | 0.285 | 0.477 | 0.498 |
//! | 100 | 1 | 0.866 | 0.500 | 0.175 | 0.049 | 0.041 | 2e-32 | 3.8e-8 | 0.040 | 0.431 | 0.493 |
//! | 1000 | 1 | 0.866 | 0.500 | 0.174 | 0.023 | 0.014 | 0 | 0 | 1.6e-8 | 0.290 | 0.478 |
//! | 10⁶ | 1 | 0.866 | 0.500 | 0.174 | 0.018 | 0.002 | 0 | 0 | 0 | 0 | 0.040 |
//!
//! `G ≤ 1` always, with equality only at normal incidence, so `ρ_d + ρ_s ≤ 1` keeps every
//! [`Phong`](super::Phong) energy-conserving. For n = 0 the closed forms are
//! `G = (1 + cos θ_o)/2` and `B = θ_o/π`; as n → ∞, `G → cos θ_o` (a mirror) and `B → 0`
//! except at grazing angles. Without clipping, the signed integral would be exactly
//! `cos θ_o`: clipping removes the negative-cosine part, it does not add energy.

use core::f64::consts::PI;

/// Abscissae of the 8-point Gauss–Legendre rule on [−1, 1] (positive half).
const GAUSS_LEGENDRE_NODES: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
/// Weights of the 8-point Gauss–Legendre rule, matching [`GAUSS_LEGENDRE_NODES`].
const GAUSS_LEGENDRE_WEIGHTS: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];
/// Panel boundaries in y: graded near 0, where the grazing-angle transition sits.
const PANELS: [f64; 14] = [
    0.0, 0.001, 0.004, 0.015, 0.05, 0.15, 0.4, 0.8, 1.3, 2.0, 2.9, 4.0, 5.2, 6.5,
];

/// `∫_0^{6.5} integrand(y) dy` by composite 8-point Gauss–Legendre on [`PANELS`].
fn integrate_over_y(integrand: impl Fn(f64) -> f64) -> f64 {
    let mut total = 0.0;
    for panel in PANELS.windows(2) {
        let half = 0.5 * (panel[1] - panel[0]);
        let mid = 0.5 * (panel[1] + panel[0]);
        for (x, w) in GAUSS_LEGENDRE_NODES.iter().zip(GAUSS_LEGENDRE_WEIGHTS) {
            total += w * half * (integrand(mid - half * x) + integrand(mid + half * x));
        }
    }
    total
}

/// The lobe ring at `t = sin θ_o · e^{−y²/(n+1)}`: returns `(a, φ₀)`, `a = t cos θ_o` and the
/// half-width `φ₀ = acos(−a/b)` of its arc above the horizon, plus `√(b² − a²)`.
struct Ring {
    a: f64,
    half_width: f64,
    sqrt_b2_minus_a2: f64,
}

fn ring(y: f64, exponent: f64, cos_o: f64, sin_o: f64) -> Ring {
    // q = 1 − e^{−2y²/(n+1)} without cancellation; t² = sin²θ_o (1 − q).
    let q = -libm::expm1(-2.0 * y * y / (exponent + 1.0));
    let t = sin_o * libm::sqrt(1.0 - q);
    let one_minus_t2 = cos_o * cos_o + sin_o * sin_o * q;
    // a / b = t cos θ_o / (sin θ_o √(1 − t²)), in [0, 1].
    let ratio = (libm::sqrt(1.0 - q) * cos_o / libm::sqrt(one_minus_t2)).min(1.0);
    Ring {
        a: t * cos_o,
        half_width: libm::acos(-ratio),
        sqrt_b2_minus_a2: sin_o * libm::sqrt(q),
    }
}

/// Sanitised `(n, cos θ_o, sin θ_o, sinⁿ⁺¹ θ_o)`, or `None` when `cos θ_o ≤ 0` (no albedo).
fn lobe_geometry(exponent: f32, cos_theta_o: f32) -> Option<(f64, f64, f64, f64)> {
    let n = if exponent > 0.0 { exponent as f64 } else { 0.0 };
    let cos_o = cos_theta_o as f64;
    if cos_o.is_nan() || cos_o <= 0.0 {
        return None;
    }
    let cos_o = cos_o.min(1.0);
    let sin_o = libm::sqrt((1.0 - cos_o) * (1.0 + cos_o));
    // sinᵏ θ_o = exp(k/2 · ln(1 − cos²θ_o)); 0 when sin θ_o = 0.
    let sin_pow = if sin_o > 0.0 {
        libm::exp(0.5 * (n + 1.0) * libm::log1p(-cos_o * cos_o))
    } else {
        0.0
    };
    Some((n, cos_o, sin_o, sin_pow))
}

/// Directional albedo `G(n, θ_o)` of the normalised Phong lobe `(n+2)/(2π) cosⁿ α`, clipped
/// at the horizon, for a mirror direction at `cos θ_o` from the normal (see the module
/// docs for the quadrature). The albedo of [`Phong`](super::Phong) is `ρ_d + ρ_s G`.
///
/// Total: `cos_theta_o ≤ 0` or NaN gives 0, values above 1 count as 1, a NaN or negative
/// exponent counts as 0 and `+∞` gives the mirror limit `cos θ_o`.
///
/// ```
/// use vzorek::brdf::glossy_albedo;
/// assert!((glossy_albedo(20.0, 1.0) - 1.0).abs() < 1e-6); // normal incidence: exactly 1
/// assert!((glossy_albedo(0.0, 1e-7) - 0.5).abs() < 1e-5); // n = 0 at grazing: a quarter sphere
/// assert!(glossy_albedo(1000.0, 0.5) <= 1.0);
/// ```
pub fn glossy_albedo(exponent: f32, cos_theta_o: f32) -> f32 {
    let Some((n, cos_o, sin_o, sin_pow)) = lobe_geometry(exponent, cos_theta_o) else {
        return 0.0;
    };
    // Rings wholly above the horizon, in closed form: cos θ_o (1 − sinⁿ⁺² θ_o).
    let above = cos_o * (1.0 - sin_pow * sin_o);
    if sin_pow == 0.0 {
        return above as f32;
    }
    let partial = integrate_over_y(|y| {
        let r = ring(y, n, cos_o, sin_o);
        let arc_integral = 2.0 * (r.a * r.half_width + r.sqrt_b2_minus_a2);
        2.0 * y * libm::exp(-y * y) * arc_integral
    });
    // (n+2)/(2π(n+1)), written so that n = ∞ gives 1/(2π).
    let normalisation = (1.0 + 1.0 / (n + 1.0)) / (2.0 * PI);
    (above + normalisation * sin_pow * partial) as f32
}

/// Probability `B(n, θ_o)` that a direction drawn from the Phong sampling lobe
/// `(n+1)/(2π) cosⁿ α` around a mirror direction at `cos θ_o` from the normal falls under
/// the horizon: the glossy samples [`Phong::sample`](super::Phong::sample) drops as
/// absorbed. Same conventions as [`glossy_albedo`].
///
/// ```
/// use vzorek::brdf::glossy_fraction_below_horizon;
/// assert_eq!(glossy_fraction_below_horizon(10.0, 1.0), 0.0);
/// assert!((glossy_fraction_below_horizon(0.0, 1e-7) - 0.5).abs() < 1e-5); // half the lobe
/// ```
pub fn glossy_fraction_below_horizon(exponent: f32, cos_theta_o: f32) -> f32 {
    let Some((n, cos_o, sin_o, sin_pow)) = lobe_geometry(exponent, cos_theta_o) else {
        return 0.0;
    };
    if sin_pow == 0.0 {
        return 0.0;
    }
    let integral = integrate_over_y(|y| {
        let r = ring(y, n, cos_o, sin_o);
        // The arc below the horizon is 2π − 2φ₀.
        2.0 * y * libm::exp(-y * y) * (2.0 * PI - 2.0 * r.half_width)
    });
    (sin_pow * integral / (2.0 * PI)) as f32
}

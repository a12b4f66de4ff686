//! The two-sided normal quantile the unbiasedness tests compare their z-scores with
//! (`brdf_unbiased`, `brdf_pdf_is_density`, `reservoir_unbiased`).

/// The two-sided normal quantile `z` with `P(|Z| > z) = alpha`, by bisection on `erfc`
/// (`P(|Z| > z) = erfc(z / √2)`), 200 halvings of [0, 40].
pub fn two_sided_z(alpha: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, 40.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if libm::erfc(mid / std::f64::consts::SQRT_2) > alpha {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

//! Shared helpers of the distribution tests: seeded weights and a χ² wrapper.
#![allow(dead_code)]

use vzorek::chi2::pearson_test;
use vzorek::rng::Pcg32;

/// Cells expecting fewer samples than this are pooled (the usual rule of five).
pub const MIN_EXPECTED: f64 = 5.0;

/// The p-value of Pearson's χ² test of `observed` against `expected` counts.
pub fn chi2_p_value(observed: &[f64], expected: &[f64]) -> f64 {
    let mut scratch = vec![0usize; observed.len()];
    pearson_test(observed, expected, MIN_EXPECTED, &mut scratch)
        .expect("at least two pooled cells")
        .p_value
}

/// A standard normal variate by Box–Muller from two PCG32 draws.
pub fn normal(rng: &mut Pcg32) -> f64 {
    let u1 = 1.0 - rng.next_f64(); // (0, 1]
    let u2 = rng.next_f64();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// Log-normal weights spread over six decades: `10^(N(0, 1))` clipped to `[10⁻³, 10³]`,
/// like the texels of an HDR environment map.
pub fn log_normal_weights(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = Pcg32::new(seed, 11);
    (0..n)
        .map(|_| 10f64.powf(normal(&mut rng).clamp(-3.0, 3.0)) as f32)
        .collect()
}

/// Heavy-tailed weights: Pareto with shape 1/2, `w = u^-2` (infinite mean), with a zero every
/// seventh bin.
pub fn heavy_tailed_weights(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = Pcg32::new(seed, 5);
    (0..n)
        .map(|i| {
            let u = 1.0 - rng.next_f64();
            if i % 7 == 3 {
                0.0
            } else {
                (u.powi(-2)).min(1e30) as f32
            }
        })
        .collect()
}

//! The standard normal quantile behind `sample_normal` (Wichura's PPND7 in `f32`), over every
//! `u` of the `2⁻²⁴` grid: finite, monotone, symmetric, and within a stated distance of the
//! exact quantile, measured as `|Φ(z) − u|` relative to the tail mass `min(u, 1 − u)`.

use vzorek::warp::{invert_normal, pdf_normal, sample_normal};

/// `Φ(z)` in `f64`.
fn phi(z: f64) -> f64 {
    0.5 * libm::erfc(-z / core::f64::consts::SQRT_2)
}

/// The largest `|Φ(z(u)) − u| / min(u, 1 − u)` allowed: 5.1 · 10⁻⁶ (measured 5.0 · 10⁻⁶, in
/// the far tail, where one ulp of `z ≈ 5` moves `Φ` by `2.4 · 10⁻⁶` of the tail mass; the fit
/// itself is good to 1.2 · 10⁻⁷ in `z`).
const RELATIVE_CDF_ERROR_MAX: f64 = 5.1e-6;

#[test]
fn quantile_is_finite_monotone_symmetric_and_accurate_on_the_whole_grid() {
    let mut previous = f32::NEG_INFINITY;
    let mut worst = (0.0f64, 0.0f32);
    for k in 0..1u32 << 24 {
        let u = k as f32 * (1.0 / 16_777_216.0);
        let z = sample_normal(0.0, 1.0, u);
        assert!(z.is_finite() && z.abs() <= 5.4, "z({u:e}) = {z}");
        assert!(
            z >= previous,
            "not monotone at u = {u:e}: {previous} then {z}"
        );
        previous = z;
        assert!(pdf_normal(0.0, 1.0, z) > 0.0, "pdf 0 at u = {u:e}");
        if k > 0 {
            // 1 − u is exact on the grid, and the quantile is odd about ½.
            let mirrored = sample_normal(0.0, 1.0, 1.0 - u);
            // (as numbers: z(½) = +0 on both sides)
            assert_eq!(mirrored, -z, "z(1 − u) ≠ −z(u) at u = {u:e}");
            let u64 = u as f64;
            let error = (phi(z as f64) - u64).abs() / u64.min(1.0 - u64);
            if error > worst.0 {
                worst = (error, u);
            }
        }
    }
    assert!(
        worst.0 <= RELATIVE_CDF_ERROR_MAX,
        "|Φ(z) − u| / min(u, 1 − u) = {:e} at u = {:e}",
        worst.0,
        worst.1
    );
}

#[test]
fn the_ends_and_special_values_give_finite_samples_with_a_positive_pdf() {
    for u in [
        0.0,
        -0.0,
        f32::from_bits(1),
        5.960_464_5e-8, // 2⁻²⁴
        0.075,
        0.925,
        vzorek::ONE_MINUS_EPSILON,
        1.0,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
    ] {
        let z = sample_normal(0.0, 1.0, u);
        assert!(z.is_finite() && z.abs() <= 5.4, "z({u:e}) = {z}");
        assert!(pdf_normal(0.0, 1.0, z) > 0.0);
        let back = invert_normal(0.0, 1.0, z);
        assert!((0.0..1.0).contains(&back));
    }
    // The two ends are mirror images.
    assert_eq!(
        sample_normal(0.0, 1.0, 0.0),
        -sample_normal(0.0, 1.0, vzorek::ONE_MINUS_EPSILON)
    );
}

#[test]
fn invert_recovers_u_to_the_quantile_accuracy() {
    // invert(sample(u)) = Φ(z(u)) through erfcf: within the quantile's error (≤ 5.1 · 10⁻⁶ of
    // the tail mass) plus erfcf's and the rounding to f32 (a few ulp). Measured 4.7 · 10⁻⁶.
    let mut worst = 0.0f64;
    for k in (1..1u32 << 24).step_by(97) {
        let u = k as f32 * (1.0 / 16_777_216.0);
        let back = invert_normal(0.0, 1.0, sample_normal(0.0, 1.0, u)) as f64;
        let u64 = u as f64;
        worst = worst.max((back - u64).abs() / u64.min(1.0 - u64));
    }
    assert!(worst < 1.0e-5, "invert(sample(u)): relative {worst:e}");
}

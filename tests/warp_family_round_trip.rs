//! Round trips `invert(sample(u)) ≈ u` of the analytic warp family, within 1e-5 (max norm),
//! over 10⁶ points per warp and parameter from a fixed-seed `Pcg32`, with `u` in
//! `[10⁻⁴, 1 − 10⁻⁴]` (away from the `2⁻²⁴` floor that keeps pdfs positive, and for the
//! directions from the poles, where the azimuth is lost, and the azimuth seam). The
//! parameters are chosen so that the `f32` spacing of `x` times the density of `u` per unit
//! `x` stays below the tolerance: `x` is an `f32`, so `normal(10, 0.01)` (spacing 10⁻⁶,
//! density ~40) cannot come back to 1e-5 in any implementation.

use glam::{Vec2, Vec3};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

const POINTS: usize = 1_000_000;
const TOLERANCE: f32 = 1e-5;
const SEAM: f32 = 1e-4;

fn inner(u: f32) -> f32 {
    SEAM + (1.0 - 2.0 * SEAM) * u
}

/// `invert(sample(u)) ≈ u` for `POINTS` uniform `u`; returns the worst error.
fn check_1d(
    name: &str,
    seed: u64,
    sample: impl Fn(f32) -> f32,
    invert: impl Fn(f32) -> f32,
) -> f32 {
    let mut rng = Pcg32::new(seed, 3);
    let mut worst = 0.0f32;
    for _ in 0..POINTS {
        let u = inner(rng.next_f32());
        let x = sample(u);
        let back = invert(x);
        let error = (back - u).abs();
        assert!(
            error <= TOLERANCE,
            "{name}: u = {u} → x = {x} → {back} (error {error})"
        );
        worst = worst.max(error);
    }
    if std::env::var_os("ROUND_TRIP_VERBOSE").is_some() {
        eprintln!("{name}: worst |invert(sample(u)) − u| = {worst:e}");
    }
    worst
}

/// The same for a 2D warp, `u ∈ [SEAM, 1 − SEAM]²`.
fn check_2d<T>(name: &str, seed: u64, sample: impl Fn(Vec2) -> T, invert: impl Fn(T) -> Vec2) {
    let mut rng = Pcg32::new(seed, 4);
    let mut worst = 0.0f32;
    for _ in 0..POINTS {
        let u = Vec2::new(inner(rng.next_f32()), inner(rng.next_f32()));
        let back = invert(sample(u));
        let error = (back - u).abs().max_element();
        assert!(
            error <= TOLERANCE,
            "{name}: u = {u} came back as {back} (error {error})"
        );
        worst = worst.max(error);
    }
    if std::env::var_os("ROUND_TRIP_VERBOSE").is_some() {
        eprintln!("{name}: worst |invert(sample(u)) − u| = {worst:e}");
    }
}

#[test]
fn linear_bilinear_and_tent_invert_their_samples() {
    for (k, &(a, b)) in [
        (1.0f32, 3.0f32),
        (3.0, 1.0),
        (0.0, 1.0),
        (1.0, 0.0),
        (5.0, 5.0),
    ]
    .iter()
    .enumerate()
    {
        check_1d(
            &format!("linear({a}, {b})"),
            k as u64,
            |u| sample_linear(a, b, u),
            |x| invert_linear(a, b, x),
        );
    }
    for (k, w) in [
        [1.0f32, 2.0, 3.0, 4.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
    .iter()
    .enumerate()
    {
        check_2d(
            &format!("bilinear {w:?}"),
            10 + k as u64,
            |u| sample_bilinear(*w, u),
            |p| invert_bilinear(*w, p),
        );
    }
    for (k, &r) in [1.0f32, 1.0e-3, 1.0e6].iter().enumerate() {
        check_1d(
            &format!("tent {r}"),
            20 + k as u64,
            |u| sample_tent(r, u),
            |x| invert_tent(r, x),
        );
    }
}

#[test]
fn exponentials_invert_their_samples() {
    for (k, &rate) in [1.0f32, 1.0e-20, 1.0e20].iter().enumerate() {
        check_1d(
            &format!("exponential {rate}"),
            30 + k as u64,
            |u| sample_exponential(rate, u),
            |x| invert_exponential(rate, x),
        );
    }
    for (k, &(rate, x_max)) in [(1.0f32, 2.0f32), (1.0e-20, 3.0), (50.0, 1.0), (1.0, 1.0e-6)]
        .iter()
        .enumerate()
    {
        check_1d(
            &format!("trimmed exponential {rate} {x_max}"),
            35 + k as u64,
            |u| sample_trimmed_exponential(rate, x_max, u),
            |x| invert_trimmed_exponential(rate, x_max, x),
        );
    }
}

#[test]
fn normal_inverts_its_samples() {
    for (k, &(mean, sigma)) in [(0.0f32, 1.0f32), (0.5, 0.01), (-3.0, 1.0e6)]
        .iter()
        .enumerate()
    {
        check_1d(
            &format!("normal({mean}, {sigma})"),
            40 + k as u64,
            |u| sample_normal(mean, sigma, u),
            |x| invert_normal(mean, sigma, x),
        );
    }
}

#[test]
fn logistics_invert_their_samples() {
    for (k, &s) in [1.0f32, 1.0e-10, 1.0e10].iter().enumerate() {
        check_1d(
            &format!("logistic {s}"),
            50 + k as u64,
            |u| sample_logistic(s, u),
            |x| invert_logistic(s, x),
        );
    }
    let cases: [(f32, f32, f32); 6] = [
        (0.5, -1.0, 2.0),
        (0.5, 1.0, 3.0),
        (1.0, -0.3, 0.2),
        (1.0, 100.0, 103.0),
        (1.0, -45.0, -44.0),
        (1.0, f32::NEG_INFINITY, f32::INFINITY),
    ];
    for (k, &(s, a, b)) in cases.iter().enumerate() {
        check_1d(
            &format!("trimmed logistic {s} [{a}, {b}]"),
            55 + k as u64,
            |u| sample_trimmed_logistic(s, a, b, u),
            |x| invert_trimmed_logistic(s, a, b, x),
        );
    }
}

#[test]
fn smoothstep_and_wavelengths_invert_their_samples() {
    for (k, &(a, b)) in [(0.0f32, 1.0f32), (-3.0, 5.0), (100.0, 110.0)]
        .iter()
        .enumerate()
    {
        check_1d(
            &format!("smoothstep [{a}, {b}]"),
            70 + k as u64,
            |u| sample_smoothstep(a, b, u),
            |x| invert_smoothstep(a, b, x),
        );
    }
    check_1d(
        "visible wavelengths",
        75,
        sample_visible_wavelength,
        invert_visible_wavelength,
    );
}

#[test]
fn smoothstep_newton_reaches_f32_precision_at_every_f32_step_of_u() {
    // Every u = k·2⁻²⁴ (the f32 view of every 0.32 fraction's top 24 bits): the CDF at the
    // returned t matches u to within a few ulps of u, so four Newton steps suffice everywhere.
    let mut worst = 0.0f64;
    for k in 1u32..(1 << 24) {
        let u = k as f32 / 16_777_216.0;
        let t = sample_smoothstep(0.0, 1.0, u) as f64;
        let cdf = 2.0 * t * t * t - t * t * t * t;
        let error = (cdf - u as f64).abs() / (u as f64).max(1e-3);
        worst = worst.max(error);
    }
    assert!(worst < 1e-6, "worst relative CDF error {worst:e}");
}

#[test]
fn phase_and_lobe_directions_invert_their_samples() {
    for (k, &g) in [0.0f32, 0.5, -0.7, 0.99, -0.999, 1.0e-5].iter().enumerate() {
        check_2d(
            &format!("Henyey–Greenstein {g}"),
            80 + k as u64,
            |u| sample_henyey_greenstein(g, u),
            |w: Vec3| invert_henyey_greenstein(g, w),
        );
    }
    for (k, &kappa) in [0.0f32, 1.0e-12, 1.0, 30.0, 1.0e4, 1.0e8]
        .iter()
        .enumerate()
    {
        check_2d(
            &format!("von Mises–Fisher {kappa}"),
            90 + k as u64,
            |u| sample_von_mises_fisher(kappa, u),
            |w: Vec3| invert_von_mises_fisher(kappa, w),
        );
    }
}

//! Convergence of the samplers: RMSE over scrambles against N, and star discrepancy.
//!
//! Deterministic (fixed seeds); run in `--release` (the README's test command does).

use std::sync::OnceLock;

use glam::{UVec2, Vec2};
use vzorek::discrepancy::star_discrepancy_2d;
use vzorek::sampler::{
    Halton, Hammersley, Independent, LatinHypercube, Sampler, Sobol, Stratified,
};

/// The smooth test integrand `f(x, y) = x · e^{xy}` on [0, 1)², with `∫∫ f = e − 2`.
fn smooth(p: Vec2) -> f64 {
    let (x, y) = (p.x as f64, p.y as f64);
    x * (x * y).exp()
}
const SMOOTH_INTEGRAL: f64 = core::f64::consts::E - 2.0;

/// RMSE over `scrambles` seeds of the N-sample estimate of `∫ smooth` from the first 2D value
/// of samples `0..n` of one pixel.
fn rmse<S: Sampler>(make: impl Fn(u32, u64) -> S, n: u32, scrambles: u64) -> f64 {
    let pixel = UVec2::new(5, 7);
    let mean_square: f64 = (0..scrambles)
        .map(|seed| {
            let mut sampler = make(n, seed);
            let sum: f64 = (0..n)
                .map(|i| {
                    sampler.start_pixel_sample(pixel, i);
                    smooth(sampler.next_2d())
                })
                .sum();
            (sum / n as f64 - SMOOTH_INTEGRAL).powi(2)
        })
        .sum::<f64>()
        / scrambles as f64;
    mean_square.sqrt()
}

/// Least-squares slope of log RMSE against log N.
fn log_log_slope(points: &[(u32, f64)]) -> f64 {
    let xs: Vec<f64> = points.iter().map(|&(n, _)| (n as f64).ln()).collect();
    let ys: Vec<f64> = points.iter().map(|&(_, e)| e.ln()).collect();
    let (mx, my) = (
        xs.iter().sum::<f64>() / xs.len() as f64,
        ys.iter().sum::<f64>() / ys.len() as f64,
    );
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// RMSE at N = 2⁶, 2⁸, …, 2¹⁶ (32 scrambles each) and the fitted slope.
fn convergence<S: Sampler>(make: impl Fn(u32, u64) -> S) -> (Vec<(u32, f64)>, f64) {
    let points: Vec<(u32, f64)> = (3..=8)
        .map(|k| 1u32 << (2 * k))
        .map(|n| (n, rmse(&make, n, 32)))
        .collect();
    let slope = log_log_slope(&points);
    (points, slope)
}

type Curve = (Vec<(u32, f64)>, f64);

/// Each sampler's curve, computed once and shared by the tests that compare them.
macro_rules! cached_curve {
    ($fn_name:ident, $sampler:ident) => {
        fn $fn_name() -> &'static Curve {
            static CURVE: OnceLock<Curve> = OnceLock::new();
            CURVE.get_or_init(|| convergence(|n, seed| $sampler::new(n, seed).unwrap()))
        }
    };
}
cached_curve!(independent, Independent);
cached_curve!(stratified, Stratified);
cached_curve!(latin_hypercube, LatinHypercube);
cached_curve!(halton, Halton);
cached_curve!(hammersley, Hammersley);
cached_curve!(sobol, Sobol);

#[test]
fn independent_rmse_falls_as_n_to_the_minus_one_half() {
    // Expected slope −0.5; with 32 scrambles the RMSE at each N has ~12 % relative noise,
    // which over six points spanning a factor of 1 024 moves the fitted slope by < 0.05.
    let (points, slope) = independent();
    assert!((-0.6..=-0.4).contains(slope), "slope {slope}: {points:?}");
}

#[test]
fn qmc_and_stratified_rmse_falls_at_least_as_n_to_the_minus_0_9() {
    let (mc, _) = independent();
    for (name, (points, slope)) in [
        ("Halton", halton()),
        ("Hammersley", hammersley()),
        ("Stratified", stratified()),
        ("Sobol", sobol()),
    ] {
        assert!(*slope <= -0.9, "{name}: slope {slope}: {points:?}");
        for ((n, e), (_, e_mc)) in points.iter().zip(mc) {
            assert!(e < e_mc, "{name} at N = {n}: {e} ≥ Independent's {e_mc}");
        }
    }
}

#[test]
fn latin_hypercube_rmse_is_below_independent_at_every_n() {
    // N-rooks only removes the additive part of the error, so its slope stays near −0.5;
    // but its constant is smaller than independent sampling's.
    let ((mc, _), (points, _)) = (independent(), latin_hypercube());
    for ((n, e), (_, e_mc)) in points.iter().zip(mc) {
        assert!(e < e_mc, "N = {n}: {e} ≥ {e_mc}");
    }
}

#[test]
fn fully_scrambled_nets_beat_scrambled_halton_on_a_smooth_integrand() {
    // The measurement behind shipping a Sobol sampler: Owen-scrambled (0, m, 2)-nets
    // (Sobol, padded Hammersley at N = 2^m) fall as ~N^-1.5 on smooth integrands, scrambled
    // Halton's pixel subsequence as ~N^-1.
    let (halton_points, halton_slope) = halton();
    for (name, (points, slope)) in [("Sobol", sobol()), ("Hammersley", hammersley())] {
        assert!(
            *slope < halton_slope - 0.2,
            "{name}: slope {slope} vs Halton {halton_slope}"
        );
        let (last, halton_last) = (points.last().unwrap().1, halton_points.last().unwrap().1);
        assert!(
            last < 0.2 * halton_last,
            "{name} at 2^16: {last} vs Halton {halton_last}"
        );
    }
}

/// The first 2D value of samples `0..n` of one pixel.
fn first_points<S: Sampler>(mut sampler: S, n: u32) -> Vec<Vec2> {
    (0..n)
        .map(|i| {
            sampler.start_pixel_sample(UVec2::new(3, 3), i);
            sampler.next_2d()
        })
        .collect()
}

#[test]
fn qmc_samplers_have_lower_star_discrepancy_than_independent_at_every_n() {
    // Exact 2D star discrepancy, one fixed seed per sampler.
    for n in [16u32, 64, 256, 1024, 4096] {
        let mc = star_discrepancy_2d(&first_points(Independent::new(n, 1).unwrap(), n));
        for (name, d) in [
            (
                "Halton",
                star_discrepancy_2d(&first_points(Halton::new(n, 1).unwrap(), n)),
            ),
            (
                "Hammersley",
                star_discrepancy_2d(&first_points(Hammersley::new(n, 1).unwrap(), n)),
            ),
            (
                "Sobol",
                star_discrepancy_2d(&first_points(Sobol::new(n, 1).unwrap(), n)),
            ),
        ] {
            assert!(d < mc, "{name} at N = {n}: D* = {d} ≥ Independent's {mc}");
        }
    }
}

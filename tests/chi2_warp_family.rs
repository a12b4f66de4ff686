//! χ² goodness of fit of the analytic warp family (linear, bilinear, tent, exponential,
//! normal, logistic, smoothstep, Henyey–Greenstein, von Mises–Fisher, visible wavelengths)
//! against its own pdfs, and of a deliberately wrong pdf per family, which must be rejected
//! (kept as fixtures, so that the harness's power for each family stays proven).
//!
//! Protocol (Mitsuba 3's, as `tests/chi2_warps.rs`): 10⁶ samples from `Pcg32` with a fixed
//! seed per run, 101 bins on intervals (101 × 101 on the unit square, 51 × 101 on the
//! sphere), cells expecting < 5 samples pooled, overall significance α = 0.01
//! Šidák-corrected over the `PASSING_TESTS` runs of this file that are expected to pass.
//! Densities with unbounded support are histogrammed over an interval that holds every
//! sample they can return (`u ∈ [2⁻²⁴, 1 − 2⁻²⁴]` bounds them).
#![cfg(feature = "alloc")]

use glam::{Vec2, Vec3};
use vzorek::chi2::{
    Chi2Failure, Chi2Report, Chi2Test, Domain, Interval, SphericalZone, UnitSquare,
};
use vzorek::warp::*;

/// How many χ² runs in this file are expected to pass (the Šidák test count).
const PASSING_TESTS: usize = 45;

fn protocol(seed: u64) -> Chi2Test {
    Chi2Test {
        seed,
        tests: PASSING_TESTS,
        ..Chi2Test::default()
    }
}

fn interval(min: f32, max: f32) -> Interval {
    Interval::new(min, max, 101).unwrap()
}

fn check(report: &Chi2Report, what: &str) {
    if std::env::var_os("CHI2_VERBOSE").is_some() {
        eprintln!(
            "{what}: {:?}, ∫pdf = {}",
            report.outcome, report.pdf_integral
        );
    }
    assert!(
        report.passed(),
        "{what}: {}",
        report.verdict.as_ref().unwrap_err()
    );
    assert!(
        (report.pdf_integral - 1.0).abs() <= 1e-3,
        "{what}: ∫pdf = {}",
        report.pdf_integral
    );
}

fn assert_rejected(report: &Chi2Report, what: &str) {
    if std::env::var_os("CHI2_VERBOSE").is_some() {
        eprintln!(
            "{what} (wrong): {:?}, ∫pdf = {}",
            report.outcome, report.pdf_integral
        );
    }
    assert!(
        matches!(report.verdict, Err(Chi2Failure::Rejected { .. })),
        "{what}: the wrong pdf was not rejected by χ²: {:?}",
        report.verdict
    );
}

/// A 1D run: `sample(u)` from one uniform `f32` per sample.
fn run_1d(
    seed: u64,
    domain: &Interval,
    sample: impl Fn(f32) -> f32,
    pdf: impl Fn(f32) -> f32,
) -> Chi2Report {
    protocol(seed).run(domain, |rng| sample(rng.next_f32()), pdf)
}

/// A 2D run: `sample(u)` from two uniform `f32`s per sample.
fn run_2d<D: Domain>(
    seed: u64,
    domain: &D,
    sample: impl Fn(Vec2) -> D::Point,
    pdf: impl Fn(D::Point) -> f32,
) -> Chi2Report {
    protocol(seed).run(
        domain,
        |rng| sample(Vec2::new(rng.next_f32(), rng.next_f32())),
        pdf,
    )
}

#[test]
fn linear_follows_its_pdf_for_ramps_both_ways_and_a_zero_end() {
    let unit = interval(0.0, 1.0);
    for (k, &(a, b)) in [(1.0f32, 3.0f32), (3.0, 1.0), (0.0, 1.0), (2.0, 2.0)]
        .iter()
        .enumerate()
    {
        let report = run_1d(
            100 + k as u64,
            &unit,
            |u| sample_linear(a, b, u),
            |x| pdf_linear(a, b, x),
        );
        check(&report, &format!("linear({a}, {b})"));
    }
}

#[test]
fn linear_with_its_weights_swapped_is_rejected() {
    let report = run_1d(
        110,
        &interval(0.0, 1.0),
        |u| sample_linear(1.0, 3.0, u),
        |x| pdf_linear(3.0, 1.0, x),
    );
    assert_rejected(&report, "linear(1, 3) against linear(3, 1)");
}

#[test]
fn bilinear_follows_its_pdf() {
    let square = UnitSquare::new(101, 101).unwrap();
    for (k, w) in [
        [1.0f32, 2.0, 3.0, 4.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 5.0, 5.0, 0.0],
    ]
    .iter()
    .enumerate()
    {
        let report = run_2d(
            120 + k as u64,
            &square,
            |u| sample_bilinear(*w, u),
            |p| pdf_bilinear(*w, p),
        );
        check(&report, &format!("bilinear {w:?}"));
    }
}

#[test]
fn bilinear_with_its_corner_weights_transposed_is_rejected() {
    // [w00, w10, w01, w11] read as [w00, w01, w10, w11]: x and y exchanged.
    let report = run_2d(
        130,
        &UnitSquare::new(101, 101).unwrap(),
        |u| sample_bilinear([1.0, 2.0, 3.0, 4.0], u),
        |p| pdf_bilinear([1.0, 3.0, 2.0, 4.0], p),
    );
    assert_rejected(&report, "bilinear transposed");
}

#[test]
fn tent_follows_its_pdf() {
    for (k, &r) in [1.0f32, 0.25, 40.0].iter().enumerate() {
        let report = run_1d(
            140 + k as u64,
            &interval(-r, r),
            |u| sample_tent(r, u),
            |x| pdf_tent(r, x),
        );
        check(&report, &format!("tent r = {r}"));
    }
}

#[test]
fn tent_against_the_tent_of_a_five_percent_wider_radius_is_rejected() {
    let report = run_1d(
        150,
        &interval(-1.05, 1.05),
        |u| sample_tent(1.0, u),
        |x| pdf_tent(1.05, x),
    );
    assert_rejected(&report, "tent r = 1 against r = 1.05");
}

#[test]
fn exponential_and_trimmed_exponential_follow_their_pdfs() {
    for (k, &rate) in [1.0f32, 0.01, 250.0].iter().enumerate() {
        let report = run_1d(
            160 + k as u64,
            &interval(0.0, 17.0 / rate),
            |u| sample_exponential(rate, u),
            |x| pdf_exponential(rate, x),
        );
        check(&report, &format!("exponential rate {rate}"));
    }
    for (k, &(rate, x_max)) in [(1.0f32, 2.0f32), (3.0, 0.01), (0.5, 30.0), (-1.0, 1.0)]
        .iter()
        .enumerate()
    {
        let report = run_1d(
            165 + k as u64,
            &interval(0.0, x_max),
            |u| sample_trimmed_exponential(rate, x_max, u),
            |x| pdf_trimmed_exponential(rate, x_max, x),
        );
        check(
            &report,
            &format!("trimmed exponential rate {rate} x_max {x_max}"),
        );
    }
}

#[test]
fn exponential_against_a_five_percent_higher_rate_is_rejected() {
    let report = run_1d(
        170,
        &interval(0.0, 17.0),
        |u| sample_exponential(1.0, u),
        |x| pdf_exponential(1.05, x),
    );
    assert_rejected(&report, "exponential 1 against 1.05");
    let report = run_1d(
        171,
        &interval(0.0, 2.0),
        |u| sample_trimmed_exponential(1.0, 2.0, u),
        |x| pdf_trimmed_exponential(1.05, 2.0, x),
    );
    assert_rejected(&report, "trimmed exponential 1 against 1.05");
}

#[test]
fn normal_follows_its_pdf() {
    for (k, &(mean, sigma)) in [(0.0f32, 1.0f32), (3.0, 0.2), (-100.0, 15.0)]
        .iter()
        .enumerate()
    {
        let report = run_1d(
            180 + k as u64,
            &interval(mean - 5.4 * sigma, mean + 5.4 * sigma),
            |u| sample_normal(mean, sigma, u),
            |x| pdf_normal(mean, sigma, x),
        );
        check(&report, &format!("normal({mean}, {sigma})"));
    }
}

#[test]
fn normal_against_a_three_percent_wider_sigma_is_rejected() {
    let report = run_1d(
        190,
        &interval(-5.6, 5.6),
        |u| sample_normal(0.0, 1.0, u),
        |x| pdf_normal(0.0, 1.03, x),
    );
    assert_rejected(&report, "normal σ = 1 against σ = 1.03");
}

#[test]
fn logistic_and_trimmed_logistic_follow_their_pdfs() {
    for (k, &s) in [1.0f32, 0.05].iter().enumerate() {
        let report = run_1d(
            200 + k as u64,
            &interval(-17.0 * s, 17.0 * s),
            |u| sample_logistic(s, u),
            |x| pdf_logistic(s, x),
        );
        check(&report, &format!("logistic s = {s}"));
    }
    // Wide, mirrored, narrow, and far-tail (beyond 40 scales) intervals.
    let cases: [(f32, f32, f32); 6] = [
        (0.5, -1.0, 2.0),
        (0.5, 1.0, 3.0),
        (1.0, -0.3, 0.2),
        (1.0, 2.0, 2.5),
        (1.0, 100.0, 103.0),
        (1.0, -250.0, -249.5),
    ];
    for (k, &(s, a, b)) in cases.iter().enumerate() {
        let report = run_1d(
            205 + k as u64,
            &interval(a, b),
            |u| sample_trimmed_logistic(s, a, b, u),
            |x| pdf_trimmed_logistic(s, a, b, x),
        );
        check(&report, &format!("trimmed logistic s = {s} on [{a}, {b}]"));
    }
}

#[test]
fn logistic_against_the_normal_of_equal_variance_is_rejected() {
    // σ = sπ/√3 gives the logistic's variance: the usual stand-in, but not the same shape.
    let sigma = core::f32::consts::PI / 3.0f32.sqrt();
    let report = run_1d(
        215,
        &interval(-17.0, 17.0),
        |u| sample_logistic(1.0, u),
        |x| pdf_normal(0.0, sigma, x),
    );
    assert_rejected(&report, "logistic against the normal");
    let report = run_1d(
        216,
        &interval(-1.0, 2.0),
        |u| sample_trimmed_logistic(0.5, -1.0, 2.0, u),
        |x| pdf_trimmed_logistic(0.55, -1.0, 2.0, x),
    );
    assert_rejected(&report, "trimmed logistic s = 0.5 against 0.55");
}

#[test]
fn smoothstep_follows_its_pdf() {
    for (k, &(a, b)) in [(0.0f32, 1.0f32), (-3.0, 5.0), (5.0, -3.0)]
        .iter()
        .enumerate()
    {
        let (lo, hi) = (a.min(b), a.max(b));
        let report = run_1d(
            220 + k as u64,
            &interval(lo, hi),
            |u| sample_smoothstep(a, b, u),
            |x| pdf_smoothstep(a, b, x),
        );
        check(&report, &format!("smoothstep [{a}, {b}]"));
    }
}

#[test]
fn smoothstep_against_the_linear_ramp_is_rejected() {
    let report = run_1d(
        230,
        &interval(0.0, 1.0),
        |u| sample_smoothstep(0.0, 1.0, u),
        |x| pdf_linear(0.0, 1.0, x),
    );
    assert_rejected(&report, "smoothstep against 2x");
}

#[test]
fn henyey_greenstein_follows_its_pdf_for_g_from_minus_to_plus_0_9() {
    // HG has no cap that holds its mass (its tails are heavy), so every run is over the
    // whole sphere, whose cells are uniform in z; the peak of width ~(1 − |g|)² in z is
    // integrated with 8 × 8 sub-cells per cell. Sharper lobes (|g| → 1) are covered by the
    // pdf integral and the round trips.
    let cases: [f32; 6] = [0.0, 0.3, -0.5, 0.9, -0.9, 0.0005];
    for (k, &g) in cases.iter().enumerate() {
        let test = Chi2Test {
            subdivisions: 8,
            ..protocol(240 + k as u64)
        };
        let report = test.run(
            &SphericalZone::sphere(),
            |rng| sample_henyey_greenstein(g, Vec2::new(rng.next_f32(), rng.next_f32())),
            |w: Vec3| pdf_henyey_greenstein(g, w.z),
        );
        check(&report, &format!("Henyey–Greenstein g = {g}"));
    }
}

#[test]
fn henyey_greenstein_against_a_five_percent_larger_g_is_rejected() {
    let report = run_2d(
        250,
        &SphericalZone::sphere(),
        |u| sample_henyey_greenstein(0.5, u),
        |w: Vec3| pdf_henyey_greenstein(0.525, w.z),
    );
    assert_rejected(&report, "Henyey–Greenstein g = 0.5 against 0.525");
}

#[test]
fn von_mises_fisher_follows_its_pdf_from_kappa_0_to_ten_thousand() {
    // Sharp lobes over caps holding all but e⁻⁴⁰ of their mass: 1 − cos θ_max = 40/κ.
    let cases: [f32; 5] = [0.0, 1.0e-7, 1.0, 10.0, 1.0e4];
    for (k, &kappa) in cases.iter().enumerate() {
        let zone = if kappa > 10.0 {
            SphericalZone::cap(1.0 - 40.0 / kappa).unwrap()
        } else {
            SphericalZone::sphere()
        };
        let report = run_2d(
            260 + k as u64,
            &zone,
            |u| sample_von_mises_fisher(kappa, u),
            |w| pdf_von_mises_fisher(kappa, w),
        );
        check(&report, &format!("von Mises–Fisher κ = {kappa}"));
    }
}

#[test]
fn von_mises_fisher_at_kappa_a_million_and_a_hundred_million_has_exponential_kappa_one_minus_cos() {
    // Beyond κ ~ 10⁵ the lobe is narrower than the f32 spacing of z near 1, so a histogram
    // in z cannot resolve it; κ(1 − cos θ), formed from x² + y² as the pdf does, is
    // exponential of rate 1 (trimmed at 2κ, which is beyond every sample) if the sampler keeps
    // its digits, and its azimuth uniform.
    for (k, &kappa) in [1.0e6f32, 1.0e8].iter().enumerate() {
        let report = protocol(265 + k as u64).run(
            &interval(0.0, 17.0),
            |rng| {
                let w = sample_von_mises_fisher(kappa, Vec2::new(rng.next_f32(), rng.next_f32()));
                kappa * (w.x * w.x + w.y * w.y) / (1.0 + w.z)
            },
            |s| pdf_exponential(1.0, s),
        );
        check(
            &report,
            &format!("von Mises–Fisher κ = {kappa}, κ(1 − cos θ)"),
        );
    }
}

#[test]
fn von_mises_fisher_against_a_ten_percent_larger_kappa_is_rejected() {
    let report = run_2d(
        270,
        &SphericalZone::sphere(),
        |u| sample_von_mises_fisher(10.0, u),
        |w| pdf_von_mises_fisher(11.0, w),
    );
    assert_rejected(&report, "von Mises–Fisher κ = 10 against 11");
}

#[test]
fn visible_wavelengths_follow_their_pdf() {
    let report = run_1d(
        280,
        &interval(360.0, 830.0),
        sample_visible_wavelength,
        pdf_visible_wavelength,
    );
    check(&report, "visible wavelengths");
}

#[test]
fn visible_wavelengths_against_uniform_and_a_shifted_centre_are_rejected() {
    let visible = interval(360.0, 830.0);
    let report = run_1d(281, &visible, sample_visible_wavelength, |_| 1.0 / 470.0);
    assert_rejected(&report, "wavelengths against uniform");
    // The same sech² shape centred 5 nm higher, renormalized.
    let shifted = |lambda: f32| {
        let b = 0.0072f32;
        let norm = b / ((b * 183.0).tanh() + (b * 287.0).tanh());
        let c = (b * (lambda - 543.0)).cosh();
        norm / (c * c)
    };
    let report = run_1d(282, &visible, sample_visible_wavelength, shifted);
    assert_rejected(&report, "wavelengths against a centre 5 nm higher");
}

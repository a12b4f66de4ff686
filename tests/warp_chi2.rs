//! χ² goodness of fit of every warp of the table (`tests/support/warps.rs`) against its own
//! pdf, and of deliberately wrong pdfs and broken variants, one or more per family, that the
//! harness must reject (kept as fixtures, so that its power for each family stays proven).
//!
//! Protocol (Mitsuba 3's): 10⁶ samples per run from `Pcg32` with a fixed seed per run (the
//! table's runs: `1000 + 16·row + case`), 101 cells on intervals, 101 × 101 on the disk, the
//! unit square and the triangle, 51 × 101 on spheres and caps; cells expecting < 5 samples
//! pooled; overall significance α = 0.01, Šidák-corrected over every run of this file that is
//! expected to pass ([`passing_runs`]: the table's χ² cases plus the two von Mises–Fisher runs
//! in κ(1 − cos θ); 68 when this was written, as the two files it replaces had). Densities with unbounded support are histogrammed over an
//! interval that holds every sample they can return (`u ∈ [2⁻²⁴, 1 − 2⁻²⁴]` bounds them).
#![cfg(feature = "alloc")]

#[path = "support/warps.rs"]
mod warps;

#[path = "support/chi2.rs"]
mod chi2_support;
use chi2_support::assert_chi2_passes;
use glam::{Vec2, Vec3};
use vzorek::chi2::{
    Chi2Failure, Chi2Report, Chi2Test, Disk, Domain, Interval, SphericalZone, UnitSquare,
};
use vzorek::rng::Pcg32;
use vzorek::warp::*;
use warps::{Map, SMALL_CAP_DEGREES, SmallCap, chi2_run, exact_cap_height, warps};

/// How many χ² runs in this file are expected to pass (the Šidák test count).
fn passing_runs() -> usize {
    warps::chi2_runs() + 2
}

fn protocol(seed: u64) -> Chi2Test {
    Chi2Test {
        seed,
        tests: passing_runs(),
        ..Chi2Test::default()
    }
}

fn interval(min: f32, max: f32) -> Interval {
    Interval::new(min, max, 101).unwrap()
}

fn disk() -> Disk {
    Disk::new(101, 101).unwrap()
}

fn uniform_2d(rng: &mut Pcg32) -> Vec2 {
    Vec2::new(rng.next_f32(), rng.next_f32())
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
    protocol(seed).run(domain, |rng| sample(uniform_2d(rng)), pdf)
}

/// Every χ² case of the table's warps whose map `shape` accepts, each with its own seed.
fn table_follows_its_pdfs(shape: impl Fn(&Map) -> bool) {
    let mut runs = 0;
    for (row, warp) in warps().iter().enumerate() {
        if !shape(&warp.map) {
            continue;
        }
        for (case, p) in warp.chi2.iter().enumerate() {
            let seed = 1000 + 16 * row as u64 + case as u64;
            assert_chi2_passes(&chi2_run(warp, p, protocol(seed)), &warp.label(p));
            runs += 1;
        }
    }
    assert!(runs > 0);
}

#[test]
fn line_warps_follow_their_pdfs() {
    table_follows_its_pdfs(|map| matches!(map, Map::Line(_)));
}

#[test]
fn plane_warps_follow_their_pdfs() {
    table_follows_its_pdfs(|map| matches!(map, Map::Plane(_)));
}

#[test]
fn direction_and_triangle_warps_follow_their_pdfs() {
    table_follows_its_pdfs(|map| matches!(map, Map::Space(_)));
}

#[test]
fn cap_heights_from_small_angles_are_exact_to_1e_5() {
    // The χ² runs of the table's cap use these heights over the cap of the same height; the
    // heights themselves must be the exact caps of their angles (10⁻⁴° to the Sun's 0.267°).
    for degrees in SMALL_CAP_DEGREES {
        let h = cap_height_from_angle((degrees as f32).to_radians());
        assert!(
            (h as f64 / exact_cap_height(degrees) - 1.0).abs() < 1e-5,
            "{degrees}°: height {h} vs {}",
            exact_cap_height(degrees)
        );
    }
}

// ---- Beyond the table. ----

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
        assert_chi2_passes(
            &report,
            &format!("von Mises–Fisher κ = {kappa}, κ(1 − cos θ)"),
        );
    }
}

#[test]
fn small_cones_given_by_an_f32_cosine_are_rejected() {
    // The review's finding, kept as a fixture: with cos θ_max in f32 the 0.05° cone's cap is
    // 6 % too small (its pdf 6 % too large), and the 10⁻⁴° cone collapses to cos θ_max =
    // ONE_MINUS_EPSILON, a cap 39 000 times too large in solid angle.
    for (seed, degrees) in [(70u64, 0.05f64), (71, 1e-4)] {
        let cos_max = (degrees as f32).to_radians().cos();
        let cap = SmallCap {
            height: exact_cap_height(degrees),
        };
        let report = run_2d(
            seed,
            &cap,
            |u| sample_uniform_cone(u, cos_max),
            |w| pdf_uniform_cone(w, cos_max),
        );
        assert!(report.verdict.is_err(), "{degrees}°: {:?}", report.verdict);
        // The density on the axis against the exact cap's 1/(2π h).
        let ratio = pdf_uniform_cone(Vec3::Z, cos_max) as f64
            * std::f64::consts::TAU
            * exact_cap_height(degrees);
        assert!((ratio - 1.0).abs() > 0.05, "{degrees}°: pdf ratio {ratio}");
    }
}

// ---- Broken variants: each must be rejected, for the reason stated. ----

/// The WRONG disk of Křivánek's notes: `θ = 2πu₁, r = u₂`, which clusters at the centre.
fn wrong_disk(u: Vec2) -> Vec2 {
    let (sin, cos) = libm::sincosf(core::f32::consts::TAU * u.x);
    Vec2::new(cos, sin) * u.y
}

/// The Phong lobe pdf with the BRDF's normalization `(n+2)/(2π)` in place of `(n+1)/(2π)`.
fn phong_pdf_off_by_n_plus_2_over_n_plus_1(w: Vec3, n: f32) -> f32 {
    pdf_phong_lobe(w, n) * (n + 2.0) / (n + 1.0)
}

#[test]
fn wrong_disk_r_equals_u_is_rejected() {
    let report = run_2d(40, &disk(), wrong_disk, pdf_uniform_disk);
    match report.verdict {
        Err(Chi2Failure::Rejected { outcome, .. }) => assert!(outcome.p_value < 1e-100),
        other => panic!("the wrong disk was not rejected by χ²: {other:?}"),
    }
}

#[test]
fn phong_pdf_off_by_n_plus_2_over_n_plus_1_is_rejected_as_unnormalized_and_by_chi2() {
    let n = 10.0;
    let hemisphere = SphericalZone::hemisphere();
    let sample = |u| sample_phong_lobe(u, n);
    let report = run_2d(41, &hemisphere, sample, |w| {
        phong_pdf_off_by_n_plus_2_over_n_plus_1(w, n)
    });
    match report.verdict {
        Err(Chi2Failure::PdfNotNormalized { integral }) => {
            assert!((integral - 12.0 / 11.0).abs() < 1e-4, "{integral}")
        }
        other => panic!("expected PdfNotNormalized, got {other:?}"),
    }
    // Even with the normalization check switched off, the statistic alone rejects it.
    let lenient = Chi2Test {
        integral_tolerance: f64::INFINITY,
        ..protocol(41)
    };
    let report = lenient.run(
        &hemisphere,
        |rng| sample(uniform_2d(rng)),
        |w| phong_pdf_off_by_n_plus_2_over_n_plus_1(w, n),
    );
    assert!(
        matches!(report.verdict, Err(Chi2Failure::Rejected { .. })),
        "{:?}",
        report.verdict
    );
}

#[test]
fn phong_sampler_tested_against_a_normalized_pdf_of_the_next_exponent_is_rejected() {
    let report = run_2d(
        42,
        &SphericalZone::hemisphere(),
        |u| sample_phong_lobe(u, 10.0),
        |w| pdf_phong_lobe(w, 11.0),
    );
    assert!(
        matches!(report.verdict, Err(Chi2Failure::Rejected { .. })),
        "{:?}",
        report.verdict
    );
}

#[test]
fn cosine_hemisphere_without_the_square_root_is_rejected() {
    // cos θ = u₁, the notes' cos θ = √u₁ with the root forgotten, is the uniform
    // hemisphere (a Phong lobe of exponent 0), not the cosine-weighted one.
    let report = run_2d(
        43,
        &SphericalZone::hemisphere(),
        |u| sample_phong_lobe(u, 0.0),
        pdf_cosine_hemisphere,
    );
    assert!(
        matches!(report.verdict, Err(Chi2Failure::Rejected { .. })),
        "{:?}",
        report.verdict
    );
}

#[test]
fn a_sample_outside_the_domain_fails_the_run() {
    let report = run_2d(
        44,
        &disk(),
        |u| sample_uniform_disk_polar(u) * 1.01,
        pdf_uniform_disk,
    );
    assert!(
        matches!(report.verdict, Err(Chi2Failure::OutsideDomain { .. })),
        "{:?}",
        report.verdict
    );
    // A direction that is not unit length is outside a spherical domain.
    let report = run_2d(
        45,
        &SphericalZone::sphere(),
        |u| sample_uniform_sphere(u) * 0.99,
        pdf_uniform_sphere,
    );
    assert!(
        matches!(report.verdict, Err(Chi2Failure::OutsideDomain { .. })),
        "{:?}",
        report.verdict
    );
}

#[test]
fn a_sample_in_a_zero_pdf_cell_fails_the_run() {
    // A pdf that is right in total mass (∫ = 1) but claims nothing lands at y < 0.
    let half_pdf = |w: Vec3| {
        if w.y > 0.0 {
            2.0 * pdf_cosine_hemisphere(w)
        } else {
            0.0
        }
    };
    let report = run_2d(
        46,
        &SphericalZone::hemisphere(),
        sample_cosine_hemisphere,
        half_pdf,
    );
    assert!(
        matches!(report.verdict, Err(Chi2Failure::SampleInZeroPdfCell { .. })),
        "{:?}",
        report.verdict
    );
}

#[test]
fn a_pdf_returning_nan_fails_the_run() {
    let report = run_2d(47, &disk(), sample_uniform_disk_polar, |p: Vec2| {
        if p.x > 0.9 {
            f32::NAN
        } else {
            pdf_uniform_disk(p)
        }
    });
    assert!(
        matches!(report.verdict, Err(Chi2Failure::InvalidPdf { .. })),
        "{:?}",
        report.verdict
    );
}

// ---- A wrong pdf per family of the analytic warps: each must be rejected by χ². ----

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

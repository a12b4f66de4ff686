//! χ² goodness of fit of every warp against its own pdf, and of deliberately broken
//! variants that the harness must reject (kept as fixtures, so its power stays proven).
//!
//! Protocol (Mitsuba 3's): 10⁶ samples from `Pcg32` with a fixed seed per test, resolution
//! 101 (51 × 101 on spheres and caps), cells expecting < 5 samples pooled, overall
//! significance α = 0.01 Šidák-corrected over the `PASSING_TESTS` tests of this file that are
//! expected to pass.
#![cfg(feature = "alloc")]

use glam::{Vec2, Vec3};
use vzorek::chi2::{Chi2Failure, Chi2Report, Chi2Test, Disk, Domain, SphericalZone, Triangle};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

/// How many χ² runs in this file are expected to pass (the Šidák test count).
const PASSING_TESTS: usize = 23;

fn protocol(seed: u64) -> Chi2Test {
    Chi2Test {
        seed,
        tests: PASSING_TESTS,
        ..Chi2Test::default()
    }
}

fn uniform_2d(rng: &mut Pcg32) -> Vec2 {
    Vec2::new(rng.next_f32(), rng.next_f32())
}

fn disk() -> Disk {
    Disk::new(101, 101).unwrap()
}

fn assert_passes(report: &Chi2Report, what: &str) {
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

fn run<D: Domain>(
    seed: u64,
    domain: &D,
    warp: impl Fn(Vec2) -> D::Point,
    pdf: impl Fn(D::Point) -> f32,
) -> Chi2Report {
    protocol(seed).run(domain, |rng| warp(uniform_2d(rng)), pdf)
}

#[test]
fn polar_and_concentric_disks_follow_the_uniform_disk_pdf() {
    assert_passes(
        &run(1, &disk(), sample_uniform_disk_polar, pdf_uniform_disk),
        "polar",
    );
    let report = run(2, &disk(), sample_uniform_disk_concentric, pdf_uniform_disk);
    assert_passes(&report, "concentric");
}

#[test]
fn hemisphere_warps_follow_their_pdfs() {
    let hemisphere = SphericalZone::hemisphere();
    let report = run(
        3,
        &hemisphere,
        sample_uniform_hemisphere,
        pdf_uniform_hemisphere,
    );
    assert_passes(&report, "uniform hemisphere");
    let report = run(
        4,
        &hemisphere,
        sample_cosine_hemisphere,
        pdf_cosine_hemisphere,
    );
    assert_passes(&report, "cosine, concentric lift");
    let report = run(
        5,
        &hemisphere,
        sample_cosine_hemisphere_polar,
        pdf_cosine_hemisphere,
    );
    assert_passes(&report, "cosine, lecture's polar formula");
}

#[test]
fn uniform_sphere_follows_its_pdf() {
    let report = run(
        6,
        &SphericalZone::sphere(),
        sample_uniform_sphere,
        pdf_uniform_sphere,
    );
    assert_passes(&report, "sphere");
}

#[test]
fn phong_lobes_follow_their_pdf_from_exponent_0_to_a_million() {
    // Sharp lobes are histogrammed over a cap that holds all but ~e⁻⁵⁰ of their mass.
    let cases: [(f32, f32); 7] = [
        (0.0, 0.0),
        (1.0, 0.0),
        (10.0, 0.0),
        (100.0, 0.5),
        (1.0e3, 0.95),
        (1.0e4, 0.995),
        (1.0e6, 0.999_95),
    ];
    for (k, &(n, cos_min)) in cases.iter().enumerate() {
        let cap = SphericalZone::cap(cos_min).unwrap();
        let report = run(
            10 + k as u64,
            &cap,
            |u| sample_phong_lobe(u, n),
            |w| pdf_phong_lobe(w, n),
        );
        assert_passes(&report, &format!("phong n = {n}"));
    }
}

#[test]
fn cones_follow_their_pdf() {
    for (k, &c) in [-1.0f32, 0.0, 0.3, 0.99, 0.999_9].iter().enumerate() {
        let cap = SphericalZone::cap(c).unwrap();
        let report = run(
            20 + k as u64,
            &cap,
            |u| sample_uniform_cone(u, c),
            |w| pdf_uniform_cone(w, c),
        );
        assert_passes(&report, &format!("cone cos θ_max = {c}"));
    }
}

/// A cap of height `h = 1 − cos θ_max` around +z gridded in `((1 − z)/h, φ/2π)`, with
/// `1 − z = (x² + y²)/(1 + z)` in `f64`: cells of equal solid angle however small the cap
/// (`SphericalZone` grids in `z`, which an `f32` cannot resolve below about 0.1°).
struct SmallCap {
    height: f64,
}

impl Domain for SmallCap {
    type Point = Vec3;
    fn resolution(&self) -> (usize, usize) {
        (51, 101)
    }
    fn locate(&self, w: Vec3) -> Option<(f64, f64)> {
        let (x, y, z) = (w.x as f64, w.y as f64, w.z as f64);
        let length = (x * x + y * y + z * z).sqrt();
        if length.is_nan() || (length - 1.0).abs() > 1e-5 || z <= 0.0 {
            return None;
        }
        let s = (x * x + y * y) / (length * length) / (1.0 + z / length) / self.height;
        if s.is_nan() || s > 1.0 + 1e-5 {
            return None;
        }
        let t = y.atan2(x) / std::f64::consts::TAU;
        Some((s.min(1.0), if t < 0.0 { (t + 1.0).min(1.0) } else { t }))
    }
    fn point_at(&self, s: f64, t: f64) -> (Vec3, f64) {
        let a = s * self.height; // 1 − cos θ
        let r = (a * (2.0 - a)).max(0.0).sqrt();
        let (sin, cos) = (std::f64::consts::TAU * t).sin_cos();
        let w = Vec3::new((r * cos) as f32, (r * sin) as f32, (1.0 - a) as f32);
        (w, std::f64::consts::TAU * self.height)
    }
}

/// The exact cap height of a half-angle in degrees, `2 sin²(θ/2)` in `f64`.
fn exact_cap_height(degrees: f64) -> f64 {
    let half = (degrees.to_radians() / 2.0).sin();
    2.0 * half * half
}

#[test]
fn small_caps_given_by_their_height_follow_their_pdf() {
    // 10⁻⁴°, 0.02°, 0.05° and the Sun's 0.267°: the heights come from the angle in f32,
    // the domain is the exact cap, so a wrong solid angle shows as a χ² or ∫pdf failure.
    for (k, degrees) in [1e-4f64, 0.02, 0.05, 0.267].into_iter().enumerate() {
        let h = cap_height_from_angle((degrees as f32).to_radians());
        assert!(
            (h as f64 / exact_cap_height(degrees) - 1.0).abs() < 1e-5,
            "{degrees}°: height {h} vs {}",
            exact_cap_height(degrees)
        );
        let cap = SmallCap {
            height: exact_cap_height(degrees),
        };
        let report = run(
            60 + k as u64,
            &cap,
            |u| sample_uniform_cap(u, h),
            |w| pdf_uniform_cap(w, h),
        );
        assert_passes(&report, &format!("cap of {degrees}°"));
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
        let report = run(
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

#[test]
fn triangle_barycentrics_follow_their_pdf() {
    let triangle = Triangle::new(101, 101).unwrap();
    let report = run(30, &triangle, sample_uniform_triangle, pdf_uniform_triangle);
    assert_passes(&report, "triangle");
}

// ---- Broken variants: each must be rejected, for the reason stated. ----

/// The lecture's WRONG disk: `θ = 2πu₁, r = u₂`, which clusters at the centre.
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
    let report = run(40, &disk(), wrong_disk, pdf_uniform_disk);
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
    let report = run(41, &hemisphere, sample, |w| {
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
    let report = run(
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
    // cos θ = u₁, the lecture's cos θ = √u₁ with the root forgotten, is the uniform
    // hemisphere (a Phong lobe of exponent 0), not the cosine-weighted one.
    let report = run(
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
    let report = run(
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
    let report = run(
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
    let report = run(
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
    let report = run(47, &disk(), sample_uniform_disk_polar, |p: Vec2| {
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

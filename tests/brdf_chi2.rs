//! χ² goodness of fit of the directions `Phong::sample` returns against `Phong::pdf`, for
//! the two reflectance strategies (the `Value` strategy's `pdf` is not a density; see
//! `Selection::Value`).
//!
//! A sample may be absorbed (`None`: Russian roulette, or a glossy direction under the
//! horizon), so the harness sees the returned directions only, whose density is
//! `pdf(ω) / P(returned)` with `P(returned) = c_d + c_s (1 − B(n, θ_o))`, `B` the lobe's
//! clipped fraction from the quadrature (checked independently in `brdf_albedo.rs`).
//!
//! Protocol: the harness of `vzorek::chi2` over the hemisphere around the normal (51 × 101
//! equal-area cells in `(cos θ, φ)`, 4 × 4 sub-cells for integrating the pdf), 10⁶
//! samples per run, fixed seeds, cells expecting < 5 samples pooled, α = 0.01 Šidák-corrected
//! over the `PASSING_TESTS` runs expected to pass.
#![cfg(feature = "alloc")]

use glam::{Vec2, Vec3};
use vzorek::brdf::{Phong, Selection, glossy_fraction_below_horizon};
use vzorek::chi2::{Chi2Report, Chi2Test, SphericalZone};
use vzorek::frame::Frame;
use vzorek::rng::Pcg32;

/// 9 configurations × 2 strategies.
const PASSING_TESTS: usize = 18;

struct Case {
    phong: Phong,
    wo: Vec3,
    normal: Vec3,
}

fn case(diffuse: [f32; 3], specular: [f32; 3], exponent: f32, theta_o: f32, normal: Vec3) -> Case {
    let t = theta_o.to_radians();
    Case {
        phong: Phong::new(Vec3::from(diffuse), Vec3::from(specular), exponent).unwrap(),
        wo: Frame::from_normal(normal).to_world(Vec3::new(t.sin(), 0.0, t.cos())),
        normal,
    }
}

fn cases() -> Vec<Case> {
    let tilted = Vec3::new(0.4, -0.2, 0.9).normalize();
    vec![
        case([0.5; 3], [0.3; 3], 1.0, 0.0, Vec3::Z),
        case([0.5; 3], [0.3; 3], 20.0, 45.0, Vec3::Z),
        case([0.2; 3], [0.7; 3], 5.0, 75.0, Vec3::Z),
        // n = 0 with ρ_d = 0 only at normal incidence: elsewhere the lobe's edge cos α = 0
        // cuts through cells, and a cell it barely clips has all its integration points
        // outside the lobe, so the harness would count a legitimate sample there as
        // "sample in a zero-pdf cell". With ρ_d > 0 the edge is a jump, not a zero.
        case([0.0; 3], [0.9; 3], 0.0, 0.0, Vec3::Z),
        case([0.3; 3], [0.6; 3], 0.0, 60.0, Vec3::Z),
        case([0.0; 3], [0.9; 3], 10.0, 80.0, Vec3::Z),
        case([0.8; 3], [0.0; 3], 7.0, 30.0, Vec3::Z),
        case([0.6, 0.2, 0.1], [0.1, 0.3, 0.5], 3.0, 50.0, Vec3::Z),
        case([0.4; 3], [0.4; 3], 8.0, 40.0, tilted),
    ]
}

/// Probability that `sample` returns a direction: `c_d + c_s (1 − B)`.
fn returned_probability(c: &Case, selection: Selection) -> f64 {
    let (c_d, c_s) = c.phong.selection_probabilities(selection);
    let b = glossy_fraction_below_horizon(c.phong.exponent(), c.wo.dot(c.normal));
    c_d as f64 + c_s as f64 * (1.0 - b as f64)
}

/// Runs the harness on the returned directions (in the normal's frame) against `claimed`.
fn run(c: &Case, selection: Selection, seed: u64, claimed: impl Fn(Vec3) -> f64) -> Chi2Report {
    let frame = Frame::from_normal(c.normal);
    let test = Chi2Test {
        samples: 1_000_000,
        seed,
        tests: PASSING_TESTS,
        subdivisions: 4,
        ..Chi2Test::default()
    };
    let sampler = |rng: &mut Pcg32| {
        // Condition on "returned": redraw absorbed samples (bounded; a returned probability
        // of 1e-6 would be a bug the assertion below reports).
        for _ in 0..1_000_000 {
            let u = Vec2::new(rng.next_f32(), rng.next_f32());
            if let Some(s) = c.phong.sample(c.wo, c.normal, rng.next_f32(), u, selection) {
                return frame.to_local(s.wi);
            }
        }
        panic!("no sample returned in 10⁶ tries");
    };
    let pdf = |w: Vec3| claimed(frame.to_world(w));
    test.run(&SphericalZone::hemisphere(), sampler, pdf)
}

fn library_pdf(c: &Case, selection: Selection) -> impl Fn(Vec3) -> f64 + '_ {
    let scale = 1.0 / returned_probability(c, selection);
    move |wi| c.phong.pdf(c.wo, wi, c.normal, selection) as f64 * scale
}

#[test]
fn reflectance_strategies_return_directions_distributed_as_their_pdf() {
    for (index, c) in cases().iter().enumerate() {
        for (s, selection) in [Selection::Reflectance, Selection::ReflectanceWithAbsorption]
            .into_iter()
            .enumerate()
        {
            let report = run(
                c,
                selection,
                (index * 2 + s) as u64 + 11,
                library_pdf(c, selection),
            );
            if std::env::var_os("CHI2_VERBOSE").is_some() {
                eprintln!(
                    "case {index} {selection:?}: {:?}, ∫pdf = {}",
                    report.outcome, report.pdf_integral
                );
            }
            assert!(
                report.passed(),
                "case {index} {selection:?}: {}",
                report.verdict.as_ref().unwrap_err()
            );
        }
    }
}

#[test]
fn chi2_rejects_a_pdf_with_the_component_probabilities_swapped() {
    // FIXTURE (wrong): c_s p_d + c_d p_s instead of c_d p_d + c_s p_s, normalised to 1
    // over the returned directions. Must be rejected for a case where the split matters.
    let cases = cases();
    let c = &cases[1];
    let selection = Selection::Reflectance;
    let (c_d, c_s) = c.phong.selection_probabilities(selection);
    let b = glossy_fraction_below_horizon(c.phong.exponent(), c.wo.dot(c.normal)) as f64;
    let normalisation = c_s as f64 + c_d as f64 * (1.0 - b);
    let swapped = |wi: Vec3| {
        let p_d = c
            .phong
            .pdf_component(vzorek::brdf::Component::Diffuse, c.wo, wi, c.normal);
        let p_s = c
            .phong
            .pdf_component(vzorek::brdf::Component::Glossy, c.wo, wi, c.normal);
        (c_s * p_d + c_d * p_s) as f64 / normalisation
    };
    let report = run(c, selection, 99, swapped);
    assert!(
        !report.passed(),
        "the swapped pdf went unnoticed: {:?}",
        report.outcome
    );
}

//! Unbiasedness of every selection strategy: the mean of `value · cos θ_i / pdf` (0 for an
//! absorbed sample) against the deterministic quadrature albedo, for 24 parameter sets.
//! The selection code of Křivánek's notes, with `u ∈ (0, pd + ps)` and "pdf × pd" is kept as a fixture
//! and shown biased by the same test; its Russian-roulette reading is shown unbiased.
//!
//! Statistics: `SAMPLES = 100 000` samples per (set, estimator), fixed seeds. Each channel's
//! mean must lie within `Z_CRITICAL` standard errors of the albedo (plus 1e-5 for f32
//! rounding, which matters where an estimator has zero variance). `Z_CRITICAL` is 3 standard
//! errors raised by the Šidák correction to a family-wise level of 1 % over all the
//! comparisons of a test (24 sets × 3 channels × estimators); 3 SE alone is a per-comparison
//! level of 0.27 %.

use glam::{Vec2, Vec3};
use vzorek::brdf::{Component, Phong, Selection};
#[path = "support/quantile.rs"]
mod quantile;
use quantile::two_sided_z;
use vzorek::chi2::sidak_alpha;
use vzorek::frame::Frame;
use vzorek::rng::Pcg32;

const SAMPLES: usize = 100_000;
const STRATEGIES: [Selection; 3] = [
    Selection::Reflectance,
    Selection::ReflectanceWithAbsorption,
    Selection::Value,
];

/// One material and viewing configuration.
#[derive(Debug, Clone, Copy)]
struct Case {
    diffuse: Vec3,
    specular: Vec3,
    exponent: f32,
    /// Angle of `wo` from the normal, in degrees.
    theta_o: f32,
    /// The shading normal as given to the BRDF (not necessarily unit, not necessarily +z).
    normal: Vec3,
}

impl Case {
    fn phong(&self) -> Phong {
        Phong::new(self.diffuse, self.specular, self.exponent).unwrap()
    }
    fn wo(&self) -> Vec3 {
        let t = self.theta_o.to_radians();
        Frame::from_normal(self.normal).to_world(Vec3::new(t.sin(), 0.0, t.cos()))
    }
}

fn grey(diffuse: f32, specular: f32, exponent: f32, theta_o: f32) -> Case {
    Case {
        diffuse: Vec3::splat(diffuse),
        specular: Vec3::splat(specular),
        exponent,
        theta_o,
        normal: Vec3::Z,
    }
}

/// 24 sets: ρ_s = 0, ρ_d = 0, n = 0, 1, 10, 1000, 10⁶, normal and grazing `wo`, coloured
/// materials (one with max ρ_d + max ρ_s = 2), tilted and slightly non-unit normals.
fn cases() -> Vec<Case> {
    let tilted = Vec3::new(-0.3, 0.5, 0.81).normalize();
    let coloured = |d: [f32; 3], s: [f32; 3], exponent, theta_o| Case {
        diffuse: Vec3::from(d),
        specular: Vec3::from(s),
        exponent,
        theta_o,
        normal: Vec3::Z,
    };
    vec![
        grey(0.8, 0.0, 10.0, 0.0),
        grey(0.8, 0.0, 10.0, 89.0),
        grey(1.0, 0.0, 1.0, 30.0),
        grey(0.0, 0.9, 0.0, 0.0),
        grey(0.0, 0.9, 0.0, 60.0),
        grey(0.0, 0.9, 1.0, 30.0),
        grey(0.0, 0.9, 10.0, 0.0),
        grey(0.0, 0.9, 10.0, 80.0),
        grey(0.0, 0.9, 1000.0, 0.0),
        grey(0.0, 0.9, 1000.0, 89.0),
        grey(0.0, 1.0, 10.0, 45.0),
        grey(0.5, 0.3, 0.0, 45.0),
        grey(0.5, 0.3, 1.0, 0.0),
        grey(0.5, 0.3, 10.0, 70.0),
        grey(0.2, 0.7, 1000.0, 10.0),
        grey(0.2, 0.7, 1000.0, 85.0),
        grey(0.1, 0.1, 50.0, 40.0),
        grey(0.4, 0.6, 1.0e6, 20.0),
        coloured([0.6, 0.2, 0.1], [0.1, 0.3, 0.5], 20.0, 30.0),
        coloured([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 5.0, 50.0),
        coloured([0.0, 0.5, 0.9], [0.4, 0.2, 0.05], 200.0, 75.0),
        Case {
            normal: tilted,
            ..grey(0.45, 0.55, 100.0, 60.0)
        },
        Case {
            normal: tilted * 1.000_03,
            ..grey(0.3, 0.3, 3.0, 88.0)
        },
        Case {
            normal: Vec3::new(0.0, 0.0, 0.99995),
            ..grey(0.25, 0.5, 10.0, 0.0)
        },
    ]
}

/// `max(3, Šidák-corrected z)` for `comparisons` comparisons at family-wise level 1 %.
fn z_critical(comparisons: usize) -> f64 {
    two_sided_z(sidak_alpha(0.01, comparisons)).max(3.0)
}

/// Mean and standard error per channel of `estimate(rng)` over [`SAMPLES`] draws.
fn mean_and_standard_error(
    seed: u64,
    mut estimate: impl FnMut(&mut Pcg32) -> Vec3,
) -> ([f64; 3], [f64; 3]) {
    let mut rng = Pcg32::new(seed, 0x5eed);
    let (mut sum, mut sum_sq) = ([0.0f64; 3], [0.0f64; 3]);
    for _ in 0..SAMPLES {
        let x = estimate(&mut rng);
        assert!(x.is_finite() && x.min_element() >= 0.0, "estimate {x}");
        for c in 0..3 {
            sum[c] += x[c] as f64;
            sum_sq[c] += (x[c] as f64) * (x[c] as f64);
        }
    }
    let n = SAMPLES as f64;
    let mut mean = [0.0; 3];
    let mut se = [0.0; 3];
    for c in 0..3 {
        mean[c] = sum[c] / n;
        let variance = (sum_sq[c] / n - mean[c] * mean[c]).max(0.0) * n / (n - 1.0);
        se[c] = (variance / n).sqrt();
    }
    (mean, se)
}

/// Over the channels: the largest `|mean − albedo| / tolerance` (≤ 1 means within) and the
/// largest deviation in standard errors.
fn worst_deviation(mean: [f64; 3], se: [f64; 3], albedo: Vec3, z: f64) -> (f64, f64) {
    let mut worst = (0.0f64, 0.0f64);
    for c in 0..3 {
        let deviation = (mean[c] - albedo[c] as f64).abs();
        let ratio = deviation / (z * se[c] + 1e-5);
        // Zero-variance estimators (ρ_s = 0) deviate by rounding only: no z to report.
        let z_seen = if se[c] > 1e-6 { deviation / se[c] } else { 0.0 };
        worst = (worst.0.max(ratio), worst.1.max(z_seen));
    }
    worst
}

fn draw_u(rng: &mut Pcg32) -> (f32, Vec2) {
    (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()))
}

/// The library's estimator for one strategy.
fn library_estimate(p: &Phong, case: &Case, selection: Selection, rng: &mut Pcg32) -> Vec3 {
    let (u_select, u) = draw_u(rng);
    match p.sample(case.wo(), case.normal, u_select, u, selection) {
        Some(s) => {
            if selection != Selection::Value {
                // The combined density is the number pdf() returns, bit for bit.
                assert_eq!(s.pdf, p.pdf(case.wo(), s.wi, case.normal, selection));
            }
            s.weight()
        }
        None => Vec3::ZERO,
    }
}

/// FIXTURE (wrong, kept on purpose): the code of Křivánek's notes. `u = rand(0, pd + ps)`, diffuse if
/// `u ≤ pd`; the component's own value, and its pdf multiplied by `pd` (or `ps`). The actual
/// selection probabilities are `pd/(pd+ps)`, `ps/(pd+ps)`, so the mean is the albedo times
/// `1/(pd + ps)`: biased unless `pd + ps = 1`.
fn notes_estimate_wrong(p: &Phong, case: &Case, rng: &mut Pcg32) -> Vec3 {
    let (pd, ps) = (p.diffuse().max_element(), p.specular().max_element());
    let (u_select, u) = draw_u(rng);
    notes_component_estimate(p, case, u_select * (pd + ps), u, pd, ps)
}

/// The notes' code under its only right reading: `u ∈ [0, 1)`, and `u > pd + ps` absorbs
/// (Russian roulette). Unbiased whenever `pd + ps ≤ 1`.
fn notes_estimate_roulette(p: &Phong, case: &Case, rng: &mut Pcg32) -> Vec3 {
    let (pd, ps) = (p.diffuse().max_element(), p.specular().max_element());
    let (u_select, u) = draw_u(rng);
    notes_component_estimate(p, case, u_select, u, pd, ps)
}

fn notes_component_estimate(
    p: &Phong,
    case: &Case,
    u_select: f32,
    u: Vec2,
    pd: f32,
    ps: f32,
) -> Vec3 {
    let (wo, n) = (case.wo(), case.normal);
    let (component, factor) = if u_select <= pd && pd > 0.0 {
        (Component::Diffuse, pd)
    } else if u_select <= pd + ps {
        (Component::Glossy, ps)
    } else {
        return Vec3::ZERO;
    };
    let Some(wi) = p.sample_component(component, wo, n, u) else {
        return Vec3::ZERO; // under the horizon: absorbed
    };
    let pdf = factor * p.pdf_component(component, wo, wi, n);
    let cos = wi.dot(n.normalize());
    p.eval_component(component, wo, wi, n) * (cos / pdf)
}

#[test]
fn every_strategy_is_unbiased_for_every_parameter_set() {
    let cases = cases();
    let z = z_critical(cases.len() * STRATEGIES.len() * 3);
    let mut largest_z = 0.0f64;
    for (index, case) in cases.iter().enumerate() {
        let p = case.phong();
        let albedo = p.albedo(case.wo(), case.normal);
        for (s, &selection) in STRATEGIES.iter().enumerate() {
            let seed = (index * 16 + s) as u64;
            let (mean, se) =
                mean_and_standard_error(seed, |rng| library_estimate(&p, case, selection, rng));
            let (ratio, z_seen) = worst_deviation(mean, se, albedo, z);
            largest_z = largest_z.max(z_seen);
            assert!(
                ratio <= 1.0,
                "{selection:?} biased for set {index} {case:?}: mean {mean:?} ± {se:?}, albedo {albedo}, {z_seen:.1} SE > {z:.2}"
            );
        }
    }
    println!("largest deviation: {largest_z:.2} standard errors (threshold {z:.2})");
}

#[test]
fn notes_selection_with_u_up_to_pd_plus_ps_is_biased_unless_they_sum_to_one() {
    let cases = cases();
    let z = z_critical(cases.len() * 3);
    let mut flagged = 0;
    for (index, case) in cases.iter().enumerate() {
        let p = case.phong();
        let albedo = p.albedo(case.wo(), case.normal);
        let (pd, ps) = (p.diffuse().max_element(), p.specular().max_element());
        let (mean, se) = mean_and_standard_error(1000 + index as u64, |rng| {
            notes_estimate_wrong(&p, case, rng)
        });
        let (ratio, z_seen) = worst_deviation(mean, se, albedo, z);
        if (pd + ps - 1.0).abs() < 1e-6 {
            assert!(
                ratio <= 1.0,
                "set {index}: pd + ps = 1 should agree, {z_seen:.1} SE"
            );
        } else {
            // The mean is albedo / (pd + ps), which the test must see.
            assert!(
                ratio > 1.0,
                "set {index} {case:?}: the wrong variant went unnoticed ({z_seen:.1} SE)"
            );
            let expected = albedo / (pd + ps);
            assert!((mean[0] - expected.x as f64).abs() < z * se[0] + 1e-5);
            flagged += 1;
        }
    }
    assert!(flagged >= 15, "only {flagged} sets exercise the bias");
}

#[test]
fn notes_selection_with_russian_roulette_is_unbiased() {
    let z = z_critical(cases().len() * 3);
    for (index, case) in cases().iter().enumerate() {
        let p = case.phong();
        let (pd, ps) = (p.diffuse().max_element(), p.specular().max_element());
        if pd + ps > 1.0 {
            continue; // u_select ∈ [0, 1) cannot cover probabilities that sum above 1
        }
        let albedo = p.albedo(case.wo(), case.normal);
        let (mean, se) = mean_and_standard_error(2000 + index as u64, |rng| {
            notes_estimate_roulette(&p, case, rng)
        });
        let (ratio, z_seen) = worst_deviation(mean, se, albedo, z);
        assert!(ratio <= 1.0, "set {index}: {z_seen:.1} SE");
    }
}

/// FIXTURE (wrong, kept on purpose): the Embree-style resampling returned with the *whole*
/// BRDF as value but the naive density `p_J(Y) · P(J)`. It counts the other component's
/// value at `Y` without accounting for its other sampler, so it over-estimates.
fn value_selection_with_naive_pdf(p: &Phong, case: &Case, rng: &mut Pcg32) -> Vec3 {
    let (wo, n) = (case.wo(), case.normal);
    let (u_select, u) = draw_u(rng);
    let weight = |c: Component| -> Option<(Vec3, f32)> {
        let wi = p.sample_component(c, wo, n, u)?;
        let pdf = p.pdf_component(c, wo, wi, n);
        let w = p.eval_component(c, wo, wi, n).element_sum() * wi.dot(n) / pdf;
        (w > 0.0).then_some((wi, w))
    };
    let (d, s) = (weight(Component::Diffuse), weight(Component::Glossy));
    let total = d.map_or(0.0, |x| x.1) + s.map_or(0.0, |x| x.1);
    let (component, (wi, w)) = match (d, s) {
        (Some(d), _) if u_select * total < d.1 => (Component::Diffuse, d),
        (_, Some(s)) => (Component::Glossy, s),
        (Some(d), None) => (Component::Diffuse, d),
        (None, None) => return Vec3::ZERO,
    };
    let pdf = p.pdf_component(component, wo, wi, n) * (w / total);
    p.eval(wo, wi, n) * (wi.dot(n) / pdf)
}

#[test]
fn value_selection_needs_the_resampling_weight_not_the_naive_pdf() {
    // Both components present and overlapping: the naive density is visibly biased.
    let case = grey(0.5, 0.5, 1.0, 20.0);
    let p = case.phong();
    let albedo = p.albedo(case.wo(), case.normal);
    let z = z_critical(2 * 3);
    let (mean, se) =
        mean_and_standard_error(77, |rng| value_selection_with_naive_pdf(&p, &case, rng));
    assert!(
        worst_deviation(mean, se, albedo, z).0 > 1.0,
        "naive pdf unnoticed: {mean:?} vs {albedo}"
    );
    let (mean, se) =
        mean_and_standard_error(78, |rng| library_estimate(&p, &case, Selection::Value, rng));
    assert!(worst_deviation(mean, se, albedo, z).0 <= 1.0);
}

#[test]
fn glossy_samples_under_the_horizon_are_absorbed_at_the_quadrature_rate() {
    // ρ_d = 0 and Reflectance: every None is a glossy direction under the tangent plane, so
    // the absorbed fraction must match B(n, θ_o) within 4 binomial standard errors (each of
    // the 4 cases at α ≈ 6e-5).
    for (exponent, theta_o) in [(0.0f32, 60.0f32), (1.0, 80.0), (10.0, 85.0), (1000.0, 89.0)] {
        let case = grey(0.0, 0.8, exponent, theta_o);
        let p = case.phong();
        let mut rng = Pcg32::new(exponent as u64 + 5, 3);
        let absorbed = (0..SAMPLES)
            .filter(|_| {
                let (u_select, u) = draw_u(&mut rng);
                p.sample(case.wo(), case.normal, u_select, u, Selection::Reflectance)
                    .is_none()
            })
            .count() as f64
            / SAMPLES as f64;
        let b = vzorek::brdf::glossy_fraction_below_horizon(exponent, case.wo().z) as f64;
        let se = (b * (1.0 - b) / SAMPLES as f64).sqrt();
        assert!(
            (absorbed - b).abs() <= 4.0 * se + 1e-6,
            "n={exponent}, θ={theta_o}: {absorbed} vs {b}"
        );
    }
}

//! The GGX rough conductor: `sample`, `pdf` and `eval` agree; the white furnace (Fresnel off,
//! colour 1) gives albedo ≤ 1 and the single-scattering energy loss of an independent f64
//! quadrature; the Fresnel factors have their closed-form values.
//!
//! Monte Carlo estimates use `Pcg32` with fixed seeds and are compared within 4 standard
//! errors (a two-sided 6·10⁻⁵ level per comparison).

use glam::{Vec2, Vec3};
use vzorek::brdf::{Fresnel, Masking, NormalSampling, RoughConductor};
use vzorek::frame::Frame;
use vzorek::rng::Pcg32;

fn unit(theta_degrees: f64) -> Vec3 {
    let t = theta_degrees.to_radians();
    Vec3::new(t.sin() as f32, 0.0, t.cos() as f32)
}

/// Smith Λ for isotropic GGX in f64, written from Heitz 2014 eq. 72 independently of the crate.
fn lambda(alpha: f64, cos: f64) -> f64 {
    let tan2 = (1.0 - cos * cos).max(0.0) / (cos * cos);
    ((1.0 + alpha * alpha * tan2).sqrt() - 1.0) / 2.0
}

/// The white-furnace albedo `E(θ_o) = ∫ f cos θ_i dω_i` of isotropic GGX with F = 1, by the
/// substitution `s = tan²θ_h/(α² + tan²θ_h)`, under which `D(h) cos θ_h dω_h = ds dφ/2π`:
/// `E = ∫∫ G2(wo, wi) (wo·h)/(wo_z cos θ_h) ds dφ/2π` over `wi_z > 0`, midpoint rule, f64.
fn furnace_albedo(alpha: f64, theta_o: f64, height_correlated: bool) -> f64 {
    let t = theta_o.to_radians();
    let wo = [t.sin(), 0.0, t.cos()];
    let n = 2400;
    let mut sum = 0.0;
    for i in 0..n {
        let s = (i as f64 + 0.5) / n as f64;
        let tan2 = alpha * alpha * s / (1.0 - s);
        let cos_h = 1.0 / (1.0 + tan2).sqrt();
        let sin_h = (tan2 / (1.0 + tan2)).sqrt();
        for j in 0..n {
            let phi = std::f64::consts::TAU * (j as f64 + 0.5) / n as f64;
            let h = [sin_h * phi.cos(), sin_h * phi.sin(), cos_h];
            let cos_oh = wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2];
            if cos_oh <= 0.0 {
                continue;
            }
            let wi_z = 2.0 * cos_oh * h[2] - wo[2];
            if wi_z <= 0.0 {
                continue;
            }
            let (lo, li) = (lambda(alpha, wo[2]), lambda(alpha, wi_z));
            let g2 = if height_correlated {
                1.0 / (1.0 + lo + li)
            } else {
                1.0 / ((1.0 + lo) * (1.0 + li))
            };
            sum += g2 * cos_oh / (wo[2] * cos_h);
        }
    }
    sum / (n * n) as f64
}

/// Mean and standard error of `value · cos / pdf` over `count` samples.
fn monte_carlo_albedo(
    brdf: &RoughConductor,
    wo: Vec3,
    n: Vec3,
    seed: u64,
    count: usize,
) -> (f64, f64) {
    let at = brdf.at(wo, n).unwrap();
    let mut rng = Pcg32::new(seed, 3);
    let (mut sum, mut sum2) = (0.0f64, 0.0f64);
    for _ in 0..count {
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        let w = at.sample(u).map_or(0.0, |s| s.weight().x as f64);
        sum += w;
        sum2 += w * w;
    }
    let mean = sum / count as f64;
    let variance = (sum2 / count as f64 - mean * mean).max(0.0);
    (mean, (variance / count as f64).sqrt())
}

#[test]
fn white_furnace_albedo_is_at_most_one_and_matches_the_independent_quadrature() {
    let mut previous_loss_at_normal = 0.0;
    for (k, &alpha) in [0.1f32, 0.3, 0.6, 1.0].iter().enumerate() {
        let brdf = RoughConductor::new(alpha, alpha, Vec3::ONE, Fresnel::Off).unwrap();
        for (j, &theta) in [0.0f64, 30.0, 60.0, 80.0].iter().enumerate() {
            let reference = furnace_albedo(alpha as f64, theta, false);
            let (mean, error) =
                monte_carlo_albedo(&brdf, unit(theta), Vec3::Z, (k * 10 + j) as u64, 200_000);
            assert!(
                mean <= 1.0 && reference <= 1.0,
                "α = {alpha}, θ = {theta}: {mean}, {reference}"
            );
            assert!(
                (mean - reference).abs() <= 4.0 * error + 2e-4,
                "α = {alpha}, θ = {theta}°: Monte Carlo {mean} ± {error}, quadrature {reference}"
            );
            if std::env::var_os("FURNACE_VERBOSE").is_some() {
                eprintln!(
                    "α = {alpha}, θ_o = {theta}°: E = {reference:.5} (Monte Carlo {mean:.5} ± {error:.5})"
                );
            }
            if theta == 0.0 {
                // Single scattering loses energy to the masked light, more the rougher the
                // surface.
                assert!(1.0 - reference >= previous_loss_at_normal, "α = {alpha}");
                previous_loss_at_normal = 1.0 - reference;
            }
        }
    }
    // The known shape of the curve at normal incidence: about the fraction
    // α²/(1 + α²) of the normals that reflect below the horizon is lost, plus masking: 1.2 %
    // for α = 0.1, 69 % for α = 1 (separable Smith).
    let smooth = 1.0 - furnace_albedo(0.1, 0.0, false);
    assert!((0.0099..0.02).contains(&smooth), "{smooth}");
    let rough = 1.0 - furnace_albedo(1.0, 0.0, false);
    assert!((0.6..0.75).contains(&rough), "{rough}");
}

#[test]
fn height_correlated_masking_reflects_more_and_matches_its_quadrature() {
    let brdf = RoughConductor::new(0.5, 0.5, Vec3::ONE, Fresnel::Off)
        .unwrap()
        .with_masking(Masking::HeightCorrelated);
    let reference = furnace_albedo(0.5, 70.0, true);
    let (mean, error) = monte_carlo_albedo(&brdf, unit(70.0), Vec3::Z, 99, 200_000);
    assert!(
        (mean - reference).abs() <= 4.0 * error + 2e-4,
        "{mean} ± {error} vs {reference}"
    );
    assert!(reference > furnace_albedo(0.5, 70.0, false));
}

#[test]
fn bounded_and_full_vndf_sampling_estimate_the_same_albedo_and_bounded_has_less_variance() {
    // At a grazing view the bounded VNDF wastes fewer samples below the horizon.
    let full = RoughConductor::new(0.6, 0.6, Vec3::ONE, Fresnel::Off)
        .unwrap()
        .with_normal_sampling(NormalSampling::Visible);
    let bounded = full.with_normal_sampling(NormalSampling::Bounded);
    let wo = unit(80.0);
    let (m_full, e_full) = monte_carlo_albedo(&full, wo, Vec3::Z, 7, 200_000);
    let (m_bounded, e_bounded) = monte_carlo_albedo(&bounded, wo, Vec3::Z, 8, 200_000);
    let combined = (e_full * e_full + e_bounded * e_bounded).sqrt();
    assert!(
        (m_full - m_bounded).abs() <= 4.0 * combined,
        "{m_full} vs {m_bounded}"
    );
    assert!(
        e_bounded < e_full,
        "standard errors: bounded {e_bounded}, full {e_full}"
    );
}

#[test]
fn sample_pdf_and_eval_agree_bit_for_bit_in_any_frame() {
    let mut rng = Pcg32::new(11, 5);
    let brdfs = [
        RoughConductor::new(0.05, 0.4, Vec3::new(0.95, 0.64, 0.54), Fresnel::Off).unwrap(),
        RoughConductor::new(
            0.3,
            0.3,
            Vec3::splat(0.9),
            Fresnel::Schlick {
                f0: Vec3::new(0.9, 0.6, 0.3),
            },
        )
        .unwrap(),
        RoughConductor::new(
            1.0,
            1.0,
            Vec3::ONE,
            Fresnel::Conductor {
                eta: Vec3::new(0.2, 0.9, 1.1),
                k: Vec3::new(3.9, 2.4, 2.2),
            },
        )
        .unwrap()
        .with_normal_sampling(NormalSampling::Visible),
    ];
    let mut returned = 0;
    for brdf in brdfs {
        for _ in 0..20_000 {
            let n = Vec3::new(
                rng.next_f32() - 0.5,
                rng.next_f32() - 0.5,
                rng.next_f32() - 0.5,
            );
            let frame = Frame::from_normal(n);
            let wo = frame.to_world(Vec3::new(
                rng.next_f32() - 0.5,
                rng.next_f32() - 0.5,
                rng.next_f32(),
            ));
            let Some(at) = brdf.at(wo, n) else { continue };
            let Some(s) = at.sample(Vec2::new(rng.next_f32(), rng.next_f32())) else {
                continue;
            };
            returned += 1;
            assert_eq!(s.pdf, at.pdf(s.wi));
            assert_eq!(s.value, at.eval(s.wi));
            assert!(s.pdf > 0.0 && s.pdf.is_finite() && s.cos_theta > 0.0);
            assert!(s.value.is_finite() && s.value.min_element() >= 0.0);
            assert!(
                s.weight().max_element() <= 1.0 + 1e-4,
                "weight {}",
                s.weight()
            );
        }
    }
    assert!(returned > 40_000, "{returned}");
}

#[test]
fn below_the_surface_nothing_is_reflected() {
    let brdf = RoughConductor::new(0.3, 0.3, Vec3::ONE, Fresnel::Off).unwrap();
    assert!(brdf.at(-Vec3::Z, Vec3::Z).is_none());
    assert!(brdf.at(Vec3::X, Vec3::Z).is_none());
    assert!(brdf.at(Vec3::Z, Vec3::ZERO).is_none());
    assert!(brdf.at(Vec3::NAN, Vec3::Z).is_none());
    let at = brdf.at(unit(30.0), Vec3::Z).unwrap();
    assert_eq!(at.eval(-Vec3::Z), Vec3::ZERO);
    assert_eq!(at.pdf(Vec3::new(1.0, 0.0, -0.01)), 0.0);
    assert_eq!(at.eval(Vec3::NAN), Vec3::ZERO);
}

#[test]
fn conductor_fresnel_has_its_normal_incidence_closed_form_and_is_one_at_grazing() {
    let eta = Vec3::new(0.27, 0.68, 1.35);
    let k = Vec3::new(3.6, 2.6, 1.9);
    let f = Fresnel::Conductor { eta, k };
    let expected = ((eta - 1.0) * (eta - 1.0) + k * k) / ((eta + 1.0) * (eta + 1.0) + k * k);
    assert!((f.reflectance(1.0) - expected).abs().max_element() < 1e-5);
    assert!((f.reflectance(0.0) - Vec3::ONE).abs().max_element() < 1e-5);
    let schlick = Fresnel::Schlick { f0: expected };
    assert!((schlick.reflectance(1.0) - expected).abs().max_element() < 1e-6);
    assert_eq!(schlick.reflectance(0.0), Vec3::ONE);
    for c in [f32::NAN, -1.0, 2.0, 0.5] {
        assert!(f.reflectance(c).is_finite() && schlick.reflectance(c).is_finite());
    }
}

#[test]
fn constructor_errors_name_the_argument_and_channel() {
    use vzorek::Error;
    assert!(matches!(
        RoughConductor::new(0.0, 0.1, Vec3::ONE, Fresnel::Off),
        Err(Error::OutOfRange {
            what: "alpha",
            index: 0,
            ..
        })
    ));
    assert!(matches!(
        RoughConductor::new(0.1, 0.1, Vec3::new(1.0, f32::NAN, 1.0), Fresnel::Off),
        Err(Error::OutOfRange {
            what: "reflectance",
            index: 1,
            ..
        })
    ));
    assert!(matches!(
        RoughConductor::new(
            0.1,
            0.1,
            Vec3::ONE,
            Fresnel::Schlick {
                f0: Vec3::new(0.5, 0.5, 1.5)
            }
        ),
        Err(Error::OutOfRange {
            what: "f0",
            index: 2,
            ..
        })
    ));
    assert!(matches!(
        RoughConductor::new(
            0.1,
            0.1,
            Vec3::ONE,
            Fresnel::Conductor {
                eta: Vec3::ZERO,
                k: Vec3::ONE
            }
        ),
        Err(Error::OutOfRange {
            what: "eta",
            index: 0,
            ..
        })
    ));
    assert!(matches!(
        RoughConductor::new(
            0.1,
            0.1,
            Vec3::ONE,
            Fresnel::Conductor {
                eta: Vec3::ONE,
                k: Vec3::splat(f32::INFINITY)
            }
        ),
        Err(Error::NonFinite {
            what: "k",
            index: 0,
            ..
        })
    ));
}

//! `Phong::new` validation, reciprocity, and totality: no panic, no NaN, results in their
//! domain for every input (special floats, wo below the surface, wo = ±n, normals off unit
//! length, exponents 0 to 10⁷, ρ_s = 0, ρ_d = 0, black).

use glam::{Vec2, Vec3};
use vzorek::brdf::{Component, Phong, Selection};
use vzorek::rng::Pcg32;
use vzorek::{Error, ONE_MINUS_EPSILON};

const STRATEGIES: [Selection; 3] = [
    Selection::Reflectance,
    Selection::ReflectanceWithAbsorption,
    Selection::Value,
];

#[test]
fn new_names_the_channel_and_the_argument_that_is_wrong() {
    let ok = Vec3::splat(0.25);
    for (index, bad) in [
        (0usize, -0.1f32),
        (1, 1.5),
        (2, f32::NAN),
        (1, f32::INFINITY),
    ] {
        let mut v = ok;
        v[index] = bad;
        let d = Phong::new(v, ok, 1.0).unwrap_err();
        assert!(
            matches!(d, Error::OutOfRange { what: "diffuse", index: i, min: 0.0, max: 1.0, .. } if i == index),
            "{d:?}"
        );
        let s = Phong::new(ok, v, 1.0).unwrap_err();
        assert!(
            matches!(s, Error::OutOfRange { what: "specular", index: i, .. } if i == index),
            "{s:?}"
        );
    }
    assert_eq!(
        Phong::new(Vec3::new(0.1, 0.2, 0.9), Vec3::new(0.1, 0.2, 0.2), 3.0),
        Err(Error::EnergyNotConserved {
            channel: 2,
            diffuse: 0.9,
            specular: 0.2
        })
    );
    assert!(matches!(
        Phong::new(ok, ok, f32::NAN),
        Err(Error::NonFinite {
            what: "exponent",
            ..
        })
    ));
    assert!(matches!(
        Phong::new(ok, ok, f32::INFINITY),
        Err(Error::NonFinite {
            what: "exponent",
            ..
        })
    ));
    assert!(matches!(
        Phong::new(ok, ok, -1.0),
        Err(Error::Negative {
            what: "exponent",
            ..
        })
    ));
    assert!(matches!(
        Phong::new(ok, ok, 2.0e7),
        Err(Error::OutOfRange {
            what: "exponent",
            ..
        })
    ));
    for exponent in [0.0, 1.0e6, 1.0e7] {
        assert!(Phong::new(Vec3::ONE, Vec3::ZERO, exponent).is_ok());
        assert!(Phong::new(Vec3::ZERO, Vec3::ONE, exponent).is_ok());
    }
    let message = Phong::new(Vec3::new(0.7, 0.0, 0.0), Vec3::new(0.4, 0.0, 0.0), 1.0)
        .unwrap_err()
        .to_string();
    assert!(message.contains("channel 0"), "{message}");
}

fn random_direction(rng: &mut Pcg32) -> Vec3 {
    let z = 2.0 * rng.next_f32() - 1.0;
    let phi = core::f32::consts::TAU * rng.next_f32();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

#[test]
fn eval_is_reciprocal_bit_for_bit() {
    let mut rng = Pcg32::new(4, 1);
    for exponent in [0.0, 1.0, 10.0, 1000.0, 1.0e6] {
        let p = Phong::new(Vec3::new(0.3, 0.2, 0.1), Vec3::new(0.5, 0.6, 0.7), exponent).unwrap();
        for _ in 0..20_000 {
            let n = random_direction(&mut rng);
            let (wo, wi) = (random_direction(&mut rng), random_direction(&mut rng));
            assert_eq!(
                p.eval(wo, wi, n),
                p.eval(wi, wo, n),
                "n = {exponent}, {wo} {wi} {n}"
            );
        }
        // Near the mirror configuration, where a sharp lobe is non-zero.
        for _ in 0..20_000 {
            let n = Vec3::Z;
            let wo = random_direction(&mut rng);
            let mirror = Vec3::new(-wo.x, -wo.y, wo.z);
            let wi = (mirror + 1e-3 * random_direction(&mut rng)).normalize();
            assert_eq!(p.eval(wo, wi, n), p.eval(wi, wo, n));
        }
    }
}

#[test]
fn components_sum_to_the_brdf_and_the_value_mixture_covers_its_support() {
    let mut rng = Pcg32::new(8, 2);
    let p = Phong::new(Vec3::new(0.4, 0.0, 0.2), Vec3::new(0.0, 0.5, 0.3), 30.0).unwrap();
    for _ in 0..20_000 {
        let n = random_direction(&mut rng);
        let (wo, wi) = (random_direction(&mut rng), random_direction(&mut rng));
        let f = p.eval(wo, wi, n);
        let sum = p.eval_component(Component::Diffuse, wo, wi, n)
            + p.eval_component(Component::Glossy, wo, wi, n);
        assert_eq!(f, sum);
        if f.max_element() > 0.0 {
            for selection in STRATEGIES {
                assert!(
                    p.pdf(wo, wi, n, selection) > 0.0,
                    "{selection:?}: f > 0 where pdf = 0"
                );
            }
        }
    }
}

fn materials() -> Vec<Phong> {
    let new = |d: f32, s: f32, n: f32| Phong::new(Vec3::splat(d), Vec3::splat(s), n).unwrap();
    vec![
        new(0.5, 0.5, 0.0),
        new(0.3, 0.6, 1.0e6),
        new(0.2, 0.2, 1.0e7),
        new(0.8, 0.0, 10.0),
        new(0.0, 0.9, 10.0),
        new(0.0, 0.0, 5.0),
        new(1.0, 0.0, 0.0),
        new(0.0, 1.0, 1.0e7),
        Phong::new(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0), 3.0).unwrap(),
    ]
}

fn special_floats() -> [f32; 12] {
    [
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        0.0,
        -0.0,
        f32::MIN_POSITIVE / 4.0, // subnormal
        1e-30,
        0.5,
        ONE_MINUS_EPSILON,
        1.0,
        1.5,
        -1.0,
    ]
}

fn special_directions() -> Vec<Vec3> {
    let grazing = Vec3::new(1.0, 0.0, 1e-7).normalize();
    vec![
        Vec3::Z,
        -Vec3::Z,
        Vec3::X,
        grazing,
        Vec3::new(0.0, 0.6, 0.8),
        Vec3::new(0.0, 0.6, -0.8),
        Vec3::Z * 1.00004,
        Vec3::Z * 0.9,
        Vec3::new(1e-20, 1e-20, 1e-20),
        Vec3::new(1e30, 0.0, 1e30),
        Vec3::ZERO,
        Vec3::NAN,
        Vec3::new(f32::INFINITY, 0.0, 1.0),
        Vec3::new(f32::MIN_POSITIVE / 8.0, 0.0, 0.0),
        Vec3::new(3.0e-4, 0.0, 1.0).normalize(), // wo near n
    ]
}

fn assert_valid_sample(p: &Phong, wo: Vec3, n: Vec3, u_select: f32, u: Vec2, selection: Selection) {
    let Some(s) = p.sample(wo, n, u_select, u, selection) else {
        return;
    };
    let context = format!("{p:?} wo={wo} n={n} u_select={u_select} u={u} {selection:?}: {s:?}");
    assert!((s.wi.length() - 1.0).abs() < 1e-5, "{context}");
    assert!(s.cos_theta > 0.0 && s.cos_theta <= 1.0 + 1e-5, "{context}");
    assert!(s.pdf > 0.0 && s.pdf.is_finite(), "{context}");
    assert!(
        s.value.is_finite() && s.value.min_element() >= 0.0,
        "{context}"
    );
    assert!(s.weight().is_finite(), "{context}");
    assert!(
        n.is_finite() && wo.is_finite(),
        "a sample from a degenerate input: {context}"
    );
}

#[test]
fn every_call_is_total_for_special_inputs() {
    let floats = special_floats();
    let directions = special_directions();
    for p in materials() {
        for &wo in &directions {
            for &n in &directions {
                let albedo = p.albedo(wo, n);
                assert!(
                    albedo.is_finite()
                        && albedo.max_element() <= 1.0
                        && albedo.min_element() >= 0.0
                );
                for &wi in &directions {
                    assert!(p.eval(wo, wi, n).is_finite());
                    for selection in STRATEGIES {
                        let pdf = p.pdf(wo, wi, n, selection);
                        assert!(pdf.is_finite() && pdf >= 0.0, "{wo} {wi} {n}: {pdf}");
                    }
                }
                for &u_select in &floats {
                    for (&ux, &uy) in floats.iter().zip(floats.iter().rev()) {
                        for selection in STRATEGIES {
                            assert_valid_sample(&p, wo, n, u_select, Vec2::new(ux, uy), selection);
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn sampling_returns_nothing_for_wo_below_the_surface_or_a_black_material() {
    let p = Phong::new(Vec3::splat(0.5), Vec3::splat(0.5), 10.0).unwrap();
    let black = Phong::new(Vec3::ZERO, Vec3::ZERO, 10.0).unwrap();
    for selection in STRATEGIES {
        for wo in [-Vec3::Z, Vec3::X, Vec3::new(0.3, 0.0, -0.1)] {
            assert!(
                p.sample(wo, Vec3::Z, 0.3, Vec2::splat(0.4), selection)
                    .is_none()
            );
            assert_eq!(p.albedo(wo, Vec3::Z), Vec3::ZERO);
        }
        assert!(
            black
                .sample(Vec3::Z, Vec3::Z, 0.3, Vec2::splat(0.4), selection)
                .is_none()
        );
    }
}

#[test]
fn random_samples_keep_their_invariants_and_their_pdf() {
    let mut rng = Pcg32::new(12, 7);
    for p in materials() {
        for _ in 0..20_000 {
            let n = random_direction(&mut rng) * (1.0 + 4e-5 * (rng.next_f32() - 0.5));
            let wo = random_direction(&mut rng);
            let (u_select, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
            for selection in STRATEGIES {
                assert_valid_sample(&p, wo, n, u_select, u, selection);
                if let Some(s) = p.sample(wo, n, u_select, u, selection) {
                    assert_eq!(s.value, p.eval(wo, s.wi, n));
                    if selection != Selection::Value {
                        assert_eq!(s.pdf, p.pdf(wo, s.wi, n, selection));
                    }
                }
            }
        }
    }
}

#[test]
fn value_selection_of_a_grey_material_estimates_the_sum_of_both_components() {
    // Documented in `Selection::Value`: value · cos / pdf = ρ_d + ρ_s (n+2)/(n+1) cos θ(X_s)
    // in every channel, where X_s is the glossy candidate drawn from the same u.
    let (d, s, exponent) = (0.35f32, 0.55f32, 12.0f32);
    let p = Phong::new(Vec3::splat(d), Vec3::splat(s), exponent).unwrap();
    let mut rng = Pcg32::new(21, 4);
    for _ in 0..20_000 {
        let wo = random_direction(&mut rng);
        let (u_select, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
        let Some(sample) = p.sample(wo, Vec3::Z, u_select, u, Selection::Value) else {
            assert!(wo.z <= 0.0);
            continue;
        };
        let glossy_cos = p
            .sample_component(Component::Glossy, wo, Vec3::Z, u)
            .map_or(0.0, |w| w.z);
        let expected = d + s * (exponent + 2.0) / (exponent + 1.0) * glossy_cos;
        let w = sample.weight();
        assert!(
            (w - Vec3::splat(expected)).abs().max_element() < 2e-5 * expected.max(1.0),
            "{w} vs {expected}"
        );
    }
}

/// `absorbs()` is `max ρ_d + max ρ_s < 1` over the channels (the largest reflectances may sit in
/// different channels, so the sum can pass 1 while every channel conserves energy); a sum of
/// exactly 1 does not absorb.
#[test]
fn absorbs_exactly_when_the_largest_reflectances_sum_below_one() {
    for (diffuse, specular, absorbs) in [
        (Vec3::splat(0.5), Vec3::splat(0.5), false),
        (Vec3::splat(0.6), Vec3::splat(0.4), false),
        (Vec3::new(0.9, 0.0, 0.0), Vec3::new(0.0, 0.9, 0.0), false),
        (Vec3::new(1.0, 0.0, 0.0), Vec3::ZERO, false),
        (Vec3::splat(0.3), Vec3::splat(0.3), true),
        (Vec3::new(0.2, 0.7, 0.1), Vec3::new(0.25, 0.1, 0.2), true),
        (Vec3::ZERO, Vec3::ZERO, true),
    ] {
        let phong = Phong::new(diffuse, specular, 10.0).unwrap();
        assert_eq!(phong.absorbs(), absorbs, "ρ_d {diffuse}, ρ_s {specular}");
    }
}

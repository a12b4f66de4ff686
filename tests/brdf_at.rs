//! The bound shape of the BRDFs (issue #14): `Phong`'s free functions are exact forwards to
//! `Phong::at(wo, n)`, a `PhongAt` answers bit for bit what the free functions did, the
//! Lambertian's sample has weight ρ and its `pdf`/`eval` agree with the sample, and
//! `face_forward` makes a one-sided BRDF two-sided. Deterministic: no statistics here (the
//! selection strategies' unbiasedness is `tests/brdf_unbiased.rs`, the χ² `tests/brdf_chi2.rs`).

use glam::{Vec2, Vec3};
use vzorek::brdf::{Component, Lambertian, Phong, Selection};
use vzorek::frame::{Frame, face_forward};
use vzorek::rng::Pcg32;

const SELECTIONS: [Selection; 3] = [
    Selection::Reflectance,
    Selection::ReflectanceWithAbsorption,
    Selection::Value,
];

fn random_direction(rng: &mut Pcg32) -> Vec3 {
    vzorek::warp::sample_uniform_sphere(Vec2::new(rng.next_f32(), rng.next_f32()))
}

#[test]
fn phong_free_functions_equal_the_bound_ones() {
    let phong = Phong::new(Vec3::new(0.3, 0.2, 0.1), Vec3::new(0.5, 0.6, 0.4), 37.0).unwrap();
    let mut rng = Pcg32::new(14, 1);
    let mut bound = 0;
    for _ in 0..20_000 {
        let (wo, wi) = (random_direction(&mut rng), random_direction(&mut rng));
        let n = random_direction(&mut rng) * (0.5 + rng.next_f32());
        let (u_select, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
        let Some(at) = phong.at(wo, n) else {
            assert!(wo.dot(n) <= 0.0);
            assert_eq!(phong.eval(wo, wi, n), Vec3::ZERO);
            assert_eq!(
                phong.sample(wo, n, u_select, u, Selection::Reflectance),
                None
            );
            continue;
        };
        bound += 1;
        assert_eq!(phong.eval(wo, wi, n), at.eval(wi));
        assert_eq!(phong.albedo(wo, n), at.albedo());
        for selection in SELECTIONS {
            assert_eq!(phong.pdf(wo, wi, n, selection), at.pdf(wi, selection));
            assert_eq!(
                phong.sample(wo, n, u_select, u, selection),
                at.sample(u_select, u, selection)
            );
        }
        for component in [Component::Diffuse, Component::Glossy] {
            assert_eq!(
                phong.eval_component(component, wo, wi, n),
                at.eval_component(component, wi)
            );
            assert_eq!(
                phong.pdf_component(component, wo, wi, n),
                at.pdf_component(component, wi)
            );
            assert_eq!(
                phong.sample_component(component, wo, n, u),
                at.sample_component(component, u)
            );
        }
        assert_eq!(
            at.eval(wi),
            at.eval_component(Component::Diffuse, wi) + at.eval_component(Component::Glossy, wi)
        );
        if let Some(s) = at.sample(u_select, u, Selection::Reflectance) {
            assert_eq!(s.value, at.eval(s.wi));
            assert_eq!(s.density(), Some(at.pdf(s.wi, Selection::Reflectance)));
        }
    }
    assert!(bound > 9_000, "{bound}");
}

#[test]
fn lambertian_weight_is_the_albedo_and_pdf_matches_the_sample() {
    let albedo = Vec3::new(0.7, 0.25, 0.0);
    let lambertian = Lambertian::new(albedo).unwrap();
    let mut rng = Pcg32::new(14, 2);
    for _ in 0..20_000 {
        let n = random_direction(&mut rng);
        let wo = Frame::from_normal(n).to_world(vzorek::warp::sample_uniform_hemisphere(
            Vec2::new(rng.next_f32(), rng.next_f32()),
        ));
        let at = lambertian.at(wo, n).expect("wo is above");
        let s = at
            .sample(Vec2::new(rng.next_f32(), rng.next_f32()))
            .unwrap();
        assert!(s.wi.dot(n) > 0.0 && s.cos_theta > 0.0);
        assert!(
            (s.weight() - albedo).abs().max_element() < 2e-6,
            "{}",
            s.weight()
        );
        assert_eq!(s.pdf, at.pdf(s.wi));
        assert_eq!(s.value, at.eval(s.wi));
        assert!((s.pdf - s.cos_theta / core::f32::consts::PI).abs() < 1e-6);
        assert_eq!(at.eval(-s.wi), Vec3::ZERO);
        assert_eq!(at.pdf(-s.wi), 0.0);
        // Phong with ρ_s = 0 is the same BRDF.
        let phong = Phong::new(albedo, Vec3::ZERO, 1.0).unwrap();
        assert!(
            (phong.eval(wo, s.wi, n) - at.eval(s.wi))
                .abs()
                .max_element()
                < 1e-7
        );
        // One-sided, made two-sided by face_forward.
        assert!(lambertian.at(-wo, n).is_none());
        assert!(lambertian.at(-wo, face_forward(n, -wo)).is_some());
    }
    assert!(
        Lambertian::new(Vec3::ZERO)
            .unwrap()
            .at(Vec3::Z, Vec3::Z)
            .unwrap()
            .sample(Vec2::splat(0.5))
            .is_none()
    );
}

#[test]
fn lambertian_rejects_bad_albedo_and_survives_special_inputs() {
    for bad in [
        Vec3::new(-0.1, 0.0, 0.0),
        Vec3::new(0.0, 0.0, 1.5),
        Vec3::new(0.0, f32::NAN, 0.0),
    ] {
        assert!(matches!(
            Lambertian::new(bad),
            Err(vzorek::Error::OutOfRange { what: "albedo", .. })
        ));
    }
    let lambertian = Lambertian::new(Vec3::splat(0.5)).unwrap();
    let specials = [
        Vec3::NAN,
        Vec3::INFINITY,
        Vec3::ZERO,
        Vec3::splat(1e-30),
        Vec3::new(f32::MAX, 1.0, 0.0),
        Vec3::Z,
        -Vec3::Z,
    ];
    for n in specials {
        for wo in specials {
            let Some(at) = lambertian.at(wo, n) else {
                continue;
            };
            for wi in specials {
                assert!(at.eval(wi).is_finite() && at.pdf(wi).is_finite());
            }
            for u in [Vec2::NAN, Vec2::splat(-1.0), Vec2::splat(2.0)] {
                if let Some(s) = at.sample(u) {
                    assert!(s.weight().is_finite() && s.pdf > 0.0);
                }
            }
        }
    }
}

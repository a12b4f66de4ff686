//! Samplers, the Phong BRDF and the continuous samplers fed special values: sampler outputs
//! stay in [0, 1) for any pixel, index, seed and dimension; `Phong::sample` returns a unit
//! direction above the surface with a finite positive pdf (or `None`) for any wo, n, u;
//! `CdfInversion` and `RejectionSampler` stay in [a, b].

mod support;

use glam::{UVec2, Vec2, Vec3};
use proptest::prelude::*;
use support::{
    SPECIAL_F32, SPECIAL_U32, any_f32, any_vec2, assert_unit_interval, assert_unit_length, config,
    special_vec2s, special_vec3s,
};
use vzorek::brdf::{Phong, Selection};
use vzorek::continuous::{CdfInversion, RejectionSampler};
use vzorek::rng::Pcg32;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Sampler, Sobol, Stratified,
};

const SEEDS: [u64; 4] = [0, 1, u64::MAX, 0x8000_0000_0000_0000];

fn samplers(spp: u32, seed: u64) -> Vec<Box<dyn Sampler>> {
    let mut all: Vec<Box<dyn Sampler>> = Vec::new();
    if let Ok(s) = Independent::new(spp, seed) {
        all.push(Box::new(s));
    }
    if let Ok(s) = Stratified::new(spp, seed) {
        all.push(Box::new(s));
    }
    if let Ok(s) = LatinHypercube::new(spp, seed) {
        all.push(Box::new(s));
    }
    if let Ok(s) = Halton::new(spp, seed) {
        all.push(Box::new(s));
        all.push(Box::new(s.with_scramble(HaltonScramble::Owen)));
        all.push(Box::new(s.with_scramble(HaltonScramble::None)));
    }
    if let Ok(s) = Hammersley::new(spp, seed) {
        all.push(Box::new(s));
    }
    if let Ok(s) = Sobol::new(spp, seed) {
        all.push(Box::new(s));
    }
    all
}

#[test]
fn samplers_stay_in_the_unit_interval_for_special_pixels_indices_and_seeds() {
    // Under Miri: fewer dimensions, sample counts, seeds and special values.
    let (dimensions, specials) = if cfg!(miri) {
        (2, 3)
    } else {
        (64, SPECIAL_U32.len())
    };
    let counts: &[u32] = if cfg!(miri) {
        &[1, u32::MAX]
    } else {
        &[1, 2, 3, 16, 1000, u32::MAX]
    };
    for &spp in counts {
        for seed in SEEDS
            .into_iter()
            .take(if cfg!(miri) { 2 } else { SEEDS.len() })
        {
            for mut sampler in samplers(spp, seed) {
                for &x in &SPECIAL_U32[SPECIAL_U32.len() - specials..] {
                    for &index in &SPECIAL_U32[..specials] {
                        sampler.start_pixel_sample(UVec2::new(x, x.wrapping_mul(3)), index);
                        for _ in 0..dimensions {
                            assert_unit_interval(sampler.next_1d(), "next_1d");
                            let p = sampler.next_2d();
                            assert_unit_interval(p.x, "next_2d.x");
                            assert_unit_interval(p.y, "next_2d.y");
                            let q = sampler.next_4d();
                            for c in q.to_array() {
                                assert_unit_interval(c, "next_4d");
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn samplers_reject_zero_samples_per_pixel() {
    for seed in SEEDS {
        assert!(Independent::new(0, seed).is_err());
        assert!(Stratified::new(0, seed).is_err());
        assert!(LatinHypercube::new(0, seed).is_err());
        assert!(Halton::new(0, seed).is_err());
        assert!(Hammersley::new(0, seed).is_err());
        assert!(Sobol::new(0, seed).is_err());
    }
}

fn materials() -> Vec<Phong> {
    let colours = [
        Vec3::ZERO,
        Vec3::splat(0.5),
        Vec3::ONE,
        Vec3::new(1.0, 0.0, 0.0),
    ];
    let mut all = Vec::new();
    for d in colours {
        for s in colours {
            for n in [0.0, 1.0, 1.0e3, 1.0e7] {
                if let Ok(p) = Phong::new(d, s, n) {
                    all.push(p);
                }
            }
        }
    }
    all
}

fn check_brdf_sample(p: &Phong, wo: Vec3, n: Vec3, u_select: f32, u: Vec2, selection: Selection) {
    let density = p.pdf(wo, n, n, selection);
    assert!(density.is_finite() && density >= 0.0, "pdf {density}");
    let eval = p.eval(wo, n, n);
    assert!(eval.is_finite() && eval.min_element() >= 0.0, "eval {eval}");
    let Some(s) = p.sample(wo, n, u_select, u, selection) else {
        return;
    };
    assert_unit_length(s.wi, 1e-5, "wi");
    assert!(
        s.cos_theta > 0.0 && s.pdf.is_finite() && s.pdf > 0.0,
        "{s:?}"
    );
    assert!(s.value.is_finite() && s.value.min_element() >= 0.0, "{s:?}");
    assert!(
        s.weight().is_finite(),
        "{s:?} for {wo}, {n}, {u_select}, {u}"
    );
}

#[test]
fn phong_sample_is_total_for_every_special_direction_and_sample() {
    let selections = [
        Selection::Reflectance,
        Selection::ReflectanceWithAbsorption,
        Selection::Value,
    ];
    let materials = materials();
    let normals = [
        Vec3::Z,
        -Vec3::Z,
        Vec3::new(0.0, 0.6, 0.8),
        Vec3::new(0.0, 0.0, 1.0 + 1e-4),
    ];
    // Every special direction as wo (and as n against +z), every special u.
    // Under Miri, a sample of the grid (about a hundred calls in all).
    let (w_step, m_step, u_step) = if cfg!(miri) { (191, 17, 67) } else { (1, 1, 1) };
    for w in special_vec3s().step_by(w_step) {
        for (k, p) in materials.iter().enumerate().step_by(m_step) {
            let selection = selections[k % 3];
            for n in normals {
                check_brdf_sample(p, w, n, 0.3, Vec2::new(0.2, 0.7), selection);
            }
            check_brdf_sample(
                p,
                Vec3::new(0.0, 0.6, 0.8),
                w,
                0.7,
                Vec2::new(0.4, 0.1),
                selection,
            );
        }
    }
    for u in special_vec2s().step_by(u_step) {
        for p in materials.iter().step_by(m_step) {
            for selection in selections {
                for &u_select in &SPECIAL_F32[..if cfg!(miri) { 2 } else { SPECIAL_F32.len() }] {
                    check_brdf_sample(p, Vec3::new(0.0, 0.6, 0.8), Vec3::Z, u_select, u, selection);
                }
            }
        }
    }
}

#[test]
fn phong_new_rejects_every_special_bad_parameter() {
    for &x in &SPECIAL_F32 {
        let valid = (0.0..=1.0).contains(&x);
        assert_eq!(
            Phong::new(Vec3::splat(x), Vec3::ZERO, 1.0).is_ok(),
            valid,
            "ρ_d = {x}"
        );
        assert_eq!(
            Phong::new(Vec3::ZERO, Vec3::new(0.0, x, 0.0), 1.0).is_ok(),
            valid,
            "ρ_s = {x}"
        );
        let exponent_ok = (0.0..=1.0e7).contains(&x);
        assert_eq!(
            Phong::new(Vec3::ZERO, Vec3::ZERO, x).is_ok(),
            exponent_ok,
            "n = {x}"
        );
    }
    assert!(Phong::new(Vec3::splat(0.6), Vec3::splat(0.5), 1.0).is_err());
}

#[test]
fn cdf_inversion_and_rejection_stay_in_their_interval_for_every_special_u() {
    let inversion = CdfInversion::new(-2.0, 3.0).unwrap();
    let cdf = |x: f64| ((x + 2.0) / 5.0).powi(3);
    let pdf = |x: f64| 3.0 * ((x + 2.0) / 5.0).powi(2) / 5.0;
    for &u in &SPECIAL_F32 {
        for (f, p) in [
            (&cdf as &dyn Fn(f64) -> f64, &pdf as &dyn Fn(f64) -> f64),
            (&|_| 1.0, &|_| 0.0),
            (&|_| f64::NAN, &|_| f64::NAN),
        ] {
            let s = inversion.sample(f64::from(u), f, p);
            assert!((-2.0..=3.0).contains(&s.x), "u = {u}: {s:?}");
        }
    }
    for (a, b) in [
        (f64::NAN, 1.0),
        (0.0, f64::INFINITY),
        (1.0, 1.0),
        (2.0, 1.0),
    ] {
        assert!(CdfInversion::new(a, b).is_err(), "[{a}, {b}]");
    }
    for &bad in &[f64::NAN, -1e-9, 1.0, f64::INFINITY] {
        assert!(inversion.with_tolerance(bad).is_err(), "tolerance {bad}");
    }
    let rejection = RejectionSampler::new(-1.0, 1.0, 2.0, 16).unwrap();
    let mut rng = Pcg32::new(5, 6);
    for &height in &SPECIAL_F32 {
        for _ in 0..support::count(256) {
            if let Some(s) = rejection.sample(&mut rng, |_| height) {
                assert!(
                    (-1.0..=1.0).contains(&s.x) && (1..=16).contains(&s.tries),
                    "{s:?}"
                );
            }
        }
    }
    for &x in &SPECIAL_F32 {
        let valid = x.is_finite() && x > 0.0;
        assert_eq!(
            RejectionSampler::new(0.0, 1.0, x, 4).is_ok(),
            valid,
            "bound {x}"
        );
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn phong_sample_pdf_matches_pdf_for_the_reflectance_strategies(
        wo in (any::<u32>(), any::<u32>()).prop_map(|(a, b)| vzorek::warp::sample_uniform_sphere(Vec2::new(vzorek::fixed::to_f32(a), vzorek::fixed::to_f32(b)))),
        u_select in any_f32(),
        u in any_vec2(),
        diffuse in 0.0f32..=0.5,
        specular in 0.0f32..=0.5,
        exponent in prop_oneof![Just(0.0f32), Just(1.0), Just(1e6), 0.0f32..1000.0],
    ) {
        let p = Phong::new(Vec3::splat(diffuse), Vec3::new(specular, specular * 0.5, 0.0), exponent).unwrap();
        for selection in [Selection::Reflectance, Selection::ReflectanceWithAbsorption] {
            if let Some(s) = p.sample(wo, Vec3::Z, u_select, u, selection) {
                prop_assert_eq!(p.pdf(wo, s.wi, Vec3::Z, selection), s.pdf);
                prop_assert!(s.weight().is_finite() && s.weight().min_element() >= 0.0);
            }
        }
    }
}

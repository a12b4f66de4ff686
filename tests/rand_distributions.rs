//! Feature `rand`: `rand::distr::Distribution` for the distributions and warps draws what
//! their `sample_bits` / warp functions give for the same generator words, and a
//! `Discrete1D` drawn through it follows its pmf (χ²).
#![cfg(feature = "rand")]

mod distribution_support;

use distribution_support::{chi2_p_value, log_normal_weights};
use glam::{UVec2, Vec2};
use rand::distr::Distribution;
use rand::{RngExt, SeedableRng};
use vzorek::distr::{CosineHemisphere, PhongLobe, UniformDisk, UniformHemisphere, UniformSphere};
use vzorek::distribution::{
    Discrete1D, Discrete2D, EnvMap, MITSUBA_TO_WORLD, PiecewiseConstant1D, PiecewiseConstant2D,
    PiecewiseLinear1D, PiecewiseLinear2D,
};
use vzorek::fixed::to_f32;
use vzorek::rng::Pcg32;
use vzorek::warp;

/// Significance level of the χ² test.
const ALPHA: f64 = 0.01;

/// χ² at α = 0.01 of 2¹⁸ draws (seed 61) of a 64-bin log-normal `Discrete1D` through
/// `Distribution::sample`, against its pmf; the same counts against the pmf of other weights
/// (a fixture) are rejected.
#[test]
fn discrete_draws_through_rand_follow_the_pmf() {
    let weights = log_normal_weights(64, 60);
    let d = Discrete1D::from_weights(&weights).unwrap();
    let samples = 1usize << 18;
    let mut rng = Pcg32::seed_from_u64(61);
    let mut observed = vec![0.0; 64];
    for index in (&d).sample_iter(&mut rng).take(samples) {
        observed[index] += 1.0;
    }
    let expected: Vec<f64> = (0..64).map(|i| d.pmf(i) as f64 * samples as f64).collect();
    let p = chi2_p_value(&observed, &expected);
    assert!(p > ALPHA, "p = {p}");
    let other = Discrete1D::from_weights(&log_normal_weights(64, 62)).unwrap();
    let wrong: Vec<f64> = (0..64)
        .map(|i| other.pmf(i) as f64 * samples as f64)
        .collect();
    assert!(chi2_p_value(&observed, &wrong) < ALPHA);
}

#[test]
fn every_impl_draws_what_sample_bits_gives_for_the_same_words() {
    let values = log_normal_weights(24, 63);
    let d1 = Discrete1D::from_weights(&values).unwrap();
    let d2 = Discrete2D::from_weights(6, 4, &values).unwrap();
    let pc1 = PiecewiseConstant1D::from_values(&values).unwrap();
    let pc2 = PiecewiseConstant2D::from_values(6, 4, &values).unwrap();
    let pl1 = PiecewiseLinear1D::from_values(&values).unwrap();
    let pl2 = PiecewiseLinear2D::from_values(6, 4, &values).unwrap();
    let env = EnvMap::from_luminance(6, 4, &values)
        .unwrap()
        .with_orientation(MITSUBA_TO_WORLD)
        .unwrap();
    let (mut rng, mut words) = (Pcg32::seed_from_u64(64), Pcg32::seed_from_u64(64));
    let pair = |w: &mut Pcg32| {
        let x = w.next_u32();
        UVec2::new(x, w.next_u32())
    };
    let unit = |w: &mut Pcg32| {
        let b = pair(w);
        Vec2::new(to_f32(b.x), to_f32(b.y))
    };
    let lobe = PhongLobe { exponent: 20.0 };
    for _ in 0..500 {
        assert_eq!(rng.sample(&d1), d1.sample_index_bits(words.next_u32()));
        assert_eq!(rng.sample(&d2), d2.sample_index_bits(pair(&mut words)));
        assert_eq!(rng.sample(&pc1), pc1.sample_bits(words.next_u32()).0);
        assert_eq!(rng.sample(&pc2), pc2.sample_bits(pair(&mut words)).0);
        assert_eq!(rng.sample(&pl1), pl1.sample_bits(words.next_u32()).0);
        assert_eq!(rng.sample(&pl2), pl2.sample_bits(pair(&mut words)).0);
        assert_eq!(
            rng.sample(&env),
            env.sample_bits(pair(&mut words)).direction
        );
        let w = unit(&mut words);
        assert_eq!(
            rng.sample(UniformDisk),
            warp::sample_uniform_disk_concentric(w)
        );
        let w = unit(&mut words);
        assert_eq!(
            rng.sample(UniformHemisphere),
            warp::sample_uniform_hemisphere(w)
        );
        let w = unit(&mut words);
        assert_eq!(
            rng.sample(CosineHemisphere),
            warp::sample_cosine_hemisphere(w)
        );
        let w = unit(&mut words);
        assert_eq!(rng.sample(UniformSphere), warp::sample_uniform_sphere(w));
        let w = unit(&mut words);
        assert_eq!(rng.sample(lobe), warp::sample_phong_lobe(w, 20.0));
        let index: usize = Distribution::sample(&d1, &mut rng);
        assert_eq!(index, d1.sample_index_bits(words.next_u32()));
    }
}

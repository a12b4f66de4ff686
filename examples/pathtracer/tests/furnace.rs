//! The white furnace: a diffuse sphere of albedo 1 inside a uniform environment of radiance 1
//! converges to exactly 1 in every pixel (the sphere is convex: one bounce, then the sky).
//! The integrator does not light-sample a constant environment, so cosine sampling alone
//! makes every sample exactly 1 up to float rounding (see `integrator`'s documentation).

mod common;
use common::{job, render_job};
use pathtracer::{Job, SamplerKind};

/// Largest |pixel − 1| over every pixel and channel.
fn max_error(job: &Job, spp: u32, sampler: SamplerKind) -> f32 {
    let image = render_job(job, spp, sampler, 3).image;
    image
        .pixels
        .iter()
        .map(|p| (*p - glam::Vec3::ONE).abs().max_element())
        .fold(0.0, f32::max)
}

/// Root-mean-square |pixel − 1|.
fn rms_error(job: &Job, spp: u32, sampler: SamplerKind) -> f64 {
    let image = render_job(job, spp, sampler, 3).image;
    let sum: f64 = image
        .pixels
        .iter()
        .map(|p| ((*p - glam::Vec3::ONE).length_squared()) as f64)
        .sum();
    (sum / (3 * image.pixels.len()) as f64).sqrt()
}

#[test]
fn furnace_every_pixel_within_one_percent_of_one_at_64_spp_for_every_sampler() {
    let job = job("furnace.json", 24, 24);
    for sampler in SamplerKind::ALL {
        let worst = max_error(&job, 64, sampler);
        assert!(
            worst < 0.01,
            "{}: worst pixel off by {worst}",
            sampler.name()
        );
    }
}

#[test]
fn furnace_is_zero_variance_every_pixel_is_one_up_to_rounding_at_one_spp() {
    // Measured worst pixel at 1 spp: 3.6e-6 (independent), ≤ 1.7e-6 for the others; a
    // single escaped env sample weighted below 1 (MIS) or any bias would be ≥ 1e-3 off.
    let job = job("furnace.json", 24, 24);
    for sampler in SamplerKind::ALL {
        let worst = max_error(&job, 1, sampler);
        assert!(
            worst < 1e-5,
            "{}: worst pixel off by {worst}",
            sampler.name()
        );
    }
}

#[test]
fn furnace_with_forced_env_sampling_has_mean_one_and_error_falling_as_spp_grows() {
    // With the environment light-sampled anyway (NEE + power-heuristic MIS, as for a
    // non-constant map) the estimator is still unbiased but no longer zero-variance: the
    // error must fall with spp. Independent samples, seed 3, 576 pixels; 16× the samples
    // give ~4× less RMS error, at least 2.5× is required.
    let mut job = job("furnace.json", 24, 24);
    job.world.set_environment_probability(1.0).unwrap();
    let mean = render_job(&job, 64, SamplerKind::Independent, 3)
        .image
        .mean();
    assert!(
        (mean - glam::Vec3::ONE).abs().max_element() < 0.003,
        "mean {mean}"
    );
    let errors: Vec<f64> = [4, 16, 64, 256]
        .iter()
        .map(|&spp| rms_error(&job, spp, SamplerKind::Independent))
        .collect();
    for pair in errors.windows(2) {
        assert!(pair[1] < pair[0], "RMS error did not fall: {errors:?}");
    }
    assert!(errors[3] * 2.5 < errors[1], "{errors:?}");
    assert!(
        errors[1] > 1e-3,
        "forced env sampling must be noisy: {errors:?}"
    );
}

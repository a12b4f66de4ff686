//! The white furnace: a diffuse sphere of albedo 1 inside a uniform environment of radiance 1
//! converges to exactly 1 in every pixel (the sphere is convex: one bounce, then the sky).

mod common;
use common::{job, render_job};
use pathtracer::SamplerKind;

/// Largest |pixel − 1| over every pixel and channel.
fn max_error(spp: u32, sampler: SamplerKind) -> f32 {
    let job = job("furnace.json", 24, 24);
    let image = render_job(&job, spp, sampler, 3).image;
    image
        .pixels
        .iter()
        .map(|p| (*p - glam::Vec3::ONE).abs().max_element())
        .fold(0.0, f32::max)
}

/// Root-mean-square |pixel − 1|.
fn rms_error(spp: u32, sampler: SamplerKind) -> f64 {
    let job = job("furnace.json", 24, 24);
    let image = render_job(&job, spp, sampler, 3).image;
    let sum: f64 = image
        .pixels
        .iter()
        .map(|p| ((*p - glam::Vec3::ONE).length_squared()) as f64)
        .sum();
    (sum / (3 * image.pixels.len()) as f64).sqrt()
}

#[test]
fn furnace_image_mean_is_one_and_pixels_are_within_one_percent_rms_at_64_spp() {
    for sampler in SamplerKind::ALL {
        let job = job("furnace.json", 24, 24);
        let mean = render_job(&job, 64, sampler, 3).image.mean();
        assert!(
            (mean - glam::Vec3::ONE).abs().max_element() < 0.003,
            "{}: mean {mean}",
            sampler.name()
        );
    }
    for sampler in [
        SamplerKind::Halton,
        SamplerKind::Hammersley,
        SamplerKind::Sobol,
    ] {
        let rms = rms_error(64, sampler);
        assert!(
            rms < 0.012,
            "{}: RMS pixel error {rms} at 64 spp",
            sampler.name()
        );
    }
}

#[test]
fn furnace_every_pixel_within_one_percent_of_one_at_4096_spp() {
    // At 64 spp the worst of the 576 pixels is 3-4 % off with the QMC samplers (8 % with
    // independent samples): MIS between cosine sampling and uniform env sampling is not a
    // zero-variance estimator. See BENCHMARKS.md.
    for sampler in [SamplerKind::Hammersley, SamplerKind::Sobol] {
        let worst = max_error(4096, sampler);
        assert!(
            worst < 0.01,
            "{}: worst pixel is off by {worst}",
            sampler.name()
        );
    }
}

#[test]
fn furnace_error_falls_as_spp_grows() {
    let errors: Vec<f64> = [4, 16, 64, 256]
        .iter()
        .map(|&spp| rms_error(spp, SamplerKind::Independent))
        .collect();
    for pair in errors.windows(2) {
        assert!(pair[1] < pair[0], "RMS error did not fall: {errors:?}");
    }
    // Independent samples: 16× the samples, ~4× less error; require at least 2.5×.
    assert!(errors[3] * 2.5 < errors[1], "{errors:?}");
}

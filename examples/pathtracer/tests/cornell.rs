//! The Cornell box: orientation, unbiasedness against a high-spp render, convergence per
//! sampler, and bit-identical images for any thread count.

mod common;
use common::{job, render_job};
use glam::Vec3;
use pathtracer::SamplerKind;
use pathtracer::image_io::RgbImage;

/// Mean over the columns `[x0, x1)` of the middle half of the rows.
fn strip_mean(image: &RgbImage, x0: u32, x1: u32) -> Vec3 {
    let (y0, y1) = (image.height / 4, 3 * image.height / 4);
    let mut sum = Vec3::ZERO;
    for y in y0..y1 {
        for x in x0..x1 {
            sum += image.pixels[(y * image.width + x) as usize];
        }
    }
    sum / ((x1 - x0) * (y1 - y0)) as f32
}

#[test]
fn cornell_red_wall_is_on_the_left_and_green_on_the_right() {
    let job = job("cornell-box.json", 64, 64);
    let image = render_job(&job, 16, SamplerKind::Halton, 0).image;
    // The walls fill the outer eighths of the image between the floor and the ceiling.
    let left = strip_mean(&image, 2, 8);
    let right = strip_mean(&image, 56, 62);
    assert!(left.x > 2.0 * left.y, "left strip {left} is not red");
    assert!(right.y > 2.0 * right.x, "right strip {right} is not green");
}

#[test]
fn cornell_mean_matches_a_high_spp_render_within_one_percent() {
    let job = job("cornell-box.json", 48, 48);
    // Reference: 2048 independent samples per pixel; test: 64 Halton samples, another seed.
    let reference = render_job(&job, 2048, SamplerKind::Independent, 1001)
        .image
        .mean();
    for sampler in [SamplerKind::Halton, SamplerKind::Independent] {
        let mean = render_job(&job, 64, sampler, 7).image.mean();
        let relative = ((mean - reference) / reference).abs().max_element();
        assert!(
            relative < 0.01,
            "{}: mean {mean} vs reference {reference} ({relative})",
            sampler.name()
        );
    }
}

#[test]
fn cornell_rmse_falls_with_spp_for_every_sampler_and_qmc_beats_independent() {
    let job = job("cornell-box.json", 32, 32);
    let reference = render_job(&job, 8192, SamplerKind::Independent, 99).image;
    let spps = [4u32, 16, 64];
    let mut at_64 = Vec::new();
    for sampler in SamplerKind::ALL {
        // Root mean square over three seeds: one firefly in one render can otherwise hold an
        // independent render's RMSE flat from 16 to 64 spp (seen: 0.083 → 0.075 for seed 5).
        let rmse: Vec<f64> = spps
            .iter()
            .map(|&spp| {
                let mse: f64 = [5u64, 6, 7]
                    .iter()
                    .map(|&seed| {
                        render_job(&job, spp, sampler, seed)
                            .image
                            .rmse(&reference)
                            .powi(2)
                    })
                    .sum();
                (mse / 3.0).sqrt()
            })
            .collect();
        for pair in rmse.windows(2) {
            assert!(
                pair[1] < pair[0] * 0.8,
                "{}: RMSE {rmse:?} at spp {spps:?} does not fall",
                sampler.name()
            );
        }
        at_64.push((sampler, rmse[2]));
    }
    let independent = at_64[0].1;
    for (sampler, rmse) in &at_64[1..] {
        if matches!(
            sampler,
            SamplerKind::Halton
                | SamplerKind::Hammersley
                | SamplerKind::Stratified
                | SamplerKind::Lhs
        ) {
            assert!(
                *rmse < independent,
                "{} ({rmse}) does not beat independent ({independent}) at 64 spp",
                sampler.name()
            );
        }
    }
}

#[test]
fn one_and_two_threads_give_the_same_bits() {
    let job = job("cornell-box.json", 40, 24);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| render_job(&job, 8, SamplerKind::Halton, 11).image)
    };
    let (one, two) = (run(1), run(2));
    let bits = |image: &RgbImage| {
        image
            .pixels
            .iter()
            .flat_map(|p| p.to_array())
            .map(f32::to_bits)
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&one), bits(&two));
    assert!(one.mean().max_element() > 0.0);
}

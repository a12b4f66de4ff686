//! The many-light scene and RIS next-event estimation: the scene is what it claims, RIS
//! with one candidate is the power-CDF estimator, RIS agrees with the power CDF in mean
//! (both unbiased), and it is the better estimator at equal samples per pixel.

mod common;
use common::{job, render_job};
use pathtracer::SamplerKind;
use pathtracer::many_lights::LightSelection;
use pathtracer::world::luminance;

#[test]
fn the_many_light_scene_has_over_a_thousand_emitters_spanning_four_decades_of_power() {
    let job = job("many-lights.json", 8, 8);
    assert!(
        job.world.lights.len() >= 1000,
        "{} emitters",
        job.world.lights.len()
    );
    let powers: Vec<f32> = job
        .world
        .lights
        .iter()
        .map(|l| l.area * luminance(l.emission))
        .collect();
    let (lo, hi) = powers.iter().fold((f32::INFINITY, 0.0f32), |(lo, hi), &p| {
        (lo.min(p), hi.max(p))
    });
    assert!(hi / lo > 1e3, "power ratio {}", hi / lo);
}

#[test]
fn ris_with_one_candidate_renders_the_power_cdf_image() {
    let mut job = job("many-lights.json", 24, 16);
    let power = render_job(&job, 4, SamplerKind::Sobol, 3).image;
    job.world.light_selection = LightSelection::Ris { candidates: 1 };
    let ris = render_job(&job, 4, SamplerKind::Sobol, 3).image;
    for (i, (a, b)) in power.pixels.iter().zip(&ris.pixels).enumerate() {
        assert!(
            (*a - *b).abs().max_element() <= 1e-5 * (1.0 + a.max_element()),
            "pixel {i}: power {a}, RIS M = 1 {b}"
        );
    }
}

/// Image means over `replicates` independent renders (seeds 100…): their mean and standard
/// error.
fn replicated_mean(job: &pathtracer::Job, replicates: u64, spp: u32) -> (f64, f64) {
    let means: Vec<f64> = (0..replicates)
        .map(|k| {
            let m = render_job(job, spp, SamplerKind::Independent, 100 + k)
                .image
                .mean();
            f64::from(luminance(m))
        })
        .collect();
    let n = means.len() as f64;
    let mean = means.iter().sum::<f64>() / n;
    let variance = means.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt())
}

/// Both estimators are unbiased, so their image means agree: two-sample z over 32
/// replicates each of a 32 × 22 render at 16 spp (independent sampler, fixed seeds),
/// |z| < 4 (two-sided level 6·10⁻⁵ per comparison, four comparisons). Checked by hand
/// once: dropping RIS's 1/M gives z = 37.5 at M = 2, and dropping the MIS weight on the RIS
/// sample (double counting against BRDF hits) z = 7.0.
#[test]
fn ris_and_the_power_cdf_agree_in_mean_within_four_standard_errors() {
    let mut job = job("many-lights.json", 32, 22);
    let (power, power_se) = replicated_mean(&job, 32, 16);
    for selection in [
        LightSelection::Ris { candidates: 2 },
        LightSelection::Ris { candidates: 8 },
        LightSelection::Ris { candidates: 32 },
        LightSelection::RisUniform { candidates: 8 },
    ] {
        job.world.light_selection = selection;
        let (ris, ris_se) = replicated_mean(&job, 32, 16);
        let z = (ris - power) / (ris_se * ris_se + power_se * power_se).sqrt();
        eprintln!(
            "{selection:?}: RIS {ris:.5} ± {ris_se:.5}, power {power:.5} ± {power_se:.5}, z = {z:.2}"
        );
        assert!(z.abs() < 4.0, "{selection:?}: z = {z:.2}");
    }
}

/// At equal spp, RIS over 8 candidates has lower error than one power-CDF choice: RMSE
/// against a 512-spp RIS(32) reference (independent sampler, another seed), at 16 spp.
#[test]
fn ris_over_eight_candidates_beats_the_power_cdf_at_equal_spp() {
    let mut job = job("many-lights.json", 32, 22);
    job.world.light_selection = LightSelection::Ris { candidates: 32 };
    let reference = render_job(&job, 512, SamplerKind::Independent, 7).image;
    job.world.light_selection = LightSelection::Power;
    let power = render_job(&job, 16, SamplerKind::Sobol, 0)
        .image
        .rmse(&reference);
    job.world.light_selection = LightSelection::Ris { candidates: 8 };
    let ris = render_job(&job, 16, SamplerKind::Sobol, 0)
        .image
        .rmse(&reference);
    eprintln!("RMSE at 16 spp: power {power:.4}, RIS(8) {ris:.4}");
    assert!(ris < 0.85 * power, "RIS(8) {ris:.4} vs power {power:.4}");
}

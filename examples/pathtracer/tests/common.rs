//! Shared helpers of the integration tests.

use pathtracer::integrator::PathSettings;
use pathtracer::{Job, RenderOptions, RenderOutcome, SamplerKind, load_job, render, scenes_dir};
use vzorek::brdf::Selection;

/// Loads `scenes/<name>` at `size × size` (or the file's size for 0).
pub fn job(name: &str, width: u32, height: u32) -> Job {
    load_job(&scenes_dir().join(name), Some(width), Some(height)).expect("the shipped scene loads")
}

/// Renders with the scene's path settings.
pub fn render_job(job: &Job, spp: u32, sampler: SamplerKind, seed: u64) -> RenderOutcome {
    let options = RenderOptions {
        spp,
        sampler,
        seed,
        path: PathSettings {
            max_depth: job.integrator.max_depth,
            rr_depth: job.integrator.rr_depth,
            selection: Selection::Reflectance,
            light_sampling: pathtracer::lights::LightSampling::SolidAngle,
        },
        time_budget: None,
        progress: false,
    };
    let outcome = render(&job.world, &job.camera, &options).expect("the sampler is valid");
    assert_eq!(outcome.dropped, 0, "no sample may be NaN or infinite");
    assert_eq!(outcome.spp, spp);
    outcome
}

//! The path tracer's scene input, end to end: fuzzer-made scene JSON (and, after the first
//! NUL byte, the text of `mesh.obj`, which an `"obj"` shape may name) goes through
//! `load_job` (parse, validate, build the world: OBJ, BVH, lights, environment) at an 8 × 6
//! override resolution, and what loads is rendered at 1 spp with the scene's own depths.
//! Every input must end in an image of finite pixels or an error message, within libFuzzer's
//! time and memory limits (`-timeout`, `-rss_limit_mb`): never a panic, a hang or an abort.
//! The bounds that make that possible are `pathtracer::validate`'s (image size, path depth)
//! and the sky's texel bound.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pathtracer::integrator::PathSettings;
use pathtracer::lights::LightSampling;
use pathtracer::{RenderOptions, SamplerKind, load_job, render};
use std::path::PathBuf;
use std::sync::OnceLock;
use vzorek::brdf::Selection;

/// A directory of this process for the two files (the loader reads files, as the CLI does).
fn workdir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        // One render thread: libFuzzer measures one process, and rayon's pool is global.
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build_global();
        let dir = std::env::temp_dir().join(format!("pathtracer-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temporary directory");
        dir
    })
}

fuzz_target!(|data: &[u8]| {
    let (json, obj) = match data.iter().position(|&b| b == 0) {
        Some(at) => (&data[..at], &data[at + 1..]),
        None => (data, &[][..]),
    };
    let dir = workdir();
    let scene = dir.join("scene.json");
    std::fs::write(&scene, json).expect("write scene.json");
    std::fs::write(dir.join("mesh.obj"), obj).expect("write mesh.obj");
    let (width, height) = (8, 6);
    let job = match load_job(&scene, Some(width), Some(height)) {
        Ok(job) => job,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            return;
        }
    };
    let options = RenderOptions {
        spp: 1,
        sampler: SamplerKind::Sobol,
        seed: 0,
        path: PathSettings {
            max_depth: job.integrator.max_depth,
            rr_depth: job.integrator.rr_depth,
            selection: Selection::Reflectance,
            light_sampling: LightSampling::SolidAngle,
        },
        time_budget: None,
        progress: false,
    };
    let outcome = render(&job.world, &job.camera, &options).expect("1 spp is a valid sampler");
    assert_eq!((outcome.image.width, outcome.image.height), (width, height));
    assert!(
        outcome
            .image
            .pixels
            .iter()
            .all(|p| p.is_finite() && p.min_element() >= 0.0),
        "a pixel is negative or not finite"
    );
});

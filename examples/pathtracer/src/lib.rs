//! The vzorek example path tracer: Mitsuba's Cornell box, environment-map lighting, Phong
//! materials and every sampler of `vzorek::sampler`, with a convergence report.
//!
//! Every random decision goes through vzorek: the samplers, the warps (cosine hemisphere,
//! triangle, sphere), the frames, the discrete light distribution, the environment map's
//! distribution, the Phong BRDF and the power heuristic. This crate adds the renderer around
//! them: scene files ([`scene`]), geometry and a BVH ([`geometry`], [`bvh`]), the camera
//! ([`camera`]), the integrator ([`integrator`]), tiling ([`mod@render`]), image files
//! ([`image_io`]) and the convergence report with its plots ([`report`]).

pub mod bvh;
pub mod camera;
pub mod env;
pub mod geometry;
pub mod image_io;
pub mod integrator;
pub mod lights;
pub mod many_lights;
pub mod material;
pub mod packet;
pub mod render;
pub mod report;
pub mod scene;
pub mod sky;
pub mod validate;
pub mod world;

use std::path::Path;

pub use render::{RenderOptions, RenderOutcome, SamplerKind, render};

/// A loaded scene, ready to render.
pub struct Job {
    /// The world.
    pub world: world::World,
    /// The camera at the chosen resolution.
    pub camera: camera::Camera,
    /// The scene's `integrator` block.
    pub integrator: scene::IntegratorDesc,
}

/// Loads `path` and builds its world; `width`/`height` override the file's resolution (within
/// the bounds of [`validate::image_size`]).
pub fn load_job(
    path: &Path,
    width: Option<u32>,
    height: Option<u32>,
) -> Result<Job, scene::SceneError> {
    let desc = scene::load_scene(path)?;
    let width = width.unwrap_or(desc.camera.width);
    let height = height.unwrap_or(desc.camera.height);
    validate::image_size("camera (with --width/--height)", width, height).map_err(
        |(location, message)| scene::SceneError::Invalid {
            path: path.to_owned(),
            location,
            message,
        },
    )?;
    let world = world::World::build(&desc, path)?;
    let camera = camera::Camera::new(&desc.camera, width, height);
    Ok(Job {
        world,
        camera,
        integrator: desc.integrator,
    })
}

/// The repository's `scenes/` directory (found from this crate's manifest, so tests and the
/// report work from any working directory).
pub fn scenes_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

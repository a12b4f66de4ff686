//! The rough-metal Cornell box (`scenes/cornell-rough.json`): solid-angle and area light
//! sampling estimate the same image, and solid-angle sampling has the lower error at equal
//! samples; rough conductors conserve energy in the white furnace.

#[allow(dead_code)]
mod common;
use common::job;
use pathtracer::integrator::PathSettings;
use pathtracer::lights::LightSampling;
use pathtracer::{Job, RenderOptions, SamplerKind, render};
use vzorek::brdf::Selection;

fn render_with(
    job: &Job,
    spp: u32,
    seed: u64,
    light_sampling: LightSampling,
) -> pathtracer::image_io::RgbImage {
    let options = RenderOptions {
        spp,
        sampler: SamplerKind::Independent,
        seed,
        path: PathSettings {
            max_depth: job.integrator.max_depth,
            rr_depth: job.integrator.rr_depth,
            selection: Selection::Reflectance,
            light_sampling,
        },
        time_budget: None,
        progress: false,
    };
    let outcome = render(&job.world, &job.camera, &options).expect("the sampler is valid");
    assert_eq!(outcome.dropped, 0, "no sample may be NaN or infinite");
    outcome.image
}

#[test]
fn solid_angle_and_area_light_sampling_agree_and_solid_angle_has_lower_error() {
    // 32 × 32, independent sampler: a 2048-spp area-sampled reference, then 256 spp of each.
    // The means must agree within 1.5 % (at 64 spp the image mean still moves by ±1.5 %
    // between seeds: caustic paths diffuse → metal → light; at 256 spp by about half that),
    // and the solid-angle render's RMSE against the reference must be below the area
    // render's.
    let job = job("cornell-rough.json", 32, 32);
    let reference = render_with(&job, 2048, 1001, LightSampling::Area);
    let area = render_with(&job, 256, 7, LightSampling::Area);
    let solid = render_with(&job, 256, 7, LightSampling::SolidAngle);
    let (mr, ma, ms) = (reference.mean(), area.mean(), solid.mean());
    for (name, m) in [("area", ma), ("solid angle", ms)] {
        let relative = ((m - mr) / mr).abs().max_element();
        assert!(
            relative < 0.01,
            "{name}: mean {m} vs reference {mr} ({relative})"
        );
    }
    let (ea, es) = (area.rmse(&reference), solid.rmse(&reference));
    assert!(es < ea, "RMSE solid angle {es} ≥ area {ea}");
}

#[test]
fn rough_metal_sphere_in_the_white_furnace_reflects_its_single_scattering_albedo() {
    // The furnace scene with the sphere a rough conductor (α = 1, Fresnel off, colour 1): the
    // sphere is convex, so a camera ray scatters once and escapes, and a pixel is the albedo
    // E(θ_o) ≤ 1. At the centre θ_o ≈ 0, where the library's independent f64 quadrature
    // (`tests/brdf_rough_conductor.rs`) gives E = 0.30685 for separable Smith masking.
    let mut scene: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(pathtracer::scenes_dir().join("furnace.json")).unwrap(),
    )
    .unwrap();
    scene["materials"]["white"] = serde_json::json!({
        "type": "roughconductor", "alpha": 1.0, "material": "none", "specular_reflectance": [1.0, 1.0, 1.0]
    });
    let path =
        std::env::temp_dir().join(format!("vzorek-rough-furnace-{}.json", std::process::id()));
    std::fs::write(&path, scene.to_string()).unwrap();
    let job = pathtracer::load_job(&path, Some(16), Some(16)).expect("the scene loads");
    let _ = std::fs::remove_file(&path);
    let image = render_with(&job, 4096, 3, LightSampling::SolidAngle);
    let mut centre = glam::Vec3::ZERO;
    for (x, y) in [(7, 7), (8, 7), (7, 8), (8, 8)] {
        centre += image.pixels[y * 16 + x] / 4.0;
    }
    for c in centre.to_array() {
        assert!((c - 0.30685).abs() < 0.01, "centre {centre}");
    }
    assert!(
        image.pixels.iter().all(|p| p.max_element() <= 1.0 + 0.05),
        "a pixel above 1"
    );
}

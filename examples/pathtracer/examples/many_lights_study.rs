//! The light-selection study of issue #18 on `scenes/many-lights.json` (1 024 emitters of
//! widely differing power, direct lighting): equal-time RMSE of next-event estimation by
//! the power CDF and by RIS over M power-CDF candidates against a high-spp reference, and
//! the picture `docs/many-lights.png` (left: power CDF, right: RIS with M = 8, equal time).
//!
//! ```text
//! cargo run --release -p pathtracer --example many_lights_study            # the full study
//! cargo run --release -p pathtracer --example many_lights_study -- 1.0 64  # budget 1 s, reference 64 spp
//! ```
//!
//! Equal-spp RMSEs (64 spp) are printed too: they do not move with the machine's load, and
//! with the per-path instruction counts of BENCHMARKS.md they give an equal-cost comparison.
//!
//! Arguments: the time budget per render in seconds (default 4) and the reference's spp
//! (default 1024; the reference is RIS with M = 32 and the independent sampler, another
//! seed, so its noise is independent of the renders it judges).

use glam::Vec3;
use pathtracer::image_io::{RgbImage, write_image};
use pathtracer::integrator::PathSettings;
use pathtracer::many_lights::LightSelection;
use pathtracer::{Job, RenderOptions, RenderOutcome, SamplerKind, load_job, render, scenes_dir};
use vzorek::brdf::Selection;

/// The study's resolution (the scene's own is used for the picture).
const STUDY: (u32, u32) = (128, 86);

fn render_with(
    job: &mut Job,
    selection: LightSelection,
    spp: u32,
    sampler: SamplerKind,
    seed: u64,
    budget: Option<f64>,
) -> Result<RenderOutcome, String> {
    job.world.light_selection = selection;
    let options = RenderOptions {
        spp,
        sampler,
        seed,
        path: PathSettings {
            max_depth: job.integrator.max_depth,
            rr_depth: job.integrator.rr_depth,
            selection: Selection::Reflectance,
            // The study compares light selection; the point on a light is drawn by area as
            // when it was measured.
            light_sampling: pathtracer::lights::LightSampling::Area,
        },
        time_budget: budget,
        progress: false,
    };
    render(&job.world, &job.camera, &options)
}

fn name(selection: LightSelection) -> String {
    match selection {
        LightSelection::Power => "power CDF".into(),
        LightSelection::Ris { candidates } => format!("RIS, M = {candidates}"),
        LightSelection::RisUniform { candidates } => {
            format!("RIS, M = {candidates}, uniform candidates")
        }
    }
}

/// Two images side by side with a 4-pixel white gutter and a label strip above each.
fn side_by_side(left: &RgbImage, right: &RgbImage, labels: [&str; 2]) -> Result<RgbImage, String> {
    let (w, h, gutter, strip) = (left.width, left.height, 4u32, 11u32);
    let width = 2 * w + gutter;
    let height = h + strip;
    let mut pixels = vec![Vec3::ONE; (width * height) as usize];
    for (k, image) in [left, right].into_iter().enumerate() {
        let x0 = k as u32 * (w + gutter);
        for y in 0..h {
            for x in 0..w {
                pixels[((y + strip) * width + x0 + x) as usize] =
                    image.pixels[(y * w + x) as usize];
            }
        }
        let ink = pathtracer::report::plot::text_coverage(w, strip, (2, 0), labels[k], strip)?;
        for (i, coverage) in ink.iter().enumerate() {
            let (x, y) = (x0 + i as u32 % w, i as u32 / w);
            pixels[(y * width + x) as usize] *= 1.0 - coverage;
        }
    }
    Ok(RgbImage {
        width,
        height,
        pixels,
    })
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let budget: f64 = args
        .first()
        .map_or(Ok(4.0), |a| a.parse())
        .map_err(|e| format!("{e}"))?;
    let reference_spp: u32 = args
        .get(1)
        .map_or(Ok(1024), |a| a.parse())
        .map_err(|e| format!("{e}"))?;
    let scene = scenes_dir().join("many-lights.json");
    let mut job = load_job(&scene, Some(STUDY.0), Some(STUDY.1)).map_err(|e| e.to_string())?;
    println!(
        "{}: {} emitters, {}×{}, max_depth {}",
        scene.display(),
        job.world.lights.len(),
        STUDY.0,
        STUDY.1,
        job.integrator.max_depth
    );
    // Two independent halves: their mean is the reference, their difference measures its
    // noise (RMSE(a, b)² = 4 σ² for the mean's per-pixel variance σ²), which is taken out of
    // the RMSEs below.
    let mut halves = Vec::new();
    for seed in [9999, 10_000] {
        halves.push(render_with(
            &mut job,
            LightSelection::Ris { candidates: 32 },
            reference_spp / 2,
            SamplerKind::Independent,
            seed,
            None,
        )?);
    }
    let reference = RgbImage {
        width: halves[0].image.width,
        height: halves[0].image.height,
        pixels: halves[0]
            .image
            .pixels
            .iter()
            .zip(&halves[1].image.pixels)
            .map(|(a, b)| (*a + *b) * 0.5)
            .collect(),
    };
    let reference_variance = halves[0].image.rmse(&halves[1].image).powi(2) / 4.0;
    println!(
        "reference: RIS M = 32, 2 × {} spp independent, {:.1} s; its own RMSE ≈ {:.5}",
        reference_spp / 2,
        halves[0].seconds + halves[1].seconds,
        reference_variance.sqrt()
    );
    let corrected = |rmse: f64| (rmse * rmse - reference_variance).max(0.0).sqrt();
    println!(
        "| light selection | spp in {budget} s | seconds | M paths/s | RMSE | RMSE, reference noise removed | that × √seconds |"
    );
    println!("|---|---|---|---|---|---|---|");
    let selections = [
        LightSelection::Power,
        LightSelection::Ris { candidates: 2 },
        LightSelection::Ris { candidates: 4 },
        LightSelection::Ris { candidates: 8 },
        LightSelection::Ris { candidates: 16 },
        LightSelection::Ris { candidates: 32 },
        LightSelection::RisUniform { candidates: 8 },
    ];
    for selection in selections {
        let outcome = render_with(
            &mut job,
            selection,
            1 << 16,
            SamplerKind::Sobol,
            0,
            Some(budget),
        )?;
        let rmse = outcome.image.rmse(&reference);
        println!(
            "| {} | {} | {:.2} | {:.3} | {rmse:.5} | {:.5} | {:.5} |",
            name(selection),
            outcome.spp,
            outcome.seconds,
            outcome.paths_per_second() / 1e6,
            corrected(rmse),
            corrected(rmse) * outcome.seconds.sqrt()
        );
    }
    // Equal spp (deterministic: the wall-clock figures above move with the machine's load).
    println!("| light selection | RMSE at 64 spp | reference noise removed |");
    println!("|---|---|---|");
    for selection in selections {
        let outcome = render_with(&mut job, selection, 64, SamplerKind::Sobol, 0, None)?;
        let rmse = outcome.image.rmse(&reference);
        println!(
            "| {} | {rmse:.5} | {:.5} |",
            name(selection),
            corrected(rmse)
        );
    }
    // The picture: the scene's own resolution, equal time.
    let mut job = load_job(&scene, None, None).map_err(|e| e.to_string())?;
    let power = render_with(
        &mut job,
        LightSelection::Power,
        1 << 16,
        SamplerKind::Sobol,
        0,
        Some(budget),
    )?;
    let ris = render_with(
        &mut job,
        LightSelection::Ris { candidates: 8 },
        1 << 16,
        SamplerKind::Sobol,
        0,
        Some(budget),
    )?;
    let labels = [
        format!("POWER CDF, {} SPP", power.spp),
        format!("RIS M=8, {} SPP", ris.spp),
    ];
    let picture = side_by_side(&power.image, &ris.image, [&labels[0], &labels[1]])?;
    let out = scenes_dir().join("../docs/many-lights.png");
    write_image(&out, &picture)?;
    println!(
        "{}: {} (left) and {} (right), {budget} s each",
        out.display(),
        labels[0],
        labels[1]
    );
    Ok(())
}

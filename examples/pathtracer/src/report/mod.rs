//! Report mode (`pathtracer --report`): renders the Cornell box and the env-map scene into
//! `docs/`, and measures RMSE against a high-spp reference for every sampler at 1, 2, 4, …
//! spp, plotted log-log in `docs/pt-convergence.png` (with the ideal N^-1/2 slope drawn) and
//! printed as a table; and the normalised error images at 1, 4 and 16 spp of independent,
//! Sobol and ZSobol with their radially averaged power spectra, `docs/pt-error-spectra.png`.

use crate::image_io::{RgbImage, write_image, write_png_bytes};
use crate::integrator::PathSettings;
use crate::render::{RenderOptions, RenderOutcome, SamplerKind, render};
use crate::{Job, load_job, scenes_dir};
use plot::{Series, log_log_plot};
use std::path::PathBuf;
use vzorek::brdf::Selection;

pub mod error_spectrum;
pub mod plot;

/// What the report renders.
#[derive(Debug, Clone)]
pub struct ReportConfig {
    /// Where the PNGs go.
    pub out_dir: PathBuf,
    /// Cornell box picture: (width, height, spp).
    pub cornell: (u32, u32, u32),
    /// Env-map picture: (width, height, spp).
    pub envmap: (u32, u32, u32),
    /// Convergence study resolution (square).
    pub convergence_size: u32,
    /// Largest spp of the study (powers of two from 1).
    pub convergence_max_spp: u32,
    /// The reference's spp (independent sampler, its own seed).
    pub reference_spp: u32,
}

impl ReportConfig {
    /// The full report into the repository's `docs/`.
    pub fn full() -> ReportConfig {
        ReportConfig {
            out_dir: scenes_dir().join("../docs"),
            cornell: (256, 256, 256),
            envmap: (384, 192, 256),
            convergence_size: 64,
            convergence_max_spp: 256,
            reference_spp: 16384,
        }
    }
}

/// The render options of the report's renders (the scene's depths, reflectance selection).
pub(crate) fn options(
    job: &Job,
    spp: u32,
    sampler: SamplerKind,
    seed: u64,
    progress: bool,
) -> RenderOptions {
    RenderOptions {
        spp,
        sampler,
        seed,
        path: PathSettings {
            max_depth: job.integrator.max_depth,
            rr_depth: job.integrator.rr_depth,
            selection: Selection::Reflectance,
            light_sampling: crate::lights::LightSampling::SolidAngle,
        },
        time_budget: None,
        progress,
    }
}

fn picture(
    config: &ReportConfig,
    scene: &str,
    (w, h, spp): (u32, u32, u32),
    name: &str,
) -> Result<(), String> {
    let job = load_job(&scenes_dir().join(scene), Some(w), Some(h)).map_err(|e| e.to_string())?;
    let outcome = render(
        &job.world,
        &job.camera,
        &options(&job, spp, SamplerKind::Sobol, 0, true),
    )?;
    let path = config.out_dir.join(name);
    write_image(&path, &outcome.image)?;
    println!(
        "{}: {w}×{h}, {spp} spp sobol, {:.2} s, {:.2} M paths/s",
        path.display(),
        outcome.seconds,
        outcome.paths_per_second() / 1e6
    );
    Ok(())
}

/// One sampler's (spp, RMSE) points.
pub type ConvergenceRow = (SamplerKind, Vec<(u32, f64)>);

/// RMSE per sampler per spp (powers of two) against `reference`.
pub fn convergence_table(
    job: &Job,
    reference: &RgbImage,
    max_spp: u32,
    seed: u64,
) -> Result<Vec<ConvergenceRow>, String> {
    let spps: Vec<u32> = (0..)
        .map(|k| 1u32 << k)
        .take_while(|&s| s <= max_spp)
        .collect();
    let mut table = Vec::new();
    for sampler in SamplerKind::ALL {
        let mut row = Vec::new();
        for &spp in &spps {
            let outcome = render(
                &job.world,
                &job.camera,
                &options(job, spp, sampler, seed, false),
            )?;
            row.push((spp, outcome.image.rmse(reference)));
        }
        table.push((sampler, row));
    }
    Ok(table)
}

/// The Cornell box at the convergence study's resolution and its independent-sampler
/// reference render (`config.reference_spp`, seed 9999).
fn convergence_reference(config: &ReportConfig) -> Result<(Job, RenderOutcome), String> {
    let size = config.convergence_size;
    let job = load_job(
        &scenes_dir().join("cornell-box.json"),
        Some(size),
        Some(size),
    )
    .map_err(|e| e.to_string())?;
    let reference = render(
        &job.world,
        &job.camera,
        &options(
            &job,
            config.reference_spp,
            SamplerKind::Independent,
            9999,
            true,
        ),
    )?;
    Ok((job, reference))
}

/// Writes the three report images and prints the figures.
pub fn write_report(config: &ReportConfig) -> Result<(), String> {
    std::fs::create_dir_all(&config.out_dir)
        .map_err(|e| format!("{}: {e}", config.out_dir.display()))?;
    picture(config, "cornell-box.json", config.cornell, "cornell.png")?;
    picture(config, "envmap.json", config.envmap, "envmap.png")?;

    let size = config.convergence_size;
    let (job, reference) = convergence_reference(config)?;
    println!(
        "reference: {size}×{size}, {} spp independent, {:.1} s",
        config.reference_spp, reference.seconds
    );
    let table = convergence_table(&job, &reference.image, config.convergence_max_spp, 1)?;
    let colors = [
        [90, 90, 90],
        [214, 39, 40],
        [44, 160, 44],
        [31, 119, 180],
        [255, 127, 14],
        [148, 103, 189],
        [23, 190, 207],
        [140, 86, 75],
    ];
    let mut series: Vec<Series> = table
        .iter()
        .zip(colors)
        .map(|((sampler, row), color)| Series {
            label: sampler.name().to_string(),
            color,
            points: row.iter().map(|&(spp, rmse)| (spp as f64, rmse)).collect(),
            dashed: false,
        })
        .collect();
    let first = table[0].1[0].1;
    series.push(Series {
        label: "N^-1/2".into(),
        color: [150, 150, 150],
        points: vec![
            (1.0, first),
            (
                config.convergence_max_spp as f64,
                first / (config.convergence_max_spp as f64).sqrt(),
            ),
        ],
        dashed: true,
    });
    let title = format!(
        "Cornell box {size}×{size}: RMSE against a {} spp reference",
        config.reference_spp
    );
    let rgb = log_log_plot(900, 600, &title, "samples per pixel", "RMSE", &series)?;
    let path = config.out_dir.join("pt-convergence.png");
    write_png_bytes(&path, 900, 600, rgb)?;
    println!("{}: RMSE against the reference", path.display());
    print!("| sampler |");
    for (spp, _) in &table[0].1 {
        print!(" {spp} |");
    }
    println!(" slope |");
    for (sampler, row) in &table {
        print!("| {} |", sampler.name());
        for (_, rmse) in row {
            print!(" {rmse:.4} |");
        }
        println!(" {:.2} |", slope(row));
    }
    error_spectrum::write_error_spectra(&config.out_dir.join("pt-error-spectra.png"), None)
}

/// Only the error-spectra picture of the report (`pathtracer --error-spectra`): 8 seeds of
/// each sampler at 1, 4 and 16 spp, 256 × 256 (no reference render: see [`error_spectrum`]).
/// With `max_depth` (`--max-depth`) the paths are cut there and the picture is
/// `pt-error-spectra-depth-N.png`.
pub fn write_error_spectra_report(
    config: &ReportConfig,
    max_depth: Option<u32>,
) -> Result<(), String> {
    let name = match max_depth {
        Some(depth) => format!("pt-error-spectra-depth-{depth}.png"),
        None => "pt-error-spectra.png".into(),
    };
    error_spectrum::write_error_spectra(&config.out_dir.join(name), max_depth)
}

/// Least-squares slope of log RMSE against log spp.
pub fn slope(row: &[(u32, f64)]) -> f64 {
    let pts: Vec<(f64, f64)> = row
        .iter()
        .map(|&(s, r)| ((s as f64).ln(), r.ln()))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let num: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let den: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    num / den
}

//! Rendering the image: 16 × 16 tiles in parallel with rayon, each pixel's samples taken in
//! index order from a sampler restarted at `(pixel, index)`, so the image is a pure function
//! of (scene, spp, sampler, seed) and bit-identical for any number of threads. Samples are
//! taken in passes (1, 1, 2, 4, … spp) so a time budget can stop between passes; the spp
//! reported is the number actually taken. A box pixel filter: each sample's film position is
//! uniform over its pixel, and the pixel is the samples' plain mean.

use crate::camera::Camera;
use crate::image_io::RgbImage;
use crate::integrator::{PathSettings, trace_path};
use crate::world::World;
use glam::{UVec2, Vec3};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::time::Instant;
use vzorek::sampler::{
    Halton, Hammersley, Independent, LatinHypercube, Lattice, Sampler, Sobol, Stratified, ZSobol,
};

/// The samplers of `vzorek::sampler`, by command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SamplerKind {
    /// Independent uniform random numbers (PCG32).
    Independent,
    /// Jittered strata, permuted per pixel and dimension.
    Stratified,
    /// Latin hypercube (N-rooks).
    Lhs,
    /// Scrambled Halton.
    Halton,
    /// Padded 2D Hammersley sets.
    Hammersley,
    /// Owen-scrambled Sobol.
    Sobol,
    /// Z-order Sobol: blue-noise error across pixels.
    Zsobol,
    /// Randomised rank-1 lattice.
    Lattice,
}

impl SamplerKind {
    /// Every sampler, for reports and tests.
    pub const ALL: [SamplerKind; 8] = [
        SamplerKind::Independent,
        SamplerKind::Stratified,
        SamplerKind::Lhs,
        SamplerKind::Halton,
        SamplerKind::Hammersley,
        SamplerKind::Sobol,
        SamplerKind::Zsobol,
        SamplerKind::Lattice,
    ];

    /// Its command-line name.
    pub fn name(self) -> &'static str {
        match self {
            SamplerKind::Independent => "independent",
            SamplerKind::Stratified => "stratified",
            SamplerKind::Lhs => "lhs",
            SamplerKind::Halton => "halton",
            SamplerKind::Hammersley => "hammersley",
            SamplerKind::Sobol => "sobol",
            SamplerKind::Zsobol => "zsobol",
            SamplerKind::Lattice => "lattice",
        }
    }
}

/// What to render.
#[derive(Debug, Clone, Copy)]
pub struct RenderOptions {
    /// Samples per pixel asked for.
    pub spp: u32,
    /// Which sampler.
    pub sampler: SamplerKind,
    /// Its seed.
    pub seed: u64,
    /// Path settings.
    pub path: PathSettings,
    /// Stop after the pass that reaches this many seconds.
    pub time_budget: Option<f64>,
    /// Draw an indicatif progress bar on stderr.
    pub progress: bool,
}

/// The rendered image and how it went.
#[derive(Debug, Clone)]
pub struct RenderOutcome {
    /// Linear RGB.
    pub image: RgbImage,
    /// Samples per pixel actually taken.
    pub spp: u32,
    /// Wall-clock seconds of the sampling.
    pub seconds: f64,
    /// CPU seconds (user + system, all threads) of the sampling alone, without scene loading
    /// or image writing; `None` where `/proc/self/stat` is not available (not Linux).
    pub cpu_seconds: Option<f64>,
    /// Samples whose estimate was NaN or infinite, left out of their pixel's mean.
    pub dropped: u64,
}

impl RenderOutcome {
    /// Camera paths per second.
    pub fn paths_per_second(&self) -> f64 {
        self.image.pixels.len() as f64 * self.spp as f64 / self.seconds.max(1e-9)
    }
}

const TILE: u32 = 16;

/// Renders `world` through `camera`; fails only if the sampler rejects (spp, seed).
pub fn render(
    world: &World,
    camera: &Camera,
    options: &RenderOptions,
) -> Result<RenderOutcome, String> {
    let (spp, seed) = (options.spp, options.seed);
    let why = |e: vzorek::Error| format!("sampler {}: {e}", options.sampler.name());
    Ok(match options.sampler {
        SamplerKind::Independent => render_with(
            world,
            camera,
            options,
            Independent::new(spp, seed).map_err(why)?,
        ),
        SamplerKind::Stratified => render_with(
            world,
            camera,
            options,
            Stratified::new(spp, seed).map_err(why)?,
        ),
        SamplerKind::Lhs => render_with(
            world,
            camera,
            options,
            LatinHypercube::new(spp, seed).map_err(why)?,
        ),
        SamplerKind::Halton => {
            render_with(world, camera, options, Halton::new(spp, seed).map_err(why)?)
        }
        SamplerKind::Hammersley => render_with(
            world,
            camera,
            options,
            Hammersley::new(spp, seed).map_err(why)?,
        ),
        SamplerKind::Sobol => {
            render_with(world, camera, options, Sobol::new(spp, seed).map_err(why)?)
        }
        SamplerKind::Zsobol => {
            render_with(world, camera, options, ZSobol::new(spp, seed).map_err(why)?)
        }
        SamplerKind::Lattice => render_with(
            world,
            camera,
            options,
            Lattice::new(spp, seed).map_err(why)?,
        ),
    })
}

struct Tile {
    origin: UVec2,
    size: UVec2,
    /// Per pixel, the sum of its samples in f64 (glam's f64 types are not enabled here).
    sums: Vec<[f64; 3]>,
    dropped: u64,
}

fn progress_bar(options: &RenderOptions, total: u64) -> ProgressBar {
    if !options.progress {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    let style = ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent:>3}%  {msg}")
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ");
    bar.set_style(style);
    bar
}

fn render_with<S: Sampler + Clone + Sync>(
    world: &World,
    camera: &Camera,
    options: &RenderOptions,
    prototype: S,
) -> RenderOutcome {
    let (width, height) = camera.resolution();
    let mut tiles: Vec<Tile> = (0..height.div_ceil(TILE))
        .flat_map(|ty| (0..width.div_ceil(TILE)).map(move |tx| (tx, ty)))
        .map(|(tx, ty)| {
            let origin = UVec2::new(tx * TILE, ty * TILE);
            let size = UVec2::new(TILE.min(width - origin.x), TILE.min(height - origin.y));
            Tile {
                origin,
                size,
                sums: vec![[0.0; 3]; (size.x * size.y) as usize],
                dropped: 0,
            }
        })
        .collect();
    let spp = options.spp.max(1);
    let pixels = width as u64 * height as u64;
    let bar = progress_bar(options, pixels * spp as u64);
    let cpu_start = process_cpu_seconds();
    let start = Instant::now();
    let mut done = 0u32;
    while done < spp {
        let pass = if done == 0 { 1 } else { done.min(spp - done) };
        tiles.par_iter_mut().for_each(|tile| {
            let mut sampler = prototype.clone();
            render_tile(
                world,
                camera,
                &options.path,
                &mut sampler,
                tile,
                done..done + pass,
            );
            bar.inc(tile.sums.len() as u64 * pass as u64);
        });
        done += pass;
        let elapsed = start.elapsed().as_secs_f64();
        bar.set_message(format!(
            "{done}/{spp} spp, {:.2} M paths/s",
            pixels as f64 * done as f64 / elapsed / 1e6
        ));
        if let Some(budget) = options.time_budget {
            // The next pass takes about as long as everything so far (it doubles the spp).
            if elapsed * 2.0 > budget && done < spp {
                break;
            }
        }
    }
    let seconds = start.elapsed().as_secs_f64();
    let cpu_seconds = process_cpu_seconds()
        .zip(cpu_start)
        .map(|(end, start)| end - start);
    bar.finish_and_clear();
    let mut image = RgbImage {
        width,
        height,
        pixels: vec![Vec3::ZERO; pixels as usize],
    };
    for tile in &tiles {
        for (k, sum) in tile.sums.iter().enumerate() {
            let (x, y) = (
                tile.origin.x + k as u32 % tile.size.x,
                tile.origin.y + k as u32 / tile.size.x,
            );
            let n = done as f64;
            image.pixels[(y * width + x) as usize] = Vec3::new(
                (sum[0] / n) as f32,
                (sum[1] / n) as f32,
                (sum[2] / n) as f32,
            );
        }
    }
    let dropped = tiles.iter().map(|t| t.dropped).sum();
    RenderOutcome {
        image,
        spp: done,
        seconds,
        cpu_seconds,
        dropped,
    }
}

/// The process's CPU time so far (user + system, every thread), from fields 14 and 15 of
/// `/proc/self/stat` (see `proc(5)`), in clock ticks of `USER_HZ` = 100 per second (the value
/// Linux exposes to user space on every architecture it supports), so to 10 ms. `None`
/// where the file is missing or unreadable.
fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The command name (field 2) is in parentheses and may contain spaces: count from after it.
    let rest = &stat[stat.rfind(')')? + 1..];
    let mut fields = rest.split_whitespace().skip(11); // fields 3..=13
    let user: f64 = fields.next()?.parse().ok()?;
    let system: f64 = fields.next()?.parse().ok()?;
    Some((user + system) / 100.0)
}

fn render_tile<S: Sampler>(
    world: &World,
    camera: &Camera,
    settings: &PathSettings,
    sampler: &mut S,
    tile: &mut Tile,
    samples: std::ops::Range<u32>,
) {
    let Tile {
        origin,
        size,
        sums,
        dropped,
    } = tile;
    for (k, sum) in sums.iter_mut().enumerate() {
        let pixel = *origin + UVec2::new(k as u32 % size.x, k as u32 / size.x);
        for index in samples.clone() {
            sampler.start_pixel_sample(pixel, index);
            let film = pixel.as_vec2() + sampler.next_2d();
            let l = trace_path(world, camera.ray(film), sampler, settings);
            // A NaN or infinity from one path would ruin the pixel: such a sample is dropped
            // and counted (the tests assert the count is zero).
            if l.is_finite() {
                *sum = [
                    sum[0] + l.x as f64,
                    sum[1] + l.y as f64,
                    sum[2] + l.z as f64,
                ];
            } else {
                *dropped += 1;
            }
        }
    }
}

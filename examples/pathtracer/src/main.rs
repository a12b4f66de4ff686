//! `pathtracer`: renders a scene file with vzorek's samplers.
//!
//! ```text
//! cargo run --release -p pathtracer                      # the Cornell box → cornell.png, cornell.exr
//! cargo run --release -p pathtracer -- --scene scenes/envmap.json --spp 256 --sampler halton --output envmap.png
//! cargo run --release -p pathtracer -- --report          # docs/cornell.png, docs/envmap.png, docs/pt-convergence.png
//! cargo run --release -p pathtracer -- --generate-sky sky.exr
//! cargo run --release -p pathtracer -- --scene scenes/many-lights.json --light-selection ris --ris-candidates 8
//! ```

use clap::Parser;
use pathtracer::integrator::PathSettings;
use pathtracer::lights::LightSampling;
use pathtracer::many_lights::LightSelection;
use pathtracer::{RenderOptions, SamplerKind, load_job, render};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use vzorek::brdf::Selection;

/// Phong component selection, by command-line name.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum SelectionArg {
    /// Choose diffuse or glossy ∝ max ρd : max ρs.
    Reflectance,
    /// Diffuse below max ρd, glossy below max ρd + max ρs, else absorb (Russian roulette).
    Absorption,
    /// Sample every component, choose one ∝ its value (as in Embree).
    Value,
}

impl From<SelectionArg> for Selection {
    fn from(s: SelectionArg) -> Selection {
        match s {
            SelectionArg::Reflectance => Selection::Reflectance,
            SelectionArg::Absorption => Selection::ReflectanceWithAbsorption,
            SelectionArg::Value => Selection::Value,
        }
    }
}

/// How next-event estimation samples area lights, by command-line name.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum LightSamplingArg {
    /// A uniform point by area, its density converted to solid angle.
    Area,
    /// A uniform direction in the light's solid angle (spherical triangles and rectangles),
    /// area sampling where the library declines.
    SolidAngle,
}

impl From<LightSamplingArg> for LightSampling {
    fn from(s: LightSamplingArg) -> LightSampling {
        match s {
            LightSamplingArg::Area => LightSampling::Area,
            LightSamplingArg::SolidAngle => LightSampling::SolidAngle,
        }
    }
}

/// Next-event light selection, by command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum LightSelectionArg {
    /// One light ∝ power from the discrete CDF.
    Power,
    /// Resampled importance sampling over --ris-candidates power-CDF candidates.
    Ris,
    /// The same over --ris-candidates candidates chosen uniformly among the lights.
    RisUniform,
}

/// Renders a scene with vzorek's samplers: unidirectional path tracing, next-event estimation
/// on area lights and the environment, MIS with the power heuristic.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    /// The scene file (JSON; see scenes/cornell-box.json).
    #[arg(long, default_value = "scenes/cornell-box.json")]
    scene: PathBuf,
    /// Samples (camera paths) per pixel.
    #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(1..))]
    spp: u32,
    /// The sampler.
    #[arg(long, value_enum, default_value_t = SamplerKind::Sobol)]
    sampler: SamplerKind,
    /// The sampler's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Longest path in vertices after the camera (overrides the scene's; 1 = emitters only).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024))]
    max_depth: Option<u32>,
    /// Image width (overrides the scene's).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..16385))]
    width: Option<u32>,
    /// Image height (overrides the scene's).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..16385))]
    height: Option<u32>,
    /// Output file(s): .exr (linear float RGB) or .png (sRGB); repeat for both.
    /// Default: <scene>.png and <scene>.exr (cornell.png and cornell.exr for the Cornell box).
    #[arg(long, num_args = 1..)]
    output: Vec<PathBuf>,
    /// Stop early after about this many seconds; the summary reports the spp taken.
    #[arg(long, value_name = "SECONDS")]
    time_budget: Option<f64>,
    /// Phong component selection strategy.
    #[arg(long, value_enum, default_value_t = SelectionArg::Reflectance)]
    selection: SelectionArg,
    /// How next-event estimation samples area lights.
    #[arg(long, value_enum, default_value_t = LightSamplingArg::SolidAngle)]
    light_sampling: LightSamplingArg,
    /// How next-event estimation chooses among the area lights.
    #[arg(long, value_enum, default_value_t = LightSelectionArg::Power)]
    light_selection: LightSelectionArg,
    /// RIS candidates per shading point (with --light-selection ris).
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u32).range(1..=1024))]
    ris_candidates: u32,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Write docs/cornell.png, docs/envmap.png and docs/pt-convergence.png (and print the figures).
    #[arg(long, conflicts_with_all = ["output", "generate_sky"])]
    report: bool,
    /// Write only the report's docs/pt-error-spectra.png (normalised error images at 1, 4
    /// and 16 spp of independent, sobol, zsobol over 8 seeds at 256 × 256, and their
    /// radially averaged power spectra); with --max-depth N, docs/pt-error-spectra-depth-N.png.
    #[arg(long, conflicts_with_all = ["output", "generate_sky", "report"])]
    error_spectra: bool,
    /// Write the procedural HDR sky (the envmap scene's) to this .exr file and exit.
    #[arg(long, value_name = "PATH")]
    generate_sky: Option<PathBuf>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<(), String> {
    if let Some(path) = &cli.generate_sky {
        let sky = pathtracer::sky::SkyParams::default().generate();
        pathtracer::image_io::write_image(path, &sky)?;
        println!(
            "wrote {} ({} × {} lat-long, linear RGB)",
            path.display(),
            sky.width,
            sky.height
        );
        return Ok(());
    }
    if cli.report {
        return pathtracer::report::write_report(&pathtracer::report::ReportConfig::full());
    }
    if cli.error_spectra {
        return pathtracer::report::write_error_spectra_report(
            &pathtracer::report::ReportConfig::full(),
            cli.max_depth,
        );
    }
    if let Some(budget) = cli.time_budget
        && !(budget.is_finite() && budget > 0.0)
    {
        return Err(format!(
            "--time-budget {budget} must be a positive number of seconds"
        ));
    }
    let scene = resolve_scene(&cli.scene);
    let mut job = load_job(&scene, cli.width, cli.height).map_err(|e| e.to_string())?;
    job.world.light_selection = match cli.light_selection {
        LightSelectionArg::Power => LightSelection::Power,
        LightSelectionArg::Ris => LightSelection::Ris {
            candidates: cli.ris_candidates,
        },
        LightSelectionArg::RisUniform => LightSelection::RisUniform {
            candidates: cli.ris_candidates,
        },
    };
    let options = RenderOptions {
        spp: cli.spp,
        sampler: cli.sampler,
        seed: cli.seed,
        path: PathSettings {
            max_depth: cli.max_depth.unwrap_or(job.integrator.max_depth),
            rr_depth: job.integrator.rr_depth,
            selection: cli.selection.into(),
            light_sampling: cli.light_sampling.into(),
        },
        time_budget: cli.time_budget,
        progress: !cli.quiet,
    };
    let outputs = if cli.output.is_empty() {
        default_outputs(&scene)
    } else {
        cli.output.clone()
    };
    for path in &outputs {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("exr" | "png") => {}
            _ => {
                return Err(format!(
                    "--output {}: the file must end in .exr or .png",
                    path.display()
                ));
            }
        }
    }
    let outcome = render(&job.world, &job.camera, &options)?;
    for path in &outputs {
        pathtracer::image_io::write_image(path, &outcome.image)?;
    }
    let mean = outcome.image.mean();
    let cpu = outcome
        .cpu_seconds
        .map(|c| format!(", render CPU {c:.2} s"))
        .unwrap_or_default();
    println!(
        "{}×{}, {} spp, sampler {}, {:.2} s, {:.2} M paths/s, mean RGB ({:.4}, {:.4}, {:.4}){cpu} → {}",
        outcome.image.width,
        outcome.image.height,
        outcome.spp,
        cli.sampler.name(),
        outcome.seconds,
        outcome.paths_per_second() / 1e6,
        mean.x,
        mean.y,
        mean.z,
        outputs
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    if outcome.dropped > 0 {
        eprintln!(
            "warning: {} samples were NaN or infinite and were left out",
            outcome.dropped
        );
    }
    Ok(())
}

/// The default scene path works from the repository root; from elsewhere, fall back to the
/// repository's copy.
fn resolve_scene(path: &Path) -> PathBuf {
    if path == Path::new("scenes/cornell-box.json") && !path.exists() {
        return pathtracer::scenes_dir().join("cornell-box.json");
    }
    path.to_owned()
}

fn default_outputs(scene: &Path) -> Vec<PathBuf> {
    let stem = scene
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("render");
    let stem = if stem == "cornell-box" {
        "cornell"
    } else {
        stem
    };
    vec![
        PathBuf::from(format!("{stem}.png")),
        PathBuf::from(format!("{stem}.exr")),
    ]
}

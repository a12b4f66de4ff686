//! The error images of low-spp renders and their radially averaged power spectra: how the
//! error of independent, Sobol and ZSobol samples is spread over the screen (white noise
//! against blue noise, Ahmed & Wonka 2020), as one picture for `--report`.
//!
//! The Cornell box at 256 × 256 is rendered with [`SEEDS`] seeds per sampler and sample
//! count. The error of one render is measured against the mean of the seeds, not against a
//! reference render: that removes what every sampler shares — the bias of the display clamp
//! (what a display shows is the luminance, Rec. 709 weights, of the image clamped to [0, 1];
//! the mean of a clamped estimate is not the clamped mean, and that bias is a smooth image
//! with low-frequency energy), and needs no high-spp reference. Subtracting the mean of `S`
//! independent renders scales each render's random error by `√((S − 1)/S)` and keeps its
//! spectrum's shape. The residual is then divided by its local RMS (over the seeds, in a
//! Gaussian window of σ = 2 pixels), so the lit walls, the shadows and the dark corners
//! weigh alike: the variance differs by orders of magnitude between them, and an
//! unnormalised spectrum is the spectrum of that variance map. The power spectrum is a
//! plain separable DFT, averaged over the seeds and radially in rings one frequency bin
//! wide; the figure printed is the fraction of the error energy (DC excluded) below 1/8
//! cycle per pixel, which is π/64 ≈ 0.049 for white noise.

use super::plot::{Series, log_log_plot};
use crate::image_io::{RgbImage, write_png_bytes};
use crate::render::{SamplerKind, render};
use crate::{load_job, scenes_dir};
use glam::Vec3;
use std::path::Path;

/// The samplers and sample counts of the picture.
const SAMPLERS: [SamplerKind; 3] = [
    SamplerKind::Independent,
    SamplerKind::Sobol,
    SamplerKind::Zsobol,
];
const COUNTS: [u32; 3] = [1, 4, 16];
/// Renders per sampler and count (seeds 1 … SEEDS).
pub const SEEDS: u64 = 8;
/// The image side.
pub const SIZE: u32 = 256;
/// The side of the central crop of each error image the picture shows.
const CROP: usize = 128;
/// The local RMS window's standard deviation, in pixels.
const ENVELOPE_SIGMA: f64 = 2.0;

/// Luminance of `image` clamped to [0, 1] as a display shows it, row-major.
pub fn displayed_luminance(image: &RgbImage) -> Vec<f64> {
    image
        .pixels
        .iter()
        .map(|p| {
            let d = p.clamp(Vec3::ZERO, Vec3::ONE);
            0.2126 * d.x as f64 + 0.7152 * d.y as f64 + 0.0722 * d.z as f64
        })
        .collect()
}

/// Separable Gaussian blur of a `size × size` image (clamped edges, radius 3σ).
fn blur(image: &[f64], size: usize, sigma: f64) -> Vec<f64> {
    let radius = (3.0 * sigma).ceil() as isize;
    let weights: Vec<f64> = (-radius..=radius)
        .map(|k| (-(k * k) as f64 / (2.0 * sigma * sigma)).exp())
        .collect();
    let norm: f64 = weights.iter().sum();
    let pass = |input: &[f64], horizontal: bool| -> Vec<f64> {
        let mut out = vec![0.0; size * size];
        for y in 0..size {
            for x in 0..size {
                let mut acc = 0.0;
                for (k, w) in (-radius..=radius).zip(&weights) {
                    let at = |c: usize| (c as isize + k).clamp(0, size as isize - 1) as usize;
                    acc += w * if horizontal {
                        input[y * size + at(x)]
                    } else {
                        input[at(y) * size + x]
                    };
                }
                out[y * size + x] = acc / norm;
            }
        }
        out
    };
    pass(&pass(image, true), false)
}

/// The renders' residuals against their mean, each divided by the local RMS of all of them:
/// `n_s = (L_s − m) / √(blur(Σ_s (L_s − m)² / (S − 1)))`, 0 where that RMS is 0 (a region
/// every render shows alike, such as the clamped light).
pub fn normalised_residuals(renders: &[Vec<f64>], size: usize) -> Vec<Vec<f64>> {
    let count = renders.len() as f64;
    let mean: Vec<f64> = (0..size * size)
        .map(|i| renders.iter().map(|r| r[i]).sum::<f64>() / count)
        .collect();
    let residuals: Vec<Vec<f64>> = renders
        .iter()
        .map(|r| r.iter().zip(&mean).map(|(v, m)| v - m).collect())
        .collect();
    let variance: Vec<f64> = (0..size * size)
        .map(|i| residuals.iter().map(|r| r[i] * r[i]).sum::<f64>() / (count - 1.0).max(1.0))
        .collect();
    let envelope = blur(&variance, size, ENVELOPE_SIGMA);
    residuals
        .iter()
        .map(|r| {
            r.iter()
                .zip(&envelope)
                .map(|(v, e)| if *e > 1e-12 { v / e.sqrt() } else { 0.0 })
                .collect()
        })
        .collect()
}

/// |DFT|² of a `size × size` real image (separable, O(size³)).
pub fn power_spectrum(image: &[f64], size: usize) -> Vec<f64> {
    let twiddle: Vec<(f64, f64)> = (0..size)
        .map(|k| {
            let a = -2.0 * core::f64::consts::PI * k as f64 / size as f64;
            (a.cos(), a.sin())
        })
        .collect();
    let dft = |input: &[(f64, f64)]| -> Vec<(f64, f64)> {
        (0..size)
            .map(|k| {
                input
                    .iter()
                    .enumerate()
                    .fold((0.0, 0.0), |(re, im), (n, &(x, y))| {
                        let (c, s) = twiddle[(k * n) % size];
                        (re + x * c - y * s, im + x * s + y * c)
                    })
            })
            .collect()
    };
    let mut rows: Vec<(f64, f64)> = Vec::with_capacity(size * size);
    for row in image.chunks(size) {
        let input: Vec<(f64, f64)> = row.iter().map(|&v| (v, 0.0)).collect();
        rows.extend(dft(&input));
    }
    let mut power = vec![0.0; size * size];
    for x in 0..size {
        let column: Vec<(f64, f64)> = (0..size).map(|y| rows[y * size + x]).collect();
        for (y, (re, im)) in dft(&column).into_iter().enumerate() {
            power[y * size + x] = re * re + im * im;
        }
    }
    power
}

/// Frequency of DFT bin `k` of `size`, in cycles per pixel, in [−½, ½).
fn frequency(k: usize, size: usize) -> f64 {
    let k = if k >= size / 2 {
        k as f64 - size as f64
    } else {
        k as f64
    };
    k / size as f64
}

/// Mean power in rings of width 1/size (ring r: radius in [r, r + 1)/size), r = 1 … size/2 − 1.
pub fn radial_average(power: &[f64], size: usize) -> Vec<(f64, f64)> {
    let rings = size / 2;
    let (mut sum, mut count) = (vec![0.0; rings], vec![0u32; rings]);
    for v in 0..size {
        for u in 0..size {
            let ring = (frequency(u, size).hypot(frequency(v, size)) * size as f64) as usize;
            if ring < rings {
                sum[ring] += power[v * size + u];
                count[ring] += 1;
            }
        }
    }
    (1..rings)
        .map(|r| {
            (
                (r as f64 + 0.5) / size as f64,
                sum[r] / count[r].max(1) as f64,
            )
        })
        .collect()
}

/// Fraction of the energy (DC excluded) at radius below 1/8 cycle per pixel.
pub fn low_frequency_fraction(power: &[f64], size: usize) -> f64 {
    let (mut low, mut total) = (0.0, 0.0);
    for v in 0..size {
        for u in 0..size {
            if (u, v) == (0, 0) {
                continue;
            }
            total += power[v * size + u];
            if frequency(u, size).hypot(frequency(v, size)) < 0.125 {
                low += power[v * size + u];
            }
        }
    }
    low / total
}

/// Renders the Cornell box at [`SIZE`]² (its path depth, or `max_depth`) with [`SEEDS`]
/// seeds at 1, 4 and 16 spp with each sampler, and writes `out`: the normalised errors of
/// seed 1, central 128² (rows: spp; columns: sampler; grey = 0, black and white = ∓2 local
/// RMS) above the log-log plot of the radial spectra
/// averaged over the seeds. Prints the low-frequency fractions as a Markdown table, with the
/// figure before the local normalisation (residual only) beside it.
pub fn write_error_spectra(out: &Path, max_depth: Option<u32>) -> Result<(), String> {
    let mut job = load_job(
        &scenes_dir().join("cornell-box.json"),
        Some(SIZE),
        Some(SIZE),
    )
    .map_err(|e| e.to_string())?;
    if let Some(depth) = max_depth {
        job.integrator.max_depth = depth;
    }
    let size = SIZE as usize;
    // (spp, sampler, seed-1 normalised error, seed-mean power, seed-mean residual power)
    let mut cells = Vec::new();
    for &spp in &COUNTS {
        for &sampler in &SAMPLERS {
            let mut renders = Vec::new();
            for seed in 1..=SEEDS {
                let options = crate::report::options(&job, spp, sampler, seed, false);
                let outcome = render(&job.world, &job.camera, &options)?;
                renders.push(displayed_luminance(&outcome.image));
            }
            let normalised = normalised_residuals(&renders, size);
            let mean_power = |images: &[Vec<f64>]| -> Vec<f64> {
                let mut sum = vec![0.0; size * size];
                for image in images {
                    for (acc, p) in sum.iter_mut().zip(power_spectrum(image, size)) {
                        *acc += p / images.len() as f64;
                    }
                }
                sum
            };
            let mean = renders.iter().fold(vec![0.0; size * size], |acc, r| {
                acc.iter()
                    .zip(r)
                    .map(|(a, v)| a + v / SEEDS as f64)
                    .collect()
            });
            let residuals: Vec<Vec<f64>> = renders
                .iter()
                .map(|r| r.iter().zip(&mean).map(|(v, m)| v - m).collect())
                .collect();
            cells.push((
                spp,
                sampler,
                normalised[0].clone(),
                mean_power(&normalised),
                mean_power(&residuals),
            ));
        }
    }
    // The central CROP² pixels of each image, each drawn 2 × 2, in 17 grey levels (the
    // picture stays small; the spectra use the whole image at full precision).
    let (crop, zoom) = (CROP.min(size), 2);
    let corner = (size - crop) / 2;
    let tile = crop * zoom;
    let width = tile * SAMPLERS.len();
    let mut rgb = vec![255u8; width * tile * COUNTS.len() * 3];
    for (i, (_, _, error, _, _)) in cells.iter().enumerate() {
        let (row, column) = (i / SAMPLERS.len(), i % SAMPLERS.len());
        for y in 0..tile {
            for x in 0..tile {
                let e = error[(corner + y / zoom) * size + corner + x / zoom] / 2.0;
                let grey = ((8.0 + 8.0 * e.clamp(-1.0, 1.0)).round() * 15.9375) as u8;
                let at = ((row * tile + y) * width + column * tile + x) * 3;
                rgb[at..at + 3].copy_from_slice(&[grey; 3]);
            }
        }
    }
    let colors = [[150, 110, 60], [0, 170, 190], [0, 0, 0]];
    println!(
        "| sampler | spp | energy below 1/8 cycle/pixel, normalised (white 0.049) | residual only |"
    );
    println!("|---|---|---|---|");
    let mut series = Vec::new();
    for (i, (spp, sampler, _, power, residual_power)) in cells.iter().enumerate() {
        println!(
            "| {} | {spp} | {:.3} | {:.3} |",
            sampler.name(),
            low_frequency_fraction(power, size),
            low_frequency_fraction(residual_power, size)
        );
        if *spp == 4 {
            continue;
        }
        series.push(Series {
            label: format!("{} {spp} spp", sampler.name()),
            color: colors[i % SAMPLERS.len()],
            points: radial_average(power, size),
            dashed: *spp == 16,
        });
    }
    let plot_height = 480;
    let plot = log_log_plot(
        width as u32,
        plot_height,
        &format!(
            "Normalised error power, radial mean of {SEEDS} seeds (solid 1 spp, dashed 16 spp)"
        ),
        "cycles per pixel",
        "power",
        &series,
    )?;
    rgb.extend(plot);
    let height = (tile * COUNTS.len()) as u32 + plot_height;
    write_png_bytes(out, width as u32, height, rgb)?;
    println!(
        "{}: normalised error images (columns independent, sobol, zsobol; rows 1, 4, 16 spp) and spectra",
        out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{low_frequency_fraction, normalised_residuals, power_spectrum};

    /// Renders that share a bias and whose noise is 100× larger on the right half: the
    /// normalised residuals have no bias left and unit RMS on both halves (away from the
    /// edge between them, where the window mixes the two).
    #[test]
    fn normalised_residuals_remove_the_shared_bias_and_the_variance_map() {
        let size = 32;
        let noise = |seed: u32, i: usize| {
            let mut x = seed.wrapping_mul(0x9e37_79b9) ^ (i as u32).wrapping_mul(0x85eb_ca6b);
            x ^= x >> 16;
            x = x.wrapping_mul(0x7feb_352d);
            x ^= x >> 15;
            x = x.wrapping_mul(0x846c_a68b);
            x ^= x >> 16;
            // Uniform on [−√3, √3): unit variance.
            (x as f64 / 4_294_967_296.0 - 0.5) * 2.0 * 3f64.sqrt()
        };
        let renders: Vec<Vec<f64>> = (0..8)
            .map(|seed| {
                (0..size * size)
                    .map(|i| {
                        let (x, y) = (i % size, i / size);
                        let bias = 0.3 * (x as f64 / 5.0).sin() + 0.1 * y as f64;
                        let sigma = if x < size / 2 { 0.01 } else { 1.0 };
                        bias + sigma * noise(seed, i)
                    })
                    .collect()
            })
            .collect();
        let normalised = normalised_residuals(&renders, size);
        let rms = |columns: core::ops::Range<usize>| {
            let values: Vec<f64> = normalised
                .iter()
                .flat_map(|n| {
                    (0..size * size)
                        .filter(|i| columns.contains(&(i % size)))
                        .map(|i| n[i])
                        .collect::<Vec<_>>()
                })
                .collect();
            (values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64).sqrt()
        };
        let (left, right) = (rms(0..size / 2 - 6), rms(size / 2 + 6..size));
        assert!((0.8..1.2).contains(&left), "left {left}");
        assert!((0.8..1.2).contains(&right), "right {right}");
        for i in 0..size * size {
            let mean: f64 = normalised.iter().map(|n| n[i]).sum::<f64>() / 8.0;
            assert!(mean.abs() < 1e-9, "bias left at {i}: {mean}");
        }
    }

    #[test]
    fn a_single_frequency_puts_its_energy_in_its_two_bins() {
        let size = 16;
        let image: Vec<f64> = (0..size * size)
            .map(|i| (2.0 * core::f64::consts::PI * 3.0 * (i % size) as f64 / size as f64).cos())
            .collect();
        let power = power_spectrum(&image, size);
        let total: f64 = power.iter().sum();
        assert!((power[3] + power[size - 3]) / total > 0.999_999);
        // 3/16 cycle per pixel is above 1/8: no low-frequency energy.
        assert!(low_frequency_fraction(&power, size) < 1e-9);
    }
}

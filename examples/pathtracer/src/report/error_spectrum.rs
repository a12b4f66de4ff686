//! The error images of low-spp renders and their radially averaged power spectra: how the
//! error of independent, Sobol and ZSobol samples is spread over the screen (white noise
//! against blue noise, Ahmed & Wonka 2020), as one picture for `--report`.
//!
//! The error image is the luminance (Rec. 709 weights) of render − reference, both clamped
//! to [0, 1] as a display shows them (unclamped, a few fireflies carry most of the energy
//! and their spectrum is flat whatever the sampler). Its power
//! spectrum is a plain separable DFT (the images are small: 64² or 128²), radially averaged
//! in rings one frequency bin wide; the figure printed is the fraction of the error energy
//! (DC excluded) below 1/8 cycle per pixel, which is π/64 ≈ 0.049 for white noise.

use super::plot::{Series, log_log_plot};
use crate::Job;
use crate::image_io::{RgbImage, write_png_bytes};
use crate::render::{SamplerKind, render};
use glam::Vec3;
use std::path::Path;

/// The samplers and sample counts of the picture.
const SAMPLERS: [SamplerKind; 3] = [
    SamplerKind::Independent,
    SamplerKind::Sobol,
    SamplerKind::Zsobol,
];
const COUNTS: [u32; 2] = [1, 4];

/// Luminance of `image − reference`, row-major.
pub fn error_image(image: &RgbImage, reference: &RgbImage) -> Vec<f64> {
    image
        .pixels
        .iter()
        .zip(&reference.pixels)
        .map(|(a, b)| {
            // What a display shows: both clamped to [0, 1] (a firefly is one bright pixel).
            let d = a.clamp(Vec3::ZERO, Vec3::ONE) - b.clamp(Vec3::ZERO, Vec3::ONE);
            0.2126 * d.x as f64 + 0.7152 * d.y as f64 + 0.0722 * d.z as f64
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

/// Renders the Cornell box of `job` (square, `size`) at 1 and 4 spp with each sampler, and
/// writes `out`: the six error images (rows: spp; columns: sampler; grey = 0, scaled to the
/// 1-spp independent image's RMS) above the log-log plot of their radial spectra. Prints the
/// low-frequency fractions as a Markdown table.
pub fn write_error_spectra(job: &Job, reference: &RgbImage, out: &Path) -> Result<(), String> {
    let size = reference.width as usize;
    let mut images = Vec::new();
    for &spp in &COUNTS {
        for &sampler in &SAMPLERS {
            let options = crate::report::options(job, spp, sampler, 3, false);
            let outcome = render(&job.world, &job.camera, &options)?;
            images.push((spp, sampler, error_image(&outcome.image, reference)));
        }
    }
    let scale = {
        let e = &images[0].2;
        (e.iter().map(|v| v * v).sum::<f64>() / e.len() as f64)
            .sqrt()
            .max(1e-12)
    };
    let zoom = (256 / size).max(1);
    let tile = size * zoom;
    let width = tile * SAMPLERS.len();
    let mut rgb = vec![255u8; width * tile * COUNTS.len() * 3];
    for (i, (_, _, error)) in images.iter().enumerate() {
        let (row, column) = (i / SAMPLERS.len(), i % SAMPLERS.len());
        for y in 0..tile {
            for x in 0..tile {
                let e = error[(y / zoom) * size + x / zoom] / (2.0 * scale);
                let grey = (127.5 + 127.5 * e.clamp(-1.0, 1.0)) as u8;
                let at = ((row * tile + y) * width + column * tile + x) * 3;
                rgb[at..at + 3].copy_from_slice(&[grey; 3]);
            }
        }
    }
    let colors = [[150, 110, 60], [0, 170, 190], [0, 0, 0]];
    println!("| sampler | spp | error energy below 1/8 cycle/pixel (white: 0.049) |");
    println!("|---|---|---|");
    let mut series = Vec::new();
    for (i, (spp, sampler, error)) in images.iter().enumerate() {
        let power = power_spectrum(error, size);
        println!(
            "| {} | {spp} | {:.3} |",
            sampler.name(),
            low_frequency_fraction(&power, size)
        );
        series.push(Series {
            label: format!("{} {spp} spp", sampler.name()),
            color: colors[i % SAMPLERS.len()],
            points: radial_average(&power, size),
            dashed: *spp == 4,
        });
    }
    let plot_height = 480;
    let plot = log_log_plot(
        width as u32,
        plot_height,
        "Error power spectra, radial mean (solid 1 spp, dashed 4 spp)",
        "cycles per pixel",
        "power",
        &series,
    )?;
    rgb.extend(plot);
    let height = (tile * COUNTS.len()) as u32 + plot_height;
    write_png_bytes(out, width as u32, height, rgb)?;
    println!(
        "{}: error images (columns independent, sobol, zsobol; rows 1, 4 spp) and spectra",
        out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{low_frequency_fraction, power_spectrum};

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

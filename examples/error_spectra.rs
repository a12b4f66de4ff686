//! How each sampler spreads its error over the screen: the error images of per-pixel
//! estimates and their radially averaged power spectra (issue #16).
//!
//! Each pixel of a 128 × 128 grid estimates `∫∫ e^{−x²−y²}(1 + xy)` over [0, 1)² from the
//! sampler's first 2D request, as `tests/sampler_blue_noise.rs` does; the exact integral is
//! subtracted. The picture (`docs/error-spectra.png`, or the first argument) shows, for
//! Independent, Sobol, ZSobol and Lattice at 1, 4 and 16 spp, the error image of seed 0
//! (grey is 0, ±2 of the image's own RMS error saturate, so the texture is comparable while
//! the RMS is printed above each tile) and, per sample count, the radial mean of the power
//! spectrum averaged over 8 seeds, divided by the image's mean power: white noise is flat
//! at 1, blue noise starts low and rises to the high frequencies. Prints the low-frequency
//! fractions (energy below 1/8 cycle per pixel; white noise π/64 ≈ 0.049) and the RMS errors.
//!
//! ```sh
//! cargo run --release --example error_spectra
//! ```

use plotters::prelude::*;
use vzorek::sampler::{Independent, Lattice, Sampler, Sobol, ZSobol};

#[path = "../tests/support/error_spectrum.rs"]
mod error_spectrum;
use error_spectrum::{SIZE, error_image, frequency, power_spectrum};

const COUNTS: [u32; 3] = [1, 4, 16];
const SEEDS: u64 = 8;
/// Each error image pixel is drawn as ZOOM × ZOOM screen pixels.
const ZOOM: usize = 2;

type MakeSampler = fn(u32, u64) -> Box<dyn Sampler>;

fn samplers() -> [(&'static str, RGBColor, MakeSampler); 4] {
    [
        ("Independent", RGBColor(150, 110, 60), |n, s| {
            Box::new(Independent::new(n, s).unwrap())
        }),
        ("Sobol", RGBColor(0, 150, 190), |n, s| {
            Box::new(Sobol::new(n, s).unwrap())
        }),
        ("ZSobol", RGBColor(0, 0, 0), |n, s| {
            Box::new(ZSobol::new(n, s).unwrap())
        }),
        ("Lattice", RGBColor(200, 60, 140), |n, s| {
            Box::new(Lattice::new(n, s).unwrap())
        }),
    ]
}

/// Radial mean of `power` in rings of width 1/SIZE (ring r = radius in [r, r + 1)/SIZE,
/// r = 1 … SIZE/2 − 1, plotted at the ring's centre), each divided by the mean power of the
/// non-DC bins (white noise: 1 everywhere), and the fraction of the energy below 1/8.
fn radial_profile(power: &[f64]) -> (Vec<(f64, f64)>, f64) {
    let rings = SIZE / 2;
    let (mut sum, mut count) = (vec![0.0; rings], vec![0u32; rings]);
    let (mut low, mut total) = (0.0, 0.0);
    for v in 0..SIZE {
        for u in 0..SIZE {
            if (u, v) == (0, 0) {
                continue;
            }
            let r = frequency(u).hypot(frequency(v));
            let p = power[v * SIZE + u];
            total += p;
            if r < 0.125 {
                low += p;
            }
            let ring = (r * SIZE as f64) as usize;
            if ring < rings {
                sum[ring] += p;
                count[ring] += 1;
            }
        }
    }
    let mean = total / (SIZE * SIZE - 1) as f64;
    let profile = (1..rings)
        .map(|r| {
            (
                (r as f64 + 0.5) / SIZE as f64,
                sum[r] / count[r].max(1) as f64 / mean,
            )
        })
        .collect();
    (profile, low / total)
}

fn rms(image: &[f64]) -> f64 {
    (image.iter().map(|v| v * v).sum::<f64>() / image.len() as f64).sqrt()
}

struct Cell {
    name: &'static str,
    colour: RGBColor,
    spp: u32,
    image: Vec<f64>,
    profile: Vec<(f64, f64)>,
    fraction: f64,
    rms: f64,
}

fn measure() -> Vec<Cell> {
    let mut cells = Vec::new();
    for &spp in &COUNTS {
        for (name, colour, make) in samplers() {
            let mut profile = vec![(0.0, 0.0); SIZE / 2 - 1];
            let (mut fraction, mut square, mut first) = (0.0, 0.0, Vec::new());
            for seed in 0..SEEDS {
                let image = error_image(&mut *make(spp, seed), spp);
                let (p, f) = radial_profile(&power_spectrum(&image));
                for (acc, (r, v)) in profile.iter_mut().zip(p) {
                    *acc = (r, acc.1 + v / SEEDS as f64);
                }
                fraction += f / SEEDS as f64;
                square += rms(&image).powi(2) / SEEDS as f64;
                if seed == 0 {
                    first = image;
                }
            }
            cells.push(Cell {
                name,
                colour,
                spp,
                image: first,
                profile,
                fraction,
                rms: square.sqrt(),
            });
        }
    }
    cells
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/error-spectra.png".into());
    let cells = measure();
    let columns = samplers().len();
    let tile = SIZE * ZOOM;
    let (label, gap, plot_height) = (24usize, 8usize, 360u32);
    let width = columns * (tile + gap) + gap;
    let image_height = COUNTS.len() * (tile + label + gap);
    let root = BitMapBackend::new(&path, (width as u32, image_height as u32 + plot_height))
        .into_drawing_area();
    root.fill(&WHITE)?;
    let (images, plots) = root.split_vertically(image_height as u32);
    for (i, cell) in cells.iter().enumerate() {
        let (row, column) = (i / columns, i % columns);
        let (x0, y0) = (gap + column * (tile + gap), row * (tile + label + gap));
        images.draw(&Text::new(
            format!(
                "{} {} spp, RMS {:.1e}",
                cell.name,
                cell.spp,
                rms(&cell.image)
            ),
            (x0 as i32, y0 as i32 + 4),
            ("sans-serif", 16),
        ))?;
        let scale = 2.0 * rms(&cell.image).max(1e-300);
        for y in 0..tile {
            for x in 0..tile {
                let e = cell.image[(y / ZOOM) * SIZE + x / ZOOM] / scale;
                // 17 grey levels: the picture compresses (the spectra use full precision).
                let grey = ((8.0 + 8.0 * e.clamp(-1.0, 1.0)).round() * 15.9375) as u8;
                images.draw_pixel(
                    ((x0 + x) as i32, (y0 + label + y) as i32),
                    &RGBColor(grey, grey, grey),
                )?;
            }
        }
    }
    for (panel, &spp) in plots.split_evenly((1, COUNTS.len())).iter().zip(&COUNTS) {
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{spp} spp: radial power / mean power ({SEEDS} seeds)"),
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(0.0..0.5f64, (0.001..10.0f64).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("cycles per pixel")
            .y_label_formatter(&|v| format!("{v}"))
            .draw()?;
        // White noise, and the 1/8 cycle per pixel bound of the low-frequency fraction.
        chart.draw_series(DashedLineSeries::new(
            [(0.0, 1.0), (0.5, 1.0)],
            6,
            4,
            BLACK.mix(0.5).stroke_width(1),
        ))?;
        chart.draw_series(DashedLineSeries::new(
            [(0.125, 0.001), (0.125, 10.0)],
            3,
            3,
            BLACK.mix(0.5).stroke_width(1),
        ))?;
        for cell in cells.iter().filter(|c| c.spp == spp) {
            let style = cell.colour.stroke_width(2);
            let points = cell.profile.iter().map(|&(r, v)| (r, v.clamp(0.001, 10.0)));
            chart
                .draw_series(LineSeries::new(points, style))?
                .label(format!("{} ({:.3})", cell.name, cell.fraction))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw()?;
    }
    root.present()?;
    println!("| sampler | spp | energy below 1/8 cycle/pixel (white 0.049) | RMS error |");
    println!("|---|---|---|---|");
    for cell in &cells {
        println!(
            "| {} | {} | {:.4} | {:.2e} |",
            cell.name, cell.spp, cell.fraction, cell.rms
        );
    }
    println!("\nwrote {path}");
    Ok(())
}

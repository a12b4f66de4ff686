//! Blue noise, measured: the spectrum of the error image of per-pixel estimates.
//!
//! Each of 128 × 128 pixels estimates the integral of a fixed smooth 2D function over the
//! unit square with `N` samples (the sampler's 2D request at dimension 0); the truth is
//! subtracted, the error image Fourier-transformed (rustfft), the power spectrum radially
//! averaged, and the figure reported is the fraction of the error's energy (DC excluded)
//! at radius below 1/8 cycle per pixel (a quarter of the Nyquist frequency). White noise
//! spreads its energy evenly over the frequency plane, so its fraction is the share of the
//! plane inside that radius, π/64 ≈ 0.049; blue noise has much less.

use vzorek::sampler::{Independent, Lattice, Sampler, Sobol, ZSobol};

#[path = "support/error_spectrum.rs"]
mod error_spectrum;
use error_spectrum::{SIZE, error_image, frequency, power_spectrum};

/// The fraction of the error energy (DC excluded) at radius below `radius` cycles per pixel.
fn low_frequency_fraction(image: &[f64], radius: f64) -> f64 {
    let power = power_spectrum(image);
    let (mut low, mut total) = (0.0, 0.0);
    for v in 0..SIZE {
        for u in 0..SIZE {
            if u == 0 && v == 0 {
                continue;
            }
            let r = frequency(u).hypot(frequency(v));
            total += power[v * SIZE + u];
            if r < radius {
                low += power[v * SIZE + u];
            }
        }
    }
    low / total
}

/// The radially averaged power spectrum: mean power in rings of width 1/SIZE.
fn radial_average(image: &[f64]) -> Vec<f64> {
    let power = power_spectrum(image);
    let rings = SIZE / 2;
    let (mut sum, mut count) = (vec![0.0; rings], vec![0u32; rings]);
    for v in 0..SIZE {
        for u in 0..SIZE {
            let ring = (frequency(u).hypot(frequency(v)) * SIZE as f64) as usize;
            if ring < rings {
                sum[ring] += power[v * SIZE + u];
                count[ring] += 1;
            }
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(s, &c)| s / c.max(1) as f64)
        .collect()
}

const RADIUS: f64 = 1.0 / 8.0;
/// The white-noise figure: bins with r < 1/8 among the SIZE² − 1 non-DC ones.
fn white_fraction() -> f64 {
    let mut inside = 0u32;
    for v in 0..SIZE {
        for u in 0..SIZE {
            if (u, v) != (0, 0) && frequency(u).hypot(frequency(v)) < RADIUS {
                inside += 1;
            }
        }
    }
    inside as f64 / (SIZE * SIZE - 1) as f64
}

/// Mean of the fraction over `seeds` seeds of `make`'s sampler.
/// A sampler of `spp` samples per pixel and a seed.
type MakeSampler = fn(u32, u64) -> Box<dyn Sampler>;

fn mean_fraction(make: MakeSampler, spp: u32, seeds: u64) -> f64 {
    (0..seeds)
        .map(|seed| low_frequency_fraction(&error_image(&mut *make(spp, seed), spp), RADIUS))
        .sum::<f64>()
        / seeds as f64
}

fn independent(spp: u32, seed: u64) -> Box<dyn Sampler> {
    Box::new(Independent::new(spp, seed).unwrap())
}
fn sobol(spp: u32, seed: u64) -> Box<dyn Sampler> {
    Box::new(Sobol::new(spp, seed).unwrap())
}
fn zsobol(spp: u32, seed: u64) -> Box<dyn Sampler> {
    Box::new(ZSobol::new(spp, seed).unwrap())
}
fn lattice(spp: u32, seed: u64) -> Box<dyn Sampler> {
    Box::new(Lattice::new(spp, seed).unwrap())
}

#[test]
fn white_noise_fraction_is_the_share_of_the_plane_inside_the_radius() {
    let white = white_fraction();
    assert!(
        (white - core::f64::consts::PI / 64.0).abs() < 0.002,
        "{white}"
    );
}

#[test]
fn independent_error_is_white_noise() {
    // The fraction of a white image is a ratio of sums of ~800 and ~16000 exponential
    // bins: its standard deviation is about white·√(1/800) ≈ 0.0017 per image; the mean
    // of 4 seeds within ±0.006 (≈ 7σ) of π/64 fails with probability far below 10⁻⁶.
    let white = white_fraction();
    for spp in [1u32, 4] {
        let f = mean_fraction(independent, spp, 4);
        assert!(
            (f - white).abs() < 0.006,
            "Independent at {spp} spp: {f} vs {white}"
        );
    }
}

#[test]
fn padded_sobol_error_is_near_white_because_it_does_not_correlate_pixels() {
    let white = white_fraction();
    for spp in [1u32, 4] {
        let f = mean_fraction(sobol, spp, 4);
        assert!(
            (f - white).abs() < 0.01,
            "Sobol at {spp} spp: {f} vs {white}"
        );
    }
}

#[test]
fn zsobol_error_is_blue_noise_at_low_sample_counts() {
    // Measured (8 seeds, BENCHMARKS.md): 0.0059–0.0071 at 1, 2, 4, 16 spp against white
    // 0.049. The bound, 0.012 (a quarter of white), holds with a margin of ~2x; a ZSobol
    // whose pixels are not correlated (per-pixel coordinate scrambles) measures ≈ 0.050 and
    // fails.
    for spp in [1u32, 2, 4, 16] {
        let f = mean_fraction(zsobol, spp, 4);
        assert!(f < 0.012, "ZSobol at {spp} spp: {f} vs white 0.049");
    }
}

#[test]
fn zsobol_radial_spectrum_rises_from_low_to_high_frequency() {
    let image = error_image(&mut *zsobol(1, 3), 1);
    let rings = radial_average(&image);
    let low: f64 = rings[1..8].iter().sum::<f64>() / 7.0;
    let high: f64 = rings[40..64].iter().sum::<f64>() / 24.0;
    assert!(high > 4.0 * low, "low {low} high {high}");
}

/// The table of BENCHMARKS.md (8 seeds each), printed with `--nocapture`:
/// `cargo test --release --test sampler_blue_noise table -- --nocapture`. Lattice is no
/// blue-noise sampler (its shifts are per pixel): it must be near white too.
#[test]
fn low_frequency_fraction_table_orders_zsobol_below_the_white_samplers() {
    let white = white_fraction();
    println!("| sampler | 1 spp | 2 spp | 4 spp | 16 spp |");
    println!("|---|---|---|---|---|");
    let samplers: [(&str, MakeSampler); 4] = [
        ("Independent", independent),
        ("Sobol", sobol),
        ("ZSobol", zsobol),
        ("Lattice", lattice),
    ];
    for (name, make) in samplers {
        let row: Vec<f64> = [1u32, 2, 4, 16]
            .iter()
            .map(|&spp| mean_fraction(make, spp, 8))
            .collect();
        let cells: Vec<String> = row.iter().map(|f| format!("{f:.4}")).collect();
        println!("| {name} | {} |", cells.join(" | "));
        for f in row {
            if name == "ZSobol" {
                assert!(f < 0.012, "{name}: {f}");
            } else {
                assert!((f - white).abs() < 0.01, "{name}: {f}");
            }
        }
    }
}

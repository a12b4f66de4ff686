//! The blue-noise measurement shared by `tests/sampler_blue_noise.rs` and
//! `examples/error_spectra.rs` (which includes it by `#[path]`): a 128 × 128 grid of
//! per-pixel estimates of one smooth 2D integral, the error image against its exact value,
//! and the image's power spectrum.

use glam::UVec2;
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;
use vzorek::sampler::Sampler;

/// The error image is `SIZE × SIZE` pixels.
pub const SIZE: usize = 128;

/// A smooth, non-separable integrand with its exact integral over [0, 1)².
pub fn integrand(x: f64, y: f64) -> f64 {
    (-(x * x + y * y)).exp() * (1.0 + x * y)
}
/// The exact integral of [`integrand`] over the unit square.
pub fn truth() -> f64 {
    // ∫∫ e^{-x²-y²} dx dy + ∫∫ x y e^{-x²-y²} dx dy over the unit square.
    let e = libm::erf(1.0) * core::f64::consts::PI.sqrt() / 2.0;
    let g = (1.0 - (-1.0f64).exp()) / 2.0;
    e * e + g * g
}

/// The error image of `sampler` at `spp` samples per pixel.
pub fn error_image(sampler: &mut dyn Sampler, spp: u32) -> Vec<f64> {
    let t = truth();
    let mut image = vec![0.0; SIZE * SIZE];
    for y in 0..SIZE {
        for x in 0..SIZE {
            let mut sum = 0.0;
            for i in 0..spp {
                sampler.start_pixel_sample(UVec2::new(x as u32, y as u32), i);
                let u = sampler.next_2d();
                sum += integrand(u.x as f64, u.y as f64);
            }
            image[y * SIZE + x] = sum / spp as f64 - t;
        }
    }
    image
}

/// The power spectrum of `image` (SIZE × SIZE), frequencies in cycles per pixel.
pub fn power_spectrum(image: &[f64]) -> Vec<f64> {
    let mut planner = FftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(SIZE);
    let mut data: Vec<Complex<f64>> = image.iter().map(|&v| Complex::new(v, 0.0)).collect();
    for row in data.chunks_mut(SIZE) {
        fft.process(row);
    }
    let mut column = vec![Complex::new(0.0, 0.0); SIZE];
    for x in 0..SIZE {
        for y in 0..SIZE {
            column[y] = data[y * SIZE + x];
        }
        fft.process(&mut column);
        for y in 0..SIZE {
            data[y * SIZE + x] = column[y];
        }
    }
    data.iter().map(|c| c.norm_sqr()).collect()
}

/// Frequency of FFT bin `k` in cycles per pixel, in [-½, ½).
pub fn frequency(k: usize) -> f64 {
    let k = if k >= SIZE / 2 {
        k as f64 - SIZE as f64
    } else {
        k as f64
    };
    k / SIZE as f64
}

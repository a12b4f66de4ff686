//! Panel 4: RMSE against `N` on a 2D integrand, and the error image of a low sample count
//! with its radially averaged power spectrum.

use crate::Global;
use crate::samplers::AnySampler;
use glam::{UVec2, Vec2};

/// The integrands on `[0, 1)²` and their exact integrals.
///
/// 0: `exp(−x² − y²)`, integral `(√π/2 · erf 1)²`; 1: the quarter disk `x² + y² < 1`,
/// `π/4`; 2: the diagonal step `x + y < 1`, `1/2`; 3: `x·y`, `1/4`.
pub fn integrand(which: u32, p: Vec2) -> f32 {
    match which {
        0 => libm::expf(-p.x * p.x - p.y * p.y),
        1 => (p.x * p.x + p.y * p.y < 1.0) as u32 as f32,
        2 => (p.x + p.y < 1.0) as u32 as f32,
        _ => p.x * p.y,
    }
}

/// The exact integral of [`integrand`] `which`.
pub fn exact(which: u32) -> f64 {
    match which {
        // (∫₀¹ e^{−x²} dx)² = (√π/2 · erf 1)², erf 1 = 0.842 700 792 949 714 9.
        0 => {
            let one_d = 0.886_226_925_452_758_f64 * 0.842_700_792_949_714_9;
            one_d * one_d
        }
        1 => core::f64::consts::FRAC_PI_4,
        2 => 0.5,
        _ => 0.25,
    }
}

/// The root-mean-square error of the `n`-sample estimate (`samples_per_pixel = n`, pixel
/// (0, 0)) of integrand `which` over `trials` seeds `0..trials`; −1 for an unknown sampler.
#[unsafe(no_mangle)]
pub extern "C" fn vz_rmse(kind: u32, which: u32, n: u32, trials: u32, scramble: u32) -> f64 {
    let (n, trials) = (n.max(1), trials.clamp(1, 4096));
    let truth = exact(which);
    let mut sum_squared = 0.0f64;
    for t in 0..trials {
        let Some(mut s) = AnySampler::new(kind, n, u64::from(t), scramble != 0) else {
            return -1.0;
        };
        let mut sum = 0.0f64;
        for i in 0..n {
            s.start(UVec2::ZERO, i);
            sum += f64::from(integrand(which, s.next_2d()));
        }
        let e = sum / f64::from(n) - truth;
        sum_squared += e * e;
    }
    libm::sqrt(sum_squared / f64::from(trials))
}

/// The largest error image side.
pub const MAX_RES: usize = 128;
static ERROR: Global<[f32; MAX_RES * MAX_RES]> = Global::new([0.0; MAX_RES * MAX_RES]);
/// Radial bins of the spectrum: `0..MAX_RES / 2`, radius in frequency units.
static RADIAL: Global<[f32; MAX_RES / 2]> = Global::new([0.0; MAX_RES / 2]);

/// Address of the error image (`res²` `f32`, row-major).
#[unsafe(no_mangle)]
pub extern "C" fn vz_error_ptr() -> *const f32 {
    ERROR.as_ptr().cast()
}

/// Address of the radially averaged power spectrum (`res / 2` `f32`).
#[unsafe(no_mangle)]
pub extern "C" fn vz_radial_ptr() -> *const f32 {
    RADIAL.as_ptr().cast()
}

/// Fills the `res × res` error image (`res` a power of two, 8…128) of the `spp`-sample
/// estimate of integrand `which` in every pixel, one sampler (seed `seed`) for the whole
/// image; returns the image's RMSE, or −1 for an unknown sampler.
#[unsafe(no_mangle)]
pub extern "C" fn vz_error_image(kind: u32, which: u32, spp: u32, res: u32, seed: u32) -> f64 {
    let res = (res.clamp(8, MAX_RES as u32))
        .next_power_of_two()
        .min(MAX_RES as u32) as usize;
    let spp = spp.max(1);
    let Some(mut s) = AnySampler::new(kind, spp, u64::from(seed), true) else {
        return -1.0;
    };
    let truth = exact(which);
    let mut sum_squared = 0.0f64;
    ERROR.with(|image| {
        for y in 0..res {
            for x in 0..res {
                let mut sum = 0.0f64;
                for i in 0..spp {
                    s.start(UVec2::new(x as u32, y as u32), i);
                    sum += f64::from(integrand(which, s.next_2d()));
                }
                let e = sum / f64::from(spp) - truth;
                image[y * res + x] = e as f32;
                sum_squared += e * e;
            }
        }
    });
    libm::sqrt(sum_squared / (res * res) as f64)
}

/// The power spectrum `|F(k)|² / res²` of the current `res × res` error image (mean
/// removed), averaged over rings `|k| ∈ [r − ½, r + ½)`, `r = 0 … res/2 − 1`, into the
/// radial buffer; returns the number of bins.
#[unsafe(no_mangle)]
pub extern "C" fn vz_spectrum(res: u32) -> u32 {
    let res = (res.clamp(8, MAX_RES as u32))
        .next_power_of_two()
        .min(MAX_RES as u32) as usize;
    let mut re = [0.0f32; MAX_RES * MAX_RES];
    let mut im = [0.0f32; MAX_RES * MAX_RES];
    ERROR.with(|image| {
        let mean = image[..res * res].iter().sum::<f32>() / (res * res) as f32;
        for (r, &e) in re.iter_mut().zip(&image[..res * res]) {
            *r = e - mean;
        }
    });
    fft_2d(&mut re[..res * res], &mut im[..res * res], res);
    let bins = res / 2;
    let mut sums = [0.0f64; MAX_RES / 2];
    let mut counts = [0u32; MAX_RES / 2];
    for ky in 0..res {
        for kx in 0..res {
            // Frequencies −res/2 … res/2 − 1.
            let fx = if kx < res / 2 {
                kx as f32
            } else {
                kx as f32 - res as f32
            };
            let fy = if ky < res / 2 {
                ky as f32
            } else {
                ky as f32 - res as f32
            };
            let r = libm::roundf(libm::sqrtf(fx * fx + fy * fy)) as usize;
            if r < bins {
                let i = ky * res + kx;
                sums[r] += f64::from(re[i] * re[i] + im[i] * im[i]) / (res * res) as f64;
                counts[r] += 1;
            }
        }
    }
    RADIAL.with(|radial| {
        for r in 0..bins {
            radial[r] = if counts[r] > 0 {
                (sums[r] / f64::from(counts[r])) as f32
            } else {
                0.0
            };
        }
    });
    bins as u32
}

/// In-place 2D DFT of an `n × n` complex image (`n` a power of two): rows, then columns.
fn fft_2d(re: &mut [f32], im: &mut [f32], n: usize) {
    let mut col_re = [0.0f32; MAX_RES];
    let mut col_im = [0.0f32; MAX_RES];
    for row in 0..n {
        fft(
            &mut re[row * n..(row + 1) * n],
            &mut im[row * n..(row + 1) * n],
        );
    }
    for col in 0..n {
        for row in 0..n {
            col_re[row] = re[row * n + col];
            col_im[row] = im[row * n + col];
        }
        fft(&mut col_re[..n], &mut col_im[..n]);
        for row in 0..n {
            re[row * n + col] = col_re[row];
            im[row * n + col] = col_im[row];
        }
    }
}

/// Iterative radix-2 Cooley–Tukey FFT, `X_k = Σ x_j e^{−2πi jk/n}`, in place.
fn fft(re: &mut [f32], im: &mut [f32]) {
    let n = re.len();
    let bits = n.trailing_zeros();
    if bits == 0 {
        return;
    }
    for i in 0..n {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if j > i {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let angle = -core::f32::consts::TAU / len as f32;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (s, c) = libm::sincosf(angle * k as f32);
                let (a, b) = (start + k, start + k + len / 2);
                let (tr, ti) = (re[b] * c - im[b] * s, re[b] * s + im[b] * c);
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
            }
        }
        len *= 2;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FFT against the defining sum `X_k = Σ x_j e^{−2πi jk/n}`.
    #[test]
    fn fft_matches_the_dft() {
        let n = 16;
        let x: Vec<f32> = (0..n)
            .map(|j| libm::sinf(j as f32 * 0.7) + 0.1 * j as f32)
            .collect();
        let (mut re, mut im) = (x.clone(), vec![0.0f32; n]);
        fft(&mut re, &mut im);
        for k in 0..n {
            let (mut sr, mut si) = (0.0f64, 0.0f64);
            for (j, &v) in x.iter().enumerate() {
                let a = -core::f64::consts::TAU * (j * k) as f64 / n as f64;
                sr += f64::from(v) * a.cos();
                si += f64::from(v) * a.sin();
            }
            assert!(
                (f64::from(re[k]) - sr).abs() < 1e-4,
                "re[{k}] = {} vs {sr}",
                re[k]
            );
            assert!(
                (f64::from(im[k]) - si).abs() < 1e-4,
                "im[{k}] = {} vs {si}",
                im[k]
            );
        }
    }

    /// The integrands' exact values against a fine midpoint rule.
    #[test]
    fn exact_integrals() {
        let m = 2000;
        for which in 0..4 {
            let mut sum = 0.0f64;
            for y in 0..m {
                for x in 0..m {
                    let p = Vec2::new((x as f32 + 0.5) / m as f32, (y as f32 + 0.5) / m as f32);
                    sum += f64::from(integrand(which, p));
                }
            }
            let estimate = sum / (m * m) as f64;
            assert!(
                (estimate - exact(which)).abs() < 2e-3,
                "integrand {which}: {estimate} vs {}",
                exact(which)
            );
        }
    }
}

//! The core exports: Halton points, Discrete1D sampling and the cosine-weighted hemisphere.

use crate::{Global, error_code};
use glam::Vec2;
use vzorek::distribution::{Discrete1DOwned, storage_words};

/// The result buffer (`vzorek_out`).
pub(crate) static OUT: Global<[f32; 4]> = Global::new([0.0; 4]);

/// The most bins `vzorek_discrete1d_build` accepts.
#[unsafe(no_mangle)]
pub static VZOREK_DISCRETE1D_MAX_BINS: u32 = MAX_BINS as u32;
const MAX_BINS: usize = 1024;
static WEIGHTS: Global<[f32; MAX_BINS]> = Global::new([0.0; MAX_BINS]);
static DISCRETE: Global<Option<Discrete1DOwned<{ storage_words(MAX_BINS) }>>> = Global::new(None);

/// Address of the 4-float result buffer.
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_out() -> *const f32 {
    OUT.as_ptr().cast()
}

/// How many Halton dimensions `vzorek_halton` serves. The first 64 primes cost 256 bytes;
/// all of `vzorek::qmc::PRIMES` would add 4 KB to a module whose budget is 12 KB.
const HALTON_DIMENSIONS: usize = 64;
/// `PRIMES[..HALTON_DIMENSIONS]`, copied at compile time.
static HALTON_BASES: [u32; HALTON_DIMENSIONS] = {
    let mut bases = [0; HALTON_DIMENSIONS];
    let mut i = 0;
    while i < HALTON_DIMENSIONS {
        bases[i] = vzorek::qmc::PRIMES[i];
        i += 1;
    }
    bases
};

/// The Halton coordinate `Φ_b(index)`, `b = PRIMES[dimension]`, as an `f32` in `[0, 1)`;
/// 0 for `dimension ≥ 64`.
///
/// Computed as `to_f32(radical_inverse_u64(b, index) >> 32)`, which is the same 0.32
/// fraction `⌊Φ_b(index) · 2³²⌋` as `radical_inverse(b, index)` (both are exact floors), so
/// the same bits as `vzorek::qmc::radical_inverse_f32`; `radical_inverse` itself inlines 16
/// constant-base specialisations, 3 KB of wasm.
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_halton(dimension: u32, index: u32) -> f32 {
    let base = HALTON_BASES.get(dimension as usize).copied().unwrap_or(0);
    let fraction = (vzorek::qmc::radical_inverse_u64(base, u64::from(index)) >> 32) as u32;
    vzorek::fixed::to_f32(fraction)
}

/// A cosine-weighted direction about +z from `(u0, u1)`, written to `out[0..3]`; returns
/// its density per steradian, `cos θ / π`.
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_sample_cosine_hemisphere(u0: f32, u1: f32) -> f32 {
    let w = vzorek::warp::sample_cosine_hemisphere(Vec2::new(u0, u1));
    OUT.with(|out| *out = [w.x, w.y, w.z, 0.0]);
    vzorek::warp::pdf_cosine_hemisphere(w)
}

/// Address of the weight buffer `vzorek_discrete1d_build` reads.
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_discrete1d_weights() -> *mut f32 {
    WEIGHTS.as_ptr().cast()
}

/// Builds the distribution from the first `len` weights; 0 on success, else an error code
/// (and the previous distribution is dropped).
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_discrete1d_build(len: u32) -> i32 {
    let built = WEIGHTS.with(|weights| {
        let len = (len as usize).min(MAX_BINS + 1);
        match weights.get(..len) {
            Some(weights) => Discrete1DOwned::new_owned(weights).map_err(|e| error_code(&e)),
            None => Err(5),
        }
    });
    DISCRETE.with(|slot| match built {
        Ok(distribution) => {
            *slot = Some(distribution);
            0
        }
        Err(code) => {
            *slot = None;
            code
        }
    })
}

/// Samples a bin with `u`: returns the index (−1 if nothing is built), `out[0]` = pmf,
/// `out[1]` = `u` re-stretched to `[0, 1)` inside the bin.
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_discrete1d_sample(u: f32) -> i32 {
    match DISCRETE.with(|slot| slot.as_ref().map(|d| d.sample(u))) {
        Some(s) => {
            OUT.with(|out| *out = [s.pmf, s.reused, 0.0, 0.0]);
            s.index as i32
        }
        None => -1,
    }
}

/// The probability of bin `index` (0 if it is out of range or nothing is built).
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_discrete1d_pmf(index: u32) -> f32 {
    DISCRETE.with(|slot| match slot {
        Some(d) if (index as usize) < d.len() => d.pmf(index as usize),
        _ => 0.0,
    })
}

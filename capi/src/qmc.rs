//! Fixed point and quasi-Monte Carlo points: `vzorek::fixed` and `vzorek::qmc`.

use crate::types::{vzorek_uvec2, vzorek_vec2};
use vzorek::{fixed, qmc, sampler};

/// The `float` view of a 0.32 fixed-point fraction: `(fraction >> 8) · 2⁻²⁴`, always in
/// [0, 1) (the usual `fraction · 2⁻³²` rounds to 1.0 for the top 128 codes).
#[no_mangle]
pub extern "C" fn vzorek_to_f32(fraction: u32) -> f32 {
    fixed::to_f32(fraction)
}

/// The 0.32 fixed-point fraction of `u`: `⌊clamp(u) · 2³²⌋`, with `u` clamped into
/// [0, 1 − ε] and NaN read as 0. `vzorek_to_f32(vzorek_from_f32(u)) == clamp(u)`.
#[no_mangle]
pub extern "C" fn vzorek_from_f32(u: f32) -> u32 {
    fixed::from_f32(u)
}

/// The radical inverse `⌊Φ_base(index) · 2³²⌋`: the base-`base` digits of `index` mirrored
/// about the radix point, as a 0.32 fraction, computed exactly in integers. Bases 0 and 1
/// give 0. (Halton 1964; PBRT-v4 §8.6.1.)
#[no_mangle]
pub extern "C" fn vzorek_radical_inverse(base: u32, index: u64) -> u32 {
    qmc::radical_inverse(base, index)
}

/// The radical inverse as a `float` in [0, 1): `vzorek_to_f32(vzorek_radical_inverse(…))`.
#[no_mangle]
pub extern "C" fn vzorek_radical_inverse_f32(base: u32, index: u64) -> f32 {
    qmc::radical_inverse_f32(base, index)
}

/// The index whose first `digits` base-`base` digits give `fraction`'s leading digits:
/// the inverse of `vzorek_radical_inverse` on `base^digits` points (PBRT-v4's
/// `InverseRadicalInverse`).
#[no_mangle]
pub extern "C" fn vzorek_inverse_radical_inverse(base: u32, fraction: u32, digits: u32) -> u64 {
    qmc::inverse_radical_inverse(base, fraction, digits)
}

/// The radical inverse with each digit sent through a random permutation of `0..base`
/// (one per digit position, from `seed`): Faure–Tezuka style digit scrambling.
#[no_mangle]
pub extern "C" fn vzorek_radical_inverse_permuted(base: u32, index: u64, seed: u32) -> u32 {
    qmc::radical_inverse_permuted(base, index, seed)
}

/// The radical inverse, Owen-scrambled in base `base` (each digit permuted by a hash of the
/// digits before it; Owen 1995, PBRT-v4's `OwenScrambledRadicalInverse`).
#[no_mangle]
pub extern "C" fn vzorek_radical_inverse_owen(base: u32, index: u64, seed: u32) -> u32 {
    qmc::radical_inverse_owen(base, index, seed)
}

/// Base-2 Owen scrambling of a 0.32 fraction: each bit flipped by a hash of the bits above
/// it (Laine–Karras style hash as refined by Burley, JCGT 2020).
#[no_mangle]
pub extern "C" fn vzorek_owen_scramble_base2(fraction: u32, seed: u32) -> u32 {
    qmc::owen_scramble_base2(fraction, seed)
}

/// The base of Halton dimension `dimension`: `PRIMES[dimension % 1024]`, the first 1024
/// primes (2, 3, 5, …, 8161).
#[no_mangle]
pub extern "C" fn vzorek_halton_base(dimension: usize) -> u32 {
    qmc::halton_base(dimension)
}

/// Coordinate `dimension` of Halton point `index`: the radical inverse in base
/// `PRIMES[dimension % 1024]` (the first 1024 primes), as a `float` in [0, 1).
#[no_mangle]
pub extern "C" fn vzorek_halton_f32(dimension: usize, index: u64) -> f32 {
    qmc::halton_f32(dimension, index)
}

/// Coordinate `dimension` of Halton point `index` as a 0.32 fraction.
#[no_mangle]
pub extern "C" fn vzorek_halton_fixed(dimension: usize, index: u64) -> u32 {
    qmc::halton_fixed(dimension, index)
}

/// Point `index` of the `count`-point Hammersley set: `(i / count, Φ₂(i))` with
/// `i = index mod count`, both in [0, 1), `i / count` computed in fixed point
/// (`count == 0` gives `(0, Φ₂(index))`).
#[no_mangle]
pub extern "C" fn vzorek_hammersley_2d(index: u32, count: u32) -> vzorek_vec2 {
    qmc::hammersley_2d(index, count).into()
}

/// Point `index` of the first two Sobol dimensions, unscrambled, as 0.32 fractions:
/// `x = Φ₂(index)`, `y` from the direction numbers of the polynomial `x + 1` (Joe–Kuo).
#[no_mangle]
pub extern "C" fn vzorek_sobol_2d(index: u32) -> vzorek_uvec2 {
    sampler::sobol_2d(index).into()
}

//! Golden values of every [`Sampler`]'s stream and of the point sets behind them.

use crate::Out;
use glam::UVec2;
use vzorek::qmc;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Sampler, Sobol, Stratified,
    sobol_2d, sobol_4d,
};

const SAMPLES_PER_PIXEL: u32 = 16;
const SEED: u64 = 0x5EED_0000_0000_0007;
/// Pixels: the origin, a small one, one past the Halton tile (128), and a large one.
const PIXELS: [UVec2; 4] = [
    UVec2::new(0, 0),
    UVec2::new(3, 5),
    UVec2::new(130, 64),
    UVec2::new(4000, 2999),
];
/// Sample indices: the first, a middle one, the last, and two past `samples_per_pixel`.
const INDICES: [u32; 5] = [0, 7, 15, 16, 1000];

pub(crate) fn emit(out: &mut Out<'_>) {
    emit_points(out);
    // A failed construction is recorded, not hidden: it would change the stream.
    let spp = SAMPLES_PER_PIXEL;
    match Independent::new(spp, SEED) {
        Ok(mut s) => emit_stream(out, "sampler.independent", &mut s),
        Err(_) => out.u32("sampler.independent.new_failed", u32::MAX),
    }
    match Stratified::new(spp, SEED) {
        Ok(s) => {
            emit_stream(out, "sampler.stratified", &mut s.clone());
            emit_stream(
                out,
                "sampler.stratified.no_jitter",
                &mut s.with_jitter(false),
            );
        }
        Err(_) => out.u32("sampler.stratified.new_failed", u32::MAX),
    }
    match LatinHypercube::new(spp, SEED) {
        Ok(mut s) => emit_stream(out, "sampler.latin_hypercube", &mut s),
        Err(_) => out.u32("sampler.latin_hypercube.new_failed", u32::MAX),
    }
    match Halton::new(spp, SEED) {
        Ok(s) => {
            emit_stream(out, "sampler.halton", &mut s.clone());
            let mut plain = s.with_scramble(HaltonScramble::None);
            emit_stream(out, "sampler.halton.unscrambled", &mut plain);
            let mut permuted = s.with_scramble(HaltonScramble::DigitPermutation);
            emit_stream(out, "sampler.halton.digit_permutation", &mut permuted);
        }
        Err(_) => out.u32("sampler.halton.new_failed", u32::MAX),
    }
    match Hammersley::new(spp, SEED) {
        Ok(mut s) => emit_stream(out, "sampler.hammersley", &mut s),
        Err(_) => out.u32("sampler.hammersley.new_failed", u32::MAX),
    }
    match Sobol::new(spp, SEED) {
        Ok(mut s) => {
            emit_stream(out, "sampler.sobol", &mut s);
            emit_4d(out, "sampler.sobol.4d", &mut s);
        }
        Err(_) => out.u32("sampler.sobol.new_failed", u32::MAX),
    }
}

/// Per pixel and sample index: two 1D values, two 2D values and a raw 1D word — eight
/// dimensions, as a path tracer's first bounce would draw them.
fn emit_stream(out: &mut Out<'_>, name: &'static str, sampler: &mut dyn Sampler) {
    out.u32(name, sampler.samples_per_pixel());
    for pixel in PIXELS {
        for index in INDICES {
            sampler.start_pixel_sample(pixel, index);
            out.f32(name, sampler.next_1d());
            out.vec2(name, sampler.next_2d());
            out.f32(name, sampler.next_1d());
            out.vec2(name, sampler.next_2d());
            out.u32(name, sampler.next_bits());
        }
    }
}

/// Sobol's own 4D request (the other samplers' is two 2D requests, pinned above): per pixel
/// and index, a 4D value as `f32`s after a 2D one, then the raw bits of the next.
fn emit_4d(out: &mut Out<'_>, name: &'static str, sampler: &mut dyn Sampler) {
    for pixel in PIXELS {
        for index in [0, 15, 1000] {
            sampler.start_pixel_sample(pixel, index);
            let _ = sampler.next_2d_bits();
            let v = sampler.next_4d();
            out.vec2(name, glam::Vec2::new(v.x, v.y));
            out.vec2(name, glam::Vec2::new(v.z, v.w));
            for word in sampler.next_4d_bits().to_array() {
                out.u32(name, word);
            }
        }
    }
}

/// The low-discrepancy point sets: Halton (`halton_f32`, `halton_fixed`), van der Corput,
/// Hammersley and the Sobol (0, 2)-sequence.
fn emit_points(out: &mut Out<'_>) {
    for dimension in [0, 1, 2, 7, 100, 1023, 5000] {
        for index in [0, 1, 2, 3, 100, 123_456_789, u64::MAX] {
            out.f32("qmc.halton_f32", qmc::halton_f32(dimension, index));
            out.u32("qmc.halton_fixed", qmc::halton_fixed(dimension, index));
        }
    }
    for index in [0, 1, 2, 3, 5, 1 << 31, u64::MAX] {
        out.u32("qmc.van_der_corput", qmc::van_der_corput(index));
        out.f32("qmc.van_der_corput_f32", qmc::van_der_corput_f32(index));
    }
    for (index, count) in [
        (0, 16),
        (5, 16),
        (15, 16),
        (16, 16),
        (3, 0),
        (7, 1),
        (1000, 4096),
    ] {
        out.vec2("qmc.hammersley_2d", qmc::hammersley_2d(index, count));
    }
    for index in [0, 1, 2, 3, 4, 17, 255, 65_535, u32::MAX] {
        let p = sobol_2d(index);
        out.u32("sampler.sobol_2d", p.x);
        out.u32("sampler.sobol_2d", p.y);
        for word in sobol_4d(index).to_array() {
            out.u32("sampler.sobol_4d", word);
        }
    }
}

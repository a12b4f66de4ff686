//! Every sampler at any (samples per pixel, seed, pixel, index, dimension): the stream and the
//! pure pattern agree, 1D/2D/4D requests stay in [0, 1) as `f32`, `next_4d` advances four
//! dimensions, and Sobol's 2D and 1D requests are the leading coordinates of its 4D request.
#![no_main]

use arbitrary::Unstructured;
use glam::UVec2;
use libfuzzer_sys::fuzz_target;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, SampleKey, SamplePattern,
    Sampler, Sobol, Stratified, Stream,
};
use vzorek_fuzz::{any_u32, assert_unit_interval};

fn check<P: SamplePattern>(sampler: Stream<P>, key: SampleKey) {
    let mut stream = sampler;
    stream.start_pixel_sample(key.pixel, key.index);
    // Walk to the dimension in steps of four (wrapping), then compare with the pure pattern.
    let steps = (key.dimension / 4) % 64;
    for _ in 0..steps {
        let _ = stream.next_4d_bits();
    }
    let at = SampleKey::new(key.pixel, key.index, steps * 4);
    assert_eq!(stream.next_4d_bits(), sampler.sample_4d_bits(at), "{key:?}");
    assert_eq!(stream.next_2d_bits(), sampler.sample_2d_bits(at.with_dimension(at.dimension + 4)));
    assert_eq!(stream.next_bits(), sampler.sample_1d_bits(at.with_dimension(at.dimension + 6)));
    for v in sampler.sample_4d_bits(key).to_array() {
        assert_unit_interval(vzorek::fixed::to_f32(v), "sample_4d_bits", &key);
    }
    let mut at_key = sampler;
    at_key.start_pixel_sample(key.pixel, key.index);
    for c in at_key.next_4d().to_array() {
        assert_unit_interval(c, "next_4d", &key);
    }
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let (Ok(spp), Ok(lo), Ok(hi), Ok(x), Ok(y), Ok(index), Ok(dimension)) = (
        any_u32(&mut u),
        any_u32(&mut u),
        any_u32(&mut u),
        any_u32(&mut u),
        any_u32(&mut u),
        any_u32(&mut u),
        any_u32(&mut u),
    ) else {
        return;
    };
    let seed = (hi as u64) << 32 | lo as u64;
    let key = SampleKey::new(UVec2::new(x, y), index, dimension);
    let Ok(sobol) = Sobol::new(spp, seed) else {
        assert_eq!(spp, 0);
        return;
    };
    let four = sobol.sample_4d_bits(key);
    assert_eq!(sobol.sample_2d_bits(key), UVec2::new(four.x, four.y));
    assert_eq!(sobol.sample_1d_bits(key), four.x);
    check(sobol, key);
    check(Independent::new(spp, seed).unwrap(), key);
    check(Stratified::new(spp, seed).unwrap(), key);
    check(LatinHypercube::new(spp, seed).unwrap(), key);
    check(Hammersley::new(spp, seed).unwrap(), key);
    let halton = Halton::new(spp, seed).unwrap();
    check(halton, key);
    check(halton.with_scramble(HaltonScramble::Owen), key);
    check(halton.with_scramble(HaltonScramble::DigitPermutation), key);
});

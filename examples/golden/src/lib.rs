//! # vzorek-golden: the golden vectors
//!
//! One fixed list of inputs, run through every sampling routine of `vzorek`, producing a
//! stream of `(name, bits)` pairs: `f32` results as their IEEE bits, `f64` results as two
//! words (high then low), integers as themselves. The stream is the same code on every
//! target, so comparing it with the stored copy in `tests/golden/vectors.txt` proves the
//! crate bit-identical on that target:
//!
//! * x86_64: `cargo test -p vzorek-golden` (the host test in `tests/golden.rs`);
//! * wasm32: `examples/wasm` exports [`for_each_value`] to Node, which compares bits;
//! * Cortex-M4 / Cortex-M0: `examples/cortex-m` runs [`check_values`] under QEMU
//!   semihosting, over tables its `build.rs` makes from the stored file.
//!
//! What is covered, in stream order: the inputs themselves; fixed point; PCG32; the χ²
//! special functions; the `libm` functions the library calls and glam's normalisation;
//! radical inverses in bases 2…8161 (plain, `f32`/`f64`/`u64`, inverse), digit-permuted
//! and Owen-scrambled radical inverses, Halton points and the scrambles; every warp trio
//! (`sample_*`, `pdf_*`, `invert_*`) and the shading frame; the analytic warp family
//! (linear, bilinear, tent, exponential, normal, logistic, smoothstep, wavelengths,
//! Henyey–Greenstein, von Mises–Fisher); Discrete1D, Discrete2D, the
//! piecewise-constant densities and EnvMap (sample, pmf/pdf, invert); the piecewise-linear
//! densities; Halton, Hammersley
//! and Sobol points and the stream of every `Sampler`; Phong (sample under each
//! `Selection`, eval, pdf, albedo); strata, Latin hypercubes, shuffles, star
//! discrepancies, the estimators, MIS weights, CDF inversion and rejection sampling.
//!
//! Regenerate the stored copy (only when an output is *meant* to change) with
//! `cargo run -p vzorek-golden --example write`.
//!
//! The crate is `no_std`, allocation-free, and keeps its stack use small (the Cortex-M0
//! harness runs in 16 KiB of RAM).
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod brdf;
mod check;
mod distribution;
mod estimation;
mod foundation;
mod inputs;
mod microfacet;
mod piecewise_linear;
mod qmc;
mod sampler;
mod warp;
mod warp_family;

pub use check::{CheckError, check, check_values, check_values_of};
pub use inputs::{UNIT_BITS, UNIT_F32, unit_pairs};

/// Runs every golden computation and hands each output to `sink` as `(name, bits)`, in a
/// fixed order. Names repeat (one name per routine and input family); the order is the
/// identity of a value.
///
/// ```
/// let mut count = 0;
/// vzorek_golden::for_each_value(|_name, _bits| count += 1);
/// assert!(count > 100);
/// ```
pub fn for_each_value(mut sink: impl FnMut(&'static str, u32)) {
    for_each_value_of(Part::Core, &mut sink);
    for_each_value_of(Part::Microfacet, &mut sink);
}

/// The two parts of [`for_each_value`], in its order: the Cortex-M0's 256 KiB of flash holds
/// the code and table of one at a time, so its image checks each in a run of its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// Everything but the microfacet part.
    Core,
    /// GGX, the rough conductor and the spherical light warps (names `microfacet.*`,
    /// `brdf.rough_conductor.*`, `warp.*spherical*`); it starts at the first `microfacet.` name.
    Microfacet,
}

/// The values of one [`Part`], as [`for_each_value`] produces them.
pub fn for_each_value_of(part: Part, mut sink: impl FnMut(&'static str, u32)) {
    let mut out = Out { sink: &mut sink };
    match part {
        Part::Core => {
            foundation::emit(&mut out);
            qmc::emit(&mut out);
            warp::emit(&mut out);
            warp_family::emit(&mut out);
            distribution::emit(&mut out);
            piecewise_linear::emit(&mut out);
            sampler::emit(&mut out);
            brdf::emit(&mut out);
            estimation::emit(&mut out);
        }
        Part::Microfacet => microfacet::emit(&mut out),
    }
}

/// The number of values [`for_each_value`] produces.
pub fn value_count() -> usize {
    let mut count = 0;
    for_each_value(|_, _| count += 1);
    count
}

/// Turns typed results into `(name, bits)` words for the sink.
///
/// A `dyn` sink keeps one copy of every emitter in the binary, which matters for the wasm
/// and Cortex-M0 sizes.
pub(crate) struct Out<'a> {
    sink: &'a mut dyn FnMut(&'static str, u32),
}

impl Out<'_> {
    pub(crate) fn u32(&mut self, name: &'static str, value: u32) {
        (self.sink)(name, value);
    }

    pub(crate) fn u64(&mut self, name: &'static str, value: u64) {
        self.u32(name, (value >> 32) as u32);
        self.u32(name, value as u32);
    }

    pub(crate) fn usize(&mut self, name: &'static str, value: usize) {
        // Indices in the golden list are small; a wider one would be a bug worth seeing.
        self.u32(name, u32::try_from(value).unwrap_or(u32::MAX));
    }

    pub(crate) fn f32(&mut self, name: &'static str, value: f32) {
        // NaN payloads and signs differ between x86, wasm and Arm, so a NaN here would make
        // the list non-portable (and the library promises none from its sampling calls).
        assert!(!value.is_nan(), "golden value {name} is NaN");
        self.u32(name, value.to_bits());
    }

    pub(crate) fn f64(&mut self, name: &'static str, value: f64) {
        assert!(!value.is_nan(), "golden value {name} is NaN");
        self.u64(name, value.to_bits());
    }

    pub(crate) fn vec2(&mut self, name: &'static str, value: glam::Vec2) {
        self.f32(name, value.x);
        self.f32(name, value.y);
    }

    pub(crate) fn vec3(&mut self, name: &'static str, value: glam::Vec3) {
        self.f32(name, value.x);
        self.f32(name, value.y);
        self.f32(name, value.z);
    }
}

//! Per-dimension cost of every sampler against openqmc-rs (Sobol, Lattice, PMJ) and
//! `sobol_burley::sample_4d`, in one criterion group. One iteration starts a pixel sample
//! (pixels and indices varying) and draws four dimensions: `next_4d` or two `next_2d` for
//! vzorek, root + `new_domain` + `draw_sample_f32::<4>` for openqmc-rs, one `sample_4d` for
//! sobol_burley. Throughput is per dimension.
//!
//! Time: `taskset -c 1 cargo bench --bench sampler -- --warm-up-time 1 --measurement-time 2`.
//! Instructions (repeatable on a loaded machine): build with `cargo bench --bench sampler
//! --no-run`, then run the binary under `valgrind --tool=callgrind` with
//! `VZOREK_SAMPLER_INSTRUCTIONS=0` (or any first iteration, e.g. `4194304` for sample
//! index 1024), which runs every variant for `COUNTED_ITERATIONS` iterations from there
//! instead of running criterion; `callgrind_annotate --inclusive=yes` then gives each
//! `sampler::draw_*` / `sampler::peer_*` function's count, ÷ (4 × 4096) per dimension.
//!
//! A second group, `sampler_path_dimensions`, draws what one path of the example path tracer
//! draws at its longest (`--max-depth 8`): a 2D film position, then per bounce one 4D, one
//! 2D and one 1D value, 58 dimensions in all (Halton bases 2–271), for `Independent`,
//! `Sobol` and `Halton`; throughput and instruction counts (`sampler::path_*`, ÷ (58 × 4096))
//! per dimension.

use criterion::{Criterion, Throughput};
use glam::{UVec2, Vec4};
use openqmc::{LatticeSampler, PmjSampler, SobolSampler};
use std::hint::black_box;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Lattice, Sampler, Sobol,
    Stratified, ZSobol,
};

const DIMENSIONS_PER_ITERATION: u64 = 4;
/// Iterations per variant in the instruction-count mode.
const COUNTED_ITERATIONS: u32 = 4096;

/// The pixel and sample index of iteration `i`: 64 × 64 pixels, then the next index.
#[inline(always)]
fn pixel_sample(i: u32) -> (UVec2, u32) {
    (UVec2::new(i & 63, (i >> 6) & 63), i >> 12)
}

/// `iterations` iterations from `first`: start a pixel sample, draw two 2D values.
#[inline(always)]
fn draw_2d_pairs<S: Sampler>(sampler: &mut S, first: u32, iterations: u32) -> Vec4 {
    let mut acc = Vec4::ZERO;
    for i in first..first.wrapping_add(iterations) {
        let (pixel, index) = pixel_sample(i);
        sampler.start_pixel_sample(pixel, index);
        let (a, b) = (sampler.next_2d(), sampler.next_2d());
        acc += Vec4::new(a.x, a.y, b.x, b.y);
    }
    acc
}

/// `iterations` iterations from `first`: start a pixel sample, draw one 4D value.
#[inline(always)]
fn draw_4d<S: Sampler>(sampler: &mut S, first: u32, iterations: u32) -> Vec4 {
    let mut acc = Vec4::ZERO;
    for i in first..first.wrapping_add(iterations) {
        let (pixel, index) = pixel_sample(i);
        sampler.start_pixel_sample(pixel, index);
        acc += sampler.next_4d();
    }
    acc
}

/// Dimensions of [`draw_path`]: 2 + 8 × (4 + 2 + 1).
const PATH_DIMENSIONS: u64 = 58;

/// `iterations` iterations from `first`: start a pixel sample, draw a film position and
/// eight bounces of one 4D, one 2D and one 1D value (the path tracer's order).
#[inline(always)]
fn draw_path<S: Sampler>(sampler: &mut S, first: u32, iterations: u32) -> Vec4 {
    let mut acc = Vec4::ZERO;
    for i in first..first.wrapping_add(iterations) {
        let (pixel, index) = pixel_sample(i);
        sampler.start_pixel_sample(pixel, index);
        let film = sampler.next_2d();
        acc += Vec4::new(film.x, film.y, 0.0, 0.0);
        for _ in 0..8 {
            let bounce = sampler.next_4d();
            let decisions = sampler.next_2d();
            let roulette = sampler.next_1d();
            acc += bounce + Vec4::new(decisions.x, decisions.y, roulette, 0.0);
        }
    }
    acc
}

/// Defines one `#[inline(never)]` draw per variant, so callgrind counts each by name (the
/// distinct `black_box` tag keeps LLVM from merging identical bodies).
macro_rules! named_draws {
    ($($name:ident: $sampler:ty => $draw:ident;)*) => {
        $(
            #[inline(never)]
            fn $name(sampler: &mut $sampler, first: u32, iterations: u32) -> Vec4 {
                black_box(stringify!($name));
                $draw(sampler, first, iterations)
            }
        )*
    };
}

named_draws! {
    draw_independent: Independent => draw_4d;
    draw_stratified: Stratified => draw_4d;
    draw_latin_hypercube: LatinHypercube => draw_4d;
    draw_halton: Halton => draw_4d;
    draw_halton_owen: Halton => draw_4d;
    draw_halton_unscrambled: Halton => draw_4d;
    draw_hammersley: Hammersley => draw_4d;
    draw_sobol_4d: Sobol => draw_4d;
    draw_sobol_2d_pairs: Sobol => draw_2d_pairs;
    draw_zsobol_4d: ZSobol => draw_4d;
    draw_zsobol_2d_pairs: ZSobol => draw_2d_pairs;
    draw_lattice_4d: Lattice => draw_4d;
    path_independent: Independent => draw_path;
    path_sobol: Sobol => draw_path;
    path_halton: Halton => draw_path;
}

/// The openqmc-rs peers: root per (pixel, index), one domain, a draw of four.
macro_rules! openqmc_peers {
    ($($name:ident: $sampler:ty;)*) => {
        $(
            #[inline(never)]
            fn $name(first: u32, iterations: u32) -> f32 {
                black_box(stringify!($name));
                let mut acc = 0.0;
                for i in first..first.wrapping_add(iterations) {
                    let (pixel, index) = pixel_sample(i);
                    let root = <$sampler>::new(pixel.x as i32, pixel.y as i32, 0, index as i32);
                    let [a, b, c, d] = root.new_domain(0).draw_sample_f32::<4>();
                    acc += a + b + c + d;
                }
                acc
            }
        )*
    };
}

openqmc_peers! {
    peer_openqmc_sobol: SobolSampler;
    peer_openqmc_lattice: LatticeSampler;
    peer_openqmc_pmj: PmjSampler;
}

/// The sobol_burley peer: one `sample_4d` (dimension set 0, the pixel as the seed).
#[inline(never)]
fn peer_sobol_burley(first: u32, iterations: u32) -> f32 {
    let mut acc = 0.0;
    for i in first..first.wrapping_add(iterations) {
        let (pixel, index) = pixel_sample(i);
        let seed = pixel.x | pixel.y << 6;
        acc += sobol_burley::sample_4d(index, 0, seed).iter().sum::<f32>();
    }
    acc
}

/// A boxed closure running `iterations` iterations of one variant from a moving start.
type Variant = (&'static str, Box<dyn FnMut(u32) -> f64>);

fn sampler_variant<S: Sampler + 'static>(
    name: &'static str,
    mut sampler: S,
    draw_named: fn(&mut S, u32, u32) -> Vec4,
    first: u32,
) -> Variant {
    let mut next = first;
    let run = move |iterations: u32| {
        let acc = draw_named(&mut sampler, black_box(next), iterations);
        next = next.wrapping_add(iterations);
        acc.element_sum() as f64
    };
    (name, Box::new(run))
}

fn peer_variant(name: &'static str, peer: fn(u32, u32) -> f32, first: u32) -> Variant {
    let mut next = first;
    let run = move |iterations: u32| {
        let acc = peer(black_box(next), iterations);
        next = next.wrapping_add(iterations);
        acc as f64
    };
    (name, Box::new(run))
}

/// Every variant, starting at iteration `first` (pixel `first mod 64²`, index `first / 4096`).
fn variants(first: u32) -> Vec<Variant> {
    let spp = 64;
    let halton = Halton::new(spp, 1).unwrap();
    let owen = halton.with_scramble(HaltonScramble::Owen);
    let plain = halton.with_scramble(HaltonScramble::None);
    let sobol = Sobol::new(spp, 1).unwrap();
    vec![
        peer_variant("openqmc-rs SobolSampler", peer_openqmc_sobol, first),
        peer_variant("openqmc-rs LatticeSampler", peer_openqmc_lattice, first),
        peer_variant("openqmc-rs PmjSampler", peer_openqmc_pmj, first),
        peer_variant("sobol_burley sample_4d", peer_sobol_burley, first),
        sampler_variant("vzorek Sobol next_4d", sobol, draw_sobol_4d, first),
        sampler_variant("vzorek Sobol 2x next_2d", sobol, draw_sobol_2d_pairs, first),
        sampler_variant(
            "vzorek ZSobol next_4d",
            ZSobol::new(spp, 1).unwrap(),
            draw_zsobol_4d,
            first,
        ),
        sampler_variant(
            "vzorek ZSobol 2x next_2d",
            ZSobol::new(spp, 1).unwrap(),
            draw_zsobol_2d_pairs,
            first,
        ),
        sampler_variant(
            "vzorek Lattice next_4d",
            Lattice::new(spp, 1).unwrap(),
            draw_lattice_4d,
            first,
        ),
        sampler_variant(
            "vzorek Independent",
            Independent::new(spp, 1).unwrap(),
            draw_independent,
            first,
        ),
        sampler_variant(
            "vzorek Stratified",
            Stratified::new(spp, 1).unwrap(),
            draw_stratified,
            first,
        ),
        sampler_variant(
            "vzorek LatinHypercube",
            LatinHypercube::new(spp, 1).unwrap(),
            draw_latin_hypercube,
            first,
        ),
        sampler_variant("vzorek Halton (block-affine)", halton, draw_halton, first),
        sampler_variant("vzorek Halton (Owen)", owen, draw_halton_owen, first),
        sampler_variant(
            "vzorek Halton (unscrambled)",
            plain,
            draw_halton_unscrambled,
            first,
        ),
        sampler_variant(
            "vzorek Hammersley",
            Hammersley::new(spp, 1).unwrap(),
            draw_hammersley,
            first,
        ),
    ]
}

/// The path-shaped variants ([`draw_path`]).
fn path_variants(first: u32) -> Vec<Variant> {
    let spp = 64;
    vec![
        sampler_variant(
            "vzorek Independent, path",
            Independent::new(spp, 1).unwrap(),
            path_independent,
            first,
        ),
        sampler_variant(
            "vzorek Sobol, path",
            Sobol::new(spp, 1).unwrap(),
            path_sobol,
            first,
        ),
        sampler_variant(
            "vzorek Halton (block-affine), path",
            Halton::new(spp, 1).unwrap(),
            path_halton,
            first,
        ),
    ]
}

fn main() {
    let counted = std::env::var("VZOREK_SAMPLER_INSTRUCTIONS").ok();
    // The value, if a number, is the first iteration counted (default 0: sample index 0).
    let first = counted.as_deref().and_then(|v| v.parse().ok()).unwrap_or(0);
    // openqmc-rs builds its PMJ and lattice tables on first use: not part of a draw.
    black_box(peer_openqmc_pmj(0, 1) + peer_openqmc_lattice(0, 1));
    let mut variants = variants(first);
    let mut paths = path_variants(first);
    if counted.is_some() {
        for (_, run) in variants.iter_mut().chain(&mut paths) {
            black_box(run(black_box(COUNTED_ITERATIONS)));
        }
        return;
    }
    let mut criterion = Criterion::default().configure_from_args();
    let mut group = criterion.benchmark_group("sampler_per_dimension");
    group.throughput(Throughput::Elements(DIMENSIONS_PER_ITERATION));
    for (name, run) in &mut variants {
        group.bench_function(*name, |b| b.iter(|| black_box(run(1))));
    }
    group.finish();
    let mut group = criterion.benchmark_group("sampler_path_dimensions");
    group.throughput(Throughput::Elements(PATH_DIMENSIONS));
    for (name, run) in &mut paths {
        group.bench_function(*name, |b| b.iter(|| black_box(run(1))));
    }
    group.finish();
    criterion.final_summary();
}

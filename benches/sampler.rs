//! `next_2d` throughput of every sampler against `sobol_burley::sample_4d` and
//! `halton::Sequence`, in one criterion group. One iteration starts a pixel sample and draws
//! four 2D values (eight dimensions); throughput is per 2D value.
//!
//! Time: `taskset -c 1 cargo bench --bench sampler -- --warm-up-time 1 --measurement-time 2`.
//! Instructions (repeatable on a loaded machine): build with `cargo bench --bench sampler
//! --no-run`, then run the binary under `valgrind --tool=callgrind` with
//! `VZOREK_SAMPLER_INSTRUCTIONS=0` (or any first iteration, e.g. `4194304` for sample
//! index 1024), which runs every variant for `COUNTED_ITERATIONS` iterations from there
//! instead of running criterion; `callgrind_annotate --inclusive=yes` then gives
//! each `sampler::draw_*` / `sampler::peer_*` function's count, ÷ (4 × 4096) per 2D value.

use criterion::{Criterion, Throughput};
use glam::{UVec2, Vec2};
use std::hint::black_box;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Sampler, Sobol, Stratified,
};

const VALUES_PER_ITERATION: u64 = 4;
/// Iterations per variant in the instruction-count mode.
const COUNTED_ITERATIONS: u32 = 4096;

/// `iterations` iterations from iteration `first`: start a pixel sample (pixels and indices
/// varying) and draw four 2D values.
#[inline(always)]
fn draw<S: Sampler>(sampler: &mut S, first: u32, iterations: u32) -> Vec2 {
    let mut acc = Vec2::ZERO;
    for i in first..first.wrapping_add(iterations) {
        sampler.start_pixel_sample(UVec2::new(i & 63, (i >> 6) & 63), i >> 12);
        for _ in 0..VALUES_PER_ITERATION {
            acc += sampler.next_2d();
        }
    }
    acc
}

/// Defines one `#[inline(never)]` [`draw`] per variant, so callgrind counts each by name
/// (the distinct `black_box` tag keeps LLVM from merging the identical Halton bodies).
macro_rules! named_draws {
    ($($name:ident: $sampler:ty;)*) => {
        $(
            #[inline(never)]
            fn $name(sampler: &mut $sampler, first: u32, iterations: u32) -> Vec2 {
                black_box(stringify!($name));
                draw(sampler, first, iterations)
            }
        )*
    };
}

named_draws! {
    draw_independent: Independent;
    draw_stratified: Stratified;
    draw_latin_hypercube: LatinHypercube;
    draw_halton_owen: Halton;
    draw_halton_permuted: Halton;
    draw_halton_unscrambled: Halton;
    draw_hammersley: Hammersley;
    draw_sobol: Sobol;
}

/// The peer: two `sample_4d` calls are four 2D values.
#[inline(never)]
fn peer_sobol_burley(first: u32, iterations: u32) -> f32 {
    let mut acc = 0.0;
    for i in first..first.wrapping_add(iterations) {
        let seed = i >> 6;
        let (a, c) = (
            sobol_burley::sample_4d(i, 0, seed),
            sobol_burley::sample_4d(i, 1, seed),
        );
        acc += a.iter().chain(&c).sum::<f32>();
    }
    acc
}

/// The peer: two `halton::Sequence` iterators (bases 2 and 3), four values each.
#[inline(never)]
fn peer_halton_sequence(
    xs: &mut halton::Sequence,
    ys: &mut halton::Sequence,
    iterations: u32,
) -> f64 {
    let mut acc = 0.0;
    for _ in 0..iterations {
        for _ in 0..VALUES_PER_ITERATION {
            acc += xs.next().unwrap_or(0.0) + ys.next().unwrap_or(0.0);
        }
    }
    acc
}

/// A boxed closure running `iterations` iterations of one variant from a moving start.
type Variant = (&'static str, Box<dyn FnMut(u32) -> f64>);

fn sampler_variant<S: Sampler + 'static>(
    name: &'static str,
    mut sampler: S,
    draw_named: fn(&mut S, u32, u32) -> Vec2,
    first: u32,
) -> Variant {
    let mut next = first;
    let run = move |iterations: u32| {
        let acc = draw_named(&mut sampler, black_box(next), iterations);
        next = next.wrapping_add(iterations);
        (acc.x + acc.y) as f64
    };
    (name, Box::new(run))
}

/// Every variant, starting at iteration `first` (pixel `first mod 64²`, index `first / 4096`).
fn variants(first: u32) -> Vec<Variant> {
    let spp = 64;
    let halton = Halton::new(spp, 1).unwrap();
    let permuted = halton
        .clone()
        .with_scramble(HaltonScramble::DigitPermutation);
    let plain = halton.clone().with_scramble(HaltonScramble::None);
    let mut sobol_next = first;
    let (mut xs, mut ys) = (halton::Sequence::new(2), halton::Sequence::new(3));
    vec![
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
        sampler_variant("vzorek Halton (Owen)", halton, draw_halton_owen, first),
        sampler_variant(
            "vzorek Halton (digit permutation)",
            permuted,
            draw_halton_permuted,
            first,
        ),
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
        sampler_variant(
            "vzorek Sobol",
            Sobol::new(spp, 1).unwrap(),
            draw_sobol,
            first,
        ),
        (
            "sobol_burley sample_4d",
            Box::new(move |iterations| {
                let acc = peer_sobol_burley(black_box(sobol_next), iterations);
                sobol_next = sobol_next.wrapping_add(iterations);
                acc as f64
            }),
        ),
        (
            "halton Sequence (bases 2, 3)",
            Box::new(move |iterations| peer_halton_sequence(&mut xs, &mut ys, iterations)),
        ),
    ]
}

fn main() {
    let counted = std::env::var("VZOREK_SAMPLER_INSTRUCTIONS").ok();
    // The value, if a number, is the first iteration counted (default 0: sample index 0).
    let first = counted.as_deref().and_then(|v| v.parse().ok()).unwrap_or(0);
    let mut variants = variants(first);
    if counted.is_some() {
        for (_, run) in &mut variants {
            black_box(run(black_box(COUNTED_ITERATIONS)));
        }
        return;
    }
    let mut criterion = Criterion::default().configure_from_args();
    let mut group = criterion.benchmark_group("sampler_next_2d");
    group.throughput(Throughput::Elements(VALUES_PER_ITERATION));
    for (name, run) in &mut variants {
        group.bench_function(*name, |b| b.iter(|| black_box(run(1))));
    }
    group.finish();
    criterion.final_summary();
}

//! `next_2d` throughput of every sampler against `sobol_burley::sample_4d` and
//! `halton::Sequence`, in one criterion group. One iteration starts a pixel sample and draws
//! four 2D values (eight dimensions); throughput is per 2D value.
//!
//! Run: `taskset -c 1 cargo bench --bench sampler -- --warm-up-time 1 --measurement-time 2`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::{UVec2, Vec2};
use std::hint::black_box;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Sampler, Sobol, Stratified,
};

const VALUES_PER_ITERATION: u64 = 4;

fn bench_sampler<S: Sampler>(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    mut sampler: S,
) {
    group.bench_function(name, |b| {
        let mut i = 0u32;
        b.iter(|| {
            sampler.start_pixel_sample(UVec2::new(i & 63, (i >> 6) & 63), i >> 12);
            i = i.wrapping_add(1);
            let mut acc = Vec2::ZERO;
            for _ in 0..VALUES_PER_ITERATION {
                acc += sampler.next_2d();
            }
            black_box(acc)
        })
    });
}

fn next_2d(c: &mut Criterion) {
    let mut group = c.benchmark_group("sampler_next_2d");
    group.throughput(Throughput::Elements(VALUES_PER_ITERATION));
    let spp = 64;
    bench_sampler(
        &mut group,
        "vzorek Independent",
        Independent::new(spp, 1).unwrap(),
    );
    bench_sampler(
        &mut group,
        "vzorek Stratified",
        Stratified::new(spp, 1).unwrap(),
    );
    bench_sampler(
        &mut group,
        "vzorek LatinHypercube",
        LatinHypercube::new(spp, 1).unwrap(),
    );
    let halton = Halton::new(spp, 1).unwrap();
    bench_sampler(&mut group, "vzorek Halton (Owen)", halton.clone());
    let permuted = halton
        .clone()
        .with_scramble(HaltonScramble::DigitPermutation);
    bench_sampler(&mut group, "vzorek Halton (digit permutation)", permuted);
    let plain = halton.with_scramble(HaltonScramble::None);
    bench_sampler(&mut group, "vzorek Halton (unscrambled)", plain);
    bench_sampler(
        &mut group,
        "vzorek Hammersley",
        Hammersley::new(spp, 1).unwrap(),
    );
    bench_sampler(&mut group, "vzorek Sobol", Sobol::new(spp, 1).unwrap());
    group.bench_function("sobol_burley sample_4d", |b| {
        let mut i = 0u32;
        b.iter(|| {
            let seed = i >> 6;
            let (a, c) = (
                sobol_burley::sample_4d(i, 0, seed),
                sobol_burley::sample_4d(i, 1, seed),
            );
            i = i.wrapping_add(1);
            black_box([a, c])
        })
    });
    group.bench_function("halton Sequence (bases 2, 3)", |b| {
        let (mut xs, mut ys) = (halton::Sequence::new(2), halton::Sequence::new(3));
        b.iter(|| {
            let mut acc = (0.0, 0.0);
            for _ in 0..VALUES_PER_ITERATION {
                acc.0 += xs.next().unwrap_or(0.0);
                acc.1 += ys.next().unwrap_or(0.0);
            }
            black_box(acc)
        })
    });
    group.finish();
}

criterion_group!(benches, next_2d);
criterion_main!(benches);

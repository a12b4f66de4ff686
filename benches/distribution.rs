//! Discrete sampling and building against `rand_distr` 0.6's `WeightedIndex<f32>` (f32 CDF,
//! binary search) and `WeightedAliasIndex<f32>` (alias table), and the 2048 × 1024
//! environment map. Every sampler in a group is driven by the same `Pcg32` stream.
//!
//! `cargo bench --bench distribution --all-features -- --warm-up-time 1 --measurement-time 2`

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::UVec2;
use rand::distr::Distribution;
use rand_distr::weighted::{WeightedAliasIndex, WeightedIndex};
use vzorek::distribution::{Discrete1D, EnvMap};
use vzorek::rng::Pcg32;

const SIZES: [usize; 4] = [16, 1024, 65_536, 1 << 21];

fn uniform_weights(n: usize) -> Vec<f32> {
    let mut rng = Pcg32::new(7, 1);
    (0..n).map(|_| rng.next_f32() + 1e-3).collect()
}

fn sample(c: &mut Criterion) {
    let mut group = c.benchmark_group("discrete_sample");
    for n in SIZES {
        let weights = uniform_weights(n);
        let ours = Discrete1D::from_weights(&weights).unwrap();
        let index = WeightedIndex::new(&weights).unwrap();
        let alias = WeightedAliasIndex::new(weights.clone()).unwrap();
        group.bench_with_input(BenchmarkId::new("vzorek_sample_bits", n), &n, |b, _| {
            let mut rng = Pcg32::new(1, 2);
            b.iter(|| black_box(ours.sample_bits(rng.next_u32())))
        });
        group.bench_with_input(BenchmarkId::new("vzorek_index_only", n), &n, |b, _| {
            let mut rng = Pcg32::new(1, 2);
            b.iter(|| black_box(ours.sample_index_bits(rng.next_u32())))
        });
        group.bench_with_input(BenchmarkId::new("WeightedIndex", n), &n, |b, _| {
            let mut rng = Pcg32::new(1, 2);
            b.iter(|| black_box(index.sample(&mut rng)))
        });
        group.bench_with_input(BenchmarkId::new("WeightedAliasIndex", n), &n, |b, _| {
            let mut rng = Pcg32::new(1, 2);
            b.iter(|| black_box(alias.sample(&mut rng)))
        });
    }
    group.finish();
}

fn build(c: &mut Criterion) {
    let mut group = c.benchmark_group("discrete_build");
    group.sample_size(10);
    for n in SIZES {
        let weights = uniform_weights(n);
        group.bench_with_input(BenchmarkId::new("vzorek_from_weights", n), &n, |b, _| {
            b.iter(|| black_box(Discrete1D::from_weights(black_box(&weights)).unwrap()))
        });
        let mut ours = Discrete1D::from_weights(&weights).unwrap();
        group.bench_with_input(BenchmarkId::new("vzorek_rebuild", n), &n, |b, _| {
            b.iter(|| ours.rebuild(black_box(&weights)).unwrap())
        });
        group.bench_with_input(BenchmarkId::new("WeightedIndex", n), &n, |b, _| {
            b.iter(|| black_box(WeightedIndex::new(black_box(&weights)).unwrap()))
        });
        group.bench_with_input(BenchmarkId::new("WeightedAliasIndex", n), &n, |b, _| {
            b.iter(|| black_box(WeightedAliasIndex::new(black_box(weights.clone())).unwrap()))
        });
    }
    group.finish();
}

fn envmap(c: &mut Criterion) {
    let (width, height) = (2048, 1024);
    let mut rng = Pcg32::new(3, 4);
    // HDR-like: log-normal luminance.
    let luminance: Vec<f32> = (0..width * height)
        .map(|_| (4.0 * (rng.next_f32() - 0.5)).exp())
        .collect();
    let mut group = c.benchmark_group("envmap_2048x1024");
    group.sample_size(10);
    group.bench_function("build", |b| {
        b.iter(|| black_box(EnvMap::from_luminance(width, height, black_box(&luminance)).unwrap()))
    });
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    group.bench_function("sample", |b| {
        let mut rng = Pcg32::new(1, 2);
        b.iter(|| black_box(env.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()))))
    });
    group.finish();
}

criterion_group!(benches, sample, build, envmap);
criterion_main!(benches);

//! Discrete sampling and building against `rand_distr` 0.6's `WeightedIndex<f32>` (f32 CDF,
//! binary search) and `WeightedAliasIndex<f32>` (alias table), and the 2048 × 1024
//! environment map. Every sampler in a group is driven by the same `Pcg32` stream.
//!
//! `cargo bench --bench distribution --all-features -- --warm-up-time 1 --measurement-time 2`
//!
//! With `DISTRIBUTION_LOOP=<sampler>:<n>:<samples>:<builds>` set, the binary instead builds
//! the named sampler `builds` times and draws `samples` from it, for instruction and cache
//! counts under `valgrind --tool=callgrind` (the differences of two runs give the cost per
//! sample or per build, free of set-up costs). Samplers: `vzorek`, `vzorek_index`,
//! `WeightedIndex`, `WeightedAliasIndex`, `envmap` (n ignored, 2048 × 1024).

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group};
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

/// A 2048 × 1024 HDR-like RGB sky: log-normal channels.
fn hdr_rgb(width: usize, height: usize) -> Vec<[f32; 3]> {
    let mut rng = Pcg32::new(5, 6);
    let mut channel = || (4.0 * (rng.next_f32() - 0.5)).exp();
    (0..width * height)
        .map(|_| [channel(), channel(), channel()])
        .collect()
}

/// Rec. 709 luminance in f32, what `WeightedIndex` is given for the environment map.
fn luminance_of(rgb: &[[f32; 3]]) -> Vec<f32> {
    rgb.iter()
        .map(|&[r, g, b]| 0.2126 * r + 0.7152 * g + 0.0722 * b)
        .collect()
}

fn envmap(c: &mut Criterion) {
    let (width, height) = (2048, 1024);
    let mut rng = Pcg32::new(3, 4);
    // HDR-like: log-normal luminance.
    let luminance: Vec<f32> = (0..width * height)
        .map(|_| (4.0 * (rng.next_f32() - 0.5)).exp())
        .collect();
    let rgb = hdr_rgb(width, height);
    let rgb_luminance = luminance_of(&rgb);
    let mut group = c.benchmark_group("envmap_2048x1024");
    group.sample_size(10);
    group.bench_function("build", |b| {
        b.iter(|| black_box(EnvMap::from_luminance(width, height, black_box(&luminance)).unwrap()))
    });
    group.bench_function("build_rgb", |b| {
        b.iter(|| black_box(EnvMap::from_rgb(width, height, black_box(&rgb)).unwrap()))
    });
    let mut in_place = EnvMap::from_rgb(width, height, &rgb).unwrap();
    group.bench_function("rebuild_rgb", |b| {
        b.iter(|| {
            in_place
                .rebuild_from_rgb(width, height, black_box(&rgb))
                .unwrap()
        })
    });
    group.bench_function("rebuild_rows_rgb_64_of_1024", |b| {
        b.iter(|| {
            in_place
                .rebuild_rows_rgb(black_box(&rgb), 480..544)
                .unwrap()
        })
    });
    group.bench_function("WeightedIndex_luminance", |b| {
        b.iter(|| black_box(WeightedIndex::new(black_box(&rgb_luminance)).unwrap()))
    });
    let env = EnvMap::from_luminance(width, height, &luminance).unwrap();
    group.bench_function("sample", |b| {
        let mut rng = Pcg32::new(1, 2);
        b.iter(|| black_box(env.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()))))
    });
    group.finish();
}

/// One sampler, built `builds` times, then sampled `samples` times (see the crate docs above).
fn counted_loop(spec: &str) {
    let parts: Vec<&str> = spec.split(':').collect();
    let [name, n, samples, builds] = parts[..] else {
        panic!("DISTRIBUTION_LOOP=<sampler>:<n>:<samples>:<builds>, got {spec}");
    };
    let (n, samples, builds): (usize, usize, usize) = (
        n.parse().unwrap(),
        samples.parse().unwrap(),
        builds.parse().unwrap(),
    );
    let weights = uniform_weights(n);
    let mut rng = Pcg32::new(1, 2);
    let mut checksum = 0usize;
    match name {
        "vzorek" | "vzorek_index" => {
            let mut d = Discrete1D::from_weights(&weights).unwrap();
            for _ in 1..builds {
                d.rebuild(black_box(&weights)).unwrap();
            }
            if name == "vzorek" {
                for _ in 0..samples {
                    checksum += black_box(d.sample_bits(rng.next_u32())).index;
                }
            } else {
                for _ in 0..samples {
                    checksum += black_box(d.sample_index_bits(rng.next_u32()));
                }
            }
        }
        "WeightedIndex" => {
            let mut index = WeightedIndex::new(&weights).unwrap();
            for _ in 1..builds {
                index = black_box(WeightedIndex::new(black_box(&weights)).unwrap());
            }
            for _ in 0..samples {
                checksum += black_box(index.sample(&mut rng));
            }
        }
        "WeightedAliasIndex" => {
            let mut alias = WeightedAliasIndex::new(weights.clone()).unwrap();
            for _ in 1..builds {
                alias = black_box(WeightedAliasIndex::new(black_box(weights.clone())).unwrap());
            }
            for _ in 0..samples {
                checksum += black_box(alias.sample(&mut rng));
            }
        }
        "envmap" => {
            let luminance = uniform_weights(2048 * 1024);
            let mut env = EnvMap::from_luminance(2048, 1024, &luminance).unwrap();
            for _ in 1..builds {
                env = black_box(EnvMap::from_luminance(2048, 1024, &luminance).unwrap());
            }
            for _ in 0..samples {
                let s = env.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
                checksum += black_box(s).pixel.x as usize;
            }
        }
        "envmap_rgb" | "WeightedIndex_luminance" => {
            let rgb = hdr_rgb(2048, 1024);
            if name == "WeightedIndex_luminance" {
                let luminance = luminance_of(&rgb);
                for _ in 0..builds {
                    black_box(WeightedIndex::new(black_box(&luminance)).unwrap());
                }
                println!("{spec}: done");
                return;
            }
            let mut env = EnvMap::from_rgb(2048, 1024, &rgb).unwrap();
            for _ in 1..builds {
                env.rebuild_from_rgb(2048, 1024, black_box(&rgb)).unwrap();
            }
            for _ in 0..samples {
                let s = env.sample_bits(UVec2::new(rng.next_u32(), rng.next_u32()));
                checksum += black_box(s).pixel.x as usize;
            }
        }
        _ => panic!("unknown sampler {name}"),
    }
    println!("{spec}: checksum {checksum}");
}

criterion_group!(benches, sample, build, envmap);

fn main() {
    if let Ok(spec) = std::env::var("DISTRIBUTION_LOOP") {
        counted_loop(&spec);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}

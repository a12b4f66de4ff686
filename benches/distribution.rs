//! Discrete sampling and building against `rand_distr` 0.6's `WeightedIndex<f32>` (f32 CDF,
//! binary search) and `WeightedAliasIndex<f32>` (alias table), and the 2048 × 1024
//! environment map. Every sampler in a group is driven by the same `Pcg32` stream.
//!
//! `cargo bench --bench distribution --all-features -- --warm-up-time 1 --measurement-time 2`
//!
//! With `DISTRIBUTION_LOOP=<sampler>:<n>:<samples>:<builds>` set, the binary instead builds
//! the named sampler `builds` times and draws `samples` from it, for instruction and cache
//! counts under `valgrind --tool=callgrind` (the differences of two runs give the cost per
//! sample or per build, free of set-up costs). Samplers: `vzorek`, `vzorek_index`, `vzorek_pmf`,
//! `vzorek_from_weights` (builds by `from_weights`, where `vzorek` rebuilds), `WeightedIndex`,
//! `WeightedAliasIndex`, `envmap` (n ignored, 2048 × 1024), `envmap_rgb` (rebuilds from RGB),
//! `envmap_from_rgb` (builds by `from_rgb`), `WeightedIndex_luminance`.
//!
//! With `DISTRIBUTION_INTERLEAVED=<rounds>` set, the binary instead times the builds of
//! BENCHMARKS.md (#23) interleaved, each contender once per round in turn, and prints medians,
//! minima and their ratios to the peer (a loaded machine changes speed during a run; this
//! spreads the change over every contender alike); `DISTRIBUTION_INTERLEAVED=<rounds>:sample`
//! times the samples of `discrete_sample` (n = 1 024 and 65 536) the same way.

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
        group.bench_with_input(BenchmarkId::new("vzorek_index_and_pmf", n), &n, |b, _| {
            let mut rng = Pcg32::new(1, 2);
            b.iter(|| black_box(ours.sample_index_and_pmf_bits(rng.next_u32())))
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
        "vzorek" | "vzorek_index" | "vzorek_pmf" => {
            let mut d = Discrete1D::from_weights(&weights).unwrap();
            for _ in 1..builds {
                d.rebuild(black_box(&weights)).unwrap();
            }
            if name == "vzorek" {
                for _ in 0..samples {
                    checksum += black_box(d.sample_bits(rng.next_u32())).index;
                }
            } else if name == "vzorek_pmf" {
                for _ in 0..samples {
                    checksum += black_box(d.sample_index_and_pmf_bits(rng.next_u32())).0;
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
        "vzorek_from_weights" => {
            let mut d = Discrete1D::from_weights(&weights).unwrap();
            for _ in 1..builds {
                d = black_box(Discrete1D::from_weights(black_box(&weights)).unwrap());
            }
            checksum += d.sample_index_bits(rng.next_u32());
        }
        "envmap_from_rgb" => {
            let rgb = hdr_rgb(2048, 1024);
            let mut env = EnvMap::from_rgb(2048, 1024, &rgb).unwrap();
            for _ in 1..builds {
                env = black_box(EnvMap::from_rgb(2048, 1024, black_box(&rgb)).unwrap());
            }
            checksum += env.sample_index_bits(UVec2::new(1, 2)).x as usize;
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

/// Times each contender of a group once per round, in turn, so that a change of the
/// machine's load hits them alike; prints the median and the minimum over the rounds of each,
/// and their ratios to the last contender (the peer).
fn interleave(
    name: &str,
    rounds: usize,
    repeat: usize,
    contenders: &mut [(&str, &mut dyn FnMut())],
) {
    let mut times = vec![Vec::with_capacity(rounds); contenders.len()];
    for _ in 0..rounds {
        for ((_, run), times) in contenders.iter_mut().zip(&mut times) {
            let start = std::time::Instant::now();
            for _ in 0..repeat {
                run();
            }
            times.push(start.elapsed().as_secs_f64() / repeat as f64);
        }
    }
    let stats: Vec<(f64, f64)> = times
        .iter_mut()
        .map(|t| {
            t.sort_by(f64::total_cmp);
            (t[t.len() / 2], t[0])
        })
        .collect();
    let (peer_median, peer_min) = *stats.last().unwrap();
    for ((label, _), (median, min)) in contenders.iter().zip(&stats) {
        println!(
            "{name} {label}: median {:.3} ms, min {:.3} ms; ratio to peer: median {:.2}, min {:.2}",
            median * 1e3,
            min * 1e3,
            median / peer_median,
            min / peer_min
        );
    }
}

/// The sampling comparisons of BENCHMARKS.md (#23) timed by [`interleave`]: each contender
/// draws `SAMPLES` samples from the same `Pcg32` stream per run (`black_box` on every
/// result, as in the criterion group), at n = 1 024 and 65 536.
fn interleaved_samples(rounds: usize) {
    const SAMPLES: usize = 100_000;
    for n in [1024usize, 65_536] {
        let weights = uniform_weights(n);
        let ours = Discrete1D::from_weights(&weights).unwrap();
        let alias = WeightedAliasIndex::new(weights.clone()).unwrap();
        let (ours, alias) = (&ours, &alias);
        interleave(
            &format!("discrete_sample/{n} ({SAMPLES} samples)"),
            rounds,
            1,
            &mut [
                ("sample_bits", &mut || {
                    let mut rng = Pcg32::new(1, 2);
                    for _ in 0..SAMPLES {
                        black_box(ours.sample_bits(rng.next_u32()));
                    }
                }),
                ("sample_index_and_pmf_bits", &mut || {
                    let mut rng = Pcg32::new(1, 2);
                    for _ in 0..SAMPLES {
                        black_box(ours.sample_index_and_pmf_bits(rng.next_u32()));
                    }
                }),
                ("sample_index_bits", &mut || {
                    let mut rng = Pcg32::new(1, 2);
                    for _ in 0..SAMPLES {
                        black_box(ours.sample_index_bits(rng.next_u32()));
                    }
                }),
                ("WeightedAliasIndex::sample", &mut || {
                    let mut rng = Pcg32::new(1, 2);
                    for _ in 0..SAMPLES {
                        black_box(alias.sample(&mut rng));
                    }
                }),
            ],
        );
    }
}

/// `DISTRIBUTION_INTERLEAVED=<rounds>`: the build comparisons of BENCHMARKS.md (#23) timed by
/// [`interleave`]; `<rounds>:sample` times only the sampling comparisons
/// ([`interleaved_samples`]).
fn interleaved(rounds: usize) {
    for (n, repeat) in [(1024usize, 200usize), (65_536, 8), (1 << 21, 1)] {
        let weights = uniform_weights(n);
        let mut ours = Discrete1D::from_weights(&weights).unwrap();
        let w = &weights;
        interleave(
            &format!("discrete_build/{n}"),
            rounds,
            repeat,
            &mut [
                ("from_weights", &mut || {
                    black_box(Discrete1D::from_weights(black_box(w)).unwrap());
                }),
                ("rebuild", &mut || ours.rebuild(black_box(w)).unwrap()),
                ("WeightedIndex::new", &mut || {
                    black_box(WeightedIndex::new(black_box(w)).unwrap());
                }),
            ],
        );
    }
    let (width, height) = (2048, 1024);
    let rgb = hdr_rgb(width, height);
    let luminance = luminance_of(&rgb);
    let mut in_place = EnvMap::from_rgb(width, height, &rgb).unwrap();
    let (rgb, luminance) = (&rgb, &luminance);
    interleave(
        "envmap_2048x1024",
        rounds,
        1,
        &mut [
            ("from_rgb", &mut || {
                black_box(EnvMap::from_rgb(width, height, black_box(rgb)).unwrap());
            }),
            ("rebuild_from_rgb", &mut || {
                in_place
                    .rebuild_from_rgb(width, height, black_box(rgb))
                    .unwrap()
            }),
            ("from_luminance", &mut || {
                black_box(EnvMap::from_luminance(width, height, black_box(luminance)).unwrap());
            }),
            ("WeightedIndex::new(luminance)", &mut || {
                black_box(WeightedIndex::new(black_box(luminance)).unwrap());
            }),
        ],
    );
}

criterion_group!(benches, sample, build, envmap);

fn main() {
    if let Ok(spec) = std::env::var("DISTRIBUTION_INTERLEAVED") {
        match spec.split_once(':') {
            Some((rounds, "sample")) => interleaved_samples(rounds.parse().unwrap()),
            _ => interleaved(spec.parse().unwrap()),
        }
        return;
    }
    if let Ok(spec) = std::env::var("DISTRIBUTION_LOOP") {
        counted_loop(&spec);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}

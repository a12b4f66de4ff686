//! QMC core benchmarks: radical inverse in base 2 and 3, 8-D Halton points and scrambling,
//! against the lecture's floating-point loop, a bare bit reversal, the `halton` crate and
//! `sobol_burley`, all in the same criterion groups.
//!
//! `cargo bench --bench qmc -- --warm-up-time 1 --measurement-time 2`
//!
//! Every measurement evaluates `BATCH` consecutive indices from `FIRST_INDEX` (about 10⁶, a
//! renderer's sample index: 21 bits, 13 base-3 digits); criterion reports time per index.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use vzorek::qmc;

const FIRST_INDEX: u64 = 1 << 20;
const BATCH: u64 = 1024;

/// The lecture's `RadicalInverse`, transcribed: accumulates digits in `f64`.
#[inline(always)]
fn slide_radical_inverse(base: i32, mut i: i32) -> f64 {
    let radical = 1.0 / base as f64;
    let mut digit = radical;
    let mut inverse = 0.0;
    while i != 0 {
        inverse += digit * (i % base) as f64;
        digit *= radical;
        i /= base;
    }
    inverse
}

/// Runs `f` over the batch and folds the outputs' bits so nothing is optimized away.
#[inline(always)]
fn over_batch(mut f: impl FnMut(u64) -> u32) -> u32 {
    let mut acc = 0u32;
    for i in FIRST_INDEX..FIRST_INDEX + BATCH {
        acc = acc.rotate_left(1) ^ f(black_box(i));
    }
    acc
}

fn one_base(c: &mut Criterion, base: u32, group_name: &str) {
    let mut group = c.benchmark_group(group_name);
    group.throughput(Throughput::Elements(BATCH));
    group.bench_function("vzorek radical_inverse_f32 (runtime base)", |b| {
        b.iter(|| over_batch(|i| qmc::radical_inverse_f32(black_box(base), i).to_bits()))
    });
    group.bench_function("vzorek radical_inverse (runtime base, u32)", |b| {
        b.iter(|| over_batch(|i| qmc::radical_inverse(black_box(base), i)))
    });
    group.bench_function("vzorek radical_inverse_base (constant base, u32)", |b| {
        b.iter(|| {
            over_batch(|i| match base {
                2 => qmc::radical_inverse_base::<2>(i),
                _ => qmc::radical_inverse_base::<3>(i),
            })
        })
    });
    group.bench_function("slide f64 loop (runtime base)", |b| {
        b.iter(|| {
            over_batch(|i| {
                (slide_radical_inverse(black_box(base as i32), i as i32) as f32).to_bits()
            })
        })
    });
    group.bench_function("slide f64 loop (constant base)", |b| {
        b.iter(|| {
            over_batch(|i| {
                let x = match base {
                    2 => slide_radical_inverse(2, i as i32),
                    _ => slide_radical_inverse(3, i as i32),
                };
                (x as f32).to_bits()
            })
        })
    });
    if base == 2 {
        group.bench_function("bare reverse_bits -> f32", |b| {
            b.iter(|| over_batch(|i| vzorek::fixed::to_f32((i as u32).reverse_bits()).to_bits()))
        });
    }
    group.bench_function("halton::number", |b| {
        b.iter(|| {
            over_batch(|i| (halton::number(black_box(base as u8), i as usize) as f32).to_bits())
        })
    });
    group.bench_function("halton::Sequence (iterator)", |b| {
        b.iter(|| {
            let mut sequence = halton::Sequence::new(black_box(base as u8));
            sequence.nth(FIRST_INDEX as usize - 1);
            let mut acc = 0u32;
            for x in sequence.take(BATCH as usize) {
                acc = acc.rotate_left(1) ^ (x as f32).to_bits();
            }
            acc
        })
    });
    group.bench_function("sobol_burley::sample (1 dimension)", |b| {
        b.iter(|| over_batch(|i| sobol_burley::sample(i as u32, black_box(0), 7).to_bits()))
    });
    group.finish();
}

fn radical_inverse_base2(c: &mut Criterion) {
    one_base(c, 2, "radical_inverse_base2");
}

fn radical_inverse_base3(c: &mut Criterion) {
    one_base(c, 3, "radical_inverse_base3");
}

const BASES_8D: [i32; 8] = [2, 3, 5, 7, 11, 13, 17, 19];

fn halton_8d(c: &mut Criterion) {
    let mut group = c.benchmark_group("halton_8d");
    group.throughput(Throughput::Elements(BATCH));
    let fold = |p: [f32; 8]| p.iter().fold(0u32, |a, x| a.rotate_left(3) ^ x.to_bits());
    group.bench_function("vzorek halton::<8> (constant bases)", |b| {
        b.iter(|| over_batch(|i| fold(qmc::halton::<8>(i))))
    });
    group.bench_function("vzorek halton_f32 (runtime dimension)", |b| {
        b.iter(|| over_batch(|i| fold(core::array::from_fn(|d| qmc::halton_f32(black_box(d), i)))))
    });
    group.bench_function("slide f64 loop (runtime bases)", |b| {
        b.iter(|| {
            over_batch(|i| {
                fold(core::array::from_fn(|d| {
                    slide_radical_inverse(black_box(BASES_8D[d]), i as i32) as f32
                }))
            })
        })
    });
    group.bench_function("slide f64 loop (constant bases)", |b| {
        b.iter(|| {
            over_batch(|i| {
                fold(core::array::from_fn(|d| {
                    slide_radical_inverse(BASES_8D[d], i as i32) as f32
                }))
            })
        })
    });
    group.bench_function("halton::number", |b| {
        b.iter(|| {
            over_batch(|i| {
                fold(core::array::from_fn(|d| {
                    halton::number(black_box(BASES_8D[d] as u8), i as usize) as f32
                }))
            })
        })
    });
    group.bench_function("sobol_burley::sample_4d x2", |b| {
        b.iter(|| {
            over_batch(|i| {
                let a = sobol_burley::sample_4d(i as u32, black_box(0), 7);
                let b = sobol_burley::sample_4d(i as u32, black_box(1), 7);
                fold([a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]])
            })
        })
    });
    group.finish();
}

fn scrambled(c: &mut Criterion) {
    let mut group = c.benchmark_group("scrambled");
    group.throughput(Throughput::Elements(BATCH));
    group.bench_function("vzorek radical_inverse_owen base 2", |b| {
        b.iter(|| over_batch(|i| qmc::radical_inverse_owen(black_box(2), i, 7)))
    });
    group.bench_function("vzorek radical_inverse_owen base 3", |b| {
        b.iter(|| over_batch(|i| qmc::radical_inverse_owen(black_box(3), i, 7)))
    });
    group.bench_function("vzorek radical_inverse_permuted base 3", |b| {
        b.iter(|| over_batch(|i| qmc::radical_inverse_permuted(black_box(3), i, 7)))
    });
    group.bench_function("vzorek radical_inverse_permuted base 19", |b| {
        b.iter(|| over_batch(|i| qmc::radical_inverse_permuted(black_box(19), i, 7)))
    });
    group.bench_function(
        "sobol_burley::sample (Owen-scrambled Sobol, 1 dimension)",
        |b| b.iter(|| over_batch(|i| sobol_burley::sample(i as u32, black_box(0), 7).to_bits())),
    );
    group.finish();
}

criterion_group!(
    benches,
    radical_inverse_base2,
    radical_inverse_base3,
    halton_8d,
    scrambled
);
criterion_main!(benches);

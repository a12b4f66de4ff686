//! Weighted reservoir sampling (#18): time per candidate of `Reservoir::update` (f32 `u`)
//! and `update_bits` (0.32 fixed-point `u`) against PBRT-v4's
//! `WeightedReservoirSampler::Add` (`src/pbrt/util/sampling.h`), ported below, in the same
//! criterion group. All three stream the same 4 096 (weight, u) pairs — the `u`s come from
//! the caller, as in vzorek, so the comparison is of the update itself (PBRT draws its `u`
//! from a member PCG32; that draw is the same work in either library and is left out).
//! The merge of two reservoirs is timed against PBRT's `Merge` too.
//!
//! `taskset -c 1 cargo bench --bench reservoir -- --warm-up-time 1 --measurement-time 3`
//!
//! With `RESERVOIR_INSTRUCTIONS=<variant>` the binary runs one variant over the batch
//! 1 000 times and exits, for `valgrind --tool=callgrind` (see BENCHMARKS.md).

use std::hint::black_box;

use criterion::{Criterion, Throughput};
use vzorek::estimate::Reservoir;
use vzorek::fixed::to_f32;
use vzorek::rng::Pcg32;

const BATCH: usize = 4096;

/// PBRT-v4's `WeightedReservoirSampler<T>` (fields `weightSum`, `reservoirWeight`,
/// `reservoir`), with `Add` and `Merge` as PBRT has them, the `u` passed in.
#[derive(Clone, Copy, Default)]
struct PbrtReservoir<T: Copy + Default> {
    weight_sum: f32,
    reservoir_weight: f32,
    reservoir: T,
}

impl<T: Copy + Default> PbrtReservoir<T> {
    #[inline]
    fn add(&mut self, sample: T, weight: f32, u: f32) -> bool {
        self.weight_sum += weight;
        let p = weight / self.weight_sum;
        if u < p {
            self.reservoir = sample;
            self.reservoir_weight = weight;
            return true;
        }
        false
    }

    #[inline]
    fn merge(&mut self, other: &PbrtReservoir<T>, u: f32) {
        if other.weight_sum > 0.0 && self.add(other.reservoir, other.weight_sum, u) {
            self.reservoir_weight = other.reservoir_weight;
        }
    }
}

struct Inputs {
    weights: Vec<f32>,
    us: Vec<f32>,
    bits: Vec<u32>,
}

/// Weights over six decades (like RIS weights p̂/p of lights), a tenth of them 0.
fn inputs() -> Inputs {
    let mut rng = Pcg32::new(18, 4096);
    let weights = (0..BATCH)
        .map(|i| {
            if i % 10 == 3 {
                0.0
            } else {
                libm::exp2f(rng.next_f32() * 20.0 - 10.0)
            }
        })
        .collect();
    let bits: Vec<u32> = (0..BATCH).map(|_| rng.next_u32()).collect();
    let us = bits.iter().map(|&x| to_f32(x)).collect();
    Inputs { weights, us, bits }
}

#[inline(never)]
fn vzorek_update(input: &Inputs) -> Reservoir<u32> {
    let mut r = Reservoir::new();
    for (i, (&w, &u)) in input.weights.iter().zip(&input.us).enumerate() {
        r.update(i as u32, w, u);
    }
    r
}

#[inline(never)]
fn vzorek_update_bits(input: &Inputs) -> Reservoir<u32> {
    let mut r = Reservoir::new();
    for (i, (&w, &x)) in input.weights.iter().zip(&input.bits).enumerate() {
        r.update_bits(i as u32, w, x);
    }
    r
}

#[inline(never)]
fn pbrt_add(input: &Inputs) -> PbrtReservoir<u32> {
    let mut r = PbrtReservoir::default();
    for (i, (&w, &u)) in input.weights.iter().zip(&input.us).enumerate() {
        r.add(i as u32, w, u);
    }
    r
}

/// Streams of 8 candidates, as in RIS over a few light samples: 512 reservoirs, each kept
/// candidate folded into a checksum.
const SHORT: usize = 8;

#[inline(never)]
fn vzorek_update_short(input: &Inputs) -> u32 {
    let mut checksum = 0u32;
    for (chunk, (ws, us)) in input
        .weights
        .chunks_exact(SHORT)
        .zip(input.us.chunks_exact(SHORT))
        .enumerate()
    {
        let mut r = Reservoir::new();
        for (i, (&w, &u)) in ws.iter().zip(us).enumerate() {
            r.update((chunk * SHORT + i) as u32, w, u);
        }
        checksum = checksum.wrapping_add(r.selected().copied().unwrap_or(0));
    }
    checksum
}

#[inline(never)]
fn pbrt_add_short(input: &Inputs) -> u32 {
    let mut checksum = 0u32;
    for (chunk, (ws, us)) in input
        .weights
        .chunks_exact(SHORT)
        .zip(input.us.chunks_exact(SHORT))
        .enumerate()
    {
        let mut r = PbrtReservoir::default();
        for (i, (&w, &u)) in ws.iter().zip(us).enumerate() {
            r.add((chunk * SHORT + i) as u32, w, u);
        }
        if r.weight_sum > 0.0 {
            checksum = checksum.wrapping_add(r.reservoir);
        }
    }
    checksum
}

/// Pairs of single-candidate reservoirs merged in a chain (a stand-in for spatial reuse).
#[inline(never)]
fn vzorek_merge(input: &Inputs) -> Reservoir<u32> {
    let mut r = Reservoir::new();
    for (i, (&w, &u)) in input.weights.iter().zip(&input.us).enumerate() {
        let mut other = Reservoir::new();
        other.update(i as u32, w, 0.0);
        r.merge_same_target(&other, u);
    }
    r
}

#[inline(never)]
fn pbrt_merge(input: &Inputs) -> PbrtReservoir<u32> {
    let mut r = PbrtReservoir::default();
    for (i, (&w, &u)) in input.weights.iter().zip(&input.us).enumerate() {
        let mut other = PbrtReservoir::default();
        other.add(i as u32, w, 0.0);
        r.merge(&other, u);
    }
    r
}

fn instructions(variant: &str, input: &Inputs) {
    for _ in 0..1000 {
        match variant {
            "update" => drop(black_box(vzorek_update(black_box(input)))),
            "update_bits" => drop(black_box(vzorek_update_bits(black_box(input)))),
            "pbrt_add" => drop(black_box(pbrt_add(black_box(input)).reservoir)),
            "update_short" => drop(black_box(vzorek_update_short(black_box(input)))),
            "pbrt_add_short" => drop(black_box(pbrt_add_short(black_box(input)))),
            "merge" => drop(black_box(vzorek_merge(black_box(input)))),
            "pbrt_merge" => drop(black_box(pbrt_merge(black_box(input)).reservoir)),
            other => panic!("unknown RESERVOIR_INSTRUCTIONS variant {other}"),
        }
    }
}

/// Interleaved timing for a loaded machine: `rounds` rounds, each timing every variant over
/// 20 batches back to back; prints the minimum and median nanoseconds per candidate of each
/// and their ratios to PBRT's (the minimum is the figure least disturbed by other processes).
fn interleaved(input: &Inputs, rounds: usize) {
    type Variant = (&'static str, fn(&Inputs) -> u32);
    let variants: [Variant; 7] = [
        ("pbrt_add", |i| pbrt_add(i).reservoir),
        ("update", |i| {
            vzorek_update(i).selected().copied().unwrap_or(0)
        }),
        ("update_bits", |i| {
            vzorek_update_bits(i).selected().copied().unwrap_or(0)
        }),
        ("pbrt_add_short", pbrt_add_short),
        ("update_short", vzorek_update_short),
        ("pbrt_merge", |i| pbrt_merge(i).reservoir),
        ("merge", |i| {
            vzorek_merge(i).selected().copied().unwrap_or(0)
        }),
    ];
    let mut times: Vec<Vec<f64>> = vec![Vec::new(); variants.len()];
    for _ in 0..rounds {
        for (k, (_, f)) in variants.iter().enumerate() {
            let start = std::time::Instant::now();
            for _ in 0..20 {
                black_box(f(black_box(input)));
            }
            times[k].push(start.elapsed().as_secs_f64() * 1e9 / (20 * BATCH) as f64);
        }
    }
    for t in &mut times {
        t.sort_by(f64::total_cmp);
    }
    for (k, (name, _)) in variants.iter().enumerate() {
        let (min, median) = (times[k][0], times[k][rounds / 2]);
        println!("{name:>16}: min {min:.3} ns, median {median:.3} ns per candidate");
    }
    let ratio = |a: usize, b: usize| {
        (
            times[a][0] / times[b][0],
            times[a][rounds / 2] / times[b][rounds / 2],
        )
    };
    for (name, a, b) in [
        ("update / Add", 1, 0),
        ("update_bits / Add", 2, 0),
        ("short update / Add", 4, 3),
    ] {
        let (min, median) = ratio(a, b);
        println!("{name:>20}: {min:.3} (minima), {median:.3} (medians)");
    }
}

fn main() {
    let input = inputs();
    // The ported PBRT sampler and vzorek choose the same candidate on this stream.
    let (a, b) = (vzorek_update(&input), pbrt_add(&input));
    assert_eq!(a.selected().copied(), Some(b.reservoir));
    assert_eq!(a.weight_sum(), b.weight_sum);
    assert_eq!(vzorek_update_short(&input), pbrt_add_short(&input));
    if let Ok(rounds) = std::env::var("RESERVOIR_INTERLEAVED") {
        interleaved(&input, rounds.parse().unwrap_or(200));
        return;
    }
    if let Ok(variant) = std::env::var("RESERVOIR_INSTRUCTIONS") {
        instructions(&variant, &input);
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    let mut group = c.benchmark_group("reservoir update, per candidate");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("pbrt-v4 WeightedReservoirSampler::Add", |b| {
        b.iter(|| pbrt_add(black_box(&input)).reservoir)
    });
    group.bench_function("vzorek Reservoir::update", |b| {
        b.iter(|| vzorek_update(black_box(&input)))
    });
    group.bench_function("vzorek Reservoir::update_bits", |b| {
        b.iter(|| vzorek_update_bits(black_box(&input)))
    });
    group.finish();
    let mut group = c.benchmark_group("reservoir update, streams of 8, per candidate");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("pbrt-v4 WeightedReservoirSampler::Add", |b| {
        b.iter(|| pbrt_add_short(black_box(&input)))
    });
    group.bench_function("vzorek Reservoir::update", |b| {
        b.iter(|| vzorek_update_short(black_box(&input)))
    });
    group.finish();
    let mut group = c.benchmark_group("reservoir merge, per merge");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("pbrt-v4 WeightedReservoirSampler::Merge", |b| {
        b.iter(|| pbrt_merge(black_box(&input)).reservoir)
    });
    group.bench_function("vzorek Reservoir::merge_same_target", |b| {
        b.iter(|| vzorek_merge(black_box(&input)))
    });
    group.finish();
    c.final_summary();
}

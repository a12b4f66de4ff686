//! QMC core benchmarks: radical inverse in base 2 and 3, 8-D Halton points and scrambling,
//! against the floating-point loop of Křivánek's notes, a bare bit reversal, the `halton`
//! crate and `sobol_burley`, all in the same criterion groups.
//!
//! Time: `taskset -c 1 cargo bench --bench qmc -- --warm-up-time 1 --measurement-time 2`.
//! Instructions (repeatable on a loaded machine): build with `cargo bench --bench qmc
//! --no-run`, then run the binary under `valgrind --tool=callgrind` with
//! `VZOREK_QMC_INSTRUCTIONS=1`, which calls every variant once instead of running criterion;
//! `callgrind_annotate --inclusive=yes` then gives each `qmc::variant_*` function's count
//! for one batch.
//!
//! Every variant evaluates `BATCH` consecutive indices from `FIRST_INDEX` (2²⁰, about a
//! renderer's sample index: 13 base-3 digits); criterion reports time per batch.

use criterion::{Criterion, Throughput};
use std::hint::black_box;
use vzorek::qmc;

const FIRST_INDEX: u64 = 1 << 20;
const BATCH: u64 = 1024;
const BASES_8D: [i32; 8] = [2, 3, 5, 7, 11, 13, 17, 19];

/// `RadicalInverse` of Křivánek's notes, transcribed: accumulates digits in `f64`.
#[inline(always)]
fn notes_radical_inverse(base: i32, mut i: i32) -> f64 {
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
fn over_batch(first: u64, mut f: impl FnMut(u64) -> u32) -> u32 {
    let mut acc = 0u32;
    for i in first..first + BATCH {
        acc = acc.rotate_left(1) ^ f(black_box(i));
    }
    acc
}

#[inline(always)]
fn fold8(p: [f32; 8]) -> u32 {
    p.iter().fold(0u32, |a, x| a.rotate_left(3) ^ x.to_bits())
}

/// `(group, name, function over one batch)`.
type Variant = (&'static str, &'static str, fn(u64) -> u32);

/// Defines one `#[inline(never)]` function per variant (so callgrind can count it) and the
/// table of `(group, name, function)`.
macro_rules! variants {
    ($($fn_name:ident, $group:literal, $name:literal, |$i:ident| $body:expr;)*) => {
        $(
            #[inline(never)]
            fn $fn_name(first: u64) -> u32 {
                over_batch(first, |$i| $body)
            }
        )*
        const VARIANTS: &[Variant] = &[$(($group, $name, $fn_name)),*];
    };
}

#[inline(never)]
fn variant_halton_sequence(first: u64, base: u8) -> u32 {
    let mut sequence = halton::Sequence::new(black_box(base));
    sequence.nth(first as usize - 1);
    let mut acc = 0u32;
    for x in sequence.take(BATCH as usize) {
        acc = acc.rotate_left(1) ^ (x as f32).to_bits();
    }
    acc
}

fn variant_halton_sequence_base2(first: u64) -> u32 {
    variant_halton_sequence(first, 2)
}

fn variant_halton_sequence_base3(first: u64) -> u32 {
    variant_halton_sequence(first, 3)
}

variants! {
    variant_b2_vzorek_f32, "radical_inverse_base2", "vzorek radical_inverse_f32 (runtime base)",
        |i| qmc::radical_inverse_f32(black_box(2), i).to_bits();
    variant_b2_vzorek_const, "radical_inverse_base2", "vzorek radical_inverse_base::<2> (u32)",
        |i| qmc::radical_inverse_base::<2>(i);
    variant_b2_notes_runtime, "radical_inverse_base2", "notes f64 loop (runtime base)",
        |i| (notes_radical_inverse(black_box(2), i as i32) as f32).to_bits();
    variant_b2_notes_const, "radical_inverse_base2", "notes f64 loop (constant base)",
        |i| (notes_radical_inverse(2, i as i32) as f32).to_bits();
    variant_b2_bare_reverse_bits, "radical_inverse_base2", "bare reverse_bits -> f32",
        |i| vzorek::fixed::to_f32((i as u32).reverse_bits()).to_bits();
    variant_b2_halton_number, "radical_inverse_base2", "halton::number",
        |i| (halton::number(black_box(2), i as usize) as f32).to_bits();
    variant_b2_sobol, "radical_inverse_base2", "sobol_burley::sample (1 dimension)",
        |i| sobol_burley::sample(i as u32, black_box(0), 7).to_bits();
    variant_b3_vzorek_f32, "radical_inverse_base3", "vzorek radical_inverse_f32 (runtime base)",
        |i| qmc::radical_inverse_f32(black_box(3), i).to_bits();
    variant_b3_vzorek_const, "radical_inverse_base3", "vzorek radical_inverse_base::<3> (u32)",
        |i| qmc::radical_inverse_base::<3>(i);
    variant_b3_vzorek_large_base, "radical_inverse_base3", "vzorek radical_inverse base 8161 (no table)",
        |i| qmc::radical_inverse(black_box(8161), i);
    variant_b3_vzorek_runtime59, "radical_inverse_base3", "vzorek radical_inverse(59, i) (runtime divisor)",
        |i| qmc::radical_inverse(black_box(59), i);
    variant_b3_vzorek_const59, "radical_inverse_base3", "vzorek radical_inverse_base::<59> (constant divisor)",
        |i| qmc::radical_inverse_base::<59>(i);
    variant_b3_notes_runtime, "radical_inverse_base3", "notes f64 loop (runtime base)",
        |i| (notes_radical_inverse(black_box(3), i as i32) as f32).to_bits();
    variant_b3_notes_const, "radical_inverse_base3", "notes f64 loop (constant base)",
        |i| (notes_radical_inverse(3, i as i32) as f32).to_bits();
    variant_b3_halton_number, "radical_inverse_base3", "halton::number",
        |i| (halton::number(black_box(3), i as usize) as f32).to_bits();
    variant_b3_sobol, "radical_inverse_base3", "sobol_burley::sample (1 dimension)",
        |i| sobol_burley::sample(i as u32, black_box(1), 7).to_bits();
    variant_h8_vzorek_const, "halton_8d", "vzorek halton::<8> (constant bases)",
        |i| fold8(qmc::halton::<8>(i));
    variant_h8_vzorek_runtime, "halton_8d", "vzorek halton_f32 (runtime dimension)",
        |i| fold8(core::array::from_fn(|d| qmc::halton_f32(black_box(d), i)));
    variant_h8_notes_runtime, "halton_8d", "notes f64 loop (runtime bases)",
        |i| fold8(core::array::from_fn(|d| notes_radical_inverse(black_box(BASES_8D[d]), i as i32) as f32));
    variant_h8_notes_const, "halton_8d", "notes f64 loop (constant bases)",
        |i| fold8(core::array::from_fn(|d| notes_radical_inverse(BASES_8D[d], i as i32) as f32));
    variant_h8_halton_number, "halton_8d", "halton::number",
        |i| fold8(core::array::from_fn(|d| halton::number(black_box(BASES_8D[d] as u8), i as usize) as f32));
    variant_h8_sobol, "halton_8d", "sobol_burley::sample_4d x2",
        |i| {
            let a = sobol_burley::sample_4d(i as u32, black_box(0), 7);
            let b = sobol_burley::sample_4d(i as u32, black_box(1), 7);
            fold8([a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]])
        };
    variant_s_owen2, "scrambled", "vzorek radical_inverse_owen base 2",
        |i| qmc::radical_inverse_owen(black_box(2), i, 7);
    variant_s_owen3, "scrambled", "vzorek radical_inverse_owen base 3",
        |i| qmc::radical_inverse_owen(black_box(3), i, 7);
    variant_s_owen5, "scrambled", "vzorek radical_inverse_owen base 5",
        |i| qmc::radical_inverse_owen(black_box(5), i, 7);
    variant_s_owen13, "scrambled", "vzorek radical_inverse_owen base 13",
        |i| qmc::radical_inverse_owen(black_box(13), i, 7);
    variant_s_owen19, "scrambled", "vzorek radical_inverse_owen base 19",
        |i| qmc::radical_inverse_owen(black_box(19), i, 7);
    variant_s_owen8161, "scrambled", "vzorek radical_inverse_owen base 8161",
        |i| qmc::radical_inverse_owen(black_box(8161), i, 7);
    variant_s_permuted3, "scrambled", "vzorek radical_inverse_permuted base 3",
        |i| qmc::radical_inverse_permuted(black_box(3), i, 7);
    variant_s_permuted19, "scrambled", "vzorek radical_inverse_permuted base 19",
        |i| qmc::radical_inverse_permuted(black_box(19), i, 7);
    variant_s_sobol, "scrambled", "sobol_burley::sample (Owen-scrambled Sobol, 1 dimension)",
        |i| sobol_burley::sample(i as u32, black_box(0), 7).to_bits();
}

const SEQUENCES: &[Variant] = &[
    (
        "radical_inverse_base2",
        "halton::Sequence (iterator)",
        variant_halton_sequence_base2,
    ),
    (
        "radical_inverse_base3",
        "halton::Sequence (iterator)",
        variant_halton_sequence_base3,
    ),
];

fn main() {
    let all = || VARIANTS.iter().chain(SEQUENCES);
    if std::env::var_os("VZOREK_QMC_INSTRUCTIONS").is_some() {
        for (_, _, run) in all() {
            black_box(run(black_box(FIRST_INDEX)));
        }
        return;
    }
    let mut criterion = Criterion::default().configure_from_args();
    for group_name in [
        "radical_inverse_base2",
        "radical_inverse_base3",
        "halton_8d",
        "scrambled",
    ] {
        let mut group = criterion.benchmark_group(group_name);
        group.throughput(Throughput::Elements(BATCH));
        for (_, name, run) in all().filter(|(g, _, _)| *g == group_name) {
            group.bench_function(*name, |b| b.iter(|| run(black_box(FIRST_INDEX))));
        }
        group.finish();
    }
    criterion.final_summary();
}

//! Golden values of the quasi-Monte Carlo module: radical inverses in several bases (plain,
//! `f32`/`f64`/`u64` views, inverse), digit-permuted and Owen-scrambled radical inverses
//! (scrambled Halton points), and the scrambles themselves.

use crate::Out;
use crate::inputs::UNIT_BITS;
use vzorek::qmc;

/// Bases: 2 (the bit-reversal special case), small primes, a large prime (the 1024th), and
/// the degenerate 0 and 1 the functions define as 0.
const BASES: [u32; 8] = [2, 3, 5, 7, 13, 127, 8161, 0];
/// Indices: the start, digit-count boundaries, and large 64-bit values.
const INDICES: [u64; 10] = [0, 1, 2, 7, 8, 100, 4095, 65_537, 1 << 40, u64::MAX];
/// Scrambling seeds.
const SEEDS: [u32; 3] = [0, 1, 0x9E37_79B9];

pub(crate) fn emit(out: &mut Out<'_>) {
    out.u32("qmc.PRIMES.last", qmc::PRIMES[qmc::PRIME_COUNT - 1]);
    for base in BASES {
        out.u32("qmc.resolvable_digits", qmc::resolvable_digits(base));
        for index in INDICES {
            let fraction = qmc::radical_inverse(base, index);
            out.u32("qmc.radical_inverse", fraction);
            out.f32(
                "qmc.radical_inverse_f32",
                qmc::radical_inverse_f32(base, index),
            );
            out.f64(
                "qmc.radical_inverse_f64",
                qmc::radical_inverse_f64(base, index),
            );
            out.u64(
                "qmc.radical_inverse_u64",
                qmc::radical_inverse_u64(base, index),
            );
            let digits = qmc::resolvable_digits(base).min(12);
            out.u64(
                "qmc.inverse_radical_inverse",
                qmc::inverse_radical_inverse(base, fraction, digits),
            );
            for seed in SEEDS {
                out.u32(
                    "qmc.radical_inverse_permuted",
                    qmc::radical_inverse_permuted(base, index, seed),
                );
                out.u32(
                    "qmc.radical_inverse_owen",
                    qmc::radical_inverse_owen(base, index, seed),
                );
            }
        }
    }
    out.u32(
        "qmc.radical_inverse_base::<3>",
        qmc::radical_inverse_base::<3>(12_345),
    );
    emit_scrambles(out);
    emit_halton(out);
    emit_scrambled_halton(out);
}

/// Halton points: dimensions 0..8 (bases 2..19), indices 0..16, dimension-major. The wasm32
/// check replays `vzorek_halton(dimension, index)` over the same grid.
fn emit_halton(out: &mut Out<'_>) {
    for dimension in 0..8 {
        for index in 0..16 {
            out.f32(
                "halton.f32",
                qmc::radical_inverse_f32(qmc::PRIMES[dimension], index),
            );
        }
    }
}

fn emit_scrambles(out: &mut Out<'_>) {
    for &x in &UNIT_BITS {
        for seed in SEEDS {
            out.u32("qmc.owen_scramble_base2", qmc::owen_scramble_base2(x, seed));
            out.u32(
                "qmc.owen_scramble_reversed",
                qmc::owen_scramble_reversed(x, seed),
            );
            out.u32("qmc.cranley_patterson", qmc::cranley_patterson(x, seed));
        }
    }
    for len in [0, 1, 2, 3, 10, 1000, u32::MAX] {
        for index in [0, 1, 5, 999, u32::MAX] {
            out.u32("qmc.permute", qmc::permute(index, len, 1234));
        }
    }
    out.u64(
        "qmc.reverse_digits",
        qmc::reverse_digits(10, 123_456_789, 12),
    );
}

/// Scrambled Halton points: dimension `d` uses base `PRIMES[d]`, digit-permuted or Owen
/// scrambled with one seed, over the first points and a far-away run.
fn emit_scrambled_halton(out: &mut Out<'_>) {
    for index in (0..16).chain(1_000_000..1_000_004) {
        for dimension in [0, 1, 2, 5, 31, 1023] {
            let base = qmc::PRIMES[dimension];
            out.u32(
                "halton.permuted",
                qmc::radical_inverse_permuted(base, index, 7),
            );
            out.u32("halton.owen", qmc::radical_inverse_owen(base, index, 7));
            out.u32("halton.affine", qmc::radical_inverse_affine(base, index, 7));
        }
    }
}

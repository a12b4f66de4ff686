//! The QMC core for any base, index and seed: radical inverses equal the exact u128 rational
//! reference and stay below 1, `inverse_radical_inverse` inverts them, scrambles keep their
//! elementary intervals, and Halton / Hammersley points are in [0, 1) for special indices.

mod support;

use proptest::prelude::*;
use support::{SPECIAL_U32, assert_unit_interval, config};
use vzorek::qmc::*;

/// Bases: the degenerate ones, small primes, a composite, the largest prime in the table,
/// and the extremes.
const BASES: [u32; 10] = [0, 1, 2, 3, 4, 5, 10, 7919, 65_537, u32::MAX];

/// Indices at the edges of u32 and u64.
const INDICES: [u64; 8] = [
    0,
    1,
    2,
    u32::MAX as u64,
    1 << 32,
    1 << 63,
    u64::MAX - 1,
    u64::MAX,
];

/// ⌊Φ_b(i) · 2³²⌋ from the exact rational reversed-digits / b^m.
fn reference(base: u32, mut index: u64) -> u32 {
    if base < 2 {
        return 0;
    }
    let b = u128::from(base);
    let (mut reversed, mut power) = (0u128, 1u128);
    while index > 0 {
        reversed = reversed * b + u128::from(index % u64::from(base));
        index /= u64::from(base);
        power *= b;
    }
    ((reversed << 32) / power) as u32
}

#[test]
fn radical_inverses_match_the_reference_and_stay_below_one_for_special_bases_and_indices() {
    for &base in &BASES {
        for &index in &INDICES {
            assert_eq!(
                radical_inverse(base, index),
                reference(base, index),
                "Φ_{base}({index})"
            );
            assert_eq!(
                (radical_inverse_u64(base, index) >> 32) as u32,
                reference(base, index)
            );
            assert_unit_interval(radical_inverse_f32(base, index), "radical_inverse_f32");
            assert!((0.0..1.0).contains(&radical_inverse_f64(base, index)));
            for &seed in &SPECIAL_U32[..if cfg!(miri) { 2 } else { SPECIAL_U32.len() }] {
                // Both scrambles are total; in base ≥ 2 digit 0 is a permutation of a₀.
                let permuted = radical_inverse_permuted(base, index, seed);
                let owen = radical_inverse_owen(base, index, seed);
                if base < 2 {
                    assert_eq!((permuted, owen), (0, 0));
                }
            }
            for digits in [0, 1, 2, 20, 32, 64, u32::MAX] {
                let m = digits.min(resolvable_digits(base));
                let found = inverse_radical_inverse(base, radical_inverse(base, index), digits);
                if base >= 2 && m > 0 {
                    let cells = u64::from(base).pow(m);
                    assert!(found < cells);
                    if index < cells {
                        assert_eq!(found, index, "base {base}, {digits} digits");
                    }
                } else {
                    assert_eq!(found, 0);
                }
            }
        }
    }
}

#[test]
fn halton_and_hammersley_points_are_in_the_unit_interval_for_special_indices() {
    for &index in &INDICES {
        for dimension in [0, 1, 15, 16, PRIME_COUNT - 1, PRIME_COUNT, usize::MAX] {
            assert_unit_interval(halton_f32(dimension, index), "halton_f32");
        }
        for x in halton::<8>(index) {
            assert_unit_interval(x, "halton");
        }
    }
    for &index in &SPECIAL_U32 {
        for &count in &SPECIAL_U32 {
            let p = hammersley_2d(index, count);
            assert_unit_interval(p.x, "hammersley_2d.x");
            assert_unit_interval(p.y, "hammersley_2d.y");
            for x in hammersley::<4>(index, count) {
                assert_unit_interval(x, "hammersley");
            }
        }
    }
}

#[test]
fn permute_is_a_bijection_for_every_small_length_and_special_seed() {
    for len in 1..=(support::count(64 * 1024) as u32 / 1024).max(8) {
        for &seed in &SPECIAL_U32 {
            let mut seen = vec![false; len as usize];
            for i in 0..len {
                let p = permute(i, len, seed) as usize;
                assert!(!seen[p], "permute(·, {len}, {seed:#x}) repeats {p}");
                seen[p] = true;
            }
        }
    }
    for &len in &SPECIAL_U32 {
        for &index in &SPECIAL_U32 {
            assert!(permute(index, len, 7) < len.max(1));
        }
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn radical_inverse_matches_the_u128_reference(base in prop_oneof![2u32..64, any::<u32>()], index in any::<u64>()) {
        prop_assert_eq!(radical_inverse(base, index), reference(base, index));
    }

    #[test]
    fn inverse_radical_inverse_recovers_every_index_below_base_to_the_m(
        base in prop::sample::select(&PRIMES[..64]),
        index in any::<u64>(),
        digits in 1u32..40,
    ) {
        let m = digits.min(resolvable_digits(base));
        let index = index % u64::from(base).pow(m);
        prop_assert_eq!(inverse_radical_inverse(base, radical_inverse(base, index), digits), index);
    }

    #[test]
    fn scrambles_keep_the_first_digit_stratum_of_every_base(
        base in prop::sample::select(&PRIMES[..if cfg!(miri) { 6 } else { 32 }]),
        seed in any::<u32>(),
        start in any::<u64>(),
    ) {
        // b consecutive indices cover every first digit once, so their scrambled first
        // digits are a permutation of 0..b, for both scrambles.
        let first_digit = |x: u32| ((u64::from(x) * u64::from(base)) >> 32) as usize;
        let start = start - start % u64::from(base);
        prop_assume!(start <= u64::MAX - u64::from(base));
        for scramble in [radical_inverse_permuted, radical_inverse_owen] {
            let mut seen = vec![false; base as usize];
            for i in start..start + u64::from(base) {
                let d = first_digit(scramble(base, i, seed));
                prop_assert!(!seen[d], "base {}, seed {}: digit {} twice", base, seed, d);
                seen[d] = true;
            }
        }
    }

    #[test]
    fn owen_scramble_base2_keeps_exactly_the_common_leading_bits(x in any::<u32>(), y in any::<u32>(), seed in any::<u32>()) {
        prop_assert_eq!((x ^ y).leading_zeros(), (owen_scramble_base2(x, seed) ^ owen_scramble_base2(y, seed)).leading_zeros());
    }
}

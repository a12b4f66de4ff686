//! Exactness of the radical inverse against a u128 rational reference, and its inverse.

use vzorek::qmc::{
    PRIMES, inverse_radical_inverse, radical_inverse, radical_inverse_base, radical_inverse_f32,
    radical_inverse_f64, radical_inverse_u64, resolvable_digits,
};
use vzorek::rng::Pcg32;

/// Φ_b(i) as the exact rational `R / bⁿ` in u128 (`R` = the reversed digits).
fn reference_rational(base: u32, mut index: u64) -> (u128, u128) {
    let b = base as u128;
    let (mut reversed, mut power) = (0u128, 1u128);
    while index != 0 {
        reversed = reversed * b + (index % base as u64) as u128;
        power *= b;
        index /= base as u64;
    }
    (reversed, power)
}

/// `⌊Φ_b(i) · 2³²⌋` by one plain u128 division.
fn reference_fraction(base: u32, index: u64) -> u32 {
    let (reversed, power) = reference_rational(base, index);
    ((reversed << 32) / power) as u32
}

/// `⌊Φ_b(i) · 2⁶⁴⌋` by long division in two 32-bit steps.
fn reference_fraction_u64(base: u32, index: u64) -> u64 {
    let (reversed, power) = reference_rational(base, index);
    let high = (reversed << 32) / power;
    let low = (((reversed << 32) % power) << 32) / power;
    ((high as u64) << 32) | low as u64
}

#[test]
fn radical_inverse_is_exact_for_every_prime_base_over_the_first_100000_indices() {
    for &base in PRIMES.iter() {
        for index in 0..100_000u64 {
            assert_eq!(
                radical_inverse(base, index),
                reference_fraction(base, index),
                "base {base}, index {index}"
            );
        }
    }
}

/// Indices whose digits are all `b − 1` (Φ closest to 1) and their neighbours.
fn all_top_digit_indices(base: u32) -> impl Iterator<Item = u64> {
    let b = base as u128;
    let mut power = b;
    core::iter::from_fn(move || {
        if power > u64::MAX as u128 + 1 {
            return None;
        }
        let top = (power - 1) as u64;
        power *= b;
        Some(top)
    })
    .flat_map(|top| [top, top.wrapping_add(1), top.wrapping_sub(1)])
}

#[test]
fn radical_inverse_is_exact_for_random_u64_indices_and_u64_max() {
    let mut rng = Pcg32::new(2026, 2);
    let odd_bases = [
        4u32,
        6,
        10,
        16,
        255,
        256,
        65_535,
        65_536,
        65_537,
        u32::MAX - 1,
        u32::MAX,
    ];
    for &base in PRIMES.iter().chain(odd_bases.iter()) {
        let randoms: Vec<u64> = (0..200).map(|_| rng.next_u64()).collect();
        let shorts: Vec<u64> = (0..50)
            .map(|_| rng.next_u64() >> (rng.next_u32() % 64))
            .collect();
        let edges = [
            u64::MAX,
            u64::MAX - 1,
            u32::MAX as u64,
            u32::MAX as u64 + 1,
            1 << 63,
        ];
        let indices = randoms.iter().chain(&shorts).chain(&edges).copied();
        for index in indices.chain(all_top_digit_indices(base)) {
            let expected = reference_fraction(base, index);
            assert_eq!(
                radical_inverse(base, index),
                expected,
                "base {base}, index {index}"
            );
            assert_eq!(
                radical_inverse_u64(base, index),
                reference_fraction_u64(base, index),
                "u64: base {base}, index {index}"
            );
        }
    }
}

#[test]
fn random_bases_are_exact_too() {
    let mut rng = Pcg32::new(7, 7);
    for _ in 0..20_000 {
        let base = (rng.next_u32() >> (rng.next_u32() % 31)).max(2);
        let index = rng.next_u64() >> (rng.next_u32() % 64);
        assert_eq!(
            radical_inverse(base, index),
            reference_fraction(base, index),
            "base {base}, index {index}"
        );
    }
}

#[test]
fn constant_base_fast_path_matches_the_runtime_base() {
    let mut rng = Pcg32::new(1, 1);
    for _ in 0..10_000 {
        let index = rng.next_u64() >> (rng.next_u32() % 64);
        assert_eq!(radical_inverse_base::<3>(index), radical_inverse(3, index));
        assert_eq!(
            radical_inverse_base::<5>(index),
            reference_fraction(5, index)
        );
        assert_eq!(
            radical_inverse_base::<8161>(index),
            reference_fraction(8161, index)
        );
    }
}

#[test]
fn radical_inverse_f32_and_f64_are_below_one_everywhere() {
    let mut rng = Pcg32::new(3, 3);
    for &base in PRIMES.iter().chain(&[u32::MAX, 65_536]) {
        let randoms: Vec<u64> = (0..64).map(|_| rng.next_u64()).collect();
        for index in all_top_digit_indices(base).chain(randoms).chain([u64::MAX]) {
            let x = radical_inverse_f32(base, index);
            assert!(
                (0.0..1.0).contains(&x),
                "f32: base {base}, index {index}: {x}"
            );
            let y = radical_inverse_f64(base, index);
            assert!(
                (0.0..1.0).contains(&y),
                "f64: base {base}, index {index}: {y}"
            );
        }
    }
    // The largest base-2 value: every bit set.
    assert!(radical_inverse_f32(2, u64::MAX) < 1.0);
    assert!(radical_inverse_f64(2, u64::MAX) < 1.0);
}

#[test]
fn base_two_reproduces_the_table_of_krivaneks_notes() {
    let table = [0.5f32, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875];
    for (i, &expected) in (1u64..=7).zip(table.iter()) {
        assert_eq!(radical_inverse_f32(2, i), expected, "i = {i}");
        assert_eq!(radical_inverse_f64(2, i), expected as f64, "i = {i}");
    }
    assert_eq!(radical_inverse_f32(2, 0), 0.0);
}

#[test]
fn base_two_is_a_bit_reversal_and_bases_zero_and_one_are_zero() {
    let mut rng = Pcg32::new(9, 9);
    for _ in 0..1000 {
        let index = rng.next_u64();
        assert_eq!(radical_inverse(2, index), (index as u32).reverse_bits());
        assert_eq!(radical_inverse_u64(2, index), index.reverse_bits());
        assert_eq!(radical_inverse(0, index), 0);
        assert_eq!(radical_inverse(1, index), 0);
        assert_eq!(radical_inverse_f64(1, index), 0.0);
    }
}

#[test]
fn inverse_radical_inverse_round_trips_for_the_first_64_primes_and_every_resolvable_digit_count() {
    let mut rng = Pcg32::new(11, 11);
    for &base in &PRIMES[..64] {
        for digits in 1..=resolvable_digits(base) {
            let cells = (base as u64).pow(digits);
            let exhaustive = cells <= 2048;
            let count = if exhaustive { cells } else { 2048 };
            for k in 0..count {
                let index = if exhaustive {
                    k
                } else {
                    rng.next_u64() % cells
                };
                for index in [index, cells - 1 - index] {
                    let fraction = radical_inverse(base, index);
                    assert_eq!(
                        inverse_radical_inverse(base, fraction, digits),
                        index,
                        "base {base}, digits {digits}, index {index}"
                    );
                }
            }
        }
    }
}

#[test]
fn naive_digit_reading_of_a_truncated_fraction_would_be_wrong() {
    // Φ₃(1) = 0.1₃, but its truncated fraction reads 0.0222…₃ digit by digit.
    let fraction = radical_inverse(3, 1);
    assert_eq!((fraction as u64 * 3) >> 32, 0, "naive first digit");
    assert_eq!(inverse_radical_inverse(3, fraction, 1), 1);
    assert_eq!(inverse_radical_inverse(3, fraction, 20), 1);
}

#[test]
fn inverse_radical_inverse_clamps_digits_and_handles_degenerate_bases() {
    assert_eq!(inverse_radical_inverse(0, 123, 5), 0);
    assert_eq!(inverse_radical_inverse(1, 123, 5), 0);
    assert_eq!(inverse_radical_inverse(7, 123, 0), 0);
    // 33 digits in base 2 clamp to 32: the full bit reversal.
    assert_eq!(
        inverse_radical_inverse(2, 0x8000_0001, 33),
        0x8000_0001u32.reverse_bits() as u64
    );
    // Every input is accepted and stays below base^digits.
    for fraction in [0u32, 1, u32::MAX / 2, u32::MAX - 1, u32::MAX] {
        for base in [2u32, 3, 8161, 65_536, u32::MAX] {
            let digits = resolvable_digits(base);
            let cells = (base as u128).pow(digits);
            assert!((inverse_radical_inverse(base, fraction, 64) as u128) < cells);
        }
    }
}

/// The index whose radical inverse in `base` is `reversed / base^digits`: the `digits` base-`b`
/// digits of `reversed` in the opposite order.
fn index_of_reversed(base: u32, mut reversed: u128, digits: u32) -> u64 {
    let mut index = 0u128;
    for _ in 0..digits {
        index = index * base as u128 + reversed % base as u128;
        reversed /= base as u128;
    }
    index as u64
}

/// Radical inverses a hair above a multiple of 2⁻³² (and of 2⁻⁶⁴) are where an `f64` estimate of
/// the quotient can round below the integer: for each base, the two largest digit counts `n`
/// whose indices fit a u64 (`bⁿ` far above 2⁵³), and 64 targets `k`, the index with the
/// smallest reversed digits `R ≥ k·bⁿ/2³²` has `Φ·2³²` within `2³²/bⁿ` above `k`, so the floor
/// must be exactly `k`; the 0.64 value is checked against the u128 reference (its low half is the
/// floor of the first step's remainder, which the same near-integer makes fragile).
#[test]
fn radical_inverse_just_above_a_multiple_of_two_pow_minus_32_floors_to_it() {
    let mut rng = Pcg32::new(2026, 13);
    for base in [3u32, 5, 7, 11, 13, 31, 127, 251, 65_521] {
        let b = base as u128;
        // The most digits whose power (and so every index) fits a u64, and one fewer.
        let mut most = 0;
        while b.pow(most + 1) <= u64::MAX as u128 {
            most += 1;
        }
        for digits in [most, most - 1] {
            let power = b.pow(digits);
            if power <= 1u128 << 40 {
                continue; // the near-integer gap 2³²/bⁿ is not below the estimate's error
            }
            for _ in 0..64 {
                let k = rng.next_u32() as u128;
                let mut reversed = (k * power).div_ceil(1 << 32);
                if reversed.is_multiple_of(b) {
                    reversed += 1; // the index's top digit must be nonzero (so the index has `digits` digits)
                }
                let index = index_of_reversed(base, reversed, digits);
                assert_eq!(reference_rational(base, index), (reversed, power));
                assert_eq!(reference_fraction(base, index) as u128, k);
                assert_eq!(
                    radical_inverse(base, index) as u128,
                    k,
                    "base {base}, {digits} digits, index {index}"
                );
                assert_eq!(
                    radical_inverse_u64(base, index),
                    reference_fraction_u64(base, index),
                    "u64: base {base}, {digits} digits, index {index}"
                );
            }
        }
    }
}

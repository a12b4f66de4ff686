//! Scrambling: permutations are bijections, scrambles keep elementary intervals, and
//! scrambled points are uniform over seeds. That Owen scrambling is nested (which a digital
//! shift and a position-only permutation, both passing these tests, are not) is tested in
//! `tests/qmc_owen_nesting.rs`.

use vzorek::chi2::pearson_test;
use vzorek::qmc::{
    cranley_patterson, owen_scramble_base2, permute, radical_inverse, radical_inverse_owen,
    radical_inverse_permuted,
};
use vzorek::rng::Pcg32;

fn assert_bijection(len: u32, seed: u32) {
    let mut seen = vec![false; len as usize];
    for i in 0..len {
        let p = permute(i, len, seed);
        assert!(p < len, "len {len}, seed {seed}: {i} -> {p}");
        assert!(!seen[p as usize], "len {len}, seed {seed}: {p} twice");
        seen[p as usize] = true;
    }
}

#[test]
fn permute_is_a_bijection_for_every_len_up_to_700() {
    for len in 1..=700 {
        for seed in [0, 1, 0xdead_beef] {
            assert_bijection(len, seed);
        }
    }
}

#[test]
fn permute_is_a_bijection_for_large_and_power_of_two_lens() {
    for len in [1 << 16, (1 << 16) + 1, 100_003, 1 << 20, (1 << 20) - 1] {
        assert_bijection(len, 42);
    }
}

#[test]
fn permute_handles_degenerate_lens_and_reduces_large_indices() {
    assert_eq!(permute(0, 0, 1), 0);
    assert_eq!(permute(u32::MAX, 0, 1), 0);
    assert_eq!(permute(u32::MAX, 1, 1), 0);
    assert_eq!(permute(13, 10, 5), permute(3, 10, 5));
    assert!(permute(u32::MAX, u32::MAX, 9) < u32::MAX);
    assert!(permute(u32::MAX - 1, u32::MAX, 9) < u32::MAX);
}

/// χ² of how often each ordered pair `(π(0), π(1))` occurs over many seeds.
fn pair_uniformity_p_value(len: u32, seeds: u32) -> f64 {
    let cells = (len * len) as usize;
    let mut observed = vec![0.0; cells];
    for seed in 0..seeds {
        let (a, b) = (permute(0, len, seed), permute(1, len, seed));
        observed[(a * len + b) as usize] += 1.0;
    }
    let per_pair = seeds as f64 / (len * (len - 1)) as f64;
    let expected: Vec<f64> = (0..cells)
        .map(|c| {
            if c as u32 / len == c as u32 % len {
                0.0
            } else {
                per_pair
            }
        })
        .collect();
    for c in 0..cells {
        assert!(expected[c] > 0.0 || observed[c] == 0.0, "π(0) = π(1)");
    }
    let mut scratch = vec![0; cells];
    pearson_test(&observed, &expected, 5.0, &mut scratch)
        .unwrap()
        .p_value
}

#[test]
fn permutations_over_seeds_are_uniform_on_ordered_pairs() {
    // 9 lens, 200 000 seeds each; significance 10⁻³ overall (Šidák-corrected per len).
    // Fails for a permutation that ignores its seed or is a plain rotation, and failed
    // (p < 10⁻²⁵ at len 4 and 5) for an earlier version built only from bit-mixing rounds.
    let lens = [2u32, 3, 4, 5, 7, 16, 17, 32, 61];
    let alpha = vzorek::chi2::sidak_alpha(1e-3, lens.len());
    for len in lens {
        let p = pair_uniformity_p_value(len, 200_000);
        assert!(p > alpha, "len {len}: p = {p}");
    }
}

/// Counts of `(i / b^k)`, `scrambled Φ_b(i)` over the `b^k1 × b^k2` boxes, for every split.
fn assert_one_point_per_elementary_interval(base: u32, k: u32, fractions: &[u32]) {
    let n = (base as u64).pow(k);
    assert_eq!(fractions.len() as u64, n);
    for k1 in 0..=k {
        let k2 = k - k1;
        let (columns, rows) = ((base as u64).pow(k1), (base as u64).pow(k2));
        let mut counts = vec![0u32; n as usize];
        for (i, &y) in fractions.iter().enumerate() {
            let column = i as u64 / (n / columns);
            let row = ((y as u128 * rows as u128) >> 32) as u64;
            counts[(column * rows + row) as usize] += 1;
        }
        assert!(
            counts.iter().all(|&c| c == 1),
            "base {base}, k = {k1} + {k2}: counts {:?}",
            &counts[..counts.len().min(16)]
        );
    }
}

#[test]
fn scrambled_hammersley_sets_keep_one_point_per_elementary_interval() {
    for (base, max_k) in [(2u32, 12u32), (3, 7), (5, 5), (7, 4), (11, 3), (8161, 1)] {
        for k in 1..=max_k {
            let n = (base as u64).pow(k);
            for seed in [0u32, 7, 0x1234_5678] {
                let permuted: Vec<u32> = (0..n)
                    .map(|i| radical_inverse_permuted(base, i, seed))
                    .collect();
                assert_one_point_per_elementary_interval(base, k, &permuted);
                let owen: Vec<u32> = (0..n)
                    .map(|i| radical_inverse_owen(base, i, seed))
                    .collect();
                assert_one_point_per_elementary_interval(base, k, &owen);
            }
        }
    }
}

#[test]
fn owen_scramble_keeps_shared_digit_prefixes_and_only_those() {
    let mut rng = Pcg32::new(5, 5);
    for base in [3u32, 5, 13] {
        for _ in 0..2000 {
            let a = rng.next_u64() % 1_000_000;
            // Same lowest `shared` digits (= leading digits of Φ), then a different one.
            let shared = rng.next_u32() % 6;
            let modulus = (base as u64).pow(shared);
            let b = a - a % modulus
                + (a % modulus + modulus * (1 + rng.next_u64() % 50)) % (modulus * 51);
            let b = b - b % modulus + a % modulus;
            let digit = |x: u64| (x / modulus) % base as u64;
            if digit(a) == digit(b) {
                continue;
            }
            let (sa, sb) = (
                radical_inverse_owen(base, a, 77),
                radical_inverse_owen(base, b, 77),
            );
            let cell = |x: u32, digits: u32| (x as u128 * (base as u128).pow(digits)) >> 32;
            assert_eq!(
                cell(sa, shared),
                cell(sb, shared),
                "base {base}: {a} vs {b}"
            );
            assert_ne!(
                cell(sa, shared + 1),
                cell(sb, shared + 1),
                "base {base}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn owen_scramble_base2_preserves_common_prefix_lengths() {
    let mut rng = Pcg32::new(6, 6);
    for _ in 0..100_000 {
        let (x, seed) = (rng.next_u32(), rng.next_u32());
        let y = x ^ (u32::MAX >> (rng.next_u32() % 32));
        let prefix = (x ^ y).leading_zeros();
        let scrambled =
            (owen_scramble_base2(x, seed) ^ owen_scramble_base2(y, seed)).leading_zeros();
        assert_eq!(prefix, scrambled, "x {x:#x}, y {y:#x}, seed {seed}");
    }
}

#[test]
fn owen_scramble_base2_is_injective_on_a_million_inputs() {
    let mut outputs: Vec<u32> = (0..1u32 << 20)
        .map(|x| owen_scramble_base2(x.wrapping_mul(0x9e37_79b9), 99))
        .collect();
    outputs.sort_unstable();
    outputs.dedup();
    assert_eq!(outputs.len(), 1 << 20);
}

/// χ² of the top 4 bits of a scrambled point over many seeds against 16 equal cells.
fn uniformity_over_seeds_p_value(scramble: impl Fn(u32) -> u32, seeds: u32) -> f64 {
    let mut observed = [0.0f64; 16];
    for seed in 0..seeds {
        observed[(scramble(seed) >> 28) as usize] += 1.0;
    }
    let expected = [seeds as f64 / 16.0; 16];
    let mut scratch = [0usize; 16];
    pearson_test(&observed, &expected, 5.0, &mut scratch)
        .unwrap()
        .p_value
}

#[test]
fn scrambled_points_are_uniform_over_seeds() {
    // 8 cases, 50 000 seeds each, 16 cells; significance 10⁻³ overall (Šidák).
    // An unscrambled point (constant over seeds) fails with p = 0.
    let alpha = vzorek::chi2::sidak_alpha(1e-3, 8);
    let seeds = 50_000;
    for (base, index) in [(2u32, 0u64), (2, 12345), (3, 0), (3, 999), (7, 1 << 40)] {
        let p = uniformity_over_seeds_p_value(|s| radical_inverse_owen(base, index, s), seeds);
        assert!(p > alpha, "owen base {base}, index {index}: p = {p}");
    }
    for (base, index) in [(3u32, 5u64), (5, 0), (2, 77)] {
        let p = uniformity_over_seeds_p_value(|s| radical_inverse_permuted(base, index, s), seeds);
        assert!(p > alpha, "permuted base {base}, index {index}: p = {p}");
    }
}

#[test]
fn unscrambled_points_fail_the_uniformity_check() {
    // The check above can fail: the same point for every seed is rejected.
    let p = uniformity_over_seeds_p_value(|_| radical_inverse(3, 999), 50_000);
    assert!(p < 1e-6);
}

#[test]
fn permuted_zero_tail_stays_below_one_in_every_base() {
    for base in [3u32, 5, 7, 8161, 65_537, u32::MAX] {
        for seed in 0..2000 {
            for index in [0u64, 1, u64::MAX] {
                let x = vzorek::fixed::to_f32(radical_inverse_permuted(base, index, seed));
                assert!(x < 1.0);
                let y = vzorek::fixed::to_f32(radical_inverse_owen(base, index, seed));
                assert!(y < 1.0);
            }
        }
    }
    // Index 0 is not the point 0: its zero digits are permuted too.
    assert!((0..100).any(|seed| radical_inverse_permuted(3, 0, seed) > 1 << 31));
}

#[test]
fn cranley_patterson_rotation_wraps_around_one() {
    assert_eq!(cranley_patterson(0, 0), 0);
    assert_eq!(cranley_patterson(u32::MAX, 1), 0);
    assert_eq!(cranley_patterson(0x8000_0000, 0x8000_0000), 0);
    assert_eq!(cranley_patterson(0x1000_0000, 0x2000_0000), 0x3000_0000);
}

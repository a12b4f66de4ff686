//! Owen scrambling is *nested*: the permutation of digit `j` depends on the digits before it,
//! so two points with different `j`-digit prefixes get independent permutations of digit `j`.
//! The prefix-preservation and uniformity tests of `qmc_scramble.rs` cannot see this: in base
//! 2 a digital shift (XOR with a seed hash) passes them, in bases ≥ 3 a scramble keyed only by
//! digit position does. This file measures nesting itself, for every public Owen scramble
//! (`owen_scramble_base2`, the sampler's `owen_scramble_reversed`, `radical_inverse_owen` in
//! bases 3, 5, 7 and 13), and shows that the statistic rejects the digital shift, a flip keyed
//! by position, a flip keyed by the previous digit only (partly nested), and position-keyed
//! permutations in every base tested.
//!
//! Statistic: for a depth `j` and two distinct `j`-digit prefixes `p ≠ q` (the points whose
//! leading digits are `p` resp. `q`, then zeros; 10 pairs per depth: five differing in one
//! digit, at positions near and far from `j`, and five unrelated), count over `N = 4096` seeds
//! how often digit `j` of the two scrambled points agrees. Under independent uniform
//! permutations the count is Binomial(N, 1/b); a scramble keyed by position only agrees every
//! time. Each count is tested two-sided at `z* = 4.62` standard deviations (normal
//! approximation), which for the at most 264 statistics of a family (base 2: 24 depths × 10
//! pairs + 24 fairness counts; fewer in the other bases) is a family-wise α ≤ 10⁻³
//! (Bonferroni), and ≤ 6·10⁻³ over the six families that must pass.

use vzorek::qmc::{
    owen_scramble_base2, owen_scramble_reversed, radical_inverse_owen, radical_inverse_permuted,
};

const SEEDS: u32 = 4096;
/// Two-sided normal quantile for α = 10⁻³ / 264.
const Z_STAR: f64 = 4.62;
const DEPTHS: u32 = 24;
const PAIRS_PER_DEPTH: u32 = 10;

/// A well-mixed 32-bit seed from a counter (the test's own PCG output permutation, so the
/// seeds do not share structure with the scramble under test).
fn seed_of(counter: u32) -> u32 {
    let state = counter
        .wrapping_mul(747_796_405)
        .wrapping_add(2_891_336_453);
    let word = ((state >> ((state >> 28) + 4)) ^ state).wrapping_mul(277_803_737);
    (word >> 22) ^ word
}

/// `z = (count − N·p) / √(N·p(1−p))`.
fn z_score(count: u32, p: f64) -> f64 {
    let n = SEEDS as f64;
    (count as f64 - n * p) / (n * p * (1.0 - p)).sqrt()
}

/// The prefix pairs of depth `j`: neighbours differing in one digit position (near and far
/// from `j`) and unrelated pairs, from a fixed generator.
fn prefix_pairs(depth: u32, base: u64) -> Vec<(u64, u64)> {
    let count = base.pow(depth);
    let mut state = 0x2545_f491_4f6c_dd1du64 ^ depth as u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state % count
    };
    (0..PAIRS_PER_DEPTH)
        .map(|t| {
            let p = next();
            let q = if t < PAIRS_PER_DEPTH / 2 {
                // Change one digit at position t mod depth (0 = the leading digit).
                let position = depth - 1 - (t % depth);
                let power = base.pow(position);
                let digit = (p / power) % base;
                p - digit * power + ((digit + 1) % base) * power
            } else {
                let mut q = next();
                if q == p {
                    q = (q + 1) % count;
                }
                q
            };
            (p, q)
        })
        .collect()
}

/// The worst |z| of the agreement statistic and of the flip fairness over all depths, for a
/// base-2 scramble of 0.32 fractions.
fn worst_base2_z(scramble: impl Fn(u32, u32) -> u32) -> (f64, f64) {
    let (mut agreement, mut fairness) = (0.0f64, 0.0f64);
    for depth in 1..=DEPTHS {
        let digit = |x: u32| x >> (31 - depth) & 1;
        for (p, q) in prefix_pairs(depth, 2) {
            let (xp, xq) = ((p as u32) << (32 - depth), (q as u32) << (32 - depth));
            let agree = (0..SEEDS)
                .filter(|&s| {
                    let seed = seed_of(s);
                    digit(scramble(xp, seed)) == digit(scramble(xq, seed))
                })
                .count() as u32;
            agreement = agreement.max(z_score(agree, 0.5).abs());
        }
        let x = 0x5555_5555u32 >> (32 - depth) << (32 - depth);
        let flips = (0..SEEDS)
            .filter(|&s| digit(scramble(x, seed_of(s))) != digit(x))
            .count() as u32;
        fairness = fairness.max(z_score(flips, 0.5).abs());
    }
    (agreement, fairness)
}

/// Digit `position` (0 = leading) of a 0.32 fraction in base `base`.
fn digit_of(x: u32, base: u64, position: u32) -> u64 {
    ((x as u128 * (base as u128).pow(position + 1)) >> 32) as u64 % base
}

/// The worst |z| of the agreement statistic for a base-`base` scramble of radical inverses.
fn worst_base_z(base: u32, depths: u32, scramble: impl Fn(u64, u32) -> u32) -> f64 {
    let b = base as u64;
    let mut worst = 0.0f64;
    for depth in 1..=depths {
        for (p, q) in prefix_pairs(depth, b) {
            // The index whose radical inverse has leading digits p is p's digit reversal.
            let index = |prefix: u64| {
                let (mut rest, mut index) = (prefix, 0u64);
                for _ in 0..depth {
                    index = index * b + rest % b;
                    rest /= b;
                }
                index
            };
            let (ip, iq) = (index(p), index(q));
            let agree = (0..SEEDS)
                .filter(|&s| {
                    let seed = seed_of(s);
                    digit_of(scramble(ip, seed), b, depth) == digit_of(scramble(iq, seed), b, depth)
                })
                .count() as u32;
            worst = worst.max(z_score(agree, 1.0 / b as f64).abs());
        }
    }
    worst
}

#[test]
fn owen_scramble_base2_flips_different_prefixes_independently_across_seeds() {
    let (agreement, fairness) = worst_base2_z(owen_scramble_base2);
    assert!(agreement < Z_STAR, "prefix agreement |z| = {agreement}");
    assert!(fairness < Z_STAR, "flip fairness |z| = {fairness}");
    // The sampler's form: the Laine–Karras permutation on reversed bits, hashed seeds.
    let reversed =
        |x: u32, seed: u32| owen_scramble_reversed(x.reverse_bits(), seed).reverse_bits();
    let (agreement, fairness) = worst_base2_z(reversed);
    assert!(agreement < Z_STAR, "prefix agreement |z| = {agreement}");
    assert!(fairness < Z_STAR, "flip fairness |z| = {fairness}");
}

#[test]
fn a_digital_shift_and_a_position_keyed_flip_fail_the_nesting_statistic() {
    // XOR with a seed hash: every prefix flips digit j the same way, so the agreement is N
    // (z = 64) while fairness and prefix preservation hold.
    let shift = |x: u32, seed: u32| x ^ seed_of(seed);
    let (agreement, fairness) = worst_base2_z(shift);
    assert!(
        agreement > Z_STAR && fairness < Z_STAR,
        "{agreement} {fairness}"
    );
    // A flip per digit position chosen by a hash of (seed, position): in base 2 a permutation
    // keyed by position is such a flip, whatever hash chooses it.
    let by_position = |x: u32, seed: u32| {
        (0..32u32).fold(x, |acc, position| {
            acc ^ ((seed_of(seed ^ position.wrapping_mul(0x9e37_79b9)) & 1) << (31 - position))
        })
    };
    let (agreement, fairness) = worst_base2_z(by_position);
    assert!(
        agreement > Z_STAR && fairness < Z_STAR,
        "{agreement} {fairness}"
    );
    // Partly nested: the flip of bit d keyed by (seed, d, bit d − 1) only. Prefixes that end
    // alike always agree.
    let previous_bit_only = |x: u32, seed: u32| {
        let mut out = x ^ (seed_of(seed) & 0x8000_0000);
        for d in 1..32u32 {
            let previous = (x >> (32 - d)) & 1;
            let key = seed_of(seed ^ seed_of(d * 2 + previous));
            out ^= key & (1u32 << (31 - d));
        }
        out
    };
    let (agreement, fairness) = worst_base2_z(previous_bit_only);
    assert!(
        agreement > Z_STAR && fairness < Z_STAR,
        "{agreement} {fairness}"
    );
}

/// The bases and depths of the base-b tests: every depth whose digit the 32-bit fraction
/// resolves comfortably.
const BASES: [(u32, u32); 4] = [(3, 12), (5, 8), (7, 6), (13, 4)];

#[test]
fn owen_scrambles_in_bases_3_5_7_and_13_permute_different_prefixes_independently() {
    for (base, depths) in BASES {
        let z = worst_base_z(base, depths, |i, s| radical_inverse_owen(base, i, s));
        assert!(z < Z_STAR, "base {base}: |z| = {z}");
    }
}

#[test]
fn digit_permutations_keyed_by_position_fail_the_nesting_statistic() {
    // radical_inverse_permuted permutes digit j by a function of (seed, j) only: it passes the
    // elementary-interval and uniformity tests but agrees on every pair.
    for (base, depths) in BASES {
        let z = worst_base_z(base, depths, |i, s| radical_inverse_permuted(base, i, s));
        assert!(z > Z_STAR, "base {base}: |z| = {z}");
    }
}

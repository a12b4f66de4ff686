//! The selected index of weighted reservoir sampling has pmf `wᵢ / Σw`: Pearson's χ² over
//! 10⁶ runs (fixed seeds) for one stream, for two merged reservoirs, and for two trees of
//! merges in different orders (merge order must not matter in distribution), with `f32` and
//! with fixed-point `u`s.
//!
//! Significance: family-wise α = 10⁻³ over the [`CASES`] χ² tests, Šidák-corrected per
//! test. A merge weighted by the other's selected weight instead of its weight sum (a
//! plausible slip) is shown to fail the same test.

use vzorek::chi2::{pearson_test, sidak_alpha};
use vzorek::estimate::Reservoir;
use vzorek::rng::Pcg32;

/// Runs per case.
const RUNS: usize = 1_000_000;
/// χ² cases passing in this file (the failing-variant check is not counted).
const CASES: usize = 6;

/// Sixteen weights over five orders of magnitude, two of them 0 (never selectable).
const WEIGHTS: [f32; 16] = [
    1.0, 0.0, 3.5, 100.0, 0.02, 7.0, 7.0, 0.0, 12.0, 0.5, 40.0, 2.0, 0.001, 9.0, 25.0, 1.25,
];

/// How a run's `u`s reach the reservoir.
#[derive(Clone, Copy)]
enum Bits {
    F32,
    Fixed,
}

fn update(r: &mut Reservoir<u8>, i: usize, rng: &mut Pcg32, bits: Bits) {
    match bits {
        Bits::F32 => r.update(i as u8, WEIGHTS[i], rng.next_f32()),
        Bits::Fixed => r.update_bits(i as u8, WEIGHTS[i], rng.next_u32()),
    };
}

fn merge(into: &mut Reservoir<u8>, other: &Reservoir<u8>, rng: &mut Pcg32, bits: Bits) {
    match bits {
        Bits::F32 => into.merge_same_target(other, rng.next_f32()),
        Bits::Fixed => into.merge_bits(other, other.weight_sum(), rng.next_u32()),
    }
}

/// A reservoir over `range` of the weights.
fn stream(range: core::ops::Range<usize>, rng: &mut Pcg32, bits: Bits) -> Reservoir<u8> {
    let mut r = Reservoir::new();
    range.for_each(|i| update(&mut r, i, rng, bits));
    r
}

/// Histogram of the selected index over [`RUNS`] runs of `run`; every run must select
/// something (some weight is positive) and never a zero-weight index.
fn histogram(seed: u64, mut run: impl FnMut(&mut Pcg32) -> Reservoir<u8>) -> [f64; 16] {
    let mut rng = Pcg32::new(seed, 18);
    let mut counts = [0.0f64; 16];
    for _ in 0..RUNS {
        let r = run(&mut rng);
        assert_eq!(r.count(), 16, "every candidate counts in M");
        let i = *r.selected().expect("a positive weight was streamed") as usize;
        assert!(WEIGHTS[i] > 0.0, "zero-weight index {i} was selected");
        counts[i] += 1.0;
    }
    counts
}

/// Pearson's p-value of the histogram against `RUNS · wᵢ / Σw`.
fn p_value(counts: &[f64; 16]) -> f64 {
    let total: f64 = WEIGHTS.iter().map(|&w| f64::from(w)).sum();
    let expected: Vec<f64> = WEIGHTS
        .iter()
        .map(|&w| RUNS as f64 * f64::from(w) / total)
        .collect();
    let mut scratch = [0usize; 16];
    pearson_test(counts, &expected, 5.0, &mut scratch)
        .expect("enough cells")
        .p_value
}

fn alpha() -> f64 {
    sidak_alpha(1e-3, CASES)
}

#[test]
fn one_stream_selects_each_index_with_probability_weight_over_sum() {
    for (seed, bits) in [(1, Bits::F32), (2, Bits::Fixed)] {
        let p = p_value(&histogram(seed, |rng| stream(0..16, rng, bits)));
        assert!(p > alpha(), "stream: p = {p:e}");
    }
}

#[test]
fn two_merged_reservoirs_select_like_one_stream() {
    for (seed, bits) in [(3, Bits::F32), (4, Bits::Fixed)] {
        let p = p_value(&histogram(seed, |rng| {
            let mut a = stream(0..7, rng, bits);
            let b = stream(7..16, rng, bits);
            merge(&mut a, &b, rng, bits);
            a
        }));
        assert!(p > alpha(), "two merged: p = {p:e}");
    }
}

#[test]
fn trees_of_merges_in_different_orders_select_like_one_stream() {
    let leaves =
        |rng: &mut Pcg32| [0..4, 4..8, 8..12, 12..16].map(|range| stream(range, rng, Bits::F32));
    // Balanced: (a ⊕ b) ⊕ (c ⊕ d).
    let p = p_value(&histogram(5, |rng| {
        let [mut a, b, mut c, d] = leaves(rng);
        merge(&mut a, &b, rng, Bits::F32);
        merge(&mut c, &d, rng, Bits::F32);
        merge(&mut a, &c, rng, Bits::F32);
        a
    }));
    assert!(p > alpha(), "balanced tree: p = {p:e}");
    // A chain in another order: d ⊕ (b ⊕ (c ⊕ a)), and an empty reservoir merged in.
    let p = p_value(&histogram(6, |rng| {
        let [a, mut b, mut c, mut d] = leaves(rng);
        merge(&mut c, &a, rng, Bits::F32);
        merge(&mut b, &c, rng, Bits::F32);
        merge(&mut d, &b, rng, Bits::F32);
        merge(&mut d, &Reservoir::new(), rng, Bits::F32);
        d
    }));
    assert!(p > alpha(), "chain: p = {p:e}");
}

/// The harness detects a wrong merge: weighting the other reservoir by the weight of its
/// selected candidate (instead of its weight sum) biases toward the first reservoir.
#[test]
fn a_merge_weighted_by_the_selected_weight_alone_fails_the_chi2() {
    let p = p_value(&histogram(7, |rng| {
        let mut a = stream(0..7, rng, Bits::F32);
        let b = stream(7..16, rng, Bits::F32);
        a.merge(&b, b.selected_weight(), rng.next_f32());
        a
    }));
    assert!(p < 1e-12, "the wrong merge passed: p = {p:e}");
}

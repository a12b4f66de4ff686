//! Properties of `Reservoir` and the resampling MIS weights for any input: weights 0,
//! subnormal, huge, NaN, ±inf; `u` at 0, 1 − ε, 1, NaN and any bit pattern.

mod support;

use proptest::prelude::*;
use support::{SPECIAL_F32, SPECIAL_U32, any_f32, any_u32, config};
use vzorek::estimate::{
    Reservoir, balance_mis_weight, pairwise_mis_weight_canonical, pairwise_mis_weight_neighbour,
    resampling_weight, support_mis_weight,
};
use vzorek::fixed::to_f32;

/// The weight the reservoir uses: positive and finite, else 0.
fn usable(w: f32) -> bool {
    w > 0.0 && w.is_finite()
}

/// The documented invariants of a reservoir after streaming `weights` (index = candidate);
/// after a merge the kept weight is the merge weight, so only streams check it.
fn check_invariants(r: &Reservoir<usize>, weights: &[f32]) {
    check_merged_invariants(r, weights);
    if let Some(&i) = r.selected() {
        assert_eq!(r.selected_weight(), weights[i]);
    }
}

fn check_merged_invariants(r: &Reservoir<usize>, weights: &[f32]) {
    assert_eq!(r.count() as usize, weights.len());
    let sum = r.weight_sum();
    assert!(sum.is_finite() && sum >= 0.0, "weight_sum {sum}");
    match r.selected() {
        Some(&i) => {
            assert!(
                usable(weights[i]),
                "kept index {i} of weight {}",
                weights[i]
            );
        }
        None => assert!(
            !weights.iter().any(|&w| usable(w)),
            "nothing kept although a weight is usable: {weights:?}"
        ),
    }
    let p = r.selection_probability();
    assert!((0.0..=1.0).contains(&p), "selection probability {p}");
    for &t in &SPECIAL_F32 {
        let w = r.contribution_weight(t);
        let g = r.contribution_weight_premultiplied(t);
        assert!(
            w.is_finite() && w >= 0.0 && g.is_finite() && g >= 0.0,
            "W({t}) = {w}, {g}"
        );
    }
}

#[test]
fn every_special_weight_and_u_pair_keeps_the_reservoir_total() {
    for &first in &SPECIAL_F32 {
        for &w in &SPECIAL_F32 {
            for &u in &SPECIAL_F32 {
                let mut r = Reservoir::new();
                let weights = [first, w, 1.0, w];
                for (i, &wi) in weights.iter().enumerate() {
                    r.update(i, wi, u);
                }
                check_invariants(&r, &weights);
            }
        }
    }
}

#[test]
fn the_first_usable_weight_is_taken_for_every_u() {
    for &u in &SPECIAL_F32 {
        for &w in &SPECIAL_F32 {
            let mut r = Reservoir::new();
            r.update(0usize, f32::NAN, u);
            assert_eq!(r.update(1, w, u), usable(w), "w = {w}, u = {u}");
        }
        for &x in &SPECIAL_U32 {
            let mut r = Reservoir::new();
            assert!(
                r.update_bits(0usize, f32::from_bits(1), x),
                "subnormal, x = {x:#x}"
            );
        }
    }
}

#[test]
fn a_nan_weight_never_changes_the_sum_or_the_selection() {
    let mut r = Reservoir::new();
    r.update(7u32, 2.0, 0.5);
    let before = r;
    for &u in &SPECIAL_F32 {
        assert!(!r.update(8, f32::NAN, u));
        assert!(!r.update(9, f32::INFINITY, u));
        assert!(!r.update(10, -1.0, u));
    }
    assert_eq!((r.selected(), r.weight_sum()), (before.selected(), 2.0));
    assert_eq!(r.count(), 1 + 3 * SPECIAL_F32.len() as u32);
}

#[test]
fn an_overflowing_weight_sum_reports_f32_max_and_takes_nothing_more() {
    let mut r = Reservoir::new();
    r.update(0usize, f32::MAX, 0.5);
    for i in 1..10usize {
        assert!(
            !r.update(i, f32::MAX, 0.0),
            "candidate {i} taken after the overflow"
        );
    }
    assert_eq!(
        (r.weight_sum(), r.selected(), r.count()),
        (f32::MAX, Some(&0), 10)
    );
    assert_eq!(r.contribution_weight(1.0), 0.0);
    assert_eq!(r.selection_probability(), 0.0);
    let mut other = Reservoir::new();
    other.update(99usize, 1.0, 0.5);
    other.merge_same_target(&r, 0.0);
    assert_eq!((other.selected(), other.weight_sum()), (Some(&0), f32::MAX));
    // Found by the fuzzer: capping an overflowed reservoir to 0 computed ∞ · 0 = NaN.
    r.cap_count(0);
    assert_eq!((r.count(), r.selected(), r.weight_sum()), (0, None, 0.0));
}

#[test]
fn capping_the_count_keeps_the_contribution_weight() {
    let mut r = Reservoir::new();
    for i in 0..1000u32 {
        r.update(i, 1.0 + (i % 7) as f32, to_f32(i.wrapping_mul(0x9E37_79B9)));
    }
    let w = r.contribution_weight(3.0);
    r.cap_count(20);
    assert_eq!(r.count(), 20);
    assert!((r.contribution_weight(3.0) - w).abs() <= 1e-6 * w);
    r.cap_count(50); // a larger cap changes nothing
    assert_eq!(r.count(), 20);
    r.cap_count(0);
    assert_eq!((r.count(), r.selected(), r.weight_sum()), (0, None, 0.0));
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn any_stream_of_any_weights_and_us_keeps_the_invariants(
        stream in prop::collection::vec((any_f32(), any_f32()), 0..24)
    ) {
        let mut r = Reservoir::new();
        let weights: Vec<f32> = stream.iter().map(|&(w, _)| w).collect();
        for (i, &(w, u)) in stream.iter().enumerate() {
            let taken = r.update(i, w, u);
            prop_assert!(!taken || usable(w));
        }
        check_invariants(&r, &weights);
    }

    #[test]
    fn f32_and_fixed_point_updates_decide_the_same_for_the_same_sample(
        stream in prop::collection::vec((any_f32(), any_u32()), 1..24)
    ) {
        let (mut a, mut b) = (Reservoir::new(), Reservoir::new());
        for (i, &(w, x)) in stream.iter().enumerate() {
            prop_assert_eq!(a.update(i, w, to_f32(x)), b.update_bits(i, w, x & !0xFF));
        }
        prop_assert_eq!(a, b);
    }

    #[test]
    fn merging_any_two_reservoirs_adds_counts_and_keeps_the_invariants(
        left in prop::collection::vec(any_f32(), 0..12),
        right in prop::collection::vec(any_f32(), 0..12),
        merge_weight in any_f32(), u in any_f32(), x in any_u32()
    ) {
        let build = |weights: &[f32], offset: usize| {
            let mut r = Reservoir::new();
            for (i, &w) in weights.iter().enumerate() {
                r.update(offset + i, w, 0.5);
            }
            r
        };
        let (a, b) = (build(&left, 0), build(&right, left.len()));
        let (mut m, mut mb, mut s) = (a, a, a);
        m.merge(&b, merge_weight, u);
        mb.merge_bits(&b, merge_weight, x);
        s.merge_same_target(&b, u);
        let all: Vec<f32> = left.iter().chain(&right).copied().collect();
        check_invariants(&s, &all);
        for r in [m, mb] {
            prop_assert_eq!(r.count(), a.count() + b.count());
            prop_assert!(r.weight_sum().is_finite() && r.weight_sum() >= a.weight_sum());
            prop_assert!(r.selected().is_some() == (a.selected().is_some()
                || (b.selected().is_some() && usable(merge_weight))));
        }
    }

    #[test]
    fn balance_and_support_weights_of_all_techniques_sum_to_one(
        densities in prop::collection::vec(any_f32(), 1..8),
        confidences in prop::collection::vec(any_f32(), 0..8)
    ) {
        let k = densities.len();
        let balance: f64 = (0..k).map(|i| f64::from(balance_mis_weight(i, &densities, &confidences))).sum();
        let support: f64 = (0..k).map(|i| f64::from(support_mis_weight(i, &densities, &confidences))).sum();
        for i in 0..=k {
            let (b, s) = (balance_mis_weight(i, &densities, &confidences), support_mis_weight(i, &densities, &confidences));
            prop_assert!((0.0..=1.0).contains(&b) && (0.0..=1.0).contains(&s));
        }
        let confidence = |i: usize| confidences.get(i).map_or(1.0, |&c| if c > 0.0 { c } else { 0.0 });
        let any_weighted = (0..k).any(|i| densities[i] > 0.0 && confidence(i) > 0.0);
        if any_weighted {
            prop_assert!((balance - 1.0).abs() < 1e-5, "balance sums to {}", balance);
            prop_assert!((support - 1.0).abs() < 1e-5, "support sums to {}", support);
        } else {
            prop_assert_eq!((balance, support), (0.0, 0.0));
        }
    }

    #[test]
    fn pairwise_weights_of_canonical_and_neighbours_sum_to_one(
        canonical in any_f32(), neighbours in prop::collection::vec(any_f32(), 0..8)
    ) {
        let k = neighbours.len();
        let c = f64::from(pairwise_mis_weight_canonical(canonical, &neighbours));
        let n: f64 = neighbours.iter()
            .map(|&t| f64::from(pairwise_mis_weight_neighbour(k, t, canonical)))
            .sum();
        prop_assert!((0.0..=1.0).contains(&c));
        prop_assert!((c + n - 1.0).abs() < 1e-5, "{} + {}", c, n);
    }

    #[test]
    fn resampling_weights_are_finite_and_not_negative(
        target in any_f32(), pdf in any_f32(), m in any_f32()
    ) {
        let w = resampling_weight(target, pdf, m);
        prop_assert!(w.is_finite() && w >= 0.0);
    }
}

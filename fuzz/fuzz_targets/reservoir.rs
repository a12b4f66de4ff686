//! `Reservoir` under fuzzer-made streams of updates (f32 and fixed-point `u`s), merges and
//! M-caps with any weights (NaN, ±inf, negative, subnormal, huge) and any `u`, checked
//! against a shadow model of the documented contract; and the resampling MIS weights, which
//! must stay in [0, 1] and sum to 1 over all techniques.
#![no_main]

use arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use vzorek::estimate::{
    Reservoir, balance_mis_weight, pairwise_mis_weight_canonical, pairwise_mis_weight_neighbour,
    resampling_weight, support_mis_weight,
};
use vzorek::fixed::to_f32;
use vzorek_fuzz::{any_f32, any_u32, any_weight};

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let _ = streams(&mut u);
    let _ = mis_weights(&mut u);
});

fn usable(w: f32) -> bool {
    w > 0.0 && w.is_finite()
}

/// What the contract says the reservoir must hold: its M and whether anything is kept.
struct Shadow {
    count: u32,
    holds: bool,
}

fn streams(u: &mut Unstructured) -> Result<()> {
    let mut r: Reservoir<u32> = Reservoir::new();
    // A twin fed the same decisions through the f32 path, for the bits agreement.
    let mut twin: Reservoir<u32> = Reservoir::new();
    let mut shadow = Shadow {
        count: 0,
        holds: false,
    };
    let mut weights: Vec<f32> = Vec::new();
    for _ in 0..u.int_in_range(0..=48)? {
        match u.int_in_range(0u8..=3)? {
            0 | 1 => {
                let (w, x) = (any_weight(u)?, any_u32(u)?);
                let id = weights.len() as u32;
                weights.push(w);
                let taken = r.update_bits(id, w, x & !0xFF);
                assert_eq!(
                    taken,
                    twin.update(id, w, to_f32(x)),
                    "bits and f32 disagree"
                );
                assert!(!taken || usable(w), "took weight {w}");
                assert!(!(shadow.count == 0 || !shadow.holds) || taken == usable(w));
                shadow.count = shadow.count.saturating_add(1);
                shadow.holds |= usable(w);
            }
            2 => {
                let mut other = Reservoir::new();
                for _ in 0..u.int_in_range(0..=6)? {
                    let id = weights.len() as u32;
                    let w = any_weight(u)?;
                    weights.push(w);
                    other.update(id, w, any_f32(u)?);
                }
                let (weight, x) = (any_weight(u)?, any_u32(u)?);
                r.merge_bits(&other, weight, x & !0xFF);
                twin.merge(&other, weight, to_f32(x));
                shadow.count = shadow.count.saturating_add(other.count());
                shadow.holds |= other.selected().is_some() && usable(weight);
            }
            _ => {
                let cap = any_u32(u)? % 64;
                let w = r.contribution_weight(1.0);
                r.cap_count(cap);
                twin.cap_count(cap);
                if shadow.count > cap {
                    shadow.count = cap;
                    shadow.holds &= r.selected().is_some();
                    if r.selected().is_some() && cap > 0 {
                        let after = r.contribution_weight(1.0);
                        // Relative 10⁻⁵, and the scaled sum's rounding where it is subnormal.
                        let tolerance = 1e-5 * w + f32::MIN_POSITIVE;
                        assert!((after - w).abs() <= tolerance, "cap moved W: {w} -> {after}");
                    }
                }
            }
        }
        assert_eq!(r, twin, "bits and f32 reservoirs diverged");
        assert_eq!(r.count(), shadow.count);
        assert_eq!(r.selected().is_some(), shadow.holds);
        let sum = r.weight_sum();
        assert!(sum.is_finite() && sum >= 0.0, "weight_sum {sum}");
        if let Some(&id) = r.selected() {
            assert!(
                usable(weights[id as usize]),
                "kept candidate {id} of weight {}",
                weights[id as usize]
            );
        }
        let p = r.selection_probability();
        assert!((0.0..=1.0).contains(&p), "selection probability {p}");
        let t = any_f32(u)?;
        for w in [
            r.contribution_weight(t),
            r.contribution_weight_premultiplied(t),
        ] {
            assert!(w.is_finite() && w >= 0.0, "W({t}) = {w}");
        }
    }
    Ok(())
}

fn mis_weights(u: &mut Unstructured) -> Result<()> {
    let k = u.int_in_range(1..=8)?;
    let densities = (0..k).map(|_| any_f32(u)).collect::<Result<Vec<_>>>()?;
    let confidences = (0..u.int_in_range(0..=8)?)
        .map(|_| any_f32(u))
        .collect::<Result<Vec<_>>>()?;
    let (mut balance, mut support) = (0.0f64, 0.0f64);
    for i in 0..=k {
        let b = balance_mis_weight(i, &densities, &confidences);
        let s = support_mis_weight(i, &densities, &confidences);
        assert!(
            (0.0..=1.0).contains(&b) && (0.0..=1.0).contains(&s),
            "{b}, {s}"
        );
        balance += f64::from(b);
        support += f64::from(s);
    }
    let confidence = |i: usize| {
        confidences
            .get(i)
            .map_or(1.0, |&c| if c > 0.0 { c } else { 0.0 })
    };
    if (0..k).any(|i| densities[i] > 0.0 && confidence(i) > 0.0) {
        assert!(
            (balance - 1.0).abs() < 1e-5 && (support - 1.0).abs() < 1e-5,
            "{balance}, {support}"
        );
    }
    let canonical = any_f32(u)?;
    let c = f64::from(pairwise_mis_weight_canonical(canonical, &densities));
    let n: f64 = densities
        .iter()
        .map(|&t| f64::from(pairwise_mis_weight_neighbour(k, t, canonical)))
        .sum();
    assert!((c + n - 1.0).abs() < 1e-5, "pairwise sums to {}", c + n);
    let w = resampling_weight(any_f32(u)?, any_f32(u)?, any_f32(u)?);
    assert!(w.is_finite() && w >= 0.0, "resampling weight {w}");
    Ok(())
}

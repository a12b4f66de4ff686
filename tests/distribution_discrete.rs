//! Discrete1D: χ² against its pmf, zero bins never sampled, exact fixed-point pmfs, `reused`
//! uniform in [0, 1), inversion, storage kinds, bad input.

mod distribution_support;

use distribution_support::{chi2_p_value, heavy_tailed_weights};
use vzorek::Error;
use vzorek::distribution::{Discrete1D, Discrete1DOwned, Discrete1DView, storage_words};
use vzorek::rng::Pcg32;

/// Significance level of every χ² test in this file.
const ALPHA: f64 = 0.01;

/// Histogram of `samples` draws of `sample_bits` with PCG32 seed `seed`.
fn histogram(d: &Discrete1D<Vec<u32>>, samples: usize, seed: u64) -> Vec<f64> {
    let mut rng = Pcg32::new(seed, 3);
    let mut counts = vec![0.0; d.len()];
    for _ in 0..samples {
        counts[d.sample_bits(rng.next_u32()).index] += 1.0;
    }
    counts
}

/// χ² of `samples` draws against `expected_pmf`; also checks zero-pmf bins stay empty.
fn chi2_against(d: &Discrete1D<Vec<u32>>, expected_pmf: &[f64], samples: usize) -> f64 {
    let observed = histogram(d, samples, 2024);
    for (i, (&o, &p)) in observed.iter().zip(expected_pmf).enumerate() {
        assert!(p > 0.0 || o == 0.0, "bin {i} has pmf 0 but {o} samples");
    }
    let expected: Vec<f64> = expected_pmf.iter().map(|p| p * samples as f64).collect();
    chi2_p_value(&observed, &expected)
}

fn pmf_of(d: &Discrete1D<Vec<u32>>) -> Vec<f64> {
    (0..d.len())
        .map(|i| d.pmf_bits(i) as f64 / 2f64.powi(32))
        .collect()
}

/// χ², α = 0.01, heavy-tailed (Pareto 1/2, every 7th weight zero), seed 2024; sample counts
/// 2¹⁷, 2²⁰ and 2²² for n = 7, 1024 and 65 536.
#[test]
fn chi2_accepts_the_sampled_pmf_for_heavy_tailed_weights() {
    for (n, samples) in [(7usize, 1 << 17), (1024, 1 << 20), (65_536, 1 << 22)] {
        let weights = heavy_tailed_weights(n, n as u64);
        let d = Discrete1D::from_weights(&weights).unwrap();
        let sum: f64 = weights.iter().map(|&w| w as f64).sum();
        // Rounding to code points, and the one code point every positive bin is granted,
        // move at most one code point per bin: Σ |pmf − w/Σw| ≤ (n + 1) · 2⁻³².
        let distance: f64 = (0..n)
            .map(|i| (d.pmf_bits(i) as f64 / 2f64.powi(32) - weights[i] as f64 / sum).abs())
            .sum();
        assert!(
            distance <= (n + 1) as f64 * 2f64.powi(-32),
            "n {n}: {distance}"
        );
        let p = chi2_against(&d, &pmf_of(&d), samples);
        assert!(p > ALPHA, "n = {n}: p = {p}");
    }
}

/// The χ² test has power: a pmf shifted by one bin (a deliberately broken fixture) is
/// rejected at α = 0.01 with the same samples.
#[test]
fn chi2_rejects_a_pmf_shifted_by_one_bin() {
    let weights = heavy_tailed_weights(1024, 1024);
    let d = Discrete1D::from_weights(&weights).unwrap();
    let mut broken = pmf_of(&d);
    broken.rotate_right(1);
    let total: f64 = broken.iter().sum();
    let broken: Vec<f64> = broken.iter().map(|p| p / total).collect();
    let observed = histogram(&d, 1 << 20, 2024);
    let expected: Vec<f64> = broken.iter().map(|p| p * (1 << 20) as f64).collect();
    // Cells with zero expectation but samples are a failure by themselves; pool them away.
    let expected: Vec<f64> = expected.iter().map(|&e| e.max(1e-9)).collect();
    assert!(chi2_p_value(&observed, &expected) < ALPHA);
}

/// Edges of every bin and a sweep of every 4096th code point (2²⁰ points).
fn assert_only_positive_bins_sampled(weights: &[f32]) {
    let d = Discrete1D::from_weights(weights).unwrap();
    let mut probes: Vec<u32> = (0..1u64 << 20).map(|k| (k << 12) as u32 | 0x7FF).collect();
    for i in 0..weights.len() {
        let end = d.cdf_bits(i);
        for delta in [-2i64, -1, 0, 1] {
            probes.push((end as i64 + delta).clamp(0, u32::MAX as i64) as u32);
        }
    }
    probes.extend([0, 1, u32::MAX, u32::MAX - 1, 0x8000_0000]);
    for u in probes {
        let s = d.sample_bits(u);
        assert!(
            weights[s.index] > 0.0,
            "{weights:?}: u = {u:#x} -> {}",
            s.index
        );
        assert!(s.pmf > 0.0);
    }
    for u in [
        0.0,
        -0.0,
        1.0,
        vzorek::ONE_MINUS_EPSILON,
        f32::NAN,
        f32::INFINITY,
        -1.0,
        1e-45,
    ] {
        assert!(weights[d.sample(u).index] > 0.0, "u = {u}");
    }
}

#[test]
fn zero_weight_bins_are_never_sampled() {
    assert_only_positive_bins_sampled(&[0.0, 1.0]);
    assert_only_positive_bins_sampled(&[1.0, 0.0]);
    assert_only_positive_bins_sampled(&[0.0, 0.0, 3.0, 0.0, 0.0]);
    assert_only_positive_bins_sampled(&[1.0, 0.0, 0.0, 1.0, 0.0, 1.0, -0.0]);
    assert_only_positive_bins_sampled(&[1e-30, 0.0, 1e30, 0.0, 1e-30]);
    assert_only_positive_bins_sampled(&[f32::MAX, 0.0, f32::MAX]);
    assert_only_positive_bins_sampled(&[0.5; 13]);
    assert_only_positive_bins_sampled(&heavy_tailed_weights(64, 9));
}

#[test]
fn every_positive_weight_owns_a_code_point_even_against_huge_neighbours() {
    let weights = [f32::MAX, f32::MIN_POSITIVE, 1e-45, f32::MAX, 1e-45];
    let d = Discrete1D::from_weights(&weights).unwrap();
    for i in 0..weights.len() {
        assert!(d.pmf_bits(i) >= 1, "bin {i}");
        let start = if i == 0 { 0 } else { d.cdf_bits(i - 1) as u32 };
        assert_eq!(d.sample_bits(start).index, i);
    }
}

#[test]
fn pmfs_sum_to_exactly_one_in_fixed_point() {
    let tables: Vec<Vec<f32>> = vec![
        vec![1.0],
        vec![f32::MAX, f32::MAX],
        vec![1.0, 0.0, 2.0, 0.0],
        vec![1e-30, 1.0, 1e30],
        heavy_tailed_weights(65_536, 3),
    ];
    for weights in tables {
        let d = Discrete1D::from_weights(&weights).unwrap();
        let total: u64 = (0..d.len()).map(|i| d.pmf_bits(i)).sum();
        assert_eq!(total, 1 << 32, "{} bins", weights.len());
        assert_eq!(d.cdf(d.len() - 1), 1.0);
        let f32_total: f64 = (0..d.len()).map(|i| d.pmf(i) as f64).sum();
        assert!((f32_total - 1.0).abs() < 1e-6);
    }
}

/// `reused` over all samples of a 7-bin table, binned into 64 cells: χ² against uniform at
/// α = 0.01, 2¹⁸ samples, seed 77; and never outside [0, 1).
#[test]
fn reused_is_uniform_in_the_unit_interval() {
    let d = Discrete1D::from_weights(&heavy_tailed_weights(7, 7)).unwrap();
    let mut rng = Pcg32::new(77, 1);
    let samples = 1 << 18;
    let mut observed = vec![0.0; 64];
    for _ in 0..samples {
        let r = d.sample_bits(rng.next_u32()).reused;
        assert!((0.0..1.0).contains(&r));
        observed[(r * 64.0) as usize] += 1.0;
    }
    let expected = vec![samples as f64 / 64.0; 64];
    let p = chi2_p_value(&observed, &expected);
    assert!(p > 0.01, "p = {p}");
    // A reused fraction that is off (squared) is rejected by the same test.
    let mut skewed = vec![0.0; 64];
    let mut rng = Pcg32::new(77, 1);
    for _ in 0..samples {
        let r = d.sample_bits(rng.next_u32()).reused;
        skewed[(r * r * 64.0) as usize] += 1.0;
    }
    assert!(chi2_p_value(&skewed, &expected) < 0.01);
}

#[test]
fn reused_stays_below_one_at_every_bin_end() {
    let weights = [1.0, 3.0, 1e-20, 0.0, 7.0, 1e-40];
    let d = Discrete1D::from_weights(&weights).unwrap();
    for i in 0..weights.len() {
        let end = d.cdf_bits(i);
        if d.pmf_bits(i) == 0 {
            continue;
        }
        let s = d.sample_bits((end - 1) as u32);
        assert_eq!(s.index, i);
        assert!(s.reused < 1.0 && s.reused >= 0.0, "bin {i}: {}", s.reused);
    }
}

#[test]
fn invert_maps_back_to_the_bin_and_the_fraction() {
    let weights = heavy_tailed_weights(1000, 12);
    let d = Discrete1D::from_weights(&weights).unwrap();
    let mut rng = Pcg32::new(5, 5);
    for _ in 0..100_000 {
        let u = rng.next_u32();
        let (index, reused) = d.sample_index_and_reused_bits(u);
        let back = d.invert_bits(index, reused);
        assert!(
            back.abs_diff(u) <= 1,
            "{u} -> ({index}, {reused}) -> {back}"
        );
        let s = d.sample_bits(back);
        assert_eq!(s.index, index);
    }
    // The f32 interface, on bins wide enough to hold many floats.
    let d = Discrete1D::from_weights(&[1.0, 2.0, 3.0, 4.0]).unwrap();
    for index in 0..4 {
        for within in [0.0, 0.1, 0.5, 0.9, vzorek::ONE_MINUS_EPSILON] {
            let u = d.invert(index, within);
            let s = d.sample(u);
            assert_eq!(s.index, index);
            assert!(
                (s.reused - within).abs() < 1e-5,
                "{index} {within} {}",
                s.reused
            );
        }
    }
}

/// `invert(i, 0)` is the first `f32` of bin `i`: the nearest `f32` to the bin's start when
/// that float lies in the bin, else the next one up. For weights [0.7, 0.3] and [1, 3] the
/// start is itself a float and must be returned as is; random weights give starts that are
/// not, and about half of them round *down* out of the bin (e.g. 0x12f9_9d25, where floats
/// are 32 code points apart), which needs the step up. Kills the mutants of `table.rs`'s
/// `fixed_to_f32_in` that skip, misdirect or always take that step.
#[test]
fn invert_at_a_bin_start_is_the_first_float_of_the_bin() {
    use vzorek::fixed::from_f32;
    let check = |weights: &[f32]| {
        let d = Discrete1D::from_weights(weights).unwrap();
        for index in 1..weights.len() {
            let (lo, hi) = (d.cdf_bits(index - 1), d.cdf_bits(index));
            if hi - lo < 1 << 9 {
                continue; // too narrow to be sure of holding a float
            }
            let u = d.invert(index, 0.0);
            let below = f32::from_bits(u.to_bits() - 1);
            assert!(
                u64::from(from_f32(u)) >= lo && u64::from(from_f32(below)) < lo,
                "bin {index} of {weights:?} starts at {lo:#x}: invert gave {u} (code {:#x})",
                from_f32(u)
            );
            assert_eq!(d.sample(u).index, index);
            // The bin's end: the nearest float to `end − ε` may round up into the next bin,
            // and must then step down.
            let u = d.invert(index, vzorek::ONE_MINUS_EPSILON);
            assert_eq!(
                d.sample(u).index,
                index,
                "end of bin {index} of {weights:?}"
            );
        }
    };
    check(&[0.7, 0.3]);
    check(&[1.0, 3.0]);
    let d = Discrete1D::from_weights(&[1.0, 3.0]).unwrap();
    assert_eq!(d.invert(1, 0.0), 0.25);
    let mut rng = Pcg32::new(13, 7);
    for _ in 0..200 {
        let weights: Vec<f32> = (0..16).map(|_| 0.01 + rng.next_f32()).collect();
        check(&weights);
    }
}

/// `invert` and `invert_bits` clamp an index past the end to the last bin, as documented
/// (kills `table.rs`'s `bin_range` clamping to `n` instead of `n − 1`).
#[test]
fn invert_clamps_an_index_past_the_end_to_the_last_bin() {
    let d = Discrete1D::from_weights(&[1.0, 2.0, 3.0, 4.0]).unwrap();
    for within in [0, 0x8000_0000, u32::MAX] {
        for index in [4, 5, usize::MAX] {
            assert_eq!(d.invert_bits(index, within), d.invert_bits(3, within));
            let w = vzorek::fixed::to_f32(within);
            assert_eq!(d.invert(index, w), d.invert(3, w));
        }
    }
    assert_eq!(d.sample(d.invert(usize::MAX, 0.5)).index, 3);
}

#[test]
fn cdf_len_and_weight_sum_describe_the_table() {
    let d = Discrete1D::from_weights(&[1.0, 0.0, 3.0]).unwrap();
    assert_eq!(d.len(), 3);
    assert!(!d.is_empty());
    assert_eq!(d.weight_sum(), 4.0);
    assert_eq!(d.cdf(0), 0.25);
    assert_eq!(d.cdf(1), 0.25);
    assert_eq!(d.cdf(2), 1.0);
    assert_eq!(d.cdf(99), 1.0);
    assert_eq!(d.pmf(1), 0.0);
    assert_eq!(d.pmf(99), 0.0);
}

#[test]
fn bad_weights_are_errors_naming_index_and_value() {
    match Discrete1D::from_weights(&[1.0, 2.0, 3.0, f32::NAN]) {
        Err(Error::NonFinite {
            what: "weights",
            index: 3,
            value,
        }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
    assert_eq!(
        Discrete1D::from_weights(&[1.0, f32::INFINITY]).unwrap_err(),
        Error::NonFinite {
            what: "weights",
            index: 1,
            value: f32::INFINITY
        }
    );
    assert_eq!(
        Discrete1D::from_weights(&[f32::NEG_INFINITY]).unwrap_err(),
        Error::NonFinite {
            what: "weights",
            index: 0,
            value: f32::NEG_INFINITY
        }
    );
    assert_eq!(
        Discrete1D::from_weights(&[1.0, -0.5]).unwrap_err(),
        Error::Negative {
            what: "weights",
            index: 1,
            value: -0.5
        }
    );
    assert_eq!(
        Discrete1D::from_weights(&[]).unwrap_err(),
        Error::Empty { what: "weights" }
    );
    assert_eq!(
        Discrete1D::from_weights(&[0.0, -0.0]).unwrap_err(),
        Error::ZeroTotal { what: "weights" }
    );
}

#[test]
fn too_small_storage_is_an_error_with_both_sizes() {
    let mut buffer = [0u32; 9];
    assert_eq!(
        Discrete1D::new_in(&[1.0; 4], &mut buffer[..]).unwrap_err(),
        Error::CapacityExceeded {
            what: "cdf storage",
            needed: storage_words(4),
            capacity: 9
        }
    );
    assert_eq!(
        Discrete1DOwned::<8>::new_owned(&[1.0; 4]).unwrap_err(),
        Error::CapacityExceeded {
            what: "cdf storage",
            needed: 10,
            capacity: 8
        }
    );
}

#[test]
fn sums_beyond_f32_max_work() {
    let d = Discrete1D::from_weights(&[f32::MAX, f32::MAX]).unwrap();
    assert_eq!(d.pmf(0), 0.5);
    assert_eq!(d.sample(0.75).index, 1);
    assert_eq!(d.weight_sum(), 2.0 * f32::MAX as f64);
}

#[test]
fn rebuild_reuses_the_storage_and_keeps_the_old_table_on_error() {
    let storage = Vec::with_capacity(storage_words(100));
    let pointer = storage.as_ptr();
    let mut d = Discrete1D::new_in(&[1.0; 100], storage).unwrap();
    d.rebuild(&heavy_tailed_weights(100, 1)).unwrap();
    d.rebuild(&[0.0, 2.0]).unwrap();
    assert_eq!((d.len(), d.sample(0.0).index), (2, 1));
    assert!(d.rebuild(&[1.0, f32::NAN]).is_err());
    assert_eq!((d.len(), d.sample(0.0).index), (2, 1));
    let storage = d.into_storage();
    assert_eq!(storage.as_ptr(), pointer);
}

#[test]
fn owned_borrowed_and_vec_storage_sample_alike() {
    let weights = heavy_tailed_weights(50, 8);
    const WORDS: usize = storage_words(50);
    let owned = Discrete1DOwned::<WORDS>::new_owned(&weights).unwrap();
    let mut buffer = [0u32; WORDS];
    let borrowed = Discrete1D::new_in(&weights, &mut buffer[..]).unwrap();
    let vec = Discrete1D::from_weights(&weights).unwrap();
    fn index_through_view(d: &Discrete1DView, u: u32) -> usize {
        d.sample_bits(u).index
    }
    let mut rng = Pcg32::new(1, 1);
    for _ in 0..10_000 {
        let u = rng.next_u32();
        let expected = vec.sample_bits(u);
        assert_eq!(owned.sample_bits(u), expected);
        assert_eq!(borrowed.sample_bits(u), expected);
        assert_eq!(index_through_view(owned.as_view(), u), expected.index);
    }
}

#[test]
fn sampling_accepts_every_input_without_panicking() {
    let d = Discrete1D::from_weights(&[0.0, 1.0, 0.0, 2.0, 0.0]).unwrap();
    for bits in (0..=u32::MAX).step_by(65_521) {
        let u = f32::from_bits(bits);
        let s = d.sample(u);
        assert!(s.index == 1 || s.index == 3);
        assert!((0.0..1.0).contains(&s.reused) && s.pmf > 0.0);
        let _ = (d.pmf(bits as usize), d.cdf(bits as usize));
        let back = d.invert(bits as usize, u);
        assert!((0.0..1.0).contains(&back));
    }
}

/// Golden values derived by hand (exact integer arithmetic, not by running the code):
/// weights [1, 2, 3, 4] start at ⌊2³² · [0, 0.1, 0.3, 0.6]⌋ = [0, 429 496 729,
/// 1 288 490 188, 2 576 980 377]; u = 0x9000_0000 lies in bin 2 (width 1 288 490 189), with
/// reused = ⌊(u − start) · 2³² / width⌋ = 0xE000_0002. Any platform must give these bits.
#[test]
fn golden_values_match_exact_integer_arithmetic() {
    let d = Discrete1D::from_weights(&[1.0, 2.0, 3.0, 4.0]).unwrap();
    assert_eq!(d.cdf_bits(0), 429_496_729);
    assert_eq!(d.cdf_bits(1), 1_288_490_188);
    assert_eq!(d.cdf_bits(2), 2_576_980_377);
    assert_eq!(
        d.sample_index_and_reused_bits(0x9000_0000),
        (2, 0xE000_0002)
    );
    let s = d.sample_bits(0x9000_0000);
    assert_eq!(s.pmf, (1_288_490_189.0f64 / 4_294_967_296.0) as f32);
    assert_eq!(s.reused, vzorek::fixed::to_f32(0xE000_0002));
    assert_eq!(d.invert_bits(2, 0xE000_0002), 0x9000_0000 - 1);
}

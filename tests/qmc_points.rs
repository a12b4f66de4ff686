//! Halton and Hammersley points: the right bases, and every coordinate below 1.

use vzorek::qmc::{
    PRIMES, halton, halton_f32, halton_fixed, halton_point_fixed, hammersley, hammersley_2d,
    hammersley_first_fixed, radical_inverse, van_der_corput, van_der_corput_f32,
};

#[test]
fn halton_dimension_k_uses_the_kth_prime() {
    for (k, &base) in PRIMES.iter().enumerate() {
        for index in [0u64, 1, 2, 99, 12_345, u64::MAX] {
            assert_eq!(halton_fixed(k, index), radical_inverse(base, index));
        }
    }
    assert_eq!(halton_fixed(1024, 77), halton_fixed(0, 77));
}

#[test]
fn halton_points_match_their_coordinates() {
    for index in [0u64, 1, 5, 1 << 20, u64::MAX] {
        let point = halton::<8>(index);
        let fixed = halton_point_fixed::<8>(index);
        for k in 0..8 {
            assert_eq!(point[k], halton_f32(k, index));
            assert_eq!(fixed[k], halton_fixed(k, index));
        }
    }
}

#[test]
fn every_halton_coordinate_is_below_one() {
    for (k, &base) in PRIMES.iter().enumerate() {
        let base = base as u64;
        // All digits b − 1: the coordinate closest to 1 for its digit count.
        for index in [base - 1, base * base - 1, u64::MAX, u32::MAX as u64] {
            let x = halton_f32(k, index);
            assert!((0.0..1.0).contains(&x), "dimension {k}, index {index}: {x}");
        }
    }
}

#[test]
fn hammersley_first_coordinate_stays_below_one_where_f32_division_rounds_up() {
    for count in [16_777_217u32, 100_000_001, u32::MAX] {
        let index = count - 1;
        // The naive coordinate is exactly 1.0 ...
        assert_eq!(index as f32 / count as f32, 1.0, "count {count}");
        // ... ours is not.
        let p = hammersley_2d(index, count);
        assert!(p.x < 1.0 && p.y < 1.0, "count {count}: {p}");
        assert!(
            hammersley::<4>(index, count)
                .iter()
                .all(|&c| (0.0..1.0).contains(&c))
        );
    }
}

#[test]
fn hammersley_points_are_i_over_n_and_the_radical_inverses() {
    let n = 1000u32;
    for i in 0..n {
        let p = hammersley_2d(i, n);
        assert_eq!(
            hammersley_first_fixed(i, n) as u64,
            ((i as u64) << 32) / n as u64
        );
        assert!((p.x as f64 - i as f64 / n as f64).abs() < 1e-7);
        assert_eq!(p.y, vzorek::fixed::to_f32(van_der_corput(i as u64)));
        let q = hammersley::<3>(i, n);
        assert_eq!([q[0], q[1]], p.to_array());
        assert_eq!(q[2], halton_f32(1, i as u64));
    }
}

#[test]
fn hammersley_reduces_the_index_modulo_the_count_and_accepts_zero_count() {
    assert_eq!(hammersley_2d(13, 10), hammersley_2d(3, 10));
    assert_eq!(hammersley::<3>(13, 10), hammersley::<3>(3, 10));
    let p = hammersley_2d(5, 0);
    assert_eq!(p.x, 0.0);
    assert!(p.y < 1.0);
}

#[test]
fn hammersley_set_of_two_pow_k_points_is_a_zero_net_in_base_two() {
    // (i/2^k, Φ₂(i)): every dyadic box of area 2^-k holds exactly one point.
    let k = 10;
    let n = 1u32 << k;
    for k1 in 0..=k {
        let mut counts = vec![0u32; n as usize];
        for i in 0..n {
            let p = hammersley_2d(i, n);
            let column = (p.x * (1 << k1) as f32) as u32;
            let row = (p.y * (1u32 << (k - k1)) as f32) as u32;
            counts[(column << (k - k1) | row) as usize] += 1;
        }
        assert!(counts.iter().all(|&c| c == 1), "split {k1}");
    }
}

#[test]
fn van_der_corput_f32_is_the_f32_view_of_the_bit_reversal() {
    for (index, expected) in [(0u64, 0.0f32), (1, 0.5), (2, 0.25), (3, 0.75), (6, 0.375)] {
        assert_eq!(van_der_corput_f32(index), expected, "index {index}");
    }
    // Every index, including those past 2³² (only the low 32 bits count) and u64::MAX, whose
    // reversal 1 − 2⁻³² must not round up to 1.
    let mut index = 0u64;
    for step in 0..2000u64 {
        let x = van_der_corput_f32(index);
        assert_eq!(
            x,
            vzorek::fixed::to_f32(van_der_corput(index)),
            "index {index}"
        );
        assert!((0.0..1.0).contains(&x), "index {index}: {x}");
        index = index
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(step | 1);
    }
    assert!(van_der_corput_f32(u64::MAX) < 1.0);
    assert_eq!(van_der_corput_f32(1 << 32), 0.0);
}

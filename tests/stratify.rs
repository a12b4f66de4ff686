//! Properties of the stratified and Latin hypercube sets and of the shuffles.

use glam::UVec2;
use proptest::prelude::*;
use vzorek::chi2::pearson_test;
use vzorek::fixed::{self, scale_to_range};
use vzorek::rng::Pcg32;
use vzorek::stratify::{
    CENTRE_JITTER, jittered, latin_hypercube, latin_hypercube_2d, shuffle, stratified_1d,
    stratified_2d,
};
use vzorek::{Error, ONE_MINUS_EPSILON};

/// True when each of the `dimensions` coordinate columns of the row-major `points` has
/// exactly one point in each of its `n` strata.
fn is_latin_hypercube(points: &[u32], dimensions: usize) -> bool {
    let n = points.len() / dimensions;
    (0..dimensions).all(|k| {
        let mut seen = vec![false; n];
        points[k..].iter().step_by(dimensions).all(|&x| {
            let row = scale_to_range(x, n as u32) as usize;
            !core::mem::replace(&mut seen[row], true)
        })
    })
}

#[test]
fn the_float_formula_of_pbrt_and_mitsuba_returns_exactly_one() {
    // PBRT-v4 StratifiedSampler::Get1D and Mitsuba 3's stratified sampler compute
    // (stratum + jitter) / n in f32, unclamped. With the largest jitter below one:
    for n in [2u32, 3, 4, 16, 100, 1 << 20] {
        let stratum = (n - 1) as f32;
        assert_eq!((stratum + ONE_MINUS_EPSILON) / n as f32, 1.0, "n = {n}");
        // Mitsuba multiplies by the reciprocal instead of dividing; same result.
        assert_eq!(
            (stratum + ONE_MINUS_EPSILON) * (1.0 / n as f32),
            1.0,
            "n = {n}"
        );
        // The fixed-point version stays below one and in the last stratum, for every
        // jitter code up to u32::MAX.
        for jitter in [fixed::from_f32(ONE_MINUS_EPSILON), u32::MAX] {
            let x = jittered(n - 1, n, jitter);
            assert!(fixed::to_f32(x) < 1.0);
            assert_eq!(scale_to_range(x, n), n - 1);
        }
    }
}

#[test]
fn stratified_1d_has_one_sample_in_each_stratum_with_and_without_jitter() {
    let mut rng = Pcg32::from_seed(11);
    for n in [1usize, 2, 7, 64, 1000] {
        for jitter in [false, true] {
            let mut xs = vec![0u32; n];
            stratified_1d(&mut xs, &mut rng, jitter);
            for (i, &x) in xs.iter().enumerate() {
                assert_eq!(scale_to_range(x, n as u32), i as u32);
                if !jitter {
                    assert_eq!(x, jittered(i as u32, n as u32, CENTRE_JITTER));
                }
            }
        }
    }
}

#[test]
fn stratified_2d_has_one_sample_in_each_grid_cell() {
    let mut rng = Pcg32::from_seed(12);
    for (nx, ny) in [(1u32, 1u32), (3, 2), (8, 8), (5, 13)] {
        let mut points = vec![UVec2::ZERO; (nx * ny) as usize];
        stratified_2d(&mut points, nx, ny, &mut rng, true).unwrap();
        for (cell, p) in points.iter().enumerate() {
            let expected = UVec2::new(cell as u32 % nx, cell as u32 / nx);
            let actual = UVec2::new(scale_to_range(p.x, nx), scale_to_range(p.y, ny));
            assert_eq!(actual, expected);
        }
    }
}

#[test]
fn stratified_2d_rejects_a_wrong_buffer_or_an_empty_grid() {
    let mut rng = Pcg32::from_seed(13);
    let mut points = [UVec2::ZERO; 6];
    assert!(matches!(
        stratified_2d(&mut points, 2, 2, &mut rng, true),
        Err(Error::SizeMismatch {
            expected: 4,
            actual: 6,
            ..
        })
    ));
    assert!(matches!(
        stratified_2d(&mut points, 0, 6, &mut rng, true),
        Err(Error::Empty { .. })
    ));
}

#[test]
fn latin_hypercube_has_exactly_one_sample_in_every_row_and_column() {
    let mut rng = Pcg32::from_seed(14);
    for dimensions in [1usize, 2, 3, 5, 8] {
        for n in [1usize, 2, 10, 97, 256] {
            let mut points = vec![0u32; n * dimensions];
            latin_hypercube(&mut points, dimensions, &mut rng, true).unwrap();
            assert!(
                is_latin_hypercube(&points, dimensions),
                "d = {dimensions}, n = {n}"
            );
        }
    }
    for n in [1usize, 9, 128] {
        let mut rooks = vec![UVec2::ZERO; n];
        latin_hypercube_2d(&mut rooks, &mut rng, true).unwrap();
        let flat: Vec<u32> = rooks.iter().flat_map(|p| [p.x, p.y]).collect();
        assert!(is_latin_hypercube(&flat, 2), "n = {n}");
    }
}

#[test]
fn the_latin_hypercube_checker_rejects_a_doubled_row() {
    // The checker must be able to fail: move one rook into another's row.
    let mut rng = Pcg32::from_seed(15);
    let mut points = vec![0u32; 2 * 16];
    latin_hypercube(&mut points, 2, &mut rng, true).unwrap();
    points[2] = points[0];
    assert!(!is_latin_hypercube(&points, 2));
}

#[test]
fn latin_hypercube_columns_are_not_all_in_the_same_order() {
    // Shuffled independently: the coordinates of a 64-point 3D set are not sorted together.
    let mut points = vec![0u32; 3 * 64];
    latin_hypercube(&mut points, 3, &mut Pcg32::from_seed(16), true).unwrap();
    let rows: Vec<[u32; 3]> = points
        .chunks(3)
        .map(|p| [0, 1, 2].map(|k| scale_to_range(p[k], 64)))
        .collect();
    assert!(rows.iter().filter(|r| r[0] == r[1] && r[1] == r[2]).count() < 8);
}

#[test]
fn latin_hypercube_rejects_lengths_that_are_not_a_multiple_of_the_dimension() {
    let mut rng = Pcg32::from_seed(17);
    let mut points = [0u32; 10];
    assert!(matches!(
        latin_hypercube(&mut points, 3, &mut rng, true),
        Err(Error::SizeMismatch { .. })
    ));
    assert!(matches!(
        latin_hypercube(&mut points, 0, &mut rng, true),
        Err(Error::Empty { .. })
    ));
    assert!(latin_hypercube_2d(&mut [], &mut rng, true).is_err());
}

#[test]
fn shuffle_puts_an_element_in_every_position_equally_often() {
    // χ² test of the position of element 0 after shuffling 8 items: 80 000 shuffles, fixed
    // seed, significance level 1e-4. A biased shuffle such as
    // Sattolo's variant (j drawn from 0..i instead of 0..=i), which never leaves an element
    // in place, fails it.
    let mut rng = Pcg32::from_seed(18);
    let mut observed = [0.0f64; 8];
    for _ in 0..80_000 {
        let mut items = [0u8, 1, 2, 3, 4, 5, 6, 7];
        shuffle(&mut items, &mut rng);
        observed[items.iter().position(|&x| x == 0).unwrap()] += 1.0;
    }
    let expected = [10_000.0f64; 8];
    let outcome = pearson_test(&observed, &expected, 5.0, &mut [0usize; 8]).unwrap();
    assert!(outcome.p_value > 1e-4, "{outcome:?}");
}

proptest! {
    #[test]
    fn jittered_lies_in_its_stratum_and_is_monotone_in_the_jitter(
        count in 1u32.., stratum in any::<u32>(), a in any::<u32>(), b in any::<u32>()
    ) {
        let stratum = stratum % count;
        let (lo, hi) = (a.min(b), a.max(b));
        let (x, y) = (jittered(stratum, count, lo), jittered(stratum, count, hi));
        prop_assert_eq!(scale_to_range(x, count), stratum);
        prop_assert_eq!(scale_to_range(y, count), stratum);
        prop_assert!(x <= y);
        prop_assert!(fixed::to_f32(y) < 1.0);
    }
}

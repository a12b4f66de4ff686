//! Discrepancy: exact values, agreement with brute force, and QMC against random points.

use glam::Vec2;
use vzorek::discrepancy::{
    l2_star_discrepancy, l2_star_discrepancy_2d, star_discrepancy_1d, star_discrepancy_1d_sorted,
    star_discrepancy_1d_with_scratch, star_discrepancy_2d,
};
use vzorek::qmc::{halton, hammersley_2d, van_der_corput_f32};
use vzorek::rng::{Pcg32, RandomBits};

/// Every critical box, counted point by point: `O(N³)`.
fn brute_force_2d(points: &[Vec2]) -> f64 {
    let n = points.len() as f64;
    let xs: Vec<f64> = points.iter().map(|p| p.x as f64).chain([1.0]).collect();
    let ys: Vec<f64> = points.iter().map(|p| p.y as f64).chain([1.0]).collect();
    let mut worst = 0.0f64;
    for &x in &xs {
        for &y in &ys {
            let open = points
                .iter()
                .filter(|p| (p.x as f64) < x && (p.y as f64) < y)
                .count();
            let closed = points
                .iter()
                .filter(|p| (p.x as f64) <= x && (p.y as f64) <= y)
                .count();
            worst = worst
                .max(x * y - open as f64 / n)
                .max(closed as f64 / n - x * y);
        }
    }
    worst
}

fn random_points(n: usize, seed: u64) -> Vec<Vec2> {
    let mut rng = Pcg32::new(seed, 1);
    (0..n)
        .map(|_| Vec2::new(rng.next_f32(), rng.next_f32()))
        .collect()
}

fn halton_points(n: usize) -> Vec<Vec2> {
    (0..n as u64).map(|i| Vec2::from(halton::<2>(i))).collect()
}

fn hammersley_points(n: usize) -> Vec<Vec2> {
    (0..n as u32).map(|i| hammersley_2d(i, n as u32)).collect()
}

#[test]
fn one_dimensional_discrepancy_is_at_least_one_over_2n() {
    let mut rng = Pcg32::new(1, 1);
    for n in [1usize, 2, 3, 10, 100, 777] {
        let points: Vec<f32> = (0..n).map(|_| rng.next_f32()).collect();
        let d = star_discrepancy_1d(&points);
        assert!(d >= 1.0 / (2 * n) as f64, "n = {n}: {d}");
    }
}

#[test]
fn midpoints_attain_the_lower_bound_one_over_2n() {
    for n in [1usize, 2, 4, 64, 1024] {
        // Powers of two: the midpoints are exact in f32.
        let points: Vec<f32> = (0..n)
            .map(|i| (2 * i + 1) as f32 / (2 * n) as f32)
            .collect();
        assert_eq!(
            star_discrepancy_1d(&points),
            1.0 / (2 * n) as f64,
            "n = {n}"
        );
    }
    for n in [3usize, 10, 999] {
        let points: Vec<f32> = (0..n)
            .map(|i| ((2 * i + 1) as f64 / (2 * n) as f64) as f32)
            .collect();
        let d = star_discrepancy_1d(&points);
        assert!((d - 1.0 / (2 * n) as f64).abs() < 1e-7, "n = {n}: {d}");
    }
}

#[test]
fn van_der_corput_prefix_of_length_two_pow_k_has_discrepancy_one_over_n() {
    // The first 2^k points are {j / 2^k}: D* = 1/N, attained by [0, (N−1)/N].
    for k in 0..=12 {
        let n = 1usize << k;
        let points: Vec<f32> = (0..n as u64).map(van_der_corput_f32).collect();
        let mut scratch = vec![0.0; n];
        assert_eq!(
            star_discrepancy_1d_with_scratch(&points, &mut scratch),
            Ok(1.0 / n as f64)
        );
        if n <= 1024 {
            assert_eq!(star_discrepancy_1d(&points), 1.0 / n as f64, "k = {k}");
        }
    }
}

#[test]
fn quadratic_sorted_and_scratch_1d_algorithms_agree_including_ties() {
    let mut rng = Pcg32::new(2, 2);
    for n in [1usize, 2, 5, 50, 300] {
        // Coarse values force ties.
        let points: Vec<f32> = (0..n).map(|_| (rng.next_below(16) as f32) / 16.0).collect();
        let mut sorted = points.clone();
        sorted.sort_by(f32::total_cmp);
        let mut scratch = vec![0.0; n];
        let quadratic = star_discrepancy_1d(&points);
        assert!(
            (quadratic - star_discrepancy_1d_sorted(&sorted)).abs() < 1e-12,
            "n = {n}"
        );
        let with_scratch = star_discrepancy_1d_with_scratch(&points, &mut scratch).unwrap();
        assert!((quadratic - with_scratch).abs() < 1e-12, "n = {n}");
    }
}

#[test]
fn too_small_a_scratch_buffer_is_an_error() {
    let mut scratch = [0.0f32; 2];
    let result = star_discrepancy_1d_with_scratch(&[0.1, 0.2, 0.3], &mut scratch);
    assert!(matches!(
        result,
        Err(vzorek::Error::CapacityExceeded {
            needed: 3,
            capacity: 2,
            ..
        })
    ));
}

#[test]
fn exact_2d_discrepancy_matches_brute_force_over_critical_boxes() {
    let mut rng = Pcg32::new(3, 3);
    for n in [1usize, 2, 3, 7, 40, 255, 256, 257, 300] {
        // A coarse grid forces shared x and y coordinates.
        let tied: Vec<Vec2> = (0..n)
            .map(|_| {
                Vec2::new(
                    rng.next_below(8) as f32 / 8.0,
                    rng.next_below(5) as f32 / 5.0,
                )
            })
            .collect();
        for (kind, points) in [("random", random_points(n, n as u64)), ("tied", tied)] {
            let (fast, slow) = (star_discrepancy_2d(&points), brute_force_2d(&points));
            assert!(
                (fast - slow).abs() < 1e-12,
                "{kind} n = {n}: {fast} vs {slow}"
            );
        }
    }
}

#[test]
fn exact_2d_discrepancy_handles_more_than_64_points_sharing_an_x() {
    // Three x values shared by ~100 points each: each scan collects one x only.
    let mut rng = Pcg32::new(8, 8);
    let points: Vec<Vec2> = (0..300)
        .map(|_| {
            Vec2::new(
                [0.125, 0.5, 0.75][rng.next_below(3) as usize],
                rng.next_f32(),
            )
        })
        .collect();
    let (fast, slow) = (star_discrepancy_2d(&points), brute_force_2d(&points));
    assert!((fast - slow).abs() < 1e-12, "{fast} vs {slow}");
}

#[test]
fn points_on_the_bottom_edge_have_discrepancy_one() {
    // The closed box [0, 0.8] × [0, 0] holds every point and has no volume.
    let bottom: Vec<Vec2> = [0.1f32, 0.35, 0.4, 0.8]
        .iter()
        .map(|&x| Vec2::new(x, 0.0))
        .collect();
    assert_eq!(star_discrepancy_2d(&bottom), 1.0);
}

#[test]
fn a_hand_computed_two_point_set_has_the_expected_discrepancy() {
    // (0.5, 0.25), (0.25, 0.75): the closed box [0, 0.5] × [0, 0.75] holds both points and
    // has volume 3/8, so D* ≥ 5/8; every other critical box deviates less.
    let points = [Vec2::new(0.5, 0.25), Vec2::new(0.25, 0.75)];
    assert_eq!(star_discrepancy_2d(&points), 0.625);
    assert_eq!(brute_force_2d(&points), 0.625);
}

#[test]
fn out_of_domain_coordinates_are_clamped_not_propagated() {
    let points = [
        Vec2::new(f32::NAN, 2.0),
        Vec2::new(-1.0, f32::INFINITY),
        Vec2::new(0.5, 0.5),
    ];
    let d = star_discrepancy_2d(&points);
    assert!(d.is_finite() && (0.0..=1.0).contains(&d));
    assert!(star_discrepancy_1d(&[f32::NAN, 7.0]).is_finite());
    assert!(l2_star_discrepancy_2d(&points).is_finite());
}

#[test]
fn halton_and_hammersley_beat_pcg32_points_at_1024_and_fall_as_n_grows() {
    let sizes = [256usize, 1024, 4096];
    let halton_d: Vec<f64> = sizes
        .iter()
        .map(|&n| star_discrepancy_2d(&halton_points(n)))
        .collect();
    let hammersley_d: Vec<f64> = sizes
        .iter()
        .map(|&n| star_discrepancy_2d(&hammersley_points(n)))
        .collect();
    let random_1024 = star_discrepancy_2d(&random_points(1024, 42));
    assert!(
        halton_d[1] < random_1024,
        "Halton {} vs random {random_1024}",
        halton_d[1]
    );
    assert!(
        hammersley_d[1] < random_1024,
        "Hammersley {} vs random {random_1024}",
        hammersley_d[1]
    );
    for w in 0..2 {
        assert!(halton_d[w + 1] < halton_d[w], "Halton: {halton_d:?}");
        assert!(
            hammersley_d[w + 1] < hammersley_d[w],
            "Hammersley: {hammersley_d:?}"
        );
    }
    // Random points converge like N^-1/2 at best; quadrupling N should not quarter D*.
    assert!(hammersley_d[2] < 0.01, "{hammersley_d:?}");
}

#[test]
fn warnock_matches_the_sorted_1d_l2_formula() {
    // In 1D, T² = 1/(12N²) + (1/N) Σ (x_(i) − (2i−1)/(2N))².
    let mut rng = Pcg32::new(4, 4);
    for n in [1usize, 2, 9, 200] {
        let mut xs: Vec<f32> = (0..n).map(|_| rng.next_f32()).collect();
        xs.sort_by(f32::total_cmp);
        let nf = n as f64;
        let sum: f64 = xs
            .iter()
            .enumerate()
            .map(|(i, &x)| (x as f64 - (2 * i + 1) as f64 / (2.0 * nf)).powi(2))
            .sum();
        let expected = (1.0 / (12.0 * nf * nf) + sum / nf).sqrt();
        let points: Vec<[f32; 1]> = xs.iter().map(|&x| [x]).collect();
        assert!(
            (l2_star_discrepancy(&points) - expected).abs() < 1e-12,
            "n = {n}"
        );
    }
}

#[test]
fn warnock_matches_midpoint_quadrature_of_the_local_discrepancy_in_2d() {
    let points = random_points(20, 5);
    let n = points.len() as f64;
    let grid = 400;
    let mut integral = 0.0;
    for a in 0..grid {
        for b in 0..grid {
            let (x, y) = (
                (a as f64 + 0.5) / grid as f64,
                (b as f64 + 0.5) / grid as f64,
            );
            let count = points
                .iter()
                .filter(|p| (p.x as f64) < x && (p.y as f64) < y)
                .count();
            integral += (count as f64 / n - x * y).powi(2);
        }
    }
    let quadrature = (integral / (grid * grid) as f64).sqrt();
    let exact = l2_star_discrepancy_2d(&points);
    assert!((exact - quadrature).abs() < 2e-3, "{exact} vs {quadrature}");
    let as_arrays: Vec<[f32; 2]> = points.iter().map(|p| p.to_array()).collect();
    assert!((l2_star_discrepancy(&as_arrays) - exact).abs() < 1e-12);
}

#[test]
fn l2_star_discrepancy_of_halton_beats_random_points_in_four_dimensions() {
    let n = 1024;
    let halton_points: Vec<[f32; 4]> = (0..n).map(halton::<4>).collect();
    let mut rng = Pcg32::new(6, 6);
    let random: Vec<[f32; 4]> = (0..n)
        .map(|_| core::array::from_fn(|_| rng.next_f32()))
        .collect();
    assert!(l2_star_discrepancy(&halton_points) < 0.5 * l2_star_discrepancy(&random));
}

#[test]
fn empty_sets_have_discrepancy_one() {
    assert_eq!(star_discrepancy_1d(&[]), 1.0);
    assert_eq!(star_discrepancy_2d(&[]), 1.0);
    assert_eq!(l2_star_discrepancy_2d(&[]), 1.0 / 3.0);
}

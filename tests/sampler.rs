//! Properties every sampler must have (range, determinism, order independence) and the
//! structure each one promises (strata, rooks, nets, the pixel-indexed Halton layout).

use glam::{UVec2, UVec4, Vec2};
use vzorek::chi2::pearson_test;
use vzorek::fixed::{scale_to_range, to_f32};
use vzorek::qmc::radical_inverse;
use vzorek::rng::Pcg32;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Lattice, SampleKey,
    SamplePattern, Sampler, Sobol, Stratified, Stream, ZSobol, sobol_2d, sobol_4d,
};
use vzorek::stratify::shuffle;

/// A sampler with its pure core, as a trait object.
trait Both: Sampler {
    fn sample_1d_bits(&self, key: SampleKey) -> u32;
    fn sample_2d_bits(&self, key: SampleKey) -> UVec2;
    fn sample_4d_bits(&self, key: SampleKey) -> UVec4;
}
impl<P: SamplePattern> Both for Stream<P> {
    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        Stream::sample_1d_bits(self, key)
    }
    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        Stream::sample_2d_bits(self, key)
    }
    fn sample_4d_bits(&self, key: SampleKey) -> UVec4 {
        Stream::sample_4d_bits(self, key)
    }
}

fn all_samplers(samples_per_pixel: u32, seed: u64) -> Vec<(&'static str, Box<dyn Both>)> {
    vec![
        (
            "Independent",
            Box::new(Independent::new(samples_per_pixel, seed).unwrap()),
        ),
        (
            "Stratified",
            Box::new(Stratified::new(samples_per_pixel, seed).unwrap()),
        ),
        (
            "LatinHypercube",
            Box::new(LatinHypercube::new(samples_per_pixel, seed).unwrap()),
        ),
        (
            "Halton",
            Box::new(Halton::new(samples_per_pixel, seed).unwrap()),
        ),
        (
            "Halton (digit permutation)",
            Box::new(
                Halton::new(samples_per_pixel, seed)
                    .unwrap()
                    .with_scramble(HaltonScramble::DigitPermutation),
            ),
        ),
        (
            "Halton (unscrambled)",
            Box::new(
                Halton::new(samples_per_pixel, seed)
                    .unwrap()
                    .with_scramble(HaltonScramble::None),
            ),
        ),
        (
            "Halton (Owen)",
            Box::new(
                Halton::new(samples_per_pixel, seed)
                    .unwrap()
                    .with_scramble(HaltonScramble::Owen),
            ),
        ),
        (
            "Hammersley",
            Box::new(Hammersley::new(samples_per_pixel, seed).unwrap()),
        ),
        (
            "Sobol",
            Box::new(Sobol::new(samples_per_pixel, seed).unwrap()),
        ),
        (
            "ZSobol",
            Box::new(ZSobol::new(samples_per_pixel, seed).unwrap()),
        ),
        (
            "Lattice",
            Box::new(Lattice::new(samples_per_pixel, seed).unwrap()),
        ),
    ]
}

/// The values of one path: a fixed mix of 1D, 2D and 4D requests over 16 dimensions.
fn path(sampler: &mut dyn Both, pixel: UVec2, index: u32) -> [u32; 16] {
    sampler.start_pixel_sample(pixel, index);
    let mut out = [0u32; 16];
    let a = sampler.next_2d_bits();
    let b = sampler.next_bits();
    let c = sampler.next_2d_bits();
    let d = sampler.next_bits();
    let e = sampler.next_2d_bits();
    let f = sampler.next_2d_bits();
    let g = sampler.next_bits();
    let h = sampler.next_bits();
    let q = sampler.next_4d_bits();
    out.copy_from_slice(&[
        a.x, a.y, b, c.x, c.y, d, e.x, e.y, f.x, f.y, g, h, q.x, q.y, q.z, q.w,
    ]);
    out
}

#[test]
fn every_sampler_gives_two_to_the_20_values_in_the_unit_interval() {
    // 4 096 pixels × 64 samples × 4 two-dimensional values = 2²⁰ points per sampler.
    for (name, mut sampler) in all_samplers(64, 5) {
        let (mut lo, mut hi) = (1.0f32, 0.0f32);
        for pixel in 0..4096u32 {
            for index in 0..64 {
                sampler.start_pixel_sample(UVec2::new(pixel % 64, pixel / 64), index);
                for _ in 0..4 {
                    let u: Vec2 = sampler.next_2d();
                    assert!(
                        u.x >= 0.0 && u.x < 1.0 && u.y >= 0.0 && u.y < 1.0,
                        "{name}: {u}"
                    );
                    lo = lo.min(u.x.min(u.y));
                    hi = hi.max(u.x.max(u.y));
                }
                let v = sampler.next_1d();
                assert!((0.0..1.0).contains(&v), "{name}: {v}");
            }
        }
        assert!(
            lo < 1e-4 && hi > 1.0 - 1e-4,
            "{name} does not cover [0, 1): {lo}..{hi}"
        );
    }
}

#[test]
fn extreme_keys_and_sample_counts_stay_in_the_unit_interval() {
    let pixels = [
        UVec2::ZERO,
        UVec2::new(u32::MAX, u32::MAX),
        UVec2::new(127, 242),
        UVec2::new(128, 243),
    ];
    let indices = [0u32, 1, 63, 64, u32::MAX - 1, u32::MAX];
    let dimensions = [0u32, 1, 2, 1023, 1024, 100_000, u32::MAX - 1, u32::MAX];
    for spp in [1u32, 3, 64, u32::MAX] {
        for (name, sampler) in all_samplers(spp, u64::MAX) {
            for pixel in pixels {
                for index in indices {
                    for dimension in dimensions {
                        let key = SampleKey::new(pixel, index, dimension);
                        let x = to_f32(sampler.sample_1d_bits(key));
                        let p = sampler.sample_2d_bits(key);
                        assert!(
                            x < 1.0 && to_f32(p.x) < 1.0 && to_f32(p.y) < 1.0,
                            "{name} {key:?}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn samplers_reject_zero_samples_per_pixel() {
    assert!(Independent::new(0, 1).is_err());
    assert!(Stratified::new(0, 1).is_err());
    assert!(LatinHypercube::new(0, 1).is_err());
    assert!(Halton::new(0, 1).is_err());
    assert!(Hammersley::new(0, 1).is_err());
    assert!(Sobol::new(0, 1).is_err());
    assert!(Halton::with_resolution(4, 1, UVec2::new(0, 5)).is_err());
}

#[test]
fn values_depend_only_on_pixel_index_and_dimension_not_on_call_order() {
    for (name, mut sampler) in all_samplers(16, 77) {
        let mut keys: Vec<(UVec2, u32)> = (0..8)
            .flat_map(|p| (0..20).map(move |i| (UVec2::new(p * 37, p * 11 + 1), i)))
            .collect();
        let reference: Vec<[u32; 16]> = keys
            .iter()
            .map(|&(p, i)| path(sampler.as_mut(), p, i))
            .collect();
        let lookup: std::collections::HashMap<(UVec2, u32), [u32; 16]> = keys
            .iter()
            .copied()
            .zip(reference.iter().copied())
            .collect();
        // Shuffled order, with a second request interleaved between every pair of paths.
        shuffle(&mut keys, &mut Pcg32::from_seed(3));
        for (p, i) in keys {
            let _ = path(sampler.as_mut(), p + 1, i + 3);
            assert_eq!(
                path(sampler.as_mut(), p, i),
                lookup[&(p, i)],
                "{name} at {p} #{i}"
            );
            // The pure core gives the same bits, dimension by dimension.
            let v = lookup[&(p, i)];
            let at = |d: u32| SampleKey::new(p, i, d);
            assert_eq!(
                sampler.sample_2d_bits(at(0)),
                UVec2::new(v[0], v[1]),
                "{name}"
            );
            assert_eq!(sampler.sample_1d_bits(at(2)), v[2], "{name}");
            assert_eq!(
                sampler.sample_2d_bits(at(8)),
                UVec2::new(v[8], v[9]),
                "{name}"
            );
            assert_eq!(sampler.sample_1d_bits(at(11)), v[11], "{name}");
            assert_eq!(
                sampler.sample_4d_bits(at(12)),
                UVec4::new(v[12], v[13], v[14], v[15]),
                "{name}"
            );
        }
    }
}

#[test]
fn same_seed_gives_the_same_values_and_another_seed_different_ones() {
    let (a, b, c) = (
        all_samplers(32, 1),
        all_samplers(32, 1),
        all_samplers(32, 2),
    );
    for (((name, mut a), (_, mut b)), (_, mut c)) in a.into_iter().zip(b).zip(c) {
        let pixel = UVec2::new(9, 4);
        let (va, vb, vc) = (
            path(a.as_mut(), pixel, 5),
            path(b.as_mut(), pixel, 5),
            path(c.as_mut(), pixel, 5),
        );
        assert_eq!(va, vb, "{name}");
        if name != "Halton (unscrambled)" {
            assert_ne!(va, vc, "{name}: the seed has no effect");
        }
    }
}

/// χ² of the joint distribution of dimensions `d1` and `d2` over `pixels` pixels × `spp`
/// samples, on a 16 × 16 grid.
fn joint_uniformity_p_value(sampler: &dyn Both, spp: u32, d1: u32, d2: u32) -> f64 {
    let mut observed = vec![0.0f64; 256];
    let pixels = 65_536 / spp;
    for p in 0..pixels {
        for i in 0..spp {
            let pixel = UVec2::new(p % 64, p / 64);
            let x = sampler.sample_1d_bits(SampleKey::new(pixel, i, d1));
            let y = sampler.sample_1d_bits(SampleKey::new(pixel, i, d2));
            observed[(scale_to_range(y, 16) * 16 + scale_to_range(x, 16)) as usize] += 1.0;
        }
    }
    let expected = vec![65_536.0 / 256.0; 256];
    pearson_test(&observed, &expected, 5.0, &mut vec![0; 256])
        .unwrap()
        .p_value
}

#[test]
fn different_dimensions_are_jointly_uniform_so_they_do_not_correlate() {
    // χ² over 65 536 points per pair, fixed seeds, 16 × 16 cells, significance 1e-4 per test
    // (Šidák over these 28 tests still leaves the family level below 3e-3). A stratified
    // sampler that used the same stratum permutation in every dimension puts the points on
    // the diagonal and fails with p ≈ 0.
    for (name, sampler) in all_samplers(16, 8) {
        for (d1, d2) in [(2u32, 3u32), (2, 5), (4, 9), (6, 7)] {
            let p = joint_uniformity_p_value(sampler.as_ref(), 16, d1, d2);
            assert!(p > 1e-4, "{name}: dimensions {d1}, {d2}: p = {p}");
        }
    }
}

/// The first 2D value of `n` samples of `pixel`.
fn first_2d(sampler: &mut dyn Both, pixel: UVec2, n: u32) -> Vec<UVec2> {
    (0..n)
        .map(|i| {
            sampler.start_pixel_sample(pixel, i);
            sampler.next_2d_bits()
        })
        .collect()
}

#[test]
fn stratified_puts_one_sample_in_each_grid_cell_and_each_1d_stratum() {
    for spp in [1u32, 4, 12, 16, 64, 17] {
        let mut sampler = Stratified::new(spp, 4).unwrap();
        let grid = sampler.grid();
        for pixel in [UVec2::ZERO, UVec2::new(7, 300)] {
            for round in 0..2 {
                let mut cells = vec![0u32; spp as usize];
                let mut strata = vec![0u32; spp as usize];
                for i in round * spp..(round + 1) * spp {
                    sampler.start_pixel_sample(pixel, i);
                    let _ = sampler.next_2d_bits();
                    let p = sampler.next_2d_bits(); // dimensions 2, 3
                    let x = sampler.next_bits(); // dimension 4
                    let cell = scale_to_range(p.y, grid.y) * grid.x + scale_to_range(p.x, grid.x);
                    cells[cell as usize] += 1;
                    strata[scale_to_range(x, spp) as usize] += 1;
                }
                assert!(cells.iter().all(|&c| c == 1), "spp {spp}: {cells:?}");
                assert!(strata.iter().all(|&c| c == 1), "spp {spp}: {strata:?}");
            }
        }
    }
}

#[test]
fn unjittered_stratified_samples_sit_at_cell_centres() {
    let mut sampler = Stratified::new(16, 4).unwrap().with_jitter(false);
    for p in first_2d(&mut sampler, UVec2::new(1, 1), 16) {
        let fx = to_f32(p.x) * 4.0;
        assert!((fx - fx.floor() - 0.5).abs() < 1e-5, "{fx}");
    }
}

#[test]
fn latin_hypercube_has_one_sample_in_every_row_and_column_of_every_pair() {
    for spp in [1u32, 5, 32, 100] {
        let mut sampler = LatinHypercube::new(spp, 6).unwrap();
        for pixel in [UVec2::new(2, 3), UVec2::new(1000, 0)] {
            let (mut rows, mut columns, mut third) = (
                vec![0; spp as usize],
                vec![0; spp as usize],
                vec![0; spp as usize],
            );
            for i in 0..spp {
                sampler.start_pixel_sample(pixel, i);
                let _ = sampler.next_bits();
                let p = sampler.next_2d_bits();
                let z = sampler.next_bits();
                columns[scale_to_range(p.x, spp) as usize] += 1;
                rows[scale_to_range(p.y, spp) as usize] += 1;
                third[scale_to_range(z, spp) as usize] += 1;
            }
            for counts in [&rows, &columns, &third] {
                assert!(counts.iter().all(|&c| c == 1), "spp {spp}: {counts:?}");
            }
        }
    }
}

/// True when every elementary interval `[a/2^p, (a+1)/2^p) × [b/2^q, (b+1)/2^q)` with
/// `p + q = m` holds exactly one of the `2^m` points: a (0, m, 2)-net in base 2.
fn is_zero_m_two_net(points: &[UVec2], m: u32) -> bool {
    (0..=m).all(|p| {
        let q = m - p;
        let mut counts = vec![0u32; 1 << m];
        for point in points {
            let a = if p == 0 { 0 } else { point.x >> (32 - p) };
            let b = if q == 0 { 0 } else { point.y >> (32 - q) };
            counts[((a << q) | b) as usize] += 1;
        }
        counts.iter().all(|&c| c == 1)
    })
}

#[test]
fn padded_hammersley_pairs_are_zero_m_two_nets_for_powers_of_two() {
    for m in [0u32, 1, 4, 7, 10] {
        let n = 1u32 << m;
        let sampler = Hammersley::new(n, 10).unwrap();
        for pixel in [UVec2::new(0, 0), UVec2::new(55, 66)] {
            for pair in 0..4u32 {
                let points: Vec<UVec2> = (0..n)
                    .map(|i| sampler.sample_2d_bits(SampleKey::new(pixel, i, 2 * pair + 1)))
                    .collect();
                assert!(is_zero_m_two_net(&points, m), "m = {m}, pair {pair}");
            }
        }
        // Independent points are not a net: the checker can fail.
        if m >= 4 {
            let mut independent = Independent::new(n, 1).unwrap();
            assert!(!is_zero_m_two_net(
                &first_2d(&mut independent, UVec2::ZERO, n),
                m
            ));
        }
    }
}

#[test]
fn padded_hammersley_pairs_are_shuffled_against_each_other() {
    // Sample i must not take the same Hammersley point in every pair.
    let sampler = Hammersley::new(64, 11).unwrap();
    let same = (0..64)
        .filter(|&i| {
            let a = sampler.sample_2d_bits(SampleKey::new(UVec2::ONE, i, 0));
            let b = sampler.sample_2d_bits(SampleKey::new(UVec2::ONE, i, 2));
            scale_to_range(a.x, 64) == scale_to_range(b.x, 64)
        })
        .count();
    assert!(same < 8, "{same} of 64 samples share their point");
}

/// The base-`base` digit reversal of `value` over `digits` digits.
fn digit_reversal(mut value: u64, base: u64, digits: u32) -> u64 {
    let mut reversed = 0;
    for _ in 0..digits {
        reversed = reversed * base + value % base;
        value /= base;
    }
    reversed
}

#[test]
fn halton_global_index_points_fall_in_their_own_pixel() {
    let sampler = Halton::new(8, 1).unwrap();
    assert_eq!(sampler.tile(), UVec2::new(128, 243));
    for pixel in [
        UVec2::ZERO,
        UVec2::new(1, 0),
        UVec2::new(127, 242),
        UVec2::new(64, 81),
        UVec2::new(5, 200),
    ] {
        for index in [0u32, 1, 7, 1000] {
            let h = sampler.global_index(pixel, index);
            assert_eq!(
                h % 128,
                digit_reversal(pixel.x as u64, 2, 7),
                "{pixel} #{index}"
            );
            assert_eq!(
                h % 243,
                digit_reversal(pixel.y as u64, 3, 5),
                "{pixel} #{index}"
            );
            assert_eq!(h / (128 * 243), index as u64);
        }
    }
}

#[test]
fn halton_pixels_of_a_tile_partition_the_global_sequence() {
    let sampler = Halton::with_resolution(4, 2, UVec2::new(16, 9)).unwrap();
    assert_eq!(sampler.tile(), UVec2::new(16, 9));
    let mut seen = [false; 144];
    for y in 0..9 {
        for x in 0..16 {
            let h = sampler.global_index(UVec2::new(x, y), 0) as usize;
            assert!(
                !std::mem::replace(&mut seen[h], true),
                "index {h} claimed twice"
            );
        }
    }
}

#[test]
fn unscrambled_halton_film_dimensions_are_the_offset_inside_the_pixel() {
    let mut sampler = Halton::new(8, 1)
        .unwrap()
        .with_scramble(HaltonScramble::None);
    let pixel = UVec2::new(37, 100);
    for index in 0..8 {
        let h = sampler.global_index(pixel, index);
        sampler.start_pixel_sample(pixel, index);
        let film = sampler.next_2d_bits();
        assert_eq!(film.x, radical_inverse(2, h >> 7));
        assert_eq!(film.y, radical_inverse(3, h / 243));
        // Φ₂(h)·128 − x in f64 agrees with the fixed-point offset.
        let offset = vzorek::fixed::to_f64(radical_inverse(2, h)) * 128.0 - pixel.x as f64;
        assert!((offset - vzorek::fixed::to_f64(film.x)).abs() < 1e-6);
        // Dimension 2 uses base 5, dimension 3 base 7.
        assert_eq!(sampler.next_bits(), radical_inverse(5, h));
        assert_eq!(sampler.next_bits(), radical_inverse(7, h));
    }
}

#[test]
fn halton_pixels_past_the_tile_reuse_the_layout_with_new_scrambles() {
    let sampler = Halton::new(8, 3).unwrap();
    let (inside, outside) = (UVec2::new(3, 5), UVec2::new(3 + 128, 5 + 243));
    assert_eq!(
        sampler.global_index(inside, 2),
        sampler.global_index(outside, 2)
    );
    let key = |pixel| SampleKey::new(pixel, 2, 4);
    assert_ne!(
        sampler.sample_2d_bits(key(inside)),
        sampler.sample_2d_bits(key(outside))
    );
}

#[test]
fn halton_dimensions_past_the_prime_table_are_scrambled_copies() {
    let sampler = Halton::new(8, 3).unwrap();
    let key = SampleKey::new(UVec2::new(1, 1), 0, 2);
    assert_ne!(
        sampler.sample_1d_bits(key),
        sampler.sample_1d_bits(key.with_dimension(1024))
    );
    let plain = sampler.with_scramble(HaltonScramble::None);
    assert_eq!(
        plain.sample_1d_bits(key),
        plain.sample_1d_bits(key.with_dimension(1024))
    );
}

#[test]
fn unscrambled_sobol_blocks_are_zero_m_two_nets() {
    for m in [1u32, 3, 6, 10] {
        for block in [0u32, 1, 5, 1000] {
            let points: Vec<UVec2> = (0..1u32 << m).map(|i| sobol_2d((block << m) + i)).collect();
            assert!(is_zero_m_two_net(&points, m), "m = {m}, block {block}");
        }
    }
}

#[test]
fn every_power_of_two_prefix_of_a_sobol_pixel_is_a_net_in_every_pair() {
    let sampler = Sobol::new(1024, 12).unwrap();
    for pixel in [UVec2::ZERO, UVec2::new(640, 480)] {
        for dimension in [0u32, 2, 7, 100] {
            for m in [0u32, 2, 5, 10] {
                let points: Vec<UVec2> = (0..1u32 << m)
                    .map(|i| sampler.sample_2d_bits(SampleKey::new(pixel, i, dimension)))
                    .collect();
                assert!(
                    is_zero_m_two_net(&points, m),
                    "{pixel} d = {dimension} m = {m}"
                );
            }
        }
    }
}

#[test]
fn borrowed_and_boxed_samplers_give_the_same_values_as_the_sampler() {
    fn first_value(mut sampler: impl Sampler) -> Vec2 {
        sampler.start_pixel_sample(UVec2::new(4, 2), 3);
        sampler.next_2d()
    }
    let mut sobol = Sobol::new(8, 1).unwrap();
    let direct = first_value(sobol);
    assert_eq!(first_value(&mut sobol), direct);
    #[cfg(feature = "alloc")]
    {
        let boxed: Box<dyn Sampler> = Box::new(sobol);
        assert_eq!(first_value(boxed), direct);
    }
}

#[test]
fn sobol_2d_and_1d_requests_are_the_leading_coordinates_of_the_4d_request() {
    let sampler = Sobol::new(64, 21).unwrap();
    for pixel in [UVec2::ZERO, UVec2::new(17, 4), UVec2::MAX] {
        for index in [0u32, 1, 63, 64, u32::MAX] {
            for dimension in [0u32, 1, 4, 1000, u32::MAX - 3, u32::MAX] {
                let key = SampleKey::new(pixel, index, dimension);
                let four = sampler.sample_4d_bits(key);
                assert_eq!(sampler.sample_2d_bits(key), UVec2::new(four.x, four.y));
                assert_eq!(sampler.sample_1d_bits(key), four.x);
            }
        }
    }
}

#[test]
fn every_power_of_two_prefix_of_a_sobol_4d_request_is_stratified_in_each_coordinate() {
    // Pairs (0, 1) are (0, m, 2)-nets; each coordinate alone is a (0, m, 1)-net (one point in
    // each of 2^m intervals), and the unscrambled points in an aligned block are too.
    let sampler = Sobol::new(1024, 13).unwrap();
    for pixel in [UVec2::ZERO, UVec2::new(640, 480)] {
        for dimension in [0u32, 4, 9] {
            for m in [0u32, 3, 6, 10] {
                let points: Vec<UVec4> = (0..1u32 << m)
                    .map(|i| sampler.sample_4d_bits(SampleKey::new(pixel, i, dimension)))
                    .collect();
                let pairs: Vec<UVec2> = points.iter().map(|p| UVec2::new(p.x, p.y)).collect();
                assert!(is_zero_m_two_net(&pairs, m), "{pixel} d {dimension} m {m}");
                for coordinate in 0..4 {
                    let mut seen = vec![false; 1 << m];
                    for p in &points {
                        let cell = if m == 0 {
                            0
                        } else {
                            p.to_array()[coordinate] >> (32 - m)
                        };
                        assert!(!std::mem::replace(&mut seen[cell as usize], true));
                    }
                }
                let block: Vec<UVec4> = (0..1u32 << m).map(|i| sobol_4d((3 << m) + i)).collect();
                for coordinate in 0..4 {
                    let mut cells: Vec<u32> = block
                        .iter()
                        .map(|p| {
                            if m == 0 {
                                0
                            } else {
                                p.to_array()[coordinate] >> (32 - m)
                            }
                        })
                        .collect();
                    cells.sort();
                    assert_eq!(cells, (0..1u32 << m).collect::<Vec<_>>());
                }
            }
        }
    }
}

#[test]
fn next_4d_advances_four_dimensions_for_every_sampler() {
    for (name, mut sampler) in all_samplers(16, 31) {
        let pixel = UVec2::new(5, 6);
        sampler.start_pixel_sample(pixel, 3);
        let _ = sampler.next_4d_bits();
        let after = sampler.next_bits();
        assert_eq!(
            after,
            sampler.sample_1d_bits(SampleKey::new(pixel, 3, 4)),
            "{name}"
        );
        sampler.start_pixel_sample(pixel, 3);
        let f = sampler.next_4d();
        let b = sampler.sample_4d_bits(SampleKey::new(pixel, 3, 0));
        assert_eq!(
            f,
            glam::Vec4::new(to_f32(b.x), to_f32(b.y), to_f32(b.z), to_f32(b.w))
        );
    }
}

/// Every sampler reports the sample count it was built with: itself, through `&mut` and
/// through `Box<dyn …>` (the forwarding impls). #13's mutation sample found that nothing
/// checked it (`samples_per_pixel` replaced by 1 in `IndependentPattern` and in
/// `impl Sampler for &mut S` survived).
#[test]
fn samplers_report_their_samples_per_pixel_through_every_forwarding_impl() {
    fn through<S: Sampler>(sampler: S) -> u32 {
        sampler.samples_per_pixel()
    }
    for samples_per_pixel in [16u32, 64] {
        for (name, mut sampler) in all_samplers(samples_per_pixel, 5) {
            assert_eq!(sampler.samples_per_pixel(), samples_per_pixel, "{name}");
            assert_eq!(
                through(&mut *sampler),
                samples_per_pixel,
                "{name} through &mut"
            );
            assert_eq!(through(sampler), samples_per_pixel, "{name} through Box");
        }
    }
}

/// `&mut S` and `Box<S>` forward every request, 1D, 2D and 4D, to the sampler: the values
/// through them are the pure core's at dimensions 0, 1–2 and 3–6. #13's mutation sample found
/// the 4D forwarding unchecked (`<impl Sampler for &mut S>::next_4d_bits` replaced by zeros
/// survived the 2D-only check above).
#[test]
fn borrowed_and_boxed_samplers_forward_1d_2d_and_4d_requests() {
    fn requests<S: Sampler>(mut sampler: S, pixel: UVec2) -> [u32; 7] {
        sampler.start_pixel_sample(pixel, 3);
        let a = sampler.next_bits();
        let b = sampler.next_2d_bits();
        let c = sampler.next_4d_bits();
        [a, b.x, b.y, c.x, c.y, c.z, c.w]
    }
    let pixel = UVec2::new(4, 2);
    for (name, mut sampler) in all_samplers(16, 9) {
        let a = sampler.sample_1d_bits(SampleKey::new(pixel, 3, 0));
        let b = sampler.sample_2d_bits(SampleKey::new(pixel, 3, 1));
        let c = sampler.sample_4d_bits(SampleKey::new(pixel, 3, 3));
        assert_ne!(
            c,
            UVec4::ZERO,
            "{name}: the check needs a non-zero 4D value"
        );
        let expected = [a, b.x, b.y, c.x, c.y, c.z, c.w];
        assert_eq!(
            requests(&mut *sampler, pixel),
            expected,
            "{name} through &mut"
        );
        assert_eq!(requests(sampler, pixel), expected, "{name} through Box");
    }
}

/// Latin hypercube dimensions are independent rook placements, so a 2D or 4D request is the
/// 1D values of consecutive dimensions. #13's mutation sample found `bits_4d` unchecked
/// (`LatinHypercubePattern::bits_4d` replaced by zeros survived).
#[test]
fn latin_hypercube_2d_and_4d_requests_are_its_consecutive_1d_values() {
    let sampler = LatinHypercube::new(32, 8).unwrap();
    for pixel in [UVec2::ZERO, UVec2::new(17, 4), UVec2::MAX] {
        for index in [0u32, 1, 31] {
            for dimension in [0u32, 1, 5, 1000, u32::MAX - 3] {
                let one = |d: u32| sampler.sample_1d_bits(SampleKey::new(pixel, index, d));
                let key = SampleKey::new(pixel, index, dimension);
                let expected = UVec4::new(
                    one(dimension),
                    one(dimension + 1),
                    one(dimension + 2),
                    one(dimension + 3),
                );
                assert_eq!(
                    sampler.sample_4d_bits(key),
                    expected,
                    "{pixel} {index} {dimension}"
                );
                assert_eq!(
                    sampler.sample_2d_bits(key),
                    UVec2::new(expected.x, expected.y)
                );
            }
        }
    }
}

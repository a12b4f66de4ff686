//! The structure ZSobol and Lattice promise: every pixel's power-of-two prefix is a net (a
//! lattice), neighbouring pixels share one net, values depend only on (pixel, index,
//! dimension), and extreme pixels, indices and sample counts stay in [0, 1).

use glam::{UVec2, UVec4};
use vzorek::fixed::to_f32;
use vzorek::sampler::{
    LATTICE_GENERATOR, Lattice, LatticePattern, SampleKey, SamplePattern, Sampler, ZSobol,
    ZSobolPattern,
};

/// Whether `points` (2^m of them) are a (0, m, 2)-net in base 2: one point in every
/// elementary interval of area 2^-m.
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

const PIXELS: [UVec2; 5] = [
    UVec2::new(0, 0),
    UVec2::new(3, 5),
    UVec2::new(255, 256),
    UVec2::new(1920, 1079),
    UVec2::new(u32::MAX, u32::MAX),
];

#[test]
fn every_power_of_two_prefix_of_a_zsobol_pixel_is_a_net() {
    for spp in [1u32, 2, 4, 8, 16, 64, 1024, 3, 12, 1000] {
        let sampler = ZSobol::new(spp, 21).unwrap();
        let top = 32 - (spp - 1).leading_zeros();
        for pixel in PIXELS {
            for dimension in [0u32, 2, 5, 64] {
                for m in 0..=top.min(10) {
                    if 1u32 << m > spp.next_power_of_two() {
                        continue;
                    }
                    let points: Vec<UVec2> = (0..1u32 << m)
                        .map(|i| sampler.sample_2d_bits(SampleKey::new(pixel, i, dimension)))
                        .collect();
                    assert!(
                        is_zero_m_two_net(&points, m),
                        "spp {spp} {pixel} d {dimension} m {m}"
                    );
                    // The 4D request's first pair is the same net, its other coordinates
                    // are stratified one point per interval.
                    let wide: Vec<UVec4> = (0..1u32 << m)
                        .map(|i| sampler.sample_4d_bits(SampleKey::new(pixel, i, dimension)))
                        .collect();
                    let pair: Vec<UVec2> = wide.iter().map(|p| UVec2::new(p.x, p.y)).collect();
                    assert!(is_zero_m_two_net(&pair, m), "4D spp {spp} {pixel} m {m}");
                    for c in 0..4 {
                        let mut seen = vec![false; 1 << m];
                        for p in &wide {
                            let cell = if m == 0 {
                                0
                            } else {
                                p.to_array()[c] >> (32 - m)
                            };
                            seen[cell as usize] = true;
                        }
                        assert!(seen.iter().all(|&s| s), "coordinate {c} spp {spp} m {m}");
                    }
                }
            }
        }
    }
}

#[test]
fn a_two_by_two_block_of_one_sample_zsobol_pixels_is_one_net() {
    // Ahmed & Wonka's point: the pixels of an aligned 2^a x 2^a block share one net.
    for (spp, a) in [(1u32, 1u32), (1, 2), (1, 3), (4, 1), (4, 2), (2, 2)] {
        let sampler = ZSobol::new(spp, 5).unwrap();
        for origin in [UVec2::ZERO, UVec2::new(64, 32)] {
            for dimension in [0u32, 2, 9] {
                let side = 1u32 << a;
                let mut points = Vec::new();
                for y in 0..side {
                    for x in 0..side {
                        for i in 0..spp {
                            let pixel = origin + UVec2::new(x, y);
                            points
                                .push(sampler.sample_2d_bits(SampleKey::new(pixel, i, dimension)));
                        }
                    }
                }
                let m = 2 * a + spp.trailing_zeros();
                assert!(
                    is_zero_m_two_net(&points, m),
                    "spp {spp} a {a} d {dimension}"
                );
            }
        }
    }
}

#[test]
fn zsobol_tiles_are_separate_randomisations() {
    let sampler = ZSobol::new(4, 3).unwrap();
    let key = |pixel| SampleKey::new(pixel, 1, 2);
    assert_ne!(
        sampler.sample_2d_bits(key(UVec2::new(3, 5))),
        sampler.sample_2d_bits(key(UVec2::new(3 + 256, 5)))
    );
    // Rounds past samples_per_pixel are fresh randomisations: still nets.
    let points: Vec<UVec2> = (4..8)
        .map(|i| sampler.sample_2d_bits(SampleKey::new(UVec2::new(3, 5), i, 0)))
        .collect();
    assert!(is_zero_m_two_net(&points, 2));
}

#[test]
fn zsobol_tile_size_is_validated_and_bounded_by_the_index_bits() {
    assert!(ZSobolPattern::with_log2_tile(4, 1, 17).is_err());
    assert!(ZSobolPattern::with_log2_tile(0, 1, 4).is_err());
    assert_eq!(
        ZSobolPattern::with_log2_tile(4, 1, 16).unwrap().log2_tile(),
        15
    );
    assert_eq!(
        ZSobolPattern::with_log2_tile(1, 1, 16).unwrap().log2_tile(),
        16
    );
    assert_eq!(
        ZSobolPattern::with_log2_tile(u32::MAX, 1, 16)
            .unwrap()
            .log2_tile(),
        0
    );
    assert_eq!(ZSobolPattern::new(1 << 20, 1).unwrap().log2_tile(), 6);
}

#[test]
fn every_power_of_two_prefix_of_a_lattice_pixel_is_a_shifted_rank_one_lattice() {
    let sampler = Lattice::new(1 << 12, 8).unwrap();
    for pixel in PIXELS {
        for dimension in [0u32, 4, 33] {
            for m in [0u32, 1, 4, 8, 12] {
                let points: Vec<UVec4> = (0..1u32 << m)
                    .map(|i| sampler.sample_4d_bits(SampleKey::new(pixel, i, dimension)))
                    .collect();
                // Subtract the first point: the rest is {k g / 2^m}, exactly.
                let origin = points[0];
                let mut ks = Vec::new();
                for p in &points {
                    let d = (*p - origin).to_array();
                    // Coordinate 0 (g = 1) names k; the others must be k g_j / 2^m.
                    let k = if m == 0 { 0 } else { d[0] >> (32 - m) };
                    assert_eq!(d[0], k.checked_shl(32 - m).unwrap_or(0), "{pixel} m {m}");
                    for j in 1..4 {
                        let expected = (k.wrapping_mul(LATTICE_GENERATOR[j]) as u64)
                            .wrapping_shl(32 - m) as u32;
                        assert_eq!(d[j], expected, "{pixel} d {dimension} m {m} j {j}");
                    }
                    ks.push(k);
                }
                ks.sort_unstable();
                ks.dedup();
                assert_eq!(ks.len(), 1 << m, "every lattice point once");
            }
        }
    }
}

#[test]
fn values_depend_only_on_pixel_index_and_dimension_in_any_order() {
    fn check<P: SamplePattern>(pattern: P) {
        let mut forward = vzorek::sampler::Stream::from_pattern(pattern);
        let mut values = Vec::new();
        for pixel in PIXELS {
            for index in [0u32, 1, 7, 100, u32::MAX] {
                forward.start_pixel_sample(pixel, index);
                values.push((
                    pixel,
                    index,
                    forward.next_bits(),
                    forward.next_2d_bits(),
                    forward.next_4d_bits(),
                ));
            }
        }
        let mut backward = vzorek::sampler::Stream::from_pattern(pattern);
        for &(pixel, index, a, b, c) in values.iter().rev() {
            backward.start_pixel_sample(pixel, index);
            // Skip ahead by dimension keys: the pure pattern at (pixel, index, d).
            assert_eq!(pattern.sample_4d_bits(SampleKey::new(pixel, index, 3)), c);
            assert_eq!(pattern.sample_2d_bits(SampleKey::new(pixel, index, 1)), b);
            assert_eq!(backward.next_bits(), a);
        }
    }
    check(ZSobolPattern::new(16, 4).unwrap());
    check(ZSobolPattern::new(5, 4).unwrap());
    check(LatticePattern::new(16, 4).unwrap());
}

#[test]
fn extreme_pixels_indices_and_sample_counts_never_reach_one() {
    for spp in [1u32, 2, 3, 1 << 16, (1 << 16) + 1, 1 << 31, u32::MAX] {
        let mut zsobol = ZSobol::new(spp, u64::MAX).unwrap();
        let mut lattice = Lattice::new(spp, 0).unwrap();
        for pixel in [
            UVec2::ZERO,
            UVec2::new(u32::MAX, 0),
            UVec2::new(0, u32::MAX),
            UVec2::MAX,
        ] {
            for index in [0u32, 1, spp - 1, spp, u32::MAX] {
                for sampler in [&mut zsobol as &mut dyn Sampler, &mut lattice] {
                    sampler.start_pixel_sample(pixel, index);
                    let (a, b, c) = (sampler.next_1d(), sampler.next_2d(), sampler.next_4d());
                    for v in [a, b.x, b.y, c.x, c.y, c.z, c.w] {
                        assert!((0.0..1.0).contains(&v), "{v} spp {spp} {pixel} {index}");
                    }
                }
            }
        }
    }
    assert!(to_f32(u32::MAX) < 1.0);
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]

    /// Any samples per pixel, seed, tile size, pixel (up to u32::MAX), index and dimension:
    /// the constructors accept exactly spp ≥ 1 and tiles ≤ 16, and every value is the pure
    /// pattern's, below 1 as f32.
    #[test]
    fn any_key_of_the_new_samplers_is_a_pure_value_below_one(
        spp in proptest::prelude::any::<u32>(),
        seed in proptest::prelude::any::<u64>(),
        log2_tile in 0u32..24,
        x in proptest::prelude::any::<u32>(),
        y in proptest::prelude::any::<u32>(),
        index in proptest::prelude::any::<u32>(),
        dimension in proptest::prelude::any::<u32>(),
    ) {
        let key = SampleKey::new(UVec2::new(x, y), index, dimension);
        let zsobol = ZSobolPattern::with_log2_tile(spp, seed, log2_tile);
        let lattice = LatticePattern::new(spp, seed);
        proptest::prop_assert_eq!(zsobol.is_ok(), spp > 0 && log2_tile <= 16);
        proptest::prop_assert_eq!(lattice.is_ok(), spp > 0);
        if let (Ok(z), Ok(l)) = (zsobol, lattice) {
            for bits in [z.sample_4d_bits(key), l.sample_4d_bits(key)] {
                for v in bits.to_array() {
                    proptest::prop_assert!(to_f32(v) < 1.0);
                }
            }
            let mut stream = vzorek::sampler::Stream::from_pattern(z);
            stream.start_pixel_sample(key.pixel, key.index);
            proptest::prop_assert_eq!(stream.next_4d_bits(), z.sample_4d_bits(key.with_dimension(0)));
        }
    }
}

//! Distributions built from arbitrary weights (proptest) and every special sample value
//! through every sampling call: a sampled bin or cell has positive weight and the exact pmf,
//! reused fractions stay in [0, 1), inverses land where they claim, and no call panics.
#![cfg(feature = "alloc")]

mod support;

use glam::{UVec2, Vec2};
use proptest::prelude::*;
use support::{
    SPECIAL_F32, SPECIAL_U32, assert_density, assert_positive_density, assert_unit_interval,
    assert_unit_length, config, special_vec2s, special_vec3s,
};
use vzorek::distribution::{
    Discrete1D, Discrete2D, EnvMap, PiecewiseConstant1D, PiecewiseConstant2D,
};

/// Tables with zero bins at both ends and in the middle, a tiny weight next to a huge one,
/// and a single bin.
const TABLES: [&[f32]; 5] = [
    &[0.0, 1.0, 0.0, 2.0, 0.0],
    &[f32::MAX, f32::MAX],
    &[1.0e-30, f32::MAX, f32::from_bits(1), 0.0],
    &[3.0],
    &[0.0, 0.0, 0.0, 1.0],
];

fn special_bits_pairs() -> impl Iterator<Item = UVec2> {
    SPECIAL_U32
        .iter()
        .flat_map(|&x| SPECIAL_U32.iter().map(move |&y| UVec2::new(x, y)))
}

#[test]
fn discrete_1d_samples_only_positive_bins_for_every_special_input() {
    for weights in TABLES {
        let d = Discrete1D::from_weights(weights).unwrap();
        let samples = SPECIAL_U32
            .iter()
            .map(|&b| d.sample_bits(b))
            .chain(SPECIAL_F32.iter().map(|&f| d.sample(f)));
        for s in samples {
            assert!(weights[s.index] > 0.0, "{s:?} from {weights:?}");
            assert!(s.pmf > 0.0 && s.pmf == d.pmf(s.index));
            assert_unit_interval(s.reused, "reused");
        }
        for index in [0, 1, weights.len() - 1, weights.len(), usize::MAX] {
            for &within in &SPECIAL_F32 {
                let u = d.invert(index, within);
                assert_unit_interval(u, "invert");
                let hit = d.sample(u).index;
                assert!(weights[hit] > 0.0);
            }
            for &within in &SPECIAL_U32 {
                let hit = d.sample_bits(d.invert_bits(index, within)).index;
                if index < weights.len() && weights[index] > 0.0 {
                    assert_eq!(
                        hit, index,
                        "invert_bits({index}, {within:#x}) in {weights:?}"
                    );
                }
            }
            assert!(d.pmf(index).is_finite() && d.cdf(index).is_finite());
        }
    }
}

#[test]
fn discrete_2d_and_piecewise_accept_every_special_input() {
    let weights = [0.0, 1.0, 0.0, 2.0, 0.0, 0.0, 1.0e-30, f32::MAX, 0.0];
    let d = Discrete2D::from_weights(3, 3, &weights).unwrap();
    let p = PiecewiseConstant2D::from_values(3, 3, &weights).unwrap();
    let line = PiecewiseConstant1D::from_values(&weights).unwrap();
    let check_cell = |column: usize, row: usize, pmf: f32, reused: Vec2| {
        assert!(weights[row * 3 + column] > 0.0, "cell ({column}, {row})");
        assert!(pmf > 0.0 && pmf == d.pmf(column, row));
        assert_unit_interval(reused.x, "reused.x");
        assert_unit_interval(reused.y, "reused.y");
    };
    for bits in special_bits_pairs() {
        let s = d.sample_bits(bits);
        check_cell(s.column, s.row, s.pmf, s.reused);
        let s = d.sample_reusing_bits(bits.x);
        check_cell(s.column, s.row, s.pmf, s.reused);
        let (x, pdf) = p.sample_bits(bits);
        assert_unit_interval(x.x, "x");
        assert_unit_interval(x.y, "y");
        assert_positive_density(pdf, "piecewise 2D");
        let (x, pdf) = line.sample_bits(bits.x);
        assert_unit_interval(x, "x");
        assert_positive_density(pdf, "piecewise 1D");
    }
    for u in special_vec2s() {
        let s = d.sample(u);
        check_cell(s.column, s.row, s.pmf, s.reused);
        let s = d.sample_reusing(u.x);
        check_cell(s.column, s.row, s.pmf, s.reused);
        let (x, pdf) = p.sample(u);
        assert_positive_density(pdf, "piecewise 2D");
        assert_eq!(pdf, p.pdf(x));
        assert_density(p.pdf(u), "piecewise 2D pdf");
        let back = p.invert(u);
        assert_unit_interval(back.x, "invert.x");
        assert_unit_interval(back.y, "invert.y");
        let back = d.invert(usize::MAX, usize::MAX, u);
        assert_unit_interval(back.x, "invert.x");
        assert_unit_interval(back.y, "invert.y");
        let (x, pdf) = line.sample(u.x);
        assert_positive_density(pdf, "piecewise 1D");
        assert_eq!(pdf, line.pdf(x));
        assert_density(line.pdf(u.y), "piecewise 1D pdf");
        assert_unit_interval(line.invert(u.y), "piecewise 1D invert");
    }
}

#[test]
fn envmap_returns_unit_directions_with_positive_pdf_for_every_special_input() {
    let luminance = [0.0, 5.0, 0.0, 1.0, 1.0e-20, 0.0, 2.0, 0.0];
    let env = EnvMap::from_luminance(4, 2, &luminance).unwrap();
    let check = |direction: glam::Vec3, pdf: f32, pixel: UVec2| {
        assert_unit_length(direction, 1e-6, "direction");
        assert_positive_density(pdf, "envmap");
        assert!(
            luminance[pixel.y as usize * 4 + pixel.x as usize] > 0.0,
            "dark {pixel}"
        );
    };
    for bits in special_bits_pairs() {
        let s = env.sample_bits(bits);
        check(s.direction, s.pdf, s.pixel);
    }
    for u in special_vec2s() {
        let s = env.sample(u);
        check(s.direction, s.pdf, s.pixel);
    }
    for w in special_vec3s().step_by(if cfg!(miri) { 7 } else { 1 }) {
        assert_density(env.pdf(w), "envmap pdf");
        let back = env.invert(w);
        assert_unit_interval(back.x, "invert.x");
        assert_unit_interval(back.y, "invert.y");
        if let Some(pixel) = env.pixel(w) {
            assert!(pixel.x < 4 && pixel.y < 2, "pixel({w}) = {pixel}");
        }
    }
}

/// Weights a proptest draws: zeros, positives over many decades, and the extremes.
fn weight() -> impl Strategy<Value = f32> {
    prop_oneof![
        2 => Just(0.0f32),
        1 => Just(f32::MAX),
        1 => Just(f32::from_bits(1)),
        6 => (-120i32..120).prop_map(|e| libm::exp2f(e as f32 / 4.0)),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn discrete_1d_tiles_the_code_points_and_never_samples_a_zero_bin(
        weights in proptest::collection::vec(weight(), 1..if cfg!(miri) { 12 } else { 64 }),
        bits in proptest::collection::vec(any::<u32>(), if cfg!(miri) { 4 } else { 16 }),
    ) {
        prop_assume!(weights.iter().any(|&w| w > 0.0));
        let d = Discrete1D::from_weights(&weights).unwrap();
        let total: u64 = (0..weights.len()).map(|i| d.pmf_bits(i)).sum();
        prop_assert_eq!(total, 1u64 << 32);
        for (i, &w) in weights.iter().enumerate() {
            prop_assert_eq!(d.pmf_bits(i) > 0, w > 0.0, "bin {} of weight {}", i, w);
        }
        for b in bits {
            let s = d.sample_bits(b);
            prop_assert!(weights[s.index] > 0.0);
            prop_assert_eq!(s.pmf, d.pmf(s.index));
            let (index, reused) = d.sample_index_and_reused_bits(b);
            let back = d.invert_bits(index, reused);
            prop_assert!(back <= b && b - back <= 1, "{:#x} -> {:#x}", b, back);
        }
    }

    #[test]
    fn discrete_1d_constructors_reject_bad_weights_naming_the_first(
        mut weights in proptest::collection::vec(weight(), 1..16),
        bad in prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY), Just(-1.0f32), Just(-f32::from_bits(1))],
        at in any::<prop::sample::Index>(),
    ) {
        let at = at.index(weights.len());
        weights[at] = bad;
        match Discrete1D::from_weights(&weights) {
            Err(vzorek::Error::NonFinite { index, .. }) | Err(vzorek::Error::Negative { index, .. }) => {
                prop_assert_eq!(index, at)
            }
            other => prop_assert!(false, "{:?} for {:?}", other, weights),
        }
        let mut small = [0u32; 3];
        prop_assert!(Discrete1D::new_in(&weights, &mut small[..]).is_err());
    }

    #[test]
    fn piecewise_constant_1d_inverts_its_samples_within_1e6(
        values in proptest::collection::vec(prop_oneof![Just(0.0f32), 0.01f32..100.0], 1..32),
        u in any::<u32>(),
    ) {
        prop_assume!(values.iter().any(|&v| v > 0.0));
        let p = PiecewiseConstant1D::from_values(&values).unwrap();
        let (x, pdf) = p.sample_bits(u);
        prop_assert!(pdf > 0.0 && pdf == p.pdf(x));
        let (again, _) = p.sample_bits(p.invert_bits(x));
        prop_assert!((again - x).abs() <= 1e-6, "{} -> {}", x, again);
    }
}

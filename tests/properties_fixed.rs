//! Properties of the fixed-point conversions and the random number generator, for any input.

mod support;

use proptest::prelude::*;
use support::{SPECIAL_F32, SPECIAL_U32, any_f32, any_u32, assert_unit_interval, config};
use vzorek::fixed::{
    clamp_unit, clamp_unit_f64, clamp_unit_vec2, from_f32, from_f64, scale_to_range, to_f32, to_f64,
};
use vzorek::rng::{Pcg32, RandomBits};

#[test]
fn clamp_unit_maps_every_special_float_into_the_unit_interval() {
    for &u in &SPECIAL_F32 {
        assert_unit_interval(clamp_unit(u), "clamp_unit");
        let wide = clamp_unit_f64(f64::from(u));
        assert!(
            (0.0..1.0).contains(&wide) && wide.to_bits() >> 63 == 0,
            "{u} -> {wide}"
        );
        let v = clamp_unit_vec2(glam::Vec2::new(u, -u));
        assert_unit_interval(v.x, "clamp_unit_vec2.x");
        assert_unit_interval(v.y, "clamp_unit_vec2.y");
        assert_unit_interval(to_f32(from_f32(u)), "to_f32(from_f32)");
        assert!(to_f64(from_f64(f64::from(u))) < 1.0);
    }
}

#[test]
fn to_f32_and_scale_to_range_stay_in_range_for_every_special_u32() {
    for &x in &SPECIAL_U32 {
        assert_unit_interval(to_f32(x), "to_f32");
        assert!((0.0..1.0).contains(&to_f64(x)));
        assert_eq!(from_f64(to_f64(x)), x, "from_f64(to_f64({x:#x}))");
        for &n in &SPECIAL_U32 {
            if n > 0 {
                assert!(scale_to_range(x, n) < n, "scale_to_range({x:#x}, {n})");
            }
        }
    }
}

#[test]
fn next_below_is_below_its_bound_for_every_special_bound() {
    let mut rng = Pcg32::new(7, 11);
    for &n in &SPECIAL_U32 {
        for _ in 0..support::count(1024) {
            let k = rng.next_below(n);
            assert!(k < n.max(1), "next_below({n}) = {k}");
        }
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn clamp_unit_is_the_identity_inside_and_lands_inside_otherwise(u in any_f32()) {
        let c = clamp_unit(u);
        assert_unit_interval(c, "clamp_unit");
        if (0.0..vzorek::ONE_MINUS_EPSILON).contains(&u) {
            prop_assert_eq!(c.to_bits(), u.abs().to_bits());
        }
    }

    #[test]
    fn from_f32_inverts_to_f32_on_every_24_bit_code(x in any_u32()) {
        prop_assert_eq!(from_f32(to_f32(x)), x & !0xff);
        prop_assert_eq!(from_f64(to_f64(x)), x);
    }

    #[test]
    fn to_f32_of_from_f32_is_within_one_code_below_the_clamped_input(u in any_f32()) {
        let back = to_f32(from_f32(u));
        let clamped = clamp_unit(u);
        prop_assert!(back <= clamped && clamped - back < 1.0 / 16_777_216.0);
    }

    #[test]
    fn scale_to_range_is_below_n_and_monotone(x in any_u32(), n in 1u32..) {
        let k = scale_to_range(x, n);
        prop_assert!(k < n);
        if x < u32::MAX {
            prop_assert!(scale_to_range(x + 1, n) >= k);
        }
    }

    #[test]
    fn pcg32_floats_are_in_the_unit_interval_for_any_seed_and_stream(
        seed in any::<u64>(),
        stream in any::<u64>(),
        n in any_u32(),
    ) {
        let mut rng = Pcg32::new(seed, stream);
        for _ in 0..16 {
            assert_unit_interval(rng.next_f32(), "next_f32");
            let wide = rng.next_f64();
            prop_assert!((0.0..1.0).contains(&wide));
            assert_unit_interval(rng.next_unit_f32(), "next_unit_f32");
            prop_assert!(rng.next_below(n) < n.max(1));
        }
    }

    #[test]
    fn pcg32_advance_then_back_returns_to_the_same_state(
        seed in any::<u64>(),
        stream in any::<u64>(),
        delta in any::<u64>(),
    ) {
        let start = Pcg32::new(seed, stream);
        let mut rng = start;
        rng.advance(delta);
        rng.advance(delta.wrapping_neg());
        prop_assert_eq!(rng, start);
    }
}

//! Exhaustive check of the fixed-point → f32 view over all 2³² inputs.
//!
//! Runs in a few seconds in release mode (the README's test command uses `--release`).

use vzorek::ONE_MINUS_EPSILON;
use vzorek::fixed::{from_f32, to_f32};

#[test]
fn to_f32_is_below_one_exact_and_monotone_for_every_u32() {
    let mut previous = -1.0f32;
    let mut x: u32 = 0;
    loop {
        let f = to_f32(x);
        // Exact: the value is (x >> 8) / 2^24, which f32 holds without rounding.
        assert_eq!((f * 16_777_216.0) as u32, x >> 8, "inexact at {x:#x}");
        assert!(f < 1.0, "to_f32({x:#x}) = {f}");
        assert!(f >= previous, "not monotone at {x:#x}");
        previous = f;
        if x & 0xFF == 0 {
            assert_eq!(from_f32(f), x, "round trip at {x:#x}");
        }
        if x == u32::MAX {
            break;
        }
        x += 1;
    }
    assert_eq!(previous, ONE_MINUS_EPSILON);
}

/// `clamp_unit` over every `f32` bit pattern: `u` itself on `[0, ONE_MINUS_EPSILON]` (with
/// `−0` as `+0`), `ONE_MINUS_EPSILON` above it and for `+∞`, `+0` below it and for every NaN.
#[test]
fn clamp_unit_is_the_specified_clamp_for_every_f32() {
    use vzorek::fixed::clamp_unit;
    let mut bits: u32 = 0;
    loop {
        let u = f32::from_bits(bits);
        let expected = if u.is_nan() || u <= 0.0 {
            0.0f32
        } else if u >= ONE_MINUS_EPSILON {
            ONE_MINUS_EPSILON
        } else {
            u
        };
        assert_eq!(clamp_unit(u).to_bits(), expected.to_bits(), "{bits:#x}");
        if bits == u32::MAX {
            break;
        }
        bits += 1;
    }
}

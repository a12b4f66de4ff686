//! Fixed point: `from_f32` inverts `to_f32` exactly on the codes it resolves, `clamp_unit`
//! lands in [0, 1) for every float, and `scale_to_range` stays below its bound.
#![no_main]

use arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;
use vzorek::fixed::{
    clamp_unit, clamp_unit_f64, from_f32, from_f64, scale_to_range, to_f32, to_f64,
};
use vzorek_fuzz::{any_f32, any_u32, assert_unit_interval};

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let (Ok(x), Ok(f), Ok(n)) = (any_u32(&mut u), any_f32(&mut u), any_u32(&mut u)) else {
        return;
    };

    // Forward map: always below 1, exact, and inverted by from_f32 up to the 8 dropped bits.
    let view = to_f32(x);
    assert_unit_interval(view, "to_f32", &x);
    assert_eq!(from_f32(view), x & !0xff, "from_f32(to_f32({x:#x}))");
    let wide = to_f64(x);
    assert!((0.0..1.0).contains(&wide), "to_f64({x:#x}) = {wide}");
    assert_eq!(from_f64(wide), x, "from_f64(to_f64({x:#x}))");

    // Any float: clamped into [0, 1), never −0; the fixed-point code maps back to a float
    // no larger than the clamped one and within one f32 code point of 2^-24.
    let clamped = clamp_unit(f);
    assert_unit_interval(clamped, "clamp_unit", &f);
    let code = from_f32(f);
    let back = to_f32(code);
    assert!(
        back <= clamped && clamped - back < 1.0 / 16_777_216.0,
        "to_f32(from_f32({f})) = {back}, clamp_unit = {clamped}"
    );
    if (0.0..1.0).contains(&f) {
        assert_eq!(clamped, f, "clamp_unit changed {f} inside [0, 1)");
    }
    let clamped_wide = clamp_unit_f64(f64::from(f));
    assert!((0.0..1.0).contains(&clamped_wide) && clamped_wide.to_bits() >> 63 == 0);

    // scale_to_range: below n for every n ≥ 1, monotone in x.
    if n > 0 {
        let scaled = scale_to_range(x, n);
        assert!(scaled < n, "scale_to_range({x:#x}, {n}) = {scaled}");
        if x < u32::MAX {
            assert!(scale_to_range(x + 1, n) >= scaled);
        }
    } else {
        assert_eq!(scale_to_range(x, 0), 0);
    }
});

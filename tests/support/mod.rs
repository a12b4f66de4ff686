//! Shared inputs for the property tests and the special-value sweeps (`tests/properties_*.rs`).
#![allow(dead_code)]

use glam::{Vec2, Vec3};
use proptest::prelude::*;
use proptest::test_runner::Config;

/// The special floats every sampling function must accept: ±0, the smallest and largest
/// subnormals (both signs), the smallest normal, 1 − ε, 1, 1 + ε, NaN (both signs, and a
/// signalling payload), ±inf, ±f32::MAX, and a few ordinary values outside [0, 1).
pub const SPECIAL_F32: [f32; 20] = [
    0.0,
    -0.0,
    f32::from_bits(1),
    -f32::from_bits(1),
    f32::from_bits(0x007f_ffff),
    f32::MIN_POSITIVE,
    f32::EPSILON,
    0.5,
    vzorek::ONE_MINUS_EPSILON,
    1.0,
    1.0 + f32::EPSILON,
    2.0,
    -1.0,
    f32::NAN,
    -f32::NAN,
    f32::from_bits(0x7f80_0001),
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    f32::MIN,
];

/// The special u32s: the ends of the fixed-point domain, its middle, and their neighbours.
pub const SPECIAL_U32: [u32; 8] = [
    0,
    1,
    2,
    0x7fff_ffff,
    0x8000_0000,
    0xffff_ff00,
    u32::MAX - 1,
    u32::MAX,
];

/// Every pair of special floats, as the 2D sample a warp or 2D distribution receives.
pub fn special_vec2s() -> impl Iterator<Item = Vec2> {
    SPECIAL_F32
        .iter()
        .flat_map(|&x| SPECIAL_F32.iter().map(move |&y| Vec2::new(x, y)))
}

/// Directions a caller may pass to a pdf or an inverse: the axes, the diagonals, unnormalised
/// and degenerate vectors (zero, tiny, huge), and vectors with NaN or infinite components.
pub fn special_vec3s() -> impl Iterator<Item = Vec3> {
    let components = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.5,
        f32::from_bits(1),
        1e-30,
        1e30,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
    ];
    components.into_iter().flat_map(move |x| {
        components
            .into_iter()
            .flat_map(move |y| components.into_iter().map(move |z| Vec3::new(x, y, z)))
    })
}

/// Any f32: special values a quarter of the time, otherwise any bit pattern or a value in
/// [0, 1).
pub fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        1 => proptest::sample::select(&SPECIAL_F32[..]),
        1 => any::<u32>().prop_map(vzorek::fixed::to_f32),
        2 => any::<u32>().prop_map(f32::from_bits),
    ]
}

/// Any u32, special values a quarter of the time.
pub fn any_u32() -> impl Strategy<Value = u32> {
    prop_oneof![
        1 => proptest::sample::select(&SPECIAL_U32[..]),
        3 => any::<u32>(),
    ]
}

/// Any pair of [`any_f32`].
pub fn any_vec2() -> impl Strategy<Value = Vec2> {
    (any_f32(), any_f32()).prop_map(|(x, y)| Vec2::new(x, y))
}

/// A sample in [0, 1)² made of exact fixed-point views.
pub fn unit_vec2() -> impl Strategy<Value = Vec2> {
    (any::<u32>(), any::<u32>())
        .prop_map(|(x, y)| Vec2::new(vzorek::fixed::to_f32(x), vzorek::fixed::to_f32(y)))
}

/// Proptest's configuration: 2048 cases on the host, 4 under Miri (which interprets every
/// instruction, about 10^5 times slower), a fixed seed so that CI runs are reproducible
/// (`PROPTEST_RNG_SEED` overrides it for exploration), and no failure files (Miri forbids
/// file access; a failing case is printed, and goes into `tests/regressions.rs` by hand).
pub fn config() -> Config {
    let seed = std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x7a0e_2e4b);
    Config {
        cases: if cfg!(miri) { 4 } else { 2048 },
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

/// `n` on the host, `n / 1024` (at least 4) under Miri.
pub fn count(n: usize) -> usize {
    if cfg!(miri) { (n / 1024).max(4) } else { n }
}

/// Panics unless `x` is in [0, 1) and not −0.
#[track_caller]
pub fn assert_unit_interval(x: f32, what: &str) {
    assert!(
        (0.0..1.0).contains(&x) && x.to_bits() >> 31 == 0,
        "{what} = {x} ({:#010x}) is not in [0, 1)",
        x.to_bits()
    );
}

/// Panics unless `pdf` is finite and strictly positive.
#[track_caller]
pub fn assert_positive_density(pdf: f32, what: &str) {
    assert!(
        pdf.is_finite() && pdf > 0.0,
        "{what} = {pdf} is not a positive finite density"
    );
}

/// Panics unless `pdf` is finite and not negative.
#[track_caller]
pub fn assert_density(pdf: f32, what: &str) {
    assert!(
        pdf.is_finite() && pdf >= 0.0,
        "{what} = {pdf} is not a finite density ≥ 0"
    );
}

/// Panics unless `v` is finite and of unit length within `tolerance`.
#[track_caller]
pub fn assert_unit_length(v: Vec3, tolerance: f32, what: &str) {
    assert!(v.is_finite(), "{what} = {v} is not finite");
    let error = (v.length() - 1.0).abs();
    assert!(
        error <= tolerance,
        "|{what}| − 1 = {error} > {tolerance} (v = {v})"
    );
}

/// Distance between two points of [0, 1) on the circle (so 0.9999999 and 0 are neighbours).
pub fn periodic_distance(a: f32, b: f32) -> f32 {
    let d = (a - b).abs();
    d.min(1.0 - d)
}

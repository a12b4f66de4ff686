//! Shared input generators and invariant checks for vzorek's fuzz targets.
//!
//! Every target decodes its bytes with [`arbitrary::Unstructured`]. Raw `f32` bit patterns
//! reach NaN, ±inf, subnormals and ±0 only rarely, so [`any_f32`] mixes the special values
//! in on purpose (about one draw in four) and otherwise uses the raw bits or a value inside
//! [0, 1], where the interesting structure of every sampling routine lies.

use arbitrary::{Result, Unstructured};
use glam::{Vec2, Vec3};

/// The special floats every sampling function must accept: signed zeros, subnormals,
/// the neighbours of 1, NaN (both signs, quiet and signalling payloads), ±inf, and extremes.
pub const SPECIAL_F32: [f32; 20] = [
    0.0,
    -0.0,
    f32::from_bits(1),
    -f32::from_bits(1),
    f32::from_bits(0x007f_ffff),
    f32::MIN_POSITIVE,
    vzorek::ONE_MINUS_EPSILON,
    1.0,
    1.0 + f32::EPSILON,
    0.5,
    -1.0,
    2.0,
    f32::NAN,
    -f32::NAN,
    f32::from_bits(0x7f80_0001),
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    f32::MIN,
    f32::EPSILON,
];

/// The special u32s: the ends of the fixed-point domain and their neighbours.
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

/// A float that is special a quarter of the time, in [0, 1] a quarter of the time, and
/// any bit pattern otherwise.
pub fn any_f32(u: &mut Unstructured) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 => SPECIAL_F32[u.choose_index(SPECIAL_F32.len())?],
        1 => vzorek::fixed::to_f32(u.arbitrary()?),
        _ => f32::from_bits(u.arbitrary()?),
    })
}

/// A u32 that is special a quarter of the time and any value otherwise.
pub fn any_u32(u: &mut Unstructured) -> Result<u32> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 => SPECIAL_U32[u.choose_index(SPECIAL_U32.len())?],
        _ => u.arbitrary()?,
    })
}

/// A pair of [`any_f32`].
pub fn any_vec2(u: &mut Unstructured) -> Result<Vec2> {
    Ok(Vec2::new(any_f32(u)?, any_f32(u)?))
}

/// A triple of [`any_f32`].
pub fn any_vec3(u: &mut Unstructured) -> Result<Vec3> {
    Ok(Vec3::new(any_f32(u)?, any_f32(u)?, any_f32(u)?))
}

/// A sample in [0, 1)² that a well-behaved caller would pass: both coordinates are
/// exact fixed-point views, so round trips can be checked against them.
pub fn unit_vec2(u: &mut Unstructured) -> Result<Vec2> {
    Ok(Vec2::new(
        vzorek::fixed::to_f32(u.arbitrary()?),
        vzorek::fixed::to_f32(u.arbitrary()?),
    ))
}

/// Panics unless `x` is finite, naming `what` and the input that produced it.
#[track_caller]
pub fn assert_finite(x: f32, what: &str, input: &dyn core::fmt::Debug) {
    assert!(x.is_finite(), "{what} = {x} is not finite for {input:?}");
}

/// Panics unless every component of `v` is finite.
#[track_caller]
pub fn assert_finite_vec3(v: Vec3, what: &str, input: &dyn core::fmt::Debug) {
    assert!(v.is_finite(), "{what} = {v} is not finite for {input:?}");
}

/// Panics unless `x` lies in [0, 1) (and is not −0, which some callers' bit tricks mishandle).
#[track_caller]
pub fn assert_unit_interval(x: f32, what: &str, input: &dyn core::fmt::Debug) {
    assert!(
        (0.0..1.0).contains(&x) && x.to_bits() >> 31 == 0,
        "{what} = {x} ({:#010x}) is not in [0, 1) for {input:?}",
        x.to_bits()
    );
}

/// Panics unless `v` has unit length within `tolerance`.
#[track_caller]
pub fn assert_unit_length(v: Vec3, tolerance: f32, what: &str, input: &dyn core::fmt::Debug) {
    assert_finite_vec3(v, what, input);
    let error = (v.length() - 1.0).abs();
    assert!(
        error <= tolerance,
        "|{what}| − 1 = {error} > {tolerance} (v = {v}) for {input:?}"
    );
}

/// Panics unless `pdf` is a finite, strictly positive density.
#[track_caller]
pub fn assert_positive_density(pdf: f32, what: &str, input: &dyn core::fmt::Debug) {
    assert!(
        pdf.is_finite() && pdf > 0.0,
        "{what} = {pdf} is not a positive finite density for {input:?}"
    );
}

/// Distance on the unit circle between two points of [0, 1): |a − b| modulo 1, so that
/// 0.9999999 and 0 count as neighbours (the seam of an angular coordinate).
pub fn periodic_distance(a: f32, b: f32) -> f32 {
    let d = (a - b).abs();
    d.min(1.0 - d)
}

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

/// A weight for a distribution's constructor: mostly positive values spread over many
/// decades (and exact zeros), sometimes the values a constructor must reject (NaN, ±inf,
/// negative) or must survive (−0, subnormal, `f32::MAX`, whose sums overflow `f32`).
pub fn any_weight(u: &mut Unstructured) -> Result<f32> {
    const SPECIAL_WEIGHTS: [f32; 12] = [
        0.0,
        -0.0,
        f32::from_bits(1),
        f32::MIN_POSITIVE,
        1.0e-30,
        1.0,
        1.0e30,
        f32::MAX,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        -1.0,
    ];
    Ok(match u.int_in_range(0u8..=15)? {
        0..=1 => SPECIAL_WEIGHTS[u.choose_index(SPECIAL_WEIGHTS.len())?],
        2..=4 => 0.0,
        5 => f32::from_bits(u.arbitrary()?),
        // 2^(e/8) for e in −128 ..= 127: sixteen decades either side of 1, always positive.
        _ => libm::exp2f(f32::from(u.arbitrary::<i8>()?) / 8.0),
    })
}

/// Up to `max_len` weights from [`any_weight`] (possibly none).
pub fn any_weights(u: &mut Unstructured, max_len: usize) -> Result<Vec<f32>> {
    let len = u.int_in_range(0..=max_len)?;
    (0..len).map(|_| any_weight(u)).collect()
}

/// The verdict a distribution constructor owes `weights`, by the documented rules: the index
/// and value of the first weight that is NaN, infinite or negative; or that none is positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WeightVerdict {
    /// No weights.
    Empty,
    /// `weights[index]` is NaN or infinite.
    NonFinite(usize),
    /// `weights[index]` is negative.
    Negative(usize),
    /// All weights are zero.
    ZeroTotal,
    /// Valid.
    Valid,
}

/// What the constructors must say about `weights` (before any capacity check).
pub fn weight_verdict(weights: &[f32]) -> WeightVerdict {
    if weights.is_empty() {
        return WeightVerdict::Empty;
    }
    for (index, &w) in weights.iter().enumerate() {
        if !w.is_finite() {
            return WeightVerdict::NonFinite(index);
        }
        if w < 0.0 {
            return WeightVerdict::Negative(index);
        }
    }
    if weights.iter().any(|&w| w > 0.0) {
        WeightVerdict::Valid
    } else {
        WeightVerdict::ZeroTotal
    }
}

/// Panics unless `error` is the one `verdict` calls for (same variant, index and value bits).
#[track_caller]
pub fn assert_error_matches(error: &vzorek::Error, verdict: WeightVerdict, weights: &[f32]) {
    use vzorek::Error;
    let ok = match (verdict, error) {
        (WeightVerdict::Empty, Error::Empty { .. }) => true,
        (WeightVerdict::ZeroTotal, Error::ZeroTotal { .. }) => true,
        (WeightVerdict::NonFinite(i), Error::NonFinite { index, value, .. })
        | (WeightVerdict::Negative(i), Error::Negative { index, value, .. }) => {
            *index == i && value.to_bits() == weights[i].to_bits()
        }
        _ => false,
    };
    assert!(ok, "error {error:?} where {verdict:?} was due");
}

/// A warp from the unit square to directions, with its density and inverse, and what the
/// round trip can promise where.
pub struct DirectionWarp<'a> {
    /// The warp's name, for messages.
    pub name: &'static str,
    /// `sample_X(u)`.
    pub sample: &'a dyn Fn(Vec2) -> Vec3,
    /// `pdf_X(w)`, per unit solid angle.
    pub pdf: &'a dyn Fn(Vec3) -> f32,
    /// `invert_X(w)`.
    pub invert: &'a dyn Fn(Vec3) -> Vec2,
    /// Whether a sampled direction is inside the warp's domain (hemisphere, cap, sphere).
    pub in_domain: &'a dyn Fn(Vec3) -> bool,
    /// Whether `invert(sample(u)) ≈ u` is promised at `u` (false at the seams and poles,
    /// where the map is not one-to-one or the inverse is ill-conditioned).
    pub invertible_at: &'a dyn Fn(Vec2) -> bool,
    /// Which coordinates of `u` are angles, compared modulo 1.
    pub periodic: [bool; 2],
}

/// The documented round-trip tolerance of the warps, in `u` and in direction space.
pub const WARP_ROUND_TRIP_TOLERANCE: f32 = 1.0e-5;

/// Checks one warp on three inputs: `any_u` (any floats: the result must be a unit direction
/// in the domain with a positive pdf, and its inverse in [0, 1)²), `unit_u` (a point of
/// [0, 1)²: the round trips), and `any_w` (any vector: pdf finite ≥ 0, inverse in [0, 1)²).
pub fn check_direction_warp(warp: &DirectionWarp, any_u: Vec2, unit_u: Vec2, any_w: Vec3) {
    let name = warp.name;
    let w = (warp.sample)(any_u);
    assert_unit_length(w, 2.0e-6, name, &any_u);
    assert!(
        (warp.in_domain)(w),
        "{name}({any_u}) = {w} is outside the domain"
    );
    assert_positive_density((warp.pdf)(w), name, &(any_u, w));
    let back = (warp.invert)(w);
    assert_unit_interval(back.x, name, &w);
    assert_unit_interval(back.y, name, &w);

    // Near a seam or pole the forward map itself is ill-conditioned (an f32 u near 1 is
    // only resolved to 2⁻²⁴), so both round trips are promised away from them only.
    let w = (warp.sample)(unit_u);
    let back = (warp.invert)(w);
    if (warp.invertible_at)(unit_u) {
        let again = (warp.sample)(back);
        let distance = (again - w).length();
        assert!(
            distance <= WARP_ROUND_TRIP_TOLERANCE,
            "{name}: sample(invert(sample({unit_u}))) = {again} is {distance} from {w} (u' = {back})"
        );
        for axis in 0..2 {
            let error = if warp.periodic[axis] {
                periodic_distance(back[axis], unit_u[axis])
            } else {
                (back[axis] - unit_u[axis]).abs()
            };
            assert!(
                error <= WARP_ROUND_TRIP_TOLERANCE,
                "{name}: invert(sample({unit_u})) = {back}, off by {error} in u[{axis}]"
            );
        }
    }

    let density = (warp.pdf)(any_w);
    assert!(
        density.is_finite() && density >= 0.0,
        "{name} pdf({any_w}) = {density}"
    );
    let back = (warp.invert)(any_w);
    assert_unit_interval(back.x, name, &any_w);
    assert_unit_interval(back.y, name, &any_w);
}

/// A direction-like vector: a quarter of the time any three floats, otherwise a unit vector
/// (from two angles), sometimes scaled, sometimes mirrored below the horizon.
pub fn any_direction(u: &mut Unstructured) -> Result<Vec3> {
    if u.int_in_range(0u8..=3)? == 0 {
        return any_vec3(u);
    }
    let (a, b) = (
        vzorek::fixed::to_f32(u.arbitrary()?),
        vzorek::fixed::to_f32(u.arbitrary()?),
    );
    let z = 1.0 - 2.0 * a;
    let r = libm::sqrtf((1.0 - z * z).max(0.0));
    let (s, c) = libm::sincosf(core::f32::consts::TAU * b);
    let w = Vec3::new(r * c, r * s, z);
    Ok(match u.int_in_range(0u8..=3)? {
        0 => w * any_f32(u)?,
        _ => w,
    })
}

/// One warp of the 1D analytic family as the fuzz targets walk it: the trio as functions of
/// three parameters `p = [a, b, c]` (each warp uses the first [`LineWarp::parameters`] of
/// them, in its own arrangement) and the argument.
pub struct LineWarp {
    /// The warp's name, for messages.
    pub name: &'static str,
    /// How many of the three parameters it reads (0: none, so every case is sensible).
    pub parameters: usize,
    /// `sample_X(p…, u)`.
    pub sample: fn(&[f32; 3], f32) -> f32,
    /// `pdf_X(p…, x)`.
    pub pdf: fn(&[f32; 3], f32) -> f32,
    /// `invert_X(p…, x)`.
    pub invert: fn(&[f32; 3], f32) -> f32,
}

/// The 1D analytic warps, one line each (a new 1D warp is a new line here).
pub const LINE_WARPS: [LineWarp; 9] = {
    use vzorek::warp::*;
    [
        LineWarp {
            name: "linear",
            parameters: 2,
            sample: |p, u| sample_linear(p[0], p[1], u),
            pdf: |p, x| pdf_linear(p[0], p[1], x),
            invert: |p, x| invert_linear(p[0], p[1], x),
        },
        LineWarp {
            name: "tent",
            parameters: 1,
            sample: |p, u| sample_tent(p[0], u),
            pdf: |p, x| pdf_tent(p[0], x),
            invert: |p, x| invert_tent(p[0], x),
        },
        LineWarp {
            name: "exponential",
            parameters: 1,
            sample: |p, u| sample_exponential(p[0], u),
            pdf: |p, x| pdf_exponential(p[0], x),
            invert: |p, x| invert_exponential(p[0], x),
        },
        LineWarp {
            name: "trimmed exponential",
            parameters: 2,
            sample: |p, u| sample_trimmed_exponential(p[0], p[1], u),
            pdf: |p, x| pdf_trimmed_exponential(p[0], p[1], x),
            invert: |p, x| invert_trimmed_exponential(p[0], p[1], x),
        },
        // A sensible σ and mean in [0.1, 10] keep the f32 spacing of x below σ·10⁻⁵.
        LineWarp {
            name: "normal",
            parameters: 2,
            sample: |p, u| sample_normal(p[0], p[1], u),
            pdf: |p, x| pdf_normal(p[0], p[1], x),
            invert: |p, x| invert_normal(p[0], p[1], x),
        },
        LineWarp {
            name: "logistic",
            parameters: 1,
            sample: |p, u| sample_logistic(p[0], u),
            pdf: |p, x| pdf_logistic(p[0], x),
            invert: |p, x| invert_logistic(p[0], x),
        },
        // Scale a on [−b, c].
        LineWarp {
            name: "trimmed logistic",
            parameters: 3,
            sample: |p, u| sample_trimmed_logistic(p[0], -p[1], p[2], u),
            pdf: |p, x| pdf_trimmed_logistic(p[0], -p[1], p[2], x),
            invert: |p, x| invert_trimmed_logistic(p[0], -p[1], p[2], x),
        },
        // On [−a, b].
        LineWarp {
            name: "smoothstep",
            parameters: 2,
            sample: |p, u| sample_smoothstep(-p[0], p[1], u),
            pdf: |p, x| pdf_smoothstep(-p[0], p[1], x),
            invert: |p, x| invert_smoothstep(-p[0], p[1], x),
        },
        LineWarp {
            name: "visible wavelength",
            parameters: 0,
            sample: |_, u| sample_visible_wavelength(u),
            pdf: |_, x| pdf_visible_wavelength(x),
            invert: |_, x| invert_visible_wavelength(x),
        },
    ]
};

/// Checks one [`LineWarp`] at parameters `p`: `any_u` (any float) gives a finite sample with
/// a positive finite pdf and an inverse in [0, 1); `any_x` (any float) a finite pdf ≥ 0 and
/// an inverse in [0, 1); and when the parameters are `sensible` (or the warp takes none) and
/// `unit_u` is 10⁻⁴ away from the ends, `invert(sample(unit_u)) ≈ unit_u`.
pub fn check_line_warp(
    warp: &LineWarp,
    p: &[f32; 3],
    sensible: bool,
    any_u: f32,
    unit_u: f32,
    any_x: f32,
) {
    let name = warp.name;
    let x = (warp.sample)(p, any_u);
    assert!(x.is_finite(), "{name} {p:?} ({any_u}) = {x}");
    assert_positive_density((warp.pdf)(p, x), name, &(p, any_u, x));
    assert_unit_interval((warp.invert)(p, x), name, &(p, x));
    let density = (warp.pdf)(p, any_x);
    assert!(
        density.is_finite() && density >= 0.0,
        "{name} {p:?} pdf({any_x}) = {density}"
    );
    assert_unit_interval((warp.invert)(p, any_x), name, &(p, any_x));
    if (sensible || warp.parameters == 0) && (1.0e-4..=1.0 - 1.0e-4).contains(&unit_u) {
        let back = (warp.invert)(p, (warp.sample)(p, unit_u));
        assert!(
            (back - unit_u).abs() <= WARP_ROUND_TRIP_TOLERANCE,
            "{name} {p:?}: invert(sample({unit_u})) = {back}"
        );
    }
}

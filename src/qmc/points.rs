//! Van der Corput, Halton and Hammersley points.
//!
//! * Van der Corput: `Φ₂(i)`, the base-2 radical inverse.
//! * Halton (sequence, any prefix length): `x_i = (Φ₂(i), Φ₃(i), Φ₅(i), …)`, dimension `k`
//!   in base `PRIMES[k]`.
//! * Hammersley (a set of a known size `N`): `x_i = (i/N, Φ₂(i), Φ₃(i), …)`.
//!
//! Every coordinate is a 0.32 fraction first, so its `f32` view is `< 1`; in particular
//! `i/N` is `⌊i·2³²/N⌋` in integers, where `i as f32 / N as f32` rounds to 1.0 for large `N`.

use super::primes::{PRIME_COUNT, PRIMES};
use super::radical_inverse::{radical_inverse, radical_inverse_dispatch};
use crate::fixed::to_f32;

/// The van der Corput sequence, `⌊Φ₂(index)·2³²⌋`: the bits of `index` mirrored around the
/// radix point (a bit reversal of its low 32 bits).
///
/// ```
/// use vzorek::qmc::van_der_corput;
/// assert_eq!(van_der_corput(1), 0x8000_0000); // 0.1₂
/// assert_eq!(van_der_corput(6), 0x6000_0000); // 0.011₂
/// ```
#[inline]
pub const fn van_der_corput(index: u64) -> u32 {
    (index as u32).reverse_bits()
}

/// [`van_der_corput`] as an `f32` in `[0, 1)`.
///
/// ```
/// assert_eq!(vzorek::qmc::van_der_corput_f32(3), 0.75);
/// ```
#[inline]
pub const fn van_der_corput_f32(index: u64) -> f32 {
    to_f32(van_der_corput(index))
}

/// The base of Halton dimension `dimension`: `PRIMES[dimension mod 1024]`.
///
/// Dimensions from 1024 on reuse the bases cyclically (so this never panics); such high
/// dimensions call for padding or scrambling anyway.
///
/// ```
/// use vzorek::qmc::halton_base;
/// assert_eq!(halton_base(0), 2);
/// assert_eq!(halton_base(2), 5);
/// assert_eq!(halton_base(1024), 2);
/// ```
#[inline]
pub const fn halton_base(dimension: usize) -> u32 {
    PRIMES[dimension % PRIME_COUNT]
}

/// Coordinate `dimension` of Halton point `index` as a 0.32 fraction:
/// `radical_inverse(halton_base(dimension), index)`.
///
/// ```
/// use vzorek::qmc::halton_fixed;
/// assert_eq!(halton_fixed(1, 1), 0x5555_5555); // ⌊2³²/3⌋
/// ```
#[inline]
pub fn halton_fixed(dimension: usize, index: u64) -> u32 {
    radical_inverse(halton_base(dimension), index)
}

/// Coordinate `dimension` of Halton point `index`, `Φ_{p_k}(index)` with `p_k = PRIMES[k]`,
/// as an `f32` in `[0, 1)`.
///
/// ```
/// use vzorek::qmc::halton_f32;
/// assert_eq!(halton_f32(0, 1), 0.5);
/// assert!((halton_f32(1, 3) - 1.0 / 9.0).abs() < 1e-7); // 0.01₃
/// assert!(halton_f32(1023, u64::MAX) < 1.0);
/// ```
#[inline]
pub fn halton_f32(dimension: usize, index: u64) -> f32 {
    to_f32(halton_fixed(dimension, index))
}

/// The `D`-dimensional Halton point `index` as 0.32 fractions: coordinate `k` in base
/// `PRIMES[k]`.
///
/// ```
/// let p = vzorek::qmc::halton_point_fixed::<3>(1);
/// assert_eq!(p, [0x8000_0000, 0x5555_5555, 0x3333_3333]);
/// ```
#[inline]
pub fn halton_point_fixed<const D: usize>(index: u64) -> [u32; D] {
    core::array::from_fn(|dimension| radical_inverse_dispatch(halton_base(dimension), index))
}

/// The `D`-dimensional Halton point `index`, `(Φ₂(i), Φ₃(i), Φ₅(i), …)`, every coordinate in
/// `[0, 1)`. With `D` known at compile time, each coordinate's base is a constant and its
/// radical inverse divides by multiplication.
///
/// ```
/// let p = vzorek::qmc::halton::<2>(3);
/// assert_eq!(p[0], 0.75);
/// assert!((p[1] - 1.0 / 9.0).abs() < 1e-7);
/// ```
#[inline]
pub fn halton<const D: usize>(index: u64) -> [f32; D] {
    halton_point_fixed::<D>(index).map(to_f32)
}

/// The first Hammersley coordinate `i/N` as a 0.32 fraction, `⌊(i mod N)·2³²/N⌋` (< 2³²);
/// 0 for `N = 0`.
///
/// ```
/// use vzorek::qmc::hammersley_first_fixed;
/// assert_eq!(hammersley_first_fixed(1, 4), 0x4000_0000);
/// assert_eq!(hammersley_first_fixed(u32::MAX - 1, u32::MAX), u32::MAX - 1);
/// ```
#[inline]
pub const fn hammersley_first_fixed(index: u32, count: u32) -> u32 {
    if count == 0 {
        return 0;
    }
    let index = index % count;
    (((index as u64) << 32) / count as u64) as u32
}

/// Point `index` of the 2D Hammersley set of `count` points: `(i/N, Φ₂(i))`, both `< 1`.
///
/// `index` is taken modulo `count` (`count = 0` gives `x = 0` and `y = Φ₂(index)`). `i/N`
/// is computed in fixed point, so it stays below 1 even where `i as f32 / N as f32` rounds
/// up to exactly 1.0 (for instance `i = 2²⁴`, `N = 2²⁴ + 1`).
///
/// ```
/// use glam::Vec2;
/// use vzorek::qmc::hammersley_2d;
/// assert_eq!(hammersley_2d(1, 4), Vec2::new(0.25, 0.5));
/// assert!(hammersley_2d(16_777_216, 16_777_217).x < 1.0);
/// ```
#[inline]
pub fn hammersley_2d(index: u32, count: u32) -> glam::Vec2 {
    let index = if count == 0 { index } else { index % count };
    glam::Vec2::new(
        to_f32(hammersley_first_fixed(index, count)),
        to_f32(index.reverse_bits()),
    )
}

/// Point `index` of the `D`-dimensional Hammersley set of `count` points:
/// `(i/N, Φ₂(i), Φ₃(i), …)`, coordinate `k ≥ 1` in base `PRIMES[k − 1]`; every coordinate
/// `< 1`. `index` is taken modulo `count` as in [`hammersley_2d`].
///
/// ```
/// let p = vzorek::qmc::hammersley::<3>(1, 4);
/// assert_eq!(p[0], 0.25);
/// assert_eq!(p[1], 0.5);
/// assert!((p[2] - 1.0 / 3.0).abs() < 1e-7);
/// ```
#[inline]
pub fn hammersley<const D: usize>(index: u32, count: u32) -> [f32; D] {
    let index = if count == 0 { index } else { index % count };
    core::array::from_fn(|k| match k {
        0 => to_f32(hammersley_first_fixed(index, count)),
        _ => halton_f32(k - 1, index as u64),
    })
}

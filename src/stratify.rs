//! Stratified jitter, N-rooks / Latin hypercube sets and the shuffles used for padding.
//!
//! Everything here works in 0.32 fixed point ([`crate::fixed`]) and fills a slice the caller
//! owns; nothing allocates. These are the point-set builders; the per-pixel streams built
//! from them are in [`crate::sampler`]. A new point-set construction goes in this file as a
//! function filling a caller's slice (returning [`Error`] for a bad shape), with its
//! stratification property tested in `tests/stratify.rs`.
//!
//! **Why fixed point.** A jittered sample in stratum `s` of `n` is `(s + ξ) / n`. Computed in
//! `f32`, as PBRT-v4's and Mitsuba 3's stratified samplers do, the sum `s + ξ` rounds to `n`
//! when `s = n − 1` and `ξ = 1 − 2⁻²⁴` (for any `n ≥ 2`: the spacing of floats near `n` exceeds
//! 2⁻²⁴), so the sample is exactly 1.0. [`jittered`] computes `⌊(s · 2³² + j) / n⌋` in `u64`
//! from a 32-bit jitter `j`; the numerator is at most `n · 2³² − 1`, so the result is a `u32`
//! fraction, always < 1, and it lies inside stratum `s` exactly.
//!
//! ```
//! use vzorek::{fixed, stratify::jittered, ONE_MINUS_EPSILON};
//! let (stratum, n, xi) = (2u32, 3u32, ONE_MINUS_EPSILON);
//! assert_eq!((stratum as f32 + xi) / n as f32, 1.0); // the float formula escapes [0, 1)
//! let x = jittered(stratum, n, fixed::from_f32(xi));
//! assert!(fixed::to_f32(x) < 1.0);
//! assert_eq!(fixed::scale_to_range(x, n), stratum); // and stays in its stratum
//! ```

use crate::Error;
use crate::rng::RandomBits;
use glam::UVec2;

/// The jitter that puts a sample at the centre of its stratum (`ξ = ½`).
pub const CENTRE_JITTER: u32 = 0x8000_0000;

/// The sample at relative position `jitter · 2⁻³²` inside stratum `stratum` of `count`
/// equal strata of [0, 1), as a 0.32 fixed-point fraction: `lo + ⌊jitter · w / 2³²⌋`, where
/// `lo = ⌈stratum · 2³² / count⌉` and `w = ⌈(stratum + 1) · 2³² / count⌉ − lo` is the number of
/// fractions `x` with `⌊x · count / 2³²⌋ = stratum`.
///
/// So the result lies in its stratum exactly (`scale_to_range(result, count) == stratum`, for
/// every jitter), is monotone in the jitter, and is below 1. A `stratum ≥ count` is treated as
/// `count − 1`; `count = 0` gives 0.
///
/// ```
/// use vzorek::stratify::{jittered, CENTRE_JITTER};
/// assert_eq!(jittered(1, 4, 0), 0x4000_0000); // 1/4
/// assert_eq!(jittered(1, 4, CENTRE_JITTER), 0x6000_0000); // 3/8
/// assert_eq!(jittered(3, 4, u32::MAX), u32::MAX);
/// ```
#[inline]
pub const fn jittered(stratum: u32, count: u32, jitter: u32) -> u32 {
    if count == 0 {
        return 0;
    }
    let stratum = if stratum < count { stratum } else { count - 1 };
    let lo = stratum_start(stratum as u64, count as u64);
    let width = stratum_start(stratum as u64 + 1, count as u64) - lo;
    (lo + ((jitter as u64 * width) >> 32)) as u32
}

/// `⌈stratum · 2³² / count⌉` for `stratum ≤ count < 2³²` (no overflow: the numerator is below
/// 2⁶⁴).
#[inline]
const fn stratum_start(stratum: u64, count: u64) -> u64 {
    (stratum << 32).div_ceil(count)
}

#[inline]
fn jitter_bits<R: RandomBits>(rng: &mut R, jitter: bool) -> u32 {
    if jitter {
        rng.next_bits()
    } else {
        CENTRE_JITTER
    }
}

/// Fills `out` with one sample in each of `out.len()` equal strata of [0, 1), in stratum
/// order: `out[i] = jittered(i, n, ξᵢ)`, with `ξᵢ` from `rng` when `jitter` is on and ½
/// (stratum centres) when it is off.
///
/// ```
/// use vzorek::{rng::Pcg32, stratify::stratified_1d, fixed::scale_to_range};
/// let mut xs = [0u32; 8];
/// stratified_1d(&mut xs, &mut Pcg32::from_seed(1), true);
/// for (i, &x) in xs.iter().enumerate() {
///     assert_eq!(scale_to_range(x, 8), i as u32);
/// }
/// ```
pub fn stratified_1d<R: RandomBits>(out: &mut [u32], rng: &mut R, jitter: bool) {
    let count = slice_count(out.len());
    for (stratum, x) in (0..count).zip(out.iter_mut()) {
        *x = jittered(stratum, count, jitter_bits(rng, jitter));
    }
}

/// Fills `out` (of length `nx · ny`, row-major: `out[y · nx + x]`) with one sample in each
/// cell of an `nx × ny` grid over [0, 1)², jittered or at the cell centres.
///
/// # Errors
/// [`Error::Empty`] if `nx` or `ny` is 0, [`Error::SizeMismatch`] if `out.len() ≠ nx · ny`.
///
/// ```
/// use vzorek::{rng::Pcg32, stratify::stratified_2d};
/// let mut grid = [glam::UVec2::ZERO; 6];
/// stratified_2d(&mut grid, 3, 2, &mut Pcg32::from_seed(2), false).unwrap();
/// // Cell centres: (1/6, 1/4) for cell (0, 0).
/// assert!((vzorek::fixed::to_f32(grid[0].x) - 1.0 / 6.0).abs() < 1e-6);
/// assert_eq!(grid[0].y, 0x4000_0000);
/// assert!(stratified_2d(&mut grid, 4, 2, &mut Pcg32::from_seed(2), true).is_err());
/// ```
pub fn stratified_2d<R: RandomBits>(
    out: &mut [UVec2],
    nx: u32,
    ny: u32,
    rng: &mut R,
    jitter: bool,
) -> Result<(), Error> {
    if nx == 0 || ny == 0 {
        return Err(Error::Empty {
            what: "stratified_2d grid",
        });
    }
    let cells = nx as u64 * ny as u64;
    if out.len() as u64 != cells {
        return Err(Error::SizeMismatch {
            what: "stratified_2d output (nx · ny points)",
            expected: cells as usize,
            actual: out.len(),
        });
    }
    for (cell, p) in out.iter_mut().enumerate() {
        let (x, y) = (cell as u32 % nx, cell as u32 / nx);
        let jx = jitter_bits(rng, jitter);
        let jy = jitter_bits(rng, jitter);
        *p = UVec2::new(jittered(x, nx, jx), jittered(y, ny, jy));
    }
    Ok(())
}

/// Fisher–Yates shuffle of `items` with random bits from `rng`: every permutation is equally
/// likely (up to the generator's quality), using `items.len() − 1` unbiased draws.
///
/// This is the shuffle used to pad low-dimensional sets into higher dimensions: shuffling
/// each 2D set independently decorrelates one dimension pair from the next.
///
/// ```
/// use vzorek::{rng::Pcg32, stratify::shuffle};
/// let mut v = [0, 1, 2, 3, 4, 5, 6, 7];
/// shuffle(&mut v, &mut Pcg32::from_seed(3));
/// let mut sorted = v;
/// sorted.sort();
/// assert_eq!(sorted, [0, 1, 2, 3, 4, 5, 6, 7]);
/// ```
pub fn shuffle<T, R: RandomBits>(items: &mut [T], rng: &mut R) {
    for i in (1..items.len()).rev() {
        let j = rng.next_below(slice_count(i + 1)) as usize;
        items.swap(i, j);
    }
}

/// Fisher–Yates shuffle of every `stride`-th element of `items` starting at `offset`
/// (one coordinate column of a row-major point array).
fn shuffle_column<T, R: RandomBits>(items: &mut [T], stride: usize, offset: usize, rng: &mut R) {
    let count = items.len() / stride;
    for i in (1..count).rev() {
        let j = rng.next_below(slice_count(i + 1)) as usize;
        items.swap(i * stride + offset, j * stride + offset);
    }
}

/// Fills `out` with an N-rooks (Latin hypercube) set of `n = out.len() / dimensions` points
/// in `[0, 1)^dimensions`, row-major (`out[i · dimensions + k]` is coordinate `k` of point
/// `i`): every coordinate column holds one jittered sample in each of its `n` strata, in an
/// independently shuffled order, so each axis-aligned slab `[j/n, (j+1)/n)` of every
/// dimension contains exactly one point.
///
/// # Errors
/// [`Error::Empty`] if `dimensions = 0` or `out` is empty, [`Error::SizeMismatch`] if
/// `out.len()` is not a multiple of `dimensions`.
///
/// ```
/// use vzorek::{rng::Pcg32, stratify::latin_hypercube, fixed::scale_to_range};
/// let mut pts = [0u32; 3 * 16];
/// latin_hypercube(&mut pts, 3, &mut Pcg32::from_seed(4), true).unwrap();
/// for k in 0..3 {
///     let mut rows: Vec<u32> = (0..16).map(|i| scale_to_range(pts[i * 3 + k], 16)).collect();
///     rows.sort();
///     assert_eq!(rows, (0..16).collect::<Vec<_>>());
/// }
/// ```
pub fn latin_hypercube<R: RandomBits>(
    out: &mut [u32],
    dimensions: usize,
    rng: &mut R,
    jitter: bool,
) -> Result<(), Error> {
    if dimensions == 0 || out.is_empty() {
        return Err(Error::Empty {
            what: "latin_hypercube points",
        });
    }
    if !out.len().is_multiple_of(dimensions) {
        return Err(Error::SizeMismatch {
            what: "latin_hypercube output (a multiple of the dimension count)",
            expected: (out.len() / dimensions + 1) * dimensions,
            actual: out.len(),
        });
    }
    let count = slice_count(out.len() / dimensions);
    for k in 0..dimensions {
        for (stratum, x) in (0..count).zip(out[k..].iter_mut().step_by(dimensions)) {
            *x = jittered(stratum, count, jitter_bits(rng, jitter));
        }
        shuffle_column(out, dimensions, k, rng);
    }
    Ok(())
}

/// [`latin_hypercube`] for 2D points: `out.len()` rooks on an `n × n` board, one in every row
/// and every column.
///
/// # Errors
/// [`Error::Empty`] if `out` is empty.
///
/// ```
/// use vzorek::{rng::Pcg32, stratify::latin_hypercube_2d};
/// let mut rooks = [glam::UVec2::ZERO; 10];
/// latin_hypercube_2d(&mut rooks, &mut Pcg32::from_seed(5), true).unwrap();
/// ```
pub fn latin_hypercube_2d<R: RandomBits>(
    out: &mut [UVec2],
    rng: &mut R,
    jitter: bool,
) -> Result<(), Error> {
    if out.is_empty() {
        return Err(Error::Empty {
            what: "latin_hypercube_2d points",
        });
    }
    let count = slice_count(out.len());
    for (stratum, p) in (0..count).zip(out.iter_mut()) {
        p.x = jittered(stratum, count, jitter_bits(rng, jitter));
        p.y = jittered(stratum, count, jitter_bits(rng, jitter));
    }
    // Shuffle only the y column: pairing row i with a random column is the rook placement.
    for i in (1..out.len()).rev() {
        let j = rng.next_below(slice_count(i + 1)) as usize;
        let (a, b) = (out[i].y, out[j].y);
        out[i].y = b;
        out[j].y = a;
    }
    Ok(())
}

/// A slice length as a stratum count (saturating at `u32::MAX`; no sampler set is that big).
#[inline]
fn slice_count(len: usize) -> u32 {
    u32::try_from(len).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixed::scale_to_range;

    #[test]
    fn jittered_stays_in_its_stratum_for_extreme_jitters() {
        for count in [1u32, 2, 3, 7, 1000, 65_537, u32::MAX] {
            for stratum in [0, count / 2, count - 1] {
                for jitter in [0, 1, CENTRE_JITTER, u32::MAX - 1, u32::MAX] {
                    let x = jittered(stratum, count, jitter);
                    assert_eq!(
                        scale_to_range(x, count),
                        stratum,
                        "{stratum}/{count} {jitter}"
                    );
                }
            }
        }
        assert_eq!(jittered(5, 0, 7), 0);
        assert_eq!(jittered(9, 4, 0), jittered(3, 4, 0));
    }
}

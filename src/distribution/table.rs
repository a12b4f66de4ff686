//! The one CDF table every distribution in this module is made of, as free functions over a
//! `&[u32]` region so that 1D, 2D and environment-map distributions share one implementation.
//!
//! A table of `n ≥ 1` bins occupies [`table_len`]`(n) = 2n + 2` words:
//!
//! | words | content |
//! |---|---|
//! | `0 .. n` | `start[i]`: first code point of bin `i` (0.32 fixed point); bins past the last positive one are not stored (they start at 2³²) |
//! | `n .. 2n` | `guide[j]`: the bin holding code point `⌈j · 2³² / n⌉` (Chen & Asau's guide table) |
//! | `2n` | `last`: the index of the last bin with a positive weight |
//! | `2n + 1` | `half`: the first step of the search, `2^(steps − 1)` (1 for no step: one extra probe, which fails), where `steps` is `⌈log₂⌉` of the most bins any guide cell spans |
//!
//! Bin `i` owns the code points `[start[i], end[i])` with `end[i] = start[i+1]` (or 2³² for the
//! last positive bin), so the widths sum to exactly 2³². A sample `u` belongs to the *largest*
//! `i ≤ last` with `start[i] ≤ u`; a zero-weight bin has `start[i] = start[i+1]`, so a larger
//! index always qualifies too and the empty bin is never chosen, not even on a tie.
//!
//! Lookup: `j = ⌊u · n / 2³²⌋`, then a branchless binary search ("binary lifting") over
//! `guide[j] ..= guide[j+1]` with the same number of steps, `steps`, for every sample, so the
//! loop branch is always predicted. A cell spans one or two bins on average whatever the
//! weights (so `steps` is small unless many tiny weights crowd one cell; worst case
//! `⌈log₂ n⌉`, a plain binary search). See L. Devroye, *Non-Uniform Random Variate
//! Generation* (1986), §III.2.4, for the guide-table ("indexed search") method.

use core::hint::select_unpredictable;

pub(crate) use super::build::build_with_total;

use crate::fixed::ONE_FIXED;

/// Words a table of `bins` bins needs: `2 · bins + 2`; `None` if that overflows `usize`.
pub(crate) const fn table_len(bins: usize) -> Option<usize> {
    match bins.checked_mul(2) {
        Some(twice) => twice.checked_add(2),
        None => None,
    }
}

/// The bin a sample falls into, with the code points that bin owns.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Found {
    pub index: usize,
    pub start: u64,
    pub end: u64,
}

impl Found {
    /// `⌊(u − start) · 2³² / (end − start)⌋`, the 0.32 fraction of `u` inside the bin;
    /// `< 2³²` because `u < end`. Exact, see [`floor_ratio`].
    #[inline]
    pub fn reused_bits(&self, u: u32) -> u32 {
        let (offset, width) = self.offset_and_width(u);
        // offset · 2³² may exceed i64, so it is scaled in f64 (exactly, by a power of two).
        let scaled = offset as i64 as f64 * ONE_FIXED as f64;
        floor_ratio(scaled, offset << 32, width).min(u32::MAX as u64) as u32
    }

    /// The reused fraction as the `f32` [`crate::fixed::to_f32`]`(reused_bits(u))`, i.e.
    /// `⌊(u − start) · 2²⁴ / width⌋ · 2⁻²⁴`, computed directly at 24 bits (the same value:
    /// `⌊⌊x⌋ / 2⁸⌋ = ⌊x / 2⁸⌋`).
    #[inline]
    pub fn reused_f32(&self, u: u32) -> f32 {
        let (offset, width) = self.offset_and_width(u);
        let numerator = offset.wrapping_shl(24);
        // Exact: `offset < 2³²`, so `numerator < 2⁵⁶` has at most 32 significant bits.
        let scaled = numerator as i64 as f64;
        // The mask is a no-op (the fraction is below 2²⁴) that keeps the result in [0, 1)
        // by construction.
        let fraction = floor_ratio(scaled, numerator, width) & ((1 << 24) - 1);
        fraction as i64 as f32 * (1.0 / (1u32 << 24) as f32)
    }

    /// `(u − start, width)`. [`find`] guarantees `start ≤ u < end`; the operations wrap, so
    /// even a `Found` breaking that could not panic (and the results are clamped).
    #[inline]
    fn offset_and_width(&self, u: u32) -> (u64, u64) {
        let width = self.end.wrapping_sub(self.start);
        let offset = (u as u64).wrapping_sub(self.start);
        (offset, width)
    }

    /// Code points owned by the bin.
    #[inline]
    pub fn width(&self) -> u64 {
        self.end - self.start
    }
}

/// `⌊numerator / width⌋` for `numerator = offset · 2^bits` with `offset < width ≤ 2³²` and
/// `bits ≤ 32`, given `scaled` = `numerator` as an (exact) `f64`, without an integer
/// division. With `x = numerator / width < 2³²`: rounding is monotone and `⌊x⌋` is
/// representable, so `⌊x⌋ ≤ fl(x) ≤ x · (1 + 2⁻⁵³) < ⌊x⌋ + 1 + 2⁻²¹`. Rounding `fl(x)` to an
/// integer by adding 2⁵² (round-to-nearest-even, the same on every IEEE 754 target, and no
/// saturating float-to-int conversion) gives `q ∈ {⌊x⌋, ⌊x⌋ + 1}`, one too large exactly
/// when `q · width > numerator`. No overflow: `q · width ≤ numerator + width < 2⁶⁴` for
/// `width < 2³²`, and for `width = 2³²` the quotient is exact.
#[inline]
fn floor_ratio(scaled: f64, numerator: u64, width: u64) -> u64 {
    // Through i64: it fits, and signed conversions are single instructions on x86-64.
    let ratio = scaled / width as i64 as f64;
    let estimate = (ratio + ROUND_MAGIC)
        .to_bits()
        .wrapping_sub(ROUND_MAGIC.to_bits());
    estimate.wrapping_sub((estimate.wrapping_mul(width) > numerator) as u64)
}

/// 2⁵²: `(y + 2⁵²).to_bits() − (2⁵²).to_bits()` is `y` rounded to an integer for `0 ≤ y < 2⁵²`.
const ROUND_MAGIC: f64 = (1u64 << 52) as f64;

/// Index of the last positive bin of a table of `n` bins.
#[inline]
pub(crate) fn last_positive(words: &[u32], n: usize) -> usize {
    (words[2 * n] as usize).min(n - 1)
}

/// `[start, end)` of bin `index` (clamped to `n − 1`).
#[inline]
pub(crate) fn bin_range(words: &[u32], n: usize, index: usize) -> (u64, u64) {
    let last = last_positive(words, n);
    let index = index.min(n - 1);
    if index > last {
        (ONE_FIXED, ONE_FIXED)
    } else if index == last {
        (words[index] as u64, ONE_FIXED)
    } else {
        (words[index] as u64, words[index + 1] as u64)
    }
}

/// A table's two header words, `last` (clamped to `n − 1`) and the search's first step
/// `half`: what every lookup reads first, so a distribution can keep a copy next to the
/// words and skip reading (and bounds-checking) them per sample.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Header {
    pub last: usize,
    pub half: u64,
}

impl Header {
    /// The header of the table of `n ≥ 1` bins in `words`.
    #[inline]
    pub fn read(words: &[u32], n: usize) -> Self {
        Header {
            last: last_positive(words, n),
            half: words[2 * n + 1] as u64,
        }
    }
}

/// The bin owning code point `u`, with its code points.
#[inline(always)]
pub(crate) fn find(words: &[u32], n: usize, u: u32) -> Found {
    find_with(words, n, Header::read(words, n), u)
}

/// [`find`] with the table's header already at hand.
#[inline(always)]
pub(crate) fn find_with(words: &[u32], n: usize, header: Header, u: u32) -> Found {
    let index = find_index_with(words, n, header, u);
    let starts = &words[..n];
    // `index ≤ last < n`; for the last positive bin the successor is not a bin (read from
    // `last` itself and discarded).
    let start = starts[index] as u64;
    let next = starts[(index + 1).min(header.last)] as u64;
    let end = select_unpredictable(index < header.last, next, ONE_FIXED);
    Found { index, start, end }
}

/// The index of the bin owning code point `u`, with the table's header already at hand.
///
/// From `base = guide[⌊u · n / 2³²⌋]` (a bin with `starts[base] ≤ u`): two branch-free
/// linear steps, which end the search in most cells (a cell spans one or two bins on
/// average), then, only when the next bin still starts at or before `u`, binary lifting in
/// the table's fixed number of steps. `select_unpredictable` keeps each step a conditional
/// move (a branch would be mispredicted half the time); the one branch, "found within two
/// steps", is taken as often as cells hold their sample in their first three bins. Probes
/// are clamped to `last`, where the bins stop; a probe past the cell's last bin
/// `guide[cell + 1]` fails by itself (that bin's successor starts after `u`).
#[inline(always)]
pub(crate) fn find_index_with(words: &[u32], n: usize, header: Header, u: u32) -> usize {
    let (starts, guide) = words.split_at(n);
    let last = header.last;
    // Never fails (`last < n`); it tells the compiler so, which removes bounds checks.
    assert!(last < starts.len());
    let cell = ((u as u64 * n as u64) >> 32) as usize;
    let mut base = (guide[cell] as usize).min(last);
    for _ in 0..2 {
        let next = (base + 1).min(last);
        base = select_unpredictable(starts[next] <= u, next, base);
    }
    let next = (base + 1).min(last);
    if next == base || starts[next] > u {
        return base;
    }
    // `half ≥ 1` (see `first_step`), so the loop runs at least once and needs no entry test.
    let mut half = header.half;
    loop {
        let probe = (base + half as usize).min(last);
        base = select_unpredictable(starts[probe] <= u, probe, base);
        half >>= 1;
        if half == 0 {
            return base;
        }
    }
}

/// A fixed-point `u` (as `u64` in `[lo, hi)`) converted to the `f32` nearest it that
/// [`crate::fixed::from_f32`] maps back into `[lo, hi)`, when there is one (an `f32` has 24
/// significant bits, so a bin narrower than the float spacing may hold none: then the nearest).
pub(crate) fn fixed_to_f32_in(u: u64, lo: u64, hi: u64) -> f32 {
    use crate::fixed::{ONE_MINUS_EPSILON, from_f32};
    let x = ((u as f64) * (1.0 / ONE_FIXED as f64)) as f32;
    let x = x.min(ONE_MINUS_EPSILON);
    let code = from_f32(x) as u64;
    if code < lo {
        let up = f32::from_bits(x.to_bits() + 1).min(ONE_MINUS_EPSILON);
        if (from_f32(up) as u64) < hi {
            return up;
        }
    } else if code >= hi && x > 0.0 {
        let down = f32::from_bits(x.to_bits() - 1);
        if from_f32(down) as u64 >= lo {
            return down;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::super::build::build;
    use super::*;

    fn table(weights: &[f64]) -> [u32; 64] {
        let mut words = [0u32; 64];
        build(&mut words, weights.len(), |i| weights[i]).unwrap();
        words
    }

    #[test]
    fn widths_sum_to_two_pow_32_and_zero_bins_are_empty() {
        let w = [0.0, 1.0, 0.0, 0.0, 3.0, 0.0];
        let words = table(&w);
        let mut sum = 0;
        for (i, &wi) in w.iter().enumerate() {
            let (s, e) = bin_range(&words, w.len(), i);
            assert_eq!(e > s, wi > 0.0, "bin {i}");
            sum += e - s;
        }
        assert_eq!(sum, ONE_FIXED);
        assert_eq!(find(&words, 6, 0).index, 1);
        assert_eq!(find(&words, 6, u32::MAX).index, 4);
        assert_eq!(find(&words, 6, 1 << 30).index, 4);
        assert_eq!(find(&words, 6, (1 << 30) - 1).index, 1);
    }

    #[test]
    fn reused_bits_equals_the_integer_quotient() {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..200_000 {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let width = (state >> 31) % ONE_FIXED + 1;
            let start = (state >> 7) % (ONE_FIXED - width + 1);
            let u = start + (state.rotate_left(17) % width);
            let found = Found {
                index: 0,
                start,
                end: start + width,
            };
            let exact = (((u - start) as u128) << 32) / width as u128;
            assert_eq!(
                found.reused_bits(u as u32) as u128,
                exact,
                "{start} {width} {u}"
            );
        }
        for width in [1u64, 2, 3, ONE_FIXED - 1, ONE_FIXED] {
            let found = Found {
                index: 0,
                start: 0,
                end: width,
            };
            let exact = (((width - 1) as u128) << 32) / width as u128;
            assert_eq!(found.reused_bits((width - 1) as u32) as u128, exact);
        }
    }

    #[test]
    fn reused_f32_is_to_f32_of_the_exact_reused_bits() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        for round in 0..200_000u64 {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            // Half the widths small, half spread over the whole range up to 2³².
            let width = match round % 2 {
                0 => (state >> 40) % 4096 + 1,
                _ => (state >> 31) % ONE_FIXED + 1,
            };
            let start = (state >> 7) % (ONE_FIXED - width + 1);
            let u = start + (state.rotate_left(17) % width);
            let found = Found {
                index: 0,
                start,
                end: start + width,
            };
            let expected = crate::fixed::to_f32(found.reused_bits(u as u32));
            assert_eq!(found.reused_f32(u as u32), expected, "{start} {width} {u}");
            assert!(expected < 1.0);
        }
    }

    #[test]
    fn find_agrees_with_a_linear_scan() {
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 32) as u32
        };
        let mut words = [0u32; 2 * 40 + 2];
        for round in 0..300 {
            let n = 1 + round % 40;
            let weights: [f64; 40] = core::array::from_fn(|_| match next() % 4 {
                0 => 0.0,
                1 => (next() as f64 / 4e9).powi(8),
                _ => next() as f64,
            });
            if build(&mut words, n, |i| weights[i]).is_none() {
                continue;
            }
            let starts: [u64; 40] = core::array::from_fn(|i| bin_range(&words, n, i).0);
            for _ in 0..500 {
                let u = next();
                let expected = (0..n)
                    .filter(|&i| weights[i] > 0.0 && starts[i] <= u as u64)
                    .max()
                    .unwrap();
                assert_eq!(find(&words, n, u).index, expected, "round {round} u {u}");
            }
        }
    }

    #[test]
    fn tiny_weights_keep_one_code_point() {
        let w = [1.0, 1e-30, 1e-300, 1.0];
        let words = table(&w);
        for i in 0..4 {
            let (s, e) = bin_range(&words, 4, i);
            assert!(e > s, "bin {i}");
            assert_eq!(find(&words, 4, s as u32).index, i);
            assert_eq!(find(&words, 4, (e - 1) as u32).index, i);
        }
    }
}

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
//! | `2n + 1` | `steps`: `⌈log₂⌉` of the most bins any guide cell spans |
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

/// 2³² as `u64`: the end of the last positive bin.
pub(crate) const ONE_FIXED: u64 = 1 << 32;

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
    /// `< 2³²` because `u < end`. Exact: an `f64` quotient (off by at most one, since its
    /// relative error is ~2⁻⁵³ and the result is below 2³²) corrected with integer products,
    /// which is several times faster than a 64-bit integer division.
    #[inline]
    pub fn reused_bits(&self, u: u32) -> u32 {
        let width = (self.end - self.start).max(1);
        let offset = (u as u64).saturating_sub(self.start).min(width - 1);
        let numerator = offset << 32;
        let estimate = (offset as f64 / width as f64 * ONE_FIXED as f64) as u64;
        let mut quotient = estimate.min(u32::MAX as u64);
        let product = quotient * width;
        if product > numerator {
            quotient -= 1;
        } else if numerator - product >= width {
            quotient += 1;
        }
        quotient.min(u32::MAX as u64) as u32
    }

    /// Code points owned by the bin.
    #[inline]
    pub fn width(&self) -> u64 {
        self.end - self.start
    }
}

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

/// The bin owning code point `u`.
#[inline]
pub(crate) fn find(words: &[u32], n: usize, u: u32) -> Found {
    let (starts, rest) = words.split_at(n);
    let cell = ((u as u64 * n as u64) >> 32) as usize;
    let mut base = rest[cell] as usize;
    let high = rest[cell + 1] as usize;
    // Invariant: starts[base] <= u; the answer lies in base ..= high, high - base < 2^steps.
    for step in (0..rest[n + 1]).rev() {
        // `select_unpredictable` keeps these as conditional moves: a branch here would be
        // mispredicted half the time.
        let probe = base + (1 << step);
        let inside = probe <= high;
        let below = starts[select_unpredictable(inside, probe, high)] <= u;
        base = select_unpredictable(inside & below, probe, base);
    }
    let last = rest[n] as usize;
    let start = starts[base] as u64;
    let end = if base < last {
        starts[base + 1] as u64
    } else {
        ONE_FIXED
    };
    Found {
        index: base,
        start,
        end,
    }
}

/// Builds a table of `n ≥ 1` bins into `words[..table_len(n)]` from non-negative finite
/// weights (already validated by the caller). Returns the weights' sum (accumulated in `f64`),
/// or `None` when every weight is zero; `words` is then left partly written.
///
/// Code points: with `S = Σ w` and `C_i = Σ_{k<i} w_k`, bin `i` ideally starts at
/// `⌊C_i / S · 2³²⌋`. The start is then clamped so that every positive bin keeps at least one
/// code point and enough remain for the positive bins after it; zero bins get none.
pub(crate) fn build(words: &mut [u32], n: usize, weight: impl Fn(usize) -> f64) -> Option<f64> {
    let (mut total, mut positives) = (0.0f64, 0u64);
    for i in 0..n {
        let w = weight(i);
        total += w;
        positives += (w > 0.0) as u64;
    }
    if positives == 0 || total <= 0.0 || !total.is_finite() {
        return None;
    }
    let last = write_starts(&mut words[..n], total, positives, &weight);
    write_guide(words, n, last);
    Some(total)
}

/// The start pass of [`build`]; returns the index of the last positive bin.
fn write_starts(
    starts: &mut [u32],
    total: f64,
    positives: u64,
    weight: &impl Fn(usize) -> f64,
) -> usize {
    let scale = ONE_FIXED as f64 / total;
    let (mut cumulative, mut start, mut remaining) = (0.0f64, 0u64, positives);
    let mut last = 0;
    for (i, slot) in starts.iter_mut().enumerate() {
        // The bins from here on still need `remaining` code points, so start <= 2^32 - remaining.
        *slot = start.min(u32::MAX as u64) as u32;
        let w = weight(i);
        if w > 0.0 {
            last = i;
            remaining -= 1;
            cumulative += w;
            let ideal = (cumulative * scale) as u64;
            start = ideal.max(start + 1).min(ONE_FIXED - remaining);
        }
    }
    last
}

/// The guide pass of [`build`]: `guide[j]` = the bin of `c_j = ⌈j · 2³² / n⌉`, `guide[n] =
/// last`, `guide[n + 1]` = the search steps the widest cell needs.
fn write_guide(words: &mut [u32], n: usize, last: usize) {
    let (starts, guide) = words.split_at_mut(n);
    // c_j = q + (r > 0) with j · 2³² = q · n + r, advanced without a division per cell.
    let (step, step_rem) = (ONE_FIXED / n as u64, ONE_FIXED % n as u64);
    let (mut q, mut r) = (0u64, 0u64);
    let (mut bin, mut previous, mut widest) = (0usize, 0usize, 0usize);
    for slot in guide[..n].iter_mut() {
        let code = q + (r > 0) as u64;
        while bin < last && starts[bin + 1] as u64 <= code {
            bin += 1;
        }
        *slot = bin as u32;
        widest = widest.max(bin - previous);
        previous = bin;
        q += step;
        r += step_rem;
        if r >= n as u64 {
            q += 1;
            r -= n as u64;
        }
    }
    widest = widest.max(last - previous);
    guide[n] = last as u32;
    // Cell j searches guide[j] ..= guide[j + 1]: `widest + 1` bins, ⌈log₂(widest + 1)⌉ steps.
    guide[n + 1] = usize::BITS - widest.leading_zeros();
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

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
//! Lookup: `j = ⌊u · n / 2³²⌋`, then the starts of the three bins after `guide[j]`, loaded at
//! once, which end the search in most cells; otherwise a branchless binary search ("binary
//! lifting") over the rest of `guide[j] ..= guide[j+1]` with the same number of steps,
//! `steps`, for every sample, so the loop branch is always predicted. A cell spans one or two
//! bins on average whatever the weights (so `steps` is small unless many tiny weights crowd
//! one cell; worst case `⌈log₂ n⌉`, a plain binary search). See L. Devroye, *Non-Uniform Random Variate
//! Generation* (1986), §III.2.4, for the guide-table ("indexed search") method.

use core::hint::select_unpredictable;

pub(crate) use super::build::build_with_total;

use crate::fixed::{INV_2_POW_32, ONE_FIXED};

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
        floor_ratio::<32>(offset, width).min(u32::MAX as u64) as u32
    }

    /// The reused fraction as the `f32` [`crate::fixed::to_f32`]`(reused_bits(u))`, i.e.
    /// `⌊(u − start) · 2²⁴ / width⌋ · 2⁻²⁴`, computed directly at 24 bits (the same value:
    /// `⌊⌊x⌋ / 2⁸⌋ = ⌊x / 2⁸⌋`).
    #[inline]
    pub fn reused_f32(&self, u: u32) -> f32 {
        let (offset, width) = self.offset_and_width(u);
        // The mask is a no-op (the fraction is below 2²⁴) that keeps the result in [0, 1)
        // by construction.
        let fraction = floor_ratio::<24>(offset, width) & ((1 << 24) - 1);
        fraction as i64 as f32 * (1.0 / (1u32 << 24) as f32)
    }

    /// `(u − start, width)`. [`find`] guarantees `start ≤ u < end`; the operations wrap (the
    /// offset modulo 2³²), so even a `Found` breaking that could not panic (and the results
    /// are clamped).
    #[inline]
    fn offset_and_width(&self, u: u32) -> (u64, u64) {
        let width = self.end.wrapping_sub(self.start);
        let offset = u.wrapping_sub(self.start as u32) as u64;
        (offset, width)
    }

    /// Code points owned by the bin.
    #[inline]
    pub fn width(&self) -> u64 {
        self.end - self.start
    }

    /// The bin's probability as an `f32`: `width · 2⁻³²` rounded once (exactly
    /// `width as f32 · 2⁻³²`), converted through an exact `f64` (see [`exact_f64`]).
    #[inline]
    pub fn pmf(&self) -> f32 {
        (exact_f64(self.width()) * INV_2_POW_32) as f32
    }
}

/// `⌊offset · 2^BITS / width⌋` for `offset < width ≤ 2³²` and `BITS ≤ 32`, without an integer
/// division.
///
/// Both operands are exact in `f64` (below 2⁵²), converted by placing their bits under the
/// exponent of 2⁵² and subtracting 2⁵² (a move from an integer register writes the whole
/// vector register, where `cvtsi2sd` keeps its upper half and so waits for whatever last
/// wrote it: across the samples of a loop, the previous division). The quotient
/// `r = fl(offset / width)` is then rounded to a multiple of 2^−BITS by adding 2^(52 − BITS),
/// whose spacing that is (`r < 1 + 2⁻⁵²` stays in its binade; round-to-nearest-even, the same
/// on every IEEE 754 target, and no saturating float-to-int conversion): `q`, the integer
/// nearest `fl(x)` for `x = offset · 2^BITS / width < 2^BITS`, as scaling by a power of two
/// commutes with rounding. Rounding is monotone and `⌊x⌋` is representable, so
/// `⌊x⌋ ≤ fl(x) ≤ x · (1 + 2⁻⁵³) < ⌊x⌋ + 1 + 2⁻²¹`, hence `q ∈ {⌊x⌋, ⌊x⌋ + 1}`, one too large
/// exactly when `q · width > offset · 2^BITS`. No overflow: `q · width ≤ offset · 2^BITS +
/// width < 2⁶⁴` for `width < 2³²`, and for `width = 2³²` the quotient is exact.
#[inline]
fn floor_ratio<const BITS: u32>(offset: u64, width: u64) -> u64 {
    let round = f64::from_bits((1023 + 52 - BITS as u64) << 52);
    let ratio = exact_f64(offset) / exact_f64(width);
    let estimate = (ratio + round).to_bits().wrapping_sub(round.to_bits());
    let numerator = offset << BITS;
    estimate.wrapping_sub((estimate.wrapping_mul(width) > numerator) as u64)
}

/// `x` as an `f64`, exactly for `x < 2⁵²` (the bits of `x` under the exponent of 2⁵², minus
/// 2⁵²); no panic for any `x` (the result is then meaningless, and clamped by the callers).
#[inline(always)]
fn exact_f64(x: u64) -> f64 {
    f64::from_bits(TWO_POW_52_BITS | x) - f64::from_bits(TWO_POW_52_BITS)
}

/// The bits of 2⁵² as an `f64`.
const TWO_POW_52_BITS: u64 = (1023 + 52) << 52;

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
    /// `n − 4` (0 for fewer than four bins): the last bin from which the lookup's four
    /// starts (see [`first_probes`]) lie within the table.
    pub window: usize,
}

impl Header {
    /// The header of the table of `n ≥ 1` bins in `words`.
    #[inline]
    pub fn read(words: &[u32], n: usize) -> Self {
        Header {
            last: last_positive(words, n),
            half: words[2 * n + 1] as u64,
            window: n.saturating_sub(4),
        }
    }
}

/// The bin owning code point `u`, with its code points.
#[inline(always)]
pub(crate) fn find(words: &[u32], n: usize, u: u32) -> Found {
    find_with(words, n, Header::read(words, n), u)
}

/// [`find`] with the table's header already at hand.
///
/// The probes of [`first_probes`] hold the bin's two ends too: when the search ends there
/// (in most cells), the start is the last probe at or before `u` and the end the first probe
/// after it, picked by conditional moves; no load waits for the index.
#[inline(always)]
pub(crate) fn find_with(words: &[u32], n: usize, header: Header, u: u32) -> Found {
    let (starts, probes) = first_probes(words, n, header, u);
    let (index, b) = match probes {
        Probes::Found { index, window } => (index, window),
        Probes::SearchFrom(from) => return find_on(starts, header.last, header.half, u, from),
    };
    // The window `starts[b ..= b + 3]` holds the bin and, unless the bin is `last` (whose
    // end is 2³²), its successor: `index < last` means `index ≤ b + 2` (see `Probes`), so
    // the clamp to `b + 3` only keeps the read inside the window, which is in cache.
    let start = starts[index] as u64;
    let next = starts[(index + 1).min(b + 3)] as u64;
    let end = select_unpredictable(index < header.last, next, ONE_FIXED);
    Found { index, start, end }
}

/// [`find_with`] past the window: [`lift`], then the bin's ends. Out of line, so that the
/// common path stays small enough to be inlined into the caller's loop.
#[cold]
#[inline(never)]
fn find_on(starts: &[u32], last: usize, half: u64, u: u32, from: usize) -> Found {
    let index = lift(starts, last, half, u, from);
    // `index ≤ last < n`; for the last positive bin the successor is not a bin (read from
    // `last` itself and discarded).
    let start = starts[index] as u64;
    let next = starts[(index + 1).min(last)] as u64;
    let end = select_unpredictable(index < last, next, ONE_FIXED);
    Found { index, start, end }
}

/// The index of the bin owning code point `u`, with the table's header already at hand
/// ([`find_with`] without the bin's ends).
#[inline(always)]
pub(crate) fn find_index_with(words: &[u32], n: usize, header: Header, u: u32) -> usize {
    let (starts, probes) = first_probes(words, n, header, u);
    match probes {
        Probes::Found { index, .. } => index,
        Probes::SearchFrom(from) => find_index_on(starts, header.last, header.half, u, from),
    }
}

/// [`find_index_with`] past the window (out of line, as [`find_on`]).
#[cold]
#[inline(never)]
fn find_index_on(starts: &[u32], last: usize, half: u64, u: u32, from: usize) -> usize {
    lift(starts, last, half, u, from)
}

/// What the lookup's first four starts tell.
#[derive(Clone, Copy)]
enum Probes {
    /// The bin, found in the window `starts[window ..= window + 3]`: `index ≤ window + 2`
    /// unless `index = last`.
    Found { index: usize, window: usize },
    /// The bin is at `from` or after it, `from < last` (or `from` is just the guide's bin, in
    /// a table of fewer than four bins): [`lift`] goes on from there.
    SearchFrom(usize),
}

/// The table's starts and the [`Probes`] of `u`.
///
/// `base = guide[⌊u · n / 2³²⌋]` is a bin with `starts[base] ≤ u`, and the bin owning `u`
/// is at most `guide[cell + 1]`. The four starts `starts[b ..= b + 3]` from
/// `b = min(base, n − 4)` are loaded together, under one bounds check: their addresses
/// depend on the guide entry only (a chain of dependent probes would wait for each load in
/// turn). The starts do not decrease (those past `last` are 2³² − 1), so the number
/// `count` of `starts[b + 1 ..= b + 3]` at or before `u` is the step from `b` to the bin
/// when it is below three, or when `b + 3 ≥ last` (then the clamp to `last` covers
/// `u = 2³² − 1`, where the starts past `last` count too); otherwise (rarely: a cell spans
/// one or two bins on average) [`lift`] goes on from `b + 3`. The one branch, "found in the
/// window", is taken as often as cells hold their sample in their first three bins after
/// the guide's.
#[inline(always)]
fn first_probes(words: &[u32], n: usize, header: Header, u: u32) -> (&[u32], Probes) {
    let (starts, guide) = words.split_at(n);
    let last = header.last;
    let cell = ((u as u64 * n as u64) >> 32) as usize;
    let base = guide[cell] as usize;
    let b = base.min(header.window);
    let Some(&[_, s1, s2, s3]) = starts.get(b..b + 4) else {
        // Fewer than four bins.
        return (starts, Probes::SearchFrom(base.min(last)));
    };
    let count = (s1 <= u) as usize + (s2 <= u) as usize + (s3 <= u) as usize;
    let probes = if (s3 <= u) & (b + 3 < last) {
        Probes::SearchFrom(b + 3)
    } else {
        Probes::Found {
            index: (b + count).min(last),
            window: b,
        }
    };
    (starts, probes)
}

/// The largest `i ≤ last` with `starts[i] ≤ u`, from a bin `from` with `starts[from] ≤ u`
/// within `2^steps − 1` bins of it: binary lifting (a binary search of a fixed number of
/// steps) in the table's `steps`, `select_unpredictable` keeping each step a
/// conditional move (a branch would be mispredicted half the time). Probes are clamped to
/// `last`; a probe past the cell's last bin `guide[cell + 1]` fails by itself (that bin's
/// successor starts after `u`).
#[inline(always)]
fn lift(starts: &[u32], last: usize, half: u64, u: u32, from: usize) -> usize {
    // Never fails (`last < n`); it tells the compiler so, which removes bounds checks.
    assert!(last < starts.len());
    let mut base = from.min(last);
    // `half ≥ 1` (see `first_step`), so the loop runs at least once and needs no entry test.
    let mut half = half;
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
    use heapless::Vec;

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
            state = lcg_step(state);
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
            state = lcg_step(state);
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
            state = lcg_step(state);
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

    /// Widths every exactness test covers: the extremes, every power of two and its
    /// neighbours, and a few odd ones.
    fn edge_widths() -> impl Iterator<Item = u64> {
        let powers = (0..=32).flat_map(|k| {
            let p = 1u64 << k;
            [p - 1, p, p + 1]
        });
        powers
            .chain([3, 5, 7, 255, 65_535, 0x0100_0001, 0x7FFF_FFFF, 0xFFFF_FFFE])
            .filter(|&w| (1..=ONE_FIXED).contains(&w))
    }

    /// One step of Knuth's MMIX linear congruential generator: the tests' random stream.
    fn lcg_step(state: u64) -> u64 {
        state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407)
    }

    /// Offsets in `[0, width)` where an exact quotient `⌊offset · 2^bits / width⌋` changes or
    /// nearly does: the bin's two edges, and both sides of `⌈m · width / 2^bits⌉` for
    /// quotients `m` at the start, the middle and the end of the range.
    fn edge_offsets(width: u64, bits: u32, state: &mut u64) -> Vec<u64, 32> {
        let mut next = move || {
            *state = lcg_step(*state);
            *state >> 11
        };
        let top = 1u128 << bits;
        let ms: [u128; 6] = [
            1,
            2,
            top / 2,
            top - 1,
            (next() as u128) % top,
            (next() as u128) % top,
        ];
        let mut offsets: Vec<u64, 32> = Vec::new();
        for o in [0, width - 1, width / 2] {
            offsets.push(o).unwrap();
        }
        for m in ms {
            let edge = (m * width as u128).div_ceil(top) as u64;
            for o in [edge.wrapping_sub(1), edge, edge + 1] {
                if o < width {
                    offsets.push(o).unwrap();
                }
            }
        }
        offsets
    }

    #[test]
    fn floor_ratio_is_the_exact_quotient_at_edge_cases() {
        let mut state = 0x1234_5678_9ABC_DEF0u64;
        let mut checked = 0u32;
        for width in edge_widths() {
            for bits in [24, 32] {
                for offset in edge_offsets(width, bits, &mut state) {
                    let exact = ((offset as u128) << bits) / width as u128;
                    let fast = match bits {
                        24 => floor_ratio::<24>(offset, width),
                        _ => floor_ratio::<32>(offset, width),
                    };
                    assert_eq!(
                        fast as u128, exact,
                        "offset {offset} width {width} bits {bits}"
                    );
                    checked += 1;
                }
            }
        }
        assert!(checked > 2_000, "{checked}");
    }

    #[test]
    fn reused_fractions_are_exact_at_bin_edges() {
        let mut state = 0xDEAD_BEEF_0BAD_F00Du64;
        for width in edge_widths() {
            for start in [0, ONE_FIXED - width, (ONE_FIXED - width) / 3] {
                let found = Found {
                    index: 0,
                    start,
                    end: start + width,
                };
                let (low, high) = (
                    edge_offsets(width, 24, &mut state),
                    edge_offsets(width, 32, &mut state),
                );
                for offset in low.into_iter().chain(high) {
                    let u = (start + offset) as u32;
                    let exact_32 = ((offset as u128) << 32) / width as u128;
                    let exact_24 = ((offset as u128) << 24) / width as u128;
                    assert_eq!(
                        found.reused_bits(u) as u128,
                        exact_32,
                        "{start} {width} {u}"
                    );
                    let f = found.reused_f32(u);
                    assert_eq!(
                        f,
                        exact_24 as f32 / (1u32 << 24) as f32,
                        "{start} {width} {u}"
                    );
                    assert_eq!(f, crate::fixed::to_f32(found.reused_bits(u)));
                    assert!((0.0..1.0).contains(&f));
                }
            }
        }
    }

    #[test]
    fn pmf_is_the_width_rounded_once() {
        let mut state = 0x0F0F_F0F0_1234_4321u64;
        let random = (0..100_000).map(|_| {
            state = lcg_step(state);
            (state >> 31) % ONE_FIXED + 1
        });
        for width in edge_widths().chain(random) {
            let found = Found {
                index: 0,
                start: ONE_FIXED - width,
                end: ONE_FIXED,
            };
            let expected = width as i64 as f32 * crate::fixed::INV_2_POW_32_F32;
            assert_eq!(found.pmf().to_bits(), expected.to_bits(), "{width}");
        }
    }

    /// Every `u` worth trying in a table: both sides of every bin's start, 0, 2³² − 1 and
    /// random code points, each given to `check`.
    fn probe_points(starts: &[u64], next: &mut impl FnMut() -> u32, mut check: impl FnMut(u32)) {
        for u in [0, u32::MAX] {
            check(u);
        }
        for &s in starts.iter().filter(|&&s| s < ONE_FIXED) {
            for u in [
                s as u32,
                (s as u32).wrapping_sub(1),
                s.wrapping_add(1) as u32,
            ] {
                check(u);
            }
        }
        for _ in 0..200 {
            check(next());
        }
    }

    #[test]
    fn find_gives_the_bin_and_its_ends_of_a_linear_scan() {
        let mut state = 987_654_321u64;
        let mut next = || {
            state = lcg_step(state);
            (state >> 32) as u32
        };
        const MAX: usize = 300;
        let mut words = [0u32; 2 * MAX + 2];
        for round in 0..400 {
            // Tiny tables (fewer than four bins), trailing zero weights (starts past `last`
            // inside the lookup's window), and cells crowded by many small weights next to
            // a huge one (the search goes on past the window).
            let n = match round % 4 {
                0 => 1 + round % 6,
                _ => 1 + next() as usize % MAX,
            };
            let family = (round / 4) % 5;
            let weights: [f64; MAX] = core::array::from_fn(|i| match family {
                0 => next() as f64 + 1.0,
                1 if i + 3 >= n => 0.0,
                1 => next() as f64,
                2 if i == 0 => 1e12,
                2 => 1.0 + (next() % 4) as f64,
                3 => match next() % 4 {
                    0 => 0.0,
                    1 => (next() as f64 / 4e9).powi(8),
                    _ => next() as f64,
                },
                _ => (next() as f64 / 4e9).powi(30),
            });
            if build(&mut words, n, |i| weights[i]).is_none() {
                continue;
            }
            let header = Header::read(&words, n);
            let ranges: [(u64, u64); MAX] = core::array::from_fn(|i| bin_range(&words, n, i));
            let starts: [u64; MAX] = ranges.map(|r| r.0);
            probe_points(&starts[..n], &mut next, |u| {
                let expected = (0..n)
                    .filter(|&i| ranges[i].1 > ranges[i].0 && ranges[i].0 <= u as u64)
                    .max()
                    .unwrap();
                let found = find_with(&words, n, header, u);
                assert_eq!(found.index, expected, "round {round} n {n} u {u}");
                assert_eq!(
                    (found.start, found.end),
                    ranges[expected],
                    "round {round} u {u}"
                );
                assert!(found.start <= u as u64 && (u as u64) < found.end);
                assert_eq!(find_index_with(&words, n, header, u), expected);
            });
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

//! Building the table of [`super::table`] from weights, as a few streaming passes over memory.
//!
//! 1. **Summary** (one pass over the weights, vectorised): the sum `Σ` of the weights in `f64`
//!    over [`LANES`] interleaved lanes (weight `i` goes to lane `i mod 8`; the lanes are added
//!    pairwise at the end) and the last positive weight; for `f32` input the validation
//!    (every bit pattern below +∞'s is a non-negative finite `f32`) is one OR over the bits.
//! 2. **Starts and guide** (blocks of [`BLOCK`] weights, in cache): each weight is mapped once
//!    to fixed point, `q_i = ⌊w_i · F⌉` (the product rounded to the nearest integer, ties to
//!    even), with `F = 2⁵² / Σ`, so that `Σ q_i ≈ 2⁵²`: the unit is 2⁻²⁰ of a code point (if
//!    rounding ever took the total a code point past 2⁵², a slightly smaller `F` is used
//!    instead). The exclusive prefix sums `E_i = Σ_{k<i} q_k` are exact integers (a `u64` add
//!    chain), and bin `i` ideally starts at `⌊E_i / 2²⁰⌋ ≈ ⌊2³² · C_i / Σ⌋`. The guide is a
//!    histogram of the bins' first cells, summed behind the block (see [`GuideWriter`]).
//! 3. **Clamp**, only when some positive weight has `w_i · F < 2²⁰` (less than one code
//!    point, noticed in pass 2): every positive bin keeps at least one code point and enough remain
//!    for the positive bins after it, by one running maximum (see [`clamp_starts`]), and the
//!    guide is written again. Otherwise no clamp can bind and the ideal starts stand.
//!
//! Every step is exact integer arithmetic except the one rounding of `w_i · F` and the lane
//! sum, both IEEE 754 operations without FMA, so the table is the same on every target. The
//! rounding slack `2³² − ⌊E_n / 2²⁰⌋` (zero or one code point) goes to the last positive bin,
//! whose end is 2³² by definition.

use super::validate::validate_f32;
use crate::Error;
use crate::fixed::ONE_FIXED;

/// `2²⁰` as `f64`: a weight scaled below this owns less than one code point.
const ONE_CODE_POINT: f64 = (1u64 << UNIT_BITS) as f64;

/// Interleaved lanes of the weight sum.
pub(crate) const LANES: usize = 8;

/// Weights per block of the start and guide passes (a multiple of [`LANES`]).
const BLOCK: usize = 64;

/// Fixed-point units per code point: `q_i` is in units of 2⁻²⁰ code points.
const UNIT_BITS: u32 = 20;

/// 2⁵²: adding it to `0 ≤ x < 2⁵²` rounds `x` to an integer (round to nearest, ties to even,
/// on every IEEE 754 target), read back from the bits.
const ROUND_MAGIC: f64 = (1u64 << 52) as f64;

/// What the summary pass finds: `Σ w` (lane order, `f64`) and the index of the last positive
/// weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Summary {
    pub sum: f64,
    pub last: usize,
}

/// Weights a table can be built from: `len` values read block by block as `f64`.
pub(crate) trait Weights {
    /// Number of weights.
    fn len(&self) -> usize;
    /// `out[k] = w[first + k]`.
    fn read(&self, first: usize, out: &mut [f64]);
}

impl Weights for [f32] {
    #[inline]
    fn len(&self) -> usize {
        <[f32]>::len(self)
    }

    #[inline]
    fn read(&self, first: usize, out: &mut [f64]) {
        let len = out.len();
        for (o, &w) in out.iter_mut().zip(&self[first..first + len]) {
            *o = w as f64;
        }
    }
}

impl<W: Weights + ?Sized> Weights for &W {
    #[inline]
    fn len(&self) -> usize {
        (**self).len()
    }

    #[inline]
    fn read(&self, first: usize, out: &mut [f64]) {
        (**self).read(first, out)
    }
}

/// `len` weights given by a function of the index (already validated by the caller).
pub(crate) struct WeightFn<F>(pub usize, pub F);

impl<F: Fn(usize) -> f64> Weights for WeightFn<F> {
    #[inline]
    fn len(&self) -> usize {
        self.0
    }

    #[inline]
    fn read(&self, first: usize, out: &mut [f64]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = (self.1)(first + k);
        }
    }
}

/// Adds `values` to [`LANES`] interleaved lanes (the first value has an index ≡ 0 mod
/// [`LANES`]).
#[inline]
fn add_lanes(lanes: &mut [f64; LANES], values: &[f64]) {
    let mut chunks = values.chunks_exact(LANES);
    for chunk in &mut chunks {
        for (lane, &value) in lanes.iter_mut().zip(chunk) {
            *lane += value;
        }
    }
    for (lane, &value) in lanes.iter_mut().zip(chunks.remainder()) {
        *lane += value;
    }
}

/// `((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7))`.
pub(crate) fn finish_lanes(s: &[f64; LANES]) -> f64 {
    ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]))
}

/// The summary of validated weights; `None` when none is positive.
pub(crate) fn summarise(weights: &dyn Weights) -> Option<Summary> {
    let n = weights.len();
    let mut lanes = [0.0f64; LANES];
    let mut block = [0.0f64; BLOCK];
    let mut last = None;
    let mut first = 0;
    while first < n {
        let len = BLOCK.min(n - first);
        let block = &mut block[..len];
        weights.read(first, block);
        add_lanes(&mut lanes, block);
        if let Some(k) = block.iter().rposition(|&w| w > 0.0) {
            last = Some(first + k);
        }
        first += len;
    }
    Some(Summary {
        sum: finish_lanes(&lanes),
        last: last?,
    })
}

/// An `f32` weight, or its bit pattern.
pub(crate) trait F32Weight: Copy {
    /// The bit pattern.
    fn bits(self) -> u32;
}

impl F32Weight for f32 {
    #[inline(always)]
    fn bits(self) -> u32 {
        self.to_bits()
    }
}

impl F32Weight for u32 {
    #[inline(always)]
    fn bits(self) -> u32 {
        self
    }
}

/// The summary of validated `f32` weights (the same sum and last index as [`summarise`]);
/// `None` when none is positive.
pub(crate) fn summary_f32<T: F32Weight>(weights: &[T]) -> Option<Summary> {
    let mut lanes = [0.0f64; LANES];
    let mut chunks = weights.chunks_exact(LANES);
    for chunk in &mut chunks {
        for (lane, &w) in lanes.iter_mut().zip(chunk) {
            *lane += f32::from_bits(w.bits()) as f64;
        }
    }
    for (lane, &w) in lanes.iter_mut().zip(chunks.remainder()) {
        *lane += f32::from_bits(w.bits()) as f64;
    }
    Some(Summary {
        sum: finish_lanes(&lanes),
        last: weights
            .iter()
            .rposition(|&w| f32::from_bits(w.bits()) > 0.0)?,
    })
}

/// Validates `f32` weights and summarises them: [`validate_f32`] and [`summary_f32`], with
/// [`Error::ZeroTotal`] when none is positive.
pub(crate) fn summarise_f32(what: &'static str, weights: &[f32]) -> Result<Summary, Error> {
    validate_f32(what, weights)?;
    summary_f32(weights).ok_or(Error::ZeroTotal { what })
}

/// The fixed-point factor `F = 2⁵² / Σ`, so that `E_i / 2²⁰ ≈ 2³² · C_i / Σ` (exactly, when the
/// weights and their sum are exact in the unit: `[1, 3]` starts its second bin at 2³⁰).
fn scale_factor(summary: &Summary) -> f64 {
    (1u64 << 52) as f64 / summary.sum
}

/// The factor when [`scale_factor`]'s table would end past 2³² (rounding every `q_i` up and a
/// lane sum below the exact one can add up to about `n` units; it takes `n ≈ 2⁴⁰` uniform
/// weights for that to reach one code point): `(2⁵² − n) / (Σ · (1 + (n + 64) · 2⁻⁵²))`.
///
/// Why then `Σ q_i ≤ 2⁵²`: the lane sum is within a relative `(n/8 + 3) · 2⁻⁵³` of the exact
/// sum of the weights (Higham, *Accuracy and Stability of Numerical Algorithms*, §4.2), so the
/// denominator bounds the exact sum from above even after its own two roundings; the division
/// and each product `w_i · F` add a relative 2⁻⁵³ each, and rounding each `q_i` to an integer
/// adds at most ½, which the `− n` pays for. [`write_table`] still checks the total and halves
/// `F` if it were ever exceeded, so the table's guarantees never rest on this bound.
fn safe_scale_factor(n: usize, summary: &Summary) -> f64 {
    let budget = ((1u64 << 52) - n as u64) as f64;
    let bound = summary.sum * (1.0 + (n as f64 + 64.0) * f64::EPSILON);
    budget / bound
}

/// Builds the table of `n = weights.len() ≥ 1` weights with summary `summary` (from
/// [`summarise`] or [`summarise_f32`] of the same weights) into `words[..2n + 2]`.
///
/// The weights are read through `dyn Weights`, one call per block of [`BLOCK`]: the passes are
/// compiled once, not once per kind of weights (which matters on a Cortex-M0's flash).
pub(crate) fn write_table(words: &mut [u32], weights: &dyn Weights, summary: &Summary) {
    let n = weights.len();
    let (starts, guide) = words[..2 * n + 2].split_at_mut(n);
    write_starts::<true>(starts, guide, weights, summary);
}

/// [`write_table`] for `n` weights kept in the table's own guide words (`words[n..2n]`, as
/// `f32` bits, summarised by `summary`): the starts first, then the guide over them.
pub(crate) fn write_table_over_guide(words: &mut [u32], n: usize, summary: &Summary) {
    let (starts, guide) = words[..2 * n + 2].split_at_mut(n);
    let (weights, _) = guide.split_at(n);
    let weights = F32Bits(weights);
    // Read from the guide words, written only after the starts (the weights are then done).
    write_starts::<false>(starts, &mut [], &weights, summary);
    let mut writer = GuideWriter::new(n);
    for block in starts[..=summary.last].chunks(BLOCK) {
        writer.add(guide, block);
    }
    writer.finish(guide, summary.last);
}

/// [`write_table`] for `n` `f32` weights kept (as bits) in the table's own start words
/// `words[..n]`, summarised by `summary`, whose smallest positive weight is `least`: each
/// block of weights is read just before its starts overwrite it, and the guide is written in
/// the same pass, so the table is one pass over `2n` words. The table is the one
/// [`write_table`] writes for those weights.
///
/// Returns `false` when this pass does not apply: a clamp may bind (`least` has less than one
/// code point of units; then nothing is written), or the rounded total ran past 2³² (all but
/// impossible: see [`safe_scale_factor`]; then the start words are overwritten and the
/// weights lost). The caller then writes the weights again, e.g. into the guide words for
/// [`write_table_over_guide`], which handles both cases.
pub(crate) fn write_table_in_place(
    words: &mut [u32],
    n: usize,
    summary: &Summary,
    least: f32,
) -> bool {
    let factor = scale_factor(summary);
    let least_units = least as f64 * factor;
    if least_units.is_nan() || least_units < ONE_CODE_POINT {
        return false;
    }
    let (starts, guide) = words[..2 * n + 2].split_at_mut(n);
    let ideal = write_ideal_starts::<true>(starts, guide, summary.last, None, factor);
    if ideal.total >> UNIT_BITS > ONE_FIXED {
        return false;
    }
    starts[summary.last + 1..].fill(u32::MAX);
    true
}

/// `f32` weights kept as their bit patterns.
struct F32Bits<'a>(&'a [u32]);

impl Weights for F32Bits<'_> {
    #[inline]
    fn len(&self) -> usize {
        self.0.len()
    }

    #[inline]
    fn read(&self, first: usize, out: &mut [f64]) {
        let len = out.len();
        for (o, &bits) in out.iter_mut().zip(&self.0[first..first + len]) {
            *o = f32::from_bits(bits) as f64;
        }
    }
}

/// The starts of the table (and, with `GUIDE`, its guide; see [`GuideWriter`]).
fn write_starts<const GUIDE: bool>(
    starts: &mut [u32],
    guide: &mut [u32],
    weights: &dyn Weights,
    summary: &Summary,
) {
    let n = weights.len();
    let last = summary.last;
    let mut factor = scale_factor(summary);
    let mut attempt = 0;
    let below_one = loop {
        let ideal = write_ideal_starts::<GUIDE>(starts, guide, last, Some(weights), factor);
        if ideal.total >> UNIT_BITS <= ONE_FIXED {
            break ideal.below_one;
        }
        // Past 2³²: all but impossible (see `safe_scale_factor`), and never twice.
        factor = match attempt {
            0 => safe_scale_factor(n, summary),
            _ => factor * 0.5,
        };
        attempt += 1;
    };
    // A clamp may bind only when a positive weight has less than one code point of units.
    if below_one {
        clamp_starts::<GUIDE>(starts, guide, last, weights, factor);
    }
    // Bins past the last positive one start at 2³², stored as 2³² − 1; never read.
    starts[last + 1..].fill(u32::MAX);
}

/// `⌊w · F⌉` for `0 ≤ w · F < 2⁵²`: adding 2⁵² rounds to an integer, read from the bits.
#[inline(always)]
fn units(w: f64, factor: f64) -> u64 {
    (w * factor + ROUND_MAGIC)
        .to_bits()
        .wrapping_sub(ROUND_MAGIC.to_bits())
}

/// What the start pass finds: `E` over the bins it wrote, and whether some positive weight
/// has fewer than 2²⁰ units (less than one code point), so that a clamp may bind.
struct Ideal {
    total: u64,
    below_one: bool,
}

/// `quanta[k] = ⌊values[k] · F⌉` ([`units`]); returns whether a positive value has fewer
/// than 2²⁰ units, and `Σ quanta`. "Fewer" is tested as `0 < w` and `w · F < 2²⁰` (then
/// `⌊w · F⌉ ≤ 2²⁰`, so it may report a value with exactly 2²⁰ units too, which only costs a
/// clamp pass that binds nowhere). Branch-free and in `f64` compares, so it vectorises.
#[inline(always)]
fn quantise(values: &[f64], quanta: &mut [u64], factor: f64) -> (bool, u64) {
    let (mut below, mut sum) = (false, 0u64);
    for (q, &w) in quanta.iter_mut().zip(values) {
        *q = units(w, factor);
        below |= (w > 0.0) & (w * factor < ONE_CODE_POINT);
        sum += *q;
    }
    (below, sum)
}

/// [`quantise`] of `f32` weights given as bits, without the test for fewer than 2²⁰ units
/// (the caller has ruled that out); returns `Σ quanta`.
#[inline(always)]
fn quantise_bits(bits: &[u32], quanta: &mut [u64], factor: f64) -> u64 {
    let mut sum = 0u64;
    for (q, &w) in quanta.iter_mut().zip(bits) {
        *q = units(f32::from_bits(w) as f64, factor);
        sum += *q;
    }
    sum
}

/// The start pass over bins `0 ..= last`: `starts[i] = ⌊E_i / 2²⁰⌋` (mod 2³²; below 2³²
/// unless a clamp is needed, see [`clamp_starts`], which then rewrites them), and the guide of
/// those starts.
///
/// `weights: None` reads each block's weights from the start words themselves (as `f32`
/// bits), just before they are overwritten, and does not look for weights below one code
/// point (the caller has ruled them out): see [`write_table_in_place`].
fn write_ideal_starts<const GUIDE: bool>(
    starts: &mut [u32],
    guide: &mut [u32],
    last: usize,
    weights: Option<&dyn Weights>,
    factor: f64,
) -> Ideal {
    let n = starts.len();
    let mut total = 0u64;
    let mut below_one = false;
    let mut values = [0.0f64; BLOCK];
    let mut quanta = [0u64; BLOCK];
    let mut writer = GuideWriter::new(n);
    for (block, starts) in starts[..=last].chunks_mut(BLOCK).enumerate() {
        let len = starts.len();
        let (values, quanta) = (&mut values[..len], &mut quanta[..len]);
        let sum = match weights {
            Some(weights) => {
                weights.read(block * BLOCK, values);
                let (below, sum) = quantise(values, quanta, factor);
                below_one |= below;
                sum
            }
            None => quantise_bits(starts, quanta, factor),
        };
        if !GUIDE {
            for (start, &q) in starts.iter_mut().zip(quanta.iter()) {
                *start = (total >> UNIT_BITS) as u32;
                total += q;
            }
            continue;
        }
        // The block's last bin starts at most at the block's end, which bounds its cells.
        let end = total + sum;
        let highest = (end >> UNIT_BITS).min(u32::MAX as u64) as u32;
        let counts = writer.clear_to(guide, first_cell(highest, n));
        for k in 0..len {
            let ideal = (total >> UNIT_BITS) as u32;
            starts[k] = ideal;
            counts[first_cell(ideal, n)] += 1;
            total += quanta[k];
        }
        writer.sum_to(guide, first_cell(starts[len - 1], n));
    }
    if GUIDE {
        writer.finish(guide, last);
    }
    Ideal { total, below_one }
}

/// [`write_table`] appended to `out` (feature `alloc`): the words are pushed in the order they
/// are produced (the starts block by block, then the guide block by block from the starts
/// just pushed), so a new `Vec` is never zero-filled first. The same words as
/// [`write_table`].
#[cfg(feature = "alloc")]
pub(crate) fn push_table(out: &mut alloc::vec::Vec<u32>, weights: &dyn Weights, summary: &Summary) {
    let n = weights.len();
    let base = out.len();
    let last = summary.last;
    let mut factor = scale_factor(summary);
    let mut attempt = 0;
    let below_one = loop {
        let ideal = push_ideal_starts(out, last, weights, factor);
        if ideal.total >> UNIT_BITS <= ONE_FIXED {
            break ideal.below_one;
        }
        // As in `write_starts`.
        out.truncate(base);
        factor = match attempt {
            0 => safe_scale_factor(n, summary),
            _ => factor * 0.5,
        };
        attempt += 1;
    };
    if below_one {
        clamp_starts::<false>(&mut out[base..], &mut [], last, weights, factor);
    }
    out.resize(base + n, u32::MAX);
    push_guide(out, base, n, last);
}

/// The ideal starts of bins `0 ..= last` pushed onto `out` (as [`write_ideal_starts`] without
/// the guide).
#[cfg(feature = "alloc")]
fn push_ideal_starts(
    out: &mut alloc::vec::Vec<u32>,
    last: usize,
    weights: &dyn Weights,
    factor: f64,
) -> Ideal {
    let mut total = 0u64;
    let mut below_one = false;
    let mut values = [0.0f64; BLOCK];
    let mut quanta = [0u64; BLOCK];
    let mut starts = [0u32; BLOCK];
    let mut first = 0;
    while first <= last {
        let len = BLOCK.min(last + 1 - first);
        let (values, quanta, starts) = (&mut values[..len], &mut quanta[..len], &mut starts[..len]);
        weights.read(first, values);
        below_one |= quantise(values, quanta, factor).0;
        for (start, &q) in starts.iter_mut().zip(quanta.iter()) {
            *start = (total >> UNIT_BITS) as u32;
            total += q;
        }
        out.extend_from_slice(starts);
        first += len;
    }
    Ideal { total, below_one }
}

/// Pushes the guide of the table whose `n` starts are `out[base..base + n]` (bins past `last`
/// included), then its two header words: the words [`GuideWriter`] writes, computed a block of
/// [`BLOCK`] cells at a time. The bins whose first cell lies in the block are a run of
/// consecutive bins (the first cells do not decrease), counted into the block's histogram,
/// whose prefix sums are the block's entries.
#[cfg(feature = "alloc")]
fn push_guide(out: &mut alloc::vec::Vec<u32>, base: usize, n: usize, last: usize) {
    let mut counts = [0u32; BLOCK];
    // The next bin to count, the bins counted minus one (wrapping before the first), and the
    // OR of the spans (see `GuideWriter::spans`).
    let (mut bin, mut running, mut spans) = (0usize, u32::MAX, 0u32);
    let mut cell = 0;
    while cell < n {
        let len = BLOCK.min(n - cell);
        let end = cell + len;
        let counts = &mut counts[..len];
        counts.fill(0);
        {
            let starts = &out[base..=base + last];
            while bin < starts.len() {
                let at = first_cell(starts[bin], n);
                if at >= end {
                    break;
                }
                counts[at - cell] += 1;
                bin += 1;
            }
        }
        for (k, count) in counts.iter_mut().enumerate() {
            running = running.wrapping_add(*count);
            // guide[0] − 0 = h[0] − 1 enters the widest span (see `GuideWriter::sum_to`).
            spans |= if cell + k == 0 { running } else { *count };
            *count = running;
        }
        out.extend_from_slice(counts);
        cell = end;
    }
    let spans = spans | (last as u32 - out[base + 2 * n - 1]);
    out.push(last as u32);
    out.push(first_step(u32::BITS - spans.leading_zeros()));
}

/// The clamps of the start of the bin after the `j`-th positive one, `e_j = min(max(ideal_j,
/// e_{j−1} + 1), 2³² − (P − j))` with `e_0 = 0` and `P` positive bins, as one running maximum
/// in `t_j = e_j − j`: `t_j = min(max(0, max_{k ≤ j} (ideal_k − k)), 2³² − P)`, because
/// `min(max(a, min(b, c)), c) = min(max(a, b), c)`. A zero weight leaves the count, hence
/// `ideal − j`, unchanged. Writes the clamped starts of bins `0 ..= last` and their guide.
///
/// When every positive weight has at least one code point's worth of units, no clamp binds:
/// each positive bin raises `ideal` by at least one, so `ideal_j − j` never falls, and the
/// last positive bin starts below 2³², so with one code point per remaining positive bin
/// `ideal_j ≤ 2³² − (P − j)`.
fn clamp_starts<const GUIDE: bool>(
    starts: &mut [u32],
    guide: &mut [u32],
    last: usize,
    weights: &dyn Weights,
    factor: f64,
) {
    let n = starts.len();
    let mut values = [0.0f64; BLOCK];
    let mut positives = 0i64;
    for (block, starts) in starts[..=last].chunks(BLOCK).enumerate() {
        let values = &mut values[..starts.len()];
        weights.read(block * BLOCK, values);
        positives += values.iter().filter(|&&w| w > 0.0).count() as i64;
    }
    let ceiling = ONE_FIXED as i64 - positives;
    let (mut seen, mut running, mut total) = (0i64, 0i64, 0u64);
    let mut writer = GuideWriter::new(n);
    for (block, starts) in starts[..=last].chunks_mut(BLOCK).enumerate() {
        let values = &mut values[..starts.len()];
        weights.read(block * BLOCK, values);
        for (start, &w) in starts.iter_mut().zip(values.iter()) {
            let ideal = (total >> UNIT_BITS) as i64;
            running = running.max(ideal - seen);
            *start = (running.min(ceiling) + seen) as u32;
            seen += (w > 0.0) as i64;
            total += units(w, factor);
        }
        if GUIDE {
            writer.add(guide, starts);
        }
    }
    if GUIDE {
        writer.finish(guide, last);
    }
}

/// The first guide cell `a` whose first code point `c_a = ⌈a · 2³² / n⌉` a bin starting at
/// `start` owns or precedes: `⌊(start · n + 2³² − n) / 2³²⌋`, at most `n` (`start < 2³²`,
/// `n < 2³²`, so the sum is below 2⁶⁴).
#[inline(always)]
pub(crate) fn first_cell(start: u32, n: usize) -> usize {
    let n = n as u64;
    ((start as u64 * n + (ONE_FIXED - n)) >> 32) as usize
}

/// The guide, written while the starts stream by: `guide[j]` = the bin of code point `c_j =
/// ⌈j · 2³² / n⌉`, `guide[n]` = `last`, `guide[n + 1]` = the first search step for the widest
/// cell.
///
/// Bin `i` starts at or before `c_j` exactly when `j ≥ a_i` (its first cell, [`first_cell`]),
/// and `a` is non-decreasing, so `guide[j] = max{i ≤ last : a_i ≤ j} = #{i ≤ last : a_i ≤ j} −
/// 1`: a histogram `h` of the `a_i`, then its prefix sums; cell `j` spans `guide[j + 1] −
/// guide[j] = h[j + 1]` bins. Cells are cleared just before the first bin lands in them and
/// summed as soon as no later bin can (its cell is below the latest bin's), so the guide is
/// written in the same pass, while it is in cache. Free of data-dependent branches.
struct GuideWriter {
    n: usize,
    /// Cells `[0, cleared)` are counting.
    cleared: usize,
    /// Cells `[0, summed)` hold their final guide entry.
    summed: usize,
    /// Bins counted in the summed cells, minus one.
    running: u32,
    /// The bitwise OR of the spans `guide[j] − guide[j − 1]` of the summed cells (with
    /// `guide[−1] = 0`): it has as many bits as the widest span, which is all the search
    /// needs.
    spans: u32,
}

impl GuideWriter {
    fn new(n: usize) -> Self {
        GuideWriter {
            n,
            cleared: 0,
            summed: 0,
            running: 0,
            spans: 0,
        }
    }

    /// Counts the next bins, starting at `starts` (non-decreasing, and not below any start
    /// added before).
    #[inline]
    fn add(&mut self, guide: &mut [u32], starts: &[u32]) {
        let Some(&highest) = starts.last() else {
            return;
        };
        let highest = first_cell(highest, self.n);
        let counts = self.clear_to(guide, highest);
        for &start in starts {
            counts[first_cell(start, self.n)] += 1;
        }
        // No later bin lands below this block's highest cell.
        self.sum_to(guide, highest);
    }

    /// Clears the cells up to `highest` (at most `n`) for counting, and returns the counts.
    #[inline]
    fn clear_to<'a>(&mut self, guide: &'a mut [u32], highest: usize) -> &'a mut [u32] {
        if highest >= self.cleared {
            guide[self.cleared..=highest].fill(0);
            self.cleared = highest + 1;
        }
        &mut guide[..=self.n]
    }

    /// Turns the counts of cells `[summed, end)` into guide entries.
    #[inline]
    fn sum_to(&mut self, guide: &mut [u32], end: usize) {
        // `running` is the bins counted so far minus one (wrapping before the first).
        let (mut running, mut spans) = (self.running, self.spans);
        if self.summed == 0 && end > 0 {
            // guide[0] − 0 = h[0] − 1 enters the widest span as the tables always had it.
            running = guide[0].wrapping_sub(1);
            spans = running;
            guide[0] = running;
            self.summed = 1;
        }
        let cells = &mut guide[self.summed.min(end)..end];
        // Indexed: two instructions per cell fewer than `iter_mut` (callgrind).
        #[allow(clippy::needless_range_loop)]
        for k in 0..cells.len() {
            let count = cells[k];
            running = running.wrapping_add(count);
            spans |= count;
            cells[k] = running;
        }
        self.summed = self.summed.max(end);
        (self.running, self.spans) = (running, spans);
    }

    /// Clears and sums the cells after the last bin's, and writes the header words.
    fn finish(mut self, guide: &mut [u32], last: usize) {
        let n = self.n;
        if self.cleared < n {
            guide[self.cleared..n].fill(0);
        }
        self.sum_to(guide, n);
        let spans = self.spans | (last as u32 - guide[n - 1]);
        guide[n] = last as u32;
        // Cell j searches guide[j] ..= guide[j + 1]: `widest + 1` bins, ⌈log₂(widest + 1)⌉
        // steps, the bit length of the widest span, which is that of `spans`.
        guide[n + 1] = first_step(u32::BITS - spans.leading_zeros());
    }
}

/// The first step `2^(steps − 1)` of a search of `steps ≤ 32` steps, and 1 for none: one
/// probe too many (it fails, as the cell's bin is the answer) spares every search the test
/// for an empty loop.
pub(crate) fn first_step(steps: u32) -> u32 {
    ((1u64 << steps.min(32) >> 1) as u32).max(1)
}

/// Summarises and builds the table of `n` validated weights given as a function of the index
/// into `words[..2n + 2]`; returns `Σ w`, or `None` (nothing written) when none is positive.
pub(crate) fn build(words: &mut [u32], n: usize, weight: impl Fn(usize) -> f64) -> Option<f64> {
    let weights = WeightFn(n, weight);
    let summary = summarise(&weights)?;
    write_table(words, &weights, &summary);
    Some(summary.sum)
}

/// [`build`] for callers that summed the weights themselves (`total`, and `positives` of them
/// positive): `None` (nothing written) when none is positive, else the table, and `total`
/// back. The table is the same as [`build`]'s: it sums the weights its own way.
pub(crate) fn build_with_total(
    words: &mut [u32],
    n: usize,
    total: f64,
    positives: u64,
    weight: impl Fn(usize) -> f64,
) -> Option<f64> {
    if positives == 0 || !(total > 0.0 && total.is_finite()) {
        return None;
    }
    build(words, n, weight).map(|_| total)
}

#[cfg(test)]
mod tests {
    extern crate std;
    use std::vec;
    use std::vec::Vec;

    use super::*;

    /// The table as the module documentation defines it, computed the plain way: every
    /// prefix sum, clamp and guide entry one at a time (the guide by searching the starts).
    fn reference(weights: &[f64], factor: f64) -> Vec<u32> {
        let n = weights.len();
        let positives = weights.iter().filter(|&&w| w > 0.0).count() as i64;
        let last = weights.iter().rposition(|&w| w > 0.0).unwrap();
        let mut starts = vec![u32::MAX; n];
        let (mut total, mut seen, mut running) = (0u64, 0i64, 0i64);
        for i in 0..=last {
            let ideal = (total >> UNIT_BITS) as i64;
            running = running.max(ideal - seen);
            starts[i] = (running.min(ONE_FIXED as i64 - positives) + seen) as u32;
            seen += (weights[i] > 0.0) as i64;
            total += units(weights[i], factor);
        }
        let bin_of = |u: u64| (0..=last).rev().find(|&i| starts[i] as u64 <= u).unwrap();
        let mut words = starts.clone();
        let guide: Vec<u32> = (0..n)
            .map(|j| bin_of((j as u64 * ONE_FIXED).div_ceil(n as u64)) as u32)
            .collect();
        let mut widest = guide[0];
        for j in 1..n {
            widest = widest.max(guide[j] - guide[j - 1]);
        }
        widest = widest.max(last as u32 - guide[n - 1]);
        words.extend_from_slice(&guide);
        words.push(last as u32);
        words.push(first_step(u32::BITS - widest.leading_zeros()));
        words
    }

    /// The table by [`write_table`], checked against the other writers of the same table:
    /// [`push_table`] (after some words already in the `Vec`), and, for weights that are
    /// `f32`s, [`write_table_in_place`] (when it applies) and [`write_table_over_guide`].
    fn built(weights: &[f64], summary: &Summary) -> Vec<u32> {
        let n = weights.len();
        let mut words = vec![0x5A5A_5A5Au32; 2 * n + 2];
        write_table(&mut words, &WeightFn(n, |i| weights[i]), summary);
        // `push_table` exists only with `alloc` (the `Vec` constructors use it).
        #[cfg(feature = "alloc")]
        {
            let mut pushed = vec![7u32, 8, 9];
            push_table(&mut pushed, &WeightFn(n, |i| weights[i]), summary);
            assert_eq!(&pushed[3..], &words[..], "push_table");
        }
        if weights.iter().all(|&w| w as f32 as f64 == w) {
            let bits: Vec<u32> = weights.iter().map(|&w| (w as f32).to_bits()).collect();
            let mut over_guide = vec![0xA5A5_A5A5u32; 2 * n + 2];
            over_guide[n..2 * n].copy_from_slice(&bits);
            write_table_over_guide(&mut over_guide, n, summary);
            assert_eq!(over_guide, words, "write_table_over_guide");
            let mut in_place = vec![0xA5A5_A5A5u32; 2 * n + 2];
            in_place[..n].copy_from_slice(&bits);
            let factor = scale_factor(summary);
            let least = weights
                .iter()
                .filter(|&&w| w > 0.0)
                .fold(f64::INFINITY, |a, &w| a.min(w));
            let applies = least * factor >= ONE_CODE_POINT;
            let total: u64 = weights.iter().map(|&w| units(w, factor)).sum();
            let fits = total >> UNIT_BITS <= ONE_FIXED;
            assert_eq!(
                write_table_in_place(&mut in_place, n, summary, least as f32),
                applies && fits
            );
            if applies && fits {
                assert_eq!(in_place, words, "write_table_in_place");
            }
        }
        words
    }

    fn next(state: &mut u64) -> u64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        *state >> 11
    }

    /// Random weight families: uniform, with zeros, heavy-tailed (many below one code point),
    /// a single huge weight among tiny ones, and all equal.
    fn family(kind: u64, n: usize, state: &mut u64) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let u = next(state) as f64 / (1u64 << 53) as f64;
                match kind {
                    0 => u + 1e-3,
                    1 if next(state).is_multiple_of(3) => 0.0,
                    1 => u,
                    2 => (u as f32).powi(40) as f64,
                    3 if i == n / 2 => 1e30,
                    3 => u * 1e-3,
                    _ => 1.0,
                }
            })
            .collect()
    }

    #[test]
    fn the_fast_and_clamped_passes_build_the_table_the_definition_gives() {
        let mut state = 99;
        for round in 0..600 {
            let n = 1 + (next(&mut state) % 300) as usize;
            let mut weights = family(round % 5, n, &mut state);
            if (round / 5) % 2 == 1 {
                // `f32` weights, so that the in-place and over-the-guide writers apply too.
                weights.iter_mut().for_each(|w| *w = *w as f32 as f64);
            }
            if weights.iter().all(|&w| w <= 0.0) {
                weights[n - 1] = 1.0;
            }
            let summary = summarise(&WeightFn(n, |i| weights[i])).unwrap();
            let factor = scale_factor(&summary);
            assert_eq!(
                built(&weights, &summary),
                reference(&weights, factor),
                "round {round}"
            );
        }
    }

    #[test]
    fn a_total_past_two_pow_52_is_caught_and_rebuilt_with_the_safe_factor() {
        // A sum reported 4× too small makes the first factor 4× too large: the pass must notice
        // and fall back to `safe_scale_factor` (still too large here), then halve it twice.
        let weights = [1.0, 2.0, 0.0, 3.0, 4.0];
        let mut summary = summarise(&WeightFn(5, |i| weights[i])).unwrap();
        summary.sum *= 0.25;
        let words = built(&weights, &summary);
        let factor = safe_scale_factor(5, &summary) * 0.25;
        assert_eq!(words, reference(&weights, factor));
        let (starts, rest) = words.split_at(5);
        assert_eq!((starts[2], starts[3]), (starts[3], starts[3]));
        assert!(starts[0] < starts[1] && starts[1] < starts[3] && starts[3] < starts[4]);
        assert_eq!(rest[5], 4);
    }

    #[test]
    fn f32_summary_matches_the_generic_one_and_rejects_every_bad_pattern() {
        let mut state = 5;
        for n in [1usize, 7, 8, 9, 64, 65, 1000] {
            let weights: Vec<f32> = (0..n)
                .map(|_| match next(&mut state) % 4 {
                    0 => 0.0,
                    _ => (next(&mut state) % 1000) as f32 * 0.37,
                })
                .chain([1.0])
                .collect();
            let generic = summarise(&WeightFn(n + 1, |i| weights[i] as f64)).unwrap();
            assert_eq!(summarise_f32("w", &weights).unwrap(), generic);
        }
        for bad in [
            f32::NAN,
            f32::INFINITY,
            -1.0,
            f32::NEG_INFINITY,
            -f32::MIN_POSITIVE,
        ] {
            let e = summarise_f32("w", &[1.0, 3.0, bad, 2.0]).unwrap_err();
            assert!(
                matches!(
                    e,
                    Error::NonFinite { index: 2, .. } | Error::Negative { index: 2, .. }
                ),
                "{bad}: {e:?}"
            );
        }
        let with_negative_zero = summarise_f32("w", &[-0.0, 2.0, -0.0]).unwrap();
        assert_eq!((with_negative_zero.sum, with_negative_zero.last), (2.0, 1));
        assert!(matches!(
            summarise_f32("w", &[0.0, -0.0]),
            Err(Error::ZeroTotal { .. })
        ));
    }
}

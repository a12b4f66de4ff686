//! The storage of a 2D distribution ([`super::Discrete2D`], [`super::EnvMap`]) and how it is
//! built: one table per row, each followed by the row's weight sum, then the marginal over the
//! rows built from those sums.
//!
//! | words | content |
//! |---|---|
//! | `0 .. 2R + 2` | the marginal table over the `R` rows (see [`super::table`]) |
//! | then, per row `r` | row `r`'s conditional table (`2C + 2` words), then `Σ_c w(c, r)` as the two halves of an `f64` (low word first) |
//!
//! Each row's table and sum depend on that row's weights only, so rows are built (or rebuilt)
//! independently, each summed once; the marginal reads the stored sums, scaled by a row
//! factor (the row's solid angle for an environment map).

use super::build;
use super::table::table_len;
use super::validate::{check_shape, offset_index, pixel_of_channel, validate_f32};
use crate::Error;

/// Rec. 709 luminance weights, `Y = 0.2126 R + 0.7152 G + 0.0722 B` (linear RGB).
pub(crate) const LUMINANCE: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// Words of one row: its table (`2C + 2`) and its sum (2).
pub(crate) const fn row_words(columns: usize) -> Option<usize> {
    match table_len(columns) {
        Some(table) => table.checked_add(2),
        None => None,
    }
}

/// Words of a `columns × rows` grid: `(2R + 2) + R · (2C + 4)`; `None` on overflow.
pub(crate) const fn checked_words_2d(columns: usize, rows: usize) -> Option<usize> {
    let (Some(marginal), Some(row)) = (table_len(rows), row_words(columns)) else {
        return None;
    };
    match rows.checked_mul(row) {
        Some(conditionals) => marginal.checked_add(conditionals),
        None => None,
    }
}

/// The sum of row `row`, stored after its table in `conditionals` (the words past the
/// marginal).
pub(crate) fn row_sum(conditionals: &[u32], columns: usize, row: usize) -> f64 {
    let stride = 2 * columns + 4;
    let at = row * stride + stride - 2;
    let bits = conditionals[at] as u64 | (conditionals[at + 1] as u64) << 32;
    f64::from_bits(bits)
}

/// The values of a grid, row by row.
pub(crate) trait Grid {
    /// Number of columns.
    fn columns(&self) -> usize;
    /// What the values are called in errors (`"weights"`, `"pixels"`).
    fn what(&self) -> &'static str;
    /// Writes row `row`'s table into `table` ([`super::table::table_len`]`(columns)` words)
    /// and returns the row's weight sum; a row without a positive weight gets a uniform
    /// table (never chosen: the marginal gives it no code points) and sum 0. A grid not
    /// validated beforehand checks the row first ([`Error::NonFinite`] / [`Error::Negative`]
    /// naming the first bad value of the whole grid; `table` may be overwritten then).
    fn write_row(&self, row: usize, table: &mut [u32]) -> Result<f64, Error>;
}

/// A uniform table over `columns` bins, for a row that is never chosen.
fn write_uniform(table: &mut [u32], columns: usize) {
    build::build(table, columns, |_| 1.0);
}

/// Row-major `f32` weights; `validated`: checked by the caller, else each row is checked as
/// it is built.
pub(crate) struct F32Grid<'a> {
    pub values: &'a [f32],
    pub columns: usize,
    pub what: &'static str,
    pub validated: bool,
}

impl<'a> F32Grid<'a> {
    /// `values` as a grid of `columns × rows` (checked: [`Error::SizeMismatch`] names `what`);
    /// `validated` says whether every value was checked already (otherwise each row is
    /// checked as it is built, while it is in cache).
    pub(crate) fn new(
        what: &'static str,
        columns: usize,
        rows: usize,
        values: &'a [f32],
        validated: bool,
    ) -> Result<Self, Error> {
        check_shape(what, columns, rows, values.len())?;
        Ok(F32Grid {
            values,
            columns,
            what,
            validated,
        })
    }

    /// The weights of row `row`.
    pub(crate) fn row(&self, row: usize) -> &[f32] {
        &self.values[row * self.columns..(row + 1) * self.columns]
    }
}

impl Grid for F32Grid<'_> {
    fn columns(&self) -> usize {
        self.columns
    }

    fn what(&self) -> &'static str {
        self.what
    }

    fn write_row(&self, row: usize, table: &mut [u32]) -> Result<f64, Error> {
        let weights = self.row(row);
        if !self.validated {
            // The row is then in cache for the summary pass.
            validate_f32(self.what, weights).map_err(|e| offset_index(e, row * self.columns))?;
        }
        Ok(match build::summary_f32(weights) {
            Some(summary) => {
                build::write_table(table, &weights, &summary);
                summary.sum
            }
            None => {
                write_uniform(table, self.columns);
                0.0
            }
        })
    }
}

/// Row-major linear RGB pixels, weighted by their Rec. 709 luminance `Y = 0.2126 R + 0.7152 G
/// + 0.0722 B`, computed in `f64` and rounded to `f32` (up to the smallest positive `f32`
/// when it would round to 0); `validated` as for [`F32Grid`] (bad channels are named
/// `pixels[pixel]`).
pub(crate) struct RgbGrid<'a> {
    pub pixels: &'a [[f32; 3]],
    pub columns: usize,
    pub validated: bool,
}

/// Pixels per block of [`luminance_row`]: a multiple of [`build::LANES`].
const PIXEL_BLOCK: usize = 64;

/// The bits of the `f32` luminance of `[r, g, b]`: `(0.2126 r + 0.7152 g) + 0.0722 b` in `f64`
/// (no FMA), rounded to `f32`; a positive luminance below the smallest `f32` stays positive
/// (the pixel stays reachable): it becomes that smallest `f32`, 2⁻¹⁴⁹.
///
/// That is `y` raised to 2⁻¹⁴⁹ when `0 < y < 2⁻¹⁴⁹`, before the rounding: `y ≥ 2⁻¹⁴⁹` rounds
/// to a positive `f32` as it is, and every `0 < y < 2⁻¹⁴⁹` rounds to 0 or to 2⁻¹⁴⁹. A black
/// pixel's `y` is ±0 (its sign is never read). Branch-free `f64` compares and a maximum, so
/// the loop over a block vectorises.
#[inline(always)]
fn luminance_bits([r, g, b]: [f32; 3]) -> u32 {
    const SMALLEST: f64 = f32::from_bits(1) as f64;
    let y = LUMINANCE[0] * r as f64 + LUMINANCE[1] * g as f64 + LUMINANCE[2] * b as f64;
    let floor = if y > 0.0 { SMALLEST } else { 0.0 };
    let y = if y < floor { floor } else { y };
    (y as f32).to_bits()
}

/// What [`luminance_row`] finds besides the luminances.
struct RowScan {
    /// The summary of the luminances ([`build::summary_f32`]'s), `None` when none is positive.
    summary: Option<build::Summary>,
    /// The smallest positive luminance (∞ when none is positive).
    least: f32,
    /// Whether every channel is a non-negative finite `f32` other than `-0.0` (the fast
    /// check of [`validate_f32`]); when not, the full check decides.
    clean: bool,
}

/// One pass over a row of pixels, a block of [`PIXEL_BLOCK`] at a time while it is in cache:
/// the luminances (as `f32` bits) into `out`, the channels' validation as an OR of their bit
/// patterns (see [`validate_f32`]), and the luminances' summary in the lanes
/// [`build::summary_f32`] uses (the same sum and last positive index, bit for bit) and their
/// smallest positive value.
fn luminance_row(pixels: &[[f32; 3]], out: &mut [u32]) -> RowScan {
    const LANES: usize = build::LANES;
    let mut lanes = [0.0f64; LANES];
    let mut least = [f32::INFINITY; LANES];
    let (mut flags, mut any) = (0u32, 0u32);
    let mut last = None;
    for (block, (pixels, out)) in pixels
        .chunks(PIXEL_BLOCK)
        .zip(out.chunks_mut(PIXEL_BLOCK))
        .enumerate()
    {
        for &channel in pixels.as_flattened() {
            let bits = channel.to_bits();
            flags |= bits.wrapping_add(1 << 23);
            any |= bits;
        }
        for (slot, &pixel) in out.iter_mut().zip(pixels) {
            *slot = luminance_bits(pixel);
        }
        // Weight `i` of the row in lane `i mod 8`, in order: blocks start at multiples of 8.
        // The smallest positive luminance by compares and selects, so that it vectorises.
        let add = |lane: &mut f64, least: &mut f32, bits: u32| {
            let value = f32::from_bits(bits);
            *lane += value as f64;
            *least = if (value > 0.0) & (value < *least) {
                value
            } else {
                *least
            };
        };
        let mut chunks = out.chunks_exact(LANES);
        for chunk in &mut chunks {
            for ((lane, least), &bits) in lanes.iter_mut().zip(least.iter_mut()).zip(chunk) {
                add(lane, least, bits);
            }
        }
        for ((lane, least), &bits) in lanes
            .iter_mut()
            .zip(least.iter_mut())
            .zip(chunks.remainder())
        {
            add(lane, least, bits);
        }
        if let Some(k) = out.iter().rposition(|&bits| f32::from_bits(bits) > 0.0) {
            last = Some(block * PIXEL_BLOCK + k);
        }
    }
    RowScan {
        summary: last.map(|last| build::Summary {
            sum: build::finish_lanes(&lanes),
            last,
        }),
        least: least
            .iter()
            .fold(f32::INFINITY, |a, &b| if b < a { b } else { a }),
        clean: (flags | any) >> 31 == 0,
    }
}

impl Grid for RgbGrid<'_> {
    fn columns(&self) -> usize {
        self.columns
    }

    fn what(&self) -> &'static str {
        "pixels"
    }

    /// One pass computes the luminances (into the row's start words), checks the channels and
    /// sums the luminances; a second writes the starts over the luminances and the guide with
    /// them ([`build::write_table_in_place`]). When that does not apply (a luminance below one
    /// code point of the row), the luminances are computed again, into the guide words, for
    /// [`build::write_table_over_guide`].
    fn write_row(&self, row: usize, table: &mut [u32]) -> Result<f64, Error> {
        let columns = self.columns;
        let pixels = &self.pixels[row * columns..(row + 1) * columns];
        let scan = luminance_row(pixels, &mut table[..columns]);
        if !self.validated && !scan.clean {
            validate_f32("pixels", pixels.as_flattened())
                .map_err(|e| offset_index(pixel_of_channel(e, 3), row * columns))?;
        }
        let Some(summary) = scan.summary else {
            write_uniform(table, columns);
            return Ok(0.0);
        };
        if !build::write_table_in_place(table, columns, &summary, scan.least) {
            for (slot, &pixel) in table[columns..2 * columns].iter_mut().zip(pixels) {
                *slot = luminance_bits(pixel);
            }
            build::write_table_over_guide(table, columns, &summary);
        }
        Ok(summary.sum)
    }
}

/// Writes row `row`'s table and sum into its `region` ([`row_words`]`(columns)` words).
pub(crate) fn write_row_region<G: Grid>(
    grid: &G,
    row: usize,
    region: &mut [u32],
) -> Result<(), Error> {
    let (table, sum) = region.split_at_mut(region.len() - 2);
    let total = grid.write_row(row, table)?;
    let bits = total.to_bits();
    sum.copy_from_slice(&[bits as u32, (bits >> 32) as u32]);
    Ok(())
}

/// Writes the table and the sum of each row in `rows` (a row without a positive weight gets
/// a uniform table, never chosen, and sum 0), then the marginal over `row_factor(r) ·
/// sum(r)` for all `R` rows. `words` holds [`checked_words_2d`] words. Returns the marginal's
/// weight sum, or [`Error::ZeroTotal`] (the rows written, the marginal not) when no row has
/// a positive weight, or the first bad value of an unvalidated grid.
pub(crate) fn write_grid<G: Grid>(
    words: &mut [u32],
    grid: &G,
    row_count: usize,
    rows: impl IntoIterator<Item = usize>,
    row_factor: impl Fn(usize) -> f64,
) -> Result<f64, Error> {
    let columns = grid.columns();
    let stride = 2 * columns + 4;
    let conditionals = &mut words[2 * row_count + 2..];
    for row in rows {
        write_row_region(
            grid,
            row,
            &mut conditionals[row * stride..(row + 1) * stride],
        )?;
    }
    write_marginal(words, columns, row_count, row_factor, grid.what())
}

/// [`write_grid`] of every row into a `Vec` that holds no words yet (feature `alloc`): each
/// row's words are added (zeroed, in cache) just before they are written, so the storage is
/// never zero-filled as a whole first.
#[cfg(feature = "alloc")]
pub(crate) fn push_grid<G: Grid>(
    out: &mut alloc::vec::Vec<u32>,
    grid: &G,
    row_count: usize,
    row_factor: impl Fn(usize) -> f64,
) -> Result<f64, Error> {
    let columns = grid.columns();
    let needed = checked_words_2d(columns, row_count).ok_or(Error::CapacityExceeded {
        what: "cdf storage",
        needed: usize::MAX,
        capacity: 0,
    })?;
    out.clear();
    out.try_reserve_exact(needed)
        .map_err(|_| Error::CapacityExceeded {
            what: "cdf storage",
            needed,
            capacity: 0,
        })?;
    let stride = 2 * columns + 4;
    out.resize(2 * row_count + 2, 0);
    for row in 0..row_count {
        let at = out.len();
        out.resize(at + stride, 0);
        write_row_region(grid, row, &mut out[at..])?;
    }
    write_marginal(out, columns, row_count, row_factor, grid.what())
}

/// Marks every row of the `columns × rows` grid in `words` as not built: its stored sum is a
/// NaN, which no build writes and [`write_marginal`] rejects.
pub(crate) fn mark_rows_unbuilt(words: &mut [u32], columns: usize, rows: usize) {
    let stride = 2 * columns + 4;
    let nan = f64::NAN.to_bits();
    for row in words[2 * rows + 2..].chunks_exact_mut(stride).take(rows) {
        row[stride - 2] = nan as u32;
        row[stride - 1] = (nan >> 32) as u32;
    }
}

/// The marginal of the `columns × rows` grid in `words` (the rows and their sums written)
/// over `row_factor(r) · sum(r)`; returns its weight sum. Errors: [`Error::BadTable`] naming
/// the sum of a row that was not built (see [`mark_rows_unbuilt`]), [`Error::ZeroTotal`]
/// (naming `what`) when no row has a positive weight.
pub(crate) fn write_marginal(
    words: &mut [u32],
    columns: usize,
    row_count: usize,
    row_factor: impl Fn(usize) -> f64,
    what: &'static str,
) -> Result<f64, Error> {
    let (marginal, conditionals) = words.split_at_mut(2 * row_count + 2);
    let stride = 2 * columns + 4;
    for row in 0..row_count {
        let sum = row_sum(conditionals, columns, row);
        if !(sum.is_finite() && sum >= 0.0) {
            let index = 2 * row_count + 2 + row * stride + stride - 2;
            return Err(Error::BadTable {
                what: "rows",
                index,
                value: conditionals[row * stride + stride - 2],
                reason: "a row was not built (its weight sum is not stored)",
            });
        }
    }
    let conditionals = &*conditionals;
    let weights = build::WeightFn(row_count, |r| {
        row_factor(r) * row_sum(conditionals, columns, r)
    });
    let summary = build::summarise(&weights).ok_or(Error::ZeroTotal { what })?;
    build::write_table(marginal, &weights, &summary);
    Ok(summary.sum)
}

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
    /// Writes row `row`'s table into `table` ([`super::table::table_len`]`(columns)` words)
    /// and returns the row's weight sum; a row without a positive weight gets a uniform
    /// table (never chosen: the marginal gives it no code points) and sum 0.
    fn write_row(&self, row: usize, table: &mut [u32]) -> f64;
}

/// A uniform table over `columns` bins, for a row that is never chosen.
fn write_uniform(table: &mut [u32], columns: usize) {
    build::build(table, columns, |_| 1.0);
}

/// Row-major `f32` weights (validated by the caller).
pub(crate) struct F32Grid<'a> {
    pub values: &'a [f32],
    pub columns: usize,
}

impl F32Grid<'_> {
    /// The weights of row `row`.
    pub(crate) fn row(&self, row: usize) -> &[f32] {
        &self.values[row * self.columns..(row + 1) * self.columns]
    }
}

impl Grid for F32Grid<'_> {
    fn columns(&self) -> usize {
        self.columns
    }

    fn write_row(&self, row: usize, table: &mut [u32]) -> f64 {
        let weights = self.row(row);
        match build::summary_f32(weights) {
            Some(summary) => {
                build::write_table(table, &weights, &summary);
                summary.sum
            }
            None => {
                write_uniform(table, self.columns);
                0.0
            }
        }
    }
}

/// Row-major linear RGB pixels (validated by the caller), weighted by their Rec. 709
/// luminance `Y = 0.2126 R + 0.7152 G + 0.0722 B`, computed in `f64` and rounded to `f32`
/// (up to the smallest positive `f32` when it would round to 0).
pub(crate) struct RgbGrid<'a> {
    pub pixels: &'a [[f32; 3]],
    pub columns: usize,
}

impl Grid for RgbGrid<'_> {
    fn columns(&self) -> usize {
        self.columns
    }

    /// The luminances are computed once, into the words the row's guide will take, and the
    /// table is built from there (starts first, then the guide over them).
    fn write_row(&self, row: usize, table: &mut [u32]) -> f64 {
        let columns = self.columns;
        let pixels = &self.pixels[row * columns..(row + 1) * columns];
        let luminance = &mut table[columns..2 * columns];
        for (slot, &[r, g, b]) in luminance.iter_mut().zip(pixels) {
            let y = LUMINANCE[0] * r as f64 + LUMINANCE[1] * g as f64 + LUMINANCE[2] * b as f64;
            // A positive luminance below the smallest f32 stays positive (the pixel stays
            // reachable): it becomes that smallest f32.
            let bits = (y as f32).to_bits();
            *slot = bits | (bits == 0 && y > 0.0) as u32;
        }
        match build::summary_f32(&*luminance) {
            Some(summary) => {
                build::write_table_over_guide(table, columns, &summary);
                summary.sum
            }
            None => {
                write_uniform(table, columns);
                0.0
            }
        }
    }
}

/// Writes the table and the sum of each row in `rows` (a row without a positive weight gets
/// a uniform table, never chosen, and sum 0), then the marginal over `row_factor(r) ·
/// sum(r)` for all `R` rows. `words` holds [`checked_words_2d`] words. Returns the marginal's
/// weight sum, or [`Error::ZeroTotal`] (the rows written, the marginal not) when no row has
/// a positive weight; callers check that first.
pub(crate) fn write_grid<G: Grid>(
    words: &mut [u32],
    grid: &G,
    row_count: usize,
    rows: impl IntoIterator<Item = usize>,
    row_factor: impl Fn(usize) -> f64,
) -> Result<f64, Error> {
    let columns = grid.columns();
    let stride = 2 * columns + 4;
    let (marginal, conditionals) = words.split_at_mut(2 * row_count + 2);
    for row in rows {
        let region = &mut conditionals[row * stride..(row + 1) * stride];
        let (table, sum) = region.split_at_mut(stride - 2);
        let total = grid.write_row(row, table);
        let bits = total.to_bits();
        sum.copy_from_slice(&[bits as u32, (bits >> 32) as u32]);
    }
    let conditionals = &*conditionals;
    let weights = build::WeightFn(row_count, |r| {
        row_factor(r) * row_sum(conditionals, columns, r)
    });
    let summary = build::summarise(&weights).ok_or(Error::ZeroTotal { what: "weights" })?;
    build::write_table(marginal, &weights, &summary);
    Ok(summary.sum)
}

//! The checks every distribution's constructors run, in one place: shapes and bin counts,
//! the caller's weights (finite, non-negative, one positive), the capacity of the storage, and
//! (for `from_table`) the invariants of a table built elsewhere.
//!
//! Every check returns a typed [`Error`] naming what is wrong and where (`weights[3]`, the
//! needed and available words …), and none writes anything. A rebuild validates first, then
//! builds, so on error the distribution is left as it was. The 2D constructors
//! (`Discrete2D::new_in`, `EnvMap::new_in` / `from_rgb_in` and their `Vec` forms) check each
//! row as they build it, while the row is in cache: on error the rows before the bad value
//! have been written into the storage, which the error drops (or, for a borrowed buffer,
//! which no distribution describes).

use super::storage::CdfStorageMut;
use crate::Error;

/// A table's bin count must be positive and fit the `u32` guide entries.
pub(crate) fn check_bins(what: &'static str, bins: usize) -> Result<(), Error> {
    if bins == 0 {
        Err(Error::Empty { what })
    } else if bins as u64 > u32::MAX as u64 {
        Err(Error::CapacityExceeded {
            what,
            needed: bins,
            capacity: u32::MAX as usize,
        })
    } else {
        Ok(())
    }
}

/// `storage.words_for(needed)`, with a capacity failure reported as an [`Error`].
pub(crate) fn words_for<S: CdfStorageMut + ?Sized>(
    storage: &mut S,
    needed: usize,
) -> Result<&mut [u32], Error> {
    storage
        .words_for(needed)
        .map_err(|capacity| Error::CapacityExceeded {
            what: "cdf storage",
            needed,
            capacity,
        })
}

/// Checks the grid's shape against the number of values given.
pub(crate) fn check_shape(
    what: &'static str,
    columns: usize,
    rows: usize,
    values: usize,
) -> Result<(), Error> {
    check_bins(what, columns)?;
    check_bins(what, rows)?;
    let expected = columns.checked_mul(rows).ok_or(Error::CapacityExceeded {
        what,
        needed: usize::MAX,
        capacity: values,
    })?;
    if expected != values {
        return Err(Error::SizeMismatch {
            what,
            expected,
            actual: values,
        });
    }
    Ok(())
}

/// Checks the shape and the row-major `weights` (finite, non-negative, one positive).
pub(crate) fn validate_grid(
    what: &'static str,
    columns: usize,
    rows: usize,
    weights: &[f32],
) -> Result<(), Error> {
    check_shape(what, columns, rows, weights.len())?;
    if validate_f32(what, weights)? {
        Ok(())
    } else {
        Err(Error::ZeroTotal { what })
    }
}

/// An error naming `what[index]` of a part that starts at `base`, renamed to the whole.
pub(crate) fn offset_index(error: Error, base: usize) -> Error {
    match error {
        Error::NonFinite { what, index, value } => Error::NonFinite {
            what,
            index: base + index,
            value,
        },
        Error::Negative { what, index, value } => Error::Negative {
            what,
            index: base + index,
            value,
        },
        other => other,
    }
}

/// Checks the shape and the values (`channels` per pixel, flattened): finite, non-negative,
/// one positive; a bad value is reported as `pixels[pixel]`.
pub(crate) fn validate_pixels(
    width: usize,
    height: usize,
    pixels: usize,
    values: &[f32],
    channels: usize,
) -> Result<(), Error> {
    check_shape("pixels", width, height, pixels)?;
    match validate_f32("pixels", values) {
        Ok(true) => Ok(()),
        Ok(false) => Err(Error::ZeroTotal { what: "pixels" }),
        Err(error) => Err(pixel_of_channel(error, channels)),
    }
}

/// An error naming channel `index` of flattened pixels, renamed to its pixel.
pub(crate) fn pixel_of_channel(error: Error, channels: usize) -> Error {
    match error {
        Error::NonFinite { what, index, value } => Error::NonFinite {
            what,
            index: index / channels,
            value,
        },
        Error::Negative { what, index, value } => Error::Negative {
            what,
            index: index / channels,
            value,
        },
        other => other,
    }
}

/// Validates vertex values (finite, ≥ 0) and returns the interval weights' total and the
/// number of intervals of positive area, for intervals `[v(k), v(k + 1)]`.
pub(crate) fn validate_vertices(what: &'static str, values: &[f32]) -> Result<(f64, u64), Error> {
    for (index, &value) in values.iter().enumerate() {
        check_weight(what, index, value)?;
    }
    let (mut total, mut positives) = (0.0f64, 0u64);
    for pair in values.windows(2) {
        let area = 0.5 * (pair[0] as f64 + pair[1] as f64);
        total += area;
        positives += (area > 0.0) as u64;
    }
    if positives == 0 {
        return Err(Error::ZeroTotal { what });
    }
    Ok((total, positives))
}

/// Checks `f32` weights: every one finite and non-negative (-0.0 counts as zero). Returns
/// whether one is positive. Errors: [`Error::NonFinite`] / [`Error::Negative`] naming the
/// first bad `what[index]`.
pub(crate) fn validate_f32(what: &'static str, weights: &[f32]) -> Result<bool, Error> {
    // Non-negative finite f32s are exactly the bit patterns in [0, 0x7F80_0000): the sign bit
    // is clear in `bits` and in `bits + 2²³` for them, and set in one of the two for any
    // other value (negatives, -0.0 included, and ±∞ and NaN). Those take the full check,
    // which names the first bad weight and accepts -0.0 as a zero weight.
    let (flags, any) = weights.iter().fold((0u32, 0u32), |(flags, any), &w| {
        let bits = w.to_bits();
        (flags | bits.wrapping_add(1 << 23), any | bits)
    });
    if (flags | any) >> 31 == 0 {
        return Ok(any != 0);
    }
    for (index, &value) in weights.iter().enumerate() {
        check_weight(what, index, value)?;
    }
    Ok(weights.iter().any(|&w| w > 0.0))
}

/// Checks one weight: NaN or ±∞ → [`Error::NonFinite`], negative → [`Error::Negative`]
/// (`-0.0` counts as zero), naming `what[index]` and the value.
pub(crate) fn check_weight(what: &'static str, index: usize, value: f32) -> Result<(), Error> {
    if !value.is_finite() {
        Err(Error::NonFinite { what, index, value })
    } else if value < 0.0 {
        Err(Error::Negative { what, index, value })
    } else {
        Ok(())
    }
}

/// An [`Error::BadTable`] for word `index` of the table `what`.
fn bad_table(what: &'static str, index: usize, value: u32, reason: &'static str) -> Error {
    Error::BadTable {
        what,
        index,
        value,
        reason,
    }
}

/// Checks that `words[..2n + 2]` hold a table of `n ≥ 1` bins as [`super::table`] lays it out
/// and [`super::build`] writes it, so that every lookup in it is the one the module
/// documents: `start[0] = 0`; the starts non-decreasing up to `last < n` and `2³² − 1` past
/// it; `guide[j]` the bin holding code point `⌈j · 2³² / n⌉`; the search's first step the
/// one the widest guide cell needs. Errors name the offending word as `what[offset + k]`.
/// O(n): one walk over the starts and the guide together.
pub(crate) fn check_table(
    what: &'static str,
    words: &[u32],
    n: usize,
    offset: usize,
) -> Result<(), Error> {
    use super::build::{first_cell, first_step};
    let bad = |k: usize, reason| bad_table(what, offset + k, words[k], reason);
    let (starts, rest) = words[..2 * n + 2].split_at(n);
    let (guide, header) = rest.split_at(n);
    let last = header[0] as usize;
    if last >= n {
        return Err(bad(2 * n, "the last positive bin is past the table"));
    }
    if starts[0] != 0 {
        return Err(bad(0, "the first bin does not start at 0"));
    }
    for i in 1..=last {
        if starts[i] < starts[i - 1] {
            return Err(bad(i, "the starts decrease"));
        }
    }
    for (i, &start) in starts.iter().enumerate().skip(last + 1) {
        if start != u32::MAX {
            return Err(bad(
                i,
                "a bin past the last positive one does not start at 2³² − 1",
            ));
        }
    }
    // guide[j] = the largest i ≤ last whose first guide cell is at most j.
    let (mut bin, mut spans, mut previous) = (0usize, 0u32, 0u32);
    for (j, &entry) in guide.iter().enumerate() {
        while bin < last && first_cell(starts[bin + 1], n) <= j {
            bin += 1;
        }
        if entry as usize != bin {
            return Err(bad(
                n + j,
                "the guide does not point at the bin of its cell",
            ));
        }
        spans |= if j == 0 { entry } else { entry - previous };
        previous = entry;
    }
    spans |= last as u32 - previous;
    if header[1] != first_step(u32::BITS - spans.leading_zeros()) {
        return Err(bad(2 * n + 1, "the search step does not fit the guide"));
    }
    Ok(())
}

/// The number of bins `n` of a 1D table of `words` words (`2n + 2`, `n ≥ 1`).
pub(crate) fn bins_of_table(what: &'static str, words: usize) -> Result<usize, Error> {
    if words < 4 || !words.is_multiple_of(2) {
        return Err(Error::SizeMismatch {
            what,
            expected: (words.max(4) - 2) / 2 * 2 + 2,
            actual: words,
        });
    }
    let n = (words - 2) / 2;
    check_bins(what, n)?;
    Ok(n)
}

/// Checks that a table loaded for `expected` words has exactly that many.
pub(crate) fn check_table_len(
    what: &'static str,
    expected: usize,
    words: &[u32],
) -> Result<(), Error> {
    if words.len() != expected {
        return Err(Error::SizeMismatch {
            what,
            expected,
            actual: words.len(),
        });
    }
    Ok(())
}

/// Checks that bin `k` of a checked table has code points exactly when its weight
/// `positive`: the word reported is `start[k]`, at `what[offset + k]`.
pub(crate) fn check_bin_support(
    what: &'static str,
    words: &[u32],
    n: usize,
    offset: usize,
    k: usize,
    positive: bool,
) -> Result<(), Error> {
    let (start, end) = super::table::bin_range(words, n, k);
    if (end > start) != positive {
        return Err(bad_table(
            what,
            offset + k.min(n - 1),
            words[k],
            if positive {
                "a bin with positive weight owns no code point"
            } else {
                "a bin with zero weight owns code points"
            },
        ));
    }
    Ok(())
}

/// The `f32` stored at word `index` of a table, checked finite and non-negative.
pub(crate) fn table_value(what: &'static str, words: &[u32], index: usize) -> Result<f32, Error> {
    let value = f32::from_bits(words[index]);
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(bad_table(
            what,
            index,
            words[index],
            "a stored value is negative or not finite",
        ))
    }
}

/// The `f64` stored in words `index` (low half) and `index + 1`, checked finite and
/// non-negative.
pub(crate) fn table_sum(what: &'static str, words: &[u32], index: usize) -> Result<f64, Error> {
    let value = f64::from_bits(words[index] as u64 | (words[index + 1] as u64) << 32);
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(bad_table(
            what,
            index,
            words[index],
            "a stored sum is negative or not finite",
        ))
    }
}

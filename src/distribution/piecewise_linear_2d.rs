//! A bilinearly interpolated density on `[0, 1)²` from a grid of vertex values: Mitsuba 3's
//! `Marginal2D` without its extra parameters (W. Jakob, `core/distr_2d.h`), on the crate's
//! fixed-point tables and caller storage.

use core::hint::select_unpredictable;

use glam::{UVec2, Vec2};

use super::piecewise_linear::{
    bin_of, code_point_midpoint, fraction_bits, linear_cdf, linear_density, linear_position,
    offset_in_bin, position_in_bin, step_up_in_bin, unit_interval,
};
use super::storage::{CdfStorage, CdfStorageMut};
use super::table::{self, Header, table_len};
use super::validate::{
    check_bin_support, check_bins, check_shape, check_table, check_table_len, table_value,
    validate_f32, words_for,
};
use crate::Error;
use crate::fixed::{INV_2_POW_32, ONE_FIXED, clamp_unit_vec2};

/// Words of storage a [`PiecewiseLinear2D`] over a `columns × rows` grid of vertex values
/// needs: the values, one running row integral per value (relative to the largest row
/// integral), and the marginal's table over the
/// `rows − 1` row intervals, `2 · columns · rows + 2(rows − 1) + 2`; 0 for a grid smaller than
/// 2 × 2 (which the constructor rejects), `usize::MAX` on overflow.
///
/// ```
/// assert_eq!(vzorek::distribution::storage_words_linear_2d(3, 2), 16);
/// ```
pub const fn storage_words_linear_2d(columns: usize, rows: usize) -> usize {
    if columns < 2 || rows < 2 {
        return 0;
    }
    let Some(grid) = columns.checked_mul(rows) else {
        return usize::MAX;
    };
    let Some(twice) = grid.checked_mul(2) else {
        return usize::MAX;
    };
    match table_len(rows - 1) {
        Some(marginal) => match twice.checked_add(marginal) {
            Some(total) => total,
            None => usize::MAX,
        },
        None => usize::MAX,
    }
}

/// A density on `[0, 1)²` that interpolates a `columns × rows` grid of vertex values
/// bilinearly (row-major values, `x` along columns at `i/(columns − 1)`, `y` along rows at
/// `j/(rows − 1)`): `p(x, y) ∝ f(x, y)`, stored in `S`. For tabulated
/// data that is smooth (measured BRDF slices, textures' densities) where
/// [`PiecewiseConstant2D`](super::PiecewiseConstant2D) would show its cells.
///
/// Sampling (as Mitsuba 3's `Marginal2D`): `y` by the marginal `∫ f(x, y) dx`, which is
/// piecewise linear in `y` with vertex values the row integrals `M(j)` (a
/// [`PiecewiseLinear1D`](super::PiecewiseLinear1D) over them: fixed-point CDF of the row
/// intervals, linear warp inside); then `x` by the conditional at that `y`, whose CDF is the
/// interpolation `(1 − t_y) C_j + t_y C_{j+1}` of the two vertex rows' running integrals
/// (searched in `f64`), and the linear warp of the interpolated values inside the chosen
/// cell. Every square root takes a clamped argument (rgl-epfl/brdf-loader#4 was a `sqrt` of a
/// negative rounding error in `Marginal2D::sample`), and the pdf returned is the density of
/// exactly this procedure (the marginal's fixed-point interval probability, the
/// interpolated conditional CDF's cell width, and the linear densities), which equals
/// `f / ∫f` up to the rounding of the stored running integrals. Storage:
/// [`storage_words_linear_2d`]`(columns, rows)` words.
///
/// # Storage
///
/// `S:` [`CdfStorage`] is where the words live: `&mut [u32]` ([`new_in`](Self::new_in)),
/// owned const-capacity [`PiecewiseLinear2DOwned<N>`] ([`new_owned`](Self::new_owned), seen
/// unsized as [`PiecewiseLinear2DView`]), `Vec<u32>` with feature `alloc`
/// ([`from_values`](Self::from_values)), or a read-only `&[u32]` / `&'static [u32]` table
/// written by an earlier build ([`from_table`](Self::from_table)).
///
/// ```
/// use glam::Vec2;
/// use vzorek::distribution::{PiecewiseLinear2D, storage_words_linear_2d};
/// let mut buffer = [0u32; storage_words_linear_2d(2, 2)];
/// // f = x + y on the unit square (corner values 0, 1, 1, 2): ∫f = 1, p = f.
/// let p = PiecewiseLinear2D::new_in(2, 2, &[0.0, 1.0, 1.0, 2.0], &mut buffer[..]).unwrap();
/// assert!((p.pdf(Vec2::new(0.25, 0.5)) - 0.75).abs() < 1e-6);
/// let (point, pdf) = p.sample(Vec2::new(0.3, 0.6));
/// assert!((pdf - (point.x + point.y)).abs() < 1e-5);
/// assert!((p.invert(point) - Vec2::new(0.3, 0.6)).abs().max_element() < 1e-6);
/// ```
#[derive(Clone, Debug)]
pub struct PiecewiseLinear2D<S: ?Sized> {
    columns: usize,
    rows: usize,
    header: Header,
    total: f64,
    storage: S,
}

/// A [`PiecewiseLinear2D`] in owned, const-capacity storage of `N` words
/// ([`storage_words_linear_2d`]`(columns, rows)`).
pub type PiecewiseLinear2DOwned<const N: usize> = PiecewiseLinear2D<heapless::Vec<u32, N>>;

/// The unsized view of a [`PiecewiseLinear2DOwned`], independent of `N`.
pub type PiecewiseLinear2DView = PiecewiseLinear2D<heapless::VecView<u32>>;

impl<S: CdfStorageMut> PiecewiseLinear2D<S> {
    /// Builds the density of the row-major vertex `values` (`columns × rows` of them) in
    /// `storage` ([`storage_words_linear_2d`] words).
    ///
    /// # Errors
    ///
    /// - [`Error::Invalid`]: fewer than two columns or two rows (zero rows included).
    /// - [`Error::SizeMismatch`]: `values.len() ≠ columns · rows`.
    /// - [`Error::NonFinite`] / [`Error::Negative`]: naming the first bad `values[index]`.
    /// - [`Error::ZeroTotal`]: the interpolated density is zero everywhere.
    /// - [`Error::CapacityExceeded`]: `storage` holds fewer than
    ///   [`storage_words_linear_2d`]`(columns, rows)` words.
    ///
    /// ```
    /// use vzorek::{Error, distribution::PiecewiseLinear2D};
    /// let mut buffer = [0u32; 64];
    /// let e = PiecewiseLinear2D::new_in(2, 0, &[], &mut buffer[..]).unwrap_err();
    /// assert!(matches!(e, Error::Invalid { .. }));
    /// let e = PiecewiseLinear2D::new_in(2, 2, &[1.0, 1.0, f32::NAN, 1.0], &mut buffer[..]);
    /// assert!(matches!(e, Err(Error::NonFinite { what: "values", index: 2, .. })));
    /// ```
    pub fn new_in(
        columns: usize,
        rows: usize,
        values: &[f32],
        mut storage: S,
    ) -> Result<Self, Error> {
        if columns < 2 || rows < 2 {
            return Err(Error::Invalid {
                what: "values",
                reason: "a piecewise-linear grid needs at least 2 × 2 vertex values",
            });
        }
        check_shape("values", columns, rows, values.len())?;
        check_bins("values", rows - 1)?;
        // Finite and ≥ 0, the first bad index reported; a zero row is fine, only an all-zero
        // grid is an error (below).
        validate_f32("values", values)?;
        let words = words_for(&mut storage, storage_words_linear_2d(columns, rows))?;
        let grid = columns * rows;
        let (value_words, rest) = words.split_at_mut(grid);
        let (running, marginal) = rest.split_at_mut(grid);
        for (word, value) in value_words.iter_mut().zip(values) {
            *word = value.to_bits();
        }
        // Running integrals C_j(k) = Σ_{i<k} (f(i, j) + f(i + 1, j))/2, divided by the largest
        // row integral (so that tiny values do not underflow the f32 store: only ratios of
        // them are used) and stored as f32.
        let largest = values
            .chunks_exact(columns)
            .map(row_sum)
            .fold(0.0f64, f64::max);
        if largest <= 0.0 {
            return Err(Error::ZeroTotal { what: "values" });
        }
        let scale = 1.0 / largest;
        for (row, chunk) in values.chunks_exact(columns).enumerate() {
            let mut sum = 0.0f64;
            running[row * columns] = 0.0f32.to_bits();
            for i in 1..columns {
                sum += 0.5 * (chunk[i - 1] as f64 + chunk[i] as f64);
                running[row * columns + i] = ((sum * scale) as f32).to_bits();
            }
        }
        let row_integral = |j: usize| f32::from_bits(running[j * columns + columns - 1]) as f64;
        let area = |j: usize| 0.5 * (row_integral(j) + row_integral(j + 1));
        let (mut total, mut positives) = (0.0f64, 0u64);
        for j in 0..rows - 1 {
            total += area(j);
            positives += (area(j) > 0.0) as u64;
        }
        let total = table::build_with_total(marginal, rows - 1, total, positives, area)
            .ok_or(Error::ZeroTotal { what: "values" })?
            * largest;
        let header = Header::read(marginal, rows - 1);
        Ok(Self {
            columns,
            rows,
            header,
            total,
            storage,
        })
    }
}

impl<S: CdfStorage> PiecewiseLinear2D<S> {
    /// Loads the `columns × rows` density whose table another build wrote: the
    /// [`table`](Self::table) words (exactly [`storage_words_linear_2d`]`(columns, rows)`), in
    /// any storage, a read-only `&[u32]` or `&'static [u32]` included. Nothing is written.
    ///
    /// Checked in O(columns · rows): the stored vertex values finite and non-negative; each
    /// row's running integrals starting at 0, finite and non-decreasing, rising only over a
    /// cell with a positive value; the marginal's table as
    /// [`Discrete1D::from_table`](super::Discrete1D::from_table) checks one, a row interval
    /// owning code points exactly when its area is positive. The integral is recomputed from
    /// the stored values, as the build computed it.
    ///
    /// # Errors
    ///
    /// - [`Error::Invalid`]: fewer than two columns or two rows.
    /// - [`Error::SizeMismatch`]: the table is not [`storage_words_linear_2d`]`(columns, rows)`
    ///   words.
    /// - [`Error::BadTable`]: naming the first word that breaks an invariant, its value and
    ///   the invariant.
    ///
    /// ```
    /// use glam::Vec2;
    /// use vzorek::distribution::{PiecewiseLinear2D, storage_words_linear_2d};
    /// let mut buffer = [0u32; storage_words_linear_2d(2, 2)];
    /// let built = PiecewiseLinear2D::new_in(2, 2, &[0.0, 1.0, 1.0, 2.0], &mut buffer[..]).unwrap();
    /// let loaded = PiecewiseLinear2D::from_table(2, 2, built.table()).unwrap();
    /// let u = Vec2::new(0.3, 0.6);
    /// assert_eq!((loaded.sample(u), loaded.integral()), (built.sample(u), built.integral()));
    /// ```
    pub fn from_table(columns: usize, rows: usize, table: S) -> Result<Self, Error> {
        if columns < 2 || rows < 2 {
            return Err(Error::Invalid {
                what: "table",
                reason: "a piecewise-linear grid needs at least 2 × 2 vertex values",
            });
        }
        let words = table.words();
        check_table_len("table", storage_words_linear_2d(columns, rows), words)?;
        let grid = columns * rows;
        let cells_y = rows - 1;
        let mut largest = 0.0f64;
        for row in 0..rows {
            let base = row * columns;
            for i in 0..columns {
                table_value("table", words, base + i)?;
            }
            let chunk = |i: usize| f32::from_bits(words[base + i]);
            let running = grid + base;
            if words[running] != 0 {
                return Err(bad_table(
                    words,
                    running,
                    "a row's running integral does not start at 0",
                ));
            }
            for i in 1..columns {
                let previous = f32::from_bits(words[running + i - 1]);
                let value = table_value("table", words, running + i)?;
                let rises = value > previous;
                if value < previous || (rises && chunk(i - 1) as f64 + chunk(i) as f64 <= 0.0) {
                    return Err(bad_table(
                        words,
                        running + i,
                        "a running integral falls, or rises over a cell of zero values",
                    ));
                }
            }
            let row_values: &[u32] = &words[base..base + columns];
            largest = largest.max(row_sum_bits(row_values));
        }
        let marginal = &words[2 * grid..];
        check_table("table", marginal, cells_y, 2 * grid)?;
        let row_integral =
            |j: usize| f32::from_bits(words[grid + j * columns + columns - 1]) as f64;
        let mut total = 0.0f64;
        for j in 0..cells_y {
            let area = 0.5 * (row_integral(j) + row_integral(j + 1));
            check_bin_support("table", marginal, cells_y, 2 * grid, j, area > 0.0)?;
            total += area;
        }
        Ok(Self {
            columns,
            rows,
            header: Header::read(marginal, cells_y),
            total: total * largest,
            storage: table,
        })
    }

    /// The storage back.
    pub fn into_storage(self) -> S {
        self.storage
    }
}

impl<const N: usize> PiecewiseLinear2D<heapless::Vec<u32, N>> {
    /// Builds in owned storage of `N` words (at least
    /// [`storage_words_linear_2d`]`(columns, rows)`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn new_owned(columns: usize, rows: usize, values: &[f32]) -> Result<Self, Error> {
        Self::new_in(columns, rows, values, heapless::Vec::new())
    }

    /// The unsized view, independent of `N`.
    pub fn as_view(&self) -> &PiecewiseLinear2DView {
        self
    }
}

#[cfg(feature = "alloc")]
impl PiecewiseLinear2D<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_values(columns: usize, rows: usize, values: &[f32]) -> Result<Self, Error> {
        Self::new_in(columns, rows, values, alloc::vec::Vec::new())
    }
}

/// Where [`PiecewiseLinear2D::locate`] puts a sample: `y`, its marginal density and the row's
/// reused fraction, the interpolated row there, its running integral `total`, the target
/// `(u.x + ½ code point) · total` and the column cell `column` whose running integrals
/// `[start, end)` hold it.
struct Located<'a> {
    y: f32,
    marginal: f64,
    reused_y: u32,
    total: f64,
    target: f64,
    column: usize,
    start: f64,
    end: f64,
    row: InterpolatedRow<'a>,
}

/// The integral of one row of vertex values, `Σ (f(i) + f(i + 1))/2`, summed in order in `f64`.
fn row_sum(chunk: &[f32]) -> f64 {
    chunk
        .windows(2)
        .map(|w| 0.5 * (w[0] as f64 + w[1] as f64))
        .sum()
}

/// [`row_sum`] of values stored as `f32` bits (the same sum, term by term).
fn row_sum_bits(chunk: &[u32]) -> f64 {
    chunk
        .windows(2)
        .map(|w| 0.5 * (f32::from_bits(w[0]) as f64 + f32::from_bits(w[1]) as f64))
        .sum()
}

/// An [`Error::BadTable`] for word `index` of `words`.
fn bad_table(words: &[u32], index: usize, reason: &'static str) -> Error {
    Error::BadTable {
        what: "table",
        index,
        value: words[index],
        reason,
    }
}

/// A row of the grid interpolated at `t_y` between vertex rows `j` and `j + 1`: the two rows'
/// values and running integrals as slices of `columns` words each, cut once.
struct InterpolatedRow<'a> {
    values: (&'a [u32], &'a [u32]),
    running: (&'a [u32], &'a [u32]),
    j: usize,
    t: f64,
}

/// Rows `j` and `j + 1` of a row-major block of `columns`-word rows.
#[inline]
fn two_rows(words: &[u32], j: usize, columns: usize) -> (&[u32], &[u32]) {
    let (first, rest) = words[j * columns..].split_at(columns);
    (first, &rest[..columns])
}

/// `(1 − t)·rows.0[i] + t·rows.1[i]` of two rows of `f32` bits, in `f64`.
#[inline]
fn lerp_rows(rows: (&[u32], &[u32]), t: f64, i: usize) -> f64 {
    let (a, b) = (
        f32::from_bits(rows.0[i]) as f64,
        f32::from_bits(rows.1[i]) as f64,
    );
    (1.0 - t) * a + t * b
}

impl InterpolatedRow<'_> {
    /// The interpolated vertex value at column `i`.
    #[inline]
    fn value(&self, i: usize) -> f64 {
        lerp_rows(self.values, self.t, i)
    }

    /// The interpolated running integral at column `i` (`C(0) = 0`).
    #[inline]
    fn running(&self, i: usize) -> f64 {
        lerp_rows(self.running, self.t, i)
    }

    /// The column cell `i` with `C(i) ≤ target < C(i + 1)` (the first one whose end passes
    /// `target`, so never a cell of zero width), by binary search.
    ///
    /// As the largest `i ≤ cells − 1` with `C(i) ≤ target`, which is the same cell: the
    /// interpolated `C` is non-decreasing in `i` (each product and the sum round
    /// monotonically), `C(0) = 0 ≤ target`, and `target < C(cells)` unless every `C` is 0
    /// (then both are the last cell). Branch-free: halving steps whose probe is a conditional
    /// move.
    #[inline]
    fn find(&self, target: f64) -> usize {
        let (mut base, mut len) = (0usize, self.running.0.len() - 1);
        while len > 1 {
            let half = len / 2;
            let probe = base + half;
            base = select_unpredictable(self.running(probe) <= target, probe, base);
            len -= half;
        }
        base
    }
}

impl<S: CdfStorage + ?Sized> PiecewiseLinear2D<S> {
    /// The words of the table, exactly [`storage_words_linear_2d`]`(columns, rows)` of them:
    /// what [`from_table`](Self::from_table) loads back.
    pub fn table(&self) -> &[u32] {
        &self.storage.words()[..storage_words_linear_2d(self.columns, self.rows)]
    }

    /// Vertex columns.
    pub fn columns(&self) -> usize {
        self.columns
    }

    /// Vertex rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// `∫ f` of the bilinear interpolation over `[0, 1]²`.
    pub fn integral(&self) -> f64 {
        self.total / ((self.columns - 1) as f64 * (self.rows - 1) as f64)
    }

    fn marginal_words(&self) -> &[u32] {
        &self.storage.words()[2 * self.columns * self.rows..]
    }

    /// Row integral `M(j)`: the last running integral of vertex row `j`.
    fn row_integral(&self, j: usize) -> f64 {
        let index = self.columns * self.rows + j * self.columns + self.columns - 1;
        f32::from_bits(self.storage.words()[index]) as f64
    }

    #[inline]
    fn row_at(&self, j: usize, t: f64) -> InterpolatedRow<'_> {
        let columns = self.columns;
        let (values, running) = self.storage.words().split_at(columns * self.rows);
        InterpolatedRow {
            values: two_rows(values, j, columns),
            running: two_rows(running, j, columns),
            j,
            t,
        }
    }

    /// The marginal density of `y` in row interval `j` at offset `t`.
    fn marginal_pdf(&self, j: usize, t: f64) -> f64 {
        let (start, end) = table::bin_range(self.marginal_words(), self.rows - 1, j);
        self.marginal_density(
            start,
            end,
            self.row_integral(j),
            self.row_integral(j + 1),
            t,
        )
    }

    /// [`marginal_pdf`](Self::marginal_pdf) from the row interval's code points `[start, end)`
    /// and its row integrals `M(j)`, `M(j + 1)`.
    #[inline]
    fn marginal_density(&self, start: u64, end: u64, m0: f64, m1: f64, t: f64) -> f64 {
        if end <= start {
            return 0.0;
        }
        // end − start ≤ 2³²: through i64, the same value in one conversion.
        let pmf = (end - start) as i64 as f64 * INV_2_POW_32;
        let density = linear_density(m0, m1, t);
        pmf * (self.rows - 1) as i64 as f64 * density
    }

    /// Samples a point in `[0, 1)²` from `u ∈ [0, 1)²` (each coordinate clamped by
    /// [`clamp_unit`](crate::fixed::clamp_unit)): `sample_bits` of their 0.32 fractions, `y`
    /// from `u.y` and `x` from `u.x`; returns `(p, pdf(p))`.
    #[inline]
    pub fn sample(&self, u: Vec2) -> (Vec2, f32) {
        self.sample_bits(UVec2::new(fraction_bits(u.x), fraction_bits(u.y)))
    }

    /// Samples a point in `[0, 1)²` from the 0.32 fractions `u`: `y` by the marginal (its row
    /// interval by the fixed-point CDF, then the linear warp), `x` by the conditional at that
    /// `y` (its cell by the interpolated running integrals, then the linear warp); returns
    /// `(p, pdf(p))`, the pdf positive.
    #[inline]
    pub fn sample_bits(&self, u: UVec2) -> (Vec2, f32) {
        let cells_x = self.columns - 1;
        let at = self.locate(u);
        let (i, start, end, total) = (at.column, at.start, at.end, at.total);
        let r = unit_interval((at.target - start) / (end - start));
        let (a, b) = (at.row.value(i), at.row.value(i + 1));
        let mut x = position_in_bin(i, linear_position(a, b, r), cells_x);
        // pdf(p), from the quantities at hand (the same formula, in the same order).
        let marginal = at.marginal;
        let conditional = |x: f32| {
            let density = linear_density(a, b, offset_in_bin(x, i, cells_x));
            (marginal * (end - start) / total * cells_x as i64 as f64 * density) as f32
        };
        let mut pdf = conditional(x);
        if pdf <= 0.0 {
            x = step_up_in_bin(x, i, cells_x);
            pdf = conditional(x);
        }
        (Vec2::new(x, at.y), pdf)
    }

    /// Only the cell `(column, row)` of the vertex grid [`sample_bits`](Self::sample_bits)`(u)`
    /// puts the point in, without the point and its pdf.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::UVec2;
    /// use vzorek::distribution::PiecewiseLinear2D;
    /// let p = PiecewiseLinear2D::from_values(3, 2, &[1.0; 6]).unwrap(); // uniform, 2 × 1 cells
    /// assert_eq!(p.sample_index_bits(UVec2::new(0xC000_0000, 0)), UVec2::new(1, 0));
    /// # }
    /// ```
    pub fn sample_index_bits(&self, u: UVec2) -> UVec2 {
        let at = self.locate(u);
        UVec2::new(at.column as u32, at.row.j as u32)
    }

    /// The cell [`sample_bits`](Self::sample_bits)`(u)` puts the point in and the reused
    /// 0.32 fractions `ξ` inside it (`x`: the share of the cell's conditional CDF, `y`: of its
    /// row interval's marginal CDF), from which the linear warps place the point: `(cell, ξ)`.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::UVec2;
    /// use vzorek::distribution::PiecewiseLinear2D;
    /// let p = PiecewiseLinear2D::from_values(3, 2, &[1.0; 6]).unwrap();
    /// let (cell, reused) = p.sample_index_and_reused_bits(UVec2::new(0xC000_0000, 0x8000_0000));
    /// assert_eq!((cell, reused.y), (UVec2::new(1, 0), 0x8000_0000));
    /// assert!(reused.x.abs_diff(0x8000_0000) <= 1);
    /// # }
    /// ```
    pub fn sample_index_and_reused_bits(&self, u: UVec2) -> (UVec2, UVec2) {
        let at = self.locate(u);
        let r = ((at.target - at.start) / (at.end - at.start)).clamp(0.0, 1.0);
        let cell = UVec2::new(at.column as u32, at.row.j as u32);
        (cell, UVec2::new(crate::fixed::from_f64(r), at.reused_y))
    }

    /// The first steps of [`sample_bits`](Self::sample_bits): `y` and its marginal density,
    /// the interpolated row there, and the column cell of `u.x` in it.
    #[inline]
    fn locate(&self, u: UVec2) -> Located<'_> {
        let cells_y = self.rows - 1;
        let found = table::find_with(self.marginal_words(), cells_y, self.header, u.y);
        let j = found.index;
        let reused_y = found.reused_bits(u.y);
        let r = code_point_midpoint(reused_y);
        // Rows j and j + 1, cut once; M(j), M(j + 1) are their running integrals' last words.
        let mut row = self.row_at(j, 0.0);
        let last = |words: &[u32]| f32::from_bits(words.last().copied().unwrap_or(0)) as f64;
        let (m0, m1) = (last(row.running.0), last(row.running.1));
        let t = linear_position(m0, m1, r);
        let mut y = position_in_bin(j, t, cells_y);
        // The found interval's [start, end) are the ones `marginal_pdf` would look up.
        let (start, end) = (found.start, found.end);
        let mut t_y = offset_in_bin(y, j, cells_y);
        let mut marginal = self.marginal_density(start, end, m0, m1, t_y);
        if marginal <= 0.0 {
            y = step_up_in_bin(y, j, cells_y);
            t_y = offset_in_bin(y, j, cells_y);
            marginal = self.marginal_density(start, end, m0, m1, t_y);
        }
        // The conditional at the y returned, so that the pdf describes the point.
        row.t = t_y;
        // row.running(cells_x): the running integrals' last words are M(j), M(j + 1).
        let total = (1.0 - t_y) * m0 + t_y * m1;
        let target = code_point_midpoint(u.x) * total;
        let column = row.find(target);
        let (start, end) = (row.running(column), row.running(column + 1));
        Located {
            y,
            marginal,
            reused_y,
            total,
            target,
            column,
            start,
            end,
            row,
        }
    }

    /// The density at `p` of [`sample`](Self::sample) (see the type's documentation), on
    /// `[0, 1)²`; 0 outside it and for NaN.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::Vec2;
    /// use vzorek::distribution::PiecewiseLinear2D;
    /// // A 3 × 2 grid, zero in the left column: p = 0 on the left edge.
    /// let p = PiecewiseLinear2D::from_values(3, 2, &[0.0, 1.0, 1.0, 0.0, 1.0, 1.0]).unwrap();
    /// assert_eq!(p.pdf(Vec2::new(0.0, 0.5)), 0.0);
    /// assert!((p.pdf(Vec2::new(0.75, 0.5)) - 4.0 / 3.0).abs() < 1e-6); // ∫f = 3/4
    /// assert_eq!(p.pdf(Vec2::new(0.5, 1.0)), 0.0);
    /// # }
    /// ```
    pub fn pdf(&self, p: Vec2) -> f32 {
        if !(0.0..1.0).contains(&p.x) || !(0.0..1.0).contains(&p.y) {
            return 0.0;
        }
        let (cells_x, cells_y) = (self.columns - 1, self.rows - 1);
        let j = bin_of(p.y, cells_y);
        let t_y = offset_in_bin(p.y, j, cells_y);
        let marginal = self.marginal_pdf(j, t_y);
        if marginal <= 0.0 {
            return 0.0;
        }
        let row = self.row_at(j, t_y);
        let i = bin_of(p.x, cells_x);
        let width = row.running(i + 1) - row.running(i);
        let total = row.running(cells_x);
        if width <= 0.0 || total <= 0.0 {
            return 0.0;
        }
        let t_x = offset_in_bin(p.x, i, cells_x);
        let density = linear_density(row.value(i), row.value(i + 1), t_x);
        (marginal * width / total * cells_x as i64 as f64 * density) as f32
    }

    /// The `u` with `sample(u) ≈ p` (`p` clamped into `[0, 1)²`): the marginal's CDF at `y`
    /// and the conditional's at `x`.
    pub fn invert(&self, p: Vec2) -> Vec2 {
        let p = clamp_unit_vec2(p);
        let (cells_x, cells_y) = (self.columns - 1, self.rows - 1);
        let j = bin_of(p.y, cells_y);
        let t_y = offset_in_bin(p.y, j, cells_y);
        let (start, end) = table::bin_range(self.marginal_words(), cells_y, j);
        let within = linear_cdf(self.row_integral(j), self.row_integral(j + 1), t_y);
        let width = end - start;
        let u_y = start + ((within * width as f64) as u64).min(width.max(1) - 1);
        let u_y = table::fixed_to_f32_in(u_y.min(ONE_FIXED - 1), start, end.max(start + 1));
        let row = self.row_at(j, t_y);
        let i = bin_of(p.x, cells_x);
        let t_x = offset_in_bin(p.x, i, cells_x);
        let (lo, hi, total) = (row.running(i), row.running(i + 1), row.running(cells_x));
        let cdf = lo + (hi - lo) * linear_cdf(row.value(i), row.value(i + 1), t_x);
        let u_x = if total > 0.0 { cdf / total } else { p.x as f64 };
        Vec2::new(
            crate::fixed::clamp_unit((u_x - 0.5 * INV_2_POW_32) as f32),
            u_y,
        )
    }
}

//! [`Discrete2D`]: a discrete distribution over the cells of a `columns × rows` grid, sampled
//! as a row by the marginal, then a column by that row's conditional.

use glam::{UVec2, Vec2};

use super::build;
use super::grid::{self, F32Grid, Grid, RgbGrid};
use super::storage::{CdfStorage, CdfStorageMut};
use super::table;
use super::validate::{
    check_bin_support, check_bins, check_shape, check_table, check_table_len, offset_index,
    table_sum, validate_f32, validate_grid, words_for,
};
use crate::Error;
use crate::fixed::{INV_2_POW_64, ONE_FIXED, from_f32, to_f32};

/// What [`Discrete2D::sample`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Discrete2DSample {
    /// The chosen column (x), always in a cell with positive weight.
    pub column: usize,
    /// The chosen row (y).
    pub row: usize,
    /// The probability of selecting this cell: `pmf_row(row) · pmf(column | row)`, both exact
    /// fixed-point probabilities (rounded once, to `f32`).
    pub pmf: f32,
    /// Where the sample fell inside the cell: `x` from the column's CDF, `y` from the row's,
    /// each in `[0, 1)` (0.32 fixed point through [`crate::fixed::to_f32`]).
    pub reused: Vec2,
}

/// A discrete distribution over a grid of `columns × rows` cells with non-negative weights
/// (row-major: `weights[row · columns + column]`), stored in `S`.
///
/// Option 2 of Křivánek's notes: a row is chosen by the marginal `p(row) = Σ_c w(c, row) / Σ w`,
/// then a column by the conditional `p(c | row) = w(c, row) / Σ_c w(c, row)`, each a
/// [`Discrete1D`](super::Discrete1D) table (`u32` fixed-point CDF, every positive weight
/// reachable). [`sample`](Self::sample) takes the row from `u.y` and the column from `u.x`;
/// [`sample_reusing`](Self::sample_reusing) takes both from one number, passing the row's
/// reused fraction on to the column. A row whose weights are all zero is never chosen (its
/// conditional table is built uniform, unused). Storage: [`storage_words_2d`] words.
///
/// # Storage
///
/// `S:` [`CdfStorage`] is where the words live: `&mut [u32]` ([`new_in`](Self::new_in)),
/// owned const-capacity [`Discrete2DOwned<N>`] ([`new_owned`](Self::new_owned), seen unsized
/// as [`Discrete2DView`]), `Vec<u32>` with feature `alloc`
/// ([`from_weights`](Self::from_weights)), or a read-only `&[u32]` / `&'static [u32]` table
/// written by an earlier build ([`from_table`](Self::from_table)).
///
/// ```
/// use glam::Vec2;
/// use vzorek::distribution::{Discrete2D, storage_words_2d};
/// // 2 columns × 2 rows; row 0 = [1, 0], row 1 = [1, 2].
/// let mut buffer = [0u32; storage_words_2d(2, 2)];
/// let d = Discrete2D::new_in(2, 2, &[1.0, 0.0, 1.0, 2.0], &mut buffer[..]).unwrap();
/// assert_eq!(d.pmf(1, 1), 0.5);
/// let s = d.sample(Vec2::new(0.9, 0.9)); // row 1 (u.y ≥ 1/4), column 1 (u.x ≥ 1/3)
/// assert_eq!((s.column, s.row), (1, 1));
/// assert_eq!(d.sample(Vec2::new(0.9, 0.1)).column, 0); // row 0 has no weight in column 1
/// ```
#[derive(Clone, Debug)]
pub struct Discrete2D<S: ?Sized> {
    columns: usize,
    rows: usize,
    weight_sum: f64,
    storage: S,
}

/// A [`Discrete2D`] in owned, const-capacity storage of `N` words.
pub type Discrete2DOwned<const N: usize> = Discrete2D<heapless::Vec<u32, N>>;

/// The unsized view of a [`Discrete2DOwned`], independent of `N`.
pub type Discrete2DView = Discrete2D<heapless::VecView<u32>>;

/// Words of storage a `columns × rows` [`Discrete2D`] needs: `(2·rows + 2) + rows·(2·columns
/// + 4)` (the marginal table, and per row its conditional table and its weight sum, so a row
/// can be rebuilt alone). Saturates at `usize::MAX`.
///
/// ```
/// assert_eq!(vzorek::distribution::storage_words_2d(4, 2), 6 + 2 * 12);
/// ```
pub const fn storage_words_2d(columns: usize, rows: usize) -> usize {
    match grid::checked_words_2d(columns, rows) {
        Some(words) => words,
        None => usize::MAX,
    }
}

impl<S: CdfStorageMut> Discrete2D<S> {
    /// Builds the distribution of the row-major `weights` (`columns × rows` of them) in
    /// `storage`.
    ///
    /// # Errors
    ///
    /// - [`Error::Empty`]: a zero dimension.
    /// - [`Error::SizeMismatch`]: `weights.len() ≠ columns · rows`.
    /// - [`Error::NonFinite`] / [`Error::Negative`]: naming the first bad `weights[index]`.
    /// - [`Error::ZeroTotal`]: every weight is zero.
    /// - [`Error::CapacityExceeded`]: the words needed ([`storage_words_2d`]) and available.
    ///
    /// Each row is checked as it is built, so a borrowed `storage` may hold the rows before
    /// a bad value when this fails.
    pub fn new_in(columns: usize, rows: usize, weights: &[f32], storage: S) -> Result<Self, Error> {
        // Each row is checked as it is built, while it is in cache.
        let grid = F32Grid::new("weights", columns, rows, weights, false)?;
        Self::from_grid(columns, rows, storage, &grid, |_| 1.0)
    }

    /// Builds from the validated `grid` (one positive value; `row_factor > 0`) with weights
    /// `w(c, r) = value(c, r) · row_factor(r)`, e.g. luminance × the row's solid angle for an
    /// [`EnvMap`]. The factor cancels in the conditionals.
    ///
    /// [`EnvMap`]: super::EnvMap
    pub(crate) fn from_grid<G: Grid>(
        columns: usize,
        rows: usize,
        mut storage: S,
        grid: &G,
        row_factor: impl Fn(usize) -> f64,
    ) -> Result<Self, Error> {
        let weight_sum = write_grid_into(&mut storage, columns, rows, grid, row_factor)?;
        Ok(Self {
            columns,
            rows,
            weight_sum,
            storage,
        })
    }
}

impl<S: CdfStorage> Discrete2D<S> {
    /// Loads the `columns × rows` distribution whose table another build wrote: the
    /// [`table`](Self::table) words (exactly [`storage_words_2d`]`(columns, rows)`), in any
    /// storage, a read-only `&[u32]` or `&'static [u32]` included. Nothing is written.
    ///
    /// Checked in O(columns · rows): the marginal and every row's table as
    /// [`Discrete1D::from_table`](super::Discrete1D::from_table) checks one, every row's
    /// stored weight sum finite and non-negative, and a row owning code points of the
    /// marginal exactly when its sum is positive. So a corrupted table is an error, never a
    /// sample in a cell of zero weight, a wrong pmf or a panic. [`weight_sum`](Self::weight_sum)
    /// is recomputed from the stored row sums, as the build computed it.
    ///
    /// # Errors
    ///
    /// - [`Error::Empty`]: a zero dimension.
    /// - [`Error::SizeMismatch`]: the table is not [`storage_words_2d`]`(columns, rows)` words.
    /// - [`Error::BadTable`]: naming the first word that breaks an invariant, its value and
    ///   the invariant.
    ///
    /// ```
    /// use vzorek::{Error, distribution::{Discrete2D, storage_words_2d}};
    /// let mut buffer = [0u32; storage_words_2d(2, 2)];
    /// let built = Discrete2D::new_in(2, 2, &[1.0, 0.0, 1.0, 2.0], &mut buffer[..]).unwrap();
    /// let table: &[u32] = built.table();
    /// let loaded = Discrete2D::from_table(2, 2, table).unwrap();
    /// assert_eq!((loaded.pmf(1, 1), loaded.weight_sum()), (0.5, 4.0));
    /// assert!(matches!(Discrete2D::from_table(2, 3, table), Err(Error::SizeMismatch { .. })));
    /// ```
    pub fn from_table(columns: usize, rows: usize, table: S) -> Result<Self, Error> {
        Self::from_table_with(columns, rows, table, |_| 1.0)
    }

    /// [`from_table`](Self::from_table) for a table built with row factors `row_factor`
    /// (see [`from_grid`](Self::from_grid)).
    pub(crate) fn from_table_with(
        columns: usize,
        rows: usize,
        table: S,
        row_factor: impl Fn(usize) -> f64,
    ) -> Result<Self, Error> {
        check_bins("table", columns)?;
        check_bins("table", rows)?;
        let needed = grid::checked_words_2d(columns, rows).ok_or(Error::CapacityExceeded {
            what: "table",
            needed: usize::MAX,
            capacity: table.words().len(),
        })?;
        let words = table.words();
        check_table_len("table", needed, words)?;
        let weight_sum = check_grid_table(words, columns, rows, &row_factor)?;
        Ok(Self {
            columns,
            rows,
            weight_sum,
            storage: table,
        })
    }

    /// The storage back, e.g. to reuse a buffer.
    pub fn into_storage(self) -> S {
        self.storage
    }
}

impl<S: CdfStorageMut + ?Sized> Discrete2D<S> {
    /// Rebuilds in place from new weights (and possibly a new shape) without reallocating
    /// when the storage is large enough; on error the distribution is left as it was.
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn rebuild(&mut self, columns: usize, rows: usize, weights: &[f32]) -> Result<(), Error> {
        validate_grid("weights", columns, rows, weights)?;
        let grid = F32Grid::new("weights", columns, rows, weights, true)?;
        self.rebuild_grid(columns, rows, &grid, |_| 1.0)
    }

    /// Rebuilds only the rows listed in `changed` (strictly increasing row indices) from the
    /// full row-major `weights` of the same shape, then the marginal from every row's stored
    /// sum: the other rows' tables and weights are not touched, so the cost is that of the
    /// changed rows plus `O(rows)`. Gives the same table as [`rebuild`](Self::rebuild).
    ///
    /// # Errors
    ///
    /// Nothing is written on error.
    ///
    /// - [`Error::SizeMismatch`]: a different shape.
    /// - [`Error::OutOfRange`]: a row index past the grid or out of order (`index` its
    ///   position in `changed`).
    /// - [`Error::NonFinite`] / [`Error::Negative`]: naming the first bad `weights[index]` in
    ///   a changed row.
    /// - [`Error::ZeroTotal`]: no row would keep a positive weight.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete2D, storage_words_2d};
    /// let mut weights = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    /// let mut buffer = [0u32; storage_words_2d(2, 3)];
    /// let mut d = Discrete2D::new_in(2, 3, &weights, &mut buffer[..]).unwrap();
    /// weights[2..4].copy_from_slice(&[0.0, 6.0]); // row 1 changes
    /// d.rebuild_rows(&weights, [1]).unwrap();
    /// assert_eq!((d.pmf(0, 1), d.pmf(1, 1)), (0.0, 0.6));
    /// assert_eq!(d.pmf(0, 0), 0.1);
    /// ```
    pub fn rebuild_rows(
        &mut self,
        weights: &[f32],
        changed: impl IntoIterator<Item = usize> + Clone,
    ) -> Result<(), Error> {
        let (columns, rows) = (self.columns, self.rows);
        let grid = F32Grid::new("weights", columns, rows, weights, true)?;
        self.rebuild_grid_rows(
            &grid,
            changed,
            |_| 1.0,
            |row| {
                let base = row * columns;
                validate_f32("weights", grid.row(row)).map_err(|e| offset_index(e, base))
            },
        )
    }

    /// Rebuilds every row and the marginal from the validated `grid` (one positive value),
    /// shape `columns × rows`.
    pub(crate) fn rebuild_grid<G: Grid>(
        &mut self,
        columns: usize,
        rows: usize,
        grid: &G,
        row_factor: impl Fn(usize) -> f64,
    ) -> Result<(), Error> {
        self.weight_sum = write_grid_into(&mut self.storage, columns, rows, grid, row_factor)?;
        self.columns = columns;
        self.rows = rows;
        Ok(())
    }

    /// [`rebuild_rows`](Self::rebuild_rows) over `grid` (of this distribution's shape), with
    /// `validate(row)` checking a changed row (`Ok(true)` when it has a positive value).
    pub(crate) fn rebuild_grid_rows<G: Grid>(
        &mut self,
        grid: &G,
        changed: impl IntoIterator<Item = usize> + Clone,
        row_factor: impl Fn(usize) -> f64,
        validate: impl Fn(usize) -> Result<bool, Error>,
    ) -> Result<(), Error> {
        let (columns, rows) = (self.columns, self.rows);
        let mut stored_positive = 0usize;
        for row in 0..rows {
            stored_positive += (self.row_sum(row) > 0.0) as usize;
        }
        let mut previous = None;
        for (position, row) in changed.clone().into_iter().enumerate() {
            if row >= rows || previous.is_some_and(|p| row <= p) {
                return Err(Error::OutOfRange {
                    what: "changed rows",
                    index: position,
                    value: row as f32,
                    min: previous.map_or(0.0, |p: usize| (p + 1) as f32),
                    max: (rows - 1) as f32,
                });
            }
            previous = Some(row);
            stored_positive -= (self.row_sum(row) > 0.0) as usize;
            stored_positive += validate(row)? as usize;
        }
        if stored_positive == 0 {
            return Err(Error::ZeroTotal { what: "weights" });
        }
        let words = words_for(&mut self.storage, storage_words_2d(columns, rows))?;
        self.weight_sum = grid::write_grid(words, grid, rows, changed, row_factor)?;
        Ok(())
    }
}

impl<S: CdfStorage + ?Sized> Discrete2D<S> {
    /// Row `row`'s weight sum, as stored next to its table.
    fn row_sum(&self, row: usize) -> f64 {
        grid::row_sum(
            &self.storage.words()[2 * self.rows + 2..],
            self.columns,
            row,
        )
    }

    /// The words of the table, exactly [`storage_words_2d`]`(columns, rows)` of them: what
    /// [`from_table`](Self::from_table) loads back.
    pub fn table(&self) -> &[u32] {
        &self.storage.words()[..storage_words_2d(self.columns, self.rows)]
    }

    /// Number of columns (the x extent).
    #[inline]
    pub fn columns(&self) -> usize {
        self.columns
    }

    /// Number of rows (the y extent).
    #[inline]
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// `Σ w`, accumulated in `f64`.
    #[inline]
    pub fn weight_sum(&self) -> f64 {
        self.weight_sum
    }

    fn marginal(&self) -> &[u32] {
        let words = self.storage.words();
        &words[..(2 * self.rows + 2).min(words.len())]
    }

    /// The words of row `row`'s conditional table (`row < rows`).
    fn conditional(&self, row: usize) -> &[u32] {
        let stride = 2 * self.columns + 4;
        let offset = 2 * self.rows + 2 + row * stride;
        &self.storage.words()[offset..offset + stride - 2]
    }

    /// Samples a cell from `u ∈ [0, 1)²` (each coordinate clamped by
    /// [`clamp_unit`](crate::fixed::clamp_unit)): `sample_bits` of their 0.32 fractions, the
    /// row from `u.y`, the column from `u.x`.
    #[inline]
    pub fn sample(&self, u: Vec2) -> Discrete2DSample {
        self.sample_bits(UVec2::new(from_f32(u.x), from_f32(u.y)))
    }

    /// Samples a cell from the 0.32 fractions `u`: the row owning `u.y` in the marginal CDF,
    /// then the column owning `u.x` in that row's conditional CDF, the cell's pmf and the
    /// reused fractions. Every cell with positive weight owns at least one pair of code
    /// points.
    ///
    /// ```
    /// use glam::UVec2;
    /// use vzorek::distribution::{Discrete2D, storage_words_2d};
    /// // Row 0 = [1, 1], row 1 = [0, 2]: p(row 1) = ½, p(column 1 | row 1) = 1.
    /// let mut buffer = [0u32; storage_words_2d(2, 2)];
    /// let d = Discrete2D::new_in(2, 2, &[1.0, 1.0, 0.0, 2.0], &mut buffer[..]).unwrap();
    /// let s = d.sample_bits(UVec2::new(0, u32::MAX));
    /// assert_eq!((s.column, s.row, s.pmf), (1, 1, 0.5));
    /// assert_eq!(d.sample_bits(UVec2::ZERO).pmf, 0.25);
    /// ```
    pub fn sample_bits(&self, u: UVec2) -> Discrete2DSample {
        let (cell, reused) = self.sample_index_and_reused_bits(u);
        self.sample_from(cell, reused)
    }

    /// Samples a cell from one number: the row from `u`, then the column from the row's
    /// reused fraction (the reuse of the remaining randomness in Křivánek's notes). `reused.y` is the
    /// row's fraction, `reused.x` what is left after the column.
    ///
    /// The column then only sees as many distinct values as the row owns code points, so a
    /// tiny cell in a narrow row may be unreachable this way; [`sample`](Self::sample) reaches
    /// every positive cell.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete2D, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(2, 2)];
    /// let d = Discrete2D::new_in(2, 2, &[1.0, 1.0, 1.0, 1.0], &mut buffer[..]).unwrap();
    /// // u = 0.875: row 1 (u ≥ ½) with reused 0.75, then column 1 (0.75 ≥ ½) with reused ½.
    /// let s = d.sample_reusing(0.875);
    /// assert_eq!((s.column, s.row), (1, 1));
    /// assert_eq!((s.reused.x, s.reused.y), (0.5, 0.75));
    /// ```
    pub fn sample_reusing(&self, u: f32) -> Discrete2DSample {
        self.sample_reusing_bits(from_f32(u))
    }

    /// [`sample_reusing`](Self::sample_reusing) from a 0.32 fraction.
    pub fn sample_reusing_bits(&self, u: u32) -> Discrete2DSample {
        let row = table::find(self.marginal(), self.rows, u);
        let row_reused = row.reused_bits(u);
        let column = table::find(self.conditional(row.index), self.columns, row_reused);
        let cell = UVec2::new(column.index as u32, row.index as u32);
        let reused = UVec2::new(column.reused_bits(row_reused), row_reused);
        self.sample_from(cell, reused)
    }

    fn sample_from(&self, cell: UVec2, reused: UVec2) -> Discrete2DSample {
        Discrete2DSample {
            column: cell.x as usize,
            row: cell.y as usize,
            pmf: self.pmf(cell.x as usize, cell.y as usize),
            reused: Vec2::new(to_f32(reused.x), to_f32(reused.y)),
        }
    }

    /// Only the cell `(column, row)` [`sample_bits`](Self::sample_bits)`(u)` picks, without
    /// its pmf and reused fractions: the cheap path. Ask [`pmf`](Self::pmf) later if needed.
    ///
    /// ```
    /// use glam::UVec2;
    /// use vzorek::distribution::{Discrete2D, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(2, 2)];
    /// let d = Discrete2D::new_in(2, 2, &[1.0, 1.0, 0.0, 2.0], &mut buffer[..]).unwrap();
    /// let u = UVec2::new(0x1000_0000, 0xF000_0000);
    /// assert_eq!(d.sample_index_bits(u), UVec2::new(1, 1));
    /// ```
    #[inline]
    pub fn sample_index_bits(&self, u: UVec2) -> UVec2 {
        let row = table::find(self.marginal(), self.rows, u.y);
        let column = table::find(self.conditional(row.index), self.columns, u.x);
        UVec2::new(column.index as u32, row.index as u32)
    }

    /// The cell `(column, row)` [`sample_bits`](Self::sample_bits)`(u)` picks and its reused
    /// fractions as 0.32 fractions (full precision, where `sample_bits` rounds them to
    /// `f32`): `(cell, reused)`.
    ///
    /// ```
    /// use glam::UVec2;
    /// use vzorek::distribution::{Discrete2D, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(2, 1)];
    /// let d = Discrete2D::new_in(2, 1, &[1.0, 1.0], &mut buffer[..]).unwrap();
    /// let (cell, reused) = d.sample_index_and_reused_bits(UVec2::new(0xC000_0000, 7));
    /// assert_eq!((cell, reused), (UVec2::new(1, 0), UVec2::new(0x8000_0000, 7)));
    /// ```
    #[inline]
    pub fn sample_index_and_reused_bits(&self, u: UVec2) -> (UVec2, UVec2) {
        let row = table::find(self.marginal(), self.rows, u.y);
        let column = table::find(self.conditional(row.index), self.columns, u.x);
        (
            UVec2::new(column.index as u32, row.index as u32),
            UVec2::new(column.reused_bits(u.x), row.reused_bits(u.y)),
        )
    }

    /// Code points of row `row` in the marginal and of `column` in that row's conditional
    /// (`(0, 0)` out of range): the cell's probability is their product · 2⁻⁶⁴.
    pub fn pmf_bits(&self, column: usize, row: usize) -> (u64, u64) {
        if column >= self.columns || row >= self.rows {
            return (0, 0);
        }
        let (r0, r1) = table::bin_range(self.marginal(), self.rows, row);
        let (c0, c1) = table::bin_range(self.conditional(row), self.columns, column);
        (r1 - r0, c1 - c0)
    }

    /// The probability of cell `(column, row)`: `p(row) · p(column | row)` (0 out of range).
    ///
    /// ```
    /// use vzorek::distribution::{Discrete2D, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(2, 1)];
    /// let d = Discrete2D::new_in(2, 1, &[1.0, 3.0], &mut buffer[..]).unwrap();
    /// assert_eq!((d.pmf(0, 0), d.pmf(1, 0), d.pmf(2, 0)), (0.25, 0.75, 0.0));
    /// ```
    pub fn pmf(&self, column: usize, row: usize) -> f32 {
        let (row_width, column_width) = self.pmf_bits(column, row);
        ((row_width as f64 * column_width as f64) * INV_2_POW_64) as f32
    }

    /// The marginal probability of row `row`, `Σ_c p(c, row)`.
    pub fn row_pmf(&self, row: usize) -> f32 {
        if row >= self.rows {
            return 0.0;
        }
        let (r0, r1) = table::bin_range(self.marginal(), self.rows, row);
        ((r1 - r0) as f64 / ONE_FIXED as f64) as f32
    }

    /// The `u` pair (0.32 fractions) that [`sample_bits`](Self::sample_bits) maps to cell
    /// `(column, row)` with reused fractions `within`; indices are clamped into the grid.
    pub fn invert_bits(&self, column: usize, row: usize, within: UVec2) -> UVec2 {
        let cell = self.invert_cell(column, row, within);
        UVec2::new(cell.u.0 as u32, cell.u.1 as u32)
    }

    /// The `u` that [`sample`](Self::sample) maps to cell `(column, row)` with reused
    /// fractions `within` (clamped into `[0, 1)²`), rounded to stay inside the cell's bins
    /// when an `f32` lies there.
    ///
    /// ```
    /// use glam::Vec2;
    /// use vzorek::distribution::{Discrete2D, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(3, 2)];
    /// let d = Discrete2D::new_in(3, 2, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], &mut buffer[..]).unwrap();
    /// let u = d.invert(2, 1, Vec2::new(0.25, 0.5));
    /// let s = d.sample(u);
    /// assert_eq!((s.column, s.row), (2, 1));
    /// assert!((s.reused - Vec2::new(0.25, 0.5)).abs().max_element() < 1e-6);
    /// ```
    pub fn invert(&self, column: usize, row: usize, within: Vec2) -> Vec2 {
        let within = UVec2::new(from_f32(within.x), from_f32(within.y));
        let InvertedCell {
            u,
            columns: (c0, c1),
            rows: (r0, r1),
        } = self.invert_cell(column, row, within);
        Vec2::new(
            table::fixed_to_f32_in(u.0, c0, c1.max(c0 + 1)),
            table::fixed_to_f32_in(u.1, r0, r1.max(r0 + 1)),
        )
    }

    /// The code points that sample cell `(column, row)` (clamped into the grid) with reused
    /// fractions `within`, with the cell's code-point ranges.
    fn invert_cell(&self, column: usize, row: usize, within: UVec2) -> InvertedCell {
        let row = row.min(self.rows.saturating_sub(1));
        let column = column.min(self.columns.saturating_sub(1));
        let (r0, r1) = table::bin_range(self.marginal(), self.rows, row);
        let (c0, c1) = table::bin_range(self.conditional(row), self.columns, column);
        let ux = (c0 + ((within.x as u64 * (c1 - c0)) >> 32)).min(u32::MAX as u64);
        let uy = (r0 + ((within.y as u64 * (r1 - r0)) >> 32)).min(u32::MAX as u64);
        InvertedCell {
            u: (ux, uy),
            columns: (c0, c1),
            rows: (r0, r1),
        }
    }
}

/// What [`Discrete2D::invert_cell`] finds: the code-point pair `u = (x, y)` and the
/// half-open code-point ranges of the column (in its row's conditional CDF) and of the row
/// (in the marginal CDF) it lies in.
struct InvertedCell {
    u: (u64, u64),
    columns: (u64, u64),
    rows: (u64, u64),
}

impl<const N: usize> Discrete2D<heapless::Vec<u32, N>> {
    /// Builds in owned storage of `N` words (at least [`storage_words_2d`]).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn new_owned(columns: usize, rows: usize, weights: &[f32]) -> Result<Self, Error> {
        Self::new_in(columns, rows, weights, heapless::Vec::new())
    }

    /// The unsized view, independent of `N`.
    pub fn as_view(&self) -> &Discrete2DView {
        self
    }
}

#[cfg(feature = "alloc")]
impl Discrete2D<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_weights(columns: usize, rows: usize, weights: &[f32]) -> Result<Self, Error> {
        let grid = F32Grid::new("weights", columns, rows, weights, false)?;
        Self::push_grid(columns, rows, &grid, |_| 1.0)
    }

    /// [`from_grid`](Discrete2D::from_grid) into a new `Vec`, each row's words added just
    /// before they are written (see [`grid::push_grid`]).
    pub(crate) fn push_grid<G: Grid>(
        columns: usize,
        rows: usize,
        grid: &G,
        row_factor: impl Fn(usize) -> f64,
    ) -> Result<Self, Error> {
        let mut storage = alloc::vec::Vec::new();
        let weight_sum = grid::push_grid(&mut storage, grid, rows, row_factor)?;
        Ok(Self {
            columns,
            rows,
            weight_sum,
            storage,
        })
    }
}

/// The storage of a `columns × rows` [`Discrete2D`] or [`EnvMap`] being built row by row, so
/// that the rows can be built on several threads: each row's table depends on that row's
/// weights only.
///
/// [`new`](Self::new) marks every row as not built; [`rows_mut`](Self::rows_mut) hands out the
/// rows as one [`RowsMut`], which splits into disjoint runs of rows
/// ([`chunks`](RowsMut::chunks), [`split_at`](RowsMut::split_at)) that can be sent to other
/// threads and built there ([`RowsMut::build`], [`RowsMut::build_rgb`]); then
/// [`Discrete2D::from_rows`] (or [`EnvMap::from_rows`]) checks that every row was built and
/// builds the marginal over the rows' stored sums, `O(rows)`. The result is word for word the
/// table [`Discrete2D::new_in`] (or [`EnvMap::new_in`] / [`EnvMap::from_rgb_in`]) writes for
/// the same weights, whichever threads built which rows. The library itself starts no
/// thread and stays `no_std`.
///
/// ```
/// use vzorek::distribution::{Discrete2D, Discrete2DBuilder, storage_words_2d};
/// let (columns, rows) = (64, 48);
/// let weights: Vec<f32> = (0..columns * rows).map(|i| (i % 7) as f32).collect();
/// let mut buffer = vec![0u32; storage_words_2d(columns, rows)];
/// let mut builder = Discrete2DBuilder::new(columns, rows, &mut buffer[..]).unwrap();
/// // Four threads, twelve rows each.
/// std::thread::scope(|scope| {
///     for mut chunk in builder.rows_mut().chunks(12) {
///         let weights = &weights;
///         scope.spawn(move || chunk.build(weights).unwrap());
///     }
/// });
/// let threaded = Discrete2D::from_rows(builder).unwrap();
/// let mut other = vec![0u32; storage_words_2d(columns, rows)];
/// let sequential = Discrete2D::new_in(columns, rows, &weights, &mut other[..]).unwrap();
/// assert_eq!(threaded.table(), sequential.table());
/// ```
///
/// [`EnvMap`]: super::EnvMap
/// [`EnvMap::from_rows`]: super::EnvMap::from_rows
/// [`EnvMap::new_in`]: super::EnvMap::new_in
/// [`EnvMap::from_rgb_in`]: super::EnvMap::from_rgb_in
#[derive(Debug)]
pub struct Discrete2DBuilder<S> {
    columns: usize,
    rows: usize,
    storage: S,
}

impl<S: CdfStorageMut> Discrete2DBuilder<S> {
    /// Takes `storage` for a `columns × rows` grid (at least
    /// [`storage_words_2d`]`(columns, rows)` words; a distribution's storage can be reused
    /// through its `into_storage`) and marks every row as not built (`O(rows)`).
    ///
    /// # Errors
    ///
    /// - [`Error::Empty`]: a zero dimension.
    /// - [`Error::CapacityExceeded`]: the words needed ([`storage_words_2d`]) and available.
    pub fn new(columns: usize, rows: usize, mut storage: S) -> Result<Self, Error> {
        check_bins("weights", columns)?;
        check_bins("weights", rows)?;
        let needed = grid::checked_words_2d(columns, rows).ok_or(Error::CapacityExceeded {
            what: "cdf storage",
            needed: usize::MAX,
            capacity: 0,
        })?;
        let words = words_for(&mut storage, needed)?;
        grid::mark_rows_unbuilt(words, columns, rows);
        Ok(Self {
            columns,
            rows,
            storage,
        })
    }

    /// Every row, to be split and built ([`RowsMut`]).
    pub fn rows_mut(&mut self) -> RowsMut<'_> {
        let (columns, rows) = (self.columns, self.rows);
        let words = self
            .storage
            .words_for(storage_words_2d(columns, rows))
            .unwrap_or_default();
        let stride = 2 * columns + 4;
        let start = (2 * rows + 2).min(words.len());
        let end = (start + rows * stride).min(words.len());
        RowsMut {
            columns,
            rows,
            first: 0,
            words: &mut words[start..end],
        }
    }

    /// The number of columns.
    pub fn columns(&self) -> usize {
        self.columns
    }

    /// The number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The storage back.
    pub fn into_storage(self) -> S {
        self.storage
    }

    /// The marginal over `row_factor(r) · sum(r)`, once every row is built: the distribution.
    pub(crate) fn finish(
        mut self,
        row_factor: impl Fn(usize) -> f64,
        what: &'static str,
    ) -> Result<Discrete2D<S>, Error> {
        let (columns, rows) = (self.columns, self.rows);
        let words = words_for(&mut self.storage, storage_words_2d(columns, rows))?;
        let weight_sum = grid::write_marginal(words, columns, rows, row_factor, what)?;
        Ok(Discrete2D {
            columns,
            rows,
            weight_sum,
            storage: self.storage,
        })
    }
}

impl<S: CdfStorageMut> Discrete2D<S> {
    /// The distribution whose rows `builder` holds: checks that every row was built since
    /// [`Discrete2DBuilder::new`] (`O(rows)`), then builds the marginal over the rows' sums.
    /// See [`Discrete2DBuilder`].
    ///
    /// # Errors
    ///
    /// - [`Error::BadTable`]: naming the stored sum of the first row not built (`what:
    ///   "rows"`).
    /// - [`Error::ZeroTotal`]: every weight is zero.
    ///
    /// ```
    /// use vzorek::{Error, distribution::{Discrete2D, Discrete2DBuilder, storage_words_2d}};
    /// let mut buffer = [0u32; storage_words_2d(2, 2)];
    /// let mut builder = Discrete2DBuilder::new(2, 2, &mut buffer[..]).unwrap();
    /// let (mut top, _bottom) = builder.rows_mut().split_at(1);
    /// top.build(&[1.0, 2.0, 3.0, 4.0]).unwrap(); // row 0 only
    /// assert!(matches!(Discrete2D::from_rows(builder), Err(Error::BadTable { what: "rows", .. })));
    /// ```
    pub fn from_rows(builder: Discrete2DBuilder<S>) -> Result<Self, Error> {
        builder.finish(|_| 1.0, "weights")
    }
}

/// A run of consecutive rows of a [`Discrete2DBuilder`], with their storage borrowed
/// mutably: disjoint from every other `RowsMut` of the builder, so each can be built on its
/// own thread (it is `Send`).
#[derive(Debug)]
pub struct RowsMut<'a> {
    columns: usize,
    /// Rows of the whole grid.
    rows: usize,
    /// The first row held.
    first: usize,
    /// The held rows' words, [`grid::row_words`]`(columns)` per row.
    words: &'a mut [u32],
}

impl<'a> RowsMut<'a> {
    /// The rows held, as indices into the whole grid.
    pub fn range(&self) -> core::ops::Range<usize> {
        self.first..self.first + self.words.len() / (2 * self.columns + 4)
    }

    /// The rows before `row` and those from `row` on (`row` clamped into
    /// [`range`](Self::range)).
    pub fn split_at(self, row: usize) -> (RowsMut<'a>, RowsMut<'a>) {
        let range = self.range();
        let row = row.clamp(range.start, range.end);
        let stride = 2 * self.columns + 4;
        let (head, tail) = self.words.split_at_mut((row - range.start) * stride);
        let part = |first, words| RowsMut {
            columns: self.columns,
            rows: self.rows,
            first,
            words,
        };
        (part(range.start, head), part(row, tail))
    }

    /// The rows in runs of `rows_per_chunk` (at least 1; the last run may be shorter).
    pub fn chunks(self, rows_per_chunk: usize) -> impl ExactSizeIterator<Item = RowsMut<'a>> {
        let rows_per_chunk = rows_per_chunk.max(1);
        let (columns, rows, first) = (self.columns, self.rows, self.first);
        self.words
            .chunks_mut(rows_per_chunk * (2 * columns + 4))
            .enumerate()
            .map(move |(k, words)| RowsMut {
                columns,
                rows,
                first: first + k * rows_per_chunk,
                words,
            })
    }

    /// Builds the held rows from the row-major `weights` of the whole grid (`columns · rows`
    /// values; only the held rows' are read), each row's table and sum as
    /// [`Discrete2D::new_in`] writes them. A row whose weights are all zero is built too
    /// (never chosen).
    ///
    /// # Errors
    ///
    /// - [`Error::SizeMismatch`]: `weights.len() ≠ columns · rows`.
    /// - [`Error::NonFinite`] / [`Error::Negative`]: naming the first bad `weights[index]` in
    ///   the held rows; the rows before it are built, it and the rows after it are not.
    pub fn build(&mut self, weights: &[f32]) -> Result<(), Error> {
        let grid = F32Grid::new("weights", self.columns, self.rows, weights, false)?;
        self.build_grid(&grid)
    }

    /// [`build`](Self::build) from linear RGB pixels, weighted by their luminance as
    /// [`EnvMap::from_rgb_in`](super::EnvMap::from_rgb_in) weighs them (finish with
    /// [`EnvMap::from_rows`](super::EnvMap::from_rows)).
    ///
    /// # Errors
    ///
    /// - As [`build`](Self::build), a bad channel named `pixels[index]` by its pixel.
    pub fn build_rgb(&mut self, rgb: &[[f32; 3]]) -> Result<(), Error> {
        check_shape("pixels", self.columns, self.rows, rgb.len())?;
        let grid = RgbGrid {
            pixels: rgb,
            columns: self.columns,
            validated: false,
        };
        self.build_grid(&grid)
    }

    fn build_grid<G: Grid>(&mut self, grid: &G) -> Result<(), Error> {
        let first = self.first;
        let stride = 2 * self.columns + 4;
        for (k, region) in self.words.chunks_exact_mut(stride).enumerate() {
            grid::write_row_region(grid, first + k, region)?;
        }
        Ok(())
    }
}

/// Checks the table of a `columns × rows` grid (`words` of the size [`storage_words_2d`]
/// gives) built with row factors `row_factor`, and returns its weight sum, as
/// [`grid::write_grid`] computes it.
fn check_grid_table(
    words: &[u32],
    columns: usize,
    rows: usize,
    row_factor: &impl Fn(usize) -> f64,
) -> Result<f64, Error> {
    let marginal_words = 2 * rows + 2;
    let (marginal, conditionals) = words.split_at(marginal_words);
    check_table("table", marginal, rows, 0)?;
    let stride = 2 * columns + 4;
    for row in 0..rows {
        let offset = marginal_words + row * stride;
        let region = &conditionals[row * stride..(row + 1) * stride];
        check_table("table", region, columns, offset)?;
        let sum = table_sum("table", words, offset + stride - 2)?;
        check_bin_support("table", marginal, rows, 0, row, row_factor(row) * sum > 0.0)?;
    }
    let weights = build::WeightFn(rows, |r| {
        row_factor(r) * grid::row_sum(conditionals, columns, r)
    });
    // Some row owns code points (the last positive one), so some sum is positive.
    let summary = build::summarise(&weights).ok_or(Error::ZeroTotal { what: "table" })?;
    Ok(summary.sum)
}

/// Builds every row of the validated `grid`, then the marginal, into `storage`.
fn write_grid_into<S: CdfStorageMut + ?Sized, G: Grid>(
    storage: &mut S,
    columns: usize,
    rows: usize,
    grid: &G,
    row_factor: impl Fn(usize) -> f64,
) -> Result<f64, Error> {
    let needed = grid::checked_words_2d(columns, rows).ok_or(Error::CapacityExceeded {
        what: "cdf storage",
        needed: usize::MAX,
        capacity: 0,
    })?;
    // Exactly the words the tables use: a larger buffer's tail is not a further row.
    let words = &mut words_for(storage, needed)?[..needed];
    grid::write_grid(words, grid, rows, 0..rows, row_factor)
}

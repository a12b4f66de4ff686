//! Piecewise-constant densities on `[0, 1)` and `[0, 1)²` from a tabulated function: a
//! discrete choice of the bin (or cell), then a uniform position inside it taken from the
//! choice's reused fraction.

use glam::{UVec2, Vec2};

use super::discrete1d::Discrete1D;
use super::discrete2d::Discrete2D;
use super::piecewise_linear::{bin_of, position_in_bin};
use super::storage::{CdfStorage, CdfStorageMut};
use crate::Error;
use crate::fixed::{INV_2_POW_32, clamp_unit, from_f32, from_f64};

/// `(index + reused · 2⁻³²) / n` as the `f32` nearest it whose [`bin_of`] is still `index`.
#[inline]
fn position_of_reused(index: usize, reused: u32, n: usize) -> f32 {
    position_in_bin(index, reused as f64 * INV_2_POW_32, n)
}

/// `x·n − ⌊x·n⌋` of a bin as a 0.32 fraction.
#[inline]
fn within_bits(x: f32, index: usize, n: usize) -> u32 {
    from_f64(x as f64 * n as f64 - index as f64)
}

/// A density on `[0, 1)` that is constant on each of `n` equal bins, `p(x) = f(i) / ∫f` for
/// `x ∈ [i/n, (i+1)/n)` with `∫f = Σ f(i) / n`, stored in `S`.
///
/// Sampling: the bin `i` by the fixed-point CDF of the values (see
/// [`Discrete1D`](super::Discrete1D)), then `x = (i + reused) / n` with the bin's reused
/// fraction, so `x` is a monotone function of `u` (the inverse CDF of `p`, exact up to the
/// 2⁻³² resolution of the CDF), and [`invert`](Self::invert) is its inverse. Storage:
/// [`storage_words`](super::storage_words)`(n)` words.
///
/// # Storage
///
/// `S:` [`CdfStorage`] is where the words live: `&mut [u32]` ([`new_in`](Self::new_in)),
/// owned const-capacity [`PiecewiseConstant1DOwned<N>`] ([`new_owned`](Self::new_owned), seen
/// unsized as [`PiecewiseConstant1DView`]), `Vec<u32>` with feature `alloc`
/// ([`from_values`](Self::from_values)), or a read-only `&[u32]` / `&'static [u32]` table
/// written by an earlier build ([`from_table`](Self::from_table)).
///
/// ```
/// use vzorek::distribution::{PiecewiseConstant1D, storage_words};
/// let mut buffer = [0u32; storage_words(2)];
/// // f = 1 on [0, 1/2), 3 on [1/2, 1): p = 0.5 and 1.5.
/// let p = PiecewiseConstant1D::new_in(&[1.0, 3.0], &mut buffer[..]).unwrap();
/// let (x, pdf) = p.sample(0.625);   // F(x) = 1/4 + 1.5 (x − 1/2)
/// assert!((x - 0.75).abs() < 1e-6);
/// assert_eq!(pdf, 1.5);
/// assert_eq!(p.pdf(0.25), 0.5);
/// assert!((p.invert(0.75) - 0.625).abs() < 1e-6);
/// ```
#[derive(Clone, Debug)]
pub struct PiecewiseConstant1D<S: ?Sized> {
    bins: Discrete1D<S>,
}

/// A [`PiecewiseConstant1D`] in owned, const-capacity storage of `N` words
/// ([`storage_words`](super::storage_words)`(n)` for `n` values).
pub type PiecewiseConstant1DOwned<const N: usize> = PiecewiseConstant1D<heapless::Vec<u32, N>>;

/// The unsized view of a [`PiecewiseConstant1DOwned`], independent of `N`.
pub type PiecewiseConstant1DView = PiecewiseConstant1D<heapless::VecView<u32>>;

impl<S: CdfStorageMut> PiecewiseConstant1D<S> {
    /// Builds the density of the tabulated non-negative `values` in `storage`
    /// ([`storage_words`](super::storage_words)`(values.len())` words).
    ///
    /// # Errors
    ///
    /// - As [`Discrete1D::new_in`], naming `weights[index]`.
    pub fn new_in(values: &[f32], storage: S) -> Result<Self, Error> {
        Ok(Self {
            bins: Discrete1D::new_in(values, storage)?,
        })
    }
}

impl<S: CdfStorage> PiecewiseConstant1D<S> {
    /// Loads the density whose table another build wrote: the [`table`](Self::table) words of
    /// `n` values (exactly [`storage_words`](super::storage_words)`(n)`), in any storage, a
    /// read-only `&[u32]` or `&'static [u32]` included, checked as
    /// [`Discrete1D::from_table`] checks one. The values' scale is not in the table:
    /// [`integral`](Self::integral) is 1 (the values are taken to be the density).
    ///
    /// # Errors
    ///
    /// - As [`Discrete1D::from_table`].
    ///
    /// ```
    /// use vzorek::distribution::{PiecewiseConstant1D, storage_words};
    /// let mut buffer = [0u32; storage_words(2)];
    /// let built = PiecewiseConstant1D::new_in(&[1.0, 3.0], &mut buffer[..]).unwrap();
    /// let loaded = PiecewiseConstant1D::from_table(built.table()).unwrap();
    /// assert_eq!((loaded.pdf(0.75), loaded.integral()), (1.5, 1.0));
    /// ```
    pub fn from_table(table: S) -> Result<Self, Error> {
        let mut bins = Discrete1D::from_table(table)?;
        bins.weight_sum = bins.len() as f64;
        Ok(Self { bins })
    }

    /// The storage back.
    pub fn into_storage(self) -> S {
        self.bins.into_storage()
    }
}

impl<const N: usize> PiecewiseConstant1D<heapless::Vec<u32, N>> {
    /// Builds in owned storage of `N` words (at least
    /// [`storage_words`](super::storage_words)`(values.len())`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    ///
    /// ```
    /// use vzorek::distribution::{PiecewiseConstant1DOwned, PiecewiseConstant1DView, storage_words};
    /// let p = PiecewiseConstant1DOwned::<{ storage_words(2) }>::new_owned(&[1.0, 3.0]).unwrap();
    /// fn density(p: &PiecewiseConstant1DView, x: f32) -> f32 { p.pdf(x) }
    /// assert_eq!(density(&p, 0.75), 1.5);
    /// ```
    pub fn new_owned(values: &[f32]) -> Result<Self, Error> {
        Self::new_in(values, heapless::Vec::new())
    }

    /// The unsized view, independent of `N`.
    pub fn as_view(&self) -> &PiecewiseConstant1DView {
        self
    }
}

#[cfg(feature = "alloc")]
impl PiecewiseConstant1D<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_values(values: &[f32]) -> Result<Self, Error> {
        Self::new_in(values, alloc::vec::Vec::new())
    }
}

impl<S: CdfStorage + ?Sized> PiecewiseConstant1D<S> {
    /// The bin distribution underneath.
    pub fn bins(&self) -> &Discrete1D<S> {
        &self.bins
    }

    /// The words of the table, exactly [`storage_words`](super::storage_words)`(n)` of them:
    /// what [`from_table`](Self::from_table) loads back.
    pub fn table(&self) -> &[u32] {
        self.bins.table()
    }

    /// `∫₀¹ f = Σ f(i) / n` (1 for a density loaded by [`from_table`](Self::from_table)).
    pub fn integral(&self) -> f64 {
        self.bins.weight_sum() / self.bins.len() as f64
    }

    /// Samples `x ∈ [0, 1)` from `u ∈ [0, 1)` (clamped by
    /// [`clamp_unit`](crate::fixed::clamp_unit)): `sample_bits(from_f32(u))`, `(x, p(x))`.
    #[inline]
    pub fn sample(&self, u: f32) -> (f32, f32) {
        self.sample_bits(from_f32(u))
    }

    /// Samples `x ∈ [0, 1)` from the 0.32 fraction `u`: the bin `i` by the CDF, then
    /// `x = (i + ξ)/n` with the bin's reused fraction `ξ`; returns `(x, p(x))`.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseConstant1D;
    /// // f = [0, 1]: all mass on [½, 1), density 2.
    /// let p = PiecewiseConstant1D::from_values(&[0.0, 1.0]).unwrap();
    /// assert_eq!(p.sample_bits(0), (0.5, 2.0));
    /// assert_eq!(p.sample_bits(0x8000_0000), (0.75, 2.0));
    /// assert!(p.sample_bits(u32::MAX).0 < 1.0);
    /// # }
    /// ```
    pub fn sample_bits(&self, u: u32) -> (f32, f32) {
        let n = self.bins.len();
        let (index, reused) = self.bins.sample_index_and_reused_bits(u);
        (position_of_reused(index, reused, n), self.bin_pdf(index))
    }

    /// Only the bin [`sample_bits`](Self::sample_bits)`(u)` puts `x` in, without `x` and
    /// its pdf: the cheap path.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseConstant1D;
    /// let p = PiecewiseConstant1D::from_values(&[1.0, 3.0]).unwrap();
    /// assert_eq!(p.sample_index_bits(0x4000_0000), 1); // F(½) = ¼
    /// # }
    /// ```
    #[inline]
    pub fn sample_index_bits(&self, u: u32) -> usize {
        self.bins.sample_index_bits(u)
    }

    /// The bin [`sample_bits`](Self::sample_bits)`(u)` puts `x` in and the reused 0.32
    /// fraction `ξ` that places it there, `x = (i + ξ)/n`: `(i, ξ)`.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseConstant1D;
    /// let p = PiecewiseConstant1D::from_values(&[1.0, 1.0]).unwrap();
    /// assert_eq!(p.sample_index_and_reused_bits(0xA000_0000), (1, 0x4000_0000));
    /// # }
    /// ```
    #[inline]
    pub fn sample_index_and_reused_bits(&self, u: u32) -> (usize, u32) {
        self.bins.sample_index_and_reused_bits(u)
    }

    fn bin_pdf(&self, index: usize) -> f32 {
        (self.bins.pmf_bits(index) as f64 * INV_2_POW_32 * self.bins.len() as f64) as f32
    }

    /// The density `p(x)`: `pmf(bin) · n` on `[0, 1)`, 0 outside it and for NaN.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseConstant1D;
    /// let p = PiecewiseConstant1D::from_values(&[1.0, 3.0, 0.0, 4.0]).unwrap(); // ∫f = 2
    /// assert_eq!((p.pdf(0.1), p.pdf(0.3), p.pdf(0.6), p.pdf(0.9)), (0.5, 1.5, 0.0, 2.0));
    /// assert_eq!((p.pdf(1.0), p.pdf(-0.1), p.pdf(f32::NAN)), (0.0, 0.0, 0.0));
    /// # }
    /// ```
    pub fn pdf(&self, x: f32) -> f32 {
        if !(0.0..1.0).contains(&x) {
            return 0.0;
        }
        self.bin_pdf(bin_of(x, self.bins.len()))
    }

    /// The 0.32 fraction `u` with `sample_bits(u) ≈ x` (`x` clamped into `[0, 1)`).
    pub fn invert_bits(&self, x: f32) -> u32 {
        let x = clamp_unit(x);
        let n = self.bins.len();
        let index = bin_of(x, n);
        self.bins.invert_bits(index, within_bits(x, index, n))
    }

    /// The `u` with `sample(u) ≈ x`: `F(x) = cdf(i − 1) + pmf(i) · (x·n − i)` for
    /// `x ∈ [i/n, (i+1)/n)` (`x` clamped into `[0, 1)`).
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseConstant1D;
    /// let p = PiecewiseConstant1D::from_values(&[1.0, 3.0]).unwrap();
    /// assert_eq!(p.invert(0.25), 0.125); // F(x) = x/2 on [0, ½)
    /// assert_eq!(p.invert(0.75), 0.625); // F(x) = ¼ + 1.5 (x − ½) on [½, 1)
    /// assert_eq!(p.sample(p.invert(0.75)).0, 0.75);
    /// # }
    /// ```
    pub fn invert(&self, x: f32) -> f32 {
        let x = clamp_unit(x);
        let n = self.bins.len();
        let index = bin_of(x, n);
        let within = within_bits(x, index, n);
        let start = if index == 0 {
            0
        } else {
            self.bins.cdf_bits(index - 1)
        };
        let end = self.bins.cdf_bits(index);
        let u = self.bins.invert_bits(index, within) as u64;
        super::table::fixed_to_f32_in(u, start, end.max(start + 1))
    }
}

/// A density on `[0, 1)²` constant on each cell of a `columns × rows` grid (row-major values,
/// `x` along columns, `y` along rows): `p(x, y) = f(c, r) / ∫f` with `∫f = Σ f / (columns ·
/// rows)`, stored in `S`.
///
/// Sampling: `y` by the marginal `p(y) = ∫ p(x, y) dx`, then `x` by the conditional
/// `p(x | y) = p(x, y) / p(y)` (the cell by [`Discrete2D`](super::Discrete2D), the position
/// inside it from the reused fractions). Storage:
/// [`storage_words_2d`](super::storage_words_2d)`(columns, rows)` words.
///
/// # Storage
///
/// `S:` [`CdfStorage`] is where the words live: `&mut [u32]` ([`new_in`](Self::new_in)),
/// owned const-capacity [`PiecewiseConstant2DOwned<N>`] ([`new_owned`](Self::new_owned), seen
/// unsized as [`PiecewiseConstant2DView`]), `Vec<u32>` with feature `alloc`
/// ([`from_values`](Self::from_values)), or a read-only `&[u32]` / `&'static [u32]` table
/// written by an earlier build ([`from_table`](Self::from_table)).
///
/// ```
/// use glam::Vec2;
/// use vzorek::distribution::{PiecewiseConstant2D, storage_words_2d};
/// let mut buffer = [0u32; storage_words_2d(2, 2)];
/// let p = PiecewiseConstant2D::new_in(2, 2, &[1.0, 1.0, 1.0, 5.0], &mut buffer[..]).unwrap();
/// assert_eq!(p.pdf(Vec2::new(0.75, 0.75)), 2.5);
/// let (point, pdf) = p.sample(Vec2::new(0.5, 0.5));
/// assert_eq!(pdf, p.pdf(point));
/// assert!((p.invert(point) - Vec2::new(0.5, 0.5)).abs().max_element() < 1e-6);
/// ```
#[derive(Clone, Debug)]
pub struct PiecewiseConstant2D<S: ?Sized> {
    cells: Discrete2D<S>,
}

/// A [`PiecewiseConstant2D`] in owned, const-capacity storage of `N` words
/// ([`storage_words_2d`](super::storage_words_2d)`(columns, rows)`).
pub type PiecewiseConstant2DOwned<const N: usize> = PiecewiseConstant2D<heapless::Vec<u32, N>>;

/// The unsized view of a [`PiecewiseConstant2DOwned`], independent of `N`.
pub type PiecewiseConstant2DView = PiecewiseConstant2D<heapless::VecView<u32>>;

impl<S: CdfStorageMut> PiecewiseConstant2D<S> {
    /// Builds the density of the row-major `values` in `storage`
    /// ([`storage_words_2d`](super::storage_words_2d) words).
    ///
    /// # Errors
    ///
    /// - As [`Discrete2D::new_in`], naming `weights[index]`.
    pub fn new_in(columns: usize, rows: usize, values: &[f32], storage: S) -> Result<Self, Error> {
        Ok(Self {
            cells: Discrete2D::new_in(columns, rows, values, storage)?,
        })
    }
}

impl<S: CdfStorage> PiecewiseConstant2D<S> {
    /// Loads the `columns × rows` density whose table another build wrote: the
    /// [`table`](Self::table) words (exactly
    /// [`storage_words_2d`](super::storage_words_2d)`(columns, rows)`), in any storage, a
    /// read-only `&[u32]` or `&'static [u32]` included, checked as
    /// [`Discrete2D::from_table`] checks one.
    ///
    /// # Errors
    ///
    /// - As [`Discrete2D::from_table`].
    ///
    /// ```
    /// use glam::Vec2;
    /// use vzorek::distribution::{PiecewiseConstant2D, storage_words_2d};
    /// let mut buffer = [0u32; storage_words_2d(2, 2)];
    /// let built = PiecewiseConstant2D::new_in(2, 2, &[1.0, 1.0, 1.0, 5.0], &mut buffer[..]).unwrap();
    /// let loaded = PiecewiseConstant2D::from_table(2, 2, built.table()).unwrap();
    /// assert_eq!(loaded.pdf(Vec2::new(0.75, 0.75)), 2.5);
    /// ```
    pub fn from_table(columns: usize, rows: usize, table: S) -> Result<Self, Error> {
        Ok(Self {
            cells: Discrete2D::from_table(columns, rows, table)?,
        })
    }

    /// The storage back.
    pub fn into_storage(self) -> S {
        self.cells.into_storage()
    }
}

impl<const N: usize> PiecewiseConstant2D<heapless::Vec<u32, N>> {
    /// Builds in owned storage of `N` words (at least
    /// [`storage_words_2d`](super::storage_words_2d)`(columns, rows)`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn new_owned(columns: usize, rows: usize, values: &[f32]) -> Result<Self, Error> {
        Self::new_in(columns, rows, values, heapless::Vec::new())
    }

    /// The unsized view, independent of `N`.
    pub fn as_view(&self) -> &PiecewiseConstant2DView {
        self
    }
}

#[cfg(feature = "alloc")]
impl PiecewiseConstant2D<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_values(columns: usize, rows: usize, values: &[f32]) -> Result<Self, Error> {
        Self::new_in(columns, rows, values, alloc::vec::Vec::new())
    }
}

impl<S: CdfStorage + ?Sized> PiecewiseConstant2D<S> {
    /// The cell distribution underneath.
    pub fn cells(&self) -> &Discrete2D<S> {
        &self.cells
    }

    /// The words of the table, exactly
    /// [`storage_words_2d`](super::storage_words_2d)`(columns, rows)` of them: what
    /// [`from_table`](Self::from_table) loads back.
    pub fn table(&self) -> &[u32] {
        self.cells.table()
    }

    /// `∫ f = Σ f / (columns · rows)`.
    pub fn integral(&self) -> f64 {
        self.cells.weight_sum() / (self.cells.columns() as f64 * self.cells.rows() as f64)
    }

    /// Samples a point in `[0, 1)²` from `u ∈ [0, 1)²` (each coordinate clamped by
    /// [`clamp_unit`](crate::fixed::clamp_unit)): `sample_bits` of their 0.32 fractions, `y`
    /// from `u.y` and `x` from `u.x`; returns `(p, pdf(p))`.
    #[inline]
    pub fn sample(&self, u: Vec2) -> (Vec2, f32) {
        self.sample_bits(UVec2::new(from_f32(u.x), from_f32(u.y)))
    }

    /// Samples a point in `[0, 1)²` from the 0.32 fractions `u`: the cell `(c, r)` by
    /// [`Discrete2D::sample_bits`], then `p = ((c + ξₓ)/columns, (r + ξ_y)/rows)` with the
    /// reused fractions `ξ`; returns `(p, pdf(p))`.
    pub fn sample_bits(&self, u: UVec2) -> (Vec2, f32) {
        let (cell, reused) = self.cells.sample_index_and_reused_bits(u);
        let (columns, rows) = (self.cells.columns(), self.cells.rows());
        let point = Vec2::new(
            position_of_reused(cell.x as usize, reused.x, columns),
            position_of_reused(cell.y as usize, reused.y, rows),
        );
        (point, self.cell_pdf(cell.x as usize, cell.y as usize))
    }

    /// Only the cell `(column, row)` [`sample_bits`](Self::sample_bits)`(u)` puts the point
    /// in, without the point and its pdf: the cheap path.
    #[inline]
    pub fn sample_index_bits(&self, u: UVec2) -> UVec2 {
        self.cells.sample_index_bits(u)
    }

    /// The cell [`sample_bits`](Self::sample_bits)`(u)` puts the point in and the reused 0.32
    /// fractions `ξ` that place it there: `(cell, ξ)`.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::UVec2;
    /// use vzorek::distribution::PiecewiseConstant2D;
    /// let p = PiecewiseConstant2D::from_values(2, 2, &[1.0; 4]).unwrap();
    /// let u = UVec2::new(0xC000_0000, 0x4000_0000);
    /// assert_eq!(p.sample_index_bits(u), UVec2::new(1, 0));
    /// assert_eq!(p.sample_index_and_reused_bits(u).1, UVec2::new(0x8000_0000, 0x8000_0000));
    /// # }
    /// ```
    #[inline]
    pub fn sample_index_and_reused_bits(&self, u: UVec2) -> (UVec2, UVec2) {
        self.cells.sample_index_and_reused_bits(u)
    }

    fn cell_pdf(&self, column: usize, row: usize) -> f32 {
        let area = self.cells.columns() as f64 * self.cells.rows() as f64;
        let (row_width, column_width) = self.cells.pmf_bits(column, row);
        (row_width as f64 * INV_2_POW_32 * (column_width as f64 * INV_2_POW_32) * area) as f32
    }

    /// The density at `p`: `pmf(cell) · columns · rows` on `[0, 1)²`, 0 outside it.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::Vec2;
    /// use vzorek::distribution::PiecewiseConstant2D;
    /// // 2 × 1 cells [1, 3]: ∫f = 2, so p = ½ on the left half and 3/2 on the right.
    /// let p = PiecewiseConstant2D::from_values(2, 1, &[1.0, 3.0]).unwrap();
    /// assert_eq!(p.pdf(Vec2::new(0.25, 0.9)), 0.5);
    /// assert_eq!(p.pdf(Vec2::new(0.75, 0.1)), 1.5);
    /// assert_eq!(p.pdf(Vec2::new(0.75, 1.0)), 0.0);
    /// # }
    /// ```
    pub fn pdf(&self, p: Vec2) -> f32 {
        if !(0.0..1.0).contains(&p.x) || !(0.0..1.0).contains(&p.y) {
            return 0.0;
        }
        let column = bin_of(p.x, self.cells.columns());
        let row = bin_of(p.y, self.cells.rows());
        self.cell_pdf(column, row)
    }

    /// The `u` with `sample(u) ≈ p` (`p` clamped into `[0, 1)²`).
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use glam::Vec2;
    /// use vzorek::distribution::PiecewiseConstant2D;
    /// let p = PiecewiseConstant2D::from_values(2, 1, &[1.0, 3.0]).unwrap();
    /// // x = 0.75: F(x) = ¼ + ¾ · ½ = 0.625; the single row keeps y.
    /// assert_eq!(p.invert(Vec2::new(0.75, 0.5)), Vec2::new(0.625, 0.5));
    /// # }
    /// ```
    pub fn invert(&self, p: Vec2) -> Vec2 {
        let p = crate::fixed::clamp_unit_vec2(p);
        let (columns, rows) = (self.cells.columns(), self.cells.rows());
        let (column, row) = (bin_of(p.x, columns), bin_of(p.y, rows));
        let within = Vec2::new(
            crate::fixed::to_f32(within_bits(p.x, column, columns)),
            crate::fixed::to_f32(within_bits(p.y, row, rows)),
        );
        self.cells.invert(column, row, within)
    }
}

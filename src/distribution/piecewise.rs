//! Piecewise-constant densities on `[0, 1)` and `[0, 1)²` from a tabulated function: a
//! discrete choice of the bin (or cell), then a uniform position inside it taken from the
//! choice's reused fraction.

use glam::{UVec2, Vec2};

use super::discrete1d::Discrete1DInner;
use super::discrete2d::Discrete2DInner;
use super::storage::CdfStorage;
use crate::Error;
use crate::fixed::{ONE_MINUS_EPSILON, clamp_unit, from_f32, from_f64};

/// 2⁻³² as `f64`.
const INV_2_POW_32: f64 = 1.0 / 4_294_967_296.0;

/// The bin of `x ∈ [0, 1)` among `n` equal bins: `min(⌊x · n⌋, n − 1)`.
#[inline]
fn bin_of(x: f32, n: usize) -> usize {
    ((x as f64 * n as f64) as usize).min(n.saturating_sub(1))
}

/// `(index + reused · 2⁻³²) / n` as the `f32` nearest it whose [`bin_of`] is still `index`.
fn position_in_bin(index: usize, reused: u32, n: usize) -> f32 {
    let exact = (index as f64 + reused as f64 * INV_2_POW_32) / n as f64;
    let mut x = (exact as f32).min(ONE_MINUS_EPSILON);
    if bin_of(x, n) > index && x > 0.0 {
        x = f32::from_bits(x.to_bits() - 1);
    } else if bin_of(x, n) < index {
        x = f32::from_bits(x.to_bits() + 1).min(ONE_MINUS_EPSILON);
    }
    x
}

/// `x·n − ⌊x·n⌋` of a bin as a 0.32 fraction.
#[inline]
fn within_bits(x: f32, index: usize, n: usize) -> u32 {
    from_f64(x as f64 * n as f64 - index as f64)
}

/// A density on `[0, 1)` that is constant on each of `n` equal bins, `p(x) = f(i) / ∫f` for
/// `x ∈ [i/n, (i+1)/n)` with `∫f = Σ f(i) / n`; use it as [`PiecewiseConstant1D<S>`].
///
/// Sampling: the bin `i` by the fixed-point CDF of the values (see
/// [`Discrete1D`](super::Discrete1D)), then `x = (i + reused) / n` with the bin's reused
/// fraction, so `x` is a monotone function of `u` (the inverse CDF of `p`, exact up to the
/// 2⁻³² resolution of the CDF), and [`invert`](Self::invert) is its inverse.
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
pub struct PiecewiseConstant1DInner<S: ?Sized> {
    bins: Discrete1DInner<S>,
}

/// The name to use for a [`PiecewiseConstant1DInner`] over storage `S`.
pub type PiecewiseConstant1D<S> = PiecewiseConstant1DInner<S>;

impl<S: CdfStorage> PiecewiseConstant1DInner<S> {
    /// Builds the density of the tabulated non-negative `values` in `storage`
    /// ([`storage_words`](super::storage_words)`(values.len())` words). Errors as
    /// [`Discrete1D::new_in`](super::Discrete1DInner::new_in).
    pub fn new_in(values: &[f32], storage: S) -> Result<Self, Error> {
        Ok(Self {
            bins: Discrete1DInner::new_in(values, storage)?,
        })
    }
}

#[cfg(feature = "alloc")]
impl PiecewiseConstant1DInner<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`).
    pub fn from_values(values: &[f32]) -> Result<Self, Error> {
        Self::new_in(values, alloc::vec::Vec::new())
    }
}

impl<S: CdfStorage + ?Sized> PiecewiseConstant1DInner<S> {
    /// The bin distribution underneath.
    pub fn bins(&self) -> &Discrete1DInner<S> {
        &self.bins
    }

    /// `∫₀¹ f = Σ f(i) / n`.
    pub fn integral(&self) -> f64 {
        self.bins.weight_sum() / self.bins.len() as f64
    }

    /// Samples `x ∈ [0, 1)`; returns `(x, p(x))`. `u` is clamped by
    /// [`clamp_unit`](crate::fixed::clamp_unit).
    #[inline]
    pub fn sample(&self, u: f32) -> (f32, f32) {
        self.sample_bits(from_f32(u))
    }

    /// [`sample`](Self::sample) from a 0.32 fraction.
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
        (position_in_bin(index, reused, n), self.bin_pdf(index))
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
/// rows)`; use it as [`PiecewiseConstant2D<S>`].
///
/// Sampling: `y` by the marginal `p(y) = ∫ p(x, y) dx`, then `x` by the conditional
/// `p(x | y) = p(x, y) / p(y)` (the cell by [`Discrete2D`](super::Discrete2D), the position
/// inside it from the reused fractions).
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
pub struct PiecewiseConstant2DInner<S: ?Sized> {
    cells: Discrete2DInner<S>,
}

/// The name to use for a [`PiecewiseConstant2DInner`] over storage `S`.
pub type PiecewiseConstant2D<S> = PiecewiseConstant2DInner<S>;

impl<S: CdfStorage> PiecewiseConstant2DInner<S> {
    /// Builds the density of the row-major `values` in `storage`
    /// ([`storage_words_2d`](super::storage_words_2d) words). Errors as
    /// [`Discrete2D::new_in`](super::Discrete2DInner::new_in).
    pub fn new_in(columns: usize, rows: usize, values: &[f32], storage: S) -> Result<Self, Error> {
        Ok(Self {
            cells: Discrete2DInner::new_in(columns, rows, values, storage)?,
        })
    }
}

#[cfg(feature = "alloc")]
impl PiecewiseConstant2DInner<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`).
    pub fn from_values(columns: usize, rows: usize, values: &[f32]) -> Result<Self, Error> {
        Self::new_in(columns, rows, values, alloc::vec::Vec::new())
    }
}

impl<S: CdfStorage + ?Sized> PiecewiseConstant2DInner<S> {
    /// The cell distribution underneath.
    pub fn cells(&self) -> &Discrete2DInner<S> {
        &self.cells
    }

    /// `∫ f = Σ f / (columns · rows)`.
    pub fn integral(&self) -> f64 {
        self.cells.weight_sum() / (self.cells.columns() as f64 * self.cells.rows() as f64)
    }

    /// Samples a point in `[0, 1)²` (`y` from `u.y`, `x` from `u.x`); returns `(p, pdf(p))`.
    #[inline]
    pub fn sample(&self, u: Vec2) -> (Vec2, f32) {
        self.sample_bits(UVec2::new(from_f32(u.x), from_f32(u.y)))
    }

    /// [`sample`](Self::sample) from 0.32 fractions.
    pub fn sample_bits(&self, u: UVec2) -> (Vec2, f32) {
        let (cell, reused) = self.cells.sample_cell_bits(u);
        let (columns, rows) = (self.cells.columns(), self.cells.rows());
        let point = Vec2::new(
            position_in_bin(cell.x as usize, reused.x, columns),
            position_in_bin(cell.y as usize, reused.y, rows),
        );
        (point, self.cell_pdf(cell.x as usize, cell.y as usize))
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

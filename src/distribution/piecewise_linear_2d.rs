//! A bilinearly interpolated density on `[0, 1)²` from a grid of vertex values: Mitsuba 3's
//! `Marginal2D` without its extra parameters (W. Jakob, `core/distr_2d.h`), on the crate's
//! fixed-point tables and caller storage.

use glam::{UVec2, Vec2};

use super::discrete1d::{check_bins, words_for};
use super::discrete2d::check_shape;
use super::piecewise_linear::{
    INV_2_POW_32, bin_of, code_point_midpoint, linear_cdf, linear_density, linear_position,
    offset_in_bin, position_in_bin, step_up_in_bin, validate_vertices,
};
use super::storage::CdfStorage;
use super::table::{self, Header, ONE_FIXED, table_len};
use crate::Error;
use crate::fixed::{clamp_unit_vec2, from_f32};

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
/// `j/(rows − 1)`): `p(x, y) ∝ f(x, y)`; use it as [`PiecewiseLinear2D<S>`]. For tabulated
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
/// `f / ∫f` up to the rounding of the stored running integrals.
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
pub struct PiecewiseLinear2DInner<S: ?Sized> {
    columns: usize,
    rows: usize,
    header: Header,
    total: f64,
    storage: S,
}

/// The name to use for a [`PiecewiseLinear2DInner`] over storage `S`.
pub type PiecewiseLinear2D<S> = PiecewiseLinear2DInner<S>;

impl<S: CdfStorage> PiecewiseLinear2DInner<S> {
    /// Builds the density of the row-major vertex `values` (`columns × rows` of them) in
    /// `storage` ([`storage_words_linear_2d`] words).
    ///
    /// Errors: [`Error::Invalid`] for a grid with fewer than two columns or two rows (zero
    /// rows included); [`Error::SizeMismatch`] when `values.len() ≠ columns · rows`;
    /// [`Error::NonFinite`] / [`Error::Negative`] naming the first bad `values[index]`;
    /// [`Error::ZeroTotal`] when the interpolated density is zero everywhere;
    /// [`Error::CapacityExceeded`] when `storage` is too small.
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
        for (row, chunk) in values.chunks_exact(columns).enumerate() {
            // Finite and ≥ 0 (the first bad index is reported for the whole grid).
            if let Err(error) = validate_vertices("values", chunk) {
                return Err(match error {
                    Error::NonFinite { what, index, value } => Error::NonFinite {
                        what,
                        index: row * columns + index,
                        value,
                    },
                    Error::Negative { what, index, value } => Error::Negative {
                        what,
                        index: row * columns + index,
                        value,
                    },
                    // A zero row is fine; only an all-zero grid is an error (below).
                    _ => continue,
                });
            }
        }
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
        let row_sum = |chunk: &[f32]| -> f64 {
            chunk
                .windows(2)
                .map(|w| 0.5 * (w[0] as f64 + w[1] as f64))
                .sum()
        };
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

#[cfg(feature = "alloc")]
impl PiecewiseLinear2DInner<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`). Errors as [`new_in`](Self::new_in).
    pub fn from_values(columns: usize, rows: usize, values: &[f32]) -> Result<Self, Error> {
        Self::new_in(columns, rows, values, alloc::vec::Vec::new())
    }
}

/// A row of the grid interpolated at `t_y` between vertex rows `j` and `j + 1`.
struct InterpolatedRow<'a> {
    words: &'a [u32],
    columns: usize,
    rows: usize,
    j: usize,
    t: f64,
}

impl InterpolatedRow<'_> {
    fn lerp(&self, offset: usize, i: usize) -> f64 {
        let at = |row: usize| f32::from_bits(self.words[offset + row * self.columns + i]) as f64;
        (1.0 - self.t) * at(self.j) + self.t * at(self.j + 1)
    }

    /// The interpolated vertex value at column `i`.
    fn value(&self, i: usize) -> f64 {
        self.lerp(0, i)
    }

    /// The interpolated running integral at column `i` (`C(0) = 0`).
    fn running(&self, i: usize) -> f64 {
        self.lerp(self.columns * self.rows, i)
    }

    /// The column cell `i` with `C(i) ≤ target < C(i + 1)` (the first one whose end passes
    /// `target`, so never a cell of zero width), by binary search.
    fn find(&self, target: f64) -> usize {
        let (mut lo, mut hi) = (0usize, self.columns - 2);
        while lo < hi {
            let mid = (lo + hi) / 2;
            if self.running(mid + 1) > target {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        lo
    }
}

impl<S: CdfStorage + ?Sized> PiecewiseLinear2DInner<S> {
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

    fn row_at(&self, j: usize, t: f64) -> InterpolatedRow<'_> {
        InterpolatedRow {
            words: self.storage.words(),
            columns: self.columns,
            rows: self.rows,
            j,
            t,
        }
    }

    /// The marginal density of `y` in row interval `j` at offset `t`.
    fn marginal_pdf(&self, j: usize, t: f64) -> f64 {
        let (start, end) = table::bin_range(self.marginal_words(), self.rows - 1, j);
        if end <= start {
            return 0.0;
        }
        let pmf = (end - start) as f64 * INV_2_POW_32;
        let density = linear_density(self.row_integral(j), self.row_integral(j + 1), t);
        pmf * (self.rows - 1) as f64 * density
    }

    /// Samples a point in `[0, 1)²` (`y` from `u.y`, `x` from `u.x`); returns `(p, pdf(p))`.
    #[inline]
    pub fn sample(&self, u: Vec2) -> (Vec2, f32) {
        self.sample_bits(UVec2::new(from_f32(u.x), from_f32(u.y)))
    }

    /// [`sample`](Self::sample) from 0.32 fractions; the pdf of the result is positive.
    pub fn sample_bits(&self, u: UVec2) -> (Vec2, f32) {
        let (cells_x, cells_y) = (self.columns - 1, self.rows - 1);
        let found = table::find_with(self.marginal_words(), cells_y, self.header, u.y);
        let j = found.index;
        let r = code_point_midpoint(found.reused_bits(u.y));
        let t = linear_position(self.row_integral(j), self.row_integral(j + 1), r);
        let mut y = position_in_bin(j, t, cells_y);
        let mut marginal = self.marginal_pdf(j, offset_in_bin(y, j, cells_y));
        if marginal <= 0.0 {
            y = step_up_in_bin(y, j, cells_y);
            marginal = self.marginal_pdf(j, offset_in_bin(y, j, cells_y));
        }
        // The conditional at the y returned, so that the pdf describes the point.
        let row = self.row_at(j, offset_in_bin(y, j, cells_y));
        let total = row.running(cells_x);
        let target = code_point_midpoint(u.x) * total;
        let i = row.find(target);
        let (start, end) = (row.running(i), row.running(i + 1));
        let r = ((target - start) / (end - start)).clamp(0.0, 1.0);
        let (a, b) = (row.value(i), row.value(i + 1));
        let mut x = position_in_bin(i, linear_position(a, b, r), cells_x);
        // pdf(p), from the quantities at hand (the same formula, in the same order).
        let conditional = |x: f32| {
            let density = linear_density(a, b, offset_in_bin(x, i, cells_x));
            (marginal * (end - start) / total * cells_x as f64 * density) as f32
        };
        let mut pdf = conditional(x);
        if pdf <= 0.0 {
            x = step_up_in_bin(x, i, cells_x);
            pdf = conditional(x);
        }
        (Vec2::new(x, y), pdf)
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
        (marginal * width / total * cells_x as f64 * density) as f32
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

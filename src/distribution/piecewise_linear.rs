//! A piecewise-linear density on `[0, 1)` from vertex values, and the pieces its 2D sibling
//! ([`PiecewiseLinear2D`](super::PiecewiseLinear2D)) shares with it.
//!
//! The interval is chosen by the fixed-point CDF of the intervals' trapezoid areas (the table
//! of [`Discrete1D`](super::Discrete1D), so an interval of positive area is always reachable
//! and one of zero area never sampled), then the position inside it by the linear warp
//! (PBRT-v4's `SampleLinear` in its rationalized form, here in `f64`) from the choice's
//! reused fraction: monotone in `u`, invertible, and the pdf is the exact density of what is
//! sampled (the interval's fixed-point probability times the linear density inside it).

use super::storage::{CdfStorage, CdfStorageMut};
use super::table::{self, Header, table_len};
use super::validate::{
    check_bin_support, check_bins, check_table, table_value, validate_vertices, words_for,
};
use crate::Error;
use crate::fixed::{INV_2_POW_32, ONE_FIXED, ONE_MINUS_EPSILON, clamp_unit};

/// [`crate::fixed::from_f32`]`(u)`, the 0.32 fraction `⌊clamp_unit(u) · 2³²⌋`, in fewer instructions: `max`
/// and `min` with constants (NaN → 0; −0 gives −0, whose product converts to 0 as well) and
/// the conversion through `i64` (the product is below 2³², so the value is the same).
#[inline]
#[allow(clippy::manual_clamp)] // `f32::clamp` would pass NaN through
pub(crate) fn fraction_bits(u: f32) -> u32 {
    (u.max(0.0).min(ONE_MINUS_EPSILON) * 4_294_967_296.0) as i64 as u32
}

/// The bin of `x ∈ [0, 1)` among `n` equal bins: `min(⌊x · n⌋, n − 1)`.
#[inline]
pub(crate) fn bin_of(x: f32, n: usize) -> usize {
    // Through i64 rather than usize (the same values for n < 2⁶³, with NaN and negatives
    // → 0 by the `max`): x86_64 converts signed integers in one instruction each way.
    let k = (x as f64 * n as i64 as f64) as i64;
    (k.max(0) as usize).min(n.saturating_sub(1))
}

/// `x·n − i` of a point in bin `i`, in `[0, 1]`.
#[inline]
pub(crate) fn offset_in_bin(x: f32, index: usize, n: usize) -> f64 {
    unit_interval(x as f64 * n as i64 as f64 - index as i64 as f64)
}

/// `t` limited to `[0, 1]`, NaN → 0, in one `maxsd` and one `minsd` on x86: `f64::clamp`'s
/// values for every number but −0, which becomes +0 (only from `x = −0` in a pdf; every use
/// multiplies or adds the offset, so no result changes).
#[inline]
pub(crate) fn unit_interval(t: f64) -> f64 {
    let t = if t > 0.0 { t } else { 0.0 };
    if t < 1.0 { t } else { 1.0 }
}

/// A 0.32 fraction as the midpoint of its code point, `(r + ½) · 2⁻³² ∈ (0, 1)`: never 0,
/// so a linear piece whose value at its start is 0 is never sampled at that start.
#[inline]
pub(crate) fn code_point_midpoint(r: u32) -> f64 {
    (r as f64 + 0.5) * INV_2_POW_32
}

/// `t ∈ [0, 1]` with `∫₀ᵗ lerp(a, b, s) ds / ((a + b)/2) = r`:
/// `t = r(a + b) / (a + √((1 − r)a² + r b²))` (PBRT-v4's `SampleLinear`), `r` for `a + b = 0`.
#[inline]
pub(crate) fn linear_position(a: f64, b: f64, r: f64) -> f64 {
    if a + b <= 0.0 {
        return r;
    }
    // The callers pass `a, b ≥ 0` (finite) and `r ∈ [0, 1]`, so the radicand is a sum of
    // non-negative products (never negative, so no `max(0)`), and the quotient is
    // non-negative and not NaN: only its rounding above 1 needs the bound (one `minsd`).
    let root = libm::sqrt((1.0 - r) * a * a + r * b * b);
    let denominator = a + root;
    if denominator > 0.0 {
        let t = r * (a + b) / denominator;
        if t < 1.0 { t } else { 1.0 }
    } else {
        // a = 0 and r = 0: the start of a piece that rises from 0.
        0.0
    }
}

/// The CDF of the linear piece at `t`: `t(a(2 − t) + b t)/(a + b)` (`t` for `a + b = 0`).
#[inline]
pub(crate) fn linear_cdf(a: f64, b: f64, t: f64) -> f64 {
    if a + b <= 0.0 {
        return t;
    }
    (t * (a * (2.0 - t) + b * t) / (a + b)).clamp(0.0, 1.0)
}

/// The density of the linear piece at `t`: `2·lerp(a, b, t)/(a + b)` (1 for `a + b = 0`).
#[inline]
pub(crate) fn linear_density(a: f64, b: f64, t: f64) -> f64 {
    if a + b <= 0.0 {
        return 1.0;
    }
    2.0 * ((1.0 - t) * a + t * b) / (a + b)
}

/// `(index + t) / n` as the `f32` nearest it whose [`bin_of`] is still `index`.
#[inline]
pub(crate) fn position_in_bin(index: usize, t: f64, n: usize) -> f32 {
    let n_f64 = n as i64 as f64;
    let mut x = (((index as i64 as f64 + t) / n_f64) as f32).min(ONE_MINUS_EPSILON);
    // bin_of(x, n) compared with index without the conversion back: x is a number in
    // [0, ONE_MINUS_EPSILON] (`min` drops a NaN), so x·n ∈ [0, n) and
    // ⌊x·n⌋ > index ⟺ x·n ≥ index + 1, ⌊x·n⌋ < index ⟺ x·n < index.
    let scaled = x as f64 * n_f64;
    if scaled >= (index + 1) as i64 as f64 && x > 0.0 {
        x = f32::from_bits(x.to_bits() - 1);
    } else if scaled < index as i64 as f64 {
        x = f32::from_bits(x.to_bits() + 1).min(ONE_MINUS_EPSILON);
    }
    x
}

/// The next `f32` above `x ∈ [0, 1)`, kept in bin `index` of `n` (else `x`).
#[inline]
pub(crate) fn step_up_in_bin(x: f32, index: usize, n: usize) -> f32 {
    let up = if x == 0.0 {
        f32::from_bits(1)
    } else {
        f32::from_bits(x.to_bits() + 1)
    };
    if up < 1.0 && bin_of(up, n) == index {
        up
    } else {
        x
    }
}

/// Words of storage a [`PiecewiseLinear1D`] of `values` vertex values (`values − 1`
/// intervals) needs: `2(values − 1) + 2` for the interval table and `values` for the values;
/// 0 for fewer than two values (which the constructor rejects), `usize::MAX` on overflow.
///
/// ```
/// assert_eq!(vzorek::distribution::storage_words_linear(5), 15);
/// ```
pub const fn storage_words_linear(values: usize) -> usize {
    if values < 2 {
        return 0;
    }
    match table_len(values - 1) {
        Some(words) => match words.checked_add(values) {
            Some(total) => total,
            None => usize::MAX,
        },
        None => usize::MAX,
    }
}

/// A density on `[0, 1)` that is linear between `n + 1` equally spaced vertex values
/// `v(0), …, v(n)` (at `x = k/n`): `p(x) ∝ lerp(v(k), v(k + 1), x·n − k)`, stored in `S`.
/// Smooth tabulated data (measured spectra, 1D profiles) sampled
/// without the staircase of [`PiecewiseConstant1D`](super::PiecewiseConstant1D).
///
/// Sampling: the interval `k` by the fixed-point CDF of the trapezoid areas
/// `(v(k) + v(k + 1))/2`, then `x = (k + t)/n` with `t` from the linear warp of
/// `(v(k), v(k + 1))` at the reused fraction (in `f64`, never a root of a negative). The pdf is
/// `pmf(k) · n · 2 lerp(v(k), v(k + 1), t) / (v(k) + v(k + 1))`, the exact density of that
/// (equal to `p(x)` up to the 2⁻³² resolution of the interval CDF). Storage:
/// [`storage_words_linear`]`(n + 1)` words.
///
/// # Storage
///
/// `S:` [`CdfStorage`] is where the words live: `&mut [u32]` ([`new_in`](Self::new_in)),
/// owned const-capacity [`PiecewiseLinear1DOwned<N>`] ([`new_owned`](Self::new_owned), seen
/// unsized as [`PiecewiseLinear1DView`]), `Vec<u32>` with feature `alloc`
/// ([`from_values`](Self::from_values)), or a read-only `&[u32]` / `&'static [u32]` table
/// written by an earlier build ([`from_table`](Self::from_table)).
///
/// ```
/// use vzorek::distribution::{PiecewiseLinear1D, storage_words_linear};
/// let mut buffer = [0u32; storage_words_linear(2)];
/// // v = [0, 1]: p(x) = 2x, F(x) = x², x = √u.
/// let p = PiecewiseLinear1D::new_in(&[0.0, 1.0], &mut buffer[..]).unwrap();
/// let (x, pdf) = p.sample(0.25);
/// assert!((x - 0.5).abs() < 1e-6 && (pdf - 1.0).abs() < 1e-6);
/// assert!((p.invert(x) - 0.25).abs() < 1e-6);
/// assert!((p.pdf(0.75) - 1.5).abs() < 1e-6);
/// ```
#[derive(Clone, Debug)]
pub struct PiecewiseLinear1D<S: ?Sized> {
    intervals: usize,
    header: Header,
    total: f64,
    storage: S,
}

/// A [`PiecewiseLinear1D`] in owned, const-capacity storage of `N` words
/// ([`storage_words_linear`]`(values)`).
pub type PiecewiseLinear1DOwned<const N: usize> = PiecewiseLinear1D<heapless::Vec<u32, N>>;

/// The unsized view of a [`PiecewiseLinear1DOwned`], independent of `N`.
pub type PiecewiseLinear1DView = PiecewiseLinear1D<heapless::VecView<u32>>;

impl<S: CdfStorageMut> PiecewiseLinear1D<S> {
    /// Builds the density of the vertex `values` in `storage`
    /// ([`storage_words_linear`]`(values.len())` words).
    ///
    /// # Errors
    ///
    /// - [`Error::Invalid`]: fewer than two values.
    /// - [`Error::NonFinite`] / [`Error::Negative`]: naming the first bad `values[index]`.
    /// - [`Error::ZeroTotal`]: every interval has zero area.
    /// - [`Error::CapacityExceeded`]: `storage` holds fewer than
    ///   [`storage_words_linear`]`(values.len())` words.
    ///
    /// ```
    /// use vzorek::{Error, distribution::PiecewiseLinear1D};
    /// let mut buffer = [0u32; 16];
    /// let e = PiecewiseLinear1D::new_in(&[1.0, -2.0, 1.0], &mut buffer[..]).unwrap_err();
    /// assert!(matches!(e, Error::Negative { what: "values", index: 1, .. }));
    /// let e = PiecewiseLinear1D::new_in(&[1.0], &mut buffer[..]).unwrap_err();
    /// assert!(matches!(e, Error::Invalid { .. }));
    /// ```
    pub fn new_in(values: &[f32], mut storage: S) -> Result<Self, Error> {
        if values.len() < 2 {
            return Err(Error::Invalid {
                what: "values",
                reason: "a piecewise-linear density needs at least two vertex values",
            });
        }
        let intervals = values.len() - 1;
        check_bins("values", intervals)?;
        let (total, positives) = validate_vertices("values", values)?;
        let table_words = storage_words_linear(values.len()) - values.len();
        let words = words_for(&mut storage, storage_words_linear(values.len()))?;
        for (word, value) in words[table_words..].iter_mut().zip(values) {
            *word = value.to_bits();
        }
        let area = |k: usize| 0.5 * (values[k] as f64 + values[k + 1] as f64);
        let total = table::build_with_total(words, intervals, total, positives, area)
            .ok_or(Error::ZeroTotal { what: "values" })?;
        let header = Header::read(words, intervals);
        Ok(Self {
            intervals,
            header,
            total,
            storage,
        })
    }
}

impl<S: CdfStorage> PiecewiseLinear1D<S> {
    /// Loads the density whose table another build wrote: the [`table`](Self::table) words of
    /// `n + 1` vertex values (exactly [`storage_words_linear`]`(n + 1) = 3n + 3`, so `n` is
    /// read from the length), in any storage, a read-only `&[u32]` or `&'static [u32]`
    /// included. Nothing is written.
    ///
    /// Checked in O(n): the interval table as [`Discrete1D::from_table`](super::Discrete1D::from_table)
    /// checks one, the stored values finite and non-negative, and an interval owning code
    /// points exactly when its trapezoid area is positive; the integral is recomputed from the
    /// values, as the build computed it.
    ///
    /// # Errors
    ///
    /// - [`Error::SizeMismatch`]: a length that is not `3n + 3` for some `n ≥ 1`.
    /// - [`Error::CapacityExceeded`]: more than `u32::MAX` intervals.
    /// - [`Error::BadTable`]: naming the first word that breaks an invariant, its value and
    ///   the invariant.
    ///
    /// ```
    /// use vzorek::distribution::{PiecewiseLinear1D, storage_words_linear};
    /// let mut buffer = [0u32; storage_words_linear(3)];
    /// let built = PiecewiseLinear1D::new_in(&[0.0, 1.0, 3.0], &mut buffer[..]).unwrap();
    /// let loaded = PiecewiseLinear1D::from_table(built.table()).unwrap();
    /// assert_eq!((loaded.sample(0.7), loaded.integral()), (built.sample(0.7), built.integral()));
    /// ```
    pub fn from_table(table: S) -> Result<Self, Error> {
        let words = table.words();
        let len = words.len();
        if len < 6 || !len.is_multiple_of(3) {
            return Err(Error::SizeMismatch {
                what: "table",
                expected: (len / 3).max(2) * 3,
                actual: len,
            });
        }
        let intervals = len / 3 - 1;
        check_bins("table", intervals)?;
        let table_words = 2 * intervals + 2;
        check_table("table", words, intervals, 0)?;
        let mut total = 0.0f64;
        let mut previous = table_value("table", words, table_words)? as f64;
        for k in 0..intervals {
            let next = table_value("table", words, table_words + k + 1)? as f64;
            let area = 0.5 * (previous + next);
            check_bin_support("table", words, intervals, 0, k, area > 0.0)?;
            total += area;
            previous = next;
        }
        Ok(Self {
            intervals,
            header: Header::read(words, intervals),
            total,
            storage: table,
        })
    }

    /// The storage back.
    pub fn into_storage(self) -> S {
        self.storage
    }
}

impl<const N: usize> PiecewiseLinear1D<heapless::Vec<u32, N>> {
    /// Builds in owned storage of `N` words (at least
    /// [`storage_words_linear`]`(values.len())`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    ///
    /// ```
    /// use vzorek::distribution::{PiecewiseLinear1DOwned, PiecewiseLinear1DView, storage_words_linear};
    /// let p = PiecewiseLinear1DOwned::<{ storage_words_linear(2) }>::new_owned(&[0.0, 1.0]).unwrap();
    /// fn intervals(p: &PiecewiseLinear1DView) -> usize { p.intervals() }
    /// assert_eq!(intervals(&p), 1);
    /// ```
    pub fn new_owned(values: &[f32]) -> Result<Self, Error> {
        Self::new_in(values, heapless::Vec::new())
    }

    /// The unsized view, independent of `N`.
    pub fn as_view(&self) -> &PiecewiseLinear1DView {
        self
    }
}

#[cfg(feature = "alloc")]
impl PiecewiseLinear1D<alloc::vec::Vec<u32>> {
    /// Builds in a new `Vec` (feature `alloc`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    pub fn from_values(values: &[f32]) -> Result<Self, Error> {
        Self::new_in(values, alloc::vec::Vec::new())
    }
}

impl<S: CdfStorage + ?Sized> PiecewiseLinear1D<S> {
    /// The words of the table, exactly [`storage_words_linear`]`(n + 1)` of them: what
    /// [`from_table`](Self::from_table) loads back.
    pub fn table(&self) -> &[u32] {
        &self.storage.words()[..storage_words_linear(self.intervals + 1)]
    }

    /// The number of intervals, `n` (one less than the values).
    pub fn intervals(&self) -> usize {
        self.intervals
    }

    /// `∫₀¹ f = Σ (v(k) + v(k + 1)) / (2n)`.
    pub fn integral(&self) -> f64 {
        self.total / self.intervals as f64
    }

    /// Vertex value `k` (`k ≤ n`).
    #[inline]
    fn value(&self, k: usize) -> f64 {
        let words = self.storage.words();
        f32::from_bits(words[2 * self.intervals + 2 + k]) as f64
    }

    /// Samples `x ∈ [0, 1)` from `u ∈ [0, 1)` (clamped by
    /// [`clamp_unit`](crate::fixed::clamp_unit)): `sample_bits(from_f32(u))`, `(x, pdf(x))`.
    #[inline]
    pub fn sample(&self, u: f32) -> (f32, f32) {
        self.sample_bits(fraction_bits(u))
    }

    /// Samples `x ∈ [0, 1)` from the 0.32 fraction `u`: the interval `k` by the CDF, then
    /// `x = (k + t)/n` with `t` the linear warp of the reused fraction; returns `(x, pdf(x))`,
    /// the pdf positive.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseLinear1D;
    /// // v = [1, 0, 0, 1]: no mass on the middle third.
    /// let p = PiecewiseLinear1D::from_values(&[1.0, 0.0, 0.0, 1.0]).unwrap();
    /// for u in [0u32, 1, 0x7fff_ffff, 0x8000_0000, u32::MAX] {
    ///     let (x, pdf) = p.sample_bits(u);
    ///     assert!((x < 1.0 / 3.0 || x >= 2.0 / 3.0) && pdf > 0.0);
    /// }
    /// # }
    /// ```
    pub fn sample_bits(&self, u: u32) -> (f32, f32) {
        let n = self.intervals;
        let found = table::find_with(self.storage.words(), n, self.header, u);
        let k = found.index;
        let r = code_point_midpoint(found.reused_bits(u));
        let (a, b) = (self.value(k), self.value(k + 1));
        let mut x = position_in_bin(k, linear_position(a, b, r), n);
        // pdf(x), from the quantities at hand (the same formula, in the same order).
        let pmf = found.width() as f64 * INV_2_POW_32;
        let density =
            |x: f32| (pmf * n as f64 * linear_density(a, b, offset_in_bin(x, k, n))) as f32;
        let mut pdf = density(x);
        if pdf <= 0.0 {
            // Rounded onto a vertex of value 0: the next float in the interval.
            x = step_up_in_bin(x, k, n);
            pdf = density(x);
        }
        (x, pdf)
    }

    /// Only the interval `k` [`sample_bits`](Self::sample_bits)`(u)` puts `x` in, without `x`
    /// and its pdf: the cheap path.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseLinear1D;
    /// let p = PiecewiseLinear1D::from_values(&[1.0, 1.0, 3.0]).unwrap(); // areas 1, 2
    /// assert_eq!((p.sample_index_bits(0x5000_0000), p.sample_index_bits(0x6000_0000)), (0, 1));
    /// # }
    /// ```
    #[inline]
    pub fn sample_index_bits(&self, u: u32) -> usize {
        table::find_index_with(self.storage.words(), self.intervals, self.header, u)
    }

    /// The interval `k` [`sample_bits`](Self::sample_bits)`(u)` puts `x` in and the reused
    /// 0.32 fraction `ξ` inside its CDF share, from which the linear warp places `x`:
    /// `(k, ξ)`.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseLinear1D;
    /// let p = PiecewiseLinear1D::from_values(&[1.0, 1.0, 1.0]).unwrap();
    /// assert_eq!(p.sample_index_and_reused_bits(0xC000_0000), (1, 0x8000_0000));
    /// # }
    /// ```
    #[inline]
    pub fn sample_index_and_reused_bits(&self, u: u32) -> (usize, u32) {
        let found = table::find_with(self.storage.words(), self.intervals, self.header, u);
        (found.index, found.reused_bits(u))
    }

    /// The density at `x`: `pmf(k) · n · 2 lerp(v(k), v(k+1), t)/(v(k) + v(k+1))` with
    /// `k = ⌊x n⌋`, `t = x n − k`, on `[0, 1)`; 0 outside it and for NaN.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseLinear1D;
    /// let p = PiecewiseLinear1D::from_values(&[1.0, 3.0]).unwrap(); // ∫f = 2
    /// assert!((p.pdf(0.0) - 0.5).abs() < 1e-6 && (p.pdf(0.5) - 1.0).abs() < 1e-6);
    /// assert_eq!((p.pdf(1.0), p.pdf(-0.5), p.pdf(f32::NAN)), (0.0, 0.0, 0.0));
    /// # }
    /// ```
    pub fn pdf(&self, x: f32) -> f32 {
        if !(0.0..1.0).contains(&x) {
            return 0.0;
        }
        let n = self.intervals;
        let k = bin_of(x, n);
        let (start, end) = table::bin_range(self.storage.words(), n, k);
        if end <= start {
            return 0.0;
        }
        let t = offset_in_bin(x, k, n);
        let pmf = (end - start) as f64 * INV_2_POW_32;
        (pmf * n as f64 * linear_density(self.value(k), self.value(k + 1), t)) as f32
    }

    /// The `u` with `sample(u) ≈ x` (`x` clamped into `[0, 1)`): the interval's start in the
    /// CDF plus its probability times the linear CDF `t(a(2 − t) + b t)/(a + b)` at `t`.
    ///
    /// ```
    /// # #[cfg(feature = "alloc")] { // the Vec-backed constructor needs `alloc`
    /// use vzorek::distribution::PiecewiseLinear1D;
    /// let p = PiecewiseLinear1D::from_values(&[2.0, 2.0, 2.0]).unwrap(); // uniform
    /// assert!((p.invert(0.3) - 0.3).abs() < 1e-6);
    /// assert_eq!(p.sample(p.invert(0.7)).0, 0.7);
    /// # }
    /// ```
    pub fn invert(&self, x: f32) -> f32 {
        let x = clamp_unit(x);
        let n = self.intervals;
        let k = bin_of(x, n);
        let (start, end) = table::bin_range(self.storage.words(), n, k);
        let t = offset_in_bin(x, k, n);
        let within = linear_cdf(self.value(k), self.value(k + 1), t);
        let u = start + ((within * (end - start) as f64) as u64).min((end - start).max(1) - 1);
        table::fixed_to_f32_in(u.min(ONE_FIXED - 1), start, end.max(start + 1))
    }
}

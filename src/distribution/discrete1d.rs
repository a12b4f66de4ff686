//! [`Discrete1D`]: a discrete distribution over `0..n` by inversion of a fixed-point CDF.

use super::build;
use super::storage::{CdfStorage, CdfStorageMut};
use super::table;
use super::validate::{bins_of_table, check_bins, check_table, words_for};
use crate::Error;
use crate::fixed::{INV_2_POW_32_F32, ONE_FIXED, from_f32};

/// What [`Discrete1D::sample`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscreteSample {
    /// The chosen bin, always one with a positive weight.
    pub index: usize,
    /// The probability that a uniform `u32` selects `index`: the code points the bin owns
    /// divided by 2³² (rounded to `f32`). Divide by this, not by `weight / sum`.
    pub pmf: f32,
    /// The sample stretched back to `[0, 1)` inside the bin, `(u − cdf(index − 1)) / pmf`,
    /// computed in 0.32 fixed point and converted with [`crate::fixed::to_f32`], so it is
    /// never 1.0. It is uniform and independent of `index`, and can drive a further choice.
    pub reused: f32,
}

/// A discrete distribution over bins `0..len`, proportional to non-negative `f32` weights,
/// sampled by inverting its CDF, stored in `S` (see [`CdfStorage`]).
///
/// The CDF is kept as `u32` 0.32 fixed point: with `S = Σ wₖ`
/// (summed in `f64`, so `[f32::MAX, f32::MAX]` is fine), bin `i` owns the code points
/// `[⌊2³² Σ_{k<i} wₖ / S⌋, …)`, adjusted so that **every positive weight owns at least one
/// code point** (it can always be sampled by [`sample_bits`](Self::sample_bits)) and **a zero
/// weight owns none** (never sampled, at `u = 0`, at `u → 1` or on a tie). The widths sum to
/// exactly 2³², so [`pmf`](Self::pmf) is the exact probability of selection. The prefix sums
/// are exact integers: each weight is rounded once to 2⁻²⁰ of a code point, `⌊wₖ · 2⁵² / S⌉`,
/// and summed in `u64`, so the build is a few streaming passes over memory and gives the same
/// table on every target.
///
/// Lookup is a guide table over the CDF (one cell per bin) followed by a branchless binary
/// search inside the cell: expected O(1), worst case O(log n). Inversion is monotone, so it
/// keeps the stratification of its input (an alias table would not). Storage needed:
/// [`storage_words`]`(n) = 2n + 2` words.
///
/// # Storage
///
/// `S:` [`CdfStorage`] is where the words live: `&mut [u32]` (built with
/// [`new_in`](Self::new_in)), owned const-capacity [`Discrete1DOwned<N>`] (a
/// `heapless::Vec<u32, N>`, [`new_owned`](Self::new_owned), seen unsized as
/// [`Discrete1DView`]), `Vec<u32>` with feature `alloc` ([`from_weights`](Self::from_weights)),
/// or a read-only `&[u32]` / `&'static [u32]` table written by an earlier build
/// ([`from_table`](Self::from_table)). A function over any of them takes
/// `&Discrete1D<S>` with `S: CdfStorage + ?Sized`.
///
/// ```
/// use vzorek::distribution::{Discrete1D, storage_words};
/// let mut buffer = [0u32; storage_words(4)];
/// let d = Discrete1D::new_in(&[1.0, 0.0, 2.0, 1.0], &mut buffer[..]).unwrap();
/// assert_eq!(d.pmf(2), 0.5);
/// let s = d.sample(0.3); // cdf: [0, 0.25) → 0, [0.25, 0.75) → 2, [0.75, 1) → 3
/// assert_eq!(s.index, 2);
/// assert!((s.reused - 0.1).abs() < 1e-6);
/// assert_eq!(d.sample(0.0).index, 0);
/// assert_eq!(d.sample(1.0).index, 3);
/// assert_eq!(d.sample(f32::NAN).index, 0);
/// ```
#[derive(Clone, Debug)]
pub struct Discrete1D<S: ?Sized> {
    len: usize,
    pub(crate) weight_sum: f64,
    /// A copy of the table's header words, so sampling does not read them.
    header: table::Header,
    storage: S,
}

/// A [`Discrete1D`] in owned, const-capacity storage of `N` words ([`storage_words`]`(n)`
/// for `n` bins).
pub type Discrete1DOwned<const N: usize> = Discrete1D<heapless::Vec<u32, N>>;

/// The unsized view of a [`Discrete1DOwned`], so functions need not be generic over `N`:
/// `let view: &Discrete1DView = &owned;` (or [`Discrete1D::as_view`]).
pub type Discrete1DView = Discrete1D<heapless::VecView<u32>>;

/// Words of storage a distribution of `bins` bins needs: `2 · bins + 2` (the CDF, a guide
/// table and one word of bookkeeping). Saturates at `usize::MAX`.
///
/// ```
/// assert_eq!(vzorek::distribution::storage_words(16), 34);
/// ```
pub const fn storage_words(bins: usize) -> usize {
    match table::table_len(bins) {
        Some(words) => words,
        None => usize::MAX,
    }
}

impl<S: CdfStorageMut> Discrete1D<S> {
    /// Builds the distribution of `weights` in `storage`.
    ///
    /// # Errors
    ///
    /// - [`Error::Empty`]: no weights.
    /// - [`Error::NonFinite`] / [`Error::Negative`]: naming the first bad `weights[index]`
    ///   and its value.
    /// - [`Error::ZeroTotal`]: every weight is zero.
    /// - [`Error::CapacityExceeded`]: `storage` holds fewer than
    ///   [`storage_words`]`(weights.len())` words (needed and available given).
    ///
    /// ```
    /// use vzorek::{Error, distribution::{Discrete1D, storage_words}};
    /// let mut buffer = [0u32; storage_words(3)];
    /// let e = Discrete1D::new_in(&[1.0, f32::NAN, 2.0], &mut buffer[..]).unwrap_err();
    /// assert!(matches!(e, Error::NonFinite { what: "weights", index: 1, .. }));
    /// assert!(matches!(Discrete1D::new_in(&[0.0; 3], &mut buffer[..]), Err(Error::ZeroTotal { .. })));
    /// let mut small = [0u32; 4];
    /// assert!(matches!(Discrete1D::new_in(&[1.0; 3], &mut small[..]), Err(Error::CapacityExceeded { .. })));
    /// ```
    pub fn new_in(weights: &[f32], mut storage: S) -> Result<Self, Error> {
        let (weight_sum, header) = build_into(&mut storage, weights)?;
        Ok(Self {
            len: weights.len(),
            weight_sum,
            header,
            storage,
        })
    }
}

impl<S: CdfStorage> Discrete1D<S> {
    /// Loads the distribution whose table another build wrote: the [`table`](Self::table)
    /// words of a distribution of `n` bins (exactly [`storage_words`]`(n) = 2n + 2` words, so
    /// `n` is read from the length), in any storage, a read-only `&[u32]` or `&'static [u32]`
    /// included (a table in flash, built offline or by a `const fn`). Nothing is written.
    ///
    /// The table is checked in O(n) against the invariants of the tables
    /// [`new_in`](Self::new_in) writes (the first bin starts at 0; the starts never decrease
    /// up to the last positive bin, which is a bin; the bins after it start at `2³² − 1`;
    /// each guide entry is the bin holding its cell's first code point; the search step is
    /// the one the widest cell needs), so a corrupted table is an error, never a sample
    /// outside a positive bin, a wrong pmf or a panic. The weights' scale is not in the
    /// table: [`weight_sum`](Self::weight_sum) is 1 (the weights are taken to be the pmf).
    ///
    /// # Errors
    ///
    /// - [`Error::SizeMismatch`]: a length that is not `2n + 2` for some `n ≥ 1`.
    /// - [`Error::CapacityExceeded`]: more than `u32::MAX` bins.
    /// - [`Error::BadTable`]: naming the first word that breaks an invariant, its value and
    ///   the invariant.
    ///
    /// ```
    /// use vzorek::{Error, distribution::{Discrete1D, storage_words}};
    /// // Built offline (or at start-up), kept as a `static` in read-only memory.
    /// static LIGHTS: [u32; storage_words(3)] = [0, 0x4000_0000, 0xC000_0000, 0, 1, 1, 2, 1];
    /// let lights = Discrete1D::from_table(&LIGHTS[..]).unwrap();
    /// assert_eq!((lights.pmf(0), lights.pmf(1), lights.pmf(2)), (0.25, 0.5, 0.25));
    /// let mut buffer = [0u32; storage_words(3)];
    /// let built = Discrete1D::new_in(&[1.0, 2.0, 1.0], &mut buffer[..]).unwrap();
    /// assert_eq!(built.table(), &LIGHTS[..]);
    /// // One flipped word is an error naming it.
    /// let mut corrupted = LIGHTS;
    /// corrupted[2] = 0x3000_0000;
    /// let e = Discrete1D::from_table(&corrupted[..]).unwrap_err();
    /// assert!(matches!(e, Error::BadTable { index: 2, value: 0x3000_0000, .. }));
    /// ```
    pub fn from_table(table: S) -> Result<Self, Error> {
        let words = table.words();
        let n = bins_of_table("table", words.len())?;
        check_table("table", words, n, 0)?;
        Ok(Self {
            len: n,
            weight_sum: 1.0,
            header: table::Header::read(words, n),
            storage: table,
        })
    }

    /// The storage back, e.g. to reuse a buffer.
    pub fn into_storage(self) -> S {
        self.storage
    }
}

impl<S: CdfStorageMut + ?Sized> Discrete1D<S> {
    /// Rebuilds the distribution from new weights in the same storage, without reallocating
    /// when it is large enough (a `Vec` only grows). The number of bins may change. On error
    /// the distribution is left as it was.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete1D, storage_words};
    /// let mut buffer = [0u32; storage_words(3)];
    /// let mut d = Discrete1D::new_in(&[1.0, 1.0, 1.0], &mut buffer[..]).unwrap();
    /// d.rebuild(&[0.0, 0.0, 5.0]).unwrap();
    /// assert_eq!(d.sample(0.0).index, 2);
    /// assert!(d.rebuild(&[1.0, -1.0]).is_err());
    /// assert_eq!(d.len(), 3);
    /// ```
    pub fn rebuild(&mut self, weights: &[f32]) -> Result<(), Error> {
        (self.weight_sum, self.header) = build_into(&mut self.storage, weights)?;
        self.len = weights.len();
        Ok(())
    }
}

impl<S: CdfStorage + ?Sized> Discrete1D<S> {
    /// The number of bins (zero-weight ones included).
    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    /// The words of the table, exactly [`storage_words`]`(len)` of them: what
    /// [`from_table`](Self::from_table) loads back (write them out as a `static` to keep the
    /// distribution in read-only memory).
    pub fn table(&self) -> &[u32] {
        &self.storage.words()[..storage_words(self.len)]
    }

    /// Whether there are no bins; never true for a built distribution.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// `Σ wᵢ`, accumulated in `f64` over eight interleaved lanes (weight `i` in lane `i mod 8`,
    /// the lanes added pairwise), so it does not overflow for any `f32` weights; 1 for a
    /// distribution loaded by [`from_table`](Self::from_table).
    #[inline]
    pub fn weight_sum(&self) -> f64 {
        self.weight_sum
    }

    /// Samples a bin from `u ∈ [0, 1)` (clamped by [`clamp_unit`](crate::fixed::clamp_unit):
    /// NaN → 0, `u ≥ 1` → `1 − 2⁻²⁴`): `sample_bits(from_f32(u))`, so only the 24 significant
    /// bits of `u` count.
    ///
    /// **What 24 bits cost:** an `f32` in [0, 1) selects only every 256th code point, so a
    /// bin owning less than 2⁻²⁴ of the total is reachable only if its interval happens to
    /// hold one of them; the others can never be chosen, which is the flaw of
    /// `WeightedIndex<f32>` this table exists to avoid. With light powers spread over six
    /// decades (`10^(6u)`, u uniform; seed 2026 in `tests/distribution_reachability.rs`),
    /// **36 659 of 10⁵ lights and 533 600 of 10⁶ are unreachable through `sample`**, and
    /// none through [`sample_bits`](Self::sample_bits). Rescaling `u` first (e.g.
    /// `(u − p)/(1 − p)` after another choice) loses more bits still. Pass the sampler's
    /// bits (`Sampler::next_bits`, `RandomBits::next_bits`) to `sample_bits` whenever small
    /// bins matter; `sample` is for few bins of similar weight.
    #[inline]
    pub fn sample(&self, u: f32) -> DiscreteSample {
        self.sample_bits(from_f32(u))
    }

    /// Samples a bin from the 0.32 fraction `u`: the bin owning code point `u`, the largest
    /// `i` with `cdf(i − 1) ≤ u` among bins with positive weight, its pmf and the reused
    /// fraction `(u − cdf(i − 1)) / pmf(i)`.
    ///
    /// **Cost.** The lookup, which reads the bin's two ends with it, then the pmf (a
    /// conversion) and the exact `reused` fraction (one `f64` division). A caller that does
    /// not reuse `u` takes [`sample_index_and_pmf_bits`](Self::sample_index_and_pmf_bits)
    /// (light selection with its probability), or [`sample_index_bits`](Self::sample_index_bits)
    /// when it needs the pmf only for some samples ([`pmf`](Self::pmf)`(index)` on demand):
    /// the same index, about 0.6× and 0.45× the time of a full sample at 65 536 bins (see
    /// `BENCHMARKS.md`, #23).
    ///
    /// ```
    /// use vzorek::distribution::{Discrete1D, storage_words};
    /// // A weight of 10⁻³⁰ next to 1 owns one code point: only `sample_bits` can reach it.
    /// let mut buffer = [0u32; storage_words(2)];
    /// let d = Discrete1D::new_in(&[1.0, 1.0e-30], &mut buffer[..]).unwrap();
    /// assert_eq!(d.sample_bits(u32::MAX).index, 1);
    /// assert_eq!(d.sample(1.0).index, 0);
    /// assert_eq!(d.pmf_bits(1), 1);
    /// ```
    #[inline(always)]
    pub fn sample_bits(&self, u: u32) -> DiscreteSample {
        let found = table::find_with(self.storage.words(), self.len, self.header, u);
        DiscreteSample {
            index: found.index,
            // The same bits as `found.pmf()`; converted like `reused`, so that the two are
            // scaled as one pair and stored as one 8-byte word (two 4-byte stores read back
            // as one word, as by a caller copying the sample, would stall the load).
            pmf: found.width() as i64 as f32 * INV_2_POW_32_F32,
            reused: found.reused_f32(u),
        }
    }

    /// Only the bin [`sample_bits`](Self::sample_bits)`(u)` picks, without its pmf and reused
    /// fraction: the cheap path (light selection). Ask [`pmf`](Self::pmf)`(index)` later if
    /// needed.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete1D, storage_words};
    /// let mut buffer = [0u32; storage_words(3)];
    /// let lights = Discrete1D::new_in(&[1.0, 2.0, 1.0], &mut buffer[..]).unwrap();
    /// let light = lights.sample_index_bits(0x9000_0000);
    /// assert_eq!(light, lights.sample_bits(0x9000_0000).index);
    /// assert_eq!(lights.pmf(light), 0.5);
    /// ```
    #[inline(always)]
    pub fn sample_index_bits(&self, u: u32) -> usize {
        table::find_index_with(self.storage.words(), self.len, self.header, u)
    }

    /// The bin [`sample_bits`](Self::sample_bits)`(u)` picks and its pmf, without the reused
    /// fraction: `(s.index, s.pmf)` of `s = sample_bits(u)`, bit for bit, for a caller that
    /// weights the choice by its probability but does not reuse `u` (light selection with
    /// next-event estimation, say). The lookup already reads the bin's two ends, so the pmf
    /// costs a subtraction and a conversion.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete1D, storage_words};
    /// let mut buffer = [0u32; storage_words(3)];
    /// let lights = Discrete1D::new_in(&[1.0, 2.0, 1.0], &mut buffer[..]).unwrap();
    /// let (light, pmf) = lights.sample_index_and_pmf_bits(0x9000_0000);
    /// assert_eq!((light, pmf), (1, 0.5));
    /// let s = lights.sample_bits(0x9000_0000);
    /// assert_eq!((s.index, s.pmf), (light, pmf));
    /// ```
    #[inline(always)]
    pub fn sample_index_and_pmf_bits(&self, u: u32) -> (usize, f32) {
        let found = table::find_with(self.storage.words(), self.len, self.header, u);
        (found.index, found.pmf())
    }

    /// The bin [`sample_bits`](Self::sample_bits)`(u)` picks and its reused fraction as a
    /// 0.32 fraction (full precision, where `sample_bits` rounds it to `f32`), to drive a
    /// further choice.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete1D, storage_words};
    /// let mut buffer = [0u32; storage_words(2)];
    /// let d = Discrete1D::new_in(&[1.0, 1.0], &mut buffer[..]).unwrap();
    /// // The second half of [0, 1), three quarters of the way through it.
    /// assert_eq!(d.sample_index_and_reused_bits(0xE000_0000), (1, 0xC000_0000));
    /// ```
    #[inline]
    pub fn sample_index_and_reused_bits(&self, u: u32) -> (usize, u32) {
        let found = table::find_with(self.storage.words(), self.len, self.header, u);
        (found.index, found.reused_bits(u))
    }

    /// The probability of bin `index` (0 for an index out of range): `pmf_bits(index) · 2⁻³²`.
    #[inline]
    pub fn pmf(&self, index: usize) -> f32 {
        self.pmf_bits(index) as f32 * INV_2_POW_32_F32
    }

    /// Code points owned by bin `index` (0 for a zero weight or an index out of range); these
    /// sum to exactly 2³² over all bins.
    pub fn pmf_bits(&self, index: usize) -> u64 {
        if index >= self.len {
            return 0;
        }
        let (start, end) = table::bin_range(self.storage.words(), self.len, index);
        end - start
    }

    /// `P(X ≤ index) = cdf_bits(index) · 2⁻³²` (exact in `f64`); 1 past the end.
    pub fn cdf(&self, index: usize) -> f64 {
        self.cdf_bits(index) as f64 * (1.0 / ONE_FIXED as f64)
    }

    /// `2³² · P(X ≤ index)`: the end of bin `index` in 0.32 fixed point; 2³² past the end.
    pub fn cdf_bits(&self, index: usize) -> u64 {
        if index >= self.len {
            return ONE_FIXED;
        }
        table::bin_range(self.storage.words(), self.len, index).1
    }

    /// The code point that samples bin `index` with reused fraction `within` (0.32 fixed
    /// point): `start + ⌊within · width / 2³²⌋`, so `sample_bits(invert_bits(i, w))` gives
    /// back `i` and (up to the bin's resolution) `w`. `index` is clamped to `len − 1`; for a
    /// zero-weight bin, the first code point after it.
    pub fn invert_bits(&self, index: usize, within: u32) -> u32 {
        if self.len == 0 {
            return 0;
        }
        let (start, end) = table::bin_range(self.storage.words(), self.len, index);
        let offset = (within as u64 * (end - start)) >> 32;
        (start + offset).min(u32::MAX as u64) as u32
    }

    /// The `u` that [`sample`](Self::sample) maps to bin `index` with reused fraction
    /// `within` (clamped into `[0, 1)`): [`invert_bits`](Self::invert_bits) as an `f32`,
    /// rounded so that it stays inside the bin when some `f32` lies there.
    ///
    /// ```
    /// use vzorek::distribution::{Discrete1D, storage_words};
    /// let mut buffer = [0u32; storage_words(3)];
    /// let d = Discrete1D::new_in(&[1.0, 2.0, 1.0], &mut buffer[..]).unwrap();
    /// let u = d.invert(1, 0.5);
    /// assert_eq!(u, 0.5);
    /// assert_eq!(d.sample(u).index, 1);
    /// ```
    pub fn invert(&self, index: usize, within: f32) -> f32 {
        if self.len == 0 {
            return 0.0;
        }
        let (start, end) = table::bin_range(self.storage.words(), self.len, index);
        let u = self.invert_bits(index, from_f32(within)) as u64;
        table::fixed_to_f32_in(u, start, end.max(start + 1))
    }
}

impl<const N: usize> Discrete1D<heapless::Vec<u32, N>> {
    /// Builds the distribution of `weights` in owned storage of `N` words (at least
    /// [`storage_words`]`(weights.len())`).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    ///
    /// ```
    /// use vzorek::distribution::{Discrete1DOwned, Discrete1DView, storage_words};
    /// const WORDS: usize = storage_words(8);
    /// let d = Discrete1DOwned::<WORDS>::new_owned(&[1.0; 8]).unwrap();
    /// fn first_pmf(d: &Discrete1DView) -> f32 { d.pmf(0) }
    /// assert_eq!(first_pmf(&d), 0.125);
    /// assert!(Discrete1DOwned::<WORDS>::new_owned(&[1.0; 9]).is_err());
    /// ```
    pub fn new_owned(weights: &[f32]) -> Result<Self, Error> {
        Self::new_in(weights, heapless::Vec::new())
    }

    /// The unsized view, independent of `N`.
    pub fn as_view(&self) -> &Discrete1DView {
        self
    }
}

#[cfg(feature = "alloc")]
impl Discrete1D<alloc::vec::Vec<u32>> {
    /// Builds the distribution of `weights` in a new `Vec` (feature `alloc`), the same table
    /// as [`new_in`](Self::new_in) writes, its words pushed as they are produced (the `Vec` is
    /// not zero-filled first).
    ///
    /// # Errors
    ///
    /// - As [`new_in`](Self::new_in).
    ///
    /// ```
    /// use vzorek::distribution::Discrete1D;
    /// let d = Discrete1D::from_weights(&[f32::MAX, f32::MAX]).unwrap();
    /// assert_eq!(d.pmf(0), 0.5);
    /// assert_eq!(d.weight_sum(), 2.0 * f32::MAX as f64);
    /// ```
    pub fn from_weights(weights: &[f32]) -> Result<Self, Error> {
        check_bins("weights", weights.len())?;
        let summary = build::summarise_f32("weights", weights)?;
        let n = weights.len();
        let mut words = alloc::vec::Vec::new();
        words
            .try_reserve_exact(storage_words(n))
            .map_err(|_| Error::CapacityExceeded {
                what: "cdf storage",
                needed: storage_words(n),
                capacity: 0,
            })?;
        // Pushed in the order the words are produced: a new `Vec` is not zero-filled first.
        build::push_table(&mut words, &weights, &summary);
        Ok(Self {
            len: n,
            weight_sum: summary.sum,
            header: table::Header::read(&words, n),
            storage: words,
        })
    }
}

/// Validates, then builds `weights` into `storage`; nothing is written on error. Returns
/// the weights' sum and the table's header.
fn build_into<S: CdfStorageMut + ?Sized>(
    storage: &mut S,
    weights: &[f32],
) -> Result<(f64, table::Header), Error> {
    check_bins("weights", weights.len())?;
    let summary = build::summarise_f32("weights", weights)?;
    let n = weights.len();
    let words = words_for(storage, storage_words(n))?;
    build::write_table(words, &weights, &summary);
    Ok((summary.sum, table::Header::read(words, n)))
}

//! Distributions in caller storage: `vzorek::distribution::{Discrete1D, Discrete2D,
//! EnvMap}`.
//!
//! Each object is a small caller-owned struct that refers to a `uint32_t` array the caller
//! also owns: either storage of the size the `…_storage_words` function gives, which
//! `…_init` builds the table in, or a table an earlier build wrote out (`…_table`), which
//! `…_from_table` checks and then reads in place (a `static const` array in flash, say). The
//! array must outlive the object and must not be written while the object is in use; the
//! object may be copied (copies share the array) and, being read-only after init, shared
//! between threads (`vzorek_envmap_set_orientation` writes the object itself, not the array).

use core::ffi::c_int;

use crate::error::{code, vzorek_table_error, VZOREK_ERROR_NULL_POINTER, VZOREK_OK};
use crate::frame::vzorek_frame;
use crate::opaque::{fits, load, load_mut, slice, slice_mut, store, TAG_BASE};
use crate::types::{vzorek_uvec2, vzorek_vec2, vzorek_vec3};
use glam::Vec2;
use vzorek::distribution::{
    storage_words, storage_words_2d, Discrete1D, Discrete2D, Discrete2DSample, DiscreteSample,
    EnvMap, EnvMapSample,
};

/// A distribution over the caller's words. The lifetime is not `'static`: the C caller
/// keeps the storage alive and unwritten while the object is in use (the documented
/// contract), and no reference to it leaves an entry point.
/// cbindgen:ignore
type Words = &'static mut [u32];
/// A table loaded read-only, under the same contract as [`Words`].
/// cbindgen:ignore
type Table = &'static [u32];
/// cbindgen:ignore
type RustDiscrete1D = Discrete1D<Words>;
/// cbindgen:ignore
type TableDiscrete1D = Discrete1D<Table>;
/// cbindgen:ignore
type RustDiscrete2D = Discrete2D<Words>;
/// cbindgen:ignore
type TableDiscrete2D = Discrete2D<Table>;
/// cbindgen:ignore
type RustEnvMap = EnvMap<Words>;
/// cbindgen:ignore
type TableEnvMap = EnvMap<Table>;

/// `uint64_t` words of a `vzorek_discrete1d` (the table lives in the caller's storage).
pub const VZOREK_DISCRETE1D_WORDS: usize = 11;
/// `uint64_t` words of a `vzorek_discrete2d` and of a `vzorek_envmap`.
pub const VZOREK_DISCRETE2D_WORDS: usize = 15;

const _: () = assert!(fits::<RustDiscrete1D>(VZOREK_DISCRETE1D_WORDS));
const _: () = assert!(fits::<TableDiscrete1D>(VZOREK_DISCRETE1D_WORDS));
const _: () = assert!(fits::<RustDiscrete2D>(VZOREK_DISCRETE2D_WORDS));
const _: () = assert!(fits::<TableDiscrete2D>(VZOREK_DISCRETE2D_WORDS));
const _: () = assert!(fits::<RustEnvMap>(VZOREK_DISCRETE2D_WORDS));
const _: () = assert!(fits::<TableEnvMap>(VZOREK_DISCRETE2D_WORDS));

// One tag per Rust type: built by `…_init` in mutable storage ("D1", "D2", "EM"), or
// loaded by `…_from_table` from a read-only table ("T1", "T2", "TE").
const TAG_DISCRETE1D: u32 = TAG_BASE | 0x4431;
const TAG_DISCRETE1D_TABLE: u32 = TAG_BASE | 0x5431;
const TAG_DISCRETE2D: u32 = TAG_BASE | 0x4432;
const TAG_DISCRETE2D_TABLE: u32 = TAG_BASE | 0x5432;
const TAG_ENVMAP: u32 = TAG_BASE | 0x454d;
const TAG_ENVMAP_TABLE: u32 = TAG_BASE | 0x5445;

/// A discrete distribution over bins `0..bins`, proportional to non-negative weights, with
/// its fixed-point CDF in caller storage (`vzorek::distribution::Discrete1D`). Initialise
/// with `vzorek_discrete1d_init`. The fields are private.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct vzorek_discrete1d {
    /// Private: `VZOREK_…` tag of an initialised object, 0 otherwise.
    pub tag: u32,
    /// Private: reserved, 0.
    pub reserved: u32,
    /// Private: the distribution (sizes and a pointer to the storage).
    pub opaque: [u64; VZOREK_DISCRETE1D_WORDS],
}

/// A discrete distribution over the cells of a `columns × rows` grid (a marginal over rows,
/// a conditional per row), in caller storage (`vzorek::distribution::Discrete2D`). The
/// fields are private.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct vzorek_discrete2d {
    /// Private: tag.
    pub tag: u32,
    /// Private: reserved, 0.
    pub reserved: u32,
    /// Private: the distribution.
    pub opaque: [u64; VZOREK_DISCRETE2D_WORDS],
}

/// Importance sampling of directions by a `width × height` latitude–longitude environment
/// map (up = +z, φ = atan2(y, x), row 0 at the top; weights `L · sin θ`, pdf per
/// steradian), in caller storage (`vzorek::distribution::EnvMap`). The fields are private.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct vzorek_envmap {
    /// Private: tag.
    pub tag: u32,
    /// Private: reserved, 0.
    pub reserved: u32,
    /// Private: the map's distribution.
    pub opaque: [u64; VZOREK_DISCRETE2D_WORDS],
}

/// One draw from a `vzorek_discrete1d`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_discrete_sample {
    /// The chosen bin, always one with a positive weight.
    pub index: usize,
    /// The exact probability of choosing `index` (its share of the 2³² code points, rounded
    /// to `float`): divide by this.
    pub pmf: f32,
    /// The sample stretched back to [0, 1) inside the bin: uniform, independent of `index`,
    /// reusable for a further choice.
    pub reused: f32,
}

/// One draw from a `vzorek_discrete2d`: a cell of the grid.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_cell_sample {
    /// The chosen column (x).
    pub column: usize,
    /// The chosen row (y).
    pub row: usize,
    /// The probability of the cell, `pmf(row) · pmf(column | row)`.
    pub pmf: f32,
    /// Where the sample fell inside the cell, each coordinate in [0, 1).
    pub reused: vzorek_vec2,
}

/// One direction drawn from a `vzorek_envmap`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct vzorek_direction_sample {
    /// The unit direction, pointing towards the environment.
    pub direction: vzorek_vec3,
    /// Its density per steradian.
    pub pdf: f32,
    /// The pixel `(column, row)` it came from: look the radiance up there.
    pub pixel: vzorek_uvec2,
}

impl From<DiscreteSample> for vzorek_discrete_sample {
    #[inline(always)]
    fn from(s: DiscreteSample) -> vzorek_discrete_sample {
        vzorek_discrete_sample {
            index: s.index,
            pmf: s.pmf,
            reused: s.reused,
        }
    }
}

impl From<Discrete2DSample> for vzorek_cell_sample {
    #[inline(always)]
    fn from(s: Discrete2DSample) -> vzorek_cell_sample {
        vzorek_cell_sample {
            column: s.column,
            row: s.row,
            pmf: s.pmf,
            reused: s.reused.into(),
        }
    }
}

impl From<EnvMapSample> for vzorek_direction_sample {
    #[inline(always)]
    fn from(s: EnvMapSample) -> vzorek_direction_sample {
        vzorek_direction_sample {
            direction: s.direction.into(),
            pdf: s.pdf,
            pixel: s.pixel.into(),
        }
    }
}

/// A C distribution object, `{ tag, reserved, opaque[N] }`.
trait Object<const N: usize> {
    fn from_parts(tag: u32, opaque: [u64; N]) -> Self;
}

macro_rules! c_object {
    ($($t:ident: $n:expr),*) => {$(
        impl Object<{ $n }> for $t {
            #[inline(always)]
            fn from_parts(tag: u32, opaque: [u64; $n]) -> $t {
                $t {
                    tag,
                    reserved: 0,
                    opaque,
                }
            }
        }
    )*};
}
c_object!(
    vzorek_discrete1d: VZOREK_DISCRETE1D_WORDS,
    vzorek_discrete2d: VZOREK_DISCRETE2D_WORDS,
    vzorek_envmap: VZOREK_DISCRETE2D_WORDS
);

/// Writes to `*out` the Rust object `build` returns, stored under `tag`, and returns
/// `VZOREK_OK`; when `build` fails, the empty object (tag 0, which every entry point rejects
/// with its neutral value) and the failure's code. `VZOREK_ERROR_NULL_POINTER`, without
/// building, for a NULL `out`.
fn write_object<C: Object<N>, T, const N: usize>(
    out: *mut C,
    tag: u32,
    build: impl FnOnce() -> Result<T, c_int>,
) -> c_int {
    if out.is_null() {
        return VZOREK_ERROR_NULL_POINTER;
    }
    let mut opaque = [0; N];
    let (tag, status) = match build() {
        Ok(value) => {
            store::<T, N>(&mut opaque, value);
            (tag, VZOREK_OK)
        }
        Err(code) => (0, code),
    };
    // SAFETY: `out` is non-null and, by the contract of every entry point calling this,
    // writable; `write` does not read the (possibly uninitialised) old contents.
    unsafe { out.write(C::from_parts(tag, opaque)) };
    status
}

/// [`write_object`] for the distribution `load` reads from the caller's `words`-word
/// `table`; a `VZOREK_ERROR_BAD_TABLE`'s word, value and reason written to `*error` when it
/// is not NULL (zeros after any other status).
///
/// # Safety
/// `table` is NULL or points to `words` `uint32_t`s that outlive the object and are not
/// written while it is in use; `error` is NULL or writable.
unsafe fn load_table<C: Object<N>, T, const N: usize>(
    out: *mut C,
    tag: u32,
    table: *const u32,
    words: usize,
    error: *mut vzorek_table_error,
    load: impl FnOnce(Table) -> Result<T, vzorek::Error>,
) -> c_int {
    let mut detail = vzorek_table_error::NONE;
    let status = write_object(out, tag, || {
        // SAFETY: the caller's contract on `table`.
        let table = unsafe { slice(table, words)? };
        load(table).map_err(|e| {
            detail = vzorek_table_error::of(&e);
            code(&e)
        })
    });
    if !error.is_null() {
        // SAFETY: non-null and writable by the contract.
        unsafe { error.write(detail) };
    }
    status
}

/// `Some($body)` with `$d` bound to the Rust distribution in `$c` (a `*const` C object),
/// whichever of its two types the tag says it holds (`$built`, written by `…_init`, or
/// `$table`, by `…_from_table`), so `$body` is compiled for both; `None` for NULL or an
/// empty object.
macro_rules! with_object {
    ($c:expr, $n:expr, $built_tag:ident => $built:ty, $table_tag:ident => $table:ty,
     |$d:ident| $body:expr) => {{
        // SAFETY: every function taking this pointer requires it to be NULL or to point to
        // a live object of its type (initialised or zeroed).
        match unsafe { $c.as_ref() } {
            Some(c) if c.tag == $built_tag => {
                // SAFETY: only `write_object` writes a tag, right after storing its type.
                let $d = unsafe { load::<$built, { $n }>(&c.opaque) };
                Some($body)
            }
            Some(c) if c.tag == $table_tag => {
                // SAFETY: as above.
                let $d = unsafe { load::<$table, { $n }>(&c.opaque) };
                Some($body)
            }
            _ => None,
        }
    }};
}

/// [`with_object!`] for a `vzorek_discrete1d`.
macro_rules! discrete1d {
    ($c:expr, |$d:ident| $body:expr) => {
        with_object!($c, VZOREK_DISCRETE1D_WORDS, TAG_DISCRETE1D => RustDiscrete1D,
            TAG_DISCRETE1D_TABLE => TableDiscrete1D, |$d| $body)
    };
}

/// [`with_object!`] for a `vzorek_discrete2d`.
macro_rules! discrete2d {
    ($c:expr, |$d:ident| $body:expr) => {
        with_object!($c, VZOREK_DISCRETE2D_WORDS, TAG_DISCRETE2D => RustDiscrete2D,
            TAG_DISCRETE2D_TABLE => TableDiscrete2D, |$d| $body)
    };
}

/// [`with_object!`] for a `vzorek_envmap`.
macro_rules! envmap {
    ($c:expr, |$d:ident| $body:expr) => {
        with_object!($c, VZOREK_DISCRETE2D_WORDS, TAG_ENVMAP => RustEnvMap,
            TAG_ENVMAP_TABLE => TableEnvMap, |$d| $body)
    };
}

/// Writes `value` to `*out` and returns `true` when both are there; `false` (nothing
/// written) for `None` or a NULL `out`.
///
/// # Safety
/// `out` is NULL or writable.
unsafe fn write_some<T>(value: Option<T>, out: *mut T) -> bool {
    match value {
        Some(v) if !out.is_null() => {
            // SAFETY: non-null and writable by the contract.
            unsafe { out.write(v) };
            true
        }
        _ => false,
    }
}

/// The pointer and length of `table`, the length written to `*words` when not NULL; NULL
/// and 0 for `None`.
///
/// # Safety
/// `words` is NULL or writable.
unsafe fn table_out(table: Option<&[u32]>, words: *mut usize) -> *const u32 {
    let (pointer, len) = table.map_or((core::ptr::null(), 0), |t| (t.as_ptr(), t.len()));
    if !words.is_null() {
        // SAFETY: non-null and writable by the contract.
        unsafe { words.write(len) };
    }
    pointer
}

/// Words of storage a `vzorek_discrete1d` of `bins` bins needs: `2·bins + 2` (CDF, guide
/// table, bookkeeping); `SIZE_MAX` when that overflows.
#[no_mangle]
pub extern "C" fn vzorek_discrete1d_storage_words(bins: usize) -> usize {
    storage_words(bins)
}

/// Words of storage a `vzorek_discrete2d` (or a `vzorek_envmap`) of `columns × rows` cells
/// needs; `SIZE_MAX` when that overflows.
#[no_mangle]
pub extern "C" fn vzorek_discrete2d_storage_words(columns: usize, rows: usize) -> usize {
    storage_words_2d(columns, rows)
}

/// Builds the distribution of `weights[0..bins]` in `storage[0..words]` and writes it to
/// `*d`. Every positive weight can be drawn (it owns at least one of the 2³² code points),
/// a zero weight never.
///
/// Returns `VZOREK_OK`, or: `VZOREK_ERROR_NULL_POINTER` (`d`, `weights` or `storage` NULL);
/// `VZOREK_ERROR_MISALIGNED`; `VZOREK_ERROR_EMPTY` (`bins == 0`); `VZOREK_ERROR_NON_FINITE`
/// / `VZOREK_ERROR_NEGATIVE` (a NaN, infinite or negative weight);
/// `VZOREK_ERROR_ZERO_TOTAL` (all weights zero); `VZOREK_ERROR_CAPACITY_EXCEEDED`
/// (`words < vzorek_discrete1d_storage_words(bins)`). On failure `*d` is left empty
/// (sampling it gives index 0 with pmf 0).
///
/// # Safety
/// `d` is NULL or writable; `weights` is NULL or points to `bins` floats; `storage` is NULL
/// or points to `words` writable `uint32_t`s that outlive `*d` and are not written while it
/// is in use.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_init(
    d: *mut vzorek_discrete1d,
    weights: *const f32,
    bins: usize,
    storage: *mut u32,
    words: usize,
) -> c_int {
    write_object(d, TAG_DISCRETE1D, || {
        // SAFETY: the function's contract on `weights` and `storage`.
        let (weights, storage) = unsafe { (slice(weights, bins)?, slice_mut(storage, words)?) };
        RustDiscrete1D::new_in(weights, storage).map_err(|e| code(&e))
    })
}

/// Loads the distribution whose table an earlier build wrote out
/// (`vzorek_discrete1d_table`): `table[0..words]`, exactly
/// `vzorek_discrete1d_storage_words(bins)` words (so `bins` is read from `words`), read in
/// place and never written: a `static const uint32_t` array in flash works
/// (`Discrete1D::from_table`). The table is checked in O(bins) against the invariants of
/// the tables `vzorek_discrete1d_init` writes, so a corrupted one is an error, never a
/// sample outside a positive bin. The loaded object samples exactly as the one that wrote
/// the table; only `vzorek_discrete1d_weight_sum` differs (1: the scale of the weights is
/// not in the table).
///
/// Returns `VZOREK_OK`, or: `VZOREK_ERROR_NULL_POINTER` (`d` or `table` NULL);
/// `VZOREK_ERROR_MISALIGNED`; `VZOREK_ERROR_SIZE_MISMATCH` (`words` is not `2·bins + 2`
/// for some `bins ≥ 1`); `VZOREK_ERROR_CAPACITY_EXCEEDED` (more than 2³² − 1 bins);
/// `VZOREK_ERROR_BAD_TABLE` (a word breaks an invariant: `*error`, when not NULL, names
/// it, its value and the invariant; zeros after any other status). On failure `*d` is left
/// empty.
///
/// # Safety
/// `d` is NULL or writable; `table` is NULL or points to `words` `uint32_t`s that outlive
/// `*d` and are not written while it is in use; `error` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_from_table(
    d: *mut vzorek_discrete1d,
    table: *const u32,
    words: usize,
    error: *mut vzorek_table_error,
) -> c_int {
    // SAFETY: the function's contract on `table` and `error`.
    unsafe {
        load_table(d, TAG_DISCRETE1D_TABLE, table, words, error, |t| {
            TableDiscrete1D::from_table(t)
        })
    }
}

/// The words of the distribution's table (`Discrete1D::table`), exactly
/// `vzorek_discrete1d_storage_words(len)` of them, their number written to `*words` (when
/// not NULL): what `vzorek_discrete1d_from_table` loads back. The pointer is into the
/// object's storage (or the table it was loaded from) and lives as long as that. NULL (and
/// 0 written) for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`; `words` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_table(
    d: *const vzorek_discrete1d,
    words: *mut usize,
) -> *const u32 {
    let table = discrete1d!(d, |d| d.table());
    // SAFETY: `words` by the contract.
    unsafe { table_out(table, words) }
}

/// Draws a bin with a 0.32 fixed-point sample `u` (every `uint32_t` is valid): the bin whose
/// CDF interval holds `u`. `{0, 0, 0}` for NULL or an empty object.
///
/// # Safety
/// `d` is NULL or points to a `vzorek_discrete1d` (initialised or zeroed) whose storage is
/// alive and unchanged.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_sample_bits(
    d: *const vzorek_discrete1d,
    u: u32,
) -> vzorek_discrete_sample {
    discrete1d!(d, |d| d.sample_bits(u).into()).unwrap_or_default()
}

/// Draws a bin with a 0.32 sample `u` and keeps every bit of the position inside it: returns
/// the bin and writes the reused sample as a 0.32 fraction to `*reused_bits` (when not
/// NULL). 0 (and nothing written) for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`; `reused_bits` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_sample_index_and_reused_bits(
    d: *const vzorek_discrete1d,
    u: u32,
    reused_bits: *mut u32,
) -> usize {
    let drawn = discrete1d!(d, |d| d.sample_index_and_reused_bits(u));
    // SAFETY: `reused_bits` by the contract.
    unsafe { write_some(drawn.map(|(_, reused)| reused), reused_bits) };
    drawn.map_or(0, |(index, _)| index)
}

/// Draws a bin with a `float` sample `u` (clamped into [0, 1), NaN read as 0):
/// `vzorek_discrete1d_sample_bits(d, vzorek_from_f32(u))`. `{0, 0, 0}` for NULL or an empty
/// object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_sample(
    d: *const vzorek_discrete1d,
    u: f32,
) -> vzorek_discrete_sample {
    discrete1d!(d, |d| d.sample(u).into()).unwrap_or_default()
}

/// The exact probability of drawing bin `index` (0 for a zero weight, an index out of range,
/// NULL or an empty object).
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_pmf(d: *const vzorek_discrete1d, index: usize) -> f32 {
    discrete1d!(d, |d| d.pmf(index)).unwrap_or(0.0)
}

/// The CDF below bin `index` as a 0.32 fraction widened to 64 bits (`cdf_bits(bins) = 2³²`);
/// 0 for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_cdf_bits(
    d: *const vzorek_discrete1d,
    index: usize,
) -> u64 {
    discrete1d!(d, |d| d.cdf_bits(index)).unwrap_or(0)
}

/// The `float` sample that draws bin `index` with `reused == within`: the inverse of
/// `vzorek_discrete1d_sample`; 0 for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_invert(
    d: *const vzorek_discrete1d,
    index: usize,
    within: f32,
) -> f32 {
    discrete1d!(d, |d| d.invert(index, within)).unwrap_or(0.0)
}

/// The 0.32 sample that draws bin `index` at the 0.32 position `within` inside it: the
/// inverse of `vzorek_discrete1d_sample_bits`; 0 for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_invert_bits(
    d: *const vzorek_discrete1d,
    index: usize,
    within: u32,
) -> u32 {
    discrete1d!(d, |d| d.invert_bits(index, within)).unwrap_or(0)
}

/// The number of bins; 0 for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_len(d: *const vzorek_discrete1d) -> usize {
    discrete1d!(d, |d| d.len()).unwrap_or(0)
}

/// The sum of the weights (in `double`, in index order; 1 for a distribution loaded by
/// `vzorek_discrete1d_from_table`); 0 for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_weight_sum(d: *const vzorek_discrete1d) -> f64 {
    discrete1d!(d, |d| d.weight_sum()).unwrap_or(0.0)
}

/// Builds the distribution of the row-major `columns × rows` `weights` in
/// `storage[0..words]` and writes it to `*d`.
///
/// Returns `VZOREK_OK`, or the codes of `vzorek_discrete1d_init` (`VZOREK_ERROR_EMPTY` for
/// a zero `columns` or `rows`; `VZOREK_ERROR_CAPACITY_EXCEEDED` for
/// `words < vzorek_discrete2d_storage_words(columns, rows)` or a product that overflows).
///
/// # Safety
/// As `vzorek_discrete1d_init`, with `weights` pointing to `columns · rows` floats.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_init(
    d: *mut vzorek_discrete2d,
    columns: usize,
    rows: usize,
    weights: *const f32,
    storage: *mut u32,
    words: usize,
) -> c_int {
    write_object(d, TAG_DISCRETE2D, || {
        let cells = cell_count(columns, rows)?;
        // SAFETY: the function's contract on `weights` and `storage`.
        let (weights, storage) = unsafe { (slice(weights, cells)?, slice_mut(storage, words)?) };
        RustDiscrete2D::new_in(columns, rows, weights, storage).map_err(|e| code(&e))
    })
}

/// `columns · rows`, or the code for a product that does not fit.
fn cell_count(columns: usize, rows: usize) -> Result<usize, c_int> {
    columns
        .checked_mul(rows)
        .ok_or(crate::error::VZOREK_ERROR_CAPACITY_EXCEEDED)
}

/// Loads the `columns × rows` distribution whose table an earlier build wrote out
/// (`vzorek_discrete2d_table`): `table[0..words]`, exactly
/// `vzorek_discrete2d_storage_words(columns, rows)` words, read in place and never written
/// (`Discrete2D::from_table`). Checked in O(columns · rows) as
/// `vzorek_discrete1d_from_table` checks one table (the marginal and every row), with every
/// stored row sum finite and non-negative and a row drawable exactly when its sum is
/// positive. The loaded object samples exactly as the one that wrote the table.
///
/// Returns `VZOREK_OK`, or: `VZOREK_ERROR_NULL_POINTER`; `VZOREK_ERROR_MISALIGNED`;
/// `VZOREK_ERROR_EMPTY` (a zero `columns` or `rows`); `VZOREK_ERROR_SIZE_MISMATCH` (`words`
/// is not `vzorek_discrete2d_storage_words(columns, rows)`);
/// `VZOREK_ERROR_CAPACITY_EXCEEDED` (a size that overflows); `VZOREK_ERROR_BAD_TABLE` (as
/// `vzorek_discrete1d_from_table`, the index counted from `table[0]`). On failure `*d` is
/// left empty.
///
/// # Safety
/// As `vzorek_discrete1d_from_table`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_from_table(
    d: *mut vzorek_discrete2d,
    columns: usize,
    rows: usize,
    table: *const u32,
    words: usize,
    error: *mut vzorek_table_error,
) -> c_int {
    // SAFETY: the function's contract on `table` and `error`.
    unsafe {
        load_table(d, TAG_DISCRETE2D_TABLE, table, words, error, |t| {
            TableDiscrete2D::from_table(columns, rows, t)
        })
    }
}

/// The words of the distribution's table (`Discrete2D::table`), exactly
/// `vzorek_discrete2d_storage_words(columns, rows)` of them, their number written to
/// `*words` (when not NULL): what `vzorek_discrete2d_from_table` loads back. NULL (and 0
/// written) for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete2d_sample`; `words` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_table(
    d: *const vzorek_discrete2d,
    words: *mut usize,
) -> *const u32 {
    let table = discrete2d!(d, |d| d.table());
    // SAFETY: `words` by the contract.
    unsafe { table_out(table, words) }
}

/// Draws a cell with `u` (clamped into [0, 1)²): the row by `u.y` from the marginal, the
/// column by `u.x` from that row's conditional. All zeros for NULL or an empty object.
///
/// # Safety
/// `d` is NULL or points to a `vzorek_discrete2d` (initialised or zeroed) whose storage is
/// alive and unchanged.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_sample(
    d: *const vzorek_discrete2d,
    u: vzorek_vec2,
) -> vzorek_cell_sample {
    discrete2d!(d, |d| d.sample(u.into()).into()).unwrap_or_default()
}

/// Draws a cell with two 0.32 fractions (`u.x` for the column, `u.y` for the row).
///
/// # Safety
/// As `vzorek_discrete2d_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_sample_bits(
    d: *const vzorek_discrete2d,
    u: vzorek_uvec2,
) -> vzorek_cell_sample {
    discrete2d!(d, |d| d.sample_bits(u.into()).into()).unwrap_or_default()
}

/// Draws a cell with one sample: the row from `u`, the column from the row's reused value.
///
/// # Safety
/// As `vzorek_discrete2d_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_sample_reusing(
    d: *const vzorek_discrete2d,
    u: f32,
) -> vzorek_cell_sample {
    discrete2d!(d, |d| d.sample_reusing(u).into()).unwrap_or_default()
}

/// The exact probability of cell `(column, row)`; 0 out of range, for NULL or an empty
/// object.
///
/// # Safety
/// As `vzorek_discrete2d_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_pmf(
    d: *const vzorek_discrete2d,
    column: usize,
    row: usize,
) -> f32 {
    discrete2d!(d, |d| d.pmf(column, row)).unwrap_or(0.0)
}

/// The marginal probability of `row`; 0 out of range, for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete2d_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_row_pmf(d: *const vzorek_discrete2d, row: usize) -> f32 {
    discrete2d!(d, |d| d.row_pmf(row)).unwrap_or(0.0)
}

/// The `u` that draws cell `(column, row)` with `reused == within`: the inverse of
/// `vzorek_discrete2d_sample`; (0, 0) for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete2d_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_invert(
    d: *const vzorek_discrete2d,
    column: usize,
    row: usize,
    within: vzorek_vec2,
) -> vzorek_vec2 {
    discrete2d!(d, |d| d.invert(column, row, within.into()).into()).unwrap_or_default()
}

/// Builds the environment-map sampler of a `width × height` luminance image (row-major,
/// row 0 at the top) in `storage[0..words]`
/// (`words ≥ vzorek_discrete2d_storage_words(width, height)`) and writes it to `*env`.
///
/// Returns `VZOREK_OK`, or the codes of `vzorek_discrete2d_init` (a bad pixel is
/// `VZOREK_ERROR_NON_FINITE` / `VZOREK_ERROR_NEGATIVE`, an all-black map
/// `VZOREK_ERROR_ZERO_TOTAL`).
///
/// # Safety
/// As `vzorek_discrete2d_init`, with `luminance` pointing to `width · height` floats.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_init(
    env: *mut vzorek_envmap,
    width: usize,
    height: usize,
    luminance: *const f32,
    storage: *mut u32,
    words: usize,
) -> c_int {
    write_object(env, TAG_ENVMAP, || {
        let cells = cell_count(width, height)?;
        // SAFETY: the function's contract on `luminance` and `storage`.
        let (luminance, storage) =
            unsafe { (slice(luminance, cells)?, slice_mut(storage, words)?) };
        RustEnvMap::new_in(width, height, luminance, storage).map_err(|e| code(&e))
    })
}

/// As `vzorek_envmap_init`, from linear RGB pixels (`3 · width · height` floats, `r g b`
/// per pixel); the weight is the Rec. 709 luminance `0.2126 r + 0.7152 g + 0.0722 b`.
///
/// # Safety
/// As `vzorek_envmap_init`, with `rgb` pointing to `3 · width · height` floats.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_init_rgb(
    env: *mut vzorek_envmap,
    width: usize,
    height: usize,
    rgb: *const f32,
    storage: *mut u32,
    words: usize,
) -> c_int {
    write_object(env, TAG_ENVMAP, || {
        let cells = cell_count(width, height)?;
        // SAFETY: the function's contract on `rgb` (`cells` pixels of three floats each, and
        // `[f32; 3]` has the alignment of `f32`) and on `storage`.
        let (rgb, storage) = unsafe {
            (
                slice(rgb.cast::<[f32; 3]>(), cells)?,
                slice_mut(storage, words)?,
            )
        };
        RustEnvMap::from_rgb_in(width, height, rgb, storage).map_err(|e| code(&e))
    })
}

/// Loads the `width × height` map whose table an earlier build wrote out
/// (`vzorek_envmap_table`): `table[0..words]`, exactly
/// `vzorek_discrete2d_storage_words(width, height)` words, read in place and never written
/// (`EnvMap::from_table`), checked as `vzorek_discrete2d_from_table` checks a table (with
/// the rows weighted by their solid angle, as the map builds them). The loaded map samples
/// exactly as the one that wrote the table; its orientation is the identity (set it again
/// with `vzorek_envmap_set_orientation`: it is not in the table).
///
/// Returns `VZOREK_OK`, or the codes of `vzorek_discrete2d_from_table`. On failure `*env`
/// is left empty.
///
/// # Safety
/// As `vzorek_discrete1d_from_table`, with `env` for `d`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_from_table(
    env: *mut vzorek_envmap,
    width: usize,
    height: usize,
    table: *const u32,
    words: usize,
    error: *mut vzorek_table_error,
) -> c_int {
    // SAFETY: the function's contract on `table` and `error`.
    unsafe {
        load_table(env, TAG_ENVMAP_TABLE, table, words, error, |t| {
            TableEnvMap::from_table(width, height, t)
        })
    }
}

/// The words of the map's table (`EnvMap::table`), exactly
/// `vzorek_discrete2d_storage_words(width, height)` of them, their number written to
/// `*words` (when not NULL): what `vzorek_envmap_from_table` loads back. NULL (and 0
/// written) for NULL or an empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`; `words` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_table(
    env: *const vzorek_envmap,
    words: *mut usize,
) -> *const u32 {
    let table = envmap!(env, |e| e.table());
    // SAFETY: `words` by the contract.
    unsafe { table_out(table, words) }
}

/// Orients the map in the world by `to_world` (map → world: the map's `x`, `y`, `z` axes go
/// to the frame's; `EnvMap::set_orientation`): from then on every direction the map takes
/// or returns is a world direction, and densities per steradian are unchanged. The identity
/// frame gives back the unrotated map, bit for bit; `vzorek_mitsuba_to_world()` reads the
/// image as Mitsuba 3 and Blender do, with world +y up.
///
/// Returns `VZOREK_OK`; `VZOREK_ERROR_NULL_POINTER` for NULL; `VZOREK_ERROR_INVALID` for an
/// empty object; `VZOREK_ERROR_OUT_OF_RANGE` when the frame is not orthonormal within 10⁻⁵
/// (the orientation is left as it was).
///
/// # Safety
/// `env` is NULL or points to a writable `vzorek_envmap` (initialised or zeroed) that no
/// other thread uses meanwhile.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_set_orientation(
    env: *mut vzorek_envmap,
    to_world: vzorek_frame,
) -> c_int {
    // SAFETY: `env` is NULL or a live, exclusively borrowed object by the contract.
    let Some(c) = (unsafe { env.as_mut() }) else {
        return VZOREK_ERROR_NULL_POINTER;
    };
    let frame = to_world.into();
    let oriented = match c.tag {
        // SAFETY: only `write_object` writes a tag, right after storing its type.
        TAG_ENVMAP => unsafe { load_mut::<RustEnvMap, VZOREK_DISCRETE2D_WORDS>(&mut c.opaque) }
            .set_orientation(frame),
        // SAFETY: as above.
        TAG_ENVMAP_TABLE => {
            unsafe { load_mut::<TableEnvMap, VZOREK_DISCRETE2D_WORDS>(&mut c.opaque) }
                .set_orientation(frame)
        }
        _ => return crate::error::VZOREK_ERROR_INVALID,
    };
    oriented.map_or_else(|e| code(&e), |()| VZOREK_OK)
}

/// The map's orientation, map → world (the identity frame unless set); the zero frame for
/// NULL or an empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_orientation(env: *const vzorek_envmap) -> vzorek_frame {
    envmap!(env, |e| e.orientation().into()).unwrap_or_default()
}

/// The orientation for `vzorek_envmap_set_orientation` that reads a lat-long image as
/// Mitsuba 3's `envmap` plugin and Blender's equirectangular lookup do, with world +y up:
/// the map's +z is world +y, its φ = 0 (+x) is world −z, its φ = π/2 (+y) world +x
/// (`vzorek::distribution::MITSUBA_TO_WORLD`).
#[no_mangle]
pub extern "C" fn vzorek_mitsuba_to_world() -> vzorek_frame {
    vzorek::distribution::MITSUBA_TO_WORLD.into()
}

/// Draws a direction with `u` (clamped into [0, 1)²): a pixel by its weight `L · sin θ`,
/// then a direction uniform in solid angle inside it. All zeros for NULL or an empty object.
///
/// # Safety
/// `env` is NULL or points to a `vzorek_envmap` (initialised or zeroed) whose storage is
/// alive and unchanged.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_sample(
    env: *const vzorek_envmap,
    u: vzorek_vec2,
) -> vzorek_direction_sample {
    envmap!(env, |e| e.sample(Vec2::from(u)).into()).unwrap_or_default()
}

/// The density per steradian of `direction` (any length; 0 for a zero or non-finite one,
/// NULL or an empty object).
///
/// # Safety
/// As `vzorek_envmap_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_pdf(
    env: *const vzorek_envmap,
    direction: vzorek_vec3,
) -> f32 {
    envmap!(env, |e| e.pdf(direction.into())).unwrap_or(0.0)
}

/// The `u` that `vzorek_envmap_sample` maps to `direction`; (0, 0) for NULL or an empty
/// object.
///
/// # Safety
/// As `vzorek_envmap_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_invert(
    env: *const vzorek_envmap,
    direction: vzorek_vec3,
) -> vzorek_vec2 {
    envmap!(env, |e| e.invert(direction.into()).into()).unwrap_or_default()
}

/// The pixel `direction` looks up, written to `*pixel`; `false` (and `*pixel` untouched)
/// for a zero or non-finite direction, a NULL argument or an empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`; `pixel` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_pixel(
    env: *const vzorek_envmap,
    direction: vzorek_vec3,
    pixel: *mut vzorek_uvec2,
) -> bool {
    let found = envmap!(env, |e| e.pixel(direction.into())).flatten();
    // SAFETY: `pixel` by the contract.
    unsafe { write_some(found.map(vzorek_uvec2::from), pixel) }
}

/// The flat index `row · width + column` of `pixel` in the row-major `width × height` image
/// the map was built from, with the pixel clamped into the map (`EnvMap::texel_index`): keep
/// the radiance beside the map and read it at `texel_index(sample.pixel)`. 0 for NULL or an
/// empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_texel_index(
    env: *const vzorek_envmap,
    pixel: vzorek_uvec2,
) -> usize {
    envmap!(env, |e| e.texel_index(pixel.into())).unwrap_or(0)
}

/// The unit direction through continuous texel coordinates `texel` of the map (`(0, 0)` the
/// top-left corner, `(column + ½, row + ½)` a pixel's centre): `φ = 2π·texel.x/W`,
/// `θ = π·texel.y/H` (clamped to [0, π]), `(sin θ cos φ, sin θ sin φ, cos θ)`, in the world
/// frame of the map's orientation; a non-finite coordinate counts as 0. (0, 0, 0) for NULL
/// or an empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_texel_direction(
    env: *const vzorek_envmap,
    texel: vzorek_vec2,
) -> vzorek_vec3 {
    envmap!(env, |e| e.texel_direction(texel.into()).into()).unwrap_or_default()
}

/// The continuous texel coordinates of `direction` (any length), the inverse of
/// `vzorek_envmap_texel_direction`, written to `*texel`: `x ∈ [0, W)`, `y ∈ [0, H]`. `false`
/// (nothing written) for a zero or non-finite direction, a NULL argument or an empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`; `texel` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_texel_position(
    env: *const vzorek_envmap,
    direction: vzorek_vec3,
    texel: *mut vzorek_vec2,
) -> bool {
    let found = envmap!(env, |e| e.texel_position(direction.into())).flatten();
    // SAFETY: `texel` by the contract.
    unsafe { write_some(found.map(vzorek_vec2::from), texel) }
}

/// `vzorek_envmap_texel_direction` for a `width × height` map that does not exist yet (to
/// generate one), unoriented; a zero width or height counts as 1.
#[no_mangle]
pub extern "C" fn vzorek_latlong_texel_direction(
    texel: vzorek_vec2,
    width: usize,
    height: usize,
) -> vzorek_vec3 {
    vzorek::distribution::latlong_texel_direction(texel.into(), width, height).into()
}

/// `vzorek_envmap_texel_position` for a `width × height` map that does not exist yet,
/// unoriented; `false` (nothing written) for a zero or non-finite direction, a zero width or
/// height, or a NULL `texel`.
///
/// # Safety
/// `texel` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn vzorek_latlong_texel_position(
    direction: vzorek_vec3,
    width: usize,
    height: usize,
    texel: *mut vzorek_vec2,
) -> bool {
    let found = vzorek::distribution::latlong_texel_position(direction.into(), width, height);
    // SAFETY: `texel` by the contract.
    unsafe { write_some(found.map(vzorek_vec2::from), texel) }
}

/// The solid angle of a pixel in `row` (the same for every column), in steradians; 0 out of
/// range, for NULL or an empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_pixel_solid_angle(
    env: *const vzorek_envmap,
    row: usize,
) -> f64 {
    envmap!(env, |e| e.pixel_solid_angle(row)).unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::*;

    #[test]
    fn bad_weights_and_small_storage_are_typed_errors() {
        let mut d = vzorek_discrete1d::from_parts(0, [0; VZOREK_DISCRETE1D_WORDS]);
        let mut words = [0u32; 8];
        let w = words.as_mut_ptr();
        // SAFETY: all pointers are live arrays of the lengths given.
        unsafe {
            assert_eq!(
                vzorek_discrete1d_init(&mut d, [1.0, f32::NAN, 2.0].as_ptr(), 3, w, 8),
                VZOREK_ERROR_NON_FINITE
            );
            assert_eq!(
                vzorek_discrete1d_init(&mut d, [0.0; 3].as_ptr(), 3, w, 8),
                VZOREK_ERROR_ZERO_TOTAL
            );
            assert_eq!(
                vzorek_discrete1d_init(&mut d, [1.0; 4].as_ptr(), 4, w, 8),
                VZOREK_ERROR_CAPACITY_EXCEEDED
            );
            assert_eq!(
                vzorek_discrete1d_init(&mut d, core::ptr::null(), 3, w, 8),
                VZOREK_ERROR_NULL_POINTER
            );
            assert_eq!(
                vzorek_discrete1d_sample_bits(&d, 7),
                vzorek_discrete_sample::default()
            );
            assert_eq!(
                vzorek_discrete1d_init(&mut d, [1.0, 0.0, 3.0].as_ptr(), 3, w, 8),
                VZOREK_OK
            );
            assert_eq!(vzorek_discrete1d_pmf(&d, 2), 0.75);
            assert_eq!(vzorek_discrete1d_sample(&d, 0.5).index, 2);
        }
    }

    #[test]
    fn a_written_table_loads_back_and_a_corrupted_word_is_named() {
        // Discrete1D::from_table's documented example: weights 1, 2, 1.
        static LIGHTS: [u32; 8] = [0, 0x4000_0000, 0xC000_0000, 0, 1, 1, 2, 1];
        let mut built = vzorek_discrete1d::from_parts(0, [0; VZOREK_DISCRETE1D_WORDS]);
        let mut loaded = built;
        let mut storage = [0u32; 8];
        let mut error = vzorek_table_error::NONE;
        let mut words = 0;
        // SAFETY: all pointers are live arrays of the lengths given.
        unsafe {
            let weights = [1.0f32, 2.0, 1.0];
            assert_eq!(
                vzorek_discrete1d_init(&mut built, weights.as_ptr(), 3, storage.as_mut_ptr(), 8),
                VZOREK_OK
            );
            let table = vzorek_discrete1d_table(&built, &mut words);
            assert_eq!(core::slice::from_raw_parts(table, words), &LIGHTS[..]);
            assert_eq!(
                vzorek_discrete1d_from_table(&mut loaded, LIGHTS.as_ptr(), 8, &mut error),
                VZOREK_OK
            );
            assert_eq!(error, vzorek_table_error::NONE);
            for u in [
                0,
                1,
                0x3FFF_FFFF,
                0x4000_0000,
                0xBFFF_FFFF,
                0xC000_0000,
                u32::MAX,
            ] {
                assert_eq!(
                    vzorek_discrete1d_sample_bits(&loaded, u),
                    vzorek_discrete1d_sample_bits(&built, u)
                );
            }
            let mut corrupted = LIGHTS;
            corrupted[2] = 0x3000_0000;
            assert_eq!(
                vzorek_discrete1d_from_table(&mut loaded, corrupted.as_ptr(), 8, &mut error),
                VZOREK_ERROR_BAD_TABLE
            );
            assert_eq!((error.index, error.value), (2, 0x3000_0000));
            let reason = core::ffi::CStr::from_ptr(error.reason.as_ptr());
            assert_eq!(reason.to_str(), Ok("the starts decrease"));
            assert_eq!(vzorek_discrete1d_len(&loaded), 0, "a failed load is empty");
            assert!(vzorek_discrete1d_table(&loaded, &mut words).is_null() && words == 0);
            assert_eq!(
                vzorek_discrete1d_from_table(&mut loaded, LIGHTS.as_ptr(), 7, &mut error),
                VZOREK_ERROR_SIZE_MISMATCH
            );
            assert_eq!(error, vzorek_table_error::NONE);
        }
    }
}

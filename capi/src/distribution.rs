//! Distributions in caller storage: `vzorek::distribution::{Discrete1D, Discrete2D,
//! EnvMap}`.
//!
//! Each object is a small caller-owned struct that refers to a `uint32_t` array the caller
//! also owns, of the size the `…_storage_words` function gives. The array must outlive the
//! object and must not be written while the object is in use; the object may be copied
//! (copies share the array) and, being read-only after init, shared between threads.

use core::ffi::c_int;

use crate::error::{code, VZOREK_ERROR_NULL_POINTER, VZOREK_OK};
use crate::opaque::{fits, load, slice, slice_mut, store, TAG_BASE};
use crate::types::{vzorek_uvec2, vzorek_vec2, vzorek_vec3};
use glam::Vec2;
use vzorek::distribution::{storage_words, storage_words_2d, Discrete1D, Discrete2D, EnvMap};

/// A distribution over the caller's words. The lifetime is not `'static`: the C caller
/// keeps the storage alive and unwritten while the object is in use (the documented
/// contract), and no reference to it leaves an entry point.
/// cbindgen:ignore
type Words = &'static mut [u32];
/// cbindgen:ignore
type RustDiscrete1D = Discrete1D<Words>;
/// cbindgen:ignore
type RustDiscrete2D = Discrete2D<Words>;
/// cbindgen:ignore
type RustEnvMap = EnvMap<Words>;

/// `uint64_t` words of a `vzorek_discrete1d` (the table lives in the caller's storage).
pub const VZOREK_DISCRETE1D_WORDS: usize = 11;
/// `uint64_t` words of a `vzorek_discrete2d` and of a `vzorek_envmap`.
pub const VZOREK_DISCRETE2D_WORDS: usize = 15;

const _: () = assert!(fits::<RustDiscrete1D>(VZOREK_DISCRETE1D_WORDS));
const _: () = assert!(fits::<RustDiscrete2D>(VZOREK_DISCRETE2D_WORDS));
const _: () = assert!(fits::<RustEnvMap>(VZOREK_DISCRETE2D_WORDS));

const TAG_DISCRETE1D: u32 = TAG_BASE | 0x4431;
const TAG_DISCRETE2D: u32 = TAG_BASE | 0x4432;
const TAG_ENVMAP: u32 = TAG_BASE | 0x454d;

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

macro_rules! empty {
    ($t:ident, $n:expr) => {
        $t {
            tag: 0,
            reserved: 0,
            opaque: [0; $n],
        }
    };
}

/// The Rust object in `$c` (a `*const` C object) if its tag is `$tag`, else `None`.
macro_rules! object {
    ($c:expr, $tag:expr, $t:ty, $n:expr) => {{
        // SAFETY: every function taking this pointer requires it to be NULL or to point to
        // a live object of its type (initialised or zeroed).
        match unsafe { $c.as_ref() } {
            // SAFETY: only `init` writes the tag, right after storing this type.
            Some(c) if c.tag == $tag => Some(unsafe { load::<$t, { $n }>(&c.opaque) }),
            _ => None,
        }
    }};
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
    if d.is_null() {
        return VZOREK_ERROR_NULL_POINTER;
    }
    let mut out = empty!(vzorek_discrete1d, VZOREK_DISCRETE1D_WORDS);
    let status = (|| {
        // SAFETY: the function's contract on `weights` and `storage`.
        let (weights, storage) = unsafe { (slice(weights, bins)?, slice_mut(storage, words)?) };
        let built = RustDiscrete1D::new_in(weights, storage).map_err(|e| code(&e))?;
        store::<RustDiscrete1D, VZOREK_DISCRETE1D_WORDS>(&mut out.opaque, built);
        out.tag = TAG_DISCRETE1D;
        Ok(VZOREK_OK)
    })()
    .unwrap_or_else(|code| code);
    // SAFETY: `d` is non-null and writable by the contract.
    unsafe { d.write(out) };
    status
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
    match object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS) {
        Some(d) => {
            let s = d.sample_bits(u);
            vzorek_discrete_sample {
                index: s.index,
                pmf: s.pmf,
                reused: s.reused,
            }
        }
        None => vzorek_discrete_sample::default(),
    }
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
    match object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS) {
        Some(d) => {
            let (index, reused) = d.sample_index_and_reused_bits(u);
            if !reused_bits.is_null() {
                // SAFETY: non-null and writable by the contract.
                unsafe { reused_bits.write(reused) };
            }
            index
        }
        None => 0,
    }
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
    match object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS) {
        Some(d) => {
            let s = d.sample(u);
            vzorek_discrete_sample {
                index: s.index,
                pmf: s.pmf,
                reused: s.reused,
            }
        }
        None => vzorek_discrete_sample::default(),
    }
}

/// The exact probability of drawing bin `index` (0 for a zero weight, an index out of range,
/// NULL or an empty object).
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_pmf(d: *const vzorek_discrete1d, index: usize) -> f32 {
    object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS)
        .map_or(0.0, |d| d.pmf(index))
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
    object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS)
        .map_or(0, |d| d.cdf_bits(index))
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
    object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS)
        .map_or(0.0, |d| d.invert(index, within))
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
    object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS)
        .map_or(0, |d| d.invert_bits(index, within))
}

/// The number of bins; 0 for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_len(d: *const vzorek_discrete1d) -> usize {
    object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS).map_or(0, |d| d.len())
}

/// The sum of the weights (in `double`, in index order); 0 for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete1d_sample_bits`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete1d_weight_sum(d: *const vzorek_discrete1d) -> f64 {
    object!(d, TAG_DISCRETE1D, RustDiscrete1D, VZOREK_DISCRETE1D_WORDS)
        .map_or(0.0, |d| d.weight_sum())
}

fn sample_2d(s: vzorek::distribution::Discrete2DSample) -> vzorek_cell_sample {
    vzorek_cell_sample {
        column: s.column,
        row: s.row,
        pmf: s.pmf,
        reused: s.reused.into(),
    }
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
    if d.is_null() {
        return VZOREK_ERROR_NULL_POINTER;
    }
    let mut out = empty!(vzorek_discrete2d, VZOREK_DISCRETE2D_WORDS);
    let status = (|| {
        let cells = cell_count(columns, rows)?;
        // SAFETY: the function's contract on `weights` and `storage`.
        let (weights, storage) = unsafe { (slice(weights, cells)?, slice_mut(storage, words)?) };
        let built =
            RustDiscrete2D::new_in(columns, rows, weights, storage).map_err(|e| code(&e))?;
        store::<RustDiscrete2D, VZOREK_DISCRETE2D_WORDS>(&mut out.opaque, built);
        out.tag = TAG_DISCRETE2D;
        Ok(VZOREK_OK)
    })()
    .unwrap_or_else(|code| code);
    // SAFETY: `d` is non-null and writable by the contract.
    unsafe { d.write(out) };
    status
}

/// `columns · rows`, or the code for a product that does not fit.
fn cell_count(columns: usize, rows: usize) -> Result<usize, c_int> {
    columns
        .checked_mul(rows)
        .ok_or(crate::error::VZOREK_ERROR_CAPACITY_EXCEEDED)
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
    object!(d, TAG_DISCRETE2D, RustDiscrete2D, VZOREK_DISCRETE2D_WORDS)
        .map_or_else(Default::default, |d| sample_2d(d.sample(u.into())))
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
    object!(d, TAG_DISCRETE2D, RustDiscrete2D, VZOREK_DISCRETE2D_WORDS)
        .map_or_else(Default::default, |d| sample_2d(d.sample_bits(u.into())))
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
    object!(d, TAG_DISCRETE2D, RustDiscrete2D, VZOREK_DISCRETE2D_WORDS)
        .map_or_else(Default::default, |d| sample_2d(d.sample_reusing(u)))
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
    object!(d, TAG_DISCRETE2D, RustDiscrete2D, VZOREK_DISCRETE2D_WORDS)
        .map_or(0.0, |d| d.pmf(column, row))
}

/// The marginal probability of `row`; 0 out of range, for NULL or an empty object.
///
/// # Safety
/// As `vzorek_discrete2d_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_discrete2d_row_pmf(d: *const vzorek_discrete2d, row: usize) -> f32 {
    object!(d, TAG_DISCRETE2D, RustDiscrete2D, VZOREK_DISCRETE2D_WORDS)
        .map_or(0.0, |d| d.row_pmf(row))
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
    object!(d, TAG_DISCRETE2D, RustDiscrete2D, VZOREK_DISCRETE2D_WORDS)
        .map_or_else(Default::default, |d| {
            d.invert(column, row, within.into()).into()
        })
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
    // SAFETY: the function's contract on `luminance`, for `width · height` floats.
    envmap_init(env, storage, words, width, height, |cells| unsafe {
        let luminance = slice(luminance, cells)?;
        Ok(move |s| RustEnvMap::new_in(width, height, luminance, s))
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
    // SAFETY: the function's contract on `rgb`: `cells` pixels of three floats each, and
    // `[f32; 3]` has the alignment of `f32`.
    envmap_init(env, storage, words, width, height, |cells| unsafe {
        let rgb = slice(rgb.cast::<[f32; 3]>(), cells)?;
        Ok(move |s| RustEnvMap::from_rgb_in(width, height, rgb, s))
    })
}

fn envmap_init<B>(
    env: *mut vzorek_envmap,
    storage: *mut u32,
    words: usize,
    width: usize,
    height: usize,
    pixels: impl FnOnce(usize) -> Result<B, c_int>,
) -> c_int
where
    B: FnOnce(Words) -> Result<RustEnvMap, vzorek::Error>,
{
    if env.is_null() {
        return VZOREK_ERROR_NULL_POINTER;
    }
    let mut out = empty!(vzorek_envmap, VZOREK_DISCRETE2D_WORDS);
    let status = (|| {
        let build = pixels(cell_count(width, height)?)?;
        // SAFETY: the contract of the calling entry point on `storage`.
        let storage = unsafe { slice_mut(storage, words)? };
        let built = build(storage).map_err(|e| code(&e))?;
        store::<RustEnvMap, VZOREK_DISCRETE2D_WORDS>(&mut out.opaque, built);
        out.tag = TAG_ENVMAP;
        Ok(VZOREK_OK)
    })()
    .unwrap_or_else(|code| code);
    // SAFETY: `env` is non-null and writable by the contract.
    unsafe { env.write(out) };
    status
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
    match object!(env, TAG_ENVMAP, RustEnvMap, VZOREK_DISCRETE2D_WORDS) {
        Some(env) => {
            let s = env.sample(Vec2::from(u));
            vzorek_direction_sample {
                direction: s.direction.into(),
                pdf: s.pdf,
                pixel: s.pixel.into(),
            }
        }
        None => vzorek_direction_sample::default(),
    }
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
    object!(env, TAG_ENVMAP, RustEnvMap, VZOREK_DISCRETE2D_WORDS)
        .map_or(0.0, |e| e.pdf(direction.into()))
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
    object!(env, TAG_ENVMAP, RustEnvMap, VZOREK_DISCRETE2D_WORDS)
        .map_or_else(Default::default, |e| e.invert(direction.into()).into())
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
    let found = object!(env, TAG_ENVMAP, RustEnvMap, VZOREK_DISCRETE2D_WORDS)
        .and_then(|e| e.pixel(direction.into()));
    match found {
        Some(p) if !pixel.is_null() => {
            // SAFETY: non-null and writable by the contract.
            unsafe { pixel.write(vzorek_uvec2::from(p)) };
            true
        }
        _ => false,
    }
}

/// The unit direction through continuous texel coordinates `texel` of the map (`(0, 0)` the
/// top-left corner, `(column + ½, row + ½)` a pixel's centre): `φ = 2π·texel.x/W`,
/// `θ = π·texel.y/H` (clamped to [0, π]), `(sin θ cos φ, sin θ sin φ, cos θ)`; a non-finite
/// coordinate counts as 0. (0, 0, 0) for NULL or an empty object.
///
/// # Safety
/// As `vzorek_envmap_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_envmap_texel_direction(
    env: *const vzorek_envmap,
    texel: vzorek_vec2,
) -> vzorek_vec3 {
    object!(env, TAG_ENVMAP, RustEnvMap, VZOREK_DISCRETE2D_WORDS)
        .map_or_else(Default::default, |e| e.texel_direction(texel.into()).into())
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
    let found = object!(env, TAG_ENVMAP, RustEnvMap, VZOREK_DISCRETE2D_WORDS)
        .and_then(|e| e.texel_position(direction.into()));
    match found {
        Some(t) if !texel.is_null() => {
            // SAFETY: non-null and writable by the contract.
            unsafe { texel.write(t.into()) };
            true
        }
        _ => false,
    }
}

/// `vzorek_envmap_texel_direction` for a `width × height` map that does not exist yet (to
/// generate one); a zero width or height counts as 1.
#[no_mangle]
pub extern "C" fn vzorek_latlong_texel_direction(
    texel: vzorek_vec2,
    width: usize,
    height: usize,
) -> vzorek_vec3 {
    vzorek::distribution::latlong_texel_direction(texel.into(), width, height).into()
}

/// `vzorek_envmap_texel_position` for a `width × height` map that does not exist yet;
/// `false` (nothing written) for a zero or non-finite direction, a zero width or height, or
/// a NULL `texel`.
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
    match vzorek::distribution::latlong_texel_position(direction.into(), width, height) {
        Some(t) if !texel.is_null() => {
            // SAFETY: non-null and writable by the contract.
            unsafe { texel.write(t.into()) };
            true
        }
        _ => false,
    }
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
    object!(env, TAG_ENVMAP, RustEnvMap, VZOREK_DISCRETE2D_WORDS)
        .map_or(0.0, |e| e.pixel_solid_angle(row))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::*;

    #[test]
    fn bad_weights_and_small_storage_are_typed_errors() {
        let mut d = empty!(vzorek_discrete1d, VZOREK_DISCRETE1D_WORDS);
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
}

//! Per-pixel sample streams: `vzorek::sampler`, one caller-owned `vzorek_sampler` for every
//! kind.

use core::ffi::c_int;

use crate::error::{code, VZOREK_ERROR_NULL_POINTER, VZOREK_OK};
use crate::opaque::{fits, load_mut, slice_mut, store, TAG_BASE};
use crate::types::{vzorek_uvec2, vzorek_uvec4, vzorek_vec2, vzorek_vec4};
use glam::UVec2;
use vzorek::sampler::{
    Halton, HaltonScramble, Hammersley, Independent, LatinHypercube, Sampler, Sobol, Stratified,
};

/// Which sampler a `vzorek_sampler` runs. A `uint32_t` rather than a C `enum`, so that a
/// value this version does not know is an error code (`VZOREK_ERROR_INVALID`), never
/// undefined behaviour, and later kinds (ZSobol, lattice) do not change the ABI.
pub type vzorek_sampler_kind = u32;
/// Independent uniform samples (PCG32 keyed by pixel and index): the baseline.
pub const VZOREK_SAMPLER_INDEPENDENT: vzorek_sampler_kind = 0;
/// Jittered strata (`nx × ny` grid in 2D), shuffled per pixel and dimension.
pub const VZOREK_SAMPLER_STRATIFIED: vzorek_sampler_kind = 1;
/// N-rooks: every coordinate stratified on its own, shuffled independently.
pub const VZOREK_SAMPLER_LATIN_HYPERCUBE: vzorek_sampler_kind = 2;
/// Owen-scrambled Halton, one global sequence over a 128 × 128 pixel tile (PBRT-v4's
/// `HaltonSampler`).
pub const VZOREK_SAMPLER_HALTON: vzorek_sampler_kind = 3;
/// Padded 2D Hammersley, shuffled and Owen-scrambled per pixel and pair.
pub const VZOREK_SAMPLER_HAMMERSLEY: vzorek_sampler_kind = 4;
/// Padded Owen-scrambled Sobol (Burley 2020): every power-of-two prefix of a pixel's
/// samples is a (0, m, 2)-net in each pair of dimensions.
pub const VZOREK_SAMPLER_SOBOL: vzorek_sampler_kind = 5;

/// How a Halton sampler randomises its digits (`vzorek_sampler_init_halton`).
pub type vzorek_halton_scramble = u32;
/// Owen's nested uniform scrambling (the default of `VZOREK_SAMPLER_HALTON`).
pub const VZOREK_HALTON_SCRAMBLE_OWEN: vzorek_halton_scramble = 0;
/// A random permutation of the digits at each position.
pub const VZOREK_HALTON_SCRAMBLE_DIGIT_PERMUTATION: vzorek_halton_scramble = 1;
/// The plain radical inverse (deterministic; correlated in high dimensions).
pub const VZOREK_HALTON_SCRAMBLE_NONE: vzorek_halton_scramble = 2;

/// `uint64_t` words of a sampler's state: room for every sampler kind with headroom for
/// later ones, so adding a kind or a field keeps `sizeof(vzorek_sampler)` (256 bytes).
pub const VZOREK_SAMPLER_WORDS: usize = 31;

/// A sampler of any kind, owned by the caller (on the stack, in an array, one per thread):
/// initialise it with `vzorek_sampler_init` (or `…_init_halton`, `…_init_stratified`);
/// copying the struct copies the sampler. The fields are private state: do not read or
/// write them. A zero-initialised or failed sampler is rejected by every call (values 0).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct vzorek_sampler {
    /// Private: which kind was initialised (0 when none).
    pub tag: u32,
    /// Private: reserved, 0.
    pub reserved: u32,
    /// Private: the sampler's state.
    pub opaque: [u64; VZOREK_SAMPLER_WORDS],
}

const TAG_SAMPLER: u32 = TAG_BASE | 0x5300;
const TAG_INDEPENDENT: u32 = TAG_SAMPLER | VZOREK_SAMPLER_INDEPENDENT;
const TAG_STRATIFIED: u32 = TAG_SAMPLER | VZOREK_SAMPLER_STRATIFIED;
const TAG_LATIN_HYPERCUBE: u32 = TAG_SAMPLER | VZOREK_SAMPLER_LATIN_HYPERCUBE;
const TAG_HALTON: u32 = TAG_SAMPLER | VZOREK_SAMPLER_HALTON;
const TAG_HAMMERSLEY: u32 = TAG_SAMPLER | VZOREK_SAMPLER_HAMMERSLEY;
const TAG_SOBOL: u32 = TAG_SAMPLER | VZOREK_SAMPLER_SOBOL;

// Every sampler fits its C struct, aligned, without a destructor.
const _: () = assert!(fits::<Independent>(VZOREK_SAMPLER_WORDS));
const _: () = assert!(fits::<Stratified>(VZOREK_SAMPLER_WORDS));
const _: () = assert!(fits::<LatinHypercube>(VZOREK_SAMPLER_WORDS));
const _: () = assert!(fits::<Halton>(VZOREK_SAMPLER_WORDS));
const _: () = assert!(fits::<Hammersley>(VZOREK_SAMPLER_WORDS));
const _: () = assert!(fits::<Sobol>(VZOREK_SAMPLER_WORDS));

impl vzorek_sampler {
    const EMPTY: vzorek_sampler = vzorek_sampler {
        tag: 0,
        reserved: 0,
        opaque: [0; VZOREK_SAMPLER_WORDS],
    };
}

/// Runs `$body` with `$s` bound to the `&mut` Rust sampler in `$c`, or returns `$none` for an
/// object no init wrote.
macro_rules! with_sampler {
    ($c:expr, $s:ident => $body:expr, $none:expr) => {
        match $c.tag {
            TAG_INDEPENDENT => with_sampler!(@arm $c, Independent, $s => $body),
            TAG_STRATIFIED => with_sampler!(@arm $c, Stratified, $s => $body),
            TAG_LATIN_HYPERCUBE => with_sampler!(@arm $c, LatinHypercube, $s => $body),
            TAG_HALTON => with_sampler!(@arm $c, Halton, $s => $body),
            TAG_HAMMERSLEY => with_sampler!(@arm $c, Hammersley, $s => $body),
            TAG_SOBOL => with_sampler!(@arm $c, Sobol, $s => $body),
            _ => $none,
        }
    };
    (@arm $c:expr, $t:ty, $s:ident => $body:expr) => {{
        // SAFETY: the tag is written only by `init`, right after it stored this type in
        // `opaque`; nothing else writes either field (they are private to C callers).
        let $s = unsafe { load_mut::<$t, VZOREK_SAMPLER_WORDS>(&mut $c.opaque) };
        $body
    }};
}

/// Writes a freshly built sampler (or the empty object on failure) to `out`.
fn init(
    out: *mut vzorek_sampler,
    build: impl FnOnce(&mut vzorek_sampler) -> Result<(), vzorek::Error>,
) -> c_int {
    if out.is_null() {
        return VZOREK_ERROR_NULL_POINTER;
    }
    let mut sampler = vzorek_sampler::EMPTY;
    let status = match build(&mut sampler) {
        Ok(()) => VZOREK_OK,
        Err(error) => {
            sampler = vzorek_sampler::EMPTY;
            code(&error)
        }
    };
    // SAFETY: `out` is non-null and, by the function's contract, points to writable,
    // aligned storage for a `vzorek_sampler`; `write` does not read the (possibly
    // uninitialised) old contents.
    unsafe { out.write(sampler) };
    status
}

fn place<T>(c: &mut vzorek_sampler, tag: u32, sampler: T) {
    store::<T, VZOREK_SAMPLER_WORDS>(&mut c.opaque, sampler);
    c.tag = tag;
}

/// Initialises `*sampler` as a sampler of `kind` with `samples_per_pixel` samples per pixel
/// and a 64-bit `seed` (`vzorek::sampler::<Kind>::new(samples_per_pixel, seed)`).
///
/// Returns `VZOREK_OK`; `VZOREK_ERROR_NULL_POINTER` if `sampler` is NULL;
/// `VZOREK_ERROR_INVALID` if `samples_per_pixel` is 0 or `kind` is not a known kind (the
/// sampler is then left empty: every call on it returns 0).
///
/// The result depends only on `(kind, samples_per_pixel, seed)`: the same values in C and
/// Rust, on every target.
///
/// # Safety
/// `sampler` is NULL or points to writable memory for a `vzorek_sampler`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_init(
    sampler: *mut vzorek_sampler,
    kind: vzorek_sampler_kind,
    samples_per_pixel: u32,
    seed: u64,
) -> c_int {
    let spp = samples_per_pixel;
    init(sampler, |c| {
        match kind {
            VZOREK_SAMPLER_INDEPENDENT => place(c, TAG_INDEPENDENT, Independent::new(spp, seed)?),
            VZOREK_SAMPLER_STRATIFIED => place(c, TAG_STRATIFIED, Stratified::new(spp, seed)?),
            VZOREK_SAMPLER_LATIN_HYPERCUBE => {
                place(c, TAG_LATIN_HYPERCUBE, LatinHypercube::new(spp, seed)?)
            }
            VZOREK_SAMPLER_HALTON => place(c, TAG_HALTON, Halton::new(spp, seed)?),
            VZOREK_SAMPLER_HAMMERSLEY => place(c, TAG_HAMMERSLEY, Hammersley::new(spp, seed)?),
            VZOREK_SAMPLER_SOBOL => place(c, TAG_SOBOL, Sobol::new(spp, seed)?),
            _ => {
                return Err(vzorek::Error::Invalid {
                    what: "kind",
                    reason: "not a vzorek_sampler_kind",
                });
            }
        }
        Ok(())
    })
}

/// Initialises `*sampler` as a Halton sampler whose pixel tile covers a `width × height`
/// image (capped at 128 × 128; `vzorek_sampler_init` uses 128 × 128), with the digit
/// scrambling `scramble`.
///
/// Returns `VZOREK_OK`; `VZOREK_ERROR_NULL_POINTER`; `VZOREK_ERROR_INVALID` for
/// `samples_per_pixel == 0` or an unknown `scramble`; `VZOREK_ERROR_EMPTY` for a zero
/// `width` or `height`.
///
/// # Safety
/// As `vzorek_sampler_init`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_init_halton(
    sampler: *mut vzorek_sampler,
    samples_per_pixel: u32,
    seed: u64,
    width: u32,
    height: u32,
    scramble: vzorek_halton_scramble,
) -> c_int {
    init(sampler, |c| {
        let scramble = match scramble {
            VZOREK_HALTON_SCRAMBLE_OWEN => HaltonScramble::Owen,
            VZOREK_HALTON_SCRAMBLE_DIGIT_PERMUTATION => HaltonScramble::DigitPermutation,
            VZOREK_HALTON_SCRAMBLE_NONE => HaltonScramble::None,
            _ => {
                return Err(vzorek::Error::Invalid {
                    what: "scramble",
                    reason: "not a vzorek_halton_scramble",
                });
            }
        };
        let resolution = UVec2::new(width, height);
        let halton = Halton::with_resolution(samples_per_pixel, seed, resolution)?;
        place(c, TAG_HALTON, halton.with_scramble(scramble));
        Ok(())
    })
}

/// Initialises `*sampler` as a stratified sampler, with jitter inside each stratum
/// (`jitter = true`, the default of `vzorek_sampler_init`) or at the strata centres.
///
/// Returns `VZOREK_OK`; `VZOREK_ERROR_NULL_POINTER`; `VZOREK_ERROR_INVALID` for
/// `samples_per_pixel == 0`.
///
/// # Safety
/// As `vzorek_sampler_init`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_init_stratified(
    sampler: *mut vzorek_sampler,
    samples_per_pixel: u32,
    seed: u64,
    jitter: bool,
) -> c_int {
    init(sampler, |c| {
        let stratified = Stratified::new(samples_per_pixel, seed)?.with_jitter(jitter);
        place(c, TAG_STRATIFIED, stratified);
        Ok(())
    })
}

/// The kind `*sampler` was initialised as; `UINT32_MAX` for NULL or an empty sampler.
///
/// # Safety
/// `sampler` is NULL or points to a `vzorek_sampler` (initialised or zeroed).
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_kind_of(sampler: *const vzorek_sampler) -> u32 {
    // SAFETY: the function's contract.
    match unsafe { sampler.as_ref() } {
        Some(s) if (TAG_INDEPENDENT..=TAG_SOBOL).contains(&s.tag) => s.tag & 0xff,
        _ => u32::MAX,
    }
}

/// The samples per pixel `*sampler` was initialised with; 0 for NULL or an empty sampler.
///
/// # Safety
/// As `vzorek_sampler_kind_of`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_samples_per_pixel(sampler: *const vzorek_sampler) -> u32 {
    // SAFETY: the function's contract; the copy is read only.
    let Some(mut c) = (unsafe { sampler.as_ref() }).copied() else {
        return 0;
    };
    with_sampler!(c, s => s.samples_per_pixel(), 0)
}

/// Starts sample `index` of pixel `(x, y)`, at dimension 0. Does nothing for NULL or an
/// empty sampler.
///
/// # Safety
/// `sampler` is NULL or points to a `vzorek_sampler` (initialised or zeroed) that no other
/// thread uses during the call.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_start_pixel_sample(
    sampler: *mut vzorek_sampler,
    x: u32,
    y: u32,
    index: u32,
) {
    // SAFETY: the function's contract.
    if let Some(c) = unsafe { sampler.as_mut() } {
        with_sampler!(c, s => s.start_pixel_sample(UVec2::new(x, y), index), ())
    }
}

/// The next dimension as a `float` in [0, 1 − ε] (`vzorek_to_f32(vzorek_sampler_next_bits)`);
/// 0 for NULL or an empty sampler.
///
/// # Safety
/// As `vzorek_sampler_start_pixel_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_next_1d(sampler: *mut vzorek_sampler) -> f32 {
    // SAFETY: the function's contract.
    match unsafe { sampler.as_mut() } {
        Some(c) => with_sampler!(c, s => s.next_1d(), 0.0),
        None => 0.0,
    }
}

/// The next two dimensions as `float`s in [0, 1 − ε]; (0, 0) for NULL or an empty sampler.
///
/// # Safety
/// As `vzorek_sampler_start_pixel_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_next_2d(sampler: *mut vzorek_sampler) -> vzorek_vec2 {
    // SAFETY: the function's contract.
    match unsafe { sampler.as_mut() } {
        Some(c) => with_sampler!(c, s => s.next_2d().into(), vzorek_vec2::default()),
        None => vzorek_vec2::default(),
    }
}

/// The next four dimensions as `float`s in [0, 1 − ε] (`Sampler::next_4d`: Sobol draws
/// Sobol dimensions 0–3 here, the others two 2D values); zeros for NULL or an empty sampler.
///
/// # Safety
/// As `vzorek_sampler_start_pixel_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_next_4d(sampler: *mut vzorek_sampler) -> vzorek_vec4 {
    // SAFETY: the function's contract.
    match unsafe { sampler.as_mut() } {
        Some(c) => with_sampler!(c, s => s.next_4d().into(), vzorek_vec4::default()),
        None => vzorek_vec4::default(),
    }
}

/// The next four dimensions as 0.32 fixed-point fractions; zeros for NULL or an empty
/// sampler.
///
/// # Safety
/// As `vzorek_sampler_start_pixel_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_next_4d_bits(sampler: *mut vzorek_sampler) -> vzorek_uvec4 {
    // SAFETY: the function's contract.
    match unsafe { sampler.as_mut() } {
        Some(c) => with_sampler!(c, s => s.next_4d_bits().into(), vzorek_uvec4::default()),
        None => vzorek_uvec4::default(),
    }
}

/// Fills `out[0..count]` with the next `count` 2D values (dimensions advance by `2·count`),
/// the same values as `count` calls of `vzorek_sampler_next_2d` with one call and one
/// dispatch (about 5 instructions saved per value; BENCHMARKS.md, "The C ABI"). Returns
/// the number written: `count`, or 0 (nothing written) for a NULL argument or an empty
/// sampler.
///
/// # Safety
/// As `vzorek_sampler_start_pixel_sample`; `out` is NULL or points to `count` writable
/// `vzorek_vec2`s.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_fill_2d(
    sampler: *mut vzorek_sampler,
    out: *mut vzorek_vec2,
    count: usize,
) -> usize {
    // SAFETY: the function's contract on `sampler`.
    let Some(c) = (unsafe { sampler.as_mut() }) else {
        return 0;
    };
    // SAFETY: the function's contract on `out`.
    let Ok(out) = (unsafe { slice_mut(out, count) }) else {
        return 0;
    };
    with_sampler!(c, s => {
        for value in out.iter_mut() {
            *value = s.next_2d().into();
        }
        count
    }, 0)
}

/// The next dimension as a 0.32 fixed-point fraction (every bit the sampler made); 0 for
/// NULL or an empty sampler.
///
/// # Safety
/// As `vzorek_sampler_start_pixel_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_next_bits(sampler: *mut vzorek_sampler) -> u32 {
    // SAFETY: the function's contract.
    match unsafe { sampler.as_mut() } {
        Some(c) => with_sampler!(c, s => s.next_bits(), 0),
        None => 0,
    }
}

/// The next two dimensions as 0.32 fixed-point fractions; (0, 0) for NULL or an empty
/// sampler.
///
/// # Safety
/// As `vzorek_sampler_start_pixel_sample`.
#[no_mangle]
pub unsafe extern "C" fn vzorek_sampler_next_2d_bits(sampler: *mut vzorek_sampler) -> vzorek_uvec2 {
    // SAFETY: the function's contract.
    match unsafe { sampler.as_mut() } {
        Some(c) => with_sampler!(c, s => s.next_2d_bits().into(), vzorek_uvec2::default()),
        None => vzorek_uvec2::default(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::VZOREK_ERROR_INVALID;

    #[test]
    fn unknown_kind_and_zero_samples_per_pixel_leave_an_empty_sampler() {
        let mut s = vzorek_sampler::EMPTY;
        // SAFETY: `s` is a live sampler.
        unsafe {
            assert_eq!(vzorek_sampler_init(&mut s, 99, 4, 1), VZOREK_ERROR_INVALID);
            assert_eq!(vzorek_sampler_next_1d(&mut s), 0.0);
            assert_eq!(
                vzorek_sampler_init(&mut s, VZOREK_SAMPLER_SOBOL, 0, 1),
                VZOREK_ERROR_INVALID
            );
            assert_eq!(vzorek_sampler_kind_of(&s), u32::MAX);
            assert_eq!(
                vzorek_sampler_init(&mut s, VZOREK_SAMPLER_SOBOL, 4, 1),
                VZOREK_OK
            );
            assert_eq!(vzorek_sampler_kind_of(&s), VZOREK_SAMPLER_SOBOL);
            assert_eq!(
                vzorek_sampler_init(core::ptr::null_mut(), 0, 4, 1),
                VZOREK_ERROR_NULL_POINTER
            );
        }
    }

    #[test]
    fn every_kind_gives_the_rust_samplers_bits() {
        let mut rust = Sobol::new(16, 7).unwrap();
        let mut c = vzorek_sampler::EMPTY;
        // SAFETY: `c` is a live sampler.
        unsafe {
            assert_eq!(
                vzorek_sampler_init(&mut c, VZOREK_SAMPLER_SOBOL, 16, 7),
                VZOREK_OK
            );
            for index in 0..16 {
                rust.start_pixel_sample(UVec2::new(3, 9), index);
                vzorek_sampler_start_pixel_sample(&mut c, 3, 9, index);
                assert_eq!(vzorek_sampler_next_2d(&mut c), rust.next_2d().into());
                assert_eq!(vzorek_sampler_next_bits(&mut c), rust.next_bits());
            }
        }
    }
}

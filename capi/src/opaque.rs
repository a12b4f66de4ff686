//! Rust objects in C-sized words: the layout firewall between the two sides.
//!
//! A C object is `{ uint32_t tag; uint32_t reserved; uint64_t opaque[N]; }`. The Rust value
//! lives in `opaque`, written and read only through `store` and `load`, whose
//! compile-time assertion (`fits`) proves that it fits in `N` words, needs no more than
//! `uint64_t` alignment and has no destructor (the C caller just forgets the struct). The
//! `tag` says which Rust type, if any, was stored: a zero-initialised or failed object has a
//! tag no entry point accepts, so it is rejected rather than read.

use core::mem::{align_of, needs_drop, size_of};

/// `true` when a `T` fits in `words` `u64`s, is at most 8-aligned and needs no drop.
pub(crate) const fn fits<T>(words: usize) -> bool {
    size_of::<T>() <= words * size_of::<u64>()
        && align_of::<T>() <= align_of::<u64>()
        && !needs_drop::<T>()
}

/// Tags mark which Rust type a C object holds: `0x767a` ("vz") in the high half, so zeroed
/// memory (tag 0) is never a valid object.
pub(crate) const TAG_BASE: u32 = 0x767a_0000;

/// Writes `value` into `words`.
#[inline(always)]
pub(crate) fn store<T, const N: usize>(words: &mut [u64; N], value: T) {
    const { assert!(fits::<T>(N), "a Rust object outgrew its C struct") };
    // SAFETY: `words` is a live, exclusive `[u64; N]`; the assertion above proves that a `T`
    // fits in it and that its alignment (≤ 8) is met by the `u64` array. `write` does not
    // read or drop the old contents (plain words).
    unsafe { core::ptr::write(words.as_mut_ptr().cast::<T>(), value) }
}

/// The `T` in `words`.
///
/// # Safety
/// A `T` must have been written into `words` by [`store`] (the caller checks the tag) and
/// not overwritten since.
#[inline(always)]
pub(crate) unsafe fn load<T, const N: usize>(words: &[u64; N]) -> &T {
    const { assert!(fits::<T>(N), "a Rust object outgrew its C struct") };
    // SAFETY: size and alignment as in `store`; the caller guarantees a valid `T` is there.
    unsafe { &*words.as_ptr().cast::<T>() }
}

/// The `T` in `words`, mutably.
///
/// # Safety
/// As [`load`].
#[inline(always)]
pub(crate) unsafe fn load_mut<T, const N: usize>(words: &mut [u64; N]) -> &mut T {
    const { assert!(fits::<T>(N), "a Rust object outgrew its C struct") };
    // SAFETY: as in `load`, and `words` is borrowed exclusively.
    unsafe { &mut *words.as_mut_ptr().cast::<T>() }
}

/// A C array as a slice: `Err` names what is wrong with the pointer instead of trusting it.
///
/// # Safety
/// A non-null, aligned `ptr` must point to `len` initialised `T`s that stay unchanged for
/// `'a`.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Result<&'a [T], i32> {
    check_array(ptr, len)?;
    // SAFETY: checked non-null, aligned and not larger than `isize::MAX` bytes; the caller
    // guarantees the elements.
    Ok(unsafe { core::slice::from_raw_parts(ptr, len) })
}

/// A C array as a mutable slice, as [`slice`].
///
/// # Safety
/// A non-null, aligned `ptr` must point to `len` `T`s that nothing else reads or writes for
/// `'a`.
pub(crate) unsafe fn slice_mut<'a, T>(ptr: *mut T, len: usize) -> Result<&'a mut [T], i32> {
    check_array(ptr.cast_const(), len)?;
    // SAFETY: as in `slice`, with exclusivity from the caller.
    Ok(unsafe { core::slice::from_raw_parts_mut(ptr, len) })
}

fn check_array<T>(ptr: *const T, len: usize) -> Result<(), i32> {
    use crate::error::*;
    if ptr.is_null() {
        Err(VZOREK_ERROR_NULL_POINTER)
    } else if !ptr.is_aligned() {
        Err(VZOREK_ERROR_MISALIGNED)
    } else if len
        .checked_mul(size_of::<T>())
        .is_none_or(|b| b > isize::MAX as usize)
    {
        Err(VZOREK_ERROR_CAPACITY_EXCEEDED)
    } else {
        Ok(())
    }
}

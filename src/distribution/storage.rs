//! Where a distribution keeps its `u32` words: two traits, implemented for the kinds of
//! storage the crate supports (the shape of heapless 0.9's `VecInner<S>`).
//!
//! | storage | type | capacity | [`CdfStorage`] (sample) | [`CdfStorageMut`] (build) |
//! |---|---|---|---|---|
//! | owned, const capacity | `heapless::Vec<u32, N>` | `N` words, checked at build time | yes | yes |
//! | its unsized view | `heapless::VecView<u32>` | the `N` of the `Vec` it views | yes | yes |
//! | borrowed, writable | `&mut [u32]` | the slice's length | yes | yes |
//! | borrowed, read-only | `&[u32]`, `&'static [u32]` (a table in flash or `.rodata`) | the slice's length | yes | no: load it with `from_table` |
//! | heap (feature `alloc`) | `alloc::vec::Vec<u32>` | grows as needed | yes | yes |
//!
//! A distribution built in owned storage can be passed around as `&Discrete1DView` (and the
//! other `…View`s) without the callee being generic over `N`; a function taking "any light
//! table" is generic over the storage: `fn f<S: CdfStorage + ?Sized>(d: &Discrete1D<S>)`.

use heapless::vec::{VecInner, VecStorage};

mod sealed {
    pub trait Sealed {}
}

/// Storage a distribution reads its `u32` words from (every distribution's `S`).
///
/// Sealed: the distributions rely on the words staying as they were written or validated
/// while they hold the storage, so only the crate's own implementations exist
/// (`heapless::Vec<u32, N>`, `heapless::VecView<u32>`, `&mut [u32]`, `&[u32]`, and
/// `Vec<u32>` with feature `alloc`). A read-only `&[u32]` can only be loaded with a validated
/// `from_table` constructor; the others can also be built into ([`CdfStorageMut`]).
///
/// ```
/// use vzorek::distribution::{CdfStorage, Discrete1D, storage_words};
/// // Any light table, whatever its storage.
/// fn brightest<S: CdfStorage + ?Sized>(lights: &Discrete1D<S>) -> usize {
///     (0..lights.len()).max_by_key(|&i| lights.pmf_bits(i)).unwrap_or(0)
/// }
/// let mut buffer = [0u32; storage_words(3)];
/// let lights = Discrete1D::new_in(&[1.0, 5.0, 2.0], &mut buffer[..]).unwrap();
/// assert_eq!(brightest(&lights), 1);
/// ```
pub trait CdfStorage: sealed::Sealed {
    /// The words, as the distribution wrote or validated them.
    fn words(&self) -> &[u32];
}

/// Storage a distribution can be built into: [`CdfStorage`] that can be written and sized.
///
/// Sealed, as [`CdfStorage`]; every storage but a read-only `&[u32]` implements it.
pub trait CdfStorageMut: CdfStorage {
    /// Makes at least `needed` words available and returns them; `Err(capacity)` when the
    /// storage cannot hold that many (nothing is changed then).
    fn words_for(&mut self, needed: usize) -> Result<&mut [u32], usize>;
}

impl<S: VecStorage<u32> + ?Sized> sealed::Sealed for VecInner<u32, usize, S> {}

impl<S: VecStorage<u32> + ?Sized> CdfStorage for VecInner<u32, usize, S> {
    #[inline]
    fn words(&self) -> &[u32] {
        self.as_slice()
    }
}

impl<S: VecStorage<u32> + ?Sized> CdfStorageMut for VecInner<u32, usize, S> {
    fn words_for(&mut self, needed: usize) -> Result<&mut [u32], usize> {
        if needed > self.capacity() {
            return Err(self.capacity());
        }
        if self.len() < needed {
            self.resize(needed, 0).map_err(|_| self.capacity())?;
        }
        Ok(self.as_mut_slice())
    }
}

impl sealed::Sealed for &mut [u32] {}

impl CdfStorage for &mut [u32] {
    #[inline]
    fn words(&self) -> &[u32] {
        self
    }
}

impl CdfStorageMut for &mut [u32] {
    fn words_for(&mut self, needed: usize) -> Result<&mut [u32], usize> {
        if needed > self.len() {
            Err(self.len())
        } else {
            Ok(self)
        }
    }
}

impl sealed::Sealed for &[u32] {}

impl CdfStorage for &[u32] {
    #[inline]
    fn words(&self) -> &[u32] {
        self
    }
}

#[cfg(feature = "alloc")]
impl sealed::Sealed for alloc::vec::Vec<u32> {}

#[cfg(feature = "alloc")]
impl CdfStorage for alloc::vec::Vec<u32> {
    #[inline]
    fn words(&self) -> &[u32] {
        self
    }
}

#[cfg(feature = "alloc")]
impl CdfStorageMut for alloc::vec::Vec<u32> {
    fn words_for(&mut self, needed: usize) -> Result<&mut [u32], usize> {
        if self.len() < needed {
            let extra = needed - self.len();
            self.try_reserve_exact(extra).map_err(|_| self.capacity())?;
            self.resize(needed, 0);
        }
        Ok(self)
    }
}

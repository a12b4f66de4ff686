//! Where a distribution keeps its `u32` words: one trait, implemented for the three kinds of
//! storage the crate supports (the shape of heapless 0.9's `VecInner<S>`).
//!
//! | storage | type | capacity |
//! |---|---|---|
//! | owned, const capacity | `heapless::Vec<u32, N>` | `N` words, checked at build time |
//! | borrowed | `&mut [u32]` | the slice's length |
//! | heap (feature `alloc`) | `alloc::vec::Vec<u32>` | grows as needed |
//!
//! and `heapless::VecView<u32>`, the unsized view a `heapless::Vec<u32, N>` coerces to, so a
//! distribution built in owned storage can be passed around as `&Discrete1DView` without the
//! callee being generic over `N`.

use heapless::vec::{VecInner, VecStorage};

mod sealed {
    pub trait Sealed {}
}

/// Storage for the `u32` words of a distribution's tables.
///
/// Sealed: the distributions rely on the words they wrote staying as they left them, so only
/// the crate's own implementations exist (`heapless::Vec<u32, N>`, `heapless::VecView<u32>`,
/// `&mut [u32]`, and `Vec<u32>` with feature `alloc`).
pub trait CdfStorage: sealed::Sealed {
    /// The words, as the distribution wrote them.
    fn words(&self) -> &[u32];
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

    fn words_for(&mut self, needed: usize) -> Result<&mut [u32], usize> {
        if needed > self.len() {
            Err(self.len())
        } else {
            Ok(self)
        }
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

    fn words_for(&mut self, needed: usize) -> Result<&mut [u32], usize> {
        if self.len() < needed {
            let extra = needed - self.len();
            self.try_reserve_exact(extra).map_err(|_| self.capacity())?;
            self.resize(needed, 0);
        }
        Ok(self)
    }
}

//! PCG32: the crate's small, fast, seedable random number generator.
//!
//! M. E. O'Neill, *PCG: A Family of Simple Fast Space-Efficient Statistically Good Algorithms
//! for Random Number Generation* (2014): a 64-bit linear congruential state
//! `s ← s · 6364136223846793005 + inc` (with `inc` odd, selecting one of 2⁶³ streams) and
//! the XSH-RR output permutation, `rotr(((s ⊕ (s ≫ 18)) ≫ 27) as u32, s ≫ 59)`.
//!
//! The outputs match the reference implementation (`pcg32_srandom_r` / `pcg32_random_r`),
//! bit for bit on every target, since only wrapping integer arithmetic is involved.
//!
//! ```
//! use vzorek::rng::Pcg32;
//! let mut rng = Pcg32::new(42, 54);
//! assert_eq!(rng.next_u32(), 0xa15c_02b7); // the reference implementation's first output
//! let u = rng.next_f32();
//! assert!((0.0..1.0).contains(&u));
//! ```
//!
//! With feature `rand_core`, [`Pcg32`] implements `rand_core::Rng` (through `TryRng` with
//! `Infallible`), so it can drive any `rand` distribution, and [`RandomBits`] is implemented
//! for every `rand_core::Rng`, so the crate's routines that need random bits accept any of
//! them.

use crate::fixed;

const MULTIPLIER: u64 = 6_364_136_223_846_793_005;
const DEFAULT_STREAM: u64 = 0xda3e_39cb_94b9_5bdb;

/// A source of uniformly distributed 32-bit words.
///
/// Implemented by [`Pcg32`], and with feature `rand_core` by every `rand_core::Rng`. Routines
/// that consume randomness (shuffles, rejection sampling, scramble seeds) take
/// `&mut impl RandomBits`.
pub trait RandomBits {
    /// The next uniformly distributed `u32`.
    fn next_bits(&mut self) -> u32;

    /// A uniform `f32` in `[0, 1)`: [`fixed::to_f32`] of [`RandomBits::next_bits`].
    #[inline]
    fn next_unit_f32(&mut self) -> f32 {
        fixed::to_f32(self.next_bits())
    }

    /// A uniform integer in `0..n` without bias (Lemire's nearly-divisionless method,
    /// *Fast Random Integer Generation in an Interval*, 2019). Returns 0 for `n = 0`.
    #[inline]
    fn next_below(&mut self, n: u32) -> u32 {
        if n == 0 {
            return 0;
        }
        let mut m = self.next_bits() as u64 * n as u64;
        if (m as u32) < n {
            // Reject the low end that would over-represent some residues.
            let threshold = n.wrapping_neg() % n;
            while (m as u32) < threshold {
                m = self.next_bits() as u64 * n as u64;
            }
        }
        (m >> 32) as u32
    }
}

/// The PCG32 generator (XSH-RR 64/32) with a selectable stream.
///
/// 16 bytes of state, period 2⁶⁴ per stream, 2⁶³ streams. `Clone` and `Eq`, so a sampler can
/// snapshot and compare it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Pcg32 {
    state: u64,
    inc: u64,
}

impl Default for Pcg32 {
    /// The reference implementation's default generator (`PCG32_INITIALIZER`).
    fn default() -> Self {
        Pcg32 {
            state: 0x853c_49e6_748f_ea9b,
            inc: DEFAULT_STREAM,
        }
    }
}

impl Pcg32 {
    /// Seeds the generator like the reference `pcg32_srandom_r(seed, stream)`:
    /// `inc = 2·stream + 1`, `s = 0`, step, `s += seed`, step.
    ///
    /// ```
    /// use vzorek::rng::Pcg32;
    /// assert_ne!(Pcg32::new(1, 0), Pcg32::new(1, 1)); // different streams
    /// ```
    #[inline]
    pub const fn new(seed: u64, stream: u64) -> Pcg32 {
        let inc = (stream << 1) | 1;
        let mut state = 0u64.wrapping_mul(MULTIPLIER).wrapping_add(inc);
        state = state.wrapping_add(seed);
        state = state.wrapping_mul(MULTIPLIER).wrapping_add(inc);
        Pcg32 { state, inc }
    }

    /// A generator on the default stream, seeded with `seed`.
    ///
    /// ```
    /// let mut a = vzorek::rng::Pcg32::from_seed(7);
    /// let mut b = vzorek::rng::Pcg32::from_seed(7);
    /// assert_eq!(a.next_u32(), b.next_u32());
    /// ```
    #[inline]
    pub const fn from_seed(seed: u64) -> Pcg32 {
        Pcg32::new(seed, DEFAULT_STREAM >> 1)
    }

    /// The next 32 random bits.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULTIPLIER).wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// The next 64 random bits: two outputs, the first in the high half.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let hi = self.next_u32() as u64;
        let lo = self.next_u32() as u64;
        (hi << 32) | lo
    }

    /// A uniform `f32` in `[0, 1)` with 24 random bits: `fixed::to_f32(next_u32())`.
    ///
    /// ```
    /// let mut rng = vzorek::rng::Pcg32::from_seed(3);
    /// assert!((0..1000).all(|_| rng.next_f32() < 1.0));
    /// ```
    #[inline]
    pub fn next_f32(&mut self) -> f32 {
        fixed::to_f32(self.next_u32())
    }

    /// A uniform `f64` in `[0, 1)` with 53 random bits.
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// Moves the generator `delta` steps forward (or, with wrapping, backward) in O(log delta)
    /// (F. Brown, *Random Number Generation with Arbitrary Strides*, 1994).
    ///
    /// ```
    /// use vzorek::rng::Pcg32;
    /// let mut a = Pcg32::new(1, 2);
    /// let mut b = a;
    /// for _ in 0..1000 { a.next_u32(); }
    /// b.advance(1000);
    /// assert_eq!(a, b);
    /// ```
    pub fn advance(&mut self, delta: u64) {
        let (mut acc_mult, mut acc_plus) = (1u64, 0u64);
        let (mut cur_mult, mut cur_plus) = (MULTIPLIER, self.inc);
        let mut delta = delta;
        while delta > 0 {
            if delta & 1 != 0 {
                acc_mult = acc_mult.wrapping_mul(cur_mult);
                acc_plus = acc_plus.wrapping_mul(cur_mult).wrapping_add(cur_plus);
            }
            cur_plus = cur_mult.wrapping_add(1).wrapping_mul(cur_plus);
            cur_mult = cur_mult.wrapping_mul(cur_mult);
            delta >>= 1;
        }
        self.state = acc_mult.wrapping_mul(self.state).wrapping_add(acc_plus);
    }
}

impl RandomBits for Pcg32 {
    #[inline]
    fn next_bits(&mut self) -> u32 {
        self.next_u32()
    }
}

#[cfg(feature = "rand_core")]
mod rand_core_impl {
    use super::{Pcg32, RandomBits};
    use core::convert::Infallible;

    impl rand_core::TryRng for Pcg32 {
        type Error = Infallible;

        #[inline]
        fn try_next_u32(&mut self) -> Result<u32, Infallible> {
            Ok(Pcg32::next_u32(self))
        }

        #[inline]
        fn try_next_u64(&mut self) -> Result<u64, Infallible> {
            Ok(Pcg32::next_u64(self))
        }

        fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
            for chunk in dst.chunks_mut(4) {
                let bytes = Pcg32::next_u32(self).to_le_bytes();
                chunk.copy_from_slice(&bytes[..chunk.len()]);
            }
            Ok(())
        }
    }

    impl rand_core::SeedableRng for Pcg32 {
        /// 16 little-endian bytes: the seed, then the stream.
        type Seed = [u8; 16];

        fn from_seed(seed: [u8; 16]) -> Pcg32 {
            let mut s = [0u8; 8];
            let mut t = [0u8; 8];
            s.copy_from_slice(&seed[..8]);
            t.copy_from_slice(&seed[8..]);
            Pcg32::new(u64::from_le_bytes(s), u64::from_le_bytes(t))
        }
    }

    /// Wraps any `rand_core::Rng` so the crate's routines can draw from it.
    ///
    /// (A blanket `impl RandomBits for R: Rng` would overlap with the one for [`Pcg32`], which
    /// is itself an `Rng` under this feature, so foreign generators go through this adapter.)
    ///
    /// ```
    /// use vzorek::rng::{FromRng, Pcg32, RandomBits};
    /// let mut bits = FromRng(Pcg32::from_seed(1));
    /// let _ = bits.next_bits();
    /// ```
    #[derive(Debug, Clone)]
    pub struct FromRng<R>(pub R);

    impl<R: rand_core::Rng> RandomBits for FromRng<R> {
        #[inline]
        fn next_bits(&mut self) -> u32 {
            self.0.next_u32()
        }
    }
}

#[cfg(feature = "rand_core")]
pub use rand_core_impl::FromRng;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_reference_pcg32_outputs() {
        // pcg32-demo from the PCG C reference: pcg32_srandom_r(&rng, 42u, 54u).
        let mut rng = Pcg32::new(42, 54);
        let expected = [
            0xa15c_02b7,
            0x7b47_f409,
            0xba1d_3330,
            0x83d2_f293,
            0xbfa4_784b,
            0xcbed_606e,
        ];
        for e in expected {
            assert_eq!(rng.next_u32(), e);
        }
    }

    #[test]
    fn advance_matches_stepping_and_can_go_backwards() {
        let start = Pcg32::new(123, 456);
        let mut stepped = start;
        for _ in 0..12_345 {
            stepped.next_u32();
        }
        let mut jumped = start;
        jumped.advance(12_345);
        assert_eq!(stepped, jumped);
        jumped.advance(12_345u64.wrapping_neg());
        assert_eq!(jumped, start);
    }

    #[test]
    fn next_below_stays_below_and_covers_the_range() {
        let mut rng = Pcg32::from_seed(9);
        let mut seen = [0u32; 7];
        for _ in 0..7000 {
            let k = rng.next_below(7);
            seen[k as usize] += 1;
        }
        assert!(seen.iter().all(|&c| c > 800 && c < 1200), "{seen:?}");
        assert_eq!(rng.next_below(0), 0);
        assert_eq!(rng.next_below(1), 0);
        for _ in 0..1000 {
            assert!(rng.next_below(u32::MAX) < u32::MAX);
        }
    }

    #[test]
    fn next_f64_is_below_one() {
        let mut rng = Pcg32::from_seed(5);
        for _ in 0..10_000 {
            let x = rng.next_f64();
            assert!((0.0..1.0).contains(&x));
        }
    }
}

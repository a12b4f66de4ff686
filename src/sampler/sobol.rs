//! The padded, Owen-scrambled Sobol sampler.

use super::{SampleKey, SamplePattern, check_samples_per_pixel, hash_key, mix64, salt};
use crate::Error;
use crate::qmc::owen_scramble_base2;
use glam::UVec2;

/// The `index`-th point of the first two Sobol dimensions, unscrambled, as 0.32 fractions:
/// `x = Φ₂(index)` (the bit reversal) and `y = ⊕_{bit k of index set} v_k`, with the
/// direction numbers of the primitive polynomial `x + 1` (Joe and Kuo's table: s = 1, a = 0,
/// m₁ = 1, so `m_k = m_{k−1} ⊕ 2 m_{k−1}`, the rows of Pascal's triangle mod 2, and
/// `v_k = m_k · 2^{-k}`).
///
/// By Lucas' theorem `C(j, i)` is odd exactly when the bits of `i` are a subset of those of
/// `j`, so digit `i + 1` of `y` is the XOR of the index bits `j ⊇ i`: a superset-XOR
/// transform over the five bits of a bit position, done in five shift-and-mask steps, then
/// reversed into a fraction. Every aligned block of `2^m` consecutive points is a
/// (0, m, 2)-net in base 2.
///
/// ```
/// use vzorek::sampler::sobol_2d;
/// assert_eq!(sobol_2d(1), glam::UVec2::new(0x8000_0000, 0x8000_0000)); // (½, ½)
/// assert_eq!(sobol_2d(2), glam::UVec2::new(0x4000_0000, 0xC000_0000)); // (¼, ¾)
/// assert_eq!(sobol_2d(3), glam::UVec2::new(0xC000_0000, 0x4000_0000)); // (¾, ¼)
/// ```
#[inline]
pub fn sobol_2d(index: u32) -> UVec2 {
    // Masks of the bit positions p whose bit k (of p itself) is 0.
    const POSITIONS_WITHOUT_BIT: [u32; 5] = [
        0x5555_5555,
        0x3333_3333,
        0x0f0f_0f0f,
        0x00ff_00ff,
        0x0000_ffff,
    ];
    let mut digits = index;
    for (k, mask) in POSITIONS_WITHOUT_BIT.iter().enumerate() {
        digits ^= (digits >> (1 << k)) & mask;
    }
    UVec2::new(index.reverse_bits(), digits.reverse_bits())
}

/// Padded Sobol samples with Owen scrambling (Burley, *Practical Hash-based Owen
/// Scrambling*, JCGT 9(4), 2020; padding as in PBRT-v4's `PaddedSobolSampler`).
///
/// Each request (a 1D value at dimension `d`, or a 2D value at `d, d + 1`) has its own
/// (pixel, d)-keyed randomisation of the first two Sobol dimensions:
/// 1. the sample index is shuffled by an Owen scramble of its bits,
///    `i' = owen_scramble_base2(index, s₀)`: since each bit is flipped by a function of the
///    bits above it only, the first `2^m` indices of a pixel map onto one aligned block of
///    `2^m` Sobol points (a (0, m, 2)-net), in a shuffled order;
/// 2. the point [`sobol_2d`]`(i')` is Owen-scrambled in each coordinate (seeds `s₁`, `s₂`).
///
/// So every power-of-two prefix of a pixel's samples is a fully Owen-scrambled (0, m, 2)-net
/// in each dimension pair, which gives RMSE falling as `N^-1.5` on smooth 2D integrands
/// (see the convergence report); unlike [`crate::sampler::Hammersley`] it is progressive:
/// the sample count need not be known in advance. Different requests are decorrelated by
/// their independent shuffles. The sequence has 2³² points per pixel (every `u32` index is
/// valid); `samples_per_pixel` is only reported, though powers of two are what make the
/// prefixes nets.
///
/// ```
/// use vzorek::sampler::{Sampler, Sobol};
/// let mut s = Sobol::new(16, 4).unwrap();
/// let mut quadrants = [0; 4];
/// for i in 0..16 {
///     s.start_pixel_sample(glam::UVec2::new(2, 3), i);
///     let u = s.next_2d();
///     quadrants[(u.y * 2.0) as usize * 2 + (u.x * 2.0) as usize] += 1;
/// }
/// assert_eq!(quadrants, [4; 4]);
/// ```
#[derive(Debug, Clone)]
pub struct Sobol {
    samples_per_pixel: u32,
    seed: u64,
    key: SampleKey,
}

impl Sobol {
    /// A padded Owen-scrambled Sobol sampler: each 2D pair is the first two Sobol dimensions
    /// ([`sobol_2d`](super::sobol_2d)), Owen-scrambled, with the index shuffled per pixel and
    /// pair.
    ///
    /// # Errors
    /// [`Error::Invalid`] if `samples_per_pixel` is 0.
    ///
    /// ```
    /// use vzorek::sampler::{Sampler, Sobol};
    /// assert!(Sobol::new(0, 1).is_err());
    /// let mut s = Sobol::new(4, 1).unwrap();
    /// let mut quadrants: Vec<u32> = (0..4)
    ///     .map(|i| {
    ///         s.start_pixel_sample(glam::UVec2::ZERO, i);
    ///         let p = s.next_2d();
    ///         (p.x * 2.0) as u32 + 2 * (p.y * 2.0) as u32
    ///     })
    ///     .collect();
    /// quadrants.sort();
    /// assert_eq!(quadrants, [0, 1, 2, 3]); // a (0, 2, 2)-net: one point per quadrant
    /// ```
    pub fn new(samples_per_pixel: u32, seed: u64) -> Result<Sobol, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(Sobol {
            samples_per_pixel,
            seed,
            key: SampleKey::default(),
        })
    }

    /// The scrambled point of `key`: shuffled index, then Owen-scrambled coordinates.
    #[inline]
    fn point(&self, key: SampleKey) -> UVec2 {
        let h = hash_key(self.seed, salt::SOBOL, key.pixel, key.dimension, 0);
        let h2 = mix64(h);
        let shuffled = owen_scramble_base2(key.index, h as u32);
        let p = sobol_2d(shuffled);
        UVec2::new(
            owen_scramble_base2(p.x, (h >> 32) as u32),
            owen_scramble_base2(p.y, h2 as u32),
        )
    }
}

impl SamplePattern for Sobol {
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    fn sample_1d_bits(&self, key: SampleKey) -> u32 {
        self.point(key).x
    }

    fn sample_2d_bits(&self, key: SampleKey) -> UVec2 {
        self.point(key)
    }
}

super::sampler_over_pattern!(Sobol);

#[cfg(test)]
mod tests {
    use super::sobol_2d;

    /// The second dimension from its direction numbers, the textbook way.
    fn sobol_y_from_direction_numbers(index: u32) -> u32 {
        let (mut y, mut m) = (0u32, 1u64);
        for k in 0..32 {
            if index >> k & 1 == 1 {
                y ^= (m << (31 - k)) as u32;
            }
            m ^= m << 1;
        }
        y
    }

    #[test]
    fn superset_transform_matches_the_direction_numbers() {
        for index in (0..1u32 << 16).chain([u32::MAX, 0x8000_0000, 0xdead_beef, 0x1234_5678]) {
            assert_eq!(
                sobol_2d(index).y,
                sobol_y_from_direction_numbers(index),
                "{index}"
            );
        }
    }
}

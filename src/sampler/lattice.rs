//! The randomised rank-1 lattice sampler.

use super::hash::{dimension_hash, fold_seed, pixel_key, salt};
use super::{SamplePattern, Stream, check_samples_per_pixel};
use crate::Error;
use crate::qmc::owen_scramble_reversed;
use glam::{UVec2, UVec4};

/// The generating vector `(1, 364981, 245389, 97823)`: the first four components of the
/// embedded base-2 lattice sequence of F. J. Hickernell, P. Kritzer, F. Y. Kuo and
/// D. Nuyens, *Weighted compound integration rules with higher order convergence for all N*
/// (Numer. Algorithms 59, 2012), as D. Nuyens tabulates it (`exew_base2_m20_a3_HKKN`, good
/// for every `2^m ≤ 2²⁰` points) and OpenQMC's `rank1.h` uses it.
pub const LATTICE_GENERATOR: [u32; 4] = [1, 364_981, 245_389, 97_823];

/// Randomised rank-1 lattice samples: [`Stream`] over [`LatticePattern`].
///
/// ```
/// use vzorek::sampler::{Lattice, Sampler};
/// let mut s = Lattice::new(16, 3).unwrap();
/// let mut columns = [0; 16];
/// for i in 0..16 {
///     s.start_pixel_sample(glam::UVec2::new(1, 2), i);
///     columns[(s.next_2d().y * 16.0) as usize] += 1;
/// }
/// assert_eq!(columns, [1; 16]); // a shifted lattice of 16 points: one per row
/// assert!(Lattice::new(0, 1).is_err());
/// ```
pub type Lattice = Stream<LatticePattern>;

/// A rank-1 lattice in radical-inverse order, shuffled and Cranley–Patterson shifted per
/// pixel and request, in 0.32 fixed point (the extensible lattice of F. J. Hickernell,
/// H. S. Hong, P. L'Ecuyer and C. Lemieux, *Extensible lattice sequences for quasi-Monte
/// Carlo quadrature*, SIAM J. Sci. Comput. 22, 2000; randomised as OpenQMC's `rank1.h`).
///
/// Coordinate `j` of a request at dimension `d` of sample `index` in `pixel`, exactly, in
/// wrapping `u32` arithmetic (so a fraction of 2³², never 1.0):
///
/// 1. at construction `s = mix32(mix32(seed_hi ⊕ 0x2f7d5c19) ⊕ seed_lo)`, per pixel sample
///    `k = mix32(s ⊕ pixel.x ⊕ rotl(pixel.y, 16))` and `ρ = rev(index)`;
/// 2. per request `h = mix32(k + d·0x9e3779b9)`, the shuffled radical inverse
///    `r = LK(ρ, h)` (a nested Owen scramble of the index bits:
///    [`crate::qmc::owen_scramble_reversed`]);
/// 3. `x_j = r·g_j + Δ_j (mod 2³²)` with `g` = [`LATTICE_GENERATOR`] and the shift
///    `Δ_j = mix32(h ⊕ 0x7c3a91e5 + j·0x9e3779b9)`.
///
/// For `index < 2^m`, `ρ` has only its top `m` bits set, so `r` is a permutation of the
/// multiples of `2^{32−m}` plus a constant: the pixel's first `2^m` samples are the rank-1
/// lattice `{k·g / 2^m}` of `2^m` points, shifted — every power-of-two prefix is a lattice
/// (the optimised one up to 2²⁰ points). Non-powers of two take a prefix. Past
/// `samples_per_pixel` the sequence continues (2³² points, then wraps); `samples_per_pixel`
/// is only reported. A lattice integrates smooth periodic functions fast; on non-periodic
/// integrands the shifted lattice converges like `N^-1` and, per pixel, without the
/// 1D stratification of Sobol's prefixes in every coordinate (only `g_0 = 1` is a full
/// van der Corput stratification).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LatticePattern {
    samples_per_pixel: u32,
    seed: u32,
}

/// The salt of the shifts, apart from the index shuffle's hash.
const SHIFT_SALT: u32 = 0x7c3a_91e5;

impl LatticePattern {
    /// `(r, h ⊕ SHIFT_SALT)` of the request at `dimension`.
    #[inline(always)]
    fn request(key: &UVec2, dimension: u32) -> (u32, u32) {
        let h = dimension_hash(key.x, dimension);
        (owen_scramble_reversed(key.y, h), h ^ SHIFT_SALT)
    }

    /// Coordinate `j` (0–3) of the request.
    #[inline(always)]
    fn coordinate(r: u32, shift_key: u32, j: usize) -> u32 {
        r.wrapping_mul(LATTICE_GENERATOR[j])
            .wrapping_add(dimension_hash(shift_key, j as u32))
    }
}

impl SamplePattern for LatticePattern {
    /// `(k, ρ)`: the pixel key and the reversed index.
    type Key = UVec2;

    fn new(samples_per_pixel: u32, seed: u64) -> Result<LatticePattern, Error> {
        check_samples_per_pixel(samples_per_pixel)?;
        Ok(LatticePattern {
            samples_per_pixel,
            seed: fold_seed(seed, salt::LATTICE),
        })
    }

    #[inline]
    fn samples_per_pixel(&self) -> u32 {
        self.samples_per_pixel
    }

    #[inline]
    fn key(&self, pixel: UVec2, index: u32) -> UVec2 {
        UVec2::new(pixel_key(self.seed, pixel), index.reverse_bits())
    }

    #[inline]
    fn bits_1d(&self, key: &UVec2, dimension: u32) -> u32 {
        let (r, s) = Self::request(key, dimension);
        Self::coordinate(r, s, 0)
    }

    #[inline]
    fn bits_2d(&self, key: &UVec2, dimension: u32) -> UVec2 {
        let (r, s) = Self::request(key, dimension);
        UVec2::new(Self::coordinate(r, s, 0), Self::coordinate(r, s, 1))
    }

    #[inline]
    fn bits_4d(&self, key: &UVec2, dimension: u32) -> UVec4 {
        let (r, s) = Self::request(key, dimension);
        UVec4::new(
            Self::coordinate(r, s, 0),
            Self::coordinate(r, s, 1),
            Self::coordinate(r, s, 2),
            Self::coordinate(r, s, 3),
        )
    }
}

//! `rand::distr::Distribution` for the crate's distributions and warps (feature `rand`), for
//! code written against the rand ecosystem: `rng.sample(&lights)`, `lights.sample_iter(rng)`.
//!
//! Each draw takes full 32-bit words from the generator (`Rng::next_u32`) and goes through
//! the `sample_bits` entry point, so every positive bin stays reachable (an `f32` in [0, 1)
//! has 24 bits only). What each one yields:
//!
//! | type | yields | through |
//! |---|---|---|
//! | [`Discrete1D`] | the bin, `usize` (as `rand_distr::WeightedIndex`) | `sample_index_bits` |
//! | [`Discrete2D`] | the cell `(column, row)`, `UVec2` | `sample_index_bits` |
//! | [`PiecewiseConstant1D`], [`PiecewiseLinear1D`] | `x ∈ [0, 1)`, `f32` | `sample_bits(..).0` |
//! | [`PiecewiseConstant2D`], [`PiecewiseLinear2D`] | `p ∈ [0, 1)²`, `Vec2` | `sample_bits(..).0` |
//! | [`EnvMap`] | a world direction, `Vec3` | `sample_bits(..).direction` |
//! | [`UniformDisk`], [`UniformHemisphere`], [`CosineHemisphere`], [`UniformSphere`], [`PhongLobe`] | a point or local direction (z = normal or lobe axis) | the warp's `sample_` function |
//!
//! The densities are the types' `pdf` (or the warp's `pdf_` function): a value drawn here is
//! the value their `sample` would return for the same bits. The inherent `sample(u)` methods
//! of the distributions take the place of `Distribution::sample` in method-call syntax, so
//! call this one as `rng.sample(&d)` or `Distribution::sample(&d, rng)`.
//!
//! ```
//! use rand::{RngExt, SeedableRng};
//! use vzorek::distribution::Discrete1D;
//! use vzorek::distr::CosineHemisphere;
//! use vzorek::rng::Pcg32;
//! let mut buffer = [0u32; vzorek::distribution::storage_words(3)];
//! let lights = Discrete1D::new_in(&[1.0, 0.0, 3.0], &mut buffer[..]).unwrap();
//! let mut rng = Pcg32::seed_from_u64(7);
//! let light: usize = rng.sample(&lights);
//! assert_ne!(light, 1); // the light of zero power is never drawn
//! let w = rng.sample(CosineHemisphere);
//! assert!(w.z >= 0.0 && (w.length() - 1.0).abs() < 1e-5);
//! ```

use glam::{UVec2, Vec2, Vec3};
use rand::Rng;
use rand::distr::Distribution;

use crate::distribution::{
    CdfStorage, Discrete1D, Discrete2D, EnvMap, PiecewiseConstant1D, PiecewiseConstant2D,
    PiecewiseLinear1D, PiecewiseLinear2D,
};
use crate::fixed::to_f32;
use crate::warp;

/// Two 0.32 fractions from `rng`.
#[inline]
fn bits_2d<R: Rng + ?Sized>(rng: &mut R) -> UVec2 {
    let x = rng.next_u32();
    UVec2::new(x, rng.next_u32())
}

/// Two uniform `f32` in [0, 1) from `rng` (24 bits each, never 1).
#[inline]
fn unit_2d<R: Rng + ?Sized>(rng: &mut R) -> Vec2 {
    let u = bits_2d(rng);
    Vec2::new(to_f32(u.x), to_f32(u.y))
}

impl<S: CdfStorage + ?Sized> Distribution<usize> for Discrete1D<S> {
    /// The bin [`Discrete1D::sample_index_bits`] picks for one `u32` of `rng`.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        self.sample_index_bits(rng.next_u32())
    }
}

impl<S: CdfStorage + ?Sized> Distribution<UVec2> for Discrete2D<S> {
    /// The cell `(column, row)` [`Discrete2D::sample_index_bits`] picks for two `u32`.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> UVec2 {
        self.sample_index_bits(bits_2d(rng))
    }
}

impl<S: CdfStorage + ?Sized> Distribution<f32> for PiecewiseConstant1D<S> {
    /// `x` of [`PiecewiseConstant1D::sample_bits`] for one `u32`.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> f32 {
        self.sample_bits(rng.next_u32()).0
    }
}

impl<S: CdfStorage + ?Sized> Distribution<Vec2> for PiecewiseConstant2D<S> {
    /// The point of [`PiecewiseConstant2D::sample_bits`] for two `u32`.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec2 {
        self.sample_bits(bits_2d(rng)).0
    }
}

impl<S: CdfStorage + ?Sized> Distribution<f32> for PiecewiseLinear1D<S> {
    /// `x` of [`PiecewiseLinear1D::sample_bits`] for one `u32`.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> f32 {
        self.sample_bits(rng.next_u32()).0
    }
}

impl<S: CdfStorage + ?Sized> Distribution<Vec2> for PiecewiseLinear2D<S> {
    /// The point of [`PiecewiseLinear2D::sample_bits`] for two `u32`.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec2 {
        self.sample_bits(bits_2d(rng)).0
    }
}

impl<S: CdfStorage + ?Sized> Distribution<Vec3> for EnvMap<S> {
    /// The world direction of [`EnvMap::sample_bits`] for two `u32`.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec3 {
        self.sample_bits(bits_2d(rng)).direction
    }
}

/// The uniform unit disk, [`warp::sample_uniform_disk_concentric`] (density 1/π,
/// [`warp::pdf_uniform_disk`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UniformDisk;

impl Distribution<Vec2> for UniformDisk {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec2 {
        warp::sample_uniform_disk_concentric(unit_2d(rng))
    }
}

/// Uniform directions on the `z ≥ 0` hemisphere, [`warp::sample_uniform_hemisphere`]
/// (density 1/2π per steradian, [`warp::pdf_uniform_hemisphere`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UniformHemisphere;

impl Distribution<Vec3> for UniformHemisphere {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec3 {
        warp::sample_uniform_hemisphere(unit_2d(rng))
    }
}

/// Cosine-weighted directions on the `z ≥ 0` hemisphere, [`warp::sample_cosine_hemisphere`]
/// (density `cos θ / π` per steradian, [`warp::pdf_cosine_hemisphere`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CosineHemisphere;

impl Distribution<Vec3> for CosineHemisphere {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec3 {
        warp::sample_cosine_hemisphere(unit_2d(rng))
    }
}

/// Uniform directions on the unit sphere, [`warp::sample_uniform_sphere`] (density 1/4π per
/// steradian, [`warp::pdf_uniform_sphere`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UniformSphere;

impl Distribution<Vec3> for UniformSphere {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec3 {
        warp::sample_uniform_sphere(unit_2d(rng))
    }
}

/// Directions about +z with density `(n + 1)/2π · cos^n θ`, [`warp::sample_phong_lobe`]
/// ([`warp::pdf_phong_lobe`]); `exponent` is `n`, taken as that function takes it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhongLobe {
    /// The exponent `n`.
    pub exponent: f32,
}

impl Distribution<Vec3> for PhongLobe {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec3 {
        warp::sample_phong_lobe(unit_2d(rng), self.exponent)
    }
}

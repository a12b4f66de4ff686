//! The environment light: a latitude–longitude radiance map, sampled for next-event estimation
//! with `vzorek::distribution::EnvMap` (texel luminance × the row's solid angle, density per
//! steradian), and looked up texel by texel (piecewise constant, the same function the
//! distribution is built from) when a path escapes.

use crate::image_io::RgbImage;
use glam::{UVec2, Vec2, Vec3};
use vzorek::distribution::EnvMap;

/// World direction → the map's frame: vzorek's `EnvMap` has +z up, the scenes have +y up,
/// so the map's (x, y, z) is the world's (x, −z, y) (a rotation about x by +90°).
#[inline]
pub fn world_to_map(d: Vec3) -> Vec3 {
    Vec3::new(d.x, -d.z, d.y)
}

/// The map's frame → world direction (inverse of [`world_to_map`]).
#[inline]
pub fn map_to_world(d: Vec3) -> Vec3 {
    Vec3::new(d.x, d.z, -d.y)
}

/// The world direction through map position `p` in texels ((0, 0) = the top-left corner) of
/// a `width × height` map, by the conventions of `vzorek::distribution::EnvMap`:
/// φ = 2π·x/W from the map's +x toward its +y, θ = π·y/H from its +z (the world's +y, up).
/// (`EnvMap` maps directions to texels, [`EnvMap::pixel`]; it has no public texel →
/// direction function, so this is the documented convention written out.)
pub fn texel_direction(p: Vec2, width: u32, height: u32) -> Vec3 {
    let phi = 2.0 * std::f32::consts::PI * p.x / width as f32;
    let theta = std::f32::consts::PI * p.y / height as f32;
    let (sin_theta, cos_theta) = theta.sin_cos();
    map_to_world(Vec3::new(
        sin_theta * phi.cos(),
        sin_theta * phi.sin(),
        cos_theta,
    ))
}

/// A constant environment as a small map (every texel equal), so it goes through `EnvMap` too.
pub fn constant_image(radiance: Vec3) -> RgbImage {
    let (width, height) = (8, 4);
    RgbImage {
        width,
        height,
        pixels: vec![radiance; (width * height) as usize],
    }
}

/// The environment light.
pub struct EnvLight {
    image: RgbImage,
    distribution: EnvMap<Vec<u32>>,
}

/// A direction toward the environment.
#[derive(Debug, Clone, Copy)]
pub struct EnvSample {
    /// Unit direction toward the sky.
    pub direction: Vec3,
    /// Density per steradian.
    pub pdf: f32,
    /// The radiance arriving from there.
    pub radiance: Vec3,
}

impl EnvLight {
    /// Builds the light from a lat-long map.
    pub fn new(image: RgbImage) -> Result<EnvLight, String> {
        let rgb: Vec<[f32; 3]> = image.pixels.iter().map(|p| p.to_array()).collect();
        let distribution = EnvMap::from_rgb(image.width as usize, image.height as usize, &rgb)
            .map_err(|e| e.to_string())?;
        Ok(EnvLight {
            image,
            distribution,
        })
    }

    /// The map.
    pub fn image(&self) -> &RgbImage {
        &self.image
    }

    /// Radiance arriving from the unit direction `d` (nearest texel).
    #[inline]
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        match self.distribution.pixel(world_to_map(d)) {
            Some(p) => self.texel(p),
            None => Vec3::ZERO,
        }
    }

    /// Samples a direction ∝ luminance × solid angle.
    #[inline]
    pub fn sample(&self, u: Vec2) -> Option<EnvSample> {
        let s = self.distribution.sample(u);
        (s.pdf > 0.0).then(|| EnvSample {
            direction: map_to_world(s.direction),
            pdf: s.pdf,
            radiance: self.texel(s.pixel),
        })
    }

    /// The density of [`EnvLight::sample`] toward `d`, per steradian.
    #[inline]
    pub fn pdf(&self, d: Vec3) -> f32 {
        self.distribution.pdf(world_to_map(d))
    }

    #[inline]
    fn texel(&self, p: UVec2) -> Vec3 {
        self.image.pixels[(p.y * self.image.width + p.x) as usize]
    }
}

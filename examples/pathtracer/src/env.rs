//! The environment light: a latitude–longitude radiance map, sampled for next-event estimation
//! with `vzorek::distribution::EnvMap` (texel luminance × the row's solid angle, density per
//! steradian), and looked up texel by texel (piecewise constant, the same function the
//! distribution is built from) when a path escapes. The map is oriented in the world by the
//! library ([`MITSUBA_TO_WORLD`]), so no direction is converted here.

use crate::image_io::RgbImage;
use glam::{Vec2, Vec3};
use vzorek::distribution::{EnvMap, MITSUBA_TO_WORLD, latlong_texel_direction};

/// The world direction through map position `p` in texels ((0, 0) = the top-left corner) of
/// a `width × height` map, for code that works on the image before its `EnvMap` exists (the
/// sky's generator): the library's [`latlong_texel_direction`] moved by the map's orientation,
/// [`MITSUBA_TO_WORLD`], which is what [`EnvMap::texel_direction`] of the light returns. The
/// scenes' `latlong` environment shows a map as Mitsuba 3's `envmap` emitter does (y up;
/// u = 0 looks along −z and u grows toward +x, so u = ¼ is +x, ½ is +z, ¾ is −x; v = 0 is +y).
pub fn texel_direction(p: Vec2, width: u32, height: u32) -> Vec3 {
    MITSUBA_TO_WORLD.to_world(latlong_texel_direction(p, width as usize, height as usize))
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
    /// Builds the light from a lat-long map, oriented as Mitsuba's `envmap`
    /// ([`MITSUBA_TO_WORLD`]): every direction the distribution takes or returns is a world
    /// direction.
    pub fn new(image: RgbImage) -> Result<EnvLight, String> {
        let rgb: Vec<[f32; 3]> = image.pixels.iter().map(|p| p.to_array()).collect();
        let distribution = EnvMap::from_rgb(image.width as usize, image.height as usize, &rgb)
            .and_then(|map| map.with_orientation(MITSUBA_TO_WORLD))
            .map_err(|e| e.to_string())?;
        Ok(EnvLight {
            image,
            distribution,
        })
    }

    /// Whether every texel holds the same radiance (a constant environment). Next-event
    /// estimation skips such an environment: see the integrator's documentation.
    pub fn is_constant(&self) -> bool {
        let first = self.image.pixels.first().copied().unwrap_or(Vec3::ZERO);
        self.image.pixels.iter().all(|p| *p == first)
    }

    /// The map.
    pub fn image(&self) -> &RgbImage {
        &self.image
    }

    /// Radiance arriving from the unit direction `d` (nearest texel).
    #[inline]
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        match self.distribution.pixel(d) {
            Some(p) => self.image.pixels[self.distribution.texel_index(p)],
            None => Vec3::ZERO,
        }
    }

    /// Samples a direction ∝ luminance × solid angle.
    #[inline]
    pub fn sample(&self, u: Vec2) -> Option<EnvSample> {
        let s = self.distribution.sample(u);
        (s.pdf > 0.0).then(|| EnvSample {
            direction: s.direction,
            pdf: s.pdf,
            radiance: self.image.pixels[self.distribution.texel_index(s.pixel)],
        })
    }

    /// The density of [`EnvLight::sample`] toward `d`, per steradian.
    #[inline]
    pub fn pdf(&self, d: Vec3) -> f32 {
        self.distribution.pdf(d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mitsuba 3's `envmap` convention (scene.rs): u = 0 looks along −z, u = ¼ along +x,
    /// u = ½ along +z, u = ¾ along −x, v = 0 up (+y). (The per-pixel comparison with Mitsuba
    /// itself is `.ci/mitsuba.sh`'s `envmap-orientation` check.)
    #[test]
    fn latlong_directions_follow_mitsubas_envmap() {
        let (w, h) = (8, 4);
        let at = |u: f32, v: f32| texel_direction(Vec2::new(u * w as f32, v * h as f32), w, h);
        for (u, expected) in [
            (0.0, -Vec3::Z),
            (0.25, Vec3::X),
            (0.5, Vec3::Z),
            (0.75, -Vec3::X),
        ] {
            assert!(
                (at(u, 0.5) - expected).length() < 1e-6,
                "u = {u}: {}",
                at(u, 0.5)
            );
        }
        assert!((at(0.3, 0.0) - Vec3::Y).length() < 1e-6);
        assert!((at(0.3, 1.0) + Vec3::Y).length() < 1e-6);
        // The lookup agrees: the direction of texel (5, 1)'s centre reads texel (5, 1).
        let image = RgbImage {
            width: w,
            height: h,
            pixels: (0..w * h).map(|i| Vec3::splat(i as f32 + 1.0)).collect(),
        };
        let light = EnvLight::new(image).unwrap();
        let d = texel_direction(Vec2::new(5.5, 1.5), w, h);
        assert_eq!(light.radiance(d), Vec3::splat((w + 5 + 1) as f32));
        // The free function is the oriented map's own texel direction.
        for p in [
            Vec2::new(0.25, 3.5),
            Vec2::new(5.5, 1.5),
            Vec2::new(7.9, 0.1),
        ] {
            let (free, map) = (
                texel_direction(p, w, h),
                light.distribution.texel_direction(p),
            );
            assert!((free - map).length() < 1e-6, "{p}: {free} vs {map}");
        }
    }
}

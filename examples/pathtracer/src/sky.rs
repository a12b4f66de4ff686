//! The procedural HDR sky the project generates itself (so no image is downloaded): a
//! latitude–longitude map with a vertical gradient from `horizon` to `zenith`, a flat `ground`
//! below the horizon, and a small disk of `sun_radiance` of angular radius
//! `sun_angular_radius_degrees` around `sun_direction`. Texels on the sun's rim are
//! supersampled (8 × 8), so its solid angle is close to the analytic 2π(1 − cos r) and the
//! rendered sun does not flicker with the resolution. The texel ↔ direction convention is
//! [`crate::env::texel_direction`]'s.

use crate::image_io::RgbImage;
use crate::validate::{Rgb, finite, non_negative_rgb};
use glam::{Vec2, Vec3};
use serde::Deserialize;

/// The sky's parameters, as written in a scene's `environment` block.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkyParams {
    /// Map width in texels (height defaults to width / 2).
    #[serde(default = "default_width")]
    pub width: u32,
    /// Map height in texels.
    #[serde(default = "default_height")]
    pub height: u32,
    /// Toward the sun (need not be normalised).
    #[serde(default = "default_sun_direction")]
    pub sun_direction: [f32; 3],
    /// The sun disk's angular radius.
    #[serde(default = "default_sun_radius")]
    pub sun_angular_radius_degrees: f32,
    /// Radiance inside the sun disk.
    #[serde(default = "default_sun_radiance")]
    pub sun_radiance: Rgb,
    /// Sky radiance straight up.
    #[serde(default = "default_zenith")]
    pub zenith: Rgb,
    /// Sky radiance at the horizon.
    #[serde(default = "default_horizon")]
    pub horizon: Rgb,
    /// Radiance from below the horizon.
    #[serde(default = "default_ground")]
    pub ground: Rgb,
}

fn default_width() -> u32 {
    512
}
fn default_height() -> u32 {
    256
}
fn default_sun_direction() -> [f32; 3] {
    [0.5, 0.6, 0.4]
}
fn default_sun_radius() -> f32 {
    2.0
}
fn default_sun_radiance() -> Rgb {
    [2000.0, 1800.0, 1500.0]
}
fn default_zenith() -> Rgb {
    [0.25, 0.45, 1.0]
}
fn default_horizon() -> Rgb {
    [0.9, 0.95, 1.0]
}
fn default_ground() -> Rgb {
    [0.25, 0.22, 0.2]
}

impl Default for SkyParams {
    fn default() -> Self {
        SkyParams {
            width: default_width(),
            height: default_height(),
            sun_direction: default_sun_direction(),
            sun_angular_radius_degrees: default_sun_radius(),
            sun_radiance: default_sun_radiance(),
            zenith: default_zenith(),
            horizon: default_horizon(),
            ground: default_ground(),
        }
    }
}

impl SkyParams {
    /// Checks every field; the error names it.
    pub fn validate(&self) -> Result<(), (String, String)> {
        let at = |f: &str| format!("environment.{f}");
        if self.width < 2 || self.height < 1 || self.width > 4096 || self.height > 2048 {
            return Err((
                at("width"),
                format!(
                    "{} × {} is not in 2..=4096 × 1..=2048 (at most 8 M texels, 96 MiB, so the \
                     sky is generated in about a second)",
                    self.width, self.height
                ),
            ));
        }
        for (k, c) in self.sun_direction.iter().enumerate() {
            finite(&at(&format!("sun_direction[{k}]")), *c)?;
        }
        if Vec3::from_array(self.sun_direction).length() == 0.0 {
            return Err((at("sun_direction"), "is the zero vector".into()));
        }
        finite(
            &at("sun_angular_radius_degrees"),
            self.sun_angular_radius_degrees,
        )?;
        if !(self.sun_angular_radius_degrees > 0.0 && self.sun_angular_radius_degrees < 90.0) {
            return Err((
                at("sun_angular_radius_degrees"),
                "must be in (0, 90)".into(),
            ));
        }
        non_negative_rgb(&at("sun_radiance"), &self.sun_radiance)?;
        non_negative_rgb(&at("zenith"), &self.zenith)?;
        non_negative_rgb(&at("horizon"), &self.horizon)?;
        non_negative_rgb(&at("ground"), &self.ground)
    }

    /// The sky's radiance toward the unit direction `d` (without the sun).
    fn sky_radiance(&self, d: Vec3) -> Vec3 {
        let elevation = d.y;
        if elevation < 0.0 {
            return Vec3::from_array(self.ground);
        }
        // Blend on sqrt(elevation), so the horizon's glow is a band, not a line.
        let w = elevation.sqrt();
        Vec3::from_array(self.horizon) * (1.0 - w) + Vec3::from_array(self.zenith) * w
    }

    /// Generates the map.
    pub fn generate(&self) -> RgbImage {
        let (w, h) = (self.width, self.height);
        let sun = Vec3::from_array(self.sun_direction).normalize();
        let cos_sun = self.sun_angular_radius_degrees.to_radians().cos();
        // A texel may touch the sun if its centre is within the sun radius plus a texel diagonal.
        let texel_angle = std::f32::consts::PI / h as f32 * 1.5;
        let cos_near = (self.sun_angular_radius_degrees.to_radians() + texel_angle).cos();
        let sun_radiance = Vec3::from_array(self.sun_radiance);
        let mut pixels = Vec::with_capacity((w * h) as usize);
        for y in 0..h {
            for x in 0..w {
                let centre =
                    crate::env::texel_direction(Vec2::new(x as f32 + 0.5, y as f32 + 0.5), w, h);
                let mut radiance = self.sky_radiance(centre);
                if centre.dot(sun) >= cos_near {
                    const N: u32 = 8;
                    let mut covered = 0u32;
                    for j in 0..N {
                        for i in 0..N {
                            let film = Vec2::new(
                                x as f32 + (i as f32 + 0.5) / N as f32,
                                y as f32 + (j as f32 + 0.5) / N as f32,
                            );
                            covered += (crate::env::texel_direction(film, w, h).dot(sun) >= cos_sun)
                                as u32;
                        }
                    }
                    let fraction = covered as f32 / (N * N) as f32;
                    radiance = radiance * (1.0 - fraction) + sun_radiance * fraction;
                }
                pixels.push(radiance);
            }
        }
        RgbImage {
            width: w,
            height: h,
            pixels,
        }
    }
}

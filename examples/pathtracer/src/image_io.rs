//! Image files: the render as linear float RGB OpenEXR or as an sRGB PNG (clamped to [0, 1],
//! then the sRGB transfer curve, as Mitsuba writes its PNGs), and lat-long environment images
//! (`.exr` or `.hdr`) read as linear RGB.

use glam::Vec3;
use std::path::Path;

/// A linear-RGB image, rows top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct RgbImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` pixels, row-major from the top-left corner.
    pub pixels: Vec<Vec3>,
}

impl RgbImage {
    /// The mean of every pixel, summed in f64 in pixel order (deterministic).
    pub fn mean(&self) -> Vec3 {
        let sum = self.pixels.iter().fold([0f64; 3], |acc, p| {
            [
                acc[0] + p.x as f64,
                acc[1] + p.y as f64,
                acc[2] + p.z as f64,
            ]
        });
        let n = self.pixels.len().max(1) as f64;
        Vec3::new(
            (sum[0] / n) as f32,
            (sum[1] / n) as f32,
            (sum[2] / n) as f32,
        )
    }

    /// Root-mean-square difference from `reference` over every pixel and channel.
    pub fn rmse(&self, reference: &RgbImage) -> f64 {
        assert_eq!(
            self.pixels.len(),
            reference.pixels.len(),
            "images of different sizes"
        );
        let sum: f64 = self
            .pixels
            .iter()
            .zip(&reference.pixels)
            .map(|(a, b)| {
                let d = *a - *b;
                (d.x as f64).powi(2) + (d.y as f64).powi(2) + (d.z as f64).powi(2)
            })
            .sum();
        (sum / (3.0 * self.pixels.len().max(1) as f64)).sqrt()
    }
}

/// The sRGB transfer curve (IEC 61966-2-1) of a linear value, clamped to [0, 1].
pub fn linear_to_srgb(x: f32) -> f32 {
    let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

/// Writes `image` as `.exr` (linear float RGB) or `.png` (sRGB, 8 bits), by the extension.
pub fn write_image(path: &Path, image: &RgbImage) -> Result<(), String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let result = match ext.as_deref() {
        Some("exr") => {
            let data: Vec<f32> = image.pixels.iter().flat_map(|p| p.to_array()).collect();
            image::Rgb32FImage::from_raw(image.width, image.height, data)
                .ok_or_else(|| "pixel buffer has the wrong size".to_string())?
                .save_with_format(path, image::ImageFormat::OpenExr)
        }
        Some("png") => {
            let data: Vec<u8> = image
                .pixels
                .iter()
                .flat_map(|p| p.to_array())
                .map(|c| (linear_to_srgb(c) * 255.0 + 0.5) as u8)
                .collect();
            image::RgbImage::from_raw(image.width, image.height, data)
                .ok_or_else(|| "pixel buffer has the wrong size".to_string())?
                .save_with_format(path, image::ImageFormat::Png)
        }
        _ => {
            return Err(format!(
                "{}: the output must end in .exr or .png",
                path.display()
            ));
        }
    };
    result.map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Writes an 8-bit sRGB PNG from already-encoded bytes (for plots).
pub fn write_png_bytes(path: &Path, width: u32, height: u32, rgb: Vec<u8>) -> Result<(), String> {
    image::RgbImage::from_raw(width, height, rgb)
        .ok_or_else(|| "pixel buffer has the wrong size".to_string())?
        .save_with_format(path, image::ImageFormat::Png)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Reads an `.exr` or `.hdr` image as linear RGB (alpha dropped); every value must be finite
/// and non-negative.
pub fn read_linear_image(path: &Path) -> Result<RgbImage, String> {
    let decoded = image::open(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let rgb = decoded.to_rgb32f();
    let (width, height) = rgb.dimensions();
    let pixels: Vec<Vec3> = rgb.pixels().map(|p| Vec3::from_array(p.0)).collect();
    if let Some(i) = pixels
        .iter()
        .position(|p| !p.is_finite() || p.min_element() < 0.0)
    {
        return Err(format!(
            "{}: pixel ({}, {}) is {:?}; radiance must be finite and non-negative",
            path.display(),
            i as u32 % width,
            i as u32 / width,
            pixels[i]
        ));
    }
    Ok(RgbImage {
        width,
        height,
        pixels,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exr_round_trip_keeps_linear_floats_exactly() {
        let dir = std::env::temp_dir().join(format!("pt-exr-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("round.exr");
        let pixels = (0..12)
            .map(|i| Vec3::new(i as f32 * 0.37, 1e-3 * i as f32, 100.0 + i as f32))
            .collect();
        let image = RgbImage {
            width: 4,
            height: 3,
            pixels,
        };
        write_image(&path, &image).unwrap();
        assert_eq!(read_linear_image(&path).unwrap(), image);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn srgb_curve_maps_the_ends_and_is_continuous() {
        assert_eq!(linear_to_srgb(0.0), 0.0);
        assert!((linear_to_srgb(1.0) - 1.0).abs() < 1e-6);
        assert_eq!(linear_to_srgb(f32::NAN), 0.0);
        let a = linear_to_srgb(0.003_130_8);
        let b = linear_to_srgb(0.003_130_81);
        assert!((a - b).abs() < 1e-5);
    }
}

//! Environment-map exports (feature `envmap`): importance-sample directions by a
//! latitude-longitude luminance map of up to 64 × 32 pixels.

use crate::api::OUT;
use crate::{Global, error_code};
use glam::{Vec2, Vec3};
use vzorek::distribution::{EnvMap, storage_words_2d};

const MAX_WIDTH: usize = 64;
const MAX_HEIGHT: usize = 32;
const MAX_PIXELS: usize = MAX_WIDTH * MAX_HEIGHT;
const WORDS: usize = storage_words_2d(MAX_WIDTH, MAX_HEIGHT);

static PIXELS: Global<[f32; MAX_PIXELS]> = Global::new([0.0; MAX_PIXELS]);
static MAP: Global<Option<EnvMap<heapless::Vec<u32, WORDS>>>> = Global::new(None);

/// Address of the luminance buffer (row-major, row 0 at the +z pole) the build reads.
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_envmap_pixels() -> *mut f32 {
    PIXELS.as_ptr().cast()
}

/// Builds the map from the first `width × height` pixels (at most 64 × 32); 0 on success,
/// else an error code.
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_envmap_build(width: u32, height: u32) -> i32 {
    let (width, height) = (width as usize, height as usize);
    let built = if width > MAX_WIDTH || height > MAX_HEIGHT {
        Err(5)
    } else {
        PIXELS.with(|pixels| {
            EnvMap::new_in(
                width,
                height,
                &pixels[..width * height],
                heapless::Vec::new(),
            )
            .map_err(|e| error_code(&e))
        })
    };
    MAP.with(|slot| match built {
        Ok(map) => {
            *slot = Some(map);
            0
        }
        Err(code) => {
            *slot = None;
            code
        }
    })
}

/// Samples a direction with `(u0, u1)`: `out[0..3]` = direction, `out[3]` = pixel index
/// `row · width + column`; returns the pdf per steradian (0 if nothing is built).
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_envmap_sample(u0: f32, u1: f32) -> f32 {
    MAP.with(|slot| {
        let Some(map) = slot else { return 0.0 };
        let s = map.sample(Vec2::new(u0, u1));
        let pixel = s.pixel.y as usize * map.width() + s.pixel.x as usize;
        OUT.with(|out| *out = [s.direction.x, s.direction.y, s.direction.z, pixel as f32]);
        s.pdf
    })
}

/// The pdf per steradian of sampling direction `(x, y, z)` (0 if nothing is built).
#[unsafe(no_mangle)]
pub extern "C" fn vzorek_envmap_pdf(x: f32, y: f32, z: f32) -> f32 {
    MAP.with(|slot| slot.as_ref().map_or(0.0, |map| map.pdf(Vec3::new(x, y, z))))
}

//! Panel 3: importance sampling an image with [`Discrete2D`] (a flat image) or [`EnvMap`]
//! (the image as a latitude–longitude environment, weights × `sin θ`): where `N` samples land,
//! and the probability of each pixel.

use crate::Global;
use crate::samplers::AnySampler;
use glam::{UVec2, Vec2};
use vzorek::distribution::{Discrete2D, EnvMap, storage_words_2d};

/// The largest image side the page hands over (it downsamples bigger ones).
pub const MAX_SIDE: usize = 128;
const MAX_PIXELS: usize = MAX_SIDE * MAX_SIDE;
const WORDS: usize = storage_words_2d(MAX_SIDE, MAX_SIDE);
/// How many sample positions are kept for drawing (the histogram counts them all).
pub const MAX_SHOWN: usize = 8192;

static PIXELS: Global<[f32; MAX_PIXELS]> = Global::new([0.0; MAX_PIXELS]);
static STORAGE: Global<[u32; WORDS]> = Global::new([0; WORDS]);
static MAP: Global<Option<Map>> = Global::new(None);

/// The distribution of the current image.
enum Map {
    /// Pixels ∝ their weight.
    Flat(Discrete2D<&'static mut [u32]>),
    /// Directions ∝ weight per steradian: pixels ∝ weight × `sin θ` of their row.
    Env(EnvMap<&'static mut [u32]>),
}

impl Map {
    fn cells(&self) -> &Discrete2D<&'static mut [u32]> {
        match self {
            Map::Flat(d) => d,
            Map::Env(e) => e.cells(),
        }
    }
}
static PMF: Global<[f32; MAX_PIXELS]> = Global::new([0.0; MAX_PIXELS]);
static HISTOGRAM: Global<[u32; MAX_PIXELS]> = Global::new([0; MAX_PIXELS]);
static SHOWN: Global<[Vec2; MAX_SHOWN]> = Global::new([Vec2::ZERO; MAX_SHOWN]);

/// Address of the weight buffer (row-major, `MAX_SIDE²` `f32`) that [`vz_image_build`] reads.
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_pixels_ptr() -> *mut f32 {
    PIXELS.as_ptr().cast()
}

/// Address of the per-pixel probabilities that [`vz_image_build`] writes.
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_pmf_ptr() -> *const f32 {
    PMF.as_ptr().cast()
}

/// Address of the per-pixel sample counts of the last [`vz_image_sample`].
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_histogram_ptr() -> *const u32 {
    HISTOGRAM.as_ptr().cast()
}

/// Address of the first [`MAX_SHOWN`] sample positions, in pixels (`x, y` as `f32`).
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_samples_ptr() -> *const f32 {
    SHOWN.as_ptr().cast()
}

/// Builds the distribution of the first `width × height` weights (each side at most 128):
/// `mode` 0 a [`Discrete2D`] ∝ the weights, 1 an [`EnvMap`] (lat-long, row 0 at +z); writes
/// each pixel's probability (`pmf(column, row)` of the cells) to the pmf buffer. 0 on
/// success, else a code: 1 empty, 2 non-finite, 3 negative, 4 all zero, 5 too big, 7 other.
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_build(width: u32, height: u32, mode: u32) -> i32 {
    let (width, height) = (width as usize, height as usize);
    if width > MAX_SIDE || height > MAX_SIDE {
        return 5;
    }
    // Drop the previous distribution, and with it the only borrow of the storage.
    MAP.with(|slot| *slot = None);
    // SAFETY: the distribution just dropped held the only other reference to STORAGE, and
    // the module is single-threaded (see `Global`).
    let storage: &'static mut [u32] = unsafe { &mut *STORAGE.as_ptr() };
    let built = PIXELS.with(|p| {
        let weights = &p[..width * height];
        if mode == 1 {
            EnvMap::new_in(width, height, weights, storage).map(Map::Env)
        } else {
            Discrete2D::new_in(width, height, weights, storage).map(Map::Flat)
        }
    });
    match built {
        Ok(map) => {
            PMF.with(|pmf| {
                for row in 0..height {
                    for col in 0..width {
                        pmf[row * width + col] = map.cells().pmf(col, row);
                    }
                }
            });
            MAP.with(|slot| *slot = Some(map));
            0
        }
        Err(e) => match e {
            vzorek::Error::Empty { .. } => 1,
            vzorek::Error::NonFinite { .. } => 2,
            vzorek::Error::Negative { .. } => 3,
            vzorek::Error::ZeroTotal { .. } => 4,
            vzorek::Error::CapacityExceeded { .. } => 5,
            _ => 7,
        },
    }
}

/// Draws `n` samples (`samples_per_pixel = n`, pixel (0, 0), dimensions 0–1 of sampler
/// `kind`) from the distribution: counts every one per pixel in the histogram and keeps the
/// positions of the first [`MAX_SHOWN`] in pixels (flat: `(column + reused.x, row +
/// reused.y)`; environment: [`EnvMap::texel_position`] of the sampled direction); returns
/// `n`, or −1 if nothing is built or the sampler is unknown.
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_sample(kind: u32, n: u32, seed: u32) -> i32 {
    let Some(mut sampler) = AnySampler::new(kind, n.max(1), u64::from(seed), true) else {
        return -1;
    };
    MAP.with(|slot| {
        let Some(map) = slot.as_ref() else { return -1 };
        let columns = map.cells().columns();
        HISTOGRAM.with(|h| h.fill(0));
        for i in 0..n {
            sampler.start(UVec2::ZERO, i);
            let u = sampler.next_2d();
            let (pixel, position) = match map {
                Map::Flat(d) => {
                    let s = d.sample(u);
                    let pixel = UVec2::new(s.column as u32, s.row as u32);
                    (pixel, pixel.as_vec2() + s.reused)
                }
                Map::Env(e) => {
                    let s = e.sample(u);
                    let at = e.texel_position(s.direction);
                    (s.pixel, at.unwrap_or(s.pixel.as_vec2()))
                }
            };
            HISTOGRAM.with(|h| h[pixel.y as usize * columns + pixel.x as usize] += 1);
            if (i as usize) < MAX_SHOWN {
                SHOWN.with(|p| p[i as usize] = position);
            }
        }
        n as i32
    })
}

//! Panel 3: importance sampling an image with [`Discrete2D`]: where `N` samples land, and the
//! probability of each pixel.

use crate::Global;
use crate::samplers::AnySampler;
use glam::{UVec2, Vec2};
use vzorek::distribution::{Discrete2D, storage_words_2d};

/// The largest image side the page hands over (it downsamples bigger ones).
pub const MAX_SIDE: usize = 128;
const MAX_PIXELS: usize = MAX_SIDE * MAX_SIDE;
const WORDS: usize = storage_words_2d(MAX_SIDE, MAX_SIDE);
/// How many sample positions are kept for drawing (the histogram counts them all).
pub const MAX_SHOWN: usize = 8192;

static PIXELS: Global<[f32; MAX_PIXELS]> = Global::new([0.0; MAX_PIXELS]);
static STORAGE: Global<[u32; WORDS]> = Global::new([0; WORDS]);
static MAP: Global<Option<Discrete2D<&'static mut [u32]>>> = Global::new(None);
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

/// Builds the distribution ∝ the first `width × height` weights (each side at most 128) and
/// writes each pixel's probability `pmf(column, row)` to the pmf buffer; 0 on success, else
/// a code: 1 empty, 2 non-finite, 3 negative, 4 all zero, 5 too big, 7 other.
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_build(width: u32, height: u32) -> i32 {
    let (width, height) = (width as usize, height as usize);
    if width > MAX_SIDE || height > MAX_SIDE {
        return 5;
    }
    // Drop the previous distribution, and with it the only borrow of the storage.
    MAP.with(|slot| *slot = None);
    // SAFETY: the distribution just dropped held the only other reference to STORAGE, and
    // the module is single-threaded (see `Global`).
    let storage: &'static mut [u32] = unsafe { &mut *STORAGE.as_ptr() };
    let built = PIXELS.with(|p| Discrete2D::new_in(width, height, &p[..width * height], storage));
    match built {
        Ok(map) => {
            PMF.with(|pmf| {
                for row in 0..height {
                    for col in 0..width {
                        pmf[row * width + col] = map.pmf(col, row);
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
/// positions `(column + reused.x, row + reused.y)` of the first [`MAX_SHOWN`]; returns `n`,
/// or −1 if nothing is built or the sampler is unknown.
#[unsafe(no_mangle)]
pub extern "C" fn vz_image_sample(kind: u32, n: u32, seed: u32) -> i32 {
    let Some(mut sampler) = AnySampler::new(kind, n.max(1), u64::from(seed), true) else {
        return -1;
    };
    MAP.with(|slot| {
        let Some(map) = slot.as_ref() else { return -1 };
        let columns = map.columns();
        HISTOGRAM.with(|h| h.fill(0));
        for i in 0..n {
            sampler.start(UVec2::ZERO, i);
            let s = map.sample(sampler.next_2d());
            HISTOGRAM.with(|h| h[s.row * columns + s.column] += 1);
            if (i as usize) < MAX_SHOWN {
                SHOWN.with(|p| {
                    p[i as usize] =
                        Vec2::new(s.column as f32 + s.reused.x, s.row as f32 + s.reused.y)
                });
            }
        }
        n as i32
    })
}

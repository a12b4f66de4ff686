//! Panel 1: the first `N` points of a sampler in one pixel, and their discrepancy.

use crate::Global;
use crate::samplers::AnySampler;
use glam::{UVec2, Vec2};

/// The most points the panel draws.
pub const MAX_POINTS: usize = 4096;

/// The points of the last [`vz_points`] call (also the `u` values the warps push).
pub static POINTS: Global<[Vec2; MAX_POINTS]> = Global::new([Vec2::ZERO; MAX_POINTS]);
static COUNT: Global<usize> = Global::new(0);

/// Address of the point buffer: `x0, y0, x1, y1, …` as `f32`.
#[unsafe(no_mangle)]
pub extern "C" fn vz_points_ptr() -> *const f32 {
    POINTS.as_ptr().cast()
}

/// The first `n` 2D values (clamped to `1..=4096`) of sampler `kind` in pixel (0, 0),
/// dimensions 0–1, with `samples_per_pixel = n`, `seed` and scrambling on or off; returns
/// the number of points, or −1 for an unknown sampler.
///
/// The same points as `first_points` (used by the host reference example).
#[unsafe(no_mangle)]
pub extern "C" fn vz_points(kind: u32, n: u32, seed: u32, scramble: u32) -> i32 {
    let n = (n as usize).clamp(1, MAX_POINTS);
    POINTS.with(
        |points| match first_points(kind, seed, scramble != 0, &mut points[..n]) {
            Some(()) => {
                COUNT.with(|c| *c = n);
                n as i32
            }
            None => {
                COUNT.with(|c| *c = 0);
                -1
            }
        },
    )
}

/// Fills `out` with the first `out.len()` points of sampler `kind` in pixel (0, 0), with
/// `samples_per_pixel = out.len()`.
pub fn first_points(kind: u32, seed: u32, scramble: bool, out: &mut [Vec2]) -> Option<()> {
    let mut sampler = AnySampler::new(kind, out.len() as u32, u64::from(seed), scramble)?;
    for (i, p) in out.iter_mut().enumerate() {
        sampler.start(UVec2::ZERO, i as u32);
        *p = sampler.next_2d();
    }
    Some(())
}

/// The exact star discrepancy of the current points
/// ([`vzorek::discrepancy::star_discrepancy_2d`]).
#[unsafe(no_mangle)]
pub extern "C" fn vz_discrepancy() -> f64 {
    let n = COUNT.with(|c| *c);
    POINTS.with(|points| vzorek::discrepancy::star_discrepancy_2d(&points[..n]))
}

/// The L2-star discrepancy of the current points
/// ([`vzorek::discrepancy::l2_star_discrepancy_2d`]).
#[unsafe(no_mangle)]
pub extern "C" fn vz_l2_discrepancy() -> f64 {
    let n = COUNT.with(|c| *c);
    POINTS.with(|points| vzorek::discrepancy::l2_star_discrepancy_2d(&points[..n]))
}

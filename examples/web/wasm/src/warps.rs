//! Panel 2: the current points pushed through a warp, and the warp's density per cell.
//!
//! Every warp's result is shown in the unit disk seen from above: disks as they are,
//! hemispherical directions by their `(x, y)` (orthographic projection). The density of the
//! projected point is the solid-angle density divided by `cos θ = z` (`dA = cos θ dω`).

use crate::Global;
use crate::points::{MAX_POINTS, POINTS};
use glam::{Vec2, Vec3};
use vzorek::microfacet::Ggx;
use vzorek::warp;

static WARPED: Global<[Vec2; MAX_POINTS]> = Global::new([Vec2::ZERO; MAX_POINTS]);

/// The finest density grid [`vz_warp_cells`] fills.
pub const MAX_CELLS: usize = 64;
static CELLS: Global<[f32; MAX_CELLS * MAX_CELLS]> = Global::new([0.0; MAX_CELLS * MAX_CELLS]);

/// The incident direction `θo` degrees from the normal, in the xz plane (clamped to
/// 0…89°).
fn incident(theta_degrees: f32) -> Vec3 {
    let theta = if theta_degrees.is_finite() {
        theta_degrees.clamp(0.0, 89.0)
    } else {
        60.0
    };
    let (s, c) = libm::sincosf(theta.to_radians());
    Vec3::new(s, 0.0, c)
}

/// A warp and its parameter.
#[derive(Clone, Copy)]
enum Warp {
    /// `r = u₀`, `φ = 2πu₁`: not uniform; drawn against the uniform density it claims.
    WrongDisk,
    /// `r = √u₀`: uniform ([`warp::sample_uniform_disk_polar`]).
    PolarDisk,
    /// Shirley–Chiu ([`warp::sample_uniform_disk_concentric`]).
    ConcentricDisk,
    /// [`warp::sample_cosine_hemisphere`], from above.
    Cosine,
    /// [`warp::sample_phong_lobe`] about +z with this exponent.
    Phong(f32),
    /// GGX visible normals ([`Ggx::sample_visible_normal`]) for this `wo`.
    Ggx(Ggx, Vec3),
}

impl Warp {
    fn new(kind: u32, param: f32, theta_o: f32) -> Option<Warp> {
        let param = if param.is_finite() { param } else { 1.0 };
        Some(match kind {
            0 => Warp::WrongDisk,
            1 => Warp::PolarDisk,
            2 => Warp::ConcentricDisk,
            3 => Warp::Cosine,
            4 => Warp::Phong(param.clamp(0.0, warp::PHONG_EXPONENT_MAX)),
            5 => Warp::Ggx(
                Ggx::isotropic(param.clamp(0.01, 1.0)).ok()?,
                incident(theta_o),
            ),
            _ => return None,
        })
    }

    /// The projected point of `u`.
    fn sample(self, u: Vec2) -> Vec2 {
        match self {
            Warp::WrongDisk => {
                let (s, c) = libm::sincosf(core::f32::consts::TAU * u.y);
                Vec2::new(u.x * c, u.x * s)
            }
            Warp::PolarDisk => warp::sample_uniform_disk_polar(u),
            Warp::ConcentricDisk => warp::sample_uniform_disk_concentric(u),
            Warp::Cosine => warp::sample_cosine_hemisphere(u).truncate(),
            Warp::Phong(e) => warp::sample_phong_lobe(u, e).truncate(),
            Warp::Ggx(g, wo) => g.sample_visible_normal(wo, u).truncate(),
        }
    }

    /// The density of the projected point `p` per unit area of the disk (0 outside it).
    fn density(self, p: Vec2) -> f32 {
        let r2 = p.length_squared();
        if r2 >= 1.0 {
            return 0.0;
        }
        let w = Vec3::new(p.x, p.y, libm::sqrtf(1.0 - r2));
        match self {
            // The uniform density the wrong warp pretends to have.
            Warp::WrongDisk | Warp::PolarDisk | Warp::ConcentricDisk => warp::pdf_uniform_disk(p),
            Warp::Cosine => warp::pdf_cosine_hemisphere(w) / w.z,
            Warp::Phong(e) => warp::pdf_phong_lobe(w, e) / w.z,
            Warp::Ggx(g, wo) => g.pdf_visible_normal(wo, w) / w.z,
        }
    }
}

/// Address of the warped points: `x0, y0, …` as `f32`, in the unit disk.
#[unsafe(no_mangle)]
pub extern "C" fn vz_warped_ptr() -> *const f32 {
    WARPED.as_ptr().cast()
}

/// Address of the density grid of [`vz_warp_cells`].
#[unsafe(no_mangle)]
pub extern "C" fn vz_cells_ptr() -> *const f32 {
    CELLS.as_ptr().cast()
}

/// Pushes the first `n` current points (of `vz_points`) through warp `kind` (0 wrong disk
/// `r = u`, 1 polar `r = √u`, 2 concentric, 3 cosine hemisphere, 4 Phong lobe with exponent
/// `param`, 5 GGX visible normals with `α = param` seen from `theta_o` degrees off the
/// normal); returns `n`, or −1 for an unknown warp.
#[unsafe(no_mangle)]
pub extern "C" fn vz_warp(kind: u32, n: u32, param: f32, theta_o: f32) -> i32 {
    let Some(w) = Warp::new(kind, param, theta_o) else {
        return -1;
    };
    let n = (n as usize).min(MAX_POINTS);
    POINTS.with(|points| {
        WARPED.with(|out| {
            for (o, &u) in out[..n].iter_mut().zip(&points[..n]) {
                *o = w.sample(u);
            }
        })
    });
    n as i32
}

/// The probability of each cell of a `res × res` grid over `[−1, 1]²` (row-major, row 0 at
/// y = −1) under warp `kind`'s density (parameters as in [`vz_warp`]), by the midpoint rule on 8 × 8 sub-cells; returns
/// their sum (≈ 1), or −1 for an unknown warp.
#[unsafe(no_mangle)]
pub extern "C" fn vz_warp_cells(kind: u32, param: f32, theta_o: f32, res: u32) -> f32 {
    let Some(w) = Warp::new(kind, param, theta_o) else {
        return -1.0;
    };
    let res = (res as usize).clamp(1, MAX_CELLS);
    const SUB: usize = 8;
    let cell = 2.0 / res as f32;
    let sub_area = (cell / SUB as f32) * (cell / SUB as f32);
    CELLS.with(|cells| {
        let mut total = 0.0;
        for row in 0..res {
            for col in 0..res {
                let mut sum = 0.0f32;
                for sy in 0..SUB {
                    for sx in 0..SUB {
                        let p = Vec2::new(
                            -1.0 + (col as f32 + (sx as f32 + 0.5) / SUB as f32) * cell,
                            -1.0 + (row as f32 + (sy as f32 + 0.5) / SUB as f32) * cell,
                        );
                        sum += w.density(p);
                    }
                }
                let probability = sum * sub_area;
                cells[row * res + col] = probability;
                total += probability;
            }
        }
        total
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every warp's projected density integrates to 1 over the disk: the `1 / z` conversion
    /// from solid angle to projected area is right (the rim singularities of the Phong lobe
    /// with exponent 1 and of GGX are integrable; the midpoint rule is within 2 % there).
    #[test]
    fn projected_densities_integrate_to_one() {
        for (kind, param) in [
            (0, 1.0),
            (1, 1.0),
            (2, 1.0),
            (3, 1.0),
            (4, 1.0),
            (4, 50.0),
            (5, 0.3),
            (5, 1.0),
        ] {
            let total = vz_warp_cells(kind, param, 60.0, 64);
            assert!((total - 1.0).abs() < 0.02, "warp {kind} ({param}): {total}");
        }
    }

    /// The warped points stay in the unit disk for every warp and sampler.
    #[test]
    fn warped_points_in_the_disk() {
        for sampler in 0..8 {
            assert_eq!(crate::points::vz_points(sampler, 1024, 3, 1), 1024);
            for kind in 0..6 {
                assert_eq!(vz_warp(kind, 1024, 0.5, 75.0), 1024);
                WARPED.with(|w| {
                    for p in &w[..1024] {
                        assert!(p.length_squared() <= 1.0 + 1e-5, "warp {kind}: {p}");
                    }
                });
            }
        }
    }
}

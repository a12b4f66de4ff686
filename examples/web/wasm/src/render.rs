//! Panel 5: a small progressive path tracer for scenes of parallelograms (the Cornell box of
//! `scenes/cornell-box.json`), written on the library for the page.
//!
//! It is not `examples/pathtracer` (which needs std and rayon): diffuse materials only,
//! brute-force intersection, next-event estimation on every emitter by
//! [`vzorek::warp::sample_spherical_rectangle`] (uniform in solid angle; by area where the
//! library declines), cosine-weighted bounces ([`vzorek::warp::sample_cosine_hemisphere`]),
//! Russian roulette from the third vertex, and Mitsuba's `max_depth` (vertices after the
//! camera; emitters count when seen directly, all later light comes by next-event
//! estimation, so no MIS is needed for diffuse surfaces). Same dimensions per vertex as the
//! path tracer: one 4D request (light point, bounce direction), then 1D (roulette).
//!
//! The page parses the scene JSON and writes each shape as parallelograms into the scene
//! buffer: per shape 18 `f32`: corner, edge 1, edge 2, unit front normal, reflectance,
//! emitted radiance.

use crate::samplers::AnySampler;
use crate::{Global, OUT};
use glam::{UVec2, Vec2, Vec3};
use vzorek::frame::Frame;
use vzorek::warp::{sample_cosine_hemisphere, sample_spherical_rectangle};

/// The most parallelograms in a scene.
pub const MAX_SHAPES: usize = 64;
/// `f32` per parallelogram in the scene buffer.
pub const SHAPE_FLOATS: usize = 18;
/// The largest image side.
pub const MAX_SIDE: usize = 256;

static SCENE: Global<[f32; MAX_SHAPES * SHAPE_FLOATS]> =
    Global::new([0.0; MAX_SHAPES * SHAPE_FLOATS]);
/// The camera's row-major 4 × 4 `to_world`.
static CAMERA: Global<[f32; 16]> = Global::new([0.0; 16]);
static ACCUM: Global<[Vec3; MAX_SIDE * MAX_SIDE]> = Global::new([Vec3::ZERO; MAX_SIDE * MAX_SIDE]);
static RGBA: Global<[u8; 4 * MAX_SIDE * MAX_SIDE]> = Global::new([0; 4 * MAX_SIDE * MAX_SIDE]);
static STATE: Global<Option<Renderer>> = Global::new(None);

#[derive(Clone, Copy, Default)]
struct Shape {
    corner: Vec3,
    e1: Vec3,
    e2: Vec3,
    normal: Vec3,
    /// The 2 × 2 Gram matrix's inverse, for the edge coordinates of a point.
    inv_gram: [f32; 3],
    reflectance: Vec3,
    emission: Vec3,
    area: f32,
}

struct Renderer {
    shapes: [Shape; MAX_SHAPES],
    count: usize,
    lights: [usize; MAX_SHAPES],
    light_count: usize,
    width: usize,
    height: usize,
    origin: Vec3,
    /// Camera basis columns (local x, y, z in world space), `tan(fov/2)` on the smaller axis.
    axes: [Vec3; 3],
    tan_half: f32,
    sampler: AnySampler,
    max_depth: u32,
    passes: u32,
    scale: f32,
}

/// Address of the scene buffer (`MAX_SHAPES × 18` `f32`).
#[unsafe(no_mangle)]
pub extern "C" fn vz_scene_ptr() -> *mut f32 {
    SCENE.as_ptr().cast()
}

/// Address of the camera matrix (16 `f32`, row-major `to_world`).
#[unsafe(no_mangle)]
pub extern "C" fn vz_camera_ptr() -> *mut f32 {
    CAMERA.as_ptr().cast()
}

/// Address of the tone-mapped image (`width × height` RGBA8) of [`vz_render_tonemap`].
#[unsafe(no_mangle)]
pub extern "C" fn vz_render_rgba_ptr() -> *const u8 {
    RGBA.as_ptr().cast()
}

/// Prepares a render of the first `count` parallelograms of the scene buffer seen by the
/// camera (vertical-or-horizontal `fov_degrees` on the smaller image axis), `width × height`
/// (each ≤ 256), sampler `kind` with `spp` samples per pixel and `seed`, paths of at most
/// `max_depth` vertices after the camera; clears the image. 0 on success, −1 for bad input.
#[unsafe(no_mangle)]
pub extern "C" fn vz_render_setup(
    count: u32,
    width: u32,
    height: u32,
    fov_degrees: f32,
    kind: u32,
    spp: u32,
    seed: u32,
    max_depth: u32,
) -> i32 {
    let (count, width, height) = (count as usize, width as usize, height as usize);
    if count == 0
        || count > MAX_SHAPES
        || width == 0
        || height == 0
        || width > MAX_SIDE
        || height > MAX_SIDE
        || !(fov_degrees > 0.0 && fov_degrees < 180.0)
    {
        return -1;
    }
    let Some(sampler) = AnySampler::new(kind, spp, u64::from(seed), true) else {
        return -1;
    };
    let mut shapes = [Shape::default(); MAX_SHAPES];
    let mut lights = [0; MAX_SHAPES];
    let mut light_count = 0;
    let mut extent = 0.0f32;
    let ok = SCENE.with(|scene| {
        for (i, shape) in shapes[..count].iter_mut().enumerate() {
            let f = &scene[i * SHAPE_FLOATS..(i + 1) * SHAPE_FLOATS];
            let v = |k: usize| Vec3::new(f[k], f[k + 1], f[k + 2]);
            let (e1, e2) = (v(3), v(6));
            let (a, b, c) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
            let det = a * c - b * b;
            if det.is_nan() || det <= 0.0 || !f.iter().all(|x| x.is_finite()) {
                return false;
            }
            *shape = Shape {
                corner: v(0),
                e1,
                e2,
                normal: v(9).normalize_or_zero(),
                inv_gram: [c / det, -b / det, a / det],
                reflectance: v(12),
                emission: v(15),
                area: e1.cross(e2).length(),
            };
            extent = extent.max(shape.corner.abs().max_element());
            if shape.emission.max_element() > 0.0 {
                lights[light_count] = i;
                light_count += 1;
            }
        }
        true
    });
    if !ok {
        return -1;
    }
    let m = CAMERA.with(|c| *c);
    let col = |j: usize| Vec3::new(m[j], m[4 + j], m[8 + j]);
    let renderer = Renderer {
        shapes,
        count,
        lights,
        light_count,
        width,
        height,
        origin: col(3),
        axes: [col(0), col(1), col(2)],
        tan_half: libm::tanf(fov_degrees.to_radians() * 0.5),
        sampler,
        max_depth: max_depth.clamp(1, 64),
        passes: 0,
        scale: extent.max(1.0),
    };
    ACCUM.with(|a| a[..width * height].fill(Vec3::ZERO));
    STATE.with(|s| *s = Some(renderer));
    0
}

/// Adds one sample to every pixel (sample index = the number of passes so far); returns the
/// number of passes, or −1 before a successful setup.
#[unsafe(no_mangle)]
pub extern "C" fn vz_render_pass() -> i32 {
    STATE.with(|state| {
        let Some(r) = state.as_mut() else { return -1 };
        let index = r.passes;
        ACCUM.with(|accum| {
            for y in 0..r.height {
                for x in 0..r.width {
                    let pixel = UVec2::new(x as u32, y as u32);
                    r.sampler.start(pixel, index);
                    let l = r.trace(pixel);
                    if l.is_finite() {
                        accum[y * r.width + x] += l;
                    }
                }
            }
        });
        r.passes += 1;
        r.passes as i32
    })
}

/// The mean linear RGB over the image so far into `out[0..3]`; returns the passes (−1 before
/// a setup).
#[unsafe(no_mangle)]
pub extern "C" fn vz_render_mean() -> i32 {
    STATE.with(|state| {
        let Some(r) = state.as_ref() else { return -1 };
        let n = r.width * r.height;
        let sum = ACCUM.with(|a| {
            a[..n].iter().fold([0.0f64; 3], |s, v| {
                [
                    s[0] + f64::from(v.x),
                    s[1] + f64::from(v.y),
                    s[2] + f64::from(v.z),
                ]
            })
        });
        let scale = 1.0 / (n as f64 * f64::from(r.passes.max(1)));
        OUT.with(|o| {
            o[0] = sum[0] * scale;
            o[1] = sum[1] * scale;
            o[2] = sum[2] * scale;
        });
        r.passes as i32
    })
}

/// Writes the image so far, clamped to [0, 1] and sRGB-encoded, as RGBA8; returns the
/// passes (−1 before a setup).
#[unsafe(no_mangle)]
pub extern "C" fn vz_render_tonemap() -> i32 {
    STATE.with(|state| {
        let Some(r) = state.as_ref() else { return -1 };
        let inv = 1.0 / r.passes.max(1) as f32;
        let n = r.width * r.height;
        ACCUM.with(|a| {
            RGBA.with(|out| {
                for (px, v) in out[..4 * n].chunks_exact_mut(4).zip(&a[..n]) {
                    let c = *v * inv;
                    px[0] = srgb8(c.x);
                    px[1] = srgb8(c.y);
                    px[2] = srgb8(c.z);
                    px[3] = 255;
                }
            })
        });
        r.passes as i32
    })
}

/// Linear to 8-bit sRGB.
fn srgb8(linear: f32) -> u8 {
    let c = linear.clamp(0.0, 1.0);
    let s = if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * libm::powf(c, 1.0 / 2.4) - 0.055
    };
    libm::roundf(s * 255.0) as u8
}

impl Renderer {
    /// The closest hit along `origin + t·d`, `t ∈ (0, t_max)`: `(t, shape index)`.
    fn intersect(&self, origin: Vec3, d: Vec3, t_max: f32) -> Option<(f32, usize)> {
        let mut best: Option<(f32, usize)> = None;
        let mut t_best = t_max;
        for (i, s) in self.shapes[..self.count].iter().enumerate() {
            let denom = s.normal.dot(d);
            if denom.abs() < 1e-12 {
                continue;
            }
            let t = s.normal.dot(s.corner - origin) / denom;
            if !(t > 0.0 && t < t_best) {
                continue;
            }
            let q = origin + d * t - s.corner;
            let (qa, qb) = (q.dot(s.e1), q.dot(s.e2));
            let a = s.inv_gram[0] * qa + s.inv_gram[1] * qb;
            let b = s.inv_gram[1] * qa + s.inv_gram[2] * qb;
            if (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b) {
                t_best = t;
                best = Some((t, i));
            }
        }
        best
    }

    /// The camera ray through `pixel` + `film` (both axes from the top-left corner).
    fn camera_ray(&self, pixel: UVec2, film: Vec2) -> Vec3 {
        let (w, h) = (self.width as f32, self.height as f32);
        let smaller = w.min(h);
        let sx = (pixel.x as f32 + film.x) / w;
        let sy = (pixel.y as f32 + film.y) / h;
        // Local +x points to the image's left edge, +y up.
        let lx = (1.0 - 2.0 * sx) * self.tan_half * (w / smaller);
        let ly = (1.0 - 2.0 * sy) * self.tan_half * (h / smaller);
        (self.axes[0] * lx + self.axes[1] * ly + self.axes[2]).normalize_or_zero()
    }

    /// One path's radiance estimate for the current sample of `pixel`.
    fn trace(&mut self, pixel: UVec2) -> Vec3 {
        let film = self.sampler.next_2d();
        let mut origin = self.origin;
        let mut d = self.camera_ray(pixel, film);
        let mut radiance = Vec3::ZERO;
        let mut throughput = Vec3::ONE;
        for depth in 1..=self.max_depth {
            let Some((t, i)) = self.intersect(origin, d, f32::INFINITY) else {
                break;
            };
            let s = self.shapes[i];
            let p = origin + d * t;
            let cos_out = -s.normal.dot(d);
            if depth == 1 && cos_out > 0.0 {
                radiance += throughput * s.emission;
            }
            if depth >= self.max_depth {
                break;
            }
            let n = if cos_out > 0.0 { s.normal } else { -s.normal };
            let x = p + n * (1e-4 * self.scale);
            let u = self.sampler.next_4d();
            let u_roulette = self.sampler.next_1d();
            let brdf = s.reflectance * core::f32::consts::FRAC_1_PI;
            radiance += throughput * brdf * self.direct(x, n, Vec2::new(u.x, u.y));

            let local = sample_cosine_hemisphere(Vec2::new(u.z, u.w));
            d = Frame::from_normal(n).to_world(local).normalize_or_zero();
            origin = x;
            // (ρ/π · cos θ) / (cos θ / π) = ρ.
            throughput *= s.reflectance;
            if depth >= 3 {
                let survival = throughput.max_element().min(0.95);
                if u_roulette >= survival || survival.is_nan() {
                    break;
                }
                throughput /= survival;
            }
        }
        radiance
    }

    /// `Σ_lights ∫ L_e cos θ_x dω` at `x` (normal `n`), one sample per light: uniform in the
    /// light's solid angle, or by area where the library declines.
    fn direct(&self, x: Vec3, n: Vec3, u: Vec2) -> Vec3 {
        let mut sum = Vec3::ZERO;
        for &li in &self.lights[..self.light_count] {
            let l = &self.shapes[li];
            if let Some(s) = sample_spherical_rectangle(l.corner - x, l.e1, l.e2, u) {
                let cos_x = n.dot(s.direction);
                if cos_x <= 0.0 || l.normal.dot(s.direction) >= 0.0 {
                    continue;
                }
                let first = self.intersect(x, s.direction, f32::INFINITY);
                if first.is_some_and(|(_, hit)| hit == li) {
                    sum += l.emission * (cos_x / s.pdf);
                }
            } else {
                let y = l.corner + l.e1 * u.x + l.e2 * u.y;
                let to = y - x;
                let dist2 = to.length_squared();
                if dist2.is_nan() || dist2 <= 0.0 {
                    continue;
                }
                let dist = libm::sqrtf(dist2);
                let wi = to / dist;
                let (cos_x, cos_l) = (n.dot(wi), -l.normal.dot(wi));
                if cos_x <= 0.0 || cos_l <= 0.0 {
                    continue;
                }
                let blocked = self
                    .intersect(x, wi, dist * (1.0 - 1e-4))
                    .is_some_and(|(_, hit)| hit != li);
                if !blocked {
                    sum += l.emission * (cos_x * cos_l * l.area / dist2);
                }
            }
        }
        sum
    }
}

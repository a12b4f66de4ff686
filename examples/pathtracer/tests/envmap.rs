//! Environment lighting against an independent quadrature: one diffuse sphere under the
//! procedural sky. The sphere is convex, so its radiance is single-bounce,
//! `L(x) = ρ/π ∫ L_env(ω) max(0, n·ω) dω`, computed here by a deterministic sum over the map's
//! texels (each split 3 × 3 in φ and cos θ), with the ray–sphere hit and the lat-long lookup
//! written out from the documented conventions (not through the renderer's or EnvMap's code).

use glam::{Vec2, Vec3};
use pathtracer::integrator::PathSettings;
use pathtracer::scene::parse_scene;
use pathtracer::world::World;
use pathtracer::{RenderOptions, SamplerKind, render};
use std::f64::consts::PI;
use std::path::Path;

const SCENE: &str = r#"{
  "camera": {
    "to_world": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2.7], [0, 0, 0, 1]],
    "fov_degrees": 45, "width": 24, "height": 24
  },
  "integrator": { "max_depth": 8 },
  "materials": { "grey": { "type": "diffuse", "reflectance": [0.8, 0.6, 0.4] } },
  "shapes": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "grey" } ],
  "environment": { "type": "sky", "width": 64, "height": 32, "sun_direction": [-0.3, 0.8, -0.5],
                   "sun_angular_radius_degrees": 6, "sun_radiance": [150, 130, 110],
                   "zenith": [0.2, 0.3, 0.7], "horizon": [0.8, 0.8, 0.9], "ground": [0.3, 0.25, 0.2] }
}"#;

/// World direction of map angles (φ = 2πu, θ = πv), Mitsuba's `envmap` convention as
/// scene.rs states it: (sin θ sin φ, cos θ, −sin θ cos φ) (u = 0 along −z, u = ¼ along +x).
fn direction(phi: f64, theta: f64) -> [f64; 3] {
    [
        theta.sin() * phi.sin(),
        theta.cos(),
        -theta.sin() * phi.cos(),
    ]
}

/// The texel a world direction falls in: ⌊φ/2π·W⌋, ⌊θ/π·H⌋ with φ = atan2(x, −z), θ = acos y.
fn texel_of(d: Vec3, w: u32, h: u32) -> usize {
    let (x, y, z) = (d.x as f64, d.y as f64, d.z as f64);
    let length = (x * x + y * y + z * z).sqrt();
    let phi = x.atan2(-z).rem_euclid(2.0 * PI);
    let theta = (y / length).clamp(-1.0, 1.0).acos();
    let column = ((phi / (2.0 * PI) * w as f64) as u32).min(w - 1);
    let row = ((theta / PI * h as f64) as u32).min(h - 1);
    (row * w + column) as usize
}

#[test]
fn envmap_render_mean_matches_the_quadrature_expectation_for_a_diffuse_sphere() {
    let path = Path::new("inline-envmap-test.json");
    let desc = parse_scene(SCENE, path).unwrap();
    let world = World::build(&desc, path).unwrap();
    let camera = pathtracer::camera::Camera::new(&desc.camera, 24, 24);
    let env = world.environment.as_ref().unwrap().image().clone();
    let (w, h) = (env.width, env.height);
    // Quadrature directions: 3 × 3 per texel, uniform in (φ, cos θ), each with its solid angle.
    let mut nodes: Vec<([f64; 3], [f64; 3])> = Vec::new();
    const SUB: u32 = 3;
    for row in 0..h {
        let (z0, z1) = (
            (PI * row as f64 / h as f64).cos(),
            (PI * (row + 1) as f64 / h as f64).cos(),
        );
        for column in 0..w {
            let l = env.pixels[(row * w + column) as usize].as_dvec3_array();
            for j in 0..SUB {
                for i in 0..SUB {
                    let phi = 2.0 * PI * (column as f64 + (i as f64 + 0.5) / SUB as f64) / w as f64;
                    let z = z0 + (z1 - z0) * (j as f64 + 0.5) / SUB as f64;
                    let omega = 2.0 * PI / w as f64 * (z0 - z1) / (SUB * SUB) as f64;
                    nodes.push((
                        direction(phi, z.acos()),
                        [l[0] * omega, l[1] * omega, l[2] * omega],
                    ));
                }
            }
        }
    }
    let albedo = [0.8, 0.6, 0.4];
    let mut expected = [0.0f64; 3];
    const FILM: u32 = 4;
    for py in 0..24 {
        for px in 0..24 {
            for fy in 0..FILM {
                for fx in 0..FILM {
                    let film = Vec2::new(
                        px as f32 + (fx as f32 + 0.5) / FILM as f32,
                        py as f32 + (fy as f32 + 0.5) / FILM as f32,
                    );
                    let ray = camera.ray(film);
                    let radiance = match hit_unit_sphere(ray.origin, ray.direction) {
                        Some(n) => {
                            let mut e = [0.0f64; 3];
                            for (d, lw) in &nodes {
                                let cos = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
                                if cos > 0.0 {
                                    (0..3).for_each(|c| e[c] += lw[c] * cos);
                                }
                            }
                            [
                                albedo[0] / PI * e[0],
                                albedo[1] / PI * e[1],
                                albedo[2] / PI * e[2],
                            ]
                        }
                        None => env.pixels[texel_of(ray.direction, w, h)].as_dvec3_array(),
                    };
                    (0..3)
                        .for_each(|c| expected[c] += radiance[c] / (24 * 24 * FILM * FILM) as f64);
                }
            }
        }
    }
    let options = RenderOptions {
        spp: 256,
        sampler: SamplerKind::Halton,
        seed: 4,
        path: PathSettings {
            max_depth: 8,
            rr_depth: 5,
            selection: vzorek::brdf::Selection::Reflectance,
            light_sampling: pathtracer::lights::LightSampling::SolidAngle,
        },
        time_budget: None,
        progress: false,
    };
    let outcome = render(&world, &camera, &options).unwrap();
    assert_eq!(outcome.dropped, 0);
    let mean = outcome.image.mean();
    for c in 0..3 {
        let relative = (mean[c] as f64 - expected[c]).abs() / expected[c];
        assert!(
            relative < 0.01,
            "channel {c}: render {} vs quadrature {} ({relative})",
            mean[c],
            expected[c]
        );
    }
}

/// The unit normal where a ray first meets the unit sphere at the origin.
fn hit_unit_sphere(o: Vec3, d: Vec3) -> Option<[f64; 3]> {
    let (o, d) = (o.to_array().map(f64::from), d.to_array().map(f64::from));
    let b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
    let c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 1.0;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t > 0.0).then(|| [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]])
}

trait AsF64 {
    fn as_dvec3_array(&self) -> [f64; 3];
}
impl AsF64 for Vec3 {
    fn as_dvec3_array(&self) -> [f64; 3] {
        [self.x as f64, self.y as f64, self.z as f64]
    }
}

//! Environment lighting against an independent quadrature: one sphere, diffuse or Phong,
//! under the procedural sky. The sphere is convex, so its radiance is single-bounce,
//! `L(x, ω_o) = ∫ L_env(ω) f(ω_o, ω) max(0, n·ω) dω`, computed here by a deterministic sum
//! over the map's texels (each split 3 × 3 in φ and cos θ), with the ray–sphere hit, the
//! lat-long lookup and the BRDF (Lambert; the physically plausible Phong
//! `ρd/π + ρs (n+2)/(2π) max(0, ω_o·ω_r)ⁿ`, ω_r the mirror of ω about the normal) written
//! out from the documented conventions, not through the renderer's or the library's code.
//! This is the absolute check of the Phong material (Mitsuba 3 has no Phong BRDF to compare
//! with) and of environment next-event estimation with MIS.

use glam::{Vec2, Vec3};
use pathtracer::integrator::PathSettings;
use pathtracer::scene::parse_scene;
use pathtracer::world::World;
use pathtracer::{RenderOptions, SamplerKind, render};
use std::f64::consts::PI;
use std::path::Path;
use vzorek::brdf::Selection;

const DIFFUSE_SCENE: &str = r#"{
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

/// The sphere's BRDF `f(ω_o, ω_i)` at normal `n` (world space, unit vectors), per channel.
type Brdf = dyn Fn([f64; 3], [f64; 3], [f64; 3]) -> [f64; 3];

/// The image mean the renderer should converge to: 24 × 24 pixels, 4 × 4 film points each,
/// single-bounce radiance on the sphere by texel quadrature, the map where rays miss.
fn quadrature_mean(scene: &str, brdf: &Brdf) -> [f64; 3] {
    let path = Path::new("inline-envmap-test.json");
    let desc = parse_scene(scene, path).unwrap();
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
                            let d = ray.direction.as_dvec3_array();
                            let wo = [-d[0], -d[1], -d[2]];
                            let mut e = [0.0f64; 3];
                            for (wi, lw) in &nodes {
                                let cos = n[0] * wi[0] + n[1] * wi[1] + n[2] * wi[2];
                                if cos > 0.0 {
                                    let f = brdf(wo, *wi, n);
                                    (0..3).for_each(|c| e[c] += lw[c] * f[c] * cos);
                                }
                            }
                            e
                        }
                        None => env.pixels[texel_of(ray.direction, w, h)].as_dvec3_array(),
                    };
                    (0..3)
                        .for_each(|c| expected[c] += radiance[c] / (24 * 24 * FILM * FILM) as f64);
                }
            }
        }
    }
    expected
}

/// Renders the scene (Halton, 256 spp, max depth 8) and checks its mean against the
/// quadrature's `expected` within `tolerance` per channel.
fn assert_render_matches(scene: &str, expected: [f64; 3], selection: Selection, tolerance: f64) {
    let path = Path::new("inline-envmap-test.json");
    let desc = parse_scene(scene, path).unwrap();
    let world = World::build(&desc, path).unwrap();
    let camera = pathtracer::camera::Camera::new(&desc.camera, 24, 24);
    let options = RenderOptions {
        spp: 256,
        sampler: SamplerKind::Halton,
        seed: 4,
        path: PathSettings {
            max_depth: 8,
            rr_depth: 5,
            selection,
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
            relative < tolerance,
            "channel {c}: render {} vs quadrature {} ({relative})",
            mean[c],
            expected[c]
        );
    }
}

#[test]
fn envmap_render_mean_matches_the_quadrature_expectation_for_a_diffuse_sphere() {
    let albedo = [0.8, 0.6, 0.4];
    let lambert = move |_wo: [f64; 3], _wi: [f64; 3], _n: [f64; 3]| albedo.map(|a| a / PI);
    let expected = quadrature_mean(DIFFUSE_SCENE, &lambert);
    assert_render_matches(DIFFUSE_SCENE, expected, Selection::Reflectance, 0.01);
}

/// The same sphere with the Phong material ρd = (0.3, 0.25, 0.2), ρs = 0.5, n = 20.
const PHONG_SCENE: &str = r#"{
  "camera": {
    "to_world": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2.7], [0, 0, 0, 1]],
    "fov_degrees": 45, "width": 24, "height": 24
  },
  "integrator": { "max_depth": 8 },
  "materials": { "glossy": { "type": "phong", "diffuse": [0.3, 0.25, 0.2], "specular": [0.5, 0.5, 0.5], "exponent": 20 } },
  "shapes": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glossy" } ],
  "environment": { "type": "sky", "width": 64, "height": 32, "sun_direction": [-0.3, 0.8, -0.5],
                   "sun_angular_radius_degrees": 6, "sun_radiance": [150, 130, 110],
                   "zenith": [0.2, 0.3, 0.7], "horizon": [0.8, 0.8, 0.9], "ground": [0.3, 0.25, 0.2] }
}"#;

/// ρd/π + ρs (n+2)/(2π) max(0, ω_o·ω_r)ⁿ with ω_r = 2(ω_i·n)n − ω_i.
fn phong_brdf(wo: [f64; 3], wi: [f64; 3], n: [f64; 3]) -> [f64; 3] {
    let (diffuse, specular, exponent) = ([0.3, 0.25, 0.2], 0.5, 20.0);
    let cos_i = wi[0] * n[0] + wi[1] * n[1] + wi[2] * n[2];
    let mirror = [0, 1, 2].map(|k| 2.0 * cos_i * n[k] - wi[k]);
    let cos_r = (wo[0] * mirror[0] + wo[1] * mirror[1] + wo[2] * mirror[2]).max(0.0);
    let lobe = specular * (exponent + 2.0) / (2.0 * PI) * cos_r.powf(exponent);
    diffuse.map(|d| d / PI + lobe)
}

#[test]
fn envmap_render_mean_matches_the_quadrature_expectation_for_a_phong_sphere() {
    // Every selection strategy of vzorek's Phong must converge to the same quadrature value.
    let expected = quadrature_mean(PHONG_SCENE, &phong_brdf);
    for selection in [
        Selection::Reflectance,
        Selection::ReflectanceWithAbsorption,
        Selection::Value,
    ] {
        assert_render_matches(PHONG_SCENE, expected, selection, 0.01);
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

//! Unidirectional path tracing with next-event estimation on the area lights (a light chosen ∝
//! power, a point on it by solid angle or by area, see [`crate::lights`]) and on the
//! environment (vzorek's `EnvMap`), combined
//! with BRDF sampling by multiple importance sampling with the power heuristic (Veach 1997,
//! ch. 9), Russian roulette from `rr_depth` on, and Mitsuba's `max_depth` semantics: a path has
//! at most `max_depth` vertices after the camera, so 1 renders only emitters seen directly and
//! 2 adds direct illumination.
//!
//! A *constant* environment (every texel equal, e.g. the white furnace's) is not light-sampled:
//! `World::environment_probability` is 0 for it, so next-event estimation only chooses area
//! lights and a BRDF-sampled ray that escapes gets MIS weight 1 (the light-sampling density
//! toward it is 0). The reason: the environment sample would be a uniform sphere direction,
//! whose density 1/(4π) is below the cosine density cos θ/π wherever cos θ > ¼, and half of
//! it falls below the horizon and is wasted; for a diffuse surface it can only add variance.
//! Under cosine sampling alone a diffuse surface of albedo ρ lit by radiance L returns exactly
//! ρ·L per escaping sample, so the white furnace (ρ = L = 1, a convex sphere) is rendered
//! with zero variance. Non-constant environments (lat-long maps, the sky) keep next-event
//! estimation and MIS, where the environment's importance sampling finds small bright suns.
//!
//! Every camera sample draws the same dimensions in the same order, so the QMC samplers' d-th
//! dimension always means the same thing: 2 for the film position, then per vertex one 4D
//! request (point on the light / env direction, BRDF direction: the four numbers of a bounce,
//! which `Sobol` draws as Sobol dimensions 0–3 of one shuffled index), one 2D request (light
//! choice, BRDF component) and 1 (Russian roulette): 7 dimensions in three requests.

use crate::geometry::Ray;
use crate::lights::{LightSampling, direction_pdf, sample_point};
use crate::material::Bsdf;
use crate::world::World;
use glam::{Vec2, Vec3};
use vzorek::brdf::Selection;
use vzorek::estimate::power_heuristic;
use vzorek::frame::face_forward;
use vzorek::sampler::Sampler;

/// Path-length and material settings.
#[derive(Debug, Clone, Copy)]
pub struct PathSettings {
    /// Longest path in vertices after the camera (≥ 1).
    pub max_depth: u32,
    /// First vertex at which Russian roulette may end a path.
    pub rr_depth: u32,
    /// Phong component selection.
    pub selection: Selection,
    /// How next-event estimation samples area lights.
    pub light_sampling: LightSampling,
}

/// A point sampled on an emitter, seen from a shading point.
struct LightSample {
    /// Unit direction from the shading point toward the light.
    wi: Vec3,
    /// Distance to the light (infinity for the environment).
    distance: f32,
    /// Radiance arriving along −wi.
    radiance: Vec3,
    /// Density of the whole light-sampling strategy, per steradian at the shading point.
    pdf: f32,
}

/// The radiance arriving along `ray` (a camera ray), estimated with one path.
pub fn trace_path<S: Sampler>(
    world: &World,
    mut ray: Ray,
    sampler: &mut S,
    settings: &PathSettings,
) -> Vec3 {
    let mut radiance = Vec3::ZERO;
    let mut throughput = Vec3::ONE;
    // The BRDF density of the direction that produced `ray`; 0 for the camera ray (no MIS).
    let mut brdf_pdf = 0.0f32;
    let epsilon = 1e-5 * world.scale;
    for depth in 1..=settings.max_depth {
        let Some(hit) = world.bvh.intersect(&ray, 0.0, f32::INFINITY) else {
            radiance += throughput * escaped_radiance(world, &ray, brdf_pdf);
            break;
        };
        let prim = &world.bvh.primitives()[hit.primitive as usize];
        let point = ray.at(hit.t);
        let geometric = prim.normal_at(point);
        let cos_out = -geometric.dot(ray.direction);
        if prim.light != u32::MAX && cos_out > 0.0 {
            let arrival = Arrival {
                origin: ray.origin,
                distance: hit.t,
                cos_light: cos_out,
            };
            radiance += throughput
                * emitted_radiance(
                    world,
                    prim.light,
                    &arrival,
                    brdf_pdf,
                    settings.light_sampling,
                );
        }
        if depth >= settings.max_depth {
            break;
        }
        let wo = -ray.direction;
        let n = face_forward(geometric, wo);
        let origin = point + n * epsilon * (1.0 + point.abs().max_element());
        // Bound once per vertex: every value and density below takes only `wi`.
        let Some(bsdf) = world.materials[prim.material as usize].at(wo, n) else {
            break;
        };
        let shading = Shading {
            bsdf: &bsdf,
            origin,
            n,
            selection: settings.selection,
            light_sampling: settings.light_sampling,
        };

        // The four numbers of a bounce in one 4D request (for Sobol: Sobol dimensions 0–3 of
        // one shuffled index), then the three 1D decisions. The light choice takes its
        // dimension's 32 bits whole (`Discrete1D::sample_bits`).
        let bounce = sampler.next_4d();
        let (u_point, u_direction) = (Vec2::new(bounce.x, bounce.y), Vec2::new(bounce.z, bounce.w));
        let decisions = sampler.next_2d_bits();
        let (u_light, u_select) = (decisions.x, vzorek::fixed::to_f32(decisions.y));
        let u_roulette = sampler.next_1d();
        radiance += throughput * direct_light(world, &shading, u_light, u_point);

        let Some(scattered) = bsdf.sample(u_select, u_direction, settings.selection) else {
            break;
        };
        let cos_in = scattered.wi.dot(n);
        if cos_in <= 0.0 {
            break;
        }
        // `BrdfSample::weight`'s (value · cos) / pdf: a subnormal pdf cannot turn a zero
        // channel into 0 · ∞ = NaN.
        throughput *= scattered.weight;
        if depth >= settings.rr_depth {
            let survival = throughput.max_element().min(0.95);
            if u_roulette >= survival || survival.is_nan() {
                break;
            }
            throughput /= survival;
        }
        if !throughput.is_finite() || throughput.max_element() <= 0.0 {
            break;
        }
        brdf_pdf = scattered.mis_pdf;
        ray = Ray::new(origin, scattered.wi);
    }
    radiance
}

/// What next-event estimation needs to know about the shading point.
pub(crate) struct Shading<'a> {
    /// The material bound at the point (borrowed: the bounce samples it too).
    pub(crate) bsdf: &'a Bsdf,
    /// The offset point rays leave from.
    pub(crate) origin: Vec3,
    /// The normal on `wo`'s side.
    pub(crate) n: Vec3,
    pub(crate) selection: Selection,
    pub(crate) light_sampling: LightSampling,
}

/// Where a BRDF-sampled ray met an area light: its origin, the distance, and the cosine at the
/// light.
struct Arrival {
    origin: Vec3,
    distance: f32,
    cos_light: f32,
}

/// The environment's radiance along an escaping ray, MIS-weighted against env sampling when
/// the ray was BRDF-sampled (`brdf_pdf > 0`) and the environment is light-sampled at all.
#[inline]
fn escaped_radiance(world: &World, ray: &Ray, brdf_pdf: f32) -> Vec3 {
    let Some(env) = &world.environment else {
        return Vec3::ZERO;
    };
    // A constant environment is never light-sampled (probability 0): full weight.
    let weight = if brdf_pdf > 0.0 && world.environment_probability > 0.0 {
        power_heuristic(
            brdf_pdf,
            world.environment_probability * env.pdf(ray.direction),
        )
    } else {
        1.0
    };
    env.radiance(ray.direction) * weight
}

/// The emission of area light `light` reached as `arrival` describes, weighted against light
/// sampling when the ray was BRDF-sampled.
#[inline]
fn emitted_radiance(
    world: &World,
    light: u32,
    arrival: &Arrival,
    brdf_pdf: f32,
    mode: LightSampling,
) -> Vec3 {
    let weight = if brdf_pdf > 0.0 {
        power_heuristic(brdf_pdf, light_pdf(world, light, arrival, mode))
    } else {
        1.0
    };
    world.lights[light as usize].emission * weight
}

/// Next-event estimation: one light sample, shadow-tested, MIS-weighted against the BRDF.
#[inline]
fn direct_light(world: &World, at: &Shading, u_light: u32, u_point: Vec2) -> Vec3 {
    // RIS among the area lights (`many_lights`) when the table's choice is an area light;
    // the environment branch stays below. RIS draws its candidates by area
    // (`--light-sampling` applies to the power selection).
    if let Some((candidates, source)) = world.light_selection.ris()
        && choose_light(world, u_light).is_some_and(|c| c.index != world.environment_entry())
    {
        return crate::many_lights::direct_light_ris(
            world, at, u_light, u_point, candidates, source,
        );
    }
    let Some(ls) = sample_light(world, at.origin, u_light, u_point, at.light_sampling) else {
        return Vec3::ZERO;
    };
    let cos_in = ls.wi.dot(at.n);
    if cos_in <= 0.0
        || world
            .bvh
            .occluded(&Ray::new(at.origin, ls.wi), 0.0, ls.distance * (1.0 - 1e-4))
    {
        return Vec3::ZERO;
    }
    let f = at.bsdf.eval(ls.wi);
    let weight = power_heuristic(ls.pdf, at.bsdf.pdf(ls.wi, at.selection));
    f * ls.radiance * (cos_in * weight / ls.pdf)
}

/// Density per steradian of the light-sampling strategy for a BRDF ray that reached area
/// light `light` as `arrival` describes.
#[inline]
fn light_pdf(world: &World, light: u32, arrival: &Arrival, mode: LightSampling) -> f32 {
    // Under RIS the light-sampling density is the area strategy's (see `many_lights`).
    if world.light_selection.ris().is_some() {
        return area_light_pdf(world, light, arrival.distance, arrival.cos_light);
    }
    let Some(distribution) = &world.light_distribution else {
        return 0.0;
    };
    let area_light = &world.lights[light as usize];
    let prim = &world.bvh.primitives()[area_light.primitive as usize];
    let per_sr = direction_pdf(
        prim,
        area_light.area,
        arrival.origin,
        arrival.distance,
        arrival.cos_light,
        mode,
    );
    // The table's pmf already holds the area lights' share 1 − p_env.
    entry_pmf(distribution, light as usize) * per_sr
}

/// Density per steradian of area sampling (light ∝ power, a uniform point on it) for a ray
/// that hit area light `light` at `distance` with cosine `cos_light` at the light: the
/// density RIS (`many_lights`) weighs its candidates against.
#[inline]
pub(crate) fn area_light_pdf(world: &World, light: u32, distance: f32, cos_light: f32) -> f32 {
    let Some(distribution) = &world.light_distribution else {
        return 0.0;
    };
    let area = world.lights[light as usize].area;
    entry_pmf(distribution, light as usize) / area * distance * distance / cos_light
}

/// An entry of [`World::light_distribution`] chosen by [`choose_light`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightChoice {
    /// An area light's index, or [`World::environment_entry`].
    pub index: usize,
    /// The probability of choosing it (`Discrete1D::pmf`, the same value as
    /// `DiscreteSample::pmf`).
    pub pmf: f32,
}

/// The entry of [`World::light_distribution`] that next-event estimation takes for the
/// sampler's 32 bits `u_light` (an area light's index, or [`World::environment_entry`]),
/// with its pmf: the bin `Discrete1D::sample_bits` picks, every bit used, no rescaling in
/// `f32`.
#[inline]
pub fn choose_light(world: &World, u_light: u32) -> Option<LightChoice> {
    let distribution = world.light_distribution.as_ref()?;
    // One entry (a single light, no sampled environment) owns all 2³² codes.
    if distribution.len() == 1 {
        return Some(LightChoice { index: 0, pmf: 1.0 });
    }
    // `sample_bits` gives index and pmf from one lookup; `sample_index_bits` followed by
    // `pmf` (a second read of the table's header and bin) measured 0.29 M instructions more
    // over the callgrind run of BENCHMARKS #12, despite skipping the reused fraction.
    let chosen = distribution.sample_bits(u_light);
    Some(LightChoice {
        index: chosen.index,
        pmf: chosen.pmf,
    })
}

/// `distribution.pmf(index)`, without the table look-up for a one-entry table: its entry
/// owns all 2³² codes, so its pmf is exactly 1 (`Discrete1D::pmf_bits` sum to 2³²).
#[inline]
fn entry_pmf(distribution: &vzorek::distribution::Discrete1D<Vec<u32>>, index: usize) -> f32 {
    if distribution.len() == 1 && index == 0 {
        1.0
    } else {
        distribution.pmf(index)
    }
}

/// Chooses the environment or an area light ∝ power from one table with the sampler's 32
/// bits `u_light`, then a direction toward the environment or a point on the light by `mode`
/// ([`crate::lights`]); the density is the table's pmf times that of the point, per
/// steradian at `origin`.
#[inline]
fn sample_light(
    world: &World,
    origin: Vec3,
    u_light: u32,
    u_point: Vec2,
    mode: LightSampling,
) -> Option<LightSample> {
    let chosen = choose_light(world, u_light)?;
    if chosen.index == world.environment_entry() {
        let env = world.environment.as_ref()?;
        let s = env.sample(u_point)?;
        return Some(LightSample {
            wi: s.direction,
            distance: f32::INFINITY,
            radiance: s.radiance,
            pdf: chosen.pmf * s.pdf,
        });
    }
    let light = &world.lights[chosen.index];
    let prim = &world.bvh.primitives()[light.primitive as usize];
    let point = sample_point(prim, light.area, origin, u_point, mode)?;
    let pdf = chosen.pmf * point.pdf;
    (pdf.is_finite() && pdf > 0.0).then_some(LightSample {
        wi: point.wi,
        distance: point.distance,
        radiance: light.emission,
        pdf,
    })
}

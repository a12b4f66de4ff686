//! Next-event estimation among many area lights: choose one by the power CDF, or resample
//! one from `M` power-CDF (or uniform) candidates with resampled importance sampling (Talbot et al. 2005;
//! the initial-candidate stage of ReSTIR, Bitterli et al. 2020), using
//! [`vzorek::estimate::Reservoir`].
//!
//! RIS draws `M` candidates `xᵢ` (a light ∝ power or uniformly, a uniform point on it; density `p(xᵢ)` per
//! steradian at the shading point), weights each by `p̂(xᵢ)/p(xᵢ)` with the unshadowed
//! target `p̂(x) = L(f_r(ωo, ωi) · Le) · cos θi` (`L` = luminance), keeps one `Y` in a
//! reservoir and traces a single shadow ray to it, with the unbiased contribution weight
//! `W = Σw / (M · p̂(Y))`: the estimate is `f_r · Le · cos θi · V · W`. Candidates that face
//! away or lie below the horizon have target 0 and still count in `M` (RTXDI PR #42).
//!
//! MIS with BRDF sampling: RIS has no density to put into a heuristic, so both strategies
//! weight with the power heuristic over the *power-CDF* light density
//! (`integrator::area_light_pdf`, which a BRDF-sampled ray that hits a light evaluates too)
//! and the BRDF density. Those two weights sum to 1 at every direction, and RIS estimates
//! `∫ f · m` without bias for any weight `m` (the target's support contains the
//! integrand's), so the combination is unbiased; only its variance depends on the proxy.
//!
//! Random numbers: candidate 0 uses the vertex's own light-choice and light-point samples
//! (so `M = 1` is exactly the power-CDF estimator and keeps the QMC sampler's
//! stratification); candidate `m` rotates them by `m/M` and by `m` times the R2 offsets
//! (`stratified_candidate`: unbiased, see there), and the reservoir's `u`s come from a PCG32
//! seeded by the samples' bits, so every camera sample still draws the same sampler
//! dimensions.

use crate::geometry::{Ray, Shape};
use crate::integrator::{Shading, area_light_pdf};
use crate::world::{World, luminance};
use glam::{Vec2, Vec3};
use vzorek::estimate::{Reservoir, power_heuristic};
use vzorek::fixed::{from_f32, scale_to_range};
use vzorek::rng::Pcg32;
use vzorek::warp::{sample_uniform_sphere, sample_uniform_triangle};

/// How next-event estimation chooses among the area lights.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LightSelection {
    /// One light ∝ power (area × luminance of the emission), from the discrete CDF.
    #[default]
    Power,
    /// RIS over `candidates` power-CDF candidates with the `f_r · Le · cos` target.
    Ris {
        /// `M`, at least 1.
        candidates: u32,
    },
    /// RIS over `candidates` candidates chosen uniformly among the lights (pmf `1/N`), same
    /// target.
    RisUniform {
        /// `M`, at least 1.
        candidates: u32,
    },
}

/// Where RIS candidates come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CandidateSource {
    /// The power CDF.
    Power,
    /// Uniformly among the lights.
    Uniform,
}

impl LightSelection {
    /// `(M, source)` for the RIS selections, `None` for the power CDF.
    pub fn ris(self) -> Option<(u32, CandidateSource)> {
        match self {
            LightSelection::Power => None,
            LightSelection::Ris { candidates } => Some((candidates, CandidateSource::Power)),
            LightSelection::RisUniform { candidates } => {
                Some((candidates, CandidateSource::Uniform))
            }
        }
    }
}

/// A point on an area light seen from the shading point.
#[derive(Debug, Clone, Copy, Default)]
struct Candidate {
    light: u32,
    /// Unit direction toward the point.
    wi: Vec3,
    distance: f32,
    /// Cosine at the light between its normal and −wi (positive).
    cos_light: f32,
    radiance: Vec3,
}

/// A uniform point on light `index` by `u` and its density per steradian at `origin`,
/// given the light (`None` when the point faces away or coincides with `origin`).
fn candidate(world: &World, origin: Vec3, index: usize, u: Vec2) -> Option<(Candidate, f32)> {
    let light = &world.lights[index];
    let prim = &world.bvh.primitives()[light.primitive as usize];
    let point = match &prim.shape {
        Shape::Triangle(t) if t.parallelogram => t.point(u.x, u.y),
        Shape::Triangle(t) => {
            let b = sample_uniform_triangle(u);
            t.point(b.y, b.z)
        }
        Shape::Sphere(s) => s.center + sample_uniform_sphere(u) * s.radius,
    };
    let to_light = point - origin;
    let distance_squared = to_light.length_squared();
    let distance = distance_squared.sqrt();
    let wi = to_light / distance;
    let cos_light = -prim.normal_at(point).dot(wi);
    if !(cos_light > 0.0 && distance_squared > 0.0) {
        return None;
    }
    let pdf = distance_squared / (cos_light * light.area);
    pdf.is_finite().then_some((
        Candidate {
            light: index as u32,
            wi,
            distance,
            cos_light,
            radiance: light.emission,
        },
        pdf,
    ))
}

/// The unshadowed target `L(f_r · Le) · cos θi` (0 below the horizon).
fn target(at: &Shading<'_>, c: &Candidate) -> f32 {
    let cos_in = c.wi.dot(at.n);
    if cos_in <= 0.0 {
        return 0.0;
    }
    luminance(at.bsdf.eval(c.wi) * c.radiance) * cos_in
}

/// The `m`-th of `total` candidate samples: `(u + m/M) mod 1` for the light choice and
/// `(u + m·(α₁, α₂)) mod 1` for the point, with the R2 sequence's offsets
/// `α = (1/φ₂, 1/φ₂²)`, `φ₂` the plastic number (Roberts 2018). Each candidate is uniform
/// on its own whenever the vertex's samples are, which is all RIS needs: with weights
/// `wᵢ = p̂/p` and `W = Σw/(M p̂(Y))`, `E[f(Y) W] = (1/M) Σᵢ E[f(Xᵢ)/p(Xᵢ)]` depends only
/// on each candidate's marginal density, so correlated (stratified) candidates stay
/// unbiased and spread over the lights instead of clumping.
fn stratified_candidate(u_light: f32, u_point: Vec2, m: u32, total: u32) -> (f32, Vec2) {
    const ALPHA: Vec2 = Vec2::new(0.754_877_7, 0.569_840_3);
    let wrap = |x: f32| {
        let f = x - x.floor();
        if f < vzorek::ONE_MINUS_EPSILON {
            f
        } else {
            vzorek::ONE_MINUS_EPSILON
        }
    };
    let m_f = m as f32;
    (
        wrap(u_light + m_f / total as f32),
        Vec2::new(
            wrap(u_point.x + m_f * ALPHA.x),
            wrap(u_point.y + m_f * ALPHA.y),
        ),
    )
}

/// The PCG32 of the reservoir's `u`s, seeded by the vertex's light samples.
fn candidate_rng(u_light: u32, u_point: Vec2) -> Pcg32 {
    let seed = (u64::from(u_light) << 32) | u64::from(from_f32(u_point.x));
    Pcg32::new(seed, u64::from(from_f32(u_point.y)))
}

/// RIS next-event estimation on the area lights when the light table's choice for the
/// sampler's bits `u_light` is an area light (the environment branch is the integrator's):
/// `M` candidates, one shadow ray, MIS-weighted against the BRDF as the module docs say.
/// The area lights own the table's codes `[0, A)`, `A = 2³² − pmf_bits(environment)`, so
/// `u_light · 2³²/A` (in integers) is uniform on [0, 1) given that branch, and a power
/// candidate `u` maps to the code `⌊u · A⌋`, an area light with probability
/// `pmf_bits(i)/A`.
pub(crate) fn direct_light_ris(
    world: &World,
    at: &Shading<'_>,
    u_light: u32,
    u_point: Vec2,
    candidates: u32,
    source: CandidateSource,
) -> Vec3 {
    let Some(distribution) = &world.light_distribution else {
        return Vec3::ZERO;
    };
    let p_env = world.environment_probability;
    let area_codes = (1u64 << 32) - distribution.pmf_bits(world.environment_entry());
    let u_first =
        vzorek::fixed::to_f32((((u_light as u64) << 32) / area_codes).min(u32::MAX as u64) as u32);
    let mut rng = candidate_rng(u_light, u_point);
    let mut reservoir = Reservoir::new();
    let m_total = candidates.max(1);
    for m in 0..m_total {
        // Candidate m: the vertex's samples rotated by m/M (light choice, stratifying the
        // candidates over the power CDF) and by m times the R2 offsets (point on the light).
        let (u_choice, u_on_light) = stratified_candidate(u_first, u_point, m, m_total);
        let (index, pmf) = match source {
            CandidateSource::Power => {
                let code = ((from_f32(u_choice) as u64 * area_codes) >> 32) as u32;
                let index = distribution.sample_index_bits(code);
                let pmf = distribution.pmf_bits(index) as f64 / area_codes as f64;
                (index, pmf as f32)
            }
            CandidateSource::Uniform => {
                let n = world.lights.len() as u32;
                (
                    scale_to_range(from_f32(u_choice), n) as usize,
                    1.0 / n as f32,
                )
            }
        };
        let (c, weight) = match candidate(world, at.origin, index, u_on_light) {
            Some((c, pdf)) => (c, target(at, &c) / (pmf * pdf)),
            None => (Candidate::default(), 0.0),
        };
        reservoir.update(c, weight, rng.next_f32());
    }
    let Some(y) = reservoir.selected().copied() else {
        return Vec3::ZERO;
    };
    let w = reservoir.contribution_weight(target(at, &y));
    let cos_in = y.wi.dot(at.n);
    if w <= 0.0
        || cos_in <= 0.0
        || world
            .bvh
            .occluded(&Ray::new(at.origin, y.wi), 0.0, y.distance * (1.0 - 1e-4))
    {
        return Vec3::ZERO;
    }
    let light_pdf = area_light_pdf(world, y.light, y.distance, y.cos_light);
    let mis = power_heuristic(light_pdf, at.bsdf.pdf(y.wi, at.selection));
    at.bsdf.eval(y.wi) * y.radiance * (cos_in * w * mis / (1.0 - p_env))
}

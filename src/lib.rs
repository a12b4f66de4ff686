//! # vzorek
//!
//! A `#![no_std]`, allocation-free Monte Carlo and quasi-Monte Carlo sampling core for
//! renderers, game engines, WASM modules and embedded firmware.
//!
//! * **Fixed point is the native sample currency**: a sample in [0, 1) is a `u32` holding a
//!   0.32 fraction ([`fixed`]); radical inverses, scrambles and discrete CDFs are exact
//!   integer computations, and the `f32` view `(x >> 8) · 2⁻²⁴` is never 1.0.
//! * **Every sampling routine is a trio**: `sample_X(u)`, `pdf_X(x)` (in the measure the
//!   caller integrates against) and `invert_X(x)`, side by side in one file.
//! * **Total functions, typed errors**: constructors return [`Error`]; sampling calls accept
//!   every input (NaN → 0, out-of-range `u` clamped) and return finite values in their domain.
//! * **Bit-identical everywhere**: transcendental functions go through `libm`; no FMA, no
//!   platform intrinsics.
//!
//! ## Where each topic of Křivánek's notes lives
//!
//! The crate implements the techniques of J. Křivánek's lecture notes on variance reduction
//! in Monte Carlo image synthesis (*Metody snížení rozptylu*, PG III, NPGR010, Charles
//! University, 2011). Each topic, in the notes' order, and the item that implements it:
//!
//! | § | topic | item |
//! |---|---|---|
//! | 1 | importance sampling: divide by the density that was really sampled | [`estimate::importance_weight`], every `pdf_*` in [`warp`] |
//! | 1 | control variates, `∫f = ∫(f − g) + ∫g` | [`estimate::ControlVariate`] |
//! | 1 | plain Monte Carlo estimate, variance, standard error | [`estimate::monte_carlo`], [`estimate::RunningStats`] |
//! | 2 | stratified sampling (jittered strata, 1D and 2D) | [`stratify::jittered`], [`stratify::stratified_1d`], [`stratify::stratified_2d`], [`sampler::Stratified`], [`estimate::stratified`] |
//! | 2 | N-rooks / Latin hypercube | [`stratify::latin_hypercube`], [`sampler::LatinHypercube`] |
//! | 3 | star discrepancy `D*` (and L2-star, Warnock) | [`discrepancy::star_discrepancy_1d`], [`discrepancy::star_discrepancy_2d`], [`discrepancy::l2_star_discrepancy`] |
//! | 3 | radical inverse / van der Corput, exact in integers | [`qmc::radical_inverse`], [`qmc::radical_inverse_f32`], [`qmc::van_der_corput`], [`qmc::inverse_radical_inverse`] |
//! | 3 | Halton sequence | [`qmc::halton_f32`], [`qmc::halton`], [`sampler::Halton`] (pixel-indexed, scrambled) |
//! | 3 | Hammersley point set, padded Hammersley | [`qmc::hammersley_2d`], [`qmc::hammersley`], [`sampler::Hammersley`], [`stratify::shuffle`] |
//! | 3 | randomised QMC (scrambling) | [`qmc::radical_inverse_permuted`], [`qmc::radical_inverse_owen`], [`qmc::owen_scramble_base2`], [`qmc::cranley_patterson`], [`sampler::Sobol`] |
//! | 3 | one interface for all sample streams | [`sampler::Sampler`], [`sampler::SamplePattern`] |
//! | 4 | 1D discrete distribution, CDF + binary search | [`distribution::Discrete1D`] |
//! | 4 | 2D discrete: marginal row, conditional column | [`distribution::Discrete2D`] |
//! | 4 | environment map (sin θ weighting, pdf per steradian) | [`distribution::EnvMap`] |
//! | 4 | 1D / 2D continuous by inversion | [`continuous::CdfInversion`], [`distribution::PiecewiseConstant1D`], [`distribution::PiecewiseConstant2D`] |
//! | 4 | rejection sampling and its efficiency | [`continuous::RejectionSampler`], [`continuous::RejectionTally`] |
//! | 4 | disk: WRONG `r = u`, RIGHT `r = √u`, concentric | [`warp::sample_uniform_disk_polar`], [`warp::sample_uniform_disk_concentric`] |
//! | 4 | more warps (Dutré's compendium): hemisphere, sphere, cone, triangle | [`warp::sample_uniform_hemisphere`], [`warp::sample_uniform_sphere`], [`warp::sample_uniform_cone`], [`warp::sample_uniform_triangle`] |
//! | 5 | diffuse: cosine-weighted hemisphere, pdf `cos θ / π` | [`warp::sample_cosine_hemisphere`], [`warp::sample_cosine_hemisphere_polar`] (the notes' formula) |
//! | 5 | glossy: Phong lobe, pdf `(n+1)/(2π) cosⁿα` | [`warp::sample_phong_lobe`], [`warp::pdf_phong_lobe`] |
//! | 5 | frame with the normal (or ω_r) as z | [`frame::Frame`] |
//! | 5 | physically plausible Phong BRDF, `ρ_d + ρ_s ≤ 1` | [`brdf::Phong`], [`brdf::glossy_albedo`] |
//! | 5 | component selection by reflectance; the notes' `pdf × pd` read as Russian roulette | [`brdf::Selection::Reflectance`], [`brdf::Selection::ReflectanceWithAbsorption`] |
//! | 5 | component selection by value (as in Embree), a one-sample MIS estimate | [`brdf::Selection::Value`] |
//! | — | microfacets: GGX `D`, Smith `Λ`/`G1`/`G2`, visible normals (Heitz 2018, Dupuy & Benyoub 2023), bounded VNDF (Eto & Tokuyoshi 2023) | [`microfacet::Ggx`] |
//! | — | GGX rough conductor (Fresnel off, Schlick, complex IOR), bound to a shading point | [`brdf::RoughConductor`], [`brdf::Fresnel`] |
//! | — | light sampling by solid angle: spherical triangles (Arvo 1995) and rectangles (Ureña et al. 2013) | [`warp::sample_spherical_triangle`], [`warp::sample_spherical_rectangle`] |
//! | — | more 1D/2D densities: linear, bilinear, tent, exponential, normal (inverse CDF), logistic, smoothstep | [`warp::sample_linear`], [`warp::sample_bilinear`], [`warp::sample_tent`], [`warp::sample_exponential`], [`warp::sample_normal`], [`warp::sample_logistic`], [`warp::sample_smoothstep`] |
//! | — | media and guiding lobes: Henyey–Greenstein, von Mises–Fisher; spectral: visible wavelengths | [`warp::sample_henyey_greenstein`], [`warp::sample_von_mises_fisher`], [`warp::sample_visible_wavelength`] |
//! | — | smooth tabulated densities (piecewise linear, Mitsuba's `Marginal2D`) | [`distribution::PiecewiseLinear1D`], [`distribution::PiecewiseLinear2D`] |
//! | — | combining strategies: MIS balance and power heuristics | [`estimate::balance_heuristic`], [`estimate::power_heuristic`] |
//! | — | resampled importance sampling, weighted reservoirs (ReSTIR's building blocks) | [`estimate::Reservoir`], [`estimate::resampling`] |
//! | — | proving a sampler matches its pdf (χ² goodness of fit) | [`chi2::pearson_test`], `chi2::Chi2Test` (feature `alloc`) |
//! | — | random bits | [`rng::Pcg32`], [`rng::RandomBits`], [`fixed`] |
//!
//! Beyond the library, in the repository: the example path tracer (`examples/pathtracer`:
//! NEE on area lights and the environment, MIS with the power heuristic, Russian roulette,
//! every sampler, a convergence report), cross-target golden vectors (`examples/golden`,
//! `tests/golden/vectors.txt`, checked on wasm32 and Cortex-M by `.ci/targets.sh`), the
//! robustness checks (`fuzz/`, `tests/properties_*.rs`, `tests/regressions.rs`, `.ci/miri.sh`),
//! the C ABI (`capi/`: `vzorek.h`, `vzorek.hpp`, `.ci/capi.sh`), the browser playground
//! (`examples/web`) and the WGSL port (`gpu/`: the fixed-point core, the `Independent`,
//! `Sobol` and `ZSobol` samplers and the float warps).
//!
//! ## Where a new piece goes
//!
//! * a warp: its own file in `src/warp/`, as a `sample_`/`pdf_`/`invert_` trio, plus one
//!   entry in the test-side warp table `tests/support/warps.rs` (χ², round trips, ∫pdf and
//!   special floats walk it);
//! * a distribution: `src/distribution/`, on top of the fixed-point CDF table in `table.rs`,
//!   with its input and `from_table` checks in `validate.rs` (the module documentation of
//!   [`distribution`] lists what it implements);
//! * a sampler: `src/sampler/`, as a pure [`sampler::SamplePattern`] keyed by
//!   (pixel, index, dimension), with the stateful [`sampler::Sampler`] layer on top;
//! * a BRDF: `src/brdf/`, with `eval`, `sample`, `pdf` and an unbiasedness test against a
//!   quadrature of its albedo; bound to a shading point as [`brdf::RoughConductor::at`] is;
//! * a microfacet distribution: `src/microfacet/`, with the methods of [`microfacet::Ggx`].
//!
//! ## Features
//!
//! | feature | default | what it adds |
//! |---|---|---|
//! | `alloc` | off | `Vec`-backed distribution storage, the χ² harness |
//! | `std` | off | implies `alloc` |
//! | `rand_core` | off | `Pcg32: rand_core::Rng`; any `rand_core::Rng` as a bit source |
//! | `rand` | off | `rand::distr::Distribution` for the distributions and common warps (`distr`); implies `rand_core` |
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod brdf;
pub mod chi2;
pub mod continuous;
pub mod discrepancy;
#[cfg(feature = "rand")]
pub mod distr;
pub mod distribution;
pub mod error;
pub mod estimate;
pub mod fixed;
pub mod frame;
pub mod microfacet;
pub mod qmc;
pub mod rng;
pub mod sampler;
pub mod stratify;
pub mod warp;

pub use error::Error;
pub use fixed::ONE_MINUS_EPSILON;
/// The `glam` the crate's types come from (`Vec2`, `Vec3`, `UVec2`, …), version 0.34: a
/// renderer on another glam version sees the mismatch as a type error at the first call, and
/// can name these types as `vzorek::glam::Vec3`.
pub use glam;

/// The README's code blocks, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

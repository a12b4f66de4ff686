//! The test-side table of every `vzorek::warp` sample/pdf/invert trio (those of
//! `tests/spherical_warps.rs`, which take geometry rather than parameters, aside), walked by
//! `tests/warp_chi2.rs` (χ² goodness of fit), `tests/warp_round_trip.rs` (both round trips),
//! `tests/warp_pdf_integral.rs` (∫pdf = 1 by quadrature) and `tests/warp_special_floats.rs`
//! (special and arbitrary floats as `u`, as parameters and as points).
//!
//! A new warp is one entry of [`warps`]: its name, its parameter count, the trio (each a
//! function of the parameters `p` and the argument), the region its samples land in for given
//! parameters, and the parameter cases each check walks. Every check then covers it; a check
//! that cannot resolve a parameter value leaves it out of that check's list, and the entry
//! says why.
//!
//! Included by those files as `#[path = "support/warps.rs"] mod warps;`.
#![allow(dead_code)]

use core::f64::consts::TAU;

use glam::{Vec2, Vec3};
use vzorek::chi2::{Chi2Report, Chi2Test, Disk, Domain, SphericalZone, Triangle, UnitSquare};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

/// Parameters of one case of a warp (as many as [`Warp::arity`]).
pub type Params = Vec<f32>;

/// Points of a region from `(a, b) ∈ [0, 1]²`, for parameters `p`.
pub type PointsAt<P> = fn(&[f32], f64, f64) -> P;

/// A sample/pdf/invert trio from `U` (the uniform argument: `f32` or `Vec2`) to points `P`.
pub struct Trio<U, P> {
    pub sample: fn(&[f32], U) -> P,
    pub pdf: fn(&[f32], P) -> f32,
    pub invert: fn(&[f32], P) -> U,
    /// For `sample(invert(x)) ≈ x`: a point of the region from `(a, b) ∈ [10⁻⁴, 1 − 10⁻⁴]²`,
    /// kept where the warp is reproducible to the round trip's tolerance; `None`: the check
    /// `invert(sample(u)) ≈ u` alone (the 1D warps are monotone, so it implies the other).
    pub points: Option<PointsAt<P>>,
}

/// A warp's trio by the shape of its argument and result.
pub enum Map {
    /// `f32 → f32`.
    Line(Trio<f32, f32>),
    /// `Vec2 → Vec2`: the disk and the unit square.
    Plane(Trio<Vec2, Vec2>),
    /// `Vec2 → Vec3`: directions, and barycentric coordinates.
    Space(Trio<Vec2, Vec3>),
}

/// Where a warp's samples land (and what the χ² histogram covers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Region {
    /// `[lo, hi]`: the support, or for unbounded densities an interval holding every sample
    /// a `u ∈ [2⁻²⁴, 1 − 2⁻²⁴]` gives.
    Interval(f32, f32),
    /// `[0, 1)²`.
    UnitSquare,
    /// The unit disk.
    Disk,
    /// Barycentric coordinates `(b₀, b₁, b₂)`, each ≥ 0, summing to 1.
    Triangle,
    /// Unit directions with `z ≥ cos_min` (−1: the sphere, 0: the hemisphere), gridded in `z`.
    Zone(f32),
    /// Unit directions with `1 − z ≤ h`, gridded in `(1 − z)/h` computed as
    /// `(x² + y²)/(1 + z)` in `f64`: equal solid angles however small the cap.
    Cap(f64),
}

/// Which `u` the round trip `invert(sample(u)) ≈ u` skips (where the warp is not one-to-one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Seam {
    /// `u` within `10⁻⁴` of the square's edges (the azimuth seam, the poles, the `2⁻²⁴` floor).
    Edges,
    /// `u` within `10⁻⁴` (max norm) of the centre: a concentric map's single point.
    Centre,
    /// None: the map is one-to-one everywhere.
    None,
}

/// One warp: the row of the table.
pub struct Warp {
    pub name: &'static str,
    /// How many parameters each case holds.
    pub arity: usize,
    pub map: Map,
    /// The region of the samples for parameters `p`.
    pub region: fn(&[f32]) -> Region,
    pub seam: Seam,
    /// `Chi2Test::subdivisions` (sub-cells per cell side for the pdf's integral).
    pub subdivisions: usize,
    /// The parameter cases of the χ² test, the round trips, and the pdf integral.
    pub chi2: Vec<Params>,
    pub round_trip: Vec<Params>,
    pub integral: Vec<Params>,
}

impl Warp {
    fn new(name: &'static str, arity: usize, map: Map, region: fn(&[f32]) -> Region) -> Warp {
        // A warp without parameters has one case, in every check.
        let once = if arity == 0 { vec![vec![]] } else { vec![] };
        Warp {
            name,
            arity,
            map,
            region,
            seam: Seam::Edges,
            subdivisions: 1,
            chi2: once.clone(),
            round_trip: once.clone(),
            integral: once,
        }
    }
    fn cases<const N: usize>(&self, cases: &[[f32; N]]) -> Vec<Params> {
        assert_eq!(N, self.arity, "{}: cases of the wrong arity", self.name);
        cases.iter().map(|c| c.to_vec()).collect()
    }
    fn chi2<const N: usize>(mut self, cases: &[[f32; N]]) -> Warp {
        self.chi2 = self.cases(cases);
        self
    }
    fn round_trip<const N: usize>(mut self, cases: &[[f32; N]]) -> Warp {
        self.round_trip = self.cases(cases);
        self
    }
    fn integral<const N: usize>(mut self, cases: &[[f32; N]]) -> Warp {
        self.integral = self.cases(cases);
        self
    }
    fn seam(mut self, seam: Seam) -> Warp {
        self.seam = seam;
        self
    }
    fn subdivisions(mut self, subdivisions: usize) -> Warp {
        self.subdivisions = subdivisions;
        self
    }
    /// `name` with the parameters, for messages.
    pub fn label(&self, p: &[f32]) -> String {
        if p.is_empty() {
            self.name.to_string()
        } else {
            format!("{} {p:?}", self.name)
        }
    }
    /// Every valid case of any check (for the special-`u` sweep).
    pub fn valid_cases(&self) -> Vec<Params> {
        let mut all: Vec<Params> = Vec::new();
        for p in self
            .chi2
            .iter()
            .chain(&self.round_trip)
            .chain(&self.integral)
        {
            if !all
                .iter()
                .any(|q| q.iter().zip(p).all(|(a, b)| a.to_bits() == b.to_bits()))
            {
                all.push(p.clone());
            }
        }
        all
    }
}

fn line(
    name: &'static str,
    arity: usize,
    sample: fn(&[f32], f32) -> f32,
    pdf: fn(&[f32], f32) -> f32,
    invert: fn(&[f32], f32) -> f32,
    region: fn(&[f32]) -> Region,
) -> Warp {
    let trio = Trio {
        sample,
        pdf,
        invert,
        points: None,
    };
    Warp::new(name, arity, Map::Line(trio), region)
}

fn plane(
    name: &'static str,
    arity: usize,
    trio: Trio<Vec2, Vec2>,
    region: fn(&[f32]) -> Region,
) -> Warp {
    Warp::new(name, arity, Map::Plane(trio), region)
}

fn space(
    name: &'static str,
    arity: usize,
    trio: Trio<Vec2, Vec3>,
    region: fn(&[f32]) -> Region,
) -> Warp {
    Warp::new(name, arity, Map::Space(trio), region)
}

/// A direction with `cos θ = z` and azimuth `2π t`, built in `f64`.
pub fn direction(z: f64, t: f64) -> Vec3 {
    let r = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
    let (sin, cos) = (TAU * t).sin_cos();
    Vec3::new((r * cos) as f32, (r * sin) as f32, z as f32)
}

/// A disk point of radius `√a` and azimuth `2π b` (uniform in area).
fn disk_point(_: &[f32], a: f64, b: f64) -> Vec2 {
    let (r, (sin, cos)) = (a.sqrt(), (TAU * b).sin_cos());
    Vec2::new((r * cos) as f32, (r * sin) as f32)
}

/// A direction of the upper hemisphere from `z = 10⁻³` (the polar cosine map never returns
/// `z < 2⁻¹²`, its zero-pdf guard).
fn hemisphere_point(_: &[f32], a: f64, b: f64) -> Vec3 {
    direction(1e-3 + (1.0 - 1e-3) * a, b)
}

/// Parameter-free warps' `Fn(&[f32], …)` shape.
macro_rules! fixed {
    ($f:path) => {
        |_: &[f32], x| $f(x)
    };
}

/// The exact cap height `2 sin²(θ/2)` of a half-angle in degrees, in `f64`.
pub fn exact_cap_height(degrees: f64) -> f64 {
    let half = (degrees.to_radians() / 2.0).sin();
    2.0 * half * half
}

/// The half-angles (degrees) of the small caps the χ² test covers: 10⁻⁴°, 0.02°, 0.05° and
/// the Sun's 0.267°.
pub const SMALL_CAP_DEGREES: [f64; 4] = [1e-4, 0.02, 0.05, 0.267];

/// The table.
pub fn warps() -> Vec<Warp> {
    let cap_heights: Vec<[f32; 1]> = SMALL_CAP_DEGREES
        .iter()
        .map(|&d| [cap_height_from_angle((d as f32).to_radians())])
        .collect();
    vec![
        // ---- The plane and the triangle. ----
        plane(
            "polar disk",
            0,
            Trio {
                sample: fixed!(sample_uniform_disk_polar),
                pdf: fixed!(pdf_uniform_disk),
                invert: fixed!(invert_uniform_disk_polar),
                points: Some(disk_point),
            },
            |_| Region::Disk,
        ),
        plane(
            "concentric disk",
            0,
            Trio {
                sample: fixed!(sample_uniform_disk_concentric),
                pdf: fixed!(pdf_uniform_disk),
                invert: fixed!(invert_uniform_disk_concentric),
                points: Some(disk_point),
            },
            |_| Region::Disk,
        )
        .seam(Seam::Centre),
        space(
            "triangle",
            0,
            Trio {
                sample: fixed!(sample_uniform_triangle),
                pdf: fixed!(pdf_uniform_triangle),
                invert: fixed!(invert_uniform_triangle),
                points: Some(|_, a, b| {
                    let (b0, b1) = (1.0 - a.sqrt(), b * a.sqrt());
                    Vec3::new(b0 as f32, b1 as f32, (1.0 - b0 - b1) as f32)
                }),
            },
            |_| Region::Triangle,
        )
        .seam(Seam::None),
        plane(
            "bilinear",
            4,
            Trio {
                sample: |p, u| sample_bilinear([p[0], p[1], p[2], p[3]], u),
                pdf: |p, x| pdf_bilinear([p[0], p[1], p[2], p[3]], x),
                invert: |p, x| invert_bilinear([p[0], p[1], p[2], p[3]], x),
                points: None,
            },
            |_| Region::UnitSquare,
        )
        .chi2(&[
            [1.0, 2.0, 3.0, 4.0],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 5.0, 5.0, 0.0],
        ])
        .round_trip(&[
            [1.0, 2.0, 3.0, 4.0],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ])
        .integral(&[[1.0, 2.0, 3.0, 4.0], [0.0, 0.0, 0.0, 1.0], [0.0; 4]]),
        // ---- Directions. ----
        space(
            "uniform hemisphere",
            0,
            Trio {
                sample: fixed!(sample_uniform_hemisphere),
                pdf: fixed!(pdf_uniform_hemisphere),
                invert: fixed!(invert_uniform_hemisphere),
                points: Some(hemisphere_point),
            },
            |_| Region::Zone(0.0),
        ),
        space(
            "cosine hemisphere (concentric lift)",
            0,
            Trio {
                sample: fixed!(sample_cosine_hemisphere),
                pdf: fixed!(pdf_cosine_hemisphere),
                invert: fixed!(invert_cosine_hemisphere),
                // The concentric lift reaches the horizon at u → 0 and u → 1 along the
                // square's edges, where an f32 u is spaced 2⁻²⁴ apart, so 1 − r moves in
                // steps of ~2⁻²³ and z = √(2(1 − r)) in steps of ~2⁻²³/z: a grazing z is
                // reproducible to 1e-5 only for z ≳ 0.02. Points start at z = 0.05 (the polar
                // variant is coarse at the pole instead).
                points: Some(|_, a, b| direction(0.05 + 0.95 * a, b)),
            },
            |_| Region::Zone(0.0),
        )
        .seam(Seam::Centre),
        space(
            "cosine hemisphere (polar: φ = 2πu₂, cos θ = √u₁)",
            0,
            Trio {
                sample: fixed!(sample_cosine_hemisphere_polar),
                pdf: fixed!(pdf_cosine_hemisphere),
                invert: fixed!(invert_cosine_hemisphere_polar),
                points: Some(hemisphere_point),
            },
            |_| Region::Zone(0.0),
        ),
        space(
            "uniform sphere",
            0,
            Trio {
                sample: fixed!(sample_uniform_sphere),
                pdf: fixed!(pdf_uniform_sphere),
                invert: fixed!(invert_uniform_sphere),
                points: Some(|_, a, b| direction(2.0 * a - 1.0, b)),
            },
            |_| Region::Zone(-1.0),
        ),
        space(
            "Phong lobe (exponent n)",
            1,
            Trio {
                sample: |p, u| sample_phong_lobe(u, p[0]),
                pdf: |p, w| pdf_phong_lobe(w, p[0]),
                invert: |p, w| invert_phong_lobe(w, p[0]),
                // Directions of the lobe's image: cos α = a^{1/(n+1)}.
                points: Some(|p, a, b| direction(a.powf(1.0 / (p[0] as f64 + 1.0)), b)),
            },
            // Sharp lobes are histogrammed over a cap that holds all but ~e⁻⁵⁰ of their mass
            // (and every sample: 1 − z ≤ ln(2²⁴)/(n + 1)).
            |p| {
                Region::Zone(match p[0] {
                    n if n < 100.0 => 0.0,
                    n if n < 1e3 => 0.5,
                    n if n < 1e4 => 0.95,
                    n if n < 1e6 => 0.995,
                    _ => 0.999_95,
                })
            },
        )
        .chi2(&[[0.0], [1.0], [10.0], [100.0], [1e3], [1e4], [1e6]])
        .round_trip(&[[0.0], [1.0], [10.0], [100.0], [1e3], [1e4], [1e6]])
        .integral(&[[0.0], [1.0], [10.0], [100.0], [1e3], [1e4], [1e5], [1e6]]),
        space(
            "uniform cone (cos θ_max)",
            1,
            Trio {
                sample: |p, u| sample_uniform_cone(u, p[0]),
                pdf: |p, w| pdf_uniform_cone(w, p[0]),
                invert: |p, w| invert_uniform_cone(w, p[0]),
                points: Some(|p, a, b| direction(p[0] as f64 + a * (1.0 - p[0] as f64), b)),
            },
            |p| Region::Zone(p[0]),
        )
        .chi2(&[[-1.0], [0.0], [0.3], [0.99], [0.999_9]])
        .round_trip(&[[-1.0], [0.0], [0.5], [0.99], [0.999_9]])
        .integral(&[[-1.0], [-0.5], [0.0], [0.5], [0.9], [0.99], [0.999_9]]),
        {
            let mut cap = space(
                "uniform cap (height h = 1 − cos θ_max)",
                1,
                Trio {
                    sample: |p, u| sample_uniform_cap(u, p[0]),
                    pdf: |p, w| pdf_uniform_cap(w, p[0]),
                    invert: |p, w| invert_uniform_cap(w, p[0]),
                    // Caps down to 10⁻¹² have no f32 grid of directions to start from.
                    points: None,
                },
                |p| Region::Cap(p[0] as f64),
            )
            // ∫pdf: the small caps are below the quadrature's resolution near the pole.
            .round_trip(&[[1.5e-12], [1e-7], [4e-5], [0.3], [2.0]])
            .integral(&[[0.3], [1.0], [2.0]]);
            cap.chi2 = cap_heights.iter().map(|h| h.to_vec()).collect();
            cap
        },
        space(
            "Henyey–Greenstein (g)",
            1,
            Trio {
                sample: |p, u| sample_henyey_greenstein(p[0], u),
                pdf: |p, w| pdf_henyey_greenstein(p[0], w.z),
                invert: |p, w| invert_henyey_greenstein(p[0], w),
                points: None,
            },
            // HG has no cap that holds its mass (its tails are heavy), so every run is over
            // the whole sphere, whose cells are uniform in z; the peak of width ~(1 − |g|)²
            // in z is integrated with 8 × 8 sub-cells per cell. Sharper lobes (|g| → 1) are
            // covered by the pdf integral and the round trips only.
            |_| Region::Zone(-1.0),
        )
        .subdivisions(8)
        .chi2(&[[0.0], [0.3], [-0.5], [0.9], [-0.9], [0.0005]])
        .round_trip(&[[0.0], [0.5], [-0.7], [0.99], [-0.999], [1.0e-5]])
        .integral(&[
            [0.0],
            [0.5],
            [-0.5],
            [0.9],
            [-0.9],
            [0.99],
            [0.999],
            [1.0e-4],
        ]),
        space(
            "von Mises–Fisher (κ)",
            1,
            Trio {
                sample: |p, u| sample_von_mises_fisher(p[0], u),
                pdf: |p, w| pdf_von_mises_fisher(p[0], w),
                invert: |p, w| invert_von_mises_fisher(p[0], w),
                points: None,
            },
            // Sharp lobes over caps holding all but e⁻⁴⁰ of their mass: 1 − cos θ_max = 40/κ.
            // Beyond κ ~ 10⁵ a histogram in z cannot resolve the lobe: tests/warp_chi2.rs
            // tests κ(1 − cos θ) instead.
            |p| Region::Zone(if p[0] > 10.0 { 1.0 - 40.0 / p[0] } else { -1.0 }),
        )
        .chi2(&[[0.0], [1.0e-7], [1.0], [10.0], [1.0e4]])
        .round_trip(&[[0.0], [1.0e-12], [1.0], [30.0], [1.0e4], [1.0e8]])
        .integral(&[[0.0], [1.0e-10], [1.0], [10.0], [1.0e3], [1.0e5], [1.0e6]]),
        // ---- The line. ----
        line(
            "linear (a, b)",
            2,
            |p, u| sample_linear(p[0], p[1], u),
            |p, x| pdf_linear(p[0], p[1], x),
            |p, x| invert_linear(p[0], p[1], x),
            |_| Region::Interval(0.0, 1.0),
        )
        .chi2(&[[1.0, 3.0], [3.0, 1.0], [0.0, 1.0], [2.0, 2.0]])
        .round_trip(&[[1.0, 3.0], [3.0, 1.0], [0.0, 1.0], [1.0, 0.0], [5.0, 5.0]])
        .integral(&[[1.0, 3.0], [0.0, 1.0], [7.0, 0.0], [f32::NAN, -1.0]]),
        line(
            "tent (radius)",
            1,
            |p, u| sample_tent(p[0], u),
            |p, x| pdf_tent(p[0], x),
            |p, x| invert_tent(p[0], x),
            |p| Region::Interval(-p[0], p[0]),
        )
        .chi2(&[[1.0], [0.25], [40.0]])
        .round_trip(&[[1.0], [1.0e-3], [1.0e6]])
        .integral(&[[1.0], [1.0e-3], [300.0]]),
        line(
            "exponential (rate)",
            1,
            |p, u| sample_exponential(p[0], u),
            |p, x| pdf_exponential(p[0], x),
            |p, x| invert_exponential(p[0], x),
            // ln 2²⁴ ≈ 16.6 < 17.
            |p| Region::Interval(0.0, 17.0 / p[0]),
        )
        .chi2(&[[1.0], [0.01], [250.0]])
        .round_trip(&[[1.0], [1.0e-20], [1.0e20]])
        .integral(&[[1.0], [0.02], [40.0]]),
        line(
            "trimmed exponential (rate, x_max)",
            2,
            |p, u| sample_trimmed_exponential(p[0], p[1], u),
            |p, x| pdf_trimmed_exponential(p[0], p[1], x),
            |p, x| invert_trimmed_exponential(p[0], p[1], x),
            |p| Region::Interval(0.0, p[1]),
        )
        .chi2(&[[1.0, 2.0], [3.0, 0.01], [0.5, 30.0], [-1.0, 1.0]])
        .round_trip(&[[1.0, 2.0], [1.0e-20, 3.0], [50.0, 1.0], [1.0, 1.0e-6]])
        .integral(&[[1.0, 1.5], [0.02, 75.0], [40.0, 0.0375]]),
        line(
            "normal (mean, σ)",
            2,
            |p, u| sample_normal(p[0], p[1], u),
            |p, x| pdf_normal(p[0], p[1], x),
            |p, x| invert_normal(p[0], p[1], x),
            // u ∈ [2⁻²⁴, 1 − 2⁻²⁴] reaches 5.33 σ.
            |p| Region::Interval(p[0] - 5.4 * p[1], p[0] + 5.4 * p[1]),
        )
        .chi2(&[[0.0, 1.0], [3.0, 0.2], [-100.0, 15.0]])
        .round_trip(&[[0.0, 1.0], [0.5, 0.01], [-3.0, 1.0e6]])
        .integral(&[[0.0, 1.0], [5.0, 0.1], [-2.0, 30.0]]),
        line(
            "logistic (scale)",
            1,
            |p, u| sample_logistic(p[0], u),
            |p, x| pdf_logistic(p[0], x),
            |p, x| invert_logistic(p[0], x),
            |p| Region::Interval(-17.0 * p[0], 17.0 * p[0]),
        )
        .chi2(&[[1.0], [0.05]])
        .round_trip(&[[1.0], [1.0e-10], [1.0e10]])
        .integral(&[[1.0], [0.01]]),
        line(
            "trimmed logistic (scale, a, b)",
            3,
            |p, u| sample_trimmed_logistic(p[0], p[1], p[2], u),
            |p, x| pdf_trimmed_logistic(p[0], p[1], p[2], x),
            |p, x| invert_trimmed_logistic(p[0], p[1], p[2], x),
            |p| Region::Interval(p[1], p[2]),
        )
        // Wide, mirrored, narrow, and far-tail (beyond 40 scales) intervals.
        .chi2(&[
            [0.5, -1.0, 2.0],
            [0.5, 1.0, 3.0],
            [1.0, -0.3, 0.2],
            [1.0, 2.0, 2.5],
            [1.0, 100.0, 103.0],
            [1.0, -250.0, -249.5],
        ])
        .round_trip(&[
            [0.5, -1.0, 2.0],
            [0.5, 1.0, 3.0],
            [1.0, -0.3, 0.2],
            [1.0, 100.0, 103.0],
            [1.0, -45.0, -44.0],
            [1.0, f32::NEG_INFINITY, f32::INFINITY],
        ])
        .integral(&[[0.5, -1.0, 2.0], [1.0, 0.1, 0.2], [1.0, 60.0, 62.0]]),
        line(
            "smoothstep (a, b)",
            2,
            |p, u| sample_smoothstep(p[0], p[1], u),
            |p, x| pdf_smoothstep(p[0], p[1], x),
            |p, x| invert_smoothstep(p[0], p[1], x),
            |p| Region::Interval(p[0].min(p[1]), p[0].max(p[1])),
        )
        .chi2(&[[0.0, 1.0], [-3.0, 5.0], [5.0, -3.0]])
        .round_trip(&[[0.0, 1.0], [-3.0, 5.0], [100.0, 110.0]])
        .integral(&[[0.0, 1.0], [-10.0, 10.0], [3.0, 2.0]]),
        line(
            "visible wavelengths",
            0,
            fixed!(sample_visible_wavelength),
            fixed!(pdf_visible_wavelength),
            fixed!(invert_visible_wavelength),
            |_| Region::Interval(360.0, 830.0),
        ),
    ]
}

/// The number of χ² runs the table holds (the Šidák count of `tests/warp_chi2.rs`, with
/// that file's own runs).
pub fn chi2_runs() -> usize {
    warps().iter().map(|w| w.chi2.len()).sum()
}

/// A direction region of the χ² harness: the sphere, the hemisphere or a cap in `z`.
pub fn zone(cos_min: f32) -> SphericalZone {
    if cos_min == -1.0 {
        SphericalZone::sphere()
    } else if cos_min == 0.0 {
        SphericalZone::hemisphere()
    } else {
        SphericalZone::cap(cos_min).unwrap()
    }
}

/// [`Region::Cap`] as a χ² domain.
pub struct SmallCap {
    pub height: f64,
}

impl SmallCap {
    /// `(1 − z)/h` and the azimuth fraction of a unit `w`, in `f64`.
    fn coordinates(&self, w: Vec3) -> Option<(f64, f64)> {
        let (x, y, z) = (w.x as f64, w.y as f64, w.z as f64);
        let length = (x * x + y * y + z * z).sqrt();
        if length.is_nan() || (length - 1.0).abs() > 1e-5 {
            return None;
        }
        let z = z / length;
        let one_minus_z = if z > 0.0 {
            (x * x + y * y) / (length * length) / (1.0 + z)
        } else {
            1.0 - z
        };
        let s = one_minus_z / self.height;
        if s.is_nan() || s > 1.0 + 1e-5 {
            return None;
        }
        let t = y.atan2(x) / TAU;
        Some((s.min(1.0), if t < 0.0 { (t + 1.0).min(1.0) } else { t }))
    }
}

impl Domain for SmallCap {
    type Point = Vec3;
    fn resolution(&self) -> (usize, usize) {
        (51, 101)
    }
    fn locate(&self, w: Vec3) -> Option<(f64, f64)> {
        self.coordinates(w)
    }
    fn point_at(&self, s: f64, t: f64) -> (Vec3, f64) {
        let a = s * self.height; // 1 − cos θ
        let r = (a * (2.0 - a)).max(0.0).sqrt();
        let (sin, cos) = (TAU * t).sin_cos();
        let w = Vec3::new((r * cos) as f32, (r * sin) as f32, (1.0 - a) as f32);
        (w, TAU * self.height)
    }
}

fn uniform_2d(rng: &mut Pcg32) -> Vec2 {
    Vec2::new(rng.next_f32(), rng.next_f32())
}

/// The χ² run of `warp` at parameters `p` under `protocol`, over `region(p)`.
pub fn chi2_run(warp: &Warp, p: &[f32], protocol: Chi2Test) -> Chi2Report {
    let protocol = Chi2Test {
        subdivisions: warp.subdivisions,
        ..protocol
    };
    let region = (warp.region)(p);
    match (&warp.map, region) {
        (Map::Line(t), Region::Interval(lo, hi)) => protocol.run(
            &vzorek::chi2::Interval::new(lo, hi, 101).unwrap(),
            |rng| (t.sample)(p, rng.next_f32()),
            |x| (t.pdf)(p, x),
        ),
        (Map::Plane(t), Region::Disk) => protocol.run(
            &Disk::new(101, 101).unwrap(),
            |rng| (t.sample)(p, uniform_2d(rng)),
            |x| (t.pdf)(p, x),
        ),
        (Map::Plane(t), Region::UnitSquare) => protocol.run(
            &UnitSquare::new(101, 101).unwrap(),
            |rng| (t.sample)(p, uniform_2d(rng)),
            |x| (t.pdf)(p, x),
        ),
        (Map::Space(t), Region::Triangle) => protocol.run(
            &Triangle::new(101, 101).unwrap(),
            |rng| (t.sample)(p, uniform_2d(rng)),
            |x| (t.pdf)(p, x),
        ),
        (Map::Space(t), Region::Zone(cos_min)) => protocol.run(
            &zone(cos_min),
            |rng| (t.sample)(p, uniform_2d(rng)),
            |x| (t.pdf)(p, x),
        ),
        (Map::Space(t), Region::Cap(height)) => protocol.run(
            &SmallCap { height },
            |rng| (t.sample)(p, uniform_2d(rng)),
            |x| (t.pdf)(p, x),
        ),
        (_, region) => panic!("{}: region {region:?} does not fit its map", warp.name),
    }
}

/// Whether `x` lies in an interval region (closed).
pub fn interval_contains(region: Region, x: f32) -> bool {
    match region {
        Region::Interval(lo, hi) => x.is_finite() && lo <= x && x <= hi,
        other => panic!("{other:?} is not an interval"),
    }
}

/// Whether a plane point lies in its region.
pub fn plane_contains(region: Region, p: Vec2) -> bool {
    match region {
        Region::Disk => p.is_finite() && p.length_squared() <= 1.0,
        Region::UnitSquare => (0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y),
        other => panic!("{other:?} is not a plane region"),
    }
}

/// Whether barycentrics or a direction lie in their region (directions unit to 2·10⁻⁶).
pub fn space_contains(region: Region, w: Vec3) -> bool {
    match region {
        Region::Triangle => {
            w.is_finite() && w.min_element() >= 0.0 && (w.element_sum() - 1.0).abs() < 1e-6
        }
        Region::Zone(cos_min) => {
            w.is_finite() && (w.length() - 1.0).abs() < 2e-6 && w.z >= cos_min.min(1.0)
        }
        Region::Cap(height) => {
            w.is_finite()
                && (w.length() - 1.0).abs() < 2e-6
                && SmallCap { height }.coordinates(w).is_some()
        }
        other => panic!("{other:?} is not a region of Vec3s"),
    }
}

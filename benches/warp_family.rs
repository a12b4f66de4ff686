//! ns per sample of the analytic warp family, one criterion group per family, each against a
//! port of PBRT-v4's formula (`util/sampling.h`, `util/math.h`) written here, and the normal
//! and exponential against `rand_distr`'s `Normal` and `Exp` (which draw from an RNG and do
//! not invert: `Normal` is the Ziggurat, `Exp` too).
//!
//! Two ports of each PBRT formula: with `std` math (what PBRT compiles to on this machine:
//! glibc's `logf`, `expf`, …, which differ in the last bit between platforms) and with the
//! `libm` crate (vzorek's bit-identical choice), so the ratio of the formulas and the cost of
//! bit-identity can be read apart.
//!
//! Run: `taskset -c 1 cargo bench --bench warp_family -- --warm-up-time 1 --measurement-time 2`
//!
//! Instruction counts: with `WARP_FAMILY_INSTRUCTION_CASE=<group>/<case>` set, the binary
//! skips criterion and runs that case over `COUNT_POINTS` inputs, so that
//! `valgrind --tool=callgrind` of a case minus the case `baseline` is the cost of
//! `COUNT_POINTS` samples; `WARP_FAMILY_INSTRUCTION_CASE=list` prints the names.

// The ports keep pbrt's constants as pbrt writes them.
#![allow(clippy::excessive_precision)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group};
use glam::{Vec2, Vec3};
use rand::rngs::SmallRng;
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, Exp, Normal};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

/// Samples per criterion iteration; ns per sample = time / BATCH.
const BATCH: usize = 16_384;
/// Inputs per instruction-count run.
const COUNT_POINTS: usize = 1 << 16;

const ONE_MINUS_EPSILON: f32 = vzorek::ONE_MINUS_EPSILON;

/// PBRT-v4's formulas, ported. `M` is the maths: `Std` or `Libm`.
mod pbrt {
    use super::ONE_MINUS_EPSILON;
    use glam::{Vec2, Vec3};

    pub trait Maths {
        fn sqrt(x: f32) -> f32;
        fn ln(x: f32) -> f32;
        fn exp(x: f32) -> f32;
        fn atanh(x: f32) -> f32;
        fn sin_cos(x: f32) -> (f32, f32);
    }
    pub struct Std;
    pub struct Libm;
    impl Maths for Std {
        fn sqrt(x: f32) -> f32 {
            x.sqrt()
        }
        fn ln(x: f32) -> f32 {
            x.ln()
        }
        fn exp(x: f32) -> f32 {
            x.exp()
        }
        fn atanh(x: f32) -> f32 {
            x.atanh()
        }
        fn sin_cos(x: f32) -> (f32, f32) {
            x.sin_cos()
        }
    }
    impl Maths for Libm {
        fn sqrt(x: f32) -> f32 {
            libm::sqrtf(x)
        }
        fn ln(x: f32) -> f32 {
            libm::logf(x)
        }
        fn exp(x: f32) -> f32 {
            libm::expf(x)
        }
        fn atanh(x: f32) -> f32 {
            libm::atanhf(x)
        }
        fn sin_cos(x: f32) -> (f32, f32) {
            libm::sincosf(x)
        }
    }

    fn lerp(t: f32, a: f32, b: f32) -> f32 {
        (1.0 - t) * a + t * b
    }

    /// `SampleLinear`.
    pub fn linear<M: Maths>(u: f32, a: f32, b: f32) -> f32 {
        if u == 0.0 && a == 0.0 {
            return 0.0;
        }
        let x = u * (a + b) / (a + M::sqrt(lerp(u, a * a, b * b)));
        x.min(ONE_MINUS_EPSILON)
    }

    /// `SampleBilinear`.
    pub fn bilinear<M: Maths>(u: Vec2, w: [f32; 4]) -> Vec2 {
        let y = linear::<M>(u.y, w[0] + w[1], w[2] + w[3]);
        let x = linear::<M>(u.x, lerp(y, w[0], w[2]), lerp(y, w[1], w[3]));
        Vec2::new(x, y)
    }

    /// `SampleTent`, with `SampleDiscrete({½, ½}, u, nullptr, &u)` inlined.
    pub fn tent<M: Maths>(u: f32, r: f32) -> f32 {
        if u < 0.5 {
            let u = (u / 0.5).min(ONE_MINUS_EPSILON);
            -r + r * linear::<M>(u, 0.0, 1.0)
        } else {
            let u = ((u - 0.5) / 0.5).min(ONE_MINUS_EPSILON);
            r * linear::<M>(u, 1.0, 0.0)
        }
    }

    /// `SampleExponential`.
    pub fn exponential<M: Maths>(u: f32, a: f32) -> f32 {
        -M::ln(1.0 - u) / a
    }

    /// `SampleTrimmedExponential`.
    pub fn trimmed_exponential<M: Maths>(u: f32, c: f32, x_max: f32) -> f32 {
        M::ln(1.0 - u * (1.0 - M::exp(-c * x_max))) / -c
    }

    /// `ErfInv` (pbrt-v4 `util/math.h`, the CPU path; `FMA` written as multiply-add).
    pub fn erf_inv<M: Maths>(a: f32) -> f32 {
        let t = M::ln((1.0 - a * a).max(f32::MIN_POSITIVE));
        let p = if t.abs() > 6.125 {
            let mut p = 3.03697567e-10;
            p = p * t + 2.93243101e-8;
            p = p * t + 1.22150334e-6;
            p = p * t + 2.84108955e-5;
            p = p * t + 3.93552968e-4;
            p = p * t + 3.02698812e-3;
            p = p * t + 4.83185798e-3;
            p = p * t - 2.64646143e-1;
            p * t + 8.40016484e-1
        } else {
            let mut p = 5.43877832e-9;
            p = p * t + 1.43286059e-7;
            p = p * t + 1.22775396e-6;
            p = p * t + 1.12962631e-7;
            p = p * t - 5.61531961e-5;
            p = p * t - 1.47697705e-4;
            p = p * t + 2.31468701e-3;
            p = p * t + 1.15392562e-2;
            p = p * t - 2.32015476e-1;
            p * t + 8.86226892e-1
        };
        a * p
    }

    /// `SampleNormal`.
    pub fn normal<M: Maths>(u: f32, mu: f32, sigma: f32) -> f32 {
        mu + core::f32::consts::SQRT_2 * sigma * erf_inv::<M>(2.0 * u - 1.0)
    }

    /// `SampleLogistic`.
    pub fn logistic<M: Maths>(u: f32, s: f32) -> f32 {
        -s * M::ln(1.0 / u - 1.0)
    }

    fn invert_logistic<M: Maths>(x: f32, s: f32) -> f32 {
        1.0 / (1.0 + M::exp(-x / s))
    }

    /// `SampleTrimmedLogistic`.
    pub fn trimmed_logistic<M: Maths>(u: f32, s: f32, a: f32, b: f32) -> f32 {
        let u = lerp(u, invert_logistic::<M>(a, s), invert_logistic::<M>(b, s));
        logistic::<M>(u, s).clamp(a, b)
    }

    /// `SampleSmoothStep` by `NewtonBisection` (tolerances 10⁻⁶ in x and in f).
    pub fn smoothstep(u: f32, a: f32, b: f32) -> f32 {
        let f = |x: f32| {
            let t = (x - a) / (b - a);
            let p = 2.0 * t * t * t - t * t * t * t;
            let t = t.clamp(0.0, 1.0);
            let pdf = 2.0 / (b - a) * t * t * (3.0 - 2.0 * t);
            (p - u, pdf)
        };
        let (mut x0, mut x1) = (a, b);
        let (fx0, fx1) = (f(x0).0, f(x1).0);
        if fx0.abs() < 1e-6 {
            return x0;
        }
        if fx1.abs() < 1e-6 {
            return x1;
        }
        let start_is_negative = fx0 < 0.0;
        let mut x_mid = x0 + (x1 - x0) * -fx0 / (fx1 - fx0);
        loop {
            if !(x0 < x_mid && x_mid < x1) {
                x_mid = (x0 + x1) / 2.0;
            }
            let (f_mid, derivative) = f(x_mid);
            if start_is_negative == (f_mid < 0.0) {
                x0 = x_mid;
            } else {
                x1 = x_mid;
            }
            if (x1 - x0) < 1e-6 || f_mid.abs() < 1e-6 {
                return x_mid;
            }
            x_mid -= f_mid / derivative;
        }
    }

    fn spherical_direction<M: Maths>(sin_theta: f32, cos_theta: f32, phi: f32) -> Vec3 {
        let (sin_phi, cos_phi) = M::sin_cos(phi);
        Vec3::new(
            sin_theta.clamp(-1.0, 1.0) * cos_phi,
            sin_theta.clamp(-1.0, 1.0) * sin_phi,
            cos_theta.clamp(-1.0, 1.0),
        )
    }

    /// `SampleHenyeyGreenstein` in the local frame (the `Frame::FromZ(wo)` rotation left
    /// out, as vzorek returns local directions). pbrt measures θ from `wo`, so its `g > 0`
    /// lobe is at `−z`: its direction at `(u₁, u₂)` is vzorek's at `(1 − u₁, u₂)` with `z`
    /// negated.
    pub fn henyey_greenstein<M: Maths>(g: f32, u: Vec2) -> Vec3 {
        let g = g.clamp(-0.99, 0.99);
        let cos_theta = if g.abs() < 1e-3 {
            1.0 - 2.0 * u.x
        } else {
            let s = (1.0 - g * g) / (1.0 + g - 2.0 * g * u.x);
            -1.0 / (2.0 * g) * (1.0 + g * g - s * s)
        };
        let sin_theta = M::sqrt((1.0 - cos_theta * cos_theta).max(0.0));
        spherical_direction::<M>(sin_theta, cos_theta, core::f32::consts::TAU * u.y)
    }

    /// The von Mises–Fisher warp in the direct form of Jakob (2012), eq. (9) (pbrt-v4 has no
    /// vMF warp; this is the form Mitsuba 0.5 used): `cos θ = 1 + ln(u + (1 − u)e^{−2κ})/κ`.
    pub fn von_mises_fisher<M: Maths>(kappa: f32, u: Vec2) -> Vec3 {
        let cos_theta = 1.0 + M::ln(u.x + (1.0 - u.x) * M::exp(-2.0 * kappa)) / kappa;
        let sin_theta = M::sqrt((1.0 - cos_theta * cos_theta).max(0.0));
        spherical_direction::<M>(sin_theta, cos_theta, core::f32::consts::TAU * u.y)
    }

    /// `SampleVisibleWavelengths`.
    pub fn visible_wavelength<M: Maths>(u: f32) -> f32 {
        538.0 - 138.888_89 * M::atanh(0.856_910_6 - 1.827_502 * u)
    }
}

/// pbrt-v4's `PiecewiseLinear2D<0>` (`util/sampling.h`, after Mitsuba 3's `Marginal2D`),
/// ported for the sample path: f32 running integrals normalized by the total, a binary
/// search over the marginal and over the interpolated conditional, and the quadratic solve
/// with its `SafeSqrt` and `is_const` switch.
mod pbrt_marginal {
    use glam::Vec2;

    pub struct Marginal2D {
        size: (usize, usize),
        data: Vec<f32>,
        marginal_cdf: Vec<f32>,
        conditional_cdf: Vec<f32>,
    }

    /// `FindInterval`: the largest `i` in `[0, size − 2]` with `pred(i)` (pred monotone).
    fn find_interval(size: usize, pred: impl Fn(usize) -> bool) -> usize {
        let (mut first, mut len) = (1usize, size - 2);
        while len > 0 {
            let half = len >> 1;
            let middle = first + half;
            if pred(middle) {
                first = middle + 1;
                len -= half + 1;
            } else {
                len = half;
            }
        }
        (first - 1).clamp(0, size - 2)
    }

    fn safe_sqrt(x: f32) -> f32 {
        x.max(0.0).sqrt()
    }

    impl Marginal2D {
        pub fn new(data: &[f32], nx: usize, ny: usize) -> Marginal2D {
            let mut conditional_cdf = vec![0.0f32; nx * ny];
            for y in 0..ny {
                let mut sum = 0.0f64;
                for x in 0..nx - 1 {
                    let i = y * nx + x;
                    sum += 0.5 * (data[i] as f64 + data[i + 1] as f64);
                    conditional_cdf[i + 1] = sum as f32;
                }
            }
            let mut marginal_cdf = vec![0.0f32; ny];
            let mut sum = 0.0f64;
            for y in 0..ny - 1 {
                sum += 0.5
                    * (conditional_cdf[(y + 1) * nx - 1] as f64
                        + conditional_cdf[(y + 2) * nx - 1] as f64);
                marginal_cdf[y + 1] = sum as f32;
            }
            let normalization = 1.0 / marginal_cdf[ny - 1];
            conditional_cdf.iter_mut().for_each(|c| *c *= normalization);
            marginal_cdf.iter_mut().for_each(|c| *c *= normalization);
            let data = data.iter().map(|d| d * normalization).collect();
            Marginal2D {
                size: (nx, ny),
                data,
                marginal_cdf,
                conditional_cdf,
            }
        }

        pub fn sample(&self, u: Vec2) -> (Vec2, f32) {
            let (nx, ny) = self.size;
            let one_minus_epsilon = vzorek::ONE_MINUS_EPSILON;
            let mut sample = Vec2::new(
                u.x.clamp(1.0 - one_minus_epsilon, one_minus_epsilon),
                u.y.clamp(1.0 - one_minus_epsilon, one_minus_epsilon),
            );
            let row = find_interval(ny, |i| self.marginal_cdf[i] < sample.y);
            sample.y -= self.marginal_cdf[row];
            let offset = row * nx;
            let r0 = self.conditional_cdf[offset + nx - 1];
            let r1 = self.conditional_cdf[offset + 2 * nx - 1];
            let is_const = (r0 - r1).abs() < 1e-4 * (r0 + r1);
            sample.y = if is_const {
                2.0 * sample.y
            } else {
                r0 - safe_sqrt(r0 * r0 - 2.0 * sample.y * (r0 - r1))
            };
            sample.y /= if is_const { r0 + r1 } else { r0 - r1 };
            sample.x *= (1.0 - sample.y) * r0 + sample.y * r1;
            let conditional = |i: usize| {
                (1.0 - sample.y) * self.conditional_cdf[offset + i]
                    + sample.y * self.conditional_cdf[offset + nx + i]
            };
            let col = find_interval(nx, |i| conditional(i) < sample.x);
            sample.x -= conditional(col);
            let o = offset + col;
            let (v00, v10) = (self.data[o], self.data[o + 1]);
            let (v01, v11) = (self.data[o + nx], self.data[o + nx + 1]);
            let c0 = (1.0 - sample.y) * v00 + sample.y * v01;
            let c1 = (1.0 - sample.y) * v10 + sample.y * v11;
            let is_const = (c0 - c1).abs() < 1e-4 * (c0 + c1);
            sample.x = if is_const {
                2.0 * sample.x
            } else {
                c0 - safe_sqrt(c0 * c0 - 2.0 * sample.x * (c0 - c1))
            };
            sample.x /= if is_const { c0 + c1 } else { c0 - c1 };
            let point = Vec2::new(
                (col as f32 + sample.x) / (nx - 1) as f32,
                (row as f32 + sample.y) / (ny - 1) as f32,
            );
            let pdf = ((1.0 - sample.x) * c0 + sample.x * c1) * ((nx - 1) * (ny - 1)) as f32;
            (point, pdf)
        }
    }
}

fn unit_points() -> Vec<f32> {
    let mut rng = Pcg32::new(1, 2);
    (0..BATCH).map(|_| rng.next_f32()).collect()
}

fn unit_square_points() -> Vec<Vec2> {
    let mut rng = Pcg32::new(3, 4);
    (0..BATCH)
        .map(|_| Vec2::new(rng.next_f32(), rng.next_f32()))
        .collect()
}

/// A case of the rand_distr groups: a name and a draw from the generator.
type RngCase<'a> = (&'a str, &'a dyn Fn(&mut SmallRng) -> f32);

/// A case: a name and a map from one input to one output.
type Case<'a, P, T> = (&'a str, &'a dyn Fn(P) -> T);

fn group<P: Copy, T>(c: &mut Criterion, name: &str, points: &[P], cases: &[Case<'_, P, T>]) {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(points.len() as u64));
    for (case, warp) in cases {
        g.bench_function(*case, |b| {
            b.iter(|| {
                for &u in points {
                    black_box(warp(black_box(u)));
                }
            })
        });
    }
    g.finish();
}

use pbrt::{Libm, Std};

/// A parameter hidden from the optimizer, so that neither side's parameter-only work (pbrt's
/// `exp(−c x_max)`, vzorek's clamps) is folded out of the loop.
#[inline(always)]
fn p(x: f32) -> f32 {
    black_box(x)
}

fn cases_1d() -> Vec<(&'static str, Vec<Case<'static, f32, f32>>)> {
    vec![
        (
            "warp_family/linear",
            vec![
                ("vzorek", &|u| sample_linear(p(1.0), p(3.0), u)),
                ("pbrt std", &|u| pbrt::linear::<Std>(u, p(1.0), p(3.0))),
                ("pbrt libm", &|u| pbrt::linear::<Libm>(u, p(1.0), p(3.0))),
            ],
        ),
        (
            "warp_family/tent",
            vec![
                ("vzorek", &|u| sample_tent(p(1.5), u)),
                ("pbrt std", &|u| pbrt::tent::<Std>(u, p(1.5))),
                ("pbrt libm", &|u| pbrt::tent::<Libm>(u, p(1.5))),
            ],
        ),
        (
            "warp_family/exponential",
            vec![
                ("vzorek", &|u| sample_exponential(p(2.0), u)),
                ("pbrt std", &|u| pbrt::exponential::<Std>(u, p(2.0))),
                ("pbrt libm", &|u| pbrt::exponential::<Libm>(u, p(2.0))),
            ],
        ),
        (
            "warp_family/trimmed_exponential",
            vec![
                ("vzorek", &|u| sample_trimmed_exponential(p(2.0), p(1.5), u)),
                ("pbrt std", &|u| {
                    pbrt::trimmed_exponential::<Std>(u, p(2.0), p(1.5))
                }),
                ("pbrt libm", &|u| {
                    pbrt::trimmed_exponential::<Libm>(u, p(2.0), p(1.5))
                }),
            ],
        ),
        (
            "warp_family/normal",
            vec![
                ("vzorek", &|u| sample_normal(p(0.5), p(2.0), u)),
                ("pbrt std", &|u| pbrt::normal::<Std>(u, p(0.5), p(2.0))),
                ("pbrt libm", &|u| pbrt::normal::<Libm>(u, p(0.5), p(2.0))),
            ],
        ),
        (
            "warp_family/logistic",
            vec![
                ("vzorek", &|u| sample_logistic(p(0.5), u)),
                ("pbrt std", &|u| pbrt::logistic::<Std>(u, p(0.5))),
                ("pbrt libm", &|u| pbrt::logistic::<Libm>(u, p(0.5))),
            ],
        ),
        (
            "warp_family/trimmed_logistic",
            vec![
                ("vzorek", &|u| {
                    sample_trimmed_logistic(p(0.5), p(-1.0), p(2.0), u)
                }),
                ("pbrt std", &|u| {
                    pbrt::trimmed_logistic::<Std>(u, p(0.5), p(-1.0), p(2.0))
                }),
                ("pbrt libm", &|u| {
                    pbrt::trimmed_logistic::<Libm>(u, p(0.5), p(-1.0), p(2.0))
                }),
            ],
        ),
        (
            "warp_family/smoothstep",
            vec![
                ("vzorek", &|u| sample_smoothstep(p(0.0), p(1.0), u)),
                ("pbrt newton-bisection", &|u| {
                    pbrt::smoothstep(u, p(0.0), p(1.0))
                }),
            ],
        ),
        (
            "warp_family/visible_wavelength",
            vec![
                ("vzorek", &sample_visible_wavelength),
                ("pbrt std", &pbrt::visible_wavelength::<Std>),
                ("pbrt libm", &pbrt::visible_wavelength::<Libm>),
            ],
        ),
    ]
}

fn cases_2d() -> Vec<(&'static str, Vec<Case<'static, Vec2, Vec3>>)> {
    vec![
        (
            "warp_family/henyey_greenstein",
            vec![
                ("vzorek", &|u| sample_henyey_greenstein(p(0.7), u)),
                ("pbrt std", &|u| pbrt::henyey_greenstein::<Std>(p(0.7), u)),
                ("pbrt libm", &|u| pbrt::henyey_greenstein::<Libm>(p(0.7), u)),
            ],
        ),
        (
            "warp_family/von_mises_fisher",
            vec![
                ("vzorek", &|u| sample_von_mises_fisher(p(10.0), u)),
                ("jakob direct std", &|u| {
                    pbrt::von_mises_fisher::<Std>(p(10.0), u)
                }),
                ("jakob direct libm", &|u| {
                    pbrt::von_mises_fisher::<Libm>(p(10.0), u)
                }),
            ],
        ),
    ]
}

const BILINEAR_WEIGHTS: [f32; 4] = [1.0, 2.0, 3.0, 4.0];

fn bilinear_cases() -> Vec<Case<'static, Vec2, Vec2>> {
    vec![
        ("vzorek", &|u| {
            sample_bilinear(black_box(BILINEAR_WEIGHTS), u)
        }),
        ("pbrt std", &|u| {
            pbrt::bilinear::<Std>(u, black_box(BILINEAR_WEIGHTS))
        }),
        ("pbrt libm", &|u| {
            pbrt::bilinear::<Libm>(u, black_box(BILINEAR_WEIGHTS))
        }),
    ]
}

fn families(c: &mut Criterion) {
    let (line, square) = (unit_points(), unit_square_points());
    for (name, cases) in cases_1d() {
        group(c, name, &line, &cases);
    }
    group(c, "warp_family/bilinear", &square, &bilinear_cases());
    for (name, cases) in cases_2d() {
        group(c, name, &square, &cases);
    }
    piecewise_linear_2d(c, &square);
}

/// A smooth 33 × 17 grid, `1 + sin²(3x) cos²(2y)`, as a tabulated density would be.
fn smooth_grid() -> (usize, usize, Vec<f32>) {
    let (columns, rows) = (33, 17);
    let values = (0..rows)
        .flat_map(|j| {
            (0..columns).map(move |i| {
                let (x, y) = (i as f32 / 32.0, j as f32 / 16.0);
                1.0 + (3.0 * x).sin().powi(2) * (2.0 * y).cos().powi(2)
            })
        })
        .collect();
    (columns, rows, values)
}

/// `PiecewiseLinear2D::sample` against pbrt-v4's `PiecewiseLinear2D<0>::Sample` (ported).
fn piecewise_linear_2d(c: &mut Criterion, square: &[Vec2]) {
    let (columns, rows, values) = smooth_grid();
    let mut words = vec![0u32; vzorek::distribution::storage_words_linear_2d(columns, rows)];
    let ours =
        vzorek::distribution::PiecewiseLinear2D::new_in(columns, rows, &values, &mut words[..])
            .unwrap();
    let theirs = pbrt_marginal::Marginal2D::new(&values, columns, rows);
    group::<Vec2, (Vec2, f32)>(
        c,
        "warp_family/piecewise_linear_2d",
        square,
        &[
            ("vzorek", &|u| ours.sample(u)),
            ("pbrt PiecewiseLinear2D", &|u| theirs.sample(u)),
        ],
    );
}

/// Samples per iteration of the `*_with_rng` groups: independent draws, stored, so that the
/// out-of-order core overlaps them as in a renderer (throughput, not latency).
const RNG_BATCH: usize = 1024;
/// Pre-drawn `Pcg32` words both sides read (256 KiB, in L2); each iteration continues where
/// the last stopped, so no iteration sees the same bits twice in a row and the branch
/// predictor cannot learn them.
const RNG_WORDS: usize = 1 << 16;

/// The same random bits for vzorek and `rand_distr`: a cursor over `Pcg32` words drawn
/// before timing, as a `rand::Rng` (`next_u64` is two words, high first, as `Pcg32`'s).
struct Words<'a> {
    words: &'a [u32; RNG_WORDS],
    next: usize,
}

impl Words<'_> {
    #[inline(always)]
    fn word(&mut self) -> u32 {
        let w = self.words[self.next % RNG_WORDS];
        self.next = self.next.wrapping_add(1);
        w
    }
}

impl rand::TryRng for Words<'_> {
    type Error = core::convert::Infallible;
    #[inline(always)]
    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
        Ok(self.word())
    }
    #[inline(always)]
    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
        let hi = self.word() as u64;
        Ok((hi << 32) | self.word() as u64)
    }
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
        for chunk in dst.chunks_mut(4) {
            chunk.copy_from_slice(&self.word().to_le_bytes()[..chunk.len()]);
        }
        Ok(())
    }
}

fn rng_words() -> Box<[u32; RNG_WORDS]> {
    let mut rng = Pcg32::new(7, 8);
    let words: Vec<u32> = (0..RNG_WORDS).map(|_| rng.next_u32()).collect();
    words.into_boxed_slice().try_into().unwrap()
}

/// One `*_with_rng` case: `RNG_BATCH` independent draws into a buffer per iteration.
fn rng_case<F: Fn(&mut Words<'_>) -> f32>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    words: &[u32; RNG_WORDS],
    draw: F,
) {
    g.bench_function(name, |b| {
        let mut next = 0;
        let mut out = [0.0f32; RNG_BATCH];
        b.iter(|| {
            // A local cursor, so that it lives in a register rather than in memory.
            let mut rng = Words { words, next };
            for o in out.iter_mut() {
                *o = draw(&mut rng);
            }
            next = rng.next;
            black_box(&mut out);
        })
    });
}

/// The normal and exponential against `rand_distr` (Ziggurat; theirs cannot invert or take
/// QMC points), with the same `Pcg32` bits in: vzorek takes one word per sample
/// (`fixed::to_f32`), `rand_distr` what it needs (a `u64` per try).
fn against_rand_distr(c: &mut Criterion) {
    let words = rng_words();
    let normal = Normal::new(0.5f32, 2.0).unwrap();
    let exp = Exp::new(2.0f32).unwrap();
    let mut g = c.benchmark_group("warp_family/normal_with_rng");
    g.throughput(Throughput::Elements(RNG_BATCH as u64));
    rng_case(&mut g, "vzorek sample_normal", &words, |r| {
        sample_normal(0.5, 2.0, vzorek::fixed::to_f32(r.word()))
    });
    rng_case(&mut g, "rand_distr Normal", &words, |r| normal.sample(r));
    g.finish();
    let mut g = c.benchmark_group("warp_family/exponential_with_rng");
    g.throughput(Throughput::Elements(RNG_BATCH as u64));
    rng_case(&mut g, "vzorek sample_exponential", &words, |r| {
        sample_exponential(2.0, vzorek::fixed::to_f32(r.word()))
    });
    rng_case(&mut g, "rand_distr Exp", &words, |r| exp.sample(r));
    g.finish();
}

/// With `WARP_FAMILY_INTERLEAVE=<rounds>` set: the `*_with_rng` cases timed in turn, one
/// batch of `RNG_BATCH` draws each per round (vzorek, rand_distr, vzorek, …), so that both
/// sides of a ratio see the same machine load; prints the median and the minimum ns per
/// sample of each and the ratio of the medians.
fn interleaved(rounds: usize) {
    use std::time::Instant;
    let words = rng_words();
    let normal = Normal::new(0.5f32, 2.0).unwrap();
    let exp = Exp::new(2.0f32).unwrap();
    let mut out = [0.0f32; RNG_BATCH];
    let mut cursors = [0usize; 7];
    let mut times: [Vec<f64>; 7] = Default::default();
    let mut time = |k: usize, draw: &mut dyn FnMut(&mut Words<'_>, &mut [f32; RNG_BATCH])| {
        let mut rng = Words {
            words: &words,
            next: cursors[k],
        };
        let start = Instant::now();
        draw(&mut rng, &mut out);
        black_box(&mut out);
        times[k].push(start.elapsed().as_nanos() as f64 / RNG_BATCH as f64);
        cursors[k] = rng.next;
    };
    for _ in 0..rounds {
        time(0, &mut |r, out| {
            for o in out.iter_mut() {
                *o = sample_normal(0.5, 2.0, vzorek::fixed::to_f32(r.word()));
            }
        });
        time(1, &mut |r, out| {
            for o in out.iter_mut() {
                *o = normal.sample(r);
            }
        });
        time(2, &mut |r, out| {
            for o in out.iter_mut() {
                *o = sample_exponential(2.0, vzorek::fixed::to_f32(r.word()));
            }
        });
        time(3, &mut |r, out| {
            for o in out.iter_mut() {
                *o = exp.sample(r);
            }
        });
        // Floors for an inverse-CDF exponential (not vzorek code): the same loop with the
        // logarithm taken by glibc's `logf` (table-driven, the fastest `f32` logarithm at
        // hand, not bit-identical across platforms) and by `libm::logf`, and with no
        // logarithm at all (reading the word, converting it, scaling it, storing it).
        time(4, &mut |r, out| {
            for o in out.iter_mut() {
                *o = -(1.0 - vzorek::fixed::to_f32(r.word())).ln() * 0.5;
            }
        });
        time(5, &mut |r, out| {
            for o in out.iter_mut() {
                *o = -libm::logf(1.0 - vzorek::fixed::to_f32(r.word())) * 0.5;
            }
        });
        time(6, &mut |r, out| {
            for o in out.iter_mut() {
                *o = (1.0 - vzorek::fixed::to_f32(r.word())) * 0.5;
            }
        });
    }
    let stats = |t: &mut Vec<f64>| {
        t.sort_by(f64::total_cmp);
        (t[t.len() / 2], t[0])
    };
    let s: Vec<(f64, f64)> = times.iter_mut().map(stats).collect();
    for (k, name) in ["normal", "exponential"].iter().enumerate() {
        let (ours, theirs) = (s[2 * k], s[2 * k + 1]);
        println!(
            "{name}: vzorek median {:.2} ns (min {:.2}), rand_distr median {:.2} ns (min {:.2}), ratio of medians {:.2}, of minima {:.2}",
            ours.0,
            ours.1,
            theirs.0,
            theirs.1,
            ours.0 / theirs.0,
            ours.1 / theirs.1
        );
    }
    let theirs = s[3];
    for (k, name) in [
        (4, "floor: -ln(1 - u)/2 with glibc logf"),
        (5, "floor: -ln(1 - u)/2 with libm::logf"),
        (6, "floor: (1 - u)/2, no logarithm"),
    ] {
        let ours = s[k];
        println!(
            "{name}: median {:.2} ns (min {:.2}), against rand_distr Exp: ratio of medians {:.2}, of minima {:.2}",
            ours.0,
            ours.1,
            ours.0 / theirs.0,
            ours.1 / theirs.1
        );
    }
}

/// Runs one case `COUNT_POINTS` times for callgrind (see the module documentation).
fn count_instructions(case: &str) {
    let line: Vec<f32> = {
        let mut rng = Pcg32::new(5, 6);
        (0..COUNT_POINTS).map(|_| rng.next_f32()).collect()
    };
    let square: Vec<Vec2> = line
        .iter()
        .zip(line.iter().rev())
        .map(|(&a, &b)| Vec2::new(a, b))
        .collect();
    let mut names = vec!["baseline".to_string()];
    let mut found = case == "baseline";
    if found {
        for &u in &line {
            black_box(black_box(u));
        }
    }
    for (group, cases) in cases_1d() {
        for (name, warp) in cases {
            let full = format!("{group}/{name}");
            if full == case {
                found = true;
                for &u in &line {
                    black_box(warp(black_box(u)));
                }
            }
            names.push(full);
        }
    }
    for (group, cases) in cases_2d() {
        for (name, warp) in cases {
            let full = format!("{group}/{name}");
            if full == case {
                found = true;
                for &u in &square {
                    black_box(warp(black_box(u)));
                }
            }
            names.push(full);
        }
    }
    for (name, warp) in bilinear_cases() {
        let full = format!("warp_family/bilinear/{name}");
        if full == case {
            found = true;
            for &u in &square {
                black_box(warp(black_box(u)));
            }
        }
        names.push(full);
    }
    let (columns, rows, values) = smooth_grid();
    let mut words = vec![0u32; vzorek::distribution::storage_words_linear_2d(columns, rows)];
    let ours =
        vzorek::distribution::PiecewiseLinear2D::new_in(columns, rows, &values, &mut words[..])
            .unwrap();
    let theirs = pbrt_marginal::Marginal2D::new(&values, columns, rows);
    let pl_cases: [Case<'_, Vec2, (Vec2, f32)>; 2] = [
        ("vzorek", &|u| ours.sample(u)),
        ("pbrt PiecewiseLinear2D", &|u| theirs.sample(u)),
    ];
    for (name, warp) in pl_cases {
        let full = format!("warp_family/piecewise_linear_2d/{name}");
        if full == case {
            found = true;
            for &u in &square {
                black_box(warp(black_box(u)));
            }
        }
        names.push(full);
    }
    // The rand_distr groups, RNG draws included on both sides (each draws from SmallRng).
    let normal = Normal::new(0.5f32, 2.0).unwrap();
    let exp = Exp::new(2.0f32).unwrap();
    let rng_cases: [RngCase<'_>; 5] = [
        ("warp_family/with_rng/SmallRng f32 only", &|rng| {
            rng.random::<f32>()
        }),
        ("warp_family/normal_with_rng/vzorek sample_normal", &|rng| {
            sample_normal(0.5, 2.0, rng.random::<f32>())
        }),
        ("warp_family/normal_with_rng/rand_distr Normal", &|rng| {
            normal.sample(rng)
        }),
        (
            "warp_family/exponential_with_rng/vzorek sample_exponential",
            &|rng| sample_exponential(2.0, rng.random::<f32>()),
        ),
        ("warp_family/exponential_with_rng/rand_distr Exp", &|rng| {
            exp.sample(rng)
        }),
    ];
    for (name, draw) in rng_cases {
        if name == case {
            found = true;
            let mut rng = SmallRng::seed_from_u64(7);
            for _ in 0..COUNT_POINTS {
                black_box(draw(&mut rng));
            }
        }
        names.push(name.to_string());
    }
    if !found {
        println!("{}", names.join("\n"));
    }
}

/// With `WARP_FAMILY_COMPARE` set: the largest difference between each case and the
/// group's first (vzorek's) over the bench inputs, so a port that computes something else
/// (or NaN) is seen before it is timed.
fn compare_outputs() {
    let (line, square) = (unit_points(), unit_square_points());
    for (group, cases) in cases_1d() {
        for (name, warp) in &cases[1..] {
            let worst = line
                .iter()
                .map(|&u| (warp(u) - (cases[0].1)(u)).abs())
                .fold(0.0f32, |m, d| if d.is_nan() { f32::NAN } else { m.max(d) });
            println!("{group}/{name}: max |Δ| = {worst:e}");
        }
    }
    for (group, cases) in cases_2d() {
        let pbrt_frame = group.ends_with("henyey_greenstein");
        for (name, warp) in &cases[1..] {
            let theirs = |u: Vec2| {
                if pbrt_frame {
                    warp(Vec2::new(1.0 - u.x, u.y)) * Vec3::new(1.0, 1.0, -1.0)
                } else {
                    warp(u)
                }
            };
            let worst = square
                .iter()
                .map(|&u| (theirs(u) - (cases[0].1)(u)).abs().max_element())
                .fold(0.0f32, |m, d| if d.is_nan() { f32::NAN } else { m.max(d) });
            println!("{group}/{name}: max |Δ| = {worst:e}");
        }
    }
}

criterion_group!(benches, families, against_rand_distr);

fn main() {
    if std::env::var_os("WARP_FAMILY_COMPARE").is_some() {
        compare_outputs();
        return;
    }
    if let Ok(rounds) = std::env::var("WARP_FAMILY_INTERLEAVE") {
        interleaved(rounds.parse().unwrap_or(1000));
        return;
    }
    if let Ok(case) = std::env::var("WARP_FAMILY_INSTRUCTION_CASE") {
        count_instructions(&case);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}

//! GGX visible normals: one `sample_visible_normal` + `pdf_visible_normal` per call (vzorek's
//! spherical-cap form, Dupuy & Benyoub 2023), against a straightforward port of PBRT-v4's
//! `TrowbridgeReitzDistribution::Sample_wm(wo, u)` and `PDF(wo, wm)` (Heitz 2018's
//! projected-disk form, `std` math, written here from the formulas of
//! `src/pbrt/util/scattering.h`), and the bounded sampler with its reflected density; all in
//! one criterion group, so the ratio is measured in one run. Also the spherical triangle and
//! rectangle samplers.
//!
//! Run: `taskset -c 1 cargo bench --bench microfacet -- --warm-up-time 1 --measurement-time 3`
//!
//! Instruction counts (repeatable on a noisy machine): with `MICROFACET_INSTRUCTION_CASE` set
//! to `ours`, `pbrt` or `baseline` (the same loop, no sampling), the binary skips criterion and
//! runs that case once over the `BATCH` inputs, so `valgrind --tool=callgrind` of a case minus
//! the baseline is the cost of `BATCH` sample + pdf calls (the command is in BENCHMARKS.md).

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group};
use glam::{Vec2, Vec3};
use vzorek::microfacet::Ggx;
use vzorek::rng::Pcg32;
use vzorek::warp::{sample_spherical_rectangle, sample_spherical_triangle};

const BATCH: usize = 16_384;

/// PBRT-v4's GGX (Trowbridge–Reitz) formulas as a renderer would port them: D with the
/// tan²θ form, Λ, G1, the visible-area sampler (orthonormal basis around the stretched view,
/// polar disk sample warped toward the visible half, lifted to the hemisphere) and the pdf
/// `D(wm) G1(wo) |wo·wm| / |cos θ_o|`.
struct PbrtTrowbridgeReitz {
    alpha_x: f32,
    alpha_y: f32,
}

impl PbrtTrowbridgeReitz {
    fn d(&self, wm: Vec3) -> f32 {
        let cos2 = wm.z * wm.z;
        let sin2 = (1.0 - cos2).max(0.0);
        let tan2 = sin2 / cos2;
        if tan2.is_infinite() {
            return 0.0;
        }
        let cos4 = cos2 * cos2;
        if cos4 < 1e-16 {
            return 0.0;
        }
        let sin = sin2.sqrt();
        let (cos_phi, sin_phi) = if sin == 0.0 {
            (1.0, 0.0)
        } else {
            ((wm.x / sin).clamp(-1.0, 1.0), (wm.y / sin).clamp(-1.0, 1.0))
        };
        let e = tan2
            * (cos_phi * cos_phi / (self.alpha_x * self.alpha_x)
                + sin_phi * sin_phi / (self.alpha_y * self.alpha_y));
        1.0 / (std::f32::consts::PI * self.alpha_x * self.alpha_y * cos4 * (1.0 + e) * (1.0 + e))
    }

    fn lambda(&self, w: Vec3) -> f32 {
        let cos2 = w.z * w.z;
        let sin2 = (1.0 - cos2).max(0.0);
        let tan2 = sin2 / cos2;
        if tan2.is_infinite() {
            return 0.0;
        }
        let sin = sin2.sqrt();
        let (cos_phi, sin_phi) = if sin == 0.0 {
            (1.0, 0.0)
        } else {
            ((w.x / sin).clamp(-1.0, 1.0), (w.y / sin).clamp(-1.0, 1.0))
        };
        let alpha2 = (cos_phi * self.alpha_x).powi(2) + (sin_phi * self.alpha_y).powi(2);
        ((1.0 + alpha2 * tan2).sqrt() - 1.0) / 2.0
    }

    fn pdf(&self, wo: Vec3, wm: Vec3) -> f32 {
        let g1 = 1.0 / (1.0 + self.lambda(wo));
        self.d(wm) * g1 * wo.dot(wm).abs() / wo.z.abs()
    }

    fn sample_wm(&self, wo: Vec3, u: Vec2) -> Vec3 {
        let wh = Vec3::new(self.alpha_x * wo.x, self.alpha_y * wo.y, wo.z).normalize();
        let wh = if wh.z < 0.0 { -wh } else { wh };
        let t1 = if wh.z < 0.99999 {
            Vec3::Z.cross(wh).normalize()
        } else {
            Vec3::X
        };
        let t2 = wh.cross(t1);
        // SampleUniformDiskPolar.
        let r = u.x.sqrt();
        let theta = 2.0 * std::f32::consts::PI * u.y;
        let mut p = Vec2::new(r * theta.cos(), r * theta.sin());
        let h = (1.0 - p.x * p.x).sqrt();
        let s = (1.0 + wh.z) / 2.0;
        p.y = (1.0 - s) * h + s * p.y;
        let pz = (1.0 - p.length_squared()).max(0.0).sqrt();
        let nh = p.x * t1 + p.y * t2 + pz * wh;
        Vec3::new(self.alpha_x * nh.x, self.alpha_y * nh.y, nh.z.max(1e-6)).normalize()
    }
}

fn inputs() -> Vec<(Vec3, Vec2)> {
    let mut rng = Pcg32::new(3, 4);
    (0..BATCH)
        .map(|_| {
            let z = 0.05 + 0.95 * rng.next_f32();
            let phi = std::f32::consts::TAU * rng.next_f32();
            let r = (1.0 - z * z).sqrt();
            let wo = Vec3::new(r * phi.cos(), r * phi.sin(), z);
            (wo, Vec2::new(rng.next_f32(), rng.next_f32()))
        })
        .collect()
}

fn vndf(c: &mut Criterion) {
    let points = inputs();
    let (ax, ay) = (0.3, 0.15);
    let ggx = Ggx::new(ax, ay).unwrap();
    let pbrt = PbrtTrowbridgeReitz {
        alpha_x: ax,
        alpha_y: ay,
    };
    // The port computes the same density as vzorek (so the race is between equals).
    for &(wo, u) in points.iter().take(1000) {
        let h = pbrt.sample_wm(wo, u);
        let (theirs, ours) = (pbrt.pdf(wo, h), ggx.pdf_visible_normal(wo, h));
        assert!(
            (theirs - ours).abs() <= 1e-3 * ours.max(1e-3),
            "{wo} {u}: {theirs} vs {ours}"
        );
    }
    let mut g = c.benchmark_group("vndf_sample_and_pdf");
    g.throughput(Throughput::Elements(points.len() as u64));
    g.bench_function("vzorek_spherical_cap", |b| {
        b.iter(|| {
            for &(wo, u) in &points {
                let h = ggx.sample_visible_normal(black_box(wo), black_box(u));
                black_box(ggx.pdf_visible_normal(wo, h));
            }
        })
    });
    g.bench_function("pbrt_v4_port", |b| {
        b.iter(|| {
            for &(wo, u) in &points {
                let h = pbrt.sample_wm(black_box(wo), black_box(u));
                black_box(pbrt.pdf(wo, h));
            }
        })
    });
    g.bench_function("vzorek_bounded_reflection", |b| {
        b.iter(|| {
            for &(wo, u) in &points {
                let h = ggx.sample_visible_normal_bounded(black_box(wo), black_box(u));
                let wi = h * (2.0 * wo.dot(h)) - wo;
                black_box(ggx.pdf_reflection_bounded(wo, wi));
            }
        })
    });
    g.finish();
}

fn spherical(c: &mut Criterion) {
    let points = inputs();
    let (a, b, cc) = (
        Vec3::new(-0.8, -0.5, 1.2),
        Vec3::new(0.9, -0.6, 1.2),
        Vec3::new(0.1, 0.9, 1.2),
    );
    let mut g = c.benchmark_group("spherical_light_sample");
    g.throughput(Throughput::Elements(points.len() as u64));
    g.bench_function("triangle", |bench| {
        bench.iter(|| {
            for &(_, u) in &points {
                black_box(sample_spherical_triangle(black_box(a), b, cc, black_box(u)));
            }
        })
    });
    let (corner, ex, ey) = (Vec3::new(-0.5, -0.6, 1.0), Vec3::X, Vec3::Y * 1.2);
    g.bench_function("rectangle", |bench| {
        bench.iter(|| {
            for &(_, u) in &points {
                black_box(sample_spherical_rectangle(
                    black_box(corner),
                    ex,
                    ey,
                    black_box(u),
                ));
            }
        })
    });
    g.finish();
}

criterion_group!(benches, vndf, spherical);

fn main() {
    if let Ok(case) = std::env::var("MICROFACET_INSTRUCTION_CASE") {
        let points = inputs();
        let ggx = Ggx::new(0.3, 0.15).unwrap();
        let pbrt = PbrtTrowbridgeReitz {
            alpha_x: 0.3,
            alpha_y: 0.15,
        };
        let mut sum = 0.0f32;
        for &(wo, u) in &points {
            sum += match case.as_str() {
                "ours" => {
                    let h = ggx.sample_visible_normal(black_box(wo), black_box(u));
                    ggx.pdf_visible_normal(wo, h)
                }
                "pbrt" => {
                    let h = pbrt.sample_wm(black_box(wo), black_box(u));
                    pbrt.pdf(wo, h)
                }
                _ => black_box(wo).x + black_box(u).x,
            };
        }
        println!("{case}: {sum}");
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}

//! ns per sample of every warp (sample and invert), the polar against the concentric disk,
//! both cosine-weighted hemisphere maps, and rand_distr's rejection-based `UnitDisc`.
//!
//! Run: `taskset -c 1 cargo bench --bench warp -- --warm-up-time 1 --measurement-time 2`
//!
//! Instruction counts (repeatable on a noisy machine): with `WARP_INSTRUCTION_CASE=<case>`
//! set, the binary skips criterion and runs one case over `COUNT_POINTS` inputs, so that
//! `valgrind --tool=callgrind` of that case minus the case `baseline` (the same loop with no
//! warp) is the cost of `COUNT_POINTS` samples; `cases` lists the case names. See
//! `BENCHMARKS.md` for the script.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group};
use glam::{Vec2, Vec3};
use rand::rngs::SmallRng;
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, UnitDisc};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

/// Samples per criterion iteration (large enough that the branch predictor cannot learn the
/// table of inputs); criterion reports time per iteration, so
/// ns per sample = time / BATCH (the `Throughput` line prints elements/s directly).
const BATCH: usize = 16_384;

fn unit_square_points() -> Vec<Vec2> {
    let mut rng = Pcg32::new(1, 2);
    (0..BATCH)
        .map(|_| Vec2::new(rng.next_f32(), rng.next_f32()))
        .collect()
}

/// A warp (or inverse) under test, by name.
type Case<'a, P, T> = (&'a str, &'a dyn Fn(P) -> T);

fn bench_points<P: Copy, T>(
    c: &mut Criterion,
    group: &str,
    points: &[P],
    cases: &[Case<'_, P, T>],
) {
    let mut g = c.benchmark_group(group);
    g.throughput(Throughput::Elements(points.len() as u64));
    for (name, warp) in cases {
        g.bench_function(*name, |b| {
            b.iter(|| {
                for &u in points {
                    black_box(warp(black_box(u)));
                }
            })
        });
    }
    g.finish();
}

fn bench_map<T>(c: &mut Criterion, group: &str, cases: &[Case<'_, Vec2, T>]) {
    bench_points(c, group, &unit_square_points(), cases);
}

fn disks(c: &mut Criterion) {
    bench_map::<Vec2>(
        c,
        "warp/disk",
        &[
            ("polar", &sample_uniform_disk_polar),
            ("concentric", &sample_uniform_disk_concentric),
        ],
    );
    // With random number generation included, against rand_distr's rejection sampler,
    // all drawing from the same SmallRng.
    let mut g = c.benchmark_group("warp/disk_with_rng");
    g.throughput(Throughput::Elements(BATCH as u64));
    g.bench_function("vzorek polar", |b| {
        let mut rng = SmallRng::seed_from_u64(7);
        b.iter(|| {
            for _ in 0..BATCH {
                let u = Vec2::new(rng.random::<f32>(), rng.random::<f32>());
                black_box(sample_uniform_disk_polar(u));
            }
        })
    });
    g.bench_function("vzorek concentric", |b| {
        let mut rng = SmallRng::seed_from_u64(7);
        b.iter(|| {
            for _ in 0..BATCH {
                let u = Vec2::new(rng.random::<f32>(), rng.random::<f32>());
                black_box(sample_uniform_disk_concentric(u));
            }
        })
    });
    g.bench_function("rand_distr UnitDisc", |b| {
        let mut rng = SmallRng::seed_from_u64(7);
        b.iter(|| {
            for _ in 0..BATCH {
                let p: [f32; 2] = UnitDisc.sample(&mut rng);
                black_box(p);
            }
        })
    });
    g.finish();
}

fn cosine_hemispheres(c: &mut Criterion) {
    bench_map::<Vec3>(
        c,
        "warp/cosine_hemisphere",
        &[
            ("concentric lift (default)", &sample_cosine_hemisphere),
            ("polar formula", &sample_cosine_hemisphere_polar),
        ],
    );
}

fn every_sample(c: &mut Criterion) {
    bench_map::<Vec3>(
        c,
        "warp/sample",
        &[
            ("uniform_hemisphere", &sample_uniform_hemisphere),
            ("uniform_sphere", &sample_uniform_sphere),
            ("phong_lobe n=20", &|u| sample_phong_lobe(u, 20.0)),
            ("phong_lobe n=1e6", &|u| sample_phong_lobe(u, 1.0e6)),
            ("uniform_cone 0.9", &|u| sample_uniform_cone(u, 0.9)),
            ("uniform_triangle", &|u| sample_uniform_triangle(u)),
        ],
    );
}

fn every_invert(c: &mut Criterion) {
    let disk: Vec<Vec2> = unit_square_points()
        .into_iter()
        .map(sample_uniform_disk_polar)
        .collect();
    bench_points::<Vec2, Vec2>(
        c,
        "warp/invert_disk",
        &disk,
        &[
            ("disk_polar", &invert_uniform_disk_polar),
            ("disk_concentric", &invert_uniform_disk_concentric),
        ],
    );
    let hemisphere: Vec<Vec3> = unit_square_points()
        .into_iter()
        .map(sample_cosine_hemisphere)
        .collect();
    bench_points::<Vec3, Vec2>(
        c,
        "warp/invert_direction",
        &hemisphere,
        &[
            ("cosine_hemisphere", &invert_cosine_hemisphere),
            ("cosine_hemisphere_polar", &invert_cosine_hemisphere_polar),
            ("uniform_hemisphere", &invert_uniform_hemisphere),
            ("uniform_sphere", &invert_uniform_sphere),
            ("phong_lobe n=20", &|w| invert_phong_lobe(w, 20.0)),
            ("uniform_cone 0.0", &|w| invert_uniform_cone(w, 0.0)),
        ],
    );
}

criterion_group!(
    benches,
    disks,
    cosine_hemispheres,
    every_sample,
    every_invert
);

/// Inputs per instruction-count run.
const COUNT_POINTS: usize = 1 << 16;

/// A named instruction-count case: one step from an input to a folded result.
type CountCase = (&'static str, Box<dyn Fn(Vec2) -> f32>);

/// The instruction-count cases over a table of inputs.
fn count_cases() -> Vec<CountCase> {
    let tilted = |u: Vec2| Vec3::new(u.x - 0.5, u.y - 0.5, 0.5);
    vec![
        ("baseline", Box::new(|u: Vec2| u.x + u.y)),
        ("disk_polar", Box::new(|u| sample_uniform_disk_polar(u).x)),
        (
            "disk_concentric",
            Box::new(|u| sample_uniform_disk_concentric(u).x),
        ),
        (
            "cosine_concentric",
            Box::new(|u| sample_cosine_hemisphere(u).x),
        ),
        (
            "cosine_polar",
            Box::new(|u| sample_cosine_hemisphere_polar(u).x),
        ),
        (
            "uniform_hemisphere",
            Box::new(|u| sample_uniform_hemisphere(u).x),
        ),
        ("uniform_sphere", Box::new(|u| sample_uniform_sphere(u).x)),
        ("phong_20", Box::new(|u| sample_phong_lobe(u, 20.0).x)),
        ("phong_1e6", Box::new(|u| sample_phong_lobe(u, 1.0e6).x)),
        ("cone_0.9", Box::new(|u| sample_uniform_cone(u, 0.9).x)),
        ("triangle", Box::new(|u| sample_uniform_triangle(u).x)),
        (
            "invert_disk_polar",
            Box::new(|u| invert_uniform_disk_polar(u - 0.5).x),
        ),
        (
            "invert_disk_concentric",
            Box::new(|u| invert_uniform_disk_concentric(u - 0.5).x),
        ),
        (
            "invert_cosine",
            Box::new(move |u| invert_cosine_hemisphere(tilted(u)).x),
        ),
        (
            "invert_cosine_polar",
            Box::new(move |u| invert_cosine_hemisphere_polar(tilted(u)).x),
        ),
        (
            "invert_sphere",
            Box::new(move |u| invert_uniform_sphere(tilted(u)).x),
        ),
        (
            "invert_phong_20",
            Box::new(move |u| invert_phong_lobe(tilted(u), 20.0).x),
        ),
        (
            "pdf_phong_20",
            Box::new(move |u| pdf_phong_lobe(tilted(u).normalize(), 20.0)),
        ),
    ]
}

/// The cases that draw their inputs from a `SmallRng` inside the loop.
const RNG_CASES: [&str; 4] = [
    "rng_baseline",
    "disk_polar_with_rng",
    "disk_concentric_with_rng",
    "unit_disc_with_rng",
];

/// Runs one instruction-count case (`cases` prints the list).
fn run_count_case(case: &str) {
    let mut rng = SmallRng::seed_from_u64(7);
    let mut fold = 0.0f32;
    if case == "cases" {
        count_cases()
            .iter()
            .for_each(|(name, _)| println!("{name}"));
        RNG_CASES.iter().for_each(|name| println!("{name}"));
    } else if case == "unit_disc_with_rng" {
        for _ in 0..COUNT_POINTS {
            let p: [f32; 2] = UnitDisc.sample(&mut rng);
            fold += black_box(p)[0];
        }
    } else if RNG_CASES.contains(&case) {
        for _ in 0..COUNT_POINTS {
            let u = black_box(Vec2::new(rng.random::<f32>(), rng.random::<f32>()));
            fold += match case {
                "disk_polar_with_rng" => sample_uniform_disk_polar(u).x,
                "disk_concentric_with_rng" => sample_uniform_disk_concentric(u).x,
                _ => u.x,
            };
        }
    } else {
        let mut pcg = Pcg32::new(1, 2);
        let points: Vec<Vec2> = (0..COUNT_POINTS)
            .map(|_| Vec2::new(pcg.next_f32(), pcg.next_f32()))
            .collect();
        let cases = count_cases();
        let Some((_, step)) = cases.iter().find(|(name, _)| *name == case) else {
            panic!("unknown case {case}; WARP_INSTRUCTION_CASE=cases lists them");
        };
        for &u in &points {
            fold += step(black_box(u));
        }
    }
    black_box(fold);
}

fn main() {
    if let Ok(case) = std::env::var("WARP_INSTRUCTION_CASE") {
        run_count_case(&case);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}

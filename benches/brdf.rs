//! Phong BRDF (#6): time per `sample` (which evaluates the BRDF and pdf at the sampled
//! direction) for each selection strategy, and `eval` + `pdf` at a given direction, against
//! the selection code of Křivánek's notes (its component-only estimator, in its one right,
//! Russian-roulette reading) as the baseline in the same group.
//!
//! Before the timings, the binary prints the variance of the one-sample albedo estimate
//! `value · cos / pdf` per strategy at equal sample count (10⁶ samples, fixed seed).
//!
//! `taskset -c 1 cargo bench --bench brdf -- --warm-up-time 1 --measurement-time 2`

use std::hint::black_box;

use criterion::{Criterion, Throughput};
use glam::{Vec2, Vec3};
use vzorek::brdf::{Component, Phong, Selection};
use vzorek::rng::Pcg32;

const BATCH: usize = 1024;

struct Scene {
    name: &'static str,
    phong: Phong,
    wo: Vec3,
}

fn scenes() -> Vec<Scene> {
    let wo = |degrees: f32| {
        let t = degrees.to_radians();
        Vec3::new(t.sin(), 0.0, t.cos())
    };
    let grey = |d: f32, s: f32, n: f32| Phong::new(Vec3::splat(d), Vec3::splat(s), n).unwrap();
    vec![
        Scene {
            name: "plastic ρd=.5 ρs=.3 n=20 θ=30°",
            phong: grey(0.5, 0.3, 20.0),
            wo: wo(30.0),
        },
        Scene {
            name: "glossy ρd=.2 ρs=.7 n=1000 θ=60°",
            phong: grey(0.2, 0.7, 1000.0),
            wo: wo(60.0),
        },
        Scene {
            name: "matte ρd=.7 ρs=.1 n=10 θ=80°",
            phong: grey(0.7, 0.1, 10.0),
            wo: wo(80.0),
        },
        Scene {
            name: "rough ρd=.4 ρs=.5 n=1 θ=45°",
            phong: grey(0.4, 0.5, 1.0),
            wo: wo(45.0),
        },
        Scene {
            name: "coloured ρd=(.6,.2,.1) ρs=(.1,.3,.5) n=50 θ=20°",
            phong: Phong::new(Vec3::new(0.6, 0.2, 0.1), Vec3::new(0.1, 0.3, 0.5), 50.0).unwrap(),
            wo: wo(20.0),
        },
    ]
}

/// The selection of Křivánek's notes (u ∈ [0,1), absorb above pd + ps, pdf × pd): the component's own
/// value over its own pdf times its selection probability.
fn notes_sample(p: &Phong, wo: Vec3, n: Vec3, u_select: f32, u: Vec2) -> Option<Vec3> {
    let (pd, ps) = (p.diffuse().max_element(), p.specular().max_element());
    let (component, factor) = if u_select < pd {
        (Component::Diffuse, pd)
    } else if u_select < pd + ps {
        (Component::Glossy, ps)
    } else {
        return None;
    };
    let wi = p.sample_component(component, wo, n, u)?;
    let pdf = factor * p.pdf_component(component, wo, wi, n);
    Some(p.eval_component(component, wo, wi, n) * (wi.dot(n) / pdf))
}

const STRATEGIES: [(&str, Selection); 3] = [
    ("Reflectance", Selection::Reflectance),
    (
        "ReflectanceWithAbsorption",
        Selection::ReflectanceWithAbsorption,
    ),
    ("Value", Selection::Value),
];

fn inputs(seed: u64) -> Vec<(f32, Vec2)> {
    let mut rng = Pcg32::new(seed, 1);
    (0..BATCH)
        .map(|_| (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32())))
        .collect()
}

/// Per-sample variance of the channel-mean albedo estimate over `count` samples.
fn estimate_variance(count: usize, mut estimate: impl FnMut(f32, Vec2) -> Vec3) -> (f64, f64) {
    let mut rng = Pcg32::new(2024, 9);
    let (mut sum, mut sum_sq) = (0.0f64, 0.0f64);
    for _ in 0..count {
        let (u_select, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
        let x = estimate(u_select, u).element_sum() as f64 / 3.0;
        sum += x;
        sum_sq += x * x;
    }
    let mean = sum / count as f64;
    (mean, sum_sq / count as f64 - mean * mean)
}

fn print_variance_table() {
    const COUNT: usize = 1_000_000;
    println!(
        "variance of the one-sample albedo estimate (channel mean), {COUNT} samples, seed 2024"
    );
    println!(
        "| scene | albedo | Reflectance | ReflectanceWithAbsorption | Value | Křivánek's notes (roulette) |"
    );
    println!("|---|---|---|---|---|---|");
    for scene in scenes() {
        let (p, wo, n) = (&scene.phong, scene.wo, Vec3::Z);
        let albedo = p.albedo(wo, n).element_sum() / 3.0;
        let mut row = format!("| {} | {albedo:.4} |", scene.name);
        for (_, selection) in STRATEGIES {
            let (_, var) = estimate_variance(COUNT, |us, u| {
                p.sample(wo, n, us, u, selection)
                    .map_or(Vec3::ZERO, |s| s.weight())
            });
            row += &format!(" {var:.4} |");
        }
        let (_, var) = estimate_variance(COUNT, |us, u| {
            notes_sample(p, wo, n, us, u).unwrap_or(Vec3::ZERO)
        });
        row += &format!(" {var:.4} |");
        println!("{row}");
    }
}

fn bench_brdf(c: &mut Criterion) {
    let n = Vec3::Z;
    let mut group = c.benchmark_group("brdf");
    group.throughput(Throughput::Elements(BATCH as u64));
    let draws = inputs(7);
    for scene in scenes().into_iter().take(2) {
        let p = scene.phong;
        let wo = scene.wo;
        let label = scene.name.split(' ').next().unwrap();
        group.throughput(Throughput::Elements(BATCH as u64));
        group.bench_function(format!("{label}/notes selection (baseline)"), |b| {
            b.iter(|| {
                let mut acc = Vec3::ZERO;
                for &(us, u) in &draws {
                    acc += notes_sample(&p, black_box(wo), n, us, u).unwrap_or(Vec3::ZERO);
                }
                acc
            })
        });
        for (name, selection) in STRATEGIES {
            group.bench_function(format!("{label}/sample {name}"), |b| {
                b.iter(|| {
                    let mut acc = Vec3::ZERO;
                    for &(us, u) in &draws {
                        if let Some(s) = p.sample(black_box(wo), n, us, u, selection) {
                            acc += s.weight();
                        }
                    }
                    acc
                })
            });
        }
        let directions: Vec<Vec3> = draws
            .iter()
            .filter_map(|&(us, u)| p.sample(wo, n, us, u, Selection::Reflectance).map(|s| s.wi))
            .collect();
        group.throughput(Throughput::Elements(directions.len() as u64));
        group.bench_function(format!("{label}/eval + pdf"), |b| {
            b.iter(|| {
                let mut acc = Vec3::ZERO;
                for &wi in &directions {
                    acc += p.eval(black_box(wo), wi, n) * p.pdf(wo, wi, n, Selection::Reflectance);
                }
                acc
            })
        });
    }
    group.finish();
}

/// `BRDF_INSTRUCTIONS=<kernel>:<count>` runs only `count` samples of one kernel and exits,
/// for instruction counts under callgrind (subtract a run with count 0):
/// `BRDF_INSTRUCTIONS=Value:100000 valgrind --tool=callgrind target/release/deps/brdf-*`.
fn count_instructions(spec: &str) {
    let (kernel, count) = spec.split_once(':').expect("kernel:count");
    let count: usize = count.parse().expect("count");
    let scene = &scenes()[0];
    let (p, wo, n) = (&scene.phong, scene.wo, Vec3::Z);
    let draws = inputs(7);
    let mut acc = Vec3::ZERO;
    for i in 0..count {
        let (us, u) = draws[i % BATCH];
        acc += match kernel {
            "notes" => notes_sample(p, black_box(wo), n, us, u).unwrap_or(Vec3::ZERO),
            "eval+pdf" => {
                let wi = Vec3::new(0.1 * u.x, 0.1 * u.y, 0.99).normalize();
                p.eval(black_box(wo), wi, n) * p.pdf(wo, wi, n, Selection::Reflectance)
            }
            name => {
                let selection = STRATEGIES.iter().find(|s| s.0 == name).expect("kernel").1;
                p.sample(black_box(wo), n, us, u, selection)
                    .map_or(Vec3::ZERO, |s| s.weight())
            }
        };
    }
    println!("{kernel} x {count}: {acc}");
}

fn main() {
    if let Ok(spec) = std::env::var("BRDF_INSTRUCTIONS") {
        count_instructions(&spec);
        return;
    }
    print_variance_table();
    let mut criterion = Criterion::default().configure_from_args();
    bench_brdf(&mut criterion);
    criterion.final_summary();
}

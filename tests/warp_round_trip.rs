//! Round trips `invert(sample(u)) ≈ u` and `sample(invert(x)) ≈ x`, within 1e-5 (max norm),
//! over 10⁶ points per warp from a fixed-seed `Pcg32`, away from the seams where a warp is
//! not one-to-one (φ = 0, the poles, the disk's centre, the clamped horizon of u₁ → 0).

use core::f64::consts::TAU;

use glam::{Vec2, Vec3};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

const POINTS: usize = 1_000_000;
const TOLERANCE: f32 = 1e-5;
/// Distance from a seam below which a point is skipped.
const SEAM: f32 = 1e-4;

fn random_u(rng: &mut Pcg32) -> Vec2 {
    Vec2::new(rng.next_f32(), rng.next_f32())
}

/// `u` away from the azimuth seam (`u₂ ≈ 0` or 1) and from `u₁ ≈ 0` and `u₁ ≈ 1`.
fn away_from_polar_seams(u: Vec2) -> bool {
    u.y > SEAM && u.y < 1.0 - SEAM && u.x > SEAM && u.x < 1.0 - SEAM
}

/// Checks `invert(sample(u)) ≈ u` over `POINTS` random `u` that pass `keep`.
fn check_u_round_trip<T>(
    name: &str,
    seed: u64,
    keep: impl Fn(Vec2) -> bool,
    sample: impl Fn(Vec2) -> T,
    invert: impl Fn(T) -> Vec2,
) {
    let mut rng = Pcg32::new(seed, 1);
    let (mut worst, mut checked) = (0.0f32, 0usize);
    for _ in 0..POINTS {
        let u = random_u(&mut rng);
        if !keep(u) {
            continue;
        }
        checked += 1;
        let back = invert(sample(u));
        let error = (back - u).abs().max_element();
        assert!(
            error <= TOLERANCE,
            "{name}: u = {u} came back as {back} (error {error})"
        );
        worst = worst.max(error);
    }
    assert!(
        checked > POINTS * 9 / 10,
        "{name}: only {checked} points checked"
    );
    if std::env::var_os("ROUND_TRIP_VERBOSE").is_some() {
        eprintln!("{name}: worst |invert(sample(u)) − u| = {worst:e}");
    }
}

#[test]
fn disks_invert_their_samples() {
    let away_from_centre = |u: Vec2| away_from_polar_seams(u);
    check_u_round_trip(
        "polar disk",
        1,
        away_from_centre,
        sample_uniform_disk_polar,
        invert_uniform_disk_polar,
    );
    let away_from_centre = |u: Vec2| (u - Vec2::splat(0.5)).abs().max_element() > SEAM;
    check_u_round_trip(
        "concentric disk",
        2,
        away_from_centre,
        sample_uniform_disk_concentric,
        invert_uniform_disk_concentric,
    );
}

#[test]
fn hemispheres_and_sphere_invert_their_samples() {
    let keep = away_from_polar_seams;
    check_u_round_trip(
        "uniform hemisphere",
        3,
        keep,
        sample_uniform_hemisphere,
        invert_uniform_hemisphere,
    );
    let away_from_pole = |u: Vec2| (u - Vec2::splat(0.5)).abs().max_element() > SEAM;
    check_u_round_trip(
        "cosine hemisphere",
        4,
        away_from_pole,
        sample_cosine_hemisphere,
        invert_cosine_hemisphere,
    );
    check_u_round_trip(
        "cosine polar",
        5,
        keep,
        sample_cosine_hemisphere_polar,
        invert_cosine_hemisphere_polar,
    );
    check_u_round_trip(
        "sphere",
        6,
        keep,
        sample_uniform_sphere,
        invert_uniform_sphere,
    );
}

#[test]
fn phong_lobes_invert_their_samples_up_to_exponent_a_million() {
    for (k, &n) in [0.0f32, 1.0, 10.0, 100.0, 1e3, 1e4, 1e6].iter().enumerate() {
        check_u_round_trip(
            &format!("phong n = {n}"),
            10 + k as u64,
            away_from_polar_seams,
            |u| sample_phong_lobe(u, n),
            |w| invert_phong_lobe(w, n),
        );
    }
}

#[test]
fn cones_and_triangles_invert_their_samples() {
    for (k, &c) in [-1.0f32, 0.0, 0.5, 0.99, 0.9999].iter().enumerate() {
        check_u_round_trip(
            &format!("cone {c}"),
            20 + k as u64,
            away_from_polar_seams,
            |u| sample_uniform_cone(u, c),
            |w| invert_uniform_cone(w, c),
        );
    }
    for (k, &h) in [1.5e-12f32, 1e-7, 4e-5, 0.3, 2.0].iter().enumerate() {
        check_u_round_trip(
            &format!("cap {h}"),
            35 + k as u64,
            away_from_polar_seams,
            |u| sample_uniform_cap(u, h),
            |w| invert_uniform_cap(w, h),
        );
    }
    check_u_round_trip(
        "triangle",
        30,
        |_| true,
        sample_uniform_triangle,
        invert_uniform_triangle,
    );
}

/// A direction with `cos θ = z` and azimuth `2π t`, built in f64.
fn direction(z: f64, t: f64) -> Vec3 {
    let r = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
    let (sin, cos) = (TAU * t).sin_cos();
    Vec3::new((r * cos) as f32, (r * sin) as f32, z as f32)
}

/// Checks `sample(invert(x)) ≈ x` over `POINTS` points `x = make(a, b)` from uniform `a, b`
/// (in `[SEAM, 1 − SEAM]`, away from the seams).
fn check_x_round_trip<T: Copy + core::fmt::Debug>(
    name: &str,
    seed: u64,
    make: impl Fn(f64, f64) -> T,
    distance: impl Fn(T, T) -> f32,
    sample: impl Fn(Vec2) -> T,
    invert: impl Fn(T) -> Vec2,
) {
    let mut rng = Pcg32::new(seed, 2);
    let inner = |v: f64| SEAM as f64 + (1.0 - 2.0 * SEAM as f64) * v;
    for _ in 0..POINTS {
        let x = make(inner(rng.next_f64()), inner(rng.next_f64()));
        let back = sample(invert(x));
        let error = distance(back, x);
        assert!(
            error <= TOLERANCE,
            "{name}: x = {x:?} came back as {back:?} (error {error})"
        );
    }
}

fn vec3_distance(a: Vec3, b: Vec3) -> f32 {
    (a - b).abs().max_element()
}

#[test]
fn disk_and_triangle_samples_reproduce_their_points() {
    let disk_point = |a: f64, b: f64| {
        let (r, (sin, cos)) = (a.sqrt(), (TAU * b).sin_cos());
        Vec2::new((r * cos) as f32, (r * sin) as f32)
    };
    let distance = |a: Vec2, b: Vec2| (a - b).abs().max_element();
    check_x_round_trip(
        "polar disk",
        40,
        disk_point,
        distance,
        sample_uniform_disk_polar,
        invert_uniform_disk_polar,
    );
    check_x_round_trip(
        "concentric disk",
        41,
        disk_point,
        distance,
        sample_uniform_disk_concentric,
        invert_uniform_disk_concentric,
    );
    let barycentric = |a: f64, b: f64| {
        let (b0, b1) = (1.0 - a.sqrt(), b * a.sqrt());
        Vec3::new(b0 as f32, b1 as f32, (1.0 - b0 - b1) as f32)
    };
    check_x_round_trip(
        "triangle",
        42,
        barycentric,
        vec3_distance,
        sample_uniform_triangle,
        invert_uniform_triangle,
    );
}

#[test]
fn direction_samples_reproduce_their_directions() {
    // z from 10⁻³: the polar cosine map never returns z < 2⁻¹² (its zero-pdf guard).
    let hemisphere = |a: f64, b: f64| direction(1e-3 + (1.0 - 1e-3) * a, b);
    let sphere = |a: f64, b: f64| direction(2.0 * a - 1.0, b);
    check_x_round_trip(
        "uniform hemisphere",
        50,
        hemisphere,
        vec3_distance,
        sample_uniform_hemisphere,
        invert_uniform_hemisphere,
    );
    // The concentric lift reaches the horizon at u → 0 and u → 1 along the square's edges,
    // where an f32 u is spaced 2⁻²⁴ apart, so 1 − r moves in steps of ~2⁻²³ and z = √(2(1 − r))
    // in steps of ~2⁻²³/z: a grazing z is reproducible to 1e-5 only for z ≳ 0.02. Points
    // start at z = 0.05 for this warp (the polar variant is coarse at the pole instead).
    let above_grazing = |a: f64, b: f64| direction(0.05 + 0.95 * a, b);
    check_x_round_trip(
        "cosine hemisphere",
        51,
        above_grazing,
        vec3_distance,
        sample_cosine_hemisphere,
        invert_cosine_hemisphere,
    );
    check_x_round_trip(
        "cosine polar",
        52,
        hemisphere,
        vec3_distance,
        sample_cosine_hemisphere_polar,
        invert_cosine_hemisphere_polar,
    );
    check_x_round_trip(
        "sphere",
        53,
        sphere,
        vec3_distance,
        sample_uniform_sphere,
        invert_uniform_sphere,
    );
    for (k, &c) in [-1.0f32, 0.5, 0.9999].iter().enumerate() {
        let cap = |a: f64, b: f64| direction(c as f64 + a * (1.0 - c as f64), b);
        let sample = |u| sample_uniform_cone(u, c);
        let invert = |w| invert_uniform_cone(w, c);
        check_x_round_trip(
            &format!("cone {c}"),
            54 + k as u64,
            cap,
            vec3_distance,
            sample,
            invert,
        );
    }
    for (k, &n) in [0.0f32, 10.0, 1e3, 1e6].iter().enumerate() {
        // Directions of the lobe's image: cos α = a^{1/(n+1)} for a in [1e-4, 1 − 1e-4].
        let lobe = |a: f64, b: f64| direction(a.powf(1.0 / (n as f64 + 1.0)), b);
        let sample = |u| sample_phong_lobe(u, n);
        let invert = |w| invert_phong_lobe(w, n);
        check_x_round_trip(
            &format!("phong {n}"),
            60 + k as u64,
            lobe,
            vec3_distance,
            sample,
            invert,
        );
    }
}

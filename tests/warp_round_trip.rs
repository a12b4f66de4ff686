//! Round trips of every warp of the table (`tests/support/warps.rs`), within 1e-5 (max norm),
//! over 10⁶ points per warp and parameter case from a fixed-seed `Pcg32` (seeds
//! `16·row + case`): `invert(sample(u)) ≈ u` for every warp, and `sample(invert(x)) ≈ x` for
//! the warps whose row gives points `x` of their region.
//!
//! `u` stays away from the seams where a warp is not one-to-one: `[10⁻⁴, 1 − 10⁻⁴]` per
//! coordinate (the azimuth seam, the poles, the `2⁻²⁴` floor that keeps pdfs positive), or
//! only `10⁻⁴` from the centre for the concentric maps, or nothing for the triangle. The
//! parameters are chosen so that the `f32` spacing of `x` times the density of `u` per unit `x`
//! stays below the tolerance: `x` is an `f32`, so `normal(10, 0.01)` (spacing 10⁻⁶, density
//! ~40) cannot come back to 1e-5 in any implementation.

#[path = "support/warps.rs"]
mod warps;

use core::fmt::Debug;

use glam::{Vec2, Vec3};
use vzorek::rng::Pcg32;
use vzorek::warp::*;
use warps::{Map, Seam, Trio, warps};

const POINTS: usize = 1_000_000;
const TOLERANCE: f32 = 1e-5;
/// Distance from a seam below which a point is skipped.
const SEAM: f32 = 1e-4;

fn inner(u: f32) -> f32 {
    SEAM + (1.0 - 2.0 * SEAM) * u
}

/// The uniform argument of a warp: `f32` or `Vec2`.
trait Uniform: Copy + Debug {
    /// A uniform `u` that the seam keeps, or `None`.
    fn draw(rng: &mut Pcg32, seam: Seam) -> Option<Self>;
    fn distance(self, other: Self) -> f32;
}

impl Uniform for f32 {
    fn draw(rng: &mut Pcg32, _: Seam) -> Option<f32> {
        Some(inner(rng.next_f32()))
    }
    fn distance(self, other: f32) -> f32 {
        (self - other).abs()
    }
}

impl Uniform for Vec2 {
    fn draw(rng: &mut Pcg32, seam: Seam) -> Option<Vec2> {
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        match seam {
            Seam::Edges => Some(Vec2::new(inner(u.x), inner(u.y))),
            Seam::Centre => ((u - Vec2::splat(0.5)).abs().max_element() > SEAM).then_some(u),
            Seam::None => Some(u),
        }
    }
    fn distance(self, other: Vec2) -> f32 {
        (self - other).abs().max_element()
    }
}

/// A warp's result: `f32`, `Vec2` or `Vec3`, compared in the max norm.
trait Point: Copy + Debug {
    fn distance(self, other: Self) -> f32;
}

impl Point for f32 {
    fn distance(self, other: f32) -> f32 {
        (self - other).abs()
    }
}

impl Point for Vec2 {
    fn distance(self, other: Vec2) -> f32 {
        (self - other).abs().max_element()
    }
}

impl Point for Vec3 {
    fn distance(self, other: Vec3) -> f32 {
        (self - other).abs().max_element()
    }
}

/// `invert(sample(u)) ≈ u` over `POINTS` random `u` the seam keeps (at least 90 %).
fn check_u<U: Uniform, P: Point>(name: &str, seed: u64, seam: Seam, p: &[f32], trio: &Trio<U, P>) {
    let mut rng = Pcg32::new(seed, 1);
    let (mut worst, mut checked) = (0.0f32, 0usize);
    for _ in 0..POINTS {
        let Some(u) = U::draw(&mut rng, seam) else {
            continue;
        };
        checked += 1;
        let x = (trio.sample)(p, u);
        let back = (trio.invert)(p, x);
        let error = back.distance(u);
        assert!(
            error <= TOLERANCE,
            "{name}: u = {u:?} → x = {x:?} → {back:?} (error {error})"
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

/// `sample(invert(x)) ≈ x` over `POINTS` points `x = points(a, b)` from uniform `a, b` in
/// `[SEAM, 1 − SEAM]`.
fn check_x<U: Uniform, P: Point>(name: &str, seed: u64, p: &[f32], trio: &Trio<U, P>) {
    let Some(points) = trio.points else {
        return;
    };
    let mut rng = Pcg32::new(seed, 2);
    let inner = |v: f64| SEAM as f64 + (1.0 - 2.0 * SEAM as f64) * v;
    for _ in 0..POINTS {
        let x = points(p, inner(rng.next_f64()), inner(rng.next_f64()));
        let back = (trio.sample)(p, (trio.invert)(p, x));
        let error = back.distance(x);
        assert!(
            error <= TOLERANCE,
            "{name}: x = {x:?} came back as {back:?} (error {error})"
        );
    }
}

/// Both round trips of every round-trip case of the table's warps that `shape` accepts.
fn table_round_trips(shape: impl Fn(&Map) -> bool) {
    for (row, warp) in warps().iter().enumerate() {
        if !shape(&warp.map) {
            continue;
        }
        for (case, p) in warp.round_trip.iter().enumerate() {
            let (name, seed) = (warp.label(p), 16 * row as u64 + case as u64);
            match &warp.map {
                Map::Line(t) => check_u(&name, seed, warp.seam, p, t),
                Map::Plane(t) => {
                    check_u(&name, seed, warp.seam, p, t);
                    check_x(&name, seed, p, t);
                }
                Map::Space(t) => {
                    check_u(&name, seed, warp.seam, p, t);
                    check_x(&name, seed, p, t);
                }
            }
        }
    }
}

#[test]
fn line_warps_invert_their_samples() {
    table_round_trips(|map| matches!(map, Map::Line(_)));
}

#[test]
fn plane_warps_invert_their_samples_and_reproduce_their_points() {
    table_round_trips(|map| matches!(map, Map::Plane(_)));
}

#[test]
fn direction_and_triangle_warps_invert_their_samples_and_reproduce_their_points() {
    table_round_trips(|map| matches!(map, Map::Space(_)));
}

#[test]
fn smoothstep_newton_reaches_f32_precision_at_every_f32_step_of_u() {
    // Every u = k·2⁻²⁴ (the f32 view of every 0.32 fraction's top 24 bits): the CDF at the
    // returned t matches u to within a few ulps of u, so four Newton steps suffice everywhere.
    let mut worst = 0.0f64;
    for k in 1u32..(1 << 24) {
        let u = k as f32 / 16_777_216.0;
        let t = sample_smoothstep(0.0, 1.0, u) as f64;
        let cdf = 2.0 * t * t * t - t * t * t * t;
        let error = (cdf - u as f64).abs() / (u as f64).max(1e-3);
        worst = worst.max(error);
    }
    assert!(worst < 1e-6, "worst relative CDF error {worst:e}");
}

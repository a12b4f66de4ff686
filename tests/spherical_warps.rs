//! Spherical triangles (Arvo 1995) and rectangles (Ureña et al. 2013): χ² of the sampled
//! directions against the uniform density `1/Ω`, a wrong density that must fail, solid angles
//! against independent formulas, inverse round trips and the documented declines.
//!
//! χ² protocol (as `tests/warp_chi2.rs`): 10⁶ samples from `Pcg32` with a fixed seed per
//! run, cells expecting < 5 pooled, overall significance 0.01 Šidák-corrected over
//! `PASSING_TESTS`. The directions are histogrammed where the light lies: a triangle's in its
//! barycentric coordinates (`chi2::Triangle`, 101 × 101), a rectangle's in `(s, t)`
//! (`chi2::UnitSquare`, 101 × 101), the ray from the shading point meeting the light there.
//! The density of `1/Ω` per steradian in those coordinates is `(1/Ω) · |cos θ_l|/d² · dA/d(s, t)`,
//! smooth over the light, so the harness's quadrature is exact to 10⁻⁶ where a histogram on
//! the sphere would cut the triangle's edges through its cells.
#![cfg(feature = "alloc")]

#[path = "support/chi2.rs"]
mod chi2_support;
use chi2_support::assert_chi2_passes;
use glam::{Vec2, Vec3};
use vzorek::chi2::{Chi2Failure, Chi2Report, Chi2Test, Triangle, UnitSquare};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

/// 4 triangle and 4 rectangle configurations.
const PASSING_TESTS: usize = 8;

fn protocol(seed: u64) -> Chi2Test {
    Chi2Test {
        seed,
        tests: PASSING_TESTS,
        ..Chi2Test::default()
    }
}

fn uniform_2d(rng: &mut Pcg32) -> Vec2 {
    Vec2::new(rng.next_f32(), rng.next_f32())
}

/// A minimal f64 vector for the reference computations (the library's glam has no f64).
#[derive(Debug, Clone, Copy, PartialEq)]
struct DVec3 {
    x: f64,
    y: f64,
    z: f64,
}

impl DVec3 {
    fn dot(self, o: DVec3) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    fn cross(self, o: DVec3) -> DVec3 {
        DVec3 {
            x: self.y * o.z - self.z * o.y,
            y: self.z * o.x - self.x * o.z,
            z: self.x * o.y - self.y * o.x,
        }
    }
    fn length_squared(self) -> f64 {
        self.dot(self)
    }
    fn length(self) -> f64 {
        self.length_squared().sqrt()
    }
    fn normalize(self) -> DVec3 {
        self * (1.0 / self.length())
    }
}

impl std::ops::Add for DVec3 {
    type Output = DVec3;
    fn add(self, o: DVec3) -> DVec3 {
        DVec3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl std::ops::Sub for DVec3 {
    type Output = DVec3;
    fn sub(self, o: DVec3) -> DVec3 {
        DVec3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl std::ops::Mul<f64> for DVec3 {
    type Output = DVec3;
    fn mul(self, k: f64) -> DVec3 {
        DVec3 {
            x: self.x * k,
            y: self.y * k,
            z: self.z * k,
        }
    }
}

fn d(v: Vec3) -> DVec3 {
    DVec3 {
        x: v.x as f64,
        y: v.y as f64,
        z: v.z as f64,
    }
}

/// Triangles as (p0, p1, p2) seen from the origin, by name.
fn triangles() -> [(&'static str, [Vec3; 3]); 4] {
    [
        // Near: 0.2 above the interior of a triangle of side ≈ 1.5, Ω ≈ 5.
        (
            "near",
            [
                Vec3::new(-0.8, -0.5, 0.2),
                Vec3::new(0.9, -0.6, 0.2),
                Vec3::new(0.1, 0.9, 0.2),
            ],
        ),
        // Far: a unit right triangle 40 away, Ω ≈ 3·10⁻⁴, three times the lower bound.
        (
            "far",
            [
                Vec3::new(0.0, 0.0, 40.0),
                Vec3::new(1.0, 0.0, 40.0),
                Vec3::new(0.0, 1.0, 40.0),
            ],
        ),
        // Grazing: the shading point 0.02 below the plane z = 0.02, beside the triangle.
        (
            "grazing",
            [
                Vec3::new(0.3, -0.5, 0.02),
                Vec3::new(1.5, 0.0, 0.02),
                Vec3::new(0.4, 0.7, 0.02),
            ],
        ),
        // Thin: a sliver 1 long and 0.01 wide at distance 0.3.
        (
            "thin",
            [
                Vec3::new(-0.5, 0.0, 0.3),
                Vec3::new(0.5, 0.0, 0.3),
                Vec3::new(0.0, 0.01, 0.3),
            ],
        ),
    ]
}

/// Rectangles as (corner, ex, ey) seen from the origin.
fn rectangles() -> [(&'static str, [Vec3; 3]); 4] {
    [
        (
            "near",
            [
                Vec3::new(-0.5, -0.6, 0.1),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 1.2, 0.0),
            ],
        ),
        // Far and tilted: a unit square 18 away, Ω ≈ 2.6·10⁻³.
        (
            "far",
            [
                Vec3::new(3.0, 2.0, 18.0),
                Vec3::new(0.8, 0.0, 0.6),
                Vec3::new(0.0, 1.0, 0.0),
            ],
        ),
        (
            "grazing",
            [
                Vec3::new(0.2, -0.5, 0.02),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
        ),
        (
            "thin",
            [
                Vec3::new(-0.5, 0.0, 0.5),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 0.01, 0.0),
            ],
        ),
    ]
}

/// Where the ray from the origin along `w` meets the plane through `p0` with normal `n`.
fn hit(p0: DVec3, n: DVec3, w: Vec3) -> DVec3 {
    let w = d(w);
    w * (p0.dot(n) / w.dot(n))
}

/// The density per unit of light parameter of a direction density `per_sr` at light point `p`
/// with light normal `n` (unit) and parameter Jacobian `dA_dparam`.
fn to_light_density(per_sr: f64, p: DVec3, n: DVec3, da_dparam: f64) -> f64 {
    let distance2 = p.length_squared();
    per_sr * (p.normalize().dot(n)).abs() / distance2 * da_dparam
}

/// The barycentric point `(1 − b₁ − b₂, b₁, b₂)` in `f32`, with `b₁` kept within
/// `1 − f32(b₀)` so that `chi2::Triangle` (which reads `b₁/(1 − b₀)`) does not see a point on an
/// edge as outside merely because `b₀` was rounded to `f32`.
fn barycentric(b1: f64, b2: f64) -> Vec3 {
    let b0 = (1.0 - b1 - b2) as f32;
    let b1 = b1.min(1.0 - b0 as f64);
    Vec3::new(b0, b1 as f32, b2 as f32)
}

/// χ² of `sample_spherical_triangle` in barycentrics against `pdf_per_sr`.
fn triangle_report(seed: u64, v: [Vec3; 3], pdf_per_sr: impl Fn() -> f64) -> Chi2Report {
    let [p0, p1, p2] = v.map(d);
    let (e1, e2) = (p1 - p0, p2 - p0);
    let cross = e1.cross(e2);
    let (n, twice_area) = (cross.normalize(), cross.length());
    let domain = Triangle::new(101, 101).unwrap();
    protocol(seed).run(
        &domain,
        |rng| {
            let s = sample_spherical_triangle(v[0], v[1], v[2], uniform_2d(rng)).unwrap();
            // Barycentrics of the hit point: solve p − p0 = b1 e1 + b2 e2.
            let q = hit(p0, n, s.direction) - p0;
            let b1 = q.cross(e2).dot(n) / twice_area;
            let b2 = e1.cross(q).dot(n) / twice_area;
            barycentric(b1, b2)
        },
        |b: Vec3| {
            let p = p0 + e1 * b.y as f64 + e2 * b.z as f64;
            to_light_density(pdf_per_sr(), p, n, twice_area) as f32
        },
    )
}

fn rectangle_report(seed: u64, r: [Vec3; 3], pdf_per_sr: impl Fn() -> f64) -> Chi2Report {
    let [corner, ex, ey] = r.map(d);
    let cross = ex.cross(ey);
    let (n, area) = (cross.normalize(), cross.length());
    let domain = UnitSquare::new(101, 101).unwrap();
    protocol(seed).run(
        &domain,
        |rng| {
            let s = sample_spherical_rectangle(r[0], r[1], r[2], uniform_2d(rng)).unwrap();
            let q = hit(corner, n, s.direction) - corner;
            Vec2::new(
                (q.dot(ex) / ex.length_squared()) as f32,
                (q.dot(ey) / ey.length_squared()) as f32,
            )
        },
        |st: Vec2| {
            let p = corner + ex * st.x as f64 + ey * st.y as f64;
            to_light_density(pdf_per_sr(), p, n, area) as f32
        },
    )
}

#[test]
fn spherical_triangle_directions_are_uniform_in_solid_angle_near_far_grazing_and_thin() {
    for (k, (name, v)) in triangles().into_iter().enumerate() {
        let pdf = pdf_spherical_triangle(v[0], v[1], v[2]) as f64;
        assert!(pdf > 0.0, "{name}: the sampler declines");
        let report = triangle_report(500 + k as u64, v, || pdf);
        assert_chi2_passes(
            &report,
            &format!("spherical triangle, {name} (Ω = {})", 1.0 / pdf),
        );
    }
}

#[test]
fn spherical_rectangle_directions_are_uniform_in_solid_angle_near_far_grazing_and_thin() {
    for (k, (name, r)) in rectangles().into_iter().enumerate() {
        let pdf = pdf_spherical_rectangle(r[0], r[1], r[2]) as f64;
        assert!(pdf > 0.0, "{name}: the sampler declines");
        let report = rectangle_report(510 + k as u64, r, || pdf);
        assert_chi2_passes(
            &report,
            &format!("spherical rectangle, {name} (Ω = {})", 1.0 / pdf),
        );
    }
}

#[test]
fn spherical_triangle_tested_against_the_area_density_is_rejected() {
    // Claiming the directions are uniform by area (density 1/A · d²/cos per sr, here the
    // barycentric density 2) is wrong for a near light: χ² must say so.
    let (_, v) = triangles()[0];
    let [p0, p1, p2] = v.map(d);
    let twice_area = (p1 - p0).cross(p2 - p0).length();
    let n = (p1 - p0).cross(p2 - p0).normalize();
    let report = protocol(520).run(
        &Triangle::new(101, 101).unwrap(),
        |rng| {
            let s = sample_spherical_triangle(v[0], v[1], v[2], uniform_2d(rng)).unwrap();
            let q = hit(p0, n, s.direction) - p0;
            let b1 = q.cross(p2 - p0).dot(n) / twice_area;
            let b2 = (p1 - p0).cross(q).dot(n) / twice_area;
            barycentric(b1, b2)
        },
        pdf_uniform_triangle,
    );
    match report.verdict {
        Err(Chi2Failure::Rejected { outcome, .. }) => assert!(outcome.p_value < 1e-12),
        other => panic!("the area density was not rejected: {other:?}"),
    }
}

#[test]
fn spherical_rectangle_with_a_one_percent_solid_angle_error_is_rejected() {
    // A 1 % error in Ω (what the angle sum's cancellation would cost below 10⁻⁵ sr) fails the
    // normalisation; with that check off, the statistic alone does not see a constant
    // factor, which is why the harness checks the integral.
    let (_, r) = rectangles()[0];
    let pdf = pdf_spherical_rectangle(r[0], r[1], r[2]) as f64 * 1.01;
    let report = rectangle_report(521, r, || pdf);
    match report.verdict {
        Err(Chi2Failure::PdfNotNormalized { integral }) => assert!((integral - 1.01).abs() < 1e-3),
        other => panic!("expected PdfNotNormalized, got {other:?}"),
    }
}

/// Van Oosterom & Strackee in f64 on the given vertices.
fn solid_angle_vos(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let numerator = a.dot(b.cross(c)).abs();
    let denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    2.0 * numerator.atan2(denominator)
}

/// Girard's theorem in f64: the angle sum minus π, the angles between the edge planes.
fn solid_angle_girard(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (a, b, c) = (a.normalize(), b.normalize(), c.normalize());
    let angle = |p: DVec3, q: DVec3, r: DVec3| {
        let t1 = (q - p * p.dot(q)).normalize();
        let t2 = (r - p * p.dot(r)).normalize();
        t1.dot(t2).clamp(-1.0, 1.0).acos()
    };
    angle(a, b, c) + angle(b, c, a) + angle(c, a, b) - std::f64::consts::PI
}

fn random_vertex(rng: &mut Pcg32, scale: f32) -> Vec3 {
    Vec3::new(
        rng.next_f32() - 0.5,
        rng.next_f32() - 0.5,
        rng.next_f32() + 0.05,
    ) * scale
}

#[test]
fn spherical_triangle_solid_angle_matches_van_oosterom_strackee_and_girard_in_f64() {
    let mut rng = Pcg32::new(7, 1);
    let mut checked = 0;
    for k in 0..20_000 {
        let scale = [0.3, 1.0, 3.0, 10.0][k % 4];
        let offset = Vec3::new(0.0, 0.0, [0.0, 0.5, 5.0, 20.0][(k / 4) % 4]);
        let v = [0; 3].map(|_| random_vertex(&mut rng, scale) + offset);
        let (a, b, c) = (d(v[0]), d(v[1]), d(v[2]));
        let vos = solid_angle_vos(a, b, c);
        let girard = solid_angle_girard(a, b, c);
        assert!(
            (vos - girard).abs() < 1e-9 * (1.0 + vos),
            "{vos} vs {girard}"
        );
        let pdf = pdf_spherical_triangle(v[0], v[1], v[2]) as f64;
        if (2e-4..=6.0).contains(&vos) {
            assert!(pdf > 0.0, "declined Ω = {vos}");
            // f32 arithmetic on f32 vertices: the triple product A·((B − A) × (C − A)) loses
            // digits as the triangle turns edge-on (|cos| of its normal with A small), so the
            // tolerance is 2·10⁻⁵ + 10⁻⁶/|cos|, the conditioning of that product.
            let normal = (b - a).cross(c - a).normalize();
            let cos_view = a.normalize().dot(normal).abs();
            let tolerance = 2e-5 + 1e-6 / cos_view;
            let relative = (1.0 / pdf - vos).abs() / vos;
            assert!(
                relative < tolerance,
                "Ω = {vos}, |cos| = {cos_view}: 1/pdf = {}, relative {relative}",
                1.0 / pdf
            );
            checked += 1;
        }
        let omega = spherical_triangle_solid_angle(v[0], v[1], v[2]) as f64;
        let normal = (b - a).cross(c - a).normalize();
        let cos_view = a.normalize().dot(normal).abs();
        let tolerance = (2e-5 + 1e-6 / cos_view) * vos + 1e-7;
        assert!(
            (omega - vos).abs() <= tolerance,
            "{omega} vs {vos}, |cos| = {cos_view}"
        );
    }
    assert!(checked > 10_000, "{checked}");
}

#[test]
fn spherical_rectangle_solid_angle_equals_the_sum_of_its_two_triangles() {
    let mut rng = Pcg32::new(8, 1);
    let mut checked = 0;
    for _ in 0..20_000 {
        let corner = Vec3::new(
            rng.next_f32() * 4.0 - 2.0,
            rng.next_f32() * 4.0 - 2.0,
            rng.next_f32() * 6.0 - 3.0,
        );
        let angle = rng.next_f32() * std::f32::consts::TAU;
        let tilt = rng.next_f32() * 1.5;
        let ex = Vec3::new(angle.cos(), angle.sin(), 0.0) * (0.05 + rng.next_f32() * 2.0);
        let ey_dir = Vec3::new(
            -angle.sin() * tilt.cos(),
            angle.cos() * tilt.cos(),
            tilt.sin(),
        );
        let ey = ey_dir * (0.05 + rng.next_f32() * 2.0);
        let [c, x, y] = [corner, ex, ey].map(d);
        let two = solid_angle_vos(c, c + x, c + x + y) + solid_angle_vos(c, c + x + y, c + y);
        let pdf = pdf_spherical_rectangle(corner, ex, ey) as f64;
        if (1.1e-3..=6.0).contains(&two) {
            assert!(pdf > 0.0, "declined Ω = {two}");
            let relative = (1.0 / pdf - two).abs() / two;
            assert!(
                relative < 5e-4,
                "Ω = {two}: 1/pdf = {}, relative {relative}",
                1.0 / pdf
            );
            checked += 1;
        } else if two < 0.9e-3 {
            assert_eq!(pdf, 0.0, "Ω = {two} should be declined");
        }
    }
    assert!(checked > 5_000, "{checked}");
}

#[test]
fn spherical_triangle_and_rectangle_inverses_round_trip() {
    let mut rng = Pcg32::new(9, 1);
    let mut worst = (0.0f32, 0.0f32);
    for (_, v) in triangles() {
        for _ in 0..20_000 {
            let u = uniform_2d(&mut rng);
            let s = sample_spherical_triangle(v[0], v[1], v[2], u).unwrap();
            let back = invert_spherical_triangle(v[0], v[1], v[2], s.direction);
            worst.0 = worst.0.max((back - u).abs().max_element());
        }
    }
    for (_, r) in rectangles() {
        for _ in 0..20_000 {
            let u = uniform_2d(&mut rng);
            let s = sample_spherical_rectangle(r[0], r[1], r[2], u).unwrap();
            let back = invert_spherical_rectangle(r[0], r[1], r[2], s.direction);
            worst.1 = worst.1.max((back - u).abs().max_element());
        }
    }
    assert!(
        worst.0 < 1e-4 && worst.1 < 3e-4,
        "worst |u − invert(sample(u))|: {worst:?}"
    );
}

#[test]
fn degenerate_tiny_and_coplanar_lights_are_declined_not_nan() {
    let u = Vec2::new(0.3, 0.7);
    let cases_triangle = [
        // Collinear, coincident, a zero vertex, far beyond the bound, shading point in the
        // plane outside and inside the triangle.
        [Vec3::X, Vec3::X * 2.0, Vec3::X * 3.0],
        [Vec3::Z, Vec3::Z, Vec3::new(0.0, 1.0, 1.0)],
        [Vec3::ZERO, Vec3::X, Vec3::Y],
        [
            Vec3::new(0.0, 0.0, 1e3),
            Vec3::new(1.0, 0.0, 1e3),
            Vec3::new(0.0, 1.0, 1e3),
        ],
        [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(2.0, 0.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
        ],
        [
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ],
        [Vec3::NAN, Vec3::X, Vec3::Y],
    ];
    for v in cases_triangle {
        assert!(
            sample_spherical_triangle(v[0], v[1], v[2], u).is_none(),
            "{v:?}"
        );
        assert_eq!(pdf_spherical_triangle(v[0], v[1], v[2]), 0.0, "{v:?}");
        assert_eq!(
            invert_spherical_triangle(v[0], v[1], v[2], Vec3::Z),
            Vec2::ZERO
        );
    }
    let cases_rectangle = [
        [Vec3::new(-1.0, -1.0, 0.0), Vec3::X * 2.0, Vec3::Y * 2.0], // point in the plane
        [Vec3::new(0.0, 0.0, 1e3), Vec3::X, Vec3::Y],               // far: Ω = 10⁻⁶
        [Vec3::Z, Vec3::X, Vec3::new(1.0, 1.0, 0.0)],               // sheared
        [Vec3::Z, Vec3::ZERO, Vec3::Y],                             // zero edge
        [Vec3::Z, Vec3::X * f32::INFINITY, Vec3::Y],
    ];
    for r in cases_rectangle {
        assert!(
            sample_spherical_rectangle(r[0], r[1], r[2], u).is_none(),
            "{r:?}"
        );
        assert_eq!(pdf_spherical_rectangle(r[0], r[1], r[2]), 0.0, "{r:?}");
        assert_eq!(
            invert_spherical_rectangle(r[0], r[1], r[2], Vec3::Z),
            Vec2::ZERO
        );
    }
}

//! GGX and the spherical light warps at their edges: special floats, arbitrary bit patterns,
//! α at both ends of its range, `wo` at and below the horizon, degenerate lights; inverse round
//! trips of the visible-normal maps; the normalisation of `D`.
//!
//! Every result must be finite and in its domain, a returned normal or direction must have a
//! positive finite density, and nothing may panic.

use glam::{Vec2, Vec3};
use vzorek::microfacet::{GGX_ALPHA_MAX, GGX_ALPHA_MIN, Ggx};
use vzorek::rng::Pcg32;
use vzorek::warp::*;

const SPECIAL: [f32; 16] = [
    0.0,
    -0.0,
    f32::from_bits(1),
    f32::MIN_POSITIVE,
    1.0e-30,
    vzorek::ONE_MINUS_EPSILON,
    1.0,
    1.0 + f32::EPSILON,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    -f32::MAX,
    -1.0,
    0.5,
    2.0,
];

fn special_vec3s() -> impl Iterator<Item = Vec3> {
    SPECIAL.iter().flat_map(|&x| {
        SPECIAL
            .iter()
            .flat_map(move |&y| SPECIAL.iter().map(move |&z| Vec3::new(x, y, z)))
    })
}

fn special_pairs() -> impl Iterator<Item = Vec2> {
    SPECIAL
        .iter()
        .flat_map(|&a| SPECIAL.iter().map(move |&b| Vec2::new(a, b)))
}

fn roughnesses() -> [Ggx; 6] {
    [
        Ggx::new(GGX_ALPHA_MIN, GGX_ALPHA_MIN).unwrap(),
        Ggx::new(GGX_ALPHA_MIN, GGX_ALPHA_MAX).unwrap(),
        Ggx::new(0.01, 0.01).unwrap(),
        Ggx::new(0.3, 0.05).unwrap(),
        Ggx::new(1.0, 1.0).unwrap(),
        Ggx::new(GGX_ALPHA_MAX, GGX_ALPHA_MAX).unwrap(),
    ]
}

fn assert_normal(h: Vec3, what: &str) {
    assert!(
        h.is_finite() && h.z > 0.0 && (h.length() - 1.0).abs() < 2e-6,
        "{what}: {h}"
    );
}

fn assert_unit_square(u: Vec2, what: &str) {
    assert!(
        (0.0..1.0).contains(&u.x) && (0.0..1.0).contains(&u.y),
        "{what}: {u}"
    );
}

#[test]
fn ggx_new_rejects_non_finite_and_out_of_range_roughness_naming_the_axis() {
    use vzorek::Error;
    for (alpha, index) in [((f32::NAN, 0.1), 0), ((0.1, f32::INFINITY), 1)] {
        assert!(
            matches!(Ggx::new(alpha.0, alpha.1), Err(Error::NonFinite { what: "alpha", index: i, .. }) if i == index)
        );
    }
    for (alpha, index) in [
        ((0.0, 0.1), 0),
        ((0.1, -1.0), 1),
        ((1e-5, 0.1), 0),
        ((0.1, 101.0), 1),
    ] {
        assert!(
            matches!(Ggx::new(alpha.0, alpha.1), Err(Error::OutOfRange { what: "alpha", index: i, .. }) if i == index)
        );
    }
}

#[test]
fn ggx_functions_are_finite_and_in_range_for_special_vectors_at_both_ends_of_alpha() {
    for ggx in roughnesses() {
        for w in special_vec3s() {
            let d = ggx.d(w);
            let (lambda, g1) = (ggx.lambda(w), ggx.g1(w));
            assert!(d.is_finite() && d >= 0.0, "D({w}) = {d}");
            assert!(!lambda.is_nan() && lambda >= 0.0, "Λ({w}) = {lambda}");
            assert!((0.0..=1.0).contains(&g1), "G1({w}) = {g1}");
            for v in [Vec3::Z, Vec3::new(0.6, 0.0, 0.8), w] {
                let g2 = ggx.g2_height_correlated(w, v);
                let gs = ggx.g2_separable(w, v);
                assert!(
                    (0.0..=1.0).contains(&g2) && (0.0..=1.0).contains(&gs),
                    "{w}, {v}"
                );
                for pdf in [
                    ggx.pdf_visible_normal(v, w),
                    ggx.pdf_visible_normal_bounded(v, w),
                    ggx.pdf_reflection_bounded(v, w),
                    ggx.pdf_visible_normal(w, v),
                    ggx.pdf_reflection_bounded(w, v),
                ] {
                    assert!(pdf.is_finite() && pdf >= 0.0, "{w}, {v}: {pdf}");
                }
                assert_unit_square(ggx.invert_visible_normal(v, w), "invert");
                assert_unit_square(ggx.invert_visible_normal_bounded(w, v), "invert bounded");
            }
        }
    }
}

#[test]
fn visible_normals_are_unit_upper_normals_with_positive_pdf_for_special_u_and_wo() {
    let views = [
        Vec3::Z,
        Vec3::X,                   // at the horizon
        Vec3::new(1.0, 0.0, -0.3), // below it: raised to it
        -Vec3::Z,                  // straight below: counts as +z
        Vec3::new(0.7, 0.7, 1e-30),
        Vec3::new(f32::MAX, 0.0, 1.0),
        Vec3::NAN,
        Vec3::ZERO,
    ];
    for ggx in roughnesses() {
        for &wo in &views {
            for u in special_pairs() {
                let h = ggx.sample_visible_normal(wo, u);
                assert_normal(h, "VNDF");
                let pdf = ggx.pdf_visible_normal(wo, h);
                assert!(
                    pdf > 0.0 && pdf.is_finite(),
                    "α=({}, {}) wo={wo} u={u}: h={h} pdf={pdf}",
                    ggx.alpha_x(),
                    ggx.alpha_y()
                );
                let hb = ggx.sample_visible_normal_bounded(wo, u);
                assert_normal(hb, "bounded VNDF");
                let pdf = ggx.pdf_visible_normal_bounded(wo, hb);
                assert!(
                    pdf > 0.0 && pdf.is_finite(),
                    "bounded wo={wo} u={u}: h={hb} pdf={pdf}"
                );
            }
        }
    }
}

/// The fuzz target `microfacet_ggx` found a bounded-VNDF normal at the rim (a grazing one,
/// `wo·h ≈ 0.007`) whose density was 0: the density's recomputed `wo·h` was a few ulps off
/// the sampler's, more than the rim test's relative tolerance at that small a cosine.
#[test]
fn a_grazing_normal_at_the_bounded_rim_keeps_a_positive_density() {
    let ggx = Ggx::new(4.756_828_3, 0.148_650_88).unwrap();
    let wo = Vec3::new(-0.324_985_12, -0.028_594_298, 0.945_286_75);
    for u in [
        Vec2::new(-2.245_178e15, 12_689.541),
        Vec2::new(0.0, 0.999_999_94),
    ] {
        let h = ggx.sample_visible_normal_bounded(wo, u);
        let pdf = ggx.pdf_visible_normal_bounded(wo, h);
        assert!(
            pdf > 0.0 && pdf.is_finite(),
            "u = {u:?}: h = {h:?}, pdf = {pdf}"
        );
    }
}

#[test]
fn arbitrary_bit_patterns_never_give_nan_or_leave_the_domain() {
    let mut rng = Pcg32::new(15, 7);
    let mut any = || f32::from_bits(rng.next_u32());
    let ggx = Ggx::new(0.2, 0.6).unwrap();
    for _ in 0..100_000 {
        let wo = Vec3::new(any(), any(), any());
        let u = Vec2::new(any(), any());
        let h = ggx.sample_visible_normal(wo, u);
        assert_normal(h, "VNDF");
        assert!(
            ggx.pdf_visible_normal(wo, h) > 0.0,
            "wo={wo:?} u={u:?} h={h:?} wo.h={}",
            wo.normalize().dot(h)
        );
        assert_normal(ggx.sample_visible_normal_bounded(wo, u), "bounded");
        let (a, b, c) = (
            Vec3::new(any(), any(), any()),
            Vec3::new(any(), any(), any()),
            Vec3::new(any(), any(), any()),
        );
        if let Some(s) = sample_spherical_triangle(a, b, c, u) {
            assert!(s.direction.is_finite() && (s.direction.length() - 1.0).abs() < 2e-6);
            assert!(s.pdf > 0.0 && s.pdf.is_finite());
        }
        assert!(pdf_spherical_triangle(a, b, c).is_finite());
        assert_unit_square(invert_spherical_triangle(a, b, c, wo), "invert triangle");
        if let Some(s) = sample_spherical_rectangle(a, b, c, u) {
            assert!(s.direction.is_finite() && (s.direction.length() - 1.0).abs() < 2e-6);
            assert!(s.pdf > 0.0 && s.pdf.is_finite());
        }
        assert!(pdf_spherical_rectangle(a, b, c).is_finite());
        assert_unit_square(invert_spherical_rectangle(a, b, c, wo), "invert rectangle");
    }
}

#[test]
fn spherical_warps_accept_special_u_and_special_vertices() {
    let triangle = [
        Vec3::new(-1.0, -1.0, 1.0),
        Vec3::new(1.0, -1.0, 1.0),
        Vec3::new(0.0, 1.0, 1.0),
    ];
    let rectangle = [Vec3::new(-1.0, -1.0, 1.0), Vec3::X * 2.0, Vec3::Y * 2.0];
    for u in special_pairs() {
        let s = sample_spherical_triangle(triangle[0], triangle[1], triangle[2], u).unwrap();
        assert!(
            s.direction.is_finite() && s.direction.z > 0.0 && s.pdf > 0.0,
            "{u}: {s:?}"
        );
        let s = sample_spherical_rectangle(rectangle[0], rectangle[1], rectangle[2], u).unwrap();
        assert!(
            s.direction.is_finite() && s.direction.z > 0.0 && s.pdf > 0.0,
            "{u}: {s:?}"
        );
    }
    for v in special_vec3s() {
        for (a, b, c) in [
            (v, triangle[1], triangle[2]),
            (triangle[0], v, v),
            (v, v, v),
        ] {
            let pdf = pdf_spherical_triangle(a, b, c);
            assert!(pdf.is_finite() && pdf >= 0.0);
            if let Some(s) = sample_spherical_triangle(a, b, c, Vec2::new(0.3, 0.8)) {
                assert!(s.direction.is_finite() && s.pdf == pdf && pdf > 0.0);
            }
            assert_unit_square(invert_spherical_triangle(a, b, c, v), "invert triangle");
            let pdf = pdf_spherical_rectangle(a, b, c);
            assert!(pdf.is_finite() && pdf >= 0.0);
            if let Some(s) = sample_spherical_rectangle(a, b, c, Vec2::new(0.3, 0.8)) {
                assert!(s.direction.is_finite() && s.pdf == pdf && pdf > 0.0);
            }
            assert_unit_square(invert_spherical_rectangle(a, b, c, v), "invert rectangle");
        }
    }
}

#[test]
fn visible_normal_inverses_round_trip_for_both_caps() {
    let mut rng = Pcg32::new(21, 2);
    let mut worst = [0.0f32; 2];
    for &(ax, ay) in &[
        (0.01, 0.01),
        (0.1, 0.1),
        (0.5, 0.5),
        (1.0, 1.0),
        (0.05, 0.5),
        (3.0, 3.0),
    ] {
        let ggx = Ggx::new(ax, ay).unwrap();
        for &theta in &[0.0f32, 30.0, 60.0, 85.0] {
            let t = theta.to_radians();
            let wo = Vec3::new(t.sin() * 0.6, t.sin() * 0.8, t.cos());
            for _ in 0..5000 {
                // Away from the seam φ = 0, the cap's pole u₂ = 0 (where φ is lost) and the rim
                // u₂ → 1, where the inverse is not unique or the normal is at the horizon.
                let u = Vec2::new(
                    0.001 + 0.998 * rng.next_f32(),
                    0.001 + 0.989 * rng.next_f32(),
                );
                let h = ggx.sample_visible_normal(wo, u);
                worst[0] = worst[0].max((ggx.invert_visible_normal(wo, h) - u).abs().max_element());
                let h = ggx.sample_visible_normal_bounded(wo, u);
                worst[1] = worst[1].max(
                    (ggx.invert_visible_normal_bounded(wo, h) - u)
                        .abs()
                        .max_element(),
                );
            }
        }
    }
    assert!(
        worst[0] < 1e-3 && worst[1] < 1e-3,
        "worst |u − invert(sample(u))|: {worst:?}"
    );
}

#[test]
fn projected_ndf_integrates_to_one() {
    // ∫ D(h) cos θ_h dω_h = 1, by the substitution s = tan²θ/(ᾱ² + tan²θ) (ᾱ² = αx αy) that
    // makes the integrand smooth, midpoint rule in f64.
    for &(ax, ay) in &[
        (0.01f32, 0.01f32),
        (0.2, 0.2),
        (1.0, 1.0),
        (0.05, 0.5),
        (10.0, 10.0),
    ] {
        let ggx = Ggx::new(ax, ay).unwrap();
        let a2 = (ax * ay) as f64;
        let n = 800;
        let mut sum = 0.0;
        for i in 0..n {
            let s = (i as f64 + 0.5) / n as f64;
            let tan2 = a2 * s / (1.0 - s);
            let cos = 1.0 / (1.0 + tan2).sqrt();
            let sin = (tan2 / (1.0 + tan2)).sqrt();
            // dω = sin θ dθ dφ; d(tan²θ) = 2 tan θ sec²θ dθ; d(tan²)/ds = a²/(1 − s)².
            let dtheta_ds = a2 / ((1.0 - s) * (1.0 - s)) / (2.0 * (sin / cos) / (cos * cos));
            for j in 0..n {
                let phi = std::f64::consts::TAU * (j as f64 + 0.5) / n as f64;
                let h = Vec3::new(
                    (sin * phi.cos()) as f32,
                    (sin * phi.sin()) as f32,
                    cos as f32,
                );
                sum += ggx.d(h) as f64 * cos * sin * dtheta_ds * std::f64::consts::TAU;
            }
        }
        let integral = sum / (n * n) as f64;
        assert!(
            (integral - 1.0).abs() < 2e-3,
            "α = ({ax}, {ay}): ∫ D cos = {integral}"
        );
    }
}

//! Every warp (and `Frame`) fed every special float, and proptest round trips: results are
//! finite and in their domain, a returned point or direction has a positive pdf, inverses land
//! in [0, 1)², and `invert(sample(u)) ≈ u` within 1e-5 away from the seams.

mod support;

use glam::{Vec2, Vec3};
use proptest::prelude::*;
use support::{
    SPECIAL_F32, any_vec2, assert_density, assert_positive_density, assert_unit_interval,
    assert_unit_length, config, periodic_distance, special_vec2s, special_vec3s, unit_vec2,
};
use vzorek::frame::Frame;
use vzorek::warp::*;

/// Under Miri the special-value sweeps take every `MIRI_STEP`-th input (a prime, so every
/// special value still appears in some combination).
const MIRI_STEP: usize = if cfg!(miri) { 23 } else { 1 };

/// Exponents and cone angles a caller may pass, sensible or not.
const PARAMETERS: [f32; 16] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    10.0,
    1.0e3,
    1.0e6,
    1.0e7,
    1.0e9,
    f32::from_bits(1),
    vzorek::ONE_MINUS_EPSILON,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
];

fn assert_unit_square(u: Vec2, what: &str) {
    assert_unit_interval(u.x, what);
    assert_unit_interval(u.y, what);
}

/// The direction warps with a domain test: (name, sample, pdf, invert, in domain).
type DirectionTrio = (
    &'static str,
    fn(Vec2) -> Vec3,
    fn(Vec3) -> f32,
    fn(Vec3) -> Vec2,
    fn(Vec3) -> bool,
);

fn direction_trios() -> [DirectionTrio; 4] {
    [
        (
            "uniform hemisphere",
            sample_uniform_hemisphere,
            pdf_uniform_hemisphere,
            invert_uniform_hemisphere,
            |w| w.z > 0.0,
        ),
        (
            "cosine hemisphere",
            sample_cosine_hemisphere,
            pdf_cosine_hemisphere,
            invert_cosine_hemisphere,
            |w| w.z > 0.0,
        ),
        (
            "cosine hemisphere polar",
            sample_cosine_hemisphere_polar,
            pdf_cosine_hemisphere,
            invert_cosine_hemisphere_polar,
            |w| w.z > 0.0,
        ),
        (
            "uniform sphere",
            sample_uniform_sphere,
            pdf_uniform_sphere,
            invert_uniform_sphere,
            |_| true,
        ),
    ]
}

#[test]
fn direction_warps_return_unit_directions_with_positive_pdf_for_every_special_pair() {
    for u in special_vec2s().step_by(MIRI_STEP) {
        for (name, sample, pdf, invert, in_domain) in direction_trios() {
            let w = sample(u);
            assert_unit_length(w, 2e-6, name);
            assert!(in_domain(w), "{name}({u}) = {w}");
            assert_positive_density(pdf(w), name);
            assert_unit_square(invert(w), name);
        }
        for &parameter in &PARAMETERS {
            let w = sample_phong_lobe(u, parameter);
            assert_unit_length(w, 2e-6, "phong lobe");
            assert!(w.z > 0.0, "phong lobe({u}, {parameter}) = {w}");
            assert_positive_density(pdf_phong_lobe(w, parameter), "phong lobe pdf");
            assert_unit_square(invert_phong_lobe(w, parameter), "phong lobe invert");
            let w = sample_uniform_cone(u, parameter);
            assert_unit_length(w, 2e-6, "cone");
            assert_positive_density(pdf_uniform_cone(w, parameter), "cone pdf");
            assert_unit_square(invert_uniform_cone(w, parameter), "cone invert");
            let w = sample_uniform_cap(u, parameter);
            assert_unit_length(w, 2e-6, "cap");
            assert_positive_density(pdf_uniform_cap(w, parameter), "cap pdf");
            assert_unit_square(invert_uniform_cap(w, parameter), "cap invert");
        }
    }
}

#[test]
fn planar_warps_stay_in_their_domain_with_positive_pdf_for_every_special_pair() {
    for u in special_vec2s().step_by(MIRI_STEP) {
        for (name, sample, invert) in [
            (
                "polar disk",
                sample_uniform_disk_polar as fn(Vec2) -> Vec2,
                invert_uniform_disk_polar as fn(Vec2) -> Vec2,
            ),
            (
                "concentric disk",
                sample_uniform_disk_concentric,
                invert_uniform_disk_concentric,
            ),
        ] {
            let p = sample(u);
            assert!(
                p.is_finite() && p.length_squared() <= 1.0,
                "{name}({u}) = {p}"
            );
            assert_positive_density(pdf_uniform_disk(p), name);
            assert_unit_square(invert(p), name);
            assert_unit_square(invert(u), name);
            assert_density(pdf_uniform_disk(u), name);
        }
        let b = sample_uniform_triangle(u);
        assert!(
            b.is_finite() && b.min_element() >= 0.0,
            "triangle({u}) = {b}"
        );
        assert_positive_density(pdf_uniform_triangle(b), "triangle");
        assert_unit_square(invert_uniform_triangle(b), "triangle");
    }
}

#[test]
fn pdfs_and_inverses_accept_every_special_vector() {
    for w in special_vec3s().step_by(MIRI_STEP * 3) {
        for (name, _, pdf, invert, _) in direction_trios() {
            assert_density(pdf(w), name);
            assert_unit_square(invert(w), name);
        }
        for &parameter in &PARAMETERS {
            assert_density(pdf_phong_lobe(w, parameter), "phong lobe pdf");
            assert_unit_square(invert_phong_lobe(w, parameter), "phong lobe invert");
            assert_density(pdf_uniform_cone(w, parameter), "cone pdf");
            assert_unit_square(invert_uniform_cone(w, parameter), "cone invert");
            assert_density(pdf_uniform_cap(w, parameter), "cap pdf");
            assert_unit_square(invert_uniform_cap(w, parameter), "cap invert");
        }
        assert_density(pdf_uniform_triangle(w), "triangle pdf");
        assert_unit_square(invert_uniform_triangle(w), "triangle invert");
    }
}

#[test]
fn frame_from_any_unit_normal_is_orthonormal_and_round_trips() {
    for w in special_vec3s().step_by(MIRI_STEP) {
        let Some(n) = w.try_normalize() else { continue };
        let frame = Frame::from_normal(n);
        for v in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(0.6, 0.0, 0.8)] {
            let back = frame.to_local(frame.to_world(v));
            assert!((back - v).length() <= 1e-6, "frame of {n}: {v} -> {back}");
        }
        assert!(
            (frame.to_world(Vec3::Z) - n).length() <= 1e-6,
            "frame of {n}"
        );
    }
    for &x in &SPECIAL_F32 {
        let frame = Frame::from_normal(Vec3::new(x, x, x));
        let _ = (frame.to_world(Vec3::Z), frame.to_local(Vec3::Z));
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn direction_warps_are_total_for_any_input(u in any_vec2(), parameter in support::any_f32()) {
        for (name, sample, pdf, _, in_domain) in direction_trios() {
            let w = sample(u);
            assert_unit_length(w, 2e-6, name);
            prop_assert!(in_domain(w));
            assert_positive_density(pdf(w), name);
        }
        let w = sample_phong_lobe(u, parameter);
        assert_unit_length(w, 2e-6, "phong lobe");
        assert_positive_density(pdf_phong_lobe(w, parameter), "phong lobe");
        let w = sample_uniform_cone(u, parameter);
        assert_positive_density(pdf_uniform_cone(w, parameter), "cone");
        let w = sample_uniform_cap(u, parameter);
        assert_positive_density(pdf_uniform_cap(w, parameter), "cap");
    }

    #[test]
    fn uniform_hemisphere_inverts_within_1e5_away_from_the_pole(u in unit_vec2()) {
        prop_assume!(u.x >= 1e-4);
        let back = invert_uniform_hemisphere(sample_uniform_hemisphere(u));
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "{u} -> {back}");
    }

    #[test]
    fn uniform_sphere_inverts_within_1e5_away_from_the_poles(u in unit_vec2()) {
        prop_assume!((1e-4..=1.0 - 1e-4).contains(&u.x));
        let back = invert_uniform_sphere(sample_uniform_sphere(u));
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "{u} -> {back}");
    }

    #[test]
    fn cosine_hemisphere_inverts_within_1e5_away_from_the_pole(u in unit_vec2()) {
        prop_assume!((2.0 * u - Vec2::ONE).abs().max_element() >= 1e-3);
        let back = invert_cosine_hemisphere(sample_cosine_hemisphere(u));
        prop_assert!((back - u).abs().max_element() <= 1e-5, "{u} -> {back}");
        prop_assume!(u.x <= 1.0 - 1e-4);
        let back = invert_cosine_hemisphere_polar(sample_cosine_hemisphere_polar(u));
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "{u} -> {back}");
    }

    #[test]
    fn disks_invert_within_1e5_away_from_the_centre(u in unit_vec2()) {
        let p = sample_uniform_disk_polar(u);
        if p.length() >= 1e-3 {
            let back = invert_uniform_disk_polar(p);
            prop_assert!(periodic_distance(back.x, u.x) <= 1e-5 && (back.y - u.y).abs() <= 1e-5, "{u} -> {back}");
        }
        let p = sample_uniform_disk_concentric(u);
        if p.length() >= 1e-3 {
            let back = invert_uniform_disk_concentric(p);
            prop_assert!((back - u).abs().max_element() <= 1e-5, "{u} -> {back}");
        }
    }

    #[test]
    fn phong_lobe_and_cone_invert_within_1e5_away_from_the_axis(
        u in unit_vec2(),
        exponent in prop_oneof![Just(0.0f32), Just(1.0), Just(1e3), Just(1e6), 0.0f32..100.0],
        cos_max in -1.0f32..1.0,
    ) {
        prop_assume!(u.x <= 1.0 - 1e-4 && u.x >= 1e-4);
        let back = invert_phong_lobe(sample_phong_lobe(u, exponent), exponent);
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "{u}, n = {exponent} -> {back}");
        let back = invert_uniform_cone(sample_uniform_cone(u, cos_max), cos_max);
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "{u}, cos = {cos_max} -> {back}");
    }

    #[test]
    fn caps_of_any_size_invert_within_1e5_away_from_the_axis(
        u in unit_vec2(),
        log_height in -60.0f32..1.0,
    ) {
        // Heights from e⁻⁶⁰ ≈ 10⁻²⁶ (θ_max ≈ 10⁻¹³ rad) up to 2 (the whole sphere).
        prop_assume!(u.x <= 1.0 - 1e-4 && u.x >= 1e-4);
        let h = log_height.exp().min(2.0);
        let w = sample_uniform_cap(u, h);
        prop_assert!(pdf_uniform_cap(w, h) > 0.0);
        let back = invert_uniform_cap(w, h);
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "{u}, h = {h} -> {back}");
    }

    #[test]
    fn triangle_inverts_within_1e5(u in unit_vec2()) {
        let back = invert_uniform_triangle(sample_uniform_triangle(u));
        prop_assert!((back - u).abs().max_element() <= 1e-5, "{u} -> {back}");
    }
}

proptest! {
    #![proptest_config(config())]

    /// The analytic 1D/2D family: for any parameters and any `u`, a sample is finite and has
    /// a positive, finite pdf (pdfs are 0 outside their domains, so it is inside), pdfs of
    /// any point are finite densities, and inverses land in [0, 1).
    #[test]
    fn analytic_family_warps_are_total_for_any_input(
        a in support::any_f32(),
        b in support::any_f32(),
        c in support::any_f32(),
        u in any_vec2(),
    ) {
        let x = u.x;
        for (name, sample, pdf, invert) in [
            ("linear", sample_linear(a, b, x), pdf_linear(a, b, sample_linear(a, b, x)), invert_linear(a, b, x)),
            ("tent", sample_tent(a, x), pdf_tent(a, sample_tent(a, x)), invert_tent(a, x)),
            ("exponential", sample_exponential(a, x), pdf_exponential(a, sample_exponential(a, x)), invert_exponential(a, x)),
            ("trimmed exponential", sample_trimmed_exponential(a, b, x), pdf_trimmed_exponential(a, b, sample_trimmed_exponential(a, b, x)), invert_trimmed_exponential(a, b, x)),
            ("normal", sample_normal(a, b, x), pdf_normal(a, b, sample_normal(a, b, x)), invert_normal(a, b, x)),
            ("logistic", sample_logistic(a, x), pdf_logistic(a, sample_logistic(a, x)), invert_logistic(a, x)),
            ("trimmed logistic", sample_trimmed_logistic(a, b, c, x), pdf_trimmed_logistic(a, b, c, sample_trimmed_logistic(a, b, c, x)), invert_trimmed_logistic(a, b, c, x)),
            ("smoothstep", sample_smoothstep(a, b, x), pdf_smoothstep(a, b, sample_smoothstep(a, b, x)), invert_smoothstep(a, b, x)),
            ("wavelength", sample_visible_wavelength(x), pdf_visible_wavelength(sample_visible_wavelength(x)), invert_visible_wavelength(x)),
        ] {
            prop_assert!(sample.is_finite(), "{name}: {sample}");
            assert_positive_density(pdf, name);
            assert_unit_interval(invert, name);
        }
        for pdf in [pdf_linear(a, b, c), pdf_tent(a, c), pdf_exponential(a, c), pdf_normal(a, b, c),
                    pdf_logistic(a, c), pdf_trimmed_logistic(a, b, c, u.y), pdf_smoothstep(a, b, c),
                    pdf_visible_wavelength(c), pdf_henyey_greenstein(a, c)] {
            assert_density(pdf, "analytic family pdf");
        }
        let w = [a, b, c, u.y];
        let p = sample_bilinear(w, u);
        prop_assert!((0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y), "bilinear {w:?} {u} -> {p}");
        assert_positive_density(pdf_bilinear(w, p), "bilinear");
        let back = invert_bilinear(w, Vec2::new(b, c));
        assert_unit_interval(back.x, "invert bilinear");
        assert_unit_interval(back.y, "invert bilinear");
        let d = sample_henyey_greenstein(a, u);
        assert_unit_length(d, 2e-6, "Henyey–Greenstein");
        assert_positive_density(pdf_henyey_greenstein(a, d.z), "Henyey–Greenstein");
        let d = sample_von_mises_fisher(a, u);
        assert_unit_length(d, 2e-6, "von Mises–Fisher");
        assert_positive_density(pdf_von_mises_fisher(a, d), "von Mises–Fisher");
    }

    #[test]
    fn analytic_family_warps_invert_within_1e5(
        u in unit_vec2(),
        a in 0.0f32..10.0,
        b in 0.0f32..10.0,
        g in -0.99f32..0.99,
        kappa in prop_oneof![Just(0.0f32), Just(1e-6), Just(1e6), 0.0f32..1000.0],
    ) {
        prop_assume!((1e-4..=1.0 - 1e-4).contains(&u.x) && (1e-4..=1.0 - 1e-4).contains(&u.y));
        let x = u.x;
        for (name, back) in [
            ("linear", invert_linear(a, b, sample_linear(a, b, x))),
            ("tent", invert_tent(a + 0.1, sample_tent(a + 0.1, x))),
            ("exponential", invert_exponential(a, sample_exponential(a, x))),
            ("normal", invert_normal(0.0, a + 0.1, sample_normal(0.0, a + 0.1, x))),
            ("logistic", invert_logistic(a + 0.1, sample_logistic(a + 0.1, x))),
            ("smoothstep", invert_smoothstep(-a, b + 0.1, sample_smoothstep(-a, b + 0.1, x))),
        ] {
            prop_assert!((back - x).abs() <= 1e-5, "{name}: {x} -> {back}");
        }
        let back = invert_henyey_greenstein(g, sample_henyey_greenstein(g, u));
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "HG {g}: {u} -> {back}");
        let back = invert_von_mises_fisher(kappa, sample_von_mises_fisher(kappa, u));
        prop_assert!((back.x - u.x).abs() <= 1e-5 && periodic_distance(back.y, u.y) <= 1e-5, "vMF {kappa}: {u} -> {back}");
    }
}

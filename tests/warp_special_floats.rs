//! Every warp function fed every special float: results are finite, inside their domain, and
//! a returned direction or point never has a zero pdf (pbrt-v4 issue #313).

use glam::{Vec2, Vec3};
use vzorek::ONE_MINUS_EPSILON;
use vzorek::warp::*;

/// ±0, subnormals, the smallest normal, 1−ε, 1, 1+ε, NaN, ±inf, ±max, and ordinary values.
const SPECIAL: [f32; 19] = [
    0.0,
    -0.0,
    f32::from_bits(1),
    f32::from_bits(0x007f_ffff),
    f32::MIN_POSITIVE,
    1.0e-30,
    ONE_MINUS_EPSILON,
    1.0,
    1.0 + f32::EPSILON,
    f32::NAN,
    -f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    -f32::MAX,
    -1.0,
    0.5,
    0.25,
    2.0,
];

const EXPONENTS: [f32; 12] = [
    0.0,
    -0.0,
    1.0,
    10.0,
    1.0e3,
    1.0e6,
    1.0e9,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
    -5.0,
    f32::from_bits(1),
];

fn special_pairs() -> impl Iterator<Item = Vec2> {
    SPECIAL
        .iter()
        .flat_map(|&a| SPECIAL.iter().map(move |&b| Vec2::new(a, b)))
}

fn special_vec3s() -> impl Iterator<Item = Vec3> {
    special_pairs().flat_map(|p| SPECIAL.iter().map(move |&c| Vec3::new(p.x, p.y, c)))
}

fn assert_unit_square(u: Vec2, what: &str) {
    assert!(
        (0.0..1.0).contains(&u.x) && (0.0..1.0).contains(&u.y),
        "{what}: {u} not in [0,1)²"
    );
}

fn assert_unit_direction(w: Vec3, what: &str) {
    assert!(w.is_finite(), "{what}: {w}");
    assert!(
        (w.length() - 1.0).abs() < 2e-6,
        "{what}: |{w}| = {}",
        w.length()
    );
}

#[test]
fn disk_warps_return_points_inside_the_disk_with_positive_pdf_for_special_inputs() {
    for u in special_pairs() {
        for (name, p) in [
            ("polar", sample_uniform_disk_polar(u)),
            ("concentric", sample_uniform_disk_concentric(u)),
        ] {
            assert!(
                p.is_finite() && p.length_squared() <= 1.0,
                "{name}({u}) = {p}"
            );
            assert!(pdf_uniform_disk(p) > 0.0, "{name}({u}) = {p} has pdf 0");
        }
        // `u` as a disk point: the inverses accept anything.
        assert_unit_square(invert_uniform_disk_polar(u), "invert polar");
        assert_unit_square(invert_uniform_disk_concentric(u), "invert concentric");
        let pdf = pdf_uniform_disk(u);
        assert!(pdf.is_finite() && pdf >= 0.0);
    }
}

#[test]
fn hemisphere_and_sphere_warps_stay_in_domain_with_positive_pdf_for_special_inputs() {
    for u in special_pairs() {
        let w = sample_uniform_hemisphere(u);
        assert_unit_direction(w, "uniform hemisphere");
        assert!(w.z > 0.0 && pdf_uniform_hemisphere(w) > 0.0, "{u} -> {w}");
        for (name, w) in [
            ("cosine concentric", sample_cosine_hemisphere(u)),
            ("cosine polar", sample_cosine_hemisphere_polar(u)),
        ] {
            assert_unit_direction(w, name);
            assert!(
                w.z > 0.0 && pdf_cosine_hemisphere(w) > 0.0,
                "{name}({u}) = {w}"
            );
        }
        let w = sample_uniform_sphere(u);
        assert_unit_direction(w, "sphere");
        assert!(pdf_uniform_sphere(w) > 0.0);
    }
}

#[test]
fn phong_lobe_stays_in_the_upper_hemisphere_with_positive_finite_pdf_for_special_inputs() {
    for u in special_pairs() {
        for &n in &EXPONENTS {
            let w = sample_phong_lobe(u, n);
            assert_unit_direction(w, "phong");
            let pdf = pdf_phong_lobe(w, n);
            assert!(
                w.z > 0.0 && pdf > 0.0 && pdf.is_finite(),
                "n={n} u={u} -> {w}, {pdf}"
            );
            assert_unit_square(invert_phong_lobe(w, n), "invert phong");
        }
    }
}

#[test]
fn cap_stays_inside_with_positive_finite_pdf_for_special_inputs_and_tiny_heights() {
    for u in special_pairs() {
        for &h in SPECIAL.iter().chain(&[1e-12, 1e-30, 1e-45, 0.3, 2.5]) {
            let w = sample_uniform_cap(u, h);
            assert_unit_direction(w, "cap");
            let pdf = pdf_uniform_cap(w, h);
            assert!(pdf > 0.0 && pdf.is_finite(), "h={h} u={u} -> {w}, {pdf}");
            assert_unit_square(invert_uniform_cap(w, h), "invert cap");
        }
    }
    for x in SPECIAL {
        for value in [cap_height_from_angle(x), cap_height_from_sin_squared(x)] {
            assert!((0.0..=2.0).contains(&value), "{x} -> {value}");
        }
    }
}

#[test]
fn cone_stays_inside_its_cap_with_positive_finite_pdf_for_special_inputs() {
    for u in special_pairs() {
        for &c in SPECIAL.iter().chain(&[0.9, 0.999_999, -0.5]) {
            let w = sample_uniform_cone(u, c);
            assert_unit_direction(w, "cone");
            let pdf = pdf_uniform_cone(w, c);
            assert!(pdf > 0.0 && pdf.is_finite(), "c={c} u={u} -> {w}, {pdf}");
            if c.is_finite() && c > -1.0 {
                assert!(w.z >= c.min(ONE_MINUS_EPSILON), "c={c} u={u} -> {w}");
            }
            assert_unit_square(invert_uniform_cone(w, c), "invert cone");
        }
    }
}

#[test]
fn triangle_returns_barycentrics_with_positive_pdf_for_special_inputs() {
    for u in special_pairs() {
        let b = sample_uniform_triangle(u);
        assert!(b.is_finite() && b.min_element() >= 0.0, "{u} -> {b}");
        assert!((b.element_sum() - 1.0).abs() < 1e-6, "{u} -> {b}");
        assert!(pdf_uniform_triangle(b) > 0.0, "{u} -> {b}");
    }
}

#[test]
fn direction_pdfs_and_inverses_accept_special_vectors() {
    for w in special_vec3s() {
        let pdfs = [
            pdf_uniform_hemisphere(w),
            pdf_cosine_hemisphere(w),
            pdf_uniform_sphere(w),
            pdf_phong_lobe(w, 10.0),
            pdf_phong_lobe(w, f32::NAN),
            pdf_uniform_cone(w, 0.5),
            pdf_uniform_triangle(w),
        ];
        for pdf in pdfs {
            assert!(pdf.is_finite() && pdf >= 0.0, "{w}: {pdfs:?}");
        }
        for (name, u) in [
            ("hemisphere", invert_uniform_hemisphere(w)),
            ("cosine", invert_cosine_hemisphere(w)),
            ("cosine polar", invert_cosine_hemisphere_polar(w)),
            ("sphere", invert_uniform_sphere(w)),
            ("phong", invert_phong_lobe(w, 100.0)),
            ("cone", invert_uniform_cone(w, 0.2)),
            ("triangle", invert_uniform_triangle(w)),
        ] {
            assert_unit_square(u, name);
        }
    }
}

#[test]
fn arbitrary_f32_bit_patterns_give_finite_in_domain_results() {
    // 2·10⁵ random bit patterns (NaNs with payloads, subnormals, huge values, negatives).
    let mut rng = vzorek::rng::Pcg32::new(99, 3);
    let mut any = || f32::from_bits(rng.next_u32());
    for _ in 0..200_000 {
        let u = Vec2::new(any(), any());
        let n = any();
        let w = Vec3::new(any(), any(), any());
        assert!(sample_uniform_disk_polar(u).length_squared() <= 1.0);
        assert!(sample_uniform_disk_concentric(u).length_squared() <= 1.0);
        for d in [
            sample_uniform_hemisphere(u),
            sample_cosine_hemisphere(u),
            sample_cosine_hemisphere_polar(u),
            sample_phong_lobe(u, n),
        ] {
            assert_unit_direction(d, "hemisphere family");
            assert!(d.z > 0.0, "{u} -> {d}");
        }
        assert_unit_direction(sample_uniform_sphere(u), "sphere");
        let cone = sample_uniform_cone(u, n);
        assert_unit_direction(cone, "cone");
        assert!(pdf_uniform_cone(cone, n) > 0.0, "cone {n}: {u} -> {cone}");
        let pdf = pdf_phong_lobe(sample_phong_lobe(u, n), n);
        assert!(pdf > 0.0 && pdf.is_finite(), "n = {n}");
        for pdf in [
            pdf_phong_lobe(w, n),
            pdf_uniform_cone(w, n),
            pdf_cosine_hemisphere(w),
            pdf_uniform_triangle(w),
        ] {
            assert!(pdf.is_finite() && pdf >= 0.0);
        }
        for back in [
            invert_phong_lobe(w, n),
            invert_uniform_cone(w, n),
            invert_cosine_hemisphere(w),
            invert_uniform_sphere(w),
            invert_uniform_triangle(w),
            invert_uniform_disk_concentric(u),
        ] {
            assert_unit_square(back, "inverse");
        }
    }
}

//! The analytic warp family fed every special float, as `u`, as every parameter and as the
//! point given to a pdf or an inverse: samples are finite and inside their domain with a
//! positive, finite pdf (so never NaN, and never a sample the caller must divide by 0 for),
//! pdfs are finite and non-negative everywhere, inverses land in `[0, 1)` (or `[0, 1)²`).
//! The same as `tests/warp_special_floats.rs` does for the direction warps.

use glam::{Vec2, Vec3};
use vzorek::ONE_MINUS_EPSILON;
use vzorek::warp::*;

/// ±0, subnormals, the smallest normal, tiny and huge values, 1 − ε, 1, 1 + ε, NaN, ±inf,
/// ±max, and ordinary values (the file's parameters and `u`s alike).
const SPECIAL: [f32; 22] = [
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
    -7.5,
    1.0e30,
    1.0e8,
];

fn assert_unit(u: f32, what: &str) {
    assert!((0.0..1.0).contains(&u), "{what}: {u} not in [0, 1)");
}

/// A sample with its pdf: finite, with `0 < pdf < ∞`; pdfs are 0 outside their domains, so
/// this also checks that the sample is inside.
fn assert_sample(x: f32, pdf: f32, what: &str) {
    assert!(x.is_finite(), "{what}: sample {x}");
    assert!(
        pdf > 0.0 && pdf.is_finite(),
        "{what}: sample {x} has pdf {pdf}"
    );
}

fn assert_pdf(pdf: f32, what: &str) {
    assert!(pdf.is_finite() && pdf >= 0.0, "{what}: pdf {pdf}");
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
fn one_parameter_warps_stay_in_domain_with_positive_pdf_for_special_inputs() {
    for &p in &SPECIAL {
        for &u in &SPECIAL {
            let what = |name: &str| format!("{name}(p = {p}, u = {u})");
            let x = sample_tent(p, u);
            assert_sample(x, pdf_tent(p, x), &what("tent"));
            let x = sample_exponential(p, u);
            assert_sample(x, pdf_exponential(p, x), &what("exponential"));
            let x = sample_logistic(p, u);
            assert_sample(x, pdf_logistic(p, x), &what("logistic"));
            let x = sample_visible_wavelength(u);
            assert_sample(x, pdf_visible_wavelength(x), &what("wavelength"));
            // `u` as a point of the domain: pdfs and inverses take anything.
            assert_pdf(pdf_tent(p, u), &what("pdf_tent"));
            assert_pdf(pdf_exponential(p, u), &what("pdf_exponential"));
            assert_pdf(pdf_logistic(p, u), &what("pdf_logistic"));
            assert_pdf(pdf_visible_wavelength(u), &what("pdf_wavelength"));
            assert_unit(invert_tent(p, u), &what("invert_tent"));
            assert_unit(invert_exponential(p, u), &what("invert_exponential"));
            assert_unit(invert_logistic(p, u), &what("invert_logistic"));
            assert_unit(invert_visible_wavelength(u), &what("invert_wavelength"));
        }
    }
}

#[test]
fn two_parameter_warps_stay_in_domain_with_positive_pdf_for_special_inputs() {
    for &a in &SPECIAL {
        for &b in &SPECIAL {
            for &u in &SPECIAL {
                let what = |name: &str| format!("{name}({a}, {b}, u = {u})");
                let x = sample_linear(a, b, u);
                assert_sample(x, pdf_linear(a, b, x), &what("linear"));
                assert!((0.0..1.0).contains(&x), "{}", what("linear"));
                let x = sample_trimmed_exponential(a, b, u);
                let pdf = pdf_trimmed_exponential(a, b, x);
                assert_sample(x, pdf, &what("trimmed exponential"));
                let x = sample_normal(a, b, u);
                assert_sample(x, pdf_normal(a, b, x), &what("normal"));
                let x = sample_smoothstep(a, b, u);
                assert_sample(x, pdf_smoothstep(a, b, x), &what("smoothstep"));

                assert_pdf(pdf_linear(a, b, u), &what("pdf_linear"));
                assert_pdf(pdf_trimmed_exponential(a, b, u), &what("pdf_trimmed_exp"));
                assert_pdf(pdf_normal(a, b, u), &what("pdf_normal"));
                assert_pdf(pdf_smoothstep(a, b, u), &what("pdf_smoothstep"));
                assert_unit(invert_linear(a, b, u), &what("invert_linear"));
                assert_unit(
                    invert_trimmed_exponential(a, b, u),
                    &what("invert_trimmed_exp"),
                );
                assert_unit(invert_normal(a, b, u), &what("invert_normal"));
                assert_unit(invert_smoothstep(a, b, u), &what("invert_smoothstep"));
            }
        }
    }
}

#[test]
fn trimmed_logistic_stays_in_its_interval_with_positive_pdf_for_special_inputs() {
    for &s in &SPECIAL {
        for &a in &SPECIAL {
            for &b in &SPECIAL {
                for &u in &SPECIAL {
                    let what = format!("trimmed logistic(s = {s}, [{a}, {b}], u = {u})");
                    let x = sample_trimmed_logistic(s, a, b, u);
                    assert_sample(x, pdf_trimmed_logistic(s, a, b, x), &what);
                    assert_pdf(pdf_trimmed_logistic(s, a, b, u), &what);
                    assert_unit(invert_trimmed_logistic(s, a, b, u), &what);
                }
            }
        }
    }
}

#[test]
fn bilinear_stays_in_the_unit_square_with_positive_pdf_for_special_weights() {
    let mut weights = Vec::new();
    for &a in &SPECIAL {
        for &b in &SPECIAL {
            weights.push([a, b, 1.0, 0.0]);
            weights.push([0.0, a, 0.0, b]);
            weights.push([a, a, b, b]);
        }
    }
    for w in weights {
        for &x in &SPECIAL {
            for &y in &SPECIAL {
                let u = Vec2::new(x, y);
                let what = format!("bilinear({w:?}, {u})");
                let p = sample_bilinear(w, u);
                assert!(
                    (0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y),
                    "{what} = {p}"
                );
                let pdf = pdf_bilinear(w, p);
                assert!(pdf > 0.0 && pdf.is_finite(), "{what} = {p}: pdf {pdf}");
                assert_pdf(pdf_bilinear(w, u), &what);
                let back = invert_bilinear(w, u);
                assert_unit(back.x, &what);
                assert_unit(back.y, &what);
            }
        }
    }
}

#[test]
fn phase_and_lobe_directions_are_unit_with_positive_pdf_for_special_inputs() {
    let vectors: Vec<Vec3> = SPECIAL
        .iter()
        .flat_map(|&x| {
            SPECIAL
                .iter()
                .flat_map(move |&y| [Vec3::new(x, y, 0.5), Vec3::new(0.25, x, y)])
        })
        .collect();
    for &p in &SPECIAL {
        for &x in &SPECIAL {
            for &y in &SPECIAL {
                let u = Vec2::new(x, y);
                let w = sample_henyey_greenstein(p, u);
                assert_unit_direction(w, "Henyey–Greenstein");
                let pdf = pdf_henyey_greenstein(p, w.z);
                assert!(pdf > 0.0 && pdf.is_finite(), "HG g = {p}, u = {u}: {pdf}");
                let w = sample_von_mises_fisher(p, u);
                assert_unit_direction(w, "von Mises–Fisher");
                let pdf = pdf_von_mises_fisher(p, w);
                assert!(pdf > 0.0 && pdf.is_finite(), "vMF κ = {p}, u = {u}: {pdf}");
            }
            assert_pdf(pdf_henyey_greenstein(p, x), "HG pdf of a special cosine");
        }
        for &w in &vectors {
            if let Some(unit) = w.try_normalize() {
                assert_pdf(pdf_von_mises_fisher(p, unit), "vMF pdf");
            }
            assert_pdf(pdf_von_mises_fisher(p, w), "vMF pdf of a non-unit vector");
            for back in [
                invert_henyey_greenstein(p, w),
                invert_von_mises_fisher(p, w),
            ] {
                assert_unit(back.x, "invert");
                assert_unit(back.y, "invert");
            }
        }
    }
}
